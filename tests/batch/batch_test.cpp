// iceplan batch: the process pool alone, sweep expansion and validation in-process, and whole
// batches through the CLI (small sweeps: S = 10..15, one target, so every solve takes
// a fraction of a second).
#include "iceplan/batch.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "batch/process_pool.hpp"
#include "batch/summary_table.hpp"
#include "iceplan/errors.hpp"
#include "iceplan/writers.hpp"
#include "output/csv.hpp"
#include "support/cli_runner.hpp"

namespace iceplan {
namespace {

namespace fs = std::filesystem;

const std::string kSweepDir = std::string(ICEPLAN_TEST_DATA_DIR) + "/sweeps";
const std::string kSmallSweep = kSweepDir + "/small.sweep.yaml";
const std::string kBase = kSweepDir + "/base_small.yaml";

using iceplan::testing::CliRun;
using iceplan::testing::run_cli;

fs::path scratch_dir(const std::string& name) {
  return iceplan::testing::scratch_dir("batch_" + name);
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::string write_file(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

SummaryTable read_summary(const fs::path& dir) {
  return read_csv_file((dir / "summary.csv").string());
}

// The table without its wall-clock columns.
SummaryTable without_timing(const SummaryTable& table) {
  SummaryTable out;
  std::vector<std::size_t> keep;
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    if (!is_timing_column(table.columns[c])) {
      keep.push_back(c);
      out.columns.push_back(table.columns[c]);
    }
  }
  for (const auto& row : table.rows) {
    std::vector<std::string> cells;
    for (const std::size_t c : keep) cells.push_back(c < row.size() ? row[c] : "<missing>");
    out.rows.push_back(std::move(cells));
  }
  return out;
}

const std::string& cell(const SummaryTable& table, std::size_t row, const std::string& column) {
  static const std::string missing = "<no such column>";
  const auto c = table.column(column);
  return c ? table.rows.at(row).at(*c) : missing;
}

double number(const SummaryTable& table, std::size_t row, const std::string& column) {
  return std::stod(cell(table, row, column));
}

// ---------------------------------------------------------------------------------------------
// The process pool alone.

ProcessSpec shell(const std::string& script, const fs::path& dir, const std::string& name) {
  ProcessSpec spec;
  spec.program = "/bin/sh";
  spec.args = {"-c", script};
  spec.stdout_path = (dir / (name + ".out")).string();
  spec.stderr_path = (dir / (name + ".err")).string();
  return spec;
}

TEST(ProcessPool, RecordsExitCodesSignalsOutputAndStartFailures) {
  const fs::path dir = scratch_dir("pool_outcomes");
  fs::create_directories(dir);
  std::vector<ProcessSpec> specs = {shell("echo hello", dir, "ok"),
                                    shell("echo oops >&2; exit 3", dir, "fails"),
                                    shell("kill -SEGV $$", dir, "crashes")};
  ProcessSpec missing;
  missing.program = (dir / "no_such_program").string();
  specs.push_back(missing);
  std::vector<std::size_t> finished;
  PoolCallbacks callbacks;
  callbacks.on_finish = [&](std::size_t index, const ProcessResult&) { finished.push_back(index); };
  const std::vector<ProcessResult> results = run_processes(specs, 2, callbacks);
  ASSERT_EQ(results.size(), 4u);
  EXPECT_TRUE(results[0].started);
  EXPECT_EQ(results[0].exit_code, 0);
  EXPECT_EQ(read_text(dir / "ok.out"), "hello\n");
  EXPECT_EQ(results[1].exit_code, 3);
  EXPECT_EQ(read_text(dir / "fails.err"), "oops\n");
  EXPECT_EQ(read_file_tail((dir / "fails.err").string(), 100), "oops\n");
  EXPECT_EQ(results[2].signal, 11);
  EXPECT_EQ(results[2].exit_code, -1);
  EXPECT_EQ(signal_name(results[2].signal), "SIGSEGV");
  EXPECT_FALSE(results[3].started);
  EXPECT_NE(results[3].start_error.find("no_such_program"), std::string::npos);
  std::sort(finished.begin(), finished.end());
  EXPECT_EQ(finished, (std::vector<std::size_t>{0, 1, 2, 3}));  // each reported once
  fs::remove_all(dir);
}

TEST(ProcessPool, RunsAtMostJobsAtOnceAndEveryChildRuns) {
  const fs::path dir = scratch_dir("pool_limit");
  fs::create_directories(dir);
  const fs::path log = dir / "log";
  std::vector<ProcessSpec> specs;
  for (int i = 0; i < 5; ++i) {
    specs.push_back(shell(
        "echo start >> '" + log.string() + "'; sleep 0.05; echo end >> '" + log.string() + "'", dir,
        std::to_string(i)));
  }
  int active = 0;
  int most = 0;
  PoolCallbacks callbacks;
  callbacks.on_start = [&](std::size_t) { most = std::max(most, ++active); };
  callbacks.on_finish = [&](std::size_t, const ProcessResult&) { --active; };
  const std::vector<ProcessResult> results = run_processes(specs, 2, callbacks);
  EXPECT_EQ(most, 2);
  EXPECT_EQ(active, 0);
  for (const ProcessResult& result : results) EXPECT_EQ(result.exit_code, 0);
  // The children's own record: never more than two between a start and its end.
  std::istringstream lines(read_text(log));
  int inside = 0;
  int starts = 0;
  for (std::string line; std::getline(lines, line);) {
    inside += line == "start" ? 1 : -1;
    starts += line == "start" ? 1 : 0;
    EXPECT_LE(inside, 2);
  }
  EXPECT_EQ(starts, 5);
  fs::remove_all(dir);
}

TEST(ProcessPool, DefaultEnvironmentOnlyWhereUnset) {
  const fs::path dir = scratch_dir("pool_env");
  fs::create_directories(dir);
  ProcessSpec spec = shell("echo \"$ICEPLAN_POOL_A $HOME\"", dir, "env");
  spec.default_env = {{"ICEPLAN_POOL_A", "one"}, {"HOME", "not-home"}};
  run_processes({spec}, 1);
  EXPECT_EQ(read_text(dir / "env.out"), "one " + std::string(std::getenv("HOME")) + "\n");
  fs::remove_all(dir);
}

// ---------------------------------------------------------------------------------------------
// Sweeps in-process.

TEST(Sweep, ExpandsTheCartesianProductInFileOrder) {
  const Sweep sweep = load_sweep(kSmallSweep);
  ASSERT_EQ(sweep.axes.size(), 2u);
  EXPECT_EQ(sweep.axes[0].name, "kind");
  EXPECT_EQ(sweep.axes[1].name, "segments");
  const std::vector<SweepRun> runs = expand_sweep(sweep);
  ASSERT_EQ(runs.size(), 4u);
  const std::vector<std::string> names = {
      "kind=quadratic_segments=10", "kind=quadratic_segments=15", "kind=uncertainty_segments=10",
      "kind=uncertainty_segments=15"};
  for (std::size_t r = 0; r < runs.size(); ++r) {
    EXPECT_EQ(runs[r].index, static_cast<int>(r));
    EXPECT_EQ(runs[r].name, names[r]);
  }
  EXPECT_EQ(runs[1].segments, 15);
  EXPECT_EQ(runs[2].kind, ObjectiveKind::kUncertainty);
  EXPECT_EQ(runs[0].target_names, (std::vector<std::string>{"berg-a"}));
  // The arguments of iceplan solve: the axes as --set, the kind's weights from the table.
  const std::vector<std::string> args = solve_arguments(sweep, runs[2], "OUT/r2");
  const std::vector<std::string> head = {
      "solve", kBase, "--quiet", "--out", "OUT/r2", "--overflight-radius-m", "5"};
  ASSERT_GE(args.size(), head.size());
  EXPECT_EQ(std::vector<std::string>(args.begin(), args.begin() + 7), head);
  const std::vector<std::string> sets(args.begin() + 7, args.end());
  EXPECT_EQ(sets, (std::vector<std::string>{
                      "--set", "objective.weights={target: 10, accel: 1, bank: 0.1}", "--set",
                      "objective.kind=uncertainty", "--set", "horizon.segments=10"}));
}

TEST(Sweep, KindAxisWeightsComeFromTheScenarioTableUnlessGiven) {
  const fs::path dir = scratch_dir("sweep_weights");
  // The base with its own table entry for norm; the other kinds keep the thesis's weights.
  std::string text = read_text(kBase);
  const std::string objective = "  weights: {target: 10.0, accel: 120.0, bank: 5.0}\n";
  text.replace(text.find(objective), objective.size(),
               objective + "  weights_by_kind: {norm: {target: 1, accel: 2, bank: 3}}\n");
  write_file(dir / "base.yaml", text);
  const std::string file = write_file(dir / "w.sweep.yaml", R"(base: base.yaml
axes:
  objective.kind:
    - norm
    - exponential
    - {kind: quadratic, weights: {target: 7, accel: 8, bank: 9}, label: q789}
    - {kind: exponential, exponential_k: 0.01, label: exp-k01}
)");
  const std::vector<SweepRun> runs = expand_sweep(load_sweep(file));
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[0].weights.target, 1.0);
  EXPECT_EQ(runs[0].weights.accel, 2.0);
  EXPECT_EQ(runs[0].weights.bank, 3.0);
  EXPECT_EQ(runs[1].weights.target, 100.0);  // thesis: exponential 100, 1, 1
  EXPECT_EQ(runs[1].weights.accel, 1.0);
  EXPECT_EQ(runs[2].weights.target, 7.0);
  EXPECT_EQ(runs[2].weights.bank, 9.0);
  EXPECT_EQ(runs[2].name, "kind=q789");
  EXPECT_EQ(runs[3].kind, ObjectiveKind::kExponential);
  EXPECT_EQ(runs[3].weights.target, 100.0);
  const auto& o = runs[3].overrides;
  EXPECT_NE(std::find_if(o.begin(), o.end(),
                         [](const Override& x) {
                           return x.key_path == "objective.exponential_k" && x.value == "0.01";
                         }),
            o.end());
  // An explicit weights axis wins over the table; the command line's --set over everything.
  const std::string both = write_file(dir / "both.sweep.yaml", R"(base: base.yaml
axes:
  objective.kind: [norm]
  objective.weights.accel: [50]
)");
  const std::vector<SweepRun> with_axis =
      expand_sweep(load_sweep(both), {parse_override("objective.weights.bank=0.5")});
  ASSERT_EQ(with_axis.size(), 1u);
  EXPECT_EQ(with_axis[0].weights.target, 1.0);
  EXPECT_EQ(with_axis[0].weights.accel, 50.0);
  EXPECT_EQ(with_axis[0].weights.bank, 0.5);
  EXPECT_EQ(with_axis[0].name, "kind=norm_accel=50");
  fs::remove_all(dir);
}

TEST(Sweep, NamedAlternativesAndAmbiguousAxisNames) {
  const fs::path dir = scratch_dir("sweep_named");
  const std::string file = write_file(dir / "n.sweep.yaml", "base: " + kBase + R"(
axes:
  targets:
    t1: [{name: a, north_m: 100, east_m: 100}]
    t2: [{name: a, north_m: 100, east_m: 100}, {name: b, north_m: 100, east_m: 150}]
  uncertainty.k: [0.02, 0.03]
  targets[0].k: [0.04]
)");
  const Sweep sweep = load_sweep(file);
  EXPECT_EQ(sweep.axes[0].name, "targets");
  EXPECT_EQ(sweep.axes[1].name, "uncertainty.k");  // two axes end in k: full paths
  EXPECT_EQ(sweep.axes[2].name, "targets.0.k");
  const std::vector<SweepRun> runs = expand_sweep(sweep);
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[3].name, "targets=t2_uncertainty.k=0.03_targets.0.k=0.04");
  EXPECT_EQ(runs[3].target_names, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(runs[0].target_names, (std::vector<std::string>{"a"}));
  fs::remove_all(dir);
}

TEST(Sweep, ObjectivesShortFormHasOneRunPerKind) {
  const Sweep sweep = objectives_sweep(kBase, parse_objective_kinds("all"));
  const std::vector<SweepRun> runs = expand_sweep(sweep);
  ASSERT_EQ(runs.size(), 4u);
  const std::vector<ObjectiveKind> kinds = {ObjectiveKind::kQuadratic, ObjectiveKind::kNorm,
                                            ObjectiveKind::kExponential,
                                            ObjectiveKind::kUncertainty};
  for (std::size_t r = 0; r < 4; ++r) {
    EXPECT_EQ(runs[r].kind, kinds[r]);
    const Weights typical = thesis_typical_weights(kinds[r]);
    EXPECT_EQ(runs[r].weights.target, typical.target);
    EXPECT_EQ(runs[r].weights.accel, typical.accel);
    EXPECT_EQ(runs[r].weights.bank, typical.bank);
  }
  EXPECT_EQ(runs[1].name, "kind=norm");
  EXPECT_EQ(parse_objective_kinds("norm,quadratic"),
            (std::vector<ObjectiveKind>{ObjectiveKind::kNorm, ObjectiveKind::kQuadratic}));
  EXPECT_THROW(parse_objective_kinds("norm,nrm"), ScenarioError);
  EXPECT_THROW(parse_objective_kinds("norm,norm"), ScenarioError);
}

TEST(Sweep, ShardsPartitionTheRuns) {
  const Shard one = parse_shard("1/3");
  const Shard two = parse_shard("2/3");
  const Shard three = parse_shard("3/3");
  for (int run = 0; run < 10; ++run) {
    EXPECT_EQ(one.contains(run) + two.contains(run) + three.contains(run), 1) << run;
  }
  EXPECT_TRUE(one.contains(0));
  EXPECT_TRUE(one.contains(3));
  EXPECT_TRUE(two.contains(1));
  EXPECT_TRUE(three.contains(5));
  for (const char* bad : {"0/2", "3/2", "1/0", "1", "a/b", "1/2/3", "-1/2"}) {
    EXPECT_THROW(parse_shard(bad), InputError) << bad;
  }
}

TEST(Sweep, HessianAndSegmentLengthAxesReachTheRuns) {
  const fs::path dir = scratch_dir("sweep_hessian");
  const std::string file = write_file(dir / "h.sweep.yaml", "base: " + kBase + R"(
axes:
  solver.hessian: [exact, bfgs]
  horizon.segment_length_s: [0.5, 1.0]
)");
  const Sweep sweep = load_sweep(file);
  EXPECT_EQ(sweep.axes[0].name, "solver.hessian");  // `hessian` is a column of its own
  EXPECT_EQ(sweep.axes[1].name, "segment_length_s");
  const std::vector<SweepRun> runs = expand_sweep(sweep);
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[0].hessian, HessianMode::kExact);
  EXPECT_EQ(runs[2].hessian, HessianMode::kLimitedMemory);
  EXPECT_EQ(runs[2].segment_length_s, 0.5);
  EXPECT_EQ(runs[3].segment_length_s, 1.0);
  EXPECT_EQ(runs[3].name, "solver.hessian=bfgs_segment_length_s=1.0");
  fs::remove_all(dir);
}

// Every bad sweep file: exit 2 before any run, the file, line and key named.
struct BadSweep {
  const char* file;
  int line;
  const char* key;
};

void PrintTo(const BadSweep& bad, std::ostream* out) { *out << bad.file; }

class BadSweepFile : public ::testing::TestWithParam<BadSweep> {};

TEST_P(BadSweepFile, ExitsTwoNamingFileLineAndKeyAndRunsNothing) {
  const BadSweep& bad = GetParam();
  const std::string path = kSweepDir + "/" + bad.file;
  try {
    expand_sweep(load_sweep(path));
    ADD_FAILURE() << "expected a ScenarioError";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.file(), path) << error.what();
    EXPECT_EQ(error.line(), bad.line) << error.what();
    EXPECT_EQ(error.key(), bad.key) << error.what();
  }
  const fs::path out = scratch_dir(std::string("bad_") + bad.file);
  const CliRun run = run_cli("batch " + path + " --out " + out.string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  const std::string where = std::string(bad.file) + ":" + std::to_string(bad.line) + ":";
  EXPECT_NE(run.output.find(where), std::string::npos) << run.output;
  EXPECT_NE(run.output.find(std::string(bad.key) + ":"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out));
}

INSTANTIATE_TEST_SUITE_P(
    Files, BadSweepFile,
    ::testing::Values(BadSweep{"bad_unknown_key_path.sweep.yaml", 5, "axes.horizon.segmets"},
                      BadSweep{"bad_empty_axis.sweep.yaml", 5, "axes.horizon.segments"},
                      BadSweep{"bad_wrong_type.sweep.yaml", 4, "axes.horizon.segments[1]"},
                      BadSweep{"bad_unknown_kind.sweep.yaml", 6, "axes.objective.kind[1]"},
                      BadSweep{"bad_top_key.sweep.yaml", 3, "axis"},
                      BadSweep{"bad_target_set.sweep.yaml", 6, "axes.targets.t2"},
                      BadSweep{"bad_list_value.sweep.yaml", 4, "axes.targets[0]"},
                      BadSweep{"bad_set.sweep.yaml", 4, "set.solver.tol"},
                      BadSweep{"bad_missing_base.sweep.yaml", 2, "base"},
                      BadSweep{"bad_base_not_found.sweep.yaml", 2, "base"},
                      BadSweep{"bad_duplicate_value.sweep.yaml", 4, "axes.uncertainty.k[2]"},
                      BadSweep{"bad_kind_entry.sweep.yaml", 6, "axes.objective.kind[1].weight"}),
    [](const ::testing::TestParamInfo<BadSweep>& param_info) {
      std::string name = param_info.param.file;
      name = name.substr(4, name.find('.') - 4);  // bad_NAME.sweep.yaml -> NAME
      return name;
    });

TEST(Sweep, EveryBadSweepFileIsInTheTable) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(kSweepDir)) {
    count += entry.path().filename().string().rfind("bad_", 0) == 0 ? 1 : 0;
  }
  EXPECT_EQ(count, 12);
}

