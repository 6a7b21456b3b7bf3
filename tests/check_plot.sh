#!/bin/sh
# check_plot.sh BIN -- tools/plot/recip-plot draws what a paper needs.
# Objective: (1) every kind of folder (static, approach, sliding with its
# pressure snapshots, a collected sweep) is drawn as PNG, PDF and SVG
# (gnuplot's pngcairo, pdfcairo and svg terminals: files of their own
# magic, %PDF and <svg); (2) the x axis is logarithmic when the deck
# sweeps LOG (gnuplot's `show logscale`: x) and linear for LIN; (3) the
# y range holds negative values (a tensile pull-off: GPVAL_Y_MAX below 0
# and GPVAL_Y_MIN below the data's smallest); (4) axis labels are the
# tables' meanings and units ("approach speed V_HAT (eps/tau)",
# "most tensile force on retraction pulloff_Fn_hat (F_n/(E0* R))"), and
# deck fields are read by name, from the groups of a deck in physical
# units too (R/EPS 256 and STROKE/EPS 60 of tests/check_units.sh's
# scene); (5) W_hat_err is drawn as error bars (the sweep's and the
# sliding run's scripts plot it with yerrorlines/yerrorbars).  Without
# gnuplot: SKIP.  About 3 s of CPU.
. tests/lib.sh
command -v gnuplot >/dev/null 2>&1 || need "no gnuplot (Debian: gnuplot-nox, which make deps installs)"
export RECIP_GCACHE=off OPENBLAS_NUM_THREADS=1
P=tools/plot
{ card TITLE; card MATERIAL 1.0 0.49; card INDENTER 100; card LOAD 0.012; card MESH 1.0; echo END; } | sed 's/^TITLE *$/TITLE     plot: static/' >"$tmp/st.deck"
{ echo 'TITLE     plot: approach'; card MATERIAL 0.1 0.49; card INDENTER 100.0; card ADHESION 1.0 5.0
  card APPROACH 0.5 -4 1.0 0.1; card MESH 0.5 300 60; echo END; } >"$tmp/ap.deck"
{ echo 'TITLE     plot: sliding'; short_sliding; card OUTPUT SNAPX 0 2 5; echo END; } >"$tmp/sl.deck"
{ echo 'TITLE     plot: a LOG sweep'; card MATERIAL 0.1 0.49; card INDENTER 100.0; card ADHESION 1.0 5.0
  card APPROACH 0.5 -4 '' 0.1; card MESH 0.5 300 60; card SWEEP V_HAT LOG 0.01 100 3; echo END; } >"$tmp/lg.deck"
{ echo 'TITLE     plot: a LIN sweep'; card MATERIAL 1.0 0.49; card INDENTER 100; card LOAD; card MESH 1.0
  card SWEEP FN_HAT LIN 0.004 0.012 3; echo END; } >"$tmp/ln.deck"
# tests/check_units.sh's sliding scene in physical units
{ echo 'TITLE     plot: physical units'; card SOLID 7.5 75 0.25 1; card CYLINDER 64; card WORK 0.125 0.25 1.25
  card FORCE -2.4064; card SLIDING '' '' 1 0.5; card MOTION 0.25 15; card MESH 0.5 300.0 60.0; echo END; } >"$tmp/ph.deck"
for d in st ap sl lg ln ph; do
    one $d
    [ "$(cat "$tmp/$d.rc")" = 0 ] || fail "the $d run: exit $(cat "$tmp/$d.rc"): $(head -2 "$tmp/$d.err")"
done

# (1) every kind, every format
magic() { case $2 in png) head -c 4 "$1" | grep -q PNG ;; pdf) head -c 4 "$1" | grep -q '%PDF' ;; svg) head -c 400 "$1" | grep -q '<svg' ;; esac; }
for fmt in png pdf svg; do
    sh $P/recip-plot --$fmt "$tmp/st" "$tmp/ap" "$tmp/sl" "$tmp/lg" >"$tmp/plot-$fmt.log" 2>&1 || fail "recip-plot --$fmt: $(cat "$tmp/plot-$fmt.log")"
    miss=""
    for f in st/static ap/approach sl/sliding sl/snapshots lg/sweep; do
        [ -s "$tmp/$f.$fmt" ] && magic "$tmp/$f.$fmt" $fmt || miss="$miss $f.$fmt"
    done
    [ -z "$miss" ] && ok "(1) --$fmt: static, approach, sliding, snapshots (OUTPUT SNAPX), sweep drawn" || fail "(1) --$fmt: not drawn:$miss"
