// `reentry orbit SCENARIO --at T[,T...]`: the scenario's [orbit] (elements at an epoch, or a TLE)
// propagated to the times asked, before any burn (docs/orbit.md).
#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/cli_paths.hpp"
#include "app/command_registry.hpp"
#include "app/unit_system.hpp"
#include "core/error.hpp"
#include "core/orbit/orbit_propagation.hpp"
#include "io/orbit_output.hpp"
#include "io/scenario_file.hpp"

namespace reentry::app {
namespace {

struct orbit_cli {
  std::string scenario_path;
  std::vector<std::string> set;
  std::string at;
  std::string frame = "teme";
  std::string units = "si";
  bool json = false;
};

int run_orbit(const orbit_cli& o) {
  const io::output_units units = io::output_units_named(o.units);
  std::vector<io::override_setting> overrides;
  for (const auto& text : o.set)
    overrides.push_back(io::parse_override(text));
  const io::scenario_input in =
      io::load_scenario(o.scenario_path, overrides, validation_scope::orbit);
  const scenario& s = in.s;
  if (!s.orbit || !s.orbit->placed()) {
    throw input_error(fmt::format(
        "{}: reentry orbit propagates an [orbit] given by elements at an epoch (inclination, "
        "raan, epoch, true_anomaly, ...) or by a TLE (tle, tle_file); {}",
        o.scenario_path,
        s.orbit ? "this one has only apogee and perigee (the thesis's apogee burn: reentry deorbit)"
                : "the scenario has no [orbit]"));
  }
  const orbit_propagator propagator(s);
  const std::vector<double> times = io::parse_orbit_times(o.at, propagator.epoch_unix_s(), "--at");
  const state_frame frame = o.frame == "gcrf"   ? state_frame::gcrf
                            : o.frame == "itrf" ? state_frame::itrf
                                                : state_frame::teme;
  std::vector<orbit_state> rows;
  std::string failure;
  for (const double t : times) {
    try {
      rows.push_back(propagator.at(t, frame));
    } catch (const propagation_error& e) {
      failure = o.scenario_path + ": [orbit]: " + e.what();  // the orbit that gives no state
      break;
    }
  }
  // The rows before a failure are printed, then the reason (exit 1: the propagation could not
  // complete).
  if (o.json)
    fmt::print("{}\n", io::orbit_json(rows).dump(2));
  else
    fmt::print("{}",
               io::orbit_text(s.name.empty() ? s.source : s.name, propagator, frame, rows, units));
  if (!failure.empty()) {
    std::fflush(stdout);
    fmt::print(stderr, "reentry: error: {}\n", failure);
    return 1;
  }
  return 0;
}

}  // namespace

void add_orbit_command(CLI::App& app, context& ctx) {
  auto opt = std::make_shared<orbit_cli>();
  auto* cmd = app.add_subcommand(
      "orbit",
      "Propagate the scenario's [orbit] (elements at an epoch, or a TLE by SGP4) to the given "
      "times, before any burn");
  cmd->add_option("SCENARIO", opt->scenario_path,
                  "the scenario file: [orbit] and [planet] are read (docs/orbit.md)")
      ->required()
      ->check(file_name());
  cmd->add_option("--at", opt->at,
                  "times: durations after the epoch (\"90 min\") or UTC times, comma-separated")
      ->required();
  cmd->add_option("--frame", opt->frame,
                  "frame of the state: teme (default), gcrf, or itrf (Earth-fixed PEF)")
      ->check(CLI::IsMember({"teme", "gcrf", "itrf"}));
  cmd->add_option("--set", opt->set, "override a key: --set orbit.true_anomaly=\"10 deg\"");
  add_units_option(cmd, opt->units, "the table: km and km/s or nmi and ft/s (JSON is SI)");
  cmd->add_flag("--json", opt->json, "print {\"rows\": [...]} (SI, angles in degrees)");
  cmd->callback([opt, &ctx] { ctx.exit_code = run_orbit(*opt); });
}

namespace {
const command_registration k_orbit_registration{"orbit", add_orbit_command};
}  // namespace

}  // namespace reentry::app
