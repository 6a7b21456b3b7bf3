/* prony.c -- a Prony series fitted to dynamic moduli by non-negative least
 * squares (see prony.h). */
#include "prony.h"
#include "lapack.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void prony_moduli(const prony_series *s, double w, double *e1, double *e2)
{
    double a = s->e0, b = 0;
    int k;
    for (k = 0; k < s->n; k++) {
        double wt = w * s->tau[k], d = 1 + wt * wt;
        a += s->e[k] * wt * wt / d;
        b += s->e[k] * wt / d;
    }
    *e1 = a;
    *e2 = b;
}

void prony_times(int n, double wmin, double wmax, double *tau)
{
    double lo = log(1 / wmax), hi = log(1 / wmin);
    int k;
    if (n == 1) {
        tau[0] = exp(0.5 * (lo + hi));
        return;
    }
    for (k = 0; k < n; k++)     /* the ends exactly */
        tau[k] = k == 0 ? 1 / wmin : k == n - 1 ? 1 / wmax
                        : exp(hi + (lo - hi) * (double)k / (double)(n - 1));
}

/* ------------------------------------------------------------------ NNLS */

/* The workspace of one NNLS: the passive columns' copy, its right-hand
 * side, dgels's work, the sets. */
typedef struct {
    double *ap, *bp, *work, *z, *w, *r;
    int *passive, lwork;
} nnls_work;

static nnls_work *nnls_work_free(nnls_work *q)
{
    if (!q) return NULL;
    free(q->ap); free(q->bp); free(q->work); free(q->z); free(q->w); free(q->r);
    free(q->passive);
    free(q);
    return NULL;
}

static nnls_work *nnls_work_alloc(int m, int n)
{
    nnls_work *q = calloc(1, sizeof *q);
    if (!q) return NULL;
    q->lwork = 64 * (m + n);
    q->ap = malloc((size_t)m * (size_t)n * sizeof *q->ap);
    q->bp = malloc((size_t)m * sizeof *q->bp);
    q->work = malloc((size_t)q->lwork * sizeof *q->work);
    q->z = malloc((size_t)n * sizeof *q->z);
    q->w = malloc((size_t)n * sizeof *q->w);
    q->r = malloc((size_t)m * sizeof *q->r);
    q->passive = calloc((size_t)n, sizeof *q->passive);
    if (!q->ap || !q->bp || !q->work || !q->z || !q->w || !q->r || !q->passive)
        return nnls_work_free(q);
    return q;
}

/* r = b - A x. */
static void nnls_resid(int m, int n, const double *a, int lda, const double *b,
                       const double *x, double *r)
{
    int i, j;
    for (i = 0; i < m; i++) r[i] = b[i];
    for (j = 0; j < n; j++)
        if (x[j] != 0)
            for (i = 0; i < m; i++) r[i] -= a[(size_t)j * (size_t)lda + (size_t)i] * x[j];
}

/* z on the passive set: the least-squares solution of A_P z = b (zero
 * elsewhere).  0 or dgels's INFO. */
static int nnls_solve_passive(int m, int n, const double *a, int lda, const double *b,
                              nnls_work *q)
{
    int i, j, np = 0, one = 1, info = 0;
    for (j = 0; j < n; j++)
        if (q->passive[j]) {
            memcpy(q->ap + (size_t)np * (size_t)m, a + (size_t)j * (size_t)lda,
                   (size_t)m * sizeof *q->ap);
            np++;
        }
    memcpy(q->bp, b, (size_t)m * sizeof *q->bp);
    dgels_("N", &m, &np, &one, q->ap, &m, q->bp, &m, q->work, &q->lwork, &info);
    for (j = 0, i = 0; j < n; j++)
        q->z[j] = q->passive[j] ? q->bp[i++] : 0.0;
    return info;
}

