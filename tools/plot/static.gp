# static.gp -- a static LOAD run (DIR/profile.dat): the pressure and the gap
# against x, with L, delta and pmax of DIR/summary.dat in the title.
load A . "common.gp"
f = dir . "/profile.dat"
adh = sval("L_eps") ne "nan" && system(sprintf("awk '!/^#/ && NF && $4 != 0 { n++ } END { print n + 0 }' '%s'", f)) > 0
# the x range: where the gap is below 5 eps (10 eps without adhesion), with a margin
xr = real(system(sprintf("awk '!/^#/ && NF && $5 < %g { a = $2 < 0 ? -$2 : $2; if (a > m) m = a } END { print (m > 0 ? 1.3 * m : 50) }' '%s'", adh ? 5 : 10, f)))
set xrange [-xr:xr]
line2 = sprintf("Fn_hat %s:  L_eps %.4g,  delta_eps %.4g,  pmax_E0s %.4g", \
    sval("Fn_hat"), real(sval("L_eps")), real(sval("delta_eps")), real(sval("pmax_E0s")))
ROWS = 2; COLS = 1
@title2
set xzeroaxis lt -1
# the contact length L: dashed lines at x = +-L/2 in both panels
hl = real(sval("L_eps")) / 2
if (hl == hl && hl > 0) { set arrow 1 from first -hl, graph 0 to first -hl, graph 1 nohead dt 3 lc rgb "#666666"; \
    set arrow 2 from first hl, graph 0 to first hl, graph 1 nohead dt 3 lc rgb "#666666" }
set format x ""
set xlabel ""
if (adh) {
    set ylabel "{/:Italic p}/σ_{max}"
    plot f using 2:4 with lines lw 2 title "pressure p/σ_{max} (compressive +)"
} else {
    set ylabel "{/:Italic p}/E_0^*"
    plot f using 2:3 with lines lw 2 title "pressure p/E_0^*"
}
unset label 98; unset label 99
set format x "%g"
set xlabel "{/:Italic x}/ε (from the indenter's axis)"
set ylabel "{/:Italic g}/ε"
set yrange [0:*]
if (adh) {
    plot f using 2:5 with lines lw 2 lc 2 title "gap g/ε", 1.2 with lines dt 2 lc rgb "#888888" title "g = 1.2 ε (the contact length's edge)"
} else {
    plot f using 2:5 with lines lw 2 lc 2 title "gap g/ε"
}
unset multiplot
