# Fig. 7: N = 567, e = 0.9999: MD (dashed red) against the localized-energy-exchange model of
# Eqs. (16, 17) (solid black); thin dotted: the same model with footnote 27's plateau temperature
# (scene fig5-N567).
load 'figures/style.gp'
f = csv('fig5-N567')
set xlabel L_x
set multiplot layout 1,2
do for [q = 1:2] {
  col = q == 1 ? 'n' : 'T'
  set ylabel (q == 1 ? L_n : L_T)
  set title (q == 1 ? '(a)' : '(b)')
  set yrange [0:1.05]
  set key center right
  plot f using 'x':(lo(col)):(hi(col)) with filledcurves @band notitle, \
       f using 'x':col with lines ls 1 title 'MD', \
       csv('fig5-N567-hybrid') using 'x':col with lines ls 3 title tex('Eqs.~(16), (17)', 'Eqs. (16), (17)'), \
       csv('fig5-N567-hybrid-footnote') using 'x':col with lines ls 4 title tex('plateau of footnote 27', 'plateau of footnote 27')
}
unset multiplot
