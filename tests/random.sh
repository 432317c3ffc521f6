#!/usr/bin/env bash
# random.sh: command-line tests of the random inputs on tests/cli/random.yaml (two spans, a PSD
# profile and dropper-length errors, Newmark): a run's irregularity.csv and summary.json's
# random_geometry, --ideal, bad random keys (exit 2 naming file, line and field), a base table,
# `montecarlo` (the same command gives the same results.csv byte for byte; a rerun resumes; the
# summary's statistics and --case pass shares; refused without random inputs), and
# `sweep --samples` (bands.csv, the ideal line's row).  Writes only into a temporary directory.
# Each check prints "ok - NAME" or "FAIL - NAME: details"; the last line is
# "random: N passed, M failed".
set -u
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT" || exit 1
OLESIM="$ROOT/${OLESIM_BUILD:-build}/olesim"
M=tests/cli/random.yaml
TMP=$(mktemp -d "${TMPDIR:-/tmp}/olesim-random.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT
passed=0; failed=0
ok()   { passed=$((passed + 1)); echo "ok - $1"; }
fail() { failed=$((failed + 1)); echo "FAIL - $1: $2"; }
check() { if [ -z "$2" ]; then ok "$1"; else fail "$1" "${2%; }"; fi; }
has() { case "$1" in *"$2"*) return 0 ;; esac; return 1; }
r() { "$OLESIM" "$@" >"$TMP/out" 2>"$TMP/err"; RC=$?; }
err() { head -c 300 "$TMP/err"; }
[ -x "$OLESIM" ] || { fail "olesim exists" "$OLESIM not found"; echo "random: $passed passed, $failed failed"; exit 1; }

# ------------------------------------------------------------------ a run
r run "$M" --no-plots --quiet --out "$TMP/run"
p=""
[ "$RC" -eq 0 ] || p+="exit $RC: $(err); "
[ "$(head -n 1 "$TMP/run/irregularity.csv" 2>/dev/null)" = "x_m,height_mm" ] || p+="irregularity.csv header; "
n=$(($(wc -l < "$TMP/run/irregularity.csv") - 1))
[ "$n" -eq 1921 ] || p+="$n profile points, expected 120 m / (1 m / 16) + 1 = 1921; "
grep -q '"random_geometry": { "seed": 5, "apply": "design", "psd": "rational"' "$TMP/run/summary.json" || p+="summary random_geometry; "
grep -q '"sigma_mm": [0-9.]*, "psd_sigma_mm": [0-9.]*' "$TMP/run/summary.json" || p+="sigma_mm, psd_sigma_mm; "
check "run: irregularity.csv of 1921 points, summary.json random_geometry (seed, realized and PSD sigma)" "$p"
sig=$(sed -n 's/.*"sigma_mm": \([0-9.]*\), "psd_sigma_mm": \([0-9.]*\).*/\1 \2/p' "$TMP/run/summary.json")
awk -v s="$sig" 'BEGIN { split(s, a, " "); exit !(a[1] > 0.3 * a[2] && a[1] < 3 * a[2]) }' &&
    ok "run: realized sigma $(echo "$sig" | cut -d' ' -f1) mm near the PSD's $(echo "$sig" | cut -d' ' -f2) mm" ||
    fail "run: realized sigma" "$sig"
r run "$M" --no-plots --quiet --out "$TMP/run2"
cmp -s "$TMP/run/contact.csv" "$TMP/run2/contact.csv" && cmp -s "$TMP/run/irregularity.csv" "$TMP/run2/irregularity.csv" &&
    ok "run: the same seed, the same line and the same contact.csv" || fail "run: repeat" "differs"
r run "$M" --no-plots --quiet --out "$TMP/seed6" --set catenary.random_geometry.seed=6
cmp -s "$TMP/run/irregularity.csv" "$TMP/seed6/irregularity.csv" && fail "run: another seed" "same profile" || ok "run: another seed, another profile"
r run "$M" --no-plots --quiet --ideal --out "$TMP/ideal"
r run tests/cli/small.yaml --no-plots --quiet --set simulation.integrator=newmark --out "$TMP/small"
p=""
[ -e "$TMP/ideal/irregularity.csv" ] && p+="irregularity.csv written; "
grep -q random_geometry "$TMP/ideal/summary.json" && p+="random_geometry in summary; "
cmp -s "$TMP/ideal/contact.csv" "$TMP/small/contact.csv" || p+="contact.csv differs from the line without random keys; "
check "run --ideal: the line without its random geometry, contact.csv as tests/cli/small.yaml's" "$p"
r run "$M" --no-plots --quiet --summary-only --out "$TMP/sonly"
[ "$RC" -eq 0 ] && [ "$(ls "$TMP/sonly")" = summary.json ] && ok "run --summary-only: summary.json alone" || fail "--summary-only" "$(ls "$TMP/sonly")"

