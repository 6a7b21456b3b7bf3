/* test_fe.c -- band storage, element patch test, volumetric locking.
 *
 * Objectives and the errors measured when the tests were written:
 *  - band: symmetric and general band storage equal a dense matrix; their
 *    LAPACK solves have residuals at round-off (measured ~1e-15).
 *  - patch: a linear displacement field imposed on the boundary of a graded
 *    mesh is reproduced inside to round-off (measured ~1e-14), with and
 *    without B-bar, nu = 0.3 and 0.4999.
 *  - locking: surface load p0 cos(kx) on a deep layer (H = 2 wavelengths,
 *    half-space answer uy = -2 (1-nu^2) p0 cos(kx) / (E k)).  At
 *    nu = 0.4999 B-bar is within 0.3% (measured 0.020% at 32 elements per
 *    wavelength; 0.075% at nu = 0.3); plain Q4 locks: its amplitude is off
 *    by more than 30% (measured 62%).  Tolerances: about 4x the measured
 *    errors, far from the locked answer.
 *  - surface compliance: G by block propagation (surf.c) equals G from
 *    banded solves, column by column, on the graded mesh of a short
 *    sliding scene and of a nu = 0.4999 one, to 1e-12 of max |G|
 *    (measured 1.0e-15 and 1.2e-15).
 *  - compressed G (gtoe_build over surf.c's banded solves), against G by
 *    propagation on the gtoe scene: every entry, window product and
 *    all-rows product within 2 tol max|G| |x|_2 (4 tol by pieces over
 *    segments), tol 1e-10 (measured when written: see the printed lines);
 *    the form written and read back gives the same products bit for bit;
 *    a tolerance below round-off finds no factors (GTOE_NO_BUILD) and
 *    surf keeps G dense, equal to the propagation's: slower, never wrong.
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
#include "band.h"
#include "elem.h"
#include "mesh.h"
#include "deck.h"
#include "model.h"
#include "model_deck.h"
#include "surf.h"
#include "gtoe.h"
#include "gtoe_check.h"
#include "lapack.h"

/* Deterministic pseudo-random numbers in [-1, 1]. */
static double rnd(unsigned *s)
{
    *s = *s * 1103515245u + 12345u;
    return ((*s >> 8) & 0xffff) / 32767.5 - 1.0;
}

static void test_band_storage(void **state)
{
    enum { N = 40, KD = 5 };
    unsigned seed = 7;
    band_t *s = band_alloc(N, KD, 0), *g = band_alloc(N, KD, 1);
    double a[N * N], x[N], b[N], y[N], r, err = 0, d[N];
    int i, j;
    (void)state;
    assert_non_null(s);
    assert_non_null(g);
    memset(a, 0, sizeof a);
    for (j = 0; j < N; j++)
        for (i = j - KD < 0 ? 0 : j - KD; i <= j; i++) {
            double v = i == j ? 10.0 + rnd(&seed) : rnd(&seed);
            band_add(s, i, j, v);
            a[i + N * j] = a[j + N * i] = v;
        }
    {
        double *dense = band_to_dense(s);
        for (i = 0; i < N * N; i++) assert_true(dense[i] == a[i]);
        free(dense);
    }
    /* y = A x by dsbmv against the dense product */
    for (i = 0; i < N; i++) x[i] = rnd(&seed);
    band_mv(s, 1.0, x, 0.0, y);
    for (i = 0; i < N; i++) {
        r = 0;
        for (j = 0; j < N; j++) r += a[i + N * j] * x[j];
        assert_near(y[i], r, 1e-13);
        b[i] = r;
    }
    /* indefinite general copy A - 10.5 I, its product and its LU solve */
    for (i = 0; i < N; i++) d[i] = -10.5;
    assert_int_equal(band_sym_to_gen(g, s, 1.0, d), 0);
    band_mv(g, 1.0, x, 0.0, y);
    for (i = 0; i < N; i++) assert_near(y[i], b[i] - 10.5 * x[i], 1e-13);
    assert_int_equal(band_factor(g), 0);
    assert_int_equal(band_solve(g, y, 1), 0);
    for (i = 0; i < N; i++) err = fmax(err, fabs(y[i] - x[i]));
    assert_less(err, 1e-11);
    /* Cholesky solve of A x = b */
    assert_int_equal(band_factor(s), 0);
    assert_int_equal(band_solve(s, b, 1), 0);
    err = 0;
    for (i = 0; i < N; i++) err = fmax(err, fabs(b[i] - x[i]));
    assert_less(err, 1e-13);
    band_free(s);
    band_free(g);
}

