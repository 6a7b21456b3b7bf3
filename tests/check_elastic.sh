#!/bin/sh
# check_elastic.sh BIN -- elastic limits of reciprocating viscoelastic sliding.
#
# Objective: at V_hat -> 0 the standard linear solid (E0/Einf = 0.1,
# nu = 0.49) is relaxed and at V_hat -> infinity it is glassy; in both
# limits the sliding contact must be the static elastic contact of the same
# load on a substrate of the relaxed modulus E0 or of the glassy modulus
# Einf (Hertz in both limits, doc/theory.md sec. 10), and the energy
# dissipated per cycle must vanish (the paper's Fig. 6; doc/theory.md
# sec. 10, elastic limits).
#
# References: static LOAD decks (no SLIDING) on an elastic substrate,
# E0/EINF = 1, on the same mesh (MESH cards equal: H, WIDTH, DEPTH, FINE).
#   slow: the static deck at the same F_hat and mu_T (the code's unit is the
#         relaxed E0*, so nothing is scaled).
#   fast: the glassy substrate is Einf* = 10 E0*.  The static deck
#         normalizes by its own modulus, so an elastic substrate of modulus
#         Einf* under the same physical load F, radius R, surface energy
#         dgamma and range eps is the deck with
#           F_hat' = F/(Einf* R) = F_hat (E0/Einf) = F_hat/10,
#           mu_T'  = (R dgamma^2/(Einf*^2 eps^3))^(1/3) = mu_T (E0/Einf)^(2/3)
#                  = mu_T 10^(-2/3) = 0.2154435 mu_T,
#         and its pressures in its unit Einf* convert back by
#           p/E0* = (p/Einf*) (Einf/E0) = 10 pmax_E0s(static deck);
#         lengths are in eps in both decks, so L/eps compares as it is
#         (p/sigma_max too: sigma_max depends on dgamma and eps only).
# Compared: the sliding run's summary L_eps and pmax_E0s (the state at the
# end of the last cycle, at the top of the stroke) with the static run's.
# W_hat at both ends must be below 1% of its peak over speed, the largest of
# W_hat at V_hat = 0.3, 1, 3 (the peak is near V_hat = 1 for these scenes:
# doc/verification-sliding.md).
#
# Scenes: R = 100 eps, stroke 60 eps, NCYCLES 2, RUNIN 120 eps (so that the
# mesh, whose fine zone covers the track, is the same at every speed), and
#   adhesive:     mu_T = 1, F_hat = -0.0047; MESH 0.5 1000 400 - 150
#                 glassy static: mu_T' = 0.2154435, F_hat' = -0.00047
#   non-adhesive: F_hat = 0.012;   MESH 0.125 700 250 - 100
#                 glassy static: F_hat' = 0.0012
# at V_hat = 1e-3 (slow; relaxation length V tau Einf/E0 = 0.01 eps) and
# 1e4 (fast; a cycle lasts 0.012 tau).
#
# Tolerances, sliding/static - 1 on L and pmax: 3e-4 (slow), 3e-3 (fast,
# adhesive), 8e-3 (fast, non-adhesive); W ratio < 1e-2 (the objective);
# the peak of W over V_hat = 0.3, 1, 3 must be at 1 (inside the range).
# Each ok line prints the difference measured beside its tolerance.
# The slow limit agrees to about 1e-4 or better.  The fast limit's
# difference, some 0.1-0.3%, is not the speed (1e4 and 1e5 give the same):
# the run starts with the load on the relaxed substrate, and that first
# dent, 0.9 of its relaxed depth, stays frozen in the glassy substrate
# 120 eps behind and tilts and bends the surface under the later contact
# (the pressure is symmetric about a point 0.1 eps (adhesive) or 0.36 eps
# (non-adhesive) off the axis, see check_claims.sh (e)).  Without adhesion
# L is the p > 0 measure with the edges extrapolated from the outermost
# loaded nodes, which jumps by up to ~0.4 h as an edge crosses a node:
# hence MESH 0.125 here (at MESH 0.25 the fast case is off by about 0.5%).
#
# Two recip run at a time.
. tests/lib.sh
t0=$(date +%s)


