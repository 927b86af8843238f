"""The reports: one run (`reentry report`) or one Monte Carlo (`reentry montecarlo --report`) as
one self-contained HTML page (docs/report.md). What made the page (program, revision, date, the
command, the inputs as resolved) comes from the C++ side in a metadata JSON; the results from the
run's summary JSON and CSV. Every text is escaped (html.escape); every number goes through
`number_text`: at most 6 significant digits, no "-0", and a value below 1e-9 of its quantity's
scale printed as 0 (the noise of a sum that should cancel, e.g. a crossrange of 7.7e-25 m)."""

import html
import json
import math
import os
import re
import sys

import matplotlib.pyplot as plt
import numpy as np

from . import (FOOTPRINT_RADIUS_M, PlotError, _footprint, _histogram, _montecarlo_columns,
               _mark_events, _NOT_FLOWN, _png_data_uri, draw_panel, read_table, trajectory_panels,
               write_output)

# A value whose magnitude is below NOISE_FLOOR times its quantity's scale is printed as 0: a
# scale is the largest magnitude of a table column, or for a single result its unit's typical
# size (_UNIT_SCALE: the Earth's radius for a length, orbital speed for a speed).
NOISE_FLOOR = 1e-9
SIGNIFICANT_DIGITS = 6

# The typical size of a quantity in each display unit, for the noise floor of a single value.
_UNIT_SCALE = {"m": 6.4e6, "km": 6.4e3, "ft": 2.1e7, "nmi": 3.4e3, "m/s": 8e3, "ft/s": 2.6e4,
               "deg": 180.0, "g": 1.0, "s": 1e4, "kW/m²": 1e4, "MJ/m²": 1e3, "BTU/(ft² s)": 1e3, "BTU/ft²": 1e5,
               "Pa": 1e5,
               "lbf/ft²": 2e3, "J": 1e9, "ft·lbf": 7e8}


def number_text(v, scale=None, digits=SIGNIFICANT_DIGITS):
    """v with at most `digits` significant digits, in positional notation from 1e-4 to 10^digits
    (beyond, as 1.5e-05 or 2.5e+07), trailing zeros dropped; 0 for a value below NOISE_FLOOR of
    `scale` and never "-0"; an em dash for a value that is absent (None, NaN)."""
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "—"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, int) and abs(v) < 10 ** digits:
        return str(v)
    v = float(v)
    if v == 0.0 or (scale and abs(v) < NOISE_FLOOR * abs(scale)):
        return "0"
    r = float(f"{v:.{digits}g}")
    exponent = math.floor(math.log10(abs(r)))
    if -4 <= exponent < digits:
        text = f"{r:.{max(digits - 1 - exponent, 0)}f}"
        if "." in text:
            text = text.rstrip("0").rstrip(".")
    else:
        mantissa, exp = f"{r:.{digits - 1}e}".split("e")
        if "." in mantissa:
            mantissa = mantissa.rstrip("0").rstrip(".")
        text = f"{mantissa}e{exp}"
    return "0" if text in ("-0", "0") else text


# ---------------------------------------------------------------------------------------------
# Units: the summary is SI; the report shows each quantity in its kind's unit of the chosen system
# (docs/units.md). (kind) -> {system: (unit, factor from SI)}.
_FT = 0.3048
_LB = 0.45359237
_LBF = _LB * 9.80665
# The International Table BTU over a square foot: 1055.05585262 J / 0.09290304 m2 (NIST SP 811
# B.8; io/output_units.hpp), in J/m2 (and W/m2 for a BTU/(ft2 s)).
_BTU_PER_FT2 = 1055.05585262 / _FT ** 2
_KINDS = {
    "altitude": {"si": ("km", 1e-3), "english": ("ft", 1 / _FT)},
    "range": {"si": ("km", 1e-3), "english": ("nmi", 1 / 1852.0)},
    "speed": {"si": ("m/s", 1.0), "english": ("ft/s", 1 / _FT)},
    "angle": {"si": ("deg", 1.0), "english": ("deg", 1.0)},
    "load": {"si": ("g", 1.0), "english": ("g", 1.0)},
    "time": {"si": ("s", 1.0), "english": ("s", 1.0)},
    # Heat stays SI in both (the thesis has no heating: the trajectory CSV does the same).
    "heat_flux": {"si": ("kW/m²", 1e-3), "english": ("BTU/(ft² s)", 1 / _BTU_PER_FT2)},
    "heat_load": {"si": ("MJ/m²", 1e-6), "english": ("BTU/ft²", 1 / _BTU_PER_FT2)},
    "pressure": {"si": ("Pa", 1.0), "english": ("lbf/ft²", _FT ** 2 / _LBF)},
    "energy": {"si": ("J", 1.0), "english": ("ft·lbf", 1 / (_FT * _LBF))},
    "mach": {"si": ("", 1.0), "english": ("", 1.0)},
    "count": {"si": ("", 1.0), "english": ("", 1.0)},
}

# The inputs' SI units (as the C++ side writes them) in English units: (unit, factor from SI).
_ENGLISH_INPUT = {"m": ("ft", 1 / _FT), "m/s": ("ft/s", 1 / _FT), "kg": ("lb", 1 / _LB),
                  "m2": ("ft²", 1 / _FT ** 2), "kg/m2": ("lb/ft²", _FT ** 2 / _LB),
                  "Pa": ("lbf/ft²", _FT ** 2 / _LBF), "kg/m3": ("slug/ft³", _FT ** 3 / 14.593902937206364),
                  "m/s2": ("ft/s²", 1 / _FT), "m3/s2": ("ft³/s²", 1 / _FT ** 3)}
_PRETTY_UNIT = {"m2": "m²", "kg/m2": "kg/m²", "kg/m3": "kg/m³", "m/s2": "m/s²", "m3/s2": "m³/s²",
                "deg/s2": "deg/s²", "W/m2": "W/m²", "J/m2": "J/m²"}


class Units:
    def __init__(self, system):
        if system not in ("si", "english"):
            raise PlotError(f"--units {system!r}: expected si or english")
        self.system = system

    def unit(self, kind):
        return _KINDS[kind][self.system][0]

    def value(self, kind, si):
        if si is None:
            return None
        return si * _KINDS[kind][self.system][1]

    def text(self, kind, si, scale=None):
        v = self.value(kind, si)
        if scale is None:
            scale = _UNIT_SCALE.get(self.unit(kind))
        return number_text(v, scale)

    def input(self, value, unit):
        """An input's value and unit as shown: SI as given, or English."""
        if self.system == "english" and unit in _ENGLISH_INPUT:
            u, f = _ENGLISH_INPUT[unit]
            return value * f, u
        return value, _PRETTY_UNIT.get(unit, unit)


def _e(text):
    return html.escape(str(text), quote=True)


# ---------------------------------------------------------------------------------------------
# Pieces of the page

