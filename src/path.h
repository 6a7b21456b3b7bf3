/* path.h -- the solver path, chosen once from the deck: SURFACE and FULL
 * are two implementations of one contract (doc/theory.md sec. 4).
 *
 * Both solve the same discrete equations (newton.h) and leave the same
 * surface state in sol_t (uy, g, p, fn, delta).  They differ in their
 * unknowns: SURFACE solves for the surface displacements uy through the
 * compliance G (surf.h), and its history lives on the surface nodes;
 * FULL solves for the whole field sol_t.u on the banded system, and its
 * history lives on every dof.  A driver holds one const path_ops * and
 * calls through it; nothing else in it depends on the path but where a
 * field is rebuilt for output.
 */
#ifndef RECIP_PATH_H
#define RECIP_PATH_H

#include "deck.h"
#include "model.h"
#include "newton.h"
#include "sol.h"

typedef struct {
    const char *name;   /* the SOLVER card's word */
    int surface;        /* 1: the unknowns are uy on the surface nodes,
                           through G (the driver allocates a surf_t);
                           0: the whole field (sol_alloc(m, 1)) */
    /* contact without adhesion, primal-dual active set (newton.h) */
    int (*unilateral)(newton_work *w, double e, const double *h, int force_ctl,
                      double target, sol_t *s, char *msg);
    /* Lennard-Jones adhesive contact, Newton (newton.h) */
    int (*lj)(newton_work *w, double e, const double *h, int force_ctl,
              double target, double prox, sol_t *s, char *msg);
    /* the displacements the unknowns and the history are: s->uy or s->u */
    double *(*unknowns)(sol_t *s);
    /* how many there are on the scene of m */
    int (*nunknowns)(const model_t *m);
} path_ops;

extern const path_ops path_surface, path_full;

/* The path the SOLVER card of d names. */
const path_ops *path_from_deck(const deck_t *d);

/* The solver options of the SOLVER card of d into *o (every field set). */
void path_opts_from_deck(const deck_t *d, newton_opts *o);

#endif
