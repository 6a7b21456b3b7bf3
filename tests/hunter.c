/* hunter.c -- independent oracle for steady frictionless sliding of a rigid
 * parabolic cylinder over a viscoelastic half-space (Hunter 1961, J. Appl.
 * Mech. 28, 611; doc/theory.md, steady sliding).  Standalone C99: no recip code.
 *
 * Units of doc/theory.md: eps = 1, tau = 1, E0* = 1.  Standard linear
 * solid with constant nu: J0 = 1/E0* = 1, Jinf = 1/Einf* = E0/Einf,
 * retardation time T = tau Einf/E0, relaxation length lam = V T.  In the
 * indenter's frame (motion towards +x) the downward surface deflection is
 *
 *   u(x) = Jinf w(x) + (J0 - Jinf) (1/lam) int_0^inf exp(-s/lam) w(x+s) ds,
 *   w(x) = -(2/pi) int p(t) ln|x - t| dt,
 *
 * and u = delta - x^2/(2R) on the contact [b1, b2], p >= 0, p(b1) = p(b2)
 * = 0, int p = F.  The s-integral of the log kernel is done in closed form:
 *
 *   (1/lam) int_0^inf exp(-s/lam) ln|d + s| ds = ln lam - Phi(d/lam),
 *   Phi(q) = exp(q) Ei(-q) - ln|q|     (continuous, Phi(0) = Euler's gamma)
 *
 * so that u(x) = -(2/pi) int p(t) k(x - t) dt with
 *   k(d) = Jinf ln|d| - (J0 - Jinf) Phi(d/lam)   (+ a constant, in delta).
 * Antiderivatives: int Phi = Phi - q ln|q| + q,
 *   int q Phi = (q-1) Phi + q ln|q| - q - (q^2/2) ln|q| + q^2/4.
 *
 * Discretization: p piecewise linear on N panels of a cosine-clustered grid
 * x_k = c - a cos(pi k/N) over [b1, b2] (fine at the edges, where p goes
 * like a square root), the panel integrals of k exact (closed forms) for
 * panels next to the collocation point and 8-point Gauss-Legendre for the
 * others (the kernel is analytic there); collocation at the N+1 nodes plus
 * int p = F gives p_0..p_N and delta for given edges.  The edges are found
 * by a damped Newton (finite-difference Jacobian, backtracking on |r|) on
 * p_0(b1,b2) = p_N(b1,b2) = 0, to 1e-9 L; a speed where it fails from the
 * last speed's edges is reached by continuation in log V.
 *
 * Outputs: the edges b1, b2 (from the indenter's axis), the contact length
 * L = b2 - b1, the friction coefficient mu = int p x dx / (R F) (the code's
 * -Ft_hat_steady/Fn_hat), the pressure centroid xc = mu R, the peak
 * pressure and where it is.
 *
 * Usage:
 *   hunter [-n N] [-p PROFILE] E0/EINF R/EPS FN_HAT V_HAT...
 *       one line per V_HAT (solved in the order given, each from the last
 *       solution): V_hat lam b1 b2 L mu xc pmax x_pmax delta newton_its
 *       -p: the pressure profile of the last V_HAT (x/eps p/E0*) into PROFILE
 *   hunter -t   self-test of Phi against quadrature (exit status 1 on failure)
 *
 * Build: cc -O2 -std=c99 -o hunter hunter.c -llapack -lblas -lm
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

extern void dgesv_(const int *n, const int *nrhs, double *a, const int *lda,
                   int *ipiv, double *b, const int *ldb, int *info);

static const double PI = 3.14159265358979323846;
static const double EULER = 0.57721566490153286061;

/* ------------------------------------------------------------------ */
/* Phi(q) = exp(q) Ei(-q) - ln|q|                                        */

static double xlogx(double q) { return q == 0 ? 0.0 : q * log(fabs(q)); }

