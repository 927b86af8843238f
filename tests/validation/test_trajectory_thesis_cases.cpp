// The thesis's cases through the trajectory engine: they run to 10,000 ft without failure, the
// results converge as the tolerance tightens, and they are compared with the taylor-density engine
// (the 1991 method) at a 100 ft interval. docs/trajectory.md explains the differences.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/analysis/dispersion.hpp"
#include "core/atmosphere/thesis_atmosphere.hpp"
#include "core/entry/trajectory.hpp"
#include "core/scenario/models.hpp"
#include "core/units.hpp"
#include "io/montecarlo_run.hpp"
#include "io/scenario_file.hpp"

namespace reentry {
namespace {

constexpr double ft = units::ft;

// The thesis's cases stop at 10,000 ft (its Figures 21 and 34); examples/freeflyer-3deg.toml goes
// on under parachutes, so the stop is set here for all of them.
scenario example(const std::string& name, std::vector<io::override_setting> overrides = {}) {
  overrides.insert(overrides.begin(), {"stop.altitude", "10000 ft"});
  return io::read_scenario(std::string(REENTRY_SOURCE_DIR) + "/examples/" + name + ".toml",
                           overrides);
}

// The first sample at or below an altitude, descending.
const trajectory_sample& at_altitude(const trajectory_result& r, double altitude_m) {
  for (const auto& x : r.samples) {
    if (x.altitude_m <= altitude_m)
      return x;
  }
  return r.samples.back();
}

TEST(TrajectoryThesisCases, RunToTheLowestAltitudeWithoutFailure) {
  // Thesis Chapter 6: its method fails on large skips, level flight and low speeds; the STS-4 run
  // of Figure 22 stopped on an arccos error near 33,000 ft. The Cartesian engine has none of that.
  for (const char* name : {"sts4", "freeflyer-3deg", "freeflyer-10deg"}) {
    SCOPED_TRACE(name);
    const auto r = run_trajectory(example(name));
    EXPECT_EQ(r.end, outcome::stop_altitude);
    EXPECT_NEAR(r.final_state.altitude_m, 10000.0 * ft, 1e-3);
    for (const auto& x : r.samples) {
      ASSERT_TRUE(std::isfinite(x.velocity_m_s) && std::isfinite(x.load_g));
    }
  }
}

// Issue #4: breakpoints must not spoil step control. The thesis model's density jumps by up to
// 0.55% at its layer bases; the Freeflyer, entering at 350,000 ft, crosses 9 of them above
// 10,000 ft (DEN.DAT: 328,000, 295,000, 262,000, 207,000, 172,000, 154,000, 98,000, 66,000 and
// 36,000 ft). Approached, each costs the step aimed short of it, the sliver across it and at most
// one rejection; with the layers continued (now), one shortened step. The bounds are the
// approach's, which the continued run must meet too. The yardstick is the same run in the
// US 1976 model (no jumps, a similar profile): 192 steps and 4 rejections with DOPRI5 at
// rtol = atol = 1e-8 (193 and 1 at b886d4c). Before the
// step size was restored after a crossing and the approach aimed short, the thesis run took
// 263 steps with 17 rejections (commit 0830eb6); 214 with 6 with the approach 0.5% short (commit
// b886d4c), 194 with 3 at 0.03%; 185 with 4 now that the layers are continued across the bases
// (the US 1976 run: 192 with 4).
TEST(TrajectoryThesisCases, LayerBasesCostAFewStepsEach) {
  const std::vector<io::override_setting> tight = {{"integrator.relative_tolerance", "1e-8"},
                                                   {"integrator.absolute_tolerance", "1e-8"}};
  auto smooth_overrides = tight;
  smooth_overrides.push_back({"atmosphere.model", "us1976"});
  const auto thesis = run_trajectory(example("freeflyer-3deg", tight), {.record_samples = false});
  const auto smooth =
      run_trajectory(example("freeflyer-3deg", smooth_overrides), {.record_samples = false});
  ASSERT_EQ(thesis.end, outcome::stop_altitude);
  constexpr std::size_t crossings = 9;
  EXPECT_LE(thesis.steps, smooth.steps + 3 * crossings);
  EXPECT_LE(thesis.rejected_steps, smooth.rejected_steps + crossings);
}

// The thesis model as it is, but without continuing its layers: the engine then stops short of
// each base and steps across it with a sliver.
class thesis_without_continuation final : public atmosphere_model {
 public:
  [[nodiscard]] atmosphere_sample sample(double z) const override { return m_model.sample(z); }
  [[nodiscard]] double density(double z) const override { return m_model.density(z); }
  [[nodiscard]] std::string name() const override { return "thesis, not continued"; }
  [[nodiscard]] altitude_range valid_range() const override { return m_model.valid_range(); }
  [[nodiscard]] std::vector<double> breakpoints_m() const override {
    return m_model.breakpoints_m();
  }
  [[nodiscard]] std::vector<double> jumps_m() const override { return m_model.jumps_m(); }

