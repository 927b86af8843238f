#include "core/analysis/dispersion.hpp"

#include "core/units.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <optional>
#include <utility>

#include "core/analysis/distributions.hpp"
#include "core/analysis/random.hpp"
#include "core/error.hpp"
#include "core/scenario/models.hpp"
#include "core/scenario/validate.hpp"

namespace reentry::analysis {

namespace {
// Whether the key's dimension holds an angle (rad, rad/s, rad/s2): written in degrees.
bool in_degrees(const keys::key_row* row) {
  return row != nullptr && row->dim.angle == 1;
}
}  // namespace

std::string value_column(const dispersion& d) {
  const keys::key_row* row = keys::find_key(d.key);
  std::string unit = row ? si_unit_column(row->dim) : "";
  if (in_degrees(row) && unit.starts_with("rad"))
    unit.replace(0, 3, "deg");
  return unit.empty() ? d.key : d.key + "_" + unit;
}

double column_value(const dispersion& d, double value) {
  return in_degrees(keys::find_key(d.key)) ? value / units::deg : value;
}

double column_value(const dispersion_plan& plan, std::size_t k, double value) {
  // make_plan's targets are resolve_key(d.key), i.e. find_key(d.key)'s row.
  const keys::key_row* row =
      k < plan.targets.size() ? plan.targets[k].row : keys::find_key(plan.dispersions[k].key);
  return in_degrees(row) ? value / units::deg : value;
}

double draw_offset(const dispersion& d, double u) {
  switch (d.kind) {
    case distribution_kind::normal:
      return d.sigma * normal_from_uniform(u);
    case distribution_kind::uniform:
      return uniform_from_uniform(u, d.lower, d.upper);
    case distribution_kind::truncated_normal:
      return truncated_normal_from_uniform(u, d.sigma, d.lower, d.upper);
  }
  return 0.0;
}

namespace {

std::size_t registry_index(const keys::key_row* row) {
  return static_cast<std::size_t>(row - keys::all_keys().data());
}

// What a relative offset multiplies, in the scenario as it stands.
std::optional<double> reference_of(const keys::key_ref& k, const scenario& nominal,
                                   const scenario& current) {
  if (k.row->reference)
    return k.row->reference(nominal, k.item);
  return k.row->get(current, k.item);
}

}  // namespace

dispersion_plan make_plan(scenario nominal, std::vector<dispersion> dispersions) {
  dispersion_plan plan{.nominal = std::move(nominal), .dispersions = {}, .targets = {}};
  if (plan.nominal.guidance.mode != guidance_mode::none)
    plan.onboard = std::make_shared<const scenario>(plan.nominal);
  std::vector<keys::key_ref> targets;
  for (std::size_t i = 0; i < dispersions.size(); ++i) {
    const dispersion& d = dispersions[i];
    keys::key_ref ref = keys::resolve_key(plan.nominal, d.key, d.key);
    if (!ref.row->dispersible || !ref.row->numeric()) {
      throw input_error(d.key +
                        ": not a key that can be dispersed (`reentry keys` lists those "
                        "that can)");
    }
    for (const keys::key_ref& earlier : targets) {
      if (earlier.row == ref.row && earlier.item == ref.item)
        throw input_error(d.key + ": dispersed twice");
    }
    // A value other keys imply is given to the nominal first (burn.time's solved time).
    if (ref.row->pin) {
      if (std::string why = ref.row->pin(plan.nominal, ref.item); !why.empty())
        throw input_error(d.key + ": " + why);
    }
    const std::optional<double> value = ref.row->get(plan.nominal, ref.item);
    if (!value) {
      // Why there is nothing to disperse: the setter says (a table's coefficient, no orbit).
      scenario probe = plan.nominal;
      std::string why = ref.row->set(probe, ref.item, 0.0);
      if (why.empty())
        why = "the scenario has no value of it to disperse";
      throw input_error(d.key + ": " + why);
    }
    if (d.relative) {
      const std::optional<double> reference = reference_of(ref, plan.nominal, plan.nominal);
      if (!reference) {
        throw input_error(d.key + ": a relative (%) dispersion has nothing to be a fraction of; " +
                          "give it in the key's units (" + std::string(ref.row->unit) + ")");
      }
      if (*reference == 0.0) {
        throw input_error(d.key +
                          ": a relative (%) dispersion of a value that is 0; give it in the "
                          "key's units");
      }
    }
    targets.push_back(std::move(ref));
  }
  // In the order they are applied, whatever the order of the file.
  std::vector<std::size_t> order(dispersions.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto rank = [&](std::size_t i) {
      return std::pair{static_cast<int>(targets[i].row->stage), registry_index(targets[i].row)};
    };
    return rank(a) < rank(b) || (rank(a) == rank(b) && targets[a].item < targets[b].item);
  });
  for (std::size_t i : order) {
    plan.dispersions.push_back(std::move(dispersions[i]));
    plan.targets.push_back(std::move(targets[i]));
  }
  return plan;
}

