#!/usr/bin/env bash
# --units si|english on every command that prints numbers for people (run, sweep, corridor,
# montecarlo and its --replay, target, orbit): each English value is the SI run's value divided by the unit's exact size, to the
# printed precision; the JSON is SI whatever --units says; --units bogus is refused.
# Usage: bash test_units.sh PATH_TO_reentry SOURCE_DIR
#
# References: the sizes of the units, NIST Special Publication 811 (2008), Appendix B.8:
# 1 ft = 0.3048 m, 1 nmi = 1852 m (exact), 1 lbf = 4.4482216152605 N (exact as lbm x g0),
# 1 BTU_IT = 1055.05585262 J (exact), so 1 BTU/ft2 = 1055.05585262 / 0.3048^2 J/m2 and
# 1 ft lbf = 0.3048 x 4.4482216152605 J; issue 15 (which units English output uses);
# docs/units.md, "Output units".
set -euo pipefail

reentry=$1
source_dir=$2
freeflyer=$source_dir/examples/freeflyer-3deg.toml
montecarlo=$source_dir/examples/freeflyer-montecarlo.toml
fast=(--set integrator.relative_tolerance=1e-6)
py=/usr/bin/python3

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# The unit sizes in SI, for every check below (the Python snippets read them from the
# environment, so the test states them once).
export FT=0.3048 NMI=1852 LBF=4.4482216152605 BTU=1055.05585262

# expect_exit CODE MESSAGE_PART ARGS...: runs reentry, checks the exit status and stderr.
expect_exit() {
  local code=$1 part=$2
  shift 2
  local got=0
  "$reentry" "$@" >"$work/out" 2>"$work/err" || got=$?
  [ "$got" = "$code" ] || fail "reentry $*: exit $got, expected $code; stderr: $(cat "$work/err")"
  grep -qF -- "$part" "$work/err" || fail "reentry $*: stderr lacks '$part': $(cat "$work/err")"
}

# Every command with --units refuses another value, naming it and what it accepts (exit 2).
expect_exit 2 "--units: bogus not in {si,english}" run "$freeflyer" --units bogus
expect_exit 2 "--units: bogus not in {si,english}" sweep "$freeflyer" \
  --vary entry.flight_path_angle=-2deg:-3deg:-1deg --units bogus
expect_exit 2 "--units: bogus not in {si,english}" corridor "$freeflyer" \
  --vary entry.flight_path_angle --max-load 4g --units bogus
expect_exit 2 "--units: bogus not in {si,english}" montecarlo "$montecarlo" --samples 2 \
  --units bogus
expect_exit 2 "--units: SI not in {si,english}" montecarlo "$montecarlo" --samples 2 --units SI

# compare_csv SI.csv ENGLISH.csv: the same columns but for their units, each English value the
# SI one divided by the unit's size, to the CSV's precision (ten significant digits in a run's
# CSV: 1e-9 relative; the shortest round-trip form in a sweep's and a Monte Carlo's: 1e-12).
# Prints the English columns it compared; fails if one has no SI twin.
compare_csv() {
  "$py" - "$1" "$2" "$3" <<'PY'
import csv, os, sys
ft, nmi, lbf, btu = (float(os.environ[k]) for k in ("FT", "NMI", "LBF", "BTU"))
si_of = {"_ft": ("_m", ft), "_nmi": ("_m", nmi), "_ft_s": ("_m_s", ft),
         "_slug_ft3": ("_kg_m3", lbf / ft / ft ** 3), "_lbf_ft2": ("_pa", lbf / ft ** 2),
         "_btu_ft2_s": ("_w_m2", btu / ft ** 2), "_btu_ft2": ("_j_m2", btu / ft ** 2),
         "_ft2": ("_m2", ft ** 2)}
si_rows, en_rows = (list(csv.DictReader(open(p))) for p in sys.argv[1:3])
tolerance = float(sys.argv[3])
assert len(si_rows) == len(en_rows) > 0, (len(si_rows), len(en_rows))
compared = []
for column in en_rows[0]:
    if column in si_rows[0]:
        assert [r[column] for r in si_rows] == [r[column] for r in en_rows], column
        continue
    suffix = max((s for s in si_of if column.endswith(s)), key=len, default=None)
    assert suffix, f"{column}: neither an SI column nor an English unit"
    si_column = column[: -len(suffix)] + si_of[suffix][0]
    size = si_of[suffix][1]
    assert si_column in si_rows[0], f"{column}: no {si_column} in the SI CSV"
    for s, e in zip(si_rows, en_rows):
        if s[si_column] == "":
            assert e[column] == "", (column, e[column])
            continue
        want = float(s[si_column]) / size
        got = float(e[column])
        assert abs(got - want) <= tolerance * abs(want) + 1e-300, (column, got, want)
    compared.append(column)
print(" ".join(compared))
PY
}

