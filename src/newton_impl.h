/* newton_impl.h -- the newton module's private parts, shared by its files:
 * the workspace, the LJ solve's data and the table of a path's parts, the
 * small helpers of every solver.  Only newton*.c include it.
 *
 *   newton.c            the workspace, its state for a restart, the counters
 *   newton_active.c     the active-set solvers without adhesion (both paths)
 *   newton_lj.c         the LJ Newton's skeleton: the window, the passes,
 *                       the damped iteration, the step limit, the tests
 *   newton_window.c     the SURFACE window's linear solves: the tangent's
 *                       products, its single-precision LU, GMRES
 *   newton_lj_surface.c the SURFACE path's parts of the LJ Newton
 *   newton_lj_full.c    the FULL path's parts of the LJ Newton
 */
#ifndef RECIP_NEWTON_IMPL_H
#define RECIP_NEWTON_IMPL_H

#include "newton.h"
#include "gtoe.h"

#include <stdio.h>

struct newton_work {
    model_t *m;
    surf_t *sf;           /* SURFACE: the compliance G; NULL for FULL */
    newton_opts opt;
    int ns, ndof;
    double g0;            /* gap offset: eps (1) with adhesion, 0 without */
    /* FULL path */
    band_t *contact_matrix; /* unilateral: e K1, the active dofs Dirichlet rows */
    band_t *lj_tangent;   /* LJ: the general band e K1 - diag(df/du) */
    double *rhs_pair;     /* [2*ndof] two right-hand sides, solved in place */
    double *res_pair;     /* [2*ndof] unilateral: two residuals, then reactions */
    double *k1_operand;   /* [ndof] e u + h (- prox u_entry): what K1 maps to forces */
    double *tangent_diag; /* [ndof] -df/du on the surface y-dofs, else 0 */
    /* both paths */
    double *u_entry;      /* [ndof] the unknowns at the LJ solve's entry (prox) */
    char *active;         /* [ns] unilateral: the active set */
    char *mark;           /* [ns] unilateral: the next active set; LJ: window members */
    int *nodes;           /* [ns] the active (unilateral) or interacting (LJ) nodes */
    double *lj_vectors;   /* [8*(ns+1)] the LJ Newton's dense vectors */
    int window_half;      /* half-width of the interacting window, in nodes */
    /* SURFACE path */
    double *g_active;     /* [g_active_cap^2] G on the active set, then its Cholesky factor */
    int g_active_cap;
    int window_first;     /* nodes is window_first, +1, ... (newton_select_window):
                             G's block is a submatrix */
    float *lu;            /* [lu_cap^2] single-precision LU of an LJ tangent */
    int *ipiv;            /* [ns+1] its pivots */
    float *lu_vec;        /* [lu_cap] a preconditioner solve's vector */
    int lu_cap;
    int lu_order;         /* order of the LU factor held in lu (0: none) */
    int lu_bordered;      /* it was bordered by the force equation */
    double *gmres_work;   /* [newton_gmres_size(ns + 1)] */
    int gmres_single;     /* GMRES applies G in single precision (sf->g_single) */
    float *single_vec;    /* [2*(ns+1)] a vector and its product with g_single */
    gtoe_t *toeplitz;     /* the window's products by FFT (NULL: dgemv); G's
                             compressed form itself when sf holds it so */
    int toeplitz_owned;   /* toeplitz is this workspace's (dense G), not sf's */
    double *g_column;     /* [ns+1] a column of G from the compressed form */
    double *g_block;      /* [(ns+1) NEWTON_G_BLOCK] the window's columns from it */
    long nfactor, ngmres; /* factorizations and GMRES solves done */
    long ngmres_iters;    /* GMRES iterations, all solves */
    int gmres_last_iters; /* iterations of the last GMRES solve */
    int gmres_fresh_iters; /* iterations of the first solve on the factor held */
    long gmres_excess;    /* iterations beyond those, summed over the later
                             solves on that factor */
    /* SURFACE, G compressed, a window of hodlr_window_min() nodes or more:
     * the tangent's factor as a HODLR matrix on a range about the window
     * (newton_window.c) */
    struct hodlr *hodlr;  /* G compressed on the range (NULL: none) */
    int hodlr_held;       /* the factor held (lu_order) is hodlr's, not lu's */
    int hodlr_pending;    /* restored: hodlr and its factor to be made again */
    int hodlr_first, hodlr_count; /* the range */
    double hodlr_e;       /* the factor's e + prox */
    double hodlr_corner;  /* bordered: the corner -sum fp */
    double hodlr_schur;   /* bordered: the corner less r^T A^-1 c */
    int hodlr_min;        /* windows this long or longer: HODLR (hodlr_window_min) */
    double *hodlr_vec;    /* [5 hodlr_count]: the factor's d, the border's
                             column c and row r, z = A^-1 c, a solve's vector */
};

