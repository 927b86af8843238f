// The Python module `reentry` (its native part, reentry._reentry; docs/python.md). It binds the
// public API of core and io and does no physics (DESIGN.md): units are parsed by io, runs are
// made by core, summaries are io's own JSON converted to Python objects. The GIL is released
// while C++ computes; trajectory columns are handed to numpy as buffers owned by the arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>
#include "io/deorbit_output.hpp"

#include "core/constants.hpp"
#include "core/entry/scenario.hpp"
#include "core/entry/trajectory.hpp"
#include "core/error.hpp"
#include "core/orbit/deorbit.hpp"
#include "core/units.hpp"
#include "io/atmosphere_factory.hpp"
#include "io/deorbit_output.hpp"
#include "io/quantity.hpp"
#include "io/scenario_file.hpp"
#include "io/trajectory_output.hpp"

namespace py = pybind11;

namespace reentry::python {
namespace {

// ---------------------------------------------------------------------------------------------
// Conversions

// io's JSON as Python objects; a non-finite number becomes None, as nlohmann's dump writes null.
py::object to_python(const nlohmann::json& j) {
  using t = nlohmann::json::value_t;
  switch (j.type()) {
    case t::boolean:
      return py::bool_(j.get<bool>());
    case t::number_integer:
      return py::int_(j.get<std::int64_t>());
    case t::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case t::number_float: {
      const double v = j.get<double>();
      return std::isfinite(v) ? py::object(py::float_(v)) : py::object(py::none());
    }
    case t::string:
      return py::str(j.get_ref<const std::string&>());
    case t::array: {
      py::list out;
      for (const auto& e : j)
        out.append(to_python(e));
      return out;
    }
    case t::object: {
      py::dict out;
      for (const auto& [k, v] : j.items())
        out[py::str(k)] = to_python(v);
      return out;
    }
    default:
      return py::none();
  }
}

// A numpy array that owns `values` (moved into a capsule): no copy, no Python loop.
py::array_t<double> owning_array(std::vector<double>&& values) {
  auto* heap = new std::vector<double>(std::move(values));
  py::capsule owner(heap, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  return py::array_t<double>(static_cast<py::ssize_t>(heap->size()), heap->data(), owner);
}

// A quantity defined at some points only: a plain array where defined everywhere, a
// numpy.ma.MaskedArray (masked where undefined, 0 under the mask; never NaN) where defined at some,
// and None where defined nowhere (the caller leaves the key out).
py::object optional_column(const std::vector<std::optional<double>>& values) {
  std::vector<double> data(values.size(), 0.0);
  std::vector<bool> defined(values.size(), false);
  std::size_t count = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (values[i]) {
      data[i] = *values[i];
      defined[i] = true;
      ++count;
    }
  }
  if (count == 0 && !values.empty())
    return py::none();
  py::array_t<double> array = owning_array(std::move(data));
  if (count == values.size())
    return array;
  py::array_t<bool> mask(static_cast<py::ssize_t>(values.size()));
  auto m = mask.mutable_unchecked<1>();
  for (std::size_t i = 0; i < values.size(); ++i)
    m(static_cast<py::ssize_t>(i)) = !defined[i];
  return py::module_::import("numpy.ma").attr("masked_array")(array, py::arg("mask") = mask);
}

// The text a `--set key=value` would carry for a Python value: a str as typed, a bool as TOML's
// true/false, a number as its repr (so 1e-10 stays a TOML float).
std::string override_text(const py::handle& value) {
  if (py::isinstance<py::str>(value))
    return value.cast<std::string>();
  if (py::isinstance<py::bool_>(value))
    return value.cast<bool>() ? "true" : "false";
  return py::repr(value).cast<std::string>();
}

std::vector<io::override_setting> overrides_from(const std::optional<py::dict>& set) {
  std::vector<io::override_setting> out;
  if (!set)
    return out;
  for (const auto& [key, value] : *set) {
    // The same parser as --set, so a bad key is refused with the CLI's message.
    out.push_back(
        io::parse_override(py::str(key).cast<std::string>() + "=" + override_text(value)));
  }
  return out;
}

// A dimensioned input: a str with its unit ("171 nmi"), parsed by io and named as the CLI's
// option names it (so the message is the CLI's), or a number already in SI.
double quantity_from(const py::handle& value, io::dimension expected, const char* what) {
  if (py::isinstance<py::str>(value))
    return io::parse_quantity(value.cast<std::string>(), expected, what);
  return value.cast<double>();
}

// ---------------------------------------------------------------------------------------------
// Scenarios

// A validated scenario with what it was read from, so that run(..., set=...) can apply overrides
// before validation exactly as `reentry run --set` does.
struct scenario_handle {
  std::optional<std::string> path;  // read from this file, or
  std::string toml_text;            // from this text
  std::string file_name;
  std::string base_directory = ".";
  scenario parsed;