/* The blocked solve (kd-by-kd blocks, level 3, read in place from the
 * band storage) equals dpbtrs, for n a multiple of kd and not (a last
 * block of 5 rows and of kd - 1), and for kd = 1; so does the solve on
 * x^T (band_solve_t), also for one or two right-hand sides and kd = 0. */
static void test_band_blocked(void **state)
{
    static const int cases[][3] = { { 60, 6, 9 }, { 61, 6, 5 }, { 37, 1, 4 }, { 50, 12, 33 },
                                     { 200, 65, 16 }, { 259, 65, 4 }, { 61, 6, 1 },
                                     { 131, 65, 2 }, { 40, 0, 3 } };
    unsigned seed = 11;
    size_t c;
    (void)state;
    for (c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        int n = cases[c][0], kd = cases[c][1], nrhs = cases[c][2], i, j;
        band_t *s = band_alloc(n, kd, 0);
        double *x = malloc((size_t)n * (size_t)nrhs * sizeof(double));
        double *y = malloc((size_t)n * (size_t)nrhs * sizeof(double)), err = 0, big = 0;
        double *xt = malloc((size_t)n * (size_t)nrhs * sizeof(double)), errt = 0;
        assert_non_null(s);
        assert_non_null(x);
        assert_non_null(y);
        assert_non_null(xt);
        for (j = 0; j < n; j++)
            for (i = j - kd < 0 ? 0 : j - kd; i <= j; i++)
                band_add(s, i, j, i == j ? 4.0 * kd + 1.0 + rnd(&seed) : rnd(&seed));
        assert_int_equal(band_factor(s), 0);
        for (i = 0; i < n * nrhs; i++) x[i] = y[i] = rnd(&seed);
        for (j = 0; j < nrhs; j++)
            for (i = 0; i < n; i++) xt[i * nrhs + j] = x[j * n + i];
        assert_int_equal(band_solve(s, x, nrhs), 0);
        assert_int_equal(band_solve_pbtrs(s, y, nrhs), 0);
        assert_int_equal(band_solve_t(s, xt, nrhs), 0);
        for (i = 0; i < n * nrhs; i++) {
            err = fmax(err, fabs(x[i] - y[i]));
            errt = fmax(errt, fabs(xt[(i % n) * nrhs + i / n] - y[i]));
            big = fmax(big, fabs(y[i]));
        }
        assert_true(err <= 1e-13 * big);
        assert_true(errt <= 1e-13 * big);
        free(xt);
        free(x);
        free(y);
        band_free(s);
    }
}

static void test_band_notspd(void **state)
{
    band_t *s = band_alloc(3, 1, 0);
    (void)state;
    band_add(s, 0, 0, 1.0);
    band_add(s, 0, 1, 2.0);
    band_add(s, 1, 1, 1.0);
    band_add(s, 2, 2, 1.0);
    assert_int_equal(band_factor(s), 2); /* INFO names the failing pivot */
    band_free(s);
}

/* G of the scene in deck text txt, all columns, by block propagation and
 * by banded solves: their largest difference over the largest |G|. */
static double prop_error(const char *txt)
{
    deck_t *d = malloc(sizeof *d);
    model_t *m;
    surf_t *a, *b;
    int *idx, j, ns;
    double err = 0, big = 0;
    char msg[MODEL_MSG] = "";
    assert_non_null(d);
    assert_int_equal(deck_read_mem("prop.deck", txt, strlen(txt), d, stderr), 0);
    m = model_alloc(d, NULL, stderr);
    assert_non_null(m);
    a = surf_alloc(m, NULL);
    b = surf_alloc(m, NULL);
    assert_non_null(a);
    assert_non_null(b);
    assert_int_equal(a->by_propagation, 1);     /* the meshes of these scenes allow it */
    b->by_propagation = 0;
    ns = a->ns;
    idx = malloc((size_t)ns * sizeof(int));
    assert_non_null(idx);
    for (j = 0; j < ns; j++) idx[j] = j;
    if (surf_need(a, idx, ns, msg) || surf_need(b, idx, ns, msg)) fail_msg("surf_need: %s", msg);
    for (j = 0; j < ns * ns; j++) {
        err = fmax(err, fabs(a->g[j] - b->g[j]));
        big = fmax(big, fabs(b->g[j]));
    }
    free(idx);
    surf_free(a);
    surf_free(b);
    model_free(m);
    free(d);
    return err / big;
}

