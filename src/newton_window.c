/* newton_window.c -- the SURFACE window's linear solves: the LJ tangent's
 * products, its single-precision LU, GMRES preconditioned by an earlier
 * window's factor (doc/theory.md sec. 8). */
#include "newton_impl.h"
#include "hodlr.h"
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

/* x = M^-1 x for the HODLR factor held, M = [A c; r^T corner] on the
 * range (the border when the factor was bordered): the window's x set into
 * the range, zero elsewhere.  On the factor's own window this is J^-1
 * exactly: A's rows there do not see the nodes outside, where d = 0. */
static void newton_hodlr_prec(newton_work *w, int n, double *x)
{
    const int nr = w->hodlr_count, off = w->window_first - w->hodlr_first;
    const double *r = w->hodlr_vec + 2 * (size_t)nr, *z = r + nr;
    double *y = w->hodlr_vec + 4 * (size_t)nr;
    int i, k;
    memset(y, 0, (size_t)nr * sizeof(double));
    for (k = 0; k < n; k++) y[off + k] = x[k];
    hodlr_solve(w->hodlr, y, 1, nr);
    if (w->lu_bordered) {
        double xi = x[n];
        for (i = 0; i < nr; i++) xi -= r[i] * y[i];
        xi /= w->hodlr_schur;
        for (i = 0; i < nr; i++) y[i] -= z[i] * xi;
        x[n] = xi;
    }
    for (k = 0; k < n; k++) x[k] = y[off + k];
}

