/* slide.c -- the sliding scene (SLIDING), named steps over one run_state
 * (state.h, doc/theory.md sec. 7): load the start of the track (or resume
 * a checkpoint, ckpt.h), run in, then cycles of two legs (leg.c), each
 * cycle closed by its books and its cycle map (cycle.c), the error
 * estimate's runs (estimate.c), and the summary. */
#include "run_ctx.h"
#include "ckpt.h"
#include "lcache.h"
#include "out.h"
#include "report.h"
#include "steady.h"
#include "visco.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Write the checkpoint of the run's state; 0, or 1 having said why. */
static int slide_checkpoint(slide_run *sr)
{
    char why[CKPT_MSG];
    if (!ckpt_save(&sr->r->st, sr->r->d, sr->dir, CKPT_NAME, why)) return 0;
    fprintf(stderr, "%s: %s\n", sr->r->d->path, why);
    return 1;
}

/* A step failed after NCUT bisections: the last converged state goes into
 * the checkpoint (to look at, or to go on from with other SOLVER
 * settings), and the message names the step.  RUN_NUMFAIL. */
int slide_step_failed(slide_run *sr)
{
    const run_state *st = &sr->r->st;
    const deck_t *d = sr->r->d;
    int bad = slide_checkpoint(sr);
    /* a tensile load the sliding contact cannot hold: Newton circles the
     * fold, and its own message does not say so */
    int apart = sr->force_ctl && sr->target < 0 && !strstr(sr->msg, "came apart");
    fprintf(stderr, "%s: SLIDING: the step from c/eps = %g (t_hat = %g, step %ld) "
                    "failed after %d bisections: %s%s%s\n", d->path, st->s->c, st->sl.t,
            st->steps, d->ncut, sr->msg,
            apart ? "; at a tensile LOAD this is likely no equilibrium: past the pull-off of "
                    "the sliding contact (the contact came apart)?" : "",
            bad ? "; no checkpoint written" : "; the last converged state is in the checkpoint");
    return RUN_NUMFAIL;
}

/* A signal arrived: the state after the step in hand goes into the
 * checkpoint.  RUN_INTERRUPTED. */
int slide_interrupted(slide_run *sr)
{
    const run_state *st = &sr->r->st;
    const deck_t *d = sr->r->d;
    int bad = slide_checkpoint(sr);
    fprintf(stderr, "%s: interrupted at t_hat = %g, c/eps = %g; %s\n", d->path, st->sl.t,
            st->s->c, bad ? "the checkpoint could not be written" :
            "checkpoint written: continue with --restart");
    return RUN_INTERRUPTED;
}

/* The scene's numbers, the tables opened, the run-in's ring buffers and
 * the snapshots allocated. */
static int slide_begin(slide_run *sr, run_ctx *r, const char *dir)
{
    const deck_t *d = r->d;
    const model_t *m = r->m;
    run_state *st = &r->st;
    int k, nsnap = d->nsnap + d->nsnapx;
    memset(sr, 0, sizeof *sr);
    sr->r = r;
    sr->dir = dir;
    sr->force_ctl = d->load;
    sr->target = d->load ? d->fn_hat * m->r : 0.0;
    sr->v = d->v_hat;
    sr->stroke = d->stroke;
    sr->dx = d->sstep > 0 ? d->sstep : m->mesh->h;
    sr->relax_len = sr->v * visco_retardation(st->vis);
    sr->runin_max = d->runin_mode == DECK_RUNIN_STEADY ? d->runin : m->runin;
    sr->window = fmax(fmin(sr->relax_len, 0.5 * sr->runin_max), 2 * sr->dx);
    sr->nleg = (int)ceil(sr->stroke / sr->dx - 1e-9);
    sr->total = sr->runin_max + 2.0 * sr->stroke * d->ncycles;
    if (out_open(&st->hist, dir, "history.dat") || out_open(&st->cycles, dir, "cycles.dat"))
        return run_cannot_write(r, dir);
    st->nring = (int)ceil(sr->window / sr->dx) + 1;
    st->ring_ft = calloc((size_t)st->nring, sizeof(double));
    st->ring_len = calloc((size_t)st->nring, sizeof(double));
    st->snap = calloc((size_t)(nsnap > 0 ? nsnap : 1), sizeof *st->snap);
    if (st->snap) st->nsnap = nsnap;
    for (k = 0; k < st->nsnap; k++)
        if (!(st->snap[k].p = calloc((size_t)st->s->ns, sizeof(double)))) break;
    if (!st->ring_ft || !st->ring_len || !st->snap || k < st->nsnap || cycle_alloc(sr) ||
        (d->adapt && step_keep_alloc(r, &r->undo))) {
        fprintf(stderr, "%s: out of memory\n", d->path);
        return RUN_NUMFAIL;
    }
    return RUN_OK;
}

