/* newton_window.c -- the SURFACE window's linear solves: the LJ tangent's
 * products, its single-precision LU, GMRES preconditioned by an earlier
 * window's factor (doc/theory.md sec. 8). */
#include "newton_impl.h"
#include "krylov.h"
#include "lapack.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Room for an n-by-n single-precision LU factor.  0, or -1 out of memory. */
int newton_reserve_lu(newton_work *w, int n)
{
    float *a, *z;
    if (n <= w->lu_cap) return 0;
    a = realloc(w->lu, (size_t)n * (size_t)n * sizeof(float));
    if (!a) return -1;
    w->lu = a;
    z = realloc(w->lu_vec, (size_t)n * sizeof(float));
    if (!z) return -1;
    w->lu_vec = z;
    w->lu_cap = n;
    return 0;
}

/* ---------------------------------------------------------------------- */
/* LJ, SURFACE path: dense tangent e I - G diag(df/du) on the window      */

/* out = J v for the surface LJ tangent J = ep I - G diag(fp) on the set
 * nodes[0..n-1], bordered (force control) by the column -G fp and the row
 * (-fp, -sum fp).  t has n doubles. */
static void newton_tangent_mv(const newton_work *w, const newton_lj *lj, const double *v,
                              double *out, double *t)
{
    const surf_t *sf = w->sf;
    const int n = lj->n, force = lj->force_ctl;
    const double ep = lj->e + lj->prox;
    int i, k;
    double v_delta = force ? v[n] : 0.0, force_row = 0;
    const size_t first = (size_t)w->window_first;
    const double mone = -1.0, pone = 1.0;
    const int inc = 1;
    char tr = 'N';
    for (i = 0; i < n; i++) out[i] = ep * v[i] - lj->gdforce[i] * v_delta;
    for (k = 0; k < n; k++) {              /* out -= G_SS (fp .* v) */
        t[k] = lj->dforce[k] * v[k];
        force_row -= t[k];
    }
    if (!gtoe_mv(w->toeplitz, w->window_first, n, t, t, NULL, NULL))
        for (i = 0; i < n; i++) out[i] -= t[i];
    else if (w->gmres_single && sf->g_single) { /* half the bytes (see newton_surface_begin) */
        const float fone = 1.0f, fzero = 0.0f;
        const float *gf_win = sf->g_single + first * (size_t)sf->ns + first;
        float *t_single = w->single_vec, *out_single = w->single_vec + n;
        for (k = 0; k < n; k++) t_single[k] = (float)t[k];
        sgemv_(&tr, &n, &n, &fone, gf_win, &sf->ns, t_single, &inc, &fzero, out_single, &inc);
        for (i = 0; i < n; i++) out[i] -= (double)out_single[i];
    } else
        dgemv_(&tr, &n, &n, &mone, sf->g + first * (size_t)sf->ns + first, &sf->ns, t, &inc, &pone,
               out, &inc);
    if (force) out[n] = force_row - lj->dforce_sum * v_delta;
}

/* GMRES's view of the window's tangent and preconditioner */
typedef struct {
    newton_work *w;
    const newton_lj *lj;
} newton_krylov;

static void newton_krylov_op(void *ctx, const double *x, double *y, double *t)
{
    const newton_krylov *c = ctx;
    newton_tangent_mv(c->w, c->lj, x, y, t);
}

static void newton_krylov_prec(void *ctx, double *x)
{
    const newton_krylov *c = ctx;
    krylov_lu_single(c->lj->order, c->w->lu, c->w->ipiv, c->w->lu_vec, x);
}

/* Solve J x = b (b overwritten by x) by GMRES (krylov.h),
 * right-preconditioned by the single-precision LU factor of an earlier
 * tangent held in lu (at 4 iterations a solve, keeping the z_j saves a
 * fifth of the preconditioner's solves).  Returns 0, or 1 if
 * NEWTON_GMRES_MAXIT iterations did not reduce the residual by the factor
 * lj->eta (b left as it was, unless partial). */
static int newton_gmres(newton_work *w, const newton_lj *lj, double *b, double tol_abs, int partial)
{
    newton_krylov c;
    krylov_gmres_t p;
    int rc, iters;
    c.w = w;
    c.lj = lj;
    p.n = lj->order;
    p.m = NEWTON_GMRES_MAXIT;
    p.op = newton_krylov_op;
    p.prec = newton_krylov_prec;
    p.ctx = &c;
    p.work = w->gmres_work;
    rc = krylov_gmres(&p, b, tol_abs, lj->eta, partial, &iters);
    if (iters == 0) return rc;
    w->ngmres_iters += iters;
    w->gmres_last_iters = iters;
    if (iters > w->gmres_fresh_iters) w->gmres_excess += iters - w->gmres_fresh_iters;
    if (!rc || partial) w->ngmres++;
    return rc;
}

/* doubles of w->gmres_work that newton_gmres lays out for order nn: the
 * restarts' room follows (newton.c sizes the work for both) */
static size_t newton_gmres_size_used(int nn)
{
    return krylov_gmres_size(nn, NEWTON_GMRES_MAXIT);
}

/* b = J^-1 b to ETA by GMRES restarted from its last iterate, at most
 * NEWTON_GMRES_RESTARTS times, on the factor held: on an ill-conditioned
 * tangent even its own single-precision factor can leave 30 iterations
 * short.  The first round is newton_gmres's plain solve.  0, or 1 if it
 * still did not converge (b unchanged). */
