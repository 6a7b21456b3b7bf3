/* gtoe_peel.c -- a hierarchical form of G built by peeling (doc/theory.md
 * sec. 8): the scaffold from which gtoe_build takes its segments' factors
 * without a banded solve each.
 *
 * The fine zone is halved level by level down to leaves of at most
 * GTOE_PEEL_LEAF nodes.  At level l the two children (a, b) of each node
 * of level l-1 share one off-diagonal block, G(b, a) ~ u v^T (and G(a, b)
 * = v u^T, as G is symmetric).  All of a level's blocks come from two
 * batches of products at once: random loads on every first child a give
 * G(b, a) Omega on its sibling's rows once the coarser levels' known part
 * is taken off (those are the only other loads those rows see); their
 * ranges Q, placed on every b, give G(a, b) Q the same way, hence the
 * factors by an SVD.  The leaves' diagonal blocks come from one unit load
 * per leaf column, all leaves at once.  So the products number about
 * 2 p per level plus GTOE_PEEL_LEAF, and each is one banded solve: the
 * build costs (log ns) solves of ns unknowns, where the segments' own
 * build needs a number that grows with their ranks.
 */
#include "gtoe_impl.h"
#include "lapack.h"
#include "lowrank.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define GTOE_PEEL_LEAF 128   /* a leaf's nodes at most: its diagonal block's unit
                                loads cost that many solves, a level about 2 p */
#define GTOE_PEEL_P_FIRST 48 /* the top level's sketch columns (its ranks measured at
                                1e-10 / 16: 26-33 from 4 000 to 65 000 nodes) */
#define GTOE_PEEL_P_MIN 16   /* a level's sketch columns at least */
#define GTOE_PEEL_OVER 8     /* a level's ranks at most p - this, else p doubles */

struct gtoe_peel {
    int ns, nlev;
    gtoe_factors *blk;       /* [2^nlev - 1] level l's pair i at 2^(l-1) - 1 + i:
                                G(node 2i+1, node 2i) ~ u v^T */
    double **leaf;           /* [2^nlev] the leaves' diagonal blocks, column-major */
    double *c;               /* [GTOE_RANK_MAX * ncol] the products' coefficients */
    int ncol;                /* the widest batch */
};

void gtoe_tree_node(int ns, int l, int k, int *lo, int *n)
{
    *lo = (int)(((long)k * ns) >> l);
    *n = (int)((((long)k + 1) * ns) >> l) - *lo;
}

gtoe_peel *gtoe_peel_free(gtoe_peel *h)
{
    int k;
    if (!h) return NULL;
    for (k = 0; h->blk && k < (1 << h->nlev) - 1; k++) gtoe_factors_free(h->blk + k);
    for (k = 0; h->leaf && k < (1 << h->nlev); k++) free(h->leaf[k]);
    free(h->blk);
    free(h->leaf);
    free(h->c);
    free(h);
    return NULL;
}

/* The part of node lo..lo+n-1 within rows x0..x1-1: *j0 .. *j1-1. */
static int gtoe_peel_clip(int lo, int n, int x0, int x1, int *j0, int *j1)
{
    *j0 = lo > x0 ? lo : x0;
    *j1 = lo + n < x1 ? lo + n : x1;
    return *j1 > *j0;
}

/* y += alpha H x for p vectors (ld ns) zero outside rows rows[0]..
 * rows[1]-1 (rows NULL: on all): the blocks of levels 1..lmax, and the
 * leaves if leaves.  A block's half that x does not reach costs nothing. */
