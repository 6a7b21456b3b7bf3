#!/bin/sh
# mesh.sh BIN [HMIN6] -- verification study 5: mesh convergence of the
# pull-off and of the contact length at mu_T = 1 and 6.08, and where
# lattice trapping appears.  Run from the repo root:
#     sh tools/verif/mesh.sh bin/recip            (about 20 min)
#     sh tools/verif/mesh.sh bin/recip 0.03125    (adds h = eps/32 at 6.08: + ~40 min)
# Elastic, nu = 0.49, R = 100 eps.  For each element size h = eps .. eps/16:
#  - APPROACH (mu_T = 1: cutoff 10, 0.5 -> -15 eps, DSTEP 0.05;
#    mu_T = 6.08: cutoff 3, FINE 100, -1 -> -30 eps, DSTEP 0.1):
#    pulloff_Fn_hat and the jump flags on the retraction (more than the one
#    jump-out = lattice trapping);
#  - static LOAD at F_hat = -0.0047 and 0.012 (the paper's loads): L_eps.
# Everything else (fine zone, depth, width) is the code's default, the same
# for every h.  Errors are relative to the finest mesh.  zone = 0.37
# mu_T^-1.5 sqrt(R eps): 3.70 eps at mu_T = 1, 0.247 eps at 6.08.
# Writes doc/data/mesh_mu1.dat, mesh_mu6.dat, mesh_curve_mu6.dat, doc/fig/mesh.png.
set -u
BIN=${1:-bin/recip}
# one BLAS thread per run unless told otherwise (dense solves of a few
# thousand unknowns; two runs may share the machine)
OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1}; export OPENBLAS_NUM_THREADS
HMIN6=${2:-0.0625}
. tools/verif/lib.sh
TMPV=$(mktemp -d); trap 'rm -rf "$TMPV"' EXIT
mkdir -p doc/data doc/fig
R=100

study() {   # study MU GC DMAX DMIN DSTEP FINE HLIST
    mu=$1 gc=$2 dmax=$3 dmin=$4 ds=$5 fine=$6; shift 6
    echo "# col: h_eps h/zone pulloff jumps_ret jump_in jump_out L(-0.0047) L(0.012) wall_s_approach wall_s_loads unknowns cpu_s_approach cpu_s_loads"
    for h in "$@"; do
        { card TITLE "mesh study mu_T $mu h $h"; card MATERIAL 1.0 0.49; card INDENTER $R
          card ADHESION "$mu" "$gc"; card APPROACH "$dmax" "$dmin" 1.0 "$ds"
          card MESH "$h" 0 0 1.15 "$fine"; echo END; } >"$TMPV/a.deck"
        runcached "$TMPV/a.deck" "$TMPV/a"
        [ "$rc" -eq 0 ] || { echo "mesh.sh: APPROACH failed (mu_T $mu h $h)" >&2; cat "$TMPV/a.err" >&2; exit 1; }
        ta=$secs; ca=$cpu
        if [ "$mu" = 6.08 ]; then
            awk -v h=$h '!/^#/ && $2 == -1 { print h, $3, $4, $5, $7 } END { print ""; print "" }' "$TMPV/a/approach.dat" >>"$TMPV/curves"
        fi
        jr=$(awk '!/^#/ && $2 == -1 && $7 == 1' "$TMPV/a/approach.dat" | wc -l)
        out="$(key "$TMPV/a" h_eps) $(key "$TMPV/a" pulloff_Fn_hat) $jr $(key "$TMPV/a" jump_in_delta) $(key "$TMPV/a" jump_out_delta)"
        tl=0; cl=0; ls=""
        for f in -0.0047 0.012; do
            { card TITLE "mesh study mu_T $mu h $h LOAD $f"; card MATERIAL 1.0 0.49; card INDENTER $R
              card ADHESION "$mu" "$gc"; card LOAD "$f"; card MESH "$h" 0 0 1.15 0; echo END; } >"$TMPV/l.deck"
            runcached "$TMPV/l.deck" "$TMPV/l"
            if [ "$rc" -eq 0 ]; then ls="$ls $(key "$TMPV/l" L_eps)"; else ls="$ls nan"; echo "mesh.sh: LOAD $f failed (mu_T $mu h $h): $(tail -1 "$TMPV/l.err")" >&2; fi
            tl=$(awk -v a=$tl -v b=$secs 'BEGIN { print a + b }')
            cl=$(awk -v a=$cl -v b=$cpu 'BEGIN { print a + b }')
            nun=$(key "$TMPV/l" unknowns)
        done
        set -- $out
        awk -v h=$1 -v mu=$mu -v R=$R -v p=$2 -v jr=$3 -v ji=$4 -v jo=$5 -v ls="$ls" -v ta=$ta -v tl=$tl -v n="$nun" -v ca=$ca -v cl=$cl 'BEGIN {
            split(ls, L, " "); z = 0.37 * mu^-1.5 * sqrt(R)
            printf "%.5f %.3f %.6e %d %s %s %s %s %s %s %s %s %s\n", h, h / z, p, jr, ji, jo, L[1], L[2], ta, tl, n, ca, cl }'
    done
}
# relative errors against the last (finest) row
relerr() {
    awk '/^#/ { print; next } { print; n++; line[n] = $0; p[n] = $3; l1[n] = $7; l2[n] = $8 }
         END { print "# errors relative to the finest mesh: col: h_eps h/zone err_pulloff err_L(-0.0047) err_L(0.012) jumps_ret"
               for (k = 1; k <= n; k++) { split(line[k], c, " ")
                   printf "#e %s %s %+.3e %+.3e %+.3e %s\n", c[1], c[2], p[k] / p[n] - 1, l1[k] / l1[n] - 1, l2[k] / l2[n] - 1, c[4] } }'
}
: >"$TMPV/curves"
{
echo "# recip verification: mesh convergence at mu_T = 1, cutoff 10 (tools/verif/mesh.sh)"
echo "# R/eps = $R, nu = 0.49, elastic; APPROACH 0.5 -> -15, DSTEP 0.05; LOAD at F_hat = -0.0047 and 0.012"
study 1.0 10.0 0.5 -15.0 0.05 0 1.0 0.5 0.25 0.125 0.0625
} | relerr >doc/data/mesh_mu1.dat
cat doc/data/mesh_mu1.dat
HL6="1.0 0.5 0.25 0.125 0.0625"
[ "$HMIN6" != 0.0625 ] && HL6="$HL6 $HMIN6"
{
echo "# recip verification: mesh convergence at mu_T = 6.08, cutoff 3 (tools/verif/mesh.sh)"
echo "# R/eps = $R, nu = 0.49, elastic; APPROACH -1 -> -30, DSTEP 0.1, FINE 100; LOAD at F_hat = -0.0047 and 0.012"
study 6.08 3.0 -1.0 -30.0 0.1 100.0 $HL6
} | relerr >doc/data/mesh_mu6.dat
cat doc/data/mesh_mu6.dat
{ echo "# mu_T = 6.08, cutoff 3: retraction branches; col: h_eps delta_eps Fn_hat L_eps jump (one block per h)"; cat "$TMPV/curves"; } >doc/data/mesh_curve_mu6.dat
gnuplot tools/verif/mesh.gp
