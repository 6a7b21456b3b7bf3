#!/bin/sh
# check_folders.sh BIN -- one run per output folder, and a run owns its
# folder's outputs (doc/interface.md, "Output folder").
# Objective: (1) a run holds its folder's lock (DIR/.lock): a second run
# into a folder in use exits 2 before writing anything, naming the pid of
# the run that holds it, and the first run then finishes as if alone.  The
# first run is held still at the end of its step 60 (RECIP_TEST_RAISE="STOP
# 60", doc/interface.md: it stops itself there, holding the lock, whatever
# the machine's speed) until the check sends it SIGCONT.  The same for a
# --restart into the folder in use and for a task of a sweep whose task
# folder is in use; the other task of that sweep runs meanwhile into its
# own folder, and a --collect of the sweep's folder runs too (the tasks
# share the sweep's folder through their task folders).  A lock left by a
# run killed with SIGKILL (its pid dead) is taken over.
# (2) Before it writes, a run removes what recip's earlier runs left in its
# folder (the outputs their run.info lists; every output name for a
# run.info of an older recip, which lists none) and the temporary files
# .NAME.PID.tmp of runs that are gone, and nothing else: a static run after
# a sliding one with field files leaves only its own files beside the
# user's (a file, a folder, a dot file that looks like a temporary but is
# not one of recip's); a run after one killed with SIGKILL leaves none of
# its temporaries; a --restart removes the temporaries and keeps the
# checkpoint it resumes.  The runs are the short sliding scene of
# tests/lib.sh: 121 steps, a fraction of a second.
. tests/lib.sh
case $bin in /*) ;; */*) bin=$(pwd)/$bin ;; esac
state() { (cd "$1" && find . -mindepth 1 -printf '%P %s\n' | sort && find . -type f -exec cat {} + | cksum); }
# held PID: wait until the process PID is stopped (or gone: 1)
held() {
    while ! grep -q '^State:[[:space:]]*T' "/proc/$1/status" 2>/dev/null; do
        kill -0 "$1" 2>/dev/null || return 1
        sleep 0.05
    done
}
[ -r /proc/self/status ] || skip "no /proc/PID/status to see a process stopped"
{ short_sliding; echo END; } >"$tmp/s.deck"
{ card MATERIAL 1.0 0.49; card INDENTER 100.0; card LOAD 0.012; echo END; } >"$tmp/load.deck"
{ short_sliding; card SWEEP V_HAT LIST 1.0 2.0; echo END; } >"$tmp/sw.deck"

# (1a) a plain run into the folder of a run under way
RECIP_TEST_RAISE="STOP 60" "$bin" -q -o "$tmp/x" "$tmp/s.deck" 2>"$tmp/x1.err" &
p=$!
if held $p; then
    state "$tmp/x" >"$tmp/x.before"
    "$bin" -q -o "$tmp/x" "$tmp/load.deck" 2>"$tmp/x2.err"; rc=$?
    state "$tmp/x" >"$tmp/x.after"
    if [ $rc -eq 2 ] && grep -q "in use by another run of recip (pid $p" "$tmp/x2.err" &&
       cmp -s "$tmp/x.before" "$tmp/x.after"; then
        ok "(1) a second run into a folder in use: exit 2, the folder unchanged: '$(cut -c 1-150 "$tmp/x2.err")'"
    else
        fail "(1) a second run into a folder in use (pid $p): exit $rc: $(cat "$tmp/x2.err")"
        diff "$tmp/x.before" "$tmp/x.after" | head -5
    fi
    "$bin" -q -o "$tmp/x" --restart "$tmp/s.deck" 2>"$tmp/x3.err"; rc=$?
    [ $rc -eq 2 ] && grep -q "pid $p" "$tmp/x3.err" &&
        ok "(1) --restart into the folder in use: exit 2 naming pid $p" ||
        fail "(1) --restart into the folder in use: exit $rc: $(cat "$tmp/x3.err")"
    kill -CONT $p
else fail "(1) the first run did not stop at step 60: $(cat "$tmp/x1.err")"; fi
wait $p; rc=$?
if [ $rc -eq 0 ] && [ "$(key "$tmp/x" steps)" = 121 ] && grep -q '^SLIDING' "$tmp/x/deck.echo" &&
   [ ! -e "$tmp/x/.lock" ]; then
    ok "(1) the first run then finished as if alone (exit 0, its 121 steps, its deck.echo, the lock let go)"
else fail "(1) the first run after the refused ones: exit $rc, steps $(key "$tmp/x" steps): $(cat "$tmp/x1.err")"; fi

# (1b) a sweep: its tasks share the sweep's folder through their own
RECIP_TEST_RAISE="STOP 60" "$bin" -q --task 0 -o "$tmp/w" "$tmp/sw.deck" 2>"$tmp/w0.err" &
p=$!
if held $p; then
    "$bin" -q --task 1 -o "$tmp/w" "$tmp/sw.deck" 2>"$tmp/w1.err"; r1=$?
    "$bin" -q --task 0 -o "$tmp/w" "$tmp/sw.deck" 2>"$tmp/w2.err"; r2=$?
    "$bin" -q --collect -o "$tmp/w" "$tmp/sw.deck" 2>"$tmp/w3.err"; r3=$?
    [ $r1 -eq 0 ] && ok "(1) task 1 runs while task 0 runs (exit 0)" ||
        fail "(1) task 1 beside task 0: exit $r1: $(cat "$tmp/w1.err")"
    [ $r2 -eq 2 ] && grep -q "the folder of task 0 .*in use by another run of recip (pid $p" "$tmp/w2.err" &&
        ok "(1) task 0 again while it runs: exit 2 naming pid $p" ||
        fail "(1) task 0 twice: exit $r2: $(cat "$tmp/w2.err")"
    [ $r3 -eq 3 ] && grep -q 'missing (no summary.dat): 0$' "$tmp/w3.err" &&
        ok "(1) --collect while task 0 runs: it runs, task 0 missing (exit 3)" ||
        fail "(1) --collect while task 0 runs: exit $r3: $(cat "$tmp/w3.err")"
    kill -CONT $p
