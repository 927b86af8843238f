#pragma once
// Everything one trajectory run needs, as values in SI (the io layer fills it from a scenario
// file; Python and the design tools build or modify it directly).
#include <optional>
#include <string>
#include <vector>

#include "core/atmosphere/atmosphere.hpp"
#include "core/constants.hpp"
#include "core/entry/aero.hpp"
#include "core/entry/vec3.hpp"

namespace reentry {

enum class gravity_model { inverse_square, j2 };
enum class integration_method { dopri5, dop853, taylor_density };
enum class planet_shape { sphere, ellipsoid };
// What "altitude" means in a run: above the sphere of the planet's (equatorial) radius, or along
// the normal above the ellipsoid (radius, flattening). Density, stop and event altitudes, aero
// tables keyed by altitude and every output altitude use the same kind.
enum class altitude_kind { spherical, geodetic };

struct planet_settings {
  constant_set constants = wgs84();  // radius, GM, J2, rotation rate, g0 (settable one by one)
  gravity_model gravity = gravity_model::inverse_square;
  bool rotation = false;  // with rotation the atmosphere co-rotates with the planet
  planet_shape shape = planet_shape::sphere;  // the ellipsoid: equatorial radius and flattening
  altitude_kind altitude = altitude_kind::spherical;  // geodetic by default on the ellipsoid
};

struct orbit_settings {
  double apogee_altitude_m = 0.0;
  double perigee_altitude_m = 0.0;
};

// The frame the entry speed, flight-path angle and heading are given in: inertial, or relative to
// the rotating Earth (the same thing without rotation).
enum class velocity_frame { inertial, relative };

struct entry_settings {
  // In the run's altitude kind (the io layer converts a geocentric radius or a geodetic altitude
  // given instead).
  double altitude_m = 0.0;
  double flight_path_angle_rad = 0.0;  // negative below the horizon (the geocentric horizontal)
  // Required without an orbit; with one, a forced entry velocity (a second burn at entry).
  std::optional<double> velocity_m_s;
  double heading_rad = 90.0 * 3.14159265358979323846 / 180.0;  // from north, clockwise; east
  double latitude_rad = 0.0;                                   // geocentric
  double longitude_rad = 0.0;                                  // Earth-fixed
  velocity_frame frame = velocity_frame::inertial;
  // The time of entry, UTC, as seconds since 1970-01-01T00:00:00Z (leap seconds not counted):
  // carried into the outputs.
  std::optional<double> epoch_unix_s;
};

struct vehicle_settings {
  double mass_kg = 0.0;
  double reference_area_m2 = 0.0;
  std::optional<double> nose_radius_m;  // needed for heating; without it no heat flux is computed
};

struct atmosphere_settings {
  atmosphere_ptr model;     // built by the io layer (density factor already wrapped in)
  std::string description;  // e.g. "us1976" for outputs
};

struct integrator_settings {
  integration_method method = integration_method::dopri5;
  double relative_tolerance = 1e-9;
  double absolute_tolerance = 1e-6;    // in SI units of each state component (m, m/s, J/m2)
  double interval_m = 500.0 * 0.3048;  // taylor_density only: the altitude interval
  std::size_t max_steps = 1000000;
};

struct stop_settings {
  double altitude_m = 0.0;        // the run ends descending through it
  double time_s = 24.0 * 3600.0;  // maximum time after entry
};

struct event_settings {
  double interface_altitude_m = 120e3;  // atmosphere interface for crossings and skip-out
  bool coast = false;  // after a skip-out, coast on the Kepler arc to the next entry
  std::vector<double> mach_thresholds;  // events when Mach crosses these
};

// What opens a parachute: the first time the quantity passes its level going the usual way
// (Mach, dynamic pressure and altitude falling, time rising), once the canopy before it is out.
enum class deploy_trigger { mach, dynamic_pressure, altitude, time };

struct parachute_settings {
  std::string name;           // "drogue", "main": events are deploy_<name>, ...
  double drag_area_m2 = 0.0;  // CD S of the fully open canopy
  deploy_trigger trigger = deploy_trigger::altitude;
  double trigger_level = 0.0;     // Mach [-], Pa, m (run's altitude kind) or s after entry
  double inflation_time_s = 0.0;  // from deployment to full drag area
  // Drag area during inflation: CD S (t_since_deploy / inflation_time)^exponent. The default 2
  // is the canopy's projected area growing with the square of a linearly growing diameter.
  double inflation_exponent = 2.0;
  bool release_at_next = true;  // cut away when the next canopy deploys
};

struct landing_settings {
  double elevation_m = 0.0;  // the ground's altitude (run's altitude kind): the touchdown level
  // The stroke over which the touchdown speed is taken out (crush structure, airbag): with it
  // the touchdown load is v^2 / (2 g0 d) + 1 g; without it the touchdown load is not assessed.
  std::optional<double> stopping_distance_m;
};

struct requirement_settings {
  std::optional<double> max_load_g;  // the payload's limit on sensed load (the thesis's 4 g)
};

struct output_settings {
  double step_s = 1.0;  // sampling of the written trajectory; events are always written
};

struct scenario {
  std::string name;
  std::string source;  // the file it came from, for messages
  planet_settings planet;
  std::optional<orbit_settings> orbit;
  entry_settings entry;
  vehicle_settings vehicle;
  aero_model aero = aero_model::constant({});
  atmosphere_settings atmosphere;
  integrator_settings integrator;
  stop_settings stop;
  event_settings events;
  std::vector<parachute_settings> parachutes;  // in deployment order
  landing_settings landing;
  requirement_settings requirements;
  output_settings output;
};

// The entry point (Earth-fixed, which is inertial at t = 0): its direction from the geocentric
// latitude and longitude, its radius from the altitude in the run's altitude kind.
vec3 entry_position_m(const scenario& s);

const char* to_string(gravity_model g);
const char* to_string(integration_method m);
const char* to_string(planet_shape shape);
const char* to_string(altitude_kind kind);
const char* to_string(velocity_frame frame);
const char* to_string(deploy_trigger trigger);

}  // namespace reentry
