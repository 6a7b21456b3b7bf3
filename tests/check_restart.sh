#!/bin/sh
# check_restart.sh BIN -- checkpoint, restart and atomic tables.
# Objective: (1) SIGTERM or SIGINT midway through a sliding run writes a
# checkpoint and exits 4; --restart then finishes the run, and its tables
# equal those of an uninterrupted run bit for bit (the solver state that
# steers the iterates is in the checkpoint; only the per-process counters
# of summary.dat differ).  (2) SIGKILL midway leaves no table that looks
# complete: every table is written to a temporary file and renamed whole.
. tests/lib.sh
# the default deck on a finer mesh (MESH 0.25: about 3 s on an idle
# machine), signalled once its sliding has begun (the history table's
# temporary file exists) plus 0.5 s: midway on any machine not ten times
# faster than this one
deck=$tmp/long.deck
grep -v '^END' input/default.deck >"$deck"
printf '%-10s%10s\nEND\n' MESH 0.25 >>"$deck"
# midway PID OUT: wait until the sliding of the run PID writing OUT began
midway() {
    _k=0
    while [ $_k -lt 600 ] && kill -0 "$1" 2>/dev/null && ! ls "$2"/.history.dat.*.tmp >/dev/null 2>&1; do
        sleep 0.05; _k=$((_k + 1))
    done
    sleep 0.5
}
counters='^(#|steps|dense_lu|gmres_solves|gmres_iters|G_columns|G_cached|newton_iters)'
"$bin" -q -o "$tmp/full" "$deck" || { echo "FAIL uninterrupted run"; exit 1; }
for sig in TERM INT; do
    out="$tmp/$sig"
    "$bin" -q -o "$out" "$deck" & pid=$!
    midway $pid "$out"
    kill -$sig $pid 2>/dev/null
    wait $pid; rc=$?
    if [ "$rc" -ne 4 ] || [ ! -f "$out/checkpoint" ]; then
        echo "FAIL SIG$sig: exit status $rc (expected 4), checkpoint $(ls "$out" | tr '\n' ' ')"; bad=1; continue
    fi
    [ -f "$out/history.dat" ] && { echo "FAIL SIG$sig: history.dat exists before the run ended"; bad=1; }
    "$bin" -q -o "$out" --restart "$deck"; rc=$?
    [ "$rc" -eq 0 ] || { echo "FAIL SIG$sig: --restart exit status $rc"; bad=1; continue; }
    for t in history.dat cycles.dat snapshots.dat profile.dat summary.dat; do
        grep -Ev "$counters" "$tmp/full/$t" >"$tmp/a"
        grep -Ev "$counters" "$out/$t" >"$tmp/b"
        if cmp -s "$tmp/a" "$tmp/b"; then echo "ok   SIG$sig + --restart: $t identical to the uninterrupted run"
        else echo "FAIL SIG$sig + --restart: $t differs"; bad=1; fi
    done
    [ -f "$out/checkpoint" ] && { echo "FAIL SIG$sig: checkpoint left after the finished run"; bad=1; }
done
# --restart without a checkpoint, or with another deck's: exit 2
"$bin" -q -o "$tmp/none" --restart "$deck" 2>"$tmp/err"; rc=$?
if [ "$rc" -eq 2 ] && grep -q "no checkpoint" "$tmp/err"; then echo "ok   --restart without a checkpoint: exit 2"
else echo "FAIL --restart without a checkpoint: exit $rc: $(cat "$tmp/err")"; bad=1; fi
# SIGKILL: no complete-looking table
out="$tmp/kill"
"$bin" -q -o "$out" "$deck" & pid=$!
midway $pid "$out"
kill -KILL $pid 2>/dev/null; wait $pid 2>/dev/null
found=""
for t in history.dat cycles.dat snapshots.dat profile.dat summary.dat; do
    [ -f "$out/$t" ] && found="$found $t"
done
if [ -z "$found" ]; then echo "ok   SIGKILL midway: no table under its final name ($(ls -A "$out" | tr '\n' ' '))"
else echo "FAIL SIGKILL midway: tables that look complete:$found"; bad=1; fi
exit $bad
