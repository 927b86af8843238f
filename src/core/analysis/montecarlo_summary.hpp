#pragma once
// The summary of a Monte Carlo, accumulated one sample at a time in index order (so it is the
// same for any number of threads or processes). The 10 quantities of each flown sample go to a
// value_store, read back in passes for the exact statistics: in memory by default (80 bytes a
// sample), or a store of the caller's (io/spill_value_store: memory independent of the count).
#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "core/analysis/footprint.hpp"
#include "core/analysis/montecarlo.hpp"
#include "core/analysis/statistics.hpp"
#include "core/analysis/value_store.hpp"

namespace reentry::analysis {

struct limits {
  // Sensed load [g0], judged on the flight's peak or the touchdown's, whichever is larger (the
  // thesis's "during the reentry or impact"; the corridor's --phase all).
  std::optional<double> max_load_g;
  bool max_load_from_scenario = false;  // the scenario's [requirements] max_load (no --max-load)
  std::optional<double> max_heat_flux_w_m2;
  std::optional<double> max_heat_load_j_m2;
};

// The quantities summarized, in this order.
enum class summary_quantity {
  peak_load_g,
  entry_max_load_g,  // before the first deployment (the flight's peak without parachutes)
  peak_heat_flux_w_m2,
  heat_load_j_m2,
  end_velocity_m_s,           // Earth-relative
  end_inertial_velocity_m_s,  // inertial
  end_latitude_rad,
  end_longitude_rad,
  downrange_m,
  guidance_miss_m,  // 0 for an unguided sample (reported for a guided plan only)
};
inline constexpr std::size_t summary_quantity_count = 10;
const char* to_string(summary_quantity q);

struct limit_result {
  std::size_t breaking = 0;  // flown samples above the limit
  std::size_t of = 0;        // flown samples
  proportion_interval interval;
};

class summary_accumulator {
 public:
  explicit summary_accumulator(limits l = {}, std::unique_ptr<value_store> store = nullptr);

  // Adds the next sample (index order is the caller's duty).
  void add(const sample_result& r);

  [[nodiscard]] std::size_t finished() const { return m_finished; }
  [[nodiscard]] std::size_t flown() const { return m_values->size(); }
  [[nodiscard]] std::size_t count(sample_outcome o) const {
    return m_outcomes[static_cast<std::size_t>(o)];
  }
  // Computed for all quantities at the first call after an add (passes over the store).
  [[nodiscard]] summary_statistics statistics(summary_quantity q) const;
  [[nodiscard]] const limits& limit_values() const { return m_limits; }
  // Present for the limits given.
  [[nodiscard]] std::optional<limit_result> load_limit() const;
  [[nodiscard]] std::optional<limit_result> heat_flux_limit() const;
  [[nodiscard]] std::optional<limit_result> heat_load_limit() const;
  // The landing footprint: the samples ending on the ground or at the stop altitude (as
  // reentry_plot.footprint takes them), in the order added; its ellipse by footprint.hpp.
  [[nodiscard]] const footprint_accumulator& footprint() const { return m_footprint; }

  // From now on the landed samples' site_miss_m (a plan with a site) are kept for their
  // statistics: in memory, or in the caller's store (of width 1, empty).
  void measure_site_misses(std::unique_ptr<value_store> store = nullptr);
  [[nodiscard]] bool measures_site_misses() const { return m_site_values != nullptr; }
  // Of the landed samples' misses (count 0 when none landed, or none are measured).
  [[nodiscard]] summary_statistics site_miss_statistics() const;

 private:
  limit_result make(std::size_t breaking) const;

  limits m_limits;
  std::size_t m_finished = 0;
  std::array<std::size_t, sample_outcome_count> m_outcomes{};
  std::unique_ptr<value_store> m_values;
  mutable std::vector<summary_statistics> m_statistics;  // empty: not computed since the last add
  std::size_t m_load_breaking = 0;
  std::size_t m_heat_flux_breaking = 0;
  std::size_t m_heat_load_breaking = 0;
  footprint_accumulator m_footprint;
  std::unique_ptr<value_store> m_site_values;
  // None: not computed since the last add.
  mutable std::optional<summary_statistics> m_site_statistics;
};

// The k-sigma landing ellipse seen from a site (montecarlo --site): the site projected as the
// landing points are (east and north about their mean on the footprint's sphere, the longitude
// taken within 180 deg of the mean's), the ellipse's centre from the site, its great-circle
// distance, and the site's distance from the centre in sigmas (the Mahalanobis distance of the
// covariance).
struct ellipse_about_site {
  double centre_north_m = 0.0;     // the ellipse's centre north of the site
  double centre_east_m = 0.0;      // and east of it
  double centre_distance_m = 0.0;  // on the great circle, not the projection's hypot
  double site_sigma = 0.0;         // k sqrt(u^2 / a^2 + v^2 / b^2) on the axes: <= k inside
  bool site_inside = false;
};
ellipse_about_site about_site(const footprint_ellipse& e, double site_latitude_rad,
                              double site_longitude_rad);

}  // namespace reentry::analysis
