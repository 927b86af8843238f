// Monte Carlo (core/analysis, io/dispersion_file, io/ordered_runner): the counter-based random
// numbers, the draws, the statistics, the dispersions and sample determinism across threads.
//
// References
//   Normal quantile: Phi^-1(0.975) = 1.959963984540054 (M. Abramowitz, I. A. Stegun, "Handbook
//     of Mathematical Functions", 1964, Table 26.5; to 16 digits by any arbitrary-precision
//     package).
//   Uniform on [a, b]: mean (a + b)/2, variance (b - a)^2 / 12. Normal: mean 0, variance sigma^2,
//     fourth central moment 3 sigma^4. Truncated normal: Johnson, Kotz, Balakrishnan,
//     "Continuous Univariate Distributions" vol. 1 (1994), eq. 13.134-13.135; for [-sigma, sigma]
//     the variance is sigma^2 (1 - 2 phi(1) / (2 Phi(1) - 1)) = 0.2911251 sigma^2
//     (phi(1) = 0.24197072, 2 Phi(1) - 1 = 0.68268949).
//   Sample quantiles: Hyndman & Fan (1996) definition 7; for x = 1, 2, 3, 4: Q(0.5) = 2.5,
//     Q(0.01) = 1.03 (numpy.percentile([1,2,3,4], [1, 50]) = [1.03, 2.5]).
//   Wilson interval: E. B. Wilson (1927); for 1 success in 10 trials at 95%: [0.0179, 0.4042]
//     (Brown, Cai, DasGupta, Statistical Science 16 (2001), 101-133, whose Figure 4 shows its
//     coverage near the nominal 95% for n p >= 5).
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "core/analysis/dispersion.hpp"
#include "core/analysis/distributions.hpp"
#include "core/analysis/montecarlo.hpp"
#include "core/analysis/montecarlo_summary.hpp"
#include "core/analysis/random.hpp"
#include "core/analysis/statistics.hpp"
#include "core/error.hpp"
#include "core/orbit/burn.hpp"
#include "core/orbit/targeting.hpp"
#include "core/scenario/models.hpp"
#include "core/units.hpp"
#include "io/dispersion_file.hpp"
#include "io/montecarlo_output.hpp"
#include "io/ordered_runner.hpp"
#include "io/scenario_file.hpp"

namespace reentry {
namespace {

using namespace analysis;

const std::string examples = std::string(REENTRY_SOURCE_DIR) + "/examples/";

struct moments {
  double mean = 0.0;
  double variance = 0.0;
};

moments moments_of(const std::vector<double>& x) {
  moments m;
  for (double v : x)
    m.mean += v;
  m.mean /= static_cast<double>(x.size());
  for (double v : x)
    m.variance += (v - m.mean) * (v - m.mean);
  m.variance /= static_cast<double>(x.size() - 1);
  return m;
}

std::vector<double> draws(const dispersion& d, std::size_t n, std::uint64_t seed = 7) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i)
    x[i] = draw_offset(d, sample_uniform(seed, i, 0));
  return x;
}