/* exp(q) E1(q) for q > 1 by the continued fraction (modified Lentz) */
static double expe1_cf(double q)
{
    double b = q + 1, c = 1e300, d = 1 / b, h = d;
    int i;
    for (i = 1; i < 1000; i++) {
        double an = -(double)i * i, del;
        b += 2;
        d = 1 / (an * d + b);
        c = b + an / c;
        del = c * d;
        h *= del;
        if (fabs(del - 1) < 1e-16) break;
    }
    return h;
}

static double Phi(double q)
{
    if (q == 0) return EULER;
    if (fabs(q) <= 1) {
        /* Ei(-q) = gamma + ln|q| + sum (-q)^n/(n n!) */
        double s = 0, t = 1;
        int n;
        for (n = 1; n < 60; n++) {
            t *= -q / n;
            s += t / n;
            if (fabs(t) < 1e-18) break;
        }
        return exp(q) * (EULER + s) + expm1(q) * log(fabs(q));
    }
    if (q > 1) return -expe1_cf(q) - log(q);
    {
        double r = -q, e;   /* exp(-r) Ei(r), r > 1 */
        if (r <= 40) {
            double s = 0, t = 1;
            int n;
            for (n = 1; n < 400; n++) {
                t *= r / n;
                s += t / n;
                if (t < 1e-17 * s) break;
            }
            e = exp(-r) * (EULER + log(r) + s);
        } else {
            double s = 1, t = 1, tp = 1;
            int k;
            for (k = 1; k < 200; k++) {
                t *= k / r;
                if (t > tp || t < 1e-17) break;
                s += t;
                tp = t;
            }
            e = s / r;
        }
        return e - log(r);
    }
}

static double P1(double q) { return Phi(q) - xlogx(q) + q; }
static double P2(double q)
{
    return (q - 1) * Phi(q) + xlogx(q) - q - 0.5 * q * xlogx(q) + 0.25 * q * q;
}
static double L1(double d) { return xlogx(d) - d; }
static double L2(double d) { return 0.5 * d * xlogx(d) - 0.25 * d * d; }

/* ------------------------------------------------------------------ */
/* the problem                                                           */

typedef struct {
    double jinf, j0, lam, r, f;   /* lam = 0: relaxed, lam = inf: glassy */
    int n;
    double *x, *a, *rhs, *p;      /* nodes, matrix, right side, solution */
    double *t;                    /* the grid on [-1, 1]: x = c + a t */
    unsigned char *exact;         /* per panel: viscous part in closed form */
    int *ipiv;
    double delta;
} hunter_t;

static const double GX[8] = {0.01985507175123188, 0.10166676129318664,
    0.23723379504183550, 0.40828267875217510, 0.59171732124782490,
    0.76276620495816450, 0.89833323870681336, 0.98014492824876812};
static const double GW[8] = {0.05061426814518813, 0.11119051722668724,
    0.15685332293894364, 0.18134189168918099, 0.18134189168918099,
    0.15685332293894364, 0.11119051722668724, 0.05061426814518813};

static double kern(const hunter_t *h, double d)
{
    double k = h->jinf * log(fabs(d));
    if (h->lam == 0) return h->j0 * log(fabs(d));
    if (isinf(h->lam)) return k;
    return k - (h->j0 - h->jinf) * Phi(d / h->lam);
}

/* The quadrature rule of a panel must not change while Newton moves the
 * edges: a switch between two rules that agree to 1e-8 makes the residual
 * jump by that much, and Newton then bounces across the jump (whether it
 * stops depended on the BLAS kernel's last bits).  So the near/far choice is
 * made on the normalized grid t (scale-free: the grid is affine in the
 * edges), and the closed-form/Gauss choice of the viscous part is frozen in
 * h->exact by hunter_rules for a whole edge iteration. */

/* h->exact[j] for the half-width a */
static void hunter_rules(hunter_t *h, double a)
{
    int j;
    for (j = 0; j < h->n; j++)
        h->exact[j] = (unsigned char)(h->lam < 1e3 * a * (h->t[j + 1] - h->t[j]));
}

