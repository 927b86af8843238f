// The scenario reader (io/scenario_file.hpp): the examples, every error class, and --set.
//
// References
//   Unit factors: 1 ft = 0.3048 m and 1 nmi = 1852 m exactly; 1 slug = 14.593902937206364 kg
//   (lbm g0 / ft, NIST SP 811 B.8); 1 in = 0.0254 m (docs/units.md).
//   Example inputs: Moss thesis (1991), Chapter 4 (STS-4: 171 nmi circular orbit, 350,000 ft,
//   1.5 deg, 5435 slug, 2690 ft2, lower limit 10,000 ft) and Chapter 5 / Figure 34 (Freeflyer:
//   150 x 180 nmi, 1.553 slug, 1.396 ft2, CL 0.1, CD 0.27, a 16 inch sphere).
#include <gtest/gtest.h>

#include "support/test_support.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/scenario/models.hpp"
#include "core/units.hpp"
#include "io/scenario_file.hpp"

namespace reentry {
namespace {

const std::string examples = std::string(REENTRY_SOURCE_DIR) + "/examples/";
constexpr double slug_kg = 14.593902937206364;  // NIST SP 811 B.8

#define EXPECT_STARTS_WITH(text, part) \
  EXPECT_EQ(std::string(text).rfind(part, 0), 0u) << "in: " << (text)

// A complete scenario without an orbit. Line numbers matter to the error tests below.
const std::string minimal =
    "[entry]\n"                         // 1
    "altitude = \"120 km\"\n"           // 2
    "flight_path_angle = \"-5 deg\"\n"  // 3
    "velocity = \"7.5 km/s\"\n"         // 4
    "\n"                                // 5
    "[vehicle]\n"                       // 6
    "mass = \"1000 kg\"\n"              // 7
    "reference_area = \"3 m2\"\n"       // 8
    "\n"                                // 9
    "[aerodynamics]\n"                  // 10
    "drag_coefficient = 1.1\n";         // 11

// `text` with its one `from` replaced by `to`.
std::string with(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos)
    text.replace(at, from.size(), to);
  return text;
}

scenario parse(const std::string& text, const std::vector<io::override_setting>& overrides = {}) {
  return io::parse_scenario(text, "scenario.toml", overrides);
}

std::string parse_error(const std::string& text,
                        const std::vector<io::override_setting>& overrides = {}) {
  return error_of([&] { (void)parse(text, overrides); });
}

io::override_setting set(const std::string& text) {
  return io::parse_override(text);
}

// A folder of its own under the system's temporary folder, removed at the end of the test.
class scratch_folder {
 public:
  explicit scratch_folder(const std::string& name)
      : m_path(std::filesystem::temp_directory_path() / ("reentry-scenario-test-" + name)) {
    std::filesystem::remove_all(m_path);
    std::filesystem::create_directories(m_path);
  }
  ~scratch_folder() {
    std::error_code ignored;
    std::filesystem::remove_all(m_path, ignored);
  }
  scratch_folder(const scratch_folder&) = delete;
  scratch_folder& operator=(const scratch_folder&) = delete;

  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path file = m_path / name;
    std::ofstream(file, std::ios::binary) << text;
    return file.string();
  }
  [[nodiscard]] std::string path() const { return m_path.string(); }

 private:
  std::filesystem::path m_path;
};

// ---------------------------------------------------------------------------------------------
// The examples.

TEST(ScenarioExamples, Sts4) {
  const scenario s = io::read_scenario(examples + "sts4.toml");
  EXPECT_EQ(s.name, "STS-4 (thesis Chapter 4)");
  EXPECT_EQ(s.source, examples + "sts4.toml");
  EXPECT_EQ(s.planet.constants.name, "thesis");
  EXPECT_EQ(s.planet.constants.radius_m, thesis_constants().radius_m);
  EXPECT_EQ(s.planet.gravity, gravity_model::inverse_square);
  EXPECT_FALSE(s.planet.rotation);
  ASSERT_TRUE(s.orbit.has_value());
  EXPECT_EQ(s.orbit->apogee_altitude_m, 316692.0);  // 171 nmi x 1852 m, exact
  EXPECT_EQ(s.orbit->perigee_altitude_m, 316692.0);
  EXPECT_EQ(entry_point_of(s).altitude_m, 106680.0);  // 350000 ft x 0.3048 m, exact
  EXPECT_DOUBLE_EQ(s.entry.flight_path_angle_rad, -1.5 * units::deg);
  EXPECT_FALSE(s.entry.velocity_m_s.has_value());  // from the deorbit burn
  EXPECT_DOUBLE_EQ(s.vehicle.mass_kg, 5435.0 * slug_kg);
  EXPECT_DOUBLE_EQ(s.vehicle.reference_area_m2, 2690.0 * 0.09290304);
  EXPECT_FALSE(s.vehicle.nose_radius_m.has_value());
  EXPECT_TRUE(s.aero.table.has_value());
  EXPECT_EQ(s.aero.table->key, aero_key::altitude);
  EXPECT_EQ(s.aero.table->interpolation, aero_interpolation::step_above);
  EXPECT_FALSE(s.aero.table->key_values.empty());
  EXPECT_EQ(atmosphere_description(s.atmosphere), "thesis");
  ASSERT_NE(make_atmosphere(s.atmosphere), nullptr);
  EXPECT_EQ(s.stop.altitude_m, 3048.0);  // 10000 ft
  EXPECT_EQ(s.integrator.method, integration_method::dopri5);
}

