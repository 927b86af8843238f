#include "io/trajectory_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "core/scenario/models.hpp"
#include "core/units.hpp"
#include "io/number_format.hpp"
#include "io/output_units.hpp"
#include "io/utc_time.hpp"

namespace reentry::io {
namespace {

constexpr double to_deg = 1.0 / units::deg;

using Q = output_quantity;

// Ten significant digits; -0 printed as 0; a value that is not finite an empty field.
std::string number(double v) {
  return csv_number(v, 10);
}

}  // namespace

std::string planet_label(const constant_set& c) {
  const constant_set named = constant_set_named(c.name);
  const bool same = c.gravitational_parameter_m3_s2 == named.gravitational_parameter_m3_s2 &&
                    c.radius_m == named.radius_m && c.flattening == named.flattening &&
                    c.j2 == named.j2 && c.rotation_rate_rad_s == named.rotation_rate_rad_s &&
                    c.standard_gravity_m_s2 == named.standard_gravity_m_s2;
  return same ? std::string(c.name) : fmt::format("custom from {}", c.name);
}

computed_outputs computed_outputs_of(const scenario& s) {
  return {.heating = s.vehicle.nose_radius_m.has_value(), .parachutes = !s.parachutes.empty()};
}

std::string trajectory_csv_header(bool english) {
  const output_units u{english};
  const auto unit = [&](Q q) { return u.unit(q).column; };
  return fmt::format(
      "time_s,altitude_{0},velocity_{1},inertial_velocity_{1},flight_path_angle_deg,"
      "inertial_flight_path_angle_deg,heading_deg,"
      "latitude_deg,longitude_deg,downrange_{5},crossrange_{5},density_{2},mach,"
      "dynamic_pressure_{3},load_g,load_thesis_g,heat_flux_{6},heat_load_{7},cl,cd,"
      "bank_command_deg,bank_deg,"
      "parachute_drag_area_{4},altitude_kind,event\n",
      unit(Q::length), unit(Q::speed), unit(Q::density), unit(Q::pressure), unit(Q::area),
      unit(Q::distance), unit(Q::heat_flux), unit(Q::heat_load));
}

std::string trajectory_csv_row(const trajectory_sample& s, std::string_view events,
                               const scenario& scn, bool english) {
  const output_units u{english};
  const computed_outputs computed = computed_outputs_of(scn);
  const auto in = [&](Q q, double v) { return number(u.value(q, v)); };
  // Not computed: an empty field, not a zero.
  const auto heat = [&](Q q, double v) { return computed.heating ? in(q, v) : std::string(); };
  return fmt::format(
      "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
      number(s.time_s), in(Q::length, s.altitude_m), in(Q::speed, s.relative_velocity_m_s),
      in(Q::speed, s.velocity_m_s), number(s.flight_path_angle_rad * to_deg),
      number(s.inertial_flight_path_angle_rad * to_deg), number(s.heading_rad * to_deg),
      number(s.latitude_rad * to_deg), number(s.longitude_rad * to_deg),
      in(Q::distance, s.downrange_m), in(Q::distance, s.crossrange_m),
      in(Q::density, s.density_kg_m3), s.mach ? number(*s.mach) : std::string(),
      in(Q::pressure, s.dynamic_pressure_pa), number(s.load_g), number(s.load_thesis_g),
      heat(Q::heat_flux, s.heat_flux_w_m2), heat(Q::heat_load, s.heat_load_j_m2),
      number(s.lift_coefficient), number(s.drag_coefficient),
      s.bank_command_rad ? number(*s.bank_command_rad * to_deg) : std::string(),
      number(s.bank_rad * to_deg),
      computed.parachutes ? in(Q::area, s.parachute_drag_area_m2) : std::string(),
      to_string(scn.planet.altitude), events);
}

std::string trajectory_csv(const trajectory_result& r, const scenario& scn, bool english) {
  std::multimap<double, std::string> event_at;
  for (const auto& e : r.events)
    event_at.emplace(e.state.time_s, e.name);
  std::string out = trajectory_csv_header(english);
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    const trajectory_sample& s = r.samples[i];
    // The events at a time name one row, the last at that time (the state after them: a bank
    // reversal's new command, a parachute's new area), not the row the output step wrote there.
    std::string events;
    if (i + 1 == r.samples.size() || r.samples[i + 1].time_s != s.time_s) {
      const auto [first, last] = event_at.equal_range(s.time_s);
      for (auto it = first; it != last; ++it)
        events += (events.empty() ? "" : ";") + it->second;
    }
    out += trajectory_csv_row(s, events, scn, english);
  }
  return out;
}

