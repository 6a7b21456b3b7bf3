/* gtoe_check.h -- a built compressed G against its dense G, for the unit
 * tests (test_fe, test_peel). */
#ifndef RECIP_GTOE_CHECK_H
#define RECIP_GTOE_CHECK_H

#include <math.h>
#include <stdlib.h>

#include "gtoe.h"
#include "lapack.h"

/* Deterministic pseudo-random numbers in [-1, 1]. */
static double gtoe_check_rnd(unsigned *s)
{
    *s = *s * 1103515245u + 12345u;
    return ((*s >> 8) & 0xffff) / 32767.5 - 1.0;
}

/* The largest error of the built form t of an ns-node G against the
 * dense g (ld ns) over max|G| |x|_2: its entries (every 7th column) and
 * the products of 24 random windows; *worst_all that of the windows'
 * columns on all rows. */
static double gtoe_check_form(gtoe_t *t, int ns, const double *g, double gmax, double *worst_all)
{
    const int inc = 1;
    const double one = 1, zero = 0;
    double *x = malloc(3 * (size_t)ns * sizeof(double)), *y = x + ns, *z = y + ns, e = 0;
    unsigned seed = 777;
    int i, j, c;
    assert_non_null(x);
    *worst_all = 0;
    for (j = 0; j < ns; j += 7) {
        assert_int_equal(gtoe_entries(t, 0, ns, j, 1, y, ns), 0);
        for (i = 0; i < ns; i++) e = fmax(e, fabs(y[i] - g[(size_t)j * (size_t)ns + (size_t)i]) / gmax);
    }
    for (c = 0; c < 24; c++) {
        int n = 1 + (int)((ns - 1) * (0.5 + 0.5 * gtoe_check_rnd(&seed))), i0, k;
        double x2 = 0, ew = 0, ea = 0;
        i0 = (int)((ns - n) * (0.5 + 0.5 * gtoe_check_rnd(&seed)));
        for (k = 0; k < n; k++) { x[k] = gtoe_check_rnd(&seed); x2 += x[k] * x[k]; }
        assert_int_equal(gtoe_mv(t, i0, n, x, y, NULL, NULL), 0);  /* built: never handed back */
        dgemv_("N", &n, &n, &one, g + (size_t)i0 * (size_t)ns + (size_t)i0, &ns, x, &inc, &zero, z, &inc);
        for (k = 0; k < n; k++) ew = fmax(ew, fabs(y[k] - z[k]));
        assert_int_equal(gtoe_cols(t, i0, n, x, y), 0);
        dgemv_("N", &ns, &n, &one, g + (size_t)i0 * (size_t)ns, &ns, x, &inc, &zero, z, &inc);
        for (k = 0; k < ns; k++) ea = fmax(ea, fabs(y[k] - z[k]));
        e = fmax(e, ew / (gmax * sqrt(x2)));
        *worst_all = fmax(*worst_all, ea / (gmax * sqrt(x2)));
    }
    free(x);
    return e;
}

#endif
