/* approach.c -- the approach scene (APPROACH): displacement-controlled
 * approach and retraction, its jumps and the pull-off force, with the
 * history on a viscoelastic substrate (see run_ctx.h, doc/theory.md
 * sec. 5). */
#include "run_ctx.h"
#include "out.h"
#include "report.h"
#include "visco.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* What an APPROACH run finds as it goes. */
typedef struct {
    double pull;          /* most tensile force of the retraction, per length */
    double jump_in;       /* delta of the first jump of the approach (nan: none) */
    double jump_out;      /* delta of the last jump of the retraction (nan: none) */
    double len_prev;      /* contact length after the last step */
    double bd[3], bf[3];  /* retraction samples (delta, fn) before, at, after the pull */
    int nb;               /* 3: the bracket is closed; 2: waiting for the sample after */
    int last;             /* the previous retraction sample is on the branch */
    double pd, pf;        /* that sample */
} approach_books;

/* Step k of the approach, to approach delta: on a viscoelastic substrate
 * a time step dt = DSTEP / V with the history (from the first state, at
 * rest), else a displacement step.  *jumped where it jumped. */
static int approach_step(run_ctx *r, int k, double delta, int *jumped, char *msg)
{
    sol_t *s = r->st.s;
    int rc;
    if (visco_narm(r->st.vis) > 0 && k > 0) {
        r->jumped = 0;
        rc = step_take(r, s->c, delta, fabs(delta - s->delta) / r->d->v_app, 0, 0.0, 0, msg);
        *jumped = r->jumped;
        return rc;
    }
    rc = equil_disp_step(r, delta, jumped, msg);
    if (!rc && k == 0) step_history_start(r);
    return rc;
}

/* The pull-off's bracket: the most tensile retraction sample with its
 * neighbours, a jump ending it (the step that jumped is off the branch). */
static void approach_bracket(approach_books *ab, double delta, double fn, int jumped)
{
    if (jumped) {
        if (ab->nb == 2) ab->nb = 0;              /* no neighbour across a jump */
    } else if (fn < ab->pull) {
        ab->nb = ab->last ? 2 : 0;                /* last: the previous sample is on the branch */
        ab->bd[0] = ab->pd;
        ab->bf[0] = ab->pf;
        ab->bd[1] = delta;
        ab->bf[1] = fn;
    } else if (ab->nb == 2) {
        ab->bd[2] = delta;
        ab->bf[2] = fn;
        ab->nb = 3;
    }
    if (fn < ab->pull) ab->pull = fn;
    ab->pd = delta;
    ab->pf = fn;
    ab->last = !jumped;
}

/* The pull-off between the samples: the vertex of the parabola through
 * the bracket, where it lies inside it (sampling a smooth extremum at
 * steps d misses it by O(d^2), the vertex by O(d^3)). */
static double approach_pull_vertex(const approach_books *ab)
{
    const double *x = ab->bd, *f = ab->bf;
    double d1, d2, den, xv, fv;
    if (ab->nb != 3) return ab->pull;
    d1 = (f[1] - f[0]) / (x[1] - x[0]);
    d2 = (f[2] - f[1]) / (x[2] - x[1]);
    den = (d2 - d1) / (x[2] - x[0]);          /* the parabola's a in a x^2 + b x + c */
    if (!(den > 0)) return ab->pull;
    xv = 0.5 * (x[0] + x[1]) - d1 / (2 * den);
    if (xv < fmin(x[0], x[2]) || xv > fmax(x[0], x[2])) return ab->pull;
    fv = f[1] + (xv - x[1]) * (d1 + den * (xv - x[0]));
    return fv < ab->pull ? fv : ab->pull;
}

/* The books after step k (phase +1 approach, -1 retraction) to delta from
 * force f0.  A jump is also a snap of the contact: appearing or vanishing
 * more than five elements long in one small step (Newton may follow a
 * jump-out by itself, so its failure alone does not flag all; a contact
 * that forms continuously, as in the rigid limit, grows from nothing). */
static void approach_note(run_ctx *r, approach_books *ab, int k, int phase,
                          double delta, double f0, int *jumped)
{
    const sol_t *s = r->st.s;
    double lnow = sol_contact_length(s, r->m->adhesion);
    if (k > 0 && (ab->len_prev > 0) != (lnow > 0) &&
        fabs(lnow - ab->len_prev) > 5 * r->m->mesh->h)
        *jumped = 1;
    ab->len_prev = lnow;
    if (*jumped && !r->quiet) report_jump(r->m, phase, delta, f0, s->fn);
    if (*jumped && phase > 0 && isnan(ab->jump_in)) ab->jump_in = delta;
    if (*jumped && phase < 0) ab->jump_out = delta;
    if (phase < 0) approach_bracket(ab, delta, s->fn, *jumped);
}