// ---------------------------------------------------------------------------------------------
// Whole batches through the CLI.

TEST(Batch, SummaryHasOneRowPerRunMatchingEachRunsSummaryJson) {
  const fs::path out = scratch_dir("small");
  const CliRun run = run_cli("batch " + kSmallSweep + " --jobs 2 --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const SummaryTable table = read_summary(out);
  ASSERT_EQ(table.rows.size(), 4u);
  for (const auto& row : table.rows) ASSERT_EQ(row.size(), table.columns.size());
  for (std::size_t r = 0; r < 4; ++r) {
    EXPECT_EQ(cell(table, r, "run"), std::to_string(r));
    const fs::path run_dir = out / cell(table, r, "run_dir");
    const nlohmann::json s = read_json(run_dir / "summary.json");
    EXPECT_EQ(cell(table, r, "objective"), s["objective"].get<std::string>());
    EXPECT_EQ(cell(table, r, "kind"), s["objective"].get<std::string>());
    EXPECT_EQ(std::stoi(cell(table, r, "segments")), s["horizon"]["segments"].get<int>());
    EXPECT_EQ(cell(table, r, "outcome"), "solved");
    EXPECT_EQ(cell(table, r, "exit_code"), "0");
    EXPECT_EQ(cell(table, r, "status"), s["status"].get<std::string>());
    EXPECT_EQ(std::stoi(cell(table, r, "iterations")), s["iterations"].get<int>());
    // Round-trip numbers: the very same doubles.
    for (const char* key : {"objective_value", "rk4_max_position_deviation_m", "accel_effort_m2ps4",
                            "bank_effort_rad2", "path_length_m"}) {
      EXPECT_EQ(number(table, r, key), s[key].get<double>()) << key;
    }
    EXPECT_EQ(number(table, r, "weight_accel"), s["weights"]["accel"].get<double>());
    const nlohmann::json& t = s["targets"][0];
    EXPECT_EQ(number(table, r, "berg-a/min_distance_m"), t["min_distance_m"].get<double>());
    EXPECT_EQ(number(table, r, "berg-a/min_distance_t_s"), t["min_distance_t_s"].get<double>());
    EXPECT_EQ(std::stoi(cell(table, r, "berg-a/overflights")), t["overflights"].get<int>());
    EXPECT_EQ(number(table, r, "berg-a/uncertainty_integral_s"),
              t["uncertainty_integral"].get<double>());
    EXPECT_EQ(number(table, r, "berg-a/uncertainty_final"), t["uncertainty_final"].get<double>());
    EXPECT_EQ(number(table, r, "uncertainty_integral_total_s"),
              t["uncertainty_integral"].get<double>());
    EXPECT_EQ(number(table, r, "solve_wall_ms"),
              std::round(s["wall_time_s"].get<double>() * 1e6) / 1e3);
    EXPECT_TRUE(fs::exists(run_dir / "waypoints.csv"));
    EXPECT_TRUE(fs::exists(run_dir / "stderr.txt"));
    const nlohmann::json record = read_json(run_dir / "run.json");
    EXPECT_EQ(record["exit_code"], 0);
    EXPECT_EQ(record["outcome"], "solved");
  }
  // The uncertainty runs are scored by the same model as the quadratic ones: the scenario's
  // (k = 0.05), whatever the objective; the yardstick is present for every run.
  EXPECT_EQ(cell(table, 0, "kind"), "quadratic");
  EXPECT_FALSE(cell(table, 0, "uncertainty_final_total").empty());
  // summary.md: the same rows as a Markdown table.
  const std::string md = read_text(out / "summary.md");
  EXPECT_NE(md.find("| run | run_dir | kind | segments |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 3 | kind=uncertainty_segments=15 |"), std::string::npos) << md;
  fs::remove_all(out);
}

TEST(Batch, ZoneAndVesselColumnsMatchEachRunsSummaryJson) {
  const fs::path out = scratch_dir("zones");
  const CliRun run =
      run_cli("batch " + kSweepDir + "/zones.sweep.yaml --jobs 2 --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const SummaryTable table = read_summary(out);
  ASSERT_EQ(table.rows.size(), 2u);
  // After the per-target columns: the zone's two, then the distance to the vessel.
  const std::vector<std::string> tail(table.columns.end() - 3, table.columns.end());
  EXPECT_EQ(tail, (std::vector<std::string>{"zone_floe_min_clearance_m", "zone_floe_violated",
                                            "final_vessel_distance_m"}));
  for (std::size_t r = 0; r < 2; ++r) {
    ASSERT_EQ(table.rows[r].size(), table.columns.size());
    EXPECT_EQ(cell(table, r, "outcome"), "solved");
    const nlohmann::json s = read_json(out / cell(table, r, "run_dir") / "summary.json");
    const nlohmann::json& zone = s["zones"][0];
    const double clearance = number(table, r, "zone_floe_min_clearance_m");
    EXPECT_EQ(clearance, zone["min_clearance_m"].get<double>());
    EXPECT_EQ(cell(table, r, "zone_floe_violated"), "false");
    // The plan keeps the margin; the flown path at least stays out of the real circle, and
    // no farther from it than the start (sqrt(2) 30 m from its centre).
    EXPECT_GT(clearance, 0.0);
    EXPECT_LT(clearance, std::sqrt(2.0) * 30.0 - zone["radius_m"].get<double>());
    const double final_distance = number(table, r, "final_vessel_distance_m");
    EXPECT_EQ(final_distance, s["recovery"]["final_distance_m"].get<double>());
    EXPECT_GE(final_distance, 0.0);
    EXPECT_LE(final_distance, 90.0 + 0.5);  // within the recovery radius (RK4 tolerance)
  }
  // The sweep sorts summary.md by the zone's clearance (check_sort_metric knows the column).
  const std::string md = read_text(out / "summary.md");
  EXPECT_NE(md.find("sorted by `zone_floe_min_clearance_m`"), std::string::npos) << md;
  EXPECT_NE(md.find("| zone_floe_min_clearance_m | zone_floe_violated | final_vessel_distance_m |"),
            std::string::npos)
      << md;
  fs::remove_all(out);
}

// A batch without zones or a vessel has none of their columns.
TEST(Batch, NoZoneOrVesselColumnsWithoutThem) {
  std::vector<nlohmann::json> records = {
      {{"targets", {"berg-a"}}},
      {{"targets", {"berg-a"}}, {"zones", nlohmann::json::array()}, {"vessel", false}}};
  std::vector<const nlohmann::json*> pointers = {&records[0], &records[1]};
  for (const std::string& column : table_columns({}, pointers)) {
    EXPECT_EQ(column.rfind("zone_", 0), std::string::npos) << column;
    EXPECT_NE(column, "final_vessel_distance_m");
  }
  records[1]["zones"] = {"floe", 7};  // not a name: ignored
  records[1]["vessel"] = true;
  const std::vector<std::string> columns = table_columns({}, pointers);
  const std::vector<std::string> tail(columns.end() - 3, columns.end());
  EXPECT_EQ(tail, (std::vector<std::string>{"zone_floe_min_clearance_m", "zone_floe_violated",
                                            "final_vessel_distance_m"}));
}

TEST(Batch, JobsDoNotChangeTheSummary) {
  const fs::path one = scratch_dir("jobs1");
  const fs::path two = scratch_dir("jobs2");
  const CliRun a = run_cli("batch " + kSmallSweep + " --jobs 1 --out " + one.string());
  const CliRun b = run_cli("batch " + kSmallSweep + " --jobs 2 --out " + two.string());
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const SummaryTable x = read_summary(one);
  const SummaryTable y = read_summary(two);
  EXPECT_EQ(x.columns, y.columns);
  EXPECT_EQ(without_timing(x).rows, without_timing(y).rows);
  EXPECT_EQ(x.rows.size(), 4u);
  fs::remove_all(one);
  fs::remove_all(two);
}

TEST(Batch, MergedShardsEqualTheUnshardedSummary) {
  const fs::path whole = scratch_dir("whole");
  const fs::path s1 = scratch_dir("shard1");
  const fs::path s2 = scratch_dir("shard2");
  const fs::path merged = scratch_dir("merged");
  ASSERT_EQ(run_cli("batch " + kSmallSweep + " --jobs 2 --out " + whole.string()).exit_code, 0);
  const CliRun first =
      run_cli("batch " + kSmallSweep + " --shard 1/2 --jobs 1 --out " + s1.string());
  ASSERT_EQ(first.exit_code, 0) << first.output;
  ASSERT_EQ(
      run_cli("batch " + kSmallSweep + " --shard 2/2 --jobs 1 --out " + s2.string()).exit_code, 0);
  // Shard 1/2 holds runs 0 and 2.
  const SummaryTable part = read_summary(s1);
  ASSERT_EQ(part.rows.size(), 2u);
  EXPECT_EQ(cell(part, 0, "run"), "0");
  EXPECT_EQ(cell(part, 1, "run"), "2");

  const CliRun merge =
      run_cli("batch merge " + s2.string() + " " + s1.string() + " --out " + merged.string());
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  const SummaryTable x = read_summary(whole);
  const SummaryTable y = read_summary(merged);
  EXPECT_EQ(x.columns, y.columns);
  EXPECT_EQ(without_timing(x).rows, without_timing(y).rows);
  EXPECT_TRUE(fs::exists(merged / "kind=quadratic_segments=15" / "waypoints.csv"));
  EXPECT_EQ(read_json(merged / "batch.json"), read_json(whole / "batch.json"));

  // A shard alone is missing runs; a shard twice has runs twice.
  const fs::path bad = scratch_dir("merged_bad");
  const CliRun partial = run_cli("batch merge " + s1.string() + " --out " + bad.string());
  EXPECT_EQ(partial.exit_code, 2) << partial.output;
  EXPECT_NE(partial.output.find("2 of 4 runs"), std::string::npos) << partial.output;
  const CliRun twice =
      run_cli("batch merge " + s1.string() + " " + s1.string() + " --out " + bad.string());
  EXPECT_EQ(twice.exit_code, 2) << twice.output;
  const CliRun allowed = run_cli("batch merge " + s1.string() + " --partial --out " + bad.string());
  EXPECT_EQ(allowed.exit_code, 0) << allowed.output;
  EXPECT_EQ(read_summary(bad).rows.size(), 2u);

  // A shard run with another --set is a shard of another sweep.
  const fs::path other = scratch_dir("shard2_other_set");
  ASSERT_EQ(run_cli("batch " + kSmallSweep + " --shard 2/2 --jobs 1 --set solver.max_iter=2999" +
                    " --out " + other.string())
                .exit_code,
            0);
  const CliRun mixed =
      run_cli("batch merge " + s1.string() + " " + other.string() + " --out " + bad.string());
  EXPECT_EQ(mixed.exit_code, 2) << mixed.output;
  EXPECT_NE(mixed.output.find("--set"), std::string::npos) << mixed.output;

  // A user's directory as --out: refused, nothing in it touched.
  const fs::path mine = scratch_dir("merge_users_dir");
  write_file(mine / "notes.txt", "mine\n");
  const CliRun users =
      run_cli("batch merge " + s1.string() + " " + s2.string() + " --out " + mine.string());
  EXPECT_EQ(users.exit_code, 2) << users.output;
  EXPECT_NE(users.output.find("not written by iceplan"), std::string::npos) << users.output;
  EXPECT_EQ(std::distance(fs::directory_iterator(mine), fs::directory_iterator()), 1);
  EXPECT_EQ(read_text(mine / "notes.txt"), "mine\n");
  for (const fs::path& dir : {whole, s1, s2, merged, bad, other, mine}) fs::remove_all(dir);
}

TEST(Batch, MergeOfADirectoryWithABadManifestIsBadInput) {
  const fs::path dir = scratch_dir("bad_manifest");
  write_file(dir / "batch.json", R"({"runs": [{"index": 0, "name": "../escape"}], "axes": [],
"shard": {"index": 1, "count": 1}})");
  const CliRun run = run_cli("batch merge " + dir.string() + " --out " + (dir / "m").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("batch.json: expected runs of {index, name}"), std::string::npos)
      << run.output;
  write_file(dir / "batch.json", "[1, 2]");
  EXPECT_EQ(run_cli("batch merge " + dir.string() + " --out " + (dir / "m").string()).exit_code, 2);
  write_file(dir / "batch.json", "{\"runs\": [\n  {\"index\": 1e4000}");
  const CliRun broken = run_cli("batch merge " + dir.string() + " --out " + (dir / "m").string());
  EXPECT_EQ(broken.exit_code, 2) << broken.output;
  EXPECT_NE(broken.output.find("batch.json: not valid JSON"), std::string::npos) << broken.output;
  EXPECT_FALSE(fs::exists(dir / "m"));
  fs::remove_all(dir);
}

TEST(Batch, FailedRunIsRecordedAndTheBatchExitsThree) {
  const fs::path out = scratch_dir("fail");
  const CliRun run = run_cli("batch " + kSweepDir + "/fail.sweep.yaml --jobs 2 --out " +
                             out.string() + " --sort iterations:desc");
  EXPECT_EQ(run.exit_code, 3) << run.output;
  const SummaryTable table = read_summary(out);
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(cell(table, 0, "max_iter"), "3000");
  EXPECT_EQ(cell(table, 0, "outcome"), "solved");
  EXPECT_EQ(cell(table, 1, "max_iter"), "1");
  EXPECT_EQ(cell(table, 1, "outcome"), "failed");
  EXPECT_EQ(cell(table, 1, "exit_code"), "3");
  EXPECT_EQ(cell(table, 1, "status"), "Maximum_Iterations_Exceeded");
  EXPECT_EQ(cell(table, 1, "iterations"), "1");
  const std::string md = read_text(out / "summary.md");
  EXPECT_NE(md.find("### run 1: `max_iter=1`: failed (exit code 3, Maximum_Iterations_Exceeded)"),
            std::string::npos)
      << md;
  // Sorted by iterations, most first: the solved run's row comes before the failed one's.
  EXPECT_LT(md.find("| 0 | max_iter=3000 |"), md.find("| 1 | max_iter=1 |"));
  fs::remove_all(out);
}

// The small sweep run in-process by a stand-in for iceplan solve: a shell script, whose $5
// is its --out (the run folder).
struct FakeBatch {
  FakeBatch(const std::string& name, const std::string& script) : dir(scratch_dir(name)) {
    options.executable = write_file(dir / "fake_iceplan.sh", script);
    chmod(options.executable.c_str(), 0755);
    options.out_dir = (dir / "out").string();
    options.jobs = 2;
  }
  ~FakeBatch() { fs::remove_all(dir); }
  FakeBatch(const FakeBatch&) = delete;
  FakeBatch& operator=(const FakeBatch&) = delete;

  BatchResult run(const std::function<void(const BatchProgress&)>& progress = {}) const {
    return run_batch(sweep, runs, options, progress);
  }
  fs::path run_dir(std::size_t r) const { return dir / "out" / runs.at(r).name; }

  fs::path dir;
  Sweep sweep = load_sweep(kSmallSweep);
  std::vector<SweepRun> runs = expand_sweep(sweep);
  BatchOptions options;
};

TEST(Batch, CrashedRunsAreRecordedAndTheBatchGoesOn) {
  // Dies of a signal on one run and cannot write on the other.
  const FakeBatch batch("crash", R"(#!/bin/sh
echo "about to crash" >&2
case "$*" in *segments=15*) kill -SEGV $$ ;; esac
exit 2
)");
  int reported = 0;
  const BatchResult result = batch.run([&](const BatchProgress& p) { reported += p.run ? 1 : 0; });
  EXPECT_EQ(result.runs, 4);
  EXPECT_EQ(result.solved, 0);
  EXPECT_EQ(reported, 4);
  const SummaryTable table = read_summary(batch.dir / "out");
  ASSERT_EQ(table.rows.size(), 4u);
  EXPECT_EQ(cell(table, 0, "outcome"), "error");  // exit 2, no summary.json
  EXPECT_EQ(cell(table, 0, "exit_code"), "2");
  EXPECT_EQ(cell(table, 1, "outcome"), "crashed");
  EXPECT_EQ(cell(table, 1, "signal"), "SIGSEGV");
  EXPECT_EQ(cell(table, 1, "exit_code"), "");
  EXPECT_EQ(cell(table, 1, "iterations"), "");
  const nlohmann::json record = read_json(batch.run_dir(1) / "run.json");
  EXPECT_EQ(record["stderr_tail"], "about to crash\n");
  EXPECT_NE(read_text(batch.dir / "out" / "summary.md").find("about to crash"), std::string::npos);
}

