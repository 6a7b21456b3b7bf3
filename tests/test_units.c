/* test_units.c -- the leaf modules lj, visco, sol and newton against
 * answers made by hand.
 *
 * Objectives, tolerances, and the errors measured when the tests were
 * written (recip e6df995):
 *  - lj: the traction p(g) is -dphi/dg of the untapered potential below
 *    the taper (0.8 gc), p_LJ S(t) in it (S = 1 - 3t^2 + 2t^3, lj.h), and
 *    exactly 0 from the cutoff gc on; the tangent dp/dg is the derivative
 *    of p.  Both against central differences of step H = 1e-4: the
 *    tolerance is the remainder H^2/6 max|f'''| (f = phi or p; for the
 *    tapered law a Leibniz bound from bounds on the derivatives of p_LJ and
 *    S) plus the rounding 4 DBL_EPSILON max|f| / H, over gaps 0.85 ... 1.1
 *    gc (stencils across 0.8 gc or gc, where p'' jumps, left out), for
 *    gc = 5 and 10.  Measured: 0.993 (phi) and 0.989 (dp) of the bound, at
 *    g = 0.85 where the bound is nearly attained; it is rigorous.  Exact
 *    identities to 1e-15 of dg (measured 0 to 1.4e-17): phi(1) = -dg,
 *    p(1) = 0, the tensile peak -16 dg / (9 sqrt 3) at g = 3^(1/6), dp = 0
 *    there.  p and dp continuous at 0.8 gc and at gc (values 1e-9 either
 *    side agree within the derivative bounds times 2e-9).
 *  - visco: for a strain ramp u = u0 + r t from a relaxed state the arms
 *    are w_k(t) = dE_k tau_k r (1 - exp(-t/tau_k)), and after a hold from
 *    t1 w_k(t1) exp(-(t - t1)/tau_k).  The exponential integrator is exact
 *    for u linear over each step, so after any number of steps of any size
 *    (40 here, dt from 0.01 to 4 tau) only rounding separates the two: the
 *    tolerance is 1e-13 of max|w| (measured 3.3e-16 SLS, 2.4e-16 Prony).
 *    Also to rounding: the step's stress e u + h = E0 u + sum w_k (1e-14 of
 *    max|stress|, measured 1.6e-15), the surface force-space vectors z_k =
 *    w_k under unit stiffness (1e-13, measured 1.4e-15), both dissipation
 *    rates = sum k w_k^2 / (dE_k tau_k) of the closed form (1e-13 of the
 *    peak rate, measured 1.2e-15), the largest retardation time.  SLS and
 *    a 2-arm Prony (weights 0.3/0.7, tau 0.5 and 4); an elastic law has no
 *    arm and no state.  The packed state (visco_state_save/_restore) goes
 *    back bit for bit, q_k = u_old - w_k/dE_k exactly, and visco_energy is
 *    its sum 1/2 E0 u'K1 u + sum 1/2 w_k'K1 w_k/dE_k (FULL) and the same
 *    from the force-space twins (SURFACE) to 1e-15 absolute (values of
 *    order 1).
 *  - sol: the contact length with adhesion ({g < 1.2} between linear
 *    crossings: 2.9 by hand) and without (p^2 extrapolated to the edges:
 *    5.9 for a p^2 tent with edges -2.3 and 3.6; a lone loaded node counts
 *    one element); pmax; sol_alloc on a mesh; sol_copy.  To 1e-14.
 *  - newton: the SURFACE solvers on a tiny dense compliance G (5 or 7
 *    nodes, G_ij = 0.3 exp(-|i-j|/2), positive definite) in a hand-made
 *    model, surface cache and state (no FE mesh).  The root is chosen
 *    first, the displacement uy* (and delta*), then the history that
 *    balances it, h = G f(uy*) - e uy*.  LJ Newton from uy = 0 under
 *    displacement and force control reaches uy*, delta* within its own
 *    test EPSABS + EPSREL max|u| = 1.6e-9 (measured 1.4e-17 and 1.1e-14),
 *    in at most 8 iterations (quadratic: measured 5 and 6); MAXIT 1 gives
 *    NEWTON_MAXIT and a message, a stop asked for NEWTON_INTERRUPTED.
 *    The unilateral solver (an LCP with a positive definite matrix: one
 *    solution), started with every node active, finds the active set,
 *    pressures, gaps and delta to 1e-12 (a dense Cholesky; measured
 *    9e-17).
 *  - accel (Anderson, the cycle map's accelerator): on a linear map with a
 *    cycle map's spectrum at V_hat = 1e4, depth 3 with the automatic beta
 *    takes the error to 1e-5 of the first in 40 maps (measured 2.4e-6)
 *    where the plain map leaves 0.69 of it; the secant step is exact on
 *    one eigenvalue; a repeated pair is dropped; a save and load of the
 *    pairs gives the same next iterate bit for bit (test_accel).
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "accel.h"
#include "band.h"
#include "deck.h"
#include "lj.h"
#include "mesh.h"
#include "model.h"
#include "newton.h"
#include "path.h"
#include "sol.h"
#include "surf.h"
#include "visco.h"

/* ---------------------------------------------------------------------- */
/* lj                                                                      */

/* Bound on |d^k/dg^k (g^-9 - g^-3)| times c = 8 dg/3 at g (k = 0..3);
 * the bound decreases with g, so evaluated at the left end of a stencil
 * it holds over the stencil. */
