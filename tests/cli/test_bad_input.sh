#!/usr/bin/env bash
# Bad input, by class (docs/reliability.md): each case must exit 2 and print a message naming the
# file, the line (where the input has lines), the key or column, and what was expected.
# Usage: test_bad_input.sh REENTRY_BINARY SOURCE_DIR
set -uo pipefail
reentry="$1"
src="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
cases=0

# expect NAME "PATTERN..." -- COMMAND...: exit 2 and every extended-regex PATTERN in stderr.
expect() {
  local name="$1"
  shift
  local patterns=()
  while [ "$1" != "--" ]; do
    patterns+=("$1")
    shift
  done
  shift
  cases=$((cases + 1))
  "${run_as[@]}" "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  if [ "$rc" -ne 2 ]; then
    echo "FAIL $name: exit $rc, expected 2"
    sed 's/^/  stderr: /' "$tmp/err" | head -5
    failures=$((failures + 1))
    return
  fi
  for p in "${patterns[@]}"; do
    if ! grep -Eq -- "$p" "$tmp/err"; then
      echo "FAIL $name: stderr lacks /$p/"
      sed 's/^/  stderr: /' "$tmp/err" | head -5
      failures=$((failures + 1))
      return
    fi
  done
  echo "ok   $name: $(head -c 200 "$tmp/err" | tr -d '\n' | LC_ALL=C tr -c '[:print:]' '?')"
}

# as_nobody_if_root NAME DIR...: root reads a chmod 000 file and writes a chmod 555 folder anyway,
# so as root a permission case runs as the user nobody (setpriv, util-linux), DIRs opened to it:
# sets run_as, or (without setpriv, or where nobody cannot run the program) says the case NAME is
# skipped and returns 1.
skipped=0
run_as=()  # a prefix for the command expect runs
as_nobody_if_root() {
  local name="$1"
  shift
  [ "$(id -u)" -eq 0 ] || return 0
  if ! command -v setpriv >/dev/null; then
    echo "skip $name: running as root without setpriv"
    skipped=$((skipped + 1))
    return 1
  fi
  chmod 755 "$tmp" "$@"
  if ! setpriv --reuid=65534 --regid=65534 --clear-groups "$reentry" --help >/dev/null 2>&1; then
    echo "skip $name: running as root, and the user nobody cannot run $reentry"
    skipped=$((skipped + 1))
    return 1
  fi
  run_as=(setpriv --reuid=65534 --regid=65534 --clear-groups)
}

# expect_unreadable NAME FILE PATTERN... -- COMMAND...: FILE made unreadable (chmod 000) must be
# refused like any bad input.
expect_unreadable() {
  local name="$1" file="$2"
  shift 2
  as_nobody_if_root "$name" "$(dirname "$file")" || return 0
  chmod 000 "$file"
  expect "$name" "$@"
  chmod 644 "$file"
  run_as=()
}

# expect_unwritable NAME FOLDER PATTERN... -- COMMAND...: a report into FOLDER made read-only
# (chmod 555) is refused before the work.
expect_unwritable() {
  local name="$1" folder="$2"
  shift 2
  as_nobody_if_root "$name" "$folder" || return 0
  chmod 555 "$folder"
  expect "$name" "$@"
  chmod 755 "$folder"
  run_as=()
}

# --- reentry run SCENARIO.toml -------------------------------------------------------------
capsule="$src/examples/ballistic-capsule.toml"
edit() {  # edit NAME SED-SCRIPT: a copy of the capsule example
  sed -e "$2" "$capsule" >"$tmp/$1.toml"
  echo "$tmp/$1.toml"
}
run() { "$reentry" run "$@"; }
expect "run: missing file" "$tmp/none.toml" "not found" -- run "$tmp/none.toml"
mkdir "$tmp/dir.toml"
expect "run: unreadable (a directory)" "dir.toml" "directory" -- run "$tmp/dir.toml"
cp "$capsule" "$tmp/unreadable.toml"
expect_unreadable "run: unreadable (chmod 000)" "$tmp/unreadable.toml" "unreadable.toml" \
  "cannot open" "Permission denied" -- "$reentry" run "$tmp/unreadable.toml"
