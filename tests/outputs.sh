#!/usr/bin/env bash
# outputs.sh: a run's folder holds that run's outputs only (docs/commands.md, "Output folder of
# run"): a run into the folder of an earlier one removes every file that run wrote (the files
# only some runs write -- snapshots.csv, its plot, a route's sections/ -- and the plots of a run
# with plots before one without), keeps the user's own files (and a section folder holding one),
# lists what it wrote in olesim-outputs.txt; a user's file of that name is never taken for one.
# And the modal basis cache's size limit from the command line: --modes-cache-max keeps the most
# recently used entries within it, $OLESIM_MODES_CACHE_MAX when the option is not given (a bad
# value: exit 2 naming it); an entry of the other byte order is refused with a warning.
# Writes only into a temporary directory.  Last line: "outputs: N passed, M failed".
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT" || exit 1
OLESIM="$ROOT/${OLESIM_BUILD:-build}/olesim"
TMP=$(mktemp -d "${TMPDIR:-/tmp}/olesim-outputs.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT
passed=0; failed=0
check() { if [ -z "$2" ]; then passed=$((passed + 1)); echo "ok - $1"; else failed=$((failed + 1)); echo "FAIL - $1: ${2%; }"; fi; }
SHORT=(--integrator newmark --quiet --set simulation.end_x_m=40 --set "simulation.window_m=[10, 35]")
run_small() { "$OLESIM" run tests/cli/small.yaml "${SHORT[@]}" "$@" > "$TMP/out" 2> "$TMP/err"; }
listed() { tail -n +2 "$1/olesim-outputs.txt" 2>/dev/null | sort | tr '\n' ' '; }

D=$TMP/run
p=""; run_small --out "$D" --snapshot 20 || p+="first run: exit $?: $(head -2 "$TMP/err"); "
for f in snapshots.csv snapshots.png force_position.svg summary.json; do [ -f "$D/$f" ] || p+="no $f; "; done
[ "$(head -n 1 "$D/olesim-outputs.txt")" = "# olesim: the files olesim wrote in this folder; the next run into it removes them" ] ||
    p+="olesim-outputs.txt's first line: $(head -n 1 "$D/olesim-outputs.txt"); "
want=$(cd "$D" && ls | grep -v '^olesim-outputs.txt$\|^summary.json$' | sort | tr '\n' ' ')
[ "$(listed "$D")" = "$want" ] || p+="listed: $(listed "$D") against the folder: $want; "
check "a run with --snapshot and plots: every file it wrote listed in olesim-outputs.txt (but summary.json)" "$p"

echo "my notes" > "$D/notes.txt"; mkdir -p "$D/mine"; echo 1 > "$D/mine/data.csv"
p=""; run_small --out "$D" --no-plots || p+="second run: exit $?; "
left=$(cd "$D" && ls | grep -E '\.png$|\.svg$|^snapshots' | tr '\n' ' ')
[ -z "$left" ] || p+="left from the earlier run: $left; "
[ "$(cat "$D/notes.txt" 2>/dev/null)" = "my notes" ] && [ -f "$D/mine/data.csv" ] || p+="the user's files not kept; "
for f in summary.json contact.csv events.csv; do [ -f "$D/$f" ] || p+="no $f; "; done
case " $(listed "$D")" in *" notes.txt "*|*" mine"*) p+="the user's files listed; " ;; esac
check "the next run without them into that folder: no snapshot, no plot of the earlier run; the user's files kept" "$p"

R=$TMP/route
p=""; "$OLESIM" run models/route_3sections.yaml --integrator newmark --quiet --no-plots --out "$R" > "$TMP/out" 2> "$TMP/err" ||
    p+="route run: exit $?: $(head -2 "$TMP/err"); "
secs=$(ls "$R/sections" 2>/dev/null | tr '\n' ' ')
[ -n "$secs" ] || p+="no sections/; "
first=$(ls "$R/sections" 2>/dev/null | head -n 1)
echo own > "$R/sections/$first/own.txt"
run_small --out "$R" --no-plots || p+="model run: exit $?; "
[ "$(ls "$R/sections" 2>/dev/null | tr '\n' ' ')" = "$first " ] || p+="sections/ after: $(ls "$R/sections" 2>/dev/null | tr '\n' ' '); "
[ "$(ls "$R/sections/$first" 2>/dev/null)" = "own.txt" ] || p+="in sections/$first: $(ls "$R/sections/$first" | tr '\n' ' '); "
for f in sections.csv overlaps.csv masts.csv; do [ -f "$R/$f" ] && p+="$f left; "; done
check "a model run into a route's folder: the route's files and sections/ removed, a section folder with a user's file kept ($secs)" "$p"