void expect_freeflyer(const scenario& s, double angle_deg) {
  EXPECT_EQ(s.planet.constants.name, "thesis");
  ASSERT_TRUE(s.orbit.has_value());
  EXPECT_EQ(s.orbit->apogee_altitude_m, 333360.0);   // 180 nmi
  EXPECT_EQ(s.orbit->perigee_altitude_m, 277800.0);  // 150 nmi
  EXPECT_EQ(entry_point_of(s).altitude_m, 106680.0);
  EXPECT_DOUBLE_EQ(s.entry.flight_path_angle_rad, -angle_deg * units::deg);
  EXPECT_DOUBLE_EQ(s.vehicle.mass_kg, 1.553 * slug_kg);  // 22.664331... kg
  EXPECT_NEAR(s.vehicle.mass_kg, 22.66433126148148, 1e-12);
  EXPECT_DOUBLE_EQ(s.vehicle.reference_area_m2, 0.12969264384);  // 1.396 ft2
  ASSERT_TRUE(s.vehicle.nose_radius_m.has_value());
  EXPECT_DOUBLE_EQ(*s.vehicle.nose_radius_m, 0.2032);  // 8 in
  EXPECT_FALSE(s.aero.table.has_value());
  EXPECT_EQ(make_aero_model(s.aero).constant_coefficients().lift_coefficient, 0.1);
  EXPECT_EQ(make_aero_model(s.aero).constant_coefficients().drag_coefficient, 0.27);
  EXPECT_EQ(make_aero_model(s.aero).constant_coefficients().bank_rad, 0.0);
  EXPECT_EQ(atmosphere_description(s.atmosphere), "thesis");
}

TEST(ScenarioExamples, Freeflyer3deg) {
  const scenario s = io::read_scenario(examples + "freeflyer-3deg.toml");
  expect_freeflyer(s, 3.0);
  // To the ground under a drogue and a main (the example's illustration; the thesis stops at
  // 10,000 ft), with the thesis's 4 g payload limit.
  EXPECT_EQ(s.stop.altitude_m, 0.0);
  ASSERT_EQ(s.parachutes.size(), 2u);
  EXPECT_EQ(s.parachutes[0].name, "drogue");
  EXPECT_DOUBLE_EQ(s.parachutes[0].drag_area_m2, 0.12);
  EXPECT_EQ(s.parachutes[0].trigger, deploy_trigger::altitude);
  EXPECT_DOUBLE_EQ(s.parachutes[0].trigger_level, 3000.0);
  EXPECT_DOUBLE_EQ(s.parachutes[0].inflation_time_s, 3.0);
  EXPECT_TRUE(s.parachutes[0].release_at_next);
  EXPECT_EQ(s.parachutes[1].name, "main");
  EXPECT_DOUBLE_EQ(s.parachutes[1].drag_area_m2, 14.0);
  EXPECT_DOUBLE_EQ(s.parachutes[1].trigger_level, 1200.0);
  ASSERT_TRUE(s.landing.stopping_distance_m.has_value());
  EXPECT_DOUBLE_EQ(*s.landing.stopping_distance_m, 0.6);
  ASSERT_TRUE(s.requirements.max_load_g.has_value());
  EXPECT_EQ(*s.requirements.max_load_g, 4.0);
}

TEST(ScenarioExamples, Freeflyer10deg) {
  const scenario s = io::read_scenario(examples + "freeflyer-10deg.toml");
  expect_freeflyer(s, 10.0);
  EXPECT_EQ(s.stop.altitude_m, 3048.0);  // 10000 ft
}

TEST(ScenarioExamples, BallisticCapsule) {
  const scenario s = io::read_scenario(examples + "ballistic-capsule.toml");
  EXPECT_EQ(s.planet.constants.name, "wgs84");
  EXPECT_EQ(s.planet.constants.radius_m, 6378137.0);
  EXPECT_TRUE(s.planet.rotation);
  EXPECT_FALSE(s.orbit.has_value());
  EXPECT_EQ(entry_point_of(s).altitude_m, 120000.0);
  ASSERT_TRUE(s.entry.velocity_m_s.has_value());
  EXPECT_EQ(*s.entry.velocity_m_s, 7500.0);
  EXPECT_DOUBLE_EQ(s.entry.flight_path_angle_rad, -5.0 * units::deg);
  EXPECT_DOUBLE_EQ(s.entry.heading_rad, 90.0 * units::deg);
  EXPECT_EQ(s.vehicle.mass_kg, 1000.0);
  EXPECT_EQ(s.vehicle.reference_area_m2, 3.0);
  EXPECT_EQ(*s.vehicle.nose_radius_m, 1.0);
  EXPECT_EQ(make_aero_model(s.aero).constant_coefficients().drag_coefficient, 1.1);
  EXPECT_EQ(make_aero_model(s.aero).constant_coefficients().lift_coefficient, 0.0);
  // m / (CD A) = 1000 / 3.3, "about 300 kg/m2".
  EXPECT_NEAR(s.vehicle.mass_kg / (1.1 * s.vehicle.reference_area_m2), 303.03, 0.01);
  EXPECT_EQ(atmosphere_description(s.atmosphere), "us1976");
  EXPECT_EQ(s.stop.altitude_m, 0.0);
}

TEST(ScenarioExamples, SkipEntry) {
  const scenario s = io::read_scenario(examples + "skip-entry.toml");
  EXPECT_EQ(*s.entry.velocity_m_s, 11000.0);
  EXPECT_DOUBLE_EQ(s.entry.flight_path_angle_rad, -5.5 * units::deg);
  // The ballistic coefficient's representation: A = 1 m2, CD = 1, m = beta.
  EXPECT_EQ(s.vehicle.mass_kg, 100.0);
  EXPECT_EQ(s.vehicle.reference_area_m2, 1.0);
  EXPECT_EQ(make_aero_model(s.aero).constant_coefficients().drag_coefficient, 1.0);
  EXPECT_DOUBLE_EQ(make_aero_model(s.aero).constant_coefficients().lift_coefficient, 0.3);
  EXPECT_TRUE(s.events.coast);
  EXPECT_EQ(s.events.interface_altitude_m, 120000.0);
  EXPECT_EQ(atmosphere_description(s.atmosphere), "us1976");
}

// ---------------------------------------------------------------------------------------------
// Defaults and the value forms every key accepts.

