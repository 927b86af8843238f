"""`reentry montecarlo --site` (docs/montecarlo.md, "The summary"): the summary's miss statistics
and its 3-sigma ellipse about the site, recomputed here from the run's own CSV.

References (independent computations, not the program's): the miss's mean, median, 99th
percentile and maximum by numpy (numpy.mean; numpy.percentile's default "linear" method is
Hyndman and Fan's definition 7, the program's); the ellipse by reentry_plot.footprint (the
figures' covariance ellipse of the CSV's landing points) and numpy.cov, the site projected
here as the footprint projects the landings (east = R cos(lat0) dlon, north = R dlat on the
sphere of WGS 84's equatorial radius, 6378137 m, NIMA TR8350.2), and its Mahalanobis distance
by numpy.linalg.solve.
"""

import csv
import json
import math
import os

import numpy as np
import pytest
import reentry_plot

from conftest import EXAMPLES

TARGETED = os.path.join(EXAMPLES, "capsule-targeted.toml")
SITE = (47.4, 69.6)  # the example's named site (its header)


@pytest.fixture(scope="module")
def run(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("site") / "mc.csv"
    p = cli("montecarlo", TARGETED, "--samples", "60", "--seed", "5", "--site",
            f"{SITE[0]},{SITE[1]}", "--out", str(out), "--json")
    rows = list(csv.DictReader(open(out)))
    return json.loads(p.stdout), rows, str(out)


def test_the_columns_of_the_burn_dispersions_and_the_miss(run):
    summary, rows, _ = run
    header = list(rows[0])
    for column in ("burn.time_s", "burn.delta_v_m_s", "burn.pitch_deg", "burn.yaw_deg"):
        assert column in header, header
    assert header[-1] == "site_miss_m", header
    assert summary["dispersions"][:4] == ["burn.time", "burn.delta_v", "burn.pitch", "burn.yaw"]


def test_miss_statistics_are_those_of_the_csv(run):
    summary, rows, _ = run
    landed = [r for r in rows if r["outcome"] in ("ground", "stop_altitude")]
    assert summary["site"]["samples_landed"] == len(landed)
    assert summary["site"]["samples_excluded"] == len(rows) - len(landed)
    assert all(r["site_miss_m"] == "" for r in rows if r not in landed)
    miss = np.array([float(r["site_miss_m"]) for r in landed])
    s = summary["site_miss_m"]
    assert s["mean"] == pytest.approx(float(np.mean(miss)), rel=1e-9)
    assert s["median"] == pytest.approx(float(np.percentile(miss, 50)), rel=1e-9)
    assert s["p99"] == pytest.approx(float(np.percentile(miss, 99)), rel=1e-9)
    assert s["max"] == float(np.max(miss)) and s["min"] == float(np.min(miss))
    assert s["standard_deviation"] == pytest.approx(float(np.std(miss, ddof=1)), rel=1e-9)
    assert 0 <= s["min"] <= s["median"] <= s["p99"] <= s["max"]


def test_miss_is_the_distance_of_each_landing_from_the_site(run):
    # The program's distance is on the sphere through the site (its geocentric radius on the WGS
    # 84 ellipsoid); the haversine on the mean sphere (6371 km) differs from it by the ratio of
    # the radii (0.1 % at 47 deg) and from the ellipsoid's geodesic by at most 0.4 %: 1 %.
    _, rows, _ = run
    lat0, lon0 = map(math.radians, SITE)
    for r in rows:
        if r["site_miss_m"] == "":
            continue
        lat, lon = math.radians(float(r["end_latitude_deg"])), math.radians(
            float(r["end_longitude_deg"]))
        h = math.sin((lat - lat0) / 2) ** 2 + math.cos(lat) * math.cos(lat0) * math.sin(
            (lon - lon0) / 2) ** 2
        d = 2 * 6371e3 * math.asin(math.sqrt(h))
        assert float(r["site_miss_m"]) == pytest.approx(d, rel=0.01, abs=1.0)


def test_ellipse_about_the_site_is_the_footprint_seen_from_it(run):
    summary, _, path = run
    east, north, e = reentry_plot.footprint(path)
    got = summary["site_ellipse"]
    # The same ellipse as the footprint's (its axes do not depend on the point seen from).
    assert got["semi_major_m"] == pytest.approx(e["semi_major"] * 1e3, rel=1e-9)
    assert got["semi_minor_m"] == pytest.approx(e["semi_minor"] * 1e3, rel=1e-9)
    assert got["major_axis_angle_deg"] == pytest.approx(e["angle_deg"], abs=1e-9)
    assert got["k"] == 3 and got["points"] == summary["site"]["samples_landed"]
    # The site in the footprint's projection about the landings' mean.
    r = reentry_plot.FOOTPRINT_RADIUS_M
    lat0, lon0 = math.radians(e["mean_latitude_deg"]), math.radians(e["mean_longitude_deg"])
    dlon = (math.radians(SITE[1]) - lon0 + math.pi) % (2 * math.pi) - math.pi
    site_east = r * math.cos(lat0) * dlon
    site_north = r * (math.radians(SITE[0]) - lat0)
    assert got["centre_east_m"] == pytest.approx(-site_east, rel=1e-9, abs=1e-6)
    assert got["centre_north_m"] == pytest.approx(-site_north, rel=1e-9, abs=1e-6)
    # The centre's distance on the great circle (the haversine formula on the same sphere).
    lat1 = math.radians(SITE[0])
    h = math.sin((lat1 - lat0) / 2) ** 2 + math.cos(lat0) * math.cos(lat1) * math.sin(dlon / 2) ** 2
    assert got["centre_distance_m"] == pytest.approx(2 * r * math.asin(math.sqrt(h)), rel=1e-9)
    # The site's Mahalanobis distance by numpy's covariance of the landings (east, north in m).
    c = np.cov(east * 1e3, north * 1e3, ddof=1)
    d = np.array([site_east, site_north])
    sigma = math.sqrt(float(d @ np.linalg.solve(c, d)))
    assert got["site_sigma"] == pytest.approx(sigma, rel=1e-6)
    assert got["site_inside"] == (sigma <= 3.0)


def test_text_summary_says_the_site(cli):
    p = cli("montecarlo", TARGETED, "--samples", "4", "--seed", "5", "--threads", "1", "--site",
            f"{SITE[0]},{SITE[1]}")
    assert "  site               latitude 47.4000 deg, longitude 69.6000 deg: " in p.stdout
    assert "  site miss [m]      mean " in p.stdout
    assert "  about the site     3-sigma ellipse centre " in p.stdout
