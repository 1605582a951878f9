#pragma once
// While a campaign driver runs: SIGINT and SIGTERM go to its stop handler, SIGPIPE is
// ignored (a closed terminal must not kill it), and the previous dispositions come back when
// the guard goes. No SA_RESTART, so a sleep in the driver's loop wakes up on the signal.
#include <csignal>

namespace isph::campaign {

class StopSignalGuard {
 public:
  explicit StopSignalGuard(void (*handler)(int)) {
    struct sigaction sa {};
    sa.sa_handler = handler;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
    struct sigaction ign {};
    ign.sa_handler = SIG_IGN;
    sigaction(SIGPIPE, &ign, &old_pipe_);
  }
  ~StopSignalGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
    sigaction(SIGPIPE, &old_pipe_, nullptr);
  }
  StopSignalGuard(const StopSignalGuard&) = delete;
  StopSignalGuard& operator=(const StopSignalGuard&) = delete;

 private:
  struct sigaction old_int_ {}, old_term_ {}, old_pipe_ {};
};

}  // namespace isph::campaign
