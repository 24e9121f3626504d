// The geo-reference of an export: GeographicLib's round trip, the axes the right way round,
// the origin option, and which of summary.json and the options wins.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "export/geo_reference.hpp"
#include "export/plan_fixtures.hpp"
#include "iceplan/export.hpp"

namespace {

using iceplan::GeoReference;
using iceplan::LocalPoint;
using iceplan::testing::expect_input_error;
using iceplan::testing::kOfflinePlanDir;

GeoReference reference_at(double lat_deg, double lon_deg) {
  GeoReference geo;
  geo.origin_lat_deg = lat_deg;
  geo.origin_lon_deg = lon_deg;
  geo.origin_alt_m = 0.0;
  geo.altitude_m = 100.0;
  return geo;
}

TEST(GeoReference, RoundTripWithinAMillimetreOverTenKilometresAt75North) {
  const GeoReference geo = reference_at(75.0, -50.0);
  double worst_m = 0.0;
  for (double north = -5000.0; north <= 5000.0; north += 250.0) {
    for (double east = -5000.0; east <= 5000.0; east += 250.0) {
      for (const double up : {0.0, 100.0}) {
        const iceplan::GeoPoint point = iceplan::to_geodetic(geo, {north, east, up});
        const LocalPoint back = iceplan::to_local(geo, point);
        worst_m =
            std::max(worst_m, std::hypot(back.north_m - north, back.east_m - east, back.up_m - up));
      }
    }
  }
  EXPECT_LT(worst_m, 1e-3);
}

// Independent of GeographicLib: a kilometre north or east at 75 deg N moves the latitude or
// longitude by 1 km over WGS84's meridional or prime-vertical radius of curvature.
TEST(GeoReference, NorthIsLatitudeAndEastIsLongitude) {
  const double a = 6378137.0;
  const double f = 1.0 / 298.257223563;
  const double e2 = f * (2.0 - f);
  const double phi = 75.0 * std::numbers::pi / 180.0;
  const double w = 1.0 - e2 * std::sin(phi) * std::sin(phi);
  const double meridional_m = a * (1.0 - e2) / std::pow(w, 1.5);
  const double prime_vertical_m = a / std::sqrt(w);
  const double rad_to_deg = 180.0 / std::numbers::pi;
  const GeoReference geo = reference_at(75.0, -50.0);

  const iceplan::GeoPoint north = iceplan::to_geodetic(geo, {1000.0, 0.0, 0.0});
  EXPECT_NEAR(north.latitude_deg - 75.0, 1000.0 / meridional_m * rad_to_deg, 1e-7);
  EXPECT_NEAR(north.longitude_deg, -50.0, 1e-12);
  const iceplan::GeoPoint east = iceplan::to_geodetic(geo, {0.0, 1000.0, 0.0});
  EXPECT_NEAR(east.longitude_deg + 50.0, 1000.0 / (prime_vertical_m * std::cos(phi)) * rad_to_deg,
              1e-7);
  // The tangent plane leaves the parallel, which curves poleward: d^2 tan(phi) / (2 N) south.
  EXPECT_NEAR(
      east.latitude_deg - 75.0,
      -1000.0 * 1000.0 * std::tan(phi) / (2.0 * prime_vertical_m) / meridional_m * rad_to_deg,
      1e-8);
}

TEST(GeoReference, LatitudeOutsideNinetyDegreesIsBadInput) {
  for (const double lat : {90.5, -91.0, std::nan("")}) {
    expect_input_error([&] { iceplan::validate_geo_reference(reference_at(lat, 0.0), "--origin"); },
                       {"--origin", "latitude", "[-90, 90]"});
  }
  expect_input_error([] { iceplan::validate_geo_reference(reference_at(0.0, 181.0), "x"); },
                     {"longitude"});
  EXPECT_NO_THROW(iceplan::validate_geo_reference(reference_at(-90.0, 180.0), "x"));
}

TEST(GeoReference, OriginOptionParsesTwoOrThreeNumbers) {
  iceplan::GeoOverride two;
  iceplan::parse_origin("75.5,-50", two);
  EXPECT_EQ(*two.origin_lat_deg, 75.5);
  EXPECT_EQ(*two.origin_lon_deg, -50.0);
  EXPECT_FALSE(two.origin_alt_m.has_value());
  iceplan::GeoOverride three;
  iceplan::parse_origin("75, -50, 12.5", three);
  EXPECT_EQ(*three.origin_alt_m, 12.5);
  for (const char* bad : {"75", "75,-50,1,2", "north,east", "75,", ""}) {
    iceplan::GeoOverride ignored;
    expect_input_error([&] { iceplan::parse_origin(bad, ignored); }, {"--origin", "LAT,LON"});
  }
}

TEST(GeoReference, OverridesWinOverSummaryAndNeitherNamesBothWays) {
  iceplan::ExportPlan plan = iceplan::read_plan_directory(kOfflinePlanDir.string());
  ASSERT_TRUE(plan.geo.has_value());
  iceplan::GeoOverride override_geo;
  override_geo.altitude_m = 250.0;
  GeoReference geo = iceplan::resolve_geo_reference(plan, override_geo);
  EXPECT_EQ(geo.origin_lat_deg, 75.0);
  EXPECT_EQ(geo.altitude_m, 250.0);
  iceplan::parse_origin("-70,10", override_geo);
  geo = iceplan::resolve_geo_reference(plan, override_geo);
  EXPECT_EQ(geo.origin_lat_deg, -70.0);
  EXPECT_EQ(geo.origin_lon_deg, 10.0);

  plan.geo.reset();
  expect_input_error([&] { iceplan::resolve_geo_reference(plan, {}); },
                     {"no geo-reference", "--origin", "geo:"});
  iceplan::GeoOverride far_north;
  iceplan::parse_origin("95,0", far_north);
  expect_input_error([&] { iceplan::resolve_geo_reference(plan, far_north); },
                     {"--origin", "latitude"});
}

}  // namespace
