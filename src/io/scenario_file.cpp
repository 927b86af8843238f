#include "io/scenario_file.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/atmosphere/density_factor.hpp"
#include "core/entry/ellipsoid.hpp"
#include "core/entry/frames.hpp"
#include "core/error.hpp"
#include "core/orbit/deorbit.hpp"
#include "core/units.hpp"
#include "io/aero_table_csv.hpp"
#include "io/atmosphere_factory.hpp"
#include "io/design_inputs.hpp"
#include "io/diagnostics.hpp"
#include "io/dispersion_file.hpp"
#include "io/quantity.hpp"
#include "io/utc_time.hpp"

namespace reentry::io {
namespace {

// ---------------------------------------------------------------------------------------------
// The schema: which tables exist and which keys each takes. Types, units and ranges are checked
// where each key is read (read_* below); this list serves the unknown-key check, the --set check
// and the "did you mean" hints, so it must name every key the readers read.

struct table_schema {
  std::string_view name;
  std::vector<std::string_view> keys;
  bool open = false;   // any key is accepted (its contents are read by a later stage)
  bool array = false;  // an array of tables, [[name]], one table per item (or one [name])
};

const std::vector<table_schema>& schema() {
  static const std::vector<table_schema> tables = {
      {"planet",
       {"constants", "radius", "gravitational_parameter", "j2", "rotation_rate", "standard_gravity",
        "gravity", "rotation", "shape", "flattening", "altitude_kind"}},
      {"orbit", {"apogee", "perigee"}},
      {"entry",
       {"altitude", "radius", "geodetic_altitude", "flight_path_angle", "velocity", "heading",
        "latitude", "geodetic_latitude", "longitude", "frame", "time"}},
      {"vehicle", {"mass", "reference_area", "nose_radius", "ballistic_coefficient"}},
      {"aerodynamics",
       {"lift_coefficient", "drag_coefficient", "lift_to_drag", "bank_angle", "table", "key",
        "interpolation"}},
      {"atmosphere", {"model", "surface_density", "scale_height", "file", "density_factor"}},
      {"integrator",
       {"method", "relative_tolerance", "absolute_tolerance", "interval", "max_steps"}},
      {"stop", {"altitude", "time"}},
      {"events", {"interface_altitude", "coast", "mach"}},
      {"output", {"step"}},
      {"parachute",
       {"name", "drag_area", "drag_coefficient", "diameter", "deploy_mach",
        "deploy_dynamic_pressure", "deploy_altitude", "deploy_time", "inflation_time",
        "inflation_exponent", "release_at_next"},
       false,
       true},
      {"landing", {"elevation", "stopping_distance"}},
      {"requirements", {"max_load"}},
      // Monte Carlo dispersions: accepted and kept in the TOML, read by the montecarlo command.
      {"dispersions", {}, true},
  };
  return tables;
}

const std::vector<std::string_view>& top_level_keys() {
  static const std::vector<std::string_view> keys = {"name"};
  return keys;
}

const table_schema* find_table(std::string_view name) {
  for (const table_schema& t : schema()) {
    if (t.name == name)
      return &t;
  }
  return nullptr;
}

bool takes_key(const table_schema& t, std::string_view key) {
  return t.open || std::find(t.keys.begin(), t.keys.end(), key) != t.keys.end();
}

std::vector<std::string_view> table_names() {
  std::vector<std::string_view> names;
  for (const table_schema& t : schema())
    names.push_back(t.name);
  return names;
}

std::string join(const std::vector<std::string_view>& words, std::string_view before = "",
                 std::string_view after = "") {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0)
      out += ", ";
    out += fmt::format("{}{}{}", before, words[i], after);
  }
  return out;
}

// The tables (other than `except`) that take `key`, as "[entry] or [stop]".
std::string tables_taking(std::string_view key, std::string_view except) {
  std::vector<std::string_view> found;
  for (const table_schema& t : schema()) {
    if (!t.open && t.name != except && takes_key(t, key))
      found.push_back(t.name);
  }
  std::string out;
  for (std::size_t i = 0; i < found.size(); ++i) {
    if (i > 0)
      out += " or ";
    out += fmt::format("[{}]", found[i]);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// "Did you mean": optimal-string-alignment distance (a transposition counts as one edit, so
// "vehicel" is one edit from "vehicle"), ignoring case.

std::size_t edit_distance(std::string_view a, std::string_view b) {
  const auto lower = [](char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  };
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i)
    d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j)
    d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

// The candidate nearest to `word`, when it is near enough to be a likely typo: two edits, or a
// quarter of the candidate's length for long names ("gravitational_paramter").
std::optional<std::string_view> closest(std::string_view word,
                                        const std::vector<std::string_view>& candidates) {
  std::optional<std::string_view> best;
  std::size_t best_distance = 0;
  for (std::string_view c : candidates) {
    const std::size_t d = edit_distance(word, c);
    const std::size_t limit = std::max<std::size_t>(2, c.size() / 4);
    if (d <= limit && d < std::max(word.size(), c.size()) && (!best || d < best_distance)) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

// ---------------------------------------------------------------------------------------------
// Values as the user wrote them, for messages: TOML syntax on one line.

// A TOML basic string, with control characters escaped so a message stays on one line.
std::string quote(std::string_view s) {
  std::string out = "\"";
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (c < 0x20 || c == 0x7f)
          out += fmt::format("\\u{:04X}", static_cast<unsigned>(c));
        else
          out += ch;
    }
  }
  return out + "\"";
}

bool is_bare_key(std::string_view key) {
  return !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

std::string render_key(std::string_view key) {
  return is_bare_key(key) ? std::string(key) : quote(key);
}

// Shortest text that reads back as the same double, written as a TOML float ("1.0", "1e-10").
std::string render_double(double value) {
  std::string text = fmt::format("{}", value);
  if (text.find_first_of(".eEna") == std::string::npos)
    text += ".0";
  return text;
}

std::string render(const toml::node& node) {
  std::string out;
  node.visit([&out](const auto& v) {
    using type = std::remove_cvref_t<decltype(v)>;
    if constexpr (std::is_same_v<type, toml::table>) {
      out = "{";
      bool first = true;
      for (auto&& [k, element] : v) {
        out += fmt::format("{}{} = {}", first ? " " : ", ", render_key(k.str()), render(element));
        first = false;
      }
      out += first ? "}" : " }";
    } else if constexpr (std::is_same_v<type, toml::array>) {
      out = "[";
      for (std::size_t i = 0; i < v.size(); ++i)
        out += (i > 0 ? ", " : "") + render(v[i]);
      out += "]";
    } else if constexpr (std::is_same_v<type, toml::value<std::string>>) {
      out = quote(v.get());
    } else if constexpr (std::is_same_v<type, toml::value<std::int64_t>>) {
      out = fmt::format("{}", v.get());
    } else if constexpr (std::is_same_v<type, toml::value<double>>) {
      out = render_double(v.get());
    } else if constexpr (std::is_same_v<type, toml::value<bool>>) {
      out = v.get() ? "true" : "false";
    } else {
      std::ostringstream text;  // dates and times, in TOML's own form
      text << v;
      out = text.str();
    }
  });
  // A long array would drown the message; keep its start, cut at a character boundary.
  constexpr std::size_t max_length = 80;
  if (out.size() > max_length) {
    std::size_t cut = max_length - 3;
    while (cut > 0 && (static_cast<unsigned char>(out[cut]) & 0xC0) == 0x80)
      --cut;
    out = out.substr(0, cut) + "...";
  }
  return out;
}

// "a string", "an integer", ... for "expected X, not Y" messages.
std::string type_noun(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    default:
      return "a date or time";
  }
}

std::optional<std::size_t> line_of(const toml::source_region& region) {
  if (region.begin.line == 0)
    return std::nullopt;  // a node made in code, e.g. a table that only an override created
  return static_cast<std::size_t>(region.begin.line);
}

std::string format_si(double value, std::string_view unit) {
  return fmt::format("{} {}", value, unit);
}

std::string_view trim(std::string_view s) {
  const auto blank = [](char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
  };
  while (!s.empty() && blank(s.front()))
    s.remove_prefix(1);
  while (!s.empty() && blank(s.back()))
    s.remove_suffix(1);
  return s;
}

// ---------------------------------------------------------------------------------------------
// The parsed document and where each value came from.

struct context {
  std::string file;            // as the user named it
  std::string base_directory;  // relative paths in the file are relative to this
  toml::table root;
  // "entry.altitude" -> "--set entry.altitude=-5deg" for every key set from the command line:
  // errors about those name the option, not a line of the file.
  std::map<std::string, std::string, std::less<>> overridden;
};

std::string resolve_path(const context& c, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute() || c.base_directory.empty() || c.base_directory == ".")
    return path;
  return (std::filesystem::path(c.base_directory) / p).lexically_normal().string();
}

