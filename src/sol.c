/* sol.c -- contact state on the surface (see sol.h). */
#include "sol.h"
#include "lj.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define SOL_CONTACT_GAP 1.2   /* with adhesion, in contact where g < this (eps) */

sol_t *sol_alloc(const model_t *m, int full)
{
    const mesh_t *me = m->mesh;
    sol_t *s = calloc(1, sizeof *s);
    if (!s) return NULL;
    s->ns = me->fine_last - me->fine_first + 1;
    s->xs = me->x + me->fine_first;
    s->trib = me->trib + me->fine_first;
    s->uy = calloc((size_t)s->ns, sizeof(double));
    s->g = calloc((size_t)s->ns, sizeof(double));
    s->p = calloc((size_t)s->ns, sizeof(double));
    if (full) s->u = calloc((size_t)me->ndof, sizeof(double));
    if (!s->uy || !s->g || !s->p || (full && !s->u)) return sol_free(s);
    return s;
}

sol_t *sol_free(sol_t *s)
{
    if (!s) return NULL;
    free(s->uy);
    free(s->g);
    free(s->p);
    free(s->u);
    free(s);
    return NULL;
}

/* Where the level set of v crosses between nodes i (inside) and k
 * (outside, v >= level), v linear between them. */
static double sol_cross(const sol_t *s, const double *v, double level, int i,
                        int k)
{
    double t = (level - v[i]) / (v[k] - v[i]);
    return s->xs[i] + t * (s->xs[k] - s->xs[i]);
}

double sol_contact_length(const sol_t *s, int adhesion)
{
    int i, n = s->ns;
    double len = 0.0;
    if (adhesion) {
        const double lev = SOL_CONTACT_GAP;
        for (i = 0; i + 1 < n; i++) {
            int in0 = s->g[i] < lev, in1 = s->g[i + 1] < lev;
            double dx = s->xs[i + 1] - s->xs[i];
            if (in0 && in1) len += dx;
            else if (in0) len += sol_cross(s, s->g, lev, i, i + 1) - s->xs[i];
            else if (in1) len += s->xs[i + 1] - sol_cross(s, s->g, lev, i + 1, i);
        }
        return len;
    }
    /* Without adhesion p ~ sqrt(edge distance): extrapolate p^2 from the
     * two outermost loaded nodes of each run, within the next interval. */
    for (i = 0; i < n; i++) {
        int j, k;
        double xl, xr;
        if (!(s->p[i] > 0)) continue;
        for (j = i; j + 1 < n && s->p[j + 1] > 0; j++) {}
        xl = s->xs[i];
        xr = s->xs[j];
        if (i > 0) {
            double e = s->xs[i] - s->xs[i - 1];
            if (j > i) {
                double q0 = s->p[i] * s->p[i], q1 = s->p[i + 1] * s->p[i + 1];
                double d = q1 > q0 ? q0 * (s->xs[i + 1] - s->xs[i]) / (q1 - q0) : e;
                xl -= fmin(d, e);
            } else
                xl -= 0.5 * e;
        }
        if (j + 1 < n) {
            double e = s->xs[j + 1] - s->xs[j];
            if (j > i) {
                double q0 = s->p[j] * s->p[j], q1 = s->p[j - 1] * s->p[j - 1];
                double d = q1 > q0 ? q0 * (s->xs[j] - s->xs[j - 1]) / (q1 - q0) : e;
                xr += fmin(d, e);
            } else
                xr += 0.5 * e;
        }
        len += xr - xl;
        k = j;
        i = k;
    }
    return len;
}

double sol_pmax(const sol_t *s)
{
    double pm = 0.0;
    int i;
    for (i = 0; i < s->ns; i++)
        if (s->p[i] > pm) pm = s->p[i];
    return pm;
}

void sol_copy(sol_t *dst, const sol_t *src, int ndof)
{
    size_t n = (size_t)src->ns * sizeof(double);
    memcpy(dst->uy, src->uy, n);
    memcpy(dst->g, src->g, n);
    memcpy(dst->p, src->p, n);
    if (src->u && dst->u) memcpy(dst->u, src->u, (size_t)ndof * sizeof(double));
    dst->c = src->c;
    dst->delta = src->delta;
    dst->fn = src->fn;
    dst->fn_tail = src->fn_tail;
    dst->iters = src->iters;
}

/* F_t' = -sum l_i p_i (x_i - c)/R: the horizontal force on the indenter
 * along +x, -dU/dc of the discrete interface energy. */
double sol_tangential_force(const model_t *m, const sol_t *s)
{
    double f = 0;
    int i;
    for (i = 0; i < s->ns; i++) f -= s->trib[i] * s->p[i] * (s->xs[i] - s->c) / m->r;
    return f;
}

/* The compressive force of the contact per length, E0* eps. */
double sol_compressive_force(const sol_t *s)
{
    double fc = 0;
    int i;
    for (i = 0; i < s->ns; i++) fc += s->trib[i] * fmax(s->p[i], 0.0);
    return fc;
}

double sol_tail_force(const model_t *m, const sol_t *s)
{
    double f = 0, left, right;
    int i;
    if (!m->adhesion || !m->tail) return 0.0;
    for (i = 0; i < s->ns; i++) {
        double g = sol_gap(1.0, m, s, i, s->delta, s->uy[i]);
        if (g > LJ_TAPER_START * m->cutoff) f += s->trib[i] * lj_tail(m->dgamma, g, m->cutoff);
    }
    left = s->c - (s->xs[0] - 0.5 * s->trib[0]);
    right = s->xs[s->ns - 1] + 0.5 * s->trib[s->ns - 1] - s->c;
    if (left > 0) f += lj_tail_far(m->dgamma, m->r, s->delta, left);
    if (right > 0) f += lj_tail_far(m->dgamma, m->r, s->delta, right);
    return f;
}