else fail "(1) task 0 did not stop at step 60: $(cat "$tmp/w0.err")"; fi
wait $p; rc=$?
"$bin" -q --collect -o "$tmp/w" "$tmp/sw.deck" 2>"$tmp/w4.err"; r4=$?
[ $rc -eq 0 ] && [ $r4 -eq 0 ] && ok "(1) task 0 then finished, and the sweep collects whole" ||
    fail "(1) task 0 after: exit $rc, collect $r4: $(cat "$tmp/w4.err")"

# (1c) the lock of a run killed with SIGKILL is taken over
RECIP_TEST_RAISE="KILL 60" "$bin" -q -o "$tmp/k" "$tmp/s.deck" 2>/dev/null; rc=$?
dead=$(cut -d ' ' -f 1 "$tmp/k/.lock" 2>/dev/null)
"$bin" -q -o "$tmp/k" "$tmp/s.deck" 2>"$tmp/k.err"; r2=$?
if [ $rc -eq 137 ] && [ -n "$dead" ] && ! kill -0 "$dead" 2>/dev/null && [ $r2 -eq 0 ] &&
   [ "$(key "$tmp/k" steps)" = 121 ]; then
    ok "(1) a lock left by a killed run (pid $dead, dead) is taken over: exit 0"
else fail "(1) a killed run's lock: killed $rc, lock of '$dead', next run exit $r2: $(cat "$tmp/k.err")"; fi

# (2a) a static run after a sliding run with field files and snapshots
{ short_sliding; card OUTPUT VTK 10 20; card OUTPUT SNAPX 0 5; echo END; } >"$tmp/v.deck"
"$bin" -q -o "$tmp/y" "$tmp/v.deck" 2>/dev/null
mkdir -p "$tmp/y/mine" && echo 1 >"$tmp/y/mine/history.dat" && echo 2 >"$tmp/y/notes.txt" &&
    echo 3 >"$tmp/y/.mine.42.tmp"
before=$(ls "$tmp/y" | tr '\n' ' ')
"$bin" -q -o "$tmp/y" "$tmp/load.deck" 2>"$tmp/y.err"; rc=$?
after=$(ls -A "$tmp/y" | tr '\n' ' ')
if [ $rc -eq 0 ] && [ "$after" = ".mine.42.tmp deck.echo mine notes.txt profile.dat run.info summary.dat " ] &&
   [ "$(cat "$tmp/y/mine/history.dat" "$tmp/y/notes.txt" "$tmp/y/.mine.42.tmp" | tr -d '\n')" = 123 ]; then
    ok "(2) a static run after a sliding one ($before): only its files and the user's are left: $after"
else fail "(2) a static run after a sliding one ($before): exit $rc, left $after: $(cat "$tmp/y.err")"; fi
# (2b) the same after a run of an older recip, whose run.info lists no outputs
"$bin" -q -o "$tmp/u" "$tmp/v.deck" 2>/dev/null
grep -v '^output ' "$tmp/u/run.info" >"$tmp/ri" && mv "$tmp/ri" "$tmp/u/run.info"
"$bin" -q -o "$tmp/u" "$tmp/load.deck" 2>"$tmp/u.err"; rc=$?
after=$(ls -A "$tmp/u" | tr '\n' ' ')
[ $rc -eq 0 ] && [ "$after" = "deck.echo profile.dat run.info summary.dat " ] &&
    ok "(2) after a run.info without output lines (an older recip's): every output name removed" ||
    fail "(2) after a run.info without output lines: exit $rc, left $after"
# (2c) the temporaries of a run killed with SIGKILL
RECIP_TEST_RAISE="KILL 60" "$bin" -q -o "$tmp/z" "$tmp/s.deck" 2>/dev/null
left=$(cd "$tmp/z" && ls -A | grep '\.tmp$' | tr '\n' ' ')
"$bin" -q -o "$tmp/z" "$tmp/s.deck" 2>"$tmp/z.err"; rc=$?
now=$(cd "$tmp/z" && ls -A | grep '\.tmp$' | tr '\n' ' ')
if [ -n "$left" ] && [ $rc -eq 0 ] && [ -z "$now" ] && [ "$(key "$tmp/z" steps)" = 121 ]; then
    ok "(2) the next run removes what a killed run left ($left)"
else fail "(2) after a killed run (left $left): exit $rc, temporaries now '$now': $(cat "$tmp/z.err")"; fi
# (2d) --restart: the temporaries go, the checkpoint it resumes stays
RECIP_TEST_RAISE="TERM 60" "$bin" -q -o "$tmp/r" "$tmp/s.deck" 2>/dev/null; r1=$?
echo x >"$tmp/r/.history.dat.999999999.tmp"
"$bin" -q -o "$tmp/r" --restart "$tmp/s.deck" 2>"$tmp/r.err"; r2=$?
now=$(cd "$tmp/r" && ls -A | grep '\.tmp$' | tr '\n' ' ')
[ $r1 -eq 4 ] && [ $r2 -eq 0 ] && [ -z "$now" ] && [ "$(key "$tmp/r" steps)" = 121 ] &&
    ok "(2) --restart: a dead process's temporary removed, the checkpoint resumed" ||
    fail "(2) --restart: exits $r1 $r2, temporaries '$now': $(cat "$tmp/r.err")"
exit $bad
