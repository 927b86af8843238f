#include "core/atmosphere/us1976.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include "core/error.hpp"

// References: NOAA/NASA/USAF, U.S. Standard Atmosphere, 1976, NOAA-S/T 76-1562 ("the standard"),
// Part 1. Table and equation numbers are the standard's:
//   Table 2  the defining constants of all three categories: g0, r0, R*, k, N_A, P0, T0, gamma,
//            the molecular weights, a_i, b_i, K_7, n(O) at 86 km, n(H) at 500 km, phi, T9, T_inf
//            and the flux coefficients Q_i, q_i, U_i, u_i, W_i, w_i
//   Table 3  sea-level composition; M0 = 28.9644 kg/kmol
//   Table 4  geopotential layer bases H_b and molecular-scale temperature gradients L_M,b
//   Table 5  the kinetic-temperature segments above 86 km (eqs. 25-32)
//   Table 6  thermal-diffusion factors alpha_i (and a_i, b_i)
//   Table 7  the flux coefficients by species
//   Table 8  M/M0 from 80 to 86 km, every 0.5 km
//   Table 9  number densities at 86 km (derived in Appendix A)
// From 86 km each species i obeys n_i = n_i,7 (T7 / T) exp(-integral from 86 km of f_i dZ), with
//   f_i = g / (R* T) D_i / (D_i + K) (M_i + M K / D_i + alpha_i R* (dT/dZ) / g) + v_i / (D_i + K),
// D_i = a_i (T / 273.15)^b_i / n, K the eddy-diffusion coefficient, v_i / (D_i + K) the empirical
// flux term, and N2 mixed with M = M0 up to 100 km and M(N2) above; hydrogen has its own
// flux equation from 150 km. Which gases make the background n of each D_i, and which mean
// molecular weight M enters the mixing term above 100 km, follow S. S. Pietrobon's
// implementation of the standard (ussa1976.pas, 1999, distributed with Public Domain
// Aeronautical Software); with them this integration reproduces the standard's Table VIII to
// one unit in its fourth printed digit (tests/validation/test_us1976.cpp).

