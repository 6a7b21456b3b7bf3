# label.awk -- an axis label for the column name of a recip table, from
# its header line "# col K: NAME meaning, unit": "meaning NAME (unit)",
# without the run kinds a summary key's meaning starts with ("SLIDING: ")
# or a swept value's "(swept)".  Prints NAME alone when the table does not
# describe it.
# Usage: awk -v name=W_hat -f tools/plot/label.awk DIR/sweep.dat
/^# col [0-9]+: / {
    s = $0; sub(/^# col [0-9]+: /, "", s)
    split(s, w, " ")
    if (w[1] != name) next
    s = substr(s, length(name) + 2)
    sub(/ \(swept\)$/, "", s)
    # "SLIDING: ...", "SLIDING, CYCLE CHECK STEP or BOTH: ...", "physical units, SLIDING: ..."
    if (match(s, /^[A-Za-z ,]*[A-Z][A-Z]+[A-Za-z ,]*: /)) s = substr(s, RLENGTH + 1)
    unit = ""
    if ((i = match(s, /, [^,]*$/)) > 0) { unit = substr(s, i + 2); s = substr(s, 1, i - 1) }
    if (unit == "-" || unit == "") print s " " name
    else print s " " name " (" unit ")"
    found = 1; exit
}
END { if (!found) print name }
