// The local frame and WGS84 (iceplan/geo.hpp): placing degrees on the tangent plane is the exact
// inverse of how metres become degrees, over the whole distance positions in degrees may lie
// from the origin, and the distance used to limit them grows over the whole globe.
#include <gtest/gtest.h>

#include <cmath>

#include "iceplan/geo.hpp"

namespace iceplan {
namespace {

constexpr double kDegreesToRadians = 3.14159265358979323846 / 180.0;

TEST(GeoLocalFrame, TangentPlanePositionInvertsToGeodeticOnThePlane) {
  for (const GeoReference geo :
       {GeoReference{75.0, -50.0, 0.0, 100.0}, GeoReference{-68.5, 170.0, 500.0, 100.0},
        GeoReference{89.9, 0.0, 0.0, 100.0}}) {
    for (const double distance_m : {0.0, 1.0, 5'000.0, 50'000.0, 99'000.0}) {
      for (double azimuth = 0.0; azimuth < 360.0; azimuth += 45.0) {
        const double north_m = distance_m * std::cos(azimuth * kDegreesToRadians);
        const double east_m = distance_m * std::sin(azimuth * kDegreesToRadians);
        const GeoPoint point = to_geodetic(geo, {north_m, east_m, 0.0});
        const LocalPoint back =
            tangent_plane_position(geo, point.latitude_deg, point.longitude_deg);
        EXPECT_NEAR(back.north_m, north_m, 1e-6) << geo.origin_lat_deg << " " << distance_m;
        EXPECT_NEAR(back.east_m, east_m, 1e-6) << geo.origin_lat_deg << " " << distance_m;
        EXPECT_EQ(back.up_m, 0.0);
      }
    }
  }
}

// LocalCartesian's own forward map at the origin's height puts a point on the ellipsoid, below
// the plane; its horizontal part differs from the plane's point by about d^3 / 2R^2.
TEST(GeoLocalFrame, OnThePlaneDiffersFromTheEllipsoidPointByTheCurvature) {
  const GeoReference geo{75.0, -50.0, 0.0, 100.0};
  const GeoPoint near{75.0 + 10'000.0 / 111'600.0, -50.0, 0.0};  // about 10 km north
  const LocalPoint on_plane = tangent_plane_position(geo, near.latitude_deg, near.longitude_deg);
  const LocalPoint on_ground = to_local(geo, near);
  EXPECT_NEAR(on_ground.up_m, -7.8, 0.1);  // d^2 / 2R below the plane
  EXPECT_GT(on_plane.north_m, on_ground.north_m);
  EXPECT_NEAR(on_plane.north_m - on_ground.north_m, 0.012, 0.002);
}

TEST(GeoLocalFrame, DistanceFromOriginIsAlongTheGroundOverTheWholeGlobe) {
  const GeoReference geo{75.0, -50.0, 0.0, 100.0};
  EXPECT_EQ(distance_from_origin_m(geo, 75.0, -50.0), 0.0);
  // One degree of latitude at 75.5 N: the meridional radius of curvature there.
  EXPECT_NEAR(distance_from_origin_m(geo, 76.0, -50.0), 111'623.0, 5.0);
  // The antipode is half a meridian away, not near the origin as its tangent-plane
  // projection would be.
  EXPECT_NEAR(distance_from_origin_m(geo, -75.0, 130.0), 20'003'931.0, 1.0);
  EXPECT_GT(distance_from_origin_m(geo, -75.0, 130.0), kMaxTangentPlaneDistance_m);
}

}  // namespace
}  // namespace iceplan