namespace reentry {
namespace {

// --- Table 2 ---------------------------------------------------------------------------------
constexpr double g0_m_s2 = 9.80665;                 // g0' [m2/(s2 m')]
constexpr double r0_m = 6356766.0;                  // effective Earth radius for eq. 18
constexpr double gas_constant_j_kmol_k = 8314.32;   // R* [J/(kmol K)]
constexpr double boltzmann_j_k = 1.380622e-23;      // k [J/K]
constexpr double avogadro_per_kmol = 6.022169e26;   // N_A [1/kmol]
constexpr double sea_level_pressure_pa = 101325.0;  // P0
constexpr double sea_level_temperature_k = 288.15;  // T0
constexpr double heat_capacity_ratio = 1.40;        // gamma, eq. 50
constexpr double m0_kg_kmol = 28.9644;              // M0, sea-level mean molecular weight

// --- Table 4: seven layers, bases in geopotential metres -------------------------------------
constexpr std::array<double, 7> layer_base_m = {0.0,     11000.0, 20000.0, 32000.0,
                                                47000.0, 51000.0, 71000.0};
constexpr std::array<double, 7> layer_lapse_k_m = {-6.5e-3, 0.0,     1.0e-3, 2.8e-3,
                                                   0.0,     -2.8e-3, -2.0e-3};
constexpr double h7_m = 84852.0;  // top of the last layer, H_7 (86 km geometric)

// --- Table 8: M/M0 at 80.0, 80.5, ... 86.0 km, linearly interpolated (as the standard does) ---
constexpr double m_ratio_start_m = 80000.0;
constexpr double m_ratio_step_m = 500.0;
constexpr std::array<double, 13> m_ratio = {1.000000, 0.999996, 0.999989, 0.999971, 0.999941,
                                            0.999909, 0.999870, 0.999829, 0.999786, 0.999741,
                                            0.999694, 0.999641, 0.999579};

// The standard's two halves meet here: T_M layers below, the diffusion model above.
constexpr double z7_m = 86000.0;
constexpr double z_top_m = 1000000.0;
// Below this the sample is held (class comment); the range the standard tabulates starts at -5 km.
constexpr double z_floor_m = -100000.0;
constexpr double z_table_bottom_m = -5000.0;

// --- Table 5: kinetic temperature above 86 km -------------------------------------------------
constexpr double t7_k = 186.8673;  // 86-91 km, isothermal (eq. 25)
constexpr double z8_m = 91000.0;
constexpr double ellipse_center_k = 263.1905;     // Tc (eq. 27)
constexpr double ellipse_amplitude_k = -76.3232;  // A
constexpr double ellipse_axis_m = -19942.9;       // a = -19.9429 km
constexpr double z9_m = 110000.0;
constexpr double t9_k = 240.0;          // 110-120 km, linear (eq. 29)
constexpr double lapse9_k_m = 12.0e-3;  // L_K,9 = 12 K/km
constexpr double z10_m = 120000.0;
constexpr double t10_k = 360.0;
constexpr double t_infinity_k = 1000.0;      // exponential segment (eqs. 31-32)
constexpr double lambda_per_m = 0.01875e-3;  // lambda = L_K,9 / (T_inf - T10)

// --- Where the number-density equations change form (Table 2 text) ----------------------
constexpr double z_eddy_peak_m = 95000.0;  // K constant below, decaying to zero at 115 km
constexpr double z_o_flux_m = 97000.0;     // u for O: its second flux term ends here
constexpr double z_mix_m = 100000.0;       // N2 and the mixing M switch from M0 here
constexpr double z_eddy_end_m = 115000.0;  // K = 0 above
constexpr double z_hydrogen_m = 150000.0;  // H starts; flux terms v_i end (negligible above)
constexpr double z11_m = 500000.0;         // n(H) given here; its flux integral ends here
constexpr double eddy_k7_m2_s = 1.2e2;     // K_7
constexpr double eddy_shape_km2 = 400.0;   // K = K7 exp(1 - 400 / (400 - (Z - 95)^2)), Z in km

// Species order everywhere: N2, O, O2, Ar, He, H.
constexpr std::size_t n2 = 0, o1 = 1, o2 = 2, ar = 3, he = 4, h1 = 5;
constexpr std::size_t species_count = 6;
constexpr std::array<double, species_count> molecular_weight_kg_kmol = {
    28.0134, 15.9994, 31.9988, 39.948, 4.0026, 1.00797};  // Table 2
// Table 9: N2, O, O2, Ar, He at 86 km [1/m3]; He as Table VIII prints it (7.582e14 at 86 km).
constexpr std::array<double, 5> number_density_86km_m3 = {1.129794e20, 8.6e16, 3.030898e19,
                                                          1.3514e18, 7.5817e14};
constexpr double hydrogen_500km_m3 = 8.0e10;   // n(H) at Z11
constexpr double hydrogen_flux_m2_s = 7.2e11;  // phi
// Tables 2 and 6 (by species; N2 has none: it is the gas the others diffuse through).
constexpr std::array<double, species_count> diffusion_a = {0.0,      6.986e20, 4.863e20,
                                                           4.487e20, 1.700e21, 3.305e21};
constexpr std::array<double, species_count> diffusion_b = {0.0, 0.750, 0.750, 0.870, 0.691, 0.500};
constexpr std::array<double, species_count> thermal_alpha = {0.0, 0.0, 0.0, 0.0, -0.40, -0.25};
constexpr double diffusion_reference_k = 273.15;
// Tables 2 and 7, in km units (the flux term comes out in 1/km): v_i / (D_i + K) =
// Q (Z - U)^2 exp(-W (Z - U)^3) [+ q (u - Z)^2 exp(-w (u - Z)^3) for O below u = 97 km].
constexpr std::array<double, species_count> flux_q_km3 = {0.0,         -5.809644e-4, 1.366212e-4,
                                                          9.434079e-5, -2.457369e-4, 0.0};
constexpr std::array<double, species_count> flux_u_km = {0.0, 56.90311, 86.0, 86.0, 86.0, 0.0};
constexpr std::array<double, species_count> flux_w_km3 = {0.0,         2.706240e-5, 8.333333e-5,
                                                          8.333333e-5, 6.666667e-4, 0.0};
constexpr double o_flux_q2_km3 = -3.416248e-3;
constexpr double o_flux_u2_km = 97.0;
constexpr double o_flux_w2_km3 = 5.008765e-4;

// Where the upper-atmosphere equations change form: each integration segment uses one form.
constexpr std::array<double, 11> upper_segment_m = {z7_m,         z8_m,  z_eddy_peak_m, z_o_flux_m,
                                                    z_mix_m,      z9_m,  z_eddy_end_m,  z10_m,
                                                    z_hydrogen_m, z11_m, z_top_m};
// The upper grid: 1 km intervals, except 0.25 km from 100 to 110 km, where the ellipse of
// eq. 27 steepens towards its end and 1 km would leave a 7e-5 interpolation error.
struct grid_region {
  double start_m;
  double step_m;
  std::size_t first;  // index of the region's first interval
};
constexpr std::array<grid_region, 3> grid_regions = {
    {{z7_m, 1000.0, 0}, {z_mix_m, 250.0, 14}, {z9_m, 1000.0, 54}}};
constexpr std::size_t grid_intervals = 944;  // 14 + 40 + 890

double grid_node_m(std::size_t index) {
  std::size_t r = grid_regions.size() - 1;
  while (r > 0 && index < grid_regions[r].first) {
    --r;
  }
  return grid_regions[r].start_m +
         grid_regions[r].step_m * static_cast<double>(index - grid_regions[r].first);
}

// The constructor's integration steps: the 86-150 km profile bends within kilometres, the one
// above within tens of kilometres. With these the grid nodes agree with a 5 m integration to
// 1e-9 (docs/atmosphere-us1976.md).
constexpr double step_low_m = 100.0;
constexpr double step_high_m = 500.0;

double gravity_m_s2(double z_m) {
  const double ratio = r0_m / (r0_m + z_m);
  return g0_m_s2 * ratio * ratio;
}

// Geopotential from geometric altitude (eq. 18, with Gamma = 1 m'/m) and back.
double geopotential_m(double z_m) {
  return r0_m * z_m / (r0_m + z_m);
}
double geometric_m(double h_m) {
  return r0_m * h_m / (r0_m - h_m);
}

struct temperature_point {
  double temperature_k;
  double gradient_k_m;
};

// Kinetic temperature above 86 km. `form_z_m` picks the segment (so a caller on a segment end
// can ask for either side); `z_m` is where the formula is evaluated.
temperature_point upper_temperature(double z_m, double form_z_m) {
  if (form_z_m < z8_m) {
    return {t7_k, 0.0};
  }
  if (form_z_m < z9_m) {
    const double x = (z_m - z8_m) / ellipse_axis_m;
    // |x| <= 0.953 on 91-110 km; the floor only keeps a stray caller off sqrt of a negative.
    const double root = std::sqrt(std::max(1.0 - x * x, 1e-300));
    return {ellipse_center_k + ellipse_amplitude_k * root,
            -ellipse_amplitude_k * x / (ellipse_axis_m * root)};
  }
  if (form_z_m < z10_m) {
    return {t9_k + lapse9_k_m * (z_m - z9_m), lapse9_k_m};
  }
  const double radius_ratio = (r0_m + z10_m) / (r0_m + z_m);
  const double decay =
      (t_infinity_k - t10_k) * std::exp(-lambda_per_m * (z_m - z10_m) * radius_ratio);
  return {t_infinity_k - decay, lambda_per_m * radius_ratio * radius_ratio * decay};
}

double eddy_m2_s(double z_m, double form_z_m) {
  if (form_z_m < z_eddy_peak_m) {
    return eddy_k7_m2_s;
  }
  if (form_z_m >= z_eddy_end_m) {
    return 0.0;
  }
  const double x_km = (z_m - z_eddy_peak_m) / 1000.0;
  const double gap_km2 = eddy_shape_km2 - x_km * x_km;
  // At 115 km the exponent is -infinity: K reaches zero with every derivative.
  return gap_km2 <= 0.0 ? 0.0 : eddy_k7_m2_s * std::exp(1.0 - eddy_shape_km2 / gap_km2);
}

// v_i / (D_i + K) [1/m]; zero above 150 km, where the standard neglects it.
double flux_term_per_m(std::size_t species, double z_m, double form_z_m) {
  if (form_z_m >= z_hydrogen_m) {
    return 0.0;
  }
  const double z_km = z_m / 1000.0;
  const double d1 = z_km - flux_u_km[species];
  double per_km = flux_q_km3[species] * d1 * d1 * std::exp(-flux_w_km3[species] * d1 * d1 * d1);
  if (species == o1 && form_z_m < z_o_flux_m) {
    const double d2 = o_flux_u2_km - z_km;
    per_km += o_flux_q2_km3 * d2 * d2 * std::exp(-o_flux_w2_km3 * d2 * d2 * d2);
  }
  return per_km / 1000.0;
}

// The integrated quantities: ln(n_i T) for N2, O, O2, Ar, He (each obeys d/dZ = -f_i), then for
// hydrogen G = integral from 150 km of g M_H / (R* T) dZ and
// J = integral from 150 km of phi / D_H (T / T11)^(1 + alpha_H) exp(G) dZ.
constexpr std::size_t g_index = 5, j_index = 6;
using upper_state = std::array<double, 7>;

struct upper_rates {
  upper_state derivative;  // d/dZ of each upper_state entry [1/m]
  temperature_point temperature;
};

upper_rates rates(double z_m, double form_z_m, const upper_state& y, double t11_k) {
  upper_rates out{};
  out.temperature = upper_temperature(z_m, form_z_m);
  const double t_k = out.temperature.temperature_k;
  const double g = gravity_m_s2(z_m);
  const double g_over_rt = g / (gas_constant_j_kmol_k * t_k);  // [kmol/(kg m)]

  // N2: mixed with the mean molecular weight of air to 100 km, its own above.
  out.derivative[n2] =
      -(form_z_m < z_mix_m ? m0_kg_kmol : molecular_weight_kg_kmol[n2]) * g_over_rt;

  const bool mixing = form_z_m < z_eddy_end_m;
  const bool hydrogen_flux = form_z_m >= z_hydrogen_m && form_z_m < z11_m;
  std::array<double, 5> n_m3{};
  if (mixing || hydrogen_flux) {
    for (std::size_t i = 0; i < 5; ++i) {
      n_m3[i] = std::exp(y[i]) / t_k;
    }
  }
  const double eddy = eddy_m2_s(z_m, form_z_m);
  for (std::size_t i = o1; i <= he; ++i) {
    const double thermal =
        thermal_alpha[i] * gas_constant_j_kmol_k * out.temperature.gradient_k_m / g;
    double f = 0.0;
    if (mixing) {
      // O and O2 diffuse through N2; Ar and He through N2, O and O2.
      const bool through_n2 = i == o1 || i == o2;
      const double background_m3 = through_n2 ? n_m3[n2] : n_m3[n2] + n_m3[o1] + n_m3[o2];
      double mean_weight = m0_kg_kmol;
      if (form_z_m >= z_mix_m) {
        mean_weight = through_n2 ? molecular_weight_kg_kmol[n2]
                                 : (n_m3[n2] * molecular_weight_kg_kmol[n2] +
                                    n_m3[o1] * molecular_weight_kg_kmol[o1] +
                                    n_m3[o2] * molecular_weight_kg_kmol[o2]) /
                                       background_m3;
      }
      const double diffusion =
          diffusion_a[i] * std::pow(t_k / diffusion_reference_k, diffusion_b[i]) / background_m3;
      f = g_over_rt * diffusion / (diffusion + eddy) *
          (molecular_weight_kg_kmol[i] + mean_weight * eddy / diffusion + thermal);
    } else {
      f = g_over_rt * (molecular_weight_kg_kmol[i] + thermal);
    }
    out.derivative[i] = -(f + flux_term_per_m(i, z_m, form_z_m));
  }

  if (form_z_m >= z_hydrogen_m) {
    out.derivative[g_index] = molecular_weight_kg_kmol[h1] * g_over_rt;
    if (hydrogen_flux) {
      const double background_m3 = n_m3[n2] + n_m3[o1] + n_m3[o2] + n_m3[ar] + n_m3[he];
      const double diffusion =
          diffusion_a[h1] * std::pow(t_k / diffusion_reference_k, diffusion_b[h1]) / background_m3;
      out.derivative[j_index] = hydrogen_flux_m2_s / diffusion *
                                std::pow(t_k / t11_k, 1.0 + thermal_alpha[h1]) *
                                std::exp(y[g_index]);
    }
  }
  return out;
}

// The state at one output altitude, with the rates just below and just above it (they differ
// where the equations change form).
struct upper_record {
  double z_m;
  upper_state y;
  upper_rates below;
  upper_rates above;
};

struct upper_integration {
  std::vector<upper_record> records;
  double g_500km;  // G at Z11
  double j_500km;  // J at Z11
  double t11_k;    // kinetic temperature at Z11
};

upper_state rk4_step(double z_m, double step_m, double form_z_m, const upper_state& y,
                     double t11_k) {
  auto shifted = [&](const upper_state& k, double factor) {
    upper_state out = y;
    for (std::size_t i = 0; i < out.size(); ++i) {
      out[i] += factor * step_m * k[i];
    }
    return out;
  };
  const upper_state k1 = rates(z_m, form_z_m, y, t11_k).derivative;
  const upper_state k2 = rates(z_m + 0.5 * step_m, form_z_m, shifted(k1, 0.5), t11_k).derivative;
  const upper_state k3 = rates(z_m + 0.5 * step_m, form_z_m, shifted(k2, 0.5), t11_k).derivative;
  const upper_state k4 = rates(z_m + step_m, form_z_m, shifted(k3, 1.0), t11_k).derivative;
  upper_state out = y;
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] += step_m / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
  return out;
}

// Integrates from 86 km through every output altitude (ascending, in [86, 1000] km) and on to at
// least 500 km, where the hydrogen constants are needed. Steps never straddle a change of form.
upper_integration integrate_upper(const std::vector<double>& outputs_m, double step_low,
                                  double step_high) {
  upper_integration out{};
  out.t11_k = upper_temperature(z11_m, z11_m).temperature_k;
  std::vector<double> stops(upper_segment_m.begin(), upper_segment_m.end());
  stops.insert(stops.end(), outputs_m.begin(), outputs_m.end());
  std::sort(stops.begin(), stops.end());
  stops.erase(std::unique(stops.begin(), stops.end()), stops.end());
  const double last_m = std::max(outputs_m.empty() ? z7_m : outputs_m.back(), z11_m);

  upper_state y{};
  for (std::size_t i = 0; i < 5; ++i) {
    y[i] = std::log(number_density_86km_m3[i] * t7_k);
  }
  auto record_if_output = [&](double z_m, double form_below_m, double form_above_m) {
    if (std::binary_search(outputs_m.begin(), outputs_m.end(), z_m)) {
      out.records.push_back(
          {z_m, y, rates(z_m, form_below_m, y, out.t11_k), rates(z_m, form_above_m, y, out.t11_k)});
    }
  };
  std::size_t segment = 0;  // upper_segment_m[segment] <= z < upper_segment_m[segment + 1]
  double z_m = z7_m;
  record_if_output(z_m, z_m, 0.5 * (upper_segment_m[0] + upper_segment_m[1]));
  for (std::size_t s = 1; s < stops.size() && z_m < last_m; ++s) {
    const double end_m = stops[s];
    while (upper_segment_m[segment + 1] < end_m) {
      ++segment;
    }
    const double form_m = 0.5 * (upper_segment_m[segment] + upper_segment_m[segment + 1]);
    const double max_step = form_m < z_hydrogen_m ? step_low : step_high;
    const auto steps = static_cast<std::size_t>(std::ceil((end_m - z_m) / max_step - 1e-9));
    const double step_m = (end_m - z_m) / static_cast<double>(std::max<std::size_t>(steps, 1));
    for (std::size_t k = 0; k < std::max<std::size_t>(steps, 1); ++k) {
      y = rk4_step(z_m + static_cast<double>(k) * step_m, step_m, form_m, y, out.t11_k);
    }
    z_m = end_m;
    if (z_m == z11_m) {
      out.g_500km = y[g_index];
      out.j_500km = y[j_index];
    }
    const double next_form_m =
        segment + 2 < upper_segment_m.size() && z_m >= upper_segment_m[segment + 1]
            ? 0.5 * (upper_segment_m[segment + 1] + upper_segment_m[segment + 2])
            : form_m;
    record_if_output(z_m, form_m, next_form_m);
  }
  return out;
}

// Number densities and their log-derivatives at a record, on one side of it.
struct upper_composition {
  std::array<double, species_count> n_m3;
  std::array<double, species_count> ln_slope_per_m;
};

upper_composition composition(const upper_record& r, const upper_rates& side, bool hydrogen,
                              const upper_integration& run) {
  upper_composition out{};
  const double t_k = side.temperature.temperature_k;
  const double dlnt = side.temperature.gradient_k_m / t_k;
  for (std::size_t i = 0; i < 5; ++i) {
    out.n_m3[i] = std::exp(r.y[i]) / t_k;
    out.ln_slope_per_m[i] = side.derivative[i] - dlnt;
  }
  if (hydrogen) {
    // n_H = [n_H,11 + exp(-G11) (J11 - J)] (T11 / T)^(1 + alpha) exp(-(G - G11)): the flux
    // integral from Z to 500 km, and diffusive equilibrium alone above 500 km, where the
    // standard neglects the flux integral.
    const double scale = std::exp(-run.g_500km);
    const double above_flux = r.z_m < z11_m ? scale * (run.j_500km - r.y[j_index]) : 0.0;
    const double amplitude = hydrogen_500km_m3 + above_flux;
    const double exponent = 1.0 + thermal_alpha[h1];
    out.n_m3[h1] =
        amplitude * std::pow(run.t11_k / t_k, exponent) * std::exp(-(r.y[g_index] - run.g_500km));
    out.ln_slope_per_m[h1] =
        -scale * side.derivative[j_index] / amplitude - exponent * dlnt - side.derivative[g_index];
  }
  return out;
}

struct log_totals {
  double ln_density, ln_density_slope, ln_number, ln_number_slope;
};

log_totals totals(const upper_composition& c) {
  double mass = 0.0, mass_slope = 0.0, number = 0.0, number_slope = 0.0;
  for (std::size_t i = 0; i < species_count; ++i) {
    mass += c.n_m3[i] * molecular_weight_kg_kmol[i];
    mass_slope += c.n_m3[i] * molecular_weight_kg_kmol[i] * c.ln_slope_per_m[i];
    number += c.n_m3[i];
    number_slope += c.n_m3[i] * c.ln_slope_per_m[i];
  }
  return {std::log(mass / avogadro_per_kmol), mass_slope / mass, std::log(number),
          number_slope / number};
}

double hermite(double y0, double y1, double s0, double s1, double t) {
  // Cubic Hermite basis on [0, 1] with end slopes already scaled by the interval length.
  const double t2 = t * t;
  const double t3 = t2 * t;
  return (2.0 * t3 - 3.0 * t2 + 1.0) * y0 + (t3 - 2.0 * t2 + t) * s0 + (3.0 * t2 - 2.0 * t3) * y1 +
         (t3 - t2) * s1;
}

void reject_nan(double altitude_m) {
  if (std::isnan(altitude_m)) {
    throw input_error("us1976 atmosphere: altitude is NaN; expected a number of metres");
  }
}

}  // namespace