TEST(ScenarioFile, DefaultsOfAMinimalScenario) {
  const scenario s = parse(minimal);
  EXPECT_EQ(s.name, "scenario");  // the file name without its extension
  EXPECT_EQ(s.source, "scenario.toml");
  EXPECT_EQ(s.planet.constants.name, "wgs84");
  EXPECT_EQ(s.planet.gravity, gravity_model::inverse_square);
  EXPECT_FALSE(s.planet.rotation);
  EXPECT_FALSE(s.orbit.has_value());
  EXPECT_DOUBLE_EQ(s.entry.heading_rad, 90.0 * units::deg);
  EXPECT_EQ(s.entry.latitude_rad, 0.0);
  EXPECT_EQ(s.entry.longitude_rad, 0.0);
  EXPECT_FALSE(s.vehicle.nose_radius_m.has_value());
  EXPECT_EQ(make_aero_model(s.aero).constant_coefficients().lift_coefficient, 0.0);
  EXPECT_EQ(make_aero_model(s.aero).constant_coefficients().bank_rad, 0.0);
  EXPECT_EQ(atmosphere_description(s.atmosphere), "us1976");
  EXPECT_EQ(s.integrator.method, integration_method::dopri5);
  EXPECT_EQ(s.integrator.relative_tolerance, 1e-9);
  EXPECT_EQ(s.integrator.absolute_tolerance, 1e-6);
  EXPECT_EQ(s.integrator.max_steps, 1000000u);
  EXPECT_EQ(s.stop.altitude_m, 0.0);
  EXPECT_EQ(s.stop.time_s, 86400.0);
  EXPECT_EQ(s.events.interface_altitude_m, 120000.0);
  EXPECT_FALSE(s.events.coast);
  EXPECT_TRUE(s.events.mach_thresholds.empty());
  EXPECT_EQ(s.output.step_s, 1.0);
}

TEST(ScenarioFile, EveryOptionalKey) {
  const std::string text = "name = \"all keys\"\n" + minimal +
                           "lift_to_drag = 0.5\n"
                           "bank_angle = \"30 deg\"\n"
                           "[planet]\n"
                           "constants = \"thesis\"\n"
                           "radius = \"6371 km\"\n"
                           "gravitational_parameter = \"398600 km3/s2\"\n"
                           "j2 = 1e-3\n"
                           "rotation_rate = \"7.292115e-5 rad/s\"\n"
                           "standard_gravity = \"32.174 ft/s2\"\n"
                           "gravity = \"j2\"\n"
                           "rotation = true\n"
                           "[atmosphere]\n"
                           "model = \"exponential\"\n"
                           "surface_density = \"1.225 kg/m3\"\n"
                           "scale_height = \"7.2 km\"\n"
                           "density_factor = [[\"230000 ft\", 1.0], [\"250000 ft\", 3]]\n"
                           "[integrator]\n"
                           "method = \"dop853\"\n"
                           "relative_tolerance = 1e-10\n"
                           "absolute_tolerance = 1e-3\n"
                           "max_steps = 5000\n"
                           "[stop]\n"
                           "altitude = \"10000 ft\"\n"
                           "time = \"2 h\"\n"
                           "[events]\n"
                           "interface_altitude = \"400000 ft\"\n"
                           "coast = true\n"
                           "[output]\n"
                           "step = \"0.5 s\"\n"
                           "[dispersions]\n"
                           "\"entry.flight_path_angle\" = { normal = \"0.1 deg\" }\n";
  const scenario s = parse(text);
  EXPECT_EQ(s.name, "all keys");
  EXPECT_EQ(s.planet.constants.name, "thesis");
  EXPECT_EQ(s.planet.constants.radius_m, 6371000.0);
  EXPECT_EQ(s.planet.constants.gravitational_parameter_m3_s2, 398600e9);
  EXPECT_EQ(s.planet.constants.j2, 1e-3);
  EXPECT_EQ(s.planet.constants.rotation_rate_rad_s, 7.292115e-5);
  EXPECT_DOUBLE_EQ(s.planet.constants.standard_gravity_m_s2, 32.174 * 0.3048);
  EXPECT_EQ(s.planet.gravity, gravity_model::j2);
  EXPECT_TRUE(s.planet.rotation);
  EXPECT_DOUBLE_EQ(make_aero_model(s.aero).constant_coefficients().lift_coefficient, 0.5 * 1.1);
  EXPECT_DOUBLE_EQ(make_aero_model(s.aero).constant_coefficients().bank_rad, 30.0 * units::deg);
  EXPECT_EQ(atmosphere_description(s.atmosphere), "exponential x density_factor");
  EXPECT_EQ(s.integrator.method, integration_method::dop853);
  EXPECT_EQ(s.integrator.relative_tolerance, 1e-10);
  EXPECT_EQ(s.integrator.absolute_tolerance, 1e-3);
  EXPECT_EQ(s.integrator.max_steps, 5000u);
  // The thesis's method with its interval (a scenario it can run: an orbit, the thesis model, a
  // non-rotating planet).
  const scenario thesis =
      io::read_scenario(examples + "freeflyer-3deg.toml", {{"integrator.method", "taylor_density"},
                                                           {"integrator.interval", "\"1000 ft\""},
                                                           {"stop.altitude", "\"10000 ft\""}});
  EXPECT_EQ(thesis.integrator.interval_m, 304.8);
  EXPECT_EQ(s.stop.altitude_m, 3048.0);
  EXPECT_EQ(s.stop.time_s, 7200.0);
  EXPECT_EQ(s.events.interface_altitude_m, 121920.0);
  EXPECT_TRUE(s.events.coast);
  EXPECT_EQ(s.output.step_s, 0.5);
  // The density factor is wrapped around the model: 3 x the exponential above 250,000 ft.
  const double h = 260000.0 * units::ft;
  EXPECT_DOUBLE_EQ(make_atmosphere(s.atmosphere)->sample(h).density_kg_m3,
                   3.0 * 1.225 * std::exp(-h / 7200.0));
}

