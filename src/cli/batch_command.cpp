// `iceplan batch` (run a sweep, each run a child `iceplan solve`) and `iceplan batch merge`.
#include <fmt/format.h>
#include <signal.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/positive_option.hpp"
#include "cli/stop_on_signals.hpp"
#include "iceplan/batch.hpp"
#include "iceplan/errors.hpp"
#include "iceplan/writers.hpp"
#include "text.hpp"

namespace iceplan::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kBatchFooter = R"(
A sweep file (YAML, *.sweep.yaml) names a base scenario and axes; the runs are the cartesian
product of the axes in file order (the last axis varies fastest), numbered from 0:
  base: ../thesis/b06_quadratic_4targets_exact.yaml    # relative to the sweep file
  output: out/sweeps/objectives_4targets               # default for --out
  set: {solver.max_iter: 1000}                         # every run, before the axes
  axes:
    objective.kind: [quadratic, norm, exponential, uncertainty]
    horizon.segments: [30, 60]
    targets: {t1: [{name: a, north_m: 100, east_m: 100}], t2: [...]}   # named alternatives
    uncertainty.k: [0.02, 0.03]                        # any scenario key by its path
  overflight_radius_m: 5.0
  sort: uncertainty_integral_total_s                   # default for --sort
On an objective.kind axis each run takes its weights from the scenario's
objective.weights_by_kind (default: the thesis's typical weights: quadratic 10/120/5, norm
10/100/1, exponential 100/1/1, uncertainty 10/1/0.1), unless the entry is a map
{kind, weights, exponential_k, label}. `iceplan batch SCENARIO --objectives all` is the same
scenario under every objective kind.

Each run is `iceplan solve BASE --quiet --out OUT/RUN --set ...` in its own process; RUN is
named from the axis values (kind=norm_segments=60). OUT/RUN also holds stdout.txt, stderr.txt
and run.json; OUT/summary.csv and OUT/summary.md hold one row per run.
--shard i/n runs the runs whose index % n == i - 1; `iceplan batch merge` joins the shards.
Every column of summary.csv with its unit, and the folder layout: docs/outputs.md.
Exit codes: 0 every run solved, 3 any run did not, 2 bad sweep file or arguments.)";

struct BatchArgs {
  std::string input;
  std::string objectives;
  int jobs = 0;
  std::string shard = "1/1";
  std::string sort;
  std::string out_dir;
  std::vector<std::string> overrides;
  double overflight_radius_m = 0.0;  // 0: the sweep's
  bool list = false;

  std::vector<std::string> merge_dirs;
  std::string merge_out;
  std::string merge_sort;
  bool partial = false;
};

std::string clock_text(double seconds) {
  const long total = std::lround(std::max(seconds, 0.0));
  if (total >= 3600)
    return fmt::format("{}:{:02}:{:02}", total / 3600, total / 60 % 60, total % 60);
  return fmt::format("{}:{:02}", total / 60, total % 60);
}

std::string default_out_dir(const Sweep& sweep, bool objectives_form) {
  if (!sweep.output_dir.empty() && !objectives_form) return sweep.output_dir;
  std::string stem = fs::path(sweep.file).filename().string();
  for (const char* suffix : {".sweep.yaml", ".yaml", ".yml"}) {
    const std::string s(suffix);
    if (stem.size() > s.size() && stem.compare(stem.size() - s.size(), s.size(), s) == 0) {
      stem.erase(stem.size() - s.size());
      break;
    }
  }
  return "out/batch/" + stem + (objectives_form ? "-objectives" : "");
}

std::string describe_end(const BatchProgress& p) {
  if (p.record == nullptr || !p.outcome) return "";
  if (*p.outcome == RunOutcome::kSolved)
    return fmt::format("solved ({:.2f} s)", p.record->wall_ms / 1000.0);
  if (p.record->signal != 0) return fmt::format("crashed ({})", signal_name(p.record->signal));
  if (!p.record->start_error.empty()) return "not started: " + p.record->start_error;
  return fmt::format("{} (exit code {}{}{})", to_string(*p.outcome), p.record->exit_code,
                     p.status.empty() ? "" : ", ", p.status);
}

