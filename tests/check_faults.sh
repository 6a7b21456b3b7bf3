#!/bin/sh
# check_faults.sh BIN -- numerical failures seen from outside.
# Objective (doc/interface.md: exit 3 "no convergence, no equilibrium: the
# message says which, and where"; issue 7: "after the last cut, exit 3 with
# the last converged state written as a checkpoint and a message naming the
# step, position and residual"):
#  (1) a static adhesive LOAD beyond pull-off exits 3, the message names
#      the load asked for and the last equilibrium found, no table written;
#  (2) a sliding step that cannot converge (steps DSTEP/EPS 6, SOLVER
#      MAXIT 12, NCUT 0: a step too long for 12 Newton iterations, and no
#      bisection) exits 3, the message names the step, t_hat and c/eps and says the
#      checkpoint holds the last converged state; DIR/checkpoint exists and
#      no table (history, cycles, profile, summary) does; --restart of the
#      same deck reads the checkpoint and fails at the same step again;
#      --restart with the default MAXIT and NCUT finishes; --restart of
#      another deck (another LOAD) is refused, exit 2, the folder left as
#      it was (deck.echo and run.info too);
#  (3) with MAXIT 1 (steps of 0.5) the equilibrium at the start of the
#      track already fails: exit 3, the message names c/eps, no checkpoint
#      (nothing converged yet);
#  (4) an APPROACH that cannot converge (MAXIT 1) exits 3 naming the step
#      and delta/eps, no approach.dat;
#  (5) a sweep with one task beyond pull-off: the sweep exits 3, that task's
#      status is 3, the others' 0, and sweep.dat names the failed task;
#  and no failed run leaves a temporary .NAME.PID.tmp behind.
# Lines "KNOWN ..." report a shortfall against the issue's wording that is
# not a failure of this check.  About 5 s.
. tests/lib.sh
case $bin in /*) ;; */*) bin=$(pwd)/$bin ;; esac
known() { echo "KNOWN $*"; }
deck() {   # deck NAME CARDS...: write $tmp/NAME.deck
    name=$1; shift
    { for c in "$@"; do printf '%s\n' "$c"; done; echo END; } >"$tmp/$name.deck"
}
solver() { printf '%-10s%10s%10s%10s%10s%10s' SOLVER SURFACE '' '' "$1" "$2"; }
run() {    # run NAME [options]: BIN -q -o TMP/NAME TMP/NAME.deck; rc in $rc, stderr in TMP/NAME.err
    name=$1; shift
    "$bin" -q "$@" -o "$tmp/$name" "$tmp/$name.deck" 2>"$tmp/$name.err"; rc=$?
}
tables() {  # tables DIR: the tables found in DIR
    for t in summary.dat profile.dat approach.dat history.dat cycles.dat snapshots.dat sweep.dat; do
        [ -f "$1/$t" ] && printf ' %s' "$t"
    done
}
notmp() {   # notmp DIR WHAT
    left=$(find "$1" -name '.*.tmp' 2>/dev/null | tr '\n' ' ')
    [ -z "$left" ] && ok "$2: no temporary file left" || fail "$2: temporary files left: $left"
}
err1() { head -n 3 "$1" | tr '\n' '|'; }
M='MATERIAL         1.0      0.49'
I='INDENTER       100.0'
G='MESH             0.5     300.0     100.0'

# (1) static LOAD beyond pull-off (mu_T = 1: pull-off near -0.0165 here)
deck pull "$M" "$I" 'ADHESION         1.0' 'LOAD           -0.02' "$G"
run pull
if [ $rc -eq 3 ] && grep -q 'LOAD: no equilibrium at F_n/(E0\* R) = -0.02 ' "$tmp/pull.err" &&
   grep -Eq 'last equilibrium found is F_n/\(E0\* R\) = -0\.01[0-9]* at delta/eps = -?[0-9]' "$tmp/pull.err"; then
    ok "(1) LOAD -0.02 beyond pull-off: exit 3, names the load and the last equilibrium"
