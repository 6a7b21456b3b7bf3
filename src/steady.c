/* steady.c -- steady sliding directly (see steady.h). */
#include "steady.h"
#include "big.h"
#include "krylov.h"
#include "lapack.h"
#include "lj.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define STEADY_WINDOW_PASSES 4 /* window passes: grown when a node outside it interacts */
#define STEADY_MAX_HALVINGS 7  /* continuation steps halved at most this often in a row */
#define STEADY_NRHS 16         /* right-hand sides per banded solve */
#define STEADY_WINDOW_GROWTH 8 /* nodes a later pass's window adds on either side */
/* steady_jump: at most this many proximal steps; c from 1, halved on a
 * success down to C_MIN, x8 on a failure up to C_MAX (then it gives up);
 * a plain Newton is tried once a step moves u by less than NEAR eps */
#define STEADY_JUMP_MAX 400
#define STEADY_JUMP_C_MIN 1e-3
#define STEADY_JUMP_C_MAX 1e8
#define STEADY_JUMP_NEAR 1e-3
#define STEADY_REFINE_MAX 30   /* refinement steps on one single-precision factor (as dsgesv) */
#define STEADY_GMRES_MAXIT 30  /* GMRES iterations on a held factor before a fresh one */
#define STEADY_GMRES_REFACTOR 12 /* a solve that took more: factor the next tangent (at
                                  the slow edge's windows, 3000 nodes, an iteration
                                  costs about a sixteenth of a factor) */

/* The workspace of one solve: the chain of surface nodes from the mesh's
 * right end down to the window's left end, its intervals' coefficients,
 * and the window's response. */
typedef struct {
    const steady_problem *pb;
    const model_t *m;
    const visco_t *vis;
    int nnx, fine_first, ns, narm;
    int window_first, window_len; /* window: fine nodes window_first .. + window_len-1 */
    int nahead;         /* coarse nodes ahead: mesh columns fine_last+1 .. nnx-1 */
    double *decay;      /* [narm*nnx] exp(-dt/tau_k) of the interval j..j+1 */
    double *arm_gain;   /* [narm*nnx] dE_k b_k of the interval */
    double *arm_prev;   /* [narm*nnx] dE_k c_k: u_j+2 - u_j+1's (the quadratic
                           interpolant through the interval before; 0 at the
                           right end) */
    double *modulus;    /* [nnx] E0 + sum dE_k b_k */
    double *g_ahead;    /* [nahead*ns] G(coarse node c, fine node i) = g_ahead[c + i*nahead] */
    double *g_chain;    /* [nnx] a column of G along the chain */
    double *chain_u;    /* [nnx] the sweep's u */
    double *chain_w;    /* [narm*nnx] the sweep's w_k */
    double *response;   /* [n*n] the window's steady response L, column-major */
    double *response_relaxed; /* [n*n] the relaxed response G_WW / E0 */
    double *tangent;    /* [(n+1)^2] */
    int *ipiv;          /* [n+1] */
    float *lu_single;   /* [(n+1)^2] single-precision LU of this or an earlier tangent */
    int *lu_ipiv;       /* [n+1] its pivots */
    int lu_order;       /* its order (0: none) */
    int lu_stale;       /* the last GMRES on it was slow: factor the next tangent */
    double *gmres;      /* [krylov_gmres_size(n+1, STEADY_GMRES_MAXIT)] */
    double *refine;     /* [2(n+1)] the refinement's x and r */
    float *refine_single; /* [n+1] its correction */
    double *vectors;    /* [6*(n+1)] steady_vecs */
    int *nodes;         /* [ns] the window's nodes, then every fine node */
} steady_ws;

/* The equations of one Newton solve: u_W = L(lambda) f(u_W, delta) +
 * prox (u_W - anchor) (and the load). */
typedef struct {
    double lambda;         /* L(lambda) = (1 - lambda) G_WW/E0 + lambda L */
    double prox;           /* proximal weight (0: a plain Newton) */
    const double *anchor;  /* [n] the u it pulls towards (prox > 0) */
} steady_eq;

/* A Newton iterate's vectors on the window (in ws->vectors). */
typedef struct {
    double *gap, *force, *dforce; /* [n] gaps, f = -trib p, df/du = df/ddelta */
    double fsum, dforce_sum;      /* sum trib p, sum df/du */
    double *res;                  /* [n+1] the residual, then the Newton step */
    double *lforce;               /* [n] L(lambda) f */
    double *dgap;                 /* [n] the step's change of the gaps */
} steady_vecs;

