// Geodetic coordinates over the WGS 84 ellipsoid (a = 6378137 m, 1/f = 298.257223563: NIMA
// TR8350.2, Table 3.1). References: at the equator and the poles the geodetic altitude is the
// distance from the surface along the radius (a and b = a (1 - f)); elsewhere an independent
// fixed-point iteration on the geodetic equations (Bowring's, written out in this test).
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "core/entry/ellipsoid.hpp"
#include "core/units.hpp"

namespace reentry {
namespace {

const ellipsoid earth{6378137.0, 1.0 / 298.257223563};
constexpr double deg = units::deg;

// The independent reference: iterate latitude and altitude from the geocentric guess.
geodetic_point by_iteration(const vec3& r) {
  const double e2 = earth.flattening * (2.0 - earth.flattening);
  const double p = std::hypot(r.x, r.y);
  double lat = std::atan2(r.z, p * (1.0 - e2)), h = 0.0;
  for (int i = 0; i < 100; ++i) {
    const double n =
        earth.equatorial_radius_m / std::sqrt(1.0 - e2 * std::sin(lat) * std::sin(lat));
    h = p / std::cos(lat) - n;
    lat = std::atan2(r.z, p * (1.0 - e2 * n / (n + h)));
  }
  return {lat, std::atan2(r.y, r.x), h};
}

TEST(Ellipsoid, EquatorAndPolesAreExact) {
  const double b = earth.equatorial_radius_m * (1.0 - earth.flattening);
  EXPECT_NEAR(geodetic_altitude({6378137.0 + 125e3, 0.0, 0.0}, earth), 125e3, 1e-8);
  EXPECT_NEAR(geodetic_altitude({0.0, 0.0, b + 125e3}, earth), 125e3, 1e-8);
  EXPECT_NEAR(geodetic_altitude({0.0, 0.0, -(b + 80e3)}, earth), 80e3, 1e-8);
  const geodetic_point pole = cartesian_to_geodetic({0.0, 0.0, b + 1e3}, earth);
  EXPECT_NEAR(pole.latitude_rad, 90.0 * deg, 1e-15);
  // b = 6356752.3142 m (TR8350.2, Table 3.2).
  EXPECT_NEAR(b, 6356752.3142, 1e-4);
}

TEST(Ellipsoid, ClosedFormMatchesIterationAndRoundTrips) {
  for (double lat_deg : {-89.9, -60.0, -30.0, 0.1, 12.5, 41.8, 45.0, 75.0, 89.99}) {
    for (double h : {-100.0, 0.0, 10e3, 125e3, 400e3, 36000e3}) {
      SCOPED_TRACE(::testing::Message() << lat_deg << " deg, " << h << " m");
      const geodetic_point in{lat_deg * deg, 0.7, h};
      const vec3 r = geodetic_to_cartesian(in, earth);
      const geodetic_point out = cartesian_to_geodetic(r, earth);
      EXPECT_NEAR(out.altitude_m, h, 1e-6);
      EXPECT_NEAR(out.latitude_rad, in.latitude_rad, 1e-13);
      EXPECT_NEAR(out.longitude_rad, 0.7, 1e-15);
      const geodetic_point ref = by_iteration(r);
      EXPECT_NEAR(out.altitude_m, ref.altitude_m, 1e-6);
      EXPECT_NEAR(out.latitude_rad, ref.latitude_rad, 1e-13);
      EXPECT_NEAR(geodetic_altitude(r, earth), out.altitude_m, 1e-9);
    }
  }
}

TEST(Ellipsoid, AnEntryRadiusAsGeodeticAltitude) {
  // Issue #8: the 6503.14 km entry radius of Stardust and Genesis is 125 km above the equator
  // but about 134.5 km above the surface near 42 deg N. The iteration above gives 134,459.90 m
  // at geodetic 41.8 deg and 134,534.05 m at 42 deg.
  EXPECT_NEAR(geodetic_altitude_at_radius(41.8 * deg, 6503140.0, earth), 134459.90, 0.01);
  EXPECT_NEAR(geodetic_altitude_at_radius(42.0 * deg, 6503140.0, earth), 134534.05, 0.01);
  EXPECT_NEAR(geodetic_altitude_at_radius(0.0, 6503140.0, earth), 125003.0, 1e-6);
  // Along a geocentric direction: the radius whose geodetic altitude is given.
  const vec3 up{std::cos(40.0 * deg), 0.0, std::sin(40.0 * deg)};
  const double radius = radius_at_geodetic_altitude(up, 120e3, earth);
  EXPECT_NEAR(geodetic_altitude(up * radius, earth), 120e3, 1e-6);
  // The geocentric latitude of a geodetic one: tan(psi) = (1 - e2 N / (N + h)) tan(phi).
  const double phi = 41.8 * deg, e2 = earth.flattening * (2.0 - earth.flattening);
  const double n = earth.equatorial_radius_m / std::sqrt(1.0 - e2 * std::sin(phi) * std::sin(phi));
  EXPECT_NEAR(geocentric_latitude(phi, 134459.9, earth),
              std::atan((1.0 - e2 * n / (n + 134459.9)) * std::tan(phi)), 1e-14);
}

TEST(Ellipsoid, ASphereHasNoFlattening) {
  const ellipsoid sphere{6378137.0, 0.0};
  const vec3 r{4e6, 3e6, 4.5e6};
  EXPECT_NEAR(geodetic_altitude(r, sphere), norm(r) - 6378137.0, 1e-8);
  EXPECT_NEAR(cartesian_to_geodetic(r, sphere).latitude_rad, std::atan2(4.5e6, 5e6), 1e-15);
}

}  // namespace
}  // namespace reentry
