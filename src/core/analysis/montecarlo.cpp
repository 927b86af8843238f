#include "core/analysis/montecarlo.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "core/orbit/targeting.hpp"

namespace reentry::analysis {

const char* to_string(sample_outcome o) {
  switch (o) {
    case sample_outcome::stop_altitude:
      return "stop_altitude";
    case sample_outcome::ground:
      return "ground";
    case sample_outcome::skip_out:
      return "skip_out";
    case sample_outcome::max_time:
      return "max_time";
    case sample_outcome::step_failure:
      return "step_failure";
    case sample_outcome::no_entry:
      return "no_entry";
    case sample_outcome::invalid_input:
      return "invalid_input";
  }
  return "?";
}

sample_outcome sample_outcome_from(outcome o) {
  switch (o) {
    case outcome::stop_altitude:
      return sample_outcome::stop_altitude;
    case outcome::ground:
      return sample_outcome::ground;
    case outcome::skip_out:
      return sample_outcome::skip_out;
    case outcome::max_time:
      return sample_outcome::max_time;
    case outcome::step_failure:
      return sample_outcome::step_failure;
  }
  return sample_outcome::step_failure;
}

sample_result run_sample(const dispersion_plan& plan, std::uint64_t seed, std::uint64_t index) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  dispersed_scenario d = disperse(plan, seed, index);
  sample_result r;
  r.index = index;
  r.inputs = std::move(d.value);
  if (plan.site)
    r.site_miss_m = nan;  // until it lands
  // A sample that does not fly has no results: NaN (an empty field), not zeros.
  const auto not_flown = [&](sample_outcome end) {
    r.end = end;
    for (double* x :
         {&r.peak_load_g, &r.peak_load_altitude_m, &r.peak_load_time_s, &r.entry_max_load_g,
          &r.entry_max_load_altitude_m, &r.entry_max_load_time_s, &r.opening_max_load_g,
          &r.touchdown_load_g, &r.peak_heat_flux_w_m2, &r.heat_load_j_m2, &r.end_velocity_m_s,
          &r.end_inertial_velocity_m_s, &r.end_latitude_rad, &r.end_longitude_rad, &r.downrange_m,
          &r.guidance_miss_m, &r.guidance_downrange_error_m, &r.guidance_crossrange_error_m,
          &r.site_miss_m})
      *x = nan;
    return r;
  };
  if (d.status != sample_status::flown) {
    return not_flown(d.status == sample_status::no_entry ? sample_outcome::no_entry
                                                         : sample_outcome::invalid_input);
  }
  trajectory_result t;
  try {
    t = run_trajectory(d.s, {.record_samples = false});
  } catch (const input_error&) {
    return not_flown(sample_outcome::invalid_input);
  }
  r.end = sample_outcome_from(t.end);
  if (plan.site && r.landed()) {
    // The touchdown's point, as `reentry target` takes it (geodetic from a [burn]), else the end
    // at the stop altitude.
    const trajectory_sample& at = t.touchdown ? t.touchdown->state : t.final_state;
    r.site_miss_m = targeting::site_miss_m(d.s, plan.site->latitude_rad, plan.site->longitude_rad,
                                           at.latitude_rad, at.longitude_rad);
  }
  r.peak_load_g = t.max_load.load_g;
  r.peak_load_altitude_m = t.max_load.altitude_m;
  r.peak_load_time_s = t.max_load.time_s;
  r.entry_max_load_g = t.entry_max_load.load_g;
  r.entry_max_load_altitude_m = t.entry_max_load.altitude_m;
  r.entry_max_load_time_s = t.entry_max_load.time_s;
  r.opening_max_load_g = nan;
  for (const parachute_event& p : t.parachutes)
    r.opening_max_load_g = std::isnan(r.opening_max_load_g)
                               ? p.peak_opening_load_g
                               : std::max(r.opening_max_load_g, p.peak_opening_load_g);
  r.touchdown_load_g = t.touchdown && t.touchdown->load_g ? *t.touchdown->load_g : nan;
  r.peak_heat_flux_w_m2 = t.max_heat_flux.heat_flux_w_m2;
  r.heat_load_j_m2 = t.final_state.heat_load_j_m2;
  r.end_velocity_m_s = t.final_state.relative_velocity_m_s;
  r.end_inertial_velocity_m_s = t.final_state.velocity_m_s;
  r.end_latitude_rad = t.final_state.latitude_rad;
  r.end_longitude_rad = t.final_state.longitude_rad;
  r.downrange_m = t.final_state.downrange_m;
  if (const auto& g = t.guidance) {
    if (g->miss_m) {
      r.guidance_miss_m = *g->miss_m;
      r.guidance_downrange_error_m = g->downrange_error_m.value_or(nan);
      r.guidance_crossrange_error_m = g->crossrange_error_m.value_or(nan);
    } else {
      r.guidance_downrange_error_m = nan;
      r.guidance_crossrange_error_m = nan;
      // Guidance never ended: the run's end point's distance, by the haversine formula.
      const double dlat = t.final_state.latitude_rad - g->target_latitude_rad;
      const double dlon = t.final_state.longitude_rad - g->target_longitude_rad;
      const double h = std::pow(std::sin(0.5 * dlat), 2) + std::cos(t.final_state.latitude_rad) *
                                                               std::cos(g->target_latitude_rad) *
                                                               std::pow(std::sin(0.5 * dlon), 2);
      r.guidance_miss_m =
          2.0 * d.s.planet.constants.radius_m * std::asin(std::sqrt(std::clamp(h, 0.0, 1.0)));
    }
  }
  return r;
}