// A live line on a terminal; one plain line per finished run otherwise.
class ProgressPrinter {
 public:
  ProgressPrinter() : live_(isatty(STDERR_FILENO) == 1) {}

  void operator()(const BatchProgress& p) {
    if (!live_) {
      if (p.run == nullptr) return;
      fmt::print(stderr, "iceplan batch: [{}/{}] {}: {}; {} not solved, elapsed {}{}\n", p.done,
                 p.total, p.run->name, describe_end(p), p.failed, clock_text(p.elapsed_s), eta(p));
      return;
    }
    if (p.run != nullptr && p.outcome && *p.outcome != RunOutcome::kSolved) {
      fmt::print(stderr, "\r\x1b[Kiceplan batch: run {} {}: {}\n", p.run->index, p.run->name,
                 describe_end(p));
    }
    fmt::print(stderr, "\r\x1b[K[{}/{}] {} not solved, {} running, elapsed {}{}", p.done, p.total,
               p.failed, p.running, clock_text(p.elapsed_s), eta(p));
    std::fflush(stderr);
  }

  void finish() const {
    if (live_) fmt::print(stderr, "\n");
  }

 private:
  static std::string eta(const BatchProgress& p) {
    if (p.done == 0 || p.done == p.total) return "";
    return ", ETA " + clock_text(p.elapsed_s / p.done * (p.total - p.done));
  }

  bool live_;
};