/* int over panel j of the two hat functions against k(x_i - t):
 * *ia for the one that is 1 at x_j, *ib for the one that is 1 at x_j+1. */
static void panel(const hunter_t *h, int i, int j, double *ia, double *ib)
{
    double x = h->x[i], ta = h->x[j], tb = h->x[j + 1];
    double len = tb - ta, da = x - ta, db = x - tb, sa = 0, sb = 0;
    double tl = h->t[j + 1] - h->t[j];
    double tmin = fmin(fabs(h->t[i] - h->t[j]), fabs(h->t[i] - h->t[j + 1]));
    int g;
    if (tmin >= 2 * tl) {            /* analytic kernel on the panel */
        for (g = 0; g < 8; g++) {
            double k = kern(h, x - (ta + GX[g] * len)) * GW[g] * len;
            sa += (1 - GX[g]) * k;
            sb += GX[g] * k;
        }
        *ia = sa;
        *ib = sb;
        return;
    }
    {
        /* log part in closed form: I0 = int k dd, I1 = int d k dd over
         * d in [db, da]; int (t - ta)/len k = ((x - ta) I0 - I1)/len */
        double cl = h->lam == 0 ? h->j0 : h->jinf;
        double i0 = cl * (L1(da) - L1(db)), i1 = cl * (L2(da) - L2(db));
        sb = ((x - ta) * i0 - i1) / len;
        sa = i0 - sb;
    }
    if (h->lam > 0 && !isinf(h->lam)) {
        double c = -(h->j0 - h->jinf), lam = h->lam;
        if (h->exact[j]) {           /* closed form, cancellation <= 1e-10 */
            double qa = da / lam, qb = db / lam;
            double i0 = c * lam * (P1(qa) - P1(qb));
            double i1 = c * lam * lam * (P2(qa) - P2(qb));
            double pb = ((x - ta) * i0 - i1) / len;
            sb += pb;
            sa += i0 - pb;
        } else {                     /* Phi nearly constant on the panel */
            for (g = 0; g < 8; g++) {
                double k = c * Phi((x - (ta + GX[g] * len)) / lam) * GW[g] * len;
                sa += (1 - GX[g]) * k;
                sb += GX[g] * k;
            }
        }
    }
    *ia = sa;
    *ib = sb;
}

/* column-major index of the (n+2)-square matrix */
#define IX(i, j, m) ((size_t)(i) + (size_t)(j) * (size_t)(m))

/* Solve for p on the grid over [b1, b2]; returns 0 or LAPACK's info. */
static int hunter_solve(hunter_t *h, double b1, double b2)
{
    int n = h->n, m = n + 2, i, j, one = 1, info;
    double c = 0.5 * (b1 + b2), a = 0.5 * (b2 - b1);
    for (j = 0; j <= n; j++) h->x[j] = c + a * h->t[j];
    h->x[0] = b1;
    h->x[n] = b2;
    memset(h->a, 0, (size_t)m * (size_t)m * sizeof(double));
    for (i = 0; i <= n; i++) {          /* collocation rows */
        double xi = h->x[i];
        for (j = 0; j < n; j++) {
            double ia, ib;
            panel(h, i, j, &ia, &ib);
            h->a[IX(i, j, m)] += -2 / PI * ia;
            h->a[IX(i, j + 1, m)] += -2 / PI * ib;
        }
        h->a[IX(i, n + 1, m)] = -1.0;   /* - delta */
        h->rhs[i] = -xi * xi / (2 * h->r);
    }
    for (j = 0; j < n; j++) {           /* int p = F (trapezoid, exact) */
        double len = h->x[j + 1] - h->x[j];
        h->a[IX(n + 1, j, m)] += 0.5 * len;
        h->a[IX(n + 1, j + 1, m)] += 0.5 * len;
    }
    h->rhs[n + 1] = h->f;
    dgesv_(&m, &one, h->a, &m, h->ipiv, h->rhs, &m, &info);
    if (info) return info;
    memcpy(h->p, h->rhs, (size_t)(n + 1) * sizeof(double));
    h->delta = h->rhs[n + 1];
    return 0;
}

