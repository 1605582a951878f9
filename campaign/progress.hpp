#pragma once
// What `campaign run` shows while it works: on a terminal one live line (jobs done, running
// with their progress, failed, pending, overall ETA) with events printed above it; elsewhere
// (a log file, a batch job) plain lines for each event and a summary line every 30 s.
#include <cstdio>
#include <string>
#include <vector>

namespace isph::campaign {

// 42 s, 3:07, 1:02:03; "--" for a negative (unknown) duration.
std::string format_duration(double seconds);

struct RunningJob {
  std::string id;
  double progress = 0.0;  // 0..1
};

struct ProgressCounts {
  int total = 0, done = 0, failed = 0, pending = 0;
  std::vector<RunningJob> running;
  double eta_s = -1.0;    // < 0: unknown
};

class ProgressView {
 public:
  // mode: -1 live line when stderr is a terminal, plain lines otherwise; 0 nothing; 1 plain.
  ProgressView(std::string campaign, int mode, std::FILE* out = stderr);
  ~ProgressView();
  ProgressView(const ProgressView&) = delete;
  ProgressView& operator=(const ProgressView&) = delete;

  void event(const std::string& line);
  void update(const ProgressCounts& c);  // cheap to call often: redraws at most 4 times a second
  void finish();                         // ends the live line

 private:
  std::string summary(const ProgressCounts& c, bool live) const;
  void clear_line();

  std::string campaign_;
  std::FILE* out_;
  bool live_ = false, plain_ = false, drawn_ = false;
  double last_draw_ = -1e9, last_plain_ = 0.0;
  ProgressCounts last_;
};

double monotonic_seconds();

}  // namespace isph::campaign
