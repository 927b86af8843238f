// `reentry montecarlo SCENARIO --samples N --seed S`: the scenario's [dispersions] sampled N times
// on every core (and under mpirun, on every process), rows streamed in sample order, and a
// summary (docs/montecarlo.md). Sample i is a pure function of (seed, i): the same seed gives the
// same rows on any number of threads or processes, and --replay i flies sample i alone.
#include <fmt/format.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli_paths.hpp"
#include "app/command_registry.hpp"
#include "app/design_tool_support.hpp"
#include "app/montecarlo_mpi.hpp"
#include "app/python_plotting.hpp"
#include "app/report_support.hpp"
#include "app/site_option.hpp"
#include "app/unit_system.hpp"
#include "core/analysis/footprint.hpp"
#include "core/analysis/montecarlo.hpp"
#include "core/analysis/montecarlo_summary.hpp"
#include "core/error.hpp"
#include "core/number_text.hpp"
#include "core/units.hpp"
#include "io/counts.hpp"
#include "io/map_output.hpp"
#include "io/montecarlo_output.hpp"
#include "io/montecarlo_run.hpp"
#include "io/ordered_runner.hpp"
#include "io/output_file.hpp"
#include "io/output_path.hpp"
#include "io/scenario_file.hpp"
#include "io/standard_output.hpp"
#include "io/trajectory_output.hpp"

