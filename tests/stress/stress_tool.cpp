// reentry_stress [COUNT [SEED [FIRST [THREADS]]]]: the randomized stress campaign
// (stress_case.hpp) over cases FIRST to FIRST + COUNT - 1 (FIRST 0 by default) on THREADS threads
// (default 1; 0: one per hardware thread). Case i is the same whatever the piece or the thread
// count, so a long campaign can be run in pieces. Prints the count of each outcome, the slowest
// case and every problem; the counts so far go to stderr every 1000 cases, so a campaign cut
// short still has its figures. Exit 1 when any case had a problem.
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <string>

#include "io/parallel_for.hpp"
#include "tests/stress/stress_case.hpp"

namespace {

std::string counts_text(const std::map<std::string, std::uint64_t>& counts) {
  std::string out;
  for (const auto& [name, n] : counts)
    out += fmt::format("{}{} {}", out.empty() ? "" : ", ", name, n);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace reentry::stress;
  const std::uint64_t count = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 100000;
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 20261214;
  const std::uint64_t first = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 0;
  const std::size_t threads = reentry::io::thread_count(
      argc > 4 ? static_cast<std::size_t>(std::strtoull(argv[4], nullptr, 10)) : 1);
  const auto start = std::chrono::steady_clock::now();
  std::mutex mutex;  // guards everything below; the cases themselves run unlocked
  std::map<std::string, std::uint64_t> counts;
  std::uint64_t problems = 0;
  std::size_t max_steps_seen = 0;
  double slowest = 0.0;
  std::uint64_t slowest_index = first;
  std::uint64_t done = 0;
  reentry::io::parallel_for(
      count,
      [&](std::size_t k) {
        const std::uint64_t i = first + k;
        const stress_case c = draw_case(seed, i);
        const case_result r = run_case(c);
        const std::lock_guard lock(mutex);
        if (!r.end) {
          ++counts["refused (exit 2)"];
          if (!names_a_key(r.error)) {
            ++problems;
            fmt::print("PROBLEM {}: refused without naming the key: {}\n", c.label, r.error);
            std::fflush(stdout);
          }
        } else {
          ++counts[reentry::to_string(*r.end)];
          max_steps_seen = std::max(max_steps_seen, r.steps);
          if (r.seconds > slowest)
            slowest = r.seconds, slowest_index = i;
          if (!r.problem.empty()) {
            ++problems;
            fmt::print("PROBLEM {}: {}\n", c.label, r.problem);
            std::fflush(stdout);
          }
        }
        if (++done % 1000 == 0) {
          fmt::print(stderr, "reentry_stress: {} of cases {} to {} done: {}; problems {}\n", done,
                     first, first + count - 1, counts_text(counts), problems);
        }
      },
      {.threads = threads});
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print("{} cases ({} to {}), seed {}, {:.1f} s wall on {} thread{}\n", count, first,
             first + count - 1, seed, wall, threads, threads == 1 ? "" : "s");
  for (const auto& [name, n] : counts)
    fmt::print("  {:<18} {}\n", name, n);
  fmt::print("most steps in one run: {} (max_steps = {})\n", max_steps_seen, k_max_steps);
  fmt::print("slowest run: case {} in {:.3f} s\n", slowest_index, slowest);
  fmt::print("problems: {}\n", problems);
  return problems ? 1 : 0;
}
