// Batch comparison: a sweep (a base scenario and axes of values) expands into runs, each run is
// `iceplan solve BASE --set ...` in its own process, and the runs' summary.json files become one
// table on one yardstick (summary.csv, summary.md). Shards of a sweep run on different machines
// and merge into the table the whole sweep would have given.
//
// Sweep file (YAML; paths relative to the sweep file):
//   base: ../thesis/b06_quadratic_4targets_exact.yaml   # the scenario every run starts from
//   output: out/sweeps/objectives_4targets              # optional; relative to the working dir
//   set: {solver.max_iter: 500}                         # optional; every run, before the axes
//   axes:                                               # the runs: their cartesian product
//     objective.kind: [quadratic, norm, {kind: exponential, exponential_k: 0.01, label: exp01}]
//     horizon.segments: [30, 60]                        # any key path of the scenario
//     targets: {t1: [{name: a, north_m: 100, east_m: 100}], t2: [...]}  # named alternatives
//   overflight_radius_m: 5.0                            # optional; the yardstick's radius
//   sort: uncertainty_integral_total_s                  # optional; summary.md's default order
//
// An axis is a list of scalar values (labelled as written) or a map of named alternatives of
// any YAML value. On an `objective.kind` axis each run takes its weights from the scenario's
// `objective.weights_by_kind` (thesis typical weights by default) unless the entry, a map
// {kind, weights, exponential_k, label}, gives them.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "iceplan/report.hpp"
#include "iceplan/scenario.hpp"
#include "iceplan/summary.hpp"  // StartOutcome

namespace iceplan {

// Where a piece of the sweep was written, for error messages (line, column 1-based; 0: unknown).
struct SweepLocation {
  std::string key;  // e.g. "axes.horizon.segments[1]"
  int line = 0;
  int column = 0;
};

struct AxisValue {
  std::string label;                // in the folder name and the summary's axis column
  std::vector<Override> overrides;  // what the value means, as --set overrides
  bool gives_weights = false;       // objective.kind axis: the entry sets objective.weights
  // `uavs` axis (1 .. kMaxTeamUavs): the base's `uav:` launched this many times from its start,
  // as a team (uav-1, uav-2, ...; the sweep's `separation_m`); 0 on any other axis.
  int team_size = 0;
  SweepLocation where;
};

struct Axis {
  std::string key_path;           // "objective.kind", "horizon.segments", "targets"
  std::string name;               // the column and folder-name label: "kind", "segments", "targets"
  std::vector<AxisValue> values;  // non-empty; distinct labels
  SweepLocation where;

