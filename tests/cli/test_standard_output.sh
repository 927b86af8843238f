#!/usr/bin/env bash
# `-` is standard output for every option that names an output file (issue 15, "Small things"),
# the binary figures of `plot`, `compare` and `run --plot` among them; whatever else the command
# prints (its summary) then goes to standard error, so that what a pipe receives is the file
# whole. Two outputs on standard output, or one beside --json, are refused (exit 2), and a figure
# is not written to a terminal.
# References: a PNG file starts with the signature 89 50 4E 47 0D 0A 1A 0A and ends with its IEND
# chunk, length 0, type "IEND", CRC AE 42 60 82 (PNG, ISO/IEC 15948:2004, 5.2 and 11.2.5); an SVG
# document's root element is <svg> (SVG 1.1, 5.1); a trajectory CSV row has as many fields as its
# header (docs/trajectory.md).
# Usage: test_standard_output.sh REENTRY_BINARY SOURCE_DIR
set -uo pipefail
reentry=$1
src=$2
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}
scenario=$src/examples/ballistic-capsule.toml

# is_png FILE: the file is one PNG, signature first and IEND last (nothing before or after it).
is_png() {
  [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] &&
    [ "$(tail -c 12 "$1" | od -An -tx1 | tr -d ' \n')" = 0000000049454e44ae426082 ]
}

"$reentry" run "$scenario" --out "$w/run.csv" >/dev/null || fail "run --out run.csv failed"

# The figures and reports are drawn by the Python package reentry_plot, which a build without
# Python (the sanitizer build: -DREENTRY_PYTHON=OFF) does not have: their checks are skipped
# there, saying so (python/ tests and the regular build run them).
plotting=true
if ! "$reentry" plot "$w/run.csv" -o "$w/probe.png" >/dev/null 2>"$w/probe.err" &&
  grep -Eq "reentry_plot was not found|No module named .?reentry_plot" "$w/probe.err"; then
  plotting=false
  echo "skip: no reentry_plot beside this build; the figure and report checks are not run"
fi

if $plotting; then
# plot -o -: the PNG on stdout, nothing on stderr.
if "$reentry" plot "$w/run.csv" -o - >"$w/plot.png" 2>"$w/err" && is_png "$w/plot.png" &&
  [ ! -s "$w/err" ]; then
  echo "ok   plot -o -: one PNG of $(wc -c <"$w/plot.png") bytes on stdout"
else
  fail "plot -o -: not one PNG on stdout (stderr: $(cat "$w/err"))"
fi
# --format svg: an SVG document.
if "$reentry" plot "$w/run.csv" -o - --format svg >"$w/plot.svg" 2>"$w/err" &&
  grep -q '<svg' "$w/plot.svg" && tail -c 200 "$w/plot.svg" | grep -q '</svg>'; then
  echo "ok   plot -o - --format svg: an SVG document on stdout"
else
  fail "plot -o - --format svg: no SVG document on stdout (stderr: $(cat "$w/err"))"
fi

# compare -o -: the PNG on stdout, the text (RMS 0 of a file against itself) on stderr.
if "$reentry" compare "$w/run.csv" "$w/run.csv" -o - >"$w/compare.png" 2>"$w/err" &&
  is_png "$w/compare.png" && grep -q '^  RMS difference  0 m/s$' "$w/err"; then
  echo "ok   compare -o -: the PNG on stdout, the result on stderr"
else
  fail "compare -o -: stdout is not one PNG or the result is not on stderr ($(cat "$w/err"))"
fi

# run --plot -: the PNG alone on stdout, the summary on stderr.
if "$reentry" run "$scenario" --plot - >"$w/run.png" 2>"$w/err" && is_png "$w/run.png" &&
  grep -q '^Ballistic capsule' "$w/err"; then
  echo "ok   run --plot -: the PNG on stdout, the summary on stderr"
else
  fail "run --plot -: stdout is not one PNG or the summary is not on stderr"
fi
fi

# run --out -: the CSV alone on stdout (the same rows as --out FILE), the summary on stderr.
if "$reentry" run "$scenario" --out - >"$w/stdout.csv" 2>"$w/err" &&
  cmp -s "$w/stdout.csv" "$w/run.csv" && grep -q 'rows written to -$' "$w/err"; then
  echo "ok   run --out -: stdout is the CSV of --out FILE, byte for byte"
else
  fail "run --out -: stdout differs from the CSV of --out FILE, or the summary is not on stderr"
fi

# montecarlo -o -: the CSV alone on stdout (a header and one row per sample, every row as many
# fields as the header), the summary on stderr.
mc=$src/examples/freeflyer-montecarlo.toml
if "$reentry" montecarlo "$mc" --samples 4 --seed 3 -o - >"$w/mc.csv" 2>"$w/err" &&
  [ "$(wc -l <"$w/mc.csv")" = 5 ] &&
  [ "$(awk -F, '{print NF}' "$w/mc.csv" | sort -u | wc -l)" = 1 ] &&
  grep -q '^Monte Carlo of' "$w/err"; then
  echo "ok   montecarlo -o -: the CSV alone on stdout, the summary on stderr"
else
  fail "montecarlo -o -: stdout is not the CSV alone, or the summary is not on stderr"
fi

