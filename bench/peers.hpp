#pragma once
// The cases, the direct physics, the Odeint runs with the engine's events, the reference and the
// right-hand-side walks shared by bench_peers (Google Benchmark: times) and peers_count (one
// case run N times, for instruction counts with valgrind --tool=callgrind). What is measured and
// how: bench_peers.cpp and docs/performance.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "core/atmosphere/density_factor.hpp"
#include "core/atmosphere/exponential_atmosphere.hpp"
#include "core/atmosphere/table_atmosphere.hpp"
#include "core/atmosphere/thesis_atmosphere.hpp"
#include "core/atmosphere/us1976.hpp"
#include "core/entry/dynamics.hpp"
#include "core/entry/frames.hpp"
#include "core/entry/trajectory.hpp"
#include "core/ode/embedded_rk.hpp"
#include "core/ode/event_locator.hpp"
#include "io/scenario_file.hpp"

// Odeint's steppers copy default-constructed (uninitialized) std::array members in their copy
// constructors, which GCC 12 reports where they are inlined: Boost's code, not this file's.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/numeric/odeint.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

namespace peers {

namespace odeint = boost::numeric::odeint;
using reentry::entry_state;

// ---------------------------------------------------------------------------------------------
// The case.

inline constexpr double k_stop_altitude_m = 10e3;

inline reentry::scenario refsim_case(const std::string& method, double rtol,
                                     const std::string& model = "exponential") {
  char r[32], a[32];
  std::snprintf(r, sizeof r, "%.17g", rtol);
  std::snprintf(a, sizeof a, "%.17g", rtol * 1e-3);
  return reentry::io::read_scenario(
      std::string(REENTRY_SOURCE_DIR) + "/examples/ballistic-capsule.toml",
      {{"planet.rotation", "false"},
       {"atmosphere.model", model},
       {"stop.altitude", "10 km"},
       {"integrator.method", method},
       {"integrator.relative_tolerance", r},
       {"integrator.absolute_tolerance", a}});
}

// The engine's entry state for the case (entry altitude, speed, angle and heading to Cartesian),
// as the engine starts: its first sample's position and velocity.
inline entry_state initial_state(const reentry::scenario& s) {
  // The conversion engine::set_initial_state makes (core/entry/frames).
  reentry::vec3 r, v;
  const double radius = s.planet.constants.radius_m;
  reentry::to_cartesian({reentry::norm(reentry::entry_position_m(s)) - radius,
                         *s.entry.velocity_m_s, s.entry.flight_path_angle_rad, s.entry.heading_rad,
                         s.entry.latitude_rad, s.entry.longitude_rad},
                        radius, r, v);
  return {r.x, r.y, r.z, v.x, v.y, v.z, 0.0};
}

// What is compared between methods, and against the reference.
struct outcome_values {
  double end_time_s = 0.0;
  double end_speed_m_s = 0.0;  // inertial (no rotation: also the air-relative speed)
  double heat_load_j_m2 = 0.0;
  double max_load_g = 0.0;
  double max_heat_flux_w_m2 = 0.0;
  std::size_t steps = 0, rejected = 0, evaluations = 0;
};

inline outcome_values from_engine(const reentry::trajectory_result& r) {
  return {.end_time_s = r.final_state.time_s,
          .end_speed_m_s = r.final_state.velocity_m_s,
          .heat_load_j_m2 = r.final_state.heat_load_j_m2,
          .max_load_g = r.max_load.load_g,
          .max_heat_flux_w_m2 = r.max_heat_flux.heat_flux_w_m2,
          .steps = r.steps,
          .rejected = r.rejected_steps,
          .evaluations = r.function_evaluations};
}

// ---------------------------------------------------------------------------------------------
// The physics written directly: what a hand-written simulation of this case computes, with the
// engine's operations in the engine's order (entry_dynamics::air_forces_at and gravity, for
// inverse-square gravity, constant CD, no lift, no rotation), so both integrate the same
// function to the bit.

struct exponential_density {
  double surface_density_kg_m3, scale_height_m;
  double operator()(double altitude_m) const {
    return surface_density_kg_m3 * std::exp(std::min(-altitude_m / scale_height_m, 700.0));
  }
};

template <class Density>
struct direct_ballistic {
  Density density;
  double mu, radius, area_over_mass, drag_coefficient, heating_factor;