# --- run: the CSV, the summary and the figures' CSV ------------------------------------------
"$reentry" run "$freeflyer" --out "$work/run_si.csv" --json >"$work/run.json"
"$reentry" run "$freeflyer" --units english --out "$work/run_en.csv" >"$work/run_en.txt"
"$reentry" run "$freeflyer" --units english --json >"$work/run_en.json"
cmp -s "$work/run.json" "$work/run_en.json" || fail "run --units english --json is not the SI JSON"
compared=$(compare_csv "$work/run_si.csv" "$work/run_en.csv" 1e-9)
for column in altitude_ft velocity_ft_s downrange_nmi crossrange_nmi density_slug_ft3 \
  dynamic_pressure_lbf_ft2 heat_flux_btu_ft2_s heat_load_btu_ft2 parachute_drag_area_ft2; do
  [[ " $compared " == *" $column "* ]] || fail "run's English CSV lacks $column: $compared"
done
# The summary's English numbers: the JSON's SI values over the unit's size, to the digits
# printed (four significant digits: half a unit in the fourth, 5e-4 relative; the ranges to
# 0.001 nmi).
"$py" - "$work/run.json" "$work/run_en.txt" <<'PY'
import json, os, re, sys
ft, nmi, lbf, btu = (float(os.environ[k]) for k in ("FT", "NMI", "LBF", "BTU"))
j = json.load(open(sys.argv[1]))
text = open(sys.argv[2]).read()
def number(pattern):
    m = re.search(pattern, text)
    assert m, (pattern, text)
    return float(m.group(1))
def near(got, want, rel):
    assert abs(got - want) <= rel * abs(want), (got, want)
near(number(r"peak heat flux +(\S+) BTU/\(ft2 s\) at"), j["max_heat_flux_w_m2"] / (btu / ft**2), 5e-4)
near(number(r"heat load +(\S+) BTU/ft2\n"), j["heat_load_j_m2"] / (btu / ft**2), 5e-4)
near(number(r"impact energy (\S+) ft lbf"), j["touchdown_impact_energy_j"] / (ft * lbf), 5e-4)
got = number(r"downrange (\S+) nmi")
assert abs(got - j["downrange_m"] / nmi) <= 0.0005 + 1e-12, (got, j["downrange_m"] / nmi)
got = number(r"crossrange (\S+) nmi")
assert abs(got - j["crossrange_m"] / nmi) <= 0.0005 + 1e-12, (got, j["crossrange_m"] / nmi)
assert "W/m2" not in text and "J/m2" not in text and " J," not in text, text
PY

# --- sweep: the CSV, the table and the JSON --------------------------------------------------
vary=(--vary entry.flight_path_angle=-2deg:-4deg:-1deg)
"$reentry" sweep "$freeflyer" "${vary[@]}" "${fast[@]}" --out "$work/sweep_si.csv" >/dev/null
"$reentry" sweep "$freeflyer" "${vary[@]}" "${fast[@]}" --units english \
  --out "$work/sweep_en.csv" >/dev/null
compared=$(compare_csv "$work/sweep_si.csv" "$work/sweep_en.csv" 1e-12)
for column in delta_v_ft_s entry_velocity_ft_s max_load_altitude_ft max_heat_flux_btu_ft2_s \
  heat_load_btu_ft2 end_altitude_ft end_velocity_ft_s downrange_nmi crossrange_nmi; do
  [[ " $compared " == *" $column "* ]] || fail "sweep's English CSV lacks $column: $compared"
done
"$reentry" sweep "$freeflyer" "${vary[@]}" "${fast[@]}" --json >"$work/sweep.json"
"$reentry" sweep "$freeflyer" "${vary[@]}" "${fast[@]}" --units english --json >"$work/sweep_en.json"
cmp -s "$work/sweep.json" "$work/sweep_en.json" || fail "sweep --units english --json is not SI"
"$reentry" sweep "$freeflyer" "${vary[@]}" "${fast[@]}" --units english >"$work/sweep_en.txt"
# The table: altitudes in kft (2 decimals: 0.005 kft), heat flux in BTU/(ft2 s) and heat load in
# BTU/ft2 (4 significant digits: 5e-4 relative), speeds in ft/s (1 or 2 decimals).
"$py" - "$work/sweep.json" "$work/sweep_en.txt" <<'PY'
import json, os, sys
ft, nmi, lbf, btu = (float(os.environ[k]) for k in ("FT", "NMI", "LBF", "BTU"))
rows = json.load(open(sys.argv[1]))["rows"]
lines = open(sys.argv[2]).read().splitlines()
units = lines[1].split()
assert units == ["[deg]", "[ft/s]", "[g]", "[kft]", "[s]", "[g]", "[g]", "[BTU/(ft2", "s)]",
                 "[BTU/ft2]", "[kft]", "[ft/s]"], lines[1]
