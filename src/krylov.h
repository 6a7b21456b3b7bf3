/* krylov.h -- GMRES without restarts for the dense tangents' solves (the
 * SURFACE window's, newton_window.c, and steady sliding's, steady.c),
 * right-preconditioned by an earlier tangent's factor.  The operator and
 * the preconditioner are the caller's callbacks; the work is the caller's,
 * allocated once outside the Newton loop.
 *
 * Right preconditioning, J M^-1 y = b, x = M^-1 y: the preconditioned
 * vectors z_j = M^-1 v_j are kept, so that x = sum y_j z_j costs no
 * preconditioner solve more and satisfies the Arnoldi relation J Z = V H
 * that the residual estimate rests on, whatever the precision of M^-1.
 */
#ifndef RECIP_KRYLOV_H
#define RECIP_KRYLOV_H

#include <stddef.h>

/* y = A x for the operator; t: n + 1 doubles of scratch */
typedef void (*krylov_op)(void *ctx, const double *x, double *y, double *t);
/* x = M^-1 x for the preconditioner, in place */
typedef void (*krylov_prec)(void *ctx, double *x);

/* Doubles of work krylov_gmres uses for order n and at most m iterations:
 * the basis V (m+1 columns), the Hessenberg matrix and its rotations, the
 * scratch t (n+1) and the z_j (m columns), in that order. */
size_t krylov_gmres_size(int n, int m);

/* One operator's GMRES: its order, iterations at most, A and M^-1 (prec
 * NULL: none) with their context, and krylov_gmres_size(n, m) doubles of
 * work. */
typedef struct {
    int n, m;
    krylov_op op;
    krylov_prec prec;
    void *ctx;
    double *work;
} krylov_gmres_t;

/* b = A^-1 b by at most p->m GMRES iterations from x = 0, right-
 * preconditioned by M, until the residual estimate |b - A x|_2 is at most
 * tol_abs (tol_abs >= 0) or tol_rel |b|_2.
 *   [in]     p         the operator, its preconditioner, the work
 *   [in,out] b         the right-hand side; x on return (see below)
 *   [in]     partial   1: the last iterate into b even when not converged
 *   [out]    iters     iterations done (0 when b = 0)
 * Returns 0 converged (b = x), 1 not converged (b = x if partial, else b
 * as it came). */
int krylov_gmres(const krylov_gmres_t *p, double *b, double tol_abs, double tol_rel, int partial,
                 int *iters);

/* x = M^-1 x for sgetrf's single-precision LU of M (order n, ld n,
 * pivots ipiv): x rounded to single precision into t (n floats), solved
 * by sgetrs, and back.  The preconditioner of the dense tangents: it only
 * preconditions, GMRES applies the tangent itself in double. */
void krylov_lu_single(int n, const float *lu, const int *ipiv, float *t, double *x);

#endif
