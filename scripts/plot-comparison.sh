#!/usr/bin/env bash
# plot-comparison.sh OUTDIR: plots of a measured-data validation (EN 50318 second stage,
# `olesim validate CASE` with measured:) from OUTDIR/comparison.csv, spectrum.csv,
# passing.csv, geometry.csv and summary.json: compare_force (filtered force, model and
# measured, masts and droppers behind, the window shaded), compare_height (head height),
# compare_histogram (percent per bin, same bins, both normal curves) and compare_spectrum
# (PSDs with the span- and dropper-passing frequencies) and compare_alignment (correlation
# against shift, alignment.csv), each PNG and SVG.  Needs gnuplot.
set -eu
die() { echo "plot-comparison: $*" >&2; exit 1; }
[ $# -eq 1 ] || die "usage: plot-comparison.sh OUTDIR"
out=${1%/}
plotdir=$(cd "$(dirname "$0")/plots" 2>/dev/null && pwd) || die "missing $(dirname "$0")/plots"
GNUPLOT=${OLESIM_GNUPLOT:-gnuplot}
command -v "$GNUPLOT" >/dev/null 2>&1 || die "gnuplot not found (Debian: apt-get install gnuplot-nox)"
for f in comparison.csv spectrum.csv passing.csv alignment.csv geometry.csv summary.json; do
    [ -r "$out/$f" ] || die "missing input: $out/$f"
done
tmp=$(mktemp -d "${TMPDIR:-/tmp}/plot-comparison.XXXXXX") || die "cannot create a temporary folder"
trap 'rm -rf "$tmp"; rm -f "$out"/.plot-comparison.*.tmp.$$' EXIT
gp_quote() { printf "'%s'" "$(printf '%s' "$1" | sed "s/'/''/g")"; }

flat=$(tr -d '\n' < "$out/summary.json")
x0=$(echo "$flat" | sed -E 's/.*"window_m": \[([-0-9.e+]+), *([-0-9.e+]+)\].*/\1/')
x1=$(echo "$flat" | sed -E 's/.*"window_m": \[([-0-9.e+]+), *([-0-9.e+]+)\].*/\2/')
speed=$(echo "$flat" | sed -E 's/.*"speed_kmh": ([-0-9.e+]+).*/\1/')
name=$(echo "$flat" | sed -E 's/.*"name": "([^"]*)".*/\1/')
has_h=0; head -1 "$out/comparison.csv" | grep -q height_measured_m && has_h=1
awk -F, -v a="$x0" -v b="$x1" 'NR == 1 { next } { k = $1; x = $2 + 0; if (x < a - 0.05 * (b - a) || x > b + 0.05 * (b - a)) next
    if (k == "mast") printf "set arrow from %.10g, graph 0 to %.10g, graph 1 nohead back dt 2 lw 1 lc rgb \"#555555\"\n", x, x
    else if (k == "dropper") printf "set arrow from %.10g, graph 0 to %.10g, graph 0.035 nohead front lw 1.5 lc rgb \"#1e8449\"\n", x, x
    }' "$out/geometry.csv" > "$tmp/arrows.gp"
awk -F, 'NR == 1 { next } { c = $1 == "span" ? "#7d3c98" : "#1e8449"
    printf "set arrow from %.10g, graph 0 to %.10g, graph 1 nohead back dt 3 lw 1.2 lc rgb \"%s\"\n", $2, $2, c }' \
    "$out/passing.csv" > "$tmp/passing.gp"
fdrop=$(awk -F, '$1 == "dropper" { print $2 }' "$out/passing.csv")
cat > "$tmp/params.gp" <<EOP
plotdir = $(gp_quote "$plotdir")
comparison = $(gp_quote "$out/comparison.csv")
spectrum = $(gp_quote "$out/spectrum.csv")
alignment = $(gp_quote "$out/alignment.csv")
has_h = $has_h
arrows = $(gp_quote "$tmp/arrows.gp")
passing = $(gp_quote "$tmp/passing.gp")
tag = $(gp_quote "$name, $speed km/h")
x0 = $x0; x1 = $x1; speed = $speed
fdrop = ${fdrop:-10}
EOP
pngterm=png
"$GNUPLOT" -e "set terminal" </dev/null 2>&1 | grep -qw pngcairo && pngterm=pngcairo
render() {   # NAME WIDTH HEIGHT
    local ext term part
    for ext in png svg; do
        if [ "$ext" = png ]; then term="$pngterm size $2,$3 noenhanced"
        else term="svg size $2,$3 noenhanced background rgb 'white'"; fi
        part="$out/.plot-comparison.$1.$ext.tmp.$$"
        "$GNUPLOT" -e "set terminal $term; set output $(gp_quote "$part"); load $(gp_quote "$tmp/params.gp")" \
            "$plotdir/$1.gp" </dev/null >"$tmp/gnuplot.log" 2>&1 ||
            { cat "$tmp/gnuplot.log" >&2; die "gnuplot failed on $1.$ext"; }
        [ -s "$part" ] || die "gnuplot wrote nothing for $1.$ext (file system full?)"
        if [ "$ext" = png ]; then [ "$(tail -c 8 "$part" | od -An -tx1 | tr -d ' \n')" = 49454e44ae426082 ]
        else tail -c 64 "$part" | grep -q '</svg>'; fi || die "gnuplot wrote an incomplete $1.$ext (file system full?)"
        mv -f "$part" "$out/$1.$ext" || die "cannot rename $part to $out/$1.$ext"
    done
}
render compare_force 1400 600
[ $has_h -eq 0 ] || render compare_height 1400 600
render compare_histogram 1000 650
render compare_spectrum 1200 600
render compare_alignment 1100 550
