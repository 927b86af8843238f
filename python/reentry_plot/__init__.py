"""reentry_plot: the standard figures of reentry's outputs, drawn with matplotlib (Debian's
python3-matplotlib), for `reentry plot`, `reentry run --plot`, `reentry compare` and
`reentry report` (docs/python.md). Presentation only: the numbers come from the files.

    python3 -m reentry_plot plot RESULT.csv -o FILE.png|svg      (a trajectory, LOAD.DAT or Monte Carlo CSV)
    python3 -m reentry_plot plot TRACK.geojson -o FILE.png|svg   (reentry run|montecarlo --track)
    python3 -m reentry_plot compare RUN.csv FLIGHT.csv --x altitude --y velocity [-o FILE.png] [--json]
    python3 -m reentry_plot report --csv RESULT.csv --summary SUMMARY.json [--meta META.json] -o report.html
    python3 -m reentry_plot montecarlo-report --csv SAMPLES.csv --summary SUMMARY.json [--meta META.json] -o report.html
    python3 -m reentry_plot sweep-report --summary SWEEP.json [--meta META.json] -o report.html
    python3 -m reentry_plot corridor-report --summary CORRIDOR.json [--meta META.json] -o report.html
"""

import base64
import csv
import io
import json
import math
import os
import stat
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
# Tick labels in the axis's unit, never as an offset from a large number ("+1.2e5").
matplotlib.rcParams["axes.formatter.useoffset"] = False
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402
import numpy as np  # noqa: E402


class PlotError(ValueError):
    """A file that cannot be plotted; the message names it and says what was expected."""


# LOAD.DAT's columns (docs/legacy.md, thesis Figure 16), FORMAT(2X,F9.0,2X,F7.2,2X,F7.0,...).
# Its flight-path angle keeps the thesis's convention: positive below the horizon.
LOAD_DAT_COLUMNS = ["altitude_ft", "load_thesis_g", "velocity_ft_s", "flight_path_angle_deg",
                    "lift_to_drag", "ballistic_coefficient_lbf_ft2", "density_slug_ft3"]


class Table:
    """Columns of numbers by name (numpy arrays), the events per row, and what the file is."""

    def __init__(self, path, columns, events, legacy, text=None):
        self.path = path
        self.columns = columns
        self.events = events
        self.legacy = legacy
        self.text = text or {}  # the columns of words (a Monte Carlo's outcome), as lists of str

    def __len__(self):
        return len(next(iter(self.columns.values()))) if self.columns else 0

    def find(self, quantity):
        """The column for a quantity named as in the CSV header, without or with its unit:
        "altitude" finds altitude_m or altitude_ft; the shortest match wins (load -> load_g)."""
        if quantity in self.columns:
            return quantity
        matches = [c for c in self.columns if c.startswith(quantity + "_")]
        if not matches:
            raise PlotError(f"{self.path}: no column for {quantity!r}; the columns are "
                            f"{', '.join(self.columns)}")
        return min(matches, key=len)

    def get(self, quantity):
        return self.columns[self.find(quantity)]

    def has(self, quantity):
        try:
            self.find(quantity)
            return True
        except PlotError:
            return False


# Columns of words, not numbers: a trajectory's events and altitude kind, a Monte Carlo's or a
# sweep's outcome, a sweep's message.
_TEXT_COLUMNS = ("event", "outcome", "message", "altitude_kind")


def _number(text, path, line, name):
    text = text.strip()
    if text == "":
        return math.nan  # an absent value (e.g. mach where the model has no speed of sound)
    try:
        return float(text)
    except ValueError:
        raise PlotError(f"{path}:{line}: {name} = {text!r}: expected a number") from None


def read_table(path):
    """A trajectory CSV (`reentry run --out`, a header naming each column with its unit), any
    CSV with such a header, or a LOAD.DAT (the legacy program's fixed columns, no header)."""
    try:
        with open(path, newline="") as f:
            text = f.read()
    except OSError as e:
        raise PlotError(f"{path}: cannot read: {e.strerror}") from None
    lines = [ln for ln in text.splitlines() if ln.strip()]
    if not lines:
        raise PlotError(f"{path}: empty; expected a trajectory CSV or a LOAD.DAT")
    first = lines[0]
    if not any(c.isalpha() and c not in "EeDd" for c in first.replace("Inf", "").replace("NaN", "")):
        rows = []
        for n, ln in enumerate(text.splitlines(), 1):
            if not ln.strip():
                continue
            fields = ln.split()
            if len(fields) != len(LOAD_DAT_COLUMNS):
                raise PlotError(f"{path}:{n}: {len(fields)} fields; a LOAD.DAT row has "
                                f"{len(LOAD_DAT_COLUMNS)} ({', '.join(LOAD_DAT_COLUMNS)})")
            rows.append([_number(v.replace("D", "E"), path, n, c)
                         for v, c in zip(fields, LOAD_DAT_COLUMNS)])
        data = np.array(rows, dtype=float).reshape(-1, len(LOAD_DAT_COLUMNS))
        columns = {c: data[:, i] for i, c in enumerate(LOAD_DAT_COLUMNS)}
        return Table(path, columns, [""] * len(rows), legacy=True)
    reader = csv.reader(io.StringIO(text))
    header = [h.strip() for h in next(reader)]
    words = {h: [] for h in header if h in _TEXT_COLUMNS}
    values = {h: [] for h in header if h not in _TEXT_COLUMNS}
    for n, row in enumerate(reader, 2):
        if not row:
            continue
        if len(row) != len(header):
            raise PlotError(f"{path}:{n}: {len(row)} fields; the header has {len(header)}")
        for h, v in zip(header, row):
            if h in words:
                words[h].append(v)
            else:
                x = _number(v, path, n, h)
                # (An empty field is an absent value; a written inf or nan is no value at all:
                # the program never writes one.)
                if v.strip() and not math.isfinite(x):
                    raise PlotError(f"{path}:{n}: {h} = {v.strip()!r}: expected a finite number")
                values[h].append(x)
    rows = len(next(iter(values.values()), []))
    if not any(values.values()) and not any(words.values()):
        raise PlotError(f"{path}: a header and no rows; expected at least one row of values "
                        f"under {', '.join(header[:4])}{', ...' if len(header) > 4 else ''}")
    events = words.pop("event", None) or [""] * rows
    columns = {h: np.array(v, dtype=float) for h, v in values.items()}
    return Table(path, columns, events, legacy=False, text=words)


