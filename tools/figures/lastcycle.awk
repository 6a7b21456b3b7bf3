# lastcycle.awk -- the last complete reciprocating cycle of a history.dat:
# the row where the last -x leg starts (its reversal point, the last row of
# the previous leg, or the first row when the run begins with that leg)
# and every row after it (the -x leg, then the +x leg).
# Column 2 (c/R) is shifted to the middle of the stroke, so that every run's
# cycle spans -l0/2R .. l0/2R whatever the length of its run-in.
# With -v legs=1 the two legs are two gnuplot blocks (index 0: -x, index 1:
# +x), each starting at its reversal point.
# Nothing is printed unless DIR/status holds 0: a failed or unfinished task
# may hold the history.dat of an earlier, interrupted run.
# Usage: awk [-v legs=1] -f tools/figures/lastcycle.awk DIR/history.dat
!/^#/ && NF { n++; row[n] = $0; c[n] = $2; dir[n] = $3 }
END {
    st = FILENAME; sub(/[^\/]*$/, "", st)
    if ((getline ok < (st "status")) <= 0 || ok != "0") exit 1
    s = 0
    for (i = 2; i <= n; i++) if (dir[i] < 0 && dir[i - 1] > 0) s = i - 1
    # a run whose first rows are the -x leg (steady sliding found at the
    # track's end, one cycle): that leg is the last cycle's
    if (s == 0 && n > 1 && dir[1] < 0) s = 1
    if (s == 0) exit 1
    lo = hi = c[s]
    for (i = s; i <= n; i++) { if (c[i] < lo) lo = c[i]; if (c[i] > hi) hi = c[i] }
    mid = (lo + hi) / 2
    for (i = s; i <= n; i++) {
        if (legs && i > s + 1 && dir[i] > 0 && dir[i - 1] < 0) { printf "\n\n"; out(i - 1) }
        out(i)
    }
}
function out(j) { $0 = row[j]; $2 = sprintf("%16.9e", c[j] - mid); print }