TEST(MonteCarloRandom, UniformsArePureFunctionsOfSeedIndexAndDraw) {
  EXPECT_EQ(sample_uniform(1, 5, 2), sample_uniform(1, 5, 2));
  EXPECT_NE(sample_uniform(1, 5, 2), sample_uniform(2, 5, 2));
  EXPECT_NE(sample_uniform(1, 5, 2), sample_uniform(1, 6, 2));
  EXPECT_NE(sample_uniform(1, 5, 2), sample_uniform(1, 5, 3));
  for (std::uint64_t i = 0; i < 1000; ++i) {
    const double u = sample_uniform(3, i, 0);
    EXPECT_GT(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
  EXPECT_GT(to_open_unit(0), 0.0);
  EXPECT_LT(to_open_unit(~std::uint64_t{0}), 1.0);
}

TEST(MonteCarloDraws, InverseNormalCdf) {
  EXPECT_NEAR(inverse_normal_cdf(0.975), 1.959963984540054, 1e-14);
  EXPECT_NEAR(inverse_normal_cdf(0.5), 0.0, 1e-15);
  for (double p : {1e-12, 1e-6, 0.001, 0.02425, 0.1, 0.3, 0.7, 0.97575, 0.999, 1 - 1e-9})
    EXPECT_NEAR(normal_cdf(inverse_normal_cdf(p)), p, 1e-14 * std::max(1.0, p / 1e-3) + 1e-15 * p)
        << p;
  EXPECT_THROW((void)inverse_normal_cdf(0.0), input_error);
}

// Sample moments within 5 standard errors of the analytic values (n = 200,000).
TEST(MonteCarloDraws, NormalUniformAndTruncatedMomentsMatchTheory) {
  constexpr std::size_t n = 200000;
  const double sn = std::sqrt(static_cast<double>(n));
  {
    const dispersion d{.kind = distribution_kind::normal, .sigma = 2.0};
    const moments m = moments_of(draws(d, n));
    EXPECT_NEAR(m.mean, 0.0, 5 * 2.0 / sn);
    EXPECT_NEAR(m.variance, 4.0, 5 * 4.0 * std::sqrt(2.0) / sn);  // var of s^2: 2 sigma^4
  }
  {
    const dispersion d{.kind = distribution_kind::uniform, .lower = -1.0, .upper = 3.0};
    const std::vector<double> x = draws(d, n);
    const moments m = moments_of(x);
    const double var = 16.0 / 12.0;
    EXPECT_NEAR(m.mean, 1.0, 5 * std::sqrt(var) / sn);
    // var of s^2 for a uniform: (mu4 - sigma^4) / n with mu4 = (b - a)^4 / 80.
    EXPECT_NEAR(m.variance, var, 5 * std::sqrt(256.0 / 80.0 - var * var) / sn);
    EXPECT_GE(*std::min_element(x.begin(), x.end()), -1.0);
    EXPECT_LE(*std::max_element(x.begin(), x.end()), 3.0);
  }
  {
    const dispersion d{
        .kind = distribution_kind::truncated_normal, .sigma = 1.0, .lower = -1.0, .upper = 1.0};
    const std::vector<double> x = draws(d, n);
    const moments m = moments_of(x);
    EXPECT_NEAR(truncated_normal_variance(1.0, -1.0, 1.0), 0.2911251, 1e-6);
    EXPECT_NEAR(m.mean, 0.0, 5 * std::sqrt(0.2911251) / sn);
    EXPECT_NEAR(m.variance, 0.2911251, 5 * 0.2911251 / sn);  // a bounded variable: s^2 spread < var
    EXPECT_GE(*std::min_element(x.begin(), x.end()), -1.0);
    EXPECT_LE(*std::max_element(x.begin(), x.end()), 1.0);
  }
  {
    // Asymmetric truncation: the mean moves by sigma (phi(a) - phi(b)) / Z.
    const dispersion d{
        .kind = distribution_kind::truncated_normal, .sigma = 0.5, .lower = -0.25, .upper = 1.5};
    const moments m = moments_of(draws(d, n));
    EXPECT_NEAR(m.mean, truncated_normal_mean(0.5, -0.25, 1.5), 5 * 0.5 / sn);
    EXPECT_NEAR(m.variance, truncated_normal_variance(0.5, -0.25, 1.5), 5 * 0.25 / sn);
  }
}

TEST(MonteCarloStatistics, PercentilesAgainstADirectSort) {
  const std::vector<double> four = {4, 1, 3, 2};
  const summary_statistics s4 = summarize(four);
  EXPECT_DOUBLE_EQ(s4.p50, 2.5);
  EXPECT_DOUBLE_EQ(s4.p01, 1.03);
  EXPECT_DOUBLE_EQ(s4.min, 1.0);
  EXPECT_DOUBLE_EQ(s4.max, 4.0);
  EXPECT_DOUBLE_EQ(s4.mean, 2.5);
  EXPECT_NEAR(s4.standard_deviation, std::sqrt(5.0 / 3.0), 1e-15);

  // 101 values: definition 7 lands exactly on order statistics 1, 50 and 99 (0-based).
  std::vector<double> x(101);
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = draw_offset({.kind = distribution_kind::normal, .sigma = 1.0}, sample_uniform(11, i, 0));
  std::vector<double> sorted = x;
  std::sort(sorted.begin(), sorted.end());
  const summary_statistics s = summarize(x);
  EXPECT_EQ(s.p01, sorted[1]);
  EXPECT_EQ(s.p50, sorted[50]);
  EXPECT_EQ(s.p99, sorted[99]);
  // Between order statistics: the linear interpolation, against the sorted copy.
  for (double p : {0.0, 0.013, 0.25, 0.5, 0.777, 1.0}) {
    const double h = 100.0 * p;
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const double expected =
        lo >= 100 ? sorted[100] : sorted[lo] + (h - std::floor(h)) * (sorted[lo + 1] - sorted[lo]);
    EXPECT_DOUBLE_EQ(quantile_sorted(sorted, p), expected) << p;
  }
  EXPECT_THROW((void)quantile_sorted({}, 0.5), input_error);
}

TEST(MonteCarloStatistics, WilsonIntervalKnownValue) {
  const proportion_interval w = wilson_interval(1, 10);
  EXPECT_NEAR(w.estimate, 0.1, 1e-15);
  EXPECT_NEAR(w.lower, 0.0179, 5e-5);
  EXPECT_NEAR(w.upper, 0.4042, 5e-5);
  const proportion_interval zero = wilson_interval(0, 50);
  EXPECT_EQ(zero.lower, 0.0);
  EXPECT_GT(zero.upper, 0.0);
  const proportion_interval none = wilson_interval(0, 0);
  EXPECT_EQ(none.lower, 0.0);
  EXPECT_EQ(none.upper, 1.0);
}

// Coverage on Bernoulli trials of known p: 4000 experiments of n = 200 each; the fraction of
// intervals holding p must be 95% within 4 binomial standard errors (4 x 0.0034) plus the
// discreteness of the Wilson interval's coverage (Brown et al. 2001: within about 1% at n = 200).
TEST(MonteCarloStatistics, WilsonIntervalCoverage) {
  constexpr std::size_t experiments = 4000;
  constexpr std::size_t n = 200;
  for (double p : {0.05, 0.2, 0.5}) {
    std::size_t covered = 0;
    for (std::size_t e = 0; e < experiments; ++e) {
      std::size_t k = 0;
      for (std::size_t t = 0; t < n; ++t)
        k += sample_uniform(2024, e, t) < p ? 1 : 0;
      const proportion_interval w = wilson_interval(k, n);
      covered += (w.lower <= p && p <= w.upper) ? 1 : 0;
    }
    const double coverage = static_cast<double>(covered) / experiments;
    const double se = std::sqrt(0.95 * 0.05 / experiments);
    EXPECT_NEAR(coverage, 0.95, 4 * se + 0.01) << "p = " << p;
  }
}

dispersion_plan freeflyer_plan();  // below
dispersion_plan guided_plan();

TEST(MonteCarloSamples, PackRoundTrips) {
  sample_result r;
  r.index = 123456789;
  r.inputs = {1.5, -0.25, 1e-300};
  r.end = sample_outcome::skip_out;
  r.peak_load_g = 3.25;
  // The peaks by phase (an arbitrary set of distinct values; a NaN opening is written empty).
  r.entry_max_load_g = 2.875;
  r.entry_max_load_altitude_m = 42200.5;
  r.entry_max_load_time_s = 395.75;
  r.opening_max_load_g = std::numeric_limits<double>::quiet_NaN();
  r.touchdown_load_g = 3.125;
  r.downrange_m = 1.23456789e6;
  r.end_velocity_m_s = 70.4;  // Earth-relative and inertial: both carried
  r.end_inertial_velocity_m_s = 470.5;
  r.guidance_miss_m = 36.5;
  r.guidance_downrange_error_m = -20.25;
  r.guidance_crossrange_error_m = std::numeric_limits<double>::quiet_NaN();  // (written empty)
  r.site_miss_m = 1234.5;
  const sample_result back = unpack(pack(r), 3);
  EXPECT_EQ(back.site_miss_m, r.site_miss_m);
  EXPECT_EQ(back.end_velocity_m_s, r.end_velocity_m_s);
  EXPECT_EQ(back.end_inertial_velocity_m_s, r.end_inertial_velocity_m_s);
  EXPECT_EQ(back.index, r.index);
  EXPECT_EQ(back.inputs, r.inputs);
  EXPECT_EQ(back.end, r.end);
  const dispersion_plan plan = freeflyer_plan();
  EXPECT_EQ(io::montecarlo_csv_row(back, plan), io::montecarlo_csv_row(r, plan));
  EXPECT_EQ(back.guidance_downrange_error_m, -20.25);
  EXPECT_EQ(back.entry_max_load_g, 2.875);
  EXPECT_EQ(back.entry_max_load_altitude_m, 42200.5);
  EXPECT_EQ(back.entry_max_load_time_s, 395.75);
  EXPECT_TRUE(std::isnan(back.opening_max_load_g));
  EXPECT_EQ(back.touchdown_load_g, 3.125);
  EXPECT_NE(io::montecarlo_csv_row(r, plan).find(",3.25,0,0,2.875,42200.5,395.75,,3.125,"),
            std::string::npos)
      << io::montecarlo_csv_row(r, plan);
  // A guided plan's row ends with the miss and its parts, a NaN as an empty field.
  const dispersion_plan guided = guided_plan();
  EXPECT_EQ(io::montecarlo_csv_row(back, guided), io::montecarlo_csv_row(r, guided));
  EXPECT_TRUE(io::montecarlo_csv_row(r, guided).ends_with(",36.5,-20.25,\n"));
  EXPECT_FALSE(io::montecarlo_csv_row(r, plan).ends_with(",36.5,-20.25,\n"));
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const input_error& e) {
    return e.what();
  }
  return "";
}

const char* base_scenario = R"(name = "t"
[planet]
constants = "thesis"
[orbit]
apogee = "180 nmi"
perigee = "150 nmi"
[entry]
altitude = "350000 ft"
flight_path_angle = "-3 deg"
[vehicle]
mass = "1.553 slug"
reference_area = "1.396 ft2"
nose_radius = "8 in"
[aerodynamics]
lift_coefficient = 0.1
drag_coefficient = 0.27
[atmosphere]
model = "thesis"
[integrator]
relative_tolerance = 1e-6
[stop]
altitude = "10000 ft"
)";

