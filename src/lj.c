/* lj.c -- Lennard-Jones traction-gap law with a smooth cutoff (see lj.h). */
#include "lj.h"

#include <math.h>
#include <stddef.h>

double lj_p(double dgamma, double gap, double cutoff, double *dp)
{
    double s = 1.0 / gap, s3 = s * s * s, s9 = s3 * s3 * s3, c = 8.0 * dgamma / 3.0;
    double p = c * (s9 - s3), d = c * (-9.0 * s9 + 3.0 * s3) * s;
    const double taper = LJ_TAPER_START * cutoff;
    if (gap >= cutoff) {
        p = d = 0.0;
    } else if (gap > taper) {
        double w = cutoff - taper, t = (gap - taper) / w, st = 1 - t * t * (3 - 2 * t);
        double dst = -6 * t * (1 - t) / w;
        d = d * st + p * dst;
        p *= st;
    }
    if (dp) *dp = d;
    return p;
}

double lj_tail(double dgamma, double gap, double cutoff)
{
    double s = 1.0 / gap, s3 = s * s * s, s9 = s3 * s3 * s3;
    if (gap <= LJ_TAPER_START * cutoff) return 0.0;
    return 8.0 * dgamma / 3.0 * (s9 - s3) - lj_p(dgamma, gap, cutoff, NULL);
}

double lj_tail_far(double dgamma, double r, double delta, double x0)
{
    /* g = A + x^2/(2R), A = 1 - delta: the integral of g^-3 over x > x0 by
     * x = sqrt(2 R A) tan(t) when A > 0, else g ~ x^2/(2R) */
    double a = 1.0 - delta, c = -8.0 * dgamma / 3.0;
    if (a > 0) {
        double k = sqrt(2 * r * a), t0 = atan(x0 / k);
        /* the integral of cos^4 t dt from t0 to pi/2, times k / A^3 */
        double i4 = 3 * M_PI / 16 - (3 * t0 / 8 + sin(2 * t0) / 4 + sin(4 * t0) / 32);
        return c * k * i4 / (a * a * a);
    }
    return c * pow(2 * r, 3) / (5 * pow(x0, 5));
}

double lj_phi(double dgamma, double gap)
{
    double s2 = 1.0 / (gap * gap), s8 = s2 * s2 * s2 * s2;
    return 8.0 * dgamma / 3.0 * (0.125 * s8 - 0.5 * s2);
}

/* The integral of lj_p over [a, b] inside the taper, 8-point Gauss-Legendre
 * (the integrand is a polynomial times a smooth power law there: exact to
 * round-off for the taper's width of 0.2 gc). */
static double lj_taper_integral(double dgamma, double a, double b, double cutoff)
{
    static const double x[4] = { 0.1834346424956498, 0.5255324099163290,
                                 0.7966664774136267, 0.9602898564975363 };
    static const double w[4] = { 0.3626837833783620, 0.3137066458778873,
                                 0.2223810344533745, 0.1012285362903763 };
    double m = 0.5 * (a + b), h = 0.5 * (b - a), sum = 0;
    int k;
    for (k = 0; k < 4; k++)
        sum += w[k] * (lj_p(dgamma, m - h * x[k], cutoff, NULL) +
                       lj_p(dgamma, m + h * x[k], cutoff, NULL));
    return h * sum;
}

double lj_energy(double dgamma, double gap, double cutoff)
{
    const double taper = LJ_TAPER_START * cutoff;
    if (gap >= cutoff) return 0.0;
    if (gap > taper) return lj_taper_integral(dgamma, gap, cutoff, cutoff);
    /* p = -dphi/dg below the taper */
    return lj_phi(dgamma, gap) - lj_phi(dgamma, taper) +
           lj_taper_integral(dgamma, taper, cutoff, cutoff);
}
