/* newton_active.c -- unilateral frictionless contact (no adhesion): the
 * primal-dual active set on either path (see newton.h). */
#include "newton_impl.h"
#include "lapack.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Room for G on n active nodes.  0, or -1 out of memory. */
static int newton_reserve_g_active(newton_work *w, int n)
{
    double *a;
    if (n <= w->g_active_cap) return 0;
    a = realloc(w->g_active, (size_t)n * (size_t)n * sizeof(double));
    if (!a) return -1;
    w->g_active = a;
    w->g_active_cap = n;
    return 0;
}


/* ---------------------------------------------------------------------- */
/* Unilateral contact, FULL path                                           */

/* The contact matrix e K1 with the active dofs' rows and columns
 * Dirichlet, and u = u_prof + delta u_unit, the profile's solution (the
 * history h included) and a unit approach's, solved into w->rhs_pair.
 * 0, or NEWTON_NOCONTACT (force control without an active node) /
 * NEWTON_SINGULAR with msg. */
static int newton_full_contact_solve(newton_work *w, double e, const double *h, int force_ctl,
                                     double target, const sol_t *s, char *msg)
{
    const model_t *m = w->m;
    const mesh_t *me = m->mesh;
    const int n = me->ndof, ns = s->ns;
    double *u_prof = w->rhs_pair, *u_unit = w->rhs_pair + n;
    double *f_prof = w->res_pair, *f_unit = w->res_pair + n;
    const size_t nab = (size_t)m->k1->ldab * (size_t)n;
    size_t q;
    int i, info, nact = 0;
    for (q = 0; q < nab; q++) w->contact_matrix->ab[q] = e * m->k1->ab[q];
    w->contact_matrix->factored = 0;
    memset(w->rhs_pair, 0, 2 * (size_t)n * sizeof(double));
    for (i = 0; i < ns; i++) {
        int dof = mesh_sdof(me, me->fine_first + i, 1);
        if (!w->active[i]) continue;
        u_prof[dof] = sol_profile(m, s, i);
        u_unit[dof] = -1.0;
        nact++;
    }
    if (force_ctl && nact == 0) {
        snprintf(msg, NEWTON_MSG, "no contact node left under "
                 "F_n/(E0* R) = %g at c/eps = %g", target / m->r, s->c);
        return NEWTON_NOCONTACT;
    }
    /* right-hand sides -K1 (e ubar + h) on the free rows */
    for (i = 0; i < n; i++) w->k1_operand[i] = e * u_prof[i] + (h ? h[i] : 0.0);
    band_mv(m->k1, -1.0, w->k1_operand, 0.0, f_prof);
    band_mv(m->k1, -e, u_unit, 0.0, f_unit);
    for (i = 0; i < ns; i++) {
        int dof = mesh_sdof(me, me->fine_first + i, 1);
        double diag;
        if (!w->active[i]) continue;
        band_dirichlet(w->contact_matrix, dof);
        diag = band_get(w->contact_matrix, dof, dof);
        f_prof[dof] = diag * u_prof[dof];
        f_unit[dof] = diag * u_unit[dof];
    }
    memcpy(w->rhs_pair, w->res_pair, 2 * (size_t)n * sizeof(double));
    info = band_factor(w->contact_matrix);
    if (info) {
        snprintf(msg, NEWTON_MSG, "dpbtrf: contact matrix not positive "
                 "definite at dof %d (c/eps = %g)", info - 1, s->c);
        return NEWTON_SINGULAR;
    }
    band_solve(w->contact_matrix, w->rhs_pair, 2);
    return 0;
}

/* The reactions f = K1 (e u + h) of the profile's and the unit
 * approach's solutions into w->res_pair, and their sums over the active
 * dofs into *fsum_prof, *fsum_unit. */
static void newton_full_reactions(newton_work *w, double e, const double *h, const sol_t *s,
                                  double *fsum_prof, double *fsum_unit)
{
    const model_t *m = w->m;
    const mesh_t *me = m->mesh;
    const int n = me->ndof;
    const double *u_prof = w->rhs_pair, *u_unit = w->rhs_pair + n;
    double *f_prof = w->res_pair, *f_unit = w->res_pair + n;
    int i;
    for (i = 0; i < n; i++) w->k1_operand[i] = e * u_prof[i] + (h ? h[i] : 0.0);
    band_mv(m->k1, 1.0, w->k1_operand, 0.0, f_prof);
    band_mv(m->k1, e, u_unit, 0.0, f_unit);
    *fsum_prof = *fsum_unit = 0;
    for (i = 0; i < s->ns; i++) {
        int dof = mesh_sdof(me, me->fine_first + i, 1);
        if (!w->active[i]) continue;
        *fsum_prof -= f_prof[dof];
        *fsum_unit -= f_unit[dof];
    }
}

