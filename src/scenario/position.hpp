// A position of the scenario (the UAV's start, a target, a grid's origin, a zone's centre, the
// vessel): metres north and east of the origin, or latitude and longitude about the geo:
// origin. Every section reads its position here, so every section has the same rules.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "iceplan/scenario.hpp"
#include "scenario/validate.hpp"  // kLatitudeRange, kLongitudeRange
#include "scenario/yaml_reader.hpp"

namespace iceplan {

// The keys a section spells a position with.
struct PositionKeys {
  std::string_view north_m;
  std::string_view east_m;
  std::string_view lat_deg;
  std::string_view lon_deg;

  constexpr std::array<std::string_view, 4> all() const {
    return {north_m, east_m, lat_deg, lon_deg};
  }
};
inline constexpr PositionKeys kPositionKeys = {"north_m", "east_m", "lat_deg", "lon_deg"};
inline constexpr PositionKeys kGridOriginKeys = {"origin_north_m", "origin_east_m",
                                                 "origin_lat_deg", "origin_lon_deg"};

struct PlanePosition {
  double north_m = 0.0;
  double east_m = 0.0;
};

// The position `map` gives with `keys` (which its allowed keys include): north/east as
// written, or latitude/longitude placed on the tangent plane (tangent_plane_position). Fails at
// the key that is wrong when both forms or only one of a pair are given, when degrees come
// without a geo: origin, are out of range, or lie farther from the origin than
// kMaxTangentPlaneDistance_m.
PlanePosition read_position(const Map& map, const std::optional<GeoReference>& geo,
                            const PositionKeys& keys = kPositionKeys);

// The same check for degrees read from elsewhere (targets_from's GeoJSON): what is wrong with
// placing (lat, lon), already within range, on the plane, as "expected ..., got ..."; nullopt
// when nothing is.
std::optional<std::string> distance_problem(const GeoReference& geo, double latitude_deg,
                                            double longitude_deg);

}  // namespace iceplan
