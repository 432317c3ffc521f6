#!/usr/bin/env bash
# plot-elasticity.sh OUTDIR NAME TITLE LABEL=FILE.csv [LABEL=FILE.csv ...]: the static elasticity
# along a span of one or more models side by side (each FILE written by `olesim elasticity MODEL
# --csv FILE`: x_m,elasticity_mm_N), each curve labelled with its uniformity (max - min) /
# (max + min), as OUTDIR/NAME.png and OUTDIR/NAME.svg (plot-lib.sh: whole or absent).  E.g. a
# stitched catenary against its twin without stitch wires:
#   olesim elasticity models/stitched_system25_like.yaml --csv s.csv
#   olesim elasticity models/unstitched_system25_like.yaml --csv u.csv
#   scripts/plot-elasticity.sh . elasticity "System 25 imitation, span 5" stitched=s.csv unstitched=u.csv
# Needs bash, awk, gnuplot.
set -eu
die() { echo "plot-elasticity: $*" >&2; exit 1; }
[ $# -ge 4 ] || die "usage: plot-elasticity.sh OUTDIR NAME TITLE LABEL=FILE.csv [LABEL=FILE.csv ...]"
out=${1%/}; name=$2; title=$3; shift 3
[ -d "$out" ] || die "no such folder: $out"
. "$(dirname "$0")/plot-lib.sh" || die "missing $(dirname "$0")/plot-lib.sh"
plot_init || die "cannot plot"
plot="plot"; sep=" "
colours=("#b03a2e" "#1f4e9c" "#1e8449" "#7d3c98" "#f39c12")
i=0
for arg in "$@"; do
    label=${arg%%=*}; file=${arg#*=}
    [ "$label" != "$arg" ] && [ -r "$file" ] || die "not LABEL=FILE.csv, or unreadable: $arg"
    u=$(awk -F, 'NR > 1 && NF >= 2 { e = $2 + 0; if (n++ == 0 || e < lo) lo = e; if (n == 1 || e > hi) hi = e }
                 END { if (n < 2) exit 1; printf "%.1f", 100 * (hi - lo) / (hi + lo) }' "$file") || die "$file: fewer than 2 points"
    plot="$plot$sep$(gp_quote "$file") skip 1 using 1:2 with lines lw 2 lc rgb '${colours[$((i % 5))]}' title $(gp_quote "$label: uniformity $u %")"
    sep=", "; i=$((i + 1))
done
cmds="set datafile separator comma; set encoding utf8; set grid xtics ytics lc rgb '#d8d8d8'; set border lw 1.2;
set key opaque box lc rgb '#aaaaaa' top center; set tics out nomirror;
set title $(gp_quote "Static elasticity along the span (droppers taut) - $title");
set xlabel 'position x (m)'; set ylabel 'elasticity (mm/N)'; set yrange [0:*]; $plot"
plot_render "$out" "$name" 1200 620 "$cmds" || die "$name not written"
