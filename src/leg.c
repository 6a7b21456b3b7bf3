/* leg.c -- one leg of a sliding cycle (see run_ctx.h): its reversal, its
 * snapshots, its steps at speed V or on the sine profile, and the step
 * control ADAPT BALANCE, which takes a step again halved while its energy
 * defect is too large (doc/theory.md sec. 7, step control). */
#include "run_ctx.h"
#include "report.h"
#include "visco.h"

#include <math.h>
#include <string.h>

/* A reversal: the leg's direction (-x first), and when and where it
 * begins; the velocity reverses between two steps, over one step's
 * travel. */
static void leg_reverse(slide_run *sr)
{
    run_state *st = &sr->r->st;
    slide_books *b = &st->sl;
    b->dir = b->leg == 0 ? -1 : 1;
    b->t_reversal = b->t;
    b->c_leg = st->s->c;
    b->leg_step = 1;
    b->leg_x = 0;
}

/* Snapshots after the cycle's second reversal (-x to +x), by time (SNAP)
 * or by travel (SNAPX) since the reversal, of the state before the leg's
 * next step (leg_step 1: the reversal itself). */
static void leg_snapshots(slide_run *sr)
{
    const deck_t *d = sr->r->d;
    run_state *st = &sr->r->st;
    const slide_books *b = &st->sl;
    const sol_t *s = st->s;
    int k;
    for (k = 0; k < st->nsnap; k++) {
        double want = k < d->nsnap ? d->snap[k] : d->snapx[k - d->nsnap];
        double have = k < d->nsnap ? b->t - b->t_reversal : fabs(s->c - b->c_leg);
        run_snap *sn = &st->snap[k];
        if (sn->taken || !(have >= want - 1e-9 * (1 + want))) continue;
        sn->taken = 1;
        sn->t = b->t - b->t_reversal;
        sn->c = s->c;
        sn->x = fabs(s->c - b->c_leg);
        memcpy(sn->p, s->p, (size_t)s->ns * sizeof(double));
    }
}

/* Where the leg's next step takes the axis, and its travel and time:
 * equal steps at speed V, or (PROFILE SINE) equal time steps at a peak
 * speed V, c = c0 + dir (l0/2)(1 - cos(pi j/n)), the travel of each step
 * shrinking near the dead points. */
static void leg_position(const slide_run *sr, double *c, double *ddx, double *dt)
{
    const slide_books *b = &sr->r->st.sl;
    const double l0 = sr->stroke, v = sr->v;
    const int j = b->leg_step, n = sr->nleg;
    *c = b->leg == 0 ? b->c_cycle - l0 * j / n : b->c_cycle - l0 + l0 * j / n;
    *ddx = fabs(*c - sr->r->st.s->c);
    *dt = *ddx / v;
    if (sr->r->d->velprof == DECK_SINE) {
        double th0 = M_PI * (double)(j - 1) / n, th1 = M_PI * (double)j / n;
        *c = b->c_leg + b->dir * 0.5 * l0 * (1 - cos(th1));
        *ddx = fabs(0.5 * l0 * (cos(th0) - cos(th1)));
        *dt = (th1 - th0) * l0 / (2 * v);       /* theta = (2V/l0) t */
    }
}

/* The legs' steps are under ADAPT BALANCE: asked for, and a history to
 * resolve (an elastic run keeps DSTEP: doc/theory.md sec. 7). */
int leg_adaptive(const slide_run *sr)
{
    return sr->r->d->adapt && visco_narm(sr->r->st.vis) > 0;
}

/* ADAPT BALANCE: one step of the leg, DSTEP 2^level long (the leg's last
 * one shorter), taken again at half the length while its energy defect
 * -- the work put in over it less the change of the stored energy and the
 * bulk dissipation -- exceeds TOL times the work and the dissipation (or
 * the floor: CYCLE WFLOOR of the compressive force over the step); the
 * level doubles after two steps in a row within a quarter of that.  The
 * step's travel and time into *ddx, *dt.  0, or the failed step's code. */