static double lj_bound(double c, double g, int k)
{
    static const double a9[4] = { 1, 9, 90, 990 }, a3[4] = { 1, 3, 12, 60 };
    return c * (a9[k] * pow(g, -9.0 - k) + a3[k] * pow(g, -3.0 - k));
}

/* The same for the tapered law p_LJ S (Leibniz, |S'| <= 1.5/w, |S''| <=
 * 6/w^2, |S'''| = 12/w^3, w = 0.2 gc) where g is inside the taper. */
static double lj_bound_taper(double c, double g, double gc, int k)
{
    double w = 0.2 * gc, s1 = 1.5 / w, s2 = 6.0 / (w * w), s3 = 12.0 / (w * w * w);
    if (g + 1e-12 < 0.8 * gc) return lj_bound(c, g, k);
    if (k == 0) return lj_bound(c, g, 0);
    if (k == 1) return lj_bound(c, g, 1) + lj_bound(c, g, 0) * s1;
    if (k == 2) return lj_bound(c, g, 2) + 2 * lj_bound(c, g, 1) * s1 + lj_bound(c, g, 0) * s2;
    return lj_bound(c, g, 3) + 3 * lj_bound(c, g, 2) * s1 + 3 * lj_bound(c, g, 1) * s2 +
           lj_bound(c, g, 0) * s3;
}

static void test_lj_identities(void **state)
{
    const double dg = 0.1, gstar = pow(3.0, 1.0 / 6.0);
    double dp, p;
    (void)state;
    assert_near(lj_phi(dg, 1.0), -dg, 1e-15 * dg);
    assert_true(lj_p(dg, 1.0, 10.0, &dp) == 0.0);      /* g^-9 = g^-3 at 1 */
    p = lj_p(dg, gstar, 10.0, &dp);
    assert_near(p, -16.0 * dg / (9.0 * sqrt(3.0)), 1e-15 * dg);
    assert_near(dp, 0.0, 1e-15 * dg);
    assert_true(lj_p(dg, gstar, 10.0, NULL) == p);     /* dp may be NULL */
}

/* p against -dphi/dg below the taper, against p_LJ S in it, 0 beyond;
 * dp against central differences of p everywhere. */
static void test_lj_derivatives(void **state)
{
    static const double gcs[2] = { 5.0, 10.0 };
    const double dg = 0.1, c = 8.0 * dg / 3.0, H = 1e-4;
    double worst_phi = 0, worst_dp = 0;
    int ic;
    (void)state;
    for (ic = 0; ic < 2; ic++) {
        double gc = gcs[ic], g1 = 0.8 * gc, g;
        for (g = 0.85; g < 1.1 * gc; g *= 1.013) {
            double dp, p = lj_p(dg, g, gc, &dp), pl, pr, fd, tol, gl = g - H;
            if (fabs(g - g1) < 2 * H || fabs(g - gc) < 2 * H) continue;
            if (g >= gc) {
                assert_true(p == 0.0 && dp == 0.0);
                continue;
            }
            if (g < g1) {
                /* p = -dphi/dg: error H^2/6 |phi'''| = H^2/6 |p''| */
                fd = -(lj_phi(dg, g + H) - lj_phi(dg, g - H)) / (2 * H);
                tol = H * H / 6 * lj_bound(c, gl, 2) +
                      4 * DBL_EPSILON * lj_bound(c, gl, 0) / H;
                assert_near(p, fd, tol);
                worst_phi = fmax(worst_phi, fabs(p - fd) / tol);
            } else {
                double t = (g - g1) / (gc - g1), pu = c * (pow(g, -9.0) - pow(g, -3.0));
                assert_near(p, pu * (1 - t * t * (3 - 2 * t)), 1e-14 * lj_bound(c, g, 0));
            }
            pl = lj_p(dg, g - H, gc, NULL);
            pr = lj_p(dg, g + H, gc, NULL);
            fd = (pr - pl) / (2 * H);
            tol = H * H / 6 * lj_bound_taper(c, gl, gc, 3) +
                  4 * DBL_EPSILON * lj_bound(c, gl, 0) / H;
            assert_near(dp, fd, tol);
            worst_dp = fmax(worst_dp, fabs(dp - fd) / tol);
        }
    }
    /* measured when written: 0.993 and 0.989 of the bounds, at g = 0.85
     * where g^-12 dominates f''' and the bound is nearly attained (it is
     * the mean-value remainder: rigorous, no margin needed) */
    assert_true(worst_phi <= 1.0 && worst_dp <= 1.0);
}

/* p and dp continuous where the taper starts and at the cutoff. */
static void test_lj_continuity(void **state)
{
    const double dg = 0.1, c = 8.0 * dg / 3.0, gc = 5.0, g1 = 0.8 * gc, d = 1e-9;
    double dl, dr, pl, pr;
    (void)state;
    pl = lj_p(dg, g1 - d, gc, &dl);
    pr = lj_p(dg, g1 + d, gc, &dr);
    assert_near(pl, pr, 2 * d * lj_bound_taper(c, g1, gc, 1) + 1e-15 * c);
    assert_near(dl, dr, 2 * d * lj_bound_taper(c, g1, gc, 2) + 1e-15 * c);
    pl = lj_p(dg, gc - d, gc, &dl);
    assert_true(lj_p(dg, gc, gc, &dr) == 0.0 && dr == 0.0);
    assert_near(pl, 0.0, d * d * lj_bound_taper(c, gc - d, gc, 2));
    assert_near(dl, 0.0, d * lj_bound_taper(c, gc - d, gc, 2));
    assert_true(lj_p(dg, gc + 1.0, gc, &dr) == 0.0 && dr == 0.0);
}

