# compare_height.gp: pantograph head (contact point) height, filtered as the force, model and
# measured, over the analysis window.  Parameters from plot-comparison.sh.
load plotdir.'/common.gp'
set title sprintf('Contact point height (filtered): model and measured record - %s', tag)
set xlabel 'position of the contact point x (m)'
set ylabel 'height (mm above the lowest sample)'
stats comparison skip 1 using 4 name 'HM' nooutput
stats comparison skip 1 using 5 name 'HR' nooutput
base = HM_min < HR_min ? HM_min : HR_min
w = x1 - x0
set xrange [x0 - 0.05 * w : x1 + 0.05 * w]
set object 1 rect from x0, graph 0 to x1, graph 1 behind fc rgb window_fc fs solid 0.25 noborder
load arrows
set key outside below center horizontal
set bmargin 6
plot comparison skip 1 using 1:(1e3 * ($5 - base)) with lines lw 1.6 lc rgb '#2e86c1' title sprintf('measured: range %.1f mm', 1e3 * (HR_max - HR_min)), \
     '' skip 1 using 1:(1e3 * ($4 - base)) with lines lw 1.6 lc rgb '#b03a2e' title sprintf('model: range %.1f mm', 1e3 * (HM_max - HM_min)), \
     NaN with lines dt 2 lw 1 lc rgb '#555555' title 'masts', \
     NaN with impulses lw 1.5 lc rgb '#1e8449' title 'droppers'
