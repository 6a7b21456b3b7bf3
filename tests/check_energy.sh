#!/bin/sh
# check_energy.sh BIN -- energy balance of reciprocating sliding.
#
# Objective: over a periodic reciprocating cycle the stored elastic energy
# and the interface (LJ) energy return to their values, so the work done by
# the indenter, W_hat = -(closed integral of F_t' dc)/(E0* R l0), must equal
# the energy dissipated in the bulk, W_hat_bulk = integral over the cycle of
# w^T K1 w / ((Einf - E0) tau) (doc/theory.md sec. 1 and 6).  The two are
# computed independently by recip (one from the tangential force on the
# indenter, one from the Maxwell arms' history), so their agreement checks
# the force F_t', the history update and the dissipation rate together.
# Reference: W_hat_bulk = W_hat (exact for a periodic cycle); objective
# within 1%, tolerance 0.5%.  What is left is the time integration
# (trapezoid rules on F_t' dc and on the dissipation rate, one element of
# travel per step): it falls with the step (doc/verification-sliding.md).
#
# Scenes (R = 100 eps, nu = 0.49, E0/Einf = 0.1, stroke 60 eps, 2 cycles,
# MESH 0.5, at the transition speed V_hat = 1 where W_hat peaks):
#   sls     mu_T = 1, F_hat = -0.0047 (the paper's Fig. 5a scene)
#   prony   the same with a 2-arm PRONY material (weights 0.5/0.5,
#           tau_k/tau = 0.2 and 5)
#   sine    the same as sls with SLIDING ... PROFILE SINE (field 6)
#   nonadh  no adhesion, F_hat = 0.012
# Asserted: the last cycle of cycles.dat (col 4, (W_bulk - W)/W, itself
# checked against cols 2-3 to 1e-6) and the summary keys W_hat, W_hat_bulk,
# each |W_bulk/W - 1| < 0.5%; W_hat must be clearly non-zero (> 1e-4) so
# that 0 = 0 cannot pass, and the summary must repeat the last row of
# cycles.dat (to 1e-6 relative).  Earlier cycles are printed as info lines:
# the first cycle after the run-in need not be periodic (with PROFILE SINE
# it starts from steady sliding at V and ends at rest).  The balance holds
# only for a periodic cycle, hence the transition speed: at high speed
# the track's slow memory is still building up after 2 cycles.
#
# PROFILE SINE: the check also asserts that the sine profile is a sine in
# time, c = c0 + dir (l0/2)(1 - cos(omega t)): over the steps of the
# cycles (more than 10) the slowest runs below 0.05 V (the first step
# after a reversal: V (1 - cos(pi/n))/(pi/n) ~ 0.013 V, n = 121 steps a
# stroke) and the fastest at V to 1% (a profile that gave each step the
# time of its travel at the peak speed would run every step at V).
#
# Two recip run at a time.
. tests/lib.sh
t0=$(date +%s)


base() {   # base NAME: the common cards
    card TITLE "energy balance: $1"
    card MATERIAL 0.1 0.49
    card INDENTER 100.0
    card MESH 0.5
}
{ base sls; card ADHESION 1.0; card LOAD -0.0047; card SLIDING 1.0 60.0 2; echo END; } >"$tmp/sls.deck"
{ base prony; card ADHESION 1.0; card LOAD -0.0047; card SLIDING 1.0 60.0 2
  card PRONY 0.5 0.2; card PRONY 0.5 5.0; echo END; } >"$tmp/prony.deck"
{ base sine; card ADHESION 1.0; card LOAD -0.0047; card SLIDING 1.0 60.0 2 "" "" SINE; echo END; } >"$tmp/sine.deck"
{ base nonadh; card LOAD 0.012; card SLIDING 1.0 60.0 2; echo END; } >"$tmp/nonadh.deck"

# two lanes, at most two recip at once
{ one prony; one nonadh; } &
lane=$!
one sls; one sine
wait $lane

tol=0.005
for n in sls prony sine nonadh; do
    if [ "$(cat "$tmp/$n.rc")" != 0 ]; then
        echo "FAIL $n: recip exited with $(cat "$tmp/$n.rc")"; sed 's/^/    /' "$tmp/$n.err"; bad=1; continue
    fi
    w=$(key "$tmp/$n" W_hat); wb=$(key "$tmp/$n" W_hat_bulk)
    # every cycle printed; the assertion is on the last one (the first cycle
    # after a sudden run-in need not be periodic: with a true SINE profile
    # it starts from steady sliding at V and ends at rest)
    awk -v n=$n -v w="$w" -v wb="$wb" -v tol=$tol '
        !/^#/ && NF >= 6 {
            k++; c[k] = $1; a2[k] = $2; a3[k] = $3; r4[k] = $4
            d = ($3 - $2) / $2 - $4; if (d < 0) d = -d; if (d > dmax) dmax = d
        }
        END {
            if (k < 1) { print "FAIL " n ": no cycle in cycles.dat"; exit 1 }
            for (i = 1; i < k; i++)
                printf "info %s cycle %d: W_hat %.6e W_hat_bulk %.6e (W_bulk/W - 1 = %+.3e)\n", n, c[i], a2[i], a3[i], r4[i]
            r = r4[k]; a = r < 0 ? -r : r
            ok = (a < tol && a2[k] > 1e-4 && dmax < 1e-6)
            printf "%s %s cycle %d (last): W_hat %.6e W_hat_bulk %.6e (W_bulk/W - 1 = %+.3e, tol %.1e; col 4 consistent to %.1e)\n",
                ok ? "ok  " : "FAIL", n, c[k], a2[k], a3[k], r, tol, dmax
            bad = !ok
            lw = a2[k]; lb = a3[k]
            r = wb / w - 1; a = r < 0 ? -r : r
            same = (lw - w < 1e-6 * w && w - lw < 1e-6 * w && lb - wb < 1e-6 * wb && wb - lb < 1e-6 * wb)
            ok = (a < tol && w > 1e-4 && same)
            printf "%s %s summary: W_hat %s W_hat_bulk %s (W_bulk/W - 1 = %+.3e, tol %.1e; %s the last cycle)\n",
                ok ? "ok  " : "FAIL", n, w, wb, r, tol, same ? "equal to" : "DIFFERENT FROM"
            exit (bad || !ok)
        }' "$tmp/$n/cycles.dat" || bad=1
done

# PROFILE SINE: the speed over the steps of the cycles (rows with L/L0 set)
if [ -f "$tmp/sine/history.dat" ]; then
    awk -v V=1.0 -v R=100 '
        !/^#/ && NF >= 13 {
            if (have && $10 > 0) {
                dt = $1 - tp; if (dt > 0) { v = ($2 - cp) * R / dt; if (v < 0) v = -v
                    if (m == 0 || v < vmin) vmin = v; if (v > vmax) vmax = v; m++ }
            }
            have = 1; tp = $1; cp = $2
        }
        END {
            ok = (m > 10 && vmin < 0.05 * V && vmax > 0.99 * V && vmax < 1.01 * V)
            printf "%s sine: speed over %d steps of the cycles: min %.4f V (sine in time: ~0.013 V, expected < 0.05 V), max %.4f V (expected V)\n",
                ok ? "ok  " : "FAIL", m, vmin / V, vmax / V
            exit !ok
        }' "$tmp/sine/history.dat" || bad=1
fi

echo "check_energy: $(( $(date +%s) - t0 )) s"
exit $bad