# ------------------------------------------------------------------ bad inputs: exit 2, FILE:LINE: FIELD
bad() {  # NAME  SED-EXPRESSION  EXPECTED-MESSAGE-PART  [EXTRA-FILE CONTENT]
    sed "$2" "$M" >"$TMP/bad.yaml"
    r run "$TMP/bad.yaml" --no-plots --quiet --out "$TMP/badout"
    local p=""
    [ "$RC" -eq 2 ] || p+="exit $RC; "
    has "$(cat "$TMP/err")" "$3" || p+="message '$(err)' lacks '$3'; "
    check "bad input: $1" "$p"
}
bad "a negative sd" 's/dropper_length_sd_mm: 3/dropper_length_sd_mm: -3/' "bad.yaml:21: catenary.random_geometry.dropper_length_sd_mm: must be >= 0"
bad "a seed that is not an integer" 's/seed: 5/seed: 5.5/' "bad.yaml:18: catenary.random_geometry.seed: must be an integer"
bad "a seed that is text" 's/seed: 5/seed: five/' "bad.yaml:18: catenary.random_geometry.seed: expected a number"
bad "a band below the mesh's resolution" 's/wavelength_m: \[1.0, 60.0\]/wavelength_m: [0.2, 60.0]/' "bad.yaml:20: catenary.random_geometry.wavelength_m[0]: must be >= 0.5"
bad "a band beyond the line" 's/wavelength_m: \[1.0, 60.0\]/wavelength_m: [1.0, 500.0]/' "bad.yaml:20: catenary.random_geometry.wavelength_m[1]: must be >= 0.5 and <= 120"
bad "a band upside down" 's/wavelength_m: \[1.0, 60.0\]/wavelength_m: [60.0, 1.0]/' "catenary.random_geometry.wavelength_m[1]: must be greater than wavelength_m[0]"
bad "an unknown apply" 's/dropper_length_sd_mm: 3/apply: install/' "bad.yaml:21: catenary.random_geometry.apply: must be one of design, construction"
bad "a misspelt key" 's/dropper_length_sd_mm: 3/dropper_lenght_sd_mm: 3/' "bad.yaml:21: catenary.random_geometry.dropper_lenght_sd_mm: unknown key (did you mean 'dropper_length_sd_mm'?)"
tab() {  # NAME TABLE-TEXT EXPECTED
    printf '%b' "$2" >"$TMP/psd.csv"
    bad "$1" 's|psd: { A_m_rad: 4.0e-7, omega_r_rad_m: 0.05, omega_c_rad_m: 1.0 }|psd: { table_file: psd.csv }|' "$3"
}
tab "an empty PSD table" "wavelength_m,psd\n" "bad.yaml:19: catenary.random_geometry.psd.table_file: $TMP/psd.csv: needs at least two rows of numbers, got 0"
tab "a non-monotonic PSD table" "wavelength_m,psd\n0.5,1e-6\n10,1e-5\n5,1e-5\n100,1e-4\n" "catenary.random_geometry.psd.table_file: psd.csv: row 3: wavelength 5 m: the wavelengths must be strictly monotonic"
tab "a PSD table not covering the band" "0.5,1e-6\n30,1e-4\n" "catenary.random_geometry.wavelength_m: [1, 60] m reaches outside the PSD table's wavelengths [0.5, 30] m"
tab "a PSD table with a bad row" "0.5,1e-6\n30,oops\n" "catenary.random_geometry.psd.table_file: $TMP/psd.csv:2: expected two numbers"
printf 'wavelength_m,psd_m2_rad_m\n# from a measurement\n0.5,2e-8\n5,2e-6\n60,4e-4\n' >"$TMP/psd.csv"
sed 's|psd: { A_m_rad: 4.0e-7, omega_r_rad_m: 0.05, omega_c_rad_m: 1.0 }|psd: { table_file: psd.csv }|' "$M" >"$TMP/tab.yaml"
r run "$TMP/tab.yaml" --no-plots --quiet --out "$TMP/tab"
[ "$RC" -eq 0 ] && grep -q '"psd": "table"' "$TMP/tab/summary.json" && ok "a PSD table beside the model file: runs" || fail "PSD table" "$(err)"
printf 'x_m,z_mm\n0,0\n60,5\n120,0\n' >"$TMP/base.csv"
sed 's|    contact_stiffness_N_m: 50000|    contact_stiffness_N_m: 50000\n    base: { table_file: base.csv }|' "$M" >"$TMP/base.yaml"
r run "$TMP/base.yaml" --no-plots --quiet --ideal --out "$TMP/base_ideal"
r run "$TMP/base.yaml" --no-plots --quiet --out "$TMP/base"
p=""
[ "$RC" -eq 0 ] || p+="exit $RC: $(err); "
grep -q '"base_excitation": \[ { "index": 0, "kind": "position" }' "$TMP/base/summary.json" || p+="summary base_excitation; "
cmp -s "$TMP/base/contact.csv" "$TMP/run/contact.csv" && p+="the base table changes nothing; "
check "a base table over position from a file: runs, summary.json base_excitation, the force changes" "$p"
sed 's|    contact_stiffness_N_m: 50000|    contact_stiffness_N_m: 50000\n    base: { t_s: [0, 1, 0.5], z_mm: [0, 1, 2] }|' "$M" >"$TMP/bad.yaml"
r run "$TMP/bad.yaml" --no-plots --quiet --out "$TMP/badout"
[ "$RC" -eq 2 ] && has "$(cat "$TMP/err")" "bad.yaml:29: pantographs[0].base.t_s[2]: t_s 0.5: must be greater than the point before it" &&
    ok "bad input: a base table not increasing" || fail "bad base table" "exit $RC: $(err)"
