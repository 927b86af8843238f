// The trajectory engine against Boost.Odeint (Debian's libboost-dev, header-only) on one case
// both can fly: a ballistic entry from 120 km to 10 km, drag only, the exponential atmosphere,
// inverse-square gravity, no rotation (examples/ballistic-capsule.toml with those settings).
// Every method runs at atol = rtol x 1e-3 and its result is measured against a tight reference
// of the same case, so that "equal accuracy" is measured, not assumed. Figures and the
// measuring protocol: docs/performance.md.
//
// Odeint is given the same physics written directly (direct_ballistic below, the engine's
// floating-point operations in the engine's order) and the engine's events: the run ends
// descending through 10 km, located by Brent's method on the dense output; the peak load and
// the peak heat flux are bracketed by three step ends whose middle is the largest and located
// by Brent's method over the two steps (the same ode::locate_root and ode::locate_maximum the
// engine calls, with the same tolerances). Runge-Kutta-Fehlberg 7(8) has no dense output in
// Odeint: its events are located on exact steps from the start of the step that holds them,
// 12 evaluations each.
//
// Also: one right-hand side, the engine's against the direct one, on the same states.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "peers.hpp"

namespace {

using namespace peers;

// benchmark::DoNotOptimize on a copy: Google Benchmark 1.7's "+m,r" constraint lets GCC 12
// leave a wrong value in the variable itself (here a field read afterwards: the peak load came
// back as another field's value or 0).
void keep(double value) {
  benchmark::DoNotOptimize(value);
}

void print(const char* what, const outcome_values& v) {
  if (std::getenv("PEERS_DEBUG"))
    std::fprintf(stderr, "%s: %.17g %.17g %.17g %.17g %.17g\n", what, v.end_time_s, v.end_speed_m_s,
                 v.heat_load_j_m2, v.max_load_g, v.max_heat_flux_w_m2);
}

void set_counters(benchmark::State& state, const outcome_values& v) {
  print("values", v);
  print("reference", reference().values);
  state.counters["steps"] = static_cast<double>(v.steps);
  state.counters["rejected"] = static_cast<double>(v.rejected);
  state.counters["evaluations"] = static_cast<double>(v.evaluations);
  state.counters["error"] = reference().error(v);
  state.counters["time_error"] = reference().time_error(v);
}

void engine(benchmark::State& state, const std::string& method) {
  const double rtol = std::pow(10.0, -static_cast<double>(state.range(0)) / 2.0);
  const auto s = refsim_case(method, rtol);
  reentry::trajectory_result r;
  for (auto _ : state) {
    r = reentry::run_trajectory(s, {.record_samples = false});
    keep(r.max_load.load_g);
  }
  set_counters(state, from_engine(r));
}

template <outcome_values (*Run)(const direct_ballistic<exponential_density>&, const entry_state&,
                                double, double)>
void peer(benchmark::State& state) {
  const double rtol = std::pow(10.0, -static_cast<double>(state.range(0)) / 2.0);
  const auto s = refsim_case("dopri5", rtol);
  const auto physics = direct_exponential(s);
  const entry_state y0 = initial_state(s);
  const double g0 = s.planet.constants.standard_gravity_m_s2;
  outcome_values v;
  for (auto _ : state) {
    v = Run(physics, y0, rtol, g0);
    keep(v.max_load_g);
  }
  set_counters(state, v);
}

void odeint_dopri5_run(benchmark::State& state) {
  peer<&odeint_dopri5<direct_ballistic<exponential_density>>>(state);
}
void odeint_rk78_run(benchmark::State& state) {
  peer<&odeint_rk78<direct_ballistic<exponential_density>>>(state);
}

// The reference against the engine's DOP853 and an Odeint RKF78 run (its own event tolerances)
// at rtol 1e-13: how far the reference can be trusted.
void reference_check(benchmark::State& state) {
  const auto s = refsim_case("dop853", 1e-13);
  const outcome_values rk78 = odeint_rk78(direct_exponential(s), initial_state(s), 1e-13,
                                          s.planet.constants.standard_gravity_m_s2);
  const outcome_values dop853 = from_engine(reentry::run_trajectory(s, {.record_samples = false}));
  for (auto _ : state)
    keep(rk78.max_load_g);
  state.counters["rk78_error"] = reference().error(rk78);
  state.counters["dop853_error"] = reference().error(dop853);
}

// ---------------------------------------------------------------------------------------------
// One right-hand side (peers::rhs_run): the engine's, the general one and the direct physics,
// for each atmosphere model.

void rhs(benchmark::State& state, const std::string& kind, const std::string& model) {
  auto it = state.begin();
  const auto end = state.end();
  rhs_run(kind, model, [&] { return it != end && (++it, true); });
  state.counters["per_call"] =
      benchmark::Counter(rhs_calls_per_step * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The integrators alone (peers::steps_by_name).
void steps(benchmark::State& state, const std::string& name) {
  const steps_case c = make_steps_case();
  step_counts counts;
  for (auto _ : state) {
    counts = steps_by_name(c, name);
    keep(counts.speed_m_s);
  }
  state.counters["steps"] = static_cast<double>(counts.steps);
  state.counters["rejected"] = static_cast<double>(counts.rejected);
  state.counters["evaluations"] = static_cast<double>(counts.evaluations);
}

// rtol = 10^(-n/2): n = 10 is 1e-5, 22 is 1e-11.
void tolerances(benchmark::internal::Benchmark* b) {
  for (int n = 10; n <= 24; ++n)
    b->Arg(n);
  b->Unit(benchmark::kMicrosecond);
}

}  // namespace

BENCHMARK(reference_check)->Iterations(1);
BENCHMARK_CAPTURE(engine, dopri5, "dopri5")->Apply(tolerances);
BENCHMARK_CAPTURE(engine, dop853, "dop853")->Apply(tolerances);
BENCHMARK(odeint_dopri5_run)->Apply(tolerances);
BENCHMARK(odeint_rk78_run)->Apply(tolerances);
BENCHMARK_CAPTURE(steps, engine_dopri5, "engine_dopri5")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(steps, engine_dop853, "engine_dop853")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(steps, engine_dop853_hinit, "engine_dop853_hinit")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(steps, engine_dop853_lanes2, "engine_dop853_lanes2")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(steps, engine_dop853_lanes4, "engine_dop853_lanes4")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(steps, odeint_dopri5, "odeint_dopri5")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(steps, odeint_rk78, "odeint_rk78")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(rhs, engine_exponential, "engine", "exponential");
BENCHMARK_CAPTURE(rhs, direct_exponential, "direct", "exponential");
BENCHMARK_CAPTURE(rhs, general_exponential, "general", "exponential");
BENCHMARK_CAPTURE(rhs, engine_thesis, "engine", "thesis");
BENCHMARK_CAPTURE(rhs, direct_thesis, "direct", "thesis");
BENCHMARK_CAPTURE(rhs, general_thesis, "general", "thesis");
BENCHMARK_CAPTURE(rhs, engine_us1976, "engine", "us1976");
BENCHMARK_CAPTURE(rhs, direct_us1976, "direct", "us1976");
BENCHMARK_CAPTURE(rhs, general_us1976, "general", "us1976");
BENCHMARK_CAPTURE(rhs, engine_table, "engine", "table");
BENCHMARK_CAPTURE(rhs, direct_table, "direct", "table");
BENCHMARK_CAPTURE(rhs, general_table, "general", "table");
BENCHMARK_CAPTURE(rhs, engine_thesis_scaled, "engine", "thesis_scaled");
BENCHMARK_CAPTURE(rhs, direct_thesis_scaled, "direct", "thesis_scaled");
BENCHMARK_CAPTURE(rhs, general_thesis_scaled, "general", "thesis_scaled");
