/* krylov.c -- GMRES, right-preconditioned (see krylov.h). */
#include "krylov.h"
#include "lapack.h"

#include <math.h>
#include <string.h>

size_t krylov_gmres_size(int n, int m)
{
    const size_t mm = (size_t)m;
    return (2 * mm + 2) * (size_t)n + mm * mm + 5 * mm + 3;
}

int krylov_gmres(const krylov_gmres_t *p, double *b, double tol_abs, double tol_rel, int partial,
                 int *iters)
{
    const int n = p->n, m = p->m;
    double *v, *hess, *cs, *sn, *g, *y, *z, *t, beta, tol;
    int j, i, k, conv = 0;
    v = p->work;                             /* the Krylov basis, m+1 columns */
    hess = v + (size_t)(m + 1) * (size_t)n;  /* the Hessenberg matrix, ld m+1 */
    cs = hess + (size_t)(m + 1) * (size_t)m; /* its Givens rotations */
    sn = cs + m;
    g = sn + m;                              /* the rotated residual */
    y = g + m + 1;
    t = y + m + 1;
    z = t + n + 1;                           /* the z_j, m columns */
    *iters = 0;
    beta = 0;
    for (i = 0; i < n; i++) beta += b[i] * b[i];
    beta = sqrt(beta);
    if (beta == 0) return 0;
    tol = tol_abs >= 0 ? tol_abs : tol_rel * beta;
    for (i = 0; i < n; i++) v[i] = b[i] / beta;
    memset(g, 0, (size_t)(m + 1) * sizeof(double));
    g[0] = beta;
    for (j = 0; j < m; j++) {
        double *vj = v + (size_t)j * (size_t)n, *vn = v + (size_t)(j + 1) * (size_t)n, hn;
        double *zj = z + (size_t)j * (size_t)n;
        memcpy(zj, vj, (size_t)n * sizeof(double));
        if (p->prec) p->prec(p->ctx, zj);
        p->op(p->ctx, zj, vn, t);
        for (k = 0; k <= j; k++) {           /* modified Gram-Schmidt */
            const double *vk = v + (size_t)k * (size_t)n;
            double hk = 0;
            for (i = 0; i < n; i++) hk += vk[i] * vn[i];
            for (i = 0; i < n; i++) vn[i] -= hk * vk[i];
            hess[k + (long)j * (m + 1)] = hk;
        }
        hn = 0;
        for (i = 0; i < n; i++) hn += vn[i] * vn[i];
        hn = sqrt(hn);
        hess[j + 1 + (long)j * (m + 1)] = hn;
        if (hn > 0)
            for (i = 0; i < n; i++) vn[i] /= hn;
        for (k = 0; k < j; k++) {            /* earlier Givens rotations */
            double *a0 = hess + k + (long)j * (m + 1), *a1 = a0 + 1, t0 = *a0;
            *a0 = cs[k] * t0 + sn[k] * *a1;
            *a1 = -sn[k] * t0 + cs[k] * *a1;
        }
        {
            double *a0 = hess + j + (long)j * (m + 1), *a1 = a0 + 1;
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
    *iters = j;
    if (!conv && !partial) return 1;
    for (k = j - 1; k >= 0; k--) {           /* y = H \ g */
        double sum = g[k];
        for (i = k + 1; i < j; i++) sum -= hess[k + (long)i * (m + 1)] * y[i];
        y[k] = sum / hess[k + (long)k * (m + 1)];
    }
    memset(b, 0, (size_t)n * sizeof(double));
    for (k = 0; k < j; k++)
        for (i = 0; i < n; i++) b[i] += y[k] * z[(size_t)i + (size_t)k * (size_t)n];
    return !conv;
}

void krylov_lu_single(int n, const float *lu, const int *ipiv, float *t, double *x)
{
    const int one = 1;
    int i, info;
    char tr = 'N';
    for (i = 0; i < n; i++) t[i] = (float)x[i];
    sgetrs_(&tr, &n, &one, lu, &n, ipiv, t, &n, &info);
    for (i = 0; i < n; i++) x[i] = (double)t[i];
}
