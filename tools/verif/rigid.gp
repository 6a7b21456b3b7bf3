# rigid.gp -- plot of study 3 (run by tools/verif/rigid.sh from the repo root)
set terminal pngcairo size 1000,440 font ",11"
set output 'doc/fig/rigid.png'
set multiplot layout 1,2
set grid
set key bottom left
set xlabel '{/Symbol m}_T^{1.5}'
set ylabel 'pull-off / rigid pull-off (same cutoff)'
set title 'Rigid limit, R = 100 eps, cutoff 30 eps'
set xrange [0:0.1]
plot 'doc/data/rigid_pulloff.dat' u ($1**1.5):7 w lp pt 7 ps 1.3 t 'recip', \
     '' u ($1**1.5):($8/$6) w p pt 6 ps 2 t 'lj2d (LJ, half-space)', \
     '' u ($1**1.5):($10/($5*2.8655/2.4661)) w lp pt 4 t 'Maugis-Dugdale / its rigid limit', 1 w l lc rgb 'gray' notitle
set title 'Cutoff of the LJ tail, {/Symbol m}_T = 0.1'
set xlabel 'cutoff g_c / eps'
set ylabel '|F(g_c) / F(30) - 1|'
set logscale xy
set xrange [2.5:25]
set xtics (3, 5, 10, 20)
set format y '10^{%L}'
set key top right
plot 'doc/data/rigid_cutoff.dat' u 1:(abs($3)) w p pt 7 ps 1.3 t 'recip', \
     '' u 1:(abs($4)) w l lw 2 t 'rigid cylinder (rigid.awk)', \
     0.805*(x**-2.5-30**-2.5) w l dt 2 t '0.805 (g_c^{-2.5} - 30^{-2.5}), the tapered tail', \
     1.2*(x**-2.5-30**-2.5) w l dt 3 t '1.2 (...) (doc/theory.md)'
unset multiplot
