// A circle zone drawn as a polygon (src/export/zones.cpp), for the GeoJSON and KML exports.
#pragma once

#include <cstddef>
#include <vector>

#include "iceplan/geo.hpp"

namespace iceplan {

// The outline drawn for a circle zone: a regular polygon that encloses the circle (its edges
// touch it: the vertices lie at radius / cos(pi / n)), with n the vertex count that keeps it
// within kZoneOutlineMaxBulge_m of the circle, and at least kZoneOutlineMinVertices.
inline constexpr std::size_t kZoneOutlineMinVertices = 72;
inline constexpr std::size_t kZoneOutlineMaxVertices = 1440;
inline constexpr double kZoneOutlineMaxBulge_m = 1.0;
std::size_t zone_outline_vertices(double radius_m);
// The closed ring (the first vertex repeated last), counter-clockwise seen from above, as
// RFC 7946 wants a polygon's exterior ring; on the local north/east plane.
std::vector<LocalPoint> zone_outline(double centre_north_m, double centre_east_m, double radius_m);

}  // namespace iceplan
