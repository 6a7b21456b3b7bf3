/* lj2d.c -- independent oracle for the adhesion studies: a rigid cylinder
 * with Lennard-Jones adhesion (Derjaguin approximation) on an elastic
 * HALF-SPACE in plane strain, units of doc/theory.md sec. 1 (eps = 1, E0* = 1).
 * It shares no code with recip and discretizes differently: the pressure
 * is piecewise constant on cells of width h (collocation at the cell
 * centres), the surface displacement comes from the exact 2D half-space
 * kernel integrated over each cell,
 *     u_up(x) = -(2/pi) int p(s) ln(L/|x - s|) ds,
 * L a reference length (the additive constant of 2D elasticity; it only
 * shifts delta).  The law is tapered to zero between 0.8 gc and the
 * cutoff gc by the same smooth step as recip's (doc/theory.md sec. 2).  Newton on all cell displacements, dense LU (LAPACK).
 *
 * The pull-off is found under force control: F is lowered from the
 * contact state until no equilibrium exists (the fold dF/da = 0), the load
 * step halved on each failure, down to a relative step of TOL.  Under
 * displacement control on a compliant 2D substrate the most tensile force
 * on retraction is the same fold value.
 *
 * Usage: lj2d MU R H GC [F1 F2 ...]
 *   prints "pulloff F_hat a_eps L_eps" (F_hat = F/(E0* R), L the measure
 *   of g < 1.2, a = L/2) then, for each F_hat given, "load F_hat L_eps"
 *   from the same path (loads above the start are reached by raising F).
 * Build: cc -O2 -o lj2d lj2d.c -llapack -lblas -lm
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

extern void dgetrf_(const int *, const int *, double *, const int *, int *, int *);
extern void dgetrs_(const char *, const int *, const int *, const double *,
                    const int *, const int *, double *, const int *, int *);

static int N;
static double H, R, DG, GC, *X, *K, *U, *Ut, *J, *Rv, DELTA, DELTAt;
static int *IP;

/* the LJ law times the smooth step of doc/theory.md sec. 2: 1 below
 * 0.8 GC, 1 - 3t^2 + 2t^3 over [0.8 GC, GC], 0 beyond (as recip) */
static double ljp(double g, double *dp)
{
    double s = 1 / g, s3 = s * s * s, s9 = s3 * s3 * s3, c = 8 * DG / 3;
    double p = c * (s9 - s3), d = c * (-9 * s9 + 3 * s3) * s, g0 = 0.8 * GC;
    if (g >= GC) { *dp = 0; return 0; }
    if (g > g0) {
        double t = (g - g0) / (GC - g0), st = 1 - t * t * (3 - 2 * t);
        d = d * st - p * 6 * t * (1 - t) / (GC - g0);
        p *= st;
    }
    *dp = d;
    return p;
}
static double gap(int i, const double *u, double d) { return 1 + X[i] * X[i] / (2 * R) - d - u[i]; }

/* int over [t0, t1] of ln|t| dt */
static double ilog(double t0, double t1)
{
    double a = t1 == 0 ? 0 : t1 * log(fabs(t1)) - t1, b = t0 == 0 ? 0 : t0 * log(fabs(t0)) - t0;
    return a - b;
}

static double force(const double *u, double d)
{
    double f = 0, dp;
    int i;
    for (i = 0; i < N; i++) f += H * ljp(gap(i, u, d), &dp);
    return f;
}

static double lcontact(const double *u, double d)
{
    double len = 0;
    int i;
    for (i = 0; i + 1 < N; i++) {
        double g0 = gap(i, u, d), g1 = gap(i + 1, u, d);
        int in0 = g0 < 1.2, in1 = g1 < 1.2;
        if (in0 && in1) len += H;
        else if (in0 || in1) len += H * (in0 ? (1.2 - g0) / (g1 - g0) : (1.2 - g1) / (g0 - g1));
    }
    return len;
}

