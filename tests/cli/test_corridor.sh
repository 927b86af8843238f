#!/usr/bin/env bash
# `reentry corridor`: exit codes, --json fields, what binds each bound, an empty corridor.
# Usage: bash test_corridor.sh PATH_TO_reentry SOURCE_DIR
#
# References: issue 5, "The entry corridor" (the command line; the bounds in the key's unit with
# what binds each; an empty corridor says so and shows the closest approach; --json keys "key",
# "unit", "lower", "upper", "lower_reason", "upper_reason", "runs"); Moss 1991, Chapter 5: the
# Freeflyer at 3 deg stays under 4 g, at 10 deg it does not (examples/freeflyer-*.toml).
# Coarse settings (9-point scan, 0.05 deg, rtol 1e-6): the search, not the precision, is tested
# here; tests/validation/test_design_tools.cpp checks the bounds at 0.001 deg.
set -euo pipefail

reentry=$1
source_dir=$2
freeflyer=$source_dir/examples/freeflyer-3deg.toml
coarse=(--set integrator.relative_tolerance=1e-6 --points 9 --tolerance 0.05)
py=/usr/bin/python3

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

check() {
  "$py" -c 'import json, sys; j = json.load(open(sys.argv[1])); sys.exit(0 if eval(sys.argv[2]) else 1)' \
    "$1" "$2" || fail "$3: $2 is false; the JSON was: $(head -c 3000 "$1")"
}

expect_exit() {
  local code=$1 part=$2
  shift 2
  local got=0
  "$reentry" "$@" >"$work/out" 2>"$work/err" || got=$?
  [ "$got" = "$code" ] || fail "reentry $*: exit $got, expected $code; stderr: $(cat "$work/err")"
  grep -qF -- "$part" "$work/err" || fail "reentry $*: stderr lacks '$part': $(cat "$work/err")"
}

# Bad input: exit 2 with the value named.
expect_exit 2 "--within FROM:TO is required" corridor "$freeflyer" --vary vehicle.mass --max-load 4g
expect_exit 2 "expected a load factor in g" corridor "$freeflyer" --vary entry.flight_path_angle \
  --max-load "4 kg"
expect_exit 2 "a heat flux" corridor "$freeflyer" --vary entry.flight_path_angle --max-heat-flux "500 kW"
expect_exit 2 "not a numeric scenario key" corridor "$freeflyer" --vary entry.angle --max-load 4g
expect_exit 2 "two values FROM:TO" corridor "$freeflyer" --vary entry.flight_path_angle \
  --within=-1deg --max-load 4g
expect_exit 2 "must be greater than 0" corridor "$freeflyer" --vary entry.flight_path_angle \
  --max-load 4g --tolerance 0

# The Freeflyer at 4 g: shallow bound by skip-out, steep by the load; -3 deg inside, -10 outside.
"$reentry" corridor "$freeflyer" --vary entry.flight_path_angle --max-load 4g "${coarse[@]}" \
  --json >"$work/c.json"
check "$work/c.json" 'j["key"] == "entry.flight_path_angle" and j["unit"] == "deg"' "key and unit"
check "$work/c.json" 'j["empty"] is False and j["lower"] < -3 < j["upper"] and j["lower"] > -10' \
  "-3 deg inside, -10 deg outside"
check "$work/c.json" 'j["lower_reason"] == "max_load" and j["upper_reason"] == "skip_out"' "reasons"
check "$work/c.json" 'j["runs"] == len(j["scan"]) + j["lower_bound"]["bisections"] + j["upper_bound"]["bisections"]' \
  "runs counted"
check "$work/c.json" 'abs(j["lower_bound"]["outside"]["value"] - j["lower"]) <= 0.05 and j["lower_bound"]["outside"]["max_load_g"] > 4 >= j["lower_bound"]["inside"]["max_load_g"]' \
  "the lower bracket"
# The same with "4 g" and a heat-flux limit that does not bind, on one thread.
"$reentry" corridor "$freeflyer" --vary entry.flight_path_angle --max-load "4 g" "${coarse[@]}" \
  --max-heat-flux "1000 W/cm2" --threads 1 --json >"$work/c1.json"
