/* accel.c -- Anderson acceleration (see accel.h). */
#include "accel.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

accel_t *accel_alloc(int m, int nx, int nfull, double beta)
{
    accel_t *a;
    if (m < 1 || nx < 1 || nfull < 1 || !(beta > 0)) return NULL;
    if (!(a = calloc(1, sizeof *a))) return NULL;
    a->m = m;
    a->nx = nx;
    a->nfull = nfull;
    a->beta = beta;
    a->x = calloc((size_t)(m + 1) * (size_t)nfull, sizeof(double));
    a->f = calloc((size_t)(m + 1) * (size_t)nx, sizeof(double));
    a->g = calloc((size_t)(m + 1) * (size_t)nfull, sizeof(double));
    a->q = calloc((size_t)m * (size_t)nx, sizeof(double));
    a->r = calloc((size_t)m * (size_t)m, sizeof(double));
    a->gam = calloc((size_t)m, sizeof(double));
    a->alpha = calloc((size_t)m + 1, sizeof(double));
    if (!a->f || !a->g || !a->x || !a->q || !a->r || !a->gam || !a->alpha) return accel_free(a);
    return a;
}

accel_t *accel_free(accel_t *a)
{
    if (!a) return NULL;
    free(a->f);
    free(a->g);
    free(a->x);
    free(a->q);
    free(a->r);
    free(a->gam);
    free(a->alpha);
    free(a);
    return NULL;
}

/* ring slot of pair i, 0 the oldest held */
static int slot(const accel_t *a, int i)
{
    int n = a->m + 1;
    return ((a->head - (a->k - 1) + i) % n + n) % n;
}

void accel_push(accel_t *a, const double *f, const double *x, const double *g)
{
    a->head = (a->head + 1) % (a->m + 1);
    memcpy(a->f + (size_t)a->head * (size_t)a->nx, f, (size_t)a->nx * sizeof(double));
    memcpy(a->g + (size_t)a->head * (size_t)a->nfull, g, (size_t)a->nfull * sizeof(double));
    memcpy(a->x + (size_t)a->head * (size_t)a->nfull, x, (size_t)a->nfull * sizeof(double));
    if (a->k < a->m + 1) a->k++;
}

void accel_reset(accel_t *a)
{
    if (a->k > 1) {
        a->k = 1;
        a->resets++;
    }
}

/* gamma = argmin || f_new - D gamma ||, D = [f_1 - f_0, ..., f_k-1 - f_k-2]
 * over the pairs from first on (nc = k - 1 - first columns); modified
 * Gram-Schmidt, twice (enough orthogonality for 5 columns).  0, or 1 when
 * R's diagonal spans more than ACCEL_CONDMAX (or a column vanishes). */
static int accel_lsq(accel_t *a, int first, int nc)
{
    const size_t nx = (size_t)a->nx;
    const double *fnew = a->f + (size_t)slot(a, a->k - 1) * nx;
    double dmax = 0, dmin = HUGE_VAL;
    int j, i, pass;
    size_t t;
    memset(a->r, 0, (size_t)a->m * (size_t)a->m * sizeof(double));
    for (j = 0; j < nc; j++) {
        const double *f1 = a->f + (size_t)slot(a, first + j + 1) * nx;
        const double *f0 = a->f + (size_t)slot(a, first + j) * nx;
        double *qj = a->q + (size_t)j * nx, nrm = 0;
        for (t = 0; t < nx; t++) qj[t] = f1[t] - f0[t];
        for (pass = 0; pass < 2; pass++)
            for (i = 0; i < j; i++) {
                const double *qi = a->q + (size_t)i * nx;
                double dot = 0;
                for (t = 0; t < nx; t++) dot += qi[t] * qj[t];
                for (t = 0; t < nx; t++) qj[t] -= dot * qi[t];
                a->r[(size_t)j * (size_t)a->m + (size_t)i] += dot;
            }
        for (t = 0; t < nx; t++) nrm += qj[t] * qj[t];
        nrm = sqrt(nrm);
        if (!(nrm > 0) || !isfinite(nrm)) return 1;
        for (t = 0; t < nx; t++) qj[t] /= nrm;
        a->r[(size_t)j * (size_t)a->m + (size_t)j] = nrm;
        dmax = fmax(dmax, nrm);
        dmin = fmin(dmin, nrm);
    }
    if (dmax > ACCEL_CONDMAX * dmin) return 1;
    /* gamma = R^-1 Q^T f_new */
    for (j = 0; j < nc; j++) {
        const double *qj = a->q + (size_t)j * nx;
        double dot = 0;
        for (t = 0; t < nx; t++) dot += qj[t] * fnew[t];
        a->gam[j] = dot;
    }
    for (j = nc - 1; j >= 0; j--) {
        for (i = j + 1; i < nc; i++) a->gam[j] -= a->r[(size_t)i * (size_t)a->m + (size_t)j] * a->gam[i];
        a->gam[j] /= a->r[(size_t)j * (size_t)a->m + (size_t)j];
    }
    return 0;
}

