#pragma once
// A density factor that varies with altitude, multiplying any atmosphere model's density: the
// thesis's way of asking "what if the air is denser up high" (Moss thesis, Chapter 4, Figure 33:
// factor 1 below 230,000 ft, rising linearly to 3 at 250,000 ft, 3 above).
// docs/atmosphere-table.md.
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