  // Odeint's system signature.
  void operator()(const entry_state& y, entry_state& dydt, double /*t*/) const {
    evaluate(y.data(), dydt.data());
  }
  // The same on 7 components anywhere (steps_lanes: a lane of a longer state).
  void evaluate(const double* y, double* dydt) const {
    const double r2 = y[0] * y[0] + y[1] * y[1] + y[2] * y[2];
    const double rn = std::sqrt(r2);
    const double rho = density(rn - radius);
    const double v = std::sqrt(y[3] * y[3] + y[4] * y[4] + y[5] * y[5]);
    const double gravity = -mu / (r2 * rn);
    const double qs_m = 0.5 * rho * v * v * area_over_mass;
    const double inv_v = 1.0 / v;
    const double drag = -qs_m * drag_coefficient;
    dydt[0] = y[3];
    dydt[1] = y[4];
    dydt[2] = y[5];
    dydt[3] = y[0] * gravity + y[3] * inv_v * drag;
    dydt[4] = y[1] * gravity + y[4] * inv_v * drag;
    dydt[5] = y[2] * gravity + y[5] * inv_v * drag;
    dydt[6] = heating_factor * std::sqrt(rho) * v * v * v;
  }
  // Sensed load from the derivative (entry_dynamics::peaks_from_derivative).
  [[nodiscard]] double load_g(const entry_state& y, const entry_state& dydt, double g0) const {
    const double r2 = y[0] * y[0] + y[1] * y[1] + y[2] * y[2];
    const double factor = -mu / (r2 * std::sqrt(r2));
    const double ax = dydt[3] - y[0] * factor, ay = dydt[4] - y[1] * factor,
                 az = dydt[5] - y[2] * factor;
    return std::sqrt(ax * ax + ay * ay + az * az) / g0;
  }
  [[nodiscard]] double altitude(const entry_state& y) const {
    return std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]) - radius;
  }
};

inline direct_ballistic<exponential_density> direct_exponential(const reentry::scenario& s) {
  const reentry::atmosphere_ptr model = reentry::make_atmosphere(s.atmosphere);
  const auto& air = dynamic_cast<const reentry::exponential_atmosphere&>(*model);
  return {
      .density = {air.surface_density_kg_m3(), air.scale_height_m()},
      .mu = s.planet.constants.gravitational_parameter_m3_s2,
      .radius = s.planet.constants.radius_m,
      .area_over_mass = s.vehicle.reference_area_m2 / s.vehicle.mass_kg,
      .drag_coefficient = reentry::make_aero_model(s.aero).constant_coefficients().drag_coefficient,
      .heating_factor = reentry::sutton_graves_k_air / std::sqrt(*s.vehicle.nose_radius_m)};
}

// ---------------------------------------------------------------------------------------------
// Odeint with the engine's events.

// Counts the right-hand sides an integrator calls. (The loads and heat fluxes the events look at
// call the physics directly, uncounted, as the engine's evaluations do not count its peak
// searches' entry_dynamics::peaks(); RKF78's exact steps for its events are the integrator's and
// count.)
template <class F>
struct counted {
  const F* f;
  std::size_t* count;
  void operator()(const entry_state& y, entry_state& dydt, double t) const {
    ++*count;
    (*f)(y, dydt, t);
  }
};

// The peak window of the engine (trajectory.cpp, add_to_peak_window): the last three step ends'
// load and heat flux; a middle value above both neighbours brackets a maximum, found by Brent's
// method over the two steps. Peaks below the engine's floors are searched only if they may beat
// the running maximum, as there.
struct peak_tracker {
  double t[3] = {0, 0, 0}, load[3] = {0, 0, 0}, heat[3] = {0, 0, 0};
  int count = 0;
  double max_load = 0.0, max_heat = 0.0;
  [[nodiscard]] bool rising() const {
    return count >= 2 && (load[count - 1] > load[count - 2] || heat[count - 1] > heat[count - 2]);
  }
  // search(load?, a, b) -> maximum value found on [a, b].
  template <class Search>
  void add(double t_end, double load_end, double heat_end, Search&& search) {
    if (count == 3) {
      for (int k = 0; k < 2; ++k)
        t[k] = t[k + 1], load[k] = load[k + 1], heat[k] = heat[k + 1];
      count = 2;
    }
    t[count] = t_end, load[count] = load_end, heat[count] = heat_end;
    ++count;
    max_load = std::max(max_load, load_end);
    max_heat = std::max(max_heat, heat_end);
    if (count < 3)
      return;
    const auto worth = [](double middle, double floor, double best) {
      return middle >= floor || 1.5 * middle > best;
    };
    if (load[1] > load[0] && load[1] >= load[2] && worth(load[1], 0.01, max_load))
      max_load = std::max(max_load, search(true, t[0], t[2]));
    if (heat[1] > heat[0] && heat[1] >= heat[2] && worth(heat[1], 1e3, max_heat))
      max_heat = std::max(max_heat, search(false, t[0], t[2]));
  }
};

