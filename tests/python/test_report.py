"""`reentry report`, `reentry montecarlo --report`, `sweep --report` and `corridor --report`
(docs/report.md), rendered in headless Chromium (Debian's chromium): each page is dumped to a DOM
and to a screenshot, and the DOM is read with html.parser. What is asserted, and against what:
- the inputs table holds the vehicle's mass equal to the scenario file's (read here with tomllib
  and converted to kg by the definitions of the units: NIST SP 811, 1 slug = 14.593902937 kg);
- the peak entry load is `reentry run --json`'s entry_max_load_g to the digits the page prints
  (the same run, the same engine: an independent path through the CLI and its JSON);
- the program line is `reentry --version`'s;
- no Python dict text, no number with more than 6 significant digits, no "-0", every figure an
  <img> with a non-empty alt; the load requirement's verdict in words with its colour class.
Run as its own CTest test (python.report, tests/CMakeLists.txt)."""

import html.parser
import math
import os
import re
import shlex
import shutil
import subprocess
import tomllib

import pytest

from conftest import EXAMPLES

PNG = b"\x89PNG\r\n\x1a\n"
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")

# The scenario's mass in kg, by the unit's definition (NIST SP 811, Appendix B.8).
_MASS_KG = {"kg": 1.0, "g": 1e-3, "lb": 0.45359237, "slug": 14.593902937206364}

# A number as the page prints it: digits with an optional fraction and exponent.
_NUMBER = re.compile(r"(?<![\w.])[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")


class Dom(html.parser.HTMLParser):
    """The parts of a page the tests read: each element's text by id and by data-key, the
    table rows, the images' alt texts, and the text outside verbatim cells, code, script and style
    (names, paths, dates and the command are text, not numbers)."""

    def __init__(self):
        super().__init__()
        self.stack = []  # (tag, attrs)
        self.ids = {}
        self.rows = {}  # (table id, data-key) -> [cell texts]
        self.row = None
        self.cell = None
        self.cell_classes = {}  # (table id, data-key) -> [cell classes]
        self.images = []
        self.text = []
        self.tables = []
        self.body_attrs = {}

    def _table(self):
        for tag, attrs in reversed(self.stack):
            if tag == "table":
                return attrs.get("id")
        return None

    def _skipped(self):
        return any(t in ("script", "style", "code", "title") or
                   "verbatim" in (a.get("class") or "") for t, a in self.stack)

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "img":
            self.images.append(a)
            return
        if tag in ("meta", "br", "link"):
            return
        self.stack.append((tag, a))
        if tag == "body":
            self.body_attrs = a
        if tag == "table":
            self.tables.append(a.get("id"))
        if "id" in a:
            self.ids[a["id"]] = ""
        if tag == "tr" and "data-key" in a:
            self.row = (self._table(), a["data-key"])
            self.rows[self.row] = []
            self.cell_classes[self.row] = []
        if tag in ("td", "th") and self.row:
            self.rows[self.row].append("")
            self.cell_classes[self.row].append(a.get("class") or "")

    def handle_endtag(self, tag):
        while self.stack:
            t, _ = self.stack.pop()
            if t == tag:
                break
        if tag == "tr":
            self.row = None

    def handle_data(self, data):
        for _, a in self.stack:
            if "id" in a:
                self.ids[a["id"]] += " " + data  # text nodes (cells) apart
        if self.row and self.rows[self.row]:
            self.rows[self.row][-1] += data
        if not self._skipped():
            self.text.append(data)


def _significant_digits(token):
    mantissa = re.split(r"[eE]", token.lstrip("+-"))[0]
    digits = mantissa.replace(".", "").lstrip("0")
    if "." not in mantissa:
        digits = digits.rstrip("0")  # 120000: the zeros place the point
    return len(digits)


