#!/bin/sh
# check_paths.sh BIN -- the SURFACE and FULL paths solve the same discrete
# equations.  Objective: on small scenes (adhesive static load at mu_T = 1,
# adhesive approach-retraction, non-adhesive Hertz, a short viscoelastic
# sliding run with one cycle) the two paths give the same tables to a
# relative 1e-8 (absolute 1e-10), and the VTK field of the sliding run
# (which the surface path rebuilds from its surface history) to its 9
# printed digits.
# visco-approach: a rate-dependent approach at V_hat = 0.01 (steps of 10
# tau) on a viscoelastic substrate, through the jump-in: a path that lost
# the contact there (a diverged Newton whose NaN state passed the
# convergence test would give F_n = L = 0 to the end, exit 0) differs
# from the other.  The
# retraction stops at -4.5 eps, short of the jump-out at -5.2: near that
# fold the two paths' Newton iterations, each converged, can land on the
# two nearby roots of the same equations (contact 5.7 eps long against
# 0.26 with the quadratic history), so there they would differ by branch,
# not by equations.
# The error estimate is off (ACCURACY field 4): its companions' pull-off
# next to the jump-out is sampled, and which samples bracket it can differ
# in the last bits between the paths (0.001 against 0.00085 under SkylakeX
# kernels); the check is of the two paths' equations, check_accuracy that
# of the estimate.
. tests/lib.sh
deck() {   # deck NAME CARDS...: write $tmp/NAME.deck
    name=$1; shift
    { for c in "$@"; do printf '%s\n' "$c"; done
      printf '%-10s%10s%10s%10s%10s\n' ACCURACY 1E-2 '' '' OFF; echo END; } >"$tmp/$name.deck"
}
M='MATERIAL         1.0      0.49'
I='INDENTER       100.0'
G='MESH             0.5     300.0     100.0'
deck adh-load "$M" "$I" 'ADHESION         1.0' 'LOAD         -0.0047' "$G"
deck adh-approach "$M" "$I" 'ADHESION         2.0' 'APPROACH         0.5     -10.0       1.0      0.25' "$G"
deck hertz "$M" "$I" 'LOAD           0.012' "$G"
deck sliding 'MATERIAL         0.1      0.49' "$I" 'ADHESION         1.0       5.0' \
    'LOAD         -0.0047' 'SLIDING          1.0      10.0         1       0.5' \
    'RUNIN           20.0      FULL' 'OUTPUT           VTK        30' \
    'MESH             0.5     300.0      60.0'
deck visco-approach 'MATERIAL         0.1      0.49' "$I" 'ADHESION         2.0' \
    'APPROACH         0.5      -4.5      0.01       0.1' 'MESH             0.5     300.0     100.0'
for name in adh-load adh-approach hertz sliding visco-approach; do
    for path in SURFACE FULL; do
        { grep -v '^END' "$tmp/$name.deck"
          printf '%-10s%10s%10s%10s\n' SOLVER "$path" 1e-13 1e-12
          echo END; } >"$tmp/$name-$path.deck"
        "$bin" -q -o "$tmp/$name-$path" "$tmp/$name-$path.deck" || { echo "FAIL $name $path: run failed"; bad=1; }
    done
    for t in summary.dat profile.dat approach.dat history.dat cycles.dat field-000030.vtk; do
        [ -f "$tmp/$name-SURFACE/$t" ] || continue
        # solver counters (iterations, factorizations) measure the path taken
        counters='^(#|newton_iters|dense_lu|gmres_solves|gmres_iters|G_columns|G_cached|steps|step_cuts)'
        grep -Ev "$counters" "$tmp/$name-SURFACE/$t" >"$tmp/a"
        grep -Ev "$counters" "$tmp/$name-FULL/$t" >"$tmp/b"
        # approach.dat cols 7-8 (jump flag, Newton iterations) and history.dat
        # col 12 (iterations) describe the solver's path, not the solution:
        # at a marginal fold on this coarse mesh one path's plain Newton can
        # fail where the other's succeeds, both ending in the same state
        x=""; [ "$t" = approach.dat ] && x="-X 1:7-8 -X 2:7-8"
        [ "$t" = history.dat ] && x="-X 1:12 -X 2:12"
        # the VTK fields are printed with 9 digits: the surface path rebuilds
        # them from its surface history (u, stress, dissipation density)
        [ "$t" = field-000030.vtk ] && x="-r 1e-6 -a 1e-9"
        # shellcheck disable=SC2086
        if numdiff -q -r 1e-8 -a 1e-10 $x "$tmp/a" "$tmp/b" >/dev/null; then
            echo "ok   $name/$t: SURFACE = FULL (-r 1e-8 -a 1e-10)"
        else
            # shellcheck disable=SC2086
            echo "FAIL $name/$t:"; numdiff -S -r 1e-8 -a 1e-10 $x "$tmp/a" "$tmp/b" | tail -4; bad=1
        fi
    done
done
exit $bad
