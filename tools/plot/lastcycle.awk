# lastcycle.awk -- the last reciprocating cycle of a history.dat: its
# header lines (the '#' lines before the first row, so that the columns can
# still be found by name), the row where the last -x leg starts from (the
# reversal, the last row of the leg before it) and every row after it (the
# -x leg, then the +x leg; the first row when the run begins with that
# leg), so that the rows close the loop.  Prints only
# the header (exit 1) when the history holds no reversal from +x to -x
# (NCYCLES 0: the run-in only).
# Usage: awk -f tools/plot/lastcycle.awk DIR/history.dat
/^# col [0-9]+:/ { h = 1 }
/^#/ {
    if (!n) print
    if (h == 1 && $0 !~ /^# col [0-9]+:/) {  # the names: find dir's column
        k = split($0, w); for (i = 2; i <= k; i++) if (w[i] == "dir") c = i - 1
        h = 2
    }
    next
}
NF { n++; row[n] = $0; dir[n] = $(c ? c : 3) }
END {
    s = 0
    for (i = 2; i <= n; i++) if (dir[i] < 0 && dir[i - 1] > 0) s = i - 1
    # a run whose first rows are the -x leg (steady sliding found at the
    # track's end, one cycle): that leg is the last cycle's
    if (s == 0 && n > 1 && dir[1] < 0) s = 1
    if (s == 0) exit 1
    for (i = s; i <= n; i++) print row[i]
}
