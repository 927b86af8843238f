// The units of the outputs, --units si|english (io/output_units.hpp, docs/units.md "Output
// units"). References: NIST Special Publication 811 (2008), Appendix B.8, whose table gives
// "British thermal unit_IT per square foot second" = 1.135 653 E+04 W/m2, "British thermal
// unit_IT per square foot" = 1.135 653 E+04 J/m2, "foot pound-force" = 1.355 818 E+00 J (seven
// significant digits: checked to half a unit in the seventh), ft = 0.3048 m and nmi = 1852 m
// exactly; and the input parser (io/quantity.hpp), whose factors for the same unit expressions
// the outputs must equal.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "core/units.hpp"
#include "io/output_units.hpp"
#include "io/quantity.hpp"

namespace reentry::io {
namespace {

using Q = output_quantity;

TEST(OutputUnits, EnglishSizesAreNistSp811s) {
  const output_units en{true};
  EXPECT_EQ(en.unit(Q::length).size, 0.3048);
  EXPECT_EQ(en.unit(Q::distance).size, 1852.0);
  EXPECT_EQ(en.unit(Q::speed).size, 0.3048);
  EXPECT_NEAR(en.unit(Q::heat_flux).size, 1.135653e4, 0.5e-6 * 1.135653e4);
  EXPECT_NEAR(en.unit(Q::heat_load).size, 1.135653e4, 0.5e-6 * 1.135653e4);
  EXPECT_NEAR(en.unit(Q::energy).size, 1.355818, 0.5e-6 * 1.355818);
  // B.8's "pound-force" 4.448 222 E+00 N and "pound (avoirdupois)" 4.535 924 E-01 kg (the
  // exact 0.45359237 kg of the 1959 agreement); lbm/s the same size in kg/s.
  EXPECT_NEAR(en.unit(Q::force).size, 4.448222, 0.5e-6 * 4.448222);
  EXPECT_EQ(en.unit(Q::mass).size, 0.45359237);
  EXPECT_EQ(en.unit(Q::mass_flow).size, 0.45359237);
  // BTU_IT = 1055.05585262 J exactly: over 0.3048^2 m2 = 0.09290304 m2.
  EXPECT_DOUBLE_EQ(en.unit(Q::heat_flux).size, 1055.05585262 / 0.09290304);
}

TEST(OutputUnits, EnglishSizesEqualTheInputParsers) {
  // What the outputs write in a unit, the parser reads back as the same SI value.
  const output_units en{true};
  const struct {
    Q q;
    const char* expression;
  } cases[] = {{Q::length, "ft"},        {Q::distance, "nmi"},     {Q::speed, "ft/s"},
               {Q::density, "slug/ft3"}, {Q::pressure, "lbf/ft2"}, {Q::area, "ft2"},
               {Q::energy, "ft lbf"},    {Q::force, "lbf"},        {Q::mass, "lbm"},
               {Q::mass_flow, "lbm/s"}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.expression);
    EXPECT_DOUBLE_EQ(en.unit(c.q).size, parse_unit(c.expression).value_si);
  }
}

TEST(OutputUnits, ColumnsAndValues) {
  const output_units si, en{true};
  EXPECT_EQ(si.column("altitude", Q::length), "altitude_m");
  EXPECT_EQ(en.column("altitude", Q::length), "altitude_ft");
  EXPECT_EQ(en.column("downrange", Q::distance), "downrange_nmi");
  EXPECT_EQ(si.column("heat_flux", Q::heat_flux), "heat_flux_w_m2");
  EXPECT_EQ(en.column("heat_flux", Q::heat_flux), "heat_flux_btu_ft2_s");
  EXPECT_EQ(en.column("heat_load", Q::heat_load), "heat_load_btu_ft2");
  EXPECT_EQ(si.value(Q::length, 3048.0), 3048.0);
  EXPECT_DOUBLE_EQ(en.value(Q::length, 3048.0), 10000.0);
  EXPECT_DOUBLE_EQ(en.value(Q::distance, 18520.0), 10.0);
}

TEST(OutputUnits, NamedOrRefused) {
  EXPECT_FALSE(output_units_named("si").english);
  EXPECT_TRUE(output_units_named("english").english);
  try {
    (void)output_units_named("imperial");
    FAIL() << "imperial was accepted";
  } catch (const input_error& e) {
    EXPECT_EQ(std::string(e.what()), "--units \"imperial\": expected si or english");
  }
}

}  // namespace
}  // namespace reentry::io
