/* run.c -- the scene drivers' context and dispatch (see run.h): the
 * machinery of one run (run_ctx, run_ctx.h) made once before the first
 * step and freed after the last, the field files, the signals and the
 * RECIP_TEST_RAISE test aid, and run_scene, which hands the scene to its
 * driver: static.c (LOAD), approach.c (APPROACH) or slide.c (SLIDING).
 * Below the drivers: equilibrium (equil.c) and the time step (step.c).
 * The tables and the lines on stderr are written by report.h.
 */
#include "run.h"
#include "run_ctx.h"
#include "accel.h"
#include "ckpt.h"
#include "model.h"
#include "model_deck.h"
#include "newton.h"
#include "out.h"
#include "path.h"
#include "report.h"
#include "sol.h"
#include "surf.h"
#include "visco.h"
#include "vtk.h"

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Set by SIGTERM / SIGINT: the drivers checkpoint and stop at the end of
 * the step under way. */
static volatile sig_atomic_t run_stop_flag = 0;

/* The solvers' stop test (newton_opts.stop): a signal stops a solve under
 * way (NEWTON_INTERRUPTED), but not once sliding has begun, where the step
 * in hand is finished and checkpointed. */
static int run_stopped(void *arg)
{
    const run_ctx *r = arg;
    return run_stop_flag && !r->sliding;
}

int run_stop_requested(void)
{
    return run_stop_flag;
}

static void run_on_signal(int sig)
{
    (void)sig;
    run_stop_flag = 1;
}

/* A test aid (doc/interface.md): RECIP_TEST_RAISE="SIG N" raises SIG
 * (TERM, INT, KILL or STOP) at the end of the sliding's time step N, once, so
 * that a check stops a run at a chosen step whatever the machine's speed.
 * A run resumed at or past step N does not raise it again. */
static int test_raise_sig = 0;
static long test_raise_step = 0;

static void run_test_raise_parse(void)
{
    const char *e = getenv("RECIP_TEST_RAISE");
    char name[8];
    long n;
    if (!e || !*e) return;
    if (sscanf(e, "%7s %ld", name, &n) == 2 && n > 0) {
        test_raise_step = n;
        if (!strcmp(name, "TERM")) test_raise_sig = SIGTERM;
        else if (!strcmp(name, "INT")) test_raise_sig = SIGINT;
        else if (!strcmp(name, "KILL")) test_raise_sig = SIGKILL;
        else if (!strcmp(name, "STOP")) test_raise_sig = SIGSTOP;
    }
    if (!test_raise_sig)
        fprintf(stderr, "recip: warning: RECIP_TEST_RAISE='%s' ignored: expected TERM, INT, "
                        "KILL or STOP and a step number, as in \"TERM 300\"\n", e);
}

/* The test aid's raise: base is the step count this process's sliding
 * began (or resumed) at, steps the count now. */
void run_test_raise(long base, long steps)
{
    if (test_raise_sig && base < test_raise_step && steps >= test_raise_step) {
        int sig = test_raise_sig;
        test_raise_sig = 0;
        raise(sig);
    }
}

/* A test aid (doc/interface.md): RECIP_TEST_FAIL="N" makes the sliding's
 * time step N fail, once, as a step that no bisection saves, so that a
 * check reaches a failure's handling at a chosen step. */
static long test_fail_step = -1;

int run_test_fail(long step)
{
    if (test_fail_step < 0) {
        const char *e = getenv("RECIP_TEST_FAIL");
        char *end;
        test_fail_step = 0;
        if (e && *e) {
            long n = strtol(e, &end, 10);
            if (*end == '\0' && n > 0) test_fail_step = n;
            else fprintf(stderr, "recip: warning: RECIP_TEST_FAIL='%s' ignored: expected a "
                                 "step number, as in \"300\"\n", e);
        }
    }
    if (test_fail_step > 0 && step == test_fail_step) {
        test_fail_step = 0;
        return 1;
    }
    return 0;
}

void run_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = run_on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGINT, &sa, NULL);
    run_test_raise_parse();
}

/* ---------------------------------------------------------------------- */
/* The run's machinery                                                     */

/* the deck's PRONY arms fit the law's */
typedef char run_arms_fit[DECK_MAXLIST <= VISCO_MAXARM ? 1 : -1];

/* The material law of deck d on the scene m: the PRONY arms, or the one
 * arm of the standard linear solid (time tau). */
