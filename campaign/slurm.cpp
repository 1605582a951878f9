#include "campaign/slurm.hpp"
#include "campaign/stop_signals.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <random>
#include <set>

#include "campaign/progress.hpp"
#include "campaign/slurm_cli.hpp"
#include "campaign/slurm_record.hpp"
#include "campaign/sph_process.hpp"
#include "io/atomic_file.hpp"

namespace isph::campaign {
namespace fs = std::filesystem;

namespace {

volatile sig_atomic_t g_stop = 0;
void on_stop(int sig) {
  if (!g_stop) g_stop = sig;
}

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

// The time limit of a task (s, 0 none) and how long before it Slurm sends SIGUSR1: a tenth
// of the limit, within 30 s and 5 min (Slurm may send it up to a minute early anyway).
double time_limit(const SlurmOptions& o) {
  if (o.slurm.time_s > 0.0) return o.slurm.time_s;
  return o.max_wall > 0.0 ? o.max_wall + 180.0 : 0.0;
}
int signal_margin(double limit) {
  if (!(limit > 0.0)) return 120;
  return static_cast<int>(std::clamp(limit / 10.0, 30.0, 300.0));
}

std::string comment_for(const fs::path& root, const std::string& token) { return "isph " + token + " " + root.string(); }

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

using TaskMap = std::map<std::pair<std::string, int>, SlurmTask>;

TaskMap by_task(const std::vector<SlurmTask>& v) {
  TaskMap m;
  for (const auto& t : v)
    if (t.index >= 0) m[{t.array_job_id, t.index}] = t;
  return m;
}

// Resolves submissions left `submitting` by a driver that died inside sbatch: the array is
// found by its comment in squeue (adopted) or it was never accepted (lost).
bool adopt_submitting(SubmissionRecord& rec, const fs::path& root, const std::vector<SlurmTask>& queue) {
  bool changed = false;
  for (auto& s : rec.submissions) {
    if (s.state != "submitting") continue;
    const std::string c = comment_for(root, s.token);
    const auto it = std::find_if(queue.begin(), queue.end(), [&](const SlurmTask& t) { return t.comment == c; });
    if (it != queue.end()) {
      s.state = "submitted";
      s.array_job_id = it->array_job_id;
      if (s.submitted.empty()) s.submitted = iso_now();
    } else {
      s.state = "lost";
      s.error = "not in Slurm's queue: the driver stopped before sbatch accepted it";
    }
    changed = true;
  }
  return changed;
}

}  // namespace

std::string slurm_job_name(const Grid& g) { return "isph-" + g.name; }

void check_slurm_available() {
  for (const char* p : {"sbatch", "squeue", "scancel"})
    if (!in_path(p))
      throw SlurmError(std::string(p) +
                       ": command not found; --backend slurm needs the Slurm client commands (sbatch, squeue, scancel) in "
                       "PATH on a host that can submit jobs");
}

std::vector<std::string> sbatch_args(const SlurmOptions& opt, const std::string& job_name, const std::string& comment,
                                     const fs::path& root, int tasks) {
  const int T = std::max(1, opt.slurm.cpus_per_task);
  std::vector<std::string> a{"sbatch", "--parsable"};
  a.push_back("--array=0-" + std::to_string(tasks - 1) + (opt.throttle > 0 ? "%" + std::to_string(opt.throttle) : ""));
  a.push_back("--job-name=" + job_name);
  a.push_back("--comment=" + comment);
  a.push_back("--ntasks=1");
  a.push_back("--cpus-per-task=" + std::to_string(T));
  const double limit = time_limit(opt);
  if (limit > 0.0) a.push_back("--time=" + (opt.slurm.time.empty() ? slurm_time(limit) : opt.slurm.time));
  if (!opt.slurm.partition.empty()) a.push_back("--partition=" + opt.slurm.partition);
  if (!opt.slurm.account.empty()) a.push_back("--account=" + opt.slurm.account);
  if (!opt.slurm.qos.empty()) a.push_back("--qos=" + opt.slurm.qos);
  if (!opt.slurm.mem.empty()) a.push_back("--mem=" + opt.slurm.mem);
  a.push_back("--signal=B:USR1@" + std::to_string(signal_margin(limit)));
  a.push_back("--requeue");
  a.push_back("--open-mode=append");
  a.push_back("--output=" + (root / "slurm" / "task_%A_%a.out").string());
  a.push_back("--chdir=" + root.string());
  for (const auto& e : opt.slurm.extra) a.push_back(e);
  return a;
}

namespace {

class Driver {
 public:
  Driver(const Grid& g, const std::vector<Job>& jobs, const Store& store, const SlurmOptions& opt)
      : g_(g), jobs_(jobs), root_(fs::absolute(store.root).lexically_normal()), opt_(opt), view_(g.name, opt.progress) {}

