/* gtoe_build.c -- gtoe's factors built without G (see gtoe.h): the middle
 * column by one product G x (a banded solve with K1's factor, the
 * caller's), a scaffold of G with nested bases from one batch of random
 * products (gtoe_hbs.c), or where that fails one peeled from about 2p
 * products a level (gtoe_peel.c), then each segment from two rounds of
 * products with the scaffold instead of G, a randomized range finder
 * without forming any block, every segment checked against G itself at
 * the end; and the built form's file format.
 *
 * A segment from s0, of len nodes, has three blocks: R = G - T on its own
 * rows (symmetric), and G on the rows before and after it.  Round one:
 * Y = G Omega for p random columns on the segment gives every block's
 * sketch at once (R's less T Omega, by FFT); their ranges Q, in the order
 * of the sketch's singular values (lowrank_range), an outside block's cut
 * to its sketch's rank (its spectrum falls fast: about 30 at 64 831 nodes)
 * and taken from the first 48 of the p columns, all p where those are too
 * full.  A sketch too full
 * for p draws more columns, the products made kept.  Round two, one
 * batch: G Q_R (R's projection Q_R^T R Q_R, hence its symmetric factors),
 * G^T Q_B = G Q_B on the segment's rows for each outside block (G is
 * symmetric: an SVD of it gives the block's factors), unit loads on the
 * few rows of a block too short to factor (kept dense), and two random
 * vectors on the segment that check all three blocks against the products
 * before the segment serves.  A segment that fails (a rank of p - 1 or
 * more, or the check) is built again with half as many columns more, up
 * to GTOE_RANK_MAX.  Made from the scaffold, it is checked against G on two
 * more random loads and built again from G's own products if it fails;
 * past GTOE_RANK_MAX the build fails and the caller keeps G dense.
 */
#include "gtoe_impl.h"
#include "big.h"
#include "lowrank.h"
#include "lapack.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define GTOE_BUILD_COLS 32    /* the first sketch's columns: the ranks measured at
                                 1e-10 are 10-21 (R) and 23-26 (outside) */
#define GTOE_FORMAT 1         /* gtoe_write's layout */
#define GTOE_SKETCH_CUT 0.25  /* an outside block's range keeps the directions of its
                                 sketch past this much of bound sqrt(p/3), and two
                                 more: with p uniform columns (variance 1/3) the
                                 sketch's singular values are the block's times
                                 sqrt(p/3) at most, less in its tail; the check
                                 guards what is left out */
#define GTOE_SKETCH_FULL 1.0  /* the segment's own block keeps all p directions (its
                                 spectrum falls slowly), but a sketch with more than
                                 p - GTOE_SKETCH_SPARE of them past this much of
                                 bound sqrt(p/3) is too full: more columns before
                                 round two, whose factors would not fit (below
                                 GTOE_RANK_MAX columns) */
#define GTOE_SKETCH_SPARE 8
#define GTOE_SKETCH_OUTSIDE 48 /* an outside block's range from this many of the
                                  sketch's columns first: its rank is 23-33 to
                                  64 831 nodes, and an SVD of the whole sketch
                                  (p = 112 there) would cost (p / 48)^2 times as much */
#define GTOE_SCAFFOLD_TOL 0.0625 /* the scaffold's cut, of the segments' (tol max|G|):
                                    its error stays well inside theirs */

/* The two rounds' work, made once for the widest sketch and kept from
 * segment to segment: its pages are touched once. */
typedef struct {
    int p, nq;          /* sketch columns; round two's columns */
    int have;           /* round one's products already made, kept while its
                           sketch grows (0: none, a new draw) */
    uint64_t seed;      /* the draw's random numbers */
    int nc[3];          /* each block's range: its columns kept after round one */
    double *x, *y;      /* [ns * (3 GTOE_RANK_MAX + 2)] products' operands and results */
    double *qbuf;       /* [ns * GTOE_RANK_MAX] the blocks' ranges, by their rows */
    double *q[3];       /* into qbuf, or NULL (no block, or kept dense) */
    double *tq;         /* [len] T times a column */
} gtoe_round;

