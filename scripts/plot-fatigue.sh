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
. "$(dirname "$0")/plot-lib.sh" || die "missing $(dirname "$0")/plot-lib.sh"
plot_init || die "cannot plot"
# on failure no partial plot (plot_render) and no plot of an earlier run this call did not replace
cleanup() {
    local rc=$? p ext
    [ "$rc" -eq 0 ] && return
    for p in dropper_forces cw_stress_range wear dropper_damage; do for ext in png svg; do
        case "$plot_written" in *" $p.$ext "*) ;; *) rm -f "$out/$p.$ext" ;; esac
    done; done
}
trap cleanup EXIT
q() { gp_quote "$1"; }
common="set datafile separator comma; set grid lc rgb '#d8d8d8'; set key opaque box; set tics out nomirror; set xlabel 'x (m)'"
render() {   # NAME COMMANDS
    plot_render "$out" "$1" 1400 600 "$common; $2" || die "$1 not written"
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
