#!/usr/bin/env bash
# sweep.sh: command-line tests of `olesim sweep` (src/cli/sweep.c) on the short
# two-span line tests/cli/small.yaml with the Newmark integrator (well under a
# second a case): results.csv rows and columns, resume (a rerun skips the done
# cases, a case without its summary is run again), a failing case recorded
# with its error while the others carry on, an interrupted sweep leaving a
# valid results.csv and resuming, --list printing one runnable command per
# case, --collect, --cases CSV, a grid of two --vary, bad command lines, and a
# window longer than a case's run (that case fails unless --allow-short-window).
# Writes only into a temporary directory, removed on exit.  Each check prints
# "ok - NAME" or "FAIL - NAME: details"; the last line is
# "sweep: N passed, M failed" and the exit status is non-zero if any failed.
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT" || exit 1
OLESIM="$ROOT/${OLESIM_BUILD:-build}/olesim"
SMALL=tests/cli/small.yaml
TMP=$(mktemp -d "${TMPDIR:-/tmp}/olesim-sweep.XXXXXX") || exit 1
BG=""
cleanup() { local p; for p in $BG; do kill "$p" 2>/dev/null; done; wait 2>/dev/null; rm -rf "$TMP"; }
trap cleanup EXIT
trap 'exit 130' INT TERM

passed=0; failed=0
ok()   { passed=$((passed + 1)); echo "ok - $1"; }
fail() { failed=$((failed + 1)); echo "FAIL - $1: $2"; }
check() { if [ -z "$2" ]; then ok "$1"; else fail "$1" "${2%; }"; fi; }
has() { case "$1" in *"$2"*) return 0 ;; esac; return 1; }

if [ ! -x "$OLESIM" ]; then
    fail "olesim exists" "$OLESIM not found (run make)"
    echo "sweep: $passed passed, $failed failed"; exit 1
fi

# s ARGS...: olesim sweep; RC, stdout in $TMP/out, stderr in $TMP/err
s() { "$OLESIM" sweep "$@" >"$TMP/out" 2>"$TMP/err"; RC=$?; }
errtxt() { head -n 3 "$TMP/err" | tr '\n' ' ' | cut -c 1-300; }
# field CSV ROW COLUMN: the value in data row ROW (1-based) under header COLUMN (no quoted commas before it)
field() { awk -F, -v r="$2" -v name="$3" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i; next }
    NR == r + 1 { if (c) print $c; exit }' "$1"; }
