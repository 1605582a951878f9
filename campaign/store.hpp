#pragma once
// The results folder of a campaign (SPEC §4) and what it says about each job:
//
//   ROOT/campaign.yaml            the resolved grid (base scene inline), code version, job list
//   ROOT/.lock                    flock of the `campaign run` using ROOT (pid, host, start)
//   ROOT/jobs/<id>/               an `sph` run folder, plus
//       status.json               the job's state for people and `campaign status`: pending,
//                                 running, done, failed, interrupted; attempts, last error,
//                                 and sph's own fields (progress, t, heartbeat, pid, host, ...)
//       attempts.json             the campaign's record of the sph processes it started
//       sph.out                   their stdout and stderr, one header line per attempt
//
// While sph runs it rewrites status.json itself (without the campaign's fields); the
// campaign writes it before starting and after the process ends, always atomically
// (temporary + rename). attempts.json is written only by the campaign, so the attempt and
// failure counts survive any crash.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "campaign/grid.hpp"

namespace isph::campaign {

struct Store {
  std::filesystem::path root;
  std::filesystem::path jobs() const { return root / "jobs"; }
  std::filesystem::path job_dir(const std::string& id) const { return jobs() / id; }
};

// results/<campaign name>, relative to the working directory (as `sph run` uses results/runs).
std::filesystem::path default_results(const Grid& g);

// attempts.json.
struct JobRecord {
  int attempts = 0;        // sph processes started for the job
  int failures = 0;        // attempts that failed since the last --retry-failed (against `retries`)
  std::string last_error;
  nlohmann::json history = nlohmann::json::array();  // one object per attempt
};

// status.json as found on disk.
struct JobStatus {
  bool exists = false;
  std::string state = "pending";
  double progress = 0.0, t = 0.0, t_end = 0.0, wall_s = 0.0;
  long step = 0, pid = 0, heartbeat = 0;
  std::string host, error;
  nlohmann::json raw = nlohmann::json::object();
};

JobStatus read_status(const std::filesystem::path& dir);
JobRecord read_record(const std::filesystem::path& dir);
void write_record(const std::filesystem::path& dir, const JobRecord& rec);

// status.json from the campaign: the last fields sph wrote (when any), then the state, the
// attempt and failure counts and the errors. pid > 0 marks the process now running it.
void write_status(const std::filesystem::path& dir, const std::string& state, const JobRecord& rec,
                  const std::string& error, long pid = 0);

// True when a process holds the run folder's lock (DIR/.lock, taken by sph run/resume).
bool run_dir_busy(const std::filesystem::path& dir);

// A JSON file's contents; null when absent or unreadable (half-written by a tool that does
// not write atomically counts as absent).
nlohmann::json read_json(const std::filesystem::path& p);

std::string host_name();
long now_epoch();

// What a job's folder says, for deciding what to do with it.
enum class Found {
  fresh,        // no folder, or pending: `sph run`
  done,         // finished: nothing to do
  failed,       // failed: again only while retries remain or with --retry-failed
  interrupted,  // stopped with a checkpoint: `sph resume`
  stale,        // says running, but its process is gone (or, on another host, its heartbeat is old)
  live,         // running in a process this campaign did not start
};
const char* to_string(Found f);

struct Inspection {
  Found found = Found::fresh;
  JobStatus status;
  JobRecord record;
};

Inspection inspect_job(const std::filesystem::path& dir, double stale_after_s);

// Creates the job's folder with scene.yaml and a pending status.json, unless it exists.
void prepare_job_dir(const Store& store, const Job& job);

// campaign.yaml (atomically).
void write_campaign_yaml(const Store& store, const Grid& g, const Expansion& ex);

// The exclusive lock of ROOT for one `campaign run` (flock on ROOT/.lock, released by the
// kernel however the process ends).
class CampaignLock {
 public:
  // Throws Locked when another process holds it.
  static CampaignLock acquire(const std::filesystem::path& root);
  CampaignLock(CampaignLock&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  CampaignLock(const CampaignLock&) = delete;
  CampaignLock& operator=(const CampaignLock&) = delete;
  CampaignLock& operator=(CampaignLock&&) = delete;
  ~CampaignLock();

 private:
  explicit CampaignLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

class Locked : public std::runtime_error {
 public:
  explicit Locked(const std::string& m) : std::runtime_error(m) {}
};

// Exit status of `campaign run` when the results are locked by another run (EX_TEMPFAIL).
inline constexpr int kExitLocked = 75;

}  // namespace isph::campaign