/* The active set did not settle within MAXIT: the message, NEWTON_MAXIT. */
static int newton_active_unsettled(const newton_opts *o, const sol_t *s, char *msg)
{
    snprintf(msg, NEWTON_MSG, "active set not settled after %d iterations "
             "(c/eps = %g, delta/eps = %g)", o->maxit, s->c, s->delta);
    return NEWTON_MAXIT;
}

/* s from u = u_prof + delta u_unit and its reactions, and the next
 * active set into w->mark: the active nodes that press, the others that
 * overlap by more than tol.  1 if the set is the same, else 0. */
static int newton_full_update(newton_work *w, sol_t *s, double delta, double tol)
{
    const mesh_t *me = w->m->mesh;
    const int n = me->ndof;
    const double *u_prof = w->rhs_pair, *u_unit = w->rhs_pair + n;
    const double *f_prof = w->res_pair, *f_unit = w->res_pair + n;
    int i, same = 1;
    for (i = 0; i < n; i++) s->u[i] = u_prof[i] + delta * u_unit[i];
    s->fn = 0;
    for (i = 0; i < s->ns; i++) {
        int dof = mesh_sdof(me, me->fine_first + i, 1);
        double reaction;
        s->uy[i] = s->u[dof];
        s->g[i] = w->active[i] ? 0.0 : newton_gap(w, s, i, delta, s->uy[i]);
        reaction = w->active[i] ? -(f_prof[dof] + delta * f_unit[dof]) : 0.0;
        s->p[i] = reaction / s->trib[i];
        s->fn += reaction;
        w->mark[i] = w->active[i] ? reaction > 0 : s->g[i] < -tol;
        if (w->mark[i] != w->active[i]) same = 0;
    }
    return same;
}

int newton_unilateral_full(newton_work *w, double e, const double *h,
                           int force_ctl, double target, sol_t *s, char *msg)
{
    const newton_opts *o = &w->opt;
    const int n = w->ndof, ns = s->ns;
    int it, i, rc;
    if (!(e > 0)) return -2;
    if (!s->u) return -6;
    if (!w->contact_matrix && !(w->contact_matrix = band_alloc(n, w->m->mesh->kd, 0))) {
        snprintf(msg, NEWTON_MSG, "out of memory for the contact matrix (%d unknowns)", n);
        return NEWTON_NOMEM;
    }
    for (i = 0; i < ns; i++) w->active[i] = s->p[i] > 0;
    for (it = 1; it <= o->maxit; it++) {
        double fsum_prof, fsum_unit, delta;
        if (newton_stopped(w)) return newton_interrupted(s, msg);
        if ((rc = newton_full_contact_solve(w, e, h, force_ctl, target, s, msg))) return rc;
        newton_full_reactions(w, e, h, s, &fsum_prof, &fsum_unit);
        delta = force_ctl ? (target - fsum_prof) / fsum_unit : s->delta;
        if (!isfinite(delta)) {
            snprintf(msg, NEWTON_MSG, "approach not finite (c/eps = %g)", s->c);
            return NEWTON_NAN;
        }
        rc = newton_full_update(w, s, delta, o->epsabs + o->epsrel * fabs(delta));
        s->delta = delta;
        s->iters = it;
        if (rc) return 0;
        memcpy(w->active, w->mark, (size_t)ns);
    }
    return newton_active_unsettled(o, s, msg);
}

/* ---------------------------------------------------------------------- */
/* Unilateral contact, SURFACE path                                        */

/* G(i,k) for surface nodes i, k (column k must exist). */
static double newton_g_at(const surf_t *sf, int i, int k)
{
    return sf->col[k][i];
}

/* Compressed G: G on the active nodes w->nodes[0..nact-1] (increasing)
 * into w->g_active, column by column from the form. */
static void newton_active_g_form(newton_work *w, int nact)
{
    const int lo = w->nodes[0], span = w->nodes[nact - 1] - lo + 1;
    int i, k;
    for (k = 0; k < nact; k++) {
        gtoe_entries(w->toeplitz, lo, span, w->nodes[k], 1, w->g_column, span);
        for (i = 0; i < nact; i++) w->g_active[i + (long)k * nact] = w->g_column[w->nodes[i] - lo];
    }
}

/* Compressed G: uy everywhere, e uy + h = G(:, A) f with f = f_prof +
 * delta f_unit on the active nodes, by the form's products on their span
 * (zero forces between them); p cleared. */
static void newton_active_uy_form(newton_work *w, int nact, const double *f_prof,
                                  const double *f_unit, double delta, double e, const double *h,
                                  sol_t *s)
{
    const int lo = w->nodes[0], span = w->nodes[nact - 1] - lo + 1, ns = s->ns;
    double *x = w->lj_vectors + 2 * (size_t)(ns + 1), *y = x + (size_t)(ns + 1);
    int i, k;
    memset(x, 0, (size_t)span * sizeof(double));
    for (k = 0; k < nact; k++) x[w->nodes[k] - lo] = f_prof[k] + delta * f_unit[k];
    gtoe_cols(w->toeplitz, lo, span, x, y);
    for (i = 0; i < ns; i++) {
        s->uy[i] = (y[i] - (h ? h[i] : 0.0)) / e;
        s->p[i] = 0;
    }
}