_STYLE = """
body { font-family: sans-serif; margin: 2em auto; max-width: 1150px; color: #222; line-height: 1.35; }
h1 { margin-bottom: 0.2em; } h2 { border-bottom: 1px solid #ccc; padding-bottom: 0.2em; margin-top: 1.6em; }
table { border-collapse: collapse; margin: 0.6em 0 1em 0; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: left; font-size: 0.9em; vertical-align: top; }
th { background: #f3f3f3; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
td.utc { white-space: nowrap; }
tr.group th { background: #e4e9f0; text-align: left; }
.verdict-met { color: #0a6b1f; background: #e3f4e6; font-weight: bold; }
.verdict-not-met { color: #a40e0e; background: #fbe3e3; font-weight: bold; }
.verdict-none { color: #555; font-style: italic; }
.figures { display: flex; flex-wrap: wrap; gap: 1em; }
figure { margin: 0; flex: 0 1 560px; } figcaption { text-align: center; font-size: 0.9em; }
img { max-width: 100%; }
code { font-size: 0.92em; }
.note { color: #555; font-size: 0.9em; }
"""


def _page(title, body):
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{_e(title)}: reentry report</title>
<style>{_STYLE}</style></head>
<body>
{body}
<script>
// For tests and readers: how many figures the browser decoded.
window.addEventListener("load", function () {{
  var imgs = Array.prototype.slice.call(document.images);
  document.body.setAttribute("data-figures", imgs.length);
  document.body.setAttribute("data-figures-rendered",
    imgs.filter(function (i) {{ return i.complete && i.naturalWidth > 0; }}).length);
}});
</script>
</body></html>
"""


# The SI unit a summary key ends with (the summary is SI whatever --units says): left off where the
# report names the quantity beside its unit column, so that an English page does not show
# `downrange_m` in nmi.
_SI_SUFFIX = re.compile(r"_(m_s|w_m2|j_m2|m2|m|kg|g|deg|s|pa)$")


def _quantity_name(key):
    return _SI_SUFFIX.sub("", key).replace("_", " ")


def _write(out, page):
    """The page to `out` (write_output: through a temporary renamed over it, or directly to a
    FIFO or device), or to standard output for -."""
    if out == "-":
        sys.stdout.write(page)
        sys.stdout.flush()
        return
    write_output(out, page.encode("utf-8"), "report")


def _provenance(meta, kind):
    """The table of what made the report. The version line is `reentry --version`'s."""
    version = f"{meta.get('program', 'reentry')} {meta.get('version', '?')} " \
              f"(git revision {meta.get('git_revision', 'unknown')})"
    rows = [("scenario", "scenario", meta.get("scenario") or "(no name)"),
            ("scenario-file", "scenario file", meta.get("scenario_file", "")),
            ("kind", "report", kind),
            ("version", "program", version),
            ("date", "date (UTC)", meta.get("date_utc", "")),
            ("command", "command", meta.get("command", "")),
            ("units", "units", "SI" if meta.get("units", "si") == "si" else
             "English (ft, ft/s, lb, nmi, BTU)")]
    # Verbatim: names, paths, revisions, dates and the command are text, not numbers to format.
    body = "\n".join(f'<tr><th>{_e(label)}</th><td class="verbatim" id="prov-{ident}">'
                     f"{'<code>' + _e(v) + '</code>' if ident in ('command', 'scenario-file') else _e(v)}"
                     "</td></tr>" for ident, label, v in rows)
    return f'<table id="provenance">\n{body}\n</table>'


_TABLE_TITLES = {"scenario": "Scenario", "planet": "Planet", "orbit": "Orbit", "burn": "Burn",
                 "entry": "Entry state (as given)", "vehicle": "Vehicle",
                 "aerodynamics": "Aerodynamics", "atmosphere": "Atmosphere",
                 "integrator": "Integrator", "stop": "Stop", "events": "Events",
                 "parachute": "Parachutes", "landing": "Landing", "requirements": "Requirements",
                 "output": "Output", "guidance": "Guidance",
                 "guidance.predictor": "Guidance: onboard predictor"}


def _inputs_table(meta, units):
    """Every key of the resolved scenario, by table, with its value and unit."""
    parts = []
    for group in meta.get("inputs", []):
        table = group["table"]
        parts.append(f'<tr class="group"><th colspan="4">{_e(_TABLE_TITLES.get(table, table))}'
                     "</th></tr>")
        for row in group["rows"]:
            key = row["key"]
            note = row.get("derived", "")
            if "text" in row:
                value, unit = _e(row["text"]), ""
                cls = ""
            else:
                v, unit = units.input(row["value"], row.get("unit", ""))
                text = str(int(v)) if row.get("integer") else number_text(v)
                value, cls = _e(text), ' class="num"'
            parts.append(f'<tr data-key="{_e(key)}"><td>{_e(key)}</td><td{cls}>{value}</td>'
                         f"<td>{_e(unit)}</td><td>{_e('derived: ' + note if note else '')}</td>"
                         "</tr>")
    head = "<tr><th>key</th><th>value</th><th>unit</th><th>note</th></tr>"
    return f'<table id="inputs">\n{head}\n' + "\n".join(parts) + "\n</table>"


def _verdict(ok, limit):
    """(CSS class, words) of the load requirement's verdict for one phase."""
    if limit is None:
        return "verdict-none", "no requirement ([requirements] max_load not set)"
    if ok is None:
        return "verdict-none", "not assessed"
    return ("verdict-met", f"met (limit {number_text(limit)} g)") if ok else \
        ("verdict-not-met", f"not met (limit {number_text(limit)} g)")


class _Results:
    """The rows of the key-results table: quantity, value, unit, phase or note."""

    def __init__(self, units):
        self.units = units
        self.rows = []

    def group(self, title):
        self.rows.append(f'<tr class="group"><th colspan="4">{_e(title)}</th></tr>')

    def add(self, key, label, kind, si, note="", verdict=None):
        if si is None:
            return
        value = self.units.text(kind, si) if kind != "text" else str(si)
        unit = self.units.unit(kind) if kind != "text" else ""
        cls = ' class="num"' if kind != "text" else ' class="utc"' if key.endswith("_utc") else ""
        if verdict is not None:
            cls_v, words = verdict
            last = f'<td class="{cls_v}">{_e(words)}{_e(": " + note) if note else ""}</td>'
        else:
            last = f"<td>{_e(note)}</td>"
        self.rows.append(f'<tr data-key="{_e(key)}"><th>{_e(label)}</th><td{cls}>{_e(value)}'
                         f"</td><td>{_e(unit)}</td>{last}</tr>")

    def html(self):
        head = "<tr><th>quantity</th><th>value</th><th>unit</th><th>phase, verdict or note</th></tr>"
        return f'<table id="results">\n{head}\n' + "\n".join(self.rows) + "\n</table>"


def _at(s, units, altitude_key, time_key):
    parts = []
    if s.get(altitude_key) is not None:
        parts.append(f"at {units.text('altitude', s[altitude_key])} {units.unit('altitude')}")
    if s.get(time_key) is not None:
        parts.append(f"t = {units.text('time', s[time_key])} s")
    return ", ".join(parts)


