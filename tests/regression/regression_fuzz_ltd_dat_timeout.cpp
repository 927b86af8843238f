// Regression: the fuzz campaign of 2026-12-14 twice reported a timeout in fuzz_ltd_dat (10 s,
// then 12 s), on the two inputs in fuzz/regressions/ltd_dat/ (STS-4 LTD.DATs mutated into garbage
// from line 10 on). Neither reproduced: each runs in 0.2-0.4 ms of CPU, and both stack traces
// stop in AddressSanitizer's allocator recycling its quarantine, in a nice 19 process starved on
// the loaded machine (docs/reliability.md). They stay as regressions: the reader must refuse each
// at line 10, naming the field, in well under a second of CPU time; every fuzz run (the smoke
// tests too) also replays them under libFuzzer's hang limit.
#include <gtest/gtest.h>

#include <ctime>
#include <fstream>
#include <sstream>
#include <string>

#include "io/legacy_files.hpp"
#include "support/test_support.hpp"

namespace reentry::io {
namespace {

struct timeout_input {
  const char* name;
  std::size_t size;
  const char* message;
};

TEST(RegressionFuzzLtdDat, TimeoutInputsAreRefusedAtOnce) {
  const timeout_input inputs[] = {
      {"timeout-f069b0e47184f12db5aafdeec0314e785f4acb6f", 1159,
       "LTD.DAT:10: altitude [ft]: \"23~4000.\" is not a finite number"},
      {"timeout-d08c4e8315a2ecb510a8145dd8ba8f48457eb668", 697,
       "LTD.DAT:10: CL: \".\" is not a finite number"},
  };
  for (const auto& input : inputs) {
    SCOPED_TRACE(input.name);
    std::ifstream in(std::string(REENTRY_SOURCE_DIR) + "/fuzz/regressions/ltd_dat/" + input.name,
                     std::ios::binary);
    ASSERT_TRUE(in) << "the regression input is missing";
    std::stringstream text;
    text << in.rdbuf();
    ASSERT_EQ(text.str().size(), input.size);
    const std::clock_t start = std::clock();
    const std::string message = error_of([&] { (void)parse_ltd_dat(text.str(), "LTD.DAT"); });
    const double cpu_s = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    EXPECT_CONTAINS(message, input.message);
    EXPECT_LT(cpu_s, 1.0);
  }
}

}  // namespace
}  // namespace reentry::io