static void gtoe_round_free(gtoe_round *r)
{
    r->x = big_free(r->x);
    r->y = big_free(r->y);
    r->qbuf = big_free(r->qbuf);
    free(r->tq);
    r->tq = NULL;
}

/* The rounds' room for every segment of t.  0 or -1 (r freed). */
static int gtoe_round_alloc(const gtoe_t *t, gtoe_round *r)
{
    const size_t ns = (size_t)t->ns;
    const size_t ncol = 3 * (size_t)(GTOE_RANK_MAX > GTOE_COLS_OUTSIDE ? GTOE_RANK_MAX : GTOE_COLS_OUTSIDE) + 2;
    memset(r, 0, sizeof *r);
    r->x = big_calloc(ns * ncol, sizeof(double));
    r->y = big_calloc(ns * ncol, sizeof(double));
    r->qbuf = big_calloc(ns * GTOE_RANK_MAX, sizeof(double));
    r->tq = malloc((size_t)t->seg_len * sizeof(double));
    if (r->x && r->y && r->qbuf && r->tq) return 0;
    gtoe_round_free(r);
    return -1;
}

/* The rows of block b (0 before, 1 the segment's, 2 after) of segment sg. */
static void gtoe_rows(const gtoe_t *t, const gtoe_seg *sg, int b, int *first, int *n)
{
    *first = b == 0 ? 0 : b == 1 ? sg->s0 : sg->s0 + t->seg_len;
    *n = b == 0 ? sg->s0 : b == 1 ? t->seg_len : t->ns - sg->s0 - t->seg_len;
}

/* A block factored from its range (else kept dense: its rows are few). */
static int gtoe_factored(int nrow, int p)
{
    return nrow >= GTOE_COLS_OUTSIDE && nrow >= p;
}

/* A short block (nrow rows) kept whole as factors u = I, v = A^T, from
 * round two's unit loads on its rows: A(i, j) = G(row i, s0 + j) =
 * G(s0 + j, row i).  0 or -1. */
static int gtoe_dense_from(const gtoe_t *t, const gtoe_seg *sg, const double *y, int nrow,
                           gtoe_factors *f)
{
    const int L = t->seg_len, ns = t->ns;
    int i, j;
    f->nrow = nrow;
    f->ncol = L;
    if (gtoe_factors_alloc(f, nrow)) return -1;
    memset(f->u, 0, (size_t)nrow * (size_t)nrow * sizeof(double));
    for (i = 0; i < nrow; i++) {
        f->u[(size_t)i * (size_t)nrow + (size_t)i] = 1.0;
        for (j = 0; j < L; j++)
            f->v[(size_t)i * (size_t)L + (size_t)j] = y[(size_t)i * (size_t)ns + (size_t)(sg->s0 + j)];
    }
    f->rank = nrow;
    return nrow;
}

/* Block b's range (rows first..first+n) from the first q columns of round
 * one's sketch, R's less T Omega; *rank its directions past the cut.  0
 * or -1. */
static int gtoe_block_range(gtoe_t *t, const gtoe_seg *sg, gtoe_round *r, int b, int first,
                            int n, int q, int *rank)
{
    const int ns = t->ns, L = t->seg_len;
    int k, i;
    for (k = 0; k < q; k++) {
        double *qk = r->q[b] + (size_t)k * (size_t)n;
        memcpy(qk, r->y + (size_t)k * (size_t)ns + (size_t)first, (size_t)n * sizeof(double));
        if (b == 1) {                             /* R Omega = G Omega - T Omega */
            gtoe_toeplitz_seg(t, 0, L, r->x + (size_t)k * (size_t)ns + (size_t)sg->s0, r->tq);
            for (i = 0; i < n; i++) qk[i] -= r->tq[i];
        }
    }
    return lowrank_range(r->q[b], n, q, (b == 1 ? GTOE_SKETCH_FULL : GTOE_SKETCH_CUT) *
                         sqrt(q / 3.0) * t->tol * t->gmax, rank);
}

