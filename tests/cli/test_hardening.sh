#!/usr/bin/env bash
# Hostile use (issue 14; docs/reliability.md, "Hardening II"): outputs never replace what is not
# ours or an input, temporaries are unique and never left behind, stdout's writes are checked,
# hostile inputs (deep nesting, devices, oversize files) are refused before any parser sees them,
# huge values are refused at input, and memory does not grow with a run's length.
# Usage: test_hardening.sh REENTRY_BINARY SOURCE_DIR
#
# Every FIFO, device node and symlink here is made inside this test's own temporary folder (as
# root, mknod gives a private copy of the null, zero and full devices; without the right to make
# nodes those cases are skipped and say so). No case touches a real device or a system path.
set -uo pipefail
reentry=$1
src=$2
capsule=$src/examples/ballistic-capsule.toml
freeflyer=$src/examples/freeflyer-3deg.toml
montecarlo=$src/examples/freeflyer-montecarlo.toml
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}
ok() { echo "ok   $*"; }

# expect CODE NAME "PATTERN..." -- COMMAND...: reentry COMMAND exits CODE and stderr matches every
# extended-regex PATTERN; stdout in $w/out, stderr in $w/err.
expect() {
  local code=$1 name=$2
  shift 2
  local patterns=()
  while [ "$1" != "--" ]; do
    patterns+=("$1")
    shift
  done
  shift
  local rc=0
  timeout 120 "$reentry" "$@" >"$w/out" 2>"$w/err" || rc=$?
  if [ "$rc" != "$code" ]; then
    fail "$name: exit $rc, expected $code (stderr: $(head -c 300 "$w/err"))"
    return
  fi
  for p in "${patterns[@]}"; do
    if ! grep -Eq -- "$p" "$w/err"; then
      fail "$name: stderr lacks /$p/: $(head -c 300 "$w/err")"
      return
    fi
  done
  ok "$name"
}

# no_nonfinite FILE NAME: no nan or inf token in FILE (the summary, a CSV, JSON).
no_nonfinite() {
  if grep -Eiq '(^|[^a-z_])-?(nan|inf|infinity)([^a-z_]|$)' "$1"; then
    fail "$2: a non-finite number: $(grep -Eio '.{0,40}(nan|inf).{0,20}' "$1" | head -3)"
  else
    ok "$2: no nan or inf"
  fi
}

cp "$src/examples/sts4.toml" "$src/examples/sts4-aero.csv" "$w/"
sts4=$w/sts4.toml
cp "$capsule" "$w/capsule.toml"
mine=$w/capsule.toml
sum_before=$(cksum <"$mine")

# --- Outputs: never replace what is not ours ---------------------------------------------------
# A FIFO as --out: written through, still a FIFO afterwards, its reader gets every row.
mkfifo "$w/pipe"
cat "$w/pipe" >"$w/piped.csv" &
reader=$!
expect 0 "run --out FIFO" -- run "$capsule" --out "$w/pipe"
wait "$reader"
[ -p "$w/pipe" ] || fail "the FIFO was replaced by a regular file"
rows=$(grep -cv '^#' "$w/piped.csv")
[ "$rows" -gt 100 ] && grep -q "^time_s," "$w/piped.csv" && ok "the FIFO's reader got $rows lines" ||
  fail "the FIFO's reader got $rows lines"

