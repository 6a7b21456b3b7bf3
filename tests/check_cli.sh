#!/bin/sh
# check_cli.sh BIN -- the command line's contract as a new user meets it
# (doc/interface.md: 0 ok, 2 bad deck or usage with nothing written, 3
# numerical failure, 4 interrupted).
# Objective: (1) an output folder that cannot be made or used (/proc/nope,
# a file in the way, under a file, deck.echo a folder) exits 2 naming the
# folder and the system's reason, and writes nothing; so do a sweep, a
# --task and a --collect.  (3) A misspelled option (--restrat, --colect)
# exits 2 with "did you mean" the option; an unknown one with the usage.
# (6) The first cycle's progress line says "change -", no nan.  (8) The
# summary header of a viscoelastic APPROACH says that the response is rate
# dependent at its V_hat, not "(E0)"; an elastic one's keeps "(E0)".
# (9) A table that cannot be written during the run (a folder where a VTK
# field file or the checkpoint goes) ends the run with exit 3 (a table
# that cannot be written, doc/interface.md), the message naming the file
# and the reason, and leaves no temporary .NAME.PID.tmp and no summary.dat
# behind: LOAD, APPROACH, SLIDING, and a failed sliding step.
# About 1 s.
. tests/lib.sh
case $bin in /*) ;; */*) bin=$(pwd)/$bin ;; esac
# the state of a folder: names, sizes and contents
state() { (cd "$1" && find . -mindepth 1 -printf '%P %s\n' | sort && find . -type f -exec cat {} + | cksum); }
load="$tmp/load.deck"
printf '%s\n' 'MATERIAL         1.0      0.49' 'INDENTER       100.0' 'LOAD           0.012' END >"$load"
sweep="$tmp/sweep.deck"
printf '%s\n' 'MATERIAL         1.0      0.49' 'INDENTER       100.0' 'LOAD           0.012' \
    'SWEEP     FN_HAT    LIST           0.004     0.008' END >"$sweep"

# (1) output folders that cannot be used: exit 2, the folder and the reason
mkdir "$tmp/w" && : >"$tmp/w/file" && mkdir -p "$tmp/w/old/deck.echo"
state "$tmp/w" >"$tmp/w.before"
outdir() {   # outdir WHAT DIR REASON [options]
    _what=$1 _dir=$2 _why=$3; shift 3
    "$bin" -q "$@" -o "$_dir" "$load" 2>"$tmp/o.err"; _rc=$?
    if [ $_rc -eq 2 ] && grep -Fq "$_dir" "$tmp/o.err" && grep -Fq "$_why" "$tmp/o.err"; then
        ok "(1) -o $_what: exit 2, '$(head -n 1 "$tmp/o.err")'"
    else
        fail "(1) -o $_what: exit $_rc (expected 2 naming $_dir and '$_why'): $(cat "$tmp/o.err")"
    fi
}
outdir /proc/nope /proc/nope "No such file or directory"
outdir "a file" "$tmp/w/file" "Not a directory"
outdir "a folder under a file" "$tmp/w/file/sub" "Not a directory"
outdir "a folder whose deck.echo is a folder" "$tmp/w/old" "Is a directory"
if [ "$(id -u)" != 0 ]; then   # root writes anywhere
    mkdir "$tmp/ro" && chmod 555 "$tmp/ro"
    outdir "a folder in a read-only folder" "$tmp/ro/sub" "Permission denied"
else
    echo "skip (1) a read-only parent: running as root"
fi
"$bin" -q -o '' "$load" 2>"$tmp/o.err"; rc=$?
[ $rc -eq 2 ] && grep -q -- '-o' "$tmp/o.err" && ok "(1) -o '': exit 2" || fail "(1) -o '': exit $rc: $(cat "$tmp/o.err")"
for how in "" "--task 1" "--collect"; do
    # shellcheck disable=SC2086
    "$bin" -q $how -o /proc/nope "$sweep" 2>"$tmp/o.err"; rc=$?
    if [ $rc -eq 2 ] && grep -Fq "/proc/nope: No such file or directory" "$tmp/o.err"; then
        ok "(1) sweep ${how:-run}, -o /proc/nope: exit 2, '$(head -n 1 "$tmp/o.err")'"
    else
        fail "(1) sweep ${how:-run}, -o /proc/nope: exit $rc: $(cat "$tmp/o.err")"
    fi
done
state "$tmp/w" >"$tmp/w.after"
cmp -s "$tmp/w.before" "$tmp/w.after" && ok "(1) nothing written into the folders refused" \
    || { fail "(1) the refused folders changed:"; diff "$tmp/w.before" "$tmp/w.after"; }