/* lj_energy: the integral of p to the cutoff.  Against a composite
 * Simpson rule of 20000 panels over the taper (its error ~1e-16 relative:
 * h^4 p''''/180 with h = 4e-5 gc), against phi below the taper (exact
 * there but round-off), -dU/dg = p by central differences (H = 1e-5:
 * truncation H^2 p''/6, round-off 4 eps U/H), and U = 0 from the cutoff. */
static void test_lj_energy(void **state)
{
    const double dg = 0.3, c = 8.0 * dg / 3.0, gcs[2] = { 4.0, 10.0 }, H = 1e-5;
    int j, k;
    (void)state;
    for (j = 0; j < 2; j++) {
        const double gc = gcs[j], g1 = 0.8 * gc;
        const int np = 20000;
        double simpson = 0, hs = (gc - g1) / np;
        for (k = 0; k <= np; k++)
            simpson += (k == 0 || k == np ? 1 : k % 2 ? 4 : 2) * lj_p(dg, g1 + k * hs, gc, NULL);
        simpson *= hs / 3;
        assert_near(lj_energy(dg, g1, gc), simpson, 1e-13 * fabs(simpson) + 1e-18);
        assert_near(lj_energy(dg, 1.0, gc) - lj_energy(dg, 2.0, gc),
                    lj_phi(dg, 1.0) - lj_phi(dg, 2.0), 1e-14 * dg);
        assert_true(lj_energy(dg, gc, gc) == 0.0 && lj_energy(dg, gc + 1, gc) == 0.0);
        for (k = 0; k < 40; k++) {
            double g = 0.9 + (gc - 0.9) * (k + 0.5) / 40;
            double fd = -(lj_energy(dg, g + H, gc) - lj_energy(dg, g - H, gc)) / (2 * H);
            double tol = H * H / 6 * lj_bound_taper(c, g - H, gc, 2) +
                         4 * DBL_EPSILON * (fabs(lj_energy(dg, g - H, gc)) + c) / H;
            assert_near(fd, lj_p(dg, g, gc, NULL), tol);
        }
    }
}

/* ---------------------------------------------------------------------- */
/* visco                                                                   */

enum { VN = 3 };

/* The law of E0/Einf ratio and the arms (share, tau) of shares[0..narm-1]
 * and taus (narm 0: one SLS arm, tau 1). */
static visco_law visco_law_of(double ratio, int narm, const double *shares, const double *taus)
{
    visco_law law;
    int k;
    memset(&law, 0, sizeof law);
    law.e0 = 1 - 0.49 * 0.49;
    law.einf = law.e0 / ratio;
    law.narm = narm > 0 ? narm : 1;
    law.share[0] = law.tau[0] = 1.0;
    for (k = 0; k < narm; k++) {
        law.share[k] = shares[k];
        law.tau[k] = taus[k];
    }
    return law;
}

/* Ramp then hold at each node, through the FULL and the SURFACE storage,
 * against the closed form. */
