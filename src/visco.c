/* visco.c -- nodal-history viscoelasticity (see visco.h).
 *
 * The step's interpolant of u in time is linear, or quadratic through the
 * start of the step before (u_prev, dt_prev): with dt >> tau_k the linear
 * one gives w_k the rate of the step's midpoint, dE_k tau_k (u_new -
 * u_old)/dt, a lag of dt/2 that makes the step's error first order at low
 * speed; the quadratic one gives the rate at the step's end (doc/theory.md
 * sec. 6).  After a kink of the path (a reversal, a step of no duration,
 * the start) the first step is linear. */
#include "visco.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

struct visco {
    int narm;                   /* 0: elastic, no history at all */
    int n;                      /* length of the history vectors */
    int surface;                /* 1: surface vectors (and z_k kept) */
    double e0;                  /* relaxed Young's modulus */
    double de[VISCO_MAXARM];    /* arm moduli, sum = Einf - E0 */
    double tau[VISCO_MAXARM];   /* arm times / tau */
    int quadratic;              /* 1: the quadratic interpolant where it applies */
    double a[VISCO_MAXARM], b[VISCO_MAXARM]; /* of the current dt: u_new - u_old's */
    double c[VISCO_MAXARM];     /*   and u_prev - u_old's coefficient (0: linear) */
    double e;                   /* effective modulus of the current dt */
    double dt;                  /* the current step's duration */
    double *w;                  /* [narm*n] */
    double *uold;               /* [n] u at the start of the step */
    double *z;                  /* [narm*n] surface force-space vectors */
    double *zeta;               /* [n] (f - sum z) / E0 at the start of the step */
    double *uprev;              /* [n] u at the start of the step before */
    double *zprev;              /* [n] its twin (surface) */
    double dtprev;              /* that step's duration; 0: none (linear next) */
};

/* Below this ratio of the step before to the current one the quadratic
 * interpolant is an extrapolation from a point too close: linear. */
#define VISCO_DTPREV_MIN 1e-3

visco_t *visco_alloc(const visco_law *law, int n, int surface)
{
    visco_t *v = calloc(1, sizeof *v);
    int k;
    size_t sz;
    if (!v) return NULL;
    v->n = n;
    v->surface = surface;
    v->e0 = law->e0;
    v->e = law->e0;
    v->quadratic = law->quadratic;
    if (law->einf > law->e0) {
        if (law->narm < 1 || law->narm > VISCO_MAXARM) return visco_free(v);
        v->narm = law->narm;
        for (k = 0; k < v->narm; k++) {
            v->de[k] = (law->einf - law->e0) * law->share[k];
            v->tau[k] = law->tau[k];
        }
    }
    if (v->narm == 0) return v;
    sz = (size_t)v->narm * (size_t)n * sizeof(double);
    v->w = calloc(1, sz);
    v->uold = calloc((size_t)n, sizeof(double));
    v->uprev = calloc((size_t)n, sizeof(double));
    if (surface) {
        v->z = calloc(1, sz);
        v->zeta = calloc((size_t)n, sizeof(double));
        v->zprev = calloc((size_t)n, sizeof(double));
    }
    if (!v->w || !v->uold || !v->uprev ||
        (surface && (!v->z || !v->zeta || !v->zprev)))
        return visco_free(v);
    return v;
}

visco_t *visco_free(visco_t *v)
{
    if (!v) return NULL;
    free(v->w);
    free(v->uold);
    free(v->z);
    free(v->zeta);
    free(v->uprev);
    free(v->zprev);
    free(v);
    return NULL;
}

void visco_start(visco_t *v, const double *u, const double *f)
{
    size_t n = (size_t)v->n;
    int i;
    if (v->narm == 0) return;
    memset(v->w, 0, (size_t)v->narm * n * sizeof(double));
    memcpy(v->uold, u, n * sizeof(double));
    v->dtprev = 0;
    if (v->surface) {
        memset(v->z, 0, (size_t)v->narm * n * sizeof(double));
        for (i = 0; i < v->n; i++) v->zeta[i] = f[i] / v->e0;
    }
}

void visco_kink(visco_t *v)
{
    v->dtprev = 0;
}

int visco_relinearize(visco_t *v, double *e)
{
    if (v->narm == 0 || v->dtprev == 0 || v->c[0] == 0) return 0;
    v->dtprev = 0;
    *e = visco_coef(v, v->dt);
    return 1;
}

/* g(x) = x (1 + e^-x) - 2 (1 - e^-x) = sum_{n>=3} (-1)^(n-1) (n-2) x^n / n!,
 * by its series where the closed form cancels */
static double visco_g(double x)
{
    if (x < 0.5) {
        double t = x * x * x / 6, s = 0;
        int n;
        for (n = 3; n < 24; n++) {
            s += (double)(n - 2) * t;
            t *= -x / (n + 1);
        }
        return s;
    }
    return 2 * x + x * expm1(-x) + 2 * expm1(-x);
}