  SlurmResult run() {
    rec_ = read_record_file(root_);
    rec_.job_name = slurm_job_name(g_);
    rec_.cancelled.clear();  // a new `campaign run` continues what a cancel stopped
    query(true);
    adopt_submitting(rec_, root_, queue_);
    write_record_file(root_, rec_);
    reattach_event();
    bool first = true;
    for (;;) {
      const std::vector<const Job*> todo = judge(first);
      first = false;
      if (g_stop) break;
      if (!todo.empty() && !cancelled_) {
        submit(todo);
        query(true);
        continue;  // judge again with the new array in the queue
      }
      if (opt_.detach) break;
      if (live_ == 0) break;
      view_.update(counts_);
      sleep_poll();
      if (g_stop) break;
      query(false);
      const SubmissionRecord now = read_record_file(root_);
      if (!now.cancelled.empty() && !cancelled_) {
        cancelled_ = true;
        rec_.cancelled = now.cancelled;
        view_.event("cancelled by `campaign cancel` at " + now.cancelled + "; waiting for the tasks to end");
      }
    }
    view_.finish();
    res_.signal = g_stop;
    res_.cancelled = cancelled_;
    res_.done = counts_.done;
    res_.failed = static_cast<int>(res_.failures.size());
    res_.not_finished = static_cast<int>(jobs_.size()) - res_.done - res_.failed;
    return res_;
  }

 private:
  void query(bool must) {
    std::string err;
    auto q = squeue_tasks(rec_.job_name, &err);
    if (!q) {
      if (must) throw SlurmError(err);
      if (!squeue_failing_) view_.event("warning: " + err + " (keeps trying; nothing is submitted meanwhile)");
      squeue_failing_ = true;
      return;
    }
    if (squeue_failing_) view_.event("squeue answers again");
    squeue_failing_ = false;
    queue_ = *q;
    tasks_ = by_task(queue_);
  }

  // Says which recorded arrays Slurm still has tasks of: this run watches them.
  void reattach_event() {
    std::map<std::string, int> live;
    for (const auto& s : rec_.submissions)
      if (s.state == "submitted")
        for (const auto& t : queue_)
          if (t.array_job_id == s.array_job_id && slurm_state_live(t.state)) ++live[s.array_job_id];
    for (const auto& [a, n] : live)
      view_.event("reattached to array " + a + " (" + std::to_string(n) + " tasks queued or running)");
  }

  // Fills in from sacct the tasks squeue no longer knows (accounting may lag or be absent).
  void ask_sacct(const std::string& array_id) {
    if (sacct_asked_.count(array_id)) return;
    sacct_asked_.insert(array_id);
    for (const auto& t : sacct_tasks({array_id}))
      if (!tasks_.count({t.array_job_id, t.index})) tasks_[{t.array_job_id, t.index}] = t;
  }

  std::string describe(const SlurmTask& t) const {
    std::string s = t.state;
    if (!t.reason.empty()) s += " (" + t.reason + ")";
    if (!t.exit_code.empty() && t.exit_code != "0:0") s += " exit " + t.exit_code;
    if (!t.node.empty()) s += " on " + t.node;
    return s;
  }

