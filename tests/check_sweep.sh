#!/bin/sh
# check_sweep.sh BIN -- sweep decks: task folders, --task, --collect.
# Objective: a sweep of 6 static Hertz tasks (FN_HAT 0.004 0.008 0.012 x
# R/EPS 100 200) gives the same sweep.dat (numdiff, # lines aside) when run
# (a) serially without --task, (b) task by task with --task in a shuffled
# order as parallel background jobs, (c) through SLURM_ARRAY_TASK_ID,
# (d) by make's jobserver (tools/sweep.mk); the swept values reach the runs
# (Fn_hat = FN_HAT, and the Hertz half-width grows as sqrt(R)); --list says
# 6; the deck with LOAD's FN_HAT left blank (it is swept) gives the same
# sweep.dat, its deck.echo keeping the field blank; --collect names a
# missing, a failed and a stale task and exits 3;
# --task 6 and a bad SLURM_ARRAY_TASK_ID exit 2 and write nothing; a small
# sliding sweep over V_HAT writes sweep-W_vs_V.dat, one block per FN_HAT,
# and its sweep.dat gives cycles_run (a count) as an integer, and after the
# status the tasks' periodic, steady and W_hat_err (nan for the static
# tasks); every warning of a task names it ("DECK (task 1): ...");
# --task N --restart of a finished task is refused and changes nothing.
# Run from the repository root: sh tests/check_sweep.sh bin/recip.
. tests/lib.sh
case $bin in /*) ;; */*) bin=$(pwd)/$bin ;; esac
# numbers of a table only (header and footer # lines carry the version and
# the paths)
rows() { grep -v '^#' "$1"; }
same() {   # same A B what
    if rows "$1" >"$tmp/ra" 2>/dev/null && rows "$2" >"$tmp/rb" 2>/dev/null &&
       [ -s "$tmp/ra" ] && numdiff -q -a 1e-14 -r 1e-12 "$tmp/ra" "$tmp/rb" >/dev/null; then
        ok "$3: sweep.dat equal to the serial run's"
    else
        fail "$3: sweep.dat differs from the serial run's"
        numdiff -S -a 1e-14 -r 1e-12 "$tmp/ra" "$tmp/rb" 2>&1 | tail -4
    fi
}

deck=$tmp/hz.deck
cat >"$deck" <<'EOF'
$ check_sweep.sh: 6 static non-adhesive tasks
TITLE     sweep check
MATERIAL         1.0      0.49
INDENTER       100.0
LOAD           0.012
SWEEP     FN_HAT    LIST           0.004     0.008     0.012
SWEEP     R/EPS     LIST             100       200
END
EOF

# --list
n=$("$bin" --list "$deck")
if [ "$n" = 6 ]; then ok "--list prints 6"; else fail "--list prints '$n', expected 6"; fi

# (a) serially, without --task: every task, then the collect
if "$bin" -q -o "$tmp/a" "$deck"; then ok "(a) serial sweep exits 0"
else fail "(a) serial sweep exits $?"; fi
k=0; miss=""
while [ $k -lt 6 ]; do
    t=$(printf '%s/a/task-%04d' "$tmp" $k)
    for f in deck.echo summary.dat profile.dat status; do
        [ -f "$t/$f" ] || miss="$miss $t/$f"
    done
    [ "$(cat "$t/status" 2>/dev/null)" = 0 ] || miss="$miss $t/status!=0"
    k=$((k + 1))
done
[ -z "$miss" ] && ok "(a) task-0000 .. task-0005 hold deck.echo summary.dat profile.dat status=0" \
               || fail "(a) task folders incomplete:$miss"
[ -f "$tmp/a/sweep.dat" ] && [ -f "$tmp/a/deck.echo" ] && [ -f "$tmp/a/summary.dat" ] \
    && ok "(a) sweep.dat, deck.echo, summary.dat in the sweep's folder" \
    || fail "(a) no sweep.dat / deck.echo / summary.dat in $tmp/a"

