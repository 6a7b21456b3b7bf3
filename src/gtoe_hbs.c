/* gtoe_hbs.c -- a nested-basis (HBS) form of G from batches of random
 * products (doc/theory.md sec. 8): the scaffold gtoe_build takes its
 * segments from.  Its banded solves number about 3 k, k its largest
 * rank, which grows by about 4 for each doubling of the fine zone, so
 * the solves by about 14 (peeling's, gtoe_peel.c, grow by a level's 2 p,
 * about 90).
 *
 * The fine zone is halved level by level down to leaves of at most
 * GTOE_HBS_LEAF nodes.  Every box t but the root has a basis U_t (m_t x
 * k_t, orthonormal) of G's rows t against all the others, nested: a
 * parent's rows are its children's k's.  G telescopes:
 *
 *   G = D_L + U_L (D_{L-1} + U_{L-1} ( ... D_0 ... ) U_{L-1}^T) U_L^T,
 *
 * with D_l block diagonal over level l's boxes (D_0 the root's, whole).
 * All of it comes from Y = G Omega for s random columns at once, level by
 * level from the leaves (the black-box scheme of Levitt and Martinsson,
 * symmetric).  On a box with sample rows Omega_t, Y_t (m x s): P an
 * orthonormal basis of Omega_t's null space, so Y_t P = G(t, rest)
 * Omega(rest) P sees only the rows outside t: its range is U_t.  Omega_t's
 * pseudo-inverse gives X = G(t, t) + (the part Omega_t cannot tell from
 * the rest), and D_t = X - U U^T X U U^T, symmetric.  The box passes
 * U^T Omega_t and U^T (Y_t - D_t Omega_t) up as its parent's samples.
 * Each box needs s >= m_t + k_t + GTOE_HBS_OVER: a box short of that
 * draws GTOE_HBS_S_STEP samples more at least and the tree is made again.
 * Past GTOE_HBS_S_MAX samples, or failing its check on GTOE_HBS_CHECK more
 * products, the build fails (the caller peels instead).
 */
#include "gtoe_impl.h"
#include "lapack.h"
#include "lowrank.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define GTOE_HBS_LEAF 64     /* a leaf's nodes at most */
#define GTOE_HBS_OVER 10     /* a box's null-space columns beyond its rank, at least */
#define GTOE_HBS_CHECK 4     /* random products the form is checked on */
#define GTOE_HBS_CUT 0.5     /* Y P's singular values kept: above this share of the
                                cut, times Omega P's scale sqrt(q / 3) */
#define GTOE_HBS_NOISE 2.0   /* and above this many times the top singular value
                                that the children's tails put into Y P */
#define GTOE_HBS_S_FIRST 160 /* samples first drawn to 8192 nodes */
#define GTOE_HBS_S_DOUBLE 16 /* and this many more for each doubling beyond
                                (measured need at tol 1e-10: 131 at 4053 nodes,
                                143, 157, 170 and 183 at 8105 to 64 831) */
#define GTOE_HBS_S_STEP 32   /* samples added at least when a box falls short */
#define GTOE_HBS_S_MAX 400   /* samples at most (ranks to about 128) */
#define GTOE_HBS_COLS 32     /* a product's columns at a time: its work is the
                                rows of the boxes above the leaves (about 2 ns)
                                times this */

struct gtoe_hbs {
    int ns, nlev;            /* boxes of level l: 2^l, box i at 2^l - 1 + i */
    int s;                   /* the samples it was made from */
    int *m, *k;              /* [nbox] a box's rows and rank (the root's: 0) */
    double *tail;            /* [nbox] its cut's residual, |(I - U U^T) G(t, rest)|_F
                                as its sketch estimates it */
    double **u, **d;         /* [nbox] U (m x k) and D (m x m), column-major */
};