assert len(lines) == 2 + len(rows) == 5, lines
for line, j in zip(lines[2:], rows):
    cells = line.split()
    assert float(cells[0]) == j["entry.flight_path_angle_deg"], (cells, j)
    def near(got, want, abs_tol=0.0, rel=0.0):
        assert abs(float(got) - want) <= abs_tol + rel * abs(want) + 1e-12, (line, got, want)
    near(cells[1], j["delta_v_m_s"] / ft, abs_tol=0.005)
    near(cells[3], j["max_load_altitude_m"] / ft / 1e3, abs_tol=0.005)
    near(cells[7], j["max_heat_flux_w_m2"] / (btu / ft**2), rel=5e-4)
    near(cells[8], j["heat_load_j_m2"] / (btu / ft**2), rel=5e-4)
    near(cells[9], j["end_altitude_m"] / ft / 1e3, abs_tol=0.005)
    near(cells[10], j["end_velocity_m_s"] / ft, abs_tol=0.05)
PY

# --- corridor: the table's heat flux and heat load, the limits; the JSON ---------------------
coarse=("${fast[@]}" --points 5 --tolerance 0.1 --within=-1deg:-9deg)
limits=(--max-load 4g --max-heat-flux "3500 kW/m2" --max-heat-load "900 MJ/m2")
"$reentry" corridor "$freeflyer" --vary entry.flight_path_angle "${limits[@]}" "${coarse[@]}" \
  --json >"$work/corridor.json"
"$reentry" corridor "$freeflyer" --vary entry.flight_path_angle "${limits[@]}" "${coarse[@]}" \
  --units english --json >"$work/corridor_en.json"
cmp -s "$work/corridor.json" "$work/corridor_en.json" || fail "corridor --units english --json is not SI"
"$reentry" corridor "$freeflyer" --vary entry.flight_path_angle "${limits[@]}" "${coarse[@]}" \
  --units english >"$work/corridor_en.txt"
"$py" - "$work/corridor.json" "$work/corridor_en.txt" <<'PY'
import json, os, re, sys
ft, nmi, lbf, btu = (float(os.environ[k]) for k in ("FT", "NMI", "LBF", "BTU"))
q = btu / ft**2
j = json.load(open(sys.argv[1]))
text = open(sys.argv[2]).read()
# The limits as given, in BTU/(ft2 s) and BTU/ft2 ({:g}: six significant digits).
m = re.search(r"heat flux <= (\S+) BTU/\(ft2 s\), heat load <= (\S+) BTU/ft2", text)
assert m, text
assert abs(float(m.group(1)) - 3.5e6 / q) <= 5e-6 * 3.5e6 / q, (m.group(1), 3.5e6 / q)
assert abs(float(m.group(2)) - 9e8 / q) <= 5e-6 * 9e8 / q, (m.group(2), 9e8 / q)
assert "[BTU/(ft2 s)]" in text and "[BTU/ft2]" in text and "kW/m2" not in text, text
# Each bound's row: value, bound by, peak load, phase (one or two words), heat flux, heat load
# (4 significant digits: 5e-4 relative), outcome.
for name in ("lower", "upper"):
    row = re.search(rf"^  {name} +(\S+) .* (\S+) +(\S+) +\S+$", text, re.M)
    assert row, (name, text)
    inside = j[f"{name}_bound"]["inside"]
    assert abs(float(row.group(1)) - inside["value"]) <= 5e-7, (row.group(1), inside["value"])
    for got, want in ((row.group(2), inside["max_heat_flux_w_m2"] / q),
                      (row.group(3), inside["heat_load_j_m2"] / q)):
        assert abs(float(got) - want) <= 5e-4 * want, (name, got, want)
PY

