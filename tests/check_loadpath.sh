#!/bin/sh
# check_loadpath.sh BIN -- a static LOAD lands where the quasi-static path
# does.
# Objective: short-range adhesion (mu_T = 6.08, cutoff 3, elastic,
# nu = 0.49, R = 100 eps, h = eps/8 = zone/2), LOAD at F_hat = 0.012.  The
# force ramp must end on the state the approach branch passes through at
# that force: an APPROACH -2.5 -> 9 eps in steps of 0.5 eps, its contact
# length L interpolated (linearly in F) at F_hat = 0.012 on the loading
# branch.  Asserted: L within 1.5e-3 (relative) of the branch's, delta
# within 5e-3 (the branch's delta is interpolated over 0.5 eps steps).  A
# ramp whose increments moved the contact's edges too far at once would
# leave them pinned short (doc/theory.md sec. 8): L a few 1e-3 below the
# branch, and this check fails.  About 40 s of CPU.
. tests/lib.sh
OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1}; export OPENBLAS_NUM_THREADS
scene() {   # without the error estimate: the check is of the load's path
    card MATERIAL 1.0 0.49; card INDENTER 100; card ADHESION 6.08 3; card MESH 0.125
    card ACCURACY 1E-2 "" "" OFF
}
{ card TITLE "check_loadpath: LOAD"; scene; card LOAD 0.012; echo END; } >"$tmp/l.deck"
{ card TITLE "check_loadpath: the approach branch"; scene; card APPROACH 9.0 -2.5 1.0 0.5; echo END; } >"$tmp/a.deck"
one l; one a
[ "$(cat "$tmp/l.rc")" = 0 ] || { fail "LOAD exits $(cat "$tmp/l.rc"): $(head -c 300 "$tmp/l.err")"; exit 1; }
[ "$(cat "$tmp/a.rc")" = 0 ] || { fail "APPROACH exits $(cat "$tmp/a.rc"): $(head -c 300 "$tmp/a.err")"; exit 1; }
ll=$(key "$tmp/l" L_eps); dl=$(key "$tmp/l" delta_eps)
# the loading branch (phase +1) in contact, the two rows around F = 0.012
set -- $(awk -v f=0.012 '!/^#/ && $2 == 1 && $5 > 0 {
        if ($4 < f) { f0 = $4; l0 = $5; d0 = $3 } else if (!done) { f1 = $4; l1 = $5; d1 = $3; done = 1 } }
    END { if (!done || f0 == "") print "nan nan"; else { w = (f - f0) / (f1 - f0)
          printf "%.9g %.9g\n", l0 + w * (l1 - l0), d0 + w * (d1 - d0) } }' "$tmp/a/approach.dat")
lb=$1; db=$2
r=$(awk -v a="$ll" -v b="$lb" 'BEGIN { print (b == "nan" ? "nan" : a / b - 1) }')
if awk -v r="$r" 'BEGIN { exit !(r != "nan" && r < 1.5e-3 && r > -1.5e-3) }'; then
    ok "LOAD 0.012: L = $ll, the approach branch $lb (relative $r, tolerance 1.5e-3)"
else fail "LOAD 0.012: L = $ll, the approach branch $lb (relative $r, tolerance 1.5e-3)"; fi
r=$(awk -v a="$dl" -v b="$db" 'BEGIN { print (b == "nan" ? "nan" : a / b - 1) }')
if awk -v r="$r" 'BEGIN { exit !(r != "nan" && r < 5e-3 && r > -5e-3) }'; then
    ok "LOAD 0.012: delta = $dl, the approach branch $db (relative $r, tolerance 5e-3)"
else fail "LOAD 0.012: delta = $dl, the approach branch $db (relative $r, tolerance 5e-3)"; fi
exit $bad