us1976_atmosphere::us1976_atmosphere() {
  // Walk the layers up once so each carries its base temperature and pressure (Table 4).
  double t_k = sea_level_temperature_k;
  double p_pa = sea_level_pressure_pa;
  for (std::size_t b = 0; b < m_layers.size(); ++b) {
    const double lapse = layer_lapse_k_m[b];
    const double exponent = lapse != 0.0 ? g0_m_s2 * m0_kg_kmol / (gas_constant_j_kmol_k * lapse)
                                         : g0_m_s2 * m0_kg_kmol / (gas_constant_j_kmol_k * t_k);
    m_layers[b] = {layer_base_m[b], lapse, t_k, p_pa, exponent};
    const double top_m = b + 1 < m_layers.size() ? layer_base_m[b + 1] : h7_m;
    const double t_top_k = t_k + lapse * (top_m - layer_base_m[b]);
    p_pa = lapse != 0.0 ? p_pa * std::pow(t_k / t_top_k, exponent)
                        : p_pa * std::exp(-exponent * (top_m - layer_base_m[b]));
    t_k = t_top_k;
  }

  // The upper grid: one integration, recorded at every grid node from 86 to 1000 km.
  std::vector<double> nodes_m(grid_intervals + 1);
  for (std::size_t j = 0; j <= grid_intervals; ++j) {
    nodes_m[j] = grid_node_m(j);
  }
  const upper_integration run = integrate_upper(nodes_m, step_low_m, step_high_m);
  m_upper.resize(grid_intervals);
  for (std::size_t j = 0; j < grid_intervals; ++j) {
    const upper_record& left = run.records[j];
    const upper_record& right = run.records[j + 1];
    const double step_m = right.z_m - left.z_m;
    // Hydrogen belongs to an interval from 150 km up; the 150 km node is its lower end.
    const bool hydrogen = left.z_m >= z_hydrogen_m;
    const log_totals a = totals(composition(left, left.above, hydrogen, run));
    const log_totals b = totals(composition(right, right.below, hydrogen, run));
    m_upper[j] = {
        a.ln_density, b.ln_density, a.ln_density_slope * step_m, b.ln_density_slope * step_m,
        a.ln_number,  b.ln_number,  a.ln_number_slope * step_m,  b.ln_number_slope * step_m};
  }
  const upper_interval& top = m_upper.back();
  m_top_temperature_k = upper_temperature(z_top_m, z_top_m).temperature_k;
  const double top_step_m = grid_regions.back().step_m;
  m_top_density_scale_height_m = -top_step_m / top.ln_density_slope1;
  m_top_number_scale_height_m = -top_step_m / top.ln_number_slope1;
}

