#pragma once
// The entry corridor (issue 5, "The entry corridor"): the interval of one scenario key (usually
// the entry flight-path angle) for which the vehicle is captured (does not skip out) and stays
// within every limit given. Found by a coarse scan over a search range, then bisection of each
// bound to a tolerance; each bound names what binds it. Pure functions over a callable
// evaluate(value) -> corridor_point, so the search is tested on synthetic functions and the
// trajectory runs stay in the caller (which may run them on threads through the executor).
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/index_executor.hpp"
#include "core/entry/trajectory.hpp"

namespace reentry::analysis {

// Why a value is outside the corridor, or `inside`. `within` names a bound set by the end of the
// search range, `invalid` a value at which the scenario cannot be built (e.g. an angle the
// deorbit burn cannot reach).
enum class corridor_reason {
  inside,
  skip_out,
  max_load,
  max_heat_flux,
  max_heat_load,
  invalid,
  within
};
const char* to_string(corridor_reason r);

// Which part of the flight the load limit judges (docs/design-tools.md): `all`, the thesis's
// "during the reentry or impact" (the entry, each opening and the touchdown), or the entry
// alone (before the first deployment).
enum class corridor_phase { all, entry };
const char* to_string(corridor_phase p);

struct corridor_limits {
  std::optional<double> max_load_g;            // sensed load, |aerodynamic acceleration| / g0
  corridor_phase phase = corridor_phase::all;  // what max_load_g judges
  std::optional<double> max_heat_flux_w_m2;    // peak stagnation-point heat flux
  std::optional<double> max_heat_load_j_m2;    // heat load at the end of the run
};

// One evaluation of the varied key at `value`.
struct corridor_point {
  double value = 0.0;  // in the key's unit
  corridor_reason verdict = corridor_reason::inside;
  // The worst relative excess over the limits given, max(x / limit - 1): <= 0 when every limit
  // holds. Skip-out and invalid points are ranked by verdict first (closest_approach).
  double excess = 0.0;
  std::string outcome;      // the trajectory's outcome (to_string(outcome)), or "invalid"
  std::string message;      // why the scenario is invalid, or the run's end cause
  double max_load_g = 0.0;  // the flight's peak (trajectory_result::max_load)
  double max_heat_flux_w_m2 = 0.0;
  double heat_load_j_m2 = 0.0;
  // The peaks by phase (docs/trajectory.md, "Loads") and the one the load limit judged: the
  // entry's, or with corridor_phase::all the largest of the flight's peak and the touchdown's.
  double entry_max_load_g = 0.0;
  std::optional<double> touchdown_load_g;
  double judged_load_g = 0.0;
  // Where the judged load is: "entry", "<canopy> opening", "descent" or "touchdown".
  std::string load_phase = "entry";
  // The worst relative excess with the entry's load in place of the judged one (the other limits
  // as they are): <= 0 when the point would be inside judged on its entry alone.
  double entry_excess = 0.0;

  [[nodiscard]] bool inside() const { return verdict == corridor_reason::inside; }
};

// Judges a run at `value` against the limits: skip_out when it skipped out, otherwise the limit
// with the largest relative excess when any is broken (a value equal to its limit holds).
corridor_point judge(double value, const trajectory_result& r, const corridor_limits& limits);

// A value at which the scenario could not be built or run.
corridor_point invalid_point(double value, std::string message);

struct corridor_options {
  double from = 0.0;  // the search range, in the key's unit, either order
  double to = 0.0;
  std::size_t scan_points = 41;  // the coarse scan: evenly spaced, ends included; >= 2
  double tolerance = 1e-3;       // > 0: each bound is bracketed to within this
  std::size_t max_bisections = 200;
};

struct corridor_bound {
  double value = 0.0;  // the inside end of the final bracket: a value inside the corridor
  corridor_reason reason = corridor_reason::within;  // what binds (the outside point's verdict)
  corridor_point inside;                             // the run at `value`
  std::optional<corridor_point> outside;             // the run just outside (absent for `within`)
  std::size_t bisections = 0;
};

// An empty corridor explained (issue 15): at every scanned value whose entry is within the
// limits, the load limit is broken by a later phase (a parachute opening, the touchdown), which
// the varied key may not move at all.
struct corridor_phase_limit {
  std::string phase;        // the breaking phase of the first such point ("main opening", ...)
  std::size_t points = 0;   // the scanned values whose entry is within and whose phase breaks
  double min_load_g = 0.0;  // the breaking loads over them
  double max_load_g = 0.0;
  bool independent = false;  // the same load at each (within 1e-3 relative): not the key's doing
};

struct corridor_result {
  // By value: lower->value <= upper->value. Both absent when no scanned value is inside.
  std::optional<corridor_bound> lower;
  std::optional<corridor_bound> upper;
  std::vector<corridor_point> scan;       // the coarse scan, from `from` to `to`
  std::optional<corridor_point> closest;  // an empty corridor's closest approach
  std::size_t runs = 0;                   // evaluations in all
  // Separate runs of inside values in the scan. The corridor is the longest (the first of equal
  // ones); more than one means the limits are not monotone in the key over the range.
  std::size_t intervals = 0;
  // An empty corridor whose load limit is broken only by a phase after the entry (else none).
  std::optional<corridor_phase_limit> phase_limit;

  [[nodiscard]] bool empty() const { return !lower; }
};

// evaluate(value) must be safe to call concurrently when the executor runs calls on threads.
using corridor_evaluator = std::function<corridor_point(double value)>;

// The corridor over [from, to]: the scan (its points evaluated through the executor), then the
// bisection of both bounds at once (two evaluations per round through the executor). Results do
// not depend on the executor. Throws input_error for fewer than 2 scan points, a non-positive
// tolerance, or from == to.
corridor_result find_corridor(const corridor_evaluator& evaluate, const corridor_options& options,
                              const index_executor& executor = run_serially);

// The explanation of an empty corridor broken by a phase after the entry (corridor_result::
// phase_limit) from its scan: the captured values that would be inside judged on their entry
// alone (entry_excess <= 0) but are not. None when there is none (or no load limit), or when some
// scanned value is inside (a corridor that is not empty).
std::optional<corridor_phase_limit> phase_limit_of(const std::vector<corridor_point>& scan,
                                                   const corridor_limits& limits);

// The closest approach among points: the smallest excess among captured valid points, else the
// skip-out with the deepest pass (the largest entry_max_load_g; the first of equal ones), else the
// first invalid point. Empty input gives nullopt.
std::optional<corridor_point> closest_approach(const std::vector<corridor_point>& points);

}  // namespace reentry::analysis
