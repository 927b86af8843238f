#include "io/design_inputs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <utility>

#include "core/error.hpp"
#include "core/units.hpp"

namespace reentry::io {
namespace {

struct numeric_key {
  std::string_view key;
  dimension dim;
};

// Every numeric key of the scenario schema (io/scenario_file.cpp, docs/scenario.md) with the
// dimension its reader expects. Keys that are strings, booleans or arrays are not here.
const std::vector<numeric_key>& key_table() {
  namespace d = dimensions;
  static const std::vector<numeric_key> keys = {
      {"planet.radius", d::length},
      {"planet.gravitational_parameter", d::gravitational_parameter},
      {"planet.j2", d::dimensionless},
      {"planet.rotation_rate", d::angular_rate},
      {"planet.standard_gravity", d::acceleration},
      {"planet.flattening", d::dimensionless},
      {"orbit.apogee", d::length},
      {"orbit.perigee", d::length},
      {"entry.altitude", d::length},
      {"entry.radius", d::length},
      {"entry.geodetic_altitude", d::length},
      {"entry.flight_path_angle", d::angle},
      {"entry.velocity", d::velocity},
      {"entry.heading", d::angle},
      {"entry.latitude", d::angle},
      {"entry.geodetic_latitude", d::angle},
      {"entry.longitude", d::angle},
      {"vehicle.mass", d::mass},
      {"vehicle.reference_area", d::area},
      {"vehicle.nose_radius", d::length},
      {"vehicle.ballistic_coefficient", d::area_density},
      {"aerodynamics.lift_coefficient", d::dimensionless},
      {"aerodynamics.drag_coefficient", d::dimensionless},
      {"aerodynamics.lift_to_drag", d::dimensionless},
      {"aerodynamics.bank_angle", d::angle},
      {"atmosphere.surface_density", d::density},
      {"atmosphere.scale_height", d::length},
      {"integrator.relative_tolerance", d::dimensionless},
      {"integrator.absolute_tolerance", d::dimensionless},
      {"integrator.interval", d::length},
      {"stop.altitude", d::length},
      {"stop.time", d::time},
      {"events.interface_altitude", d::length},
      {"output.step", d::time},
      {"landing.elevation", d::length},
      {"landing.stopping_distance", d::length},
  };
  return keys;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())))
    s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
    s.remove_suffix(1);
  return s;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = text.find(separator, start);
    parts.push_back(text.substr(start, at == std::string_view::npos ? text.npos : at - start));
    if (at == std::string_view::npos)
      return parts;
    start = at + 1;
  }
}

// The key of `text` and its unit from the first value: a value of the key's dimension.
varied_key key_with_unit(std::string_view key, std::string_view first_value,
                         std::string_view what) {
  varied_key k;
  k.key = std::string(key);
  k.dim = numeric_key_dimension(key, what);
  parse_quantity(first_value, k.dim, what);  // a message naming the value when it is refused
  k.unit = split_number_and_unit(first_value).unit;
  k.unit_si = k.unit.empty() ? 1.0 : unit_factor(k.unit, k.dim, what);
  k.column = k.unit.empty() ? k.key : k.key + "_" + unit_for_column(k.unit);
  return k;
}

// A value of the key's dimension, in the key's unit.
double in_unit(const varied_key& k, std::string_view text, std::string_view what) {
  return parse_quantity(text, k.dim, what) / k.unit_si;
}

}  // namespace

override_setting varied_key::set_to(double value) const {
  if (unit.empty())
    return {.key = key, .value = exact_number(value)};
  return {.key = key, .value = fmt::format("\"{} {}\"", exact_number(value), unit)};
}

std::vector<std::string> numeric_keys() {
  std::vector<std::string> keys;
  for (const auto& k : key_table())
    keys.emplace_back(k.key);
  return keys;
}

dimension numeric_key_dimension(std::string_view key, std::string_view what) {
  for (const auto& k : key_table()) {
    if (k.key == key)
      return k.dim;
  }
  std::string message = fmt::format("{}: {} is not a numeric scenario key", what, key);
  const numeric_key* near = nullptr;
  std::size_t best = 0;
  for (const auto& k : key_table()) {
    const std::size_t d = edit_distance(key, k.key);
    if (d <= std::max<std::size_t>(2, k.key.size() / 5) && (!near || d < best)) {
      near = &k;
      best = d;
    }
  }
  if (near) {
    message += fmt::format("; did you mean {}?", near->key);
  } else {
    std::string all;
    for (const auto& k : key_table())
      all += (all.empty() ? "" : ", ") + std::string(k.key);
    message += fmt::format(" (table.key); the numeric keys are {}", all);
  }
  throw input_error(message);
}

std::string unit_for_column(std::string_view unit) {
  std::string out;
  for (char c : trim(unit)) {
    if (c == '^')
      continue;
    const bool separator =
        c == '/' || c == '*' || c == '.' || std::isspace(static_cast<unsigned char>(c));
    if (separator) {
      if (!out.empty() && out.back() != '_')
        out += '_';
    } else {
      out += c;
    }
  }
  while (!out.empty() && out.back() == '_')
    out.pop_back();
  return out;
}

number_and_unit split_number_and_unit(std::string_view text) {
  text = trim(text);
  std::size_t i = 0;
  const auto digit = [&](std::size_t at) {
    return at < text.size() && std::isdigit(static_cast<unsigned char>(text[at]));
  };
  if (i < text.size() && (text[i] == '+' || text[i] == '-'))
    ++i;
  while (digit(i))
    ++i;
  if (i < text.size() && text[i] == '.')
    ++i;
  while (digit(i))
    ++i;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    std::size_t j = i + 1;
    if (j < text.size() && (text[j] == '+' || text[j] == '-'))
      ++j;
    if (digit(j)) {
      i = j;
      while (digit(i))
        ++i;
    }
  }
  std::string number(text.substr(0, i));
  if (!number.empty() && number.front() == '+')
    number.erase(0, 1);
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(number, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != number.size() || number.empty())
    throw input_error(fmt::format("\"{}\" does not start with a number", text));
  return {value, std::string(trim(text.substr(i)))};
}

