# head_position.gp: pantograph head (contact point) height against the position of each
# pantograph's contact point, every pantograph, raw (unfiltered) as recorded; masts dashed,
# droppers as ticks, the analysis window shaded.  Parameters from plot-run.sh.
load plotdir.'/common.gp'
set title sprintf('Pantograph head height along the line - %s', tag)
set xlabel 'position of the contact point x (m)'
set ylabel 'head height (m)'
set xrange [xmin:xmax]
set object 1 rect from x0, graph 0 to x1, graph 1 behind fc rgb window_fc fs solid 0.35 noborder
load arrows_all
set key outside below center horizontal
set bmargin 6
plot @head_plot, \
     NaN with lines dt 2 lw 1 lc rgb '#555555' title 'masts', \
     NaN with impulses lw 1.5 lc rgb '#1e8449' title 'droppers'
