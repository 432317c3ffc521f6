#!/usr/bin/env bash
# plot-sweep.sh RESULTS.csv KEY STAT... [--bands CASE.yaml]... [--out PREFIX] [--title TEXT]
#
# Plots statistics of an `olesim sweep` (results.csv) against a varied key, one
# panel per statistic, from the rows with status ok, sorted by KEY.  KEY and
# STAT are column names of results.csv, e.g.
#   scripts/plot-sweep.sh out/sweep-en50318_2002/results.csv simulation.speed_kmh std_N uplift_max_mm \
#       --bands validation/en50318/en50318-2002-250.yaml --bands validation/en50318/en50318-2002-300.yaml
# --bands draws the acceptance band [min, max] of a validation case
# (validation/SUITE/*.yaml, `bands:`) for every plotted statistic it names: a
# box at the case's speed when KEY is a speed (its name contains "speed"), else a
# horizontal band across the plot.  Writes PREFIX.png and PREFIX.svg (default
# PREFIX: the results folder/sweep-KEY), each under a temporary name, then
# renamed.  Needs bash, awk and gnuplot.
set -eu

die() { echo "plot-sweep: $*" >&2; exit 1; }
usage() { die "usage: plot-sweep.sh RESULTS.csv KEY STAT... [--bands CASE.yaml]... [--out PREFIX] [--title TEXT]"; }

csv=""; key=""; stats=(); bands=(); prefix=""; title=""
while [ $# -gt 0 ]; do
    case "$1" in
        --bands) [ $# -ge 2 ] || usage; bands+=("$2"); shift 2 ;;
        --out) [ $# -ge 2 ] || usage; prefix=$2; shift 2 ;;
        --title) [ $# -ge 2 ] || usage; title=$2; shift 2 ;;
        -h|--help) usage ;;
        -*) die "unknown option $1" ;;
        *) if [ -z "$csv" ]; then csv=$1; elif [ -z "$key" ]; then key=$1; else stats+=("$1"); fi; shift ;;
    esac
