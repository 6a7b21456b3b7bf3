/* estimate.c -- the error estimate of a sliding run's results (CYCLE
 * CHECK, doc/theory.md sec. 11): one cycle more at twice the step (STEP),
 * and the run again on coarser meshes (MESH): twice the element size,
 * and twice that with GROWTH's excess doubled too. */
#include "run_ctx.h"
#include "accuracy.h"
#include "out.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* CYCLE CHECK STEP: one cycle more from the last one's end, every leg
 * step twice as long, outside the tables; its W_hat, W_hat_bulk and L0
 * into sl.w_check, wb_check, l0_check, and the state back as the last
 * cycle left it.  A step of it that fails, or a signal, leaves them nan
 * (said on stderr); the run ends as it would have.  RUN_OK, or
 * RUN_NUMFAIL out of memory. */
int estimate_step(slide_run *sr)
{
    run_ctx *r = sr->r;
    run_state *st = &r->st;
    const slide_books keep = st->sl;
    const double norm = r->m->r * sr->stroke;
    step_keep k = { 0 };
    double w = NAN, wb = NAN, l0 = NAN;
    int rc = RUN_OK;
    if (step_keep_alloc(r, &k)) {
        fprintf(stderr, "%s: out of memory\n", r->d->path);
        step_keep_free(&k);
        return RUN_NUMFAIL;
    }
    step_keep_save(r, &k);
    sr->checking = 1;
    sr->dx *= 2;
    sr->nleg = (int)ceil(sr->stroke / sr->dx - 1e-9);
    st->sl.leg = st->sl.leg_step = 0;
    st->sl.work_cycle0 = st->work_ft;
    st->sl.bulk_cycle0 = st->work_bulk;
    st->sl.c_cycle = st->s->c;
    while (rc == RUN_OK && st->sl.leg < 2) rc = leg_run(sr);
    if (rc == RUN_OK) {
        w = (st->work_ft - st->sl.work_cycle0) / norm;
        wb = (st->work_bulk - st->sl.bulk_cycle0) / norm;
        l0 = st->sl.len0;
    } else if (!r->quiet)
        fprintf(stderr, "recip: the check cycle at twice the step %s at c/eps = %g: "
                "W_hat_err without its step part\n",
                rc == RUN_INTERRUPTED ? "was interrupted" : "failed", st->s->c);
    rc = RUN_OK;
    sr->checking = 0;
    sr->dx /= 2;
    sr->nleg = (int)ceil(sr->stroke / sr->dx - 1e-9);
    step_keep_restore(r, &k);
    step_keep_free(&k);
    st->sl = keep;
    st->sl.w_check = w;
    st->sl.wb_check = wb;
    st->sl.l0_check = l0;
    return rc;
}

double estimate_step_order(const slide_books *b)
{
    double d1, d2, p;
    if (isnan(b->w_check2) || isnan(b->w_check)) return ACCURACY_P_STEP;
    d1 = b->w_check2 - b->w_check;
    d2 = b->w_check - b->w_hat;
    /* converging monotonically: the order the three steps show, kept
     * within what the scheme can reach */
    if (!(d1 * d2 > 0) || !(fabs(d2) < fabs(d1))) return ACCURACY_P_STEP;
    p = log2(fabs(d1 / d2));
    return fmin(ACCURACY_P_STEP_MAX, fmax(ACCURACY_P_STEP, p));
}

double estimate_step_part(const slide_books *b)
{
    const double f = accuracy_richardson(estimate_step_order(b));
    double bal, bal2;
    if (isnan(b->w_check)) return NAN;
    /* the balance extrapolated to no step, at the order of its two
     * measures' quadratures (2): what the step does not explain */
    bal = b->w_bulk - b->w_hat;
    bal2 = b->wb_check - b->w_check;
    return fabs(b->w_hat - b->w_check) * f + fabs(4 * bal - bal2) / 3;
}