def _unit(column):
    """The unit a column's name ends with, for an axis label: altitude_m -> m, velocity_ft_s ->
    ft/s, heat_flux_btu_ft2_s -> BTU/(ft² s), load_g -> g (the CSV units of `--units si` and
    `--units english`, docs/units.md "Output units")."""
    known = ["btu_ft2_s", "btu_ft2", "ft_lbf", "kg_m3", "slug_ft3", "lbf_ft2", "w_m2", "j_m2",
             "m_s", "ft_s", "km_s", "deg", "pa", "nmi", "km", "ft2", "m2", "ft", "m", "s", "g"]
    for u in known:
        if column.endswith("_" + u):
            return {"w_m2": "W/m²", "j_m2": "J/m²", "kg_m3": "kg/m³", "slug_ft3": "slug/ft³",
                    "lbf_ft2": "lbf/ft²", "pa": "Pa", "btu_ft2_s": "BTU/(ft² s)",
                    "btu_ft2": "BTU/ft²", "ft_lbf": "ft lbf", "ft2": "ft²",
                    "m2": "m²"}.get(u, u.replace("_", "/"))
    return ""


def _label(table, column, name):
    u = _unit(column)
    return f"{name} [{u}]" if u else name


def _mark_events(ax, table, x, y, names=("load_peak", "heat_flux_peak", "skip_out")):
    for i, ev in enumerate(table.events):
        for name in ev.split(";"):
            if name in names:
                ax.plot(x[i], y[i], "o", color="C3", ms=5)
                ax.annotate(name.replace("_", " "), (x[i], y[i]), textcoords="offset points",
                            xytext=(5, 5), fontsize=8, color="C3")


# The events each panel marks: the peaks of the quantity it shows, and a skip-out where it has one.
_PANEL_EVENTS = {"load": ("load_peak", "skip_out"), "heat": ("heat_flux_peak",),
                 "altitude": ("skip_out",)}


def _scaled(column, values):
    """A column as drawn, and its axis unit: speeds in m/s in km/s (in ft/s as they are),
    altitudes in m in km (in ft in kft), heat fluxes in W/m² in MW/m² (in BTU/(ft² s) as they
    are), longitudes continued across the antimeridian (a track from 174 E to 165 W is drawn to
    195 E, one line, not two)."""
    if column.endswith("_m_s") and "velocity" in column:
        return values / 1e3, "km/s"
    if column == "altitude_m":
        return values / 1e3, "km"
    if column == "altitude_ft":
        return values / 1e3, "kft"
    if column == "heat_flux_w_m2":
        return values / 1e6, "MW/m²"
    if column == "longitude_deg" and len(values):
        finite = np.isfinite(values)
        out = np.array(values, dtype=float)
        out[finite] = np.degrees(np.unwrap(np.radians(out[finite])))
        return out, _unit(column)
    return values, _unit(column)


def _panel(ax, table, xq, yq, xname, yname, title):
    xc, yc = table.find(xq), table.find(yq)
    (x, xu), (y, yu) = _scaled(xc, table.columns[xc]), _scaled(yc, table.columns[yc])
    ax.plot(x, y, color="C0", lw=1.5)
    marks = _PANEL_EVENTS.get(yq.split("_")[0], ())
    if marks:
        _mark_events(ax, table, x, y, marks)
    ax.set_xlabel(f"{xname} [{xu}]" if xu else xname)
    ax.set_ylabel(f"{yname} [{yu}]" if yu else yname)
    ax.set_title(title, fontsize=11)
    ax.grid(True, alpha=0.3)


def trajectory_panels(table):
    """The standard entry figures: (x quantity, y quantity, x label, y label, title)."""
    panels = [
        ("velocity", "altitude", "Earth-relative speed", "altitude", "Altitude vs speed"),
        ("time", "load_g", "time", "sensed load", "Load vs time"),
        ("altitude", "load_g", "altitude", "sensed load", "Load vs altitude"),
        ("altitude", "flight_path_angle", "altitude", "flight-path angle",
         "Flight-path angle vs altitude"),
        ("time", "heat_flux", "time", "heat flux (stagnation)", "Heat flux vs time"),
        ("longitude", "latitude", "longitude", "latitude", "Ground track"),
    ]
    if _guided(table):
        panels.insert(1, ("time", "bank", "time", "bank angle", "Bank angle vs time"))
    # A quantity not computed (an empty CSV field: the heat flux without a nose_radius, Mach
    # without a speed of sound) has no figure.
    return [p for p in panels if table.has(p[0]) and table.has(p[1])
            and not (len(table.get(p[1])) and np.isnan(table.get(p[1])).all())]


def _guided(table):
    """A guided run's CSV: its bank_command_deg column holds commands (it is empty unguided)."""
    return "bank_command_deg" in table.columns and \
        bool(np.isfinite(table.columns["bank_command_deg"]).any())


def legacy_panels(table):
    """The thesis's figures for a legacy case (Figures 23-25, 35-40): against altitude."""
    return [
        ("altitude", "velocity", "altitude", "speed (the thesis's non-rotating Earth)",
         "Velocity vs altitude"),
        ("altitude", "flight_path_angle", "altitude", "flight-path angle (positive below the horizon)",
         "Flight-path angle vs altitude"),
        ("altitude", "load_thesis_g", "altitude", "load (thesis, with gravity)",
         "Load vs altitude"),
    ]


def _bank_panel(ax, table):
    """A guided run's bank: the command (held each guidance cycle) and the flown angle (rolling
    toward it within the roll limits), with the reversals marked."""
    t = table.get("time")
    ax.step(t, table.columns["bank_command_deg"], where="post", color="C1", lw=1.0,
            label="commanded")
    flown = table.get("bank")
    ax.plot(t, flown, color="C0", lw=1.5, label="flown")
    reversals = [i for i, ev in enumerate(table.events) if "bank_reversal" in ev.split(";")]
    if reversals:
        ax.plot(t[reversals], flown[reversals], "o", color="C3", ms=4,
                label=f"bank reversal ({len(reversals)})")
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel(_label(table, table.find("time"), "time"))
    ax.set_ylabel(_label(table, table.find("bank"), "bank angle (0 = lift up)"))
    ax.set_title("Bank angle vs time", fontsize=11)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)


def draw_panel(ax, table, panel):
    xq, yq, xname, yname, title = panel
    if title == "Bank angle vs time":
        _bank_panel(ax, table)
        return
    _panel(ax, table, xq, yq, xname, yname, title)
    if title == "Ground track":
        x, y = _scaled(table.find(xq), table.get(xq))[0], table.get(yq)
        if len(x):
            ax.plot(x[0], y[0], "^", color="C2", label="entry")
            ax.plot(x[-1], y[-1], "s", color="C3", label="end")
            ax.legend(fontsize=8)
        span_x = np.ptp(x) if len(x) else 0.0
        span_y = np.ptp(y) if len(y) else 0.0
        if span_y < 1e-6 * max(span_x, 1.0):
            ax.set_ylim(y[0] - 1.0, y[0] + 1.0)  # an equatorial track: show a band around it


