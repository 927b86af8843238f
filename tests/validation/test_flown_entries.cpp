// Flown entries and the descent to touchdown (issue #8).
// References:
//   - Stardust sample return capsule, 15 January 2006 (examples/stardust.toml cites its entry
//     state): the reconstructed flight (P. N. Desai, G. D. Qualls, "Stardust Entry
//     Reconstruction", AIAA 2008-1198) has a peak deceleration of 32.89 g and Mach 1.23 (the
//     drogue's deployment) 137.9 s after entry interface, at 31.03 km. Issue #8's tolerances:
//     10% on the peak, 5% on the time.
//   - Terminal descent: in equilibrium drag balances weight, so v_t = sqrt(2 m g / (rho CD_S))
//     with CD_S the vehicle's CD A plus the canopy's drag area (e.g. Knacke, Parachute Recovery
//     Systems Design Manual, 1992, ch. 5).
//   - Opening with no inflation time: the drag area steps to its full value, so just after
//     deployment the sensed load is q (CD A + CD_S) / (m g0), the speed being continuous.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "core/atmosphere/atmosphere.hpp"
#include "core/atmosphere/table_atmosphere.hpp"
#include "core/entry/trajectory.hpp"
#include "core/scenario/models.hpp"
#include "core/units.hpp"
#include "io/scenario_file.hpp"
#include "io/trajectory_output.hpp"

