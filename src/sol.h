/* sol.h -- the state of the contact at one instant, on the surface nodes
 * of the fine zone (columns fine_first..fine_last of the mesh), plus the whole field
 * when the FULL path carries it. */
#ifndef RECIP_SOL_H
#define RECIP_SOL_H

#include "model.h"

typedef struct {
    int ns;            /* surface nodes of the fine zone */
    const double *xs;  /* their x / eps (points into the mesh) */
    const double *trib;/* their tributary lengths / eps */
    double *uy;        /* vertical surface displacement / eps, up positive */
    double *g;         /* gap / eps */
    double *p;         /* pressure / E0*, compressive positive */
    double *u;         /* [ndof] whole field (FULL path), else NULL */
    double c;          /* indenter axis / eps */
    double delta;      /* approach / eps, down positive */
    double fn;         /* normal force / (E0* eps), compressive positive */
    double fn_tail;    /*   of it, the LJ tail's beyond an automatic cutoff
                          (sol_tail_force: on the indenter, not the substrate) */
    int iters;         /* Newton (active-set) iterations of the last solve */
} sol_t;

/* Allocate a zero state on the fine zone of model m (full field too when
 * full is set).  Returns NULL if out of memory. */
sol_t *sol_alloc(const model_t *m, int full);

/* Free s; returns NULL. */
sol_t *sol_free(sol_t *s);

/* dst = src (same model; the whole field too when both carry it). */
void sol_copy(sol_t *dst, const sol_t *src, int ndof);

/* Contact length / eps: measure of {g < 1.2 eps} with adhesion, of
 * {p > 0} without, the edges interpolated between nodes (linearly in g;
 * in p^2 without adhesion, where p vanishes like a square root). */
double sol_contact_length(const sol_t *s, int adhesion);

/* Largest compressive pressure / E0*. */
double sol_pmax(const sol_t *s);

/* F_t' = -sum l_i p_i (x_i - c)/R, the horizontal force on the indenter
 * along +x per length (E0* eps) in the scene m. */
double sol_tangential_force(const model_t *m, const sol_t *s);

/* The compressive force of the contact per length, sum l_i max(p_i, 0)
 * (E0* eps). */
double sol_compressive_force(const sol_t *s);

/* With an automatic cutoff (m->tail), the force per length (E0* eps) of
 * the part of the Lennard-Jones law the cutoff drops, from the state's
 * gaps: on the fine zone's nodes, and beyond it with the indenter's own
 * gap (doc/theory.md sec. 2, the tail); 0 otherwise. */
double sol_tail_force(const model_t *m, const sol_t *s);

/* The indenter's profile (x - c)^2 / (2R) at surface node i, eps. */
static inline double sol_profile(const model_t *m, const sol_t *s, int i)
{
    double dx = s->xs[i] - s->c;
    return dx * dx / (2 * m->r);
}

/* The gap g0 + (x - c)^2 / (2R) - delta - uy at surface node i, eps (g0 =
 * 1 with adhesion, 0 without: newton.h). */
static inline double sol_gap(double g0, const model_t *m, const sol_t *s, int i, double delta,
                             double uy)
{
    return g0 + sol_profile(m, s, i) - delta - uy;
}

#endif
