#pragma once
// The U.S. Standard Atmosphere, 1976 (NOAA/NASA/USAF, NOAA-S/T 76-1562, also NASA-TM-X-74335),
// -5 km to 1000 km geometric altitude, built from the standard's defining equations:
//   * below 86 km: the seven geopotential layers of Table 4 (eqs. 18, 33a/b, 42, 50), with the
//     Table 8 molecular-weight ratio M/M0 turning T_M into kinetic temperature from 80 to 86 km;
//   * from 86 km: the four kinetic-temperature segments of Table 5 (eqs. 25-32) and the number
//     densities of N2, O, O2, Ar, He and H from the standard's diffusion equations (Tables 2, 6,
//     7, 9), integrated once in the constructor onto a 1 km grid (0.25 km from 100 to 110 km) and
//     read back by cubic Hermite interpolation in log density and log number density
//     (docs/atmosphere-us1976.md).
// Outside the standard's range (docs/atmosphere-us1976.md, tested in test_us1976.cpp):
//   * below -5 km the lowest layer's equations continue, down to -100 km; below -100 km the
//     sample is the one at -100 km (the geopotential conversion is singular at -r0, and nothing
//     real is there);
//   * above 1000 km density and number density fall exponentially with their 1000 km scale
//     heights, temperature is held at its 1000 km value, pressure = n k T;
//   * a NaN altitude throws input_error.
#include <array>
#include <string>
#include <vector>

#include "core/atmosphere/atmosphere.hpp"

namespace reentry {

class us1976_atmosphere final : public atmosphere_model {
 public:
  // Integrates the 86-1000 km diffusion equations (about 2 ms); build one and share it.
  us1976_atmosphere();

  // Density, kinetic temperature, pressure at every altitude; speed of sound up to 86 km only
  // (the standard defines it no higher). Throws input_error for NaN.
  [[nodiscard]] atmosphere_sample sample(double altitude_m) const override;
  // Without the Table 8 ratio, the speed of sound or, above 86 km, the temperature and the
  // number density that sample() computes besides.
  [[nodiscard]] double density(double altitude_m) const override;
  [[nodiscard]] std::string name() const override { return "us1976"; }
  // [-5 km, 1000 km], the standard's tables.
  [[nodiscard]] altitude_range valid_range() const override;
  // Geometric altitudes where a derivative (or, at 86 and 150 km, a value) jumps: the -100 km
  // floor, the six layer bases from 11 km' up, 80 km (M/M0 starts), 86 km (the two halves of the
  // standard meet), 91, 100 (N2 changes mean molecular weight), 110, 120, 150 (hydrogen starts),
  // 500 (the hydrogen flux integral ends) and 1000 km (extrapolation starts). Ascending.
  [[nodiscard]] std::vector<double> breakpoints_m() const override;

 private:
  struct lower_layer {
    double base_geopotential_m;  // H_b [m']
    double lapse_k_per_m;        // L_M,b [K/m']
    double base_temperature_k;   // T_M,b
    double base_pressure_pa;     // P_b
    double exponent;             // g0' M0 / (R* L_M,b), or g0' M0 / (R* T_M,b) [1/m'] if L = 0
  };

  // One interval of the upper grid (1 km; 0.25 km from 100 to 110 km): log values at both ends and
  // their derivatives with respect to altitude times the interval length, one-sided so that kinks
  // and the 150 km step sit on grid nodes.
  struct upper_interval {
    double ln_density0, ln_density1, ln_density_slope0, ln_density_slope1;
    double ln_number0, ln_number1, ln_number_slope0, ln_number_slope1;
  };

  // Below 86 km: the layer equations at max(altitude, -100 km).
  struct lower_air {
    double altitude_m;               // after the -100 km floor
    double molecular_temperature_k;  // T_M
    double pressure_pa;
    double density_kg_m3;
  };
  // The grid interval an altitude in (86 km, 1000 km] falls in, and where in it (0 to 1).
  struct upper_position {
    const upper_interval* interval;
    double t;
  };

  [[nodiscard]] lower_air lower(double altitude_m) const;
  [[nodiscard]] upper_position upper(double altitude_m) const;
  [[nodiscard]] static double upper_density(const upper_position& at);
  [[nodiscard]] double density_above_top(double altitude_m) const;  // above 1000 km
  [[nodiscard]] atmosphere_sample sample_lower(double altitude_m) const;
  [[nodiscard]] atmosphere_sample sample_upper(double altitude_m) const;

  std::array<lower_layer, 7> m_layers{};
  std::vector<upper_interval> m_upper;        // 944 intervals, 86 km up to 1000 km
  double m_top_temperature_k = 0.0;           // kinetic temperature at 1000 km
  double m_top_density_scale_height_m = 0.0;  // -1 / (d ln rho / dz) at 1000 km
  double m_top_number_scale_height_m = 0.0;   // -1 / (d ln n / dz) at 1000 km
};

namespace detail {

// The standard's upper atmosphere at one altitude, straight from the integration (no grid).
struct us1976_upper_point {
  double altitude_m = 0.0;
  // N2, O, O2, Ar, He, H [1/m3]
  std::array<double, 6> number_density_m3{};
  double temperature_k = 0.0;
  double density_kg_m3 = 0.0;
  double pressure_pa = 0.0;
};

// Integrates the diffusion equations from 86 km with fourth-order Runge-Kutta steps of at most
// `max_step_m`, stopping exactly at each of `altitudes_m` (ascending, within [86 km, 1000 km]).
// Slow (the constructor's grid exists so that sample() never does this); for tests and tools.
// Throws input_error for altitudes out of order or out of range, or a step that is not positive.
std::vector<us1976_upper_point> us1976_upper_profile(const std::vector<double>& altitudes_m,
                                                     double max_step_m);

}  // namespace detail

}  // namespace reentry