/* deck.echo of dc into dir; 0 or -1. */
static int estimate_echo(const deck_t *dc, const char *dir)
{
    out_t o;
    if (out_mkdir(dir) || out_open(&o, dir, "deck.echo")) return -1;
    deck_echo(dc, o.f);
    return out_close(&o);
}

/* What a companion run left: its W_hat, L0 and F_t' at the run-in's end
 * (nan where it failed). */
typedef struct {
    double w, l0, ft;
} estimate_run;

/* The end of companion c of run r: its G kept in the cache (a failure
 * said as a warning of r's deck), its context freed. */
static void estimate_companion_end(const run_ctx *r, run_ctx *c)
{
    if (c->sf) {
        char why[MODEL_MSG];
        if (surf_save(c->sf, why) && !r->quiet)
            fprintf(stderr, "recip: warning: %s: %s\n", r->d->path, why);
    }
    run_ctx_free(c);
}

/* A companion run into dir on deck dc, quiet, its results into *out.
 * With one set, it runs one cycle (dc's NCYCLES 1), from its own steady
 * sliding, unless it finds none: then all of the deck's, full, and *one
 * is cleared (its deck.echo says so: the echo reruns what it did).
 * RUN_OK or the run's code; -1 when its folder cannot be written. */
static int estimate_companion(run_ctx *r, deck_t *dc, int full, const char *dir,
                              estimate_run *out, int *one)
{
    run_ctx c;
    int rc;
    out->w = out->l0 = out->ft = NAN;
    if (estimate_echo(dc, dir)) return -1;
    if (!r->quiet) {
        const char *name = strrchr(dir, '/');
        fprintf(stderr, "recip: %s: the run again on h = %g eps, GROWTH %g, %s into %s\n",
                name ? name + 1 : dir, dc->h, dc->growth, *one ? "its first cycle" : "its cycles",
                dir);
    }
    if (run_ctx_init(&c, dc, 1)) rc = RUN_NUMFAIL;
    else {
        c.companion = 1;
        c.need_steady = *one;
        c.ncycles_full = full;
        rc = slide_scene(&c, dir, 0);
        if (*one && c.ncycles != dc->ncycles) {
            *one = 0;
            dc->ncycles = full;
            if (estimate_echo(dc, dir)) rc = -1;
        }
    }
    if (rc == RUN_OK) {
        out->w = c.st.sl.w_hat;
        out->l0 = c.st.sl.len0;
        out->ft = c.st.sl.ft_steady;
    }
    estimate_companion_end(r, &c);
    return rc;
}

/* The deck of a companion: this run's on element size h and GROWTH g, at
 * step ds and this run's tolerances, from steady sliding found directly
 * where it can be (adhesion), no estimate of its own, no output beyond
 * the tables. */
static deck_t estimate_deck(const slide_run *sr, double h, double g, double ds)
{
    const run_ctx *r = sr->r;
    deck_t dc = *r->d;
    dc.h = h;
    dc.growth = g;
    dc.sstep = ds;
    dc.wtol = sr->wtol;
    dc.cyc_tol = sr->ctol;
    dc.cyc_check = DECK_CHECK_OFF;
    dc.estimate = 0;
    if (dc.adhesion && dc.runin_mode == DECK_RUNIN_AUTO) {
        dc.runin_mode = DECK_RUNIN_STEADY;
        dc.runin = 0;
    }
    dc.nsnap = dc.nsnapx = dc.nvtk = 0;
    dc.nsweep = 0;           /* its echo: the one run it makes */
    dc.swept_blank = 0;
    return dc;
}

/* The grading companion's GROWTH: this run's excess GROWTH - 1 doubled,
 * at most 2. */
static double estimate_grading_growth(double g)
{
    return fmin(2.0, 1 + 2 * (g - 1));
}

/* The ratio of the grading companion's excess to this run's (2 unless
 * the companion's is capped): Richardson's ratio for the grading part. */
static double estimate_grading_ratio(double g)
{
    return g > 1 ? (estimate_grading_growth(g) - 1) / (g - 1) : 2.0;
}

