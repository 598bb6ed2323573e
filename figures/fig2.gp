# Fig. 2: one collision of two rods, run by the engine (scene fig2, knudsen collision): the
# worldlines of both centres (lines) and the rods' extent, of width d (bands), against time.
# The velocities before and after, read off these lines, are in the caption.
load 'figures/style.gp'
f = csv('fig2')
set xrange [*:*]
set xlabel tex('$t\,\sqrt{T_0/m}/d$', 't (units of d / sqrt(T0/m))')
set ylabel tex('$x/d$', 'x/d')
set key top left
# The contact: where the centres are closest (dotted vertical line).
stats f using 't':(column('x2') - column('x1')) nooutput
set arrow 1 from STATS_pos_min_y, graph 0 to STATS_pos_min_y, graph 1 nohead ls 4
set label 1 tex('contact', 'contact') at STATS_pos_min_y, graph 0.05 offset 0.5, 0
plot f using 't':'x1_lo':'x1_hi' with filledcurves fc rgb '#1f77b4' fs transparent solid 0.3 noborder notitle, \
     f using 't':'x2_lo':'x2_hi' with filledcurves fc rgb '#d62728' fs transparent solid 0.3 noborder notitle, \
     f using 't':'x1' with lines lc rgb '#1f77b4' lw 2 title tex('rod 1 (left)', 'rod 1 (left)'), \
     f using 't':'x2' with lines lc rgb '#d62728' lw 2 title tex('rod 2 (right)', 'rod 2 (right)')
