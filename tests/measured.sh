#!/usr/bin/env bash
# measured.sh: EN 50318 second stage (issue 12), `olesim validate` with a measured
# record: the model's own output as the record validates with 0 % differences and
# correlation 1; a record shifted by a known distance is re-aligned within one
# sample; a force scaled by 1.3 fails sigma at 20 % and passes at 35 %; the units
# of the new summary fields; every kind of bad record exits 2 naming the file,
# the line and the column, and writes nothing.  Model: tests/cli/small.yaml with
# Newmark (two spans, 0.3 s a run).  Ends with "measured: N passed, M failed".
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
OLESIM="$ROOT/${OLESIM_BUILD:-build}/olesim"
TMP=$(mktemp -d "${TMPDIR:-/tmp}/olesim-measured.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT
cd "$TMP" || exit 1
passed=0; failed=0
ok()   { passed=$((passed + 1)); echo "ok - $1"; }
fail() { failed=$((failed + 1)); echo "FAIL - $1: $2"; }
check() { if [ -z "$2" ]; then ok "$1"; else fail "$1" "${2%; }"; fi; }
MODEL="$ROOT/tests/cli/small.yaml"
SETS="simulation.integrator=newmark"
DX=$(awk 'BEGIN { printf "%.6f", 250 / 3.6 / 1000 }')   # the model's sample spacing (m): v / sample_hz

"$OLESIM" run "$MODEL" --set "$SETS" --out model --no-plots --quiet || { echo "measured: 0 passed, 1 failed"; exit 1; }
cp model/contact.csv rec.csv

# case NAME RECORD TOLERANCE [EXTRA YAML LINE]: a case file NAME.yaml
case_file() {
    cat > "$1.yaml" <<EOF
name: $1
model: $MODEL
speed_kmh: 250
set: ["$SETS"]
measured:
  file: $2
  columns: {force_N: force_N_0, height_m: head_m_0}
  uplift_max_mm: {60: 60.0}
${4:-}
tolerance_pct: $3
EOF
}
# value CASE_JSON QUANTITY KEY: a row's field from validate --json
value() { awk -v q="\"$2\"" -v k="\"$3\": " 'index($0, q) { i = index($0, k); s = substr($0, i + length(k)); sub(/[,} ].*/, "", s); print s }' "$1"; }
align() { awk -v k="\"$2\": {" 'i = index($0, k) { s = substr($0, i); sub(/}.*/, "", s); print s }' "$1"; }

# the model's own output: 0 % differences, correlation 1, no shift
case_file self rec.csv 20
"$OLESIM" validate self.yaml --json self.json --no-plots > self.txt 2>&1; rc=$?
p=""
[ $rc -eq 0 ] || p+="exit $rc: $(head -c 300 self.txt); "
for q in std_N contact_range_mm; do
    d=$(value self.json $q diff_pct)
    awk -v d="$d" 'BEGIN { exit !(d != "" && d < 1e-4 && d > -1e-4) }' || p+="$q diff_pct $d; "
done
fa=$(align self.json force_alignment); ha=$(align self.json height_alignment)
echo "$fa" | grep -q '"corr": 1,' || p+="force alignment $fa; "
echo "$fa" | grep -q '"shift_m": 0 ' || p+="force shift $fa; "
echo "$ha" | grep -q '"corr": 1,' || p+="height alignment $ha; "
for f in comparison.csv spectrum.csv passing.csv alignment.csv summary.json; do [ -s "out/self/$f" ] || p+="no out/self/$f; "; done
head -1 out/self/comparison.csv | grep -q '^x_m,force_model_N,force_measured_N,height_model_m,height_measured_m$' || p+="comparison.csv header; "
grep -q '^span,' out/self/passing.csv && grep -q '^dropper,' out/self/passing.csv || p+="passing.csv rows; "
check "own output as the record: 0 % differences, correlation 1, shift 0" "$p"

# shifted by 3 m: re-aligned within one sample
awk -F, -v OFS=, 'NR > 1 { $2 = sprintf("%.6f", $2 + 3.0) } { print }' rec.csv > shifted.csv
case_file shifted shifted.csv 20
"$OLESIM" validate shifted.yaml --json shifted.json --no-plots > shifted.txt 2>&1
p=""
for k in force_alignment height_alignment; do
    a=$(align shifted.json $k)
    s=$(echo "$a" | sed -E 's/.*"shift_m": ([-0-9.e+]+).*/\1/'); c=$(echo "$a" | sed -E 's/.*"corr": ([-0-9.e+]+).*/\1/')
    awk -v s="$s" -v dx="$DX" 'BEGIN { d = s + 3.0; if (d < 0) d = -d; exit !(d <= dx) }' || p+="$k shift $s (want -3 +- $DX); "
    awk -v c="$c" 'BEGIN { exit !(c > 0.9999) }' || p+="$k corr $c; "
done
# alignment.csv: the force's correlation curve peaks at the reported shift
best=$(awk -F, 'NR > 1 && $2 != "" && (!n++ || $2 > b) { b = $2; s = $1 } END { print s }' out/shifted/alignment.csv)
awk -v s="$best" -v dx="$DX" 'BEGIN { d = s + 3.0; if (d < 0) d = -d; exit !(s != "" && d <= dx) }' || p+="alignment.csv peak at $best; "
check "record shifted by +3 m: best shift -3 m within one sample ($DX m), correlation 1" "$p"

# force scaled by 1.3: sigma fails at 20 %, passes at 35 %
awk -F, -v OFS=, 'NR > 1 { $3 = sprintf("%.6f", $3 * 1.3) } { print }' rec.csv > scaled.csv
case_file scaled20 scaled.csv 20
case_file scaled35 scaled.csv 35
"$OLESIM" validate scaled20.yaml --json s20.json --no-plots > s20.txt 2>&1; rc20=$?
"$OLESIM" validate scaled35.yaml --json s35.json --no-plots > s35.txt 2>&1; rc35=$?
p=""
[ $rc20 -eq 1 ] || p+="20 %: exit $rc20; "
[ "$(value s20.json std_N pass)" = "false" ] || p+="20 %: std_N not failed; "
d=$(value s20.json std_N diff_pct)
awk -v d="$d" 'BEGIN { w = 100 * (1 / 1.3 - 1); exit !(d - w < 1e-3 && w - d < 1e-3) }' || p+="diff_pct $d, want 100 (1/1.3 - 1); "
[ $rc35 -eq 0 ] || p+="35 %: exit $rc35; "
[ "$(value s35.json std_N pass)" = "true" ] || p+="35 %: std_N not passed; "
grep -q "std_N .*FAIL" s20.txt || p+="table has no FAIL row; "
check "force x 1.3: sigma -23.08 % fails at 20 % (exit 1), passes at 35 %" "$p"

# no height column, no uplift: not assessed (not passed)
cut -d, -f1-4 rec.csv > noheight.csv
cat > noh.yaml <<EOF
name: noh
model: $MODEL
speed_kmh: 250
set: ["$SETS"]
measured: {file: noheight.csv, columns: {force_N: force_N_0}}
EOF
"$OLESIM" validate noh.yaml --json noh.json --no-plots > noh.txt 2>&1; rc=$?
p=""
[ $rc -eq 0 ] || p+="exit $rc; "
for q in uplift_max_mm contact_range_mm; do
    [ "$(value noh.json $q assessed)" = "false" ] && [ "$(value noh.json $q pass)" = "null" ] || p+="$q not 'not assessed'; "
    grep -q "^  $q .*not assessed" noh.txt || p+="$q row text; "
done
check "criteria without a measured value: not assessed, pass null" "$p"

# units of the new summary fields: head_mean_m in m, contact_range_mm and wire_uplift_max_mm in mm
p=""
js=model/summary.json
get() { grep -o "\"$1\": [-0-9.e+]*" "$js" | head -1 | sed 's/.*: //'; }
hm=$(get head_mean_m); cr=$(get contact_range_mm); wu=$(get wire_uplift_max_mm)
read -r rmean rrange <<< "$(awk -F, 'NR > 1 && $2 >= 20 && $2 <= 100 { s += $5; n++; if (n == 1 || $5 > hi) hi = $5; if (n == 1 || $5 < lo) lo = $5 }
    END { printf "%.9f %.6f\n", s / n, 1000 * (hi - lo) }' rec.csv)"
awk -v a="$hm" -v b="$rmean" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d < 1e-3) }' || p+="head_mean_m $hm, raw mean $rmean m; "
awk -v a="$cr" -v b="$rrange" 'BEGIN { exit !(a > 0.8 * b && a <= b * 1.05) }' || p+="contact_range_mm $cr, raw range $rrange mm; "
awk -v a="$wu" -v r="$cr" 'BEGIN { exit !(a > 1 && a < 1000) }' || p+="wire_uplift_max_mm $wu; "
check "units: head_mean_m (m) = raw mean, contact_range_mm (mm) ~ raw range, wire_uplift_max_mm in mm" "$p"

