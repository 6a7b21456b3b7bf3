/* newton.c -- contact solvers (see newton.h). */
#include "newton.h"
#include "lapack.h"
#include "lj.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct newton_work {
    model_t *m;
    surf_t *sf;
    newton_opts opt;
    int ns, ndof;
    band_t *kw;       /* FULL unilateral: copy of e K1 with Dirichlet rows */
    band_t *kg;       /* FULL adhesive: general band e K1 - diag(df/du) */
    double *u2, *r2;  /* [2*ndof] two solutions / residuals */
    double *hx;       /* [ndof] history plus proximal term */
    double *dg;       /* [ndof] tangent diagonal */
    char *act, *act2; /* [ns] active sets */
    int *idx;         /* [ns] interacting nodes */
    int *ipiv;        /* [ns+1] */
    double *jac;      /* [(ns+1)^2] dense tangent */
    double *vec;      /* [8*(ns+1)] dense work vectors */
    int cap;          /* order jac can hold */
    int i0;           /* idx is i0, i0+1, ... (newton_select): G's block is a submatrix */
    int win;          /* half-width of the interacting window, in nodes */
    float *luf;       /* [lucap^2] single-precision LU of an LJ tangent */
    float *zf;        /* [lucap] */
    int lucap;
    int lu_n;         /* order of the LU factor held in luf (0: none) */
    int lu_force;     /* it was bordered by the force equation */
    double *gm;       /* GMRES work, (NGM+1)*(cap+1) + (NGM+1)*(NGM+4) */
    int gmcap;
    long nlu, ngm;    /* factorizations and GMRES solves done */
    long ngmit;       /* GMRES iterations, all solves */
    int lastit;       /* iterations of the last GMRES solve */
    int fmv;          /* GMRES applies G in single precision (sf->gf) */
    float *tf;        /* [2*(ns+1)] */
};

#define NGM 30        /* GMRES iterations before a fresh factorization */
#define NREF 6        /* a solve that took more: factor the next tangent (a
                         factor costs about 20 iterations at n = 1000, and
                         a stale one costs many: doc/performance.md) */

newton_work *newton_alloc(model_t *m, surf_t *sf, const newton_opts *opt)
{
    newton_work *w = calloc(1, sizeof *w);
    int n = m->mesh->ndof, ns = m->mesh->if1 - m->mesh->if0 + 1;
    if (!w) return NULL;
    w->m = m;
    w->sf = sf;
    w->opt = *opt;
    w->ns = ns;
    w->ndof = n;
    w->u2 = malloc(2 * (size_t)n * sizeof(double));
    w->r2 = malloc(2 * (size_t)n * sizeof(double));
    w->hx = malloc((size_t)n * sizeof(double));
    w->dg = malloc((size_t)n * sizeof(double));
    w->act = calloc((size_t)ns, 1);
    w->act2 = calloc((size_t)ns, 1);
    w->idx = malloc((size_t)ns * sizeof(int));
    w->ipiv = malloc((size_t)(ns + 1) * sizeof(int));
    w->vec = malloc(8 * (size_t)(ns + 1) * sizeof(double));
    w->tf = malloc(2 * (size_t)(ns + 1) * sizeof(float));
    if (!w->u2 || !w->r2 || !w->hx || !w->dg || !w->act || !w->act2 || !w->idx ||
        !w->ipiv || !w->vec || !w->tf)
        return newton_free(w);
    return w;
}

void newton_stats(const newton_work *w, long *nlu, long *ngm, long *ngmit)
{
    *nlu = w->nlu;
    *ngm = w->ngm;
    *ngmit = w->ngmit;
}

newton_work *newton_free(newton_work *w)
{
    if (!w) return NULL;
    band_free(w->kw);
    band_free(w->kg);
    free(w->u2);
    free(w->r2);
    free(w->hx);
    free(w->dg);
    free(w->act);
    free(w->act2);
    free(w->idx);
    free(w->ipiv);
    free(w->jac);
    free(w->luf);
    free(w->zf);
    free(w->vec);
    free(w->gm);
    free(w->tf);
    free(w);
    return NULL;
}

/* Room for a dense n-by-n tangent. */
static int newton_reserve(newton_work *w, int n)
{
    double *j;
    if (n <= w->cap) return 0;
    j = realloc(w->jac, (size_t)n * (size_t)n * sizeof(double));
    if (!j) return -1;
    w->jac = j;
    w->cap = n;
    return 0;
}

/* Room for an n-by-n single-precision LU factor. */
static int newton_reserve_lu(newton_work *w, int n)
{
    float *a, *z;
    if (n <= w->lucap) return 0;
    a = realloc(w->luf, (size_t)n * (size_t)n * sizeof(float));
    if (!a) return -1;
    w->luf = a;
    z = realloc(w->zf, (size_t)n * sizeof(float));
    if (!z) return -1;
    w->zf = z;
    w->lucap = n;
    return 0;
}

/* z = M^-1 z for the stored LU M of order n (single precision: it only
 * preconditions; GMRES applies the tangent itself in double). */
