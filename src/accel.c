/* accel.c -- Anderson acceleration (see accel.h). */
#include "accel.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

accel_t *accel_alloc(int depth, int nx, int nfull, double beta)
{
    accel_t *a;
    if (depth < 1 || nx < 1 || nfull < 1 || !(beta > 0)) return NULL;
    if (!(a = calloc(1, sizeof *a))) return NULL;
    a->depth = depth;
    a->nx = nx;
    a->nfull = nfull;
    a->beta = beta;
    a->iterate = calloc((size_t)(depth + 1) * (size_t)nfull, sizeof(double));
    a->resid = calloc((size_t)(depth + 1) * (size_t)nx, sizeof(double));
    a->image = calloc((size_t)(depth + 1) * (size_t)nfull, sizeof(double));
    a->q = calloc((size_t)depth * (size_t)nx, sizeof(double));
    a->r = calloc((size_t)depth * (size_t)depth, sizeof(double));
    a->lsq_gamma = calloc((size_t)depth, sizeof(double));
    a->alpha = calloc((size_t)depth + 1, sizeof(double));
    if (!a->resid || !a->image || !a->iterate || !a->q || !a->r || !a->lsq_gamma || !a->alpha)
        return accel_free(a);
    return a;
}

accel_t *accel_free(accel_t *a)
{
    if (!a) return NULL;
    free(a->resid);
    free(a->image);
    free(a->iterate);
    free(a->q);
    free(a->r);
    free(a->lsq_gamma);
    free(a->alpha);
    free(a);
    return NULL;
}

/* The ring slot of pair i, 0 the oldest held. */
static int accel_slot(const accel_t *a, int i)
{
    int n = a->depth + 1;
    return ((a->head - (a->npairs - 1) + i) % n + n) % n;
}

void accel_push(accel_t *a, const double *f, const double *x, const double *g)
{
    a->head = (a->head + 1) % (a->depth + 1);
    memcpy(a->resid + (size_t)a->head * (size_t)a->nx, f, (size_t)a->nx * sizeof(double));
    memcpy(a->image + (size_t)a->head * (size_t)a->nfull, g, (size_t)a->nfull * sizeof(double));
    memcpy(a->iterate + (size_t)a->head * (size_t)a->nfull, x, (size_t)a->nfull * sizeof(double));
    if (a->npairs < a->depth + 1) a->npairs++;
}

void accel_clear(accel_t *a)
{
    a->npairs = 0;
}

