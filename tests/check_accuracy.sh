#!/bin/sh
# check_accuracy.sh BIN -- the accuracy target (ACCURACY RTOL) and the
# error bars against the true error (doc/verification-accuracy.md).
#
# Objective: at the defaults (ACCURACY RTOL 1E-2, the automatic mesh,
# grading, step, cycle tolerance and cutoff) each main result comes with an
# error bar that is at least its true error and at most a few times it;
# where the bar misses RTOL the run says so (accuracy_met 0 and a warning
# naming what stopped it); refining the step never breaks a run.
#
# Common scene: R = 100 eps, E0/Einf = 0.1, nu = 0.49, stroke 60 eps,
# NCYCLES 20 (the cycles stop when settled).  The references are recip's
# own at fine settings, each extrapolated in the element size, the grading
# and the step (doc/verification-accuracy.md sec. 2 gives the runs); the
# reference's own uncertainty, stated beside it, is under a tenth of the
# error measured against it.  Asserted: error <= bar <= K error, K stated
# per row (the issue's "at most about 3 times", 4 where a bar's parts are
# measured at twice the element size and their ratio is not yet
# asymptotic).
#
# (a) mu_T 1, F_hat -0.0047, V_hat 1.25 (the default deck's scene):
#     W_hat* = 2.30753e-3 +- 1.5e-7; K = 4.
# (b) mu_T 1, F_hat -0.0047, V_hat 0.1: W_hat* = 6.6880e-4 +- 7e-8; K = 4.
# (c) mu_T 2, F_hat 0.005, V_hat 0.01 (slow edge: the step refined where
#     the edges relax): W_hat* = 4.9818e-4 +- 1.8e-7; K = 4.  Its Ft_steady
#     bar is over RTOL: accuracy_met 0 and the warning names the mesh.
# (d) (a) at ACCURACY RTOL 1E-1: the bar bounds the error, K = 4.
# (e) LOAD 0.005 at mu_T 1 (static): L* = 44.005 +- 0.003 eps,
#     delta* = 2.2120 +- 0.0003 eps (h = eps/24 and eps/12, GROWTH 1.05
#     and 1.1); K = 4.
# (f) APPROACH 0.5 -15 1 at mu_T 1: pull-off F_hat* = -0.026578 +- 1e-6
#     (DSTEP 0.05 and 0.025 eps, h = eps/12 and eps/24): the bar bounds
#     the error (no upper factor: the pull-off is sampled next to the
#     jump-out, and the companion at twice the increment is not in the
#     asymptotic range; doc/verification-accuracy.md sec. 3).
# (g) The issue's failing refinement: mu_T 6.08 (cutoff 4), F_hat -0.009,
#     V_hat 100, DSTEP h/2, h/4, h/8 of the automatic h (2 cycles, no
#     estimate): every run exits 0, and W_hat agrees within 1e-4 of itself.
#     Again at h/4 and h/8 with SOLVER NCUT 0, where a step's branch ends
#     and no cut is left (before the jump of the force-controlled step,
#     both exited 3 here): each exits 0, its W_hat within 1e-5 of the
#     run's at NCUT 8 (measured 1e-11 to 8.4e-7 under three OpenBLAS kernels;
#     the two cycles are far from settled, and kernels alone move it 4e-7).
# (h) A cycle at the half step that fails puts the run back where it stood
#     before the halving: (c)'s scene with CYCLE ACCEL OFF (so that no
#     accelerated start's rollback catches the failure first) run whole
#     (its step halved once: asserted), then again with its time step
#     S - 10 made to fail (RECIP_TEST_FAIL, doc/interface.md; S the whole
#     run's step count, within its last cycle, at the half step).
#     Asserted: exit 0; W_hat = the whole run's W_hat_check (its value
#     before the halving) to 1e-12; dstep_eps twice the whole run's;
#     step_refines 0; accuracy_met 0, stderr naming the failed half step.
. tests/lib.sh
t0=$(date +%s)

