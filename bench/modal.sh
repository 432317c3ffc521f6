#!/usr/bin/env bash
# modal.sh PREFIX: the modal path's benchmarks, in one run: the eigen-solve (bench/eigen.c, with
# the basis cache), the modal runs against the full ones side by side (bench/modal.c), and the
# accuracy against cost with the modal curves and the crossing point (bench/accuracy.c);
# writes PREFIX-eigen.csv, -cache.csv, -modal.csv, -modal-summary.csv, -accuracy.csv, .png,
# -sigma.png, -crossing.csv and appends their tables to PREFIX.md.  `make bench` calls it;
# `make bench-modal` runs it alone (PREFIX: bench/results/<date>-modal).
set -eu
cd "$(dirname "$0")/.."
out=$1
export OPENBLAS_NUM_THREADS=1
./build/bench_eigen "$out-eigen.csv" "$out-cache.csv"
{ echo; echo "eigen-solve of the reference catenary (one core): $(basename "$out")-eigen.csv"; echo;
  awk -F, 'NR == 1 { print "| solver | modes | f_max Hz | CPU s | wall s | slices | max residual | max abs(PhiT M Phi - I) |"; print "|---|---|---|---|---|---|---|---|"; next }
           { printf "| %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $8, $9 }' "$out-eigen.csv"; } >> "$out.md"
{ echo; echo "basis cache (1800 modes, Newmark 1 ms, 300 km/h; first run a miss): $(basename "$out")-cache.csv"; echo;
  awk -F, 'NR == 1 { print "| run | modes_cache | eigen s | rest of the run s | whole run s | entry MB |"; print "|---|---|---|---|---|---|"; next }
           { printf "| %s | %s | %s | %s | %s | %s |\n", $1, $3, $4, $5, $6, $7 }' "$out-cache.csv"; } >> "$out.md"
./build/bench_modal "$out-modal.csv" "$out-modal-summary.csv"
{ echo; echo "modal against full, in turn (EN 50318 reference, 300 km/h, cached basis): $(basename "$out")-modal.csv, -modal-summary.csv"; echo;
  awk -F, 'NR == 1 { print "| integrator | modes | rounds | full integration s | modal integration s | full / modal | full run s | modal run s | full / modal |"; print "|---|---|---|---|---|---|---|---|---|"; next }
           { printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $7, $8, $9 }' "$out-modal-summary.csv"; } >> "$out.md"
./build/bench_accuracy "$out-accuracy.csv" "$out-crossing.csv"
bash bench/plot-accuracy.sh "$out-accuracy.csv" "$out-accuracy" "$out-crossing.csv"
{ echo; echo "accuracy against wall time (EN 50318, 300 km/h): $(basename "$out")-accuracy.csv, .png, -sigma.png"; echo;
  awk -F, 'NR == 1 { print "| run | rtol | step s | element m | modes | wall s | error of sigma | largest error | basis first s |"; print "|---|---|---|---|---|---|---|---|---|"; next }
           { printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $13, $14, $4, $7, $5, $15 }' "$out-accuracy.csv"
  echo; echo "crossing point (cheapest modal run against fastest full run, each within 0.5 N): $(basename "$out")-crossing.csv"; echo;
  awk -F, 'NR == 1 { print "| metric | modal run | N | step s | element m | basis first s | error | full run | setting | error | pairs in turn | modal wall s (median) | full wall s (median) | modal / full (median of pairs) | cheaper |"; print "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"; next }
           { printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, $3, $4, $5, $6, $8, $9, $10, $11, $13, $14, $15, $16, $17, $18 }' "$out-crossing.csv"; } >> "$out.md"
