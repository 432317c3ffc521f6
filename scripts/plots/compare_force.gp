# compare_force.gp: filtered contact force, model and measured, over the analysis window
# (shaded), masts dashed and droppers as ticks.  Parameters from plot-comparison.sh.
load plotdir.'/common.gp'
set title sprintf('Filtered contact force: model and measured record - %s', tag)
set xlabel 'position of the contact point x (m)'
set ylabel 'contact force, filtered (N)'
w = x1 - x0
set xrange [x0 - 0.05 * w : x1 + 0.05 * w]
set object 1 rect from x0, graph 0 to x1, graph 1 behind fc rgb window_fc fs solid 0.25 noborder
load arrows
set key outside below center horizontal
set bmargin 6
plot comparison skip 1 using 1:3 with lines lw 1.6 lc rgb '#2e86c1' title 'measured', \
     '' skip 1 using 1:2 with lines lw 1.6 lc rgb '#b03a2e' title 'model', \
     NaN with boxes fs solid 0.25 fc rgb window_fc title sprintf('analysis window %g-%g m', x0, x1), \
     NaN with lines dt 2 lw 1 lc rgb '#555555' title 'masts', \
     NaN with impulses lw 1.5 lc rgb '#1e8449' title 'droppers'