static void steady_ws_free(steady_ws *ws)
{
    free(ws->decay); free(ws->arm_gain); free(ws->arm_prev); free(ws->modulus); free(ws->g_ahead);
    free(ws->g_chain); free(ws->chain_u); free(ws->chain_w); big_free(ws->response);
    big_free(ws->response_relaxed); big_free(ws->tangent); free(ws->ipiv); free(ws->vectors);
    big_free(ws->lu_single); free(ws->lu_ipiv); free(ws->refine); free(ws->refine_single);
    free(ws->gmres);
    free(ws->nodes);
}

/* The chain's workspace for the problem pb, vis, on ns fine nodes (the
 * window's parts come with steady_response).  0, or -1 out of memory. */
static int steady_ws_alloc(steady_ws *ws, const steady_problem *pb, const visco_t *vis, int ns)
{
    const mesh_t *me = pb->m->mesh;
    size_t nnx;
    memset(ws, 0, sizeof *ws);
    ws->pb = pb;
    ws->m = pb->m;
    ws->vis = vis;
    ws->nnx = me->nnx;
    ws->fine_first = me->fine_first;
    ws->ns = ns;
    ws->narm = visco_narm(vis);
    ws->nahead = me->nnx - 1 - me->fine_last;
    nnx = (size_t)ws->nnx;
    ws->decay = malloc((size_t)ws->narm * nnx * sizeof(double));
    ws->arm_gain = malloc((size_t)ws->narm * nnx * sizeof(double));
    ws->arm_prev = malloc((size_t)ws->narm * nnx * sizeof(double));
    ws->modulus = malloc(nnx * sizeof(double));
    ws->g_ahead = malloc((size_t)(ws->nahead > 0 ? ws->nahead : 1) * (size_t)ns * sizeof(double));
    ws->g_chain = malloc(nnx * sizeof(double));
    ws->chain_u = malloc(nnx * sizeof(double));
    ws->chain_w = malloc((size_t)ws->narm * nnx * sizeof(double));
    ws->nodes = malloc((size_t)ns * sizeof(int));
    return ws->decay && ws->arm_gain && ws->arm_prev && ws->modulus && ws->g_ahead && ws->g_chain &&
           ws->chain_u && ws->chain_w && ws->nodes ? 0 : -1;
}

/* The intervals' coefficients at speed v: a material point takes
 * (x_j+1 - x_j)/v to pass from node j+1 to node j, after (x_j+2 -
 * x_j+1)/v from node j+2 (visco_step_coef: the time step's own scheme). */
static void steady_coefficients(steady_ws *ws, double v)
{
    const mesh_t *me = ws->m->mesh;
    const visco_t *vis = ws->vis;
    int j, k;
    for (j = 0; j < ws->nnx - 1; j++) {
        double dt = (me->x[j + 1] - me->x[j]) / v;
        double dtprev = j + 2 < ws->nnx ? (me->x[j + 2] - me->x[j + 1]) / v : 0.0;
        ws->modulus[j] = visco_e0(vis);
        for (k = 0; k < ws->narm; k++) {
            size_t q = (size_t)k * (size_t)ws->nnx + (size_t)j;
            double de, a, b, c;
            visco_arm(vis, k, &de, NULL);
            visco_step_coef(vis, k, dt, dtprev, &a, &b, &c);
            ws->decay[q] = a;
            ws->arm_gain[q] = de * b;
            ws->arm_prev[q] = de * c;
            ws->modulus[j] += de * b;
        }
    }
}

/* Rows of K1^-1 at the surface nodes ahead of the fine zone, on the fine
 * zone's columns: one banded solve each (K1 symmetric).  0, -1 out of
 * memory, > 0 K1 would not factor (msg). */
static int steady_rows_ahead(steady_ws *ws, char *msg)
{
    model_t *m = ws->pb->m;
    const mesh_t *me = m->mesh;
    double *buf;
    int c0, c, i, info;
    if (ws->nahead == 0) return 0;
    if ((info = model_factor(m, msg))) return info;
    buf = big_calloc((size_t)STEADY_NRHS * (size_t)me->ndof, sizeof(double));
    if (!buf) return -1;
    for (c0 = 0; c0 < ws->nahead; c0 += STEADY_NRHS) {
        int nb = ws->nahead - c0 < STEADY_NRHS ? ws->nahead - c0 : STEADY_NRHS;
        memset(buf, 0, (size_t)nb * (size_t)me->ndof * sizeof(double));
        for (c = 0; c < nb; c++)
            buf[(size_t)c * (size_t)me->ndof + (size_t)mesh_sdof(me, me->fine_last + 1 + c0 + c, 1)] = 1;
        if ((info = band_solve(m->k1f, buf, nb))) {
            big_free(buf);
            if (info == -2) return -1;
            snprintf(msg, NEWTON_MSG, "the banded solve for the nodes ahead of the fine zone "
                     "failed (INFO %d)", info);
            return NEWTON_SINGULAR;
        }
        for (c = 0; c < nb; c++)
            for (i = 0; i < ws->ns; i++)
                ws->g_ahead[(size_t)(c0 + c) + (size_t)i * (size_t)ws->nahead] =
                    buf[(size_t)c * (size_t)me->ndof + (size_t)mesh_sdof(me, me->fine_first + i, 1)];
    }
    big_free(buf);
    return 0;
}