// lower() and upper() are inline so that density(), called by the right-hand side, pays no call.
inline us1976_atmosphere::lower_air us1976_atmosphere::lower(double altitude_m) const {
  const double z_m = std::max(altitude_m, z_floor_m);
  const double h_m = geopotential_m(z_m);
  std::size_t b = m_layers.size() - 1;
  while (b > 0 && h_m < m_layers[b].base_geopotential_m) {
    --b;
  }
  const lower_layer& layer = m_layers[b];
  const double dh_m = h_m - layer.base_geopotential_m;
  const double tm_k =
      layer.base_temperature_k + layer.lapse_k_per_m * dh_m;  // linear in H within a layer
  const double p_pa =
      layer.lapse_k_per_m != 0.0
          ? layer.base_pressure_pa * std::pow(layer.base_temperature_k / tm_k, layer.exponent)
          : layer.base_pressure_pa * std::exp(-layer.exponent * dh_m);           // eqs. 33a, 33b
  return {z_m, tm_k, p_pa, p_pa * m0_kg_kmol / (gas_constant_j_kmol_k * tm_k)};  // eq. 42
}

inline us1976_atmosphere::upper_position us1976_atmosphere::upper(double altitude_m) const {
  std::size_t r = grid_regions.size() - 1;
  while (r > 0 && altitude_m < grid_regions[r].start_m) {
    --r;
  }
  const grid_region& region = grid_regions[r];
  const double x = (altitude_m - region.start_m) / region.step_m;
  const std::size_t last =
      (r + 1 < grid_regions.size() ? grid_regions[r + 1].first : grid_intervals) - 1;
  const std::size_t j = std::min(region.first + static_cast<std::size_t>(x), last);
  return {&m_upper[j], x - static_cast<double>(j - region.first)};
}