/* Newton on the edges: p_0 = p_N = 0, with the rules frozen (see
 * hunter_rules) and a backtracking line search on |r|.  Converged when a
 * full Newton step is below TOL_B L: the edges then move less than that.
 * What double precision reaches here (N = 200, V_hat = 3): one unit in
 * the last place of b2 moves p_N by 4.6e-9 (the rounded grid next to the
 * edge), while dp_N/db2 is ~20, so no Newton step falls below ~2.5e-11 L;
 * the edges agree to 4.5e-11 L between the Zen, Haswell, Prescott and
 * Sandybridge kernels.  TOL_B = 1e-9 sits 40 times above that floor and
 * far below any use of the edges (the recip comparisons allow 0.1 eps,
 * i.e. 1e-2 L).  A step that no halving makes decrease |r| ends the
 * iteration: converged if the full step was below 1e2 TOL_B L (the floor
 * was hit just above the tolerance), otherwise failed. */
#define TOL_B 1e-9
#define MAXIT 60

/* residual at the edges b: r = (p_0, p_N); 0 or -1 */
static int hunter_resid(hunter_t *h, const double *b, double *r)
{
    if (hunter_solve(h, b[0], b[1])) return -1;
    r[0] = h->p[0];
    r[1] = h->p[h->n];
    return 0;
}

/* one frozen-rule Newton from b[2] (in/out); iterations or -1 */
static int hunter_newton(hunter_t *h, double *b)
{
    int it, k;
    double r[2], jac[2][2];
    if (hunter_resid(h, b, r)) return -1;
    for (it = 1; it <= MAXIT; it++) {
        double len = b[1] - b[0], db = 1e-7 * len, det, d[2], sc, t, nr, stepmax;
        nr = fmax(fabs(r[0]), fabs(r[1]));
        for (k = 0; k < 2; k++) {
            double bb[2] = {b[0], b[1]}, rr[2];
            bb[k] += db;
            if (hunter_resid(h, bb, rr)) return -1;
            jac[0][k] = (rr[0] - r[0]) / db;
            jac[1][k] = (rr[1] - r[1]) / db;
        }
        det = jac[0][0] * jac[1][1] - jac[0][1] * jac[1][0];
        if (det == 0 || !isfinite(det)) return -1;
        d[0] = -(jac[1][1] * r[0] - jac[0][1] * r[1]) / det;
        d[1] = -(-jac[1][0] * r[0] + jac[0][0] * r[1]) / det;
        stepmax = fmax(fabs(d[0]), fabs(d[1]));
        if (stepmax < TOL_B * len) {
            b[0] += d[0];
            b[1] += d[1];
            return hunter_resid(h, b, r) ? -1 : it;
        }
        sc = stepmax > 0.2 * len ? 0.2 * len / stepmax : 1;   /* keep L > 0 */
        for (t = sc; ; t *= 0.5) {
            double bt[2] = {b[0] + t * d[0], b[1] + t * d[1]}, rt[2];
            if (bt[1] > bt[0] && !hunter_resid(h, bt, rt) &&
                fmax(fabs(rt[0]), fabs(rt[1])) < (1 - 1e-4 * t) * nr) {
                b[0] = bt[0];
                b[1] = bt[1];
                r[0] = rt[0];
                r[1] = rt[1];
                break;
            }
            if (t < 1e-3 * sc) {     /* no descent: the noise floor, or lost */
                if (stepmax < 1e2 * TOL_B * len) return hunter_resid(h, b, r) ? -1 : it;
                return -1;
            }
        }
    }
    return -1;
}