if $plotting; then
# A report to stdout: one HTML document (HTML's doctype first, its </html> last), the line about
# it on stderr; the same for the Monte Carlo's, the sweep's and the corridor's reports.
is_html() {
  [ "$(head -c 15 "$1")" = "<!DOCTYPE html>" ] && [ "$(tail -c 8 "$1" | tr -d '\n')" = "</html>" ]
}
for words in "report $scenario -o -" "montecarlo $mc --samples 4 --report -" \
  "sweep $src/examples/freeflyer-3deg.toml --vary entry.flight_path_angle=-2deg:-3deg:1deg --report -" \
  "corridor $src/examples/freeflyer-3deg.toml --vary entry.flight_path_angle --max-load 4g --points 5 --report -"; do
  # shellcheck disable=SC2086
  if "$reentry" $words >"$w/page.html" 2>"$w/err" && is_html "$w/page.html" && [ -s "$w/err" ]; then
    echo "ok   ${words%% *} ... -: one HTML document on stdout"
  else
    fail "$words: stdout is not one HTML document ($(head -c 200 "$w/err"))"
  fi
done
fi

# expect_error WORDS... -- MESSAGE: exit 2, stderr exactly MESSAGE, nothing on stdout.
expect_error() {
  local args=()
  while [ "$1" != "--" ]; do
    args+=("$1")
    shift
  done
  local rc=0
  "$reentry" "${args[@]}" >"$w/out" 2>"$w/err" || rc=$?
  if [ "$rc" = 2 ] && [ "$(cat "$w/err")" = "$2" ] && [ ! -s "$w/out" ]; then
    echo "ok   ${args[*]}: $2"
  else
    fail "${args[*]}: exit $rc, stderr '$(cat "$w/err")', expected exit 2 and '$2'"
  fi
}
expect_error run "$scenario" --out - --plot - -- \
  "reentry: error: run: --out - and --plot - both write to standard output; give one of them a file name"
expect_error run "$scenario" --track - --json -- \
  "reentry: error: run: --json and --track - both write to standard output; give --track a file name, or leave out --json (the summary then goes to standard error)"
expect_error montecarlo "$mc" --samples 4 -o - --json -- \
  "reentry: error: montecarlo: --json and --out - both write to standard output; give --out a file name, or leave out --json (the summary then goes to standard error)"
expect_error montecarlo "$mc" --samples 4 -o - --track - -- \
  "reentry: error: montecarlo: --out - and --track - both write to standard output; give one of them a file name"
expect_error corridor "$src/examples/freeflyer-3deg.toml" --vary entry.flight_path_angle --max-load 4g \
  --report - --json -- \
  "reentry: error: corridor: --json and --report - both write to standard output; give --report a file name, or leave out --json (the summary then goes to standard error)"
expect_error montecarlo "$mc" --samples 4 -o - --report "$w/mc.html" -- \
  "reentry: error: --report reads the samples' rows back from their file: with --out - they go to standard output instead; give --out a file name, or leave it out"
# Two outputs into one file (the second would replace the first), also through another spelling.
expect_error run "$scenario" --out "$w/same.svg" --plot "$w/./same.svg" -- \
  "reentry: error: --out $w/same.svg and --plot $w/./same.svg are the same file; give each output a file of its own"
# A report or figure drawn at the end of the work into a folder that is not there, or onto a
# folder: refused before the work (the corridor's table and the Monte Carlo's rows came first).
expect_error corridor "$src/examples/freeflyer-3deg.toml" --vary entry.flight_path_angle --points 3 \
  --report "$w/none/c.html" -- \
  "reentry: error: --report $w/none/c.html: the folder $w/none does not exist; make it first, or give another path"
expect_error montecarlo "$mc" --samples 4 -o "$w/early.csv" --report "$w" -- \
  "reentry: error: --report $w is a folder; give a file name in it"
[ -e "$w/early.csv" ] && fail "montecarlo --report onto a folder wrote its rows first"
expect_error sweep "$scenario" --vary "entry.flight_path_angle=-2deg:-3deg:1deg" --report "$w/none/s.html" -- \
  "reentry: error: --report $w/none/s.html: the folder $w/none does not exist; make it first, or give another path"
expect_error run "$scenario" --plot "$w/none/p.png" -- \
  "reentry: error: --plot $w/none/p.png: the folder $w/none does not exist; make it first, or give another path"

if $plotting; then
# --format is for -o -: with a file name it must agree with the name.
expect_error plot "$w/run.csv" -o "$w/sheet.png" --format svg -- \
  "reentry: error: --format svg with -o $w/sheet.png: the file name says png; --format is for -o - (standard output)"
# A folder that does not exist: one line, no traceback.
expect_error plot "$w/run.csv" -o "$w/none/sheet.png" -- \
  "reentry: error: cannot write the figure $w/none/sheet.png: No such file or directory"
expect_error report "$scenario" -o "$w/none/r.html" -- \
  "reentry: error: -o $w/none/r.html: the folder $w/none does not exist; make it first, or give another path"
expect_error compare "$w/run.csv" "$w/run.csv" -o - --json -- \
  "reentry: error: --json and -o - both write to standard output; give the figure a file name, or leave out --json (the text then goes to standard error)"
expect_error plot "$w/run.csv" -o "$w/sheet.txt" -- \
  "reentry: error: -o $w/sheet.txt: expected a file name ending in .png or .svg (or - for standard output)"
fi

if $plotting; then
# A figure is not written to a terminal: script(1) gives the command a pseudo-terminal of its own.
if command -v script >/dev/null; then
  script -qec "'$reentry' plot '$w/run.csv' -o -" /dev/null >"$w/tty" 2>&1
  if grep -q 'standard output is a terminal' "$w/tty" && ! grep -q PNG "$w/tty"; then
    echo "ok   plot -o - on a terminal: refused"
  else
    fail "plot -o - on a terminal: $(head -c 300 "$w/tty")"
  fi
fi
fi

[ "$failures" = 0 ] || {
  echo "test_standard_output: $failures failures"
  exit 1
}
echo "test_standard_output: all checks passed"
