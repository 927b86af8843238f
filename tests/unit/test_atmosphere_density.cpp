// atmosphere_model::density, the density-only path the equations of motion use, against each
// model's own sample() (the full computation, tested against the sources in the models' own tests):
// the same number to the bit on a grid from -150 km to 1200 km and on both sides of every
// breakpoint (layer bases, table rows, the ends of each model's pieces), and the same errors. For
// the thesis model, also against thesis_density_slug_ft3, the direct transcription of DEN (Moss
// 1991, Appendix C) that the model's precomputed layer constants must reproduce.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "core/atmosphere/density_factor.hpp"
#include "core/atmosphere/exponential_atmosphere.hpp"
#include "core/atmosphere/table_atmosphere.hpp"
#include "core/atmosphere/thesis_atmosphere.hpp"
#include "core/atmosphere/us1976.hpp"
#include "core/error.hpp"
#include "core/units.hpp"

namespace reentry {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Every 997 m from -150 km to 1200 km (off any round-number node), and each breakpoint with the
// doubles just below and above it, where a layer search can go either way.
std::vector<double> altitudes(const atmosphere_model& model) {
  std::vector<double> out;
  for (double z = -150e3; z <= 1200e3; z += 997.0)
    out.push_back(z);
  std::vector<double> edges = model.breakpoints_m();
  edges.insert(edges.end(), {0.0, model.valid_range().lower_m, model.valid_range().upper_m});
  for (double b : edges) {
    if (!std::isfinite(b))
      continue;
    out.insert(out.end(), {std::nextafter(b, -inf), b, std::nextafter(b, inf)});
  }
  return out;
}

void expect_density_is_samples(const atmosphere_model& model) {
  for (double z : altitudes(model)) {
    const double expected = model.sample(z).density_kg_m3;
    EXPECT_EQ(model.density(z), expected) << model.name() << " at " << z << " m";
  }
}

TEST(AtmosphereDensity, ThesisIsSampleAndDen) {
  const thesis_atmosphere model;
  expect_density_is_samples(model);
  // Below 500,000 ft, where the model is DEN itself (above it continues the fit exponentially).
  for (double z : altitudes(model)) {
    if (z / units::ft > thesis_valid_top_ft)
      continue;
    const double den =
        thesis_density_slug_ft3(z / units::ft, builtin_den_dat()) * units::slug_per_ft3;
    EXPECT_EQ(model.density(z), den) << "at " << z << " m";
  }
  // At a layer base the equation reduces to the row's rho1 (Figure 15), within rounding.
  const auto& base = builtin_den_dat()[3];  // 207,000 ft, 4.1810209e-7 slug/ft3
  EXPECT_NEAR(model.density(base.base_altitude_ft * units::ft) / units::slug_per_ft3, 4.1810209e-7,
              1e-21);
}

// density_continued, what the trajectory engine steps across a layer base with: each DEN row's
// equation continued past its ends. Against thesis_density_slug_ft3 on a table of that row alone
// (DEN's equation for the row, whatever the altitude), and density() itself inside the row.
TEST(AtmosphereDensity, ThesisContinuesEachRowPastItsEnds) {
  const thesis_atmosphere model;
  ASSERT_TRUE(model.continues_layers());
  const auto rows = builtin_den_dat();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double base_m = rows[i].base_altitude_ft * units::ft;
    const double top_m =
        (i == 0 ? thesis_curve_fit_altitude_ft : rows[i - 1].base_altitude_ft) * units::ft;
    const double inside = 0.5 * (base_m + top_m);
    for (double z : {base_m - 2000.0, base_m - 1.0, base_m, inside, top_m - 1.0, top_m + 1.0,
                     top_m + 2000.0}) {
      if (z / units::ft > thesis_curve_fit_altitude_ft)
        continue;  // (thesis_density_slug_ft3 is the curve fit there, whatever the table)
      const double row_alone =
          thesis_density_slug_ft3(z / units::ft, rows.subspan(i, 1)) * units::slug_per_ft3;
      EXPECT_EQ(model.density_continued(z, inside), row_alone) << "row " << i << " at " << z;
      if (z >= base_m && z < top_m) {
        EXPECT_EQ(model.density_continued(z, inside), model.density(z)) << "row " << i;
      }
    }
  }
  // Smooth where density() jumps: at each base the rows differ by 0.14% to 0.55% (measured
  // 1.4e-3 at 172,000 ft to 5.5e-3 at 262,000 ft), and at 360,000 ft the fit by 3%; 1 cm either
  // side, the layer above continued differs from its own value by the slope alone, 2 cm / H
  // with H > 5 km: below 4e-6.
  std::vector<double> bases = {thesis_curve_fit_altitude_ft * units::ft};
  for (const auto& row : rows) {
    if (row.base_altitude_ft > 0.0)
      bases.push_back(row.base_altitude_ft * units::ft);
  }
  for (double b : bases) {
    const double above = model.density(b + 0.01);
    EXPECT_GT(std::abs(model.density(b - 0.01) / above - 1.0), 1e-3) << "a jump at " << b;
    EXPECT_NEAR(model.density_continued(b - 0.01, b + 100.0) / above, 1.0, 1e-5) << "at " << b;
  }
}