/* the edges for h->lam from the guess b[2] (in/out); iterations or -1.
 * The rules are set from the guess, then once more from the answer: the
 * result does not depend on where the iteration started. */
static int hunter_edges(hunter_t *h, double *b)
{
    int its, more;
    hunter_rules(h, 0.5 * (b[1] - b[0]));
    its = hunter_newton(h, b);
    if (its < 0) return -1;
    hunter_rules(h, 0.5 * (b[1] - b[0]));
    more = hunter_newton(h, b);
    return more < 0 ? -1 : its + more;
}

/* the first guess at lam: Hertz with a compliance between J0 and Jinf,
 * shifted forward by the slow-sliding shift (bounded) */
static void hunter_guess(const hunter_t *h, double e0einf, double *b)
{
    double a0 = sqrt(4 * h->r * h->f / PI), jeff;
    jeff = h->jinf + (h->j0 - h->jinf) / (1 + h->lam / a0);
    a0 = sqrt(4 * h->r * h->f * jeff / PI);
    b[0] = -a0 + fmin((1 - e0einf) * h->lam, 0.3 * a0);
    b[1] = a0 + fmin((1 - e0einf) * h->lam, 0.3 * a0);
}

/* lam for V_hat */
static double hunter_lam(double v, double e0einf)
{
    return isinf(v) ? INFINITY : v / e0einf;   /* V T, T = tau Einf/E0 */
}

/* The edges at speed v.  From b (the last speed's answer, or the guess
 * when have == 0); if Newton fails there, continuation in log V from the
 * last converged speed vfrom (or from V_hat = 1e-3, where the guess is
 * nearly the relaxed Hertz solution), halving the log step on failure.
 * Iterations (all of them) or -1. */
static int hunter_at(hunter_t *h, double e0einf, double v, double *b, int have, double vfrom)
{
    double b0[2], bc[2], vc, lv, dl;
    int its, tot = 0, k;
    h->lam = hunter_lam(v, e0einf);
    if (!have) hunter_guess(h, e0einf, b);
    b0[0] = b[0];
    b0[1] = b[1];
    its = hunter_edges(h, b);
    if (its >= 0 || isinf(v) || v <= 0) return its;
    if (!have || !(vfrom > 0) || isinf(vfrom)) {
        vfrom = 1e-3;
        h->lam = hunter_lam(vfrom, e0einf);
        hunter_guess(h, e0einf, b0);
        if ((its = hunter_edges(h, b0)) < 0) return -1;
        tot += its;
    }
    vc = vfrom;
    bc[0] = b0[0];
    bc[1] = b0[1];
    lv = log(v);
    dl = lv - log(vc);
    for (k = 0; k < 200 && fabs(dl) > 1e-6; k++) {
        double vn = fabs(lv - log(vc)) <= fabs(dl) ? v : vc * exp(dl), bn[2] = {bc[0], bc[1]};
        h->lam = hunter_lam(vn, e0einf);
        its = hunter_edges(h, bn);
        if (its < 0) { dl *= 0.5; continue; }
        tot += its;
        vc = vn;
        bc[0] = bn[0];
        bc[1] = bn[1];
        if (vc == v) {
            b[0] = bc[0];
            b[1] = bc[1];
            return tot;
        }
        dl = copysign(fmin(2 * fabs(dl), fabs(lv - log(vc))), lv - log(vc));
    }
    return -1;
}