atmosphere_sample us1976_atmosphere::sample(double altitude_m) const {
  reject_nan(altitude_m);
  return altitude_m <= z7_m ? sample_lower(altitude_m) : sample_upper(altitude_m);
}

double us1976_atmosphere::density(double altitude_m) const {
  reject_nan(altitude_m);
  if (altitude_m <= z7_m)
    return lower(altitude_m).density_kg_m3;
  return altitude_m > z_top_m ? density_above_top(altitude_m) : upper_density(upper(altitude_m));
}

double us1976_atmosphere::density_above_top(double altitude_m) const {
  return std::exp(m_upper.back().ln_density1 -
                  (altitude_m - z_top_m) / m_top_density_scale_height_m);
}

double us1976_atmosphere::upper_density(const upper_position& at) {
  const upper_interval& c = *at.interval;
  return std::exp(
      hermite(c.ln_density0, c.ln_density1, c.ln_density_slope0, c.ln_density_slope1, at.t));
}

atmosphere_sample us1976_atmosphere::sample_lower(double altitude_m) const {
  const lower_air air = lower(altitude_m);
  const double z_m = air.altitude_m;
  const double tm_k = air.molecular_temperature_k;
  double ratio = 1.0;
  if (z_m > m_ratio_start_m) {
    const double x = (z_m - m_ratio_start_m) / m_ratio_step_m;
    const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(x), m_ratio.size() - 2);
    ratio = m_ratio[i] + (m_ratio[i + 1] - m_ratio[i]) * (x - static_cast<double>(i));
  }
  atmosphere_sample out;
  out.density_kg_m3 = air.density_kg_m3;
  out.pressure_pa = air.pressure_pa;
  out.temperature_k = tm_k * ratio;  // kinetic T = T_M M / M0 (Table 8)
  out.speed_of_sound_m_s =
      std::sqrt(heat_capacity_ratio * gas_constant_j_kmol_k * tm_k / m0_kg_kmol);  // eq. 50
  return out;
}

