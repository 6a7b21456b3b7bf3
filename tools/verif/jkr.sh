#!/bin/sh
# jkr.sh BIN [quick] -- verification study 2: pull-off and contact half-width
# against 2D JKR as mu_T grows, and the effect of the cutoff there.
# Run from the repo root:
#     sh tools/verif/jkr.sh bin/recip          (all runs: about 40 min of CPU)
#     sh tools/verif/jkr.sh bin/recip quick    (without mu_T = 6.08 at cutoff
#                                               10: ~20 min)
# References (doc/theory.md sec. 10): 2D JKR F = pi a^2/(4R) - sqrt(2 pi dgamma a),
# pull-off F_hat_c = -1.7437 mu_T (eps/R).  The cutoff gc: the code's law is
# LJ times a smooth step from 1 at 0.8 gc to 0 at gc (doc/theory.md sec. 2),
# whose work of adhesion is w(gc) < dgamma; in the JKR limit the pull-off
# scales with w^(2/3), so the cut law's JKR value is F_c (w(gc)/dgamma)^(2/3)
# (column F_jkr_cut; w by Simpson's rule).  lj2d (tools/verif/lj2d.c): the
# same tapered law on an elastic half-space, same cutoff and element size,
# independent discretization.  md2d: 2D Maugis-Dugdale, no cutoff.
# APPROACH decks: elastic, nu = 0.49, R = 100 eps; the MESH card is explicit:
# h = min(eps/4, zone/4) (zone = 0.37 mu^-1.5 sqrt(R eps)); FINE/EPS set
# where given.  mu_T = 6.08 at cutoff 10: DSTEP 0.5 (at 0.2 the run takes
# > 15 min of CPU; the sampling error of the peak is < 1e-4; at this step
# the plain Newton fails from the last state on most retraction steps, so
# jumps_ret counts those, not lattice trapping).  mu_T = 10 is not run:
# at h = zone/2 = 0.0585, cutoff 3, DSTEP 0.5, DMIN -50, FINE 110 it did not
# finish in 15 min of CPU (recip f794bfd-dirty).
# Half-width against load (cutoff 10, all mu_T): at the loads
# F_hat = (mu_T/4) (-0.06, -0.04, -0.02, 0, 0.012), i.e. the same fractions
# -0.860 .. +0.172 of |F_jkr| at every mu_T: L/2 from static LOAD decks
# (same MESH card as the APPROACH row, FINE auto) where listed in LOADRUN,
# and from the retraction branch of the APPROACH run (in contact, before the
# most tensile force; interpolated linearly in F) where it reaches the load
# (the jump flags are not used: at DSTEP 0.5 most steps carry one); against the 2D JKR
# half-width of the stable branch and lj2d (run where the list says yes).
# Writes doc/data/jkr_pulloff.dat, jkr_load.dat, jkr_load_mu4.dat,
# jkr_curve_mu4.dat, jkr_md_mu4.dat, doc/fig/jkr.png.
set -u
BIN=${1:-bin/recip}
QUICK=${2:-}
# one BLAS thread per run unless told otherwise (dense solves of a few
# thousand unknowns; two runs may share the machine)
OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1}; export OPENBLAS_NUM_THREADS
. tools/verif/lib.sh
verif_setup
# w(gc)/dgamma of the tapered law: 1 + phi(0.8 gc)/dgamma + int_{0.8gc}^{gc} (8/3)(g^-3 - g^-9) S(g) dg
wcut() {
    awk -v gc="$1" 'BEGIN { g0 = 0.8 * gc; n = 2000; d = (gc - g0) / n; s = 0
        for (k = 0; k <= n; k++) { g = g0 + k * d; t = (g - g0) / (gc - g0); st = 1 - t * t * (3 - 2 * t)
            f = 8 / 3 * (g^-3 - g^-9) * st; s += (k == 0 || k == n ? 1 : (k % 2 ? 4 : 2)) * f }
        printf "%.10f\n", 1 - 8 / 3 * (g0^-2 / 2 - g0^-8 / 8) + s * d / 3 }'
}
loads_of() { awk -v mu="$1" 'BEGIN { n = split("-0.06 -0.04 -0.02 0.0 0.012", f, " "); for (k = 1; k <= n; k++) printf "%s%.6g", (k > 1 ? " " : ""), f[k] * mu / 4 }'; }
# static LOAD decks for the half-width table: mu_T and the loads (as fractions index 1..5)
LOADRUN="1.0:1,2,3,4,5 2.0:1,2,3,4,5 4.0:1,2,3,4,5"
: >"$TMPV/hw"

