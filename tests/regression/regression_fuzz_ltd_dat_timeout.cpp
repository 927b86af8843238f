// Regression: the fuzz campaign of 2026-12-14 reported a 10 s timeout in fuzz_ltd_dat on
// fuzz/regressions/ltd_dat/timeout-f069b0e4... (an STS-4 LTD.DAT mutated into garbage from line
// 10 on). It did not reproduce: the input runs in about 0.3 ms of CPU (the stall was the run's
// nice 19 process starved on the loaded machine, docs/reliability.md). It stays as a regression:
// the reader must refuse it at line 10, naming the field, in well under a second of CPU time,
// and the fuzz.smoke test replays it on every run with libFuzzer's 10 s hang limit.
#include <gtest/gtest.h>

#include <ctime>
#include <fstream>
#include <sstream>
#include <string>

#include "io/legacy_files.hpp"
#include "support/test_support.hpp"

namespace reentry::io {
namespace {

TEST(RegressionFuzzLtdDat, TimeoutInputIsRefusedAtOnce) {
  std::ifstream in(std::string(REENTRY_SOURCE_DIR) +
                       "/fuzz/regressions/ltd_dat/timeout-f069b0e47184f12db5aafdeec0314e785f4acb6f",
                   std::ios::binary);
  ASSERT_TRUE(in) << "the regression input is missing";
  std::stringstream text;
  text << in.rdbuf();
  ASSERT_EQ(text.str().size(), 1159u);
  const std::clock_t start = std::clock();
  const std::string message = error_of([&] { (void)parse_ltd_dat(text.str(), "LTD.DAT"); });
  const double cpu_s = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  EXPECT_CONTAINS(message, "LTD.DAT:10: altitude [ft]: \"23~4000.\" is not a finite number");
  EXPECT_LT(cpu_s, 1.0);
}

}  // namespace
}  // namespace reentry::io