# bad records: exit 2, FILE:LINE: column NAME, nothing written
bad_record() {  # NAME LINE COLUMN WHAT: record NAME.csv made by the caller
    case_file "bad-$1" "$1.csv" 20
    "$OLESIM" validate "bad-$1.yaml" --no-plots > "bad-$1.txt" 2>&1; local rc=$? p=""
    [ $rc -eq 2 ] || p+="exit $rc; "
    grep -q "$1.csv:$2: column $3: .*$4" "bad-$1.txt" || p+="message: $(head -c 300 "bad-$1.txt"); "
    [ ! -e "out/bad-$1" ] || p+="out/bad-$1 written; "
    check "bad record ($1): exit 2, $1.csv:$2: column $3" "$p"
}
sed '1s/force_N_0/force/' rec.csv > missing.csv;                       bad_record missing 1 force_N_0 "missing from the header"
awk 'NR == 11 { h = $0; next } NR == 12 { print; print h; next } { print }' rec.csv > decreasing.csv
bad_record decreasing 12 x_m "decreasing"
awk 'NR == 12 { print; print; next } { print }' rec.csv > repeated.csv;  bad_record repeated 13 x_m "repeated"
awk -F, -v OFS=, 'NR == 50 { $3 = "nan" } { print }' rec.csv > nan.csv; bad_record nan 50 force_N_0 "not a finite number"
awk -F, -v OFS=, 'NR == 60 { $5 = "5.3x" } { print }' rec.csv > text.csv; bad_record text 60 head_m_0 "not a finite number"
awk -F, 'NR == 1 || $2 < 90' rec.csv > short.csv
bad_record short "$(wc -l < short.csv | tr -d ' ')" x_m "does not cover"
awk 'NR == 1 || NR % 100 == 2' rec.csv > coarse.csv;                   bad_record coarse 3 x_m "too coarse"
awk -F, 'NR >= 2 && NR <= 5 { print $1 "," $2 "," $3; next } { print }' rec.csv > short_row.csv
bad_record short_row 2 head_m_0 "missing (the row has 3 fields)"

