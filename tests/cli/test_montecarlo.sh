#!/usr/bin/env bash
# `reentry montecarlo`: exit codes, the --json summary, determinism across thread and process
# counts (bit-identical CSV) and --replay (interruption: test_interrupt.sh).
# Usage: bash test_montecarlo.sh PATH_TO_reentry SOURCE_DIR
#
# References: docs/montecarlo.md (the fields); STYLE.md 7 (sample i is a pure function of
# (seed, i)); E. B. Wilson, JASA 22 (1927) (the interval must hold the observed fraction).
set -euo pipefail

reentry=$1
source_dir=$2
scenario=$source_dir/examples/freeflyer-montecarlo.toml
py=/usr/bin/python3

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

fail() {
  echo "FAIL: $*" >&2
  exit 1
}
json() {
  "$py" -c 'import json, sys; j = json.load(open(sys.argv[1])); print(eval(sys.argv[2]))' "$1" "$2"
}
check() {
  [ "$(json "$1" "bool($2)")" = True ] || fail "$3: $2 is false; the JSON was: $(cat "$1")"
}

# Usage errors: 2.
set +e
"$reentry" montecarlo "$scenario" --seed 1 >/dev/null 2>"$work/err"
[ $? -eq 2 ] || fail "no --samples: expected exit 2"
grep -q -- "--samples" "$work/err" || fail "no --samples: the message does not name it"
"$reentry" montecarlo "$work/missing.toml" --samples 2 >/dev/null 2>&1
[ $? -eq 2 ] || fail "a missing scenario: expected exit 2"
"$reentry" montecarlo "$scenario" --samples 2 --max-load 4parsec >/dev/null 2>&1
[ $? -eq 2 ] || fail "a bad --max-load: expected exit 2"
# The corridor's rule for a load limit (io/design_inputs parse_load_limit_g): > 0 g.
"$reentry" montecarlo "$scenario" --samples 2 --max-load 0g >/dev/null 2>"$work/err"
[ $? -eq 2 ] || fail "--max-load 0g: expected exit 2"
grep -q "greater than 0 g" "$work/err" || fail "--max-load 0g: $(cat "$work/err")"
"$reentry" montecarlo "$scenario" --samples 2 --max-heat-flux "-1 W/m2" >/dev/null 2>&1
[ $? -eq 2 ] || fail "a negative --max-heat-flux: expected exit 2"
# The summary's temporary file (io/spill_value_store): a run too long for its buffer fails at
# once, exit 2, naming the directory, when none can be made.
TMPDIR="$work/no-such-dir" "$reentry" montecarlo "$scenario" --samples 5000 >/dev/null 2>"$work/err"
[ $? -eq 2 ] || fail "an unusable TMPDIR: expected exit 2"
grep -q "no-such-dir: cannot create a temporary file" "$work/err" ||
  fail "an unusable TMPDIR: $(cat "$work/err")"
"$reentry" montecarlo "$scenario" --samples 2 --threads 0 >/dev/null 2>"$work/err"
[ $? -eq 2 ] || fail "--threads 0: expected exit 2"
grep -q -- "--threads" "$work/err" || fail "--threads 0: the message does not name it"
printf '[dispersions]\n"vehicle.mass" = { normal = "2 deg" }\n' | cat "$source_dir/examples/freeflyer-3deg.toml" - >"$work/bad.toml"
"$reentry" montecarlo "$work/bad.toml" --samples 2 >/dev/null 2>"$work/err"
[ $? -eq 2 ] || fail "a bad dispersion: expected exit 2"
grep -q 'bad.toml:[0-9]*: \[dispersions\] "vehicle.mass"' "$work/err" ||
  fail "a bad dispersion: the message does not name file, line and key: $(cat "$work/err")"
set -e

# The summary, and determinism across thread counts.
"$reentry" montecarlo "$scenario" --samples 40 --seed 7 --threads 1 --out "$work/t1.csv" \
  --max-load 3.3g --max-heat-flux "3500 kW/m2" --json >"$work/s1.json"