static int selftest(void)
{
    /* Phi(q) = ln lam - (1/lam) int_0^inf exp(-s/lam) ln|d+s| ds at lam = 1:
     * Phi(q) = -int_0^inf exp(-s) ln|q + s| ds, by composite Gauss on
     * s in [0, 60 + |q|], independent of the closed forms used above */
    static const double qs[] = {-300, -45, -39, -5, -1.5, -1, -0.5, -1e-3, 0,
                                1e-3, 0.5, 1, 1.5, 5, 45, 300};
    int i, bad = 0, ok;
    double dmax = 0;
    for (i = 0; i < (int)(sizeof qs / sizeof qs[0]); i++) {
        double q = qs[i], tot = 0, ref, s0 = fmax(-q, 0.0), hw = 0.25;
        int np = (int)ceil((60 + fabs(q)) / hw), k, g, l;
        /* panels of width 1/4 on [0, 60 + |q|]; where a panel touches the
         * log point -q (or s = 0, the nearest point when q > 0) it is
         * split there and graded towards it */
        for (k = 0; k < np; k++) {
            double e1 = k * hw, e2 = e1 + hw;
            double cut[2][2];
            int nc = 0;
            if (s0 >= e1 && s0 <= e2) {
                if (s0 > e1) { cut[nc][0] = e1; cut[nc][1] = s0; nc++; }
                if (s0 < e2) { cut[nc][0] = s0; cut[nc][1] = e2; nc++; }
            } else {
                cut[0][0] = e1; cut[0][1] = e2; nc = 1;
            }
            for (l = 0; l < nc; l++) {
                double lo = cut[l][0], hi = cut[l][1];
                int graded = (s0 == lo || s0 == hi), lev, nl = graded ? 60 : 1;
                for (lev = 0; lev < nl; lev++) {
                    double f1 = graded ? pow(0.6, lev + 1) : 0, f2 = graded ? pow(0.6, lev) : 1;
                    double a1, a2;
                    if (lev == nl - 1) f1 = 0;
                    if (!graded || s0 == lo) { a1 = lo + f1 * (hi - lo); a2 = lo + f2 * (hi - lo); }
                    else { a1 = hi - f2 * (hi - lo); a2 = hi - f1 * (hi - lo); }
                    for (g = 0; g < 8; g++) {
                        double s = a1 + GX[g] * (a2 - a1), y = fabs(q + s);
                        if (y > 0) tot += GW[g] * (a2 - a1) * exp(-s) * log(y);
                    }
                }
            }
        }
        ref = -tot;
        dmax = fmax(dmax, fabs(Phi(q) - ref) / (1 + fabs(ref)));
    }
    ok = dmax <= 1e-9;
    bad |= !ok;
    printf("%s oracle: Phi(q) against quadrature at %d points in [-300, 300]: "
           "largest difference %.2e (tolerance 1e-9)\n", ok ? "ok  " : "FAIL",
           (int)(sizeof qs / sizeof qs[0]), dmax);
    /* continuity across the branches of the evaluation */
    {
        static const double qb[] = {-40, -1, 1};
        dmax = 0;
        for (i = 0; i < 3; i++) {
            double lo = Phi(qb[i] * (1 - 1e-13)), hi = Phi(qb[i] * (1 + 1e-13));
            dmax = fmax(dmax, fabs(lo - hi) / (1 + fabs(lo)));
        }
        ok = dmax <= 1e-11;
        bad |= !ok;
        printf("%s oracle: Phi continuous where its evaluation switches (q = -40, -1, 1): "
               "largest jump %.2e (tolerance 1e-11)\n", ok ? "ok  " : "FAIL", dmax);
    }
    return bad;
}

/* a number from the command line, or exit 2 */
static double num(const char *s, const char *what)
{
    char *end;
    double v = strtod(s, &end);
    if (end == s || *end || isnan(v)) {
        fprintf(stderr, "hunter: %s is \"%s\", expected a number\n", what, s);
        exit(2);
    }
    return v;
}

