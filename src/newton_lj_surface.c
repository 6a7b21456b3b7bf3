/* newton_lj_surface.c -- the SURFACE path's parts of the LJ Newton:
 * e uy + h = G f on the window of interacting nodes (see newton.h). */
#include "newton_impl.h"
#include "lapack.h"
#include "lj.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* y = G_window x on the window's block of G, and y2 = G_window x2 unless
 * x2 is NULL. */
static void newton_surface_g_window(const newton_work *w, int n, const double *x, double *y,
                                const double *x2, double *y2)
{
    const surf_t *sf = w->sf;
    const double *ga;
    const double one = 1.0, zero = 0.0;
    const int inc = 1;
    char tr = 'N';
    if (!gtoe_mv(w->toeplitz, w->window_first, n, x, y, x2, y2)) return;
    ga = sf->g + (size_t)w->window_first * (size_t)sf->ns + (size_t)w->window_first;
    dgemv_(&tr, &n, &n, &one, ga, &sf->ns, x, &inc, &zero, y, &inc);
    if (x2) dgemv_(&tr, &n, &n, &one, ga, &sf->ns, x2, &inc, &zero, y2, &inc);
}

/* lj_path.begin: the tangent's order, the window's
 * columns of G, and which G GMRES applies.  0, or NEWTON_NOMEM /
 * NEWTON_SINGULAR (K1 would not factor) with msg. */
static int newton_surface_begin(newton_work *w, newton_lj *lj, char *msg)
{
    int info;
    lj->order = lj->n + (lj->force_ctl ? 1 : 0);
    w->window_first = lj->n > 0 ? w->nodes[0] : 0;
    if ((info = newton_g_ready(w, msg))) return info;
    if (newton_compressed(w)) {     /* every product from the form, in double */
        w->gmres_single = 0;
        return 0;
    }
    if ((info = surf_need(w->sf, w->nodes, lj->n, msg)))
        return info < 0 ? NEWTON_NOMEM : NEWTON_SINGULAR;
    /* inexact solves (to ETA) apply G in GMRES in single precision:
     * the product is accurate to about 1e-7, far inside ETA, at half
     * the bytes; the residual, hence the answer, stays double */
    w->gmres_single = lj->eta > lj->eta_tight;
    /* G's single-precision copy only where the FFT will not serve (and
     * dgemv on G itself if there is no room for it) */
    if (w->gmres_single && !gtoe_covers(w->toeplitz, w->window_first, lj->n) &&
        surf_need_single(w->sf))
        w->gmres_single = 0;
    return 0;
}

/* lj_path.direction: forces and their derivatives on the window, the
 * residual e u + h - prox u_entry - G f (and the force row), and the
 * Newton step from the tangent (newton_surface_solve) into lj->dir.
 * 0, or NEWTON_NAN / NEWTON_SINGULAR with msg (iteration it). */
static int newton_surface_direction(newton_work *w, newton_lj *lj, const sol_t *s, int it,
                                    char *msg)
{
    const model_t *m = w->m;
    const double *h = lj->h, *u_entry = w->u_entry;
    const int n = lj->n;
    double fsum = 0, *rhs = lj->dir;
    int i, k, rc;
    lj->dforce_sum = 0;
    for (k = 0; k < n; k++) {
        int ik = w->nodes[k];
        double dp, p;
        lj->gap[k] = newton_gap(w, s, ik, s->delta, s->uy[ik]);
        p = lj_p(m->dgamma, lj->gap[k], m->cutoff, &dp);
        lj->force[k] = -s->trib[ik] * p;
        lj->dforce[k] = s->trib[ik] * dp;        /* df/du = df/ddelta */
        fsum += s->trib[ik] * p;
        lj->dforce_sum += lj->dforce[k];
    }
    /* residual e u + h - prox u_entry - G f on the window's block of G */
    if (lj->force_ctl)     /* G fp only borders the force row */
        newton_surface_g_window(w, n, lj->force, lj->gforce, lj->dforce, lj->gdforce);
    else {
        newton_surface_g_window(w, n, lj->force, lj->gforce, NULL, NULL);
        memset(lj->gdforce, 0, (size_t)n * sizeof(double));
    }
    for (i = 0; i < n; i++) {
        int ii = w->nodes[i];
        rhs[i] = -((lj->e + lj->prox) * s->uy[ii] + (h ? h[ii] : 0.0) - lj->prox * u_entry[ii]
                   - lj->gforce[i]);
    }
    if (lj->force_ctl) rhs[n] = -(fsum - lj->target);
    lj->res_max = 0;
    for (i = 0; i < lj->order; i++) lj->res_max = fmax(lj->res_max, fabs(rhs[i]));
    for (i = 0; i < lj->order; i++)
        if (!isfinite(rhs[i])) {
            snprintf(msg, NEWTON_MSG, "residual not finite at iteration "
                     "%d (c/eps = %g, delta/eps = %g)", it, s->c, s->delta);
            return NEWTON_NAN;
        }
    if ((rc = newton_surface_solve(w, lj, s, rhs, msg))) return rc;
    lj->ddelta = lj->force_ctl ? rhs[n] : 0.0;
    return 0;
}

