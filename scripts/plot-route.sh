#!/usr/bin/env bash
# plot-route.sh OUTDIR: plots a route run's folder (docs/commands.md "Output folder of a route run",
# src/output/route_output.c) with gnuplot, pantograph 0, each plot as OUTDIR/NAME.png and OUTDIR/NAME.svg
# (scripts/plot-lib.sh: written under a temporary name, checked whole, renamed): route_force (the
# filtered total force along the whole route as its envelope, min to max and the mean, per span on
# a route of 100 spans or more, else per bin: 20 km stay readable and the SVG small; section
# boundaries dashed, overlaps shaded), route_sections (sigma and Fm - 3 sigma per section as bars
# over its own chainage), route_uplift (largest uplift at every mast) and route_panels_K (four
# sections a page: the total force and each wire's share; every k-th sample, at most about 5000
# points a panel).  Silent on success; a message and exit 1 when an input or gnuplot is missing or
# a plot cannot be written: then no partial file is left and no route plot of an earlier run either.
# OLESIM_GNUPLOT names the gnuplot program (tests).  Needs bash, awk, gnuplot.
set -eu

die() { echo "plot-route: $*" >&2; exit 1; }

[ $# -eq 1 ] || die "usage: plot-route.sh OUTDIR"
out=${1%/}
[ -d "$out" ] || die "no such folder: $out"
plotdir=$(cd "$(dirname "$0")/plots" 2>/dev/null && pwd) || die "missing $(dirname "$0")/plots"
. "$(dirname "$0")/plot-lib.sh" || die "missing $(dirname "$0")/plot-lib.sh"
command -v awk >/dev/null 2>&1 || die "awk not found"
for f in contact.csv sections.csv overlaps.csv masts.csv summary.json; do
    [ -r "$out/$f" ] || die "missing input: $out/$f"
done
for f in common.gp route_force.gp route_sections.gp route_uplift.gp route_panels.gp; do
    [ -r "$plotdir/$f" ] || die "missing gnuplot script: $plotdir/$f"
done

tmp=$(mktemp -d "${TMPDIR:-/tmp}/plot-route.XXXXXX") || die "cannot create a temporary folder"
cleanup() {   # on failure: no route plot left that this call did not write whole
    local rc=$? f b
    rm -rf "$tmp"; rm -f "$out"/.plot.*.tmp."$$"
    if [ "$rc" -ne 0 ]; then
        for f in "$out"/route_*.png "$out"/route_*.svg; do
            [ -e "$f" ] || continue
            b=${f##*/}
            case "$plot_written" in *" $b "*) ;; *) rm -f "$f" ;; esac
        done
    fi
}
trap cleanup EXIT
plot_init || die "cannot plot"

# 1-based index of the header column NAME in CSV FILE
need_col() {
    local c; c=$(awk -F, -v name="$2" 'NR == 1 { for (i = 1; i <= NF; i++) { h = $i; gsub(/[ \t\r"]/, "", h)
        if (h == name) { print i; exit } } exit }' "$1")
    [ -n "$c" ] || die "$1: no column named $2"
    echo "$c"
}
num_after() {   # KEY in summary.json: the number after it
    awk -v key="\"$1\"" '{ s = s $0 } END { p = index(s, key); if (!p) exit; r = substr(s, p + length(key))
        sub(/^[ \t]*:[ \t]*/, "", r); if (match(r, /^[-+0-9.eE]+/)) print substr(r, 1, RLENGTH) }' "$out/summary.json"
}
str_after() {
    awk -v key="\"$1\"" '{ s = s $0 } END { p = index(s, key); if (!p) exit; r = substr(s, p + length(key))
        sub(/^[ \t]*:[ \t]*"/, "", r); sub(/".*$/, "", r); print r }' "$out/summary.json"
}