# deck NAME E0/EINF MU_T|- FN_HAT V_HAT|- MESH-FIELDS...
deck() {
    _n=$1 _e=$2 _mu=$3 _f=$4 _v=$5; shift 5
    { card TITLE "elastic limits: $_n"
      card MATERIAL "$_e" 0.49
      card INDENTER 100.0
      [ "$_mu" != - ] && card ADHESION "$_mu"
      card LOAD "$_f"
      if [ "$_v" != - ]; then card SLIDING "$_v" 60.0 2; card RUNIN 120.0; fi
      card MESH "$@"
      echo END; } >"$tmp/$_n.deck"
}
MA="0.5 1000.0 400.0 1.3 150.0"
MN="0.125 700.0 250.0 1.3 100.0"
deck a_rub 1.0 1.0 -0.0047 - $MA
deck a_gla 1.0 0.2154435 -0.00047 - $MA
deck n_rub 1.0 - 0.012 - $MN
deck n_gla 1.0 - 0.0012 - $MN
for v in 1.0E-3 0.3 1.0 3.0 1.0E4; do
    deck a_v$v 0.1 1.0 -0.0047 $v $MA
    deck n_v$v 0.1 - 0.012 $v $MN
done

{ for n in a_v1.0E4 a_v0.3 a_v3.0 a_rub n_v1.0E-3 n_v1.0 n_rub; do one $n; done; } &
lane=$!
for n in a_v1.0E-3 a_v1.0 a_gla n_v1.0E4 n_v0.3 n_v3.0 n_gla; do one $n; done
wait $lane

for n in a_rub a_gla n_rub n_gla a_v1.0E-3 a_v0.3 a_v1.0 a_v3.0 a_v1.0E4 n_v1.0E-3 n_v0.3 n_v1.0 n_v3.0 n_v1.0E4; do
    if [ "$(cat "$tmp/$n.rc")" != 0 ]; then
        echo "FAIL $n: recip exited with $(cat "$tmp/$n.rc")"; sed 's/^/    /' "$tmp/$n.err"; bad=1
    fi
done

# cmp LABEL SLIDING STATIC PSCALE TOL
cmp() {
    awk -v lab="$1" -v l1="$(key "$tmp/$2" L_eps)" -v p1="$(key "$tmp/$2" pmax_E0s)" \
        -v l0="$(key "$tmp/$3" L_eps)" -v p0="$(key "$tmp/$3" pmax_E0s)" -v s="$4" -v tol="$5" 'BEGIN {
        p0 *= s; el = l1 / l0 - 1; ep = p1 / p0 - 1
        okl = (el < tol && el > -tol); okp = (ep < tol && ep > -tol)
        printf "%s %s: L/eps %.6f, static %.6f (%+.2e, tol %.0e)\n", okl ? "ok  " : "FAIL", lab, l1, l0, el, tol
        printf "%s %s: pmax/E0* %.6e, static %.6e (%+.2e, tol %.0e)\n", okp ? "ok  " : "FAIL", lab, p1, p0, ep, tol
        exit !(okl && okp) }' || bad=1
}
cmp "adhesive V_hat=1e-3 vs relaxed static" a_v1.0E-3 a_rub 1 3e-4
cmp "adhesive V_hat=1e4 vs glassy static (F/10, mu_T 10^(-2/3), p x10)" a_v1.0E4 a_gla 10 3e-3
cmp "non-adhesive V_hat=1e-3 vs relaxed static" n_v1.0E-3 n_rub 1 3e-4
cmp "non-adhesive V_hat=1e4 vs glassy static (F/10, p x10)" n_v1.0E4 n_gla 10 8e-3

# wpeak LABEL PREFIX: W at the ends against the peak of W at 0.3, 1, 3
wpeak() {
    awk -v lab="$1" -v ws="$(key "$tmp/${2}1.0E-3" W_hat)" -v wf="$(key "$tmp/${2}1.0E4" W_hat)" \
        -v w1="$(key "$tmp/${2}0.3" W_hat)" -v w2="$(key "$tmp/${2}1.0" W_hat)" -v w3="$(key "$tmp/${2}3.0" W_hat)" 'BEGIN {
        pk = w1; vp = 0.3; if (w2 > pk) { pk = w2; vp = 1 } if (w3 > pk) { pk = w3; vp = 3 }
        okp = (vp == 1)
        printf "%s %s: W_hat at V_hat = 0.3, 1, 3: %.4e %.4e %.4e (peak inside, at %g)\n", okp ? "ok  " : "FAIL", lab, w1, w2, w3, vp
        rs = ws / pk; rf = wf / pk
        oks = (rs < 0.01 && rs > -0.01); okf = (rf < 0.01 && rf > -0.01)
        printf "%s %s: W_hat(1e-3) %.4e = %.2e of the peak (< 1e-2)\n", oks ? "ok  " : "FAIL", lab, ws, rs
        printf "%s %s: W_hat(1e4)  %.4e = %.2e of the peak (< 1e-2)\n", okf ? "ok  " : "FAIL", lab, wf, rf
        exit !(okp && oks && okf) }' || bad=1
}
wpeak adhesive a_v
wpeak non-adhesive n_v

echo "check_elastic: $(( $(date +%s) - t0 )) s"
exit $bad
