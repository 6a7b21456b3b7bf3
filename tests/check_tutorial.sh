#!/bin/sh
# check_tutorial.sh BIN -- doc/tutorial.md cannot go stale: every deck it
# shows is run, every number it quotes is compared with what the run
# wrote, and every run folder is drawn with `make plot`.
#
# The markers (HTML comments, invisible when the markdown is rendered):
#
#   <!-- deck: NAME.deck -->
#       the next fenced block (``` lines) is the deck NAME.deck, written out
#       whole.  It is run as the tutorial says: a deck with a SWEEP card
#       through tools/sweep.mk with -j 2 (what `make sweep DECK=... -j 2`
#       runs once bin/recip is built), any other with `BIN -q`, each into
#       its own folder NAME/.
#
#   <!-- check: RUN SOURCE VALUE RTOL -->
#       VALUE, as quoted in the text, against what RUN (a deck's NAME)
#       gave: |measured - VALUE| <= RTOL |VALUE| (<= RTOL when VALUE is
#       0).  VALUE must also appear, as a whole number, in the text of the
#       same line before the marker (after the marker before it, if any):
#       the number shown and the number checked are one.  SOURCE is
#         KEY              the key in RUN/summary.dat
#         FILE:COL:ROW     column COL (its name in the table's header line)
#                          of RUN/FILE, at data row ROW (1-based; $: the
#                          last), or ROW NAME=V: the first row whose
#                          column NAME is V (sweep.dat:W_hat:task=4)
#         rows:FILE        the number of data rows of RUN/FILE
#         colno:FILE:NAME  the column number of NAME in RUN/FILE's header
#         min:FILE:NAME    the smallest value of column NAME of RUN/FILE
#         loop             W_hat from the hysteresis loop: -(closed integral
#                          of Ftp_hat d r_hat) R/l0 over the last cycle of
#                          RUN/history.dat (tools/plot/lastcycle.awk; R and
#                          l0 from RUN/deck.echo), by the trapezoid rule
#         list             what `BIN --list RUN.deck` prints
#         =EXPR            an awk expression without blanks (RUN is -),
#                          for numbers the text derives (pi: atan2(0,-1))
#       RTOL is the rounding of the quoted digits: about 0.6 of a unit in
#       the last digit shown, over the value (so that a quoted digit that
#       changes fails); 1e-6 for values that are exact (counts, flags,
#       deltas on the step grid such as jump_in_delta -2.3); 0 for column
#       numbers.  The script prints each error and its share of RTOL.
#
# The tutorial's figures: `make plot DIR=NAME/` must write a non-empty PNG
# for every run folder (skipped, exit 77 at the end, without gnuplot), and
# doc/fig/tutorial-NAME.png must exist and be shown in the text.
# The SLURM step: tools/recip.sbatch --submit (what `make slurm` runs)
# under a stand-in sbatch that runs each job at once must print the line
# the tutorial shows, and give the same sweep.dat rows as make -j.
# Environment: RECIP_TUTORIAL=FILE checks FILE instead of doc/tutorial.md.
# About 10 s of CPU (the sweep's six tasks twice: make -j and SLURM).
. tests/lib.sh
export RECIP_GCACHE="$tmp/gcache"    # leave the user's cache alone
OPENBLAS_NUM_THREADS=1; export OPENBLAS_NUM_THREADS
md=${RECIP_TUTORIAL:-doc/tutorial.md}
[ -f "$md" ] || { echo "FAIL no $md"; exit 1; }
[ -x "$bin" ] || { echo "FAIL no binary $bin"; exit 1; }
top=$(pwd)
mkdir -p "$tmp/decks" "$tmp/run"

# 1. the decks
awk -v d="$tmp/decks" '
    /<!-- deck: [^ ]+ -->/ {
        if (want != "") { print "deck marker " want " (line " wl ") not followed by a fenced block" >"/dev/stderr"; bad = 1 }
        want = $0; sub(/.*<!-- deck: /, "", want); sub(/ -->.*/, "", want); wl = NR; next }
    want != "" && !inb && /^```/ { inb = 1; f = d "/" want; printf "" >f; next }
    inb && /^```/ { inb = 0; close(f); print want; want = ""; next }
    inb { print >f; next }
    want != "" && NF { print "deck marker " want " (line " wl ") not followed by a fenced block" >"/dev/stderr"; bad = 1; want = "" }
    END { exit bad }' "$md" >"$tmp/decks.txt" 2>"$tmp/decks.err" || { fail "$(cat "$tmp/decks.err")"; }
ndecks=$(wc -l <"$tmp/decks.txt")
[ "$ndecks" -ge 4 ] && ok "$md shows $ndecks decks: $(tr '\n' ' ' <"$tmp/decks.txt")" \
    || fail "$md shows $ndecks marked decks (expected the 4 steps: static, approach, sliding, sweep)"