static void visco_ramp(const visco_law *law)
{
    static const double r[VN] = { 0.2, -0.05, 1.0 }, u0[VN] = { 0.0, 0.3, -0.1 };
    static const double k1d[VN] = { 2.0, 3.0, 0.5 };   /* K1 of the FULL check */
    const double e0 = law->e0, einf = law->einf, t1 = 6.0;
    visco_t *vf = visco_alloc(law, VN, 0), *vs = visco_alloc(law, VN, 1);
    band_t *k1 = band_alloc(VN, 1, 0);
    double t = 0, u[VN], f[VN], h[VN], wx[VN * VISCO_MAXARM], work[VN], tmax = 0;
    double de[VISCO_MAXARM], tau[VISCO_MAXARM];
    double wmax = 0, err = 0, errz = 0, errs = 0, worst = 0, smax = 0, sigmax = 0;
    int i, k, step;
    assert_non_null(vf);
    assert_non_null(vs);
    assert_non_null(k1);
    for (i = 0; i < VN; i++) band_add(k1, i, i, k1d[i]);
    for (i = 0; i < VN; i++) f[i] = e0 * u0[i];
    visco_start(vf, u0, NULL);
    visco_start(vs, u0, f);
    assert_int_equal(visco_narm(vf), law->narm);
    for (k = 0; k < visco_narm(vf); k++) {
        visco_arm(vf, k, &de[k], &tau[k]);
        tmax = fmax(tmax, tau[k]);
    }
    assert_near(visco_retardation(vf), tmax * einf / e0, 1e-14 * tmax * einf / e0);
    for (step = 0; step < 40; step++) {
        /* steps of every size: dt/tau_k from 0.01 to 4, one ending at t1 */
        static const double dts[8] = { 0.01, 0.3, 1.7, 0.05, 4.0, 0.2, 0.7, 0.11 };
        double dt = dts[step % 8], tn, s1 = 0, s2 = 0, dref = 0, e;
        if (t < t1 && t + dt > t1) dt = t1 - t;
        tn = t + dt;
        for (i = 0; i < VN; i++) u[i] = u0[i] + r[i] * fmin(tn, t1);
        for (k = 0; k < visco_narm(vf); k++)
            for (i = 0; i < VN; i++) {
                double x = de[k] * tau[k] * r[i];
                x *= tn <= t1 ? -expm1(-tn / tau[k])
                              : -expm1(-t1 / tau[k]) * exp(-(tn - t1) / tau[k]);
                wx[k * VN + i] = x;
                wmax = fmax(wmax, fabs(x));
            }
        e = visco_coef(vf, dt);
        assert_true(visco_coef(vs, dt) == e);
        visco_history(vf, h);
        /* the step's equation: e u + h = E0 u + sum w_k (new) */
        for (i = 0; i < VN; i++) {
            double sig = e0 * u[i];
            for (k = 0; k < visco_narm(vf); k++) sig += wx[k * VN + i];
            err = fmax(err, fabs(e * u[i] + h[i] - sig));
            sigmax = fmax(sigmax, fabs(sig));
            f[i] = sig;                 /* unit stiffness: the nodal force */
        }
        visco_commit(vf, u, NULL);
        visco_commit(vs, u, f);
        for (k = 0; k < visco_narm(vf); k++)
            for (i = 0; i < VN; i++) {
                double w = wx[k * VN + i];
                worst = fmax(worst, fabs(visco_w(vf, k)[i] - w));
                worst = fmax(worst, fabs(visco_w(vs, k)[i] - w));
                errz = fmax(errz, fabs(visco_z(vs, k)[i] - w));
                s1 += k1d[i] * w * w / (de[k] * tau[k]);
                s2 += w * w / (de[k] * tau[k]);
            }
        /* (relative to the peak rate: after the hold w is rounding-sized) */
        smax = fmax(smax, fmax(s1, s2));
        dref = visco_dissipation(vf, k1, work);
        errs = fmax(errs, fabs(dref - s1));
        dref = visco_dissipation(vs, NULL, work);
        errs = fmax(errs, fabs(dref - s2));
        t = tn;
    }
    assert_true(t > t1 + 10);           /* the hold was reached and relaxed */
    assert_less(worst, 1e-13 * wmax);   /* measured 3.3e-16 (SLS), 2.4e-16 (Prony) of wmax */
    assert_less(err, 1e-14 * sigmax);   /* measured 1.6e-15 of sigmax */
    assert_less(errz, 1e-13 * wmax);    /* measured 7.8e-16 (SLS), 1.4e-15 (Prony) of wmax */
    assert_less(errs, 1e-13 * smax);    /* measured 7.5e-16 (SLS), 1.2e-15 (Prony) of smax */
    visco_free(vf);
    visco_free(vs);
    band_free(k1);
}

static void test_visco_sls(void **state)
{
    visco_law law = visco_law_of(0.1, 0, NULL, NULL);
    (void)state;
    visco_ramp(&law);
}

static void test_visco_prony(void **state)
{
    static const double shares[2] = { 0.3, 0.7 }, taus[2] = { 0.5, 4.0 };
    visco_law law = visco_law_of(0.1, 2, shares, taus);
    (void)state;
    visco_ramp(&law);
}

/* An elastic law has no arms: e = E0, no history, no dissipation, no
 * state to pack, its energy the caller's. */
static void test_visco_elastic(void **state)
{
    visco_law law = visco_law_of(1.0, 0, NULL, NULL);
    visco_t *v;
    double u[2] = { 1.0, 2.0 };
    (void)state;
    law.e0 = law.einf = 0.75;
    v = visco_alloc(&law, 2, 0);
    assert_non_null(v);
    assert_int_equal(visco_narm(v), 0);
    visco_start(v, u, NULL);
    assert_true(visco_coef(v, 0.5) == 0.75);
    assert_true(visco_dissipation(v, NULL, NULL) == 0.0);
    assert_true(visco_retardation(v) == 0.0);
    assert_int_equal(visco_state_len(v), 0);
    assert_true(visco_energy(v, NULL, u, 0.25, NULL) == 0.25);
    visco_free(v);
}

/* The packed state goes back bit for bit, q_k = u_old - w_k / dE_k, and
 * the stored energy against its sums: on a diagonal K1 (FULL storage)
 * 1/2 E0 u'K1 u + sum 1/2 w_k'K1 w_k / dE_k, and (SURFACE storage) the
 * same from the force-space twins. */