static void newton_precond(newton_work *w, int n, double *z)
{
    const int one = 1;
    int i, info;
    char tr = 'N';
    for (i = 0; i < n; i++) w->zf[i] = (float)z[i];
    sgetrs_(&tr, &n, &one, w->luf, &n, w->ipiv, w->zf, &n, &info);
    for (i = 0; i < n; i++) z[i] = (double)w->zf[i];
}

int newton_state_io(newton_work *w, FILE *f, int save)
{
    int bad = 0, n;
#define NW_IO(p, sz) do { size_t n_ = (size_t)(sz); if (!bad && n_) \
        bad = (save ? fwrite((p), 1, n_, f) : fread((p), 1, n_, f)) != n_; } while (0)
    NW_IO(&w->win, sizeof w->win);
    NW_IO(&w->lu_force, sizeof w->lu_force);
    NW_IO(&w->lastit, sizeof w->lastit);
    n = w->lu_n;
    NW_IO(&n, sizeof n);
    if (!save) {
        if (bad || n < 0 || n > w->ns + 1 || newton_reserve_lu(w, n > 0 ? n : 1)) return 1;
        w->lu_n = n;
    }
    NW_IO(w->luf, (size_t)n * (size_t)n * sizeof(float));
    NW_IO(w->ipiv, (size_t)n * sizeof(int));
#undef NW_IO
    return bad;
}

static double newton_profile(const model_t *m, const sol_t *s, int i)
{
    double dx = s->xs[i] - s->c;
    return dx * dx / (2 * m->r);
}

/* ---------------------------------------------------------------------- */
/* Unilateral contact, FULL path                                           */

int newton_unilateral_full(newton_work *w, double e, const double *h,
                           int force_ctl, double target, sol_t *s, char *msg)
{
    model_t *m = w->m;
    const mesh_t *me = m->mesh;
    const newton_opts *o = &w->opt;
    int n = me->ndof, ns = s->ns, it, i, info;
    double *u0 = w->u2, *u1 = w->u2 + n, *r0 = w->r2, *r1 = w->r2 + n;
    size_t q, nab = (size_t)m->k1->ldab * (size_t)n;

    if (!(e > 0)) return -2;
    if (!s->u) return -6;
    if (!w->kw && !(w->kw = band_alloc(n, me->kd, 0))) return NEWTON_NOMEM;
    for (i = 0; i < ns; i++) w->act[i] = s->p[i] > 0;

    for (it = 1; it <= o->maxit; it++) {
        double f0 = 0, f1 = 0, delta, tol;
        int nact = 0, same = 1;
        for (q = 0; q < nab; q++) w->kw->ab[q] = e * m->k1->ab[q];
        w->kw->factored = 0;
        /* u0: the profile (plus history), u1: a unit approach */
        memset(w->u2, 0, 2 * (size_t)n * sizeof(double));
        for (i = 0; i < ns; i++) {
            int dof = mesh_sdof(me, me->if0 + i, 1);
            if (!w->act[i]) continue;
            u0[dof] = newton_profile(m, s, i);
            u1[dof] = -1.0;
            nact++;
        }
        if (force_ctl && nact == 0) {
            snprintf(msg, NEWTON_MSG, "no contact node left under "
                     "F_n/(E0* R) = %g at c/eps = %g", target / m->r, s->c);
            return NEWTON_NOCONTACT;
        }
        /* right-hand sides -K1 (e ubar + h) on the free rows */
        for (i = 0; i < n; i++) w->hx[i] = e * u0[i] + (h ? h[i] : 0.0);
        band_mv(m->k1, -1.0, w->hx, 0.0, r0);
        band_mv(m->k1, -e, u1, 0.0, r1);
        for (i = 0; i < ns; i++) {
            int dof = mesh_sdof(me, me->if0 + i, 1);
            double diag;
            if (!w->act[i]) continue;
            band_dirichlet(w->kw, dof);
            diag = band_get(w->kw, dof, dof);
            r0[dof] = diag * u0[dof];
            r1[dof] = diag * u1[dof];
        }
        memcpy(w->u2, w->r2, 2 * (size_t)n * sizeof(double));
        info = band_factor(w->kw);
        if (info) {
            snprintf(msg, NEWTON_MSG, "dpbtrf: contact matrix not positive "
                     "definite at dof %d (c/eps = %g)", info - 1, s->c);
            return NEWTON_SINGULAR;
        }
        band_solve(w->kw, w->u2, 2);
        /* reactions f = K1 (e u + h) at the active dofs */
        for (i = 0; i < n; i++) w->hx[i] = e * u0[i] + (h ? h[i] : 0.0);
        band_mv(m->k1, 1.0, w->hx, 0.0, r0);
        band_mv(m->k1, e, u1, 0.0, r1);
        for (i = 0; i < ns; i++) {
            int dof = mesh_sdof(me, me->if0 + i, 1);
            if (!w->act[i]) continue;
            f0 -= r0[dof];
            f1 -= r1[dof];
        }
        delta = force_ctl ? (target - f0) / f1 : s->delta;
        if (!isfinite(delta)) {
            snprintf(msg, NEWTON_MSG, "approach not finite (c/eps = %g)", s->c);
            return NEWTON_NAN;
        }
        tol = o->epsabs + o->epsrel * fabs(delta);
        for (i = 0; i < n; i++) s->u[i] = u0[i] + delta * u1[i];
        s->fn = 0;
        for (i = 0; i < ns; i++) {
            int dof = mesh_sdof(me, me->if0 + i, 1);
            double lam;
            s->uy[i] = s->u[dof];
            s->g[i] = w->act[i] ? 0.0 : newton_profile(m, s, i) - delta - s->uy[i];
            lam = w->act[i] ? -(r0[dof] + delta * r1[dof]) : 0.0;
            s->p[i] = lam / s->trib[i];
            s->fn += lam;
            w->act2[i] = w->act[i] ? lam > 0 : s->g[i] < -tol;
            if (w->act2[i] != w->act[i]) same = 0;
        }
        s->delta = delta;
        s->iters = it;
        if (same) return 0;
        memcpy(w->act, w->act2, (size_t)ns);
    }
    snprintf(msg, NEWTON_MSG, "active set not settled after %d iterations "
             "(c/eps = %g, delta/eps = %g)", o->maxit, s->c, s->delta);
    return NEWTON_MAXIT;
}

