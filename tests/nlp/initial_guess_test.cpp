// Initial points: the straight-flight RK4 guess (thesis 3.9) and the collocation guess that
// satisfies the NLP's own defects.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "nlp/collocation_nlp.hpp"
#include "nlp/initial_guess.hpp"
#include "support/test_scenarios.hpp"

namespace iceplan {
namespace {

double max_defect(const Scenario& s, const Eigen::VectorXd& z) {
  const CollocationNlp nlp(s);
  std::vector<double> g(nlp.layout().num_constraints());
  EXPECT_TRUE(nlp.constraints(z.data(), g.data()));
  double worst = 0.0;
  for (double v : g) worst = std::max(worst, std::abs(v));
  return worst;
}

Scenario four_drifting_targets_in_known_wind() {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 30, 4);
  s.wind = {-5.0, 1.0};
  s.planner.wind_known = true;
  s.planner.targets_constant_velocity = true;
  for (Target& t : s.targets) t.drift_north_mps = 1.5, t.drift_east_mps = -0.5;
  return s;
}

TEST(InitialGuess, StraightFlightStartsAtTheStartWithZeroInputs) {
  const Scenario s = four_drifting_targets_in_known_wind();
  const Layout layout(s.horizon.segments, s.num_modelled_targets());
  const Eigen::VectorXd z = straight_flight_guess(s, layout);
  EXPECT_DOUBLE_EQ(z[layout.state(0, Layout::kSpeed)], 11.2);
  EXPECT_DOUBLE_EQ(z[layout.uncertainty(0, 3)], 100.0);
  for (int j = 0; j < layout.num_nodes(); ++j) {
    EXPECT_EQ(z[layout.input(j, Layout::kAccel)], 0.0);
    EXPECT_EQ(z[layout.input(j, Layout::kBank)], 0.0);
    EXPECT_DOUBLE_EQ(z[layout.state(j, Layout::kHeading)], 1.0);  // straight: psi constant
  }
  // Ground track = air velocity plus the known wind.
  const double expected_north = 30.0 * (11.2 * std::cos(1.0) - 5.0);
  EXPECT_NEAR(z[layout.state(30, Layout::kNorth)], expected_north, 1e-9);
}

TEST(InitialGuess, CollocationGuessHasAllDefectsBelow1e9) {
  Scenario s = four_drifting_targets_in_known_wind();
  const Layout layout(s.horizon.segments, s.num_modelled_targets());
  const Eigen::VectorXd collocation = collocation_guess(s, layout);
  EXPECT_LT(max_defect(s, collocation), 1e-9);
  // The RK4 guess is close to it but does not satisfy the defects exactly.
  const Eigen::VectorXd rk4 = straight_flight_guess(s, layout);
  EXPECT_GT(max_defect(s, rk4), 1e-9);
  EXPECT_LT((collocation - rk4).cwiseAbs().maxCoeff(), 5.0);
}

TEST(InitialGuess, ScenarioKeySelectsTheGuess) {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 10, 2);
  const Layout layout(s.horizon.segments, s.num_modelled_targets());
  s.initial_guess = InitialGuessKind::kCollocation;
  EXPECT_LT(max_defect(s, initial_guess(s, layout)), 1e-9);
  s.initial_guess = InitialGuessKind::kStraight;
  EXPECT_EQ(initial_guess(s, layout), straight_flight_guess(s, layout));
}

TEST(InitialGuess, AlternativeStartsTurnToTheirHeadingThenFlyStraight) {
  Scenario s = testing::small_scenario(ObjectiveKind::kUncertainty, 30, 2);
  const Layout layout(s.horizon.segments, s.num_modelled_targets());
  const int last = layout.num_nodes() - 1;
  std::vector<double> changes;
  for (int i = 1; i <= kMaxAlternativeStarts; ++i) {
    const double change = alternative_start_heading_change_rad(i);
    changes.push_back(change);
    const Eigen::VectorXd z = initial_guess(s, layout, i);
    // A turn of about the change (first-order hold of a tan: within a few degrees), at the
    // bank bound on its side, then level: heading constant, bank zero, at the end.
    const double turned = z[layout.state(last, Layout::kHeading)] - s.start.heading_rad;
    EXPECT_NEAR(turned, change, 0.05) << "start " << i;
    EXPECT_EQ(z[layout.input(0, Layout::kBank)],
              change > 0 ? s.bounds.bank_max_rad : s.bounds.bank_min_rad);
    EXPECT_EQ(z[layout.input(last, Layout::kBank)], 0.0);
    EXPECT_DOUBLE_EQ(z[layout.state(last - 1, Layout::kHeading)],
                     z[layout.state(last, Layout::kHeading)]);
    for (int j = 0; j < layout.num_nodes(); ++j) EXPECT_EQ(z[layout.input(j, Layout::kAccel)], 0.0);
    // The turn is flown by the one rollout: the guess's defects are as small as straight
    // flight's (RK4 against Hermite-Simpson).
    EXPECT_LT(max_defect(s, z), 10 * max_defect(s, straight_flight_guess(s, layout)) + 1e-6);
  }
  // Sixteen distinct headings: +-22.5 .. +-180 degrees, right (+) first.
  std::sort(changes.begin(), changes.end());
  for (int m = 1; m <= 8; ++m) {
    EXPECT_NEAR(changes[8 - m], -m * M_PI / 8, 1e-15);
    EXPECT_NEAR(changes[7 + m], m * M_PI / 8, 1e-15);
  }
  EXPECT_GT(alternative_start_heading_change_rad(1), 0.0);
  EXPECT_EQ(initial_guess(s, layout, 0), initial_guess(s, layout));
  EXPECT_THROW(initial_guess(s, layout, kMaxAlternativeStarts + 1), std::invalid_argument);
  EXPECT_THROW(alternative_start_heading_change_rad(0), std::invalid_argument);
}

}  // namespace
}  // namespace iceplan
