#include "core/entry/scenario.hpp"

#include "core/entry/ellipsoid.hpp"
#include "core/entry/frames.hpp"

namespace reentry {

vec3 entry_position_m(const scenario& s) {
  const vec3 up = local_axes_at(s.entry.latitude_rad, s.entry.longitude_rad).up;
  const double a = s.planet.constants.radius_m;
  if (s.planet.altitude == altitude_kind::geodetic) {
    return up *
           radius_at_geodetic_altitude(up, s.entry.altitude_m, {a, s.planet.constants.flattening});
  }
  return up * (a + s.entry.altitude_m);
}

// These names are the scenario file's spellings (docs/scenario.md): the reader parses by them and
// outputs print them, so a written name can be read back.
const char* to_string(gravity_model g) {
  switch (g) {
    case gravity_model::inverse_square:
      return "inverse_square";
    case gravity_model::j2:
      return "j2";
  }
  return "unknown";
}

const char* to_string(integration_method m) {
  switch (m) {
    case integration_method::dopri5:
      return "dopri5";
    case integration_method::dop853:
      return "dop853";
    case integration_method::taylor_density:
      return "taylor_density";
  }
  return "unknown";
}

const char* to_string(planet_shape shape) {
  return shape == planet_shape::ellipsoid ? "ellipsoid" : "sphere";
}

const char* to_string(altitude_kind kind) {
  return kind == altitude_kind::geodetic ? "geodetic" : "spherical";
}

const char* to_string(velocity_frame frame) {
  return frame == velocity_frame::relative ? "relative" : "inertial";
}

const char* to_string(deploy_trigger trigger) {
  switch (trigger) {
    case deploy_trigger::mach:
      return "mach";
    case deploy_trigger::dynamic_pressure:
      return "dynamic_pressure";
    case deploy_trigger::altitude:
      return "altitude";
    case deploy_trigger::time:
      return "time";
  }
  return "unknown";
}

}  // namespace reentry
