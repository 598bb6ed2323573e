# New: the rare events. (a) The commuter's launch speeds (ten bins per decade) against the
# flux-weighted Maxwellian the hot wall draws from, P(u < v) = 1 - exp(-v^2/2) (u in sqrt(T0/m)):
# launches per bin over all launches. (b) The fraction of the averaging time the cluster's edge
# spent deeper than D (a fraction of the free length x1), from the time in each depth bin.
rows = 2
load 'figures/style.gp'
set datafile separator whitespace
set multiplot layout 2,1
scenes = 'fig1 fig4-e0.999 fig4-e0.9995 fig5-N187 fig5-N567'
names = tex('"$N=20$, $e=0.99$" "$N=187$, $e=0.999$" "$N=187$, $e=0.9995$" "$N=187$, $e=0.9999$" "$N=567$, $e=0.9999$"', \
            '"N=20, e=0.99" "N=187, e=0.999" "N=187, e=0.9995" "N=187, e=0.9999" "N=567, e=0.9999"')
colours = "'#9467bd' '#d62728' '#ff7f0e' '#1f77b4' '#2ca02c'"
set logscale xy
set format x tex('$10^{%T}$', '10^{%T}')
set format y tex('$10^{%T}$', '10^{%T}')
# Each file's total, for the normalisations, before any axis range is set: stats skips the
# points outside the current ranges.
do for [i=1:5] { stats dat(word(scenes, i).'-launches') using 2 nooutput; eval sprintf('total%d = STATS_sum', i) }
do for [i=1:5] { stats dat(word(scenes, i).'-depths') using 2 nooutput; eval sprintf('dtotal%d = STATS_sum', i) }
set xrange [1e-4:10]
set yrange [1e-9:1]
set xlabel tex('launch speed $u/\sqrt{T_0/m}$', 'launch speed u/sqrt(T0/m)')
set ylabel 'launches per bin / all'
set key bottom right
F(v) = 1 - exp(-v * v / 2)
step = 10**0.1
plot for [i=1:5] dat(word(scenes, i).'-launches') using ($1 > 0 ? $1 * sqrt(step) : 1/0):($2 / value(sprintf('total%d', i))) \
       with points pt 7 ps 0.6 lc rgb word(colours, i) title word(names, i), \
     '+' using 1:(F($1 * sqrt(step)) - F($1 / sqrt(step))) with lines ls 4 title tex('flux Maxwellian', 'flux Maxwellian')
set xrange [1e-3:1]
set yrange [1e-7:1]
set xlabel tex('depth $D$ of the cluster edge (fraction of $\tilde x_1$)', 'depth D of the cluster edge (fraction of x1)')
set ylabel 'fraction of time deeper than D'
set key bottom left
# P(D > lower edge of bin k) = 1 - (time in bins below k) / total: a running sum, reset at each
# file's first row.
plot for [i=1:5] dat(word(scenes, i).'-depths') \
       using 1:((column(0) == 0 ? acc = 0 : 0), s = acc, acc = acc + $2, 1 - s / value(sprintf('dtotal%d', i))) \
       with steps lc rgb word(colours, i) lw 2 title word(names, i)
unset multiplot
