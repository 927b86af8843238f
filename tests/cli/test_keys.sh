#!/usr/bin/env bash
# `reentry keys`: the key registry as a table, JSON and Markdown; docs/scenario.md's key table is
# the Markdown one (scripts/update_docs.sh writes it), so the docs cannot drift from the code.
# Usage: bash test_keys.sh PATH_TO_reentry SOURCE_DIR
#
# References: issue 16 ("reentry keys [--json] lists every key with its dimension, SI unit,
# default, range and whether it can be swept and dispersed, generated from the registry"); the
# flight-path angle's range [-90, 90] deg is pi/2 rad each side (DESIGN.md's convention).
set -euo pipefail

reentry=$1
source_dir=$2
py=/usr/bin/python3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# The docs' table is exactly what the program prints.
"$reentry" keys --markdown >"$work/keys.md"
"$py" - "$source_dir/docs/scenario.md" "$work/keys.md" <<'PY' || fail "docs/scenario.md's key table is not reentry keys --markdown: run scripts/update_docs.sh"
import sys
doc = open(sys.argv[1]).read()
table = open(sys.argv[2]).read()
begin, end = "<!-- keys:begin -->\n", "<!-- keys:end -->"
inside = doc[doc.index(begin) + len(begin):doc.index(end)]
sys.exit(0 if inside == table else 1)
PY

"$reentry" keys --json >"$work/keys.json"
"$py" - "$work/keys.json" <<'PY' || fail "reentry keys --json"
import json, math, sys
keys = {k["key"]: k for k in json.load(open(sys.argv[1]))["keys"]}
fpa = keys["entry.flight_path_angle"]
assert fpa["dimension"] == "angle" and fpa["si_unit"] == "rad", fpa
# [-90, 90] deg in rad (the registry adds 1e-12 rad so that -pi/2 given in rad is not refused).
assert abs(fpa["range"]["lower"] + math.pi / 2) < 2e-12, fpa
assert abs(fpa["range"]["upper"] - math.pi / 2) < 2e-12, fpa
assert fpa["sweepable"] and fpa["dispersible"], fpa
mass = keys["vehicle.mass"]
# At least a gram (the loads go as 1/m), at most 10^7 kg.
assert mass["si_unit"] == "kg" and mass["range"]["lower"] == 1e-3 and not mass["range"]["lower_open"]
assert mass["range"]["upper"] == 1e7, mass
assert keys["parachute.*.drag_area"]["dispersible"], keys["parachute.*.drag_area"]
assert keys["aerodynamics.drag_scale"]["sweepable"]
assert keys["atmosphere.model"]["range"] is None
assert keys["atmosphere.model"]["choices"] == ["us1976", "exponential", "thesis", "table"]
for k in keys.values():
    for field in ("kind", "default", "sweepable", "dispersible", "description"):
        assert field in k, (k["key"], field)
PY

# Every numeric key the registry lists is one the scenario reader knows (no key in the list that
# --set would call unknown): set each to its own example on the example it fits.
"$py" - "$work/keys.json" >"$work/sets" <<'PY'
import json, sys
for k in json.load(open(sys.argv[1]))["keys"]:
    if k["range"] is not None and not k["key"].startswith("parachute.") and k["example"]:
        print(k["key"] + "=" + k["example"])
PY
while read -r set; do
  "$reentry" run "$source_dir/examples/freeflyer-3deg.toml" --set "$set" --json \
    >/dev/null 2>"$work/err" || true
  if grep -q "unknown key\|unknown table\|not a scenario key" "$work/err"; then
    fail "--set $set: $(cat "$work/err")"
  fi
done <"$work/sets"

# The text table: one line a key, the header first.
"$reentry" keys >"$work/keys.txt"
head -1 "$work/keys.txt" | grep -q "^key .*SI unit" || fail "the table's header: $(head -1 "$work/keys.txt")"
grep -q "^parachute.\*.deploy_altitude " "$work/keys.txt" || fail "no parachute.*.deploy_altitude line"
echo "test_keys: ok"
