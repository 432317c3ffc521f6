#!/usr/bin/env bash
# plot-run.sh OUTDIR: plots an `olesim run` output folder (docs/commands.md "Output folder of run";
# quantities of EN 50318:2002 "Processing of results") with gnuplot: force_position, force_window,
# uplift_240, histogram, head_position (head height of every pantograph) and span_stats (spans.csv), each as
# OUTDIR/NAME.png and OUTDIR/NAME.svg, written to a temporary name, checked complete (PNG ends
# with its IEND chunk, SVG with </svg>) and renamed; snapshots (wire shapes at the --snapshot
# positions) when OUTDIR/snapshots.csv exists.  force_position's axis is scaled to the raw
# force between the second and the second-to-last mast (away from the anchored ends, where
# the end spike would set it); anything beyond is clipped and a note says so.  Silent on
# success; a message and exit 1 when gnuplot or an input is missing or a plot cannot be
# written (a full disk): then no partial file is left and no plot of an earlier run either
# (the plots written completely by this call stay).  OLESIM_GNUPLOT names the gnuplot program
# (tests).  Pantograph 0 (head_position: all); contact.csv's x_m is the leading pantograph's
# contact point.  Needs bash, awk, gnuplot.
set -eu

die() { echo "plot-run: $*" >&2; exit 1; }

[ $# -eq 1 ] || die "usage: plot-run.sh OUTDIR"
out=${1%/}
[ -d "$out" ] || die "no such folder: $out"
plotdir=$(cd "$(dirname "$0")/plots" 2>/dev/null && pwd) || die "missing $(dirname "$0")/plots"
. "$(dirname "$0")/plot-lib.sh" || die "missing $(dirname "$0")/plot-lib.sh"
command -v "$GNUPLOT" >/dev/null 2>&1 || die "gnuplot not found (Debian: apt-get install gnuplot-nox)"
command -v awk >/dev/null 2>&1 || die "awk not found"
for f in contact.csv supports.csv geometry.csv summary.json; do
    [ -r "$out/$f" ] || die "missing input: $out/$f"
done
for f in common.gp force_position.gp force_window.gp uplift_240.gp histogram.gp head_position.gp; do
    [ -r "$plotdir/$f" ] || die "missing gnuplot script: $plotdir/$f"
done

tmp=$(mktemp -d "${TMPDIR:-/tmp}/plot-run.XXXXXX") || die "cannot create a temporary folder"
PLOTS="force_position force_window uplift_240 histogram head_position snapshots span_stats"   # plot-fatigue.sh minds its own
# on failure also the plots of an earlier run this call did not replace: none left stale
cleanup() {
    local rc=$? p ext
    rm -rf "$tmp"; rm -f "$out"/.plot.*.tmp."$$"
    if [ "$rc" -ne 0 ]; then
        for p in $PLOTS; do for ext in png svg; do
            case "$plot_written" in *" $p.$ext "*) ;; *) rm -f "$out/$p.$ext" ;; esac
        done; done
    fi
}
trap cleanup EXIT

# ---------------------------------------------------------------- helpers


is_num() { awk -v v="$1" 'BEGIN { exit !(v ~ /^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$/) }'; }

# 1-based index of the header column NAME in CSV FILE, empty if absent
csv_col() {
    awk -F, -v name="$2" 'NR == 1 { for (i = 1; i <= NF; i++) { h = $i; gsub(/[ \t\r"]/, "", h)
        if (h == name) { print i; exit } } exit }' "$1"
}

need_col() {
    local c; c=$(csv_col "$1" "$2")
    [ -n "$c" ] || die "$1: no column named $2"
    echo "$c"
}