// Dormand-Prince 5(4) with its dense output (Odeint's runge_kutta_dopri5::calc_state, CONTD5 of
// Hairer's dopri5.f), driven as Odeint's dense_output_runge_kutta drives it, written out so the
// derivative at each step end is at hand for the loads (as the engine has it).
template <class Physics>
outcome_values odeint_dopri5(const Physics& physics, const entry_state& y0, double rtol,
                             double g0) {
  using stepper_type = odeint::runge_kutta_dopri5<entry_state>;
  using controlled_type = odeint::controlled_runge_kutta<stepper_type>;
  outcome_values out;
  std::size_t evaluations = 0;
  const counted<Physics> f{&physics, &evaluations};
  // One step and its ends: the stepper holds the stages calc_state needs.
  struct step {
    controlled_type stepper;
    entry_state x0, dxdt0, x1, dxdt1;
    double t0 = 0.0, t1 = 0.0;
    entry_state at(double t) const {
      entry_state x;
      stepper.stepper().calc_state(t, x, x0, dxdt0, t0, x1, dxdt1, t1);
      return x;
    }
  };
  step now{odeint::make_controlled(rtol * 1e-3, rtol, stepper_type()), y0, {}, y0, {}, 0.0, 0.0};
  f(now.x1, now.dxdt1, 0.0);
  step before = now;
  double dt = 1.0;  // the first trial step [s]
  peak_tracker peaks;
  const auto state_at = [&](double t) {
    return t < now.t0 && before.t1 > before.t0 ? before.at(std::max(t, before.t0))
                                               : now.at(std::min(std::max(t, now.t0), now.t1));
  };
  const auto search = [&](bool load, double a, double b) {
    const auto value = [&](double t) {
      const entry_state y = state_at(t);
      entry_state dydt;
      physics(y, dydt, t);
      return load ? physics.load_g(y, dydt, g0) : dydt[6];
    };
    const double start = before.t1 > before.t0 && before.t0 <= a ? a : std::max(a, now.t0);
    return reentry::ode::locate_maximum(value, start, b, 1e-7 * std::max(1.0, b)).second;
  };
  peaks.add(0.0, physics.load_g(now.x1, now.dxdt1, g0), now.dxdt1[6], search);
  double altitude_before = physics.altitude(y0) - k_stop_altitude_m;
  while (true) {
    if (now.t1 > now.t0 && peaks.rising())
      before = now;
    now.x0 = now.x1, now.dxdt0 = now.dxdt1, now.t0 = now.t1;
    double t = now.t0;
    while (now.stepper.try_step(f, now.x0, now.dxdt0, t, now.x1, now.dxdt1, dt) == odeint::fail) {
      ++out.rejected;
    }
    now.t1 = t;
    ++out.steps;
    const double g1 = physics.altitude(now.x1) - k_stop_altitude_m;
    if (g1 <= 0.0) {
      const auto g = [&](double time) {
        return physics.altitude(now.at(time)) - k_stop_altitude_m;
      };
      const double t_end = reentry::ode::locate_root(g, now.t0, altitude_before, now.t1, g1,
                                                     1e-10 * std::max(1.0, now.t1))
                               .value_or(now.t1);
      const entry_state y_end = now.at(t_end);
      entry_state dydt_end;
      physics(y_end, dydt_end, t_end);
      peaks.add(t_end, physics.load_g(y_end, dydt_end, g0), dydt_end[6], search);
      out.end_time_s = t_end;
      out.end_speed_m_s =
          std::sqrt(y_end[3] * y_end[3] + y_end[4] * y_end[4] + y_end[5] * y_end[5]);
      out.heat_load_j_m2 = y_end[6];
      break;
    }
    altitude_before = g1;
    peaks.add(now.t1, physics.load_g(now.x1, now.dxdt1, g0), now.dxdt1[6], search);
  }
  out.max_load_g = peaks.max_load;
  out.max_heat_flux_w_m2 = peaks.max_heat;
  out.evaluations = evaluations;
  return out;
}

