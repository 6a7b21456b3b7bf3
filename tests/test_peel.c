/* test_peel.c -- the two scaffolds of G, peeled (src/gtoe_peel.c) and
 * nested (src/gtoe_hbs.c), against a dense G.
 *
 * Objectives, tolerances, and the errors measured when the test was
 * written:
 *  - G is the surface compliance of a half-plane on a uniform grid,
 *    G_ij = h (2 - log(|i-j| h + h/2)), h = 1/n, plus a smooth term of
 *    rank 3 that breaks the translation invariance as a finite substrate
 *    does; the products G X are dense dgemm, counted.  Each block is cut
 *    at bound = tol max G_ii, tol 1e-10 (gtoe_build asks for 1/16 of
 *    its segments' tol).  Errors are the largest over six x, four on
 *    every node and two on part of it, n = 777, 1500 and 3000.
 *  - Peeled: a row meets one block per level, so the product's error is
 *    at most nlev bound |x|_2 (measured: 0.0048-0.0135 of it).  The ranks
 *    stay bounded as n doubles: at most 40 (measured 17-21), and the
 *    products count grows by one level's columns per doubling, not with
 *    n: at most 2 GTOE_RANK_MAX more from 1500 to 3000 (measured: 322,
 *    388 and 462 products, 74 more).
 *  - Nested: the error is at most bound |x|_2, the form's own check
 *    (measured: 0.036-0.063 of it); ranks at most 60 (measured 27-35);
 *    the products are the same at all three n (measured: 164 each).  With
 *    a rough term of rank 40 added to G the ranks reach 74, the build
 *    draws more samples (measured: 260 products) and stays within the
 *    bound (0.045 of it).
 *  - A diagonal G has a nested form of rank 0, exact (to 1e-12).
 *  - gtoe_build on G with a rough term of rank 45 on the first quarter's
 *    rows and columns: the remainder's rank passes 40 (measured 50), so
 *    the sketches grow past the 48 columns an outside block's range takes
 *    first, and an outside block the rough term reaches needs the whole
 *    sketch (rank above 48, measured 63).  Entries and windows within
 *    2 tol max|G| |x|_2, all rows within 3 tol, as the build's own check
 *    (measured 1.41e-12 both, tol 1e-10).
 *  - A bound below round-off has no scaffold of either kind: NULL, info
 *    GTOE_NO_BUILD.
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
#include "gtoe_check.h"
#include "lapack.h"

typedef struct {
    int n;
    double *g;        /* [n * n] */
    long nprod;       /* vectors multiplied */
} dense_op;

static double rough(int f, int i)
{
    double v = sin(12.9898 * (i + 1) + 78.233 * f) * 43758.5453;
    return 2.0 * (v - floor(v)) - 1.0;
}

/* G_ij; wide adds a term of rank 40 on every block, sum_f r_f(i) r_f(j)
 * 1e-3 h with r_f rough (a hash of f and i in [-1, 1]), which needs more
 * samples than the nested form's first draw. */
