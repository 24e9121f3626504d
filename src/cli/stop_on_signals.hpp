// SIGINT and SIGTERM as a request to stop, for the commands that run child processes.
#pragma once

#include <signal.h>

#include <csignal>

namespace iceplan::cli {

// While alive, SIGINT and SIGTERM (Ctrl-C, Slurm's time limit, kill) ask the command to
// stop instead of killing it: no new child process starts, running ones get SIGTERM (the
// process pool's stop_requested), and what finished is still recorded. The previous handlers come
// back when it goes.
class StopOnSignals {
 public:
  StopOnSignals() {
    struct sigaction action {};
    action.sa_handler = [](int) { flag_ = 1; };
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previous_int_);
    sigaction(SIGTERM, &action, &previous_term_);
  }
  ~StopOnSignals() {
    sigaction(SIGINT, &previous_int_, nullptr);
    sigaction(SIGTERM, &previous_term_, nullptr);
  }
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;
  static bool requested() { return flag_ != 0; }

 private:
  static inline volatile std::sig_atomic_t flag_ = 0;
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

}  // namespace iceplan::cli