def _results_table(s, units):
    r = _Results(units)
    req = s.get("load_requirement") or {}
    limit = req.get("limit_g")
    if s.get("burn_delta_v_m_s") is not None or s.get("delta_v_m_s") is not None:
        r.group("Deorbit burn")
        r.add("burn_delta_v_m_s", "burn delta-v", "speed", s.get("burn_delta_v_m_s"))
        r.add("delta_v_m_s", "deorbit delta-v (apogee burn to the aimed entry)", "speed",
              s.get("delta_v_m_s"))
        r.add("burn_time_utc", "burn time (UTC)", "text", s.get("burn_time_utc"))
        r.add("burn_altitude_m", "burn altitude", "altitude", s.get("burn_altitude_m"))
        r.add("interface_time_s", "time from burn to the interface", "time",
              s.get("interface_time_s"))
    r.group("Entry (at the interface)")
    r.add("entry_time_utc", "entry time (UTC)", "text", s.get("entry_time_utc"))
    r.add("entry_altitude_m", "altitude", "altitude", s.get("entry_altitude_m"))
    r.add("entry_velocity_m_s", "speed, Earth-relative", "speed", s.get("entry_velocity_m_s"))
    r.add("entry_inertial_velocity_m_s", "speed, inertial", "speed",
          s.get("entry_inertial_velocity_m_s"))
    r.add("entry_flight_path_angle_deg", "flight-path angle, Earth-relative", "angle",
          s.get("entry_flight_path_angle_deg"), "negative below the horizon")
    r.add("entry_inertial_flight_path_angle_deg", "flight-path angle, inertial", "angle",
          s.get("entry_inertial_flight_path_angle_deg"))
    r.add("entry_heading_deg", "heading, Earth-relative", "angle", s.get("entry_heading_deg"),
          "from north, clockwise")
    r.add("entry_inertial_heading_deg", "heading, inertial", "angle",
          s.get("entry_inertial_heading_deg"))
    r.add("entry_latitude_deg", "latitude", "angle", s.get("entry_latitude_deg"))
    r.add("entry_longitude_deg", "longitude", "angle", s.get("entry_longitude_deg"))

    r.group("Peak sensed loads by phase")
    r.add("entry_max_load_g", "entry (before the first deployment)", "load",
          s.get("entry_max_load_g"),
          _at(s, units, "entry_max_load_altitude_m", "entry_max_load_time_s"),
          verdict=_verdict(req.get("entry_ok"), limit))
    if s.get("opening_max_load_g") is not None:
        r.add("opening_max_load_g", "parachute opening (largest)", "load",
              s.get("opening_max_load_g"), verdict=_verdict(req.get("opening_ok"), limit))
    if s.get("touchdown_load_g") is not None:
        r.add("touchdown_load_g", "touchdown", "load", s.get("touchdown_load_g"),
              verdict=_verdict(req.get("touchdown_ok"), limit))
    phase = s.get("max_load_phase", "")
    if s.get("max_load_parachute"):
        phase += f" ({s['max_load_parachute']})"
    where = _at(s, units, "max_load_altitude_m", "max_load_time_s")
    r.add("max_load_g", "largest of the flight", "load", s.get("max_load_g"),
          f"in the {phase} phase" + (", " + where if where else ""))

    r.group("Heating (stagnation point)")
    if s.get("max_heat_flux_w_m2") is None:
        r.rows.append('<tr data-key="max_heat_flux_w_m2"><th>heat flux, heat load</th>'
                      '<td colspan="3">not computed (no [vehicle] nose_radius)</td></tr>')
    else:
        r.add("max_heat_flux_w_m2", "peak heat flux", "heat_flux", s.get("max_heat_flux_w_m2"),
              _at(s, units, "max_heat_flux_altitude_m", "max_heat_flux_time_s"))
        r.add("heat_load_j_m2", "heat load (integrated)", "heat_load", s.get("heat_load_j_m2"))

    r.group("Outcome")
    r.add("outcome", "outcome", "text", s.get("outcome"), s.get("end_cause") or "")
    # A run from a burn starts there: its times and ranges count from the burn (docs/orbit.md).
    start = "the burn" if s.get("burn_time_s") is not None else "entry"
    r.add("end_time_s", f"end time (from {start})", "time", s.get("end_time_s"))
    r.add("end_altitude_m", "end altitude", "altitude", s.get("end_altitude_m"))
    r.add("end_velocity_m_s", "end speed, Earth-relative", "speed", s.get("end_velocity_m_s"))
    r.add("end_latitude_deg", "end latitude", "angle", s.get("end_latitude_deg"))
    r.add("end_longitude_deg", "end longitude", "angle", s.get("end_longitude_deg"))
    r.add("downrange_m", "downrange", "range", s.get("downrange_m"),
          f"along the ground from {start}")
    r.add("crossrange_m", "crossrange", "range", s.get("crossrange_m"),
          "from the burn's great circle" if start == "the burn" else "from the entry's great circle")
    if s.get("touchdown_velocity_m_s") is not None:
        r.group("Touchdown")
        r.add("touchdown_time_utc", "time (UTC)", "text", s.get("touchdown_time_utc"))
        r.add("touchdown_time_s", f"time (from {start})", "time", s.get("touchdown_time_s"))
        r.add("touchdown_velocity_m_s", "speed", "speed", s.get("touchdown_velocity_m_s"))
        r.add("touchdown_vertical_velocity_m_s", "vertical speed", "speed",
              s.get("touchdown_vertical_velocity_m_s"))
        r.add("touchdown_terminal_velocity_m_s", "terminal speed at the ground", "speed",
              s.get("touchdown_terminal_velocity_m_s"))
        r.add("touchdown_latitude_deg", "latitude", "angle", s.get("touchdown_latitude_deg"))
        r.add("touchdown_longitude_deg", "longitude", "angle", s.get("touchdown_longitude_deg"))
        r.add("touchdown_impact_energy_j", "impact energy", "energy",
              s.get("touchdown_impact_energy_j"))
    if s.get("guidance_mode") not in (None, "none"):
        r.group("Guidance")
        r.add("guidance_mode", "mode", "text", s.get("guidance_mode"))
        r.add("guidance_miss_m", "miss at the terminal condition", "range", s.get("guidance_miss_m"))
        r.add("guidance_downrange_error_m", "downrange error (beyond +)", "range",
              s.get("guidance_downrange_error_m"))
        r.add("guidance_crossrange_error_m", "crossrange error (right +)", "range",
              s.get("guidance_crossrange_error_m"))
        r.add("bank_reversals", "bank reversals", "count", s.get("bank_reversals"))
    r.group("Numerics")
    r.add("method", "method", "text", s.get("method"))
    r.add("steps", "accepted steps", "count", s.get("steps"))
    r.add("rejected_steps", "rejected steps", "count", s.get("rejected_steps"))
    r.add("function_evaluations", "function evaluations", "count", s.get("function_evaluations"))
    return r.html()


def _parachutes_table(s, units):
    chutes = s.get("parachute_events") or []
    if not chutes:
        return ""
    au, vu = units.unit("altitude"), units.unit("speed")
    head = (f"<tr><th>canopy</th><th>deployed t [s]</th><th>altitude [{au}]</th><th>Mach</th>"
            f"<th>dynamic pressure [{units.unit('pressure')}]</th><th>speed [{vu}]</th>"
            "<th>peak opening load [g]</th><th>at t [s]</th><th>fully inflated t [s]</th></tr>")
    rows = []
    for c in chutes:
        cells = [units.text("time", c.get("time_s")), units.text("altitude", c.get("altitude_m")),
                 number_text(c.get("mach")), units.text("pressure", c.get("dynamic_pressure_pa")),
                 units.text("speed", c.get("velocity_m_s")),
                 number_text(c.get("peak_opening_load_g")),
                 units.text("time", c.get("peak_opening_load_time_s")),
                 units.text("time", c.get("inflated_time_s"))]
        rows.append(f"<tr><td>{_e(c.get('name', ''))}</td>" +
                    "".join(f'<td class="num">{_e(v)}</td>' for v in cells) + "</tr>")
    return f'<h3>Parachutes</h3>\n<table id="parachutes">\n{head}\n' + "\n".join(rows) + \
        "\n</table>"


