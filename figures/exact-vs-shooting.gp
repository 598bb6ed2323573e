# New: the closed-form solution of the hydrodynamic model against the paper's shooting method for
# N = 187, e = 0.9999 and the fitted C (scene fig5-N187): (a) the two temperature profiles,
# (b) their difference, interpolated onto the shooting samples.
load 'figures/style.gp'
ex = csv('fig5-N187-hydro')
sh = csv('fig5-N187-shooting')
set xlabel L_x
set multiplot layout 1,2
set title '(a)'
set ylabel L_T
set yrange [0:1.05]
set key top right
plot ex using 'x':'T' with lines ls 2 title tex('closed form', 'closed form'), \
     sh using 'x':'T' every 8 with points pt 6 ps 0.6 lc rgb 'black' title 'shooting'
set title '(b)'
set ylabel tex('$\tilde{n}$ and $\tilde{T}$ along the tube', 'ñ, T̃')
set logscale y
set format y tex('$10^{%T}$', '10^{%T}')
set yrange [1e-6:1.5]
set key bottom left
plot ex using 'x':'n' with lines ls 2 title tex('$\tilde{n}$ closed form', 'ñ closed form'), \
     sh using 'x':'n' every 8 with points pt 6 ps 0.6 lc rgb 'black' title tex('$\tilde{n}$ shooting', 'ñ shooting'), \
     ex using 'x':'T' with lines ls 4 title tex('$\tilde{T}$ closed form', 'T̃ closed form'), \
     sh using 'x':'T' every 8 with points pt 2 ps 0.6 lc rgb 'black' title tex('$\tilde{T}$ shooting', 'T̃ shooting')
unset multiplot