def sheet(table, title=None):
    """One figure with every standard panel for the table."""
    panels = legacy_panels(table) if table.legacy else trajectory_panels(table)
    if not panels:
        raise PlotError(f"{table.path}: none of the standard figures can be drawn from its "
                        f"columns ({', '.join(table.columns)})")
    ncols = 3 if len(panels) > 4 else len(panels) if len(panels) <= 3 else 2
    nrows = math.ceil(len(panels) / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(5.2 * ncols, 4.2 * nrows), squeeze=False)
    for ax, panel in zip(axes.flat, panels):
        draw_panel(ax, table, panel)
    for ax in list(axes.flat)[len(panels):]:
        ax.set_visible(False)
    kind = "legacy engine, LOAD.DAT" if table.legacy else "trajectory"
    fig.suptitle(title or f"{os.path.basename(table.path)} ({kind})", fontsize=13)
    fig.tight_layout()
    return fig


def figure_format(out, fmt=None):
    """The figure's format: the file name's extension, or for `-` (standard output, which has
    none) `fmt` ("png", the default, or "svg"). `fmt` with a file name must agree with it."""
    if fmt is not None and fmt not in ("png", "svg"):
        raise PlotError(f"--format {fmt}: expected png or svg")
    if out == "-":
        return fmt or "png"
    ext = os.path.splitext(out)[1].lower()
    if ext not in (".png", ".svg"):
        raise PlotError(f"-o {out}: expected a file name ending in .png or .svg (or - for "
                        f"standard output)")
    if fmt is not None and fmt != ext[1:]:
        raise PlotError(f"--format {fmt} with -o {out}: the file name says {ext[1:]}; --format is "
                        f"for -o - (standard output)")
    return ext[1:]


def write_output(out, data, what):
    """Writes the bytes `data` to the file `out`. A FIFO, a device or any other file that is not a
    regular one is written directly: a file renamed over it would replace it (as root, over
    /dev/null). Anything else is written to a unique temporary in its folder, created exclusively
    (no link followed) and written through that descriptor, given the permissions a new file
    gets, and renamed over `out`, so that no half-written file is left under its name; the
    temporary is removed on failure. An OSError becomes PlotError "cannot write the WHAT OUT:
    REASON"."""
    try:
        try:
            existing = os.stat(out)
        except FileNotFoundError:
            existing = None
        if existing is not None and not stat.S_ISREG(existing.st_mode):
            with open(out, "wb") as f:
                f.write(data)
            return
        fd, tmp = tempfile.mkstemp(dir=os.path.dirname(out) or ".",
                                   prefix="." + os.path.basename(out) + ".")
        try:
            with os.fdopen(fd, "wb") as f:
                umask = os.umask(0)
                os.umask(umask)
                os.fchmod(f.fileno(), 0o666 & ~umask)
                f.write(data)
            os.replace(tmp, out)
        except BaseException:
            try:
                os.unlink(tmp)
            except OSError:
                pass
            raise
    except OSError as e:
        raise PlotError(f"cannot write the {what} {out}: {e.strerror or e}") from None


def refuse_terminal(out):
    """A figure is binary: written to a terminal it would only garble the screen."""
    if out == "-" and sys.stdout.isatty():
        raise PlotError("-o -: standard output is a terminal; redirect it to a file or a program "
                        "(e.g. `> sheet.png`), or give a file name")


def save(fig, out, fmt=None):
    """Writes the figure to `out` (write_output: through a temporary renamed over it, or directly
    to a FIFO or device), or to standard output for `-`."""
    kind = figure_format(out, fmt)
    if out == "-":
        refuse_terminal(out)
        buf = io.BytesIO()
        fig.savefig(buf, dpi=110, format=kind)
        plt.close(fig)
        sys.stdout.buffer.write(buf.getvalue())
        sys.stdout.flush()
        return
    # Drawn in memory first: a FIFO cannot seek, as the PNG writer may.
    buf = io.BytesIO()
    try:
        fig.savefig(buf, dpi=110, format=kind)
    finally:
        plt.close(fig)
    write_output(out, buf.getvalue(), "figure")


def plot(path, out, title=None, fmt=None):
    """The standard figures of a file, chosen by its columns: a Monte Carlo CSV
    (`reentry montecarlo --out`) gets montecarlo_sheet, a trajectory CSV or LOAD.DAT sheet; a
    GeoJSON file (`--track FILE.geojson`) gets map_sheet. `out` "-" is standard output (PNG
    unless `fmt` is "svg")."""
    figure_format(out, fmt)  # a bad name or format is refused before any drawing
    refuse_terminal(out)
    if os.path.splitext(path)[1].lower() in (".geojson", ".json"):
        save(map_sheet(path, title), out, fmt)
        return
    table = read_table(path)
    fig = montecarlo_sheet(table, title) if is_montecarlo(table) else sheet(table, title)
    save(fig, out, fmt)


# ---------------------------------------------------------------------------------------------
# A map (`--track FILE.geojson`, docs/orbit.md "On a map"): the features on longitude/latitude
# axes, the whole world (an equirectangular frame with a 30 deg graticule) and a detail about
# them. No coastlines: Cartopy (python3-cartopy) is not a dependency, and its Natural Earth
# outlines are downloaded at first use, which an offline build cannot do.

def read_geojson(path):
    """The FeatureCollection of a GeoJSON file, checked; returns its features."""
    try:
        with open(path) as f:
            doc = json.load(f)
    except (OSError, ValueError) as e:
        raise PlotError(f"{path}: not a GeoJSON file ({e})") from e
    if not isinstance(doc, dict) or doc.get("type") != "FeatureCollection":
        raise PlotError(f"{path}: not a GeoJSON FeatureCollection (reentry run --track)")
    return doc.get("features", [])


def _map_parts(geometry):
    """(kind, [arrays of [lon, lat]]) of a geometry: "line", "polygon" or "point"."""
    t, c = geometry["type"], geometry["coordinates"]
    if t == "Point":
        return "point", [np.array([c[:2]], dtype=float)]
    if t == "LineString":
        return "line", [np.array(c, dtype=float)[:, :2]]
    if t == "MultiLineString":
        return "line", [np.array(p, dtype=float)[:, :2] for p in c]
    if t == "Polygon":
        return "polygon", [np.array(c[0], dtype=float)[:, :2]]
    if t == "MultiPolygon":
        return "polygon", [np.array(p[0], dtype=float)[:, :2] for p in c]
    raise PlotError(f"a {t} geometry is not drawn")


def _unwrapped(xy, reference):
    """Longitudes taken within 180 deg of `reference` (a detail across the antimeridian in one
    piece); None leaves them as they are."""
    if reference is None:
        return xy
    xy = xy.copy()
    xy[:, 0] = reference + np.remainder(xy[:, 0] - reference + 180.0, 360.0) - 180.0
    return xy


