#include "core/analysis/corridor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/error.hpp"

namespace reentry::analysis {

const char* to_string(corridor_reason r) {
  switch (r) {
    case corridor_reason::inside:
      return "inside";
    case corridor_reason::skip_out:
      return "skip_out";
    case corridor_reason::max_load:
      return "max_load";
    case corridor_reason::max_heat_flux:
      return "max_heat_flux";
    case corridor_reason::max_heat_load:
      return "max_heat_load";
    case corridor_reason::invalid:
      return "invalid";
    case corridor_reason::within:
      return "within";
  }
  return "?";
}

const char* to_string(corridor_phase p) {
  return p == corridor_phase::entry ? "entry" : "all";
}

corridor_point judge(double value, const trajectory_result& r, const corridor_limits& limits) {
  corridor_point p;
  p.value = value;
  p.outcome = to_string(r.end);
  p.message = r.end_cause;
  p.max_load_g = r.max_load.load_g;
  p.max_heat_flux_w_m2 = r.max_heat_flux.heat_flux_w_m2;
  p.heat_load_j_m2 = r.final_state.heat_load_j_m2;
  p.entry_max_load_g = r.entry_max_load.load_g;
  if (r.touchdown)
    p.touchdown_load_g = r.touchdown->load_g;
  // The load judged: the entry's, or the flight's peak or the touchdown's, whichever is larger.
  p.judged_load_g = p.entry_max_load_g;
  p.load_phase = "entry";
  if (limits.phase == corridor_phase::all) {
    if (p.max_load_g > p.judged_load_g) {
      const phase_of_load phase = max_load_phase(r);
      p.judged_load_g = p.max_load_g;
      p.load_phase = phase.phase == load_phase::opening ? phase.parachute + " opening"
                                                        : std::string(to_string(phase.phase));
    }
    if (p.touchdown_load_g && *p.touchdown_load_g > p.judged_load_g) {
      p.judged_load_g = *p.touchdown_load_g;
      p.load_phase = "touchdown";
    }
  }
  const auto worst_excess = [&](double load_g, corridor_reason* worst) {
    double excess = -std::numeric_limits<double>::infinity();
    const auto check = [&](const std::optional<double>& limit, double x, corridor_reason reason) {
      if (!limit)
        return;
      const double e = x / *limit - 1.0;
      if (e > excess) {
        excess = e;
        if (e > 0.0 && worst)
          *worst = reason;
      }
    };
    check(limits.max_load_g, load_g, corridor_reason::max_load);
    check(limits.max_heat_flux_w_m2, p.max_heat_flux_w_m2, corridor_reason::max_heat_flux);
    check(limits.max_heat_load_j_m2, p.heat_load_j_m2, corridor_reason::max_heat_load);
    if (!limits.max_load_g && !limits.max_heat_flux_w_m2 && !limits.max_heat_load_j_m2)
      excess = 0.0;
    return excess;
  };
  corridor_reason worst = corridor_reason::inside;
  p.excess = worst_excess(p.judged_load_g, &worst);
  p.entry_excess = worst_excess(p.entry_max_load_g, nullptr);
  p.verdict = r.end == outcome::skip_out ? corridor_reason::skip_out : worst;
  return p;
}

std::optional<corridor_phase_limit> phase_limit_of(const std::vector<corridor_point>& scan,
                                                   const corridor_limits& limits) {
  if (!limits.max_load_g)
    return std::nullopt;
  std::optional<corridor_phase_limit> out;
  for (const corridor_point& p : scan) {
    if (p.inside())
      return std::nullopt;
    if (p.verdict != corridor_reason::max_load || p.load_phase == "entry" ||
        !(p.entry_excess <= 0.0))
      continue;
    if (!out) {
      out = corridor_phase_limit{.phase = p.load_phase,
                                 .points = 0,
                                 .min_load_g = p.judged_load_g,
                                 .max_load_g = p.judged_load_g};
    }
    ++out->points;
    out->min_load_g = std::min(out->min_load_g, p.judged_load_g);
    out->max_load_g = std::max(out->max_load_g, p.judged_load_g);
  }
  if (out)
    out->independent = out->max_load_g - out->min_load_g <= 1e-3 * out->max_load_g;
  return out;
}

corridor_point invalid_point(double value, std::string message) {
  corridor_point p;
  p.value = value;
  p.verdict = corridor_reason::invalid;
  p.excess = std::numeric_limits<double>::infinity();
  p.outcome = "invalid";
  p.message = std::move(message);
  return p;
}

std::optional<corridor_point> closest_approach(const std::vector<corridor_point>& points) {
  const auto rank = [](const corridor_point& p) {
    return p.verdict == corridor_reason::invalid    ? 2
           : p.verdict == corridor_reason::skip_out ? 1
                                                    : 0;
  };
  // Among captured runs the smallest excess; among skip-outs the deepest pass, whose entry load
  // is the largest. (A skip-out's excess measures its pass against the limits, not how near it
  // came to capture: a shallower pass has less load and heating, so the smallest excess would be
  // the farthest from capture.) A value that is not a number never stays the best.
  const auto closer = [](const corridor_point& p, const corridor_point& best) {
    if (p.verdict == corridor_reason::skip_out)
      return std::isnan(best.entry_max_load_g) || p.entry_max_load_g > best.entry_max_load_g;
    return std::isnan(best.excess) || p.excess < best.excess;
  };
  const corridor_point* best = nullptr;
  for (const corridor_point& p : points) {
    if (!best || rank(p) < rank(*best) || (rank(p) == rank(*best) && closer(p, *best)))
      best = &p;
  }
  if (!best)
    return std::nullopt;
  return *best;
}

namespace {

// A bound being bisected: `inside` is in the corridor, `outside` is not.
struct bracket {
  corridor_point inside;
  corridor_point outside;
  std::size_t bisections = 0;
};

corridor_bound bound_at_range_end(const corridor_point& p) {
  corridor_bound b;
  b.value = p.value;
  b.reason = corridor_reason::within;
  b.inside = p;
  return b;
}

corridor_bound bound_of(const bracket& k) {
  corridor_bound b;
  b.value = k.inside.value;
  b.reason = k.outside.verdict;
  b.inside = k.inside;
  b.outside = k.outside;
  b.bisections = k.bisections;
  return b;
}

}  // namespace

corridor_result find_corridor(const corridor_evaluator& evaluate, const corridor_options& o,
                              const index_executor& executor) {
  if (o.scan_points < 2)
    throw input_error("the coarse scan needs at least 2 points");
  if (!(o.tolerance > 0.0) || !std::isfinite(o.tolerance))
    throw input_error("the tolerance must be a positive number");
  if (!std::isfinite(o.from) || !std::isfinite(o.to) || o.from == o.to)
    throw input_error("the search range needs two different finite ends");

  corridor_result result;
  // The coarse scan, ends exact.
  const std::size_t n = o.scan_points;
  std::vector<double> values(n);
  for (std::size_t i = 0; i < n; ++i) {
    values[i] = o.from + (o.to - o.from) * static_cast<double>(i) / static_cast<double>(n - 1);
  }
  values[n - 1] = o.to;
  result.scan.resize(n);
  executor(n, [&](std::size_t i) { result.scan[i] = evaluate(values[i]); });
  result.runs += n;

  // The longest run of inside points (the first of equal ones).
  std::size_t best_first = 0, best_length = 0;
  for (std::size_t i = 0; i < n;) {
    if (!result.scan[i].inside()) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < n && result.scan[j + 1].inside())
      ++j;
    ++result.intervals;
    if (j - i + 1 > best_length) {
      best_first = i;
      best_length = j - i + 1;
    }
    i = j + 1;
  }
  if (best_length == 0) {
    result.closest = closest_approach(result.scan);
    return result;
  }
  const std::size_t first = best_first, last = best_first + best_length - 1;