/* Round one: Y = G Omega on the segment's columns (r->have of them made
 * before); each block's range, an outside block's from the first
 * GTOE_SKETCH_OUTSIDE columns (all p if they do not suffice), kept to the
 * directions past GTOE_SKETCH_CUT of the bound and two more.  0,
 * GTOE_RETRY (a block's sketch too full for p: more columns, these
 * kept), -1 out of memory, or the operator's error. */
static int gtoe_round_one(gtoe_t *t, gtoe_seg *sg, gtoe_round *r, gtoe_apply apply, void *arg,
                          char *msg)
{
    const int ns = t->ns, L = t->seg_len, p = r->p, h = r->have;
    int b, k, i, rc, rank, q;
    memset(r->x + (size_t)h * (size_t)ns, 0, (size_t)ns * (size_t)(p - h) * sizeof(double));
    for (k = h; k < p; k++)
        for (i = 0; i < L; i++) r->x[(size_t)k * (size_t)ns + (size_t)(sg->s0 + i)] = lowrank_rand(&r->seed);
    if ((rc = apply(arg, p - h, r->x + (size_t)h * (size_t)ns, r->y + (size_t)h * (size_t)ns, msg)))
        return rc;
    r->have = p;
    for (b = 0; b < 3; b++) {
        int first, n;
        gtoe_rows(t, sg, b, &first, &n);
        r->q[b] = NULL;
        r->nc[b] = n;                             /* unit loads on a block kept dense */
        if (n == 0 || (b != 1 && !gtoe_factored(n, p))) continue;
        r->q[b] = r->qbuf + (size_t)first * (size_t)p;
        q = b == 1 || p < GTOE_SKETCH_OUTSIDE ? p : GTOE_SKETCH_OUTSIDE;
        if (gtoe_block_range(t, sg, r, b, first, n, q, &rank)) return -1;
        if (rank > q - GTOE_SKETCH_SPARE && q < p) {
            q = p;                                /* not enough: the whole sketch */
            if (gtoe_block_range(t, sg, r, b, first, n, q, &rank)) return -1;
        }
        /* too full for p: more columns, but at the widest round two judges */
        if (rank > p - GTOE_SKETCH_SPARE && p < GTOE_RANK_MAX) return GTOE_RETRY;
        r->nc[b] = b == 1 || rank + 2 > q ? q : rank + 2;
    }
    return 0;
}

/* Round two's operands: Q_R on the segment, each outside block's Q (or
 * unit loads on its rows), two check vectors on the segment; r->nq set,
 * col[b] where block b's columns start. */
static void gtoe_round_two_x(gtoe_t *t, const gtoe_seg *sg, gtoe_round *r, int col[4])
{
    const int ns = t->ns;
    int b, k, i, c = 0;
    for (b = 0; b < 3; b++) {
        int first, n, nc;
        gtoe_rows(t, sg, b, &first, &n);
        col[b] = c;
        nc = n == 0 ? 0 : r->nc[b];
        memset(r->x + (size_t)c * (size_t)ns, 0, (size_t)nc * (size_t)ns * sizeof(double));
        for (k = 0; k < nc; k++) {
            double *xk = r->x + (size_t)(c + k) * (size_t)ns + (size_t)first;
            if (r->q[b]) memcpy(xk, r->q[b] + (size_t)k * (size_t)n, (size_t)n * sizeof(double));
            else xk[k] = 1.0;
        }
        c += nc;
    }
    col[3] = c;
    memset(r->x + (size_t)c * (size_t)ns, 0, 2 * (size_t)ns * sizeof(double));
    for (k = 0; k < 2; k++)
        for (i = 0; i < t->seg_len; i++) r->x[(size_t)(c + k) * (size_t)ns + (size_t)(sg->s0 + i)] = lowrank_rand(&r->seed);
    r->nq = c + 2;
}

/* The segment's factors from round two's products.  0, or -1 (a rank too
 * high for p, no room). */
