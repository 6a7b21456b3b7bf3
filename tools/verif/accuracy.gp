# accuracy.gp -- the error bars against the true error and the CPU against
# the accuracy reached (doc/verification-accuracy.md, doc/performance.md),
# from doc/data/accuracy.dat; run from the repository's top:
#   gnuplot tools/verif/accuracy.gp
set terminal pngcairo size 1300,520 font ",11"
set output 'doc/fig/accuracy.png'
set multiplot layout 1,2
set grid
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set key top left font ',10'
d = 'doc/data/accuracy.dat'
set xlabel '|W\_hat - W*| / W*  (true error)'
set ylabel 'W\_hat\_err / W\_hat  (error bar)'
set title 'The error bar against the true error (8 scenes)'
set xrange [5e-5:0.1]
set yrange [5e-5:0.1]
plot d u (strcol(2) eq '1E-1' ? $6 : NaN):7 w p pt 7 ps 1.3 t 'RTOL 1e-1', \
     d u (strcol(2) eq '1E-2' ? $6 : NaN):7 w p pt 5 ps 1.3 t 'RTOL 1e-2', \
     d u (strcol(2) eq '1E-3' ? $6 : NaN):7 w p pt 9 ps 1.3 t 'RTOL 1e-3', \
     x w l lc rgb 'black' t 'bar = error', \
     3 * x w l lc rgb 'gray' dt 2 t 'bar = 3 error'
set xlabel 'CPU s (one core)'
set ylabel '|W\_hat - W*| / W*'
set title 'The true error against the CPU, by scene'
set xrange [0.1:400]
set yrange [5e-5:0.1]
plot for [s in 'M2 M3 M4 M5 M6 M7 M8 M9'] d u ((strcol(1) eq s) ? $8 : NaN):6 w lp pt 7 t s, \
     0.1 w l lc rgb 'gray' dt 3 notitle, 0.01 w l lc rgb 'gray' dt 3 notitle, 0.001 w l lc rgb 'gray' dt 3 notitle
unset multiplot
