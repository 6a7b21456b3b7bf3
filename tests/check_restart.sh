#!/bin/sh
# check_restart.sh BIN -- checkpoint, restart and atomic tables.
# Objective: (1) SIGTERM or SIGINT midway through a sliding run writes a
# checkpoint and exits 4; --restart then finishes the run, and its tables
# equal those of an uninterrupted run bit for bit (the solver state that
# steers the iterates is in the checkpoint; only the per-process counters
# of summary.dat differ).  (2) SIGKILL midway leaves no table that looks
# complete: every table is written to a temporary file and renamed whole.
# (3) A checkpoint names the build and format that wrote it: one of another
# build (its version field edited) is refused, exit 2 naming both builds,
# the folder unchanged, and resumed with a warning under
# RECIP_RESTART_FORCE=1; one of another format (or the old format 1) is
# refused even then.  (4) --restart of a deck without SLIDING, or without
# a checkpoint, exits 2 before the mesh is made (no "mesh:" line) and
# creates nothing.  (5) Periodic checkpoints: a run killed with SIGKILL at
# its step 730 (RECIP_TEST_RAISE="KILL 730") that wrote one every 50 steps
# (RECIP_CHECKPOINT_EVERY="50 steps": the steps, not the clock, so the
# same on any machine) resumes from its step-700 checkpoint with --restart,
# the tables equal to the uninterrupted run's, the killed run's temporary
# files gone; a run shorter than its interval (RECIP_CHECKPOINT_EVERY=1e6
# seconds) writes none; a malformed interval is warned of.  (6) Extending
# a finished run: a run that NCYCLES stopped keeps its state after the last
# cycle (DIR/checkpoint.end); --restart with a larger NCYCLES goes on from
# it, and its tables equal those of a run with that NCYCLES from the start
# (a scene whose cycles Anderson accelerates, V_hat 10 over a 10 eps
# stroke: NCYCLES 3 -> 8, and 0 -> 3, run-in only at first); the same
# NCYCLES, fewer, or another change (V_HAT) are refused, exit 2, the folder
# unchanged; a run whose cycles settled keeps no such state.  (7) The
# window's HODLR factor (G compressed, RECIP_HODLR_MIN=64 so that this
# scene's windows take it): the checkpoint holds its data, the restart
# makes it again, and the tables equal the uninterrupted run's bit for bit.
. tests/lib.sh
# the default deck on a finer mesh (MESH 0.25: 1205 time steps), stopped
# by a signal the run raises itself at the end of step 700, in the first
# cycle (RECIP_TEST_RAISE, doc/interface.md): the same point on any
# machine, however fast or busy
deck=$tmp/long.deck
grep -v '^END' input/default.deck >"$deck"
printf '%-10s%10s\nEND\n' MESH 0.25 >>"$deck"
at=700
counters='^(#|steps|dense_lu|gmres_solves|gmres_iters|G_columns|G_cached|newton_iters)'
"$bin" -q -o "$tmp/full" "$deck" || { echo "FAIL uninterrupted run"; exit 1; }
n=$(key "$tmp/full" steps)
[ "$n" -gt $((at + 200)) ] 2>/dev/null || { echo "FAIL the uninterrupted run takes $n steps: step $at is not midway"; exit 1; }
for sig in TERM INT; do
    out="$tmp/$sig"
    RECIP_TEST_RAISE="$sig $at" "$bin" -q -o "$out" "$deck"; rc=$?
    if [ "$rc" -ne 4 ] || [ ! -f "$out/checkpoint" ]; then
        echo "FAIL SIG$sig: exit status $rc (expected 4), checkpoint $(ls "$out" | tr '\n' ' ')"; bad=1; continue
    fi
    [ -f "$out/history.dat" ] && { echo "FAIL SIG$sig: history.dat exists before the run ended"; bad=1; }
    [ $sig = TERM ] && cp -r "$out" "$tmp/ver"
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
# (4) --restart without a checkpoint, or of a deck that writes none: exit
# 2 before the mesh, nothing created
"$bin" -o "$tmp/none" --restart "$deck" 2>"$tmp/err"; rc=$?
if [ "$rc" -eq 2 ] && grep -q "no checkpoint" "$tmp/err" && ! grep -q "mesh:" "$tmp/err" && [ ! -e "$tmp/none" ]; then
    echo "ok   --restart without a checkpoint: exit 2 before the mesh, nothing created"
