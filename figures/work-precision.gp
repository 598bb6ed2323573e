# New: work against precision of the shooting solver (build/knudsen-bench-hydro_work_precision):
# the largest error of T̃ and ñ against the closed form, against the CPU time, one point per
# integrator tolerance. Columns: rtol, error_T, error_n, cpu_seconds, function_evaluations. The
# dotted vertical line is the CPU time of the closed form itself (work-precision-exact.dat:
# cpu_seconds, points).
load 'figures/style.gp'
set datafile separator whitespace
f = dat('work-precision')
set xrange [*:*]
set logscale xy
# CPU time in ms, labelled at round values (the range is narrow for decades).
set format x tex('$%g$', '%g')
set xtics (0.5, 1, 2, 3, 5, 10, 20, 30, 50, 100, 200)
set format y tex('$10^{%T}$', '10^{%T}')
set xlabel tex('CPU time of one solution [ms]', 'CPU time of one solution [ms]')
set ylabel tex('largest error', 'largest error')
set key bottom left
stats dat('work-precision-exact') using 1 nooutput
t_exact = 1000 * STATS_min
stats f using (1000 * $4) nooutput
lo_t = (STATS_min < t_exact ? STATS_min : t_exact) / 1.5
hi_t = (STATS_max > t_exact ? STATS_max : t_exact) * 1.5
set xrange [lo_t:hi_t]
set arrow 1 from t_exact, graph 0 to t_exact, graph 1 nohead ls 4
set label 1 tex('closed form', 'closed form') at t_exact, graph 0.93 left offset 0.5, 0
plot f using (1000 * $4):2 with linespoints ls 2 pt 7 title tex('$\tilde{T}$', 'T̃'), \
     f using (1000 * $4):3 with linespoints ls 4 pt 5 title tex('$\tilde{n}$', 'ñ')
