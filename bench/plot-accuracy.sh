#!/usr/bin/env bash
# plot-accuracy.sh CSV OUTBASE [CROSSING.csv]: error against wall time, from bench_accuracy: the full
# model with IDA (labelled by rtol) and Newmark (labelled by step) at 0.25 m and 0.5 m elements, the
# modal reduction (labelled by N, basis cached) with Newmark 1 ms and 2 ms (also on the 0.5 m mesh) and
# IDA, and the component-mode reduction (labelled by f_max, components cached) with Newmark and IDA;
# with CROSSING.csv the crossing pairs of each reduction (its cheapest run within 0.5 N against the
# fastest full run within it) are circled.  OUTBASE.png/svg: the largest error of the 7 statistics;
# OUTBASE-sigma.png/svg: the error of sigma.
set -eu
csv=$1; out=$2; crossing=${3:-}
command -v gnuplot > /dev/null || { echo "plot-accuracy: gnuplot is missing" >&2; exit 1; }
gp=$(mktemp)
trap 'rm -f "$gp"' EXIT
# plot_one OUTFILE-BASE COLUMN YLABEL TITLE
plot_one() {
    local base=$1 c=$2 ylabel=$3 title=$4 term t cross=""
    # the crossing pairs of the metric (std_N: sigma, max: the largest error): circles at their wall time and error
    local metric=std_N; [ "$c" = 5 ] && metric=max
    if [ -n "$crossing" ] && [ -f "$crossing" ]; then
        cross=", \"< awk -F, '\$1 == \\\"$metric\\\" && \$7 != \\\"\\\" { print \$7 \\\",\\\" \$9; print \$12 \\\",\\\" \$13 }' '$crossing'\" using 1:(abs(\$2) < 1e-4 ? 1e-4 : abs(\$2)) with points pt 6 ps 3 lw 2 lc rgb 'black' title 'crossing pairs (0.5 N)'"
    fi
    for term in png svg; do
        if [ $term = png ]; then t="pngcairo size 1000,650"; else t="svg size 1000,650"; fi
        cat > "$gp" <<GP
set terminal $t
set output '$base.$term.tmp'
set datafile separator ','
set logscale xy
set grid
set key outside right
set xlabel 'wall time of the run (s): EN 50318 reference, 300 km/h, one core; reduced: cached basis'
set ylabel '$ylabel'
set title '$title'
set arrow from graph 0, first 0.5 to graph 1, first 0.5 nohead dt 2 lc rgb 'gray40'
set arrow from graph 0, first 0.05 to graph 1, first 0.05 nohead dt 3 lc rgb 'gray40'
set label '0.5 N' at graph 0.01, first 0.57 tc rgb 'gray40'
set label '0.05 N' at graph 0.01, first 0.058 tc rgb 'gray40'
e(c) = abs(column(c)) < 1e-4 ? 1e-4 : abs(column(c))
plot "< grep '^ida,' '$csv'" using 4:(e($c)) with linespoints pt 7 lw 2 title 'full IDA, 0.25 m', \\
     "< grep '^ida,' '$csv'" using 4:(e($c)):(sprintf('%.0e', column(2))) with labels left offset 1,0 font ',8' notitle, \\
     "< grep '^newmark,' '$csv'" using 4:(e($c)) with linespoints pt 5 lw 2 title 'full Newmark, 0.25 m', \\
     "< grep '^newmark,' '$csv'" using 4:(e($c)):(sprintf('%g ms', 1000 * column(3))) with labels offset 0,-1 font ',8' notitle, \\
     "< grep '^ida-h0.5m,' '$csv'" using 4:(e($c)) with linespoints pt 6 dt 2 lc rgb 'dark-violet' title 'full IDA, 0.5 m', \\
     "< grep '^newmark-h0.5m,' '$csv'" using 4:(e($c)) with linespoints pt 4 dt 2 lc rgb 'steelblue' title 'full Newmark, 0.5 m', \\
     "< grep '^modal-newmark,' '$csv'" using 4:(e($c)) with linespoints pt 9 lw 2 lc rgb 'red' title 'modal Newmark 1 ms', \\
     "< grep '^modal-newmark,' '$csv'" using 4:(e($c)):(sprintf('%d', column(14))) with labels offset 0,1 font ',8' tc rgb 'red' notitle, \\
     "< grep '^modal-newmark-2ms,' '$csv'" using 4:(e($c)) with linespoints pt 8 lw 2 lc rgb 'dark-red' title 'modal Newmark 2 ms', \\
     "< grep '^modal-newmark-2ms,' '$csv'" using 4:(e($c)):(sprintf('%d', column(14))) with labels offset 0,1 font ',8' tc rgb 'dark-red' notitle, \\
     "< grep '^modal-newmark-h0.5m,' '$csv'" using 4:(e($c)) with linespoints pt 10 dt 2 lc rgb 'salmon' title 'modal Newmark 1 ms, 0.5 m', \\
     "< grep '^modal-newmark-2ms-h0.5m,' '$csv'" using 4:(e($c)) with linespoints pt 12 dt 2 lc rgb 'brown' title 'modal Newmark 2 ms, 0.5 m', \\
     "< grep '^modal-ida,' '$csv'" using 4:(e($c)) with linespoints pt 11 lw 2 lc rgb 'dark-orange' title 'modal IDA', \\
     "< grep '^modal-ida,' '$csv'" using 4:(e($c)):(sprintf('%d', column(14))) with labels offset 0,-1 font ',8' tc rgb 'dark-orange' notitle, \\
     "< grep '^cms-newmark,' '$csv'" using 4:(e($c)) with linespoints pt 13 lw 2 lc rgb 'forest-green' title 'CMS Newmark 1 ms', \\
     "< grep '^cms-newmark,' '$csv'" using 4:(e($c)):(sprintf('%g Hz', column(18))) with labels offset 0,1 font ',8' tc rgb 'forest-green' notitle, \\
     "< grep '^cms-newmark-2ms,' '$csv'" using 4:(e($c)) with linespoints pt 12 lw 2 lc rgb 'dark-green' title 'CMS Newmark 2 ms', \\
     "< grep '^cms-newmark-h0.5m,' '$csv'" using 4:(e($c)) with linespoints pt 14 dt 2 lc rgb 'olive' title 'CMS Newmark 1 ms, 0.5 m', \\
     "< grep '^cms-newmark-2ms-h0.5m,' '$csv'" using 4:(e($c)) with linespoints pt 15 dt 2 lc rgb 'sea-green' title 'CMS Newmark 2 ms, 0.5 m', \\
     "< grep '^cms-ida,' '$csv'" using 4:(e($c)) with linespoints pt 3 ps 1.5 lw 2 lc rgb '#008080' title 'CMS IDA', \\
     "< grep '^cms-ida,' '$csv'" using 4:(e($c)):(sprintf('%g Hz', column(18))) with labels offset 0,-1 font ',8' tc rgb '#008080' notitle$cross
GP
        gnuplot "$gp"
        mv "$base.$term.tmp" "$base.$term"
    done
}
plot_one "$out" 5 'largest error of the 7 statistics (N, mm) against IDA rtol 1e-6' \
    'Accuracy against cost: full (tolerance, step, element), modal (N modes), CMS (f_{max})'
plot_one "$out-sigma" 7 'error of sigma (N) against IDA rtol 1e-6' \
    'Accuracy of sigma against cost: full (tolerance, step, element), modal (N modes), CMS (f_{max})'
