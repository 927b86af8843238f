#pragma once
// The thesis's atmosphere (Moss 1991, Chapter 2 "Modeling the atmosphere", Appendix A, and the
// DEN subroutine of REEN.FOR, Appendix C): the 1962 U.S. Standard Atmosphere represented by layers
// of linear temperature T = p + q z in which the hydrostatic equation with inverse-square gravity
// is integrated exactly (the "complex integration equation"), and above 360,000 ft a curve fit in
// z^-2.7. The layer constants are the file DEN.DAT (Figure 15), in the program's English units.
#include <span>
#include <vector>

#include "core/atmosphere/atmosphere.hpp"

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

}  // namespace detail

// The same as an atmosphere_model in SI. Temperature, pressure (rho R T) and speed of sound
// (sqrt(1.4 R T)) up to 360,000 ft, where the layers define a temperature; density only above.
// Above 500,000 ft, where the thesis's fit stops falling (it tends to a constant), the density is
// continued exponentially with the fit's own scale height at 500,000 ft.
class thesis_atmosphere final : public atmosphere_model {
 public:
  thesis_atmosphere();  // the built-in DEN.DAT
  explicit thesis_atmosphere(std::vector<thesis_density_layer> layers);

  [[nodiscard]] atmosphere_sample sample(double altitude_m) const override;
  [[nodiscard]] double density(double altitude_m) const override;
  [[nodiscard]] std::string name() const override { return "thesis"; }
  [[nodiscard]] altitude_range valid_range() const override;
  [[nodiscard]] std::vector<double> breakpoints_m() const override;
  // Each DEN.DAT row's equation, the curve fit and the exponential above 500,000 ft continued
  // past their ends (thesis_density_slug_ft3 on a one-row table gives the same for a row).
  [[nodiscard]] double density_continued(double altitude_m, double layer_altitude_m) const override;
  [[nodiscard]] bool continues_layers() const override { return true; }

 private:
  // The density [slug/ft3] at z_ft by the piece (a row, the fit, the exponential above) that
  // holds layer_z_ft, and the row it came from (null for the fit and above).
  [[nodiscard]] double density_slug_ft3(double z_ft, double layer_z_ft,
                                        const detail::thesis_prepared_layer*& layer) const;

  std::vector<detail::thesis_prepared_layer> m_layers;
  double m_top_density_slug_ft3;  // the fit at 500,000 ft
  double m_top_scale_height_ft;   // -rho / (drho/dz) of the fit at 500,000 ft
};

}  // namespace reentry
