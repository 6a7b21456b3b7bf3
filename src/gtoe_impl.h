/* gtoe_impl.h -- the gtoe module's private parts, shared by gtoe.c (the
 * layout, the FFTs, the products, the blocks) and gtoe_make.c (the
 * factors: from G whole, made when a window first needs them, or built
 * without G from products with it; their file format).  Only gtoe*.c
 * include it.
 */
#ifndef RECIP_GTOE_IMPL_H
#define RECIP_GTOE_IMPL_H

#include "gtoe.h"

#include <stdint.h>

#define GTOE_COLS_FIRST 16   /* the range finder's first try: 16 columns without a
                                power iteration, then twice as many with one */
#define GTOE_COLS_SEGMENT 32 /* columns at most, the largest rank a segment may
                                have + 1 (measured at tol 1e-10: 10 on the inner
                                2056-node segments of a 4111-node fine zone, 21
                                on the two at its ends) */
#define GTOE_COLS_OUTSIDE 64 /* the same for the rows outside a segment (measured:
                                23-26 at 1e-10, next to the segment); blocks of
                                fewer rows stay dense */
#define GTOE_MAX_LOG2 30
#define GTOE_RANK_MAX 128    /* the largest rank any factor has (gtoe_build's widest sketch) */

#define GTOE_RETRY (-3)      /* a build's step to take again with more columns */

/* A factorization's state: made when a window first needs it. */
enum { GTOE_NOT_MADE, GTOE_MADE, GTOE_FAILED /* dgemv serves */ };

/* A block of nrow x ncol ~ u v^T: u [nrow x rank], v [ncol x rank],
 * column-major. */
typedef struct {
    int rank;
    int nrow, ncol;
    double *u, *v;
} gtoe_factors;

/* A segment of seg_len nodes from s0: R = G - T on its block, and G on
 * the rows outside it (its columns). */
typedef struct {
    int s0;                  /* first node */
    int state;               /* of remainder */
    gtoe_factors remainder;  /* R(s0+i, s0+j) ~ sum_k u(i,k) v(j,k) */
    int outside_state;       /* of before and after */
    gtoe_factors before;     /* G(0:s0, seg), the rows before the segment */
    gtoe_factors after;      /* G(s0+seg_len:ns, seg), the rows after it */
} gtoe_seg;

struct gtoe {
    const double *g;         /* G whole, column-major (ld ns), when made from it; */
    const char *done;        /* [ns] its columns made (NULL: built, no G) */
    int ns, mid, dmax;       /* generator gen(d), 0 <= d <= dmax, about node mid */
    int seg_len, seg_stride, nseg;
    gtoe_seg *seg;
    double tol, gmax;
    double *gen;             /* [dmax+1] */
    int nfft_window_max;     /* largest window FFT, nfft_window_max/2 <= dmax */
    int nfft_all;            /* the all-rows FFT, 2 nfft_window_max > 2 dmax */
    gtoe_cpx *twiddle;       /* [nfft_all/2] twiddles of nfft_all points */
    gtoe_cpx *twiddle_stage; /* [nfft_all] [h + j] = exp(-i pi j/h), j < h: each stage's own */
    int *bitrev[GTOE_MAX_LOG2 + 1];             /* [2^k] bit reversal of k bits */
    double *spectrum[GTOE_MAX_LOG2 + 1];        /* [N] the circulant's (real) spectrum, N = 2^k */
    double *spectrum_bitrev[GTOE_MAX_LOG2 + 1]; /* the same in bit-reversed order */
    double *spectrum_band;   /* [nfft_all] that of gen(d) for d <= dmax and 0 beyond */
    gtoe_cpx *fft_buf;       /* [nfft_all] */
    long nmv_window, nmv_all, nmv_back; /* gtoe_stats */
    int built;               /* 1: made whole without G (gtoe_build, gtoe_read): every
                                segment made, no G behind it; the products no
                                segment's FFT serves go by segments' columns */
    double *col_x, *col_y, *col_z; /* [ns] each: the products by pieces' work
                                (built only) */
};

/* The layout of a fine zone of ns nodes (segments, generator, FFTs), no
 * factor made.  NULL if out of memory. */
gtoe_t *gtoe_layout(int ns, double tol);

/* Free f's factors (f itself is the caller's). */
void gtoe_factors_free(gtoe_factors *f);