static void test_visco_state(void **state)
{
    static const double shares[2] = { 0.3, 0.7 }, taus[2] = { 0.5, 4.0 };
    static const double u0[VN] = { 0.0, 0.3, -0.1 }, u1[VN] = { 0.2, 0.1, 0.4 };
    static const double k1d[VN] = { 2.0, 3.0, 0.5 };
    visco_law law = visco_law_of(0.1, 2, shares, taus);
    visco_t *vf = visco_alloc(&law, VN, 0), *vs = visco_alloc(&law, VN, 1);
    band_t *k1 = band_alloc(VN, 1, 0);
    double f[VN], x[4 * 3 * VN], y[4 * 3 * VN], q[2 * VN], work[VN], de, e, ef = 0, es = 0;
    int i, k, nf, ns;
    (void)state;
    assert_non_null(vf);
    assert_non_null(vs);
    assert_non_null(k1);
    nf = visco_state_len(vf);
    ns = visco_state_len(vs);
    assert_int_equal(nf, 3 * VN);               /* w_1, w_2, u_old */
    assert_int_equal(ns, 6 * VN);               /* and z_1, z_2, zeta */
    for (i = 0; i < VN; i++) band_add(k1, i, i, k1d[i]);
    for (i = 0; i < VN; i++) f[i] = law.e0 * u0[i];
    visco_start(vf, u0, NULL);
    visco_start(vs, u0, f);
    e = visco_coef(vf, 0.7);
    visco_coef(vs, 0.7);
    for (i = 0; i < VN; i++) f[i] = e * u1[i];
    visco_commit(vf, u1, NULL);
    visco_commit(vs, u1, f);
    visco_state_save(vs, x);
    visco_q(vs, q);
    for (k = 0; k < 2; k++) {
        visco_arm(vs, k, &de, NULL);
        for (i = 0; i < VN; i++) assert_true(q[k * VN + i] == u1[i] - visco_w(vs, k)[i] / de);
    }
    assert_true(visco_qdist(vs, x, x) == 0.0);
    for (i = 0; i < ns; i++) y[i] = x[i];
    y[2 * VN] += 1e-3;                          /* u_old of node 0: q of both arms */
    assert_near(visco_qdist(vs, y, x), 1e-3, 1e-15);
    visco_start(vs, u0, f);                     /* another state */
    visco_state_restore(vs, x);
    visco_state_save(vs, y);
    assert_memory_equal(x, y, (size_t)ns * sizeof(double));
    for (i = 0; i < VN; i++) {
        ef += 0.5 * law.e0 * k1d[i] * u1[i] * u1[i];
        es += 0.5 * law.e0 * u1[i] * visco_zeta(vs)[i];
    }
    for (k = 0; k < 2; k++) {
        visco_arm(vf, k, &de, NULL);
        for (i = 0; i < VN; i++) {
            ef += 0.5 * k1d[i] * visco_w(vf, k)[i] * visco_w(vf, k)[i] / de;
            es += 0.5 * visco_z(vs, k)[i] * visco_w(vs, k)[i] / de;
        }
    }
    assert_near(visco_energy(vf, k1, u1, 1.0, work), 1.0 + ef, 1e-15);
    assert_near(visco_energy(vs, NULL, NULL, 1.0, NULL), 1.0 + es, 1e-15);
    visco_free(vf);
    visco_free(vs);
    band_free(k1);
}

/* ---------------------------------------------------------------------- */
/* sol                                                                     */

static void test_sol_length(void **state)
{
    double xs[11], trib[11], g[11], p[11], uy[11];
    sol_t s;
    int i;
    (void)state;
    memset(&s, 0, sizeof s);
    for (i = 0; i < 11; i++) { xs[i] = i - 5; trib[i] = 1; uy[i] = 0; }
    s.ns = 7; s.xs = xs; s.trib = trib; s.g = g; s.p = p; s.uy = uy;
    /* with adhesion: g = 2 1.5 1 0.8 1 1.4 2 at x = -5..1, level 1.2
     * crossed at -5 + 1.6 (t = 0.2/0.5 from node 2) and -5 + 4.5 */
    {
        static const double gv[7] = { 2, 1.5, 1, 0.8, 1, 1.4, 2 };
        for (i = 0; i < 7; i++) { g[i] = gv[i]; p[i] = 0; }
    }
    assert_near(sol_contact_length(&s, 1), 2.9, 1e-14);
    for (i = 0; i < 7; i++) g[i] = 1.0;             /* all in contact */
    assert_near(sol_contact_length(&s, 1), 6.0, 1e-14);
    /* without adhesion: p^2 = min(x + 2.3, 3.6 - x) on x = -5..5, the
     * edges' linear extrapolation of p^2 is exact: L = 5.9 */
    s.ns = 11;
    for (i = 0; i < 11; i++) {
        double q = fmin(xs[i] + 2.3, 3.6 - xs[i]);
        p[i] = q > 0 ? sqrt(q) : 0.0;
        g[i] = 5.0;
    }
    assert_near(sol_contact_length(&s, 0), 5.9, 1e-14);
    assert_near(sol_pmax(&s), sqrt(2.6), 1e-15);         /* at x = 1 */
    /* a lone loaded node counts half an element each side; two runs add */
    for (i = 0; i < 11; i++) p[i] = 0;
    p[2] = 0.5;
    assert_near(sol_contact_length(&s, 0), 1.0, 1e-15);
    p[7] = 0.1;
    assert_near(sol_contact_length(&s, 0), 2.0, 1e-15);
    /* only tension: pmax 0 */
    for (i = 0; i < 11; i++) p[i] = -0.1 * i;
    assert_true(sol_pmax(&s) == 0.0);
}