scene() {  # scene NAME: the common cards
    card TITLE "accuracy: $1"
    card MATERIAL 0.1 0.49
    card INDENTER 100.0
}
# bound LABEL X ERR REF K WHAT: err <= bar <= K err, one ok or FAIL line
bound() {
    awk -v lab="$1" -v x="$2" -v e="$3" -v r="$4" -v k="$5" -v what="$6" 'BEGIN {
        t = x - r; if (t < 0) t = -t
        ok = (e == e && x == x && t <= e && (k == 0 || e <= k * t))
        printf "%s %s: %s = %.6e +- %.3e, error %.3e against %.6e: the bar is %.2f times the error (bound%s)\n",
            ok ? "ok  " : "FAIL", lab, what, x, e, t, r, (t > 0 ? e / t : 0),
            (k > 0 ? sprintf(", at most %g times", k) : "")
        exit !ok }' || bad=1
}
exit0() {  # exit0 NAME LABEL: recip's exit status 0, or a FAIL line
    [ "$(cat "$tmp/$1.rc")" = 0 ] && return 0
    fail "$2 $1: recip exited with $(cat "$tmp/$1.rc")"
    sed 's/^/    /' "$tmp/$1.err"
    return 1
}

{ scene a; card ADHESION 1.0; card LOAD -0.0047; card SLIDING 1.25 60.0 20; echo END; } >"$tmp/a.deck"
{ scene b; card ADHESION 1.0; card LOAD -0.0047; card SLIDING 0.1 60.0 20; echo END; } >"$tmp/b.deck"
{ scene c; card ADHESION 2.0; card LOAD 0.005; card SLIDING 0.01 60.0 20; echo END; } >"$tmp/c.deck"
{ scene d; card ADHESION 1.0; card LOAD -0.0047; card SLIDING 1.25 60.0 20; card ACCURACY 1E-1
  echo END; } >"$tmp/d.deck"
{ scene e; card ADHESION 1.0; card LOAD 0.005; echo END; } >"$tmp/e.deck"
{ scene f; card ADHESION 1.0; card APPROACH 0.5 -15.0 1.0; echo END; } >"$tmp/f.deck"
{ one c; } &
lane=$!
for n in a b d e f; do one $n; done
wait $lane

exit0 a "(a)" && bound "(a)" "$(key "$tmp/a" W_hat)" "$(key "$tmp/a" W_hat_err)" 2.30753e-3 4 \
    "mu_T 1, V_hat 1.25: W_hat"
exit0 b "(b)" && bound "(b)" "$(key "$tmp/b" W_hat)" "$(key "$tmp/b" W_hat_err)" 6.6880e-4 4 \
    "mu_T 1, V_hat 0.1: W_hat"
if exit0 c "(c)"; then
    bound "(c)" "$(key "$tmp/c" W_hat)" "$(key "$tmp/c" W_hat_err)" 4.9818e-4 4 "mu_T 2, V_hat 0.01: W_hat"
    met=$(key "$tmp/c" accuracy_met)
    ft=$(key "$tmp/c" Ft_hat_steady); fte=$(key "$tmp/c" Ft_hat_steady_err)
    if [ "$met" = 0 ] && grep -q "accuracy asked for is not met.*what stopped it: the mesh" "$tmp/c.err" &&
        awk -v f="$ft" -v e="$fte" 'BEGIN { exit !(e > 0.01 * (f < 0 ? -f : f)) }'; then
        ok "(c) accuracy_met 0 (Ft_hat_steady $ft +- $fte, over 1%), the warning names the mesh"
    else
        fail "(c) accuracy_met $met, Ft_hat_steady $ft +- $fte: expected 0 with the bar over 1% and a warning naming the mesh"
        sed 's/^/    /' "$tmp/c.err"
    fi
fi
exit0 d "(d)" && bound "(d)" "$(key "$tmp/d" W_hat)" "$(key "$tmp/d" W_hat_err)" 2.30753e-3 4 \
    "RTOL 1E-1: W_hat"
if exit0 e "(e)"; then
    bound "(e)" "$(key "$tmp/e" L_eps)" "$(key "$tmp/e" L_eps_err)" 44.005 4 "LOAD 0.005: L/eps"
    bound "(e)" "$(key "$tmp/e" delta_eps)" "$(key "$tmp/e" delta_eps_err)" 2.2120 4 "LOAD 0.005: delta/eps"
fi
exit0 f "(f)" && bound "(f)" "$(key "$tmp/f" pulloff_Fn_hat)" "$(key "$tmp/f" pulloff_Fn_hat_err)" \
    -0.026578 0 "APPROACH: pulloff_Fn_hat"

# ---------------------------------------------------------------- (g)
{ scene g; card ADHESION 6.08 4.0; card LOAD -0.009; card SLIDING 100 60.0 2; card ACCURACY 1E-2 "" "" OFF
  echo END; } >"$tmp/g.deck"