"$py" -c 'import json, sys; a, b = (json.load(open(f)) for f in sys.argv[1:]); sys.exit(0 if (a["lower"], a["upper"]) == (b["lower"], b["upper"]) else 1)' \
  "$work/c.json" "$work/c1.json" || fail "1 and 2 threads, or a loose flux limit, moved the bounds"
# Heating limits that bind: the peak flux grows with steepness up to about -8 deg (3585 kW/m2 at
# -3.25 deg), the heat load with shallowness (902 MJ/m2 at -1.25 deg; examples in the sweep).
"$reentry" corridor "$freeflyer" --vary entry.flight_path_angle --max-load 4g "${coarse[@]}" \
  --max-heat-flux "3500 kW/m2" --max-heat-load "900 MJ/m2" --json >"$work/h.json"
check "$work/h.json" 'j["lower_reason"] == "max_heat_flux" and j["upper_reason"] == "max_heat_load"' \
  "heating limits bind"
check "$work/h.json" 'j["lower_bound"]["inside"]["max_heat_flux_w_m2"] <= 3.5e6 < j["lower_bound"]["outside"]["max_heat_flux_w_m2"]' \
  "the flux bracket"
"$reentry" corridor "$freeflyer" --vary entry.flight_path_angle --max-load 4g "${coarse[@]}" >"$work/text"
grep -q "lower .*max_load" "$work/text" && grep -q "upper .*skip_out" "$work/text" ||
  fail "human output: $(cat "$work/text")"

# An empty corridor: exit 0, bounds null, "empty": true, the closest approach shown.
"$reentry" corridor "$freeflyer" --vary entry.flight_path_angle --max-load 0.5g "${coarse[@]}" \
  --json >"$work/e.json"
check "$work/e.json" 'j["empty"] is True and j["lower"] is None and j["upper"] is None and j["lower_reason"] is None' \
  "empty corridor"
check "$work/e.json" 'j["closest"] is not None and j["closest"]["verdict"] == "max_load"' "closest approach"
"$reentry" corridor "$freeflyer" --vary entry.flight_path_angle --max-load 0.5g "${coarse[@]}" >"$work/text"
grep -q "EMPTY" "$work/text" && grep -q "closest approach" "$work/text" || fail "empty: $(cat "$work/text")"
# The excess is shown over a limit (0.5 g: the closest value's load over it), not for a skip-out,
# whose excess is the load's margin below the limit (1 to -0.5 deg: none is captured).
grep -Eq "closest approach: .* \(max_load, excess \+[0-9.]+%\)" "$work/text" ||
  fail "empty, the excess over the load limit: $(cat "$work/text")"
"$reentry" corridor "$freeflyer" --vary entry.flight_path_angle --within=1deg:-0.5deg --points 4 \
  --set 'stop.altitude="10000 ft"' >"$work/skips"
# Among skip-outs the closest approach is the deepest pass, the largest entry load: -0.5 deg
# (0.0101 g; 0 deg's pass peaks at 0.0008 g, and 1 and 0.5 deg cannot be built from an orbit).
grep -q "closest approach: -0.5 deg (skip_out): 0.010 g (entry)" "$work/skips" &&
  ! grep -q "excess" "$work/skips" || fail "empty, every value a skip-out: $(cat "$work/skips")"
"$reentry" corridor "$freeflyer" --vary entry.flight_path_angle --within=1deg:-0.5deg --points 4 \
  --set 'stop.altitude="10000 ft"' --json >"$work/skips.json"
check "$work/skips.json" 'j["closest"]["value"] == -0.5 and j["closest"]["entry_max_load_g"] == max(
  p["entry_max_load_g"] for p in j["scan"] if p["verdict"] == "skip_out")' \
  "the closest skip-out is the deepest pass"

