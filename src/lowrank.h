/* lowrank.h -- what the randomized low-rank factorizations share (gtoe's
 * segments and scaffold, hodlr's off-diagonal blocks): the sketches' random
 * numbers, the range's orthonormal basis, and the SVD of a projection. */
#ifndef RECIP_LOWRANK_H
#define RECIP_LOWRANK_H

#include <stdint.h>

/* Uniform in [-1, 1) from a seeded xorshift state: the same sketches from
 * the same seed, run after run. */
double lowrank_rand(uint64_t *s);

/* q = an orthonormal basis of the columns of q (L x p, leading dimension
 * L), by QR.  0, or -1 (out of memory or a LAPACK error). */
int lowrank_orth(double *q, int L, int p);

/* q (L x p, L >= p) = an orthonormal basis of its columns' range, in the
 * order of the columns' singular values (QR, then the SVD of R): *r of
 * them pass cut, and q's first *r columns span those directions.  0, or
 * -1 (out of memory or a LAPACK error). */
int lowrank_range(double *q, int L, int p, double cut, int *r);

/* a (m x n, leading dimension m) = u diag(s) vt, the thin SVD by dgesdd
 * (k = min(m, n)): s [k] descending, u [m x k] (leading dimension m), vt
 * [k x n] (leading dimension k); a overwritten.  0, -1 (out of memory or
 * a bad argument), or dgesdd's INFO > 0 (no convergence). */
int lowrank_svd(int m, int n, double *a, double *s, double *u, double *vt);

#endif