TEST(Batch, AnUnreadableSummaryIsRecordedWithWhyAndMergeRefusesIt) {
  // Exits 0 with a summary.json cut short, as a full disk could leave it.
  const FakeBatch batch("cut_summary", R"(#!/bin/sh
printf '{"status": "Solve_Succeeded", "solved": tr' > "$5/summary.json"
exit 0
)");
  const BatchResult result = batch.run();
  EXPECT_EQ(result.solved, 0);
  const SummaryTable table = read_summary(batch.dir / "out");
  ASSERT_EQ(table.rows.size(), 4u);
  EXPECT_EQ(cell(table, 0, "outcome"), "error");
  const nlohmann::json record = read_json(batch.run_dir(0) / "run.json");
  const std::string error = record.value("summary_error", std::string());
  EXPECT_NE(error.find((batch.run_dir(0) / "summary.json").string()), std::string::npos) << error;
  EXPECT_NE(error.find("not valid JSON"), std::string::npos) << error;
  EXPECT_NE(error.find("line 1"), std::string::npos) << error;
  EXPECT_NE(read_text(batch.dir / "out" / "summary.md").find("could not be read"),
            std::string::npos);

  // Merging the directory reads those files as outside data: exit 2 naming the one that broke.
  const fs::path merged = batch.dir / "merged";
  const CliRun merge =
      run_cli("batch merge " + (batch.dir / "out").string() + " --out " + merged.string());
  EXPECT_EQ(merge.exit_code, 2) << merge.output;
  EXPECT_NE(merge.output.find("summary.json: not valid JSON"), std::string::npos) << merge.output;
  EXPECT_FALSE(fs::exists(merged));
}

