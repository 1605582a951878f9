// End-to-end tests of the `campaign` program on tiny 1-D shock tubes: a run, its status,
// expand and report output; a second run that does nothing and a grown grid that reuses
// results; a campaign killed with SIGKILL (campaign and jobs) mid-way that, run again,
// ends with the results of an uninterrupted campaign; failing jobs marked failed while the
// others finish; max_wall_per_job; the lock against a second run, SIGTERM and resume; a bad
// grid that writes nothing; the Slurm settings' checks and a Slurm that is absent or refuses.
#include <gtest/gtest.h>

#include <chrono>
#include <set>
#include <tuple>
#include <thread>

#include "campaign/report.hpp"
#include "campaign_helpers.hpp"

using namespace campaign_test;
using namespace std::chrono_literals;

namespace {

struct Campaign {
  fs::path dir, grid, results;
  Campaign(const std::string& name, const std::string& grid_text, double dx = 0.01, double end = 0.05)
      : dir(temp_dir(name)), grid(dir / "grid.yaml"), results(dir / "results") {
    write(dir / "scenes" / "tube.yaml", tube(dx, end));
    write(grid, grid_text);
  }
  ~Campaign() { fs::remove_all(dir); }
  Result run(std::vector<std::string> extra = {}) const {
    std::vector<std::string> a{"run", grid.string(), "--results", results.string(), "--progress", "plain"};
    a.insert(a.end(), extra.begin(), extra.end());
    return run_campaign(a);
  }
  std::vector<std::string> ids() const {
    std::vector<std::string> out;
    for (const auto& l : lines(run_campaign({"expand", grid.string()}).out))
      if (l.size() > 12 && l[12] == ' ' && l.find_first_not_of("0123456789abcdef") == 12) out.push_back(l.substr(0, 12));
    return out;
  }
  fs::path job(const std::string& id) const { return results / "jobs" / id; }
};

const char* kFourJobs = R"(campaign: four
base: scenes/tube.yaml
matrix:
  sph.kernel: [cubic_spline, wendland_c4]
  sph.smoothing.eta: [1.2, 1.5]
run: {jobs: 2, threads_per_job: 1}
)";

