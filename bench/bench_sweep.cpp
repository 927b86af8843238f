// A 40-point sweep of the Freeflyer's entry flight-path angle (-1 deg to -10.75 deg by 0.25 deg,
// the thesis's orbit, examples/freeflyer-3deg.toml) on 1 and 2 threads: the speed-up of the
// sweep's thread pool (io/parallel_for.hpp). Figures in docs/performance.md and
// docs/design-tools.md.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "core/analysis/sweep_grid.hpp"
#include "io/design_inputs.hpp"
#include "io/parallel_for.hpp"
#include "io/sweep_output.hpp"

namespace {

using namespace reentry;

void BM_FreeflyerSweep40(benchmark::State& state) {
  const io::scenario_source source(
      std::string(REENTRY_SOURCE_DIR) + "/examples/freeflyer-3deg.toml",
      // To 10,000 ft, where the thesis stops (the example goes on under parachutes).
      {{.key = "integrator.relative_tolerance", .value = "1e-9"},
       {.key = "stop.altitude", .value = "10000 ft"}});
  const io::sweep_vary vary =
      io::parse_sweep_vary("entry.flight_path_angle=-1deg:-10.75deg:0.25deg");
  const std::vector<double> values = analysis::axis_values(vary.axis);
  const std::vector<io::varied_key> keys = {vary.key};
  const auto threads = static_cast<std::size_t>(state.range(0));
  for (auto _ : state) {
    std::vector<io::sweep_row> rows(values.size());
    io::parallel_for(
        values.size(),
        [&](std::size_t i) { rows[i] = io::run_sweep_point(source, keys, {values[i]}); },
        {.threads = threads});
    benchmark::DoNotOptimize(rows.data());
  }
  state.counters["points"] = static_cast<double>(values.size());
}
BENCHMARK(BM_FreeflyerSweep40)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