sed 's|    contact_stiffness_N_m: 50000|    contact_stiffness_N_m: 50000\n    base: { seed: 2.5, psd: { A_m_rad: 1e-6, omega_r_rad_m: 0.1, omega_c_rad_m: 2 }, wavelength_m: [2, 200] }|' "$M" >"$TMP/bad.yaml"
r run "$TMP/bad.yaml" --no-plots --quiet --out "$TMP/badout"
[ "$RC" -eq 2 ] && has "$(cat "$TMP/err")" "bad.yaml:29: pantographs[0].base.seed: must be an integer" &&
    ok "bad input: a base seed that is not an integer" || fail "bad base seed" "exit $RC: $(err)"

# ------------------------------------------------------------------ montecarlo
MC=(montecarlo "$M" --samples 5 --seed 3 -j 2 --quiet --no-plots)
r "${MC[@]}" --out "$TMP/mc1"
p=""
[ "$RC" -eq 0 ] || p+="exit $RC: $(err); "
[ "$(head -n 1 "$TMP/mc1/results.csv" | cut -d, -f1-5)" = "sample,seed,status,mean_N,std_N" ] || p+="header; "
[ "$(awk -F, 'NR > 1 { printf "%s:%s ", $1, $2 }' "$TMP/mc1/results.csv")" = "0:3 1:4 2:5 3:6 4:7 " ] || p+="seeds S + i; "
[ -d "$TMP/mc1/ideal" ] && [ "$(ls "$TMP/mc1/sample-0000")" = "$(printf 'command.sh\nexit_code\nstderr.txt\nsummary.json')" ] || p+="folders; "
check "montecarlo: 5 samples, sample i with seed S + i, the ideal line, samples keep summary.json" "$p"
r "${MC[@]}" --out "$TMP/mc2"
cmp -s "$TMP/mc1/results.csv" "$TMP/mc2/results.csv" && ok "montecarlo: the same command gives a byte-identical results.csv" ||
    fail "montecarlo: identical" "$(diff "$TMP/mc1/results.csv" "$TMP/mc2/results.csv" | head -c 300)"
rm -rf "$TMP/mc2/sample-0003"
"$OLESIM" montecarlo "$M" --samples 5 --seed 3 -j 2 --no-plots --out "$TMP/mc2" >/dev/null 2>"$TMP/err"
has "$(cat "$TMP/err")" "resuming: 5 of 6 cases already done" && cmp -s "$TMP/mc1/results.csv" "$TMP/mc2/results.csv" &&
    ok "montecarlo: a rerun resumes (5 of 6 done) and gives the same results.csv" || fail "montecarlo: resume" "$(err)"
S="$TMP/mc1/summary.json"
p=""
for k in '"samples": 5' '"ok": 5' '"seed_keys": \["catenary.random_geometry.seed"\]' '"std_N": { "n": 5, "mean": ' '"mean_ci95": \[' \
         '"ideal_percentile": ' '"geometry_sigma_mm": { "n": 5'; do
    grep -q "$k" "$S" || p+="no $k; "