# (3) misspelled options
for o in --restrat:--restart --colect:--collect -restart:--restart --taks:--task; do
    "$bin" -q "${o%%:*}" "$load" 2>"$tmp/o.err"; rc=$?
    if [ $rc -eq 2 ] && grep -Fq "unknown option '${o%%:*}', did you mean ${o#*:}?" "$tmp/o.err"; then
        ok "(3) ${o%%:*}: exit 2, did you mean ${o#*:}?"
    else
        fail "(3) ${o%%:*}: exit $rc: $(cat "$tmp/o.err")"
    fi
done
"$bin" -q --frobnicate "$load" 2>"$tmp/o.err"; rc=$?
[ $rc -eq 2 ] && grep -q "^usage: recip" "$tmp/o.err" && ! grep -q "did you mean" "$tmp/o.err" \
    && ok "(3) --frobnicate: exit 2, the usage" || fail "(3) --frobnicate: exit $rc: $(cat "$tmp/o.err")"

# (6) progress lines of a sliding run (the default deck, half a second)
"$bin" -o "$tmp/def" input/default.deck 2>"$tmp/def.err"; rc=$?
c1=$(grep '^recip: cycle 1:' "$tmp/def.err")
if [ $rc -eq 0 ] && echo "$c1" | grep -q 'change - (first cycle)$' && ! grep -qi 'nan' "$tmp/def.err" &&
   grep -Eq '^recip: cycle 2: .*change -?[0-9]' "$tmp/def.err"; then
    ok "(6) progress: '$c1', cycle 2 with a number"
else
    fail "(6) progress lines: exit $rc: $(grep cycle "$tmp/def.err")"
fi

# (8) the APPROACH summary header: viscoelastic (rate dependent) and elastic
appr() { printf '%s\n' "MATERIAL  $(printf '%10s' "$1")      0.49" 'INDENTER       100.0' 'ADHESION         2.0' \
             'APPROACH         0.5      -3.0       2.0       0.1' 'MESH             0.5     300.0      60.0' END; }
appr 0.1 >"$tmp/av.deck"; appr 1.0 >"$tmp/ae.deck"
one av; one ae
h1=$(sed -n 2p "$tmp/av/summary.dat" 2>/dev/null); h2=$(sed -n 2p "$tmp/ae/summary.dat" 2>/dev/null)
if [ "$(cat "$tmp/av.rc")" = 0 ] && echo "$h1" | grep -q 'at V_hat = 2 on the viscoelastic substrate.*rate dependent' &&
   ! echo "$h1" | grep -q '(E0)'; then
    ok "(8) viscoelastic APPROACH: '$h1'"
else
    fail "(8) viscoelastic APPROACH header: '$h1' (exit $(cat "$tmp/av.rc"))"
fi
[ "$(cat "$tmp/ae.rc")" = 0 ] && [ "$h2" = "# displacement-controlled approach and retraction (E0)" ] \
    && ok "(8) elastic APPROACH: '$h2'" || fail "(8) elastic APPROACH header: '$h2'"

# (9) write failures during the run: no table half written
notmp() { find "$1" -name '.*.tmp' | tr '\n' ' '; }
vtkfail() {  # vtkfail NAME STEP: $tmp/NAME.deck with OUTPUT VTK STEP
    mkdir -p "$tmp/$1/$(printf 'field-%06d.vtk' "$2")"
    one "$1"
    _rc=$(cat "$tmp/$1.rc")
    if [ "$_rc" = 3 ] && grep -Eq "cannot write the fields of step $2: .*field-0*$2\.vtk: Is a directory" "$tmp/$1.err" &&
       [ -z "$(notmp "$tmp/$1")" ] && [ ! -e "$tmp/$1/summary.dat" ]; then
        ok "(9) $1, VTK step $2 cannot be written: exit 3, no .tmp, no summary.dat: '$(head -n 1 "$tmp/$1.err")'"
    else
        fail "(9) $1, VTK step $2 cannot be written: exit $_rc, left: $(notmp "$tmp/$1") $(ls "$tmp/$1" | tr '\n' ' '): $(cat "$tmp/$1.err")"
    fi
}
{ head -n 3 "$load"; echo 'OUTPUT    VTK              0'; echo END; } >"$tmp/vload.deck"
{ appr 1.0 | grep -v '^END'; echo 'OUTPUT    VTK              4'; echo END; } >"$tmp/vappr.deck"
{ short_sliding; echo 'OUTPUT    VTK              3'; echo END; } >"$tmp/vslide.deck"
vtkfail vload 0
vtkfail vappr 4
vtkfail vslide 3
# a failed sliding step (MAXIT 12, no bisection, DSTEP 6: check_faults (2))
# whose checkpoint cannot be written
{ short_sliding | sed 's/^SLIDING .*/SLIDING          1.0      10.0         1       6.0/'
  printf '%-10s%10s%10s%10s%10s%10s\n' SOLVER SURFACE '' '' 12 0; echo END; } >"$tmp/ck.deck"