bool matplotlib_available() { return std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") == 0; }

bool is_png(const fs::path& p) {
  const std::string s = slurp(p);
  return s.size() > 8 && s.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

// Figures of a run that must not depend on how it was run (not wall times).
nlohmann::json physics_of(const fs::path& result) {
  const nlohmann::json r = read_json(result);
  nlohmann::json out;
  for (const char* k : {"state", "particles", "steps", "t_end", "energy_error", "momentum_error",
                        "angular_momentum_error", "error_l1", "dt_min"})
    if (r.contains(k)) out[k] = r[k];
  return out;
}

}  // namespace

TEST(CampaignRun, RunsStatusExpandReportAndReusesResults) {
  Campaign c("run", kFourJobs);
  const auto ids = c.ids();
  ASSERT_EQ(ids.size(), 4u);
  // expand: one job per line, id first, then its parameters; the count on stderr.
  const Result e = run_campaign({"expand", c.grid.string()});
  EXPECT_EQ(e.status, 0);
  EXPECT_NE(e.out.find(ids[0] + "  sph.kernel=cubic_spline sph.smoothing.eta=1.2  particles=112"), std::string::npos)
      << e.out;
  EXPECT_NE(e.out.find(ids[3] + "  sph.kernel=wendland_c4 sph.smoothing.eta=1.5"), std::string::npos) << e.out;
  EXPECT_NE(e.out.find("four: 4 jobs (4 combinations, 0 excluded)"), std::string::npos) << e.out;
  EXPECT_FALSE(fs::exists(c.results));  // expand writes nothing
  const Result r = c.run();
  ASSERT_EQ(r.status, 0) << r.out;
  for (const auto& id : ids) {
    const auto st = read_json(c.job(id) / "status.json");
    EXPECT_EQ(st["state"], "done") << id;
    EXPECT_EQ(st["attempts"], 1);
    EXPECT_EQ(read_json(c.job(id) / "result.json")["state"], "done");
    EXPECT_TRUE(fs::exists(c.job(id) / "scene.yaml"));
    EXPECT_TRUE(fs::exists(c.job(id) / "log.txt"));
  }
  EXPECT_TRUE(fs::exists(c.results / "campaign.yaml"));
  EXPECT_NE(slurp(c.results / "campaign.yaml").find("code_version"), std::string::npos);

  // summary.csv: one row per job, the contract's columns in order, then the reference
  // norms, then the axes.
  const auto rows = lines(slurp(c.results / "summary.csv"));
  ASSERT_EQ(rows.size(), 5u);
  const auto header = isph::campaign::split_csv_line(rows[0]);
  const auto& contract = isph::campaign::summary_columns();
  ASSERT_GE(header.size(), contract.size() + 3);
  for (std::size_t i = 0; i < contract.size(); ++i) EXPECT_EQ(header[i], contract[i]);
  EXPECT_EQ(header[contract.size()], "error_l1");
  EXPECT_EQ(header[header.size() - 2], "sph.kernel");
  EXPECT_EQ(header.back(), "sph.smoothing.eta");
  std::set<std::string> seen;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto f = isph::campaign::split_csv_line(rows[i]);
    ASSERT_EQ(f.size(), header.size()) << rows[i];
    seen.insert(f[0]);
    EXPECT_EQ(f[1], "done");
    EXPECT_EQ(f[2], "112");                 // particles
    EXPECT_FALSE(f[6].empty());             // energy_error
    EXPECT_FALSE(f[contract.size()].empty());  // error_l1
  }
  EXPECT_EQ(seen, std::set<std::string>(ids.begin(), ids.end()));
  // Shock tubes are no collision: no fragment table, no outcome map, no largest-fraction plot.
  EXPECT_FALSE(fs::exists(c.results / "fragments.csv"));
  if (matplotlib_available()) {
    EXPECT_TRUE(is_png(c.results / "energy_error_vs_wall.png"));
    for (const char* png : {"largest_fraction.png", "outcome_map.png"}) EXPECT_FALSE(fs::exists(c.results / png)) << png;
    EXPECT_TRUE(is_png(c.results / "contact_sheet.png"));
    EXPECT_TRUE(fs::exists(c.results / "report.html"));
  } else {
    EXPECT_NE(r.out.find("figures skipped"), std::string::npos) << r.out;
  }

  // status: a line per job with its state, and the totals.
  const Result s = run_campaign({"status", c.grid.string(), "--results", c.results.string()});
  ASSERT_EQ(s.status, 0) << s.out;
  const auto sl = lines(s.out);
  ASSERT_EQ(sl.size(), 6u) << s.out;
  EXPECT_EQ(sl[0].rfind("id", 0), 0u);
  for (std::size_t i = 1; i <= 4; ++i) {
    EXPECT_EQ(sl[i].substr(0, 12), ids[i - 1]);
    EXPECT_NE(sl[i].find("done"), std::string::npos);
    EXPECT_NE(sl[i].find("100%"), std::string::npos);
  }
  EXPECT_NE(sl[5].find("4 jobs: 4 done"), std::string::npos) << sl[5];

  // Again: nothing to do. A grid with one more value runs only the new jobs.
  const Result again = c.run({"--no-figures"});
  ASSERT_EQ(again.status, 0) << again.out;
  for (const auto& id : ids) EXPECT_EQ(read_json(c.job(id) / "attempts.json")["attempts"], 1);
  std::string grown = kFourJobs;
  grown.replace(grown.find("[1.2, 1.5]"), 10, "[1.2, 1.5, 1.8]");
  write(c.grid, grown);
  const auto ids6 = c.ids();
  ASSERT_EQ(ids6.size(), 6u);
  const Result more = c.run({"--no-figures"});
  ASSERT_EQ(more.status, 0) << more.out;
  for (const auto& id : ids) EXPECT_EQ(read_json(c.job(id) / "attempts.json")["attempts"], 1) << id;
  for (const auto& id : ids6) EXPECT_EQ(read_json(c.job(id) / "status.json")["state"], "done");
  EXPECT_EQ(lines(slurp(c.results / "summary.csv")).size(), 7u);
  // Without matplotlib (a python that cannot import it) the report warns and still writes
  // the tables.
  if (matplotlib_available()) {
    const fs::path shim = c.dir / "python-without-site";
    write(shim, "#!/bin/sh\nexec /usr/bin/python3 -S \"$@\"\n");
    fs::permissions(shim, fs::perms::owner_all);
    fs::remove(c.results / "summary.csv");
    setenv("ISPH_PYTHON", shim.c_str(), 1);
    const Result rep = run_campaign({"report", c.grid.string(), "--results", c.results.string()});
    unsetenv("ISPH_PYTHON");
    EXPECT_EQ(rep.status, 0) << rep.out;
    EXPECT_NE(rep.out.find("figures skipped: matplotlib is missing"), std::string::npos) << rep.out;
    EXPECT_EQ(lines(slurp(c.results / "summary.csv")).size(), 7u);
  }
  // A changed scene gets new ids; the old folders stay.
  write(c.dir / "scenes" / "tube.yaml", tube(0.01, 0.04));
  const auto changed = c.ids();
  for (const auto& id : changed) EXPECT_EQ(std::count(ids6.begin(), ids6.end(), id), 0);
  EXPECT_TRUE(fs::exists(c.job(ids[0]) / "result.json"));
}

