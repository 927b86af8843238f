#include "core/scenario/keys.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>

#include "core/atmosphere/exponential_atmosphere.hpp"
#include "core/error.hpp"
#include "core/orbit/burn.hpp"
#include "core/orbit/orbit_propagation.hpp"
#include "core/scenario/models.hpp"
#include "core/text.hpp"
#include "core/units.hpp"

namespace reentry::keys {

const char* to_string(key_kind kind) {
  switch (kind) {
    case key_kind::quantity:
      return "quantity";
    case key_kind::integer:
      return "integer";
    case key_kind::load_limit:
      return "load_limit";
    case key_kind::choice:
      return "choice";
    case key_kind::flag:
      return "flag";
    case key_kind::text:
      return "text";
    case key_kind::file:
      return "file";
    case key_kind::date_time:
      return "date_time";
    case key_kind::list:
      return "list";
  }
  return "unknown";
}

bool value_range::contains(double value) const {
  const bool above_lower = lower_open ? value > lower : value >= lower;
  const bool below_upper = upper_open ? value < upper : value <= upper;
  return above_lower && below_upper;
}

bool key_row::per_canopy() const {
  return path.starts_with("parachute.*.");
}

std::string_view key_row::table() const {
  if (per_canopy())
    return "parachute";
  // Everything before the key's name: "entry", or a table inside one ("guidance.predictor").
  const std::size_t dot = path.rfind('.');
  return dot == std::string_view::npos ? std::string_view() : path.substr(0, dot);
}

std::string_view key_row::name() const {
  const std::size_t dot = path.rfind('.');
  return dot == std::string_view::npos ? path : path.substr(dot + 1);
}

namespace {

namespace d = dimensions;
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double deg = units::deg;
// Angles given in another unit ("-1.5707963267948966 rad") may round past a bound in degrees.
constexpr double angle_slack = 1e-12;

value_range positive(double upper = inf) {
  return {.lower = 0.0, .upper = upper, .lower_open = true};
}
value_range non_negative(double upper = inf) {
  return {.lower = 0.0, .upper = upper};
}
value_range between(double lower, double upper) {
  return {.lower = lower, .upper = upper};
}
value_range at_most(double upper) {
  return {.upper = upper};
}
value_range angle_within(double limit_deg) {
  return between(-limit_deg * deg - angle_slack, limit_deg * deg + angle_slack);
}

using optional_value = std::optional<double>;
const std::string ok;  // a setter's "set"

// A canopy of the scenario, or null for an index it does not have.
parachute_settings* canopy(scenario& s, std::size_t i) {
  return i < s.parachutes.size() ? &s.parachutes[i] : nullptr;
}
const parachute_settings* canopy(const scenario& s, std::size_t i) {
  return i < s.parachutes.size() ? &s.parachutes[i] : nullptr;
}
const std::string no_canopy = "the scenario has no such parachute";
const std::string no_orbit = "the scenario has no [orbit]";
const std::string no_burn = "the scenario has no [burn]";
// The entry state of a run from a [burn] is flown, not given: its keys cannot be set.
bool flown_from_burn(const scenario& s) {
  return s.burn && s.orbit && s.orbit->placed();
}
const std::string flown_entry =
    "with a [burn] the entry state is flown from the orbit and computed at the interface; it "
    "cannot be set";
const std::string aero_table_given =
    "the aerodynamics come from a table; its coefficients are scaled by aerodynamics.drag_scale "
    "and aerodynamics.lift_scale";
const std::string ballistic_given =
    "the scenario gives [vehicle] ballistic_coefficient, which stands for mass, reference_area and "
    "the drag coefficient; set ballistic_coefficient instead";

// A planet constant, given apart from its constant set.
template <double constant_set::*member>
key_row planet_constant(std::string_view path, dimension dim, std::string_view unit, double unit_si,
                        std::string_view example, value_range range, std::string_view description) {
  return {.path = path,
          .dim = dim,
          .unit = unit,
          .unit_si = unit_si,
          .example = example,
          .range = range,
          .default_text = "of the constant set",
          .description = description,
          .sweepable = true,
          .dispersible = true,
          .get = [](const scenario& s, std::size_t) -> optional_value {
            return s.planet.constants.*member;
          },
          .set =
              [](scenario& s, std::size_t, double v) {
                s.planet.constants.*member = v;
                s.planet.constants_modified = true;
                return ok;
              }};
}

// One of the entry point's heights: setting it makes it the one the point is given by.
template <entry_height kind>
optional_value get_height(const scenario& s, std::size_t) {
  if (s.entry.height_kind != kind)
    return std::nullopt;
  return s.entry.height_m;
}
template <entry_height kind>
std::string set_height(scenario& s, std::size_t, double v) {
  s.entry.height_kind = kind;
  s.entry.height_m = v;
  return ok;
}

template <bool geodetic>
optional_value get_latitude(const scenario& s, std::size_t) {
  if (s.entry.geodetic_latitude != geodetic)
    return std::nullopt;
  return s.entry.latitude_rad;
}
template <bool geodetic>
std::string set_latitude(scenario& s, std::size_t, double v) {
  if (flown_from_burn(s))
    return flown_entry;
  s.entry.geodetic_latitude = geodetic;
  s.entry.latitude_rad = v;
  return ok;
}

// A constant aerodynamic coefficient (not of a table) as given: CL from L/D where that is given
// instead (the scales are keys of their own, applied by the run's model).
template <double aero_coefficients::*member>
optional_value get_coefficient(const scenario& s, std::size_t) {
  if (s.aero.table)
    return std::nullopt;
  aero_coefficients k = s.aero.constant;
  if (s.aero.lift_to_drag)
    k.lift_coefficient = *s.aero.lift_to_drag * k.drag_coefficient;
  return k.*member;
}

std::string set_drag(scenario& s, std::size_t, double v) {
  if (s.aero.table)
    return aero_table_given;
  s.aero.constant.drag_coefficient = v;
  return ok;
}

std::string set_lift(scenario& s, std::size_t, double v) {
  if (s.aero.table)
    return aero_table_given;
  s.aero.constant.lift_coefficient = v;
  s.aero.lift_to_drag.reset();
  return ok;
}

std::string set_bank(scenario& s, std::size_t, double v) {
  if (s.aero.table)
    return aero_table_given;
  s.aero.constant.bank_rad = v;
  return ok;
}

// A canopy's deployment condition: setting one makes it the one that opens the canopy.
template <deploy_trigger trigger>
optional_value get_trigger(const scenario& s, std::size_t i) {
  const parachute_settings* p = canopy(s, i);
  if (!p || p->trigger != trigger)
    return std::nullopt;
  return p->trigger_level;
}
template <deploy_trigger trigger>
std::string set_trigger(scenario& s, std::size_t i, double v) {
  parachute_settings* p = canopy(s, i);
  if (!p)
    return no_canopy;
  p->trigger = trigger;
  p->trigger_level = v;
  return ok;
}

// The orbit's size and shape are its apogee and perigee (the thesis's form, or elements given so).
bool by_apogee_and_perigee(const orbit_settings& o) {
  return o.form != orbit_form::tle && !o.semi_major_axis_m;
}

template <class enumeration>
std::string set_named(enumeration& target, std::string_view name,
                      std::initializer_list<enumeration> values) {
  for (enumeration v : values) {
    if (name == to_string(v)) {
      target = v;
      return ok;
    }
  }
  return "unknown name \"" + std::string(name) + "\"";
}

std::vector<key_row> make_rows() {
  std::vector<key_row> rows;
  const auto add = [&rows](key_row row) { rows.push_back(std::move(row)); };

  add({.path = "name",
       .kind = key_kind::text,
       .example = "Freeflyer, 3 degree entry",
       .default_text = "the file's name",
       .description = "the scenario's name, printed with its results"});

  // --- [planet]
  add({.path = "planet.constants",
       .kind = key_kind::choice,
       .default_text = "wgs84",
       .description = "the constant set: WGS 84, or the 1991 program's own (thesis)",
       .choices = {"wgs84", "thesis"},
       .set_choice = [](scenario& s, std::size_t, std::string_view name) {
         if (name != "wgs84" && name != "thesis")
           return "unknown constant set \"" + std::string(name) + "\"";
         s.planet.constants = constant_set_named(name);
         s.planet.constants_modified = false;
         return ok;
       }});
  add(planet_constant<&constant_set::radius_m>(
      "planet.radius", d::length, "km", units::km, "6378137 m", positive(1e8),
      "the equatorial radius (the sphere's radius on a sphere)"));
  add(planet_constant<&constant_set::gravitational_parameter_m3_s2>(
      "planet.gravitational_parameter", d::gravitational_parameter, "m3/s2", 1.0,
      "3.986004418e14 m3/s2", positive(1e18), "GM"));
  add(planet_constant<&constant_set::j2>("planet.j2", d::dimensionless, "", 1.0, "1.08262982e-3",
                                         between(-0.1, 0.1),
                                         "the second zonal harmonic (with gravity = \"j2\")"));
  add(planet_constant<&constant_set::rotation_rate_rad_s>(
      "planet.rotation_rate", d::angular_rate, "rad/s", 1.0, "7.292115e-5 rad/s",
      between(-1e-3, 1e-3), "the sidereal rotation rate (with rotation = true)"));
  add(planet_constant<&constant_set::standard_gravity_m_s2>(
      "planet.standard_gravity", d::acceleration, "m/s2", 1.0, "9.80665 m/s2", positive(100.0),
      "g0, the unit of load factor"));
  add({.path = "planet.gravity",
       .kind = key_kind::choice,
       .default_text = "inverse_square",
       .description = "inverse_square, or j2 (the second zonal harmonic)",
       .choices = {"inverse_square", "j2"},
       .set_choice = [](scenario& s, std::size_t, std::string_view name) {
         return set_named(s.planet.gravity, name,
                          {gravity_model::inverse_square, gravity_model::j2});
       }});
  add({.path = "planet.rotation",
       .kind = key_kind::flag,
       .default_text = "false",
       .description = "the planet turns, and the atmosphere with it",
       .set_flag = [](scenario& s, std::size_t, bool v) {
         s.planet.rotation = v;
         return ok;
       }});
  add({.path = "planet.shape",
       .kind = key_kind::choice,
       .default_text = "sphere",
       .description = "sphere, or ellipsoid (equatorial radius and flattening; geodetic "
                      "altitudes by default)",
       .choices = {"sphere", "ellipsoid"},
       .set_choice = [](scenario& s, std::size_t, std::string_view name) {
         std::string why =
             set_named(s.planet.shape, name, {planet_shape::sphere, planet_shape::ellipsoid});
         s.planet.altitude = s.planet.shape == planet_shape::ellipsoid ? altitude_kind::geodetic
                                                                       : altitude_kind::spherical;
         return why;
       }});
  add({.path = "planet.flattening",
       .dim = d::dimensionless,
       .example = "0.0033528106647474805",
       .range = {.lower = 0.0, .upper = 0.1, .upper_open = true},
       .range_note = "(WGS 84: 1/298.257223563)",
       .default_text = "of the constant set",
       .description = "the ellipsoid's flattening f",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         return s.planet.constants.flattening;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.planet.constants.flattening = v;
             s.planet.constants_modified = true;
             return ok;
           }});
  add({.path = "planet.altitude_kind",
       .kind = key_kind::choice,
       .default_text = "geodetic on the ellipsoid, else spherical",
       .description = "what every altitude of the run is measured above: the ellipsoid "
                      "(geodetic) or the sphere of the equatorial radius (spherical)",
       .choices = {"geodetic", "spherical"},
       .set_choice = [](scenario& s, std::size_t, std::string_view name) {
         return set_named(s.planet.altitude, name,
                          {altitude_kind::geodetic, altitude_kind::spherical});
       }});

