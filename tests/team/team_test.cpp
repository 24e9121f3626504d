// Several UAVs on one field (iceplan/team.hpp): the team's rollout against the one-UAV model,
// the yardstick's counting (coverage once, information from every UAV), the separation radius of
// a shared launch, the layout of a team NLP, the route split, and team solves: two UAVs from the
// same start kept apart, and the file set of a team plan.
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

// A team plan of straight, level flights from each UAV's start (inputs 0), states by fly_team.
Solution straight_team_plan(const Scenario& s) {
  Solution plan;
  plan.num_segments = s.horizon.segments;
  plan.mesh = s.horizon.node_mesh();
  std::vector<Eigen::MatrixXd> inputs(s.team.size(),
                                      Eigen::MatrixXd::Zero(s.horizon.segments + 1, 2));
  const std::vector<Trajectory> flights = fly_team(s, inputs, plan.mesh);
  for (std::size_t u = 0; u < s.team.size(); ++u) {
    UavPlan part;
    part.name = s.team[u].name;
    part.inputs = inputs[u];
    part.states.resize(plan.num_nodes(), flights[u].states.cols());
    for (int j = 0; j < plan.num_nodes(); ++j) {
      part.states.row(j) = flights[u].states.row(j * kSimulationSubsteps);
    }
    plan.team.push_back(std::move(part));
  }
  plan.states = plan.team[0].states;
  plan.inputs = plan.team[0].inputs;
  return plan;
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
  const TeamReport report = evaluate_team_plan(both, straight_team_plan(both));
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
  const TeamReport single_pass = evaluate_team_plan(one, straight_team_plan(one));
  EXPECT_EQ(single_pass.targets[0].observed_by, (std::vector<int>{0}));
  EXPECT_LT(report.uncertainty_integral, single_pass.uncertainty_integral - 100.0);
  EXPECT_LT(report.targets[0].uncertainty_final, 0.5 * single_pass.targets[0].uncertainty_final);
  // Every UAV's report carries the team's uncertainty, not its own pass's.
  EXPECT_EQ(report.uavs[1].uncertainty_integral, report.uncertainty_integral);
}

TEST(SeparationRadius, ASharedLaunchRampsUpToTheSeparationAtHalfThePartingRate) {
  Scenario s = crossing_team(true);
  s.team[1].start = s.team[0].start;  // the same point
  s.separation_m = 30.0;
  EXPECT_EQ(separation_radius_m(s, 0, 1, 0.0), 0.0);
  const double speed = 15.0, bank = s.bounds.bank_max_rad;
  const double rate = kGravity_mps2 * std::tan(bank) / speed, radius = speed / rate;
  EXPECT_NEAR(separation_radius_m(s, 0, 1, 1.0), radius * (1.0 - std::cos(rate)), 1e-12);
  EXPECT_EQ(separation_radius_m(s, 0, 1, 60.0), 30.0);
  double previous = 0.0;
  for (double t = 0.0; t <= 20.0; t += 0.25) {  // never shrinks
    EXPECT_GE(separation_radius_m(s, 0, 1, t), previous);
    previous = separation_radius_m(s, 0, 1, t);
  }
  s.team[1].start.east_m = 100.0;  // apart from the start: the separation throughout
  EXPECT_EQ(separation_radius_m(s, 0, 1, 0.0), 30.0);
}