static int gtoe_round_two_factors(gtoe_t *t, gtoe_seg *sg, gtoe_round *r, const int col[4])
{
    const int ns = t->ns, L = t->seg_len;
    const double bound = t->tol * t->gmax;
    gtoe_factors *f[3] = { &sg->before, &sg->remainder, &sg->after };
    int b, k, i;
    for (b = 0; b < 3; b++) {
        int first, n, p = r->nc[b];
        double *yb = r->y + (size_t)col[b] * (size_t)ns;
        gtoe_rows(t, sg, b, &first, &n);
        f[b]->rank = 0;
        f[b]->nrow = n;
        f[b]->ncol = L;
        if (n == 0) continue;
        if (!r->q[b]) { if (gtoe_dense_from(t, sg, yb, n, f[b]) < 0) return -1; continue; }
        /* the products' segment rows, packed: [L x p] */
        for (k = 0; k < p; k++) {
            double *ck = r->x + (size_t)k * (size_t)L;     /* round two's x is spent */
            memcpy(ck, yb + (size_t)k * (size_t)ns + (size_t)sg->s0, (size_t)L * sizeof(double));
            if (b == 1) {                                  /* R Q = G Q - T Q */
                gtoe_toeplitz_seg(t, 0, L, r->q[1] + (size_t)k * (size_t)L, r->tq);
                for (i = 0; i < L; i++) ck[i] -= r->tq[i];
            }
        }
        f[b]->rank = b == 1 ? gtoe_sym_from(r->q[1], r->x, L, p, bound, f[b])
                            : gtoe_gen_from(r->q[b], r->x, n, L, p, bound, f[b]);
        if (f[b]->rank < 0) return -1;
    }
    return 0;
}

/* 1 if segment sg's product of x (its seg_len entries) is within 2 tol
 * max|G| |x|_2 of gx = G x on every row, else 0. */
static int gtoe_seg_ok(gtoe_t *t, const gtoe_seg *sg, const double *x, const double *gx)
{
    double x2 = 0, e = 0;
    int i;
    for (i = 0; i < t->seg_len; i++) x2 += x[i] * x[i];
    gtoe_seg_mv_all(t, sg, sg->s0, t->seg_len, x, t->col_y);
    for (i = 0; i < t->ns; i++) e = fmax(e, fabs(t->col_y[i] - gx[i]));
    return e <= 2 * t->tol * t->gmax * sqrt(x2);
}

/* The check: G x (round two's last two products) against the segment's
 * products on every row (gtoe_seg_ok).  0, or -1. */
static int gtoe_round_check(gtoe_t *t, gtoe_seg *sg, gtoe_round *r, const int col[4])
{
    const size_t ns = (size_t)t->ns;
    int k;
    sg->outside_state = GTOE_MADE;
    t->built = 1;                                  /* every block's factors, none dense */
    for (k = 0; k < 2; k++) {
        const double *xk = r->x + (size_t)(col[3] + k) * ns + (size_t)sg->s0;
        memmove(r->x, xk, (size_t)t->seg_len * sizeof(double)); /* round two's x is spent */
        if (!gtoe_seg_ok(t, sg, r->x, r->y + (size_t)(col[3] + k) * ns)) return -1;
    }
    return 0;
}

/* Segment sg's factors with p columns, in the rounds' room r.  0;
 * GTOE_RETRY a sketch too full for p, a rank too high or a failed check
 * (sg's factors freed); -1 out of memory; or the operator's error (msg). */