/* ---------------------------------------------------------------------- */
/* Unilateral contact, SURFACE path                                        */

/* G(i,k) for surface nodes i, k (column k must exist). */
#define GIK(sf, i, k) ((sf)->col[k][i])

int newton_unilateral_surface(newton_work *w, double e, const double *h,
                              int force_ctl, double target, sol_t *s,
                              char *msg)
{
    model_t *m = w->m;
    surf_t *sf = w->sf;
    const newton_opts *o = &w->opt;
    int ns = s->ns, it, i, k, na, info, one = 1, two = 2;
    double *b0 = w->vec, *b1;
    char up = 'U';

    if (!(e > 0)) return -2;
    if (!sf) return -1;
    for (i = 0; i < ns; i++) w->act[i] = s->p[i] > 0;
    for (it = 1; it <= o->maxit; it++) {
        double f0 = 0, f1 = 0, delta, tol;
        int same = 1;
        for (na = 0, i = 0; i < ns; i++)
            if (w->act[i]) w->idx[na++] = i;
        if (na == 0) {
            snprintf(msg, NEWTON_MSG, "no contact node left (c/eps = %g, "
                     "delta/eps = %g)", s->c, s->delta);
            return NEWTON_NOCONTACT;
        }
        if (newton_reserve(w, na)) {
            snprintf(msg, NEWTON_MSG, "out of memory for G on %d active nodes", na);
            return NEWTON_NOMEM;
        }
        if ((info = surf_need(sf, w->idx, na, msg))) return info < 0 ? NEWTON_NOMEM : NEWTON_SINGULAR;
        w->lu_n = 0;
        b1 = b0 + na;
        /* G_AA f = e ubar + h_A, ubar = profile - delta: two right-hand sides */
        for (k = 0; k < na; k++) {
            int ik = w->idx[k];
            for (i = 0; i < na; i++) w->jac[i + (long)k * na] = GIK(sf, w->idx[i], ik);
            b0[k] = e * newton_profile(m, s, ik) + (h ? h[ik] : 0.0);
            b1[k] = -e;
        }
        dpotrf_(&up, &na, w->jac, &na, &info);
        if (info) {
            snprintf(msg, NEWTON_MSG, "dpotrf: G not positive definite at "
                     "node %d (c/eps = %g)", info, s->c);
            return NEWTON_SINGULAR;
        }
        dpotrs_(&up, &na, &two, w->jac, &na, b0, &na, &info);
        for (k = 0; k < na; k++) { f0 -= b0[k]; f1 -= b1[k]; }
        delta = force_ctl ? (target - f0) / f1 : s->delta;
        if (!isfinite(delta)) {
            snprintf(msg, NEWTON_MSG, "approach not finite (c/eps = %g)", s->c);
            return NEWTON_NAN;
        }
        tol = o->epsabs + o->epsrel * fabs(delta);
        /* uy everywhere from the active forces */
        for (i = 0; i < ns; i++) {
            double gf = 0;
            for (k = 0; k < na; k++) gf += GIK(sf, i, w->idx[k]) * (b0[k] + delta * b1[k]);
            s->uy[i] = (gf - (h ? h[i] : 0.0)) / e;
            s->p[i] = 0;
        }
        s->fn = 0;
        for (k = 0; k < na; k++) {
            int ik = w->idx[k];
            double lam = -(b0[k] + delta * b1[k]);
            s->p[ik] = lam / s->trib[ik];
            s->fn += lam;
        }
        for (i = 0; i < ns; i++) {
            s->g[i] = w->act[i] ? 0.0 : newton_profile(m, s, i) - delta - s->uy[i];
            w->act2[i] = w->act[i] ? s->p[i] > 0 : s->g[i] < -tol;
            if (w->act2[i] != w->act[i]) same = 0;
        }
        s->delta = delta;
        s->iters = it;
        if (same) return 0;
        memcpy(w->act, w->act2, (size_t)ns);
    }
    (void)one;
    snprintf(msg, NEWTON_MSG, "active set not settled after %d iterations "
             "(c/eps = %g, delta/eps = %g)", o->maxit, s->c, s->delta);
    return NEWTON_MAXIT;
}

