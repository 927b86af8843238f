#include "core/entry/trajectory.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>
#include <span>
#include <string>
#include <variant>

#include "core/entry/dynamics.hpp"
#include "core/entry/ellipsoid.hpp"
#include "core/entry/frames.hpp"
#include "core/entry/kepler.hpp"
#include "core/error.hpp"
#include "core/guidance/predictor_corrector.hpp"
#include "core/number_text.hpp"
#include "core/ode/embedded_rk.hpp"
#include "core/ode/event_locator.hpp"

namespace reentry {

trajectory_result run_taylor_density(const scenario& s, const run_options& options);

const char* to_string(outcome o) {
  switch (o) {
    case outcome::stop_altitude:
      return "stop_altitude";
    case outcome::ground:
      return "ground";
    case outcome::skip_out:
      return "skip_out";
    case outcome::max_time:
      return "max_time";
    case outcome::step_failure:
      return "step_failure";
  }
  return "unknown";
}

namespace {

using rk = ode::embedded_rk<state_size>;

// What an event watches: g(t, y) = quantity - level.
enum class event_quantity { altitude, mach, dynamic_pressure, time, velocity };
enum class event_role {
  report,        // recorded, the run goes on (interface entry, Mach thresholds)
  interface,     // the atmosphere interface: upward is a skip-out
  terminal,      // ends the run (stop altitude, ground)
  breakpoint,    // a kink of the atmosphere or the aerodynamic table: the step restarts there
  deploy,        // a canopy's deployment condition: it opens (if the one before is out)
  inflated,      // a canopy reaches its full drag area: recorded, and the step restarts there
  guidance_end,  // the guidance's terminal condition: guidance ends (run_options::end_at: so does
                 // the run)
  entry_interface,  // a run from a burn: the first descending crossing is the entry
};

struct event_spec {
  event_quantity quantity;
  double level;
  ode::crossing_direction direction;
  event_role role;
  std::string name;
  outcome ends_with = outcome::stop_altitude;
  int sign = 0;            // the side of the level the run is on: -1 below, +1 above
  std::size_t canopy = 0;  // deploy and inflated: which parachute
  // A layer base the right-hand side steps across with the layer it starts in continued
  // (atmosphere_model::continues_layers): no approach, the crossing is located and restarted at.
  bool continued = false;
  // A breakpoint where the density or the coefficients jump (a thesis layer base, a row of a
  // step_above table) rather than kink: a peak on it is the model's step, not the flight's.
  bool jump = false;
};

// The right-hand side for a step: with the atmosphere layer the step starts in continued
// across the layer bases (entry_dynamics::in_layer), where the model can continue its layers.
struct step_rhs {
  const entry_dynamics* dynamics;
  bool layered;
  double layer_altitude_m;
  void operator()(double t, const entry_state& y, entry_state& dydt) const {
    if (layered)
      dynamics->in_layer(t, y, dydt, layer_altitude_m);
    else
      (*dynamics)(t, y, dydt);
  }
};

struct located {
  double t;
  std::size_t index;
  int new_sign;
};

// Peaks below these are not reported as events (they still count for the maxima).
constexpr double k_load_floor_g = 0.01;
constexpr double k_heat_flux_floor_w_m2 = 1e3;
// A load_peak or heat_flux_peak event is kept only if its topographic prominence
// (docs/trajectory.md, "Which peaks are listed") is at least this fraction of the peak or the
// floor, whichever is larger: 0.1 g, 10 kW/m2 (ten times the event floors above).
constexpr double k_peak_prominence_fraction = 0.05;
constexpr double k_load_prominence_floor_g = 0.1;
constexpr double k_heat_flux_prominence_floor_w_m2 = 1e4;

std::string format_m(double metres) {
  return std::isfinite(metres) ? std::to_string(std::lround(metres)) + " m" : "a non-finite";
}

class engine {
 public:
  engine(const scenario& s, const run_options& o)
      : m_s(s), m_opt(o), m_dyn(s), m_layered(m_dyn.atmosphere().continues_layers()) {
    if (o.bank)
      m_dyn.set_bank(o.bank);  // a predictor's profile (a guided run's own is set at its start)
  }

  trajectory_result run();
  // The state the run starts from (run_options::start, else the scenario's entry point).
  [[nodiscard]] entry_state start_state() {
    set_initial_state();
    apply_start();
    return m_y0;
  }

 private:
  void set_initial_state();
  void set_burn_state();
  void set_ground_track(const vec3& r, const vec3& v, const vec3& vertical_fallback);
  void build_events();
  step_rhs rhs_from(const entry_state& y) const;
  step_rhs rhs_from(const entry_state& y, double altitude) const;
  motion::step_function step_function_from(const entry_state& y, double altitude) const;
  std::span<const std::size_t> altitude_events_in(double low, double high) const;
  double event_value(const event_spec& e, double t, const entry_state& y) const;
  int side_at_start(const event_spec& e) const;
  trajectory_sample sample(double t, const entry_state& y);
  void record(const std::string& name, double t, const entry_state& y);
  void push_sample(const trajectory_sample& s);
  [[nodiscard]] std::string non_finite_cause(double t, const entry_state& y) const;
  void flush_rows(double t_safe);
  void emit_regular_samples(double t_from, double t_to, const rk& stepper);
  void track_peaks(rk& previous, rk& current, double t_end, const entry_state& y_end);
  void record_peak(const char* name, bool load, double a, double b, rk& previous, rk& current,
                   bool previous_valid);
  void add_to_peak_window(rk& previous, rk& current, double t_end,
                          const entry_dynamics::peak_quantities& p);
  void keep_peak(const char* name, bool load, double t, const entry_state& y, double value,
                 bool on_jump);
  void close_peaks_before_jump(double t, rk& previous, rk& current);
  void restart_peak_window(double t, const entry_state& y, const rk& stepper, bool jump);
  void finish(outcome o, const std::string& cause, double t, const entry_state& y);
  bool coast_to_next_entry(double& t, entry_state& y);
  struct step_plan {
    double t_limit;  // where the next step ends at the latest
    bool approach;   // that end is aimed just short of a breakpoint
  };
  step_plan step_limit(const rk& stepper, double t_max, double altitude) const;
  bool deploy_due(const event_spec& e) const;
  void deploy(std::size_t canopy, double t, const entry_state& y);
  void track_opening_loads(double t_from, double t_to, rk& stepper);
  void finish_touchdown_and_requirements();
  // Guidance (docs/guidance.md).
  void apply_start();
  void start_guidance();
  void guidance_cycle(double t, const entry_state& y);
  [[nodiscard]] double next_cycle_after(double t) const;
  [[nodiscard]] double next_guidance_break(double t) const;
  void guidance_break(double t, const entry_state& y, rk& stepper, rk& previous);
  void reach_terminal(double t, const entry_state& y);
  [[nodiscard]] terminal_state terminal_at(double t, const entry_state& y);
  void lean_peak(double t, double load_g);
  void finish_guidance();
  // The peak events' prominence (docs/trajectory.md, "Which peaks are listed").
  struct peak_series;
  void trace_peaks(double t, double load_g, double heat_flux_w_m2);
  void trace(peak_series& series, double t, double value);
  void new_peak(peak_series& series, const trajectory_sample& s);
  void drop_peak(peak_series& series, double t, double value);
  void settle_peaks(peak_series& series);

