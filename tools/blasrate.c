/* blasrate.c -- dpbtrf of the default job's K1 against a dgemm of the
 * same flop count (doc/performance.md).  Built by `make bench` (the
 * Makefile's build/opt/blasrate), run by tools/bench.sh. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "band.h"
#include "deck.h"
#include "lapack.h"
#include "model.h"
#include "model_deck.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(int argc, char **argv)
{
    deck_t d;
    model_t *m;
    band_t *b;
    double t0, tf, flops, tg, *a, *x, *c, one = 1, zero = 0;
    int n, kd, k, it, reps = 3;
    if (argc < 2 || deck_read(argv[1], &d, stderr)) return 2;
    m = model_alloc(&d, stderr, stderr);
    if (!m) return 3;
    n = m->k1->n;
    kd = m->k1->kd;
    b = band_alloc(n, kd, 0);
    tf = 1e30;
    for (it = 0; it < reps; it++) {
        for (k = 0; k < (kd + 1) * n; k++) b->ab[k] = m->k1->ab[k];
        t0 = now();
        band_factor(b);
        tf = fmin(tf, now() - t0);
    }
    flops = (double)n * kd * (kd + 3.0);   /* banded Cholesky: n (kd^2 + 3 kd) */
    /* a square dgemm of the same flop count, 2 s^3 = flops */
    {
        int s = (int)cbrt(flops / 2);
        char tr = 'N';
        a = malloc((size_t)s * (size_t)s * sizeof *a);
        x = malloc((size_t)s * (size_t)s * sizeof *x);
        c = malloc((size_t)s * (size_t)s * sizeof *c);
        for (k = 0; k < s * s; k++) { a[k] = 1.0 / (k + 1); x[k] = 1.0 / (k + 2); }
        tg = 1e30;
        for (it = 0; it < reps; it++) {
            t0 = now();
            dgemm_(&tr, &tr, &s, &s, &s, &one, a, &s, x, &s, &zero, c, &s);
            tg = fmin(tg, now() - t0);
        }
        printf("dpbtrf n = %d kd = %d: %.3g s, %.2f Gflop/s\n", n, kd, tf, flops / tf * 1e-9);
        printf("dgemm  %d^3 (same flops): %.3g s, %.2f Gflop/s\n", s, tg, 2.0 * s * s * s / tg * 1e-9);
        printf("ratio dpbtrf/dgemm rate: %.2f\n", (flops / tf) / (2.0 * s * s * s / tg));
    }
    /* the columns of G: 128 right-hand sides through the factor, and 16 (a
     * compressed G's build on a large mesh), blocked (dtrsm/dtrmm/dgemm by
     * kd blocks) and by dpbtrs; 4 n kd flops each */
    {
        static const int nrs[2] = { 128, 16 };
        int q;
        for (q = 0; q < 2; q++) {
            int nr = nrs[q];
            double *w = malloc((size_t)n * (size_t)nr * sizeof *w), tb = 1e30, tp = 1e30;
            double fl = 4.0 * n * kd * nr;
            for (it = 0; it < reps; it++) {
                for (k = 0; k < n * nr; k++) w[k] = 1.0 / (k % 97 + 1);
                t0 = now();
                band_solve(b, w, nr);
                tb = fmin(tb, now() - t0);
                for (k = 0; k < n * nr; k++) w[k] = 1.0 / (k % 97 + 1);
                t0 = now();
                band_solve_pbtrs(b, w, nr);
                tp = fmin(tp, now() - t0);
            }
            printf("G columns, %d at once: blocked %.3g s, %.2f Gflop/s; dpbtrs %.3g s, %.2f Gflop/s\n",
                   nr, tb, fl / tb * 1e-9, tp, fl / tp * 1e-9);
            free(w);
        }
    }
    free(a); free(x); free(c);
    band_free(b);
    model_free(m);
    return 0;
}
