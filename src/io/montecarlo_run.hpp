#pragma once
// What `reentry montecarlo` and the Python module's reentry.montecarlo share (docs/montecarlo.md):
// the plan (the scenario with its --set overrides and its [dispersions]) and the limits as typed.
// The samples themselves are analysis::run_sample, run through io::run_ordered by both.
#include <string>
#include <string_view>
#include <vector>

#include "core/analysis/dispersion.hpp"
#include "core/analysis/montecarlo_summary.hpp"
#include "io/scenario_file.hpp"

namespace reentry::io {

// The scenario file at `path` with `overrides` and its [dispersions]. Throws input_error.
analysis::dispersion_plan read_montecarlo_plan(const std::string& path,
                                               const std::vector<override_setting>& overrides);

// The same from scenario TOML text (`file_name` names it in messages; relative paths in it are
// taken from `base_directory`).
analysis::dispersion_plan parse_montecarlo_plan(const std::string& text,
                                                const std::string& file_name,
                                                const std::vector<override_setting>& overrides,
                                                const std::string& base_directory);

// --max-load, --max-heat-flux, --max-heat-load as typed (empty: not given). A load limit is "4g",
// "4 g", "4" (multiples of g0) or an acceleration ("39.2 m/s2"). Throws input_error naming the
// option.
analysis::limits parse_montecarlo_limits(std::string_view max_load, std::string_view max_heat_flux,
                                         std::string_view max_heat_load);

}  // namespace reentry::io