static void run_law(const deck_t *d, const model_t *m, visco_law *law)
{
    int k;
    memset(law, 0, sizeof *law);
    law->e0 = m->e0;
    law->einf = m->einf;
    law->narm = d->nprony > 0 ? d->nprony : 1;
    law->quadratic = d->history == DECK_HIST_QUADRATIC;
    law->share[0] = law->tau[0] = 1.0;
    for (k = 0; k < d->nprony; k++) {
        law->share[k] = d->prony_w[k];
        law->tau[k] = d->prony_tau[k];
    }
}

/* Free everything run_ctx_init (and the sliding driver) allocated. */
void run_ctx_free(run_ctx *r)
{
    run_state *st = &r->st;
    int k;
    for (k = 0; k < st->nsnap && st->snap; k++) free(st->snap[k].p);
    free(st->snap);
    free(st->ring_ft);
    free(st->ring_len);
    free(st->pred.u);
    free(st->cmap.q0);
    free(st->cmap.x0);
    accel_free(st->cmap.acc);
    free(r->cyc_resid);
    free(r->cyc_next);
    free(r->cyc_end);
    sol_free(r->cyc_end_sol);
    step_keep_free(&r->undo);
    visco_free(st->vis);
    free(r->history_term);
    free(r->fsurf);
    free(r->scratch);
    newton_free(st->solver);
    surf_free(r->sf);
    sol_free(st->s);
    sol_free(r->step_start);
    sol_free(r->solve_start);
    model_free(r->m);
}

/* The scene of deck d, its path, its solver workspace and its state at
 * rest.  0, or -1 having said why (run_ctx_free frees what was made). */
int run_ctx_init(run_ctx *r, const deck_t *d, int quiet)
{
    run_state *st = &r->st;
    newton_opts opt;
    visco_law law;
    int nh;
    memset(r, 0, sizeof *r);
    r->d = d;
    r->ncycles = d->ncycles;
    r->quiet = quiet;
    report_clock_start(&r->load_clock, 0);
    r->path = path_from_deck(d);
    path_opts_from_deck(d, &opt);
    opt.stop = run_stopped;
    opt.stop_arg = r;
    r->m = model_alloc(d, quiet ? NULL : stderr, stderr);
    if (!r->m) return -1;
    r->e = r->m->e0;
    nh = r->path->nunknowns(r->m);
    if (r->path->surface) {
        const int ns = r->m->mesh->fine_last - r->m->mesh->fine_first + 1;
        const surf_opts so = { model_g_compressed(d, ns), newton_g_tol(d->epsrel) };
        r->sf = surf_alloc(r->m, &so);
    }
    st->s = sol_alloc(r->m, !r->path->surface);
    st->ndof = r->m->mesh->ndof;
    r->step_start = sol_alloc(r->m, !r->path->surface);
    r->solve_start = sol_alloc(r->m, !r->path->surface);
    st->solver = newton_alloc(r->m, r->sf, &opt);
    run_law(d, r->m, &law);
    st->vis = visco_alloc(&law, nh, r->path->surface);
    if (st->vis && visco_narm(st->vis) > 0)
        r->history_term = calloc((size_t)nh, sizeof(double));
    r->fsurf = calloc((size_t)(st->s ? st->s->ns : 1), sizeof(double));
    r->scratch = calloc((size_t)st->ndof, sizeof(double));
    st->pred.u = calloc((size_t)(nh > 0 ? nh : 1), sizeof(double));
    if ((r->path->surface && !r->sf) || !st->s || !r->step_start || !r->solve_start ||
        !st->solver || !st->vis || (visco_narm(st->vis) > 0 && !r->history_term) ||
        !r->fsurf || !r->scratch || !st->pred.u) {
        fprintf(stderr, "%s: out of memory\n", d->path);
        return -1;
    }
    return 0;
}

/* "DECK: cannot write the tables into DIR: why"; RUN_NUMFAIL. */
int run_cannot_write(const run_ctx *r, const char *dir)
{
    fprintf(stderr, "%s: cannot write the tables into %s: %s\n", r->d->path, dir,
            out_error());
    return RUN_NUMFAIL;
}

/* DIR/field-NNNNNN.vtk for step number step when OUTPUT VTK asks for it.
 * The FULL path has the fields; the surface path rebuilds them with one
 * banded solve per vector: v = E0 u + sum w_k = K1^-1 P f (the stress),
 * u = K1^-1 P zeta, w_k = K1^-1 P z_k (visco.h).  0, or -1 having said
 * why. */
