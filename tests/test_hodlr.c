/* test_hodlr.c -- the HODLR factor of a window tangent against a dense LU.
 *
 * Objectives, tolerances, and the errors measured when the test was
 * written:
 *  - G is the surface compliance of a half-plane on a uniform grid,
 *    G_ij = h (2 - log(|i-j| h + h/2)), h = 1/n (positive definite: the
 *    interval is shorter than 4), the tangent A = e I - G diag(d) with
 *    e = 1 and d in [-50, 0] pseudo-random, n = 1500 and 777 (odd
 *    halves) at tol 1e-10 and 1e-6, n = 3000 (the top block read by
 *    panels) at 1e-8.  The HODLR solve is the exact inverse of
 *    A + dA with |dA|_F <= sqrt(2 blocks) tol max G_ii max|d| (each
 *    off-diagonal block cut to tol max G_ii in Frobenius norm): so the
 *    residual |b - A x|_2 <= that times |x|_2, plus rounding
 *    (1e-12 |A|_F |x|_2).  Measured: 0.003-0.009 of the bound.  Against
 *    dgetrf/dgetrs the solution differs by 1.4e-12 to 3.3e-12 (tol
 *    1e-10), 4.7e-11 (1e-8) and 8e-9 to 1.5e-8 (1e-6) relative.
 *  - The compression is real: the largest rank at tol 1e-10, n = 1500, is
 *    at most 40 (measured 19), far below the 750 of a dense half.
 *  - A range of at most one leaf is a dense LU: the solve to 1e-13.
 *  - INFO: e = 0 with d = 0 at node 5 of a leaf gives k+1 > 0, the
 *    singular leaf's node; bad arguments give NULL and info -2.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "hodlr.h"
#include "lapack.h"

typedef struct {
    int n;
} kernel;

static double g_entry(int n, int i, int j)
{
    const double h = 1.0 / n;
    return h * (2.0 - log(abs(i - j) * h + 0.5 * h));
}

static int get_g(void *arg, int r0, int nr, int c0, int nc, double *a, int lda)
{
    const kernel *k = arg;
    int i, j;
    for (j = 0; j < nc; j++)
        for (i = 0; i < nr; i++) a[(size_t)(i) + (size_t)(j) * (size_t)(lda)] = g_entry(k->n, r0 + i, c0 + j);
    return 0;
}

static int get_shifted(void *arg, int r0, int nr, int c0, int nc, double *a, int lda)
{
    return get_g(arg, r0 - 100, nr, c0 - 100, nc, a, lda);
}

static double rnd(uint64_t *s)
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*s >> 11) / 9007199254740992.0;
}

/* |b - A x|_2 / bound for a HODLR solve, and the relative difference from
 * the dense LU's solution in *diff. */
