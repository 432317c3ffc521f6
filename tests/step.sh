#!/usr/bin/env bash
# step.sh: the step API's co-simulation example (examples/cosim.c, built as build/cosim): the
# reference model's catenary stepped by olesim, its pantograph stepped outside the library
# (examples/outside_pantograph.h), coupled as a compliant head, gives the built-in pantograph's
# seven EN 50318 statistics within 0.1 N (the example's own verdict, its exit status); the
# explicit coupling with the extrapolated force stays within 0.5 N, the one-step-lagged one is
# shown for comparison.  Last line: "step: N passed, M failed".
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT" || exit 1
B=${OLESIM_BUILD:-build}
passed=0; failed=0
check() { if [ -z "$2" ]; then passed=$((passed + 1)); echo "ok - $1"; else failed=$((failed + 1)); echo "FAIL - $1: ${2%; }"; fi; }
TMP=$(mktemp -d "${TMPDIR:-/tmp}/olesim-step.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT
if [ ! -x "$B/cosim" ]; then check "build/cosim" "not built (make $B/cosim)"; echo "step: $passed passed, $failed failed"; exit 1; fi
"$B/cosim" models/en50318_2002.yaml > "$TMP/out" 2> "$TMP/err"; rc=$?
sed 's/^/    /' "$TMP/out"
diffs=$(sed -n 's/^largest diff *//p' "$TMP/out")
read -r dc de dl <<< "$diffs"
check "cosim, reference model 250 km/h: the compliant coupling's statistics within 0.1 N of the built-in pantograph's (largest $dc N)" \
    "$([ $rc -eq 0 ] || echo "exit $rc: $(head -3 "$TMP/err")")"
check "the explicit coupling (force_next_N) within 0.5 N (largest $de N; one step lagged: $dl N)" \
    "$(awk -v e="${de:-nan}" -v l="${dl:-0}" 'BEGIN { if (!(e + 0 <= 0.5) || !(e + 0 < l + 0)) print "explicit " e ", lagged " l }')"
echo "step: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
