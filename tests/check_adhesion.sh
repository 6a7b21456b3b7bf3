#!/bin/sh
# check_adhesion.sh BIN -- adhesive pull-off (rigid and JKR ends) and the
# elastic approach-retraction hysteresis.  Elastic substrate, nu = 0.49,
# R = 100 eps, cutoff 10 eps, default mesh; doc/verification.md sec. 3 has
# the studies these are cut from.  Each ok line prints what it measured.
# 1. Rigid limit, mu_T = 0.05, APPROACH 0.3 -> -4, DSTEP 0.01.
#    Reference: rigid cylinder with the same cutoff (tools/verif/rigid.awk):
#    F_hat = -2.461085 mu_T^1.5 (eps/R) = -2.7516e-4; recip is below it by
#    the elastic correction (~ -0.56 mu_T^1.5) and the taper of its LJ law
#    over [0.8 g_c, g_c] (lj.h).  Tolerance |ratio - 1| <= 0.016.  Also
#    against lj2d (LJ on a half-space, tools/verif/lj2d.c, h = 0.242, same
#    cutoff, cut sharply): -2.734074e-4, relative difference within 1.2e-3
#    (the tail force the taper removes is about half of it; the DSTEP
#    sampling of the peak alone can reach 2e-4).
# (Both decks set the element size of their lj2d comparison, h = 0.242 and
# 0.25.)
# 2. JKR side, mu_T = 2, APPROACH 0.5 -> -15, DSTEP 0.05.
#    Reference: 2D JKR F_hat_c = -1.7437 mu_T (eps/R) = -0.034874; LJ at
#    finite mu_T and the cutoff sits about 2% below it (lj2d gives ratio
#    0.97717).  Tolerance |ratio - 1| <= 0.055.  Against lj2d (-0.03407715,
#    h = 0.25): relative difference within 2e-3.
# 3. Hysteresis (the mu_T = 2 run): on an elastic substrate the approach
#    and retraction branches of approach.dat coincide where both are in
#    contact or both are out of it, and differ where the approach is out
#    of contact and the retraction still in it (between the jump-in and the
#    jump-out).  The states are taken as in/out of contact from L/eps > 0.
#    Outside: max |dF| <= 1.5e-3 |F_c| (the cutoff: a node at g = g_c
#    carries p(g_c) != 0 or nothing, so states at equal delta could differ
#    by one node's tail force).  Inside: min |dF| > 0.25 |F_c|.
# 4. Jump flags (same run): every step where the contact appears or vanishes
#    is flagged as a jump (doc/output.md: "1 where no equilibrium near the
#    last one existed"), the retraction has at most one jump flag (no
#    lattice trapping on the default mesh), and jump_out_delta is a number
#    (the retraction separated): a jump that a plain Newton "converges"
#    through, as the jump-out here does (L from 15 eps to 0 in one step),
#    must still be flagged.
. tests/lib.sh
# small dense solves: one BLAS thread is faster and does not oversubscribe
OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1}; export OPENBLAS_NUM_THREADS
check() {   # check OK? MESSAGE
    if [ "$1" = 1 ]; then echo "ok   $2"; else echo "FAIL $2"; bad=1; fi
}

# 1. rigid limit
{ card TITLE "check_adhesion: rigid limit"; card MATERIAL 1.0 0.49; card INDENTER 100
  card ADHESION 0.05 10.0; card APPROACH 0.3 -4.0 1.0 0.01; card MESH 0.242; echo END; } >"$tmp/rigid.deck"
if "$bin" -q -o "$tmp/rigid" "$tmp/rigid.deck"; then
    p=$(key "$tmp/rigid" pulloff_Fn_hat)
    r=$(awk -v p="$p" 'BEGIN { f = -2.461085 * 0.05^1.5 / 100; printf "%.5f", p / f }')
    check "$(awk -v r="$r" 'BEGIN { print (r >= 1 - 0.016 && r <= 1 + 0.016) }')" \
        "rigid limit mu_T=0.05: pulloff_Fn_hat $p, rigid (cutoff 10) -2.7516e-04, ratio $r (tol 0.016)"
    d=$(awk -v p="$p" 'BEGIN { printf "%+.2e", p / -2.734074e-4 - 1 }')
    check "$(awk -v d="$d" 'BEGIN { print (d <= 1.2e-3 && d >= -1.2e-3) }')" \
        "rigid limit mu_T=0.05: against lj2d -2.734074e-04: $d (tol 1.2e-3)"