#define NEWTON_GMRES_MAXIT 30    /* GMRES iterations before a fresh factorization */
#define NEWTON_GMRES_RESTARTS 3  /* restarts of GMRES on a fresh factor before the
                                    tangent is called ill-conditioned */
#define NEWTON_GMRES_REFACTOR 6  /* a solve that took more: factor the next tangent
                                    (a stale factor costs more iterations than a
                                    fresh one costs to make: doc/theory.md sec. 8),
                                    once the iterations it cost beyond the fresh
                                    factor's pay for a factor */
#define NEWTON_FACTOR_ITERS_PER_NODE 0.03125 /* a factor of order n costs about
                                    n/32 GMRES iterations (order 2270: 82 ms, an
                                    iteration 0.4 ms of triangular solves and
                                    0.2 ms more; n^3 against n^2) */
#define NEWTON_HODLR_TOL 1e-8    /* its compression, relative to max G(i,i): a
                                    preconditioner about as close as the single-
                                    precision LU (GMRES on the exact products
                                    makes the answer) */
#define NEWTON_HODLR_FACTOR_ITERS 8 /* a HODLR factor costs about this many GMRES
                                    iterations */
#define NEWTON_FFT_TOL_PER_EPSREL 1e-2 /* FFT products accurate to this times EPSREL
                                    max|G| |x|_2: far inside the Newton tolerance,
                                    and at the default EPSREL (1e-10 of max|G|)
                                    just above G's own noise (its middle column is
                                    even to 1e-11 of max|G|) */
#define NEWTON_WINDOW_MARGIN 4   /* nodes the window's half-width holds beyond the set */
#define NEWTON_WINDOW_SHRINK 0.9 /* the window shrinks to the set once the set needs
                         less than this share of its half-width: a glassy
                         contact at high speed is half as long as the loaded
                         one that sized the window (fig6b, V_hat 1000: 46 eps
                         against 106), and a tangent's factor costs n^3, its
                         solves n^2 (that task: 19.8 s of CPU against 31.2 s
                         with a window that only grew, 22.0 s at 0.75) */
#define NEWTON_G_BLOCK 64        /* columns of G taken from its compressed form at once */
#define NEWTON_LJ_PASSES 3       /* LJ: node selections (passes) per solve */
#define NEWTON_PROX_MAXIT 25     /* LJ: iterations of a proximal step at most (newton_lj.c) */
#ifndef NEWTON_DDELTA_MAX
#define NEWTON_DDELTA_MAX 0.5 /* LJ, force control: the largest change of delta in one
                                 Newton iteration, in cutoffs (doc/theory.md sec. 8) */
#endif

/* The gap at surface node i (sol_gap) with this workspace's offset. */
static inline double newton_gap(const newton_work *w, const sol_t *s, int i, double delta,
                                double uy)
{
    return sol_gap(w->g0, w->m, s, i, delta, uy);
}

/* 1 if the caller asked the solver to stop (newton_opts.stop). */
static inline int newton_stopped(const newton_work *w)
{
    return w->opt.stop && w->opt.stop(w->opt.stop_arg);
}

