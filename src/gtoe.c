/* gtoe.c -- products with G's columns of a window as Toeplitz plus low rank,
 * by FFT (see gtoe.h). */
#include "gtoe.h"
#include "lapack.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define GTOE_P0 16     /* the range finder's first try: 16 columns without a
                          power iteration, then twice as many with one */
#define GTOE_P 32      /* columns at most, the largest rank a segment may
                          have + 1 (measured at tol 1e-10: 10 on the inner
                          2056-node segments of a 4111-node fine zone, 21
                          on the two at its ends) */
#define GTOE_PF 64     /* the same for the rows outside a segment (measured:
                          23-26 at 1e-10, next to the segment); blocks of
                          fewer rows stay dense */
#define GTOE_MAXLOG 30

typedef struct {
    int s0;            /* first node */
    int r;             /* rank; -1 not made yet, -2 failed (dgemv serves) */
    double *u, *v;     /* [len*r] each: R(s0+i, s0+j) ~ sum_k u(i,k) v(j,k) */
    int far;           /* the rows outside: -1 not made yet, -2 failed, 1 made */
    int rl, rr;        /* ranks of G(0:s0, seg) and G(s0+len:ns, seg) */
    double *ul, *vl;   /* [s0*rl], [len*rl] */
    double *ur, *vr;   /* [(ns-s0-len)*rr], [len*rr] */
} gtoe_seg;

