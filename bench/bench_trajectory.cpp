// The trajectory engine's speed (issue #4 target: one Freeflyer 3 deg trajectory, entry to
// 10,000 ft, at rtol 1e-8 in under 100 us on one core), its steps and function evaluations, and
// the cost of one right-hand-side evaluation with each atmosphere model. Figures:
// docs/performance.md.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "core/entry/dynamics.hpp"
#include "core/entry/trajectory.hpp"
#include "io/atmosphere_factory.hpp"
#include "io/scenario_file.hpp"

namespace {

// absolute_tolerance: "1e-8" as the relative one (the figures kept since the first
// measurement), or "" for the scenario's default (1e-6 in each state component's SI unit).
reentry::scenario freeflyer(const std::string& method, const std::string& atmosphere,
                            const std::string& absolute_tolerance = "1e-8") {
  std::vector<reentry::io::override_setting> settings = {
      {"integrator.method", method},
      {"integrator.relative_tolerance", "1e-8"},
      {"atmosphere.model", atmosphere},
      // Entry to 10,000 ft, the figure (the example goes on under parachutes).
      {"stop.altitude", "10000 ft"}};
  if (!absolute_tolerance.empty())
    settings.push_back({"integrator.absolute_tolerance", absolute_tolerance});
  return reentry::io::read_scenario(
      std::string(REENTRY_SOURCE_DIR) + "/examples/freeflyer-3deg.toml", settings);
}

void trajectory(benchmark::State& state, const std::string& method, const std::string& model,
                const std::string& absolute_tolerance = "1e-8") {
  const auto s = freeflyer(method, model, absolute_tolerance);
  reentry::trajectory_result r;
  for (auto _ : state) {
    r = reentry::run_trajectory(s, {.record_samples = false});
    benchmark::DoNotOptimize(r.max_load.load_g);
  }
  state.counters["steps"] = static_cast<double>(r.steps);
  state.counters["rejected"] = static_cast<double>(r.rejected_steps);
  state.counters["evaluations"] = static_cast<double>(r.function_evaluations);
}

void right_hand_side(benchmark::State& state, const std::string& model) {
  const auto s = freeflyer("dopri5", model);
  const reentry::entry_dynamics f(s);
  const double r0 = s.planet.constants.radius_m;
  reentry::entry_state y{r0 + 60e3, 0, 0, -500.0, 7000.0, 0, 0}, dydt{};
  double z = 0;
  for (auto _ : state) {
    // Walk the altitude so table lookups are not always the same cell.
    y[0] = r0 + 20e3 + (z += 37.0, z > 80e3 ? z = 0 : z);
    f(0.0, y, dydt);
    benchmark::DoNotOptimize(dydt);
  }
}

// One atmosphere call: the full sample() or the density() the right-hand side uses.
void atmosphere(benchmark::State& state, const std::string& model, bool density_only) {
  const auto air = reentry::io::make_atmosphere({.model = model});
  double z = 0;
  for (auto _ : state) {
    z = z > 120e3 ? 0.0 : z + 37.0;
    if (density_only)
      benchmark::DoNotOptimize(air->density(z));
    else
      benchmark::DoNotOptimize(air->sample(z));
  }
}

}  // namespace

BENCHMARK_CAPTURE(trajectory, dopri5_thesis, "dopri5", "thesis")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(trajectory, dop853_thesis, "dop853", "thesis")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(trajectory, dopri5_us1976, "dopri5", "us1976")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(trajectory, dop853_us1976, "dop853", "us1976")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(trajectory, dopri5_exponential, "dopri5", "exponential")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(trajectory, dop853_exponential, "dop853", "exponential")
    ->Unit(benchmark::kMicrosecond);
// The example as a user runs it with only `--set integrator.relative_tolerance=1e-8`.
BENCHMARK_CAPTURE(trajectory, dopri5_thesis_default_atol, "dopri5", "thesis", "")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(trajectory, dop853_us1976_default_atol, "dop853", "us1976", "")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(trajectory, dop853_thesis_default_atol, "dop853", "thesis", "")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(right_hand_side, thesis, "thesis");
BENCHMARK_CAPTURE(right_hand_side, us1976, "us1976");
BENCHMARK_CAPTURE(right_hand_side, exponential, "exponential");
BENCHMARK_CAPTURE(atmosphere, sample_thesis, "thesis", false);
BENCHMARK_CAPTURE(atmosphere, sample_us1976, "us1976", false);
BENCHMARK_CAPTURE(atmosphere, sample_exponential, "exponential", false);
BENCHMARK_CAPTURE(atmosphere, density_thesis, "thesis", true);
BENCHMARK_CAPTURE(atmosphere, density_us1976, "us1976", true);
BENCHMARK_CAPTURE(atmosphere, density_exponential, "exponential", true);