  [[nodiscard]] scenario with(const std::vector<io::override_setting>& overrides) const {
    if (overrides.empty())
      return parsed;
    if (path)
      return io::read_scenario(*path, overrides);
    return io::parse_scenario(toml_text, file_name, overrides, base_directory);
  }
};

scenario_handle scenario_from_file(const std::string& path) {
  scenario_handle h{.path = path, .toml_text = {}, .file_name = path};
  h.parsed = io::read_scenario(path);
  return h;
}

scenario_handle scenario_from_toml(const std::string& text, const std::string& name,
                                   const std::string& base_directory) {
  scenario_handle h{
      .path = std::nullopt, .toml_text = text, .file_name = name, .base_directory = base_directory};
  h.parsed = io::parse_scenario(text, name, {}, base_directory);
  return h;
}

// ---------------------------------------------------------------------------------------------
// Runs

// One column per numeric CSV column (io::trajectory_csv, SI header), in its order; `mach` and
// `event` are handled apart, and `altitude_kind` (one word for the whole run) is the result's
// summary field of that name.
struct column {
  const char* name;
  double (*get)(const trajectory_sample&);
};
constexpr double to_deg = 1.0 / units::deg;
const column k_columns[] = {
    {"time_s", [](const trajectory_sample& s) { return s.time_s; }},
    {"altitude_m", [](const trajectory_sample& s) { return s.altitude_m; }},
    {"velocity_m_s", [](const trajectory_sample& s) { return s.velocity_m_s; }},
    {"relative_velocity_m_s", [](const trajectory_sample& s) { return s.relative_velocity_m_s; }},
    {"flight_path_angle_deg",
     [](const trajectory_sample& s) { return s.flight_path_angle_rad * to_deg; }},
    {"inertial_flight_path_angle_deg",
     [](const trajectory_sample& s) { return s.inertial_flight_path_angle_rad * to_deg; }},
    {"heading_deg", [](const trajectory_sample& s) { return s.heading_rad * to_deg; }},
    {"latitude_deg", [](const trajectory_sample& s) { return s.latitude_rad * to_deg; }},
    {"longitude_deg", [](const trajectory_sample& s) { return s.longitude_rad * to_deg; }},
    {"downrange_m", [](const trajectory_sample& s) { return s.downrange_m; }},
    {"crossrange_m", [](const trajectory_sample& s) { return s.crossrange_m; }},
    {"density_kg_m3", [](const trajectory_sample& s) { return s.density_kg_m3; }},
    {"dynamic_pressure_pa", [](const trajectory_sample& s) { return s.dynamic_pressure_pa; }},
    {"load_g", [](const trajectory_sample& s) { return s.load_g; }},
    {"load_thesis_g", [](const trajectory_sample& s) { return s.load_thesis_g; }},
    {"heat_flux_w_m2", [](const trajectory_sample& s) { return s.heat_flux_w_m2; }},
    {"heat_load_j_m2", [](const trajectory_sample& s) { return s.heat_load_j_m2; }},
    {"cl", [](const trajectory_sample& s) { return s.lift_coefficient; }},
    {"cd", [](const trajectory_sample& s) { return s.drag_coefficient; }},
    {"bank_deg", [](const trajectory_sample& s) { return s.bank_rad * to_deg; }},
    {"parachute_drag_area_m2", [](const trajectory_sample& s) { return s.parachute_drag_area_m2; }},
};

// A finished run: the core's result, its scenario, and the Python views made once.
struct run_output {
  trajectory_result trajectory;
  scenario scn;
  py::dict summary;
  py::dict columns;  // name -> numpy array, in CSV order (mach where it is defined)
  py::list event;    // per row: the names of the events at that row, ';'-joined, or ""
};

std::shared_ptr<run_output> run(const py::object& what, const std::optional<py::dict>& set) {
  const std::vector<io::override_setting> overrides = overrides_from(set);
  auto out = std::make_shared<run_output>();
  std::optional<scenario_handle> handle;
  std::optional<std::string> path;
  if (py::isinstance<scenario_handle>(what))
    handle = what.cast<scenario_handle>();
  else
    path = py::str(py::module_::import("os").attr("fspath")(what)).cast<std::string>();

  std::vector<std::vector<double>> values(std::size(k_columns));
  std::vector<std::optional<double>> mach;
  nlohmann::json summary;
  {
    py::gil_scoped_release release;
    out->scn = handle ? handle->with(overrides) : io::read_scenario(*path, overrides);
    out->trajectory = run_trajectory(out->scn);
    summary = io::summary_json(out->trajectory, out->scn);
    const auto& samples = out->trajectory.samples;
    for (std::size_t c = 0; c < std::size(k_columns); ++c) {
      values[c].reserve(samples.size());
      for (const auto& s : samples)
        values[c].push_back(k_columns[c].get(s));
    }
    mach.reserve(samples.size());
    for (const auto& s : samples)
      mach.push_back(s.mach);
  }
  out->summary = to_python(summary).cast<py::dict>();
  for (std::size_t c = 0; c < std::size(k_columns); ++c) {
    out->columns[k_columns[c].name] = owning_array(std::move(values[c]));
    if (std::string_view(k_columns[c].name) == "density_kg_m3") {
      if (py::object m = optional_column(mach); !m.is_none())
        out->columns["mach"] = m;
    }
  }
  // The event column as the CSV writes it.
  std::vector<std::string> names(out->trajectory.samples.size());
  {
    std::size_t i = 0;
    for (const auto& e : out->trajectory.events) {
      while (i < names.size() && out->trajectory.samples[i].time_s < e.state.time_s)
        ++i;
      for (std::size_t k = i;
           k < names.size() && out->trajectory.samples[k].time_s == e.state.time_s; ++k)
        names[k] += (names[k].empty() ? "" : ";") + e.name;
    }
  }
  for (auto& n : names)
    out->event.append(py::str(n));
  return out;
}

// ---------------------------------------------------------------------------------------------
// Atmosphere and deorbit

py::dict atmosphere(const std::string& model, const py::object& altitudes, const std::string& table,
                    const std::optional<py::object>& surface_density,
                    const std::optional<py::object>& scale_height) {
  using io::dimensions::length;
  std::vector<double> zs;
  if (py::isinstance<py::str>(altitudes)) {
    zs.push_back(io::parse_quantity(altitudes.cast<std::string>(), length, "--at"));
  } else if (py::isinstance<py::array>(altitudes) &&
             py::array(altitudes.cast<py::array>()).dtype().kind() != 'O' &&
             py::array(altitudes.cast<py::array>()).dtype().kind() != 'U') {
    const auto a =
        py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(altitudes);
    zs.assign(a.data(), a.data() + a.size());
  } else if (py::isinstance<py::sequence>(altitudes) || py::isinstance<py::array>(altitudes)) {
    for (const auto& a : altitudes)
      zs.push_back(quantity_from(a, length, "--at"));
  } else {
    zs.push_back(altitudes.cast<double>());
  }
  io::atmosphere_options options{.model = model, .table_file = table};
  if (surface_density) {
    options.surface_density_kg_m3 =
        quantity_from(*surface_density, io::dimensions::density, "--surface-density");
  }
  if (scale_height)
    options.scale_height_m = quantity_from(*scale_height, length, "--scale-height");

  std::vector<double> density;
  std::vector<std::optional<double>> temperature, pressure, sound;
  atmosphere_ptr m;
  {
    py::gil_scoped_release release;
    m = io::make_atmosphere(options);
    for (double z : zs) {
      const auto s = m->sample(z);
      density.push_back(s.density_kg_m3);
      temperature.push_back(s.temperature_k);
      pressure.push_back(s.pressure_pa);
      sound.push_back(s.speed_of_sound_m_s);
    }
  }
  py::dict out;
  const auto range = m->valid_range();
  out["model"] = m->name();
  out["valid_from_m"] = range.lower_m;
  out["valid_to_m"] = range.upper_m;
  out["altitude_m"] = owning_array(std::move(zs));
  out["density_kg_m3"] = owning_array(std::move(density));
  const std::pair<const char*, const std::vector<std::optional<double>>*> optional_keys[] = {
      {"temperature_k", &temperature}, {"pressure_pa", &pressure}, {"speed_of_sound_m_s", &sound}};
  for (const auto& [key, column] : optional_keys) {
    if (py::object v = optional_column(*column); !v.is_none())
      out[key] = v;
  }
  return out;
}

py::dict deorbit(const py::object& apogee, const py::object& perigee,
                 const py::object& entry_altitude, const py::object& flight_path_angle,
                 const std::optional<py::object>& entry_velocity, const std::string& constants) {
  using namespace io::dimensions;
  const constant_set c = constant_set_named(constants);
  deorbit_input in{.apogee_altitude_m = quantity_from(apogee, length, "--apogee"),
                   .perigee_altitude_m = quantity_from(perigee, length, "--perigee"),
                   .entry_altitude_m = quantity_from(entry_altitude, length, "--entry-altitude"),
                   .entry_flight_path_angle_rad =
                       quantity_from(flight_path_angle, angle, "--flight-path-angle")};
  if (entry_velocity && !entry_velocity->is_none())
    in.forced_entry_velocity_m_s = quantity_from(*entry_velocity, velocity, "--entry-velocity");
  deorbit_result r;
  {
    py::gil_scoped_release release;
    r = solve_deorbit(in, c);
  }
  // The keys of `reentry deorbit --json` (SI).
  return to_python(io::deorbit_json(r, c)).cast<py::dict>();
}

}  // namespace
}  // namespace reentry::python