TEST(Batch, RefusesAUsersOutputDirectoryAndTouchesNothing) {
  const fs::path mine = scratch_dir("users_dir");
  write_file(mine / "notes.txt", "mine\n");
  const CliRun run = run_cli("batch " + kSmallSweep + " --out " + mine.string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("'" + mine.string() + "' is not empty and was not written by iceplan"),
            std::string::npos)
      << run.output;
  EXPECT_EQ(run.output.find("runs of"), std::string::npos) << run.output;  // nothing started
  EXPECT_EQ(std::distance(fs::directory_iterator(mine), fs::directory_iterator()), 1);
  EXPECT_EQ(read_text(mine / "notes.txt"), "mine\n");
  fs::remove_all(mine);
}

// Reports on stderr what it finds of a previous batch, and exits 2.
constexpr const char* kReporter = R"(#!/bin/sh
test -f "$5/../batch.json" && echo manifest >&2
test -f "$5/../summary.csv" && echo stale-summary >&2
test -f "$5/old.txt" && echo stale-run-file >&2
exit 2
)";

TEST(Batch, ManifestComesFirstAndAPreviousBatchLeavesNothingBehind) {
  const FakeBatch batch("manifest_first", kReporter);
  for (int pass = 0; pass < 2; ++pass) {
    batch.run();  // the first leaves a summary and run files behind
    ASSERT_TRUE(fs::exists(batch.dir / "out" / "summary.csv"));
    for (std::size_t r = 0; r < batch.runs.size(); ++r) {
      const nlohmann::json record = read_json(batch.run_dir(r) / "run.json");
      EXPECT_EQ(record["stderr_tail"], "manifest\n") << "pass " << pass << ", run " << r;
    }
    write_file(batch.run_dir(0) / "old.txt", "a previous run's file\n");
  }
}