def _events_table(s, units):
    events = s.get("events", [])
    columns = [("time_s", "time", "time"), ("altitude_m", "altitude", "altitude"),
               ("velocity_m_s", "speed, Earth-relative", "speed"), ("load_g", "sensed load", "load"),
               ("heat_flux_w_m2", "heat flux", "heat_flux")]
    # The noise floor of each column is NOISE_FLOOR of its largest magnitude.
    scales = {}
    for key, _, kind in columns:
        values = [abs(units.value(kind, e[key])) for e in events if e.get(key) is not None]
        scales[key] = max(values) if values else None
    head = "<tr><th>event</th><th>UTC</th>" + "".join(
        f"<th>{_e(label)} [{_e(units.unit(kind))}]</th>" for _, label, kind in columns) + "</tr>"
    rows = []
    for e in events:
        cells = "".join(
            f'<td class="num">{_e(number_text(units.value(kind, e.get(key)), scales[key]))}</td>'
            for key, _, kind in columns)
        rows.append(f"<tr><td>{_e(e.get('name', ''))}</td><td>{_e(e.get('utc') or '—')}</td>"
                    f"{cells}</tr>")
    return f'<table id="events">\n{head}\n' + "\n".join(rows) + "\n</table>"


# ---------------------------------------------------------------------------------------------
# Figures: the standard panels (draw_panel) with what a report adds: the phases, the limit line,
# the deployments; each returned with its alt text.

def _deployments(summary):
    return [(c.get("name", ""), c.get("time_s")) for c in summary.get("parachute_events") or []
            if c.get("time_s") is not None]


def _phase_spans(table, summary):
    """[(name, row mask)]: the entry phase before the first deployment, then each canopy's."""
    t = table.get("time")
    deploys = _deployments(summary)
    edges = [t[0] if len(t) else 0.0] + [d for _, d in deploys] + [math.inf]
    names = ["entry"] + [f"under {n}" for n, _ in deploys]
    return [(names[i], (t >= edges[i]) & (t <= edges[i + 1])) for i in range(len(names))]


def _figure(draw, size=(6.4, 4.6)):
    fig, ax = plt.subplots(figsize=size)
    draw(ax)
    fig.tight_layout()
    return _png_data_uri(fig)


def _run_figures(table, summary, units):
    """[(title, alt text, data URI)] of a run."""
    out = []
    panels = {p[4]: p for p in trajectory_panels(table)}
    limit = (summary.get("load_requirement") or {}).get("limit_g")
    deploys = _deployments(summary)
    t = table.get("time")
    au = "kft" if units.system == "english" else "km"

    def altitude_speed(ax):
        draw_panel(ax, table, panels["Altitude vs speed"])
        ax.lines[0].set_alpha(0.25)
        vc, ac = table.find("velocity"), table.find("altitude")
        v = table.columns[vc] / (1e3 if vc.endswith("_m_s") else 1.0)
        a = table.columns[ac] / 1e3
        for i, (name, mask) in enumerate(_phase_spans(table, summary)):
            if mask.any():
                ax.plot(v[mask], a[mask], color=f"C{i}", lw=2.0, label=name)
        _mark_events(ax, table, v, a, ("load_peak", "heat_flux_peak"))
        ax.legend(fontsize=8, title="phase", title_fontsize=8)

    phases = ", ".join(n for n, m in _phase_spans(table, summary) if m.any())
    out.append(("Altitude vs speed", "Altitude [" + au + "] against Earth-relative speed, the "
                f"phases drawn in colour ({phases}); the peak load and peak heating marked.",
                _figure(altitude_speed)))

    def load(ax):
        draw_panel(ax, table, panels["Load vs time"])
        if limit is not None:
            ax.axhline(limit, color="C3", ls="--", lw=1.2, label=f"limit {limit:g} g")
        for i, (name, td) in enumerate(deploys):
            ax.axvline(td, color=f"C{i + 1}", ls=":", lw=1.2, label=f"deploy {name}")
        if limit is not None or deploys:
            ax.legend(fontsize=8)

    peak = summary.get("max_load_g")
    alt = f"Sensed load [g] against time [s], peak {number_text(peak)} g"
    alt += f"; the {number_text(limit)} g limit as a dashed line" if limit is not None else \
        "; no load limit set"
    if deploys:
        alt += "; deployments of " + ", ".join(n for n, _ in deploys) + " as dotted lines"
    out.append(("Load vs time", alt + ".", _figure(load)))

    if "Heat flux vs time" in panels:
        figure_unit = "BTU/(ft² s)" if units.system == "english" else "MW/m²"
        out.append(("Heat flux vs time", f"Stagnation-point heat flux [{figure_unit}] against "
                    f"time [s], peak {units.text('heat_flux', summary.get('max_heat_flux_w_m2'))} "
                    f"{units.unit('heat_flux')}.",
                    _figure(lambda ax: draw_panel(ax, table, panels["Heat flux vs time"]))))

    mach = table.get("mach") if table.has("mach") else None
    q = table.get("dynamic_pressure") if table.has("dynamic_pressure") else None
    if q is not None and len(q):
        qc = table.find("dynamic_pressure")
        qu = "lbf/ft²" if qc.endswith("lbf_ft2") else "kPa"
        qv = q if qu == "lbf/ft²" else q / 1e3

        def mach_q(ax):
            ax.plot(t, qv, color="C0", lw=1.5, label="dynamic pressure")
            ax.set_xlabel("time [s]")
            ax.set_ylabel(f"dynamic pressure [{qu}]", color="C0")
            ax.grid(True, alpha=0.3)
            if mach is not None and np.isfinite(mach).any():
                ax2 = ax.twinx()
                ax2.plot(t, mach, color="C1", lw=1.5, label="Mach")
                ax2.set_ylabel("Mach number", color="C1")
            ax.set_title("Mach and dynamic pressure vs time", fontsize=11)

        has_mach = mach is not None and np.isfinite(mach).any()
        alt = (f"Dynamic pressure [{qu}] against time [s], peak {number_text(float(np.nanmax(qv)))}"
               f" {qu}")
        alt += (f"; Mach number on the right axis, peak {number_text(float(np.nanmax(mach)))}"
                if has_mach else "; no Mach number (the atmosphere model has no speed of sound)")
        out.append(("Mach and dynamic pressure vs time", alt + ".", _figure(mach_q)))

    if "Ground track" in panels:
        out.append(("Ground track", "Ground track: latitude against longitude [deg] from the "
                    f"entry (triangle) to the end (square) at "
                    f"{number_text(summary.get('end_latitude_deg'))} deg, "
                    f"{number_text(summary.get('end_longitude_deg'))} deg; downrange "
                    f"{units.text('range', summary.get('downrange_m'))} {units.unit('range')}.",
                    _figure(lambda ax: draw_panel(ax, table, panels["Ground track"]))))
    for title in ("Bank angle vs time", "Flight-path angle vs altitude"):
        if title in panels:
            out.append((title, f"{title} (degrees).",
                        _figure(lambda ax, p=panels[title]: draw_panel(ax, table, p))))
    return out


def _figures_html(figures):
    return '<div class="figures">\n' + "\n".join(
        f'<figure><img alt="{_e(alt)}" src="{uri}"><figcaption>{_e(alt)}</figcaption></figure>'
        for _, alt, uri in figures) + "\n</div>"