def _feature_label(f):
    """A feature's legend entry: its name, with the ellipse's semi-axes (km) and the site's
    position (degrees, as `--site` takes it)."""
    p = f.get("properties", {})
    name = p.get("name", "")
    if f["geometry"]["type"] in ("Polygon", "MultiPolygon") and "semi_major_m" in p:
        return (f"{name}: semi-axes {p['semi_major_m'] / 1000.0:.1f} x "
                f"{p['semi_minor_m'] / 1000.0:.1f} km ({p.get('points', '?')} points)")
    if name == "site" and "latitude_deg" in p:
        return f"site {p['latitude_deg']:g}, {p['longitude_deg']:g} deg"
    return name


def _draw_features(ax, features, labels, reference=None):
    """Draws the features: the track as a line, the ellipse filled (its outline the polygon's
    own vertices), the landing points as dots, the site (a Monte Carlo's `--site`) as a black
    star on top, the other points as circles; with `labels`, each named in the legend."""
    landed = [[], []]
    for f in features:
        kind, parts = _map_parts(f["geometry"])
        parts = [_unwrapped(xy, reference) for xy in parts]
        properties = f.get("properties", {})
        label = _feature_label(f) if labels else None
        for i, xy in enumerate(parts):
            if kind == "line":
                ax.plot(xy[:, 0], xy[:, 1], color="C0", lw=1.4, label=label if i == 0 else None)
            elif kind == "polygon":
                ax.fill(xy[:, 0], xy[:, 1], color="C3", alpha=0.25, lw=1.2, ec="C3",
                        label=label if i == 0 else None, zorder=2.5)
            elif "sample" in properties:
                landed[0].append(xy[0, 0])
                landed[1].append(xy[0, 1])
            elif properties.get("name") == "site":
                ax.plot(xy[0, 0], xy[0, 1], "*", color="k", ms=13, mfc="gold", mew=0.8,
                        label=label, zorder=4)
            else:
                ax.plot(xy[0, 0], xy[0, 1], "o", ms=5, label=label, zorder=3)
    if landed[0]:
        ax.plot(landed[0], landed[1], ".", color="0.3", ms=3,
                label=f"{len(landed[0])} landing points" if labels else None)


def _extent(features, reference, margin=0.1):
    xy = np.concatenate([_unwrapped(p, reference) for f in features
                         for p in _map_parts(f["geometry"])[1]])
    (x0, y0), (x1, y1) = xy.min(axis=0), xy.max(axis=0)
    half = max(x1 - x0, y1 - y0, 0.02) * (0.5 + margin)
    cx, cy = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
    return cx - half, cx + half, cy - half, cy + half


def map_sheet(path, title=None):
    """The features of a `--track` GeoJSON on the world (equirectangular, longitude east, latitude
    north, in degrees) and about them."""
    features = read_geojson(path)
    if not features:
        raise PlotError(f"{path}: no features to draw")
    fig, (world, detail) = plt.subplots(1, 2, figsize=(14, 5.2),
                                        gridspec_kw={"width_ratios": [2, 1]})
    # The detail's longitudes continuous about the first position's: a track or a footprint
    # across the antimeridian is drawn in one piece there, its ticks read modulo 360.
    reference = float(_map_parts(features[0]["geometry"])[1][0][0, 0])
    for ax, labels, ref in ((world, False, None), (detail, True, reference)):
        _draw_features(ax, features, labels, ref)
        ax.set_xlabel("longitude [deg]")
        ax.set_ylabel("latitude [deg]")
        ax.grid(True, alpha=0.3)
    world.set_xlim(-180, 180)
    world.set_ylim(-90, 90)
    world.set_xticks(range(-180, 181, 30))
    world.set_yticks(range(-90, 91, 30))
    world.axhline(0.0, color="0.6", lw=0.6)
    world.set_aspect("equal")
    world.set_title("the world (equirectangular; no coastlines)", fontsize=11)
    x0, x1, y0, y1 = _extent(features, reference)
    detail.xaxis.set_major_formatter(
        matplotlib.ticker.FuncFormatter(lambda x, _: f"{(x + 180.0) % 360.0 - 180.0:g}"))
    detail.set_xlim(x0, x1)
    detail.set_ylim(y0, y1)
    # Equal distances on the ground at the detail's mid-latitude.
    detail.set_aspect(1.0 / max(math.cos(math.radians(0.5 * (y0 + y1))), 0.05))
    detail.set_title("detail", fontsize=11)
    # The legend (the detail's artists: each feature named, with the ellipse's semi-axes and the
    # site's position) below both panels, where it hides no feature.
    handles, labels = detail.get_legend_handles_labels()
    rows = max(1, math.ceil(len(labels) / 4))
    fig.legend(handles, labels, loc="lower center", ncol=min(4, max(1, len(labels))), fontsize=9,
               frameon=False)
    fig.suptitle(title or os.path.basename(path), fontsize=13)
    fig.tight_layout(rect=(0.0, 0.055 * rows + 0.02, 1.0, 1.0))
    return fig


# ---------------------------------------------------------------------------------------------
# Monte Carlo: histograms of peak load and heat load, the landing footprint and its 3-sigma
# ellipse (docs/python.md)

# The columns that make a CSV a Monte Carlo's (docs/montecarlo.md, "The CSV"); with
# `--units english` heat_load_btu_ft2 stands for heat_load_j_m2 (as every English column for its
# SI one: _si_columns).
MONTECARLO_COLUMNS = ("sample", "outcome", "peak_load_g", "heat_load_j_m2", "end_latitude_deg",
                      "end_longitude_deg")
# Outcomes of samples that never flew (their results are 0) and of samples that landed.
_NOT_FLOWN = ("no_entry", "invalid_input")
_LANDED = ("stop_altitude", "ground")
# The footprint's east/north are on a sphere of this radius: WGS-84's equatorial radius (NIMA
# TR8350.2), which is also the thesis's 3443.9 nmi to 0.002 %. The engine's latitudes are
# geocentric; a sphere's km differ from an ellipsoid's local radii of curvature by under 0.7 %
# (the meridian's at the equator), which scales the ellipse's axes by as much and no more.
FOOTPRINT_RADIUS_M = 6378137.0


def is_montecarlo(table):
    names = {_si_name(c)[0] for c in table.columns} | set(table.text)
    return all(c in names for c in MONTECARLO_COLUMNS)