// Runge-Kutta-Fehlberg 7(8) (Odeint's runge_kutta_fehlberg78): no dense output, so a state
// inside a step is an exact step of the same method from the step's start.
template <class Physics>
outcome_values odeint_rk78(const Physics& physics, const entry_state& y0, double rtol, double g0) {
  using stepper_type = odeint::runge_kutta_fehlberg78<entry_state>;
  outcome_values out;
  std::size_t evaluations = 0;
  const counted<Physics> f{&physics, &evaluations};
  auto controlled = odeint::make_controlled(rtol * 1e-3, rtol, stepper_type());
  stepper_type exact;
  struct step {
    entry_state x0, dxdt0, x1, dxdt1;
    double t0 = 0.0, t1 = 0.0;
  };
  step now{y0, {}, y0, {}, 0.0, 0.0};
  f(now.x1, now.dxdt1, 0.0);
  step before = now;
  const auto at = [&](const step& s, double t) {
    if (t <= s.t0)
      return s.x0;
    if (t >= s.t1)
      return s.x1;
    entry_state x;
    exact.do_step(f, s.x0, s.dxdt0, s.t0, x, t - s.t0);
    return x;
  };
  const auto state_at = [&](double t) {
    return t < now.t0 && before.t1 > before.t0 ? at(before, t) : at(now, t);
  };
  const auto search = [&](bool load, double a, double b) {
    const auto value = [&](double t) {
      const entry_state y = state_at(t);
      entry_state dydt;
      physics(y, dydt, t);
      return load ? physics.load_g(y, dydt, g0) : dydt[6];
    };
    const double start = before.t1 > before.t0 && before.t0 <= a ? a : std::max(a, now.t0);
    return reentry::ode::locate_maximum(value, start, b, 1e-7 * std::max(1.0, b)).second;
  };
  double dt = 1.0;
  peak_tracker peaks;
  peaks.add(0.0, physics.load_g(now.x1, now.dxdt1, g0), now.dxdt1[6], search);
  double altitude_before = physics.altitude(y0) - k_stop_altitude_m;
  while (true) {
    if (now.t1 > now.t0 && peaks.rising())
      before = now;
    now.x0 = now.x1, now.dxdt0 = now.dxdt1, now.t0 = now.t1;
    double t = now.t0;
    while (controlled.try_step(f, now.x0, now.dxdt0, t, now.x1, dt) == odeint::fail)
      ++out.rejected;
    now.t1 = t;
    f(now.x1, now.dxdt1, now.t1);
    ++out.steps;
    const double g1 = physics.altitude(now.x1) - k_stop_altitude_m;
    if (g1 <= 0.0) {
      const auto g = [&](double time) {
        return physics.altitude(at(now, time)) - k_stop_altitude_m;
      };
      const double t_end = reentry::ode::locate_root(g, now.t0, altitude_before, now.t1, g1,
                                                     1e-10 * std::max(1.0, now.t1))
                               .value_or(now.t1);
      const entry_state y_end = at(now, t_end);
      entry_state dydt_end;
      physics(y_end, dydt_end, t_end);
      peaks.add(t_end, physics.load_g(y_end, dydt_end, g0), dydt_end[6], search);
      out.end_time_s = t_end;
      out.end_speed_m_s =
          std::sqrt(y_end[3] * y_end[3] + y_end[4] * y_end[4] + y_end[5] * y_end[5]);
      out.heat_load_j_m2 = y_end[6];
      break;
    }
    altitude_before = g1;
    peaks.add(now.t1, physics.load_g(now.x1, now.dxdt1, g0), now.dxdt1[6], search);
  }
  out.max_load_g = peaks.max_load;
  out.max_heat_flux_w_m2 = peaks.max_heat;
  out.evaluations = evaluations;
  return out;
}