namespace reentry::app {
namespace {

struct montecarlo_cli {
  std::string scenario_path;
  // As typed: checked by io::parse_count, the same rule as Python's (no wrap of "-1").
  std::string samples_text;
  std::string seed_text = "1";
  std::string replay_text;
  std::size_t samples = 0;
  std::uint64_t seed = 1;
  unsigned threads = 0;
  std::string out;
  std::string track;  // landing points and the 3-sigma ellipse (with --replay: the sample's track)
  std::string units = "si";
  bool json = false;
  std::string max_load;
  std::string max_heat_flux;
  std::string max_heat_load;
  std::optional<std::uint64_t> replay;
  std::vector<std::string> set;
  std::string site;    // LAT,LON in degrees, as `reentry target --site`
  std::string report;  // the HTML report (docs/report.md)
  std::vector<std::string> argv;
};

int replay(const montecarlo_cli& o, const analysis::dispersion_plan& plan, std::FILE* text) {
  const bool english = io::output_units_named(o.units).english;
  std::vector<double> inputs;
  const trajectory_result r = analysis::replay_sample(plan, o.seed, *o.replay, inputs);
  if (!o.out.empty())
    io::write_file_atomically(o.out, io::trajectory_csv(r, plan.nominal, english));
  if (!o.track.empty())
    io::write_run_map(o.track, io::map_format_of(o.track, "--track"),
                      fmt::format("sample {} of seed {}", *o.replay, o.seed), r, plan.nominal);
  // With --site, the sample's miss as its row has it (the sample's own value, from
  // analysis::run_sample: empty for a sample that did not land).
  std::optional<double> site_miss;
  if (plan.site) {
    const double miss = analysis::run_sample(plan, o.seed, *o.replay).site_miss_m;
    if (!std::isnan(miss))
      site_miss = miss;
  }
  if (o.json) {
    nlohmann::json j = io::montecarlo_replay_json(r, plan, o.seed, *o.replay, inputs);
    if (plan.site)
      j["site_miss_m"] = site_miss ? nlohmann::json(*site_miss) : nlohmann::json(nullptr);
    fmt::print(text, "{}\n", j.dump(2));
  } else {
    fmt::print(text, "Sample {} of seed {}:\n", *o.replay, o.seed);
    for (std::size_t k = 0; k < inputs.size(); ++k)
      fmt::print(text, "  {:<34} {}\n", analysis::value_column(plan.dispersions[k]),
                 number_text(analysis::column_value(plan.dispersions[k], inputs[k])));
    if (plan.site) {
      fmt::print(text, "  {:<34} {}\n", io::montecarlo_site_column,
                 site_miss ? number_text(*site_miss) : "none (did not land)");
    }
    fmt::print(text, "{}", io::summary_text(r, plan.nominal, english));
    if (!o.out.empty())
      fmt::print(text, "  trajectory: {} rows written to {}\n", r.samples.size(), o.out);
  }
  return r.end == outcome::step_failure ? 1 : 0;
}

// The Monte Carlo's HTML report (docs/report.md), drawn by reentry_plot from the per-sample CSV,
// the summary and what made it.
int write_montecarlo_report(const montecarlo_cli& o, const std::string& csv,
                            const nlohmann::json& summary, const scenario& nominal) {
  return draw_report_page("montecarlo-report", summary,
                          report_metadata(o.argv, nominal, o.scenario_path, o.units), o.report,
                          {"--csv", csv});
}

int run_montecarlo(montecarlo_cli o) {
  const io::output_units units = io::output_units_named(o.units);
  o.seed = io::parse_count(o.seed_text, "--seed", 0, io::max_seed);
  if (!o.replay_text.empty())
    o.replay = io::parse_count(o.replay_text, "--replay", 0, io::max_seed);
  if (!o.samples_text.empty())
    o.samples = io::parse_count(o.samples_text, "--samples", 1, io::max_samples);
  std::vector<io::override_setting> overrides;
  for (const auto& text : o.set)
    overrides.push_back(io::parse_override(text));
  io::scenario_input in = io::load_scenario(o.scenario_path, overrides);
  const std::vector<output_option> outputs{
      {"--out", o.out}, {"--track", o.track}, {"--report", o.report}};
  refuse_outputs_over_inputs(in, outputs);
  std::FILE* const text = summary_stream("montecarlo", outputs, o.json);
  if (!o.report.empty() && !o.replay_text.empty())
    throw input_error(
        "--report: a report is of the whole Monte Carlo; with --replay i, use "
        "reentry report with the sample's inputs");
  if (!o.report.empty() && io::is_standard_output(o.out))
    throw input_error(
        "--report reads the samples' rows back from their file: with --out - they go to standard "
        "output instead; give --out a file name, or leave it out");
  io::check_output_folder(o.report, "--report");  // drawn after every sample
  // The report reads the per-sample CSV: without --out, it goes to a temporary folder.
  std::optional<temporary_directory> report_dir;
  const bool rows_asked = !o.out.empty();
  if (!o.report.empty() && o.out.empty()) {
    report_dir.emplace();
    o.out = report_dir->path() + "/samples.csv";
  }
  std::optional<io::map_format> track_format;
  if (!o.track.empty()) {
    track_format = io::map_format_of(o.track, "--track");
    io::check_mappable(in.s, "--track");
  }
  std::optional<site_point> site;
  if (!o.site.empty())
    site = parse_site(o.site);
  analysis::dispersion_plan plan = analysis::make_plan(std::move(in.s), std::move(in.dispersions));
  if (site)
    plan.site =
        analysis::landing_site{site->latitude_deg * units::deg, site->longitude_deg * units::deg};
  const analysis::limits limits =
      io::parse_montecarlo_limits(o.max_load, o.max_heat_flux, o.max_heat_load, plan.nominal);
  if (o.replay)
    return replay(o, plan, text);
  if (o.samples == 0)
    throw input_error("--samples: give the number of samples, e.g. --samples 1000");

  const mpi_session mpi;  // a no-op outside mpirun
  const stop_on_signals signals;
  const bool root = mpi.rank() == 0;
  io::montecarlo_run_info info{
      .scenario = o.scenario_path,
      .seed = o.seed,
      .requested = o.samples,
      .interrupted = false,
      .threads = io::resolve_threads(o.threads ? o.threads : mpi.default_threads()),
      .processes = mpi.size()};
  progress_bar progress("samples", o.samples, root);
  std::size_t finished = 0;
  // The landing points streamed in sample order, the site and the ellipse at the end
  // (io::montecarlo_map).
  std::optional<io::montecarlo_map> track;
  if (track_format && root)
    track.emplace(o.track, *track_format, o.scenario_path);
  const std::unique_ptr<analysis::summary_accumulator> summary = io::run_montecarlo(
      plan,
      {.seed = o.seed,
       .samples = o.samples,
       .threads = info.threads,
       .limits = limits,
       .out = o.out,
       .stop = &stop_on_signals::flag(),
       .summarize = root,
       .units = units},
      [&](const analysis::sample_result& r) {
        progress.update(++finished);
        if (track)
          track->add(r);
      },
      [&](std::size_t count, unsigned threads, std::atomic<bool>& stop, const auto& compute,
          const auto& emit) {
        run_distributed(mpi, count, threads, stop, compute, emit, plan.dispersions.size());
      });
  progress.finish();
  if (!root)
    return 0;
  info.interrupted = summary->finished() < o.samples;
  std::optional<analysis::footprint_ellipse> ellipse;
  if (track)
    ellipse = track->finish(*summary, plan);
  const nlohmann::json summary_json = io::montecarlo_summary_json(*summary, plan, info);
  if (o.json) {
    fmt::print(text, "{}\n", summary_json.dump(2));
  } else {
    fmt::print(text, "{}", io::montecarlo_summary_text(*summary, plan, info, units));
    if (rows_asked)
      fmt::print(text, "  rows: {} written to {}\n", summary->finished(), o.out);
    if (track)
      fmt::print(text, "  track: {} landing points{}{} written to {}\n",
                 summary->footprint().count(), plan.site ? ", the site" : "",
                 ellipse ? " and their 3-sigma ellipse" : " (under 3: no ellipse)", o.track);
  }
  if (!o.report.empty()) {
    if (const int status = write_montecarlo_report(o, o.out, summary_json, plan.nominal);
        status != 0)
      return status;
    if (!o.json && o.report != "-")
      fmt::print(text, "  report: {}\n", o.report);
  }
  if (info.interrupted) {
    fmt::print(
        stderr, "reentry montecarlo: interrupted: {} of {} samples finished (samples 0 to {})\n",
        summary->finished(), o.samples, summary->finished() == 0 ? 0 : summary->finished() - 1);
    return 1;
  }
  return 0;
}

}  // namespace

void add_montecarlo_command(CLI::App& app, context& ctx) {
  auto o = std::make_shared<montecarlo_cli>();
  auto* cmd = app.add_subcommand("montecarlo",
                                 "Sample the scenario's [dispersions] and summarize the results");
  cmd->add_option("SCENARIO", o->scenario_path, "the scenario file (docs/montecarlo.md)")
      ->required()
      ->check(file_name());
  cmd->add_option("--samples", o->samples_text, "the number of samples (1 to 10^9)");
  cmd->add_option("--seed", o->seed_text, "the master seed, 0 to 2^64 - 1 (default 1)");
  cmd->add_option("--threads", o->threads, "threads per process (default: every core)")
      ->check(CLI::Range(1u, 1024u));
  cmd->add_option("-o,--out", o->out,
                  "write the per-sample CSV here (with --replay: the sample's trajectory)")
      ->check(file_name());
  cmd->add_option("--track", o->track,
                  "write the landing points and their 3-sigma ellipse to FILE.geojson or "
                  "FILE.kml (with --replay: the sample's ground track)")
      ->check(file_name());
  add_units_option(cmd, o->units,
                   "the summary and the CSV (with --replay: the sample's); JSON is SI");
  cmd->add_flag("--json", o->json, "print the summary as one JSON object (SI)");
  cmd->add_option("--max-load", o->max_load,
                  "a sensed-load limit, e.g. 4g (default: the scenario's [requirements] "
                  "max_load, if any)");
  cmd->add_option("--max-heat-flux", o->max_heat_flux, "a heat-flux limit, e.g. \"100 kW/m2\"");
  cmd->add_option("--max-heat-load", o->max_heat_load, "a heat-load limit, e.g. \"50 MJ/m2\"");
  cmd->add_option("--replay", o->replay_text, "fly sample i alone and write its full trajectory");
  cmd->add_option("--set", o->set, "override a key: --set entry.flight_path_angle=\"-5 deg\"");
  cmd->add_option("--site", o->site,
                  "measure each landing's miss from a site: LAT,LON in degrees (geodetic on the "
                  "ellipsoid), as reentry target's");
  cmd->add_option("--report", o->report,
                  "write a self-contained HTML report: histograms, percentiles, the landing "
                  "ellipse, the limits' exceedance (docs/report.md)")
      ->check(file_name());
  cmd->callback([o, &ctx] {
    o->argv = ctx.argv;
    ctx.exit_code = run_montecarlo(*o);
  });
}

namespace {
const command_registration k_montecarlo_registration{"montecarlo", add_montecarlo_command};
}  // namespace

}  // namespace reentry::app