done
check "montecarlo: summary.json per statistic n, mean, sd, min, p5, p50, p95, max, mean_ci95, ideal, ideal_percentile" "$p"
mean=$(awk -F, 'NR > 1 { s += $5; n++ } END { printf "%.6g", s / n }' "$TMP/mc1/results.csv")
got=$(sed -n 's/.*"std_N": { "n": 5, "mean": \([0-9.]*\),.*/\1/p' "$S")
[ "$mean" = "$got" ] && ok "montecarlo: std_N's mean over results.csv ($mean) is summary.json's" || fail "montecarlo: mean" "$mean vs $got"
cat >"$TMP/case.yaml" <<EOF
name: random-bands
model: $ROOT/$M
speed_kmh: 250
bands:
  mean_N: [100, 130]
  std_N: [0, 31.5]
EOF
r montecarlo "$M" --samples 5 --seed 3 -j 2 --quiet --no-plots --case "$TMP/case.yaml" --out "$TMP/mc3"
inside=$(awk -F, 'NR > 1 && $5 <= 31.5' "$TMP/mc3/results.csv" | wc -l)
p=""
[ "$RC" -eq 0 ] || p+="exit $RC: $(err); "
grep -q "\"quantity\": \"std_N\", \"min\": 0, \"max\": 31.5, \"inside\": $inside, " "$TMP/mc3/summary.json" || p+="std_N band: not $inside inside; "
grep -q "\"pass\": $inside, \"pass_probability\": " "$TMP/mc3/summary.json" || p+="pass count; "
grep -q '"pass_probability_ci95": \[' "$TMP/mc3/summary.json" || p+="Wilson interval; "
cmp -s "$TMP/mc1/results.csv" "$TMP/mc3/results.csv" || p+="the case's speed (the model's) changed the samples; "
check "montecarlo --case: band shares ($inside of 5 inside the std_N band) and the pass probability with its interval" "$p"
r montecarlo "$M" --samples 2 --quiet --case "$TMP/case.yaml" --speed 200 --out "$TMP/mc4"
[ "$RC" -eq 2 ] && has "$(cat "$TMP/err")" "the bands of" && ok "montecarlo --case with another --speed: exit 2" || fail "case speed" "exit $RC"
r montecarlo tests/cli/small.yaml --samples 2 --quiet --out "$TMP/mc5"
[ "$RC" -eq 2 ] && has "$(cat "$TMP/err")" "has nothing random" && ok "montecarlo of a line without random inputs: exit 2" || fail "nothing random" "exit $RC: $(err)"
r montecarlo "$M" --quiet --out "$TMP/mc6"
[ "$RC" -eq 2 ] && has "$(cat "$TMP/err")" "--samples N is needed" && ok "montecarlo without --samples: exit 2" || fail "no samples" "exit $RC"
r montecarlo "$M" --samples 2 --partition x --out "$TMP/mc7"
[ "$RC" -eq 2 ] && ok "montecarlo --partition without --slurm: exit 2" || fail "partition" "exit $RC"

# ------------------------------------------------------------------ sweep --samples
r sweep "$M" --vary simulation.speed_kmh=150,250 --samples 3 -j 2 --quiet --no-plots --out "$TMP/sw"
p=""
[ "$RC" -eq 0 ] || p+="exit $RC: $(err); "
[ "$(($(wc -l < "$TMP/sw/results.csv") - 1))" -eq 8 ] || p+="not 8 cases (2 x (ideal + 3)); "
[ "$(awk -F, 'NR > 1 { printf "%s:%s ", $2, $3 }' "$TMP/sw/results.csv")" = "150: 150:1 150:2 150:3 250: 250:1 250:2 250:3 " ] || p+="keys and seeds; "
[ "$(head -n 1 "$TMP/sw/bands.csv" | cut -d, -f1-6)" = "simulation.speed_kmh,samples,mean_N_ideal,mean_N_p5,mean_N_p50,mean_N_p95" ] || p+="bands.csv header; "
[ "$(awk -F, 'NR > 1 { printf "%s:%s ", $1, $2 }' "$TMP/sw/bands.csv")" = "150:3 250:3 " ] || p+="bands.csv rows; "
ideal=$(awk -F, 'NR == 6 { print $7 }' "$TMP/sw/results.csv")
[ "$(awk -F, 'NR == 3 { print $7 }' "$TMP/sw/bands.csv")" = "$ideal" ] || p+="the ideal std_N of 250 km/h is not the ideal row's; "
check "sweep --samples: the ideal line and 3 samples per speed, bands.csv with the ideal value and p5 / p50 / p95" "$p"
cp "$TMP/sw/bands.csv" "$TMP/bands.before"; rm "$TMP/sw/bands.csv" "$TMP/sw/results.csv"
r sweep --collect "$TMP/sw" --quiet --no-plots
cmp -s "$TMP/bands.before" "$TMP/sw/bands.csv" && ok "sweep --collect of a --samples sweep: the same bands.csv" || fail "sweep --collect bands" "exit $RC: $(err)"
echo "random: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