std::vector<dispersion> parse(const std::string& table) {
  const std::string text = std::string(base_scenario) + "[dispersions]\n" + table;
  const scenario s = io::parse_scenario(text, "mc.toml");
  return io::parse_dispersions(toml::parse(text), "mc.toml", s);
}

TEST(MonteCarloDispersionFile, ReadsEveryForm) {
  const std::vector<dispersion> d = parse(
      "\"entry.flight_path_angle\" = { normal = \"0.1 deg\" }\n"
      "\"vehicle.mass\" = { uniform = [\"-2 %\", \"2 %\"] }\n"
      "\"aerodynamics.bank_angle\" = { truncated_normal = \"0.2 deg\", bounds = [\"-0.5 deg\", "
      "\"0.5 deg\"] }\n"
      "\"orbit.burn_error\" = { normal = \"1 ft/s\" }\n"
      "\"atmosphere.density_scale\" = { normal = 0.05 }\n");
  ASSERT_EQ(d.size(), 5u);
  EXPECT_EQ(d[0].key, "entry.flight_path_angle");
  EXPECT_NEAR(d[0].sigma, 0.1 * units::deg, 1e-15);
  EXPECT_FALSE(d[0].relative);
  // In the order they are applied (docs/montecarlo.md), not of the file.
  EXPECT_EQ(d[1].key, "orbit.burn_error");
  EXPECT_NEAR(d[1].sigma, 0.3048, 1e-15);
  EXPECT_EQ(d[2].key, "vehicle.mass");
  EXPECT_TRUE(d[2].relative);
  EXPECT_DOUBLE_EQ(d[2].lower, -0.02);
  EXPECT_EQ(d[3].kind, distribution_kind::truncated_normal);
  EXPECT_NEAR(d[3].upper, 0.5 * units::deg, 1e-15);
  EXPECT_EQ(d[4].key, "atmosphere.density_scale");
  EXPECT_DOUBLE_EQ(d[4].sigma, 0.05);
}

