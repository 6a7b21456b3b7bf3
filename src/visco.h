/* visco.h -- standard linear solid / generalized Maxwell substrate by the
 * nodal-history formulation (doc/theory.md sec. 6).
 *
 * With constant nu the stress is K1 (E0 u + sum_k w_k): each Maxwell arm k
 * (modulus dE_k, time tau_k) is a NODAL vector obeying
 *     w_k' + w_k / tau_k = dE_k u'.
 * Over a step dt, exactly for u linear in time (exponential integrator):
 *     a_k = exp(-dt/tau_k),  b_k = -expm1(-dt/tau_k) / (dt/tau_k),
 *     w_k <- a_k w_k + dE_k b_k (u_new - u_old),
 * and the step's equations are K1 (e u_new + h) = f with
 *     e = E0 + sum dE_k b_k,   h = sum (a_k w_k - dE_k b_k u_old).
 * With u quadratic in time through the start of the step before (u_prev,
 * dt_prev; visco_law.quadratic) b_k gains a term and u_prev - u_old a
 * coefficient c_k (doc/theory.md sec. 6):
 *     w_k <- a_k w_k + dE_k (b_k (u_new - u_old) + c_k (u_prev - u_old)).
 * The vectors live on the whole field (FULL path) or on the surface nodes
 * alone (SURFACE path, where the update is node by node and exact).  The
 * dissipation rate sum w_k' K1 w_k / (dE_k tau_k) on the surface path comes
 * from the force-space vectors z_k, w_k = K1^-1 P z_k, so that
 * w_k' K1 w_k = z_k . w_k(surface).
 *
 * The law is behind this interface: the driver, the checkpoint and the
 * steady solver read and write the history through the routines below
 * (its energy, its packed state, its viscous displacements q_k, what the
 * field files and steady sliding need), never through its fields; a new
 * law keeps these contracts and nothing outside visco.c changes.
 */
#ifndef RECIP_VISCO_H
#define RECIP_VISCO_H

#include "band.h"

/* Arms at most (the deck's PRONY cards: DECK_MAXLIST, checked in run.c). */
#define VISCO_MAXARM 64

/* The law: the moduli and the arms, filled by the driver from the deck. */
typedef struct {
    double e0;                    /* relaxed Young's modulus */
    double einf;                  /* glassy Young's modulus: einf <= e0 is elastic */
    int narm;                     /* arms, 1..VISCO_MAXARM (read when einf > e0) */
    double share[VISCO_MAXARM];   /* arm k's share of einf - e0 (they sum to 1) */
    double tau[VISCO_MAXARM];     /* arm k's relaxation time / tau */
    int quadratic;                /* 1: u quadratic in time within a step
                                     (through the step before's start), 0:
                                     linear */
} visco_law;

/* The history: opaque, its state read and written through the routines
 * below only (visco.c). */
typedef struct visco visco_t;

/* The arms of law on vectors of length n: SURFACE storage (the force-space
 * twins z_k, zeta kept too) when surface is set.  An elastic law gives no
 * arms and no storage.  Returns NULL if out of memory or if narm is not
 * in 1..VISCO_MAXARM. */
visco_t *visco_alloc(const visco_law *law, int n, int surface);

/* Free v; returns NULL. */
visco_t *visco_free(visco_t *v);

/* Start from a relaxed state: w = 0, u_old = u, zeta = f / E0 (f the
 * surface nodal forces, used on the surface path; may be NULL for FULL). */
void visco_start(visco_t *v, const double *u, const double *f);

/* The path of u has a kink here (a reversal of the motion): the next step's
 * interpolant is linear (as after visco_start, a step of no duration, or
 * visco_set). */
void visco_kink(visco_t *v);

/* The step under way (its coefficients set by visco_coef) turns out to
 * be a jump, a kink within it: its coefficients again with the linear
 * interpolant, the effective modulus into *e.  1 when they changed (the
 * caller takes visco_history again), 0 when they were linear already. */
int visco_relinearize(visco_t *v, double *e);

/* Coefficients of a step dt (sets a, b, c, e); returns e.  The quadratic
 * interpolant serves when the law asks for it and the step before lasted
 * more than 1e-3 dt. */