/* RUNIN STEADY: from the relaxed contact in hand, steady sliding found
 * directly (steady.h, doc/theory.md sec. 7) as the state the cycles start
 * from.  If it cannot be found, the cycles start from the relaxed contact
 * (unsteady, warned): the periodic cycle does not depend on its start. */
static void slide_steady(slide_run *sr)
{
    run_ctx *r = sr->r;
    run_state *st = &r->st;
    steady_stats ss;
    newton_opts opt;
    char msg[NEWTON_MSG];
    int rc;
    if (visco_narm(st->vis) == 0) {     /* elastic: the loaded contact slides steadily */
        st->sl.steady = 1;
        return;
    }
    path_opts_from_deck(r->d, &opt);
    rc = steady_solve(&(steady_problem){ .m = r->m, .sf = r->sf, .v = sr->v, .opt = &opt,
                                         .force_ctl = sr->force_ctl, .target = sr->target },
                      st->vis, st->s, &ss, msg);
    if (rc) {
        fprintf(stderr, "recip: warning: %s: RUNIN STEADY: no steady sliding found (%s); the cycles "
                "start from the relaxed contact\n", r->d->path, msg);
        step_history_start(r);
        return;
    }
    step_forces(r);
    st->ft_prime = sol_tangential_force(r->m, st->s);
    st->diss = visco_dissipation(st->vis, NULL, r->scratch);
    st->sl.steady = 1;
    if (!r->quiet) {
        char jumps[64] = "";
        if (ss.jumps)
            snprintf(jumps, sizeof jumps, " and %d proximal steps across a fold", ss.jumps);
        fprintf(stderr, "recip: steady sliding found directly at c/eps = %g: %d Newton "
                "iterations in %d continuation steps%s, %d interacting nodes, %d nodes "
                "ahead of the fine zone\n", st->s->c, ss.iters, ss.lambdas, jumps, ss.window,
                ss.ahead);
    }
}

/* equil_load, or (SURFACE path, adhesion) the same load read from the cache
 * (lcache.h) when a run before this one left it; a load made here is
 * left there for the runs after it. */
static int slide_load(slide_run *sr)
{
    static int warned = 0;
    run_ctx *r = sr->r;
    newton_work *w = r->st.solver;
    unsigned long long key = 0;
    long c0[3], c1[3];
    char why[MODEL_MSG];
    int rc;
    if (r->sf && r->m->adhesion) {
        key = lcache_key(r->d, r->sf->key, r->st.s->c, sr->force_ctl, sr->target);
        if (lcache_load(key, r->st.s, w)) return 0;
    }
    newton_stats(w, &c0[0], &c0[1], &c0[2]);
    rc = equil_load(r, sr->force_ctl, sr->target, sr->msg);
    if (rc || !key) return rc;
    newton_stats(w, &c1[0], &c1[1], &c1[2]);
    c1[0] -= c0[0]; c1[1] -= c0[1]; c1[2] -= c0[2];
    if (lcache_save(key, r->st.s, w, c1, why) && !warned) {
        fprintf(stderr, "recip: warning: %s: %s; the run goes on\n", r->d->path, why);
        warned = 1;                 /* once: a sweep's tasks share one process */
    }
    return 0;
}

/* Load the start of the track: the indenter brought to its load on the
 * relaxed substrate at c = -track/2, where the history starts
 * (doc/theory.md sec. 7, item 1); the tables' headers written.  RUNIN
 * STEADY loads at c = track/2 - TRAVEL (the run-in's travel after it, 0
 * by default) and finds steady sliding there. */