  // Decides every job from Slurm's state of its newest task and its folder; returns those to
  // submit. Counts for the live line as it goes.
  std::vector<const Job*> judge(bool first) {
    std::vector<const Job*> todo;
    counts_ = ProgressCounts{};
    counts_.total = static_cast<int>(jobs_.size());
    live_ = 0;
    res_.failures.clear();
    const long now = now_epoch();
    for (const Job& j : jobs_) {
      const fs::path dir = root_ / "jobs" / j.id;
      int idx = -1;
      const Submission* s = rec_.newest_for(j.id, &idx);
      const SlurmTask* t = nullptr;
      std::string task_name;
      if (s && s->state == "submitted") {
        task_name = s->array_job_id + "_" + std::to_string(idx);
        auto it = tasks_.find({s->array_job_id, idx});
        if (it == tasks_.end()) {
          ask_sacct(s->array_job_id);
          it = tasks_.find({s->array_job_id, idx});
        }
        if (it != tasks_.end()) t = &it->second;
      }
      // Not visible yet right after sbatch, or squeue not answering: as queued.
      const bool young = s && s->state == "submitted" && !t && now - submitted_at(*s) < 60;
      const bool live = (t && slurm_state_live(t->state)) || young || (s && squeue_failing_);
      if (live) {
        ++live_;
        const std::string st = t ? t->state : "PENDING";
        if (st == "RUNNING" || st == "COMPLETING")
          counts_.running.push_back({j.id, read_status(dir).progress});
        else
          ++counts_.pending;
        std::string line;
        if (st == "RUNNING") {
          line = "start " + j.id + " (task " + task_name + (t && !t->node.empty() ? " on " + t->node : "") + ") " +
                 j.describe();
        } else if (last_[j.id] == "RUNNING") {  // back in the queue: requeued (time limit, preemption)
          const JobRecord r = read_record(dir);
          const std::string why = r.history.empty() || !r.history.back().is_object()
                                      ? std::string()
                                      : r.history.back().value("reason", "");
          line = "requeued " + j.id + " (task " + task_name + (t && !t->reason.empty() ? ", " + t->reason : "") + ")" +
                 (why.empty() ? "" : ": " + why);
        }
        note(j.id, line, st);
        continue;
      }
      // Slurm no longer runs its task: a folder saying `running` is stale unless sph holds it here.
      Inspection in = inspect_job(dir, 0.0);
      if (in.found == Found::live) {  // sph is running it outside this campaign's tasks
        ++live_;
        counts_.running.push_back({j.id, in.status.progress});
        continue;
      }
      const bool slurm_cancelled = t && t->state.rfind("CANCELLED", 0) == 0;
      if (s && s->state == "submitted" && in.found != Found::done) {
        if (ended_without_word(in.record, task_name)) {
          record_silent_end(j, dir, in.record, task_name, t, slurm_cancelled || cancelled_);
          in = inspect_job(dir, 0.0);
        }
      }
      switch (in.found) {
        case Found::done:
          ++counts_.done;
          note(j.id, "done  " + j.id + " " + j.describe(), "done");
          break;
        case Found::failed: {
          JobRecord r = in.record;
          if (first && opt_.retry_failed && r.failures > 0) {
            r.failures = 0;
            write_record(dir, r);
          }
          const std::string err = !in.status.error.empty() ? in.status.error : r.last_error;
          if (r.failures <= opt_.retries && !cancelled_) {
            note(j.id, "failed " + j.id + " (attempt " + std::to_string(r.attempts) + ", retrying): " + err, "retry" + std::to_string(r.attempts));
            todo.push_back(&j);
          } else {
            std::string msg = err;
            if (t) msg += " [Slurm task " + task_name + " " + describe(*t) + "]";
            const std::string tail = tail_lines(dir / "sph.out", 3);
            if (!tail.empty()) msg += "\n    sph.out ends:\n      " + indent(tail);
            res_.failures.emplace_back(j.id, msg);
            note(j.id, "failed " + j.id + ": " + err, "failed");
          }
          break;
        }
        case Found::interrupted:
        case Found::stale:
        case Found::fresh:
        case Found::live:
          if (cancelled_ || (slurm_cancelled && !first)) {
            note(j.id, "cancelled " + j.id + (t ? " (task " + task_name + " " + t->state + ")" : ""), "cancelled");
          } else {
            todo.push_back(&j);
          }
          break;
      }
    }
    counts_.failed = static_cast<int>(res_.failures.size());
    counts_.pending += static_cast<int>(todo.size());
    return todo;
  }

  static std::string indent(std::string s) {
    s = trim(s);
    std::string out;
    for (char c : s) out += c == '\n' ? std::string("\n      ") : std::string(1, c);
    return out;
  }

  static long submitted_at(const Submission& s) {
    std::tm tm{};
    if (!strptime(s.submitted.c_str(), "%Y-%m-%dT%H:%M:%SZ", &tm)) return 0;
    return static_cast<long>(timegm(&tm));
  }

  // The job's newest attempt is not this task's finished one: the task was killed before it
  // could write its end, or never started.
  static bool ended_without_word(const JobRecord& r, const std::string& task_name) {
    if (r.history.empty() || !r.history.back().is_object()) return true;
    const auto& h = r.history.back();
    if (h.value("slurm_job", "") != task_name) return true;
    return !h.contains("ended");
  }