: >"$tmp/empty.toml"
expect "run: empty file" "empty.toml" "\[entry\]" "altitude is required" -- run "$tmp/empty.toml"
head -c 300 "$capsule" >"$tmp/truncated.toml"
expect "run: truncated file" "truncated.toml" "is required" -- run "$tmp/truncated.toml"
printf '[entry]\naltitude = "120 k' >"$tmp/truncated2.toml"
expect "run: truncated mid-value" "truncated2.toml:[0-9]+" -- run "$tmp/truncated2.toml"
printf '\x00\x01\xff\xfe garbage \x89PNG\r\n\x1a\n' >"$tmp/binary.toml"
expect "run: binary garbage" "binary.toml:1" -- run "$tmp/binary.toml"
expect "run: wrong units" "wrong_units.toml:[0-9]+" "mass" "expected a mass" -- \
  run "$(edit wrong_units 's/^mass = "1000 kg"/mass = "1000 m"/')"
expect "run: bare number" "bare.toml:[0-9]+" "altitude" "expected a length" -- \
  run "$(edit bare 's/^altitude = "120 km"/altitude = 120000/')"
expect "run: unknown key" "unknown.toml:[0-9]+" "colour" "unknown key" -- \
  run "$(edit unknown 's/^mass = /colour = "red"\nmass = /')"
expect "run: unknown table" "unknown_table.toml:[0-9]+" "weather" -- \
  run "$(edit unknown_table 's/^\[stop\]/[weather]\nrain = 1\n[stop]/')"
expect "run: duplicate key" "duplicate.toml:[0-9]+" "mass" -- \
  run "$(edit duplicate 's/^mass = "1000 kg"/mass = "1000 kg"\nmass = "2 kg"/')"
expect "run: duplicate table" "duplicate_table.toml:[0-9]+" "vehicle" -- \
  run "$(edit duplicate_table 's/^\[stop\]/[vehicle]\nmass = "3 kg"\n[stop]/')"
expect "run: out of range (negative mass)" "range1.toml:[0-9]+" "mass" "must be positive" -- \
  run "$(edit range1 's/^mass = "1000 kg"/mass = "-1000 kg"/')"
expect "run: out of range (angle)" "range2.toml:[0-9]+" "flight_path_angle" "\[-90, 90\]" -- \
  run "$(edit range2 's/^flight_path_angle = "-5 deg"/flight_path_angle = "-95 deg"/')"
expect "run: out of range (tolerance)" "range3.toml:[0-9]+" "relative_tolerance" -- \
  run "$(edit range3 's/^\[stop\]/[integrator]\nrelative_tolerance = 1e-30\n[stop]/')"
for v in nan inf -inf 1e999; do
  expect "run: non-finite $v with a unit" "nonfinite.toml:[0-9]+" "mass" "finite" -- \
    run "$(edit nonfinite "s/^mass = \"1000 kg\"/mass = \"$v kg\"/")"
done
expect "run: non-finite nan (TOML float)" "nonfinite_cd.toml:[0-9]+" "drag_coefficient" \
  "finite" -- run "$(edit nonfinite_cd 's/^drag_coefficient = 1.1/drag_coefficient = nan/')"
expect "run: non-finite 1e999 (TOML float)" "nonfinite_big.toml:[0-9]+" -- \
  run "$(edit nonfinite_big 's/^drag_coefficient = 1.1/drag_coefficient = 1e999/')"
expect "run: density factor zero" "factor0.toml:[0-9]+" "density_factor, pair 2" "greater than 0" -- \
  run "$(edit factor0 's/^model = "us1976"/model = "us1976"\ndensity_factor = [["0 m", 1.0], ["50 km", 0.0]]/')"