gtoe_hbs *gtoe_hbs_free(gtoe_hbs *h)
{
    int b;
    if (!h) return NULL;
    for (b = 0; b < (2 << h->nlev) - 1; b++) {
        if (h->u) free(h->u[b]);
        if (h->d) free(h->d[b]);
    }
    free(h->u);
    free(h->d);
    free(h->m);
    free(h->k);
    free(h->tail);
    free(h);
    return NULL;
}

/* The box's samples om, ym (m x s) made its parent's part: U^T om and
 * U^T (ym - D om) (k x s, leading dimension k); c [m x s] work. */
static void gtoe_hbs_reduce(const gtoe_hbs *h, int b, int s, double *om, double *ym, double *c)
{
    const double one = 1.0, zero = 0.0, mone = -1.0;
    int m = h->m[b], kk = h->k[b];
    if (!kk) return;
    memcpy(c, ym, (size_t)m * (size_t)s * sizeof(double));
    dgemm_("N", "N", &m, &s, &m, &mone, h->d[b], &m, om, &m, &one, c, &m);
    dgemm_("T", "N", &kk, &s, &m, &one, h->u[b], &m, c, &m, &zero, ym, &kk);
    memcpy(c, om, (size_t)m * (size_t)s * sizeof(double));
    dgemm_("T", "N", &kk, &s, &m, &one, h->u[b], &m, c, &m, &zero, om, &kk);
}

/* Box b's U, D and rank from its samples om, ym (m x s, s > m), which then
 * hold its parent's part (gtoe_hbs_reduce) unless root.  With Omega_t^T = Q1 R (thin), Y Q1 R^-T
 * = Y Omega_t^+, and Y - Y Q1 Q1^T = Y P P^T has Y P's singular values
 * and left vectors.  thresh: those kept above.  0, GTOE_RETRY (too few
 * samples: *kk the rank seen), or -1. */
static int gtoe_hbs_box(gtoe_hbs *h, int b, int s, double *om, double *ym, double thresh,
                        int root, int *kk)
{
    const double one = 1.0, zero = 0.0, mone = -1.0;
    const int m = h->m[b], q = s - m;
    const size_t m1 = m > 0 ? (size_t)m : 1, ms = m1 * (size_t)s;
    double *a = malloc(ms * sizeof(double)), *r = malloc(m1 * m1 * sizeof(double));
    double *x = malloc(m1 * m1 * sizeof(double)), *sv = malloc(m1 * sizeof(double));
    double *uu = malloc(m1 * m1 * sizeof(double)), *vt = malloc(ms * sizeof(double));
    double *c = malloc(ms * sizeof(double)), *d;
    int i, j, rc = -1;
    *kk = 0;
    if (!(a && r && x && sv && uu && vt && c)) goto done;
    if (m == 0) {                              /* children of rank 0: nothing here */
        rc = (h->d[b] = malloc(sizeof(double))) ? 0 : -1;
        goto done;
    }
    if (q < (root ? 0 : GTOE_HBS_OVER + 1)) { rc = GTOE_RETRY; goto done; }
    for (j = 0; j < m; j++)                    /* a = om^T = Q1 R: Q1, then R = Q1^T om^T */
        for (i = 0; i < s; i++) a[(size_t)j * (size_t)s + (size_t)i] = om[(size_t)i * (size_t)m + (size_t)j];
    if (lowrank_orth(a, s, m)) goto done;
    dgemm_("T", "T", &m, &m, &s, &one, a, &s, om, &m, &zero, r, &m);
    dgemm_("N", "N", &m, &m, &s, &one, ym, &m, a, &s, &zero, x, &m);  /* Y Q1 */
    if (!root) {
        memcpy(c, ym, ms * sizeof(double));                           /* Y P P^T */
        dgemm_("N", "T", &m, &s, &m, &mone, x, &m, a, &s, &one, c, &m);
        if (lowrank_svd(m, s, c, sv, uu, vt)) goto done;
        for (; *kk < m && sv[*kk] > thresh; ++*kk) {}
        if (*kk > q - GTOE_HBS_OVER) { rc = GTOE_RETRY; goto done; }
        for (i = *kk, h->tail[b] = 0; i < m; i++) h->tail[b] += sv[i] * sv[i];
        h->tail[b] = sqrt(h->tail[b] / (q / 3.0));
    }
    dtrsm_("R", "U", "T", "N", &m, &m, &one, r, &m, x, &m);          /* X = Y Omega_t^+ */
    h->k[b] = *kk;
    d = h->d[b] = malloc(m1 * m1 * sizeof(double));
    h->u[b] = *kk ? malloc((size_t)m * (size_t)*kk * sizeof(double)) : NULL;
    if (!d || (*kk && !h->u[b])) goto done;
    memcpy(d, x, (size_t)m * (size_t)m * sizeof(double));
    if (*kk) {
        double *u = h->u[b];
        int k = *kk;
        memcpy(u, uu, (size_t)m * (size_t)k * sizeof(double));
        /* E = X - U (U^T X) in d; D = E + U (E U)^T */
        dgemm_("T", "N", &k, &m, &m, &one, u, &m, x, &m, &zero, c, &k);
        dgemm_("N", "N", &m, &m, &k, &mone, u, &m, c, &k, &one, d, &m);
        dgemm_("N", "N", &m, &k, &m, &one, d, &m, u, &m, &zero, c, &m);
        dgemm_("N", "T", &m, &m, &k, &one, u, &m, c, &m, &one, d, &m);
    }
    for (j = 0; j < m; j++)
        for (i = 0; i < j; i++)
            d[(size_t)j * (size_t)m + (size_t)i] = d[(size_t)i * (size_t)m + (size_t)j] =
                0.5 * (d[(size_t)j * (size_t)m + (size_t)i] + d[(size_t)i * (size_t)m + (size_t)j]);
    if (!root) gtoe_hbs_reduce(h, b, s, om, ym, c);
    rc = 0;
done:
    free(a);
    free(r);
    free(x);
    free(sv);
    free(uu);
    free(vt);
    free(c);
    return rc;
}