# the swept values reach the runs: rows are task FN_HAT R/EPS Fn_hat
# delta_eps L_eps ...; Fn_hat = FN_HAT, task order (R/EPS fastest), and
# L/(2 R sqrt(4 F/pi)) = 1 within 1% (Hertz, so L grows as R)
if rows "$tmp/a/sweep.dat" | awk '
    BEGIN { split("0.004 0.004 0.008 0.008 0.012 0.012", F, " ")
            split("100 200 100 200 100 200", R, " "); pi = atan2(0, -1) }
    { n++; k = $1 + 1
      if ($1 != n - 1 || NF != 17 || $14 != 0 || $15 != "nan" || $16 != "nan" || $17 != "nan") { print "row " n ": " $0; bad = 1; next }
      if ($2 != F[k] || $3 != R[k]) { print "task " $1 ": swept " $2 " " $3; bad = 1 }
      if ($4 / $2 - 1 > 1e-9 || $4 / $2 - 1 < -1e-9) { print "task " $1 ": Fn_hat " $4 " != FN_HAT " $2; bad = 1 }
      e = $6 / (2 * $3 * sqrt(4 * $2 / pi)) - 1
      if (e > 0.01 || e < -0.01) { print "task " $1 ": L_eps " $6 " off Hertz by " e; bad = 1 } }
    END { if (n != 6) { print n " rows"; bad = 1 } exit bad }'; then
    ok "(a) sweep.dat: 6 rows in task order, Fn_hat = FN_HAT, L_eps = Hertz 2a(F, R) within 1%, periodic steady W_hat_err nan after the status"
else
    fail "(a) sweep.dat rows wrong"
fi
# a task's deck.echo is its own deck: the swept values, no SWEEP
e=$tmp/a/task-0003/deck.echo
if [ "$("$bin" --list "$e")" = 1 ] && grep -q '^INDENTER  *200$' "$e" && grep -q '^LOAD  *0.008$' "$e"; then
    ok "(a) task-0003/deck.echo: one task, R/EPS = 200, FN_HAT = 0.008"
else
    fail "(a) task-0003/deck.echo is not task 3's deck"
fi
# a swept field may be left blank on its card: no placeholder FN_HAT
sed 's/^LOAD .*/LOAD/' "$deck" >"$tmp/blank.deck"
if "$bin" -q -o "$tmp/a0" "$tmp/blank.deck" && grep -q '^LOAD$' "$tmp/a0/deck.echo" &&
   grep -q '^LOAD  *0.008$' "$tmp/a0/task-0003/deck.echo"; then
    ok "(a0) LOAD left blank, FN_HAT swept: deck.echo keeps it blank, task 3's says 0.008"
else
    fail "(a0) LOAD left blank, FN_HAT swept"
fi
same "$tmp/a/sweep.dat" "$tmp/a0/sweep.dat" "(a0) LOAD left blank"

# (b) --task in a shuffled order, as parallel background jobs
pids=""
for k in 4 1 5 0 3 2; do
    "$bin" -q --task $k -o "$tmp/b" "$deck" >"$tmp/b$k.log" 2>&1 &
    pids="$pids $!"
done
st=0
for p in $pids; do wait "$p" || st=1; done
[ $st = 0 ] && ok "(b) 6 parallel --task runs exit 0" || fail "(b) a --task run failed"
"$bin" -q --collect -o "$tmp/b" "$deck" && ok "(b) --collect exits 0" || fail "(b) --collect exits $?"
same "$tmp/a/sweep.dat" "$tmp/b/sweep.dat" "(b) --task, shuffled, parallel"

# (c) SLURM_ARRAY_TASK_ID, as an array job would
st=0
for k in 2 0 5 3 1 4; do
    SLURM_ARRAY_TASK_ID=$k "$bin" -q -o "$tmp/c" "$deck" || st=1