static int gtoe_build_seg(gtoe_t *t, gtoe_seg *sg, gtoe_round *r, int p, gtoe_apply apply,
                          void *arg, char *msg)
{
    int col[4], rc;
    if (!r->have) r->seed = (uint64_t)0x9e3779b97f4a7c15 ^ (uint64_t)(unsigned)sg->s0 ^ ((uint64_t)p << 40);
    r->p = p;
    if (!(rc = gtoe_round_one(t, sg, r, apply, arg, msg))) {
        r->have = 0;                              /* round two overwrites them */
        gtoe_round_two_x(t, sg, r, col);
        if (!(rc = apply(arg, r->nq, r->x, r->y, msg)))
            rc = gtoe_round_two_factors(t, sg, r, col) || gtoe_round_check(t, sg, r, col) ? GTOE_RETRY : 0;
    }
    if (rc) {
        gtoe_factors_free(&sg->remainder);
        gtoe_factors_free(&sg->before);
        gtoe_factors_free(&sg->after);
    }
    sg->state = sg->outside_state = rc ? GTOE_FAILED : GTOE_MADE;
    return rc;
}

/* The generator from G's middle column, one product.  0 or its error. */
static int gtoe_build_generator(gtoe_t *t, gtoe_apply apply, void *arg, char *msg)
{
    double *x = calloc((size_t)t->ns, sizeof(double)), *y = malloc((size_t)t->ns * sizeof(double));
    int d, rc = -1;
    if (x && y) {
        x[t->mid] = 1.0;
        if (!(rc = apply(arg, 1, x, y, msg))) {
            t->gmax = 0;
            for (d = 0; d <= t->dmax; d++) {
                t->gen[d] = 0.5 * (y[t->mid + d] + y[t->mid - d]);
                t->gmax = fmax(t->gmax, fabs(t->gen[d]));
            }
        }
    }
    free(x);
    free(y);
    return rc;
}

/* The built t's own buffers and spectra.  0 or -1. */
static int gtoe_built_ready(gtoe_t *t)
{
    t->col_x = malloc((size_t)t->ns * sizeof(double));
    t->col_y = malloc((size_t)t->ns * sizeof(double));
    t->col_z = malloc((size_t)t->ns * sizeof(double));
    return t->col_x && t->col_y && t->col_z && !gtoe_spectrum_band(t) ? 0 : -1;
}

/* Segment k's factors from apply's products, *p columns first, half as
 * many again (to a multiple of 8) until they fit (*p: the columns that
 * did), GTOE_RANK_MAX the last try.  0, GTOE_RETRY (none within
 * GTOE_RANK_MAX), -1, or apply's error. */
static int gtoe_build_one(gtoe_t *t, int k, gtoe_round *r, int *p, gtoe_apply apply, void *arg,
                          char *msg)
{
    int rc = GTOE_RETRY;
    r->have = 0;
    for (;;) {
        rc = gtoe_build_seg(t, t->seg + k, r, *p, apply, arg, msg);
        if (rc != GTOE_RETRY || *p >= GTOE_RANK_MAX) break;
        *p = (*p + *p / 2 + 7) / 8 * 8;
        if (*p > GTOE_RANK_MAX) *p = GTOE_RANK_MAX;
    }
    return rc;
}

/* The segments made from the scaffold checked against G itself: two
 * random loads on each, one batch of products; bad[k] set where the error
 * passes 2 tol max|G| |x|_2.  0, -1, or apply's error. */
static int gtoe_build_verify(gtoe_t *t, const char *from_peel, gtoe_apply apply, void *arg,
                             char *msg, char *bad)
{
    const size_t ns = (size_t)t->ns, L = (size_t)t->seg_len;
    double *x = calloc(ns * 2 * (size_t)t->nseg, sizeof(double));
    double *y = malloc(ns * 2 * (size_t)t->nseg * sizeof(double));
    uint64_t seed = 0x452821e638d01377u;
    int k, j, rc = -1, nc = 0;
    size_t i;
    if (x && y) {
        for (k = 0; k < t->nseg; k++)
            for (j = 0; j < 2 && from_peel[k]; j++, nc++)
                for (i = 0; i < L; i++) x[(size_t)nc * ns + (size_t)t->seg[k].s0 + i] = lowrank_rand(&seed);
        rc = nc ? apply(arg, nc, x, y, msg) : 0;
    }
    for (k = 0, nc = 0; !rc && k < t->nseg; k++)
        for (j = 0; j < 2 && from_peel[k]; j++, nc++)
            if (!gtoe_seg_ok(t, t->seg + k, x + (size_t)nc * ns + (size_t)t->seg[k].s0, y + (size_t)nc * ns))
                bad[k] = 1;
    free(x);
    free(y);
    return rc;
}