TEST(ScenarioFile, OrbitWithForcedEntryVelocity) {
  const scenario s = parse(with(minimal, "velocity = \"7.5 km/s\"", "velocity = \"24431 ft/s\"") +
                           "[orbit]\napogee = \"171 nmi\"\nperigee = \"171 nmi\"\n");
  ASSERT_TRUE(s.orbit.has_value());
  EXPECT_DOUBLE_EQ(*s.entry.velocity_m_s, 7446.5688);
}

TEST(ScenarioFile, DottedKeysAndInlineTablesAreTheSameTables) {
  const scenario s = parse(
      "entry.altitude = \"120 km\"\n"
      "entry.flight_path_angle = \"-5 deg\"\n"
      "entry.velocity = \"7.5 km/s\"\n"
      "vehicle = { mass = \"1000 kg\", reference_area = \"3 m2\" }\n"
      "aerodynamics = { drag_coefficient = 1 }\n");
  EXPECT_EQ(entry_point_of(s).altitude_m, 120000.0);
  EXPECT_EQ(s.vehicle.mass_kg, 1000.0);
}

TEST(ScenarioFile, AeroTableIsFoundNextToTheScenario) {
  const scratch_folder folder("aero-table");
  folder.write("aero.csv", "mach,cl,cd\n0.5,0,0.8\n5,0.1,1.2\n30,0.2,1.3\n");
  const std::string text = with(minimal, "drag_coefficient = 1.1",
                                "table = \"aero.csv\"\nkey = \"mach\"\ninterpolation = \"linear\"");
  const std::string path = folder.write("capsule.toml", text);
  const scenario s = io::read_scenario(path);
  EXPECT_TRUE(make_aero_model(s.aero).needs_mach());
  EXPECT_EQ(s.aero.table->interpolation, aero_interpolation::linear);
  EXPECT_EQ(s.aero.table->key_values.size(), 3u);
  EXPECT_EQ(s.name, "capsule");
}

TEST(ScenarioFile, TableAtmosphereFileIsFoundNextToTheScenario) {
  const scratch_folder folder("atmosphere-table");
  folder.write("air.csv", "altitude_km,density_kg_m3\n0,1.225\n200,1e-10\n");
  const std::string path =
      folder.write("s.toml", minimal + "[atmosphere]\nmodel = \"table\"\nfile = \"air.csv\"\n");
  const scenario s = io::read_scenario(path);
  EXPECT_EQ(atmosphere_description(s.atmosphere), "table");
  EXPECT_EQ(make_atmosphere(s.atmosphere)->sample(0.0).density_kg_m3, 1.225);
}

// ---------------------------------------------------------------------------------------------
// Errors: each names the file, the line, the table and key, the value, and what was expected.

TEST(ScenarioErrors, UnknownTableSuggestsTheClosest) {
  const std::string e = parse_error(minimal + "[vehicel]\nnose_radius = \"1 m\"\n");
  EXPECT_STARTS_WITH(e, "scenario.toml:12: [vehicel]: unknown table; expected one of [planet], ");
  EXPECT_CONTAINS(e, "[dispersions]");
  EXPECT_CONTAINS(e, "did you mean [vehicle]?");
}

TEST(ScenarioErrors, UnknownKeyListsTheTableKeysAndSuggestsTheClosest) {
  const std::string e = parse_error(with(minimal, "mass = ", "mas = "));
  EXPECT_EQ(e,
            "scenario.toml:7: [vehicle] mas: unknown key; [vehicle] takes mass, reference_area, "
            "nose_radius, ballistic_coefficient, heating_scale; did you mean \"mass\"?");
  EXPECT_CONTAINS(parse_error(with(minimal, "flight_path_angle", "flight_path_angel")),
                  "scenario.toml:3: [entry] flight_path_angel: unknown key; ");
  EXPECT_CONTAINS(parse_error(with(minimal, "flight_path_angle", "flight_path_angel")),
                  "did you mean \"flight_path_angle\"?");
}

TEST(ScenarioErrors, KeyInTheWrongTableNamesItsTable) {
  const std::string e =
      parse_error(with(minimal, "[aerodynamics]\n", "[aerodynamics]\nmass = 3\n"));
  EXPECT_STARTS_WITH(e,
                     "scenario.toml:11: [aerodynamics] mass: unknown key; [aerodynamics] takes ");
  EXPECT_CONTAINS(e, "mass is a key of [vehicle]");
}

TEST(ScenarioErrors, UnknownTopLevelKey) {
  const std::string e = parse_error("nmae = \"x\"\n" + minimal);
  EXPECT_STARTS_WITH(e,
                     "scenario.toml:1: nmae: unknown key; the top level takes name and the "
                     "tables [planet], ");
  EXPECT_CONTAINS(e, "did you mean \"name\"?");
  // A table's key written before any table header.
  EXPECT_CONTAINS(parse_error("coast = true\n" + minimal), "coast is a key of [events]");
}

TEST(ScenarioErrors, ATableWrittenAsSomethingElse) {
  EXPECT_EQ(parse_error("stop = 5\n" + minimal),
            "scenario.toml:1: stop = 5: expected a table [stop], not an integer");
  EXPECT_CONTAINS(parse_error(minimal + "[[stop]]\naltitude = \"1 m\"\n"),
                  "scenario.toml:12: stop = ");
  EXPECT_CONTAINS(parse_error(minimal + "[[stop]]\naltitude = \"1 m\"\n"),
                  "[[stop]] (an array of tables) is not read; expected one table [stop]");
}

