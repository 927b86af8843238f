"""`reentry plot`, `run --plot`, `compare` and `report` (figures by reentry_plot, matplotlib); the
report's contents in headless Chromium: test_report.py."""

import json
import os
import re

import pytest
import reentry_plot

from conftest import EXAMPLES, FREEFLYER

PNG = b"\x89PNG\r\n\x1a\n"


def _png_size(path):
    data = open(path, "rb").read(24)
    assert data[:8] == PNG, f"{path} is not a PNG"
    return int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")


@pytest.fixture(scope="module")
def run_csv(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("run") / "freeflyer.csv"
    cli("run", FREEFLYER, "--out", str(out))
    return out


def test_plot_a_trajectory_csv_to_png_and_svg(cli, run_csv, tmp_path):
    png = tmp_path / "sheet.png"
    cli("plot", str(run_csv), "-o", str(png))
    w, h = _png_size(png)
    assert w > 1000 and h > 600
    svg = tmp_path / "sheet.svg"
    cli("plot", str(run_csv), "-o", str(svg))
    text = svg.read_text()
    assert text.lstrip().startswith("<?xml") and "<svg" in text
    for title in ("Altitude vs speed", "Load vs time", "Load vs altitude",
                  "Flight-path angle vs altitude", "Heat flux vs time", "Ground track"):
        assert title in text, title  # matplotlib writes titles as text with svg.fonttype none?
    # The speed axis says its frame (docs/trajectory.md, "Frames in the outputs").
    assert "Earth-relative speed [km/s]" in text


def test_run_plot(cli, tmp_path):
    png = tmp_path / "run.png"
    p = cli("run", FREEFLYER, "--json", "--plot", str(png))
    json.loads(p.stdout)  # the JSON stays the only output
    _png_size(png)


def test_plot_a_legacy_load_dat(cli, tmp_path):
    load = tmp_path / "LOAD.DAT"
    cli("legacy", os.path.join(EXAMPLES, "legacy", "freeflyer-3deg"), "--out", str(load))
    png = tmp_path / "legacy.png"
    cli("plot", str(load), "-o", str(png))
    _png_size(png)
    svg = tmp_path / "legacy.svg"
    cli("plot", str(load), "-o", str(svg))
    text = svg.read_text()
    for title in ("Velocity vs altitude", "Flight-path angle vs altitude", "Load vs altitude"):
        assert title in text


def test_plot_errors(cli, tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("time_s,altitude_m\n0,abc\n")
    p = cli("plot", str(bad), "-o", str(tmp_path / "x.png"), check=False)
    assert p.returncode == 2 and "altitude_m = 'abc': expected a number" in p.stderr
    p = cli("plot", str(tmp_path / "missing.csv"), "-o", str(tmp_path / "x.png"), check=False)
    assert p.returncode == 2 and "cannot read" in p.stderr
    p = cli("plot", FREEFLYER.replace(".toml", ".csv"), "-o", str(tmp_path / "x.gif"), check=False)
    assert p.returncode == 2
    # A header without rows (a run's CSV cut after its first line, or inside it) was an
    # IndexError traceback from the ground track's panel; and a written inf was drawn.
    for name, text in (("header.csv", "time_s,altitude_m,longitude_deg,latitude_deg\n"),
                       ("cut.csv", "time_s,altitude_m,longitu")):
        table = tmp_path / name
        table.write_text(text)
        p = cli("plot", str(table), "-o", str(tmp_path / "x.png"), check=False)
        assert p.returncode == 2 and "Traceback" not in p.stderr, p.stderr
        assert f"{table}: a header and no rows; expected at least one row of values" in p.stderr
    inf = tmp_path / "inf.csv"
    inf.write_text("time_s,altitude_m\n0,120000\n1,inf\n")
    p = cli("plot", str(inf), "-o", str(tmp_path / "x.png"), check=False)
    assert p.returncode == 2 and f"{inf}:3: altitude_m = 'inf': expected a finite number" in p.stderr
    assert not (tmp_path / "x.png").exists()
    # compare reads tables the same way: the row is refused, not dropped.
    p = cli("compare", str(inf), str(inf), "--x", "time", "--y", "altitude", check=False)
    assert p.returncode == 2 and f"{inf}:3: altitude_m = 'inf': expected a finite number" in p.stderr


def test_compare_against_itself_and_a_shifted_copy(cli, run_csv, tmp_path):
    same = json.loads(cli("compare", str(run_csv), str(run_csv), "--x", "altitude", "--y",
                          "velocity", "--json").stdout)
    assert same["rms_difference"] == 0 and same["max_difference"] == 0 and same["points"] > 100
    # The reference in English units, 100 ft/s slower everywhere: RMS = max = 30.48 m/s.
    lines = run_csv.read_text().splitlines()
    header = lines[0].split(",")
    ia, iv = header.index("altitude_m"), header.index("velocity_m_s")
    rows = ["altitude_ft,velocity_ft_s"]
    for ln in lines[1:]:
        f = ln.split(",")
        rows.append(f"{float(f[ia]) / 0.3048!r},{float(f[iv]) / 0.3048 - 100!r}")
    ref = tmp_path / "flight.csv"
    ref.write_text("\n".join(rows) + "\n")
    png = tmp_path / "compare.png"
    res = json.loads(cli("compare", str(run_csv), str(ref), "--x", "altitude", "--y", "velocity",
                         "-o", str(png), "--json").stdout)
    assert res["x_unit"] == "m" and res["y_unit"] == "m_s"
    assert res["rms_difference"] == pytest.approx(30.48, abs=0.05)
    assert res["max_difference"] == pytest.approx(30.48, abs=0.5)
    _png_size(png)
    text = cli("compare", str(run_csv), str(ref)).stdout
    assert "RMS difference" in text and "max difference" in text


def test_compare_takes_the_same_load_definition(cli, tmp_path):
    # Issue 15: a run's sensed load against LOAD.DAT's thesis load differ by gravity (1 g in
    # vacuum) whatever the trajectories. The thesis's method run by `run` writes both, and is the
    # 1991 program: its load_thesis_g against the LOAD.DAT of examples/legacy/freeflyer-3deg
    # differs only by LOAD.DAT's rounding (F7.2: 0.005 g).
    legacy = tmp_path / "legacy"
    legacy.mkdir()
    for name in ("ORBT.DAT", "LTD.DAT"):
        (legacy / name).write_text(open(os.path.join(EXAMPLES, "legacy", "freeflyer-3deg",
                                                     name)).read())
    cli("legacy", str(legacy))
    run = tmp_path / "taylor.csv"
    # (To 10,000 ft, where ORBT.DAT ends it and above the parachutes the method does not fly.)
    cli("run", FREEFLYER, "--set", "integrator.method=taylor_density", "--set",
        "stop.altitude=10000ft", "--out", str(run))
    res = json.loads(cli("compare", str(run), str(legacy / "LOAD.DAT"), "--x", "altitude",
                         "--y", "load", "--json").stdout)
    assert res["run_columns"][1] == res["flight_columns"][1] == "load_thesis_g"
    assert any("compared load_thesis_g with load_thesis_g" in n for n in res["notes"])
    # Where the step-down method steps back up at its small skip near 167,000 ft (thesis Figure
    # 37's double hump), altitude is not a function of the flight: said, not hidden.
    assert any(n.startswith("warning: altitude_ft of") and "goes back" in n
               for n in res["notes"])
    # Above it (LOAD.DAT's rows down to 170,000 ft), one pass: the same numbers to LOAD.DAT's F7.2
    # rounding (0.005 g; RMS measured 0.0024 g) plus the linear interpolation of its 1000 ft rows
    # at the run's 500 ft midpoints (max measured 0.0066 g): within 0.01 g; the sensed load is
    # about 1 g away from both at the interface, where the air is too thin to load.
    top = tmp_path / "TOP.DAT"
    top.write_text("\n".join((legacy / "LOAD.DAT").read_text().splitlines()[:178]) + "\n")
    res = json.loads(cli("compare", str(run), str(top), "--x", "altitude", "--y", "load",
                         "--json").stdout)
    assert res["rms_difference"] < 0.005 and res["max_difference"] < 0.01
    assert res["points"] > 300
    assert not any(n.startswith("warning") and str(top) in n for n in res["notes"])
    # A run without the thesis's load: compared, with a warning naming both definitions.
    sensed = tmp_path / "sensed.csv"
    rows = run.read_text().splitlines()
    header = rows[0].split(",")
    ia, il = header.index("altitude_m"), header.index("load_g")
    sensed.write_text("altitude_m,load_g\n" + "\n".join(
        ",".join((ln.split(",")[ia], ln.split(",")[il])) for ln in rows[1:]) + "\n")
    res = json.loads(cli("compare", str(sensed), str(legacy / "LOAD.DAT"), "--x", "altitude",
                         "--y", "load", "--json").stdout)
    assert any(n.startswith("warning: the sensed load (load_g) compared with the thesis's load")
               for n in res["notes"])
    assert "warning: the sensed load" in cli("compare", str(sensed), str(legacy / "LOAD.DAT"),
                                             "--y", "load").stdout


def test_compare_splits_a_skip_into_monotone_pieces(cli, tmp_path):
    # examples/skip-entry.toml leaves the atmosphere and enters again: its altitude falls, rises
    # and falls. Against itself, piece with piece, the difference is exactly 0 (interpolating on
    # the whole curve sorted by altitude would mix the passes); against a reference that passes
    # each altitude once the pairing is refused.
    skip = tmp_path / "skip.csv"
    cli("run", os.path.join(EXAMPLES, "skip-entry.toml"), "--out", str(skip))
    table = reentry_plot.read_table(str(skip))
    pieces = reentry_plot.monotone_pieces(table.columns["altitude_m"])
    assert len(pieces) >= 3
    res = json.loads(cli("compare", str(skip), str(skip), "--x", "altitude", "--y", "velocity",
                         "--json").stdout)
    assert res["pieces"] == len(pieces) and res["max_difference"] == 0.0
    assert any("not monotone" in n for n in res["notes"])
    plain = tmp_path / "plain.csv"
    cli("run", FREEFLYER, "--out", str(plain))
    p = cli("compare", str(skip), str(plain), "--x", "altitude", "--y", "velocity", check=False)
    assert p.returncode == 2 and "monotone piece" in p.stderr and "--x time" in p.stderr
    # Against time both pass once: compared as before.
    assert json.loads(cli("compare", str(skip), str(plain), "--x", "time", "--y", "velocity",
                          "--json").stdout)["pieces"] == 1


def test_report_is_one_self_contained_page(cli, tmp_path):
    # The page's contents, rendered in Chromium: test_report.py.
    page = tmp_path / "report.html"
    cli("report", FREEFLYER, "-o", str(page))
    html = page.read_text()
    # Altitude-speed, load, heat flux, Mach and dynamic pressure, ground track, flight-path angle.
    assert html.count("<img ") == 6
    assert html.count('src="data:image/png;base64,') == 6
    # Offline: nothing is fetched from anywhere.
    assert not re.search(r'(src|href)="(https?:)?//', html)
    assert 'data-key="entry_max_load_g"' in html and "load_peak" in html


def test_a_quantity_not_computed_has_no_column_and_no_figure(cli, tmp_path):
    # The ballistic capsule without its nose radius: no heating is computed (docs/trajectory.md,
    # "Not computed"), so the heat columns are empty, and neither Python nor the sheet shows them.
    import reentry
    bare = tmp_path / "bare.toml"
    text = open(os.path.join(EXAMPLES, "ballistic-capsule.toml")).read()
    bare.write_text("\n".join(ln for ln in text.splitlines() if not ln.startswith("nose_radius")))
    r = reentry.run(str(bare))
    assert r.summary["max_heat_flux_w_m2"] is None and r.summary["heat_load_j_m2"] is None
    assert "heat_flux_w_m2" not in r.columns and "heat_load_j_m2" not in r.columns
    assert "parachute_drag_area_m2" not in r.columns  # no parachutes
    # The same flight with the nose radius (heating does not act on it; the steps differ, the heat
    # load being a state in the error norm): the peak load within 1e-7, 100 times the default
    # relative tolerance of 1e-9 (measured: 2.4e-9).
    full = reentry.run(os.path.join(EXAMPLES, "ballistic-capsule.toml")).summary["max_load_g"]
    assert r.summary["max_load_g"] == pytest.approx(full, rel=1e-7)
    csv_path = tmp_path / "bare.csv"
    cli("run", str(bare), "--out", str(csv_path))
    svg = tmp_path / "bare.svg"
    cli("plot", str(csv_path), "-o", str(svg))
    text = svg.read_text()
    assert "Heat flux vs time" not in text and "Load vs time" in text
