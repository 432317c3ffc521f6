#!/usr/bin/env bash
# valgrind.sh: valgrind memcheck on short simulations of the reference model
# (20 m of travel, 0.5 m elements): no memory error and no definite or
# indirect leak, with IDA and with Newmark.  Then the allocation count of two
# runs of different length (20 m and 40 m) must be equal for each integrator:
# nothing is allocated inside the time loop (also on component modes).  Those runs use the Butterworth
# filter, as FFTW's planner allocates according to the record length, once,
# after the time loop.  Then a short route run with each integrator (a section joining).
# Runs ${OLESIM_BUILD:-build}/olesim from the repository
# root; the last line is "valgrind: N passed, M failed".
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT" || exit 1
OLESIM="$ROOT/${OLESIM_BUILD:-build}/olesim"
TMP=$(mktemp -d "${TMPDIR:-/tmp}/olesim-vg.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT
passed=0; failed=0
ok()   { passed=$((passed + 1)); echo "ok - $1"; }
fail() { failed=$((failed + 1)); echo "FAIL - $1: $2"; }
if ! command -v valgrind > /dev/null; then
    fail "valgrind installed" "valgrind not found (apt-get install valgrind)"
    echo "valgrind: $passed passed, $failed failed"; exit 1
fi
if [ ! -x "$OLESIM" ]; then
    fail "olesim built" "$OLESIM not found (make)"
    echo "valgrind: $passed passed, $failed failed"; exit 1
fi
VG=(valgrind --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect)
# vg NAME END_M INTEGRATOR [--set ...]: memcheck run; prints the allocation count
vg() {
    local name=$1 end=$2 integ=$3; shift 3
    "${VG[@]}" "$OLESIM" run models/en50318_2002.yaml --set simulation.end_x_m="$end" \
        --set 'simulation.window_m=[5,15]' --set simulation.element_max_m=0.5 --integrator "$integ" "$@" \
        --no-plots --quiet --out "$TMP/out-$name" > "$TMP/$name.log" 2>&1
    local rc=$?
    local allocs; allocs=$(sed -nE 's/.*total heap usage: ([0-9,]+) allocs.*/\1/p' "$TMP/$name.log" | tr -d ,)
    local errs; errs=$(sed -nE 's/.*ERROR SUMMARY: ([0-9]+) errors.*/\1/p' "$TMP/$name.log")
    local lost; lost=$(grep -E 'definitely lost|indirectly lost' "$TMP/$name.log" | sed -E 's/.*(definitely|indirectly) lost: /\1 /' | tr '\n' ' ')
    if [ $rc -eq 0 ] && [ "$errs" = 0 ] && [ -f "$TMP/out-$name/summary.json" ]; then
        ok "memcheck $name: exit 0, 0 errors, ${lost:-no leak}, $allocs allocations"
    else
        fail "memcheck $name" "exit $rc, ${errs:-?} errors, ${lost:-}; $(grep -E '^==[0-9]+== (Invalid|Conditional|Use of|[0-9,]+ bytes in)' "$TMP/$name.log" | head -n 5 | tr '\n' ' ')"
        grep -E '^==[0-9]+==' "$TMP/$name.log" | head -n 60
    fi
    echo "$allocs" > "$TMP/$name.allocs"
}
vg ida-fft 20 ida
vg newmark-fft 20 newmark
for integ in ida newmark; do
    vg "$integ-20" 20 "$integ" --set simulation.filter=butterworth
    vg "$integ-40" 40 "$integ" --set simulation.filter=butterworth
    a=$(cat "$TMP/$integ-20.allocs"); b=$(cat "$TMP/$integ-40.allocs")
    if [ -n "$a" ] && [ "$a" = "$b" ]; then ok "$integ: $a allocations for 20 m and for 40 m of travel: none in the time loop"
    else fail "$integ: allocations in the time loop" "$a allocations for 20 m, $b for 40 m"; fi
done
# component modes (each span's modes up to 120 Hz, computed: no cache): Newmark with its allocation count, and IDA
CMS=(--reduction cms --fmax 120 --no-modes-cache)
vg cms-newmark-20 20 newmark --set simulation.filter=butterworth "${CMS[@]}"
vg cms-newmark-40 40 newmark --set simulation.filter=butterworth "${CMS[@]}"
a=$(cat "$TMP/cms-newmark-20.allocs"); b=$(cat "$TMP/cms-newmark-40.allocs")
if [ -n "$a" ] && [ "$a" = "$b" ]; then ok "cms newmark: $a allocations for 20 m and for 40 m of travel: none in the time loop"
else fail "cms newmark: allocations in the time loop" "$a allocations for 20 m, $b for 40 m"; fi
vg cms-ida 20 ida "${CMS[@]}"
# a route: 60 m across the first overlap of models/route_3sections.yaml, so that a section joins
# (and, with IDA, the integrator restarts) and the first section's record goes to the writer
for integ in newmark ida; do
    "${VG[@]}" "$OLESIM" run models/route_3sections.yaml --set simulation.start_x_m=340 --set simulation.end_x_m=400 \
        --set 'simulation.window_m=[350,390]' --set simulation.element_max_m=0.5 --integrator "$integ" \
        --no-plots --quiet --out "$TMP/out-route-$integ" > "$TMP/route-$integ.log" 2>&1
    rc=$?
    errs=$(sed -nE 's/.*ERROR SUMMARY: ([0-9]+) errors.*/\1/p' "$TMP/route-$integ.log")
    if [ $rc -eq 0 ] && [ "$errs" = 0 ] && [ -f "$TMP/out-route-$integ/summary.json" ] && [ -d "$TMP/out-route-$integ/sections/01-S2" ]; then
        ok "memcheck route-$integ: exit 0, 0 errors, a section joined and written"
    else
        fail "memcheck route-$integ" "exit $rc, ${errs:-?} errors; $(grep -E '^==[0-9]+== (Invalid|Conditional|Use of|[0-9,]+ bytes in)' "$TMP/route-$integ.log" | head -n 5 | tr '\n' ' ')"
        grep -E '^==[0-9]+==' "$TMP/route-$integ.log" | head -n 60
    fi
done
echo "valgrind: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