{
echo "# recip verification: pull-off against 2D JKR (tools/verif/jkr.sh)"
echo "# R/eps = $R, nu = 0.49, elastic; F as F_hat = F/(E0* R); zone = 0.37 mu^-1.5 sqrt(R eps)"
echo "# decks: APPROACH DMAX DMIN 1.0 DSTEP; MESH h 0 0 1.15 FINE (h = min(eps/4, zone/4), mu_T = 10: zone/2); columns dmax dmin dstep fine"
echo "# F_jkr = -1.7437 mu/R; F_jkr_cut = F_jkr (w(gc)/dgamma)^(2/3), w of the tapered law; F_lj2d: same law, gc and h (nan: not run)"
echo "# jumps_ret: jump flags on the retraction (1 = the jump-out alone)"
echo "# col: mu_T cutoff h_eps h/zone pulloff F_jkr code/F_jkr F_jkr_cut code/F_jkr_cut F_md code/F_md F_lj2d code/F_lj2d-1 jump_in jump_out jumps_ret dstep unknowns G_columns wall_s cpu_s dmax dmin fine"
# mu gc h dstep dmax dmin fine oracle
while read -r mu gc h ds dmax dmin fine orc long; do
    [ "$long" = long ] && [ "$QUICK" = quick ] && continue
    { card TITLE "JKR study mu_T = $mu cutoff $gc"; card MATERIAL 1.0 0.49; card INDENTER $R
      card ADHESION "$mu" "$gc"; card APPROACH "$dmax" "$dmin" 1.0 "$ds"
      card MESH "$h" 0 0 1.15 "$fine"; echo END; } >"$TMPV/j.deck"
    runcached "$TMPV/j.deck" "$TMPV/j"
    [ "$rc" -eq 0 ] || { echo "jkr.sh: run failed (mu_T $mu cutoff $gc)" >&2; cat "$TMPV/j.err" >&2; exit 1; }
    [ "$mu" = 4.0 ] && [ "$gc" = 10.0 ] && cp "$TMPV/j/approach.dat" "$TMPV/app4.dat"
    p=$(key "$TMPV/j" pulloff_Fn_hat); hh=$(key "$TMPV/j" h_eps)
    jo=$(key "$TMPV/j" jump_out_delta)
    if [ "$jo" = nan ]; then
        if awk '!/^#/ { f = $4; L = $5 } END { exit !(L == 0 && f > -1e-3) }' "$TMPV/j/approach.dat"; then
            echo "jkr.sh: note: mu_T $mu cutoff $gc: the retraction separated but no jump-out was flagged (jump_out_delta nan)" >&2
        else
            echo "jkr.sh: warning: no jump-out at mu_T $mu (DMIN $dmin): the pull-off may not have been reached" >&2
        fi
    fi
    jr=$(awk '!/^#/ && $2 == -1 && $7 == 1' "$TMPV/j/approach.dat" | wc -l)
    fl=nan
    LD=$(loads_of "$mu")
    if [ "$orc" = yes ]; then
        if [ "$gc" = 10.0 ]; then "$TMPV/lj2d" "$mu" $R "$hh" "$gc" $LD >"$TMPV/orc"; else "$TMPV/lj2d" "$mu" $R "$hh" "$gc" >"$TMPV/orc"; fi
        fl=$(awk '$1 == "pulloff" { print $2 }' "$TMPV/orc")
    else
        : >"$TMPV/orc"
    fi
    fm=$("$TMPV/md2d" pulloff "$mu" $R | awk '{ print $3 }')
    wf=$(wcut "$gc")
    awk -v mu=$mu -v gc=$gc -v h=$hh -v p=$p -v fm=$fm -v fl=$fl -v ji="$(key "$TMPV/j" jump_in_delta)" -v jo=$jo -v jr=$jr \
        -v ds=$ds -v n="$(key "$TMPV/j" unknowns)" -v G="$(key "$TMPV/j" G_columns)" -v t="$secs $cpu" -v R=$R -v wf=$wf \
        -v dk="$dmax $dmin $fine" 'BEGIN {
        z = 0.37 * mu^-1.5 * sqrt(R); fj = -1.7437 * mu / R
        fc = fj * wf^(2 / 3)
        printf "%s %s %.5f %.3f %.6e %.6e %.4f %.6e %.4f %.6e %.4f %s %s %s %s %d %s %s %s %s %s\n",
            mu, gc, h, h / z, p, fj, p / fj, fc, p / fc, fm, p / fm, fl, (fl == "nan" ? "nan" : sprintf("%+.2e", p / fl - 1)), ji, jo, jr, ds, n, G, t, dk }'
    # the half-width table: retraction branch, static LOAD decks, lj2d
    if [ "$gc" = 10.0 ]; then
        idx=$(echo "$LOADRUN" | tr ' ' '\n' | awk -F: -v mu=$mu '$1 == mu { print $2 }')
        k=0
        for f in $LD; do
            k=$((k + 1))
            lb=$(awk -v f=$f '!/^#/ && $2 == -1 { if (done) next
                     if ($5 <= 0 || (n && $4 > F)) { done = 1; next }
                     if (n && F >= f && $4 <= f) { printf "%.5f\n", (L + ($5 - L) * (f - F) / ($4 - F)) / 2; done = 1 }
                     n++; F = $4; L = $5 }' "$TMPV/j/approach.dat")
            [ -n "$lb" ] || lb=nan
            ls=nan; fo=nan; tl="- -"
            if echo ",$idx," | grep -q ",$k,"; then
                { card TITLE "JKR study mu_T $mu LOAD $f"; card MATERIAL 1.0 0.49; card INDENTER $R
                  card ADHESION "$mu" "$gc"; card LOAD "$f"; card MESH "$h" 0 0 1.15 0; echo END; } >"$TMPV/l.deck"
                runcached "$TMPV/l.deck" "$TMPV/l"
                if [ "$rc" -eq 0 ]; then
                    ls=$(key "$TMPV/l" L_eps | awk '{ printf "%.5f", $1 / 2 }'); fo=$(key "$TMPV/l" Fn_hat); tl="$secs $cpu"
                else
                    echo "jkr.sh: LOAD $f failed (mu_T $mu): $(tail -1 "$TMPV/l.err")" >&2
                fi
            fi
            lo=$(awk -v f=$f '$1 == "load" { d = $2 - f; if (d < 0) d = -d; if (d < 1e-9) printf "%.5f\n", $3 / 2 }' "$TMPV/orc")
            [ -n "$lo" ] || lo=nan
            echo "$mu $f $hh $ls $lb $lo $fo $tl" >>"$TMPV/hw"
        done
    fi
