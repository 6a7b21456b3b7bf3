/* equil.c -- equilibrium (see run_ctx.h): one solve on the chosen path, a
 * displacement step that follows the surface through a jump by proximal
 * steps, the force ramp, the engagement, and the load a scene starts from
 * (doc/theory.md secs. 5 and 8). */
#include "run_ctx.h"
#include "visco.h"

#include <math.h>
#include <stdio.h>

/* One equilibrium solve on the chosen path, from the state in hand.  With
 * an automatic cutoff the law's tail beyond it (sol_tail_force, from the
 * state in hand: one solve behind) is a force on the indenter: under
 * force control the window carries target less it, and s->fn includes it
 * (doc/theory.md sec. 2). */
int equil_solve(run_ctx *r, int force_ctl, double target, double prox, char *msg)
{
    run_state *st = &r->st;
    const double *h = r->history_term;
    double tail;
    int rc;
    if (!r->m->adhesion)
        return r->path->unilateral(st->solver, r->e, h, force_ctl, target, st->s, msg);
    if (!force_ctl) {
        rc = r->path->lj(st->solver, r->e, h, 0, target, prox, st->s, msg);
        if (!rc) {
            st->s->fn_tail = sol_tail_force(r->m, st->s);
            st->s->fn += st->s->fn_tail;
        }
        return rc;
    }
    /* a time step's tail is its start's at the new axis (step_take), the
     * same on either path whatever their predictors do */
    tail = r->tail_fixed ? r->tail : sol_tail_force(r->m, st->s);
    rc = r->path->lj(st->solver, r->e, h, 1, target - tail, prox, st->s, msg);
    if (!rc) {
        st->s->fn_tail = tail;
        st->s->fn += tail;
    }
    r->tail_used = tail;
    return rc;
}

static double equil_maxdiff(const double *a, const double *b, int n)
{
    double d = 0;
    int i;
    for (i = 0; i < n; i++) d = fmax(d, fabs(a[i] - b[i]));
    return d;
}

/* The message of a jump with no stable state at its end; returns rc. */
static int equil_jump_lost(double delta, const char *why, char *msg, int rc)
{
    snprintf(msg, NEWTON_MSG, "no stable state found after a jump at "
             "delta/eps = %g (the plain Newton: %.300s)", delta, why);
    return rc;
}

/* A progress line of the load under way (not with -q; not once sliding
 * has begun, whose lines count travel), after a solve; target NAN: none. */
static void equil_progress(run_ctx *r, const char *phase, double target)
{
    const sol_t *s = r->st.s;
    if (!r->quiet && !r->sliding)
        report_load_progress(&r->load_clock, phase, s->fn / r->m->r, target / r->m->r,
                             sol_contact_length(s, r->m->adhesion), s->delta);
}

#define EQUIL_PROX_STEPS 4000 /* proximal steps of one jump at most: the
                                 jump into contact at mu_T = 20 takes 1000-1200
                                 (its contact zips up to 170 eps, 0.1-0.5 eps a
                                 step); those of the figure decks and at mu_T 10
                                 fewer than 400 */

/* Proximal steps at approach delta (force_ctl 0, target 0), or at the
 * force target (force_ctl 1), from the state where the plain Newton
 * failed (why): the same equations with e + c and a pull c u_prev towards
 * the last iterate, a descent of the energy (doc/theory.md sec. 5), c
 * halved as they succeed, until a plain Newton converges: the state the
 * surface jumps to.  A jump is a kink of the path: the history's
 * interpolant over this step and the next is linear (visco.h). */