/* ---------------------------------------------------------------------- */
/* Lennard-Jones contact                                                   */

/* Interacting nodes: a window of surface nodes around the middle of the
 * nodes whose gap is below the cutoff, holding them all.  Its half-width
 * only grows (with a margin), so the set keeps its size while the
 * indenter slides and an earlier factor of the tangent stays usable;
 * nodes of the window beyond the cutoff carry nothing (lj.h).  Returns the count, 0 if no
 * node is within the cutoff. */
static int newton_select(newton_work *w, const sol_t *s)
{
    const model_t *m = w->m;
    int i, n = 0, lo = -1, hi = -1, ic, i0, i1, need;
    for (i = 0; i < s->ns; i++) {
        double g = 1.0 + newton_profile(m, s, i) - s->delta - s->uy[i];
        if (g < m->cutoff) {
            if (lo < 0) lo = i;
            hi = i;
        }
    }
    if (lo < 0) return 0;
    /* centred on the set, not on the axis: a sliding contact sits off the
     * axis, on either side after a reversal (a window about the axis was
     * 1.25 times as wide on the Fig. 3 scene, its LU twice the cost) */
    ic = lo + (hi - lo) / 2;
    need = (hi - lo) / 2 + 1;
    if (need > w->win) w->win = need + 4;
    i0 = ic - w->win;
    i1 = ic + w->win;
    if (i0 < 0) { i1 -= i0; i0 = 0; }
    if (i1 > s->ns - 1) { i0 -= i1 - (s->ns - 1); i1 = s->ns - 1; }
    if (i0 < 0) i0 = 0;
    for (i = i0; i <= i1; i++) w->idx[n++] = i;
    return n;
}

/* 1 if a node outside the solved set idx[0..n-1] now has its gap below
 * the cutoff (the set must grow and the step be solved again). */
static int newton_grown(newton_work *w, const sol_t *s, int n)
{
    const model_t *m = w->m;
    int i, k, grown = 0;
    memset(w->act2, 0, (size_t)s->ns);
    for (k = 0; k < n; k++) w->act2[w->idx[k]] = 1;
    for (i = 0; i < s->ns && !grown; i++)
        grown = !w->act2[i] && 1.0 + newton_profile(m, s, i) - s->delta - s->uy[i] < m->cutoff;
    return grown;
}

/* Largest step fraction that keeps every gap above half its value. */
static double newton_limit(const double *g, const double *dg, int n)
{
    double a = 1.0;
    int k;
    for (k = 0; k < n; k++)
        if (dg[k] < 0 && g[k] + dg[k] < 0.5 * g[k]) a = fmin(a, 0.5 * g[k] / -dg[k]);
    return a;
}

/* Fill p, g on every node of s from uy (p = 0 outside the interacting set
 * idx[0..n-1]) and the normal force. */
static void newton_lj_state(newton_work *w, sol_t *s, int n)
{
    const model_t *m = w->m;
    int i, k;
    for (i = 0; i < s->ns; i++) {
        s->g[i] = 1.0 + newton_profile(m, s, i) - s->delta - s->uy[i];
        s->p[i] = 0;
    }
    s->fn = 0;
    for (k = 0; k < n; k++) {
        int ik = w->idx[k];
        s->p[ik] = lj_p(m->dgamma, s->g[ik], m->cutoff, NULL);
        s->fn += s->trib[ik] * s->p[ik];
    }
}

/* out = J v for the surface LJ tangent J = ep I - G diag(fp) on the set
 * idx[0..n-1], bordered (force control) by the column -G fp and the row
 * (-fp, -sum fp).  t has n doubles. */
static void newton_jv(const newton_work *w, int n, int force, double ep,
                      const double *fp, const double *gfp, double fpsum,
                      const double *v, double *out, double *t)
{
    const surf_t *sf = w->sf;
    int i, k;
    double vb = force ? v[n] : 0.0, row = 0;
    const double *a = sf->g + (size_t)w->i0 * (size_t)sf->ns + (size_t)w->i0;
    const double mone = -1.0, pone = 1.0;
    const int inc = 1;
    char tr = 'N';
    for (i = 0; i < n; i++) out[i] = ep * v[i] - gfp[i] * vb;
    for (k = 0; k < n; k++) {              /* out -= G_SS (fp .* v) */
        t[k] = fp[k] * v[k];
        row -= t[k];
    }
    if (w->fmv) {                 /* half the bytes (see newton_lj_surface) */
        const float fone = 1.0f, fzero = 0.0f;
        const float *af = sf->gf + (size_t)w->i0 * (size_t)sf->ns + (size_t)w->i0;
        float *tf = w->tf, *of = w->tf + n;
        for (k = 0; k < n; k++) tf[k] = (float)t[k];
        sgemv_(&tr, &n, &n, &fone, af, &sf->ns, tf, &inc, &fzero, of, &inc);
        for (i = 0; i < n; i++) out[i] -= (double)of[i];
    } else
        dgemv_(&tr, &n, &n, &mone, a, &sf->ns, t, &inc, &pone, out, &inc);
    if (force) out[n] = row - fpsum * vb;
}