sweeps=""
while read -r d; do
    name=${d%.deck}
    if grep -qi '^SWEEP' "$tmp/decks/$d"; then
        sweeps="$sweeps $name"
        make -s --no-print-directory -j 2 -f tools/sweep.mk RECIP="$bin" DECK="$tmp/decks/$d" \
            OUT="$tmp/run/$name" >"$tmp/$name.log" 2>&1 </dev/null; rc=$?
        how="make -j 2 -f tools/sweep.mk"
    else
        "$bin" -q -o "$tmp/run/$name" "$tmp/decks/$d" >"$tmp/$name.log" 2>&1 </dev/null; rc=$?
        how="$bin -q"
    fi
    if [ $rc -eq 0 ]; then ok "$d runs ($how): exit 0"
    else fail "$d ($how): exit $rc"; tail -n 5 "$tmp/$name.log" | sed 's/^/    /'; fi
done <"$tmp/decks.txt"

# 2. the quoted numbers: "line<TAB>text before<TAB>RUN SOURCE VALUE RTOL"
awk '{
    line = $0; pre = ""
    while ((i = index(line, "<!-- check: ")) > 0) {
        pre = pre substr(line, 1, i - 1); rest = substr(line, i + 12)
        j = index(rest, " -->"); if (j == 0) { print NR "\t" pre "\tBROKEN"; break }
        print NR "\t" pre "\t" substr(rest, 1, j - 1)
        pre = ""; line = substr(rest, j + 4)
    }
}' "$md" >"$tmp/checks.txt"
nchecks=$(wc -l <"$tmp/checks.txt")
[ "$nchecks" -ge 10 ] && ok "$md quotes $nchecks checked numbers" || fail "$md has $nchecks check markers (expected 10 or more)"

# the value of SOURCE for RUN, or nothing
measure() {
    run=$1; src=$2; dir=$tmp/run/$run
    case $src in
        =*) awk "BEGIN { printf \"%.12g\n\", ${src#=} }" ;;
        list) "$bin" --list "$tmp/decks/$run.deck" 2>/dev/null ;;
        loop)
            R=$(awk '$1 == "INDENTER" { print substr($0, 11, 10) + 0 }' "$dir/deck.echo")
            l0=$(awk '$1 == "SLIDING" { print substr($0, 21, 10) + 0 }' "$dir/deck.echo")
            awk -f tools/plot/lastcycle.awk "$dir/history.dat" | awk -v R="$R" -v l0="$l0" '
                /^#/ { next }
                { if (n++) a += (f + $7) / 2 * ($2 - c); c = $2; f = $7 }
                END { if (n > 1 && l0 > 0) printf "%.12g\n", -a * R / l0 }' ;;
        colno:*:*)
            file=${src#colno:}; col=${file#*:}; file=${file%%:*}
            [ -f "$dir/$file" ] && awk -v col="$col" '/^#/ && NF > 2 { h = $0 } !/^#/ && NF { exit }
                END { n = split(h, w); for (i = 2; i <= n; i++) if (w[i] == col) { print i - 1; exit } }' "$dir/$file" ;;
        min:*:*)
            file=${src#min:}; col=${file#*:}; file=${file%%:*}
            [ -f "$dir/$file" ] && awk -v col="$col" '/^#/ && NF > 2 { if (!c) n = split($0, w); next }
                !NF { next }
                !c { for (i = 2; i <= n; i++) if (w[i] == col) c = i - 1; if (!c) exit 1 }
                !k++ || $c + 0 < m { m = $c + 0 }
                END { if (k) printf "%.12g\n", m }' "$dir/$file" ;;
        rows:*) [ -f "$dir/${src#rows:}" ] && awk '!/^#/ && NF { n++ } END { print n + 0 }' "$dir/${src#rows:}" ;;
        *:*:*)
            file=${src%%:*}; rest=${src#*:}; col=${rest%%:*}; row=${rest#*:}
            [ -f "$dir/$file" ] && awk -v col="$col" -v row="$row" '
                /^#/ { if (NF > 2) { for (i = 2; i <= NF; i++) name[i - 1] = $i; nn = NF - 1 } next }
                !NF { next }
                !c { for (i = 1; i <= nn; i++) { if (name[i] == col) c = i; if (row ~ /=/ && name[i] == substr(row, 1, index(row, "=") - 1)) k = i }
                     if (!c) exit 1 }
                { n++; last = $c }
                row ~ /=/ { if (k && $k + 0 == substr(row, index(row, "=") + 1) + 0) { print $c; done = 1; exit } next }
                row != "$" && n == row + 0 { print $c; done = 1; exit }
                END { if (!done && row == "$" && n) print last }' "$dir/$file" ;;
        *) [ -f "$dir/summary.dat" ] && awk -v k="$src" '$1 == k { v = $2 } END { if (v != "") print v }' "$dir/summary.dat" ;;
    esac
}
tab=$(printf '\t')
set -f    # a check expression may hold * (no file name expansion)
while IFS="$tab" read -r ln pre spec; do
    set -- $spec
    if [ $# -ne 4 ]; then fail "line $ln: a check marker needs RUN SOURCE VALUE RTOL: '$spec'"; continue; fi
    run=$1; src=$2; val=$3; rtol=$4
    # the number checked is the number shown
    if ! printf '%s\n' "$pre" | awk -v v="$val" '{
            s = $0
            while ((i = index(s, v)) > 0) {
                b = i > 1 ? substr(s, i - 1, 1) : " "; a = substr(s, i + length(v), 1)
                if (b !~ /[0-9.]/ && !(b == "-" && v !~ /^-/) && a !~ /[0-9]/ && !(a == "." && substr(s, i + length(v) + 1, 1) ~ /[0-9]/)) exit 0
                s = substr(s, i + 1)
            }
            exit 1 }'; then
        fail "line $ln: the text before the marker does not show $val: '$(printf '%s' "$pre" | tail -c 120)'"
        continue
    fi
    m=$(measure "$run" "$src" </dev/null | head -n 1)
    if [ -z "$m" ]; then fail "line $ln: $run $src: no value (no run folder, file, key or column)"; continue; fi
    res=$(awk -v m="$m" -v v="$val" -v t="$rtol" 'BEGIN {
        e = m - v; if (e < 0) e = -e; av = v < 0 ? -v : v
        r = av > 0 ? e / av : e
        q = t > 0 ? r / t : 0
        printf "%s %.2g %.2f\n", (r <= t && m == m + 0 ? "ok" : "bad"), r, q }')
    set -- $res
    if [ "$1" = ok ]; then ok "line $ln: $run $src = $m, quoted $val (rel. err $2, tol $rtol, $3 of it)"
    else fail "line $ln: $run $src = $m, quoted $val (rel. err $2 > tol $rtol)"; fi
