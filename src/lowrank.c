/* lowrank.c -- the random numbers, the orthonormal basis and the thin SVD
 * of the randomized range finders (see lowrank.h). */
#include "lowrank.h"
#include "lapack.h"

#include <stdlib.h>
#include <string.h>

double lowrank_rand(uint64_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    return (double)(*s >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

/* q = Q of q's QR, and r (p x p, leading dimension p, zero below its
 * diagonal: the caller's) = R unless r is NULL.  0 or -1. */
static int lowrank_qr(double *q, int L, int p, double *r)
{
    double wq, *tau = malloc((size_t)p * sizeof(double)), *wk;
    int lwork = -1, info, i, j;
    if (!tau) return -1;
    dgeqrf_(&L, &p, q, &L, tau, &wq, &lwork, &info);
    lwork = (int)wq > p * 64 ? (int)wq : p * 64;
    if (!(wk = malloc((size_t)lwork * sizeof(double)))) { free(tau); return -1; }
    dgeqrf_(&L, &p, q, &L, tau, wk, &lwork, &info);
    for (j = 0; r && !info && j < p; j++)   /* R, before dorgqr overwrites it */
        for (i = 0; i <= j; i++) r[(size_t)j * (size_t)p + (size_t)i] = q[(size_t)j * (size_t)L + (size_t)i];
    if (!info) dorgqr_(&L, &p, &p, q, &L, tau, wk, &lwork, &info);
    free(wk);
    free(tau);
    return info ? -1 : 0;
}

int lowrank_orth(double *q, int L, int p)
{
    return lowrank_qr(q, L, p, NULL);
}

int lowrank_range(double *q, int L, int p, double cut, int *r)
{
    const double one = 1.0, zero = 0.0;
    double *rr = calloc((size_t)p * (size_t)p, sizeof(double)), *s = malloc((size_t)p * sizeof(double));
    double *u = malloc((size_t)p * (size_t)p * sizeof(double)), *vt = malloc((size_t)p * (size_t)p * sizeof(double));
    double *qu = malloc((size_t)L * (size_t)p * sizeof(double));
    int info = -1;
    *r = 0;
    if (rr && s && u && vt && qu && !lowrank_qr(q, L, p, rr)) info = lowrank_svd(p, p, rr, s, u, vt);
    if (!info) {                        /* q = Q U: R's left singular vectors */
        dgemm_("N", "N", &L, &p, &p, &one, q, &L, u, &p, &zero, qu, &L);
        memcpy(q, qu, (size_t)L * (size_t)p * sizeof(double));
        while (*r < p && s[*r] > cut) (*r)++;
    }
    free(rr); free(s); free(u); free(vt); free(qu);
    return info ? -1 : 0;
}

int lowrank_svd(int m, int n, double *a, double *s, double *u, double *vt)
{
    const int k = m < n ? m : n;
    double wq, *wk = NULL;
    int *iw = malloc(8 * (size_t)(k > 0 ? k : 1) * sizeof(int)), lwork = -1, info = -1;
    if (iw) {
        dgesdd_("S", &m, &n, a, &m, s, u, &m, vt, &k, &wq, &lwork, iw, &info);
        lwork = (int)wq;
        if (info) info = info > 0 ? info : -1;
        else if ((wk = malloc((size_t)(lwork > 1 ? lwork : 1) * sizeof(double))))
            dgesdd_("S", &m, &n, a, &m, s, u, &m, vt, &k, wk, &lwork, iw, &info);
        else info = -1;
    }
    free(wk);
    free(iw);
    return info < 0 ? -1 : info;
}
