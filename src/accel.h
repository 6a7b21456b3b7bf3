/* accel.h -- Anderson acceleration of a fixed-point map x -> P(x)
 * (Walker & Ni 2011, "type II", with a mixing parameter beta), for the
 * cycle map of reciprocating sliding (doc/theory.md sec. 7).
 *
 * Two vectors describe each iterate: a norm vector of length nx, in which
 * the residual f = P(x) - x is measured and minimized, and the full state
 * of length nfull that the next iterate is made of.  The norm vector must
 * be a linear function of the full state, so that a combination of full
 * states has the same combination of norm vectors.  After each evaluation
 * the caller pushes the triple (f_k, x_k, P(x_k)); accel_next then gives
 *
 *     x_k+1 = sum_i alpha_i (x_i + beta f_i),  sum_i alpha_i = 1,
 *     alpha = argmin || sum_i alpha_i f_i ||_2
 *
 * over the last m+1 pairs (m the depth); f_i = P(x_i) - x_i is taken in
 * full coordinates as P(x_i) - x_i too.  beta = 1 mixes the images alone.
 * m = 1, beta = 1 is the secant (vector Aitken) step: for f_k = rho f_k-1
 * it is x_k+1 = P(x_k) + rho/(1-rho) (P(x_k) - P(x_k-1)), the limit of a
 * mode that contracts by rho.  A beta > 1 is the Richardson relaxation of
 * a map close to the identity: for a linear map whose I - J has its
 * spectrum in [s0, s1], 2/(s0 + s1) is the best one alone, and Anderson
 * then works on the relaxed map (the caller's choice, cycle.c).
 *
 * Safeguards: the least-squares problem is solved by modified Gram-Schmidt
 * on the differences f_i+1 - f_i; when its condition (the ratio of the
 * largest to the smallest diagonal of R) exceeds ACCEL_CONDMAX the oldest
 * pair is dropped and the problem solved again, down to one pair (the
 * plain map).  accel_reset drops every pair but the newest (the caller's
 * restart on a residual that grew or a start that would not solve).
 * Workspaces are allocated once by accel_alloc; nothing else allocates.
 */
#ifndef RECIP_ACCEL_H
#define RECIP_ACCEL_H

#include <stdio.h>

#define ACCEL_CONDMAX 1e8

typedef struct {
    int depth;        /* m: at most m+1 pairs are mixed */
    int nx, nfull;    /* lengths of the norm vector and of the full state */
    int npairs;       /* pairs held, 0..m+1 */
    int head;         /* ring slot of the newest pair */
    double *resid;    /* [(m+1) nx] residuals f_i, ring */
    double *image;    /* [(m+1) nfull] images P(x_i), ring */
    double *iterate;  /* [(m+1) nfull] iterates x_i, ring */
    double beta;      /* mixing (relaxation) parameter, > 0 */
    double *q;        /* [m nx] work: the differences, then Q */
    double *r;        /* [m m] work: R, column-major */
    double *lsq_gamma; /* [m] the least-squares problem's gamma (accel.c) */
    double *alpha;    /* [m+1] coefficients of the last accel_next, oldest first */
    int used;         /* pairs mixed by the last accel_next */
    long drops;       /* pairs dropped on ill-conditioning */
    long resets;      /* accel_reset calls */
} accel_t;

/* Workspace for depth m >= 1 on vectors nx, nfull, mixing beta > 0;
 * NULL if out of memory. */
accel_t *accel_alloc(int depth, int nx, int nfull, double beta);

/* Free a; returns NULL. */
accel_t *accel_free(accel_t *a);

/* Add the pair (f = P(x) - x in norm coordinates; x and g = P(x) full
 * states), dropping the oldest when m+1 are held. */
void accel_push(accel_t *a, const double *f, const double *x, const double *g);

/* The next iterate's full state into xnew (nfull doubles; may not alias
 * the ring).  Returns the number of pairs mixed (1: xnew = the newest
 * P(x), the plain map; 0: nothing pushed yet, xnew untouched). */
int accel_next(accel_t *a, double *xnew);

/* Keep only the newest pair (a restart). */
void accel_reset(accel_t *a);

/* Drop every pair (the map changed: a new step): the next push starts
 * afresh, two plain cycles before the first mix. */
void accel_clear(accel_t *a);

/* Save the pairs held into f, or restore them from it, for a checkpoint;
 * 0, or 1 on an I/O error or (restore) pairs that do not fit a. */
int accel_save(const accel_t *a, FILE *f);
int accel_restore(accel_t *a, FILE *f);

#endif