TEST(MonteCarloDispersionFile, ErrorsNameFileLineAndKey) {
  // (A count is swept, not dispersed: its draws would not be whole.)
  const std::string unknown =
      error_of([] { parse("\"integrator.max_steps\" = { normal = 100 }\n"); });
  EXPECT_NE(unknown.find("mc.toml:24: [dispersions] \"integrator.max_steps\""), std::string::npos)
      << unknown;
  EXPECT_NE(unknown.find("entry.flight_path_angle"), std::string::npos) << unknown;
  const std::string unit =
      error_of([] { parse("\"entry.flight_path_angle\" = { normal = \"0.1 ft\" }\n"); });
  EXPECT_NE(unit.find("mc.toml:24:"), std::string::npos) << unit;
  EXPECT_NE(unit.find("an angle"), std::string::npos) << unit;
  EXPECT_NE(error_of([] {
              parse("\"vehicle.mass\" = { normal = \"-1 %\" }\n");
            }).find("sigma must be positive"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              parse("\"vehicle.mass\" = { uniform = [\"2 %\", \"-2 %\"] }\n");
            }).find("lower bound"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              parse("\"vehicle.mass\" = { uniform = [\"-2 %\", \"0.1 kg\"] }\n");
            }).find("mixes"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              parse("\"vehicle.mass\" = { truncated_normal = \"1 %\" }\n");
            }).find("needs bounds"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              parse("\"aerodynamics.bank_angle\" = { normal = \"1 %\" }\n");
            }).find("value that is 0"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              parse("\"vehicle.mass\" = { normal = \"1 %\", sigma = 1 }\n");
            }).find("unknown field"),
            std::string::npos);
  // The scenario reader checks the table too.
  const std::string via_reader = error_of([] {
    (void)io::parse_scenario(std::string(base_scenario) + "[dispersions]\n\"x.y\" = 1\n",
                             "mc.toml");
  });
  EXPECT_NE(via_reader.find("mc.toml:24: [dispersions] \"x.y\""), std::string::npos) << via_reader;
}

dispersion_plan freeflyer_plan() {
  io::scenario_input in = io::load_scenario(examples + "freeflyer-montecarlo.toml");
  return make_plan(std::move(in.s), std::move(in.dispersions));
}

dispersion_plan guided_plan() {
  io::scenario_input in = io::load_scenario(examples + "guided-capsule-montecarlo.toml");
  return make_plan(std::move(in.s), std::move(in.dispersions));
}

TEST(MonteCarloDispersions, AnglesAreWrittenInDegrees) {
  // Issue 15: a sample's angle reads in degrees in the CSV, --replay and Python (the keys'
  // dimension says which are angles; 1 deg = pi/180 rad exactly as core/units.hpp defines it).
  const dispersion_plan plan = freeflyer_plan();
  ASSERT_EQ(plan.dispersions[0].key, "entry.flight_path_angle");
  EXPECT_EQ(value_column(plan.dispersions[0]), "entry.flight_path_angle_deg");
  EXPECT_DOUBLE_EQ(column_value(plan.dispersions[0], -3.0 * units::deg), -3.0);
  const auto heading = std::find_if(plan.dispersions.begin(), plan.dispersions.end(),
                                    [](const dispersion& d) { return d.key == "entry.heading"; });
  ASSERT_NE(heading, plan.dispersions.end());
  EXPECT_EQ(value_column(*heading), "entry.heading_deg");
  const dispersion rate{.key = "guidance.bank_rate_limit"};
  EXPECT_EQ(value_column(rate), "guidance.bank_rate_limit_deg_s");
  EXPECT_DOUBLE_EQ(column_value(rate, 20.0 * units::deg), 20.0);
}

TEST(MonteCarloDispersions, ApplyToTheScenario) {
  const dispersion_plan plan = freeflyer_plan();
  ASSERT_EQ(plan.dispersions.size(), 7u);
  // Zero offsets give the nominal scenario (the burn error of 0 re-derives the same angle).
  const std::vector<double> zero(plan.dispersions.size(), 0.0);
  const dispersed_scenario nominal = apply_dispersions(plan, zero);
  EXPECT_EQ(nominal.status, sample_status::flown);
  EXPECT_NEAR(nominal.s.entry.flight_path_angle_rad, -3.0 * units::deg, 1e-12);
  EXPECT_DOUBLE_EQ(nominal.s.vehicle.mass_kg, plan.nominal.vehicle.mass_kg);
  // A larger (more negative) burn steepens the entry; +2 % of mass is 1.02 m.
  std::vector<double> off = zero;
  off[1] = -1.0;  // orbit.burn_error: -1 m/s
  off[3] = 0.02;  // vehicle.mass (after the angle, the burn and the heading)
  const dispersed_scenario d = apply_dispersions(plan, off);
  // (The aimed angle stays; the burn as made reaches a steeper one.)
  EXPECT_EQ(d.s.entry.flight_path_angle_rad, plan.nominal.entry.flight_path_angle_rad);
  EXPECT_LT(flown_flight_path_angle(d.s).value(), -3.0 * units::deg);
  EXPECT_DOUBLE_EQ(d.s.vehicle.mass_kg, plan.nominal.vehicle.mass_kg * 1.02);
  EXPECT_DOUBLE_EQ(d.value[1], -1.0);
  EXPECT_EQ(plan.dispersions[1].key, "orbit.burn_error");
  EXPECT_EQ(plan.dispersions[3].key, "vehicle.mass");
  // A burn of +500 m/s more (the burn nearly undone) no longer reaches the entry altitude.
  off[1] = 500.0;
  const dispersed_scenario none = apply_dispersions(plan, off);
  EXPECT_EQ(none.status, sample_status::no_entry);
  // The burn error drawn, and no value for the dispersions after the check that failed (never
  // applied: empty fields in the CSV, not zeros).
  EXPECT_EQ(none.value[1], 500.0);
  EXPECT_TRUE(std::isnan(none.value[3])) << none.value[3];
}

