#pragma once
// One interface for every atmosphere model (STYLE.md 1): a pure call from geometric altitude to
// the state of the air. SI throughout: m, kg/m3, K, Pa, m/s.
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace reentry {

struct atmosphere_sample {
  double density_kg_m3 = 0.0;
  // Absent where the model does not define the quantity (an exponential model has no temperature).
  std::optional<double> temperature_k;
  std::optional<double> pressure_pa;
  std::optional<double> speed_of_sound_m_s;
};

// The altitudes over which a model is defined by its source; outside them each model documents
// what it does (docs/atmosphere-*.md), and the behaviour is tested.
struct altitude_range {
  double lower_m;
  double upper_m;
};

class atmosphere_model {
 public:
  virtual ~atmosphere_model() = default;
  // The air at `altitude_m` geometric altitude above the reference surface. Never NaN: a model
  // either returns a finite sample or throws input_error (e.g. a table asked outside its rows
  // when it was built to refuse that).
  [[nodiscard]] virtual atmosphere_sample sample(double altitude_m) const = 0;
  // sample(altitude_m).density_kg_m3 alone, the same number to the bit (the same operations), and
  // the same input_error where sample() throws one. The equations of motion need only density
  // unless the aerodynamics are keyed by Mach, and they evaluate it a thousand times a trajectory:
  // a model overrides this to skip temperature, pressure and speed of sound.
  [[nodiscard]] virtual double density(double altitude_m) const {
    return sample(altitude_m).density_kg_m3;
  }
  [[nodiscard]] virtual std::string name() const = 0;
  [[nodiscard]] virtual altitude_range valid_range() const = 0;
  // Altitudes where the model's derivatives jump (layer bases, table rows), ascending. An
  // integrator stops at these so the kinks do not spoil its step control.
  [[nodiscard]] virtual std::vector<double> breakpoints_m() const { return {}; }
  // Those of the breakpoints where the density itself jumps (the thesis's layer bases): a peak
  // of the load there is the model's step, not the flight's. Default: none (the density is
  // continuous and only kinks at its breakpoints).
  [[nodiscard]] virtual std::vector<double> jumps_m() const { return {}; }
  // The density at altitude_m by the formula of the layer that holds layer_altitude_m, continued
  // past that layer's ends: smooth through the breakpoints, so that an integration step towards
  // one has no jump or kink to measure (the trajectory engine steps across a layer base with the
  // layer it starts in and restarts at the crossing it locates). density(altitude_m), the same
  // bits, when both altitudes are in the same layer; where the continued formula is not usable
  // (not finite and > 0), density(altitude_m). Only for models whose continues_layers() is true.
  [[nodiscard]] virtual double density_continued(double altitude_m,
                                                 double /*layer_altitude_m*/) const {
    return density(altitude_m);
  }
  [[nodiscard]] virtual bool continues_layers() const { return false; }
};

using atmosphere_ptr = std::shared_ptr<const atmosphere_model>;

}  // namespace reentry