// One table of the scenario (or the top level, for `name`), with typed, located accessors. Every
// accessor returns nothing for an absent key and throws a located input_error for a present key
// of the wrong type or unit; range checks are the readers' (with fail()).
class section {
 public:
  section(const context& c, std::string_view name)
      : m_context(&c),
        m_name(name),
        m_table(name.empty() ? &c.root : c.root.get_as<toml::table>(name)) {}
  // One table of an array of tables, labelled e.g. "[[parachute]] 2".
  section(const context& c, std::string_view name, const toml::table* table, std::string label)
      : m_context(&c), m_name(name), m_table(table), m_label(std::move(label)) {}

  [[nodiscard]] bool present() const { return m_table != nullptr; }
  [[nodiscard]] const toml::node* get(std::string_view key) const {
    return m_table ? m_table->get(key) : nullptr;
  }
  [[nodiscard]] bool has(std::string_view key) const { return get(key) != nullptr; }
  [[nodiscard]] std::string dotted(std::string_view key) const {
    return m_name.empty() ? std::string(key) : m_name + "." + std::string(key);
  }
  [[nodiscard]] bool overridden(std::string_view key) const {
    return m_context->overridden.count(dotted(key)) > 0;
  }

  // "[entry] altitude = 350000" at the value's line, or "--set entry.altitude=350000" for a value
  // from the command line. Without the value: "[entry] altitude", "--set entry.altitude".
  [[nodiscard]] source_location where(std::string_view key, bool with_value = true) const {
    if (const auto it = m_context->overridden.find(dotted(key)); it != m_context->overridden.end())
      return {.file = m_context->file,
              .line = {},
              .key = with_value ? it->second : "--set " + dotted(key)};
    std::string label = m_name.empty()    ? render_key(key)
                        : m_label.empty() ? fmt::format("[{}] {}", m_name, render_key(key))
                                          : fmt::format("{} {}", m_label, render_key(key));
    const toml::node* node = get(key);
    if (!node)
      return {.file = m_context->file, .line = {}, .key = label};
    if (with_value)
      label += " = " + render(*node);
    return {.file = m_context->file, .line = line_of(node->source()), .key = label};
  }

  // One element of an array value: "[atmosphere] density_factor, pair 2 = [...]" at its line.
  [[nodiscard]] source_location where_element(std::string_view key, std::string_view noun,
                                              std::size_t index, const toml::node& element) const {
    source_location at = where(key, false);
    at.key += fmt::format(", {} {}", noun, index + 1);
    // An element of an override was parsed from the option's text: its "line" is not the file's.
    if (!overridden(key) && line_of(element.source()))
      at.line = line_of(element.source());
    at.key += " = " + render(element);
    return at;
  }

  // "[entry]" at its header's line.
  [[nodiscard]] source_location where_table() const {
    source_location at{.file = m_context->file, .line = {}, .key = ""};
    if (!m_name.empty())
      at.key = m_label.empty() ? fmt::format("[{}]", m_name) : m_label;
    if (m_table && !m_name.empty())
      at.line = line_of(m_table->source());
    return at;
  }

  [[noreturn]] void fail(std::string_view key, const std::string& message) const {
    throw located_error(where(key), message);
  }
  [[noreturn]] void fail_table(const std::string& message) const {
    throw located_error(where_table(), message);
  }

  void require(std::string_view key, std::string_view expectation) const {
    if (has(key))
      return;
    std::string message = fmt::format("{} is required ({})", key, expectation);
    if (!present())
      message += fmt::format("; the file has no [{}] table", m_name);
    fail_table(message);
  }

  // A unit string of dimension `dim`, in SI. `example` (e.g. "350000 ft") is quoted in the
  // message for a value that is not a string.
  [[nodiscard]] std::optional<double> quantity(std::string_view key, dimension dim,
                                               std::string_view example) const {
    const toml::node* node = get(key);
    if (!node)
      return std::nullopt;
    return quantity_of(
        *node, dim, example, [&] { return where(key); }, [&] { return where(key, false); });
  }

  // The same, refused unless above 0 ("KEY must be positive").
  [[nodiscard]] std::optional<double> positive_quantity(std::string_view key, dimension dim,
                                                        std::string_view example) const {
    const auto q = quantity(key, dim, example);
    if (q && *q <= 0.0)
      fail(key, fmt::format("{} must be positive", key));
    return q;
  }

  [[nodiscard]] double quantity_or(std::string_view key, dimension dim, std::string_view example,
                                   double fallback) const {
    return quantity(key, dim, example).value_or(fallback);
  }

  // A finite number (a TOML integer or float), e.g. a coefficient or a tolerance.
  [[nodiscard]] std::optional<double> number(std::string_view key, std::string_view example) const {
    const toml::node* node = get(key);
    if (!node)
      return std::nullopt;
    return number_of(*node, example, [&] { return where(key); });
  }

  [[nodiscard]] std::optional<std::int64_t> integer(std::string_view key,
                                                    std::string_view example) const {
    const toml::node* node = get(key);
    if (!node)
      return std::nullopt;
    if (const auto* i = node->as_integer())
      return i->get();
    throw located_error(where(key), fmt::format("expected an integer, e.g. {}", example));
  }

  [[nodiscard]] std::optional<bool> boolean(std::string_view key) const {
    const toml::node* node = get(key);
    if (!node)
      return std::nullopt;
    if (const auto* b = node->as_boolean())
      return b->get();
    throw located_error(where(key), "expected true or false");
  }

  [[nodiscard]] std::optional<std::string> text(std::string_view key,
                                                std::string_view example) const {
    const toml::node* node = get(key);
    if (!node)
      return std::nullopt;
    if (const auto* s = node->as_string())
      return s->get();
    throw located_error(where(key), fmt::format("expected a string, e.g. {}", quote(example)));
  }