/* The steady sweep: u and w_k on mesh columns jlo .. nnx-1 from the
 * elastic responses g (by mesh column), the right end relaxed. */
static void steady_sweep(steady_ws *ws, const double *g, int jlo)
{
    const int nnx = ws->nnx;
    double w[VISCO_MAXARM];
    int j, k;
    ws->chain_u[nnx - 1] = g[nnx - 1] / visco_e0(ws->vis);
    for (k = 0; k < ws->narm; k++)
        w[k] = ws->chain_w[(size_t)k * (size_t)nnx + (size_t)nnx - 1] = 0;
    for (j = nnx - 2; j >= jlo; j--) {
        double h = 0, dprev = j + 2 < nnx ? ws->chain_u[j + 2] - ws->chain_u[j + 1] : 0.0;
        for (k = 0; k < ws->narm; k++) {
            size_t q = (size_t)k * (size_t)nnx + (size_t)j;
            h += ws->decay[q] * w[k] - ws->arm_gain[q] * ws->chain_u[j + 1] +
                 ws->arm_prev[q] * dprev;
        }
        ws->chain_u[j] = (g[j] - h) / ws->modulus[j];
        for (k = 0; k < ws->narm; k++) {
            size_t q = (size_t)k * (size_t)nnx + (size_t)j;
            w[k] = ws->decay[q] * w[k] + ws->arm_gain[q] * (ws->chain_u[j] - ws->chain_u[j + 1]) +
                   ws->arm_prev[q] * dprev;
            ws->chain_w[q] = w[k];
        }
    }
}

/* Column ik (a fine node) of G along the chain, by mesh column, from
 * column jlo up. */
static void steady_g_chain(steady_ws *ws, int ik, int jlo)
{
    const double *col = ws->pb->sf->col[ik];
    const size_t ahead_col = (size_t)ik * (size_t)ws->nahead;
    int j;
    for (j = jlo; j < ws->nnx; j++) {
        int i = j - ws->fine_first;
        ws->g_chain[j] = i < ws->ns ? col[i] : ws->g_ahead[(size_t)(i - ws->ns) + ahead_col];
    }
}

/* L and G_WW / E0 on the window; 0 or -1 out of memory. */
static int steady_response(steady_ws *ws)
{
    const int n = ws->window_len, jlo = ws->fine_first + ws->window_first;
    int k, i;
    big_free(ws->response); big_free(ws->response_relaxed); big_free(ws->tangent);
    free(ws->ipiv); free(ws->vectors);
    big_free(ws->lu_single); free(ws->lu_ipiv); free(ws->refine); free(ws->refine_single);
    free(ws->gmres);
    ws->lu_order = 0;
    ws->gmres = malloc(krylov_gmres_size(n + 1, STEADY_GMRES_MAXIT) * sizeof(double));
    ws->lu_single = big_calloc((size_t)(n + 1) * (size_t)(n + 1), sizeof(float));
    ws->lu_ipiv = malloc((size_t)(n + 1) * sizeof(int));
    ws->refine = malloc(2 * (size_t)(n + 1) * sizeof(double));
    ws->refine_single = malloc((size_t)(n + 1) * sizeof(float));
    ws->response = big_calloc((size_t)n * (size_t)n, sizeof(double));
    ws->response_relaxed = big_calloc((size_t)n * (size_t)n, sizeof(double));
    ws->tangent = big_calloc((size_t)(n + 1) * (size_t)(n + 1), sizeof(double));
    ws->ipiv = malloc((size_t)(n + 1) * sizeof(int));
    ws->vectors = malloc(6 * (size_t)(n + 1) * sizeof(double));
    if (!ws->response || !ws->response_relaxed || !ws->tangent || !ws->ipiv || !ws->vectors ||
        !ws->lu_single || !ws->lu_ipiv || !ws->refine || !ws->refine_single || !ws->gmres)
        return -1;
    for (k = 0; k < n; k++) {
        steady_g_chain(ws, ws->window_first + k, jlo);
        steady_sweep(ws, ws->g_chain, jlo);
        for (i = 0; i < n; i++) {
            ws->response[(size_t)i + (size_t)k * (size_t)n] = ws->chain_u[jlo + i];
            ws->response_relaxed[(size_t)i + (size_t)k * (size_t)n] =
                ws->g_chain[jlo + i] / visco_e0(ws->vis);
        }
    }
    return 0;
}