  void record_silent_end(const Job& j, const fs::path& dir, JobRecord r, const std::string& task_name,
                         const SlurmTask* t, bool cancelled) {
    const bool started = !r.history.empty() && r.history.back().is_object() &&
                         r.history.back().value("slurm_job", "") == task_name;
    if (!started) {
      nlohmann::json h;
      ++r.attempts;
      h["attempt"] = r.attempts;
      h["backend"] = "slurm";
      h["slurm_job"] = task_name;
      h["command"] = "none";
      r.history.push_back(h);
    }
    auto& h = r.history.back();
    std::string why = t ? describe(*t) : "gone from Slurm's queue (no accounting to ask)";
    h["ended"] = t && !t->end.empty() ? t->end : iso_now();
    if (t) {
      h["slurm_state"] = t->state;
      if (!t->node.empty()) h["node"] = t->node;
      if (!t->exit_code.empty()) h["slurm_exit"] = t->exit_code;
    }
    if (cancelled) {
      h["state"] = "interrupted";
      h["reason"] = "cancelled in Slurm: " + why;
      write_record(dir, r);
      write_status(dir, "interrupted", r, "");
      return;
    }
    std::string err = "Slurm task " + task_name + (started ? " ended " : " never ran sph: ") + why + " without a result";
    const std::string log = tail_lines(root_ / "slurm" / ("task_" + task_name + ".out"), 2);
    if (!trim(log).empty()) err += "; its log ends: " + indent(log);
    h["state"] = "failed";
    h["reason"] = err;
    h["error"] = err;
    ++r.failures;
    r.last_error = err;
    write_record(dir, r);
    write_status(dir, "failed", r, err);
    (void)j;
  }

  // One event line per change of a job's state.
  void note(const std::string& id, const std::string& line, const std::string& state) {
    auto& last = last_[id];
    if (last == state) return;
    last = state;
    if (!line.empty()) view_.event(line);
  }

  void submit(const std::vector<const Job*>& todo) {
    const SubmissionRecord on_disk = read_record_file(root_);
    if (!on_disk.cancelled.empty()) {  // `campaign cancel` ran since this driver last looked
      cancelled_ = true;
      rec_.cancelled = on_disk.cancelled;
      return;
    }
    Submission s;
    for (const auto& x : rec_.submissions) s.n = std::max(s.n, x.n);
    ++s.n;
    std::random_device rd;
    char tok[64];
    std::snprintf(tok, sizeof tok, "s%d-%08x", s.n, static_cast<unsigned>(rd()));
    s.token = tok;
    s.state = "submitting";
    for (const Job* j : todo) s.tasks.push_back(j->id);
    const fs::path script = root_ / "slurm" / ("s" + std::to_string(s.n) + ".sbatch");
    const int T = std::max(1, opt_.slurm.cpus_per_task);
    std::string text = "#!/bin/bash\n";
    text += "# Array of campaign '" + g_.name + "', submission " + std::to_string(s.n) + " (" +
            std::to_string(todo.size()) + " jobs), written by `campaign run --backend slurm`;\n";
    text += "# task i runs job tasks[i] of submission " + s.token + " in " + record_path(root_).string() + ".\n";
    text += "exec " + sh_quote(opt_.campaign) + " slurm-task " + sh_quote(root_.string()) + " " + sh_quote(s.token) +
            " \"$SLURM_ARRAY_TASK_ID\" --sph " + sh_quote(opt_.sph) + " --threads " + std::to_string(T) + "\n";
    write_text_atomic(script, text);
    std::error_code ec;
    fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add, ec);
    s.command = sbatch_args(opt_, rec_.job_name, comment_for(root_, s.token), root_, static_cast<int>(todo.size()));
    s.command.push_back(script.string());
    rec_.submissions.push_back(s);
    write_record_file(root_, rec_);  // before sbatch: a driver dying inside it finds the array by the comment
    const CommandResult c = run_command(s.command, 120.0);
    Submission& r = rec_.submissions.back();
    const std::string id = trim(c.out.substr(0, c.out.find(';')));
    if (c.exit != 0 || !all_digits(id)) {
      r.state = "failed";
      r.error = c.message();
      write_record_file(root_, rec_);
      throw SlurmError("sbatch failed (nothing submitted): " + c.message());
    }
    r.state = "submitted";
    r.array_job_id = id;
    r.submitted = iso_now();
    write_record_file(root_, rec_);
    res_.submitted += static_cast<int>(todo.size());
    if (res_.array_job_id.empty()) res_.array_job_id = id;
    view_.event("submitted array " + id + ": " + std::to_string(todo.size()) + " tasks" +
                (opt_.throttle > 0 ? ", " + std::to_string(opt_.throttle) + " at a time" : "") + ", " +
                std::to_string(T) + " CPUs each (" + script.string() + ")");
  }

