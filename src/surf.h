/* surf.h -- the surface compliance G of the FE substrate, column by column.
 *
 * G(i,j) = (K1^-1)(dof_y(i), dof_y(j)) for the surface nodes i, j of the
 * fine zone (unit Young's modulus): the vertical displacement at i under a
 * unit upward force at j, the finite substrate and its discretization
 * included.  On meshes numbered column by column (the usual, wide ones)
 * the whole of G is made at the first request by block propagation through
 * the dpbtrf factor of K1 (surf.c: about ns^2 (2 nny)^2 flops at dgemm
 * rate); otherwise column j is one banded solve with that factor, made
 * when first asked for.  Either way G is kept for the run.  Columns are
 * also kept between runs that share a mesh (the tasks of a sweep): a cache
 * file per mesh in the cache's folder (cache.h: $RECIP_GCACHE, by default
 * $HOME/.cache/recip; "off" disables), keyed by the node coordinates, nu,
 * the element and the code version, written whole through a rename.
 *
 * Compressed (surf_opts.compressed): G is never formed.  gtoe.h's form,
 * the Toeplitz part's generator and the segments' low-rank factors, is
 * built at the first surf_need_compressed from products G X made by
 * banded solves with K1's factor (K1 factored in place, the factor freed
 * once the form is built: memory linear in ns), checked against those
 * solves before it serves; the cache file holds that form instead of the
 * columns (Gc-KEY.bin).  A form that cannot be made within tol
 * (gtoe_build's GTOE_NO_BUILD) leaves G dense: slower, never wrong.
 * surf_need still gives columns (from the form, for the callers that need
 * them whole).
 */
#ifndef RECIP_SURF_H
#define RECIP_SURF_H

#include "model.h"

#define SURF_NRHS_MAX MODEL_NRHS_MAX   /* right-hand sides per banded solve, at most */

/* How G is held: dense (the reference) or compressed, at a truncation
 * tol relative to max|G| (newton_g_tol). */
typedef struct {
    int compressed;
    double tol;
} surf_opts;

typedef struct {
    model_t *m;
    int ns;            /* surface nodes of the fine zone */
    double *g;         /* [ns*ns] G, column-major, leading dimension ns */
    double **col;      /* [ns] col[j] = g + j*ns */
    float *g_single;   /* [ns*ns] G in single precision, column j made with
                          column j of g (GMRES's products where the FFT does
                          not serve: newton_window.c); NULL until surf_need_single */
    char *done;        /* [ns] column j computed */
    long ncol;         /* columns computed so far */
    long nload;        /* columns read from the cache */
    long nsaved;       /* ncol when surf_save last wrote the cache (0: never) */
    unsigned long long key; /* cache key of the mesh */
    int by_propagation; /* 1: all of G at once by block propagation (surf.c),
                          0: column by column by banded solves */
    int nrhs;          /* right-hand sides per banded solve, <= SURF_NRHS_MAX */
    double *work;      /* [ndof * nrhs] */
    int compressed;    /* 1 while G is held compressed (cg; g NULL until a
                          caller asks for columns), 0 dense */
    double tol;        /* the compressed form's truncation (surf_opts) */
    struct gtoe *cg;   /* the compressed form (NULL until made or read) */
} surf_t;

/* Errors as in newton.h: surf prints nothing; a routine that fails writes
 * what and where into its caller's msg (MODEL_MSG chars). */

/* Cache for model m, G held as o says (NULL: dense), with the columns
 * (or the compressed form) the cache file of its mesh holds (K1 is
 * factored later, by surf_need or surf_need_compressed, when G must be
 * computed, and in place: m->factor_in_place is set).  NULL if out of
 * memory. */
surf_t *surf_alloc(model_t *m, const surf_opts *o);

/* Compressed: make sure s->cg exists (built, or read at surf_alloc).
 * Returns 0 (also when s is dense: then nothing to do; and when the form
 * could not be made within tol: s is dense from here on, s->compressed
 * 0); -1 out of memory; > 0 K1 not positive definite (INFO); msg says
 * which. */
int surf_need_compressed(surf_t *s, char *msg);


/* Write the columns held (when some were computed here since the last
 * write) into the cache file of the mesh, through a rename: surf_need
 * writes all of G as soon as block propagation made it, and the run's end
 * what was added since.  Returns 0; or -1 when it cannot be
 * written, the partial file removed and msg saying which file and why.
 * A cache that cannot be written costs time, not the run: the caller
 * warns and goes on. */
int surf_save(surf_t *s, char *msg);

/* The cache's folder (cache_dir), NULL when there is none. */
const char *surf_dir(void);

/* Free s (no I/O: surf_save writes the cache); returns NULL. */
surf_t *surf_free(surf_t *s);

/* Make sure the columns idx[0..n-1] exist (computed nrhs at a time; the
 * last batch is filled with the missing columns next to the set),
 * factoring K1 the first time (model_factor).  Returns 0; -1 out of
 * memory; > 0 K1 or a block of its factor not positive definite (LAPACK's
 * INFO); msg says which. */
int surf_need(surf_t *s, const int *idx, int n, char *msg);

/* Make g_single, G in single precision, from the columns made (and, after
 * this, with each column made).  0, or -1 out of memory (g_single stays
 * NULL). */
int surf_need_single(surf_t *s);

/* x = G^-1 x for nrhs vectors of ns (leading dimension ns): the forces on
 * the fine zone's surface nodes that give them the displacements x, every
 * other node free of load.  They are the reactions of the Dirichlet
 * problem K1 U = F with U's y dofs there held at x (G^-1 is the Schur
 * complement of K1 onto those dofs): one banded factor of a freshly
 * assembled K1, not G's dense Cholesky, whatever form G is held in.  0,
 * -1 out of memory, or dpbtrf's INFO > 0 with msg. */
int surf_solve_g(const surf_t *s, double *x, int nrhs, char *msg);

#endif