else
    fail "(1) LOAD beyond pull-off: exit $rc: $(err1 "$tmp/pull.err")"
fi
[ -z "$(tables "$tmp/pull")" ] && ok "(1) no table written" || fail "(1) tables written:$(tables "$tmp/pull")"
notmp "$tmp/pull" "(1)"

# (2) a sliding step that fails (MAXIT 12, no bisection)
SL1='MATERIAL         0.1      0.49'
SL2='ADHESION         1.0       5.0'
SL3='LOAD         -0.0047'
SL4='SLIDING          1.0      10.0         1       6.0'
SL5='MESH             0.5     300.0      60.0'
deck step "$SL1" "$I" "$SL2" "$SL3" "$SL4" "$SL5" "$(solver 12 0)"
run step
msg=$(cat "$tmp/step.err")
if [ $rc -eq 3 ] && echo "$msg" | grep -Eq 'SLIDING: the step from c/eps = -?[0-9.]+ \(t_hat = [0-9.e+-]+, step [0-9]+\) failed after 0 bisections' &&
   echo "$msg" | grep -q 'the last converged state is in the checkpoint'; then
    ok "(2) MAXIT 12 NCUT 0: exit 3, names the step, t_hat, c/eps and the checkpoint"
else
    fail "(2) MAXIT 12 NCUT 0: exit $rc: $(err1 "$tmp/step.err")"
fi
if echo "$msg" | grep -Eqi 'residual|\|r\||norm'; then
    ok "(2) the message names the residual"
else
    fail "(2) the message does not name the residual (issue 7 asks for it): $msg"
fi
[ -f "$tmp/step/checkpoint" ] && ok "(2) checkpoint written" || fail "(2) no checkpoint in $(ls "$tmp/step" | tr '\n' ' ')"
[ -z "$(tables "$tmp/step")" ] && ok "(2) no complete table" || fail "(2) tables written:$(tables "$tmp/step")"
notmp "$tmp/step" "(2)"
# the checkpoint reads back: the same deck fails again at the same step
cp -r "$tmp/step" "$tmp/step2"
cp "$tmp/step.deck" "$tmp/step2.deck"
run step2 --restart
# (the failed Newton's last iterate, in the message, depends on the
# preconditioner the attempt started from, which is solver state, not part
# of the converged state: compare the message without it)
where() { sed 's/step2\.deck/step.deck/; s/: Newton did not converge in \([0-9]*\) iterations ([^)]*)/: Newton did not converge in \1 iterations/'; }
if [ $rc -eq 3 ] && [ "$(where <"$tmp/step2.err")" = "$(echo "$msg" | where)" ]; then
    ok "(2) --restart from the checkpoint fails again at the same step, same message (but the last iterate)"
else
    fail "(2) --restart from the checkpoint: exit $rc: $(err1 "$tmp/step2.err")"
fi
# the default MAXIT and NCUT: goes on from the checkpoint (MAXIT, NCUT and
# ETA are not part of the checkpoint's deck hash) and finishes
cp -r "$tmp/step" "$tmp/step3"
deck step3 "$SL1" "$I" "$SL2" "$SL3" "$SL4" "$SL5" "$(solver 50 8)"
run step3 --restart
if [ $rc -eq 0 ] && [ -f "$tmp/step3/cycles.dat" ] && [ ! -f "$tmp/step3/checkpoint" ]; then
    ok "(2) --restart with MAXIT 50 NCUT 8 goes on from the checkpoint and finishes"
else
    fail "(2) --restart with MAXIT 50 NCUT 8: exit $rc: $(err1 "$tmp/step3.err")"
