#pragma once
// The units of what the commands write for people and spreadsheets: `--units si|english` (the
// text summaries and tables, and the CSV columns, whose names carry the unit: altitude_m or
// altitude_ft). JSON is always SI with the unit in every key, whatever --units says, so a
// script reads one set of keys (docs/units.md, "Output units"). This is the one table of the
// output units; run, sweep, corridor and montecarlo (and reentry_plot, from the column names)
// follow it.
#include <string>
#include <string_view>

#include "core/units.hpp"

namespace reentry::io {

// The kinds of dimensional output that change with --units. Angles (deg), times (s), loads (g)
// and Mach numbers are the same in both. (Masses are lbm, not the slug of the thesis's densities:
// a propellant's mass is given in pounds.)
enum class output_quantity {
  length,     // altitudes and short distances: m / ft
  distance,   // long distances (downrange, crossrange, footprint axes): m / nmi
  speed,      // m/s / ft/s
  density,    // kg/m3 / slug/ft3
  pressure,   // Pa / lbf/ft2
  area,       // m2 / ft2
  heat_flux,  // W/m2 / BTU/(ft2 s)
  heat_load,  // J/m2 / BTU/ft2
  energy,     // J / ft lbf
  force,      // N / lbf
  mass,       // kg / lbm
  mass_flow,  // kg/s / lbm/s
};

struct output_unit {
  std::string_view column;  // the suffix of a CSV column: "ft", "btu_ft2_s"
  std::string_view text;    // as printed after a number: "ft", "BTU/(ft2 s)"
  double size;              // in SI: a value in SI / size is the value in this unit
};

// The sizes of the English units in SI, NIST SP 811 (2008), Appendix B.8: ft = 0.3048 m and
// nmi = 1852 m exactly, lbf = lbm g0 = 4.4482216152605 N exactly (core/units.hpp), and the
// International Table BTU, 1055.05585262 J exactly (B.8's "British thermal unit_IT",
// 1.055 056 E+03 J; by definition 1 cal_IT = 4.1868 J and 1 BTU_IT = 1 cal_IT/(g degC) x 1 lbm
// x 1 degF, 5th International Conference on the Properties of Steam, 1956).
namespace output_sizes {
inline constexpr double btu = 1055.05585262;               // [J]
inline constexpr double btu_per_ft2 = btu / units::ft2;    // [J/m2]: 11356.526682226975
inline constexpr double btu_per_ft2_s = btu / units::ft2;  // [W/m2]: 11356.526682226975
inline constexpr double ft_lbf = units::ft * units::lbf;   // [J]: 1.3558179483314004
}  // namespace output_sizes

constexpr output_unit english_unit(output_quantity q) {
  switch (q) {
    case output_quantity::length:
      return {"ft", "ft", units::ft};
    case output_quantity::distance:
      return {"nmi", "nmi", units::nmi};
    case output_quantity::speed:
      return {"ft_s", "ft/s", units::ft_per_s};
    case output_quantity::density:
      return {"slug_ft3", "slug/ft3", units::slug_per_ft3};
    case output_quantity::pressure:
      return {"lbf_ft2", "lbf/ft2", units::lbf / units::ft2};
    case output_quantity::area:
      return {"ft2", "ft2", units::ft2};
    case output_quantity::heat_flux:
      return {"btu_ft2_s", "BTU/(ft2 s)", output_sizes::btu_per_ft2_s};
    case output_quantity::heat_load:
      return {"btu_ft2", "BTU/ft2", output_sizes::btu_per_ft2};
    case output_quantity::energy:
      return {"ft_lbf", "ft lbf", output_sizes::ft_lbf};
    case output_quantity::force:
      return {"lbf", "lbf", units::lbf};
    case output_quantity::mass:
      return {"lbm", "lbm", units::lbm};
    case output_quantity::mass_flow:
      return {"lbm_s", "lbm/s", units::lbm};
  }
  return {"", "", 1.0};
}

constexpr output_unit si_unit(output_quantity q) {
  switch (q) {
    case output_quantity::length:
    case output_quantity::distance:
      return {"m", "m", 1.0};
    case output_quantity::speed:
      return {"m_s", "m/s", 1.0};
    case output_quantity::density:
      return {"kg_m3", "kg/m3", 1.0};
    case output_quantity::pressure:
      return {"pa", "Pa", 1.0};
    case output_quantity::area:
      return {"m2", "m2", 1.0};
    case output_quantity::heat_flux:
      return {"w_m2", "W/m2", 1.0};
    case output_quantity::heat_load:
      return {"j_m2", "J/m2", 1.0};
    case output_quantity::energy:
      return {"j", "J", 1.0};
    case output_quantity::force:
      return {"n", "N", 1.0};
    case output_quantity::mass:
      return {"kg", "kg", 1.0};
    case output_quantity::mass_flow:
      return {"kg_s", "kg/s", 1.0};
  }
  return {"", "", 1.0};
}

// SI (the default) or English output.
struct output_units {
  bool english = false;

  [[nodiscard]] constexpr output_unit unit(output_quantity q) const {
    return english ? english_unit(q) : si_unit(q);
  }
  // A value in SI in this system's unit of q.
  [[nodiscard]] constexpr double value(output_quantity q, double value_in_si) const {
    return value_in_si / unit(q).size;
  }
  // A column's name: the stem and the unit's suffix ("altitude" -> "altitude_ft").
  [[nodiscard]] std::string column(std::string_view stem, output_quantity q) const {
    return std::string(stem) + "_" + std::string(unit(q).column);
  }
};

// The system of a --units value: "si" or "english"; anything else an input_error naming the
// option and what it accepts.
output_units output_units_named(std::string_view name);

}  // namespace reentry::io