namespace reentry {
namespace {

scenario example(const std::string& name, std::vector<io::override_setting> overrides = {}) {
  return io::read_scenario(std::string(REENTRY_SOURCE_DIR) + "/examples/" + name + ".toml",
                           overrides);
}

const trajectory_event* find_event(const trajectory_result& r, const std::string& name) {
  const auto it = std::find_if(r.events.begin(), r.events.end(),
                               [&](const trajectory_event& e) { return e.name == name; });
  return it == r.events.end() ? nullptr : &*it;
}

TEST(FlownEntries, StardustPeakDecelerationAndTimeToMach123) {
  // US 1976, J2, rotation, the WGS 84 ellipsoid, the entry at the published 6503.14 km radius.
  // Measured: 32.49 g (1.2% under 32.89 g); Mach 1.23 at 135.86 s (1.5% early) at 31.66 km.
  const auto r = run_trajectory(example("stardust"));
  EXPECT_EQ(r.end, outcome::ground);
  EXPECT_NEAR(r.max_load.load_g / 32.89, 1.0, 0.10);
  const trajectory_event* mach = find_event(r, "mach_1.23");
  ASSERT_NE(mach, nullptr);
  EXPECT_NEAR(mach->state.time_s / 137.9, 1.0, 0.05);
  // The altitude is not a figure the issue sets a tolerance on; 3% covers what was measured.
  EXPECT_NEAR(mach->state.altitude_m / 31.03e3, 1.0, 0.03);
  // The entry point: 6503.14 km is about 134.5 km above the ellipsoid near 42 deg N (issue #8;
  // an independent fixed-point iteration on the geodetic equations gives 134,459.90 m at
  // 41.8 deg N).
  EXPECT_NEAR(r.entry.altitude_m, 134459.90, 0.01);
}

TEST(FlownEntries, StardustIsSensitiveToTheEntryAltitudeReadingAndTheFrame) {
  // docs/flown-entries.md: reading "125 km" as the altitude over the ellipsoid starts the entry
  // 9.5 km lower: Mach 1.23 comes 16 s early (121.6 s, outside the 5%) and the peak reads 35.9 g.
  // Taking 12.9 km/s and -8.2 deg as Earth-relative makes the air-relative path shallower (-8.2
  // instead of -8.43 deg) although 342 m/s faster: the peak falls to 30.9 g and Mach 1.23 comes
  // at 143.5 s (4% late).
  const auto low = run_trajectory(example("stardust", {{"entry.geodetic_altitude", "125 km"}}));
  const trajectory_event* mach_low = find_event(low, "mach_1.23");
  ASSERT_NE(mach_low, nullptr);
  EXPECT_NEAR(mach_low->state.time_s, 121.6, 0.5);
  EXPECT_GT(std::abs(mach_low->state.time_s / 137.9 - 1.0), 0.05);
  EXPECT_NEAR(low.max_load.load_g, 35.9, 0.1);
  const auto relative = run_trajectory(example("stardust", {{"entry.frame", "relative"}}));
  const trajectory_event* mach_rel = find_event(relative, "mach_1.23");
  ASSERT_NE(mach_rel, nullptr);
  EXPECT_NEAR(relative.entry.relative_velocity_m_s, 12900.0, 1e-6);
  EXPECT_NEAR(mach_rel->state.time_s, 143.5, 0.5);
  EXPECT_NEAR(relative.max_load.load_g, 30.9, 0.1);
}

// A ballistic capsule over a non-rotating sphere under one canopy that opens at once high up, so
// that it has long settled to its terminal speed by the altitudes checked.
scenario capsule_under_canopy() {
  return io::parse_scenario(R"(
[planet]
constants = "wgs84"
[entry]
altitude = "30 km"
velocity = "300 m/s"
flight_path_angle = "-90 deg"
[vehicle]
mass = "100 kg"
reference_area = "1 m2"
[aerodynamics]
drag_coefficient = 1.0
[atmosphere]
model = "us1976"
[integrator]
method = "dop853"
relative_tolerance = 1e-10
absolute_tolerance = 1e-10
[[parachute]]
name = "main"
drag_area = "50 m2"
deploy_altitude = "25 km"
)",
                            "capsule.toml");
}

TEST(Parachutes, DescentAtTheTerminalSpeedAtSeveralAltitudes) {
  // The descent lags the local terminal speed by about v_t^2 / (4 g H) (the density grows as it
  // falls): 3e-4 at 10 km with H ~ 6-8 km, so 0.5% (the issue's tolerance) is met with margin.
  const scenario base = capsule_under_canopy();
  const double total_area = 1.0 + 50.0;  // CD A + CD_S
  for (double altitude_m : {15000.0, 10000.0, 5000.0, 2000.0, 500.0}) {
    SCOPED_TRACE(altitude_m);
    scenario s = base;
    s.stop.altitude_m = altitude_m;
    const auto r = run_trajectory(s, {.record_samples = false});
    ASSERT_EQ(r.end, outcome::stop_altitude);
    const double rho = make_atmosphere(s.atmosphere)->sample(altitude_m).density_kg_m3;
    const double radius = s.planet.constants.radius_m + altitude_m;
    const double g = s.planet.constants.gravitational_parameter_m3_s2 / (radius * radius);
    const double terminal = std::sqrt(2.0 * 100.0 * g / (rho * total_area));
    EXPECT_NEAR(r.final_state.relative_velocity_m_s / terminal, 1.0, 0.005);
  }
  // To the ground: the reported terminal speed is this formula at the touchdown altitude.
  const auto ground = run_trajectory(base, {.record_samples = false});
  ASSERT_TRUE(ground.touchdown.has_value());
  const double rho0 = make_atmosphere(base.atmosphere)->sample(0.0).density_kg_m3;
  const double g0 = base.planet.constants.gravitational_parameter_m3_s2 /
                    std::pow(base.planet.constants.radius_m, 2);
  EXPECT_NEAR(ground.touchdown->terminal_velocity_m_s,
              std::sqrt(2.0 * 100.0 * g0 / (rho0 * total_area)), 1e-9);
  EXPECT_NEAR(ground.touchdown->velocity_m_s / ground.touchdown->terminal_velocity_m_s, 1.0, 0.005);
  EXPECT_NEAR(ground.touchdown->impact_energy_j,
              0.5 * 100.0 * std::pow(ground.touchdown->velocity_m_s, 2), 1e-9);
}

TEST(Parachutes, AnInstantOpeningLoadIsTheDynamicPressureOverTheDragArea) {
  const scenario s = capsule_under_canopy();
  const auto r = run_trajectory(s, {.record_samples = false});
  ASSERT_EQ(r.parachutes.size(), 1u);
  const parachute_event& p = r.parachutes[0];
  EXPECT_NEAR(p.deployed.altitude_m, 25000.0, 1e-3);
  const double expected = p.deployed.dynamic_pressure_pa * (1.0 + 50.0) /
                          (100.0 * s.planet.constants.standard_gravity_m_s2);
  EXPECT_NEAR(p.peak_opening_load_g / expected, 1.0, 1e-9);
  EXPECT_NEAR(p.peak_opening_load_time_s, p.deployed.time_s, 1e-9);
  // The flight's peak is that opening (the entry at 300 m/s barely loads it).
  EXPECT_NEAR(r.max_load.load_g, p.peak_opening_load_g, 1e-9 * expected);
}

TEST(Parachutes, FreeflyerMeetsItsFourGRequirementThroughTouchdown) {
  // examples/freeflyer-3deg.toml: the thesis's entry (peak 2.868 g, as the engine's thesis-case
  // test), a drogue at 3 km and a main at 1.2 km, a 0.6 m crushable base.
  const scenario s = example("freeflyer-3deg");
  const auto r = run_trajectory(s);
  ASSERT_EQ(r.end, outcome::ground);
  ASSERT_TRUE(r.requirement.has_value());
  const load_requirement_check& q = *r.requirement;
  EXPECT_EQ(q.limit_g, 4.0);
  EXPECT_NEAR(q.entry_g, 2.868, 0.001);
  EXPECT_TRUE(q.entry_ok);
  ASSERT_EQ(r.parachutes.size(), 2u);
  EXPECT_EQ(r.parachutes[0].name, "drogue");
  EXPECT_EQ(r.parachutes[1].name, "main");
  // The drogue is cut away as the main opens; both open below 10,000 ft.
  const trajectory_event* release = find_event(r, "release_drogue");
  ASSERT_NE(release, nullptr);
  EXPECT_NEAR(release->state.time_s, r.parachutes[1].deployed.time_s, 1e-12);
  EXPECT_NEAR(r.parachutes[1].deployed.altitude_m, 1200.0, 1e-3);
  ASSERT_TRUE(q.opening_g.has_value());
  EXPECT_EQ(*q.opening_g,
            std::max(r.parachutes[0].peak_opening_load_g, r.parachutes[1].peak_opening_load_g));
  EXPECT_LT(*q.opening_g, 4.0);
  // The touchdown load is the stroke formula of the touchdown speed (0.6 m).
  ASSERT_TRUE(r.touchdown && r.touchdown->load_g && q.touchdown_g);
  const double v = r.touchdown->velocity_m_s;
  // g0 is the thesis set's (32.14824 ft/s2): the example flies with the thesis's constants.
  const double g0 = s.planet.constants.standard_gravity_m_s2;
  EXPECT_NEAR(*r.touchdown->load_g, v * v / (2.0 * g0 * 0.6) + 1.0, 1e-12);
  EXPECT_LT(*q.touchdown_g, 4.0);
  // Under the main it has settled to its terminal speed (14 m2 + the sphere's 0.035 m2).
  EXPECT_NEAR(v / r.touchdown->terminal_velocity_m_s, 1.0, 0.005);
}

TEST(Parachutes, FreeflyerPeaksByPhase) {
  // Issue 15, "Peaks by phase": the Freeflyer's flight peak is the main's opening, not the entry.
  // References: the entry peak is the engine's thesis-case value (2.868 g at 138,500 ft after a
  // first hump of 2.85 g, the thesis's Figure 37 double hump: TrajectoryThesisCases and
  // docs/trajectory.md, to 0.001 g); the opening's 3.50 g is the issue's figure (the README's
  // demo: 3.496 g at 713.85 s), checked against the drag equation at that instant,
  // q |(CD A + CD_S(t), CL A)| / (m g0) with the sample's own q, coefficients and canopy drag
  // area (1e-9: one sample, so only rounding).
  const scenario s = example("freeflyer-3deg");
  const auto r = run_trajectory(s);
  ASSERT_EQ(r.parachutes.size(), 2u);
  // The entry's peak, before the first deployment.
  EXPECT_NEAR(r.entry_max_load.load_g, 2.868, 0.001);
  EXPECT_LT(r.entry_max_load.time_s, r.parachutes[0].deployed.time_s);
  EXPECT_NEAR(r.entry_max_load.altitude_m, 138500.0 * 0.3048, 100.0 * 0.3048);
  // The flight's: the main's opening, 3.50 g.
  EXPECT_NEAR(r.max_load.load_g, 3.496, 0.001);
  EXPECT_NEAR(r.parachutes[1].peak_opening_load_g, 3.496, 0.001);
  EXPECT_NEAR(r.parachutes[1].peak_opening_load_g / r.max_load.load_g, 1.0, 1e-9);
  const phase_of_load phase = max_load_phase(r);
  EXPECT_EQ(phase.phase, load_phase::opening);
  EXPECT_EQ(phase.parachute, "main");
  const trajectory_sample& m = r.max_load;
  // (The sphere's lift, CL A, adds in quadrature: |a_aero| = q |(CD A + CD_S, CL A)| / m.)
  const double drag_area =
      m.drag_coefficient * s.vehicle.reference_area_m2 + m.parachute_drag_area_m2;
  const double lift_area = m.lift_coefficient * s.vehicle.reference_area_m2;
  EXPECT_GT(m.parachute_drag_area_m2, 0.0);
  EXPECT_NEAR(m.load_g,
              m.dynamic_pressure_pa * std::hypot(drag_area, lift_area) /
                  (s.vehicle.mass_kg * s.planet.constants.standard_gravity_m_s2),
              1e-9 * m.load_g);
  // Its altitude is the opening's (between the main's deployment at 1.2 km and full inflation).
  EXPECT_NEAR(r.parachutes[1].peak_opening_load_altitude_m, m.altitude_m, 1.0);
  EXPECT_LT(m.altitude_m, 1200.0);
  // Without parachutes the entry's peak is the flight's.
  const auto bare = run_trajectory(example("freeflyer-3deg", {{"stop.altitude", "10000 ft"}}),
                                   {.record_samples = false});
  EXPECT_TRUE(bare.parachutes.empty());
  EXPECT_EQ(bare.entry_max_load.load_g, bare.max_load.load_g);
  EXPECT_EQ(max_load_phase(bare).phase, load_phase::entry);
}

// load_peak events (issue 15): a peak is listed only if its topographic prominence (its height
// above the higher of its two cols, docs/trajectory.md "Events") is at least 5% of it or 0.1 g.
// The prominence of each listed peak, recomputed here from the written trajectory (every 0.05 s and
// every event: an independent reading of the same curve), must meet that to within 2% of the
// threshold (the cols are read on a different grid); the flight's maximum is always listed.
double prominence_in(const std::vector<trajectory_sample>& rows, double t, double v,
                     double trajectory_sample::*value = &trajectory_sample::load_g) {
  double left = v, right = v;
  std::size_t i = 0;
  while (i < rows.size() && rows[i].time_s < t)
    ++i;
  for (std::size_t k = i; k-- > 0 && rows[k].*value <= v;)
    left = std::min(left, rows[k].*value);
  for (std::size_t k = i; k < rows.size() && rows[k].*value <= v; ++k)
    right = std::min(right, rows[k].*value);
  return v - std::max(left, right);
}

std::vector<const trajectory_event*> load_peaks(const trajectory_result& r) {
  std::vector<const trajectory_event*> out;
  for (const trajectory_event& e : r.events) {
    if (e.name == "load_peak")
      out.push_back(&e);
  }
  return out;
}

void expect_prominent_peaks(const trajectory_result& r) {
  for (const trajectory_event* e : load_peaks(r)) {
    SCOPED_TRACE(e->state.time_s);
    if (e->state.time_s == r.max_load.time_s)
      continue;  // the flight's maximum: listed whatever its prominence
    const double needed = std::max(0.05 * e->state.load_g, 0.1);
    EXPECT_GE(prominence_in(r.samples, e->state.time_s, e->state.load_g), 0.98 * needed);
  }
}

TEST(LoadPeaks, OnlyPeaksThatStandOutAreListed) {
  // The Freeflyer: the entry's double hump (thesis Figure 37: 2.846 g at 152.92 s, 2.868 g at
  // 395.85 s, between them the skip's trough at 0.68 g) and the main's opening (3.496 g at
  // 713.85 s, the README's demo) are listed. Not listed: the ripple at 505.68 s (1.862 g, 0.0075 g
  // above the 1.855 g before it), the wobble under the main at 922.21 s (1.000 g), and the
  // drogue's at 685.19 s, 35 us after its full inflation (inflated_drogue, 2.7995 g): the load
  // peaks at that kink, a hair higher than the search's point on its shoulder.
  {
    const auto r = run_trajectory(example("freeflyer-3deg", {{"output.step", "0.05 s"}}));
    const auto peaks = load_peaks(r);
    ASSERT_EQ(peaks.size(), 3u);
    EXPECT_NEAR(peaks[0]->state.time_s, 152.92, 0.01);
    EXPECT_NEAR(peaks[0]->state.load_g, 2.846, 0.001);
    EXPECT_NEAR(peaks[1]->state.time_s, 395.85, 0.01);
    EXPECT_NEAR(peaks[1]->state.load_g, 2.868, 0.001);
    EXPECT_NEAR(peaks[2]->state.time_s, 713.85, 0.01);
    EXPECT_EQ(peaks[2]->state.load_g, r.max_load.load_g);
    expect_prominent_peaks(r);
    // Their rows are written; a dropped peak's is not (no row at 505.68 s off the 0.05 s grid).
    for (const trajectory_event* e : peaks) {
      EXPECT_TRUE(std::any_of(r.samples.begin(), r.samples.end(),
                              [&](const auto& x) { return x.time_s == e->state.time_s; }));
    }
    EXPECT_FALSE(std::any_of(r.samples.begin(), r.samples.end(), [](const auto& x) {
      return x.time_s > 505.66 && x.time_s < 505.69;  // grid rows at 505.65 and 505.70 s
    }));
    // Streamed rows (run --out) name the same events, row for row (a pending peak holds its rows
    // back until it is kept or dropped).
    std::vector<std::string> streamed;
    std::size_t rows = 0;
    const auto s = run_trajectory(example("freeflyer-3deg", {{"output.step", "0.05 s"}}),
                                  {.stream = [&](const trajectory_sample&, std::string_view names) {
                                    ++rows;
                                    if (!names.empty())
                                      streamed.emplace_back(names);
                                  }});
    EXPECT_EQ(rows, r.samples.size());
    EXPECT_EQ(s.rows, r.samples.size());
    std::size_t listed = 0;
    for (const std::string& n : streamed)
      listed += static_cast<std::size_t>(std::count(n.begin(), n.end(), ';')) + 1;
    EXPECT_EQ(listed, r.events.size());
    EXPECT_EQ(std::count_if(streamed.begin(), streamed.end(),
                            [](const std::string& n) { return n.find("load_peak") != n.npos; }),
              3);
  }
  // Apollo 10 (examples/apollo10.toml): the issue's two load_peak events 1.8 s apart (79.98 s at
  // 6.705 g, 81.78 s at 6.740 g) are one: the first sat on a load still rising to the second (no
  // dip between them), which is the flight's maximum.
  {
    const auto r = run_trajectory(example("apollo10", {{"output.step", "0.05 s"}}));
    std::size_t near = 0;
    for (const trajectory_event* e : load_peaks(r)) {
      if (e->state.time_s > 70.0 && e->state.time_s < 90.0) {
        ++near;
        EXPECT_NEAR(e->state.time_s, 81.78, 0.01);
        EXPECT_NEAR(e->state.load_g, 6.740, 0.001);
        EXPECT_EQ(e->state.time_s, r.max_load.time_s);
      }
    }
    EXPECT_EQ(near, 1u);
    expect_prominent_peaks(r);
  }
  // A skip-out just past the Freeflyer's shallow corridor bound (-0.538 deg, 0.016 g:
  // docs/design-tools.md): its only peak stands out by less than 0.1 g, yet as the flight's
  // maximum it is listed.
  {
    const auto r =
        run_trajectory(example("freeflyer-3deg", {{"entry.flight_path_angle", "-0.538 deg"}}));
    ASSERT_EQ(r.end, outcome::skip_out);
    const auto peaks = load_peaks(r);
    ASSERT_EQ(peaks.size(), 1u);
    EXPECT_EQ(peaks[0]->state.time_s, r.max_load.time_s);
    EXPECT_NEAR(r.max_load.load_g, 0.016, 0.001);
  }
}

// A peak on a kink of the atmosphere is the flight's, and listed. A steep, dense probe (1500 kg,
// CD A = 3 m2: 500 kg/m2, 7.5 km/s at -30 deg, no rotation) in a table atmosphere exponential
// (H = 7 km) down to 40 km and constant below it: its deceleration would peak near 25 km in the
// exponential air (Allen and Eggers: where rho = beta sin|gamma| / H = 0.036 kg/m3), so at 40 km
// the load and the heat flux still rise; below 40 km the density is constant and the speed falls,
// so both fall (the ballistic load is rho v^2 CD A / (2 m g0), the Sutton-Graves flux
// sqrt(rho) v^3). The maxima are at 40 km, where the density only kinks: each gets its event
// (the run reported a 21.27 g maximum at 40 km and no load_peak). At a thesis layer base, where
// the density jumps, a peak is the model's step and is not listed (the Freeflyer above).
TEST(LoadPeaks, APeakOnAKinkOfTheAtmosphereIsListed) {
  scenario s = example("ballistic-capsule", {{"planet.rotation", "false"},
                                             {"entry.flight_path_angle", "-30 deg"},
                                             {"vehicle.mass", "1500 kg"},
                                             {"vehicle.nose_radius", "0.5 m"},
                                             {"aerodynamics.drag_coefficient", "1.0"},
                                             {"stop.altitude", "20 km"},
                                             {"output.step", "0.01 s"}});
  const double below = 1.225 * std::exp(-40.0 / 7.0);
  std::vector<double> altitude_m, density;
  for (double km : {0.0, 40.0, 60.0, 80.0, 100.0, 120.0, 140.0}) {
    altitude_m.push_back(km * 1e3);
    density.push_back(1.225 * std::exp(-std::max(km, 40.0) / 7.0));
  }
  s.atmosphere.model = atmosphere_kind::table;
  s.atmosphere.table = std::make_shared<table_atmosphere>(altitude_m, density);
  const auto r = run_trajectory(s);
  ASSERT_EQ(r.end, outcome::stop_altitude);
  const auto listed_at_40_km = [&](const char* name, double trajectory_sample::*value,
                                   const trajectory_sample& maximum) {
    SCOPED_TRACE(name);
    const auto it = std::find_if(r.events.begin(), r.events.end(), [&](const auto& e) {
      return e.name == name && std::abs(e.state.altitude_m - 40e3) < 1e-3;
    });
    ASSERT_NE(it, r.events.end());
    EXPECT_EQ(it->state.*value, maximum.*value);
    // No row of the 0.01 s grid is higher (an independent look at the same flight).
    for (const trajectory_sample& row : r.samples)
      EXPECT_LE(row.*value, maximum.*value) << row.time_s;
  };
  listed_at_40_km("load_peak", &trajectory_sample::load_g, r.max_load);
  listed_at_40_km("heat_flux_peak", &trajectory_sample::heat_flux_w_m2, r.max_heat_flux);
  // The load there is the drag's at the table's density (the event's own speed; 1e-9 covers
  // the rounding of the speed and the interpolated density).
  const double g0 = s.planet.constants.standard_gravity_m_s2;
  const double v = r.max_load.velocity_m_s;
  EXPECT_NEAR(r.max_load.load_g, below * v * v * 1.0 * 3.0 / (2.0 * 1500.0 * g0),
              1e-9 * r.max_load.load_g);
}

// The same over the thesis model, whose layer bases are jumps (atmosphere_model::jumps_m): a
// density factor's point is a kink of the density, not a jump, so a peak on it is listed. The
// Freeflyer 3 deg with the factor 3 above 245,000 ft, falling linearly to 1 at 240,000 ft: the
// load rises into 245,000 ft (74,676 m, 0.3048 m/ft exact) and falls after it, as the factor
// falls by 3 over 1,524 m where the air thickens by exp(1524 / 7000) = 1.24 only. The run gave
// 0.720 g there and, before jumps_m, no load_peak (every breakpoint of a continued model was
// taken for a jump).
TEST(LoadPeaks, APeakOnADensityFactorsPointOverTheThesisModelIsListed) {
  const auto r = run_trajectory(
      example("freeflyer-3deg",
              {{"atmosphere.density_factor", R"([["240000 ft", 1.0], ["245000 ft", 3.0]])"},
               {"stop.altitude", "60 km"},
               {"output.step", "0.01 s"}}));
  ASSERT_EQ(r.end, outcome::stop_altitude);
  const double point_m = 245000.0 * 0.3048;
  const auto it = std::find_if(r.events.begin(), r.events.end(), [&](const auto& e) {
    return e.name == "load_peak" && std::abs(e.state.altitude_m - point_m) < 1e-3;
  });
  ASSERT_NE(it, r.events.end());
  // A maximum: no row of the 0.01 s grid within 5 s of it is higher.
  int neighbours = 0;
  for (const trajectory_sample& row : r.samples) {
    if (std::abs(row.time_s - it->state.time_s) < 5.0) {
      ++neighbours;
      EXPECT_LE(row.load_g, it->state.load_g) << row.time_s;
    }
  }
  EXPECT_GE(neighbours, 999);
}

// heat_flux_peak events follow the same rule, with a floor of 10 kW/m2 (ten times the 1 kW/m2
// below which no heat peak is listed): 5% of the peak or 10 kW/m2, the prominence recomputed from
// the rows as above. Not listed: the ballistic capsule's 1.387121 MW/m2 at 105.39 s, 1 s before
// its 1.387679 MW/m2 peak, on a heat flux still rising to it (no dip between them: prominence
// 0; a bracket of step ends), and the Freeflyer 10 deg's shoulder of 111.33 kW/m2 at 178.0 s, 0.3
// kW/m2 above the 111.04 kW/m2 before it. Listed: the Freeflyer 3 deg's second heating hump,
// 1.103 MW/m2 at 355.9 s, 0.19 MW/m2 (17.6%) above its trough at 281 s (the skip's).
TEST(HeatFluxPeaks, OnlyPeaksThatStandOutAreListed) {
  const auto heat_peaks = [](const trajectory_result& r) {
    std::vector<const trajectory_event*> out;
    for (const trajectory_event& e : r.events) {
      if (e.name == "heat_flux_peak")
        out.push_back(&e);
    }
    return out;
  };
  const auto expect_prominent = [&](const trajectory_result& r) {
    for (const trajectory_event* e : heat_peaks(r)) {
      SCOPED_TRACE(e->state.time_s);
      if (e->state.time_s == r.max_heat_flux.time_s)
        continue;
      const double v = e->state.heat_flux_w_m2;
      EXPECT_GE(prominence_in(r.samples, e->state.time_s, v, &trajectory_sample::heat_flux_w_m2),
                0.98 * std::max(0.05 * v, 1e4));
    }
  };
  {
    const auto r = run_trajectory(example("ballistic-capsule", {{"output.step", "0.05 s"}}));
    const auto peaks = heat_peaks(r);
    ASSERT_EQ(peaks.size(), 1u);
    EXPECT_NEAR(peaks[0]->state.time_s, 106.42, 0.01);
    EXPECT_EQ(peaks[0]->state.time_s, r.max_heat_flux.time_s);
  }
  {
    const auto r = run_trajectory(example("freeflyer-10deg", {{"output.step", "0.05 s"}}));
    const auto peaks = heat_peaks(r);
    ASSERT_EQ(peaks.size(), 1u);
    EXPECT_NEAR(peaks[0]->state.time_s, 57.72, 0.01);
  }
  {
    const auto r = run_trajectory(example("freeflyer-3deg", {{"output.step", "0.05 s"}}));
    const auto peaks = heat_peaks(r);
    ASSERT_EQ(peaks.size(), 2u);
    EXPECT_NEAR(peaks[0]->state.time_s, 139.29, 0.01);
    EXPECT_NEAR(peaks[1]->state.time_s, 355.91, 0.01);
    EXPECT_NEAR(peaks[1]->state.heat_flux_w_m2, 1.1027e6, 1e3);
    expect_prominent(r);
  }
}

TEST(Parachutes, OpeningLoadsAreTheSameWithoutWrittenRows) {
  // Sweeps and Monte Carlo run without rows, where the integrators form their dense output only
  // on request: the openings must come out the same as in a written run (an independent path
  // through the same steps), for both methods.
  for (const char* method : {"dopri5", "dop853"}) {
    SCOPED_TRACE(method);
    const scenario s = example("freeflyer-3deg", {{"integrator.method", method}});
    const auto written = run_trajectory(s);
    const auto summary = run_trajectory(s, {.record_samples = false});
    ASSERT_EQ(written.parachutes.size(), 2u);
    ASSERT_EQ(summary.parachutes.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
      EXPECT_NEAR(summary.parachutes[k].peak_opening_load_g,
                  written.parachutes[k].peak_opening_load_g, 1e-9);
      EXPECT_NEAR(summary.parachutes[k].deployed.time_s, written.parachutes[k].deployed.time_s,
                  1e-9);
    }
    EXPECT_NEAR(summary.max_load.load_g, written.max_load.load_g, 1e-9);
  }
}

TEST(Parachutes, AMainWaitsForItsDrogue) {
  // The main's altitude comes first, but it opens only after the drogue (at Mach 0.3 on the way
  // down): at the drogue's deployment its condition has already held, so it opens right then.
  scenario s = capsule_under_canopy();
  s.parachutes = {{.name = "drogue",
                   .drag_area_m2 = 1.0,
                   .trigger = deploy_trigger::time,
                   .trigger_level = 60.0},
                  {.name = "main",
                   .drag_area_m2 = 50.0,
                   .trigger = deploy_trigger::altitude,
                   .trigger_level = 28000.0}};
  const auto r = run_trajectory(s, {.record_samples = false});
  ASSERT_EQ(r.parachutes.size(), 2u);
  EXPECT_NEAR(r.parachutes[0].deployed.time_s, 60.0, 1e-9);
  EXPECT_EQ(r.parachutes[1].deployed.time_s, r.parachutes[0].deployed.time_s);
  EXPECT_NE(find_event(r, "release_drogue"), nullptr);
}

TEST(Parachutes, ACanopyThatNeverOpenedIsSaidSo) {
  // The Soyuz's drogue set to open at -1 km never opens, nor its main, which waits for it: the
  // summary says so for each rather than leaving them out (a 103.7 m/s touchdown then read as if
  // the scenario had no canopies). With the stop at 9 km the drogue (10.5 km) opens, the main
  // (7.5 km) does not.
  const auto never = example("soyuz-ms11", {{"parachute.drogue.deploy_altitude", "-1 km"}});
  const std::string text = io::summary_text(run_trajectory(never), never, false);
  EXPECT_NE(text.find("parachute drogue   not deployed: the run ended (ground) before it opened"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("parachute main     not deployed: the run ended (ground) before it opened"),
            std::string::npos);
  const auto high = example("soyuz-ms11", {{"stop.altitude", "9 km"}});
  const std::string stopped = io::summary_text(run_trajectory(high), high, false);
  EXPECT_NE(stopped.find("parachute drogue   deployed t = "), std::string::npos) << stopped;
  EXPECT_NE(stopped.find("parachute main     not deployed: the run ended (stop_altitude)"),
            std::string::npos);
}

// A lifting capsule flown lift-down (bank 180 deg) is turned toward the vertical from either side:
// the lift lies in the vertical plane through the velocity, which turns over as the path passes
// the vertical. Before, the integrator took 10^6 steps of microseconds in the last 0.1 s at
// 12.6 km and failed on max_steps; the run now ends where the path is vertical, saying why. The
// reference is geometric: the end's flight-path angle is -90 deg (to 1e-4 deg), Earth-relative.
TEST(LiftDown, AVerticalPathHeldByTheLiftEndsTheRunThere) {
  const auto r =
      run_trajectory(example("ballistic-capsule", {{"aerodynamics.lift_coefficient", "0.3"},
                                                   {"aerodynamics.bank_angle", "180 deg"}}));
  EXPECT_EQ(r.end, outcome::step_failure);
  EXPECT_NE(r.end_cause.find("the flight path turned vertical"), std::string::npos) << r.end_cause;
  EXPECT_NEAR(r.final_state.flight_path_angle_rad / units::deg, -90.0, 1e-4);
  EXPECT_LT(r.steps + r.rejected_steps, 2000u);  // (10^6 before: max_steps)
  EXPECT_GT(r.final_state.altitude_m, 10e3);     // above the stop altitude: ended by the check
  // Lift up instead (bank 0) never turns vertical: the run reaches its stop altitude.
  const auto up =
      run_trajectory(example("ballistic-capsule", {{"aerodynamics.lift_coefficient", "0.3"}}));
  EXPECT_NE(up.end, outcome::step_failure) << up.end_cause;
}

}  // namespace
}  // namespace reentry
