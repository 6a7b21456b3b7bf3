/* granks.c -- the ranks of the scaffold's boxes (src/gtoe_hbs.c) on a
 * deck's dense G (doc/performance.md, "G compressed"): what the
 * scaffold's cut should find.
 *
 *   make; objs=$(ls build/opt/[a-z]*.o | grep -v main.o)
 *   cc -std=c99 -D_XOPEN_SOURCE=700 -O2 -Isrc -DRECIP_VERSION=\"granks\" -o granks tools/granks.c $objs -llapack -lblas -lm
 *   OPENBLAS_NUM_THREADS=1 RECIP_GCACHE=off ./granks DECK [LEVELS]
 *
 * G is made dense (PRODUCT FFT's propagation: 8 ns^2 bytes).  For the
 * levels 1..LEVELS (default 4) of the scaffold's halving, an end box (the
 * first) and, below level 1, an inside box (the second) each: the number
 * of singular values of the box's rows against all others above the
 * scaffold's cut (half of 1/16 of 1e-2 EPSREL max|g|, g G's middle
 * column), and the samples the box needs, its rank plus its children's
 * plus 10. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "deck.h"
#include "lapack.h"
#include "model_deck.h"
#include "surf.h"

/* The singular values of A(r0:r1-1, all but r0:r1-1) above thr, or -1. */
static int rank_out(const double *A, int n, int r0, int r1, double thr)
{
    const int m = r1 - r0, nc = n - m, mn = m < nc ? m : nc;
    double *b = malloc((size_t)m * (size_t)nc * sizeof(double)), *s = malloc((size_t)mn * sizeof(double));
    double *w = NULL, wq;
    int *iw = malloc(8 * (size_t)mn * sizeof(int)), i, j, c, lw = -1, info = -1, k = 0;
    if (b && s && iw) {
        for (j = 0, c = 0; j < n; j++)
            if (j < r0 || j >= r1) {
                for (i = 0; i < m; i++) b[(size_t)c * (size_t)m + (size_t)i] = A[(size_t)j * (size_t)n + (size_t)(r0 + i)];
                c++;
            }
        dgesdd_("N", &m, &nc, b, &m, s, NULL, &m, NULL, &nc, &wq, &lw, iw, &info);
        lw = (int)wq;
        if (!info && (w = malloc((size_t)lw * sizeof(double))))
            dgesdd_("N", &m, &nc, b, &m, s, NULL, &m, NULL, &nc, w, &lw, iw, &info);
        else info = -1;
        for (i = 0; !info && i < mn; i++) k += s[i] > thr;
    }
    free(b);
    free(s);
    free(w);
    free(iw);
    return info ? -1 : k;
}

int main(int argc, char **argv)
{
    deck_t *d = malloc(sizeof *d);
    model_t *m;
    surf_t *sf;
    char msg[MODEL_MSG] = "";
    int *idx, n, mid, dmax, i, j, lev, nlev = argc > 2 ? atoi(argv[2]) : 4, (*k)[2];
    double gmax = 0, thr;
    if (argc < 2 || !d || nlev < 1) {
        fprintf(stderr, "usage: granks DECK [LEVELS]\n");
        return 2;
    }
    if (deck_read(argv[1], d, stderr) || !(m = model_alloc(d, NULL, stderr))) return 2;
    sf = surf_alloc(m, NULL);
    n = sf->ns;
    idx = malloc((size_t)n * sizeof(int));
    for (j = 0; j < n; j++) idx[j] = j;
    if (surf_need(sf, idx, n, msg)) {
        fprintf(stderr, "granks: %s\n", msg);
        return 3;
    }
    mid = n / 2;
    dmax = n - 1 - mid < mid ? n - 1 - mid : mid;
    if (!(k = calloc((size_t)nlev + 2, sizeof *k))) return 4;
    for (i = 0; i <= dmax; i++)                  /* max|g|, g G's middle column */
        gmax = fmax(gmax, fabs(sf->g[(size_t)mid * (size_t)n + (size_t)(mid + i)]));
    thr = 0.5 * 0.0625 * 1e-2 * d->epsrel * gmax;
    printf("# granks: ns %d, max|g| %.6e, cut %.3e\n", n, gmax, thr);
    for (lev = nlev + 1; lev >= 1; lev--)        /* the deepest one only for the children */
        for (i = 0; i < 2; i++)
            k[lev][i] = rank_out(sf->g, n, (int)((long)i * n >> lev), (int)((long)(i + 1) * n >> lev), thr);
    printf("# level box nodes rank need\n");
    for (lev = 1; lev <= nlev; lev++)
        for (i = 0; i < (lev > 1 ? 2 : 1); i++)   /* level 1: two end boxes, alike */
            /* the children: box 2i, 2i+1 (an inside one like box 1) */
            printf("%d %s %d %d %d\n", lev, i ? "inside" : "end",
                   (int)((long)(i + 1) * n >> lev) - (int)((long)i * n >> lev), k[lev][i],
                   k[lev][i] + k[lev + 1][i ? 1 : 0] + k[lev + 1][1] + 10);
    return 0;
}