  // One of `names`, e.g. model = "us1976".
  [[nodiscard]] std::optional<std::string> choice(
      std::string_view key, const std::vector<std::string_view>& names) const {
    const toml::node* node = get(key);
    if (!node)
      return std::nullopt;
    const std::string expected = fmt::format("expected one of {}", join(names, "\"", "\""));
    const auto* s = node->as_string();
    if (!s)
      throw located_error(where(key), expected);
    if (std::find(names.begin(), names.end(), s->get()) != names.end())
      return s->get();
    std::string message = fmt::format("unknown {}; {}", key, expected);
    if (const auto near = closest(s->get(), names))
      message += fmt::format("; did you mean \"{}\"?", *near);
    throw located_error(where(key), message);
  }

  template <class where_fn, class where_key_fn>
  static double quantity_of(const toml::node& node, dimension dim, std::string_view example,
                            const where_fn& at, const where_key_fn& at_key) {
    const auto* s = node.as_string();
    if (!s) {
      throw located_error(
          at(), fmt::format("expected {} with its unit, e.g. \"{}\"", describe(dim), example));
    }
    try {
      return parse_quantity(s->get(), dim, "");
    } catch (const input_error& e) {
      throw located_error(at_key(), e.what());
    }
  }

  template <class where_fn>
  static double number_of(const toml::node& node, std::string_view example, const where_fn& at) {
    if (const auto* i = node.as_integer())
      return static_cast<double>(i->get());
    if (const auto* f = node.as_floating_point()) {
      if (!std::isfinite(f->get()))
        throw located_error(at(), "expected a finite number");
      return f->get();
    }
    if (node.is_string())
      throw located_error(at(), fmt::format("expected a number without quotes, e.g. {}", example));
    throw located_error(at(), fmt::format("expected a number, e.g. {}", example));
  }

 private:
  const context* m_context;
  std::string m_name;
  const toml::table* m_table;
  std::string m_label;
};

// ---------------------------------------------------------------------------------------------
// Overrides (--set table.key=value).

[[noreturn]] void unknown_table(const source_location& at, std::string_view name) {
  std::string message =
      fmt::format("unknown table; expected one of {}", join(table_names(), "[", "]"));
  if (const auto near = closest(name, table_names()))
    message += fmt::format("; did you mean [{}]?", *near);
  throw located_error(at, message);
}

[[noreturn]] void unknown_key(const source_location& at, const table_schema& table,
                              std::string_view key) {
  std::string message = fmt::format("unknown key; [{}] takes {}", table.name, join(table.keys));
  if (const std::string elsewhere = tables_taking(key, table.name); !elsewhere.empty())
    message += fmt::format("; {} is a key of {}", key, elsewhere);
  else if (const auto near = closest(key, table.keys))
    message += fmt::format("; did you mean \"{}\"?", *near);
  throw located_error(at, message);
}

[[noreturn]] void unknown_top_level_key(const source_location& at, std::string_view key) {
  std::string message = fmt::format("unknown key; the top level takes {} and the tables {}",
                                    join(top_level_keys()), join(table_names(), "[", "]"));
  if (const std::string elsewhere = tables_taking(key, ""); !elsewhere.empty())
    message += fmt::format("; {} is a key of {}", key, elsewhere);
  else if (const auto near = closest(key, top_level_keys()))
    message += fmt::format("; did you mean \"{}\"?", *near);
  throw located_error(at, message);
}

// The override's value as a TOML value when it is one ("-5 deg" with its quotes, 1e-10, true,
// [1, 2]); otherwise the text itself as a string, so --set entry.flight_path_angle=-5deg works
// without shell-quoted quotes.
toml::table parse_override_value(std::string_view value) {
  try {
    toml::table parsed = toml::parse("v = " + std::string(value));
    // More than the one key means the text was not one value (e.g. it held a newline).
    if (parsed.size() == 1 && parsed.contains("v"))
      return parsed;
  } catch (const toml::parse_error&) {
    // Not TOML: taken as a string below.
  }
  toml::table as_text;
  as_text.insert("v", std::string(trim(value)));
  return as_text;
}

void apply_override(context& c, const override_setting& o) {
  const std::string option = fmt::format("--set {}={}", o.key, o.value);
  const source_location at{.file = c.file, .line = {}, .key = option};
  const std::size_t dot = o.key.find('.');
  if (dot != std::string::npos && o.key.find('.', dot + 1) != std::string::npos) {
    throw located_error(at, fmt::format("\"{}\" is nested deeper than table.key; expected e.g. "
                                        "entry.flight_path_angle",
                                        o.key));
  }
  toml::table parsed = parse_override_value(o.value);
  toml::node& value = *parsed.get("v");

  toml::table* target = &c.root;
  std::string key = o.key;
  if (dot == std::string::npos) {
    if (find_table(o.key)) {
      throw located_error(
          at,
          fmt::format("[{}] is a table; set one of its keys, e.g. --set "
                      "{}.{}=...",
                      o.key, o.key,
                      find_table(o.key)->keys.empty() ? "key" : find_table(o.key)->keys.front()));
    }
    if (std::find(top_level_keys().begin(), top_level_keys().end(), o.key) ==
        top_level_keys().end())
      unknown_top_level_key(at, o.key);
  } else {
    const std::string table_name = o.key.substr(0, dot);
    key = o.key.substr(dot + 1);
    const table_schema* table = find_table(table_name);
    if (!table)
      unknown_table(at, table_name);
    if (!takes_key(*table, key))
      unknown_key(at, *table, key);
    if (table->array) {
      throw located_error(at, fmt::format("--set cannot reach the [[{}]] tables (one per item); "
                                          "edit the scenario file",
                                          table_name));
    }
    toml::node* existing = c.root.get(table_name);
    if (!existing) {
      c.root.insert(table_name, toml::table{});
      existing = c.root.get(table_name);
    }
    target = existing->as_table();
    if (!target) {
      throw located_error(at, fmt::format("the file sets {} to {}, not a table [{}]", table_name,
                                          type_noun(*existing), table_name));
    }
  }
  value.visit([&](auto& v) { target->insert_or_assign(key, std::move(v)); });
  // Keys that say the same thing in other words (the entry point's height, its latitude): the
  // override replaces whichever the file gave, so --set entry.altitude=125km works on a file that
  // gives a radius. Two overrides of one group contradict each other.
  static const std::vector<std::vector<std::string_view>> same_meaning = {
      {"entry.altitude", "entry.radius", "entry.geodetic_altitude"},
      {"entry.latitude", "entry.geodetic_latitude"}};
  for (const auto& group : same_meaning) {
    if (std::find(group.begin(), group.end(), o.key) == group.end())
      continue;
    for (std::string_view other : group) {
      if (other == o.key)
        continue;
      if (const auto it = c.overridden.find(other); it != c.overridden.end()) {
        throw located_error(
            at, fmt::format("{} gives the same as {}; give one of them", option, it->second));
      }
      target->erase(other.substr(other.find('.') + 1));
    }
  }
  c.overridden[o.key] = option;
}

// ---------------------------------------------------------------------------------------------
// Unknown tables and keys, after the overrides (which are checked as they are applied).