// ---------------------------------------------------------------------------------------------
// The reference: Odeint's RKF78 at rtol 1e-13 (atol 1e-16), its steps kept, with the events
// located to rounding (the runs' own event tolerances, 1e-10 of the time for the end, would
// otherwise be the reference's error too). A method's error is measured at its own end time:
// its speed and heat load there against the reference's at that time, and its peak load and
// peak heat flux against the reference's: what its integration got wrong, whatever its event
// tolerance. The end time's own difference is reported apart (time_error).

class reference_solution {
 public:
  reference_solution() {
    const auto s = refsim_case("dop853", 1e-13);
    m_physics = direct_exponential(s);
    g0 = s.planet.constants.standard_gravity_m_s2;
    auto controlled = odeint::make_controlled(1e-16, 1e-13, stepper_type());
    entry_state x = initial_state(s), dxdt;
    double t = 0.0, dt = 1.0;
    m_physics(x, dxdt, t);
    // On to 9 km, so that any method's end at 10 km is inside the steps kept.
    while (m_physics.altitude(x) > 9e3) {
      const step from{t, x, dxdt};
      while (controlled.try_step(m_physics, x, dxdt, t, dt) == odeint::fail) {
      }
      m_physics(x, dxdt, t);
      m_steps.push_back(from);
      m_ends.push_back(t);
    }
    // The end: the first step end below 10 km, its root to rounding.
    std::size_t k = 0;
    while (m_physics.altitude(at(m_ends[k])) > k_stop_altitude_m)
      ++k;
    const auto g = [&](double time) { return m_physics.altitude(at(time)) - k_stop_altitude_m; };
    const double t0 = m_steps[k].t0, t1 = m_ends[k];
    values.end_time_s = *reentry::ode::locate_root(g, t0, g(t0), t1, g(t1), 1e-15 * t1);
    // The peaks: bracketed by step ends, each located to rounding in time.
    const auto load = [&](double time) { return values_at(time).first; };
    const auto heat = [&](double time) { return values_at(time).second; };
    for (std::size_t i = 1; i + 1 < m_ends.size() && m_ends[i] < values.end_time_s; ++i) {
      const double a = m_ends[i - 1], b = m_ends[i], c = m_ends[i + 1];
      if (load(b) > load(a) && load(b) >= load(c))
        values.max_load_g =
            std::max(values.max_load_g, reentry::ode::locate_maximum(load, a, c, 1e-13 * c).second);
      if (heat(b) > heat(a) && heat(b) >= heat(c))
        values.max_heat_flux_w_m2 = std::max(
            values.max_heat_flux_w_m2, reentry::ode::locate_maximum(heat, a, c, 1e-13 * c).second);
    }
    const entry_state y_end = at(values.end_time_s);
    values.end_speed_m_s = speed(y_end);
    values.heat_load_j_m2 = y_end[6];
  }

  // The state at t: an exact step of the method from the start of the step that holds t.
  [[nodiscard]] entry_state at(double t) const {
    const std::size_t k = static_cast<std::size_t>(
        std::lower_bound(m_ends.begin(), m_ends.end(), t) - m_ends.begin());
    const step& from = m_steps[std::min(k, m_steps.size() - 1)];
    if (t == from.t0)
      return from.x0;
    entry_state x;
    stepper_type().do_step(m_physics, from.x0, from.dxdt0, from.t0, x, t - from.t0);
    return x;
  }

  static double speed(const entry_state& y) {
    return std::sqrt(y[3] * y[3] + y[4] * y[4] + y[5] * y[5]);
  }

  // The largest relative error of a run: speed and heat load at its end time, peak load, peak
  // heat flux.
  [[nodiscard]] double error(const outcome_values& v) const {
    const auto rel = [](double x, double y) { return std::abs(x - y) / std::abs(y); };
    const entry_state y = at(v.end_time_s);
    return std::max({rel(v.end_speed_m_s, speed(y)), rel(v.heat_load_j_m2, y[6]),
                     rel(v.max_load_g, values.max_load_g),
                     rel(v.max_heat_flux_w_m2, values.max_heat_flux_w_m2)});
  }
  [[nodiscard]] double time_error(const outcome_values& v) const {
    return std::abs(v.end_time_s - values.end_time_s) / values.end_time_s;
  }

  outcome_values values;