"$reentry" montecarlo "$scenario" --samples 40 --seed 7 --threads 2 --out "$work/t2.csv" \
  --max-load 3.3g --max-heat-flux "3500 kW/m2" --json >"$work/s2.json"
cmp -s "$work/t1.csv" "$work/t2.csv" || fail "1 and 2 threads give different rows"
[ "$(wc -l <"$work/t1.csv")" -eq 41 ] || fail "expected a header and 40 rows"
head -1 "$work/t1.csv" | grep -q '^sample,entry.flight_path_angle_deg,orbit.burn_error_m_s,.*,outcome,peak_load_g,' ||
  fail "unexpected header: $(head -1 "$work/t1.csv")"
check "$work/s1.json" 'j["samples_finished"] == 40 and j["samples_requested"] == 40' "counts"
check "$work/s1.json" 'not j["interrupted"] and j["seed"] == 7' "flags"
check "$work/s1.json" 'sum(j["outcomes"].values()) == 40' "outcomes"
for q in peak_load_g entry_max_load_g peak_heat_flux_w_m2 heat_load_j_m2 end_velocity_m_s end_inertial_velocity_m_s end_latitude_deg \
  end_longitude_deg downrange_m; do
  check "$work/s1.json" "set(j['statistics']['$q']) == {'mean','standard_deviation','min','max','p01','p50','p99'}" "$q"
  check "$work/s1.json" "j['statistics']['$q']['min'] <= j['statistics']['$q']['p50'] <= j['statistics']['$q']['max']" "$q order"
done
check "$work/s1.json" 'j["limits"]["max_load_g"]["ci95_lower"] <= j["limits"]["max_load_g"]["fraction"] <= j["limits"]["max_load_g"]["ci95_upper"]' "load CI"
check "$work/s1.json" '"max_heat_flux_w_m2" in j["limits"]' "heat-flux limit"
# A limit given as an acceleration: 3.3 g0 = 3.3 x 9.80665 m/s2 = 32.361945 m/s2 (g0 exact, CGPM
# 1901), the same limit to rounding.
"$reentry" montecarlo "$scenario" --samples 2 --seed 7 --max-load "32.361945 m/s2" --json >"$work/a.json"
check "$work/a.json" 'abs(j["limits"]["max_load_g"]["limit"] - 3.3) < 1e-12' "a load limit in m/s2"
# The fraction agrees with the rows.
breaking=$("$py" -c 'import csv,sys; r=list(csv.DictReader(open(sys.argv[1]))); print(sum(float(x["peak_load_g"])>3.3 for x in r))' "$work/t1.csv")
check "$work/s1.json" "j['limits']['max_load_g']['breaking'] == $breaking" "load breaking count"
# Summaries equal apart from the thread count.
"$py" -c 'import json,sys; a=json.load(open(sys.argv[1])); b=json.load(open(sys.argv[2])); a.pop("threads"); b.pop("threads"); sys.exit(a!=b)' "$work/s1.json" "$work/s2.json" ||
  fail "the summaries of 1 and 2 threads differ"

# Without --max-load the scenario's [requirements] max_load is the limit (issue 15): the same
# breaking count as --max-load 3.3g above, said to come from the scenario.
"$reentry" montecarlo "$scenario" --samples 40 --seed 7 --threads 2 --max-heat-flux "3500 kW/m2" \
  --set requirements.max_load="3.3 g" --json >"$work/req.json"
check "$work/req.json" 'j["limits"]["max_load_g"]["limit"] == 3.3 and j["limits"]["max_load_g"]["from"] == "requirements.max_load"' \
  "the scenario's load limit"
check "$work/req.json" "j['limits']['max_load_g']['breaking'] == $breaking" "the scenario's limit breaks as --max-load"
check "$work/s1.json" 'j["limits"]["max_load_g"]["from"] == "--max-load"' "the option's load limit"

