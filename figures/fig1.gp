# Fig. 1(c, d): the steady state of N = 20 rods in L = 1000 d (scene fig1).
load 'figures/style.gp'
f = csv('fig1')
set multiplot layout 1,2
set xlabel L_x
set ylabel L_n
set title '(c)'
set yrange [0:*]
plot f using 'x':(lo('n')):(hi('n')) with filledcurves @band notitle, \
     f using 'x':'n' with lines ls 1 title 'MD'
set ylabel L_T
set title '(d)'
set yrange [0:1.05]
set key bottom left
plot f using 'x':(lo('T')):(hi('T')) with filledcurves @band notitle, \
     f using 'x':'T' with lines ls 1 title 'MD'
unset multiplot
