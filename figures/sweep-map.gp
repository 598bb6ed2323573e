# The map of a sweep (knudsen map; report, "Beyond the paper"): every point at (N epsilon, N) on
# log axes, with the line N epsilon = 1 dashed, coloured by (a) the fraction of time with one rod
# alone in the gas (packed start), (b) the verdict's state by first-passage times from both
# starts (analysis/limits_map.h: one commuter, gas beside a cluster, fluid, coexisting states,
# collapse, undetermined; the coexistence region is the band of colour 4), (c) log10 of the
# clustering time tau_c from the homogeneous start (filled: its median; open triangles: the
# lower bound where fewer than half of the replicas clustered), (d, e) the hydrodynamic model's
# miss of the MD density and temperature (at the point's own fitted C), (f, g) the
# localized-exchange model's, (h) the fitted C. Open circles: no single steady state (coexisting
# or undetermined). Bars in (a): where the one-commuter fraction falls through one half,
# bracketed by the neighbouring points. The Makefile passes table, bounds, kind and out.
rows = 3.5
load 'figures/style.gp'
set datafile separator whitespace
set datafile missing 'NaN'
set multiplot layout 4,2
set logscale xy
set xrange [5e-5:20]
set yrange [1.4:900]
set format x tex('$10^{%T}$', '10^{%T}')
set format y '%g'
set ytics (2, 5, 20, 50, 187, 567)
set ylabel '$N$'
set arrow 1 from 1, graph 0 to 1, graph 1 nohead dt 2 lw 1 lc rgb 'gray40'
set colorbox
set cbtics
set tmargin 1.6
set bmargin 2.4
set palette defined (0 '#440154', 0.5 '#21918c', 1 '#fde725')
set xlabel tex('$N\varepsilon$', 'Nε') offset 0, 0.5
panel(s) = sprintf("set title '%s' offset 0, -0.6", s)
finite(v) = (v == v) ? v : 1/0
disagree = 'using 2:($4 == 0 ? $1 : 1/0) with points pt 6 ps 1.8 lc rgb "black" notitle'

eval panel('(a) one commuter, time fraction')
set cbrange [0:1]
plot table using 2:1:(finite($5)) with points pt 7 ps 1.3 lc palette notitle, \
     table @disagree, \
     bounds using 2:1:3:4 with xerrorbars pt 2 ps 1 lc rgb 'black' notitle

eval panel('(b) verdict by first-passage times (the colour scale: caption)')
set cbrange [0.5:6.5]
set cbtics 1
set palette maxcolors 6
set palette defined (1 '#1f77b4', 2 '#ff7f0e', 3 '#2ca02c', 4 '#9467bd', 5 '#d62728', 6 'gray60')
plot table using 2:1:($3 > 0 ? $3 : 1/0) with points pt 5 ps 1.3 lc palette notitle, table @disagree
set palette maxcolors 0
set palette defined (0 '#440154', 0.5 '#21918c', 1 '#fde725')
set autoscale cb
set cbtics autofreq

eval panel('(c) $\log_{10}\tau_c/t_0$ from the homogeneous start (open: lower bound)')
# A time below one window (1e3 t0, the state's resolution) is drawn at 1e3 t0.
window(c) = valid(c) && column(c) == column(c) ? log10(column(c) > 1e3 ? column(c) : 1e3) : 1/0
plot table using 2:1:(window(18)) with points pt 7 ps 1.3 lc palette notitle, \
     table using 2:1:(window(19)) with points pt 8 ps 1.3 lc palette notitle, \
     table @disagree

eval panel('(d) hydrodynamics, density miss')
plot table using 2:1:(finite($9)) with points pt 7 ps 1.3 lc palette notitle, table @disagree
eval panel('(e) hydrodynamics, temperature miss')
plot table using 2:1:(finite($10)) with points pt 7 ps 1.3 lc palette notitle, table @disagree
eval panel('(f) localized exchange, density miss')
plot table using 2:1:(finite($11)) with points pt 7 ps 1.3 lc palette notitle, table @disagree
eval panel('(g) localized exchange, temperature miss')
plot table using 2:1:(finite($12)) with points pt 7 ps 1.3 lc palette notitle, table @disagree
eval panel('(h) $\log_{10} C$ fitted at the point')
plot table using 2:1:(finite(log10($13))) with points pt 7 ps 1.3 lc palette notitle, table @disagree
unset multiplot