/* lj_path.step: uy on the window (and delta under force control). */
static void newton_surface_step(newton_work *w, const newton_lj *lj, sol_t *s, double a, double *du,
                            double *umax)
{
    int k;
    for (k = 0; k < lj->n; k++) {
        int ik = w->nodes[k];
        s->uy[ik] += a * lj->dir[k];
        *du = fmax(*du, fabs(a * lj->dir[k]));
        *umax = fmax(*umax, fabs(s->uy[ik]));
    }
    if (lj->force_ctl) {
        s->delta += a * lj->ddelta;
        *du = fmax(*du, fabs(a * lj->ddelta));
        *umax = fmax(*umax, fabs(s->delta));
    }
}

/* lj_path.finish: uy on every node from the window's forces,
 * e uy + h = G f + prox (u_entry - uy). */
static void newton_surface_finish(newton_work *w, newton_lj *lj, sol_t *s)
{
    const model_t *m = w->m;
    const double *h = lj->h;
    const int n = lj->n, ns = s->ns, one = 1;
    double *gf_all = lj->dgap;
    int i, k;
    char tr = 'N';
    for (k = 0; k < n; k++) {
        int ik = w->nodes[k];
        lj->force[k] = -s->trib[ik] * lj_p(m->dgamma, newton_gap(w, s, ik, s->delta, s->uy[ik]),
                                           m->cutoff, NULL);
    }
    /* G(:, nodes) f on every node (the window's columns are contiguous) */
    if (n > 0 && gtoe_mv_all(w->toeplitz, w->window_first, n, lj->force, gf_all)) {
        const double pone = 1.0, zero = 0.0;
        dgemv_(&tr, &ns, &n, &pone, w->sf->col[w->window_first], &ns, lj->force, &one, &zero,
               gf_all, &one);
    } else if (n == 0)
        memset(gf_all, 0, (size_t)ns * sizeof(double));
    for (i = 0; i < ns; i++)
        s->uy[i] = (gf_all[i] - (h ? h[i] : 0.0) + lj->prox * w->u_entry[i]) / (lj->e + lj->prox);
}

/* lj_path.retry: inexact solves can stall Newton on a stiff tangent (a glassy
 * substrate, doc/theory.md sec. 8): the pass again from the solve's
 * entry, its solves to min(ETA, EPSREL), before the step is cut. */
static int newton_surface_retry(newton_work *w, newton_lj *lj, sol_t *s)
{
    if (!(lj->eta > lj->eta_tight)) return 0;
    memcpy(s->uy, w->u_entry, (size_t)s->ns * sizeof(double));
    s->delta = lj->delta_entry;
    lj->eta = lj->eta_tight;
    return 1;
}

/* The SURFACE path's parts of the LJ Newton. */
static const lj_path newton_lj_on_surface = {
    newton_surface_begin, newton_surface_direction, newton_surface_step, newton_surface_finish,
    newton_surface_retry, 1
};

int newton_lj_surface(newton_work *w, double e, const double *h,
                      int force_ctl, double target, double prox, sol_t *s,
                      char *msg)
{
    newton_lj lj;
    if (!(e > 0)) return -2;
    if (!w->sf) return -1;
    int rc;
    newton_lj_init(w, &lj, e, h, force_ctl, target, prox, s);
    memcpy(w->u_entry, s->uy, (size_t)s->ns * sizeof(double));
    rc = newton_lj_solve(w, &newton_lj_on_surface, &lj, s, msg);
    /* the factor of a failed solve may be of a diverged tangent: it must not
     * precondition the next solve (it gave NaNs after a jump-in) */
    if (rc) w->lu_order = w->hodlr_held = 0;
    return rc;
}

