#pragma once
// Inputs of the design tools (issue 5; docs/design-tools.md): the scenario keys a sweep or a
// corridor varies, their ranges as users write them ("entry.flight_path_angle=-1deg:-10deg:
// 0.25deg"), the corridor's limits ("4g", "500 kW/m2"), and the scenario file read once and
// rebuilt with a varied value for each point. A point is just a set of overrides, so its units
// and its validation are those of `--set` (io/scenario_file.hpp).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/analysis/sweep_grid.hpp"
#include "core/entry/scenario.hpp"
#include "io/quantity.hpp"
#include "io/scenario_file.hpp"

namespace reentry::io {

// A numeric scenario key and the unit its values are written in (the unit of FROM as the user
// wrote it; empty for a dimensionless key).
struct varied_key {
  std::string key;       // "entry.flight_path_angle"
  dimension dim;         // what the key takes
  std::string unit;      // "deg"
  double unit_si = 1.0;  // the SI value of one `unit`
  std::string column;    // the output column: "entry.flight_path_angle_deg"

  // The override that sets the key to `value` (in `unit`), written so that it reads back as
  // exactly `value`: --set entry.flight_path_angle="-1.25 deg".
  [[nodiscard]] override_setting set_to(double value) const;
};

// The dimension a numeric scenario key takes. Throws input_error starting with `what` for a key
// that is not one (unknown, or not a number: "atmosphere.model"), listing the numeric keys and a
// likely spelling.
dimension numeric_key_dimension(std::string_view key, std::string_view what);

// The numeric keys a sweep or a corridor can vary, in schema order.
std::vector<std::string> numeric_keys();

// "deg" -> "deg", "ft/s" -> "ft_s", "m^3/s^2" -> "m3_s2": a unit for a column name.
std::string unit_for_column(std::string_view unit);

// The number in text without its unit, and the unit (trimmed; empty when none), for text that
// parse_quantity accepts: "-1.5deg" -> {-1.5, "deg"}.
struct number_and_unit {
  double number;
  std::string unit;
};
number_and_unit split_number_and_unit(std::string_view text);

// Shortest text that reads back as exactly v ("-1.25", "1e-07").
std::string exact_number(double v);

// One `--vary KEY=FROM:TO:STEP` of a sweep; the axis in the unit of FROM.
struct sweep_vary {
  varied_key key;
  analysis::sweep_axis axis;
  std::string text;  // as given, for messages
};
// Throws input_error naming the option and the text: no '=', not three values, an unknown or
// non-numeric key, a value without a unit or of the wrong dimension, a zero step.
sweep_vary parse_sweep_vary(std::string_view text);

// A key and a range FROM:TO of it (the corridor's --vary and --within); the range in the unit of
// FROM. Throws input_error naming `option` and the text.
struct key_range {
  varied_key key;
  double from = 0.0;
  double to = 0.0;
};
key_range parse_key_range(std::string_view key, std::string_view range_text,
                          std::string_view option);

// A value of the key in its unit: a bare number is taken in the key's unit, a number with a unit
// is converted to it ("--tolerance 0.001" or "--tolerance 0.001deg").
double parse_in_key_unit(const varied_key& key, std::string_view text, std::string_view option);

// A load limit in g: "4g", "4 g" or "4". Throws input_error naming the option for anything else
// or a value that is not positive.
double parse_load_limit_g(std::string_view text, std::string_view option);

// A positive quantity of the expected dimension ("500 kW/m2", "100 MJ/m2"), SI.
double parse_positive(std::string_view text, dimension expected, std::string_view option);

// The scenario file, read once, and the --set overrides every point shares. Building a point's
// scenario parses the same text with the point's overrides after the shared ones, exactly as
// `reentry run FILE --set ... --set KEY=VALUE` would. Safe to use from several threads.
class scenario_source {
 public:
  // Reads the file and builds the scenario with the shared overrides (so a bad file or --set is
  // reported before any point runs). Throws input_error.
  scenario_source(std::string path, std::vector<override_setting> overrides);

  // The same from scenario TOML text (the Python module's Scenario.from_toml): `file_name`
  // names it in messages, relative paths in it are taken from `base_directory`.
  static scenario_source from_text(std::string text, std::string file_name,
                                   std::string base_directory,
                                   std::vector<override_setting> overrides);

  [[nodiscard]] const scenario& base() const { return m_base; }
  [[nodiscard]] const std::vector<override_setting>& overrides() const { return m_overrides; }

  // The scenario with `extra` overrides applied after the shared ones. Throws input_error.
  [[nodiscard]] scenario build(const std::vector<override_setting>& extra) const;

 private:
  scenario_source() = default;

  std::string m_path;
  std::string m_text;
  std::string m_base_directory;
  std::vector<override_setting> m_overrides;
  scenario m_base;
};

}  // namespace reentry::io