gtoe_t *gtoe_build(int ns, double tol, gtoe_apply apply, void *arg, int *info, char *msg)
{
    gtoe_t *t;
    gtoe_hbs *hb;
    gtoe_peel *h = NULL;
    gtoe_round r;
    char *from_peel, *bad;
    int k, rc = 0, last = 0, p = GTOE_BUILD_COLS, p0;
    *info = -1;
    if (!(tol > 0) || ns < GTOE_BUILD_MIN) { *info = GTOE_NO_BUILD; return NULL; }
    if (!(t = gtoe_layout(ns, tol))) return NULL;
    if ((rc = gtoe_build_generator(t, apply, arg, msg)) || (rc = gtoe_built_ready(t))) {
        *info = rc;
        return gtoe_free(t);
    }
    /* the segments from the scaffold's products (no solve each), else, or
     * where they fail, from G's own; each segment's first try with the
     * columns its neighbour needed (their ranks are alike) */
    hb = gtoe_hbs_build(ns, GTOE_SCAFFOLD_TOL * tol * t->gmax, apply, arg, &rc, msg);
    if (!hb && rc == GTOE_NO_BUILD)              /* ranks past the samples: peel */
        h = gtoe_peel_build(ns, GTOE_SCAFFOLD_TOL * tol * t->gmax, apply, arg, &rc, msg);
    if (!hb && !h && rc != GTOE_NO_BUILD) { *info = rc; return gtoe_free(t); }
    if (hb || h) apply(arg, 0, NULL, NULL, msg);   /* no solve until the check */
    from_peel = calloc(2 * (size_t)t->nseg, 1);
    if (!from_peel || gtoe_round_alloc(t, &r)) {
        free(from_peel);
        gtoe_hbs_free(hb);
        gtoe_peel_free(h);
        return gtoe_free(t);
    }
    bad = from_peel + t->nseg;
    for (k = 0, rc = 0; k < t->nseg && !rc; k++) {
        last = k;
        p0 = p;
        rc = hb ? gtoe_build_one(t, k, &r, &p, gtoe_hbs_apply, hb, msg)
           : h ? gtoe_build_one(t, k, &r, &p, gtoe_peel_apply, h, msg) : GTOE_RETRY;
        if (!rc) from_peel[k] = 1;
        else if (rc == GTOE_RETRY) {
            p = p0;
            rc = gtoe_build_one(t, k, &r, &p, apply, arg, msg);
        }
    }
    hb = gtoe_hbs_free(hb);
    h = gtoe_peel_free(h);
    gtoe_round_free(&r);                          /* the check's solves need the room */
    t->built = 1;
    if (!rc) rc = gtoe_build_verify(t, from_peel, apply, arg, msg, bad);
    for (k = 0; k < t->nseg && !rc; k++)
        if (bad[k]) {
            p = GTOE_BUILD_COLS;
            if (!r.x && gtoe_round_alloc(t, &r)) rc = -1;
            else rc = gtoe_build_one(t, last = k, &r, &p, apply, arg, msg);
        }
    free(from_peel);
    gtoe_round_free(&r);
    if (rc == GTOE_RETRY)
        snprintf(msg, GTOE_MSG, "the compressed G: segment %d (nodes %d-%d) has no factors "
                 "of rank below %d within %.3g of max|G|", last + 1, t->seg[last].s0,
                 t->seg[last].s0 + t->seg_len - 1, GTOE_RANK_MAX, tol);
    *info = rc == GTOE_RETRY ? GTOE_NO_BUILD : rc;
    return rc ? gtoe_free(t) : t;
}

/* The built form's file: a header (format, ns, tol, gmax), the generator,
 * then each segment's three factors (rank, rows, columns, u, v). */