head -1 rec.csv > header_only.csv;                                      bad_record header_only 1 x_m "0 data row"
: > empty.csv
case_file bad-empty empty.csv 20
"$OLESIM" validate bad-empty.yaml --no-plots > bad-empty.txt 2>&1; rc=$?
p=""; [ $rc -eq 2 ] || p+="exit $rc; "
grep -q "empty.csv:1: no header row" bad-empty.txt || p+="message: $(head -c 200 bad-empty.txt); "
check "bad record (empty file): exit 2, empty.csv:1: no header row" "$p"

# a measured uplift at a position without a mast: names the case line
case_file nomast rec.csv 20
sed -i 's/{60: 60.0}/{61: 60.0}/' nomast.yaml
"$OLESIM" validate nomast.yaml --no-plots > nomast.txt 2>&1; rc=$?
p=""; [ $rc -eq 2 ] || p+="exit $rc; "
grep -q "nomast.yaml:8: measured.uplift_max_mm.61: no mast" nomast.txt || p+="message: $(head -c 300 nomast.txt); "
check "measured uplift away from every mast: exit 2 naming the case line" "$p"
# --snapshot: one shape per position, taken at the first sample at or past it (t = x / v),
# messenger fixed at the masts (displacement 0), wires over two spans either side
"$OLESIM" run "$MODEL" --set "$SETS" --out snap --no-plots --quiet --snapshot 30,75.5; rc=$?
p=""; f=snap/snapshots.csv
[ $rc -eq 0 ] || p+="exit $rc; "
head -1 "$f" 2>/dev/null | grep -q '^snapshot,pantograph_x_m,t_s,kind,x_m,z_m,disp_mm,z_top_m,disp_top_mm,slack$' || p+="header; "
for i in 0 1; do
    want=$([ $i -eq 0 ] && echo 30 || echo 75.5)
    read -r px t < <(awk -F, -v i=$i 'NR > 1 && $1 == i { print $2, $3; exit }' "$f")
    awk -v px="$px" -v t="$t" -v w="$want" -v dx="$DX" 'BEGIN { v = 250 / 3.6
        exit !(px >= w - 1e-6 && px < w + dx + 1e-6 && (t * v - px < 1e-3 && px - t * v < 1e-3)) }' || p+="snapshot $i at x $px, t $t (want $want); "
    n=$(awk -F, -v i=$i 'NR > 1 && $1 == i && $4 == "dropper"' "$f" | wc -l)
    [ "$n" -eq 10 ] || p+="snapshot $i: $n droppers (want 10); "