done
[ $st = 0 ] && ok "(c) 6 runs with SLURM_ARRAY_TASK_ID exit 0" || fail "(c) a run failed"
[ ! -f "$tmp/c/sweep.dat" ] && ok "(c) a single task does not collect" || fail "(c) a task wrote sweep.dat"
SLURM_ARRAY_TASK_ID=3 "$bin" -q --collect -o "$tmp/c" "$deck" && ok "(c) --collect exits 0 (SLURM_ARRAY_TASK_ID set)" \
    || fail "(c) --collect exits $?"
same "$tmp/a/sweep.dat" "$tmp/c/sweep.dat" "(c) SLURM_ARRAY_TASK_ID"

# (d) make's jobserver (what make sweep runs)
if command -v make >/dev/null 2>&1 && [ -f tools/sweep.mk ]; then
    # (not the jobserver of a make test that runs this script)
    if (unset MAKEFLAGS MFLAGS MAKELEVEL
        make -s --no-print-directory -j 3 -f tools/sweep.mk RECIP="$bin" DECK="$deck" \
            OUT="$tmp/d" NTASKS=6) >"$tmp/d.log" 2>&1; then
        ok "(d) make -j 3 -f tools/sweep.mk exits 0"
    else
        fail "(d) make -f tools/sweep.mk failed:"; tail -5 "$tmp/d.log"
    fi
    same "$tmp/a/sweep.dat" "$tmp/d/sweep.dat" "(d) make -j 3"
else
    echo "skip (d): no make or no tools/sweep.mk (not run from the repository root)"
fi

# a missing, a failed and a stale task are named by --collect (exit 3)
rm -rf "$tmp/b/task-0002"
echo 3 >"$tmp/b/task-0004/status"
sed 's/^LOAD .*/LOAD           0.005/' "$tmp/b/task-0001/deck.echo" >"$tmp/x" && mv "$tmp/x" "$tmp/b/task-0001/deck.echo"
"$bin" -q --collect -o "$tmp/b" "$deck" 2>"$tmp/err"
st=$?
[ $st = 3 ] && ok "--collect with missing tasks exits 3" || fail "--collect with missing tasks exits $st, expected 3"
grep -q '^recip: missing (no summary.dat): 2$' "$tmp/err" && grep -q '^# missing (no summary.dat): 2$' "$tmp/b/sweep.dat" \
    && ok "missing task 2 named on stderr and in sweep.dat" || { fail "missing task 2 not named"; cat "$tmp/err"; }
grep -q '^recip: failed (status 3, numerical failure): 4$' "$tmp/err" && grep -q '^# failed (status 3, numerical failure): 4$' "$tmp/b/sweep.dat" \
    && ok "failed task 4 (status 3) named on stderr and in sweep.dat" || fail "failed task 4 not named"
grep -q '^recip: stale .*: 1$' "$tmp/err" && grep -q '^# stale .*: 1$' "$tmp/b/sweep.dat" \
    && ok "stale task 1 (another deck's echo) named on stderr and in sweep.dat" || fail "stale task 1 not named"
if rows "$tmp/b/sweep.dat" | awk '$1 == 1 || $1 == 2 || $1 == 4 { if ($4 != "nan" || $14 != ($1 == 4 ? 3 : -1)) bad = 1; n++ }
                                  $1 == 0 || $1 == 3 || $1 == 5 { if ($4 == "nan" || $14 != 0) bad = 1; n++ }
                                  END { exit bad || n != 6 }'; then
    ok "sweep.dat keeps 6 rows: nan and status 3 / -1 for the tasks that did not finish"
else
    fail "sweep.dat rows of the unfinished tasks"
fi
grep -q '^finished *3$' "$tmp/b/summary.dat" && grep -q '^missing *1$' "$tmp/b/summary.dat" \
    && ok "summary.dat counts 3 finished, 1 missing" || fail "summary.dat of the sweep"