static void test_sol_alloc_copy(void **state)
{
    mesh_t *me = mesh_alloc(-4.0, 4.0, 0.5, 40.0, 10.0, 1.3);
    model_t m;
    sol_t *a, *b;
    int i;
    (void)state;
    assert_non_null(me);
    memset(&m, 0, sizeof m);
    m.mesh = me;
    a = sol_alloc(&m, 1);
    b = sol_alloc(&m, 0);
    assert_non_null(a);
    assert_non_null(b);
    assert_int_equal(a->ns, me->fine_last - me->fine_first + 1);
    assert_ptr_equal(a->xs, me->x + me->fine_first);
    assert_near(a->xs[0], -4.0, 1e-12);
    assert_near(a->xs[a->ns - 1], 4.0, 1e-12);
    assert_non_null(a->u);
    assert_null(b->u);
    for (i = 0; i < a->ns; i++) {
        assert_true(a->uy[i] == 0 && a->g[i] == 0 && a->p[i] == 0);
        a->uy[i] = i; a->g[i] = 2 * i; a->p[i] = -i;
    }
    a->c = 1.5; a->delta = 0.25; a->fn = -3; a->iters = 7;
    sol_copy(b, a, me->ndof);
    for (i = 0; i < a->ns; i++)
        assert_true(b->uy[i] == i && b->g[i] == 2 * i && b->p[i] == -i);
    assert_true(b->c == 1.5 && b->delta == 0.25 && b->fn == -3 && b->iters == 7);
    sol_free(a);
    sol_free(b);
    mesh_free(me);
}

/* ---------------------------------------------------------------------- */
/* newton                                                                  */

enum { NMAX = 7 };

/* A hand-made scene of ns surface nodes at x = i - ns/2 (unit tributary
 * lengths), R = 100, the compliance G_ij = 0.3 exp(-|i-j|/2) in a surface
 * cache that holds every column (surf_need has nothing to compute). */
typedef struct {
    deck_t d;
    newton_opts opt;   /* the SOLVER card's defaults */
    mesh_t me;
    model_t m;
    surf_t sf;
    sol_t s;
    double g[NMAX * NMAX], *col[NMAX];
    float gf[NMAX * NMAX];
    char done[NMAX];
    double xs[NMAX], trib[NMAX], uy[NMAX], gap[NMAX], p[NMAX];
} scene;

static void scene_init(scene *z, int ns, int adhesion)
{
    int i, j;
    memset(z, 0, sizeof *z);
    deck_defaults(&z->d);
    path_opts_from_deck(&z->d, &z->opt);
    z->me.nnx = ns;
    z->me.nny = 1;
    z->me.ndof = 2 * ns;
    z->me.fine_first = 0;
    z->me.fine_last = ns - 1;
    z->m.mesh = &z->me;
    z->m.r = 100.0;
    z->m.adhesion = adhesion;
    z->m.dgamma = 0.1;          /* mu_T = 1 at R = 100 */
    z->m.cutoff = 5.0;
    for (j = 0; j < ns; j++) {
        for (i = 0; i < ns; i++) {
            z->g[i + j * ns] = 0.3 * exp(-0.5 * abs(i - j));
            z->gf[i + j * ns] = (float)z->g[i + j * ns];
        }
        z->col[j] = z->g + j * ns;
        z->done[j] = 1;
        z->xs[j] = j - ns / 2;
        z->trib[j] = 1.0;
    }
    z->sf.m = &z->m;
    z->sf.ns = ns;
    z->sf.g = z->g;
    z->sf.col = z->col;
    z->sf.g_single = z->gf;
    z->sf.done = z->done;
    z->sf.ncol = ns;
    z->sf.by_propagation = 1;
    z->sf.nrhs = 1;
    z->s.ns = ns;
    z->s.xs = z->xs;
    z->s.trib = z->trib;
    z->s.uy = z->uy;
    z->s.g = z->gap;
    z->s.p = z->p;
}

/* y = G x */
static void scene_gx(const scene *z, const double *x, double *y)
{
    int i, j, ns = z->s.ns;
    for (i = 0; i < ns; i++) {
        y[i] = 0;
        for (j = 0; j < ns; j++) y[i] += z->g[i + j * ns] * x[j];
    }
}

/* newton_opts.stop that always says stop. */
static int stop_now(void *arg) { (void)arg; return 1; }

