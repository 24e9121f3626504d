// solver.starts: k starts of one scenario, each an `iceplan solve` child process writing into a
// private temporary directory, at most `jobs` at a time, and the best plan kept. Start 0 is the
// scenario's own initial guess, start i >= 1 the turn of alternative_start_heading_change_rad(i)
// (src/nlp/initial_guess.hpp). Processes, not threads: Ipopt with MUMPS is not trusted to be
// thread-safe, and a start that crashes takes only itself down.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "iceplan/scenario.hpp"
#include "output/summary_json.hpp"

namespace iceplan {

struct MultiStartRequest {
  std::string program;  // the iceplan executable (current_executable())
  std::string scenario_path;
  std::vector<std::string> overrides;  // the parent's --set texts, as given
  InitialGuessKind initial_guess = InitialGuessKind::kStraight;  // the scenario's, for start 0
  int starts = 1;                                                // 1 .. kMaxSolverStarts
  int jobs = 1;                                                  // children at a time, >= 1
  bool quiet = true;  // the children's --quiet (their Ipopt logs)
  double overflight_radius_m = 0.0;
  std::function<bool()> stop_requested;  // the process pool's
};

struct MultiStartResult {
  std::vector<StartOutcome> starts;  // by index
  int kept = -1;                     // choose_start's pick; -1 when no start wrote outputs
  bool interrupted = false;          // a stop was requested: nothing is kept
  double wall_time_s = 0.0;
  // The kept start's output files, summary.json with the starts record added, by name.
  std::vector<std::pair<std::string, std::string>> files;
  std::string kept_stdout;  // what the kept start printed
  std::string kept_stderr;
};

// The start to keep: the lowest objective among those that passed, the lowest index of equal
// ones (the same file gives the same plan); when none passed, the lowest index that reported a
// status (start 0 unless it crashed), as a single failed solve would; -1 when none did.
int choose_start(const std::vector<StartOutcome>& starts);

// Runs the starts and collects the kept one's files. The temporary directory is removed before
// it returns.
MultiStartResult run_multi_start(const MultiStartRequest& request);

}  // namespace iceplan
