/* test_prony.c -- prony.h's non-negative least squares, relaxation times
 * and shift factors against answers made by hand (the tool itself,
 * recip-prony, is tests/check_prony.sh's).
 *
 * Objectives and tolerances:
 *  - prony_nnls where the constraint binds: A = [1 0; 0 1; 1 1], b = (3,
 *    -1, 1): the unconstrained least squares is x = (8/3, -4/3), so the
 *    non-negative one has x2 = 0 and x1 = (a1 . b)/(a1 . a1) = 2, residual
 *    |(1, -1, -1)| = sqrt 3; and where it does not (b = A (1, 2): x = (1,
 *    2), residual 0).  To 1e-14 (a QR of a 3 x 2 matrix: rounding).  The
 *    Kuhn-Tucker conditions of a random 40 x 12 problem (a seeded
 *    generator): A^T (b - A x) <= 1e-12 |A| |b| on the free set and = 0
 *    (to 1e-12) on the positive one, x >= 0.
 *  - prony_times: the ends exactly 1/w_min and 1/w_max, ratios equal (to
 *    1e-14), one arm at the geometric mean.
 *  - prony_wlf: 0 at the reference, -c1 (t - tref)/(c2 + t - tref) by
 *    hand (17.44, 51.6: -8.72 at t = tref + 51.6), NAN where undefined;
 *    prony_arrhenius: 0 at the reference, negative above it.
 *  - prony_fit: an exact 2-arm series on its own times comes back to
 *    1e-12 (relative), residuals below 1e-12.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>

#include "prony.h"

#define NEAR(x, y, tol) assert_true(fabs((x) - (y)) <= (tol))

static void test_nnls_binding(void **state)
{
    /* column-major 3 x 2 */
    const double a[6] = { 1, 0, 1, 0, 1, 1 };
    const double b1[3] = { 3, -1, 1 }, b2[3] = { 1, 2, 3 };
    double x[2], r;
    (void)state;
    assert_int_equal(prony_nnls(3, 2, a, 3, b1, x, &r), 0);
    NEAR(x[0], 2.0, 1e-14);
    assert_true(x[1] == 0.0);
    NEAR(r, sqrt(3.0), 1e-14);
    assert_int_equal(prony_nnls(3, 2, a, 3, b2, x, &r), 0);
    NEAR(x[0], 1.0, 1e-14);
    NEAR(x[1], 2.0, 1e-14);
    NEAR(r, 0.0, 1e-14);
}

static void test_nnls_kkt(void **state)
{
    enum { M = 40, N = 12 };
    double a[M * N], b[M], x[N], r, res[M], an = 0, bn = 0;
    unsigned long s = 12345;
    int i, j;
    (void)state;
    for (i = 0; i < M * N; i++) {
        s = (16807 * s) % 2147483647UL;
        a[i] = (double)s / 2147483647.0 - 0.5;
        an += a[i] * a[i];
    }
    for (i = 0; i < M; i++) {
        s = (16807 * s) % 2147483647UL;
        b[i] = (double)s / 2147483647.0 - 0.5;
        bn += b[i] * b[i];
    }
    an = sqrt(an);
    bn = sqrt(bn);
    assert_int_equal(prony_nnls(M, N, a, M, b, x, &r), 0);
    for (i = 0; i < M; i++) {
        res[i] = b[i];
        for (j = 0; j < N; j++) res[i] -= a[j * M + i] * x[j];
    }
    for (j = 0; j < N; j++) {
        double g = 0;
        for (i = 0; i < M; i++) g += a[j * M + i] * res[i];
        assert_true(x[j] >= 0);
        if (x[j] > 0)
            assert_true(fabs(g) <= 1e-12 * an * bn);
        else
            assert_true(g <= 1e-12 * an * bn);
    }
}

static void test_times(void **state)
{
    double t[5], t1;
    int k;
    (void)state;
    prony_times(5, 0.01, 100, t);
    assert_true(t[0] == 100.0 && t[4] == 0.01);
    for (k = 1; k < 4; k++)
        NEAR(t[k] / t[k + 1], 10.0, 1e-13);
    prony_times(1, 0.01, 100, &t1);
    NEAR(t1, 1.0, 1e-14);
}

static void test_shifts(void **state)
{
    (void)state;
    assert_true(prony_wlf(40, 40, 17.44, 51.6) == 0.0);
    NEAR(prony_wlf(91.6, 40, 17.44, 51.6), -8.72, 1e-13);
    assert_true(isnan(prony_wlf(-20, 40, 17.44, 51.6)));
    assert_true(prony_arrhenius(25, 25, 1e5) == 0.0);
    assert_true(prony_arrhenius(60, 25, 1e5) < 0 && prony_arrhenius(0, 25, 1e5) > 0);
}

static void test_fit_exact(void **state)
{
    const double tau[2] = { 10, 0.1 }, e[2] = { 3e8, 1e7 };
    double w[30], e1[30], e2[30];
    prony_series s = { 2, 2e6, { 3e8, 1e7 }, { 10, 0.1 } };
    prony_resid r;
    int i;
    (void)state;
    for (i = 0; i < 30; i++) {
        w[i] = 0.1 * pow(10, i / 10.0);
        prony_moduli(&s, w[i], &e1[i], &e2[i]);
    }
    assert_int_equal(prony_fit(30, w, e1, e2, 2, tau, &s, &r), 0);
    NEAR(s.e0 / 2e6, 1.0, 1e-12);
    for (i = 0; i < 2; i++) NEAR(s.e[i] / e[i], 1.0, 1e-12);
    assert_true(r.rms < 1e-12 && r.max < 1e-12);
    assert_int_equal(prony_fit(30, w, e1, e2, 0, tau, &s, &r), -3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_nnls_binding),
        cmocka_unit_test(test_nnls_kkt),
        cmocka_unit_test(test_times),
        cmocka_unit_test(test_shifts),
        cmocka_unit_test(test_fit_exact),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
