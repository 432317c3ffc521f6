#!/usr/bin/env bash
# wires.sh OUT [REPEATS]: the cost of a catenary's extra wires, measured in turn (the machine is
# shared: each pair of runs back to back, the ratio pair by pair, the median of the pairs):
#   - models/stitched_system25_like.yaml against its twin without stitch wires
#     (models/unstitched_system25_like.yaml), 10 spans, the same mesh (0.25 m), 250 km/h, with
#     Newmark and with IDA: integration wall time per simulated second (summary.json timing_s);
#   - with OLESIM_BEFORE=PROGRAM (an olesim built from an earlier version): the two-wire reference
#     run (models/en50318_2002.yaml, 250 km/h) of this build against that one, Newmark and IDA.
# Writes OUT.csv (case, integrator, pair, wall_a_s, wall_b_s, simulated_s, ratio; a row "median"
# per case) and appends a table to OUT.md.  One core per run (OPENBLAS_NUM_THREADS=1).
set -eu
cd "$(dirname "$0")/.."
out=$1
reps=${2:-5}
prog=./build/olesim
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bench-wires.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
export OPENBLAS_NUM_THREADS=1

# integration wall time and simulated time of one run: "WALL SIM"
one() {   # PROGRAM MODEL INTEGRATOR DIR
    "$1" run "$2" --integrator "$3" --speed 250 --no-plots --quiet --out "$4" >/dev/null
    awk '/"simulated_s"/ { match($0, /"simulated_s": [0-9.e+-]+/); s = substr($0, RSTART + 15, RLENGTH - 15) }
         /"timing_s"/ { match($0, /"integration": [0-9.e+-]+/); w = substr($0, RSTART + 15, RLENGTH - 15) }
         END { print w, s }' "$4/summary.json"
}

echo "case,integrator,pair,wall_a_s,wall_b_s,simulated_s,ratio" > "$out.csv"
pairs() {   # CASE INTEGRATOR PROGRAM_A MODEL_A PROGRAM_B MODEL_B: REPEATS pairs, A then B
    local r wa wb s
    for r in $(seq 1 "$reps"); do
        read -r wa s < <(one "$3" "$4" "$2" "$tmp/a")
        read -r wb _ < <(one "$5" "$6" "$2" "$tmp/b")
        echo "$1,$2,$r,$wa,$wb,$s,$(awk -v a="$wa" -v b="$wb" 'BEGIN { printf "%.4f", a / b }')" >> "$out.csv"
    done
    awk -F, -v c="$1" -v i="$2" '$1 == c && $2 == i { r[n++] = $7 } END {
        for (a = 0; a < n; a++) for (b = a + 1; b < n; b++) if (r[b] < r[a]) { t = r[a]; r[a] = r[b]; r[b] = t }
        printf "%s,%s,median,,,,%.4f\n", c, i, n % 2 ? r[int(n / 2)] : 0.5 * (r[n / 2 - 1] + r[n / 2]) }' "$out.csv" >> "$out.csv"
}

for integ in newmark ida; do
    pairs stitched_vs_unstitched "$integ" "$prog" models/stitched_system25_like.yaml "$prog" models/unstitched_system25_like.yaml
done
if [ -n "${OLESIM_BEFORE:-}" ]; then
    for integ in newmark ida; do
        pairs reference_vs_before "$integ" "$prog" models/en50318_2002.yaml "$OLESIM_BEFORE" models/en50318_2002.yaml
    done
fi
{
    echo
    echo "catenaries of more wires (bench/wires.sh, $reps pairs in turn, one core; ratio: integration wall time per"
    echo "simulated second of the first model against the second, median of the pairs): $(basename "$out").csv"
    echo
    echo "| case | integrator | pairs | first: wall / simulated s | second: wall / simulated s | ratio (median) |"
    echo "|---|---|---|---|---|---|"
    awk -F, 'NR > 1 && $3 != "median" { k = $1 "," $2; n[k]++; a[k] += $4 / $6; b[k] += $5 / $6; if (!(k in o)) o[k] = ++m }
             NR > 1 && $3 == "median" { med[$1 "," $2] = $7 }
             END { for (k in o) key[o[k]] = k
                   for (j = 1; j <= m; j++) { k = key[j]; split(k, p, ",")
                       printf "| %s | %s | %d | %.4f | %.4f | %.3f |\n", p[1], p[2], n[k], a[k] / n[k], b[k] / n[k], med[k] } }' "$out.csv"
} >> "$out.md"