static void newton_krylov_prec(void *ctx, double *x)
{
    const newton_krylov *c = ctx;
    if (c->w->hodlr_held)
        newton_hodlr_prec(c->w, c->lj->n, x);
    else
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

/* The single-precision LU of this tangent into w->lu.  0, -1 out of
 * memory, or sgetrf's INFO > 0 with msg (no factor held then). */
static int newton_surface_factor(newton_work *w, const newton_lj *lj, const sol_t *s, char *msg)
{
    const surf_t *sf = w->sf;
    const int n = lj->n, nn = lj->order;
    int i, k, info;
    w->hodlr_held = 0;
    w->lu_order = 0;
    if (newton_reserve_lu(w, nn > 0 ? nn : 1)) {
        snprintf(msg, NEWTON_MSG, "out of memory for the tangent of %d nodes", n);
        return -1;
    }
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

/* G's entries for hodlr_alloc: from the compressed form. */
static int newton_g_entries(void *arg, int r0, int nr, int c0, int nc, double *a, int lda)
{
    newton_work *w = arg;
    return gtoe_entries(w->toeplitz, r0, nr, c0, nc, a, lda);
}

/* 1 if the HODLR range held covers the window of n nodes. */
static int newton_hodlr_covers(const newton_work *w, int n)
{
    return w->hodlr && w->window_first >= w->hodlr_first &&
           w->window_first + n <= w->hodlr_first + w->hodlr_count;
}

/* G compressed on the range first..first+count-1, with room for its
 * vectors.  0, or -1 (none held then). */
static int newton_hodlr_make(newton_work *w, int first, int count)
{
    double *v;
    int info;
    w->hodlr = hodlr_free(w->hodlr);
    w->hodlr_held = 0;
    if (!(v = realloc(w->hodlr_vec, 5 * (size_t)count * sizeof(double)))) return -1;
    w->hodlr_vec = v;
    w->hodlr = hodlr_alloc(first, count, NEWTON_HODLR_TOL, newton_g_entries, w, &info);
    if (!w->hodlr) return -1;
    w->hodlr_first = first;
    w->hodlr_count = count;
    return 0;
}

/* The HODLR factor of the tangent for the vectors held (hodlr_vec,
 * hodlr_e, hodlr_corner), bordered or not: its d, then z = A^-1 c and the
 * Schur complement.  0, or INFO > 0 with msg (no factor held then). */
static int newton_hodlr_refactor(newton_work *w, int bordered, int order, const sol_t *s,
                                 char *msg)
{
    const int nr = w->hodlr_count;
    const double *d = w->hodlr_vec, *c = d + nr, *r = c + nr;
    double *z = w->hodlr_vec + 3 * (size_t)nr, schur = w->hodlr_corner;
    int i, info;
    w->hodlr_held = 0;
    w->lu_order = 0;
    if ((info = hodlr_factor(w->hodlr, w->hodlr_e, d)) == 0 && bordered) {
        memcpy(z, c, (size_t)nr * sizeof(double));
        hodlr_solve(w->hodlr, z, 1, nr);
        for (i = 0; i < nr; i++) schur -= r[i] * z[i];
        if (!(fabs(schur) > 0) || !isfinite(schur)) info = nr + 1;
    }
    if (info) {
        snprintf(msg, NEWTON_MSG, "HODLR factor: singular tangent at node %d "
                 "(c/eps = %g, delta/eps = %g)", w->hodlr_first + info - 1, s->c, s->delta);
        return info;
    }
    w->hodlr_schur = schur;
    w->hodlr_held = 1;
    w->lu_order = order;
    w->lu_bordered = bordered;
    w->nfactor++;
    w->gmres_fresh_iters = NEWTON_GMRES_MAXIT;    /* as newton_surface_factor */
    w->gmres_excess = 0;
    return 0;
}

/* The HODLR factor of this tangent, on the range held while it covers the
 * window and the window is at least half of it, else on the window and
 * HODLR_RANGE_PAD of it either side.  0, -1 no room (the caller factors
 * dense), or INFO > 0 with msg. */
static int newton_hodlr_factor(newton_work *w, const newton_lj *lj, const sol_t *s, char *msg)
{
    const int n = lj->n;
    int nr, off, k;
    double *d, *c, *r;
    if (!newton_hodlr_covers(w, n) || 2 * n < w->hodlr_count) {
        const int pad = (int)(HODLR_RANGE_PAD * n);
        const int p0 = w->window_first - pad > 0 ? w->window_first - pad : 0;
        const int p1 = w->window_first + n + pad < w->ns ? w->window_first + n + pad : w->ns;
        if (newton_hodlr_make(w, p0, p1 - p0)) return -1;
    }
    nr = w->hodlr_count;
    off = w->window_first - w->hodlr_first;
    d = w->hodlr_vec;
    c = d + nr;
    r = c + nr;
    memset(d, 0, 3 * (size_t)nr * sizeof(double));
    for (k = 0; k < n; k++) {
        d[off + k] = lj->dforce[k];
        if (lj->force_ctl) {
            c[off + k] = -lj->gdforce[k];
            r[off + k] = -lj->dforce[k];
        }
    }
    w->hodlr_e = lj->e + lj->prox;
    w->hodlr_corner = -lj->dforce_sum;
    return newton_hodlr_refactor(w, lj->force_ctl, lj->order, s, msg);
}

/* A restored HODLR factor made again: the same compression and factor
 * (the same products, the same d; newton_hodlr_make keeps hodlr_vec's
 * contents, its size unchanged), the restored books kept.  0, or nonzero
 * (none held then). */
static int newton_hodlr_restored(newton_work *w, const sol_t *s, char *msg)
{
    const int order = w->lu_order, bordered = w->lu_bordered;
    const int fresh = w->gmres_fresh_iters;
    const long excess = w->gmres_excess, nfactor = w->nfactor;
    int rc;
    w->hodlr_pending = 0;
    rc = newton_hodlr_make(w, w->hodlr_first, w->hodlr_count);
    if (!rc) {
        rc = newton_hodlr_refactor(w, bordered, order, s, msg);
        w->gmres_fresh_iters = fresh;
        w->gmres_excess = excess;
        w->nfactor = nfactor;
    }
    if (rc) w->lu_order = 0;
    return rc;
}

/* The tangent is to be factored afresh: the last solve on the factor held
 * took more than NEWTON_GMRES_REFACTOR iterations, and the iterations the
 * factor cost beyond its first solve's pay for a factor of this order
 * (a HODLR factor: NEWTON_HODLR_FACTOR_ITERS). */
static int newton_refactor_due(const newton_work *w, int nn)
{
    const double cost = w->hodlr_held ? NEWTON_HODLR_FACTOR_ITERS
                                      : NEWTON_FACTOR_ITERS_PER_NODE * nn;
    return w->gmres_last_iters > NEWTON_GMRES_REFACTOR && (double)w->gmres_excess >= cost;
}

/* rhs = J^-1 rhs for the tangent J: an earlier factor of the same shape
 * preconditions GMRES (the tangent moves with the indenter) while it
 * serves; else this tangent is factored.  0, or NEWTON_SINGULAR. */
int newton_surface_solve(newton_work *w, const newton_lj *lj, const sol_t *s, double *rhs,
                            char *msg)
{
    int rc;
    if (w->hodlr_pending && newton_hodlr_restored(w, s, msg)) msg[0] = '\0';
    if (w->lu_order == lj->order && w->lu_bordered == lj->force_ctl &&
        (!w->hodlr_held || newton_hodlr_covers(w, lj->n)) &&
        !newton_refactor_due(w, lj->order) && !newton_gmres(w, lj, rhs, -1.0, 0))
        return 0;
    rc = newton_compressed(w) && lj->n >= w->hodlr_min ? newton_hodlr_factor(w, lj, s, msg) : -1;
    if (rc > 0) return NEWTON_SINGULAR;
    if (rc < 0 && (rc = newton_surface_factor(w, lj, s, msg)))
        return rc < 0 ? NEWTON_NOMEM : NEWTON_SINGULAR;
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