static void test_surf_prop(void **state)
{
    static const char *const decks[] = {
        "TITLE     prop\nMATERIAL         0.1      0.49\nINDENTER       100.0\n"
        "ADHESION         1.0\nLOAD         -0.0047\nSLIDING         1.25      20.0         1\n"
        "MESH             1.0\nEND\n",
        "TITLE     prop\nMATERIAL         1.0    0.4999\nINDENTER        50.0\n"
        "LOAD            0.01\nMESH             0.5\nEND\n",
    };
    size_t c;
    (void)state;
    setenv("RECIP_GCACHE", "off", 1);
    for (c = 0; c < sizeof decks / sizeof decks[0]; c++) {
        double e = prop_error(decks[c]);
        printf("# G by propagation against banded solves (deck %zu): %.2e of max |G|\n", c, e);
        assert_true(e <= 1e-12);
    }
}

/* The mu_T = 6.08 scene of the G-compression tests. */
static const char gtoe_deck[] =
    "TITLE           gtoe\n"
    "MATERIAL         0.1      0.49\n"
    "INDENTER       100.0\n"
    "ADHESION        6.08       4.0\n"
    "LOAD           0.012\n"
    "SLIDING         1.25      40.0         1\n"
    "MESH            0.25\n"
    "END\n";

/* The model of gtoe_deck read into d, no G cache. */
static model_t *gtoe_model(deck_t *d)
{
    model_t *m;
    setenv("RECIP_GCACHE", "off", 1);
    assert_non_null(d);
    assert_int_equal(deck_read_mem("gtoe.deck", gtoe_deck, strlen(gtoe_deck), d, stderr), 0);
    m = model_alloc(d, NULL, stderr);
    assert_non_null(m);
    return m;
}

/* gtoe: a window's product by FFT (Toeplitz plus low rank) against dgemv
 * on the G of a sliding scene, one and two vectors, windows across the
 * fine zone; the error bound is gtoe.h's, tol max|G| |x|_2 (twice it: the
 * truncation and the range finder's remainder).  Then the same G with a
 * full-rank perturbation far above tol: every segment fails its check and
 * every product is handed back (1), never answered wrongly. */