static void gtoe_peel_mv(const gtoe_peel *h, int lmax, int leaves, double alpha, int p,
                         const double *x, const int *rows, double *y)
{
    const double one = 1.0, zero = 0.0;
    const int ns = h->ns, x0 = rows ? rows[0] : 0, x1 = rows ? rows[1] : ns;
    int l, i, j0, j1, nj;
    for (l = 1; l <= lmax; l++)
        for (i = 0; i < 1 << (l - 1); i++) {
            const gtoe_factors *f = h->blk + (1 << (l - 1)) - 1 + i;
            int a0, na, b0, nb, r = f->rank;
            if (r <= 0) continue;
            gtoe_tree_node(ns, l, 2 * i, &a0, &na);
            gtoe_tree_node(ns, l, 2 * i + 1, &b0, &nb);
            /* rows b: u (v^T x_a); rows a: v (u^T x_b) */
            if (gtoe_peel_clip(a0, na, x0, x1, &j0, &j1)) {
                nj = j1 - j0;
                dgemm_("T", "N", &r, &p, &nj, &one, f->v + (j0 - a0), &na, x + j0, &ns, &zero,
                       h->c, &r);
                dgemm_("N", "N", &nb, &p, &r, &alpha, f->u, &nb, h->c, &r, &one, y + b0, &ns);
            }
            if (gtoe_peel_clip(b0, nb, x0, x1, &j0, &j1)) {
                nj = j1 - j0;
                dgemm_("T", "N", &r, &p, &nj, &one, f->u + (j0 - b0), &nb, x + j0, &ns, &zero,
                       h->c, &r);
                dgemm_("N", "N", &na, &p, &r, &alpha, f->v, &na, h->c, &r, &one, y + a0, &ns);
            }
        }
    if (leaves)
        for (i = 0; i < 1 << h->nlev; i++) {
            int k0, nk;
            gtoe_tree_node(ns, h->nlev, i, &k0, &nk);
            if (!gtoe_peel_clip(k0, nk, x0, x1, &j0, &j1)) continue;
            nj = j1 - j0;
            dgemm_("N", "N", &nk, &p, &nj, &alpha, h->leaf[i] + (size_t)(j0 - k0) * (size_t)nk,
                   &nk, x + j0, &ns, &one, y + k0, &ns);
        }
}

/* The rows *x0 .. *x1-1 outside which the p vectors x (ld ns) are zero. */
static void gtoe_peel_support(int ns, int p, const double *x, int *x0, int *x1)
{
    int k, i;
    *x0 = ns;
    *x1 = 0;
    for (k = 0; k < p; k++) {
        const double *xk = x + (size_t)k * (size_t)ns;
        for (i = 0; i < *x0 && xk[i] == 0; i++) {}
        if (i < *x0) *x0 = i;
        for (i = ns; i > *x1 && xk[i - 1] == 0; i--) {}
        if (i > *x1) *x1 = i;
    }
}

int gtoe_peel_apply(void *arg, int p, const double *x, double *y, char *msg)
{
    gtoe_peel *h = arg;
    int c, nb, rows[2];
    (void)msg;
    memset(y, 0, (size_t)h->ns * (size_t)p * sizeof(double));
    for (c = 0; c < p; c += nb) {        /* h->c holds GTOE_RANK_MAX x ncol */
        const double *xc = x + (size_t)c * (size_t)h->ns;
        nb = p - c < h->ncol ? p - c : h->ncol;
        gtoe_peel_support(h->ns, nb, xc, rows, rows + 1);
        if (rows[1] > rows[0])
            gtoe_peel_mv(h, h->nlev, 1, 1.0, nb, xc, rows, y + (size_t)c * (size_t)h->ns);
    }
    return 0;
}

/* The build's products and work: x and y [ns * ncol] a batch's. */
typedef struct {
    gtoe_apply apply;
    void *arg;
    char *msg;               /* apply's error */
    double bound;            /* the blocks' cut */
    double *x, *y;
    double *q, *cb;          /* [(ns/2 + 1) * GTOE_RANK_MAX] a block's Q and G(a, b) Q */
    uint64_t seed;
} gtoe_peel_work;

/* Level l's blocks with p sketch columns.  0; GTOE_RETRY (a rank above
 * p - GTOE_PEEL_OVER: the level's factors freed); -1 out of memory; or
 * apply's error.  *rmax: the level's largest rank. */
