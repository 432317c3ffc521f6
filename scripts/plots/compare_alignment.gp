# compare_alignment.gp: correlation of the filtered force (and head height) of model and record
# over the window against the shift added to the record's positions (alignment.csv); the best
# shift of each is marked.  Parameters from plot-comparison.sh.
load plotdir.'/common.gp'
stats alignment skip 1 using 1:2 name 'F' nooutput
set title sprintf('Alignment: correlation against the shift of the record - %s', tag)
set xlabel 'shift added to the record positions (m)'
set ylabel 'correlation coefficient'
set key bottom right
set arrow 1 from F_pos_max_y, graph 0 to F_pos_max_y, graph 1 nohead dt 2 lw 1.2 lc rgb '#b03a2e'
set label 1 sprintf('force: best %+.3f m, r = %.4f', F_pos_max_y, F_max_y) at graph 0.02, graph 0.12 tc rgb '#b03a2e'
if (has_h) {
    stats alignment skip 1 using 1:3 name 'H' nooutput
    set arrow 2 from H_pos_max_y, graph 0 to H_pos_max_y, graph 1 nohead dt 2 lw 1.2 lc rgb '#1f4e9c'
    set label 2 sprintf('height: best %+.3f m, r = %.4f', H_pos_max_y, H_max_y) at graph 0.02, graph 0.05 tc rgb '#1f4e9c'
    plot alignment skip 1 using 1:2 with lines lw 2 lc rgb '#b03a2e' title 'filtered force', \
         '' skip 1 using 1:3 with lines lw 2 lc rgb '#1f4e9c' title 'head height'
} else {
    plot alignment skip 1 using 1:2 with lines lw 2 lc rgb '#b03a2e' title 'filtered force'
}