def _chromium(*args, profile):
    flags = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             "--no-first-run", "--hide-scrollbars", f"--user-data-dir={profile}",
             "--virtual-time-budget=10000"]
    p = subprocess.run([CHROMIUM, *flags, *args], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr[-2000:]
    return p.stdout


def _render(page, tmp_path):
    """The page's DOM after its scripts ran (parsed), and its 1200 x 3000 screenshot."""
    if not CHROMIUM:
        pytest.skip("chromium is not installed (Debian package chromium): the report was not "
                    "rendered in a browser")
    dom_text = _chromium("--dump-dom", page.as_uri(), profile=tmp_path / "profile-dom")
    shot = tmp_path / (page.stem + ".png")
    _chromium("--window-size=1200,3000", f"--screenshot={shot}", page.as_uri(),
              profile=tmp_path / "profile-shot")
    data = shot.read_bytes()
    assert data[:8] == PNG, f"{shot} is not a PNG"
    width, height = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
    assert (width, height) == (1200, 3000)
    # A page of tables and figures, not a blank one: a white 1200 x 3000 PNG compresses to a few
    # kB; the reports measured 300-600 kB.
    assert len(data) > 50_000, f"{shot}: {len(data)} bytes"
    keep = os.environ.get("REENTRY_KEEP_SCREENSHOT")
    if keep:
        shutil.copy(shot, os.path.join(keep, shot.name) if os.path.isdir(keep) else keep)
    dom = Dom()
    dom.feed(dom_text)
    return dom


def _check_page(dom):
    text = " ".join(dom.text)  # one text node a piece: cells apart
    assert "{'" not in text and "{&#x27;" not in text
    too_long = [t for t in _NUMBER.findall(text) if _significant_digits(t) > 6]
    assert not too_long, f"numbers with more than 6 significant digits: {too_long[:10]}"
    assert not re.search(r"(?<![\w.])-0(?:\.0*)?(?![\d.eE])", text), "a -0 in the page"
    assert dom.images, "no figure"
    for img in dom.images:
        assert (img.get("alt") or "").strip(), f"an image without alt text: {img.get('src', '')[:40]}"
        assert img.get("src", "").startswith("data:image/png;base64,")
    # The browser decoded every figure (the page's load handler counts them).
    assert dom.body_attrs.get("data-figures") == str(len(dom.images))
    assert dom.body_attrs.get("data-figures-rendered") == str(len(dom.images))


def _mass_kg(scenario):
    value, unit = tomllib.load(open(scenario, "rb"))["vehicle"]["mass"].split()
    return float(value) * _MASS_KG[unit]


def _equal_to_printed_digits(printed, value):
    """`printed` (a number's text) is `value` rounded to the digits it shows."""
    p = float(printed)
    mantissa = re.split(r"[eE]", printed)[0]
    decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
    exponent = int(re.split(r"[eE]", printed)[1]) if re.search(r"[eE]", printed) else 0
    half_unit = 0.5 * 10.0 ** (exponent - decimals)
    return abs(p - value) <= half_unit * (1 + 1e-9)


@pytest.mark.parametrize("example", ["ballistic-capsule", "stardust", "freeflyer-3deg"])
def test_run_report(cli, cli_json, tmp_path, example):
    scenario = os.path.join(EXAMPLES, example + ".toml")
    page = tmp_path / f"{example}.html"
    cli("report", scenario, "-o", str(page))
    dom = _render(page, tmp_path)
    _check_page(dom)
    for table in ("provenance", "inputs", "results", "events"):
        assert table in dom.tables, table

    # Provenance: the program line is `reentry --version`'s; the command as typed.
    version = cli("--version").stdout.strip()
    assert dom.ids["prov-version"].strip() == version
    command = dom.ids["prov-command"]
    assert command.split()[1:] == ["report", scenario, "-o", str(page)], command
    assert re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", dom.ids["prov-date"].strip())

    # The inputs hold the mass as the file gives it, in kg, to the 6 digits printed.
    cells = dom.rows[("inputs", "vehicle.mass")]
    assert cells[2] == "kg"
    assert _equal_to_printed_digits(cells[1], _mass_kg(scenario)), (cells, _mass_kg(scenario))

    # The peak entry load is the run's, to the digits printed.
    summary = cli_json("run", scenario, "--json")
    cells = dom.rows[("results", "entry_max_load_g")]
    assert cells[2] == "g"
    assert _equal_to_printed_digits(cells[1], summary["entry_max_load_g"]), \
        (cells, summary["entry_max_load_g"])
    classes = dom.cell_classes[("results", "entry_max_load_g")]
    requirement = summary["load_requirement"]
    if requirement is None:
        assert "verdict-none" in classes[3] and "no requirement" in cells[3]
    else:
        met = requirement["entry_ok"]
        assert ("verdict-met" if met else "verdict-not-met") in classes[3]
        assert cells[3].startswith("met" if met else "not met"), cells[3]

    # The figures a run has: altitude-speed, load, heat flux (all three examples have a nose
    # radius), Mach and dynamic pressure (without a speed of sound in the model, the figure's alt
    # says there is no Mach number), ground track.
    alts = [img["alt"] for img in dom.images]
    for start in ("Altitude [km] against Earth-relative speed", "Sensed load [g] against time",
                  "Stagnation-point heat flux", "Dynamic pressure", "Ground track"):
        assert any(a.startswith(start) for a in alts), (start, alts)
    if summary["load_requirement"]:
        load_alt = next(a for a in alts if a.startswith("Sensed load"))
        assert f"the {requirement['limit_g']:g} g limit as a dashed line" in load_alt
    # Events: one row per event of the run.
    assert len(summary["events"]) >= 2


def test_run_report_in_english_units(cli, tmp_path):
    scenario = os.path.join(EXAMPLES, "freeflyer-3deg.toml")
    page = tmp_path / "freeflyer-english.html"
    cli("report", scenario, "-o", str(page), "--units", "english")
    dom = Dom()
    dom.feed(page.read_text())
    cells = dom.rows[("inputs", "vehicle.mass")]
    assert cells[2] == "lb"
    # 1.553 slug = 1.553 x 14.593902937 / 0.45359237 lb = 49.9667 lb.
    assert _equal_to_printed_digits(cells[1], 1.553 * 14.593902937206364 / 0.45359237)
    assert dom.rows[("results", "entry_altitude_m")][2] == "ft"
    # The entry at 350000 ft (the scenario's [entry] altitude).
    assert float(dom.rows[("results", "entry_altitude_m")][1]) == pytest.approx(350000, rel=1e-6)
    # The command is shell-quoted: Python's shlex (POSIX rules) reads back the words as typed.
    odd = tmp_path / "it's a scenario.toml"
    shutil.copy(scenario, odd)
    odd_page = tmp_path / "r p.html"
    cli("report", str(odd), "-o", str(odd_page), "--set", 'entry.flight_path_angle="-3 deg"')
    dom = Dom()
    dom.feed(odd_page.read_text())
    words = shlex.split(dom.ids["prov-command"].strip())
    assert words[1:] == ["report", str(odd), "-o", str(odd_page), "--set",
                         'entry.flight_path_angle="-3 deg"']
    p = cli("report", scenario, "-o", str(page), "--units", "metric", check=False)
    assert p.returncode == 2 and "--units \"metric\": expected si or english" in p.stderr


def test_montecarlo_report(cli, cli_json, tmp_path):
    scenario = os.path.join(EXAMPLES, "freeflyer-montecarlo.toml")
    page = tmp_path / "montecarlo.html"
    summary = cli_json("montecarlo", scenario, "--samples", "40", "--seed", "3", "--json",
                       "--report", str(page))
    dom = _render(page, tmp_path)
    _check_page(dom)
    for table in ("provenance", "inputs", "dispersions", "statistics", "footprint"):
        assert table in dom.tables, table
    assert dom.ids["prov-version"].strip() == cli("--version").stdout.strip()
    # The statistics and the ellipse are the summary's (the same run), to the printed digits.
    stats = summary["statistics"]["peak_load_g"]
    cells = dom.rows[("statistics", "peak_load_g")]
    for column, name in zip(cells[2:], ("mean", "standard_deviation", "min", "p01", "p50", "p99",
                                        "max")):
        assert _equal_to_printed_digits(column, stats[name]), (name, column, stats[name])
    fp = summary["footprint"]
    text = dom.ids["footprint"]
    assert number_in(text, fp["semi_major_m"] / 1e3) and number_in(text, fp["mean_latitude_deg"])
    assert any(img["alt"].startswith("Landing footprint") for img in dom.images)
    assert any(img["alt"].startswith("Histogram of the peak sensed load") for img in dom.images)


def number_in(text, value):
    return any(_equal_to_printed_digits(t, value) for t in _NUMBER.findall(text)
               if _significant_digits(t) >= 3 or math.isclose(float(t), value, rel_tol=1e-3))


def test_sweep_report(cli, cli_json, tmp_path):
    # Four entry angles of the ballistic capsule, against the same sweep's --json rows.
    scenario = os.path.join(EXAMPLES, "ballistic-capsule.toml")
    page = tmp_path / "sweep.html"
    rows = cli_json("sweep", scenario, "--vary", "entry.flight_path_angle=-3deg:-6deg:1deg",
                    "--set", "requirements.max_load=10g", "--json", "--report", str(page))["rows"]
    assert len(rows) == 4
    dom = _render(page, tmp_path)
    _check_page(dom)
    assert dom.ids["prov-version"].strip() == cli("--version").stdout.strip()
    for i, row in enumerate(rows):
        cells = dom.rows[("sweep", f"point-{i}")]
        assert float(cells[0]) == row["entry.flight_path_angle_deg"]
        assert cells[1] == row["outcome"]
        assert _equal_to_printed_digits(cells[2], row["entry_max_load_g"]), (cells, row)
        met = row["load_requirement"]["entry_ok"]
        assert cells[-1].startswith("met" if met else "not met")
        assert ("verdict-met" if met else "verdict-not-met") in dom.cell_classes[("sweep", f"point-{i}")][-1]
    load_alt = next(img["alt"] for img in dom.images if img["alt"].startswith("The peak entry load"))
    assert "the 10 g limit as a dashed line" in load_alt


def test_corridor_report(cli, cli_json, tmp_path):
    # The Freeflyer's 4 g corridor (docs/design-tools.md), against the same run's --json: the
    # corridor's words, its bounds and every scanned value to the digits the page prints.
    scenario = os.path.join(EXAMPLES, "freeflyer-3deg.toml")
    page = tmp_path / "corridor.html"
    c = cli_json("corridor", scenario, "--vary", "entry.flight_path_angle", "--max-load", "4g",
                 "--set", 'stop.altitude="10000 ft"', "--json", "--report", str(page))
    assert not c["empty"] and c["lower_reason"] == "max_load" and c["upper_reason"] == "skip_out"
    dom = _render(page, tmp_path)
    _check_page(dom)
    for table in ("provenance", "search", "inputs", "bounds", "scan"):
        assert table in dom.tables, table
    assert dom.ids["prov-version"].strip() == cli("--version").stdout.strip()
    words = dom.ids["corridor"]
    assert number_in(words, c["lower"]) and number_in(words, c["upper"]), words
    assert "the load limit" in words and "a skip-out" in words, words
    for side in ("lower", "upper"):
        b = c[f"{side}_bound"]
        inside, outside = dom.rows[("bounds", side)], dom.rows[("bounds", f"{side}-outside")]
        assert _equal_to_printed_digits(inside[1], b["inside"]["value"]), (inside, b)
        assert inside[3] == "inside" and outside[3] == f"outside: {b['outside']['verdict']}"
        assert _equal_to_printed_digits(inside[4], b["inside"]["judged_load_g"]), (inside, b)
    scan = sorted(c["scan"], key=lambda p: p["value"])
    assert len(scan) == c["scan_points"] == 41
    for i, p in enumerate(scan):
        cells = dom.rows[("scan", f"scan-{i}")]
        assert _equal_to_printed_digits(cells[0], p["value"]), (cells, p)
        assert cells[2] == ("inside" if p["verdict"] == "inside" else f"outside: {p['verdict']}")
        assert _equal_to_printed_digits(cells[3], p["judged_load_g"]), (cells, p)
    alts = [img["alt"] for img in dom.images]
    assert len(alts) == 3, alts
    assert any(a.startswith("The peak load (judged) [g]") and "the 4 g limit as a dashed line" in a
               for a in alts), alts


def test_corridor_report_at_the_end_of_the_range(cli_json, tmp_path):
    # The same 4 g corridor searched over 1 to -3 deg in 9 points: 1 and 0.5 deg cannot be built
    # (an entry from an orbit descends), 0 and -0.5 deg skip out, -1 to -3 deg are inside, so
    # the lower bound is the end of the range (no run outside it) and the upper is the skip-out.
    scenario = os.path.join(EXAMPLES, "freeflyer-3deg.toml")
    page = tmp_path / "corridor.html"
    c = cli_json("corridor", scenario, "--vary", "entry.flight_path_angle", "--max-load", "4g",
                 "--set", 'stop.altitude="10000 ft"', "--within=1deg:-3deg", "--points", "9",
                 "--json", "--report", str(page))
    assert c["lower"] == -3.0 and c["lower_reason"] == "within" and c["upper_reason"] == "skip_out"
    assert c["lower_bound"]["outside"] is None
    invalid = [p for p in c["scan"] if p["verdict"] == "invalid"]
    assert [p["value"] for p in invalid] == [1.0, 0.5]
    # Not flown: no peaks, null rather than 0.
    assert all(p[k] is None for p in invalid
               for k in ("max_load_g", "judged_load_g", "max_heat_flux_w_m2", "heat_load_j_m2"))
    dom = _render(page, tmp_path)
    _check_page(dom)
    assert "the end of the search range" in dom.ids["corridor"]
    assert dom.rows[("bounds", "lower-outside")][1:] == ["none: the end of the search range"]
    assert _equal_to_printed_digits(dom.rows[("bounds", "lower")][1], -3.0)
    scan = sorted(c["scan"], key=lambda p: p["value"])
    for i, p in enumerate(scan):
        cells = dom.rows[("scan", f"scan-{i}")]
        if p["verdict"] == "invalid":
            assert cells[2] == "outside: invalid" and cells[3] == p["message"], cells
    # The figures draw the 7 values that were flown: the lowest load is the 0 deg skip-out's.
    flown = [p for p in scan if p["verdict"] != "invalid"]
    alts = [img["alt"] for img in dom.images]
    assert len(alts) == 3, alts
    for a in alts:
        assert f"at the {len(flown)} scanned values" in a, a
        assert "5 inside the corridor in blue and 2 outside in red" in a, a
    low = min(p["judged_load_g"] for p in flown)
    load_alt = next(a for a in alts if a.startswith("The peak load (judged) [g]"))
    lowest = re.search(r"from (\S+) to", load_alt)
    assert lowest and _equal_to_printed_digits(lowest.group(1), low), load_alt


def test_corridor_report_of_an_empty_corridor(cli_json, tmp_path):
    # Under 3 g the Freeflyer's corridor is empty (docs/design-tools.md, item 6): the main
    # opening's 3.50 g breaks the limit at every value whose entry is within it. The page says
    # what holds the closest value back and by how much (its --json excess), and the phase line.
    scenario = os.path.join(EXAMPLES, "freeflyer-3deg.toml")
    page = tmp_path / "empty.html"
    c = cli_json("corridor", scenario, "--vary", "entry.flight_path_angle", "--max-load", "3g",
                 "--within=-1deg:-3deg", "--points", "3", "--json", "--report", str(page))
    assert c["empty"] and c["closest"]["verdict"] == "max_load" and c["phase_limit"]
    dom = _render(page, tmp_path)
    _check_page(dom)
    words = dom.ids["corridor"]
    assert "held back by the load limit" in words, words
    over = re.search(r"\(([+-][0-9.]+)% over it\)", words)
    assert over and abs(float(over.group(1)) - 100 * c["closest"]["excess"]) <= 0.05, words
    assert number_in(words, c["closest"]["value"]), words
    note = c["phase_limit"]["note"]
    assert dom.ids["phase-limit"].strip() == note[0].upper() + note[1:] + ".", dom.ids["phase-limit"]
    assert "bounds" not in dom.tables
    # From 1 to -0.5 deg nothing is captured: 1 and 0.5 deg cannot be built, 0 and -0.5 deg skip
    # out. No "over it": a skip-out's excess is the load's margin, not a limit's excess.
    page = tmp_path / "skips.html"
    c = cli_json("corridor", scenario, "--vary", "entry.flight_path_angle", "--within=1deg:-0.5deg",
                 "--points", "4", "--set", 'stop.altitude="10000 ft"', "--json", "--report", str(page))
    assert c["empty"] and c["closest"]["verdict"] == "skip_out" and c["closest"]["excess"] < 0
    dom = _render(page, tmp_path)
    _check_page(dom)
    words = dom.ids["corridor"]
    assert "None of them is captured: each skips out or cannot be built." in words, words
    # The deepest pass is named, the closest approach of the --json: -0.5 deg at 0.0101 g (the
    # JSON's own value, tests/cli/test_corridor.sh), the same number in the page's rule.
    from reentry_plot import number_text
    assert c["closest"]["value"] == -0.5, c["closest"]
    assert words.endswith(f"The deepest pass, nearest to capture, is at -0.5 deg: "
                          f"{number_text(c['closest']['entry_max_load_g'])} g at its entry's "
                          f"peak."), words
    assert "over it" not in words and "phase-limit" not in dom.ids


def test_number_text_rule():
    # The rule of docs/report.md, "Numbers": at most 6 significant digits, no -0, 0 below 1e-9 of
    # the scale, positional from 1e-4 to 10^6.
    from reentry_plot import number_text
    assert number_text(8.434567891) == "8.43457"
    assert number_text(120000.0) == "120000"
    assert number_text(1234567.8) == "1.23457e+06"
    assert number_text(999999.7) == "1e+06"  # rounds up to the next decade
    assert number_text(0.000123456789) == "0.000123457"
    assert number_text(1.5e-5) == "1.5e-05"
    assert number_text(-123.97) == "-123.97"
    assert number_text(-0.0) == "0" and number_text(-4e-7) == "-4e-07"
    assert number_text(-1e-10, 1.0) == "0" and number_text(-1e-8, 1.0) == "-1e-08"
    # The crossrange, 7.66493e-25 m, on the Earth's radius: 0; the floor is 6.4 mm.
    assert number_text(7.66493e-25, 6.4e6) == "0" and number_text(0.006, 6.4e6) == "0"
    assert number_text(0.007, 6.4e6) == "0.007"
    assert number_text(None) == "—" and number_text(float("nan")) == "—"
    assert number_text(123456) == "123456" and number_text(True) == "yes"
