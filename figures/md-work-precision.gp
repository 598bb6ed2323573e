# New: MD error against CPU time (build/knudsen-bench-md_work_precision, N = 20, e = 0.99): the
# error of ñ (relative L2) and T̃ (density-weighted rms, in T0) against a long reference run,
# (a) over the whole profile, (b) over the dilute region. Solid, filled: this code's protocol
# (cluster start, exact time averages); dashed, open: the paper's (homogeneous start, snapshots
# every 0.1 t0). Columns: snapshot_every_t0, duration_t0, cpu_seconds, error_n, error_T,
# error_n_dilute, error_T_dilute.
load 'figures/style.gp'
set datafile separator whitespace
f = dat('md-work-precision')
set xrange [*:*]
set yrange [*:*]
set logscale xy
set format x tex('$10^{%T}$', '10^{%T}')
set format y tex('$10^{%T}$', '10^{%T}')
set xlabel tex('CPU time [s]', 'CPU time [s]')
set ylabel tex('error against the reference', 'error against the reference')
unset key
ours(c) = (column(1) == 0 ? column(c) : NaN)
paper(c) = (column(1) > 0 ? column(c) : NaN)
E_n = tex('$\tilde{n}$', 'ñ')
E_T = tex('$\tilde{T}$', 'T̃')
set style line 11 lc rgb '#1f77b4' dt 1 lw 2 pt 7
set style line 12 lc rgb '#1f77b4' dt 2 lw 2 pt 6
set style line 13 lc rgb '#d62728' dt 1 lw 2 pt 5
set style line 14 lc rgb '#d62728' dt 2 lw 2 pt 4
set multiplot layout 1,2
set title '(a) whole profile'
plot f using 3:(ours(4)) with linespoints ls 11 notitle, \
     f using 3:(paper(4)) with linespoints ls 12 notitle, \
     f using 3:(ours(5)) with linespoints ls 13 notitle, \
     f using 3:(paper(5)) with linespoints ls 14 notitle
set title '(b) dilute region'
set key top right
plot f using 3:(ours(6)) with linespoints ls 11 title E_n.tex(', exact averages', ', exact averages'), \
     f using 3:(paper(6)) with linespoints ls 12 title E_n.tex(', snapshots', ', snapshots'), \
     f using 3:(ours(7)) with linespoints ls 13 title E_T.tex(', exact averages', ', exact averages'), \
     f using 3:(paper(7)) with linespoints ls 14 title E_T.tex(', snapshots', ', snapshots')
unset multiplot
