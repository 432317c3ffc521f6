# route_panels.gp: up to four tension sections a page, each its own panel over its masts: the filtered
# total force of pantograph 0, the force on this section's wire and on the other wire (overlaps), its
# own chainage shaded.  Per panel j plot-route.sh sets fj (x, total filtered, own wire, other wire),
# tj (title), aj, bj (first / last mast), oj, ej (own_m), and n_panels.
load plotdir.'/common.gp'
set multiplot layout n_panels, 1 title sprintf('Force and each wire''s share, section by section (pantograph 0) - %s', tag)
set ylabel 'force (N)'
set key outside right top vertical
set offsets 0, 0, graph 0.05, graph 0.05
do for [j = 1:n_panels] {
    set title value(sprintf('t%d', j))
    set xrange [value(sprintf('a%d', j)):value(sprintf('b%d', j))]
    set object 1 rect from value(sprintf('o%d', j)), graph 0 to value(sprintf('e%d', j)), graph 1 fc rgb '#eef3f8' fs solid 1 noborder behind
    if (j == n_panels) { set xlabel 'chainage (m); shaded: the chainage the section answers for' }
    f = value(sprintf('f%d', j))
    plot f using 1:3 with lines lw 1 lc rgb '#2ca02c' title 'its wire', \
         f using 1:4 with lines lw 1 lc rgb '#ff7f0e' title 'other wire', \
         f using 1:2 with lines lw 1.4 lc rgb '#1f4e79' title 'total, filtered'
}
unset multiplot