// A density factor over a model that continues its layers continues too: the inner layer and the
// profile's piece (here the segment from 50 to 100 km, factor 1.2 to 0.9) both continued.
TEST(AtmosphereDensity, ScaledThesisContinuesLayersAndSegments) {
  const auto thesis = std::make_shared<thesis_atmosphere>();
  const scaled_atmosphere model(thesis,
                                density_factor_profile{{0.0, 50e3, 100e3}, {1.0, 1.2, 0.9}});
  ASSERT_TRUE(model.continues_layers());
  // Inside one inner layer and one segment: density() to the bit.
  EXPECT_EQ(model.density_continued(55e3, 56e3), model.density(55e3));
  // The 50-100 km segment continued down to 45 km: 1.2 - 5/50 * (0.9 - 1.2) = 1.23, and the
  // inner thesis layer of 52 km continued with it.
  EXPECT_NEAR(model.density_continued(45e3, 52e3) / thesis->density_continued(45e3, 52e3), 1.23,
              1e-15);
  // A one-point profile (the Monte Carlo's density scale) is a constant: only the inner layer.
  const scaled_atmosphere constant(thesis, density_factor_profile{{0.0}, {1.1}});
  EXPECT_NEAR(constant.density_continued(45e3, 52e3) / thesis->density_continued(45e3, 52e3), 1.1,
              1e-15);
  // Over a model that does not continue (US 1976), neither does the scaled one.
  EXPECT_FALSE(
      scaled_atmosphere(std::make_shared<us1976_atmosphere>(), density_factor_profile{{0.0}, {1.1}})
          .continues_layers());
}

// The relative step of the density across z: from just below to just above (2 um apart, over
// which a smooth density changes by 3e-10 at a 7 km scale height).
double density_step(const atmosphere_model& model, double z) {
  const double below = model.density(z - 1e-6), above = model.density(z + 1e-6);
  return std::abs(above - below) / below;
}