void visco_step_coef(const visco_t *v, int k, double dt, double dtprev, double *a,
                     double *b, double *c)
{
    double x = dt / v->tau[k];
    *a = exp(-x);
    *b = x > 0 ? -expm1(-x) / x : 1.0;   /* expm1: no loss as dt -> 0 */
    *c = 0;
    if (v->quadratic && dt > 0 && dtprev > VISCO_DTPREV_MIN * dt) {
        /* u = u_old + d1 s + d2 s^2 through u_prev at -dtprev: the integral
         * of exp(-(dt - s)/tau) 2 d2 (s - dt/2) ds adds k2 d2 */
        double k2 = v->tau[k] * v->tau[k] * visco_g(x);
        *b += k2 / (dt * (dt + dtprev));
        *c = k2 / (dtprev * (dt + dtprev));
    }
}

double visco_coef(visco_t *v, double dt)
{
    int k;
    v->e = v->e0;
    v->dt = dt;
    for (k = 0; k < v->narm; k++) {
        visco_step_coef(v, k, dt, v->dtprev, &v->a[k], &v->b[k], &v->c[k]);
        v->e += v->de[k] * v->b[k];
    }
    return v->e;
}

void visco_history(const visco_t *v, double *h)
{
    int i, k;
    memset(h, 0, (size_t)v->n * sizeof(double));
    for (k = 0; k < v->narm; k++) {
        const double *wk = v->w + (size_t)k * (size_t)v->n;
        double a = v->a[k], c = v->de[k] * v->b[k], cp = v->de[k] * v->c[k];
        if (cp == 0)
            for (i = 0; i < v->n; i++) h[i] += a * wk[i] - c * v->uold[i];
        else
            for (i = 0; i < v->n; i++)
                h[i] += a * wk[i] - c * v->uold[i] + cp * (v->uprev[i] - v->uold[i]);
    }
}

void visco_commit(visco_t *v, const double *u, const double *f)
{
    size_t n = (size_t)v->n;
    double sb = 0, db[VISCO_MAXARM], dc[VISCO_MAXARM];
    int i, k;
    if (v->narm == 0) return;
    for (k = 0; k < v->narm; k++) {
        double *wk = v->w + (size_t)k * n;
        double c = v->de[k] * v->b[k], cp = v->de[k] * v->c[k];
        if (cp == 0)
            for (i = 0; i < v->n; i++) wk[i] = v->a[k] * wk[i] + c * (u[i] - v->uold[i]);
        else
            for (i = 0; i < v->n; i++)
                wk[i] = v->a[k] * wk[i] + c * (u[i] - v->uold[i]) + cp * (v->uprev[i] - v->uold[i]);
    }
    memcpy(v->uprev, v->uold, n * sizeof(double));
    memcpy(v->uold, u, n * sizeof(double));
    v->dtprev = v->dt;
    if (!v->surface) return;
    /* z_k <- a_k z_k + dE_k (b_k (zeta_new - zeta) + c_k (zeta_prev - zeta)),
     * zeta_new = (f - sum z_new)/E0: node by node, solved for S = sum z_new
     * first */
    for (k = 0; k < v->narm; k++) {     /* the same at every node */
        db[k] = v->de[k] * v->b[k];
        dc[k] = v->de[k] * v->c[k];
        sb += db[k];
    }
    for (i = 0; i < v->n; i++) {
        double sa = 0, s, znew, dprev = v->zprev[i] - v->zeta[i];
        for (k = 0; k < v->narm; k++) {
            sa += v->a[k] * v->z[(size_t)k * n + (size_t)i];
            if (v->c[k] != 0) sa += dc[k] * dprev;
        }
        s = (sa + sb * (f[i] / v->e0 - v->zeta[i])) / (1 + sb / v->e0);
        znew = (f[i] - s) / v->e0;
        for (k = 0; k < v->narm; k++) {
            double *zk = v->z + (size_t)k * n + (size_t)i;
            *zk = v->a[k] * *zk + db[k] * (znew - v->zeta[i]);
            if (v->c[k] != 0) *zk += dc[k] * dprev;
        }
        v->zprev[i] = v->zeta[i];
        v->zeta[i] = znew;
    }
}

double visco_dissipation(const visco_t *v, const band_t *k1, double *work)
{
    double d = 0;
    int i, k;
    for (k = 0; k < v->narm; k++) {
        const double *wk = v->w + (size_t)k * (size_t)v->n;
        double q = 0;
        if (k1) {
            band_mv(k1, 1.0, wk, 0.0, work);
            for (i = 0; i < v->n; i++) q += wk[i] * work[i];
        } else {
            const double *zk = v->z + (size_t)k * (size_t)v->n;
            for (i = 0; i < v->n; i++) q += zk[i] * wk[i];
        }
        d += q / (v->de[k] * v->tau[k]);
    }
    return d;
}

double visco_retardation(const visco_t *v)
{
    double t = 0, einf = v->e0;
    int k;
    for (k = 0; k < v->narm; k++) einf += v->de[k];
    for (k = 0; k < v->narm; k++) t = fmax(t, v->tau[k] * einf / v->e0);
    return t;
}

