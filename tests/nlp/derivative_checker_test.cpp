// Ipopt's own derivative checker (derivative_test = second-order) on small instances of
// every objective kind, at a perturbed point where every term is active. It checks the
// assembly as Ipopt sees it: triplets, index style, multiplier signs, obj_factor.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "iceplan/solve.hpp"
#include "nlp/initial_guess.hpp"
#include "nlp/layout.hpp"
#include "nlp/target_windows.hpp"
#include "support/test_scenarios.hpp"

namespace iceplan {
namespace {

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Instance {
  ObjectiveKind kind;
  bool refined;  // segments of 0.5, 1.25, 0.75 and 1.5 s: node-weighted terms, per-segment T
  bool windowed = false;  // each target modelled on part of the horizon (solver.target_windows)
  bool visits = false;    // required visits (objective.observe_routed): a visit row per target
  int num_uavs = 1;       // a team (uavs:) with separation rows for every pair
};

class DerivativeCheckerTest : public ::testing::TestWithParam<Instance> {};

TEST_P(DerivativeCheckerTest, ReportsNoErrors) {
  // Ipopt's checker differences the whole objective: keep it O(1e2) (targets near the
  // straight path, unit target weight) so that rounding in f does not swamp the check.
  // Zones (static and moving) and the recovery: every path row is checked too.
  Scenario s = testing::with_zones(testing::small_scenario(GetParam().kind, 4, 2));
  if (GetParam().refined) s.horizon.refined_node_times_s = {0.0, 0.5, 1.75, 2.5, 4.0};
  if (GetParam().windowed) s.uncertainty_windows_s = {{1.5, 4.0}, {0.0, 2.5}};
  if (GetParam().visits) s.required_visits = {{0, 2.0, 15.0}, {1, 3.0, 10.0}};
  if (GetParam().num_uavs > 1) s = testing::with_team(s, GetParam().num_uavs, 45.0);
  s.targets[0].north_m = 20.0, s.targets[0].east_m = 40.0;
  s.targets[1].north_m = 35.0, s.targets[1].east_m = 20.0;
  s.objective.weights = {1.0, 1.0, 1.0};
  s.wind = {-5.0, 0.0};
  s.planner.wind_known = true;
  const std::filesystem::path log =
      std::filesystem::temp_directory_path() /
      ("iceplan_derivative_checker_" + std::string(to_string(GetParam().kind)) +
       (GetParam().refined ? "_refined" : "") + (GetParam().windowed ? "_windows" : "") +
       (GetParam().visits ? "_visits" : "") + std::to_string(GetParam().num_uavs) + ".txt");
  SolveOptions options;
  options.print_log = false;
  options.extra_ipopt_options = {{"derivative_test", std::string("second-order")},
                                 {"derivative_test_perturbation", 1e-7},
                                 {"max_iter", 0},
                                 {"output_file", log.string()},
                                 {"file_print_level", 5}};
  Planner planner(s, options);
  const Layout& layout = planner.layout();
  WarmStart start;
  start.z = straight_flight_guess(s, layout);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int j = 1; j < layout.num_nodes(); ++j) {
    for (int uav = 0; uav < layout.num_uavs(); ++uav) {
      start.z[layout.uav_state(j, uav, Layout::kNorth)] += 3 * unit(rng);
      start.z[layout.uav_state(j, uav, Layout::kHeading)] += 0.2 * unit(rng);
      start.z[layout.uav_input(j, uav, Layout::kAccel)] = unit(rng);
      start.z[layout.uav_input(j, uav, Layout::kBank)] = 0.3 * unit(rng);
    }
  }
  planner.solve(s, &start);
  const std::string text = read_file(log);
  std::filesystem::remove(log);
  ASSERT_NE(text.find("Starting derivative checker"), std::string::npos) << text.substr(0, 2000);
  EXPECT_NE(text.find("No errors detected by derivative checker."), std::string::npos)
      << text.substr(0, 4000);
}

INSTANTIATE_TEST_SUITE_P(
    EveryObjective, DerivativeCheckerTest,
    ::testing::Values(
        Instance{ObjectiveKind::kQuadratic, false}, Instance{ObjectiveKind::kNorm, false},
        Instance{ObjectiveKind::kExponential, false}, Instance{ObjectiveKind::kUncertainty, false},
        Instance{ObjectiveKind::kQuadratic, true}, Instance{ObjectiveKind::kUncertainty, true},
        Instance{ObjectiveKind::kUncertainty, false, true},
        Instance{ObjectiveKind::kUncertainty, false, true, true},
        Instance{ObjectiveKind::kUncertainty, false, false, false, 2},
        Instance{ObjectiveKind::kUncertainty, true, false, false, 3}),
    [](const ::testing::TestParamInfo<Instance>& param_info) {
      return std::string(to_string(param_info.param.kind)) +
             (param_info.param.refined ? "_refined_mesh" : "") +
             (param_info.param.windowed ? "_windows" : "") +
             (param_info.param.visits ? "_visits" : "") +
             (param_info.param.num_uavs > 1
                  ? "_" + std::to_string(param_info.param.num_uavs) + "_uavs"
                  : "");
    });

}  // namespace
}  // namespace iceplan
