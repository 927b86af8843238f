#!/usr/bin/env bash
# `reentry orbit` and the [orbit] keys of a placed orbit (docs/orbit.md): the JSON contract, the
# table's units, a TLE inline and from a file giving the same states, and the errors (exit 2,
# naming the file, line, key or option, the value and what was expected). The numbers themselves
# are checked against python3-sgp4, python3-erfa and Kepler's equation in
# tests/python/test_orbit_command.py.
set -euo pipefail
reentry="$1"
source_dir="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
py=/usr/bin/python3
iss="$source_dir/examples/iss-orbit.toml"
line1="1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927"
line2="2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537"

# The JSON: exactly the issue's fields, one row a time, in the order asked.
"$reentry" orbit "$iss" --at "0 s,90 min,2008-09-20T14:00:00Z" --json > "$work/o.json"
"$py" - "$work/o.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert list(j) == ["rows"], list(j)
fields = {"time_s", "time_utc", "position_m", "velocity_m_s", "latitude_deg", "longitude_deg",
          "altitude_m", "semi_major_axis_m", "eccentricity", "inclination_deg", "raan_deg",
          "argument_of_perigee_deg", "true_anomaly_deg"}
rows = j["rows"]
assert len(rows) == 3
for row in rows:
    assert set(row) == fields, set(row) ^ fields
    assert len(row["position_m"]) == 3 and len(row["velocity_m_s"]) == 3
assert rows[0]["time_s"] == 0 and rows[0]["time_utc"] == "2008-09-20T12:25:40.104Z"
assert rows[1]["time_s"] == 5400
# 14:00:00 is 5659.896 s after the epoch 12:25:40.104 (to the TLE's 8 decimals of a day).
assert abs(rows[2]["time_s"] - 5659.896) < 1e-3, rows[2]["time_s"]
assert rows[2]["time_utc"] == "2008-09-20T14:00:00.000Z"
# The TLE's inclination 51.6416 deg (osculating elements differ from SGP4's mean ones by a few
# hundredths of a degree).
assert abs(rows[0]["inclination_deg"] - 51.64) < 0.1
PY

# The table: a heading, units on every column, one line a time.
"$reentry" orbit "$iss" --at "0 s,45 min" --frame itrf > "$work/o.txt"
grep -q "SGP4 (WGS 72), Earth-fixed (PEF, itrf) frame; epoch 2008-09-20T12:25:40.104Z" "$work/o.txt"
grep -q "time \[s\].*x \[km\].*vx \[km/s\].*lat \[deg\].*alt \[km\].*a \[km\]" "$work/o.txt"
[ "$(grep -c "2008-09-20T" "$work/o.txt")" -eq 3 ]  # the heading's epoch and two rows

# A TLE file (with a title line) gives the same states as the TLE inline.
printf 'ISS (ZARYA)\n%s\n%s\n\n' "$line1" "$line2" > "$work/iss.tle"
printf '[orbit]\ntle_file = "iss.tle"\n' > "$work/file.toml"
"$reentry" orbit "$work/file.toml" --at "0 s,90 min,2008-09-20T14:00:00Z" --json > "$work/f.json"
cmp "$work/o.json" "$work/f.json"

# A TLE that decays (the ISS's with B* = 0.5 per Earth radius; python3-sgp4 gives error 6 at
# 600 min and states at 0 and 60 min): the rows before the failure, then the reason, exit 1.
decaying="1 25544U 98067A   08264.51782528 -.00002182  00000-0  50000-0 0  2923"
printf '[orbit]\ntle = ["%s", "%s"]\n' "$decaying" "$line2" > "$work/decay.toml"
set +e
"$reentry" orbit "$work/decay.toml" --at "0 s,60 min,600 min,700 min" --json > "$work/d.json" \
  2> "$work/err.txt"
status=$?
set -e
[ "$status" -eq 1 ] || { echo "a decayed TLE: exit $status"; exit 1; }
# The message names the scenario and its [orbit], then SGP4's reason.
grep -q "decay.toml: \[orbit\]: SGP4 gives no state 36000 s after the epoch: .*decayed.*(code 6)" \
  "$work/err.txt" || { echo "a decayed TLE: $(cat "$work/err.txt")"; exit 1; }
"$py" -c "import json; j = json.load(open('$work/d.json')); assert [r['time_s'] for r in j['rows']] == [0, 3600], j"

# `run` refuses a placed orbit without its [burn], naming the key and the way out.
set +e
"$reentry" run "$iss" > /dev/null 2> "$work/err.txt"
status=$?
set -e
[ "$status" -eq 2 ] || { echo "run of a TLE orbit: exit $status"; exit 1; }
grep -q "iss-orbit.toml:.*\[orbit\] tle.*starts at the burn that leaves it: add a \[burn\]" \
  "$work/err.txt" || { cat "$work/err.txt"; exit 1; }

