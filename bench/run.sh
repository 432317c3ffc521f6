#!/usr/bin/env bash
# run.sh: `make bench`: runs the benchmark cases (bench/bench.c), the one-core
# streaming rate (bench/membw.c), the modal path (bench/modal.sh: eigen-solve, basis cache,
# modal against full side by side, the accuracy-against-cost curve with the crossing point), component modes
# (bench/cms.sh: against full in turn, basis cost against the line, a 100-span line, profile), the cost of a route's
# outputs (bench/route_output.c) and of a route against its length (bench/route.c, Newmark and
# IDA); writes bench/results/<date>.csv, -membw.csv, -eigen.csv, -cache.csv, -modal.csv,
# -modal-summary.csv, -accuracy.csv, -crossing.csv, -cms.csv, -cms-summary.csv, -cms-basis.csv, -cms-long.csv,
# -cms-profile.csv, -route-output.csv, -route.csv, -step.csv (the step API's time per step, bench/step.c),
# -wires.csv (bench/wires.sh)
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
bash bench/modal.sh "$out"   # the modal path: eigen-solve, cache, side by side, accuracy and crossing
bash bench/cms.sh "$out"     # component modes: the targets, basis cost against the line, the 100-span line, profile
./build/bench_route_output "$out-route-output.csv"
{ echo; echo "a route run's outputs (post-processing, files, plots) on synthetic routes of 1300 m sections, two pantographs, 200 km/h, 1 kHz: $(basename "$out")-route-output.csv"; echo;
  awk -F, 'NR == 1 { print "| sections | length m | samples | postprocess s | write s | plot s | folder MB |"; print "|---|---|---|---|---|---|---|"; next }
           { printf "| %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $7 }' "$out-route-output.csv"; } >> "$out.md"
./build/bench_route "$out-route.csv" 20 1
{ echo; echo "route length against cost (tension sections of 20 x 60 m, 3-span overlaps, 200 km/h, one pantograph; ratio: cost per simulated second against the one-section route of the same integrator): $(basename "$out")-route.csv"; echo;
  awk -F, 'NR == 1 { print "| case | integrator | sections | route m | simulated s | wall s | wall / simulated | ratio | most active | peak MB |"; print "|---|---|---|---|---|---|---|---|---|---|"; next }
           { printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $7, $8, $9, $10 }' "$out-route.csv"; } >> "$out.md"
./build/bench_step "$out-step.csv" --rt --paced   # the step API against a 1 kHz rig's budget, as a rig runs it
{ echo; echo "the step API (olesim.h, stepping from outside): each ole_step of the reference model's whole run timed, full Newmark 1 ms, one core: $(basename "$out")-step.csv"; echo;
  awk -F, 'NR == 1 { print "| case | km/h | steps | median us | 99th us | 99.9th us | worst us | 99.9th / 1 ms | allocations |"; print "|---|---|---|---|---|---|---|---|---|"; next }
           { printf "| %s | %s | %s | %s | %s | %s | %s | %.1f %% | %s |\n", $1, $3, $4, $5, $6, $7, $8, 100 * $10, $11 }' "$out-step.csv"; } >> "$out.md"
bash bench/wires.sh "$out-wires"   # stitched against unstitched (OLESIM_BEFORE=PROGRAM: the reference against an earlier build)
cat "$out-wires.md" >> "$out.md" && rm -f "$out-wires.md"
cat "$out.md"
echo "bench: wrote $out.csv, $out-membw.csv, $out-eigen.csv, $out-cache.csv, $out-modal.csv, $out-modal-summary.csv, $out-accuracy.csv, $out-crossing.csv, $out-cms*.csv, $out-route-output.csv, $out-route.csv, $out-step.csv, $out-wires.csv and $out.md"
