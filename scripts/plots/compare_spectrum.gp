# compare_spectrum.gp: power spectral densities (one-sided periodogram, Hann window, raw force
# over the window) of the model and the measured record; span-passing frequencies v/L
# (purple) and the dropper-passing frequency v/d (green, mean spacing) dotted.
load plotdir.'/common.gp'
set title sprintf('Contact force spectra over the window - %s', tag)
set xlabel 'frequency (Hz)'
set ylabel 'PSD (N^2/Hz)'
fmax = 3 * fdrop > 25 ? 3 * fdrop : 25
set xrange [0:fmax]
set logscale y
set format y '%.0e'
load passing
set key top right
plot spectrum skip 1 using 1:($3 > 0 ? $3 : NaN) with lines lw 1.4 lc rgb '#2e86c1' title 'measured', \
     '' skip 1 using 1:($2 > 0 ? $2 : NaN) with lines lw 1.4 lc rgb '#b03a2e' title 'model', \
     NaN with lines dt 3 lw 1.2 lc rgb '#7d3c98' title 'span passing v/L', \
     NaN with lines dt 3 lw 1.2 lc rgb '#1e8449' title sprintf('dropper passing v/d = %.2f Hz', fdrop)