# rerunning the missing task and the others completes the sweep
for k in 1 2 4; do "$bin" -q --task $k -o "$tmp/b" "$deck" || fail "rerun of task $k"; done
"$bin" -q --collect -o "$tmp/b" "$deck" 2>"$tmp/err" && [ ! -s "$tmp/err" ] \
    && ok "after the reruns --collect exits 0, silent with -q" || fail "collect after the reruns"
same "$tmp/a/sweep.dat" "$tmp/b/sweep.dat" "(b) after the reruns"

# bad usage writes nothing (exit 2)
cd "$tmp" || exit 1
"$bin" -q --task 6 -o "$tmp/e" "$deck" 2>"$tmp/err"; st=$?
if [ $st = 2 ] && grep -q 'no task 6' "$tmp/err" && [ ! -e "$tmp/e" ] && [ ! -e "$tmp/output" ]; then
    ok "--task 6 exits 2 ('no task 6') and writes nothing"
else
    fail "--task 6: exit $st, $(cat "$tmp/err"), $(ls -d "$tmp/e" "$tmp/output" 2>/dev/null)"
fi
SLURM_ARRAY_TASK_ID=6 "$bin" -q -o "$tmp/e" "$deck" 2>/dev/null; st=$?
SLURM_ARRAY_TASK_ID=x "$bin" -q -o "$tmp/e" "$deck" 2>/dev/null; st2=$?
"$bin" -q --task 1 --collect -o "$tmp/e" "$deck" 2>/dev/null; st3=$?
"$bin" -q --task -1 -o "$tmp/e" "$deck" 2>/dev/null; st4=$?
if [ $st = 2 ] && [ $st2 = 2 ] && [ $st3 = 2 ] && [ $st4 = 2 ] && [ ! -e "$tmp/e" ] && [ ! -e "$tmp/output" ]; then
    ok "SLURM_ARRAY_TASK_ID=6, =x, --task with --collect, --task -1: exit 2, nothing written"
else
    fail "bad task usage: exits $st $st2 $st3 $st4"
fi
cd - >/dev/null || exit 1

# a sliding sweep over V_HAT: sweep-W_vs_V.dat, one block per FN_HAT, rows
# sorted by V_HAT, the same W_hat as sweep.dat
{ short_sliding
  echo 'SWEEP     FN_HAT    LIST         -0.0047     0.002'
  echo 'SWEEP     V_HAT     LIST             1.0       0.1'
  echo END; } >"$tmp/sl.deck"
if "$bin" -q -o "$tmp/s" "$tmp/sl.deck"; then ok "sliding sweep (4 tasks) exits 0"
else fail "sliding sweep exits $?"; fi
if [ -f "$tmp/s/sweep-W_vs_V.dat" ] && [ ! -e "$tmp/s/sweep-W_vs_MU.dat" ] &&
   awk 'NR == FNR { if ($0 !~ /^#/) { W[$1] = $9; Wb[$1] = $10 } next }
        /^# block/ { b++; next } /^#/ { next }
        NF == 0 { blank++; next }
        { n++; if ($4 in W) {} else bad = 1
          if ($2 != W[$4] || $3 != Wb[$4] || !($2 > 0)) bad = 1
          if (b == 1 && $5 != -0.0047 || b == 2 && $5 != 0.002) bad = 1
          if (last_b == b && $1 < last_v) bad = 1
          last_b = b; last_v = $1 }
        END { exit bad || n != 4 || b != 2 || blank != 2 }' "$tmp/s/sweep.dat" "$tmp/s/sweep-W_vs_V.dat"; then
    ok "sweep-W_vs_V.dat: 2 blocks (FN_HAT), V_HAT ascending, W_hat and W_hat_bulk as in sweep.dat"
else
    fail "sweep-W_vs_V.dat"; grep -v "^# col" "$tmp/s/sweep-W_vs_V.dat" 2>/dev/null