/* Newton from (Ut, DELTAt): force control at F (fc = 1) or displacement
 * control at DELTAt, with a proximal term prox (u - uprev).  0 = converged. */
static int solve(int fc, double F, double prox, const double *uprev)
{
    int n = N + fc, it, i, k, info, one = 1;
    double *p = malloc(N * sizeof *p), *dp = malloc(N * sizeof *dp);
    for (it = 0; it < 60; it++) {
        double a = 1, du = 0, um = 0, fs = 0, fps = 0;
        for (k = 0; k < N; k++) { p[k] = ljp(gap(k, Ut, DELTAt), &dp[k]); fs += H * p[k]; fps += H * dp[k]; }
        for (i = 0; i < N; i++) {
            double kp = 0, s = 0;
            for (k = 0; k < N; k++) {
                double kik = K[(size_t)i * N + k];
                s += kik * H * p[k];
                kp += kik * H * dp[k];
                J[i + (size_t)k * n] = -kik * H * dp[k];
            }
            J[i + (size_t)i * n] += 1 + prox;
            Rv[i] = -((1 + prox) * Ut[i] - prox * (uprev ? uprev[i] : 0) + s);
            if (fc) J[i + (size_t)N * n] = -kp;
        }
        if (fc) {
            for (k = 0; k < N; k++) J[N + (size_t)k * n] = -H * dp[k];
            J[N + (size_t)N * n] = -fps;
            Rv[N] = -(fs - F);
        }
        dgetrf_(&n, &n, J, &n, IP, &info);
        if (info) break;
        dgetrs_("N", &n, &one, J, &n, IP, Rv, &n, &info);
        for (k = 0; k < N; k++) {
            double g = gap(k, Ut, DELTAt), dg = -Rv[k] - (fc ? Rv[N] : 0);
            if (dg < 0 && g + dg < 0.5 * g) a = fmin(a, 0.5 * g / -dg);
        }
        for (k = 0; k < N; k++) { Ut[k] += a * Rv[k]; du = fmax(du, fabs(a * Rv[k])); um = fmax(um, fabs(Ut[k])); }
        if (fc) { DELTAt += a * Rv[N]; du = fmax(du, fabs(a * Rv[N])); um = fmax(um, fabs(DELTAt)); }
        if (!isfinite(du)) break;
        if (a == 1 && du <= 1e-11 + 1e-9 * um) { free(p); free(dp); return 0; }
    }
    free(p); free(dp);
    return 1;
}

static void accept(void) { memcpy(U, Ut, N * sizeof *U); DELTA = DELTAt; }
static void reject(void) { memcpy(Ut, U, N * sizeof *U); DELTAt = DELTA; }