TEST(TeamLayout, EveryUavHasItsStatesAndInputsAndPathRowsOnce) {
  const Layout layout(3, 2, 1, true, {}, {}, 3, true);
  EXPECT_EQ(layout.num_uavs(), 3);
  EXPECT_EQ(layout.num_uav_pairs(), 3);
  EXPECT_EQ(layout.uav_pair(2), std::make_pair(1, 2));
  EXPECT_EQ(layout.node_size(), 3 * 6 + 2);
  std::set<int> variables;
  for (int j = 0; j < layout.num_nodes(); ++j) {
    for (int u = 0; u < 3; ++u) {
      for (int i = 0; i < 4; ++i) EXPECT_TRUE(variables.insert(layout.uav_state(j, u, i)).second);
      for (int i = 0; i < 2; ++i) EXPECT_TRUE(variables.insert(layout.uav_input(j, u, i)).second);
    }
    for (int t = 0; t < 2; ++t) EXPECT_TRUE(variables.insert(layout.uncertainty(j, t)).second);
  }
  EXPECT_EQ(static_cast<int>(variables.size()), layout.num_variables());
  std::set<int> rows;
  for (int s = 0; s < 3; ++s) {
    for (int u = 0; u < 3; ++u) {
      for (int i = 0; i < 4; ++i) EXPECT_TRUE(rows.insert(layout.uav_rows(s, u) + i).second);
      EXPECT_TRUE(rows.insert(layout.zone_midpoint_row(s, 0, u)).second);
    }
    for (int t = 0; t < 2; ++t) EXPECT_TRUE(rows.insert(layout.target_row(s, t)).second);
    for (int p = 0; p < 3; ++p)
      EXPECT_TRUE(rows.insert(layout.separation_midpoint_row(s, p)).second);
  }
  for (int j = 1; j <= 3; ++j) {
    for (int u = 0; u < 3; ++u) {
      EXPECT_TRUE(rows.insert(layout.zone_node_row(j, 0, u)).second);
      EXPECT_TRUE(rows.insert(layout.recovery_row(j, u)).second);
      EXPECT_EQ(layout.constraint_stage(layout.recovery_row(j, u)), j);
    }
    for (int p = 0; p < 3; ++p) {
      EXPECT_TRUE(rows.insert(layout.separation_node_row(j, p)).second);
      EXPECT_EQ(layout.constraint_stage(layout.separation_node_row(j, p)), j);
      EXPECT_EQ(layout.constraint_stage(layout.separation_midpoint_row(j - 1, p)), j);
    }
  }
  EXPECT_EQ(static_cast<int>(rows.size()), layout.num_constraints());
  EXPECT_EQ(*rows.rbegin(), layout.num_constraints() - 1);
}

// Eight targets in two clusters, east and west of a shared start.
Scenario two_clusters(int num_uavs) {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 120, 0, 1.0);
  for (int i = 0; i < 8; ++i) {
    const double side = i < 4 ? 1.0 : -1.0;
    s.targets.push_back(testing::make_target(std::string(1, static_cast<char>('a' + i)),
                                             150.0 * (i % 4), side * (500.0 + 60.0 * (i % 2))));
  }
  s.start = {0.0, 0.0, 15.0, 0.0};
  const UavState starts[3] = {s.start, {0.0, 40.0, 15.0, 0.0}, {0.0, -40.0, 15.0, 0.0}};
  for (int u = 0; u < num_uavs && num_uavs > 1; ++u) {
    s.team.push_back(
        {std::string("uav-").append(1, static_cast<char>('a' + u)), starts[u], s.bounds, {}});
  }
  s.initial_guess = InitialGuessKind::kRoute;
  return s;
}

TEST(TeamRoutes, EveryTargetIsOnOneTourAtMostAndTwoUavsTakeOneClusterEach) {
  const Scenario s = two_clusters(2);
  const std::vector<Route> routes = plan_team_routes(s);
  ASSERT_EQ(routes.size(), 2u);
  std::set<int> routed;
  std::vector<std::set<int>> sides(2);
  for (std::size_t u = 0; u < 2; ++u) {
    for (const RouteVisit& v : routes[u].visits) {
      EXPECT_TRUE(routed.insert(v.target).second) << "target " << v.target << " on two tours";
      sides[u].insert(v.target < 4 ? 1 : -1);
    }
  }
  EXPECT_EQ(routed.size(), 8u);
  EXPECT_EQ(sides[0].size(), 1u);  // a cluster each: sectors of the sweep
  EXPECT_EQ(sides[1].size(), 1u);
  EXPECT_NE(*sides[0].begin(), *sides[1].begin());
  // One UAV cannot tour both clusters in the horizon.
  const Route alone = plan_route(two_clusters(1));
  EXPECT_LT(alone.visits.size(), 8u);
}