 private:
  thesis_atmosphere m_model;
};

// The thesis model's layer bases are stepped across with the layer a step starts in continued
// (atmosphere_model::density_continued) and the run restarted at the located crossing. Without
// the continuation the engine stops short of each base and steps across with a sliver: the same
// flight by another step sequence. Measured at rtol = atol = 1e-10: the two agree to 6e-11 (peak
// load, end time, end speed, heat load); the bound is 10 times the tolerance. Continuing costs
// fewer evaluations: 2,705 against 2,903 (DOPRI5), 1,352 against 1,792 (DOP853).
TEST(TrajectoryThesisCases, ContinuedLayersAgreeWithStoppingAtEachBase) {
  for (const char* method : {"dopri5", "dop853"}) {
    SCOPED_TRACE(method);
    auto s = example("freeflyer-3deg", {{"integrator.method", method},
                                        {"integrator.relative_tolerance", "1e-10"},
                                        {"integrator.absolute_tolerance", "1e-10"}});
    ASSERT_TRUE(make_atmosphere(s.atmosphere)->continues_layers());
    const auto continued = run_trajectory(s, {.record_samples = false});
    s.atmosphere.custom_model = std::make_shared<thesis_without_continuation>();
    const auto stopped = run_trajectory(s, {.record_samples = false});
    ASSERT_EQ(continued.end, outcome::stop_altitude);
    ASSERT_EQ(stopped.end, outcome::stop_altitude);
    EXPECT_NEAR(continued.max_load.load_g / stopped.max_load.load_g, 1.0, 1e-9);
    EXPECT_NEAR(continued.final_state.time_s / stopped.final_state.time_s, 1.0, 1e-9);
    EXPECT_NEAR(continued.final_state.velocity_m_s / stopped.final_state.velocity_m_s, 1.0, 1e-9);
    EXPECT_NEAR(continued.final_state.heat_load_j_m2 / stopped.final_state.heat_load_j_m2, 1.0,
                1e-9);
    EXPECT_LT(continued.function_evaluations, stopped.function_evaluations);
  }
}

// A peak next to a layer base, where the thesis model's density jumps down 0.14-0.55%: the
// engine's maximum must be the trajectory's. Samples of examples/freeflyer-montecarlo.toml (seed
// 1, `reentry montecarlo --replay N`) whose load peaks within 5 s of the base at 172,000 ft
// (52,426 m): 1,631 peaks after it, 84 and 734 (at rtol 1e-9) before it, inside the step that
// crosses it. The reference is the largest load of the written trajectory sampled every 0.01 s
// (events left out). The samples lie on the computed trajectory, so none exceeds its maximum,
// and about a smooth maximum they read low by at most |f''| dt^2 / 8 = 4e-8 g (|f''| = 3e-3
// g/s2 measured there): the engine's value must be at least theirs (less 1e-8 g for the
// search's time tolerance) and within 1e-6 relative of it. Before the peak window restarted at each
// base, the engine reported 3.108 g at 144.1 s (the value at the base) for sample 1,631, whose
// trajectory reaches 3.146 g at 149.2 s; 116 of the Monte Carlo's 2,000 samples had their peak
// load read low by more than 1e-4 (106 by more than 0.1%).
TEST(TrajectoryThesisCases, PeaksNextToALayerBaseAreFound) {
  struct case_ {
    std::uint64_t index;
    const char* rtol;
  };
  for (const case_ c : {case_{1631, "1e-6"}, case_{84, "1e-6"}, case_{734, "1e-9"}}) {
    SCOPED_TRACE(c.index);
    const auto plan = io::read_montecarlo_plan(
        std::string(REENTRY_SOURCE_DIR) + "/examples/freeflyer-montecarlo.toml",
        {{"integrator.relative_tolerance", c.rtol}, {"output.step", "0.01 s"}});
    const auto dispersed = analysis::disperse(plan, 1, c.index);
    ASSERT_EQ(dispersed.status, analysis::sample_status::flown);
    const auto r = run_trajectory(dispersed.s);
    double sampled = 0.0;
    for (const auto& x : r.samples) {
      const bool event = std::any_of(r.events.begin(), r.events.end(),
                                     [&](const auto& e) { return e.state.time_s == x.time_s; });
      if (!event && x.load_g > sampled)
        sampled = x.load_g;
    }
    EXPECT_GE(r.max_load.load_g, sampled - 1e-8);
    EXPECT_NEAR(r.max_load.load_g / sampled, 1.0, 1e-6);
    // A maximum, not the base's step (DEN.DAT's row base at 172,000 ft).
    EXPECT_GT(std::abs(r.max_load.altitude_m - 172000.0 * ft), 1.0);
  }
}

TEST(TrajectoryThesisCases, ConvergeAsTheToleranceTightens) {
  // Issue #4: peak load and end state to 1e-8 relative at rtol 1e-12 (against 1e-13).
  // Measured: 4e-12 on the peak, 3e-14 on the end speed and time.
  const auto run_at = [](const char* rtol) {
    return run_trajectory(example("freeflyer-3deg", {{"integrator.method", "dop853"},
                                                     {"integrator.relative_tolerance", rtol},
                                                     {"integrator.absolute_tolerance", "1e-12"}}));
  };
  const auto a = run_at("1e-12"), b = run_at("1e-13");
  EXPECT_NEAR(a.max_load.load_g / b.max_load.load_g, 1.0, 1e-8);
  // The time of a maximum is ill-conditioned (the load is flat there: a value error d moves it by
  // sqrt(d / curvature)), so it converges more slowly; measured 2.3e-8.
  EXPECT_NEAR(a.max_load.time_s / b.max_load.time_s, 1.0, 1e-6);
  EXPECT_NEAR(a.final_state.velocity_m_s / b.final_state.velocity_m_s, 1.0, 1e-8);
  EXPECT_NEAR(a.final_state.time_s / b.final_state.time_s, 1.0, 1e-8);
  EXPECT_NEAR(a.final_state.downrange_m / b.final_state.downrange_m, 1.0, 1e-8);
  // And dopri5 at its default tolerance is within 1e-6 of the converged peak.
  const auto d = run_trajectory(example("freeflyer-3deg"));
  EXPECT_NEAR(d.max_load.load_g / b.max_load.load_g, 1.0, 1e-6);
}

TEST(TrajectoryThesisCases, Sts4AgreesWithTheTaylorDensityEngine) {
  // STS-4's shallow lifting glide: the two engines' velocities agree within 3% at every
  // altitude from 300,000 to 25,000 ft (measured: at most 2.6%, at 150,000 ft), and the peak
  // sensed load within 2% (2.397 g against 2.406 g).
  const auto modern = run_trajectory(example("sts4"));
  const auto legacy = run_trajectory(example(
      "sts4", {{"integrator.method", "taylor_density"}, {"integrator.interval", "100 ft"}}));
  ASSERT_EQ(legacy.end, outcome::stop_altitude);
  for (double z_ft = 300000; z_ft >= 25000; z_ft -= 25000) {
    const double vm = at_altitude(modern, z_ft * ft).velocity_m_s;
    const double vl = at_altitude(legacy, z_ft * ft).velocity_m_s;
    EXPECT_NEAR(vl / vm, 1.0, 0.03) << "at " << z_ft << " ft";
  }
  EXPECT_NEAR(legacy.max_load.load_g / modern.max_load.load_g, 1.0, 0.02);
}

TEST(TrajectoryThesisCases, FreeflyerSteepEntryPeakAgreesAndTheShallowOneDoesNot) {
  // 10 deg: a steep, nearly ballistic entry: the peaks agree within 7% (17.43 g at 114,500 ft
  // against 16.43 g at 115,100 ft) and the velocities within 5% down to 125,000 ft, where the
  // braking is so steep in altitude that a few hundred feet of shift moves V by 20%.
  const auto steep = run_trajectory(example("freeflyer-10deg"));
  const auto steep_legacy =
      run_trajectory(example("freeflyer-10deg", {{"integrator.method", "taylor_density"},
                                                 {"integrator.interval", "100 ft"}}));
  EXPECT_NEAR(steep_legacy.max_load.load_g / steep.max_load.load_g, 1.0, 0.07);
  EXPECT_NEAR(steep_legacy.max_load.altitude_m, steep.max_load.altitude_m, 1000.0 * ft);
  for (double z_ft = 300000; z_ft >= 125000; z_ft -= 25000) {
    EXPECT_NEAR(at_altitude(steep_legacy, z_ft * ft).velocity_m_s /
                    at_altitude(steep, z_ft * ft).velocity_m_s,
                1.0, 0.05)
        << "at " << z_ft << " ft";
  }
  // 3 deg: the shallow entry skips near 170,000 ft (thesis Figure 36: "a slight skip at
  // 165,000 ft"); the two methods part there. The legacy method's step is held at a fixed
  // altitude interval and it maps altitude to density with the exponential model's
  // H = 21,981.6 ft while the thesis's own density falls with a local scale height near
  // 27,000 ft at 150,000-200,000 ft, so it bites deeper: its peak (3.75 g at 87,900 ft at a
  // 100 ft interval; 3.34 g at 167,000 ft at the thesis's 1000 ft) is neither the engine's
  // (2.87 g at 138,500 ft) nor converged in the interval.
  const auto shallow = run_trajectory(example("freeflyer-3deg"));
  const auto shallow_legacy =
      run_trajectory(example("freeflyer-3deg", {{"integrator.method", "taylor_density"},
                                                {"integrator.interval", "100 ft"}}));
  EXPECT_NEAR(shallow.max_load.load_g, 2.868, 0.001);
  EXPECT_GT(shallow_legacy.max_load.load_g / shallow.max_load.load_g, 1.2);
  EXPECT_NEAR(at_altitude(shallow_legacy, 200000 * ft).velocity_m_s /
                  at_altitude(shallow, 200000 * ft).velocity_m_s,
              1.0, 0.01);  // before the skip they agree (measured 0.6%)
}

}  // namespace
}  // namespace reentry