// `word` in single quotes for a POSIX shell, a ' inside written as '\'' (--list prints commands
// a user may paste, e.g. a target set like [{name: 'a b', ...}]).
std::string shell_quoted(const std::string& word) {
  std::string out = "'";
  for (const char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Names the summary files and gives the exit code: 0 when every run solved, 3 otherwise.
int finish(const BatchResult& result) {
  for (const std::string& file : result.written) fmt::print("wrote {}\n", file);
  return result.solved == result.runs ? kExitSolved : kExitSolverFailed;
}

int run_sweep(const BatchArgs& args) {
  const bool objectives_form = !args.objectives.empty();
  Sweep sweep;
  if (is_sweep_file(args.input)) {
    sweep = load_sweep(args.input);
    if (objectives_form) set_objective_axis(sweep, parse_objective_kinds(args.objectives));
  } else if (objectives_form) {
    sweep = objectives_sweep(args.input, parse_objective_kinds(args.objectives));
  } else {
    // Not a sweep: let the loader say what is wrong with it, or say what is missing.
    load_scenario(args.input);
    throw InputError("'" + args.input +
                     "' is a scenario, not a sweep file (no `base:`): give --objectives all, or "
                     "a sweep file");
  }
  if (args.overflight_radius_m > 0.0) sweep.overflight_radius_m = args.overflight_radius_m;
  std::vector<Override> extra;
  for (const std::string& text : args.overrides) extra.push_back(parse_override(text));
  const std::vector<SweepRun> runs = expand_sweep(sweep, extra);  // every run validated

  BatchOptions options;
  options.shard = parse_shard(args.shard);
  options.jobs = args.jobs > 0 ? args.jobs : available_cpus();
  options.out_dir = args.out_dir.empty() ? default_out_dir(sweep, objectives_form) : args.out_dir;
  options.sort_metric = args.sort;
  options.executable = current_executable();

  check_sort_metric(sweep, runs, options.sort_metric);

  int in_shard = 0;
  for (const SweepRun& run : runs) in_shard += options.shard.contains(run.index) ? 1 : 0;
  if (args.list) {
    for (const SweepRun& run : runs) {
      if (!options.shard.contains(run.index)) continue;
      std::string command = "iceplan";
      for (const std::string& word :
           solve_arguments(sweep, run, (fs::path(options.out_dir) / run.name).string())) {
        command += " " + shell_quoted(word);
      }
      fmt::print("{}\t{}\t{}\n", run.index, run.name, command);
    }
    return kExitSolved;
  }

  // A user's directory in the way is bad input before anything is printed or run.
  const OutputDirectory out(options.out_dir);
  const std::string shard_text = options.shard.count > 1
                                     ? fmt::format(" (shard {}/{}: {} of {})", options.shard.index,
                                                   options.shard.count, in_shard, runs.size())
                                     : "";
  fmt::print(stderr, "iceplan batch: {} runs{} of {}, {} at a time, into {}/\n", in_shard,
             shard_text, sweep.file, std::max(1, std::min(options.jobs, in_shard)),
             options.out_dir);
  ProgressPrinter printer;
  const StopOnSignals stop;
  options.stop_requested = [] { return StopOnSignals::requested(); };
  const BatchResult result =
      run_batch(sweep, runs, options, [&](const BatchProgress& p) { printer(p); });
  printer.finish();
  fmt::print(stderr, "iceplan batch: {} runs in {:.1f} s: {} solved, {} not\n", result.runs,
             result.wall_s, result.solved, result.runs - result.solved);
  const int code = finish(result);
  if (StopOnSignals::requested()) {
    fmt::print(stderr,
               "iceplan batch: interrupted; the summary covers the runs that finished (the rest "
               "are rows marked interrupted); rerun, or merge with --partial\n");
    return kExitInterrupted;
  }
  return code;
}

int run_merge(const BatchArgs& args) {
  MergeOptions options;
  options.out_dir = args.merge_out;
  options.sort_metric = args.merge_sort;
  options.allow_partial = args.partial;
  const BatchResult result = merge_batches(args.merge_dirs, options);
  fmt::print(stderr, "iceplan batch merge: {} runs from {} directories: {} solved, {} not\n",
             result.runs, args.merge_dirs.size(), result.solved, result.runs - result.solved);
  return finish(result);
}

}  // namespace

Command add_batch_command(CLI::App& app) {
  auto args = std::make_shared<BatchArgs>();
  CLI::App* command = app.add_subcommand(
      "batch", "Run a sweep of scenario variants in parallel processes; one summary table");
  command->footer(kBatchFooter);
  command->add_option("SWEEP_OR_SCENARIO", args->input,
                      "Sweep file (*.sweep.yaml), or a scenario with --objectives");
  command->add_option("--objectives", args->objectives,
                      "all, or kinds separated by commas: an objective.kind axis (weights from "
                      "objective.weights_by_kind)");
  command->add_option("--jobs,-j", args->jobs, "Runs at a time (default: the number of cores)")
      ->check(positive_count("runs at a time; leave the option out for one per core"));
  command
      ->add_option("--shard", args->shard,
                   "Run only slice i of n: the runs whose index % n == i - 1")
      ->capture_default_str();
  command->add_option("--sort", args->sort,
                      "summary.md's order: a column of summary.csv; COLUMN:desc for descending "
                      "(default: the sweep's sort, else run)");
  command->add_option("--out", args->out_dir,
                      "Output directory (default: the sweep's output, else out/batch/NAME)");
  command->add_option("--set", args->overrides,
                      "Override a scenario key in every run (after the axes; repeatable)");
  command
      ->add_option("--overflight-radius-m", args->overflight_radius_m,
                   "The yardstick's overflight radius (default: the sweep's, else 5)")
      ->check(positive_number("a radius in metres"));
  command->add_flag("--list", args->list,
                    "Print the runs of the shard (index, folder, command) and exit");

  CLI::App* merge = command->add_subcommand(
      "merge", "Combine the summaries of shards (iceplan batch --shard i/n) into one");
  merge->add_option("DIR", args->merge_dirs, "Batch output directories of the shards")->required();
  merge->add_option("--out", args->merge_out, "Output directory of the merged batch")->required();
  merge->add_option("--sort", args->merge_sort, "summary.md's order (default: the shards')");
  merge->add_flag("--partial", args->partial, "Merge even when runs are missing");
  command->require_subcommand(0, 1);

  return {command, [args, merge] {
            if (merge->parsed()) return run_merge(*args);
            if (args->input.empty()) {
              throw InputError("batch: expected a sweep file or a scenario (see --help)");
            }
            return run_sweep(*args);
          }};
}

}  // namespace iceplan::cli
