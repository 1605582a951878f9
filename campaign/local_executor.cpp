#include "campaign/local_executor.hpp"
#include "campaign/stop_signals.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <deque>
#include <fstream>
#include <optional>

#include "campaign/progress.hpp"
#include "campaign/sph_process.hpp"
#include "core/error.hpp"

namespace isph::campaign {
namespace fs = std::filesystem;

namespace {

volatile sig_atomic_t g_stop = 0;
volatile sig_atomic_t g_stop_count = 0;

void on_stop(int sig) {
  if (!g_stop) g_stop = sig;
  g_stop_count = g_stop_count + 1;
}

enum class Action { run, resume };

struct Queued {
  const Job* job;
  Action action;
  double remaining_cost;
};

struct Slot {
  const Job* job = nullptr;
  pid_t pid = 0;
  bool child = true;           // false: a process this campaign did not start (waited for)
  Action action = Action::run;
  double started = 0.0;        // monotonic
  double progress0 = 0.0;
  double progress = 0.0;
  bool wall_exceeded = false;
  double term_sent = 0.0;
  bool killed = false;
  std::uintmax_t out_offset = 0;
};

class Executor {
 public:
  Executor(const Store& store, const std::vector<Job>& jobs, const ExecOptions& opt, const std::string& name)
      : store_(store), jobs_(jobs), opt_(opt), view_(name, opt.progress) {}

  ExecResult run() {
    for (const Job& j : jobs_) decide(j, inspect_job(store_.job_dir(j.id), opt_.stale_after), true);
    sort_queue();
    if (!queue_.empty() || !slots_.empty())
      view_.event(std::to_string(jobs_.size()) + " jobs: " + std::to_string(res_.done) + " done, " +
                  std::to_string(queue_.size()) + " to run, " + std::to_string(res_.failed) + " failed; " +
                  std::to_string(opt_.jobs) + " at a time, " + std::to_string(opt_.threads) + " threads each");
    while (!queue_.empty() || !slots_.empty()) {
      if (g_stop) stop();
      while (!stopping_ && !queue_.empty() && static_cast<int>(slots_.size()) < opt_.jobs) launch();
      reap();
      watch();
      view_.update(counts());
      if (!slots_.empty() || !queue_.empty()) usleep(100000);
    }
    view_.finish();
    res_.signal = g_stop;
    res_.not_finished = static_cast<int>(jobs_.size()) - res_.done - res_.failed;
    return res_;
  }

 private:
  // What to do with a job, from what its folder says.
  void decide(const Job& j, const Inspection& in, bool at_start) {
    const double left = j.cost * std::max(0.0, 1.0 - in.status.progress);
    switch (in.found) {
      case Found::done:
        ++res_.done;
        return;
      case Found::fresh:
        queue_.push_back({&j, Action::run, j.cost});
        return;
      case Found::interrupted:
      case Found::stale:
        if (in.found == Found::stale) view_.event(j.id + ": its process is gone (status said running); resuming");
        queue_.push_back({&j, Action::resume, left});
        return;
      case Found::live: {
        Slot s;
        s.job = &j;
        s.pid = static_cast<pid_t>(in.status.pid);
        s.child = false;
        s.started = monotonic_seconds();
        s.progress0 = s.progress = in.status.progress;
        view_.event(j.id + ": being run by pid " + std::to_string(in.status.pid) + " on " + in.status.host +
                    " (not by this campaign); waiting for it");
        slots_.push_back(s);
        return;
      }
      case Found::failed: {
        JobRecord rec = in.record;
        if (at_start && opt_.retry_failed && rec.failures > 0) {
          rec.failures = 0;
          write_record(store_.job_dir(j.id), rec);
        }
        if (rec.failures <= opt_.retries) {
          queue_.push_back({&j, last_exit_was_bad_input(rec) ? Action::run : Action::resume, left});
          return;
        }
        ++res_.failed;
        res_.failures.emplace_back(j.id, !in.status.error.empty() ? in.status.error : rec.last_error);
        return;
      }
    }
  }