# A different seed gives different rows.
"$reentry" montecarlo "$scenario" --samples 5 --seed 8 --threads 2 --out "$work/t3.csv" >/dev/null
[ "$(sed -n 2p "$work/t3.csv")" != "$(sed -n 2p "$work/t1.csv")" ] || fail "seeds 7 and 8 agree"

# --replay: sample 13 alone gives its row's results and writes its trajectory.
"$reentry" montecarlo "$scenario" --seed 7 --replay 13 --out "$work/replay.csv" --json >"$work/r.json"
row=$(sed -n 15p "$work/t1.csv")
"$py" - "$work/r.json" "$row" "$(head -1 "$work/t1.csv")" <<'PY' || fail "--replay differs from its row"
import json, sys
j = json.load(open(sys.argv[1]))
row = dict(zip(sys.argv[3].split(","), sys.argv[2].split(",")))
assert int(row["sample"]) == 13 and j["sample"] == 13, row
assert float(row["peak_load_g"]) == j["max_load_g"], (row["peak_load_g"], j["max_load_g"])
# The peaks by phase (issue 15) are the run's: no parachutes here, so the entry's is the flight's
# and there is no opening or touchdown load (empty fields).
assert float(row["entry_max_load_g"]) == j["entry_max_load_g"] == j["max_load_g"], row
assert float(row["entry_max_load_time_s"]) == j["entry_max_load_time_s"], row
assert row["opening_max_load_g"] == "" and j["opening_max_load_g"] is None, row
assert row["touchdown_load_g"] == "" and j["touchdown_load_g"] is None, row
assert float(row["heat_load_j_m2"]) == j["heat_load_j_m2"]
assert float(row["entry.flight_path_angle_deg"]) == j["inputs"]["entry.flight_path_angle_deg"]
# Angles in degrees (issue 15): the Freeflyer's -3 deg +- 0.1 deg (1 sigma), its heading 90 deg.
assert abs(float(row["entry.flight_path_angle_deg"]) + 3.0) < 0.6, row
assert abs(float(row["entry.heading_deg"]) - 90.0) < 5.0, row
assert row["outcome"] == j["outcome"]
PY
[ "$(wc -l <"$work/replay.csv")" -gt 50 ] || fail "--replay wrote no trajectory"
head -1 "$work/replay.csv" | grep -q '^time_s,altitude_m' || fail "--replay: not a trajectory CSV"

# Interruption by SIGINT and SIGTERM: tests/cli/test_interrupt.sh.

# MPI: 2 ranks give the same rows as one process (when built with MPI and mpirun exists).
if command -v mpirun >/dev/null && "$reentry" montecarlo --help >/dev/null 2>&1 &&
  ldd "$reentry" 2>/dev/null | grep -q libmpi; then
  mpirun --allow-run-as-root --oversubscribe -n 2 "$reentry" montecarlo "$scenario" --samples 40 \
    --seed 7 --threads 1 --out "$work/mpi.csv" --max-load 3.3g --max-heat-flux "3500 kW/m2" --json \
    >"$work/mpi.json" || fail "mpirun failed"
  cmp -s "$work/t1.csv" "$work/mpi.csv" || fail "2 MPI ranks give different rows"
  check "$work/mpi.json" 'j["processes"] == 2 and j["samples_finished"] == 40' "MPI summary"
  "$py" -c 'import json,sys; a=json.load(open(sys.argv[1])); b=json.load(open(sys.argv[2])); [d.pop(k) for d in (a,b) for k in ("threads","processes")]; sys.exit(a!=b)' "$work/s1.json" "$work/mpi.json" ||
    fail "the MPI summary differs"
  # An odd count that does not fill the last chunk.
  mpirun --allow-run-as-root --oversubscribe -n 2 "$reentry" montecarlo "$scenario" --samples 37 \
    --seed 7 --threads 1 --out "$work/mpi37.csv" >/dev/null || fail "mpirun 37 failed"
  [ "$(cat "$work/mpi37.csv")" = "$(head -38 "$work/t1.csv")" ] || fail "MPI 37 rows differ"