static int equil_jump(run_ctx *r, int force_ctl, double target, double delta, const char *why,
                      char *msg)
{
    const int nd = r->m->mesh->ndof;
    sol_t *s = r->st.s;
    double c;
    int k, rc;
    if (r->history_term && visco_relinearize(r->st.vis, &r->e))
        visco_history(r->st.vis, r->history_term);
    c = 10.0 * r->e;
    for (k = 0; k < EQUIL_PROX_STEPS; k++) {
        sol_copy(r->solve_start, s, nd);
        rc = equil_solve(r, force_ctl, target, c, msg);
        /* a jump can take hundreds of proximal steps: SIGTERM stops it */
        if (rc == NEWTON_INTERRUPTED) return rc;
        if (rc) {
            sol_copy(s, r->solve_start, nd);
            c *= 8;
            if (c > 1e12 * r->e) return equil_jump_lost(delta, why, msg, rc);
            continue;
        }
        equil_progress(r, "a jump's proximal steps", force_ctl ? target : NAN);
        if (equil_maxdiff(s->uy, r->solve_start->uy, s->ns) < 1e-3) {
            sol_copy(r->solve_start, s, nd);
            rc = equil_solve(r, force_ctl, target, 0.0, msg);
            if (!rc || rc == NEWTON_INTERRUPTED) return rc;
            sol_copy(s, r->solve_start, nd);
        }
        c = fmax(0.5 * c, 1e-3 * r->e);
    }
    return equil_jump_lost(delta, why, msg, NEWTON_MAXIT);
}

/* Displacement-controlled step to approach delta: a plain Newton from the
 * last state first; if it fails, the stable branch has ended (a jump,
 * *jumped set) and equil_jump carries the surface to the next stable state.
 * r->step_start is left as it was (step_take's copy of the step's start,
 * from which a failed step is cut).  Cutting the step here before the
 * proximal steps costs more iterations for the same states
 * (doc/performance.md, the mu_T = 6.08 scene). */
int equil_disp_step(run_ctx *r, double delta, int *jumped, char *msg)
{
    const int nd = r->m->mesh->ndof;
    sol_t *s = r->st.s;
    char why[NEWTON_MSG];
    int rc;
    *jumped = 0;
    sol_copy(r->solve_start, s, nd);
    s->delta = delta;
    rc = equil_solve(r, 0, 0.0, 0.0, msg);
    if (!rc || rc == NEWTON_INTERRUPTED || !r->m->adhesion) return rc;
    snprintf(why, sizeof why, "%s", msg);     /* why the plain Newton failed */
    sol_copy(s, r->solve_start, nd);
    s->delta = delta;
    *jumped = 1;
    return equil_jump(r, 0, 0.0, delta, why, msg);
}

/* A force-controlled step at target that the plain Newton, and every cut
 * of the step, failed (why in msg): the same jump as equil_disp_step's,
 * under force control, from the state in hand.  A short-range law's edge
 * that lets go of a node ends its branch between two steps, whatever
 * their length (doc/theory.md sec. 7).  0 (the state jumped to), or the
 * failure's code with msg as it came. */
int equil_force_jump(run_ctx *r, double target, char *msg)
{
    char why[NEWTON_MSG];
    int rc;
    snprintf(why, sizeof why, "%s", msg);
    rc = equil_jump(r, 1, target, r->st.s->delta, why, msg);
    if (rc && rc != NEWTON_INTERRUPTED) snprintf(msg, NEWTON_MSG, "%s", why);
    return rc;
}

/* The message of a force ramp that found no equilibrium at target, the
 * last one at fgood; msg holds the solver's. */
static void equil_ramp_failed(const run_ctx *r, double target, double fgood, char *msg)
{
    char why[NEWTON_MSG];
    snprintf(why, sizeof why, "%s", msg);
    snprintf(msg, NEWTON_MSG, "no equilibrium at F_n/(E0* R) = %.6g after "
             "%d step cuts (%s); the last equilibrium found "
             "is F_n/(E0* R) = %.6g at delta/eps = %.6g [%.200s]",
             target / r->m->r, r->d->ncut,
             target < fgood ? "beyond pull-off?" : "elements too coarse for MU_T?",
             fgood / r->m->r, r->st.s->delta, why);
}

