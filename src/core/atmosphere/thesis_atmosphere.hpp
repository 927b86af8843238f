#pragma once
// The thesis's atmosphere (Moss 1991, Chapter 2 "Modeling the atmosphere", Appendix A, and the
// DEN subroutine of REEN.FOR, Appendix C): the 1962 U.S. Standard Atmosphere represented by layers
// of linear temperature T = p + q z in which the hydrostatic equation with inverse-square gravity
// is integrated exactly (the "complex integration equation"), and above 360,000 ft a curve fit in
// z^-2.7. The layer constants are the file DEN.DAT (Figure 15), in the program's English units.
#include <cmath>
#include <span>
#include <vector>

#include "core/atmosphere/atmosphere.hpp"
#include "core/constants.hpp"
#include "core/units.hpp"

namespace reentry {

// One row of DEN.DAT.
struct thesis_density_layer {
  double base_altitude_ft;       // z1, the bottom of the layer
  double p_degR;                 // T = p + q z with z the altitude [ft]
  double q_degR_per_ft;          //
  double base_density_slug_ft3;  // rho1, the density at z1
  double molecular_weight;       // kg/kmol; the gas constant is 49621.3 / molecular_weight
};

// The built-in copy of DEN.DAT, Figure 15, rows by descending base altitude.
std::span<const thesis_density_layer> builtin_den_dat();

// Throws input_error (naming the row, 1-based) unless the rows are by strictly descending base
// altitude with the last base at or below 0 ft, and every constant is finite with rho1 > 0,
// molecular weight > 0 and p + q z1 > 0 (a positive temperature at the layer base).
void validate_den_table(std::span<const thesis_density_layer> layers);

// Above this altitude DEN uses the z^-2.7 curve fit instead of the layers.
inline constexpr double thesis_curve_fit_altitude_ft = 360000.0;
// The thesis calls the combined curve "adequate through 500,000 ft".
inline constexpr double thesis_valid_top_ft = 500000.0;

// DEN exactly as the 1991 program computes it (with the loop label on its READ, where the OCR'd
// listing lost it): the first layer, in file order, whose base is at or below z; below the last
// base, the last layer's equation continued downward (the original read past the end of DEN.DAT).
// Above 360,000 ft: rho = 5.11482 * 10^(2.88e15 z^-2.7 - 13.289). [slug/ft3]
double thesis_density_slug_ft3(double altitude_ft, std::span<const thesis_density_layer> layers);

// The layer temperature p + q z [degR]; only defined at or below 360,000 ft.
double thesis_temperature_degR(double altitude_ft, std::span<const thesis_density_layer> layers);

namespace detail {

// A DEN.DAT row with the parts of DEN's equation that depend on the row alone computed once, in
// the same way DEN computes them per call, so a call pays only for the altitude-dependent parts
// and gets the same bits.
struct thesis_prepared_layer {
  double base_altitude_ft;       // z1
  double p_degR, q_degR_per_ft;  // T = p + q z
  double base_density_slug_ft3;  // rho1
  double k;                      // g0 / (2 R)
  double a1;                     // 1 + z1 / RE
  double a3;                     // 1 / (q^2 - 2 q p / RE + (p / RE)^2)
  double t1;                     // p + q z1
  double gradient;               // q - 2 p / RE
  double re_a1;                  // RE a1
  double gas_constant_si;        // R [J/(kg K)]
};

// thesis_density_slug_ft3's layer equation with the row's constants prepared: the same
// operations on the same operands in the same order, so the same bits (tests/unit/
// test_atmosphere_density.cpp compares the two on a grid), for a logarithm, an exponential and
// five divisions a call instead of twelve.
inline double prepared_density_slug_ft3(const thesis_prepared_layer& l, double z2) {
  const double a2 = 1.0 + z2 / thesis_program::earth_radius_ft;
  const double t2 = l.p_degR + l.q_degR_per_ft * z2;
  // An isothermal row (q = 0; 3 of DEN.DAT's 10) needs no logarithm: its term is 0 either way.
  const double log_term =
      l.q_degR_per_ft == 0.0
          ? 0.0
          : l.q_degR_per_ft * std::log((l.a1 / a2) * (l.a1 / a2) * (t2 / l.t1) * (t2 / l.t1));
  const double linear_term = (l.base_altitude_ft - z2) * l.gradient / (l.re_a1 * a2);
  return l.base_density_slug_ft3 * (l.t1 / t2) * std::exp(-l.k * (log_term + linear_term) * l.a3);
}

// Above 360,000 ft: rho = 5.11482 * 10^(2.88e15 z^-2.7 - 13.289) [slug/ft3].
double thesis_curve_fit_slug_ft3(double z_ft);

}  // namespace detail

// The same as an atmosphere_model in SI. Temperature, pressure (rho R T) and speed of sound
// (sqrt(1.4 R T)) up to 360,000 ft, where the layers define a temperature; density only above.
// Above 500,000 ft, where the thesis's fit stops falling (it tends to a constant), the density is
// continued exponentially with the fit's own scale height at 500,000 ft.
class thesis_atmosphere final : public atmosphere_model {
 public:
  thesis_atmosphere();  // the built-in DEN.DAT
  explicit thesis_atmosphere(std::vector<thesis_density_layer> layers);