static int slide_load_track(slide_run *sr)
{
    run_ctx *r = sr->r;
    run_state *st = &r->st;
    int rc;
    report_history_head(&st->hist);
    report_cycles_head(&st->cycles);
    st->s->c = r->d->runin_mode == DECK_RUNIN_STEADY ? 0.5 * r->m->track_len - r->d->runin
                                                     : -0.5 * r->m->track_len;
    rc = slide_load(sr);
    if (rc == NEWTON_INTERRUPTED) {
        /* nothing to keep yet: the run starts again from the beginning */
        fprintf(stderr, "%s: interrupted while loading the start of the track; "
                        "nothing to restart from: run it again\n", r->d->path);
        return RUN_INTERRUPTED;
    }
    if (rc) {
        fprintf(stderr, "%s: SLIDING: no equilibrium at the start of the track "
                        "(c/eps = %g): %s\n", r->d->path, st->s->c, sr->msg);
        return RUN_NUMFAIL;
    }
    step_history_start(r);
    if (r->d->runin_mode == DECK_RUNIN_STEADY) slide_steady(sr);
    st->work_ft = st->work_bulk = 0;
    st->sl.phase = SLIDE_RUNIN;
    st->sl.w_prev = st->sl.w_change = st->sl.w_check = st->sl.w_first = NAN;
    st->sl.state_change = st->sl.resid_norm = st->sl.resid_prev = st->sl.resid_max = NAN;
    st->sl.acc_used = st->cmap.acc ? 1 : 0;
    return RUN_OK;
}

/* --restart: the state and the tables so far from DIR/checkpoint. */
static int slide_resume(slide_run *sr)
{
    run_ctx *r = sr->r;
    char msg[CKPT_MSG];
    if (ckpt_load(&r->st, r->d, sr->dir, msg)) {
        fprintf(stderr, "%s: --restart: %s\n", r->d->path, msg);
        return RUN_BADDECK;
    }
    if (msg[0]) fprintf(stderr, "recip: %s\n", msg);
    if (!r->quiet)
        fprintf(stderr, "recip: restarting from %s/checkpoint at t_hat = %g, c/eps = %g\n",
                sr->dir, r->st.sl.t, r->st.s->c);
    resume_reopen(sr);
    return RUN_OK;
}

/* Sliding begins: from here a step is finished before a signal is heeded,
 * and the progress clock runs. */
static void slide_go(slide_run *sr)
{
    sr->r->sliding = 1;
    report_clock_start(&sr->clock, sr->r->st.steps);
}

/* The run-in's steadiness: F_t' and L within WTOL (plus 1e-6 absolute, in
 * F_hat for F_t') of their values a window's travel ago; the ring then
 * takes the new ones. */
static void slide_runin_watch(slide_run *sr)
{
    const deck_t *d = sr->r->d;
    const model_t *m = sr->r->m;
    run_state *st = &sr->r->st;
    slide_books *b = &st->sl;
    double lnow = sol_contact_length(st->s, m->adhesion), fnow = st->ft_prime;
    long slot = b->runin_steps % st->nring;
    if (b->runin_steps >= st->nring - 1) {
        double tolf = d->wtol * fabs(fnow) + 1e-6 * m->r, toll = d->wtol * lnow + 1e-6;
        if (fabs(fnow - st->ring_ft[slot]) <= tolf && fabs(lnow - st->ring_len[slot]) <= toll)
            b->steady = 1;
    }
    st->ring_ft[slot] = fnow;
    st->ring_len[slot] = lnow;
    b->runin_steps++;
}

/* One step of the run-in towards +x: the step, its row and field, the
 * steadiness test. */
static int slide_runin_step(slide_run *sr)
{
    run_ctx *r = sr->r;
    run_state *st = &r->st;
    slide_books *b = &st->sl;
    sol_t *s = st->s;
    double ddx = fmin(sr->dx, sr->runin_max - b->travel);
    if (step_take(r, s->c + ddx, s->delta, ddx / sr->v, sr->force_ctl, sr->target, 0, sr->msg))
        return slide_step_failed(sr);
    b->t += ddx / sr->v;
    b->travel += ddx;
    if (st->steps % r->d->every == 0) report_history_row(st->hist.f, r->m, st, 1, 0);
    if (run_vtk(r, sr->dir, st->steps, b->t)) return RUN_NUMFAIL;
    slide_runin_watch(sr);
    if (!r->quiet)
        report_progress(&sr->clock, "run-in", b->travel, sr->total, st->steps, s->iters, 0);
    return RUN_OK;
}

/* The run-in may end here: steady (unless RUNIN MODE FULL), with a stroke
 * and the window (or all the run-in's travel) behind it. */
static int slide_runin_settled(const slide_run *sr)
{
    const slide_books *b = &sr->r->st.sl;
    return b->steady && sr->r->d->runin_mode == DECK_RUNIN_AUTO &&
           b->travel >= fmax(sr->stroke, fmin(sr->window, sr->runin_max));
}

/* The run-in's end: its steady values kept (a warning if it never
 * settled), the first cycle next, if there is one. */