 private:
  using stepper_type = odeint::runge_kutta_fehlberg78<entry_state>;
  struct step {
    double t0;
    entry_state x0, dxdt0;
  };
  [[nodiscard]] std::pair<double, double> values_at(double t) const {
    const entry_state y = at(t);
    entry_state dydt;
    m_physics(y, dydt, t);
    return {m_physics.load_g(y, dydt, g0), dydt[6]};
  }

  direct_ballistic<exponential_density> m_physics{};
  double g0 = 0.0;
  std::vector<step> m_steps;
  std::vector<double> m_ends;  // each step's end time
};

inline const reference_solution& reference() {
  static const reference_solution ref;
  return ref;
}

// ---------------------------------------------------------------------------------------------
// One right-hand side, the engine's (entry_dynamics::step_function, what its steps call) against
// the same physics written directly (direct_ballistic), for each atmosphere model. The direct
// one calls the model's own density as a hand-written simulation would: inline where the model's
// header has it (exponential, thesis), directly otherwise (US 1976, tables); the thesis model in
// the piece (layer) a step starts in, found once a step, as the engine evaluates it.

struct thesis_density {
  const reentry::thesis_atmosphere* model;
  reentry::thesis_atmosphere::piece piece;
  double operator()(double z) const { return model->continued_density(z, piece); }
};
struct scaled_thesis_density {
  thesis_density inner;
  double factor;
  double operator()(double z) const { return inner(z) * factor; }
};
template <class Model>
struct model_density {
  const Model* model;
  double operator()(double z) const { return model->density(z); }
};

// The case with `model`: exponential, thesis, us1976, table (US 1976 every 2 km, 0 to 200 km) or
// thesis_scaled (the thesis model times a constant 1.1: the Monte Carlo's density scale).
inline reentry::scenario rhs_case(const std::string& model) {
  if (model == "table") {
    reentry::scenario s = refsim_case("dopri5", 1e-8, "us1976");
    std::vector<double> z, rho;
    const reentry::atmosphere_ptr us1976 = reentry::make_atmosphere(s.atmosphere);
    for (double h = 0.0; h <= 200e3; h += 2e3) {
      z.push_back(h);
      rho.push_back(us1976->density(h));
    }
    s.atmosphere = {.model = reentry::atmosphere_kind::table,
                    .table = std::make_shared<const reentry::table_atmosphere>(z, rho)};
    return s;
  }
  if (model == "thesis_scaled") {
    reentry::scenario s = refsim_case("dopri5", 1e-8, "thesis");
    s.atmosphere.density_scale = 1.1;
    return s;
  }
  return refsim_case("dopri5", 1e-8, model);
}

template <class Density>
direct_ballistic<Density> direct_physics(const reentry::scenario& s, Density density) {
  return {
      .density = density,
      .mu = s.planet.constants.gravitational_parameter_m3_s2,
      .radius = s.planet.constants.radius_m,
      .area_over_mass = s.vehicle.reference_area_m2 / s.vehicle.mass_kg,
      .drag_coefficient = reentry::make_aero_model(s.aero).constant_coefficients().drag_coefficient,
      .heating_factor = reentry::sutton_graves_k_air / std::sqrt(*s.vehicle.nose_radius_m)};
}

// The walk of states the right-hand side is timed on: each step of it is 8 calls, 37 m apart,
// from a state on a walk from 20 to 100 km; for_step(y, body) calls body(f) with the
// right-hand side f(y, dydt) for a step from y. each() is called once a step before it (the
// benchmark's loop condition, or a counter).
inline constexpr int rhs_calls_per_step = 8;

template <class ForStep, class Each>
void rhs_walk(ForStep for_step, double radius, Each each) {
  entry_state y{radius + 60e3, 0, 0, -500.0, 7000.0, 0, 0}, dydt{};
  double z = 0;
  while (each()) {
    z = z > 80e3 ? 0.0 : z + rhs_calls_per_step * 37.0;
    y[0] = radius + 20e3 + z;
    for_step(y, [&](const auto& f) {
      entry_state x = y;
      for (int k = 0; k < rhs_calls_per_step; ++k) {
        x[0] += 37.0;
        f(x, dydt);
        benchmark::DoNotOptimize(dydt);
      }
    });
  }
}