  // --- [orbit]
  const auto orbit_altitude = [](std::string_view path, std::string_view note, value_range range,
                                 std::string_view description) {
    return key_row{.path = path,
                   .dim = d::length,
                   .unit = "km",
                   .unit_si = units::km,
                   .example = "180 nmi",
                   .range = range,
                   .range_note = note,
                   .default_text =
                       "required with [orbit] (or semi_major_axis and "
                       "eccentricity, or a TLE)",
                   .description = description,
                   .sweepable = true,
                   .dispersible = true,
                   .stage = apply_stage::before_burn};
  };
  {
    key_row apogee =
        orbit_altitude("orbit.apogee", "", positive(1e9), "the orbit's apogee altitude");
    apogee.get = [](const scenario& s, std::size_t) -> optional_value {
      if (!s.orbit || !by_apogee_and_perigee(*s.orbit))
        return std::nullopt;
      return s.orbit->apogee_altitude_m;
    };
    apogee.set = [](scenario& s, std::size_t, double v) {
      if (!s.orbit)
        return no_orbit;
      s.orbit->apogee_altitude_m = v;
      return ok;
    };
    add(std::move(apogee));
    key_row perigee =
        orbit_altitude("orbit.perigee", "", {.lower = 0.0, .upper = 1e9, .lower_open = true},
                       "the orbit's perigee altitude");
    perigee.get = [](const scenario& s, std::size_t) -> optional_value {
      if (!s.orbit || !by_apogee_and_perigee(*s.orbit))
        return std::nullopt;
      return s.orbit->perigee_altitude_m;
    };
    perigee.set = [](scenario& s, std::size_t, double v) {
      if (!s.orbit)
        return no_orbit;
      s.orbit->perigee_altitude_m = v;
      return ok;
    };
    add(std::move(perigee));
  }
  add({.path = "orbit.burn_error",
       .dim = d::velocity,
       .unit = "m/s",
       .example = "1 ft/s",
       .range = between(-2000.0, 2000.0),
       .default_text = "0 m/s",
       .description = "an error added to the apogee burn (positive: a smaller burn); the entry "
                      "angle flown follows from the burn as made",
       .sweepable = true,
       .dispersible = true,
       .stage = apply_stage::burn,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         if (!s.orbit || s.orbit->placed())
           return std::nullopt;
         return s.orbit->burn_error_m_s;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             if (!s.orbit)
               return no_orbit;
             s.orbit->burn_error_m_s = v;
             return ok;
           },
       // A relative burn error is a fraction of the burn itself.
       .reference = [](const scenario& s, std::size_t) -> optional_value {
         if (!s.orbit || s.orbit->placed())
           return std::nullopt;
         return aimed_deorbit(s).apogee_burn_m_s;
       }});

