# static.gp -- a static LOAD run (DIR/profile.dat): the pressure and the gap
# against x, with L, delta and pmax of DIR/summary.dat in the title.  The
# keys stand right of the panels, off the curves.
load A . "common.gp"
f = dir . "/profile.dat"
cx = colno(f, "x/eps"); cpe = colno(f, "p/E0*"); cps = colno(f, "p/sigma_max"); cg = colno(f, "g/eps")
adh = sval("L_eps") ne "nan" && system(sprintf("awk -v c=%d '!/^#/ && NF && $c != 0 { n++ } END { print n + 0 }' '%s'", cps, f)) > 0
# the x range: where the gap is below 5 eps (10 eps without adhesion), with a margin
xr = real(system(sprintf("awk -v cx=%d -v cg=%d '!/^#/ && NF && $cg < %g { a = $cx < 0 ? -$cx : $cx; if (a > m) m = a } END { print (m > 0 ? 1.3 * m : 50) }' '%s'", cx, cg, adh ? 5 : 10, f)))
set xrange [-xr:xr]
line2 = sprintf("Fn_hat %.4g:  L_eps %.4g,  delta_eps %.4g,  pmax_E0s %.4g", \
    real(sval("Fn_hat")), real(sval("L_eps")), real(sval("delta_eps")), real(sval("pmax_E0s")))
ROWS = 2; COLS = 1; RM = 0.71
@title2
set xzeroaxis lt -1
set key at screen 0.73, graph 1 left top Left reverse width -1
# the contact length L: dashed lines at x = +-L/2 in both panels
hl = real(sval("L_eps")) / 2
if (hl == hl && hl > 0) { set arrow 1 from first -hl, graph 0 to first -hl, graph 1 nohead dt 3 lc rgb "#666666"; \
    set arrow 2 from first hl, graph 0 to first hl, graph 1 nohead dt 3 lc rgb "#666666" }
set format x ""
set xlabel ""
if (adh) {
    set ylabel "pressure {/:Italic p}/σ_{max} (compressive +)"
    plot f using cx:cps with lines lw 2 title "pressure p/σ_{max}", NaN with lines dt 3 lc rgb "#666666" title "x = ±L/2"
} else {
    set ylabel "pressure {/:Italic p}/{/:Italic E}_0^* (compressive +)"
    plot f using cx:cpe with lines lw 2 title "pressure p/E_0^*", NaN with lines dt 3 lc rgb "#666666" title "x = ±L/2"
}
unset label 98; unset label 99
set format x "%g"
set xlabel "{/:Italic x}/ε (from the indenter's axis)"
set ylabel "gap {/:Italic g}/ε"
set yrange [0:*]
if (adh) {
    plot f using cx:cg with lines lw 2 lc 2 title "gap g/ε", 1.2 with lines dt 2 lc rgb "#888888" title "g = 1.2 ε (L's edge)"
} else {
    plot f using cx:cg with lines lw 2 lc 2 title "gap g/ε"
}
unset multiplot