static int gtoe_write_factors(const gtoe_factors *f, FILE *fp)
{
    int h[3] = { f->rank, f->nrow, f->ncol }, bad;
    size_t r = f->rank > 0 ? (size_t)f->rank : 0;
    bad = fwrite(h, sizeof h, 1, fp) != 1;
    if (!bad && r) {
        bad |= fwrite(f->u, sizeof(double), (size_t)f->nrow * r, fp) != (size_t)f->nrow * r;
        bad |= fwrite(f->v, sizeof(double), (size_t)f->ncol * r, fp) != (size_t)f->ncol * r;
    }
    return bad;
}

static int gtoe_read_factors(gtoe_factors *f, int nrow, int ncol, FILE *fp)
{
    int h[3];
    size_t r;
    if (fread(h, sizeof h, 1, fp) != 1 || h[0] < 0 || h[0] > GTOE_RANK_MAX || h[1] != nrow ||
        h[2] != ncol)
        return 1;
    f->nrow = nrow;
    f->ncol = ncol;
    f->rank = h[0];
    if (nrow == 0) return h[0] != 0;
    if (gtoe_factors_alloc(f, h[0])) return 1;
    r = (size_t)h[0];
    return fread(f->u, sizeof(double), (size_t)nrow * r, fp) != (size_t)nrow * r ||
           fread(f->v, sizeof(double), (size_t)ncol * r, fp) != (size_t)ncol * r;
}

int gtoe_write(const gtoe_t *t, FILE *fp)
{
    int h[2] = { GTOE_FORMAT, t->ns }, k, bad;
    double v[2] = { t->tol, t->gmax };
    if (!t->built) return 1;
    bad = fwrite(h, sizeof h, 1, fp) != 1 || fwrite(v, sizeof v, 1, fp) != 1 ||
          fwrite(t->gen, sizeof(double), (size_t)t->dmax + 1, fp) != (size_t)t->dmax + 1;
    for (k = 0; k < t->nseg && !bad; k++)
        bad = gtoe_write_factors(&t->seg[k].before, fp) ||
              gtoe_write_factors(&t->seg[k].remainder, fp) ||
              gtoe_write_factors(&t->seg[k].after, fp);
    return bad;
}

gtoe_t *gtoe_read(int ns, double tol, FILE *fp)
{
    int h[2], k, bad;
    double v[2];
    gtoe_t *t;
    if (fread(h, sizeof h, 1, fp) != 1 || fread(v, sizeof v, 1, fp) != 1 || h[0] != GTOE_FORMAT ||
        h[1] != ns || v[0] != tol || !(t = gtoe_layout(ns, tol)))
        return NULL;
    t->gmax = v[1];
    bad = fread(t->gen, sizeof(double), (size_t)t->dmax + 1, fp) != (size_t)t->dmax + 1 ||
          gtoe_built_ready(t);
    for (k = 0; k < t->nseg && !bad; k++) {
        gtoe_seg *sg = t->seg + k;
        const int L = t->seg_len;
        bad = gtoe_read_factors(&sg->before, sg->s0, L, fp) ||
              gtoe_read_factors(&sg->remainder, L, L, fp) ||
              gtoe_read_factors(&sg->after, ns - sg->s0 - L, L, fp);
        sg->state = sg->outside_state = GTOE_MADE;
    }
    t->built = 1;
    return bad ? gtoe_free(t) : t;
}

size_t gtoe_bytes(const gtoe_t *t)
{
    size_t b = 0;
    int k, j;
    if (!t) return 0;
    b += ((size_t)t->dmax + 1 + 3 * (size_t)t->nfft_all + 3 * (size_t)t->ns) * sizeof(double);
    for (k = 0; k < t->nseg; k++) {
        const gtoe_factors *f[3] = { &t->seg[k].before, &t->seg[k].remainder, &t->seg[k].after };
        for (j = 0; j < 3; j++)
            if (f[j]->rank > 0) b += (size_t)f[j]->rank * (size_t)(f[j]->nrow + f[j]->ncol) * sizeof(double);
    }
    return b;
}

