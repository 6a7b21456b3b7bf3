/* gtoe_make.c -- the factors of gtoe's segments (see gtoe.h): a randomized
 * range finder, then an SVD (or, for the symmetric remainder, the
 * eigenvectors of its projection), cut at tol max|G| and checked on random
 * vectors before they serve.  From G whole (a window's segment made when it
 * first needs it), or built without G from products G X (gtoe_build); and
 * the built form's file format (gtoe_write, gtoe_read). */
#include "gtoe_impl.h"
#include "lapack.h"
#include "lowrank.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The generator from G's middle column, once G is whole.  0, or 1 when
 * its columns are not all made yet. */
int gtoe_generator(gtoe_t *t)
{
    const size_t ns = (size_t)t->ns, mid = (size_t)t->mid;
    int d;
    if (t->gen[0] >= 0) return 0;
    for (d = 0; d < t->ns; d++)
        if (!t->done[d]) return 1;
    t->gmax = 0;
    for (d = 0; d <= t->dmax; d++) {
        t->gen[d] = 0.5 * (t->g[mid * ns + mid + (size_t)d] + t->g[mid * ns + mid - (size_t)d]);
        t->gmax = fmax(t->gmax, fabs(t->gen[d]));
    }
    for (d = 0; d < t->ns; d++) t->gmax = fmax(t->gmax, fabs(t->g[(size_t)d * ns + (size_t)d]));
    return 0;
}

/* A block of G to factor: nrow x ncol at a (leading dimension lda), the
 * singular values (|eigenvalues|) above bound kept, the random vectors
 * from *seed. */
typedef struct {
    const double *a;
    int lda, nrow, ncol;
    int symmetric;     /* a = a^T (nrow = ncol): factors with u v^T symmetric */
    double bound;
    uint64_t *seed;
} gtoe_block;

/* gtoe_lowrank's work for ncols random columns (a sketch of the block). */
typedef struct {
    int ncols;
    double *omega;     /* [big*ncols] the random columns */
    double *q;         /* [big*ncols] the range's orthonormal basis Q */
    double *c;         /* [big*ncols] A Q or A^T Q; then the check's vectors */
} gtoe_sketch;         /* big = max(nrow, ncol) */

static void gtoe_sketch_free(gtoe_sketch *sk)
{
    free(sk->omega);
}

/* sk's room for ncols columns on blk.  0 or -1 (then sk freed). */
static int gtoe_sketch_alloc(gtoe_sketch *sk, const gtoe_block *blk, int ncols)
{
    const int big = blk->nrow > blk->ncol ? blk->nrow : blk->ncol;
    const int p = ncols;
    sk->ncols = ncols;
    sk->omega = malloc(3 * (size_t)big * (size_t)p * sizeof(double));
    if (!sk->omega) return -1;
    sk->q = sk->omega + (size_t)big * (size_t)p;
    sk->c = sk->q + (size_t)big * (size_t)p;
    return 0;
}

/* Q = orth(A Omega), or with power orth(A A^T orth(A Omega)): the
 * randomized range finder.  0 or -1. */
static int gtoe_range(const gtoe_block *blk, gtoe_sketch *sk, int power)
{
    const double one = 1.0, zero = 0.0;
    const int m = blk->nrow, L = blk->ncol, p = sk->ncols;
    int k;
    for (k = 0; k < L * p; k++) sk->omega[k] = lowrank_rand(blk->seed);
    dgemm_("N", "N", &m, &p, &L, &one, blk->a, &blk->lda, sk->omega, &L, &zero, sk->q, &m);
    if (lowrank_orth(sk->q, m, p)) return -1;
    if (power) {
        dgemm_("T", "N", &L, &p, &m, &one, blk->a, &blk->lda, sk->q, &m, &zero, sk->c, &L);
        dgemm_("N", "N", &m, &p, &L, &one, blk->a, &blk->lda, sk->c, &L, &zero, sk->q, &m);
        if (lowrank_orth(sk->q, m, p)) return -1;
    }
    return 0;
}