// Any dispersible key of the registry disperses through its own setter (issue 16): a canopy's by
// its name, a scale on the aerodynamic coefficients. The values are the nominal plus the offset
// (absolute) or times 1 + offset (relative), so they are checked exactly.
TEST(MonteCarloDispersions, CanopyAndScaleKeys) {
  io::scenario_input in = io::load_scenario_text(
      std::string(base_scenario) +
          "[[parachute]]\nname = \"drogue\"\ndrag_area = \"0.5 m2\"\ndeploy_altitude = \"3 km\"\n"
          "[dispersions]\n\"parachute.drogue.deploy_altitude\" = { normal = \"100 m\" }\n"
          "\"parachute.drogue.drag_area\" = { uniform = [\"-10 %\", \"10 %\"] }\n"
          "\"aerodynamics.drag_scale\" = { normal = 0.02 }\n",
      "mc.toml");
  const dispersion_plan plan = make_plan(std::move(in.s), std::move(in.dispersions));
  ASSERT_EQ(plan.dispersions.size(), 3u);
  // Applied in registry order: the aerodynamics before the canopy, its size before its trigger.
  EXPECT_EQ(plan.dispersions[0].key, "aerodynamics.drag_scale");
  EXPECT_EQ(plan.dispersions[1].key, "parachute.drogue.drag_area");
  EXPECT_EQ(plan.dispersions[2].key, "parachute.drogue.deploy_altitude");
  EXPECT_EQ(value_column(plan.dispersions[1]), "parachute.drogue.drag_area_m2");
  EXPECT_EQ(column_value(plan.dispersions[1], 0.55), 0.55);  // SI, as it is
  const double offsets[] = {0.03, 0.1, -50.0};
  const dispersed_scenario d = apply_dispersions(plan, offsets);
  ASSERT_EQ(d.status, sample_status::flown) << d.reason;
  EXPECT_EQ(d.s.aero.drag_scale, 1.03);
  EXPECT_EQ(d.s.parachutes[0].drag_area_m2, 0.5 * 1.1);
  EXPECT_EQ(d.s.parachutes[0].trigger_level, 2950.0);
  // The scale multiplies the constant CD in the run's model.
  EXPECT_EQ(make_aero_model(d.s.aero).constant_coefficients().drag_coefficient, 0.27 * 1.03);
  // A draw outside a key's range is an invalid sample with the key's own message.
  const double negative[] = {-1.5, 0.0, 0.0};
  const dispersed_scenario bad = apply_dispersions(plan, negative);
  EXPECT_EQ(bad.status, sample_status::invalid_input);
  EXPECT_EQ(bad.reason, "aerodynamics.drag_scale: drag_scale must be positive");
  // (Found by the validation after every draw was applied: each holds its value.)
  EXPECT_EQ(bad.value[0], 1.0 - 1.5);
  EXPECT_EQ(bad.value[1], 0.5);  // its offset 0: the nominal 0.5 m2
}

// The same samples, bit for bit, on one and on two threads, and for a sample run alone.
TEST(MonteCarloSamples, DeterministicAcrossThreadCounts) {
  const dispersion_plan plan = freeflyer_plan();
  constexpr std::size_t n = 24;
  const auto run = [&](unsigned threads) {
    std::vector<std::string> rows;
    const std::size_t done = io::run_ordered(
        n, [&](std::size_t i) { return run_sample(plan, 99, i); },
        [&](sample_result&& r) { rows.push_back(io::montecarlo_csv_row(r, plan)); },
        {.threads = threads, .window = 3, .stop = nullptr});
    EXPECT_EQ(done, n);
    return rows;
  };
  const std::vector<std::string> one = run(1);
  EXPECT_EQ(run(2), one);
  EXPECT_EQ(io::montecarlo_csv_row(run_sample(plan, 99, 17), plan), one[17]);
  for (std::size_t i = 0; i < n; ++i)
    EXPECT_EQ(one[i].substr(0, one[i].find(',')), std::to_string(i));
}

TEST(MonteCarloSamples, StopKeepsAContiguousPrefix) {
  std::atomic<bool> stop{false};
  std::vector<std::uint64_t> seen;
  const std::size_t done = io::run_ordered(
      1000,
      [&](std::size_t i) {
        if (i == 10)
          stop = true;
        sample_result r;
        r.index = i;
        return r;
      },
      [&](sample_result&& r) { seen.push_back(r.index); },
      {.threads = 2, .window = 4, .stop = &stop});
  EXPECT_EQ(done, seen.size());
  EXPECT_LT(done, 1000u);
  for (std::size_t i = 0; i < seen.size(); ++i)
    EXPECT_EQ(seen[i], i);
}

