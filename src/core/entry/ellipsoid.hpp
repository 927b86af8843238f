#pragma once
// Geodetic coordinates over an oblate ellipsoid of revolution (equatorial radius a, flattening f),
// for entry points published as geodetic altitude and latitude and for geodetic altitude in the
// outputs. Positions are Earth-fixed Cartesian (z to the north pole).
#include "core/entry/vec3.hpp"

namespace reentry {

struct ellipsoid {
  double equatorial_radius_m;
  double flattening;  // 0: a sphere, where geodetic and geocentric coincide
};

struct geodetic_point {
  double latitude_rad;   // geodetic: of the ellipsoid's normal through the point
  double longitude_rad;  //
  double altitude_m;     // along that normal, above the ellipsoid
};

// The position of a geodetic point (e.g. NIMA TR8350.2, eq. 4-14).
vec3 geodetic_to_cartesian(const geodetic_point& p, const ellipsoid& e);

// The inverse, exact in closed form (H. Vermeille, "Computing geodetic coordinates from geocentric
// coordinates", Journal of Geodesy 78, 2004): no iteration, valid everywhere above the ellipsoid's
// evolute (a few tens of km from the centre for the Earth), so for every flight.
geodetic_point cartesian_to_geodetic(const vec3& position, const ellipsoid& e);

// Geodetic altitude alone (the same closed form; the latitude is not needed).
double geodetic_altitude(const vec3& position, const ellipsoid& e);

// The geocentric latitude of a point at geodetic latitude `latitude_rad` and altitude h.
double geocentric_latitude(double geodetic_latitude_rad, double altitude_m, const ellipsoid& e);

// The geocentric radius along the direction `unit` (Earth-fixed, |unit| = 1) at which the
// geodetic altitude is `altitude_m` (Newton's method on the closed form: converges in a few
// iterations because the altitude grows with the radius at a rate within 1e-5 of 1).
double radius_at_geodetic_altitude(const vec3& unit, double altitude_m, const ellipsoid& e);

// The geodetic altitude of the point at geodetic latitude `latitude_rad` whose distance from the
// centre is `radius_m` (an entry interface given as a radius and a geodetic latitude).
double geodetic_altitude_at_radius(double latitude_rad, double radius_m, const ellipsoid& e);

}  // namespace reentry
