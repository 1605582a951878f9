#include "campaign/slurm.hpp"

#include <cmath>
#include <cstdio>

#include "io/atomic_file.hpp"

namespace isph::campaign {
namespace fs = std::filesystem;

namespace {

// Single quotes for the shell.
std::string sh_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string slurm_time(double s) {
  const long t = static_cast<long>(std::ceil(s));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld-%02ld:%02ld:%02ld", t / 86400, (t / 3600) % 24, (t / 60) % 60, t % 60);
  return buf;
}

}  // namespace

SlurmArray write_slurm_array(const Grid& g, const std::vector<Job>& jobs, const Store& store, const SlurmOptions& opt) {
  SlurmArray a;
  const fs::path dir = store.root / "slurm";
  std::error_code ec;
  fs::create_directories(dir, ec);
  std::string tasks;
  for (const Job& j : jobs) {
    prepare_job_dir(store, j);
    const Inspection in = inspect_job(store.job_dir(j.id), 1e18);  // another host's heartbeat: trust it
    std::string action;
    switch (in.found) {
      case Found::done:
        ++a.done;
        continue;
      case Found::live:
        continue;  // running now (here or on the cluster)
      case Found::fresh:
        action = "run";
        break;
      case Found::failed:
        if (!opt.retry_failed && in.record.failures > opt.retries) {
          ++a.skipped_failed;
          continue;
        }
        action = "resume";
        break;
      case Found::interrupted:
      case Found::stale:
        action = "resume";
        break;
    }
    tasks += j.id + " " + action + "\n";
    ++a.tasks_count;
  }
  a.tasks = dir / "tasks.txt";
  write_text_atomic(a.tasks, tasks);

  const fs::path root = fs::absolute(store.root).lexically_normal();
  std::string s = "#!/bin/bash\n";
  s += "# Slurm array for campaign '" + g.name + "' (" + std::to_string(a.tasks_count) +
       " jobs not done), written by `campaign run --backend slurm`.\n";
  s += "# Submit: sbatch " + (fs::absolute(dir) / "campaign.sbatch").lexically_normal().string() + "\n";
  s += "#SBATCH --job-name=" + g.name + "\n";
  if (a.tasks_count > 0)
    s += "#SBATCH --array=0-" + std::to_string(a.tasks_count - 1) +
         (opt.max_parallel > 0 ? "%" + std::to_string(opt.max_parallel) : "") + "\n";
  s += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=" + std::to_string(opt.threads) + "\n";
  if (opt.max_wall > 0.0) s += "#SBATCH --time=" + slurm_time(opt.max_wall + 180.0) + "\n";
  s += "#SBATCH --signal=B:TERM@120\n";  // sph checkpoints on SIGTERM before the limit
  s += "#SBATCH --output=" + (root / "slurm" / "task_%A_%a.out").string() + "\n";
  s += "set -u\n";
  s += "ROOT=" + sh_quote(root.string()) + "\n";
  s += "SPH=" + sh_quote(opt.sph) + "\n";
  s += "line=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" \"$ROOT/slurm/tasks.txt\")\n";
  s += "id=${line%% *}; action=${line##* }\n";
  s += "dir=\"$ROOT/jobs/$id\"\n";
  s += "threads=${SLURM_CPUS_PER_TASK:-" + std::to_string(opt.threads) + "}\n";
  s += "if grep -q '\"state\": \"done\"' \"$dir/status.json\" 2>/dev/null; then echo \"$id: done already\"; exit 0; fi\n";
  s += "echo \"=== slurm task $SLURM_ARRAY_JOB_ID.$SLURM_ARRAY_TASK_ID on $(hostname) at $(date -u +%FT%TZ): $action\" >> \"$dir/sph.out\"\n";
  s += "if [ \"$action\" = resume ] && [ -f \"$dir/scene.yaml\" ]; then\n";
  s += "  exec \"$SPH\" resume \"$dir\" --threads \"$threads\" --quiet >> \"$dir/sph.out\" 2>&1\n";
  s += "else\n";
  s += "  exec \"$SPH\" run \"$dir/scene.yaml\" --out \"$dir\" --threads \"$threads\" --quiet >> \"$dir/sph.out\" 2>&1\n";
  s += "fi\n";
  a.script = dir / "campaign.sbatch";
  write_text_atomic(a.script, s);
  fs::permissions(a.script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add, ec);
  return a;
}

}  // namespace isph::campaign