/* Force-controlled continuation from the current state to target,
 * bisecting the load increment on failure (at most NCUT times in a row).
 * An increment that moves the contact's edges by more than EQUIL_RAMP_DL
 * elements in all is taken again at half the size: in one large increment
 * Newton can land on a state with the edges pinned short of where the
 * quasi-static path puts them (doc/theory.md sec. 8: 64 do, 8 and 16 land
 * on the same state, 16 in 31% fewer iterations). */
#define EQUIL_RAMP_DL 16
#define EQUIL_RAMP_AIM 0.8     /* the share of EQUIL_RAMP_DL an increment aims at */
#define EQUIL_FOLD_STEPS 40    /* displacement steps to pass one fold of the ramp */
#define EQUIL_FOLDS 50         /* folds passed in one ramp at most, or one a
                                  fine-zone node if that is more: each tooth is
                                  an edge caught on a node, and at mu_T 20 on
                                  elements of 0.066 eps the ramp from the jump
                                  passes about 70 */

/* From the last equilibrium of a force ramp (at force fgood, in s), where
 * the force can no longer be raised towards target (a fold of F(delta):
 * an edge caught on the mesh's nodes gives the curve small teeth, a tip
 * where force control has no solution nearby), displacement steps towards
 * target until the force passes fgood again on a rising branch: the
 * state the ramp goes on from.  0, or the failed step's code (s as it
 * was then). */
static int equil_ramp_fold(run_ctx *r, double target, double fgood, char *msg)
{
    sol_t *s = r->st.s;
    const double dir = target > fgood ? 1.0 : -1.0;
    const double dd = dir * (r->d->dstep > 0 ? r->d->dstep : model_dstep_auto(r->m->mesh->h));
    double fprev = s->fn;
    int k, rc, jumped;
    for (k = 0; k < EQUIL_FOLD_STEPS; k++) {
        if ((rc = equil_disp_step(r, s->delta + dd, &jumped, msg))) return rc;
        if (dir * (s->fn - fgood) > 0 && dir * (s->fn - fprev) > 0 && !jumped) return 0;
        fprev = s->fn;
    }
    snprintf(msg, NEWTON_MSG, "the force found no rising branch past F_n/(E0* R) = %.6g in %d "
             "displacement steps", fgood / r->m->r, EQUIL_FOLD_STEPS);
    return NEWTON_MAXIT;
}

static int equil_force_ramp(run_ctx *r, double target, char *msg)
{
    const int nd = r->m->mesh->ndof;
    const double h_elem = r->m->mesh->h;
    sol_t *s = r->st.s;
    const double dl_max = EQUIL_RAMP_DL * h_elem;
    double f = s->fn, df = (target - f) / 4, fgood = f, dl;
    int cuts = 0, rc = 0, folds = 0;
    while (fabs(target - fgood) > 0) {
        double fnew = fabs(target - fgood) <= fabs(df) ? target : fgood + df;
        sol_copy(r->step_start, s, nd);
        rc = equil_solve(r, 1, fnew, 0.0, msg);
        if (rc == NEWTON_INTERRUPTED) {
            sol_copy(s, r->step_start, nd);
            return rc;
        }
        dl = rc ? 0.0 : fabs(sol_contact_length(s, 1) - sol_contact_length(r->step_start, 1));
        if (!rc && r->m->adhesion && fabs(df) > 1e-9 * fabs(target - f) && dl > dl_max) {
            sol_copy(s, r->step_start, nd);  /* too far at once: at most half of it */
            df *= fmin(0.5, EQUIL_RAMP_AIM * dl_max / dl);
            continue;
        }
        if (!rc) {
            /* the next increment 1.5 times this one, but aimed at moving the
             * edges by EQUIL_RAMP_AIM of the limit as this one moved them:
             * an increment taken and thrown away costs a whole solve */
            double grow = 1.5;
            if (r->m->adhesion && dl > 0) grow = fmin(grow, EQUIL_RAMP_AIM * dl_max / dl);
            df = (fnew - fgood) * grow;
            fgood = fnew;
            cuts = 0;
            equil_progress(r, "force ramp", target);
            continue;
        }
        sol_copy(s, r->step_start, nd);
        if (++cuts > r->d->ncut) {
            /* a fold: past it by displacement, then force control again
             * (the teeth are the mesh's; the quasi-static path jumps) */
            char why[NEWTON_MSG];
            if (!r->m->adhesion || folds++ >= (s->ns > EQUIL_FOLDS ? s->ns : EQUIL_FOLDS)) break;
            snprintf(why, sizeof why, "%s", msg);
            if (equil_ramp_fold(r, target, fgood, msg)) {
                sol_copy(s, r->step_start, nd);
                snprintf(msg, NEWTON_MSG, "%s", why);
                break;
            }
            fgood = s->fn;
            cuts = 0;
            df = (target - fgood) / 4;
            rc = 0;
            continue;
        }
        df *= 0.5;
    }
    if (rc) equil_ramp_failed(r, target, fgood, msg);
    return rc;
}

