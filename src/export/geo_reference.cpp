// The geo-reference of an export: summary.json's geo, overridden by --origin and --altitude-m,
// and checked. The conversion itself is iceplan/geo.hpp's (src/geo/), shared with the loader.
#include <cmath>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "export/geo_reference.hpp"
#include "iceplan/errors.hpp"
#include "iceplan/export.hpp"
#include "text.hpp"

namespace iceplan {
namespace {

void require(bool ok, const std::string& source, const std::string& what, double value) {
  if (!ok) {
    throw InputError(source + ": " + what + ", got " + format_number(value));
  }
}

void require_flight_altitude(double altitude_m, const std::string& source) {
  require(std::isfinite(altitude_m) && altitude_m >= kMinFlightAltitude_m, source,
          "flight altitude above the origin must be a finite number of metres >= " +
              format_number(kMinFlightAltitude_m),
          altitude_m);
}

double parse_origin_number(std::string_view text, const std::string& whole) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  const std::optional<double> value = parse_number(text);
  if (!value) {
    throw InputError(
        "--origin: expected LAT,LON or LAT,LON,ALT in degrees and metres (e.g. "
        "--origin=75.0,-50.0,0), got '" +
        whole + "'");
  }
  return *value;
}

}  // namespace

void parse_origin(const std::string& text, GeoOverride& into) {
  std::vector<std::string_view> parts;
  std::string_view rest(text);
  for (std::size_t comma; (comma = rest.find(',')) != std::string_view::npos;) {
    parts.push_back(rest.substr(0, comma));
    rest.remove_prefix(comma + 1);
  }
  parts.push_back(rest);
  if (parts.size() != 2 && parts.size() != 3) parse_origin_number("", text);  // throws
  into.origin_lat_deg = parse_origin_number(parts[0], text);
  into.origin_lon_deg = parse_origin_number(parts[1], text);
  if (parts.size() == 3) into.origin_alt_m = parse_origin_number(parts[2], text);
}

GeoReference resolve_geo_reference(const ExportPlan& plan, const GeoOverride& override_geo) {
  const bool origin_given = override_geo.origin_lat_deg && override_geo.origin_lon_deg;
  if (!plan.geo && !origin_given) {
    throw InputError("no geo-reference for '" + plan.directory +
                     "': its summary.json has no \"geo\" (the scenario has no geo: section). "
                     "Give the local frame's origin with --origin LAT,LON[,ALT] (and the flight "
                     "altitude with --altitude-m), or add geo: {origin_lat_deg: ..., "
                     "origin_lon_deg: ..., altitude_m: ...} to the scenario and solve again");
  }
  GeoReference geo = plan.geo.value_or(GeoReference{});
  if (origin_given) {
    geo.origin_lat_deg = *override_geo.origin_lat_deg;
    geo.origin_lon_deg = *override_geo.origin_lon_deg;
  }
  if (override_geo.origin_alt_m) geo.origin_alt_m = *override_geo.origin_alt_m;
  const std::string summary_geo = plan.directory + "/summary.json: geo";
  if (override_geo.altitude_m) geo.altitude_m = *override_geo.altitude_m;
  require_flight_altitude(geo.altitude_m,
                          override_geo.altitude_m ? std::string("--altitude-m") : summary_geo);
  validate_geo_reference(geo, origin_given ? std::string("--origin") : summary_geo);
  return geo;
}

void validate_geo_reference(const GeoReference& geo, const std::string& source) {
  require(std::isfinite(geo.origin_lat_deg) && std::abs(geo.origin_lat_deg) <= 90.0, source,
          "origin latitude must be in [-90, 90] degrees", geo.origin_lat_deg);
  require(std::isfinite(geo.origin_lon_deg) && std::abs(geo.origin_lon_deg) <= 180.0, source,
          "origin longitude must be in [-180, 180] degrees", geo.origin_lon_deg);
  require(std::isfinite(geo.origin_alt_m), source, "origin altitude must be finite",
          geo.origin_alt_m);
  require_flight_altitude(geo.altitude_m, source);
}

}  // namespace iceplan