contact=$out/contact.csv
c_x=$(need_col "$contact" x_m); c_ff=$(need_col "$contact" force_filtered_N_0)
c_w1=$(need_col "$contact" wire1_0); c_f1=$(need_col "$contact" force1_N_0)
c_w2=$(need_col "$contact" wire2_0); c_f2=$(need_col "$contact" force2_N_0)
awk 'NR > 1 && NF { n++ } END { exit n < 2 }' "$contact" || die "$contact: fewer than 2 samples"
speed=$(num_after speed_kmh); name=$(str_after name); length=$(num_after length_m)
[ -n "$speed" ] && [ -n "$length" ] || die "$out/summary.json: no speed_kmh or route.length_m"
tag="${name:-route}, $speed km/h"

# sections (pantograph 0's rows): index, x0, x1 (last mast), own start and end, reached, sigma, Fm - 3 sigma
# (a quoted name may hold commas: quoted fields are replaced before splitting)
awk 'NR > 1 { gsub(/"[^"]*"/, "q"); split($0, f, ","); if (f[3] == 0) print f[1], f[4], f[4] + f[5], f[7], f[8], f[9], f[11], f[13] }' \
    "$out/sections.csv" > "$tmp/sec.txt"
n_sec=$(wc -l < "$tmp/sec.txt")
[ "$n_sec" -gt 0 ] || die "$out/sections.csv: no section"
awk '{ gsub(/"[^"]*"/, "q"); print }' "$out/sections.csv" > "$tmp/sections.csv"
awk -F, 'NR > 1 && $4 == 0 { print $5, $6 }' "$out/overlaps.csv" > "$tmp/ovl.txt"
# boundaries (own_m starts) dashed, overlaps shaded, section numbers at the top when there is room
awk -v n="$n_sec" '
    FILENAME == ARGV[1] { split($0, s, " "); $1 = s[1]; $2 = s[2]; printf "set object rect from %.10g, graph 0 to %.10g, graph 1 fc rgb \"#cfe2f3\" fs solid 0.6 noborder behind\n", $1, $2; next }
    { if (FNR > 1) printf "set arrow from %.10g, graph 0 to %.10g, graph 1 nohead back dt 2 lw 1 lc rgb \"#555555\"\n", $4, $4
      if (n <= 40) printf "set label \"%d\" at %.10g, graph 0.97 center front font \",9\" tc rgb \"#333333\"\n", $1, ($4 + $5) / 2 }' \
    "$tmp/ovl.txt" "$tmp/sec.txt" > "$tmp/marks.gp"
# the envelope of the filtered force per bin: per span (between consecutive masts) on a route of 100 spans
# or more, else about 3000 bins of at least 0.5 m; x of the contact point increases sample by sample
awk -F, 'NR > 1 { print $3 + 0 }' "$out/masts.csv" | sort -g -u > "$tmp/edges.txt"
n_edges=$(wc -l < "$tmp/edges.txt")
bin_note="per span"
[ "$n_edges" -gt 100 ] || bin_note=$(awk -v L="$length" 'BEGIN { w = L / 3000; if (w < 0.5) w = 0.5; printf "per %.3g m", w }')
awk -F, -v cx="$c_x" -v cf="$c_ff" -v L="$length" -v spans=$([ "$n_edges" -gt 100 ] && echo 1 || echo 0) '
    BEGIN { w = L / 3000; if (w < 0.5) w = 0.5 }
    FILENAME == ARGV[1] { e[ne++] = $1 + 0; next }
    FNR > 1 && NF { x = $cx + 0; f = $cf + 0
      if (spans) { while (j + 1 < ne && x > e[j + 1]) j++; b = j; c = j + 1 < ne ? (e[j] + e[j + 1]) / 2 : e[j] }
      else { b = int(x / w); c = (b + 0.5) * w }
      if (!(b in n)) { lo[b] = f; hi[b] = f; o[++m] = b; mid[b] = c }
      if (f < lo[b]) lo[b] = f; if (f > hi[b]) hi[b] = f; s[b] += f; n[b]++ }
    END { for (i = 1; i <= m; i++) { b = o[i]; printf "%.6f,%.6f,%.6f,%.6f\n", mid[b], lo[b], hi[b], s[b] / n[b] } }' \
    "$tmp/edges.txt" "$contact" > "$tmp/envelope.csv"