// One thread runs inline: the stop raised while task 10 runs is seen before task 11 starts, so
// exactly 0..10 are consumed (a pool would also finish tasks already claimed).
TEST(MonteCarloSamples, OneThreadStopsRightAfterTheTaskThatRaisedIt) {
  std::atomic<bool> stop{false};
  std::vector<std::uint64_t> seen;
  const std::size_t done = io::run_ordered(
      1000,
      [&](std::size_t i) {
        stop = stop || i == 10;
        sample_result r;
        r.index = i;
        return r;
      },
      [&](sample_result&& r) { seen.push_back(r.index); },
      {.threads = 1, .window = 0, .stop = &stop});
  EXPECT_EQ(done, 11u);
  ASSERT_EQ(seen.size(), 11u);
  EXPECT_EQ(seen.back(), 10u);
}

// Every result consumed once and in order when the ring is small against the thread count and
// results are delivered in batches (the consumer wakes per batch, the ring wraps many times).
TEST(MonteCarloSamples, SmallRingDeliversEveryResultOnceInOrder) {
  for (const std::size_t window : {1u, 2u, 5u, 64u}) {
    std::vector<std::uint64_t> seen;
    const std::size_t done = io::run_ordered(
        5000,
        [&](std::size_t i) {
          sample_result r;
          r.index = i;
          return r;
        },
        [&](sample_result&& r) { seen.push_back(r.index); },
        {.threads = 3, .window = window, .stop = nullptr});
    EXPECT_EQ(done, 5000u);
    ASSERT_EQ(seen.size(), 5000u);
    for (std::size_t i = 0; i < seen.size(); ++i)
      ASSERT_EQ(seen[i], i) << "window " << window;
  }
}

// An exception from a task ends the run and is rethrown once every thread has joined.
TEST(MonteCarloSamples, AnExceptionInATaskIsRethrown) {
  std::size_t consumed = 0;
  EXPECT_THROW(
      (void)io::run_ordered(
          1000,
          [&](std::size_t i) {
            if (i == 100)
              throw input_error("task 100");
            return sample_result{};
          },
          [&](sample_result&&) { ++consumed; }, {.threads = 2, .window = 8, .stop = nullptr}),
      input_error);
  EXPECT_LE(consumed, 100u);
}

TEST(MonteCarloSummary, CountsOutcomesAndLimits) {
  summary_accumulator acc({.max_load_g = 2.0});
  for (int i = 0; i < 10; ++i) {
    sample_result r;
    r.index = static_cast<std::uint64_t>(i);
    r.peak_load_g = i;
    r.end = i == 9 ? sample_outcome::no_entry : sample_outcome::stop_altitude;
    acc.add(r);
  }
  EXPECT_EQ(acc.finished(), 10u);
  EXPECT_EQ(acc.flown(), 9u);
  EXPECT_EQ(acc.count(sample_outcome::no_entry), 1u);
  ASSERT_TRUE(acc.load_limit());
  EXPECT_EQ(acc.load_limit()->breaking, 6u);  // 3..8
  EXPECT_EQ(acc.load_limit()->of, 9u);
  EXPECT_DOUBLE_EQ(acc.statistics(summary_quantity::peak_load_g).p50, 4.0);
}

// --- The burn's dispersions and the site (issue 17) ---

// A circular orbit by elements (two-body, no J2), the vehicle 10 deg past the node at the epoch,
// a retrograde burn at an argument of latitude of 100 deg; a capsule to the ground.
constexpr const char* placed_capsule = R"(
[planet]
rotation = true
[orbit]
semi_major_axis = "6778137 m"
eccentricity = 0
inclination = "51.6 deg"
raan = "100 deg"
argument_of_latitude = "10 deg"
epoch = 2024-03-20T00:00:00Z
[burn]
argument_of_latitude = "100 deg"
delta_v = "120 m/s"
[entry]
altitude = "100 km"
[vehicle]
mass = "2900 kg"
reference_area = "3.8 m2"
[aerodynamics]
drag_coefficient = 1.2
[integrator]
relative_tolerance = 1e-8
)";

dispersion normal_of(std::string key, double sigma) {
  return {.key = std::move(key), .kind = distribution_kind::normal, .sigma = sigma};
}

TEST(MonteCarloBurnDispersions, BurnTimeShiftsTheSolvedTimeOfAnyTiming) {
  const scenario s = io::parse_scenario(placed_capsule, "placed.toml");
  const dispersion_plan plan = make_plan(s, {normal_of("burn.time", 1.0)});
  // The nominal's burn, fired at an argument of latitude, is pinned to its time after the epoch.
  // On a circular two-body orbit the argument of latitude advances at the mean motion
  // n = sqrt(GM / a^3) (WGS 84's GM, 3.986004418e14 m3/s2): 90 deg from 10 deg takes
  // (pi / 2) / n.
  const double n = std::sqrt(3.986004418e14 / std::pow(6778137.0, 3));
  ASSERT_EQ(plan.nominal.burn->when, burn_timing::time);
  ASSERT_TRUE(plan.nominal.burn->time_s);
  EXPECT_NEAR(*plan.nominal.burn->time_s, 0.5 * std::numbers::pi / n, 1e-6);
  // The same burn: the pinned one is fired from the same state.
  const burn_state given = solve_burn(s), pinned = solve_burn(plan.nominal);
  EXPECT_NEAR(norm(given.before.position_m - pinned.before.position_m), 0.0, 1e-6);
  // A draw of +2 s fires it 2 s later, the value recorded is the time fired.
  const std::vector<double> offsets = {2.0};
  const dispersed_scenario d = apply_dispersions(plan, offsets);
  ASSERT_EQ(d.status, sample_status::flown) << d.reason;
  EXPECT_EQ(*d.s.burn->time_s, *plan.nominal.burn->time_s + 2.0);
  EXPECT_EQ(d.value[0], *plan.nominal.burn->time_s + 2.0);
  EXPECT_EQ(value_column(plan.dispersions[0]), "burn.time_s");
}