/* NEWTON_INTERRUPTED, saying where. */
static inline int newton_interrupted(const sol_t *s, char *msg)
{
    snprintf(msg, NEWTON_MSG, "interrupted (c/eps = %g, delta/eps = %g)", s->c, s->delta);
    return NEWTON_INTERRUPTED;
}


/* One LJ solve: its data, and the Newton direction at the iterate. */
typedef struct {
    double e, prox;       /* modulus; proximal weight (0: a plain solve) */
    const double *h;      /* history, or NULL */
    int force_ctl;
    double target;        /* force control: the sum of trib p */
    double delta_entry;   /* delta at entry */
    double eta;           /* SURFACE: each linear solve to eta of the residual */
    double eta_tight;     /* the tight value, min(ETA, EPSREL) */
    int n;                /* interacting nodes nodes[0..n-1] */
    int order;            /* SURFACE: n + force_ctl, the tangent's order */
    double *gap;          /* [n] the gaps at the iterate */
    double *dir;          /* [n] the direction's change of uy on the window
                             (SURFACE: [n+1], then of delta) */
    double ddelta;        /* its change of delta (0 under displacement control) */
    double *dgap;         /* [ns] the gaps' change; SURFACE: G f on every node */
    double res_max;       /* max |residual| at the iterate, for the message */
    /* SURFACE */
    double *force;        /* [n] f = -trib p on the window */
    double *dforce;       /* [n] df/du = df/ddelta */
    double dforce_sum;    /* their sum: -dF/ddelta */
    double *gforce;       /* [n] G f on the window */
    double *gdforce;      /* [n] G df/du on the window (force control) */
} newton_lj;

/* The parts of the LJ Newton that differ between the paths. */
typedef struct {
    /* ready a pass on the window lj->n (may be NULL) */
    int (*begin)(newton_work *w, newton_lj *lj, char *msg);
    /* the direction at the iterate s: lj->gap, dir, ddelta, res */
    int (*direction)(newton_work *w, newton_lj *lj, const sol_t *s, int it, char *msg);
    /* s += a times the direction; *du: the largest change, *umax: the
     * largest unknown after it */
    void (*step)(newton_work *w, const newton_lj *lj, sol_t *s, double a, double *du,
                 double *umax);
    /* uy on every surface node once the window's equations hold */
    void (*finish)(newton_work *w, newton_lj *lj, sol_t *s);
    /* a pass that did not converge: 1 to take it again from the entry
     * state (its settings changed), 0 to fail (may be NULL) */
    int (*retry)(newton_work *w, newton_lj *lj, sol_t *s);
    int empty_solved;     /* no interacting node: finish solves the (linear) equations */
} lj_path;

/* 1 if G is held compressed (no dense G: the products, entries and
 * columns come from w->toeplitz). */
static inline int newton_compressed(const newton_work *w)
{
    return w->sf && w->sf->compressed;
}

/* G ready for a SURFACE solve: a compressed G's form made (or, where it
 * could not be, G dense from here on with this workspace's own FFT
 * products).  0, or NEWTON_NOMEM / NEWTON_SINGULAR with msg (newton.c). */
int newton_g_ready(newton_work *w, char *msg);

/* Room for an n-by-n single-precision LU factor.  0, or -1 out of memory
 * (newton_window.c). */
int newton_reserve_lu(newton_work *w, int n);

/* rhs = J^-1 rhs for the SURFACE window's tangent J (newton_window.c).
 * 0, or NEWTON_SINGULAR with msg. */
int newton_surface_solve(newton_work *w, const newton_lj *lj, const sol_t *s, double *rhs,
                         char *msg);

/* The solve's data in lj, its dense vectors in w->lj_vectors (newton_lj.c). */
void newton_lj_init(newton_work *w, newton_lj *lj, double e, const double *h,
                    int force_ctl, double target, double prox, const sol_t *s);

/* The LJ Newton of either path (newton_lj.c): 0, or > 0 with msg. */
int newton_lj_solve(newton_work *w, const lj_path *path, newton_lj *lj, sol_t *s, char *msg);

#endif
