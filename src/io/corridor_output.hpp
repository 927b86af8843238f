#pragma once
// The entry corridor's outputs (issue 5, "The entry corridor"; docs/design-tools.md): JSON with
// the bounds in the key's unit and what binds each, and a short human-readable table.
#include <nlohmann/json.hpp>

#include <string>

#include "core/analysis/corridor.hpp"
#include "io/design_inputs.hpp"
#include "io/output_units.hpp"

namespace reentry::io {

// What the corridor search was asked, for the outputs.
struct corridor_request {
  varied_key key;
  analysis::corridor_options options;
  analysis::corridor_limits limits;
  bool max_load_from_scenario = false;  // the scenario's [requirements] max_load (no --max-load)
  std::string scenario_name;
};

// One evaluation as JSON: value (in the key's unit), verdict, excess, outcome, message, peaks
// (null for an invalid value, which was not flown).
nlohmann::json corridor_point_json(const analysis::corridor_point& p);

// {"key", "unit", "lower", "upper", "lower_reason", "upper_reason", "empty", "runs", ...}: the
// bounds in the key's unit (null when empty), each bound's bracket (the run just inside and just
// outside), the limits in SI, the search range, the scan and the closest approach of an empty
// corridor.
nlohmann::json corridor_json(const corridor_request& request,
                             const analysis::corridor_result& result);

// The short table `reentry corridor` prints: the bounds in the key's unit, the heat flux and heat
// load in kW/m2 and MJ/m2 or (english) BTU/(ft2 s) and BTU/ft2. (The JSON is SI whatever the
// units.)
std::string corridor_text(const corridor_request& request, const analysis::corridor_result& result,
                          const output_units& units = {});

}  // namespace reentry::io