  bool is_objective_kind() const { return key_path == "objective.kind"; }
  bool is_team_size() const { return key_path == "uavs"; }
};

struct SweepSetting {
  Override value;
  SweepLocation where;
};

struct Sweep {
  std::string file;        // the sweep file; for the --objectives form, the scenario file
  std::string base;        // the base scenario, as a path usable from the working directory
  std::string output_dir;  // "" when the file names none
  std::vector<SweepSetting> settings;  // `set:`: every run, before the axes
  std::vector<Axis> axes;              // file order
  double overflight_radius_m = kDefaultOverflightRadius_m;
  std::string sort_metric;    // "" = by run
  double separation_m = 0.0;  // `separation_m`: the teams of a `uavs` axis
};

// True when the file's top level has a `base:` or `axes:` key (a sweep), false otherwise.
bool is_sweep_file(const std::string& path);

// Reads a sweep file's structure; the values themselves are checked by expand_sweep().
// Throws ScenarioError naming the file, line, column and key.
Sweep load_sweep(const std::string& path);

// "all" or a comma-separated list of kinds ("quadratic,norm"); ScenarioError otherwise.
std::vector<ObjectiveKind> parse_objective_kinds(const std::string& text);

// The short form `iceplan batch SCENARIO --objectives all`: one objective.kind axis.
Sweep objectives_sweep(const std::string& scenario_path, const std::vector<ObjectiveKind>& kinds);

// Puts (or replaces) an objective.kind axis first in the sweep.
void set_objective_axis(Sweep& sweep, const std::vector<ObjectiveKind>& kinds);

// `--shard i/n`: run r belongs to shard i when r % n == i - 1 (runs numbered from 0).
struct Shard {
  int index = 1;  // 1..count
  int count = 1;
  bool contains(int run) const { return run % count == index - 1; }
};
Shard parse_shard(const std::string& text);  // "i/n"; InputError otherwise

struct SweepRun {
  int index = 0;     // in the cartesian product, file order, the last axis varying fastest
  std::string name;  // folder name: "kind=norm_segments=60_targets=t4"
  std::vector<std::string> labels;  // per axis
  std::vector<Override> overrides;  // iceplan solve's --set, in order
  // As the validated scenario has them:
  ObjectiveKind kind = ObjectiveKind::kUncertainty;
  Weights weights;
  HessianMode hessian = HessianMode::kExact;
  int segments = 0;
  double segment_length_s = 0.0;
  std::vector<std::string> target_names;
  std::vector<std::string> zone_names;
  bool has_vessel = false;
};

// The cartesian product of the axes, every run validated by loading the base scenario with its
// overrides (`extra`, e.g. from the command line, applied last). A bad value throws
// ScenarioError pointing at the sweep file's line and key. Order of a run's overrides: the
// sweep's `set:`, the weights of its objective kind, the axes, `extra`.
std::vector<SweepRun> expand_sweep(const Sweep& sweep, const std::vector<Override>& extra = {});

// iceplan solve's arguments (after the program) for one run.
std::vector<std::string> solve_arguments(const Sweep& sweep, const SweepRun& run,
                                         const std::string& run_dir);

// ---------------------------------------------------------------------------------------------
// Running a batch.

struct BatchOptions {
  std::string executable;  // the iceplan binary to run as `iceplan solve`
  std::string out_dir;
  int jobs = 1;
  Shard shard;
  std::string sort_metric;  // "" = the sweep's, else by run
  // Polled while runs go (the CLI's SIGINT/SIGTERM flag): once true, no further run starts,
  // running ones get SIGTERM, and the summary of what finished is written (interrupted runs
  // are rows with start_error "interrupted"), so a cut-short batch can still be merged.
  std::function<bool()> stop_requested;
};

// What happened to one run, as the batch saw it (RUNDIR/run.json).
struct RunRecord {
  int exit_code = -1;
  int signal = 0;           // the signal that ended it, 0 if none
  std::string start_error;  // it could not be started
  double wall_ms = 0.0;     // from start to exit, process start and file writing included
  std::string stderr_tail;  // the end of RUNDIR/stderr.txt
};

enum class RunOutcome { kSolved, kFailed, kError, kCrashed, kInterrupted };
const char* to_string(RunOutcome outcome);  // solved | failed | error | crashed | interrupted

struct BatchProgress {
  int done = 0;
  int total = 0;
  int failed = 0;  // done and not solved
  int running = 0;
  double elapsed_s = 0.0;
  const SweepRun* run = nullptr;  // the run that just finished; nullptr on a periodic tick
  const RunRecord* record = nullptr;
  std::optional<RunOutcome> outcome;
  std::string status;  // the finished run's Ipopt status (its summary.json), "" if none
};

struct BatchResult {
  int runs = 0;  // in this shard
  int solved = 0;
  double wall_s = 0.0;
  std::vector<std::string> written;  // summary files
};

// `metric` (a summary column; COLUMN:desc for descending; "" = the sweep's sort, else run) is
// one the batch's summary will have; InputError listing the columns otherwise.
void check_sort_metric(const Sweep& sweep, const std::vector<SweepRun>& runs,
                       const std::string& metric);

// Runs the shard's runs (`jobs` processes at a time). First it checks OUT and every run folder
// (InputError, nothing emptied, when one holds someone else's files), empties the run folders,
// writes OUT/batch.json and removes a previous summary; then OUT/RUN/... for each run as it
// ends; last OUT/summary.csv and OUT/summary.md (docs/outputs.md, "iceplan batch").
BatchResult run_batch(const Sweep& sweep, const std::vector<SweepRun>& runs,
                      const BatchOptions& options,
                      const std::function<void(const BatchProgress&)>& progress = {});

// `iceplan batch merge DIR... --out OUT`: the shards' runs copied into OUT and one summary
// written there, exactly as the unsharded batch would have. InputError when the directories
// are not shards of one sweep, a run is in two of them, or (unless allow_partial) runs are
// missing.
struct MergeOptions {
  std::string out_dir;
  std::string sort_metric;  // "" = the shards'
  bool allow_partial = false;
};
BatchResult merge_batches(const std::vector<std::string>& dirs, const MergeOptions& options);

// solver.starts (iceplan solve): k starts of one scenario, each an `iceplan solve` child process
// writing into a private temporary directory, at most `jobs` at a time, and the best plan kept.
// Start 0 is the scenario's own initial guess, start i >= 1 the turn of
// alternative_start_heading_change_rad(i) (src/nlp/initial_guess.hpp). Processes, not threads:
// Ipopt with MUMPS is not trusted to be thread-safe, and a start that crashes takes only itself
// down.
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
  int kept = -1;             // the kept start (batch/multi_start.hpp); -1: none wrote outputs
  bool interrupted = false;  // a stop was requested: nothing is kept
  double wall_time_s = 0.0;
  // The kept start's output files, summary.json with the starts record added, by name.
  std::vector<std::pair<std::string, std::string>> files;
  std::string kept_stdout;  // what the kept start printed
  std::string kept_stderr;
};

// Runs the starts and collects the kept one's files. The temporary directory is removed before
// it returns.
MultiStartResult run_multi_start(const MultiStartRequest& request);

// This program's own executable (/proc/self/exe), for re-running it as a child.
std::string current_executable();

// The CPUs this process may run on (its affinity mask, as Slurm and taskset restrict it).
int available_cpus();

// "SIGSEGV" for 11, "signal 99" for what has no name.
std::string signal_name(int signal);

}  // namespace iceplan
