/* band.h -- symmetric and general band matrices in LAPACK storage.
 *
 * Symmetric positive band (dpbtrf/dpbtrs, upper triangle stored):
 *
 *     AB(kd+1+i-j, j) = A(i,j)    for max(1,j-kd) <= i <= j    (1-based)
 *     ab[(kd+i-j) + j*ldab]       for max(0,j-kd) <= i <= j    (0-based)
 *
 * with ldab = kd+1.  General band for dgbtrf/dgbtrs, kl = ku = kd:
 *
 *     AB(kl+ku+1+i-j, j) = A(i,j) for max(1,j-ku) <= i <= min(n,j+kl)
 *
 * with ldab = 2*kl+ku+1 (the first kl rows are fill-in space for LU).
 */
#ifndef RECIP_BAND_H
#define RECIP_BAND_H

typedef struct {
    int n;          /* order */
    int kd;         /* half-bandwidth (super-diagonals) */
    int ldab;       /* leading dimension: kd+1 (sym) or 3*kd+1 (general) */
    int general;    /* 0: symmetric upper storage, 1: general LU storage */
    int factored;   /* set by band_factor */
    int *ipiv;      /* pivots of the general LU (NULL for symmetric) */
    double *ab;     /* ldab * n entries, column-major */
} band_t;

/* Allocate a zero n-by-n band matrix of half-bandwidth kd; general = 1 for
 * LU storage.  Returns NULL on bad arguments or out of memory. */
band_t *band_alloc(int n, int kd, int general);

/* Free b; returns NULL. */
band_t *band_free(band_t *b);

/* Set every entry to zero and clear the factored flag. */
void band_zero(band_t *b);

/* A(i,j) += v (0-based).  Symmetric storage takes i <= j only; callers
 * add the upper triangle.  Out-of-band entries are a caller bug. */
void band_add(band_t *b, int i, int j, double v);

/* Return A(i,j) (0-based, either triangle); 0 outside the band. */
double band_get(const band_t *b, int i, int j);

/* dst = alpha*src + D, src symmetric, dst general of the same n and kd:
 * the indefinite tangent alpha*K1 + diag(d) (d may be NULL). */
int band_sym_to_gen(band_t *dst, const band_t *src, double alpha,
                    const double *d);

/* Factor in place: dpbtrf (symmetric) or dgbtrf (general).
 * Returns LAPACK's INFO: 0 ok, > 0 the 1-based index of the failing pivot. */
int band_factor(band_t *b);

/* x = A\x with the factor of b, nrhs right-hand sides of length n stored
 * one after the other.  Returns INFO (0 ok), -2 out of memory.  With
 * BAND_NRHS_BLOCKED or more right-hand sides a symmetric factor is applied
 * by kd-by-kd blocks read in place (dtrsm, dtrmm, dgemm: level 3) instead
 * of dpbtrs's one banded triangular solve per right-hand side. */
#define BAND_NRHS_BLOCKED 4
int band_solve(const band_t *b, double *x, int nrhs);

/* The same on x^T for a symmetric factor: xt holds the nrhs right-hand
 * sides row by row, xt[i*nrhs + c] = x(i, c), so that a block of rows is
 * contiguous.  Returns 0, -1 (b not a factored symmetric band, or nrhs <
 * 1), -2 out of memory.  For the many right-hand sides of G's build. */
int band_solve_t(const band_t *b, double *xt, int nrhs);

/* The same with dpbtrs always (the reference for the blocked solve). */
int band_solve_pbtrs(const band_t *b, double *x, int nrhs);

/* Dense copy d (leading dimension m) of rows r0..r0+m-1, columns
 * c0..c0+k-1 of the upper factor U of a factored symmetric b (zero outside
 * the band and below the diagonal). */
void band_ublock(const band_t *b, int r0, int m, int c0, int k, double *d);

/* y = alpha*A*x + beta*y for unfactored b (dsbmv or dgbmv). */
void band_mv(const band_t *b, double alpha, const double *x, double beta,
             double *y);

/* Make dof k of symmetric b a Dirichlet row: zero its row and column
 * off the diagonal, keep the diagonal (the system stays SPD). */
void band_dirichlet(band_t *b, int k);

/* Dense column-major copy of A (n*n doubles, caller frees); for tests. */
double *band_to_dense(const band_t *b);

#endif
