/* gtoe.c -- a window's block of G as Toeplitz plus low rank (see gtoe.h). */
#include "gtoe.h"
#include "lapack.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define GTOE_P 32      /* range finder's columns: the largest rank a segment
                          may have (measured at tol 1e-11: 22-23 on the
                          2056-node segments of a 4111-node fine zone,
                          15 on 1028) */
#define GTOE_MAXLOG 30

typedef struct {
    int s0;            /* first node */
    int r;             /* rank; -1 not made yet, -2 failed (dgemv serves) */
    double *u, *v;     /* [len*r] each */
} gtoe_seg;

struct gtoe {
    const surf_t *sf;
    int ns, jm, dmax;  /* generator g(d), 0 <= d <= dmax, about node jm */
    int len, stride, nseg;
    gtoe_seg *seg;
    double tol, gmax;
    double *g;         /* [dmax+1] */
    int nmax;          /* largest FFT, nmax/2 <= dmax */
    gtoe_cpx *tw;      /* [nmax/2] twiddles of nmax points */
    double *spec[GTOE_MAXLOG + 1]; /* [N] the circulant's (real) spectrum, N = 2^k */
    gtoe_cpx *a;       /* [nmax] */
    long nfft, nback;
};

/* FFT of n points with the twiddles of an FFT ws times as long. */
static void gtoe_fft_s(gtoe_cpx *a, int n, const gtoe_cpx *w, int ws, int inv)
{
    int i, j, len;
    const double sg = inv ? -1.0 : 1.0;
    for (i = 1, j = 0; i < n; i++) {
        int bit = n >> 1;
        for (; j & bit; bit >>= 1) j ^= bit;
        j ^= bit;
        if (i < j) { gtoe_cpx t = a[i]; a[i] = a[j]; a[j] = t; }
    }
    for (len = 2; len <= n; len <<= 1) {
        const int half = len / 2, step = ws * (n / len);
        for (i = 0; i < n; i += len)
            for (j = 0; j < half; j++) {
                const double zr = w[j * step].re, zi = sg * w[j * step].im;
                gtoe_cpx *p = a + i + j, *q = p + half;
                const double vr = q->re * zr - q->im * zi, vi = q->re * zi + q->im * zr;
                q->re = p->re - vr; q->im = p->im - vi;
                p->re += vr; p->im += vi;
            }
    }
}

void gtoe_fft(gtoe_cpx *a, int n, const gtoe_cpx *w, int inv)
{
    gtoe_fft_s(a, n, w, 1, inv);
}

gtoe_t *gtoe_alloc(const surf_t *sf, double tol)
{
    gtoe_t *t;
    int d, k;
    if (!sf || !sf->prop || !(tol > 0) || sf->ns < 64) return NULL;
    if (!(t = calloc(1, sizeof *t))) return NULL;
    t->sf = sf;
    t->ns = sf->ns;
    t->jm = sf->ns / 2;
    t->dmax = t->ns - 1 - t->jm < t->jm ? t->ns - 1 - t->jm : t->jm;
    t->len = t->dmax + 1;
    t->stride = t->len / 4 > 0 ? t->len / 4 : 1;
    t->nseg = (t->ns - t->len + t->stride - 1) / t->stride + 1;
    t->tol = tol;
    for (t->nmax = 2; t->nmax <= t->dmax; t->nmax *= 2) {}  /* nmax/2 <= dmax < nmax */
    t->seg = calloc((size_t)t->nseg, sizeof *t->seg);
    t->g = malloc((size_t)(t->dmax + 1) * sizeof(double));
    t->tw = malloc((size_t)(t->nmax / 2) * sizeof(gtoe_cpx));
    t->a = malloc((size_t)t->nmax * sizeof(gtoe_cpx));
    if (!t->seg || !t->g || !t->tw || !t->a) return gtoe_free(t);
    for (k = 0; k < t->nseg; k++) {
        t->seg[k].s0 = k < t->nseg - 1 ? k * t->stride : t->ns - t->len;
        t->seg[k].r = -1;
    }
    for (d = 0; d < t->nmax / 2; d++) {
        t->tw[d].re = cos(-2 * M_PI * d / t->nmax);
        t->tw[d].im = sin(-2 * M_PI * d / t->nmax);
    }
    t->g[0] = -1;      /* not read from G yet */
    return t;
}

gtoe_t *gtoe_free(gtoe_t *t)
{
    int k;
    if (!t) return NULL;
    for (k = 0; t->seg && k < t->nseg; k++) {
        free(t->seg[k].u);
        free(t->seg[k].v);
    }
    for (k = 0; k <= GTOE_MAXLOG; k++) free(t->spec[k]);
    free(t->seg);
    free(t->g);
    free(t->tw);
    free(t->a);
    free(t);
    return NULL;
}

void gtoe_stats(const gtoe_t *t, long *nfft, long *nback)
{
    *nfft = t ? t->nfft : 0;
    *nback = t ? t->nback : 0;
}

/* Uniform numbers in [-1, 1) from a seeded xorshift: the same segments
 * from the same G, run after run. */
