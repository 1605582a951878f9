#pragma once
// `campaign run --backend slurm`: instead of running the jobs, writes a Slurm array job for
// those not done, ROOT/slurm/campaign.sbatch with ROOT/slurm/tasks.txt (one line per task:
// job id and `run` or `resume`), and prints how to submit it. Each array task runs
// `sph run` or `sph resume` on its job folder with --threads = its cpus-per-task; the
// script asks Slurm for SIGTERM 120 s before the time limit, so sph checkpoints and the next
// `campaign run --backend slurm` resumes it. Slurm need not exist where this runs.
#include <filesystem>
#include <string>
#include <vector>

#include "campaign/grid.hpp"
#include "campaign/store.hpp"

namespace isph::campaign {

struct SlurmOptions {
  int threads = 1;             // cpus-per-task
  int max_parallel = 0;        // array throttle (%N); 0: none
  double max_wall = 0.0;       // s per task; 0: Slurm's default time limit
  std::string sph;             // absolute path of the solver on the cluster
  bool retry_failed = false;
  int retries = 0;
};

struct SlurmArray {
  std::filesystem::path script, tasks;
  int tasks_count = 0;
  int done = 0, skipped_failed = 0;
};

SlurmArray write_slurm_array(const Grid& g, const std::vector<Job>& jobs, const Store& store, const SlurmOptions& opt);

}  // namespace isph::campaign