TEST(CampaignRun, KilledMidwayThenRunAgainEqualsUninterrupted) {
  // Four tubes of ~900 particles, about a second each.
  const std::string grid = R"(campaign: kill
base: scenes/tube.yaml
matrix:
  sph.kernel: [cubic_spline, wendland_c2]
  time.courant: [0.25, 0.3]
run: {jobs: 2, threads_per_job: 1}
)";
  Campaign ref("kill_ref", grid, 0.00125, 0.12);
  ASSERT_EQ(ref.run({"--no-report"}).status, 0);

  Campaign c("kill", grid, 0.00125, 0.12);
  const auto ids = c.ids();
  ASSERT_EQ(ids, ref.ids());
  const fs::path log = c.dir / "campaign.log";
  const pid_t pid = spawn({"run", c.grid.string(), "--results", c.results.string(), "--no-report"}, log);
  // Wait until some job has written a checkpoint, then kill everything without warning: the
  // campaign first stopped (so it cannot react), its jobs, then its process group.
  bool some_checkpoint = false;
  for (int i = 0; i < 400 && !some_checkpoint; ++i) {
    std::this_thread::sleep_for(25ms);
    for (const auto& id : ids) {
      std::error_code ec;
      if (fs::is_directory(c.job(id) / "checkpoints", ec))
        for (const auto& e : fs::directory_iterator(c.job(id) / "checkpoints", ec))
          some_checkpoint = some_checkpoint || e.path().extension() == ".h5";
    }
  }
  ASSERT_TRUE(some_checkpoint) << slurp(log);
  kill(pid, SIGSTOP);
  // Its children (each sph in its own process group) die with it, as in a crash of the node.
  std::istringstream children(slurp("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children"));
  int killed = 0;
  for (pid_t child; children >> child; ++killed) kill(-child, SIGKILL);
  EXPECT_GT(killed, 0);
  kill(-pid, SIGKILL);
  wait_for(pid);
  int unfinished = 0;
  for (const auto& id : ids)
    unfinished += read_json(c.job(id) / "status.json").value("state", "") != "done";
  EXPECT_GT(unfinished, 0) << "the campaign finished before it was killed";

  const Result again = c.run({"--no-report"});
  ASSERT_EQ(again.status, 0) << again.out;
  int resumed = 0;
  for (const auto& id : ids) {
    EXPECT_EQ(read_json(c.job(id) / "status.json")["state"], "done");
    EXPECT_EQ(physics_of(c.job(id) / "result.json"), physics_of(ref.job(id) / "result.json")) << id;
    const auto rec = read_json(c.job(id) / "attempts.json");
    for (const auto& h : rec["history"]) resumed += h["command"] == "resume";
  }
  EXPECT_GT(resumed, 0) << again.out;
  EXPECT_NE(again.out.find("its process is gone (status said running); resuming"), std::string::npos) << again.out;
}

