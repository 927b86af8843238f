// `reentry run SCENARIO.toml`: one trajectory with the modern engine (or the legacy one, by the
// scenario's [integrator] method).
#include <fmt/format.h>

#include <optional>
#include <string_view>

#include "app/cli_paths.hpp"
#include "app/command_registry.hpp"
#include "app/python_plotting.hpp"
#include "app/unit_system.hpp"
#include "core/entry/trajectory.hpp"
#include "io/map_output.hpp"
#include "io/output_path.hpp"
#include "io/scenario_file.hpp"
#include "io/streamed_file.hpp"
#include "io/trajectory_output.hpp"

namespace reentry::app {
namespace {

struct run_cli {
  std::string scenario_path;
  std::vector<std::string> set;
  std::string out;
  std::string plot;   // the standard figures, drawn by reentry_plot (app/python_plotting.hpp)
  std::string track;  // the ground track and its events, GeoJSON or KML (io/map_output.hpp)
  std::string units = "si";
  bool json = false;
};

int run_scenario(const run_cli& o) {
  std::vector<io::override_setting> overrides;
  for (const auto& text : o.set)
    overrides.push_back(io::parse_override(text));
  const io::scenario_input in = io::load_scenario(o.scenario_path, overrides);
  const std::vector<output_option> outputs{
      {"--out", o.out}, {"--plot", o.plot}, {"--track", o.track}};
  refuse_outputs_over_inputs(in, outputs);
  io::check_output_folder(o.plot, "--plot");  // drawn after the run
  std::FILE* const text = summary_stream("run", outputs, o.json);
  std::optional<io::map_format> track_format;
  if (!o.track.empty()) {
    track_format = io::map_format_of(o.track, "--track");
    io::check_mappable(in.s, "--track");
  }
  const scenario& s = in.s;
  const bool english = unit_system_named(o.units).english;
  // The rows are written as the run makes them (memory does not grow with the run's length), to
  // --out and, for the figures, to a CSV of their own in the same units (reentry_plot draws the
  // units the column names carry: kft and ft/s from an English CSV); without either, the run
  // keeps only what the summary needs.
  std::optional<io::streamed_file> out;
  std::optional<temporary_directory> plot_dir;
  std::optional<io::streamed_file> plot_csv;
  if (!o.out.empty()) {
    out.emplace(o.out);
    out->write(io::trajectory_csv_header(english));
  }
  if (!o.plot.empty()) {
    plot_dir.emplace();
    plot_csv.emplace(plot_dir->path() + "/trajectory.csv");
    plot_csv->write(io::trajectory_csv_header(english));
  }
  std::optional<io::map_file> track;
  std::vector<io::map_position> track_positions;
  if (track_format)
    track.emplace(o.track, *track_format, io::run_map_title(s));
  run_options options{.record_samples = out || plot_csv || track, .stream = {}};
  if (options.record_samples) {
    options.stream = [&](const trajectory_sample& row, std::string_view events) {
      if (track)
        track_positions.push_back(io::map_position_of(row));
      if (out)
        out->write(io::trajectory_csv_row(row, events, s, english));
      if (plot_csv)
        plot_csv->write(io::trajectory_csv_row(row, events, s, english));
    };
  }
  const trajectory_result r = run_trajectory(s, options);
  // The rows first: a run that ended early keeps every row it computed.
  if (out)
    out->finish();
  if (plot_csv)
    plot_csv->finish();
  if (track) {
    for (const io::map_feature& f : io::run_map_features(r, s, track_positions))
      track->add(f);
    track->finish();
  }
  if (o.json) {
    fmt::print(text, "{}\n", io::summary_json(r, s).dump(2));
  } else {
    fmt::print(text, "{}", io::summary_text(r, s, english));
    if (out)
      fmt::print(text, "  trajectory: {} rows written to {}\n", r.rows, o.out);
    if (track)
      fmt::print(text, "  track: {} positions written to {}\n", track_positions.size(), o.track);
  }
  if (plot_dir) {
    if (const int status =
            run_reentry_plot({"plot", plot_dir->path() + "/trajectory.csv", "-o", o.plot, "--title",
                              s.name.empty() ? s.source : s.name});
        status != 0)
      return status;
  }
  if (r.end == outcome::step_failure) {
    fmt::print(stderr, "reentry run: the run could not complete: {}\n", r.end_cause);
    return 1;
  }
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app, context& ctx) {
  auto o = std::make_shared<run_cli>();
  auto* cmd = app.add_subcommand("run", "Fly one scenario (a TOML file) and print its summary");
  cmd->add_option("SCENARIO", o->scenario_path, "the scenario file (docs/scenario.md)")
      ->required()
      ->check(file_name());
  cmd->add_option("--set", o->set, "override a key: --set entry.flight_path_angle=\"-5 deg\"");
  cmd->add_option("-o,--out", o->out, "write the trajectory CSV here ('-': to stdout)")
      ->check(file_name());
  cmd->add_option("--plot", o->plot,
                  "draw the standard figures to FILE.png or FILE.svg ('-': a PNG to stdout)")
      ->check(file_name());
  cmd->add_option("--track", o->track,
                  "write the ground track and its events to FILE.geojson or FILE.kml")
      ->check(file_name());
  add_units_option(cmd, o->units, "the summary, the CSV and the figures (JSON is SI)");
  cmd->add_flag("--json", o->json, "print the summary as one JSON object (SI)");
  cmd->callback([o, &ctx] { ctx.exit_code = run_scenario(*o); });
}

namespace {
const command_registration k_run_registration{"run", add_run_command};
}  // namespace

}  // namespace reentry::app