  // --- [orbit] by elements at an epoch, or by a TLE (core/orbit/orbit_propagation.hpp). Not swept
  // or dispersed: no run flies from them yet (the burn that leaves such an orbit is not written).
  add({.path = "orbit.semi_major_axis",
       .dim = d::length,
       .unit = "km",
       .unit_si = units::km,
       .example = "6778 km",
       .range = positive(1e9),
       .default_text = "none (or apogee and perigee)",
       .description = "the orbit's semi-major axis, with eccentricity (instead of apogee and "
                      "perigee)",
       .stage = apply_stage::before_burn,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         return s.orbit ? s.orbit->semi_major_axis_m : std::nullopt;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             if (!s.orbit)
               return no_orbit;
             s.orbit->semi_major_axis_m = v;
             return ok;
           }});
  add({.path = "orbit.eccentricity",
       .dim = d::dimensionless,
       .example = "0.001",
       .range = {.lower = 0.0, .upper = 1.0, .upper_open = true},
       .range_note = "(a closed orbit)",
       .default_text = "none (with semi_major_axis)",
       .description = "the orbit's eccentricity, with semi_major_axis",
       .stage = apply_stage::before_burn,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         return s.orbit ? s.orbit->eccentricity : std::nullopt;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             if (!s.orbit)
               return no_orbit;
             s.orbit->eccentricity = v;
             return ok;
           }});
  // An angle of the elements: in the scenario only when the orbit is given by elements.
  const auto element_angle = [](std::string_view path, std::string_view example, value_range range,
                                std::string_view default_text, std::string_view description) {
    return key_row{.path = path,
                   .dim = d::angle,
                   .unit = "deg",
                   .unit_si = deg,
                   .example = example,
                   .range = range,
                   .default_text = default_text,
                   .description = description,
                   .stage = apply_stage::before_burn};
  };
  {
    key_row inclination = element_angle(
        "orbit.inclination", "51.6 deg", {.lower = 0.0, .upper = 180.0 * deg + angle_slack},
        "required with elements", "the orbit's inclination to the equator of the elements' frame");
    inclination.get = [](const scenario& s, std::size_t) -> optional_value {
      if (!s.orbit || s.orbit->form != orbit_form::elements)
        return std::nullopt;
      return s.orbit->inclination_rad;
    };
    inclination.set = [](scenario& s, std::size_t, double v) {
      if (!s.orbit)
        return no_orbit;
      s.orbit->inclination_rad = v;
      return ok;
    };
    add(std::move(inclination));
    key_row raan =
        element_angle("orbit.raan", "247.46 deg", angle_within(360.0), "required with elements",
                      "the right ascension of the ascending node, from the frame's x axis "
                      "(the equinox)");
    raan.get = [](const scenario& s, std::size_t) -> optional_value {
      if (!s.orbit || s.orbit->form != orbit_form::elements)
        return std::nullopt;
      return s.orbit->raan_rad;
    };
    raan.set = [](scenario& s, std::size_t, double v) {
      if (!s.orbit)
        return no_orbit;
      s.orbit->raan_rad = v;
      return ok;
    };
    add(std::move(raan));
    key_row perigee = element_angle("orbit.argument_of_perigee", "130.5 deg", angle_within(360.0),
                                    "0 deg", "the perigee's angle from the ascending node");
    perigee.get = [](const scenario& s, std::size_t) -> optional_value {
      if (!s.orbit || s.orbit->form != orbit_form::elements)
        return std::nullopt;
      return s.orbit->argument_of_perigee_rad;
    };
    perigee.set = [](scenario& s, std::size_t, double v) {
      if (!s.orbit)
        return no_orbit;
      s.orbit->argument_of_perigee_rad = v;
      return ok;
    };
    add(std::move(perigee));
    key_row anomaly =
        element_angle("orbit.true_anomaly", "325 deg", angle_within(360.0),
                      "one of true_anomaly, argument_of_latitude is required with elements",
                      "where the vehicle is at the epoch: its angle from the perigee");
    anomaly.group = "orbit.position";
    anomaly.get = [](const scenario& s, std::size_t) -> optional_value {
      return s.orbit ? s.orbit->true_anomaly_rad : std::nullopt;
    };
    anomaly.set = [](scenario& s, std::size_t, double v) {
      if (!s.orbit)
        return no_orbit;
      s.orbit->true_anomaly_rad = v;
      s.orbit->argument_of_latitude_rad.reset();
      return ok;
    };
    add(std::move(anomaly));
    key_row latitude =
        element_angle("orbit.argument_of_latitude", "90 deg", angle_within(360.0),
                      "one of true_anomaly, argument_of_latitude is required with elements",
                      "where the vehicle is at the epoch: its angle from the ascending node "
                      "(argument of perigee + true anomaly; for a circular orbit)");
    latitude.group = "orbit.position";
    latitude.get = [](const scenario& s, std::size_t) -> optional_value {
      return s.orbit ? s.orbit->argument_of_latitude_rad : std::nullopt;
    };
    latitude.set = [](scenario& s, std::size_t, double v) {
      if (!s.orbit)
        return no_orbit;
      s.orbit->argument_of_latitude_rad = v;
      s.orbit->true_anomaly_rad.reset();
      return ok;
    };
    add(std::move(latitude));
  }
  add({.path = "orbit.epoch",
       .kind = key_kind::date_time,
       .example = "2008-09-20T12:25:40.104Z",
       .default_text = "required with elements (a TLE has its own)",
       .description = "the UTC time of the elements (and of the vehicle's place on the orbit)"});
  add({.path = "orbit.ut1_minus_utc",
       .dim = d::time,
       .unit = "s",
       .example = "-0.2 s",
       .range = between(-1.0, 1.0),
       .range_note = "(the IERS keeps |UT1 - UTC| below 0.9 s)",
       .default_text = "0 s",
       .description = "UT1 - UTC at the epoch (IERS Bulletin A): the Earth's angle, GMST, is "
                      "of UT1",
       .stage = apply_stage::before_burn,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         if (!s.orbit || !s.orbit->placed())
           return std::nullopt;
         return s.orbit->ut1_minus_utc_s;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             if (!s.orbit)
               return no_orbit;
             s.orbit->ut1_minus_utc_s = v;
             return ok;
           }});
  add({.path = "orbit.frame",
       .kind = key_kind::choice,
       .default_text = "teme",
       .description = "the elements' frame: teme (true equator, mean equinox of the epoch, as a "
                      "TLE's) or gcrf",
       .choices = {"teme", "gcrf"},
       .set_choice = [](scenario& s, std::size_t, std::string_view name) {
         if (!s.orbit)
           return no_orbit;
         return set_named(s.orbit->frame, name, {orbit_frame::teme, orbit_frame::gcrf});
       }});
  add({.path = "orbit.tle",
       .kind = key_kind::list,
       .example = "[\"1 25544U ...\", \"2 25544 ...\"]",
       .default_text = "none",
       .description = "a two-line element set, its lines 1 and 2 (propagated by SGP4; instead "
                      "of elements)"});
  add({.path = "orbit.tle_file",
       .kind = key_kind::file,
       .example = "iss.tle",
       .default_text = "none",
       .description = "a file holding one TLE (two lines, or three with a title), instead of tle"});

  // --- [burn]: the burn that leaves a placed [orbit] (core/orbit/burn.hpp). When: exactly one of
  // time, argument_of_latitude, at. `reentry target` solves them by setting their values. Not
  // swept; time, delta_v, pitch and yaw are dispersed (docs/montecarlo.md): a drawn burn.time is
  // an offset from the burn's time however it is given (the nominal is pinned to its solved time
  // after the epoch first), the others offsets from their values.
  add({.path = "burn.time",
       .dim = d::time,
       .unit = "s",
       .example = "42 min",
       .range = between(-30.0 * 86400.0, 30.0 * 86400.0),
       .range_note = "(after the orbit's epoch; or a UTC time, e.g. 2008-09-20T13:10:00Z)",
       .default_text = "one of time, argument_of_latitude, at is required with [burn]",
       .description = "when the burn is fired: a duration after the orbit's epoch, or a UTC "
                      "time with its offset",
       .dispersible = true,
       .group = "burn.when",
       .stage = apply_stage::before_burn,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         if (!s.burn || s.burn->when != burn_timing::time)
           return std::nullopt;
         return s.burn->time_s;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             if (!s.burn)
               return no_burn;
             s.burn->when = burn_timing::time;
             s.burn->time_s = v;
             s.burn->time_unix_s.reset();
             return ok;
           },
       // A time after the epoch is no size a percentage could be of.
       .reference = [](const scenario&, std::size_t) -> optional_value { return std::nullopt; },
       // The time the burn is fired at, however it is given, as seconds after the epoch (the run
       // of the pinned scenario is the same burn).
       .pin = [](scenario& s, std::size_t) -> std::string {
         if (!s.burn)
           return no_burn;
         if (!s.orbit || !s.orbit->placed())
           return "a [burn] leaves an [orbit] placed at a time (elements at an epoch, or a TLE)";
         try {
           const double t = burn_time_after_epoch(s, orbit_propagator(s));
           s.burn->when = burn_timing::time;
           s.burn->time_s = t;
           s.burn->time_unix_s.reset();
         } catch (const input_error& e) {
           return std::string("the burn's time cannot be solved: ") + e.what();
         }
         return ok;
       }});
  add({.path = "burn.argument_of_latitude",
       .dim = d::angle,
       .unit = "deg",
       .unit_si = deg,
       .example = "120 deg",
       .range = angle_within(360.0),
       .range_note = "(from the ascending node, in the direction of motion)",
       .default_text = "one of time, argument_of_latitude, at is required with [burn]",
       .description = "when the burn is fired: the first passage through this argument of "
                      "latitude at or after the orbit's epoch",
       .group = "burn.when",
       .stage = apply_stage::before_burn,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         if (!s.burn || s.burn->when != burn_timing::argument_of_latitude)
           return std::nullopt;
         return s.burn->argument_of_latitude_rad;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             if (!s.burn)
               return no_burn;
             s.burn->when = burn_timing::argument_of_latitude;
             s.burn->argument_of_latitude_rad = v;
             return ok;
           }});
  add({.path = "burn.at",
       .kind = key_kind::choice,
       .default_text = "one of time, argument_of_latitude, at is required with [burn]",
       .description = "when the burn is fired: at the first apogee or perigee (the distance from "
                      "the planet's centre at a maximum or a minimum) at or after the epoch",
       .group = "burn.when",
       .choices = {"apogee", "perigee"},
       .set_choice = [](scenario& s, std::size_t, std::string_view name) {
         if (!s.burn)
           return no_burn;
         return set_named(s.burn->when, name, {burn_timing::apogee, burn_timing::perigee});
       }});
  add({.path = "burn.delta_v",
       .dim = d::velocity,
       .unit = "m/s",
       .example = "128 m/s",
       .range = non_negative(2e4),
       .range_note = "(its size; the direction is pitch and yaw)",
       .default_text = "required with [burn]",
       .description = "the burn's size: the change of the inertial velocity",
       .dispersible = true,
       .stage = apply_stage::burn,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         return s.burn ? s.burn->delta_v_m_s : std::nullopt;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             if (!s.burn)
               return no_burn;
             s.burn->delta_v_m_s = v;
             return ok;
           }});
  add({.path = "burn.pitch",
       .dim = d::angle,
       .unit = "deg",
       .unit_si = deg,
       .example = "10 deg",
       .range = angle_within(90.0),
       .range_note = "(from retrograde, positive away from the planet)",
       .default_text = "0 deg",
       .description = "the burn's direction: its angle from retrograde in the orbit's plane, "
                      "positive away from the planet (docs/orbit.md, the local velocity frame)",
       .dispersible = true,
       .stage = apply_stage::burn,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         return s.burn ? optional_value(s.burn->pitch_rad) : std::nullopt;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             if (!s.burn)
               return no_burn;
             s.burn->pitch_rad = v;
             return ok;
           }});
  add({.path = "burn.yaw",
       .dim = d::angle,
       .unit = "deg",
       .unit_si = deg,
       .example = "5 deg",
       .range = angle_within(180.0),
       .range_note = "(from retrograde, positive toward the orbit normal r x v)",
       .default_text = "0 deg",
       .description = "the burn's direction: its angle out of the orbit's plane, positive "
                      "toward the angular momentum r x v (docs/orbit.md, the local velocity "
                      "frame)",
       .dispersible = true,
       .stage = apply_stage::burn,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         return s.burn ? optional_value(s.burn->yaw_rad) : std::nullopt;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             if (!s.burn)
               return no_burn;
             s.burn->yaw_rad = v;
             return ok;
           }});

  // A finite burn: thrust and specific_impulse, both or neither (validate.cpp).
  add({.path = "burn.thrust",
       .dim = d::force,
       .unit = "N",
       .example = "2.95 kN",
       .range = positive(1e8),
       .range_note = "(with specific_impulse: a finite burn)",
       .default_text = "none (an impulsive burn)",
       .description = "a finite burn's constant thrust, along pitch and yaw in the local velocity "
                      "frame of the orbit as it turns; with specific_impulse. The burn is centred "
                      "on its time and lasts until the rocket equation's delta-v is delta_v; the "
                      "vehicle mass is the mass after it (docs/orbit.md, A finite burn)",
       .stage = apply_stage::burn,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         return s.burn ? s.burn->thrust_n : std::nullopt;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             if (!s.burn)
               return no_burn;
             s.burn->thrust_n = v;
             return ok;
           }});
  add({.path = "burn.specific_impulse",
       .dim = d::time,
       .unit = "s",
       .example = "302 s",
       .range = positive(1e5),
       .range_note = "(with thrust: a finite burn; the mass flow is thrust / (Isp g0), g0 = "
                     "9.80665 m/s2)",
       .default_text = "none (an impulsive burn)",
       .description = "a finite burn's specific impulse, in seconds of standard gravity "
                      "(9.80665 m/s2); with thrust",
       .stage = apply_stage::burn,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         return s.burn ? s.burn->specific_impulse_s : std::nullopt;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             if (!s.burn)
               return no_burn;
             s.burn->specific_impulse_s = v;
             return ok;
           }});

  // --- [entry]
  const auto height = [](std::string_view path, std::string_view description) {
    return key_row{.path = path,
                   .dim = d::length,
                   .unit = "km",
                   .unit_si = units::km,
                   .example = "350000 ft",
                   .range = at_most(1e8),
                   .default_text = "one of altitude, radius, geodetic_altitude is required",
                   .description = description,
                   .sweepable = true,
                   .dispersible = true,
                   .group = "entry.height",
                   .stage = apply_stage::before_burn};
  };
  {
    key_row altitude = height("entry.altitude", "the entry interface's altitude (the run's kind)");
    altitude.get = get_height<entry_height::altitude>;
    altitude.set = set_height<entry_height::altitude>;
    add(std::move(altitude));
    key_row radius = height("entry.radius", "the entry interface's geocentric radius");
    radius.example = "6503.14 km";
    radius.range = positive(1e8 + 1e8);
    radius.range_note = "(the distance from the planet's centre)";
    radius.get = get_height<entry_height::radius>;
    radius.set = set_height<entry_height::radius>;
    add(std::move(radius));
    key_row geodetic = height("entry.geodetic_altitude", "the entry interface's geodetic altitude");
    geodetic.example = "125 km";
    geodetic.get = get_height<entry_height::geodetic_altitude>;
    geodetic.set = set_height<entry_height::geodetic_altitude>;
    add(std::move(geodetic));
  }
  add({.path = "entry.flight_path_angle",
       .dim = d::angle,
       .unit = "deg",
       .unit_si = deg,
       .example = "-1.5 deg",
       .range = angle_within(90.0),
       .range_note = "(negative below the horizon)",
       .default_text = "required",
       .description = "the flight-path angle at the interface, negative below the horizon; from "
                      "an [orbit], the angle the apogee burn aims at",
       .sweepable = true,
       .dispersible = true,
       .stage = apply_stage::before_burn,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         return s.entry.flight_path_angle_rad;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             if (flown_from_burn(s))
               return flown_entry;
             s.entry.flight_path_angle_rad = v;
             return ok;
           }});
  add({.path = "entry.velocity",
       .dim = d::velocity,
       .unit = "km/s",
       .unit_si = units::km,
       .example = "7.5 km/s",
       .range = positive(1e5),
       .default_text = "required without [orbit]; from one, the burn's",
       .description = "the speed at the interface (with an [orbit]: a forced speed, a second burn "
                      "at entry)",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) { return entry_speed_m_s(s); },
       .set =
           [](scenario& s, std::size_t, double v) {
             if (flown_from_burn(s))
               return flown_entry;
             s.entry.velocity_m_s = v;
             return ok;
           }});
  add({.path = "entry.heading",
       .dim = d::angle,
       .unit = "deg",
       .unit_si = deg,
       .example = "90 deg",
       .range = angle_within(360.0),
       .range_note = "(from north, clockwise)",
       .default_text = "90 deg (east)",
       .description = "the heading at the interface, from north clockwise",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value { return s.entry.heading_rad; },
       .set =
           [](scenario& s, std::size_t, double v) {
             if (flown_from_burn(s))
               return flown_entry;
             s.entry.heading_rad = v;
             return ok;
           }});
  const auto latitude = [](std::string_view path, std::string_view description) {
    return key_row{.path = path,
                   .dim = d::angle,
                   .unit = "deg",
                   .unit_si = deg,
                   .example = "28.5 deg",
                   .range = angle_within(90.0),
                   .default_text = "0 deg",
                   .description = description,
                   .sweepable = true,
                   .dispersible = true,
                   .group = "entry.latitude"};
  };
  {
    key_row geocentric = latitude("entry.latitude", "the interface point's geocentric latitude");
    geocentric.get = get_latitude<false>;
    geocentric.set = set_latitude<false>;
    add(std::move(geocentric));
    key_row geodetic =
        latitude("entry.geodetic_latitude", "the interface point's geodetic latitude");
    geodetic.get = get_latitude<true>;
    geodetic.set = set_latitude<true>;
    add(std::move(geodetic));
  }
  add({.path = "entry.longitude",
       .dim = d::angle,
       .unit = "deg",
       .unit_si = deg,
       .example = "-80.6 deg",
       .range = angle_within(360.0),
       .default_text = "0 deg",
       .description = "the interface point's longitude (Earth-fixed)",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         return s.entry.longitude_rad;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             if (flown_from_burn(s))
               return flown_entry;
             s.entry.longitude_rad = v;
             return ok;
           }});
  add({.path = "entry.frame",
       .kind = key_kind::choice,
       .default_text = "inertial",
       .description = "the frame of the entry speed, angle and heading: inertial, or relative "
                      "to the rotating Earth (without an [orbit])",
       .choices = {"inertial", "relative"},
       .set_choice = [](scenario& s, std::size_t, std::string_view name) {
         return set_named(s.entry.frame, name,
                          {velocity_frame::inertial, velocity_frame::relative});
       }});
  add({.path = "entry.time",
       .kind = key_kind::date_time,
       .example = "2006-01-15T09:56:40.855Z",
       .default_text = "none",
       .description = "the UTC time of entry, carried into the outputs"});

  // --- [vehicle]
  add({.path = "vehicle.mass",
       .dim = d::mass,
       .unit = "kg",
       .example = "1000 kg",
       // A gram at least: the loads go as 1/m, and a vehicle of 1e-300 kg gave an infinite one.
       .range = between(1e-3, 1e7),
       .default_text = "required (or ballistic_coefficient)",
       .description = "the vehicle's mass",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         if (s.vehicle.ballistic_coefficient_kg_m2)
           return std::nullopt;
         return s.vehicle.mass_kg;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             if (s.vehicle.ballistic_coefficient_kg_m2)
               return ballistic_given;
             s.vehicle.mass_kg = v;
             return ok;
           }});
  add({.path = "vehicle.reference_area",
       .dim = d::area,
       .unit = "m2",
       .example = "3 m2",
       .range = positive(1e4),
       .default_text = "required (or ballistic_coefficient)",
       .description = "the area the coefficients are referred to",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         if (s.vehicle.ballistic_coefficient_kg_m2)
           return std::nullopt;
         return s.vehicle.reference_area_m2;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             if (s.vehicle.ballistic_coefficient_kg_m2)
               return ballistic_given;
             s.vehicle.reference_area_m2 = v;
             return ok;
           }});
  add({.path = "vehicle.nose_radius",
       .dim = d::length,
       .unit = "m",
       .example = "1 m",
       .range = positive(100.0),
       .default_text = "none (no heating computed)",
       .description = "the nose radius of the stagnation-point heating (Sutton-Graves)",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) { return s.vehicle.nose_radius_m; },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.vehicle.nose_radius_m = v;
             return ok;
           }});
  add({.path = "vehicle.ballistic_coefficient",
       .dim = d::area_density,
       .unit = "kg/m2",
       .example = "300 kg/m2",
       // As the mass's: a gram on a square metre (a canopy's cloth weighs about 50 g/m2).
       .range = between(1e-3, 1e6),
       .default_text = "none",
       .description = "m / (CD A), given instead of mass, reference_area and drag_coefficient",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) { return s.vehicle.ballistic_coefficient_kg_m2; },
       .set =
           [](scenario& s, std::size_t, double v) {
             if (!s.vehicle.ballistic_coefficient_kg_m2) {
               return std::string(
                   "the scenario gives mass, reference_area and a drag coefficient; set those "
                   "instead");
             }
             // m/(CD A) is all the point-mass equations use: A = 1 m2, CD = 1, m = beta.
             s.vehicle.ballistic_coefficient_kg_m2 = v;
             s.vehicle.mass_kg = v * 1.0;
             return ok;
           }});

  add({.path = "vehicle.heating_scale",
       .dim = d::dimensionless,
       .example = "1.2",
       .range = positive(10.0),
       .default_text = "1",
       .description = "multiplies the stagnation-point heat flux (a margin on the correlation, "
                      "or its dispersion)",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         return s.vehicle.heating_scale;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.vehicle.heating_scale = v;
             return ok;
           }});

  // --- [aerodynamics]
  add({.path = "aerodynamics.lift_coefficient",
       .dim = d::dimensionless,
       .example = "0.1",
       .range = between(-100.0, 100.0),
       .default_text = "0",
       .description = "CL, constant",
       .sweepable = true,
       .dispersible = true,
       .group = "aerodynamics.lift",
       .get = get_coefficient<&aero_coefficients::lift_coefficient>,
       .set = set_lift});
  add({.path = "aerodynamics.drag_coefficient",
       .dim = d::dimensionless,
       .example = "1.2",
       .range = non_negative(100.0),
       .default_text = "required (or a table, or ballistic_coefficient)",
       .description = "CD, constant",
       .sweepable = true,
       .dispersible = true,
       .get = get_coefficient<&aero_coefficients::drag_coefficient>,
       .set = set_drag});
  add({.path = "aerodynamics.lift_to_drag",
       .dim = d::dimensionless,
       .example = "0.3",
       .range = between(-50.0, 50.0),
       .default_text = "none",
       .description = "L/D, given instead of lift_coefficient (CL = L/D x CD)",
       .sweepable = true,
       .dispersible = true,
       .group = "aerodynamics.lift",
       .get = [](const scenario& s, std::size_t) -> optional_value {
         if (s.aero.table)
           return std::nullopt;
         return s.aero.lift_to_drag;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             if (s.aero.table)
               return aero_table_given;
             s.aero.lift_to_drag = v;
             return ok;
           }});
  add({.path = "aerodynamics.bank_angle",
       .dim = d::angle,
       .unit = "deg",
       .unit_si = deg,
       .example = "30 deg",
       .range = angle_within(180.0),
       .default_text = "0 deg",
       .description = "the bank angle, constant",
       .sweepable = true,
       .dispersible = true,
       .get = get_coefficient<&aero_coefficients::bank_rad>,
       .set = set_bank});
  add({.path = "aerodynamics.drag_scale",
       .dim = d::dimensionless,
       .example = "1.05",
       .range = positive(100.0),
       .default_text = "1",
       .description = "multiplies every drag coefficient (a table's or the constant)",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value { return s.aero.drag_scale; },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.aero.drag_scale = v;
             return ok;
           }});
  add({.path = "aerodynamics.lift_scale",
       .dim = d::dimensionless,
       .example = "0.9",
       .range = non_negative(100.0),
       .default_text = "1",
       .description = "multiplies every lift coefficient (a table's or the constant)",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value { return s.aero.lift_scale; },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.aero.lift_scale = v;
             return ok;
           }});
  add({.path = "aerodynamics.table",
       .kind = key_kind::file,
       .example = "sts4-aero.csv",
       .default_text = "none",
       .description = "a CSV of CL, CD and bank by altitude, Mach or time (docs/aerodynamics.md)"});
  add({.path = "aerodynamics.key",
       .kind = key_kind::choice,
       .default_text = "altitude",
       .description = "what the table is keyed by",
       .choices = {"altitude", "mach", "time"}});
  add({.path = "aerodynamics.interpolation",
       .kind = key_kind::choice,
       .default_text = "step_above",
       .description = "between the table's rows: step_above (the thesis's SCAN rule) or linear",
       .choices = {"step_above", "linear"}});

  // --- [atmosphere]
  add({.path = "atmosphere.model",
       .kind = key_kind::choice,
       .default_text = "us1976",
       .description = "us1976, exponential, thesis (the 1991 program's DEN.DAT) or table",
       .choices = {"us1976", "exponential", "thesis", "table"},
       .set_choice = [](scenario& s, std::size_t, std::string_view name) {
         return set_named(s.atmosphere.model, name,
                          {atmosphere_kind::us1976, atmosphere_kind::exponential,
                           atmosphere_kind::thesis, atmosphere_kind::table});
       }});
  add({.path = "atmosphere.surface_density",
       .dim = d::density,
       .unit = "kg/m3",
       .example = "0.0034011 slug/ft3",
       .range = positive(100.0),
       .range_note = "(no planet's air is denser than about 65 kg/m3, Venus's)",
       .default_text = "Regan's 0.0034011 slug/ft3",
       .description = "the exponential model's surface density",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         if (s.atmosphere.model != atmosphere_kind::exponential)
           return std::nullopt;
         return s.atmosphere.surface_density_kg_m3.value_or(regan_surface_density_kg_m3);
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.atmosphere.surface_density_kg_m3 = v;
             return ok;
           }});
  add({.path = "atmosphere.scale_height",
       .dim = d::length,
       .unit = "km",
       .unit_si = units::km,
       .example = "21981.6 ft",
       .range = positive(1e6),
       .default_text = "Regan's 21981.6 ft",
       .description = "the exponential model's scale height",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         if (s.atmosphere.model != atmosphere_kind::exponential)
           return std::nullopt;
         return s.atmosphere.scale_height_m.value_or(regan_scale_height_m);
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.atmosphere.scale_height_m = v;
             return ok;
           }});
  add({.path = "atmosphere.file",
       .kind = key_kind::file,
       .example = "atmosphere.csv",
       .default_text = "required with model = \"table\"",
       .description = "the table model's CSV (docs/atmosphere-table.md)"});
  add({.path = "atmosphere.density_factor",
       .kind = key_kind::list,
       .example = "[[\"230000 ft\", 1.0], [\"250000 ft\", 3.0]]",
       .default_text = "none",
       .description = "[altitude, factor] pairs multiplying the density, linear between them"});
  add({.path = "atmosphere.density_scale",
       .dim = d::dimensionless,
       .example = "1.1",
       .range = positive(1e3),
       .default_text = "1",
       .description = "multiplies the whole density (a density error)",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         return s.atmosphere.density_scale;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.atmosphere.density_scale = v;
             return ok;
           }});

  // --- [integrator]
  add({.path = "integrator.method",
       .kind = key_kind::choice,
       .default_text = "dopri5",
       .description = "dopri5, dop853, or taylor_density (the 1991 program's method)",
       .choices = {"dopri5", "dop853", "taylor_density"},
       .set_choice = [](scenario& s, std::size_t, std::string_view name) {
         return set_named(s.integrator.method, name,
                          {integration_method::dopri5, integration_method::dop853,
                           integration_method::taylor_density});
       }});
  add({.path = "integrator.relative_tolerance",
       .dim = d::dimensionless,
       .example = "1e-9",
       .range = between(1e-14, 1e-1),
       .default_text = "1e-9",
       .description = "the step control's relative tolerance",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         return s.integrator.relative_tolerance;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.integrator.relative_tolerance = v;
             return ok;
           }});
  add({.path = "integrator.absolute_tolerance",
       .dim = d::dimensionless,
       .example = "1e-6",
       .range = positive(1e6),
       .default_text = "1e-6",
       .description = "the step control's absolute tolerance, in each state component's SI unit",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         return s.integrator.absolute_tolerance;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.integrator.absolute_tolerance = v;
             return ok;
           }});
  add({.path = "integrator.interval",
       .dim = d::length,
       .unit = "ft",
       .unit_si = units::ft,
       .example = "500 ft",
       .range = positive(1e5),
       .default_text = "500 ft",
       .description = "taylor_density's altitude interval",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         return s.integrator.interval_m.value_or(default_taylor_interval_m);
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.integrator.interval_m = v;
             return ok;
           }});
  add({.path = "integrator.max_steps",
       .kind = key_kind::integer,
       .example = "1000000",
       .range = positive(1e9),
       .default_text = "1000000",
       .description = "the most steps a run takes before it ends as step_failure (a count: "
                      "swept, not dispersed)",
       .sweepable = true,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         return static_cast<double>(s.integrator.max_steps);
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             if (v != std::floor(v))
               return std::string("max_steps must be a whole number");
             // Held within what a size_t holds; validate() refuses what is outside the range.
             s.integrator.max_steps = static_cast<std::size_t>(std::clamp(v, 0.0, 1e18));
             return ok;
           }});

  // --- [stop]
  add({.path = "stop.altitude",
       .dim = d::length,
       .unit = "km",
       .unit_si = units::km,
       .example = "10000 ft",
       .range = between(-1e5, 1e8),
       .default_text = "0 m",
       .description = "the run ends descending through it",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value { return s.stop.altitude_m; },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.stop.altitude_m = v;
             return ok;
           }});
  add({.path = "stop.time",
       .dim = d::time,
       .unit = "s",
       .example = "24 h",
       .range = positive(1e7),
       .default_text = "24 h",
       .description = "the longest a run lasts after entry",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value { return s.stop.time_s; },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.stop.time_s = v;
             return ok;
           }});

  // --- [events]
  add({.path = "events.interface_altitude",
       .dim = d::length,
       .unit = "km",
       .unit_si = units::km,
       .example = "120 km",
       .range = at_most(1e8),
       .default_text = "120 km",
       .description = "the atmosphere interface of the crossing events and of a skip-out",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         return s.events.interface_altitude_m;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.events.interface_altitude_m = v;
             return ok;
           }});
  add({.path = "events.coast",
       .kind = key_kind::flag,
       .default_text = "false",
       .description = "after a skip-out, coast on the Kepler arc to the next entry",
       .set_flag = [](scenario& s, std::size_t, bool v) {
         s.events.coast = v;
         return ok;
       }});
  add({.path = "events.mach",
       .kind = key_kind::list,
       .example = "[25, 5, 1]",
       .default_text = "none",
       .description = "Mach numbers whose crossing is an event"});

  // --- [output]
  add({.path = "output.step",
       .dim = d::time,
       .unit = "s",
       .example = "1 s",
       .range = {.lower = 1e-4, .upper = 1e6},
       .range_note = "(the written trajectory's sampling)",
       .default_text = "1 s",
       .description = "the written trajectory's sampling (events are always written)",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value { return s.output.step_s; },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.output.step_s = v;
             return ok;
           }});

  // --- [[parachute]], one table per canopy, keys by its name
  add({.path = "parachute.*.name",
       .kind = key_kind::text,
       .example = "drogue",
       .default_text = "parachute1, parachute2, ...",
       .description = "the canopy's name, in its events (deploy_NAME) and keys"});
  add({.path = "parachute.*.drag_coefficient",
       .dim = d::dimensionless,
       .example = "0.8",
       .range = positive(10.0),
       .default_text = "none",
       .description = "the canopy's CD, with diameter (instead of drag_area)",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t i) -> optional_value {
         const parachute_settings* p = canopy(s, i);
         return p ? p->drag_coefficient : std::nullopt;
       },
       .set =
           [](scenario& s, std::size_t i, double v) {
             parachute_settings* p = canopy(s, i);
             if (!p)
               return no_canopy;
             if (!p->diameter_m)
               return std::string("the canopy is given by its drag_area; set that instead");
             p->drag_coefficient = v;
             return ok;
           }});
  add({.path = "parachute.*.diameter",
       .dim = d::length,
       .unit = "m",
       .example = "2 m",
       .range = positive(1e3),
       .default_text = "none",
       .description = "the canopy's nominal diameter, with drag_coefficient",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t i) -> optional_value {
         const parachute_settings* p = canopy(s, i);
         return p ? p->diameter_m : std::nullopt;
       },
       .set =
           [](scenario& s, std::size_t i, double v) {
             parachute_settings* p = canopy(s, i);
             if (!p)
               return no_canopy;
             if (!p->drag_coefficient)
               return std::string("the canopy is given by its drag_area; set that instead");
             p->diameter_m = v;
             return ok;
           }});
  add({.path = "parachute.*.drag_area",
       .dim = d::area,
       .unit = "m2",
       .example = "2.5 m2",
       .range = positive(1e5),
       .default_text = "required (or drag_coefficient and diameter)",
       .description = "the open canopy's CD S",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t i) -> optional_value {
         const parachute_settings* p = canopy(s, i);
         return p ? optional_value(p->drag_area()) : std::nullopt;
       },
       .set =
           [](scenario& s, std::size_t i, double v) {
             parachute_settings* p = canopy(s, i);
             if (!p)
               return no_canopy;
             p->drag_area_m2 = v;
             p->drag_coefficient.reset();
             p->diameter_m.reset();
             return ok;
           }});
  const auto trigger_row = [](std::string_view path, dimension dim, std::string_view unit,
                              double unit_si, std::string_view example, value_range range,
                              std::string_view description) {
    return key_row{.path = path,
                   .dim = dim,
                   .unit = unit,
                   .unit_si = unit_si,
                   .example = example,
                   .range = range,
                   .default_text = "one of the deploy_ keys is required",
                   .description = description,
                   .sweepable = true,
                   .dispersible = true,
                   .group = "parachute.*.deploy"};
  };
  {
    key_row mach = trigger_row("parachute.*.deploy_mach", d::dimensionless, "", 1.0, "1.5",
                               positive(100.0), "opens when Mach falls through it");
    mach.get = get_trigger<deploy_trigger::mach>;
    mach.set = set_trigger<deploy_trigger::mach>;
    add(std::move(mach));
    key_row q = trigger_row("parachute.*.deploy_dynamic_pressure", d::pressure, "kPa", 1e3, "3 kPa",
                            positive(1e7), "opens when the dynamic pressure falls through it");
    q.get = get_trigger<deploy_trigger::dynamic_pressure>;
    q.set = set_trigger<deploy_trigger::dynamic_pressure>;
    add(std::move(q));
    key_row altitude =
        trigger_row("parachute.*.deploy_altitude", d::length, "km", units::km, "3 km",
                    between(-1e5, 1e8), "opens when the altitude falls through it");
    altitude.get = get_trigger<deploy_trigger::altitude>;
    altitude.set = set_trigger<deploy_trigger::altitude>;
    add(std::move(altitude));
    key_row time = trigger_row("parachute.*.deploy_time", d::time, "s", 1.0, "300 s", positive(1e7),
                               "opens this long after entry");
    time.range_note = "(seconds after entry)";
    time.get = get_trigger<deploy_trigger::time>;
    time.set = set_trigger<deploy_trigger::time>;
    add(std::move(time));
  }
  add({.path = "parachute.*.inflation_time",
       .dim = d::time,
       .unit = "s",
       .example = "1.5 s",
       .range = non_negative(1e4),
       .default_text = "0 s",
       .description = "from deployment to the full drag area",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t i) -> optional_value {
         const parachute_settings* p = canopy(s, i);
         return p ? optional_value(p->inflation_time_s) : std::nullopt;
       },
       .set =
           [](scenario& s, std::size_t i, double v) {
             parachute_settings* p = canopy(s, i);
             if (!p)
               return no_canopy;
             p->inflation_time_s = v;
             return ok;
           }});
  add({.path = "parachute.*.inflation_exponent",
       .dim = d::dimensionless,
       .example = "2",
       .range = {.lower = 0.0, .upper = 10.0, .lower_open = true},
       .default_text = "2",
       .description = "the drag area during inflation: CD S (t / inflation_time)^exponent",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t i) -> optional_value {
         const parachute_settings* p = canopy(s, i);
         return p ? optional_value(p->inflation_exponent) : std::nullopt;
       },
       .set =
           [](scenario& s, std::size_t i, double v) {
             parachute_settings* p = canopy(s, i);
             if (!p)
               return no_canopy;
             p->inflation_exponent = v;
             return ok;
           }});
  add({.path = "parachute.*.release_at_next",
       .kind = key_kind::flag,
       .default_text = "true",
       .description = "cut away when the next canopy deploys",
       .set_flag = [](scenario& s, std::size_t i, bool v) {
         parachute_settings* p = canopy(s, i);
         if (!p)
           return no_canopy;
         p->release_at_next = v;
         return ok;
       }});

  // --- [landing], [requirements]
  add({.path = "landing.elevation",
       .dim = d::length,
       .unit = "m",
       .example = "1300 m",
       .range = between(-1.2e4, 1e4),
       .range_note = "(the deepest and highest ground on Earth are within it)",
       .default_text = "0 m",
       .description = "the ground's altitude: the touchdown level",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         return s.landing.elevation_m;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.landing.elevation_m = v;
             return ok;
           }});
  add({.path = "landing.stopping_distance",
       .dim = d::length,
       .unit = "m",
       .example = "0.3 m",
       // A millimetre at least: the touchdown load goes as 1/d (1e-300 m printed 300 digits).
       .range = between(1e-3, 100.0),
       .default_text = "none (no touchdown load)",
       .description = "the stroke that takes out the touchdown speed: load v^2 / (2 g0 d) + 1 g",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) { return s.landing.stopping_distance_m; },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.landing.stopping_distance_m = v;
             return ok;
           }});
  add({.path = "requirements.max_load",
       .kind = key_kind::load_limit,
       .unit = "g",
       .example = "4 g",
       .range = positive(1e3),
       .range_note = "(multiples of g0)",
       .default_text = "none",
       .description = "the payload's limit on the sensed load, checked by phase",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) { return s.requirements.max_load_g; },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.requirements.max_load_g = v;
             return ok;
           }});

  // --- [guidance] (docs/guidance.md)
  add({.path = "guidance.mode",
       .kind = key_kind::choice,
       .default_text = "none",
       .description = "none (the scenario's bank), or predictor_corrector (closed-loop bank "
                      "guidance to the target)",
       .choices = {"none", "predictor_corrector"},
       .set_choice = [](scenario& s, std::size_t, std::string_view name) {
         return set_named(s.guidance.mode, name,
                          {guidance_mode::none, guidance_mode::predictor_corrector});
       }});
  add({.path = "guidance.target_latitude",
       .dim = d::angle,
       .unit = "deg",
       .unit_si = deg,
       .example = "47.78 deg",
       .range = angle_within(90.0),
       .default_text = "none (with target_longitude; or target_range)",
       .description = "the target's geodetic latitude",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) { return s.guidance.target_latitude_rad; },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.guidance.target_latitude_rad = v;
             return ok;
           }});
  add({.path = "guidance.target_longitude",
       .dim = d::angle,
       .unit = "deg",
       .unit_si = deg,
       .example = "67.71 deg",
       .range = angle_within(360.0),
       .default_text = "none (with target_latitude; or target_range)",
       .description = "the target's longitude (east positive)",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) { return s.guidance.target_longitude_rad; },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.guidance.target_longitude_rad = v;
             return ok;
           }});
  add({.path = "guidance.target_range",
       .dim = d::length,
       .unit = "km",
       .unit_si = units::km,
       .example = "2000 km",
       .range = positive(2e7),
       .range_note = "(along the surface, at most half way round)",
       .default_text = "none (or target_latitude and target_longitude)",
       .description = "the target's distance along the great circle of the initial ground track",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) { return s.guidance.target_range_m; },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.guidance.target_range_m = v;
             return ok;
           }});
  add({.path = "guidance.terminal_altitude",
       .dim = d::length,
       .unit = "km",
       .unit_si = units::km,
       .example = "10 km",
       .range = between(-1e5, 1e6),
       .default_text = "the first parachute's deployment, else 10 km",
       .description = "guidance ends descending through this altitude (the miss is measured there)",
       .sweepable = true,
       .dispersible = true,
       .group = "guidance.terminal",
       .get = [](const scenario& s, std::size_t) { return s.guidance.terminal_altitude_m; },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.guidance.terminal_altitude_m = v;
             s.guidance.terminal_velocity_m_s.reset();
             return ok;
           }});
  add({.path = "guidance.terminal_velocity",
       .dim = d::velocity,
       .unit = "m/s",
       .example = "400 m/s",
       .range = positive(1e5),
       .default_text = "the first parachute's deployment, else 10 km of altitude",
       .description = "guidance ends as the Earth-relative speed falls through this",
       .sweepable = true,
       .dispersible = true,
       .group = "guidance.terminal",
       .get = [](const scenario& s, std::size_t) { return s.guidance.terminal_velocity_m_s; },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.guidance.terminal_velocity_m_s = v;
             s.guidance.terminal_altitude_m.reset();
             return ok;
           }});
  add({.path = "guidance.cycle",
       .dim = d::time,
       .unit = "s",
       .example = "1 s",
       .range = {.lower = 1e-2, .upper = 1e3},
       .range_note = "(the guidance's period)",
       .default_text = "1 s",
       .description = "the time between guidance cycles (each a new bank command)",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value { return s.guidance.cycle_s; },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.guidance.cycle_s = v;
             return ok;
           }});
  add({.path = "guidance.initial_bank",
       .dim = d::angle,
       .unit = "deg",
       .unit_si = deg,
       .example = "45 deg",
       .range = angle_within(180.0),
       .default_text = "45 deg",
       .description = "the bank flown at the start, and the corrector's first guess of its "
                      "magnitude (its sign: the side taken while the target is in the corridor)",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         return s.guidance.initial_bank_rad;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.guidance.initial_bank_rad = v;
             return ok;
           }});
  add({.path = "guidance.final_bank",
       .dim = d::angle,
       .unit = "deg",
       .unit_si = deg,
       .example = "50 deg",
       .range = {.lower = 0.0, .upper = 180.0 * deg + angle_slack},
       .default_text = "50 deg",
       .description = "the profile's bank magnitude at the terminal energy (linear in energy from "
                      "the corrected magnitude now)",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         return s.guidance.final_bank_rad;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.guidance.final_bank_rad = v;
             return ok;
           }});
  add({.path = "guidance.bank_rate_limit",
       .dim = d::angular_rate,
       .unit = "deg/s",
       .unit_si = deg,
       .example = "20 deg/s",
       .range = positive(360.0 * deg),
       .default_text = "20 deg/s",
       .description = "the vehicle's largest roll rate",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         return s.guidance.bank_rate_limit_rad_s;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.guidance.bank_rate_limit_rad_s = v;
             return ok;
           }});
  add({.path = "guidance.bank_acceleration_limit",
       .dim = d::angular_acceleration,
       .unit = "deg/s2",
       .unit_si = deg,
       .example = "10 deg/s2",
       .range = positive(3600.0 * deg),
       .default_text = "10 deg/s2",
       .description = "the vehicle's largest roll acceleration",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         return s.guidance.bank_acceleration_limit_rad_s2;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.guidance.bank_acceleration_limit_rad_s2 = v;
             return ok;
           }});
  add({.path = "guidance.load_limit",
       .kind = key_kind::load_limit,
       .unit = "g",
       .example = "4 g",
       .range = positive(1e3),
       .range_note = "(multiples of g0)",
       .default_text = "[requirements] max_load, else none",
       .description = "the sensed load the guidance keeps below (more lift up when the predicted "
                      "or sensed load would pass it)",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) { return s.guidance.load_limit_g; },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.guidance.load_limit_g = v;
             return ok;
           }});
  const auto corridor = [](std::string_view path, bool speed, std::string_view example,
                           std::string_view fallback, std::string_view description) {
    return key_row{.path = path,
                   .dim = speed ? d::velocity : d::length,
                   .unit = speed ? "km/s" : "km",
                   .unit_si = units::km,
                   .example = example,
                   .range = speed ? non_negative(1e5) : non_negative(1e7),
                   .default_text = fallback,
                   .description = description,
                   .sweepable = true,
                   .dispersible = true};
  };
  {
    key_row high = corridor("guidance.reversal_corridor_high", false, "40 km", "40 km",
                            "the reversal corridor's half-width in crossrange at "
                            "reversal_corridor_high_speed and above");
    high.get = [](const scenario& s, std::size_t) -> optional_value {
      return s.guidance.reversal_corridor_high_m;
    };
    high.set = [](scenario& s, std::size_t, double v) {
      s.guidance.reversal_corridor_high_m = v;
      return ok;
    };
    add(std::move(high));
    key_row low = corridor("guidance.reversal_corridor_low", false, "1 km", "1 km",
                           "its half-width at reversal_corridor_low_speed and below (linear in "
                           "speed between)");
    low.get = [](const scenario& s, std::size_t) -> optional_value {
      return s.guidance.reversal_corridor_low_m;
    };
    low.set = [](scenario& s, std::size_t, double v) {
      s.guidance.reversal_corridor_low_m = v;
      return ok;
    };
    add(std::move(low));
    key_row high_speed = corridor("guidance.reversal_corridor_high_speed", true, "7 km/s", "7 km/s",
                                  "the Earth-relative speed of reversal_corridor_high");
    high_speed.get = [](const scenario& s, std::size_t) -> optional_value {
      return s.guidance.reversal_corridor_high_speed_m_s;
    };
    high_speed.set = [](scenario& s, std::size_t, double v) {
      s.guidance.reversal_corridor_high_speed_m_s = v;
      return ok;
    };
    add(std::move(high_speed));
    key_row low_speed = corridor("guidance.reversal_corridor_low_speed", true, "1 km/s", "1 km/s",
                                 "the Earth-relative speed of reversal_corridor_low");
    low_speed.get = [](const scenario& s, std::size_t) -> optional_value {
      return s.guidance.reversal_corridor_low_speed_m_s;
    };
    low_speed.set = [](scenario& s, std::size_t, double v) {
      s.guidance.reversal_corridor_low_speed_m_s = v;
      return ok;
    };
    add(std::move(low_speed));
  }
  // --- [guidance.predictor]: the onboard model
  add({.path = "guidance.predictor.atmosphere",
       .kind = key_kind::choice,
       .default_text = "the scenario's model",
       .description = "the predictor's atmosphere: us1976, exponential (Regan's) or thesis",
       .choices = {"us1976", "exponential", "thesis"},
       .set_choice = [](scenario& s, std::size_t, std::string_view name) {
         atmosphere_kind kind = atmosphere_kind::us1976;
         std::string why = set_named(
             kind, name,
             {atmosphere_kind::us1976, atmosphere_kind::exponential, atmosphere_kind::thesis});
         if (why.empty())
           s.guidance.predictor.atmosphere = kind;
         return why;
       }});
  const auto scale = [](std::string_view path, std::string_view description) {
    return key_row{.path = path,
                   .dim = d::dimensionless,
                   .example = "1.1",
                   .range = positive(1e3),
                   .default_text = "1",
                   .description = description,
                   .sweepable = true,
                   .dispersible = true};
  };
  {
    key_row density = scale("guidance.predictor.density_scale",
                            "multiplies the onboard model's density (the nominal model's, "
                            "undispersed in a Monte Carlo)");
    density.get = [](const scenario& s, std::size_t) -> optional_value {
      return s.guidance.predictor.density_scale;
    };
    density.set = [](scenario& s, std::size_t, double v) {
      s.guidance.predictor.density_scale = v;
      return ok;
    };
    add(std::move(density));
    key_row lift =
        scale("guidance.predictor.lift_scale", "multiplies the onboard model's lift coefficient");
    lift.get = [](const scenario& s, std::size_t) -> optional_value {
      return s.guidance.predictor.lift_scale;
    };
    lift.set = [](scenario& s, std::size_t, double v) {
      s.guidance.predictor.lift_scale = v;
      return ok;
    };
    add(std::move(lift));
    key_row drag =
        scale("guidance.predictor.drag_scale", "multiplies the onboard model's drag coefficient");
    drag.get = [](const scenario& s, std::size_t) -> optional_value {
      return s.guidance.predictor.drag_scale;
    };
    drag.set = [](scenario& s, std::size_t, double v) {
      s.guidance.predictor.drag_scale = v;
      return ok;
    };
    add(std::move(drag));
  }
  add({.path = "guidance.predictor.relative_tolerance",
       .dim = d::dimensionless,
       .example = "1e-6",
       .range = between(1e-12, 1e-2),
       .default_text = "1e-6",
       .description = "the predictor's integration tolerance (relative)",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         return s.guidance.predictor.relative_tolerance;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.guidance.predictor.relative_tolerance = v;
             return ok;
           }});
  add({.path = "guidance.predictor.estimation_gain",
       .dim = d::dimensionless,
       .example = "0.1",
       .range = between(0.0, 1.0),
       .default_text = "0.1",
       .description = "the onboard estimate's gain per cycle (0: none): the sensed drag and "
                      "lift-to-drag ratio over the model's scale the predictor's density and lift",
       .sweepable = true,
       .dispersible = true,
       .get = [](const scenario& s, std::size_t) -> optional_value {
         return s.guidance.predictor.estimation_gain;
       },
       .set =
           [](scenario& s, std::size_t, double v) {
             s.guidance.predictor.estimation_gain = v;
             return ok;
           }});
  return rows;
}