/* u and v of f for rank r (at least one column each).  0 or -1. */
int gtoe_factors_alloc(gtoe_factors *f, int r);

/* y += u (v(off:off+n, :)^T x) for the factors f; c has f->rank doubles. */
void gtoe_factors_mv(const gtoe_factors *f, int off, int n, const double *x, double *c,
                     double *y);

/* A symmetric A ~ Q B Q^T from Q (m x p) and A Q (the eigenvalues of
 * B = Q^T A Q above bound), and a general A (m x L) ~ Q Q^T A from Q and
 * C = A^T Q (its singular values above bound; C overwritten): f's
 * factors and rank, or -1 (a rank of p - 1, p, or no room).
 * gtoe_make.c. */
int gtoe_sym_from(const double *q, const double *aq, int m, int p, double bound,
                  gtoe_factors *f);
int gtoe_gen_from(const double *q, double *c, int m, int L, int p, double bound,
                  gtoe_factors *f);

/* The generator from G's middle column, once G is whole.  0, or 1 when
 * its columns are not all made yet (a built t: 0). */
int gtoe_generator(gtoe_t *t);

/* A segment's factors from G whole, made when a window needs them. */
void gtoe_make_remainder(gtoe_t *t, gtoe_seg *sg);
void gtoe_make_outside(gtoe_t *t, gtoe_seg *sg);

/* log2 of n = 2^k. */
int gtoe_log2(int n);

/* The spectrum of the band circulant of nfft_all points.  0 or -1. */
int gtoe_spectrum_band(gtoe_t *t);

/* y = T x on the seg_len rows of a segment for x on its columns off..
 * off+n-1, by the band circulant's FFT (gtoe_spectrum_band made). */
void gtoe_toeplitz_seg(gtoe_t *t, int off, int n, const double *x, double *y);

/* y = G(:, i0:i0+n) x on all ns rows with segment sg, which covers the
 * columns (its outside factors made, the band spectrum made). */
void gtoe_seg_mv_all(gtoe_t *t, const gtoe_seg *sg, int i0, int n, const double *x, double *y);

/* Node k of level l of the scaffolds' trees (ns nodes halved l times):
 * nodes lo .. lo + n - 1.  gtoe_peel.c. */
void gtoe_tree_node(int ns, int l, int k, int *lo, int *n);

/* The hierarchical scaffold of G built by peeling (gtoe_peel.c): from
 * products G X by apply, its blocks cut at bound (absolute).  NULL with
 * *info -1 out of memory, GTOE_NO_BUILD (a level's ranks past
 * GTOE_RANK_MAX), or apply's error. */
typedef struct gtoe_peel gtoe_peel;
gtoe_peel *gtoe_peel_build(int ns, double bound, gtoe_apply apply, void *arg, int *info,
                           char *msg);
gtoe_peel *gtoe_peel_free(gtoe_peel *h);

/* gtoe_apply of the scaffold: y = H x for p vectors, no solve. */
int gtoe_peel_apply(void *h, int p, const double *x, double *y, char *msg);

/* The scaffold's largest rank, and its levels in *nlev. */
int gtoe_peel_rank(const gtoe_peel *h, int *nlev);

/* The nested-basis scaffold of G (gtoe_hbs.c): from batches of random
 * products G X by apply, its bases cut at bound (absolute), checked on a
 * few more products to within bound |x|_2.  NULL with *info -1 out of
 * memory, GTOE_NO_BUILD (its ranks need more than GTOE_HBS_S_MAX samples,
 * or it fails its check), or apply's error. */
typedef struct gtoe_hbs gtoe_hbs;
gtoe_hbs *gtoe_hbs_build(int ns, double bound, gtoe_apply apply, void *arg, int *info, char *msg);
gtoe_hbs *gtoe_hbs_free(gtoe_hbs *h);

/* gtoe_apply of the nested-basis scaffold: y = H x for p vectors. */
int gtoe_hbs_apply(void *h, int p, const double *x, double *y, char *msg);

/* The nested-basis scaffold's largest rank, its levels in *nlev and the
 * samples it took in *s. */
int gtoe_hbs_rank(const gtoe_hbs *h, int *nlev, int *s);

/* The usable segment centred nearest the window i0..i0+n-1, its factors
 * made; NULL if none. */
gtoe_seg *gtoe_pick(gtoe_t *t, int i0, int n);

#endif
