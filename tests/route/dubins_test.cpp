// Dubins paths: known cases, every word's end pose reached, and the free-heading path to a point
// against the six-word path minimised over the final heading (two independent constructions).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "route/dubins.hpp"

namespace iceplan::route {
namespace {

double heading_difference(double a, double b) { return std::abs(wrap_to_pi(a - b)); }

TEST(Dubins, StraightAheadIsTheDistance) {
  const DubinsPath path = shortest_dubins_path({0, 0, 0}, {100, 0, 0}, 10.0);
  EXPECT_NEAR(path.length_m(), 100.0, 1e-9);
}

TEST(Dubins, UTurnIsHalfACircle) {
  // Heading 0 (north), a positive turn goes east: the pose 2r east, heading south.
  const DubinsPath path = shortest_dubins_path({0, 0, 0}, {0, 20, M_PI}, 10.0);
  EXPECT_NEAR(path.length_m(), M_PI * 10.0, 1e-9);
}

TEST(Dubins, SamePoseIsZero) {
  EXPECT_NEAR(shortest_dubins_path({5, 7, 1.0}, {5, 7, 1.0}, 10.0).length_m(), 0.0, 1e-9);
}

TEST(Dubins, EveryPathEndsAtItsGoal) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> position(-200.0, 200.0), angle(-M_PI, M_PI),
      radius(5.0, 80.0);
  for (int i = 0; i < 2000; ++i) {
    const Pose from{position(rng), position(rng), angle(rng)};
    const Pose to{position(rng), position(rng), angle(rng)};
    const double r = radius(rng);
    const DubinsPath path = shortest_dubins_path(from, to, r);
    const Pose end = pose_along(from, path, path.length_m());
    ASSERT_NEAR(end.north_m, to.north_m, 1e-6) << i;
    ASSERT_NEAR(end.east_m, to.east_m, 1e-6) << i;
    ASSERT_LT(heading_difference(end.heading_rad, to.heading_rad), 1e-7) << i;
    // Never shorter than the straight line, never longer than the chord plus two full circles.
    const double chord = std::hypot(to.north_m - from.north_m, to.east_m - from.east_m);
    ASSERT_GE(path.length_m(), chord - 1e-9);
    ASSERT_LE(path.length_m(), chord + 4.0 * M_PI * r + 1e-9);
  }
}

TEST(Dubins, PathToAPointIsTheShortestOverFinalHeadings) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> position(-120.0, 120.0), angle(-M_PI, M_PI);
  const double r = 30.0;
  for (int i = 0; i < 200; ++i) {
    const Pose from{0.0, 0.0, angle(rng)};
    const double north = position(rng), east = position(rng);
    const PointPath direct = shortest_path_to_point(from, north, east, r);
    double best = std::numeric_limits<double>::infinity(), best_heading = 0.0;
    constexpr int kHeadings = 3600;
    for (int h = 0; h < kHeadings; ++h) {
      const double heading = 2.0 * M_PI * h / kHeadings;
      const double length = shortest_dubins_path(from, {north, east, heading}, r).length_m();
      if (length < best) best = length, best_heading = heading;
    }
    // The heading grid is 0.1 degree: the minimum over it lies a little above the true one.
    ASSERT_LE(direct.length_m, best + 1e-6)
        << i << " heading " << from.heading_rad << " to (" << north << ", " << east
        << ") best heading " << best_heading;
    ASSERT_GE(direct.length_m, best - 0.05) << i << " at (" << north << ", " << east << ")";
    if (best - direct.length_m < 0.01 && direct.length_m > 1.0) {
      EXPECT_LT(heading_difference(direct.arrival_heading_rad, best_heading), 0.05) << i;
    }
  }
}

TEST(Dubins, PointInsideATurnCircleIsReachedAfterAFirstArc) {
  // r = 30 from (0, 0) heading north: the positive turn's circle is centred at (0, 30), so the
  // point (-1, 5), just behind and beside, lies inside it; the path still exists and is no
  // shorter than the six-word path to its arrival pose.
  EXPECT_NEAR(shortest_path_to_point({0, 0, 0}, 2.0, 0.0, 30.0).length_m, 2.0, 1e-9);
  const PointPath beside = shortest_path_to_point({0, 0, 0}, -1.0, 5.0, 30.0);
  ASSERT_TRUE(std::isfinite(beside.length_m));
  EXPECT_GT(beside.length_m, 30.0);
  EXPECT_NEAR(
      shortest_dubins_path({0, 0, 0}, {-1.0, 5.0, beside.arrival_heading_rad}, 30.0).length_m(),
      beside.length_m, 1e-3);
}

}  // namespace
}  // namespace iceplan::route
