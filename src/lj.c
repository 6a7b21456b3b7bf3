/* lj.c -- Lennard-Jones traction-gap law with a smooth cutoff (see lj.h). */
#include "lj.h"

double lj_p(double dg, double g, double gc, double *dp)
{
    double s = 1.0 / g, s3 = s * s * s, s9 = s3 * s3 * s3, c = 8.0 * dg / 3.0;
    double p = c * (s9 - s3), d = c * (-9.0 * s9 + 3.0 * s3) * s, g1 = 0.8 * gc;
    if (g >= gc) {
        p = d = 0.0;
    } else if (g > g1) {
        double w = gc - g1, t = (g - g1) / w, st = 1 - t * t * (3 - 2 * t);
        double dst = -6 * t * (1 - t) / w;
        d = d * st + p * dst;
        p *= st;
    }
    if (dp) *dp = d;
    return p;
}

double lj_phi(double dg, double g)
{
    double s2 = 1.0 / (g * g), s8 = s2 * s2 * s2 * s2;
    return 8.0 * dg / 3.0 * (0.125 * s8 - 0.5 * s2);
}

/* The integral of lj_p over [a, b] inside the taper, 8-point Gauss-Legendre
 * (the integrand is a polynomial times a smooth power law there: exact to
 * round-off for the taper's width of 0.2 gc). */
static double lj_taper_integral(double dg, double a, double b, double gc)
{
    static const double x[4] = { 0.1834346424956498, 0.5255324099163290,
                                 0.7966664774136267, 0.9602898564975363 };
    static const double w[4] = { 0.3626837833783620, 0.3137066458778873,
                                 0.2223810344533745, 0.1012285362903763 };
    double m = 0.5 * (a + b), h = 0.5 * (b - a), sum = 0;
    int k;
    for (k = 0; k < 4; k++)
        sum += w[k] * (lj_p(dg, m - h * x[k], gc, 0) + lj_p(dg, m + h * x[k], gc, 0));
    return h * sum;
}

double lj_energy(double dg, double g, double gc)
{
    double g1 = 0.8 * gc;
    if (g >= gc) return 0.0;
    if (g > g1) return lj_taper_integral(dg, g, gc, gc);
    /* p = -dphi/dg below the taper */
    return lj_phi(dg, g) - lj_phi(dg, g1) + lj_taper_integral(dg, g1, gc, gc);
}
