/* accuracy.h -- what the accuracy target RTOL (the ACCURACY card) chooses
 * where the deck leaves a setting to the code, and how the error budget
 * is shared among the estimate's parts (doc/theory.md sec. 11).
 *
 * Pure functions of scalars: the scene's numbers in, a setting out.  The
 * rules are fitted to the measured errors of doc/verification-accuracy.md
 * (the mesh's error second order in h over the cohesive zone the edges
 * see, the grading's of order 1.5 in GROWTH - 1, the step's of order 1.5
 * to 2 in the step with the quadratic history): each part of the error at
 * its share of RTOL on the scenes measured, the estimate then says what
 * was reached.
 */
#ifndef RECIP_ACCURACY_H
#define RECIP_ACCURACY_H

/* The shares of RTOL the estimate's parts are sized for: the step's
 * (with the balance's), the mesh's with the grading's, the cycles'. */
#define ACCURACY_SHARE_STEP   0.3
#define ACCURACY_SHARE_MESH   0.5
#define ACCURACY_SHARE_CYCLES 0.1

/* The orders the Richardson estimates assume: the step's and the
 * balance's (1.5: measured 1.6 to 2.5 with the quadratic history; 1.5
 * bounds the error where it is nearer 1.6), raised to what three steps
 * show, at most 2 (the scheme's order), where the step was halved twice;
 * the mesh's (2); the grading's in GROWTH - 1 (1.5: measured 1.3 to 1.6). */
#define ACCURACY_P_STEP     1.5
#define ACCURACY_P_STEP_MAX 2.0
#define ACCURACY_P_MESH     2.0
#define ACCURACY_P_GRADING  1.5

/* The width of the cohesive zone at the contact's edges, eps, for Tabor
 * parameter mu_t (defined with E0*), radius r (eps), sliding speed v
 * (eps/tau; 0: a static contact, relaxed) on a substrate whose relaxation
 * modulus over E0 is e(t) = 1 + sum_k de_k exp(-t/tau_k) (narm arms,
 * de_k over E0): the zone 0.37 mu_T^-3/2 sqrt(R eps) scales with the
 * modulus, and a point crossing it at speed v sees the modulus of the time
 * it takes, e(zone/v) (the root of zone = zone0 e(zone/v)). */
double accuracy_zone(double mu_t, double r, double v, int narm, const double *de,
                     const double *tau);

/* A zone whose modulus e(zone0/v) is within this of the relaxed one is
 * taken as the relaxed zone0 (0.4% wider at most): the slow tasks of a
 * speed sweep then share one mesh, and with it G and the loaded start
 * from the cache. */
#define ACCURACY_ZONE_RELAXED 1e-2

/* Elements across the cohesive zone the automatic size asks for: a
 * sliding run's W_hat (at low speed the edges' dissipation: +2.2% at two
 * elements on the mu_T 6.08 scene, +0.55% at four, second order) and a
 * LOAD's L and delta or an APPROACH's pull-off (within 0.015% at two). */
#define ACCURACY_ZONE_SLIDING 5.0
#define ACCURACY_ZONE_STATIC  2.0

/* The longest automatic element with adhesion, eps (at eps, RTOL 1e-1
 * found no equilibrium near the pull-off and at mu_T 6.08). */
#define ACCURACY_H_MAX 0.5

/* The automatic element size of the fine zone, eps: a / 32 (a the
 * contact's half-width), with adhesion also at most eps/3 and zone / per
 * (per ACCURACY_ZONE_SLIDING or _STATIC), each scaled by sqrt(rtol /
 * 1e-2) (second order), and at most ACCURACY_H_MAX. */
double accuracy_h(double rtol, double a, int adhesion, double zone, double per);

/* The automatic GROWTH: 1 + 0.3 (rtol / 1e-2)^(2/3), within [1.05, 1.6]. */
double accuracy_growth(double rtol);

/* The automatic travel per step of the sliding legs, eps: the element
 * size h, at most twice the relaxation length v T (the edges relax over
 * it at low speed) scaled by sqrt(rtol / 1e-2), and never below h / 16. */
double accuracy_dstep(double rtol, double h, double relax_len);

/* The automatic WTOL (W_hat's change a cycle) and CYCLE TOL (the state's
 * estimated distance to the periodic one, taken as W_hat's relative
 * error): rtol / 10 and the cycles' share of rtol. */
double accuracy_wtol(double rtol);
double accuracy_cycle_tol(double rtol);

/* The factor of a Richardson estimate from two runs whose parameter
 * differs by the ratio 2: 1 / (2^p - 1). */
double accuracy_richardson(double p);

#endif
