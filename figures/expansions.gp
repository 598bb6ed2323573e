# New: the cluster's expansions (depth D > 0.1 of the free length) of every MD scene, from every
# replica: survival functions P(X >= x) of (a) each expansion's depth, (b) its duration and (c)
# the waiting time from one start to the next, beside what memoryless expansions at the run's
# rate would give (dotted); (d) the share of the dilute window's density (filled) and of S
# (open) held by the batches during expansions deeper than 0.1 (circles) and 0.5 (squares),
# against the share of time they cover: on the diagonal an expansion brings nothing extra.
rows = 2
load 'figures/style.gp'
set datafile separator whitespace
scenes = 'fig1 fig4-e0.999 fig4-e0.9995 fig5-N187 fig5-N567'
names = tex('"$N=20$, $e=0.99$" "$N=187$, $e=0.999$" "$N=187$, $e=0.9995$" "$N=187$, $e=0.9999$" "$N=567$, $e=0.9999$"', \
            '"N=20, e=0.99" "N=187, e=0.999" "N=187, e=0.9995" "N=187, e=0.9999" "N=567, e=0.9999"')
colours = "'#9467bd' '#d62728' '#ff7f0e' '#1f77b4' '#2ca02c'"
f(i, k) = dat(word(scenes, i).'-exp-'.k)
pos(x) = x > 0 ? x : 1/0
set multiplot layout 2,2
set logscale xy
set autoscale x
set format x tex('$10^{%T}$', '10^{%T}')
set format y tex('$10^{%T}$', '10^{%T}')
set ylabel tex('$P(X\ge x)$', 'P(X ≥ x)')
set key bottom left
set xrange [0.1:1]
set yrange [1e-4:1]
set xlabel tex('(a) depth $D$ of the expansion (fraction of $\tilde x_1$)', '(a) depth D of the expansion (fraction of x1)')
plot for [i=1:5] f(i, 'depth') using 1:2 with steps lw 2 lc rgb word(colours, i) title word(names, i)
set autoscale x
unset key
set xlabel tex('(b) duration $/t_0$', '(b) duration / t0')
plot for [i=1:5] f(i, 'duration') using (pos($1)):2 with steps lw 2 lc rgb word(colours, i) notitle
set xlabel tex('(c) waiting time from start to start $/t_0$', '(c) waiting time from start to start / t0')
set key bottom left
plot for [i=1:5] f(i, 'waiting') using (pos($1)):2 with steps lw 2 lc rgb word(colours, i) notitle, \
     for [i=1:5] f(i, 'waiting') using (pos($1)):3 with lines dt 3 lw 1.5 lc rgb word(colours, i) \
       title (i == 1 ? tex('memoryless, same rate', 'memoryless, same rate') : '')
set xrange [1e-3:1]
set yrange [1e-3:1]
set xlabel tex('(d) share of the averaging time during expansions', '(d) share of the averaging time during expansions')
set ylabel tex('share of $\tilde n$ (filled), of $S$ (open)', 'share of ñ (filled), of S (open)')
set key top left
plot for [i=1:5] f(i, 'shares') using (pos($2)):(pos($3)):($1 > 0.3 ? 5 : 7) with points pt variable ps 1 \
       lc rgb word(colours, i) notitle, \
     for [i=1:5] f(i, 'shares') using (pos($2)):(pos($4)):($1 > 0.3 ? 4 : 6) with points pt variable ps 1 \
       lc rgb word(colours, i) notitle, \
     x with lines ls 4 title tex('no excess', 'no excess')
unset multiplot