static int leg_step_adapt(slide_run *sr, double *ddx, double *dt)
{
    run_ctx *r = sr->r;
    run_state *st = &r->st;
    slide_books *b = &st->sl;
    const deck_t *d = r->d;
    /* the state before the step: a step taken again starts from it */
    const double e0 = step_energy(r), fn0 = st->s->fn, d0 = st->s->delta;
    const double wft0 = st->work_ft, wb0 = st->work_bulk;
    for (;;) {
        double left = sr->stroke - b->leg_x, step = ldexp(sr->dx, b->step_level);
        double dwf, dwb, defect, tol;
        int last = step >= left * (1 - 1e-9), rc;
        if (last) step = left;
        step_keep_save(r, &r->undo);
        rc = step_take(r, b->c_leg + b->dir * (b->leg_x + step), st->s->delta, step / sr->v,
                       sr->force_ctl, sr->target, 0, sr->msg);
        if (rc) return rc;
        dwf = st->work_ft - wft0;
        dwb = st->work_bulk - wb0;
        defect = dwf + 0.5 * (fn0 + st->s->fn) * (st->s->delta - d0) - (step_energy(r) - e0) - dwb;
        /* the check cycle's steps twice as long: twice the base, twice TOL */
        tol = (sr->checking ? 2 : 1) * d->adapt_tol * (fabs(dwf) + fabs(dwb)) +
              d->cyc_wfloor * sol_compressive_force(st->s) * step;
        if (fabs(defect) > tol && b->step_level > -d->adapt_refine) {
            step_keep_restore(r, &r->undo);
            b->step_level--;
            b->steps_good = 0;
            b->rejects++;
            continue;
        }
        b->level_min = b->step_level < b->level_min ? b->step_level : b->level_min;
        b->level_max = b->step_level > b->level_max ? b->step_level : b->level_max;
        b->defect_sum += fabs(defect);
        b->leg_x = last ? sr->stroke : b->leg_x + step;
        b->steps_good = fabs(defect) <= 0.25 * tol ? b->steps_good + 1 : 0;
        if (b->steps_good >= 2 && b->step_level < d->adapt_coarsen) {
            b->step_level++;
            b->steps_good = 0;
        }
        *ddx = step;
        *dt = step / sr->v;
        return 0;
    }
}

/* The leg is over (after its last step: next 1), or the step just taken
 * was its last (next 0). */
static int leg_done(const slide_run *sr, int next)
{
    const slide_books *b = &sr->r->st.sl;
    if (leg_adaptive(sr)) return b->leg_x >= sr->stroke;
    return next ? b->leg_step > sr->nleg : b->leg_step == sr->nleg;
}

/* One step of a leg: the step, its row (every EVERY steps and the leg's
 * last) and field. */
static int leg_step(slide_run *sr)
{
    run_ctx *r = sr->r;
    run_state *st = &r->st;
    slide_books *b = &st->sl;
    double c, ddx, dt;
    int rc, last;
    if (leg_adaptive(sr)) {
        rc = leg_step_adapt(sr, &ddx, &dt);
    } else {
        leg_position(sr, &c, &ddx, &dt);
        rc = step_take(r, c, st->s->delta, dt, sr->force_ctl, sr->target, 0, sr->msg);
    }
    if (rc && sr->checking) return rc;
    if (rc && rc != NEWTON_INTERRUPTED && sr->can_roll) return cycle_rollback(sr);
    if (rc) return slide_step_failed(sr);
    b->t += dt;
    b->travel += ddx;
    last = leg_done(sr, 0);
    b->leg_step++;
    if (sr->checking) return RUN_OK;     /* outside the tables */
    if (st->steps % r->d->every == 0 || last)
        report_history_row(st->hist.f, r->m, st, b->dir, b->len0);
    if (run_vtk(r, sr->dir, st->steps, b->t)) return RUN_NUMFAIL;
    if (!r->quiet)
        report_progress(&sr->clock, "cycles", b->travel, sr->total, st->steps,
                        st->s->iters, 0);
    return RUN_OK;
}

/* One leg of a cycle from where it stands (a restart may resume it
 * midway): the reversal that begins it, its steps, and L0 at its end. */
int leg_run(slide_run *sr)
{
    run_state *st = &sr->r->st;
    slide_books *b = &st->sl;
    if (b->leg_step == 0) leg_reverse(sr);
    for (;;) {
        int rc;
        if (b->leg == 1 && !sr->checking) leg_snapshots(sr);
        if (leg_done(sr, 1)) break;
        if ((rc = leg_step(sr)) != RUN_OK) return rc;
        if (!sr->checking) resume_step_done(sr);
        if (run_stop_requested()) return sr->checking ? RUN_INTERRUPTED : slide_interrupted(sr);
    }
    b->len0 = sol_contact_length(st->s, sr->r->m->adhesion);
    b->leg_step = 0;
    b->leg++;
    return RUN_OK;
}