/* y = H x for p vectors (leading dimension ns) with the boxes' rows in
 * xl and w (off[b]: box b's, p columns, leading dimension m[b]): up,
 * every box's U^T x into its parent's rows; down, w = D x + U z with z
 * in the parent's w. */
static void gtoe_hbs_mv(const gtoe_hbs *h, int p, const double *x, double *y, double *xl,
                        double *w, const size_t *off)
{
    const double one = 1.0, zero = 0.0;
    const int ns = h->ns;
    int l, i, lo, n;
    for (l = h->nlev; l >= 1; l--)
        for (i = 0; i < 1 << l; i++) {
            const int b = (1 << l) - 1 + i, par = (b - 1) / 2, r0 = (b & 1) ? 0 : h->k[b - 1];
            int mm = h->m[b], kk = h->k[b], mp = h->m[par], ld = l == h->nlev ? ns : mm;
            const double *xb = l == h->nlev ? x : xl + off[b];
            if (l == h->nlev) { gtoe_tree_node(ns, l, i, &lo, &n); xb += lo; }
            if (kk && mm) dgemm_("T", "N", &kk, &p, &mm, &one, h->u[b], &mm, xb, &ld, &zero,
                           xl + off[par] + r0, &mp);
        }
    for (l = 0; l <= h->nlev; l++)
        for (i = 0; i < 1 << l; i++) {
            const int b = (1 << l) - 1 + i;
            int mm = h->m[b], kk = h->k[b], ld = l == h->nlev ? ns : mm;
            const double *xb = l == h->nlev ? x : xl + off[b];
            double *wb = l == h->nlev ? y : w + off[b];
            if (l == h->nlev) { gtoe_tree_node(ns, l, i, &lo, &n); xb += lo; wb += lo; }
            if (!mm) continue;
            dgemm_("N", "N", &mm, &p, &mm, &one, h->d[b], &mm, xb, &ld, &zero, wb, &ld);
            if (l > 0 && kk) {
                const int par = (b - 1) / 2, r0 = (b & 1) ? 0 : h->k[b - 1];
                int mp = h->m[par];
                dgemm_("N", "N", &mm, &p, &kk, &one, h->u[b], &mm, w + off[par] + r0, &mp, &one,
                       wb, &ld);
            }
        }
}