# --- montecarlo: the CSV, the summary's statistics and footprint; the JSON -------------------
mc=(--samples 12 --seed 5 --threads 2)
"$reentry" montecarlo "$montecarlo" "${mc[@]}" --out "$work/mc_si.csv" --json >"$work/mc.json"
"$reentry" montecarlo "$montecarlo" "${mc[@]}" --units english --out "$work/mc_en.csv" \
  --json >"$work/mc_en.json"
cmp -s "$work/mc.json" "$work/mc_en.json" || fail "montecarlo --units english --json is not SI"
compared=$(compare_csv "$work/mc_si.csv" "$work/mc_en.csv" 1e-12)
for column in peak_load_altitude_ft entry_max_load_altitude_ft peak_heat_flux_btu_ft2_s \
  heat_load_btu_ft2 end_velocity_ft_s end_inertial_velocity_ft_s downrange_nmi; do
  [[ " $compared " == *" $column "* ]] || fail "the Monte Carlo's English CSV lacks $column: $compared"
done
"$reentry" montecarlo "$montecarlo" "${mc[@]}" --units english >"$work/mc_en.txt"
"$py" - "$work/mc.json" "$work/mc_en.txt" <<'PY'
import json, os, re, sys
ft, nmi, lbf, btu = (float(os.environ[k]) for k in ("FT", "NMI", "LBF", "BTU"))
j = json.load(open(sys.argv[1]))
text = open(sys.argv[2]).read()
sizes = {"heat_load_btu_ft2": ("heat_load_j_m2", btu / ft**2),
         "peak_heat_flux_btu_ft2_s": ("peak_heat_flux_w_m2", btu / ft**2),
         "end_velocity_ft_s": ("end_velocity_m_s", ft), "downrange_nmi": ("downrange_m", nmi)}
for name, (si, size) in sizes.items():
    m = re.search(rf"^  {name} +(.*)$", text, re.M)
    assert m, (name, text)
    got = [float(v) for v in m.group(1).split()]
    s = j["statistics"][si]
    want = [s[k] / size for k in ("mean", "standard_deviation", "min", "p01", "p50", "p99", "max")]
    # Six significant digits ({:.6g}): 5e-6 relative of the largest in the row.
    scale = max(abs(w) for w in want)
    assert all(abs(g - w) <= 5e-6 * scale for g, w in zip(got, want)), (name, got, want)
# The footprint's semi-axes to 0.1 nmi.
m = re.search(r"ellipse \(\S+ of a normal\): (\S+) x (\S+) nmi", text)
assert m, text
f = j["footprint"]
for got, want in ((m.group(1), f["semi_major_m"] / nmi), (m.group(2), f["semi_minor_m"] / nmi)):
    assert abs(float(got) - want) <= 0.05 + 1e-12, (got, want)
assert "_m_s " not in text and "_w_m2" not in text and "_j_m2" not in text, text
PY
# --replay: the sample's summary and trajectory CSV in the same units (run's, above).
"$reentry" montecarlo "$montecarlo" --seed 5 --replay 3 --out "$work/replay_si.csv" >/dev/null
"$reentry" montecarlo "$montecarlo" --seed 5 --replay 3 --units english \
  --out "$work/replay_en.csv" >"$work/replay_en.txt"
compared=$(compare_csv "$work/replay_si.csv" "$work/replay_en.csv" 1e-9)
[[ " $compared " == *" heat_flux_btu_ft2_s "* && " $compared " == *" altitude_ft "* ]] ||
  fail "the replay's English CSV: $compared"
grep -q "peak heat flux .* BTU/(ft2 s) at .* ft, t = " "$work/replay_en.txt" ||
  fail "the replay's summary is not in English units: $(cat "$work/replay_en.txt")"

# --- target: the distances printed; the JSON -------------------------------------------------
# docs/orbit.md's worked example (the site 400 km along the track from the scenario's own
# touchdown): the distances printed in ft (to 0.1 ft) instead of m.
soyuz=$source_dir/examples/iss-soyuz-ballistic.toml
site=51.78,130.46
"$reentry" target "$soyuz" --site "$site" --json >"$work/target.json"
"$reentry" target "$soyuz" --site "$site" --units english --json >"$work/target_en.json"
cmp -s "$work/target.json" "$work/target_en.json" || fail "target --units english --json is not SI"
"$reentry" target "$soyuz" --site "$site" --units english >"$work/target_en.txt"
"$py" - "$work/target.json" "$work/target_en.txt" <<'PY'
import json, os, re, sys
ft, nmi = float(os.environ["FT"]), float(os.environ["NMI"])
j = json.load(open(sys.argv[1]))
text = open(sys.argv[2]).read()
m = re.search(r"; (\S+) ft from the site, (\S+) ft across the track", text)
assert m, text
assert abs(float(m.group(1)) - j["miss_m"] / ft) <= 0.05 + 1e-9, (m.group(1), j["miss_m"] / ft)
assert abs(float(m.group(2)) - j["cross_track_m"] / ft) <= 0.05 + 1e-9, (m.group(2), j["cross_track_m"])
assert " m " not in text and " km" not in text, text
PY
expect_exit 2 "--units: bogus not in {si,english}" target "$soyuz" --site "$site" --units bogus