/* Solve J x = b (b overwritten by x) by GMRES, right-preconditioned by
 * the single-precision LU factor of an earlier tangent held in luf.
 * Returns 0, or 1 if NGM iterations did not reduce the residual by the
 * factor eta. */
static int newton_gmres(newton_work *w, int n, int nn, int force, double ep,
                        const double *fp, const double *gfp, double fpsum,
                        double eta, double *b)
{
    const int m = NGM;
    double *v, *hh, *cs, *sn, *g, *y, *z, *t, beta, tol;
    int j, i, k, conv = 0;
    size_t need = (size_t)(m + 1) * (size_t)(nn + 1) + (size_t)(m + 1) * (size_t)(m + 4)
                  + 3 * (size_t)(nn + 1);
    if ((int)need > w->gmcap) {
        double *q = realloc(w->gm, need * sizeof(double));
        if (!q) return 1;
        w->gm = q;
        w->gmcap = (int)need;
    }
    v = w->gm;
    hh = v + (size_t)(m + 1) * (size_t)nn;
    cs = hh + (size_t)(m + 1) * (size_t)m;
    sn = cs + m;
    g = sn + m;
    y = g + m + 1;
    z = y + m + 1;
    t = z + nn;
    beta = 0;
    for (i = 0; i < nn; i++) beta += b[i] * b[i];
    beta = sqrt(beta);
    if (beta == 0) return 0;
    tol = eta * beta;
    for (i = 0; i < nn; i++) v[i] = b[i] / beta;
    memset(g, 0, (size_t)(m + 1) * sizeof(double));
    g[0] = beta;
    for (j = 0; j < m; j++) {
        double *vj = v + (size_t)j * (size_t)nn, *vn = v + (size_t)(j + 1) * (size_t)nn, hn;
        memcpy(z, vj, (size_t)nn * sizeof(double));
        newton_precond(w, nn, z);
        newton_jv(w, n, force, ep, fp, gfp, fpsum, z, vn, t);
        w->ngmit++;
        for (k = 0; k <= j; k++) {          /* modified Gram-Schmidt */
            const double *vk = v + (size_t)k * (size_t)nn;
            double hk = 0;
            for (i = 0; i < nn; i++) hk += vk[i] * vn[i];
            for (i = 0; i < nn; i++) vn[i] -= hk * vk[i];
            hh[k + (long)j * (m + 1)] = hk;
        }
        hn = 0;
        for (i = 0; i < nn; i++) hn += vn[i] * vn[i];
        hn = sqrt(hn);
        hh[j + 1 + (long)j * (m + 1)] = hn;
        if (hn > 0)
            for (i = 0; i < nn; i++) vn[i] /= hn;
        for (k = 0; k < j; k++) {           /* earlier Givens rotations */
            double *a0 = hh + k + (long)j * (m + 1), *a1 = a0 + 1, t0 = *a0;
            *a0 = cs[k] * t0 + sn[k] * *a1;
            *a1 = -sn[k] * t0 + cs[k] * *a1;
        }
        {
            double *a0 = hh + j + (long)j * (m + 1), *a1 = a0 + 1;
            double r = hypot(*a0, *a1);
            cs[j] = *a0 / r;
            sn[j] = *a1 / r;
            *a0 = r;
            *a1 = 0;
            g[j + 1] = -sn[j] * g[j];
            g[j] = cs[j] * g[j];
        }
        if (fabs(g[j + 1]) <= tol) { conv = 1; j++; break; }
    }
    w->lastit = j;
    if (!conv) return 1;
    for (k = j - 1; k >= 0; k--) {          /* y = H \ g */
        double sum = g[k];
        for (i = k + 1; i < j; i++) sum -= hh[k + (long)i * (m + 1)] * y[i];
        y[k] = sum / hh[k + (long)k * (m + 1)];
    }
    memset(z, 0, (size_t)nn * sizeof(double));
    for (k = 0; k < j; k++)
        for (i = 0; i < nn; i++) z[i] += y[k] * v[(size_t)i + (size_t)k * (size_t)nn];
    newton_precond(w, nn, z);
    memcpy(b, z, (size_t)nn * sizeof(double));
    w->ngm++;
    return 0;
}

