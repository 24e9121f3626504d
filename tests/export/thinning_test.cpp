// Thinning a path for a mission: every Nth node, and Douglas-Peucker within its tolerance band.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "export/plan_fixtures.hpp"
#include "export/thinning.hpp"
#include "iceplan/export.hpp"

namespace {

using iceplan::LocalPoint;
using iceplan::testing::expect_input_error;
using iceplan::testing::kOfflinePlanDir;

TEST(Thinning, EveryNthKeepsTheLastNode) {
  EXPECT_EQ(iceplan::thin_every(31, 5), (std::vector<std::size_t>{0, 5, 10, 15, 20, 25, 30}));
  EXPECT_EQ(iceplan::thin_every(31, 7), (std::vector<std::size_t>{0, 7, 14, 21, 28, 30}));
  EXPECT_EQ(iceplan::thin_every(3, 100), (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(iceplan::thin_every(4, 1).size(), 4u);
  expect_input_error([] { iceplan::validate_thinning({0, 0.0}); }, {"--every"});
  expect_input_error([] { iceplan::validate_thinning({1, -1.0}); }, {"--tolerance-m"});
}

TEST(Thinning, ToleranceDropsCollinearNodes) {
  std::vector<LocalPoint> line;
  for (int i = 0; i <= 20; ++i) line.push_back({3.0 * i, -2.0 * i, 0.0});
  EXPECT_EQ(iceplan::thin_to_tolerance(line, 0.01), (std::vector<std::size_t>{0, 20}));
}

double distance_to_polyline(double north, double east, const std::vector<LocalPoint>& line) {
  double best = INFINITY;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const double dn = line[i + 1].north_m - line[i].north_m;
    const double de = line[i + 1].east_m - line[i].east_m;
    const double length2 = dn * dn + de * de;
    const double s =
        length2 > 0.0
            ? std::clamp(((north - line[i].north_m) * dn + (east - line[i].east_m) * de) / length2,
                         0.0, 1.0)
            : 0.0;
    best = std::min(best,
                    std::hypot(north - line[i].north_m - s * dn, east - line[i].east_m - s * de));
  }
  return best;
}

// The farthest any point of `from` (sampled densely along each segment) is from `to`.
double one_sided_distance(const std::vector<LocalPoint>& from, const std::vector<LocalPoint>& to) {
  double worst = 0.0;
  for (std::size_t i = 0; i + 1 < from.size(); ++i) {
    for (int k = 0; k <= 64; ++k) {
      const double s = k / 64.0;
      worst = std::max(worst, distance_to_polyline(
                                  from[i].north_m + s * (from[i + 1].north_m - from[i].north_m),
                                  from[i].east_m + s * (from[i + 1].east_m - from[i].east_m), to));
    }
  }
  return worst;
}

TEST(Thinning, ThinnedPathNeverLeavesTheToleranceBand) {
  // The b09 plan (a turn and a loop over its target) and a dense spiral, as flown.csv has.
  std::vector<LocalPoint> b09;
  for (const iceplan::PlanNode& node :
       iceplan::read_plan_directory(kOfflinePlanDir.string()).nodes) {
    b09.push_back({node.north_m, node.east_m, 0.0});
  }
  std::vector<LocalPoint> spiral;
  for (int i = 0; i < 600; ++i) {
    const double angle = 0.05 * i;
    spiral.push_back({(20.0 + 0.4 * i) * std::cos(angle), (20.0 + 0.4 * i) * std::sin(angle), 0.0});
  }
  for (const std::vector<LocalPoint>* path : {&b09, &spiral}) {
    std::size_t previous_kept = path->size() + 1;
    for (const double tolerance_m : {0.25, 1.0, 3.0, 10.0, 40.0}) {
      const std::vector<std::size_t> kept = iceplan::thin_to_tolerance(*path, tolerance_m);
      ASSERT_GE(kept.size(), 2u);
      EXPECT_EQ(kept.front(), 0u);
      EXPECT_EQ(kept.back(), path->size() - 1);
      std::vector<LocalPoint> thinned;
      for (const std::size_t k : kept) thinned.push_back((*path)[k]);
      EXPECT_LE(one_sided_distance(thinned, *path), tolerance_m + 1e-9) << tolerance_m;
      EXPECT_LE(one_sided_distance(*path, thinned), tolerance_m + 1e-9) << tolerance_m;
      EXPECT_LE(kept.size(), previous_kept) << "a looser band never needs more waypoints";
      previous_kept = kept.size();
    }
    EXPECT_LT(previous_kept, path->size() / 3) << "40 m thins a path of tens of metres a lot";
  }
}

}  // namespace