mkdir -p "$tmp/ck/checkpoint"
one ck
if [ "$(cat "$tmp/ck.rc")" = 3 ] && grep -q "cannot write the checkpoint: .*checkpoint: Is a directory" "$tmp/ck.err" &&
   grep -q "; no checkpoint written" "$tmp/ck.err" && [ -z "$(notmp "$tmp/ck")" ]; then
    ok "(9) a failed step whose checkpoint cannot be written: exit 3, said so, no .tmp"
else
    fail "(9) a failed step, checkpoint a folder: exit $(cat "$tmp/ck.rc"), left: $(notmp "$tmp/ck"): $(cat "$tmp/ck.err")"
fi
# (10) --echo and deck.echo show what ran where the deck says 0 (auto):
# the element size, width, depth, grading, fine zone, cutoff, steps and
# WTOL (from the accuracy target), run-in, as
# comments; the echo reads back as the same deck; the element size equals
# summary.dat's h_eps (to the 6 digits printed)
"$bin" --echo input/default.deck >"$tmp/e1.deck" 2>"$tmp/e1.err"
"$bin" --echo "$tmp/e1.deck" >"$tmp/e2.deck" 2>>"$tmp/e1.err"
if cmp -s "$tmp/e1.deck" "$tmp/e2.deck" &&
   grep -q '^\$ *MESH *H/EPS [0-9.]* (auto), WIDTH/EPS [0-9.]* (auto), DEPTH/EPS [0-9.]* (auto), GROWTH [0-9.]* (auto), FINE/EPS' "$tmp/e1.deck" &&
   grep -q '^\$ *ADHESION *CUTOFF/EPS 10 (auto)' "$tmp/e1.deck" &&
   grep -q '^\$ *SLIDING *DSTEP/EPS [0-9.]* (auto), WTOL 0.001 (auto)' "$tmp/e1.deck" &&
   grep -q '^\$ *RUNIN *TRAVEL/EPS [0-9.]* (auto' "$tmp/e1.deck"; then
    ok "(10) --echo shows the automatic values as comments and reads back as the same deck"
else
    fail "(10) --echo: automatic values missing, or the echo does not read back:"; tail -n 8 "$tmp/e1.deck"; cat "$tmp/e1.err"
fi
{ card MATERIAL 1.0 0.49; card INDENTER 100.0; card LOAD 0.012; card MESH 0 0 100; echo END; } >"$tmp/auto.deck"
one auto
h=$(sed -n 's/^\$ *MESH *H\/EPS \([0-9.]*\) (auto).*/\1/p' "$tmp/auto/deck.echo")
if awk -v a="$h" -v b="$(key "$tmp/auto" h_eps)" 'BEGIN { d = a / b - 1; exit !(a != "" && d < 5e-6 && d > -5e-6) }' &&
   grep -q '^\$ *MESH .*DEPTH/EPS 100 (set)' "$tmp/auto/deck.echo"; then
    ok "(10) deck.echo: H/EPS $h (auto) as run (h_eps $(key "$tmp/auto" h_eps)), DEPTH/EPS 100 (set)"
else
    fail "(10) deck.echo's H/EPS '$h' against h_eps $(key "$tmp/auto" h_eps), or DEPTH not (set):"; tail -n 5 "$tmp/auto/deck.echo"
fi
# (11) a run with VTK output writes fields.pvd, a ParaView collection that
# names every field file once, in time order, with the time and the
# indenter's axis of the file's own header
{ short_sliding; echo 'OUTPUT    VTK             10         1         3'; echo END; } >"$tmp/pvd.deck"
one pvd
nv=$(ls "$tmp/pvd"/field-*.vtk 2>/dev/null | wc -l)
if [ "$(cat "$tmp/pvd.rc")" = 0 ] && [ -f "$tmp/pvd/fields.pvd" ] &&
   awk -v dir="$tmp/pvd" -v nv="$nv" '
       /<VTKFile type="Collection"/ { open_ = 1 } /<\/VTKFile>/ { close_ = 1 }
       /<DataSet / { n++
           t = $0; sub(/.*timestep="/, "", t); sub(/".*/, "", t)
           c = $0; sub(/.*position_eps="/, "", c); sub(/".*/, "", c)
           f = $0; sub(/.*file="/, "", f); sub(/".*/, "", f)
           if (seen[f]++) bad = 1
           if (n > 1 && t + 0 < tp) bad = 1; tp = t + 0
           getline h1 < (dir "/" f); getline h2 < (dir "/" f); close(dir "/" f)
           want = sprintf("t/tau = %s, c/eps = %s ", t, c)
           if (index(h2, want) == 0) { bad = 1; print "pvd entry " f ": " want " not in its header: " h2 } }
       END { exit !(open_ && close_ && n == nv && n == 3 && !bad) }' "$tmp/pvd/fields.pvd"; then
    ok "(11) fields.pvd names the $nv field files once, in time order, with their headers' time and axis"
else
    fail "(11) fields.pvd (exit $(cat "$tmp/pvd.rc"), $nv field files):"; cat "$tmp/pvd/fields.pvd" 2>&1 | head -12
fi
exit $bad
