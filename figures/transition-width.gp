# New: the spread S of the cluster towards the hot wall (rods left of the close-packed boundary,
# see paper/report.tex) against 1 - e for N = 187: MD, each scene's summary spread_S with the
# larger of its blocking and replica errors (red), and the hydrodynamic model at the one fitted C
# (blue). The table is written by knudsen report-numbers: columns e, S_md, S_md_err, S_hydro,
# replicas, converged.
load 'figures/style.gp'
set datafile separator whitespace
set xrange [5e-5:2e-3]
set logscale x
set format x tex('$10^{%T}$', '10^{%T}')
set xlabel tex('$1 - e$', '1 - e')
set ylabel tex('$S$ [rods]', 'S [rods]')
set yrange [0:*]
set key center right
plot dat('transition-width') using (1 - $1):2:3 with yerrorlines lc rgb '#d62728' dt 2 lw 2 pt 7 title 'MD', \
     '' using (1 - $1):4 with linespoints ls 2 pt 5 title 'hydrodynamics'