expect_error() {
  local pattern="$1"; shift
  set +e
  "$reentry" "$@" > /dev/null 2> "$work/err.txt"
  local status=$?
  set -e
  [ "$status" -eq 2 ] || { echo "expected exit 2 from $*, got $status"; cat "$work/err.txt"; exit 1; }
  grep -q -- "$pattern" "$work/err.txt" || { echo "no '$pattern' in: $(cat "$work/err.txt")"; exit 1; }
}
scenario() {  # scenario NAME LINES...: a scenario of the lines under [orbit]
  local name="$1"; shift
  printf '[orbit]\n' > "$work/$name.toml"
  printf '%s\n' "$@" >> "$work/$name.toml"
  echo "$work/$name.toml"
}
elements=('semi_major_axis = "7000 km"' 'eccentricity = 0.01' 'inclination = "30 deg"'
          'raan = "40 deg"' 'epoch = 2024-01-01T00:00:00Z')

# The options.
expect_error '--at "ninety": "ninety" is not a number' orbit "$iss" --at ninety
expect_error 'is a length; expected a time' orbit "$iss" --at "90 km"
expect_error '--at "0 s,": an empty time' orbit "$iss" --at "0 s,"
expect_error '--frame: eci not in {teme,gcrf,itrf}' orbit "$iss" --at "0 s" --frame eci
expect_error '--at "1900-01-01T00:00:00Z": the time must fall within the years 1960' \
  orbit "$iss" --at 1900-01-01T00:00:00Z
expect_error "has only apogee and perigee" orbit "$source_dir/examples/freeflyer-3deg.toml" \
  --at "0 s"

# One way of giving the orbit's position, size and time; each error names file, line and key.
f=$(scenario both "${elements[@]}" 'true_anomaly = "10 deg"' 'argument_of_latitude = "20 deg"')
expect_error 'both.toml:8: \[orbit\] argument_of_latitude = "20 deg": give true_anomaly or argument_of_latitude, not both' \
  orbit "$f" --at "0 s"
f=$(scenario none "${elements[@]}")
expect_error 'none.toml:1: \[orbit\]: true_anomaly is required' orbit "$f" --at "0 s"
f=$(scenario tle_and_elements "tle = [\"$line1\", \"$line2\"]" 'inclination = "30 deg"')
expect_error 'tle_and_elements.toml:3: \[orbit\] inclination = "30 deg": the orbit is given by its TLE (tle)' \
  orbit "$f" --at "0 s"
f=$(scenario tle_frame "tle = [\"$line1\", \"$line2\"]" 'frame = "gcrf"')
expect_error 'frame is for elements' orbit "$f" --at "0 s"
f=$(scenario apsides_and_axis 'apogee = "400 km"' "${elements[@]}" 'true_anomaly = "0 deg"')
expect_error '\[orbit\] apogee = "400 km": give the orbit.s size and shape by apogee and perigee, or by semi_major_axis and eccentricity, not both' \
  orbit "$f" --at "0 s"
f=$(scenario no_epoch 'semi_major_axis = "7000 km"' 'eccentricity = 0.01' \
  'inclination = "30 deg"' 'raan = "40 deg"' 'true_anomaly = "0 deg"')
expect_error '\[orbit\]: epoch is required' orbit "$f" --at "0 s"
f=$(scenario inclination "${elements[@]/30 deg/190 deg}" 'true_anomaly = "0 deg"')
expect_error '\[orbit\] inclination = "190 deg": inclination must be at most 180 deg' \
  orbit "$f" --at "0 s"
f=$(scenario eccentricity "${elements[@]/0.01/1.2}" 'true_anomaly = "0 deg"')
expect_error '\[orbit\] eccentricity = 1.2: eccentricity must be below 1 (a closed orbit)' \
  orbit "$f" --at "0 s"
f=$(scenario low "${elements[@]/7000 km/6400 km}" 'true_anomaly = "0 deg"')
expect_error 'must be above the planet.s radius (6378137 m)' orbit "$f" --at "0 s"
f=$(scenario dut1 "${elements[@]}" 'true_anomaly = "0 deg"' 'ut1_minus_utc = "2 s"')
expect_error '\[orbit\] ut1_minus_utc = "2 s": ut1_minus_utc must be within \[-1, 1\] s' \
  orbit "$f" --at "0 s"
f=$(scenario badtime "${elements[@]/2024-01-01T00:00:00Z/\"yesterday\"}" 'true_anomaly = "0 deg"')
expect_error '\[orbit\] epoch = "yesterday": expected the UTC time of the elements' \
  orbit "$f" --at "0 s"
f=$(scenario checksum "tle = [\"$line1\", \"${line2%7}8\"]")
expect_error '\[orbit\] tle: TLE line 2, column 69 (checksum)' orbit "$f" --at "0 s"
printf '%s\n' "$line1" > "$work/short.tle"
f=$(scenario short_file 'tle_file = "short.tle"')
expect_error "\[orbit\] tle_file = \"short.tle\": .*short.tle: expected one TLE" orbit "$f" --at "0 s"
f=$(scenario burn_error "tle = [\"$line1\", \"$line2\"]" 'burn_error = "1 m/s"')
expect_error 'burn_error is the error of the thesis.s apogee burn' orbit "$f" --at "0 s"
# --set reaches the keys, and a placed orbit's --set is checked as the file is.
expect_error '\-\-set orbit.true_anomaly=9000deg: true_anomaly must be within \[-360, 360\] deg' \
  orbit "$(scenario set "${elements[@]}" 'true_anomaly = "0 deg"')" --at "0 s" \
  --set 'orbit.true_anomaly=9000deg'
# docs/orbit.md's worked example is checked against the program by test_docs_examples.sh.
echo "orbit: ok"