done
m=$(awk -F, 'NR > 1 && $4 == "messenger" && ($5 == 0 || $5 == 60 || $5 == 120) && ($7 > 1e-9 || $7 < -1e-9)' "$f" | wc -l)
[ "$m" -eq 0 ] || p+="$m messenger rows at masts not 0; "
check "--snapshot 30,75.5: shapes at the first sample past each (t = x / v), messenger 0 at masts" "$p"
"$OLESIM" run "$MODEL" --set "$SETS" --out snap2 --no-plots --quiet --snapshot 500 > snap2.txt 2>&1; rc=$?
p=""; [ $rc -eq 2 ] || p+="exit $rc; "
grep -q -- "--snapshot 500: outside the run" snap2.txt || p+="message: $(head -c 200 snap2.txt); "
[ ! -e snap2/summary.json ] || p+="summary written; "
check "--snapshot beyond the run: exit 2, named" "$p"
"$OLESIM" run "$MODEL" --set "$SETS" --out snap3 --no-plots --quiet --snapshot 30 --reduction modal --modes 10 > snap3.txt 2>&1; rc=$?
p=""; [ $rc -eq 2 ] || p+="exit $rc; "
grep -q -- "--snapshot: a modal run recovers only the unknowns it records" snap3.txt || p+="message: $(head -c 200 snap3.txt); "
[ ! -e snap3/summary.json ] || p+="summary written; "
check "--snapshot with --reduction modal: refused (a modal run does not recover every node), exit 2" "$p"

# plots (when gnuplot is installed): comparison, head height, snapshots
if command -v gnuplot > /dev/null 2>&1; then
    "$OLESIM" validate shifted.yaml --quiet > /dev/null 2>&1
    bash "$ROOT/scripts/plot-run.sh" snap 2> plot.err
    p=""
    for n in compare_force compare_height compare_histogram compare_spectrum compare_alignment; do
        for e in png svg; do [ -s "out/shifted/$n.$e" ] || p+="no out/shifted/$n.$e; "; done
    done
    for n in head_position snapshots force_position; do
        for e in png svg; do [ -s "snap/$n.$e" ] || p+="no snap/$n.$e; "; done
    done
    check "plots: comparison (4), head height and snapshots of a run, PNG and SVG" "$p"