/* LJ Newton from uy = 0 to the chosen root uy*, delta*. */
static void newton_lj_case(int force_ctl)
{
    static const double ustar[5] = { -0.02, -0.05, -0.08, -0.05, -0.02 };
    const double dstar = 0.15, e = 1.0;
    double f[5], gfs[5], h[5], target = 0, tol, umax = dstar, err = 0, dfdu = 0;
    char msg[NEWTON_MSG] = "";
    scene z;
    newton_work *w;
    int i, rc;
    scene_init(&z, 5, 1);
    for (i = 0; i < 5; i++) {
        double g = 1.0 + z.xs[i] * z.xs[i] / (2 * z.m.r) - dstar - ustar[i];
        double dp, p = lj_p(z.m.dgamma, g, z.m.cutoff, &dp);
        f[i] = -z.trib[i] * p;
        dfdu += z.trib[i] * fabs(dp);
        target += z.trib[i] * p;
        umax = fmax(umax, fabs(ustar[i]));
    }
    scene_gx(&z, f, gfs);
    for (i = 0; i < 5; i++) h[i] = gfs[i] - e * ustar[i];    /* e u* + h = G f(u*) */
    z.s.delta = force_ctl ? 0.05 : dstar;
    w = newton_alloc(&z.m, &z.sf, &z.opt);
    assert_non_null(w);
    rc = newton_lj_surface(w, e, h, force_ctl, target, 0.0, &z.s, msg);
    if (rc) fail_msg("newton_lj_surface returned %d: %s", rc, msg);
    /* the Newton test's tolerance: the last step was below it, and the
     * error after a quadratically converging step is far smaller */
    tol = z.opt.epsabs + z.opt.epsrel * umax;
    for (i = 0; i < 5; i++) err = fmax(err, fabs(z.uy[i] - ustar[i]));
    err = fmax(err, fabs(z.s.delta - dstar));
    assert_less(err, tol);              /* measured 1.4e-17 (disp.), 1.1e-14 (force); tol 1.6e-9 */
    /* F moves by sum trib |dp| per unit of u: measured 1.8e-15, 2.6e-13 */
    assert_near(z.s.fn, target, dfdu * tol);
    for (i = 0; i < 5; i++)
        assert_near(z.p[i], lj_p(z.m.dgamma, z.gap[i], z.m.cutoff, NULL), 1e-15);
    /* Newton's quadratic convergence with the exact tangent: measured 5
     * (disp.) and 6 (force) iterations from uy = 0; a tangent off by 50%
     * (a mutant of newton_lj_surface.c) converges linearly and takes 16 */
    assert_in_range(z.s.iters, 1, 8);
    /* one iteration from uy = 0 cannot converge */
    memset(z.uy, 0, sizeof z.uy);
    z.s.delta = force_ctl ? 0.05 : dstar;
    z.opt.maxit = 1;
    newton_free(w);
    w = newton_alloc(&z.m, &z.sf, &z.opt);
    assert_non_null(w);
    rc = newton_lj_surface(w, e, h, force_ctl, target, 0.0, &z.s, msg);
    assert_int_equal(rc, NEWTON_MAXIT);
    assert_true(strlen(msg) > 0);
    /* a stop asked for: its own status before the first iteration */
    z.opt.stop = stop_now;
    newton_free(w);
    w = newton_alloc(&z.m, &z.sf, &z.opt);
    assert_non_null(w);
    msg[0] = '\0';
    rc = newton_lj_surface(w, e, h, force_ctl, target, 0.0, &z.s, msg);
    assert_int_equal(rc, NEWTON_INTERRUPTED);
    assert_non_null(strstr(msg, "interrupted"));
    newton_free(w);
}

static void test_newton_lj_disp(void **state) { (void)state; newton_lj_case(0); }
static void test_newton_lj_force(void **state) { (void)state; newton_lj_case(1); }

/* Unilateral contact: nodes 2..4 of 7 in contact with p* = 0.02 0.05
 * 0.02, the others open by 0.03 .. 0.05; the solver starts with every
 * node active and must release the open ones. */
static void newton_unilateral_case(int force_ctl)
{
    static const double pstar[7] = { 0, 0, 0.02, 0.05, 0.02, 0, 0 };
    static const double open[7] = { 0.05, 0.03, 0, 0, 0, 0.04, 0.05 };
    const double dstar = 0.1, e = 0.8;
    double f[7], gfs[7], h[7], ustar[7], target = 0, err = 0;
    char msg[NEWTON_MSG] = "";
    scene z;
    newton_work *w;
    int i, rc;
    scene_init(&z, 7, 0);
    for (i = 0; i < 7; i++) {
        ustar[i] = z.xs[i] * z.xs[i] / (2 * z.m.r) - dstar - open[i];
        f[i] = -z.trib[i] * pstar[i];
        target += z.trib[i] * pstar[i];
    }
    scene_gx(&z, f, gfs);
    for (i = 0; i < 7; i++) h[i] = gfs[i] - e * ustar[i];
    for (i = 0; i < 7; i++) z.p[i] = 1.0;          /* all active at the start */
    z.s.delta = force_ctl ? 0.0 : dstar;
    w = newton_alloc(&z.m, &z.sf, &z.opt);
    assert_non_null(w);
    rc = newton_unilateral_surface(w, e, h, force_ctl, target, &z.s, msg);
    if (rc) fail_msg("newton_unilateral_surface returned %d: %s", rc, msg);
    for (i = 0; i < 7; i++) {
        err = fmax(err, fabs(z.p[i] - pstar[i]));
        err = fmax(err, fabs(z.uy[i] - ustar[i]));
        err = fmax(err, fabs(z.gap[i] - open[i]));
        assert_true((z.p[i] > 0) == (pstar[i] > 0));   /* the active set */
    }
    err = fmax(err, fabs(z.s.delta - dstar));
    assert_less(err, 1e-12);            /* measured 9.0e-17 (disp.), 7.6e-17 (force) */
    assert_near(z.s.fn, target, 1e-14);
    newton_free(w);
}

static void test_newton_unil_disp(void **state) { (void)state; newton_unilateral_case(0); }
static void test_newton_unil_force(void **state) { (void)state; newton_unilateral_case(1); }

/* accel: Anderson on a linear map x -> x* + J (x - x*), J diagonal with
 * the spectrum of a cycle map at high speed (rho = exp(-eps mu), eps =
 * 0.0012, mu from 1 to 10: creep to relaxation, V_hat = 1e4 on the Fig. 6a
 * scene; 40 modes spread evenly, a harder spectrum than the scene's),
 * the full state carrying a twin 3 x of the norm vector that the map
 * evolves by itself, as it does w_k and its force-space twin z_k.  Depth 3
 * with beta = 2 / (2 - rho_s - rho_f) reduces the error to 1e-5 of the
 * first in 40 maps (measured 2.4e-6; depth 6: 7e-9) where the plain map
 * leaves 0.69 of it; the twin follows to rounding.  Depth 1, beta 1 on J = rho I
 * is the secant step: exact after 2 maps (1e-10: rounding over 1 - rho).  The same pair twice
 * drops the ill-posed column and still gives a finite iterate; a save and
 * load of the pairs gives the same next iterate bit for bit. */