void accel_reset(accel_t *a)
{
    if (a->npairs > 1) {
        a->npairs = 1;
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
    const double *fnew = a->resid + (size_t)accel_slot(a, a->npairs - 1) * nx;
    double dmax = 0, dmin = HUGE_VAL;
    int j, i, pass;
    size_t t;
    memset(a->r, 0, (size_t)a->depth * (size_t)a->depth * sizeof(double));
    for (j = 0; j < nc; j++) {
        const double *f1 = a->resid + (size_t)accel_slot(a, first + j + 1) * nx;
        const double *f0 = a->resid + (size_t)accel_slot(a, first + j) * nx;
        double *qj = a->q + (size_t)j * nx, nrm = 0;
        for (t = 0; t < nx; t++) qj[t] = f1[t] - f0[t];
        for (pass = 0; pass < 2; pass++)
            for (i = 0; i < j; i++) {
                const double *qi = a->q + (size_t)i * nx;
                double dot = 0;
                for (t = 0; t < nx; t++) dot += qi[t] * qj[t];
                for (t = 0; t < nx; t++) qj[t] -= dot * qi[t];
                a->r[(size_t)j * (size_t)a->depth + (size_t)i] += dot;
            }
        for (t = 0; t < nx; t++) nrm += qj[t] * qj[t];
        nrm = sqrt(nrm);
        if (!(nrm > 0) || !isfinite(nrm)) return 1;
        for (t = 0; t < nx; t++) qj[t] /= nrm;
        a->r[(size_t)j * (size_t)a->depth + (size_t)j] = nrm;
        dmax = fmax(dmax, nrm);
        dmin = fmin(dmin, nrm);
    }
    if (dmax > ACCEL_CONDMAX * dmin) return 1;
    /* gamma = R^-1 Q^T f_new */
    for (j = 0; j < nc; j++) {
        const double *qj = a->q + (size_t)j * nx;
        double dot = 0;
        for (t = 0; t < nx; t++) dot += qj[t] * fnew[t];
        a->lsq_gamma[j] = dot;
    }
    for (j = nc - 1; j >= 0; j--) {
        for (i = j + 1; i < nc; i++)
            a->lsq_gamma[j] -= a->r[(size_t)i * (size_t)a->depth + (size_t)j] * a->lsq_gamma[i];
        a->lsq_gamma[j] /= a->r[(size_t)j * (size_t)a->depth + (size_t)j];
    }
    return 0;
}

int accel_next(accel_t *a, double *xnew)
{
    const size_t nf = (size_t)a->nfull;
    int first = 0, nc, i;
    size_t t;
    if (a->npairs == 0) return 0;
    /* drop the oldest pairs while the least-squares problem is ill-posed */
    while (a->npairs - 1 - first > 0 && accel_lsq(a, first, a->npairs - 1 - first)) {
        first++;
        a->drops++;
    }
    nc = a->npairs - 1 - first;
    /* x = sum_i alpha_i ((1 - beta) x_i + beta g_i), alpha from gamma:
     * x_new + beta f_new - sum_j gamma_j (... of j+1 - ... of j) */
    for (i = 0; i <= nc; i++) {
        double al = i == nc ? 1.0 : 0.0;
        if (i < nc) al += a->lsq_gamma[i];
        if (i > 0) al -= a->lsq_gamma[i - 1];
        a->alpha[i] = al;
    }
    memset(xnew, 0, nf * sizeof(double));
    for (i = 0; i <= nc; i++) {
        const double *gi = a->image + (size_t)accel_slot(a, first + i) * nf;
        const double *xi = a->iterate + (size_t)accel_slot(a, first + i) * nf;
        double ag = a->alpha[i] * a->beta, ax = a->alpha[i] * (1 - a->beta);
        if (a->beta == 1)
            for (t = 0; t < nf; t++) xnew[t] += ag * gi[t];
        else
            for (t = 0; t < nf; t++) xnew[t] += ax * xi[t] + ag * gi[t];
    }
    /* the pairs dropped are no use later either */
    a->npairs -= first;
    a->used = nc + 1;
    return a->used;
}

/* Write the pair in ring slot sl: its residual, image and iterate.
 * 0 or 1 on an I/O error. */
static int accel_write_pair(const accel_t *a, int sl, FILE *f)
{
    const size_t nx = (size_t)a->nx, nfull = (size_t)a->nfull;
    int bad = 0;
    bad |= fwrite(a->resid + (size_t)sl * nx, sizeof(double), nx, f) != nx;
    bad |= fwrite(a->image + (size_t)sl * nfull, sizeof(double), nfull, f) != nfull;
    bad |= fwrite(a->iterate + (size_t)sl * nfull, sizeof(double), nfull, f) != nfull;
    return bad;
}

/* Read the pair in ring slot sl.  0 or 1 on an I/O error. */
static int accel_read_pair(accel_t *a, int sl, FILE *f)
{
    const size_t nx = (size_t)a->nx, nfull = (size_t)a->nfull;
    int bad = 0;
    bad |= fread(a->resid + (size_t)sl * nx, sizeof(double), nx, f) != nx;
    bad |= fread(a->image + (size_t)sl * nfull, sizeof(double), nfull, f) != nfull;
    bad |= fread(a->iterate + (size_t)sl * nfull, sizeof(double), nfull, f) != nfull;
    return bad;
}

int accel_save(const accel_t *a, FILE *f)
{
    const int hdr[5] = {a->depth, a->nx, a->nfull, a->npairs, a->head};
    const long cnt[2] = {a->drops, a->resets};
    int bad = 0, i;
    bad |= fwrite(hdr, sizeof hdr, 1, f) != 1;
    bad |= fwrite(cnt, sizeof cnt, 1, f) != 1;
    for (i = 0; i < a->npairs && !bad; i++) bad |= accel_write_pair(a, accel_slot(a, i), f);
    return bad;
}

int accel_restore(accel_t *a, FILE *f)
{
    int hdr[5], bad = 0, i;
    long cnt[2];
    bad |= fread(hdr, sizeof hdr, 1, f) != 1;
    bad |= fread(cnt, sizeof cnt, 1, f) != 1;
    if (bad || hdr[0] != a->depth || hdr[1] != a->nx || hdr[2] != a->nfull ||
        hdr[3] < 0 || hdr[3] > a->depth + 1 || hdr[4] < 0 || hdr[4] > a->depth)
        return 1;
    a->npairs = hdr[3];
    a->head = hdr[4];
    a->drops = cnt[0];
    a->resets = cnt[1];
    for (i = 0; i < a->npairs && !bad; i++) bad |= accel_read_pair(a, accel_slot(a, i), f);
    return bad;
}
