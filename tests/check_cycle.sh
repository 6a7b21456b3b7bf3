#!/bin/sh
# check_cycle.sh BIN -- the cycle map's acceleration against brute force,
# and the paper's claim that adhesion alone gives no hysteresis
# (doc/theory.md sec. 7, the cycle map; doc/verification.md sec. 8).
#
# (a) The accelerated cycle against brute force at V_hat = 100.  Scene: SLS
#     E0/Einf 0.1, nu 0.49, R 100 eps, mu_T 1 (cutoff 5 eps), F_hat
#     -0.0047, stroke 20 eps, 0.5 eps a step, run-in 20 eps, MESH 0.5 on
#     300 x 60 eps (the coarse scene of tests/regress/slide-sls-step at
#     V_hat 100).  The relaxation length V T = 1000 eps is 50 strokes: the
#     plain map contracts by rho = 0.961 a cycle (summary key cycle_rho).
#     Accelerated (the default CYCLE card): it must stop periodic in at most
#     20 cycles, with at least one accelerated start and the energy balance
#     within 1%.  Brute force: CYCLE OFF, NCYCLES 400, WTOL 1e-6 (it must
#     run more than 100 cycles; it stops still rising by about 1e-6 of W a
#     cycle, about 1e-6 rho/(1 - rho) = 2.5e-5 from the periodic value).
#     Asserted: |W_acc - W_brute|/W_brute <= 1e-3, forty times the brute
#     force's own distance to the periodic value.
#
# (b) Adhesion alone gives no hysteresis: an elastic substrate (E0/Einf 1)
#     at mu_T = 6.08 (short range), F_hat 0.012, V_hat 1, stroke 60 eps,
#     one cycle, 0.5 eps a step, the automatic mesh (h 0.049 eps, a fifth
#     of the cohesive zone), Newton to EPSREL 1e-9, no error estimate (the
#     check is of the physics, W_hat = 0, not of the discretization).  Reference: W_hat = 0 (a cycle
#     of the viscoelastic substrate at V_hat 0.01 loses 1e-2, the trapped
#     edges of the coarse mesh below 5e-4).  Asserted: |W_hat| < 1e-8 and
#     the cycle periodic (its balance judged against the floor CYCLE
#     WFLOOR times the compressive force, W_hat_bulk being 0).  The loss
#     left is Newton's tolerance, not round-off (at the default EPSREL
#     1e-8 it reaches 1e-8, and the balance against the floor then says
#     periodic 0; at EPSREL 1e-9 and 1e-10 it is about 1e-12).  A step cut
#     (a solve that failed and was halved, which turns on rounding) sums
#     the work of -F_t' over two half steps on one leg and one whole step
#     on the other, and the quadrature's asymmetry is then the loss: with
#     a step cut the check asserts |W_hat| < 1e-7 (5 orders below the
#     viscoelastic loss) and reports periodic without asserting it.  On
#     MESH 0.25 (two elements a cohesive zone) the same run loses W_hat
#     ~5e-4 with no bulk dissipation at all, by lattice trapping of the
#     contact's edges on the nodes, which the automatic size removes; not
#     run here (doc/verification.md sec. 8).
#
# (c) A restart in the accelerated cycles repeats the uninterrupted run:
#     scene (a) at 0.1 eps a step, SIGTERM raised at the end of time step
#     2000 (RECIP_TEST_RAISE; about 200 steps of the load and run-in, 400 a
#     cycle: cycle 5 under way, its start mixed from four pairs), then
#     --restart: every table identical to the uninterrupted run's but for
#     the solver counters (the checkpoint carries q and the packed state at
#     the cycle's start and Anderson's pairs).
. tests/lib.sh
OPENBLAS_NUM_THREADS=1; export OPENBLAS_NUM_THREADS

