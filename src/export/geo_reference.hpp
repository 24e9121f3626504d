// The checks on an export's geo-reference (src/export/geo_reference.cpp), for the exporters
// and the mission they make; resolve_geo_reference (iceplan/export.hpp) applies them.
#pragma once

#include <string>

#include "iceplan/geo.hpp"

namespace iceplan {

// The lowest flight altitude above the origin an export accepts: a mission at or below its home
// altitude would fly into the ground (or the sea) at every waypoint.
inline constexpr double kMinFlightAltitude_m = 1.0;

// Throws InputError naming `source` (e.g. "--origin", "summary.json") unless the latitude is
// in [-90, 90], the longitude in [-180, 180], every value finite and the flight altitude at
// least kMinFlightAltitude_m.
void validate_geo_reference(const GeoReference& geo, const std::string& source);

}  // namespace iceplan
