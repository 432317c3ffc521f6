# force_position.gp: contact force of pantograph 0 (raw thin, filtered thick) against position
# over the whole run; masts dashed, droppers as ticks on the axis, the EN 50318 analysis window
# shaded.  The y axis [ylo, yhi] is the force away from the anchored ends (plot-run.sh); a
# clipped end spike is named in a note.  Parameters from plot-run.sh.
load plotdir.'/common.gp'
set title sprintf('Contact force of pantograph 0 along the line - %s', tag)
set xlabel 'position of the contact point x (m)'
set ylabel 'contact force (N)'
set xrange [xmin:xmax]
set yrange [ylo:yhi]
if (strlen(clip_note) > 0) set label 10 clip_note at graph 0.99, graph 0.96 right front font ',9' tc rgb '#7b241c'
set object 1 rect from x0, graph 0 to x1, graph 1 behind fc rgb window_fc fs solid 0.35 noborder
load arrows_all
set key outside below center horizontal maxcols 5 width 2
set bmargin 6.5
plot contact skip 1 using c_x:c_f with lines lw 0.6 lc rgb '#7fa7d3' title 'raw', \
     '' skip 1 using c_x:c_ff with lines lw 2.4 lc rgb '#b03a2e' title sprintf('filtered (%s)', filter_name), \
     NaN with boxes fs solid 0.35 fc rgb window_fc title sprintf('analysis window %g-%g m', x0, x1), \
     NaN with lines dt 2 lw 1 lc rgb '#555555' title 'masts', \
     NaN with impulses lw 1.5 lc rgb '#1e8449' title 'droppers'
