#include "iceplan/batch.hpp"

#include <stdlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "batch/multi_start.hpp"
#include "batch/process_pool.hpp"
#include "iceplan/errors.hpp"
#include "iceplan/exit_codes.hpp"
#include "iceplan/writers.hpp"
#include "input_file.hpp"
#include "nlp/initial_guess.hpp"
#include "output/summary_json.hpp"
#include "text.hpp"

namespace iceplan {
namespace {

namespace fs = std::filesystem;

static_assert(kMaxSolverStarts - 1 <= kMaxAlternativeStarts,
              "every start of solver.starts needs its own shape");

// A fresh directory only this process knows (mkdtemp), removed with everything in it when done.
class PrivateDirectory {
 public:
  PrivateDirectory() {
    std::string pattern = (fs::temp_directory_path() / "iceplan-starts-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
      throw OutputError("cannot create a temporary directory for the starts in " +
                        fs::temp_directory_path().string());
    }
    path_ = pattern;
  }
  ~PrivateDirectory() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  PrivateDirectory(const PrivateDirectory&) = delete;
  PrivateDirectory& operator=(const PrivateDirectory&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// A start's output or log file ("" when it cannot be read, as for a start that wrote none).
std::string read_start_file(const fs::path& path) {
  return read_regular_file(path.string(), kMaxPlanFileBytes).text;
}

ProcessSpec start_spec(const MultiStartRequest& request, int index, const fs::path& dir) {
  ProcessSpec spec;
  spec.program = request.program;
  spec.args = {"solve", request.scenario_path};
  for (const std::string& text : request.overrides) {
    spec.args.push_back("--set");
    spec.args.push_back(text);
  }
  // Last, so it wins over the parent's own --set: a child is one start.
  spec.args.insert(
      spec.args.end(),
      {"--set", "solver.starts=1", "--start-index", std::to_string(index), "--out", dir.string(),
       "--overflight-radius-m", format_number(request.overflight_radius_m)});
  if (request.quiet) spec.args.push_back("--quiet");
  spec.stdout_path = dir.string() + ".stdout";
  spec.stderr_path = dir.string() + ".stderr";
  return spec;
}

StartOutcome outcome_of(int index, const std::string& scenario_guess, const ProcessResult& result,
                        const fs::path& dir) {
  StartOutcome outcome;
  outcome.index = index;
  outcome.initial_guess = index == 0 ? scenario_guess : "turn";
  outcome.heading_change_rad = index == 0 ? 0.0 : alternative_start_heading_change_rad(index);
  outcome.exit_code = result.started && result.signal == 0 ? result.exit_code : -1;
  outcome.signal = result.signal != 0 ? signal_name(result.signal) : "";
  outcome.wall_time_s = result.wall_s;
  if (!result.started || !fs::exists(dir / kSummaryFileName)) return outcome;
  try {
    const SummaryFile summary = read_summary((dir / kSummaryFileName).string());
    outcome.status = summary.status;
    outcome.iterations = summary.iterations;
    outcome.objective_value = summary.objective_value;
    outcome.passed = outcome.exit_code == kExitSolved && summary.solved.value_or(false) &&
                     summary.objective_value && std::isfinite(*summary.objective_value);
  } catch (const InputError&) {
    outcome.status.reset();  // a summary cut short: the start counts as one that wrote none
  }
  return outcome;
}

// The output files of a start, by name, as its `iceplan solve` wrote them.
std::vector<std::pair<std::string, std::string>> files_of(const fs::path& dir) {
  std::vector<std::pair<std::string, std::string>> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file() || name == OutputDirectory::kMarker) continue;
    files.emplace_back(name, read_start_file(entry.path()));
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

int choose_start(const std::vector<StartOutcome>& starts) {
  int kept = -1;
  for (const StartOutcome& start : starts) {
    if (start.passed && (kept < 0 || *start.objective_value < *starts[kept].objective_value)) {
      kept = start.index;
    }
  }
  if (kept >= 0) return kept;
  for (const StartOutcome& start : starts) {
    if (start.status) return start.index;
  }
  return -1;
}

MultiStartResult run_multi_start(const MultiStartRequest& request) {
  const PrivateDirectory scratch;
  std::vector<ProcessSpec> specs;
  std::vector<fs::path> dirs;
  for (int i = 0; i < request.starts; ++i) {
    dirs.push_back(scratch.path() / ("start-" + std::to_string(i)));
    specs.push_back(start_spec(request, i, dirs.back()));
  }
  PoolCallbacks callbacks;
  callbacks.stop_requested = request.stop_requested;
  const auto begin = std::chrono::steady_clock::now();
  const std::vector<ProcessResult> results = run_processes(specs, request.jobs, callbacks);

  MultiStartResult result;
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  result.interrupted = request.stop_requested && request.stop_requested();
  for (int i = 0; i < request.starts; ++i) {
    result.starts.push_back(outcome_of(i, to_string(request.initial_guess), results[i], dirs[i]));
  }
  result.kept = result.interrupted ? -1 : choose_start(result.starts);
  if (result.kept < 0) return result;
  const fs::path& kept_dir = dirs[result.kept];
  result.files = files_of(kept_dir);
  for (auto& [name, content] : result.files) {
    if (name == kSummaryFileName) {
      SummaryFile summary = parse_summary(content, (kept_dir / name).string());
      summary.starts = SummaryStarts{static_cast<long long>(result.starts.size()), request.jobs,
                                     result.kept, result.wall_time_s, result.starts};
      content = summary_text(summary);
    }
  }
  result.kept_stdout = read_start_file(specs[result.kept].stdout_path);
  result.kept_stderr = read_start_file(specs[result.kept].stderr_path);
  return result;
}

}  // namespace iceplan
