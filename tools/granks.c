/* granks.c -- the ranks of the scaffold's boxes (src/gtoe_hbs.c) on a
 * deck's dense G, against those of G - T, T Toeplitz with an extended
 * generator (doc/performance.md, "G compressed": why the setup grows
 * faster than n log n).
 *
 *   make; objs=$(ls build/opt/[a-z]*.o | grep -v main.o)
 *   cc -std=c99 -D_XOPEN_SOURCE=700 -O2 -Isrc -DRECIP_VERSION=\"granks\" -o granks tools/granks.c $objs -llapack -lblas -lm
 *   OPENBLAS_NUM_THREADS=1 RECIP_GCACHE=off ./granks DECK [LEVELS]
 *
 * G is made dense (PRODUCT FFT's propagation: 8 ns^2 bytes, twice).  The
 * generator g is G's middle column (to dmax = ns/2); T needs it to ns - 1,
 * so beyond dmax it is continued by a least-squares fit on [dmax/4, dmax]
 * of ln x, x ln x and Chebyshev polynomials to degree 6 (x = d/dmax),
 * blended into g over that interval by a C-infinity step.  For the
 * levels 1..LEVELS (default 4) of the scaffold's halving, an end box
 * (the first) and, below level 1, an inside box (the second) each: the number of singular
 * values of the box's rows against all others above the scaffold's cut
 * (half of 1/16 of 1e-2 EPSREL max|g|), for G and for G - T; and the
 * samples each box needs, its rank plus its children's plus 10. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "deck.h"
#include "lapack.h"
#include "model_deck.h"
#include "surf.h"

#define NFIT 9            /* ln x, x ln x, Chebyshev T_0..T_6 */

/* The fit's basis at distance dd: the fit interval [fa, fb], dmax. */
static void basis(int dd, int fa, int fb, int dmax, double *b)
{
    const double x = (double)dd / dmax, t = (2.0 * dd - fa - fb) / (fb - fa);
    int q;
    b[0] = log(x);
    b[1] = x * log(x);
    b[2] = 1;
    b[3] = t;
    for (q = 4; q < NFIT; q++) b[q] = 2 * t * b[q - 1] - b[q - 2];
}

/* 1 to 0 on [0, 1], every derivative zero at both ends. */
static double step(double s)
{
    double a, b;
    if (s <= 0) return 1;
    if (s >= 1) return 0;
    a = exp(-1 / s);
    b = exp(-1 / (1 - s));
    return b / (a + b);
}

/* ge[0..n-1]: g to fa, blended into the fit on [fa, dmax], the fit beyond.
 * Returns the fit's largest error on [fa, dmax], or -1. */
static double extend(const double *g, int n, int dmax, double *ge)
{
    const int fa = dmax / 4, fb = dmax, nf = fb - fa + 1, np = NFIT, one = 1;
    double *a = malloc((size_t)nf * NFIT * sizeof(double)), *y = malloc((size_t)nf * sizeof(double));
    double *w = NULL, wq, b[NFIT], e = 0;
    int d, j, lw = -1, info = -1;
    if (a && y) {
        for (d = fa; d <= fb; d++) {
            basis(d, fa, fb, dmax, b);
            for (j = 0; j < NFIT; j++) a[(size_t)j * (size_t)nf + (size_t)(d - fa)] = b[j];
            y[d - fa] = g[d];
        }
        dgels_("N", &nf, &np, &one, a, &nf, y, &nf, &wq, &lw, &info);
        lw = (int)wq;
        if (!info && (w = malloc((size_t)lw * sizeof(double))))
            dgels_("N", &nf, &np, &one, a, &nf, y, &nf, w, &lw, &info);
        else info = -1;
    }
    for (d = 0; !info && d < n; d++) {
        double fit = 0, s;
        if (d > fa) {
            basis(d, fa, fb, dmax, b);
            for (j = 0; j < NFIT; j++) fit += y[j] * b[j];
        }
        if (d > fb) { ge[d] = fit; continue; }
        if (d > fa) e = fmax(e, fabs(fit - g[d]));
        s = d <= fa ? 1 : step((double)(d - fa) / (fb - fa));
        ge[d] = s * g[d] + (1 - s) * fit;
    }
    free(a);
    free(y);
    free(w);
    return info ? -1 : e;
}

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
    int *idx, n, mid, dmax, i, j, lev, nlev = argc > 2 ? atoi(argv[2]) : 4, (*k)[2][2];
    double *g, *ge, *r, gmax = 0, thr, e;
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
    g = malloc((size_t)n * sizeof(double));
    ge = malloc((size_t)n * sizeof(double));
    r = malloc((size_t)n * (size_t)n * sizeof(double));
    k = calloc((size_t)nlev + 2, sizeof *k);
    if (!g || !ge || !r || !k) return 4;
    for (i = 0; i <= dmax; i++) {
        g[i] = 0.5 * (sf->g[(size_t)mid * (size_t)n + (size_t)(mid + i)] + sf->g[(size_t)mid * (size_t)n + (size_t)(mid - i)]);
        gmax = fmax(gmax, fabs(g[i]));
    }
    if ((e = extend(g, n, dmax, ge)) < 0) return 4;
    for (j = 0; j < n; j++)
        for (i = 0; i < n; i++) r[(size_t)j * (size_t)n + (size_t)i] = sf->g[(size_t)j * (size_t)n + (size_t)i] - ge[abs(i - j)];
    thr = 0.5 * 0.0625 * 1e-2 * d->epsrel * gmax;
    printf("# granks: ns %d, max|g| %.6e, cut %.3e; the fit's error on [dmax/4, dmax] %.2e of max|g|\n",
           n, gmax, thr, e / gmax);
    for (lev = nlev + 1; lev >= 1; lev--)        /* the deepest one only for the children */
        for (i = 0; i < 2; i++) {
            const int r0 = (int)((long)i * n >> lev), r1 = (int)((long)(i + 1) * n >> lev);
            k[lev][i][0] = rank_out(sf->g, n, r0, r1, thr);
            k[lev][i][1] = rank_out(r, n, r0, r1, thr);
        }
    printf("# level box nodes rank_G need_G rank_GmT need_GmT\n");
    for (lev = 1; lev <= nlev; lev++)
        for (i = 0; i < (lev > 1 ? 2 : 1); i++) {   /* level 1: two end boxes, alike */
            const int r0 = (int)((long)i * n >> lev), r1 = (int)((long)(i + 1) * n >> lev);
            int v, need[2];
            for (v = 0; v < 2; v++)               /* the children: box 2i, 2i+1 (an inside one like box 1) */
                need[v] = k[lev][i][v] + k[lev + 1][i ? 1 : 0][v] + k[lev + 1][1][v] + 10;
            printf("%d %s %d %d %d %d %d\n", lev, i ? "inside" : "end", r1 - r0, k[lev][i][0], need[0],
                   k[lev][i][1], need[1]);
        }
    return 0;
}
