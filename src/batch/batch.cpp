// Running a batch and merging shards: the runs are child processes (process_pool.hpp), each
// leaving a record (run.json) beside iceplan solve's outputs; the manifest (batch.json) says
// which runs a batch has, so that shards merge into the summary the whole sweep would give
// (summary_table.hpp).
#include "iceplan/batch.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "batch/process_pool.hpp"
#include "batch/summary_table.hpp"
#include "iceplan/errors.hpp"
#include "iceplan/exit_codes.hpp"
#include "iceplan/writers.hpp"
#include "input_file.hpp"
#include "output/csv_schema.hpp"
#include "output/summary_json.hpp"
#include "spelling.hpp"
#include "text.hpp"

namespace iceplan {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr std::size_t kStderrTailBytes = 2000;
constexpr const char* kManifestFile = "batch.json";
constexpr const char* kSummaryCsvFile = csv_schema::kBatchSummaryFile;
constexpr const char* kSummaryMdFile = csv_schema::kBatchSummaryMarkdownFile;
constexpr const char* kRunRecordFile = "run.json";

constexpr Spelling<RunOutcome> kRunOutcomes[] = {
    {"solved", RunOutcome::kSolved},
    {"failed", RunOutcome::kFailed},
    {"error", RunOutcome::kError},
    {"crashed", RunOutcome::kCrashed},
    {"interrupted", RunOutcome::kInterrupted},
};

// ---------------------------------------------------------------------------------------------
// Records on disk.

json run_static_json(const SweepRun& run, const Sweep& sweep, const std::string& run_dir) {
  return {
      {"index", run.index},
      {"name", run.name},
      {"labels", run.labels},
      {"arguments", solve_arguments(sweep, run, run_dir)},
      {"objective", to_string(run.kind)},
      {"weights",
       {{"target", run.weights.target}, {"accel", run.weights.accel}, {"bank", run.weights.bank}}},
      {"hessian", to_string(run.hessian)},
      {"segments", run.segments},
      {"segment_length_s", run.segment_length_s},
      {"targets", run.target_names},
      {"zones", run.zone_names},
      {"vessel", run.has_vessel}};
}

// A JSON file of the batch's own that it reads back (a run's run.json, a shard's batch.json):
// absent (no value, no problem), read, or what is wrong with it, naming the file and, for a
// syntax error, the line and column.
struct JsonFile {
  std::optional<json> value;
  std::string problem;
};

JsonFile read_json(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return {};
  const FileText file = read_regular_file(path.string(), kMaxPlanFileBytes);
  if (!file.ok()) return {std::nullopt, path.string() + ": " + file.problem};
  try {
    return {json::parse(file.text), ""};
  } catch (const json::exception& e) {  // syntax, and numbers out of range
    return {std::nullopt, path.string() + ": not valid JSON (" + e.what() + ")"};
  }
}

RunOutcome classify(const RunRecord& record, const std::optional<SummaryFile>& summary,
                    bool stop_requested) {
  if (record.start_error == kInterruptedStartError) return RunOutcome::kInterrupted;
  if (!record.start_error.empty()) return RunOutcome::kError;
  // The pool's SIGTERM (or the terminal's SIGINT) after a stop request is not a crash.
  if (stop_requested && (record.signal == SIGTERM || record.signal == SIGINT)) {
    return RunOutcome::kInterrupted;
  }
  if (record.signal != 0) return RunOutcome::kCrashed;
  const bool has_summary = summary && summary->status;
  const bool solved = has_summary && summary->solved.value_or(false);
  if (record.exit_code == kExitSolved && solved) return RunOutcome::kSolved;
  if (record.exit_code == kExitSolverFailed && has_summary) return RunOutcome::kFailed;
  return RunOutcome::kError;
}

json manifest_json(const Sweep& sweep, const std::vector<SweepRun>& runs, const Shard& shard,
                   const std::string& sort_metric) {
  json axes = json::array();
  for (const Axis& axis : sweep.axes) {
    json labels = json::array();
    for (const AxisValue& value : axis.values) labels.push_back(value.label);
    axes.push_back({{"key_path", axis.key_path}, {"name", axis.name}, {"labels", labels}});
  }
  // With each run's overrides, so that shards run with another `set:` or --set do not merge.
  json run_list = json::array();
  for (const SweepRun& run : runs) {
    json overrides = json::array();
    for (const Override& o : run.overrides) overrides.push_back(o.key_path + "=" + o.value);
    run_list.push_back({{"index", run.index}, {"name", run.name}, {"set", overrides}});
  }
  return {{"iceplan_version", ICEPLAN_VERSION},
          {"sweep", sweep.file},
          {"base", sweep.base},
          {"overflight_radius_m", sweep.overflight_radius_m},
          {"sort", sort_metric},
          {"axes", axes},
          {"shard", {{"index", shard.index}, {"count", shard.count}}},
          {"runs", run_list}};
}

// A finished run of a shard, for merge; InputError naming the file when one is damaged.
LoadedRun load_run(const fs::path& run_dir) {
  LoadedRun run;
  const auto read_object = [](const fs::path& file) -> std::optional<json> {
    JsonFile read = read_json(file);
    if (!read.problem.empty()) {
      throw InputError("merge: " + read.problem + ": the shard directory is damaged; run it again");
    }
    if (!read.value || !read.value->is_object()) return std::nullopt;
    return std::move(read.value);
  };
  if (std::optional<json> record = read_object(run_dir / kRunRecordFile)) {
    run.record = std::move(*record);
  }
  SummaryRead summary = read_team_run_summary(run_dir.string());
  if (!summary.summary && summary.problem.empty()) {
    summary = read_summary_if_present((run_dir / kSummaryFileName).string());
  }
  if (!summary.problem.empty()) {
    throw InputError("merge: " + summary.problem +
                     ": the shard directory is damaged; run it again");
  }
  run.summary = std::move(summary.summary);
  return run;
}

// DIR/batch.json, checked for what merge relies on; InputError naming the file otherwise.
json read_manifest(const std::string& dir) {
  const fs::path file = fs::path(dir) / kManifestFile;
  const auto bad = [&](const std::string& what) {
    return InputError("merge: '" + dir + "' is not an iceplan batch directory (" + file.string() +
                      ": " + what + ")");
  };
  const JsonFile read = read_json(file);
  if (!read.problem.empty()) throw bad(read.problem);
  if (!read.value) throw bad("missing");
  const json& manifest = *read.value;
  if (!field(manifest, "runs").is_array() || !field(manifest, "axes").is_array()) {
    throw bad("expected an object with the arrays runs and axes");
  }
  const json& shard = field(manifest, "shard");
  const json& index = field(shard, "index");
  const json& count = field(shard, "count");
  if (!index.is_number_integer() || !count.is_number_integer() || count.get<int>() < 1 ||
      index.get<int>() < 1 || index.get<int>() > count.get<int>()) {
    throw bad("expected shard: {index, count} with 1 <= index <= count");
  }
  for (const json& run : manifest["runs"]) {
    const json& name = field(run, "name");
    const bool plain_name = name.is_string() && !name.get<std::string>().empty() &&
                            name.get<std::string>().find('/') == std::string::npos && name != "." &&
                            name != "..";
    if (!field(run, "index").is_number_integer() || !plain_name) {
      throw bad("expected runs of {index, name} with folder names");
    }
  }
  for (const json& axis : manifest["axes"]) {
    if (!field(axis, "name").is_string()) throw bad("expected axes of {name, ...}");
  }
  return manifest;
}

// Writes summary.csv, summary.md and batch.json into `out`.
BatchResult write_summary(const OutputDirectory& out, const json& manifest,
                          const std::vector<LoadedRun>& runs, const std::string& sort_metric) {
  const SummaryTable table = build_table(axis_names_of(manifest), runs);
  out.write_files({{kSummaryCsvFile, to_csv(table)},
                   {kSummaryMdFile, to_markdown(table, manifest, runs, sort_metric)},
                   {kManifestFile, manifest.dump(2) + "\n"}});
  const fs::path dir(out.path());
  BatchResult result;
  result.runs = static_cast<int>(runs.size());
  result.solved = static_cast<int>(count_solved(runs));
  result.written = {(dir / kSummaryCsvFile).string(), (dir / kSummaryMdFile).string(),
                    (dir / kManifestFile).string()};
  return result;
}

// Run folders about to be (re)written: every one is checked (and created when absent) before
// any is emptied of a previous run's files, so a user's folder in the way stops the batch with
// nothing of anyone's touched.
void prepare_run_dirs(const std::vector<fs::path>& paths) {
  for (const fs::path& path : paths) OutputDirectory{path.string()};
  for (const fs::path& path : paths) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(path, ec)) {
      if (entry.path().filename() == OutputDirectory::kMarker) continue;
      fs::remove_all(entry.path(), ec);
    }
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Public functions.

Shard parse_shard(const std::string& text) {
  Shard shard;
  const std::size_t slash = text.find('/');
  const auto integer = [](std::string_view digits, int& out) {
    const auto result = std::from_chars(digits.data(), digits.data() + digits.size(), out);
    return result.ec == std::errc() && result.ptr == digits.data() + digits.size();
  };
  if (slash == std::string::npos ||
      !integer(std::string_view(text).substr(0, slash), shard.index) ||
      !integer(std::string_view(text).substr(slash + 1), shard.count) || shard.count < 1 ||
      shard.index < 1 || shard.index > shard.count) {
    throw InputError("--shard: expected i/n with 1 <= i <= n, got " + quote(text));
  }
  return shard;
}

std::vector<std::string> solve_arguments(const Sweep& sweep, const SweepRun& run,
                                         const std::string& run_dir) {
  std::vector<std::string> args = {"solve",
                                   sweep.base,
                                   "--quiet",
                                   "--out",
                                   run_dir,
                                   "--overflight-radius-m",
                                   format_number(sweep.overflight_radius_m)};
  for (const Override& o : run.overrides) {
    args.push_back("--set");
    args.push_back(o.key_path + "=" + o.value);
  }
  return args;
}

const char* to_string(RunOutcome outcome) { return spelling_of(kRunOutcomes, outcome); }

BatchResult run_batch(const Sweep& sweep, const std::vector<SweepRun>& runs,
                      const BatchOptions& options,
                      const std::function<void(const BatchProgress&)>& progress) {
  const std::string sort_metric =
      options.sort_metric.empty() ? sweep.sort_metric : options.sort_metric;
  std::vector<const SweepRun*> selected;
  for (const SweepRun& run : runs) {
    if (options.shard.contains(run.index)) selected.push_back(&run);
  }
  check_sort_metric(sweep, runs, sort_metric);
  std::vector<json> statics;
  const fs::path out_path(options.out_dir);
  for (const SweepRun* run : selected) {
    statics.push_back(run_static_json(*run, sweep, (out_path / run->name).string()));
  }
  if (options.executable.empty()) throw InputError("cannot find the iceplan executable to run");

  const OutputDirectory out(options.out_dir);
  std::vector<fs::path> run_dirs;
  for (const SweepRun* run : selected) run_dirs.push_back(out_path / run->name);
  prepare_run_dirs(run_dirs);
  // The manifest first, so that a shard cut short still merges (--partial); a previous
  // batch's summary goes, so that the folder never shows a summary of other runs.
  const json manifest = manifest_json(sweep, runs, options.shard, sort_metric);
  for (const char* stale : {kSummaryCsvFile, kSummaryMdFile}) {
    std::error_code ec;
    fs::remove(out_path / stale, ec);
  }
  out.write_files({{kManifestFile, manifest.dump(2) + "\n"}});

  std::vector<ProcessSpec> specs;
  for (std::size_t i = 0; i < selected.size(); ++i) {
    ProcessSpec spec;
    spec.program = options.executable;
    spec.args = statics[i]["arguments"].get<std::vector<std::string>>();
    spec.stdout_path = (run_dirs[i] / "stdout.txt").string();
    spec.stderr_path = (run_dirs[i] / "stderr.txt").string();
    // One core per run: --jobs is the parallelism.
    spec.default_env = {{"OMP_NUM_THREADS", "1"}, {"OPENBLAS_NUM_THREADS", "1"}};
    specs.push_back(std::move(spec));
  }

  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  BatchProgress state;
  state.total = static_cast<int>(selected.size());
  std::vector<LoadedRun> loaded(selected.size());

  PoolCallbacks callbacks;
  callbacks.on_start = [&](std::size_t) { ++state.running; };
  callbacks.on_finish = [&](std::size_t i, const ProcessResult& process) {
    const fs::path run_dir = out_path / selected[i]->name;
    RunRecord record;
    record.exit_code = process.exit_code;
    record.signal = process.signal;
    record.start_error = process.start_error;
    record.wall_ms = process.wall_s * 1000.0;
    record.stderr_tail = read_file_tail((run_dir / "stderr.txt").string(), kStderrTailBytes);
    // A team run (a `uavs` axis) writes its record in team_summary.json.
    SummaryRead summary_file = read_team_run_summary(run_dir.string());
    if (!summary_file.summary && summary_file.problem.empty()) {
      summary_file = read_summary_if_present((run_dir / kSummaryFileName).string());
    }
    std::optional<SummaryFile>& summary = summary_file.summary;
    const RunOutcome outcome =
        classify(record, summary, options.stop_requested && options.stop_requested());
    json full = statics[i];
    full["outcome"] = to_string(outcome);
    full["exit_code"] = record.exit_code;
    full["signal"] = record.signal;
    full["start_error"] = record.start_error;
    full["wall_ms"] = record.wall_ms;
    full["stderr_tail"] = record.stderr_tail;
    if (!summary_file.problem.empty()) full["summary_error"] = summary_file.problem;
    OutputDirectory(run_dir.string()).write_files({{kRunRecordFile, full.dump(2) + "\n"}});
    loaded[i] = {full, summary};

    --state.running;
    ++state.done;
    if (outcome != RunOutcome::kSolved) ++state.failed;
    if (progress) {
      BatchProgress event = state;
      event.elapsed_s = elapsed();
      event.run = selected[i];
      event.record = &record;
      event.outcome = outcome;
      if (summary) event.status = summary->status.value_or("");
      progress(event);
    }
  };
  if (progress) {
    callbacks.on_tick = [&] {
      BatchProgress event = state;
      event.elapsed_s = elapsed();
      progress(event);
    };
  }
  callbacks.stop_requested = options.stop_requested;
  run_processes(specs, options.jobs, callbacks);
  const double wall_s = elapsed();
  BatchResult result = write_summary(out, manifest, loaded, sort_metric);
  result.wall_s = wall_s;
  return result;
}

BatchResult merge_batches(const std::vector<std::string>& dirs, const MergeOptions& options) {
  if (dirs.empty()) throw InputError("merge: expected at least one batch directory");
  std::optional<json> first;
  std::map<int, std::pair<fs::path, LoadedRun>> found;  // run index -> (its folder, record)
  for (const std::string& dir : dirs) {
    const json manifest = read_manifest(dir);
    if (!first) {
      first = manifest;
    } else {
      for (const char* key : {"base", "axes", "runs", "overflight_radius_m"}) {
        if (field(manifest, key) != field(*first, key)) {
          throw InputError("merge: '" + dir + "' is a batch of another sweep than '" + dirs[0] +
                           "' (its " + key + " differ" +
                           (std::string_view(key) == "runs" ? ": other runs or other --set" : "") +
                           ")");
        }
      }
    }
    const Shard shard{manifest["shard"]["index"].get<int>(), manifest["shard"]["count"].get<int>()};
    for (const json& run : manifest["runs"]) {
      const int run_index = run["index"].get<int>();
      if (!shard.contains(run_index)) continue;
      const fs::path run_dir = fs::path(dir) / run["name"].get<std::string>();
      LoadedRun loaded = load_run(run_dir);
      // Not run, or stopped before it finished: as good as missing (rerun it, or --partial).
      if (loaded.record.is_null() ||
          loaded.record.value("outcome", std::string()) == to_string(RunOutcome::kInterrupted)) {
        continue;
      }
      if (const auto it = found.find(run_index); it != found.end()) {
        throw InputError("merge: run " + std::to_string(run_index) + " (" +
                         run.value("name", std::string()) + ") is in both '" +
                         it->second.first.parent_path().string() + "' and '" + dir + "'");
      }
      found.emplace(run_index, std::make_pair(run_dir, std::move(loaded)));
    }
  }
  std::vector<std::string> missing;
  for (const json& run : (*first)["runs"]) {
    if (found.count(run["index"].get<int>()) == 0)
      missing.push_back(run["name"].get<std::string>());
  }
  if (!missing.empty() && !options.allow_partial) {
    const std::size_t shown = std::min<std::size_t>(missing.size(), 5);
    throw InputError(
        "merge: " + std::to_string(missing.size()) + " of " +
        std::to_string((*first)["runs"].size()) + " runs are in none of the directories (e.g. " +
        join(std::vector<std::string>(missing.begin(), missing.begin() + static_cast<long>(shown)),
             ", ") +
        "); merge every shard, or pass --partial");
  }

  json manifest = *first;
  manifest["shard"] = {{"index", 1}, {"count", 1}};
  const std::string sort_metric =
      options.sort_metric.empty() ? manifest.value("sort", std::string()) : options.sort_metric;
  manifest["sort"] = sort_metric;
  if (!missing.empty()) manifest["missing"] = missing;

  std::vector<LoadedRun> runs;
  std::vector<const json*> records;
  for (const auto& [index, entry] : found) records.push_back(&entry.second.record);
  check_sort(sort_metric, table_columns(axis_names_of(manifest), records));

  const OutputDirectory out(options.out_dir);
  std::vector<std::pair<fs::path, fs::path>> copies;  // source, target
  for (const auto& [index, entry] : found) {
    const fs::path& source = entry.first;
    const fs::path target = fs::path(out.path()) / source.filename();
    std::error_code ec;
    if (!fs::equivalent(source, target, ec)) copies.emplace_back(source, target);
  }
  std::vector<fs::path> targets;
  for (const auto& copy : copies) targets.push_back(copy.second);
  prepare_run_dirs(targets);
  for (const auto& [source, target] : copies) {
    std::error_code ec;
    fs::copy(source, target, fs::copy_options::recursive | fs::copy_options::overwrite_existing,
             ec);
    if (ec) throw OutputError("merge: cannot copy '" + source.string() + "': " + ec.message());
  }
  for (auto& [index, entry] : found) runs.push_back(std::move(entry.second));
  return write_summary(out, manifest, runs, sort_metric);
}

}  // namespace iceplan