trajectory_result replay_sample(const dispersion_plan& plan, std::uint64_t seed,
                                std::uint64_t index, std::vector<double>& inputs) {
  dispersed_scenario d = disperse(plan, seed, index);
  inputs = d.value;
  if (d.status != sample_status::flown)
    throw input_error("sample " + std::to_string(index) + " does not fly: " + d.reason);
  return run_trajectory(d.s, {.record_samples = true});
}

std::vector<double> pack(const sample_result& r) {
  std::vector<double> p = {static_cast<double>(r.index),
                           static_cast<double>(static_cast<int>(r.end)),
                           r.peak_load_g,
                           r.peak_load_altitude_m,
                           r.peak_load_time_s,
                           r.entry_max_load_g,
                           r.entry_max_load_altitude_m,
                           r.entry_max_load_time_s,
                           r.opening_max_load_g,
                           r.touchdown_load_g,
                           r.peak_heat_flux_w_m2,
                           r.heat_load_j_m2,
                           r.end_velocity_m_s,
                           r.end_inertial_velocity_m_s,
                           r.end_latitude_rad,
                           r.end_longitude_rad,
                           r.downrange_m,
                           r.guidance_miss_m,
                           r.guidance_downrange_error_m,
                           r.guidance_crossrange_error_m,
                           r.site_miss_m};
  p.insert(p.end(), r.inputs.begin(), r.inputs.end());
  return p;
}

sample_result unpack(std::span<const double> p, std::size_t input_count) {
  if (p.size() != packed_fixed_size + input_count)
    throw input_error("unpack: a packed sample of the wrong size");
  sample_result r;
  r.index = static_cast<std::uint64_t>(p[0]);
  r.end = static_cast<sample_outcome>(static_cast<int>(p[1]));
  r.peak_load_g = p[2];
  r.peak_load_altitude_m = p[3];
  r.peak_load_time_s = p[4];
  r.entry_max_load_g = p[5];
  r.entry_max_load_altitude_m = p[6];
  r.entry_max_load_time_s = p[7];
  r.opening_max_load_g = p[8];
  r.touchdown_load_g = p[9];
  r.peak_heat_flux_w_m2 = p[10];
  r.heat_load_j_m2 = p[11];
  r.end_velocity_m_s = p[12];
  r.end_inertial_velocity_m_s = p[13];
  r.end_latitude_rad = p[14];
  r.end_longitude_rad = p[15];
  r.downrange_m = p[16];
  r.guidance_miss_m = p[17];
  r.guidance_downrange_error_m = p[18];
  r.guidance_crossrange_error_m = p[19];
  r.site_miss_m = p[20];
  r.inputs.assign(p.begin() + static_cast<std::ptrdiff_t>(packed_fixed_size), p.end());
  return r;
}

}  // namespace reentry::analysis
