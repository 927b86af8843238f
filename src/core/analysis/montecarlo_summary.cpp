#include "core/analysis/montecarlo_summary.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "core/entry/vec3.hpp"
#include "core/orbit/targeting.hpp"

namespace reentry::analysis {

const char* to_string(summary_quantity q) {
  switch (q) {
    case summary_quantity::peak_load_g:
      return "peak_load_g";
    case summary_quantity::entry_max_load_g:
      return "entry_max_load_g";
    case summary_quantity::peak_heat_flux_w_m2:
      return "peak_heat_flux_w_m2";
    case summary_quantity::heat_load_j_m2:
      return "heat_load_j_m2";
    case summary_quantity::end_velocity_m_s:
      return "end_velocity_m_s";
    case summary_quantity::end_inertial_velocity_m_s:
      return "end_inertial_velocity_m_s";
    case summary_quantity::end_latitude_rad:
      return "end_latitude_rad";
    case summary_quantity::end_longitude_rad:
      return "end_longitude_rad";
    case summary_quantity::downrange_m:
      return "downrange_m";
    case summary_quantity::guidance_miss_m:
      return "guidance_miss_m";
  }
  return "?";
}

summary_accumulator::summary_accumulator(limits l, std::unique_ptr<value_store> store)
    : m_limits(l),
      m_values(store ? std::move(store)
                     : std::make_unique<memory_value_store>(summary_quantity_count)) {
  if (m_values->width() != summary_quantity_count || m_values->size() != 0)
    throw std::logic_error(
        "summary_accumulator: the store must be empty, of width summary_quantity_count");
}

void summary_accumulator::add(const sample_result& r) {
  ++m_finished;
  ++m_outcomes[static_cast<std::size_t>(r.end)];
  if (!r.flown())
    return;
  if (r.landed()) {
    m_footprint.add(r.end_latitude_rad, r.end_longitude_rad);
    if (m_site_values) {
      const double miss[1] = {r.site_miss_m};
      m_site_values->append(miss);
      m_site_statistics.reset();
    }
  }
  const double values[summary_quantity_count] = {r.peak_load_g,         r.entry_max_load_g,
                                                 r.peak_heat_flux_w_m2, r.heat_load_j_m2,
                                                 r.end_velocity_m_s,    r.end_inertial_velocity_m_s,
                                                 r.end_latitude_rad,    r.end_longitude_rad,
                                                 r.downrange_m,         r.guidance_miss_m};
  m_values->append(values);
  m_statistics.clear();
  // (A NaN touchdown load, none, never exceeds: the comparison is false.)
  if (m_limits.max_load_g &&
      (r.peak_load_g > *m_limits.max_load_g || r.touchdown_load_g > *m_limits.max_load_g))
    ++m_load_breaking;
  if (m_limits.max_heat_flux_w_m2 && r.peak_heat_flux_w_m2 > *m_limits.max_heat_flux_w_m2)
    ++m_heat_flux_breaking;
  if (m_limits.max_heat_load_j_m2 && r.heat_load_j_m2 > *m_limits.max_heat_load_j_m2)
    ++m_heat_load_breaking;
}

summary_statistics summary_accumulator::statistics(summary_quantity q) const {
  if (m_statistics.empty())
    m_statistics = summarize_columns(*m_values);
  return m_statistics[static_cast<std::size_t>(q)];
}

void summary_accumulator::measure_site_misses(std::unique_ptr<value_store> store) {
  m_site_values = store ? std::move(store) : std::make_unique<memory_value_store>(1);
  if (m_site_values->width() != 1 || m_site_values->size() != 0)
    throw std::logic_error("summary_accumulator: the site's store must be empty, of width 1");
  m_site_statistics.reset();
}

summary_statistics summary_accumulator::site_miss_statistics() const {
  if (!m_site_values)
    return {};
  if (!m_site_statistics)
    m_site_statistics = summarize_columns(*m_site_values).front();
  return *m_site_statistics;
}

ellipse_about_site about_site(const footprint_ellipse& e, double site_latitude_rad,
                              double site_longitude_rad) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  // The site's longitude within pi of the mean's (as footprint_accumulator takes the points').
  double d = std::fmod(site_longitude_rad - e.mean_longitude_rad + std::numbers::pi, two_pi);
  if (d < 0.0)
    d += two_pi;
  const double site_east = e.radius_m * std::cos(e.mean_latitude_rad) * (d - std::numbers::pi);
  const double site_north = e.radius_m * (site_latitude_rad - e.mean_latitude_rad);
  ellipse_about_site out;
  out.centre_east_m = -site_east;
  out.centre_north_m = -site_north;
  // The distance itself along the great circle: the projection's east offset runs along the
  // mean's parallel, longer for a far site (90 deg of longitude at 60 N: 5009 km on the parallel,
  // 4610 km on the great circle).
  const auto direction = [](double latitude, double longitude) {
    return vec3{std::cos(latitude) * std::cos(longitude), std::cos(latitude) * std::sin(longitude),
                std::sin(latitude)};
  };
  out.centre_distance_m =
      targeting::great_circle_m(direction(e.mean_latitude_rad, e.mean_longitude_rad),
                                direction(site_latitude_rad, site_longitude_rad), e.radius_m);
  // The site on the ellipse's axes, in units of the semi-axes (k sigma each).
  const double u = site_east * std::cos(e.angle_rad) + site_north * std::sin(e.angle_rad);
  const double v = -site_east * std::sin(e.angle_rad) + site_north * std::cos(e.angle_rad);
  const double q = (e.semi_major_m > 0.0 ? std::pow(u / e.semi_major_m, 2)
                    : u == 0.0           ? 0.0
                                         : std::numeric_limits<double>::infinity()) +
                   (e.semi_minor_m > 0.0 ? std::pow(v / e.semi_minor_m, 2)
                    : v == 0.0           ? 0.0
                                         : std::numeric_limits<double>::infinity());
  out.site_sigma = e.k * std::sqrt(q);
  out.site_inside = q <= 1.0;
  return out;
}

limit_result summary_accumulator::make(std::size_t breaking) const {
  return {.breaking = breaking, .of = flown(), .interval = wilson_interval(breaking, flown())};
}

std::optional<limit_result> summary_accumulator::load_limit() const {
  if (!m_limits.max_load_g)
    return std::nullopt;
  return make(m_load_breaking);
}
std::optional<limit_result> summary_accumulator::heat_flux_limit() const {
  if (!m_limits.max_heat_flux_w_m2)
    return std::nullopt;
  return make(m_heat_flux_breaking);
}
std::optional<limit_result> summary_accumulator::heat_load_limit() const {
  if (!m_limits.max_heat_load_j_m2)
    return std::nullopt;
  return make(m_heat_load_breaking);
}

}  // namespace reentry::analysis