done
[ -n "$csv" ] && [ -n "$key" ] && [ ${#stats[@]} -gt 0 ] || usage
[ -r "$csv" ] || die "cannot read $csv"
command -v gnuplot >/dev/null 2>&1 || die "gnuplot not found (Debian: apt-get install gnuplot-nox)"
for b in ${bands[@]+"${bands[@]}"}; do [ -r "$b" ] || die "cannot read the validation case $b"; done
[ -n "$prefix" ] || prefix="$(dirname "$csv")/sweep-$(printf '%s' "$key" | tr -c 'A-Za-z0-9_.\n-' '_')"
[ -n "$title" ] || title="olesim sweep: $(basename "$(dirname "$csv")")"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/plot-sweep.XXXXXX") || die "cannot create a temporary folder"
trap '[ -n "${PLOT_SWEEP_KEEP:-}" ] || rm -rf "$tmp"; rm -f "$prefix".png.tmp.$$ "$prefix".svg.tmp.$$' EXIT

# CSV with quoted fields (RFC 4180, no line breaks inside fields) -> tab-separated
awk '
function split_csv(line, out,   n, i, c, f, q) {
    n = 0; f = ""; q = 0
    for (i = 1; i <= length(line); i++) {
        c = substr(line, i, 1)
        if (q) { if (c == "\"") { if (substr(line, i + 1, 1) == "\"") { f = f c; i++ } else q = 0 } else f = f c }
        else if (c == "\"") q = 1
        else if (c == ",") { out[++n] = f; f = "" }
        else if (c != "\r") f = f c
    }
    out[++n] = f
    return n
}
{ n = split_csv($0, a); s = a[1]; for (i = 2; i <= n; i++) s = s "\t" a[i]; print s }' "$csv" > "$tmp/all.tsv"

col() { awk -F'\t' -v name="$1" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) { print i; exit } exit }' "$tmp/all.tsv"; }
c_key=$(col "$key"); [ -n "$c_key" ] || die "$csv: no column named $key (columns: $(head -n 1 "$tmp/all.tsv" | tr '\t' ' '))"
c_status=$(col status); [ -n "$c_status" ] || die "$csv: no status column: not an olesim sweep results.csv?"
cols=()
for s in "${stats[@]}"; do
    c=$(col "$s"); [ -n "$c" ] || die "$csv: no column named $s"
    cols+=("$c")
done

# data: KEY then the statistics, rows with status ok and a numeric KEY, sorted by KEY
awk -F'\t' -v ck="$c_key" -v cs="$c_status" -v cols="${cols[*]}" '
BEGIN { n = split(cols, c, " ") }
NR == 1 { next }
$cs == "ok" && $ck ~ /^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$/ {
    s = $ck; for (i = 1; i <= n; i++) s = s "\t" ($c[i] == "" ? "NaN" : $c[i]); print s }' "$tmp/all.tsv" |
    sort -g -k1,1 > "$tmp/data.tsv"
n_ok=$(wc -l < "$tmp/data.tsv")
n_all=$(($(wc -l < "$tmp/all.tsv") - 1))
[ "$n_ok" -ge 1 ] || die "$csv: no case with status ok and a numeric $key"
read -r xmin xmax < <(awk '{ if (NR == 1 || $1 < a) a = $1; if (NR == 1 || $1 > b) b = $1 } END { print a, b }' "$tmp/data.tsv")

# bands: "case_name speed stat lo hi" per band line of every validation case
: > "$tmp/bands.txt"
for b in ${bands[@]+"${bands[@]}"}; do
    awk '
    /^name:/ { name = $2 }
    /^speed_kmh:/ { speed = $2 }
    /^bands:/ { inb = 1; next }
    inb && /^[^ \t#]/ { inb = 0 }
    inb && /^[ \t]+[A-Za-z_]+:[ \t]*\[/ {
        line = $0; sub(/#.*/, "", line); gsub(/[][,:]/, " ", line); split(line, f, " ")
        q[++n] = f[1] " " f[2] " " f[3] }
    END { for (i = 1; i <= n; i++) print (name == "" ? "case" : name), speed, q[i] }' "$b" >> "$tmp/bands.txt"
done

# one gnuplot script for both terminals
is_speed=0; case "$key" in *speed*) is_speed=1 ;; esac
np=${#stats[@]}
gp="$tmp/plot.gp"
{
    echo "set datafile separator '\t'"
    echo "set grid xtics ytics lc rgb '#d8d8d8' lw 1"
    echo "set border lw 1.2; set tics out nomirror"
    echo "set key opaque box lc rgb '#aaaaaa' samplen 2.5 spacing 1.2 left top"
    echo "set style fill transparent solid 0.25 border"
    awk -v a="$xmin" -v b="$xmax" 'BEGIN { d = (b - a) * 0.06; if (d == 0) d = (a == 0 ? 1 : 0.05 * (a < 0 ? -a : a)); printf "set xrange [%.10g:%.10g]\n", a - d, b + d }'
    echo "set multiplot layout $np,1 title $(printf "'%s'" "$(printf '%s' "$title ($n_ok of $n_all cases ok)" | sed "s/'/''/g")")"
    i=0
    for s in "${stats[@]}"; do
        i=$((i + 1))
        echo "unset object; unset label"
        label=$s
        case "$s" in
            *_N) label="$s (N)" ;; *_mm) label="$s (mm)" ;; *_pct) label="$s (%)" ;; *wall_s) label="$s (s)" ;;
        esac
        echo "set ylabel '$label'"
        if [ "$i" -eq "$np" ]; then echo "set xlabel '$key'"; else echo "unset xlabel"; fi
        # band objects and the y range that shows them
        awk -v s="$s" -v sp="$is_speed" -v a="$xmin" -v b="$xmax" '
            $3 == s { k++; w = (b - a) * 0.02; if (w <= 0) w = 2
                if (sp) printf "set object %d rect from %.10g, %.10g to %.10g, %.10g fc rgb \"#2e86c1\" fs transparent solid 0.25 border lc rgb \"#1b4f72\" back\n", k, $2 - w, $4, $2 + w, $5
                else printf "set object %d rect from graph 0, first %.10g to graph 1, first %.10g fc rgb \"#2e86c1\" fs transparent solid 0.15 noborder back\n", k, $4, $5
                printf "set label %d \"%s\" at %.10g, %.10g %s font \",9\" tc rgb \"#1b4f72\" front\n", k, $1 " band", sp ? $2 : a, $5, sp ? "center offset 0,0.7" : "left offset 0.5,0.7"
                lo = (lo == "" || $4 < lo) ? $4 : lo; hi = (hi == "" || $5 > hi) ? $5 : hi }
            END { if (k) printf "band_lo = %.10g; band_hi = %.10g\n", lo, hi; else print "band_lo = NaN; band_hi = NaN" }' "$tmp/bands.txt"
        echo "set autoscale y"   # stats filters by the current range: the previous panel's
        echo "stats '$tmp/data.tsv' using $((i + 1)) name 'S' nooutput"
        echo "lo = S_min; hi = S_max; if (band_lo == band_lo) { lo = (band_lo < lo ? band_lo : lo); hi = (band_hi > hi ? band_hi : hi) }"
        echo "pad = (hi - lo) * 0.12; if (pad == 0) { pad = (hi == 0 ? 1 : abs(hi) * 0.1) }"
        echo "set yrange [lo - pad : hi + 1.6 * pad]"
        echo "plot '$tmp/data.tsv' using 1:$((i + 1)) with linespoints lw 2 pt 7 ps 1.1 lc rgb '#b03a2e' title '$s'$( [ -s "$tmp/bands.txt" ] && awk -v s="$s" '$3 == s { f = 1 } END { exit !f }' "$tmp/bands.txt" && echo ", NaN with boxes fc rgb '#2e86c1' title 'EN 50318 acceptance band'")"
    done
    echo "unset multiplot"
} > "$gp"

pngterm=png
gnuplot -e "set terminal" </dev/null 2>&1 | grep -qw pngcairo && pngterm=pngcairo
h=$((300 + 280 * np))
for ext in png svg; do
    if [ "$ext" = png ]; then term="$pngterm size 1100,$h noenhanced"
    else term="svg size 1100,$h noenhanced background rgb 'white'"; fi
    part="$prefix.$ext.tmp.$$"
    mkdir -p "$(dirname "$prefix")"
    gnuplot -e "set terminal $term; set output '$part'" "$gp" </dev/null >"$tmp/gnuplot.log" 2>&1 ||
        { cat "$tmp/gnuplot.log" >&2; die "gnuplot failed on $prefix.$ext"; }
    [ -s "$part" ] || die "gnuplot wrote nothing for $prefix.$ext (file system full?)"
    mv -f "$part" "$prefix.$ext"
done
echo "plot-sweep: $prefix.png, $prefix.svg ($n_ok of $n_all cases ok)"