scene() {   # scene NAME NCYCLES WTOL DSTEP [CARD-LINE...]
    _n=$1 _c=$2 _w=$3 _d=$4; shift 4
    { card TITLE "cycle: $_n"
      card MATERIAL 0.1 0.49
      card INDENTER 100.0
      card ADHESION 1.0 5.0
      card LOAD -0.0047
      card SLIDING 100.0 20.0 "$_c" "$_d" "$_w"
      card RUNIN 20.0
      card MESH 0.5 300.0 60.0
      card ACCURACY 1E-2 "" "" OFF      # the cycles, not the discretization
      for _l in "$@"; do echo "$_l"; done
      echo END; } >"$tmp/$_n.deck"
}
scene acc 40 1E-3 0.5
scene fine 40 1E-3 0.1
scene brute 400 1E-6 0.5 "$(card CYCLE OFF)"
{ card TITLE "cycle: elastic, mu_T 6.08"
  card MATERIAL 1.0 0.49
  card INDENTER 100.0
  card ADHESION 6.08
  card LOAD 0.012
  card SLIDING 1.0 60.0 1 0.5
  card SOLVER SURFACE "" 1E-9
  card ACCURACY 1E-2 "" "" OFF
  echo END; } >"$tmp/elastic.deck"

one elastic &
lane=$!
one acc
one brute
wait $lane
for n in acc brute elastic; do
    if [ "$(cat "$tmp/$n.rc")" != 0 ]; then
        fail "$n: recip exited with $(cat "$tmp/$n.rc")"; sed 's/^/    /' "$tmp/$n.err"
    fi
done

# ---------------------------------------------------------------- (a)
awk -v wa="$(key "$tmp/acc" W_hat)" -v ba="$(key "$tmp/acc" W_hat_bulk)" \
    -v na="$(key "$tmp/acc" cycles_run)" -v pa="$(key "$tmp/acc" periodic)" \
    -v st="$(key "$tmp/acc" accel_starts)" \
    -v wb="$(key "$tmp/brute" W_hat)" -v nb="$(key "$tmp/brute" cycles_run)" 'BEGIN {
    e = (wa - wb) / wb; ae = e < 0 ? -e : e; bal = (ba - wa) / wa; abal = bal < 0 ? -bal : bal
    ok = (ae <= 1e-3 && na <= 20 && pa == 1 && abal <= 0.01 && st > 0 && nb > 100)
    printf "%s (a) V_hat 100: accelerated W_hat %.9e in %d cycles (%d accelerated starts, periodic %d, balance %+.2e), brute force %.9e in %d cycles: error %+.2e (<= 1e-3)\n",
        ok ? "ok  " : "FAIL", wa, na, st, pa, bal, wb, nb, e
    exit !ok }' || bad=1

# ---------------------------------------------------------------- (b)
awk -v w="$(key "$tmp/elastic" W_hat)" -v p="$(key "$tmp/elastic" periodic)" \
    -v h="$(key "$tmp/elastic" h_eps)" -v c="$(key "$tmp/elastic" step_cuts)" 'BEGIN {
    aw = w < 0 ? -w : w
    if (c == 0) { ok = (w == w && aw < 1e-8 && p == 1); want = "|W_hat| < 1e-8, periodic 1" }
    else { ok = (w == w && aw < 1e-7); want = "a step cut: |W_hat| < 1e-7, periodic not asserted" }
    printf "%s (b) elastic, mu_T 6.08, F_hat 0.012, stroke 60, h %.4g eps, %d step cuts: W_hat %.3e, periodic %d (%s)\n",
        ok ? "ok  " : "FAIL", h, c, w, p, want
    exit !ok }' || bad=1

# ---------------------------------------------------------------- (c)
interrupt_same "$tmp/fine.deck" 2000 "(c)" &&
    ok "(c) SIGTERM at step 2000 of $(key "$tmp/whole" steps) of an accelerated run ($(key "$tmp/whole" accel_starts) accelerated starts) + --restart: history, cycles, profile, summary identical"
exit $bad
