#!/usr/bin/env bash
# plot-sweep-band.sh BANDS.csv KEY STAT [--out PREFIX]
#
# The band of a statistic over the random samples of an `olesim sweep --samples N` (bands.csv: one row
# per grid point) against a varied key: the p5 - p95 band shaded, the median (p50) as a line and the
# ideal line's value (run --ideal) as a line with points, e.g. sigma against speed:
#   scripts/plot-sweep-band.sh out/sweep-MODEL/bands.csv simulation.speed_kmh std_N
# Writes PREFIX.png and PREFIX.svg (default: beside BANDS.csv, band-KEY-STAT), each whole or not at
# all (scripts/plot-lib.sh).  Needs bash, awk and gnuplot.
set -eu
die() { echo "plot-sweep-band: $*" >&2; exit 1; }
[ $# -ge 3 ] || die "usage: plot-sweep-band.sh BANDS.csv KEY STAT [--out PREFIX]"
csv=$1; key=$2; stat=$3; shift 3
prefix=""
if [ $# -ge 2 ] && [ "$1" = --out ]; then prefix=$2; fi
[ -r "$csv" ] || die "cannot read $csv"
. "$(dirname "$0")/plot-lib.sh"
plot_init || die "cannot plot"
[ -n "$prefix" ] || prefix="$(dirname "$csv")/band-$(printf '%s' "$key" | tr -c 'A-Za-z0-9_.\n-' '_')-$stat"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/plot-band.XXXXXX") || die "cannot create a temporary folder"
trap 'rm -rf "$tmp"' EXIT
col() { awk -F, -v name="$1" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) { print i; exit } exit }' "$csv"; }
ck=$(col "$key"); [ -n "$ck" ] || die "$csv: no column $key"
ci=$(col "${stat}_ideal"); c5=$(col "${stat}_p5"); c50=$(col "${stat}_p50"); c95=$(col "${stat}_p95"); cn=$(col samples)
[ -n "$ci" ] && [ -n "$c5" ] && [ -n "$c50" ] && [ -n "$c95" ] || die "$csv: no columns ${stat}_ideal, _p5, _p50, _p95"
awk -F, -v k="$ck" -v a="$ci" -v b="$c5" -v c="$c50" -v d="$c95" -v n="$cn" 'NR > 1 {
    print $k, ($a == "" ? "NaN" : $a), ($b == "" ? "NaN" : $b), ($c == "" ? "NaN" : $c), ($d == "" ? "NaN" : $d), $n }' "$csv" |
    sort -g -k1,1 > "$tmp/data.txt"
[ -s "$tmp/data.txt" ] || die "$csv: no rows"
ns=$(awk 'NR == 1 { print $6 }' "$tmp/data.txt")
out=$(dirname "$prefix"); name=$(basename "$prefix")
cmds="set grid; set key top left; set xlabel '$key'; set ylabel '$stat';
set title 'olesim sweep: $stat over $ns random samples per point: p5 - p95, median, and the ideal line';
plot '$tmp/data.txt' using 1:3:5 with filledcurves lc rgb '#b0c4e0' title 'p5 - p95',
     '' using 1:4 with lines lw 2 lc rgb '#203060' title 'median (p50)',
     '' using 1:2 with linespoints pt 7 lw 2 lc rgb 'red' title 'ideal line'"
plot_render "$out" "$name" 1000 650 "$cmds" || die "$prefix not written"