expect "run: density factor negative" "factor1.toml:[0-9]+" "density_factor, pair 2" "greater than 0" -- \
  run "$(edit factor1 's/^model = "us1976"/model = "us1976"\ndensity_factor = [["0 m", 1.0], ["50 km", -2.0]]/')"
expect "run: density factor out of order" "factor2.toml:[0-9]+" "density_factor, pair 2" \
  "strictly increasing" -- \
  run "$(edit factor2 's/^model = "us1976"/model = "us1976"\ndensity_factor = [["50 km", 1.0], ["0 m", 2.0]]/')"
expect "run: density factor negative zero" "factor3.toml:[0-9]+" "density_factor, pair 1" \
  "greater than 0" -- \
  run "$(edit factor3 's/^model = "us1976"/model = "us1976"\ndensity_factor = [["0 m", -0.0]]/')"
expect "run: density factor non-finite" "factor4.toml:[0-9]+" "density_factor, pair 1" "finite" -- \
  run "$(edit factor4 's/^model = "us1976"/model = "us1976"\ndensity_factor = [["0 m", nan], ["50 km", 1.0]]/')"
expect "run: density factor with no rows" "factor5.toml:[0-9]+" "density_factor" "pairs" -- \
  run "$(edit factor5 's/^model = "us1976"/model = "us1976"\ndensity_factor = []/')"
expect "run: density factor altitude without a unit" "factor6.toml:[0-9]+" "density_factor, pair 1" \
  "expected a length" -- \
  run "$(edit factor6 's/^model = "us1976"/model = "us1976"\ndensity_factor = [[0, 1.0]]/')"
expect "run: --set bad value" "--set entry.flight_path_angle" "flight_path_angle" -- \
  run "$capsule" --set entry.flight_path_angle=-95deg
expect "run: --set unknown key" "--set" "colour" -- run "$capsule" --set vehicle.colour=red
# An aero table of the scenario, out of order and with one row.
sed -e 's/^drag_coefficient = 1.1/table = "aero.csv"\nkey = "mach"/' "$capsule" >"$tmp/aero.toml"
printf 'mach,cl,cd\n2,0,1\n1,0,1\n3,0,1\n' >"$tmp/aero.csv"
expect "run: aero table out of order" "aero.csv:[0-9]+" "mach" "keys must keep decreasing" -- run "$tmp/aero.toml"
aero() {  # aero NAME CONTENT PATTERN...: the capsule with CONTENT as its mach-keyed aero table
  local name="$1"
  printf '%b' "$2" >"$tmp/aero.csv"
  shift 2
  expect "run: aero table $name" "aero.toml:[0-9]+" "$@" -- run "$tmp/aero.toml"
}
aero "empty" '' "aero.csv" "empty"
aero "with no rows" 'mach,cl,cd\n' "aero.csv:1" "no data rows" "at least 1"
aero "truncated" 'mach,cl,cd\n1,0,1\n2,0' "aero.csv:3" "2 fields"
aero "binary garbage" '\x89PNG\r\n\x1a\n\x00\x01\xff' "aero.csv:1" "unknown column"
aero "wrong units" 'altitude_furlong,cl,cd\n1,0,1\n' "aero.csv:1" "altitude_furlong" "expected"
aero "duplicate column" 'mach,cl,cd,cd\n1,0,1,1\n' "aero.csv:1" "second drag column"
aero "repeated key" 'mach,cl,cd\n1,0,1\n1,0,1\n' "aero.csv:3" "mach" "strictly"
aero "out of range (negative cd)" 'mach,cl,cd\n1,0,-1\n' "aero.csv:2" "cd" ">= 0"
aero "non-finite nan" 'mach,cl,cd\n1,0,nan\n' "aero.csv:2" "cd" "finite"
aero "non-finite 1e999" 'mach,cl,cd\n1,0,1e999\n' "aero.csv:2" "cd" "range"
printf 'mach,cl,cd\n1,0,1\n' >"$tmp/aero.csv"
expect_unreadable "run: aero table unreadable (chmod 000)" "$tmp/aero.csv" "aero.csv" \
  "cannot open" -- "$reentry" run "$tmp/aero.toml"