  static bool last_exit_was_bad_input(const JobRecord& rec) {
    if (rec.history.empty()) return false;
    const auto& h = rec.history.back();
    return h.is_object() && h.value("exit", 0) == 2;
  }

  void sort_queue() {
    std::stable_sort(queue_.begin(), queue_.end(),
                     [](const Queued& a, const Queued& b) { return a.remaining_cost > b.remaining_cost; });
  }

  void launch() {
    const Queued q = queue_.front();
    queue_.pop_front();
    const Job& j = *q.job;
    const fs::path dir = store_.job_dir(j.id);
    JobRecord rec = read_record(dir);
    ++rec.attempts;
    const std::string T = std::to_string(opt_.threads);
    std::vector<std::string> args{opt_.sph};
    if (q.action == Action::run)
      args.insert(args.end(), {"run", (dir / "scene.yaml").string(), "--out", dir.string(), "--threads", T, "--quiet"});
    else
      args.insert(args.end(), {"resume", dir.string(), "--threads", T, "--quiet"});
    const fs::path out = dir / "sph.out";
    std::string cmd;
    for (std::size_t i = 1; i < args.size(); ++i) cmd += (i > 1 ? " " : "") + args[i];
    {
      std::ofstream o(out, std::ios::app);
      o << "=== attempt " << rec.attempts << " at " << iso_now() << " on " << host_name() << ": sph " << cmd << "\n";
    }
    std::error_code ec;
    Slot s;
    s.out_offset = fs::file_size(out, ec);
    if (ec) s.out_offset = 0;
    s.job = &j;
    s.action = q.action;
    s.started = monotonic_seconds();
    s.progress0 = s.progress = read_status(dir).progress;
    nlohmann::json h;
    h["attempt"] = rec.attempts;
    h["command"] = q.action == Action::run ? "run" : "resume";
    h["started"] = iso_now();
    h["host"] = host_name();
    rec.history.push_back(h);
    write_record(dir, rec);
    // Before the child exists: a short run may finish (and write its own status) before
    // this process would get to it.
    write_status(dir, "running", rec, "");
    s.pid = spawn_sph(args, out);
    if (s.pid < 0) {
      const std::string err = std::string("cannot start sph: ") + std::strerror(errno);
      finish_failed(j, rec, err, -1);
      return;
    }
    rec.history.back()["pid"] = s.pid;
    write_record(dir, rec);
    view_.event("start " + j.id + " (" + (q.action == Action::run ? "run" : "resume") + ", attempt " +
                std::to_string(rec.attempts) + ") " + j.describe());
    slots_.push_back(s);
  }

  void reap() {
    for (;;) {
      int st = 0;
      const pid_t pid = waitpid(-1, &st, WNOHANG);
      if (pid <= 0) break;
      const auto it = std::find_if(slots_.begin(), slots_.end(), [&](const Slot& s) { return s.child && s.pid == pid; });
      if (it == slots_.end()) continue;
      const Slot s = *it;
      slots_.erase(it);
      finished(s, st);
    }
    // Processes this campaign did not start: ended when the run folder's lock is free (on
    // this host) or the status no longer says running / its heartbeat is old.
    for (auto it = slots_.begin(); it != slots_.end();) {
      if (it->child) {
        ++it;
        continue;
      }
      const fs::path dir = store_.job_dir(it->job->id);
      const Inspection in = inspect_job(dir, opt_.stale_after);
      if (in.found == Found::live) {
        it->progress = in.status.progress;
        ++it;
        continue;
      }
      const Job* j = it->job;
      it = slots_.erase(it);
      view_.event(j->id + ": the other process ended (" + in.status.state + ")");
      Inspection again = in;
      if (again.found == Found::stale) again.found = Found::interrupted;
      if (!stopping_) decide(*j, again, false);
      if (again.found == Found::done) view_.event("done " + j->id);
      sort_queue();
    }
  }

