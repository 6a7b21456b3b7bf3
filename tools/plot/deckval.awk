# deckval.awk -- a field of a deck.echo by its card and name, whether the
# card is there or is made from cards in physical units (doc/deck.md, the
# echo: then the groups are the "$   CARD  NAME value, ..." comments before
# END).  Prints the value, or nothing.
# Usage: awk -v card=INDENTER -v name=R/EPS -f tools/plot/deckval.awk DIR/deck.echo
/^END/ { ended = 1 }
# a card as read: its fields right-justified in 10 columns from column
# 11, named in order by the comment line above it
!ended && $1 == card && prev ~ /^\$/ {
    k = split(substr(prev, 2), w)
    for (i = 1; i <= k; i++)
        if (w[i] == name) {
            v = substr($0, 1 + 10 * i, 10); gsub(/ /, "", v)
            if (v != "") { print v; found = 1; exit }
        }
}
# the groups of a deck in physical units
!ended && $1 == "$" && $2 == card {
    s = $0; sub(/^\$ +[A-Z]+ +/, "", s)
    n = split(s, part, ", ")
    for (i = 1; i <= n; i++) {
        split(part[i], nv, " ")
        if (nv[1] == name && nv[2] ~ /^[-+.0-9]/) { print nv[2]; found = 1; exit }
    }
}
{ prev = $0 }
