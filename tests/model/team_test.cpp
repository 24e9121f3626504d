// Several UAVs on one field (iceplan/team.hpp, src/model/team.cpp): the team's rollout against
// the one-UAV model, the yardstick's counting (coverage once, information from every UAV), the
// separation radius of a shared launch, and a team plan's file sets (src/output/writers.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "iceplan/dynamics.hpp"
#include "iceplan/errors.hpp"
#include "iceplan/report.hpp"
#include "iceplan/route.hpp"
#include "iceplan/simulate.hpp"
#include "iceplan/solve.hpp"
#include "iceplan/team.hpp"
#include "iceplan/writers.hpp"
#include "nlp/layout.hpp"
#include "support/team_plans.hpp"
#include "support/test_scenarios.hpp"

namespace iceplan {
namespace {

// One target at the origin; UAV a flies north over it from 150 m south, UAV b either over it
// too (10 s later, from 300 m south) or far to the east (never near it).
Scenario crossing_team(bool both_over_target) {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 30, 1, 1.0);
  s.targets[0].north_m = 0.0, s.targets[0].east_m = 0.0;
  s.targets[0].uncertainty = {0.0, 5.0, 0.05, 100.0, 100.0};
  s.team.push_back({"a", {-150.0, 0.0, 15.0, 0.0}, s.bounds, {}});
  s.team.push_back({"b", {-300.0, both_over_target ? 0.0 : 5000.0, 15.0, 0.0}, s.bounds, {}});
  s.start = s.team[0].start;
  return s;
}

TEST(FlyTeam, AFarUavLeavesTheUncertaintyOfTheOneUavModel) {
  const Scenario s = crossing_team(false);
  const std::vector<Eigen::MatrixXd> inputs(2, Eigen::MatrixXd::Zero(31, 2));
  const std::vector<Trajectory> team = fly_team(s, inputs, s.horizon.node_mesh());
  const Scenario alone = uav_scenario(s, 0);
  const Trajectory one =
      simulate_inputs(planner_model(alone), start_state(alone, 1), inputs[0], 1.0);
  ASSERT_EQ(team[0].states.rows(), one.states.rows());
  // b exp(-k 5 km) adds nothing; the midpoint interpolant is within RK4's own error.
  const Eigen::Index last = one.states.rows() - 1;
  EXPECT_NEAR(team[0].states(last, state::uncertainty(0)), one.states(last, state::uncertainty(0)),
              1e-6 * one.states(last, state::uncertainty(0)));
  double largest = 0.0;
  for (Eigen::Index r = 0; r <= last; ++r) {
    largest = std::max(largest, std::abs(team[0].states(r, state::uncertainty(0)) -
                                         one.states(r, state::uncertainty(0))));
    // Both UAVs' rows carry the team's uncertainty.
    EXPECT_EQ(team[1].states(r, state::uncertainty(0)), team[0].states(r, state::uncertainty(0)));
  }
  EXPECT_LT(largest, 1e-4);
  // Kinematics are each UAV's own: b flies straight north from its start.
  EXPECT_NEAR(team[1].states(last, state::kNorth), -300.0 + 15.0 * 30.0, 1e-9);
  EXPECT_NEAR(team[1].states(last, state::kEast), 5000.0, 1e-9);
}

TEST(TeamReport, ABergOverflownByBothCountsOnceForCoverageAndTwiceInTheInformation) {
  const Scenario both = crossing_team(true);
  const TeamReport report = evaluate_team_plan(both, testing::straight_team_plan(both));
  ASSERT_EQ(report.targets.size(), 1u);
  EXPECT_EQ(report.targets[0].observed_by, (std::vector<int>{0, 1}));
  EXPECT_EQ(report.targets[0].overflown_by, (std::vector<int>{0, 1}));
  EXPECT_EQ(report.observed, 1);  // once, though two UAVs saw it
  EXPECT_EQ(report.overflown, 1);
  // Each UAV's own report counts its own pass.
  EXPECT_EQ(report.uavs[0].observed, 1);
  EXPECT_EQ(report.uavs[1].observed, 1);
  // The information has both passes: less uncertainty than after either UAV's pass alone.
  const Scenario one = crossing_team(false);
  const TeamReport single_pass = evaluate_team_plan(one, testing::straight_team_plan(one));
  EXPECT_EQ(single_pass.targets[0].observed_by, (std::vector<int>{0}));
  EXPECT_LT(report.uncertainty_integral, single_pass.uncertainty_integral - 100.0);
  EXPECT_LT(report.targets[0].uncertainty_final, 0.5 * single_pass.targets[0].uncertainty_final);
  // Every UAV's report carries the team's uncertainty, not its own pass's.
  EXPECT_EQ(report.uavs[1].uncertainty_integral, report.uncertainty_integral);
}

TEST(SeparationRadius, ASharedLaunchRampsUpToTheSeparation) {
  Scenario s = crossing_team(true);
  s.team[1].start = s.team[0].start;  // the same point
  s.separation_m = 30.0;
  EXPECT_EQ(separation_radius_m(s, 0, 1, 0.0), 0.0);
  const double speed = 15.0, bank = s.bounds.bank_max_rad;
  const double rate = kGravity_mps2 * std::tan(bank) / speed, radius = speed / rate;
  // Half of what one turning away from one flying straight on part by.
  EXPECT_NEAR(separation_radius_m(s, 0, 1, 1.0), 0.5 * radius * (1.0 - std::cos(rate)), 1e-12);
  // The plan holds three quarters of it, and the margin once that fits.
  EXPECT_NEAR(planned_separation_radius_m(s, 0, 1, 1.0), 0.75 * radius * (1.0 - std::cos(rate)),
              1e-12);
  EXPECT_EQ(planned_separation_radius_m(s, 0, 1, 60.0), 30.0 + 2.0 * s.horizon.max_deviation_m);
  EXPECT_EQ(separation_radius_m(s, 0, 1, 60.0), 30.0);
  double previous = 0.0;
  for (double t = 0.0; t <= 20.0; t += 0.25) {  // never shrinks
    EXPECT_GE(separation_radius_m(s, 0, 1, t), previous);
    previous = separation_radius_m(s, 0, 1, t);
  }
  s.team[1].start.east_m = 100.0;  // apart from the start: the separation throughout
  EXPECT_EQ(separation_radius_m(s, 0, 1, 0.0), 30.0);
}

TEST(TeamOutputs, EachUavHasItsOneUavFileSetAndTheTeamItsSummary) {
  const Scenario s = crossing_team(true);
  const Solution plan = testing::straight_team_plan(s);
  const TeamReport report = evaluate_team_plan(s, plan);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "iceplan_team_outputs_test";
  std::filesystem::remove_all(dir);
  write_team_outputs(dir.string(), s, plan, report);
  for (const char* uav : {"a", "b"}) {
    for (const char* file :
         {"waypoints.csv", "inputs.csv", "uncertainty.csv", "simulation.csv", "summary.json"}) {
      EXPECT_TRUE(std::filesystem::exists(dir / uav / file)) << uav << "/" << file;
    }
  }
  std::ifstream in(dir / "team_summary.json");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("\"observed_by\": [\n        \"a\",\n        \"b\"\n      ]"),
            std::string::npos)
      << text.str();
  // b's waypoints are b's own flight, 150 m behind a.
  std::ifstream b_waypoints(dir / "b" / "waypoints.csv");
  std::string header, first;
  std::getline(b_waypoints, header);
  std::getline(b_waypoints, first);
  EXPECT_NE(first.find("-300"), std::string::npos) << first;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace iceplan
