/* band.c -- band matrices on top of LAPACK (see band.h for the storage). */
#include "band.h"
#include "big.h"
#include "lapack.h"

#include <stdlib.h>
#include <string.h>

band_t *band_alloc(int n, int kd, int general)
{
    band_t *b;
    if (n <= 0 || kd < 0 || kd >= n + 1) return NULL;
    b = calloc(1, sizeof *b);
    if (!b) return NULL;
    b->n = n;
    b->kd = kd;
    b->general = general != 0;
    b->ldab = general ? 3 * kd + 1 : kd + 1;
    b->ab = big_calloc((size_t)b->ldab * (size_t)n, sizeof(double));
    if (general) b->ipiv = calloc((size_t)n, sizeof(int));
    if (!b->ab || (general && !b->ipiv)) return band_free(b);
    return b;
}

band_t *band_free(band_t *b)
{
    if (!b) return NULL;
    big_free(b->ab);
    free(b->ipiv);
    free(b);
    return NULL;
}

void band_zero(band_t *b)
{
    memset(b->ab, 0, (size_t)b->ldab * (size_t)b->n * sizeof(double));
    b->factored = 0;
}

/* Position of A(i,j) in ab, or -1 outside the stored band. */
static long band_pos(const band_t *b, int i, int j)
{
    int kd = b->kd;
    if (i < 0 || j < 0 || i >= b->n || j >= b->n) return -1;
    if (!b->general) {
        if (i > j) { int t = i; i = j; j = t; }
        if (j - i > kd) return -1;
        return (long)(kd + i - j) + (long)j * b->ldab;
    }
    if (i - j > kd || j - i > kd) return -1;
    return (long)(2 * kd + i - j) + (long)j * b->ldab;
}

void band_add(band_t *b, int i, int j, double v)
{
    long p = band_pos(b, i, j);
    if (p >= 0) b->ab[p] += v;
}

double band_get(const band_t *b, int i, int j)
{
    long p = band_pos(b, i, j);
    return p >= 0 ? b->ab[p] : 0.0;
}

int band_sym_to_gen(band_t *dst, const band_t *src, double alpha,
                    const double *d)
{
    int n = src->n, kd = src->kd, i, j;
    if (!dst->general || src->general || dst->n != n || dst->kd != kd) return -1;
    band_zero(dst);
    for (j = 0; j < n; j++) {
        int i0 = j - kd < 0 ? 0 : j - kd;
        for (i = i0; i <= j; i++) {
            double v = alpha * src->ab[(kd + i - j) + (long)j * src->ldab];
            dst->ab[(2 * kd + i - j) + (long)j * dst->ldab] = v;
            dst->ab[(2 * kd + j - i) + (long)i * dst->ldab] = v;
        }
        if (d) dst->ab[2 * kd + (long)j * dst->ldab] += d[j];
    }
    return 0;
}

int band_factor(band_t *b)
{
    int info = 0;
    if (!b->general) {
        char uplo = 'U';
        dpbtrf_(&uplo, &b->n, &b->kd, b->ab, &b->ldab, &info);
    } else {
        dgbtrf_(&b->n, &b->n, &b->kd, &b->kd, b->ab, &b->ldab, b->ipiv, &info);
    }
    b->factored = info == 0;
    return info;
}

void band_ublock(const band_t *b, int r0, int m, int c0, int k, double *d)
{
    int j;
    for (j = 0; j < k; j++) {
        /* column gj holds rows gj-kd..gj contiguously: the block's part of
         * them is rows lo..hi */
        int gj = c0 + j, lo = gj - b->kd > r0 ? gj - b->kd : r0;
        int hi = gj < r0 + m - 1 ? gj : r0 + m - 1;
        double *dj = d + (size_t)j * (size_t)m;
        memset(dj, 0, (size_t)m * sizeof(double));
        if (lo <= hi)
            memcpy(dj + (lo - r0), b->ab + (size_t)(b->kd + lo - gj) + (size_t)gj * (size_t)b->ldab,
                   (size_t)(hi - lo + 1) * sizeof(double));
    }
}

/* x(r0:r0+m, 0:nrhs) -= t (m x nrhs), x of leading dimension ld. */
static void band_rows_sub(double *x, int ld, int r0, int m, int nrhs, const double *t)
{
    int c, i;
    for (c = 0; c < nrhs; c++) {
        double *xc = x + r0 + (size_t)c * (size_t)ld;
        const double *tc = t + (size_t)c * (size_t)m;
        for (i = 0; i < m; i++) xc[i] -= tc[i];
    }
}

/* x = A\x, A = U^T U (dpbtrf 'U'), by blocks of nb = kd rows: block R
 * couples only to the blocks before and after it.
 *   forward  U^T y = x:  y_R = U_RR^-T (x_R - U_PR^T y_P)
 *   backward U x = y:    x_R = U_RR^-1 (y_R - U_RN x_N)
 * One pass over the factor for all right-hand sides.  U(i,j) sits at
 * ab[kd + i + j*kd], so with ld = kd every block is a strided view of the
 * band storage, read in place: U_RR its upper triangle, U_PR and U_RN
 * lower trapezoids (j - i <= kd), applied by dtrmm on a copy t of the
 * nb x nrhs slice of x they multiply, and by dgemm where m < nb. */
