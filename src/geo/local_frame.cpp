// Local north/east/up <-> WGS84, by GeographicLib rather than hand-written trigonometry: its
// LocalCartesian goes through geocentric coordinates exactly, so the round trip is good to
// nanometres over any distance a UAV flies.
#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/LocalCartesian.hpp>

#include "iceplan/geo.hpp"

namespace iceplan {
namespace {

GeographicLib::LocalCartesian frame_of(const GeoReference& geo) {
  return GeographicLib::LocalCartesian(geo.origin_lat_deg, geo.origin_lon_deg, geo.origin_alt_m);
}

}  // namespace

GeoPoint to_geodetic(const GeoReference& geo, const LocalPoint& local) {
  GeoPoint point;
  frame_of(geo).Reverse(local.east_m, local.north_m, local.up_m, point.latitude_deg,
                        point.longitude_deg, point.height_m);
  return point;
}

LocalPoint to_local(const GeoReference& geo, const GeoPoint& point) {
  LocalPoint local;
  frame_of(geo).Forward(point.latitude_deg, point.longitude_deg, point.height_m, local.east_m,
                        local.north_m, local.up_m);
  return local;
}

// Geodetic coordinates are affine in the height along one normal, and so are local ones: two
// points of the normal through (lat, lon), a metre apart, give the line, and its crossing of
// up = 0 is exact (to rounding), not an iteration.
LocalPoint tangent_plane_position(const GeoReference& geo, double latitude_deg,
                                  double longitude_deg) {
  const GeographicLib::LocalCartesian frame = frame_of(geo);
  LocalPoint low;
  LocalPoint high;
  frame.Forward(latitude_deg, longitude_deg, geo.origin_alt_m, low.east_m, low.north_m, low.up_m);
  frame.Forward(latitude_deg, longitude_deg, geo.origin_alt_m + 1.0, high.east_m, high.north_m,
                high.up_m);
  const double per_metre_up = high.up_m - low.up_m;  // the cosine between the two normals
  const double s = -low.up_m / per_metre_up;
  return {low.north_m + s * (high.north_m - low.north_m),
          low.east_m + s * (high.east_m - low.east_m), 0.0};
}

double distance_from_origin_m(const GeoReference& geo, double latitude_deg, double longitude_deg) {
  double distance_m = 0.0;
  GeographicLib::Geodesic::WGS84().Inverse(geo.origin_lat_deg, geo.origin_lon_deg, latitude_deg,
                                           longitude_deg, distance_m);
  return distance_m;
}

}  // namespace iceplan