_FOOTER = ("<p class=\"note\">Made by <code>reentry report</code>. Numbers: at most 6 "
           "significant digits; a value below 1e-9 of its quantity's scale (a column's largest "
           "magnitude, or e.g. the Earth's radius for a length) is printed as 0. The quantities and "
           "phases are defined in the reentry source's docs/report.md and docs/trajectory.md; the "
           "scenario keys in docs/scenario.md.</p>")


def _summary_and_meta(summary_path, meta_path):
    """A result's JSON (the run's summary, the Monte Carlo's, the sweep's rows), the C++ side's
    metadata (report_support.cpp; empty without it) and the units it asks for."""
    with open(summary_path) as f:
        summary = json.load(f)
    meta = {}
    if meta_path:
        with open(meta_path) as f:
            meta = json.load(f)
    return summary, meta, Units(meta.get("units", "si"))


def report(csv_path, summary_path, out, title=None, meta_path=None):
    """One run's page (docs/report.md): provenance, inputs, key results by phase with the load
    requirement's verdict, figures with alt text, parachutes and events; nothing outside the file
    is loaded. Returns the number of figures."""
    table = read_table(csv_path)
    summary, meta, units = _summary_and_meta(summary_path, meta_path)
    title = title or summary.get("scenario") or meta.get("scenario_file") or csv_path
    figures = _run_figures(table, summary, units)
    body = f"""<h1>{_e(title)}</h1>
<p class="note">Trajectory report: one run of the scenario.</p>
{_provenance(meta, "one run (reentry report)")}
<h2>Inputs</h2>
<p class="note">The scenario as resolved: every key with a value, given or by default.</p>
{_inputs_table(meta, units)}
<h2>Key results</h2>
{_results_table(summary, units)}
{_parachutes_table(summary, units)}
<h2>Figures</h2>
{_figures_html(figures)}
<h2>Events</h2>
{_events_table(summary, units)}
{_FOOTER}"""
    _write(out, _page(title, body))
    return len(figures)


# ---------------------------------------------------------------------------------------------
# A Monte Carlo's page

_MC_QUANTITIES = [("peak_load_g", "peak sensed load", "load"),
                  ("heat_load_j_m2", "heat load", "heat_load"),
                  ("peak_heat_flux_w_m2", "peak heat flux", "heat_flux"),
                  ("downrange_m", "downrange", "range"),
                  ("end_velocity_m_s", "end speed", "speed")]


def montecarlo_report(csv_path, summary_path, out, meta_path=None, title=None):
    """A Monte Carlo's page: provenance and inputs, the dispersions, the outcomes, each
    quantity's statistics and percentiles, their histograms, the 3-sigma landing ellipse (centre,
    axes, orientation) and each limit's exceedance with its 95 % interval."""
    summary, meta, units = _summary_and_meta(summary_path, meta_path)
    columns, outcome, _ = _montecarlo_columns(csv_path)
    flown = ~np.isin(outcome, _NOT_FLOWN)
    title = title or meta.get("scenario") or summary.get("scenario") or "Monte Carlo"

    run = [("samples requested", summary.get("samples_requested")),
           ("samples finished", summary.get("samples_finished")),
           ("samples flown", summary.get("samples_flown")), ("seed", summary.get("seed")),
           ("interrupted", summary.get("interrupted"))]
    run_rows = "\n".join(f'<tr><th>{_e(k)}</th><td class="num">{_e(number_text(v))}</td></tr>'
                         for k, v in run if v is not None)
    outcomes = summary.get("outcomes") or {}
    outcome_rows = "\n".join(f"<tr><td>{_e(k)}</td><td class=\"num\">{_e(number_text(v))}</td>"
                             "</tr>" for k, v in outcomes.items())

    # The dispersed keys, and the values drawn for each (the CSV's columns between the sample
    # number and the outcome, in the dispersion's column unit).
    disp = summary.get("dispersions") or []
    drawn = _drawn_columns(csv_path)
    disp_head = ("<tr><th>key</th><th>drawn column</th><th>mean</th><th>std dev</th><th>min</th>"
                 "<th>max</th></tr>")
    disp_rows = []
    for i, key in enumerate(disp):
        column = drawn[i] if i < len(drawn) else ""
        values = columns.get(column)
        stats_text = ["—"] * 4
        if values is not None and values.size:
            scale = float(np.nanmax(np.abs(values))) or None
            stats_text = [number_text(float(f(values)), scale) for f in
                          (np.nanmean, lambda v: np.nanstd(v, ddof=1) if v.size > 1 else 0.0,
                           np.nanmin, np.nanmax)]
        disp_rows.append(f'<tr data-key="{_e(key)}"><td>{_e(key)}</td><td>{_e(column)}</td>' +
                         "".join(f'<td class="num">{_e(s)}</td>' for s in stats_text) + "</tr>")
    disp_rows = "\n".join(disp_rows)

    stats = summary.get("statistics") or {}
    stat_cols = ["mean", "standard_deviation", "min", "p01", "p50", "p99", "max"]
    stat_rows = []
    for name, st in stats.items():
        if not isinstance(st, dict):
            continue
        kind, factor, unit = _mc_kind(name, units)
        cells = "".join(f'<td class="num">{_e(number_text(_scaled_or_none(st.get(c), factor)))}'
                        "</td>" for c in stat_cols)
        stat_rows.append(f'<tr data-key="{_e(name)}"><th>{_e(_quantity_name(name))}</th>'
                         f"<td>{_e(unit)}</td>{cells}</tr>")
    stat_head = "<tr><th>quantity</th><th>unit</th>" + "".join(
        f"<th>{_e(c.replace('standard_deviation', 'std dev'))}</th>" for c in stat_cols) + "</tr>"

    limits = summary.get("limits") or {}
    limit_rows = []
    for name, lim in limits.items():
        kind, factor, unit = _mc_kind(name, units)
        frac = lim.get("fraction")
        lo, hi = lim.get("ci95_lower"), lim.get("ci95_upper")
        source = f" (from {lim['from']})" if lim.get("from") else ""
        limit_rows.append(
            f'<tr data-key="{_e(name)}"><td>{_e(_quantity_name(name) + source)}</td>'
            f'<td class="num">{_e(number_text(_scaled_or_none(lim.get("limit"), factor)))}</td>'
            f"<td>{_e(unit)}</td>"
            f'<td class="num">{_e(number_text(lim.get("breaking")))} of '
            f'{_e(number_text(lim.get("of")))}</td>'
            f'<td class="num">{_e(number_text(None if frac is None else 100 * frac))} %</td>'
            f'<td class="num">[{_e(number_text(None if lo is None else 100 * lo))}, '
            f'{_e(number_text(None if hi is None else 100 * hi))}] %</td></tr>')
    limit_html = ('<table id="limits"><tr><th>limit</th><th>value</th><th>unit</th>'
                  "<th>samples beyond</th><th>fraction</th><th>95 % Wilson interval</th></tr>\n" + "\n".join(limit_rows) +
                  "</table>") if limit_rows else \
        '<p class="verdict-none">No limit given (--max-load, --max-heat-flux, --max-heat-load, ' \
        "or the scenario's [requirements] max_load).</p>"

    fp = summary.get("footprint")
    if fp:
        fp_rows = [("centre latitude", number_text(fp.get("mean_latitude_deg")), "deg"),
                   ("centre longitude", number_text(fp.get("mean_longitude_deg")), "deg"),
                   ("semi-major axis", units.text("range", fp.get("semi_major_m")),
                    units.unit("range")),
                   ("semi-minor axis", units.text("range", fp.get("semi_minor_m")),
                    units.unit("range")),
                   ("major axis orientation", number_text(fp.get("major_axis_angle_deg")),
                    "deg (from east towards north)"),
                   ("points", number_text(fp.get("points")), "landed samples"),
                   ("coverage of a 2-D normal", number_text(100 * fp["coverage"])
                    if fp.get("coverage") is not None else "—", "%")]
        fp_html = '<table id="footprint">' + "".join(
            f'<tr><th>{_e(a)}</th><td class="num">{_e(b)}</td><td>{_e(c)}</td></tr>'
            for a, b, c in fp_rows) + "</table>"
    else:
        fp_html = '<p class="verdict-none">No ellipse: fewer than 3 samples landed.</p>'

    figures = []
    for column, label, kind in _MC_QUANTITIES:
        if column not in columns:
            continue
        values = units.value(kind, columns[column][flown])
        values = values[np.isfinite(values)]
        if not values.size:
            continue
        unit = units.unit(kind)
        mean, p99 = np.mean(values), np.percentile(values, 99)
        figures.append((f"Histogram of the {label}",
                        f"Histogram of the {label} [{unit}] of {values.size} flown samples: "
                        f"mean {number_text(float(mean))} (the solid line), 99th percentile "
                        f"{number_text(float(p99))} {unit} (the dashed line).",
                        _figure(lambda ax, v=values, lab=label, u=unit:
                                _histogram(ax, v, f"{lab} [{u}]", lab.capitalize(), "C0"))))
    east, north, ellipse = _footprint(columns, outcome, 3.0, FOOTPRINT_RADIUS_M)
    if east.size:
        def landing(ax):
            from matplotlib.patches import Ellipse
            ax.plot(east, north, ".", ms=3, color="C2", alpha=0.6, label="end points")
            if ellipse:
                ax.add_patch(Ellipse(ellipse["centre"], 2 * ellipse["semi_major"],
                                     2 * ellipse["semi_minor"], angle=ellipse["angle_deg"],
                                     fill=False, color="C3", lw=1.6, label="3-sigma ellipse"))
            ax.set_xlabel("east [km]")
            ax.set_ylabel("north [km]")
            ax.set_aspect("equal", adjustable="datalim")
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=8)
            ax.set_title("Landing footprint", fontsize=11)
        alt = f"Landing footprint: {east.size} end points as east and north [km] about their mean"
        if ellipse:
            alt += (f", and their 3-sigma ellipse, {number_text(ellipse['semi_major'])} by "
                    f"{number_text(ellipse['semi_minor'])} km, its major axis at "
                    f"{number_text(ellipse['angle_deg'])} deg from east")
        figures.append(("Landing footprint", alt + ".", _figure(landing, (6.4, 5.2))))

    body = f"""<h1>{_e(title)}</h1>
<p class="note">Monte Carlo report.</p>
{_provenance(meta, "Monte Carlo (reentry montecarlo --report)")}
<h2>Run</h2>
<table id="run">{run_rows}</table>
<h3>Outcomes</h3>
<table id="outcomes"><tr><th>outcome</th><th>samples</th></tr>{outcome_rows}</table>
<h2>Inputs</h2>
<h3>Dispersions</h3>
<table id="dispersions">{disp_head}{disp_rows}</table>
<h3>Nominal scenario</h3>
{_inputs_table(meta, units)}
<h2>Results</h2>
<h3>Statistics of the flown samples</h3>
<p class="note">Percentiles: {_e(summary.get("percentile_definition", ""))}.</p>
<table id="statistics">{stat_head}{"".join(stat_rows)}</table>
<h3>Limits</h3>
{limit_html}
<h3>Landing footprint (3-sigma ellipse)</h3>
{fp_html}
<h2>Figures</h2>
{_figures_html(figures)}
{_FOOTER.replace("reentry report", "reentry montecarlo --report")}"""
    _write(out, _page(title, body))
    return len(figures)


