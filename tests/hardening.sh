#!/usr/bin/env bash
# hardening.sh: issue 7's failure handling, from the command line.  A speed at
# or above 70 % of the contact wire's wave speed warns but runs (exit 0);
# numerical failure (IDA giving up, a non-finite or diverged solution, a dropper
# needing compression in the static solution, a non-finite static state) exits 3
# naming the time, the position along the line and the quantity; a run that ends
# outside the line or before the analysis window, and one too large for the
# machine's memory, exit 2 before starting; a failed run leaves no summary.json
# (the mark of a complete output folder), not even an earlier run's.  A window
# the run does not cover whole exits 2 before the run (naming which end) unless
# --allow-short-window; a plot that cannot be written (gnuplot failing, or
# leaving a file cut short as on a full disk: OLESIM_GNUPLOT) exits 4 with no
# partial or stale plot and the CSV files and summary.json complete.
# Runs ${OLESIM_BUILD:-build}/olesim from the repository root, writes only into
# a temporary directory.  Last line: "hardening: N passed, M failed".
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT" || exit 1
OLESIM="$ROOT/${OLESIM_BUILD:-build}/olesim"
SMALL=tests/cli/small.yaml     # 2 spans of 60 m, window [20, 100] m
TMP=$(mktemp -d "${TMPDIR:-/tmp}/olesim-hard.XXXXXX") || exit 1
trap 'mountpoint -q "$TMP/full" 2>/dev/null && umount "$TMP/full"; rm -rf "$TMP"' EXIT
passed=0; failed=0
ok()   { passed=$((passed + 1)); echo "ok - $1"; }
fail() { failed=$((failed + 1)); echo "FAIL - $1: $2"; }
check() { if [ -z "$2" ]; then ok "$1"; else fail "$1" "${2%; }"; fi; }
# x ARGS...: run olesim; RC, stdout in $TMP/out, stderr in $TMP/err
x() { timeout 600 "$OLESIM" "$@" > "$TMP/out" 2> "$TMP/err"; RC=$?; }
err1() { tr '\n' ' ' < "$TMP/err" | cut -c 1-300; }
has() { grep -qF -- "$1" "$TMP/err"; }
# want NAME RC SUBSTRING...: the exit code and every substring in stderr
want() {
    local name=$1 rc=$2 p=""; shift 2
    [ "$RC" = "$rc" ] || p="exit $RC, not $rc; "
    for s in "$@"; do has "$s" || p="$p'$s' not in the message; "; done
    [ -n "$p" ] && p="$p(stderr: $(err1))"
    check "$name" "$p"
}
if [ ! -x "$OLESIM" ]; then
    fail "olesim built" "$OLESIM not found (make)"; echo "hardening: $passed passed, $failed failed"; exit 1
fi
FAST=(--set simulation.element_max_m=0.5 --no-plots)

# ---- speed: 70 % of the wave speed sqrt(20000 / 1.35) = 121.7 m/s is 306.7 km/h
x run "$SMALL" "${FAST[@]}" --speed 310 --out "$TMP/w310"
want "310 km/h (71 % of the wave speed): a warning, exit 0" 0 "warning: 310 km/h is 71 % of the contact wire's wave speed (121.7 m/s)" "below 70 %"
check "310 km/h: the run completes (summary.json)" "$([ -f "$TMP/w310/summary.json" ] || echo missing)"
x run "$SMALL" "${FAST[@]}" --speed 300 --out "$TMP/w300"
check "300 km/h (68 %): no warning" "$([ $RC -eq 0 ] || echo "exit $RC"; has warning && echo "warned: $(err1)")"

# ---- numerical failure: exit 3, time, position, quantity; no summary.json left behind
mkdir -p "$TMP/stale"
echo '{ "stale": true }' > "$TMP/stale/summary.json"
x run "$SMALL" "${FAST[@]}" --set simulation.rtol=1e-14 --set simulation.atol_m=1e-300 --out "$TMP/stale"
want "IDA gives up (rtol 1e-14, atol 1e-300 m): exit 3 with time, position, force" 3 "IDA failed at t = " "pantograph at x = " "contact force" "IDA_CONV_FAIL"
check "IDA failure into a folder of an earlier run: its summary.json is removed" \
    "$([ -e "$TMP/stale/summary.json" ] && echo "still there: $(cat "$TMP/stale/summary.json")")"