else echo "FAIL --restart without a checkpoint: exit $rc: $(cat "$tmp/err"); $(ls -d "$tmp/none" 2>/dev/null)"; bad=1; fi
for c in "LOAD           0.012" "APPROACH         1.0"; do
    printf '%s\n' 'MATERIAL         0.1      0.49' 'INDENTER       100.0' "$c" END >"$tmp/ns.deck"
    mkdir -p "$tmp/ns" && : >"$tmp/ns/checkpoint"
    "$bin" -o "$tmp/ns" --restart "$tmp/ns.deck" 2>"$tmp/err"; rc=$?
    if [ "$rc" -eq 2 ] && grep -q "nothing to restart" "$tmp/err" && ! grep -q "mesh:" "$tmp/err" &&
       [ "$(ls -A "$tmp/ns")" = checkpoint ]; then
        echo "ok   --restart of the ${c%% *} deck: exit 2, nothing to restart, before the mesh"
    else echo "FAIL --restart of the ${c%% *} deck: exit $rc: $(cat "$tmp/err"); $(ls -A "$tmp/ns")"; bad=1; fi
done
# (3) another build's checkpoint: the version, 64 bytes after the magic (8)
# and the format (4, little-endian here)
state() { (cd "$1" && find . -mindepth 1 -printf '%P %s\n' | sort && cat ./* | cksum); }
mine=$("$bin" --version | sed 's/^recip //')
cp -r "$tmp/ver" "$tmp/fmt" && cp -r "$tmp/ver" "$tmp/fmt1"
{ printf 'v0-other-build'; head -c 50 /dev/zero; } | dd of="$tmp/ver/checkpoint" bs=1 seek=12 conv=notrunc 2>/dev/null
state "$tmp/ver" >"$tmp/before"
"$bin" -q -o "$tmp/ver" --restart "$deck" 2>"$tmp/err"; rc=$?
state "$tmp/ver" >"$tmp/after"
if [ $rc -eq 2 ] && grep -Fq "was written by recip v0-other-build; this is recip $mine: the run must start afresh" "$tmp/err" &&
   grep -q RECIP_RESTART_FORCE "$tmp/err" && cmp -s "$tmp/before" "$tmp/after"; then
    echo "ok   another build's checkpoint: exit 2 naming both builds, the folder unchanged"
else echo "FAIL another build's checkpoint: exit $rc: $(cat "$tmp/err")"; bad=1; fi
RECIP_RESTART_FORCE=1 "$bin" -q -o "$tmp/ver" --restart "$deck" 2>"$tmp/err"; rc=$?
grep -Ev "$counters" "$tmp/full/cycles.dat" >"$tmp/a"; grep -Ev "$counters" "$tmp/ver/cycles.dat" >"$tmp/b" 2>/dev/null
if [ $rc -eq 0 ] && grep -q "warning: resuming a checkpoint of recip v0-other-build" "$tmp/err" && cmp -s "$tmp/a" "$tmp/b"; then
    echo "ok   RECIP_RESTART_FORCE=1: another build's checkpoint resumed, with a warning"
else echo "FAIL RECIP_RESTART_FORCE=1: exit $rc: $(cat "$tmp/err")"; bad=1; fi
# this build's format (4 bytes, little-endian, after the magic), and the next one
fmt=$(od -An -tu4 -j8 -N4 "$tmp/fmt/checkpoint" | tr -d ' ')
next=$((fmt + 1))
printf "\\$(printf '%03o' "$next")\\000\\000\\000" | dd of="$tmp/fmt/checkpoint" bs=1 seek=8 conv=notrunc 2>/dev/null
printf 'RECIPCK\000' | dd of="$tmp/fmt1/checkpoint" bs=1 seek=0 conv=notrunc 2>/dev/null
for f in fmt:"in checkpoint format $next; this is recip $mine (format $fmt), which cannot read it" \
         fmt1:"older build of recip (checkpoint format 1"; do
    RECIP_RESTART_FORCE=1 "$bin" -q -o "$tmp/${f%%:*}" --restart "$deck" 2>"$tmp/err"; rc=$?
    if [ $rc -eq 2 ] && grep -Fq "${f#*:}" "$tmp/err" && grep -q "must start afresh" "$tmp/err"; then
        echo "ok   checkpoint ${f%%:*}: refused even with RECIP_RESTART_FORCE=1: $(cut -c 1-150 "$tmp/err")"
    else echo "FAIL checkpoint ${f%%:*}: exit $rc: $(cat "$tmp/err")"; bad=1; fi
done
# SIGKILL: no complete-looking table
out="$tmp/kill"
RECIP_TEST_RAISE="KILL $at" "$bin" -q -o "$out" "$deck"; rc=$?
[ $rc -eq 137 ] || { echo "FAIL SIGKILL at step $at: exit status $rc (expected 137, killed)"; bad=1; }
found=""
for t in history.dat cycles.dat snapshots.dat profile.dat summary.dat; do
    [ -f "$out/$t" ] && found="$found $t"
done
if [ -z "$found" ]; then echo "ok   SIGKILL midway: no table under its final name ($(ls -A "$out" | tr '\n' ' '))"
else echo "FAIL SIGKILL midway: tables that look complete:$found"; bad=1; fi
# (5) periodic checkpoints
out="$tmp/per"
RECIP_CHECKPOINT_EVERY="50 steps" RECIP_TEST_RAISE="KILL 730" "$bin" -q -o "$out" "$deck"; rc=$?
ck=$([ -f "$out/checkpoint" ] && echo yes || echo no)
RECIP_CHECKPOINT_EVERY=off "$bin" -q -o "$out" --restart "$deck"; rc2=$?
same=1
for t in history.dat cycles.dat snapshots.dat profile.dat summary.dat; do
    grep -Ev "$counters" "$tmp/full/$t" >"$tmp/a"
    grep -Ev "$counters" "$out/$t" >"$tmp/b" 2>/dev/null
    cmp -s "$tmp/a" "$tmp/b" || { echo "FAIL periodic checkpoint + --restart: $t differs"; same=0; bad=1; }
done
left=$(cd "$out" && ls -A | grep '\.tmp$' | tr '\n' ' ')
if [ $rc -eq 137 ] && [ $ck = yes ] && [ $rc2 -eq 0 ] && [ $same = 1 ] && [ -z "$left" ] && [ ! -f "$out/checkpoint" ]; then
    echo "ok   SIGKILL at step 730, a checkpoint every 50 steps: --restart from step 700, every table identical to the uninterrupted run"
else echo "FAIL SIGKILL with periodic checkpoints: exit $rc, checkpoint $ck, --restart exit $rc2, temporaries '$left'"; bad=1; fi
RECIP_CHECKPOINT_EVERY=1e6 RECIP_TEST_RAISE="KILL 730" "$bin" -q -o "$tmp/per2" "$deck"; rc=$?
[ $rc -eq 137 ] && [ ! -e "$tmp/per2/checkpoint" ] && echo "ok   a run shorter than its interval writes no periodic checkpoint" ||
    { echo "FAIL RECIP_CHECKPOINT_EVERY=1e6: exit $rc, $(ls -A "$tmp/per2" | tr '\n' ' ')"; bad=1; }
RECIP_CHECKPOINT_EVERY=often "$bin" -q -o "$tmp/per3" input/default.deck 2>"$tmp/err"; rc=$?
[ $rc -eq 0 ] && grep -q "warning: RECIP_CHECKPOINT_EVERY='often' ignored" "$tmp/err" &&
    echo "ok   a malformed RECIP_CHECKPOINT_EVERY is warned of" ||
    { echo "FAIL RECIP_CHECKPOINT_EVERY=often: exit $rc: $(cat "$tmp/err")"; bad=1; }
# (6) extending a finished run
acc() { { card MATERIAL 0.1 0.49; card INDENTER 100.0; card ADHESION 1.0 5.0; card LOAD 0.005
          card SLIDING "${2:-10.0}" 10.0 "$1" 0.5; card MESH 1.0 0 0; echo END; } >"$tmp/acc$1${2:-}.deck"; }
acc 0; acc 3; acc 8; acc 8 11.0
same_as() {  # same_as A B: the tables of two folders but the counters
    for _t in history.dat cycles.dat profile.dat summary.dat; do
        grep -Ev "$counters" "$1/$_t" >"$tmp/a"; grep -Ev "$counters" "$2/$_t" >"$tmp/b" 2>/dev/null
        cmp -s "$tmp/a" "$tmp/b" || { echo "     $_t differs"; return 1; }
    done
}
ext() {  # ext FROM TO: a run of NCYCLES FROM, --restart with TO, against a run of TO
    "$bin" -q -o "$tmp/x$1" "$tmp/acc$1.deck" 2>/dev/null
    [ -f "$tmp/x$1/checkpoint.end" ] || { echo "FAIL NCYCLES $1: no checkpoint.end"; bad=1; return; }
    [ -d "$tmp/f$2" ] || "$bin" -q -o "$tmp/f$2" "$tmp/acc$2.deck" 2>/dev/null
    "$bin" -q -o "$tmp/x$1" --restart "$tmp/acc$2.deck" 2>"$tmp/err"; _rc=$?
    if [ $_rc -eq 0 ] && same_as "$tmp/f$2" "$tmp/x$1"; then
        echo "ok   a finished run of NCYCLES $1, --restart with NCYCLES $2: the tables of a run of NCYCLES $2 ($(key "$tmp/f$2" cycles_run) cycles, $(key "$tmp/f$2" accel_starts) accelerated starts)"
    else echo "FAIL NCYCLES $1 -> $2: --restart exit $_rc: $(cat "$tmp/err")"; bad=1; fi
}
ext 3 8
ext 0 3
state() { (cd "$1" && find . -mindepth 1 -printf '%P %s\n' | sort && cat ./* | cksum); }
"$bin" -q -o "$tmp/x3" "$tmp/acc3.deck" 2>/dev/null
state "$tmp/x3" >"$tmp/before"
for d in acc3:"only with a larger NCYCLES" acc0:"only with a larger NCYCLES" acc811.0:"does not belong to this deck"; do
    "$bin" -q -o "$tmp/x3" --restart "$tmp/${d%%:*}.deck" 2>"$tmp/err"; rc=$?
    state "$tmp/x3" >"$tmp/after"
    if [ $rc -eq 2 ] && grep -q "${d#*:}" "$tmp/err" && cmp -s "$tmp/before" "$tmp/after"; then
        echo "ok   a finished run of NCYCLES 3, --restart with ${d%%:*}.deck: refused, the folder unchanged"
    else echo "FAIL --restart of a finished run with ${d%%:*}.deck: exit $rc: $(cat "$tmp/err")"; bad=1; fi
done
"$bin" -q -o "$tmp/settled" input/default.deck 2>/dev/null
sed 's/^SLIDING .*/SLIDING         1.25      60.0         8/' input/default.deck >"$tmp/d8.deck"
"$bin" -q -o "$tmp/settled" --restart "$tmp/d8.deck" 2>"$tmp/err"; rc=$?
[ "$(key "$tmp/settled" cycles_run)" = 2 ] && [ ! -e "$tmp/settled/checkpoint.end" ] && [ $rc -eq 2 ] &&
    grep -q "no checkpoint" "$tmp/err" &&
    echo "ok   a run whose cycles settled (2 of NCYCLES 5) keeps no end state: --restart with more cycles exits 2" ||
    { echo "FAIL the settled run: cycles $(key "$tmp/settled" cycles_run), $(ls "$tmp/settled" | tr '\n' ' '), --restart exit $rc"; bad=1; }
# (7) the HODLR factor across a restart
hdeck=$tmp/hodlr.deck
grep -v '^END' "$deck" >"$hdeck"
card SOLVER SURFACE "" "" "" "" "" COMPRESS >>"$hdeck"
echo END >>"$hdeck"
(
    export RECIP_HODLR_MIN=64
    "$bin" -q -o "$tmp/hfull" "$hdeck" &&
        { RECIP_TEST_RAISE="TERM $at" "$bin" -q -o "$tmp/hcut" "$hdeck"; [ $? -eq 4 ]; } &&
        "$bin" -q -o "$tmp/hcut" --restart "$hdeck"
) || { echo "FAIL HODLR factor: the runs around a restart failed"; bad=1; }
same=1
for t in history.dat cycles.dat summary.dat; do
    grep -Ev "$counters" "$tmp/hfull/$t" >"$tmp/a" 2>/dev/null
    grep -Ev "$counters" "$tmp/hcut/$t" >"$tmp/b" 2>/dev/null
    cmp -s "$tmp/a" "$tmp/b" || same=0
done
[ $same = 1 ] && [ -s "$tmp/a" ] && echo "ok   HODLR factor: SIGTERM + --restart, history, cycles and summary identical to the uninterrupted run" ||
    { echo "FAIL HODLR factor: the restarted run's tables differ"; bad=1; }
exit $bad
