#!/usr/bin/env bash
# cms.sh PREFIX [FMAX_HZ]: component mode synthesis against the full model (bench/cms.c): the reference at
# 250 and 300 km/h, Newmark and IDA in turn, the component basis cost against the line's length, a 100-span
# line per simulated second; then where a CMS Newmark step goes (perf, when installed: the call chains of the
# run's samples under the step loop, summed by part).  Writes PREFIX-cms*.csv, PREFIX-cms-profile.csv and
# appends their tables to PREFIX.md.  `make bench` calls it; `make bench-cms` runs it alone (PREFIX:
# bench/results/<date>-cms); CMS_PROFILE_ONLY=1 writes the profile alone.
set -eu
cd "$(dirname "$0")/.."
out=$1; fmax=${2:-120}
export OPENBLAS_NUM_THREADS=1
if [ "${CMS_PROFILE_ONLY:-0}" = 0 ]; then
./build/bench_cms "$out" "$fmax" 5 1
{ echo; echo "component modes (each span's modes up to $fmax Hz) against the full model, in turn, one core: $(basename "$out")-cms.csv, -cms-summary.csv"; echo;
  awk -F, 'NR == 1 { print "| km/h | integrator | rounds | full integration s | CMS integration s | CMS / full (median of pairs) | largest statistic difference | d mean | d std | d stat max | d stat min | d max | d min | d uplift mm | all within 0.5 |"; print "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"; next }
           { printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $4, $5, $6, $7, $8, $9, $10, $11, $12, $13, $14, $15, $16 }' "$out-cms-summary.csv"
  echo; echo "the component basis (partition, components, eigen-solves, constraint modes; no cache) against the line: $(basename "$out")-cms-basis.csv"; echo;
  awk -F, 'NR == 1 { print "| spans | kind | components | FE DOFs | CMS unknowns | build s | of which bases s |"; print "|---|---|---|---|---|---|---|"; next }
           { printf "| %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $7 }' "$out-cms-basis.csv"
  echo; echo "a 100-span line at 300 km/h, Newmark 1 ms: $(basename "$out")-cms-long.csv"; echo;
  awk -F, 'NR == 1 { print "| travel m | pairs in turn | FE DOFs | simulated s | full integration s | CMS integration s | full per simulated s | CMS per simulated s | full / CMS (median of pairs) |"; print "|---|---|---|---|---|---|---|---|---|"; next }
           { printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", $2, $5, $6, $7, $8, $9, $10, $11, $12 }' "$out-cms-long.csv"; } >> "$out.md"
fi
if command -v perf > /dev/null && perf record -o /dev/null true > /dev/null 2>&1; then
    tmp=$(mktemp -d)
    trap 'rm -rf "$tmp"' EXIT
    run=(./build/olesim run models/en50318_2002.yaml --speed 300 --integrator newmark --reduction cms --fmax "$fmax"
         --modes-cache "$tmp/cache" --summary-only --no-plots --quiet --out "$tmp/run")
    "${run[@]}" > /dev/null 2>&1   # (fills the cache: the profiled run reads its components)
    perf record -q --call-graph dwarf -F 10000 -o "$tmp/perf.data" "${run[@]}" > /dev/null 2>&1
    # each sample's call chain, leaf first; below the step loop (ole_rnm_run) its part by the frames under it
    perf script -i "$tmp/perf.data" -F comm,ip,sym --inline 2> /dev/null | awk '
        function part(i,   a, b, j) {
            a = f[i - 1]; b = i > 2 ? f[i - 2] : "";
            if (a == "set_step") {
                for (j = i - 2; j >= 1; j--) if (f[j] ~ /^ole_band_|^ole_csc_mul/) return "interface: band solves and sparse products";
                if (b == "predict") return "span passes: predictor and the spans'"'"' loads on the interface";
                if (b == "finish" || b == "span_state") return "span passes: end state and rates";
                if (b == "lowrank") return "low-rank members: vectors and interface loads and their Gram matrix";
                if (b == "ole_lowrank_solve") return "the small system (pantographs and members)";
                return "dropper elongations and contact law (the set checks)";
            }
            if (a == "ole_csys_sample" && (b == "ole_csys_flush" || b == "ole_record_block")) return "recorder: the series written block by block";
            if (a == "ole_csys_flush") return "recorder: the series written block by block";
            if (a == "ole_csys_sample") return "recorder: recovered rows and contact samples";
            if (a == "ole_rnm_events") return "events (root finding)";
            return "the step loop (other)";
        }
        /^olesim/ { n = 0; next }
        /^$/ { if (n) { tot++; for (i = n; i >= 2; i--) if (f[i] == "ole_rnm_run") { sum[part(i)]++; integ++; break } } n = 0; next }
        { f[++n] = $2 }
        END { printf "part,percent_of_integration\n"; for (k in sum) printf "%s,%.1f\n", k, 100 * sum[k] / integ;
              printf "(integration of the whole run),%.1f\n", 100 * integ / tot }' > "$out-cms-profile.csv"
    { echo; echo "where a CMS Newmark step goes (reference, 300 km/h, $fmax Hz, components from the cache; perf call chains under the step loop, by part): $(basename "$out")-cms-profile.csv"; echo;
      echo "| part | % of the integration |"; echo "|---|---|"
      grep -v '^(' "$out-cms-profile.csv" | tail -n +2 | sort -t, -k2 -rn | awk -F, '{ printf "| %s | %s |\n", $1, $2 }'
      echo; grep '^(' "$out-cms-profile.csv" | awk -F, '{ printf "the integration is %s %% of the whole run (set-up, statics, the cache read, the summary)\n", $2 }'; } >> "$out.md"
else
    echo "cms.sh: perf is not available: no profile" >&2
fi