int gtoe_hbs_apply(void *arg, int p, const double *x, double *y, char *msg)
{
    const gtoe_hbs *h = arg;
    const int nin = (1 << h->nlev) - 1;       /* the boxes above the leaves */
    const size_t ns = (size_t)h->ns;
    size_t *off = malloc(((size_t)nin + 1) * sizeof(size_t)), rows = 0;
    double *xl = NULL, *w = NULL;
    int b, c, nb, rc = -1;
    (void)msg;
    for (b = 0; off && b < nin; b++) rows += (size_t)h->m[b];
    if (off) {
        xl = malloc((rows > 0 ? rows : 1) * GTOE_HBS_COLS * sizeof(double));
        w = malloc((rows > 0 ? rows : 1) * GTOE_HBS_COLS * sizeof(double));
    }
    if (xl && w) {
        for (c = 0; c < p; c += nb) {
            nb = p - c < GTOE_HBS_COLS ? p - c : GTOE_HBS_COLS;
            for (b = 0, off[0] = 0; b < nin; b++) off[b + 1] = off[b] + (size_t)h->m[b] * (size_t)nb;
            gtoe_hbs_mv(h, nb, x + (size_t)c * ns, y + (size_t)c * ns, xl, w, off);
        }
        rc = 0;
    }
    free(off);
    free(xl);
    free(w);
    return rc;
}

/* Box b's cut (level l, m rows, q = s - m null-space columns): the
 * bound at Omega P's scale, or the top singular value of what its
 * children's bases left out, if larger.  Those tails reach b's sketch
 * through the rows of Omega on its children (the sibling's rows of
 * G(child, rest) that U_child does not hold), energy (tail1^2 + tail2^2)
 * q / 3, spread over min(m, q) directions; kept, they would be noise
 * in b's basis, not G's (their ranks at 64 831 nodes: 87, against 60). */
static double gtoe_hbs_thresh(const gtoe_hbs *h, int b, int l, int m, int q, double bound)
{
    const double t = GTOE_HBS_CUT * bound * sqrt(q / 3.0);
    double e, nu;
    int mn, mx;
    if (l == h->nlev || m <= 0 || q <= 0) return t;
    mn = m < q ? m : q;
    mx = m < q ? q : m;
    e = (h->tail[2 * b + 1] * h->tail[2 * b + 1] + h->tail[2 * b + 2] * h->tail[2 * b + 2]) * q / 3.0;
    nu = sqrt(e / mn) * (1 + sqrt((double)mn / mx));
    return fmax(t, GTOE_HBS_NOISE * nu);
}

/* One pass over the tree, leaves up, with the s samples om, ym (ld ns):
 * every box's U, D and rank.  0, -1, or GTOE_RETRY with *need the samples
 * the box that fell short would want. */
