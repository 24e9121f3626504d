#include "scenario/position.hpp"

#include <cmath>

#include "iceplan/geo.hpp"
#include "text.hpp"

namespace iceplan {
namespace {

std::string pair_of(std::string_view first, std::string_view second) {
  return std::string(first) + "/" + std::string(second);
}

}  // namespace

std::optional<std::string> distance_problem(const GeoReference& geo, double latitude_deg,
                                            double longitude_deg) {
  const double distance_m = distance_from_origin_m(geo, latitude_deg, longitude_deg);
  if (distance_m <= kMaxTangentPlaneDistance_m) return std::nullopt;
  // Kilometres to 0.1, never rounded down onto the limit itself.
  const double shown_km = std::ceil(distance_m / 100.0) / 10.0;
  return "expected a position within " + format_number(kMaxTangentPlaneDistance_m / 1000.0) +
         " km of the geo: origin (" + format_number(geo.origin_lat_deg) + ", " +
         format_number(geo.origin_lon_deg) + "), got one " + format_number(shown_km) +
         " km away: the planner's world is the tangent plane at the origin, which strays from "
         "the sea surface further out";
}

PlanePosition read_position(const Map& map, const std::optional<GeoReference>& geo,
                            const PositionKeys& keys) {
  const Value north = map[keys.north_m];
  const Value east = map[keys.east_m];
  const Value lat = map[keys.lat_deg];
  const Value lon = map[keys.lon_deg];
  const bool metres = north.present() || east.present();
  const bool degrees = lat.present() || lon.present();
  const std::string metre_keys = pair_of(keys.north_m, keys.east_m);
  const std::string degree_keys = pair_of(keys.lat_deg, keys.lon_deg);

  if (!degrees) {
    if (!metres) {
      north.fail_expected("a number (or " + degree_keys + " in place of " + metre_keys + ")");
    }
    return {north.number(), east.number()};
  }

  const Value& given = lat.present() ? lat : lon;
  if (metres) {
    given.fail("expected one position, in metres (" + metre_keys + ") or in degrees (" +
               degree_keys + "), got both: " +
               std::string(north.present() ? keys.north_m : keys.east_m) + " is given too");
  }
  if (!geo) {
    given.fail("a position in degrees (" + degree_keys + ") needs a geo: origin: add geo: " +
               "{origin_lat_deg: ..., origin_lon_deg: ...} or give " + metre_keys);
  }
  if (!lat.present()) {
    lat.fail_expected("a latitude" + kLatitudeRange.describe() + " beside " +
                      std::string(keys.lon_deg));
  }
  if (!lon.present()) {
    lon.fail_expected("a longitude" + kLongitudeRange.describe() + " beside " +
                      std::string(keys.lat_deg));
  }
  const double latitude_deg = lat.number(kLatitudeRange);
  const double longitude_deg = lon.number(kLongitudeRange);
  if (const auto problem = distance_problem(*geo, latitude_deg, longitude_deg)) {
    lat.fail(*problem);
  }
  const LocalPoint point = tangent_plane_position(*geo, latitude_deg, longitude_deg);
  return {point.north_m, point.east_m};
}

}  // namespace iceplan
