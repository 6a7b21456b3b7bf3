# approach.gp -- an APPROACH run (DIR/approach.dat): the force and the
# contact length against the approach delta, approach and retraction apart,
# the jumps marked, the pull-off force of DIR/summary.dat as a line.
load A . "common.gp"
f = dir . "/approach.dat"
fc = real(sval("pulloff_Fn_hat"))
line2 = sprintf("pulloff_Fn_hat %.5g,  jump_in_delta %s,  jump_out_delta %s", \
    fc, sval("jump_in_delta"), sval("jump_out_delta"))
ROWS = 2; COLS = 1
@title2
set xzeroaxis lt -1
set key left top
set format x ""
set xlabel ""
set ylabel "{/:Italic F}_n/({/:Italic E}_0^* {/:Italic R})"
if (fc == fc) { set arrow 1 from graph 0, first fc to graph 1, first fc nohead dt 2 lc rgb "#cc0000" }
plot f using ($2 > 0 ? $3 : 1/0):4 with lines lw 2 lc 1 title "approach", \
     f using ($2 < 0 ? $3 : 1/0):4 with lines lw 2 lc 2 title "retraction", \
     f using ($7 == 1 ? $3 : 1/0):4 with points pt 7 ps 1.5 lc rgb "#cc0000" title "a jump (the step after it)", \
     NaN with lines dt 2 lc rgb "#cc0000" title "pull-off force"
unset arrow 1
unset label 98; unset label 99
set format x "%g"
set xlabel "approach δ/ε (into the substrate +)"
set ylabel "{/:Italic L}/ε"
plot f using ($2 > 0 ? $3 : 1/0):5 with lines lw 2 lc 1 title "approach", \
     f using ($2 < 0 ? $3 : 1/0):5 with lines lw 2 lc 2 title "retraction"
unset multiplot
