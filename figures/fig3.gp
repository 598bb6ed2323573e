# Fig. 3: x̃_CM(t) of the cluster (rods 2..N), N = 20, (a) e = 0.99, (b) e = 0.9999 (scenes fig3a,
# fig3b), on the same axes; the dotted line is the close-packed bound L/d - (N - 1)/2, which the
# inset of (a) magnifies over 60 t0 around the cluster's closest approach to it.
load 'figures/style.gp'
set datafile separator whitespace
bound = 1000 - 19 / 2.0
set xrange [*:*]
stats dat('fig3a-trace') using 1:2 nooutput
t_a = STATS_min_x; ymin = STATS_min_y; t_top = STATS_pos_max_y
set yrange [ymin - 5:bound + 5]
set xlabel L_t
set xtics 1000
L_cm = tex('$\tilde{x}_{\mathrm{CM}}$', 'x̃_{CM}')
set ylabel L_cm
unset key
trace = "with lines lc rgb '#d62728' lw 1"
set multiplot
set origin 0, 0; set size 0.5, 1
set title tex('(a) $e = 0.99$', '(a) e = 0.99')
plot dat('fig3a-trace') using 1:2 @trace, bound with lines ls 4
set origin 0.5, 0; set size 0.5, 1
set title tex('(b) $e = 0.9999$', '(b) e = 0.9999')
plot dat('fig3b-trace') using 1:2 @trace, bound with lines ls 4
set origin 0.07, 0.17; set size 0.22, 0.36
unset title; unset xlabel; unset ylabel
set object 1 rectangle from graph 0, 0 to graph 1, 1 behind fillcolor rgb 'white' fillstyle solid noborder
set xrange [t_top - 30:t_top + 30]
set yrange [bound - 6:bound + 1]
set xtics 30; set ytics 2
set format x tex('\scriptsize %.0f', '%.0f')
set format y tex('\scriptsize %.0f', '%.0f')
set border 15
plot dat('fig3a-trace') using 1:2 @trace, bound with lines ls 4
unset multiplot