rows() { echo $(($(wc -l < "$1") - 1)); }
is_num() { [[ "$1" =~ ^-?[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?$ ]]; }
mt() { stat -c %.9Y "$1" 2>/dev/null || stat -c %Y "$1"; }

FAST=(--integrator newmark --set "simulation.window_m=[20, 100]")

# ------------------------------------------------------------------ two cases, rows and columns
D1="$TMP/a"
s "$SMALL" --vary simulation.speed_kmh=150,200 -j 2 "${FAST[@]}" --out "$D1"
R="$D1/results.csv"; p=""
[ "$RC" -eq 0 ] || p+="exit $RC: $(errtxt); "
[ -r "$R" ] || p+="no results.csv; "
if [ -r "$R" ]; then
    [ "$(rows "$R")" -eq 2 ] || p+="$(rows "$R") rows, expected 2; "
    hdr=$(head -n 1 "$R")
    for c in case simulation.speed_kmh status speed_kmh mean_N std_N stat_max_N stat_min_N max_N min_N loss_pct \
             uplift_max_mm wall_s error; do
        has ",$hdr," ",$c," || p+="no column $c; "
    done
    for r in 1 2; do
        [ "$(field "$R" $r status)" = ok ] || p+="row $r status '$(field "$R" $r status)'; "
        is_num "$(field "$R" $r mean_N)" || p+="row $r mean_N '$(field "$R" $r mean_N)'; "
        is_num "$(field "$R" $r wall_s)" || p+="row $r wall_s '$(field "$R" $r wall_s)'; "
    done
    [ "$(field "$R" 1 simulation.speed_kmh)" = 150 ] && [ "$(field "$R" 2 speed_kmh)" = 200 ] || p+="speeds not 150, 200; "
    # the statistics are those of the case's own summary.json
    m=$(grep -o '"mean_N": [-0-9.e+]*' "$D1/case-0002/summary.json" | head -n 1 | sed 's/.*: //')
    [ "$m" = "$(field "$R" 2 mean_N)" ] || p+="row 2 mean_N $(field "$R" 2 mean_N) vs summary $m; "
fi
for f in cases.csv case-0001/summary.json case-0001/command.sh case-0001/exit_code case-0002/stderr.txt; do
    [ -e "$D1/$f" ] || p+="missing $f; "
done
[ -z "$(ls -A "$D1" | grep -i tmp)" ] || p+="temporary files left: $(ls -A "$D1" | grep -i tmp | tr '\n' ' '); "
check "two cases: exit 0, one row each with the summary statistics" "$p"

p=""
[ ! -e "$D1/case-0001/contact.png" ] || p+="plots made (--no-plots expected); "
grep -q -- '--quiet --no-plots' "$D1/case-0001/command.sh" || p+="command.sh: $(cat "$D1/case-0001/command.sh"); "
grep -q -- '--set simulation.speed_kmh=150' "$D1/case-0001/command.sh" || p+="command.sh lacks the case's --set; "
grep -q -- '--integrator newmark' "$D1/case-0001/command.sh" || p+="command.sh lacks the passed-through --integrator; "
check "each case is a run --set KEY=VALUE --out DIR/case-NNNN --quiet --no-plots" "$p"

# ------------------------------------------------------------------ resume
t1=$(mt "$D1/case-0001/summary.json"); t2=$(mt "$D1/case-0002/summary.json")
s "$SMALL" --vary simulation.speed_kmh=150,200 -j 2 "${FAST[@]}" --out "$D1"
p=""
[ "$RC" -eq 0 ] || p+="exit $RC: $(errtxt); "
grep -q "resuming: 2 of 2 cases already done" "$TMP/err" || p+="stderr: $(errtxt); "
[ "$(mt "$D1/case-0001/summary.json")" = "$t1" ] && [ "$(mt "$D1/case-0002/summary.json")" = "$t2" ] || p+="a done case ran again; "
[ "$(rows "$R")" -eq 2 ] && [ "$(field "$R" 2 status)" = ok ] || p+="results.csv after the rerun: $(tr '\n' ' ' < "$R"); "
check "rerun: every case already done is skipped" "$p"

rm -f "$D1/case-0002/summary.json"
s "$SMALL" --vary simulation.speed_kmh=150,200 -j 2 "${FAST[@]}" --out "$D1"
p=""
[ "$RC" -eq 0 ] || p+="exit $RC: $(errtxt); "
grep -q "resuming: 1 of 2" "$TMP/err" || p+="stderr: $(errtxt); "
[ "$(mt "$D1/case-0001/summary.json")" = "$t1" ] || p+="case 1 ran again; "
[ -r "$D1/case-0002/summary.json" ] || p+="case 2 not run again; "
check "rerun: a case without a complete summary.json runs again, the others not" "$p"

# a changed sweep command (another --set) does not reuse the old case folders
s "$SMALL" --vary simulation.speed_kmh=150,200 -j 2 "${FAST[@]}" --set pantographs.0.static_force_N=110 --out "$D1"
p=""
[ "$RC" -eq 0 ] || p+="exit $RC: $(errtxt); "
grep -q "resuming" "$TMP/err" && p+="resumed cases made by another command: $(errtxt); "
m=$(field "$R" 1 mean_N)
awk -v m="$m" 'BEGIN { exit !(m > 105 && m < 115) }' || p+="mean_N $m with a 110 N static force; "
check "rerun with other options: the cases run again" "$p"

# ------------------------------------------------------------------ failing cases
D2="$TMP/b"
s "$SMALL" --vary catenary.droppers.stiffness_N_m=1e5,-1,2e5 -j 2 "${FAST[@]}" --out "$D2"
R="$D2/results.csv"; p=""
[ "$RC" -eq 1 ] || p+="exit $RC (1 expected: a case failed); "
[ -r "$R" ] && [ "$(rows "$R")" -eq 3 ] || p+="rows: $( [ -r "$R" ] && rows "$R"); "
[ "$(field "$R" 1 status)" = ok ] && [ "$(field "$R" 3 status)" = ok ] || p+="the other cases: $(field "$R" 1 status), $(field "$R" 3 status); "
[ "$(field "$R" 2 status)" = failed ] || p+="case 2 status '$(field "$R" 2 status)'; "
line2=$(sed -n 3p "$R")
has "$line2" "catenary.droppers.stiffness_N_m: must be > 0, got -1" || p+="case 2 row: $line2; "
[ "$(cat "$D2/case-0002/exit_code")" = 2 ] || p+="exit_code $(cat "$D2/case-0002/exit_code"); "
check "a failing case is recorded with its error; the others carry on" "$p"

# a case failing in the run itself (not in the model file): the window lies beyond the end of the run
D3="$TMP/c"
s "$SMALL" --vary simulation.end_x_m=110,15 "${FAST[@]}" --out "$D3"
R="$D3/results.csv"; p=""
[ "$RC" -eq 1 ] || p+="exit $RC; "
[ "$(field "$R" 1 status)" = ok ] && [ "$(field "$R" 2 status)" = failed ] || p+="statuses $(field "$R" 1 status), $(field "$R" 2 status); "
has "$(sed -n 3p "$R")" "beyond the end of the run" || p+="row: $(sed -n 3p "$R"); "
check "a run-time failure is recorded with its message" "$p"

s "$SMALL" --vary simulation.end_x_m=110,15 "${FAST[@]}" --out "$D3"
p=""
grep -q "resuming: 1 of 2" "$TMP/err" || p+="stderr: $(errtxt); "
[ "$(field "$R" 2 status)" = failed ] || p+="case 2 status $(field "$R" 2 status); "
check "rerun: a failed case is tried again, the done one skipped" "$p"

# ------------------------------------------------------------------ interrupt
# IDA cases of ~1-3 s each, one at a time: SIGTERM the sweep during the first case
D4="$TMP/d"
ARGS4=("$SMALL" --vary simulation.speed_kmh=120,140,160 -j 1 --set "simulation.window_m=[20, 100]" --out "$D4" --quiet)
"$OLESIM" sweep "${ARGS4[@]}" >"$TMP/int.out" 2>"$TMP/int.err" &
SPID=$!; BG="$SPID"
for _ in $(seq 1 50); do [ -e "$D4/case-0001/stderr.txt" ] && break; sleep 0.1; done
sleep 0.3
kill -TERM "$SPID" 2>/dev/null
wait "$SPID"; RC=$?; BG=""
R="$D4/results.csv"; p=""
[ "$RC" -eq 143 ] || p+="exit $RC (143 expected); "
grep -q "interrupted" "$TMP/int.err" || p+="stderr: $(head -n 2 "$TMP/int.err" | tr '\n' ' '); "
[ -r "$R" ] && [ "$(rows "$R")" -eq 3 ] || p+="results.csv rows: $( [ -r "$R" ] && rows "$R"); "
[ "$(awk -F, 'NR > 1 && $3 != "ok" && $3 != "pending"' "$R" | wc -l)" -eq 0 ] || p+="statuses: $(cut -d, -f3 "$R" | tr '\n' ' '); "
[ "$(field "$R" 3 status)" = pending ] || p+="case 3 status $(field "$R" 3 status); "
sleep 0.2
pgrep -f -- "--out $D4/case-" >/dev/null && p+="a case process outlived the sweep; "
check "SIGTERM: exit 143, the cases stopped, results.csv valid (done and pending rows)" "$p"

"$OLESIM" sweep "${ARGS4[@]}" >"$TMP/out" 2>"$TMP/err"; RC=$?
p=""
[ "$RC" -eq 0 ] || p+="exit $RC: $(errtxt); "
for r in 1 2 3; do [ "$(field "$R" $r status)" = ok ] || p+="row $r $(field "$R" $r status); "; done
check "rerun after the interrupt completes every case" "$p"

# ------------------------------------------------------------------ --list and --collect
D5="$TMP/e"
s "$SMALL" --vary simulation.speed_kmh=150,200 "${FAST[@]}" --out "$D5" --list
p=""
[ "$RC" -eq 0 ] || p+="exit $RC: $(errtxt); "
[ "$(wc -l < "$TMP/out")" -eq 2 ] || p+="$(wc -l < "$TMP/out") lines on stdout; "
grep -q "^cd .* && mkdir -p .*case-0001 && { .*olesim run $SMALL .*--set simulation.speed_kmh=150 .*--out .*case-0001" "$TMP/out" ||
    p+="line 1: $(head -n 1 "$TMP/out"); "
[ ! -e "$D5/case-0001/summary.json" ] || p+="--list ran a case; "
[ -r "$D5/cases.csv" ] || p+="no cases.csv; "
cp "$TMP/out" "$TMP/list.txt"
check "--list prints one command per case and runs nothing" "$p"

(cd / && bash -c "$(sed -n 2p "$TMP/list.txt")")   # run one listed command from elsewhere: self-contained
p=""
[ -r "$D5/case-0002/summary.json" ] || p+="the listed command made no summary.json; "
[ "$(cat "$D5/case-0002/exit_code" 2>/dev/null)" = 0 ] || p+="exit_code '$(cat "$D5/case-0002/exit_code" 2>/dev/null)'; "
check "a listed command runs on its own (from another folder)" "$p"

s --collect "$D5"
R="$D5/results.csv"; p=""
[ "$RC" -eq 0 ] || p+="exit $RC: $(errtxt); "
[ "$(rows "$R")" -eq 2 ] || p+="rows $(rows "$R"); "
[ "$(field "$R" 1 status)" = pending ] && [ "$(field "$R" 2 status)" = ok ] || p+="statuses $(field "$R" 1 status), $(field "$R" 2 status); "
[ "$(field "$R" 2 simulation.speed_kmh)" = 200 ] || p+="inputs not from cases.csv; "
is_num "$(field "$R" 2 std_N)" || p+="std_N '$(field "$R" 2 std_N)'; "
check "--collect gathers the case folders into results.csv (inputs from cases.csv)" "$p"

s "$SMALL" --vary simulation.speed_kmh=150,200 "${FAST[@]}" --out "$D5" --list
p=""
[ "$(wc -l < "$TMP/out")" -eq 1 ] && grep -q "case-0001" "$TMP/out" || p+="stdout: $(tr '\n' ' ' < "$TMP/out"); "
check "--list after some cases ran lists only the others" "$p"

# ------------------------------------------------------------------ grid, --cases
D6="$TMP/f"
printf 'simulation.speed_kmh,pantographs.0.static_force_N\n# a comment\n150,120\n"200",110\n' > "$TMP/cases.csv"
s "$SMALL" --cases "$TMP/cases.csv" --vary catenary.steady_arm.mass_kg=1,2 "${FAST[@]}" --out "$D6" -j 2
R="$D6/results.csv"; p=""
[ "$RC" -eq 0 ] || p+="exit $RC: $(errtxt); "
[ "$(rows "$R")" -eq 4 ] || p+="rows $(rows "$R"); "
got=$(awk -F, 'NR > 1 { printf "%s/%s/%s ", $2, $3, $4 }' "$R")
[ "$got" = "150/120/1 150/120/2 200/110/1 200/110/2 " ] || p+="cases: $got; "
check "--cases CSV times --vary: a grid, the later key varying fastest" "$p"

D7="$TMP/g"
s "$SMALL" --vary simulation.speed_kmh=150:200:25 --vary pantographs.0.static_force_N=100,120 "${FAST[@]}" --out "$D7" --list
p=""
[ "$(wc -l < "$TMP/out")" -eq 6 ] || p+="$(wc -l < "$TMP/out") commands, 6 expected; "
head -n 2 "$TMP/out" | tail -n 1 | grep -q "speed_kmh=150 .*static_force_N=120" || p+="line 2: $(sed -n 2p "$TMP/out"); "
sed -n 6p "$TMP/out" | grep -q "speed_kmh=200 .*static_force_N=120" || p+="line 6: $(sed -n 6p "$TMP/out"); "
check "two --vary make a grid; FROM:TO:STEP includes TO" "$p"

# ------------------------------------------------------------------ bad command lines
p=""
s "$SMALL" --vary simulation.speeed_kmh=150,200 --out "$TMP/h"
[ "$RC" -eq 2 ] && grep -q "unknown key (did you mean 'speed_kmh'?)" "$TMP/err" || p+="typo: exit $RC: $(errtxt); "
[ ! -e "$TMP/h/case-0001" ] || p+="typo: case folders made; "
s "$SMALL" --vary simulation.speed_kmh=200:100:25 --out "$TMP/h"
[ "$RC" -eq 2 ] && grep -q "STEP must be nonzero" "$TMP/err" || p+="backward range: exit $RC: $(errtxt); "
s "$SMALL" --vary simulation.speed_kmh --out "$TMP/h"
[ "$RC" -eq 2 ] && grep -q "expected KEY=FROM:TO:STEP" "$TMP/err" || p+="no '=': exit $RC: $(errtxt); "
s "$SMALL" --out "$TMP/h"
[ "$RC" -eq 2 ] && grep -q "nothing to vary" "$TMP/err" || p+="no --vary: exit $RC: $(errtxt); "
s "$SMALL" --vary simulation.speed_kmh=150 -j 0
[ "$RC" -eq 2 ] && grep -q -- "-j must be" "$TMP/err" || p+="-j 0: exit $RC: $(errtxt); "
s "$SMALL" --vary simulation.speed_kmh=150 --bogus
[ "$RC" -eq 2 ] && grep -q "unknown option '--bogus'" "$TMP/err" || p+="--bogus: exit $RC: $(errtxt); "
s --collect "$TMP/nothing-here"
[ "$RC" -eq 2 ] || p+="--collect of a missing folder: exit $RC; "
s models/does_not_exist.yaml --vary simulation.speed_kmh=150 --out "$TMP/h"
[ "$RC" -eq 2 ] && grep -q "does_not_exist.yaml" "$TMP/err" || p+="missing model: exit $RC: $(errtxt); "
check "bad command lines: exit 2 with a message, before any case runs" "$p"

# ------------------------------------------------------------------ a window longer than the runs
D9="$TMP/short"
s "$SMALL" --vary simulation.end_x_m=60,100 -j 2 "${FAST[@]}" --out "$D9"
R="$D9/results.csv"; p=""
[ "$(field "$R" 1 status)" != ok ] || p+="the case ending at 60 m ran with window [20, 100] m; "
[ "$(field "$R" 2 status)" = ok ] || p+="the case ending at 100 m: $(field "$R" 2 status); "
check "sweep: a case whose run does not cover the window fails, the others run" "$p"
s "$SMALL" --vary simulation.end_x_m=60,100 -j 2 "${FAST[@]}" --allow-short-window --out "$TMP/short2"
R="$TMP/short2/results.csv"
check "sweep --allow-short-window: passed to every case (both run)" \
    "$([ "$(field "$R" 1 status)" = ok ] && [ "$(field "$R" 2 status)" = ok ] || echo "exit $RC: $(tr '\n' ' ' < "$R" | cut -c 1-300)")"

echo "sweep: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