# Device nodes of our own: /dev/null's (1,3) and /dev/full's (1,7) numbers, in $w.
# A report and a figure (drawn by reentry_plot) into a FIFO or a device: written through too. They
# were written to NAME.tmp renamed over NAME, which replaced a FIFO by a regular file, and as root
# a device node. (Skipped where the build has no reentry_plot: -DREENTRY_PYTHON=OFF.)
if "$reentry" report "$capsule" -o "$w/probe.html" >/dev/null 2>&1; then
  mkfifo "$w/page"
  timeout 60 cat "$w/page" >"$w/page.html" &
  reader=$!
  expect 0 "report -o FIFO" -- report "$capsule" -o "$w/page"
  wait "$reader"
  [ -p "$w/page" ] && grep -q "</html>" "$w/page.html" && ok "report: the FIFO stays, its reader got the page" ||
    fail "report -o FIFO: $([ -p "$w/page" ] || echo replaced), $(wc -c <"$w/page.html") bytes read"
  mkfifo "$w/figure.png"
  timeout 60 cat "$w/figure.png" >"$w/figure_read.png" &
  reader=$!
  expect 0 "run --plot FIFO.png" -- run "$capsule" --plot "$w/figure.png"
  wait "$reader"
  [ -p "$w/figure.png" ] && [ "$(head -c 4 "$w/figure_read.png" | od -An -tx1 | tr -d ' \n')" = 89504e47 ] &&
    ok "run --plot: the FIFO stays, its reader got a PNG" || fail "run --plot FIFO.png"
  if mknod "$w/page_null" c 1 3 2>/dev/null; then
    expect 0 "report -o a null device" -- report "$capsule" -o "$w/page_null"
    [ -c "$w/page_null" ] && ok "report: the null device is still a device" ||
      fail "report: the null device was replaced"
  fi
  # No temporary is left beside a report written the usual way, and it has a new file's mode
  # (0666 less the umask; the temporary is made 0600).
  ls -A "$w" | grep -q '^\.probe\.html\.' && fail "a report's temporary was left: $(ls -A "$w")"
  (umask 022 && "$reentry" report "$capsule" -o "$w/mode.html" >/dev/null 2>&1)
  [ "$(stat -c %a "$w/mode.html")" = 644 ] && ok "a report's mode is 644 under umask 022" ||
    fail "a report's mode: $(stat -c %a "$w/mode.html")"
else
  echo "skip report and figure FIFO cases: no reentry_plot beside this build"
fi

if mknod "$w/null" c 1 3 2>/dev/null && mknod "$w/full" c 1 7 2>/dev/null &&
  mknod "$w/zero" c 1 5 2>/dev/null; then
  expect 0 "run --out a null device" -- run "$capsule" --out "$w/null"
  [ -c "$w/null" ] && ok "the null device is still a device" || fail "the null device was replaced"
  # A full device: every write fails with ENOSPC; exit 1 naming the file, the device kept.
  expect 1 "run --out a full device" "full" "(No space|space left)" -- run "$capsule" --out "$w/full"
  [ -c "$w/full" ] && ok "the full device is still a device" || fail "the full device was replaced"
  expect 1 "sweep --out a full device" "full" -- sweep "$freeflyer" \
    --vary entry.flight_path_angle=-2deg:-3deg:1deg --out "$w/full"
  # Standard output on a full device: exit 1, one line on stderr (not 0, not 3).
  for cmd in "run $capsule --json" "run $capsule" "keys --json" \
    "sweep $freeflyer --vary entry.flight_path_angle=-2deg:-3deg:1deg --out -" \
    "atmosphere --at 10km,20km --csv" "deorbit --apogee 171nmi --perigee 171nmi \
--entry-altitude 400000ft --flight-path-angle -1.5deg --json"; do
    rc=0
    # shellcheck disable=SC2086 # the words of cmd are the arguments
    "$reentry" $cmd >"$w/full" 2>"$w/err" || rc=$?
    if [ "$rc" = 1 ] && [ "$(wc -l <"$w/err")" = 1 ] && grep -q "standard output" "$w/err"; then
      ok "stdout full: ${cmd%% *}: exit 1, one line"
    else
      fail "stdout full: $cmd: exit $rc, stderr: $(head -c 300 "$w/err")"
    fi
  done
  [ -c "$w/full" ] || fail "the full device was replaced by stdout's redirection"
  # --- Inputs: a device is refused at once, never read for ever -------------------------------
  expect 2 "run a zero device as the scenario" "zero" "(device|not a regular)" -- run "$w/zero"
  mkdir "$w/legacy_dev"
  cp "$src/examples/legacy/sts4/"*.DAT "$w/legacy_dev/"
  rm "$w/legacy_dev/LTD.DAT"
  mknod "$w/legacy_dev/LTD.DAT" c 1 5
  expect 2 "legacy with a zero device as LTD.DAT" "LTD.DAT" "(device|not a regular)" -- \
    legacy "$w/legacy_dev"
  sed 's|^table = .*|table = "zero"|' "$sts4" >"$w/sts4_dev.toml"
  if grep -q '^table = "zero"' "$w/sts4_dev.toml"; then
    expect 2 "run with a zero device as the aero table" "zero" "(device|not a regular)" -- \
      run "$w/sts4_dev.toml"
  else
    fail "examples/sts4.toml has no 'table = ' line to point at the device"
  fi