static int gtoe_hbs_pass(gtoe_hbs *h, int s, const double *om, const double *ym, double bound,
                         int *need)
{
    const int ns = h->ns, nbox = (2 << h->nlev) - 1;
    double **ob = calloc((size_t)nbox, sizeof *ob), **yb = calloc((size_t)nbox, sizeof *yb);
    int l, i, b, j, c, m, kk, lo = 0, rc = ob && yb ? 0 : -1;
    for (b = 0; b < nbox; b++) {
        free(h->u[b]);
        free(h->d[b]);
        h->u[b] = h->d[b] = NULL;
        h->k[b] = 0;
        h->tail[b] = 0;
    }
    for (l = h->nlev; !rc && l >= 0; l--)
        for (i = 0; i < 1 << l && !rc; i++) {
            double *o, *y;
            b = (1 << l) - 1 + i;
            if (l == h->nlev) gtoe_tree_node(ns, l, i, &lo, &m);
            else m = h->k[2 * b + 1] + h->k[2 * b + 2];
            h->m[b] = m;
            o = ob[b] = malloc((size_t)(m > 0 ? m : 1) * (size_t)s * sizeof(double));
            y = yb[b] = malloc((size_t)(m > 0 ? m : 1) * (size_t)s * sizeof(double));
            if (!o || !y) { rc = -1; break; }
            if (l == h->nlev)                   /* a leaf's rows of Omega and Y */
                for (c = 0; c < s; c++) {
                    memcpy(o + (size_t)c * (size_t)m, om + (size_t)c * (size_t)ns + (size_t)lo, (size_t)m * sizeof(double));
                    memcpy(y + (size_t)c * (size_t)m, ym + (size_t)c * (size_t)ns + (size_t)lo, (size_t)m * sizeof(double));
                }
            else                                /* the children's reduced samples, stacked */
                for (j = 0, lo = 0; j < 2; lo += kk, j++) {
                    const int ch = 2 * b + 1 + j;
                    kk = h->k[ch];
                    for (c = 0; c < s; c++) {
                        memcpy(o + (size_t)c * (size_t)m + (size_t)lo, ob[ch] + (size_t)c * (size_t)kk, (size_t)kk * sizeof(double));
                        memcpy(y + (size_t)c * (size_t)m + (size_t)lo, yb[ch] + (size_t)c * (size_t)kk, (size_t)kk * sizeof(double));
                    }
                    free(ob[ch]);
                    free(yb[ch]);
                    ob[ch] = yb[ch] = NULL;
                }
            rc = gtoe_hbs_box(h, b, s, o, y, gtoe_hbs_thresh(h, b, l, m, s - m, bound), l == 0, &kk);
            if (rc == GTOE_RETRY) *need = m + kk + 2 * GTOE_HBS_OVER;
        }
    for (b = 0; ob && yb && b < nbox; b++) {
        free(ob[b]);
        free(yb[b]);
    }
    free(ob);
    free(yb);
    return rc;
}

/* The largest error of H on nc products (x, gx = G x) over bound |x|_2. */
static double gtoe_hbs_err(gtoe_hbs *h, int nc, const double *x, const double *gx, double bound)
{
    double *hx = malloc((size_t)h->ns * (size_t)nc * sizeof(double)), e = 0;
    int c, i;
    if (!hx || gtoe_hbs_apply(h, nc, x, hx, NULL)) { free(hx); return HUGE_VAL; }
    for (c = 0; c < nc; c++) {
        double x2 = 0, ec = 0;
        for (i = 0; i < h->ns; i++) {
            size_t o = (size_t)c * (size_t)h->ns + (size_t)i;
            x2 += x[o] * x[o];
            ec = fmax(ec, fabs(hx[o] - gx[o]));
        }
        e = fmax(e, ec / (bound * sqrt(x2)));
    }
    free(hx);
    return e;
}

/* The samples first drawn for ns nodes, the check's included. */
static int gtoe_hbs_first(int ns)
{
    int want = GTOE_HBS_CHECK + GTOE_HBS_S_FIRST;
    if (ns > 8192) want += GTOE_HBS_S_DOUBLE * (int)ceil(log2(ns / 8192.0));
    return want < GTOE_HBS_CHECK + GTOE_HBS_S_MAX ? want : GTOE_HBS_CHECK + GTOE_HBS_S_MAX;
}

