# New: convergence with averaging time. For the window's density and temperature and S of the
# Fig. 4/5 scenes, the summaries of nested prefixes of each run (the first b batches of every
# replica): top, the estimate over the whole run's with its error (the larger of the two; filled
# where the prefix counts as converged); bottom, both errors over the whole run's value, blocking
# solid, replica scatter dashed, and a 1/sqrt(t) line through the first scene's last blocking
# error.
rows = 2
load 'figures/style.gp'
set datafile separator whitespace
scenes = 'fig4-e0.999 fig4-e0.9995 fig5-N187 fig5-N567'
# Short titles (N, e), the panels are narrow.
names = tex('"$187$, $0.999$" "$187$, $0.9995$" "$187$, $0.9999$" "$567$, $0.9999$"', \
            '"187, 0.999" "187, 0.9995" "187, 0.9999" "567, 0.9999"')
colours = "'#d62728' '#ff7f0e' '#1f77b4' '#2ca02c'"
quantities = tex('"$\tilde n$ in the window" "$\tilde T$ in the window" "$S$"', '"ñ in the window" "T̃ in the window" "S"')
f(i) = dat(word(scenes, i).'-convergence')
# Columns of quantity q (1..3): value, blocking error, replica error (each over the whole run's
# value), converged.
cv(q) = 3 + 4 * (q - 1)
# The anchors of the 1/sqrt(t) lines, before any axis range is set (stats skips points outside
# the current ranges): the first scene's last row.
do for [q=1:3] { stats f(1) using (lt = column(1), la = column(cv(q) + 1), 0) nooutput; eval sprintf('t%d = lt; a%d = la', q, q) }
big(q) = column(cv(q) + 1) > column(cv(q) + 2) || column(cv(q) + 2) != column(cv(q) + 2) ? column(cv(q) + 1) : column(cv(q) + 2)
pos(x) = x > 0 ? x : 1/0
set multiplot layout 2,3
set logscale x
set autoscale x
set format x tex('$10^{%T}$', '10^{%T}')
set xlabel tex('averaging time in all $t/t_0$', 'averaging time in all t/t0')
# The keys from the middle of the panels' empty upper right (gnuplot cannot measure LaTeX text,
# so a right-aligned key would be misplaced in the PDF).
set key at graph 0.42, 0.98 left
do for [q=1:3] {
  set title word(quantities, q)
  set ylabel (q == 1 ? 'estimate / whole run' : '')
  set yrange [0.4:1.6]
  if (q == 1) { set key at graph 0.4, 0.98 left samplen 1 notitle } else { unset key }
  plot for [i=1:4] f(i) using ($1 * (1 + 0.04 * (i - 2.5))):(column(cv(q))):(big(q)) \
         with yerrorbars pt 6 ps 0.5 lc rgb word(colours, i) notitle, \
       for [i=1:4] f(i) using ($1 * (1 + 0.04 * (i - 2.5))):(column(cv(q) + 3) > 0 ? column(cv(q)) : 1/0) \
         with points pt 7 ps 0.6 lc rgb word(colours, i) title word(names, i), \
       1 with lines ls 4 notitle
}
set logscale y
set format y tex('$10^{%T}$', '10^{%T}')
set yrange [*:*]
do for [q=1:3] {
  set title word(quantities, q)
  set ylabel (q == 1 ? 'error / whole run' : '')
  if (q == 1) { set key at graph 0.4, 0.98 left samplen 2 notitle } else { unset key }
  plot for [i=1:4] f(i) using 1:(pos(column(cv(q) + 1))) with linespoints pt 7 ps 0.4 lw 1.5 \
         lc rgb word(colours, i) title (q == 1 && i == 1 ? 'blocking' : ''), \
       for [i=1:4] f(i) using 1:(pos(column(cv(q) + 2))) with lines dt 2 lw 1.5 lc rgb word(colours, i) \
         title (q == 1 && i == 1 ? 'replicas' : ''), \
       value(sprintf('a%d', q)) * sqrt(value(sprintf('t%d', q)) / x) with lines ls 4 \
         title (q == 1 ? tex('$\propto t^{-1/2}$', '∝ t^{-1/2}') : '')
}
unset multiplot
