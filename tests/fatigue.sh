#!/usr/bin/env bash
# fatigue.sh: command-line tests of issue 13's outputs: `olesim rainflow` on the
# ASTM E1049-85 example history (rows in closing order, Table 4's totals) and its
# bad-input errors (exit 2 naming file, line and column).  Writes only into a
# temporary directory; the last line is "fatigue: N passed, M failed".
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT" || exit 1
OLESIM="$ROOT/${OLESIM_BUILD:-build}/olesim"
TMP=$(mktemp -d "${TMPDIR:-/tmp}/olesim-fatigue.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT
passed=0; failed=0
ok()   { passed=$((passed + 1)); echo "ok - $1"; }
fail() { failed=$((failed + 1)); echo "FAIL - $1: $2"; }
# expect NAME RC PATTERN CMD...: exit code RC and stderr matching PATTERN
expect() {
    local name=$1 want=$2 pat=$3; shift 3
    "$@" >"$TMP/out" 2>"$TMP/err"; local rc=$?
    if [ "$rc" -ne "$want" ]; then fail "$name" "exit $rc, expected $want: $(head -c 300 "$TMP/err")"
    elif ! grep -qE "$pat" "$TMP/err"; then fail "$name" "stderr lacks /$pat/: $(head -c 300 "$TMP/err")"
    else ok "$name"; fi
}

# ASTM E1049-85 Fig. 6 history, with an extra column and CRLF line ends
printf 't,load_N\r\n0,-2\r\n1,1\r\n2,-3\r\n3,5\r\n4,-1\r\n5,3\r\n6,-4\r\n7,4\r\n8,-2\r\n' > "$TMP/astm.csv"
"$OLESIM" rainflow "$TMP/astm.csv" --column load_N > "$TMP/rf.csv" 2>"$TMP/err"
want=$'range,mean,count\n3,-0.5,0.5\n4,-1,0.5\n4,1,1\n8,1,0.5\n9,0.5,0.5\n8,0,0.5\n6,1,0.5'
if [ "$(cat "$TMP/rf.csv")" = "$want" ]; then ok "rainflow ASTM example rows"; else fail "rainflow ASTM example rows" "$(tr '\n' ' ' < "$TMP/rf.csv")"; fi
tot=$(awk -F, 'NR > 1 { c[$1] += $3 } END { printf "%s %s %s %s %s", c[3], c[4], c[6], c[8], c[9] }' "$TMP/rf.csv")
if [ "$tot" = "0.5 1.5 0.5 1 0.5" ]; then ok "rainflow ASTM Table 4 totals"; else fail "rainflow ASTM Table 4 totals" "$tot"; fi

printf 'a,b\n1,2\n2,oops\n' > "$TMP/bad.csv"
printf 'a,b\n1,2\n2\n' > "$TMP/short.csv"
expect "rainflow missing file" 2 "nofile.csv: cannot read" "$OLESIM" rainflow "$TMP/nofile.csv" --column b
expect "rainflow missing column" 2 "bad.csv:1: no column 'c'" "$OLESIM" rainflow "$TMP/bad.csv" --column c
expect "rainflow non-numeric cell" 2 "bad.csv:3: column 'b': not a number: 'oops'" "$OLESIM" rainflow "$TMP/bad.csv" --column b
expect "rainflow short row" 2 "short.csv:3: column 'b': not a number" "$OLESIM" rainflow "$TMP/short.csv" --column b
expect "rainflow no --column" 2 "usage: olesim rainflow" "$OLESIM" rainflow "$TMP/bad.csv"
expect "rainflow unknown option" 2 "unknown option '--col'" "$OLESIM" rainflow "$TMP/bad.csv" --col b

# a short run with a dropper S-N curve and the contact wire's section (tests/cli/small.yaml: no contact loss)
SN=(--set fatigue.dropper_sn.range_N=100 --set fatigue.dropper_sn.cycles=2e6 --set fatigue.dropper_sn.slope=5
    --set fatigue.contact_wire.area_m2=1.5e-4 --set fatigue.contact_wire.fibre_m=6.91e-3
    --set fatigue.contact_wire.youngs_modulus_Pa=1.17e11)
if "$OLESIM" run tests/cli/small.yaml --out "$TMP/run" --no-plots --quiet --all-forces "${SN[@]}" 2>"$TMP/err"; then
    ok "run with fatigue inputs"
    D=$TMP/run
    nd=$(awk -F, 'NR > 1 && $10 > 0 && $5 >= $6 && $6 >= 0' "$D/droppers.csv" | wc -l)
    nall=$(($(wc -l < "$D/droppers.csv") - 1))
    if [ "$nall" -gt 0 ] && [ "$nd" -eq "$nall" ]; then ok "droppers.csv: every dropper has max >= min >= 0 and a damage"
    else fail "droppers.csv rows" "$nd of $nall"; fi
    # Miner by hand from the recorded history: rainflow of dropper 1 of span 1, D = sum n (S / 100)^5 / 2e6
    "$OLESIM" rainflow "$D/line_forces.csv" --column dropper_1_1_N > "$TMP/c11.csv"
    dh=$(awk -F, 'NR > 1 { d += $3 * ($1 / 100) ^ 5 / 2e6 } END { printf "%.6g", d }' "$TMP/c11.csv")
    dc=$(awk -F, 'NR == 2 { print $10 }' "$D/droppers.csv")
    if awk -v a="$dh" -v b="$dc" 'BEGIN { exit !(b > 0 && (a - b) / b < 1e-3 && (b - a) / b < 1e-3) }'; then
        ok "droppers.csv damage = Miner of the rainflow of line_forces.csv ($dc, $dh)"
    else fail "droppers.csv damage against the rainflow CLI" "$dc vs $dh"; fi
    if [ "$(wc -l < "$D/contact_losses.csv")" -eq 1 ] && grep -q '"contact_loss_episodes": 0, "contact_loss_total_s": 0' "$D/summary.json"
    then ok "a run without contact loss has no episode"; else fail "no contact loss" "$(cat "$D/contact_losses.csv")"; fi
    ns=$(($(wc -l < "$D/cw_stress.csv") - 1))
    nmast=$(grep -c '^mast,' "$D/geometry.csv")
    if [ "$ns" -eq $((nall + nmast - 2)) ]; then ok "cw_stress.csv: every dropper clamp and steady arm"
    else fail "cw_stress.csv rows" "$ns rows, $nall droppers, $nmast masts"; fi
    for k in dropper_force_max_N dropper_force_range_max_N cw_stress_range_max_MPa damage_max wear_index_max \
             contact_loss_episodes contact_loss_total_s; do
        grep -q "\"$k\": " "$D/summary.json" || fail "summary.json key $k" "missing"
    done
    ok "summary.json: the headline keys"
else fail "run with fatigue inputs" "$(head -c 300 "$TMP/err")"; fi
# two pantographs 30 m apart (small.yaml with a copy of its pantograph): damage per passage of each.
# Miner is additive, so per dropper the two passages' damages add up to the run's (droppers.csv)
# but for the cycles split at the boundary: at most one cycle of the dropper's largest range,
# 1 / N(range_N) (measured: at most 0.41 of it); a passage the run ends before is empty, damage 0
awk '{ print } /contact_stiffness_N_m: 50000/ && !done { print "  - masses_kg: [7.2, 15.0]"; print "    stiffness_N_m: [4200, 50]";
       print "    damping_Ns_m: [10, 90]"; print "    static_force_N: 120"; print "    static_force_mass: 1";
       print "    contact_stiffness_N_m: 50000"; print "    offset_m: 30"; done = 1 }' tests/cli/small.yaml > "$TMP/two.yaml"
