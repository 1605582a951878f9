// The `campaign` program: run, status, expand, report, cancel (SPEC §1, §5). Exit status of
// `run`: 0 every job done, 1 some failed (listed) or Slurm refused (sbatch's message), 2 bad
// input (nothing written), 75 the results are in use by another `campaign run`, 128 + signal
// when stopped by SIGINT / SIGTERM. `slurm-task` is the array task of --backend slurm.
#include <sched.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "campaign/grid.hpp"
#include "campaign/local_executor.hpp"
#include "campaign/report.hpp"
#include "campaign/slurm.hpp"
#include "campaign/slurm_task.hpp"
#include "campaign/status_view.hpp"
#include "campaign/store.hpp"
#include "core/error.hpp"
#include "core/version.hpp"

namespace fs = std::filesystem;
using namespace isph;
using namespace isph::campaign;

namespace {

int cores() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

// The solver program: --sph, $ISPH_SPH, or `sph` beside this program.
std::string find_sph(const std::string& given) {
  std::vector<std::string> tries;
  if (!given.empty()) tries.push_back(given);
  if (const char* e = std::getenv("ISPH_SPH")) tries.push_back(e);
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n > 0) tries.push_back((fs::path(std::string(buf, static_cast<std::size_t>(n))).parent_path() / "sph").string());
  for (const auto& t : tries)
    if (access(t.c_str(), X_OK) == 0) return fs::absolute(t).lexically_normal().string();
  std::string list;
  for (const auto& t : tries) list += (list.empty() ? "" : ", ") + t;
  throw InputError("cannot find the solver program sph (looked at " + list + "); give --sph PATH");
}

// This program's absolute path (the Slurm tasks run it on the nodes).
std::string self_path() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw RunError("cannot find the campaign program's own path (/proc/self/exe)");
  return std::string(buf, static_cast<std::size_t>(n));
}

// A command-line value checked as the grid's run.slurm key of the same name.
void check_flag(const std::string& flag, const std::string& v, std::string (*check)(const std::string&)) {
  if (v.empty()) return;
  if (const std::string e = check(v); !e.empty()) throw InputError(flag + ": " + e);
}

struct Loaded {
  Grid grid;
  Expansion ex;
};

Loaded load(const std::string& file) {
  Loaded l{parse_grid_file(file), {}};
  l.ex = expand_grid(l.grid);
  return l;
}

Store store_for(const Grid& g, const std::string& results) {
  return Store{results.empty() ? default_results(g) : fs::path(results)};
}

// The report at the end of a run, for either backend: the jobs are done whatever happens to
// it, so a failure to write it is a warning.
void report_after_run(const Grid& g, const Expansion& ex, const Store& store, bool figures) {
  ReportOptions ro;
  ro.figures = figures;
  try {
    write_report(g, ex, store, ro);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "campaign: warning: the report failed: %s\n", e.what());
  }
}