int run_vtk(run_ctx *r, const char *dir, long step, double t)
{
    const model_t *m = r->m;
    const mesh_t *me = m->mesh;
    const visco_t *v = r->st.vis;
    const sol_t *s = r->st.s;
    size_t nd = (size_t)me->ndof;
    int k, narm = visco_narm(v), rc, i, nv = narm + 2;
    double *buf, de[VISCO_MAXARM], tau[VISCO_MAXARM];
    vtk_fields fld;
    char name[64], why[MODEL_MSG];
    for (k = 0; k < r->d->nvtk; k++)
        if ((long)r->d->vtk[k] == step) break;
    if (k == r->d->nvtk) return 0;
    if (model_factor(r->m, why)) {
        fprintf(stderr, "%s: %s\n", r->d->path, why);
        return -1;
    }
    if (!(buf = calloc((size_t)nv * nd, sizeof(double)))) {
        fprintf(stderr, "%s: out of memory writing the fields of step %ld\n", r->d->path, step);
        return -1;
    }
    step_forces(r);
    /* buf: [0] u, [1] v, [2..] w_k */
    if (!r->path->surface) {
        memcpy(buf, s->u, nd * sizeof(double));
        for (i = 0; i < (int)nd; i++) buf[nd + (size_t)i] = m->e0 * s->u[i];
        for (k = 0; k < narm; k++) {
            const double *wk = visco_w(v, k);
            memcpy(buf + (size_t)(k + 2) * nd, wk, nd * sizeof(double));
            for (i = 0; i < (int)nd; i++) buf[nd + (size_t)i] += wk[i];
        }
    } else {
        for (i = 0; i < s->ns; i++) {
            size_t dof = (size_t)mesh_sdof(me, me->fine_first + i, 1);
            buf[dof] = narm ? visco_zeta(v)[i] : r->fsurf[i] / m->e0;
            buf[nd + dof] = r->fsurf[i];
            for (k = 0; k < narm; k++)
                buf[(size_t)(k + 2) * nd + dof] = visco_z(v, k)[i];
        }
        band_solve(m->k1f, buf, nv);
    }
    for (k = 0; k < narm; k++) visco_arm(v, k, &de[k], &tau[k]);
    fld.u = buf;
    fld.v = buf + nd;
    fld.arms = narm ? buf + 2 * nd : NULL;
    fld.narm = narm;
    fld.de = de;
    fld.tau = tau;
    fld.t = t;
    fld.c = s->c;
    snprintf(name, sizeof name, "field-%06ld.vtk", step);
    rc = vtk_write(m, dir, name, &fld);
    free(buf);
    /* the collection again after every field file: whole at any stop */
    if (!rc) rc = vtk_collection(dir, r->d->vtk, r->d->nvtk);
    if (rc) fprintf(stderr, "%s: cannot write the fields of step %ld: %s\n", r->d->path,
                    step, out_error());
    return rc;
}

/* ---------------------------------------------------------------------- */
/* Entry points                                                            */

int run_check(const deck_t *d, FILE *err)
{
    return model_check(d, err);
}

int run_restart_check(const deck_t *d, const char *dir, FILE *err)
{
    char msg[CKPT_MSG];
    if (!d->sliding) {
        fprintf(err, "%s: --restart: nothing to restart: %s run writes no checkpoint "
                "(only SLIDING runs do, and the others are short): run it again "
                "without --restart\n", d->path, d->approach ? "an APPROACH" : "a LOAD");
        return RUN_BADDECK;
    }
    if (ckpt_check(d, dir, msg)) {
        fprintf(err, "%s: --restart: %s\n", d->path, msg);
        return RUN_BADDECK;
    }
    return 0;
}

int run_scene(const deck_t *d, const char *dir, int quiet, int restart)
{
    static int gcache_warned = 0;
    run_ctx r;
    int rc;
    char why[MODEL_MSG];
    if (restart && run_restart_check(d, dir, stderr)) return RUN_BADDECK;
    if (run_ctx_init(&r, d, quiet)) {
        run_ctx_free(&r);
        return RUN_NUMFAIL;
    }
    report_warn_deck(d, r.m);
    rc = d->sliding ? slide_scene(&r, dir, restart) : d->approach ? approach_scene(&r, dir)
                                                               : static_scene(&r, dir);
    if (!d->sliding && rc == RUN_OK && run_stop_flag) rc = RUN_INTERRUPTED;
    /* G's columns are good whatever the run's end, but a failed run's mesh
     * is not worth the cache's room (cache.h); a cache that cannot be
     * written is warned of, not the run's failure */
    if (r.sf && rc != RUN_NUMFAIL && surf_save(r.sf, why) && !gcache_warned) {
        fprintf(stderr, "recip: warning: %s: %s; the run goes on, and the next run on this "
                        "mesh computes G again\n", d->path, why);
        gcache_warned = 1;          /* once: a sweep's tasks share one process */
    }
    run_ctx_free(&r);
    return rc;
}
