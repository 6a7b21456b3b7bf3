/* newton_lj.c -- the Lennard-Jones Newton, one skeleton for both paths
 * (newton_lj_solve): passes of node selection, the damped Newton, the step
 * limit and the convergence test, over a path's parts (lj_path). */
#include "newton_impl.h"
#include "lj.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---------------------------------------------------------------------- */
/* Lennard-Jones contact: the nodes, the state, the step limit             */

/* Interacting nodes: a window of surface nodes around the middle of the
 * nodes whose gap is below the cutoff, holding them all.  Its half-width
 * grows with a margin, and shrinks only once the nodes need less than
 * NEWTON_WINDOW_SHRINK of it, so the set keeps its size while the indenter slides
 * and an earlier factor of the tangent stays usable; nodes of the window
 * beyond the cutoff carry nothing (lj.h).  Returns the count, 0 if no
 * node is within the cutoff. */
static int newton_select_window(newton_work *w, const sol_t *s)
{
    const model_t *m = w->m;
    int i, n = 0, lo = -1, hi = -1, ic, i0, i1, need;
    for (i = 0; i < s->ns; i++)
        if (newton_gap(w, s, i, s->delta, s->uy[i]) < m->cutoff) {
            if (lo < 0) lo = i;
            hi = i;
        }
    if (lo < 0) return 0;
    /* centred on the set, not on the axis: a sliding contact sits off the
     * axis, on either side after a reversal, and a window about the axis
     * must be much wider (doc/theory.md sec. 8) */
    ic = lo + (hi - lo) / 2;
    need = (hi - lo) / 2 + 1;
    if (need > w->window_half ||
        need + NEWTON_WINDOW_MARGIN < NEWTON_WINDOW_SHRINK * w->window_half)
        w->window_half = need + NEWTON_WINDOW_MARGIN;
    i0 = ic - w->window_half;
    i1 = ic + w->window_half;
    if (i0 < 0) { i1 -= i0; i0 = 0; }
    if (i1 > s->ns - 1) { i0 -= i1 - (s->ns - 1); i1 = s->ns - 1; }
    if (i0 < 0) i0 = 0;
    for (i = i0; i <= i1; i++) w->nodes[n++] = i;
    return n;
}

/* 1 if a node outside the solved set nodes[0..n-1] now has its gap below
 * the cutoff (the set must grow and the step be solved again). */
static int newton_grown(newton_work *w, const sol_t *s, int n)
{
    const model_t *m = w->m;
    int i, k, grown = 0;
    memset(w->mark, 0, (size_t)s->ns);
    for (k = 0; k < n; k++) w->mark[w->nodes[k]] = 1;
    for (i = 0; i < s->ns && !grown; i++)
        grown = !w->mark[i] && newton_gap(w, s, i, s->delta, s->uy[i]) < m->cutoff;
    return grown;
}

double newton_limit(const double *g, const double *dg, int n, double keep)
{
    double a = 1.0;
    int k;
    for (k = 0; k < n; k++)
        if (dg[k] < 0 && g[k] + dg[k] < keep * g[k]) a = fmin(a, (1 - keep) * g[k] / -dg[k]);
    return a;
}

/* Fill p, g on every node of s from uy (p = 0 outside the interacting set
 * nodes[0..n-1]) and the normal force. */
static void newton_lj_state(newton_work *w, sol_t *s, int n)
{
    const model_t *m = w->m;
    int i, k;
    for (i = 0; i < s->ns; i++) {
        s->g[i] = newton_gap(w, s, i, s->delta, s->uy[i]);
        s->p[i] = 0;
    }
    s->fn = 0;
    for (k = 0; k < n; k++) {
        int ik = w->nodes[k];
        s->p[ik] = lj_p(m->dgamma, s->g[ik], m->cutoff, NULL);
        s->fn += s->trib[ik] * s->p[ik];
    }
}


/* Force control on a window whose every gap (lj->gap, as the last
 * direction computed them) is beyond the cutoff: nothing holds the
 * indenter, the contact came apart.  1 then, with msg; else 0. */
static int newton_apart(const newton_work *w, const newton_lj *lj, const sol_t *s, char *msg)
{
    int k;
    if (!lj->force_ctl) return 0;
    for (k = 0; k < lj->n; k++)
        if (lj->gap[k] < w->m->cutoff) return 0;
    snprintf(msg, NEWTON_MSG, "the contact came apart under force control (pull-off?): "
             "no surface node within the cutoff (c/eps = %g, delta/eps = %g)", s->c, s->delta);
    return 1;
}