else
  echo "skip device cases: mknod is not permitted here (needs root or CAP_MKNOD)"
fi

# Closed stdout: exit 1 (EBADF), one line.
rc=0
"$reentry" run "$capsule" --json >&- 2>"$w/err" || rc=$?
[ "$rc" = 1 ] && [ "$(wc -l <"$w/err")" = 1 ] && ok "stdout closed: exit 1, one line" ||
  fail "stdout closed: exit $rc, stderr: $(head -c 300 "$w/err")"

# --- Unique, exclusive temporaries ---------------------------------------------------------------
# A symlink planted at the name the old code used (FILE.partial) is never followed.
echo "keep me" >"$w/victim"
ln -s "$w/victim" "$w/t.csv.partial"
expect 0 "run --out beside a planted .partial symlink" -- run "$capsule" --out "$w/t.csv"
[ "$(cat "$w/victim")" = "keep me" ] && ok "the symlink's target is untouched" ||
  fail "the symlink's target was overwritten"
rm "$w/t.csv.partial" "$w/t.csv"
# Two Monte Carlo runs with the same --out at once: both succeed and the file is exactly one of
# the two complete outputs (each run's rows alone, a well-formed last line), never a mixture.
"$reentry" montecarlo "$montecarlo" --samples 60 --seed 1 --threads 1 --out "$w/ref1.csv" >/dev/null
"$reentry" montecarlo "$montecarlo" --samples 60 --seed 2 --threads 1 --out "$w/ref2.csv" >/dev/null
"$reentry" montecarlo "$montecarlo" --samples 60 --seed 1 --threads 1 --out "$w/same.csv" \
  >/dev/null 2>"$w/err1" &
p1=$!
"$reentry" montecarlo "$montecarlo" --samples 60 --seed 2 --threads 1 --out "$w/same.csv" \
  >/dev/null 2>"$w/err2" &
p2=$!
rc1=0 rc2=0
wait "$p1" || rc1=$?
wait "$p2" || rc2=$?
if [ "$rc1" = 0 ] && [ "$rc2" = 0 ] && { cmp -s "$w/same.csv" "$w/ref1.csv" ||
  cmp -s "$w/same.csv" "$w/ref2.csv"; }; then
  ok "two runs on one --out: both exit 0, the file is one run's whole output"
else
  fail "two runs on one --out: exits $rc1 $rc2; the file equals neither run's output"
fi

# --- The input is never the output ---------------------------------------------------------------
ln "$mine" "$w/hardlink.toml"
expect 2 "run S --out S" "(same file|input)" -- run "$mine" --out "$mine"
expect 2 "run S --out a hard link to S" "(same file|input)" -- run "$mine" --out "$w/hardlink.toml"
expect 2 "run --out the scenario's aero table" "sts4-aero.csv" -- run "$sts4" --out "$w/sts4-aero.csv"
expect 2 "sweep S --out S" "(same file|input)" -- sweep "$mine" \
  --vary entry.flight_path_angle=-2deg:-3deg:1deg --out "$mine"
expect 2 "montecarlo S --out S" "(same file|input)" -- montecarlo "$mine" --samples 2 --out "$mine"
expect 2 "report S -o S" "(same file|input)" -- report "$mine" -o "$mine"
expect 2 "montecarlo S --report S" "(same file|input)" -- montecarlo "$mine" --samples 2 --report "$mine"
expect 2 "sweep S --report S" "(same file|input)" -- sweep "$mine" \
  --vary entry.flight_path_angle=-2deg:-3deg:1deg --report "$mine"
