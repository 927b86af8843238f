#include "io/aero_table_csv.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/units.hpp"
#include "io/csv_table.hpp"
#include "io/diagnostics.hpp"
#include "io/input_file.hpp"

namespace reentry::io {
namespace {

// The slots a column fills. The lift is given either as cl or as lift_to_drag (then cl = L/D *
// cd): both fill the lift slot, told apart by their tag.
enum slot : int { key_slot, lift, drag, bank, slot_count };
constexpr int lift_as_coefficient = 0, lift_as_ratio = 1;

// The accepted header names and their conversions (core/units.hpp: exact definitions); a key
// column's tag is the aero_key it is.
constexpr csv::column_spec known_columns[] = {
    {"altitude_m", key_slot, units::m, static_cast<int>(aero_key::altitude)},
    {"altitude_km", key_slot, units::km, static_cast<int>(aero_key::altitude)},
    {"altitude_ft", key_slot, units::ft, static_cast<int>(aero_key::altitude)},
    {"mach", key_slot, 1.0, static_cast<int>(aero_key::mach)},
    {"time_s", key_slot, units::s, static_cast<int>(aero_key::time)},
    {"cl", lift, 1.0, lift_as_coefficient},
    {"lift_coefficient", lift, 1.0, lift_as_coefficient},
    {"lift_to_drag", lift, 1.0, lift_as_ratio},
    {"cd", drag, 1.0},
    {"drag_coefficient", drag, 1.0},
    {"bank_deg", bank, units::deg},
    {"bank_rad", bank, units::rad},
};

// The key columns a table keyed by `key` accepts, for messages.
constexpr std::string_view key_columns(aero_key key) {
  switch (key) {
    case aero_key::altitude:
      return "altitude_m, altitude_km or altitude_ft";
    case aero_key::mach:
      return "mach";
    case aero_key::time:
      return "time_s";
  }
  return "";
}

csv::header_rules rules_for(aero_key key) {
  return {.columns = known_columns,
          .slot_count = slot_count,
          .accepted =
              fmt::format("{}; cl (or lift_coefficient) or lift_to_drag; cd (or drag_coefficient); "
                          "optionally bank_deg or bank_rad",
                          key_columns(key)),
          .slot_names = {"key", "lift", "drag", "bank"},
          .check = [key](const csv::header_column& c, const csv::header_column* taken,
                         const source_location& where) {
            const auto column_key = static_cast<aero_key>(c.spec->tag);
            if (c.spec->slot == key_slot && column_key != key) {
              throw located_error(
                  where,
                  fmt::format("\"{}\" keys a table by {}, but the scenario declares this "
                              "table keyed by {}; expected {}",
                              c.name, to_string(column_key), to_string(key), key_columns(key)));
            }
            if (c.spec->slot == lift && taken && taken->spec->tag != c.spec->tag) {
              throw located_error(
                  where, fmt::format("the lift is given twice, as \"{}\" (column {}) and as "
                                     "\"{}\"; give cl, or lift_to_drag with cd",
                                     taken->name, taken->index + 1, c.name));
            }
          }};
}

// The direction the keys run, set by the first two rows.
enum class direction { unknown, increasing, decreasing };

}  // namespace

aero_table parse_aero_table_csv(std::string_view text, const std::string& file_name, aero_key key,
                                aero_interpolation interpolation) {
  aero_table out{.key = key,
                 .interpolation = interpolation,
                 .key_values = {},
                 .lift_coefficient = {},
                 .drag_coefficient = {},
                 .bank_rad = {}};
  direction runs = direction::unknown;
  std::string previous_key_text;
  std::size_t previous_line = 0;
  std::size_t first_line = 0;
  const csv::header_column *key_column = nullptr, *lift_column = nullptr, *drag_column = nullptr,
                           *bank_column = nullptr;
  const csv::table_header head = csv::read_table(
      text, file_name, rules_for(key),
      "a header line such as altitude_ft,cl,cd and at least 1 data row",
      [&](const csv::table_header& h) {
        const source_location where{.file = file_name, .line = h.line, .key = ""};
        if (!h.at(key_slot)) {
          throw located_error(
              where,
              fmt::format("no {} column; add {} (the scenario declares this table keyed by "
                          "{})",
                          to_string(key),
                          key == aero_key::altitude ? "one of altitude_m, altitude_km, altitude_ft"
                                                    : key_columns(key),
                          to_string(key)));
        }
        if (!h.at(lift))
          throw located_error(where,
                              "no lift column; add cl (or lift_coefficient), or lift_to_drag");
        if (!h.at(drag))
          throw located_error(where, "no drag column; add cd (or drag_coefficient)");
        // (The header lives in read_table until it returns: the rows below read through these.)
        key_column = h.at(key_slot);
        lift_column = h.at(lift);
        drag_column = h.at(drag);
        bank_column = h.at(bank);
      },
      [&](const csv::data_row& row) {
        // Keys strictly monotonic, either way: LTD.DAT (thesis Figure 14) runs down in altitude,
        // a Mach or time table more naturally up. The first two rows set the direction.
        const double key_si = row.si(*key_column);
        const std::string_view key_text = row.text(*key_column);
        const source_location key_where = row.where(*key_column);
        if (!out.key_values.empty()) {
          const double previous = out.key_values.back();
          if (runs == direction::unknown) {
            if (key_si == previous) {
              throw located_error(key_where,
                                  fmt::format("{} equals the previous row's {} (line {}); keys "
                                              "must be strictly increasing or strictly decreasing",
                                              key_text, previous_key_text, previous_line));
            }
            runs = key_si > previous ? direction::increasing : direction::decreasing;
          } else if (runs == direction::increasing && !(key_si > previous)) {
            throw located_error(
                key_where, fmt::format("{} is not above the previous row's {} (line {}); the rows "
                                       "run upward from line {}, so keys must keep increasing",
                                       key_text, previous_key_text, previous_line, first_line));
          } else if (runs == direction::decreasing && !(key_si < previous)) {
            throw located_error(
                key_where, fmt::format("{} is not below the previous row's {} (line {}); the rows "
                                       "run downward from line {}, so keys must keep decreasing",
                                       key_text, previous_key_text, previous_line, first_line));
          }
        }
        const double cd = row.value(*drag_column);
        if (cd < 0.0) {
          throw located_error(row.where(*drag_column),
                              fmt::format("{} is negative; expected a drag coefficient >= 0",
                                          row.text(*drag_column)));
        }
        const double lift_value = row.value(*lift_column);
        double cl = lift_value;
        if (lift_column->spec->tag == lift_as_ratio) {
          cl = lift_value * cd;
          if (!std::isfinite(cl)) {
            throw located_error(row.where(*lift_column),
                                fmt::format("{} times cd {} overflows a double",
                                            row.text(*lift_column), row.text(*drag_column)));
          }
        }
        out.key_values.push_back(key_si);
        out.lift_coefficient.push_back(cl);
        out.drag_coefficient.push_back(cd);
        const double bank = bank_column ? row.si(*bank_column) : 0.0;
        // The constant aerodynamics.bank_angle's range (scenario/keys.cpp, angle_within(180)):
        // beyond a half turn a bank is the same roll named another way, or a typo.
        if (std::abs(bank) > std::numbers::pi * (1.0 + 1e-12)) {
          throw located_error(row.where(*bank_column),
                              fmt::format("{} is beyond a half turn; expected a bank angle from "
                                          "-180 to 180 deg (0: lift up)",
                                          row.text(*bank_column)));
        }
        out.bank_rad.push_back(bank);
        if (first_line == 0)
          first_line = row.line();
        previous_key_text = std::string(key_text);
        previous_line = row.line();
      });
  if (out.key_values.empty())
    throw located_error({.file = file_name, .line = head.line, .key = ""},
                        "no data rows after the header; a table needs at least 1");

  // aero_table holds its rows by increasing key.
  if (runs == direction::decreasing) {
    std::reverse(out.key_values.begin(), out.key_values.end());
    std::reverse(out.lift_coefficient.begin(), out.lift_coefficient.end());
    std::reverse(out.drag_coefficient.begin(), out.drag_coefficient.end());
    std::reverse(out.bank_rad.begin(), out.bank_rad.end());
  }

  // Everything the core checks has been checked above with line numbers; this is a backstop
  // (e.g. two keys that differ in the file but round to the same SI value).
  try {
    (void)aero_model::from_table(out);
  } catch (const input_error& e) {
    throw located_error({.file = file_name, .line = {}, .key = ""}, e.what());
  }
  return out;
}

aero_table read_aero_table_csv(const std::string& path, aero_key key,
                               aero_interpolation interpolation) {
  return parse_aero_table_csv(read_input_file(path, "aero table file", max_table_bytes), path, key,
                              interpolation);
}

}  // namespace reentry::io