# --- reentry atmosphere --model table --table F --------------------------------------------
atm() { "$reentry" atmosphere --model table --table "$1" --at 1km; }
csv() {  # csv NAME CONTENT
  printf '%b' "$2" >"$tmp/$1.csv"
  echo "$tmp/$1.csv"
}
expect "atmosphere: missing file" "none.csv" "not found" -- atm "$tmp/none.csv"
mkdir "$tmp/dir.csv"
expect "atmosphere: unreadable (a directory)" "dir.csv" "directory" -- atm "$tmp/dir.csv"
printf 'altitude_km,density_kg_m3\n0,1.2\n11,0.3\n' >"$tmp/unreadable.csv"
expect_unreadable "atmosphere: unreadable (chmod 000)" "$tmp/unreadable.csv" "unreadable.csv" \
  "cannot open" "Permission denied" -- \
  "$reentry" atmosphere --model table --table "$tmp/unreadable.csv" --at 1km
expect "atmosphere: empty file" "empty.csv" "empty" "header" -- atm "$(csv empty '')"
expect "atmosphere: truncated file" "trunc.csv:3" "fields" -- \
  atm "$(csv trunc 'altitude_km,density_kg_m3\n0,1.2\n11')"
expect "atmosphere: binary garbage" "garbage.csv:1" "unknown column" -- \
  atm "$(csv garbage '\x89PNG\r\n\x1a\n\x00\x01\xff')"
expect "atmosphere: wrong units" "units.csv:1" "altitude_furlong" "expected altitude_m" -- \
  atm "$(csv units 'altitude_furlong,density_kg_m3\n0,1.2\n11,0.3\n')"
expect "atmosphere: unknown column" "colour.csv:1" "colour" "expected" -- \
  atm "$(csv colour 'altitude_km,density_kg_m3,colour\n0,1.2,1\n11,0.3,2\n')"
expect "atmosphere: duplicate column" "dup.csv:1" "altitude_km" "second altitude" -- \
  atm "$(csv dup 'altitude_km,density_kg_m3,altitude_km\n0,1.2,1\n11,0.3,2\n')"
expect "atmosphere: out of range (density 0)" "zero.csv:4" "density_kg_m3" "greater than 0" -- \
  atm "$(csv zero 'altitude_km,density_kg_m3\n0,1.2\n11,0.3\n20,0\n')"
expect "atmosphere: non-finite nan" "nan.csv:3" "density_kg_m3" "finite" -- \
  atm "$(csv nan 'altitude_km,density_kg_m3\n0,1.2\n11,nan\n')"
expect "atmosphere: non-finite inf" "inf.csv:3" "density_kg_m3" -- \
  atm "$(csv inf 'altitude_km,density_kg_m3\n0,1.2\n11,inf\n')"
expect "atmosphere: non-finite 1e999" "big.csv:3" "altitude_km" "range" -- \
  atm "$(csv big 'altitude_km,density_kg_m3\n0,1.2\n1e999,0.3\n')"
expect "atmosphere: out of order" "order.csv:4" "altitude_km" "strictly increasing" -- \
  atm "$(csv order 'altitude_km,density_kg_m3\n0,1.2\n11,0.3\n5,0.5\n')"
expect "atmosphere: one row" "one.csv:2" "one data row" "at least 2" -- \
  atm "$(csv one 'altitude_km,density_kg_m3\n0,1.2\n')"

