#pragma once
// What `reentry sweep` and the Python module's reentry.sweep share (docs/design-tools.md): the
// --vary and --set texts checked into a request, the grid of its points, and the points run on
// threads with each row stored at its index. One code path, so the rows and the messages are
// the same from the command line and from Python.
#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "core/analysis/sweep_grid.hpp"
#include "io/design_inputs.hpp"
#include "io/scenario_file.hpp"
#include "io/sweep_output.hpp"

namespace reentry::io {

struct sweep_request {
  std::vector<varied_key> keys;
  std::vector<analysis::sweep_axis> axes;   // one per key, in the key's unit
  std::vector<override_setting> overrides;  // the --set shared by every point
};

// From the texts of `--vary KEY=FROM:TO:STEP` (one or two) and `--set key=value`. Throws
// input_error with the command's messages: not one or two --vary, a malformed --vary, a key
// varied twice, a key both set and varied.
sweep_request parse_sweep_request(const std::vector<std::string>& vary,
                                  const std::vector<std::string>& set);

// The points of the request's grid, each tidied as it is run (tidy_values). Throws input_error
// for a grid that is too large.
std::vector<std::vector<double>> sweep_points(const sweep_request& request);

struct sweep_run_options {
  std::size_t threads = 0;                  // 0: one per hardware thread
  const std::atomic<bool>* stop = nullptr;  // when it turns true no new point starts
  std::function<void(std::size_t done, std::size_t n)> progress;  // as parallel_options
};

struct sweep_run {
  std::vector<sweep_row> rows;  // in grid order; a point not run has finished == false
  std::size_t finished = 0;
};

// Every point run (run_sweep_point) in parallel.
sweep_run run_sweep(const scenario_source& source, const sweep_request& request,
                    const std::vector<std::vector<double>>& points,
                    const sweep_run_options& options);

}  // namespace reentry::io