fi
# uplift against time per support (measured.uplift_file, olesim's supports.csv layout): the model's own
# file gives 0 % on uplift_max_mm; a column away from every mast and text in a value exit 2, named
uplift_case() {  # NAME FILE
    cat > "$1.yaml" <<EOF
name: $1
model: $MODEL
speed_kmh: 250
set: ["$SETS"]
measured: {file: rec.csv, columns: {force_N: force_N_0}, uplift_file: $2}
EOF
}
uplift_case upf model/supports.csv
"$OLESIM" validate upf.yaml --json upf.json --no-plots > upf.txt 2>&1; rc=$?
p=""; [ $rc -eq 0 ] || p+="exit $rc: $(head -c 300 upf.txt); "
d=$(value upf.json uplift_max_mm diff_pct)
awk -v d="$d" 'BEGIN { exit !(d != "" && d < 1e-4 && d > -1e-4) }' || p+="uplift diff_pct $d; "
check "uplift_file: the model's own supports.csv gives 0 % on uplift_max_mm" "$p"
sed '1s/uplift_m_60/uplift_m_61/' model/supports.csv > up61.csv; uplift_case upbad1 up61.csv
awk -F, -v OFS=, 'NR == 40 { $3 = "abc" } { print }' model/supports.csv > uptext.csv; uplift_case upbad2 uptext.csv
p=""
"$OLESIM" validate upbad1.yaml --no-plots > upbad1.txt 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "up61.csv:1: column uplift_m_61: no mast" upbad1.txt || p+="column away from masts: exit $rc, $(head -c 200 upbad1.txt); "
"$OLESIM" validate upbad2.yaml --no-plots > upbad2.txt 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "uptext.csv:40: column uplift_m_60: not a finite number" upbad2.txt || p+="text: exit $rc, $(head -c 200 upbad2.txt); "
[ ! -e out/upbad1 ] && [ ! -e out/upbad2 ] || p+="output written; "
check "bad uplift file: exit 2 naming file, line and column, nothing written" "$p"

# sweep: the new per-pantograph columns, equal to the case's summary.json
"$OLESIM" sweep "$MODEL" --set "$SETS" --vary simulation.speed_kmh=250 --out sw -j 1 --quiet > sw.txt 2>&1; rc=$?
p=""; [ $rc -eq 0 ] || p+="exit $rc: $(head -c 200 sw.txt); "
for c in contact_range_mm head_mean_m wire_uplift_max_mm; do
    i=$(head -1 sw/results.csv | tr ',' '\n' | grep -nx "$c" | cut -d: -f1)
    [ -n "$i" ] || { p+="no column $c; "; continue; }
    got=$(awk -F, -v i="$i" 'NR == 2 { print $i }' sw/results.csv)
    want=$(grep -o "\"$c\": [-0-9.e+]*" model/summary.json | head -1 | sed 's/.*: //')
    awk -v a="$got" -v b="$want" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(a != "" && d <= 1e-6 * (b < 0 ? -b : b) + 1e-9) }' || p+="$c: $got, summary $want; "
done
check "sweep results.csv: contact_range_mm, head_mean_m, wire_uplift_max_mm as in summary.json" "$p"

# the shipped SYNTHETIC example: make-record.sh regenerates the committed record and case byte
# for byte, and the case gives the table in docs/validation.md (sigma and uplift pass, range fails: exit 1)
MAKE_RECORD_OUT="$TMP/regen" OLESIM_BUILD="${OLESIM_BUILD:-build}" bash "$ROOT/validation/measured/make-record.sh" > regen.txt 2>&1; rc=$?
p=""; [ $rc -eq 0 ] || p+="make-record.sh exit $rc: $(head -c 200 regen.txt); "
for f in record.csv melton-synthetic.yaml; do cmp -s "regen/$f" "$ROOT/validation/measured/$f" || p+="$f differs; "; done
check "validation/measured/make-record.sh regenerates the committed record and case" "$p"
"$OLESIM" validate "$ROOT/validation/measured/melton-synthetic.yaml" --json ship.json --no-plots > ship.txt 2>&1; rc=$?
p=""; [ $rc -eq 1 ] || p+="exit $rc; "
[ "$(value ship.json std_N pass)" = true ] || p+="std_N; "
[ "$(value ship.json uplift_max_mm pass)" = true ] || p+="uplift_max_mm; "
[ "$(value ship.json contact_range_mm pass)" = false ] || p+="contact_range_mm; "
for q in "std_N 23.87 20.03" "uplift_max_mm 36.90 31.82" "contact_range_mm 70.05 53.55"; do
    set -- $q
    m=$(value ship.json "$1" measured); v=$(value ship.json "$1" value)
    awk -v m="$m" -v v="$v" -v M="$2" -v V="$3" 'BEGIN { exit !(m - M < 0.006 && M - m < 0.006 && v - V < 0.006 && V - v < 0.006) }' ||
        p+="$1: measured $m model $v (docs/validation.md: $2, $3); "
done
check "shipped synthetic case: the table of docs/validation.md (sigma, uplift pass; contact range fails, exit 1)" "$p"
echo "measured: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