U=$TMP/user
mkdir -p "$U"; printf 'contact.csv\nnotes.txt\n' > "$U/olesim-outputs.txt"; echo keep > "$U/notes.txt"
p=""; run_small --out "$U" --no-plots; rc=$?
[ $rc -eq 4 ] && grep -q "olesim-outputs.txt\|contact.csv" "$TMP/err" || p+="exit $rc: $(head -2 "$TMP/err"); "
[ -f "$U/notes.txt" ] && [ "$(head -n 1 "$U/olesim-outputs.txt")" = contact.csv ] || p+="the user's files changed; "
check "a user's file named olesim-outputs.txt: neither read nor removed, the run refused (exit 4)" "$p"

# the cache's size limit: three bases (tension changed), a limit of two entries' size
C=$TMP/cache
modal() { "$OLESIM" run tests/cli/small.yaml "${SHORT[@]}" --no-plots --reduction modal --modes 40 --modes-cache "$C" \
              --out "$TMP/m" "$@" > "$TMP/out" 2> "$TMP/err"; }
p=""; modal --set catenary.contact_wire.tension_N=20000 || p+="first: exit $?; "
size=$(stat -c %s "$C"/*.modes 2>/dev/null | head -n 1)
e1=$(ls "$C"); sleep 1
modal --set catenary.contact_wire.tension_N=20500 --modes-cache-max $((size * 5 / 2)) || p+="second: exit $?; "
e2=$(ls "$C" | grep -vxF "$e1"); sleep 1
modal --set catenary.contact_wire.tension_N=20000 --modes-cache-max $((size * 5 / 2)) || p+="hit: exit $?; "
grep -q '"modes_cache": "hit"' "$TMP/m/summary.json" || p+="the first basis not a hit; "
sleep 1
modal --set catenary.contact_wire.tension_N=21000 --modes-cache-max $((size * 5 / 2)) || p+="third: exit $?; "
now=$(ls "$C" | tr '\n' ' ')
[ "$(ls "$C" | wc -l)" = 2 ] && ls "$C" | grep -qxF "$e1" && ! ls "$C" | grep -qxF "$e2" ||
    p+="entries after: $now (first $e1, second $e2: the second, least recently used, should have gone); "
check "--modes-cache-max: the least recently used entry removed beyond the limit (entry $size bytes, limit 2.5 entries)" "$p"

p=""; OLESIM_MODES_CACHE_MAX=1 modal --set catenary.contact_wire.tension_N=21500 || p+="exit $?; "
[ -z "$(ls "$C")" ] || p+="left: $(ls "$C" | tr '\n' ' '); "
OLESIM_MODES_CACHE_MAX=much modal; rc=$?
[ $rc -eq 2 ] && grep -q "OLESIM_MODES_CACHE_MAX" "$TMP/err" || p+="a bad variable: exit $rc: $(head -1 "$TMP/err"); "
OLESIM_MODES_CACHE_MAX=much modal --modes-cache-max 0 || p+="the option over a bad variable: exit $?; "
[ "$(ls "$C" | wc -l)" = 1 ] || p+="--modes-cache-max 0 (no limit): $(ls "$C" | wc -l) entries; "
check "OLESIM_MODES_CACHE_MAX without the option (1 byte: nothing kept), a bad value exit 2, the option before it" "$p"

# an entry as a machine of the other byte order writes its header (cache_head: 32 bytes of text,
# then ten 64-bit integers, the last the FNV-1a checksum of the bytes before it)
f=$(ls "$C"/*.modes | head -n 1)
p=""
if command -v python3 > /dev/null; then
    python3 tests/foreign_entry.py "$f" 10 || p+="could not rewrite the header; "
    sum0=$(md5sum < "$f")
    "$OLESIM" run tests/cli/small.yaml --integrator newmark --set simulation.end_x_m=40 --set "simulation.window_m=[10, 35]" \
        --no-plots --reduction modal --modes 40 --modes-cache "$C" --out "$TMP/m" > "$TMP/out" 2> "$TMP/err" || p+="exit $?; "
    grep -q '"modes_cache": "other-byte-order"' "$TMP/m/summary.json" || p+="summary: $(grep -o '"modes_cache": "[a-z-]*"' "$TMP/m/summary.json"); "
    grep -q "other byte order" "$TMP/err" || p+="no warning: $(head -2 "$TMP/err"); "
    [ "$(md5sum < "$f")" = "$sum0" ] || p+="the entry was changed; "
    check "an entry of the other byte order: not read, a warning, summary.json 'other-byte-order', the entry left" "$p"
else
    echo "skip - an entry of the other byte order: no python3 to rewrite the header"
fi

echo "outputs: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
