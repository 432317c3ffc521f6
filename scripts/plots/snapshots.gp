# snapshots.gp: the displaced catenary around the leading pantograph at the --snapshot
# positions (snapshots.csv): displacement from the static equilibrium of the contact wire
# and of the messenger (drawn G mm higher so the two do not overlap: the gap is not to
# scale, the displacements are, one scale for every panel), droppers between them (taut
# grey, slack dashed red), the contact point marked.  Parameters from plot-run.sh.
load plotdir.'/common.gp'
stats snapshots skip 1 using (strcol(4) eq 'contact' ? $7 : NaN) name 'C' nooutput
stats snapshots skip 1 using (strcol(4) eq 'messenger' ? $7 : NaN) name 'M' nooutput
span = (C_max - C_min) > (M_max - M_min) ? (C_max - C_min) : (M_max - M_min)
span = span > 1 ? span : 1
G = ceil((C_max - M_min + 0.4 * span) / 10) * 10
ylo = C_min - 0.1 * span; yhi = M_max + G + 0.1 * span
set multiplot layout nsnap, 1 title sprintf('Catenary displacement around the pantograph (messenger drawn %g mm higher; same scale in every panel) - %s', G, tag)
set ylabel 'displacement (mm)'
set key outside right top
do for [i = 0:nsnap - 1] {
    set xrange [*:*]; set yrange [*:*]   # stats obeys the ranges
    stats snapshots skip 1 using ($1 == i ? $2 : NaN) name 'P' nooutput
    stats snapshots skip 1 using ($1 == i ? $3 : NaN) name 'T' nooutput
    stats snapshots skip 1 using ($1 == i ? $5 : NaN) name 'X' nooutput
    set title sprintf('contact point at x = %.2f m, t = %.3f s', P_min, T_min)
    set xlabel 'position x (m)'
    set xrange [X_min:X_max]
    set yrange [ylo:yhi]
    set arrow 1 from P_min, graph 0 to P_min, graph 1 nohead back lw 2 lc rgb '#f39c12'
    plot snapshots skip 1 using ($1 == i && strcol(4) eq 'dropper' && $10 == 0 ? $5 : NaN):7:(0):($9 + G - $7) \
             with vectors nohead lw 1 lc rgb '#999999' title 'dropper (taut)', \
         '' skip 1 using ($1 == i && strcol(4) eq 'dropper' && $10 == 1 ? $5 : NaN):7:(0):($9 + G - $7) \
             with vectors nohead dt 2 lw 2.2 lc rgb '#e74c3c' title 'dropper (slack)', \
         '' skip 1 using ($1 == i && strcol(4) eq 'messenger' ? $5 : NaN):($7 + G) with lines lw 1.6 lc rgb '#1f4e9c' title 'messenger', \
         '' skip 1 using ($1 == i && strcol(4) eq 'contact' ? $5 : NaN):7 with lines lw 1.8 lc rgb '#b03a2e' title 'contact wire', \
         NaN with lines lw 2 lc rgb '#f39c12' title 'contact point'
}
unset multiplot
