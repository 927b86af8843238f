#include "core/analysis/sweep_grid.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/number_text.hpp"

namespace reentry::analysis {
std::vector<double> axis_values(const sweep_axis& axis, std::size_t max_points) {
  if (!std::isfinite(axis.from) || !std::isfinite(axis.to) || !std::isfinite(axis.step))
    throw input_error("FROM, TO and STEP must be finite numbers");
  if (axis.from == axis.to)
    return {axis.from};
  const double step = std::fabs(axis.step);
  if (step == 0.0)
    throw input_error("STEP is zero; it must be nonzero when FROM and TO differ");
  const double span = axis.to - axis.from;
  const double direction = span > 0.0 ? 1.0 : -1.0;
  const double ratio = std::fabs(span) / step;  // the number of steps from FROM to TO
  // Within rounding: 1e-9 steps, widened for very long axes where the ratio itself is rounded.
  const double rounding = 1e-9 + 1e-14 * ratio;
  const double whole = std::round(ratio);
  const bool reaches_to = std::fabs(ratio - whole) <= rounding;
  const double intervals = reaches_to ? whole : std::floor(ratio);
  if (!(intervals + 1.0 <= static_cast<double>(max_points))) {
    // (The shortest text of each number: a step of 1e-9 read "STEP 0" in 6 fixed decimals.)
    throw input_error("STEP " + number_text(step) + " makes " + number_text(intervals + 1.0) +
                      " values from " + number_text(axis.from) + " to " + number_text(axis.to) +
                      "; at most " + std::to_string(max_points) + " are allowed");
  }
  const auto n = static_cast<std::size_t>(intervals);
  std::vector<double> values(n + 1);
  for (std::size_t i = 0; i <= n; ++i)
    values[i] = axis.from + direction * static_cast<double>(i) * step;
  if (reaches_to)
    values[n] = axis.to;
  return values;
}

std::vector<std::vector<double>> grid_points(const std::vector<std::vector<double>>& axes,
                                             std::size_t max_points) {
  std::size_t total = 1;
  for (const auto& a : axes) {
    if (a.empty())
      throw input_error("an axis of the grid has no values");
    if (total > max_points / a.size()) {
      throw input_error("the grid has more than " + std::to_string(max_points) +
                        " points; use larger steps");
    }
    total *= a.size();
  }
  if (axes.empty())
    return {};
  std::vector<std::vector<double>> points(total, std::vector<double>(axes.size()));
  for (std::size_t k = 0; k < total; ++k) {
    std::size_t rest = k;
    for (std::size_t d = axes.size(); d-- > 0;) {
      points[k][d] = axes[d][rest % axes[d].size()];
      rest /= axes[d].size();
    }
  }
  return points;
}

}  // namespace reentry::analysis
