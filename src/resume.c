/* resume.c -- the checkpoints of a sliding run besides those a signal and
 * a failed step write (see run_ctx.h): a periodic one every
 * RECIP_CHECKPOINT_EVERY seconds of wall time, so that a run killed
 * without a signal (SIGKILL, an OOM kill, a node lost, a time limit
 * without a warning) loses minutes, not the run; and the state after the
 * last cycle of a run that NCYCLES stopped (DIR/checkpoint.end), from
 * which --restart with a larger NCYCLES goes on. */
#include "run_ctx.h"
#include "ckpt.h"
#include "out.h"
#include "report.h"
#include "visco.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The interval between periodic checkpoints: *secs seconds of wall time
 * (0: after every step), or *steps time steps when > 0; none when *secs
 * < 0.  RECIP_CHECKPOINT_EVERY: seconds, "N steps" or "off"; default
 * RESUME_EVERY seconds. */
#define RESUME_EVERY 600.0

static void resume_interval(double *secs, long *steps)
{
    static int warned = 0;
    const char *e = getenv("RECIP_CHECKPOINT_EVERY");
    char unit[16] = "";
    double t;
    int k;
    *secs = RESUME_EVERY;
    *steps = 0;
    if (!e || !*e) return;
    if (!strcmp(e, "off")) {
        *secs = -1;
        return;
    }
    k = sscanf(e, "%lf %15s", &t, unit);
    if (k == 1 && t >= 0) {
        *secs = t;
        return;
    }
    if (k == 2 && !strcmp(unit, "steps") && t >= 1 && t == (double)(long)t) {
        *steps = (long)t;
        return;
    }
    if (!warned)
        fprintf(stderr, "recip: warning: RECIP_CHECKPOINT_EVERY='%s' ignored: expected "
                "seconds >= 0 (0: after every step), \"N steps\" or off; a checkpoint "
                "every %.0f s\n", e, RESUME_EVERY);
    warned = 1;
}

void resume_step_done(slide_run *sr)
{
    static int warned = 0;
    const run_state *st = &sr->r->st;
    double secs, now = out_clock(0);
    long steps, since = st->steps - (sr->ckpt_step > 0 ? sr->ckpt_step : sr->raise_base);
    char why[CKPT_MSG];
    int due;
    resume_interval(&secs, &steps);
    due = steps > 0 ? since >= steps
                    : secs >= 0 && now - (sr->ckpt_last > 0 ? sr->ckpt_last : sr->clock.t0) >= secs;
    /* a companion (CYCLE CHECK MESH) is run again whole by its run */
    if (due && sr->r->ncycles_full == 0) {
        sr->ckpt_last = now;
        sr->ckpt_step = st->steps;
        if (ckpt_save(&sr->r->st, sr->r->d, sr->dir, CKPT_NAME, why) && !warned) {
            fprintf(stderr, "recip: warning: %s: the periodic checkpoint: %s; the run goes "
                    "on\n", sr->r->d->path, why);
            warned = 1;
        }
    }
    run_test_raise(sr->raise_base, st->steps);
}

void resume_cycles_done(slide_run *sr)
{
    run_ctx *r = sr->r;
    const slide_books *b = &r->st.sl;
    char why[CKPT_MSG], path[4200];
    if (r->ncycles_full > 0) return;    /* a companion's run is not extended */
    /* the cycle after the last closed was counted: NCYCLES, not the
     * settling, stopped the cycles (slide_close_cycle) */
    if (b->cycle > b->cycles_done) {
        const cycle_map *cm = &r->st.cmap;
        if (r->d->ncycles > 0 && visco_narm(r->st.vis) > 0)
            report_warn_ncycles(r->d, b, cm->q0 ? b->state_change / (1 - cm->rho[0]) : NAN);
        if (ckpt_save(&r->st, r->d, sr->dir, CKPT_END, why))
            fprintf(stderr, "recip: warning: %s: the state after the last cycle, for "
                    "--restart with more NCYCLES: %s; the run goes on\n", r->d->path, why);
        return;
    }
    snprintf(path, sizeof path, "%s/%s", sr->dir, CKPT_END);
    remove(path);                        /* settled: more cycles would add none */
}

void resume_reopen(slide_run *sr)
{
    run_ctx *r = sr->r;
    slide_books *b = &r->st.sl;
    if (b->phase != SLIDE_DONE) return;
    b->phase = SLIDE_CYCLES;
    /* what slide_close_cycle does after a cycle that does not end the run */
    if (b->cycles_done > 0) {
        if (r->st.cmap.q0) cycle_change(r);      /* the residual of the last cycle */
        if (r->st.cmap.acc) cycle_next(sr);
    } else
        b->acc_used = r->st.cmap.acc ? 1 : 0;    /* NCYCLES 0 had no cycle map */
    if (!r->quiet)
        fprintf(stderr, "recip: the run goes on after its cycle %d, up to NCYCLES %d\n",
                b->cycles_done, r->ncycles);
}
