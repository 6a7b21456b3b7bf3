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
 * FULL solvers on the whole banded system; both solve the same equations.
 *
 * Return codes, LAPACK-like: 0 converged; < 0 argument -i is wrong;
 * > 0 a numerical event (enum newton_fail): a reason to cut the step, with
 * msg (NEWTON_MSG chars) saying what and where.
 */
#ifndef RECIP_NEWTON_H
#define RECIP_NEWTON_H

#include "model.h"
#include "sol.h"
#include "surf.h"

#define NEWTON_MSG MODEL_MSG     /* one size: a message of surf or model_factor passes through */

enum newton_fail {
    NEWTON_MAXIT = 1,     /* no convergence within MAXIT iterations */
    NEWTON_SINGULAR = 2,  /* the tangent could not be factored */
    NEWTON_NOCONTACT = 3, /* force control lost every contact node */
    NEWTON_NOMEM = 4,
    NEWTON_NAN = 5        /* a NaN or Inf arose */
};

/* How the solvers iterate: filled once by the caller (path.h reads them
 * from the SOLVER card) and copied into the workspace; the solvers never
 * see the deck. */
typedef struct {
    int maxit;          /* Newton (active-set) iterations per solve, >= 1 */
    double epsabs;      /* converged: a full step with max |du| <= */
    double epsrel;      /*   epsabs + epsrel max |u| (eps) */
    double eta;         /* SURFACE LJ: each linear solve to eta times the
                           Newton residual (inexact Newton), 0 < eta < 1 */
} newton_opts;

typedef struct newton_work newton_work;

/* Workspace for model m (allocated once, outside the stepping loop) with
 * the options *opt (copied); sf is the surface cache for the SURFACE
 * solvers (may be NULL for FULL).  Returns NULL if out of memory. */
newton_work *newton_alloc(model_t *m, surf_t *sf, const newton_opts *opt);

/* Free w; returns NULL. */
newton_work *newton_free(newton_work *w);

/* Save (save = 1) or load the solver state that steers the iterates (the
 * window of interacting nodes, the stored factor), so that a restarted run
 * repeats the uninterrupted one bit for bit.  Returns 0, or 1 on an I/O
 * error or a state that does not fit w. */
int newton_state_io(newton_work *w, FILE *f, int save);

/* Dense factorizations and preconditioned GMRES solves done so far. */
void newton_stats(const newton_work *w, long *nlu, long *ngm, long *ngmit);

/* Unilateral frictionless contact (no adhesion), primal-dual active set.
 * FULL: the active nodes held at the profile as Dirichlet rows of a
 * dpbtrf-factored copy of e K1; SURFACE: dense Cholesky of G on the
 * active nodes.  s->p > 0 marks the initial active set on entry.
 * h: history, [ndof] for FULL, [ns] for SURFACE, or NULL. */
int newton_unilateral_full(newton_work *w, double e, const double *h,
                           int force_ctl, double target, sol_t *s, char *msg);
int newton_unilateral_surface(newton_work *w, double e, const double *h,
                              int force_ctl, double target, sol_t *s,
                              char *msg);

/* Lennard-Jones adhesive contact, Newton from the state in s, the gap
 * kept positive by limiting the step; the nodes whose gap is below the
 * cutoff take part.  FULL: banded LU (dgbtrf) of e K1 - diag(df/du);
 * SURFACE: dense LU of e I - G diag(df/du) on the interacting nodes.
 * prox >= 0 adds prox*(u - s->uy at entry) to the equations: a proximal
 * step that stays stable through a jump (0 for a plain solve). */
int newton_lj_full(newton_work *w, double e, const double *h, int force_ctl,
                   double target, double prox, sol_t *s, char *msg);
int newton_lj_surface(newton_work *w, double e, const double *h,
                      int force_ctl, double target, double prox, sol_t *s,
                      char *msg);

#endif