x run "$SMALL" "${FAST[@]}" --integrator newmark --set pantographs.0.contact_stiffness_N_m=1e300 --out "$TMP/nf"
want "Newmark, contact stiffness 1e300 N/m: non-finite state, exit 3" 3 "Newmark: non-finite catenary displacement" "at t = 0.001000 s" "pantograph 0 at x = "
check "Newmark non-finite: no summary.json" "$([ -e "$TMP/nf/summary.json" ] && echo present)"
x run "$SMALL" "${FAST[@]}" --integrator newmark --set 'pantographs.0.masses_kg=[1e-300, 15]' --out "$TMP/dv"
want "Newmark, head mass 1e-300 kg: a diverged (finite) solution, exit 3" 3 "the solution diverged at t = " "pantograph 0 at x = " "contact force"
check "diverged run: no summary.json" "$([ -e "$TMP/dv/summary.json" ] && echo present)"
x run "$SMALL" "${FAST[@]}" --out "$TMP/stale"
check "a good run into the same folder afterwards: exit 0, summary.json" \
    "$([ $RC -eq 0 ] || echo "exit $RC: $(err1)"; grep -q '"olesim_version"' "$TMP/stale/summary.json" 2>/dev/null || echo 'no summary')"

# ---- static equilibrium
x run "$SMALL" "${FAST[@]}" --set 'catenary.spans.0.presag_mm=[0, 0, 1000, 0, 0]' --out "$TMP/comp"
want "1 m pre-sag at mid-span: a dropper needs compression, exit 3 naming it" 3 \
    "static equilibrium: dropper 3 of span 1 (x = 30.000 m) would need a compression of" "N to hold the designed profile" "(2 dropper(s) in all)"
check "compression: nothing written" "$([ -e "$TMP/comp" ] && echo "folder made")"
x static "$SMALL" --set 'catenary.spans.0.presag_mm=[0, 0, 1000, 0, 0]'
want "static command, same model: exit 3" 3 "dropper 3 of span 1 (x = 30.000 m)"
x run "$SMALL" "${FAST[@]}" --set catenary.mast_height_m=1e308 --out "$TMP/inf"
want "mast heights of 1e308 m: a non-finite static state, exit 3" 3 "static equilibrium: non-finite" "x = "

# ---- the line's ends and the window: input errors (exit 2) before the run
x run "$SMALL" "${FAST[@]}" --set simulation.end_x_m=130 --out "$TMP/end"
want "end_x_m beyond the line (130 m of 120 m): exit 2" 2 "simulation.end_x_m: must be > 0 and <= 120"
P1='{masses_kg: [7.2, 15], stiffness_N_m: [4200, 50], damping_Ns_m: [10, 90], static_force_N: 120, contact_stiffness_N_m: 50000'
x run "$SMALL" "${FAST[@]}" --set "pantographs=[$P1}, $P1, offset_m: 110}]" --out "$TMP/trail"
want "a trailing pantograph 110 m behind ends its run before the window: exit 2 before the run" 2 \
    "pantograph 1 (110 m behind the first) ends the run at 10 m, before the analysis window starts (20 m)"
check "trailing pantograph: nothing written" "$([ -e "$TMP/trail/summary.json" ] && echo present)"
x run "$SMALL" "${FAST[@]}" --set "pantographs=[$P1}, $P1, offset_m: 130}]" --out "$TMP/trail"
want "a pantograph spacing longer than the line: exit 2 naming the field" 2 "pantographs[1].offset_m: must be >= 0 and < 120 (shorter than the line)"

# ---- limits: more memory than the machine has, refused before anything is built
x info "$SMALL" --set catenary.spans.0.repeat=100000
want "100000 spans (48 M mesh nodes): exit 2, memory named" 2 "the model would need about" "GB of memory, the machine has" "mesh nodes"
x run "$SMALL" --set catenary.spans.0.repeat=100 --set simulation.sample_hz=1e6 --no-plots --out "$TMP/mem"
want "sample_hz 1e6 over 100 spans (86 M samples): exit 2 before the run" 2 "the run would need about" "output samples"
check "memory: nothing written" "$([ -e "$TMP/mem/summary.json" ] && echo present)"
x run "$SMALL" "${FAST[@]}" --speed 1e-300 --out "$TMP/slow"
want "a speed of 1e-300 km/h: exit 2, not a crash" 2 "memory"