double visco_coef(visco_t *v, double dt);

/* Arm k's coefficients of a step dt after one of dtprev (0: none): a_k,
 * b_k and c_k as visco_coef sets them (c_k 0 for the linear interpolant),
 * for a caller that steps the history itself (steady.c's sweep). */
void visco_step_coef(const visco_t *v, int k, double dt, double dtprev, double *a,
                     double *b, double *c);

/* h = sum (a_k w_k - dE_k b_k u_old + dE_k c_k (u_prev - u_old)) for the
 * current dt. */
void visco_history(const visco_t *v, double *h);

/* Close the step: w_k, u_old (and on the surface path z_k, zeta from the
 * new surface nodal forces f) updated to the new state u; the old ones
 * become u_prev (zeta_prev), dt the step before's duration. */
void visco_commit(visco_t *v, const double *u, const double *f);

/* Dissipation rate sum w_k' K1 w_k / (dE_k tau_k) of the current state;
 * k1 is the unit stiffness (FULL path) or NULL (SURFACE path); work has n
 * doubles. */
double visco_dissipation(const visco_t *v, const band_t *k1, double *work);

/* Largest retardation time tau_k Einf/E0 (0 if elastic). */
double visco_retardation(const visco_t *v);

/* The arms (0: elastic, no history at all). */
int visco_narm(const visco_t *v);

/* The length n of the history vectors. */
int visco_n(const visco_t *v);

/* The relaxed modulus E0. */
double visco_e0(const visco_t *v);

/* Arm k's modulus dE_k into *de and time tau_k into *tau (either may be
 * NULL), 0 <= k < narm. */
void visco_arm(const visco_t *v, int k, double *de, double *tau);

/* acc plus the energy stored in the substrate: 1/2 E0 u'K1 u and each
 * arm's 1/2 w_k'K1 w_k / dE_k, added term by term onto acc (the
 * caller's sum so far), so that the total rounds as one sum.  FULL
 * storage: u the field [n], k1 the unit stiffness, work [n]; SURFACE
 * storage: the products of the surface vectors and their force-space
 * twins, u_old . zeta and z_k . w_k (u, k1, work unused, may be NULL).
 * Elastic (no arms): acc as it is, there being no state to measure it
 * by (the caller's 1/2 u . f of its loads). */
double visco_energy(const visco_t *v, const band_t *k1, const double *u, double acc,
                    double *work);

/* The length of the packed state (0: elastic). */
int visco_state_len(const visco_t *v);

/* The state (w_k, u_old; SURFACE storage then z_k, zeta; then u_prev,
 * SURFACE zeta_prev, and dt_prev) into x [visco_state_len]: its layout is
 * that of the checkpoint's. */
void visco_state_save(const visco_t *v, double *x);

/* The state back from x, as visco_state_save packed it. */
void visco_state_restore(visco_t *v, const double *x);

/* The viscous displacement of each arm, q_k = u_old - w_k / dE_k, into
 * q [narm n], arm k at q + k n: what a step of no duration leaves as it
 * is (the cycle map's unknowns, doc/theory.md sec. 7). */
void visco_q(const visco_t *v, double *q);

/* max |q(a) - q(b)| of two packed states (visco_state_save's layout at
 * their start). */
double visco_qdist(const visco_t *v, const double *a, const double *b);

/* Arm k's history vector w_k [n], read only (the field files). */
const double *visco_w(const visco_t *v, int k);

/* SURFACE storage: arm k's force-space twin z_k [n] and u_old's, zeta
 * [n], read only (the field files rebuild the fields from them); NULL
 * on FULL storage. */
const double *visco_z(const visco_t *v, int k);
const double *visco_zeta(const visco_t *v);

/* Whether the storage is SURFACE's. */
int visco_surface(const visco_t *v);

/* The state set whole (steady sliding found directly, steady.h): u_old =
 * u [n] and w_k[i] = w[k ldw + i]; no step before (the next one linear). */
void visco_set(visco_t *v, const double *u, const double *w, int ldw);

/* SURFACE storage: the twins set, zeta [n] and z_k[i] = z[k n + i] (no
 * effect on FULL storage). */
void visco_set_twins(visco_t *v, const double *zeta, const double *z);

#endif