TEST(CampaignRun, FailingJobsAreMarkedFailedWhileOthersFinish) {
  // time.dt_min above every possible step: those runs stop at once with a diagnosis.
  Campaign c("fail", R"(campaign: fail
base: scenes/tube.yaml
matrix:
  time.dt_min: [0, 0.04]
  sph.kernel: [cubic_spline, wendland_c2]
run: {jobs: 2, threads_per_job: 1, retries: 1}
)");
  const Result r = c.run({"--no-figures"});
  EXPECT_EQ(r.status, 1) << r.out;
  int failed = 0, done = 0;
  for (const auto& l : lines(run_campaign({"expand", c.grid.string()}).out)) {
    if (l.find("particles=") == std::string::npos) continue;  // the summary line on stderr
    const std::string id = l.substr(0, 12);
    const auto st = read_json(c.job(id) / "status.json");
    if (l.find("time.dt_min=0.04") != std::string::npos) {
      ++failed;
      EXPECT_EQ(st["state"], "failed");
      EXPECT_EQ(st["attempts"], 2);  // retried once
      EXPECT_NE(st["error"].get<std::string>().find("fell below the floor 0.04 s"), std::string::npos) << st.dump();
      EXPECT_NE(r.out.find("failed " + id), std::string::npos) << r.out;
    } else {
      ++done;
      EXPECT_EQ(st["state"], "done");
    }
  }
  EXPECT_EQ(failed, 2);
  EXPECT_EQ(done, 2);
  EXPECT_NE(r.out.find("2 failed"), std::string::npos) << r.out;
  EXPECT_EQ(lines(slurp(c.results / "summary.csv")).size(), 5u);
  // Run again: failed jobs out of retries stay failed without --retry-failed.
  const Result again = c.run({"--no-report"});
  EXPECT_EQ(again.status, 1);
  for (const auto& id : c.ids()) {
    const auto rec = read_json(c.job(id) / "attempts.json");
    EXPECT_LE(rec["attempts"].get<int>(), 2);
  }
  const Result retry = c.run({"--no-report", "--retry-failed"});
  EXPECT_EQ(retry.status, 1);
  int four = 0;
  for (const auto& id : c.ids()) four += read_json(c.job(id) / "attempts.json")["attempts"] == 4;
  EXPECT_EQ(four, 2) << retry.out;
}

TEST(CampaignRun, MaxWallPerJobStopsAndFails) {
  Campaign c("wall", R"(campaign: wall
base: scenes/tube.yaml
matrix:
  time.courant: [0.3]
run: {jobs: 1, threads_per_job: 1, max_wall_per_job: 0.3}
)", 0.0005, 0.2);
  const Result r = c.run({"--no-report"});
  EXPECT_EQ(r.status, 1) << r.out;
  const auto st = read_json(c.job(c.ids()[0]) / "status.json");
  EXPECT_EQ(st["state"], "failed");
  EXPECT_NE(st["error"].get<std::string>().find("max_wall_per_job"), std::string::npos) << st.dump();
}