  // The piece of the model that holds an altitude: a DEN.DAT row, the curve fit (row null) or the
  // exponential above 500,000 ft (row null, above_top): what density_continued continues.
  struct piece {
    const detail::thesis_prepared_layer* row;
    bool above_top;
  };

  [[nodiscard]] atmosphere_sample sample(double altitude_m) const override;
  // density() and density_continued() are inline, so that a caller holding the concrete type
  // (the equations of motion specialised on the model, core/entry/motion.hpp) pays no call.
  [[nodiscard]] double density(double altitude_m) const override {
    const double z_ft = altitude_m / units::ft;
    return density_slug_ft3(z_ft, piece_at_ft(z_ft)) * units::slug_per_ft3;
  }
  [[nodiscard]] std::string name() const override { return "thesis"; }
  [[nodiscard]] altitude_range valid_range() const override;
  [[nodiscard]] std::vector<double> breakpoints_m() const override;
  // Every breakpoint but the top: DEN.DAT's layers do not meet (the density falls by up to 0.55%
  // across a base), nor do the table and the curve fit at 360,000 ft (3.1%); the exponential
  // above 500,000 ft starts with the fit's value and slope.
  [[nodiscard]] std::vector<double> jumps_m() const override;
  // Each DEN.DAT row's equation, the curve fit and the exponential above 500,000 ft continued
  // past their ends (thesis_density_slug_ft3 on a one-row table gives the same for a row).
  [[nodiscard]] double density_continued(double altitude_m,
                                         double layer_altitude_m) const override {
    return continued_density(altitude_m, piece_at(layer_altitude_m));
  }
  [[nodiscard]] bool continues_layers() const override { return true; }

  // The piece that holds layer_altitude_m, found once for the many calls of a step.
  [[nodiscard]] piece piece_at(double layer_altitude_m) const {
    return piece_at_ft(layer_altitude_m / units::ft);
  }
  // density_continued(altitude_m, layer_altitude_m) with the piece found by piece_at: the same
  // bits.
  [[nodiscard]] double continued_density(double altitude_m, piece p) const {
    const double rho = density_slug_ft3(altitude_m / units::ft, p) * units::slug_per_ft3;
    // A row continued far enough to reach T <= 0 (thousands of feet past its end; a step past a
    // base goes a few hundred) has no usable value.
    return std::isfinite(rho) && rho > 0.0 ? rho : density(altitude_m);
  }

 private:
  [[nodiscard]] piece piece_at_ft(double z_ft) const {
    if (z_ft > thesis_valid_top_ft)
      return {nullptr, true};
    if (z_ft > thesis_curve_fit_altitude_ft)
      return {nullptr, false};
    // DEN's search (thesis_density_slug_ft3): the first row, in file order, whose base is at or
    // below z; else the last row, continued downward.
    for (const auto& l : m_layers) {
      if (l.base_altitude_ft <= z_ft)
        return {&l, false};
    }
    return {&m_layers.back(), false};
  }
  // The density [slug/ft3] at z_ft by a piece.
  [[nodiscard]] double density_slug_ft3(double z_ft, piece p) const {
    if (p.row)
      return detail::prepared_density_slug_ft3(*p.row, z_ft);
    if (p.above_top)
      return m_top_density_slug_ft3 *
             std::exp(-(z_ft - thesis_valid_top_ft) / m_top_scale_height_ft);
    return detail::thesis_curve_fit_slug_ft3(z_ft);
  }

  std::vector<detail::thesis_prepared_layer> m_layers;
  double m_top_density_slug_ft3;  // the fit at 500,000 ft
  double m_top_scale_height_ft;   // -rho / (drho/dz) of the fit at 500,000 ft
};

}  // namespace reentry