static void slide_runin_end(slide_run *sr)
{
    run_state *st = &sr->r->st;
    slide_books *b = &st->sl;
    b->len0 = sol_contact_length(st->s, sr->r->m->adhesion);
    b->ft_steady = st->ft_prime;
    if (!b->steady) report_warn_unsteady(sr->r->d, b, sr->relax_len);
    b->phase = sr->r->d->ncycles > 0 ? SLIDE_CYCLES : SLIDE_DONE;
    b->cycle = 1;
    b->leg = b->leg_step = 0;
}

/* Run in towards +x until F_t' and L stop changing over the relaxation
 * length, or the run-in's travel is used up (doc/theory.md sec. 7, 2). */
static int slide_run_in(slide_run *sr)
{
    slide_books *b = &sr->r->st.sl;
    while (b->phase == SLIDE_RUNIN) {
        int rc, done = 1;
        if (b->travel < sr->runin_max - 1e-9 * sr->dx) {
            if ((rc = slide_runin_step(sr)) != RUN_OK) return rc;
            done = slide_runin_settled(sr);
        }
        if (done) slide_runin_end(sr);
        resume_step_done(sr);
        if (run_stop_requested()) return slide_interrupted(sr);
    }
    return RUN_OK;
}

/* A cycle begins: its energy books start, its snapshots are taken afresh. */
static void slide_begin_cycle(slide_run *sr)
{
    run_state *st = &sr->r->st;
    int k;
    st->sl.work_cycle0 = st->work_ft;
    st->sl.bulk_cycle0 = st->work_bulk;
    st->sl.c_cycle = st->s->c;
    for (k = 0; k < st->nsnap; k++) st->snap[k].taken = 0;
    if (st->cmap.q0) visco_q(st->vis, st->cmap.q0);     /* x of the cycle map */
    if (st->cmap.x0) step_pack_save(sr->r, st->cmap.x0);
}

/* The cycles may stop: W_hat changed by less than WTOL and the cycle is
 * periodic, its work balancing the bulk dissipation to 1% (at high speed
 * W_hat settles long before the stored energy does). */
static int slide_settled(const slide_run *sr, double dw, double floor)
{
    const slide_books *b = &sr->r->st.sl;
    const cycle_map *cm = &sr->r->st.cmap;
    int small = fabs(b->w_hat) < floor;
    if (isnan(b->w_change) || !b->periodic) return 0;
    if (small ? fabs(dw) > sr->r->d->wtol * floor : fabs(b->w_change) > sr->r->d->wtol)
        return 0;
    /* accelerated: the state too has come back, its error estimated as its
     * change over 1 - rho (rho the slowest mode's contraction) within
     * CYCLE TOL; the cycle reported is a real one, from the last start */
    return !cm->acc || b->state_change <= sr->r->d->cyc_tol * (1 - cm->rho[0]);
}

/* The floor of the energy balance's scale: CYCLE WFLOOR times the
 * compressive force of the contact over R (W_hat's unit: the work of that
 * force over the stroke, over E0* R l0), so that a cycle whose W_hat and
 * W_hat_bulk are both round-off (an elastic substrate) is balanced. */
static double slide_wfloor(const slide_run *sr)
{
    return sr->r->d->cyc_wfloor * sol_compressive_force(sr->r->st.s) / sr->r->m->r;
}

/* The cycle balanced its bulk dissipation to 1%, of |W_hat| or of the
 * floor when W_hat is smaller. */
static int slide_balanced(const slide_books *b, double floor)
{
    if (fabs(b->w_hat) < floor) return fabs(b->w_bulk - b->w_hat) <= 0.01 * floor;
    return b->w_hat != 0 && fabs((b->w_bulk - b->w_hat) / b->w_hat) <= 0.01;
}

/* Close the cycle: W_hat from the work of -F_t' over it and its bulk
 * twin, the change from the cycle before, its row and line; the run is
 * done once the cycles settled, or after NCYCLES. */
static void slide_close_cycle(slide_run *sr)
{
    run_ctx *r = sr->r;
    run_state *st = &r->st;
    slide_books *b = &st->sl;
    const double norm = r->m->r * sr->stroke, floor = slide_wfloor(sr);
    double dw;
    b->leg = 0;
    b->w_hat = (st->work_ft - b->work_cycle0) / norm;
    b->w_bulk = (st->work_bulk - b->bulk_cycle0) / norm;
    b->defect = b->defect_sum / norm;
    b->defect_sum = 0;
    b->w_change = isnan(b->w_prev) ? NAN :
        (b->w_hat - b->w_prev) / (fabs(b->w_hat) > 0 ? fabs(b->w_hat) : 1.0);
    dw = b->w_hat - b->w_prev;
    if (st->cmap.q0) cycle_change(r);
    report_cycles_row(st->cycles.f, b);
    if (!r->quiet) report_cycle(b);
    b->w_prev = b->w_hat;
    if (b->cycle == 1) b->w_first = b->w_hat;
    b->cycles_done = b->cycle;
    b->periodic = slide_balanced(b, floor);
    sr->can_roll = 0;
    if (slide_settled(sr, dw, floor) || ++b->cycle > r->ncycles) {
        b->phase = SLIDE_DONE;
        /* a one-cycle companion's first cycle is not meant to be periodic */
        if (!b->periodic && b->w_hat > 1e-12 && !r->need_steady) report_warn_not_periodic(r->d, b);
    } else if (st->cmap.acc)
        cycle_next(sr);
}