TEST(ScenarioErrors, MissingRequiredKey) {
  EXPECT_EQ(parse_error(with(minimal, "flight_path_angle = \"-5 deg\"\n", "")),
            "scenario.toml:1: [entry]: flight_path_angle is required (an angle with its unit, "
            "negative below the horizon, e.g. \"-1.5 deg\")");
  EXPECT_EQ(parse_error(with(minimal, "velocity = \"7.5 km/s\"\n", "")),
            "scenario.toml:1: [entry]: velocity is required (a velocity with its unit, e.g. "
            "\"7.5 km/s\"; without an [orbit] the entry state is given in full)");
  EXPECT_CONTAINS(parse_error(with(minimal, "drag_coefficient = 1.1\n", "")),
                  "scenario.toml:10: [aerodynamics]: drag_coefficient is required (a number, ");
  EXPECT_CONTAINS(parse_error(minimal + "[orbit]\napogee = \"180 nmi\"\n"),
                  "scenario.toml:12: [orbit]: perigee is required (a length with its unit");
}

TEST(ScenarioErrors, MissingRequiredTable) {
  const std::string e = parse_error("[vehicle]\nmass = \"1 kg\"\nreference_area = \"1 m2\"\n");
  EXPECT_EQ(e,
            "scenario.toml: [entry]: altitude is required (a length with its unit, e.g. "
            "\"350000 ft\"; or radius (geocentric) or geodetic_altitude); the file has no "
            "[entry] table");
}

TEST(ScenarioErrors, NumberWhereAUnitStringIsExpected) {
  // A bare number: the same number in the key's usual unit and in SI (issue 15), to copy.
  EXPECT_EQ(parse_error(with(minimal, "altitude = \"120 km\"", "altitude = 350000")),
            "scenario.toml:2: [entry] altitude = 350000: 350000 has no unit; expected a length "
            "with its unit: \"350000 ft\" or \"350000 m\"?");
  EXPECT_EQ(parse_error(with(minimal, "mass = \"1000 kg\"", "mass = 1000.0")),
            "scenario.toml:7: [vehicle] mass = 1000.0: 1000 has no unit; expected a mass with "
            "its unit: \"1000 kg\"?");
}

TEST(ScenarioErrors, OtherWrongTomlTypes) {
  EXPECT_EQ(parse_error(with(minimal, "drag_coefficient = 1.1", "drag_coefficient = \"1.1\"")),
            "scenario.toml:11: [aerodynamics] drag_coefficient = \"1.1\": expected a number "
            "without quotes, e.g. 1.2");
  EXPECT_EQ(parse_error(minimal + "[planet]\nrotation = \"yes\"\n"),
            "scenario.toml:13: [planet] rotation = \"yes\": expected true or false");
  EXPECT_EQ(parse_error(minimal + "[integrator]\nmax_steps = 1e6\n"),
            "scenario.toml:13: [integrator] max_steps = 1000000.0: expected an integer, e.g. "
            "1000000");
  EXPECT_EQ(parse_error("name = 5\n" + minimal),
            "scenario.toml:1: name = 5: expected a string, e.g. \"Freeflyer, 3 degree entry\"");
  EXPECT_EQ(parse_error(minimal + "[events]\nmach = 5\n"),
            "scenario.toml:13: [events] mach = 5: expected an array of Mach numbers, e.g. [25, 5, "
            "1]");
}

TEST(ScenarioErrors, WrongUnitOrDimensionIsPrefixedWithTheKey) {
  EXPECT_EQ(parse_error(with(minimal, "\"120 km\"", "\"1.5 deg\"")),
            "scenario.toml:2: [entry] altitude: \"1.5 deg\" is an angle; expected a length (ft, "
            "m, km, nmi)");
  const std::string bare = parse_error(with(minimal, "\"120 km\"", "\"350000\""));
  EXPECT_STARTS_WITH(bare,
                     "scenario.toml:2: [entry] altitude: \"350000\" has no unit; expected a "
                     "length");
  const std::string unknown = parse_error(with(minimal, "\"1000 kg\"", "\"1000 kilo\""));
  EXPECT_STARTS_WITH(unknown, "scenario.toml:7: [vehicle] mass: unknown unit \"kilo\"");
}

TEST(ScenarioErrors, OutOfRangeValues) {
  // The example of STYLE.md 4, word for word.
  EXPECT_EQ(parse_error(with(minimal, "\"1000 kg\"", "\"-3 kg\"")),
            "scenario.toml:7: [vehicle] mass = \"-3 kg\": mass must be positive");
  // A positive mass too small for the loads to stay finite (they go as 1/m: 1e-300 kg gave an
  // infinite one), and the smallest allowed, a gram.
  EXPECT_EQ(parse_error(with(minimal, "\"1000 kg\"", "\"1e-300 kg\"")),
            "scenario.toml:7: [vehicle] mass = \"1e-300 kg\": mass must be within [0.001, "
            "10000000] kg");
  EXPECT_EQ(parse(with(minimal, "\"1000 kg\"", "\"1 g\"")).vehicle.mass_kg, 1e-3);
  EXPECT_EQ(parse_error(with(minimal, "\"3 m2\"", "\"0 m2\"")),
            "scenario.toml:8: [vehicle] reference_area = \"0 m2\": reference_area must be "
            "positive");
  EXPECT_EQ(parse_error(with(minimal, "\"-5 deg\"", "\"-95 deg\"")),
            "scenario.toml:3: [entry] flight_path_angle = \"-95 deg\": flight_path_angle must be "
            "within [-90, 90] deg (negative below the horizon)");
  EXPECT_EQ(
      parse_error(with(minimal, "velocity", "latitude = \"91 deg\"\nvelocity")),
      "scenario.toml:4: [entry] latitude = \"91 deg\": latitude must be within [-90, 90] deg");
  EXPECT_EQ(parse_error(minimal + "[stop]\naltitude = \"130 km\"\n"),
            "scenario.toml:13: [stop] altitude = \"130 km\": the stop altitude must be below the "
            "entry altitude (120000 m)");
  EXPECT_EQ(parse_error(with(minimal, "\"120 km\"", "\"-1 km\"")),
            "scenario.toml:2: [entry] altitude = \"-1 km\": the entry point is -1000 m "
            "(spherical altitude); it must be above the surface");
  EXPECT_EQ(parse_error(minimal + "[integrator]\nrelative_tolerance = 1e-16\n"),
            "scenario.toml:13: [integrator] relative_tolerance = 1e-16: relative_tolerance must "
            "be within [1e-14, 0.1]");
  // A value <= 0 is first of all not positive; a positive one below the range is told the range.
  EXPECT_CONTAINS(parse_error(minimal + "[output]\nstep = \"0 s\"\n"),
                  "scenario.toml:13: [output] step = \"0 s\": step must be positive (the written "
                  "trajectory's sampling)");
  EXPECT_CONTAINS(parse_error(minimal + "[output]\nstep = \"1e-5 s\"\n"),
                  "scenario.toml:13: [output] step = \"1e-5 s\": step must be within [0.0001, "
                  "1000000] s (the written trajectory's sampling)");
  EXPECT_CONTAINS(parse_error(minimal + "[events]\nmach = [5, -1]\n"),
                  "scenario.toml:13: [events] mach, value 2 = -1: a Mach number must be positive");
  // Exactly 90 deg is allowed, in any unit.
  EXPECT_NO_THROW(parse(with(minimal, "\"-5 deg\"", "\"-1.5707963267948966 rad\"")));
}

