# Fig. 6: the thermal conductivity κ̃(x̃) of the hydrodynamic solution for N = 187 (Eq. (15), solid
# blue, left axis) beside the energy exchange E_exch(x̃) measured in MD (dotted black with its
# error band, right axis) (scene fig5-N187).
load 'figures/style.gp'
f = csv('fig5-N187')
set xrange [0:1000]
set xlabel L_x
set ylabel L_kappa
set logscale y
set format y tex('$10^{%T}$', '10^{%T}')
set y2label tex('$E_{\mathrm{exch}}$ [$T_0$ per $t_0$ and $d$]', 'E_{exch}')
set y2tics nomirror
set y2range [0:*]
set border 11
set key top left
plot csv('fig5-N187-hydro') using 'x':'kappa' axes x1y1 with lines ls 2 title tex('$\tilde{\kappa}$ (hydrodynamics)', 'κ̃ (hydrodynamics)'), \
     f using 'x':(lo('E_exch')):(hi('E_exch')) axes x1y2 with filledcurves fc rgb 'gray' fs transparent solid 0.4 noborder notitle, \
     f using 'x':'E_exch' axes x1y2 with lines lc rgb 'black' dt 3 lw 2 title tex('$E_{\mathrm{exch}}$ (MD)', 'E_{exch} (MD)')
