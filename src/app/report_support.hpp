#pragma once
// What a report (`reentry report`, `reentry montecarlo --report`) says that the run's outputs do
// not: which program made it and from which revision, when, by which command, in which units,
// and the scenario's inputs as they were resolved (every key with its value and unit, the
// defaults included). reentry_plot renders it (python/reentry_plot, docs/report.md); it never
// reads the TOML itself.
#include <nlohmann/json.hpp>

#include <string>
#include <string_view>
#include <vector>

#include "core/scenario/scenario.hpp"

namespace reentry::app {

// The words of a command line as a POSIX shell reads them back: a word of letters, digits and
// `_-./=:,+@%` as it is, any other in single quotes ('it'\''s'); "" as ''.
std::string shell_quoted(const std::vector<std::string>& words);

// {"program": "reentry", "version", "git_revision", "command", "date_utc" (ISO 8601, seconds),
// "units": "si"|"english", "scenario_file", "inputs": report_inputs_json(s)}.
nlohmann::json report_metadata(const std::vector<std::string>& argv, const scenario& s,
                               const std::string& scenario_file, std::string_view units);

// The scenario as resolved, by table in the registry's order (core/scenario/keys.hpp):
// [{"table": "vehicle", "rows": [{"key": "vehicle.mass", "value": 1000, "unit": "kg"}, ...]},
// ...]. Numbers are in SI with their unit, angles in degrees ("deg", "deg/s"), load limits in g;
// a choice, flag, name or file is {"key", "text"}. A key the scenario has no value for (an orbit's
// apogee without an orbit) is left out. The derived "vehicle.ballistic_coefficient" (m / (CD A))
// is added where the drag coefficient is a constant.
nlohmann::json report_inputs_json(const scenario& s);

// Has reentry_plot draw the page `page` ("montecarlo-report", "sweep-report", "corridor-report")
// to `out` from a result's JSON (its --json object) and the report's metadata, both handed over
// in a temporary folder, with `inputs` (e.g. {"--csv", FILE}) before them. reentry_plot's exit
// status.
int draw_report_page(std::string_view page, const nlohmann::json& result,
                     const nlohmann::json& meta, const std::string& out,
                     const std::vector<std::string>& inputs = {});

}  // namespace reentry::app