static void test_gtoe(void **state)
{
    const double tol = 1e-11;
    deck_t *d = malloc(sizeof *d);
    model_t *m;
    surf_t *sf;
    gtoe_t *t;
    int *idx, j, ns, c, ntest = 0, nall = 0;
    double *x, *y, *y2, *z, *z2, gmax = 0, worst = 0, worst_all = 0;
    char msg[MODEL_MSG] = "";
    unsigned seed = 12345;
    (void)state;
    m = gtoe_model(d);
    sf = surf_alloc(m, NULL);
    assert_non_null(sf);
    ns = sf->ns;
    idx = malloc((size_t)ns * sizeof(int));
    x = malloc(6 * (size_t)ns * sizeof(double));
    assert_non_null(idx);
    assert_non_null(x);
    y = x + ns; y2 = y + ns; z = y2 + ns; z2 = z + ns;
    for (j = 0; j < ns; j++) idx[j] = j;
    t = gtoe_alloc(sf->ns, sf->g, sf->done, tol);
    assert_non_null(t);
    assert_int_equal(gtoe_mv(t, 0, 8, x, y, NULL, NULL), 1);   /* G not made yet */
    if (surf_need(sf, idx, ns, msg)) fail_msg("surf_need: %s", msg);
    for (j = 0; j < ns * ns; j++) gmax = fmax(gmax, fabs(sf->g[j]));
    for (c = 0; c < 40; c++) {
        const double one = 1, zero = 0;
        const int inc = 1;
        int n = 1 + (int)((ns / 3) * (0.5 + 0.5 * rnd(&seed))), i0, i;
        double x2n = 0, x2n2 = 0, e = 0;
        i0 = (int)((ns - n) * (0.5 + 0.5 * rnd(&seed)));
        for (i = 0; i < n; i++) {
            x[i] = rnd(&seed);
            x[ns + i] = rnd(&seed);
            x2n += x[i] * x[i];
            x2n2 += x[ns + i] * x[ns + i];
        }
        dgemv_("N", &n, &n, &one, sf->g + (size_t)i0 * (size_t)ns + (size_t)i0, &ns, x, &inc,
               &zero, z, &inc);
        dgemv_("N", &n, &n, &one, sf->g + (size_t)i0 * (size_t)ns + (size_t)i0, &ns, x + ns, &inc,
               &zero, z2, &inc);
        if (gtoe_mv(t, i0, n, x, y, (c & 1) ? x + ns : NULL, y2)) continue;
        ntest++;
        for (i = 0; i < n; i++) e = fmax(e, fabs(y[i] - z[i]) / (gmax * sqrt(x2n)));
        if (c & 1)
            for (i = 0; i < n; i++) e = fmax(e, fabs(y2[i] - z2[i]) / (gmax * sqrt(x2n2)));
        worst = fmax(worst, e);
        /* all rows: against dgemv on G's columns i0.. */
        dgemv_("N", &ns, &n, &one, sf->g + (size_t)i0 * (size_t)ns, &ns, x, &inc, &zero, z, &inc);
        if (!gtoe_mv_all(t, i0, n, x, y)) {
            nall++;
            for (e = 0, i = 0; i < ns; i++) e = fmax(e, fabs(y[i] - z[i]) / (gmax * sqrt(x2n)));
            worst_all = fmax(worst_all, e);
        }
    }
    printf("# gtoe on %d nodes: %d of 40 windows by FFT, worst error %.2e of max|G| |x|_2 "
           "(bound %.0e)\n", ns, ntest, worst, 2 * tol);
    printf("# all rows: %d of them by FFT and factors, worst error %.2e (bound %.0e)\n", nall,
           worst_all, 3 * tol);
    assert_true(ntest >= 30);            /* windows up to ns/3 fit a segment (len/4 apart) */
    assert_true(worst <= 2 * tol);
    assert_true(nall == ntest);
    assert_true(worst_all <= 3 * tol);   /* the segment's rows 2 tol, the others' 2 tol */
    t = gtoe_free(t);
    /* a full-rank remainder: every segment fails, every product is dgemv's */
    for (j = 0; j < ns * ns; j++) sf->g[j] += 1e-6 * gmax * rnd(&seed);
    t = gtoe_alloc(sf->ns, sf->g, sf->done, tol);
    assert_non_null(t);
    for (c = 0; c < 10; c++)
    {
        assert_int_equal(gtoe_mv(t, c * (ns / 20), ns / 4, x, y, NULL, NULL), 1);
        assert_int_equal(gtoe_mv_all(t, c * (ns / 20), ns / 4, x, y), 1);
    }
    {
        long nfft, nfft_all, nback;
        gtoe_stats(t, &nfft, &nfft_all, &nback);
        assert_int_equal(nfft + nfft_all, 0);
        assert_int_equal(nback, 20);
    }
    gtoe_free(t);
    free(idx);
    free(x);
    surf_free(sf);
    model_free(m);
    free(d);
}

