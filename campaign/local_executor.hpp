#pragma once
// Runs a campaign's jobs on this machine, each as an `sph` child process:
//   - `jobs` at a time, each with `sph ... --threads T`, the longest expected first (the
//     estimate particles x t_end / h_min; for a job resumed, what is left of it);
//   - each child in its own process group (and told to stop with SIGTERM should the campaign
//     die), so a crash or kill of one job reaches neither the campaign nor another job;
//   - a job past max_wall_per_job gets SIGTERM (it checkpoints) and then, after a grace
//     period, SIGKILL; it is failed with that reason;
//   - a failed attempt is retried (from its checkpoint) while the failures stay <= retries;
//     one failure never stops the other jobs;
//   - what the folders already hold decides the rest: done jobs are skipped, interrupted and
//     stale ones resumed (`sph resume`), failed ones rerun only while retries remain or with
//     --retry-failed, and a job some other process is running is waited for;
//   - SIGINT / SIGTERM: forwarded as SIGTERM to every running job (each writes a checkpoint
//     and stops), nothing new starts, the call returns when they have ended.
#include <string>
#include <utility>
#include <vector>

#include "campaign/grid.hpp"
#include "campaign/store.hpp"

namespace isph::campaign {

struct ExecOptions {
  int jobs = 1;
  int threads = 1;
  double max_wall = 0.0;       // s per attempt; 0: unlimited
  int retries = 0;
  bool retry_failed = false;
  std::string sph;             // the solver program
  double stale_after = 600.0;  // s without heartbeat before a job on another host counts as dead
  double kill_grace = 60.0;    // s between SIGTERM and SIGKILL at max_wall
  int progress = -1;           // as ProgressView
};

struct ExecResult {
  int done = 0;
  int failed = 0;
  int not_finished = 0;                                      // interrupted or never started
  std::vector<std::pair<std::string, std::string>> failures;  // job id, error
  int signal = 0;                                            // the stop signal received, 0 none
};

ExecResult run_local(const Store& store, const std::vector<Job>& jobs, const ExecOptions& opt,
                     const std::string& campaign_name);

// Stop requests (SIGINT, SIGTERM) as the executor sees them; installed by run_local.
int stop_signal();

}  // namespace isph::campaign