static double gtoe_rand(uint64_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    return (double)(*s >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

/* q = an orthonormal basis of the columns of q (L x p), by QR.  0 or -1. */
static int gtoe_orth(double *q, int L, int p)
{
    double wq, *tau = malloc((size_t)p * sizeof(double)), *wk;
    int lwork = -1, info;
    if (!tau) return -1;
    dgeqrf_(&L, &p, q, &L, tau, &wq, &lwork, &info);
    lwork = (int)wq > p * 64 ? (int)wq : p * 64;
    if (!(wk = malloc((size_t)lwork * sizeof(double)))) { free(tau); return -1; }
    dgeqrf_(&L, &p, q, &L, tau, wk, &lwork, &info);
    if (!info) dorgqr_(&L, &p, &p, q, &L, tau, wk, &lwork, &info);
    free(wk);
    free(tau);
    return info ? -1 : 0;
}

/* The generator from G's middle column, once G is whole.  0, or 1 when
 * its columns are not all made yet. */
static int gtoe_generator(gtoe_t *t)
{
    const surf_t *sf = t->sf;
    int d;
    if (t->g[0] >= 0) return 0;
    for (d = 0; d < t->ns; d++)
        if (!sf->done[d]) return 1;
    t->gmax = 0;
    for (d = 0; d <= t->dmax; d++) {
        t->g[d] = 0.5 * (sf->col[t->jm][t->jm + d] + sf->col[t->jm][t->jm - d]);
        t->gmax = fmax(t->gmax, fabs(t->g[d]));
    }
    for (d = 0; d < t->ns; d++) t->gmax = fmax(t->gmax, fabs(sf->col[d][d]));
    return 0;
}

/* Segment sg's factors: R = G - T on its block, range-found and truncated,
 * then checked on two random vectors; r = -2 if it fails (no room, a rank
 * above GTOE_P, the check): dgemv serves its windows. */
static void gtoe_segment(gtoe_t *t, gtoe_seg *sg)
{
    const int L = t->len, p = GTOE_P, s0 = sg->s0;
    const double one = 1.0, zero = 0.0, bound = t->tol * t->gmax;
    double *rm, *om, *q, *c, *sv, *uc, *vt, *wk = NULL, wq, e;
    int i, j, k, r, info, lwork = -1, *iw = NULL, pass;
    uint64_t seed = (uint64_t)0x9e3779b97f4a7c15 ^ (uint64_t)(unsigned)s0;
    rm = malloc((size_t)L * (size_t)L * sizeof(double));
    om = malloc(3 * (size_t)L * (size_t)p * sizeof(double));
    sv = malloc((size_t)p * sizeof(double));
    vt = malloc((size_t)p * (size_t)p * sizeof(double));
    iw = malloc(8 * (size_t)p * sizeof(int));
    if (!rm || !om || !sv || !vt || !iw) goto out;
    q = om + (size_t)L * (size_t)p;
    c = q + (size_t)L * (size_t)p;
    for (j = 0; j < L; j++)
        for (i = 0; i < L; i++)
            rm[(size_t)j * (size_t)L + (size_t)i] =
                t->sf->col[s0 + j][s0 + i] - t->g[i > j ? i - j : j - i];
    for (k = 0; k < L * p; k++) om[k] = gtoe_rand(&seed);
    /* Q = orth(R orth(R Omega)): one power iteration (R is symmetric) */
    dgemm_("N", "N", &L, &p, &L, &one, rm, &L, om, &L, &zero, q, &L);
    if (gtoe_orth(q, L, p)) goto out;
    dgemm_("N", "N", &L, &p, &L, &one, rm, &L, q, &L, &zero, c, &L);
    memcpy(q, c, (size_t)L * (size_t)p * sizeof(double));
    if (gtoe_orth(q, L, p)) goto out;
    /* R ~ Q Q^T R = Q C^T with C = R Q = Uc S Vt: R ~ (Q Vt^T) S Uc^T */
    dgemm_("N", "N", &L, &p, &L, &one, rm, &L, q, &L, &zero, c, &L);
    uc = om;
    dgesdd_("S", &L, &p, c, &L, sv, uc, &L, vt, &p, &wq, &lwork, iw, &info);
    lwork = (int)wq;
    if (!(wk = malloc((size_t)lwork * sizeof(double)))) goto out;
    dgesdd_("S", &L, &p, c, &L, sv, uc, &L, vt, &p, wk, &lwork, iw, &info);
    for (r = 0; r < p && sv[r] > bound; r++) {}
    if (info || r == p) goto out;
    sg->u = malloc((size_t)L * (size_t)(r > 0 ? r : 1) * sizeof(double));
    sg->v = malloc((size_t)L * (size_t)(r > 0 ? r : 1) * sizeof(double));
    if (!sg->u || !sg->v) goto out;
    for (k = 0; k < r; k++)
        for (i = 0; i < L; i++) {
            double s = 0;
            for (j = 0; j < p; j++) s += q[(size_t)j * (size_t)L + (size_t)i] * vt[(size_t)k + (size_t)j * (size_t)p];
            sg->u[(size_t)k * (size_t)L + (size_t)i] = s;
            sg->v[(size_t)k * (size_t)L + (size_t)i] = sv[k] * uc[(size_t)k * (size_t)L + (size_t)i];
        }
    sg->r = r;
    /* the check: max |R x - U V^T x| <= 2 tol max|G| |x|_2 on two random
     * x (the truncation alone gives s_r |x|_2, s_r <= tol max|G|) */
    for (pass = 0; pass < 2 && sg->r >= 0; pass++) {
        double *x = c, *y = c + L, x2 = 0;
        for (i = 0; i < L; i++) { x[i] = gtoe_rand(&seed); x2 += x[i] * x[i]; }
        dgemv_("N", &L, &L, &one, rm, &L, x, &(int){1}, &zero, y, &(int){1});
        for (k = 0; k < r; k++) {
            double ck = 0;
            for (j = 0; j < L; j++) ck += sg->v[(size_t)k * (size_t)L + (size_t)j] * x[j];
            for (i = 0; i < L; i++) y[i] -= sg->u[(size_t)k * (size_t)L + (size_t)i] * ck;
        }
        for (e = 0, i = 0; i < L; i++) e = fmax(e, fabs(y[i]));
        if (!(e <= 2 * bound * sqrt(x2))) sg->r = -2;
    }
out:
    if (sg->r < 0) {
        free(sg->u);
        free(sg->v);
        sg->u = sg->v = NULL;
        sg->r = -2;
    }
    free(rm);
    free(om);
    free(sv);
    free(vt);
    free(iw);
    free(wk);
}

/* The spectrum of the circulant c(k) = g(min(k, N-k)) of N = 2^lg points,
 * real since c is real and even.  0 or -1. */
static int gtoe_spectrum(gtoe_t *t, int lg)
{
    const int n = 1 << lg;
    int k;
    if (t->spec[lg]) return 0;
    if (!(t->spec[lg] = malloc((size_t)n * sizeof(double)))) return -1;
    for (k = 0; k < n; k++) {
        t->a[k].re = t->g[k < n - k ? k : n - k];
        t->a[k].im = 0;
    }
    gtoe_fft_s(t->a, n, t->tw, t->nmax / n, 0);
    for (k = 0; k < n; k++) t->spec[lg][k] = t->a[k].re;
    return 0;
}

int gtoe_mv(gtoe_t *t, int i0, int n, const double *x, double *y, const double *x2, double *y2)
{
    gtoe_seg *sg = NULL;
    double cf[GTOE_P], cf2[GTOE_P];
    const int nv = x2 ? 2 : 1;
    int k, j, lg, nn, best = -1, o;
    if (n <= 0) return 0;
    for (lg = 1; (1 << lg) < 2 * n - 1; lg++) {}
    nn = 1 << lg;
    if (!t || nn > t->nmax || gtoe_generator(t)) goto back;
    for (k = 0; k < t->nseg; k++) {        /* the segment centred nearest */
        int s0 = t->seg[k].s0, dist = abs(2 * i0 + n - 2 * s0 - t->len);
        if (s0 <= i0 && i0 + n <= s0 + t->len && t->seg[k].r != -2 && (best < 0 || dist < best)) {
            best = dist;
            sg = t->seg + k;
        }
    }
    if (!sg) goto back;
    if (sg->r == -1) gtoe_segment(t, sg);
    if (sg->r < 0 || gtoe_spectrum(t, lg)) goto back;
    o = i0 - sg->s0;
    for (k = 0; k < sg->r; k++) {          /* V^T x first: y may be x */
        const double *vk = sg->v + (size_t)k * (size_t)t->len + (size_t)o;
        double s = 0, s2 = 0;
        for (j = 0; j < n; j++) s += vk[j] * x[j];
        if (x2)
            for (j = 0; j < n; j++) s2 += vk[j] * x2[j];
        cf[k] = s;
        cf2[k] = s2;
    }
    for (j = 0; j < n; j++) {
        t->a[j].re = x[j];
        t->a[j].im = x2 ? x2[j] : 0.0;
    }
    for (j = n; j < nn; j++) t->a[j].re = t->a[j].im = 0;
    gtoe_fft_s(t->a, nn, t->tw, t->nmax / nn, 0);
    for (j = 0; j < nn; j++) {
        t->a[j].re *= t->spec[lg][j];
        t->a[j].im *= t->spec[lg][j];
    }
    gtoe_fft_s(t->a, nn, t->tw, t->nmax / nn, 1);
    for (j = 0; j < n; j++) y[j] = t->a[j].re / nn;
    if (x2)
        for (j = 0; j < n; j++) y2[j] = t->a[j].im / nn;
    for (k = 0; k < sg->r; k++) {
        const double *uk = sg->u + (size_t)k * (size_t)t->len + (size_t)o;
        for (j = 0; j < n; j++) y[j] += uk[j] * cf[k];
        if (x2)
            for (j = 0; j < n; j++) y2[j] += uk[j] * cf2[k];
    }
    t->nfft += nv;
    return 0;
back:
    if (t) t->nback += nv;
    return 1;
}