static double solve_ratio(int n, double tol, double *diff, int *rmax)
{
    kernel k = {n};
    hodlr_t *h;
    double *d = malloc((size_t)n * sizeof(double)), *a = malloc((size_t)n * (size_t)n * sizeof(double));
    double *b = malloc((size_t)n * sizeof(double)), *x = malloc((size_t)n * sizeof(double));
    double *xd = malloc((size_t)n * sizeof(double));
    int *piv = malloc((size_t)n * sizeof(int)), i, j, info, nblocks = 0, m, one = 1;
    double gmax = 0, dmax = 0, afro = 0, xn = 0, rn = 0, dn = 0, bound;
    uint64_t s = 12345;
    char nn = 'N';
    assert_non_null(d);
    assert_non_null(a);
    for (i = 0; i < n; i++) {
        d[i] = -50.0 * rnd(&s);
        b[i] = rnd(&s) - 0.5;
        dmax = fmax(dmax, fabs(d[i]));
        gmax = fmax(gmax, g_entry(n, i, i));
    }
    for (j = 0; j < n; j++)
        for (i = 0; i < n; i++) {
            a[(size_t)(i) + (size_t)(j) * (size_t)(n)] = (i == j) - g_entry(n, i, j) * d[j];
            afro += a[(size_t)(i) + (size_t)(j) * (size_t)(n)] * a[(size_t)(i) + (size_t)(j) * (size_t)(n)];
        }
    h = hodlr_alloc(100, n, tol, get_shifted, &k, &info);   /* nodes 100.. */
    assert_non_null(h);
    assert_int_equal(info, 0);
    assert_int_equal(hodlr_factor(h, 1.0, d), 0);
    memcpy(x, b, (size_t)n * sizeof(double));
    hodlr_solve(h, x, 1, n);
    *rmax = hodlr_rank_max(h);
    for (i = 0; i < n; i++) {
        double ax = 0;
        for (j = 0; j < n; j++) ax += a[(size_t)(i) + (size_t)(j) * (size_t)(n)] * x[j];
        rn += (b[i] - ax) * (b[i] - ax);
        xn += x[i] * x[i];
    }
    for (m = n; m > HODLR_LEAF; m = (m + 1) / 2) nblocks = 2 * nblocks + 1;
    bound = (sqrt(2.0 * nblocks) * tol * gmax * dmax + 1e-12 * sqrt(afro)) * sqrt(xn);
    memcpy(xd, b, (size_t)n * sizeof(double));
    dgetrf_(&n, &n, a, &n, piv, &info);
    assert_int_equal(info, 0);
    dgetrs_(&nn, &n, &one, a, &n, piv, xd, &n, &info);
    for (i = 0; i < n; i++) dn += (x[i] - xd[i]) * (x[i] - xd[i]);
    *diff = sqrt(dn / xn);
    hodlr_free(h);
    free(d); free(a); free(b); free(x); free(xd); free(piv);
    return sqrt(rn) / bound;
}

static void test_hodlr_solve(void **state)
{
    /* 3000: the top block, 1500^2 entries, is read by panels */
    static const int ns[] = {1500, 1500, 777, 777, 3000};
    static const double tols[] = {1e-10, 1e-6, 1e-10, 1e-6, 1e-8};
    int a, rmax;
    double diff;
    (void)state;
    for (a = 0; a < 5; a++) {
        double ratio = solve_ratio(ns[a], tols[a], &diff, &rmax);
        print_message("n %d tol %g: residual/bound %.3g, diff from LU %.2e, rank max %d\n",
                      ns[a], tols[a], ratio, diff, rmax);
        assert_true(ratio <= 1.0);
        if (a == 0) assert_true(rmax <= 40);
    }
}

static void test_hodlr_leaf(void **state)
{
    const int n = 50;
    kernel k = {n};
    double d[50], x[50], b[50], r = 0, bn = 0;
    int i, j, info;
    hodlr_t *h;
    (void)state;
    for (i = 0; i < n; i++) {
        d[i] = -(double)(i % 7);
        b[i] = x[i] = sin(i + 1.0);
        bn += b[i] * b[i];
    }
    h = hodlr_alloc(100, n, 1e-8, get_shifted, &k, &info);
    assert_non_null(h);
    assert_int_equal(hodlr_rank_max(h), 0);
    assert_int_equal(hodlr_factor(h, 1.0, d), 0);
    hodlr_solve(h, x, 1, n);
    for (i = 0; i < n; i++) {
        double ax = x[i];
        for (j = 0; j < n; j++) ax -= g_entry(n, i, j) * d[j] * x[j];
        r += (b[i] - ax) * (b[i] - ax);
    }
    assert_true(sqrt(r / bn) <= 1e-13);
    /* e = 0 and d = 0 at node 5: a zero column in the first leaf */
    for (i = 0; i < n; i++) d[i] = -1.0;
    d[5] = 0;
    assert_true(hodlr_factor(h, 0.0, d) > 0);
    hodlr_free(h);
    assert_null(hodlr_alloc(0, 0, 1e-8, get_shifted, &k, &info));
    assert_int_equal(info, -2);
    assert_null(hodlr_alloc(0, 10, 0.0, get_shifted, &k, &info));
    assert_int_equal(info, -2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hodlr_solve),
        cmocka_unit_test(test_hodlr_leaf),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
