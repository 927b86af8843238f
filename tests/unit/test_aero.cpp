// Aerodynamic coefficients (core/entry/aero.hpp) and their CSV reader (io/aero_table_csv.hpp).
//
// References
//   S. W. Moss, "Determination of Reentry Parameters During Descent from Low Earth Orbit", M.S.
//   thesis, University of Tennessee, 1991: Figure 14 (LTD.DAT, the STS-4 coefficients against
//   altitude) and Chapter 3's SCAN rule ("If the altitude falls between table entries, the data
//   from the higher altitude is selected"), as core/legacy/taylor_density.cpp implements it.
//   Linear values are hand-computed in the comment beside them.
#include <gtest/gtest.h>

#include <unistd.h>
#include "support/test_support.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "core/entry/aero.hpp"
#include "core/error.hpp"
#include "core/legacy/taylor_density.hpp"
#include "core/units.hpp"
#include "io/aero_table_csv.hpp"
#include "io/legacy_files.hpp"

namespace reentry {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

// Thesis Figure 14, as printed: altitude [ft], CL, CD, L/D, bank [deg]. Rows run downward.
const std::vector<legacy::aero_row> k_figure14 = {
    {265000., .75, .72, 1.04, .0},     {250000., .75, .72, 1.04, -74.0},
    {247000., .83, .76, 1.09, -72.0},  {245000., .81, .75, 1.08, -73.0},
    {243000., .86, .78, 1.10, -78.0},  {242000., .80, .77, 1.04, -78.0},
    {240000., .78, .78, 1.00, -71.0},  {238000., .76, .76, 1.00, -68.0},
    {237000., .78, .75, 1.04, -64.0},  {234000., .82, .74, 1.14, -63.0},
    {232000., .82, .75, 1.09, -70.0},  {230000., .83, .75, 1.11, -70.0},
    {229000., .87, .84, 1.04, -60.0},  {227000., .88, .85, 1.04, -60.0},
    {225000., .87, .84, 1.04, -60.0},  {222000., .87, .83, 1.05, -60.0},
    {220000., .86, .82, 1.05, -60.0},  {217000., .86, .81, 1.06, -60.0},
    {214000., .85, .80, 1.06, -60.0},  {211000., .85, .80, 1.06, -60.0},
    {209000., .87, .82, 1.06, -60.0},  {207000., .88, .82, 1.07, -63.0},
    {203000., .90, .84, 1.07, -60.0},  {200000., .90, .83, 1.08, -60.0},
    {197000., .91, .84, 1.08, -64.0},  {193000., .93, .87, 1.07, -66.0},
    {189000., .92, .87, 1.06, -58.0},  {186000., .91, .84, 1.08, -52.0},
    {182000., 1.00, 1.06, .94, -58.0},
};

// The legacy rows as a modern table: SI, ascending.
aero_table table_of(const std::vector<legacy::aero_row>& rows, aero_interpolation interpolation) {
  aero_table t{.key = aero_key::altitude, .interpolation = interpolation};
  for (auto row = rows.rbegin(); row != rows.rend(); ++row) {
    t.key_values.push_back(row->altitude_ft * units::ft);
    t.lift_coefficient.push_back(row->lift_coefficient);
    t.drag_coefficient.push_back(row->drag_coefficient);
    t.bank_rad.push_back(row->bank_deg * units::deg);
  }
  return t;
}

aero_coefficients at_altitude_ft(const aero_model& model, double altitude_ft) {
  return model.at({.altitude_m = altitude_ft * units::ft});
}

// The modern model's step_above must select the same row SCAN does: the same CL, CD and bank,
// exactly (SCAN's L/D column is not part of the modern model).
void expect_same_as_scan(const aero_model& model, const std::vector<legacy::aero_row>& rows,
                         double altitude_ft) {
  const legacy::aero_row expected = legacy::scan(rows, altitude_ft);
  const aero_coefficients got = at_altitude_ft(model, altitude_ft);
  EXPECT_EQ(got.lift_coefficient, expected.lift_coefficient) << altitude_ft << " ft";
  EXPECT_EQ(got.drag_coefficient, expected.drag_coefficient) << altitude_ft << " ft";
  EXPECT_EQ(got.bank_rad, expected.bank_deg * units::deg) << altitude_ft << " ft";
}

// A small table for hand values: rows at 0, 1000 and 3000 m.
aero_table hand_table(aero_key key, aero_interpolation interpolation) {
  return {.key = key,
          .interpolation = interpolation,
          .key_values = {0.0, 1000.0, 3000.0},
          .lift_coefficient = {0.1, 0.3, 0.2},
          .drag_coefficient = {1.0, 2.0, 0.0},
          .bank_rad = {0.0, 0.5, -0.5}};
}

void expect_coefficients(const aero_coefficients& got, double cl, double cd, double bank_rad,
                         const std::string& where) {
  EXPECT_NEAR(got.lift_coefficient, cl, 1e-15) << where;
  EXPECT_NEAR(got.drag_coefficient, cd, 1e-15) << where;
  EXPECT_NEAR(got.bank_rad, bank_rad, 1e-15) << where;
}

// ---------------------------------------------------------------------------------------------
// Constant

TEST(AeroModel, ConstantIsTheSameEverywhere) {
  const aero_model model =
      aero_model::constant({.lift_coefficient = 0.1, .drag_coefficient = 0.27, .bank_rad = 0.2});
  EXPECT_FALSE(model.is_table());
  EXPECT_FALSE(model.needs_mach());
  for (const aero_query q : {aero_query{}, aero_query{.altitude_m = 1e6, .mach = 30, .time_s = 1e4},
                             aero_query{.altitude_m = -50.0, .mach = nan, .time_s = nan}}) {
    const aero_coefficients c = model.at(q);
    EXPECT_EQ(c.lift_coefficient, 0.1);
    EXPECT_EQ(c.drag_coefficient, 0.27);
    EXPECT_EQ(c.bank_rad, 0.2);
  }
  EXPECT_EQ(model.constant_coefficients().drag_coefficient, 0.27);
}

// A ballistic vehicle: CL = 0 and no bank unless given.
TEST(AeroModel, ConstantBallistic) {
  const aero_model model = aero_model::constant({.drag_coefficient = 1.2});
  const aero_coefficients c = model.at({.altitude_m = 30000.0});
  EXPECT_EQ(c.lift_coefficient, 0.0);
  EXPECT_EQ(c.drag_coefficient, 1.2);
  EXPECT_EQ(c.bank_rad, 0.0);
}

TEST(AeroModelErrors, ConstantRefusesNegativeOrNonFiniteCoefficients) {
  EXPECT_CONTAINS(error_of([] { (void)aero_model::constant({.drag_coefficient = -0.5}); }),
                  "drag_coefficient = -0.5 is negative; expected CD >= 0");
  EXPECT_CONTAINS(error_of([] { (void)aero_model::constant({.drag_coefficient = nan}); }),
                  "drag_coefficient = nan is not a finite number");
  EXPECT_CONTAINS(error_of([] {
                    (void)aero_model::constant({.lift_coefficient = inf, .drag_coefficient = 1});
                  }),
                  "lift_coefficient = inf is not a finite number");
  EXPECT_CONTAINS(
      error_of([] { (void)aero_model::constant({.drag_coefficient = 1, .bank_rad = nan}); }),
      "bank_rad = nan is not a finite number");
}

// ---------------------------------------------------------------------------------------------
// step_above is SCAN

TEST(AeroModel, StepAboveEqualsLegacyScanOnFigure14) {
  const aero_model model =
      aero_model::from_table(table_of(k_figure14, aero_interpolation::step_above));
  EXPECT_TRUE(model.is_table());
  EXPECT_EQ(model.key(), aero_key::altitude);
  EXPECT_FALSE(model.needs_mach());
  ASSERT_EQ(model.breakpoints().size(), k_figure14.size());

  // On every row, 1 ft above and below it, and halfway to the next.
  for (std::size_t i = 0; i < k_figure14.size(); ++i) {
    const double z = k_figure14[i].altitude_ft;
    for (const double offset_ft : {0.0, 1.0, -1.0, 0.25, -0.25})
      expect_same_as_scan(model, k_figure14, z + offset_ft);
    if (i + 1 < k_figure14.size())
      expect_same_as_scan(model, k_figure14, (z + k_figure14[i + 1].altitude_ft) / 2.0);
  }
  // The whole descent, every 50 ft, from far above the table to the ground.
  for (double z = 400000.0; z >= 0.0; z -= 50.0)
    expect_same_as_scan(model, k_figure14, z);
}

TEST(AeroModel, StepAboveSpotValuesOfFigure14) {
  const aero_model model =
      aero_model::from_table(table_of(k_figure14, aero_interpolation::step_above));
  // Exactly on a row: that row.
  expect_coefficients(at_altitude_ft(model, 234000.0), .82, .74, -63.0 * units::deg, "234000 ft");
  // Between rows: the higher one (234,000 ft is above 233,000 ft; 237,000 above 235,000).
  expect_coefficients(at_altitude_ft(model, 233000.0), .82, .74, -63.0 * units::deg, "233000 ft");
  expect_coefficients(at_altitude_ft(model, 235000.0), .78, .75, -64.0 * units::deg, "235000 ft");
  // The top row, and just above it: no aerodynamic force at all.
  expect_coefficients(at_altitude_ft(model, 265000.0), .75, .72, 0.0, "265000 ft");
  expect_coefficients(at_altitude_ft(model, 265000.5), 0.0, 0.0, 0.0, "265000.5 ft");
  expect_coefficients(at_altitude_ft(model, 350000.0), 0.0, 0.0, 0.0, "350000 ft");
  expect_coefficients(model.at({.altitude_m = inf}), 0.0, 0.0, 0.0, "inf");
  // Below the last row: the last row, down to the ground and below it.
  expect_coefficients(at_altitude_ft(model, 181999.0), 1.00, 1.06, -58.0 * units::deg, "181999");
  expect_coefficients(at_altitude_ft(model, 0.0), 1.00, 1.06, -58.0 * units::deg, "0 ft");
  expect_coefficients(at_altitude_ft(model, -1000.0), 1.00, 1.06, -58.0 * units::deg, "-1000");
}

// examples/sts4-aero.csv and examples/legacy/sts4-toprow/LTD.DAT are the same table: read by
// their own readers, the modern step_above and SCAN give the same coefficients.
TEST(AeroModel, Sts4ExampleCsvMatchesTheLegacyTopRowTable) {
  const std::string root = REENTRY_SOURCE_DIR;
  const aero_table table = io::read_aero_table_csv(
      root + "/examples/sts4-aero.csv", aero_key::altitude, aero_interpolation::step_above);
  const std::string ltd = root + "/examples/legacy/sts4-toprow/LTD.DAT";
  const std::vector<legacy::aero_row> rows = io::parse_ltd_dat(io::read_text_file(ltd), ltd);

  ASSERT_EQ(table.key_values.size(), 30u);  // Figure 14's 29 rows and the 350,000 ft row
  ASSERT_EQ(rows.size(), 30u);
  EXPECT_EQ(table.key_values.front(), 182000.0 * units::ft);
  EXPECT_EQ(table.key_values.back(), 350000.0 * units::ft);

  const aero_model model = aero_model::from_table(table);
  for (double z = 0.0; z <= 400000.0; z += 100.0)
    expect_same_as_scan(model, rows, z);
  // docs/aerodynamics.md's example: 70 km is 229,659 ft, between the 229,000 and 230,000 ft rows.
  expect_coefficients(model.at({.altitude_m = 70000.0}), .83, .75, -70.0 * units::deg, "70 km");
  // The top row carries the 265,000 ft coefficients from the entry altitude down.
  expect_coefficients(at_altitude_ft(model, 349000.0), .75, .72, 0.0, "349000 ft");
  expect_coefficients(at_altitude_ft(model, 350001.0), 0.0, 0.0, 0.0, "350001 ft");
  // Without it, Figure 14 alone has no force between 265,000 and 350,000 ft.
  const aero_model figure14 =
      aero_model::from_table(table_of(k_figure14, aero_interpolation::step_above));
  expect_coefficients(at_altitude_ft(figure14, 349000.0), 0.0, 0.0, 0.0, "Figure 14 alone");
}

// ---------------------------------------------------------------------------------------------
// Linear and step_above by hand

TEST(AeroModel, LinearBetweenRowsByHand) {
  const aero_model model =
      aero_model::from_table(hand_table(aero_key::altitude, aero_interpolation::linear));
  // A quarter of the way from 0 to 1000 m: cl 0.1 + 0.25 * 0.2 = 0.15, cd 1 + 0.25 * 1 = 1.25,
  // bank 0.25 * 0.5 = 0.125.
  expect_coefficients(model.at({.altitude_m = 250.0}), 0.15, 1.25, 0.125, "250 m");
  // Halfway from 1000 to 3000 m: cl 0.25, cd 1.0, bank 0.
  expect_coefficients(model.at({.altitude_m = 2000.0}), 0.25, 1.0, 0.0, "2000 m");
  // Three quarters: cl 0.3 - 0.75 * 0.1 = 0.225, cd 2 - 0.75 * 2 = 0.5, bank 0.5 - 0.75 = -0.25.
  expect_coefficients(model.at({.altitude_m = 2500.0}), 0.225, 0.5, -0.25, "2500 m");
  // On the rows, the rows exactly.
  for (std::size_t i = 0; i < 3; ++i) {
    const aero_table& t = model.table();
    const aero_coefficients c = model.at({.altitude_m = t.key_values[i]});
    EXPECT_EQ(c.lift_coefficient, t.lift_coefficient[i]);
    EXPECT_EQ(c.drag_coefficient, t.drag_coefficient[i]);
    EXPECT_EQ(c.bank_rad, t.bank_rad[i]);
  }
  // Beyond the ends, the end rows (an altitude key too: only step_above cuts the force off).
  expect_coefficients(model.at({.altitude_m = -500.0}), 0.1, 1.0, 0.0, "-500 m");
  expect_coefficients(model.at({.altitude_m = 9000.0}), 0.2, 0.0, -0.5, "9000 m");
}

TEST(AeroModel, StepAboveByHand) {
  const aero_model model =
      aero_model::from_table(hand_table(aero_key::altitude, aero_interpolation::step_above));
  expect_coefficients(model.at({.altitude_m = -1.0}), 0.1, 1.0, 0.0, "-1 m");
  expect_coefficients(model.at({.altitude_m = 0.0}), 0.1, 1.0, 0.0, "0 m");
  expect_coefficients(model.at({.altitude_m = 1e-9}), 0.3, 2.0, 0.5, "1e-9 m");
  expect_coefficients(model.at({.altitude_m = 1000.0}), 0.3, 2.0, 0.5, "1000 m");
  expect_coefficients(model.at({.altitude_m = 1000.001}), 0.2, 0.0, -0.5, "1000.001 m");
  expect_coefficients(model.at({.altitude_m = 3000.0}), 0.2, 0.0, -0.5, "3000 m");
  expect_coefficients(model.at({.altitude_m = 3000.001}), 0.0, 0.0, 0.0, "3000.001 m");
}

// Many rows: the binary search must find the row around the key.
TEST(AeroModel, FindsTheRightRowAmongManyRows) {
  aero_table t{.key = aero_key::time, .interpolation = aero_interpolation::linear};
  for (int i = 0; i < 500; ++i) {
    t.key_values.push_back(2.0 * i);
    t.lift_coefficient.push_back(0.001 * i * i);  // not linear, so a wrong segment shows
    t.drag_coefficient.push_back(1.0 + 0.01 * i);
    t.bank_rad.push_back(0.0);
  }
  const aero_model model = aero_model::from_table(t);
  for (int i = 0; i < 499; i += 7) {
    const double expected = 0.001 * (i * i + 0.25 * ((i + 1) * (i + 1) - i * i));
    EXPECT_NEAR(model.at({.time_s = 2.0 * i + 0.5}).lift_coefficient, expected, 1e-12) << i;
  }
}

// ---------------------------------------------------------------------------------------------
// Mach and time keys: the last row is held above the top

TEST(AeroModel, MachKeyHoldsTheTopRow) {
  const aero_model step =
      aero_model::from_table(hand_table(aero_key::mach, aero_interpolation::step_above));
  EXPECT_TRUE(step.needs_mach());
  EXPECT_EQ(step.key(), aero_key::mach);
  // The altitude and time in the query are not looked at.
  expect_coefficients(step.at({.altitude_m = 1e9, .mach = 500.0, .time_s = -1.0}), 0.3, 2.0, 0.5,
                      "Mach 500");
  expect_coefficients(step.at({.mach = 1000.0}), 0.3, 2.0, 0.5, "Mach 1000");
  expect_coefficients(step.at({.mach = 3000.5}), 0.2, 0.0, -0.5, "Mach 3000.5");
  expect_coefficients(step.at({.mach = inf}), 0.2, 0.0, -0.5, "Mach inf");
  expect_coefficients(step.at({.mach = -1.0}), 0.1, 1.0, 0.0, "below");

  const aero_model linear =
      aero_model::from_table(hand_table(aero_key::mach, aero_interpolation::linear));
  expect_coefficients(linear.at({.mach = 250.0}), 0.15, 1.25, 0.125, "Mach 250");
  expect_coefficients(linear.at({.mach = 1e6}), 0.2, 0.0, -0.5, "Mach 1e6");
}

TEST(AeroModel, TimeKeyHoldsTheTopRow) {
  const aero_model step =
      aero_model::from_table(hand_table(aero_key::time, aero_interpolation::step_above));
  EXPECT_FALSE(step.needs_mach());
  expect_coefficients(step.at({.altitude_m = 1e9, .time_s = 10.0}), 0.3, 2.0, 0.5, "10 s");
  expect_coefficients(step.at({.time_s = 3001.0}), 0.2, 0.0, -0.5, "3001 s");
  expect_coefficients(step.at({.time_s = 1e7}), 0.2, 0.0, -0.5, "1e7 s");

  const aero_model linear =
      aero_model::from_table(hand_table(aero_key::time, aero_interpolation::linear));
  expect_coefficients(linear.at({.time_s = 2000.0}), 0.25, 1.0, 0.0, "2000 s");
  expect_coefficients(linear.at({.time_s = 5000.0}), 0.2, 0.0, -0.5, "5000 s");
}

// One row is a constant, except that step_above by altitude still gives nothing above it.
TEST(AeroModel, OneRow) {
  const aero_table one{.key = aero_key::altitude,
                       .interpolation = aero_interpolation::step_above,
                       .key_values = {120000.0},
                       .lift_coefficient = {0.1},
                       .drag_coefficient = {0.27},
                       .bank_rad = {0.0}};
  const aero_model step = aero_model::from_table(one);
  expect_coefficients(step.at({.altitude_m = 0.0}), 0.1, 0.27, 0.0, "0 m");
  expect_coefficients(step.at({.altitude_m = 120000.0}), 0.1, 0.27, 0.0, "120 km");
  expect_coefficients(step.at({.altitude_m = 120000.1}), 0.0, 0.0, 0.0, "above");
  aero_table linear = one;
  linear.interpolation = aero_interpolation::linear;
  expect_coefficients(aero_model::from_table(linear).at({.altitude_m = 2e5}), 0.1, 0.27, 0.0,
                      "linear, above");
  aero_table mach = one;
  mach.key = aero_key::mach;
  expect_coefficients(aero_model::from_table(mach).at({.mach = 2e5}), 0.1, 0.27, 0.0,
                      "mach, above");
}

TEST(AeroModel, NanKeyIsRefused) {
  const aero_model mach =
      aero_model::from_table(hand_table(aero_key::mach, aero_interpolation::linear));
  EXPECT_CONTAINS(error_of([&] { (void)mach.at({.altitude_m = 1000.0, .mach = nan}); }),
                  "needs an atmosphere that gives a speed of sound");
  const aero_model altitude =
      aero_model::from_table(hand_table(aero_key::altitude, aero_interpolation::step_above));
  EXPECT_CONTAINS(error_of([&] { (void)altitude.at({.altitude_m = nan}); }),
                  "aero table keyed by altitude: altitude_m is NaN");
  const aero_model time =
      aero_model::from_table(hand_table(aero_key::time, aero_interpolation::step_above));
  EXPECT_CONTAINS(error_of([&] { (void)time.at({.time_s = nan}); }), "time_s is NaN");
}

TEST(AeroModel, Names) {
  EXPECT_STREQ(to_string(aero_key::altitude), "altitude");
  EXPECT_STREQ(to_string(aero_key::mach), "mach");
  EXPECT_STREQ(to_string(aero_key::time), "time");
  EXPECT_STREQ(to_string(aero_interpolation::step_above), "step_above");
  EXPECT_STREQ(to_string(aero_interpolation::linear), "linear");
}

// ---------------------------------------------------------------------------------------------
// Table validation: each message names the row (1-based) and the value.

TEST(AeroModelErrors, TableValidation) {
  const auto table_error = [](const std::function<void(aero_table&)>& spoil) {
    aero_table t = hand_table(aero_key::altitude, aero_interpolation::step_above);
    spoil(t);
    return error_of([&] { (void)aero_model::from_table(t); });
  };
  EXPECT_CONTAINS(table_error([](aero_table& t) { t.key_values[2] = 1000.0; }),
                  "aero table: row 3: altitude_m = 1000 is not above row 2's 1000; keys must be "
                  "strictly increasing");
  EXPECT_CONTAINS(table_error([](aero_table& t) { t.key_values[1] = -1.0; }),
                  "row 2: altitude_m = -1 is not above row 1's 0");
  EXPECT_CONTAINS(table_error([](aero_table& t) { t.key_values[0] = nan; }),
                  "row 1: altitude_m = nan is not a finite number");
  EXPECT_CONTAINS(table_error([](aero_table& t) { t.drag_coefficient[1] = -0.25; }),
                  "row 2 (altitude_m = 1000): drag_coefficient = -0.25 is negative; expected "
                  "CD >= 0");
  EXPECT_CONTAINS(table_error([](aero_table& t) { t.drag_coefficient[2] = inf; }),
                  "row 3 (altitude_m = 3000): drag_coefficient = inf is not a finite number");
  EXPECT_CONTAINS(table_error([](aero_table& t) { t.lift_coefficient[0] = nan; }),
                  "row 1 (altitude_m = 0): lift_coefficient = nan is not a finite number");
  EXPECT_CONTAINS(table_error([](aero_table& t) { t.bank_rad[1] = -inf; }),
                  "row 2 (altitude_m = 1000): bank_rad = -inf is not a finite number");
  EXPECT_CONTAINS(table_error([](aero_table& t) { t.bank_rad.pop_back(); }),
                  "altitude_m has 3 rows but bank_rad has 2");
  EXPECT_CONTAINS(table_error([](aero_table& t) { t.lift_coefficient.push_back(0.0); }),
                  "altitude_m has 3 rows but lift_coefficient has 4");
  EXPECT_CONTAINS(table_error([](aero_table& t) { t = aero_table{.key = aero_key::mach}; }),
                  "aero table: no rows");
  EXPECT_CONTAINS(table_error([](aero_table& t) {
                    t.key = aero_key::mach;
                    t.key_values[1] = 0.0;
                  }),
                  "row 2: mach = 0 is not above row 1's 0");
}

// ---------------------------------------------------------------------------------------------
// CSV

aero_table parse(const std::string& text, aero_key key = aero_key::altitude,
                 aero_interpolation interpolation = aero_interpolation::step_above) {
  return io::parse_aero_table_csv(text, "aero.csv", key, interpolation);
}

std::string parse_error(const std::string& text, aero_key key = aero_key::altitude) {
  return error_of([&] { (void)parse(text, key); });
}

TEST(AeroTableCsv, ParsesCommentsBlankLinesCrlfAndByteOrderMark) {
  const aero_table t = parse(
      "\xEF\xBB\xBF# a table\r\n\r\naltitude_m,cl,cd\r\n  # indented comment\r\n0, 0.1,1.0\r\n"
      "1000 ,0.3 , 2\r\n\r\n");
  EXPECT_EQ(t.key, aero_key::altitude);
  EXPECT_EQ(t.interpolation, aero_interpolation::step_above);
  EXPECT_EQ(t.key_values, (std::vector<double>{0.0, 1000.0}));
  EXPECT_EQ(t.lift_coefficient, (std::vector<double>{0.1, 0.3}));
  EXPECT_EQ(t.drag_coefficient, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(t.bank_rad, (std::vector<double>{0.0, 0.0}));  // no bank column: 0
}

// LTD.DAT runs down in altitude; the table is stored ascending, each row kept whole.
TEST(AeroTableCsv, DescendingRowsAreStoredAscending) {
  const aero_table t = parse(
      "altitude_ft,cl,cd,bank_deg\n265000,0.75,0.72,0\n250000,0.75,0.72,-74\n"
      "247000,0.83,0.76,-72\n",
      aero_key::altitude, aero_interpolation::linear);
  EXPECT_EQ(t.interpolation, aero_interpolation::linear);
  EXPECT_EQ(t.key_values,
            (std::vector<double>{247000 * units::ft, 250000 * units::ft, 265000 * units::ft}));
  EXPECT_EQ(t.lift_coefficient, (std::vector<double>{0.83, 0.75, 0.75}));
  EXPECT_EQ(t.drag_coefficient, (std::vector<double>{0.76, 0.72, 0.72}));
  EXPECT_EQ(t.bank_rad, (std::vector<double>{-72 * units::deg, -74 * units::deg, 0.0}));
}

// Units converted once, here (core/units.hpp: 1 ft = 0.3048 m exactly, 1 deg = pi/180 rad).
TEST(AeroTableCsv, ConvertsUnitsAndAcceptsAliasesInAnyOrderAndCase) {
  const aero_table km = parse("CD,Altitude_KM,Lift_Coefficient\n1.2,0,0\n1.3,+1.5e1,0.1\n");
  EXPECT_EQ(km.key_values, (std::vector<double>{0.0, 15000.0}));
  EXPECT_EQ(km.drag_coefficient, (std::vector<double>{1.2, 1.3}));
  EXPECT_EQ(km.lift_coefficient, (std::vector<double>{0.0, 0.1}));

  const aero_table ft = parse("altitude_ft,drag_coefficient,cl,bank_rad\n10000,0.5,0.2,-1.25\n");
  EXPECT_DOUBLE_EQ(ft.key_values[0], 3048.0);
  EXPECT_EQ(ft.bank_rad[0], -1.25);

  const aero_table deg = parse("altitude_m,cl,cd,bank_deg\n0,0,1,90\n");
  EXPECT_DOUBLE_EQ(deg.bank_rad[0], std::numbers::pi / 2.0);
}

TEST(AeroTableCsv, MachAndTimeKeys) {
  const aero_table mach = parse("mach,cl,cd\n2,0.1,1.1\n5,0.3,1.3\n25,0.4,1.4\n", aero_key::mach);
  EXPECT_EQ(mach.key, aero_key::mach);
  EXPECT_EQ(mach.key_values, (std::vector<double>{2.0, 5.0, 25.0}));
  const aero_model model = aero_model::from_table(mach);
  expect_coefficients(model.at({.mach = 30.0}), 0.4, 1.4, 0.0, "Mach 30, held");

  const aero_table time =
      parse("time_s,cl,cd,bank_deg\n600,0.2,1,0\n300,0.3,1,45\n0,0.4,1,60\n", aero_key::time);
  EXPECT_EQ(time.key, aero_key::time);
  EXPECT_EQ(time.key_values, (std::vector<double>{0.0, 300.0, 600.0}));
  EXPECT_DOUBLE_EQ(time.bank_rad[0], 60.0 * units::deg);
}

// cl = lift_to_drag * cd, row by row.
TEST(AeroTableCsv, LiftToDragForm) {
  const aero_table t = parse("altitude_ft,lift_to_drag,cd\n265000,1.04,0.72\n182000,0.94,1.06\n");
  EXPECT_EQ(t.lift_coefficient, (std::vector<double>{0.94 * 1.06, 1.04 * 0.72}));
  EXPECT_EQ(t.drag_coefficient, (std::vector<double>{1.06, 0.72}));
  EXPECT_NEAR(t.lift_coefficient[1], 0.7488, 1e-15);
}

// One row is allowed: a constant (with the altitude key's step_above cut-off above it).
TEST(AeroTableCsv, OneRow) {
  const aero_table t = parse("altitude_ft,cl,cd\n400000,0.1,0.27\n");
  EXPECT_EQ(t.key_values.size(), 1u);
  EXPECT_EQ(t.drag_coefficient[0], 0.27);
}

TEST(AeroTableCsvErrors, EmptyOrNoHeaderOrNoRows) {
  EXPECT_CONTAINS(parse_error(""), "aero.csv: the file is empty");
  EXPECT_CONTAINS(parse_error(" \n\r\n"), "aero.csv: the file is empty");
  EXPECT_CONTAINS(parse_error("# only\n\n# comments\n"), "aero.csv: no header line");
  EXPECT_CONTAINS(parse_error("# t\naltitude_m,cl,cd\n# none\n\n"),
                  "aero.csv:2: no data rows after the header; a table needs at least 1");
}

TEST(AeroTableCsvErrors, UnknownColumn) {
  EXPECT_CONTAINS(parse_error("# c\naltitude_m,cl,cd,alpha_deg\n0,0,1,5\n"),
                  "aero.csv:2: alpha_deg: unknown column \"alpha_deg\"; expected altitude_m, "
                  "altitude_km or altitude_ft; cl (or lift_coefficient) or lift_to_drag; cd (or "
                  "drag_coefficient); optionally bank_deg or bank_rad");
  // A file without a header: its first row is read as one and refused.
  EXPECT_CONTAINS(parse_error("265000,0.75,0.72\n"), "aero.csv:1: 265000: unknown column");
  EXPECT_CONTAINS(parse_error("altitude_m,,cl,cd\n"), "aero.csv:1: header column 2 is empty");
  // Units belong in the name: a bare altitude is unknown.
  EXPECT_CONTAINS(parse_error("altitude,cl,cd\n0,0,1\n"), "aero.csv:1: altitude: unknown column");
}

TEST(AeroTableCsvErrors, MissingColumns) {
  EXPECT_CONTAINS(parse_error("cl,cd\n0,1\n"),
                  "aero.csv:1: no altitude column; add one of altitude_m, altitude_km, "
                  "altitude_ft (the scenario declares this table keyed by altitude)");
  EXPECT_CONTAINS(parse_error("cl,cd\n0,1\n", aero_key::mach),
                  "aero.csv:1: no mach column; add mach (the scenario declares this table keyed "
                  "by mach)");
  EXPECT_CONTAINS(parse_error("cd,cl\n0,1\n", aero_key::time), "aero.csv:1: no time column");
  EXPECT_CONTAINS(parse_error("altitude_m,cd\n0,1\n"),
                  "aero.csv:1: no lift column; add cl (or lift_coefficient), or lift_to_drag");
  EXPECT_CONTAINS(parse_error("altitude_m,lift_to_drag\n0,1\n"),
                  "aero.csv:1: no drag column; add cd (or drag_coefficient)");
}

// A column for another key than the scenario declared: say which it declared.
TEST(AeroTableCsvErrors, AnotherKeysColumn) {
  EXPECT_CONTAINS(parse_error("altitude_ft,cl,cd\n0,0,1\n", aero_key::mach),
                  "aero.csv:1: altitude_ft: \"altitude_ft\" keys a table by altitude, but the "
                  "scenario declares this table keyed by mach; expected mach");
  EXPECT_CONTAINS(parse_error("altitude_m,cl,cd,mach\n0,0,1,2\n"),
                  "aero.csv:1: mach: \"mach\" keys a table by mach, but the scenario declares "
                  "this table keyed by altitude; expected altitude_m, altitude_km or altitude_ft");
  EXPECT_CONTAINS(parse_error("mach,cl,cd\n2,0,1\n", aero_key::time),
                  "declares this table keyed by time; expected time_s");
}

TEST(AeroTableCsvErrors, ColumnsGivenTwice) {
  EXPECT_CONTAINS(parse_error("altitude_ft,cl,cd,lift_to_drag\n0,0,1,0\n"),
                  "aero.csv:1: lift_to_drag: the lift is given twice, as \"cl\" (column 2) and as "
                  "\"lift_to_drag\"; give cl, or lift_to_drag with cd");
  EXPECT_CONTAINS(parse_error("altitude_ft,LIFT_TO_DRAG,cd,cl\n0,0,1,0\n"),
                  "aero.csv:1: cl: the lift is given twice, as \"LIFT_TO_DRAG\" (column 2)");
  EXPECT_CONTAINS(parse_error("altitude_ft,cl,cd,lift_coefficient\n0,0,1,0\n"),
                  "aero.csv:1: lift_coefficient: a second lift column (the first is \"cl\", "
                  "column 2)");
  EXPECT_CONTAINS(parse_error("altitude_ft,altitude_m,cl,cd\n0,0,0,1\n"),
                  "aero.csv:1: altitude_m: a second key column (the first is \"altitude_ft\"");
  EXPECT_CONTAINS(parse_error("altitude_ft,cl,cd,drag_coefficient\n0,0,1,1\n"),
                  "a second drag column");
  EXPECT_CONTAINS(parse_error("altitude_ft,cl,cd,bank_deg,bank_rad\n0,0,1,0,0\n"),
                  "aero.csv:1: bank_rad: a second bank column (the first is \"bank_deg\", column "
                  "4)");
}

TEST(AeroTableCsvErrors, MalformedNumbers) {
  EXPECT_CONTAINS(parse_error("altitude_m,cl,cd\n0,0,1\n1000,0.2x,1\n"),
                  "aero.csv:3: cl: \"0.2x\" is not a number");
  EXPECT_CONTAINS(parse_error("altitude_m,cl,cd\n0,0,1\n,0.2,1\n"),
                  "aero.csv:3: altitude_m: empty field; expected a number");
  EXPECT_CONTAINS(parse_error("altitude_m,cl,cd\n0,0,1e999\n"),
                  "aero.csv:2: cd: \"1e999\" is out of the range of a double");
  // A # after a value is not a comment.
  EXPECT_CONTAINS(parse_error("altitude_m,cl,cd\n0,0,1 # sea level\n"),
                  "aero.csv:2: cd: \"1 # sea level\" is not a number");
  EXPECT_CONTAINS(parse_error("altitude_m,cl,cd,bank_deg\n0,0,1,-\n"),
                  "aero.csv:2: bank_deg: \"-\" is not a number");
}

TEST(AeroTableCsvErrors, NonFiniteValues) {
  EXPECT_CONTAINS(parse_error("altitude_m,cl,cd\n0,0,inf\n"),
                  "aero.csv:2: cd: \"inf\" is not a finite number");
  EXPECT_CONTAINS(parse_error("altitude_m,cl,cd\n0,0,1\nnan,0,1\n"),
                  "aero.csv:3: altitude_m: \"nan\" is not a finite number");
  EXPECT_CONTAINS(parse_error("altitude_m,cl,cd,bank_rad\n0,0,1,-inf\n"),
                  "aero.csv:2: bank_rad: \"-inf\" is not a finite number");
  EXPECT_CONTAINS(parse_error("mach,lift_to_drag,cd\n1,1e200,1e200\n", aero_key::mach),
                  "aero.csv:2: lift_to_drag: 1e200 times cd 1e200 overflows a double");
}

TEST(AeroTableCsvErrors, WrongNumberOfFields) {
  EXPECT_CONTAINS(parse_error("altitude_m,cl,cd\n0,0,1\n\n1000,0,1,7\n"),
                  "aero.csv:4: 4 fields where the header (line 1: \"altitude_m,cl,cd\") has 3");
  EXPECT_CONTAINS(parse_error("altitude_m,cl,cd\n0,0\n"), "aero.csv:2: 2 fields");
}

TEST(AeroTableCsvErrors, BankBeyondAHalfTurn) {
  // The scalar aerodynamics.bank_angle's range, -180 to 180 deg (scenario/keys.cpp): a row of
  // 1e300 deg flew, and the run ended in a step failure with no word of the table.
  EXPECT_CONTAINS(parse_error("altitude_m,cl,cd,bank_deg\n0,0.3,1,0\n1000,0.3,1,1e300\n"),
                  "aero.csv:3: bank_deg: 1e300 is beyond a half turn; expected a bank angle from "
                  "-180 to 180 deg (0: lift up)");
  EXPECT_CONTAINS(parse_error("altitude_m,cl,cd,bank_rad\n0,0.3,1,-3.2\n1000,0.3,1,0\n"),
                  "aero.csv:2: bank_rad: -3.2 is beyond a half turn");
  // A half turn itself is a bank (lift down), in degrees and in radians.
  EXPECT_EQ(parse("altitude_m,cl,cd,bank_deg\n0,0.3,1,-180\n1000,0.3,1,180\n").bank_rad.size(), 2u);
  EXPECT_EQ(
      parse("altitude_m,cl,cd,bank_rad\n0,0.3,1,3.14159265358979\n1000,0.3,1,0\n").bank_rad.size(),
      2u);
}

TEST(AeroTableCsvErrors, NegativeDrag) {
  EXPECT_CONTAINS(parse_error("altitude_m,cl,cd\n0,0,1\n1000,0.1,-0.05\n"),
                  "aero.csv:3: cd: -0.05 is negative; expected a drag coefficient >= 0");
  EXPECT_CONTAINS(parse_error("altitude_m,lift_to_drag,drag_coefficient\n0,1,-1\n"),
                  "aero.csv:2: drag_coefficient: -1 is negative");
}

TEST(AeroTableCsvErrors, KeysNotMonotonic) {
  // Equal first two keys: neither direction.
  EXPECT_CONTAINS(parse_error("altitude_ft,cl,cd\n# top\n265000,0.75,0.72\n265000,0.75,0.72\n"),
                  "aero.csv:4: altitude_ft: 265000 equals the previous row's 265000 (line 3); "
                  "keys must be strictly increasing or strictly decreasing");
  // Downward, then up.
  EXPECT_CONTAINS(parse_error("altitude_ft,cl,cd\n265000,0.75,0.72\n250000,0.75,0.72\n\n"
                              "251000,0.83,0.76\n"),
                  "aero.csv:5: altitude_ft: 251000 is not below the previous row's 250000 (line "
                  "3); the rows run downward from line 2, so keys must keep decreasing");
  // Upward, then a repeat.
  EXPECT_CONTAINS(parse_error("mach,cl,cd\n1,0,1\n2,0,1\n3,0,1\n3,0,1\n", aero_key::mach),
                  "aero.csv:5: mach: 3 is not above the previous row's 3 (line 4); the rows run "
                  "upward from line 2, so keys must keep increasing");
}

// ---------------------------------------------------------------------------------------------
// Files

class AeroTableFile : public ::testing::Test {
 protected:
  void SetUp() override {
    // One directory per test and process: CTest may run tests of several builds at once.
    m_dir = std::filesystem::temp_directory_path() /
            ("reentry_aero_" + std::to_string(::getpid()) + "_" +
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
  static aero_table read(const std::string& path) {
    return io::read_aero_table_csv(path, aero_key::altitude, aero_interpolation::step_above);
  }
  std::filesystem::path m_dir;
};

TEST_F(AeroTableFile, ReadsAFile) {
  const std::string path = write("aero.csv", "altitude_km,cl,cd\n0,0.1,1\n100,0.2,1.5\n");
  const aero_table t = read(path);
  EXPECT_EQ(t.key_values, (std::vector<double>{0.0, 100000.0}));
}

TEST_F(AeroTableFile, ErrorsNameTheFile) {
  const std::string missing = (m_dir / "missing.csv").string();
  EXPECT_CONTAINS(error_of([&] { (void)read(missing); }), missing + ": aero table file not found");
  EXPECT_CONTAINS(error_of([&] { (void)read(m_dir.string()); }),
                  m_dir.string() + ": is a directory, not an aero table file");
  const std::string empty = write("empty.csv", "");
  EXPECT_CONTAINS(error_of([&] { (void)read(empty); }), empty + ": the file is empty");
  const std::string bad = write("bad.csv", "altitude_m,cl,cd\n0,0,1\n1000,0,-1\n");
  EXPECT_CONTAINS(error_of([&] { (void)read(bad); }), bad + ":3: cd: -1 is negative");
}

TEST_F(AeroTableFile, UnreadableFile) {
  if (::geteuid() == 0)
    GTEST_SKIP() << "root reads any file";
  const std::string path = write("locked.csv", "altitude_m,cl,cd\n0,0,1\n");
  std::filesystem::permissions(path, std::filesystem::perms::none);
  EXPECT_CONTAINS(error_of([&] { (void)read(path); }),
                  path + ": cannot open the aero table file for reading");
}

}  // namespace
}  // namespace reentry
