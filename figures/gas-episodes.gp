# New: the multi-commuter episodes (more rods than the commuter in the gas, k >= 2) of every MD
# scene, from every replica (knudsen expansions, "gas"): survival functions P(X >= x) of (a) the
# closed episodes' lifetimes and (b) the gaps from one episode's end to the next one's start in a
# replica, each beside the memoryless exp(-x / mean) of the same mean (dotted); (c) the fraction
# of episodes whose largest k is at least k; (d) the fraction of the averaged time at each k.
rows = 2
load 'figures/style.gp'
set datafile separator whitespace
scenes = 'fig1 fig4-e0.999 fig4-e0.9995 fig5-N187 fig5-N567'
names = tex('"$N=20$, $e=0.99$" "$N=187$, $e=0.999$" "$N=187$, $e=0.9995$" "$N=187$, $e=0.9999$" "$N=567$, $e=0.9999$"', \
            '"N=20, e=0.99" "N=187, e=0.999" "N=187, e=0.9995" "N=187, e=0.9999" "N=567, e=0.9999"')
colours = "'#9467bd' '#d62728' '#ff7f0e' '#1f77b4' '#2ca02c'"
f(i, k) = dat(word(scenes, i).'-gas-'.k)
pos(x) = x > 0 ? x : 1/0
# How many scenes have any row of kind k: a short run may have met no episode, or no second one in
# a replica, and gnuplot cannot autoscale an axis without points.
rows_of(k) = sum [i=1:5] int(system('grep -cv "^#" '.f(i, k).' || true'))
set multiplot layout 2,2
set logscale xy
set format x tex('$10^{%T}$', '10^{%T}')
set format y tex('$10^{%T}$', '10^{%T}')
set ylabel tex('$P(X\ge x)$', 'P(X ≥ x)')
set yrange [1e-3:1]
set key bottom left
set xlabel tex('(a) lifetime of an episode $/t_0$', '(a) lifetime of an episode / t0')
# A panel without points gets a fixed axis and says why it is empty.
none = 'no such interval in these runs'
if (rows_of('duration') == 0) { set xrange [1:10]; set label 1 none at graph 0.5, 0.5 center } else { set autoscale x }
plot for [i=1:5] f(i, 'duration') using (pos($1)):2 with steps lw 2 lc rgb word(colours, i) title word(names, i), \
     for [i=1:5] f(i, 'duration') using (pos($1)):3 with lines dt 3 lw 1.5 lc rgb word(colours, i) \
       title (i == 1 ? tex('$e^{-x/\text{mean}}$', 'exp(-x/mean)') : '')
unset key
unset label 1
set xlabel tex('(b) gap from one episode to the next $/t_0$', '(b) gap from one episode to the next / t0')
if (rows_of('gap') == 0) { set xrange [1:10]; set label 1 none at graph 0.5, 0.5 center } else { set autoscale x }
plot for [i=1:5] f(i, 'gap') using (pos($1)):2 with steps lw 2 lc rgb word(colours, i) notitle, \
     for [i=1:5] f(i, 'gap') using (pos($1)):3 with lines dt 3 lw 1.5 lc rgb word(colours, i) notitle
unset label 1
set xlabel tex('(c) largest number of rods in the gas, $k_{\max}$', '(c) largest number of rods in the gas, k_{max}')
set ylabel tex('$P(k_{\max}\ge k)$', 'P(k_{max} ≥ k)')
set format x '%g'
set xrange [2:200]
set yrange [1e-3:1]
plot for [i=1:5] f(i, 'kmax') using 1:(pos($3)) with steps lw 2 lc rgb word(colours, i) notitle
set xlabel tex('(d) rods in the gas, $k$ ($17$: $k>16$)', '(d) rods in the gas, k (17: k > 16)')
set ylabel tex('fraction of the averaged time at $k$', 'fraction of the averaged time at k')
unset logscale x
set xrange [0.5:17.5]
set yrange [1e-6:1]
set format y tex('$10^{%T}$', '10^{%T}')
plot for [i=1:5] f(i, 'fraction') using 1:(pos($2)) with linespoints lw 1.5 pt 7 ps 0.6 lc rgb word(colours, i) notitle
unset multiplot