TEST(MonteCarloBurnDispersions, BurnTimePinsAUtcTimeAndAnApogee) {
  const std::string text = placed_capsule;
  const auto pinned_time = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    const dispersion_plan plan =
        make_plan(io::parse_scenario(t, "placed.toml"), {normal_of("burn.time", 1.0)});
    EXPECT_EQ(plan.nominal.burn->when, burn_timing::time);
    EXPECT_FALSE(plan.nominal.burn->time_unix_s);
    return plan.nominal.burn->time_s.value_or(-1.0);
  };
  // A UTC time half an hour after the epoch (2024-03-20T00:00:00Z): 1800 s after it.
  EXPECT_DOUBLE_EQ(pinned_time("argument_of_latitude = \"100 deg\"", "time = 2024-03-20T00:30:00Z"),
                   1800.0);
  // The first apogee of an ellipse (e = 0.01) from its perigee at the epoch: half a period,
  // pi / n, on the two-body orbit (n = sqrt(GM / a^3)).
  std::string from =
      "eccentricity = 0\ninclination = \"51.6 deg\"\nraan = \"100 deg\"\n"
      "argument_of_latitude = \"10 deg\"";
  std::string to =
      "eccentricity = 0.01\ninclination = \"51.6 deg\"\nraan = \"100 deg\"\n"
      "true_anomaly = \"0 deg\"";
  std::string t = text;
  t.replace(t.find(from), from.size(), to);
  const std::string timing = "argument_of_latitude = \"100 deg\"";
  t.replace(t.find(timing), timing.size(), "at = \"apogee\"");
  const dispersion_plan plan =
      make_plan(io::parse_scenario(t, "placed.toml"), {normal_of("burn.time", 1.0)});
  const double n = std::sqrt(3.986004418e14 / std::pow(6778137.0, 3));
  ASSERT_TRUE(plan.nominal.burn->time_s);
  EXPECT_NEAR(*plan.nominal.burn->time_s, std::numbers::pi / n, 1e-6);
}

TEST(MonteCarloBurnDispersions, SizeAndDirectionAreOffsetsInTheirUnits) {
  const scenario s = io::parse_scenario(placed_capsule, "placed.toml");
  const dispersion_plan plan =
      make_plan(s, {normal_of("burn.yaw", 1.0 * units::deg), normal_of("burn.delta_v", 0.5),
                    normal_of("burn.pitch", 1.0 * units::deg)});
  // Registry order: delta_v, pitch, yaw.
  ASSERT_EQ(plan.dispersions.size(), 3u);
  EXPECT_EQ(value_column(plan.dispersions[0]), "burn.delta_v_m_s");
  EXPECT_EQ(value_column(plan.dispersions[1]), "burn.pitch_deg");
  EXPECT_EQ(value_column(plan.dispersions[2]), "burn.yaw_deg");
  const std::vector<double> offsets = {-0.5, 2.0 * units::deg, -1.0 * units::deg};
  const dispersed_scenario d = apply_dispersions(plan, offsets);
  ASSERT_EQ(d.status, sample_status::flown) << d.reason;
  EXPECT_EQ(*d.s.burn->delta_v_m_s, 119.5);
  EXPECT_DOUBLE_EQ(d.s.burn->pitch_rad, 2.0 * units::deg);
  EXPECT_DOUBLE_EQ(d.s.burn->yaw_rad, -1.0 * units::deg);
  EXPECT_DOUBLE_EQ(column_value(plan.dispersions[1], d.value[1]), 2.0);
  // The timing is left as given (no burn.time dispersed).
  EXPECT_EQ(d.s.burn->when, burn_timing::argument_of_latitude);
}

TEST(MonteCarloBurnDispersions, RefusedWithoutABurnAndAsAPercentOfATime) {
  const scenario freeflyer = freeflyer_plan().nominal;  // the thesis's orbit, no [burn]
  for (const char* key : {"burn.time", "burn.delta_v", "burn.pitch", "burn.yaw"}) {
    const std::string e = error_of([&] { make_plan(freeflyer, {normal_of(key, 1.0)}); });
    EXPECT_EQ(e, std::string(key) + ": the scenario has no [burn]") << e;
  }
  const scenario s = io::parse_scenario(placed_capsule, "placed.toml");
  dispersion relative = normal_of("burn.time", 0.01);
  relative.relative = true;
  const std::string e = error_of([&] { make_plan(s, {relative}); });
  EXPECT_NE(e.find("burn.time: a relative (%) dispersion has nothing to be a fraction of; give it "
                   "in the key's units (s)"),
            std::string::npos)
      << e;
}

