#include "app/report_support.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <map>
#include <optional>

#include "app/python_plotting.hpp"
#include "core/scenario/keys.hpp"
#include "core/units.hpp"
#include "io/output_file.hpp"
#include "io/trajectory_output.hpp"
#include "io/utc_time.hpp"

namespace reentry::app {

const char* git_revision();  // generated at build time (cmake/git_revision.cmake)

namespace {

using nlohmann::json;

bool shell_safe(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         std::string_view("_-./=:,+@%").find(c) != std::string_view::npos;
}

// The text of a key that is not a number, where the scenario has one; nothing where it does not
// apply (an orbit's frame without an orbit). `item`: the canopy.
std::optional<std::string> key_text(const scenario& s, std::string_view path, std::size_t item) {
  const auto yes_no = [](bool b) { return std::string(b ? "true" : "false"); };
  const bool placed = s.orbit && s.orbit->placed();
  if (path == "name")
    return s.name.empty() ? std::nullopt : std::optional(s.name);
  if (path == "planet.constants")
    return io::planet_label(s.planet.constants);
  if (path == "planet.gravity")
    return to_string(s.planet.gravity);
  if (path == "planet.rotation")
    return yes_no(s.planet.rotation);
  if (path == "planet.shape")
    return to_string(s.planet.shape);
  if (path == "planet.altitude_kind")
    return to_string(s.planet.altitude);
  if (path == "orbit.epoch" && s.orbit && s.orbit->epoch_unix_s)
    return io::format_utc(*s.orbit->epoch_unix_s);
  if (path == "orbit.frame" && placed)
    return to_string(s.orbit->frame);
  if (path == "orbit.tle_file" && s.orbit && !s.orbit->tle_file.empty())
    return s.orbit->tle_file;
  if (path == "orbit.tle" && s.orbit && s.orbit->tle) {
    const sgp4_elements& e = *s.orbit->tle;
    return fmt::format(
        "satellite {}, epoch {}, inclination {:g} deg, eccentricity {:g}, mean motion {:g} "
        "rev/day",
        e.satellite_number, io::format_utc(e.epoch_unix_s), e.inclination_rad / units::deg,
        e.eccentricity, e.mean_motion_rad_s * 86400.0 / (2.0 * 3.14159265358979323846));
  }
  if (path == "burn.at" && placed && s.burn)
    return to_string(s.burn->when);
  if (path == "entry.frame")
    return to_string(s.entry.frame);
  if (path == "entry.time" && s.entry.epoch_unix_s)
    return io::format_utc(*s.entry.epoch_unix_s);
  if (path == "aerodynamics.table" && s.aero.table)
    return s.aero.table_file;
  if (path == "aerodynamics.key" && s.aero.table)
    return to_string(s.aero.table->key);
  if (path == "aerodynamics.interpolation" && s.aero.table)
    return to_string(s.aero.table->interpolation);
  if (path == "atmosphere.model")
    return to_string(s.atmosphere.model);
  if (path == "atmosphere.file" && s.atmosphere.model == atmosphere_kind::table)
    return s.atmosphere.table_file;
  if (path == "atmosphere.density_factor" && s.atmosphere.density_factor)
    return fmt::format("a profile of {} points", s.atmosphere.density_factor->altitude_m.size());
  if (path == "integrator.method")
    return to_string(s.integrator.method);
  if (path == "events.coast")
    return yes_no(s.events.coast);
  if (path == "events.mach" && !s.events.mach_thresholds.empty()) {
    std::string out;
    for (const double m : s.events.mach_thresholds)
      out += (out.empty() ? "" : ", ") + fmt::format("{:g}", m);
    return out;
  }
  if (path == "parachute.*.name")
    return s.parachutes.at(item).name;
  if (path == "parachute.*.release_at_next")
    return yes_no(s.parachutes.at(item).release_at_next);
  if (path == "guidance.mode")
    return to_string(s.guidance.mode);
  if (path == "guidance.predictor.atmosphere" && s.guidance.mode != guidance_mode::none &&
      s.guidance.predictor.atmosphere)
    return to_string(*s.guidance.predictor.atmosphere);
  return std::nullopt;
}

// Whether a key says anything about this scenario: the guidance's settings only for a guided run,
// the Taylor method's interval only for it.
bool applies(const scenario& s, const keys::key_row& row) {
  const std::string_view table = row.table();
  if ((table == "guidance" || table == "guidance.predictor") && row.path != "guidance.mode")
    return s.guidance.mode != guidance_mode::none;
  if (row.path == "integrator.interval")
    return s.integrator.method == integration_method::taylor_density;
  // From a placed orbit the entry state is where the run crosses [entry]'s altitude: the entry
  // point's angles, speed and frame are not inputs (a speed there would be a derived default,
  // not the one flown).
  if (s.orbit && s.orbit->placed()) {
    for (const std::string_view key :
         {"entry.flight_path_angle", "entry.heading", "entry.latitude", "entry.geodetic_latitude",
          "entry.longitude", "entry.velocity", "entry.frame"}) {
      if (row.path == key)
        return false;
    }
  }
  return true;
}

// A numeric key's value as the report shows it: angles in degrees, load limits in g, the rest
// in SI.
json number_row(const keys::key_row& row, const std::string& path, double si) {
  std::string unit = si_unit(row.dim);
  double value = si;
  if (row.kind == keys::key_kind::load_limit) {
    unit = "g";
  } else if (unit.starts_with("rad")) {
    value = si / units::deg;
    unit = "deg" + unit.substr(3);
  }
  json out = {{"key", path}, {"value", value}, {"unit", unit}};
  if (row.kind == keys::key_kind::integer)
    out["integer"] = true;  // a count: printed whole
  return out;
}

}  // namespace

std::string shell_quoted(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) {
    if (!out.empty())
      out += ' ';
    bool safe = !w.empty();
    for (const char c : w)
      safe = safe && shell_safe(c);
    if (safe) {
      out += w;
      continue;
    }
    out += '\'';
    for (const char c : w)
      out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    out += '\'';
  }
  return out;
}