/* The gap at fine node i for uy and delta (steady_solve needs adhesion). */
static double steady_gap(const model_t *m, const sol_t *s, int i, double delta, double uy)
{
    return sol_gap(1.0, m, s, i, delta, uy);
}

/* The iterate's vectors in ws->vectors. */
static steady_vecs steady_vecs_of(const steady_ws *ws)
{
    const int n1 = ws->window_len + 1;
    steady_vecs v;
    v.gap = ws->vectors;
    v.force = v.gap + n1;
    v.dforce = v.force + n1;
    v.res = v.dforce + n1;
    v.lforce = v.res + n1;
    v.dgap = v.lforce + n1;
    v.fsum = v.dforce_sum = 0;
    return v;
}

/* Gaps, forces and their derivatives on the window at s.  0, or
 * NEWTON_OVERLAP (msg) when a gap closed. */
static int steady_forces(const steady_ws *ws, const sol_t *s, steady_vecs *v, char *msg)
{
    const model_t *m = ws->m;
    const int i0 = ws->window_first;
    int k;
    v->fsum = v->dforce_sum = 0;
    for (k = 0; k < ws->window_len; k++) {
        double p, dp;
        v->gap[k] = steady_gap(m, s, i0 + k, s->delta, s->uy[i0 + k]);
        if (!(v->gap[k] > 0)) {
            snprintf(msg, NEWTON_MSG, "a gap closed (x/eps = %g, c/eps = %g)", s->xs[i0 + k], s->c);
            return NEWTON_OVERLAP;
        }
        p = lj_p(m->dgamma, v->gap[k], m->cutoff, &dp);
        v->force[k] = -s->trib[i0 + k] * p;
        v->dforce[k] = s->trib[i0 + k] * dp;      /* df/du = df/ddelta */
        v->fsum += s->trib[i0 + k] * p;
        v->dforce_sum += v->dforce[k];
    }
    return 0;
}

/* The residual u - L f (+ prox (u - anchor)) into v->res and the tangent
 * I - L diag(df) (+ prox I) into ws->tangent, bordered under force
 * control by the load's row and the delta column. */
static void steady_assemble(steady_ws *ws, const steady_eq *eq, const sol_t *s, steady_vecs *v)
{
    const int n = ws->window_len, force_ctl = ws->pb->force_ctl, nn = n + (force_ctl ? 1 : 0);
    const double lam = eq->lambda, prox = eq->prox;
    double *jd = ws->tangent + (size_t)n * (size_t)nn;      /* force control's column */
    int i, k;
    for (i = 0; i < n; i++) v->lforce[i] = 0;
    if (force_ctl)
        for (i = 0; i < n; i++) jd[i] = 0;
    for (k = 0; k < n; k++) {
        const double *lk = ws->response + (size_t)k * (size_t)n;
        const double *l0k = ws->response_relaxed + (size_t)k * (size_t)n;
        double *jk = ws->tangent + (size_t)k * (size_t)nn;
        for (i = 0; i < n; i++) {
            double lik = lam * lk[i] + (1 - lam) * l0k[i];
            v->lforce[i] += lik * v->force[k];
            jk[i] = -lik * v->dforce[k];
        }
        if (force_ctl) {        /* the delta column: -L df, summed in step */
            jk[n] = -v->dforce[k];
            for (i = 0; i < n; i++) jd[i] += jk[i];
        }
        jk[k] += 1 + prox;
    }
    for (i = 0; i < n; i++) {
        const double u = s->uy[ws->window_first + i];
        v->res[i] = -(u - v->lforce[i] + (prox > 0 ? prox * (u - eq->anchor[i]) : 0.0));
    }
    if (force_ctl) {
        jd[n] = -v->dforce_sum;
        v->res[n] = -(v->fsum - ws->pb->target);
    }
}

/* ws->lu_single = the single-precision LU of the tangent (order nn).
 * 0, or sgetrf's INFO (no factor held then). */
static int steady_factor_single(steady_ws *ws, int nn)
{
    const size_t len = (size_t)nn * (size_t)nn;
    size_t q;
    int info;
    for (q = 0; q < len; q++) ws->lu_single[q] = (float)ws->tangent[q];
    sgetrf_(&nn, &nn, ws->lu_single, &nn, ws->lu_ipiv, &info);
    ws->lu_order = info ? 0 : nn;
    return info;
}

/* b = A^-1 b to double precision for the tangent A (order nn), by
 * iterative refinement on the single-precision LU held, as LAPACK's
 * dsgesv refines: x += LU^-1 r, r = b - A x, until |r| <= cte |x| (max
 * norms; cte = sqrt(nn) |A| eps, steady_refine_cte).  The LU of an
 * earlier iterate's tangent serves as long as the refinement converges;
 * a factor made at half dgetrf's cost and reused saves most of the
 * solve.  1 if it did not converge (b unchanged), else 0. */