read -r xmin xmax < <(awk -F, 'NR == 1 { a = $1 } { b = $1 } END { print a, b }' "$tmp/envelope.csv")
# each section's samples (pantograph 0): x, filtered total, its wire's force, the other wires' force
# (every k-th sample: at most about 5000 points a panel, from the leading contact point's sample spacing)
dx=$(awk -F, -v cx="$c_x" 'NR == 2 { a = $cx } NR == 3 { print ($cx - a > 0 ? $cx - a : 1); exit }' "$contact")
awk -F, -v dx="$dx" -v cx="$c_x" -v cf="$c_ff" -v w1="$c_w1" -v f1="$c_f1" -v w2="$c_w2" -v f2="$c_f2" -v dir="$tmp" '
    FILENAME == ARGV[1] { split($0, s, " "); a[s[1]] = s[2]; b[s[1]] = s[3]; ns++
        stride[s[1]] = int((s[3] - s[2]) / dx / 5000) + 1; next }
    FNR > 1 && NF { x = $cx + 0; for (i = 0; i < ns; i++) if (x >= a[i] && x <= b[i]) {
        own = ($w1 == i ? $f1 : 0) + ($w2 == i ? $f2 : 0); tot = $f1 + $f2
        if (seen[i]++ % stride[i]) continue
        printf "%s,%s,%.6f,%.6f\n", x, $cf, own, tot - own > (dir "/sec_" i ".csv") } }' "$tmp/sec.txt" "$contact"
awk -F, 'NR > 1 { print $3 "," $4 "," ($1 % 2) }' "$out/masts.csv" > "$tmp/masts.csv"

cat > "$tmp/params.gp" <<EOP
plotdir = $(gp_quote "$plotdir")
tag = $(gp_quote "$tag")
bin_note = $(gp_quote "$bin_note")
envelope = $(gp_quote "$tmp/envelope.csv")
marks = $(gp_quote "$tmp/marks.gp")
sections = $(gp_quote "$tmp/sections.csv")
masts = $(gp_quote "$tmp/masts.csv")
xmin = $xmin; xmax = $xmax; route_length = $length
EOP
render() {   # NAME WIDTH HEIGHT SCRIPT [EXTRA COMMANDS]
    plot_render "$out" "$1" "$2" "$3" "load $(gp_quote "$tmp/params.gp"); ${5:-}" "$plotdir/$4.gp" || die "$1 not written"
}
render route_force 2400 700 route_force
render route_sections 2400 800 route_sections
render route_uplift 2400 600 route_uplift
# panels: four sections a page
page=0; k=0; : > "$tmp/page.gp"
flush_page() {
    [ "$k" -gt 0 ] || return 0
    page=$((page + 1))
    echo "n_panels = $k" >> "$tmp/page.gp"
    render "route_panels_$page" 1600 $((140 + 300 * k)) route_panels "load $(gp_quote "$tmp/page.gp")"
    k=0; : > "$tmp/page.gp"
}
while read -r i x0 x1 own0 own1 reached sd smin; do
    [ -s "$tmp/sec_$i.csv" ] || continue   # never reached by pantograph 0
    k=$((k + 1))
    { echo "f$k = $(gp_quote "$tmp/sec_$i.csv")"; echo "t$k = $(gp_quote "$(printf "section %d: %g - %g m" "$i" "$x0" "$x1")")"
      echo "a$k = $x0; b$k = $x1; o$k = $own0; e$k = $own1"; } >> "$tmp/page.gp"
    [ "$k" -lt 4 ] || flush_page
done < "$tmp/sec.txt"
flush_page
# route_panels of an earlier run beyond this run's pages
for f in "$out"/route_panels_*.png "$out"/route_panels_*.svg; do
    [ -e "$f" ] || continue
    p=${f##*_}; p=${p%.*}
    [ "$p" -le "$page" ] 2>/dev/null || rm -f "$f"
done