static int newton_gmres_restarted(newton_work *w, const newton_lj *lj, double *b)
{
    const int nn = lj->order;
    double *x = w->gmres_work + newton_gmres_size_used(nn), *r = x + nn + 1, *t = r + nn + 1;
    double beta = 0, tol, rn;
    int i, k;
    for (i = 0; i < nn; i++) beta += b[i] * b[i];
    tol = lj->eta * sqrt(beta);
    memset(x, 0, (size_t)nn * sizeof(double));
    memcpy(r, b, (size_t)nn * sizeof(double));
    for (k = 0; k <= NEWTON_GMRES_RESTARTS; k++) {
        const int conv = !newton_gmres(w, lj, r, tol, 1);   /* r: this round's correction */
        for (i = 0; i < nn; i++) x[i] += r[i];
        if (!conv) {
            newton_tangent_mv(w, lj, x, r, t);          /* r = b - J x */
            rn = 0;
            for (i = 0; i < nn; i++) {
                r[i] = b[i] - r[i];
                rn += r[i] * r[i];
            }
            if (!(sqrt(rn) <= tol)) continue;
        }
        memcpy(b, x, (size_t)nn * sizeof(double));
        return 0;
    }
    return 1;
}

/* The single-precision LU of this tangent into w->lu.  0, or sgetrf's
 * INFO > 0 with msg (no factor held then). */
static int newton_surface_factor(newton_work *w, const newton_lj *lj, const sol_t *s, char *msg)
{
    const surf_t *sf = w->sf;
    const int n = lj->n, nn = lj->order;
    int i, k, info;
    for (k = 0; k < n; k++) {
        /* the window's nodes are contiguous (newton_select_window): column
         * k's rows are n entries in a row of G's column, or, compressed, of
         * the columns taken from the form NEWTON_G_BLOCK at a time */
        const int kb = k % NEWTON_G_BLOCK;
        const double *ck = sf->compressed ? w->g_block + (size_t)kb * (size_t)n
                                          : sf->col[w->nodes[k]] + w->nodes[0];
        const double dk = lj->dforce[k];
        float *jk = w->lu + (long)k * nn;
        if (sf->compressed && kb == 0)
            gtoe_entries(w->toeplitz, w->nodes[0], n, w->nodes[k],
                         n - k < NEWTON_G_BLOCK ? n - k : NEWTON_G_BLOCK, w->g_block, n);
        for (i = 0; i < n; i++) jk[i] = (float)(-ck[i] * dk);
        jk[k] += (float)(lj->e + lj->prox);
        if (lj->force_ctl) jk[n] = (float)-lj->dforce[k];
    }
    if (lj->force_ctl) {
        for (i = 0; i < n; i++) w->lu[i + (long)n * nn] = (float)-lj->gdforce[i];
        w->lu[n + (long)n * nn] = (float)-lj->dforce_sum;
    }
    w->lu_order = 0;
    sgetrf_(&nn, &nn, w->lu, &nn, w->ipiv, &info);
    if (info) {
        snprintf(msg, NEWTON_MSG, "sgetrf: singular tangent at pivot %d "
                 "(c/eps = %g, delta/eps = %g)", info, s->c, s->delta);
        return info;
    }
    w->lu_order = nn;
    w->lu_bordered = lj->force_ctl;
    w->nfactor++;
    w->gmres_fresh_iters = NEWTON_GMRES_MAXIT;    /* no solve exceeds it: its first  */
    w->gmres_excess = 0;                          /* solve adds no excess */
    return 0;
}

/* The tangent is to be factored afresh: the last solve on the factor held
 * took more than NEWTON_GMRES_REFACTOR iterations, and the iterations the
 * factor cost beyond its first solve's pay for a factor of this order. */
static int newton_refactor_due(const newton_work *w, int nn)
{
    return w->gmres_last_iters > NEWTON_GMRES_REFACTOR &&
           (double)w->gmres_excess >= NEWTON_FACTOR_ITERS_PER_NODE * nn;
}

/* rhs = J^-1 rhs for the tangent J: an earlier factor of the same shape
 * preconditions GMRES (the tangent moves with the indenter) while it
 * serves; else this tangent is factored.  0, or NEWTON_SINGULAR. */
int newton_surface_solve(newton_work *w, const newton_lj *lj, const sol_t *s, double *rhs,
                            char *msg)
{
    int rc;
    if (w->lu_order == lj->order && w->lu_bordered == lj->force_ctl &&
        !newton_refactor_due(w, lj->order) && !newton_gmres(w, lj, rhs, -1.0, 0))
        return 0;
    if (newton_surface_factor(w, lj, s, msg)) return NEWTON_SINGULAR;
    rc = newton_gmres_restarted(w, lj, rhs);   /* no excess counted: see the factor */
    w->gmres_fresh_iters = w->gmres_last_iters;
    if (rc) {
        snprintf(msg, NEWTON_MSG, "GMRES preconditioned by this very "
                 "tangent's factor did not converge: ill-conditioned "
                 "(c/eps = %g, delta/eps = %g)", s->c, s->delta);
        return NEWTON_SINGULAR;
    }
    return 0;
}