done <<'LIST'
1.0 10.0 0.25 0.05 0.5 -15.0 0 yes
2.0 10.0 0.25 0.05 0.5 -15.0 0 yes
4.0 3.0 0.115625 0.1 -1.0 -25.0 80.0 yes
4.0 5.0 0.115625 0.1 -1.0 -25.0 80.0 no
4.0 10.0 0.115625 0.1 1.0 -25.0 80.0 yes
4.0 20.0 0.115625 0.1 -1.0 -25.0 90.0 no
6.08 3.0 0.0617 0.1 -1.0 -30.0 100.0 no
6.08 10.0 0.0617 0.5 -1.0 -30.0 100.0 no long
LIST
} >doc/data/jkr_pulloff.dat
cat doc/data/jkr_pulloff.dat

# contact half-width against load, every mu_T at cutoff 10
{
echo "# recip verification: contact half-width against 2D JKR, cutoff 10 (tools/verif/jkr.sh)"
echo "# R/eps = $R, nu = 0.49, elastic; loads F_hat = (mu_T/4) (-0.06, -0.04, -0.02, 0, 0.012) = (-0.860 .. +0.172) |F_jkr|"
echo "# L2_load: L_eps/2 of a static LOAD deck (MESH h 0 0 1.15 0); L2_branch: L_eps/2 on the retraction branch of the"
echo "# APPROACH row of jkr_pulloff.dat (same h; interpolated linearly in F between steps; nan: not reached)"
echo "# a_jkr: 2D JKR half-width on the stable branch; code = L2_load if run, else L2_branch; L2_lj2d: lj2d, same law and h"
echo "# col: mu_T Fn_hat F/|F_jkr| h_eps a_jkr L2_load L2_branch code/a_jkr L2_lj2d code/lj2d-1 Fn_hat_out wall_s cpu_s"
awk -v R=$R '{ mu = $1; f = $2; pi = atan2(0, -1); dg = mu^1.5 / sqrt(R); F = f * R
    lo_ = (2 * R * R * dg / pi)^(1 / 3); hi = 4 * lo_ + 200
    for (k = 0; k < 200; k++) { a = (lo_ + hi) / 2; if (pi * a * a / (4 * R) - sqrt(2 * pi * dg * a) < F) lo_ = a; else hi = a }
    c = ($4 != "nan") ? $4 : $5
    r = (c == "nan") ? "nan" : sprintf("%.4f", c / a)
    rl = (c == "nan" || $6 == "nan") ? "nan" : sprintf("%+.2e", c / $6 - 1)
    printf "%s %s %+.3f %.5f %.5f %s %s %s %s %s %s %s %s\n", mu, f, f / (1.7437 * mu / R), $3, a, $4, $5, r, $6, rl, $7, $8, $9 }' "$TMPV/hw"
} >doc/data/jkr_load.dat
cat doc/data/jkr_load.dat
# the mu_T = 4 rows in the older format (the plot's points)
{
echo "# recip verification: contact half-width against load, mu_T = 4, cutoff 10, static LOAD decks (tools/verif/jkr.sh)"
echo "# MESH 0.115625 0 0 1.15 0; a_jkr: 2D JKR half-width on the stable branch; L_lj2d: lj2d at the same loads, same law and h"
echo "# col: Fn_hat L_eps/2 a_jkr code/a_jkr-1 L_lj2d/2 code/lj2d-1 Fn_hat_out wall_s cpu_s"
awk '!/^#/ && $1 == 4.0 { printf "%s %s %s %+.4f %s %s %s %s %s\n", $2, $6, $5, $6 / $5 - 1, $9, $10, $11, $12, $13 }' doc/data/jkr_load.dat
} >doc/data/jkr_load_mu4.dat
cat doc/data/jkr_load_mu4.dat
awk '/^#/ { next } $2 == -1 && $5 > 0 && $7 == 0 { print $4, $5 / 2, $3 }' "$TMPV/app4.dat" |
    awk 'BEGIN { print "# mu_T = 4, cutoff 10: retraction branch of the APPROACH run (stable states)"; print "# col: Fn_hat L_eps/2 delta_eps" } { print }' >doc/data/jkr_curve_mu4.dat
"$TMPV/md2d" curve 4 $R 60 240 | awk 'BEGIN { print "# mu_T = 4: md2d curve; col: a c F_md F_jkr (F as F_hat)" } { print }' >doc/data/jkr_md_mu4.dat
gnuplot tools/verif/jkr.gp