double gtoe_hbs_need(int ns, double work, double *form)
{
    const double s = gtoe_hbs_first(ns), k = (s - GTOE_HBS_CHECK - GTOE_HBS_OVER) / 3.0;
    /* leaves' D and U; the boxes above, one per GTOE_HBS_LEAF nodes: D
       (2k x 2k) and U (2k x k) */
    *form = 8.0 * ns * (GTOE_HBS_LEAF + k + 6.0 * k * k / GTOE_HBS_LEAF);
    /* a batch: Omega and Y (one of them twice while it grows) with the
       work; a pass: Omega and Y, the leaves' copies, the form */
    return fmax(work + 3.0 * 8.0 * ns * s, 4.0 * 8.0 * ns * s + *form);
}

gtoe_hbs *gtoe_hbs_build(int ns, double bound, gtoe_apply apply, void *arg, int *info, char *msg)
{
    gtoe_hbs *h = calloc(1, sizeof *h);
    const size_t n = (size_t)ns;
    double *om = NULL, *ym = NULL, *t;
    uint64_t seed = 0x13198a2e03707344u;
    int nbox, s = 0, want = gtoe_hbs_first(ns), need = 0, rc = -1;
    size_t e;
    *info = -1;
    if (!h) return NULL;
    for (h->nlev = 1; (ns + (1 << h->nlev) - 1) >> h->nlev > GTOE_HBS_LEAF; h->nlev++) {}
    nbox = (2 << h->nlev) - 1;
    h->ns = ns;
    h->m = calloc((size_t)nbox, sizeof(int));
    h->k = calloc((size_t)nbox, sizeof(int));
    h->tail = calloc((size_t)nbox, sizeof(double));
    h->u = calloc((size_t)nbox, sizeof *h->u);
    h->d = calloc((size_t)nbox, sizeof *h->d);
    /* columns 0 .. GTOE_HBS_CHECK-1 check the form, the rest are its samples;
       more are drawn, and the tree made again, while a box falls short */
    while (h->m && h->k && h->tail && h->u && h->d) {
        rc = -1;
        if (!(t = realloc(om, n * (size_t)want * sizeof(double)))) break;
        om = t;
        if (!(t = realloc(ym, n * (size_t)want * sizeof(double)))) break;
        ym = t;
        for (e = n * (size_t)s; e < n * (size_t)want; e++) om[e] = lowrank_rand(&seed);
        if ((rc = apply(arg, want - s, om + n * (size_t)s, ym + n * (size_t)s, msg))) break;
        apply(arg, 0, NULL, NULL, msg);      /* the solves' work is free for the pass */
        s = want;
        rc = gtoe_hbs_pass(h, s - GTOE_HBS_CHECK, om + n * GTOE_HBS_CHECK,
                           ym + n * GTOE_HBS_CHECK, bound, &need);
        if (rc != GTOE_RETRY) break;
        if (s >= GTOE_HBS_CHECK + GTOE_HBS_S_MAX) break;
        want = GTOE_HBS_CHECK + need > s + GTOE_HBS_S_STEP ? GTOE_HBS_CHECK + need : s + GTOE_HBS_S_STEP;
        if (want > GTOE_HBS_CHECK + GTOE_HBS_S_MAX) want = GTOE_HBS_CHECK + GTOE_HBS_S_MAX;
    }
    if (!rc && !(gtoe_hbs_err(h, GTOE_HBS_CHECK, om, ym, bound) <= 1.0)) rc = GTOE_RETRY;
    free(om);
    free(ym);
    h->s = s - GTOE_HBS_CHECK;
    *info = rc == GTOE_RETRY ? GTOE_NO_BUILD : rc;
    return rc ? gtoe_hbs_free(h) : h;
}

int gtoe_hbs_rank(const gtoe_hbs *h, int *nlev, int *s)
{
    int b, r = 0;
    *nlev = h->nlev;
    *s = h->s;
    for (b = 0; b < (2 << h->nlev) - 1; b++)
        if (h->k[b] > r) r = h->k[b];
    return r;
}