void check_schema(const context& c) {
  for (auto&& [k, node] : c.root) {
    const std::string_view key = k.str();
    const auto key_line = line_of(k.source());
    if (std::find(top_level_keys().begin(), top_level_keys().end(), key) != top_level_keys().end())
      continue;
    const table_schema* table = find_table(key);
    if (!table) {
      const source_location at{
          .file = c.file,
          .line = key_line,
          .key = node.is_table() ? fmt::format("[{}]", render_key(key)) : render_key(key)};
      if (node.is_table())
        unknown_table(at, key);
      unknown_top_level_key(at, key);
    }
    const auto check_keys = [&](const toml::table& contents, const std::string& label) {
      for (auto&& [inner_key, inner] : contents) {
        (void)inner;
        if (!takes_key(*table, inner_key.str())) {
          unknown_key({.file = c.file,
                       .line = line_of(inner_key.source()),
                       .key = fmt::format("{} {}", label, render_key(inner_key.str()))},
                      *table, inner_key.str());
        }
      }
    };
    if (table->array && node.is_array_of_tables()) {
      const toml::array& items = *node.as_array();
      for (std::size_t i = 0; i < items.size(); ++i)
        check_keys(*items[i].as_table(), fmt::format("[[{}]] {}", key, i + 1));
      continue;
    }
    const auto* contents = node.as_table();
    if (!contents) {
      const bool array_of_tables = node.is_array_of_tables();
      throw located_error(
          {.file = c.file, .line = key_line, .key = fmt::format("{} = {}", key, render(node))},
          array_of_tables
              ? fmt::format("[[{}]] (an array of tables) is not read; expected one table [{}]", key,
                            key)
              : fmt::format("expected a table [{}], not {}", key, type_noun(node)));
    }
    if (table->open)
      continue;
    check_keys(*contents, fmt::format("[{}]", key));
  }
}

// ---------------------------------------------------------------------------------------------
// Readers, one per table. Each converts to SI and checks its own ranges; checks that span tables
// come after all of them (validate_across_tables).

constexpr double angle_slack_rad = 1e-12;  // so "-90 deg" given in rad is not refused by rounding

bool beyond(double value_rad, double limit_deg) {
  return std::abs(value_rad) > limit_deg * units::deg + angle_slack_rad;
}

void read_planet(const context& c, planet_settings& p) {
  const section t(c, "planet");
  if (const auto name = t.choice("constants", {"wgs84", "thesis"}))
    p.constants = constant_set_named(*name);
  if (const auto r = t.positive_quantity("radius", dimensions::length, "6378137 m"))
    p.constants.radius_m = *r;
  if (const auto gm = t.positive_quantity(
          "gravitational_parameter", dimensions::gravitational_parameter, "3.986004418e14 m3/s2"))
    p.constants.gravitational_parameter_m3_s2 = *gm;
  if (const auto j2 = t.number("j2", "1.08262982e-3"))
    p.constants.j2 = *j2;
  if (const auto w = t.quantity("rotation_rate", dimensions::angular_rate, "7.292115e-5 rad/s"))
    p.constants.rotation_rate_rad_s = *w;
  if (const auto g0 =
          t.positive_quantity("standard_gravity", dimensions::acceleration, "9.80665 m/s2"))
    p.constants.standard_gravity_m_s2 = *g0;
  if (const auto g = t.choice(
          "gravity", {to_string(gravity_model::inverse_square), to_string(gravity_model::j2)}))
    p.gravity =
        *g == to_string(gravity_model::j2) ? gravity_model::j2 : gravity_model::inverse_square;
  if (const auto rotation = t.boolean("rotation"))
    p.rotation = *rotation;
  if (const auto f = t.number("flattening", "0.0033528106647474805")) {
    if (*f < 0.0 || *f >= 0.1)
      t.fail("flattening", "flattening must be within [0, 0.1) (WGS 84: 1/298.257223563)");
    p.constants.flattening = *f;
  }
  if (const auto shape = t.choice("shape", {"sphere", "ellipsoid"}))
    p.shape = *shape == "ellipsoid" ? planet_shape::ellipsoid : planet_shape::sphere;
  p.altitude =
      p.shape == planet_shape::ellipsoid ? altitude_kind::geodetic : altitude_kind::spherical;
  if (const auto kind = t.choice("altitude_kind", {"geodetic", "spherical"})) {
    if (*kind == "geodetic" && p.shape == planet_shape::sphere) {
      t.fail("altitude_kind",
             "geodetic altitudes need the ellipsoid: add shape = \"ellipsoid\" to [planet]");
    }
    p.altitude = *kind == "geodetic" ? altitude_kind::geodetic : altitude_kind::spherical;
  }
}

void read_orbit(const context& c, scenario& s) {
  const section t(c, "orbit");
  if (!t.present())
    return;
  constexpr std::string_view length_example = "a length with its unit, e.g. \"171 nmi\"";
  t.require("apogee", length_example);
  t.require("perigee", length_example);
  orbit_settings o;
  o.apogee_altitude_m = *t.quantity("apogee", dimensions::length, "180 nmi");
  o.perigee_altitude_m = *t.quantity("perigee", dimensions::length, "150 nmi");
  if (o.perigee_altitude_m <= 0.0)
    t.fail("perigee", "perigee must be above the surface (an altitude greater than 0)");
  if (o.apogee_altitude_m < o.perigee_altitude_m) {
    t.fail("apogee", fmt::format("apogee must not be below perigee ({}); swap them",
                                 format_si(o.perigee_altitude_m, "m")));
  }
  s.orbit = o;
}

// The entry point from whichever of altitude (the run's kind), radius (geocentric) or
// geodetic_altitude, and latitude (geocentric) or geodetic_latitude, the file gives: converted to
// the altitude in the run's kind and the geocentric latitude the engine uses.
void read_entry_point(const section& t, scenario& s) {
  entry_settings& e = s.entry;
  std::vector<std::string_view> given;
  for (std::string_view key : {"altitude", "radius", "geodetic_altitude"}) {
    if (t.has(key))
      given.push_back(key);
  }
  if (given.empty()) {
    t.require("altitude",
              "a length with its unit, e.g. \"350000 ft\"; or radius (geocentric) or "
              "geodetic_altitude");
  }
  if (given.size() > 1) {
    t.fail(given[1],
           fmt::format("give one of altitude, radius and geodetic_altitude, not {} and {}",
                       given[0], given[1]));
  }
  if (t.has("latitude") && t.has("geodetic_latitude"))
    t.fail("geodetic_latitude", "give latitude (geocentric) or geodetic_latitude, not both");
  const ellipsoid shape{s.planet.constants.radius_m, s.planet.constants.flattening};
  const bool geodetic_run = s.planet.altitude == altitude_kind::geodetic;
  const std::string_view height_key = given.front();
  const double height = *t.quantity(height_key, dimensions::length, "350000 ft");
  if (height_key == "radius" && height <= 0.0)
    t.fail("radius", "radius must be positive (the distance from the planet's centre)");
  std::string_view latitude_key = t.has("geodetic_latitude") ? "geodetic_latitude" : "latitude";
  double latitude = 0.0;
  if (const auto lat = t.quantity(latitude_key, dimensions::angle, "28.5 deg")) {
    if (beyond(*lat, 90.0))
      t.fail(latitude_key, fmt::format("{} must be within [-90, 90] deg", latitude_key));
    latitude = *lat;
  }
  if (const auto lon = t.quantity("longitude", dimensions::angle, "-80.6 deg")) {
    if (beyond(*lon, 360.0))
      t.fail("longitude", "longitude must be within [-360, 360] deg");
    e.longitude_rad = *lon;
  }
  // Where the point is, in the Earth-fixed frame (longitude 0 here: it turns nothing below).
  vec3 point;
  const bool height_geodetic =
      height_key == "geodetic_altitude" || (height_key == "altitude" && geodetic_run);
  if (latitude_key == "geodetic_latitude") {
    const double h = height_key == "radius" ? geodetic_altitude_at_radius(latitude, height, shape)
                     : height_geodetic      ? height
                                            : geodetic_altitude_at_radius(
                                                  latitude, shape.equatorial_radius_m + height, shape);
    point = geodetic_to_cartesian({latitude, 0.0, h}, shape);
  } else {
    const vec3 up = local_axes_at(latitude, 0.0).up;
    const double radius = height_key == "radius" ? height
                          : height_geodetic      ? radius_at_geodetic_altitude(up, height, shape)
                                                 : shape.equatorial_radius_m + height;
    point = up * radius;
  }
  e.latitude_rad = std::atan2(point.z, std::hypot(point.x, point.y));
  e.altitude_m =
      geodetic_run ? geodetic_altitude(point, shape) : norm(point) - shape.equatorial_radius_m;
  if (e.altitude_m <= 0.0) {
    t.fail(height_key, fmt::format("the entry point is {} ({} altitude); it must be above the "
                                   "surface",
                                   format_si(e.altitude_m, "m"), to_string(s.planet.altitude)));
  }
}