static int steady_refine(steady_ws *ws, int nn, double cte, double *b)
{
    const double *a = ws->tangent, mone = -1.0, pone = 1.0;
    double *x = ws->refine, *r = ws->refine + nn, rprev = HUGE_VAL;
    float *d = ws->refine_single;
    const int one = 1;
    int i, it, info;
    char tr = 'N';
    memset(x, 0, (size_t)nn * sizeof(double));
    memcpy(r, b, (size_t)nn * sizeof(double));
    for (it = 0; it < STEADY_REFINE_MAX; it++) {
        double rnrm = 0, xnrm = 0;
        for (i = 0; i < nn; i++) d[i] = (float)r[i];
        sgetrs_(&tr, &nn, &one, ws->lu_single, &nn, ws->lu_ipiv, d, &nn, &info);
        for (i = 0; i < nn; i++) x[i] += (double)d[i];
        memcpy(r, b, (size_t)nn * sizeof(double));
        dgemv_(&tr, &nn, &nn, &mone, a, &nn, x, &one, &pone, r, &one);
        for (i = 0; i < nn; i++) {
            rnrm = fmax(rnrm, fabs(r[i]));
            xnrm = fmax(xnrm, fabs(x[i]));
        }
        if (!isfinite(rnrm)) return 1;
        if (rnrm <= xnrm * cte) {
            memcpy(b, x, (size_t)nn * sizeof(double));
            return 0;
        }
        if (rnrm > 0.5 * rprev) return 1;       /* stalled: the factor no longer serves */
        rprev = rnrm;
    }
    return 1;
}

/* steady_refine's bound for the tangent (order nn): sqrt(nn) |A|_inf eps,
 * the row sums gathered column by column (ws->refine as their room). */
static double steady_refine_cte(steady_ws *ws, int nn)
{
    const double *a = ws->tangent;
    double *row = ws->refine, anrm = 0;
    int i, k;
    memset(row, 0, (size_t)nn * sizeof(double));
    for (k = 0; k < nn; k++)
        for (i = 0; i < nn; i++) row[i] += fabs(a[(size_t)i + (size_t)k * (size_t)nn]);
    for (i = 0; i < nn; i++) anrm = fmax(anrm, row[i]);
    return sqrt((double)nn) * anrm * DBL_EPSILON * 0.5;
}

/* GMRES's view of the tangent (order nn) and of the factor held */
typedef struct {
    steady_ws *ws;
    int nn;
} steady_krylov;

static void steady_krylov_op(void *ctx, const double *x, double *y, double *t)
{
    const steady_krylov *c = ctx;
    const double pone = 1.0, zero = 0.0;
    const int one = 1;
    char tr = 'N';
    (void)t;
    dgemv_(&tr, &c->nn, &c->nn, &pone, c->ws->tangent, &c->nn, x, &one, &zero, y, &one);
}

static void steady_krylov_prec(void *ctx, double *x)
{
    const steady_krylov *c = ctx;
    krylov_lu_single(c->nn, c->ws->lu_single, c->ws->lu_ipiv, c->ws->refine_single, x);
}

/* v->res = the Newton step, tangent \ residual (order nn), to ETA of it by
 * GMRES preconditioned by the factor held (an earlier iterate's tangent:
 * the inexact Newton of the window's solves).  0, or 1 if there is none
 * or it no longer serves (v->res unchanged). */
static int steady_gmres(steady_ws *ws, int nn, steady_vecs *v)
{
    steady_krylov c;
    krylov_gmres_t p;
    int rc, iters;
    if (ws->lu_order != nn || ws->lu_stale) return 1;
    c.ws = ws;
    c.nn = nn;
    p.n = nn;
    p.m = STEADY_GMRES_MAXIT;
    p.op = steady_krylov_op;
    p.prec = steady_krylov_prec;
    p.ctx = &c;
    p.work = ws->gmres;
    rc = krylov_gmres(&p, v->res, -1.0, ws->pb->opt->eta, 0, &iters);
    ws->lu_stale = iters > STEADY_GMRES_REFACTOR;
    return rc;
}

/* v->res = the Newton step, tangent \ residual: GMRES on the
 * single-precision factor held while it serves (steady_gmres), else
 * steady_refine on a factor made from this tangent, dgetrf's LU as the
 * last resort.  0, or NEWTON_NAN (a residual not finite at iteration it)
 * / NEWTON_SINGULAR, with msg. */
