#include "core/atmosphere/table_atmosphere.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "core/number_text.hpp"

namespace reentry {
namespace {

std::string element(const char* name, std::size_t index, double value) {
  return std::string(name) + "[" + std::to_string(index) + "] = " + number_text(value);
}

[[noreturn]] void reject(const std::string& message) {
  throw input_error("table atmosphere: " + message);
}

void validate(const std::vector<double>& altitude_m, const std::vector<double>& density_kg_m3,
              const std::vector<double>& temperature_k) {
  const std::size_t rows = altitude_m.size();
  if (density_kg_m3.size() != rows)
    reject("altitude_m has " + std::to_string(rows) + " rows but density_kg_m3 has " +
           std::to_string(density_kg_m3.size()));
  if (!temperature_k.empty() && temperature_k.size() != rows)
    reject("altitude_m has " + std::to_string(rows) + " rows but temperature_k has " +
           std::to_string(temperature_k.size()) + " (give one per row, or none)");
  if (rows < 2)
    reject("a table needs at least 2 rows to interpolate between; got " + std::to_string(rows));
  for (std::size_t i = 0; i < rows; ++i) {
    if (!std::isfinite(altitude_m[i]))
      reject(element("altitude_m", i, altitude_m[i]) + " is not a finite number");
    if (i > 0 && altitude_m[i] <= altitude_m[i - 1])
      reject(element("altitude_m", i, altitude_m[i]) + " is not above " +
             element("altitude_m", i - 1, altitude_m[i - 1]) +
             "; altitudes must be strictly increasing");
    if (!std::isfinite(density_kg_m3[i]) || density_kg_m3[i] <= 0.0)
      reject(element("density_kg_m3", i, density_kg_m3[i]) +
             " must be a finite number greater than 0");
    if (density_kg_m3[i] > table_atmosphere::max_density_kg_m3)
      reject(element("density_kg_m3", i, density_kg_m3[i]) + " is over " +
             number_text(table_atmosphere::max_density_kg_m3) + " kg/m3 (the density of water)");
    if (!temperature_k.empty() && (!std::isfinite(temperature_k[i]) || temperature_k[i] <= 0.0))
      reject(element("temperature_k", i, temperature_k[i]) +
             " must be a finite number greater than 0 (an absolute temperature)");
    if (!temperature_k.empty() && temperature_k[i] > table_atmosphere::max_temperature_k)
      reject(element("temperature_k", i, temperature_k[i]) + " is over " +
             number_text(table_atmosphere::max_temperature_k) +
             " K (ten times the hottest thermosphere)");
  }
}

}  // namespace

table_atmosphere::table_atmosphere(std::vector<double> altitude_m,
                                   std::vector<double> density_kg_m3,
                                   std::vector<double> temperature_k)
    : m_altitude_m(std::move(altitude_m)),
      m_density_kg_m3(std::move(density_kg_m3)),
      m_temperature_k(std::move(temperature_k)) {
  validate(m_altitude_m, m_density_kg_m3, m_temperature_k);
  const std::size_t segments = m_altitude_m.size() - 1;
  m_log_density_slope_per_m.resize(segments);
  if (has_temperature())
    m_temperature_slope_k_per_m.resize(segments);
  for (std::size_t i = 0; i < segments; ++i) {
    const double height_m = m_altitude_m[i + 1] - m_altitude_m[i];
    // log of the ratio, not a difference of two logs (which cancel when the rows are close), so an
    // exponential profile comes back to within a few ulps.
    m_log_density_slope_per_m[i] = std::log(m_density_kg_m3[i + 1] / m_density_kg_m3[i]) / height_m;
    if (has_temperature())
      m_temperature_slope_k_per_m[i] = (m_temperature_k[i + 1] - m_temperature_k[i]) / height_m;
  }
}

table_atmosphere::position table_atmosphere::locate(double altitude_m) const {
  if (std::isnan(altitude_m))
    throw input_error("table atmosphere: altitude is NaN");
  // The row at or below the altitude (row 0 when below the table, the last row when at or above
  // it). Each quantity is then continued from that row, so a row's own altitude returns the row's
  // values exactly.
  const auto above = std::upper_bound(m_altitude_m.begin(), m_altitude_m.end(), altitude_m);
  const std::size_t row = above == m_altitude_m.begin()
                              ? 0
                              : static_cast<std::size_t>(above - m_altitude_m.begin()) - 1;
  const std::size_t last_segment = m_log_density_slope_per_m.size() - 1;
  return {row, std::min(row, last_segment), altitude_m - m_altitude_m[row]};
}

double table_atmosphere::density_at(const position& at, double altitude_m) const {
  // Inside the rows: ln-linear interpolation. Outside: the end segment's exponential continued
  // (below the table offset_m < 0 with segment 0; above it offset_m >= 0 with the last segment).
  const double density =
      m_density_kg_m3[at.row] * std::exp(m_log_density_slope_per_m[at.segment] * at.offset_m);
  if (!std::isfinite(density))
    throw input_error("table atmosphere: altitude " + number_text(altitude_m) +
                      " m is so far outside the table (" + number_text(m_altitude_m.front()) +
                      " m to " + number_text(m_altitude_m.back()) +
                      " m) that the extrapolated density overflows");
  return density;
}

double table_atmosphere::density(double altitude_m) const {
  return density_at(locate(altitude_m), altitude_m);
}

atmosphere_sample table_atmosphere::sample(double altitude_m) const {
  const position at = locate(altitude_m);
  atmosphere_sample out;
  out.density_kg_m3 = density_at(at, altitude_m);
  if (has_temperature()) {
    // Temperature is held at the end value outside the rows: only a segment that contains the
    // altitude contributes a slope.
    const bool inside = altitude_m >= m_altitude_m.front() && at.row < m_altitude_m.size() - 1;
    const double temperature_k =
        m_temperature_k[at.row] +
        (inside ? m_temperature_slope_k_per_m[at.segment] * at.offset_m : 0.0);
    out.temperature_k = temperature_k;
    out.pressure_pa = out.density_kg_m3 * gas_constant_j_kg_k * temperature_k;
    out.speed_of_sound_m_s = std::sqrt(heat_capacity_ratio * gas_constant_j_kg_k * temperature_k);
  }
  return out;
}

altitude_range table_atmosphere::valid_range() const {
  return {.lower_m = m_altitude_m.front(), .upper_m = m_altitude_m.back()};
}

}  // namespace reentry