std::string exact_number(double v) {
  return fmt::format("{}", v);
}

sweep_vary parse_sweep_vary(std::string_view text) {
  const std::string option = fmt::format("--vary {}", text);
  constexpr std::string_view example = "e.g. --vary entry.flight_path_angle=-1deg:-10deg:0.25deg";
  const std::size_t equals = text.find('=');
  if (equals == std::string_view::npos) {
    throw input_error(fmt::format("{}: no '='; expected KEY=FROM:TO:STEP, {}", option, example));
  }
  const std::string_view key = trim(text.substr(0, equals));
  const std::vector<std::string_view> parts = split(text.substr(equals + 1), ':');
  if (parts.size() != 3) {
    throw input_error(fmt::format("{}: expected three values FROM:TO:STEP after '=', got {}; {}",
                                  option, parts.size(), example));
  }
  sweep_vary v;
  v.text = std::string(text);
  v.key = key_with_unit(key, parts[0], option + ": FROM");
  v.axis.from = split_number_and_unit(parts[0]).number;
  v.axis.to = in_unit(v.key, parts[1], option + ": TO");
  v.axis.step = in_unit(v.key, parts[2], option + ": STEP");
  try {
    (void)analysis::axis_values(v.axis);
  } catch (const input_error& e) {
    throw input_error(fmt::format("{}: {}", option, e.what()));
  }
  return v;
}

key_range parse_key_range(std::string_view key, std::string_view range_text,
                          std::string_view option) {
  const std::string what = fmt::format("{} {}", option, range_text);
  const std::vector<std::string_view> parts = split(range_text, ':');
  if (parts.size() != 2) {
    throw input_error(fmt::format("{}: expected two values FROM:TO, got {}; e.g. -0.5deg:-20deg",
                                  what, parts.size()));
  }
  key_range r;
  r.key = key_with_unit(key, parts[0], what + ": FROM");
  r.from = split_number_and_unit(parts[0]).number;
  r.to = in_unit(r.key, parts[1], what + ": TO");
  if (r.from == r.to)
    throw input_error(fmt::format("{}: FROM and TO are the same value", what));
  return r;
}

double parse_in_key_unit(const varied_key& key, std::string_view text, std::string_view option) {
  const std::string what = fmt::format("{} {}", option, text);
  const quantity q = parse_quantity(text);  // refuses what is not a number with a known unit
  if (q.dim == dimensions::dimensionless && split_number_and_unit(text).unit.empty())
    return q.value_si;  // a bare number: in the key's unit already
  return in_unit(key, text, what);
}

double parse_load_limit_g(std::string_view text, std::string_view option) {
  const std::string_view t = trim(text);
  const std::string what = fmt::format("{} {}", option, text);
  const auto g_multiple = [](std::string_view number,
                             const std::string& w) -> std::optional<double> {
    try {
      return parse_quantity(number, dimensions::dimensionless, w);
    } catch (const input_error&) {
      return std::nullopt;
    }
  };
  std::optional<double> g;
  if (!t.empty() && t.back() == 'g')  // "4g", "4 g"; "4 kg" falls through to the error
    g = g_multiple(trim(t.substr(0, t.size() - 1)), what);
  if (!g)
    g = g_multiple(t, what);
  if (!g) {
    try {
      g = parse_quantity(t, dimensions::acceleration, what) / units::standard_gravity;
    } catch (const input_error&) {
      throw input_error(
          fmt::format("{}: expected a load factor in g, e.g. 4g or \"4 g\", or an "
                      "acceleration, e.g. \"39.2 m/s2\" (the sensed load, as load_g)",
                      what));
    }
  }
  if (!(*g > 0.0))
    throw input_error(fmt::format("{}: the load limit must be greater than 0 g", what));
  return *g;
}

double parse_positive(std::string_view text, dimension expected, std::string_view option) {
  const std::string what = fmt::format("{} {}", option, text);
  const double v = parse_quantity(text, expected, what);
  if (!(v > 0.0))
    throw input_error(fmt::format("{}: the limit must be greater than 0", what));
  return v;
}

scenario_source::scenario_source(std::string path, std::vector<override_setting> overrides)
    : m_path(std::move(path)), m_overrides(std::move(overrides)) {
  namespace fs = std::filesystem;
  m_base = read_scenario(m_path, m_overrides);  // the file's own messages for a bad file
  std::ifstream in(m_path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad() || !in.is_open())
    throw input_error(fmt::format("{}: cannot read the scenario file", m_path));
  m_text = text.str();
  m_base_directory = fs::path(m_path).parent_path().string();
  if (m_base_directory.empty())
    m_base_directory = ".";
}

scenario_source scenario_source::from_text(std::string text, std::string file_name,
                                           std::string base_directory,
                                           std::vector<override_setting> overrides) {
  scenario_source s;
  s.m_path = std::move(file_name);
  s.m_text = std::move(text);
  s.m_base_directory = std::move(base_directory);
  s.m_overrides = std::move(overrides);
  s.m_base = parse_scenario(s.m_text, s.m_path, s.m_overrides, s.m_base_directory);
  return s;
}

scenario scenario_source::build(const std::vector<override_setting>& extra) const {
  std::vector<override_setting> all = m_overrides;
  all.insert(all.end(), extra.begin(), extra.end());
  return parse_scenario(m_text, m_path, all, m_base_directory);
}

}  // namespace reentry::io