static void test_gtoe_build(void **state)
{
    const double tol = 1e-10;
    deck_t *d = malloc(sizeof *d);
    model_t *m, *m2;
    surf_t *dense, *sf, *tiny, *back;
    const surf_opts so = { 1, tol }, so_tiny = { 1, 1e-18 };
    int *idx, j, ns;
    double gmax = 0, e, e_all;
    char msg[MODEL_MSG] = "";
    FILE *f;
    (void)state;
    m = gtoe_model(d);
    dense = surf_alloc(m, NULL);
    sf = surf_alloc(m, &so);
    assert_non_null(dense);
    assert_non_null(sf);
    ns = dense->ns;
    assert_true(sf->compressed && ns >= GTOE_BUILD_MIN);
    idx = malloc((size_t)ns * sizeof(int));
    assert_non_null(idx);
    for (j = 0; j < ns; j++) idx[j] = j;
    if (surf_need(dense, idx, ns, msg)) fail_msg("surf_need: %s", msg);
    for (j = 0; j < ns * ns; j++) gmax = fmax(gmax, fabs(dense->g[j]));
    if (surf_need_compressed(sf, msg)) fail_msg("surf_need_compressed: %s", msg);
    assert_true(sf->compressed && sf->cg && !sf->g);
    e = gtoe_check_form(sf->cg, ns, dense->g, gmax, &e_all);
    printf("# compressed G on %d nodes from %ld banded solves, %zu bytes (dense %zu): entries and "
           "windows %.2e, all rows %.2e of max|G| |x|_2 (bounds %.0e, %.0e)\n", ns, sf->ncol,
           gtoe_bytes(sf->cg), (size_t)ns * (size_t)ns * sizeof(double), e, e_all, 2 * tol, 4 * tol);
    assert_true(e <= 2 * tol);
    assert_true(e_all <= 4 * tol);
    /* the file format: written and read back, the same products bit for bit */
    f = tmpfile();
    assert_non_null(f);
    assert_int_equal(gtoe_write(sf->cg, f), 0);
    rewind(f);
    back = surf_alloc(m, &so);
    assert_non_null(back);
    back->cg = gtoe_read(ns, tol, f);
    assert_non_null(back->cg);
    rewind(f);
    assert_null(gtoe_read(ns, 2 * tol, f));            /* another tol: not this form */
    fclose(f);
    {
        double *x = calloc(3 * (size_t)ns, sizeof(double));
        assert_non_null(x);
        for (j = 0; j < ns; j++) x[j] = sin(0.1 * j);
        gtoe_cols(sf->cg, ns / 5, ns / 2, x, x + ns);
        gtoe_cols(back->cg, ns / 5, ns / 2, x, x + 2 * ns);
        assert_memory_equal(x + ns, x + 2 * ns, (size_t)ns * sizeof(double));
        free(x);
    }
    /* below round-off no factors exist: G stays dense, as by propagation
     * (a model of its own: the build released m's factor) */
    m2 = model_alloc(d, NULL, stderr);
    assert_non_null(m2);
    tiny = surf_alloc(m2, &so_tiny);
    assert_non_null(tiny);
    assert_int_equal(surf_need_compressed(tiny, msg), 0);
    assert_false(tiny->compressed);
    if (surf_need(tiny, idx, ns, msg)) fail_msg("surf_need after the fallback: %s", msg);
    assert_memory_equal(tiny->g, dense->g, (size_t)ns * (size_t)ns * sizeof(double));
    printf("# a tolerance of 1e-18: no factors (\"%.80s...\"), G dense as by propagation\n", msg);
    surf_free(tiny);
    model_free(m2);
    surf_free(back);
    surf_free(sf);
    surf_free(dense);
    free(idx);
    model_free(m);
    free(d);
}

/* Impose u = lin(x, y) on every boundary dof of an unconstrained K1 and
 * return the largest interior error over the largest |u|. */
static double patch_error(double nu, int bbar)
{
    mesh_t *m = mesh_alloc(-1.0, 1.0, 0.5, 7.0, 3.0, 1.4);
    band_t *k;
    double *u, *ue, *r, err = 0, umax = 0;
    int i, j, n;
    assert_non_null(m);
    n = m->ndof;
    memset(m->fixed, 0, (size_t)n);
    k = band_alloc(n, m->kd, 0);
    u = calloc((size_t)n, sizeof *u);
    ue = calloc((size_t)n, sizeof *ue);
    r = calloc((size_t)n, sizeof *r);
    assert_int_equal(elem_assemble(m, nu, bbar, k), 0);
    for (i = 0; i < m->nnx; i++)
        for (j = 0; j < m->nny; j++) {
            int nd = mesh_node(m, i, j);
            double x = m->x[i], y = m->y[j];
            ue[2 * nd] = 0.1 + 0.02 * x - 0.03 * y;
            ue[2 * nd + 1] = -0.2 + 0.05 * x + 0.01 * y;
            if (i == 0 || j == 0 || i == m->nnx - 1 || j == m->nny - 1) {
                u[2 * nd] = ue[2 * nd];
                u[2 * nd + 1] = ue[2 * nd + 1];
                m->fixed[2 * nd] = m->fixed[2 * nd + 1] = 1;
            }
        }
    band_mv(k, -1.0, u, 0.0, r);
    for (i = 0; i < n; i++)
        if (m->fixed[i]) {
            band_dirichlet(k, i);
            r[i] = band_get(k, i, i) * u[i];
        }
    assert_int_equal(band_factor(k), 0);
    assert_int_equal(band_solve(k, r, 1), 0);
    for (i = 0; i < n; i++) {
        err = fmax(err, fabs(r[i] - ue[i]));
        umax = fmax(umax, fabs(ue[i]));
    }
    band_free(k);
    free(u);
    free(ue);
    free(r);
    mesh_free(m);
    return err / umax;
}