/* CYCLE CHECK MESH (or BOTH, AUTO): the run again, quiet, on a mesh of
 * twice the element size with this run's GROWTH, into DIR/check-mesh/,
 * and on that mesh with GROWTH's excess over 1 doubled (at most 2), into
 * DIR/check-grading/ (run folders of their own with their deck.echo).
 * With a check cycle they run at twice the step, and the check's step
 * effect, W_check - W_hat, comes off their W_hat: what is left is the
 * mesh's (doc/theory.md sec. 11).  When this run's cycles began from
 * steady sliding at the step it ended with, a companion runs its first
 * cycle alone, from its own steady sliding, and this run's cycles' change
 * since its first is carried over.  Their W_hat, L0 and F_t' at the
 * run-in's end into sl.w_mesh, l0_mesh, ft_mesh and sl.w_grading, ...  A
 * companion that fails or is stopped by a signal, or cannot be set up,
 * leaves its values nan (said on stderr); the run ends as it would have.
 * RUN_OK, or RUN_NUMFAIL when a folder cannot be written. */
/* The companions on element size ratio * h: 0, or the code of the first
 * that failed (-1: a folder that cannot be written). */
static int estimate_mesh_at(slide_run *sr, double ratio, estimate_run out[2])
{
    run_ctx *r = sr->r;
    slide_books *b = &r->st.sl;
    const double h2 = ratio * r->m->mesh->h, g = r->m->mesh_growth;
    const int twice = deck_checks_step(r->d) && isfinite(b->w_check);
    const double ds = twice ? 2 * sr->dx : sr->dx;
    const char *name[2] = { "check-mesh", "check-grading" };
    int k, bad = 0;
    for (k = 0; k < 2; k++) {
        deck_t dc = estimate_deck(sr, h2, k == 0 ? g : estimate_grading_growth(g), ds);
        char dir[4200];
        int rc, one = b->steady && isfinite(b->w_first) && r->d->ncycles > 1 && b->refines == 0;
        if (one) dc.ncycles = 1;
        snprintf(dir, sizeof dir, "%s/%s", sr->dir, name[k]);
        rc = estimate_companion(r, &dc, r->d->ncycles, dir, &out[k], &one);
        if (rc < 0) {
            run_cannot_write(r, dir);
            return -1;
        }
        if (rc == RUN_OK && one) {
            out[k].w += b->w_hat - b->w_first;
            out[k].l0 += b->len0 - b->l0_first;
        }
        if (rc == RUN_OK && twice) {
            out[k].w -= b->w_check - b->w_hat;
            out[k].l0 -= b->l0_check - b->len0;
        }
        if (rc != RUN_OK && !r->quiet)
            fprintf(stderr, "recip: the companion run %s on h = %g eps %s\n", name[k], h2,
                    rc == RUN_INTERRUPTED ? "was interrupted" : "failed");
        if (rc != RUN_OK && !bad) bad = rc;
    }
    return bad;
}

int estimate_mesh(slide_run *sr)
{
    run_ctx *r = sr->r;
    slide_books *b = &r->st.sl;
    estimate_run out[2];
    int rc = estimate_mesh_at(sr, 2.0, out);
    b->mesh_ratio = 2.0;
    if (rc > 0 && rc != RUN_INTERRUPTED) {
        /* twice the element size cannot hold the contact (too coarse for
         * its cohesive zone, or a load near the pull-off): sqrt(2) times */
        if (!r->quiet)
            fprintf(stderr, "recip: the companions again on sqrt(2) times the element size\n");
        rc = estimate_mesh_at(sr, M_SQRT2, out);
        b->mesh_ratio = M_SQRT2;
    }
    if (rc < 0) return RUN_NUMFAIL;
    if (rc && !r->quiet)
        fprintf(stderr, "recip: W_hat_err without its mesh part: the companions failed\n");
    b->w_mesh = out[0].w;
    b->l0_mesh = out[0].l0;
    b->ft_mesh = out[0].ft;
    b->w_grading = out[1].w;
    b->l0_grading = out[1].l0;
    b->ft_grading = out[1].ft;
    return RUN_OK;
}