done <"$tmp/checks.txt"
set +f

# 3. the SLURM step under a stand-in sbatch (runs each job at once, in the
# foreground, the array's tasks one after the other; prints a job id)
fake_sbatch "$tmp/fakebin" 4100
for name in $sweeps; do
    out=$(PATH="$tmp/fakebin:$PATH" RECIP="$bin" sh tools/recip.sbatch --submit "$tmp/decks/$name.deck" "$tmp/run/$name-slurm" 2>&1); rc=$?
    n=$("$bin" --list "$tmp/decks/$name.deck")
    if [ $rc -eq 0 ] && printf '%s\n' "$out" | grep -Eq "^recip\.sbatch: $n task\(s\) of /.*/$name\.deck: array job [0-9]+, collect job [0-9]+ \(afterany:[0-9]+\); results in /.*/$name-slurm/sweep\.dat$"; then
        ok "SLURM ($name): tools/recip.sbatch --submit prints the line the tutorial shows: $out"
    else fail "SLURM ($name): exit $rc, printed: $out"; fi
    a=$(awk '!/^#/ && NF' "$tmp/run/$name/sweep.dat" 2>/dev/null | cksum)
    b=$(awk '!/^#/ && NF' "$tmp/run/$name-slurm/sweep.dat" 2>/dev/null | cksum)
    rows=$(awk '!/^#/ && NF' "$tmp/run/$name-slurm/sweep.dat" 2>/dev/null | wc -l)
    [ "$a" = "$b" ] && [ "$rows" -eq "$n" ] && ok "SLURM ($name): sweep.dat's $rows rows are those of make -j" \
        || fail "SLURM ($name): sweep.dat differs from make -j's ($rows rows)"
done

# 4. the figures
noplot=""
if command -v gnuplot >/dev/null 2>&1; then
    while read -r d; do
        name=${d%.deck}; dir=$tmp/run/$name
        rm -f "$dir"/*.png
        if make -s --no-print-directory plot DIR="$dir" >"$tmp/$name.plot" 2>&1 </dev/null; then
            pngs=$(cd "$dir" && ls ./*.png 2>/dev/null | sed 's|^\./||' | tr '\n' ' ')
            big=1; for p in $pngs; do [ -s "$dir/$p" ] || big=0; done
            [ -n "$pngs" ] && [ $big = 1 ] && ok "make plot DIR=$name/: $pngs($(cat "$dir"/*.png | wc -c) bytes)" \
                || fail "make plot DIR=$name/ wrote no PNG or an empty one: $(cat "$tmp/$name.plot")"
        else fail "make plot DIR=$name/ failed: $(cat "$tmp/$name.plot")"; fi
    done <"$tmp/decks.txt"
else
    noplot="no gnuplot (Debian: gnuplot-nox; make deps installs it)"
fi
while read -r d; do
    name=${d%.deck}; f=doc/fig/tutorial-$name.png
    if [ -s "$top/$f" ] && grep -Fq "](fig/tutorial-$name.png)" "$md"; then ok "$f is there and shown in the text"
    else fail "$f missing, empty or not shown in $md as ](fig/tutorial-$name.png)"; fi
done <"$tmp/decks.txt"
if [ -n "$noplot" ] && [ $bad = 0 ]; then
    [ "${CI:-}" = true ] && { echo "FAIL CI=true and $noplot"; exit 1; }
    skip "the plots: $noplot (every other part passed)"
fi
exit $bad