static int steady_linear_solve(steady_ws *ws, const sol_t *s, steady_vecs *v, int it, char *msg)
{
    const int nn = ws->window_len + (ws->pb->force_ctl ? 1 : 0), one = 1;
    double cte;
    int i, info;
    char tr = 'N';
    for (i = 0; i < nn; i++)
        if (!isfinite(v->res[i])) {
            snprintf(msg, NEWTON_MSG, "residual not finite at iteration %d (c/eps = %g)",
                     it, s->c);
            return NEWTON_NAN;
        }
    if (!steady_gmres(ws, nn, v)) return 0;
    cte = steady_refine_cte(ws, nn);
    ws->lu_stale = 0;
    if (!steady_factor_single(ws, nn) && !steady_refine(ws, nn, cte, v->res)) return 0;
    ws->lu_order = 0;
    dgetrf_(&nn, &nn, ws->tangent, &nn, ws->ipiv, &info);
    if (info == 0) dgetrs_(&tr, &nn, &one, ws->tangent, &nn, ws->ipiv, v->res, &nn, &info);
    if (info) {
        snprintf(msg, NEWTON_MSG, "dgetrf: singular tangent at pivot %d (c/eps = %g, "
                 "delta/eps = %g)", info, s->c, s->delta);
        return NEWTON_SINGULAR;
    }
    return 0;
}

/* s += the step v->res, limited to keep the gaps positive (step_gap).
 * 1 if it was a full step within the tolerance (converged), else 0. */
static int steady_apply(const steady_ws *ws, sol_t *s, steady_vecs *v)
{
    const newton_opts *opt = ws->pb->opt;
    const int n = ws->window_len, force_ctl = ws->pb->force_ctl, i0 = ws->window_first;
    const double *r = v->res;
    double umax = fabs(s->delta), dmax = 0, alpha;
    int k;
    for (k = 0; k < n; k++) v->dgap[k] = -(r[k] + (force_ctl ? r[n] : 0.0));
    alpha = newton_limit(v->gap, v->dgap, n, opt->step_gap);
    for (k = 0; k < n; k++) {
        s->uy[i0 + k] += alpha * r[k];
        umax = fmax(umax, fabs(s->uy[i0 + k]));
        dmax = fmax(dmax, fabs(alpha * r[k]));
    }
    if (force_ctl) {
        s->delta += alpha * r[n];
        dmax = fmax(dmax, fabs(alpha * r[n]));
    }
    return alpha == 1.0 && dmax <= opt->epsabs + opt->epsrel * umax;
}

/* Newton on the equations eq from s.  0, NEWTON_MAXIT, NEWTON_OVERLAP,
 * NEWTON_SINGULAR, NEWTON_NAN (msg); iterations added to *iters. */
static int steady_newton(steady_ws *ws, const steady_eq *eq, sol_t *s, int *iters, char *msg)
{
    const int maxit = ws->pb->opt->maxit;
    steady_vecs v = steady_vecs_of(ws);
    int it, rc, done;
    for (it = 0; it < maxit; it++) {
        if ((rc = steady_forces(ws, s, &v, msg))) return rc;
        steady_assemble(ws, eq, s, &v);
        if ((rc = steady_linear_solve(ws, s, &v, it, msg))) return rc;
        done = steady_apply(ws, s, &v);
        (*iters)++;
        if (done) return 0;
    }
    snprintf(msg, NEWTON_MSG, "no convergence in %d iterations (lambda = %g, c/eps = %g, "
             "delta/eps = %g)", maxit, eq->lambda, s->c, s->delta);
    return NEWTON_MAXIT;
}

/* The window: the nodes within the cutoff in s, and a quarter of their
 * span on either side (the steady contact sits off the relaxed one). */
static int steady_window(steady_ws *ws, const sol_t *s, int *i0, int *n)
{
    int i, lo = -1, hi = -1, pad;
    for (i = 0; i < s->ns; i++)
        if (steady_gap(ws->m, s, i, s->delta, s->uy[i]) < ws->m->cutoff) {
            if (lo < 0) lo = i;
            hi = i;
        }
    if (lo < 0) return 0;
    pad = (hi - lo) / 4 + 4;
    lo = lo - pad < 0 ? 0 : lo - pad;
    hi = hi + pad > s->ns - 1 ? s->ns - 1 : hi + pad;
    *i0 = lo;
    *n = hi - lo + 1;
    return 1;
}

/* 1 if the window holds every fine node within the cutoff. */
static int steady_window_holds(const steady_ws *ws, const sol_t *s)
{
    int i;
    for (i = 0; i < s->ns; i++)
        if ((i < ws->window_first || i >= ws->window_first + ws->window_len) &&
            steady_gap(ws->m, s, i, s->delta, s->uy[i]) < ws->m->cutoff)
            return 0;
    return 1;
}

