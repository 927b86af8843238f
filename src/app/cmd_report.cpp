// `reentry report SCENARIO -o report.html [--units si|english]`: one run as one self-contained
// HTML page that a browser opens offline (docs/report.md): what made it (version, revision, date,
// command), the inputs as resolved, the key results by phase with the load requirement's verdict,
// the figures (embedded PNG, each with its alt text) and the events. The page is drawn by
// reentry_plot; this side hands it the run's CSV and summary and what Python cannot know.
#include <fmt/format.h>

#include "app/cli_paths.hpp"
#include "app/command_registry.hpp"
#include "app/python_plotting.hpp"
#include "app/report_support.hpp"
#include "app/unit_system.hpp"
#include "core/entry/trajectory.hpp"
#include "io/output_file.hpp"
#include "io/output_path.hpp"
#include "io/scenario_file.hpp"
#include "io/standard_output.hpp"
#include "io/trajectory_output.hpp"

namespace reentry::app {
namespace {

struct report_cli {
  std::string scenario_path;
  std::vector<std::string> set;
  std::string out;
  std::string units = "si";
};

int make_report(const report_cli& o, const std::vector<std::string>& argv) {
  const unit_system units = unit_system_named(o.units);
  std::vector<io::override_setting> overrides;
  for (const auto& text : o.set)
    overrides.push_back(io::parse_override(text));
  const io::scenario_input in = io::load_scenario(o.scenario_path, overrides);
  refuse_outputs_over_inputs(in, {{"-o", o.out}});
  io::check_output_folder(o.out, "-o");  // drawn after the run
  const scenario& s = in.s;
  const trajectory_result r = run_trajectory(s);
  const temporary_directory dir;
  const std::string csv = dir.path() + "/trajectory.csv";
  const std::string summary = dir.path() + "/summary.json";
  const std::string meta = dir.path() + "/meta.json";
  io::write_file_atomically(csv, io::trajectory_csv(r, s, units.english));
  io::write_file_atomically(summary, io::summary_json(r, s).dump(2));
  io::write_file_atomically(meta, report_metadata(argv, s, o.scenario_path, o.units).dump(2));
  const int status =
      run_reentry_plot({"report", "--csv", csv, "--summary", summary, "--meta", meta, "-o", o.out});
  if (status != 0)
    return status;
  // With the page on standard output (-o -), the line about it goes to stderr.
  fmt::print(io::is_standard_output(o.out) ? stderr : stdout, "report: {} ({} rows, outcome {})\n",
             o.out, r.samples.size(), to_string(r.end));
  if (r.end == outcome::step_failure) {
    fmt::print(stderr, "reentry report: the run could not complete: {}\n", r.end_cause);
    return 1;
  }
  return 0;
}

}  // namespace

void add_report_command(CLI::App& app, context& ctx) {
  auto o = std::make_shared<report_cli>();
  auto* cmd = app.add_subcommand(
      "report",
      "Fly one scenario and write a self-contained HTML report: inputs, results by phase, "
      "figures, events (docs/report.md; a Monte Carlo's: reentry montecarlo --report)");
  cmd->add_option("SCENARIO", o->scenario_path, "the scenario file (docs/scenario.md)")
      ->required()
      ->check(file_name());
  cmd->add_option("--set", o->set, "override a key: --set entry.flight_path_angle=\"-5 deg\"");
  cmd->add_option("-o,--out", o->out, "the HTML file to write")->required()->check(file_name());
  cmd->add_option("--units", o->units,
                  "the units of the report's tables and figures: si (default) or english");
  cmd->callback([o, &ctx] { ctx.exit_code = make_report(*o, ctx.argv); });
}

namespace {
const command_registration k_report_registration{"report", add_report_command};
}  // namespace

}  // namespace reentry::app
