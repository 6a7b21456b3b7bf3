/* hodlr.h -- the SURFACE window's tangent A = e I - G diag(d) as a
 * hierarchically off-diagonal low-rank (HODLR) matrix, factored and solved
 * in O(n r^2 log^2 n) and O(n r log n) against the n^3 and n^2 of a dense
 * LU (doc/theory.md sec. 8).
 *
 * G, symmetric, on nodes i0..i0+n-1 is split in halves down to leaves of
 * at most HODLR_LEAF nodes.  The leaves' blocks are held dense; each
 * off-diagonal block is held as G(L,R) = U V^T (so G(R,L) = V U^T),
 * compressed once by a randomized range finder and an SVD, cut where
 *     |G(L,R) - U V^T|_F <= tol max_i |G(i,i)|.
 * A factor of A for a diagonal d is then recursive: on a node of halves
 * L, R,  A = diag(A_LL, A_RR) + [U 0; 0 V] [0 -(d_R V)^T; -(d_L U)^T 0],
 * solved by Sherman-Morrison-Woodbury with the halves' own factors and a
 * 2r x 2r capacitance matrix.  The compression error makes the factor a
 * preconditioner, not the answer: GMRES on the exact products corrects it.
 */
#ifndef RECIP_HODLR_H
#define RECIP_HODLR_H

#include <stddef.h>

#define HODLR_LEAF 64      /* nodes of a leaf at most */
#define HODLR_WINDOW_MIN 1024 /* windows of this many nodes or more take the
                              HODLR factor (G compressed); below, the LU */
#define HODLR_RANGE_PAD 0.25  /* the range: the window and this share of it
                              on either side, so that one compression serves
                              while the contact slides */

/* a(0:nr, 0:nc) = G(r0:r0+nr, c0:c0+nc), leading dimension lda (absolute
 * node indices).  0, or nonzero on failure. */
typedef int (*hodlr_entries)(void *arg, int r0, int nr, int c0, int nc, double *a, int lda);

typedef struct hodlr hodlr_t;

/* G on nodes i0..i0+n-1 compressed at tol (relative to max |G(i,i)|, >0),
 * its entries from get(arg, ...).
 *   [in]  i0, n    the range (n >= 1)
 *   [in]  tol      truncation
 *   [in]  get, arg G's entries
 *   [out] info     0; -1 out of memory; -2 a bad argument; 1 get failed
 * Returns the compressed G, or NULL (info says why, nothing left held). */
hodlr_t *hodlr_alloc(int i0, int n, double tol, hodlr_entries get, void *arg, int *info);

/* Free h; returns NULL. */
hodlr_t *hodlr_free(hodlr_t *h);

/* The factor of A = e I - G diag(d) for d[0..n-1] (d[k] for node i0+k).
 * 0, or k+1 > 0 if A's leaf or capacitance block is singular at node
 * i0+k (no factor held then). */
int hodlr_factor(hodlr_t *h, double e, const double *d);

/* x = A^-1 x for the factor held, nrhs columns of n rows, leading
 * dimension ldx (>= n). */
void hodlr_solve(const hodlr_t *h, double *x, int nrhs, int ldx);

/* The range: first node, count. */
int hodlr_first(const hodlr_t *h);
int hodlr_count(const hodlr_t *h);

/* About the bytes hodlr_alloc holds and uses for n nodes at ranks up to
 * rank: the leaves, six n x rank arrays a level, the range finder's
 * scratch at its widest sketch. */
double hodlr_bytes_est(int n, int rank);

/* Windows of this many interacting nodes or more, on a compressed G, take
 * the HODLR factor: HODLR_WINDOW_MIN, or $RECIP_HODLR_MIN (a count, or
 * "off": INT_MAX, the dense LU always; a malformed value: the default). */
int hodlr_window_min(void);

/* About the bytes of the window's factor for a window of n nodes on a
 * compressed G: from hodlr_window_min() nodes on the HODLR factor on its
 * range (ranks up to 32) and its vectors, else the single-precision LU and
 * the block of G it is made from (8 n^2 at most). */
double hodlr_window_bytes(int n);

/* The largest off-diagonal rank, and the bytes h holds. */
int hodlr_rank_max(const hodlr_t *h);
size_t hodlr_bytes(const hodlr_t *h);

#endif