# summary.json: model, speed_kmh, window_m[0], window_m[1], filter (one per line)
read_summary() {
    awk '
    function after(key,   p) { p = "\"" key "\"[ \t\r\n]*:[ \t\r\n]*"
        if (!match(s, p)) return ""; return substr(s, RSTART + RLENGTH) }
    function str(key,   r) { r = after(key); if (substr(r, 1, 1) != "\"") return ""
        r = substr(r, 2); sub(/".*$/, "", r); gsub(/\\\//, "/", r); return r }
    function num(key,   r) { r = after(key); if (!match(r, /^[-+0-9.eE]+/)) return ""
        return substr(r, 1, RLENGTH) }
    function arr(key,   r) { r = after(key); if (substr(r, 1, 1) != "[") return ""
        r = substr(r, 2); sub(/\].*$/, "", r); gsub(/[ \t\r\n]/, "", r); return r }
    { s = s $0 "\n" }
    END { split(arr("window_m"), w, ",")
        print str("model"); print num("speed_kmh"); print w[1]; print w[2]; print str("filter") }' "$1"
}

# ---------------------------------------------------------------- inputs

{ read -r model; read -r speed; read -r x0; read -r x1; read -r filter; } < <(read_summary "$out/summary.json")
is_num "$speed" || die "$out/summary.json: no numeric \"speed_kmh\""
{ is_num "$x0" && is_num "$x1"; } || die "$out/summary.json: no \"window_m\": [x0, x1]"
model=${model:-unknown model}
model_name=$(basename "$model"); model_name=${model_name%.yaml}; model_name=${model_name%.yml}
filter=${filter:-filtered}

c_t=$(need_col "$out/contact.csv" t_s)
c_x=$(need_col "$out/contact.csv" x_m)
c_f=$(need_col "$out/contact.csv" force_N_0)
c_ff=$(need_col "$out/contact.csv" force_filtered_N_0)
awk 'NR > 1 && NF { n++ } END { exit n < 2 }' "$out/contact.csv" || die "$out/contact.csv: fewer than 2 samples"
read -r xmin xmax < <(awk -F, -v c="$c_x" 'NR > 1 && NF { x = $c + 0
    if (!n++ || x < a) a = x; if (n == 1 || x > b) b = x } END { printf "%.10g %.10g\n", a, b }' "$out/contact.csv")
awk -v a="$x0" -v b="$x1" 'BEGIN { exit !(a < b) }' || die "$out/summary.json: window_m is not increasing"
awk -F, -v c="$c_x" -v a="$x0" -v b="$x1" 'NR > 1 && NF && $c + 0 >= a && $c + 0 <= b { n++ } END { exit n < 2 }' "$out/contact.csv" ||
    die "$out/contact.csv: fewer than 2 samples in the window [$x0, $x1] m"

# supports.csv: the mast column nearest 240 m, and when pantograph 0 passes it
read -r c_up mast_x < <(awk -F, -v target=240 'NR == 1 { best = 0
    for (i = 2; i <= NF; i++) { h = $i; gsub(/[ \t\r"]/, "", h); if (h !~ /^uplift_m_/) continue
        x = substr(h, 10); d = x - target; if (d < 0) d = -d
        if (!best || d < bd) { best = i; bd = d; bx = x } }
    if (best) print best, bx; exit }' "$out/supports.csv") || true
[ -n "${c_up:-}" ] || die "$out/supports.csv: no uplift_m_<x> column"
t_pass=$(awk -F, -v ct="$c_t" -v cx="$c_x" -v xm="$mast_x" -v v="$speed" '
    NR == 1 || !NF { next }
    { t = $ct + 0; x = $cx + 0
      if (x >= xm) { printf "%.10g\n", (n ? pt + (t - pt) * (xm - px) / (x - px) : t - (x - xm) * 3.6 / v); done = 1; exit }
      pt = t; px = x; n++ }
    END { if (!done) printf "%.10g\n", pt + (xm - px) * 3.6 / v }' "$out/contact.csv")
is_num "$t_pass" || die "cannot tell when pantograph 0 passes the mast at $mast_x m"

# geometry.csv: mast lines and dropper ticks within [a, b], as gnuplot arrows
arrows() {
    awk -F, -v a="$1" -v b="$2" 'NR == 1 { next } { k = $1; gsub(/[ \t\r"]/, "", k); x = $2 + 0
        if (x < a || x > b) next
        if (k == "mast") printf "set arrow from %.10g, graph 0 to %.10g, graph 1 nohead back dt 2 lw 1 lc rgb \"#555555\"\n", x, x
        else if (k == "dropper") printf "set arrow from %.10g, graph 0 to %.10g, graph 0.035 nohead front lw 1.5 lc rgb \"#1e8449\"\n", x, x
    }' "$out/geometry.csv"
}
arrows "$xmin" "$xmax" > "$tmp/arrows_all.gp"
arrows "$x0" "$x1" > "$tmp/arrows_win.gp"
# spans (1-based, between consecutive masts) that overlap the window
spans=$(awk -F, 'NR > 1 { k = $1; gsub(/[ \t\r"]/, "", k); if (k == "mast") print $2 + 0 }' "$out/geometry.csv" |
    sort -g | awk -v a="$x0" -v b="$x1" '{ if (n && $1 > a && p < b) { if (!f) f = n; l = n } p = $1; n++ }
    END { if (f) printf(f == l ? "span %d" : "spans %d-%d", f, l) }')

# force_position's y axis: the raw force between the second and the second-to-last mast
read -r ylo yhi fpeak xpeak < <(awk -F, -v cx="$c_x" -v cf="$c_f" -v cff="$c_ff" '
    FNR == 1 { next }
    FILENAME == ARGV[1] { k = $1; gsub(/[ \t\r"]/, "", k); if (k == "mast") m[nm++] = $2 + 0; next }
    { x = $cx + 0; f = $cf + 0; g = $cff + 0
      if (!n++ || f > pk) { pk = f; px = x }
      if (nm >= 3 && (x < m[1] || x > m[nm - 2])) next
      if (!q++) { lo = f; hi = f }
      if (f < lo) lo = f; if (f > hi) hi = f; if (g < lo) lo = g; if (g > hi) hi = g }
    END { d = hi - lo; if (d <= 0) d = 1; printf "%.6g %.6g %.6g %.6g\n", lo - 0.06 * d, hi + 0.06 * d, pk, px }' \
    <(sort -t, -k2 -g "$out/geometry.csv" | awk -F, '$1 == "mast" || NR == 1') "$out/contact.csv")
clip_note=""
awk -v p="$fpeak" -v h="$yhi" 'BEGIN { exit !(p > h) }' &&
    clip_note=$(printf 'clipped: %.0f N at x = %.1f m (axis from the force between the second and the second-to-last mast)' "$fpeak" "$xpeak")
# head heights: head_m_P columns, each at x - offset_m of pantograph P
head_plot=$(awk -v file="$out/contact.csv" -v cols="$(head -1 "$out/contact.csv")" 'BEGIN {
    n = split(cols, h, ","); first = 1
    while ((getline line < ARGV[1]) > 0) s = s line
    while (match(s, /"offset_m": [-0-9.e+]+/)) { off[np++] = substr(s, RSTART + 12, RLENGTH - 12); s = substr(s, RSTART + RLENGTH) }
    for (i = 1; i <= n; i++) if (h[i] ~ /^head_m_[0-9]+$/) { p = substr(h[i], 8) + 0
        printf "%scontact skip 1 using (column(c_x) - %s):(column(%d)) with lines lw 1.6 title \"pantograph %d\"", first ? "" : ", ", off[p] + 0, i, p
        first = 0 }
    print "" }' "$out/summary.json")
cat > "$tmp/params.gp" <<EOF
plotdir = $(gp_quote "$plotdir")
contact = $(gp_quote "$out/contact.csv")
supports = $(gp_quote "$out/supports.csv")
arrows_all = $(gp_quote "$tmp/arrows_all.gp")
arrows_win = $(gp_quote "$tmp/arrows_win.gp")
tag = $(gp_quote "$model_name, $speed km/h")
filter_name = $(gp_quote "$filter")
spans = $(gp_quote "$spans")
c_t = $c_t; c_x = $c_x; c_f = $c_f; c_ff = $c_ff; c_up = $c_up
x0 = $x0; x1 = $x1; xmin = $xmin; xmax = $xmax
mast_x = $mast_x; t_pass = $t_pass
ylo = $ylo; yhi = $yhi
clip_note = $(gp_quote "$clip_note")
head_plot = $(gp_quote "$head_plot")
EOF

# ---------------------------------------------------------------- render

plot_init || die "cannot plot"
render() {   # NAME WIDTH HEIGHT: scripts/plots/NAME.gp with the parameters above
    plot_render "$out" "$1" "$2" "$3" "load $(gp_quote "$tmp/params.gp")" "$plotdir/$1.gp" || die "$1 not written"
}

render force_position 1500 620
render force_window 1200 600
render uplift_240 1100 600
render histogram 1000 650
render head_position 1500 600
if [ -s "$out/snapshots.csv" ] && [ -r "$plotdir/snapshots.gp" ]; then
    nsnap=$(awk -F, 'NR > 1 { if (!($1 in s)) { s[$1] = 1; n++ } } END { print n + 0 }' "$out/snapshots.csv")
    # a numeric copy: each wire's level (wires.csv; without it contact 0, messenger 2), a blank line between wires
    wires_csv="$out/wires.csv"; [ -r "$wires_csv" ] || wires_csv=/dev/null
    awk -F, 'FNR == NR { if (FNR > 1) lv[$1] = $3; next }
        FNR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
        function level(w) { return (w in lv) ? lv[w] : (w == "messenger" ? 2 : 0) }
        $4 == "dropper" {
            lo = ("lower" in col) ? level($(col["lower"])) : 0; up = ("upper" in col) ? level($(col["upper"])) : 2
            if (last != "") print ""; last = ""
            printf "%s %s %s 1 %d %s %s %d %s %s\n", $1, $2, $3, lo, $5, $7, up, $9, $10; next }
        { key = $1 "," $4 "," (("mast" in col) ? $(col["mast"]) : ""); if (key != last && last != "") print ""; last = key
          l = level($4); if (l == 1) mid = 1
          printf "%s %s %s 0 %d %s %s 0 0 0\n", $1, $2, $3, l, $5, $7 }
        END { printf "# mid %d\n", mid + 0 }' "$wires_csv" "$out/snapshots.csv" > "$tmp/snap.dat"
    has_mid=$(awk '/^# mid/ { print $3 }' "$tmp/snap.dat")
    echo "snap_dat = $(gp_quote "$tmp/snap.dat"); nsnap = $nsnap; has_mid = ${has_mid:-0}" >> "$tmp/params.gp"
    [ "$nsnap" -gt 0 ] && render snapshots 1500 $((220 + 260 * nsnap))
fi
# span_stats: one point per span and pantograph (spans.csv), when a span lies wholly in the window
if [ -s "$out/spans.csv" ] && [ -r "$plotdir/span_stats.gp" ]; then
    read -r n_sp n_pa < <(awk -F, 'NR > 1 && NF { n++; if ($2 + 1 > p) p = $2 + 1 } END { print n + 0, p + 0 }' "$out/spans.csv")
    echo "spans_csv = $(gp_quote "$out/spans.csv"); n_panto = $n_pa; n_spans = $((n_pa > 0 ? n_sp / n_pa : 0))" >> "$tmp/params.gp"
    [ "$n_sp" -gt 0 ] && render span_stats 1500 600
fi
[ ! -r "$out/droppers.csv" ] || bash "$(dirname "$0")/plot-fatigue.sh" "$out"