  void finished(const Slot& s, int st) {
    const Job& j = *s.job;
    const fs::path dir = store_.job_dir(j.id);
    const int code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    const int sig = WIFSIGNALED(st) ? WTERMSIG(st) : 0;
    const JobStatus status = read_status(dir);
    JobRecord rec = read_record(dir);
    const double wall = monotonic_seconds() - s.started;
    if (!rec.history.empty()) {
      auto& h = rec.history.back();
      h["exit"] = sig ? 128 + sig : code;
      if (sig) h["signal"] = sig;
      h["wall_s"] = wall;
    }
    const bool stop_exit = code == 128 + SIGTERM || code == 128 + SIGINT || sig == SIGTERM || sig == SIGINT;
    std::string err;
    const bool result_done = [&] {
      std::ifstream in(dir / "result.json");
      try {
        return in && nlohmann::json::parse(in).value("state", "") == "done";
      } catch (const std::exception&) {
        return false;
      }
    }();
    if (code == 0 && (status.state == "done" || result_done)) {
      rec.history.back()["state"] = "done";
      write_record(dir, rec);
      write_status(dir, "done", rec, "");
      ++res_.done;
      walls_.push_back({j.cost * std::max(1e-3, 1.0 - s.progress0), wall});
      view_.event("done  " + j.id + " in " + format_duration(wall) + " " + j.describe());
      return;
    }
    if (s.wall_exceeded) {
      err = "stopped after max_wall_per_job = " + format_duration(opt_.max_wall) + " (at t = " + std::to_string(status.t) +
            " s of " + std::to_string(status.t_end) + " s" + (s.killed ? ", killed after the grace period" : ", checkpointed") +
            "; a retry or --retry-failed resumes it)";
    } else if (stop_exit && stopping_) {
      rec.history.back()["state"] = "interrupted";
      write_record(dir, rec);
      write_status(dir, "interrupted", rec, "");
      view_.event("interrupted " + j.id + " at " + std::to_string(static_cast<int>(100 * status.progress)) + " %");
      return;
    } else if (stop_exit) {
      err = "stopped by a signal the campaign did not send (exit status " + std::to_string(sig ? 128 + sig : code) + ")";
    } else if (code == 0) {
      err = "sph exited with status 0 but its status.json says '" + status.state + "'";
    } else if (code == 1) {
      err = !status.error.empty() && status.state == "failed" ? status.error : last_sph_line(dir / "sph.out", s.out_offset);
      if (err.empty()) err = "sph failed (exit status 1)";
    } else if (code == 2) {
      err = "bad input: " + last_sph_line(dir / "sph.out", s.out_offset);
    } else if (code == 127) {
      err = "cannot execute " + opt_.sph;
    } else if (sig) {
      err = std::string("sph was killed by signal ") + std::to_string(sig) + " (" + strsignal(sig) + ")";
    } else {
      err = "sph exited with status " + std::to_string(code) + ": " + last_sph_line(dir / "sph.out", s.out_offset);
    }
    finish_failed(j, rec, err, code);
  }

  void finish_failed(const Job& j, JobRecord& rec, const std::string& err, int code) {
    const fs::path dir = store_.job_dir(j.id);
    ++rec.failures;
    rec.last_error = err;
    if (!rec.history.empty()) {
      rec.history.back()["state"] = "failed";
      rec.history.back()["error"] = err;
    }
    write_record(dir, rec);
    write_status(dir, "failed", rec, err);
    if (rec.failures <= opt_.retries && !stopping_) {
      view_.event("failed " + j.id + " (attempt " + std::to_string(rec.attempts) + ", retrying): " + err);
      queue_.push_front({&j, code == 2 ? Action::run : Action::resume, j.cost});
      return;
    }
    ++res_.failed;
    res_.failures.emplace_back(j.id, err);
    view_.event("failed " + j.id + ": " + err);
  }

