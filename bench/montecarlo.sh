#!/usr/bin/env bash
# montecarlo.sh [OUT]: `make bench-montecarlo`: the Monte Carlo's targets on the reference line as
# built (models/en50318_2002_as_built.yaml, 300 km/h, Newmark):
#   - per-sample overhead: 10 single sample runs as montecarlo runs them (`run --summary-only`),
#     each process's wall time against its integration (summary.json timing_s): overhead = wall -
#     integration (start-up, model file, statics, post-processing, writing) over wall;
#   - 100 samples at -j 2 against 100 single runs one after the other (the median single run's
#     wall x the runs montecarlo makes: 100 samples and the ideal line);
#   - where the ideal line falls in the samples' distribution (summary.json ideal_percentile);
#   - the generator's figures (bench/generator.c, bench/plot-generator.sh): OUT-gen-psd.png, -profile.png.
# Writes OUT.csv (default bench/results/<date>-montecarlo), OUT-runs.csv and OUT.md; the Monte Carlo's
# folder (with its plots) is OUT-mc/.  The machine is shared: quote the ratios of one run.
set -eu
cd "$(dirname "$0")/.."
export OPENBLAS_NUM_THREADS=1   # as montecarlo runs its samples (one core each)
out=${1:-bench/results/$(date -u +%Y%m%dT%H%MZ)-montecarlo}
M=models/en50318_2002_as_built.yaml
O=build/olesim
RUN=(--speed 300 --integrator newmark --no-plots --quiet)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
now() { date +%s.%N; }
echo "run,seed,wall_s,setup_s,static_s,integration_s,post_s,overhead_s,overhead_pct" > "$out-runs.csv"
for s in 1 2 3 4 5 6 7 8 9 10; do
    t0=$(now)
    "$O" run "$M" "${RUN[@]}" --summary-only --set catenary.random_geometry.seed=$s --out "$tmp/s$s"
    t1=$(now)
    sed -n 's/.*"timing_s": { "setup": \([0-9.]*\), "static": \([0-9.]*\), "eigen": [0-9.]*, "integration": \([0-9.]*\), "post": \([0-9.]*\).*/\1 \2 \3 \4/p' \
        "$tmp/s$s/summary.json" | awk -v s="$s" -v a="$t0" -v b="$t1" '{ w = b - a; o = w - $3;
        printf "single,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.2f\n", s, w, $1, $2, $3, $4, o, 100 * o / w }' >> "$out-runs.csv"
done
single=$(awk -F, 'NR > 1 { print $3 }' "$out-runs.csv" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2) }')
ovh=$(awk -F, 'NR > 1 { print $9 }' "$out-runs.csv" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2) }')
rm -rf "$out-mc"
t0=$(now)
"$O" montecarlo "$M" --samples 100 -j 2 "${RUN[@]}" --out "$out-mc"
t1=$(now)
mc=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
ratio=$(awk -v m="$mc" -v s="$single" 'BEGIN { printf "%.3f", m / (101 * s) }')
pct() {  # STAT: mean,p5,p50,p95,ideal,ideal_percentile of summary.json's statistics
    awk -v k="\"$1\": {" 'index($0, k) == 5 {
        n = split("mean p5 p50 p95 ideal ideal_percentile", f, " "); s = ""
        for (i = 1; i <= n; i++) { t = $0; j = index(t, "\"" f[i] "\": "); t = substr(t, j + length(f[i]) + 4); sub(/[,} ].*/, "", t); s = s (i > 1 ? "," : "") t }
        print s; exit }' "$out-mc/summary.json"
}
{
    echo "quantity,value"
    echo "single_run_wall_median_s,$single"
    echo "per_sample_overhead_median_pct,$ovh"
    echo "montecarlo_100_samples_j2_wall_s,$mc"
    echo "montecarlo_over_101_single_runs,$ratio"
    for k in std_N mean_N max_N min_N uplift_max_mm; do echo "ideal_percentile_$k,$(pct $k | cut -d, -f6)"; done
} > "$out.csv"
{
    echo "# olesim Monte Carlo benchmark $(basename "$out")"
    echo
    echo "machine: $(nproc) cores (shared), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); model $M at 300 km/h, Newmark"
    echo
    echo "| run | seed | wall s | setup s | static s | integration s | post s | overhead s | overhead % |"
    echo "|---|---|---|---|---|---|---|---|---|"
    awk -F, 'NR > 1 { printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $7, $8, $9 }' "$out-runs.csv"
    echo
    echo "median single run $single s; median per-sample overhead $ovh % (target <= 5 %)"
    echo "100 samples at -j 2 (and the ideal line): $mc s = $ratio x 101 single runs (target <= 0.6)"
    echo
    echo "| statistic | mean | p5 | p50 | p95 | ideal line | its percentile |"
    echo "|---|---|---|---|---|---|---|"
    for k in mean_N std_N max_N min_N uplift_max_mm; do pct $k | awk -F, -v k="$k" '{ printf "| %s | %s | %s | %s | %s | %s | %s |\n", k, $1, $2, $3, $4, $5, $6 }'; done
} > "$out.md"
bash scripts/plot-montecarlo.sh "$out-mc"   # the histograms and the running mean (the samples ran without plots)
echo "load average during the run: $(cut -d' ' -f1-3 /proc/loadavg) ($(nproc) cores)" >> "$out.md"
rm -rf "$out-mc"/sample-* "$out-mc"/ideal   # the samples' folders: their numbers are in results.csv
./build/bench_generator "$out-gen" | tee -a "$out.md"
bash bench/plot-generator.sh "$out-gen"
cat "$out.md"