TEST(MonteCarloSite, MissIsTheGreatCircleDistanceOfReentryTarget) {
  const scenario s = io::parse_scenario(placed_capsule, "placed.toml");
  dispersion_plan plan = make_plan(s, {});
  const trajectory_result t = run_trajectory(s, {.record_samples = false});
  ASSERT_EQ(t.end, outcome::ground);
  ASSERT_TRUE(t.touchdown);
  const double lat = t.touchdown->state.latitude_rad, lon = t.touchdown->state.longitude_rad;
  // A site 1 deg north of the touchdown on its meridian: on the sphere (the planet's shape here)
  // the great-circle distance is R pi / 180 with R = 6378137 m (the site's radius, WGS 84's
  // equatorial radius on the sphere): 111319.49 m.
  plan.site = landing_site{lat + 1.0 * units::deg, lon};
  const sample_result r = run_sample(plan, 1, 0);
  ASSERT_EQ(r.end, sample_outcome::ground);
  EXPECT_NEAR(r.site_miss_m, 6378137.0 * std::numbers::pi / 180.0, 1e-6);
  // The same number as reentry target's miss (the distance part of miss_about_track).
  const vec3 site = targeting::fixed_position(s, plan.site->latitude_rad, lon);
  const targeting::track_miss m = targeting::miss_about_track(
      targeting::fixed_position(s, t.entry.latitude_rad, t.entry.longitude_rad),
      targeting::fixed_position(s, lat, lon), site, norm(site));
  EXPECT_EQ(r.site_miss_m, m.distance_m);
  // A sample that did not land has none; the summary leaves it out and counts it.
  summary_accumulator acc;
  acc.measure_site_misses();
  acc.add(r);
  sample_result skipped;
  skipped.end = sample_outcome::skip_out;
  skipped.site_miss_m = std::numeric_limits<double>::quiet_NaN();
  acc.add(skipped);
  EXPECT_EQ(acc.site_miss_statistics().count, 1u);
  EXPECT_EQ(acc.site_miss_statistics().mean, r.site_miss_m);
  EXPECT_EQ(acc.footprint().count(), 1u);
  EXPECT_EQ(acc.finished(), 2u);
}

TEST(MonteCarloSite, EllipseAboutTheSite) {
  // An ellipse of semi-axes 30 and 10 km (k = 3: sigma 10 and 3.33 km), its major axis at 30 deg
  // from east toward north, centred at 47 deg N, 70 deg E on the footprint's sphere.
  footprint_ellipse e;
  e.mean_latitude_rad = 47.0 * units::deg;
  e.mean_longitude_rad = 70.0 * units::deg;
  e.semi_major_m = 30e3;
  e.semi_minor_m = 10e3;
  e.angle_rad = 30.0 * units::deg;
  e.k = 3.0;
  const double r = e.radius_m;
  // A site 15 km from the centre along the major axis (half the semi-axis: 1.5 sigma), placed by
  // the footprint's projection (east = R cos(lat0) dlon, north = R dlat).
  const double east = 15e3 * std::cos(e.angle_rad), north = 15e3 * std::sin(e.angle_rad);
  const double site_lat = e.mean_latitude_rad + north / r;
  const double site_lon = e.mean_longitude_rad + east / (r * std::cos(e.mean_latitude_rad));
  const ellipse_about_site a = about_site(e, site_lat, site_lon);
  EXPECT_NEAR(a.centre_east_m, -east, 1e-6);
  EXPECT_NEAR(a.centre_north_m, -north, 1e-6);
  // The centre's distance is the great circle's (the haversine formula), 7.1 m short of the
  // projection's 15 km here: the east offset is measured on the mean's parallel.
  const double h = std::pow(std::sin((site_lat - e.mean_latitude_rad) / 2.0), 2) +
                   std::cos(site_lat) * std::cos(e.mean_latitude_rad) *
                       std::pow(std::sin((site_lon - e.mean_longitude_rad) / 2.0), 2);
  EXPECT_NEAR(a.centre_distance_m, 2.0 * r * std::asin(std::sqrt(h)), 1e-6);
  EXPECT_NEAR(a.site_sigma, 1.5, 1e-9);
  EXPECT_TRUE(a.site_inside);
  // 8 km along the minor axis: 2.4 sigma, inside; 12 km: 3.6 sigma, outside.
  const auto on_minor = [&](double d) {
    const double de = -d * std::sin(e.angle_rad), dn = d * std::cos(e.angle_rad);
    return about_site(e, e.mean_latitude_rad + dn / r,
                      e.mean_longitude_rad + de / (r * std::cos(e.mean_latitude_rad)));
  };
  EXPECT_NEAR(on_minor(8e3).site_sigma, 2.4, 1e-9);
  EXPECT_TRUE(on_minor(8e3).site_inside);
  EXPECT_NEAR(on_minor(12e3).site_sigma, 3.6, 1e-9);
  EXPECT_FALSE(on_minor(12e3).site_inside);
  // A site across the antimeridian from the mean is taken the short way round.
  e.mean_longitude_rad = 179.9 * units::deg;
  const ellipse_about_site w = about_site(e, e.mean_latitude_rad, -179.9 * units::deg);
  EXPECT_NEAR(w.centre_east_m, -r * std::cos(e.mean_latitude_rad) * 0.2 * units::deg, 1e-6);
  // A far site: the centre's distance is the great circle's, not the projection's. On the
  // parallel 60 N, 90 deg of longitude east of the mean: the projection's east offset is
  // R cos(60 deg) pi/2 = 5,009,377 m; the central angle is acos(sin^2 60 + cos^2 60 cos 90) =
  // acos(3/4) (the spherical law of cosines), 4,609,698 m.
  e.mean_latitude_rad = 60.0 * units::deg;
  e.mean_longitude_rad = 10.0 * units::deg;
  const ellipse_about_site far = about_site(e, 60.0 * units::deg, 100.0 * units::deg);
  EXPECT_NEAR(far.centre_east_m, -r * 0.5 * std::numbers::pi / 2.0, 1e-6);
  EXPECT_NEAR(far.centre_north_m, 0.0, 1e-9);
  EXPECT_NEAR(far.centre_distance_m, r * std::acos(0.75), 1e-6);
}

}  // namespace
}  // namespace reentry
