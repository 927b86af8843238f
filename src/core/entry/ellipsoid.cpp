#include "core/entry/ellipsoid.hpp"

#include <algorithm>
#include <cmath>

namespace reentry {
namespace {

double eccentricity_squared(const ellipsoid& e) {
  return e.flattening * (2.0 - e.flattening);
}

// Vermeille (2004), section 2: the auxiliary k, with D = k sqrt(x2 + y2) / (k + e2).
struct vermeille_terms {
  double k;
  double d;  // the distance D of the point from the z axis, rescaled
  double e2;
};

vermeille_terms vermeille(const vec3& r, const ellipsoid& e) {
  const double a = e.equatorial_radius_m;
  const double e2 = eccentricity_squared(e);
  const double e4 = e2 * e2;
  const double xy2 = r.x * r.x + r.y * r.y;
  const double p = xy2 / (a * a);
  const double q = (1.0 - e2) / (a * a) * r.z * r.z;
  const double rr = (p + q - e4) / 6.0;
  const double s = e4 * p * q / (4.0 * rr * rr * rr);
  const double t = std::cbrt(1.0 + s + std::sqrt(s * (2.0 + s)));
  const double u = rr * (1.0 + t + 1.0 / t);
  const double v = std::sqrt(u * u + e4 * q);
  const double w = e2 * (u + v - q) / (2.0 * v);
  const double k = std::sqrt(u + v + w * w) - w;
  return {k, k * std::sqrt(xy2) / (k + e2), e2};
}

}  // namespace

vec3 geodetic_to_cartesian(const geodetic_point& p, const ellipsoid& e) {
  const double e2 = eccentricity_squared(e);
  const double sl = std::sin(p.latitude_rad), cl = std::cos(p.latitude_rad);
  // The prime vertical radius of curvature N.
  const double n = e.equatorial_radius_m / std::sqrt(1.0 - e2 * sl * sl);
  return {(n + p.altitude_m) * cl * std::cos(p.longitude_rad),
          (n + p.altitude_m) * cl * std::sin(p.longitude_rad),
          (n * (1.0 - e2) + p.altitude_m) * sl};
}

geodetic_point cartesian_to_geodetic(const vec3& r, const ellipsoid& e) {
  geodetic_point g{};
  g.longitude_rad = (r.x == 0.0 && r.y == 0.0) ? 0.0 : std::atan2(r.y, r.x);
  if (e.flattening == 0.0) {
    const double rn = norm(r);
    g.latitude_rad = std::atan2(r.z, std::hypot(r.x, r.y));
    g.altitude_m = rn - e.equatorial_radius_m;
    return g;
  }
  const vermeille_terms v = vermeille(r, e);
  const double dz = std::hypot(v.d, r.z);
  g.latitude_rad = 2.0 * std::atan2(r.z, v.d + dz);
  g.altitude_m = (v.k + v.e2 - 1.0) / v.k * dz;
  return g;
}

double geodetic_altitude(const vec3& r, const ellipsoid& e) {
  if (e.flattening == 0.0)
    return norm(r) - e.equatorial_radius_m;
  const vermeille_terms v = vermeille(r, e);
  return (v.k + v.e2 - 1.0) / v.k * std::hypot(v.d, r.z);
}

double geocentric_latitude(double geodetic_latitude_rad, double altitude_m, const ellipsoid& e) {
  const vec3 r = geodetic_to_cartesian({geodetic_latitude_rad, 0.0, altitude_m}, e);
  return std::atan2(r.z, r.x);
}

double radius_at_geodetic_altitude(const vec3& unit, double altitude_m, const ellipsoid& e) {
  double radius = e.equatorial_radius_m + altitude_m;
  for (int i = 0; i < 20; ++i) {
    // d(altitude)/d(radius) is the cosine between the radius and the normal: 1 within 1e-5.
    const double error = geodetic_altitude(unit * radius, e) - altitude_m;
    radius -= error;
    if (std::abs(error) < 1e-9 * std::max(1.0, radius))
      break;
  }
  return radius;
}

double geodetic_altitude_at_radius(double latitude_rad, double radius_m, const ellipsoid& e) {
  double h = radius_m - e.equatorial_radius_m;
  for (int i = 0; i < 20; ++i) {
    // d|r|/dh is the cosine between the normal and the radius: 1 within 1e-5.
    const double error = norm(geodetic_to_cartesian({latitude_rad, 0.0, h}, e)) - radius_m;
    h -= error;
    if (std::abs(error) < 1e-9 * std::max(1.0, radius_m))
      break;
  }
  return h;
}

}  // namespace reentry