static double g_entry(int n, int i, int j, int wide)
{
    const double h = 1.0 / n, xi = (i + 0.5) * h, xj = (j + 0.5) * h;
    double g = h * (2.0 - log(abs(i - j) * h + 0.5 * h)) +
               h * (0.3 * xi * xj + 0.2 * cos(xi) * cos(xj) + 0.1 * exp(-xi - xj));
    int f;
    for (f = 1; wide && f <= 40; f++) g += 1e-3 * h * rough(f, i) * rough(f, j);
    return g;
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

/* A scaffold of an n-node G at tol, peeled (hbs 0) or nested (hbs 1):
 * its error over nlev bound |x|_2 (peeled) or bound |x|_2 (nested), the
 * largest of six x: four on every node, one on nodes n/3..n/2+16 and one
 * on the first n/5, which the peeled product takes as zero elsewhere; its
 * largest rank and the products it took. */
static double scaffold_ratio(int n, double tol, int hbs, int wide, int *rmax, long *nprod)
{
    dense_op op = { n, malloc((size_t)n * (size_t)n * sizeof(double)), 0 };
    double *x = malloc(3 * (size_t)n * sizeof(double)), gmax = 0, worst = 0;
    gtoe_peel *h = NULL;
    gtoe_hbs *hb = NULL;
    uint64_t s = 2024;
    char msg[GTOE_MSG] = "";
    int i, j, k, info, nlev, ns = 0;
    assert_non_null(op.g);
    assert_non_null(x);
    for (j = 0; j < n; j++)
        for (i = 0; i < n; i++) op.g[(size_t)j * (size_t)n + (size_t)i] = g_entry(n, i, j, wide);
    for (i = 0; i < n; i++) gmax = fmax(gmax, op.g[(size_t)i * (size_t)n + (size_t)i]);
    if (hbs) {
        hb = gtoe_hbs_build(n, tol * gmax, dense_apply, &op, &info, msg);
        assert_non_null(hb);
        *rmax = gtoe_hbs_rank(hb, &nlev, &ns);
    } else {
        h = gtoe_peel_build(n, tol * gmax, dense_apply, &op, &info, msg);
        assert_non_null(h);
        *rmax = gtoe_peel_rank(h, &nlev);
    }
    *nprod = op.nprod;
    for (k = 0; k < 6; k++) {
        const int lo = k == 4 ? n / 3 : 0, hi = k == 4 ? n / 2 + 17 : k == 5 ? n / 5 : n;
        double x2 = 0, e = 0;
        for (i = 0; i < n; i++) { x[i] = i >= lo && i < hi ? rnd(&s) : 0; x2 += x[i] * x[i]; }
        dense_apply(&op, 1, x, x + n, msg);
        if (hbs) gtoe_hbs_apply(hb, 1, x, x + 2 * n, msg);
        else gtoe_peel_apply(h, 1, x, x + 2 * n, msg);
        for (i = 0; i < n; i++) e = fmax(e, fabs(x[2 * n + i] - x[n + i]));
        worst = fmax(worst, e / ((hbs ? 1 : nlev) * tol * gmax * sqrt(x2)));
    }
    printf("# %s n %d: %d levels, rank <= %d, %ld products, error %.3g of %sbound |x|_2\n",
           hbs ? "nested" : "peeled", n, nlev, *rmax, *nprod, worst, hbs ? "" : "nlev ");
    gtoe_peel_free(h);
    gtoe_hbs_free(hb);
    free(op.g);
    free(x);
    return worst;
}

/* A scaffold (hbs 0 peeled, 1 nested) of G at n = 777, 1500 and 3000,
 * each within its bound: its largest ranks r[] and products p[]. */
static void three_sizes(int hbs, int r[3], long p[3])
{
    const int n[3] = { 777, 1500, 3000 };
    int i;
    for (i = 0; i < 3; i++) assert_true(scaffold_ratio(n[i], 1e-10, hbs, 0, r + i, p + i) <= 1.0);
}

static void test_peel_products(void **state)
{
    int r[3];
    long p[3];
    (void)state;
    three_sizes(0, r, p);
    assert_true(r[0] <= 40 && r[1] <= 40 && r[2] <= 40);
    assert_true(p[2] - p[1] <= 2 * GTOE_RANK_MAX);
}

static void test_hbs_products(void **state)
{
    int r[3], r_wide;
    long p[3], p_wide;
    (void)state;
    three_sizes(1, r, p);
    assert_true(r[0] <= 60 && r[1] <= 60 && r[2] <= 60);
    assert_true(p[0] == p[2]);
    /* ranks 40 higher: more samples drawn, still within the bound */
    assert_true(scaffold_ratio(3000, 1e-10, 1, 1, &r_wide, &p_wide) <= 1.0);
    assert_true(p_wide > p[0]);
}

/* A diagonal G: no basis anywhere (every box above the leaves empty), the
 * nested form exact on the leaves' D. */
static void test_hbs_diagonal(void **state)
{
    const int n = 600;
    dense_op op = { n, calloc((size_t)n * (size_t)n, sizeof(double)), 0 };
    double *x = malloc(2 * (size_t)n * sizeof(double)), e = 0;
    char msg[GTOE_MSG] = "";
    gtoe_hbs *hb;
    int i, info = 0, nlev, s;
    (void)state;
    assert_non_null(op.g);
    assert_non_null(x);
    for (i = 0; i < n; i++) op.g[(size_t)i * (size_t)n + (size_t)i] = 1.0 + (double)i / n;
    hb = gtoe_hbs_build(n, 1e-10, dense_apply, &op, &info, msg);
    assert_non_null(hb);
    assert_int_equal(gtoe_hbs_rank(hb, &nlev, &s), 0);
    for (i = 0; i < n; i++) x[i] = cos(0.1 * i);
    assert_int_equal(gtoe_hbs_apply(hb, 1, x, x + n, msg), 0);
    for (i = 0; i < n; i++) e = fmax(e, fabs(x[n + i] - (1.0 + (double)i / n) * x[i]));
    printf("# nested, diagonal G: rank 0, error %.3g\n", e);
    assert_true(e <= 1e-12);
    gtoe_hbs_free(hb);
    free(op.g);
    free(x);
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
        for (i = 0; i < n; i++) op.g[(size_t)j * (size_t)n + (size_t)i] = g_entry(n, i, j, 0);
    assert_null(gtoe_peel_build(n, 1e-30, dense_apply, &op, &info, msg));
    assert_int_equal(info, GTOE_NO_BUILD);
    info = 0;
    assert_null(gtoe_hbs_build(n, 1e-30, dense_apply, &op, &info, msg));
    assert_int_equal(info, GTOE_NO_BUILD);
    free(op.g);
}

/* gtoe_build on a G whose first segment's remainder is of rank 40 or more
 * (a rough term of rank 45 on the first quarter's rows and columns): the
 * segments' sketches grow past GTOE_SKETCH_OUTSIDE columns, the outside
 * blocks then take their ranges from the first ones, and those that the
 * rough term reaches (rank 50 or more) from the whole sketch.  Entries,
 * windows and all rows within 2 tol max|G| |x|_2, as gtoe_build checks. */
static void test_build_wide(void **state)
{
    const int n = 3000, q = n / 4;
    const double tol = 1e-10;
    dense_op op = { n, malloc((size_t)n * (size_t)n * sizeof(double)), 0 };
    double gmax = 0, e, ea;
    char msg[GTOE_MSG] = "";
    gtoe_t *t;
    int i, j, k, f, info = 0, rr = 0, rout = 0;
    (void)state;
    assert_non_null(op.g);
    for (j = 0; j < n; j++)
        for (i = 0; i < n; i++) {
            double g = g_entry(n, i, j, 0);
            for (f = 1; i < q && j < q && f <= 45; f++) g += 1e-3 / n * rough(f, i) * rough(f, j);
            op.g[(size_t)j * (size_t)n + (size_t)i] = g;
        }
    for (i = 0; i < n; i++) gmax = fmax(gmax, fabs(op.g[(size_t)i * (size_t)n + (size_t)i]));
    t = gtoe_build(n, tol, dense_apply, &op, &info, msg);
    if (!t) fail_msg("gtoe_build: %d %s", info, msg);
    for (k = 0; k < t->nseg; k++) {
        rr = t->seg[k].remainder.rank > rr ? t->seg[k].remainder.rank : rr;
        rout = t->seg[k].before.rank > rout ? t->seg[k].before.rank : rout;
        rout = t->seg[k].after.rank > rout ? t->seg[k].after.rank : rout;
    }
    e = gtoe_check_form(t, n, op.g, gmax, &ea);
    printf("# built, rough first quarter: remainder rank <= %d, outside <= %d, %ld products; "
           "entries and windows %.2e, all rows %.2e of max|G| |x|_2 (bounds %.0e, %.0e)\n",
           rr, rout, op.nprod, e, ea, 2 * tol, 3 * tol);
    assert_true(rr > 40);      /* the sketch grew past 48 columns */
    assert_true(rout > 48);    /* an outside block from the whole sketch */
    assert_true(e <= 2 * tol);
    assert_true(ea <= 3 * tol);
    gtoe_free(t);
    free(op.g);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_peel_products),
        cmocka_unit_test(test_hbs_products),
        cmocka_unit_test(test_hbs_diagonal),
        cmocka_unit_test(test_peel_no_scaffold),
        cmocka_unit_test(test_build_wide),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
