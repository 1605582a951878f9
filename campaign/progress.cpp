#include "campaign/progress.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <ctime>

namespace isph::campaign {

double monotonic_seconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

std::string format_duration(double s) {
  if (!(s >= 0.0) || !std::isfinite(s)) return "--";
  char buf[32];
  const long t = std::lround(s);
  if (t < 60)
    std::snprintf(buf, sizeof buf, "%ld s", t);
  else if (t < 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  return buf;
}

ProgressView::ProgressView(std::string campaign, int mode, std::FILE* out) : campaign_(std::move(campaign)), out_(out) {
  if (mode < 0) {
    live_ = isatty(fileno(out_));
    plain_ = !live_;
  } else {
    plain_ = mode == 1;
  }
  last_plain_ = monotonic_seconds();
}

ProgressView::~ProgressView() { finish(); }

std::string ProgressView::summary(const ProgressCounts& c, bool live) const {
  std::string s = campaign_ + ": " + std::to_string(c.done) + "/" + std::to_string(c.total) + " done, " +
                  std::to_string(c.running.size()) + " running";
  if (!c.running.empty()) {
    s += " (";
    for (std::size_t i = 0; i < c.running.size(); ++i) {
      char buf[48];
      std::snprintf(buf, sizeof buf, "%s%.6s %.0f%%", i ? ", " : "", c.running[i].id.c_str(),
                    100.0 * c.running[i].progress);
      s += buf;
      if (live && i == 3 && c.running.size() > 4) {
        s += ", ...";
        break;
      }
    }
    s += ")";
  }
  s += ", " + std::to_string(c.failed) + " failed, " + std::to_string(c.pending) + " pending";
  s += ", ETA " + format_duration(c.eta_s);
  return s;
}

void ProgressView::clear_line() {
  if (live_ && drawn_) {
    std::fputs("\r\x1b[K", out_);
    drawn_ = false;
  }
}

void ProgressView::event(const std::string& line) {
  if (!live_ && !plain_) return;
  clear_line();
  std::time_t t = std::time(nullptr);
  std::tm tm{};
  localtime_r(&t, &tm);
  char ts[16];
  std::strftime(ts, sizeof ts, "%H:%M:%S", &tm);
  std::fprintf(out_, "[%s] %s\n", ts, line.c_str());
  if (live_) {
    std::fputs(summary(last_, true).c_str(), out_);
    drawn_ = true;
  }
  std::fflush(out_);
}

void ProgressView::update(const ProgressCounts& c) {
  last_ = c;
  const double now = monotonic_seconds();
  if (live_) {
    if (now - last_draw_ < 0.25) return;
    last_draw_ = now;
    clear_line();
    std::string s = summary(c, true);
    // One terminal line: no wrapping (COLUMNS when the shell exports it, else 120).
    std::size_t width = 120;
    if (const char* cols = std::getenv("COLUMNS")) width = std::max(40, std::atoi(cols)) - 1;
    if (s.size() > width) s = s.substr(0, width - 3) + "...";
    std::fputs(s.c_str(), out_);
    drawn_ = true;
    std::fflush(out_);
  } else if (plain_ && now - last_plain_ >= 30.0) {
    last_plain_ = now;
    std::fprintf(out_, "%s\n", summary(c, false).c_str());
    std::fflush(out_);
  }
}

void ProgressView::finish() {
  if (live_ && drawn_) {
    std::fputs("\r\x1b[K", out_);
    drawn_ = false;
    std::fflush(out_);
  }
}

}  // namespace isph::campaign
