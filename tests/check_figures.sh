#!/bin/sh
# check_figures.sh BIN -- `make figures` runs a task that two figure decks
# share once (tools/figures/figures.sh).
# Objective: of two sweep decks whose tasks fig91:1 and fig92:0 are the same
# task but for the title, one runs it and the other gets a copy: the same
# tables byte for byte, its own deck.echo (its collect finds nothing
# stale), run.info saying where it came from; a task that differs runs;
# a second call runs and copies nothing; a finished task of a deck not
# named serves a named one.
. tests/lib.sh
command -v make >/dev/null 2>&1 || skip "no make"
mkdir -p "$tmp/decks"
deck() {  # deck NAME TITLE SPEED...
    n=$1; t=$2; shift 2
    { card TITLE "$t"; short_sliding; card SWEEP V_HAT LIST "$@"; echo END; } >"$tmp/decks/$n.deck"
}
deck fig91 "Check A" 1.0 2.0
deck fig92 "Check B" 2.0 4.0
figs() { DECKS="$tmp/decks" OUTROOT="$tmp/out" RECIP="$bin" JOBS=1 \
             sh tools/figures/figures.sh --run-only "$@" >"$tmp/fig.log" 2>&1; }
figs
rc=$?
[ $rc = 0 ] && ok "figures.sh --run-only: exit 0" || { fail "figures.sh: exit $rc"; cat "$tmp/fig.log"; }
grep -q 'fig92: 1 of 2 tasks to run, 1 to copy' "$tmp/fig.log" &&
    ok "fig92: 1 task to run, 1 to copy" || fail "fig92 not planned as 1 run, 1 copy: $(grep fig92 "$tmp/fig.log")"
src=$tmp/out/fig91/task-0001; cp=$tmp/out/fig92/task-0000
if grep -q "^# copied from $src " "$cp/run.info" 2>/dev/null; then
    ok "fig92 task 0: run.info says it is a copy of fig91 task 1"
else fail "fig92 task 0: no 'copied from' line in run.info"; fi
same=1
for t in history.dat cycles.dat profile.dat summary.dat status; do
    cmp -s "$src/$t" "$cp/$t" || { fail "fig92 task 0: $t differs from fig91 task 1's"; same=0; }
done
[ $same = 1 ] && ok "the copy's tables are the source's byte for byte"
"$bin" --echo --task 0 "$tmp/decks/fig92.deck" | cmp -s - "$cp/deck.echo" &&
    ok "the copy's deck.echo is fig92's task 0" || fail "the copy's deck.echo is not fig92's"
"$bin" -q --collect -o "$tmp/out/fig92" "$tmp/decks/fig92.deck" 2>"$tmp/c.err" &&
    ok "fig92 collects: 2 finished, none stale" || fail "fig92's collect: $(cat "$tmp/c.err")"
grep -q 'copied from' "$tmp/out/fig92/task-0001/run.info" &&
    fail "fig92 task 1 (V_hat 4, in no other deck) was copied" || ok "fig92 task 1 (another task) ran"
# again: nothing to do
before=$(ls -l --time-style=+%s.%N "$src/status" "$cp/status")
figs
n=$(grep -c 'tasks up to date' "$tmp/fig.log")
[ "$n" = 2 ] && [ "$(ls -l --time-style=+%s.%N "$src/status" "$cp/status")" = "$before" ] &&
    ok "a second call: both decks up to date, nothing run or copied" ||
    fail "a second call did work: $(cat "$tmp/fig.log")"
# a finished task of a deck not named serves the named one
rm -rf "$tmp/out/fig92"
figs fig92
grep -q 'fig92: 1 of 2 tasks to run, 1 to copy' "$tmp/fig.log" && [ -f "$cp/status" ] &&
    grep -q "^# copied from $src " "$cp/run.info" &&
    ok "figures.sh fig92 alone: task 0 copied from fig91's, task 1 run" ||
    fail "figures.sh fig92 alone: $(cat "$tmp/fig.log")"
exit $bad