# --- reentry legacy DIR --------------------------------------------------------------------
legacy_dir() {  # legacy_dir NAME: a copy of the STS-4 case
  mkdir -p "$tmp/$1"
  cp "$src/examples/legacy/sts4/ORBT.DAT" "$src/examples/legacy/sts4/LTD.DAT" "$tmp/$1/"
  echo "$tmp/$1"
}
leg() { "$reentry" legacy "$1" --out "$tmp/LOAD.DAT"; }
d=$(legacy_dir missing) && rm "$d/ORBT.DAT"
expect "legacy: missing ORBT.DAT" "missing/ORBT.DAT" "not found" -- leg "$d"
d=$(legacy_dir unreadable) && rm "$d/LTD.DAT" && mkdir "$d/LTD.DAT"
expect "legacy: unreadable (a directory) LTD.DAT" "unreadable/LTD.DAT" "directory" -- leg "$d"
d=$(legacy_dir unreadable_mode)
expect_unreadable "legacy: unreadable (chmod 000) LTD.DAT" "$d/LTD.DAT" "unreadable_mode/LTD.DAT" \
  "cannot open" -- "$reentry" legacy "$d" --out "$tmp/LOAD.DAT"
d=$(legacy_dir empty) && : >"$d/ORBT.DAT"
expect "legacy: empty ORBT.DAT" "empty/ORBT.DAT" "empty" "9 lines" -- leg "$d"
d=$(legacy_dir truncated) && head -n 4 "$src/examples/legacy/sts4/ORBT.DAT" >"$d/ORBT.DAT"
expect "legacy: truncated ORBT.DAT" "truncated/ORBT.DAT:4" "mass" "ends" -- leg "$d"
d=$(legacy_dir truncated_ltd) && head -n 3 "$src/examples/legacy/sts4/LTD.DAT" >"$d/LTD.DAT"
expect "legacy: truncated LTD.DAT" "truncated_ltd/LTD.DAT:3" "terminating row" -- leg "$d"
d=$(legacy_dir garbage) && printf '\x89PNG\r\n\x1a\n\x00\x01\xff' >"$d/ORBT.DAT"
expect "legacy: binary garbage" "garbage/ORBT.DAT:1" "entry altitude" "finite number" -- leg "$d"
d=$(legacy_dir words) && sed '5s/.*/slug 5435/' "$src/examples/legacy/sts4/ORBT.DAT" >"$d/ORBT.DAT"
expect "legacy: a unit where a number is expected" "words/ORBT.DAT:5" "mass" -- leg "$d"
d=$(legacy_dir negative) && sed '5s/.*/-5435./' "$src/examples/legacy/sts4/ORBT.DAT" >"$d/ORBT.DAT"
expect "legacy: out of range (negative mass)" "negative/ORBT.DAT:5" "mass" "positive" -- leg "$d"
for v in nan inf 1e999; do
  d=$(legacy_dir "nf_$v") && sed "5s/.*/$v/" "$src/examples/legacy/sts4/ORBT.DAT" >"$d/ORBT.DAT"
  expect "legacy: non-finite $v" "nf_$v/ORBT.DAT:5" "mass" "finite" -- leg "$d"
done
d=$(legacy_dir order)
printf '     250000.   .75   .72  1.04     .0\n     265000.   .75   .72  1.04  -74.0\n 0. 0. 0. 0. 0.\n' \
  >"$d/LTD.DAT"
