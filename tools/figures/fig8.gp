# fig8.gp -- the paper's Fig. 8: W_hat against the Tabor parameter mu_T,
# semilog x (sweep-W_vs_MU.dat); open points the bulk dissipation (col 3),
# bars the estimated error W_hat_err (the table's last column).
load "tools/figures/common.gp"
f = d . "/sweep-W_vs_MU.dat"
ne = int(system("awk '!/^#/ && NF { print NF; exit }' " . f))
set logscale x
set xlabel "μ_T"
set ylabel "{/:Italic Ŵ} = {/:Italic W}/({/:Italic E}_0^* {/:Italic R l}_0)"
set title title noenhanced font ",13"
set key top left
plot f index 0 using 1:2 with linespoints lw 2 pt 7 lc 1 title "-∮F_t' dc", \
     f index 0 using 1:3 with points pt 6 ps 1.6 lc 1 title "bulk dissipation", \
     f index 0 using 1:2:(column(ne)) with yerrorbars pt 0 lw 1.5 lc 1 title "± W\\_hat\\_err (estimated error)"
