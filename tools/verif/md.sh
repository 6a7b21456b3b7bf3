#!/bin/sh
# md.sh BIN -- verification study 4: pull-off across mu_T = 0.1 .. 10
# against the 2D Maugis-Dugdale model (Baney & Hui 1997; doc/theory.md
# sec. 10, s0 = sigma_max, lambda = 1.026 mu_T) and against lj2d, an
# independent LJ solver on an elastic half-space (tools/verif/lj2d.c).
# Run from the repo root:  sh tools/verif/md.sh bin/recip
# First checks the MD equations in their limits (md2d limits), then runs
# APPROACH decks (elastic, nu = 0.49, R = 100 eps, MESH h = min(eps/4,
# zone/4), zone = 0.37 mu_T^-1.5 sqrt(R eps), the rest default) at
# mu_T = 0.1 .. 4; mu_T = 6.08 and 10 are taken from doc/data/jkr_pulloff.dat
# (tools/verif/jkr.sh; they take most of that study's time).
# Cutoff: 20 eps up to mu_T = 2, 10 eps at 3 and 4 (the tail then changes
# the pull-off by < 0.5%, see doc/verification.md); lj2d uses the same.
# Writes doc/data/md_limits.txt, md_pulloff.dat, md_curve.dat, doc/fig/md.png.
set -u
BIN=${1:-bin/recip}
# one BLAS thread per run unless told otherwise (dense solves of a few
# thousand unknowns; two runs may share the machine)
OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1}; export OPENBLAS_NUM_THREADS
. tools/verif/lib.sh
verif_setup
"$TMPV/md2d" limits $R >doc/data/md_limits.txt
cat doc/data/md_limits.txt
# the continuous MD and JKR curves of F/F_jkr against mu_T
awk 'BEGIN { for (k = 0; k <= 120; k++) printf "%.6g\n", 10^(-1.3 + 2.4 * k / 120) }' | while read -r mu; do
    "$TMPV/md2d" pulloff "$mu" $R
done | awk 'BEGIN { print "# mu_T lambda F_md F_jkr F_rigLJ F_md/F_jkr (md2d pulloff, R = 100)" }
            { printf "%s %s %s %s %s %.6f\n", $1, $2, $3, $6, $7, $3 / $6 }' >doc/data/md_curve.dat

{
echo "# recip verification: pull-off against 2D Maugis-Dugdale and lj2d (tools/verif/md.sh)"
echo "# R/eps = $R, nu = 0.49, elastic, MESH h (h = min(eps/4, zone/4), the rest default); F as F_hat = F/(E0* R)"
echo "# lj2d: the same tapered LJ law, cutoff and h; rows tagged jkr.sh: from doc/data/jkr_pulloff.dat"
echo "# col: mu_T lambda cutoff h_eps pulloff F_md F_lj2d code/F_md-1 code/F_lj2d-1 F_jkr code/F_jkr jumps_ret wall_s cpu_s"
# mu gc dstep dmax dmin
while read -r mu gc ds dmax dmin; do
    h=$(awk -v mu=$mu -v R=$R 'BEGIN { z = 0.37 * mu^-1.5 * sqrt(R) / 4; printf "%.6g", (z < 0.25 ? z : 0.25) }')
    { card TITLE "MD study mu_T = $mu"; card MATERIAL 1.0 0.49; card INDENTER $R
      card ADHESION "$mu" "$gc"; card APPROACH "$dmax" "$dmin" 1.0 "$ds"; card MESH "$h"; echo END; } >"$TMPV/m.deck"
    runcached "$TMPV/m.deck" "$TMPV/m"
    [ "$rc" -eq 0 ] || { echo "md.sh: run failed (mu_T $mu)" >&2; cat "$TMPV/m.err" >&2; exit 1; }
    p=$(key "$TMPV/m" pulloff_Fn_hat); hh=$(key "$TMPV/m" h_eps)
    jr=$(awk '!/^#/ && $2 == -1 && $7 == 1' "$TMPV/m/approach.dat" | wc -l)
    set -- $("$TMPV/lj2d" "$mu" $R "$hh" "$gc"); fl=$2
    set -- $("$TMPV/md2d" pulloff "$mu" $R)
    awk -v mu=$mu -v lam=$2 -v gc=$gc -v h=$hh -v p=$p -v fm=$3 -v fl=$fl -v fj=$6 -v jr=$jr -v t="$secs $cpu" 'BEGIN {
        printf "%s %.4f %s %.4f %.6e %.6e %.6e %+.4f %+.2e %.6e %.4f %d %s\n", mu, lam, gc, h, p, fm, fl, p / fm - 1, p / fl - 1, fj, p / fj, jr, t }'
done <<'LIST'
0.1 20.0 0.01 0.3 -4.0
0.2 20.0 0.01 0.3 -4.0
0.3 20.0 0.01 0.3 -5.0
0.5 20.0 0.02 0.5 -6.0
0.7 20.0 0.02 0.5 -8.0
1.0 20.0 0.05 0.5 -10.0
1.5 20.0 0.05 0.5 -12.0
2.0 20.0 0.05 0.5 -15.0
3.0 10.0 0.05 -1.0 -20.0
4.0 10.0 0.1 -1.0 -25.0
LIST
# mu = 6.08, 10 from study 2 (code only, lj2d there where it was run)
if [ -f doc/data/jkr_pulloff.dat ]; then
    # the row with the largest cutoff at each mu_T
    awk '!/^#/ && ($1 == 6.08 || $1 == 10) && (!($1 in gc) || $2 > gc[$1]) { gc[$1] = $2; r[$1] = $1 " " $2 " " $3 " " $5 }
         END { for (m in r) print r[m] }' doc/data/jkr_pulloff.dat | sort -g |
    while read -r mu gc hh p; do
        set -- $("$TMPV/md2d" pulloff "$mu" $R)
        awk -v mu=$mu -v lam=$2 -v gc=$gc -v h=$hh -v p=$p -v fm=$3 -v fj=$6 'BEGIN {
            printf "%s %.4f %s %.4f %.6e %.6e nan %+.4f nan %.6e %.4f - jkr.sh -\n", mu, lam, gc, h, p, fm, p / fm - 1, fj, p / fj }'
    done
fi
} >doc/data/md_pulloff.dat
cat doc/data/md_pulloff.dat
gnuplot tools/verif/md.gp
