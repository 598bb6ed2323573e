# New: work against precision of the shooting solver (build/knudsen-bench-hydro_work_precision):
# the largest error of T̃ and ñ against the closed form, against the CPU time, one point per
# integrator tolerance. Columns: rtol, error_T, error_n, cpu_seconds, function_evaluations.
load 'figures/style.gp'
set datafile separator whitespace
f = dat('work-precision')
set xrange [*:*]
set logscale xy
set format x tex('$10^{%T}$', '10^{%T}')
set format y tex('$10^{%T}$', '10^{%T}')
set xlabel tex('CPU time of one shooting solution [s]', 'CPU time [s]')
set ylabel tex('largest error against the closed form', 'largest error')
set key top right
plot f using 4:2 with linespoints ls 2 pt 7 title tex('$\tilde{T}$', 'T̃'), \
     f using 4:3 with linespoints ls 4 pt 5 title tex('$\tilde{n}$', 'ñ')
