#!/usr/bin/env bash
# plot-accuracy.sh CSV OUTBASE: largest statistic error against wall time for
# IDA (labelled by rtol) and Newmark (labelled by step), from bench_accuracy.
set -eu
csv=$1; out=$2
command -v gnuplot > /dev/null || { echo "plot-accuracy: gnuplot is missing" >&2; exit 1; }
gp=$(mktemp)
trap 'rm -f "$gp"' EXIT
for term in png svg; do
    if [ $term = png ]; then t="pngcairo size 900,600"; else t="svg size 900,600"; fi
    cat > "$gp" <<GP
set terminal $t
set output '$out.$term.tmp'
set datafile separator ','
set logscale xy
set grid
set key top right
set xlabel 'wall time of the run (s), EN 50318 reference at 300 km/h, one core'
set ylabel 'largest error of the 7 statistics (N, mm) against IDA rtol 1e-6'
set title 'Accuracy against cost: IDA (tolerance) and Newmark (time step)'
set arrow from graph 0, first 0.2 to graph 1, first 0.2 nohead dt 2 lc rgb 'gray40'
set arrow from graph 0, first 0.05 to graph 1, first 0.05 nohead dt 3 lc rgb 'gray40'
set label '0.2 N' at graph 0.01, first 0.23 tc rgb 'gray40'
set label '0.05 N' at graph 0.01, first 0.058 tc rgb 'gray40'
ida(c) = strcol(1) eq 'ida' ? column(c) : NaN
nm(c) = strcol(1) eq 'newmark' ? column(c) : NaN
plot '$csv' using (ida(4)):(ida(5)) with linespoints pt 7 lw 2 title 'IDA', \
     '$csv' using (ida(4)):(ida(5)):(sprintf('rtol %.0e', column(2))) with labels left offset 1,0 font ',9' notitle, \
     '$csv' using (nm(4)):(nm(5)) with linespoints pt 5 lw 2 title 'Newmark', \
     '$csv' using (nm(4)):(nm(5)):(sprintf('%g ms', 1000 * column(3))) with labels offset 0,-1 notitle
GP
    gnuplot "$gp"
    mv "$out.$term.tmp" "$out.$term"
done