def _drawn_columns(csv_path):
    """The CSV's columns of drawn values: between "sample" and "outcome" in its header."""
    with open(csv_path, newline="") as f:
        header = [h.strip() for h in f.readline().split(",")]
    if "sample" in header and "outcome" in header:
        return header[header.index("sample") + 1:header.index("outcome")]
    return []


def _scaled_or_none(v, factor):
    return None if v is None else v * factor


def _mc_kind(name, units):
    """(kind, factor from SI, unit) of a Monte Carlo statistic by its name's unit suffix."""
    for suffix, kind in (("_g", "load"), ("_j_m2", "heat_load"), ("_w_m2", "heat_flux"),
                         ("_m_s", "speed"), ("_m", "range"), ("_s", "time"), ("_deg", "angle")):
        if name.endswith(suffix):
            return kind, _KINDS[kind][units.system][1], units.unit(kind)
    return "count", 1.0, ""


# ---------------------------------------------------------------------------------------------
# A sweep's page

# The columns of a sweep's table and figures: (summary field, label, kind).
_SWEEP_RESULTS = [("entry_max_load_g", "peak entry load", "load"),
                  ("opening_max_load_g", "peak opening load", "load"),
                  ("max_heat_flux_w_m2", "peak heat flux", "heat_flux"),
                  ("heat_load_j_m2", "heat load", "heat_load"),
                  ("downrange_m", "downrange", "range"),
                  ("end_velocity_m_s", "end speed", "speed")]


