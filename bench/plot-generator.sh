#!/usr/bin/env bash
# plot-generator.sh OUT: the generator's figures from bench_generator's OUT-psd.csv and OUT-profile.csv:
# OUT-psd.png/.svg (the input PSD and the Welch spectrum of 200 realizations, log-log) and
# OUT-profile.png/.svg (one realization over the line).  Needs gnuplot (scripts/plot-lib.sh).
set -eu
out=$1
. "$(dirname "$0")/../scripts/plot-lib.sh"
plot_ledger=0   # bench/results is a record kept in git, not a run folder: no ledger there
plot_init
d=$(dirname "$out"); b=$(basename "$out")
plot_render "$d" "$b-psd" 1000 650 "set datafile separator ','; set logscale xy; set grid; set key bottom left;
set xlabel 'Omega (rad/m)'; set ylabel 'S (m^2/(rad/m))'; set format y '%.0e';
set title 'height-error PSD: input (rational, sigma 5 mm over [1, 120] m) and Welch of 200 realized profiles';
plot '$out-psd.csv' every ::1 using 1:(\$3 > 0 ? \$3 : 1/0) with points pt 7 ps 0.4 lc rgb '#4060a0' title 'Welch estimate',
     '' every ::1 using 1:(\$2 > 0 ? \$2 : 1/0) with lines lw 2 lc rgb 'red' title 'input PSD (the band)'"
plot_render "$d" "$b-profile" 1200 400 "set datafile separator ','; set grid; set xlabel 'x (m)'; set ylabel 'height error (mm)';
set title 'one realized contact-wire height-error profile (seed 0)';
plot '$out-profile.csv' every ::1 using 1:2 with lines lc rgb '#203060' notitle"
