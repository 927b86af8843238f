#pragma once
// The `table` atmosphere: a user's profile of density (and optionally temperature) against
// geometric altitude, given as rows. The io layer reads it from CSV (io/atmosphere_table_csv.hpp);
// this class only sees SI values. Behaviour, formats and errors: docs/atmosphere-table.md.
//
// Between rows
//   density      is interpolated linearly in ln(rho), i.e. as an exponential with the scale
//                height of that segment. An exponential profile is therefore reproduced exactly,
//                and density stays positive (linear interpolation in rho would not do either).
//   temperature  is interpolated linearly.
//   pressure     = rho R T and speed of sound = sqrt(gamma R T), from the interpolated rho and T,
//                only when the table has temperatures; otherwise both are absent (std::nullopt).
// Outside the rows (below the first, above the last)
//   density      continues the end segment's exponential (its scale height), so it keeps falling
//                above the table instead of freezing at the last value, which would leave a
//                vehicle in a constant-density layer forever;
//   temperature  is held at the end row's value (a table carries no lapse rate to continue).
// valid_range() is [first row, last row]; breakpoints_m() are the row altitudes, where the
// interpolant's slope jumps.
#include <cstddef>
#include <vector>

#include "core/atmosphere/atmosphere.hpp"

namespace reentry {

class table_atmosphere final : public atmosphere_model {
 public:
  // Specific gas constant of sea-level air, R*/M0, from the adopted constants of the U.S.
  // Standard Atmosphere, 1976 (NOAA-S/T 76-1562, Table 2): R* = 8314.32 J/(kmol K),
  // M0 = 28.9644 kg/kmol. Written as the ratio so it is exactly the standard's value,
  // 287.05307 J/(kg K). (ISO 2533:1975 and ICAO Doc 7488 state 287.05287, 7e-7 lower.)
  static constexpr double gas_constant_j_kg_k = 8314.32 / 28.9644;
  // Ratio of specific heats of air, gamma = 1.40 (same Table 2), in the standard's speed of
  // sound C_s = sqrt(gamma R* T / M0).
  static constexpr double heat_capacity_ratio = 1.4;

  // The largest values a row may hold, so that every quantity derived from them (pressure, the
  // speed of sound, a dynamic pressure, an extrapolation) stays a finite double: a density of
  // liquid water (no atmosphere is denser: Venus's surface has 65 kg/m3) and ten times the
  // hottest thermosphere (the U.S. Standard Atmosphere 1976 tends to 1,000 K above 500 km; the
  // exospheric temperature stays under about 2,000 K even at the most active sun).
  static constexpr double max_density_kg_m3 = 1000.0;
  static constexpr double max_temperature_k = 20000.0;

  // Throws input_error, naming the row index and the value, unless: at least 2 rows; the vectors
  // have the same length (temperature_k may be empty: the table has no temperature); altitudes
  // finite and strictly increasing; densities finite, > 0 and at most max_density_kg_m3;
  // temperatures finite, > 0 and at most max_temperature_k.
  table_atmosphere(std::vector<double> altitude_m, std::vector<double> density_kg_m3,
                   std::vector<double> temperature_k = {});

  // O(log n): one binary search over the rows. Throws input_error for a NaN altitude, or when an
  // extrapolation far outside the rows leaves the range of double.
  [[nodiscard]] atmosphere_sample sample(double altitude_m) const override;
  [[nodiscard]] double density(double altitude_m) const override;
  [[nodiscard]] std::string name() const override { return "table"; }
  [[nodiscard]] altitude_range valid_range() const override;
  [[nodiscard]] std::vector<double> breakpoints_m() const override { return m_altitude_m; }

  [[nodiscard]] std::size_t row_count() const { return m_altitude_m.size(); }
  [[nodiscard]] bool has_temperature() const { return !m_temperature_k.empty(); }
  [[nodiscard]] const std::vector<double>& altitude_m() const { return m_altitude_m; }
  [[nodiscard]] const std::vector<double>& density_kg_m3() const { return m_density_kg_m3; }
  // Empty when the table has no temperature.
  [[nodiscard]] const std::vector<double>& temperature_k() const { return m_temperature_k; }

 private:
  std::vector<double> m_altitude_m;
  std::vector<double> m_density_kg_m3;
  std::vector<double> m_temperature_k;  // empty, or one per row
  // d(ln rho)/dh of segment i (rows i, i+1) [1/m]; -1 / scale height. Precomputed so a sample
  // costs one exp and no log.
  std::vector<double> m_log_density_slope_per_m;
  // dT/dh of segment i [K/m]; empty when the table has no temperature.
  std::vector<double> m_temperature_slope_k_per_m;

  // The row at or below an altitude, its segment, and the offset from the row.
  struct position {
    std::size_t row, segment;
    double offset_m;
  };
  [[nodiscard]] position locate(double altitude_m) const;
  [[nodiscard]] double density_at(const position& at, double altitude_m) const;
};

}  // namespace reentry
