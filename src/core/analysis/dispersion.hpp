#pragma once
// Monte Carlo dispersions of a scenario (docs/montecarlo.md): which key varies (any dispersible
// key of the registry, core/scenario/keys.hpp), by which distribution, absolute (in SI) or
// relative to the nominal value. Applying a sample's draws to the nominal scenario, through the
// keys' own setters, gives that sample's scenario; sample i is a pure function of (seed, i)
// (STYLE.md 7, core/analysis/random.hpp).
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/scenario/keys.hpp"
#include "core/scenario/scenario.hpp"

namespace reentry::analysis {

enum class distribution_kind { normal, uniform, truncated_normal };

struct dispersion {
  std::string key;  // the scenario key as written, e.g. "entry.flight_path_angle"
  distribution_kind kind = distribution_kind::normal;
  // Relative: the parameters are fractions of the nominal value (2 % = 0.02) and the value is
  // nominal (1 + offset); absolute: SI, and the value is nominal + offset.
  bool relative = false;
  double sigma = 0.0;  // normal, truncated_normal
  double lower = 0.0;  // uniform: the bounds; truncated_normal: the truncation bounds
  double upper = 0.0;
};

// The column name of a dispersed key's applied value, and the value as written there: SI, except
// that angles are in degrees (radians in a table read by people mislead: issue 15), so
// "entry.flight_path_angle_deg", "guidance.bank_rate_limit_deg_s", "vehicle.mass_kg",
// "parachute.main.drag_area_m2". The CSV, --replay and the Python module all use these.
std::string value_column(const dispersion& d);
double column_value(const dispersion& d, double value);

// The offset (absolute SI or relative fraction) of dispersion d from a uniform u in (0, 1).
double draw_offset(const dispersion& d, double u);

// A nominal scenario with its dispersions, checked once and put in the order they are applied
// (the keys' apply stage, then registry order: the burn acts on the aimed angle, the entry
// velocity on the entry the burn gives). Throws input_error naming the key when a dispersion does
// not fit the scenario (a key that is not dispersible or has no value in it, such as CL of a
// table or the burn error without an orbit; a relative dispersion of a value that is 0; a key
// dispersed twice).
// A site the landings are measured from (`reentry montecarlo --site`): its latitude as the run's
// samples have it (geodetic with geodetic altitudes, else geocentric) and its longitude [rad].
struct landing_site {
  double latitude_rad = 0.0;
  double longitude_rad = 0.0;
};

struct dispersion_plan {
  scenario nominal;
  std::vector<dispersion> dispersions;
  std::vector<keys::key_ref> targets;  // each dispersion's key, parallel to `dispersions`
  // A guided nominal's copy, the models every sample's guidance predicts with (make_plan sets
  // it): the truth is dispersed, the onboard model is not (docs/guidance.md).
  std::shared_ptr<const scenario> onboard;
  // Each landing's miss from it (sample_result::site_miss_m); none: no miss computed.
  std::optional<landing_site> site;
};
dispersion_plan make_plan(scenario nominal, std::vector<dispersion> dispersions);

// column_value of the plan's dispersion k from the key the plan resolved (no look-up by name: a
// Monte Carlo row writes one a dispersion), the same value.
double column_value(const dispersion_plan& plan, std::size_t k, double value);

// Why a sample did not fly.
enum class sample_status {
  flown,          // a trajectory was run; its outcome says how it ended
  no_entry,       // with the dispersed burn the orbit no longer reaches the entry altitude
  invalid_input,  // a drawn value cannot be used (e.g. a mass or density scale <= 0)
};

struct dispersed_scenario {
  sample_status status = sample_status::flown;
  std::string reason;  // for no_entry and invalid_input
  // The applied value of each dispersion (SI), in plan order; NaN for one not applied (after
  // the dispersion an invalid or no-entry sample failed at).
  std::vector<double> value;
  scenario s;
};

// The scenario of sample `index` under `seed`: the draws are u_j = sample_uniform(seed, index, j)
// for dispersion j of the plan.
dispersed_scenario disperse(const dispersion_plan& plan, std::uint64_t seed, std::uint64_t index);

// The same from given offsets (one per dispersion, as draw_offset returns).
dispersed_scenario apply_dispersions(const dispersion_plan& plan, std::span<const double> offsets);

}  // namespace reentry::analysis
