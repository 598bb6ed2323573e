# Fig. 1(a, b): configurations of the rods drawn to scale from the engine's state (scene fig1ab,
# md --snapshot-at): (a) the homogeneous random start, (b) the steady state, with the right end
# magnified. Each rod is a box of width d at its centre; the arrow above it is its velocity. The
# hot wall is the thick red line on the left, the elastic wall the thick black line on the right.
rows = 1.25
load 'figures/style.gp'
set datafile separator whitespace
# L, d and N of the scene (written by the pipeline beside the configurations).
stats dat('fig1ab-geometry') using 1 nooutput
L = STATS_min
stats dat('fig1ab-geometry') using 2 nooutput
d = STATS_min
stats dat('fig1ab-b') using 2 nooutput
vmax = STATS_max > -STATS_min ? STATS_max : -STATS_min
stats dat('fig1ab-a') using 2 nooutput
vmax = STATS_max > vmax ? STATS_max : vmax
vmax = -STATS_min > vmax ? -STATS_min : vmax
unset key
set border 0
unset ytics
unset ylabel
set yrange [-0.2:2.4]
rod = "with boxxyerror fc rgb '#444444' fs solid 1.0 noborder"
wall_hot = "lc rgb '#d62728' lw 5"
wall_el = "lc rgb 'black' lw 5"
# The velocity arrow of a rod: length 0.06 of the panel's width at the largest speed of both
# configurations.
arrow_scale(r) = 0.06 * r / vmax
tube(xl, xr) = sprintf("set arrow 1 from %g, 0 to %g, 0 nohead lc rgb 'gray' lw 1; set arrow 2 from %g, 1 to %g, 1 nohead lc rgb 'gray' lw 1", xl, xr, xl, xr)
set multiplot
set lmargin 3; set rmargin 3
set xtics out nomirror
set xlabel L_x offset 0, 0.6

set origin 0, 0.66; set size 1, 0.34
set xrange [0:L]
eval tube(0, L)
set arrow 3 from 0, -0.1 to 0, 1.1 nohead @wall_hot
set arrow 4 from L, -0.1 to L, 1.1 nohead @wall_el
set label 1 tex('(a) $t = 0$', '(a) t = 0') at graph 0.01, graph 0.95
set label 2 tex('\scriptsize hot wall', 'hot wall') at 0, -0.1 left offset 0.3, 0 tc rgb '#d62728'
set label 3 tex('\scriptsize elastic wall', 'elastic wall') at L, -0.1 right offset -0.3, 0
plot dat('fig1ab-a') using 1:(0.5):(d / 2):(0.5) @rod, \
     '' using 1:(1.5):(arrow_scale($2) * L):(0) with vectors lc rgb '#1f77b4' lw 1.5 filled head size screen 0.008, 20

set origin 0, 0.33; set size 1, 0.34
set label 1 tex('(b) steady state', '(b) steady state') at graph 0.01, graph 0.95
set arrow 5 from L - 60, -0.15 to L, -0.15 nohead lc rgb 'black' dt 3 lw 1
plot dat('fig1ab-b') using 1:(0.5):(d / 2):(0.5) @rod, \
     '' using 1:(1.5):(arrow_scale($2) * L):(0) with vectors lc rgb '#1f77b4' lw 1.5 filled head size screen 0.008, 20

# (b) magnified: the last 60 d, where every rod of the cluster is seen.
set origin 0, 0; set size 1, 0.34
unset arrow 5
set xrange [L - 60:L]
eval tube(L - 60, L)
unset arrow 3
unset label 2
set label 1 tex('(b), the right end magnified', '(b), the right end magnified') at graph 0.01, graph 0.95
plot dat('fig1ab-b') using 1:(0.5):(d / 2):(0.5) @rod, \
     '' using 1:(1.5):(arrow_scale($2) * 60):(0) with vectors lc rgb '#1f77b4' lw 1.5 filled head size screen 0.008, 20
unset multiplot