/* Bring the indenter into contact by displacement control, from a
 * separation of eps until there is contact, F >= flow and F rises with
 * delta (two steps without a jump): the branch that force control can
 * follow. */
static int equil_engage(run_ctx *r, double flow, char *msg)
{
    const deck_t *d = r->d;
    sol_t *s = r->st.s;
    double dstep = d->dstep > 0 ? d->dstep : model_dstep_auto(r->m->mesh->h);
    double delta = r->m->adhesion ? -1.0 : 0.0, fprev = 0;
    int jumped, rc, k, prev = 0;
    s->delta = delta;
    for (k = 0; k < 100000; k++) {
        rc = equil_disp_step(r, delta, &jumped, msg);
        if (rc) return rc;
        equil_progress(r, "into contact", NAN);
        if (sol_contact_length(s, r->m->adhesion) > 0 && s->fn >= flow &&
            !jumped && prev && s->fn > fprev)
            return 0;
        fprev = s->fn;
        prev = !jumped;
        delta += dstep;
    }
    snprintf(msg, NEWTON_MSG, "no contact reached");
    return NEWTON_MAXIT;
}

/* Bring the indenter, its axis where s has it, to its load on the
 * relaxed substrate: force control to target, or (force_ctl 0) the
 * approach DELTA/EPS of the SLIDING card.  Without adhesion one solve from
 * the Hertz active set about the axis; with adhesion into contact by
 * displacement steps, then the force ramp, or displacement steps to the
 * approach (doc/theory.md sec. 8, the load). */
int equil_load(run_ctx *r, int force_ctl, double target, char *msg)
{
    const model_t *m = r->m;
    sol_t *s = r->st.s;
    double dl;
    int i, rc, jumped;
    if (!m->adhesion) {
        /* the Hertz half-width is a good first active set */
        for (i = 0; i < s->ns; i++) s->p[i] = fabs(s->xs[i] - s->c) < m->a_est ? 1.0 : 0.0;
        if (!force_ctl) s->delta = r->d->delta_fix;
        return equil_solve(r, force_ctl, target, 0.0, msg);
    }
    rc = equil_engage(r, -1e300, msg);
    if (force_ctl) {
        int k;
        double tail;
        if (rc || (rc = equil_force_ramp(r, target, msg))) return rc;
        /* the tail beyond an automatic cutoff was the state's before each
         * solve: solved again with the loaded state's until it holds */
        for (k = 0; k < 4 && m->tail; k++) {
            tail = sol_tail_force(m, s);
            if (fabs(tail - r->tail_used) <= 1e-10 * fabs(tail)) break;
            if ((rc = equil_solve(r, 1, target, 0.0, msg))) return rc;
        }
        return 0;
    }
    for (dl = s->delta; !rc && dl < r->d->delta_fix;) {
        dl = fmin(dl + fmin(0.05, m->mesh->h / 2), r->d->delta_fix);
        rc = equil_disp_step(r, dl, &jumped, msg);
    }
    return rc;
}