nlohmann::json summary_json(const trajectory_result& r, const scenario& s) {
  using nlohmann::json;
  const computed_outputs computed = computed_outputs_of(s);
  // A quantity the run did not compute is null, not 0.
  const auto heat = [&](double v) { return computed.heating ? json(v) : json(); };
  json j;
  j["scenario"] = s.name;
  j["method"] = r.method;
  j["atmosphere"] = atmosphere_description(s.atmosphere);
  // The UTC of the run's t = 0: the burn's, else the scenario's entry time.
  const std::optional<double> start_utc =
      r.burn ? std::optional<double>(r.burn->unix_utc_s) : s.entry.epoch_unix_s;
  // From a burn the entry state is that of the interface crossing, if the run reached it.
  const bool entered = !r.burn || r.interface_time_s.has_value();
  const auto at_entry = [&](double v) { return entered ? json(v) : json(); };
  if (const auto& b = r.burn) {
    j["burn_time_utc"] = format_utc(b->unix_utc_s);
    j["burn_time_s"] = b->time_s;
    j["burn_delta_v_m_s"] = b->delta_v_m_s;
    j["burn_latitude_deg"] = b->geodetic.latitude_rad * to_deg;
    j["burn_longitude_deg"] = b->geodetic.longitude_rad * to_deg;
    j["burn_altitude_m"] = b->geodetic.altitude_m;
    // Null for an impulsive burn.
    j["burn_duration_s"] = b->finite ? json(b->finite->plan.duration_s) : json();
    j["propellant_mass_kg"] = b->finite ? json(b->finite->plan.propellant_mass_kg) : json();
    j["interface_time_s"] = r.interface_time_s ? json(*r.interface_time_s) : json();
  }
  if (r.deorbit) {
    j["delta_v_m_s"] = r.deorbit->delta_v_m_s;
    j["apogee_inertial_velocity_m_s"] = r.deorbit->apogee_velocity_m_s;
    j["apogee_inertial_velocity_after_burn_m_s"] = r.deorbit->apogee_velocity_after_burn_m_s;
    j["apogee_burn_m_s"] = r.deorbit->apogee_burn_m_s;
    j["entry_burn_m_s"] = r.deorbit->entry_burn_m_s;
  } else {
    j["delta_v_m_s"] = nullptr;
  }
  j["altitude_kind"] = to_string(s.planet.altitude);
  j["planet_shape"] = to_string(s.planet.shape);
  j["entry_frame"] = to_string(s.entry.frame);
  if (r.burn) {
    j["entry_time_utc"] =
        entered ? json(format_utc(r.burn->unix_utc_s + *r.interface_time_s)) : json();
  } else {
    j["entry_time_utc"] = s.entry.epoch_unix_s ? json(format_utc(*s.entry.epoch_unix_s)) : json();
  }
  // Unprefixed speeds and angles are Earth-relative; inertial ones say so (docs/trajectory.md).
  j["entry_velocity_m_s"] = at_entry(r.entry.relative_velocity_m_s);
  j["entry_inertial_velocity_m_s"] = at_entry(r.entry.velocity_m_s);
  j["entry_altitude_m"] = at_entry(r.entry.altitude_m);
  if (r.burn)
    j["entry_radius_m"] = r.interface_radius_m ? json(*r.interface_radius_m) : json();
  else
    j["entry_radius_m"] = norm(entry_position_m(s));
  j["entry_flight_path_angle_deg"] = at_entry(r.entry.flight_path_angle_rad * to_deg);
  j["entry_inertial_flight_path_angle_deg"] =
      at_entry(r.entry.inertial_flight_path_angle_rad * to_deg);
  j["entry_heading_deg"] = at_entry(r.entry.heading_rad * to_deg);
  j["entry_inertial_heading_deg"] = at_entry(r.entry.inertial_heading_rad * to_deg);
  j["entry_latitude_deg"] = at_entry(r.entry.latitude_rad * to_deg);
  j["entry_longitude_deg"] = at_entry(r.entry.longitude_rad * to_deg);
  j["max_load_g"] = r.max_load.load_g;
  j["max_load_altitude_m"] = r.max_load.altitude_m;
  j["max_load_time_s"] = r.max_load.time_s;
  j["max_load_velocity_m_s"] = r.max_load.relative_velocity_m_s;
  j["max_load_inertial_velocity_m_s"] = r.max_load.velocity_m_s;
  // The peaks by phase (docs/trajectory.md, "Loads"): the entry's before the first deployment
  // (the flight's without parachutes), the largest opening's (null without parachutes; each
  // canopy's in parachute_events) and the touchdown's (touchdown_load_g, below).
  j["entry_max_load_g"] = r.entry_max_load.load_g;
  j["entry_max_load_altitude_m"] = r.entry_max_load.altitude_m;
  j["entry_max_load_time_s"] = r.entry_max_load.time_s;
  {
    std::optional<double> opening;
    for (const parachute_event& p : r.parachutes)
      opening = std::max(opening.value_or(0.0), p.peak_opening_load_g);
    j["opening_max_load_g"] = opening ? json(*opening) : json();
  }
  const phase_of_load max_phase = max_load_phase(r);
  j["max_load_phase"] = to_string(max_phase.phase);
  j["max_load_parachute"] = max_phase.parachute.empty() ? json() : json(max_phase.parachute);
  j["max_heat_flux_w_m2"] = heat(r.max_heat_flux.heat_flux_w_m2);
  j["max_heat_flux_altitude_m"] = heat(r.max_heat_flux.altitude_m);
  j["max_heat_flux_time_s"] = heat(r.max_heat_flux.time_s);
  j["heat_load_j_m2"] = heat(r.final_state.heat_load_j_m2);
  j["outcome"] = to_string(r.end);
  j["end_cause"] = r.end_cause.empty() ? json(nullptr) : json(r.end_cause);
  j["end_time_s"] = r.final_state.time_s;
  j["end_altitude_m"] = r.final_state.altitude_m;
  j["end_velocity_m_s"] = r.final_state.relative_velocity_m_s;
  j["end_inertial_velocity_m_s"] = r.final_state.velocity_m_s;
  j["end_flight_path_angle_deg"] = r.final_state.flight_path_angle_rad * to_deg;
  j["end_inertial_flight_path_angle_deg"] = r.final_state.inertial_flight_path_angle_rad * to_deg;
  j["end_latitude_deg"] = r.final_state.latitude_rad * to_deg;
  j["end_longitude_deg"] = r.final_state.longitude_rad * to_deg;
  j["downrange_m"] = r.final_state.downrange_m;
  j["crossrange_m"] = r.final_state.crossrange_m;
  const auto utc_at = [&](double t) {
    return start_utc ? json(format_utc(*start_utc + t)) : json();
  };
  const auto or_null = [](const std::optional<double>& v) { return v ? json(*v) : json(); };
  const std::optional<touchdown_state>& td = r.touchdown;
  j["touchdown_velocity_m_s"] = td ? json(td->velocity_m_s) : json();
  j["touchdown_vertical_velocity_m_s"] = td ? json(td->vertical_velocity_m_s) : json();
  j["touchdown_time_s"] = td ? json(td->state.time_s) : json();
  j["touchdown_time_utc"] = td ? utc_at(td->state.time_s) : json();
  j["touchdown_latitude_deg"] = td ? json(td->state.latitude_rad * to_deg) : json();
  j["touchdown_longitude_deg"] = td ? json(td->state.longitude_rad * to_deg) : json();
  j["touchdown_impact_energy_j"] = td ? json(td->impact_energy_j) : json();
  j["touchdown_terminal_velocity_m_s"] = td ? json(td->terminal_velocity_m_s) : json();
  j["touchdown_load_g"] = td ? or_null(td->load_g) : json();
  json chutes = json::array();
  for (const parachute_event& p : r.parachutes) {
    chutes.push_back({{"name", p.name},
                      {"time_s", p.deployed.time_s},
                      {"altitude_m", p.deployed.altitude_m},
                      {"mach", p.deployed.mach ? json(*p.deployed.mach) : json()},
                      {"dynamic_pressure_pa", p.deployed.dynamic_pressure_pa},
                      {"velocity_m_s", p.deployed.relative_velocity_m_s},
                      {"peak_opening_load_g", p.peak_opening_load_g},
                      {"peak_opening_load_time_s", p.peak_opening_load_time_s},
                      {"peak_opening_load_altitude_m", p.peak_opening_load_altitude_m},
                      {"inflated_time_s", p.inflated ? json(p.inflated->time_s) : json()}});
  }
  j["parachute_events"] = chutes;
  if (const auto& q = r.requirement) {
    const auto maybe = [](const std::optional<bool>& b) { return b ? json(*b) : json(); };
    j["load_requirement"] = {{"limit_g", q->limit_g},
                             {"entry_g", q->entry_g},
                             {"entry_ok", q->entry_ok},
                             {"opening_g", or_null(q->opening_g)},
                             {"opening_ok", maybe(q->opening_ok)},
                             {"touchdown_g", or_null(q->touchdown_g)},
                             {"touchdown_ok", maybe(q->touchdown_ok)}};
  } else {
    j["load_requirement"] = nullptr;
  }
  // Guidance (docs/guidance.md): null where not computed (an unguided run, or guidance that
  // never reached its terminal condition).
  const guidance_result* g = r.guidance ? &*r.guidance : nullptr;
  j["guidance_mode"] = to_string(s.guidance.mode);
  j["guidance_miss_m"] = g ? or_null(g->miss_m) : json();
  j["guidance_downrange_error_m"] = g ? or_null(g->downrange_error_m) : json();
  j["guidance_crossrange_error_m"] = g ? or_null(g->crossrange_error_m) : json();
  j["guidance_target_latitude_deg"] = g ? json(g->target_latitude_rad * to_deg) : json();
  j["guidance_target_longitude_deg"] = g ? json(g->target_longitude_rad * to_deg) : json();
  j["guidance_end_time_s"] = g && g->end ? json(g->end->state.time_s) : json();
  j["guidance_end_altitude_m"] = g && g->end ? json(g->end->state.altitude_m) : json();
  j["guidance_end_velocity_m_s"] = g && g->end ? json(g->end->state.relative_velocity_m_s) : json();
  j["bank_reversals"] = g ? json(g->bank_reversals) : json();
  j["guidance_cycles"] = g ? json(g->cycles) : json();
  j["predictor_runs"] = g ? json(g->predictor_runs) : json();
  j["guidance_load_limit_g"] = g ? or_null(g->load_limit_g) : json();
  j["guidance_max_load_g"] = g ? json(g->max_load_g) : json();
  j["load_limit_held"] = g && g->load_limit_held ? json(*g->load_limit_held) : json();
  j["steps"] = r.steps;
  j["rejected_steps"] = r.rejected_steps;
  j["function_evaluations"] = r.function_evaluations;
  json events = json::array();
  for (const auto& e : r.events) {
    events.push_back({{"name", e.name},
                      {"time_s", e.state.time_s},
                      {"altitude_m", e.state.altitude_m},
                      {"velocity_m_s", e.state.relative_velocity_m_s},
                      {"inertial_velocity_m_s", e.state.velocity_m_s},
                      {"load_g", e.state.load_g},
                      {"heat_flux_w_m2", heat(e.state.heat_flux_w_m2)},
                      {"utc", utc_at(e.state.time_s)}});
  }
  j["events"] = events;
  return j;
}