def _montecarlo_columns(source):
    """(numeric columns, outcomes, name) of a Monte Carlo CSV path, a Table, a reentry.MonteCarlo
    or a mapping of columns (numpy arrays, "outcome" as str)."""
    if isinstance(source, (str, os.PathLike)):
        source = read_table(os.fspath(source))
    if isinstance(source, Table):
        if not is_montecarlo(source):
            raise PlotError(f"{source.path}: not a Monte Carlo CSV (reentry montecarlo --out); "
                            f"it needs the columns {', '.join(MONTECARLO_COLUMNS)}")
        return _si_columns(source.columns), np.asarray(source.text["outcome"], dtype=str), \
            os.path.basename(source.path)
    if hasattr(source, "columns") and hasattr(source, "summary"):  # a reentry.MonteCarlo
        columns = {c: source[c] for c in source.columns}
        name = source.summary.get("scenario", "Monte Carlo")
    else:
        columns, name = dict(source), "Monte Carlo"
    outcome = columns.pop("outcome", None)
    columns = _si_columns({k: np.asarray(v, dtype=float) for k, v in columns.items()})
    missing = [c for c in MONTECARLO_COLUMNS if c not in columns and
               (c != "outcome" or outcome is None)]
    if missing:
        raise PlotError(f"Monte Carlo columns missing: {', '.join(missing)}")
    return columns, np.asarray(outcome, dtype=str), name


def local_east_north_km(latitude_deg, longitude_deg, radius_m=FOOTPRINT_RADIUS_M):
    """Points as east and north [km] about their mean on a sphere of radius_m (an equirectangular
    projection at the mean latitude: its error grows as (distance / radius)^2, 1e-5 relative at
    20 km, 0.5 % at 450 km, the Freeflyer footprint's semi-major axis). Longitudes are taken within 180 deg of the first, so a footprint across the
    antimeridian stays in one piece. Returns (east, north, (mean latitude, mean longitude))."""
    lat = np.radians(np.asarray(latitude_deg, dtype=float))
    lon = np.radians(np.asarray(longitude_deg, dtype=float))
    if lat.size == 0:
        return np.array([]), np.array([]), (math.nan, math.nan)
    lon = lon[0] + np.remainder(lon - lon[0] + math.pi, 2 * math.pi) - math.pi
    lat0, lon0 = float(np.mean(lat)), float(np.mean(lon))
    r_km = radius_m / 1000.0
    east = r_km * math.cos(lat0) * (lon - lon0)
    north = r_km * (lat - lat0)
    lon0_deg = (math.degrees(lon0) + 180.0) % 360.0 - 180.0
    return east, north, (math.degrees(lat0), lon0_deg)


