# sweep.gp -- a collected sweep (DIR/sweep.dat): W_hat against the swept
# speed (DIR/sweep-W_vs_V.dat) or Tabor parameter (sweep-W_vs_MU.dat), one
# curve per combination of the other swept values, W_hat_err as error bars
# and W_hat_bulk as open circles; for other sweeps the first of W_hat,
# pulloff_Fn_hat, L_eps that has values, against the last swept name (the
# one that varies fastest), one curve per run of its values (error bars
# when sweep.dat has a W_hat_err column).  Columns are found by name, axis
# labels are the tables' own (meaning, name, unit), the x axis is
# logarithmic when the deck sweeps that name LOG (or lists positive values
# over 30x or more), the range is the data's whatever its sign, and the key
# stands right of the panel.  Tasks that did not finish are nan: gaps.
load A . "common.gp"
s = dir . "/sweep.dat"
exists_file(f) = system(sprintf("[ -s '%s' ] && echo 1 || echo 0", f)) eq "1"
fv = dir . "/sweep-W_vs_V.dat"
fm = dir . "/sweep-W_vs_MU.dat"
fin = system(sprintf("sed -n 's/^# \\([0-9]* of [0-9]* tasks finished\\).*/\\1/p' '%s' | tail -n 1", s))
# how the deck sweeps name (LOG, LIN, LIST; "" when it does not)
smode(n) = system(sprintf("awk -v n='%s' '$1 == \"SWEEP\" && $2 == n { print $3; exit }' '%s/deck.echo' 2>/dev/null", n, dir))
# the smallest and largest value of column c of f (nan lines skipped)
cmin(f, c) = real(system(sprintf("awk -v c=%d '!/^#/ && NF && $c != \"nan\" { if (!n++ || $c < m) m = $c } END { print (n ? m : 0) }' '%s'", c, f)))
cmax(f, c) = real(system(sprintf("awk -v c=%d '!/^#/ && NF && $c != \"nan\" { if (!n++ || $c > m) m = $c } END { print (n ? m : 0) }' '%s'", c, f)))
islog(f, c, n) = smode(n) eq "LOG" || (smode(n) eq "LIST" && cmin(f, c) > 0 && cmax(f, c) >= 30 * cmin(f, c))
set title title . "   (" . fin . ")" font ",12" noenhanced
set key below center horizontal Left reverse maxcols 3 noenhanced   # key titles are names
set autoscale xfix
set offsets graph 0.04, graph 0.04, graph 0.05, graph 0.05
set xzeroaxis lt -1
# (a macro is expanded as its block is read: set before the blocks)
f = exists_file(fv) ? fv : fm
werrkey = ""
if (exists_file(f) && system(sprintf("sed -n 's/^# block 0: //p' '%s'", f)) ne "") \
    werrkey = ", keyentry with linespoints lw 2 pt 7 lc rgb '#555555' title 'lines: W_hat, bars: +- W_hat_err'"
if (exists_file(fv) || exists_file(fm)) {
    xn = exists_file(fv) ? "V_HAT" : "MU_T"
    cw = colno(f, "W_hat"); cb = colno(f, "W_hat_bulk"); ce = colno(f, "W_hat_err")
    nb = int(system(sprintf("grep -c '^# block' '%s'", f)))
    blk(b) = system(sprintf("sed -n 's/^# block %d: //p' '%s'", b, f))
    if (islog(f, 1, xn)) { set logscale x; set format x "10^{%T}" }
    set xlabel label(f, xn) noenhanced
    set ylabel label(f, "W_hat") noenhanced
    # W_hat with its error bars, one curve per block; W_hat_bulk as open
    # circles of the same colour, one key entry for all (and one for the
    # error bars when the blocks' entries name the other swept values)
    if (ce > 0) {
        plot for [b = 0:nb - 1] f index b using 1:cw:ce with yerrorlines lw 2 pt 7 lc b + 1 \
                 title (blk(b) eq "" ? "W_hat +- W_hat_err" : blk(b)) noenhanced, \
             for [b = 0:nb - 1] f index b using 1:cb with points pt 6 ps 1.8 lc b + 1 notitle, \
             keyentry with points pt 6 ps 1.8 lc rgb "#555555" title "W_hat_bulk (bulk dissipation)" noenhanced @werrkey
    } else {
        plot for [b = 0:nb - 1] f index b using 1:cw with linespoints lw 2 pt 7 lc b + 1 \
                 title (blk(b) eq "" ? "W_hat" : blk(b)) noenhanced, \
             for [b = 0:nb - 1] f index b using 1:cb with points pt 6 ps 1.8 lc b + 1 notitle, \
             keyentry with points pt 6 ps 1.8 lc rgb "#555555" title "W_hat_bulk (bulk dissipation)" noenhanced
    }
} else {
    # the swept names: the columns between task and Fn_hat
    hdr = system(sprintf("awk '/^# col [0-9]+:/ { h = 1; next } h == 1 { print substr($0, 3); exit }' '%s'", s))
    nsw = colno(s, "Fn_hat") - 2
    xc = nsw + 1
    xn = word(hdr, xc)
    has(name) = colno(s, name) > 0 && int(system(sprintf("awk -v c=%d '!/^#/ && NF && $c != \"nan\" { n++ } END { print n + 0 }' '%s'", colno(s, name), s))) > 0
    yn = has("W_hat") ? "W_hat" : (has("pulloff_Fn_hat") ? "pulloff_Fn_hat" : "L_eps")
    yc = colno(s, yn)
    ec = yn eq "W_hat" ? colno(s, "W_hat_err") : 0
    # the values of the last swept name repeat every nx rows
    nx = int(system(sprintf("awk -v c=%d '!/^#/ && NF && !s[$c]++ { n++ } END { print n + 0 }' '%s'", xc, s)))
    nr = int(system(sprintf("awk '!/^#/ && NF { n++ } END { print n + 0 }' '%s'", s)))
    ng = nr / nx
    # the other swept values of group g, as a curve title
    gt(g) = system(sprintf("awk -v r=%d -v n=%d 'BEGIN { split(\"%s\", h) } !/^#/ && NF && ++k == r { for (i = 2; i < 2 + n; i++) printf \"%%s%%s = %%g\", (i > 2 ? \", \" : \"\"), h[i], $i }' '%s'", g * nx + 1, nsw - 1, hdr, s))
    if (islog(s, xc, xn)) { set logscale x; set format x "10^{%T}" }
    set xlabel label(s, xn) noenhanced
    set ylabel label(s, yn) noenhanced
    if (ec > 0) {
        plot for [g = 0:ng - 1] s every ::(g * nx)::(g * nx + nx - 1) using xc:yc:ec with yerrorlines lw 2 pt 7 \
            title (nsw > 1 ? gt(g) : yn . " +- W_hat_err") noenhanced
    } else {
        plot for [g = 0:ng - 1] s every ::(g * nx)::(g * nx + nx - 1) using xc:yc with linespoints lw 2 pt 7 \
            title (nsw > 1 ? gt(g) : yn) noenhanced
    }
}
