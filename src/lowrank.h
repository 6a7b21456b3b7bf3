/* lowrank.h -- what the randomized low-rank factorizations share (gtoe's
 * segments, hodlr's off-diagonal blocks): the sketches' random numbers and
 * the range's orthonormal basis. */
#ifndef RECIP_LOWRANK_H
#define RECIP_LOWRANK_H

#include <stdint.h>

/* Uniform in [-1, 1) from a seeded xorshift state: the same sketches from
 * the same seed, run after run. */
double lowrank_rand(uint64_t *s);

/* q = an orthonormal basis of the columns of q (L x p, leading dimension
 * L), by QR.  0, or -1 (out of memory or a LAPACK error). */
int lowrank_orth(double *q, int L, int p);

#endif