done

# (2), (3) what gnuplot made of the axes: GPVAL_* after the script
axes() {   # axes KIND DIR: "LOGAXES ymin ymax datamin" of KIND.gp on DIR
    gnuplot -e "dir='$2'; out='$tmp/axes.png'; A='$P/'" $P/$1.gp -e "show logscale" \
        -e "print sprintf('%g %g %g', GPVAL_Y_MIN, GPVAL_Y_MAX, GPVAL_DATA_Y_MIN)" 2>&1 |
        awk '/logscaling on/ { sub(/.*logscaling on */, ""); gsub(/ /, ""); l = $0 } END { printf "%s %s\n", l, $0 }'
}
set -- $(axes sweep "$tmp/lg"); lgx=$1; lgmin=$2; lgmax=$3; lgdat=$4
set -- $(axes sweep "$tmp/ln"); lnx=$1
[ "$lgx" = x ] && [ "$lnx" = none ] && ok "(2) SWEEP V_HAT LOG: a log x axis; SWEEP FN_HAT LIN: linear" ||
    fail "(2) log axes: LOG sweep '$lgx' (expected x), LIN sweep '$lnx' (expected none)"
awk -v a="$lgmin" -v b="$lgmax" -v d="$lgdat" 'BEGIN { exit !(b < 0 && a < d) }' &&
    ok "(3) the tensile pull-offs are in range: y from $lgmin to $lgmax, the smallest $lgdat" ||
    fail "(3) y range $lgmin .. $lgmax against the data's smallest $lgdat"

# (4) labels and fields by name
l1=$(awk -v name=V_HAT -f $P/label.awk "$tmp/lg/sweep.dat")
l2=$(awk -v name=pulloff_Fn_hat -f $P/label.awk "$tmp/lg/sweep.dat")
[ "$l1" = "approach speed V_HAT (eps/tau)" ] && [ "$l2" = "most tensile force on retraction pulloff_Fn_hat (F_n/(E0* R))" ] &&
    ok "(4) axis labels from the table: '$l1', '$l2'" || fail "(4) labels: '$l1', '$l2'"
r1=$(awk -v card=INDENTER -v name=R/EPS -f $P/deckval.awk "$tmp/ph/deck.echo")
s1=$(awk -v card=SLIDING -v name=STROKE/EPS -f $P/deckval.awk "$tmp/ph/deck.echo")
r2=$(awk -v card=INDENTER -v name=R/EPS -f $P/deckval.awk "$tmp/sl/deck.echo")
[ "$r1" = 256 ] && [ "$s1" = 60 ] && [ "$r2" = 100 ] &&
    ok "(4) deck fields by name: R/EPS $r1, STROKE/EPS $s1 from a deck in physical units' groups, R/EPS $r2 from a card" ||
    fail "(4) deck fields: R/EPS '$r1' STROKE/EPS '$s1' (expected 256, 60), R/EPS '$r2' (expected 100)"
sh $P/recip-plot "$tmp/ph" >/dev/null 2>&1 && [ -s "$tmp/ph/sliding.png" ] && ok "(4) a sliding run in physical units is drawn" ||
    fail "(4) recip-plot on the run in physical units"

# (5) W_hat_err as error bars
grep -q 'W_hat_err' $P/sweep.gp && grep -q 'yerrorlines' $P/sweep.gp && grep -q 'yerrorbars' $P/sliding.gp &&
    ok "(5) W_hat_err drawn as error bars (sweep.gp: yerrorlines; sliding.gp: the last cycle's yerrorbars)" ||
    fail "(5) no error bars in sweep.gp or sliding.gp"
exit $bad
