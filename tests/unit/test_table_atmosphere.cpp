// The `table` atmosphere (core/atmosphere/table_atmosphere.hpp) and its CSV reader
// (io/atmosphere_table_csv.hpp).
//
// References
//   U.S. Standard Atmosphere, 1976 (NOAA-S/T 76-1562): sea level T = 288.15 K, rho = 1.2250 kg/m3,
//   p = 101325 Pa, speed of sound 340.294 m/s; at 11 km T = 216.65 K, speed of sound 295.070 m/s.
//   Everything else is hand-computed in the comment beside it.
#include <gtest/gtest.h>

#include <unistd.h>
#include "support/test_support.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/atmosphere/table_atmosphere.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "io/atmosphere_table_csv.hpp"

namespace reentry {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

double relative_error(double value, double expected) {
  return std::abs(value - expected) / std::abs(expected);
}

// ---------------------------------------------------------------------------------------------
// Interpolation

// ln-linear interpolation of an exponential is exact (ln rho is linear in h), so two rows of
// rho0 exp(-h/H) reproduce the profile everywhere between them, and, by the end segment's scale
// height, outside them too. Only rounding remains: a few ulps.
TEST(TableAtmosphere, ReproducesAnExponentialProfileExactly) {
  const double rho0_kg_m3 = 1.225;
  const double scale_height_m = 7200.0;
  const auto exact = [&](double h_m) { return rho0_kg_m3 * std::exp(-h_m / scale_height_m); };
  const table_atmosphere table({0.0, 20000.0}, {exact(0.0), exact(20000.0)});
  for (double h_m = 0.0; h_m <= 20000.0; h_m += 250.0)
    EXPECT_LT(relative_error(table.sample(h_m).density_kg_m3, exact(h_m)), 1e-14) << h_m;
  for (const double h_m : {-3000.0, -1.0, 20000.5, 35000.0, 80000.0})
    EXPECT_LT(relative_error(table.sample(h_m).density_kg_m3, exact(h_m)), 1e-13) << h_m;
}

TEST(TableAtmosphere, InterpolatesLinearlyInLogDensity) {
  const table_atmosphere table({0.0, 1000.0}, {1.0, 0.25});
  // Halfway in h is the geometric mean: sqrt(1 * 0.25) = 0.5; a quarter of the way is
  // 0.25^(1/4) = 1/sqrt(2). (Linear in rho would give 0.625 and 0.8125.)
  EXPECT_NEAR(table.sample(500.0).density_kg_m3, 0.5, 1e-15);
  EXPECT_NEAR(table.sample(250.0).density_kg_m3, 0.70710678118654752, 1e-15);
}

TEST(TableAtmosphere, ReturnsEachRowExactlyAtItsAltitude) {
  const std::vector<double> h_m{-500.0, 0.0, 11000.0, 20000.0};
  const std::vector<double> rho_kg_m3{1.2985, 1.225, 0.36392, 0.088035};
  const std::vector<double> t_k{291.4, 288.15, 216.65, 216.65};
  const table_atmosphere table(h_m, rho_kg_m3, t_k);
  for (std::size_t i = 0; i < h_m.size(); ++i) {
    const atmosphere_sample s = table.sample(h_m[i]);
    EXPECT_EQ(s.density_kg_m3, rho_kg_m3[i]) << i;
    EXPECT_EQ(s.temperature_k.value(), t_k[i]) << i;
  }
}

// Many rows: the binary search must pick the segment around the altitude.
TEST(TableAtmosphere, FindsTheRightSegmentAmongManyRows) {
  std::vector<double> h_m, rho_kg_m3;
  // Scale height changing row to row, so a wrong segment gives a wrong density.
  double ln_rho = 0.0;
  for (int i = 0; i < 1000; ++i) {
    h_m.push_back(100.0 * i);
    rho_kg_m3.push_back(std::exp(ln_rho));
    ln_rho -= 100.0 / (6000.0 + 3.0 * i);
  }
  const table_atmosphere table(h_m, rho_kg_m3);
  for (int i = 0; i < 999; i += 37) {
    const double h = h_m[i] + 30.0;  // 30% of the way through segment i
    const double expected = rho_kg_m3[i] * std::pow(rho_kg_m3[i + 1] / rho_kg_m3[i], 0.3);
    EXPECT_LT(relative_error(table.sample(h).density_kg_m3, expected), 1e-13) << h;
  }
}

// US 1976 sea level and 11 km as two rows: temperature linear between them, pressure = rho R T,
// speed of sound sqrt(1.4 R T) with R = R*/M0 = 8314.32/28.9644 J/(kg K).
TEST(TableAtmosphere, TemperaturePressureAndSpeedOfSound) {
  const table_atmosphere table({0.0, 11000.0}, {1.2250, 0.36392}, {288.15, 216.65});
  EXPECT_TRUE(table.has_temperature());
  EXPECT_DOUBLE_EQ(table_atmosphere::gas_constant_j_kg_k, 8314.32 / 28.9644);

  const atmosphere_sample sea_level = table.sample(0.0);
  EXPECT_NEAR(sea_level.pressure_pa.value(), 101325.0, 0.5);  // US 1976 p0, from rho0 R T0
  EXPECT_NEAR(sea_level.speed_of_sound_m_s.value(), 340.294, 5e-4);
  EXPECT_NEAR(table.sample(11000.0).speed_of_sound_m_s.value(), 295.070, 5e-4);

  // Halfway: T = (288.15 + 216.65) / 2 = 252.4 K; rho = sqrt(1.2250 * 0.36392).
  const atmosphere_sample mid = table.sample(5500.0);
  const double rho_mid = std::sqrt(1.2250 * 0.36392);
  EXPECT_NEAR(mid.temperature_k.value(), 252.4, 1e-12);
  EXPECT_NEAR(mid.density_kg_m3, rho_mid, 1e-15);
  const double r = 8314.32 / 28.9644;
  EXPECT_NEAR(mid.pressure_pa.value(), rho_mid * r * 252.4, 1e-9);
  EXPECT_NEAR(mid.speed_of_sound_m_s.value(), std::sqrt(1.4 * r * 252.4), 1e-12);
  // The numbers, for a reader: 0.667684 kg/m3, 48375.18 Pa, 318.486 m/s.
  EXPECT_NEAR(mid.density_kg_m3, 0.667684, 1e-6);
  EXPECT_NEAR(mid.pressure_pa.value(), 48375.18, 0.01);
  EXPECT_NEAR(mid.speed_of_sound_m_s.value(), 318.486, 1e-3);
}

TEST(TableAtmosphere, WithoutTemperatureHasNoPressureOrSpeedOfSound) {
  const table_atmosphere table({0.0, 1000.0}, {1.0, 0.9});
  EXPECT_FALSE(table.has_temperature());
  const atmosphere_sample s = table.sample(500.0);
  EXPECT_FALSE(s.temperature_k.has_value());
  EXPECT_FALSE(s.pressure_pa.has_value());
  EXPECT_FALSE(s.speed_of_sound_m_s.has_value());
}

// Outside the rows: density continues the end segment's exponential, temperature is held.
TEST(TableAtmosphere, ExtrapolatesWithTheEndScaleHeightAndHoldsTemperature) {
  const table_atmosphere table({0.0, 1000.0, 2000.0}, {1.0, 0.5, 0.2}, {300.0, 250.0, 200.0});
  // Above: one more segment height at the top ratio 0.2/0.5: 0.2 * 0.4 = 0.08; half of one:
  // 0.2 * sqrt(0.4).
  EXPECT_LT(relative_error(table.sample(3000.0).density_kg_m3, 0.08), 1e-14);
  EXPECT_LT(relative_error(table.sample(2500.0).density_kg_m3, 0.2 * std::sqrt(0.4)), 1e-14);
  EXPECT_EQ(table.sample(3000.0).temperature_k.value(), 200.0);
  // Below: one segment height down at the bottom ratio 1.0/0.5: 2.0.
  EXPECT_LT(relative_error(table.sample(-1000.0).density_kg_m3, 2.0), 1e-14);
  EXPECT_EQ(table.sample(-1000.0).temperature_k.value(), 300.0);
  // Pressure follows the extrapolated density at the held temperature.
  const double r = table_atmosphere::gas_constant_j_kg_k;
  EXPECT_LT(relative_error(table.sample(3000.0).pressure_pa.value(), 0.08 * r * 200.0), 1e-14);
  // Very high up the density underflows towards 0 but stays finite and non-negative.
  const double far = table.sample(1e7).density_kg_m3;
  EXPECT_TRUE(std::isfinite(far));
  EXPECT_GE(far, 0.0);
}

TEST(TableAtmosphere, RangeBreakpointsAndName) {
  const table_atmosphere table({-100.0, 0.0, 5000.0}, {1.3, 1.2, 0.7});
  EXPECT_EQ(table.name(), "table");
  EXPECT_EQ(table.valid_range().lower_m, -100.0);
  EXPECT_EQ(table.valid_range().upper_m, 5000.0);
  EXPECT_EQ(table.breakpoints_m(), (std::vector<double>{-100.0, 0.0, 5000.0}));
  EXPECT_EQ(table.row_count(), 3u);
}

// ---------------------------------------------------------------------------------------------
// Core validation: each message names the row and the value.

TEST(TableAtmosphereErrors, NeedsTwoRows) {
  EXPECT_CONTAINS(error_of([] { table_atmosphere({0.0}, {1.0}); }), "at least 2 rows");
  EXPECT_CONTAINS(error_of([] { table_atmosphere({0.0}, {1.0}); }), "; got 1");
  EXPECT_CONTAINS(error_of([] { table_atmosphere({}, {}); }), "; got 0");
}

TEST(TableAtmosphereErrors, ColumnLengthsMustMatch) {
  EXPECT_CONTAINS(error_of([] {
                    table_atmosphere({0.0, 1.0}, {1.0});
                  }),
                  "altitude_m has 2 rows but density_kg_m3 has 1");
  EXPECT_CONTAINS(error_of([] {
                    table_atmosphere({0.0, 1.0}, {1.0, 0.5}, {280.0});
                  }),
                  "temperature_k has 1");
}

TEST(TableAtmosphereErrors, AltitudesStrictlyIncreasing) {
  const std::string message = error_of([] {
    table_atmosphere({0.0, 6000.0, 5000.0}, {1.0, 0.5, 0.4});
  });
  EXPECT_CONTAINS(message, "altitude_m[2] = 5000 is not above altitude_m[1] = 6000");
  EXPECT_CONTAINS(error_of([] {
                    table_atmosphere({0.0, 0.0}, {1.0, 0.5});
                  }),
                  "altitude_m[1] = 0 is not above altitude_m[0] = 0");
  EXPECT_CONTAINS(error_of([] {
                    table_atmosphere({0.0, nan}, {1.0, 0.5});
                  }),
                  "altitude_m[1] = nan is not a finite number");
}

TEST(TableAtmosphereErrors, DensitiesPositiveAndFinite) {
  EXPECT_CONTAINS(error_of([] {
                    table_atmosphere({0.0, 1.0}, {1.0, 0.0});
                  }),
                  "density_kg_m3[1] = 0 must be a finite number greater than 0");
  EXPECT_CONTAINS(error_of([] {
                    table_atmosphere({0.0, 1.0}, {-1.5, 0.5});
                  }),
                  "density_kg_m3[0] = -1.5");
  EXPECT_CONTAINS(error_of([] {
                    table_atmosphere({0.0, 1.0}, {1.0, inf});
                  }),
                  "density_kg_m3[1] = inf");
}

TEST(TableAtmosphereErrors, TemperaturesPositive) {
  EXPECT_CONTAINS(error_of([] {
                    table_atmosphere({0.0, 1.0}, {1.0, 0.5}, {280.0, -3.0});
                  }),
                  "temperature_k[1] = -3 must be a finite number greater than 0");
}

TEST(TableAtmosphereErrors, ValuesNoAtmosphereHolds) {
  // A temperature of 1e308 K gave a speed of sound of inf (sqrt(gamma R T) overflows in R T); a
  // density of 1e308 an extrapolation that overflowed inside the table. The limits:
  // table_atmosphere.hpp (water's density; ten times the hottest thermosphere).
  EXPECT_CONTAINS(error_of([] {
                    table_atmosphere({0.0, 1.0}, {1.2, 1.0}, {288.0, 1e308});
                  }),
                  "temperature_k[1] = 1e+308 is over 20000 K");
  EXPECT_CONTAINS(error_of([] {
                    table_atmosphere({0.0, 1.0}, {1e308, 1.0});
                  }),
                  "density_kg_m3[0] = 1e+308 is over 1000 kg/m3");
  // At the limits themselves the table holds, and its speed of sound is finite.
  const table_atmosphere hot({0.0, 1.0}, {1000.0, 1.0}, {288.0, 20000.0});
  EXPECT_TRUE(std::isfinite(*hot.sample(1.0).speed_of_sound_m_s));
  EXPECT_CONTAINS(error_of([] {
                    (void)io::parse_atmosphere_table_csv(
                        "altitude_km,density_kg_m3,temperature_k\n0,1.2,288\n10,1,1e308\n",
                        "t.csv");
                  }),
                  "t.csv:3: temperature_k: 1e308 is over 20000 K");
  EXPECT_CONTAINS(error_of([] {
                    (void)io::parse_atmosphere_table_csv(
                        "altitude_km,density_kg_m3\n0,1e308\n10,1e-308\n", "t.csv");
                  }),
                  "t.csv:2: density_kg_m3: 1e308 is over 1000 kg/m3");
}

TEST(TableAtmosphereErrors, NanAltitudeIsRefused) {
  const table_atmosphere table({0.0, 1.0}, {1.0, 0.5});
  EXPECT_CONTAINS(error_of([&] { (void)table.sample(nan); }), "altitude is NaN");
  // Far below a table whose density falls with height, the continuation overflows.
  EXPECT_CONTAINS(error_of([&] { (void)table.sample(-1e6); }), "overflows");
}

// ---------------------------------------------------------------------------------------------
// CSV

TEST(TableAtmosphereCsv, ParsesCommentsBlankLinesAndCrlf) {
  const table_atmosphere table = io::parse_atmosphere_table_csv(
      "# a profile\r\n\r\naltitude_m,density_kg_m3\r\n  # indented comment\r\n0, 1.225\r\n"
      "1000 ,1.1117\r\n\r\n",
      "inline.csv");
  EXPECT_EQ(table.altitude_m(), (std::vector<double>{0.0, 1000.0}));
  EXPECT_EQ(table.density_kg_m3(), (std::vector<double>{1.225, 1.1117}));
  EXPECT_FALSE(table.has_temperature());
}

TEST(TableAtmosphereCsv, FindsColumnsByNameInAnyOrder) {
  const table_atmosphere table = io::parse_atmosphere_table_csv(
      "temperature_k,density_kg_m3,altitude_m\n288.15,1.225,0\n216.65,0.36392,11000\n", "t.csv");
  EXPECT_EQ(table.altitude_m(), (std::vector<double>{0.0, 11000.0}));
  EXPECT_EQ(table.density_kg_m3(), (std::vector<double>{1.225, 0.36392}));
  EXPECT_EQ(table.temperature_k(), (std::vector<double>{288.15, 216.65}));
}

// Non-SI columns are converted once, here (core/units.hpp: 1 ft = 0.3048 m,
// 1 slug/ft3 = 515.3788... kg/m3, 1 degR = 5/9 K).
TEST(TableAtmosphereCsv, ConvertsUnits) {
  const table_atmosphere english = io::parse_atmosphere_table_csv(
      "altitude_ft,density_slug_ft3,temperature_degR\n0,0.0023769,518.67\n"
      "+1e4,1.7556e-3,483.01\n",
      "english.csv");
  EXPECT_DOUBLE_EQ(english.altitude_m()[1], 3048.0);
  EXPECT_DOUBLE_EQ(english.density_kg_m3()[0], 0.0023769 * units::slug_per_ft3);
  EXPECT_NEAR(english.density_kg_m3()[0], 1.22500, 5e-5);  // the US 1976 sea-level value
  EXPECT_DOUBLE_EQ(english.temperature_k()[0], 288.15);

  const table_atmosphere km =
      io::parse_atmosphere_table_csv("ALTITUDE_KM,Density_kg_m3\n0,1.225\n11,0.36392\n", "km.csv");
  EXPECT_EQ(km.altitude_m()[1], 11000.0);
}

TEST(TableAtmosphereCsvErrors, Empty) {
  EXPECT_CONTAINS(error_of([] { (void)io::parse_atmosphere_table_csv("", "e.csv"); }),
                  "e.csv: the file is empty");
  EXPECT_CONTAINS(error_of([] { (void)io::parse_atmosphere_table_csv(" \n\r\n", "e.csv"); }),
                  "e.csv: the file is empty");
  EXPECT_CONTAINS(error_of([] { (void)io::parse_atmosphere_table_csv("# only\n\n#x\n", "c.csv"); }),
                  "c.csv: no header line");
}

TEST(TableAtmosphereCsvErrors, NoDataRowsOrOnlyOne) {
  EXPECT_CONTAINS(error_of([] {
                    (void)io::parse_atmosphere_table_csv("# t\naltitude_m,density_kg_m3\n# n\n",
                                                         "h.csv");
                  }),
                  "h.csv:2: no data rows after the header");
  EXPECT_CONTAINS(error_of([] {
                    (void)io::parse_atmosphere_table_csv("altitude_m,density_kg_m3\n\n0,1.2\n",
                                                         "one.csv");
                  }),
                  "one.csv:3: only one data row");
}

TEST(TableAtmosphereCsvErrors, UnknownOrMissingColumns) {
  EXPECT_CONTAINS(error_of([] {
                    (void)io::parse_atmosphere_table_csv(
                        "# c\naltitude_m,pressure_pa\n0,101325\n1,101300\n", "u.csv");
                  }),
                  "u.csv:2: pressure_pa: unknown column \"pressure_pa\"; expected altitude_m");
  // A file without a header: its first row is read as one and refused.
  EXPECT_CONTAINS(
      error_of([] { (void)io::parse_atmosphere_table_csv("0,1.225\n1000,1.11\n", "n.csv"); }),
      "n.csv:1: 0: unknown column");
  EXPECT_CONTAINS(
      error_of([] { (void)io::parse_atmosphere_table_csv("altitude_m\n0\n1\n", "m.csv"); }),
      "m.csv:1: no density column");
  EXPECT_CONTAINS(
      error_of([] { (void)io::parse_atmosphere_table_csv("density_kg_m3\n1\n0.5\n", "m.csv"); }),
      "m.csv:1: no altitude column");
  EXPECT_CONTAINS(error_of([] {
                    (void)io::parse_atmosphere_table_csv(
                        "altitude_m,density_kg_m3,altitude_km\n0,1,0\n1,0.5,0.001\n", "d.csv");
                  }),
                  "d.csv:1: altitude_km: a second altitude column (the first is \"altitude_m\"");
  EXPECT_CONTAINS(error_of([] {
                    (void)io::parse_atmosphere_table_csv("altitude_m,,density_kg_m3\n", "x.csv");
                  }),
                  "x.csv:1: header column 2 is empty");
}

TEST(TableAtmosphereCsvErrors, MalformedNumber) {
  EXPECT_CONTAINS(error_of([] {
                    (void)io::parse_atmosphere_table_csv(
                        "altitude_m,density_kg_m3\n0,1.225\n1000,1.2x\n", "bad.csv");
                  }),
                  "bad.csv:3: density_kg_m3: \"1.2x\" is not a number");
  EXPECT_CONTAINS(error_of([] {
                    (void)io::parse_atmosphere_table_csv(
                        "altitude_km,density_kg_m3\n0,1.225\n,1.1\n", "bad.csv");
                  }),
                  "bad.csv:3: altitude_km: empty field");
  EXPECT_CONTAINS(error_of([] {
                    (void)io::parse_atmosphere_table_csv(
                        "altitude_m,density_kg_m3\n0,1.225\n1e999,1.1\n", "bad.csv");
                  }),
                  "bad.csv:3: altitude_m: \"1e999\" is out of the range");
}

TEST(TableAtmosphereCsvErrors, WrongNumberOfFields) {
  EXPECT_CONTAINS(error_of([] {
                    (void)io::parse_atmosphere_table_csv(
                        "altitude_m,density_kg_m3\n0,1.225\n\n1000,1.1,7\n", "f.csv");
                  }),
                  "f.csv:4: 3 fields where the header (line 1: \"altitude_m,density_kg_m3\") "
                  "has 2");
  EXPECT_CONTAINS(error_of([] {
                    (void)io::parse_atmosphere_table_csv("altitude_m,density_kg_m3\n0\n", "f.csv");
                  }),
                  "f.csv:2: 1 fields");
}

TEST(TableAtmosphereCsvErrors, DensityPositiveAndFinite) {
  const auto parse_with_density = [](const std::string& density) {
    return error_of([&] {
      (void)io::parse_atmosphere_table_csv(
          "altitude_m,density_kg_m3\n0,1.225\n1000," + density + "\n", "rho.csv");
    });
  };
  EXPECT_CONTAINS(parse_with_density("0"), "rho.csv:3: density_kg_m3: 0 must be greater than 0");
  EXPECT_CONTAINS(parse_with_density("-0.5"),
                  "rho.csv:3: density_kg_m3: -0.5 must be greater than 0");
  EXPECT_CONTAINS(parse_with_density("inf"),
                  "rho.csv:3: density_kg_m3: \"inf\" is not a finite number");
  EXPECT_CONTAINS(parse_with_density("nan"),
                  "rho.csv:3: density_kg_m3: \"nan\" is not a finite number");
}

TEST(TableAtmosphereCsvErrors, TemperaturePositive) {
  EXPECT_CONTAINS(error_of([] {
                    (void)io::parse_atmosphere_table_csv(
                        "altitude_m,density_kg_m3,temperature_degR\n0,1.2,500\n1,1.1,-1\n",
                        "t.csv");
                  }),
                  "t.csv:3: temperature_degR: -1 must be greater than 0");
}

// The example of the issue: line 7 repeats a lower altitude than line 6.
TEST(TableAtmosphereCsvErrors, AltitudeNotIncreasing) {
  const std::string text =
      "# profile\n"
      "altitude_m,density_kg_m3\n"
      "0,1.225\n"
      "2000,1.0066\n"
      "4000,0.81935\n"
      "6000,0.66011\n"
      "5000,0.73612\n";
  EXPECT_CONTAINS(error_of([&] { (void)io::parse_atmosphere_table_csv(text, "atm.csv"); }),
                  "atm.csv:7: altitude_m: 5000 is not above the previous row's 6000 (line 6)");
  EXPECT_CONTAINS(error_of([] {
                    (void)io::parse_atmosphere_table_csv(
                        "altitude_ft,density_kg_m3\n0,1.2\n0,1.1\n", "eq.csv");
                  }),
                  "eq.csv:3: altitude_ft: 0 is not above the previous row's 0 (line 2)");
}

// ---------------------------------------------------------------------------------------------
// Files

class TableAtmosphereFile : public ::testing::Test {
 protected:
  void SetUp() override {
    // One directory per test and process: CTest may run tests of several builds at once.
    m_dir = std::filesystem::temp_directory_path() /
            ("reentry_table_atmosphere_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(m_dir);
  }
  void TearDown() override {
    std::error_code ignored;
    std::filesystem::remove_all(m_dir, ignored);
  }
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path path = m_dir / name;
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }
  std::filesystem::path m_dir;
};

TEST_F(TableAtmosphereFile, ReadsAFile) {
  const std::string path = write("us1976.csv",
                                 "# US 1976, two rows\n"
                                 "altitude_km,density_kg_m3,temperature_k\n"
                                 "0,1.2250,288.15\n"
                                 "11,0.36392,216.65\n");
  const table_atmosphere table = io::read_atmosphere_table_csv(path);
  EXPECT_EQ(table.row_count(), 2u);
  EXPECT_NEAR(table.sample(0.0).speed_of_sound_m_s.value(), 340.294, 5e-4);
}

TEST_F(TableAtmosphereFile, ErrorsNameTheFile) {
  const std::string missing = (m_dir / "missing.csv").string();
  const std::string message = error_of([&] { (void)io::read_atmosphere_table_csv(missing); });
  EXPECT_CONTAINS(message, missing + ": atmosphere table file not found");

  EXPECT_CONTAINS(error_of([&] { (void)io::read_atmosphere_table_csv(m_dir.string()); }),
                  "is a directory");

  const std::string empty = write("empty.csv", "");
  EXPECT_CONTAINS(error_of([&] { (void)io::read_atmosphere_table_csv(empty); }),
                  empty + ": the file is empty");

  const std::string bad = write("bad.csv", "altitude_m,density_kg_m3\n0,1.225\n1000,1.2x\n");
  EXPECT_CONTAINS(error_of([&] { (void)io::read_atmosphere_table_csv(bad); }),
                  bad + ":3: density_kg_m3: \"1.2x\" is not a number");
}

TEST_F(TableAtmosphereFile, UnreadableFile) {
  if (::geteuid() == 0)
    GTEST_SKIP() << "root reads any file";
  const std::string path = write("locked.csv", "altitude_m,density_kg_m3\n0,1\n1,0.5\n");
  std::filesystem::permissions(path, std::filesystem::perms::none);
  EXPECT_CONTAINS(error_of([&] { (void)io::read_atmosphere_table_csv(path); }),
                  path + ": cannot open the atmosphere table file for reading");
}

}  // namespace
}  // namespace reentry
