// The Monte Carlo summary's statistics computed in passes over a value store (core/analysis/
// statistics summarize_columns, core/analysis/value_store, io/spill_value_store).
//
// Reference: an independent computation in the test: each column copied, sorted with std::sort,
// and read with Hyndman and Fan's definition 7 (h = (n - 1) p, linear between x[floor h] and
// x[floor h + 1]), written out here rather than through quantile_sorted; the mean and the sample
// standard deviation by two plain passes in row order. The radix selection must return exactly
// the sorted copy's order statistics, so percentiles, min and max are compared with ==, and the
// moments too (the same sums in the same order).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/analysis/distributions.hpp"
#include "core/analysis/montecarlo_summary.hpp"
#include "core/analysis/random.hpp"
#include "core/analysis/statistics.hpp"
#include "core/analysis/value_store.hpp"
#include "io/spill_value_store.hpp"

namespace {

using namespace reentry::analysis;

double definition7_by_sorting(std::vector<double> x, double p) {
  std::sort(x.begin(), x.end());
  const double h = static_cast<double>(x.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= x.size())
    return x.back();
  return x[lo] + (h - static_cast<double>(lo)) * (x[lo + 1] - x[lo]);
}

// Columns chosen to reach the corners of the radix keys: normal draws of both signs; values
// that repeat (a few distinct levels, so order statistics fall in runs of equal keys); large and
// tiny magnitudes and subnormals; one constant column; the largest finite magnitudes (results are
// finite: infinities are never summarized).
std::vector<std::vector<double>> columns(std::size_t n) {
  std::vector<std::vector<double>> c(6, std::vector<double>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const double u = sample_uniform(5, i, 0);
    const double z = draw_offset({.kind = distribution_kind::normal, .sigma = 3.0}, u);
    c[0][i] = z;
    c[1][i] = std::floor(4.0 * sample_uniform(5, i, 1)) - 1.5;
    c[2][i] = std::ldexp(z, static_cast<int>(i % 41) * 25 - 500);
    c[3][i] = 2.5;
    c[4][i] = i % 3 == 0 ? std::numeric_limits<double>::denorm_min() * static_cast<double>(i)
                         : -std::numeric_limits<double>::min() * z;
    c[5][i] = i == n / 2   ? std::numeric_limits<double>::max()
              : i == n / 3 ? -std::numeric_limits<double>::max()
                           : z * 1e299;
  }
  return c;
}

template <class Store>
void fill(Store& store, const std::vector<std::vector<double>>& c) {
  std::vector<double> row(c.size());
  for (std::size_t i = 0; i < c[0].size(); ++i) {
    for (std::size_t k = 0; k < c.size(); ++k)
      row[k] = c[k][i];
    store.append(row);
  }
}

void expect_as_by_sorting(const std::vector<summary_statistics>& s,
                          const std::vector<std::vector<double>>& c) {
  ASSERT_EQ(s.size(), c.size());
  for (std::size_t k = 0; k < c.size(); ++k) {
    const std::vector<double>& x = c[k];
    const double n = static_cast<double>(x.size());
    double sum = 0.0;
    for (const double v : x)
      sum += v;
    const double mean = sum / n;
    EXPECT_EQ(s[k].count, x.size());
    EXPECT_EQ(s[k].min, *std::min_element(x.begin(), x.end())) << k;
    EXPECT_EQ(s[k].max, *std::max_element(x.begin(), x.end())) << k;
    EXPECT_EQ(s[k].p01, definition7_by_sorting(x, 0.01)) << k;
    EXPECT_EQ(s[k].p50, definition7_by_sorting(x, 0.50)) << k;
    EXPECT_EQ(s[k].p99, definition7_by_sorting(x, 0.99)) << k;
    if (std::isfinite(mean)) {
      double squares = 0.0;
      for (const double v : x)
        squares += (v - mean) * (v - mean);
      EXPECT_EQ(s[k].mean, mean) << k;
      EXPECT_EQ(s[k].standard_deviation, x.size() > 1 ? std::sqrt(squares / (n - 1.0)) : 0.0) << k;
    }
  }
}

TEST(SummaryStore, ColumnStatisticsAreThoseOfASortedCopy) {
  // Sizes where definition 7 lands on, between and next to the last order statistics.
  for (const std::size_t n : {1u, 2u, 3u, 100u, 101u, 1000u, 4099u}) {
    const auto c = columns(n);
    memory_value_store store(c.size());
    fill(store, c);
    expect_as_by_sorting(summarize_columns(store), c);
  }
}

TEST(SummaryStore, EmptyStoreGivesZeroCounts) {
  memory_value_store store(3);
  const auto s = summarize_columns(store);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[1].count, 0u);
  EXPECT_EQ(s[1].p50, 0.0);
}

// The spilled store gives back every row in order, holds a bounded buffer whatever its size,
// and the statistics are bit-identical to the in-memory store's.
TEST(SummaryStore, SpillStoreKeepsOrderAndBoundedMemory) {
  constexpr std::size_t n = 20011;  // not a multiple of the buffer: a partial buffer at the end
  const auto c = columns(n);
  reentry::io::spill_value_store spilled(c.size(), 0, 64);
  fill(spilled, c);
  EXPECT_EQ(spilled.size(), n);
  EXPECT_EQ(spilled.spilled_rows(), n / 64 * 64);
  EXPECT_EQ(spilled.buffer_capacity(), 64 * c.size());
  std::size_t i = 0;
  bool in_order = true;
  spilled.for_each([&](std::span<const double> row) {
    for (std::size_t k = 0; k < c.size(); ++k)
      in_order = in_order && row[k] == c[k][i];
    ++i;
  });
  EXPECT_EQ(i, n);
  EXPECT_TRUE(in_order);
  expect_as_by_sorting(summarize_columns(spilled), c);
  // Appending after a pass goes on at the end.
  const std::vector<double> extra(c.size(), 7.0);
  spilled.append(extra);
  std::size_t rows = 0;
  double last = 0.0;
  spilled.for_each([&](std::span<const double> row) {
    ++rows;
    last = row[0];
  });
  EXPECT_EQ(rows, n + 1);
  EXPECT_EQ(last, 7.0);
}

// The accumulator recomputes after an add: statistics follow the samples added since.
TEST(SummaryStore, AccumulatorRecomputesAfterAnAdd) {
  summary_accumulator acc(
      {}, std::make_unique<reentry::io::spill_value_store>(summary_quantity_count, 2));
  sample_result r;
  r.end = sample_outcome::stop_altitude;
  r.peak_load_g = 3.0;
  acc.add(r);
  EXPECT_EQ(acc.statistics(summary_quantity::peak_load_g).max, 3.0);
  r.peak_load_g = 5.0;
  acc.add(r);
  r.peak_load_g = 4.0;
  acc.add(r);
  const summary_statistics s = acc.statistics(summary_quantity::peak_load_g);
  EXPECT_EQ(s.max, 5.0);
  EXPECT_EQ(s.p50, 4.0);
  EXPECT_EQ(s.mean, 4.0);
}

}  // namespace
