#include "io/atmosphere_table_csv.hpp"

#include <fmt/format.h>

#include <string>
#include <utility>
#include <vector>

#include "core/atmosphere/table_atmosphere.hpp"
#include "core/error.hpp"
#include "core/number_text.hpp"
#include "core/units.hpp"
#include "io/csv_table.hpp"
#include "io/diagnostics.hpp"
#include "io/input_file.hpp"

namespace reentry::io {
namespace {

enum slot : int { altitude, density, temperature, slot_count };

// The accepted header names and their conversions (core/units.hpp: exact definitions).
constexpr csv::column_spec known_columns[] = {
    {"altitude_m", altitude, units::m},
    {"altitude_km", altitude, units::km},
    {"altitude_ft", altitude, units::ft},
    {"density_kg_m3", density, 1.0},
    {"density_slug_ft3", density, units::slug_per_ft3},
    {"temperature_k", temperature, units::kelvin},
    {"temperature_degr", temperature, units::rankine},
};

const csv::header_rules& rules() {
  static const csv::header_rules r{
      .columns = known_columns,
      .slot_count = slot_count,
      .accepted =
          "altitude_m, altitude_km or altitude_ft; density_kg_m3 or density_slug_ft3; "
          "optionally temperature_k or temperature_degR",
      .slot_names = {"altitude", "density", "temperature"},
      .check = nullptr};
  return r;
}

}  // namespace

table_atmosphere parse_atmosphere_table_csv(std::string_view text, const std::string& file_name) {
  std::vector<double> altitude_m, density_kg_m3, temperature_k;
  std::string previous_altitude_text;
  std::size_t previous_line = 0;
  const csv::header_column *h = nullptr, *rho = nullptr, *temp = nullptr;
  const csv::table_header head = csv::read_table(
      text, file_name, rules(),
      "a header line such as altitude_m,density_kg_m3 and at least 2 data rows",
      [&](const csv::table_header& header) {
        const source_location where{.file = file_name, .line = header.line, .key = ""};
        if (!header.at(altitude)) {
          throw located_error(where,
                              "no altitude column; add one of altitude_m, altitude_km, "
                              "altitude_ft");
        }
        if (!header.at(density)) {
          throw located_error(where,
                              "no density column; add one of density_kg_m3, density_slug_ft3");
        }
        // (The header lives in read_table until it returns: the rows below read through these.)
        h = header.at(altitude);
        rho = header.at(density);
        temp = header.at(temperature);
      },
      [&](const csv::data_row& row) {
        const double h_m = row.si(*h);
        if (!altitude_m.empty() && !(h_m > altitude_m.back())) {
          throw located_error(row.where(*h),
                              fmt::format("{} is not above the previous row's {} (line {}); "
                                          "altitudes must be strictly increasing",
                                          row.text(*h), previous_altitude_text, previous_line));
        }
        const double density_value = row.value(*rho);
        if (density_value <= 0.0) {
          throw located_error(row.where(*rho),
                              fmt::format("{} must be greater than 0", row.text(*rho)));
        }
        if (density_value * rho->spec->to_si > table_atmosphere::max_density_kg_m3) {
          throw located_error(
              row.where(*rho),
              fmt::format("{} is over {} kg/m3 (the density of water); expected an atmosphere's",
                          row.text(*rho), number_text(table_atmosphere::max_density_kg_m3)));
        }
        if (temp) {
          const double temperature_value = row.value(*temp);
          if (temperature_value <= 0.0) {
            throw located_error(row.where(*temp),
                                fmt::format("{} must be greater than 0 (an absolute temperature)",
                                            row.text(*temp)));
          }
          if (temperature_value * temp->spec->to_si > table_atmosphere::max_temperature_k) {
            throw located_error(
                row.where(*temp),
                fmt::format("{} is over {} K (ten times the hottest thermosphere); expected an "
                            "atmosphere's temperature",
                            row.text(*temp), number_text(table_atmosphere::max_temperature_k)));
          }
          temperature_k.push_back(temperature_value * temp->spec->to_si);
        }
        altitude_m.push_back(h_m);
        density_kg_m3.push_back(density_value * rho->spec->to_si);
        previous_altitude_text = std::string(row.text(*h));
        previous_line = row.line();
      });
  if (altitude_m.empty())
    throw located_error({.file = file_name, .line = head.line, .key = ""},
                        "no data rows after the header; a table needs at least 2");
  if (altitude_m.size() == 1)
    throw located_error({.file = file_name, .line = previous_line, .key = ""},
                        "only one data row; a table needs at least 2 to interpolate between");

  // Everything the core checks has been checked above with line numbers; this is a backstop
  // (e.g. two altitudes that differ in the file but round to the same metres).
  try {
    return table_atmosphere(std::move(altitude_m), std::move(density_kg_m3),
                            std::move(temperature_k));
  } catch (const input_error& e) {
    throw located_error({.file = file_name, .line = {}, .key = ""}, e.what());
  }
}

table_atmosphere read_atmosphere_table_csv(const std::string& path) {
  return parse_atmosphere_table_csv(read_input_file(path, "atmosphere table file", max_table_bytes),
                                    path);
}

}  // namespace reentry::io