// The right-hand side `kind` (engine: entry_dynamics::step_function, what the engine's steps
// call; general: entry_dynamics::operator() and in_layer(), out of line with the atmosphere
// through its virtual interface, which is what every step called before the specialisation in
// core/entry/motion.hpp, the same code; direct: the physics written directly) on the walk, for
// the case with `model`.
template <class Each>
void rhs_run(const std::string& kind, const std::string& model, Each each) {
  const auto s = rhs_case(model);
  const double radius = s.planet.constants.radius_m;
  const reentry::entry_dynamics dynamics(s);
  const bool layered = dynamics.atmosphere().continues_layers();
  if (kind == "engine") {
    rhs_walk(
        [&](const entry_state& y, const auto& body) {
          const double layer = dynamics.altitude(y);
          std::visit(
              [&](const auto& rhs) {
                body([&](const entry_state& x, entry_state& dydt) { rhs(0.0, x, dydt); });
              },
              dynamics.step_function(layered ? &layer : nullptr));
        },
        radius, each);
    return;
  }
  if (kind == "general") {
    rhs_walk(
        [&](const entry_state& y, const auto& body) {
          const double layer = dynamics.altitude(y);
          if (layered)
            body([&](const entry_state& x, entry_state& dydt) {
              dynamics.in_layer(0.0, x, dydt, layer);
            });
          else
            body([&](const entry_state& x, entry_state& dydt) { dynamics(0.0, x, dydt); });
        },
        radius, each);
    return;
  }
  const reentry::atmosphere_model& air = dynamics.atmosphere();
  const auto altitude = [&](const entry_state& y) {
    return std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]) - radius;
  };
  const auto run = [&](auto density) {
    rhs_walk(
        [&](const entry_state& y, const auto& body) {
          const auto direct = direct_physics(s, density(altitude(y)));
          body([&](const entry_state& x, entry_state& dydt) { direct(x, dydt, 0.0); });
        },
        radius, each);
  };
  if (model == "exponential") {
    const auto& m = dynamic_cast<const reentry::exponential_atmosphere&>(air);
    run([&](double) { return exponential_density{m.surface_density_kg_m3(), m.scale_height_m()}; });
  } else if (model == "thesis") {
    const auto& m = dynamic_cast<const reentry::thesis_atmosphere&>(air);
    run([&](double z) { return thesis_density{&m, m.piece_at(z)}; });
  } else if (model == "thesis_scaled") {
    const auto& m = dynamic_cast<const reentry::thesis_atmosphere&>(
        *dynamic_cast<const reentry::scaled_atmosphere&>(air).inner());
    run([&](double z) { return scaled_thesis_density{{&m, m.piece_at(z)}, 1.1}; });
  } else if (model == "us1976") {
    const auto& m = dynamic_cast<const reentry::us1976_atmosphere&>(air);
    run([&](double) { return model_density<reentry::us1976_atmosphere>{&m}; });
  } else {
    const auto& m = dynamic_cast<const reentry::table_atmosphere&>(air);
    run([&](double) { return model_density<reentry::table_atmosphere>{&m}; });
  }
}

// ---------------------------------------------------------------------------------------------
// The integrators alone: the direct right-hand side from 120 km until a step ends below 10 km, no
// events, no dense output, rtol 1e-8 (atol 1e-11): the cost of a step at the same state size.
// Both start with a 1 s step (Odeint needs one; initial_step 0 gives the engine's own choice,
// [HNW93]'s starting step, as run_trajectory makes it).

struct step_counts {
  std::size_t steps = 0, rejected = 0, evaluations = 0;
  double speed_m_s = 0.0;  // at the end, so the run is not optimised away
};

struct steps_case {
  direct_ballistic<exponential_density> physics;
  entry_state y0;
};
inline steps_case make_steps_case() {
  const auto s = refsim_case("dopri5", 1e-8);
  return {direct_exponential(s), initial_state(s)};
}

inline step_counts steps_engine(const steps_case& c, reentry::ode::rk_method method,
                                double initial_step = 1.0) {
  const auto f = [&](double t, const entry_state& y, entry_state& dydt) { c.physics(y, dydt, t); };
  reentry::ode::embedded_rk<reentry::state_size> rk(method, {.relative = 1e-8, .absolute = 1e-11},
                                                    reentry::ode::dense_policy::on_request);
  rk.start(f, 0.0, c.y0, initial_step);
  while (c.physics.altitude(rk.y()) > k_stop_altitude_m)
    rk.step(f, 1e4);
  return {rk.accepted_steps(), rk.rejected_steps(), rk.evaluations(), rk.y()[3]};
}