PYBIND11_MODULE(_reentry, m) {
  using namespace reentry::python;
  m.doc() = "reentry's native module (use the package `reentry`; docs/python.md)";
  py::register_exception<reentry::input_error>(m, "InputError", PyExc_ValueError);

  py::class_<scenario_handle>(m, "Scenario", "A validated scenario (docs/scenario.md)")
      .def_static("from_file", &scenario_from_file, py::arg("path"),
                  "Reads and validates a scenario file")
      .def_static("from_toml", &scenario_from_toml, py::arg("text"), py::arg("name") = "<scenario>",
                  py::arg("base_directory") = ".",
                  "Parses and validates scenario TOML text; `name` is used in messages")
      .def_property_readonly("name", [](const scenario_handle& h) { return h.parsed.name; })
      .def_property_readonly("source", [](const scenario_handle& h) { return h.file_name; })
      .def_property_readonly("toml", [](const scenario_handle& h) { return h.toml_text; })
      .def_property_readonly("path", [](const scenario_handle& h) { return h.path; })
      .def("__repr__", [](const scenario_handle& h) {
        return "<reentry.Scenario " + (h.parsed.name.empty() ? h.file_name : h.parsed.name) + ">";
      });

  py::class_<run_output, std::shared_ptr<run_output>>(m, "RunOutput")
      .def_readonly("summary", &run_output::summary)
      .def_readonly("columns", &run_output::columns)
      .def_readonly("event", &run_output::event)
      .def(
          "csv",
          [](const run_output& r, bool english) {
            return reentry::io::trajectory_csv(r.trajectory, english);
          },
          py::arg("english") = false, "The trajectory CSV text, as `reentry run --out` writes it")
      .def(
          "summary_text",
          [](const run_output& r, bool english) {
            return reentry::io::summary_text(r.trajectory, r.scn, english);
          },
          py::arg("english") = false);

  m.def("run", &run, py::arg("scenario"), py::arg("set") = std::nullopt);
  m.def("atmosphere", &atmosphere, py::arg("model"), py::arg("altitudes"), py::arg("table") = "",
        py::arg("surface_density") = std::nullopt, py::arg("scale_height") = std::nullopt);
  m.def("deorbit", &deorbit, py::arg("apogee"), py::arg("perigee"), py::arg("entry_altitude"),
        py::arg("flight_path_angle"), py::arg("entry_velocity") = std::nullopt,
        py::arg("constants") = "wgs84");
}