void read_entry(const context& c, scenario& s) {
  const section t(c, "entry");
  entry_settings& e = s.entry;
  read_entry_point(t, s);
  t.require("flight_path_angle",
            "an angle with its unit, negative below the horizon, e.g. \"-1.5 deg\"");
  e.flight_path_angle_rad = *t.quantity("flight_path_angle", dimensions::angle, "-1.5 deg");
  if (beyond(e.flight_path_angle_rad, 90.0)) {
    t.fail("flight_path_angle",
           "flight_path_angle must be within [-90, +90] deg (negative below the horizon)");
  }
  if (!s.orbit) {
    t.require("velocity",
              "a velocity with its unit, e.g. \"7.5 km/s\"; without an [orbit] the "
              "entry state is given in full");
  }
  if (const auto v = t.positive_quantity("velocity", dimensions::velocity, "7.5 km/s"))
    e.velocity_m_s = *v;
  if (const auto h = t.quantity("heading", dimensions::angle, "90 deg")) {
    if (beyond(*h, 360.0))
      t.fail("heading", "heading must be within [-360, 360] deg (from north, clockwise)");
    e.heading_rad = *h;
  }
  if (const auto frame = t.choice("frame", {"inertial", "relative"})) {
    e.frame = *frame == "relative" ? velocity_frame::relative : velocity_frame::inertial;
    if (e.frame == velocity_frame::relative && s.orbit) {
      t.fail("frame",
             "from an [orbit] the deorbit burn gives the inertial entry velocity; frame = "
             "\"relative\" is for an entry state given in full (no [orbit])");
    }
  }
  if (const toml::node* node = t.get("time")) {
    // A TOML date-time (time = 2006-01-15T09:56:40.855Z) or the same as a string.
    std::optional<toml::date_time> when;
    if (const auto* dt = node->as_date_time()) {
      when = dt->get();
    } else if (const auto* text = node->as_string()) {
      try {
        const toml::table parsed = toml::parse("t = " + text->get());
        if (const auto* dt = parsed.get_as<toml::date_time>("t"))
          when = dt->get();
      } catch (const toml::parse_error&) {
        // Not a date-time: refused below.
      }
    }
    const std::optional<double> seconds = when ? unix_seconds(*when) : std::nullopt;
    if (!seconds) {
      t.fail("time",
             "expected the UTC time of entry with its offset, e.g. 2006-01-15T09:56:40.855Z");
    }
    e.epoch_unix_s = seconds;
  }
}

void read_vehicle_and_aero(const context& c, scenario& s) {
  const section v(c, "vehicle");
  const section a(c, "aerodynamics");
  const bool ballistic = v.has("ballistic_coefficient");
  const bool table = a.has("table");

  if (ballistic) {
    // The ballistic coefficient m/(CD A) stands for all three; a second value for any of them
    // would contradict it or be ignored.
    const std::string both =
        "give either ballistic_coefficient or mass, reference_area and [aerodynamics] "
        "drag_coefficient, not both";
    for (std::string_view key : {"mass", "reference_area"}) {
      if (v.has(key))
        v.fail(key, both);
    }
    if (a.has("drag_coefficient"))
      a.fail("drag_coefficient", both);
    if (table) {
      a.fail("table",
             "an aerodynamic table gives the drag coefficient, which [vehicle] "
             "ballistic_coefficient already fixes; give mass and reference_area instead");
    }
    if (a.has("lift_coefficient")) {
      a.fail("lift_coefficient",
             "with [vehicle] ballistic_coefficient the vehicle is represented with "
             "drag_coefficient = 1, so give the lift as lift_to_drag");
    }
    const double beta_kg_m2 =
        *v.quantity("ballistic_coefficient", dimensions::area_density, "300 kg/m2");
    if (beta_kg_m2 <= 0.0)
      v.fail("ballistic_coefficient", "ballistic_coefficient must be positive");
    // m/(CD A) is all the point-mass equations use: represent it as A = 1 m2, CD = 1, m = beta.
    s.vehicle.mass_kg = beta_kg_m2 * 1.0;
    s.vehicle.reference_area_m2 = 1.0;
  } else {
    const std::string or_beta = ", or give ballistic_coefficient instead";
    v.require("mass", "a mass with its unit, e.g. \"1000 kg\"" + or_beta);
    v.require("reference_area", "an area with its unit, e.g. \"3 m2\"" + or_beta);
    s.vehicle.mass_kg = *v.quantity("mass", dimensions::mass, "1000 kg");
    if (s.vehicle.mass_kg <= 0.0)
      v.fail("mass", "mass must be positive");
    s.vehicle.reference_area_m2 = *v.quantity("reference_area", dimensions::area, "3 m2");
    if (s.vehicle.reference_area_m2 <= 0.0)
      v.fail("reference_area", "reference_area must be positive");
  }
  if (const auto rn = v.positive_quantity("nose_radius", dimensions::length, "1 m"))
    s.vehicle.nose_radius_m = *rn;

  if (table) {
    for (std::string_view key :
         {"lift_coefficient", "drag_coefficient", "lift_to_drag", "bank_angle"}) {
      if (a.has(key)) {
        a.fail(key, fmt::format("{} is a constant coefficient and the aerodynamics come from a "
                                "table; give either table or the constants, not both",
                                key));
      }
    }
    const std::string key_name = a.choice("key", {"altitude", "mach", "time"}).value_or("altitude");
    const std::string interpolation_name =
        a.choice("interpolation", {"step_above", "linear"}).value_or("step_above");
    const aero_key key = key_name == "mach"   ? aero_key::mach
                         : key_name == "time" ? aero_key::time
                                              : aero_key::altitude;
    const aero_interpolation interpolation = interpolation_name == "linear"
                                                 ? aero_interpolation::linear
                                                 : aero_interpolation::step_above;
    const std::string path = resolve_path(c, *a.text("table", "sts4-aero.csv"));
    try {
      s.aero = aero_model::from_table(read_aero_table_csv(path, key, interpolation));
    } catch (const input_error& e) {
      throw located_error(a.where("table"), e.what());
    }
    return;
  }

  for (std::string_view key : {"key", "interpolation"}) {
    if (a.has(key)) {
      a.fail(key, fmt::format("{} belongs to an aerodynamic table; add table = \"<file>.csv\" "
                              "or remove {}",
                              key, key));
    }
  }
  aero_coefficients k;
  if (ballistic) {
    k.drag_coefficient = 1.0;
  } else {
    a.require("drag_coefficient",
              "a number, e.g. 1.2; or give table = \"<file>.csv\", or [vehicle] "
              "ballistic_coefficient");
    k.drag_coefficient = *a.number("drag_coefficient", "1.2");
    if (k.drag_coefficient < 0.0)
      a.fail("drag_coefficient", "drag_coefficient must not be negative");
  }
  if (a.has("lift_coefficient") && a.has("lift_to_drag")) {
    a.fail("lift_to_drag", "give lift_coefficient or lift_to_drag (CL = L/D x CD), not both");
  }
  if (const auto cl = a.number("lift_coefficient", "0.1"))
    k.lift_coefficient = *cl;
  if (const auto l_over_d = a.number("lift_to_drag", "0.3"))
    k.lift_coefficient = *l_over_d * k.drag_coefficient;
  if (const auto bank = a.quantity("bank_angle", dimensions::angle, "30 deg")) {
    if (beyond(*bank, 180.0))
      a.fail("bank_angle", "bank_angle must be within [-180, 180] deg");
    k.bank_rad = *bank;
  }
  try {
    s.aero = aero_model::constant(k);
  } catch (const input_error& e) {
    a.fail_table(e.what());
  }
}

