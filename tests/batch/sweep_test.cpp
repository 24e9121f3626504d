// Sweep files in-process: the cartesian product of the axes in file order, the objective axis
// with its weights, named alternatives and axis names, shards; and every bad sweep file, exit 2
// before any run with the file, line and key named.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "batch/batch_fixtures.hpp"
#include "iceplan/errors.hpp"

namespace iceplan {
namespace {

namespace fs = std::filesystem;
using testing::batch_scratch_dir;
using testing::CliRun;
using testing::kBase;
using testing::kSmallSweep;
using testing::kSweepDir;
using testing::read_text;
using testing::run_cli;
using testing::write_file;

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
  const fs::path dir = batch_scratch_dir("sweep_weights");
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
  const fs::path dir = batch_scratch_dir("sweep_named");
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
  const fs::path dir = batch_scratch_dir("sweep_hessian");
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

// A uavs axis: each run's team is the base's UAV launched that many times, the sweep's separation.
TEST(Sweep, TeamSizeAxisMakesTeamsOfTheBasesUav) {
  const Sweep sweep = load_sweep(kSweepDir + "/team_sizes.sweep.yaml");
  EXPECT_EQ(sweep.separation_m, 25.0);
  const std::vector<SweepRun> runs = expand_sweep(sweep);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].name, "uavs=1");
  const auto has = [](const SweepRun& run, const std::string& key) {
    return std::any_of(run.overrides.begin(), run.overrides.end(),
                       [&](const Override& o) { return o.key_path == key; });
  };
  EXPECT_FALSE(has(runs[0], "uavs"));  // one UAV: the base as it is
  for (std::size_t r = 1; r < 3; ++r) {
    const Scenario scenario = load_scenario(kBase, runs[r].overrides);
    ASSERT_EQ(scenario.num_uavs(), static_cast<int>(r) + 1) << runs[r].name;
    EXPECT_EQ(scenario.separation_m, 25.0);
    const Scenario base = load_scenario(kBase);
    for (const TeamUav& uav : scenario.team) {
      EXPECT_EQ(uav.start.north_m, base.start.north_m);
      EXPECT_EQ(uav.start.heading_rad, base.start.heading_rad);
      EXPECT_EQ(uav.bounds.bank_max_rad, base.bounds.bank_max_rad);
    }
    EXPECT_EQ(scenario.team.back().name, "uav-" + std::to_string(r + 1));
  }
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
  const fs::path out = batch_scratch_dir(std::string("bad_") + bad.file);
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
                      BadSweep{"bad_kind_entry.sweep.yaml", 6, "axes.objective.kind[1].weight"},
                      BadSweep{"bad_team_size.sweep.yaml", 4, "axes.uavs[1]"}),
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
  EXPECT_EQ(count, 13);
}

}  // namespace
}  // namespace iceplan
