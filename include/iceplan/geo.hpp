// The planner's local frame and WGS84: the one place north/east metres and latitude/longitude
// are converted, for the scenario loader (positions given in degrees), summary.json (positions
// written in both forms) and the exporters (missions in degrees). GeographicLib's
// LocalCartesian on WGS84 does the geometry.
#pragma once

namespace iceplan {

// Local north/east frame origin in WGS84 and the constant flight altitude.
struct GeoReference {
  double origin_lat_deg = 0.0;
  double origin_lon_deg = 0.0;
  double origin_alt_m = 0.0;
  double altitude_m = 100.0;  // above the origin
};

struct GeoPoint {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double height_m = 0.0;
};

struct LocalPoint {
  double north_m = 0.0;
  double east_m = 0.0;
  double up_m = 0.0;
};

// The planner's local frame is the tangent plane at the origin (GeographicLib::LocalCartesian
// on WGS84): x east, y north, z up, with the origin at origin_alt_m. Heights are GeographicLib's
// (above the ellipsoid).
GeoPoint to_geodetic(const GeoReference& geo, const LocalPoint& local);
LocalPoint to_local(const GeoReference& geo, const GeoPoint& point);

// The planner is flat: its north/east plane is the tangent plane at the origin (up = 0), and a
// position on it has the latitude and longitude of to_geodetic(geo, {north, east, 0}). That is
// how summary.json and the exporters turn metres into degrees, so
// tangent_plane_position(geo, lat, lon) is its exact inverse: the point of the plane where the
// ellipsoid normal through (lat, lon) meets it (up_m = 0). Requires the point to be well within
// a quarter of the globe of the origin (kMaxTangentPlaneDistance_m), where the normal meets the
// plane at all.
LocalPoint tangent_plane_position(const GeoReference& geo, double latitude_deg,
                                  double longitude_deg);

// The distance along the ground (the WGS84 geodesic) from the origin to (lat, lon): what a
// limit on how far a position may be is measured in, defined over the whole globe (the tangent
// plane has no point for the far hemisphere).
double distance_from_origin_m(const GeoReference& geo, double latitude_deg, double longitude_deg);

// How far from the origin a position given in degrees may be. The planner's world is the
// tangent plane; the ground falls away below it (d^2 / 2R: 780 m at 100 km) and distances on it
// grow faster than along the ground (about d^3 / 3R^2 from the origin: 8 m at 100 km, and
// distances between two points there are 0.025 % long). Far beyond this the plane is no
// longer a model of the sea the UAV flies over.
inline constexpr double kMaxTangentPlaneDistance_m = 100'000.0;

}  // namespace iceplan