if "$OLESIM" run "$TMP/two.yaml" --out "$TMP/two" --no-plots --quiet --set 'simulation.window_m=[20,85]' "${SN[@]}" 2>"$TMP/err"; then
    D=$TMP/two
    chk=$(awk -F, 'FNR == 1 { next }
        FILENAME ~ /damage/ && $1 == "dropper" { s[$5] += $9; n[$5]++; if ($6 == 1 && $7 != "" && $7 <= e0[$5]) bad++; if ($6 == 0) e0[$5] = $8 }
        FILENAME ~ /droppers/ { D[$3] = $10; b[$3] = ($7 / 100) ^ 5 / 2e6 }
        END { mx = 0; for (x in D) { d = D[x] - s[x]; if (d < 0) d = -d; if (d / b[x] > mx) mx = d / b[x]; if (n[x] != 2 || !(s[x] > 0)) bad++ }
              printf "%d %.3f", bad, mx }' "$D/damage.csv" "$D/droppers.csv")
    if [ "${chk% *}" = 0 ] && awk -v r="${chk#* }" 'BEGIN { exit !(r <= 1) }'; then
        ok "damage.csv: two passages per dropper add up to the run's damage (largest gap ${chk#* } of one cycle)"
    else fail "damage.csv per pantograph" "$chk"; fi
    if grep -q '"damage_passage_max": [0-9]' "$D/summary.json" && grep -q '"pantograph": [01] }' "$D/summary.json"
    then ok "summary.json: damage_passage_max and its pantograph"; else fail "damage_passage_max" "$(grep damage_passage "$D/summary.json")"; fi
else fail "two-pantograph run" "$(head -c 300 "$TMP/err")"; fi

expect "bad S-N slope" 2 "fatigue.dropper_sn.slope" "$OLESIM" run tests/cli/small.yaml --out "$TMP/bad" --no-plots --quiet \
    --set fatigue.dropper_sn.range_N=100 --set fatigue.dropper_sn.cycles=2e6 --set fatigue.dropper_sn.slope=-1
expect "unknown fatigue key" 2 "fatigue.*typo" "$OLESIM" run tests/cli/small.yaml --out "$TMP/bad" --no-plots --quiet \
    --set fatigue.typo=1

# sweep: the headline numbers as results.csv columns (--collect writes the same table)
if "$OLESIM" sweep tests/cli/small.yaml --vary simulation.speed_kmh=150,200 --out "$TMP/sw" -j 1 --quiet \
        --integrator newmark >"$TMP/out" 2>"$TMP/err"; then
    cols=$(head -1 "$TMP/sw/results.csv")
    c=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "dropper_force_max_N") print i }' "$TMP/sw/results.csv")
    nv=$(awk -F, -v c="${c:-0}" 'NR > 1 && c > 0 && $c > 0' "$TMP/sw/results.csv" | wc -l)
    miss=""
    for k in dropper_force_max_N dropper_force_range_max_N cw_stress_range_max_MPa damage_max wear_index_max \
             contact_loss_episodes contact_loss_total_s; do
        case ",$cols," in *",$k,"*) ;; *) miss="$miss $k" ;; esac
    done
    if [ -z "$miss" ] && [ "$nv" -eq 2 ]; then ok "sweep results.csv: the wear-and-fatigue columns"
    else fail "sweep results.csv columns" "missing:$miss; rows with a dropper force: $nv"; fi
else fail "sweep of small.yaml" "$(head -c 300 "$TMP/err")"; fi

echo "fatigue: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
