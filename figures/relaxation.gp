# New: relaxation from the start. For S and the rods' mean centre x_CM, each scene run again
# with no transient (knudsen relaxation): the fraction of the fitted amplitude still to relax,
# (y - y_inf)/A, in windows of time since the start (doubling from the first batch), the mean
# over independent replicas with its standard error (points), and the fit's
# exp(-(t/tau)^beta) averaged over each window (lines). Filled: the packed start of every scene;
# open: N = 20 from the paper's homogeneous start.
load 'figures/style.gp'
set datafile separator whitespace
runs = 'fig1-relax-cluster fig4-e0.999-relax-cluster fig4-e0.9995-relax-cluster fig5-N187-relax-cluster fig5-N567-relax-cluster fig1-relax-homogeneous'
names = tex('"$20$, $0.99$" "$187$, $0.999$" "$187$, $0.9995$" "$187$, $0.9999$" "$567$, $0.9999$" "$20$, $0.99$, homog."', \
            '"20, 0.99" "187, 0.999" "187, 0.9995" "187, 0.9999" "567, 0.9999" "20, 0.99, homog."')
colours = "'#9467bd' '#d62728' '#ff7f0e' '#1f77b4' '#2ca02c' '#9467bd'"
quantities = tex('"$S$" "$x_{\mathrm{CM}}$"', '"S" "x_{CM}"')
f(i) = dat(word(runs, i))
# Columns of quantity q (1: S, 2: x_CM): scaled mean, its error, the fit's.
cq(q) = 3 + 3 * (q - 1)
mid(lo, hi) = lo > 0 ? sqrt(lo * hi) : hi / 2
set multiplot layout 1,2
set logscale x
set autoscale x
set format x tex('$10^{%T}$', '10^{%T}')
set xlabel tex('time since the start $t/t_0$', 'time since the start t/t0')
set yrange [-0.4:1.4]
set key at graph 0.6, 0.98 left samplen 1 notitle
do for [q=1:2] {
  set title word(quantities, q)
  set ylabel (q == 1 ? tex('$(y - y_\infty)/A$', '(y - y_∞)/A') : '')
  if (q == 1) { set key } else { unset key }
  plot for [i=1:6] f(i) using (mid($1, $2)):(column(cq(q))):(column(cq(q) + 1)) \
         with yerrorbars pt (i == 6 ? 6 : 7) ps 0.5 lc rgb word(colours, i) title word(names, i), \
       for [i=1:6] f(i) using (mid($1, $2)):(column(cq(q) + 2)) with lines lw 1.5 \
         lc rgb word(colours, i) notitle, \
       0 with lines ls 4 notitle
}
unset multiplot