/* s and vis from the window's converged forces: u and w_k by the sweep on
 * the whole fine zone.  Their force-space twins (visco.h) are zeta =
 * G^-1 u and z_k = G^-1 w_k on the fine zone, so that u = G zeta and w_k =
 * G z_k hold there (to rounding) and the energy books agree with the
 * history: the wake's part from behind the fine zone, which its nodes
 * cannot hold, becomes forces near its left end that relax as the wake
 * does.  They come from K1 (surf_solve_g: a banded factor, where G's
 * dense Cholesky costs ns^3/3).  0, or NEWTON_NOMEM / NEWTON_SINGULAR
 * (msg). */
static int steady_export(steady_ws *ws, sol_t *s, visco_t *vis, char *msg)
{
    const model_t *m = ws->m;
    surf_t *sf = ws->pb->sf;
    const int ns = ws->ns, nnx = ws->nnx, n = ws->window_len, nrhs = ws->narm + 1;
    double *rhs = NULL;
    int i, j, k, info;
    for (j = ws->fine_first; j < nnx; j++) ws->g_chain[j] = 0;
    for (k = 0; k < n; k++) {
        int ik = ws->window_first + k;
        double fk = -s->trib[ik] * lj_p(m->dgamma, steady_gap(m, s, ik, s->delta, s->uy[ik]),
                                        m->cutoff, NULL);
        for (i = 0; i < ns; i++) ws->g_chain[ws->fine_first + i] += sf->col[ik][i] * fk;
        for (i = 0; i < ws->nahead; i++)
            ws->g_chain[ws->fine_first + ns + i] +=
                ws->g_ahead[(size_t)i + (size_t)ik * (size_t)ws->nahead] * fk;
    }
    steady_sweep(ws, ws->g_chain, ws->fine_first);
    s->fn = 0;
    for (i = 0; i < ns; i++) {
        s->uy[i] = ws->chain_u[ws->fine_first + i];
        s->g[i] = steady_gap(m, s, i, s->delta, s->uy[i]);
        s->p[i] = lj_p(m->dgamma, s->g[i], m->cutoff, NULL);
        s->fn += s->trib[i] * s->p[i];
    }
    visco_set(vis, s->uy, ws->chain_w + ws->fine_first, nnx);
    if (!visco_surface(vis)) return 0;
    rhs = malloc((size_t)ns * (size_t)nrhs * sizeof(double));
    if (!rhs) return NEWTON_NOMEM;
    memcpy(rhs, s->uy, (size_t)ns * sizeof(double));
    for (k = 0; k < ws->narm; k++)
        memcpy(rhs + (size_t)(k + 1) * (size_t)ns,
               ws->chain_w + (size_t)k * (size_t)nnx + (size_t)ws->fine_first, (size_t)ns * sizeof(double));
    info = surf_solve_g(sf, rhs, nrhs, msg);
    if (info == 0) visco_set_twins(vis, rhs, rhs + ns);
    free(rhs);
    if (info < 0) return NEWTON_NOMEM;
    return info ? NEWTON_SINGULAR : 0;
}

/* The continuation stalled at a fold: proximal steps at lambda = 1 from
 * s, each the equations plus c (u - u_prev) pulling towards the last
 * iterate (an implicit relaxation of u towards L f(u), the steady
 * sliding's own), c halved as they succeed and raised eightfold when one
 * fails, until a plain Newton converges: the steady state on the other
 * side.  keep: workspace.  0, or the last failure's code (msg). */
static int steady_jump(steady_ws *ws, sol_t *s, sol_t *keep, steady_stats *st, char *msg)
{
    const int n = ws->window_len;
    double *anchor = malloc((size_t)n * sizeof(double));
    steady_eq prox = { 1.0, 1.0, anchor };
    const steady_eq plain = { 1.0, 0.0, NULL };
    int k, i, rc = NEWTON_MAXIT;
    if (!anchor) return NEWTON_NOMEM;
    for (k = 0; k < STEADY_JUMP_MAX; k++) {
        double dmax = 0;
        for (i = 0; i < n; i++) anchor[i] = s->uy[ws->window_first + i];
        sol_copy(keep, s, 0);
        rc = steady_newton(ws, &prox, s, &st->iters, msg);
        st->jumps++;
        if (rc) {
            sol_copy(s, keep, 0);
            prox.prox *= 8;
            if (prox.prox > STEADY_JUMP_C_MAX) break;
            continue;
        }
        for (i = 0; i < n; i++) dmax = fmax(dmax, fabs(s->uy[ws->window_first + i] - anchor[i]));
        if (dmax < STEADY_JUMP_NEAR) {
            sol_copy(keep, s, 0);
            rc = steady_newton(ws, &plain, s, &st->iters, msg);
            if (!rc) break;
            sol_copy(s, keep, 0);
        }
        prox.prox = fmax(0.5 * prox.prox, STEADY_JUMP_C_MIN);
    }
    free(anchor);
    return rc;
}

