# reversal.awk -- what happens after the last reversal (-x to +x) of a
# history.dat, the travel in eps from the reversal (R/eps given as r):
#   lag    travel over which F_t/F_n (col 8) keeps the sign it had before the
#          reversal (0: it changes sign at the first step)
#   Lmax   the largest L/L0 - 1 on the +x leg, and the travel where it is
#   Lmin   the smallest L/L0 - 1, and the travel where it is
#   ftpk   the largest |F_t/F_n| on the leg over its value at the leg's end
# Usage: awk -v r=100 -f tools/figures/reversal.awk DIR/history.dat
!/^#/ && NF { n++; c[n] = $2; dir[n] = $3; f[n] = $8; l[n] = $10 }
END {
    s = 0
    for (i = 2; i <= n; i++) if (dir[i] > 0 && dir[i - 1] < 0) s = i - 1
    if (s == 0) { print "nan nan nan nan nan nan nan"; exit }
    sg = (f[s] > 0) ? 1 : -1
    lag = -1; mx = -1e30; mn = 1e30; pk = 0
    for (i = s + 1; i <= n; i++) {
        d = (c[i] - c[s]) * r
        if (lag < 0 && f[i] * sg <= 0) lag = (i == s + 1) ? 0 : (c[i - 1] - c[s]) * r
        if (l[i] - 1 > mx) { mx = l[i] - 1; dmx = d }
        if (l[i] - 1 < mn) { mn = l[i] - 1; dmn = d }
        a = f[i] < 0 ? -f[i] : f[i]; if (a > pk) pk = a
    }
    fe = f[n] < 0 ? -f[n] : f[n]
    printf "%g %g %g %g %g %g %g\n", lag, mx, dmx, mn, dmn, pk / fe, f[n]
}