TEST(ScenarioErrors, NonFiniteNumbers) {
  EXPECT_EQ(parse_error(with(minimal, "drag_coefficient = 1.1", "drag_coefficient = nan")),
            "scenario.toml:11: [aerodynamics] drag_coefficient = nan: expected a finite number");
  EXPECT_EQ(parse_error(with(minimal, "drag_coefficient = 1.1", "drag_coefficient = -inf")),
            "scenario.toml:11: [aerodynamics] drag_coefficient = -inf: expected a finite number");
  EXPECT_STARTS_WITH(parse_error(with(minimal, "\"1000 kg\"", "\"inf kg\"")),
                     "scenario.toml:7: [vehicle] mass: ");
}

TEST(ScenarioErrors, DuplicateKeyIsReportedWithFileAndLine) {
  const std::string e =
      parse_error(with(minimal, "reference_area", "mass = \"2 kg\"\nreference_area"));
  EXPECT_STARTS_WITH(e, "scenario.toml:8:");
  EXPECT_CONTAINS(e, "cannot redefine existing string 'mass'");
  EXPECT_STARTS_WITH(parse_error(minimal + "[entry]\n"), "scenario.toml:12:1: ");
}

TEST(ScenarioErrors, SyntaxErrorGivesLineColumnAndTomlDescription) {
  const std::string e = parse_error(with(minimal, "\"-5 deg\"", "\"-5 deg"));
  EXPECT_STARTS_WITH(e, "scenario.toml:3:");
  EXPECT_CONTAINS(e, "Error while parsing");
  EXPECT_EQ(parse_error("[entry]\naltitude = \n"),
            "scenario.toml:2:12: Error while parsing key-value pair: expected value, saw '\\n'");
}

TEST(ScenarioErrors, MissingFile) {
  EXPECT_EQ(error_of([] { (void)io::read_scenario("/nonexistent/folder/x.toml"); }),
            "/nonexistent/folder/x.toml: scenario file not found");
  const scratch_folder folder("directory");
  EXPECT_EQ(error_of([&] { (void)io::read_scenario(folder.path()); }),
            folder.path() + ": is a directory, not a scenario file");
}

TEST(ScenarioErrors, UnknownChoiceSuggestsTheClosest) {
  EXPECT_EQ(parse_error(minimal + "[atmosphere]\nmodel = \"us1967\"\n"),
            "scenario.toml:13: [atmosphere] model = \"us1967\": unknown model; expected one of "
            "\"us1976\", \"exponential\", \"thesis\", \"table\"; did you mean \"us1976\"?");
  EXPECT_CONTAINS(parse_error(minimal + "[integrator]\nmethod = \"rk45\"\n"),
                  "scenario.toml:13: [integrator] method = \"rk45\": unknown method; expected one "
                  "of \"dopri5\", \"dop853\", \"taylor_density\"");
  EXPECT_CONTAINS(parse_error(minimal + "[planet]\nconstants = \"WGS84\"\n"),
                  "did you mean \"wgs84\"?");
}

TEST(ScenarioErrors, BallisticCoefficientWithMassAreaOrDrag) {
  const std::string beta = "ballistic_coefficient = \"300 kg/m2\"\n";
  EXPECT_EQ(parse_error(with(minimal, "reference_area", beta + "reference_area")),
            "scenario.toml:7: [vehicle] mass = \"1000 kg\": give either ballistic_coefficient or "
            "mass, reference_area and [aerodynamics] drag_coefficient, not both");
  const std::string drag_only =
      with(with(minimal, "mass = \"1000 kg\"\n", beta), "reference_area = \"3 m2\"\n", "");
  EXPECT_STARTS_WITH(parse_error(drag_only),
                     "scenario.toml:10: [aerodynamics] drag_coefficient = 1.1: give either ");
  const std::string with_cl = with(drag_only, "drag_coefficient = 1.1", "lift_coefficient = 0.3");
  EXPECT_CONTAINS(parse_error(with_cl), "give the lift as lift_to_drag");
  const scenario s = parse(with(drag_only, "drag_coefficient = 1.1", "lift_to_drag = 0.3"));
  EXPECT_EQ(s.vehicle.mass_kg, 300.0);
  EXPECT_DOUBLE_EQ(make_aero_model(s.aero).constant_coefficients().lift_coefficient, 0.3);
}

TEST(ScenarioErrors, LiftGivenTwice) {
  EXPECT_EQ(parse_error(minimal + "lift_coefficient = 0.1\nlift_to_drag = 0.3\n"),
            "scenario.toml:13: [aerodynamics] lift_to_drag = 0.3: give lift_coefficient or "
            "lift_to_drag (CL = L/D x CD), not both");
}

