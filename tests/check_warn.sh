#!/bin/sh
# check_warn.sh BIN -- warnings for decks that run but whose answer will be
# poor.  Objective: each warning fires on a deck made to provoke it, names
# the card and field to change and the value to set, and a sound deck
# (input/default.deck, and an adhesive LOAD at the automatic mesh) stays
# silent.  The decks are small (about 2 s of CPU in all).
#   mesh     ADHESION 1.0 with MESH 5.0 (15x the automatic size eps/3)
#   stroke   STROKE/EPS 1 against a contact about 25 eps long
#   memory   V_hat 10 (relaxation length 100 eps) over a 10 eps stroke:
#            about exp(-0.2) a cycle, 35 cycles to settle to WTOL 1e-3,
#            with CYCLE OFF (the plain map); accelerated (the default,
#            memacc) it does not warn of that: the cycles needed do not grow
#   dstep    DSTEP/EPS 0.5 at V_hat 0.01 (relaxation length 0.1 eps)
#   runin    RUNIN TRAVEL/EPS 20 at V_hat 10 (relaxation length 100 eps)
#   ncycles  the memacc scene with NCYCLES 3: its accelerated cycles stop
#            at NCYCLES with cycle_err_est 0.35 above CYCLE TOL 1e-4 (and
#            W_change 0.19 above WTOL); the warning names both and NCYCLES
#            (NCYCLES 0, the runin deck: not a word of it)
#   slopes   LOAD 1.0 without adhesion: a contact of 226 eps, 2.3 R, past
#            the small slopes (warned over R: half-width R/2, where the
#            parabola's gap is 7% below the circle's)
#   bound    mu_T 3, APPROACH 0.5 -15 1: the retraction ends at DMIN still
#            in contact (26.5 eps): the pull-off is only a bound, and the
#            warning suggests a lower DMIN/EPS
# The sound LOAD (0.012 at mu_T 1: L 48 eps, 0.48 R) does not warn of
# the slopes.
. tests/lib.sh

base() {   # base LOAD: the cards of a small adhesive scene
    card MATERIAL 0.1 0.49; card INDENTER 100.0; card ADHESION 1.0 5.0; card LOAD "$1"
}
{ base 0.012; card MESH 5.0; echo END; } >"$tmp/mesh.deck"
{ base 0.005; card SLIDING 1.0 1.0 1 0.5; card MESH 0.5 300.0 60.0; echo END; } >"$tmp/stroke.deck"
{ base 0.005; card SLIDING 10.0 10.0 1 0.5; card CYCLE OFF; card MESH 1.0 0 0; echo END; } >"$tmp/memory.deck"
{ base 0.005; card SLIDING 10.0 10.0 1 0.5; card MESH 1.0 0 0; echo END; } >"$tmp/memacc.deck"
{ base 0.005; card SLIDING 0.01 40.0 1 0.5; card MESH 0.5 300.0 60.0; echo END; } >"$tmp/dstep.deck"
{ base 0.005; card SLIDING 10.0 20.0 0 0.5; card RUNIN 20.0; card MESH 0.5 300.0 60.0; echo END; } >"$tmp/runin.deck"
{ base 0.005; card SLIDING 10.0 10.0 3 0.5; card MESH 1.0 0 0; echo END; } >"$tmp/ncycles.deck"
{ base 0.012; echo END; } >"$tmp/sound.deck"
{ card MATERIAL 0.1 0.49; card INDENTER 100.0; card LOAD 1.0; card ACCURACY 1E-2 "" "" OFF; echo END; } >"$tmp/slopes.deck"
{ card MATERIAL 0.1 0.49; card INDENTER 100.0; card ADHESION 3.0; card APPROACH 0.5 -15.0 1.0
  card ACCURACY 1E-2 "" "" OFF; echo END; } >"$tmp/bound.deck"

# expect NAME PATTERN WHAT: stderr of the run of NAME matches PATTERN
expect() {
    if grep -q "warning: .*$2" "$tmp/$1.err"; then ok "$1: warns of $3"
    else fail "$1: no warning of $3 (pattern '$2'); stderr was:"; sed 's/^/    /' "$tmp/$1.err"; fi
}
for n in mesh stroke memory memacc dstep runin ncycles sound slopes bound; do one "$n"; done
expect mesh 'MESH H/EPS 5 is .* set MESH H/EPS to at most 0.33' "a coarse adhesive mesh, with the bound"
expect stroke 'SLIDING STROKE/EPS 1 is shorter than half the contact length.*set SLIDING STROKE/EPS to at least' "a stroke shorter than the contact"
expect memory 'STROKE/EPS 10 is shorter than the relaxation length .* = 100 eps.*about 35 cycles.*raise SLIDING NCYCLES' "a stroke shorter than the material's memory, and how many cycles"
expect dstep 'SLIDING DSTEP/EPS 0.5 is longer than the relaxation length .* = 0.1 eps.*at most 0.1' "a step longer than the memory"
expect runin 'steady sliding not reached.*raise RUNIN TRAVEL/EPS' "an unsteady run-in, naming RUNIN TRAVEL"
expect ncycles 'ncycles.deck: the cycles stopped at SLIDING NCYCLES 3 before they settled (cycle_err_est 0.3[0-9]* above CYCLE TOL 0.001, W_change 0.1[0-9]* above WTOL 0.001).*raise NCYCLES' "cycles stopped at NCYCLES unsettled, naming cycle_err_est, CYCLE TOL and NCYCLES"
expect slopes 'the contact is 226.* eps long, 2.3 R: beyond the small slopes.*a smaller load' "a contact past the small slopes"
expect bound 'APPROACH: the retraction ends at DMIN/EPS -15 still in contact (26.* eps long).*only a bound.*set DMIN/EPS lower' "a pull-off that is only a bound, with a lower DMIN"
if grep -q 'stopped at SLIDING NCYCLES' "$tmp/runin.err"; then
    fail "runin (NCYCLES 0, no cycles asked for): warned of cycles stopped at NCYCLES:"; grep 'NCYCLES' "$tmp/runin.err"
else ok "runin (NCYCLES 0: no cycles asked for): no warning of the cycles"; fi
for n in mesh stroke memory dstep runin ncycles sound slopes bound; do
    [ "$(cat "$tmp/$n.rc")" = 0 ] || fail "$n: exit $(cat "$tmp/$n.rc") (a warning must not stop the run)"
done
if grep -q 'shorter than the relaxation length' "$tmp/memacc.err"; then
    fail "memacc: an accelerated cycle map still warns of the memory:"; sed 's/^/    /' "$tmp/memacc.err"
else ok "memacc: accelerated (CYCLE ACCEL ANDERSON, the default), no warning of the memory"; fi
# sound decks: not a word of warning
"$bin" -q -o "$tmp/default" input/default.deck 2>"$tmp/default.err"
for n in sound default; do
    if grep -q warning "$tmp/$n.err"; then fail "$n: a sound deck warned:"; sed 's/^/    /' "$tmp/$n.err"
    else ok "$n: a sound deck runs without a warning"; fi
done
exit $bad