void read_atmosphere(const context& c, scenario& s) {
  const section t(c, "atmosphere");
  atmosphere_options o;
  o.model = t.choice("model", {"us1976", "exponential", "thesis", "table"}).value_or("us1976");
  const auto belongs = [&](std::string_view key, std::string_view model) {
    if (t.has(key) && o.model != model) {
      t.fail(key, fmt::format("{} belongs to model = \"{}\", and the model is \"{}\"", key, model,
                              o.model));
    }
  };
  belongs("surface_density", "exponential");
  belongs("scale_height", "exponential");
  belongs("file", "table");
  if (const auto rho =
          t.positive_quantity("surface_density", dimensions::density, "0.0034011 slug/ft3"))
    o.surface_density_kg_m3 = *rho;
  if (const auto h = t.positive_quantity("scale_height", dimensions::length, "21981.6 ft"))
    o.scale_height_m = *h;
  if (o.model == "table") {
    t.require("file", "the table model's CSV, e.g. \"atmosphere.csv\" (docs/atmosphere-table.md)");
    o.table_file = resolve_path(c, *t.text("file", "atmosphere.csv"));
  }

  if (const toml::node* node = t.get("density_factor")) {
    constexpr std::string_view form =
        "expected an array of [altitude, factor] pairs, e.g. [[\"230000 ft\", 1.0], "
        "[\"250000 ft\", 3.0]]";
    const toml::array* pairs = node->as_array();
    if (!pairs || pairs->empty())
      t.fail("density_factor", std::string(form));
    density_factor_profile profile;
    for (std::size_t i = 0; i < pairs->size(); ++i) {
      const toml::node& element = (*pairs)[i];
      const auto at = [&] { return t.where_element("density_factor", "pair", i, element); };
      const toml::array* pair = element.as_array();
      if (!pair || pair->size() != 2)
        throw located_error(at(), std::string(form));
      const double altitude_m =
          section::quantity_of((*pair)[0], dimensions::length, "230000 ft", at, at);
      const double factor = section::number_of((*pair)[1], "1.0", at);
      if (factor <= 0.0)
        throw located_error(at(), "the factor must be greater than 0 (it multiplies the density)");
      if (i > 0 && altitude_m <= profile.altitude_m.back()) {
        throw located_error(at(), fmt::format("the altitude {} is not above the previous pair's "
                                              "{}; altitudes must be strictly increasing",
                                              format_si(altitude_m, "m"),
                                              format_si(profile.altitude_m.back(), "m")));
      }
      profile.altitude_m.push_back(altitude_m);
      profile.factor.push_back(factor);
    }
    try {
      validate_density_factor_profile(profile);
    } catch (const input_error& e) {
      t.fail("density_factor", e.what());
    }
    o.density_factor = std::move(profile);
  }

  try {
    s.atmosphere.model = make_atmosphere(o);
  } catch (const input_error& e) {
    throw located_error(o.model == "table" ? t.where("file") : t.where("model"), e.what());
  }
  s.atmosphere.description = s.atmosphere.model->name();
}

void read_integrator(const context& c, integrator_settings& g) {
  const section t(c, "integrator");
  if (const auto m = t.choice(
          "method", {to_string(integration_method::dopri5), to_string(integration_method::dop853),
                     to_string(integration_method::taylor_density)})) {
    for (integration_method candidate : {integration_method::dopri5, integration_method::dop853,
                                         integration_method::taylor_density}) {
      if (*m == to_string(candidate))
        g.method = candidate;
    }
  }
  if (const auto rtol = t.number("relative_tolerance", "1e-9")) {
    if (*rtol < 1e-14 || *rtol > 1e-1)
      t.fail("relative_tolerance", "relative_tolerance must be within [1e-14, 1e-1]");
    g.relative_tolerance = *rtol;
  }
  if (const auto atol = t.number("absolute_tolerance", "1e-6")) {
    if (*atol <= 0.0)
      t.fail("absolute_tolerance", "absolute_tolerance must be positive");
    g.absolute_tolerance = *atol;
  }
  if (t.has("interval") && g.method != integration_method::taylor_density) {
    t.fail("interval", fmt::format("interval is the altitude step of method = \"taylor_density\", "
                                   "and the method is \"{}\"",
                                   to_string(g.method)));
  }
  if (const auto dz = t.positive_quantity("interval", dimensions::length, "500 ft"))
    g.interval_m = *dz;
  if (const auto n = t.integer("max_steps", "1000000")) {
    if (*n <= 0)
      t.fail("max_steps", "max_steps must be positive");
    g.max_steps = static_cast<std::size_t>(*n);
  }
}

void read_stop(const context& c, stop_settings& stop) {
  const section t(c, "stop");
  stop.altitude_m = t.quantity_or("altitude", dimensions::length, "10000 ft", stop.altitude_m);
  if (const auto time = t.positive_quantity("time", dimensions::time, "24 h"))
    stop.time_s = *time;
}

void read_events(const context& c, event_settings& e) {
  const section t(c, "events");
  e.interface_altitude_m =
      t.quantity_or("interface_altitude", dimensions::length, "120 km", e.interface_altitude_m);
  if (const auto coast = t.boolean("coast"))
    e.coast = *coast;
  if (const toml::node* node = t.get("mach")) {
    const toml::array* values = node->as_array();
    if (!values)
      t.fail("mach", "expected an array of Mach numbers, e.g. [25, 5, 1]");
    for (std::size_t i = 0; i < values->size(); ++i) {
      const toml::node& element = (*values)[i];
      const auto at = [&] { return t.where_element("mach", "value", i, element); };
      const double mach = section::number_of(element, "5", at);
      if (mach <= 0.0)
        throw located_error(at(), "a Mach number must be positive");
      e.mach_thresholds.push_back(mach);
    }
  }
}

void read_output(const context& c, output_settings& o) {
  const section t(c, "output");
  if (const auto step = t.positive_quantity("step", dimensions::time, "1 s"))
    o.step_s = *step;
}