int newton_lj_surface(newton_work *w, double e, const double *h,
                      int force_ctl, double target, double prox, sol_t *s,
                      char *msg)
{
    model_t *m = w->m;
    surf_t *sf = w->sf;
    const newton_opts *o = &w->opt;
    int ns = s->ns, n, nn, it, i, k, info, one = 1, pass;
    double *uprev, *f, *fp, *gk, *rhs, *dgap, *gfv, *gfpv, eta, etat, delta0;
    char tr = 'N';

    if (!(e > 0)) return -2;
    if (!sf) return -1;
    /* inexact Newton (linear solves to ETA of the residual) under force
     * control; under displacement control (approach runs, the crossing of
     * folds) and in the proximal steps of a jump to the Newton tolerance:
     * the state a jump lands in must not depend on the solver's path
     * (check_paths.sh) */
    etat = o->epsrel > 0 ? fmin(o->eta, o->epsrel) : o->eta;
    eta = prox > 0 || !force_ctl ? etat : o->eta;
    delta0 = s->delta;
    if (!(uprev = malloc((size_t)ns * sizeof(double)))) return NEWTON_NOMEM;
    memcpy(uprev, s->uy, (size_t)ns * sizeof(double));
    f = w->vec;
    fp = f + (ns + 1);
    gk = fp + (ns + 1);
    rhs = gk + (ns + 1);
    dgap = rhs + (ns + 1);
    gfv = dgap + (ns + 1);
    gfpv = gfv + (ns + 1);
    for (pass = 0; pass < 3; pass++) {
        int conv = 0;
        double ldu = 0, ltol = 0, lres = 0;    /* the last iteration's, for the message */
        n = newton_select(w, s);
        if (n == 0 && force_ctl) {
            free(uprev);
            snprintf(msg, NEWTON_MSG, "no surface node within the cutoff "
                     "(c/eps = %g, delta/eps = %g)", s->c, s->delta);
            return NEWTON_NOCONTACT;
        }
        nn = n + (force_ctl ? 1 : 0);
        w->i0 = n > 0 ? w->idx[0] : 0;
        if (newton_reserve_lu(w, nn > 0 ? nn : 1)) {
            free(uprev);
            snprintf(msg, NEWTON_MSG, "out of memory for the tangent of %d nodes", n);
            return NEWTON_NOMEM;
        }
        if ((info = surf_need(sf, w->idx, n, msg))) {
            free(uprev);
            return info < 0 ? NEWTON_NOMEM : NEWTON_SINGULAR;
        }
        /* inexact solves (to ETA) apply G in GMRES in single precision:
         * the product is accurate to about 1e-7, far inside ETA, at half
         * the bytes; the residual, hence the answer, stays double */
        w->fmv = eta > etat;
        for (it = 1; it <= o->maxit && n > 0; it++) {
            double fsum = 0, fpsum = 0, a, du = 0, umax = 0;
            for (k = 0; k < n; k++) {
                int ik = w->idx[k];
                double dp, p;
                gk[k] = 1.0 + newton_profile(m, s, ik) - s->delta - s->uy[ik];
                p = lj_p(m->dgamma, gk[k], m->cutoff, &dp);
                f[k] = -s->trib[ik] * p;
                fp[k] = s->trib[ik] * dp;        /* df/du = df/ddelta */
                fsum += s->trib[ik] * p;
                fpsum += fp[k];
            }
            /* residual e u + h - prox uprev - G f on the window's block of G */
            {
                const double *ga = sf->g + (size_t)w->i0 * (size_t)sf->ns + (size_t)w->i0;
                const double pone = 1.0, zero = 0.0;
                dgemv_(&tr, &n, &n, &pone, ga, &sf->ns, f, &one, &zero, gfv, &one);
                if (force_ctl)     /* G fp only borders the force row */
                    dgemv_(&tr, &n, &n, &pone, ga, &sf->ns, fp, &one, &zero, gfpv, &one);
                else
                    memset(gfpv, 0, (size_t)n * sizeof(double));
            }
            for (i = 0; i < n; i++) {
                int ii = w->idx[i];
                rhs[i] = -((e + prox) * s->uy[ii] + (h ? h[ii] : 0.0) - prox * uprev[ii] - gfv[i]);
            }
            if (force_ctl) rhs[n] = -(fsum - target);
            lres = 0;
            for (i = 0; i < nn; i++) lres = fmax(lres, fabs(rhs[i]));
            for (i = 0; i < nn; i++)
                if (!isfinite(rhs[i])) {
                    free(uprev);
                    snprintf(msg, NEWTON_MSG, "residual not finite at iteration "
                             "%d (c/eps = %g, delta/eps = %g)", it, s->c, s->delta);
                    return NEWTON_NAN;
                }
            /* an earlier factor of the same shape preconditions GMRES (the
             * tangent moves with the indenter); else factor this one */
            if (!(w->lu_n == nn && w->lu_force == force_ctl &&
                  w->lastit <= NREF &&
                  !newton_gmres(w, n, nn, force_ctl, e + prox, fp, gfpv, fpsum, eta, rhs))) {
                /* (a GMRES that gave up left rhs as it was) */
                for (k = 0; k < n; k++) {
                    const double *ck = sf->col[w->idx[k]];
                    float *jk = w->luf + (long)k * nn;
                    for (i = 0; i < n; i++) jk[i] = (float)(-ck[w->idx[i]] * fp[k]);
                    jk[k] += (float)(e + prox);
                    if (force_ctl) jk[n] = (float)-fp[k];
                }
                if (force_ctl) {
                    for (i = 0; i < n; i++) w->luf[i + (long)n * nn] = (float)-gfpv[i];
                    w->luf[n + (long)n * nn] = (float)-fpsum;
                }
                w->lu_n = 0;
                sgetrf_(&nn, &nn, w->luf, &nn, w->ipiv, &info);
                if (info) {
                    free(uprev);
                    snprintf(msg, NEWTON_MSG, "sgetrf: singular tangent at pivot %d "
                             "(c/eps = %g, delta/eps = %g)", info, s->c, s->delta);
                    return NEWTON_SINGULAR;
                }
                w->lu_n = nn;
                w->lu_force = force_ctl;
                w->nlu++;
                if (newton_gmres(w, n, nn, force_ctl, e + prox, fp, gfpv, fpsum, eta, rhs)) {
                    free(uprev);
                    snprintf(msg, NEWTON_MSG, "GMRES preconditioned by this very "
                             "tangent's factor did not converge: ill-conditioned "
                             "(c/eps = %g, delta/eps = %g)", s->c, s->delta);
                    return NEWTON_SINGULAR;
                }
            }
            for (k = 0; k < n; k++) dgap[k] = -rhs[k] - (force_ctl ? rhs[n] : 0.0);
            a = newton_limit(gk, dgap, n);
            for (k = 0; k < n; k++) {
                int ik = w->idx[k];
                s->uy[ik] += a * rhs[k];
                du = fmax(du, fabs(a * rhs[k]));
                umax = fmax(umax, fabs(s->uy[ik]));
            }
            if (force_ctl) {
                s->delta += a * rhs[n];
                du = fmax(du, fabs(a * rhs[n]));
                umax = fmax(umax, fabs(s->delta));
            }
            s->iters = it;
            ldu = du;
            ltol = o->epsabs + o->epsrel * umax;
            if (a == 1.0 && du <= ltol) { conv = 1; break; }
        }
        if (n > 0 && !conv && eta > etat) {
            /* inexact solves can stall Newton on a stiff tangent (glassy
             * substrate, fig6b at V_hat = 1000): the pass again from its
             * start, solves to min(ETA, EPSREL), before the step is cut */
            memcpy(s->uy, uprev, (size_t)ns * sizeof(double));
            s->delta = delta0;
            eta = etat;
            pass--;
            continue;
        }
        if (n > 0 && !conv) {
            free(uprev);
            snprintf(msg, NEWTON_MSG, "Newton did not converge in %d iterations "
                     "(last |du|/eps = %.3g against %.3g, residual max|r| = %.3g; "
                     "c/eps = %g, delta/eps = %g)", o->maxit, ldu, ltol, lres, s->c, s->delta);
            return NEWTON_MAXIT;
        }
        /* uy on every node from the forces, then is the set still right? */
        for (k = 0; k < n; k++) {
            int ik = w->idx[k];
            f[k] = -s->trib[ik] * lj_p(m->dgamma, 1.0 + newton_profile(m, s, ik) -
                                       s->delta - s->uy[ik], m->cutoff, NULL);
        }
        /* G(:, idx) f on every node (the window's columns are contiguous) */
        if (n > 0) {
            const double pone = 1.0, zero = 0.0;
            dgemv_(&tr, &ns, &n, &pone, sf->col[w->i0], &ns, f, &one, &zero, dgap, &one);
        } else
            memset(dgap, 0, (size_t)ns * sizeof(double));
        for (i = 0; i < ns; i++)
            s->uy[i] = (dgap[i] - (h ? h[i] : 0.0) + prox * uprev[i]) / (e + prox);
        /* the forces stay those of the solved set: the history needs them */
        newton_lj_state(w, s, n);
        if (!newton_grown(w, s, n)) break;
    }
    free(uprev);
    return 0;
}