# --- orbit: the table's positions, altitudes and axes in nmi, velocities in ft/s -------------
iss=$source_dir/examples/iss-orbit.toml
"$reentry" orbit "$iss" --at "0 s,45 min" --json >"$work/orbit.json"
"$reentry" orbit "$iss" --at "0 s,45 min" --units english --json >"$work/orbit_en.json"
cmp -s "$work/orbit.json" "$work/orbit_en.json" || fail "orbit --units english --json is not SI"
"$reentry" orbit "$iss" --at "0 s,45 min" --units english >"$work/orbit_en.txt"
"$py" - "$work/orbit.json" "$work/orbit_en.txt" <<'PY'
import json, os, sys
ft, nmi = float(os.environ["FT"]), float(os.environ["NMI"])
rows = json.load(open(sys.argv[1]))["rows"]
lines = open(sys.argv[2]).read().splitlines()
assert "x [nmi]" in lines[1] and "vx [ft/s]" in lines[1] and "alt [nmi]" in lines[1], lines[1]
assert "km" not in "\n".join(lines[1:]), lines
for line, j in zip(lines[2:4], rows):
    c = line.split()  # time, UTC, x, y, z, vx, vy, vz, lat, lon, alt, a, ...
    for got, want in zip(c[2:5], j["position_m"]):
        assert abs(float(got) - want / nmi) <= 0.0005 + 1e-9, (got, want / nmi)
    for got, want in zip(c[5:8], j["velocity_m_s"]):
        assert abs(float(got) - want / ft) <= 0.0005 + 1e-9, (got, want / ft)
    assert abs(float(c[10]) - j["altitude_m"] / nmi) <= 0.0005 + 1e-9, (c[10], j["altitude_m"])
    assert abs(float(c[11]) - j["semi_major_axis_m"] / nmi) <= 0.0005 + 1e-9, (c[11], j)
PY

# --- a finite burn's thrust and propellant: lbf, lbm and lbm/s (1 lbm = 0.45359237 kg exactly,
# B.8); the JSON's propellant and duration over the unit's size, to the digits printed (3
# decimals; the thrust and the flow to 6 significant digits: 5e-6 relative). -----------------
soyuz=$source_dir/examples/iss-soyuz-ballistic.toml
finite=(--set "burn.thrust=2.95 kN" --set "burn.specific_impulse=302 s")
"$reentry" run "$soyuz" "${finite[@]}" --json >"$work/finite.json"
"$reentry" run "$soyuz" "${finite[@]}" --units english >"$work/finite_en.txt"
LBM=0.45359237 "$py" - "$work/finite.json" "$work/finite_en.txt" <<'PY'
import json, os, re, sys
lbf, lbm = float(os.environ["LBF"]), float(os.environ["LBM"])
j = json.load(open(sys.argv[1]))
text = open(sys.argv[2]).read()
m = re.search(r"finite burn +thrust (\S+) lbf, specific impulse 302 s: (\S+) s,", text)
assert m, text
assert abs(float(m.group(1)) - 2950.0 / lbf) <= 5e-6 * 2950.0 / lbf, m.group(1)
assert abs(float(m.group(2)) - j["burn_duration_s"]) <= 0.0005 + 1e-9, m.group(2)
m = re.search(r"propellant (\S+) lbm \((\S+) lbm at its start, (\S+) lbm after it, (\S+) lbm/s\)",
              text)
assert m, text
propellant = j["propellant_mass_kg"] / lbm
assert abs(float(m.group(1)) - propellant) <= 0.0005 + 1e-9, (m.group(1), propellant)
# The start is the mass after it plus the propellant; the flow the propellant over the duration.
assert abs(float(m.group(2)) - float(m.group(3)) - propellant) <= 0.0015, m.groups()
flow = propellant / j["burn_duration_s"]
assert abs(float(m.group(4)) - flow) <= 5e-6 * flow, (m.group(4), flow)
assert " kg" not in text and " N," not in text, text
PY

echo "test_units: OK"
