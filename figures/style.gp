# Shared by every figure script. The Makefile passes sfx (the fidelity suffix of the data files),
# kind ('pdf': cairolatex, compiled to a standalone vector PDF with LaTeX fonts; 'png': a quick
# look) and out (the output file). The paper's conventions: MD dashed red with an error band,
# hydrodynamics solid blue, the hybrid model solid black.
# A script may set rows (panel rows, default 1) before loading this file.
latex = (kind eq 'pdf')
if (!exists('rows')) rows = 1
if (latex) {
  set terminal cairolatex pdf standalone color size 16cm,(6.5*rows)cm header '\usepackage{amsmath}'
} else {
  set terminal pngcairo enhanced color size 1200,(480*rows) font 'DejaVu Sans,11'
}
set output out

csv(stem) = sprintf('data/%s%s.csv', stem, sfx)
dat(stem) = sprintf('data/%s%s.dat', stem, sfx)
set datafile separator comma
set datafile commentschars '#'

# Labels in the paper's dimensionless variables.
L_x = latex ? '$\tilde{x}$' : 'x̃'
L_n = latex ? '$\tilde{n}$' : 'ñ'
L_T = latex ? '$\tilde{T}$' : 'T̃'
L_t = latex ? '$t/t_0$' : 't/t_0'
L_kappa = latex ? '$\tilde{\kappa}$' : 'κ̃'
tex(a, b) = latex ? a : b

set style line 1 lc rgb '#d62728' dt 2 lw 2        # MD
set style line 2 lc rgb '#1f77b4' dt 1 lw 2        # hydrodynamics
set style line 3 lc rgb 'black' dt 1 lw 2          # hybrid model
set style line 4 lc rgb 'black' dt 3 lw 1.5        # bounds, second variants
set style line 5 lc rgb '#2ca02c' dt 1 lw 2        # ideal gas (Du-Li-Kadanoff)
band = "fc rgb '#d62728' fs transparent solid 0.25 noborder"  # MD error band, as @band
# The MD error band of column c: value -/+ its standard error.
lo(c) = column(c) - column(c.'_err')
hi(c) = column(c) + column(c.'_err')

# gnuplot cannot measure LaTeX text, so in the cairolatex output a key box would be sized wrongly
# and right-justified titles would run into the tic labels: no box there, titles left-justified.
if (latex) {
  set key top left Left reverse nobox samplen 2.5 spacing 1.1
} else {
  set key top left samplen 2.5 spacing 1.1 box opaque
}
set tics nomirror out
set border 3
set xrange [0:1000]