# ---- a window the run does not cover whole: refused before the run (exit 2, naming the end) unless asked
x run "$SMALL" "${FAST[@]}" --integrator newmark --set simulation.end_x_m=60 --out "$TMP/wend"
want "window [20, 100] m, run ending at 60 m: exit 2 naming the window's end" 2 \
    "the end of the analysis window (100 m) lies beyond the end of pantograph 0's run (60 m)" "--allow-short-window"
check "short window (end): nothing written" "$([ -e "$TMP/wend/summary.json" ] && echo present)"
x run "$SMALL" "${FAST[@]}" --integrator newmark --set simulation.start_x_m=30 --out "$TMP/wstart"
want "window [20, 100] m, run starting at 30 m: exit 2 naming the window's start" 2 \
    "the start of the analysis window (20 m) lies before the start of pantograph 0's run (30 m)" "--allow-short-window"
x run "$SMALL" "${FAST[@]}" --integrator newmark --set simulation.end_x_m=60 --allow-short-window --out "$TMP/wshort"
check "--allow-short-window: the run over [0, 60] m with window [20, 100] m completes" \
    "$([ $RC -eq 0 ] || echo "exit $RC: $(err1)"; [ -f "$TMP/wshort/summary.json" ] || echo "no summary.json")"
x run "$SMALL" "${FAST[@]}" --integrator newmark --set simulation.end_x_m=10 --allow-short-window --out "$TMP/wnone"
want "--allow-short-window, run ending (10 m) before the window starts (20 m): still exit 2" 2 "beyond the end of the run"