static int gtoe_peel_level(gtoe_peel *h, int l, int p, gtoe_peel_work *w, int *rmax)
{
    const int ns = h->ns, npair = 1 << (l - 1);
    const size_t sz = (size_t)ns * (size_t)p;
    int i, k, j, rc;
    memset(w->x, 0, sz * sizeof(double));
    for (i = 0; i < npair; i++) {                   /* round one: loads on every a */
        int a0, na;
        gtoe_tree_node(ns, l, 2 * i, &a0, &na);
        for (k = 0; k < p; k++)
            for (j = 0; j < na; j++) w->x[(size_t)k * (size_t)ns + (size_t)(a0 + j)] = lowrank_rand(&w->seed);
    }
    if ((rc = w->apply(w->arg, p, w->x, w->y, w->msg))) return rc;
    gtoe_peel_mv(h, l - 1, 0, -1.0, p, w->x, NULL, w->y);  /* the coarser levels' part */
    memset(w->x, 0, sz * sizeof(double));
    for (i = 0; i < npair; i++) {                   /* Q on every b, in place */
        int b0, nb;
        gtoe_tree_node(ns, l, 2 * i + 1, &b0, &nb);
        for (k = 0; k < p; k++)
            memcpy(w->q + (size_t)k * (size_t)nb, w->y + (size_t)k * (size_t)ns + (size_t)b0,
                   (size_t)nb * sizeof(double));
        if (lowrank_orth(w->q, nb, p)) return -1;
        for (k = 0; k < p; k++)
            memcpy(w->x + (size_t)k * (size_t)ns + (size_t)b0, w->q + (size_t)k * (size_t)nb,
                   (size_t)nb * sizeof(double));
    }
    if ((rc = w->apply(w->arg, p, w->x, w->y, w->msg))) return rc;
    gtoe_peel_mv(h, l - 1, 0, -1.0, p, w->x, NULL, w->y);
    *rmax = 0;
    for (i = 0; i < npair && !rc; i++) {            /* G(a, b) Q -> the factors */
        gtoe_factors *f = h->blk + npair - 1 + i;
        int a0, na, b0, nb;
        gtoe_tree_node(ns, l, 2 * i, &a0, &na);
        gtoe_tree_node(ns, l, 2 * i + 1, &b0, &nb);
        for (k = 0; k < p; k++) {
            memcpy(w->q + (size_t)k * (size_t)nb, w->x + (size_t)k * (size_t)ns + (size_t)b0,
                   (size_t)nb * sizeof(double));
            memcpy(w->cb + (size_t)k * (size_t)na, w->y + (size_t)k * (size_t)ns + (size_t)a0,
                   (size_t)na * sizeof(double));
        }
        f->rank = gtoe_gen_from(w->q, w->cb, nb, na, p, w->bound, f);
        if (f->rank < 0 || f->rank > p - GTOE_PEEL_OVER) rc = GTOE_RETRY;
        else if (f->rank > *rmax) *rmax = f->rank;
    }
    if (rc)
        for (i = 0; i < npair; i++) { gtoe_factors_free(h->blk + npair - 1 + i); h->blk[npair - 1 + i].rank = 0; }
    return rc;
}

/* The leaves' diagonal blocks: unit loads on each leaf's column j, all
 * leaves at once, less every level's part; made symmetric as G is.  0, -1
 * or apply's error. */