TEST(ScenarioErrors, ConstantsMixedWithATable) {
  EXPECT_CONTAINS(parse_error(minimal + "table = \"aero.csv\"\n"),
                  "scenario.toml:11: [aerodynamics] drag_coefficient = 1.1: drag_coefficient is a "
                  "constant coefficient and the aerodynamics come from a table; give either table "
                  "or the constants, not both");
  EXPECT_CONTAINS(parse_error(minimal + "key = \"mach\"\n"),
                  "scenario.toml:12: [aerodynamics] key = \"mach\": key belongs to an aerodynamic "
                  "table");
}

TEST(ScenarioErrors, AeroTableProblemsNameTheScenarioKeyAndTheCsv) {
  const std::string text = with(minimal, "drag_coefficient = 1.1", "table = \"missing.csv\"");
  const std::string e = parse_error(text);
  EXPECT_STARTS_WITH(e, "scenario.toml:11: [aerodynamics] table = \"missing.csv\": ");
  EXPECT_CONTAINS(e, "missing.csv");
}

TEST(ScenarioErrors, MachTableNeedsASpeedOfSound) {
  const scratch_folder folder("mach-table");
  folder.write("aero.csv", "mach,cl,cd\n0.5,0,0.8\n30,0.2,1.3\n");
  const std::string text =
      with(minimal, "drag_coefficient = 1.1", "table = \"aero.csv\"\nkey = \"mach\"") +
      "[atmosphere]\nmodel = \"exponential\"\n";
  const std::string e = error_of([&] { (void)io::read_scenario(folder.write("s.toml", text)); });
  EXPECT_CONTAINS(e,
                  "s.toml:12: [aerodynamics] key = \"mach\": an aerodynamic table keyed by Mach "
                  "needs the speed of sound, and the atmosphere \"exponential\" has none");
  EXPECT_CONTAINS(parse_error(minimal + "[atmosphere]\nmodel = \"exponential\"\n[events]\n"
                                        "mach = [1]\n"),
                  "scenario.toml:15: [events] mach = [1]: a Mach event needs the speed of sound");
}

TEST(ScenarioErrors, AtmosphereOptionsOfAnotherModel) {
  EXPECT_EQ(parse_error(minimal + "[atmosphere]\nscale_height = \"7 km\"\n"),
            "scenario.toml:13: [atmosphere] scale_height = \"7 km\": scale_height belongs to "
            "model = \"exponential\", and the model is \"us1976\"");
  EXPECT_CONTAINS(parse_error(minimal + "[atmosphere]\nmodel = \"table\"\n"),
                  "scenario.toml:12: [atmosphere]: file is required");
}

TEST(ScenarioErrors, DensityFactorPairs) {
  const auto factor = [](const std::string& value) {
    return parse_error(minimal + "[atmosphere]\ndensity_factor = " + value + "\n");
  };
  EXPECT_CONTAINS(factor("3"),
                  "scenario.toml:13: [atmosphere] density_factor = 3: expected an "
                  "array of [altitude, factor] pairs");
  EXPECT_EQ(factor("[[\"230000 ft\", 1.0], [\"250000 ft\", 0]]"),
            "scenario.toml:13: [atmosphere] density_factor, pair 2 = [\"250000 ft\", 0]: the "
            "factor must be greater than 0 (it multiplies the density)");
  EXPECT_CONTAINS(factor("[[\"250000 ft\", 1.0], [\"230000 ft\", 3.0]]"),
                  "pair 2 = [\"230000 ft\", 3.0]: the altitude 70104 m is not above the previous "
                  "pair's 76200 m; altitudes must be strictly increasing");
  EXPECT_CONTAINS(factor("[[230000, 1.0]]"),
                  "pair 1 = [230000, 1.0]: 230000 has no unit; expected a length with its unit: "
                  "\"230000 ft\" or \"230000 m\"?");
  EXPECT_CONTAINS(factor("[[\"230000 ft\"]]"), "pair 1 = [\"230000 ft\"]: expected an array of");
}

TEST(ScenarioErrors, OrbitConsistency) {
  const std::string orbit = "[orbit]\napogee = \"150 nmi\"\nperigee = \"180 nmi\"\n";
  EXPECT_EQ(parse_error(minimal + orbit),
            "scenario.toml:13: [orbit] apogee = \"150 nmi\": apogee must not be below perigee "
            "(333360 m); swap them");
  const std::string low = "[orbit]\napogee = \"100 km\"\nperigee = \"100 km\"\n";
  EXPECT_EQ(parse_error(minimal + low),
            "scenario.toml:2: [entry] altitude = \"120 km\": the entry altitude must be below the "
            "orbit's apogee (100000 m)");
  const std::string up = with(minimal, "\"-5 deg\"", "\"5 deg\"") +
                         "[orbit]\napogee = \"180 nmi\"\nperigee = \"150 nmi\"\n";
  EXPECT_CONTAINS(parse_error(up),
                  "scenario.toml:3: [entry] flight_path_angle = \"5 deg\": from "
                  "an [orbit] the entry descends");
}

TEST(ScenarioErrors, IntervalBelongsToTaylorDensity) {
  EXPECT_EQ(parse_error(minimal + "[integrator]\ninterval = \"500 ft\"\n"),
            "scenario.toml:13: [integrator] interval = \"500 ft\": interval is the altitude step "
            "of method = \"taylor_density\", and the method is \"dopri5\"");
}

// ---------------------------------------------------------------------------------------------
// --set key=value

TEST(ScenarioOverrides, ParseOverrideSplitsAtTheFirstEquals) {
  const io::override_setting o = io::parse_override("entry.flight_path_angle=-5deg");
  EXPECT_EQ(o.key, "entry.flight_path_angle");
  EXPECT_EQ(o.value, "-5deg");
  const io::override_setting q = io::parse_override(" name =a=b");
  EXPECT_EQ(q.key, "name");
  EXPECT_EQ(q.value, "a=b");
  EXPECT_EQ(io::parse_override("name=").value, "");
}

