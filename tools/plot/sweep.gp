# sweep.gp -- a collected sweep (DIR/sweep.dat): W_hat against the swept
# speed (DIR/sweep-W_vs_V.dat) or Tabor parameter (sweep-W_vs_MU.dat), one
# curve per combination of the other swept values; for other sweeps the
# first of W_hat, pulloff_Fn_hat, L_eps that has values, against the last
# swept name (the one that varies fastest), one curve per run of its values.
# Tasks that did not finish are nan: gaps in the curves.
load A . "common.gp"
s = dir . "/sweep.dat"
exists_file(f) = system(sprintf("[ -s '%s' ] && echo 1 || echo 0", f)) eq "1"
fv = dir . "/sweep-W_vs_V.dat"
fm = dir . "/sweep-W_vs_MU.dat"
fin = system(sprintf("sed -n 's/^# \\([0-9]* of [0-9]* tasks finished\\).*/\\1/p' '%s' | tail -n 1", s))
set key outside right top vertical
if (exists_file(fv) || exists_file(fm)) {
    f = exists_file(fv) ? fv : fm
    nb = int(system(sprintf("grep -c '^# block' '%s'", f)))
    blk(b) = system(sprintf("sed -n 's/^# block %d: //p' '%s'", b, f))
    set title title . "   (" . fin . ")" font ",12" noenhanced
    set logscale x
    set format x "10^{%T}"
    set autoscale xfix
    set offsets graph 0.05, graph 0.05, graph 0.05, 0
    set yrange [0:*]
    set xlabel exists_file(fv) ? "{/:Italic V} τ/ε" : "Tabor parameter μ_T"
    set ylabel "{/:Italic W}/({/:Italic E}_0^* {/:Italic R l}_0)"
    plot for [b = 0:nb - 1] f index b using 1:2 with linespoints lw 2 pt 7 title blk(b) noenhanced, \
         for [b = 0:nb - 1] f index b using 1:3 with points pt 6 ps 1.8 lc b + 1 title (b == 0 ? "W_{hat,bulk}" : "")
} else {
    # the swept names: the columns between task and Fn_hat
    hdr = system(sprintf("grep '^# task ' '%s' | tail -n 1 | cut -c 3-", s))
    col(name) = int(system(sprintf("echo '%s' | awk '{ for (i = 1; i <= NF; i++) if ($i == \"%s\") { print i; exit } print 0 }'", hdr, name)))
    nsw = col("Fn_hat") - 2
    xc = nsw + 1
    xn = word(hdr, xc)
    has(name) = int(system(sprintf("awk -v c=%d '!/^#/ && NF && $c != \"nan\" { n++ } END { print n + 0 }' '%s'", col(name), s))) > 0
    yn = has("W_hat") ? "W_hat" : (has("pulloff_Fn_hat") ? "pulloff_Fn_hat" : "L_eps")
    yc = col(yn)
    # the values of the last swept name repeat every nx rows
    nx = int(system(sprintf("awk -v c=%d '!/^#/ && NF && !s[$c]++ { n++ } END { print n + 0 }' '%s'", xc, s)))
    nr = int(system(sprintf("awk '!/^#/ && NF { n++ } END { print n + 0 }' '%s'", s)))
    ng = nr / nx
    # the other swept values of group g, as a curve title
    gt(g) = system(sprintf("awk -v r=%d -v n=%d 'BEGIN { split(\"%s\", h) } !/^#/ && NF && ++k == r { for (i = 2; i < 2 + n; i++) printf \"%%s%%s = %%g\", (i > 2 ? \", \" : \"\"), h[i], $i }' '%s'", g * nx + 1, nsw - 1, hdr, s))
    set title title . "   (" . fin . ")" font ",12" noenhanced
    set xlabel xn noenhanced
    set ylabel yn noenhanced
    plot for [g = 0:ng - 1] s every ::(g * nx)::(g * nx + nx - 1) using xc:yc with linespoints lw 2 pt 7 \
        title (nsw > 1 ? gt(g) : yn) noenhanced
}
