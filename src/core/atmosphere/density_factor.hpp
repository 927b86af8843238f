#pragma once
// A density factor that varies with altitude, multiplying any atmosphere model's density: the
// thesis's way of asking "what if the air is denser up high" (Moss thesis, Chapter 4, Figure 33:
// factor 1 below 230,000 ft, rising linearly to 3 at 250,000 ft, 3 above).
// docs/atmosphere-table.md.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/atmosphere/atmosphere.hpp"

namespace reentry {

// Points (altitude, factor). Linear between points, constant (the end point's factor) beyond the
// ends; one point is a constant factor everywhere.
struct density_factor_profile {
  std::vector<double> altitude_m;  // geometric altitude [m], strictly increasing
  std::vector<double> factor;      // dimensionless multiplier of density, finite and > 0
};

// Throws input_error naming the point (index, altitude and factor) unless: at least one point;
// as many factors as altitudes; altitudes finite and strictly increasing; factors finite and > 0
// (a zero or negative density is not air).
void validate_density_factor_profile(const density_factor_profile& profile);

// The factor at `altitude_m`. Validates the profile first (O(n), n is a handful of points), so it
// is safe on any input; scaled_atmosphere validates once and skips that per call.
[[nodiscard]] double density_factor_at(const density_factor_profile& profile, double altitude_m);

namespace detail {

// Throws input_error: "density factor: altitude is NaN".
[[noreturn]] void reject_nan_factor_altitude();

// The piece of a profile already validated that holds piece_altitude_m: the segment between the
// two points around it, or the end factor beyond either end.
struct factor_piece {
  bool segment;
  double lower_m, upper_m;            // the segment's ends
  double lower_factor, upper_factor;  // the segment's factors, or the end factor twice
};

inline factor_piece piece_of_valid_profile(const density_factor_profile& profile,
                                           double piece_altitude_m) {
  const std::vector<double>& h = profile.altitude_m;
  const std::vector<double>& f = profile.factor;
  if (piece_altitude_m <= h.front())
    return {false, h.front(), h.front(), f.front(), f.front()};
  if (piece_altitude_m >= h.back())
    return {false, h.back(), h.back(), f.back(), f.back()};
  // h.front() < piece_altitude_m < h.back(), so 1 <= upper < size.
  const std::size_t upper =
      static_cast<std::size_t>(std::upper_bound(h.begin(), h.end(), piece_altitude_m) - h.begin());
  return {true, h[upper - 1], h[upper], f[upper - 1], f[upper]};
}

// The piece's factor continued to altitude_m: linear on a segment, the end factor beyond the ends.
inline double factor_in_piece(const factor_piece& p, double altitude_m) {
  if (!p.segment)
    return p.lower_factor;
  const double fraction = (altitude_m - p.lower_m) / (p.upper_m - p.lower_m);
  return p.lower_factor + fraction * (p.upper_factor - p.lower_factor);
}

// The factor for a profile already validated, by the piece that holds piece_altitude_m continued
// to altitude_m. Inline, so that the equations of motion specialised on the model
// (core/entry/motion.hpp) pay no call.
inline double factor_of_valid_profile(const density_factor_profile& profile, double altitude_m,
                                      double piece_altitude_m) {
  if (std::isnan(altitude_m) || std::isnan(piece_altitude_m))
    reject_nan_factor_altitude();
  return factor_in_piece(piece_of_valid_profile(profile, piece_altitude_m), altitude_m);
}

}  // namespace detail

// `inner` with its density multiplied by the profile's factor at each altitude. Temperature and
// speed of sound are unchanged; pressure, when the inner model has one, is multiplied by the same
// factor (ideal gas p = rho R T at the same temperature). Valid range: the inner model's.
class scaled_atmosphere final : public atmosphere_model {
 public:
  // Throws input_error when `inner` is null or the profile is invalid.
  scaled_atmosphere(atmosphere_ptr inner, density_factor_profile profile);

  [[nodiscard]] atmosphere_sample sample(double altitude_m) const override;
  [[nodiscard]] double density(double altitude_m) const override;
  // "<inner name> x density_factor".
  [[nodiscard]] std::string name() const override;
  [[nodiscard]] altitude_range valid_range() const override { return m_inner->valid_range(); }
  // The inner model's breakpoints and the profile's points (kinks of the factor), merged,
  // ascending, without duplicates.
  [[nodiscard]] std::vector<double> breakpoints_m() const override;
  // The inner model's: the profile is continuous (linear between its points, constant beyond).
  [[nodiscard]] std::vector<double> jumps_m() const override { return m_inner->jumps_m(); }
  // Where the inner model continues its layers: the inner layer and the profile's piece (a
  // segment between two points, or the constant beyond an end) that hold layer_altitude_m, both
  // continued to altitude_m.
  [[nodiscard]] double density_continued(double altitude_m, double layer_altitude_m) const override;
  [[nodiscard]] bool continues_layers() const override { return m_inner->continues_layers(); }

  [[nodiscard]] const atmosphere_ptr& inner() const { return m_inner; }
  [[nodiscard]] const density_factor_profile& profile() const { return m_profile; }

 private:
  atmosphere_ptr m_inner;
  density_factor_profile m_profile;
};

}  // namespace reentry