static void test_patch(void **state)
{
    (void)state;
    assert_less(patch_error(0.3, 0), 1e-12);
    assert_less(patch_error(0.3, 1), 1e-12);
    assert_less(patch_error(0.4999, 0), 1e-10);
    assert_less(patch_error(0.4999, 1), 1e-10);
}

/* Surface load p0 cos(kx) over one wavelength (rollers on the sides are
 * its symmetry planes), depth 2 wavelengths; returns the relative error of
 * the surface amplitude against the half-space value. */
static double cosine_error(double nu, int bbar, int nel)
{
    const double lam = 1.0, kw = 2 * M_PI / lam, p0 = 1.0;
    mesh_t *m = mesh_alloc(-0.5 * lam, 0.5 * lam, lam / nel, lam, 2 * lam, 1.1);
    band_t *k = band_alloc(m->ndof, m->kd, 0);
    double *f = calloc((size_t)m->ndof, sizeof *f), amp, exact;
    int i;
    assert_int_equal(elem_assemble(m, nu, bbar, k), 0);
    /* consistent nodal forces of t_y = -p0 cos(kx) with linear shape functions */
    for (i = 0; i + 1 < m->nnx; i++) {
        double x0 = m->x[i], x1 = m->x[i + 1], he = x1 - x0;
        /* int N0 cos = [sin(k x) (x1 - x) / he] + ..., done by 8-point Gauss */
        static const double gx[4] = {0.1834346424956498, 0.5255324099163290,
                                     0.7966664774136267, 0.9602898564975363};
        static const double gw[4] = {0.3626837833783620, 0.3137066458778873,
                                     0.2223810344533745, 0.1012285362903763};
        int q, sgn;
        for (q = 0; q < 4; q++)
            for (sgn = -1; sgn <= 1; sgn += 2) {
                double t = 0.5 * (1 + sgn * gx[q]), x = x0 + t * he;
                double tr = -p0 * cos(kw * x) * gw[q] * 0.5 * he;
                f[mesh_sdof(m, i, 1)] += (1 - t) * tr;
                f[mesh_sdof(m, i + 1, 1)] += t * tr;
            }
    }
    assert_int_equal(band_factor(k), 0);
    assert_int_equal(band_solve(k, f, 1), 0);
    exact = -2 * (1 - nu * nu) * p0 / kw;   /* uy at x = 0, E = 1 */
    amp = f[mesh_sdof(m, (m->nnx - 1) / 2, 1)];
    band_free(k);
    free(f);
    mesh_free(m);
    return fabs(amp / exact - 1);
}

static void test_locking(void **state)
{
    double eb = cosine_error(0.4999, 1, 32), ep = cosine_error(0.4999, 0, 32);
    double e3 = cosine_error(0.3, 1, 32);
    (void)state;
    print_message("cosine load: nu=0.4999 B-bar err %.3e, plain err %.3e; "
                  "nu=0.3 B-bar err %.3e\n", eb, ep, e3);
    assert_less(eb, 3e-3);
    assert_less(e3, 3e-3);
    assert_less(0.3, ep);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_band_storage),
        cmocka_unit_test(test_band_blocked),
        cmocka_unit_test(test_band_notspd),
        cmocka_unit_test(test_surf_prop),
        cmocka_unit_test(test_gtoe),
        cmocka_unit_test(test_gtoe_build),
        cmocka_unit_test(test_patch),
        cmocka_unit_test(test_locking),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
