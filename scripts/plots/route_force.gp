# route_force.gp: the filtered total contact force of pantograph 0 along the whole route, as its envelope
# per span or bin (bin_note; min to max, plot-route.sh's envelope.csv: x, min, max, mean) and the bins' means; section
# boundaries dashed, overlaps shaded, section numbers on top (marks).  Parameters from plot-route.sh.
load plotdir.'/common.gp'
set title sprintf('Contact force along the route (pantograph 0, filtered; min - max and mean %s) - %s', bin_note, tag)
set xlabel 'chainage (m); dashed: section boundaries, shaded: overlaps'
set ylabel 'contact force (N)'
set key outside below center horizontal
set bmargin 6
set xrange [xmin:xmax]
set offsets 0, 0, graph 0.08, graph 0.05
load marks
plot envelope using 1:2:3 with filledcurves lc rgb '#8fb3d9' fs solid 0.7 title 'min - max', \
     envelope using 1:4 with lines lw 1.2 lc rgb '#1f4e79' title 'mean'