one g
if exit0 g "(g)"; then
    hg=$(key "$tmp/g" h_eps)
    for k in 2 4 8; do
        ds=$(awk -v h="$hg" -v k=$k 'BEGIN { printf "%.7f", h / k }')
        { scene g$k; card ADHESION 6.08 4.0; card LOAD -0.009; card SLIDING 100 60.0 2 "$ds"
          card ACCURACY 1E-2 "" "" OFF; echo END; } >"$tmp/g$k.deck"
        { grep -v '^END' "$tmp/g$k.deck"; card SOLVER SURFACE "" "" "" 0; echo END; } >"$tmp/g${k}n.deck"
    done
    { one g2; one g4n; } &
    lane=$!
    one g4; one g8; one g8n
    wait $lane
    for k in 4 8; do
        exit0 g${k}n "(g) NCUT 0:" || continue
        awk -v w="$(key "$tmp/g$k" W_hat)" -v wn="$(key "$tmp/g${k}n" W_hat)" -v k=$k 'BEGIN {
            d = (wn - w) / w; if (d < 0) d = -d
            ok = (w > 1e-3 && d <= 1e-5)
            printf "%s (g) DSTEP h/%d at NCUT 0 (its step through a jump): exits 0, W_hat %.10e against %.10e at NCUT 8 (%.1e of it, tol 1e-5)\n",
                ok ? "ok  " : "FAIL", k, wn, w, d
            exit !ok }' || bad=1
    done
    if exit0 g2 "(g)" && exit0 g4 "(g)" && exit0 g8 "(g)"; then
        awk -v w2="$(key "$tmp/g2" W_hat)" -v w4="$(key "$tmp/g4" W_hat)" -v w8="$(key "$tmp/g8" W_hat)" \
            -v h="$hg" 'BEGIN {
            lo = w2; hi = w2; if (w4 < lo) lo = w4; if (w4 > hi) hi = w4; if (w8 < lo) lo = w8; if (w8 > hi) hi = w8
            ok = (w8 > 1e-3 && hi - lo <= 1e-4 * w8)
            printf "%s (g) V_hat 100, DSTEP h/2, h/4, h/8 (h = %.4g eps): each exits 0, W_hat %.7e %.7e %.7e (spread %.1e of it, tol 1e-4)\n",
                ok ? "ok  " : "FAIL", h, w2, w4, w8, (hi - lo) / w8
            exit !ok }' || bad=1
    fi
fi
# ---------------------------------------------------------------- (h)
{ scene h; card ADHESION 2.0; card LOAD 0.005; card SLIDING 0.01 60.0 20
  card CYCLE OFF "" "" "" "" AUTO; echo END; } >"$tmp/h.deck"
cp "$tmp/h.deck" "$tmp/hf.deck"
one h
if exit0 h "(h)"; then
    n=$(( $(key "$tmp/h" steps) - 10 ))
    ( RECIP_TEST_FAIL=$n; export RECIP_TEST_FAIL; one hf )
    if exit0 hf "(h)"; then
        awk -v wc="$(key "$tmp/h" W_hat_check)" -v w="$(key "$tmp/hf" W_hat)" \
            -v d="$(key "$tmp/h" dstep_eps)" -v df="$(key "$tmp/hf" dstep_eps)" \
            -v r="$(key "$tmp/h" step_refines)" -v rf="$(key "$tmp/hf" step_refines)" \
            -v m="$(key "$tmp/hf" accuracy_met)" -v n=$n \
            -v said="$(grep -c 'a cycle at the half step .* failed' "$tmp/hf.err")" 'BEGIN {
            e = (w - wc) / wc; if (e < 0) e = -e
            ok = (r >= 1 && rf == 0 && e <= 1e-12 && df > 1.999 * d && df < 2.001 * d && m == 0 && said >= 1)
            printf "%s (h) step %d made to fail at the half step: exit 0, W_hat %.10e against the whole run'"'"'s W_hat_check %.10e (%.1e, tol 1e-12), dstep %g against %g, step_refines %d (whole run %d), accuracy_met %d, stderr says so %d\n",
                ok ? "ok  " : "FAIL", n, w, wc, e, df, d, rf, r, m, said
            exit !ok }' || bad=1
    fi
fi
echo "check_accuracy: $(( $(date +%s) - t0 )) s"
exit $bad
