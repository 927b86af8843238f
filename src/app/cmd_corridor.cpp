// `reentry corridor SCENARIO --vary KEY [--within FROM:TO] --max-load 4g ...`: the interval of a
// scenario key (usually the entry flight-path angle) in which the vehicle is captured and stays
// within every limit given (issue 5, "The entry corridor"; docs/design-tools.md).
#include <fmt/format.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli_paths.hpp"
#include "app/command_registry.hpp"
#include "app/report_support.hpp"
#include "app/unit_system.hpp"
#include "core/analysis/corridor.hpp"
#include "io/corridor_output.hpp"
#include "io/corridor_run.hpp"
#include "io/design_inputs.hpp"
#include "io/output_path.hpp"

namespace reentry::app {
namespace {

struct corridor_cli {
  std::string scenario_path;
  io::corridor_arguments arguments;
  std::size_t threads = 0;
  std::string units = "si";
  bool json = false;
  std::string report;  // the HTML report (docs/report.md)
  std::vector<std::string> argv;
};

int run_corridor(const corridor_cli& o) {
  const io::output_units units = io::output_units_named(o.units);
  io::corridor_setup setup = io::parse_corridor_arguments(o.arguments);
  // With the report on standard output (--report -), the table goes to stderr.
  std::FILE* const text = summary_stream("corridor", {{"--report", o.report}}, o.json);
  const io::scenario_source source(o.scenario_path, setup.overrides);
  refuse_outputs_over_inputs(source.input(), {{"--report", o.report}});
  io::check_output_folder(o.report, "--report");  // drawn after the search
  io::check_corridor_scenario(setup.request, source, o.scenario_path);
  const analysis::corridor_result r = io::run_corridor(source, setup.request, o.threads);
  const nlohmann::json result = io::corridor_json(setup.request, r);
  if (o.json)
    fmt::print("{}\n", result.dump(2));
  else
    fmt::print(text, "{}", io::corridor_text(setup.request, r, units));
  if (!o.report.empty()) {
    // (The page is drawn by reentry_plot from the --json object and what made it.)
    const nlohmann::json meta = report_metadata(o.argv, source.input().s, o.scenario_path, o.units);
    if (const int status = draw_report_page("corridor-report", result, meta, o.report); status != 0)
      return status;
    if (!o.json && o.report != "-")
      fmt::print(text, "corridor: report written to {}\n", o.report);
  }
  return 0;
}

}  // namespace

void add_corridor_command(CLI::App& app, context& ctx) {
  auto o = std::make_shared<corridor_cli>();
  auto* cmd = app.add_subcommand("corridor",
                                 "The interval of a key (e.g. the entry flight-path angle) that "
                                 "is captured and within the limits (docs/design-tools.md)");
  cmd->add_option("SCENARIO", o->scenario_path, "the scenario file (docs/scenario.md)")
      ->required()
      ->check(file_name());
  cmd->add_option("--vary", o->arguments.key, "the key to vary, e.g. entry.flight_path_angle")
      ->required();
  cmd->add_option("--within", o->arguments.within,
                  "FROM:TO, the search range (default for entry.flight_path_angle: "
                  "-0.5deg:-20deg); its FROM's unit is the unit of the results");
  cmd->add_option("--max-load", o->arguments.max_load,
                  "the peak sensed load limit in g: 4g or \"4 g\" (default: the scenario's "
                  "[requirements] max_load, if any)");
  cmd->add_option("--phase", o->arguments.phase,
                  "what the load limit judges: all (the entry, each parachute opening and the "
                  "touchdown; default) or entry (before the first deployment)");
  cmd->add_option("--max-heat-flux", o->arguments.max_heat_flux,
                  "the peak heat flux limit: \"500 kW/m2\", \"50 W/cm2\"");
  cmd->add_option("--max-heat-load", o->arguments.max_heat_load,
                  "the heat load limit: \"100 MJ/m2\"");
  cmd->add_option("--tolerance", o->arguments.tolerance,
                  "bisect each bound to within this, in the key's unit (default 0.001)");
  cmd->add_option("--points", o->arguments.points, "points of the coarse scan (default 41)")
      ->check(CLI::Range(std::size_t{2}, std::size_t{100000}));
  cmd->add_option("--threads", o->threads, "threads (default: one per hardware thread)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1024}));
  cmd->add_option("--set", o->arguments.set, "override a key: --set vehicle.mass=\"20 kg\"");
  add_units_option(cmd, o->units, "the heat flux and heat load of the table (JSON is SI)");
  cmd->add_flag("--json", o->json, "print the result as one JSON object (SI)");
  cmd->add_option("--report", o->report,
                  "write a self-contained HTML report: the corridor and its bounds, every "
                  "scanned value, the results against the key with the limits ('-': to stdout; "
                  "docs/report.md)")
      ->check(file_name());
  cmd->callback([o, &ctx] {
    o->argv = ctx.argv;
    ctx.exit_code = run_corridor(*o);
  });
}

namespace {
const command_registration k_corridor_registration{"corridor", add_corridor_command};
}  // namespace

}  // namespace reentry::app