std::string number(double value) {
  char buffer[32];
  const auto end =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 10).ptr;
  return std::string(buffer, end);
}

std::string with_unit(const key_row& row, double si) {
  const std::string n = number(si / row.unit_si);
  return row.unit.empty() ? n : n + " " + std::string(row.unit);
}

}  // namespace

const std::vector<key_row>& all_keys() {
  static const std::vector<key_row> rows = make_rows();
  return rows;
}

const key_row* find_key(std::string_view path) {
  std::string pattern(path);
  if (path.starts_with("parachute.")) {
    const std::size_t second = path.find('.', 10);
    if (second != std::string_view::npos)
      pattern = "parachute.*" + std::string(path.substr(second));
  }
  for (const key_row& row : all_keys()) {
    if (row.path == pattern)
      return &row;
  }
  return nullptr;
}

std::vector<std::string_view> table_names() {
  std::vector<std::string_view> names;
  for (const key_row& row : all_keys()) {
    const std::string_view t = row.table();
    if (!t.empty() && std::find(names.begin(), names.end(), t) == names.end())
      names.push_back(t);
  }
  return names;
}

std::vector<std::string_view> keys_of_table(std::string_view table) {
  std::vector<std::string_view> names;
  for (const key_row& row : all_keys()) {
    if (row.table() == table)
      names.push_back(row.name());
  }
  return names;
}