int prony_nnls(int m, int n, const double *a, int lda, const double *b,
               double *x, double *rnorm)
{
    nnls_work *q = nnls_work_alloc(m, n);
    double anorm = 0, tol;
    int i, j, pass, inner, rc = 0;
    if (!q) return -1;
    for (j = 0; j < n; j++) {
        double c = 0;
        for (i = 0; i < m; i++) c += fabs(a[(size_t)j * (size_t)lda + (size_t)i]);
        anorm = fmax(anorm, c);
        x[j] = 0;
    }
    /* a gradient below this is round-off (Lawson and Hanson's test, on
     * the columns' scale) */
    tol = 10 * DBL_EPSILON * anorm * (double)(m > n ? m : n);
    for (pass = 0;; pass++) {
        int t = -1;
        double wmax = tol;
        nnls_resid(m, n, a, lda, b, x, q->r);
        for (j = 0; j < n; j++) {          /* w = A^T r on the active set */
            double s = 0;
            if (q->passive[j]) continue;
            for (i = 0; i < m; i++) s += a[(size_t)j * (size_t)lda + (size_t)i] * q->r[i];
            if (s > wmax) { wmax = s; t = j; }
        }
        if (t < 0) break;                  /* Kuhn-Tucker: optimal */
        if (pass >= 3 * n) { rc = -2; break; }
        q->passive[t] = 1;
        for (inner = 0;; inner++) {        /* the inner loop: z feasible */
            double alpha = 2;
            if (inner > 3 * n) { rc = -2; break; }
            if ((rc = nnls_solve_passive(m, n, a, lda, b, q)) != 0) break;
            for (j = 0; j < n; j++)
                if (q->passive[j] && q->z[j] <= 0) {
                    double s = x[j] / (x[j] - q->z[j]);
                    if (s < alpha) alpha = s;
                }
            if (alpha > 1) {               /* all positive: accept z */
                for (j = 0; j < n; j++) x[j] = q->z[j];
                break;
            }
            for (j = 0; j < n; j++) {
                x[j] += alpha * (q->z[j] - x[j]);
                if (q->passive[j] && x[j] <= DBL_EPSILON * fabs(q->z[j]) + DBL_MIN) {
                    x[j] = 0;
                    q->passive[j] = 0;
                }
            }
        }
        if (rc) break;
    }
    nnls_resid(m, n, a, lda, b, x, q->r);
    *rnorm = 0;
    for (i = 0; i < m; i++) *rnorm += q->r[i] * q->r[i];
    *rnorm = sqrt(*rnorm);
    nnls_work_free(q);
    return rc;
}

/* ------------------------------------------------------------------- fit */

int prony_fit(int m, const double *w, const double *e1, const double *e2, int n,
              const double *tau, prony_series *s, prony_resid *r)
{
    int rows = 2 * m, cols = n + 1, i, k, rc;
    double *a, *b, *x, *scale, rnorm, s1 = 0, s2 = 0;
    if (n < 1 || n > PRONY_MAXARM || rows < cols) return -3;
    for (i = 0; i < m; i++)
        if (!(e1[i] > 0) || !(e2[i] > 0) || !(w[i] > 0)) return -3;
    a = malloc((size_t)rows * (size_t)cols * sizeof *a);
    b = malloc((size_t)rows * sizeof *b);
    x = malloc((size_t)cols * sizeof *x);
    scale = malloc((size_t)cols * sizeof *scale);
    if (!a || !b || !x || !scale) { free(a); free(b); free(x); free(scale); return -1; }
    /* rows i: E'_fit/E'_i = 1; rows m + i: E''_fit/E''_i = 1; column 0 is
     * E0, column k + 1 the arm k; columns scaled to unit length (x >= 0
     * is kept by a positive scaling, and the QR sees a well-scaled A) */
    for (i = 0; i < m; i++) {
        a[i] = 1 / e1[i];
        a[m + i] = 0;
        b[i] = b[m + i] = 1;
        for (k = 0; k < n; k++) {
            double wt = w[i] * tau[k], d = 1 + wt * wt;
            a[(size_t)(k + 1) * (size_t)rows + (size_t)i] = wt * wt / d / e1[i];
            a[(size_t)(k + 1) * (size_t)rows + (size_t)(m + i)] = wt / d / e2[i];
        }
    }
    for (k = 0; k < cols; k++) {
        double c = 0;
        for (i = 0; i < rows; i++) c += a[(size_t)k * (size_t)rows + (size_t)i] * a[(size_t)k * (size_t)rows + (size_t)i];
        scale[k] = c > 0 ? 1 / sqrt(c) : 1;
        for (i = 0; i < rows; i++) a[(size_t)k * (size_t)rows + (size_t)i] *= scale[k];
    }
    rc = prony_nnls(rows, cols, a, rows, b, x, &rnorm);
    if (rc == 0) {
        s->n = n;
        s->e0 = x[0] * scale[0];
        for (k = 0; k < n; k++) {
            s->e[k] = x[k + 1] * scale[k + 1];
            s->tau[k] = tau[k];
        }
        r->max = 0;
        for (i = 0; i < m; i++) {
            double f1, f2, d1, d2;
            prony_moduli(s, w[i], &f1, &f2);
            d1 = (f1 - e1[i]) / e1[i];
            d2 = (f2 - e2[i]) / e2[i];
            s1 += d1 * d1;
            s2 += d2 * d2;
            r->max = fmax(r->max, fmax(fabs(d1), fabs(d2)));
        }
        r->rms1 = sqrt(s1 / m);
        r->rms2 = sqrt(s2 / m);
        r->rms = sqrt((s1 + s2) / (2.0 * m));
    }
    free(a); free(b); free(x); free(scale);
    return rc;
}

/* ---------------------------------------------------------------- shifts */

double prony_wlf(double t, double tref, double c1, double c2)
{
    double d = c2 + t - tref;
    return d > 0 ? -c1 * (t - tref) / d : NAN;
}

double prony_arrhenius(double t, double tref, double ea)
{
    const double gas = 8.314462618;    /* J/(mol K) */
    return ea / (gas * log(10.0)) * (1 / (t + 273.15) - 1 / (tref + 273.15));
}