def sweep_report(summary_path, out, meta_path=None, title=None):
    """A sweep's page: provenance and inputs, the varied keys, one table row per point (the
    varied values, the outcome, the results, the load requirement's verdict) and each result
    against the first varied key (one curve per value of the second)."""
    summary, meta, units = _summary_and_meta(summary_path, meta_path)
    rows = summary.get("rows", [])
    varied = meta.get("varied", [])
    title = title or meta.get("scenario") or "Sweep"
    results = [r for r in _SWEEP_RESULTS if any(row.get(r[0]) is not None for row in rows)]
    scales = {key: max([abs(units.value(kind, row[key])) for row in rows
                        if row.get(key) is not None] or [0.0]) or None
              for key, _, kind in results}
    for v in varied:
        scales[v["column"]] = max([abs(row[v["column"]]) for row in rows
                                   if row.get(v["column"]) is not None] or [0.0]) or None

    head = "<tr>" + "".join(f"<th>{_e(v['key'])} [{_e(v['unit'])}]</th>" for v in varied) + \
        "<th>outcome</th>" + "".join(f"<th>{_e(label)} [{_e(units.unit(kind))}]</th>"
                                     for _, label, kind in results) + \
        "<th>load requirement, entry</th></tr>"
    body_rows = []
    for i, row in enumerate(rows):
        cells = "".join(f'<td class="num">{_e(number_text(row.get(v["column"]), scales[v["column"]]))}'
                        "</td>" for v in varied)
        cells += f"<td>{_e(row.get('outcome', ''))}</td>"
        if row.get("outcome") == "invalid":
            cells += f'<td colspan="{len(results) + 1}">{_e(row.get("message", ""))}</td>'
        else:
            cells += "".join(f'<td class="num">{_e(units.text(kind, row.get(key), scales[key]))}'
                             "</td>" for key, _, kind in results)
            req = row.get("load_requirement") or {}
            cls, words = _verdict(req.get("entry_ok"), req.get("limit_g"))
            cells += f'<td class="{cls}">{_e(words)}</td>'
        body_rows.append(f'<tr data-key="point-{i}">{cells}</tr>')
    table = f'<table id="sweep">\n{head}\n' + "\n".join(body_rows) + "\n</table>"

    figures = []
    if varied:
        first = varied[0]
        second = varied[1] if len(varied) > 1 else None
        limit = next(((r.get("load_requirement") or {}).get("limit_g") for r in rows
                      if r.get("load_requirement")), None)
        for key, label, kind in results:
            def draw(ax, key=key, label=label, kind=kind):
                groups = {}
                for row in rows:
                    if row.get(key) is None or row.get(first["column"]) is None:
                        continue
                    g = row.get(second["column"]) if second else None
                    groups.setdefault(g, []).append((row[first["column"]],
                                                     units.value(kind, row[key])))
                for g, points in groups.items():
                    points.sort()
                    ax.plot([p[0] for p in points], [p[1] for p in points], "o-", ms=3,
                            label=None if g is None else
                            f"{second['key']} = {number_text(g)} {second['unit']}")
                if kind == "load" and limit is not None:
                    ax.axhline(limit, color="C3", ls="--", lw=1.2, label=f"limit {limit:g} g")
                ax.set_xlabel(f"{first['key']} [{first['unit']}]")
                ax.set_ylabel(f"{label} [{units.unit(kind)}]")
                ax.set_title(f"{label.capitalize()} vs {first['key']}", fontsize=11)
                ax.grid(True, alpha=0.3)
                if second or (kind == "load" and limit is not None):
                    ax.legend(fontsize=8)
            values = [units.value(kind, r[key]) for r in rows if r.get(key) is not None]
            alt = (f"The {label} [{units.unit(kind)}] against {first['key']} "
                   f"[{first['unit']}] over {len(values)} points, from "
                   f"{number_text(min(values))} to {number_text(max(values))}")
            if second:
                alt += f", one curve per value of {second['key']}"
            if kind == "load" and limit is not None:
                alt += f"; the {number_text(limit)} g limit as a dashed line"
            figures.append((label, alt + ".", _figure(draw)))

    varied_rows = "".join(f"<tr><td>{_e(v['key'])}</td><td>{_e(v['unit'])}</td>"
                          f"<td>{_e(v['column'])}</td></tr>" for v in varied)
    body = f"""<h1>{_e(title)}</h1>
<p class="note">Sweep report: {len(rows)} points.</p>
{_provenance(meta, "sweep (reentry sweep --report)")}
<h2>Inputs</h2>
<h3>Varied keys</h3>
<table id="varied"><tr><th>key</th><th>unit</th><th>column</th></tr>{varied_rows}</table>
<h3>Scenario (every point's, the varied keys apart)</h3>
{_inputs_table(meta, units)}
<h2>Results</h2>
{table}
<h2>Figures</h2>
{_figures_html(figures)}
{_FOOTER.replace("reentry report", "reentry sweep --report")}"""
    _write(out, _page(title, body))
    return len(figures)


# ---------------------------------------------------------------------------------------------
# A corridor's page

_CORRIDOR_RESULTS = [("judged_load_g", "peak load (judged)", "load", "max_load_g"),
                     ("max_heat_flux_w_m2", "peak heat flux", "heat_flux", "max_heat_flux_w_m2"),
                     ("heat_load_j_m2", "heat load", "heat_load", "max_heat_load_j_m2")]

_CORRIDOR_REASONS = {"skip_out": "a skip-out (not captured)", "max_load": "the load limit",
                     "max_heat_flux": "the heat-flux limit", "max_heat_load": "the heat-load limit",
                     "invalid": "a value the scenario cannot be built at",
                     "within": "the end of the search range"}


def _unit_suffix(unit):
    """The text after a number: " deg", or nothing for a key without a unit."""
    return f" {unit}" if unit else ""


def _corridor_words(c, units):
    """The corridor in one sentence (or why there is none), and its CSS class."""
    key, unit = c["key"], _unit_suffix(c["unit"])
    if c.get("empty"):
        words = f"The corridor of {key} is empty: no scanned value meets every limit."
        closest = c.get("closest") or {}
        verdict = closest.get("verdict")
        if verdict == "skip_out":
            # The closest is captured runs first: a skip-out closest means none was captured.
            built = all(p.get("verdict") != "invalid" for p in c.get("scan", []))
            words += (" None of them is captured: each skips out" +
                      ("" if built else " or cannot be built") + ".")
            # The closest of them: the deepest pass, the largest entry load (corridor.hpp).
            if closest.get("entry_max_load_g") is not None:
                words += (f" The deepest pass, nearest to capture, is at "
                          f"{number_text(closest['value'])}{unit}: "
                          f"{number_text(closest['entry_max_load_g'])} g at its entry's peak.")
        elif verdict == "invalid":
            words += f" None of them can be built: {closest.get('message') or ''}"
        elif verdict:
            words += (f" The closest approach is {number_text(closest['value'])}{unit}, held back "
                      f"by {_CORRIDOR_REASONS.get(verdict, verdict)}")
            if closest.get("excess") is not None and closest["excess"] > 0:
                words += f" ({closest['excess'] * 100:+.1f}% over it)"
            words += "."
        return "verdict-not-met", words
    words = (f"{key} from {number_text(c['lower'])} to {number_text(c['upper'])}{unit} "
             f"(width {number_text(c['width'])}{unit}) is captured and within every limit; "
             f"the lower bound is set by {_CORRIDOR_REASONS.get(c['lower_reason'], c['lower_reason'])}, "
             f"the upper by {_CORRIDOR_REASONS.get(c['upper_reason'], c['upper_reason'])}.")
    if c.get("intervals", 1) > 1:
        words += (f" The scan found {c['intervals']} separate inside intervals (the limits are not "
                  "monotone over the range): this is the longest.")
    return "verdict-met", words


def _corridor_point_cells(p, units, scales):
    inside = p.get("verdict") == "inside"
    cls = "verdict-met" if inside else "verdict-not-met"
    verdict = "inside" if inside else f"outside: {p.get('verdict')}"
    cells = f"<td>{_e(p.get('outcome', ''))}</td><td class=\"{cls}\">{_e(verdict)}</td>"
    if p.get("verdict") == "invalid":
        return cells + f'<td colspan="{len(_CORRIDOR_RESULTS) + 1}">{_e(p.get("message") or "")}</td>'
    cells += "".join(f'<td class="num">{_e(units.text(kind, p.get(key), scales[key]))}</td>'
                     for key, _, kind, _ in _CORRIDOR_RESULTS)
    return cells + f"<td>{_e(p.get('load_phase') or '')}</td>"


