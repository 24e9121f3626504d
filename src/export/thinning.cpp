// Fewer waypoints than nodes: every Nth, or Douglas-Peucker within a distance on the local
// north/east plane (the plane the planner flies in; altitude is constant).
#include "export/thinning.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "iceplan/errors.hpp"
#include "iceplan/export.hpp"
#include "text.hpp"

namespace iceplan {
namespace {

// Distance from p to the segment [a, b] in the north/east plane.
double distance_to_segment(const LocalPoint& p, const LocalPoint& a, const LocalPoint& b) {
  const double dn = b.north_m - a.north_m;
  const double de = b.east_m - a.east_m;
  const double length2 = dn * dn + de * de;
  double s = 0.0;
  if (length2 > 0.0) {
    s = ((p.north_m - a.north_m) * dn + (p.east_m - a.east_m) * de) / length2;
    s = std::clamp(s, 0.0, 1.0);
  }
  return std::hypot(p.north_m - (a.north_m + s * dn), p.east_m - (a.east_m + s * de));
}

}  // namespace

void validate_thinning(const Thinning& thinning) {
  if (thinning.every < 1) {
    throw InputError("--every: expected a whole number >= 1, got " +
                     std::to_string(thinning.every));
  }
  if (!std::isfinite(thinning.tolerance_m) || thinning.tolerance_m < 0.0) {
    throw InputError("--tolerance-m: expected a distance in metres >= 0, got " +
                     format_number(thinning.tolerance_m));
  }
}

std::vector<std::size_t> thin_every(std::size_t num_nodes, int every) {
  std::vector<std::size_t> kept;
  if (num_nodes == 0) return kept;
  const auto step = static_cast<std::size_t>(std::max(every, 1));
  for (std::size_t i = 0; i < num_nodes; i += step) kept.push_back(i);
  if (kept.back() != num_nodes - 1) kept.push_back(num_nodes - 1);
  return kept;
}

std::vector<std::size_t> thin_to_tolerance(const std::vector<LocalPoint>& path,
                                           double tolerance_m) {
  if (path.size() <= 2) return thin_every(path.size(), 1);
  std::vector<bool> keep(path.size(), false);
  keep.front() = keep.back() = true;
  // An explicit stack of [first, last] stretches: a long flown.csv would recurse deeply.
  std::vector<std::pair<std::size_t, std::size_t>> stretches{{0, path.size() - 1}};
  while (!stretches.empty()) {
    const auto [first, last] = stretches.back();
    stretches.pop_back();
    double farthest_m = -1.0;
    std::size_t farthest = first;
    for (std::size_t i = first + 1; i < last; ++i) {
      const double d = distance_to_segment(path[i], path[first], path[last]);
      if (d > farthest_m) {
        farthest_m = d;
        farthest = i;
      }
    }
    if (farthest_m > tolerance_m) {
      keep[farthest] = true;
      stretches.emplace_back(first, farthest);
      stretches.emplace_back(farthest, last);
    }
  }
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (keep[i]) kept.push_back(i);
  }
  return kept;
}

std::vector<std::size_t> thin_nodes(const ExportPlan& plan, const Thinning& thinning) {
  validate_thinning(thinning);
  if (thinning.tolerance_m > 0.0) {
    std::vector<LocalPoint> path;
    path.reserve(plan.nodes.size());
    for (const PlanNode& node : plan.nodes) path.push_back({node.north_m, node.east_m, 0.0});
    return thin_to_tolerance(path, thinning.tolerance_m);
  }
  return thin_every(plan.nodes.size(), thinning.every);
}

}  // namespace iceplan