TEST(Batch, AUsersFolderWhereARunGoesStopsTheBatchBeforeAnyFolderIsEmptied) {
  const FakeBatch batch("run_folder_in_the_way", kReporter);
  batch.run();
  write_file(batch.run_dir(0) / "old.txt", "a previous run's file\n");
  fs::remove(batch.run_dir(3) / OutputDirectory::kMarker);  // now a user's folder
  EXPECT_THROW(batch.run(), InputError);
  EXPECT_TRUE(fs::exists(batch.run_dir(0) / "old.txt"));
  EXPECT_TRUE(fs::exists(batch.run_dir(3) / "run.json"));
}

TEST(Batch, ObjectivesAllRunsTheScenarioUnderEveryKind) {
  const fs::path out = scratch_dir("objectives");
  const CliRun run = run_cli("batch " + kBase + " --objectives all --jobs 2 --out " + out.string() +
                             " --sort uncertainty_integral_total_s");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const SummaryTable table = read_summary(out);
  ASSERT_EQ(table.rows.size(), 4u);
  EXPECT_EQ(cell(table, 0, "kind"), "quadratic");
  EXPECT_EQ(cell(table, 1, "weight_accel"), "100");   // norm: thesis 10, 100, 1
  EXPECT_EQ(cell(table, 2, "weight_target"), "100");  // exponential: 100, 1, 1
  EXPECT_EQ(cell(table, 3, "weight_bank"), "0.1");    // uncertainty: 10, 1, 0.1
  fs::remove_all(out);
}

