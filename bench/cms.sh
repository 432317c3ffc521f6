#!/usr/bin/env bash
# cms.sh PREFIX [FMAX_HZ]: component mode synthesis against the full model (bench/cms.c): the reference at
# 250 and 300 km/h, Newmark and IDA in turn, the component basis cost against the line's length, a 100-span
# line per simulated second; then where a CMS Newmark step goes (perf, when installed: the run's samples
# by function, summed by part).  Writes PREFIX-cms*.csv, PREFIX-cms-profile.csv and appends their tables to
# PREFIX.md.  `make bench` calls it; `make bench-cms` runs it alone (PREFIX: bench/results/<date>-cms).
set -eu
cd "$(dirname "$0")/.."
out=$1; fmax=${2:-120}
export OPENBLAS_NUM_THREADS=1
./build/bench_cms "$out" "$fmax" 5 1
{ echo; echo "component modes (each span's modes up to $fmax Hz) against the full model, in turn, one core: $(basename "$out")-cms.csv, -cms-summary.csv"; echo;
  awk -F, 'NR == 1 { print "| km/h | integrator | rounds | full integration s | CMS integration s | CMS / full (median of pairs) | largest statistic difference | d mean | d std | d stat max | d stat min | d max | d min | d uplift mm | all within 0.5 |"; print "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"; next }
           { printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $4, $5, $6, $7, $8, $9, $10, $11, $12, $13, $14, $15, $16 }' "$out-cms-summary.csv"
  echo; echo "the component basis (partition, components, eigen-solves, constraint modes; no cache) against the line: $(basename "$out")-cms-basis.csv"; echo;
  awk -F, 'NR == 1 { print "| spans | kind | components | FE DOFs | CMS unknowns | build s | of which bases s |"; print "|---|---|---|---|---|---|---|"; next }
           { printf "| %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $7 }' "$out-cms-basis.csv"
  echo; echo "a 100-span line at 300 km/h, Newmark 1 ms: $(basename "$out")-cms-long.csv"; echo;
  awk -F, 'NR == 1 { print "| travel m | reduction | DOFs | simulated s | integration s | per simulated s |"; print "|---|---|---|---|---|---|"; next }
           { printf "| %s | %s | %s | %s | %s | %s |\n", $2, $4, $6, $7, $8, $10 }' "$out-cms-long.csv"; } >> "$out.md"
if command -v perf > /dev/null && perf record -o /dev/null true > /dev/null 2>&1; then
    tmp=$(mktemp -d)
    trap 'rm -rf "$tmp"' EXIT
    perf record -q -F 10000 -o "$tmp/perf.data" ./build/olesim run models/en50318_2002.yaml --speed 300 --integrator newmark \
        --reduction cms --fmax "$fmax" --no-modes-cache --no-plots --quiet --out "$tmp/run" > /dev/null 2>&1
    perf report -i "$tmp/perf.data" --no-children --stdio --sort sym 2> /dev/null | awk '
        /^ +[0-9.]+%/ { p = $1; sub("%", "", p); s = $NF;
            part = "other (set-up, statics, output files, kernel)";
            if (s ~ /span_predict|ole_cms_dots|ole_cms_axpys|rates|span_state|^step$|predict|finish/) part = "span passes (predictor, mass coupling, end state)";
            else if (s ~ /band_|ole_csc_mul|cfac/) part = "interface (band solves, interface matrices)";
            else if (s ~ /lowrank|ole_lowrank_solve|ole_lu_|gram|vhat|clvec/) part = "low-rank set (slack droppers, contact) and the small system";
            else if (s ~ /pool_eval|dgemv|crow|droppers|contact_geom|contact_u|contact_vec|contact_law|contact_eval|ole_system_contact|check/) part = "droppers and contact (rows of T, the laws)";
            else if (s ~ /line_forces|curvature|record|csys_sample|lift|element_loads|node_at_or_before/) part = "recorder (line forces, curvatures, samples)";
            else if (s ~ /eig|slice|dsbtrd|dlasr|dlartg|dsteqr|dgemm|dtbsv|dpbtr|dsyev|lanczos|arpack/) part = "components (eigen-solve: timed apart)";
            sum[part] += p }
        END { print "part,percent"; for (k in sum) printf "%s,%.1f\n", k, sum[k] }' > "$out-cms-profile.csv"
    { echo; echo "where a CMS Newmark run goes (reference, 300 km/h, $fmax Hz; perf samples of the whole run by function): $(basename "$out")-cms-profile.csv"; echo;
      echo "| part | % of the run |"; echo "|---|---|"; tail -n +2 "$out-cms-profile.csv" | sort -t, -k2 -rn | awk -F, '{ printf "| %s | %s |\n", $1, $2 }'; } >> "$out.md"
else
    echo "cms.sh: perf is not available: no profile" >&2
fi
