// A small process pool: runs child processes (posix_spawn), at most `jobs` at a time, each with
// its stdout and stderr going to files, and reports each one's exit as it happens. No threads:
// the calling thread waits on the children (pidfd + poll, so a finished child is noticed at once
// and a periodic tick can redraw a progress line).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace iceplan {

struct ProcessSpec {
  std::string program;            // a path (not looked up on PATH)
  std::vector<std::string> args;  // argv[1..]
  std::string stdout_path;        // created or truncated; "" = /dev/null
  std::string stderr_path;
  // Set in the child's environment unless the parent's environment already has them.
  std::vector<std::pair<std::string, std::string>> default_env;
};

struct ProcessResult {
  bool started = false;
  std::string start_error;  // why it could not be started (no such program, ...)
  int exit_code = -1;       // when it exited normally
  int signal = 0;           // when a signal ended it (then exit_code is -1)
  double wall_s = 0.0;      // from spawn to exit
};

// The start_error of a spec not started because of a stop request.
inline constexpr const char* kInterruptedStartError = "interrupted";

struct PoolCallbacks {
  // Called once for every spec when its turn comes (before it is spawned, or before it is
  // reported interrupted), and always before that spec's on_finish.
  std::function<void(std::size_t index)> on_start;
  std::function<void(std::size_t index, const ProcessResult& result)> on_finish;
  std::function<void()> on_tick;  // every tick_s while children run
  // Polled between waits (a signal handler's flag): once true, no further child is started
  // (each unstarted one is reported finished with start_error "interrupted"), and every running
  // child is sent SIGTERM once and reaped as usual.
  std::function<bool()> stop_requested;
  double tick_s = 0.25;
};

// Starts the specs in index order, at most `jobs` (>= 1) at once, and waits for all of them.
// Returns the results by index; a spec that cannot be started is a result, not an exception.
std::vector<ProcessResult> run_processes(const std::vector<ProcessSpec>& specs, int jobs,
                                         const PoolCallbacks& callbacks = {});

// The last `max_bytes` of a file (starting at a line boundary when one is near), "" if absent.
std::string read_file_tail(const std::string& path, std::size_t max_bytes);

}  // namespace iceplan