TEST(CampaignRun, LockRefusesSecondRunAndSigtermStopsForResume) {
  Campaign c("lock", R"(campaign: lock
base: scenes/tube.yaml
matrix:
  time.courant: [0.3]
run: {jobs: 1, threads_per_job: 1}
)", 0.0005, 0.2);
  const fs::path log = c.dir / "first.log";
  const pid_t first = spawn({"run", c.grid.string(), "--results", c.results.string(), "--no-report"}, log);
  const std::string id = c.ids()[0];
  bool running = false;
  for (int i = 0; i < 400 && !running; ++i) {
    std::this_thread::sleep_for(25ms);
    std::error_code ec;
    running = fs::exists(c.job(id) / "checkpoints", ec) && fs::exists(c.job(id) / "log.txt", ec);
  }
  ASSERT_TRUE(running) << slurp(log);
  const Result second = c.run({"--no-report"});
  EXPECT_EQ(second.status, 75) << second.out;
  EXPECT_NE(second.out.find("in use by another `campaign run`"), std::string::npos) << second.out;

  kill(first, SIGTERM);  // as `kill PID` would: the campaign forwards it, the job checkpoints
  EXPECT_EQ(wait_for(first), 128 + SIGTERM) << slurp(log);
  const auto st = read_json(c.job(id) / "status.json");
  EXPECT_EQ(st["state"], "interrupted") << st.dump();

  const Result resumed = c.run({"--no-report"});
  EXPECT_EQ(resumed.status, 0) << resumed.out;
  const auto rec = read_json(c.job(id) / "attempts.json");
  ASSERT_EQ(rec["history"].size(), 2u);
  EXPECT_EQ(rec["history"][1]["command"], "resume");
  EXPECT_EQ(read_json(c.job(id) / "status.json")["state"], "done");
}

TEST(CampaignRun, BadGridExitsTwoAndWritesNothing) {
  Campaign c("bad", R"(campaign: bad
base: scenes/tube.yaml
matrix:
  bodies.left.spacing: [0.01, -0.01]
)");
  const Result r = c.run();
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("grid.yaml:4: job bodies.left.spacing=-0.01: bodies[0].spacing: expected a number > 0"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(c.results));
  EXPECT_EQ(run_campaign({"expand", c.grid.string()}).status, 2);
  EXPECT_EQ(run_campaign({"status", c.grid.string(), "--results", c.results.string()}).status, 2);
  EXPECT_FALSE(fs::exists(c.results));
}

// A folder of stand-in Slurm commands, first in PATH while it lives: `sbatch` fails as a
// misconfigured Slurm does; `squeue` answers with an empty queue.
struct FakeSlurm {
  fs::path dir;
  std::string old_path;
  explicit FakeSlurm(const fs::path& d) : dir(d / "fake_bin"), old_path(std::getenv("PATH") ? std::getenv("PATH") : "") {
    write(dir / "sbatch", "#!/bin/sh\necho 'sbatch: error: invalid partition specified: nope' >&2\nexit 1\n");
    write(dir / "squeue", "#!/bin/sh\nexit 0\n");
    write(dir / "scancel", "#!/bin/sh\nexit 0\n");
    for (const char* p : {"sbatch", "squeue", "scancel"}) fs::permissions(dir / p, fs::perms::owner_all);
    setenv("PATH", (dir.string() + ":" + old_path).c_str(), 1);
  }
  ~FakeSlurm() { setenv("PATH", old_path.c_str(), 1); }
};

