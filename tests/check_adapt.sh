#!/bin/sh
# check_adapt.sh BIN -- step control of the sliding legs by the local energy
# balance (ADAPT BALANCE, doc/theory.md sec. 7, step control).
#
# Objective: a leg step whose energy defect e = W_t + W_n - dE - D (the work
# put in over the step less the change of the stored energy and the bulk
# dissipation) exceeds TOL of its work is taken again at half the length,
# so a cycle balances its bulk dissipation where equal steps do not; the
# defects of a cycle add up to W_hat - W_hat_bulk (E and delta come back),
# so their sum of abs bounds the imbalance.
#
# (a) mu_T = 6.08 (cutoff 4 eps), F_hat = -0.009, V_hat = 0.01 (relaxation
#     length 0.1 eps, under the 0.25 eps DSTEP), stroke 60 eps, one cycle
#     after a run-in of one stroke, h automatic (0.123 eps).
#     Reference: W_hat_bulk = W_hat over a periodic cycle; objective 1%
#     (the figures' test of `periodic`), asserted within 1%.  Also:
#     cycle_defect >= abs(W_hat_bulk - W_hat)
#     (the bound; equal up to the signs of the defects), the steps did
#     shorten (dstep_min_eps < 0.25) and W_hat is clearly non-zero (> 1e-3).
#     Contrast (so that the check can fail): the same deck without ADAPT,
#     equal steps of 0.25 eps, must be off by more than 2%.
# (b) The energy on both paths: the FULL path's stored energy is
#     1/2 E0 u'K1u + sum 1/2 w'K1w/dE on the whole field, the SURFACE
#     path's the same from the surface vectors and their force-space twins;
#     both must take the same steps and give the same tables.  Scene:
#     tests/regress/slide-full.deck (non-adhesive, V_hat 1, stroke 20) with
#     ADAPT BALANCE.  W_hat and cycle_defect to 1e-8 relative, the same
#     number of steps and rejects.
# (c) A restart in the middle of an adaptive leg repeats the uninterrupted
#     run: mu_T = 1, F_hat -0.0047, V_hat 0.1, stroke 20, MESH 0.5, ADAPT
#     BALANCE TOL 1E-3 (about 1 s); SIGTERM raised at the end of time step
#     300 (RECIP_TEST_RAISE), then --restart: every table identical but for the solver's counters.
#
# The error bar W_hat_err against the true error: tests/check_accuracy.sh.
# Each ok line prints what it measured beside its bound (doc/verification.md
# sec. 9 reports them).  (a) is most of the check's time.
. tests/lib.sh
t0=$(date +%s)

base() {   # without the error estimate: the check is of the step control
    card TITLE "ADAPT: $1"
    card MATERIAL 0.1 0.49
    card INDENTER 100.0
    card ACCURACY 1E-2 "" "" OFF
}
# ---------------------------------------------------------------- (a)
{ base lowv; card ADHESION 6.08 4.0; card LOAD -0.009; card SLIDING 0.01 60.0 1 0.25
  card RUNIN 60.0; card ADAPT BALANCE; echo END; } >"$tmp/lowv.deck"
{ base lowv-equal; card ADHESION 6.08 4.0; card LOAD -0.009; card SLIDING 0.01 60.0 1 0.25
  card RUNIN 60.0; echo END; } >"$tmp/equal.deck"
{ one equal; } &
lane=$!
one lowv
wait $lane
for n in lowv equal; do
    [ "$(cat "$tmp/$n.rc")" = 0 ] || { fail "(a) $n: recip exited with $(cat "$tmp/$n.rc")"
        sed 's/^/    /' "$tmp/$n.err"; }
done
awk -v w="$(key "$tmp/lowv" W_hat)" -v wb="$(key "$tmp/lowv" W_hat_bulk)" \
    -v df="$(key "$tmp/lowv" cycle_defect)" -v dmin="$(key "$tmp/lowv" dstep_min_eps)" \
    -v rj="$(key "$tmp/lowv" adapt_rejects)" -v st="$(key "$tmp/lowv" steps)" \
    -v w0="$(key "$tmp/equal" W_hat)" -v wb0="$(key "$tmp/equal" W_hat_bulk)" \
    -v st0="$(key "$tmp/equal" steps)" 'BEGIN {
    r = wb / w - 1; a = r < 0 ? -r : r; gap = wb - w; if (gap < 0) gap = -gap
    ok = (w > 1e-3 && a <= 0.01 && df >= gap * (1 - 1e-6) && dmin < 0.25)
    printf "%s (a) ADAPT BALANCE, mu_T 6.08, V_hat 0.01: W_hat %.5e W_hat_bulk %.5e (W_bulk/W - 1 = %+.2e, tol 1e-2), cycle_defect %.3e >= %.3e, steps %d (%d rejected, shortest %g eps)\n",
        ok ? "ok  " : "FAIL", w, wb, r, df, gap, st, rj, dmin
    r0 = wb0 / w0 - 1; a0 = r0 < 0 ? -r0 : r0
    ok0 = (a0 > 0.02)
    printf "%s (a) contrast, equal steps of 0.25 eps: W_hat %.5e W_hat_bulk %.5e (W_bulk/W - 1 = %+.2e, expected beyond 2%%), %d steps\n",
        ok0 ? "ok  " : "FAIL", w0, wb0, r0, st0
    exit !(ok && ok0) }' || bad=1

# ---------------------------------------------------------------- (b)
sed 's/^END/ADAPT        BALANCE\nEND/' tests/regress/slide-full.deck >"$tmp/full.deck"
grep -v '^SOLVER' "$tmp/full.deck" >"$tmp/surf.deck"
{ one full; } &
lane=$!
one surf
wait $lane
for n in full surf; do
    [ "$(cat "$tmp/$n.rc")" = 0 ] || fail "(b) $n: recip exited with $(cat "$tmp/$n.rc")"
done
awk -v wf="$(key "$tmp/full" W_hat)" -v ws="$(key "$tmp/surf" W_hat)" \
    -v df="$(key "$tmp/full" cycle_defect)" -v ds="$(key "$tmp/surf" cycle_defect)" \
    -v sf="$(key "$tmp/full" steps)" -v ss="$(key "$tmp/surf" steps)" \
    -v rf="$(key "$tmp/full" adapt_rejects)" -v rs="$(key "$tmp/surf" adapt_rejects)" 'BEGIN {
    e1 = (wf - ws) / ws; if (e1 < 0) e1 = -e1
    e2 = (df - ds) / ds; if (e2 < 0) e2 = -e2
    ok = (ws > 1e-4 && ds > 0 && e1 <= 1e-8 && e2 <= 1e-8 && sf == ss && rf == rs && rs > 0)
    printf "%s (b) FULL against SURFACE under ADAPT: W_hat %s / %s (%.1e, tol 1e-8), cycle_defect %s / %s (%.1e), steps %d / %d, rejects %d / %d\n",
        ok ? "ok  " : "FAIL", wf, ws, e1, df, ds, e2, sf, ss, rf, rs
    exit !ok }' || bad=1

# ---------------------------------------------------------------- (c)
{ base restart; card ADHESION 1.0; card LOAD -0.0047; card SLIDING 0.1 20.0 2
  card MESH 0.5; card ADAPT BALANCE 1E-3; echo END; } >"$tmp/rs.deck"
interrupt_same "$tmp/rs.deck" 300 "(c)" &&
    ok "(c) SIGTERM in an adaptive leg ($(key "$tmp/whole" adapt_rejects) rejects in the run) + --restart: history, cycles, profile, summary identical"

echo "check_adapt: $(( $(date +%s) - t0 )) s"
exit $bad