int main(int argc, char **argv)
{
    double mu, ac, a0, xmax, L, F, df, Fc, fjkr, *uprev;
    int i, k, nl;
    if (argc < 5) { fprintf(stderr, "usage: lj2d MU R H GC [F_hat ...]\n"); return 2; }
    mu = atof(argv[1]); R = atof(argv[2]); H = atof(argv[3]); GC = atof(argv[4]);
    DG = pow(mu, 1.5) / sqrt(R);
    ac = cbrt(2 * R * R * DG / M_PI);       /* 2D JKR at pull-off */
    a0 = cbrt(16.0) * ac;                   /* 2D JKR at F = 0 */
    fjkr = -0.75 * cbrt(M_PI * R) * pow(2 * DG, 2.0 / 3);
    nl = argc - 5;
    for (k = 0; k < nl; k++) {               /* room for the loads asked for */
        double f = atof(argv[5 + k]) * R, a = a0;
        while (M_PI * a * a / (4 * R) - sqrt(2 * M_PI * DG * a) < f) a *= 1.05;
        a0 = fmax(a0, a);
    }
    xmax = 1.1 * a0 + sqrt(2 * R * GC) + 2;
    N = 2 * (int)ceil(xmax / H);
    L = 2 * N * H;                          /* > half the interval: kernel positive definite */
    X = malloc(N * sizeof *X); U = calloc(N, sizeof *U); Ut = calloc(N, sizeof *Ut);
    uprev = malloc(N * sizeof *uprev);
    K = malloc((size_t)N * N * sizeof *K); J = malloc((size_t)(N + 1) * (N + 1) * sizeof *J);
    Rv = malloc((N + 1) * sizeof *Rv); IP = malloc((N + 1) * sizeof *IP);
    if (!K || !J) { fprintf(stderr, "lj2d: out of memory (N = %d)\n", N); return 1; }
    for (i = 0; i < N; i++) X[i] = (i - 0.5 * (N - 1)) * H;
    for (i = 0; i < N; i++)
        for (k = 0; k < N; k++) {
            double t0 = X[i] - X[k] - 0.5 * H, t1 = X[i] - X[k] + 0.5 * H;
            /* (1/h) int_cell ln(L/|x_i - s|) ds, times 2/pi */
            K[(size_t)i * N + k] = 2 / M_PI * (log(L) - (ilog(t0, t1)) / H);
        }
    /* into contact: displacement control at the Hertz-free approach delta = 0.5,
     * proximal steps first (a descent of the energy), then plain Newton */
    DELTA = DELTAt = 0.5;
    {
        double c = 10;
        int ok = 0;
        for (k = 0; k < 2000 && !ok; k++) {
            memcpy(uprev, U, N * sizeof *U);
            if (solve(0, 0, c, uprev)) { reject(); c *= 4; continue; }
            accept();
            if (!solve(0, 0, 0, NULL)) { accept(); ok = 1; break; }
            reject();
            c = fmax(c * 0.5, 1e-3);
        }
        if (!ok) { fprintf(stderr, "lj2d: no contact state at delta = 0.5\n"); return 1; }
    }
    /* force control: up to the largest load asked for, then down to the fold */
    F = force(U, DELTA);
    {
        double fmax = F;
        for (k = 0; k < nl; k++) fmax = fmax > atof(argv[5 + k]) * R ? fmax : atof(argv[5 + k]) * R;
        df = 0.02 * fabs(fjkr);
        while (F < fmax) {
            double fn = fmin(F + df, fmax);
            if (solve(1, fn, 0, NULL)) { reject(); df *= 0.5; if (df < 1e-9) return 1; continue; }
            accept(); F = fn;
        }
    }
    /* down: record L at the loads asked for on the way, then find the fold */
    {
        double *fl = malloc((nl + 1) * sizeof *fl), *ll = malloc((nl + 1) * sizeof *ll);
        for (k = 0; k < nl; k++) { fl[k] = atof(argv[5 + k]) * R; ll[k] = NAN; }
        for (k = 0; k < nl; k++) if (fabs(fl[k] - F) < 1e-14) ll[k] = lcontact(U, DELTA);
        df = 0.02 * fabs(fjkr);
        while (df > 1e-6 * fabs(fjkr)) {
            double fn = F - df, stop = fn;
            for (k = 0; k < nl; k++) if (fl[k] < F && fl[k] > stop) stop = fl[k];
            fn = stop;
            if (solve(1, fn, 0, NULL)) { reject(); df *= 0.5; continue; }
            accept(); F = fn;
            for (k = 0; k < nl; k++) if (fabs(fl[k] - F) < 1e-14) ll[k] = lcontact(U, DELTA);
            df *= 1.2;
            if (df > 0.02 * fabs(fjkr)) df = 0.02 * fabs(fjkr);
        }
        Fc = F;
        printf("pulloff %.9e %.6f %.6f  N %d  F/F_jkr %.6f\n", Fc / R, lcontact(U, DELTA) / 2,
               lcontact(U, DELTA), N, Fc / fjkr);
        for (k = 0; k < nl; k++) printf("load %.9e %.6f\n", fl[k] / R, ll[k]);
    }
    return 0;
}