dispersed_scenario disperse(const dispersion_plan& plan, std::uint64_t seed, std::uint64_t index) {
  std::vector<double> offsets(plan.dispersions.size());
  const std::uint64_t key = sample_key(seed, index);
  for (std::size_t j = 0; j < offsets.size(); ++j)
    offsets[j] = draw_offset(plan.dispersions[j], to_open_unit(sample_word(key, j)));
  return apply_dispersions(plan, offsets);
}

dispersed_scenario apply_dispersions(const dispersion_plan& plan, std::span<const double> offsets) {
  dispersed_scenario out;
  out.s = plan.nominal;
  if (plan.onboard && !out.s.guidance.nominal)
    out.s.guidance.nominal = plan.onboard;
  // A value stays NaN (an empty field) until applied: a sample that fails at a dispersion has
  // no values for the ones after it, rather than zeros it never drew.
  out.value.assign(plan.dispersions.size(), std::numeric_limits<double>::quiet_NaN());
  scenario& s = out.s;
  const auto fail = [&](sample_status status, std::string reason) {
    out.status = status;
    out.reason = std::move(reason);
    return out;
  };
  // The burn as made must still reach the entry before anything that depends on it is drawn.
  const auto burn_reaches_entry = [&]() -> std::optional<std::string> {
    if (!s.orbit)
      return std::nullopt;
    if (!flown_flight_path_angle(s))
      return "with the dispersed burn the orbit does not reach the entry altitude";
    return std::nullopt;
  };
  bool burn_checked = false;
  try {
    for (std::size_t j = 0; j < plan.dispersions.size(); ++j) {
      const dispersion& d = plan.dispersions[j];
      const keys::key_ref& k = plan.targets[j];
      if (k.row->stage == keys::apply_stage::after_burn && !burn_checked) {
        burn_checked = true;
        if (const auto why = burn_reaches_entry())
          return fail(sample_status::no_entry, *why);
      }
      const std::optional<double> nominal = k.row->get(s, k.item);
      const std::optional<double> reference = reference_of(k, plan.nominal, s);
      if (!nominal || (d.relative && !reference))
        return fail(sample_status::invalid_input, d.key + ": no nominal value in this sample");
      const double value = *nominal + (d.relative ? offsets[j] * *reference : offsets[j]);
      out.value[j] = value;
      if (std::string why = k.row->set(s, k.item, value); !why.empty())
        return fail(sample_status::invalid_input, d.key + ": " + why);
    }
    if (!burn_checked) {
      if (const auto why = burn_reaches_entry())
        return fail(sample_status::no_entry, *why);
    }
  } catch (const input_error& e) {
    return fail(sample_status::invalid_input, e.what());
  }
  const problem p = first_problem(validate(s));
  if (!p.message.empty())
    return fail(sample_status::invalid_input, p.key + ": " + p.message);
  return out;
}

}  // namespace reentry::analysis