int newton_lj_full(newton_work *w, double e, const double *h, int force_ctl,
                   double target, double prox, sol_t *s, char *msg)
{
    model_t *m = w->m;
    const mesh_t *me = m->mesh;
    const newton_opts *o = &w->opt;
    int nd = me->ndof, it, i, k, n, info, pass;
    double *x1 = w->u2, *x2 = w->u2 + nd, *uprev = w->r2 + nd;

    if (!(e > 0)) return -2;
    if (!s->u) return -7;
    if (!w->kg && !(w->kg = band_alloc(nd, me->kd, 1))) return NEWTON_NOMEM;
    memcpy(uprev, s->u, (size_t)nd * sizeof(double));
    for (pass = 0; pass < 3; pass++) {
        int conv = 0;
        double ldu = 0, ltol = 0, lres = 0;    /* the last iteration's, for the message */
        n = newton_select(w, s);
        if (n == 0 && force_ctl) {
            snprintf(msg, NEWTON_MSG, "no surface node within the cutoff "
                     "(c/eps = %g, delta/eps = %g)", s->c, s->delta);
            return NEWTON_NOCONTACT;
        }
        for (it = 1; it <= o->maxit; it++) {
            double fsum = 0, fpsum = 0, a = 1.0, du = 0, umax = 0, ddelta = 0;
            double sx1 = 0, sx2 = 0;
            /* residual r = K1 ((e+prox) u + h - prox uprev) - f */
            for (i = 0; i < nd; i++)
                w->hx[i] = (e + prox) * s->u[i] + (h ? h[i] : 0.0) - prox * uprev[i];
            band_mv(m->k1, 1.0, w->hx, 0.0, x1);
            memset(w->dg, 0, (size_t)nd * sizeof(double));
            memset(x2, 0, (size_t)nd * sizeof(double));
            for (k = 0; k < n; k++) {
                int ik = w->idx[k], dof = mesh_sdof(me, me->if0 + ik, 1);
                double dp, g = 1.0 + newton_profile(m, s, ik) - s->delta - s->u[dof];
                double p = lj_p(m->dgamma, g, m->cutoff, &dp);
                x1[dof] += s->trib[ik] * p;                 /* r = K1(..) - f, f = -trib p */
                w->dg[dof] = -s->trib[ik] * dp;              /* -df/du */
                x2[dof] = s->trib[ik] * dp;                  /* -dr/ddelta = df/ddelta */
                fsum += s->trib[ik] * p;
                fpsum += s->trib[ik] * dp;
            }
            lres = force_ctl ? fabs(target - fsum) : 0;
            for (i = 0; i < nd; i++) {
                x1[i] = -x1[i];
                lres = fmax(lres, fabs(x1[i]));
                if (!isfinite(x1[i])) {
                    snprintf(msg, NEWTON_MSG, "residual not finite at iteration "
                             "%d (c/eps = %g, delta/eps = %g)", it, s->c, s->delta);
                    return NEWTON_NAN;
                }
            }
            band_sym_to_gen(w->kg, m->k1, e + prox, w->dg);
            /* fixed dofs: K1 holds 1 on their diagonal; keep them at zero */
            info = band_factor(w->kg);
            if (info) {
                snprintf(msg, NEWTON_MSG, "dgbtrf: singular tangent at dof %d "
                         "(c/eps = %g, delta/eps = %g)", info - 1, s->c, s->delta);
                return NEWTON_SINGULAR;
            }
            band_solve(w->kg, w->u2, force_ctl ? 2 : 1);
            if (force_ctl) {
                /* F(u+du, delta+dd) = target, dF/du_k = -fp_k, dF/dd = -sum fp */
                for (k = 0; k < n; k++) {
                    int dof = mesh_sdof(me, me->if0 + w->idx[k], 1);
                    double fpk = -w->dg[dof];
                    sx1 += fpk * x1[dof];
                    sx2 += fpk * x2[dof];
                }
                /* du = x1 + dd x2;  -sum fp (x1 + dd x2) - fpsum dd = target - F */
                ddelta = (-(target - fsum) - sx1) / (sx2 + fpsum);
            }
            for (k = 0; k < n; k++) {
                int dof = mesh_sdof(me, me->if0 + w->idx[k], 1);
                double g = 1.0 + newton_profile(m, s, w->idx[k]) - s->delta - s->u[dof];
                double dgk = -(x1[dof] + ddelta * x2[dof]) - ddelta;
                if (dgk < 0 && g + dgk < 0.5 * g) a = fmin(a, 0.5 * g / -dgk);
            }
            for (i = 0; i < nd; i++) {
                double st = a * (x1[i] + ddelta * x2[i]);
                s->u[i] += st;
                du = fmax(du, fabs(st));
                umax = fmax(umax, fabs(s->u[i]));
            }
            s->delta += a * ddelta;
            du = fmax(du, fabs(a * ddelta));
            umax = fmax(umax, fabs(s->delta));
            s->iters = it;
            ldu = du;
            ltol = o->epsabs + o->epsrel * umax;
            if (a == 1.0 && du <= ltol) { conv = 1; break; }
        }
        if (!conv) {
            snprintf(msg, NEWTON_MSG, "Newton did not converge in %d iterations "
                     "(last |du|/eps = %.3g against %.3g, residual max|r| = %.3g; "
                     "c/eps = %g, delta/eps = %g)", o->maxit, ldu, ltol, lres, s->c, s->delta);
            return NEWTON_MAXIT;
        }
        for (i = 0; i < s->ns; i++) s->uy[i] = s->u[mesh_sdof(me, me->if0 + i, 1)];
        /* the forces stay those of the solved set: the history needs them */
        newton_lj_state(w, s, n);
        if (!newton_grown(w, s, n)) break;
    }
    return 0;
}