  const scenario& m_s;
  run_options m_opt;
  entry_dynamics m_dyn;
  bool m_layered;  // the model continues its layers (atmosphere_model::continues_layers)
  trajectory_result m_res;
  entry_state m_y0{};
  std::vector<event_spec> m_events;
  // The altitude events (all made by build_events) by ascending level, with their levels, and
  // the others (made there or later): a step can reach only the altitude events near it, found
  // by bisection instead of looking at each of the ~15 events at each step.
  std::vector<std::size_t> m_altitude_events;
  std::vector<double> m_altitude_levels;
  std::vector<std::size_t> m_other_events;
  // The entry point's great circle, Earth-fixed, for downrange and crossrange.
  vec3 m_p0, m_along0, m_normal0;
  double m_last_downrange_angle = 0.0;
  double m_next_sample_time = 0.0;
  // The last three step ends with their load and heat flux, for finding the peaks between.
  struct peak_window {
    double t[3] = {0, 0, 0};
    double load[3] = {0, 0, 0};
    double heat[3] = {0, 0, 0};
    int count = 0;
    // Whether the last two step ends rise in load or heat flux: only then can the next step end
    // close a bracket, and only then does track_peaks need the step before the next one.
    [[nodiscard]] bool rising() const {
      return count >= 2 && (load[count - 1] > load[count - 2] || heat[count - 1] > heat[count - 2]);
    }
  } m_window;
  // A raise of the flight's maximum load or heat flux by a value that is not listed as an event
  // (the value before a layer base's jump, mostly): the state is kept and its sample built only
  // when the maximum is read as a sample (settle_maxima), since sample() costs about five
  // right-hand sides and the maxima rise at most layer bases of a descent.
  struct pending_maximum {
    bool pending = false;
    double value = 0.0;
    double t = 0.0;
    entry_state y{};
  } m_pending_load, m_pending_heat;
  [[nodiscard]] double max_load_g() const {
    return m_pending_load.pending ? m_pending_load.value : m_res.max_load.load_g;
  }
  [[nodiscard]] double max_heat_flux() const {
    return m_pending_heat.pending ? m_pending_heat.value : m_res.max_heat_flux.heat_flux_w_m2;
  }
  void raise_maximum(bool load, double value, double t, const entry_state& y) {
    if (value > (load ? max_load_g() : max_heat_flux()))
      (load ? m_pending_load : m_pending_heat) = {true, value, t, y};
  }
  void set_max_load(const trajectory_sample& s) {
    m_res.max_load = s;
    m_pending_load.pending = false;
  }
  void set_max_heat_flux(const trajectory_sample& s) {
    m_res.max_heat_flux = s;
    m_pending_heat.pending = false;
  }
  void settle_maxima() {
    if (m_pending_load.pending)
      set_max_load(sample(m_pending_load.t, m_pending_load.y));
    if (m_pending_heat.pending)
      set_max_heat_flux(sample(m_pending_heat.t, m_pending_heat.y));
  }
  // Deployed canopies (index into the scenario's parachutes, parallel to m_res.parachutes).
  std::vector<std::size_t> m_deployed;
  std::vector<canopy_schedule> m_schedule;
  std::optional<trajectory_sample> m_max_load_before_deploy;
  entry_state m_final_y{};
  double m_t0 = 0.0;  // the run's start (run_options::start; a finite burn's end)
  // A guided run: its controller, the bank flown (a schedule of pieces the right-hand side reads),
  // the commands by time, and the break the step was aimed at (a cycle or a knot of the roll).
  std::unique_ptr<guidance::controller> m_guide;
  bank_law m_flown;
  std::vector<std::pair<double, double>> m_commands;
  bool m_guiding = false;
  // The lean run's peak load from its step ends (the last three).
  double m_lean_t[3] = {0, 0, 0}, m_lean_load[3] = {0, 0, 0};
  int m_lean_count = 0;
  bool m_lean_exited = false;  // out of the atmosphere once: the pass whose peak counts is over
  // Consecutive steps held at a vertical flight path (held_vertical).
  std::size_t m_vertical_steps = 0;
  [[nodiscard]] bool held_vertical(const rk& stepper);
  // One kind of peak event (load_peak, heat_flux_peak) and its prominence rule: the value at
  // every point the peak search has seen (step ends, the value before a breakpoint, events, the
  // peaks themselves), by time; and the events not yet known to stand out, with the lowest value
  // between each and the nearest higher point before it (or the start), and the lowest after it
  // so far. A pending peak's rows are held back from the stream (flush_rows) until it is kept or
  // dropped.
  struct pending_peak {
    double t = 0.0;
    double value = 0.0;
    double left_col = 0.0;
    double right_min = 0.0;
  };
  struct peak_series {
    const char* event_name;
    double trajectory_sample::*value;
    bool load;  // the load's (else the heat flux's): which running maximum counts
    double prominence_floor;
    std::vector<std::pair<double, double>> trace{};
    std::vector<pending_peak> pending{};
  };
  peak_series m_load_peaks{"load_peak", &trajectory_sample::load_g, true,
                           k_load_prominence_floor_g};
  peak_series m_heat_peaks{"heat_flux_peak", &trajectory_sample::heat_flux_w_m2, false,
                           k_heat_flux_prominence_floor_w_m2};
};

// What was not finite, for the step failure's message: the right-hand side at the last good state
// (the state itself is finite: the integrator keeps the last accepted one), or else a trial
// stage beyond it, whose derivatives overflowed before the step could be shortened.
std::string engine::non_finite_cause(double t, const entry_state& y) const {
  entry_state dydt{};
  m_dyn(t, y, dydt);
  const char* quantity = nullptr;
  if (!std::isfinite(dydt[3]) || !std::isfinite(dydt[4]) || !std::isfinite(dydt[5]))
    quantity = "acceleration";
  else if (!std::isfinite(dydt[6]))
    quantity = "heat flux";
  if (quantity)
    return std::string("the equations of motion gave a non-finite ") + quantity;
  return "a trial step's acceleration or heat flux overflowed (not finite)";
}

void engine::set_initial_state() {
  if (m_s.burn) {
    set_burn_state();
    return;
  }
  const auto& e = m_s.entry;
  const entry_point at = entry_point_of(m_s);
  // The entry point: its direction from the geocentric latitude, its radius from the altitude in
  // the run's kind.
  const double altitude_above_sphere = norm(entry_position_m(m_s)) - m_dyn.radius();
  double speed = 0.0;
  double flight_path_angle = e.flight_path_angle_rad;
  if (m_s.orbit) {
    // The burn to the aimed angle, or with a burn error the angle the burn as made reaches.
    const std::optional<double> flown = flown_flight_path_angle(m_s);
    if (!flown) {
      throw input_error(
          "[orbit] burn_error: with the burn error the orbit after the burn does not reach the "
          "entry altitude");
    }
    flight_path_angle = *flown;
    m_res.deorbit = flown_deorbit(m_s);
    speed = m_res.deorbit->entry_velocity_m_s;
  } else {
    if (!e.velocity_m_s) {
      throw input_error("[entry] velocity is required when the scenario has no [orbit]");
    }
    speed = *e.velocity_m_s;
  }
  // The deorbit burn gives an inertial speed; a given entry state is inertial or relative to the
  // rotating Earth as the scenario declares (converted exactly: v = v_rel + omega x r).
  vec3 r, v;
  to_cartesian({altitude_above_sphere, speed, flight_path_angle, e.heading_rad, at.latitude_rad,
                e.longitude_rad},
               m_dyn.radius(), r, v);
  if (e.frame == velocity_frame::relative)
    v += cross(m_dyn.omega(), r);
  m_y0 = {r.x, r.y, r.z, v.x, v.y, v.z, 0.0};
  // A vertical entry has no ground track: the heading's direction is taken.
  const local_axes ax = local_axes_at(at.latitude_rad, e.longitude_rad);
  set_ground_track(r, v, ax.north * std::cos(e.heading_rad) + ax.east * std::sin(e.heading_rad));
}

// The great circle through the start along the initial Earth-relative ground track, for
// downrange and crossrange.
void engine::set_ground_track(const vec3& r, const vec3& v, const vec3& vertical_fallback) {
  const vec3 v_rel = v - cross(m_dyn.omega(), r);
  m_p0 = normalized(r);
  vec3 horizontal = v_rel - m_p0 * dot(v_rel, m_p0);
  if (norm(horizontal) < 1e-9)
    horizontal = vertical_fallback;
  m_along0 = normalized(horizontal);
  m_normal0 = cross(m_p0, m_along0);
}

// A run from a [burn]: the state after the burn, in the engine's frame (the Earth-fixed frame at
// the burn, core/orbit/burn.hpp), at t = 0 for an impulsive burn, at the end of a finite one
// (half its duration after its centre, the run's t = 0).
void engine::set_burn_state() {
  const burn_state b = solve_burn(m_s);
  const vec3 r = b.after.position_m, v = b.after.velocity_m_s;
  m_y0 = {r.x, r.y, r.z, v.x, v.y, v.z, 0.0};
  m_t0 = b.after_time_s;
  set_ground_track(
      r, v, local_axes_at(std::atan2(r.z, std::hypot(r.x, r.y)), std::atan2(r.y, r.x)).north);
  m_res.burn = b;
}

void engine::build_events() {
  using ode::crossing_direction;
  if (m_guide || m_opt.end_at) {
    // First: where it coincides with the stop altitude (or a parachute's condition), guidance
    // ends before the run does (crossings at one time are handled in the order of the events).
    const guidance_terminal g = m_opt.end_at ? *m_opt.end_at : guidance::terminal_of(m_s);
    using q = guidance_terminal::quantity;
    const event_quantity quantity = g.what == q::altitude   ? event_quantity::altitude
                                    : g.what == q::velocity ? event_quantity::velocity
                                    : g.what == q::mach     ? event_quantity::mach
                                    : g.what == q::dynamic_pressure
                                        ? event_quantity::dynamic_pressure
                                        : event_quantity::time;
    m_events.push_back({quantity, g.level,
                        quantity == event_quantity::time ? crossing_direction::increasing
                                                         : crossing_direction::decreasing,
                        event_role::guidance_end, "guidance_end"});
  }
  const double stop = m_s.stop.altitude_m;
  if (stop > m_s.landing.elevation_m) {
    m_events.push_back({event_quantity::altitude, stop, crossing_direction::decreasing,
                        event_role::terminal, "stop_altitude", outcome::stop_altitude});
  }
  m_events.push_back({event_quantity::altitude, m_s.landing.elevation_m,
                      crossing_direction::decreasing, event_role::terminal, "ground",
                      outcome::ground});
  if (m_s.burn) {
    // (Before the atmosphere interface: at the same level, the entry is recorded before that
    // crossing restarts the step.)
    m_events.push_back({event_quantity::altitude, m_s.entry.height_m,
                        crossing_direction::decreasing, event_role::entry_interface, "entry"});
  }
  m_events.push_back({event_quantity::altitude, m_s.events.interface_altitude_m,
                      crossing_direction::any, event_role::interface, "interface"});
  for (double m : m_s.events.mach_thresholds) {
    if (m_opt.lean)
      break;
    m_events.push_back({event_quantity::mach, m, crossing_direction::any, event_role::report,
                        "mach_" + number_text(m)});
  }
  const bool continued = m_dyn.atmosphere().continues_layers();
  const std::vector<double> jumps = m_dyn.atmosphere().jumps_m();
  for (double b : m_dyn.atmosphere().breakpoints_m()) {
    if (b > 0.0) {
      m_events.push_back({.quantity = event_quantity::altitude,
                          .level = b,
                          .direction = crossing_direction::any,
                          .role = event_role::breakpoint,
                          .name = "atmosphere_breakpoint",
                          .continued = continued,
                          .jump = std::find(jumps.begin(), jumps.end(), b) != jumps.end()});
    }
  }
  if (m_dyn.aero().is_table()) {
    const event_quantity q = m_dyn.aero().key() == aero_key::altitude ? event_quantity::altitude
                             : m_dyn.aero().key() == aero_key::mach   ? event_quantity::mach
                                                                      : event_quantity::time;
    const bool steps = m_dyn.aero().table().interpolation == aero_interpolation::step_above;
    for (double b : m_dyn.aero().breakpoints()) {
      m_events.push_back({.quantity = q,
                          .level = b,
                          .direction = crossing_direction::any,
                          .role = event_role::breakpoint,
                          .name = "aerodynamic_breakpoint",
                          .jump = steps});
    }
  }
  for (std::size_t i = 0; i < (m_opt.lean ? 0 : m_s.parachutes.size()); ++i) {
    const parachute_settings& p = m_s.parachutes[i];
    const event_quantity q = p.trigger == deploy_trigger::mach ? event_quantity::mach
                             : p.trigger == deploy_trigger::dynamic_pressure
                                 ? event_quantity::dynamic_pressure
                             : p.trigger == deploy_trigger::altitude ? event_quantity::altitude
                                                                     : event_quantity::time;
    m_events.push_back({q, p.trigger_level,
                        q == event_quantity::time ? crossing_direction::increasing
                                                  : crossing_direction::decreasing,
                        event_role::deploy, "deploy_" + p.name, outcome::stop_altitude, 0, i});
  }
  for (std::size_t i = 0; i < m_events.size(); ++i) {
    m_events[i].sign = side_at_start(m_events[i]);
    (m_events[i].quantity == event_quantity::altitude ? m_altitude_events : m_other_events)
        .push_back(i);
  }
  std::stable_sort(
      m_altitude_events.begin(), m_altitude_events.end(),
      [&](std::size_t a, std::size_t b) { return m_events[a].level < m_events[b].level; });
  for (std::size_t i : m_altitude_events)
    m_altitude_levels.push_back(m_events[i].level);
}

// For a step from y: the layer is the one y is in, or about to enter (a micrometre along the
// climb or descent, so that a restart located on a layer base takes the layer it goes into).
step_rhs engine::rhs_from(const entry_state& y) const {
  return m_layered ? rhs_from(y, m_dyn.altitude(y)) : step_rhs{&m_dyn, false, 0.0};
}

// The same with altitude = m_dyn.altitude(y), already at hand.
step_rhs engine::rhs_from(const entry_state& y, double altitude) const {
  if (!m_layered)
    return {&m_dyn, false, 0.0};
  const double radial = y[0] * y[3] + y[1] * y[4] + y[2] * y[5];
  return {&m_dyn, true, altitude + std::copysign(1e-6, radial)};
}

// The same right-hand side compiled for the run's configuration (entry_dynamics::step_function):
// the same bits, for the steps themselves, where it is called a dozen times a step.
motion::step_function engine::step_function_from(const entry_state& y, double altitude) const {
  const step_rhs f = rhs_from(y, altitude);
  return m_dyn.step_function(f.layered ? &f.layer_altitude_m : nullptr);
}

// The altitude events with a level in [low, high], by ascending level.
std::span<const std::size_t> engine::altitude_events_in(double low, double high) const {
  const auto first = std::lower_bound(m_altitude_levels.begin(), m_altitude_levels.end(), low);
  // (upper_bound by a scan: a step's range holds no level, or one or two.)
  auto last = first;
  while (last != m_altitude_levels.end() && !(high < *last))
    ++last;
  return std::span(m_altitude_events)
      .subspan(static_cast<std::size_t>(first - m_altitude_levels.begin()),
               static_cast<std::size_t>(last - first));
}

double engine::event_value(const event_spec& e, double t, const entry_state& y) const {
  switch (e.quantity) {
    case event_quantity::altitude:
      return m_dyn.altitude(y) - e.level;
    case event_quantity::time:
      return t - e.level;
    case event_quantity::mach: {
      const auto p = m_dyn.evaluate(t, y);
      return p.mach ? *p.mach - e.level : -e.level;
    }
    case event_quantity::dynamic_pressure:
      return m_dyn.evaluate(t, y).dynamic_pressure_pa - e.level;
    case event_quantity::velocity: {
      const vec3 r{y[0], y[1], y[2]};
      return norm(vec3{y[3], y[4], y[5]} - cross(m_dyn.omega(), r)) - e.level;
    }
  }
  return 0.0;
}

int engine::side_at_start(const event_spec& e) const {
  const double g = event_value(e, m_t0, m_y0);
  if (g > 0.0)
    return 1;
  if (g < 0.0)
    return -1;
  // Exactly on the level at the start: the side the run is heading to.
  if (e.quantity == event_quantity::altitude) {
    const double radial = m_y0[0] * m_y0[3] + m_y0[1] * m_y0[4] + m_y0[2] * m_y0[5];
    return radial > 0.0 ? 1 : -1;
  }
  return e.quantity == event_quantity::time ? 1 : -1;
}

trajectory_sample engine::sample(double t, const entry_state& y) {
  const point_values p = m_dyn.evaluate(t, y);
  const spherical_state sph = to_spherical(p.position_m, p.relative_velocity_m_s, m_dyn.radius());
  trajectory_sample s;
  s.time_s = t;
  s.altitude_m = p.altitude_m;
  s.velocity_m_s = p.speed_m_s;
  s.relative_velocity_m_s = p.relative_speed_m_s;
  s.flight_path_angle_rad = sph.flight_path_angle_rad;
  // Without rotation the two velocities are the same bits (nearly always: v - 0 x r can turn a
  // -0 component into +0), and so are their angles: computed once then.
  const auto same_bits = [](const vec3& a, const vec3& b) {
    return std::bit_cast<std::array<std::uint64_t, 3>>(a) ==
           std::bit_cast<std::array<std::uint64_t, 3>>(b);
  };
  const spherical_state inertial = same_bits(p.relative_velocity_m_s, p.velocity_m_s)
                                       ? sph
                                       : to_spherical(p.position_m, p.velocity_m_s, m_dyn.radius());
  s.inertial_flight_path_angle_rad = inertial.flight_path_angle_rad;
  s.heading_rad = sph.heading_rad;
  s.inertial_heading_rad = inertial.heading_rad;
  const vec3 fixed = inertial_to_fixed(p.position_m, m_dyn.rotation_rate(), t);
  s.latitude_rad = m_dyn.geodetic() ? cartesian_to_geodetic(fixed, m_dyn.shape()).latitude_rad
                                    : sph.latitude_rad;
  double lon = sph.longitude_rad - m_dyn.rotation_rate() * t;
  lon = std::remainder(lon, 2.0 * std::numbers::pi);
  s.longitude_rad = lon;
  const vec3 u = normalized(fixed);
  const double raw = std::atan2(dot(u, m_along0), dot(u, m_p0));
  const double turns = std::round((m_last_downrange_angle - raw) / (2.0 * std::numbers::pi));
  const double angle = raw + 2.0 * std::numbers::pi * turns;
  m_last_downrange_angle = angle;
  s.downrange_m = m_dyn.radius() * angle;
  // Positive to the right of the ground track: along x up points left, so right is -normal.
  s.crossrange_m = -m_dyn.radius() * std::asin(std::clamp(dot(u, m_normal0), -1.0, 1.0));
  s.density_kg_m3 = p.density_kg_m3;
  s.mach = p.mach;
  s.dynamic_pressure_pa = p.dynamic_pressure_pa;
  s.load_g = p.load_g;
  s.load_thesis_g = p.load_thesis_g;
  s.heat_flux_w_m2 = p.heat_flux_w_m2;
  s.heat_load_j_m2 = p.heat_load_j_m2;
  s.lift_coefficient = p.aero.lift_coefficient;
  s.drag_coefficient = p.aero.drag_coefficient;
  s.bank_rad = p.aero.bank_rad;
  for (auto it = m_commands.rbegin(); it != m_commands.rend(); ++it) {
    if (it->first <= t) {
      s.bank_command_rad = it->second;
      break;
    }
  }
  s.parachute_drag_area_m2 = p.parachute_drag_area_m2;
  return s;
}

void engine::record(const std::string& name, double t, const entry_state& y) {
  const trajectory_sample s = sample(t, y);
  m_res.events.push_back({name, s});
  push_sample(s);
  if (!m_opt.lean)
    trace_peaks(t, s.load_g, s.heat_flux_w_m2);
}

void engine::push_sample(const trajectory_sample& s) {
  if (m_opt.record_samples) {
    m_res.samples.push_back(s);
    ++m_res.rows;
  }
}

// The rows before `t_safe`, in time order, to the stream: no later step inserts a row before it
// (a peak is searched back to the window's first point at the earliest, a step's samples are in
// the step). Equal times keep the order they were made in, as the final sort keeps them, so the
// streamed rows are the kept rows, row for row.
void engine::flush_rows(double t_safe) {
  if (!m_opt.stream || m_res.samples.empty())
    return;
  // A peak not yet kept or dropped names its row only once decided.
  for (const peak_series* series : {&m_load_peaks, &m_heat_peaks}) {
    for (const pending_peak& p : series->pending)
      t_safe = std::min(t_safe, p.t);
  }
  std::stable_sort(
      m_res.samples.begin(), m_res.samples.end(),
      [](const trajectory_sample& a, const trajectory_sample& b) { return a.time_s < b.time_s; });
  std::size_t n = 0;
  std::string names;
  for (; n < m_res.samples.size() && m_res.samples[n].time_s < t_safe; ++n) {
    const trajectory_sample& row = m_res.samples[n];
    names.clear();
    // The events at the row's time, in the order they were recorded (the CSV's last column), on
    // the last row at that time only (io::trajectory_csv's rule; a row at the same time is
    // never behind t_safe while this one is before it).
    std::vector<const trajectory_event*> at;
    const bool last_at_its_time =
        n + 1 == m_res.samples.size() || m_res.samples[n + 1].time_s != row.time_s;
    for (const trajectory_event& e : m_res.events) {
      if (last_at_its_time && e.state.time_s == row.time_s)
        at.push_back(&e);
    }
    for (const trajectory_event* e : at)
      names += (names.empty() ? "" : ";") + e->name;
    m_opt.stream(row, names);
  }
  m_res.samples.erase(m_res.samples.begin(),
                      m_res.samples.begin() + static_cast<std::ptrdiff_t>(n));
}

void engine::emit_regular_samples(double t_from, double t_to, const rk& stepper) {
  if (!m_opt.record_samples)
    return;
  while (m_next_sample_time <= t_to) {
    if (m_next_sample_time >= t_from) {
      push_sample(sample(m_next_sample_time, stepper.dense(m_next_sample_time)));
    }
    m_next_sample_time += m_s.output.step_s;
  }
}

// Peaks are bracketed by three step ends whose middle value is the largest; the maximum is then
// found by Brent's search (ode::locate_maximum) on the dense output of the two steps between them.
void engine::track_peaks(rk& previous, rk& current, double t_end, const entry_state& y_end) {
  // At a step end the integrator holds the right-hand side there already.
  const auto p = t_end == current.t() && y_end == current.y()
                     ? m_dyn.peaks_from_derivative(y_end, current.dydt())
                     : m_dyn.peaks(t_end, y_end);
  if (m_opt.lean) {
    lean_peak(t_end, p.load_g);
    return;
  }
  trace_peaks(t_end, p.load_g, p.heat_flux_w_m2);
  add_to_peak_window(previous, current, t_end, p);
}

void engine::add_to_peak_window(rk& previous, rk& current, double t_end,
                                const entry_dynamics::peak_quantities& p) {
  peak_window& w = m_window;
  if (w.count == 3) {
    for (int k = 0; k < 2; ++k) {
      w.t[k] = w.t[k + 1], w.load[k] = w.load[k + 1], w.heat[k] = w.heat[k + 1];
    }
    w.count = 2;
  }
  w.t[w.count] = t_end, w.load[w.count] = p.load_g, w.heat[w.count] = p.heat_flux_w_m2;
  ++w.count;
  if (w.count < 3)
    return;
  // The window's first step is `previous`'s when that step ends where `current` starts.
  const bool previous_valid = previous.t() > previous.t_previous() &&
                              previous.t_previous() <= w.t[0] && previous.t() >= w.t[1];
  // Else the search stays in `current`'s step (from its start, or from the window's start when
  // that is inside it, as for the points close_peaks_before_jump adds).
  const double a = previous_valid ? w.t[0] : std::max(w.t[0], current.t_previous());
  // A bracket worth a search: one that may be reported (above the floor) or may beat the
  // running maximum (the search can raise the middle value by a little, never by half).
  const auto worth = [](double middle, double floor, double best) {
    return middle >= floor || 1.5 * middle > best;
  };
  if (w.load[1] > w.load[0] && w.load[1] >= w.load[2] &&
      worth(w.load[1], k_load_floor_g, max_load_g())) {
    record_peak("load_peak", true, a, w.t[2], previous, current, previous_valid);
  }
  if (w.heat[1] > w.heat[0] && w.heat[1] >= w.heat[2] &&
      worth(w.heat[1], k_heat_flux_floor_w_m2, max_heat_flux())) {
    record_peak("heat_flux_peak", false, a, w.t[2], previous, current, previous_valid);
  }
}

void engine::record_peak(const char* name, bool load, double a, double b, rk& previous, rk& current,
                         bool previous_valid) {
  if (previous_valid && !previous.prepare_dense(rhs_from(previous.y_previous())))
    previous_valid = false;
  if (!current.prepare_dense(rhs_from(current.y_previous())))
    return;
  const double t0 = current.t_previous();
  const auto state_at = [&](double t) {
    if (t < t0)
      return previous_valid ? previous.dense(t) : current.dense(t0);
    return current.dense(std::min(t, current.t()));
  };
  const auto f = [&](double t) {
    const auto p = m_dyn.peaks(t, state_at(t));
    return load ? p.load_g : p.heat_flux_w_m2;
  };
  // 1e-7 of the time: a flat maximum's value is then exact to ~1e-12 relative.
  const double tolerance = 1e-7 * std::max(1.0, b);
  // (No bracket spans a breakpoint's jump: close_peaks_before_jump and restart_peak_window.)
  const auto [t_peak, v_peak] =
      ode::locate_maximum(f, std::max(a, previous_valid ? a : t0), b, tolerance);
  const entry_state y_peak = state_at(t_peak);
  // A peak sitting on a layer base where the density jumps is the model's own step (the thesis's
  // layers jump down by up to 0.55% at their bases), not a feature of the flight. (At a kink, a
  // base of US 1976 or a table's row, the value is continuous and a peak there is the flight's:
  // restart_peak_window keeps it.)
  const double altitude = m_dyn.altitude(y_peak);
  const bool on_jump = std::any_of(m_events.begin(), m_events.end(), [&](const event_spec& e) {
    return e.role == event_role::breakpoint && e.jump && e.quantity == event_quantity::altitude &&
           std::abs(altitude - e.level) < 1.0;
  });
  keep_peak(name, load, t_peak, y_peak, v_peak, on_jump);
}

// A peak found: an event (and a row) when above the floor and not on a jump, which keep the
// wiggles of a near-vacuum and the model's steps out of the event list; the running maxima see
// every peak either way.
void engine::keep_peak(const char* name, bool load, double t, const entry_state& y, double value,
                       bool on_jump) {
  const double floor = load ? k_load_floor_g : k_heat_flux_floor_w_m2;
  if (value >= floor && !on_jump) {
    const trajectory_sample s = sample(t, y);
    m_res.events.push_back({name, s});
    push_sample(s);
    if (value > (load ? max_load_g() : max_heat_flux()))
      load ? set_max_load(s) : set_max_heat_flux(s);
    new_peak(load ? m_load_peaks : m_heat_peaks, s);
  } else {
    raise_maximum(load, value, t, y);
  }
}

// At a breakpoint crossed at t the load and heat flux may jump (a thesis layer base: density
// 0.14-0.55% lower below it), so the peaks before it are settled on its old side alone, and the
// window starts again after it (restart_peak_window). On the crossing step's dense output, just
// before t: that value ends the window (the bracket of a maximum in the step before), and if the
// values fall into the jump, a point extrapolated just beyond closes the bracket of a maximum
// inside the crossing step, which no later step end could close. The value just before the jump
// also counts for the flight's maxima (a load rising to a base peaks there); where the value
// jumps it is the model's step and no event, where it only kinks restart_peak_window lists it.
void engine::close_peaks_before_jump(double t, rk& previous, rk& current) {
  if (m_opt.lean)
    return;
  const double tolerance = 1e-7 * std::max(1.0, std::abs(t));  // record_peak's
  const double t_before = t - tolerance;
  if (!(t_before - tolerance > current.t_previous())) {
    // The crossing step is too short to hold a point before t (steps shrink as they close in on
    // a breakpoint): its start, already the window's last point, is the value just before the
    // jump, and it counts for the flight's maxima. (A load rising into a base and falling below
    // it peaks there: a dispersed capsule's 8.34 g entry peak at US 1976's 32 km base was lost,
    // and the drogue's 5.76 g opening reported as the flight's maximum.)
    const auto p = m_dyn.peaks(current.t_previous(), current.y_previous());
    raise_maximum(true, p.load_g, current.t_previous(), current.y_previous());
    raise_maximum(false, p.heat_flux_w_m2, current.t_previous(), current.y_previous());
    return;
  }
  const entry_state y = current.dense(t_before);
  const auto p = m_dyn.peaks(t_before, y);
  trace_peaks(t_before, p.load_g, p.heat_flux_w_m2);
  add_to_peak_window(previous, current, t_before, p);
  const auto earlier = m_dyn.peaks(t_before - tolerance, current.dense(t_before - tolerance));
  const bool load_falls = earlier.load_g > p.load_g;
  const bool heat_falls = earlier.heat_flux_w_m2 > p.heat_flux_w_m2;
  if (load_falls || heat_falls) {
    // Half the tolerance beyond, still before t: slope-extrapolated where falling, else equal.
    const double t_after = t_before + 0.5 * tolerance;
    add_to_peak_window(
        previous, current, t_after,
        {.load_g = load_falls ? 1.5 * p.load_g - 0.5 * earlier.load_g : p.load_g,
         .heat_flux_w_m2 = heat_falls ? 1.5 * p.heat_flux_w_m2 - 0.5 * earlier.heat_flux_w_m2
                                      : p.heat_flux_w_m2});
  }
  raise_maximum(true, p.load_g, t_before, y);
  raise_maximum(false, p.heat_flux_w_m2, t_before, y);
}

// After a breakpoint the peak window starts again at the crossing (t, y), the integrator
// restarted there: values before a jump do not compare with those after it. Kept across, the
// step end before the jump hid a maximum inside the step after it, whenever the jump put the
// crossing's value below it (the dispersed Freeflyer missed peaks up to 1.2% higher, a few
// seconds from a thesis layer base, in 6% of its samples). The window's first point is then one
// just before the crossing extrapolated from the new side (the values' slope there, from an
// Euler step of 1e-4 of the next step on the restarted derivative), so that a maximum in the
// next step is bracketed by its two ends, as anywhere else.
void engine::restart_peak_window(double t, const entry_state& y, const rk& stepper, bool jump) {
  const auto now = m_dyn.peaks_from_derivative(y, stepper.dydt());
  const double dt = 1e-4 * std::max(stepper.next_step_size(), 1e-6);
  entry_state ahead;
  for (std::size_t i = 0; i < ahead.size(); ++i)
    ahead[i] = y[i] + dt * stepper.dydt()[i];
  const auto next = m_dyn.peaks(t + dt, ahead);
  // At a kink (no jump: a US 1976 layer base, a table's row) a value rising into the breakpoint
  // and falling after it peaks there, and neither side's window brackets it: it is kept here.
  // (A steep probe in a table atmosphere constant below 40 km reported its 21.3 g maximum at
  // 40 km with no load_peak event.)
  if (!jump && !m_opt.lean && m_window.count >= 1) {
    const int last = m_window.count - 1;
    if (now.load_g > m_window.load[last] && now.load_g > next.load_g)
      keep_peak("load_peak", true, t, y, now.load_g, false);
    if (now.heat_flux_w_m2 > m_window.heat[last] && now.heat_flux_w_m2 > next.heat_flux_w_m2)
      keep_peak("heat_flux_peak", false, t, y, now.heat_flux_w_m2, false);
  }
  m_window = {};
  m_window.t[0] = t - dt, m_window.t[1] = t;
  m_window.load[0] = 2.0 * now.load_g - next.load_g, m_window.load[1] = now.load_g;
  m_window.heat[0] = 2.0 * now.heat_flux_w_m2 - next.heat_flux_w_m2;
  m_window.heat[1] = now.heat_flux_w_m2;
  m_window.count = 2;
}

// A load_peak or heat_flux_peak event is kept when it stands out from its neighbourhood by its
// topographic prominence: its height above the higher of its two cols, the lowest value between it
// and the nearest higher point on each side (or that side's end of the flight). A ripple (two
// peaks a second or two apart) or the wobble of a descent under a canopy has a prominence of a
// fraction of a percent; a peak of its own falls by tens of percent before the value rises again.
// The left col is known when the peak is found; the right one only falls as the flight goes on, so
// a peak is kept as soon as it stands out, and dropped when a higher value comes first (or the run
// ends, unless it is the flight's maximum, always reported). The cols are read at the points the
// peak search sees (step ends, events), so a prominence is at most a step's curvature low.
void engine::trace_peaks(double t, double load_g, double heat_flux_w_m2) {
  trace(m_load_peaks, t, load_g);
  trace(m_heat_peaks, t, heat_flux_w_m2);
}

void engine::trace(peak_series& series, double t, double value) {
  auto& points = series.trace;
  if (points.empty() || t >= points.back().first) {
    points.emplace_back(t, value);
  } else {
    const auto at = std::upper_bound(points.begin(), points.end(), t,
                                     [](double x, const auto& e) { return x < e.first; });
    points.emplace(at, t, value);
  }
  auto& pending = series.pending;
  for (std::size_t i = 0; i < pending.size();) {
    pending_peak& p = pending[i];
    if (!(t > p.t)) {
      ++i;
      continue;
    }
    if (value > p.value) {
      const pending_peak dropped = p;
      pending.erase(pending.begin() + static_cast<std::ptrdiff_t>(i));
      drop_peak(series, dropped.t, dropped.value);
      continue;
    }
    p.right_min = std::min(p.right_min, value);
    const double needed = std::max(k_peak_prominence_fraction * p.value, series.prominence_floor);
    if (p.value - std::max(p.left_col, p.right_min) >= needed) {
      pending.erase(pending.begin() + static_cast<std::ptrdiff_t>(i));
      continue;  // kept: it stands out
    }
    ++i;
  }
}

void engine::new_peak(peak_series& series, const trajectory_sample& s) {
  const double v = s.*series.value;
  pending_peak p{.t = s.time_s, .value = v, .left_col = v, .right_min = v};
  // The points already seen on either side of it (the trace holds no point at the peak yet).
  auto& points = series.trace;
  const auto at = std::lower_bound(points.begin(), points.end(), p.t,
                                   [](const auto& e, double x) { return e.first < x; });
  for (auto it = at; it != points.begin();) {
    --it;
    if (it->second > p.value)
      break;
    p.left_col = std::min(p.left_col, it->second);
  }
  // A peak whose left col is too high can stand out on no side: dropped now, unless it may yet
  // be the flight's maximum (the highest so far).
  const double needed = std::max(k_peak_prominence_fraction * p.value, series.prominence_floor);
  const double running_maximum = series.load ? max_load_g() : max_heat_flux();
  if (p.value - p.left_col < needed && p.value < running_maximum) {
    drop_peak(series, p.t, p.value);
    trace(series, p.t, p.value);
    return;
  }
  series.pending.push_back(p);
  // Then itself and the points after it, as if they came now: itself too for the peaks pending
  // before it, which a higher one drops (a peak of a ripple was kept when the lower points after
  // the higher one came and its right col fell).
  std::vector<std::pair<double, double>> after(at, points.end());
  points.erase(at, points.end());
  trace(series, p.t, p.value);
  for (const auto& [t, value] : after)
    trace(series, t, value);
}

void engine::drop_peak(peak_series& series, double t, double value) {
  const auto event = std::find_if(m_res.events.begin(), m_res.events.end(), [&](const auto& e) {
    return e.name == series.event_name && e.state.time_s == t && e.state.*series.value == value;
  });
  if (event != m_res.events.end())
    m_res.events.erase(event);
  // Its row too (held back from the stream while the peak was pending).
  const auto row = std::find_if(m_res.samples.begin(), m_res.samples.end(), [&](const auto& x) {
    return x.time_s == t && x.*series.value == value;
  });
  if (row != m_res.samples.end()) {
    m_res.samples.erase(row);
    --m_res.rows;
  }
}

// At the end: the peaks still pending never stood out; the flight's maximum is kept regardless.
void engine::settle_peaks(peak_series& series) {
  const std::vector<pending_peak> pending = std::move(series.pending);
  series.pending.clear();
  const trajectory_sample& maximum = series.load ? m_res.max_load : m_res.max_heat_flux;
  for (const pending_peak& p : pending) {
    if (!(p.t == maximum.time_s || p.value >= maximum.*series.value))
      drop_peak(series, p.t, p.value);
  }
}

void engine::finish(outcome o, const std::string& cause, double t, const entry_state& y) {
  m_final_y = y;
  m_res.end = o;
  m_res.end_cause = cause;
  const char* name = to_string(o);
  record(name, t, y);
  m_res.final_state = m_res.events.back().state;
  settle_maxima();
  // The peaks may sit at an end of the run.
  for (const trajectory_sample* s : {&m_res.entry, &m_res.final_state}) {
    if (s->load_g > m_res.max_load.load_g)
      m_res.max_load = *s;
    if (s->heat_flux_w_m2 > m_res.max_heat_flux.heat_flux_w_m2)
      m_res.max_heat_flux = *s;
  }
}

bool engine::coast_to_next_entry(double& t, entry_state& y) {
  const vec3 r{y[0], y[1], y[2]}, v{y[3], y[4], y[5]};
  const auto next = kepler_return_to_radius(r, v, m_dyn.gravitational_parameter());
  if (!next)
    return false;
  t += next->time_of_flight_s;
  y = {next->position.x,
       next->position.y,
       next->position.z,
       next->velocity.x,
       next->velocity.y,
       next->velocity.z,
       y[6]};
  return true;
}

// The first time dt > 0 at which z + rate dt + accel dt^2 / 2 reaches z + dz; infinite when that
// quadratic never does.
double predicted_crossing_time(double dz, double rate, double accel) {
  constexpr double never = std::numeric_limits<double>::infinity();
  const double a = 0.5 * accel, b = rate, c = -dz;
  if (a == 0.0)
    return b != 0.0 && -c / b > 0.0 ? -c / b : never;
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0)
    return never;
  // The roots without cancellation (Numerical Recipes, 3rd ed., eq. 5.6.4).
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  double best = never;
  for (const double root : {q / a, q != 0.0 ? c / q : never}) {
    if (root > 0.0 && root < best)
      best = root;
  }
  return best;
}

// Where the next step should end at the latest. A step that straddles a kink or a jump (a layer
// base, a table row) is rejected, often several times, before one is accepted: its error
// estimate measures the jump. So a step that would reach a breakpoint is aimed 0.03% short of the
// predicted crossing (predicted from the altitude's rate and second derivative now; exactly, for
// times), and the next, a sliver, just past it: both are accepted at the first try, the crossing
// is located on the sliver's dense output and the integrator restarted there. Other events need
// no care (the solution is smooth through them): the step is aimed just past them.
engine::step_plan engine::step_limit(const rk& stepper, double t_max, double altitude) const {
  const double t = stepper.t();
  const entry_state& y = stepper.y();
  const entry_state& dydt = stepper.dydt();
  const double proposed = stepper.next_step_size();
  const double r = std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
  const double climb = (y[0] * y[3] + y[1] * y[4] + y[2] * y[5]) / r;
  const double v2 = y[3] * y[3] + y[4] * y[4] + y[5] * y[5];
  const double r_dot_a = y[0] * dydt[3] + y[1] * dydt[4] + y[2] * dydt[5];
  const double climb_rate = (v2 + r_dot_a - climb * climb) / r;  // d2|r|/dt2
  // Of the predicted time to a breakpoint. The sliver's error estimate is about its length times
  // the jump in the derivative, so the closer the approach, the surer the sliver is accepted;
  // the quadratic's prediction errs by up to 3e-3 of a 7 s step low in the thesis Freeflyer,
  // where an approach that overshoots is rejected once and retried shorter. Measured over
  // 0.5%, 0.2%, 0.1%, 0.03% and 0.01% (thesis Freeflyer, rtol = atol = 1e-8, before its layers
  // were continued; the approach now serves US 1976, tables and aerodynamic rows): 0.03% gave
  // the fewest evaluations with either method (DOPRI5 1,331 -> 1,199, DOP853 1,510 -> 1,198;
  // 1,193 and 1,137 with the step size from before the first approach restored), the 0.5% used
  // before had a sliver rejected at 4 of 9 layer bases, each then costing 6 steps.
  constexpr double approach_short = 3e-4;
  constexpr double sliver = 0.01;  // of the step size: close enough to step across
  // A layer base the step crosses with its layer continued is aimed 1% past (of the predicted
  // time to it), beyond the prediction's error, so that the step reaches it.
  constexpr double past_continued = 0.01;
  step_plan plan{t_max, false};
  const auto consider = [&](const event_spec& e, double dt) {
    if (!(dt > 0.0 && dt < proposed))
      return;
    const bool approach = e.role == event_role::breakpoint && !e.continued &&
                          e.quantity == event_quantity::altitude && dt > sliver * proposed;
    const double end = approach      ? t + (1.0 - approach_short) * dt
                       : e.continued ? t + dt * (1.0 + past_continued)
                                     : t + dt * (1.0 + 1e-6) + 1e-9;
    if (end < plan.t_limit)
      plan = {end, approach};
  };
  // Beyond this distance, the quadratic's own bound within the proposed step, no altitude level
  // can be reached: no root to solve for.
  const double reach = proposed * (std::abs(climb) + 0.5 * std::abs(climb_rate) * proposed);
  for (std::size_t i : altitude_events_in(altitude - reach, altitude + reach)) {
    const event_spec& e = m_events[i];
    consider(e, predicted_crossing_time(e.level - altitude, climb, climb_rate));
  }
  for (std::size_t i : m_other_events) {
    const event_spec& e = m_events[i];
    if (e.quantity == event_quantity::time)
      consider(e, e.level - t);
  }
  // A guided run's steps end exactly at its cycles and at the knots of the roll it flies (and a
  // predictor's at those of its lead-in).
  const double next =
      m_dyn.bank() ? next_guidance_break(t) : std::numeric_limits<double>::infinity();
  if (next < plan.t_limit)
    plan = {next, false};
  return plan;
}

// A canopy opens once, and only after the one before it (a main after its drogue).
bool engine::deploy_due(const event_spec& e) const {
  const auto deployed = [&](std::size_t i) {
    return std::find(m_deployed.begin(), m_deployed.end(), i) != m_deployed.end();
  };
  return !deployed(e.canopy) && (e.canopy == 0 || deployed(e.canopy - 1));
}

void engine::deploy(std::size_t canopy, double t, const entry_state& y) {
  const parachute_settings& p = m_s.parachutes[canopy];
  if (m_deployed.empty()) {
    settle_maxima();
    m_max_load_before_deploy = m_res.max_load;
  }
  // The canopies out so far are cut away if they are meant to be (a drogue when the main opens).
  for (std::size_t k = 0; k < m_deployed.size(); ++k) {
    const parachute_settings& earlier = m_s.parachutes[m_deployed[k]];
    if (earlier.release_at_next && m_schedule[k].release_time_s > t) {
      m_schedule[k].release_time_s = t;
      record("release_" + earlier.name, t, y);
    }
  }
  m_deployed.push_back(canopy);
  m_schedule.push_back({.deploy_time_s = t,
                        .drag_area_m2 = p.drag_area(),
                        .inflation_time_s = p.inflation_time_s,
                        .inflation_exponent = p.inflation_exponent});
  m_dyn.set_canopies(m_schedule);
  // The load jumps here (a canopy cut away, or one opening at once): a peak bracket must not
  // straddle the jump, so the window of step ends starts again.
  m_window.count = 0;
  record("deploy_" + p.name, t, y);
  parachute_event ev{.name = p.name,
                     .deployed = m_res.events.back().state,
                     .inflated = std::nullopt,
                     .peak_opening_load_g = m_res.events.back().state.load_g,
                     .peak_opening_load_time_s = t,
                     .peak_opening_load_altitude_m = m_res.events.back().state.altitude_m};
  if (p.inflation_time_s > 0.0) {
    m_other_events.push_back(m_events.size());
    m_events.push_back({event_quantity::time, t + p.inflation_time_s,
                        ode::crossing_direction::increasing, event_role::inflated,
                        "inflated_" + p.name, outcome::stop_altitude, -1, canopy});
  } else {
    ev.inflated = ev.deployed;
  }
  if (ev.peak_opening_load_g > max_load_g())
    set_max_load(ev.deployed);
  m_res.parachutes.push_back(std::move(ev));
  // The next canopy's condition may already hold (a main's altitude passed under the drogue's
  // inflation): it opens now.
  for (std::size_t i = 0; i < m_events.size(); ++i) {
    const event_spec& next = m_events[i];
    if (next.role != event_role::deploy || next.canopy != canopy + 1 || !deploy_due(next))
      continue;
    const bool passed =
        next.direction == ode::crossing_direction::increasing ? next.sign > 0 : next.sign < 0;
    if (passed)
      deploy(canopy + 1, t, y);
    break;
  }
}

// The opening load: the largest sensed load while a canopy inflates, by sampling the step's dense
// output over the inflation and refining the best sample by Brent's search.
void engine::track_opening_loads(double t_from, double t_to, rk& stepper) {
  for (std::size_t k = 0; k < m_schedule.size(); ++k) {
    const canopy_schedule& c = m_schedule[k];
    const double lo = std::max(t_from, c.deploy_time_s);
    const double hi = std::min(t_to, c.deploy_time_s + c.inflation_time_s);
    if (!(hi > lo) || !stepper.prepare_dense(rhs_from(stepper.y_previous())))
      continue;
    const auto load = [&](double t) { return m_dyn.peaks(t, stepper.dense(t)).load_g; };
    constexpr int n = 8;
    double best_t = lo, best = load(lo);
    for (int i = 1; i <= n; ++i) {
      const double t = lo + (hi - lo) * i / n;
      const double value = load(t);
      if (value > best)
        best = value, best_t = t;
    }
    const double h = (hi - lo) / n;
    const auto [t_peak, v_peak] = ode::locate_maximum(
        load, std::max(lo, best_t - h), std::min(hi, best_t + h), 1e-7 * std::max(1.0, hi));
    if (v_peak > best)
      best = v_peak, best_t = t_peak;
    trace(m_load_peaks, best_t, best);
    parachute_event& ev = m_res.parachutes[k];
    if (best > ev.peak_opening_load_g) {
      ev.peak_opening_load_g = best;
      ev.peak_opening_load_time_s = best_t;
      ev.peak_opening_load_altitude_m = m_dyn.altitude(stepper.dense(best_t));
    }
    if (best > max_load_g()) {
      // The flight's peak: written with the other rows, so the written trajectory holds it.
      set_max_load(sample(best_t, stepper.dense(best_t)));
      push_sample(m_res.max_load);
    }
  }
}

void engine::finish_touchdown_and_requirements() {
  if (m_res.end == outcome::ground) {
    touchdown_state td;
    td.state = m_res.final_state;
    if (m_s.burn) {
      // From a real orbit the landing point is geodetic on the planet's ellipsoid, whatever the
      // run's altitude kind (docs/orbit.md).
      const vec3 fixed = inertial_to_fixed({m_final_y[0], m_final_y[1], m_final_y[2]},
                                           m_dyn.rotation_rate(), td.state.time_s);
      const geodetic_point p = cartesian_to_geodetic(
          fixed, {m_s.planet.constants.radius_m, m_s.planet.constants.flattening});
      td.state.latitude_rad = p.latitude_rad;
    }
    td.velocity_m_s = td.state.relative_velocity_m_s;
    td.vertical_velocity_m_s =
        -td.state.relative_velocity_m_s * std::sin(td.state.flight_path_angle_rad);
    td.impact_energy_j = 0.5 * m_s.vehicle.mass_kg * td.velocity_m_s * td.velocity_m_s;
    const double area =
        td.state.drag_coefficient * m_s.vehicle.reference_area_m2 + td.state.parachute_drag_area_m2;
    const double g = m_dyn.gravity_magnitude({m_final_y[0], m_final_y[1], m_final_y[2]});
    if (td.state.density_kg_m3 > 0.0 && area > 0.0) {
      td.terminal_velocity_m_s =
          std::sqrt(2.0 * m_s.vehicle.mass_kg * g / (td.state.density_kg_m3 * area));
    }
    if (const auto d = m_s.landing.stopping_distance_m) {
      td.load_g = td.velocity_m_s * td.velocity_m_s /
                      (2.0 * m_s.planet.constants.standard_gravity_m_s2 * *d) +
                  1.0;
    }
    m_res.touchdown = td;
  }
  m_res.entry_max_load = m_max_load_before_deploy ? *m_max_load_before_deploy : m_res.max_load;
  if (!m_s.requirements.max_load_g)
    return;
  load_requirement_check check;
  check.limit_g = *m_s.requirements.max_load_g;
  check.entry_g = m_res.entry_max_load.load_g;
  check.entry_ok = check.entry_g <= check.limit_g;
  for (const parachute_event& p : m_res.parachutes)
    check.opening_g = std::max(check.opening_g.value_or(0.0), p.peak_opening_load_g);
  if (check.opening_g)
    check.opening_ok = *check.opening_g <= check.limit_g;
  if (m_res.touchdown && m_res.touchdown->load_g) {
    check.touchdown_g = m_res.touchdown->load_g;
    check.touchdown_ok = *check.touchdown_g <= check.limit_g;
  }
  m_res.requirement = check;
}

// A run from run_options::start: its time and state replace the entry point's (whose great
// circle still defines downrange and crossrange).
void engine::apply_start() {
  if (!m_opt.start)
    return;
  m_t0 = m_opt.start->time_s;
  m_y0 = m_opt.start->state;
}

// A guided run (and not a predictor's, which flies the bank it is given): the controller, the bank
// flown from the initial bank, and the first cycle's command.
void engine::start_guidance() {
  if (m_opt.bank || m_s.guidance.mode != guidance_mode::predictor_corrector)
    return;
  m_guide = std::make_unique<guidance::controller>(m_s, m_t0, m_y0);
  m_flown = bank_law::schedule(m_t0, m_s.guidance.initial_bank_rad);
  m_dyn.set_bank(&m_flown);
  m_guiding = true;
  guidance_result g;
  g.load_limit_g = m_guide->load_limit_g();
  const vec3 target = m_guide->target();
  const guidance_settings& gs = m_s.guidance;
  if (gs.target_latitude_rad && gs.target_longitude_rad) {
    // As given (the unit vector turned back would move it off the ellipsoid's surface: 2e-5 deg
    // for Apollo 10's -15.07 deg), the longitude within +-180 deg as every other one printed.
    g.target_latitude_rad = *gs.target_latitude_rad;
    g.target_longitude_rad = std::remainder(*gs.target_longitude_rad, 2.0 * std::numbers::pi);
  } else if (m_dyn.geodetic()) {
    // A target along the track: the point of the ellipsoid's surface in that direction.
    const ellipsoid& e = m_dyn.shape();
    const double a = e.equatorial_radius_m, b = a * (1.0 - e.flattening);
    const double r = 1.0 / std::sqrt((target.x * target.x + target.y * target.y) / (a * a) +
                                     target.z * target.z / (b * b));
    const geodetic_point p = cartesian_to_geodetic(target * r, e);
    g.target_latitude_rad = p.latitude_rad;
    g.target_longitude_rad = p.longitude_rad;
  } else {
    g.target_latitude_rad = std::asin(std::clamp(target.z, -1.0, 1.0));
    g.target_longitude_rad = std::atan2(target.y, target.x);
  }
  m_res.guidance = g;
  guidance_cycle(m_t0, m_y0);
}

// One cycle: the command from the state, and the roll toward it from the bank and rate flown now.
void engine::guidance_cycle(double t, const entry_state& y) {
  const std::size_t reversals = m_guide->reversals();
  const double bank = m_flown.piece_at(t).bank_at(t);
  m_guide->sense(t, y, m_dyn.evaluate(t, y).aero_acceleration_m_s2);
  const double command = m_guide->command(t, y, m_dyn.peaks(t, y).load_g, bank, m_flown.rate_at(t));
  m_commands.emplace_back(t, command);
  m_flown.replan(t,
                 plan_roll(t, bank, m_flown.rate_at(t), command, m_s.guidance.bank_rate_limit_rad_s,
                           m_s.guidance.bank_acceleration_limit_rad_s2));
  if (m_guide->reversals() > reversals)
    record("bank_reversal", t, y);
}

// The first cycle after t (cycles at t0 + k cycle, k = 1, 2, ...), while guidance runs.
double engine::next_cycle_after(double t) const {
  if (!m_guiding)
    return std::numeric_limits<double>::infinity();
  const double cycle = m_s.guidance.cycle_s;
  double k = std::floor((t - m_t0) / cycle) + 1.0;
  // (Rounding: the cycle at t itself is behind.)
  while (m_t0 + k * cycle <= t)
    k += 1.0;
  return m_t0 + k * cycle;
}

// Where the next step must end: the next cycle, or the next knot of the roll flown (where the
// bank's acceleration jumps), whichever comes first.
double engine::next_guidance_break(double t) const {
  return std::min(next_cycle_after(t), m_dyn.bank()->next_knot_after(t));
}

// At a break the step ended at: a cycle's command, and the integrator restarted on the new roll
// (or on the next piece of the roll, at a knot).
void engine::guidance_break(double t, const entry_state& y, rk& stepper, rk& previous) {
  const double cycle = m_s.guidance.cycle_s;
  const double k = std::round((t - m_t0) / cycle);
  if (m_guiding && k >= 1.0 && m_t0 + k * cycle == t)
    guidance_cycle(t, y);
  // The load and heat flux are continuous here: the peak window goes on, and a search across the
  // break needs the step before it (its dense output reads the bank schedule, which keeps the
  // pieces flown).
  if (m_window.rising())
    previous.assign_last_step(stepper);
  stepper.reset(rhs_from(y), t, y);
}

terminal_state engine::terminal_at(double t, const entry_state& y) {
  const guidance::fixed_state f = guidance::fixed_of(y, m_dyn.rotation_rate(), t);
  return {.state = sample(t, y), .fixed_position_m = f.position, .fixed_velocity_m_s = f.velocity};
}

// The terminal condition reached at (t, y): the predictor's answer, and a guided run's miss.
void engine::reach_terminal(double t, const entry_state& y) {
  record("guidance_end", t, y);
  const terminal_state end = terminal_at(t, y);
  m_res.terminal = end;
  if (!m_guiding)
    return;
  m_guiding = false;
  guidance_result& g = *m_res.guidance;
  g.end = end;
  const guidance::miss_parts miss = guidance::miss_about(
      m_guide->start_position(), m_guide->target(), end.fixed_position_m, m_dyn.radius());
  g.miss_m = miss.distance_m;
  g.downrange_error_m = miss.downrange_m;
  g.crossrange_error_m = miss.crossrange_m;
  g.max_load_g = max_load_g();
}

void engine::finish_guidance() {
  if (!m_guide)
    return;
  guidance_result& g = *m_res.guidance;
  if (!g.end)
    g.max_load_g = m_res.max_load.load_g;  // guidance never ended: the whole flight was guided
  g.cycles = m_guide->cycles();
  g.bank_reversals = m_guide->reversals();
  g.predictor_runs = m_guide->predictor_runs();
  if (g.load_limit_g)
    g.load_limit_held = g.max_load_g <= *g.load_limit_g;
}

// A lean run's peak load: the largest step-end value, or where the last three step ends bracket
// a maximum, the vertex of the parabola through them (the load is smooth over a few steps). Of
// the current pass through the atmosphere only (until the first exit): a skip's next entry is
// guided when it comes.
void engine::lean_peak(double t, double load_g) {
  if (m_lean_exited)
    return;
  if (m_lean_count == 3) {
    for (int k = 0; k < 2; ++k)
      m_lean_t[k] = m_lean_t[k + 1], m_lean_load[k] = m_lean_load[k + 1];
    m_lean_count = 2;
  }
  m_lean_t[m_lean_count] = t, m_lean_load[m_lean_count] = load_g;
  ++m_lean_count;
  double best = load_g, best_t = t;
  if (m_lean_count == 3 && m_lean_load[1] > m_lean_load[0] && m_lean_load[1] >= m_lean_load[2]) {
    // Through (t0, l0), (t1, l1), (t2, l2): the vertex by divided differences.
    const double t0 = m_lean_t[0], t1 = m_lean_t[1], t2 = m_lean_t[2];
    const double d01 = (m_lean_load[1] - m_lean_load[0]) / (t1 - t0);
    const double d12 = (m_lean_load[2] - m_lean_load[1]) / (t2 - t1);
    const double a = (d12 - d01) / (t2 - t0);
    if (a < 0.0) {
      const double vertex = 0.5 * (t0 + t1) - d01 / (2.0 * a);
      const double value = m_lean_load[1] + d01 * (vertex - t1) + a * (vertex - t0) * (vertex - t1);
      if (vertex > t0 && vertex < t2 && value > best)
        best = value, best_t = vertex;
    }
  }
  if (best > m_res.max_load.load_g) {
    m_res.max_load.load_g = best;
    m_res.max_load.time_s = best_t;
  }
}

// A lifting vehicle whose bank pulls it down (beyond 90 deg) is turned toward a vertical flight
// path from either side of it: the lift is in the vertical plane through the velocity, which
// turns over as the path passes the vertical, so the path is held there while the integrator
// takes steps of microseconds across the turn-over (a capsule flown lift-down took 10^6 steps in
// 0.1 s at 12.6 km, then failed on max_steps). Such a run ends at the 100th step in a row that is
// both tiny (under 1e-6 of the time) and within 1e-6 rad of the vertical, Earth-relative: a step
// of a smooth flight is never that short for long, nor a path that close to vertical.
bool engine::held_vertical(const rk& stepper) {
  const double t = stepper.t();
  if (!(std::abs(stepper.last_step_size()) < 1e-6 * std::max(1.0, std::abs(t)))) {
    m_vertical_steps = 0;
    return false;
  }
  const entry_state& y = stepper.y();
  const vec3 r{y[0], y[1], y[2]};
  const vec3 v = vec3{y[3], y[4], y[5]} - cross(m_dyn.omega(), r);
  const double speed = norm(v);
  const vec3 up = r * (1.0 / norm(r));
  const double horizontal = norm(v - up * dot(up, v));
  if (!(speed > 0.0 && horizontal < 1e-6 * speed)) {
    m_vertical_steps = 0;
    return false;
  }
  return ++m_vertical_steps >= 100;
}

trajectory_result engine::run() {
  set_initial_state();
  apply_start();
  start_guidance();
  build_events();
  m_res.method = to_string(m_s.integrator.method);
  m_res.altitude = m_s.planet.altitude;
  m_res.entry = sample(m_t0, m_y0);
  m_res.max_load = m_res.entry;
  m_res.max_heat_flux = m_res.entry;
  m_res.events.push_back({m_s.burn ? "burn" : "entry", m_res.entry});
  push_sample(m_res.entry);
  m_next_sample_time = m_t0 + m_s.output.step_s;

  const ode::rk_method method = m_s.integrator.method == integration_method::dop853
                                    ? ode::rk_method::dop853
                                    : ode::rk_method::dopri5;
  // DOP853's dense output costs three more evaluations a step: computed only when a step needs
  // it (a crossing, a peak, a written sample).
  rk stepper(method,
             {.relative = m_s.integrator.relative_tolerance,
              .absolute = m_s.integrator.absolute_tolerance},
             m_opt.record_samples ? ode::dense_policy::every_step : ode::dense_policy::on_request);
  // The starting step measures the position's and the velocity's coordinates against their
  // vectors' magnitudes (a coordinate at 0 on an axis has no smaller scale of its own) and leaves
  // out the heat load, a quadrature from 0 that does not act on the motion: docs/integrators.md,
  // "The starting step".
  const double r0 = std::hypot(m_y0[0], m_y0[1], m_y0[2]);
  const double v0 = std::hypot(m_y0[3], m_y0[4], m_y0[5]);
  stepper.set_start_magnitudes({r0, r0, r0, v0, v0, v0, std::numeric_limits<double>::infinity()});
  stepper.start(rhs_from(m_y0), m_t0, m_y0);
  rk previous = stepper;
  const double t_max = m_s.stop.time_s;
  const auto count = [&] {
    m_res.steps = stepper.accepted_steps();
    m_res.rejected_steps = stepper.rejected_steps();
    m_res.function_evaluations = stepper.evaluations();
  };
  // After a kink or a jump (a breakpoint, the end of a coast) the integrator starts afresh from
  // the located state, keeping its step size.
  const auto restart = [&](double t, const entry_state& y) { stepper.reset(rhs_from(y), t, y); };
  // The step that crosses a breakpoint straddles the kink or jump, so its error estimate
  // measures the jump, not the smooth solution, and the step size it proposes is a sliver (a
  // 0.55% density jump of the thesis model gave 1e-6 s where 6 s was being taken): after a
  // breakpoint the step size proposed before that step is taken again. Starting from the sliver
  // cost about 8 steps per breakpoint to grow back by the controller's factor 10 a step. When the
  // sliver was rejected and the breakpoint approached again in shorter steps, the step size
  // before the first approach is the one to restore: the ones after it are the approach's own.
  double proposed_before_step = 0.0;
  double proposed_before_approach = 0.0;          // since the last restart
  double altitude_before = m_dyn.altitude(m_y0);  // at the end of the step before
  std::vector<std::size_t> unhandled;  // altitude events crossed in a step cut short before them

  while (true) {
    count();
    // The rows no later step can precede (the peak window's first point at the earliest).
    flush_rows(
        std::min(m_window.count > 0 ? m_window.t[0] : stepper.t_previous(), stepper.t_previous()));
    if (m_res.steps >= m_s.integrator.max_steps) {
      finish(outcome::step_failure,
             std::to_string(m_res.steps) + " steps taken without ending ([integrator] max_steps)",
             stepper.t(), stepper.y());
      break;
    }
    if (stepper.t() > stepper.t_previous() && m_window.rising())
      previous.assign_last_step(stepper);  // the last real step, when a peak search may need it
    proposed_before_step = stepper.next_step_size();
    const double altitude0 = m_dyn.altitude(stepper.y());
    const step_plan plan = step_limit(stepper, t_max, altitude0);
    if (plan.approach && proposed_before_approach == 0.0)
      proposed_before_approach = proposed_before_step;
    // One visit a step: the step is compiled with the right-hand side inlined in its stages.
    const ode::step_status status =
        std::visit([&](const auto& f) { return stepper.step(f, plan.t_limit); },
                   step_function_from(stepper.y(), altitude0));
    if (status != ode::step_status::accepted) {
      const std::string why = status == ode::step_status::non_finite
                                  ? non_finite_cause(stepper.t(), stepper.y())
                                  : "the step size fell below what the time can resolve";
      count();
      finish(outcome::step_failure,
             why + " at t = " + number_text(stepper.t()) + " s, " +
                 format_m(m_dyn.altitude(stepper.y())) + " altitude",
             stepper.t(), stepper.y());
      break;
    }
    const double t0 = stepper.t_previous(), t1 = stepper.t();
    const entry_state y1 = stepper.y();
    if (held_vertical(stepper)) {
      count();
      finish(outcome::step_failure,
             "the flight path turned vertical and the lift keeps turning it back (the bank is "
             "measured from the vertical plane, which a vertical path does not have: lift down, "
             "a bank beyond 90 deg, pulls it into the vertical from every side) at t = " +
                 number_text(t1) + " s, " + format_m(m_dyn.altitude(y1)) + " altitude",
             t1, y1);
      break;
    }

    // Crossings in this step, in time order.
    std::vector<located> found;
    const double altitude1 = m_dyn.altitude(y1);
    const auto examine = [&](std::size_t i) {
      auto& e = m_events[i];
      const double g1 =
          e.quantity == event_quantity::altitude ? altitude1 - e.level : event_value(e, t1, y1);
      const int s1 = g1 > 0.0 ? 1 : (g1 < 0.0 ? -1 : e.sign);
      if (s1 == e.sign)
        return;
      const bool wanted = e.direction == ode::crossing_direction::any ||
                          (e.direction == ode::crossing_direction::increasing && s1 > 0) ||
                          (e.direction == ode::crossing_direction::decreasing && s1 < 0);
      if (!wanted) {
        e.sign = s1;
        return;
      }
      if (!stepper.prepare_dense(rhs_from(stepper.y_previous())))
        return;  // cannot happen after an accepted step
      const auto g = [&](double t) { return event_value(e, t, stepper.dense(t)); };
      const double g0 = g(t0);
      const double t_root =
          ode::locate_root(g, t0, g0, t1, g1, 1e-10 * std::max(1.0, std::abs(t1))).value_or(t1);
      found.push_back({t_root, i, s1});
    };
    // Only the altitude events that can have changed sides are looked at (the run's results are
    // those of looking at all of them, for every example, bit for bit). An altitude event's
    // recorded side is the one at this step's start or at the end of the step before (a step cut
    // short by a restart leaves the events it did not reach on the side of its end), so only the
    // levels between these altitudes and this step's end can have changed, and the crossings
    // found in the step before but not handled (the step was cut short at an earlier one).
    const auto [low, high] = std::minmax({altitude0, altitude_before, altitude1});
    for (std::size_t i : altitude_events_in(low, high))
      examine(i);
    for (std::size_t i : unhandled) {
      if (m_events[i].level < low || m_events[i].level > high)
        examine(i);
    }
    unhandled.clear();
    for (std::size_t i : m_other_events)
      examine(i);
    altitude_before = altitude1;
    std::sort(found.begin(), found.end(), [](const located& a, const located& b) {
      return a.t < b.t || (a.t == b.t && a.index < b.index);
    });

    double t_kept = t1;  // how far this step stands
    bool ended = false, restarted = false;
    std::size_t handled = 0;
    for (; handled < found.size(); ++handled) {
      const located& hit = found[handled];
      auto& e = m_events[hit.index];
      const entry_state y_hit = stepper.dense(hit.t);
      e.sign = hit.new_sign;
      if (e.role == event_role::report) {
        record(e.name, hit.t, y_hit);
        continue;
      }
      if (e.role == event_role::entry_interface) {
        if (!m_res.interface_time_s) {
          record(e.name, hit.t, y_hit);
          m_res.entry = m_res.events.back().state;
          m_res.interface_time_s = hit.t;
          m_res.interface_radius_m =
              std::sqrt(y_hit[0] * y_hit[0] + y_hit[1] * y_hit[1] + y_hit[2] * y_hit[2]);
        }
        continue;
      }
      if (e.role == event_role::guidance_end && !m_opt.end_at) {
        // (Guidance ends; the bank flown goes on as planned: nothing to restart at.)
        if (m_guiding)
          reach_terminal(hit.t, y_hit);
        continue;
      }
      if (e.role == event_role::deploy && !deploy_due(e))
        continue;
      t_kept = hit.t;
      if (e.role == event_role::breakpoint)
        close_peaks_before_jump(t_kept, previous, stepper);
      else
        track_peaks(previous, stepper, t_kept, y_hit);
      emit_regular_samples(t0, t_kept, stepper);
      track_opening_loads(t0, t_kept, stepper);
      if (e.role == event_role::deploy || e.role == event_role::inflated) {
        // deploy() may add events: `e` is not used after it.
        const std::size_t canopy = e.canopy;
        if (e.role == event_role::deploy) {
          deploy(canopy, hit.t, y_hit);
        } else {
          record(e.name, hit.t, y_hit);
          for (parachute_event& p : m_res.parachutes) {
            if (p.name == m_s.parachutes[canopy].name)
              p.inflated = m_res.events.back().state;
          }
        }
        restart(hit.t, y_hit);
        restarted = true;
      } else if (e.role == event_role::terminal) {
        finish(e.ends_with, "", hit.t, y_hit);
        ended = true;
      } else if (e.role == event_role::guidance_end) {
        reach_terminal(hit.t, y_hit);
        finish(outcome::stop_altitude, "", hit.t, y_hit);
        ended = true;
      } else if (e.role == event_role::breakpoint) {
        // A continued layer base was crossed by a step with a smooth right-hand side: its own
        // proposal holds (embedded_rk keeps the planned size when the step was cut short).
        stepper.reset(rhs_from(y_hit), hit.t, y_hit,
                      e.continued ? stepper.next_step_size()
                                  : std::max({stepper.next_step_size(), proposed_before_step,
                                              proposed_before_approach}));
        restart_peak_window(hit.t, y_hit, stepper, e.jump);
        previous.assign_last_step(stepper);  // (no step: the step before the jump is not searched)
        restarted = true;
      } else if (hit.new_sign < 0) {
        record("interface_entry", hit.t, y_hit);
        restart(hit.t, y_hit);
        restarted = true;
      } else {
        record("interface_exit", hit.t, y_hit);
        m_lean_exited = true;
        double t = hit.t;
        entry_state y = y_hit;
        if (m_s.events.coast && coast_to_next_entry(t, y) && t < t_max) {
          record("skip_out", hit.t, y_hit);
          record("coast_end", t, y);
          e.sign = -1;
          for (auto& other : m_events) {
            if (other.quantity == event_quantity::time)
              other.sign = t > other.level ? 1 : -1;
          }
          m_next_sample_time = std::max(m_next_sample_time, t);
          restart(t, y);
          restarted = true;
        } else {
          finish(outcome::skip_out,
                 m_s.events.coast ? "the vehicle left on an escape or a too long coast"
                                  : "left the atmosphere interface climbing",
                 hit.t, y_hit);
          ended = true;
        }
      }
      break;
    }
    // Crossings after the one the step was cut short at (at the same time, when two events share
    // a level) are looked at again by the next step, as are the events it reaches.
    for (std::size_t k = handled + 1; k < found.size(); ++k) {
      if (m_events[found[k].index].quantity == event_quantity::altitude)
        unhandled.push_back(found[k].index);
    }
    if (ended)
      break;
    if (restarted) {
      proposed_before_approach = 0.0;
      continue;
    }
    track_peaks(previous, stepper, t1, y1);
    emit_regular_samples(t0, t1, stepper);
    track_opening_loads(t0, t1, stepper);
    if (t1 >= t_max) {
      finish(outcome::max_time, "", t1, y1);
      break;
    }
    if (m_dyn.bank() && t1 == next_guidance_break(t0))
      guidance_break(t1, y1, stepper, previous);
  }
  count();
  settle_peaks(m_load_peaks);
  settle_peaks(m_heat_peaks);
  finish_touchdown_and_requirements();
  finish_guidance();
  flush_rows(std::numeric_limits<double>::infinity());
  std::stable_sort(
      m_res.samples.begin(), m_res.samples.end(),
      [](const trajectory_sample& a, const trajectory_sample& b) { return a.time_s < b.time_s; });
  std::stable_sort(m_res.events.begin(), m_res.events.end(),
                   [](const trajectory_event& a, const trajectory_event& b) {
                     return a.state.time_s < b.state.time_s;
                   });
  return m_res;
}

}  // namespace

const char* to_string(load_phase p) {
  switch (p) {
    case load_phase::entry:
      return "entry";
    case load_phase::opening:
      return "opening";
    case load_phase::descent:
      return "descent";
  }
  return "?";
}

phase_of_load max_load_phase(const trajectory_result& r) {
  if (r.parachutes.empty() || r.max_load.time_s < r.parachutes.front().deployed.time_s ||
      r.max_load.load_g <= r.entry_max_load.load_g)
    return {load_phase::entry, {}};
  // Over a canopy's inflation, from its deployment to its full drag area (the end, if never).
  const double t = r.max_load.time_s;
  for (const parachute_event& p : r.parachutes) {
    if (t >= p.deployed.time_s && (!p.inflated || t <= p.inflated->time_s))
      return {load_phase::opening, p.name};
  }
  return {load_phase::descent, {}};
}

trajectory_result run_trajectory(const scenario& s, const run_options& options) {
  if (s.integrator.method == integration_method::taylor_density) {
    return run_taylor_density(s, options);
  }
  engine e(s, options);
  return e.run();
}

std::array<double, 7> entry_state_of(const scenario& s) {
  engine e(s, {});
  return e.start_state();
}

}  // namespace reentry