def corridor_report(summary_path, out, meta_path=None, title=None):
    """A corridor's page: provenance, the search and its limits, the corridor in words, its bounds
    (the runs just inside and just outside each), every scanned value, and the results against
    the key with the limits and the corridor drawn."""
    c, meta, units = _summary_and_meta(summary_path, meta_path)
    key, unit = c["key"], _unit_suffix(c["unit"])
    # The key with its unit for headers and axes ("aerodynamics.drag_coefficient" has none).
    key_label = f"{key} [{c['unit']}]" if c["unit"] else key
    title = title or c.get("scenario") or meta.get("scenario_file") or "Corridor"
    scan = sorted(c.get("scan", []), key=lambda p: p["value"])
    bounds = []
    for side in ("lower", "upper"):
        b = c.get(f"{side}_bound")
        if b:
            # A bound set by the end of the search range has no run just outside it (None).
            bounds += [(side, b["inside"]), (f"{side}, just outside", b.get("outside"))]
    # An invalid point (a value the scenario cannot be built at) has no results to draw or scale.
    results = [p for p in scan + [p for _, p in bounds if p] if p.get("verdict") != "invalid"]
    scales = {k: max([abs(units.value(kind, p[k])) for p in results if p.get(k) is not None]
                     or [0.0]) or None for k, _, kind, _ in _CORRIDOR_RESULTS}
    limits = c.get("limits", {})

    cls, words = _corridor_words(c, units)
    head = (f"<tr><th>{_e(key_label)}</th><th>outcome</th><th>verdict</th>" +
            "".join(f"<th>{_e(label)} [{_e(units.unit(kind))}]</th>"
                    for _, label, kind, _ in _CORRIDOR_RESULTS) + "<th>load phase</th></tr>")
    bound_rows = "\n".join(
        f'<tr data-key="{_e(name.replace(", just outside", "-outside"))}"><th>{_e(name)}</th>' +
        (f'<td class="num">{_e(number_text(p["value"]))}</td>{_corridor_point_cells(p, units, scales)}</tr>'
         if p else f'<td colspan="{len(_CORRIDOR_RESULTS) + 4}">none: '
                   f'{_e(_CORRIDOR_REASONS["within"])}</td></tr>')
        for name, p in bounds)
    bounds_table = (f'<table id="bounds">\n<tr><th>bound</th>{head[4:]}\n{bound_rows}\n</table>'
                    if bounds else "")
    scan_rows = "\n".join(
        f'<tr data-key="scan-{i}"><td class="num">{_e(number_text(p["value"]))}</td>'
        f"{_corridor_point_cells(p, units, scales)}</tr>" for i, p in enumerate(scan))
    scan_table = f'<table id="scan">\n{head}\n{scan_rows}\n</table>'

    limit_rows = [("captured", "no skip-out", "")]
    if limits.get("max_load_g") is not None:
        phase = "the entry alone" if c.get("phase") == "entry" else \
            "the entry, each parachute opening and the touchdown"
        limit_rows.append(("peak load", f"<= {number_text(limits['max_load_g'])} g",
                           f"{phase} (from {c.get('max_load_from') or 'the scenario'})"))
    if limits.get("max_heat_flux_w_m2") is not None:
        limit_rows.append(("peak heat flux", f"<= {units.text('heat_flux', limits['max_heat_flux_w_m2'])} "
                           f"{units.unit('heat_flux')}", ""))
    if limits.get("max_heat_load_j_m2") is not None:
        limit_rows.append(("heat load", f"<= {units.text('heat_load', limits['max_heat_load_j_m2'])} "
                           f"{units.unit('heat_load')}", ""))
    within = c.get("within") or [None, None]
    search_rows = [("key", key, ""), ("unit", c["unit"] or "none", "the results' unit for the key"),
                   ("search range", f"{number_text(within[0])} to {number_text(within[1])}{unit}", ""),
                   ("coarse scan", f"{c.get('scan_points')} points", ""),
                   ("bisection tolerance", f"{number_text(c.get('tolerance'))}{unit}", ""),
                   ("runs", str(c.get("runs")), "")] + limit_rows
    search_table = '<table id="search">\n' + "\n".join(
        f'<tr data-key="{_e(n)}"><th>{_e(n)}</th><td>{_e(v)}</td><td>{_e(note)}</td></tr>'
        for n, v, note in search_rows) + "\n</table>"

    figures = []
    for k, label, kind, limit_key in _CORRIDOR_RESULTS:
        data = [p for p in scan if p.get(k) is not None and p.get("verdict") != "invalid"]
        if not data:
            continue
        limit = limits.get(limit_key)

        def draw(ax, k=k, label=label, kind=kind, data=data, limit=limit):
            if not c.get("empty"):
                ax.axvspan(c["lower"], c["upper"], color="C2", alpha=0.15, label="corridor")
            for inside, colour, name in ((True, "C0", "inside"), (False, "C3", "outside")):
                sel = [p for p in data if (p.get("verdict") == "inside") == inside]
                if sel:
                    ax.plot([p["value"] for p in sel], [units.value(kind, p[k]) for p in sel],
                            "o", ms=4, color=colour, label=f"scanned, {name}")
            ax.plot([p["value"] for p in data], [units.value(kind, p[k]) for p in data], "-",
                    color="0.6", lw=0.8, zorder=0)
            for _, p in bounds:
                if p and p.get(k) is not None and p.get("verdict") != "invalid":
                    ax.plot(p["value"], units.value(kind, p[k]), "k|", ms=12)
            if limit is not None:
                ax.axhline(units.value(kind, limit), color="C3", ls="--", lw=1.2,
                           label=f"limit {units.text(kind, limit)} {units.unit(kind)}")
            ax.set_xlabel(key_label)
            ax.set_ylabel(f"{label} [{units.unit(kind)}]")
            ax.set_title(f"{label.capitalize()} vs {key}", fontsize=11)
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=8)
        values = [units.value(kind, p[k]) for p in data]
        inside = sum(p.get("verdict") == "inside" for p in data)
        colours = [f"{n} inside the corridor in blue" for n in [inside] if n] + \
                  [f"{n} outside in red" for n in [len(data) - inside] if n]
        alt = (f"The {label} [{units.unit(kind)}] against {key_label} at the {len(data)} "
               f"scanned values, from {number_text(min(values))} to {number_text(max(values))}, "
               + " and ".join(colours))
        if not c.get("empty"):
            alt += (f"; the corridor, {number_text(c['lower'])} to {number_text(c['upper'])}"
                    f"{unit}, shaded")
        if limit is not None:
            alt += f"; the {units.text(kind, limit)} {units.unit(kind)} limit as a dashed line"
        figures.append((label, alt + ".", _figure(draw)))

    phase_limit = c.get("phase_limit")
    phase_note = (f'<p id="phase-limit" class="note">{_e(phase_limit["note"][:1].upper() + phase_limit["note"][1:])}.</p>\n'
                  if phase_limit and phase_limit.get("note") else "")
    body = f"""<h1>{_e(title)}</h1>
<p class="note">Corridor report: the interval of {_e(key)} that is captured and within the limits.</p>
{_provenance(meta, "corridor (reentry corridor --report)")}
<h2>Inputs</h2>
<h3>Search and limits</h3>
{search_table}
<h3>Scenario (each scanned run sets {_e(key)} to its value)</h3>
{_inputs_table(meta, units)}
<h2>The corridor</h2>
<p id="corridor" class="{cls}">{_e(words)}</p>
{phase_note}{bounds_table}
<h2>Figures</h2>
{_figures_html(figures) if figures else '<p class="note">No scanned value was flown: nothing to draw.</p>'}
<h2>Scanned values</h2>
{scan_table}
{_FOOTER.replace("reentry report", "reentry corridor --report")}"""
    _write(out, _page(title, body))
    return len(figures)
