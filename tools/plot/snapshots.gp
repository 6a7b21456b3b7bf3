# snapshots.gp -- the pressure snapshots of a SLIDING run after the last
# reversal (DIR/snapshots.dat, OUTPUT SNAP or SNAPX): p against the position
# from the indenter's axis, one curve per snapshot, its time and travel
# after the reversal in the key (right of the panel, off the curves).
load A . "common.gp"
f = dir . "/snapshots.dat"
R = field("INDENTER", "R/EPS")
nb = int(system(sprintf("grep -c '^# block' '%s'", f)))
# block b's "t_hat after reversal T, travel/eps D" as a key entry
blk(b) = system(sprintf("awk -v b=%d '$1 == \"#\" && $2 == \"block\" && $3 == b \":\" { t = $7; d = $9; sub(/,$/, \"\", t); sub(/,$/, \"\", d); printf \"t/τ = %%.3g, travel %%.3g ε\", t, d }' '%s'", b, f))
cxc = colno(f, "xc/R"); cp = colno(f, "p_hat")
adh = sval("L_eps") ne "nan" && int(system(sprintf("grep -c 'p/sigma_max' '%s'", dir . "/profile.dat"))) > 0
set title title . sprintf("\npressure after the reversal to +x motion (the last cycle): %d snapshots", nb) font ",12" noenhanced
set xlabel "position from the indenter's axis ({/:Italic x} - {/:Italic c})/ε"
set ylabel adh ? "pressure {/:Italic p}/σ_{max} (compressive +)" : "pressure {/:Italic p}/{/:Italic E}_0^* (compressive +)"
set rmargin at screen 0.69
set key at screen 0.71, graph 1 left top Left reverse title "after the reversal" width -1
unset colorbox
set xzeroaxis lt -1
# the x range: where any snapshot's pressure is not zero, with a margin
xr = real(system(sprintf("awk -v cx=%d -v cp=%d -v R=%g '!/^#/ && NF && $cp != 0 { a = $cx * R; if (a < 0) a = -a; if (a > m) m = a } END { print (m > 0 ? 1.15 * m : 50) }' '%s'", cxc, cp, R, f)))
set xrange [-xr:xr]
set palette defined (0 "#1f3b99", 1 "#cc3311")
plot for [b = 0:nb - 1] f index b using (column(cxc) * R):cp with lines lw 2 \
    lc palette frac (nb > 1 ? b / (nb - 1.0) : 0) title blk(b)