atmosphere_sample us1976_atmosphere::sample_upper(double altitude_m) const {
  atmosphere_sample out;
  if (altitude_m > z_top_m) {
    const double rise_m = altitude_m - z_top_m;
    const upper_interval& top = m_upper.back();
    const double number_m3 = std::exp(top.ln_number1 - rise_m / m_top_number_scale_height_m);
    out.density_kg_m3 = density_above_top(altitude_m);
    out.temperature_k = m_top_temperature_k;
    out.pressure_pa = number_m3 * boltzmann_j_k * m_top_temperature_k;
    return out;
  }
  const upper_position at = upper(altitude_m);
  const upper_interval& c = *at.interval;
  const double temperature_k = upper_temperature(altitude_m, altitude_m).temperature_k;
  const double number_m3 =
      std::exp(hermite(c.ln_number0, c.ln_number1, c.ln_number_slope0, c.ln_number_slope1, at.t));
  out.density_kg_m3 = upper_density(at);
  out.temperature_k = temperature_k;
  out.pressure_pa = number_m3 * boltzmann_j_k * temperature_k;  // P = n k T
  return out;
}

altitude_range us1976_atmosphere::valid_range() const {
  return {z_table_bottom_m, z_top_m};
}

std::vector<double> us1976_atmosphere::breakpoints_m() const {
  std::vector<double> out = {z_floor_m};
  for (std::size_t b = 1; b < layer_base_m.size(); ++b) {
    out.push_back(geometric_m(layer_base_m[b]));
  }
  out.insert(out.end(),
             {m_ratio_start_m, z7_m, z8_m, z_mix_m, z9_m, z10_m, z_hydrogen_m, z11_m, z_top_m});
  std::sort(out.begin(), out.end());
  return out;
}

