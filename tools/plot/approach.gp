# approach.gp -- an APPROACH run (DIR/approach.dat): the force and the
# contact length against the approach delta, approach and retraction apart,
# the jumps marked, the pull-off force of DIR/summary.dat as a line.  The
# keys stand right of the panels, off the curves.
load A . "common.gp"
f = dir . "/approach.dat"
fc = real(sval("pulloff_Fn_hat"))
cp = colno(f, "phase"); cd = colno(f, "delta/eps"); cf = colno(f, "Fn_hat")
cl = colno(f, "L/eps"); cj = colno(f, "jump")
line2 = sprintf("pulloff_Fn_hat %.5g,  jump_in_delta %s,  jump_out_delta %s", \
    fc, sval("jump_in_delta"), sval("jump_out_delta"))
ROWS = 2; COLS = 1; RM = 0.71
@title2
set xzeroaxis lt -1
set key at screen 0.73, graph 1 left top Left reverse width -3
set format x ""
set xlabel ""
set ylabel "normal force {/:Italic F}_n/({/:Italic E}_0^* {/:Italic R})"
if (fc == fc) { set arrow 1 from graph 0, first fc to graph 1, first fc nohead dt 2 lc rgb "#cc0000" }
plot f using (column(cp) > 0 ? column(cd) : 1/0):cf with lines lw 2 lc 1 title "approach", \
     f using (column(cp) < 0 ? column(cd) : 1/0):cf with lines lw 2 lc 2 title "retraction", \
     f using (column(cj) == 1 ? column(cd) : 1/0):cf with points pt 7 ps 1.5 lc rgb "#cc0000" title "a jump (the step after)", \
     NaN with lines dt 2 lc rgb "#cc0000" title "pull-off force"
unset arrow 1
unset label 98; unset label 99
set format x "%g"
set xlabel "approach δ/ε (into the substrate +)"
set ylabel "contact length {/:Italic L}/ε"
plot f using (column(cp) > 0 ? column(cd) : 1/0):cl with lines lw 2 lc 1 title "approach", \
     f using (column(cp) < 0 ? column(cd) : 1/0):cl with lines lw 2 lc 2 title "retraction"
unset multiplot