/* One reciprocating cycle of stroke l0 from where it stands: a leg
 * towards -x, one back towards +x, then its books (doc/theory.md sec. 7,
 * 3).  A cycle accelerator hooks in here: it sees the state at the
 * cycle's start (slide_begin_cycle) and at its close. */
static int slide_cycle(slide_run *sr)
{
    slide_books *b = &sr->r->st.sl;
    if (b->leg == 0 && b->leg_step == 0) slide_begin_cycle(sr);
    while (b->leg < 2) {
        int rc = leg_run(sr);
        if (rc == SLIDE_ROLLED) {         /* the cycle again, from the plain map */
            slide_begin_cycle(sr);
            continue;
        }
        if (rc != RUN_OK) return rc;
    }
    slide_close_cycle(sr);
    return RUN_OK;
}

/* The end of the run: the tables closed, the snapshots, the profile and
 * the summary written, the checkpoint removed, the result line. */
static int slide_summary(slide_run *sr)
{
    run_ctx *r = sr->r;
    run_state *st = &r->st;
    const model_t *m = r->m;
    char path[4200];
    report_sum sum;
    if (!r->quiet)
        report_progress(&sr->clock, "done", st->sl.travel, st->sl.travel, st->steps,
                        st->s->iters, 1);
    if (out_close(&st->hist) || out_close(&st->cycles) ||
        (st->nsnap > 0 && report_snapshots(m, st->s, st->snap, st->nsnap, sr->dir)) ||
        report_profile(m, st->s, sr->dir))
        return run_cannot_write(r, sr->dir);
    memset(&sum, 0, sizeof sum);
    report_put_state(&sum, m, st->s);
    report_put_slide(&sum, st, m, r->d, sr->relax_len, leg_adaptive(sr) ? sr->dx : 0);
    report_put_solver(&sum, m, st->solver, r->sf);
    report_put_si(&sum, r->d);
    if (report_summary(sr->dir, "reciprocating sliding", &sum))
        return run_cannot_write(r, sr->dir);
    snprintf(path, sizeof path, "%s/checkpoint", sr->dir);
    remove(path);
    if (!r->quiet) report_result_slide(r->d, &st->sl, sr->dir);
    if (!r->quiet) report_result_si(&sum, sr->dir);
    return RUN_OK;
}

/* Reciprocating sliding (doc/theory.md sec. 7): load the start of the
 * track (or resume a checkpoint), run in, the cycles, the summary.  A
 * failure leaves no table half written. */
int slide_scene(run_ctx *r, const char *dir, int restart)
{
    slide_run sr;
    int rc = slide_begin(&sr, r, dir);
    if (rc == RUN_OK) rc = restart ? slide_resume(&sr) : slide_load_track(&sr);
    if (rc == RUN_OK) {
        slide_go(&sr);
        sr.raise_base = r->st.steps;
        rc = slide_run_in(&sr);
    }
    if (rc == RUN_OK && r->need_steady && !r->st.sl.steady) {
        r->ncycles = r->ncycles_full;    /* steady sliding: found, or run in */
        r->need_steady = 0;
    }
    while (rc == RUN_OK && r->st.sl.phase == SLIDE_CYCLES) rc = slide_cycle(&sr);
    if (rc == RUN_OK) resume_cycles_done(&sr);
    r->st.sl.w_mesh = NAN;
    if (rc == RUN_OK && (r->d->cyc_check & DECK_CHECK_STEP) && r->d->ncycles > 0)
        rc = estimate_step(&sr);
    if (rc == RUN_OK && (r->d->cyc_check & DECK_CHECK_MESH) && r->d->ncycles > 0)
        rc = estimate_mesh(&sr);
    if (rc == RUN_OK) rc = slide_summary(&sr);
    if (r->st.hist.f) out_abort(&r->st.hist);
    if (r->st.cycles.f) out_abort(&r->st.cycles);
    return rc;
}
