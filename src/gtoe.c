/* gtoe.c -- products with G's columns of a window as Toeplitz plus low rank,
 * by FFT (see gtoe.h). */
#include "gtoe_impl.h"
#include "lapack.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>


/* FFT of n points with the twiddles of an FFT stride times as long. */
static void gtoe_fft_stride(gtoe_cpx *a, int n, const gtoe_cpx *w, int stride, int inv)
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
        const int half = len / 2, step = stride * (n / len);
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
    gtoe_fft_stride(a, n, w, 1, inv);
}

/* The products' FFTs: a forward transform by decimation in frequency
 * (natural order in, bit-reversed out) and the inverse by decimation in
 * time (bit-reversed in, natural out, unscaled), so that neither permutes,
 * with each stage's twiddles contiguous (twiddle_stage). */
static void gtoe_fft_dif(gtoe_cpx *a, int n, const gtoe_cpx *twiddle_stage)
{
    int h, i, j;
    for (h = n / 2; h >= 1; h >>= 1) {
        const gtoe_cpx *w = twiddle_stage + h;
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

static void gtoe_ifft_dit(gtoe_cpx *a, int n, const gtoe_cpx *twiddle_stage)
{
    int h, i, j;
    for (h = 1; h < n; h <<= 1) {
        const gtoe_cpx *w = twiddle_stage + h;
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
int gtoe_log2(int n)
{
    int k = 0;
    while ((1 << k) < n) k++;
    return k;
}

/* The bit reversal of lg bits, made once.  NULL if out of memory. */
static const int *gtoe_bitrev(gtoe_t *t, int lg)
{
    const int n = 1 << lg;
    int i, j, b;
    if (t->bitrev[lg]) return t->bitrev[lg];
    if (!(t->bitrev[lg] = malloc((size_t)n * sizeof(int)))) return NULL;
    for (i = 0; i < n; i++) {
        for (j = 0, b = 0; b < lg; b++) j |= ((i >> b) & 1) << (lg - 1 - b);
        t->bitrev[lg][i] = j;
    }
    return t->bitrev[lg];
}

gtoe_t *gtoe_layout(int ns, double tol)
{
    gtoe_t *t;
    int d, k;
    if (!(t = calloc(1, sizeof *t))) return NULL;
    t->ns = ns;
    t->mid = ns / 2;
    t->dmax = t->ns - 1 - t->mid < t->mid ? t->ns - 1 - t->mid : t->mid;
    t->seg_len = t->dmax + 1;
    t->seg_stride = t->seg_len / 4 > 0 ? t->seg_len / 4 : 1;
    t->nseg = (t->ns - t->seg_len + t->seg_stride - 1) / t->seg_stride + 1;
    t->tol = tol;
    for (t->nfft_window_max = 2; t->nfft_window_max <= t->dmax; t->nfft_window_max *= 2) {}
    t->nfft_all = 2 * t->nfft_window_max;
    t->seg = calloc((size_t)t->nseg, sizeof *t->seg);
    t->gen = malloc((size_t)(t->dmax + 1) * sizeof(double));
    t->twiddle = malloc((size_t)(t->nfft_all / 2) * sizeof(gtoe_cpx));
    t->twiddle_stage = malloc((size_t)t->nfft_all * sizeof(gtoe_cpx));
    t->fft_buf = malloc((size_t)t->nfft_all * sizeof(gtoe_cpx));
    if (!t->seg || !t->gen || !t->twiddle || !t->twiddle_stage || !t->fft_buf)
        return gtoe_free(t);
    for (k = 0; k < t->nseg; k++) {
        t->seg[k].s0 = k < t->nseg - 1 ? k * t->seg_stride : t->ns - t->seg_len;
        t->seg[k].state = GTOE_NOT_MADE;
        t->seg[k].outside_state = GTOE_NOT_MADE;
    }
    for (d = 0; d < t->nfft_all / 2; d++) {
        t->twiddle[d].re = cos(-2 * M_PI * d / t->nfft_all);
        t->twiddle[d].im = sin(-2 * M_PI * d / t->nfft_all);
    }
    for (k = 1; k < t->nfft_all; k *= 2)
        for (d = 0; d < k; d++) {
            t->twiddle_stage[k + d].re = cos(-M_PI * d / k);
            t->twiddle_stage[k + d].im = sin(-M_PI * d / k);
        }
    t->gen[0] = -1;    /* not read from G yet */
    return t;
}

gtoe_t *gtoe_alloc(int ns, const double *g, const char *done, double tol)
{
    gtoe_t *t;
    if (!g || !done || !(tol > 0) || ns < 64) return NULL;
    if ((t = gtoe_layout(ns, tol))) {
        t->g = g;
        t->done = done;
    }
    return t;
}

/* Free f's factors (f itself is the caller's). */
void gtoe_factors_free(gtoe_factors *f)
{
    free(f->u);
    free(f->v);
    f->u = f->v = NULL;
}

gtoe_t *gtoe_free(gtoe_t *t)
{
    int k;
    if (!t) return NULL;
    for (k = 0; t->seg && k < t->nseg; k++) {
        gtoe_factors_free(&t->seg[k].remainder);
        gtoe_factors_free(&t->seg[k].before);
        gtoe_factors_free(&t->seg[k].after);
    }
    free(t->spectrum_band);
    for (k = 0; k <= GTOE_MAX_LOG2; k++) {
        free(t->spectrum[k]);
        free(t->spectrum_bitrev[k]);
        free(t->bitrev[k]);
    }
    free(t->twiddle_stage);
    free(t->col_y);
    free(t->col_x);
    free(t->col_z);
    free(t->seg);
    free(t->gen);
    free(t->twiddle);
    free(t->fft_buf);
    free(t);
    return NULL;
}

void gtoe_stats(const gtoe_t *t, long *nwindow, long *nall, long *nback)
{
    *nwindow = t ? t->nmv_window : 0;
    *nall = t ? t->nmv_all : 0;
    *nback = t ? t->nmv_back : 0;
}


/* The circular convolution of a real x of n = 2^lg points with a real,
 * even kernel of spectrum sp (natural order), by an FFT of n/2 points
 * (rv: its bit reversal): a holds x packed as a[k] = x[2k] + i x[2k+1]
 * (k < n/2) on entry, the result packed so on return, unscaled (n
 * times). */
void gtoe_conv_real(const gtoe_t *t, gtoe_cpx *a, int n, const double *sp, const int *rv)
{
    const int m = n / 2;
    int k;
    gtoe_fft_dif(a, m, t->twiddle_stage); /* Z[k] at rv[k] from here on */
    {                                  /* k = 0 and m: X real there */
        const double e = a[0].re, o = a[0].im, y0 = sp[0] * (e + o), ym = sp[m] * (e - o);
        a[0].re = y0 + ym;
        a[0].im = y0 - ym;
    }
    for (k = 1; 2 * k <= m; k++) {
        const int j = m - k, pk = rv[k], pj = rv[j];
        const gtoe_cpx w = t->twiddle_stage[m + k], zk = a[pk], zj = a[pj];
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
    gtoe_ifft_dit(a, m, t->twiddle_stage);
}

/* The spectrum of the circulant c(k) = gen(min(k, N-k)) of N = 2^lg
 * points, real since c is real and even.  0 or -1. */
static int gtoe_spectrum(gtoe_t *t, int lg)
{
    const int n = 1 << lg;
    gtoe_cpx *a = t->fft_buf;
    int k;
    if (t->spectrum[lg]) return 0;
    t->spectrum[lg] = malloc((size_t)n * sizeof(double));
    t->spectrum_bitrev[lg] = malloc((size_t)n * sizeof(double));
    if (!t->spectrum[lg] || !t->spectrum_bitrev[lg] || !gtoe_bitrev(t, lg - 1)) {
        free(t->spectrum[lg]);
        t->spectrum[lg] = NULL;
        return -1;
    }
    for (k = 0; k < n; k++) {
        a[k].re = t->gen[k < n - k ? k : n - k];
        a[k].im = 0;
    }
    gtoe_fft_dif(a, n, t->twiddle_stage);
    for (k = 0; k < n; k++) t->spectrum_bitrev[lg][k] = a[k].re;
    for (k = 0; k < n; k++) {
        a[k].re = t->gen[k < n - k ? k : n - k];
        a[k].im = 0;
    }
    gtoe_fft_stride(a, n, t->twiddle, t->nfft_all / n, 0);
    for (k = 0; k < n; k++) t->spectrum[lg][k] = a[k].re;
    return 0;
}

/* The spectrum of the circulant of nfft_all points c(k) = gen(k),
 * c(nfft_all-k) = gen(k) for k <= dmax, 0 between: the all-rows
 * products'.  0 or -1. */
int gtoe_spectrum_band(gtoe_t *t)
{
    const int n = t->nfft_all;
    gtoe_cpx *a = t->fft_buf;
    int k;
    if (t->spectrum_band) return 0;
    if (!gtoe_bitrev(t, gtoe_log2(n) - 1) ||
        !(t->spectrum_band = malloc((size_t)n * sizeof(double))))
        return -1;
    for (k = 0; k < n; k++) {
        a[k].re = k <= t->dmax ? t->gen[k] : n - k <= t->dmax ? t->gen[n - k] : 0.0;
        a[k].im = 0;
    }
    gtoe_fft_stride(a, n, t->twiddle, 1, 0);
    for (k = 0; k < n; k++) t->spectrum_band[k] = a[k].re;
    return 0;
}

/* The usable segment centred nearest the window i0..i0+n-1, its factors
 * made; NULL if none. */
gtoe_seg *gtoe_pick(gtoe_t *t, int i0, int n)
{
    gtoe_seg *sg = NULL;
    int k, best = -1;
    if (gtoe_generator(t)) return NULL;
    for (k = 0; k < t->nseg; k++) {
        int s0 = t->seg[k].s0, dist = abs(2 * i0 + n - 2 * s0 - t->seg_len);
        if (s0 <= i0 && i0 + n <= s0 + t->seg_len && t->seg[k].state != GTOE_FAILED &&
            (best < 0 || dist < best)) {
            best = dist;
            sg = t->seg + k;
        }
    }
    if (sg && sg->state == GTOE_NOT_MADE) gtoe_make_remainder(t, sg);
    return sg && sg->state == GTOE_MADE ? sg : NULL;
}

/* y += u (v(off:off+n, :)^T x) for the factors f; c has f->rank doubles. */
void gtoe_factors_mv(const gtoe_factors *f, int off, int n, const double *x, double *c,
                            double *y)
{
    const double one = 1.0, zero = 0.0;
    const int inc = 1;
    if (f->rank <= 0) return;
    dgemv_("T", &n, &f->rank, &one, f->v + off, &f->ncol, x, &inc, &zero, c, &inc);
    dgemv_("N", &f->nrow, &f->rank, &one, f->u, &f->nrow, c, &inc, &one, y, &inc);
}

/* y = G(rows, i0:i0+n) x by dgemv on G's own columns, for the rows
 * first..first+nrows-1. */
static void gtoe_dense_rows(const gtoe_t *t, int first, int nrows, int i0, int n,
                            const double *x, double *y)
{
    const double one = 1.0, zero = 0.0;
    const int inc = 1;
    dgemv_("N", &nrows, &n, &one, t->g + (size_t)i0 * (size_t)t->ns + (size_t)first, &t->ns, x,
           &inc, &zero, y, &inc);
}

void gtoe_toeplitz_seg(gtoe_t *t, int off, int n, const double *x, double *y)
{
    const int nn = t->nfft_all;
    double *ar = (double *)t->fft_buf;     /* x[j] at off + j, as nfft_all/2 complex pairs */
    int j;
    memset(ar, 0, (size_t)nn * sizeof(double));
    memcpy(ar + off, x, (size_t)n * sizeof(double));
    gtoe_conv_real(t, t->fft_buf, nn, t->spectrum_band, t->bitrev[gtoe_log2(nn) - 1]);
    for (j = 0; j < t->seg_len; j++) y[j] = ar[j] / nn;
}

void gtoe_seg_mv_all(gtoe_t *t, const gtoe_seg *sg, int i0, int n, const double *x, double *y)
{
    double cf[GTOE_RANK_MAX];
    const int ns = t->ns, len = t->seg_len, s0 = sg->s0, off = i0 - s0;
    const int nafter = ns - s0 - len;
    /* the segment's rows: T by the FFT, then R's factors */
    gtoe_toeplitz_seg(t, off, n, x, y + s0);
    gtoe_factors_mv(&sg->remainder, off, n, x, cf, y + s0);
    /* the rows outside: G's factors, or G itself on a few rows */
    if (sg->before.u) {
        memset(y, 0, (size_t)s0 * sizeof(double));
        gtoe_factors_mv(&sg->before, off, n, x, cf, y);
    } else if (s0 > 0)
        gtoe_dense_rows(t, 0, s0, i0, n, x, y);
    if (sg->after.u) {
        memset(y + s0 + len, 0, (size_t)nafter * sizeof(double));
        gtoe_factors_mv(&sg->after, off, n, x, cf, y + s0 + len);
    } else if (nafter > 0)
        gtoe_dense_rows(t, s0 + len, nafter, i0, n, x, y + s0 + len);
}

/* The segment that reaches farthest right among those that hold column c
 * (a built t: every segment made). */
static const gtoe_seg *gtoe_reach(const gtoe_t *t, int c)
{
    const gtoe_seg *best = NULL;
    int k;
    for (k = 0; k < t->nseg; k++)
        if (t->seg[k].s0 <= c && c < t->seg[k].s0 + t->seg_len &&
            (!best || t->seg[k].s0 > best->s0))
            best = t->seg + k;
    return best;
}

/* y = G(:, c0:c0+n) x on all ns rows for a built t, any columns: by
 * pieces, each within the segment that reaches farthest (gtoe_reach);
 * t->col_y holds each piece (y must be another array). */
static void gtoe_cols_mv(gtoe_t *t, int c0, int n, const double *x, double *y)
{
    int c = c0, i;
    memset(y, 0, (size_t)t->ns * sizeof(double));
    while (c < c0 + n) {
        const gtoe_seg *sg = gtoe_reach(t, c);
        const int end = sg->s0 + t->seg_len < c0 + n ? sg->s0 + t->seg_len : c0 + n;
        gtoe_seg_mv_all(t, sg, c, end - c, x + (c - c0), t->col_y);
        for (i = 0; i < t->ns; i++) y[i] += t->col_y[i];
        c = end;
    }
}

int gtoe_mv_all(gtoe_t *t, int i0, int n, const double *x, double *y)
{
    gtoe_seg *sg;
    if (n <= 0) {
        if (t) memset(y, 0, (size_t)t->ns * sizeof(double));
        return t ? 0 : 1;
    }
    if (t && t->built) {              /* every segment made: by pieces if none covers */
        if (!(sg = gtoe_pick(t, i0, n))) gtoe_cols_mv(t, i0, n, x, y);
        else gtoe_seg_mv_all(t, sg, i0, n, x, y);
        t->nmv_all++;
        return 0;
    }
    if (!t || !(sg = gtoe_pick(t, i0, n))) goto back;
    if (sg->outside_state == GTOE_NOT_MADE) gtoe_make_outside(t, sg);
    if (sg->outside_state != GTOE_MADE || gtoe_spectrum_band(t)) goto back;
    gtoe_seg_mv_all(t, sg, i0, n, x, y);
    t->nmv_all++;
    return 0;
back:
    if (t) t->nmv_back++;
    return 1;
}

int gtoe_cols(gtoe_t *t, int c0, int n, const double *x, double *y)
{
    if (!t || !t->built) return 1;
    if (n <= 0) memset(y, 0, (size_t)t->ns * sizeof(double));
    else gtoe_cols_mv(t, c0, n, x, y);
    t->nmv_all++;
    return 0;
}

/* y = G(i0:i0+n, i0:i0+n) x for a built t where the window's FFT does
 * not serve: the band FFT of a segment that covers it, else by pieces on
 * all rows. */
static void gtoe_mv_built(gtoe_t *t, int i0, int n, const double *x, double *y)
{
    gtoe_seg *sg = gtoe_pick(t, i0, n);
    double cf[GTOE_RANK_MAX];
    if (sg) {
        const int off = i0 - sg->s0;
        gtoe_toeplitz_seg(t, off, n, x, t->col_y);
        gtoe_factors_mv(&sg->remainder, off, n, x, cf, t->col_y);
        memcpy(y, t->col_y + off, (size_t)n * sizeof(double));
        return;
    }
    memcpy(t->col_x, x, (size_t)n * sizeof(double));   /* y may be x */
    gtoe_cols_mv(t, i0, n, t->col_x, t->col_z);
    memcpy(y, t->col_z + i0, (size_t)n * sizeof(double));
}

/* a = G(r0:r0+nr, c0:c0+nc) (leading dimension lda) from segment sg,
 * which holds the columns: T + R on its rows, its outside factors (a
 * block kept dense is factors too) beyond, one dgemm a part. */
static void gtoe_seg_entries(const gtoe_t *t, const gtoe_seg *sg, int r0, int nr, int c0, int nc,
                             double *a, int lda)
{
    const int s0 = sg->s0, len = t->seg_len;
    const gtoe_factors *f[3] = { &sg->before, &sg->remainder, &sg->after };
    const int first[3] = { 0, s0, s0 + len }, last[3] = { s0, s0 + len, t->ns };
    const double one = 1.0, zero = 0.0;
    int part, i, j;
    for (part = 0; part < 3; part++) {
        const int lo = r0 > first[part] ? r0 : first[part];
        const int hi = r0 + nr < last[part] ? r0 + nr : last[part], m = hi - lo;
        const gtoe_factors *fp = f[part];
        double *ap = a + (lo - r0);
        if (m <= 0) continue;
        if (fp->rank > 0)
            dgemm_("N", "T", &m, &nc, &fp->rank, &one, fp->u + (lo - first[part]), &fp->nrow,
                   fp->v + (c0 - s0), &fp->ncol, &zero, ap, &lda);
        else
            for (j = 0; j < nc; j++) memset(ap + (size_t)j * (size_t)lda, 0, (size_t)m * sizeof(double));
        if (part == 1)
            for (j = 0; j < nc; j++)
                for (i = lo; i < hi; i++) ap[(size_t)j * (size_t)lda + (size_t)(i - lo)] += t->gen[abs(i - (c0 + j))];
    }
}

int gtoe_entries(gtoe_t *t, int r0, int nr, int c0, int nc, double *a, int lda)
{
    const gtoe_seg *sg;
    int c = c0;
    if (!t || !t->built) return 1;
    if ((sg = gtoe_pick(t, c0, nc))) {
        gtoe_seg_entries(t, sg, r0, nr, c0, nc, a, lda);
        return 0;
    }
    while (c < c0 + nc) {           /* by pieces, as gtoe_cols_mv */
        const gtoe_seg *sj = gtoe_reach(t, c);
        const int end = sj->s0 + t->seg_len < c0 + nc ? sj->s0 + t->seg_len : c0 + nc;
        gtoe_seg_entries(t, sj, r0, nr, c, end - c, a + (size_t)(c - c0) * (size_t)lda, lda);
        c = end;
    }
    return 0;
}

int gtoe_covers(gtoe_t *t, int i0, int n)
{
    int lg;
    if (!t || n <= 0) return 0;
    for (lg = 1; (1 << lg) < 2 * n - 1; lg++) {}
    return (1 << lg) <= t->nfft_window_max && gtoe_pick(t, i0, n) && !gtoe_spectrum(t, lg);
}

/* y = T x and y2 = T x2 on a window of n points by one complex FFT of
 * nn = 2^lg points (x + i x2). */
static void gtoe_toeplitz_mv2(gtoe_t *t, int lg, int n, const double *x, double *y,
                              const double *x2, double *y2)
{
    const int nn = 1 << lg;
    gtoe_cpx *a = t->fft_buf;
    int j;
    for (j = 0; j < n; j++) {
        a[j].re = x[j];
        a[j].im = x2[j];
    }
    for (j = n; j < nn; j++) a[j].re = a[j].im = 0;
    gtoe_fft_dif(a, nn, t->twiddle_stage);
    for (j = 0; j < nn; j++) {
        a[j].re *= t->spectrum_bitrev[lg][j];
        a[j].im *= t->spectrum_bitrev[lg][j];
    }
    gtoe_ifft_dit(a, nn, t->twiddle_stage);
    for (j = 0; j < n; j++) {
        y[j] = a[j].re / nn;
        y2[j] = a[j].im / nn;
    }
}

/* y = T x on a window of n points by an FFT of half of nn = 2^lg points. */
static void gtoe_toeplitz_mv(gtoe_t *t, int lg, int n, const double *x, double *y)
{
    const int nn = 1 << lg;
    double *ar = (double *)t->fft_buf;
    int j;
    memcpy(ar, x, (size_t)n * sizeof(double));
    memset(ar + n, 0, (size_t)(nn - n) * sizeof(double));
    gtoe_conv_real(t, t->fft_buf, nn, t->spectrum[lg], t->bitrev[lg - 1]);
    for (j = 0; j < n; j++) y[j] = ar[j] / nn;
}

int gtoe_mv(gtoe_t *t, int i0, int n, const double *x, double *y, const double *x2, double *y2)
{
    gtoe_seg *sg;
    double cf[GTOE_RANK_MAX], cf2[GTOE_RANK_MAX];
    const int nv = x2 ? 2 : 1;
    const double one = 1.0, zero = 0.0;
    const int inc = 1;
    const gtoe_factors *rf;
    int lg, off;
    if (n <= 0) return 0;
    for (lg = 1; (1 << lg) < 2 * n - 1; lg++) {}
    if (t && t->built && ((1 << lg) > t->nfft_window_max || !gtoe_pick(t, i0, n))) {
        gtoe_mv_built(t, i0, n, x, y);
        if (x2) gtoe_mv_built(t, i0, n, x2, y2);
        t->nmv_window += nv;
        return 0;
    }
    if (!t || (1 << lg) > t->nfft_window_max || !(sg = gtoe_pick(t, i0, n)) ||
        gtoe_spectrum(t, lg))
        goto back;
    off = i0 - sg->s0;
    rf = &sg->remainder;
    if (rf->rank > 0) {                    /* V^T x first: y may be x */
        dgemv_("T", &n, &rf->rank, &one, rf->v + off, &rf->ncol, x, &inc, &zero, cf, &inc);
        if (x2) dgemv_("T", &n, &rf->rank, &one, rf->v + off, &rf->ncol, x2, &inc, &zero, cf2, &inc);
    }
    if (x2)                            /* x + i x2: both by one complex FFT */
        gtoe_toeplitz_mv2(t, lg, n, x, y, x2, y2);
    else                               /* x alone: by an FFT of half the points */
        gtoe_toeplitz_mv(t, lg, n, x, y);
    if (rf->rank > 0) {
        dgemv_("N", &n, &rf->rank, &one, rf->u + off, &rf->nrow, cf, &inc, &one, y, &inc);
        if (x2) dgemv_("N", &n, &rf->rank, &one, rf->u + off, &rf->nrow, cf2, &inc, &one, y2, &inc);
    }
    t->nmv_window += nv;
    return 0;
back:
    if (t) t->nmv_back += nv;
    return 1;
}