fi
# another deck's checkpoint (another load) is refused: exit 2, the folder
# left as it was
cp -r "$tmp/step" "$tmp/step4"
deck step4 "$SL1" "$I" "$SL2" 'LOAD         -0.0040' "$SL4" "$SL5" "$(solver 50 8)"
state() { (cd "$1" && find . -mindepth 1 -printf '%P %s %T@\n' | sort && cat ./* 2>/dev/null | cksum); }
state "$tmp/step4" >"$tmp/before"
run step4 --restart
state "$tmp/step4" >"$tmp/after"
if [ $rc -eq 2 ] && grep -q 'does not belong to this deck' "$tmp/step4.err" &&
     cmp -s "$tmp/before" "$tmp/after"; then
    ok "(2) --restart of another deck (LOAD -0.0040): exit 2, the folder left as it was"
else
    fail "(2) --restart of another deck: exit $rc: $(err1 "$tmp/step4.err")"
    diff "$tmp/before" "$tmp/after" | head -5
fi

# (3) MAXIT 1: no equilibrium at the start of the track
deck start "$SL1" "$I" "$SL2" "$SL3" 'SLIDING          1.0      10.0         1       0.5' "$SL5" "$(solver 1 0)"
run start
if [ $rc -eq 3 ] && grep -Eq 'SLIDING: no equilibrium at the start of the track \(c/eps = -?[0-9.]+\)' "$tmp/start.err"; then
    ok "(3) MAXIT 1: exit 3, no equilibrium at the start of the track, c/eps named"
else
    fail "(3) MAXIT 1: exit $rc: $(err1 "$tmp/start.err")"
fi
[ ! -f "$tmp/start/checkpoint" ] && [ -z "$(tables "$tmp/start")" ] && ok "(3) no checkpoint, no table" \
    || fail "(3) left: $(ls "$tmp/start" | tr '\n' ' ')"
notmp "$tmp/start" "(3)"
if grep -q 'Newton did not converge in 1 iterations' "$tmp/start.err"; then
    ok "(3) the message names the cause (Newton stopped at MAXIT = 1)"
else
    fail "(3) the cause (MAXIT = 1) is not named: $(err1 "$tmp/start.err")"
fi

# (4) APPROACH that cannot converge
deck app "$M" "$I" 'ADHESION         2.0' 'APPROACH         0.5     -10.0       1.0      0.25' "$G" "$(solver 1 0)"
run app
if [ $rc -eq 3 ] && grep -Eq 'APPROACH: step [0-9]+, delta/eps = -?[0-9.]+: ' "$tmp/app.err"; then
    ok "(4) APPROACH with MAXIT 1: exit 3, names the step and delta/eps"
else
    fail "(4) APPROACH with MAXIT 1: exit $rc: $(err1 "$tmp/app.err")"
fi
[ -z "$(tables "$tmp/app")" ] && ok "(4) no table written" || fail "(4) tables written:$(tables "$tmp/app")"
notmp "$tmp/app" "(4)"

# (5) a sweep with one failing task
deck sw "$M" "$I" 'ADHESION         1.0' 'LOAD         -0.0047' "$G" \
    'SWEEP     FN_HAT    LIST         -0.0047     -0.02'
run sw
st0=$(cat "$tmp/sw/task-0000/status" 2>/dev/null); st1=$(cat "$tmp/sw/task-0001/status" 2>/dev/null)
if [ $rc -eq 3 ] && [ "$st0" = 0 ] && [ "$st1" = 3 ] && grep -q '^# failed (status 3, numerical failure): 1$' "$tmp/sw/sweep.dat" &&
   grep -q 'LOAD: no equilibrium at F_n/(E0\* R) = -0.02 ' "$tmp/sw.err"; then
    ok "(5) sweep: exit 3, task 1 status 3 (its message on stderr), task 0 status 0, sweep.dat names task 1"
else
    fail "(5) sweep: exit $rc, statuses '$st0' '$st1': $(err1 "$tmp/sw.err")"
fi
notmp "$tmp/sw" "(5)"
exit $bad