  void sleep_poll() {
    const double until = monotonic_seconds() + opt_.poll_s;
    while (!g_stop && monotonic_seconds() < until) {
      view_.update(counts_);
      usleep(100000);
    }
  }

  const Grid& g_;
  const std::vector<Job>& jobs_;
  fs::path root_;
  SlurmOptions opt_;
  ProgressView view_;
  SubmissionRecord rec_;
  std::vector<SlurmTask> queue_;
  TaskMap tasks_;
  std::set<std::string> sacct_asked_;
  std::map<std::string, std::string> last_;
  ProgressCounts counts_;
  SlurmResult res_;
  int live_ = 0;
  bool cancelled_ = false, squeue_failing_ = false;
};

}  // namespace

SlurmResult run_slurm(const Grid& g, const std::vector<Job>& jobs, const Store& store, const SlurmOptions& opt) {
  g_stop = 0;
  StopSignalGuard guard(on_stop);
  for (const Job& j : jobs) prepare_job_dir(store, j);
  return Driver(g, jobs, store, opt).run();
}

int cancel_slurm(const Store& store, std::FILE* out) {
  const fs::path root = fs::absolute(store.root).lexically_normal();
  SubmissionRecord rec = read_record_file(root);
  if (rec.submissions.empty()) {
    std::fprintf(out, "nothing was submitted to Slurm for %s\n", root.string().c_str());
    return 0;
  }
  std::string err;
  const auto q = squeue_tasks(rec.job_name, &err);
  if (!q) throw SlurmError(err);
  if (adopt_submitting(rec, root, *q)) write_record_file(root, rec);
  std::set<std::string> ours, live;
  std::map<std::string, int> live_tasks;
  for (const auto& s : rec.submissions)
    if (s.state == "submitted") ours.insert(s.array_job_id);
  for (const auto& t : *q)
    if (ours.count(t.array_job_id) && slurm_state_live(t.state)) {
      live.insert(t.array_job_id);
      ++live_tasks[t.array_job_id];
    }
  rec.cancelled = iso_now();
  write_record_file(root, rec);  // first: a watching driver must not submit them again
  if (live.empty()) {
    std::fprintf(out, "no array of %s is queued or running in Slurm\n", root.string().c_str());
    return 0;
  }
  std::vector<std::string> args{"scancel"};
  args.insert(args.end(), live.begin(), live.end());
  const CommandResult c = run_command(args, 120.0);
  if (c.exit != 0) throw SlurmError("scancel failed: " + c.message());
  for (const auto& a : live)
    std::fprintf(out, "cancelled array %s (%d tasks queued or running); the jobs keep their checkpoints, `campaign run` "
                 "submits what is left\n", a.c_str(), live_tasks[a]);
  return static_cast<int>(live.size());
}

std::map<std::string, SlurmView> slurm_status(const Store& store, std::string* note) {
  std::map<std::string, SlurmView> out;
  const fs::path root = fs::absolute(store.root).lexically_normal();
  if (!has_record(root)) return out;
  const SubmissionRecord rec = read_record_file(root);
  std::string err;
  const auto q = squeue_tasks(rec.job_name, &err);
  if (!q) {
    if (note) *note = err + " (Slurm states not shown)";
    return out;
  }
  const TaskMap tasks = by_task(*q);
  std::set<std::string> ids;
  for (const auto& s : rec.submissions)
    for (const auto& id : s.tasks) ids.insert(id);
  for (const auto& id : ids) {
    int idx = -1;
    const Submission* s = rec.newest_for(id, &idx);
    if (!s || s->state != "submitted") continue;
    SlurmView v;
    v.text = s->array_job_id + "_" + std::to_string(idx);
    const auto it = tasks.find({s->array_job_id, idx});
    if (it != tasks.end()) {
      v.state = it->second.state;
      v.text += " " + it->second.state;
      if (!it->second.reason.empty() && it->second.state == "PENDING") v.text += " (" + it->second.reason + ")";
      if (!it->second.node.empty() && it->second.state != "PENDING") v.text += " on " + it->second.node;
    } else {
      v.text += " ended";
    }
    out[id] = v;
  }
  if (note && !rec.cancelled.empty()) *note = "cancelled by `campaign cancel` at " + rec.cancelled;
  return out;
}

}  // namespace isph::campaign
