# common.gp: settings shared by the plot-run.sh plots (docs/commands.md output folder).
# plot-run.sh loads a parameter file first (paths, column numbers, window, tag) and sets
# the terminal and output; every plot script starts with `load plotdir.'/common.gp'`.
set datafile separator comma
set encoding utf8
set grid xtics ytics lc rgb '#d8d8d8' lw 1 dt 1
set border lw 1.2
set key opaque box lc rgb '#aaaaaa' samplen 2.5 spacing 1.2
set tics out nomirror
in_window(x) = (x >= x0 && x <= x1)
window_fc = '#f5c26b'
# statistics of the filtered force of pantograph 0 inside the window -> W_mean, W_stddev (population) ...
window_stats = "stats contact skip 1 using (in_window(column(c_x)) ? column(c_ff) : NaN) name 'W' nooutput"