mkdir "$w/legacy"
cp "$src/examples/legacy/sts4/"*.DAT "$w/legacy/"
orbt_before=$(cksum <"$w/legacy/ORBT.DAT")
expect 2 "legacy DIR --out DIR/ORBT.DAT" "ORBT.DAT" -- legacy "$w/legacy" --out "$w/legacy/ORBT.DAT"
[ "$(cksum <"$w/legacy/ORBT.DAT")" = "$orbt_before" ] || fail "legacy overwrote its ORBT.DAT"
[ "$(cksum <"$mine")" = "$sum_before" ] && ok "the scenario is unchanged" ||
  fail "a command overwrote its own scenario"

# --- An empty path is a usage error, for every command -------------------------------------------
"$reentry" run "$capsule" --out "$w/t.csv" >/dev/null
expect 2 "run --out ''" "empty" -- run "$capsule" --out ''
expect 2 "run ''" "empty" -- run ''
expect 2 "sweep --out ''" "empty" -- sweep "$capsule" --vary entry.flight_path_angle=-2deg:-3deg:1deg --out ''
expect 2 "montecarlo --out ''" "empty" -- montecarlo "$montecarlo" --samples 2 --out ''
expect 2 "legacy --out ''" "empty" -- legacy "$w/legacy" --out ''
expect 2 "legacy ''" "empty" -- legacy ''
expect 2 "report -o ''" "empty" -- report "$capsule" -o ''
expect 2 "report --units metric" "expected si or english" -- report "$capsule" -o "$w/r.html" --units metric
expect 2 "montecarlo --report with --replay" "--report" -- montecarlo "$montecarlo" --replay 1 --report "$w/r.html"
expect 2 "plot -o ''" "empty" -- plot "$w/t.csv" -o ''
expect 2 "compare -o ''" "empty" -- compare "$w/t.csv" "$w/t.csv" -o ''
expect 2 "atmosphere --table ''" "empty" -- atmosphere --model table --table '' --at 10km

# --- Deeply nested input is refused before the parser ---------------------------------------------
# toml++ overflowed the stack at a dotted key of ~30,000 parts (io/toml_guard.hpp); 64 levels is
# the limit.
{
  printf 'a'
  printf '.a%.0s' $(seq 1 30000)
  printf ' = 1\n'
} >"$w/deep.toml"
expect 2 "run a 30,000-part dotted key" "deep.toml:1" "nest" -- run "$w/deep.toml"
{
  printf 'x = '
  printf '[%.0s' $(seq 1 300)
  printf ']%.0s' $(seq 1 300)
  printf '\n'
} >"$w/deep_array.toml"
expect 2 "run 300 nested arrays" "deep_array.toml:1" "nest" -- run "$w/deep_array.toml"
deep_value="{$(printf 'a.%.0s' $(seq 1 20000))a = 1}"
expect 2 "--set a 20,000-part inline table" "--set entry.altitude" "nested deeper than 64" -- \
  run "$capsule" --set "entry.altitude=$deep_value"
# An oversize scenario (over 1 MiB, io/input_file.hpp): refused with the limit named.
{
  cat "$capsule"
  head -c 1100000 /dev/zero | tr '\0' '#'
  echo
} >"$w/big.toml"
expect 2 "run a 1.1 MB scenario" "big.toml" "larger than 1 MiB" -- run "$w/big.toml"
# A FIFO is an input like a file (bash's <(...)).
expect 0 "run a scenario through a FIFO" -- run <(cat "$capsule")

# --- Huge values are refused at input, naming the key ----------------------------------------------
expect 2 "drag coefficient 1e200" "drag_coefficient" -- run "$capsule" \
  --set aerodynamics.drag_coefficient=1e200
expect 2 "entry velocity 1e300 m/s" "entry.velocity|velocity" -- run "$capsule" \
  --set "entry.velocity=1e300 m/s"
