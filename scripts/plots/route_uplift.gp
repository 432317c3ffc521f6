# route_uplift.gp: the largest contact-wire uplift at every mast along the route (masts.csv: chainage,
# uplift in mm, section parity), alternate sections in two colours (an overlap's masts twice, one per wire).
load plotdir.'/common.gp'
set title sprintf('Largest uplift at the masts along the route - %s', tag)
set xlabel 'chainage (m)'
set ylabel 'largest uplift (mm)'
set xrange [xmin:xmax]
set yrange [0:*]
set offsets 0, 0, graph 0.06, 0
set key outside below center horizontal
set bmargin 6
plot masts using 1:($3 == 0 ? $2 : NaN) with impulses lw 1.5 lc rgb '#1f77b4' title 'even sections', \
     masts using 1:($3 == 1 ? $2 : NaN) with impulses lw 1.5 lc rgb '#d62728' title 'odd sections', \
     masts using 1:2 with points pt 7 ps 0.4 lc rgb '#333333' notitle
