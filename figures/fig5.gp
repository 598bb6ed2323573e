# Fig. 5: MD (dashed red, error band) against the hydrodynamic model (solid blue) at e = 0.9999,
# (a, b) N = 187, (c, d) N = 567 (scenes fig5-N187, fig5-N567; C fitted on N = 187).
rows = 2
load 'figures/style.gp'
set xlabel L_x
set multiplot layout 2,2
do for [q = 1:4] {
  stem = q <= 2 ? 'fig5-N187' : 'fig5-N567'
  col = (q % 2 == 1) ? 'n' : 'T'
  set ylabel (col eq 'n' ? L_n : L_T)
  set title sprintf('(%s) %s', word('a b c d', q), tex(q <= 2 ? '$N = 187$' : '$N = 567$', q <= 2 ? 'N = 187' : 'N = 567'))
  set yrange [0:1.05]
  if (col eq 'n') { set key top left } else { set key top right }
  plot csv(stem) using 'x':(lo(col)):(hi(col)) with filledcurves @band notitle, \
       csv(stem) using 'x':col with lines ls 1 title 'MD', \
       csv(stem.'-hydro') using 'x':col with lines ls 2 title 'hydrodynamics'
}
unset multiplot
