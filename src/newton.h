/* newton.h -- equilibrium of the substrate under the rigid cylinder.
 *
 * The discrete equations (doc/theory.md), unit-modulus stiffness K1,
 * effective modulus e, history vector h (zero for an elastic solve):
 *
 *     K1 (e u + h) = f(u, delta),   f = -trib p(g) on the surface y-dofs,
 *     g = g0 + (x - c)^2 / (2R) - delta - uy  (g0 = eps with adhesion, 0 without),
 *
 * under displacement control (s->delta given) or force control
 * (sum trib p = target, delta the extra unknown bordering the system).
 * The SURFACE solvers work on uy alone, e uy + h_s = G f_s (surf.h); the
 * FULL solvers on the whole banded system; both solve the same equations,
 * and path.h puts each pair behind one table.
 *
 * Options: a newton_opts filled once by the caller (path.h reads it from
 * the SOLVER card) and copied at newton_alloc: the solvers never see the
 * deck.
 *
 * Return codes, LAPACK's three classes: 0 converged; < 0 argument -i is
 * wrong, nothing done; > 0 an event (enum newton_status) that the driver
 * answers, by cutting the step or by stopping (NEWTON_INTERRUPTED).
 *
 * Errors, one convention for newton, surf and model_factor: they print
 * nothing.  Every return > 0 writes what happened and where (c/eps,
 * delta/eps, the pivot, the iteration) into the caller's msg of NEWTON_MSG
 * chars, NUL-terminated; the caller decides where it goes.  A solver that
 * returns > 0 leaves s at its last iterate, not an equilibrium: the
 * driver goes back to its own copy.
 */
#ifndef RECIP_NEWTON_H
#define RECIP_NEWTON_H

#include "model.h"
#include "sol.h"
#include "surf.h"

#define NEWTON_MSG MODEL_MSG     /* one size: a message of surf or model_factor passes through */

enum newton_status {
    NEWTON_MAXIT = 1,     /* no convergence within MAXIT iterations */
    NEWTON_SINGULAR = 2,  /* the tangent (or K1) could not be factored */
    NEWTON_NOCONTACT = 3, /* force control lost every contact node */
    NEWTON_NOMEM = 4,     /* out of memory */
    NEWTON_NAN = 5,       /* a NaN or Inf arose */
    NEWTON_INTERRUPTED = 6, /* opts.stop said so, before an iteration */
    NEWTON_OVERLAP = 7    /* an iterate with a gap <= 0 (a start through the indenter) */
};

/* How the solvers iterate: filled once by the caller and copied into the
 * workspace. */
typedef struct {
    int maxit;          /* Newton (active-set) iterations per solve, >= 1 */
    double epsabs;      /* converged: a full step with max |du| <= */
    double epsrel;      /*   epsabs + epsrel max |u| (eps), or, LJ, two in a
                             row contracting by theta < 1/2 with
                             theta/(1 - theta) |du| within it */
    double eta;         /* SURFACE LJ: each linear solve to eta times the
                           Newton residual (inexact Newton), 0 < eta < 1 */
    int product;        /* SURFACE LJ: the window's products with G by FFT
                           where G is Toeplitz plus low rank (1, gtoe.h), or
                           all by dgemv (0) */
    double step_gap;    /* step limit: a Newton step keeps every gap above
                           this fraction of its value (0 < step_gap < 1) */
    int (*stop)(void *arg); /* polled before every iteration: nonzero
                               returns NEWTON_INTERRUPTED (NULL: never) */
    void *stop_arg;
} newton_opts;

typedef struct newton_work newton_work;

/* The truncation of G's compressed form and of the FFT products,
 * relative to max|G|, for Newton's EPSREL: 1e-2 EPSREL (newton_impl.h's
 * NEWTON_FFT_TOL_PER_EPSREL). */
double newton_g_tol(double epsrel);

/* Workspace for model m (allocated once, outside the stepping loop) with
 * the options *opt (copied); sf is the surface cache for the SURFACE
 * solvers (may be NULL for FULL).  Returns NULL if out of memory. */
newton_work *newton_alloc(model_t *m, surf_t *sf, const newton_opts *opt);

/* Free w; returns NULL. */
newton_work *newton_free(newton_work *w);

/* Save into f, or restore from it, the solver state that steers the
 * iterates (the window of interacting nodes, the stored factor), so that a
 * restarted run repeats the uninterrupted one bit for bit.  Return 0, or
 * 1 on an I/O error or (restore) a state that does not fit w. */
int newton_state_save(const newton_work *w, FILE *f);
int newton_state_restore(newton_work *w, FILE *f);

/* Largest step fraction in (0, 1] that keeps every gap g[k] > 0 at or
 * above keep times its value along the change dg[k] (0 < keep < 1): the
 * step limit of the LJ solves (newton_opts.step_gap). */
double newton_limit(const double *g, const double *dg, int n, double keep);

/* Dense factorizations and preconditioned GMRES solves done so far. */
void newton_stats(const newton_work *w, long *nfactor, long *ngmres, long *ngmres_iters);

/* Add to them the work of a solve that was not made here (lcache.h). */
void newton_stats_add(newton_work *w, long nfactor, long ngmres, long ngmres_iters);

/* Unilateral frictionless contact (no adhesion), primal-dual active set.
 * FULL: the active nodes held at the profile as Dirichlet rows of a
 * dpbtrf-factored copy of e K1; SURFACE: dense Cholesky of G on the
 * active nodes.  s->p > 0 marks the initial active set on entry.
 * h: history, [ndof] for FULL, [ns] for SURFACE, or NULL.
 * [in]     w, e > 0 (-2), h, force_ctl, target (force control: F_n)
 * [in,out] s: the state (FULL: s->u needed, -6); on 0 the equilibrium
 * [out]    msg on > 0.  SURFACE without a surface cache: -1. */
int newton_unilateral_full(newton_work *w, double e, const double *h,
                           int force_ctl, double target, sol_t *s, char *msg);
int newton_unilateral_surface(newton_work *w, double e, const double *h,
                              int force_ctl, double target, sol_t *s,
                              char *msg);

/* Lennard-Jones adhesive contact, Newton from the state in s, the gap
 * kept positive by limiting the step; the nodes whose gap is below the
 * cutoff take part.  FULL: banded LU (dgbtrf) of e K1 - diag(df/du);
 * SURFACE: LU of e I - G diag(df/du) on the interacting nodes,
 * preconditioning GMRES (doc/theory.md sec. 8).
 * prox >= 0 adds prox*(u - s->uy at entry) to the equations: a proximal
 * step that stays stable through a jump (0 for a plain solve).
 * [in]     w, e > 0 (-2), h, force_ctl, target, prox
 * [in,out] s (FULL: s->u needed, -7); on 0 the equilibrium
 * [out]    msg on > 0.  SURFACE without a surface cache: -1. */
int newton_lj_full(newton_work *w, double e, const double *h, int force_ctl,
                   double target, double prox, sol_t *s, char *msg);
int newton_lj_surface(newton_work *w, double e, const double *h,
                      int force_ctl, double target, double prox, sol_t *s,
                      char *msg);

#endif