template <class Stepper>
step_counts steps_odeint(const steps_case& c) {
  step_counts out;
  const counted<direct_ballistic<exponential_density>> f{&c.physics, &out.evaluations};
  auto controlled = odeint::make_controlled(1e-11, 1e-8, Stepper());
  entry_state x = c.y0, dxdt;
  double t = 0.0, dt = 1.0;
  f(x, dxdt, t);
  while (c.physics.altitude(x) > k_stop_altitude_m) {
    while (controlled.try_step(f, x, dxdt, t, dt) == odeint::fail)
      ++out.rejected;
    // (Dormand-Prince's controlled stepper updates dxdt itself: first same as last.)
    if constexpr (!std::is_same_v<Stepper, odeint::runge_kutta_dopri5<entry_state>>)
      f(x, dxdt, t);
    ++out.steps;
  }
  out.speed_m_s = x[3];
  return out;
}

// Lanes: L copies of the case, each its own trajectory (the speed scaled by 1, 0.995, 1.005,
// 1.01, ...), integrated as one state of 7 L components by DOP853: one step size for all, the
// error norm over all (so not the scalar runs' steps, nor their bits). Not a batch mode: an
// upper bound on what stepping samples together can gain in arithmetic throughput over the
// scalar integrator, measured per lane-evaluation (issue 19, "an ensemble mode";
// docs/performance.md).
template <std::size_t L>
inline step_counts steps_lanes(const steps_case& c) {
  constexpr std::size_t n = reentry::state_size;
  using lanes_state = std::array<double, n * L>;
  const auto f = [&](double /*t*/, const lanes_state& y, lanes_state& dydt) {
    for (std::size_t l = 0; l < L; ++l)
      c.physics.evaluate(y.data() + l * n, dydt.data() + l * n);
  };
  lanes_state y0{};
  for (std::size_t l = 0; l < L; ++l) {
    const double scale = l == 0 ? 1.0 : 1.0 + (l % 2 == 1 ? -0.005 : 0.005) * ((l + 1) / 2);
    for (std::size_t i = 0; i < n; ++i)
      y0[l * n + i] = c.y0[i] * (i >= 3 && i < 6 ? scale : 1.0);
  }
  reentry::ode::embedded_rk<n * L> rk(reentry::ode::rk_method::dop853,
                                      {.relative = 1e-8, .absolute = 1e-11},
                                      reentry::ode::dense_policy::on_request);
  rk.start(f, 0.0, y0, 1.0);
  const auto lowest = [&] {
    double a = 1e300;
    for (std::size_t l = 0; l < L; ++l) {
      entry_state yl;
      std::copy_n(rk.y().begin() + l * n, n, yl.begin());
      a = std::min(a, c.physics.altitude(yl));
    }
    return a;
  };
  while (lowest() > k_stop_altitude_m)
    rk.step(f, 1e4);
  return {rk.accepted_steps(), rk.rejected_steps(), rk.evaluations() * L, rk.y()[3]};
}

// A steps case by name: engine_dop853_lanes2, engine_dop853_lanes4 (steps_lanes; evaluations
// counted per lane), engine_dopri5, engine_dop853, engine_dop853_hinit (the engine's own first
// step), odeint_dopri5, odeint_rk78.
inline step_counts steps_by_name(const steps_case& c, const std::string& name) {
  using reentry::ode::rk_method;
  if (name == "engine_dop853_lanes2")
    return steps_lanes<2>(c);
  if (name == "engine_dop853_lanes4")
    return steps_lanes<4>(c);
  if (name == "engine_dopri5")
    return steps_engine(c, rk_method::dopri5);
  if (name == "engine_dop853")
    return steps_engine(c, rk_method::dop853);
  if (name == "engine_dop853_hinit")
    return steps_engine(c, rk_method::dop853, 0.0);
  if (name == "odeint_dopri5")
    return steps_odeint<odeint::runge_kutta_dopri5<entry_state>>(c);
  return steps_odeint<odeint::runge_kutta_fehlberg78<entry_state>>(c);
}

}  // namespace peers