json report_inputs_json(const scenario& s) {
  std::map<std::string, json, std::less<>> by_table;
  std::vector<std::string> order;
  const auto add = [&](std::string_view table, json row) {
    const std::string name(table.empty() ? "scenario" : table);
    auto [it, fresh] = by_table.try_emplace(name, json::array());
    if (fresh)
      order.push_back(name);
    it->second.push_back(std::move(row));
  };
  // A canopy's keys together, canopy by canopy (the registry lists them key by key).
  std::vector<json> canopies(s.parachutes.size(), json::array());
  for (const keys::key_row& row : keys::all_keys()) {
    if (!applies(s, row))
      continue;
    const std::size_t items = row.per_canopy() ? s.parachutes.size() : 1;
    for (std::size_t item = 0; item < items; ++item) {
      const std::string path =
          row.per_canopy() ? keys::canopy_path(s, item, row.name()) : std::string(row.path);
      json entry;
      if (row.numeric()) {
        const std::optional<double> v = row.get ? row.get(s, item) : std::nullopt;
        if (v && std::isfinite(*v))
          entry = number_row(row, path, *v);
      } else if (const auto text = key_text(s, row.path, item)) {
        entry = {{"key", path}, {"text", *text}};
      }
      if (entry.is_null())
        continue;
      if (row.per_canopy())
        canopies[item].push_back(std::move(entry));
      else
        add(row.table(), std::move(entry));
    }
    if (row.path == "vehicle.ballistic_coefficient" && !s.aero.table &&
        !s.vehicle.ballistic_coefficient_kg_m2 && s.aero.constant.drag_coefficient > 0.0 &&
        s.vehicle.reference_area_m2 > 0.0) {
      add("vehicle",
          {{"key", "vehicle.ballistic_coefficient"},
           {"value", s.vehicle.mass_kg / (s.aero.constant.drag_coefficient * s.aero.drag_scale *
                                          s.vehicle.reference_area_m2)},
           {"unit", "kg/m2"},
           {"derived", "m / (CD A)"}});
    }
  }
  for (json& rows : canopies) {
    for (json& row : rows)
      add("parachute", std::move(row));
  }
  json out = json::array();
  for (const std::string& table : order)
    out.push_back({{"table", table}, {"rows", by_table[table]}});
  return out;
}

json report_metadata(const std::vector<std::string>& argv, const scenario& s,
                     const std::string& scenario_file, std::string_view units) {
  const auto now = std::chrono::system_clock::now();
  const double unix_s = std::floor(std::chrono::duration<double>(now.time_since_epoch()).count());
  std::string date = io::format_utc(unix_s);  // "...T17:20:05.000Z"
  if (const auto dot = date.find('.'); dot != std::string::npos)
    date = date.substr(0, dot) + "Z";
  return {{"program", "reentry"},
          {"version", REENTRY_VERSION},
          {"git_revision", git_revision()},
          {"command", shell_quoted(argv)},
          {"date_utc", date},
          {"units", std::string(units)},
          {"scenario_file", scenario_file},
          {"scenario", s.name},
          {"inputs", report_inputs_json(s)}};
}

int draw_report_page(std::string_view page, const nlohmann::json& result, const json& meta,
                     const std::string& out, const std::vector<std::string>& inputs) {
  const temporary_directory dir;
  const std::string result_file = dir.path() + "/result.json";
  const std::string meta_file = dir.path() + "/meta.json";
  io::write_file_atomically(result_file, result.dump(2));
  io::write_file_atomically(meta_file, meta.dump(2));
  std::vector<std::string> args{std::string(page)};
  args.insert(args.end(), inputs.begin(), inputs.end());
  args.insert(args.end(), {"--summary", result_file, "--meta", meta_file, "-o", out});
  return run_reentry_plot(args);
}

}  // namespace reentry::app