static int band_solve_blocked(const band_t *b, double *x, int nrhs)
{
    const int n = b->n, kd = b->kd, nb = b->kd, ld = b->n;
    const double one = 1.0, mone = -1.0, *ab = b->ab;
    double *t = malloc((size_t)nb * (size_t)nrhs * sizeof(double));
    int r0;
    if (!t) return -2;
    for (r0 = 0; r0 < n; r0 += nb) {                 /* forward */
        int m = n - r0 < nb ? n - r0 : nb, p0 = r0 - nb;
        if (p0 >= 0) {
            const double *v = ab + kd + p0 + (size_t)r0 * (size_t)kd; /* U_PR, nb x m */
            dlacpy_("A", &m, &nrhs, x + p0, &ld, t, &m);
            dtrmm_("L", "L", "T", "N", &m, &nrhs, &one, v, &kd, t, &m);
            if (nb > m) {
                int q = nb - m;
                dgemm_("T", "N", &m, &nrhs, &q, &mone, v + m, &kd, x + p0 + m, &ld,
                       &one, x + r0, &ld);
            }
            band_rows_sub(x, ld, r0, m, nrhs, t);
        }
        dtrsm_("L", "U", "T", "N", &m, &nrhs, &one, ab + kd + r0 + (size_t)r0 * (size_t)kd,
               &kd, x + r0, &ld);
    }
    for (r0 = ((n - 1) / nb) * nb; r0 >= 0; r0 -= nb) { /* backward */
        int m = n - r0 < nb ? n - r0 : nb, n0 = r0 + nb;
        if (n0 < n) {
            int k = n - n0 < nb ? n - n0 : nb;
            const double *w = ab + kd + r0 + (size_t)n0 * (size_t)kd; /* U_RN, m x k */
            dlacpy_("A", &k, &nrhs, x + n0, &ld, t, &k);
            dtrmm_("L", "L", "N", "N", &k, &nrhs, &one, w, &kd, t, &k);
            band_rows_sub(x, ld, r0, k, nrhs, t);
            if (m > k) {
                int q = m - k;
                dgemm_("N", "N", &q, &nrhs, &k, &mone, w + k, &kd, x + n0, &ld,
                       &one, x + r0 + k, &ld);
            }
        }
        dtrsm_("L", "U", "N", "N", &m, &nrhs, &one, ab + kd + r0 + (size_t)r0 * (size_t)kd,
               &kd, x + r0, &ld);
    }
    free(t);
    return 0;
}

/* Prefetch n doubles from p: the next block's factor and right-hand
 * sides, while the BLAS works on this one (the stream it reads is known,
 * and each block is too short for the hardware to learn it). */
static void band_prefetch(const double *p, size_t n)
{
#ifdef __GNUC__
    size_t k;
    for (k = 0; k < n; k += 8) __builtin_prefetch(p + k, 0, 3);
#else
    (void)p;
    (void)n;
#endif
}

/* The blocked solve of band_solve_blocked on x^T: xt is nrhs x n
 * (leading dimension nrhs), so each block of rows is one contiguous
 * stretch, read as one stream.  By the same blocks, on the right:
 *   forward  Y_R^T = (X_R^T - Y_P^T U_PR) U_RR^-1
 *   backward X_R^T = (Y_R^T - X_N^T U_RN^T) U_RR^-T */