namespace detail {

std::vector<us1976_upper_point> us1976_upper_profile(const std::vector<double>& altitudes_m,
                                                     double max_step_m) {
  if (!(max_step_m > 0.0) || !std::isfinite(max_step_m)) {
    throw input_error("us1976 upper profile: step " + std::to_string(max_step_m) +
                      " m must be finite and positive");
  }
  for (std::size_t i = 0; i < altitudes_m.size(); ++i) {
    const double z = altitudes_m[i];
    if (!(z >= z7_m && z <= z_top_m) || (i > 0 && !(z > altitudes_m[i - 1]))) {
      throw input_error("us1976 upper profile: altitude " + std::to_string(z) +
                        " m must be in [86000, 1000000] m and above the one before it");
    }
  }
  const upper_integration run = integrate_upper(altitudes_m, max_step_m, max_step_m);
  std::vector<us1976_upper_point> out;
  out.reserve(run.records.size());
  for (const upper_record& r : run.records) {
    // Each altitude is read with the equations that hold just above it, as sample() does.
    const upper_composition c = composition(r, r.above, r.z_m >= z_hydrogen_m, run);
    us1976_upper_point p;
    p.altitude_m = r.z_m;
    p.number_density_m3 = c.n_m3;
    p.temperature_k = r.above.temperature.temperature_k;
    double mass = 0.0, number = 0.0;
    for (std::size_t i = 0; i < species_count; ++i) {
      mass += c.n_m3[i] * molecular_weight_kg_kmol[i];
      number += c.n_m3[i];
    }
    p.density_kg_m3 = mass / avogadro_per_kmol;
    p.pressure_pa = number * boltzmann_j_k * p.temperature_k;
    out.push_back(p);
  }
  return out;
}

}  // namespace detail

}  // namespace reentry