static int gtoe_peel_leaves(gtoe_peel *h, int nmax, gtoe_peel_work *w)
{
    const int ns = h->ns, nleaf = 1 << h->nlev;
    int i, j, k, rc;
    memset(w->x, 0, (size_t)ns * (size_t)nmax * sizeof(double));
    for (i = 0; i < nleaf; i++) {
        int k0, nk;
        gtoe_tree_node(ns, h->nlev, i, &k0, &nk);
        for (j = 0; j < nk; j++) w->x[(size_t)j * (size_t)ns + (size_t)(k0 + j)] = 1.0;
    }
    if ((rc = w->apply(w->arg, nmax, w->x, w->y, w->msg))) return rc;
    gtoe_peel_mv(h, h->nlev, 0, -1.0, nmax, w->x, NULL, w->y);
    for (i = 0; i < nleaf; i++) {
        int k0, nk;
        double *d;
        gtoe_tree_node(ns, h->nlev, i, &k0, &nk);
        if (!(d = h->leaf[i] = malloc((size_t)nk * (size_t)nk * sizeof(double)))) return -1;
        for (j = 0; j < nk; j++)
            for (k = 0; k < nk; k++) d[(size_t)j * (size_t)nk + (size_t)k] = w->y[(size_t)j * (size_t)ns + (size_t)(k0 + k)];
        for (j = 0; j < nk; j++)
            for (k = 0; k < j; k++)
                d[(size_t)j * (size_t)nk + (size_t)k] = d[(size_t)k * (size_t)nk + (size_t)j] =
                    0.5 * (d[(size_t)j * (size_t)nk + (size_t)k] + d[(size_t)k * (size_t)nk + (size_t)j]);
    }
    return 0;
}

gtoe_peel *gtoe_peel_build(int ns, double bound, gtoe_apply apply, void *arg, int *info,
                           char *msg)
{
    gtoe_peel *h = calloc(1, sizeof *h);
    gtoe_peel_work w = { apply, arg, msg, bound, NULL, NULL, NULL, NULL, 0x243f6a8885a308d3u };
    const size_t half = (size_t)ns / 2 + 1;
    int l, p = GTOE_PEEL_P_FIRST, rmax = 0, nmax, rc = -1, lo, n;
    *info = -1;
    if (!h) return NULL;
    h->ns = ns;
    for (h->nlev = 1; (ns + (1 << h->nlev) - 1) >> h->nlev > GTOE_PEEL_LEAF; h->nlev++) {}
    nmax = (ns + (1 << h->nlev) - 1) >> h->nlev;
    h->ncol = GTOE_RANK_MAX > nmax ? GTOE_RANK_MAX : nmax;
    h->blk = calloc((size_t)(1 << h->nlev), sizeof *h->blk);
    h->leaf = calloc((size_t)(1 << h->nlev), sizeof *h->leaf);
    h->c = malloc((size_t)GTOE_RANK_MAX * (size_t)h->ncol * sizeof(double));
    w.x = malloc((size_t)ns * (size_t)h->ncol * sizeof(double));
    w.y = malloc((size_t)ns * (size_t)h->ncol * sizeof(double));
    w.q = malloc(half * GTOE_RANK_MAX * sizeof(double));
    w.cb = malloc(half * GTOE_RANK_MAX * sizeof(double));
    if (h->blk && h->leaf && h->c && w.x && w.y && w.q && w.cb) {
        for (l = 1, rc = 0; l <= h->nlev && !rc; l++) {
            gtoe_tree_node(ns, l, 1, &lo, &n);   /* a level's smallest node: n or n + 1 */
            for (;;) {                           /* p doubles until the ranks fit */
                if (p > n - 1) p = n - 1;
                if (p > GTOE_RANK_MAX) p = GTOE_RANK_MAX;
                rc = gtoe_peel_level(h, l, p, &w, &rmax);
                if (rc != GTOE_RETRY || p >= n - 1 || p >= GTOE_RANK_MAX) break;
                p *= 2;
            }
            p = rmax + 2 * GTOE_PEEL_OVER > GTOE_PEEL_P_MIN ? rmax + 2 * GTOE_PEEL_OVER : GTOE_PEEL_P_MIN;
        }
        if (!rc) rc = gtoe_peel_leaves(h, nmax, &w);
    }
    free(w.x);
    free(w.y);
    free(w.q);
    free(w.cb);
    *info = rc == GTOE_RETRY ? GTOE_NO_BUILD : rc;
    return rc ? gtoe_peel_free(h) : h;
}

int gtoe_peel_rank(const gtoe_peel *h, int *nlev)
{
    int k, r = 0;
    *nlev = h->nlev;
    for (k = 0; k < (1 << h->nlev) - 1; k++)
        if (h->blk[k].rank > r) r = h->blk[k].rank;
    return r;
}