/* u and v of f for rank r (at least one column each).  0 or -1. */
int gtoe_factors_alloc(gtoe_factors *f, int r)
{
    f->u = malloc((size_t)f->nrow * (size_t)(r > 0 ? r : 1) * sizeof(double));
    f->v = malloc((size_t)f->ncol * (size_t)(r > 0 ? r : 1) * sizeof(double));
    return f->u && f->v ? 0 : -1;
}

/* A symmetric A ~ Q B Q^T from Q (m x p) and A Q: B = Q^T A Q = W Lambda
 * W^T, u = Q W Lambda, v = Q W on the eigenvalues above bound (u v^T
 * symmetric as A is).  The rank, or -1 (p - 1 or more, no room). */
int gtoe_sym_from(const double *q, const double *aq, int m, int p, double bound,
                  gtoe_factors *f)
{
    const double one = 1.0, zero = 0.0;
    double *b = malloc((size_t)p * (size_t)p * sizeof(double)), *ev = malloc((size_t)p * sizeof(double));
    double *wk = NULL, wq;
    int *ord = malloc((size_t)p * sizeof(int)), i, j, k, r = -1, info = 1, lwork = -1;
    if (b && ev && ord) {
        dgemm_("T", "N", &p, &p, &m, &one, q, &m, aq, &m, &zero, b, &p);
        for (j = 0; j < p; j++)
            for (i = 0; i < j; i++)
                b[(size_t)i + (size_t)j * (size_t)p] = b[(size_t)j + (size_t)i * (size_t)p] =
                    0.5 * (b[(size_t)i + (size_t)j * (size_t)p] + b[(size_t)j + (size_t)i * (size_t)p]);
        dsyev_("V", "U", &p, b, &p, ev, &wq, &lwork, &info);
        lwork = (int)wq;
        if (!info && (wk = malloc((size_t)lwork * sizeof(double))))
            dsyev_("V", "U", &p, b, &p, ev, wk, &lwork, &info);
        else info = 1;
    }
    if (!info) {
        for (k = 0, r = 0; k < p; k++)
            if (fabs(ev[k]) > bound) ord[r++] = k;
        f->nrow = f->ncol = m;
        if (r >= p - 1 || gtoe_factors_alloc(f, r)) r = -1;
        if (r > 0) {                       /* v = Q W(:, ord), u = v lambda */
            for (k = 0; k < r; k++)            /* the kept vectors first, in place */
                if (ord[k] != k) memcpy(b + (size_t)k * (size_t)p, b + (size_t)ord[k] * (size_t)p, (size_t)p * sizeof(double));
            dgemm_("N", "N", &m, &r, &p, &one, q, &m, b, &p, &zero, f->v, &m);
            for (k = 0; k < r; k++)
                for (i = 0; i < m; i++) f->u[(size_t)k * (size_t)m + (size_t)i] = f->v[(size_t)k * (size_t)m + (size_t)i] * ev[ord[k]];
        }
    }
    free(b); free(ev); free(ord); free(wk);
    return r;
}

/* A (m x L) ~ Q Q^T A = Q C^T from Q (m x p) and C = A^T Q (L x p) =
 * Uc S Vt: u = Q Vt^T, v = Uc S on the singular values above bound.  C is
 * overwritten.  The rank, or -1 (p, no room). */
int gtoe_gen_from(const double *q, double *c, int m, int L, int p, double bound,
                  gtoe_factors *f)
{
    double *sv = malloc((size_t)p * sizeof(double)), *uc = malloc((size_t)L * (size_t)p * sizeof(double));
    double *vt = malloc((size_t)p * (size_t)p * sizeof(double));
    const double one = 1.0, zero = 0.0;
    int i, k = -1, r;
    if (sv && uc && vt && !lowrank_svd(L, p, c, sv, uc, vt)) {   /* L >= p */
        for (k = 0; k < p && sv[k] > bound; k++) {}
        f->nrow = m;
        f->ncol = L;
        if (k == p || gtoe_factors_alloc(f, k)) k = -1;
        if (k > 0)                    /* u = Q Vt(0:k, :)^T */
            dgemm_("N", "T", &m, &k, &p, &one, q, &m, vt, &p, &zero, f->u, &m);
        for (r = 0; r < k; r++)
            for (i = 0; i < L; i++) f->v[(size_t)r * (size_t)L + (size_t)i] = sv[r] * uc[(size_t)r * (size_t)L + (size_t)i];
    }
    free(sv); free(uc); free(vt);
    return k;
}