std::string summary_text(const trajectory_result& r, const scenario& s, bool english) {
  const output_units u{english};
  const auto len = [&](double m) {
    return cell(std::round(u.value(Q::length, m)), "{:.0f}") + " " +
           std::string(u.unit(Q::length).text);
  };
  // The ranges: m (to the metre) or nmi (to the thousandth, 1.852 m). (The guidance's miss, a
  // few metres to kilometres, stays in m or ft, to the metre or the foot.)
  const auto range = [&](double m) {
    return english ? cell(u.value(Q::distance, m), "{:.3f}") + " nmi" : len(m);
  };
  const auto spd = [&](double v) {
    return fmt::format("{:.1f} {}", u.value(Q::speed, v), u.unit(Q::speed).text);
  };
  // The rest to four significant digits, in the unit of its quantity.
  const auto g4 = [&](Q q, double v) {
    return fmt::format("{:.4g} {}", u.value(q, v), u.unit(q).text);
  };
  const auto prs = [&](double p) { return g4(Q::pressure, p); };
  std::string out;
  out += fmt::format("{}\n", s.name.empty() ? s.source : s.name);
  out += fmt::format("  method {}, atmosphere {}, planet {} ({}, {}{}); altitudes {}\n", r.method,
                     atmosphere_description(s.atmosphere), planet_label(s.planet.constants),
                     to_string(s.planet.shape), to_string(s.planet.gravity),
                     s.planet.rotation ? ", rotating" : "", to_string(s.planet.altitude));
  const std::optional<double> start_utc =
      r.burn ? std::optional<double>(r.burn->unix_utc_s) : s.entry.epoch_unix_s;
  if (const auto& b = r.burn) {
    const burn_settings& given = *s.burn;
    out += fmt::format(
        "  burn               {} (pitch {:.3f} deg, yaw {:.3f} deg from retrograde) at {}, "
        "{:.3f} s after the orbit's epoch\n"
        "                     latitude {:.4f} deg, longitude {:.4f} deg, {} altitude (geodetic)\n",
        spd(b->delta_v_m_s), given.pitch_rad * to_deg, given.yaw_rad * to_deg,
        format_utc(b->unix_utc_s), b->time_s, b->geodetic.latitude_rad * to_deg,
        b->geodetic.longitude_rad * to_deg, len(b->geodetic.altitude_m));
    if (const auto& f = b->finite) {
      const double half = 0.5 * f->plan.duration_s;
      out += fmt::format(
          "  finite burn        thrust {:.6g} {}, specific impulse {:.6g} s: {:.3f} s, from "
          "t = {:.3f} s to {:.3f} s about its time\n"
          "                     propellant {:.3f} {} ({:.3f} {} at its start, {:.3f} {} after "
          "it, {:.6g} {})\n",
          u.value(Q::force, f->thrust_n), u.unit(Q::force).text, f->specific_impulse_s,
          f->plan.duration_s, -half, half, u.value(Q::mass, f->plan.propellant_mass_kg),
          u.unit(Q::mass).text, u.value(Q::mass, f->plan.initial_mass_kg), u.unit(Q::mass).text,
          u.value(Q::mass, f->plan.final_mass_kg), u.unit(Q::mass).text,
          u.value(Q::mass_flow, f->plan.mass_flow_kg_s), u.unit(Q::mass_flow).text);
    }
    if (r.interface_time_s) {
      out += fmt::format("  entry interface    {:.2f} s after the burn ({})\n", *r.interface_time_s,
                         format_utc(b->unix_utc_s + *r.interface_time_s));
    } else {
      out +=
          fmt::format("  entry interface    not reached (the run ended: {})\n", to_string(r.end));
    }
  } else if (s.entry.epoch_unix_s) {
    out += fmt::format("  entry time         {}\n", format_utc(*s.entry.epoch_unix_s));
  }
  if (r.deorbit) {
    out += fmt::format("  deorbit burn       {} at apogee ({} -> {})",
                       spd(r.deorbit->apogee_burn_m_s), spd(r.deorbit->apogee_velocity_m_s),
                       spd(r.deorbit->apogee_velocity_after_burn_m_s));
    if (r.deorbit->entry_burn_m_s != 0.0) {
      out += fmt::format(", {} at entry", spd(r.deorbit->entry_burn_m_s));
    }
    out += "\n";
  }
  if (!r.burn || r.interface_time_s) {
    out += fmt::format(
        "  entry point        {} altitude, latitude {:.4f} deg, longitude {:.4f} deg\n",
        len(r.entry.altitude_m), r.entry.latitude_rad * to_deg, r.entry.longitude_rad * to_deg);
    out += fmt::format(
        "  entry velocity     inertial {}, flight-path angle {:.3f} deg, heading {:.3f} deg\n"
        "                     relative {}, flight-path angle {:.3f} deg, heading {:.3f} deg\n",
        spd(r.entry.velocity_m_s), r.entry.inertial_flight_path_angle_rad * to_deg,
        r.entry.inertial_heading_rad * to_deg, spd(r.entry.relative_velocity_m_s),
        r.entry.flight_path_angle_rad * to_deg, r.entry.heading_rad * to_deg);
  } else {
    out += "  entry point        not computed (the entry interface was not reached)\n";
  }
  // The flight's peak, and with parachutes the phase it is in and the entry's own (before the
  // first deployment); each opening's and the touchdown's are on their lines below.
  const phase_of_load max_phase = max_load_phase(r);
  std::string phase;
  if (!r.parachutes.empty()) {
    phase = max_phase.phase == load_phase::entry ? "; the flight's, at entry"
            : max_phase.phase == load_phase::opening
                ? "; the flight's, the " + max_phase.parachute + " opening"
                : "; the flight's, under canopy";
  }
  out += fmt::format(
      "  peak load          {:.3f} g at {}, t = {:.2f} s (thesis formula: {:.3f} g){}\n",
      r.max_load.load_g, len(r.max_load.altitude_m), r.max_load.time_s, r.max_load.load_thesis_g,
      phase);
  if (!r.parachutes.empty()) {
    out += fmt::format(
        "  entry peak load    {:.3f} g at {}, t = {:.2f} s (before the first "
        "deployment)\n",
        r.entry_max_load.load_g, len(r.entry_max_load.altitude_m), r.entry_max_load.time_s);
  }
  if (computed_outputs_of(s).heating) {
    out += fmt::format("  peak heat flux     {} at {}, t = {:.2f} s\n",
                       g4(Q::heat_flux, r.max_heat_flux.heat_flux_w_m2),
                       len(r.max_heat_flux.altitude_m), r.max_heat_flux.time_s);
    out += fmt::format("  heat load          {}\n", g4(Q::heat_load, r.final_state.heat_load_j_m2));
  } else {
    out += "  peak heat flux     not computed (no nose_radius)\n";
    out += "  heat load          not computed (no nose_radius)\n";
  }
  out += fmt::format(
      "  end                {} at {}, t = {:.2f} s, {} (inertial {}), flight-path angle {:.2f} "
      "deg{}\n",
      to_string(r.end), len(r.final_state.altitude_m), r.final_state.time_s,
      spd(r.final_state.relative_velocity_m_s), spd(r.final_state.velocity_m_s),
      r.final_state.flight_path_angle_rad * to_deg,
      r.end_cause.empty() ? "" : " (" + r.end_cause + ")");
  out += fmt::format("  range              downrange {}, crossrange {}\n",
                     range(r.final_state.downrange_m), range(r.final_state.crossrange_m));
  for (const parachute_event& p : r.parachutes) {
    out += fmt::format(
        "  parachute {:<8} deployed t = {:.2f} s at {}, {}, Mach {}, q = {}; opening load "
        "{:.3f} g at t = {:.2f} s\n",
        p.name, p.deployed.time_s, len(p.deployed.altitude_m),
        spd(p.deployed.relative_velocity_m_s),
        p.deployed.mach ? fmt::format("{:.3f}", *p.deployed.mach)
                        : std::string("not computed (no speed of sound)"),
        prs(p.deployed.dynamic_pressure_pa), p.peak_opening_load_g, p.peak_opening_load_time_s);
  }
  // A canopy of the scenario that never opened is said so, not left out (its trigger was never
  // reached, or the one before it never opened: a main waits for its drogue).
  for (const parachute_settings& c : s.parachutes) {
    const bool deployed = std::any_of(r.parachutes.begin(), r.parachutes.end(),
                                      [&](const parachute_event& p) { return p.name == c.name; });
    if (!deployed) {
      out += fmt::format("  parachute {:<8} not deployed: the run ended ({}) before it opened\n",
                         c.name, to_string(r.end));
    }
  }
  if (const auto& td = r.touchdown) {
    out += fmt::format(
        "  touchdown          t = {:.2f} s{}, {} ({} vertical; terminal {}), latitude {:.4f} deg, "
        "longitude {:.4f} deg, impact energy {}{}\n",
        td->state.time_s,
        start_utc ? " (" + format_utc(*start_utc + td->state.time_s) + ")" : std::string(),
        spd(td->velocity_m_s), spd(td->vertical_velocity_m_s), spd(td->terminal_velocity_m_s),
        td->state.latitude_rad * to_deg, td->state.longitude_rad * to_deg,
        g4(Q::energy, td->impact_energy_j),
        td->load_g ? fmt::format(", load {:.3f} g", *td->load_g) : std::string());
  } else {
    out += fmt::format("  touchdown          none (the run ended: {})\n", to_string(r.end));
  }
  if (const auto& q = r.requirement) {
    const auto verdict = [&](const std::optional<double>& g, const std::optional<bool>& ok,
                             const char* none) {
      return g ? fmt::format("{:.3f} g {}", *g, *ok ? "meets it" : "EXCEEDS it")
               : std::string(none);
    };
    out += fmt::format(
        "  load limit {:.3g} g  entry {}; opening {}; touchdown {}\n", q->limit_g,
        verdict(q->entry_g, q->entry_ok, ""),
        verdict(q->opening_g, q->opening_ok,
                s.parachutes.empty() ? "none (no parachute)" : "none (no parachute deployed)"),
        verdict(q->touchdown_g, q->touchdown_ok,
                r.touchdown ? "not assessed (no [landing] stopping_distance)" : "no touchdown"));
  }
  if (const auto& g = r.guidance) {
    out += fmt::format(
        "  guidance           {}, target latitude {:.4f} deg, longitude {:.4f} deg; {} cycles, {} "
        "predictor runs, {} bank reversals\n",
        to_string(s.guidance.mode), g->target_latitude_rad * to_deg,
        g->target_longitude_rad * to_deg, g->cycles, g->predictor_runs, g->bank_reversals);
    if (g->end) {
      out += fmt::format(
          "  guidance end       t = {:.2f} s at {}, {}: miss {} (downrange {}, crossrange {})\n",
          g->end->state.time_s, len(g->end->state.altitude_m),
          spd(g->end->state.relative_velocity_m_s), len(*g->miss_m), len(*g->downrange_error_m),
          len(*g->crossrange_error_m));
    } else {
      out += "  guidance end       not reached (no miss)\n";
    }
    out += fmt::format("  guided peak load   {:.3f} g{}\n", g->max_load_g,
                       g->load_limit_g ? fmt::format(" (limit {:.3g} g: {})", *g->load_limit_g,
                                                     *g->load_limit_held ? "held" : "EXCEEDED")
                                       : std::string());
  }
  out += fmt::format("  integration        {} steps ({} rejected), {} evaluations\n", r.steps,
                     r.rejected_steps, r.function_evaluations);
  out += "  events (speeds Earth-relative)\n";
  for (const auto& e : r.events) {
    out +=
        fmt::format("    {:<22} t = {:>9.2f} s  {:>12}  {:>12}  {:.3f} g\n", e.name, e.state.time_s,
                    len(e.state.altitude_m), spd(e.state.relative_velocity_m_s), e.state.load_g);
  }
  return without_negative_zeros(out);  // (no "-0.00": a rounding, not a direction)
}

}  // namespace reentry::io
