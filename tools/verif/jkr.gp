# jkr.gp -- plot of study 2 (run by tools/verif/jkr.sh from the repo root)
set terminal pngcairo size 1450,440 font ",11"
set output 'doc/fig/jkr.png'
set multiplot layout 1,3
set grid
set xlabel '{/Symbol m}_T'
set ylabel 'pull-off / 2D JKR'
set title 'Pull-off against 2D JKR, R = 100 eps'
set key bottom left font ',10'
set logscale x
set xrange [0.8:12]
set yrange [0.8:1.02]
plot 'doc/data/md_curve.dat' u 1:6 w l lw 2 lc rgb 'gray' t 'Maugis-Dugdale', \
     'doc/data/jkr_pulloff.dat' u 1:($2 == 3 ? $7 : NaN) w p pt 4 ps 1.4 t 'recip, cutoff 3', \
     '' u 1:($2 == 3 ? $9 : NaN) w p pt 5 ps 1.0 t 'recip, cutoff 3 / JKR of the cut law', \
     '' u 1:($2 == 10 ? $7 : NaN) w p pt 6 ps 1.4 t 'recip, cutoff 10', \
     '' u 1:($2 == 10 ? $9 : NaN) w p pt 7 ps 1.0 t 'recip, cutoff 10 / JKR of the cut law', \
     '' u 1:(strcol(12) eq 'nan' ? NaN : $12/$6) w p pt 3 ps 2 t 'lj2d (same cutoff)', 1 w l lc rgb 'black' notitle
unset logscale x
set xrange [0:*]
set yrange [*:*]
set title 'Half-width against load, {/Symbol m}_T = 4, cutoff 10'
set xlabel 'a / eps'
set ylabel 'F / (E_0^* R)'
set key top left
plot 'doc/data/jkr_md_mu4.dat' u 1:4 w l lw 2 t '2D JKR', \
     '' u 1:3 w l dt 2 t 'Maugis-Dugdale (a)', \
     'doc/data/jkr_curve_mu4.dat' u 2:1 w l lw 1 t 'recip APPROACH, retraction (L/2)', \
     'doc/data/jkr_load_mu4.dat' u 2:1 w p pt 7 ps 1.4 t 'recip LOAD (L/2)', \
     '' u 5:1 w p pt 6 ps 2 t 'lj2d (L/2)'
set title 'Half-width / 2D JKR, cutoff 10'
set xlabel 'F / |F_{JKR}|'
set ylabel 'L/2 / a_{JKR}'
set xrange [-0.9:0.2]
set key bottom right
plot for [m in '1.0 2.0 4.0 6.08'] 'doc/data/jkr_load.dat' u ($1 == real(m) ? $3 : NaN):(strcol(8) eq 'nan' ? NaN : $8) w lp pt 7 t '{/Symbol m}_T = '.m, \
     '' u 3:(strcol(10) eq 'nan' ? NaN : $9/$5) w p pt 6 ps 1.8 lc rgb 'black' t 'lj2d', 1 w l lc rgb 'gray' notitle
unset multiplot