/* A symmetric block: gtoe_sym_from on A Q (u v^T symmetric as A is: a
 * non-symmetric compliance would make an elastic contact lose energy
 * around a cycle, 1e-8 of W_hat at 1e-10 of max|G|). */
static int gtoe_factor_symmetric(const gtoe_block *blk, gtoe_sketch *sk, gtoe_factors *f)
{
    const double one = 1.0, zero = 0.0;
    const int m = blk->nrow, L = blk->ncol, p = sk->ncols;
    dgemm_("N", "N", &m, &p, &L, &one, blk->a, &blk->lda, sk->q, &m, &zero, sk->c, &m);
    return gtoe_sym_from(sk->q, sk->c, m, p, blk->bound, f);
}

/* A general block: gtoe_gen_from on C = A^T Q. */
static int gtoe_factor_general(const gtoe_block *blk, gtoe_sketch *sk, gtoe_factors *f)
{
    const double one = 1.0, zero = 0.0;
    const int m = blk->nrow, L = blk->ncol, p = sk->ncols;
    dgemm_("T", "N", &L, &p, &m, &one, blk->a, &blk->lda, sk->q, &m, &zero, sk->c, &L);
    return gtoe_gen_from(sk->q, sk->c, m, L, p, blk->bound, f);
}

/* f checked on two random x: max |A x - u v^T x| <= 2 bound |x|_2 (the
 * truncation alone gives s_r |x|_2 <= bound |x|_2).  0, or -1 when it
 * fails (the second x not drawn then). */
static int gtoe_factors_check(const gtoe_block *blk, gtoe_sketch *sk, const gtoe_factors *f)
{
    const double one = 1.0, zero = 0.0;
    const int m = blk->nrow, L = blk->ncol, r = f->rank;
    int pass, i, j, k;
    for (pass = 0; pass < 2; pass++) {
        double *x = sk->c, *y = sk->c + L, x2 = 0, e;
        for (i = 0; i < L; i++) { x[i] = lowrank_rand(blk->seed); x2 += x[i] * x[i]; }
        dgemv_("N", &m, &L, &one, blk->a, &blk->lda, x, &(int){1}, &zero, y, &(int){1});
        for (k = 0; k < r; k++) {
            double ck = 0;
            for (j = 0; j < L; j++) ck += f->v[(size_t)k * (size_t)L + (size_t)j] * x[j];
            for (i = 0; i < m; i++) y[i] -= f->u[(size_t)k * (size_t)m + (size_t)i] * ck;
        }
        for (e = 0, i = 0; i < m; i++) e = fmax(e, fabs(y[i]));
        if (!(e <= 2 * blk->bound * sqrt(x2))) return -1;
    }
    return 0;
}

/* blk ~ f->u f->v^T from ncols random columns (with one power iteration
 * if power): a randomized range finder, then the SVD of A^T Q, or for a
 * symmetric block the eigenvectors of Q^T A Q; the singular values above
 * blk->bound kept, then checked on two random x.  Returns the rank r,
 * also in f->rank (f->u, f->v allocated), or -1: a rank of ncols or
 * more, a failed check, no room (f->u = f->v = NULL). */