struct gtoe {
    const surf_t *sf;
    int ns, jm, dmax;  /* generator g(d), 0 <= d <= dmax, about node jm */
    int len, stride, nseg;
    gtoe_seg *seg;
    double tol, gmax;
    double *g;         /* [dmax+1] */
    int nmax;          /* largest window FFT, nmax/2 <= dmax */
    int nbig;          /* the all-rows FFT, 2 nmax > 2 dmax */
    gtoe_cpx *tw;      /* [nbig/2] twiddles of nbig points */
    gtoe_cpx *ws;      /* [nbig] ws[h + j] = exp(-i pi j/h), j < h: each stage's own */
    int *rev[GTOE_MAXLOG + 1];     /* [2^k] bit reversal of k bits */
    double *spec[GTOE_MAXLOG + 1]; /* [N] the circulant's (real) spectrum, N = 2^k */
    double *specb[GTOE_MAXLOG + 1]; /* the same in bit-reversed order */
    double *band;      /* [nbig] that of g(d) for d <= dmax and 0 beyond */
    gtoe_cpx *a;       /* [nbig] */
    long nfft, nall, nback;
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

/* The products' FFTs: a forward transform by decimation in frequency
 * (natural order in, bit-reversed out) and the inverse by decimation in
 * time (bit-reversed in, natural out, unscaled), so that neither permutes,
 * with each stage's twiddles contiguous (ws). */
static void gtoe_dif(gtoe_cpx *a, int n, const gtoe_cpx *ws)
{
    int h, i, j;
    for (h = n / 2; h >= 1; h >>= 1) {
        const gtoe_cpx *w = ws + h;
        for (i = 0; i < n; i += 2 * h)
            for (j = 0; j < h; j++) {
                gtoe_cpx *p = a + i + j, *q = p + h;
                const double dr = p->re - q->re, di = p->im - q->im;
                p->re += q->re;
                p->im += q->im;
                q->re = dr * w[j].re - di * w[j].im;
                q->im = dr * w[j].im + di * w[j].re;
            }
    }
}

static void gtoe_dit_inv(gtoe_cpx *a, int n, const gtoe_cpx *ws)
{
    int h, i, j;
    for (h = 1; h < n; h <<= 1) {
        const gtoe_cpx *w = ws + h;
        for (i = 0; i < n; i += 2 * h)
            for (j = 0; j < h; j++) {
                gtoe_cpx *p = a + i + j, *q = p + h;
                const double vr = q->re * w[j].re + q->im * w[j].im;
                const double vi = q->im * w[j].re - q->re * w[j].im;
                q->re = p->re - vr;
                q->im = p->im - vi;
                p->re += vr;
                p->im += vi;
            }
    }
}

/* log2 of n = 2^k. */
static int lgb(int n)
{
    int k = 0;
    while ((1 << k) < n) k++;
    return k;
}

/* The bit reversal of lg bits, made once.  NULL if out of memory. */
static const int *gtoe_rev(gtoe_t *t, int lg)
{
    const int n = 1 << lg;
    int i, j, b;
    if (t->rev[lg]) return t->rev[lg];
    if (!(t->rev[lg] = malloc((size_t)n * sizeof(int)))) return NULL;
    for (i = 0; i < n; i++) {
        for (j = 0, b = 0; b < lg; b++) j |= ((i >> b) & 1) << (lg - 1 - b);
        t->rev[lg][i] = j;
    }
    return t->rev[lg];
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
    t->nbig = 2 * t->nmax;
    t->seg = calloc((size_t)t->nseg, sizeof *t->seg);
    t->g = malloc((size_t)(t->dmax + 1) * sizeof(double));
    t->tw = malloc((size_t)(t->nbig / 2) * sizeof(gtoe_cpx));
    t->ws = malloc((size_t)t->nbig * sizeof(gtoe_cpx));
    t->a = malloc((size_t)t->nbig * sizeof(gtoe_cpx));
    if (!t->seg || !t->g || !t->tw || !t->ws || !t->a) return gtoe_free(t);
    for (k = 0; k < t->nseg; k++) {
        t->seg[k].s0 = k < t->nseg - 1 ? k * t->stride : t->ns - t->len;
        t->seg[k].r = -1;
        t->seg[k].far = -1;
    }
    for (d = 0; d < t->nbig / 2; d++) {
        t->tw[d].re = cos(-2 * M_PI * d / t->nbig);
        t->tw[d].im = sin(-2 * M_PI * d / t->nbig);
    }
    for (k = 1; k < t->nbig; k *= 2)
        for (d = 0; d < k; d++) {
            t->ws[k + d].re = cos(-M_PI * d / k);
            t->ws[k + d].im = sin(-M_PI * d / k);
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
        free(t->seg[k].ul);
        free(t->seg[k].vl);
        free(t->seg[k].ur);
        free(t->seg[k].vr);
    }
    free(t->band);
    for (k = 0; k <= GTOE_MAXLOG; k++) {
        free(t->spec[k]);
        free(t->specb[k]);
        free(t->rev[k]);
    }
    free(t->ws);
    free(t->seg);
    free(t->g);
    free(t->tw);
    free(t->a);
    free(t);
    return NULL;
}

void gtoe_stats(const gtoe_t *t, long *nfft, long *nall, long *nback)
{
    *nfft = t ? t->nfft : 0;
    *nall = t ? t->nall : 0;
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

/* A (m x L, leading dimension lda) ~ u v^T, u m x r, v L x r: a
 * randomized range finder of p columns (with one power iteration if
 * power), then the SVD of A^T Q; for a symmetric A (sym, m = L) instead
 * the eigenvectors W of Q^T A Q, u = W Lambda, v = W, so that u v^T is
 * symmetric as A is (a non-symmetric compliance would make an elastic
 * contact lose energy around a cycle: 1e-8 of W_hat at 1e-10 of max|G|).
 * The singular values (|eigenvalues|) above bound kept; then checked on
 * two random x: max |A x - u v^T x| <= 2 bound |x|_2 (the truncation
 * alone gives s_r |x|_2 <= bound |x|_2).  Returns the rank r (u, v
 * allocated), or -1: a rank of p or more, a failed check, no room. */
static int gtoe_lowrank(const double *a, int lda, int m, int L, int p, int power, int sym,
                        double bound, uint64_t *seed, double **u, double **v)
{
    const double one = 1.0, zero = 0.0;
    double *om, *q, *c, *sv, *uc, *vt, *wk = NULL, wq, e;
    int i, j, k, r = -1, info, lwork = -1, *iw, pass, mp = m > L ? m : L;
    *u = *v = NULL;
    if (m < p || L < p) return -1;
    om = malloc(3 * (size_t)mp * (size_t)p * sizeof(double));
    sv = malloc((size_t)p * sizeof(double));
    vt = malloc((size_t)p * (size_t)p * sizeof(double));
    iw = malloc(8 * (size_t)p * sizeof(int));
    if (!om || !sv || !vt || !iw) goto out;
    q = om + (size_t)mp * (size_t)p;
    c = q + (size_t)mp * (size_t)p;
    for (k = 0; k < L * p; k++) om[k] = gtoe_rand(seed);
    /* Q = orth(A Omega), or orth(A A^T orth(A Omega)) */
    dgemm_("N", "N", &m, &p, &L, &one, a, &lda, om, &L, &zero, q, &m);
    if (gtoe_orth(q, m, p)) goto out;
    if (power) {
        dgemm_("T", "N", &L, &p, &m, &one, a, &lda, q, &m, &zero, c, &L);
        dgemm_("N", "N", &m, &p, &L, &one, a, &lda, c, &L, &zero, q, &m);
        if (gtoe_orth(q, m, p)) goto out;
    }
    if (sym) {                   /* A ~ Q B Q^T, B = Q^T A Q = V Lambda V^T */
        double *b = vt;
        int *ord = iw;
        dgemm_("N", "N", &m, &p, &L, &one, a, &lda, q, &m, &zero, c, &m);
        dgemm_("T", "N", &p, &p, &m, &one, q, &m, c, &m, &zero, b, &p);
        for (j = 0; j < p; j++)
            for (i = 0; i < j; i++)
                b[(size_t)i + (size_t)j * (size_t)p] = b[(size_t)j + (size_t)i * (size_t)p] =
                    0.5 * (b[(size_t)i + (size_t)j * (size_t)p] + b[(size_t)j + (size_t)i * (size_t)p]);
        lwork = -1;
        dsyev_("V", "U", &p, b, &p, sv, &wq, &lwork, &info);
        lwork = (int)wq;
        if (!(wk = malloc((size_t)lwork * sizeof(double)))) goto out;
        dsyev_("V", "U", &p, b, &p, sv, wk, &lwork, &info);
        if (info) goto out;
        for (k = 0, r = 0; k < p; k++)     /* the eigenpairs above bound */
            if (fabs(sv[k]) > bound) ord[r++] = k;
        if (r >= p - 1) { r = -1; goto out; }
        *u = malloc((size_t)m * (size_t)(r > 0 ? r : 1) * sizeof(double));
        *v = malloc((size_t)L * (size_t)(r > 0 ? r : 1) * sizeof(double));
        if (!*u || !*v) { r = -1; goto out; }
        for (k = 0; k < r; k++)
            for (i = 0; i < m; i++) {
                double s = 0;
                for (j = 0; j < p; j++)
                    s += q[(size_t)j * (size_t)m + (size_t)i] * b[(size_t)j + (size_t)ord[k] * (size_t)p];
                (*v)[(size_t)k * (size_t)L + (size_t)i] = s;
                (*u)[(size_t)k * (size_t)m + (size_t)i] = s * sv[ord[k]];
            }
        goto check;
    }
    /* A ~ Q Q^T A = Q C^T with C = A^T Q = Uc S Vt: A ~ (Q Vt^T) S Uc^T */
    dgemm_("T", "N", &L, &p, &m, &one, a, &lda, q, &m, &zero, c, &L);
    uc = om;
    dgesdd_("S", &L, &p, c, &L, sv, uc, &L, vt, &p, &wq, &lwork, iw, &info);
    lwork = (int)wq;
    if (!(wk = malloc((size_t)lwork * sizeof(double)))) goto out;
    dgesdd_("S", &L, &p, c, &L, sv, uc, &L, vt, &p, wk, &lwork, iw, &info);
    for (k = 0; k < p && sv[k] > bound; k++) {}
    if (info || k == p) goto out;
    *u = malloc((size_t)m * (size_t)(k > 0 ? k : 1) * sizeof(double));
    *v = malloc((size_t)L * (size_t)(k > 0 ? k : 1) * sizeof(double));
    if (!*u || !*v) goto out;
    for (r = 0; r < k; r++) {
        for (i = 0; i < m; i++) {
            double s = 0;
            for (j = 0; j < p; j++) s += q[(size_t)j * (size_t)m + (size_t)i] * vt[(size_t)r + (size_t)j * (size_t)p];
            (*u)[(size_t)r * (size_t)m + (size_t)i] = s;
        }
        for (i = 0; i < L; i++)
            (*v)[(size_t)r * (size_t)L + (size_t)i] = sv[r] * uc[(size_t)r * (size_t)L + (size_t)i];
    }
check:
    for (pass = 0; pass < 2 && r >= 0; pass++) {
        double *x = c, *y = c + L, x2 = 0;
        for (i = 0; i < L; i++) { x[i] = gtoe_rand(seed); x2 += x[i] * x[i]; }
        dgemv_("N", &m, &L, &one, a, &lda, x, &(int){1}, &zero, y, &(int){1});
        for (k = 0; k < r; k++) {
            double ck = 0;
            for (j = 0; j < L; j++) ck += (*v)[(size_t)k * (size_t)L + (size_t)j] * x[j];
            for (i = 0; i < m; i++) y[i] -= (*u)[(size_t)k * (size_t)m + (size_t)i] * ck;
        }
        for (e = 0, i = 0; i < m; i++) e = fmax(e, fabs(y[i]));
        if (!(e <= 2 * bound * sqrt(x2))) r = -1;
    }
out:
    if (r < 0) {
        free(*u);
        free(*v);
        *u = *v = NULL;
    }
    free(om);
    free(sv);
    free(vt);
    free(iw);
    free(wk);
    return r;
}

/* gtoe_lowrank with GTOE_P0 columns, then twice as many with a power
 * iteration, up to pmax: the rank, or -1. */
static int gtoe_lowrank_adapt(const double *a, int lda, int m, int L, int pmax, int sym,
                              double bound, uint64_t *seed, double **u, double **v)
{
    int p, r = -1;
    for (p = GTOE_P0; p <= pmax && r < 0; p *= 2)
        r = gtoe_lowrank(a, lda, m, L, p, p > GTOE_P0, sym, bound, seed, u, v);
    return r;
}

/* Segment sg's factors of R = G - T on its block; r = -2 if they fail
 * (no room, a rank of GTOE_P or more, the check): dgemv serves its
 * windows. */
static void gtoe_segment(gtoe_t *t, gtoe_seg *sg)
{
    const int L = t->len, s0 = sg->s0;
    uint64_t seed = (uint64_t)0x9e3779b97f4a7c15 ^ (uint64_t)(unsigned)s0;
    double *rm = malloc((size_t)L * (size_t)L * sizeof(double));
    int i, j;
    sg->r = -2;
    if (!rm) return;
    for (j = 0; j < L; j++)
        for (i = 0; i < L; i++)
            rm[(size_t)j * (size_t)L + (size_t)i] =
                t->sf->col[s0 + j][s0 + i] - t->g[i > j ? i - j : j - i];
    sg->r = gtoe_lowrank_adapt(rm, L, L, L, GTOE_P, 1, t->tol * t->gmax, &seed, &sg->u, &sg->v);
    if (sg->r < 0) sg->r = -2;
    free(rm);
}

/* Segment sg's factors of G on the rows outside it (its columns): smooth
 * there, of low rank even next to the segment.  Blocks of fewer rows than
 * GTOE_PF stay dense (r = 0, dgemv on them).  far = 1 made, -2 failed. */
static void gtoe_far(gtoe_t *t, gtoe_seg *sg)
{
    const int L = t->len, s0 = sg->s0, m1 = t->ns - s0 - L;
    uint64_t seed = (uint64_t)0x7f4a7c159e3779b9 ^ (uint64_t)(unsigned)s0;
    const double bound = t->tol * t->gmax, *g = t->sf->g;
    sg->far = -2;
    sg->rl = sg->rr = 0;
    if (s0 >= GTOE_PF &&
        (sg->rl = gtoe_lowrank_adapt(g + (size_t)s0 * (size_t)t->ns, t->ns, s0, L, GTOE_PF, 0,
                                     bound, &seed, &sg->ul, &sg->vl)) < 0)
        return;
    if (m1 >= GTOE_PF &&
        (sg->rr = gtoe_lowrank_adapt(g + (size_t)s0 * (size_t)t->ns + (size_t)(s0 + L), t->ns,
                                     m1, L, GTOE_PF, 0, bound, &seed, &sg->ur, &sg->vr)) < 0)
        return;
    sg->far = 1;
}

/* The circular convolution of a real x of n = 2^lg points with a real,
 * even kernel of spectrum sp (natural order), by an FFT of n/2 points
 * (rv: its bit reversal): a holds x packed as a[k] = x[2k] + i x[2k+1]
 * (k < n/2) on entry, the result packed so on return, unscaled (n
 * times). */
static void gtoe_conv_real(const gtoe_t *t, gtoe_cpx *a, int n, const double *sp, const int *rv)
{
    const int m = n / 2;
    int k;
    gtoe_dif(a, m, t->ws);             /* Z[k] at rv[k] from here on */
    {                                  /* k = 0 and m: X real there */
        const double e = a[0].re, o = a[0].im, y0 = sp[0] * (e + o), ym = sp[m] * (e - o);
        a[0].re = y0 + ym;
        a[0].im = y0 - ym;
    }
    for (k = 1; 2 * k <= m; k++) {
        const int j = m - k, pk = rv[k], pj = rv[j];
        const gtoe_cpx w = t->ws[m + k], zk = a[pk], zj = a[pj];
        /* E = (Z[k] + conj Z[j]) / 2, O = (Z[k] - conj Z[j]) / 2i; X[k] = E + W^k O,
         * X[j] = conj E + W^j conj O, W^j = -conj W^k */
        const double er = 0.5 * (zk.re + zj.re), ei = 0.5 * (zk.im - zj.im);
        const double or_ = 0.5 * (zk.im + zj.im), oi = -0.5 * (zk.re - zj.re);
        const double wor = w.re * or_ - w.im * oi, woi = w.re * oi + w.im * or_;
        /* W^j conj O = -conj(W^k) conj(O) = -conj(W^k O) */
        const double ykr = sp[k] * (er + wor), yki = sp[k] * (ei + woi);
        const double yjr = sp[j] * (er - wor), yji = sp[j] * (-ei + woi);
        /* Z'[k] = (Y[k] + conj Y[j]) + i (Y[k] - conj Y[j]) conj W^k */
        double pr = ykr + yjr, pi = yki - yji, qr = ykr - yjr, qi = yki + yji;
        double cr = qr * w.re + qi * w.im, ci = qi * w.re - qr * w.im;
        a[pk].re = pr - ci;
        a[pk].im = pi + cr;
        if (j != k) {                  /* Z'[j] = (Y[j] + conj Y[k]) + i (Y[j] - conj Y[k]) conj W^j */
            const double wjr = -w.re, wji = w.im;      /* W^j = -conj W^k */
            pr = yjr + ykr; pi = yji - yki; qr = yjr - ykr; qi = yji + yki;
            cr = qr * wjr + qi * wji; ci = qi * wjr - qr * wji;
            a[pj].re = pr - ci;
            a[pj].im = pi + cr;
        }
    }
    gtoe_dit_inv(a, m, t->ws);
}

/* The spectrum of the circulant c(k) = g(min(k, N-k)) of N = 2^lg points,
 * real since c is real and even.  0 or -1. */
static int gtoe_spectrum(gtoe_t *t, int lg)
{
    const int n = 1 << lg;
    int k;
    if (t->spec[lg]) return 0;
    t->spec[lg] = malloc((size_t)n * sizeof(double));
    t->specb[lg] = malloc((size_t)n * sizeof(double));
    if (!t->spec[lg] || !t->specb[lg] || !gtoe_rev(t, lg - 1)) {
        free(t->spec[lg]);
        t->spec[lg] = NULL;
        return -1;
    }
    for (k = 0; k < n; k++) {
        t->a[k].re = t->g[k < n - k ? k : n - k];
        t->a[k].im = 0;
    }
    gtoe_dif(t->a, n, t->ws);
    for (k = 0; k < n; k++) t->specb[lg][k] = t->a[k].re;
    for (k = 0; k < n; k++) {
        t->a[k].re = t->g[k < n - k ? k : n - k];
        t->a[k].im = 0;
    }
    gtoe_fft_s(t->a, n, t->tw, t->nbig / n, 0);
    for (k = 0; k < n; k++) t->spec[lg][k] = t->a[k].re;
    return 0;
}

/* The spectrum of the circulant of nbig points c(k) = g(k), c(nbig-k) =
 * g(k) for k <= dmax, 0 between: the all-rows products'.  0 or -1. */
static int gtoe_band(gtoe_t *t)
{
    const int n = t->nbig;
    int k;
    if (t->band) return 0;
    if (!gtoe_rev(t, lgb(n) - 1) || !(t->band = malloc((size_t)n * sizeof(double)))) return -1;
    for (k = 0; k < n; k++) {
        t->a[k].re = k <= t->dmax ? t->g[k] : n - k <= t->dmax ? t->g[n - k] : 0.0;
        t->a[k].im = 0;
    }
    gtoe_fft_s(t->a, n, t->tw, 1, 0);
    for (k = 0; k < n; k++) t->band[k] = t->a[k].re;
    return 0;
}

/* The usable segment centred nearest the window i0..i0+n-1, its factors
 * made; NULL if none. */
static gtoe_seg *gtoe_pick(gtoe_t *t, int i0, int n)
{
    gtoe_seg *sg = NULL;
    int k, best = -1;
    if (gtoe_generator(t)) return NULL;
    for (k = 0; k < t->nseg; k++) {
        int s0 = t->seg[k].s0, dist = abs(2 * i0 + n - 2 * s0 - t->len);
        if (s0 <= i0 && i0 + n <= s0 + t->len && t->seg[k].r != -2 && (best < 0 || dist < best)) {
            best = dist;
            sg = t->seg + k;
        }
    }
    if (sg && sg->r == -1) gtoe_segment(t, sg);
    return sg && sg->r >= 0 ? sg : NULL;
}

/* y += u (v(o:o+n, :)^T x) for factors u (m x r, leading dimension ldu)
 * and v (ld x r); c has r doubles. */
static void gtoe_lr(const double *u, int m, int ldu, const double *v, int ld, int r, int o, int n,
                    const double *x, double *c, double *y)
{
    const double one = 1.0, zero = 0.0;
    const int inc = 1;
    if (r <= 0) return;
    dgemv_("T", &n, &r, &one, v + o, &ld, x, &inc, &zero, c, &inc);
    dgemv_("N", &m, &r, &one, u, &ldu, c, &inc, &one, y, &inc);
}

int gtoe_mv_all(gtoe_t *t, int i0, int n, const double *x, double *y)
{
    gtoe_seg *sg;
    double cf[GTOE_PF];
    int j, o, s0, m1;
    const int ns = t ? t->ns : 0, len = t ? t->len : 0, nn = t ? t->nbig : 0;
    const double one = 1.0;
    if (n <= 0) {
        if (t) memset(y, 0, (size_t)t->ns * sizeof(double));
        return t ? 0 : 1;
    }
    if (!t || !(sg = gtoe_pick(t, i0, n))) goto back;
    if (sg->far == -1) gtoe_far(t, sg);
    if (sg->far != 1 || gtoe_band(t)) goto back;
    s0 = sg->s0;
    o = i0 - s0;
    m1 = ns - s0 - len;
    /* the segment's rows: T by the FFT, then R's factors */
    {
        double *ar = (double *)t->a;   /* x[j] at o + j, as nbig/2 complex pairs */
        memset(ar, 0, (size_t)nn * sizeof(double));
        memcpy(ar + o, x, (size_t)n * sizeof(double));
        gtoe_conv_real(t, t->a, nn, t->band, t->rev[lgb(nn) - 1]);
        for (j = 0; j < len; j++) y[s0 + j] = ar[j] / nn;
    }
    gtoe_lr(sg->u, len, len, sg->v, len, sg->r, o, n, x, cf, y + s0);
    /* the rows outside: G's factors, or G itself on a few rows */
    if (s0 >= GTOE_PF) {
        memset(y, 0, (size_t)s0 * sizeof(double));
        gtoe_lr(sg->ul, s0, s0, sg->vl, len, sg->rl, o, n, x, cf, y);
    } else if (s0 > 0)
        dgemv_("N", &s0, &n, &one, t->sf->col[i0], &ns, x, &(int){1}, &(double){0.0}, y,
               &(int){1});
    if (m1 >= GTOE_PF) {
        memset(y + s0 + len, 0, (size_t)m1 * sizeof(double));
        gtoe_lr(sg->ur, m1, m1, sg->vr, len, sg->rr, o, n, x, cf, y + s0 + len);
    } else if (m1 > 0)
        dgemv_("N", &m1, &n, &one, t->sf->col[i0] + s0 + len, &ns, x, &(int){1},
               &(double){0.0}, y + s0 + len, &(int){1});
    t->nall++;
    return 0;
back:
    if (t) t->nback++;
    return 1;
}

int gtoe_covers(gtoe_t *t, int i0, int n)
{
    int lg;
    if (!t || n <= 0) return 0;
    for (lg = 1; (1 << lg) < 2 * n - 1; lg++) {}
    return (1 << lg) <= t->nmax && gtoe_pick(t, i0, n) && !gtoe_spectrum(t, lg);
}

int gtoe_mv(gtoe_t *t, int i0, int n, const double *x, double *y, const double *x2, double *y2)
{
    gtoe_seg *sg;
    double cf[GTOE_P], cf2[GTOE_P];
    const int nv = x2 ? 2 : 1;
    int j, lg, nn, o;
    if (n <= 0) return 0;
    for (lg = 1; (1 << lg) < 2 * n - 1; lg++) {}
    nn = 1 << lg;
    if (!t || nn > t->nmax || !(sg = gtoe_pick(t, i0, n)) || gtoe_spectrum(t, lg)) goto back;
    o = i0 - sg->s0;
    if (sg->r > 0) {                       /* V^T x first: y may be x */
        const double one = 1.0, zero = 0.0;
        const int inc = 1;
        dgemv_("T", &n, &sg->r, &one, sg->v + o, &t->len, x, &inc, &zero, cf, &inc);
        if (x2) dgemv_("T", &n, &sg->r, &one, sg->v + o, &t->len, x2, &inc, &zero, cf2, &inc);
    }
    if (x2) {                          /* x + i x2: both by one complex FFT */
        for (j = 0; j < n; j++) {
            t->a[j].re = x[j];
            t->a[j].im = x2[j];
        }
        for (j = n; j < nn; j++) t->a[j].re = t->a[j].im = 0;
        gtoe_dif(t->a, nn, t->ws);
        for (j = 0; j < nn; j++) {
            t->a[j].re *= t->specb[lg][j];
            t->a[j].im *= t->specb[lg][j];
        }
        gtoe_dit_inv(t->a, nn, t->ws);
        for (j = 0; j < n; j++) {
            y[j] = t->a[j].re / nn;
            y2[j] = t->a[j].im / nn;
        }
    } else {                           /* x alone: by an FFT of half the points */
        double *ar = (double *)t->a;
        memcpy(ar, x, (size_t)n * sizeof(double));
        memset(ar + n, 0, (size_t)(nn - n) * sizeof(double));
        gtoe_conv_real(t, t->a, nn, t->spec[lg], t->rev[lg - 1]);
        for (j = 0; j < n; j++) y[j] = ar[j] / nn;
    }
    if (sg->r > 0) {
        const double one = 1.0;
        const int inc = 1;
        dgemv_("N", &n, &sg->r, &one, sg->u + o, &t->len, cf, &inc, &one, y, &inc);
        if (x2) dgemv_("N", &n, &sg->r, &one, sg->u + o, &t->len, cf2, &inc, &one, y2, &inc);
    }
    t->nfft += nv;
    return 0;
back:
    if (t) t->nback += nv;
    return 1;
}
