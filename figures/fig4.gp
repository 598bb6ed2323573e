# Fig. 4: N = 187 in L = 1000 d at three restitution coefficients; (a, b) MD, (c, d) the
# hydrodynamic model with the one C fitted at e = 0.9999 (scenes fig4-e0.999, fig4-e0.9995,
# fig5-N187).
rows = 2
load 'figures/style.gp'
stems = 'fig4-e0.999 fig4-e0.9995 fig5-N187'
es = '0.999 0.9995 0.9999'
red(i) = word('#f4a582 #e3553f #99000d', i)
blue(i) = word('#92c5de #4393c3 #053061', i)
lab(i) = tex(sprintf('$e = %s$', word(es, i)), sprintf('e = %s', word(es, i)))
set xrange [600:1000]
set xtics 100
set xlabel L_x
set multiplot layout 2,2
do for [q = 1:4] {
  col = (q % 2 == 1) ? 'n' : 'T'
  set ylabel (col eq 'n' ? L_n : L_T)
  set title sprintf('(%s) %s', word('a b c d', q), q <= 2 ? 'MD' : tex('hydrodynamics', 'hydrodynamics'))
  set yrange [0:(col eq 'n' ? 1.05 : 1.05)]
  if (col eq 'n') { set key top left } else { set key top right }
  if (q <= 2) {
    plot for [i = 1:3] csv(word(stems, i)) using 'x':(lo(col)):(hi(col)) with filledcurves fc rgb red(i) fs transparent solid 0.25 noborder notitle, \
         for [i = 1:3] csv(word(stems, i)) using 'x':col with lines lc rgb red(i) dt 2 lw 2 title lab(i)
  } else {
    plot for [i = 1:3] csv(word(stems, i).'-hydro') using 'x':col with lines lc rgb blue(i) dt 1 lw 2 title lab(i)
  }
}
unset multiplot
