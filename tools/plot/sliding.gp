# sliding.gp -- a SLIDING run (DIR/history.dat, DIR/cycles.dat): the
# hysteresis loop, F_t' and F_t against the indenter position c over the
# last cycle (W_hat is the area inside the F_t' loop over R l0), and W_hat
# per cycle from both the loop and the bulk dissipation, the last cycle's
# W_hat_err as its error bar.  Without cycles (NCYCLES 0) the run-in: F_t'
# against the travel.  The columns are found by their names; R/EPS and
# STROKE/EPS are read from deck.echo (its groups, for a deck in physical
# units).
load A . "common.gp"
h = dir . "/history.dat"
cy = dir . "/cycles.dat"
R = field("INDENTER", "R/EPS")
l0 = field("SLIDING", "STROKE/EPS")
loop = "< awk -f '" . A . "lastcycle.awk' '" . h . "'"
cr = colno(h, "r_hat"); cdir = colno(h, "dir"); cft = colno(h, "Ft_hat"); cfp = colno(h, "Ftp_hat")
ncyc = int(system(sprintf("awk '!/^#/ && NF { n++ } END { print n + 0 }' '%s' 2>/dev/null", cy)))
set xzeroaxis lt -1
if (ncyc > 0) {
    werr = real(sval("W_hat_err"))
    line2 = sprintf("W_hat %.5g,  W_hat_bulk %.5g,  W_hat_err %.2g,  L0_eps %.4g,  cycles_run %s,  periodic %s", \
        real(sval("W_hat")), real(sval("W_hat_bulk")), werr, real(sval("L0_eps")), sval("cycles_run"), sval("periodic"))
    ROWS = 1; COLS = 2
    @title2
    set lmargin at screen 0.12; set rmargin at screen 0.60; set tmargin at screen 0.84; set bmargin at screen 0.20
    set xlabel "indenter position {/:Italic c}/ε"
    set ylabel "tangential force {/:Italic F}_t/({/:Italic E}_0^* {/:Italic R})"
    set key at screen 0.36, screen 0.03 center bottom maxrows 2 width -6
    set autoscale xfix
    set offsets graph 0.04, graph 0.04, graph 0.05, graph 0.05
    set title "the last cycle (arrows: direction of motion)"
    # arrows along the loop at a quarter and three quarters of it
    plot loop using (column(cr) * R):cfp with lines lw 2 lc 1 title "F_t' = -dU/dc (its loop area: W)", \
         loop using (column(cr) * R):cft with lines lw 1.5 dt 2 lc 2 title "F_t, Eq. 3", \
         loop every 30::15 using (column(cr) * R):cfp:(column(cdir) * l0 / 12):(0) with vectors head filled size screen 0.012,25 lc 1 notitle
    set lmargin at screen 0.72; set rmargin at screen 0.97; set tmargin at screen 0.84; set bmargin at screen 0.20
    unset label 98; unset label 99
    set title "W per cycle"
    set xlabel "cycle after the run-in"
    set ylabel "{/:Italic W}/({/:Italic E}_0^* {/:Italic R l}_0)"
    set key at screen 0.845, screen 0.03 center bottom maxrows 3 width -4
    set autoscale xfix
    set xrange [0.5:ncyc + 0.5]
    if (ncyc <= 10) { set xtics 1; set mxtics 1 } else { set xtics autofreq; set mxtics }
    # the range holds zero, every value and the error bar, whatever their sign
    set yrange [*<0:0<*]
    set offsets 0, 0, graph 0.05, graph 0.05
    cw = colno(cy, "W_hat"); cb = colno(cy, "W_hat_bulk"); cc = colno(cy, "cycle")
    plot cy using cc:cw with linespoints lw 2 pt 7 lc 1 title "W_{hat} (the loop)", \
         cy using cc:cb with linespoints lw 1.5 pt 6 ps 1.5 dt 2 lc 2 title "W_{hat,bulk} (bulk dissipation)", \
         (werr == werr ? cy : NaN) every ::(ncyc - 1)::(ncyc - 1) using cc:cw:(werr) with yerrorbars lw 1.5 pt 7 lc 1 title "W_hat +- W_hat_err (last cycle)" noenhanced
    unset multiplot
} else {
    set title title . sprintf("\nthe run-in only: steady %s,  L_eps %.4g", sval("steady"), real(sval("L_eps"))) font ",12" noenhanced
    set xlabel "indenter position {/:Italic c}/ε"
    set ylabel "tangential force {/:Italic F}_t/({/:Italic E}_0^* {/:Italic R})"
    set rmargin at screen 0.74
    set key at screen 0.76, graph 1 left top Left reverse
    plot h using (column(cr) * R):cfp with lines lw 2 lc 1 title "F_t' = -dU/dc", h using (column(cr) * R):cft with lines dt 2 lc 2 title "F_t, Eq. 3"
}