namespace reentry {
namespace {

// vehicle.heating_scale multiplies the Sutton-Graves heat flux q = k sqrt(rho / r_n) V^3 and
// nothing else: the heat flux does not act on the motion, so the peak and the heat load (its
// integral) are scaled exactly, to the integration's tolerance (the heat load is a state of the
// step control, so the steps differ a little: 1e-6 relative is rtol 1e-9 with room). The key was
// added as docs/design.md's worked example: one registry row and the member it sets.
TEST(TrajectoryThesisCases, HeatingScaleScalesTheHeatFluxAlone) {
  const trajectory_result nominal = run_trajectory(example("freeflyer-3deg"), {});
  const trajectory_result scaled =
      run_trajectory(example("freeflyer-3deg", {{"vehicle.heating_scale", "1.2"}}), {});
  EXPECT_NEAR(scaled.max_heat_flux.heat_flux_w_m2 / nominal.max_heat_flux.heat_flux_w_m2, 1.2,
              1e-6);
  EXPECT_NEAR(scaled.final_state.heat_load_j_m2 / nominal.final_state.heat_load_j_m2, 1.2, 1e-6);
  EXPECT_NEAR(scaled.max_load.load_g, nominal.max_load.load_g, 1e-7 * nominal.max_load.load_g);
}

}  // namespace
}  // namespace reentry