std::string canopy_path(const scenario& s, std::size_t item, std::string_view key_name) {
  return "parachute." + s.parachutes.at(item).name + "." + std::string(key_name);
}

namespace {

std::vector<std::string> numeric_paths(const scenario* s, bool key_row::*which) {
  std::vector<std::string> out;
  for (const key_row& row : all_keys()) {
    if (!row.numeric() || !(row.*which))
      continue;
    if (row.per_canopy() && s && !s->parachutes.empty()) {
      for (std::size_t i = 0; i < s->parachutes.size(); ++i)
        out.push_back(canopy_path(*s, i, row.name()));
    } else {
      out.emplace_back(row.path);
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> sweepable_keys(const scenario* s) {
  return numeric_paths(s, &key_row::sweepable);
}

std::vector<std::string> dispersible_keys(const scenario* s) {
  return numeric_paths(s, &key_row::dispersible);
}

key_ref resolve_key(const scenario& s, std::string_view path, std::string_view what) {
  const key_row* row = find_key(path);
  if (!row) {
    std::vector<std::string> names;
    for (const key_row& r : all_keys()) {
      if (r.per_canopy()) {
        for (std::size_t i = 0; i < s.parachutes.size(); ++i)
          names.push_back(canopy_path(s, i, r.name()));
      } else {
        names.emplace_back(r.path);
      }
    }
    const std::vector<std::string_view> views(names.begin(), names.end());
    std::string message = std::string(what) + ": " + std::string(path) + " is not a scenario key";
    if (const auto near = text::closest(path, views))
      message += "; did you mean " + std::string(*near) + "?";
    else
      message += " (table.key; `reentry keys` lists them)";
    throw input_error(message);
  }
  key_ref ref{.row = row, .item = 0, .path = std::string(path)};
  if (row->per_canopy()) {
    const std::string_view name = path.substr(10, path.find('.', 10) - 10);
    std::vector<std::string_view> names;
    for (const parachute_settings& p : s.parachutes)
      names.push_back(p.name);
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
      std::string message =
          std::string(what) + ": the scenario has no parachute named \"" + std::string(name) + "\"";
      if (names.empty()) {
        message += " (it has none)";
      } else {
        std::string list;
        for (std::string_view n : names)
          list += (list.empty() ? "" : ", ") + std::string(n);
        message += "; its parachutes are " + list;
      }
      throw input_error(message);
    }
    ref.item = static_cast<std::size_t>(it - names.begin());
  }
  return ref;
}

std::string range_refusal(const key_row& row, double value) {
  const value_range& r = row.range;
  if (r.contains(value))
    return {};
  const std::string name(row.name());
  const bool below = r.lower_open ? !(value > r.lower) : !(value >= r.lower);
  std::string text;
  if (below && ((r.lower == 0.0 && r.lower_open) || (r.lower > 0.0 && value <= 0.0))) {
    text = name + " must be positive";  // (the first thing wrong with a value <= 0)
  } else if (below && r.lower == 0.0) {
    text = name + " must not be negative";
  } else if (std::isinf(r.lower) || (!below && r.lower == 0.0)) {
    text =
        name + (r.upper_open ? " must be below " : " must be at most ") + with_unit(row, r.upper);
  } else if (std::isinf(r.upper)) {
    text =
        name + (r.lower_open ? " must be above " : " must be at least ") + with_unit(row, r.lower);
  } else {
    text = name + " must be within " + range_text(row);
  }
  if (!row.range_note.empty())
    text += " " + std::string(row.range_note);
  return text;
}

std::string range_text(const key_row& row) {
  const value_range& r = row.range;
  if (std::isinf(r.lower) && std::isinf(r.upper))
    return "any";
  const std::string unit = row.unit.empty() ? "" : " " + std::string(row.unit);
  if (std::isinf(r.lower))
    return (r.upper_open ? "< " : "<= ") + number(r.upper / row.unit_si) + unit;
  if (std::isinf(r.upper))
    return (r.lower_open ? "> " : ">= ") + number(r.lower / row.unit_si) + unit;
  return (r.lower_open ? "(" : "[") + number(r.lower / row.unit_si) + ", " +
         number(r.upper / row.unit_si) + (r.upper_open ? ")" : "]") + unit;
}

}  // namespace reentry::keys