/* A pass's window: the nodes within the cutoff in s with their margin
 * (steady_window), on a later pass grown to hold the last window too;
 * G's columns there and the window's responses.  0, or NEWTON_NOCONTACT
 * / NEWTON_NOMEM / NEWTON_SINGULAR (msg). */
static int steady_pass_window(steady_ws *ws, const sol_t *s, int pass, steady_stats *st,
                              char *msg)
{
    const int grow = STEADY_WINDOW_GROWTH;
    int i, i0, n, rc;
    if (!steady_window(ws, s, &i0, &n)) {
        snprintf(msg, NEWTON_MSG, "no surface node within the cutoff (c/eps = %g, "
                 "delta/eps = %g)", s->c, s->delta);
        return NEWTON_NOCONTACT;
    }
    if (pass > 0) {
        int last = ws->window_first + ws->window_len;
        int lo = i0 < ws->window_first ? i0 : ws->window_first, hi = i0 + n > last ? i0 + n : last;
        i0 = lo - grow < 0 ? 0 : lo - grow;
        n = (hi + grow > ws->ns ? ws->ns : hi + grow) - i0;
    }
    ws->window_first = i0;
    ws->window_len = n;
    st->window = n;
    for (i = 0; i < n; i++) ws->nodes[i] = i0 + i;
    if ((rc = surf_need(ws->pb->sf, ws->nodes, n, msg)))
        return rc < 0 ? NEWTON_NOMEM : NEWTON_SINGULAR;
    return steady_response(ws) ? NEWTON_NOMEM : 0;
}

/* Continuation from the relaxed contact (lambda = 0, what s holds on the
 * first pass) to steady sliding (lambda = 1), the step doubled on a
 * success and halved on a failure; a fold of the branch (STEADY_MAX_HALVINGS
 * halvings in a row) is crossed by steady_jump.  A later pass starts from
 * the last pass's answer.  keep: workspace.  0, or the failure's code. */
static int steady_continue(steady_ws *ws, sol_t *s, sol_t *keep, steady_stats *st, char *msg)
{
    steady_eq eq = { 0.0, 0.0, NULL };
    double lam = 0, dlam = 1;
    int halved = 0, rc;
    sol_copy(keep, s, 0);
    while (lam < 1) {
        eq.lambda = fmin(1.0, lam + dlam);
        rc = steady_newton(ws, &eq, s, &st->iters, msg);
        st->lambdas++;
        if (rc == 0) {
            lam = eq.lambda;
            sol_copy(keep, s, 0);
            dlam = fmin(1.0, 2 * dlam);
            halved = 0;
            continue;
        }
        sol_copy(s, keep, 0);
        if (++halved > STEADY_MAX_HALVINGS) return steady_jump(ws, s, keep, st, msg);
        dlam *= 0.5;
    }
    return 0;
}

int steady_solve(const steady_problem *pb, visco_t *vis, sol_t *s, steady_stats *st, char *msg)
{
    steady_ws ws;
    sol_t *keep = NULL, *entry = NULL;
    int rc = 0, pass;
    memset(st, 0, sizeof *st);
    memset(&ws, 0, sizeof ws);
    if (!pb->m->adhesion || !vis || visco_narm(vis) == 0 || !(pb->v > 0) || !pb->sf) return -1;
    rc = steady_ws_alloc(&ws, pb, vis, s->ns);
    st->ahead = ws.nahead;
    keep = sol_alloc(pb->m, 0);
    entry = sol_alloc(pb->m, 0);
    if (rc || !keep || !entry) {
        rc = NEWTON_NOMEM;
        goto done;
    }
    if ((rc = steady_rows_ahead(&ws, msg))) {
        rc = rc < 0 ? NEWTON_NOMEM : NEWTON_SINGULAR;
        goto done;
    }
    steady_coefficients(&ws, pb->v);
    sol_copy(entry, s, 0);
    for (pass = 0; pass < STEADY_WINDOW_PASSES; pass++) {
        if ((rc = steady_pass_window(&ws, s, pass, st, msg))) goto done;
        if ((rc = steady_continue(&ws, s, keep, st, msg))) goto done;
        if ((rc = steady_export(&ws, s, vis, msg))) goto done;
        if (steady_window_holds(&ws, s)) break;
    }
    if (pass == STEADY_WINDOW_PASSES) {
        snprintf(msg, NEWTON_MSG, "the interacting nodes kept growing beyond %d nodes "
                 "(c/eps = %g)", st->window, s->c);
        rc = NEWTON_MAXIT;
    }
done:
    if (rc && entry) sol_copy(s, entry, 0);
    sol_free(keep);
    sol_free(entry);
    steady_ws_free(&ws);
    return rc;
}