/* Richardson's signed estimate of the error of value a, b the same on a
 * discretization coarser by ratio (order p): a - limit. */
static double estimate_signed(double a, double b, double p, double ratio)
{
    return (b - a) / (pow(ratio, p) - 1);
}

/* |x|, 0 when x is nan (a part not estimated) */
static double estimate_abs(double x)
{
    return isnan(x) ? 0.0 : fabs(x);
}

/* The mesh's and the grading's parts together, m and g with their
 * signs (nan if either is).  Of opposite signs they offset, but each is
 * Richardson's under an assumed order, so only a quarter of the smaller
 * is taken off the larger (on M9 of doc/verification-accuracy.md the
 * signed sum is 0.42 of the true error). */
static double estimate_offset(double m, double g)
{
    double lo = fmin(fabs(m), fabs(g)), hi = fmax(fabs(m), fabs(g));
    if (isnan(m) || isnan(g)) return NAN;
    return (m < 0) == (g < 0) ? lo + hi : hi - 0.25 * lo;
}

/* What kept the estimate from its target, into e->why. */
static void estimate_why(const slide_run *sr, slide_error *e, double scale)
{
    const slide_books *b = &sr->r->st.sl;
    const double rtol = sr->r->d->rtol;
    double step = estimate_abs(e->step), mesh = estimate_abs(estimate_offset(e->mesh, e->grading));
    e->why[0] = '\0';
    if (e->met) return;
    if (!b->cycles_settled && estimate_abs(e->cycles) > ACCURACY_SHARE_CYCLES * rtol * scale)
        snprintf(e->why, sizeof e->why, "the cycles: NCYCLES %d ran out before they settled "
                 "(raise SLIDING NCYCLES)", sr->r->ncycles);
    else if (step >= mesh && b->refine_stopped)
        snprintf(e->why, sizeof e->why, "the step: %s (DSTEP %g eps)",
                 b->refine_stopped == 2 ? "a cycle at half the step failed" :
                 sr->r->d->budget > 0 && out_clock(1) > sr->r->d->budget ? "the time budget "
                 "(ACCURACY BUDGET/S) was spent" : "it was halved as often as it may be",
                 sr->dx);
    else if (step >= mesh)
        snprintf(e->why, sizeof e->why, "the step: DSTEP %g eps%s (set SLIDING DSTEP/EPS 0, "
                 "or smaller)", sr->dx, sr->can_refine ? "" : " is not under the step control");
    else
        snprintf(e->why, sizeof e->why, "the mesh: H/EPS %g, GROWTH %g (set MESH H/EPS or "
                 "GROWTH smaller, or ACCURACY RTOL smaller to have the code choose them)",
                 sr->r->m->mesh->h, sr->r->m->mesh_growth);
}

