/* accuracy.c -- the settings an accuracy target chooses (see accuracy.h). */
#include "accuracy.h"

#include <math.h>

/* the relaxation modulus over E0 at time t */
static double accuracy_modulus(double t, int narm, const double *de, const double *tau)
{
    double e = 1.0;
    int k;
    for (k = 0; k < narm; k++) e += de[k] * exp(-t / tau[k]);
    return e;
}

double accuracy_zone(double mu_t, double r, double v, int narm, const double *de,
                     const double *tau)
{
    double zone0 = 0.37 * pow(mu_t, -1.5) * sqrt(r), lo = zone0, hi, mid;
    int it;
    if (!(v > 0) || narm == 0) return zone0;
    if (accuracy_modulus(zone0 / v, narm, de, tau) <= 1 + ACCURACY_ZONE_RELAXED) return zone0;
    /* f(z) = z - zone0 e(z/v) rises from below 0 at zone0 to above 0 at
     * zone0 e(0): bisection */
    hi = zone0 * accuracy_modulus(0.0, narm, de, tau);
    for (it = 0; it < 100 && hi - lo > 1e-6 * lo; it++) {
        mid = 0.5 * (lo + hi);
        if (mid - zone0 * accuracy_modulus(mid / v, narm, de, tau) < 0) lo = mid;
        else hi = mid;
    }
    return 0.5 * (lo + hi);
}

double accuracy_h(double rtol, double a, int adhesion, double zone, double per)
{
    double s = sqrt(rtol / 1e-2), h = s * a / 32;
    /* elements longer than eps/2 lose the force law's range: equilibria
     * go missing near the pull-off and at high mu_T, whatever RTOL */
    if (adhesion) h = fmin(fmin(h, s * fmin(1.0 / 3.0, zone / per)), ACCURACY_H_MAX);
    return h;
}

double accuracy_growth(double rtol)
{
    double g = 1 + 0.3 * pow(rtol / 1e-2, 2.0 / 3.0);
    return fmax(1.05, fmin(1.6, g));
}

double accuracy_dstep(double rtol, double h, double relax_len)
{
    double s = sqrt(rtol / 1e-2), ds = h;
    if (relax_len > 0) ds = fmin(h, fmax(2 * relax_len * s, 0.25 * h));
    return fmax(ds, h / 16);
}

double accuracy_wtol(double rtol)
{
    return rtol / 10;
}

double accuracy_cycle_tol(double rtol)
{
    return ACCURACY_SHARE_CYCLES * rtol;
}

double accuracy_richardson(double p)
{
    return 1.0 / (pow(2.0, p) - 1.0);
}