int main(int argc, char **argv)
{
    hunter_t h;
    int n = 400, ai = 1, k, m;
    const char *prof = NULL;
    double e0einf, b[2] = {0, 0}, vprev = 0;
    memset(&h, 0, sizeof h);
    if (argc > 1 && !strcmp(argv[1], "-t")) return selftest();
    while (ai < argc && argv[ai][0] == '-' && argv[ai][1] && !strchr("0123456789.", argv[ai][1])) {
        if (!strcmp(argv[ai], "-n") && ai + 1 < argc) n = (int)num(argv[ai + 1], "N");
        else if (!strcmp(argv[ai], "-p") && ai + 1 < argc) prof = argv[ai + 1];
        else { fprintf(stderr, "hunter: unknown option %s\n", argv[ai]); return 2; }
        ai += 2;
    }
    if (argc - ai < 4 || n < 4) {
        fprintf(stderr, "usage: hunter [-n N] [-p PROFILE] E0/EINF R/EPS FN_HAT V_HAT...\n"
                        "       hunter -t\n");
        return 2;
    }
    e0einf = num(argv[ai], "E0/EINF");
    h.j0 = 1.0;
    h.jinf = e0einf;
    h.r = num(argv[ai + 1], "R/EPS");
    h.f = num(argv[ai + 2], "FN_HAT") * h.r;
    if (!(e0einf > 0 && e0einf <= 1) || !(h.r > 0) || !(h.f > 0)) {
        fprintf(stderr, "hunter: expected 0 < E0/EINF <= 1, R/EPS > 0, FN_HAT > 0\n");
        return 2;
    }
    h.n = n;
    m = n + 2;
    h.x = malloc((size_t)(n + 1) * sizeof(double));
    h.p = malloc((size_t)(n + 1) * sizeof(double));
    h.rhs = malloc((size_t)m * sizeof(double));
    h.ipiv = malloc((size_t)m * sizeof(int));
    h.a = malloc((size_t)m * (size_t)m * sizeof(double));
    h.t = malloc((size_t)(n + 1) * sizeof(double));
    h.exact = malloc((size_t)n);
    if (!h.x || !h.p || !h.rhs || !h.ipiv || !h.a || !h.t || !h.exact) { fprintf(stderr, "hunter: out of memory\n"); return 1; }
    for (k = 0; k <= n; k++) h.t[k] = -cos(PI * k / n);
    h.t[0] = -1;
    h.t[n] = 1;
    printf("# hunter: E0/Einf %g R/eps %g F_hat %g, N = %d panels\n", e0einf, h.r, h.f / h.r, n);
    printf("# V_hat lam/eps b1/eps b2/eps L/eps mu xc/eps pmax/E0* x_pmax/eps delta/eps its\n");
    for (k = ai + 3; k < argc; k++) {
        double v = num(argv[k], "V_HAT"), mu = 0, pm = 0, xpm = 0;
        int its, j;
        its = hunter_at(&h, e0einf, v, b, k > ai + 3, vprev);
        if (its < 0) { fprintf(stderr, "hunter: no convergence at V_hat = %g\n", v); return 1; }
        vprev = v;
        hunter_solve(&h, b[0], b[1]);
        for (j = 0; j < n; j++) {
            double ta = h.x[j], len = h.x[j + 1] - ta;
            mu += len * (h.p[j] * (ta / 2 + len / 6) + h.p[j + 1] * (ta / 2 + len / 3));
        }
        for (j = 0; j <= n; j++)
            if (h.p[j] > pm) { pm = h.p[j]; xpm = h.x[j]; }
        mu /= h.r * h.f;
        printf("%.9g %.9g %.12g %.12g %.12g %.12g %.12g %.12g %.12g %.12g %d\n", v, h.lam,
               b[0], b[1], b[1] - b[0], mu, mu * h.r, pm, xpm, h.delta, its);
        fflush(stdout);
    }
    if (prof) {
        FILE *f = fopen(prof, "w");
        int j;
        if (!f) { fprintf(stderr, "hunter: cannot write %s\n", prof); return 1; }
        fprintf(f, "# hunter profile: x/eps p/E0*\n");
        for (j = 0; j <= n; j++) fprintf(f, "%.12g %.12g\n", h.x[j], h.p[j]);
        fclose(f);
    }
    return 0;
}
