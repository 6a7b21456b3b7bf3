/* prony.h -- a Prony series (generalized Maxwell model) fitted to measured
 * dynamic moduli: the arms' moduli by non-negative least squares
 * (Lawson-Hanson, each subproblem by LAPACK's QR, dgels) at log-spaced
 * relaxation times, the shift factors of a master curve (WLF, Arrhenius)
 * and the model's moduli.  The tool is tools/recip-prony.c (doc/prony.md).
 *
 * The model: E(t) = E0 + sum_k E_k exp(-t/tau_k), so that at the angular
 * frequency w
 *     E'(w)  = E0 + sum_k E_k w^2 tau_k^2 / (1 + w^2 tau_k^2),
 *     E''(w) =      sum_k E_k w tau_k     / (1 + w^2 tau_k^2),
 * and Einf = E0 + sum_k E_k (the glassy modulus).
 */
#ifndef RECIP_PRONY_H
#define RECIP_PRONY_H

#define PRONY_MAXARM 64    /* a deck's PRONY or ARM cards (deck.h) */

typedef struct {
    int n;                       /* arms */
    double e0;                   /* relaxed modulus (>= 0) */
    double e[PRONY_MAXARM];      /* the arms' moduli (>= 0) */
    double tau[PRONY_MAXARM];    /* their relaxation times, s */
} prony_series;

/* The fit's relative residuals (E'fit - E')/E', (E''fit - E'')/E'' over
 * the points: the rms of both sets, of each, and the largest. */
typedef struct {
    double rms, rms1, rms2, max;
} prony_resid;

/* [out] e1, e2: E'(w) and E''(w) of s at the angular frequency w (rad/s). */
void prony_moduli(const prony_series *s, double w, double *e1, double *e2);

/* The n relaxation times spaced evenly on a log scale over [1/wmax,
 * 1/wmin] (n = 1: their geometric mean), into tau[n], longest first. */
void prony_times(int n, double wmin, double wmax, double *tau);

/* Non-negative least squares: x >= 0 minimizing |A x - b|_2, A m x n in
 * column-major order (lda >= m, m >= n), Lawson and Hanson's active set
 * method, each least-squares subproblem on the passive columns by dgels.
 * [in] a, b (left as they are); [out] x[n], *rnorm = |A x - b|_2.
 * Returns 0; -1 out of memory; -2 no convergence within 3n passes;
 * INFO > 0 of dgels (a passive set of dependent columns). */
int prony_nnls(int m, int n, const double *a, int lda, const double *b,
               double *x, double *rnorm);

/* Fit n arms at the times tau[n] to m points (w[i] rad/s, e1[i] = E' and
 * e2[i] = E'' > 0): E0 and E_k >= 0 minimizing the sum of the squared
 * relative residuals of E' and E'' (each decade of the data weighs the
 * same).  [out] *s (its times tau), *r.  Returns prony_nnls's status, or
 * -3 for a bad argument (n outside 1..PRONY_MAXARM, 2m < n + 1, a
 * modulus <= 0). */
int prony_fit(int m, const double *w, const double *e1, const double *e2, int n,
              const double *tau, prony_series *s, prony_resid *r);

/* log10 of the shift factor a_T that takes data at temperature t to the
 * reference tref (reduced frequency w a_T): WLF, -c1 (t - tref)/(c2 + t -
 * tref), c2 in the temperatures' unit (NAN where c2 + t - tref <= 0);
 * Arrhenius, ea/(R ln 10) (1/T - 1/Tref), ea in J/mol, t and tref in
 * degrees Celsius (T = t + 273.15 K). */
double prony_wlf(double t, double tref, double c1, double c2);
double prony_arrhenius(double t, double tref, double ea);

#endif
