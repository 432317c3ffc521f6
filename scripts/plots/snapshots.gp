# snapshots.gp: the displaced catenary around the leading pantograph at the --snapshot
# positions: displacement from the static equilibrium of every wire, each wire drawn at the
# offset of its level (wires.csv: contact wires 0, stitch and auxiliary wires 1, messenger 2;
# H mm apart so the wires do not overlap: the gap is not to scale, the displacements are, one
# scale for every panel), droppers between their wires (taut grey, slack dashed red), the
# contact point marked.  Data: plot-run.sh's numeric copy of snapshots.csv (snap_dat): snapshot,
# pantograph x, t, row (0 wire node, 1 dropper), level (a dropper's lower), x, disp_mm, upper
# level, disp_top_mm, slack; a blank line between wires.  Parameters from plot-run.sh.
load plotdir.'/common.gp'
set datafile separator whitespace   # plot-run.sh's numeric copy
stats snap_dat using ($4 == 0 ? $7 : NaN) name 'D' nooutput
span = D_max - D_min > 1 ? D_max - D_min : 1
H = ceil((D_max - D_min + 0.3 * span) / 10) * 10
ylo = D_min - 0.1 * span; yhi = D_max + 2 * H + 0.1 * span
set multiplot layout nsnap, 1 title sprintf('Catenary displacement around the pantograph (wires drawn level by level %g mm apart; same scale in every panel) - %s', H, tag)
set ylabel 'displacement (mm)'
set key outside right top
do for [i = 0:nsnap - 1] {
    set xrange [*:*]; set yrange [*:*]   # stats obeys the ranges
    stats snap_dat using ($1 == i ? $2 : NaN) name 'P' nooutput
    stats snap_dat using ($1 == i ? $3 : NaN) name 'T' nooutput
    stats snap_dat using ($1 == i ? $6 : NaN) name 'X' nooutput
    set title sprintf('contact point at x = %.2f m, t = %.3f s', P_min, T_min)
    set xlabel 'position x (m)'
    set xrange [X_min:X_max]
    set yrange [ylo:yhi]
    set arrow 1 from P_min, graph 0 to P_min, graph 1 nohead back lw 2 lc rgb '#f39c12'
    plot snap_dat using ($1 == i && $4 == 1 && $10 == 0 ? $6 : NaN):($7 + $5 * H):(0):($9 + $8 * H - $7 - $5 * H) \
             with vectors nohead lw 1 lc rgb '#999999' title 'dropper (taut)', \
         '' using ($1 == i && $4 == 1 && $10 == 1 ? $6 : NaN):($7 + $5 * H):(0):($9 + $8 * H - $7 - $5 * H) \
             with vectors nohead dt 2 lw 2.2 lc rgb '#e74c3c' title 'dropper (slack)', \
         '' using ($1 == i && $4 == 0 && $5 == 2 ? $6 : NaN):($7 + 2 * H) with lines lw 1.6 lc rgb '#1f4e9c' title 'messenger', \
         '' using ($1 == i && $4 == 0 && $5 == 1 ? $6 : NaN):($7 + H) with lines lw 1.6 lc rgb '#1e8449' title (has_mid ? 'stitch / auxiliary wire' : ''), \
         '' using ($1 == i && $4 == 0 && $5 == 0 ? $6 : NaN):7 with lines lw 1.8 lc rgb '#b03a2e' title 'contact wire', \
         NaN with lines lw 2 lc rgb '#f39c12' title 'contact point'
}
unset multiplot