/* Force control: an equilibrium is stable only if the energy grows with
 * a rigid move of the indenter, d2E/ddelta2 = -sum l dp/dg > 0 (the
 * diagonal entry of the energy's Hessian; in the rigid limit it is
 * dF/ddelta, which changes sign at pull-off).  A state with every gap
 * past the traction's peak (L = 0) fails it: there Newton has found the
 * unstable branch of a contact that came apart.  0, or NEWTON_NOCONTACT
 * with msg. */
static int newton_stable(const newton_work *w, const newton_lj *lj, const sol_t *s, char *msg)
{
    const model_t *m = w->m;
    double sdp = 0, gmin = HUGE_VAL;
    int k;
    if (!lj->force_ctl) return 0;
    for (k = 0; k < lj->n; k++) {
        int ik = w->nodes[k];
        double dp;
        lj_p(m->dgamma, s->g[ik], m->cutoff, &dp);
        sdp += s->trib[ik] * dp;
        gmin = fmin(gmin, s->g[ik]);
    }
    if (sdp < 0) return 0;
    snprintf(msg, NEWTON_MSG, "the contact came apart under force control (pull-off?): "
             "the equilibrium found is unstable (sum of l dp/dg = %.3g >= 0, least "
             "gap/eps = %.4g; c/eps = %g, delta/eps = %g)", sdp, gmin, s->c, s->delta);
    return NEWTON_NOCONTACT;
}

/* 1 if the corrections du_prev then du of two full Newton steps, a
 * contraction theta = du/du_prev < 1/2, leave an error below tol: the
 * remaining corrections sum to at most theta/(1 - theta) du; 0 when
 * du_prev is NAN (no full step before). */
static int newton_contracted(double du_prev, double du, double tol)
{
    const double theta = du / du_prev;
    return theta < 0.5 && theta / (1 - theta) * du <= tol;
}

/* The damped Newton of one pass on the window: 0 converged, > 0 with msg. */
static int newton_lj_iterate(newton_work *w, const lj_path *path, newton_lj *lj, sol_t *s,
                             char *msg)
{
    const newton_opts *o = &w->opt;
    /* a proximal step that has not converged by then fails, and the next
     * one is stiffer: the ones that converge take at most 13 (a jump-in at
     * mu_T = 6.08), and a failed one is thrown away whatever it cost */
    const int maxit = lj->prox > 0 && o->maxit > NEWTON_PROX_MAXIT ? NEWTON_PROX_MAXIT : o->maxit;
    double du = 0, tol = 0, du_full = NAN;
    int it, k, rc;
    lj->res_max = 0;
    for (it = 1; it <= maxit; it++) {
        double a, umax = 0;
        if (newton_stopped(w)) return newton_interrupted(s, msg);
        rc = path->direction(w, lj, s, it, msg);
        /* a gap not positive (a start that overlaps the indenter: the
         * predictor's extrapolation at a moving edge) has no meaning in the
         * law, and the step limit below would turn negative: fail, and the
         * driver starts again from its last equilibrium */
        for (k = 0; k < lj->n; k++)
            if (lj->gap[k] <= 0) break;
        if (k < lj->n) {
            snprintf(msg, NEWTON_MSG, "gap/eps = %.3g not positive at x/eps = %g at "
                     "iteration %d: the iterate overlaps the indenter (c/eps = %g, "
                     "delta/eps = %g)", lj->gap[k], s->xs[w->nodes[k]], it, s->c, s->delta);
            return NEWTON_OVERLAP;
        }
        if (rc) return newton_apart(w, lj, s, msg) ? NEWTON_NOCONTACT : rc;
        /* a non-finite direction (a blown-up tangent) must fail here: fmax
         * drops a NaN, so the test below would call the NaN state converged */
        for (k = 0; k < lj->n; k++)
            if (!isfinite(lj->dir[k])) break;
        if (k < lj->n || !isfinite(lj->ddelta)) {
            snprintf(msg, NEWTON_MSG, "Newton direction not finite at iteration %d "
                     "(c/eps = %g, delta/eps = %g)", it, s->c, s->delta);
            return NEWTON_NAN;
        }
        for (k = 0; k < lj->n; k++) lj->dgap[k] = -lj->dir[k] - lj->ddelta;
        a = newton_limit(lj->gap, lj->dgap, lj->n, o->step_gap);
        /* force control: delta moves at most NEWTON_DDELTA_MAX cutoffs an
         * iteration (the gap limit above only guards closing gaps) */
        if (lj->force_ctl && fabs(a * lj->ddelta) > NEWTON_DDELTA_MAX * w->m->cutoff)
            a = NEWTON_DDELTA_MAX * w->m->cutoff / fabs(lj->ddelta);
        du = 0;
        path->step(w, lj, s, a, &du, &umax);
        s->iters = it;
        tol = o->epsabs + o->epsrel * umax;
        if (a == 1.0 && du <= tol) return 0;
        /* two full steps in a row contracting by theta: the error left,
         * about theta du (less, once Newton is quadratic), is within tol.
         * Not on a HODLR factor: its solves end at ETA more often, the rate
         * is not Newton's, and a short step stopped there with F_n 5e-4
         * off its target (fig4b's run-in end) */
        if (a == 1.0 && !w->hodlr_held && newton_contracted(du_full, du, tol)) return 0;
        du_full = a == 1.0 ? du : NAN;
    }
    snprintf(msg, NEWTON_MSG, "Newton did not converge in %d iterations "
             "(last |du|/eps = %.3g against %.3g, residual max|r| = %.3g; "
             "c/eps = %g, delta/eps = %g)", maxit, du, tol, lj->res_max, s->c, s->delta);
    return NEWTON_MAXIT;
}

