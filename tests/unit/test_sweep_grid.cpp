// Sweep grids (core/analysis/sweep_grid.hpp).
// References: issue 5, "Sweeps": `--vary entry.flight_path_angle=-1deg:-10deg:0.25deg` runs from
// FROM to TO inclusive; docs/design-tools.md (the sign of STEP is ignored, TO is included within
// rounding, the first key varies slowest). The expected values below are exact arithmetic.
#include <gtest/gtest.h>

#include <vector>

#include "core/analysis/sweep_grid.hpp"
#include "core/error.hpp"
#include "support/test_support.hpp"

namespace reentry::analysis {
namespace {

TEST(SweepGrid, TheIssueExampleRunsFromFromToToInclusive) {
  // -1 to -10 by 0.25: 36 steps, 37 values; the step's sign does not matter.
  for (double step : {0.25, -0.25}) {
    const auto v = axis_values({.from = -1.0, .to = -10.0, .step = step});
    ASSERT_EQ(v.size(), 37u);
    EXPECT_EQ(v.front(), -1.0);
    EXPECT_EQ(v[1], -1.25);
    EXPECT_EQ(v.back(), -10.0);
  }
}

TEST(SweepGrid, ToIsIncludedWithinRoundingAndExactlyEqual) {
  // 0 to 0.3 by 0.1: 0.3 / 0.1 = 2.9999999999999996 in doubles; the last value is exactly 0.3.
  const auto v = axis_values({.from = 0.0, .to = 0.3, .step = 0.1});
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v.back(), 0.3);
  EXPECT_EQ(v[1], 0.1);
}

TEST(SweepGrid, ToOffTheGridIsNotPassed) {
  const auto v = axis_values({.from = 1.0, .to = 2.0, .step = 0.3});
  ASSERT_EQ(v.size(), 4u);  // 1, 1.3, 1.6, 1.9
  EXPECT_DOUBLE_EQ(v.back(), 1.9);
  EXPECT_LT(v.back(), 2.0);
}

TEST(SweepGrid, EqualEndsGiveOneValueAndAZeroStepIsRefused) {
  EXPECT_EQ(axis_values({.from = 5.0, .to = 5.0, .step = 0.0}), std::vector<double>{5.0});
  EXPECT_THROW(axis_values({.from = 0.0, .to = 1.0, .step = 0.0}), input_error);
  EXPECT_THROW(axis_values({.from = 0.0, .to = 1.0, .step = 1e-9}, 1000), input_error);
  // The message gives the step as it is (it read "STEP 0" in six fixed decimals): 1 / 1e-9
  // intervals, so 10^9 + 1 values.
  EXPECT_CONTAINS(error_of([] { (void)axis_values({.from = 0.0, .to = 1.0, .step = 1e-9}, 1000); }),
                  "STEP 1e-09 makes 1000000001 values from 0 to 1; at most 1000 are allowed");
}

TEST(SweepGrid, TwoAxesMakeTheFullGridFirstAxisSlowest) {
  const auto p = grid_points({{1.0, 2.0}, {10.0, 20.0, 30.0}});
  ASSERT_EQ(p.size(), 6u);
  EXPECT_EQ(p[0], (std::vector<double>{1.0, 10.0}));
  EXPECT_EQ(p[2], (std::vector<double>{1.0, 30.0}));
  EXPECT_EQ(p[3], (std::vector<double>{2.0, 10.0}));
  EXPECT_EQ(p[5], (std::vector<double>{2.0, 30.0}));
  EXPECT_THROW(grid_points({{1.0, 2.0}, {1.0, 2.0}}, 3), input_error);
}

}  // namespace
}  // namespace reentry::analysis