TEST(CampaignRun, SlurmSettingsAreValidatedWithFileLineAndKey) {
  const std::string head = "campaign: s\nbase: scenes/tube.yaml\nmatrix:\n  time.courant: [0.3]\n";
  struct Case {
    std::string run, message;
  } cases[] = {
      {"run:\n  backend: pbs\n", "grid.yaml:6: run.backend: expected local or slurm, got 'pbs'"},
      {"run:\n  slurm: {time: 1:xx}\n", "grid.yaml:6: run.slurm.time: expected a Slurm time limit"},
      {"run:\n  slurm:\n    mem: lots\n", "grid.yaml:7: run.slurm.mem: expected a memory size"},
      {"run:\n  slurm:\n    cpus_per_task: 0\n", "grid.yaml:7: run.slurm.cpus_per_task: expected an integer >= 1"},
      {"run:\n  slurm:\n    partition: 'a b'\n", "grid.yaml:7: run.slurm.partition: expected a Slurm name"},
      {"run:\n  slurm:\n    extra: [--exclusive, constraint=x]\n", "grid.yaml:7: run.slurm.extra[1]: expected an sbatch option"},
      {"run:\n  slurm:\n    extra: [--array=0-3]\n", "run.slurm.extra[0]: '--array=0-3': --array is set by campaign itself"},
      {"run:\n  slurm:\n    nodes: 2\n", "grid.yaml:7: run.slurm.nodes: unknown key 'nodes'"},
  };
  for (const auto& k : cases) {
    Campaign c("slurm_bad", head + k.run);
    const Result r = c.run({"--backend", "slurm"});
    EXPECT_EQ(r.status, 2) << k.run << r.out;
    EXPECT_NE(r.out.find(k.message), std::string::npos) << k.run << r.out;
    EXPECT_FALSE(fs::exists(c.results)) << k.run;
  }
  // A good one parses (and, without Slurm here, stops at the missing sbatch: exit 1).
  Campaign ok("slurm_ok", head + "run:\n  backend: slurm\n  slurm: {partition: debug, time: '1-02:03', cpus_per_task: 2, "
                               "mem: 4G, account: a1, qos: normal, extra: ['--constraint=x']}\n");
  EXPECT_NE(ok.run({"--sph", "/bin/true"}).status, 2);
  // Flags: checked the same way.
  for (const auto& [flag, value, message] :
       {std::tuple{"--time", "soon", "--time: expected a Slurm time limit"},
        std::tuple{"--mem", "-1G", "--mem: expected a memory size"},
        std::tuple{"--sbatch-arg", "--output=x", "--output is set by campaign itself"},
        std::tuple{"--cpus-per-task", "0", "--cpus-per-task"}}) {
    Campaign c("slurm_flag", head);
    const Result r = c.run({"--backend", "slurm", flag, value});
    EXPECT_EQ(r.status, 2) << flag << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << flag << r.out;
    EXPECT_FALSE(fs::exists(c.results / "slurm")) << flag;
  }
}

TEST(CampaignRun, SlurmAbsentOrRefusingFailsWithItsMessageAndSubmitsNothing) {
  Campaign c("slurm_absent", kFourJobs);
  {
    const std::string old = std::getenv("PATH") ? std::getenv("PATH") : "";
    setenv("PATH", "/nonexistent", 1);
    const Result r = c.run({"--backend", "slurm"});
    setenv("PATH", old.c_str(), 1);
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_NE(r.out.find("sbatch: command not found"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(c.results));  // checked before anything is written
  }
  FakeSlurm fake(c.dir);
  const Result r = c.run({"--backend", "slurm"});
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("sbatch failed (nothing submitted): sbatch: error: invalid partition specified: nope"),
            std::string::npos)
      << r.out;
  const auto rec = read_json(c.results / "slurm" / "submissions.json");
  ASSERT_EQ(rec["submissions"].size(), 1u);
  EXPECT_EQ(rec["submissions"][0]["state"], "failed");
  EXPECT_EQ(rec["submissions"][0]["tasks"].size(), 4u);
  const auto cmd = rec["submissions"][0]["command"].get<std::vector<std::string>>();
  auto has = [&](const std::string& a) { return std::find(cmd.begin(), cmd.end(), a) != cmd.end(); };
  EXPECT_TRUE(has("--parsable"));
  EXPECT_TRUE(has("--array=0-3%2")) << rec.dump();  // run.jobs: 2 is the throttle
  EXPECT_TRUE(has("--cpus-per-task=1"));
  EXPECT_TRUE(has("--requeue"));
  EXPECT_TRUE(has("--signal=B:USR1@120"));
  for (const auto& id : c.ids()) EXPECT_EQ(read_json(c.job(id) / "status.json")["state"], "pending");
  // The batch script is valid bash.
  EXPECT_EQ(std::system(("bash -n " + (c.results / "slurm" / "s1.sbatch").string()).c_str()), 0);
  // status and cancel read the (failed) record without harm.
  const Result st = run_campaign({"status", c.grid.string(), "--results", c.results.string()});
  EXPECT_EQ(st.status, 0) << st.out;
  const Result cancel = run_campaign({"cancel", c.grid.string(), "--results", c.results.string()});
  EXPECT_EQ(cancel.status, 0) << cancel.out;
  EXPECT_NE(cancel.out.find("no array"), std::string::npos) << cancel.out;
}
