#!/bin/sh
# check_apart.sh BIN -- force-controlled sliding at tensile loads near the
# pull-off (the issue "robust at tensile short-range loads and high speed").
# Scene: SLS E0/EINF 0.1, nu 0.49, R 100 eps, mu_T 1, cutoff 10, MESH 0.5
# 300 100, V_hat 100, stroke 20, one cycle, DSTEP 0.5; the static pull-off
# of the relaxed substrate is F_c = -0.01635 (check_pulloff).
# Objective: a tensile load that holds ends with the contact whole, and one
# that does not ends as exit 3 with a message, never as a table.
#  (1) LOAD -0.0155 (0.95 F_c): exit 0, Fn_hat equal to the load to 1e-8,
#      the contact whole (L_eps > 10), and no
#      step cut to 1/256 of a step (step_cuts < 8).
#  (2) LOAD -0.0162 (0.99 F_c): beyond the pull-off of the sliding contact
#      (a sliding step fails at every cut: Newton circles a fold, no
#      equilibrium): exit 3, the message names
#      the SLIDING step and says the last converged state is in the
#      checkpoint, which exists, and no table (summary, history, cycles,
#      profile) is written.
# About 1 s.
. tests/lib.sh
OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1}; export OPENBLAS_NUM_THREADS
scene() {
    card TITLE "check_apart: $1"
    card MATERIAL 0.1 0.49; card INDENTER 100; card ADHESION 1.0 10.0; card LOAD "$1"
    card SLIDING 100 20 1 0.5; card MESH 0.5 300 100; echo END
}

scene -0.0155 >"$tmp/hold.deck"
one hold
rc=$(cat "$tmp/hold.rc")
if [ "$rc" -ne 0 ]; then
    fail "(1) LOAD -0.0155: exit $rc (expected 0): $(head -c 400 "$tmp/hold.err")"
else
    fn=$(key "$tmp/hold" Fn_hat); l=$(key "$tmp/hold" L_eps); cuts=$(key "$tmp/hold" step_cuts)
    if awk -v f="$fn" -v l="$l" -v c="$cuts" 'BEGIN { d = f / -0.0155 - 1; exit !(d < 1e-8 && d > -1e-8 && l > 10 && c < 8) }'; then
        ok "(1) LOAD -0.0155: exit 0, Fn_hat $fn, L_eps $l (> 10), step_cuts $cuts"
    else
        fail "(1) LOAD -0.0155: Fn_hat $fn (target -0.0155, tol 1e-8), L_eps $l (expected > 10), step_cuts $cuts (< 8)"
    fi
fi

scene -0.0162 >"$tmp/apart.deck"
one apart
rc=$(cat "$tmp/apart.rc")
tables=""
for t in summary.dat history.dat cycles.dat profile.dat; do
    [ -f "$tmp/apart/$t" ] && tables="$tables $t"
done
if [ "$rc" -eq 3 ] && grep -q 'SLIDING: the step from c/eps = ' "$tmp/apart.err" &&
   grep -q 'the last converged state is in the checkpoint' "$tmp/apart.err" &&
   [ -f "$tmp/apart/checkpoint" ] && [ -z "$tables" ]; then
    ok "(2) LOAD -0.0162: exit 3, the step named, checkpoint written, no table: $(head -c 300 "$tmp/apart.err")"
else
    fail "(2) LOAD -0.0162: exit $rc (expected 3), tables:${tables:- none}, checkpoint $([ -f "$tmp/apart/checkpoint" ] && echo yes || echo no): $(head -c 400 "$tmp/apart.err")"
fi
exit $bad
