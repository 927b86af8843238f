#include "core/atmosphere/thesis_atmosphere.hpp"

#include <array>
#include <cmath>
#include <string>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/number_text.hpp"
#include "core/units.hpp"

namespace reentry {
namespace {

// DEN.DAT as printed in Figure 15 of the thesis.
constexpr std::array<thesis_density_layer, 10> k_den_dat{{
    {328000., -326.697, 2.151515E-003, 9.09481101E-010, 28.88},
    {295000., -257.121, 1.939394E-003, 6.2410999E-009, 28.96},
    {262000., 315., 0., 4.216025E-008, 28.96},
    {207000., 958.091, -2.454545E-003, 4.1810209E-007, 28.96},
    {172000., 674.743, -1.085714E-003, 1.501661E-006, 28.96},
    {154000., 488., 0., 2.964053E-006, 28.96},
    {98000., 265.25, 1.446428E-003, 3.685933E-005, 28.96},
    {66000., 354.9375, 5.3125E-004, 1.75977E-004, 28.96},
    {36000., 390., 0., 7.37768E-004, 28.96},
    {0., 528., -3.833333E-003, 2.377E-003, 28.96},
}};

// DEN writes the constant of the exponent as K = g0 / (49621.3 * 2 / MW), i.e. g0 / (2 R) with the
// gas constant R = 49621.3 / MW [ft2/(s2 degR)].
constexpr double k_gas_constant_numerator = 49621.3;
// Ratio of specific heats of air, 1.40 (U.S. Standard Atmosphere 1962, Table I constants).
constexpr double k_ratio_of_specific_heats = 1.4;

const thesis_density_layer& layer_for(double z_ft, std::span<const thesis_density_layer> layers) {
  for (const auto& layer : layers) {
    if (layer.base_altitude_ft <= z_ft)
      return layer;
  }
  return layers.back();
}

// The row's constants of thesis_density_slug_ft3's equation, each written as that function writes
// it, so the prepared equation (detail::prepared_density_slug_ft3) rounds exactly as DEN does.
detail::thesis_prepared_layer prepare(const thesis_density_layer& layer) {
  const double re = thesis_program::earth_radius_ft;
  const double z1 = layer.base_altitude_ft;
  const double p = layer.p_degR;
  const double q = layer.q_degR_per_ft;
  detail::thesis_prepared_layer out{};
  out.base_altitude_ft = z1;
  out.p_degR = p;
  out.q_degR_per_ft = q;
  out.base_density_slug_ft3 = layer.base_density_slug_ft3;
  out.k = thesis_program::standard_gravity_ft_s2 /
          (k_gas_constant_numerator * 2.0 / layer.molecular_weight);
  out.a1 = 1.0 + z1 / re;
  out.a3 = 1.0 / (q * q - 2.0 * q * p / re + (p / re) * (p / re));
  out.t1 = p + q * z1;
  out.gradient = q - 2.0 * p / re;
  out.re_a1 = re * out.a1;  // re * a1 * a2 groups as (re * a1) * a2
  out.gas_constant_si =
      k_gas_constant_numerator / layer.molecular_weight * units::ft2 / units::rankine;
  return out;
}

}  // namespace

double detail::thesis_curve_fit_slug_ft3(double z_ft) {
  return 5.11482 * std::pow(10.0, 2.88e15 * std::pow(z_ft, -2.7) - 13.289);
}

std::span<const thesis_density_layer> builtin_den_dat() {
  return k_den_dat;
}

void validate_den_table(std::span<const thesis_density_layer> layers) {
  if (layers.empty())
    throw input_error("DEN table has no rows; expected layers down to 0 ft");
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const auto& l = layers[i];
    const std::string row = "DEN row " + std::to_string(i + 1) + ": ";
    if (!std::isfinite(l.base_altitude_ft) || !std::isfinite(l.p_degR) ||
        !std::isfinite(l.q_degR_per_ft) || !std::isfinite(l.base_density_slug_ft3) ||
        !std::isfinite(l.molecular_weight)) {
      throw input_error(row + "a constant is not finite");
    }
    if (l.base_density_slug_ft3 <= 0.0) {
      throw input_error(row + "base density " + number_text(l.base_density_slug_ft3) +
                        " must be positive");
    }
    if (l.molecular_weight <= 0.0) {
      throw input_error(row + "molecular weight " + number_text(l.molecular_weight) +
                        " must be positive");
    }
    if (l.p_degR + l.q_degR_per_ft * l.base_altitude_ft <= 0.0) {
      throw input_error(row + "temperature p + q z at the layer base must be positive");
    }
    if (i > 0 && !(l.base_altitude_ft < layers[i - 1].base_altitude_ft)) {
      throw input_error(row + "base altitude " + number_text(l.base_altitude_ft) +
                        " ft is not below the previous row's " +
                        number_text(layers[i - 1].base_altitude_ft) + " ft; rows must descend");
    }
  }
  if (layers.back().base_altitude_ft > 0.0) {
    throw input_error("DEN table: the last row's base altitude " +
                      number_text(layers.back().base_altitude_ft) +
                      " ft is above 0 ft; expected layers down to sea level");
  }
}