static int gtoe_lowrank(const gtoe_block *blk, int ncols, int power, gtoe_factors *f)
{
    gtoe_sketch sk;
    int r = -1;
    f->u = f->v = NULL;
    f->nrow = blk->nrow;
    f->ncol = blk->ncol;
    if (blk->nrow >= ncols && blk->ncol >= ncols && !gtoe_sketch_alloc(&sk, blk, ncols)) {
        if (!gtoe_range(blk, &sk, power))
            r = blk->symmetric ? gtoe_factor_symmetric(blk, &sk, f)
                               : gtoe_factor_general(blk, &sk, f);
        f->rank = r;
        if (r >= 0 && gtoe_factors_check(blk, &sk, f)) r = -1;
        gtoe_sketch_free(&sk);
    }
    if (r < 0) gtoe_factors_free(f);
    f->rank = r;
    return r;
}

/* gtoe_lowrank with GTOE_COLS_FIRST columns, then twice as many with a
 * power iteration, up to max_cols: the rank, or -1. */
static int gtoe_lowrank_adapt(const gtoe_block *blk, int max_cols, gtoe_factors *f)
{
    int p, r = -1;
    for (p = GTOE_COLS_FIRST; p <= max_cols && r < 0; p *= 2)
        r = gtoe_lowrank(blk, p, p > GTOE_COLS_FIRST, f);
    return r;
}

/* Segment sg's factors of R = G - T on its block; state GTOE_FAILED if
 * they fail (no room, a rank of GTOE_COLS_SEGMENT or more, the check):
 * dgemv serves its windows. */
void gtoe_make_remainder(gtoe_t *t, gtoe_seg *sg)
{
    const int L = t->seg_len, s0 = sg->s0;
    uint64_t seed = (uint64_t)0x9e3779b97f4a7c15 ^ (uint64_t)(unsigned)s0;
    double *rm = malloc((size_t)L * (size_t)L * sizeof(double));
    gtoe_block blk;
    int i, j;
    sg->state = GTOE_FAILED;
    if (!rm) return;
    for (j = 0; j < L; j++)
        for (i = 0; i < L; i++)
            rm[(size_t)j * (size_t)L + (size_t)i] =
                t->g[(size_t)(s0 + j) * (size_t)t->ns + (size_t)(s0 + i)] - t->gen[i > j ? i - j : j - i];
    blk = (gtoe_block){ rm, L, L, L, 1, t->tol * t->gmax, &seed };
    if (gtoe_lowrank_adapt(&blk, GTOE_COLS_SEGMENT, &sg->remainder) >= 0) sg->state = GTOE_MADE;
    free(rm);
}

/* Segment sg's factors of G on the rows outside it (its columns): smooth
 * there, of low rank even next to the segment.  Blocks of fewer rows than
 * GTOE_COLS_OUTSIDE stay dense (rank 0, dgemv on them).  outside_state
 * GTOE_MADE, or GTOE_FAILED. */
void gtoe_make_outside(gtoe_t *t, gtoe_seg *sg)
{
    const int L = t->seg_len, s0 = sg->s0, nafter = t->ns - s0 - L;
    uint64_t seed = (uint64_t)0x7f4a7c159e3779b9 ^ (uint64_t)(unsigned)s0;
    const double bound = t->tol * t->gmax, *g = t->g;
    gtoe_block blk;
    sg->outside_state = GTOE_FAILED;
    sg->before.rank = sg->after.rank = 0;
    blk = (gtoe_block){ g + (size_t)s0 * (size_t)t->ns, t->ns, s0, L, 0, bound, &seed };
    if (s0 >= GTOE_COLS_OUTSIDE && gtoe_lowrank_adapt(&blk, GTOE_COLS_OUTSIDE, &sg->before) < 0)
        return;
    blk = (gtoe_block){ g + (size_t)s0 * (size_t)t->ns + (size_t)(s0 + L), t->ns, nafter, L, 0,
                        bound, &seed };
    if (nafter >= GTOE_COLS_OUTSIDE &&
        gtoe_lowrank_adapt(&blk, GTOE_COLS_OUTSIDE, &sg->after) < 0)
        return;
    sg->outside_state = GTOE_MADE;
}
