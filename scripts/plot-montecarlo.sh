#!/usr/bin/env bash
# plot-montecarlo.sh DIR: the plots of an `olesim montecarlo` folder, from DIR/results.csv (rows with
# status ok), DIR/running.csv and DIR/summary.json:
#   histograms.png/.svg    the samples' histograms of pantograph 0's mean_N, std_N, max_N, min_N,
#                          uplift_max_mm and contact_range_mm, the ideal line's value as a red line
#   running_mean.png/.svg  the running mean of mean_N, std_N, max_N and uplift_max_mm with its 95 %
#                          interval against the number of samples
# Each file is written under a temporary name and renamed (scripts/plot-lib.sh).  Needs bash, awk, gnuplot.
set -eu
die() { echo "plot-montecarlo: $*" >&2; exit 1; }
[ $# -eq 1 ] || die "usage: plot-montecarlo.sh DIR"
dir=$1
. "$(dirname "$0")/plot-lib.sh"
[ -r "$dir/results.csv" ] && [ -r "$dir/running.csv" ] && [ -r "$dir/summary.json" ] || die "$dir: no results.csv, running.csv and summary.json"
plot_init || die "cannot plot"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/plot-mc.XXXXXX") || die "cannot create a temporary folder"
trap 'rm -rf "$tmp"' EXIT

col() { awk -F, -v name="$1" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) { print i; exit } exit }' "$dir/results.csv"; }
ideal() {  # the ideal line's value of a statistic in summary.json (NaN: none)
    awk -v k="\"$1\": {" 'index($0, k) { s = substr($0, index($0, "\"ideal\": ") + 9); sub(/[ ,}].*/, "", s); print (s == "null" ? "NaN" : s); exit }' \
        "$dir/summary.json"
}
stats=(mean_N std_N max_N min_N uplift_max_mm contact_range_mm)
units=(N N N N mm mm)
cs=$(col status)
n=$(awk -F, -v c="$cs" 'NR > 1 && $c == "ok"' "$dir/results.csv" | wc -l)
[ "$n" -ge 1 ] || die "$dir/results.csv: no sample with status ok"
bins=$(awk -v n="$n" 'BEGIN { b = int(sqrt(n) + 0.5); print (b < 5 ? 5 : b > 40 ? 40 : b) }')
cmds="set multiplot layout 2,3 title 'olesim montecarlo: $n samples (red: the ideal line)'; set style fill solid 0.5 border -1; set grid ytics;"
for i in "${!stats[@]}"; do
    s=${stats[$i]}; c=$(col "$s"); [ -n "$c" ] || continue
    awk -F, -v c="$c" -v st="$cs" 'NR > 1 && $st == "ok" && $c != "" { print $c }' "$dir/results.csv" > "$tmp/$s.txt"
    [ -s "$tmp/$s.txt" ] || continue
    read -r lo hi < <(awk 'NR == 1 { a = $1; b = $1 } { if ($1 < a) a = $1; if ($1 > b) b = $1 } END { print a, b }' "$tmp/$s.txt")
    w=$(awk -v a="$lo" -v b="$hi" -v k="$bins" 'BEGIN { w = (b - a) / k; print (w > 0 ? w : 1) }')
    iv=$(ideal "$s")
    cmds="$cmds set title '$s'; set xlabel '$s (${units[$i]})'; set ylabel 'samples'; unset arrow;"
    [ "$iv" != NaN ] && cmds="$cmds set arrow from $iv, graph 0 to $iv, graph 1 nohead front lc rgb 'red' lw 2;"
    cmds="$cmds set boxwidth $w; bw = $w; lo = $lo; plot '$tmp/$s.txt' using (lo + bw * (floor(((\$1) - lo) / bw) + 0.5)):(1) smooth frequency with boxes lc rgb '#4060a0' notitle;"
done
cmds="$cmds unset multiplot"
plot_render "$dir" histograms 1500 900 "$cmds" || die "histograms not written"
run=$dir/running.csv
rc() { awk -F, -v name="$1" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) { print i; exit } exit }' "$run"; }
cmds="set datafile separator ','; set datafile missing 'null'; set multiplot layout 2,2 title 'olesim montecarlo: running mean and its 95 % interval'; set grid; set xlabel 'samples';"
for s in mean_N std_N max_N uplift_max_mm; do
    m=$(rc "$s"); l=$(rc "${s}_lo"); h=$(rc "${s}_hi")
    cmds="$cmds set title '$s'; set ylabel '$s'; plot '$run' using 1:$l:$h with filledcurves lc rgb '#b0c4e0' title '95 % interval', '' using 1:$m with lines lw 2 lc rgb '#203060' title 'mean';"
done
cmds="$cmds unset multiplot"
plot_render "$dir" running_mean 1200 900 "$cmds" || die "running_mean not written"