void read_parachute(const section& t, std::size_t index, parachute_settings& p) {
  p.name = t.text("name", "main").value_or(fmt::format("parachute{}", index + 1));
  if (p.name.empty() || !is_bare_key(p.name))
    t.fail("name",
           "a name of letters, digits, '_' and '-', e.g. \"drogue\" (events are "
           "deploy_<name>)");
  const bool by_area = t.has("drag_area");
  if (by_area && (t.has("drag_coefficient") || t.has("diameter"))) {
    t.fail(t.has("drag_coefficient") ? "drag_coefficient" : "diameter",
           "give drag_area (CD S), or drag_coefficient and diameter, not both");
  }
  if (by_area) {
    p.drag_area_m2 = *t.quantity("drag_area", dimensions::area, "2.5 m2");
  } else {
    if (!t.has("drag_coefficient") && !t.has("diameter")) {
      t.require("drag_area",
                "the canopy's drag area CD S, e.g. \"2.5 m2\"; or drag_coefficient and diameter");
    }
    t.require("diameter", "the canopy's nominal diameter, e.g. \"2 m\", with drag_coefficient");
    t.require("drag_coefficient", "a number, e.g. 0.8, with diameter");
    const double cd = *t.number("drag_coefficient", "0.8");
    const double d = *t.quantity("diameter", dimensions::length, "2 m");
    if (cd <= 0.0)
      t.fail("drag_coefficient", "drag_coefficient must be positive");
    if (d <= 0.0)
      t.fail("diameter", "diameter must be positive");
    p.drag_area_m2 = cd * 3.14159265358979323846 * d * d / 4.0;
  }
  if (p.drag_area_m2 <= 0.0)
    t.fail("drag_area", "drag_area must be positive");

  struct trigger_key {
    std::string_view key;
    deploy_trigger trigger;
  };
  constexpr trigger_key triggers[] = {{"deploy_mach", deploy_trigger::mach},
                                      {"deploy_dynamic_pressure", deploy_trigger::dynamic_pressure},
                                      {"deploy_altitude", deploy_trigger::altitude},
                                      {"deploy_time", deploy_trigger::time}};
  std::vector<std::string_view> given;
  for (const trigger_key& k : triggers) {
    if (t.has(k.key)) {
      given.push_back(k.key);
      p.trigger = k.trigger;
    }
  }
  if (given.empty()) {
    t.require("deploy_altitude",
              "what opens the canopy: one of deploy_mach (e.g. 1.5), deploy_dynamic_pressure "
              "(\"3 kPa\"), deploy_altitude (\"3 km\") or deploy_time (\"300 s\", after entry)");
  }
  if (given.size() > 1) {
    t.fail(given[1],
           fmt::format("give one deployment condition, not {} and {}", given[0], given[1]));
  }
  switch (p.trigger) {
    case deploy_trigger::mach:
      p.trigger_level = *t.number("deploy_mach", "1.5");
      if (p.trigger_level <= 0.0)
        t.fail("deploy_mach", "deploy_mach must be positive");
      break;
    case deploy_trigger::dynamic_pressure:
      p.trigger_level = *t.quantity("deploy_dynamic_pressure", dimensions::pressure, "3 kPa");
      if (p.trigger_level <= 0.0)
        t.fail("deploy_dynamic_pressure", "deploy_dynamic_pressure must be positive");
      break;
    case deploy_trigger::altitude:
      p.trigger_level = *t.quantity("deploy_altitude", dimensions::length, "3 km");
      break;
    case deploy_trigger::time:
      p.trigger_level = *t.quantity("deploy_time", dimensions::time, "300 s");
      if (p.trigger_level <= 0.0)
        t.fail("deploy_time", "deploy_time must be positive (seconds after entry)");
      break;
  }
  if (const auto ti = t.quantity("inflation_time", dimensions::time, "1.5 s")) {
    if (*ti < 0.0)
      t.fail("inflation_time", "inflation_time must not be negative");
    p.inflation_time_s = *ti;
  }
  if (const auto n = t.number("inflation_exponent", "2")) {
    if (*n <= 0.0 || *n > 10.0)
      t.fail("inflation_exponent", "inflation_exponent must be within (0, 10]");
    p.inflation_exponent = *n;
  }
  if (const auto release = t.boolean("release_at_next"))
    p.release_at_next = *release;
}

void read_parachutes(const context& c, scenario& s) {
  const toml::node* node = c.root.get("parachute");
  if (!node)
    return;
  std::vector<const toml::table*> tables;
  if (const auto* one = node->as_table()) {
    tables.push_back(one);
  } else {
    for (const toml::node& item : *node->as_array())
      tables.push_back(item.as_table());
  }
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const section t(c, "parachute", tables[i],
                    tables.size() == 1 && node->is_table()
                        ? "[parachute]"
                        : fmt::format("[[parachute]] {}", i + 1));
    parachute_settings p;
    read_parachute(t, i, p);
    for (const parachute_settings& earlier : s.parachutes) {
      if (earlier.name == p.name)
        t.fail("name", fmt::format("a second parachute named \"{}\"; names must differ", p.name));
    }
    s.parachutes.push_back(std::move(p));
  }
}

void read_landing(const context& c, landing_settings& l) {
  const section t(c, "landing");
  l.elevation_m = t.quantity_or("elevation", dimensions::length, "1300 m", l.elevation_m);
  if (const auto d = t.positive_quantity("stopping_distance", dimensions::length, "0.3 m"))
    l.stopping_distance_m = *d;
}

void read_requirements(const context& c, requirement_settings& r) {
  const section t(c, "requirements");
  const toml::node* node = t.get("max_load");
  if (!node)
    return;
  if (const auto* text = node->as_string()) {
    try {
      r.max_load_g = parse_load_limit_g(text->get(), "max_load =");
    } catch (const input_error& e) {
      t.fail("max_load", e.what());
    }
    return;
  }
  r.max_load_g = section::number_of(*node, "\"4 g\"", [&] { return t.where("max_load"); });
  if (*r.max_load_g <= 0.0)
    t.fail("max_load", "max_load must be greater than 0 g");
}

