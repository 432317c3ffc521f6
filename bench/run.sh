#!/usr/bin/env bash
# run.sh: `make bench`: runs the benchmark cases (bench/bench.c), the one-core
# streaming rate (bench/membw.c) and the accuracy-against-cost curve
# (bench/accuracy.c, with the modal curves and the crossing point), the cost of a route's
# outputs (bench/route_output.c) and of a route against its length (bench/route.c, Newmark and
# IDA); writes bench/results/<date>.csv, -membw.csv, -eigen.csv, -cache.csv, -accuracy.csv,
# -crossing.csv, -route-output.csv, -route.csv
# and .png, and a .md with the machine described.  Quote ratios from one run:
# the machine is shared.  (The no-allocation-in-the-loop check is tests/valgrind.sh.)
set -eu
cd "$(dirname "$0")/.."
stamp=$(date -u +%Y%m%dT%H%MZ)
out=bench/results/$stamp
./build/bench_bench "$out.csv" "$@"
{
    echo "# olesim benchmark $stamp"
    echo
    echo "machine: $(nproc) cores, $(awk '/MemTotal/ { printf "%.0f GiB", $2 / 1048576 }' /proc/meminfo), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); $(. /etc/os-release; echo "$PRETTY_NAME"); one core per case"
    echo
    awk -F, 'NR == 1 { print "| case | integrator | reduction | spans | unknowns | simulated s | wall s | wall / simulated | steps | factorizations | events | peak MB | eigen s |"; print "|---|---|---|---|---|---|---|---|---|---|---|---|---|"; next }
             { printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $7, $8, $9, $12, $13, $14, $16 }' "$out.csv"
} > "$out.md"
# the streaming rate at the working sets of the span cases just run (their unknowns)
./build/bench_membw "$out-membw.csv" $(awk -F, '$1 ~ /^spans/ && $2 == "newmark" && $5 != "" { print $5 }' "$out.csv")
{ echo; echo "one-core streaming rate (STREAM triad) at each catenary's working set, and the step it allows (288 bytes per unknown): $(basename "$out")-membw.csv"; echo;
  awk -F, 'NR == 1 { print "| unknowns | working set MB | GB/s | floor us / step |"; print "|---|---|---|---|"; next }
           { printf "| %s | %s | %s | %s |\n", $1, $2, $3, $4 }' "$out-membw.csv"; } >> "$out.md"
./build/bench_eigen "$out-eigen.csv" "$out-cache.csv"
{ echo; echo "eigen-solve of the reference catenary (one core): $(basename "$out")-eigen.csv"; echo;
  awk -F, 'NR == 1 { print "| solver | modes | f_max Hz | CPU s | wall s | slices | max residual | max abs(PhiT M Phi - I) |"; print "|---|---|---|---|---|---|---|---|"; next }
           { printf "| %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $8, $9 }' "$out-eigen.csv"; } >> "$out.md"
{ echo; echo "basis cache (1800 modes, Newmark 1 ms, 300 km/h; first run a miss): $(basename "$out")-cache.csv"; echo;
  awk -F, 'NR == 1 { print "| run | modes_cache | eigen s | rest of the run s | whole run s | entry MB |"; print "|---|---|---|---|---|---|"; next }
           { printf "| %s | %s | %s | %s | %s | %s |\n", $1, $3, $4, $5, $6, $7 }' "$out-cache.csv"; } >> "$out.md"
./build/bench_accuracy "$out-accuracy.csv" "$out-crossing.csv"
bash bench/plot-accuracy.sh "$out-accuracy.csv" "$out-accuracy"
{ echo; echo "accuracy against wall time (EN 50318, 300 km/h): $(basename "$out")-accuracy.csv, .png, -sigma.png"; echo;
  awk -F, 'NR == 1 { print "| run | rtol | step s | element m | modes | wall s | error of sigma | largest error | basis first s |"; print "|---|---|---|---|---|---|---|---|---|"; next }
           { printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $13, $14, $4, $7, $5, $15 }' "$out-accuracy.csv"
  echo; echo "crossing point (cheapest modal run against fastest full run, each within 0.5 N): $(basename "$out")-crossing.csv"; echo;
  awk -F, 'NR == 1 { print "| metric | modal run | N | step s | element m | basis first s | error | full run | setting | error | pairs in turn | modal wall s (median) | full wall s (median) | modal / full (median of pairs) | cheaper |"; print "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"; next }
           { printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, $3, $4, $5, $6, $8, $9, $10, $11, $13, $14, $15, $16, $17, $18 }' "$out-crossing.csv"; } >> "$out.md"
./build/bench_route_output "$out-route-output.csv"
{ echo; echo "a route run's outputs (post-processing, files, plots) on synthetic routes of 1300 m sections, two pantographs, 200 km/h, 1 kHz: $(basename "$out")-route-output.csv"; echo;
  awk -F, 'NR == 1 { print "| sections | length m | samples | postprocess s | write s | plot s | folder MB |"; print "|---|---|---|---|---|---|---|"; next }
           { printf "| %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $7 }' "$out-route-output.csv"; } >> "$out.md"
./build/bench_route "$out-route.csv" 20 1
{ echo; echo "route length against cost (tension sections of 20 x 60 m, 3-span overlaps, 200 km/h, one pantograph; ratio: cost per simulated second against the one-section route of the same integrator): $(basename "$out")-route.csv"; echo;
  awk -F, 'NR == 1 { print "| case | integrator | sections | route m | simulated s | wall s | wall / simulated | ratio | most active | peak MB |"; print "|---|---|---|---|---|---|---|---|---|---|"; next }
           { printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $7, $8, $9, $10 }' "$out-route.csv"; } >> "$out.md"
cat "$out.md"
echo "bench: wrote $out.csv, $out-membw.csv, $out-eigen.csv, $out-cache.csv, $out-accuracy.csv, $out-crossing.csv, $out-route-output.csv, $out-route.csv and $out.md"
