#include "io/corridor_output.hpp"

#include <fmt/format.h>

#include <cmath>
#include <optional>

#include "io/number_format.hpp"
#include "io/output_units.hpp"

namespace reentry::io {
namespace {

using analysis::corridor_bound;
using analysis::corridor_point;
using analysis::corridor_reason;
using analysis::corridor_result;
using nlohmann::json;

json number_or_null(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

json bound_json(const std::optional<corridor_bound>& b) {
  if (!b)
    return nullptr;
  json j;
  j["value"] = b->value;
  j["reason"] = to_string(b->reason);
  j["inside"] = corridor_point_json(b->inside);
  j["outside"] = b->outside ? corridor_point_json(*b->outside) : json(nullptr);
  j["bisections"] = b->bisections;
  return j;
}

using Q = output_quantity;

// A heat flux and a heat load as the text prints them: kW/m2 and MJ/m2, or BTU/(ft2 s) and
// BTU/ft2 (io/output_units.hpp).
struct heat_units {
  double flux_scale, load_scale;  // from SI
  std::string flux, load;
};
heat_units heat_units_of(const output_units& u) {
  if (!u.english)
    return {1e-3, 1e-6, "kW/m2", "MJ/m2"};
  return {1.0 / u.unit(Q::heat_flux).size, 1.0 / u.unit(Q::heat_load).size,
          std::string(u.unit(Q::heat_flux).text), std::string(u.unit(Q::heat_load).text)};
}

std::string limits_text(const corridor_request& q, const heat_units& h) {
  const analysis::corridor_limits& l = q.limits;
  std::string out;
  const auto add = [&](const std::string& s) { out += (out.empty() ? "" : ", ") + s; };
  add("captured (no skip-out)");
  if (l.max_load_g) {
    add(fmt::format("load <= {:g} g ({}{})", *l.max_load_g,
                    l.phase == analysis::corridor_phase::entry
                        ? "the entry's, before the first deployment"
                        : "entry, openings and touchdown",
                    q.max_load_from_scenario ? "; the scenario's [requirements] max_load" : ""));
  }
  if (l.max_heat_flux_w_m2)
    add(fmt::format("heat flux <= {:g} {}", *l.max_heat_flux_w_m2 * h.flux_scale, h.flux));
  if (l.max_heat_load_j_m2)
    add(fmt::format("heat load <= {:g} {}", *l.max_heat_load_j_m2 * h.load_scale, h.load));
  return out;
}

std::string point_text(const corridor_point& p, const heat_units& h) {
  if (p.verdict == corridor_reason::invalid)
    return fmt::format("invalid: {}", p.message);
  return fmt::format("{:.3f} g ({}), {:.4g} {}, {:.4g} {}, {}", p.judged_load_g, p.load_phase,
                     p.max_heat_flux_w_m2 * h.flux_scale, h.flux, p.heat_load_j_m2 * h.load_scale,
                     h.load, p.outcome);
}

}  // namespace

json corridor_point_json(const corridor_point& p) {
  const bool flown = p.verdict != corridor_reason::invalid;
  return {{"value", p.value},
          {"verdict", to_string(p.verdict)},
          {"excess", number_or_null(p.excess)},
          {"outcome", p.outcome},
          {"message", p.message.empty() ? json(nullptr) : json(p.message)},
          {"max_load_g", flown ? json(p.max_load_g) : json()},
          {"entry_max_load_g", flown ? json(p.entry_max_load_g) : json()},
          {"touchdown_load_g", p.touchdown_load_g ? json(*p.touchdown_load_g) : json()},
          {"judged_load_g", flown ? json(p.judged_load_g) : json()},
          {"load_phase", flown ? json(p.load_phase) : json()},
          {"max_heat_flux_w_m2", flown ? json(p.max_heat_flux_w_m2) : json()},
          {"heat_load_j_m2", flown ? json(p.heat_load_j_m2) : json()}};
}

namespace {

// The one line that explains an empty corridor broken by a phase after the entry.
std::string phase_limit_text(const corridor_request& q, const analysis::corridor_phase_limit& p) {
  const std::string load = p.independent
                               ? fmt::format("{:.2f} g", p.max_load_g)
                               : fmt::format("{:.2f}-{:.2f} g", p.min_load_g, p.max_load_g);
  return fmt::format(
      "the {} ({}) breaks the {:g} g load limit at every value scanned whose entry is within the "
      "limits ({} of {}){}; --phase entry judges the entry alone",
      p.phase, load, q.limits.max_load_g.value_or(0.0), p.points, q.options.scan_points,
      p.independent && p.points > 1
          ? fmt::format(": the same at each, it does not depend on {}", q.key.key)
          : "");
}

}  // namespace

json corridor_json(const corridor_request& q, const corridor_result& r) {
  json j;
  j["key"] = q.key.key;
  j["unit"] = q.key.unit;
  j["scenario"] = q.scenario_name;
  j["empty"] = r.empty();
  j["lower"] = r.lower ? json(r.lower->value) : json(nullptr);
  j["upper"] = r.upper ? json(r.upper->value) : json(nullptr);
  j["lower_reason"] = r.lower ? json(to_string(r.lower->reason)) : json(nullptr);
  j["upper_reason"] = r.upper ? json(to_string(r.upper->reason)) : json(nullptr);
  j["width"] = r.empty() ? json(nullptr) : json(r.upper->value - r.lower->value);
  j["runs"] = r.runs;
  j["tolerance"] = q.options.tolerance;
  j["within"] = {q.options.from, q.options.to};
  j["scan_points"] = q.options.scan_points;
  j["intervals"] = r.intervals;
  j["phase"] = to_string(q.limits.phase);
  j["max_load_from"] = !q.limits.max_load_g       ? json(nullptr)
                       : q.max_load_from_scenario ? json("requirements.max_load")
                                                  : json("--max-load");
  if (r.phase_limit) {
    j["phase_limit"] = {{"phase", r.phase_limit->phase},
                        {"points", r.phase_limit->points},
                        {"min_load_g", r.phase_limit->min_load_g},
                        {"max_load_g", r.phase_limit->max_load_g},
                        {"independent", r.phase_limit->independent},
                        {"note", phase_limit_text(q, *r.phase_limit)}};
  } else {
    j["phase_limit"] = nullptr;
  }
  j["limits"] = {
      {"max_load_g", q.limits.max_load_g ? json(*q.limits.max_load_g) : json(nullptr)},
      {"max_heat_flux_w_m2",
       q.limits.max_heat_flux_w_m2 ? json(*q.limits.max_heat_flux_w_m2) : json(nullptr)},
      {"max_heat_load_j_m2",
       q.limits.max_heat_load_j_m2 ? json(*q.limits.max_heat_load_j_m2) : json(nullptr)}};
  j["lower_bound"] = bound_json(r.lower);
  j["upper_bound"] = bound_json(r.upper);
  j["closest"] = r.closest ? corridor_point_json(*r.closest) : json(nullptr);
  json scan = json::array();
  for (const auto& p : r.scan)
    scan.push_back(corridor_point_json(p));
  j["scan"] = scan;
  return j;
}

std::string corridor_text(const corridor_request& q, const corridor_result& r,
                          const output_units& units) {
  const heat_units h = heat_units_of(units);
  const std::string unit = q.key.unit.empty() ? "" : " " + q.key.unit;
  std::string out;
  out += fmt::format("Entry corridor of {}{}: {}\n", q.key.key,
                     q.key.unit.empty() ? "" : " [" + q.key.unit + "]", q.scenario_name);
  out += fmt::format("  limits: {}\n", limits_text(q, h));
  out += fmt::format("  search: {} to {}{}, {}-point scan, bisection to {:g}{}; {} runs\n",
                     exact_number(q.options.from), exact_number(q.options.to), unit,
                     q.options.scan_points, q.options.tolerance, unit, r.runs);
  if (r.empty()) {
    out += "  the corridor is EMPTY: no scanned value meets every limit";
    if (r.phase_limit)
      out += "\n  " + phase_limit_text(q, *r.phase_limit);
    if (r.closest) {
      // The excess is over the limit that holds the value back; a skip-out or an invalid value
      // has none (its excess is the load's margin, or not computed).
      const corridor_reason v = r.closest->verdict;
      const bool over_a_limit = v == corridor_reason::max_load ||
                                v == corridor_reason::max_heat_flux ||
                                v == corridor_reason::max_heat_load;
      const std::string excess = over_a_limit && std::isfinite(r.closest->excess)
                                     ? fmt::format(", excess {:+.1f}%", r.closest->excess * 100.0)
                                     : "";
      out += fmt::format("\n  closest approach: {}{} ({}{}): {}", exact_number(r.closest->value),
                         unit, to_string(v), excess, point_text(*r.closest, h));
    }
    out += fmt::format(
        "\n  (a corridor narrower than the scan spacing {:g}{} could be missed: narrow --within or "
        "raise --points)\n",
        std::fabs(q.options.to - q.options.from) / static_cast<double>(q.options.scan_points - 1),
        unit);
    return without_negative_zeros(out);
  }
  const std::string value_header = "value" + (unit.empty() ? "" : " [" + q.key.unit + "]");
  // The load judged against the limit, with its phase (the entry's, an opening's, ...).
  out += fmt::format("  {:<14}  {:>14}  {:<13}  {:>9}  {:<14}  {:>14}  {:>9}  {}\n", "bound",
                     value_header, "bound by", "peak load", "in phase", "peak heat flux",
                     "heat load", "outcome");
  out += fmt::format("  {:<14}  {:>14}  {:<13}  {:>9}  {:<14}  {:>14}  {:>9}\n", "", "", "", "[g]",
                     "", "[" + h.flux + "]", "[" + h.load + "]");
  const auto line = [&](const std::string& name, const corridor_point& p, const std::string& by) {
    if (p.verdict == corridor_reason::invalid) {
      out +=
          fmt::format("  {:<14}  {:>14.6f}  {:<13}  invalid: {}\n", name, p.value, by, p.message);
      return;
    }
    out += fmt::format("  {:<14}  {:>14.6f}  {:<13}  {:>9.3f}  {:<14}  {:>14.4g}  {:>9.4g}  {}\n",
                       name, p.value, by, p.judged_load_g, p.load_phase,
                       p.max_heat_flux_w_m2 * h.flux_scale, p.heat_load_j_m2 * h.load_scale,
                       p.outcome);
  };
  const auto bound_rows = [&](const char* name, const corridor_bound& b) {
    line(name, b.inside, to_string(b.reason));
    if (b.outside)
      line("  just outside", *b.outside, "");
    else
      out += "    (the end of the search range)\n";
  };
  bound_rows("lower", *r.lower);
  bound_rows("upper", *r.upper);
  out += fmt::format("  width {:.6f}{}\n", r.upper->value - r.lower->value, unit);
  if (r.intervals > 1) {
    out += fmt::format(
        "  note: the scan found {} separate intervals inside the limits; this is the longest\n",
        r.intervals);
  }
  return without_negative_zeros(out);
}

}  // namespace reentry::io
