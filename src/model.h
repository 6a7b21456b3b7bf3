/* model.h -- one scene: dimensionless parameters, mesh, unit stiffness K1.
 *
 * The scene as the solvers see it, without the deck: model_deck.h builds
 * it from a deck (model_alloc), for the modules that read decks.
 *
 * Units (doc/theory.md): eps = 1, tau = 1, E0* = E0/(1-nu^2) = 1.
 * Then E0 = 1 - nu^2, Einf = E0 / (E0/EINF), R = R/eps,
 * dgamma = mu_T^(3/2) / sqrt(R), sigma_max = 16 dgamma / (9 sqrt 3),
 * and a force per length F_n = F_hat * R.
 */
#ifndef RECIP_MODEL_H
#define RECIP_MODEL_H

#include <stdio.h>

#include "band.h"
#include "mesh.h"

typedef struct {
    double nu, e0, einf;    /* Young's moduli in E0* units */
    double r;               /* indenter radius / eps */
    int adhesion;
    int bbar;               /* B-bar element (elem.h): K1, hence G, depends on it */
    double dgamma;          /* surface energy / (E0* eps) */
    double sigma_max;       /* LJ tensile peak / E0* */
    double cutoff;          /* LJ gap cutoff / eps */
    int tail;               /* the cutoff is automatic: the law's tail beyond it
                               acts on the indenter as a force (sol_tail_force) */
    double a_est;           /* contact half-width estimate / eps */
    double track;           /* half-length of the indenter's track / eps */
    double track_len;       /* the track: -track_len/2 .. track_len/2 */
    double runin;           /* longest run-in travel / eps (>= the stroke) */
    double relax_len;       /* relaxation length V tau_max Einf/E0 / eps (sliding) */
    double h_auto;          /* the automatic fine element size (MESH H/EPS 0), eps */
    double mesh_h;          /* the mesh as sized from the deck, eps: */
    double mesh_fine;       /*   the fine zone's element size and half-width, */
    double mesh_width;      /*   the substrate's width */
    double mesh_depth;      /*   and depth */
    double mesh_growth;     /*   and the grading's ratio outside the fine zone */
    mesh_t *mesh;
    band_t *k1;             /* unit-modulus stiffness, unfactored */
    band_t *k1f;            /* its Cholesky factor (NULL until needed) */
    int factor_in_place;    /* K1 never applied (a surface cache's model,
                               surf_alloc): model_factor factors it in its
                               own storage */
} model_t;

/* Free m; returns NULL. */
model_t *model_free(model_t *m);

/* Message buffers: the solvers (newton.h, surf.h) and model_factor print
 * nothing; a routine that fails writes what and where, NUL-terminated,
 * into its caller's msg of MODEL_MSG chars (newton.h). */
#define MODEL_MSG 512

/* Factor K1 once (dpbtrf), kept in m->k1f: a copy of K1, or K1 itself
 * when m->factor_in_place is set (the SURFACE path, which never applies
 * K1: half the memory; m->k1 and m->k1f are then the factor).  Returns 0
 * (also when already factored); -1 out of memory or released (below);
 * INFO > 0 when K1 is not positive definite, with the node, its
 * coordinates and the direction of the failing pivot in msg (MODEL_MSG
 * chars).  m->k1f stays NULL on failure. */
int model_factor(model_t *m, char *msg);

/* Free the factor (and K1 with it when factored in place) once nothing
 * needs it (the compressed G's form is built); model_factor then returns
 * -1 ("released"). */
void model_release(model_t *m);

#define MODEL_NRHS_MAX 128  /* right-hand sides per banded solve of G's work, at most */

/* Right-hand sides per banded solve of G's work on ndof unknowns: as many
 * as fit 256 MiB (each solve streams the factor once, band.h), and for a
 * compressed build's hundreds of solves at least 16 (per solve and
 * unknown, 8 cost 1.7 times as much as 32, 16 1.25 times). */
int model_nrhs(int ndof, int compressed);

/* The same for the first batch of a compressed build on ns fine-zone
 * nodes (the nested scaffold's, most of its solves): model_nrhs widened
 * towards MODEL_NRHS_BATCH as far as the batch's phase fits the room the
 * build's largest phase takes at model_nrhs, so that the estimate
 * stays. */
#define MODEL_NRHS_BATCH 32 /* per right-hand side on 4 million unknowns, 16 at a time
                               cost 1.18 times as much as 32, and 36 no less */
int model_nrhs_batch(int ns, int ndof);

/* The automatic fine element size of the scene of m (what MESH H/EPS 0
 * gives), whatever the deck set. */
double model_h_auto(const model_t *m);

/* The approach increment DSTEP/EPS 0 gives on a mesh of fine size h. */
double model_dstep_auto(double h);

/* Contact half-width estimate for force f (per length, E* = estar):
 * Hertz for f >= 0 without adhesion, 2D JKR on its stable branch with
 * adhesion (the pull-off half-width past the pull-off load). */
double model_halfwidth(double f, double r, double estar, double dgamma);

#endif
