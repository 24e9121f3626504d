// The start that flies the route: inside every bound, small Hermite-Simpson defects, and the
// bergs of a field passed over.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "iceplan/report.hpp"
#include "iceplan/route.hpp"
#include "iceplan/simulate.hpp"
#include "nlp/collocation_nlp.hpp"
#include "nlp/initial_guess.hpp"
#include "route/guidance.hpp"
#include "support/test_scenarios.hpp"

namespace iceplan {
namespace {

// Not "b" + std::to_string(i): GCC 12's -Wrestrict false positive (PR 105329).
std::string berg_name(int i) {
  std::string name = "b";
  name += std::to_string(i);
  return name;
}

Scenario six_bergs(double segment_length_s) {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 10, 0);
  s.horizon.segments = static_cast<int>(180.0 / segment_length_s);
  s.horizon.segment_length_s = segment_length_s;
  s.start = {0.0, 0.0, 15.0, 0.8};
  const double bergs[6][2] = {{250, 180}, {620, -150}, {900, 420},
                              {480, 760}, {1150, 980}, {150, 1100}};
  for (int i = 0; i < 6; ++i) {
    s.targets.push_back(testing::make_target(berg_name(i), bergs[i][0], bergs[i][1]));
  }
  s.initial_guess = InitialGuessKind::kRoute;
  return s;
}

TEST(RouteStart, StaysInsideEveryBoundWithSmallDefects) {
  for (double T : {1.0, 2.0}) {
    Scenario s = six_bergs(T);
    s.wind = {-3.0, 2.0};
    s.planner.wind_known = true;
    const CollocationNlp nlp(s);
    const Layout& layout = nlp.layout();
    const Eigen::VectorXd z = initial_guess(s, layout);
    for (int j = 0; j < layout.num_nodes(); ++j) {
      const double v = z[layout.state(j, Layout::kSpeed)];
      EXPECT_GT(v, s.bounds.speed_min_mps);
      EXPECT_LT(v, s.bounds.speed_max_mps);
      const double a = z[layout.input(j, Layout::kAccel)], phi = z[layout.input(j, Layout::kBank)];
      EXPECT_GT(a, s.bounds.accel_min_mps2);
      EXPECT_LT(a, s.bounds.accel_max_mps2);
      EXPECT_GT(phi, s.bounds.bank_min_rad);
      EXPECT_LT(phi, s.bounds.bank_max_rad);
      for (int t = 0; t < layout.num_modelled_targets(); ++t)
        EXPECT_GE(z[layout.uncertainty(j, t)], 0.0);
    }
    // The UAV rows' defects: RK4 at T/10 against Hermite-Simpson, small for these segments.
    std::vector<double> g(layout.num_constraints());
    ASSERT_TRUE(nlp.constraints(z.data(), g.data()));
    double worst_uav = 0.0;
    for (int seg = 0; seg < layout.num_segments(); ++seg) {
      for (int i = 0; i < Layout::kNumUavStates; ++i) {
        worst_uav = std::max(worst_uav, std::abs(g[layout.defect_row(seg, i)]));
      }
    }
    EXPECT_LT(worst_uav, T <= 1.0 ? 0.05 : 0.5) << "T = " << T;
    // The uncertainties are made to satisfy their own defects (not the RK4 flight's U, which
    // misses them by hundreds at b T = 5): to rounding, relative to U. At b T = 10 a segment
    // that enters the footprint has no root with U >= 0 (Hermite-Simpson's midpoint overshoots):
    // there the start keeps the bound.
    if (T > 1.0) continue;
    double worst_target = 0.0, largest_u = 0.0;
    for (int seg = 0; seg < layout.num_segments(); ++seg) {
      for (const int t : layout.segment_targets(seg)) {
        worst_target = std::max(worst_target, std::abs(g[layout.target_row(seg, t)]));
        largest_u = std::max(largest_u, z[layout.uncertainty(seg + 1, t)]);
      }
    }
    EXPECT_GT(largest_u, 1000.0);
    EXPECT_LT(worst_target, 1e-10 * largest_u) << "T = " << T;
  }
}

TEST(RouteStart, PassesOverEveryRoutedBerg) {
  const Scenario s = six_bergs(1.0);
  const Route route = plan_route(s);
  ASSERT_EQ(route.visits.size(), 6u);
  const Eigen::MatrixXd inputs = route::guided_inputs(s, route);
  ContinuousModel model = planner_model(s);
  const Trajectory flight = simulate_inputs(model, start_state(s, 6), inputs, 1.0);
  const PathScore score = score_sampled_path(flight.t_s, flight.states, model.targets, 5.0);
  for (std::size_t t = 0; t < s.targets.size(); ++t) {
    // Within the sensor footprint 1/k = 20 m of every berg.
    EXPECT_LT(score.targets[t].min_distance_m, 20.0) << s.targets[t].name;
    EXPECT_TRUE(score.targets[t].observed);
  }
}

TEST(RouteStart, ComesHomeToTheVessel) {
  Scenario s = six_bergs(1.0);
  s.horizon.segments = 240;
  s.vessel = Vessel{0.0, 0.0, 2.0, 0.5};
  s.recovery = Recovery{};
  s.recovery->radius_m = 60.0;
  const Route route = plan_route(s);
  EXPECT_TRUE(route.returns_to_vessel);
  const Eigen::MatrixXd inputs = route::guided_inputs(s, route);
  const Trajectory flight = simulate_inputs(planner_model(s), start_state(s, 6), inputs, 1.0);
  const std::optional<double> home = final_vessel_distance_m(flight.t_s, flight.states, s.vessel);
  ASSERT_TRUE(home.has_value());
  EXPECT_LT(*home, 60.0);
}

// With an approach heading the way home ends on the vessel lined up with it: the guided flight
// alone ends inside the circle and within the tolerance (the NLP then holds it there exactly).
TEST(RouteStart, ComesHomeOnTheApproachHeading) {
  for (const double heading : {-2.5, 0.3, 2.0}) {
    Scenario s = six_bergs(1.0);
    s.horizon.segments = 240;
    s.vessel = Vessel{0.0, 0.0, 2.0, 0.5};
    s.recovery = Recovery{};
    s.recovery->radius_m = 60.0;
    s.recovery->heading_rad = heading;
    const Route route = plan_route(s);
    ASSERT_TRUE(route.returns_to_vessel);
    const Eigen::MatrixXd inputs = route::guided_inputs(s, route);
    const Trajectory flight = simulate_inputs(planner_model(s), start_state(s, 6), inputs, 1.0);
    const std::optional<double> home = final_vessel_distance_m(flight.t_s, flight.states, s.vessel);
    const std::optional<double> off = final_heading_error_rad(flight.states, s.recovery);
    ASSERT_TRUE(home.has_value() && off.has_value());
    EXPECT_LT(*home, 60.0) << "heading " << heading;
    EXPECT_LT(*off, s.recovery->heading_tolerance_rad) << "heading " << heading;
  }
}

TEST(RouteStart, KeepsOutOfKeepOutZones) {
  Scenario s = six_bergs(1.0);
  Zone out;  // on the straight line from b2 (620, -150) to b3 (900, 420)
  out.name = "trawler";
  out.kind = ZoneKind::kKeepOut;
  out.north_m = 760.0, out.east_m = 135.0, out.radius_m = 60.0, out.margin_m = 5.0;
  s.zones.push_back(out);
  const Route route = plan_route(s);
  const Eigen::MatrixXd inputs = route::guided_inputs(s, route);
  const Trajectory flight = simulate_inputs(planner_model(s), start_state(s, 6), inputs, 1.0);
  const std::vector<ZoneReport> zones = zone_clearances(flight.t_s, flight.states, s.zones);
  EXPECT_GT(zones[0].min_clearance_m, 0.0);
}

}  // namespace
}  // namespace iceplan