void estimate_error(const slide_run *sr, slide_error *e)
{
    const run_ctx *r = sr->r;
    const run_state *st = &r->st;
    const slide_books *b = &st->sl;
    const double rtol = r->d->rtol, pm = ACCURACY_P_MESH, pg = ACCURACY_P_GRADING;
    const double fs = accuracy_richardson(estimate_step_order(b)), q = b->mesh_ratio;
    const double gr = estimate_grading_ratio(r->m->mesh_growth);
    double state = st->cmap.q0 ? b->state_change / (1 - st->cmap.rho[0]) : NAN;
    double floor = r->d->cyc_wfloor * sol_compressive_force(st->s) / r->m->r;
    double scale = fmax(fabs(b->w_hat), floor), fc = sol_compressive_force(st->s);
    double l0m, l0g, ftm, ftg;
    int want_step = deck_checks_step(r->d), want_mesh = deck_checks_mesh(r->d);
    e->cycles = isnan(state) ? NAN : fabs(b->w_hat) * state;
    e->step = estimate_step_part(b);
    e->balance = fabs(b->w_bulk - b->w_hat);
    /* the mesh's and the grading's with their signs: the one a stiffness
     * too low, the other too high, they offset (doc/theory.md sec. 11) */
    e->mesh = estimate_signed(b->w_hat, b->w_mesh, pm, q);
    e->grading = estimate_signed(b->w_mesh, b->w_grading, pg, gr);
    e->cutoff = NAN;
    if (r->m->tail && fc > 0) {
        double t = sol_tail_force(r->m, st->s) / fc;
        e->cutoff = fabs(b->w_hat) * t * t;
    }
    e->w_err = estimate_abs(e->cycles) + (isnan(e->step) ? e->balance : e->step) +
               estimate_abs(estimate_offset(e->mesh, e->grading)) + estimate_abs(e->cutoff);
    l0m = estimate_signed(b->len0, b->l0_mesh, pm, q);
    l0g = estimate_signed(b->l0_mesh, b->l0_grading, pg, gr);
    e->l0_err = (isnan(state) ? 0.0 : b->len0 * state) +
                estimate_abs(fs * (b->l0_check - b->len0)) + estimate_abs(estimate_offset(l0m, l0g));
    /* Ft_steady is the run-in's: its error is known where it was steady */
    ftm = estimate_signed(b->ft_steady, b->ft_mesh, pm, q);
    ftg = estimate_signed(b->ft_mesh, b->ft_grading, pg, gr);
    e->ft_err = b->steady ? estimate_abs(estimate_offset(ftm, ftg)) / r->m->r : NAN;
    e->met = e->w_err <= rtol * scale && e->l0_err <= rtol * b->len0 &&
             (isnan(e->ft_err) || e->ft_err <= rtol * fabs(b->ft_steady / r->m->r));
    if ((want_step && isnan(e->step)) || (want_mesh && isnan(e->mesh + e->grading))) {
        e->met = 0;
        snprintf(e->why, sizeof e->why, "%s failed, its part of the estimate unknown",
                 want_step && isnan(e->step) ? "the check cycle at twice the step"
                                              : "a companion on a coarser mesh");
        return;
    }
    estimate_why(sr, e, scale);
}

/* ---------------------------------------------------------------------- */
/* LOAD and APPROACH                                                       */

/* What a LOAD or APPROACH companion leaves: L, delta, the pull-off. */
typedef struct {
    double l, delta, pull;
} estimate_static_run;

/* A LOAD or APPROACH companion of deck dc into dir, quiet; its values
 * into *out (nan where it failed).  RUN_OK or its code; -1 when its
 * folder cannot be written. */
static int estimate_static_companion(const run_ctx *r, const deck_t *dc, const char *dir,
                                     estimate_static_run *out)
{
    run_ctx c;
    int rc;
    out->l = out->delta = out->pull = NAN;
    if (out_mkdir(dir) || estimate_echo(dc, dir)) return -1;
    if (run_ctx_init(&c, dc, 1)) rc = RUN_NUMFAIL;
    else {
        c.companion = 1;
        rc = dc->approach ? approach_scene(&c, dir) : static_scene(&c, dir);
    }
    if (rc == RUN_OK) {
        out->l = sol_contact_length(c.st.s, c.m->adhesion);
        out->delta = c.st.s->delta;
        out->pull = c.pulloff;
    }
    estimate_companion_end(r, &c);
    return rc;
}

/* The companions of a LOAD or APPROACH run on element size ratio h (and
 * the grading's, and for APPROACH one at twice the increment on this
 * mesh) into out[0..2]: 0, or the first failure's code. */