TEST(Batch, ScenarioWithoutObjectivesAndBadArgumentsAreBadInput) {
  const CliRun scenario = run_cli("batch " + kBase);
  EXPECT_EQ(scenario.exit_code, 2) << scenario.output;
  EXPECT_NE(scenario.output.find("--objectives"), std::string::npos) << scenario.output;
  EXPECT_EQ(run_cli("batch " + kSmallSweep + " --shard 3/2").exit_code, 2);
  const CliRun sort = run_cli("batch " + kSmallSweep + " --sort no_such_metric --out " +
                              scratch_dir("never").string());
  EXPECT_EQ(sort.exit_code, 2) << sort.output;
  EXPECT_NE(sort.output.find("uncertainty_integral_total_s"), std::string::npos) << sort.output;
  EXPECT_FALSE(fs::exists(scratch_dir("never")));
}

// CLI11's own check answered `--jobs 0` with "Value 0 not in range 0.000000 to 1797...".
TEST(Batch, JobsZeroIsBadInputSayingWhatIsExpected) {
  const fs::path out = scratch_dir("jobs_zero");
  for (const char* jobs : {"0", "-2", "two"}) {
    const CliRun run =
        run_cli("batch " + kSmallSweep + " --jobs " + jobs + " --out " + out.string());
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_NE(run.output.find("--jobs"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("expected a whole number >= 1"), std::string::npos) << run.output;
    EXPECT_EQ(run.output.find("not in range"), std::string::npos) << run.output;
  }
  const CliRun radius =
      run_cli("batch " + kSmallSweep + " --overflight-radius-m 0 --out " + out.string());
  EXPECT_EQ(radius.exit_code, 2) << radius.output;
  EXPECT_NE(radius.output.find("--overflight-radius-m: expected a radius in metres > 0"),
            std::string::npos)
      << radius.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Batch, ListPrintsTheShardsRunsWithoutRunning) {
  const CliRun run = run_cli("batch " + kSmallSweep + " --shard 2/2 --list --out /nonexistent/x");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("1\tkind=quadratic_segments=15\t"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("3\tkind=uncertainty_segments=15\t"), std::string::npos);
  EXPECT_EQ(run.output.find("segments=10\t"), std::string::npos);
  EXPECT_FALSE(fs::exists("/nonexistent/x"));
}

TEST(SummaryCsv, QuotesOnlyWhatNeedsIt) {
  SummaryTable table;
  table.columns = {"a", "b"};
  table.rows = {{"1", "x,y"}, {"say \"hi\"", ""}};
  const std::string text = to_csv(table);
  EXPECT_EQ(text, "a,b\n1,\"x,y\"\n\"say \"\"hi\"\"\",\n");
  const SummaryTable back = parse_csv(text, "summary.csv");
  EXPECT_EQ(back.columns, table.columns);
  EXPECT_EQ(back.rows, table.rows);
}

// A stop request (what SIGINT/SIGTERM set in the CLI) after the first run has finished: no
// further run starts, and the summary covers every run, the unstarted ones as interrupted.
TEST(BatchStop, NoRunStartsAfterAStopRequestAndTheSummaryIsStillWritten) {
  FakeBatch batch("stop_between_runs", "#!/bin/sh\nexit 2\n");
  batch.options.jobs = 1;
  int finished = 0;
  batch.options.stop_requested = [&] { return finished >= 1; };
  const BatchResult result = batch.run([&](const BatchProgress& p) { finished += p.run ? 1 : 0; });
  EXPECT_EQ(result.runs, 4);
  const SummaryTable table = read_summary(batch.dir / "out");
  ASSERT_EQ(table.rows.size(), 4u);
  EXPECT_EQ(cell(table, 0, "outcome"), "error");  // it ran: exit 2
  for (std::size_t r = 1; r < 4; ++r) {
    EXPECT_EQ(cell(table, r, "outcome"), "interrupted") << r;
    EXPECT_EQ(read_json(batch.run_dir(r) / "run.json")["start_error"], "interrupted") << r;
    EXPECT_FALSE(fs::exists(batch.run_dir(r) / "stdout.txt")) << r;  // never started
  }
}

// Runs that are going when the stop comes are sent SIGTERM: the batch does not wait for them.
TEST(BatchStop, RunningRunsAreTerminatedAndMarkedInterrupted) {
  FakeBatch batch("stop_running", "#!/bin/sh\nexec sleep 30\n");
  batch.options.jobs = 2;
  const auto start = std::chrono::steady_clock::now();
  batch.options.stop_requested = [&] {
    return std::chrono::steady_clock::now() - start > std::chrono::milliseconds(300);
  };
  const BatchResult result = batch.run();
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
  const SummaryTable table = read_summary(batch.dir / "out");
  ASSERT_EQ(table.rows.size(), 4u);
  EXPECT_EQ(result.solved, 0);
  for (std::size_t r = 0; r < 4; ++r) EXPECT_EQ(cell(table, r, "outcome"), "interrupted") << r;
  EXPECT_EQ(cell(table, 0, "signal"), "SIGTERM");
  EXPECT_EQ(cell(table, 2, "signal"), "");  // never started
}

// The CLI: SIGTERM (Slurm's time limit, kill) once the first run has finished gives exit 130,
// a message, and a summary of the whole shard.
TEST(BatchStop, SigtermToTheCliWritesTheSummaryAndExits130) {
  const fs::path out = scratch_dir("sigterm_cli");
  const std::string script = std::string(ICEPLAN_CLI_PATH) + " batch " + kSmallSweep +
                             " --jobs 1 --out " + out.string() + " & pid=$!; while ! ls " +
                             out.string() + "/*/run.json >/dev/null 2>&1; do sleep 0.02; done; " +
                             "kill -TERM $pid; wait $pid; echo exit=$?";
  FILE* pipe = popen(("sh -c '" + script + "' 2>&1").c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) output.append(buffer.data(), n);
  pclose(pipe);
  EXPECT_NE(output.find("exit=130"), std::string::npos) << output;
  EXPECT_NE(output.find("interrupted"), std::string::npos) << output;
  const SummaryTable table = read_summary(out);
  ASSERT_EQ(table.rows.size(), 4u);
  int interrupted = 0;
  for (std::size_t r = 0; r < 4; ++r) interrupted += cell(table, r, "outcome") == "interrupted";
  EXPECT_GE(interrupted, 1);
  EXPECT_NE(cell(table, 0, "outcome"), "interrupted");  // the first run had finished

  // Interrupted runs count as missing when merging: --partial takes what finished.
  const fs::path merged = scratch_dir("sigterm_cli_merged");
  const CliRun strict = run_cli("batch merge " + out.string() + " --out " + merged.string());
  EXPECT_EQ(strict.exit_code, 2) << strict.output;
  EXPECT_NE(strict.output.find("--partial"), std::string::npos) << strict.output;
  const CliRun partial =
      run_cli("batch merge " + out.string() + " --partial --out " + merged.string());
  EXPECT_NE(partial.exit_code, 2) << partial.output;
  EXPECT_EQ(read_summary(merged).rows.size(), static_cast<std::size_t>(4 - interrupted));
  fs::remove_all(merged);
  fs::remove_all(out);
}

}  // namespace
}  // namespace iceplan
