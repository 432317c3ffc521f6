# span_stats.gp: the contact force's statistics span by span (spans.csv, src/post/spans.c): for each
# pantograph, at each span's middle, Fm with a bar from Fm - 3 sigma to Fm + 3 sigma, and the
# largest filtered force; one point per span, so it stays readable for a long line.  x: the
# analysis window; masts dashed (and droppers ticked) when there are at most 40 spans.  Parameters from plot-run.sh (spans_csv, n_panto, n_spans).
load plotdir.'/common.gp'
set title sprintf('Contact force span by span (Fm, Fm - 3 sigma to Fm + 3 sigma, max) - %s', tag)
set xlabel 'position along the line x (m), span middles'
set ylabel 'filtered contact force (N)'
set key outside below center horizontal
set bmargin 7
if (n_spans <= 40) load arrows_win
sel(p, v) = (column(2) == p ? v : NaN)
set xrange [x0:x1]
set offsets 0, 0, graph 0.05, graph 0.05
# each pantograph's points side by side about the span's middle (4 % of the span apart)
mid = '(($3 + $4) / 2 + (p - (n_panto - 1) / 2.0) * 0.04 * ($4 - $3))'
plot for [p = 0:n_panto - 1] spans_csv skip 1 using (sel(p, @mid)):5:8:7 with yerrorbars pt 7 ps 0.6 lw 1.4 \
         lc p + 1 title sprintf('pantograph %d: Fm, Fm +/- 3 sigma', p), \
     for [p = 0:n_panto - 1] spans_csv skip 1 using (sel(p, @mid)):9 with points pt 2 ps 0.9 lc p + 1 \
         title sprintf('pantograph %d: max', p), \
     0 with lines lc rgb '#c0392b' dt 3 lw 1 title 'zero'