fi
# its last column: each row's task's W_hat_err, as in the task's summary.dat
# (there %.12g, here %16.9e: to 1e-8)
bad_err=0
for k in 0 1 2 3; do
    e=$(key "$tmp/s/task-000$k" W_hat_err)
    awk -v k=$k -v e="$e" '/^#/ || NF == 0 { next } $4 == k { n++; d = $NF - e; if (d < 0) d = -d; if (d > 1e-8 * e) bad = 1 }
        END { exit bad || n != 1 || !(e > 0) }' "$tmp/s/sweep-W_vs_V.dat" || bad_err=1
done
if [ $bad_err = 0 ]; then ok "sweep-W_vs_V.dat's last column: the tasks' W_hat_err"
else fail "sweep-W_vs_V.dat's last column is not the tasks' W_hat_err"; fi
# the counts are integers in sweep.dat: cycles_run (column 13) and status
if rows "$tmp/s/sweep.dat" | awk '{ n++; if ($13 !~ /^[0-9]+$/ || $14 !~ /^-?[0-9]+$/) { print; bad = 1 } }
                                  END { exit bad || n != 4 }'; then
    ok "sweep.dat: cycles_run and status written as integers ($(rows "$tmp/s/sweep.dat" | awk '{ printf " %s", $13 }'))"
else
    fail "sweep.dat: cycles_run not an integer"
fi
# after the status: periodic, steady (integers) and W_hat_err, the tasks'
# own (summary.dat's %.12g against %16.9e: to 1e-8)
bad_x=0
for k in 0 1 2 3; do
    p=$(key "$tmp/s/task-000$k" periodic); s=$(key "$tmp/s/task-000$k" steady); e=$(key "$tmp/s/task-000$k" W_hat_err)
    rows "$tmp/s/sweep.dat" | awk -v k=$k -v p="$p" -v s="$s" -v e="$e" '$1 == k { n++; d = $17 - e; if (d < 0) d = -d
        if (NF != 17 || $15 != p || $16 != s || $15 !~ /^[01]$/ || d > 1e-8 * e || !(e > 0)) bad = 1 }
        END { exit bad || n != 1 }' || bad_x=1
done
if [ $bad_x = 0 ]; then ok "sweep.dat columns 15-17: the tasks' periodic, steady, W_hat_err ($(rows "$tmp/s/sweep.dat" | awk '{ printf " %s/%s", $15, $16 }'))"
else fail "sweep.dat's periodic, steady, W_hat_err columns"; rows "$tmp/s/sweep.dat"; fi
# a task's warnings name it
"$bin" -q --task 1 -o "$tmp/tw" "$tmp/sl.deck" 2>"$tmp/tw.err"
nw=$(grep -c 'warning' "$tmp/tw.err"); nt=$(grep -c 'warning: .*sl\.deck (task 1): ' "$tmp/tw.err")
if [ "$nw" -ge 2 ] && [ "$nw" = "$nt" ]; then ok "--task 1: its $nw warnings name the task: '$(head -n 1 "$tmp/tw.err" | cut -c 1-90)...'"
else fail "--task 1: $nt of $nw warnings name the task:"; cat "$tmp/tw.err"; fi
# --restart of a finished task without a checkpoint: refused (exit 2), the
# task's folder left as it was (its summary and status 0 still there)
st0=$(cd "$tmp/s/task-0001" && ls -A | sort | tr '\n' ' '; cat status summary.dat | cksum)
"$bin" -q --task 1 --restart -o "$tmp/s" "$tmp/sl.deck" 2>"$tmp/rs.err"; rc=$?
st1=$(cd "$tmp/s/task-0001" && ls -A | sort | tr '\n' ' '; cat status summary.dat | cksum)
if [ $rc -eq 2 ] && grep -q "no checkpoint" "$tmp/rs.err" && [ "$st0" = "$st1" ]; then
    ok "--task 1 --restart of a finished task: exit 2, no checkpoint, the folder unchanged"
else
    fail "--task 1 --restart of a finished task: exit $rc, $(head -1 "$tmp/rs.err"); before: $st0; after: $st1"
fi
exit $bad