TEST(TeamSolve, TwoUavsFromTheSameStartKeepTheSeparationAlongTheirFlights) {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 40, 0, 1.0);
  s.targets.push_back(testing::make_target("east", 120.0, 200.0));
  s.targets.push_back(testing::make_target("west", 120.0, -200.0));
  s.targets.push_back(testing::make_target("ahead", 350.0, 0.0));
  s.start = {0.0, 0.0, 14.0, 0.0};
  s.team = {{"a", s.start, s.bounds, {}}, {"b", s.start, s.bounds, {}}};
  s.separation_m = 25.0;
  s.initial_guess = InitialGuessKind::kRoute;
  s.objective.min_bank_share = kFieldMinBankShare;
  validate(s);
  SolveOptions options;
  options.print_log = false;
  const Solution plan = solve(s, options);
  ASSERT_TRUE(plan.summary.solved) << plan.summary.status;
  ASSERT_EQ(plan.team.size(), 2u);
  // The plan's nodes hold the ramp, then the separation.
  for (int j = 1; j < plan.num_nodes(); ++j) {
    const double d = std::hypot(plan.team[0].states(j, 0) - plan.team[1].states(j, 0),
                                plan.team[0].states(j, 1) - plan.team[1].states(j, 1));
    EXPECT_GE(d, separation_radius_m(s, 0, 1, plan.time_s(j)) - 1e-6) << "node " << j;
  }
  const TeamReport report = evaluate_team_plan(s, plan);
  EXPECT_FALSE(report.separation_violated)
      << "closest " << report.min_separation_m << " m at " << report.min_separation_t_s << " s";
  EXPECT_EQ(report.observed, 3);
  EXPECT_LT(report.rk4_max_position_deviation_m, 1.0);
}

// Both UAVs of a team end inside the recovery circle, apart, each on the approach heading.
TEST(TeamSolve, EveryUavIsRecoveredOnTheApproachHeadingAndKeptApart) {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 50, 0, 1.0);
  s.targets.push_back(testing::make_target("east", 150.0, 150.0));
  s.targets.push_back(testing::make_target("west", 150.0, -150.0));
  s.start = {0.0, 0.0, 14.0, 0.0};
  s.team = {{"a", {0.0, 0.0, 14.0, 0.0}, s.bounds, {}},
            {"b", {0.0, 40.0, 14.0, 0.0}, s.bounds, {}}};
  s.separation_m = 20.0;
  s.vessel = Vessel{-50.0, 0.0, 2.0, 0.0};
  s.recovery = Recovery{};
  s.recovery->radius_m = 40.0;
  s.recovery->heading_rad = M_PI;  // back south, towards the vessel
  s.initial_guess = InitialGuessKind::kRoute;
  s.objective.min_bank_share = kFieldMinBankShare;
  validate(s);
  SolveOptions options;
  options.print_log = false;
  const Solution plan = solve(s, options);
  ASSERT_TRUE(plan.summary.solved) << plan.summary.status;
  const int last = plan.num_nodes() - 1;
  for (const UavPlan& part : plan.team) {
    const double t = plan.time_s(last);
    EXPECT_LE(std::hypot(part.states(last, 0) - s.vessel->north_at(t),
                         part.states(last, 1) - s.vessel->east_at(t)),
              40.0 + 1e-6)
        << part.name;
    EXPECT_LE(std::abs(std::remainder(part.states(last, 3) - M_PI, 2.0 * M_PI)),
              s.recovery->heading_tolerance_rad + 1e-6)
        << part.name;
  }
  EXPECT_GE(std::hypot(plan.team[0].states(last, 0) - plan.team[1].states(last, 0),
                       plan.team[0].states(last, 1) - plan.team[1].states(last, 1)),
            20.0 - 1e-6);
  EXPECT_FALSE(evaluate_team_plan(s, plan).separation_violated);
  // Two cannot end inside a 40 m circle more than 80 m apart.
  s.separation_m = 85.0;
  try {
    validate(s);
    ADD_FAILURE() << "separation_m 85 with a 40 m recovery circle was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("separation_m"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("at most 80 m"), std::string::npos) << e.what();
  }
}

TEST(TeamOutputs, EachUavHasItsOneUavFileSetAndTheTeamItsSummary) {
  const Scenario s = crossing_team(true);
  const Solution plan = straight_team_plan(s);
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
