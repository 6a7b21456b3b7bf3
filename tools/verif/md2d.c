/* md2d.c -- oracle for the verification studies: the 2D (line-contact)
 * Maugis-Dugdale model (Baney & Hui 1997; Johnson & Greenwood 2008) in the
 * units of doc/theory.md sec. 1 (eps = 1, E0* = 1), plus the 2D JKR and rigid-LJ
 * references.  Dugdale stress s0 = sigma_max of the LJ law, range
 * h0 = w/s0 with w = dgamma:
 *   F(a) = pi a^2/(4R) - 2 s0 sqrt(c^2 - a^2)
 *   (a^2/(2R)) [m sqrt(m^2-1) - acosh m]
 *     + (4 s0 a/pi) [sqrt(m^2-1) acosh m - m ln m] = w/s0,   m = c/a.
 * Usage:
 *   md2d pulloff MU R      -> mu  lambda  F_md  a_md  c_md  F_jkr  F_rigLJ  F_rigMD
 *                             (forces as F_hat = F/(E0* R); a, c in eps)
 *   md2d curve MU R AMAX N -> a  c  F_hat (MD)  F_hat (2D JKR)
 *   md2d limits R          -> the check of the equations in the JKR and
 *                             rigid limits
 * Build: cc -O2 -o md2d md2d.c -lm
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static double R, W, S0;   /* radius, work of adhesion, Dugdale stress */

/* the Dugdale-zone equation, increasing in m */
static double md_eq(double a, double m)
{
    double q = sqrt(m * m - 1), ac = acosh(m);
    return a * a / (2 * R) * (m * q - ac) + 4 * S0 * a / M_PI * (q * ac - m * log(m)) - W / S0;
}

static double md_m(double a)
{
    double lo = 1, hi = 2;
    int k;
    while (md_eq(a, hi) < 0) { lo = hi; hi *= 2; }
    for (k = 0; k < 200; k++) {
        double mid = 0.5 * (lo + hi);
        if (md_eq(a, mid) < 0) lo = mid; else hi = mid;
        if (hi - lo < 1e-15 * hi) break;
    }
    return 0.5 * (lo + hi);
}

static double md_f(double a, double *c)
{
    double m = md_m(a);
    if (c) *c = m * a;
    return M_PI * a * a / (4 * R) - 2 * S0 * a * sqrt(m * m - 1);
}

/* a -> 0: c^2/(2R) + 4 s0 c ln2/pi = w/s0 */
static double md_f0(double *c)
{
    double b = 4 * S0 * log(2.0) / M_PI, cc;
    cc = (-b + sqrt(b * b + 4 * W / S0 / (2 * R))) / (2 / (2 * R));
    if (c) *c = cc;
    return -2 * S0 * cc;
}

/* minimum of F(a) over a >= 0 (scan on a log grid, then golden section) */
static double md_pulloff(double *amin, double *cmin)
{
    double best, ab = 0, a, lo, hi, x1, x2, f1, f2, gr = (sqrt(5.0) - 1) / 2;
    double ac = cbrt(2 * R * R * W / M_PI), c0;
    int k, kb = -1, n = 2000;
    best = md_f0(&c0);
    for (k = 0; k <= n; k++) {
        double f;
        a = ac * pow(10.0, -6 + 7.0 * k / n);
        f = md_f(a, NULL);
        if (f < best) { best = f; ab = a; kb = k; }
    }
    if (kb < 0) { *amin = 0; *cmin = c0; return best; }
    lo = ac * pow(10.0, -6 + 7.0 * (kb - 1) / n);
    hi = ac * pow(10.0, -6 + 7.0 * (kb + 1) / n);
    x1 = hi - gr * (hi - lo); x2 = lo + gr * (hi - lo);
    f1 = md_f(x1, NULL); f2 = md_f(x2, NULL);
    for (k = 0; k < 200 && hi - lo > 1e-13 * hi; k++) {
        if (f1 < f2) { hi = x2; x2 = x1; f2 = f1; x1 = hi - gr * (hi - lo); f1 = md_f(x1, NULL); }
        else { lo = x1; x1 = x2; f1 = f2; x2 = lo + gr * (hi - lo); f2 = md_f(x2, NULL); }
    }
    ab = 0.5 * (lo + hi);
    best = md_f(ab, cmin);
    *amin = ab;
    return best;
}

static void scene(double mu, double r)
{
    R = r;
    W = pow(mu, 1.5) / sqrt(r);              /* dgamma/(E0* eps) */
    S0 = 16 * W / (9 * sqrt(3.0));           /* sigma_max */
}

int main(int argc, char **argv)
{
    if (argc == 4 && !strcmp(argv[1], "pulloff")) {
        double mu = atof(argv[2]), a, c, f;
        scene(mu, atof(argv[3]));
        f = md_pulloff(&a, &c);
        printf("%.6g %.6g %.9e %.6g %.6g %.9e %.9e %.9e\n", mu, 16 / (9 * sqrt(3.0)) * mu,
               f / R, a, c, -0.75 * cbrt(M_PI * R) * pow(2 * W, 2.0 / 3) / R,
               -2.4661 * W * sqrt(R) / R, -2 * sqrt(2 * R * W * S0) / R);
        return 0;
    }
    if (argc == 6 && !strcmp(argv[1], "curve")) {
        double mu = atof(argv[2]), amax, c, f;
        int n, k;
        scene(mu, atof(argv[3]));
        amax = atof(argv[4]);
        n = atoi(argv[5]);
        for (k = 1; k <= n; k++) {
            double a = amax * k / n;
            f = md_f(a, &c);
            printf("%.9e %.9e %.9e %.9e\n", a, c, f / R,
                   (M_PI * a * a / (4 * R) - sqrt(2 * M_PI * W * a)) / R);
        }
        return 0;
    }
    if (argc == 3 && !strcmp(argv[1], "limits")) {
        /* JKR: s0 -> inf at fixed w (lambda -> inf); rigid: E* -> inf,
         * i.e. in these units w and s0 -> 0 at fixed h0 = w/s0. */
        double r = atof(argv[2]), k, a, c, f;
        printf("# JKR limit: s0 = K sigma_max at fixed w (mu_T = 1); F_md/F_jkr, a/a_c\n");
        for (k = 1; k <= 1e4; k *= 10) {   /* beyond, m - 1 ~ 1e-11: rounding */
            double fj, ac;
            scene(1.0, r);
            S0 *= k;
            f = md_pulloff(&a, &c);
            fj = -0.75 * cbrt(M_PI * R) * pow(2 * W, 2.0 / 3);
            ac = cbrt(2 * R * R * W / M_PI);
            printf("K %8.0e  F_md/F_jkr %.8f  a/a_c %.8f  (c-a)/a %.3e\n", k, f / fj, a / ac, c / a - 1);
        }
        printf("# rigid limit: mu_T -> 0; F_md / (-2 sqrt(2 R w s0)) (Dugdale on a rigid cylinder)\n");
        for (k = 1; k >= 1e-6; k /= 10) {
            scene(k, r);
            f = md_pulloff(&a, &c);
            printf("mu_T %8.0e  F_md/F_rigMD %.8f  a %.3e  c/sqrt(2 R h0) %.8f\n", k,
                   f / (-2 * sqrt(2 * R * W * S0)), a, c / sqrt(2 * R * W / S0));
        }
        return 0;
    }
    fprintf(stderr, "usage: md2d pulloff MU R | curve MU R AMAX N | limits R\n");
    return 2;
}