  // The two ends of the run, in scan order: towards `from` and towards `to`.
  std::vector<bracket> brackets;
  std::optional<corridor_bound> from_side, to_side;
  int from_bracket = -1, to_bracket = -1;
  if (first == 0) {
    from_side = bound_at_range_end(result.scan[first]);
  } else {
    from_bracket = static_cast<int>(brackets.size());
    brackets.push_back({result.scan[first], result.scan[first - 1]});
  }
  if (last == n - 1) {
    to_side = bound_at_range_end(result.scan[last]);
  } else {
    to_bracket = static_cast<int>(brackets.size());
    brackets.push_back({result.scan[last], result.scan[last + 1]});
  }

  // Bisection, both bounds in each round.
  const auto settled = [&](const bracket& k) {
    const double mid = 0.5 * (k.inside.value + k.outside.value);
    return std::fabs(k.inside.value - k.outside.value) <= o.tolerance ||
           k.bisections >= o.max_bisections || mid == k.inside.value || mid == k.outside.value;
  };
  while (true) {
    std::vector<std::size_t> active;
    for (std::size_t b = 0; b < brackets.size(); ++b) {
      if (!settled(brackets[b]))
        active.push_back(b);
    }
    if (active.empty())
      break;
    std::vector<corridor_point> mids(active.size());
    executor(active.size(), [&](std::size_t a) {
      const bracket& k = brackets[active[a]];
      mids[a] = evaluate(0.5 * (k.inside.value + k.outside.value));
    });
    result.runs += active.size();
    for (std::size_t a = 0; a < active.size(); ++a) {
      bracket& k = brackets[active[a]];
      (mids[a].inside() ? k.inside : k.outside) = mids[a];
      ++k.bisections;
    }
  }
  if (from_bracket >= 0)
    from_side = bound_of(brackets[static_cast<std::size_t>(from_bracket)]);
  if (to_bracket >= 0)
    to_side = bound_of(brackets[static_cast<std::size_t>(to_bracket)]);

  if (o.from <= o.to) {
    result.lower = from_side;
    result.upper = to_side;
  } else {
    result.lower = to_side;
    result.upper = from_side;
  }
  return result;
}

}  // namespace reentry::analysis
