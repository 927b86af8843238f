// Randomized stress in the suite: the first 1000 seeded scenarios (stress_case.hpp; the 10^5
// campaign is build/bin/reentry_stress, docs/reliability.md), the first 250 in the sanitizer
// build (REENTRY_STRESS_CASES, tests/CMakeLists.txt), where a case runs about three times slower.
// Each ends with a named outcome within max_steps and a bounded time, with no NaN or infinity
// anywhere in its outputs; a refused draw is refused with a message naming its key.
#include <gtest/gtest.h>

#include <map>

#include "tests/stress/stress_case.hpp"

#ifndef REENTRY_STRESS_CASES
#define REENTRY_STRESS_CASES 1000
#endif

namespace reentry::stress {
namespace {

TEST(Stress, RandomScenariosEndCleanly) {
  constexpr std::uint64_t seed = 20261214;
  constexpr std::uint64_t count = REENTRY_STRESS_CASES;
  std::map<std::string, int> counts;
  for (std::uint64_t i = 0; i < count; ++i) {
    const stress_case c = draw_case(seed, i);
    const case_result r = run_case(c);
    if (!r.end) {
      ++counts["refused"];
      EXPECT_TRUE(names_a_key(r.error)) << c.label << ": " << r.error;
      continue;
    }
    ++counts[to_string(*r.end)];
    EXPECT_EQ(r.problem, "") << c.label;
    EXPECT_LT(r.seconds, 60.0) << c.label;
  }
  for (const auto& [name, n] : counts)
    std::printf("  %-14s %d\n", name.c_str(), n);
  EXPECT_GT(counts["refused"], 0);
}

}  // namespace
}  // namespace reentry::stress
