# New: Du, Li and Kadanoff's ideal gas of point particles (solid green, its own fitted C) against
# MD (dashed red) and the van der Waals model (solid blue) for N = 187, e = 0.9999 (scene
# fig5-N187).
load 'figures/style.gp'
f = csv('fig5-N187')
set xlabel L_x
set multiplot layout 1,2
do for [q = 1:2] {
  col = q == 1 ? 'n' : 'T'
  set ylabel (q == 1 ? L_n : L_T)
  set title (q == 1 ? '(a)' : '(b)')
  set yrange [0:(q == 1 ? 1.5 : 1.05)]
  if (q == 1) { set key top left } else { set key bottom left }
  plot f using 'x':(lo(col)):(hi(col)) with filledcurves @band notitle, \
       f using 'x':col with lines ls 1 title 'MD', \
       csv('fig5-N187-hydro') using 'x':col with lines ls 2 title 'van der Waals', \
       csv('fig5-N187-ideal') using 'x':col with lines ls 5 title 'ideal gas'
}
unset multiplot