// Checks that involve more than one table.
void validate_across_tables(const context& c, const scenario& s) {
  const section entry(c, "entry");
  const section stop(c, "stop");
  const section events(c, "events");
  const section aero(c, "aerodynamics");

  if (s.stop.altitude_m >= s.entry.altitude_m) {
    // Blame the key the user wrote: the stop altitude when given, else the entry altitude.
    if (stop.has("altitude")) {
      stop.fail("altitude", fmt::format("the stop altitude must be below the entry altitude ({})",
                                        format_si(s.entry.altitude_m, "m")));
    }
    entry.fail("altitude",
               fmt::format("the entry altitude must be above the stop altitude ({}, the default)",
                           format_si(s.stop.altitude_m, "m")));
  }
  if (events.has("interface_altitude") && s.events.interface_altitude_m <= s.stop.altitude_m) {
    events.fail("interface_altitude",
                fmt::format("interface_altitude must be above the stop altitude ({})",
                            format_si(s.stop.altitude_m, "m")));
  }

  if (s.orbit) {
    if (s.entry.flight_path_angle_rad > 0.0) {
      entry.fail("flight_path_angle",
                 "from an [orbit] the entry descends: flight_path_angle must be negative or 0");
    }
    if (s.entry.altitude_m >= s.orbit->apogee_altitude_m) {
      entry.fail("altitude", fmt::format("the entry altitude must be below the orbit's apogee ({})",
                                         format_si(s.orbit->apogee_altitude_m, "m")));
    }
    if (beyond(s.entry.flight_path_angle_rad, 90.0 - 1e-9)) {
      entry.fail("flight_path_angle",
                 "a vertical entry cannot be reached from an orbit by a burn at apogee");
    }
    // The deorbit burn has to exist; finding out now gives a located message.
    try {
      (void)solve_deorbit(
          {.apogee_altitude_m = s.orbit->apogee_altitude_m,
           .perigee_altitude_m = s.orbit->perigee_altitude_m,
           .entry_altitude_m = norm(entry_position_m(s)) - s.planet.constants.radius_m,
           .entry_flight_path_angle_rad = s.entry.flight_path_angle_rad,
           .forced_entry_velocity_m_s = s.entry.velocity_m_s},
          s.planet.constants);
    } catch (const input_error& e) {
      section(c, "orbit")
          .fail_table(fmt::format("no deorbit burn reaches the entry: {}", e.what()));
    }
  }

  // Mach needs a speed of sound, which an exponential model or a table without temperatures
  // does not have. Sampled at the entry and at the stop altitude, because a model may define it
  // over only part of the path: us1976 has none above 86 km, where the standard stops defining it.
  const auto has_speed_of_sound = [&] {
    for (double altitude_m : {s.entry.altitude_m, s.stop.altitude_m}) {
      try {
        if (s.atmosphere.model->sample(altitude_m).speed_of_sound_m_s)
          return true;
      } catch (const input_error&) {
        // Outside a model that refuses the altitude: no speed of sound from it there.
      }
    }
    return false;
  };
  const auto no_sound = [&](std::string_view what) {
    return fmt::format(
        "{} needs the speed of sound, and the atmosphere \"{}\" has none (at the "
        "entry or the stop altitude); use model = \"us1976\" or \"thesis\", or a "
        "table with a temperature column",
        what, s.atmosphere.description);
  };
  if (s.aero.needs_mach() && !has_speed_of_sound())
    aero.fail("key", no_sound("an aerodynamic table keyed by Mach"));
  if (!s.events.mach_thresholds.empty() && !has_speed_of_sound())
    events.fail("mach", no_sound("a Mach event"));

  const toml::node* chutes = c.root.get("parachute");
  for (std::size_t i = 0; i < s.parachutes.size(); ++i) {
    const toml::table* table =
        chutes->is_table() ? chutes->as_table() : (*chutes->as_array())[i].as_table();
    const section chute(
        c, "parachute", table,
        chutes->is_table() ? "[parachute]" : fmt::format("[[parachute]] {}", i + 1));
    if (s.parachutes[i].trigger == deploy_trigger::mach && !has_speed_of_sound())
      chute.fail("deploy_mach", no_sound("a deployment on Mach"));
    if (s.parachutes[i].trigger == deploy_trigger::altitude &&
        s.parachutes[i].trigger_level >= s.entry.altitude_m) {
      chute.fail("deploy_altitude", fmt::format("deploy_altitude must be below the entry ({})",
                                                format_si(s.entry.altitude_m, "m")));
    }
  }
  const section landing(c, "landing");
  if (s.landing.elevation_m >= s.entry.altitude_m) {
    landing.fail("elevation", fmt::format("the ground must be below the entry ({})",
                                          format_si(s.entry.altitude_m, "m")));
  }
  if (s.integrator.method == integration_method::taylor_density) {
    const section integrator(c, "integrator");
    const auto refuse = [&](const std::string& what) {
      integrator.fail("method",
                      fmt::format("the thesis's taylor_density method has no {}; use dopri5 or "
                                  "dop853",
                                  what));
    };
    // Parachutes that open below where the run stops are never reached (the thesis's cases stop
    // at 10,000 ft): those are allowed, so an example with a recovery system still runs the
    // thesis's way.
    for (const parachute_settings& p : s.parachutes) {
      if (p.trigger != deploy_trigger::altitude || p.trigger_level >= s.stop.altitude_m) {
        refuse(
            fmt::format("parachutes (\"{}\" would open before the stop altitude, {}); set "
                        "[stop] altitude above its deployment",
                        p.name, format_si(s.stop.altitude_m, "m")));
      }
    }
    if (s.planet.shape == planet_shape::ellipsoid)
      refuse("ellipsoid (it flies over a sphere)");
    if (s.entry.frame == velocity_frame::relative)
      refuse("Earth-relative entry state (it flies over a non-rotating Earth)");
  }
}

std::string file_stem(const std::string& file_name) {
  return std::filesystem::path(file_name).stem().string();
}

scenario build(const context& c) {
  scenario s;
  s.source = c.file;
  const section top(c, "");
  s.name = top.text("name", "Freeflyer, 3 degree entry").value_or(file_stem(c.file));
  read_planet(c, s.planet);
  read_orbit(c, s);
  read_entry(c, s);
  read_stop(c, s.stop);
  read_vehicle_and_aero(c, s);
  read_atmosphere(c, s);
  read_integrator(c, s.integrator);
  read_events(c, s.events);
  read_output(c, s.output);
  read_parachutes(c, s);
  read_landing(c, s.landing);
  read_requirements(c, s.requirements);
  validate_across_tables(c, s);
  (void)parse_dispersions(c.root, c.file, s);  // checked here; montecarlo reads them
  return s;
}

}  // namespace

override_setting parse_override(std::string_view text) {
  const std::string example = "e.g. entry.flight_path_angle=\"-5 deg\"";
  const std::size_t equals = text.find('=');
  if (equals == std::string_view::npos) {
    throw input_error(
        fmt::format("--set {}: no '='; expected key=value, {}", quote(text), example));
  }
  const std::string_view key = trim(text.substr(0, equals));
  if (key.empty()) {
    throw input_error(fmt::format("--set {}: the key before '=' is empty; expected key=value, {}",
                                  quote(text), example));
  }
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    const std::string_view part =
        key.substr(start, dot == std::string_view::npos ? key.npos : dot - start);
    if (!is_bare_key(part)) {
      throw input_error(fmt::format(
          "--set {}: {} is not a key; expected names of letters, digits, '_' and '-' joined by "
          "dots, {}",
          quote(text), quote(key), example));
    }
    if (dot == std::string_view::npos)
      break;
    start = dot + 1;
  }
  return {.key = std::string(key), .value = std::string(text.substr(equals + 1))};
}

scenario parse_scenario(std::string_view toml_text, const std::string& file_name,
                        const std::vector<override_setting>& overrides,
                        const std::string& base_directory) {
  context c{.file = file_name, .base_directory = base_directory, .root = {}, .overridden = {}};
  try {
    c.root = toml::parse(toml_text, std::string_view(file_name));
  } catch (const toml::parse_error& e) {
    // file:line:column, as editors and compilers print it, then toml++'s own words.
    throw input_error(fmt::format("{}:{}:{}: {}", file_name, e.source().begin.line,
                                  e.source().begin.column, e.description()));
  }
  for (const override_setting& o : overrides)
    apply_override(c, o);
  check_schema(c);
  return build(c);
}

scenario read_scenario(const std::string& path, const std::vector<override_setting>& overrides) {
  namespace fs = std::filesystem;
  const source_location at{.file = path, .line = {}, .key = ""};
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status))
    throw located_error(at, "scenario file not found");
  if (fs::is_directory(status))
    throw located_error(at, "is a directory, not a scenario file");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw located_error(
        at, fmt::format("cannot open the scenario file for reading: {}", std::strerror(errno)));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad())
    throw located_error(at, "cannot read the scenario file");
  std::string base = fs::path(path).parent_path().string();
  if (base.empty())
    base = ".";
  return parse_scenario(text.str(), path, overrides, base);
}

}  // namespace reentry::io
