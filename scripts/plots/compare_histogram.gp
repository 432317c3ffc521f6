# compare_histogram.gp: normalised histograms (percent of the window's samples per bin, the
# same bins for both) of the filtered force, model and measured, each with its normal curve
# (same mean and population sigma, in percent per bin).  Parameters from plot-comparison.sh.
load plotdir.'/common.gp'
stats comparison skip 1 using 2 name 'M' nooutput
stats comparison skip 1 using 3 name 'R' nooutput
lo = M_min < R_min ? M_min : R_min
hi = M_max > R_max ? M_max : R_max
nb = ceil(sqrt(M_records)); nb = nb < 10 ? 10 : (nb > 50 ? 50 : nb)
bw = (hi - lo) / nb
bin_x(v) = lo + (floor((v - lo) / bw) >= nb ? nb - 1 : floor((v - lo) / bw)) * bw + 0.5 * bw
normal(v, m, s, n) = 100.0 * bw * exp(-0.5 * ((v - m) / s) ** 2) / (s * sqrt(2 * pi))
set title sprintf('Filtered contact force in the window: distributions - %s', tag)
set xlabel 'contact force, filtered (N)'
set ylabel sprintf('%% of samples per %.2f N bin', bw)
set xrange [lo - 3 * bw : hi + 3 * bw]
set yrange [0:*]
set offsets 0, 0, graph 0.15, 0
set samples 400
set boxwidth 0.45 * bw absolute
set style fill solid 0.5 noborder
set key top right
plot comparison skip 1 using (bin_x($3) - 0.225 * bw):(100.0 / R_records) smooth frequency with boxes lc rgb '#2e86c1' title 'measured', \
     '' skip 1 using (bin_x($2) + 0.225 * bw):(100.0 / M_records) smooth frequency with boxes lc rgb '#b03a2e' title 'model', \
     normal(x, R_mean, R_stddev, R_records) with lines lw 2 lc rgb '#1b4f72' title sprintf('normal: measured %.1f +- %.1f N', R_mean, R_stddev), \
     normal(x, M_mean, M_stddev, M_records) with lines lw 2 lc rgb '#78281f' title sprintf('normal: model %.1f +- %.1f N', M_mean, M_stddev)
