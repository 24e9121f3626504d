// The team NLP (src/nlp/ with Scenario::team): its layout, and team solves: two UAVs from the same
// start kept apart along their flights, and a team recovered on the approach heading.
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

}  // namespace
}  // namespace iceplan
