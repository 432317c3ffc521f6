#!/usr/bin/env bash
# route.sh: command-line tests of route files (docs/model-file.md, Routes; docs/commands.md,
# check): `olesim check` on the shipped routes prints their chainage, length and masts and
# compiles every section; on a one-section model file it prints that one section; bad route
# input (an included file's bad value through --set, a missing included file, overlaps that
# meet) exits 2 naming the file and line; `run` on a route writes the route's folder, and a
# one-section route gives the model's statistics.
# Writes only into a temporary directory.  The last line is "route: N passed, M failed".
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT" || exit 1
OLESIM="$ROOT/${OLESIM_BUILD:-build}/olesim"
TMP=$(mktemp -d "${TMPDIR:-/tmp}/olesim-route.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT
passed=0; failed=0
ok()   { passed=$((passed + 1)); echo "ok - $1"; }
fail() { failed=$((failed + 1)); echo "FAIL - $1: $2"; }
check() { if [ -z "$2" ]; then ok "$1"; else fail "$1" "${2%; }"; fi; }
x() { "$OLESIM" "$@" >"$TMP/out" 2>"$TMP/err"; RC=$?; }
has() { grep -qF -- "$2" "$1"; }
errtxt() { head -n 3 "$TMP/err" | tr '\n' ' ' | cut -c 1-300; }
if [ ! -x "$OLESIM" ]; then fail "build/olesim exists" "run make"; echo "route: $passed passed, $failed failed"; exit 1; fi

# the test route: 3 x 480 m with 2-span overlaps -> 1200 m, first masts 0, 360, 720, 21 masts
x check models/route_3sections.yaml
p=""
[ $RC -eq 0 ] || p+="exit $RC ($(errtxt)); "
has "$TMP/out" "3 tension sections, 1200.000 m, 21 masts" || p+="no '3 tension sections, 1200.000 m, 21 masts'; "
grep -qE '^  S2 +360\.000 +480\.000 +8 +2 +420\.000 - +780\.000' "$TMP/out" || p+="S2's row is not x0 360, L 480, 8 spans, overlap 2, own 420-780; "
has "$TMP/out" "overlap      S2 / S3: 720.000 - 840.000 m (2 spans)" || p+="no overlap S2 / S3 720-840; "
has "$TMP/out" "ok           every section compiles" || p+="no 'every section compiles'; "
[ -s "$TMP/err" ] && p+="stderr not empty: $(errtxt); "
check "check route_3sections.yaml: chainage, overlaps, masts, every section compiled" "$p"

x check models/route_20km_like.yaml
p=""
[ $RC -eq 0 ] || p+="exit $RC ($(errtxt)); "
has "$TMP/out" "18 tension sections, 20728.000 m, 356 masts" || p+="no '18 tension sections, 20728.000 m, 356 masts'; "
has "$TMP/out" "2 pantographs" || p+="no '2 pantographs'; "
check "check route_20km_like.yaml: 18 sections, 20728 m, 356 masts, compiled" "$p"

x check models/en50318_2002.yaml
p=""
[ $RC -eq 0 ] || p+="exit $RC ($(errtxt)); "
has "$TMP/out" "1 tension section, 600.000 m, 11 masts" || p+="no '1 tension section, 600.000 m, 11 masts'; "
check "check on a model file: a one-section route" "$p"

# --set into an included section: the included file is named, as a --set value
x check models/route_20km_like.yaml --set route.sections.1.catenary.contact_wire.tension_N=-1
p=""
[ $RC -eq 2 ] || p+="exit $RC, want 2; "
has "$TMP/err" "models/route/s02.yaml: --set: catenary.contact_wire.tension_N: must be > 0" || p+="message: $(errtxt); "
check "check --set route.sections.1.catenary...: bad value named in the included file, exit 2" "$p"

# overlaps that meet; a missing included file
x check models/route_3sections.yaml --set route.sections.2.overlap_spans=7
p=""
[ $RC -eq 2 ] || p+="exit $RC, want 2; "
has "$TMP/err" "route.sections[2].overlap_spans: 7: section S2 has 8 spans, 2 shared with the previous section and 7 with the next: overlaps must not meet" || p+="message: $(errtxt); "
check "check: overlaps that meet, exit 2" "$p"
mkdir -p "$TMP/r"
printf 'route:\n  sections:\n    - include: nowhere.yaml\nsimulation: {speed_kmh: 100}\n' >"$TMP/r/route.yaml"
x check "$TMP/r/route.yaml"
p=""
[ $RC -eq 2 ] || p+="exit $RC, want 2; "
has "$TMP/err" "$TMP/r/route.yaml:3: route.sections[0].include: cannot read the included file" || p+="message: $(errtxt); "
has "$TMP/err" "$TMP/r/nowhere.yaml" || p+="the included path is not named: $(errtxt); "
check "check: a missing included file named with the route file's line, exit 2" "$p"

# run on a route file: the route's output folder, every section reached and written
x run models/route_3sections.yaml --out "$TMP/run" --no-plots --quiet
p=""
[ $RC -eq 0 ] || p+="exit $RC: $(errtxt); "
for f in contact.csv sections.csv overlaps.csv spans.csv masts.csv events.csv summary.json; do
    [ -s "$TMP/run/$f" ] || p+="no $f; "
done
for k in 00-S1 01-S2 02-S3; do [ -s "$TMP/run/sections/$k/droppers.csv" ] || p+="no sections/$k/droppers.csv; "; done
head -1 "$TMP/run/contact.csv" | grep -q "wire1_0,force1_N_0,wire2_0,force2_N_0" || p+="contact.csv lacks the wires' columns; "
check "run on a route file: the route's files and each section's folder" "$p"

# the route on component modes: with every mode kept its statistics and events are the full route's (route_3sections,
# Newmark, the run above); with the spans' modes up to 120 Hz within 0.5 N; one cached component serves every section
x run models/route_3sections.yaml --integrator newmark --reduction cms --fmax 1e9 --no-modes-cache --out "$TMP/rcall" --no-plots --quiet
r1=$RC
x run models/route_3sections.yaml --integrator newmark --reduction cms --fmax 120 --modes-cache "$TMP/rcache" --out "$TMP/rc120" --no-plots --quiet
p=""
[ $r1 -eq 0 ] && [ $RC -eq 0 ] || p+="exit $r1 / $RC: $(errtxt); "
x run models/route_3sections.yaml --integrator newmark --out "$TMP/rfull" --no-plots --quiet
rst() { python3 -c "
import json, sys
a = json.load(open(sys.argv[1])); b = json.load(open(sys.argv[2]))
d = max(abs(a['pantographs'][0][k] - b['pantographs'][0][k]) for k in ('mean_N', 'std_N', 'stat_max_N', 'stat_min_N', 'max_N', 'min_N'))
print('%.6f %s' % (d, 'same-events' if a['events'] == b['events'] else 'other-events'))" "$1" "$2"; }
read -r dall eall <<<"$(rst "$TMP/rfull/summary.json" "$TMP/rcall/summary.json")"
read -r d120 e120 <<<"$(rst "$TMP/rfull/summary.json" "$TMP/rc120/summary.json")"
awk -v d="$dall" 'BEGIN { exit !(d < 1e-5) }' || p+="every mode: statistics differ by $dall N; "
[ "$eall" = same-events ] || p+="every mode: other events; "
awk -v d="$d120" 'BEGIN { exit !(d < 0.5) }' || p+="120 Hz: statistics differ by $d120 N; "
[ "$(ls "$TMP/rcache"/*.modes 2>/dev/null | wc -l)" = 1 ] || p+="$(ls "$TMP/rcache" | wc -l) cache entries (want the one component of its identical spans); "
grep -q '"reduction": "cms"' "$TMP/rc120/summary.json" || p+="summary.json: reduction not cms; "
check "route on component modes: every mode kept = the full route ($dall N, $eall); 120 Hz within $d120 N; one cached component for 3 sections" "$p"

# a one-section route of the reference model gives the model's statistics to the printed digits
awk '/^catenary:/ { skip = 1; next } /^[a-z]/ { skip = 0 } !skip' models/en50318_2002.yaml >"$TMP/one.yaml"
printf 'route:\n  sections:\n    - include: %s\n' "$PWD/models/en50318_2002.yaml" >>"$TMP/one.yaml"
x run "$TMP/one.yaml" --integrator newmark --out "$TMP/one" --no-plots --quiet
r1=$RC
x run models/en50318_2002.yaml --integrator newmark --out "$TMP/model" --no-plots --quiet
p=""
[ $r1 -eq 0 ] && [ $RC -eq 0 ] || p+="exit $r1 / $RC: $(errtxt); "
stats() { grep -o '"\(mean_N\|std_N\|stat_max_N\|stat_min_N\|max_N\|min_N\|loss_pct\)": [-0-9.e]*' "$1" | head -7; }
a=$(stats "$TMP/one/summary.json"); b=$(stats "$TMP/model/summary.json")
[ -n "$a" ] && [ "$a" = "$b" ] || p+="route: $(echo $a) / model: $(echo $b); "
check "a one-section route: the model's EN 50318 statistics, digit for digit" "$p"

# --pantographs: more than the file has is bad input, named once
x run models/route_3sections.yaml --pantographs 3 --out "$TMP/bad3" --quiet
p=""
[ $RC -eq 2 ] || p+="exit $RC, want 2; "
has "$TMP/err" "--pantographs 3: the file has 1 pantograph" || p+="message: $(errtxt); "
[ "$(wc -l < "$TMP/err")" -eq 1 ] || p+="$(wc -l < "$TMP/err") lines on stderr; "
check "run ROUTE --pantographs 3 (the file has 1): exit 2, one message" "$p"

# options for single models only
x run models/route_3sections.yaml --reduction modal --modes 10 --out "$TMP/bad" --quiet
p=""
[ $RC -eq 2 ] || p+="exit $RC, want 2; "
has "$TMP/err" "a route runs on its full FE sections" || p+="message: $(errtxt); "
[ -e "$TMP/bad/summary.json" ] && p+="wrote summary.json; "
check "run ROUTE --reduction modal: exit 2, nothing written" "$p"

x check --help
p=""
[ $RC -eq 0 ] || p+="exit $RC; "
has "$TMP/out" "olesim check MODEL" || p+="no synopsis; "
check "check --help" "$p"

echo "route: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
