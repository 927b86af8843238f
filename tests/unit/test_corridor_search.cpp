// The corridor search (core/analysis/corridor.hpp) on synthetic functions with known roots.
// References: issue 5, "The entry corridor" (a coarse scan then bisection of each bound to the
// stated tolerance; each bound names what binds it; an empty corridor shows the closest approach).
// Synthetic model: x in [-20, -0.5] (an "angle"); it skips out above x = -1.2345 and its load
// 0.5 |x| exceeds 4 below x = -8 (root of 0.5 |x| = 4). The bounds are known exactly.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>
#include <vector>

#include "core/analysis/corridor.hpp"
#include "core/error.hpp"

namespace reentry::analysis {
namespace {

constexpr double skip_root = -1.2345;  // above it: skip-out
constexpr double load_root = -8.0;     // below it: load > 4

corridor_point synthetic(double x) {
  corridor_point p;
  p.value = x;
  p.max_load_g = 0.5 * std::fabs(x);
  p.excess = p.max_load_g / 4.0 - 1.0;
  p.outcome = x > skip_root ? "skip_out" : "stop_altitude";
  if (x > skip_root)
    p.verdict = corridor_reason::skip_out;
  else if (p.excess > 0.0)
    p.verdict = corridor_reason::max_load;
  return p;
}

TEST(CorridorSearch, BisectsBothBoundsToTheToleranceAndNamesWhatBinds) {
  const corridor_options o{.from = -0.5, .to = -20.0, .scan_points = 41, .tolerance = 1e-3};
  const corridor_result r = find_corridor(synthetic, o);
  ASSERT_FALSE(r.empty());
  EXPECT_EQ(r.intervals, 1u);
  // Lower (steeper) bound: bound by the load; upper (shallower): bound by skip-out.
  EXPECT_EQ(r.lower->reason, corridor_reason::max_load);
  EXPECT_EQ(r.upper->reason, corridor_reason::skip_out);
  // The reported value is inside and within the tolerance of the root; the outside end is
  // outside and within the tolerance of the reported value.
  EXPECT_GE(r.lower->value, load_root);
  EXPECT_LE(r.lower->value - load_root, 1e-3);
  EXPECT_LE(r.upper->value, skip_root);
  EXPECT_LE(skip_root - r.upper->value, 1e-3);
  ASSERT_TRUE(r.lower->outside && r.upper->outside);
  EXPECT_LT(r.lower->outside->value, load_root);
  EXPECT_GT(r.upper->outside->value, skip_root);
  EXPECT_LE(std::fabs(r.lower->value - r.lower->outside->value), 1e-3);
  EXPECT_TRUE(r.lower->inside.inside());
  // 41 scan points, then the bisection of a 0.4875 bracket to 1e-3: 9 halvings per bound.
  EXPECT_EQ(r.lower->bisections, 9u);
  EXPECT_EQ(r.upper->bisections, 9u);
  EXPECT_EQ(r.runs, 41u + 18u);
}

TEST(CorridorSearch, TheSameWithTheRangeTheOtherWayRoundAndOnThreads) {
  const corridor_options forward{.from = -0.5, .to = -20.0, .scan_points = 41, .tolerance = 1e-4};
  const corridor_options backward{.from = -20.0, .to = -0.5, .scan_points = 41, .tolerance = 1e-4};
  const auto a = find_corridor(synthetic, forward);
  const auto b = find_corridor(synthetic, backward);
  // A two-thread executor: results by index, so identical to the serial ones.
  const index_executor two_threads = [](std::size_t n, const index_function& fn) {
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
      for (std::size_t i; (i = next++) < n;)
        fn(i);
    };
    std::thread t(work);
    work();
    t.join();
  };
  const auto c = find_corridor(synthetic, forward, two_threads);
  for (const auto* r : {&a, &b, &c}) {
    EXPECT_NEAR(r->lower->value, load_root, 1e-4);
    EXPECT_NEAR(r->upper->value, skip_root, 1e-4);
    EXPECT_EQ(r->lower->reason, corridor_reason::max_load);
    EXPECT_EQ(r->upper->reason, corridor_reason::skip_out);
  }
  EXPECT_EQ(a.lower->value, c.lower->value);
  EXPECT_EQ(a.upper->value, c.upper->value);
}

TEST(CorridorSearch, ABoundAtTheEndOfTheRangeIsWithin) {
  // Range [-5, -0.5]: the load never binds, the steep end is the range's end.
  const auto r = find_corridor(synthetic, {.from = -0.5, .to = -5.0, .scan_points = 11});
  ASSERT_FALSE(r.empty());
  EXPECT_EQ(r.lower->reason, corridor_reason::within);
  EXPECT_EQ(r.lower->value, -5.0);
  EXPECT_FALSE(r.lower->outside);
  EXPECT_EQ(r.upper->reason, corridor_reason::skip_out);
}

TEST(CorridorSearch, AnEmptyCorridorShowsTheClosestApproach) {
  // A load limit nobody meets: load = 1 + 0.1 (x + 10)^2 > 0.5 everywhere; closest at x = -10.
  const auto f = [](double x) {
    corridor_point p;
    p.value = x;
    p.max_load_g = 1.0 + 0.1 * (x + 10.0) * (x + 10.0);
    p.excess = p.max_load_g / 0.5 - 1.0;
    p.verdict = corridor_reason::max_load;
    return p;
  };
  const auto r = find_corridor(f, {.from = -0.5, .to = -20.0, .scan_points = 40});
  EXPECT_TRUE(r.empty());
  EXPECT_FALSE(r.upper);
  ASSERT_TRUE(r.closest);
  EXPECT_NEAR(r.closest->value, -10.0, 0.5);  // the scan spacing is 0.5
  EXPECT_EQ(r.runs, 40u);
}

TEST(CorridorSearch, AmongSkipOutsTheClosestApproachIsTheDeepestPass) {
  // None captured: shallower passes skip out with less load. The deepest pass (the largest entry
  // load, here at -1.5) is the nearest to capture, although its margin under the load limit is
  // the smallest (excess closest to 0): a captured run's rule would pick the shallowest, 0.5.
  // An invalid value first, and the deepest pass twice (-1.5 and -2.5: the first is kept).
  std::vector<corridor_point> points{invalid_point(1.0, "cannot be built")};
  for (const double x : {0.5, -0.5, -1.5, -1.0}) {
    corridor_point p;
    p.value = x;
    p.verdict = corridor_reason::skip_out;
    p.entry_max_load_g = p.max_load_g = p.judged_load_g = 0.2 * (1.0 - x);  // 0.1 .. 0.5 g
    p.excess = p.judged_load_g / 4.0 - 1.0;                                 // under a 4 g limit
    points.push_back(p);
  }
  corridor_point tie = points.back();
  tie.value = -2.5;
  tie.entry_max_load_g = points[3].entry_max_load_g;  // -1.5's
  points.push_back(tie);
  auto closest = closest_approach(points);
  ASSERT_TRUE(closest);
  EXPECT_EQ(closest->value, -1.5);
  // A load that is not a number does not stay the closest.
  points[1].entry_max_load_g = std::nan("");
  EXPECT_EQ(closest_approach(points)->value, -1.5);
  // A captured run comes first whatever its excess, and an invalid value last.
  corridor_point captured;
  captured.value = -2.0;
  captured.verdict = corridor_reason::max_load;
  captured.excess = 2.0;
  points.push_back(captured);
  closest = closest_approach(points);
  ASSERT_TRUE(closest);
  EXPECT_EQ(closest->value, -2.0);
  EXPECT_EQ(closest_approach({invalid_point(1.0, "a"), invalid_point(2.0, "b")})->value, 1.0);
}

TEST(CorridorSearch, JudgesRunsAgainstTheLimits) {
  trajectory_result run;
  run.end = outcome::stop_altitude;
  run.max_load.load_g = 5.0;
  run.max_heat_flux.heat_flux_w_m2 = 1e5;
  run.final_state.heat_load_j_m2 = 1e7;
  // The load is 25% over, the flux 100% over: the flux binds.
  auto p = judge(-3.0, run, {.max_load_g = 4.0, .max_heat_flux_w_m2 = 5e4});
  EXPECT_EQ(p.verdict, corridor_reason::max_heat_flux);
  EXPECT_DOUBLE_EQ(p.excess, 1.0);
  // A value equal to its limit holds.
  p = judge(-3.0, run, {.max_load_g = 5.0});
  EXPECT_EQ(p.verdict, corridor_reason::inside);
  run.end = outcome::skip_out;
  EXPECT_EQ(judge(-3.0, run, {.max_load_g = 5.0}).verdict, corridor_reason::skip_out);
  EXPECT_EQ(invalid_point(1.0, "no").verdict, corridor_reason::invalid);
}

TEST(CorridorSearch, JudgesTheLoadOfEachPhase) {
  // Issue 15: the entry peaks at 2.5 g, the main opens at 3.5 g (t = 12 s, inside its inflation
  // from 10 to 16 s), the touchdown's stroke gives 3.25 g. Exact arithmetic: x / 3 - 1.
  trajectory_result run;
  run.end = outcome::ground;
  run.entry_max_load.load_g = 2.5;
  run.max_load.load_g = 3.5;
  run.max_load.time_s = 12.0;
  parachute_event main{
      .name = "main", .peak_opening_load_g = 3.5, .peak_opening_load_time_s = 12.0};
  main.deployed.time_s = 10.0;
  main.inflated = trajectory_sample{};
  main.inflated->time_s = 16.0;
  run.parachutes.push_back(main);
  run.touchdown = touchdown_state{.load_g = 3.25};
  corridor_point p = judge(-3.0, run, {.max_load_g = 3.0});  // all phases, the default
  EXPECT_EQ(p.verdict, corridor_reason::max_load);
  EXPECT_EQ(p.load_phase, "main opening");
  EXPECT_EQ(p.judged_load_g, 3.5);
  EXPECT_DOUBLE_EQ(p.excess, 0.5 / 3.0);
  EXPECT_DOUBLE_EQ(p.entry_excess, -0.5 / 3.0);  // inside on its entry alone
  // The entry alone: inside.
  p = judge(-3.0, run, {.max_load_g = 3.0, .phase = corridor_phase::entry});
  EXPECT_EQ(p.verdict, corridor_reason::inside);
  EXPECT_EQ(p.judged_load_g, 2.5);
  EXPECT_EQ(p.load_phase, "entry");
  // A harder landing than the opening: the touchdown binds.
  run.touchdown->load_g = 3.75;
  p = judge(-3.0, run, {.max_load_g = 3.0});
  EXPECT_EQ(p.load_phase, "touchdown");
  EXPECT_EQ(p.judged_load_g, 3.75);
  // A scan where every captured value fits on its entry and the same opening breaks the limit:
  // explained, the same load at each; with a value outside on its own entry, only the others.
  run.touchdown->load_g = 3.25;
  std::vector<corridor_point> scan = {judge(-2.0, run, {.max_load_g = 3.0}),
                                      judge(-3.0, run, {.max_load_g = 3.0})};
  trajectory_result skip = run;
  skip.end = outcome::skip_out;
  scan.push_back(judge(-0.5, skip, {.max_load_g = 3.0}));
  trajectory_result steep = run;
  steep.entry_max_load.load_g = 3.6;
  steep.max_load.load_g = 3.6;
  steep.max_load.time_s = 5.0;
  scan.push_back(judge(-9.0, steep, {.max_load_g = 3.0}));
  const auto limit = phase_limit_of(scan, {.max_load_g = 3.0});
  ASSERT_TRUE(limit);
  EXPECT_EQ(limit->phase, "main opening");
  EXPECT_EQ(limit->points, 2u);
  EXPECT_EQ(limit->max_load_g, 3.5);
  EXPECT_TRUE(limit->independent);
  // No explanation where a value is inside, or without a load limit.
  scan.push_back(judge(-2.5, run, {.max_load_g = 3.0, .phase = corridor_phase::entry}));
  EXPECT_FALSE(phase_limit_of(scan, {.max_load_g = 3.0}));
  EXPECT_FALSE(phase_limit_of({scan[0]}, {}));
}

TEST(CorridorSearch, RefusesBadOptions) {
  EXPECT_THROW(find_corridor(synthetic, {.from = -1, .to = -2, .scan_points = 1}), input_error);
  EXPECT_THROW(find_corridor(synthetic, {.from = -1, .to = -2, .tolerance = 0}), input_error);
  EXPECT_THROW(find_corridor(synthetic, {.from = -1, .to = -1}), input_error);
}

}  // namespace
}  // namespace reentry::analysis