/* profile.dat, summary.dat and the result line of an APPROACH run. */
static int approach_summary(run_ctx *r, const approach_books *ab, const char *dir)
{
    const deck_t *d = r->d;
    const model_t *m = r->m;
    char what[200] = "displacement-controlled approach and retraction (E0)";
    report_sum sum;
    scene_error err;
    if (visco_narm(r->st.vis) > 0)   /* time steps at V_HAT from rest: rate dependent */
        snprintf(what, sizeof what, "displacement-controlled approach and retraction at "
                 "V_hat = %.6g on the viscoelastic substrate, from rest (rate dependent: "
                 "between E0, relaxed, and Einf = E0/%.6g, glassy)", d->v_app, d->e0_einf);
    memset(&sum, 0, sizeof sum);
    report_put_state(&sum, m, r->st.s);
    report_put(&sum, KEY_PULLOFF, ab->pull / m->r);
    report_put(&sum, KEY_JUMP_IN, ab->jump_in);
    report_put(&sum, KEY_JUMP_OUT, ab->jump_out);
    report_put_solver(&sum, m, r->st.solver, r->sf);
    r->pulloff = ab->pull;
    estimate_static(r, dir, &err);
    report_put_scene_error(&sum, &err, d, m);
    report_put_si(&sum, d);
    if (report_profile(m, r->st.s, dir) || report_summary(dir, what, &sum))
        return run_cannot_write(r, dir);
    if (!r->quiet) {
        report_result_approach(ab->pull / m->r, ab->jump_in, ab->jump_out, dir);
        report_result_si(&sum, dir);
    }
    if (!r->companion) {               /* warnings are printed under -q too */
        report_warn_static_end(d, m, r->st.s, ab->pull);
        if (deck_checks_mesh(d) && !err.met) report_warn_scene_target(d, m, r->st.s, &err);
    }
    return RUN_OK;
}

/* Displacement-controlled approach DMIN -> DMAX -> DMIN on the relaxed
 * substrate: the force-approach table, the jumps, the pull-off force. */
int approach_scene(run_ctx *r, const char *dir)
{
    const deck_t *d = r->d;
    const model_t *m = r->m;
    sol_t *s = r->st.s;
    double dstep = d->dstep > 0 ? d->dstep : model_dstep_auto(m->mesh->h), delta = d->dmin;
    int nup = (int)ceil((d->dmax - d->dmin) / dstep - 1e-9), k, rc = 0, jumped = 0;
    approach_books ab = { 0.0, NAN, NAN, 0.0, { 0 }, { 0 }, 0, 0, 0.0, 0.0 };
    char msg[NEWTON_MSG] = "";
    out_t o;
    if (out_open(&o, dir, "approach.dat")) return run_cannot_write(r, dir);
    report_approach_head(&o);
    s->c = 0.0;
    s->delta = d->dmin;
    for (k = 0; k <= 2 * nup; k++) {
        int phase = k <= nup ? 1 : -1;
        double t = k <= nup ? (double)k / nup : (double)(2 * nup - k) / nup, f0 = s->fn;
        delta = d->dmin + t * (d->dmax - d->dmin);
        rc = run_stop_requested() ? NEWTON_INTERRUPTED : approach_step(r, k, delta, &jumped, msg);
        if (rc) break;
        approach_note(r, &ab, k, phase, delta, f0, &jumped);
        if (run_vtk(r, dir, k, k > 0 ? (double)k * dstep / d->v_app : 0.0)) {
            out_abort(&o);               /* no table half written */
            return RUN_NUMFAIL;
        }
        report_approach_row(o.f, m, s, k, phase, delta, jumped);
    }
    if (rc) {
        out_abort(&o);
        if (rc != NEWTON_INTERRUPTED) {
            fprintf(stderr, "%s: APPROACH: step %d, delta/eps = %g: %s\n", d->path, k,
                    delta, msg);
            return RUN_NUMFAIL;
        }
        fprintf(stderr, "%s: interrupted at step %d; an APPROACH run is short: "
                        "run it again\n", d->path, k);
        return RUN_INTERRUPTED;
    }
    if (out_close(&o)) return run_cannot_write(r, dir);
    ab.pull = approach_pull_vertex(&ab);
    return approach_summary(r, &ab, dir);
}
