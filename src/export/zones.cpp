// A circle zone drawn as a polygon (GeoJSON and KML have no circles): a regular polygon around
// the circle, never inside it, so that a keep-out zone on the map is never smaller than the
// one the planner kept clear of.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "export/zones.hpp"

namespace iceplan {

std::size_t zone_outline_vertices(double radius_m) {
  // A regular n-gon whose edges touch the circle has its vertices at r / cos(pi / n): it bulges
  // out by r (1 / cos(pi / n) - 1) at most. The fewest vertices within the bulge bound:
  // cos(pi / n) >= r / (r + bulge).
  const double max_half_angle = std::acos(radius_m / (radius_m + kZoneOutlineMaxBulge_m));
  const double needed = std::ceil(std::numbers::pi / max_half_angle);
  if (!(needed < static_cast<double>(kZoneOutlineMaxVertices))) return kZoneOutlineMaxVertices;
  return std::max(kZoneOutlineMinVertices, static_cast<std::size_t>(needed));
}

std::vector<LocalPoint> zone_outline(double centre_north_m, double centre_east_m, double radius_m) {
  const std::size_t n = zone_outline_vertices(radius_m);
  const double vertex_radius_m = radius_m / std::cos(std::numbers::pi / static_cast<double>(n));
  std::vector<LocalPoint> ring;
  ring.reserve(n + 1);
  for (std::size_t k = 0; k < n; ++k) {
    // From east towards north: counter-clockwise seen from above.
    const double angle = 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
    ring.push_back({centre_north_m + vertex_radius_m * std::sin(angle),
                    centre_east_m + vertex_radius_m * std::cos(angle), 0.0});
  }
  ring.push_back(ring.front());
  return ring;
}

}  // namespace iceplan
