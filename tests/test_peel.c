/* test_peel.c -- the peeled scaffold of G (src/gtoe_peel.c) against a
 * dense G.
 *
 * Objectives, tolerances, and the errors measured when the test was
 * written:
 *  - G is the surface compliance of a half-plane on a uniform grid,
 *    G_ij = h (2 - log(|i-j| h + h/2)), h = 1/n, plus a smooth term of
 *    rank 3 that breaks the translation invariance as a finite substrate
 *    does; the products G X are dense dgemm, counted.  Each block is cut
 *    at bound = tol max G_ii, tol 1e-10 (gtoe_build asks for 1/16 of
 *    its segments' tol); a row meets one block per level, so the product's error is
 *    at most nlev bound |x|_2 (measured: 0.0048-0.0135 of it, the largest
 *    over six x, four on every node and two on part of it, n = 777, 1500
 *    and 3000).
 *  - The ranks stay bounded as n doubles: at most 40 (measured 17-21),
 *    and the products count grows by one level's columns per doubling,
 *    not with n: at most 2 GTOE_RANK_MAX more from 1500 to 3000
 *    (measured: 322, 388 and 462 products, 74 more).
 *  - A bound below round-off has no scaffold: NULL, info GTOE_NO_BUILD.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "check.h"
#include "gtoe_impl.h"
#include "lapack.h"

typedef struct {
    int n;
    double *g;        /* [n * n] */
    long nprod;       /* vectors multiplied */
} dense_op;

static double g_entry(int n, int i, int j)
{
    const double h = 1.0 / n, xi = (i + 0.5) * h, xj = (j + 0.5) * h;
    return h * (2.0 - log(abs(i - j) * h + 0.5 * h)) +
           h * (0.3 * xi * xj + 0.2 * cos(xi) * cos(xj) + 0.1 * exp(-xi - xj));
}

static int dense_apply(void *arg, int p, const double *x, double *y, char *msg)
{
    dense_op *op = arg;
    const double one = 1.0, zero = 0.0;
    (void)msg;
    dgemm_("N", "N", &op->n, &p, &op->n, &one, op->g, &op->n, x, &op->n, &zero, y, &op->n);
    op->nprod += p;
    return 0;
}

static double rnd(uint64_t *s)
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*s >> 11) / 9007199254740992.0 - 0.5;
}

/* The scaffold of an n-node G at tol: its error over nlev bound |x|_2
 * (the largest of six x: four on every node, one on nodes n/3..n/2+16 and
 * one on the first n/5, which the product takes as zero elsewhere), its
 * largest rank and the products it took. */
static double peel_ratio(int n, double tol, int *rmax, long *nprod)
{
    dense_op op = { n, malloc((size_t)n * (size_t)n * sizeof(double)), 0 };
    double *x = malloc(3 * (size_t)n * sizeof(double)), gmax = 0, worst = 0;
    gtoe_peel *h;
    uint64_t s = 2024;
    char msg[GTOE_MSG] = "";
    int i, j, k, info, nlev;
    assert_non_null(op.g);
    assert_non_null(x);
    for (j = 0; j < n; j++)
        for (i = 0; i < n; i++) op.g[(size_t)j * (size_t)n + (size_t)i] = g_entry(n, i, j);
    for (i = 0; i < n; i++) gmax = fmax(gmax, op.g[(size_t)i * (size_t)n + (size_t)i]);
    h = gtoe_peel_build(n, tol * gmax, dense_apply, &op, &info, msg);
    assert_non_null(h);
    *rmax = gtoe_peel_rank(h, &nlev);
    *nprod = op.nprod;
    for (k = 0; k < 6; k++) {
        const int lo = k == 4 ? n / 3 : 0, hi = k == 4 ? n / 2 + 17 : k == 5 ? n / 5 : n;
        double x2 = 0, e = 0;
        for (i = 0; i < n; i++) { x[i] = i >= lo && i < hi ? rnd(&s) : 0; x2 += x[i] * x[i]; }
        dense_apply(&op, 1, x, x + n, msg);
        gtoe_peel_apply(h, 1, x, x + 2 * n, msg);
        for (i = 0; i < n; i++) e = fmax(e, fabs(x[2 * n + i] - x[n + i]));
        worst = fmax(worst, e / (nlev * tol * gmax * sqrt(x2)));
    }
    printf("# n %d: %d levels, rank <= %d, %ld products, error %.3g of nlev bound |x|_2\n", n,
           nlev, *rmax, *nprod, worst);
    gtoe_peel_free(h);
    free(op.g);
    free(x);
    return worst;
}

static void test_peel_products(void **state)
{
    int r777, r1500, r3000;
    long p777, p1500, p3000;
    (void)state;
    assert_true(peel_ratio(777, 1e-10, &r777, &p777) <= 1.0);
    assert_true(peel_ratio(1500, 1e-10, &r1500, &p1500) <= 1.0);
    assert_true(peel_ratio(3000, 1e-10, &r3000, &p3000) <= 1.0);
    assert_true(r777 <= 40 && r1500 <= 40 && r3000 <= 40);
    assert_true(p3000 - p1500 <= 2 * GTOE_RANK_MAX);
}

static void test_peel_no_scaffold(void **state)
{
    const int n = 600;
    dense_op op = { n, malloc((size_t)n * (size_t)n * sizeof(double)), 0 };
    char msg[GTOE_MSG] = "";
    int i, j, info = 0;
    (void)state;
    assert_non_null(op.g);
    for (j = 0; j < n; j++)
        for (i = 0; i < n; i++) op.g[(size_t)j * (size_t)n + (size_t)i] = g_entry(n, i, j);
    assert_null(gtoe_peel_build(n, 1e-30, dense_apply, &op, &info, msg));
    assert_int_equal(info, GTOE_NO_BUILD);
    free(op.g);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_peel_products),
        cmocka_unit_test(test_peel_no_scaffold),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