int accel_next(accel_t *a, double *xnew)
{
    const size_t nf = (size_t)a->nfull;
    int first = 0, nc, i;
    size_t t;
    if (a->k == 0) return 0;
    /* drop the oldest pairs while the least-squares problem is ill-posed */
    while (a->k - 1 - first > 0 && accel_lsq(a, first, a->k - 1 - first)) {
        first++;
        a->drops++;
    }
    nc = a->k - 1 - first;
    /* x = sum_i alpha_i ((1 - beta) x_i + beta g_i), alpha from gamma:
     * x_new + beta f_new - sum_j gamma_j (... of j+1 - ... of j) */
    for (i = 0; i <= nc; i++) {
        double al = i == nc ? 1.0 : 0.0;
        if (i < nc) al += a->gam[i];
        if (i > 0) al -= a->gam[i - 1];
        a->alpha[i] = al;
    }
    memset(xnew, 0, nf * sizeof(double));
    for (i = 0; i <= nc; i++) {
        const double *gi = a->g + (size_t)slot(a, first + i) * nf;
        const double *xi = a->x + (size_t)slot(a, first + i) * nf;
        double ag = a->alpha[i] * a->beta, ax = a->alpha[i] * (1 - a->beta);
        if (a->beta == 1)
            for (t = 0; t < nf; t++) xnew[t] += ag * gi[t];
        else
            for (t = 0; t < nf; t++) xnew[t] += ax * xi[t] + ag * gi[t];
    }
    /* the pairs dropped are no use later either */
    a->k -= first;
    a->used = nc + 1;
    return a->used;
}

int accel_io(accel_t *a, FILE *f, int save)
{
    int hdr[5] = {a->m, a->nx, a->nfull, a->k, a->head}, bad = 0, i;
    long cnt[2] = {a->drops, a->resets};
    if (save) {
        bad |= fwrite(hdr, sizeof hdr, 1, f) != 1;
        bad |= fwrite(cnt, sizeof cnt, 1, f) != 1;
    } else {
        int h2[5];
        bad |= fread(h2, sizeof h2, 1, f) != 1;
        bad |= fread(cnt, sizeof cnt, 1, f) != 1;
        if (bad || h2[0] != a->m || h2[1] != a->nx || h2[2] != a->nfull ||
            h2[3] < 0 || h2[3] > a->m + 1 || h2[4] < 0 || h2[4] > a->m)
            return 1;
        a->k = h2[3];
        a->head = h2[4];
        a->drops = cnt[0];
        a->resets = cnt[1];
    }
    for (i = 0; i < a->k && !bad; i++) {
        int s = slot(a, i);
        double *fi = a->f + (size_t)s * (size_t)a->nx, *gi = a->g + (size_t)s * (size_t)a->nfull;
        double *xi = a->x + (size_t)s * (size_t)a->nfull;
        if (save) {
            bad |= fwrite(fi, sizeof(double), (size_t)a->nx, f) != (size_t)a->nx;
            bad |= fwrite(gi, sizeof(double), (size_t)a->nfull, f) != (size_t)a->nfull;
            bad |= fwrite(xi, sizeof(double), (size_t)a->nfull, f) != (size_t)a->nfull;
        } else {
            bad |= fread(fi, sizeof(double), (size_t)a->nx, f) != (size_t)a->nx;
            bad |= fread(gi, sizeof(double), (size_t)a->nfull, f) != (size_t)a->nfull;
            bad |= fread(xi, sizeof(double), (size_t)a->nfull, f) != (size_t)a->nfull;
        }
    }
    return bad;
}
