#pragma once
// Summary statistics of a Monte Carlo: moments, order statistics and a confidence interval for a
// proportion. Pure functions of the values in the order given (the caller keeps them in sample
// order, so the result does not depend on the number of threads or processes).
#include <cstddef>
#include <span>
#include <vector>

#include "core/analysis/value_store.hpp"

namespace reentry::analysis {

// The p-quantile (p in [0, 1]) of values already sorted ascending, by linear interpolation
// between order statistics: Hyndman and Fan's definition 7 (R. J. Hyndman, Y. Fan, "Sample
// quantiles in statistical packages", The American Statistician 50(4), 1996, 361-365), the
// default of R and NumPy: h = (n - 1) p, Q = x[floor h] + (h - floor h)(x[floor h + 1] - x[floor
// h]) with 0-based x. Throws input_error for an empty span or p outside [0, 1].
double quantile_sorted(std::span<const double> sorted, double p);

struct summary_statistics {
  std::size_t count = 0;
  double mean = 0.0;
  double standard_deviation = 0.0;  // sample (n - 1) standard deviation; 0 for one value
  double min = 0.0;
  double max = 0.0;
  double p01 = 0.0;  // 1st, 50th, 99th percentiles (definition 7 above)
  double p50 = 0.0;
  double p99 = 0.0;
};

// Of `values` (any order). Mean and standard deviation by two passes (the second on deviations
// from the mean). Empty input: count 0, every field 0. The same as summarize_columns of one column.
summary_statistics summarize(std::span<const double> values);

// summarize() of each column of the store's rows, computed in passes over the store with memory
// independent of its size: the sums in row order, then the order statistics the percentiles need
// by radix selection (the values' bits taken as ordered 64-bit keys, 8 bits a pass), so every
// figure is exact (what sorting would give) and the same for any way the rows are stored.
// Values must not be NaN.
std::vector<summary_statistics> summarize_columns(const value_store& store);

struct proportion_interval {
  double estimate = 0.0;  // k / n
  double lower = 0.0;
  double upper = 0.0;
};

// The Wilson score interval for a binomial proportion with k successes in n trials (E. B. Wilson,
// "Probable inference, the law of succession, and statistical inference", J. American Statistical
// Association 22, 1927, 209-212; recommended over the Wald interval by L. D. Brown, T. T. Cai,
// A. DasGupta, "Interval estimation for a binomial proportion", Statistical Science 16, 2001):
//   centre = (k + z^2/2) / (n + z^2), half width = z sqrt(k (n - k) / n + z^2/4) / (n + z^2).
// z defaults to the 97.5% normal quantile (a 95% two-sided interval). n = 0: [0, 1].
proportion_interval wilson_interval(std::size_t k, std::size_t n, double z = 1.959963984540054);

}  // namespace reentry::analysis