// The failed jobs of a run, each with its log.
void list_failures(const Store& store, const std::vector<std::pair<std::string, std::string>>& failures) {
  for (const auto& [id, err] : failures)
    std::fprintf(stderr, "  failed %s (%s): %s\n", id.c_str(), (store.job_dir(id) / "log.txt").string().c_str(),
                 err.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ImpactSPH campaigns: parameter grids of sph runs, resumable, with summary tables and figures"};
  app.set_version_flag("--version", std::string("campaign ") + kCodeVersion);
  app.require_subcommand(1);

  std::string grid_file, results, backend, sph_path, progress = "auto";
  int jobs = 0, threads = 0;
  bool retry_failed = false, no_report = false, no_figures = false, detach = false;
  double stale_after = 600.0, poll = 2.0;
  SlurmSettings slurm_flags;
  std::vector<std::string> sbatch_extra;

  auto* run = app.add_subcommand("run", "run every job of the grid not yet done, resume interrupted ones, then report");
  run->add_option("grid", grid_file, "campaign file (YAML)")->required();
  run->add_option("--jobs", jobs, "jobs at a time (default: run.jobs, else fill the cores)")->check(CLI::PositiveNumber);
  run->add_option("--threads-per-job", threads, "threads of each job (default: run.threads_per_job, else fill the cores)")
      ->check(CLI::PositiveNumber);
  run->add_option("--backend", backend, "local: run here; slurm: submit a Slurm job array and watch it (default: run.backend, else local)")
      ->check(CLI::IsMember({"local", "slurm"}));
  run->add_flag("--detach", detach, "slurm: submit and exit (`campaign run` again or `campaign status` follows it)");
  run->add_option("--partition", slurm_flags.partition, "slurm: partition (overrides run.slurm.partition)");
  run->add_option("--time", slurm_flags.time, "slurm: time limit of each task, e.g. 2:00:00 (overrides run.slurm.time)");
  run->add_option("--cpus-per-task", slurm_flags.cpus_per_task, "slurm: CPUs = sph threads of each task")
      ->check(CLI::PositiveNumber);
  run->add_option("--mem", slurm_flags.mem, "slurm: memory per task's node, e.g. 4G");
  run->add_option("--account", slurm_flags.account, "slurm: account to charge");
  run->add_option("--qos", slurm_flags.qos, "slurm: quality of service");
  run->add_option("--sbatch-arg", sbatch_extra, "slurm: a further sbatch option (repeatable), after run.slurm.extra");
  run->add_option("--poll", poll, "slurm: s between squeue calls while watching")->check(CLI::PositiveNumber);
  run->add_flag("--retry-failed", retry_failed, "run failed jobs again (from their checkpoints)");
  run->add_option("--results", results, "results folder (default results/<campaign>)");
  run->add_option("--sph", sph_path, "the solver program (default: sph beside this program)");
  run->add_option("--stale-after", stale_after, "s without heartbeat before a job on another host counts as dead")
      ->check(CLI::PositiveNumber);
  run->add_option("--progress", progress, "auto: live line on a terminal, plain lines otherwise")
      ->check(CLI::IsMember({"auto", "plain", "none"}));
  run->add_flag("--no-report", no_report, "do not write the report at the end");
  run->add_flag("--no-figures", no_figures, "report without figures");

  auto* status = app.add_subcommand("status", "one line per job: id, parameters, state, progress, wall time, ETA");
  status->add_option("grid", grid_file, "campaign file (YAML)")->required();
  status->add_option("--results", results, "results folder (default results/<campaign>)");

  auto* expand = app.add_subcommand("expand", "print the jobs the grid expands to (id first), run nothing");
  expand->add_option("grid", grid_file, "campaign file (YAML)")->required();

  auto* cancel = app.add_subcommand("cancel", "cancel the campaign's Slurm arrays (scancel); the jobs keep their checkpoints");
  cancel->add_option("grid", grid_file, "campaign file (YAML)")->required();
  cancel->add_option("--results", results, "results folder (default results/<campaign>)");

  SlurmTaskOptions task;
  auto* slurm_task = app.add_subcommand("slurm-task", "(internal) one task of a campaign's Slurm array");
  slurm_task->group("");
  slurm_task->add_option("root", task.root)->required();
  slurm_task->add_option("token", task.token)->required();
  slurm_task->add_option("index", task.index)->required();
  slurm_task->add_option("--sph", task.sph)->required();
  slurm_task->add_option("--threads", task.threads)->check(CLI::PositiveNumber);

  auto* report = app.add_subcommand("report", "(re)write summary.csv, fragments.csv and the figures");
  report->add_option("grid", grid_file, "campaign file (YAML)")->required();
  report->add_option("--results", results, "results folder (default results/<campaign>)");
  report->add_flag("--no-figures", no_figures, "only the CSV tables");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : kExitBadInput;
  }

  try {
    if (*expand) {
      const Loaded l = load(grid_file);
      for (const Job& j : l.ex.jobs)
        std::printf("%s  %s  particles=%ld\n", j.id.c_str(), j.describe().c_str(), j.particles);
      std::fprintf(stderr, "%s: %zu jobs (%zu combinations, %zu excluded)\n", l.grid.name.c_str(), l.ex.jobs.size(),
                   l.ex.combinations, l.ex.excluded);
      return 0;
    }
    if (*status) {
      const Loaded l = load(grid_file);
      const Store store = store_for(l.grid, results);
      std::string note;
      const auto slurm = slurm_status(store, &note);
      print_status(l.grid, l.ex, store, 600.0, stdout, &slurm, note);
      return 0;
    }
    if (*slurm_task) return run_slurm_task(task);
    if (*cancel) {
      const Loaded l = load(grid_file);
      const Store store = store_for(l.grid, results);
      std::error_code ec;
      if (!fs::is_directory(store.root, ec)) throw InputError(store.root.string() + ": no results of this campaign");
      cancel_slurm(store, stdout);
      return 0;
    }
    if (*report) {
      const Loaded l = load(grid_file);
      const Store store = store_for(l.grid, results);
      std::error_code ec;
      if (!fs::is_directory(store.root, ec))
        throw InputError(store.root.string() + ": no results yet (run `campaign run " + grid_file + "` first)");
      ReportOptions ro;
      ro.figures = !no_figures;
      write_report(l.grid, l.ex, store, ro);
      return 0;
    }
    if (*run) {
      const Loaded l = load(grid_file);  // every job validated before anything is written
      const Grid& g = l.grid;
      const std::string sph = find_sph(sph_path);
      const Store store = store_for(g, results);
      const int n_jobs = static_cast<int>(l.ex.jobs.size());
      int J = jobs > 0 ? jobs : g.run.jobs, T = threads > 0 ? threads : g.run.threads_per_job;
      const int C = cores();
      if (J <= 0 && T <= 0) J = std::max(1, std::min(C, n_jobs));
      if (J <= 0) J = std::max(1, C / T);
      if (T <= 0) T = std::max(1, C / J);

      if (backend.empty()) backend = g.run.backend;
      if (backend == "slurm") {
        SlurmOptions so;
        so.slurm = g.run.slurm;
        check_flag("--partition", slurm_flags.partition, check_slurm_name);
        check_flag("--account", slurm_flags.account, check_slurm_name);
        check_flag("--qos", slurm_flags.qos, check_slurm_name);
        check_flag("--mem", slurm_flags.mem, check_slurm_mem);
        for (const auto& e : sbatch_extra) check_flag("--sbatch-arg", e, check_slurm_extra);
        if (!slurm_flags.time.empty()) {
          so.slurm.time_s = parse_slurm_time(slurm_flags.time);
          if (so.slurm.time_s <= 0.0)
            throw InputError("--time: expected a Slurm time limit (minutes, M:S, H:M:S, D-H, D-H:M or D-H:M:S, above 0), "
                             "got '" + slurm_flags.time + "'");
          so.slurm.time = slurm_flags.time;
        }
        for (auto [flag, dst] : {std::pair{&slurm_flags.partition, &so.slurm.partition},
                                 std::pair{&slurm_flags.account, &so.slurm.account},
                                 std::pair{&slurm_flags.qos, &so.slurm.qos}, std::pair{&slurm_flags.mem, &so.slurm.mem}})
          if (!flag->empty()) *dst = *flag;
        so.slurm.extra.insert(so.slurm.extra.end(), sbatch_extra.begin(), sbatch_extra.end());
        // Threads of each task: --cpus-per-task, run.slurm.cpus_per_task, --threads-per-job,
        // run.threads_per_job, else 1 (the cores here say nothing about the nodes).
        so.slurm.cpus_per_task = slurm_flags.cpus_per_task > 0   ? slurm_flags.cpus_per_task
                                 : g.run.slurm.cpus_per_task > 0 ? g.run.slurm.cpus_per_task
                                 : threads > 0                   ? threads
                                 : g.run.threads_per_job > 0     ? g.run.threads_per_job
                                                                 : 1;
        so.throttle = jobs > 0 ? jobs : g.run.jobs;
        so.max_wall = g.run.max_wall_per_job;
        so.retries = g.run.retries;
        so.retry_failed = retry_failed;
        so.detach = detach;
        so.sph = sph;
        so.campaign = self_path();
        so.grid_file = grid_file;
        so.poll_s = poll;
        so.progress = progress == "auto" ? -1 : progress == "plain" ? 1 : 0;
        check_slurm_available();  // before anything is written
        const CampaignLock lock = CampaignLock::acquire(store.root);  // Locked: exit 75 below
        write_campaign_yaml(store, g, l.ex);
        std::fprintf(stderr, "campaign %s: %d jobs (%zu combinations, %zu excluded) in %s, on Slurm\n", g.name.c_str(),
                     n_jobs, l.ex.combinations, l.ex.excluded, store.root.string().c_str());
        SlurmResult r;
        try {
          r = run_slurm(g, l.ex.jobs, store, so);
        } catch (const SlurmError& e) {
          std::fprintf(stderr, "campaign: %s\n", e.what());
          return kExitRunFailed;
        }
        if (r.signal) {
          std::fprintf(stderr,
                       "campaign: stopped watching (%s); the Slurm tasks go on: `campaign run %s` reattaches, "
                       "`campaign cancel %s` cancels them\n",
                       strsignal(r.signal), grid_file.c_str(), grid_file.c_str());
          return 128 + r.signal;
        }
        if (detach) {
          std::fprintf(stderr,
                       "campaign %s: %d tasks submitted%s, %d of %d jobs done; follow with `campaign status %s`, "
                       "reattach with `campaign run %s`\n",
                       g.name.c_str(), r.submitted, r.array_job_id.empty() ? "" : (" (array " + r.array_job_id + ")").c_str(),
                       r.done, n_jobs, grid_file.c_str(), grid_file.c_str());
          return kExitOk;
        }
        if (!no_report) report_after_run(g, l.ex, store, !no_figures);
        std::fprintf(stderr, "campaign %s: %d of %d jobs done, %d failed%s\n", g.name.c_str(), r.done, n_jobs, r.failed,
                     r.cancelled ? ", cancelled" : "");
        list_failures(store, r.failures);
        if (r.failed > 0 || r.not_finished > 0) return kExitRunFailed;
        return kExitOk;
      }

      const CampaignLock lock = CampaignLock::acquire(store.root);  // Locked: exit 75 below
      write_campaign_yaml(store, g, l.ex);
      std::fprintf(stderr, "campaign %s: %d jobs (%zu combinations, %zu excluded) in %s\n", g.name.c_str(), n_jobs,
                   l.ex.combinations, l.ex.excluded, store.root.string().c_str());
      ExecOptions eo;
      eo.jobs = J;
      eo.threads = T;
      eo.max_wall = g.run.max_wall_per_job;
      eo.retries = g.run.retries;
      eo.retry_failed = retry_failed;
      eo.sph = sph;
      eo.stale_after = stale_after;
      eo.progress = progress == "auto" ? -1 : progress == "plain" ? 1 : 0;
      const ExecResult r = run_local(store, l.ex.jobs, eo, g.name);
      if (r.signal) {
        std::fprintf(stderr, "campaign: stopped by %s: %d done, %d failed, %d not finished; `campaign run %s` continues\n",
                     strsignal(r.signal), r.done, r.failed, r.not_finished, grid_file.c_str());
        return 128 + r.signal;
      }
      if (!no_report) report_after_run(g, l.ex, store, !no_figures);
      std::fprintf(stderr, "campaign %s: %d of %d jobs done, %d failed\n", g.name.c_str(), r.done, n_jobs, r.failed);
      list_failures(store, r.failures);
      if (r.failed > 0) return kExitRunFailed;
      return r.not_finished > 0 ? kExitRunFailed : kExitOk;
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "campaign: %s\n", e.what());
    return kExitBadInput;
  } catch (const Locked& e) {
    std::fprintf(stderr, "campaign: %s\n", e.what());
    return kExitLocked;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "campaign: %s\n", e.what());
    return kExitRunFailed;
  }
  return kExitOk;
}
