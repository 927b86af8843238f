#pragma once
// One Monte Carlo sample: draw, fly, reduce to the numbers a row and the summary need. A pure
// function of (plan, seed, index); the io layer runs many on threads or processes and keeps them
// in index order.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/analysis/dispersion.hpp"
#include "core/entry/trajectory.hpp"

namespace reentry::analysis {

// How a sample ended: a trajectory outcome, or a status where none was flown.
enum class sample_outcome {
  stop_altitude,
  ground,
  skip_out,
  max_time,
  step_failure,
  no_entry,
  invalid_input,
};
inline constexpr int sample_outcome_count = 7;
const char* to_string(sample_outcome o);
sample_outcome sample_outcome_from(outcome o);

struct sample_result {
  std::uint64_t index = 0;
  std::vector<double> inputs;  // the applied value of each dispersion, SI, in plan order
  sample_outcome end = sample_outcome::stop_altitude;
  // Every result below is NaN when the sample did not fly (no_entry, invalid_input): none was
  // computed.
  double peak_load_g = 0.0;  // sensed load at its peak [g0]
  double peak_load_altitude_m = 0.0;
  double peak_load_time_s = 0.0;
  // The peaks by phase (docs/trajectory.md, "Loads"): the entry's, before the first deployment
  // (the flight's without parachutes); the largest opening's (NaN without a deployment); the
  // touchdown's (NaN without a touchdown or a [landing] stopping_distance).
  double entry_max_load_g = 0.0;
  double entry_max_load_altitude_m = 0.0;
  double entry_max_load_time_s = 0.0;
  double opening_max_load_g = 0.0;
  double touchdown_load_g = 0.0;
  double peak_heat_flux_w_m2 = 0.0;
  double heat_load_j_m2 = 0.0;             // at the end
  double end_velocity_m_s = 0.0;           // Earth-relative, at the end
  double end_inertial_velocity_m_s = 0.0;  // inertial, at the end
  double end_latitude_rad = 0.0;
  double end_longitude_rad = 0.0;
  double downrange_m = 0.0;
  // A guided sample's distance from the target where guidance ended (or at the end of the run
  // when it never did: the great circle on the planet's sphere); 0 unguided.
  double guidance_miss_m = 0.0;
  // Its parts along and across the great circle from where guidance began to the target
  // (positive beyond, and to the right); NaN when guidance never ended, 0 unguided.
  double guidance_downrange_error_m = 0.0;
  double guidance_crossrange_error_m = 0.0;
  // With the plan's site: the landing's great-circle distance from it (targeting::site_miss_m,
  // `reentry target`'s miss_m), NaN for a sample that did not land (an outcome other than ground
  // or stop_altitude); 0 without a site.
  double site_miss_m = 0.0;

  [[nodiscard]] bool landed() const {
    return end == sample_outcome::ground || end == sample_outcome::stop_altitude;
  }

  [[nodiscard]] bool flown() const {
    return end != sample_outcome::no_entry && end != sample_outcome::invalid_input;
  }
};

// The sample `index` of the plan under `seed`, flown without recording its samples.
sample_result run_sample(const dispersion_plan& plan, std::uint64_t seed, std::uint64_t index);

// The same sample flown in full (every written sample), for --replay. `inputs` receives the
// applied values. Throws input_error naming the reason when the sample does not fly.
trajectory_result replay_sample(const dispersion_plan& plan, std::uint64_t seed,
                                std::uint64_t index, std::vector<double>& inputs);

// The sample as a flat array of doubles (for sending between processes) and back: index,
// outcome, the twenty results, then the inputs.
std::vector<double> pack(const sample_result& r);
sample_result unpack(std::span<const double> packed, std::size_t input_count);
inline constexpr std::size_t packed_fixed_size = 21;

}  // namespace reentry::analysis