def covariance_ellipse(x, y, k=3.0):
    """The k-sigma ellipse of points (x, y): centred on their mean, its semi-axes k sqrt(lambda)
    for the eigenvalues lambda of the sample covariance (n - 1), the major axis at `angle_deg`
    from +x towards +y. For a 2-D normal, k = 3 is the Mahalanobis distance 3, which holds
    1 - exp(-k^2 / 2) = 98.9 % of the points (`coverage`; the 1-D "3 sigma" 99.73 % would need
    k = 3.44). The 2x2 eigen-decomposition is in closed form (not numpy.linalg), so the tests
    check it against numpy's."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    n = x.size
    if n < 3:
        raise PlotError(f"a covariance ellipse needs at least 3 points, not {n}")
    mx, my = float(np.mean(x)), float(np.mean(y))
    dx, dy = x - mx, y - my
    sxx = float(np.dot(dx, dx)) / (n - 1)
    syy = float(np.dot(dy, dy)) / (n - 1)
    sxy = float(np.dot(dx, dy)) / (n - 1)
    half_trace = 0.5 * (sxx + syy)
    radius = math.hypot(0.5 * (sxx - syy), sxy)
    major, minor = half_trace + radius, max(half_trace - radius, 0.0)
    return {
        "centre": (mx, my),
        "covariance": [[sxx, sxy], [sxy, syy]],
        "semi_major": k * math.sqrt(major),
        "semi_minor": k * math.sqrt(minor),
        "angle_deg": math.degrees(0.5 * math.atan2(2.0 * sxy, sxx - syy)),
        "k": k,
        "coverage": 1.0 - math.exp(-0.5 * k * k),
        "points": n,
    }


def footprint(source, k=3.0, radius_m=FOOTPRINT_RADIUS_M):
    """The landing footprint of a Monte Carlo (CSV path, reentry.MonteCarlo or columns): the
    samples that landed (outcome stop_altitude or ground) as east/north km about their mean, and
    their k-sigma ellipse (covariance_ellipse, in km; "mean_latitude_deg", "mean_longitude_deg"
    added). Returns (east, north, ellipse)."""
    columns, outcome, _ = _montecarlo_columns(source)
    return _footprint(columns, outcome, k, radius_m)


def _footprint(columns, outcome, k, radius_m):
    landed = np.isin(outcome, _LANDED)
    east, north, (lat0, lon0) = local_east_north_km(columns["end_latitude_deg"][landed],
                                                    columns["end_longitude_deg"][landed],
                                                    radius_m)
    ellipse = covariance_ellipse(east, north, k) if east.size >= 3 else None
    if ellipse:
        ellipse.update(mean_latitude_deg=lat0, mean_longitude_deg=lon0, radius_m=radius_m)
    return east, north, ellipse


def _histogram(ax, values, xlabel, title, color):
    ax.hist(values, bins="auto" if values.size > 1 else 1, color=color, alpha=0.8,
            edgecolor="white", linewidth=0.4)
    if values.size:
        mean, p99 = float(np.mean(values)), float(np.percentile(values, 99))
        ax.axvline(mean, color="k", lw=1.2, label=f"mean {mean:.4g}")
        ax.axvline(p99, color="C3", lw=1.2, ls="--", label=f"p99 {p99:.4g}")
        ax.legend(fontsize=8)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("samples")
    ax.set_title(title, fontsize=11)
    ax.grid(True, alpha=0.3)


# A guided Monte Carlo's extra columns (docs/guidance.md): the miss where guidance ended, and
# its parts along (beyond the target: positive) and across (to the right) the guided track.
GUIDANCE_COLUMNS = ("guidance_miss_m", "guidance_downrange_error_m", "guidance_crossrange_error_m")
# The scatter about the target is linear within this [km] and logarithmic beyond: a guided
# footprint is metres wide at its core and tens of kilometres in its tail, and both matter.
TARGET_SCATTER_LINEAR_KM = 0.1


def is_guided_montecarlo(columns):
    return all(c in columns for c in GUIDANCE_COLUMNS)


def guidance_misses(source):
    """A guided Monte Carlo's flown samples: (miss [m], downrange error [m], crossrange error
    [m]) as arrays, the parts NaN where guidance never ended (docs/guidance.md)."""
    columns, outcome, _ = _montecarlo_columns(source)
    if not is_guided_montecarlo(columns):
        raise PlotError(f"not a guided Monte Carlo: it needs the columns "
                        f"{', '.join(GUIDANCE_COLUMNS)}")
    flown = ~np.isin(outcome, _NOT_FLOWN)
    return tuple(columns[c][flown] for c in GUIDANCE_COLUMNS)


# The unit of the Monte Carlo figures' distances: km, or nmi for a `--units english` CSV.
_KM, _NMI = ("km", 1000.0), ("nmi", 1852.0)


def _miss_histogram(ax, miss_m, unit=_KM):
    """The misses on logarithmic bins (they span metres to hundreds of kilometres), with the
    median and the 99th percentile marked; in km (or nmi: unit)."""
    miss_km = miss_m[np.isfinite(miss_m)] / unit[1]
    positive = miss_km[miss_km > 0.0]
    if positive.size:
        low, high = float(np.min(positive)), float(np.max(positive))
        bins = np.geomspace(low, high * 1.0001, 40) if high > low else 1
        ax.hist(positive, bins=bins, color="C4", alpha=0.8, edgecolor="white", linewidth=0.4)
        ax.set_xscale("log")
        for q, style, color in ((50, "-", "k"), (99, "--", "C3")):
            v = float(np.percentile(miss_km, q))
            ax.axvline(max(v, low), color=color, lw=1.2, ls=style,
                       label=f"p{q} {_km(v) if unit == _KM else f'{v:.3g} nmi'}")
        within = float(np.mean(miss_km <= 1.0)) * 100.0
        ax.legend(fontsize=8, title=f"{within:.1f} % within 1 {unit[0]}", title_fontsize=8)
    ax.set_xlabel(f"miss distance at the terminal condition [{unit[0]}] (log scale)")
    ax.set_ylabel("samples")
    ax.set_title("Guidance miss", fontsize=11)
    ax.grid(True, alpha=0.3)


def _km(v):
    return f"{v * 1000:.3g} m" if v < 1.0 else f"{v:.3g} km"


def _target_scatter(ax, downrange_m, crossrange_m, unit=_KM):
    """The end points about the target (at the origin), crossrange to the right, downrange
    beyond it up, on axes linear within TARGET_SCATTER_LINEAR_KM (in km, or nmi: unit) and
    logarithmic beyond."""
    ok = np.isfinite(downrange_m) & np.isfinite(crossrange_m)
    x, y = crossrange_m[ok] / unit[1], downrange_m[ok] / unit[1]
    label = f"{x.size} guided to the terminal condition"
    if (~ok).sum():
        label += f" ({int((~ok).sum())} never reached it: not shown)"
    ax.plot(x, y, ".", ms=3, color="C4", alpha=0.6, label=label)
    ax.plot(0.0, 0.0, "+", color="k", ms=12, mew=1.5, label="target")
    for axis in ("x", "y"):
        getattr(ax, f"set_{axis}scale")("symlog", linthresh=TARGET_SCATTER_LINEAR_KM)
    reach = max(float(np.max(np.abs(np.concatenate([x, y])))) if x.size else 1.0, 1.0)
    ax.set_xlim(-1.3 * reach, 1.3 * reach)
    ax.set_ylim(-1.3 * reach, 1.3 * reach)
    ax.set_xlabel(f"crossrange error [{unit[0]}], right + "
                  f"(linear within ±{TARGET_SCATTER_LINEAR_KM:g})")
    ax.set_ylabel(f"downrange error [{unit[0]}], beyond + "
                  f"(linear within ±{TARGET_SCATTER_LINEAR_KM:g})")
    ax.set_title("End points about the target", fontsize=11)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")


def _miss_cdf(ax, miss_m, unit=_KM):
    miss_km = np.sort(miss_m[np.isfinite(miss_m)]) / unit[1]
    if miss_km.size:
        ax.step(miss_km, np.arange(1, miss_km.size + 1) / miss_km.size * 100.0, where="post",
                color="C4")
        ax.set_xscale("log")
        ax.axvline(1.0, color="C3", lw=1.0, ls=":", label=f"1 {unit[0]}")
        ax.legend(fontsize=8, loc="lower right")
    ax.set_xlabel(f"miss distance [{unit[0]}] (log scale)")
    ax.set_ylabel("samples within [%]")
    ax.set_ylim(0.0, 100.0)
    ax.set_title("Share of samples within a miss", fontsize=11)
    ax.grid(True, alpha=0.3, which="both")


def _ended_label(outcome):
    """What the footprint's points are: the samples that ended at the stop altitude (still in
    flight there) or on the ground, said as such ("1000 at the stop altitude")."""
    parts = [f"{int(np.sum(outcome == o))} {what}" for o, what in
             (("stop_altitude", "at the stop altitude"), ("ground", "on the ground"))
             if np.any(outcome == o)]
    return ", ".join(parts) or "none ended at the stop altitude or on the ground"


def montecarlo_sheet(source, title=None, k=3.0):
    """One figure: histograms of the peak sensed load and the heat load of the flown samples (the
    summary's statistics are over the same samples), and the landing footprint with its k-sigma
    ellipse; for a guided Monte Carlo a second row: the miss distances' histogram, the end points
    about the target and the share of samples within a miss. In the CSV's units: a
    `--units english` CSV's heat load in BTU/ft², its distances in nmi."""
    from matplotlib.patches import Ellipse

    columns, outcome, name = _montecarlo_columns(source)
    flown = ~np.isin(outcome, _NOT_FLOWN)
    guided = is_guided_montecarlo(columns)
    fig, grid = plt.subplots(2 if guided else 1, 3, figsize=(16, 9.6 if guided else 4.8),
                             squeeze=False)
    axes = grid[0]
    _histogram(axes[0], columns["peak_load_g"][flown], "peak sensed load [g]",
               "Peak load", "C0")
    english = getattr(columns, "english", False)
    heat = columns["heat_load_j_m2"][flown]
    if heat.size and np.isnan(heat).all():
        axes[1].set_visible(False)  # not computed (no nose_radius): no figure of it
    elif english:
        _histogram(axes[1], heat / _UNIT_TO_SI["btu_ft2"], "heat load [BTU/ft²]", "Heat load",
                   "C1")
    else:
        _histogram(axes[1], heat / 1e6, "heat load [MJ/m²]", "Heat load", "C1")
    unit = _NMI if english else _KM
    if guided:
        miss, downrange, crossrange = (columns[c][flown] for c in GUIDANCE_COLUMNS)
        _miss_histogram(grid[1][0], miss, unit)
        _target_scatter(grid[1][1], downrange, crossrange, unit)
        _miss_cdf(grid[1][2], miss, unit)
    east, north, ellipse = _footprint(columns, outcome, k, FOOTPRINT_RADIUS_M)
    if english:  # the footprint's km in nmi
        scale = 1000.0 / _NMI[1]
        east, north = east * scale, north * scale
        if ellipse:
            ellipse = dict(ellipse, centre=(ellipse["centre"][0] * scale,
                                            ellipse["centre"][1] * scale),
                           semi_major=ellipse["semi_major"] * scale,
                           semi_minor=ellipse["semi_minor"] * scale)
    ax = axes[2]
    ax.plot(east, north, ".", ms=3, color="C2", alpha=0.6, label=_ended_label(outcome))
    if ellipse:
        e = Ellipse(ellipse["centre"], 2 * ellipse["semi_major"], 2 * ellipse["semi_minor"],
                    angle=ellipse["angle_deg"], fill=False, color="C3", lw=1.6,
                    label=f"{k:g}-sigma ellipse ({100 * ellipse['coverage']:.1f} %): "
                          f"{ellipse['semi_major']:.3g} x {ellipse['semi_minor']:.3g} {unit[0]}")
        ax.add_patch(e)
        ax.plot(*ellipse["centre"], "+", color="k", ms=10)
        ax.set_title(f"Landing footprint about {ellipse['mean_latitude_deg']:.4f}°, "
                     f"{ellipse['mean_longitude_deg']:.4f}°", fontsize=11)
    else:
        ax.set_title("Landing footprint (fewer than 3 landed)", fontsize=11)
    ax.set_xlabel(f"east [{unit[0]}]")
    ax.set_ylabel(f"north [{unit[0]}]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    fig.suptitle(title or f"{name}: {outcome.size} samples, {int(flown.sum())} flown",
                 fontsize=13)
    fig.tight_layout()
    return fig


def montecarlo_plot(source, out, title=None, k=3.0):
    """montecarlo_sheet of a Monte Carlo CSV path, a reentry.MonteCarlo or columns, to out (.png
    or .svg)."""
    save(montecarlo_sheet(source, title, k), out)


# ---------------------------------------------------------------------------------------------
# compare: a predicted profile against measured or reference data (the thesis's FLV.FOR step)

# The size in SI of each unit a column's name may end with: NIST SP 811 (2008), Appendix B.8
# (ft = 0.3048 m, nmi = 1852 m, lbf = lbm g0 = 4.4482216152605 N, BTU_IT = 1055.05585262 J;
# src/io/output_units.hpp has the same).
_FT, _LBF, _BTU = 0.3048, 0.45359237 * 9.80665, 1055.05585262
_UNIT_TO_SI = {"m": 1.0, "km": 1000.0, "ft": _FT, "nmi": 1852.0, "m_s": 1.0, "km_s": 1000.0,
               "ft_s": _FT, "deg": 1.0, "s": 1.0, "g": 1.0, "kg_m3": 1.0,
               "slug_ft3": _LBF / _FT / _FT ** 3, "pa": 1.0,
               "lbf_ft2": _LBF / _FT ** 2, "w_m2": 1.0, "j_m2": 1.0,
               "btu_ft2_s": _BTU / _FT ** 2, "btu_ft2": _BTU / _FT ** 2, "ft_lbf": _FT * _LBF,
               "j": 1.0, "m2": 1.0, "ft2": _FT ** 2}
# Each unit's SI unit, where it is not its own.
_SI_OF = {"km": "m", "ft": "m", "nmi": "m", "km_s": "m_s", "ft_s": "m_s", "slug_ft3": "kg_m3",
          "lbf_ft2": "pa", "btu_ft2_s": "w_m2", "btu_ft2": "j_m2", "ft_lbf": "j", "ft2": "m2"}
# The units of `--units english` (io/output_units.hpp).
_ENGLISH = ("ft", "nmi", "ft_s", "slug_ft3", "lbf_ft2", "btu_ft2_s", "btu_ft2", "ft_lbf", "ft2")


def _si(column):
    """(factor to SI, SI unit) of a column by the unit its name ends with; (1, '') if none."""
    for u in sorted(_UNIT_TO_SI, key=len, reverse=True):
        if column.endswith("_" + u):
            return _UNIT_TO_SI[u], _SI_OF.get(u, u)
    return 1.0, ""


def _si_name(column):
    """(the SI column's name, factor to SI, whether it was English) of a column:
    heat_load_btu_ft2 -> (heat_load_j_m2, 11356.53..., True); an SI column's own name."""
    for u in sorted(_ENGLISH, key=len, reverse=True):
        if column.endswith("_" + u):
            return column[:-len(u)] + _SI_OF[u], _UNIT_TO_SI[u], True
    return column, 1.0, False


class _Columns(dict):
    """Columns by their SI names, in SI; `english` says the file's were English."""
    english = False


def _si_columns(columns):
    """A CSV's numeric columns in SI under their SI names (a `--units english` CSV's too), for
    the figure code, which computes in SI and draws in the file's units."""
    out = _Columns()
    for name, values in columns.items():
        si_name, factor, english = _si_name(name)
        out[si_name] = values * factor if english else values
        out.english = out.english or english
    return out


# The load columns and what each is: the sensed load (aerodynamic, what an accelerometer reads)
# and the thesis's (with gravity: 1 g apart from the sensed in vacuum, docs/trajectory.md).
_LOAD_DEFINITIONS = {"load_g": "the sensed load", "load_thesis_g": "the thesis's load (with gravity)"}


def _same_definition(run, flight, ry_c, fy_c, notes):
    """The run's column for the flight's quantity in the same definition where the run has it
    (a LOAD.DAT's load_thesis_g against the run's load_thesis_g, not its sensed load_g); else
    the run's, with a note that two definitions are compared."""
    if ry_c == fy_c:
        return ry_c
    if fy_c in run.columns:
        notes.append(f"compared {fy_c} with {fy_c}: {flight.path} has {fy_c}, and so does the run "
                     f"(its {ry_c} is another definition)")
        return fy_c
    if ry_c in _LOAD_DEFINITIONS and fy_c in _LOAD_DEFINITIONS:
        notes.append(f"warning: {_LOAD_DEFINITIONS[ry_c]} ({ry_c}) compared with "
                     f"{_LOAD_DEFINITIONS[fy_c]} ({fy_c}): they differ by the gravity term, 1 g "
                     "in vacuum, whatever the trajectories")
    return ry_c


# A reversal of x counts as a new piece only when x goes back by more than this share of its
# whole range: the thesis's step-down method steps its altitude back by one interval at a small
# skip (the Freeflyer's LOAD.DAT: 1,000 ft up three times at 167,000 ft, 0.3% of its range),
# which is one pass at the resolution of its rows; a skip-out climbs by tens of percent.
MONOTONE_REVERSAL = 0.02


def monotone_pieces(x, reversal=MONOTONE_REVERSAL):
    """The index ranges [(start, stop), ...] over which x rises or falls (a skip's altitude falls,
    rises, falls: three pieces), a piece ending at the extreme where x turned back by more than
    `reversal` of its range; the pieces share their end points."""
    x = np.asarray(x, dtype=float)
    if len(x) < 2:
        return [(0, len(x))]
    threshold = reversal * float(np.max(x) - np.min(x))
    pieces, start, direction, extreme = [], 0, 0, 0
    for i in range(1, len(x)):
        if direction == 0:
            if abs(x[i] - x[0]) > threshold:
                direction = 1 if x[i] > x[0] else -1
                extreme = int(np.argmax(x[:i + 1]) if direction > 0 else np.argmin(x[:i + 1]))
            continue
        if (x[i] - x[extreme]) * direction > 0:
            extreme = i  # still going the same way
        elif abs(x[i] - x[extreme]) > threshold:
            pieces.append((start, extreme + 1))  # turned back at the extreme
            start, direction = extreme, -direction
            extreme = i
    pieces.append((start, len(x)))
    return pieces


def compare(run_path, flight_path, x, y, out=None, fmt=None):
    """FLIGHT's y interpolated (linearly) onto RUN's x, where RUN's x lies within FLIGHT's range;
    the difference RUN - FLIGHT in SI. The same definition is compared where both files have it
    (a thesis load with a thesis load); where x rises and falls (a skip's altitude), the curves
    are compared piece by piece, the k-th monotone piece of one with the k-th of the other, and
    refused when their numbers of pieces differ. Returns the dict `reentry compare --json`
    prints ("notes": what was compared, and warnings)."""
    if out:
        figure_format(out, fmt)
        refuse_terminal(out)
    run, flight = read_table(run_path), read_table(flight_path)
    notes = []
    rx_c, fx_c, fy_c = run.find(x), flight.find(x), flight.find(y)
    ry_c = _same_definition(run, flight, run.find(y), fy_c, notes)
    (rxf, xu), (ryf, yu) = _si(rx_c), _si(ry_c)
    (fxf, fxu), (fyf, fyu) = _si(fx_c), _si(fy_c)
    if xu != fxu or yu != fyu:
        raise PlotError(f"{run_path} has {rx_c}, {ry_c} and {flight_path} has {fx_c}, {fy_c}: "
                        "their units are not of the same quantity")
    rx, ry = run.columns[rx_c] * rxf, run.columns[ry_c] * ryf
    fx, fy = flight.columns[fx_c] * fxf, flight.columns[fy_c] * fyf
    keep = np.isfinite(fx) & np.isfinite(fy)
    fx, fy = fx[keep], fy[keep]
    if len(fx) < 2:
        raise PlotError(f"{flight_path}: fewer than 2 rows with {fx_c} and {fy_c}")
    rkeep = np.isfinite(rx) & np.isfinite(ry)
    rx, ry = rx[rkeep], ry[rkeep]
    run_pieces, flight_pieces = monotone_pieces(rx), monotone_pieces(fx)
    if len(run_pieces) != len(flight_pieces):
        raise PlotError(f"{x} rises and falls: {run_path} has {len(run_pieces)} monotone "
                        f"piece(s) of {rx_c} and {flight_path} {len(flight_pieces)}, so no point of "
                        f"one pairs with a point of the other (a skip in one only?); compare "
                        f"against a quantity both pass once, e.g. --x time")
    if len(run_pieces) > 1:
        notes.append(f"{x} is not monotone: compared in {len(run_pieces)} pieces, each of one "
                     "with the same piece of the other")
    for path, values, column in ((run_path, rx, rx_c), (flight_path, fx, fx_c)):
        small = len(monotone_pieces(values, 0.0)) - len(monotone_pieces(values))
        if small > 0:
            back = np.flatnonzero(np.diff(np.sign(np.diff(values))) != 0)
            near = float(values[back[0] + 1]) / _si(column)[0] if back.size else float("nan")
            notes.append(f"warning: {column} of {path} goes back {small} time(s) by less than "
                         f"{MONOTONE_REVERSAL:.0%} of its range (first near {near:.6g}): there "
                         f"the curve is not a function of {x}, and its values are compared "
                         "along it sorted")
    at, diff = [], []
    for (ra, rb), (fa, fb) in zip(run_pieces, flight_pieces):
        px, py = fx[fa:fb], fy[fa:fb]
        order = np.argsort(px, kind="stable")
        px, py = px[order], py[order]
        sx, sy = rx[ra:rb], ry[ra:rb]
        inside = (sx >= px[0]) & (sx <= px[-1])
        at.append(sx[inside])
        diff.append(sy[inside] - np.interp(sx[inside], px, py))
    at, diff = np.concatenate(at), np.concatenate(diff)
    if not diff.size:
        raise PlotError(f"{run_path}: no {rx_c} within {flight_path}'s range "
                        f"[{np.min(fx):g}, {np.max(fx):g}] {xu}")
    worst = int(np.argmax(np.abs(diff)))
    result = {
        "x": x, "y": y, "x_unit": xu, "y_unit": yu,
        "run": run_path, "flight": flight_path,
        "run_columns": [rx_c, ry_c], "flight_columns": [fx_c, fy_c],
        "pieces": len(run_pieces),
        "notes": notes,
        "points": int(diff.size),
        "rms_difference": float(np.sqrt(np.mean(diff ** 2))),
        "max_difference": float(np.abs(diff[worst])),
        "max_difference_signed": float(diff[worst]),
        "max_difference_at": float(at[worst]),
    }
    if out:
        fig, ax = plt.subplots(figsize=(8, 5.5))
        ax.plot(rx, ry, color="C0", lw=1.6, label=f"run: {os.path.basename(run_path)}")
        ax.plot(fx, fy, "--", color="C1", lw=1.4, label=f"reference: {os.path.basename(flight_path)}")
        ax.set_xlabel(f"{x} [{xu}]" if xu else x)
        ax.set_ylabel(f"{y} [{yu.replace('_', '/')}]" if yu else y)
        ax.set_title(f"{y} vs {x}: RMS difference {result['rms_difference']:.4g}, "
                     f"max {result['max_difference']:.4g} {yu.replace('_', '/')}", fontsize=11)
        ax.grid(True, alpha=0.3)
        ax.legend()
        fig.tight_layout()
        save(fig, out, fmt)
    return result


# ---------------------------------------------------------------------------------------------
# report: one self-contained HTML page (the pages themselves: report_page.py)

def _png_data_uri(fig):
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100)
    plt.close(fig)
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode("ascii")


# The report pages (reentry report, reentry montecarlo --report): python/reentry_plot/report_page.py.
from .report_page import corridor_report, montecarlo_report, number_text, report, sweep_report  # noqa: E402,F401