# ---- plots that cannot be written: exit 4, no partial or stale plot, the rest of the folder complete
REALGP=$(command -v gnuplot)
PLOTRUN=(run "$SMALL" --set simulation.element_max_m=0.5 --integrator newmark --quiet)
folder_ok() {   # DIR: summary.json parses, the CSV files are there, no temporary file
    local d=$1 p="" f
    for f in summary.json contact.csv supports.csv geometry.csv events.csv; do [ -s "$d/$f" ] || p+="$f missing; "; done
    python3 -c 'import json,sys; json.load(open(sys.argv[1]))' "$d/summary.json" 2>/dev/null || p+="summary.json does not parse; "
    [ -z "$(find "$d" -name '*.tmp*')" ] || p+="temporary files left: $(find "$d" -name '*.tmp*' | tr '\n' ' '); "
    echo "$p"
}
if [ -n "$REALGP" ]; then
    # a gnuplot that leaves force_window.svg cut short and exits 0, as on a full file system
    {
        echo '#!/bin/sh'
        echo "\"$REALGP\" \"\$@\"; rc=\$?"
        echo "for f in \"$TMP/ptrunc\"/.plot.force_window.svg.tmp.*; do [ -f \"\$f\" ] && truncate -s 200 \"\$f\"; done"
        echo 'exit $rc'
    } > "$TMP/gp-trunc"
    # a gnuplot that answers the terminal query and fails every plot
    {
        echo '#!/bin/sh'
        echo "[ \"\$*\" = \"-e set terminal\" ] && exec \"$REALGP\" \"\$@\""
        echo 'echo "gnuplot: cannot write" >&2; exit 1'
    } > "$TMP/gp-fail"
    chmod +x "$TMP/gp-trunc" "$TMP/gp-fail"
    mkdir -p "$TMP/ptrunc" && echo stale > "$TMP/ptrunc/histogram.png"     # a plot of an earlier run
    OLESIM_GNUPLOT="$TMP/gp-trunc" x "${PLOTRUN[@]}" --out "$TMP/ptrunc"
    want "gnuplot leaves force_window.svg cut short (full disk): exit 4" 4 "incomplete force_window.svg" "plots not written"
    p=$(folder_ok "$TMP/ptrunc")
    [ -e "$TMP/ptrunc/force_window.svg" ] && p+="the truncated force_window.svg is there; "
    [ -e "$TMP/ptrunc/histogram.png" ] && p+="the earlier run's histogram.png is still there; "
    for f in force_position.png force_position.svg force_window.png; do
        [ -s "$TMP/ptrunc/$f" ] || p+="$f (written before the failure) missing; "; done
    check "cut-short plot: no partial or stale plot; CSV files, summary.json and the plots before it complete" "$p"
    OLESIM_GNUPLOT="$TMP/gp-fail" x "${PLOTRUN[@]}" --out "$TMP/pfail"
    want "gnuplot failing on every plot: exit 4" 4 "gnuplot failed on force_position.png" "plots not written"
    p=$(folder_ok "$TMP/pfail")
    [ -z "$(ls "$TMP/pfail" | grep -E '\.(png|svg)$')" ] || p+="plot files present: $(ls "$TMP/pfail" | tr '\n' ' ')"
    check "failing gnuplot: no plot file; CSV files and summary.json complete" "$p"
    OLESIM_GNUPLOT="$TMP/gp-fail" x compare "$SMALL" --set simulation.element_max_m=0.5 --integrator newmark \
        --modes 10 --quiet --out "$TMP/cmp"
    want "compare, gnuplot failing: exit 4" 4 "compare: $TMP/cmp: plot not written"
    check "compare, gnuplot failing: its tables written, no plot or partial plot" \
        "$([ -s "$TMP/cmp/compare.csv" ] && [ -s "$TMP/cmp/compare.md" ] || echo "tables missing"; ls -A "$TMP/cmp" | grep -E 'png|svg|tmp|\.gp')"
    # a real full file system: a tmpfs big enough for the CSV files and half the plots
    MNT="$TMP/full"; mkdir -p "$MNT"
    if mount -t tmpfs -o size=4m tmpfs "$MNT" 2>/dev/null; then
        x "${PLOTRUN[@]}" --out "$TMP/pref"      # the same run on the ordinary disk: the sizes
        csv_kb=$(du -sk --apparent-size "$TMP"/pref/*.csv "$TMP/pref/summary.json" | awk '{ s += $1 } END { print s }')
        plot_kb=$(du -sk --apparent-size "$TMP"/pref/*.png "$TMP"/pref/*.svg | awk '{ s += $1 } END { print s }')
        umount "$MNT"
        mount -t tmpfs -o size=$(( csv_kb + 64 + plot_kb / 2 ))k tmpfs "$MNT"
        x "${PLOTRUN[@]}" --out "$MNT/r"
        want "plots on a file system with room for half of them: exit 4" 4 "(file system full?)" "plots not written"
        p=$(folder_ok "$MNT/r")
        for f in contact.csv supports.csv events.csv geometry.csv; do cmp -s "$MNT/r/$f" "$TMP/pref/$f" || p+="$f differs from the run on the ordinary disk; "; done
        for f in "$MNT"/r/*.png; do [ -e "$f" ] || continue
            [ "$(tail -c 8 "$f" | od -An -tx1 | tr -d ' \n')" = 49454e44ae426082 ] || p+="$(basename "$f") incomplete; "; done
        for f in "$MNT"/r/*.svg; do [ -e "$f" ] || continue; tail -c 64 "$f" | grep -q '</svg>' || p+="$(basename "$f") incomplete; "; done
        check "full file system: CSV files as on the ordinary disk, summary.json whole, every plot left complete" "$p"
        umount "$MNT"
    else
        echo "skip - full file system test: mount -t tmpfs is not permitted here (the gnuplot fakes above cover it)"
    fi
    OLESIM_DATADIR="$TMP/nowhere" x "${PLOTRUN[@]}" --out "$TMP/pnone"
    want "OLESIM_DATADIR without the plot script: exit 4 naming it" 4 "no plot script at $TMP/nowhere/scripts/plot-run.sh"
    OLESIM_DATADIR="$ROOT" x "${PLOTRUN[@]}" --out "$TMP/pdata"
    check "OLESIM_DATADIR=the checkout: the run's plots written" \
        "$([ $RC -eq 0 ] || echo "exit $RC: $(err1)"; for p in force_position force_window uplift_240 histogram head_position; do for e in png svg; do [ -s "$TMP/pdata/$p.$e" ] || echo "no $p.$e"; done; done)"
else
    fail "plot failure tests" "gnuplot not installed"
fi

echo "hardening: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