static int band_solve_rows(const band_t *b, double *xt, int nrhs)
{
    const int n = b->n, kd = b->kd, nb = b->kd, w = nrhs;
    const size_t wb = (size_t)nb * (size_t)w, lda = (size_t)kd + 1;
    const double one = 1.0, mone = -1.0, *ab = b->ab;
    double *t = malloc(wb * sizeof(double));
    size_t i;
    int r0;
    if (!t) return -2;
    for (r0 = 0; r0 < n; r0 += nb) {                 /* forward */
        int m = n - r0 < nb ? n - r0 : nb, p0 = r0 - nb, a = r0 + 2 * nb;
        double *xr = xt + (size_t)r0 * (size_t)w;
        if (a < n) {
            int ma = n - a < nb ? n - a : nb;
            band_prefetch(ab + (size_t)a * lda, (size_t)ma * lda);
            band_prefetch(xt + (size_t)a * (size_t)w, (size_t)ma * (size_t)w);
        }
        if (p0 >= 0) {
            const double *v = ab + kd + p0 + (size_t)r0 * (size_t)kd; /* U_PR, nb x m */
            const double *xp = xt + (size_t)p0 * (size_t)w;
            memcpy(t, xp, wb * sizeof(double));
            dtrmm_("R", "L", "N", "N", &w, &m, &one, v, &kd, t, &w);
            if (nb > m) {
                int q = nb - m;
                dgemm_("N", "N", &w, &m, &q, &mone, xp + (size_t)m * (size_t)w, &w, v + m, &kd,
                       &one, xr, &w);
            }
            for (i = 0; i < (size_t)m * (size_t)w; i++) xr[i] -= t[i];
        }
        dtrsm_("R", "U", "N", "N", &w, &m, &one, ab + kd + r0 + (size_t)r0 * (size_t)kd, &kd,
               xr, &w);
    }
    for (r0 = ((n - 1) / nb) * nb; r0 >= 0; r0 -= nb) { /* backward */
        int m = n - r0 < nb ? n - r0 : nb, n0 = r0 + nb, a = r0 - 2 * nb;
        double *xr = xt + (size_t)r0 * (size_t)w;
        if (a >= 0) {
            band_prefetch(ab + (size_t)a * lda, (size_t)nb * lda);
            band_prefetch(xt + (size_t)a * (size_t)w, wb);
        }
        if (n0 < n) {
            int k = n - n0 < nb ? n - n0 : nb;
            const double *v = ab + kd + r0 + (size_t)n0 * (size_t)kd; /* U_RN, m x k */
            const double *xn = xt + (size_t)n0 * (size_t)w;
            memcpy(t, xn, (size_t)k * (size_t)w * sizeof(double));
            dtrmm_("R", "L", "T", "N", &w, &k, &one, v, &kd, t, &w);
            for (i = 0; i < (size_t)k * (size_t)w; i++) xr[i] -= t[i];
            if (m > k) {
                int q = m - k;
                dgemm_("N", "T", &w, &q, &k, &mone, xn, &w, v + k, &kd, &one,
                       xr + (size_t)k * (size_t)w, &w);
            }
        }
        dtrsm_("R", "U", "T", "N", &w, &m, &one, ab + kd + r0 + (size_t)r0 * (size_t)kd, &kd,
               xr, &w);
    }
    free(t);
    return 0;
}

int band_solve_t(const band_t *b, double *xt, int nrhs)
{
    size_t i;
    if (!b->factored || b->general || nrhs < 1) return -1;
    if (nrhs == 1) return band_solve_pbtrs(b, xt, 1);   /* x^T = x */
    if (b->kd > 0) return band_solve_rows(b, xt, nrhs);
    for (i = 0; i < (size_t)b->n * (size_t)nrhs; i++)   /* A = diag(U)^2 */
        xt[i] /= b->ab[i / (size_t)nrhs] * b->ab[i / (size_t)nrhs];
    return 0;
}

int band_solve_pbtrs(const band_t *b, double *x, int nrhs)
{
    int info = 0;
    char uplo = 'U';
    if (!b->factored || b->general) return -1;
    dpbtrs_(&uplo, &b->n, &b->kd, &nrhs, b->ab, &b->ldab, x, &b->n, &info);
    return info;
}

int band_solve(const band_t *b, double *x, int nrhs)
{
    int info = 0;
    if (!b->factored) return -1;
    if (!b->general) {
        if (nrhs >= BAND_NRHS_BLOCKED && b->kd > 0) return band_solve_blocked(b, x, nrhs);
        return band_solve_pbtrs(b, x, nrhs);
    } else {
        char tr = 'N';
        dgbtrs_(&tr, &b->n, &b->kd, &b->kd, &nrhs, b->ab, &b->ldab, b->ipiv,
                x, &b->n, &info);
    }
    return info;
}

void band_mv(const band_t *b, double alpha, const double *x, double beta,
             double *y)
{
    int one = 1;
    if (!b->general) {
        char uplo = 'U';
        dsbmv_(&uplo, &b->n, &b->kd, &alpha, b->ab, &b->ldab, x, &one, &beta,
               y, &one);
    } else {
        char tr = 'N';
        /* dgbmv sees the band without the kl rows of LU fill-in space */
        dgbmv_(&tr, &b->n, &b->n, &b->kd, &b->kd, &alpha, b->ab + b->kd,
               &b->ldab, x, &one, &beta, y, &one);
    }
}

double *band_to_dense(const band_t *b)
{
    int n = b->n, i, j;
    double *a = calloc((size_t)n * (size_t)n, sizeof(double));
    if (!a) return NULL;
    for (j = 0; j < n; j++)
        for (i = 0; i < n; i++) a[i + (long)j * n] = band_get(b, i, j);
    return a;
}

void band_dirichlet(band_t *b, int k)
{
    int i, kd = b->kd;
    double *col = b->ab + (long)k * b->ldab;
    for (i = 0; i < kd; i++) col[i] = 0.0;           /* A(k-kd..k-1, k) */
    for (i = 1; i <= kd && k + i < b->n; i++)         /* A(k, k+1..k+kd) */
        b->ab[(kd - i) + (long)(k + i) * b->ldab] = 0.0;
}
