# route_sections.gp: per tension section (sections.csv, pantograph 0), as bars over its own chainage
# (own_x0_m to own_x1_m): sigma of the filtered force (top) and Fm - 3 sigma (bottom), the EN 50318
# statistics over the chainage it answers for; a section never reached has no bar.
load plotdir.'/common.gp'
set multiplot layout 2, 1 title sprintf('Statistics per tension section (pantograph 0) - %s', tag)
set xrange [xmin:xmax]
set style fill solid 0.6 border lc rgb '#333333'
set key off
bar(v) = (column(3) == 0 && column(9) == 1 ? v : NaN)
# plot-route.sh hands a copy of sections.csv whose names are replaced (a quoted name may hold commas)
set ylabel 'sigma (N)'
set yrange [0:*]
plot sections skip 1 using (bar(($7 + $8) / 2)):(bar($11)):($8 - $7) with boxes lc rgb '#5b9bd5'
set ylabel 'Fm - 3 sigma (N)'
set xlabel 'chainage (m)'
set yrange [*:*]
set offsets 0, 0, graph 0.1, graph 0.1
plot sections skip 1 using (bar(($7 + $8) / 2)):(bar($13)):($8 - $7) with boxes lc rgb '#ed7d31', \
     0 with lines lc rgb '#c0392b' dt 3 lw 1
unset multiplot