else
    check 0 "rigid limit mu_T=0.05: run failed"
fi

# 2-4. mu_T = 2
{ card TITLE "check_adhesion: mu_T = 2"; card MATERIAL 1.0 0.49; card INDENTER 100
  card ADHESION 2.0 10.0; card APPROACH 0.5 -15.0 1.0 0.05; card MESH 0.25; echo END; } >"$tmp/jkr.deck"
if "$bin" -q -o "$tmp/jkr" "$tmp/jkr.deck"; then
    p=$(key "$tmp/jkr" pulloff_Fn_hat)
    r=$(awk -v p="$p" 'BEGIN { printf "%.5f", p / (-1.7437 * 2 / 100) }')
    check "$(awk -v r="$r" 'BEGIN { print (r >= 1 - 0.055 && r <= 1 + 0.055) }')" \
        "JKR mu_T=2: pulloff_Fn_hat $p, 2D JKR -0.034874, ratio $r (tol 0.055)"
    d=$(awk -v p="$p" 'BEGIN { printf "%+.2e", p / -0.03407715 - 1 }')
    check "$(awk -v d="$d" 'BEGIN { print (d <= 2e-3 && d >= -2e-3) }')" \
        "JKR mu_T=2: against lj2d -0.03407715: $d (tol 2e-3)"
    # pair step k (approach) with step n-k (retraction): the same delta
    awk -v fc="$p" '!/^#/ { n = $1; d[n] = $3; f[n] = $4; L[n] = $5 }
        END {
            if (fc > 0) fc = -fc; afc = -fc; mo = 0; mi = -1; no = ni = 0
            for (k = 0; k <= n / 2; k++) {
                j = n - k; df = f[k] - f[j]; if (df < 0) df = -df
                if ((L[k] > 0) == (L[j] > 0)) { no++; if (df > mo) { mo = df; dmo = d[k] } }
                else { ni++; if (mi < 0 || df < mi) { mi = df; dmi = d[k] } }
            }
            ok = (no > 10 && mo <= 1.5e-3 * afc)
            printf "%s hysteresis mu_T=2: branches coincide outside the jump interval: max |dF| %.3e = %.2e |F_c| at delta %g over %d pairs (tol 1.5e-3 |F_c|)\n",
                ok ? "ok  " : "FAIL", mo, mo / afc, dmo, no
            ok2 = (ni > 2 && mi > 0.25 * afc)
            printf "%s hysteresis mu_T=2: branches differ inside it: min |dF| %.3e = %.2f |F_c| at delta %g over %d pairs (need > 0.25 |F_c|)\n",
                ok2 ? "ok  " : "FAIL", mi, mi / afc, dmi, ni
            exit !(ok && ok2)
        }' "$tmp/jkr/approach.dat" || bad=1
    # every change of contact state is a flagged jump; no other flag on the retraction
    awk '!/^#/ { if (n++ && (($5 > 0) != (L > 0)) && $7 != 1) { miss++; m = m sprintf(" %s(L %.3g->%.3g)", $3, L, $5) }
                 if ($2 == -1 && $7 == 1) nr++; L = $5 }
        END {
            ok = (miss == 0); printf "%s jumps mu_T=2: every contact change flagged; unflagged at delta:%s\n", ok ? "ok  " : "FAIL", miss ? m : " none"
            ok2 = (nr <= 1); printf "%s jumps mu_T=2: %d jump flag(s) on the retraction (at most 1: no lattice trapping)\n", ok2 ? "ok  " : "FAIL", nr
            exit !(ok && ok2)
        }' "$tmp/jkr/approach.dat" || bad=1
    jo=$(key "$tmp/jkr" jump_out_delta)
    check "$([ "$jo" != nan ] && echo 1)" "jumps mu_T=2: jump_out_delta = $jo (not nan: the retraction separated, F at DMIN $(awk '!/^#/ { f = $4 } END { print f }' "$tmp/jkr/approach.dat"))"
else
    check 0 "mu_T=2 approach: run failed"
fi
exit $bad