double thesis_density_slug_ft3(double z2, std::span<const thesis_density_layer> layers) {
  if (z2 > thesis_curve_fit_altitude_ft)
    return detail::thesis_curve_fit_slug_ft3(z2);
  const auto& layer = layer_for(z2, layers);
  const double re = thesis_program::earth_radius_ft;
  const double z1 = layer.base_altitude_ft;
  const double p = layer.p_degR;
  const double q = layer.q_degR_per_ft;
  // Thesis Chapter 2, the "complex integration equation" (Appendix A's final solution), written
  // with the same groupings as DEN: k = g0/(2R), a3 = 1/(q^2 - 2qp/RE + (p/RE)^2).
  const double k = thesis_program::standard_gravity_ft_s2 /
                   (k_gas_constant_numerator * 2.0 / layer.molecular_weight);
  const double a1 = 1.0 + z1 / re;
  const double a2 = 1.0 + z2 / re;
  const double a3 = 1.0 / (q * q - 2.0 * q * p / re + (p / re) * (p / re));
  const double t1 = p + q * z1;
  const double t2 = p + q * z2;
  const double log_term = q * std::log((a1 / a2) * (a1 / a2) * (t2 / t1) * (t2 / t1));
  const double linear_term = (z1 - z2) * (q - 2.0 * p / re) / (re * a1 * a2);
  return layer.base_density_slug_ft3 * (t1 / t2) * std::exp(-k * (log_term + linear_term) * a3);
}

double thesis_temperature_degR(double z_ft, std::span<const thesis_density_layer> layers) {
  const auto& layer = layer_for(z_ft, layers);
  return layer.p_degR + layer.q_degR_per_ft * z_ft;
}

thesis_atmosphere::thesis_atmosphere()
    : thesis_atmosphere(std::vector<thesis_density_layer>(k_den_dat.begin(), k_den_dat.end())) {}

thesis_atmosphere::thesis_atmosphere(std::vector<thesis_density_layer> layers) {
  validate_den_table(layers);
  m_layers.reserve(layers.size());
  for (const auto& layer : layers)
    m_layers.push_back(prepare(layer));
  // The fit's logarithmic slope at the top: d ln(rho)/dz = ln(10) * 2.88e15 * (-2.7) z^-3.7.
  const double z = thesis_valid_top_ft;
  m_top_density_slug_ft3 = detail::thesis_curve_fit_slug_ft3(z);
  m_top_scale_height_ft = 1.0 / (std::log(10.0) * 2.88e15 * 2.7 * std::pow(z, -3.7));
}

atmosphere_sample thesis_atmosphere::sample(double altitude_m) const {
  const double z_ft = altitude_m / units::ft;
  const piece p = piece_at_ft(z_ft);
  const detail::thesis_prepared_layer* layer = p.row;
  atmosphere_sample out;
  out.density_kg_m3 = density_slug_ft3(z_ft, p) * units::slug_per_ft3;
  // The temperature of the layer the density came from: defined up to 360,000 ft.
  if (layer && z_ft <= thesis_curve_fit_altitude_ft) {
    const double t_degR = layer->p_degR + layer->q_degR_per_ft * z_ft;
    const double t_k = t_degR * units::rankine;
    out.temperature_k = t_k;
    out.pressure_pa = out.density_kg_m3 * layer->gas_constant_si * t_k;
    out.speed_of_sound_m_s = std::sqrt(k_ratio_of_specific_heats * layer->gas_constant_si * t_k);
  }
  return out;
}

altitude_range thesis_atmosphere::valid_range() const {
  return {0.0, thesis_valid_top_ft * units::ft};
}

std::vector<double> thesis_atmosphere::breakpoints_m() const {
  std::vector<double> out;
  for (auto it = m_layers.rbegin(); it != m_layers.rend(); ++it) {
    if (it->base_altitude_ft > 0.0)
      out.push_back(it->base_altitude_ft * units::ft);
  }
  out.push_back(thesis_curve_fit_altitude_ft * units::ft);
  out.push_back(thesis_valid_top_ft * units::ft);
  return out;
}

std::vector<double> thesis_atmosphere::jumps_m() const {
  std::vector<double> out = breakpoints_m();
  out.pop_back();  // the top, a kink only
  return out;
}

}  // namespace reentry