# Limits by phase (issue 15). The Freeflyer's entry peaks are 2.2-2.9 g over its corridor (2.868 g
# at -3 deg: the engine's thesis-case value, tests/validation/test_trajectory_thesis_cases.cpp),
# but its main parachute opens at 3.50 g whatever the entry angle (3.496 g: the README's demo,
# tests/validation/test_flown_entries.cpp). Under 3 g, judged on the entry alone, -3 deg is inside
# and the corridor is non-empty (steep end bound by the load, shallow end by the skip-out); judged
# on every phase (the default, the thesis's "during the reentry or impact") it is empty, and one
# line says the main's opening breaks it at each value and does not depend on the angle.
"$reentry" corridor "$freeflyer" --vary entry.flight_path_angle --max-load 3g --phase entry \
  "${coarse[@]}" --json >"$work/p_entry.json"
check "$work/p_entry.json" 'j["empty"] is False and j["lower"] < -3 < j["upper"] and j["phase"] == "entry"' \
  "--phase entry: -3 deg inside"
check "$work/p_entry.json" 'j["lower_reason"] == "max_load" and j["upper_reason"] == "skip_out" and j["phase_limit"] is None' \
  "--phase entry: the reasons"
check "$work/p_entry.json" 'j["lower_bound"]["inside"]["load_phase"] == "entry" and j["lower_bound"]["inside"]["judged_load_g"] <= 3 < j["lower_bound"]["outside"]["judged_load_g"]' \
  "--phase entry: the entry's load is judged"
check "$work/p_entry.json" 'abs(j["lower_bound"]["inside"]["max_load_g"] - 3.496) < 0.001' \
  "--phase entry: the flight's peak is still the opening's"
# (17 points, so that two values' entries are within 3 g, -1.72 and -2.94 deg: "the same at each"
# needs more than one; with one the note does not say it.)
"$reentry" corridor "$freeflyer" --vary entry.flight_path_angle --max-load 3g --phase all \
  --set integrator.relative_tolerance=1e-6 --points 17 --tolerance 0.05 --json >"$work/p_all.json"
check "$work/p_all.json" 'j["empty"] is True and j["phase"] == "all" and j["phase_limit"] is not None' \
  "--phase all: empty, explained"
check "$work/p_all.json" 'j["phase_limit"]["phase"] == "main opening" and j["phase_limit"]["independent"] and abs(j["phase_limit"]["max_load_g"] - 3.496) < 0.001' \
  "--phase all: the main's opening, the same at each value"
check "$work/p_all.json" '"main opening (3.50 g)" in j["phase_limit"]["note"] and "(2 of 17): the same at each, it does not depend on entry.flight_path_angle" in j["phase_limit"]["note"]' \
  "--phase all: the note"
"$reentry" corridor "$freeflyer" --vary entry.flight_path_angle --max-load 3g --phase all \
  "${coarse[@]}" --json >"$work/p_one.json"
check "$work/p_one.json" '"(1 of 9); --phase entry" in j["phase_limit"]["note"] and "the same at each" not in j["phase_limit"]["note"]' \
  "--phase all: one value within, no claim it is the same at each"
"$reentry" corridor "$freeflyer" --vary entry.flight_path_angle --max-load 3g "${coarse[@]}" >"$work/p_text"
[ "$(grep -c "the main opening (3.50 g) breaks the 3 g load limit at every value scanned" "$work/p_text")" = 1 ] ||
  fail "the one-line explanation: $(cat "$work/p_text")"
expect_exit 2 "--phase during: must be entry" corridor "$freeflyer" --vary entry.flight_path_angle \
  --max-load 3g --phase during
# Without --max-load the scenario's [requirements] max_load (4 g) is the limit: the same corridor.
"$reentry" corridor "$freeflyer" --vary entry.flight_path_angle "${coarse[@]}" --json >"$work/req.json"
check "$work/req.json" 'j["limits"]["max_load_g"] == 4 and j["max_load_from"] == "requirements.max_load"' \
  "the scenario's limit"
"$py" -c 'import json, sys; a, b = (json.load(open(f)) for f in sys.argv[1:]); sys.exit(0 if (a["lower"], a["upper"]) == (b["lower"], b["upper"]) else 1)' \
  "$work/c.json" "$work/req.json" || fail "[requirements] max_load = 4 g is not --max-load 4g"
check "$work/c.json" 'j["max_load_from"] == "--max-load"' "the option's limit"

echo "test_corridor: all checks passed"