int newton_unilateral_surface(newton_work *w, double e, const double *h,
                              int force_ctl, double target, sol_t *s,
                              char *msg)
{
    model_t *m = w->m;
    surf_t *sf = w->sf;
    const newton_opts *o = &w->opt;
    int ns = s->ns, it, i, k, nact, info, two = 2;
    /* the active forces of the profile (history included) and of a unit
     * approach: f = f_prof + delta f_unit */
    double *f_prof = w->lj_vectors, *f_unit;
    char up = 'U';

    if (!(e > 0)) return -2;
    if (!sf) return -1;
    for (i = 0; i < ns; i++) w->active[i] = s->p[i] > 0;
    for (it = 1; it <= o->maxit; it++) {
        double fsum_prof = 0, fsum_unit = 0, delta, tol;
        int same = 1;
        if (newton_stopped(w)) return newton_interrupted(s, msg);
        for (nact = 0, i = 0; i < ns; i++)
            if (w->active[i]) w->nodes[nact++] = i;
        if (nact == 0) {
            snprintf(msg, NEWTON_MSG, "no contact node left (c/eps = %g, "
                     "delta/eps = %g)", s->c, s->delta);
            return NEWTON_NOCONTACT;
        }
        if (newton_reserve_g_active(w, nact)) {
            snprintf(msg, NEWTON_MSG, "out of memory for G on %d active nodes", nact);
            return NEWTON_NOMEM;
        }
        if ((info = newton_g_ready(w, msg))) return info;
        if (!newton_compressed(w) && (info = surf_need(sf, w->nodes, nact, msg)))
            return info < 0 ? NEWTON_NOMEM : NEWTON_SINGULAR;
        w->lu_order = 0;
        f_unit = f_prof + nact;
        /* G_AA f = e ubar + h_A, ubar = profile - delta: two right-hand sides */
        if (newton_compressed(w)) newton_active_g_form(w, nact);
        for (k = 0; k < nact; k++) {
            int ik = w->nodes[k];
            if (!newton_compressed(w))
                for (i = 0; i < nact; i++)
                    w->g_active[i + (long)k * nact] = newton_g_at(sf, w->nodes[i], ik);
            f_prof[k] = e * sol_profile(m, s, ik) + (h ? h[ik] : 0.0);
            f_unit[k] = -e;
        }
        dpotrf_(&up, &nact, w->g_active, &nact, &info);
        if (info) {
            snprintf(msg, NEWTON_MSG, "dpotrf: G not positive definite at "
                     "node %d (c/eps = %g)", info, s->c);
            return NEWTON_SINGULAR;
        }
        dpotrs_(&up, &nact, &two, w->g_active, &nact, f_prof, &nact, &info);
        for (k = 0; k < nact; k++) { fsum_prof -= f_prof[k]; fsum_unit -= f_unit[k]; }
        delta = force_ctl ? (target - fsum_prof) / fsum_unit : s->delta;
        if (!isfinite(delta)) {
            snprintf(msg, NEWTON_MSG, "approach not finite (c/eps = %g)", s->c);
            return NEWTON_NAN;
        }
        tol = o->epsabs + o->epsrel * fabs(delta);
        /* uy everywhere from the active forces */
        if (newton_compressed(w)) newton_active_uy_form(w, nact, f_prof, f_unit, delta, e, h, s);
        else
            for (i = 0; i < ns; i++) {
                double gf = 0;
                for (k = 0; k < nact; k++)
                    gf += newton_g_at(sf, i, w->nodes[k]) * (f_prof[k] + delta * f_unit[k]);
                s->uy[i] = (gf - (h ? h[i] : 0.0)) / e;
                s->p[i] = 0;
            }
        s->fn = 0;
        for (k = 0; k < nact; k++) {
            int ik = w->nodes[k];
            double reaction = -(f_prof[k] + delta * f_unit[k]);
            s->p[ik] = reaction / s->trib[ik];
            s->fn += reaction;
        }
        for (i = 0; i < ns; i++) {
            s->g[i] = w->active[i] ? 0.0 : newton_gap(w, s, i, delta, s->uy[i]);
            w->mark[i] = w->active[i] ? s->p[i] > 0 : s->g[i] < -tol;
            if (w->mark[i] != w->active[i]) same = 0;
        }
        s->delta = delta;
        s->iters = it;
        if (same) return 0;
        memcpy(w->active, w->mark, (size_t)ns);
    }
    return newton_active_unsettled(o, s, msg);
}