int visco_narm(const visco_t *v)
{
    return v->narm;
}

int visco_n(const visco_t *v)
{
    return v->n;
}

double visco_e0(const visco_t *v)
{
    return v->e0;
}

void visco_arm(const visco_t *v, int k, double *de, double *tau)
{
    if (de) *de = v->de[k];
    if (tau) *tau = v->tau[k];
}

double visco_energy(const visco_t *v, const band_t *k1, const double *u, double acc,
                    double *work)
{
    size_t n = (size_t)v->n, i;
    int k;
    if (v->narm == 0) return acc;
    if (v->surface) {
        for (i = 0; i < n; i++) acc += 0.5 * v->e0 * v->uold[i] * v->zeta[i];
        for (k = 0; k < v->narm; k++)
            for (i = 0; i < n; i++)
                acc += 0.5 * v->z[(size_t)k * n + i] * v->w[(size_t)k * n + i] / v->de[k];
        return acc;
    }
    band_mv(k1, 1.0, u, 0.0, work);
    for (i = 0; i < n; i++) acc += 0.5 * v->e0 * u[i] * work[i];
    for (k = 0; k < v->narm; k++) {
        const double *wk = v->w + (size_t)k * n;
        band_mv(k1, 1.0, wk, 0.0, work);
        for (i = 0; i < n; i++) acc += 0.5 * wk[i] * work[i] / v->de[k];
    }
    return acc;
}

int visco_state_len(const visco_t *v)
{
    if (v->narm == 0) return 0;
    return (v->narm + 2) * v->n * (v->surface ? 2 : 1) + 1;
}

/* The packed state's arrays in order, each with its length: their number
 * (the step before's, for the quadratic interpolant, last). */
static int visco_segs(const visco_t *v, double *seg[7], size_t len[7])
{
    size_t n = (size_t)v->n, na = (size_t)v->narm;
    int k = 0;
    if (v->narm == 0) return 0;
    seg[k] = v->w; len[k++] = na * n;
    seg[k] = v->uold; len[k++] = n;
    if (v->surface) {
        seg[k] = v->z; len[k++] = na * n;
        seg[k] = v->zeta; len[k++] = n;
    }
    seg[k] = v->uprev; len[k++] = n;
    if (v->surface) { seg[k] = v->zprev; len[k++] = n; }
    seg[k] = (double *)&v->dtprev; len[k++] = 1;
    return k;
}

void visco_state_save(const visco_t *v, double *x)
{
    double *seg[7];
    size_t len[7];
    int k, ns = visco_segs(v, seg, len);
    for (k = 0; k < ns; k++) {
        memcpy(x, seg[k], len[k] * sizeof(double));
        x += len[k];
    }
}

void visco_state_restore(visco_t *v, const double *x)
{
    double *seg[7];
    size_t len[7];
    int k, ns = visco_segs(v, seg, len);
    for (k = 0; k < ns; k++) {
        memcpy(seg[k], x, len[k] * sizeof(double));
        x += len[k];
    }
}

void visco_q(const visco_t *v, double *q)
{
    size_t n = (size_t)v->n, i;
    int k;
    for (k = 0; k < v->narm; k++)
        for (i = 0; i < n; i++)
            q[(size_t)k * n + i] = v->uold[i] - v->w[(size_t)k * n + i] / v->de[k];
}

double visco_qdist(const visco_t *v, const double *a, const double *b)
{
    size_t n = (size_t)v->n, na = (size_t)v->narm, i;
    double dmax = 0;
    int k;
    for (k = 0; k < v->narm; k++)
        for (i = 0; i < n; i++) {
            double qa = a[na * n + i] - a[(size_t)k * n + i] / v->de[k];
            double qb = b[na * n + i] - b[(size_t)k * n + i] / v->de[k];
            dmax = fmax(dmax, fabs(qa - qb));
        }
    return dmax;
}

const double *visco_w(const visco_t *v, int k)
{
    return v->w + (size_t)k * (size_t)v->n;
}

const double *visco_z(const visco_t *v, int k)
{
    return v->z ? v->z + (size_t)k * (size_t)v->n : NULL;
}

const double *visco_zeta(const visco_t *v)
{
    return v->zeta;
}

int visco_surface(const visco_t *v)
{
    return v->surface;
}

void visco_set(visco_t *v, const double *u, const double *w, int ldw)
{
    size_t n = (size_t)v->n;
    int k;
    if (v->narm == 0) return;
    for (k = 0; k < v->narm; k++)
        memcpy(v->w + (size_t)k * n, w + (size_t)k * (size_t)ldw, n * sizeof(double));
    memcpy(v->uold, u, n * sizeof(double));
    v->dtprev = 0;
}

void visco_set_twins(visco_t *v, const double *zeta, const double *z)
{
    size_t n = (size_t)v->n;
    if (v->narm == 0 || !v->surface) return;
    memcpy(v->zeta, zeta, n * sizeof(double));
    memcpy(v->z, z, (size_t)v->narm * n * sizeof(double));
}