// jumps_m lists the breakpoints where the density itself jumps, and only those: a peak there is
// the model's step (trajectory.cpp). The thesis's DEN.DAT layers do not meet (0.14-0.55% at a
// base, Moss 1991 Appendix C; 3.1% where the curve fit starts at 360,000 ft); the exponential
// above 500,000 ft starts with the fit's value and slope; US 1976 and a density factor's points
// are continuous.
TEST(AtmosphereDensity, JumpsAreWhereTheDensityJumps) {
  const auto thesis = std::make_shared<thesis_atmosphere>();
  const std::vector<double> breakpoints = thesis->breakpoints_m();
  const std::vector<double> jumps = thesis->jumps_m();
  ASSERT_EQ(jumps.size() + 1, breakpoints.size());
  EXPECT_EQ(breakpoints.back(), 500000.0 * units::ft);
  for (std::size_t i = 0; i < jumps.size(); ++i) {
    EXPECT_EQ(jumps[i], breakpoints[i]);
    EXPECT_GT(density_step(*thesis, jumps[i]), 1e-3) << jumps[i];
  }
  EXPECT_LT(density_step(*thesis, breakpoints.back()), 1e-9);
  // US 1976 is continuous but for its upper part's joins, far below the thesis's steps: 8.1e-6
  // at 86 km, 1.1e-6 at 110 km, 3.0e-7 at 150 km (measured; the upper densities integrate the
  // standard's diffusion equations from 86 km: us1976.hpp).
  const us1976_atmosphere us;
  EXPECT_TRUE(us.jumps_m().empty());
  for (double b : us.breakpoints_m())
    EXPECT_LT(density_step(us, b), 1e-5) << "at " << b;
  // A factor's points are kinks: the scaled model's jumps are the inner model's.
  const scaled_atmosphere scaled(thesis,
                                 density_factor_profile{{0.0, 50e3, 100e3}, {1.0, 1.2, 0.9}});
  EXPECT_EQ(scaled.jumps_m(), jumps);
  EXPECT_LT(density_step(scaled, 100e3), 1e-9);
}

TEST(AtmosphereDensity, ThesisWithACustomTableIsSample) {
  // Rows of a user's DEN table: the precomputed constants come from them, not the built-in copy.
  std::vector<thesis_density_layer> rows(builtin_den_dat().begin(), builtin_den_dat().end());
  rows[5].q_degR_per_ft = 1.0e-3;
  rows[9].molecular_weight = 29.5;
  const thesis_atmosphere model(rows);
  expect_density_is_samples(model);
  EXPECT_EQ(model.density(1000.0),
            thesis_density_slug_ft3(1000.0 / units::ft, rows) * units::slug_per_ft3);
}

TEST(AtmosphereDensity, Us1976IsSample) {
  const us1976_atmosphere model;
  expect_density_is_samples(model);
  // Sea level: 1.2250 kg/m3 (U.S. Standard Atmosphere 1976, Table I).
  EXPECT_NEAR(model.density(0.0), 1.2250, 5e-5);
  EXPECT_THROW((void)model.density(nan), input_error);
}

TEST(AtmosphereDensity, ExponentialIsSample) {
  const exponential_atmosphere model;
  expect_density_is_samples(model);
  EXPECT_EQ(model.density(regan_scale_height_m),
            regan_surface_density_kg_m3 * std::exp(-regan_scale_height_m / regan_scale_height_m));
}

TEST(AtmosphereDensity, TableIsSampleWithAndWithoutTemperature) {
  const std::vector<double> z = {0.0, 10e3, 30e3, 60e3};
  const std::vector<double> rho = {1.225, 0.41351, 0.018410, 3.0968e-4};  // US 1976, Table I
  const table_atmosphere with_t(z, rho, {288.15, 223.252, 226.509, 247.021});
  const table_atmosphere without_t(z, rho);
  expect_density_is_samples(with_t);
  expect_density_is_samples(without_t);
  EXPECT_EQ(with_t.density(10e3), 0.41351);  // a row's own altitude gives the row
  EXPECT_THROW((void)with_t.density(nan), input_error);
  EXPECT_THROW((void)with_t.density(-1e9), input_error);  // the extrapolation overflows
}

TEST(AtmosphereDensity, ScaledIsSample) {
  // The thesis's Figure 33 factor (Chapter 4): 1 below 230,000 ft, 3 above 250,000 ft.
  const scaled_atmosphere model(
      std::make_shared<thesis_atmosphere>(),
      {.altitude_m = {230000.0 * units::ft, 250000.0 * units::ft}, .factor = {1.0, 3.0}});
  expect_density_is_samples(model);
  const thesis_atmosphere plain;
  EXPECT_EQ(model.density(80e3), 3.0 * plain.density(80e3));
  const scaled_atmosphere on_us1976(std::make_shared<us1976_atmosphere>(),
                                    {.altitude_m = {0.0}, .factor = {2.0}});
  EXPECT_THROW((void)on_us1976.density(nan), input_error);  // the inner model's error
}

}  // namespace
}  // namespace reentry