TEST(ScenarioOverrides, MalformedOverrides) {
  EXPECT_EQ(error_of([] { (void)io::parse_override("entry.altitude"); }),
            "--set \"entry.altitude\": no '='; expected key=value, e.g. "
            "entry.flight_path_angle=\"-5 deg\"");
  EXPECT_CONTAINS(error_of([] { (void)io::parse_override("=5"); }),
                  "--set \"=5\": the key before '=' is empty");
  EXPECT_CONTAINS(error_of([] { (void)io::parse_override("entry..altitude=5"); }),
                  "--set \"entry..altitude=5\": \"entry..altitude\" is not a key");
  EXPECT_CONTAINS(error_of([] { (void)io::parse_override("entry altitude=5"); }), "is not a key");
}

TEST(ScenarioOverrides, ValueForms) {
  // A quoted TOML string, raw text, a number, a boolean, an array, an integer.
  const scenario s =
      parse(minimal, {set("entry.flight_path_angle=\"-6 deg\""), set("entry.altitude=100km"),
                      set("integrator.relative_tolerance=1e-10"), set("planet.rotation=true"),
                      set("events.mach=[25, 5, 1]"), set("integrator.max_steps=10"),
                      set("name=a run, with a comma")});
  EXPECT_DOUBLE_EQ(s.entry.flight_path_angle_rad, -6.0 * units::deg);
  EXPECT_EQ(entry_point_of(s).altitude_m, 100000.0);
  EXPECT_EQ(s.integrator.relative_tolerance, 1e-10);
  EXPECT_TRUE(s.planet.rotation);
  EXPECT_EQ(s.events.mach_thresholds, (std::vector<double>{25.0, 5.0, 1.0}));
  EXPECT_EQ(s.integrator.max_steps, 10u);
  EXPECT_EQ(s.name, "a run, with a comma");
}

TEST(ScenarioOverrides, OverrideTakesPrecedenceOverTheFileAndTheLastOneWins) {
  const scenario s = parse(minimal, {set("vehicle.mass=2000 kg"), set("vehicle.mass=2500 kg")});
  EXPECT_EQ(s.vehicle.mass_kg, 2500.0);
}

TEST(ScenarioOverrides, OverrideAddsKeysAndTablesTheFileDoesNotSet) {
  const scenario s = parse(minimal, {set("entry.heading=45deg"), set("orbit.apogee=180nmi"),
                                     set("orbit.perigee=150nmi")});
  EXPECT_DOUBLE_EQ(s.entry.heading_rad, 45.0 * units::deg);
  ASSERT_TRUE(s.orbit.has_value());
  EXPECT_EQ(s.orbit->apogee_altitude_m, 333360.0);
}

TEST(ScenarioOverrides, ErrorsNameTheOptionInsteadOfALine) {
  EXPECT_EQ(parse_error(minimal, {set("entry.flight_path_angle=-95deg")}),
            "scenario.toml: --set entry.flight_path_angle=-95deg: flight_path_angle must be "
            "within [-90, 90] deg (negative below the horizon)");
  EXPECT_EQ(parse_error(minimal, {set("entry.altitude=350000")}),
            "scenario.toml: --set entry.altitude=350000: 350000 has no unit; expected a length "
            "with its unit: \"350000 ft\" or \"350000 m\"?");
  EXPECT_EQ(parse_error(minimal, {set("entry.altitude=5 deg")}),
            "scenario.toml: --set entry.altitude: \"5 deg\" is an angle; expected a length (ft, "
            "m, km, nmi)");
  EXPECT_EQ(parse_error(minimal, {set("atmosphere.density_factor=[[\"1 km\", -1]]")}),
            "scenario.toml: --set atmosphere.density_factor, pair 1 = [\"1 km\", -1]: the factor "
            "must be greater than 0 (it multiplies the density)");
}

TEST(ScenarioOverrides, UnknownKeysAndTables) {
  EXPECT_EQ(parse_error(minimal, {set("entry.altitud=1 km")}),
            "scenario.toml: --set entry.altitud=1 km: unknown key; [entry] takes altitude, "
            "radius, geodetic_altitude, flight_path_angle, velocity, heading, latitude, "
            "geodetic_latitude, longitude, frame, time; did you mean \"altitude\"?");
  EXPECT_CONTAINS(parse_error(minimal, {set("entyr.altitude=1 km")}),
                  "scenario.toml: --set entyr.altitude=1 km: unknown table; expected one of ");
  EXPECT_CONTAINS(parse_error(minimal, {set("entyr.altitude=1 km")}), "did you mean [entry]?");
  EXPECT_CONTAINS(parse_error(minimal, {set("altitude=1 km")}),
                  "--set altitude=1 km: unknown key; the top level takes name");
  EXPECT_CONTAINS(parse_error(minimal, {set("altitude=1 km")}),
                  "altitude is a key of [entry] or [stop]");
}

TEST(ScenarioOverrides, KeysDeeperThanTableKeyOrWholeTables) {
  EXPECT_EQ(parse_error(minimal, {set("entry.altitude.x=1")}),
            "scenario.toml: --set entry.altitude.x=1: \"entry.altitude.x\" is nested deeper than "
            "table.key; expected e.g. entry.flight_path_angle (or parachute.NAME.key)");
  EXPECT_EQ(parse_error(minimal, {set("entry=5")}),
            "scenario.toml: --set entry=5: [entry] is a table; set one of its keys, e.g. --set "
            "entry.altitude=...");
  EXPECT_EQ(parse_error("stop = 5\n" + minimal, {set("stop.altitude=1 km")}),
            "scenario.toml: --set stop.altitude=1 km: the file sets stop to an integer, not a "
            "table [stop]");
}

}  // namespace
}  // namespace reentry