expect 2 "entry altitude 1e300 m" "altitude" -- run "$capsule" --set "entry.altitude=1e300 m"
expect 2 "deorbit --apogee 1e300nmi" "apogee" -- deorbit --apogee 1e300nmi --perigee 171nmi \
  --entry-altitude 400000ft --flight-path-angle -1.5deg
expect 2 "atmosphere --compare --at 1e300m" "altitude" -- atmosphere --compare --at 1e300m
expect 2 "output step 1e-300 s" "output.step|step" -- run "$capsule" --set "output.step=1e-300 s"
# ORBT.DAT's line 7 is the altitude interval (io/legacy_files.cpp; 1000 ft in the thesis's STS-4).
sed '7s/.*/1E-300/' "$src/examples/legacy/sts4/ORBT.DAT" >"$w/legacy/ORBT.DAT"
expect 2 "legacy interval 1E-300 ft" "ORBT.DAT:7" "interval" "at most 10000000" -- legacy "$w/legacy"
# A Monte Carlo whose every sample fails (50 steps are too few): its statistics are of no landed
# sample, and the summary still has no nan or inf (exit 0: the outcomes are its results).
expect 0 "montecarlo, every sample failing" -- montecarlo "$montecarlo" --samples 4 \
  --set integrator.max_steps=50
grep -Eq "step_failure +4" "$w/out" || fail "the summary does not count 4 step failures: $(cat "$w/out")"
no_nonfinite "$w/out" "montecarlo summary, every sample failing"
expect 0 "montecarlo --json, every sample failing" -- montecarlo "$montecarlo" --samples 4 \
  --set integrator.max_steps=50 --json
/usr/bin/python3 -c 'import json, sys
json.load(open(sys.argv[1]), parse_constant=lambda c: sys.exit("non-finite " + c))' "$w/out" &&
  ok "montecarlo --json, every sample failing: strict JSON" ||
  fail "montecarlo --json, every sample failing: not strict JSON: $(head -c 300 "$w/out")"

# --- Counts: no wrap, no clamp, one rule -----------------------------------------------------------
for bad in -1 0 18446744073709551616 1e3 ''; do
  expect 2 "montecarlo --samples '$bad'" "samples" -- montecarlo "$montecarlo" --samples "$bad"
done
expect 2 "montecarlo --seed -1" "seed" -- montecarlo "$montecarlo" --samples 2 --seed -1
expect 2 "montecarlo --replay -1" "replay" -- montecarlo "$montecarlo" --replay -1

# --- Memory does not grow with the run's length (rows streamed to --out) ---------------------------
# Ballistic capsule at output steps of 10 ms and 4 ms: 35 k and 87 k rows. Kept in memory at the
# ~450 bytes a row measured before streaming (issue 14), the second would need ~23 MB more; the
# streamed run's peak RSS may grow by no more than 8 MB.
# Under AddressSanitizer freed blocks wait in a quarantine (up to 256 MB) before reuse, so a
# streamed run's peak grows with its length there too (+37 MB measured): no quarantine for these
# two runs (a plain build ignores ASAN_OPTIONS).
rss() {
  ASAN_OPTIONS="${ASAN_OPTIONS:-}${ASAN_OPTIONS:+:}quarantine_size_mb=0:thread_local_quarantine_size_kb=0" \
    /usr/bin/time -f '%M' -o "$w/rss" "$reentry" run "$capsule" --set "output.step=$1" \
    --out "$w/long.csv" >/dev/null 2>&1
  tail -n 1 "$w/rss"
}
short=$(rss "0.01 s")
long=$(rss "0.004 s")
growth=$((long - short))
[ "$growth" -lt 8192 ] && ok "peak RSS $short KB -> $long KB for 2.5 times the rows" ||
  fail "peak RSS grew by $growth KB ($short -> $long KB) with the rows"

# --- Nothing left behind ---------------------------------------------------------------------------
left=$(find "$w" -name '.*.??????' -o -name '*.partial' | head -5)
[ -z "$left" ] && ok "no temporary left behind" || fail "temporaries left: $left"

[ "$failures" = 0 ] || {
  echo "test_hardening: $failures failures"
  exit 1
}
echo "test_hardening: all checks passed"
