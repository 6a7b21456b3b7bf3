/* estimate.c -- the error estimate of a sliding run's W_hat (CYCLE CHECK,
 * doc/theory.md sec. 7, the error estimate): one cycle more at twice the
 * step (STEP), and the run again on a mesh twice as coarse (MESH). */
#include "run_ctx.h"
#include "out.h"

#include <math.h>
#include <stdio.h>

/* CYCLE CHECK STEP: one cycle more from the last one's end, every leg
 * step twice as long, outside the tables; its W_hat into sl.w_check
 * (W_hat_err's step part, doc/theory.md sec. 7, the error estimate), and
 * the state back as the last cycle left it.  A step of it that fails, or
 * a signal, leaves w_check nan (said on stderr); the run ends as it
 * would have.  RUN_OK, or RUN_NUMFAIL out of memory. */
int estimate_step(slide_run *sr)
{
    run_ctx *r = sr->r;
    run_state *st = &r->st;
    const slide_books keep = st->sl;
    step_keep k = { 0 };
    double w = NAN;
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
    st->sl.c_cycle = st->s->c;
    while (rc == RUN_OK && st->sl.leg < 2) rc = leg_run(sr);
    if (rc == RUN_OK) w = (st->work_ft - st->sl.work_cycle0) / (r->m->r * sr->stroke);
    else if (!r->quiet)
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
    return rc;
}

/* deck.echo of dc into dir; 0 or -1. */
static int estimate_echo(const deck_t *dc, const char *dir)
{
    out_t o;
    if (out_mkdir(dir) || out_open(&o, dir, "deck.echo")) return -1;
    deck_echo(dc, o.f);
    return out_close(&o);
}

/* The companion run of CYCLE CHECK MESH into dir on deck dc (its
 * NCYCLES 1 when one is set), its W_hat into *w.  A one-cycle companion
 * that finds no steady sliding runs full cycles instead, from the
 * relaxed contact, and its deck.echo says so (*one cleared): the echo
 * reruns what it did.  RUN_OK or the run's code; -1 when its folder
 * cannot be written. */
static int estimate_companion(run_ctx *r, deck_t *dc, int full, const char *dir, double *w,
                              int *one)
{
    run_ctx c;
    int rc;
    if (estimate_echo(dc, dir)) return -1;
    if (!r->quiet)
        fprintf(stderr, "recip: check-mesh: the run again on h = %g eps, GROWTH %g, %d cycle%s "
                "into %s\n", dc->h, dc->growth, dc->ncycles, dc->ncycles == 1 ? "" : "s", dir);
    if (run_ctx_init(&c, dc, 1)) rc = RUN_NUMFAIL;
    else {
        c.need_steady = *one;
        c.ncycles_full = full;
        rc = slide_scene(&c, dir, 0);
        if (*one && c.ncycles != dc->ncycles) {
            if (!r->quiet)
                fprintf(stderr, "recip: check-mesh: the companion found no steady sliding: "
                        "it ran %d cycles at most\n", full);
            *one = 0;
            dc->ncycles = full;
            if (estimate_echo(dc, dir)) rc = -1;
        }
    }
    *w = rc == RUN_OK ? c.st.sl.w_hat : NAN;
    if (c.sf) {
        char why[MODEL_MSG];
        if (surf_save(c.sf, why) && !r->quiet)
            fprintf(stderr, "recip: warning: %s: %s\n", r->d->path, why);
    }
    run_ctx_free(&c);
    return rc;
}

/* CYCLE CHECK MESH (or BOTH): the run again, quiet, on a mesh twice as
 * coarse (element size 2h, GROWTH's excess over 1 doubled, at most 2) at
 * the same step, into DIR/check-mesh/ (a run folder of its own with its
 * deck.echo); the periodic W_hat on that mesh into sl.w_mesh.  When this
 * run's cycles began from steady sliding, the companion runs its first
 * cycle alone, from its own steady sliding, and w_mesh = W_hat + its
 * W_hat - this run's first W_hat: the two first cycles differ by the
 * mesh as the periodic ones do (doc/theory.md sec. 7, the error
 * estimate).  A companion that finds no steady sliding goes on with all
 * the cycles, and w_mesh is its W_hat.  A companion that fails or is
 * stopped by a signal, or cannot be set up, leaves w_mesh nan (said on
 * stderr); the run ends as it would have.  RUN_OK, or RUN_NUMFAIL when
 * its folder cannot be written. */
int estimate_mesh(slide_run *sr)
{
    run_ctx *r = sr->r;
    const slide_books *b = &r->st.sl;
    deck_t dc = *r->d;
    char dir[4200];
    double w = NAN;
    int rc, first = b->steady && isfinite(b->w_first) && r->d->ncycles > 1;
    dc.h = 2 * r->m->mesh->h;
    dc.growth = fmin(2.0, 1 + 2 * (dc.growth - 1));
    dc.sstep = sr->dx;
    dc.cyc_check = DECK_CHECK_OFF;
    dc.nsnap = dc.nsnapx = dc.nvtk = 0;
    dc.nsweep = 0;           /* its echo: the one run it makes */
    dc.swept_blank = 0;
    if (first) dc.ncycles = 1;
    snprintf(dir, sizeof dir, "%s/check-mesh", sr->dir);
    rc = estimate_companion(r, &dc, r->d->ncycles, dir, &w, &first);
    if (rc == RUN_OK && first) w = b->w_hat + (w - b->w_first);
    if (rc < 0) return run_cannot_write(r, dir);
    if (rc != RUN_OK && !r->quiet)
        fprintf(stderr, "recip: the companion run on the coarser mesh %s: W_hat_err without "
                "its mesh part\n", rc == RUN_INTERRUPTED ? "was interrupted" : "failed");
    r->st.sl.w_mesh = w;
    return RUN_OK;
}