#define AN 40
static void accel_map(const double *rho, const double *x, double *g)
{
    int i;
    for (i = 0; i < AN; i++) {
        double xs = 1.0 + 0.01 * i;              /* the fixed point */
        g[i] = xs + rho[i] * (x[i] - xs);
        g[AN + i] = 3 * xs + rho[i] * (x[AN + i] - 3 * xs);   /* its own copy */
    }
}
static double accel_err(const double *x)
{
    double e = 0;
    int i;
    for (i = 0; i < AN; i++) e = fmax(e, fabs(x[i] - (1.0 + 0.01 * i)));
    return e;
}
static int accel_run(const double *rho, int m, double beta, int nmap, double *x, accel_t **keep)
{
    accel_t *a = accel_alloc(m, AN, 2 * AN, beta);
    double g[2 * AN], f[AN];
    int k, i;
    assert_non_null(a);
    for (k = 0; k < nmap; k++) {
        accel_map(rho, x, g);
        for (i = 0; i < AN; i++) f[i] = g[i] - x[i];
        accel_push(a, f, x, g);
        accel_next(a, x);
    }
    if (keep) *keep = a;
    else accel_free(a);
    return k;
}
static void test_accel(void **state)
{
    double rho[AN], x[2 * AN], y[2 * AN], e0, eps = 0.0012, rs, rf;
    int i;
    accel_t *a, *b;
    FILE *f;
    (void)state;
    for (i = 0; i < AN; i++) rho[i] = exp(-eps * (1 + 9.0 * i / (AN - 1)));
    rs = rho[0];
    rf = rho[AN - 1];
    for (i = 0; i < AN; i++) { x[i] = 0; x[AN + i] = 0; }
    e0 = accel_err(x);
    accel_run(rho, 3, 2 / (2 - rs - rf), 40, x, NULL);
    assert_true(accel_err(x) <= 1e-5 * e0);
    for (i = 0; i < AN; i++) assert_true(fabs(x[AN + i] - 3 * x[i]) <= 1e-10);
    /* the plain map */
    for (i = 0; i < 2 * AN; i++) x[i] = 0;
    {
        double g[2 * AN];
        int k;
        for (k = 0; k < 40; k++) { accel_map(rho, x, g); memcpy(x, g, sizeof g); }
    }
    assert_true(accel_err(x) >= 0.5 * e0);
    /* one eigenvalue: the secant step is exact */
    for (i = 0; i < AN; i++) rho[i] = 0.999;
    for (i = 0; i < 2 * AN; i++) x[i] = 0;
    accel_run(rho, 1, 1.0, 2, x, NULL);
    assert_true(accel_err(x) <= 1e-10);
    /* the same pair twice: the column dropped, the iterate finite */
    for (i = 0; i < 2 * AN; i++) x[i] = 0;
    a = accel_alloc(2, AN, 2 * AN, 1.0);
    assert_non_null(a);
    {
        double g[2 * AN], fv[AN];
        accel_map(rho, x, g);
        for (i = 0; i < AN; i++) fv[i] = g[i] - x[i];
        accel_push(a, fv, x, g);
        accel_push(a, fv, x, g);
        assert_int_equal(accel_next(a, y), 1);
        assert_true(a->drops >= 1);
        for (i = 0; i < 2 * AN; i++) assert_true(isfinite(y[i]) && y[i] == g[i]);
    }
    accel_free(a);
    /* checkpoint: save, load into a fresh workspace, the same next iterate */
    for (i = 0; i < AN; i++) rho[i] = exp(-eps * (1 + 9.0 * i / (AN - 1)));
    for (i = 0; i < 2 * AN; i++) x[i] = 0;
    accel_run(rho, 3, 2.0, 5, x, &a);
    b = accel_alloc(3, AN, 2 * AN, 2.0);
    assert_non_null(b);
    f = tmpfile();
    assert_non_null(f);
    assert_int_equal(accel_save(a, f), 0);
    rewind(f);
    assert_int_equal(accel_restore(b, f), 0);
    fclose(f);
    accel_next(a, x);
    accel_next(b, y);
    assert_memory_equal(x, y, sizeof x);
    accel_free(a);
    accel_free(b);
}


int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_lj_identities),
        cmocka_unit_test(test_lj_derivatives),
        cmocka_unit_test(test_lj_continuity),
        cmocka_unit_test(test_lj_energy),
        cmocka_unit_test(test_visco_sls),
        cmocka_unit_test(test_visco_prony),
        cmocka_unit_test(test_visco_elastic),
        cmocka_unit_test(test_visco_state),
        cmocka_unit_test(test_sol_length),
        cmocka_unit_test(test_sol_alloc_copy),
        cmocka_unit_test(test_newton_lj_disp),
        cmocka_unit_test(test_newton_lj_force),
        cmocka_unit_test(test_newton_unil_disp),
        cmocka_unit_test(test_newton_unil_force),
        cmocka_unit_test(test_accel),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
