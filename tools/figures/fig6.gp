# fig6.gp -- the paper's Fig. 6 (a: fig6a.deck, b: fig6b.deck): W_hat against
# V_hat, semilog x, one curve per load (the blocks of sweep-W_vs_V.dat);
# open points the same energy from the bulk dissipation (col 3), bars the
# estimated error W_hat_err (the table's last column).
load "tools/figures/common.gp"
f = d . "/sweep-W_vs_V.dat"
nb = int(system("grep -c '^# block' " . f))
ne = int(system("awk '!/^#/ && NF { print NF; exit }' " . f))
lab(b) = system(sprintf("sed -n 's/^# block %d: FN_HAT = *//p' %s", b, f))
set logscale x
set format x "10^{%L}"
set xlabel "{/:Italic V̂}_s = {/:Italic V}_s τ/ε"
set ylabel "{/:Italic Ŵ} = {/:Italic W}/({/:Italic E}_0^* {/:Italic R l}_0)"
set title title noenhanced font ",13"
set key outside right top vertical
plot for [b = 0:nb - 1] f index b using 1:2 with linespoints lw 2 pt 7 lc b + 1 \
        title (lab(b) eq "" ? "-∮F_t' dc" : sprintf("F_n/(E_0^* R) = %g", real(lab(b)))), \
     for [b = 0:nb - 1] f index b using 1:3 with points pt 6 ps 1.6 lc b + 1 notitle, \
     for [b = 0:nb - 1] f index b using 1:2:(column(ne)) with yerrorbars pt 0 lw 1.5 lc b + 1 notitle, \
     NaN with points pt 6 ps 1.6 lc rgb "black" title "bulk dissipation", \
     keyentry with yerrorbars pt 0 lw 1.5 lc rgb "black" title "± W\\_hat\\_err (estimated error)"
