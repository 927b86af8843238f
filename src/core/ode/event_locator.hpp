#pragma once
// Event location on an integrator's dense output: roots of an event function and maxima of a
// quantity inside one step (Brent's methods for both).
//
// References
//   [Br73]  R. P. Brent, "Algorithms for Minimization without Derivatives", Prentice-Hall 1973:
//           ch. 4 (zero of a function: bisection, secant and inverse quadratic interpolation,
//           the ZEROIN algorithm) and ch. 5 (minimum of a function: golden section, 5.3, and
//           successive parabolic interpolation, 5.4, the FMIN algorithm).
//   [Ki53]  J. Kiefer, "Sequential minimax search for a maximum", Proc. AMS 4 (1953) 502-506:
//           golden-section search.
//
// Two forms of each: on a scalar function of time, and on (dense, g) with dense(t) the state
// at t and g(y) or g(t, y) the event function of the state.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>

#include "core/error.hpp"

namespace reentry::ode {

// Which sign changes of an event function g count (heyoka's event_direction, Orekit's
// increasing/decreasing detectors).
enum class crossing_direction { increasing, decreasing, any };

// Whether g going from g0 (start of a step) to g1 (its end) is a crossing in that direction.
// A zero at the end counts (g0 < 0, g1 = 0 is an increasing crossing) and a zero at the start
// does not: a root that ends one step is reported by that step, never again by the next one.
[[nodiscard]] constexpr bool is_crossing(double g0, double g1,
                                         crossing_direction direction) noexcept {
  const bool up = g0 < 0.0 && g1 >= 0.0;
  const bool down = g0 > 0.0 && g1 <= 0.0;
  switch (direction) {
    case crossing_direction::increasing:
      return up;
    case crossing_direction::decreasing:
      return down;
    case crossing_direction::any:
      return up || down;
  }
  return false;
}

namespace detail {

inline void check_tolerance(double tolerance, const char* what) {
  if (!std::isfinite(tolerance) || !(tolerance > 0.0))
    throw input_error(std::string(what) + ": the tolerance must be finite and > 0");
}

// g(t, y) or g(y), whichever the callable takes.
template <class G, class Y>
double call_on_state(G& g, double t, const Y& y) {
  if constexpr (std::is_invocable_v<G&, double, const Y&>)
    return g(t, y);
  else
    return g(y);
}

}  // namespace detail

// A root of g in [t0, t1] (t1 < t0 allowed), given g0 = g(t0) and g1 = g(t1) of opposite signs
// or g1 == 0 (then t1 is returned). Brent's method [Br73] ch. 4, to time_tolerance: the result
// is on t1's side of the root, i.e. g(result) has the sign of g1 or is 0, and it is within
// time_tolerance (plus a few ulps of t) of a sign change. Restarting an integration there does
// not find the same root again. Empty when the signs do not bracket a root or g is not finite
// somewhere on the way. Throws input_error for a tolerance not finite and > 0.
template <class G>
std::optional<double> locate_root(G g, double t0, double g0, double t1, double g1,
                                  double time_tolerance) {
  detail::check_tolerance(time_tolerance, "locate_root");
  if (!std::isfinite(t0) || !std::isfinite(t1) || std::isnan(g0) || std::isnan(g1))
    return std::nullopt;
  if (g1 == 0.0)
    return t1;
  if (!((g0 < 0.0 && g1 > 0.0) || (g0 > 0.0 && g1 < 0.0)))
    return std::nullopt;
  constexpr double eps = std::numeric_limits<double>::epsilon();
  // b: the best estimate so far; c: the other end of the bracket [b, c]; a: the previous b.
  double a = t0, fa = g0, b = t1, fb = g1;
  double c = a, fc = fa;
  double d = b - a, e = d;  // the last step and the one before
  for (int iteration = 0; iteration < 200; ++iteration) {
    if ((fb > 0.0) == (fc > 0.0)) {
      // b and c on the same side: the bracket is [a, b].
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol = 2.0 * eps * std::abs(b) + 0.5 * time_tolerance;
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol || fb == 0.0)
      break;
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      // Secant (two points) or inverse quadratic interpolation (three) [Br73] 4.3.
      const double s = fb / fa;
      double p, q;
      if (a == c) {
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {
        const double qa = fa / fc, r = fb / fc;
        p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
        q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0)
        q = -q;
      else
        p = -p;
      // Accept the interpolation only inside the bracket and shrinking fast enough.
      if (2.0 * p < 3.0 * m * q - std::abs(tol * q) && p < std::abs(0.5 * e * q)) {
        e = d;
        d = p / q;
      } else {
        d = e = m;  // bisection
      }
    } else {
      d = e = m;
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol ? d : std::copysign(tol, m);
    fb = g(b);
    if (std::isnan(fb))
      return std::nullopt;
  }
  if (fb == 0.0)
    return b;
  // [b, c] brackets the root: return the end on g1's side.
  return (fb > 0.0) == (g1 > 0.0) ? b : c;
}

// The same with the event function of the state: g(dense(t)), or g(t, dense(t)).
template <class Dense, class G>
std::optional<double> locate_root(const Dense& dense, G g, double t0, double g0, double t1,
                                  double g1, double time_tolerance) {
  return locate_root([&](double t) { return detail::call_on_state(g, t, dense(t)); }, t0, g0, t1,
                     g1, time_tolerance);
}

// The time and value of a local maximum of f on [a, b] by Brent's method [Br73] ch. 5: golden-
// section steps [Ki53] (5.3) where a parabola through the three best points is not trusted,
// the parabola's vertex where it is (5.4). On a smooth maximum the parabolic steps converge
// superlinearly: about 9 evaluations where golden sections alone took 25 (the trajectory
// engine's peak searches). To tolerance in time plus sqrt(machine epsilon) relative: a smooth
// maximum's time is only determined to about that, since f differs from its maximum there by
// rounding, and its value is exact to rounding. f should be unimodal on [a, b] (one maximum
// bracketed, e.g. by three values with the middle one largest); if it rises to an end, the
// result tends to that end. Throws input_error for a tolerance not finite and > 0.
template <class F>
std::pair<double, double> locate_maximum(F f, double a, double b, double tolerance) {
  detail::check_tolerance(tolerance, "locate_maximum");
  if (b < a)
    std::swap(a, b);
  constexpr double golden = 0.38196601125010515180;  // (3 - sqrt(5)) / 2
  const double relative = std::sqrt(std::numeric_limits<double>::epsilon());
  // x: the highest value so far; w: the second highest; v: the one w displaced. The bracket
  // [a, b] holds the maximum; d is the last step, e the one before (a parabolic step must be
  // shorter than half of it, or the search falls back to golden sections: [Br73] 5.4).
  double x = a + golden * (b - a), w = x, v = x;
  double fx = f(x), fw = fx, fv = fx;
  double d = 0.0, e = 0.0;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double middle = 0.5 * (a + b);
    const double tol = relative * std::abs(x) + tolerance / 3.0;
    if (std::abs(x - middle) <= 2.0 * tol - 0.5 * (b - a))
      break;
    bool parabolic = false;
    if (std::abs(e) > tol) {
      // The vertex of the parabola through (v, fv), (w, fw), (x, fx) is x + p / q.
      double r = (x - w) * (fx - fv);
      double q = (x - v) * (fx - fw);
      double p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      // For a maximum (the minimum of -f in [Br73]), q made positive, the vertex unchanged.
      if (q < 0.0)
        q = -q;
      else
        p = -p;
      r = e;
      e = d;
      if (std::abs(p) < std::abs(0.5 * q * r) && p > q * (a - x) && p < q * (b - x)) {
        d = p / q;
        const double u = x + d;
        if (u - a < 2.0 * tol || b - u < 2.0 * tol)
          d = x < middle ? tol : -tol;  // not too close to an end
        parabolic = true;
      }
    }
    if (!parabolic) {
      e = (x < middle ? b : a) - x;
      d = golden * e;
    }
    const double u = x + (std::abs(d) >= tol ? d : std::copysign(tol, d));
    const double fu = f(u);
    if (fu >= fx) {
      (u < x ? b : a) = x;
      v = w, fv = fw;
      w = x, fw = fx;
      x = u, fx = fu;
    } else {
      (u < x ? a : b) = u;
      if (fu >= fw || w == x) {
        v = w, fv = fw;
        w = u, fw = fu;
      } else if (fu >= fv || v == x || v == w) {
        v = u, fv = fu;
      }
    }
  }
  return {x, fx};
}

// The same with a quantity of the state: f(dense(t)), or f(t, dense(t)).
template <class Dense, class F>
std::pair<double, double> locate_maximum(const Dense& dense, F f, double a, double b,
                                         double tolerance) {
  return locate_maximum([&](double t) { return detail::call_on_state(f, t, dense(t)); }, a, b,
                        tolerance);
}

}  // namespace reentry::ode