static int estimate_static_at(const run_ctx *r, const char *dir, double ratio,
                              estimate_static_run out[3])
{
    const char *name[3] = { "check-mesh", "check-grading", "check-step" };
    const double g = r->m->mesh_growth;
    int k, bad = 0;
    for (k = 0; k < 3; k++) {
        deck_t dc = *r->d;
        char sub[4200];
        int rc;
        out[k].l = out[k].delta = out[k].pull = NAN;
        if (k == 2 && !r->d->approach) break;
        dc.cyc_check = DECK_CHECK_OFF;
        dc.estimate = 0;
        dc.nvtk = 0;
        dc.nsweep = 0;
        dc.swept_blank = 0;
        dc.h = k < 2 ? ratio * r->m->mesh->h : r->m->mesh->h;
        dc.growth = k == 1 ? estimate_grading_growth(g) : g;
        if (dc.approach) {
            double ds = r->d->dstep > 0 ? r->d->dstep : model_dstep_auto(r->m->mesh->h);
            dc.dstep = k == 2 ? 2 * ds : ds;
        }
        snprintf(sub, sizeof sub, "%s/%s", dir, name[k]);
        rc = estimate_static_companion(r, &dc, sub, &out[k]);
        if (rc < 0) return -1;
        if (rc != RUN_OK && !bad) bad = rc;
    }
    return bad;
}

void estimate_static(run_ctx *r, const char *dir, scene_error *e)
{
    const sol_t *s = r->st.s;
    const double rtol = r->d->rtol, pm = ACCURACY_P_MESH, pg = ACCURACY_P_GRADING;
    const double gr = estimate_grading_ratio(r->m->mesh_growth);
    double l = sol_contact_length(s, r->m->adhesion), ratio = 2.0, cut = 0, fc;
    estimate_static_run out[3];
    int rc;
    e->l_err = e->delta_err = e->pull_err = NAN;
    e->met = 0;
    e->why[0] = '\0';
    if (!deck_checks_mesh(r->d)) return;
    rc = estimate_static_at(r, dir, ratio, out);
    if (rc > 0 && rc != RUN_INTERRUPTED) {
        ratio = M_SQRT2;
        rc = estimate_static_at(r, dir, ratio, out);
    }
    if (rc < 0) {
        snprintf(e->why, sizeof e->why, "a companion's folder under %s cannot be written", dir);
        return;
    }
    /* the tail beyond an automatic cutoff, as for sliding */
    fc = sol_compressive_force(s);
    if (r->m->tail && fc > 0) {
        double t = sol_tail_force(r->m, s) / fc;
        cut = t * t;
    }
    e->l_err = estimate_offset(estimate_signed(l, out[0].l, pm, ratio),
                               estimate_signed(out[0].l, out[1].l, pg, gr)) + cut * l;
    e->delta_err = estimate_offset(estimate_signed(s->delta, out[0].delta, pm, ratio),
                                   estimate_signed(out[0].delta, out[1].delta, pg, gr)) +
                   cut * fabs(s->delta);
    if (r->d->approach)
        e->pull_err = estimate_offset(estimate_signed(r->pulloff, out[0].pull, pm, ratio),
                                      estimate_signed(out[0].pull, out[1].pull, pg, gr)) +
                      fabs(estimate_signed(r->pulloff, out[2].pull, ACCURACY_P_STEP, 2.0)) +
                      cut * fabs(r->pulloff);
    if (rc) {
        snprintf(e->why, sizeof e->why, "a companion on a coarser mesh%s failed, its part of "
                 "the estimate unknown", r->d->approach ? " or step" : "");
        return;
    }
    /* delta is measured from the free surface far off: at a LOAD its scale
     * is the contact's own indentation a^2/(2R) as much as delta itself */
    if (r->d->approach) e->met = e->pull_err <= rtol * fabs(r->pulloff);
    else e->met = e->l_err <= rtol * l &&
                  e->delta_err <= rtol * fmax(fabs(s->delta), l * l / (8 * r->m->r));
    if (!e->met)
        snprintf(e->why, sizeof e->why, "the mesh: H/EPS %g, GROWTH %g (set MESH H/EPS or "
                 "GROWTH smaller, or ACCURACY RTOL smaller to have the code choose them)%s",
                 r->m->mesh->h, r->m->mesh_growth,
                 r->d->approach ? ", or the approach increment (APPROACH DSTEP/EPS)" : "");
}
