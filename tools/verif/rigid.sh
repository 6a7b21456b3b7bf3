#!/bin/sh
# rigid.sh BIN -- verification study 3: the rigid limit at small mu_T.
# Run from the repo root:  sh tools/verif/rigid.sh bin/recip
# APPROACH decks (elastic, nu = 0.49, R = 100 eps, DMAX 0.3, DMIN -4,
# DSTEP 0.01, MESH 0.25: h = eps/4, the rest default) at mu_T = 0.05, 0.1,
# 0.2 with the cutoff 30 eps, and at mu_T = 0.1 with the cutoff 3 .. 30.
# References:
#  - the rigid cylinder, F_hat = -2.4661 mu_T^1.5 (eps/R) (doc/theory.md
#    sec. 10), and the same with the code's tapered cutoff (tools/verif/rigid.awk);
#  - lj2d (tools/verif/lj2d.c): the same law on an elastic half-space, same
#    cutoff, an independent discretization, h = eps/4 (the elastic correction);
#  - md2d: the 2D Maugis-Dugdale value (doc/theory.md sec. 10).
# The DSTEP of 0.01 bounds the sampling error of the peak of F(delta) to
# about 2e-4 (rigid F'' / F = -17.5 per eps^2).
# Writes doc/data/rigid_pulloff.dat, rigid_cutoff.dat, doc/fig/rigid.png.
set -u
BIN=${1:-bin/recip}
# one BLAS thread per run unless told otherwise (dense solves of a few
# thousand unknowns; two runs may share the machine)
OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1}; export OPENBLAS_NUM_THREADS
. tools/verif/lib.sh
verif_setup

rigid_run() {   # rigid_run MU GC -> $pull $secs $jout
    { card TITLE "rigid limit mu_T = $1, cutoff $2"; card MATERIAL 1.0 0.49; card INDENTER $R
      card ADHESION "$1" "$2"; card APPROACH 0.3 -4.0 1.0 0.01; card MESH 0.25; echo END; } >"$TMPV/r.deck"
    runcached "$TMPV/r.deck" "$TMPV/r"
    [ "$rc" -eq 0 ] || { echo "rigid.sh: run failed (mu_T $1, cutoff $2)" >&2; cat "$TMPV/r.err" >&2; exit 1; }
    pull=$(key "$TMPV/r" pulloff_Fn_hat); jout=$(key "$TMPV/r" jump_out_delta); hh=$(key "$TMPV/r" h_eps)
    # the peak must have been passed: F at DMIN well below the pull-off
    awk -v p="$pull" '!/^#/ { f = $4 } END { if (!(f > 0.2 * p)) { print "rigid.sh: retraction did not pass the peak" > "/dev/stderr"; exit 1 } }' "$TMPV/r/approach.dat" || exit 1
}
rig() { awk -v gc="$1" -f tools/verif/rigid.awk | awk '{ print $1 }'; }
RIG0=$(rig 0)

{
echo "# recip verification: rigid limit of the pull-off (tools/verif/rigid.sh)"
echo "# R/eps = $R, nu = 0.49, elastic, APPROACH 0.3 -> -4 eps, DSTEP 0.01, MESH 0.25 (h = eps/4, the rest default)"
echo "# F_rig(gc): rigid cylinder, LJ tapered to 0 between 0.8 gc and gc as in recip (rigid.awk); F_rig(inf) = $RIG0 mu^1.5 /R"
echo "# F_lj2d: the same law on an elastic half-space (lj2d.c, h = 0.25, same cutoff); F_md: 2D Maugis-Dugdale (no cutoff)"
echo "# col: mu_T cutoff h_eps pulloff_Fn_hat F_rig(inf) F_rig(gc) code/F_rig(gc) F_lj2d code/F_lj2d-1 F_md code/F_md-1 wall_s cpu_s"
for mu in 0.05 0.1 0.2; do
    rigid_run $mu 30.0
    rgc=$(rig 30)
    set -- $("$TMPV/lj2d" $mu $R 0.25 30.0); flj=$2
    fmd=$("$TMPV/md2d" pulloff $mu $R | awk '{ print $3 }')
    awk -v mu=$mu -v h=$hh -v p=$pull -v r0=$RIG0 -v rg=$rgc -v fl=$flj -v fm=$fmd -v t="$secs $cpu" -v R=$R 'BEGIN {
        s = mu^1.5 / R
        printf "%s 30 %.4f %.6e %.6e %.6e %.5f %.6e %+.2e %.6e %+.3e %s\n", mu, h, p, r0 * s, rg * s, p / (rg * s), fl, p / fl - 1, fm, p / fm - 1, t }'
done
} >"$TMPV/pull.dat"
# extrapolation to mu -> 0: code/F_rig(gc) = 1 - k mu^1.5, least squares through (0.05, 0.1)
awk '!/^#/ { n++; x[n] = $1^1.5; y[n] = $7 } END {
    b = (y[2] - y[1]) / (x[2] - x[1]); a = y[1] - b * x[1]
    printf "# linear in mu^1.5 through mu = 0.05, 0.1: code/F_rig(gc) -> %.5f at mu_T -> 0 (slope %.3f)\n", a, b }' "$TMPV/pull.dat" >"$TMPV/extra"
cat "$TMPV/pull.dat" "$TMPV/extra" >doc/data/rigid_pulloff.dat

ref30=$(awk '!/^#/ && $1 == 0.1 { print $4 }' doc/data/rigid_pulloff.dat)
r30=$(rig 30)
{
echo "# recip verification: effect of the cutoff on the pull-off at mu_T = 0.1 (tools/verif/rigid.sh)"
echo "# dF = F(gc)/F(30) - 1; rigid model: the same ratio for a rigid cylinder with the tapered cutoff (rigid.awk);"
echo "# formulas: -0.805 gc^-2.5, the g^-3 tail lost to the taper on a rigid cylinder (0.612 for a sharp drop at gc,"
echo "# (16/15) sqrt2 / 2.4661; the taper from 0.8 gc multiplies it by 1.316), and -1.2 gc^-2.5 (doc/theory.md sec. 2)"
echo "# col: cutoff pulloff_Fn_hat dF_code dF_rigid -0.805gc^-2.5 -1.2gc^-2.5 wall_s cpu_s"
for gc in 3.0 5.0 10.0 20.0; do
    rigid_run 0.1 $gc
    rg=$(rig $gc)
    awk -v gc=$gc -v p=$pull -v p30=$ref30 -v rg=$rg -v r30=$r30 -v t="$secs $cpu" 'BEGIN {
        printf "%s %.6e %+.4e %+.4e %+.4e %+.4e %s\n", gc, p, p / p30 - 1, rg / r30 - 1, -0.805 * (gc^-2.5 - 30^-2.5), -1.2 * (gc^-2.5 - 30^-2.5), t }'
done
echo "30.0 $ref30 0 0 0 0 - -"
} >doc/data/rigid_cutoff.dat
cat doc/data/rigid_pulloff.dat doc/data/rigid_cutoff.dat
gnuplot tools/verif/rigid.gp