else
  echo "note: no MPI build or no mpirun; the MPI check is skipped"
fi

# A guided Monte Carlo (docs/guidance.md): its statistics give the miss like every quantity; an
# unguided one has none. 16 samples of examples/guided-capsule-montecarlo.toml, seed 1: the
# median within issue 18's 1 km (1000 samples measured 60 m), the limit held by every sample.
guided=$source_dir/examples/guided-capsule-montecarlo.toml
"$reentry" montecarlo "$guided" --samples 16 --threads 2 --max-load 4g --json >"$work/g.json" ||
  fail "the guided Monte Carlo failed"
check "$work/g.json" '"guidance_miss_m" in j["statistics"]' "guided statistics"
check "$work/g.json" 'j["statistics"]["guidance_miss_m"]["p50"] < 1000' "guided median miss"
check "$work/g.json" 'j["limits"]["max_load_g"]["breaking"] == 0' "guided load limit"
check "$work/s1.json" '"guidance_miss_m" not in j["statistics"]' "unguided statistics"

# Without a nose radius no heating is computed (docs/trajectory.md, "Not computed"): the heat
# columns are empty fields and their statistics null, while the loads are those of the same
# samples with the nose radius (heating does not act on the flight; the steps differ, the heat
# load being a state in the error norm): within 1e-4 relative, 100 times the example's relative
# tolerance of 1e-6 (measured: 5.5e-6).
grep -v "^nose_radius" "$scenario" >"$work/bare.toml"
"$reentry" montecarlo "$work/bare.toml" --samples 6 --seed 7 --threads 1 --out "$work/bare.csv" \
  --json >"$work/bare.json" || fail "the Monte Carlo without a nose radius failed"
"$py" - "$work/bare.csv" "$work/t1.csv" <<'PY' || fail "heat columns of a run without a nose radius"
import csv, sys
bare = list(csv.DictReader(open(sys.argv[1])))
full = list(csv.DictReader(open(sys.argv[2])))[:6]
assert all(r["peak_heat_flux_w_m2"] == "" and r["heat_load_j_m2"] == "" for r in bare), bare[0]
assert all(abs(float(b["peak_load_g"]) / float(f["peak_load_g"]) - 1) < 1e-4 for b, f in zip(bare, full))
PY
check "$work/bare.json" 'j["statistics"]["peak_heat_flux_w_m2"] is None and j["statistics"]["heat_load_j_m2"] is None' \
  "null heat statistics"
check "$work/bare.json" 'j["statistics"]["peak_load_g"]["max"] > 0' "load statistics"
# A sample that does not fly has no results (docs/montecarlo.md): with the entry angle spread by
# 100 deg most draws climb (invalid_input). Its results are empty fields, not zeros, and so are
# the inputs after the one it failed at (never applied); a flown sample's are all numbers.
sed 's/"entry.flight_path_angle" = { normal = "0.1 deg" }/"entry.flight_path_angle" = { normal = "100 deg" }/' \
  "$scenario" >"$work/steep.toml"
"$reentry" montecarlo "$work/steep.toml" --samples 6 --seed 1 --threads 1 --out "$work/steep.csv" \
  >/dev/null || fail "the Monte Carlo with invalid samples failed"
"$py" - "$work/steep.csv" <<'PY' || fail "the rows of samples that did not fly"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
header = list(rows[0].keys())
results = header[header.index("outcome") + 1:]
invalid = [r for r in rows if r["outcome"] == "invalid_input"]
flown = [r for r in rows if r["outcome"] not in ("invalid_input", "no_entry")]
assert invalid and flown, [r["outcome"] for r in rows]
for r in invalid:
    assert all(r[c] == "" for c in results), r
    assert r["entry.flight_path_angle_deg"] != "" and r["vehicle.mass_kg"] == "", r
for r in flown:
    assert all(r[c] != "" for c in results if c not in ("opening_max_load_g", "touchdown_load_g")), r
PY
echo "ok"
