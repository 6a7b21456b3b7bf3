# mesh.gp -- plot of study 5 (run by tools/verif/mesh.sh from the repo root)
set terminal pngcairo size 1400,440 font ",11"
set output 'doc/fig/mesh.png'
set multiplot layout 1,3
set grid
set logscale xy
set format y '10^{%L}'
set xlabel 'h / cohesive zone (0.37 {/Symbol m}_T^{-1.5} (R eps)^{1/2})'
set ylabel '|relative error| (to the finest mesh)'
set title 'Mesh convergence, R = 100 eps'
set key top left font ',10'
set yrange [1e-5:1]
plot "< sed -n 's/^#e //p' doc/data/mesh_mu1.dat" u 2:(abs($3)) w lp pt 7 t 'pull-off, {/Symbol m}_T = 1', \
     "< sed -n 's/^#e //p' doc/data/mesh_mu6.dat" u 2:(abs($3)) w lp pt 5 t 'pull-off, {/Symbol m}_T = 6.08', \
     "< sed -n 's/^#e //p' doc/data/mesh_mu1.dat" u 2:(abs($4)) w lp pt 6 dt 2 t 'L at F = -0.0047, {/Symbol m}_T = 1', \
     "< sed -n 's/^#e //p' doc/data/mesh_mu6.dat" u 2:(abs($4)) w lp pt 4 dt 2 t 'L at F = -0.0047, {/Symbol m}_T = 6.08', \
     "< sed -n 's/^#e //p' doc/data/mesh_mu1.dat" u 2:(abs($5)) w lp pt 8 dt 3 t 'L at F = 0.012, {/Symbol m}_T = 1', \
     "< sed -n 's/^#e //p' doc/data/mesh_mu6.dat" u 2:(abs($5)) w lp pt 9 dt 3 t 'L at F = 0.012, {/Symbol m}_T = 6.08', \
     0.01 w l lc rgb 'gray' dt 4 t '1%'
unset logscale
set format y '%g'
set yrange [*:*]
set title 'Retraction at {/Symbol m}_T = 6.08: lattice trapping on coarse meshes'
set xlabel '{/Symbol d} / eps'
set ylabel 'F / (E_0^* R)'
set key bottom right
set xrange [-30:-1]
plot 'doc/data/mesh_curve_mu6.dat' index 0 u 2:3 w l lc 1 t 'h = eps', \
     '' index 1 u 2:3 w l lc 2 t 'h = eps/2', \
     '' index 2 u 2:3 w l lc 3 t 'h = eps/4', \
     '' index 3 u 2:3 w l lc 4 t 'h = eps/8', \
     '' index 4 u 2:3 w l lc 6 lw 2 t 'h = eps/16'
set title 'near the pull-off (jump flags: points)'
set xrange [-24:-18]
set yrange [-0.0945:-0.0915]
set key bottom right
plot '' index 2 u 2:3 w l lc 3 t 'h = eps/4', '' index 2 u 2:($5 == 1 ? $3 : NaN) w p pt 7 ps 0.7 lc 3 t 'flagged jumps, eps/4', \
     '' index 3 u 2:($5 == 1 ? $3 : NaN) w p pt 6 ps 0.7 lc 4 t 'flagged jumps, eps/8', \
     '' index 3 u 2:3 w l lc 4 t 'h = eps/8', \
     '' index 4 u 2:3 w l lc 6 lw 2 t 'h = eps/16'
unset multiplot