  void watch() {
    const double now = monotonic_seconds();
    const bool poll = now - last_poll_ >= 1.0;
    if (poll) last_poll_ = now;
    for (Slot& s : slots_) {
      if (!s.child) continue;
      if (poll) s.progress = read_status(store_.job_dir(s.job->id)).progress;
      if (opt_.max_wall > 0.0 && !s.wall_exceeded && now - s.started > opt_.max_wall) {
        s.wall_exceeded = true;
        s.term_sent = now;
        kill(-s.pid, SIGTERM);
        view_.event(s.job->id + ": past max_wall_per_job (" + format_duration(opt_.max_wall) + "), stopping it");
      }
      if (s.term_sent > 0.0 && !s.killed && now - s.term_sent > opt_.kill_grace) {
        s.killed = true;
        kill(-s.pid, SIGKILL);
      }
    }
  }

  void stop() {
    if (g_stop_count == handled_stops_) return;
    handled_stops_ = g_stop_count;
    if (!stopping_) {
      stopping_ = true;
      view_.event(std::string("stop requested (") + strsignal(g_stop) + "): checkpointing " +
                  std::to_string(slots_.size()) + " running jobs; `campaign run` again continues");
      queue_.clear();
    }
    const double now = monotonic_seconds();
    for (Slot& s : slots_)
      if (s.child) {
        kill(-s.pid, SIGTERM);  // a second one makes sph stop at once
        s.term_sent = s.term_sent > 0.0 ? s.term_sent : now;
      }
    // Processes this campaign did not start are theirs: stop watching them.
    slots_.erase(std::remove_if(slots_.begin(), slots_.end(), [](const Slot& s) { return !s.child; }), slots_.end());
  }

  ProgressCounts counts() const {
    ProgressCounts c;
    c.total = static_cast<int>(jobs_.size());
    c.done = res_.done;
    c.failed = res_.failed;
    c.pending = static_cast<int>(queue_.size());
    for (const Slot& s : slots_) c.running.push_back({s.job->id, s.progress});
    c.eta_s = eta();
    return c;
  }

  // Wall seconds left: each running job from its own rate, the queue from the wall time per
  // unit of expected cost seen so far, shared by the slots.
  double eta() const {
    double cost = 0.0, wall = 0.0;
    for (const auto& [c, w] : walls_) {
      cost += c;
      wall += w;
    }
    const double now = monotonic_seconds();
    for (const Slot& s : slots_) {
      const double dp = s.progress - s.progress0;
      if (dp > 0.02) {
        cost += s.job->cost * dp;
        wall += now - s.started;
      }
    }
    if (!(cost > 0.0)) return -1.0;
    const double per_cost = wall / cost;
    double running_left = 0.0, running_max = 0.0;
    for (const Slot& s : slots_) {
      const double dp = s.progress - s.progress0, el = now - s.started;
      const double left = dp > 0.02 ? el * (1.0 - s.progress) / dp
                                    : std::max(0.0, s.job->cost * (1.0 - s.progress0) * per_cost - el);
      running_left += left;
      running_max = std::max(running_max, left);
    }
    double queued = 0.0;
    for (const Queued& q : queue_) queued += q.remaining_cost;
    return std::max(running_max, (running_left + queued * per_cost) / std::max(1, opt_.jobs));
  }

  const Store& store_;
  const std::vector<Job>& jobs_;
  ExecOptions opt_;
  ProgressView view_;
  std::deque<Queued> queue_;
  std::vector<Slot> slots_;
  std::vector<std::pair<double, double>> walls_;  // done in this run: cost, wall
  ExecResult res_;
  bool stopping_ = false;
  int handled_stops_ = 0;
  double last_poll_ = 0.0;
};

}  // namespace

int stop_signal() { return g_stop; }

ExecResult run_local(const Store& store, const std::vector<Job>& jobs, const ExecOptions& opt,
                     const std::string& campaign_name) {
  g_stop = 0;
  g_stop_count = 0;
  StopSignalGuard guard(on_stop);
  for (const Job& j : jobs) prepare_job_dir(store, j);
  return Executor(store, jobs, opt, campaign_name).run();
}

}  // namespace isph::campaign