/* The LJ Newton of either path: passes of node selection, each a damped
 * Newton on the window, until no node outside it comes within the cutoff. */
int newton_lj_solve(newton_work *w, const lj_path *path, newton_lj *lj, sol_t *s,
                           char *msg)
{
    int pass, rc;
    for (pass = 0; pass < NEWTON_LJ_PASSES; pass++) {
        lj->n = newton_select_window(w, s);
        if (lj->n == 0 && lj->force_ctl) {
            snprintf(msg, NEWTON_MSG, "the contact came apart under force control (pull-off?): "
                     "no surface node within the cutoff (c/eps = %g, delta/eps = %g)",
                     s->c, s->delta);
            return NEWTON_NOCONTACT;
        }
        if (path->begin && (rc = path->begin(w, lj, msg))) return rc;
        rc = lj->n == 0 && path->empty_solved ? 0 : newton_lj_iterate(w, path, lj, s, msg);
        if (rc == NEWTON_MAXIT && path->retry && path->retry(w, lj, s)) {
            msg[0] = '\0';
            pass--;
            continue;
        }
        if (rc) return rc;
        path->finish(w, lj, s);
        /* the forces stay those of the solved set: the history needs them */
        newton_lj_state(w, s, lj->n);
        if (!newton_grown(w, s, lj->n)) break;
    }
    return newton_stable(w, lj, s, msg);
}

/* The solve's data; the dense vectors in w->lj_vectors. */
void newton_lj_init(newton_work *w, newton_lj *lj, double e, const double *h,
                           int force_ctl, double target, double prox, const sol_t *s)
{
    const newton_opts *o = &w->opt;
    const size_t v = (size_t)w->ns + 1;
    memset(lj, 0, sizeof *lj);
    lj->e = e;
    lj->h = h;
    lj->force_ctl = force_ctl;
    lj->target = target;
    lj->prox = prox;
    lj->delta_entry = s->delta;
    /* inexact Newton (linear solves to ETA of the residual) under force
     * control; under displacement control (approach runs, the crossing of
     * folds) and in the proximal steps of a jump to the Newton tolerance:
     * the state a jump lands in must not depend on the solver's path
     * (check_paths.sh) */
    lj->eta_tight = o->epsrel > 0 ? fmin(o->eta, o->epsrel) : o->eta;
    lj->eta = prox > 0 || !force_ctl ? lj->eta_tight : o->eta;
    lj->force = w->lj_vectors;
    lj->dforce = lj->force + v;
    lj->gap = lj->dforce + v;
    lj->dir = lj->gap + v;
    lj->dgap = lj->dir + v;
    lj->gforce = lj->dgap + v;
    lj->gdforce = lj->gforce + v;
}

