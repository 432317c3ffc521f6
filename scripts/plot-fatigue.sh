#!/usr/bin/env bash
# plot-fatigue.sh OUTDIR: the wear-and-fatigue plots of an `olesim run` folder (issue 13), each
# as OUTDIR/NAME.png and .svg (temporary name, then renamed): dropper_forces (static, min and max
# per dropper along the line; droppers that went slack marked), cw_stress_range (contact-wire
# stress range at clamps and steady arms, when cw_stress.csv exists), wear (index per bin) and
# dropper_damage (when droppers.csv has a damage).  Silent on success; exit 1 with a message on error.
set -eu
die() { echo "plot-fatigue: $*" >&2; exit 1; }
[ $# -eq 1 ] || die "usage: plot-fatigue.sh OUTDIR"
out=${1%/}
[ -r "$out/droppers.csv" ] || die "missing input: $out/droppers.csv"
command -v gnuplot >/dev/null 2>&1 || die "gnuplot not found (Debian: apt-get install gnuplot-nox)"
pngterm=png
gnuplot -e "set terminal" </dev/null 2>&1 | grep -qw pngcairo && pngterm=pngcairo
q() { printf "'%s'" "$(printf '%s' "$1" | sed "s/'/''/g")"; }
common="set datafile separator comma; set grid lc rgb '#d8d8d8'; set key opaque box; set tics out nomirror; set xlabel 'x (m)'"
render() {   # NAME SCRIPT
    local ext term part
    for ext in png svg; do
        if [ "$ext" = png ]; then term="$pngterm size 1400,600 noenhanced"
        else term="svg size 1400,600 noenhanced background rgb 'white'"; fi
        part="$out/.plot-fatigue.$1.$ext.tmp.$$"
        gnuplot -e "set terminal $term; set output $(q "$part"); $common; $2" </dev/null >/dev/null 2>&1 ||
            { rm -f "$part"; die "gnuplot failed on $1.$ext"; }
        [ -s "$part" ] || die "gnuplot wrote nothing for $1.$ext (file system full?)"
        mv -f "$part" "$out/$1.$ext"
    done
}
d=$(q "$out/droppers.csv")
render dropper_forces "set title 'dropper forces: static, min and max over the run'; set ylabel 'force (N)';
 plot $d skip 1 using 3:5 with points pt 9 lc rgb '#c0392b' title 'max', \
      $d skip 1 using 3:4 with points pt 7 ps 0.6 lc rgb '#2c3e50' title 'static', \
      $d skip 1 using 3:6 with points pt 11 lc rgb '#2874a6' title 'min', \
      $d skip 1 using 3:(\$8 > 0 ? 0 : NaN) with points pt 6 ps 1.6 lc rgb '#e67e22' title 'went slack'"
if [ -r "$out/cw_stress.csv" ]; then
    s=$(q "$out/cw_stress.csv")
    render cw_stress_range "set title 'contact-wire stress range (bottom fibre) at dropper clamps and steady arms'; set ylabel 'range (MPa)';
     plot $s skip 1 using 5:(strcol(1) eq 'dropper' ? \$9 : NaN) with impulses lw 2 lc rgb '#2874a6' title 'dropper clamp', \
          $s skip 1 using 5:(strcol(1) eq 'steady_arm' ? \$9 : NaN) with impulses lw 3 lc rgb '#c0392b' title 'steady arm'"
fi
if [ -r "$out/wear.csv" ]; then
    w=$(q "$out/wear.csv")
    render wear "set title 'contact-wire wear index per bin (relative unless calibrated)'; set ylabel 'index';
     plot $w skip 1 using (0.5*(\$1+\$2)):3 with steps lc rgb '#2c3e50' title 'mechanical', \
          $w skip 1 using (0.5*(\$1+\$2)):4 with impulses lw 2 lc rgb '#c0392b' title 'electrical (arcing)'"
fi
if awk -F, 'NR > 1 && $10 != "" { f = 1 } END { exit !f }' "$out/droppers.csv"; then
    render dropper_damage "set title 'Miner damage per passage, per dropper'; set ylabel 'damage'; set logscale y;
     plot $d skip 1 using 3:(\$10 > 0 ? \$10 : NaN) with impulses lw 3 lc rgb '#8e44ad' title 'damage'"
fi