expect "legacy: LTD.DAT out of order" "order/LTD.DAT:2" "altitude" "descend" -- leg "$d"
d=$(legacy_dir den_order) && cp "$src/examples/legacy/DEN.DAT" "$d/DEN.DAT"
{ sed -n 2p "$src/examples/legacy/DEN.DAT"; sed -n 1p "$src/examples/legacy/DEN.DAT"; sed '1,2d' "$src/examples/legacy/DEN.DAT"; } >"$d/DEN.DAT"
expect "legacy: DEN.DAT out of order" "den_order/DEN.DAT:2" "rows must descend" -- leg "$d"
d=$(legacy_dir den_one) && head -n 1 "$src/examples/legacy/DEN.DAT" >"$d/DEN.DAT"
expect "legacy: DEN.DAT with one row" "den_one/DEN.DAT:1" "down to sea level" -- leg "$d"
d=$(legacy_dir ltd_garbage) && printf '\x89PNG\r\n\x1a\n\x00\x01\xff' >"$d/LTD.DAT"
expect "legacy: binary garbage LTD.DAT" "ltd_garbage/LTD.DAT:1" "altitude" "finite number" -- leg "$d"
d=$(legacy_dir ltd_nan) && sed '2s/^\( *[^ ]*\) *[^ ]*/\1   nan/' "$src/examples/legacy/sts4/LTD.DAT" >"$d/LTD.DAT"
expect "legacy: non-finite nan in LTD.DAT" "ltd_nan/LTD.DAT:2" "CL" "finite" -- leg "$d"
d=$(legacy_dir den_empty) && : >"$d/DEN.DAT"
expect "legacy: empty DEN.DAT" "den_empty/DEN.DAT" "empty" -- leg "$d"
d=$(legacy_dir den_truncated) && head -c 30 "$src/examples/legacy/DEN.DAT" >"$d/DEN.DAT"
expect "legacy: truncated DEN.DAT" "den_truncated/DEN.DAT:1" "base density" "ends" -- leg "$d"
d=$(legacy_dir den_garbage) && printf '\x89PNG\r\n\x1a\n\x00\x01\xff' >"$d/DEN.DAT"
expect "legacy: binary garbage DEN.DAT" "den_garbage/DEN.DAT:1" "base altitude" "finite number" -- leg "$d"
# den_column ROW VALUE: DEN.DAT with the base density (4th field) of ROW replaced by VALUE.
den_column() {
  sed "$1s/^\([^[:space:]]*[[:space:]]*[^[:space:]]*[[:space:]]*[^[:space:]]*[[:space:]]*\)[^[:space:]]*/\1$2/" \
    "$src/examples/legacy/DEN.DAT"
}
d=$(legacy_dir den_nan) && den_column 3 nan >"$d/DEN.DAT"
expect "legacy: non-finite nan in DEN.DAT" "den_nan/DEN.DAT:3" "base density" "finite" -- leg "$d"
d=$(legacy_dir den_negative) && den_column 3 -4.2E-008 >"$d/DEN.DAT"
expect "legacy: DEN.DAT negative density" "den_negative/DEN.DAT:3" "base density -4.2e-08" \
  "must be positive" -- leg "$d"
d=$(legacy_dir den_zero) && den_column 3 0. >"$d/DEN.DAT"
expect "legacy: DEN.DAT zero density" "den_zero/DEN.DAT:3" "base density 0 must be positive" -- leg "$d"

# --- a report drawn after the work, into a folder that cannot take it -----------------------
mkdir "$tmp/ro"
expect_unwritable "corridor: --report into a read-only folder" "$tmp/ro" \
  "--report $tmp/ro/c.html: the folder $tmp/ro is not writable: Permission denied" -- \
  "$reentry" corridor "$capsule" --vary entry.flight_path_angle --points 3 --report "$tmp/ro/c.html"
expect "montecarlo: --report under a file" "--report $tmp/empty.toml/r.html: $tmp/empty.toml is not a folder" -- \
  "$reentry" montecarlo "$src/examples/freeflyer-montecarlo.toml" --samples 2 --report "$tmp/empty.toml/r.html"
expect "sweep: --report ending in /" "--report $tmp/new/ ends in /; give a file name" -- \
  "$reentry" sweep "$capsule" --vary "entry.flight_path_angle=-2deg:-3deg:1deg" --report "$tmp/new/"

echo "test_bad_input: $cases cases, $failures failures, $skipped skipped"
[ "$failures" -eq 0 ]
