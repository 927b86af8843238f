// `reentry sweep SCENARIO --vary KEY=FROM:TO:STEP [--vary KEY2=...]`: one trajectory per point of
// a grid over one or two scenario keys, run in parallel, rows in grid order (issue 5, "Sweeps";
// docs/design-tools.md).
#include <fmt/format.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "app/cli_paths.hpp"
#include "app/command_registry.hpp"
#include "app/design_tool_support.hpp"
#include "app/report_support.hpp"
#include "app/unit_system.hpp"
#include "core/error.hpp"
#include "io/design_inputs.hpp"
#include "io/output_file.hpp"
#include "io/output_path.hpp"
#include "io/parallel_for.hpp"
#include "io/sweep_output.hpp"
#include "io/sweep_run.hpp"

namespace reentry::app {
namespace {

struct sweep_cli {
  std::string scenario_path;
  std::vector<std::string> vary;
  std::vector<std::string> set;
  std::size_t threads = 0;
  std::string out;
  std::string units = "si";
  bool json = false;
  std::string report;  // the HTML report (docs/report.md)
  std::vector<std::string> argv;
};

// The sweep's HTML report (docs/report.md), drawn by reentry_plot from the rows' JSON and what
// made it.
int write_sweep_report(const sweep_cli& o, const std::vector<io::varied_key>& keys,
                       const std::vector<io::sweep_row>& rows, const scenario& s) {
  nlohmann::json meta = report_metadata(o.argv, s, o.scenario_path, o.units);
  meta["varied"] = nlohmann::json::array();
  for (const io::varied_key& k : keys)
    meta["varied"].push_back({{"key", k.key}, {"unit", k.unit}, {"column", k.column}});
  return draw_report_page("sweep-report", io::sweep_json(keys, rows), meta, o.report);
}

int run_sweep(const sweep_cli& o) {
  // Everything about the input is checked before the first point runs (exit 2 on error).
  const io::sweep_request request = io::parse_sweep_request(o.vary, o.set);
  const std::vector<io::varied_key>& keys = request.keys;
  const io::output_units units = io::output_units_named(o.units);
  // With the report on standard output (--report -), what the sweep prints goes to stderr.
  std::FILE* const text =
      summary_stream("sweep", {{"--out", o.out}, {"--report", o.report}}, o.json);
  const io::scenario_source source(o.scenario_path, request.overrides);
  refuse_outputs_over_inputs(source.input(), {{"--out", o.out}, {"--report", o.report}});
  io::check_output_folder(o.report, "--report");  // drawn after every run
  const std::vector<std::vector<double>> points = io::sweep_points(request);

  // The points, in parallel; each row stored at its index.
  const std::size_t threads = io::thread_count(o.threads);
  const auto start = std::chrono::steady_clock::now();
  io::sweep_run run;
  int stop_signal = 0;
  {
    const stop_on_signals signals;
    progress_bar progress("points", points.size());
    run =
        io::run_sweep(source, request, points,
                      {.threads = threads,
                       .stop = &stop_on_signals::flag(),
                       .progress = [&](std::size_t done, std::size_t) { progress.update(done); }});
    progress.finish();
    stop_signal = stop_on_signals::signal_number();
  }
  const std::vector<io::sweep_row>& rows = run.rows;
  const std::size_t finished = run.finished;
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // The finished rows, in grid order.
  if (!o.out.empty() && o.out != "-")
    io::write_file_atomically(o.out, io::sweep_csv(keys, rows, units));
  if (o.out == "-") {
    fmt::print("{}", io::sweep_csv(keys, rows, units));
  } else if (o.json) {
    fmt::print("{}\n", io::sweep_json(keys, rows).dump(2));
  } else if (o.out.empty()) {
    fmt::print(text, "{}", io::sweep_table(keys, rows, units));
  } else {
    std::size_t invalid = 0;
    for (const auto& r : rows)
      invalid += r.finished && !r.summary ? 1 : 0;
    const std::size_t used = std::min(threads, points.size());
    fmt::print(text, "sweep: {} rows written to {} ({} invalid points), {:.1f} s on {} thread{}\n",
               finished, o.out, invalid, elapsed_s, used, used == 1 ? "" : "s");
  }
  if (!o.report.empty()) {
    if (const int status = write_sweep_report(o, keys, rows, source.input().s); status != 0)
      return status;
    if (!o.json && o.out != "-" && o.report != "-")
      fmt::print(text, "sweep: report written to {}\n", o.report);
  }
  if (finished < points.size()) {
    std::fflush(stdout);
    fmt::print(stderr, "reentry sweep: stopped by {}: {} of {} points finished{}\n",
               stop_signal == SIGTERM  ? "SIGTERM"
               : stop_signal == SIGHUP ? "SIGHUP"
                                       : "SIGINT",
               finished, points.size(),
               o.out.empty() || o.out == "-" ? "; their rows are above"
                                             : fmt::format("; their rows are in {}", o.out));
    return 1;
  }
  return 0;
}

}  // namespace

void add_sweep_command(CLI::App& app, context& ctx) {
  auto o = std::make_shared<sweep_cli>();
  auto* cmd = app.add_subcommand(
      "sweep", "Run a scenario over a grid of one or two keys (docs/design-tools.md)");
  cmd->add_option("SCENARIO", o->scenario_path, "the scenario file (docs/scenario.md)")
      ->required()
      ->check(file_name());
  cmd->add_option("--vary", o->vary,
                  "KEY=FROM:TO:STEP, units as anywhere: entry.flight_path_angle=-1deg:-10deg:"
                  "0.25deg; once or twice (twice: the full grid)")
      ->required();
  cmd->add_option("--set", o->set, "override a key for every point: --set vehicle.mass=\"20 kg\"");
  cmd->add_option("--threads", o->threads, "threads (default: one per hardware thread)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1024}));
  cmd->add_option("-o,--out", o->out, "write the rows as CSV here ('-': to stdout)")
      ->check(file_name());
  add_units_option(cmd, o->units, "the table and the CSV (JSON is SI)");
  cmd->add_flag("--json", o->json,
                "print {\"rows\": [...]}, each row the fields of run --json (SI)");
  cmd->add_option("--report", o->report,
                  "write a self-contained HTML report: every point's results and the load "
                  "verdict, figures against the varied key (docs/report.md)")
      ->check(file_name());
  cmd->callback([o, &ctx] {
    o->argv = ctx.argv;
    ctx.exit_code = run_sweep(*o);
  });
}

namespace {
const command_registration k_sweep_registration{"sweep", add_sweep_command};
}  // namespace

}  // namespace reentry::app
