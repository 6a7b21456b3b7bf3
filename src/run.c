/* run.c -- scene drivers: static contact at a load, normal approach and
 * retraction (see run.h). */
#include "run.h"
#include "model.h"
#include "newton.h"
#include "out.h"
#include "path.h"
#include "sol.h"
#include "surf.h"
#include "visco.h"
#include "vtk.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <signal.h>

typedef struct {
    model_t *m;
    const deck_t *d;
    surf_t *sf;        /* SURFACE path: the compliance cache */
    newton_work *w;
    sol_t *s, *bak;    /* the state and a copy to go back to */
    sol_t *dbak;       /* run_disp_step's own copy (bak is its caller's) */
    const path_ops *path; /* SURFACE or FULL, chosen once (path.h) */
    int quiet;
    double e;          /* modulus of the current solve */
    visco_t *vis;      /* history (narm = 0: elastic) */
    double *h;         /* history term of the current step, or NULL */
    double *fs;        /* [ns] surface nodal forces of the state */
    double *work;      /* [ndof] */
    double ftp, diss;  /* F_t' and dissipation rate of the state */
    double wind, wbulk;/* work of -F_t' and bulk dissipation accumulated */
    long nstep;        /* time steps taken (sub-steps included) */
    double *up;        /* [nh] state before the last step, for the predictor */
    double dp, dcp;    /* its approach and the last step's move */
    int havep;
    int jumped;        /* the last step jumped */
    int slide;         /* sliding has begun: a step is not stopped halfway
                          (a bisected step stopped between its halves would
                          leave the checkpoint between two positions) */
    int cuts;          /* step bisections taken */
} run_ctx;

/* Set by SIGTERM / SIGINT: the drivers checkpoint and stop at the end of
 * the step under way. */
static volatile sig_atomic_t run_stop_flag = 0;

/* The solvers' stop test (newton_opts.stop): a signal stops a solve under
 * way (NEWTON_INTERRUPTED), but not once sliding has begun, where the step
 * in hand is finished and checkpointed. */
static int run_stopped(void *arg)
{
    const run_ctx *r = arg;
    return run_stop_flag && !r->slide;
}

static void run_history_start(run_ctx *r);
static int run_step(run_ctx *r, double c1, double d1, double dt, int force_ctl,
                    double target, int depth, char *msg);

static void run_ctx_free(run_ctx *r)
{
    visco_free(r->vis);
    free(r->up);
    free(r->h);
    free(r->fs);
    free(r->work);
    newton_free(r->w);
    surf_free(r->sf);
    sol_free(r->s);
    sol_free(r->bak);
    sol_free(r->dbak);
    model_free(r->m);
}

static int run_ctx_init(run_ctx *r, const deck_t *d, int quiet)
{
    newton_opts opt;
    memset(r, 0, sizeof *r);
    r->d = d;
    r->quiet = quiet;
    r->path = path_from_deck(d);
    path_opts_from_deck(d, &opt);
    opt.stop = run_stopped;
    opt.stop_arg = r;
    r->m = model_alloc(d, quiet ? NULL : stderr, stderr);
    if (!r->m) return -1;
    r->e = r->m->e0;
    if (r->path->surface) r->sf = surf_alloc(r->m);
    r->s = sol_alloc(r->m, !r->path->surface);
    r->bak = sol_alloc(r->m, !r->path->surface);
    r->dbak = sol_alloc(r->m, !r->path->surface);
    r->w = newton_alloc(r->m, r->sf, &opt);
    {
        int nh = r->path->nunknowns(r->m);
        r->vis = visco_alloc(d, r->m->e0, r->m->einf, nh, r->path->surface);
        if (r->vis && r->vis->narm > 0) r->h = calloc((size_t)nh, sizeof(double));
        r->fs = calloc((size_t)(r->s ? r->s->ns : 1), sizeof(double));
        r->work = calloc((size_t)r->m->mesh->ndof, sizeof(double));
        r->up = calloc((size_t)(nh > 0 ? nh : 1), sizeof(double));
    }
    if ((r->path->surface && !r->sf) || !r->s || !r->bak || !r->dbak || !r->w || !r->vis ||
        (r->vis->narm > 0 && !r->h) || !r->fs || !r->work || !r->up) {
        fprintf(stderr, "%s: out of memory\n", d->path);
        return -1;
    }
    return 0;
}

/* One equilibrium solve on the chosen path. */
static int run_solve(run_ctx *r, int force_ctl, double target, double prox,
                     char *msg)
{
    if (!r->m->adhesion)
        return r->path->unilateral(r->w, r->e, r->h, force_ctl, target, r->s, msg);
    return r->path->lj(r->w, r->e, r->h, force_ctl, target, prox, r->s, msg);
}

static double run_maxdiff(const double *a, const double *b, int n)
{
    double d = 0;
    int i;
    for (i = 0; i < n; i++) d = fmax(d, fabs(a[i] - b[i]));
    return d;
}

/* Displacement-controlled step to approach delta.  A plain Newton from
 * the last state first; if it fails the stable branch has ended (a jump),
 * and proximal steps (a descent of the energy) carry the surface to the
 * next stable state.  *jumped is set then.  r->bak is left as it was
 * (run_step's copy of the step's start, from which a failed step is cut).
 * Cutting the step here instead, down to an eighth, before the proximal
 * steps, flagged 1 step in place of 27 on a smooth mu_T = 6.08 retraction
 * (DSTEP 0.5) for the same states, but at 2.8 times the Newton iterations. */
static int run_disp_step(run_ctx *r, double delta, int *jumped, char *msg)
{
    const int nd = r->m->mesh->ndof;
    double c = 10.0 * r->e, step;
    int k, rc;
    char why[NEWTON_MSG];
    *jumped = 0;
    sol_copy(r->dbak, r->s, nd);
    r->s->delta = delta;
    rc = run_solve(r, 0, 0.0, 0.0, msg);
    if (!rc || rc == NEWTON_INTERRUPTED || !r->m->adhesion) return rc;
    snprintf(why, sizeof why, "%s", msg);     /* why the plain Newton failed */
    sol_copy(r->s, r->dbak, nd);
    r->s->delta = delta;
    *jumped = 1;
    for (k = 0; k < 400; k++) {
        sol_copy(r->dbak, r->s, nd);
        rc = run_solve(r, 0, 0.0, c, msg);
        /* a jump can take hundreds of proximal steps: SIGTERM stops it */
        if (rc == NEWTON_INTERRUPTED) return rc;
        if (rc) {
            sol_copy(r->s, r->dbak, nd);
            c *= 8;
            if (c > 1e12 * r->e) {
                snprintf(msg, NEWTON_MSG, "no stable state found after a jump at "
                         "delta/eps = %g (the plain Newton: %.300s)", delta, why);
                return rc;
            }
            continue;
        }
        step = run_maxdiff(r->s->uy, r->dbak->uy, r->s->ns);
        if (step < 1e-3) {
            sol_copy(r->dbak, r->s, nd);
            rc = run_solve(r, 0, 0.0, 0.0, msg);
            if (!rc || rc == NEWTON_INTERRUPTED) return rc;
            sol_copy(r->s, r->dbak, nd);
        }
        c = fmax(0.5 * c, 1e-3 * r->e);
    }
    snprintf(msg, NEWTON_MSG, "no stable state found after a jump at "
             "delta/eps = %g (the plain Newton: %.300s)", delta, why);
    return NEWTON_MAXIT;
}

/* Force-controlled continuation from the current state to target,
 * bisecting the load increment on failure (at most NCUT times in a row).
 * An increment that moves the contact's edges by more than RUN_RAMP_DL
 * elements in all is taken again at half the size: in one large increment
 * Newton can land on a state with the edges pinned short of where the
 * quasi-static path puts them (mu_T = 6.08, F_hat = 0.012, h = eps/16: L
 * 100.27 eps instead of 103.57 from the same deck by 100 equal
 * increments, by the approach branch, and by h = eps/8 to 4.5e-4). */
#define RUN_RAMP_DL 8
static int run_force_ramp(run_ctx *r, double target, char *msg)
{
    const int nd = r->m->mesh->ndof;
    const double h = r->m->mesh->h;
    double f = r->s->fn, df = (target - f) / 4, fgood = f;
    int cuts = 0, rc = 0;
    while (fabs(target - fgood) > 0) {
        double fnew;
        fnew = fabs(target - fgood) <= fabs(df) ? target : fgood + df;
        sol_copy(r->bak, r->s, nd);
        rc = run_solve(r, 1, fnew, 0.0, msg);
        if (rc == NEWTON_INTERRUPTED) {
            sol_copy(r->s, r->bak, nd);
            return rc;
        }
        if (!rc && r->m->adhesion && fabs(df) > 1e-9 * fabs(target - f) &&
            fabs(sol_contact_length(r->s, 1) - sol_contact_length(r->bak, 1)) > RUN_RAMP_DL * h) {
            sol_copy(r->s, r->bak, nd);      /* too far at once: half of it */
            df *= 0.5;
            continue;
        }
        if (!rc) {
            fgood = fnew;
            cuts = 0;
            df *= 1.5;
            continue;
        }
        sol_copy(r->s, r->bak, nd);
        if (++cuts > r->d->ncut) break;
        df *= 0.5;
    }
    if (rc) {
        char why[NEWTON_MSG];
        snprintf(why, sizeof why, "%s", msg);
        snprintf(msg, NEWTON_MSG, "no equilibrium at F_n/(E0* R) = %.6g after "
                 "%d step cuts (%s); the last equilibrium found "
                 "is F_n/(E0* R) = %.6g at delta/eps = %.6g [%.200s]",
                 target / r->m->r, r->d->ncut,
                 target < fgood ? "beyond pull-off?" : "elements too coarse for MU_T?",
                 fgood / r->m->r, r->s->delta, why);
    }
    return rc;
}

/* Surface nodal forces f = -l p of the state. */
static void run_forces(run_ctx *r);

/* DIR/field-NNNNNN.vtk for step number step when OUTPUT VTK asks for it.
 * The FULL path has the fields; the surface path rebuilds them with one
 * banded solve per vector: v = E0 u + sum w_k = K1^-1 P f (the stress),
 * u = K1^-1 P zeta, w_k = K1^-1 P z_k (visco.h). */
static int run_vtk(run_ctx *r, const char *dir, long step, double t)
{
    const model_t *m = r->m;
    const mesh_t *me = m->mesh;
    const visco_t *v = r->vis;
    size_t nd = (size_t)me->ndof;
    int k, narm = v->narm, rc, i, nv = narm + 2;
    double *buf;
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
    run_forces(r);
    /* buf: [0] u, [1] v, [2..] w_k */
    if (!r->path->surface) {
        memcpy(buf, r->s->u, nd * sizeof(double));
        for (i = 0; i < (int)nd; i++) buf[nd + (size_t)i] = m->e0 * r->s->u[i];
        for (k = 0; k < narm; k++) {
            memcpy(buf + (size_t)(k + 2) * nd, v->w + (size_t)k * nd, nd * sizeof(double));
            for (i = 0; i < (int)nd; i++) buf[nd + (size_t)i] += v->w[(size_t)k * nd + (size_t)i];
        }
    } else {
        for (i = 0; i < r->s->ns; i++) {
            size_t dof = (size_t)mesh_sdof(me, me->if0 + i, 1);
            buf[dof] = narm ? v->zeta[i] : r->fs[i] / m->e0;
            buf[nd + dof] = r->fs[i];
            for (k = 0; k < narm; k++) buf[(size_t)(k + 2) * nd + dof] = v->z[(size_t)k * (size_t)v->n + (size_t)i];
        }
        band_solve(m->k1f, buf, nv);
    }
    snprintf(name, sizeof name, "field-%06ld.vtk", step);
    rc = vtk_write(m, dir, name, buf, buf + nd, narm ? buf + 2 * nd : NULL, narm,
                   v->de, v->tau, t, r->s->c);
    free(buf);
    /* the collection again after every field file: whole at any stop */
    if (!rc) rc = vtk_collection(dir, r->d->vtk, r->d->nvtk);
    if (rc) fprintf(stderr, "%s: cannot write the fields of step %ld: %s\n", r->d->path,
                    step, out_error());
    return rc;
}

/* Write the surface profile of s into DIR/profile.dat. */
static int run_profile(const model_t *m, const sol_t *s, const char *dir)
{
    static const char *const lab[] = {
        "x/R position from the indenter's axis over R, -",
        "x/eps position from the indenter's axis, eps",
        "p/E0* pressure (compressive +), E0*",
        "p/sigma_max pressure over the LJ tensile peak (0 without adhesion), -",
        "g/eps gap, eps", "uy/eps vertical surface displacement (up +), eps"};
    out_t o;
    int i;
    if (out_open(&o, dir, "profile.dat")) return -1;
    out_header(&o, "surface profile at the end of the run", 6, lab);
    for (i = 0; i < s->ns; i++)
        fprintf(o.f, "%16.9e %16.9e %16.9e %16.9e %16.9e %16.9e\n",
                (s->xs[i] - s->c) / m->r, s->xs[i] - s->c, s->p[i],
                m->adhesion ? s->p[i] / m->sigma_max : 0.0, s->g[i], s->uy[i]);
    return out_close(&o);
}

static void run_summary_head(out_t *o, const char *what)
{
    fprintf(o->f, "# recip %s summary.dat: key value (units of doc/theory.md)\n",
            RECIP_VERSION);
    fprintf(o->f, "# %s\n", what);
}

static void run_summary_state(out_t *o, const run_ctx *r)
{
    const sol_t *s = r->s;
    fprintf(o->f, "Fn_hat         %.12g\n", s->fn / r->m->r);
    fprintf(o->f, "delta_eps      %.12g\n", s->delta);
    fprintf(o->f, "L_eps          %.12g\n", sol_contact_length(s, r->m->adhesion));
    fprintf(o->f, "pmax_E0s       %.12g\n", sol_pmax(s));
}

static void run_summary_mesh(out_t *o, const run_ctx *r)
{
    long nlu, ngm, ngmit;
    newton_stats(r->w, &nlu, &ngm, &ngmit);
    fprintf(o->f, "dense_lu       %ld\n", nlu);
    fprintf(o->f, "gmres_solves   %ld\n", ngm);
    fprintf(o->f, "gmres_iters    %ld\n", ngmit);
    fprintf(o->f, "h_eps          %.12g\n", r->m->mesh->h);
    fprintf(o->f, "unknowns       %d\n", r->m->mesh->ndof);
    fprintf(o->f, "G_columns      %ld\n", r->sf ? r->sf->ncol : 0L);
    fprintf(o->f, "G_cached       %ld\n", r->sf ? r->sf->nload : 0L);
}

/* The result line of an APPROACH run on stderr: the pull-off force and
 * where the jumps were (NaN: none). */
static void run_approach_result(double pull, double jin, double jout, const char *dir)
{
    char in[64], out[64];
    if (isnan(jin)) snprintf(in, sizeof in, "no jump-in");
    else snprintf(in, sizeof in, "jump-in at delta/eps = %.6g", jin);
    if (isnan(jout)) snprintf(out, sizeof out, "no jump-out");
    else snprintf(out, sizeof out, "jump-out at delta/eps = %.6g", jout);
    fprintf(stderr, "recip: result: pull-off F_hat = %.6g; %s, %s (%s/summary.dat)\n",
            pull, in, out, dir);
}

/* Bring the indenter into contact by displacement control, from DMIN-like
 * separation until there is contact, F >= flow and F rises with delta
 * (two steps without a jump): the branch that force control can follow. */
static int run_engage(run_ctx *r, double flow, char *msg)
{
    const deck_t *d = r->d;
    double dstep = d->dstep > 0 ? d->dstep : model_dstep_auto(r->m->mesh->h);
    double delta = r->m->adhesion ? -1.0 : 0.0, fprev = 0;
    int jumped, rc, k, prev = 0;
    r->s->delta = delta;
    for (k = 0; k < 100000; k++) {
        rc = run_disp_step(r, delta, &jumped, msg);
        if (rc) return rc;
        if (sol_contact_length(r->s, r->m->adhesion) > 0 && r->s->fn >= flow &&
            !jumped && prev && r->s->fn > fprev)
            return 0;
        fprev = r->s->fn;
        prev = !jumped;
        delta += dstep;
    }
    snprintf(msg, NEWTON_MSG, "no contact reached");
    return NEWTON_MAXIT;
}

/* Static normal contact at the LOAD's force on the relaxed substrate. */
static int run_static(run_ctx *r, const char *dir)
{
    const deck_t *d = r->d;
    model_t *m = r->m;
    sol_t *s = r->s;
    char msg[NEWTON_MSG] = "";
    double target = d->fn_hat * m->r;
    int i, rc;
    out_t o;
    o.f = NULL;
    s->c = 0.0;
    if (!m->adhesion) {
        /* the Hertz half-width is a good first active set */
        for (i = 0; i < s->ns; i++) s->p[i] = fabs(s->xs[i]) < m->a_est ? 1.0 : 0.0;
        rc = run_solve(r, 1, target, 0.0, msg);
    } else {
        rc = run_engage(r, -1e300, msg);
        if (!rc) rc = run_force_ramp(r, target, msg);
    }
    if (rc == NEWTON_INTERRUPTED) {
        fprintf(stderr, "%s: interrupted; a LOAD run is short: run it again\n", d->path);
        return RUN_INTERRUPTED;
    }
    if (rc) {
        fprintf(stderr, "%s: LOAD: %s\n", d->path, msg);
        return RUN_NUMFAIL;
    }
    if (run_profile(m, s, dir) || out_open(&o, dir, "summary.dat")) goto fail;
    if (run_vtk(r, dir, 0, 0.0)) goto fail_quiet;
    run_summary_head(&o, "static normal contact on the relaxed substrate (E0)");
    run_summary_state(&o, r);
    fprintf(o.f, "newton_iters   %d\n", s->iters);
    run_summary_mesh(&o, r);
    if (out_close(&o)) goto fail;
    if (!r->quiet)
        fprintf(stderr, "recip: result: at F_hat = %.6g: L/eps = %.6g, delta/eps = %.6g, "
                "pmax/E0* = %.6g (%s/summary.dat)\n", s->fn / m->r,
                sol_contact_length(s, m->adhesion), s->delta, sol_pmax(s), dir);
    return RUN_OK;
fail:
    fprintf(stderr, "%s: cannot write the tables into %s: %s\n", d->path, dir, out_error());
fail_quiet:
    if (o.f) out_abort(&o);            /* no table half written */
    return RUN_NUMFAIL;
}

/* Displacement-controlled approach DMIN -> DMAX -> DMIN on the relaxed
 * substrate: the force-approach table, the jumps, the pull-off force. */
static int run_approach(run_ctx *r, const char *dir)
{
    static const char *const lab[] = {
        "step step number, -", "phase +1 approach / -1 retraction, -",
        "delta/eps approach of the indenter, eps",
        "Fn_hat normal force F_n/(E0* R) (compressive +), -",
        "L/eps contact length, eps", "pmax/E0* largest pressure, E0*",
        "jump 1 where the step jumped (no nearby equilibrium), -",
        "iters Newton iterations of the step, -"};
    const deck_t *d = r->d;
    model_t *m = r->m;
    sol_t *s = r->s;
    double dstep = d->dstep > 0 ? d->dstep : model_dstep_auto(m->mesh->h);
    double pull = 0.0, jin = NAN, jout = NAN, lprev = 0.0;
    int nup = (int)ceil((d->dmax - d->dmin) / dstep - 1e-9), k, rc, jumped;
    char msg[NEWTON_MSG] = "";
    out_t o, so;
    o.f = so.f = NULL;
    if (out_open(&o, dir, "approach.dat")) goto fail;
    out_header(&o, "displacement-controlled approach and retraction", 8, lab);
    s->c = 0.0;
    s->delta = d->dmin;
    for (k = 0; k <= 2 * nup; k++) {
        int phase = k <= nup ? 1 : -1;
        double t = k <= nup ? (double)k / nup : (double)(2 * nup - k) / nup;
        double delta = d->dmin + t * (d->dmax - d->dmin);
        double f0 = s->fn;
        if (run_stop_flag) {
            out_abort(&o);
            fprintf(stderr, "%s: interrupted at step %d; an APPROACH run is short: "
                            "run it again\n", d->path, k);
            return RUN_INTERRUPTED;
        }
        if (r->vis->narm > 0 && k > 0) {
            /* viscoelastic: a time step dt = DSTEP / V with the history */
            r->jumped = 0;
            rc = run_step(r, s->c, delta, fabs(delta - s->delta) / d->v_app, 0, 0.0, 0, msg);
            jumped = r->jumped;
        } else {
            rc = run_disp_step(r, delta, &jumped, msg);
            if (!rc && k == 0) run_history_start(r);
        }
        if (rc == NEWTON_INTERRUPTED) {
            out_abort(&o);
            fprintf(stderr, "%s: interrupted at step %d; an APPROACH run is short: "
                            "run it again\n", d->path, k);
            return RUN_INTERRUPTED;
        }
        if (rc) {
            out_abort(&o);
            fprintf(stderr, "%s: APPROACH: step %d, delta/eps = %g: %s\n",
                    d->path, k, delta, msg);
            return RUN_NUMFAIL;
        }
        /* a jump is also a snap of the contact: appearing or vanishing
         * more than five elements long in one small step (Newton may follow
         * a jump-out by itself, so its failure alone does not flag all; a
         * contact that forms continuously, as in the rigid limit, grows
         * from nothing) */
        {
            double lnow = sol_contact_length(s, m->adhesion);
            if (k > 0 && (lprev > 0) != (lnow > 0) && fabs(lnow - lprev) > 5 * m->mesh->h)
                jumped = 1;
            lprev = lnow;
        }
        if (jumped && !r->quiet)
            fprintf(stderr, "recip: jump-%s at delta/eps = %.4g: F_n/(E0* R) "
                            "%.5g -> %.5g\n", phase > 0 ? "in" : "out", delta,
                    f0 / m->r, s->fn / m->r);
        if (jumped && phase > 0 && isnan(jin)) jin = delta;
        if (jumped && phase < 0) jout = delta;
        if (phase < 0 && s->fn < pull) pull = s->fn;
        if (run_vtk(r, dir, k, k > 0 ? (double)k * dstep / d->v_app : 0.0)) goto fail_quiet;
        fprintf(o.f, "%6d %3d %16.9e %16.9e %16.9e %16.9e %2d %3d\n", k, phase,
                delta, s->fn / m->r, sol_contact_length(s, m->adhesion),
                sol_pmax(s), jumped, s->iters);
    }
    if (out_close(&o) || run_profile(m, s, dir) || out_open(&so, dir, "summary.dat"))
        goto fail;
    if (r->vis->narm > 0) {
        /* time steps at V_HAT from rest: the modulus is rate dependent */
        char what[200];
        snprintf(what, sizeof what, "displacement-controlled approach and retraction at "
                 "V_hat = %.6g on the viscoelastic substrate, from rest (rate dependent: "
                 "between E0, relaxed, and Einf = E0/%.6g, glassy)", d->v_app, d->e0_einf);
        run_summary_head(&so, what);
    } else
        run_summary_head(&so, "displacement-controlled approach and retraction (E0)");
    run_summary_state(&so, r);
    fprintf(so.f, "pulloff_Fn_hat %.12g\n", pull / m->r);
    fprintf(so.f, "jump_in_delta  %.12g\n", jin);
    fprintf(so.f, "jump_out_delta %.12g\n", jout);
    run_summary_mesh(&so, r);
    if (out_close(&so)) goto fail;
    if (!r->quiet)
        run_approach_result(pull / m->r, jin, jout, dir);
    return RUN_OK;
fail:
    fprintf(stderr, "%s: cannot write the tables into %s: %s\n", d->path, dir, out_error());
fail_quiet:
    if (o.f) out_abort(&o);            /* no table half written */
    if (so.f) out_abort(&so);
    return RUN_NUMFAIL;
}

/* ---------------------------------------------------------------------- */
/* Time stepping with history                                              */

/* F_t' = -sum l_i p_i (x_i - c)/R: the horizontal force on the indenter
 * along +x, -dU/dc of the discrete interface energy. */
static double run_ftp(const model_t *m, const sol_t *s)
{
    double f = 0;
    int i;
    for (i = 0; i < s->ns; i++) f -= s->trib[i] * s->p[i] * (s->xs[i] - s->c) / m->r;
    return f;
}

/* F_t = -sum l_i p_i duy/dx (the paper's Eq. 3), central differences. */
static double run_ft(const sol_t *s)
{
    double f = 0;
    int i;
    for (i = 1; i + 1 < s->ns; i++)
        f -= s->trib[i] * s->p[i] * (s->uy[i + 1] - s->uy[i - 1]) /
             (s->xs[i + 1] - s->xs[i - 1]);
    return f;
}

/* Surface nodal forces f = -l p of the state, for the history. */
static void run_forces(run_ctx *r)
{
    int i;
    for (i = 0; i < r->s->ns; i++) r->fs[i] = -r->s->trib[i] * r->s->p[i];
}

/* The state just solved is the start of the history (relaxed substrate). */
static void run_history_start(run_ctx *r)
{
    run_forces(r);
    visco_start(r->vis, r->path->unknowns(r->s), r->fs);
    r->ftp = run_ftp(r->m, r->s);
    r->diss = 0;
}

/* *v = u at x by linear interpolation between the uniformly spaced
 * surface nodes xs[0..n-1]; 0 if x is outside them. */
static int run_interp(const double *xs, const double *u, int n, double x, double *v)
{
    double t = (x - xs[0]) / (xs[1] - xs[0]), f;
    int j;
    if (n < 2 || !(t >= 0) || t > n - 1) return 0;
    j = (int)t;
    if (j > n - 2) j = n - 2;
    f = t - j;
    *v = (1 - f) * u[j] + f * u[j + 1];
    return 1;
}

/* One time step of length dt moving the axis to c1 (and, under
 * displacement control, the approach to d1).  A failed solve is answered
 * by bisecting the move, at most NCUT levels deep.  The work of -F_t' and
 * the bulk dissipation are accumulated by the trapezoidal rule. */
static int run_step(run_ctx *r, double c1, double d1, double dt, int force_ctl,
                    double target, int depth, char *msg)
{
    const int nd = r->m->mesh->ndof;
    sol_t *s = r->s;
    double c0 = s->c, d0 = s->delta, ftp, diss;
    int rc, jumped = 0;
    if (r->vis->narm > 0) {
        r->e = visco_coef(r->vis, dt);
        visco_history(r->vis, r->h);
    }
    sol_copy(r->bak, s, nd);
    s->c = c1;
    /* a move like the last one: start Newton from the linear extrapolation
     * of the last two states in the indenter's frame, u(x) = 2 u_n(x - dc)
     * - u_n-1(x - 2 dc) (exact for steady sliding but for the interpolation
     * between nodes; at a fixed node it would miss by dc^2 u'') */
    if (r->havep && fabs(c1 - c0 - r->dcp) <= 1e-12 * fabs(r->dcp)) {
        int i;
        for (i = 0; i < s->ns; i++) {
            double a, b;
            if (run_interp(s->xs, r->bak->uy, s->ns, s->xs[i] - r->dcp, &a) &&
                run_interp(s->xs, r->up, s->ns, s->xs[i] - 2 * r->dcp, &b))
                s->uy[i] = 2 * a - b;
            else
                s->uy[i] = 2 * s->uy[i] - r->up[i];
        }
        if (force_ctl) s->delta = 2 * s->delta - r->dp;
    }
    if (force_ctl) rc = run_solve(r, 1, target, 0.0, msg);
    else rc = run_disp_step(r, d1, &jumped, msg);
    r->jumped |= jumped;
    if (rc && rc != NEWTON_INTERRUPTED && r->havep) {  /* the predictor may have overshot */
        sol_copy(s, r->bak, nd);
        s->c = c1;
        rc = force_ctl ? run_solve(r, 1, target, 0.0, msg) : run_disp_step(r, d1, &jumped, msg);
    }
    r->havep = 0;
    if (rc) {
        sol_copy(s, r->bak, nd);
        if (depth >= r->d->ncut || rc == NEWTON_INTERRUPTED) return rc;
        r->cuts++;
        rc = run_step(r, 0.5 * (c0 + c1), 0.5 * (d0 + d1), 0.5 * dt, force_ctl,
                      target, depth + 1, msg);
        if (!rc) rc = run_step(r, c1, d1, 0.5 * dt, force_ctl, target, depth + 1, msg);
        return rc;
    }
    if (r->path->surface) {         /* the predictor's unknowns are uy */
        memcpy(r->up, r->bak->uy, (size_t)s->ns * sizeof(double));
        r->dp = r->bak->delta;
        r->dcp = c1 - c0;
        r->havep = 1;
    }
    run_forces(r);
    visco_commit(r->vis, r->path->unknowns(s), r->fs);
    ftp = run_ftp(r->m, s);
    diss = r->vis->narm > 0 ? visco_dissipation(r->vis, r->vis->surface ? NULL : r->m->k1, r->work) : 0;
    r->wind -= 0.5 * (r->ftp + ftp) * (c1 - c0);
    r->wbulk += 0.5 * (r->diss + diss) * dt;
    r->ftp = ftp;
    r->diss = diss;
    r->nstep++;
    r->e = r->m->e0;
    return 0;
}

/* Progress on stderr at most once a second. */
typedef struct {
    double t0, tlast;
    long steps0;
} run_clock;

static double run_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void run_progress(const run_ctx *r, run_clock *ck, const char *phase,
                         double done, double total, int force)
{
    double t = run_now(), rate, left;
    if (r->quiet || (!force && t - ck->tlast < 1.0)) return;
    rate = (double)(r->nstep - ck->steps0) / fmax(t - ck->t0, 1e-9);
    left = done > 0 ? (t - ck->t0) * (total - done) / done : 0;
    fprintf(stderr, "recip: %s: travel %.4g of %.4g eps, %.1f steps/s, "
                    "about %.0f s left, %d Newton iterations\n",
            phase, done, total, rate, left, r->s->iters);
    ck->tlast = t;
}

/* ---------------------------------------------------------------------- */
/* Reciprocating sliding                                                   */

typedef struct {     /* one row of the history table */
    double t, c, dir, delta, fn, ft, ftp, len, len0, diss;
    int iters;
} run_row;

static void run_row_write(FILE *f, const model_t *m, const run_row *w)
{
    fprintf(f, "%16.9e %16.9e %3.0f %16.9e %16.9e %16.9e %16.9e %16.9e "
               "%16.9e %16.9e %16.9e %3d %16.9e\n",
            w->t, w->c / m->r, w->dir, w->delta, w->fn / m->r, w->ft / m->r,
            w->ftp / m->r, w->fn != 0 ? w->ft / w->fn : 0.0, w->len,
            w->len0 > 0 ? w->len / w->len0 : 0.0, w->ftp != 0 && w->fn != 0 ? w->ftp / w->fn : 0.0,
            w->iters, w->diss / (m->r));
}

static const char *const run_hist_lab[] = {
    "t_hat time t/tau from the start of sliding, -",
    "r_hat indenter position c/R, -",
    "dir direction of motion, +1 or -1",
    "delta/eps approach, eps",
    "Fn_hat normal force F_n/(E0* R), -",
    "Ft_hat tangential force by the paper's Eq. 3, F_t/(E0* R), -",
    "Ftp_hat tangential force -dU/dc, F_t'/(E0* R), -",
    "Ft/Fn friction ratio by Eq. 3, -",
    "L/eps contact length, eps",
    "L/L0 contact length over its value before the last reversal, -",
    "Ftp/Fn friction ratio by F_t', -",
    "iters Newton iterations, -",
    "D_hat bulk dissipation rate / (E0* R eps / tau), -"};

/* Snapshot of the pressure, kept in memory until its cycle ends. */
typedef struct {
    int taken;
    double t, c, x;    /* time and travel since the reversal, axis */
    double *p;
} run_snap;

static int run_snap_write(const model_t *m, const sol_t *s, const run_snap *sn,
                          int n, const char *dir)
{
    static const char *const lab[] = {
        "x/R position over R (absolute), -",
        "xc/R position from the indenter's axis over R, -",
        "p_hat pressure p/sigma_max (p/E0* without adhesion), -"};
    out_t o;
    int k, i;
    if (out_open(&o, dir, "snapshots.dat")) return -1;
    out_header(&o, "pressure after the last reversal of the last cycle "
                   "(one block per time, gnuplot index k)", 3, lab);
    for (k = 0; k < n; k++) {
        if (!sn[k].taken) continue;
        fprintf(o.f, "# block %d: t_hat after reversal %.9e, travel/eps %.9e, c/R %.9e\n",
                k, sn[k].t, sn[k].x, sn[k].c / m->r);
        for (i = 0; i < s->ns; i++)
            fprintf(o.f, "%16.9e %16.9e %16.9e\n", s->xs[i] / m->r,
                    (s->xs[i] - sn[k].c) / m->r,
                    sn[k].p[i] / (m->adhesion ? m->sigma_max : 1.0));
        fprintf(o.f, "\n\n");
    }
    return out_close(&o);
}

/* The sliding driver's state: with the solution, the history and the
 * tables written so far, all that a restart needs. */
typedef struct {
    int phase;          /* 1 run-in, 2 cycles, 3 finished */
    int cyc, leg, j, steady, cycdone, periodic;
    long step;
    double t, travel, len0, ft_steady, wprev, w, wb, change;
    double wi0, wb0, ctop, dirn, trev, cleg0;
} run_sl;


static void run_on_signal(int sig)
{
    (void)sig;
    run_stop_flag = 1;
}

void run_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = run_on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGTERM, &sa, NULL);
    sigaction(SIGINT, &sa, NULL);
}

/* FNV-1a hash of the expanded deck: a checkpoint belongs to one deck.
 * MAXIT, NCUT and ETA steer the solver, not the equations: a run that
 * stopped on a failed step may go on with more iterations or cuts. */
static unsigned long long run_deck_hash(const deck_t *d)
{
    char *buf = NULL;
    size_t len = 0, i;
    unsigned long long h = 1469598103934665603ULL;
    FILE *f = open_memstream(&buf, &len);
    deck_t e = *d;
    if (!f) return 0;
    e.path[0] = '\0';
    e.maxit = 1;
    e.ncut = 0;
    e.eta = 0.5;
    deck_echo(&e, f);
    fclose(f);
    for (i = 0; i < len; i++) h = (h ^ (unsigned char)buf[i]) * 1099511628211ULL;
    free(buf);
    return h;
}

/* Checkpoint file I/O: a run of blocks, each written or read whole. */
typedef struct {
    FILE *f;
    int bad;
} run_ck;

static void ck_io(run_ck *c, void *p, size_t n, int save)
{
    if (c->bad || n == 0) return;
    if (save) c->bad |= fwrite(p, 1, n, c->f) != n;
    else c->bad |= fread(p, 1, n, c->f) != n;
}

/* The checkpoint's header: a magic, the format number, the code version
 * that wrote it (RECIP_VERSION, NUL-padded to RUN_CK_VLEN), the deck's
 * hash; run_ck_io then the dimensions and the state.  Format 1 (magic
 * "RECIPCK") named no build.  Whatever changes the bytes run_ck_io writes
 * bumps RUN_CK_FORMAT; another build of the same format writes the same
 * layout, but its state may steer the iterates differently, so it is
 * refused too unless RECIP_RESTART_FORCE=1 (doc/theory.md, restart). */
#define RUN_CK_FORMAT 2u
#define RUN_CK_VLEN 64
static const char run_ck_magic[8] = { 'R', 'E', 'C', 'I', 'P', 'C', 'K', 'V' };
static const char run_ck_magic1[8] = "RECIPCK";

/* Write (save = 1) or read and check the header of d's checkpoint.  On
 * load: 0 when it may be resumed (*other set when only the
 * RECIP_RESTART_FORCE let another build's through, then its version in
 * ver), else 1 with what is wrong in why ("the checkpoint PATH " goes
 * before it). */
static int run_ck_head(run_ck *c, const deck_t *d, int save, char *why, size_t n,
                       int *other, char ver[RUN_CK_VLEN])
{
    char magic[8], mine[RUN_CK_VLEN];
    unsigned int fmt = RUN_CK_FORMAT;
    unsigned long long hash = run_deck_hash(d), h = hash;
    const char *force = getenv("RECIP_RESTART_FORCE");
    memset(mine, 0, sizeof mine);
    snprintf(mine, sizeof mine, "%s", RECIP_VERSION);
    memcpy(magic, run_ck_magic, sizeof magic);
    memcpy(ver, mine, RUN_CK_VLEN);
    *other = 0;
    ck_io(c, magic, sizeof magic, save);
    if (save) {
        ck_io(c, &fmt, sizeof fmt, 1);
        ck_io(c, ver, RUN_CK_VLEN, 1);
        ck_io(c, &h, sizeof h, 1);
        return c->bad;
    }
    if (!c->bad && !memcmp(magic, run_ck_magic1, sizeof magic)) {
        snprintf(why, n, "was written by an older build of recip (checkpoint format 1, "
                 "which names no build); this is recip %s (format %u), which cannot "
                 "resume it: the run must start afresh (run it without --restart)",
                 mine, RUN_CK_FORMAT);
        return 1;
    }
    if (!c->bad && memcmp(magic, run_ck_magic, sizeof magic)) {
        snprintf(why, n, "is not a recip checkpoint (damaged?)");
        return 1;
    }
    ck_io(c, &fmt, sizeof fmt, 0);
    ck_io(c, ver, RUN_CK_VLEN, 0);
    ck_io(c, &h, sizeof h, 0);
    if (c->bad) {
        snprintf(why, n, "is damaged (shorter than its header)");
        return 1;
    }
    ver[RUN_CK_VLEN - 1] = '\0';
    if (fmt != RUN_CK_FORMAT) {
        snprintf(why, n, "was written by recip %.63s in checkpoint format %u; this is "
                 "recip %s (format %u), which cannot read it: the run must start "
                 "afresh (run it without --restart)", ver, fmt, mine, RUN_CK_FORMAT);
        return 1;
    }
    if (strcmp(ver, mine)) {
        if (!force || strcmp(force, "1")) {
            snprintf(why, n, "was written by recip %.63s; this is recip %s: the run "
                     "must start afresh (run it without --restart), or, to go on with "
                     "this build, set RECIP_RESTART_FORCE=1 (the same checkpoint format "
                     "%u; the tables may then differ from an uninterrupted run's in the "
                     "last digits)", ver, mine, RUN_CK_FORMAT);
            return 1;
        }
        *other = 1;
    }
    if (h != hash) {
        snprintf(why, n, "does not belong to this deck (another deck's, or damaged)");
        return 1;
    }
    return 0;
}

int run_restart_check(const deck_t *d, const char *dir, FILE *err)
{
    char path[4200], why[600], ver[RUN_CK_VLEN];
    run_ck c;
    int other, bad;
    if (!d->sliding) {
        fprintf(err, "%s: --restart: nothing to restart: %s run writes no checkpoint "
                "(only SLIDING runs do, and the others are short): run it again "
                "without --restart\n", d->path, d->approach ? "an APPROACH" : "a LOAD");
        return RUN_BADDECK;
    }
    snprintf(path, sizeof path, "%s/checkpoint", dir);
    if (!(c.f = fopen(path, "rb"))) {
        fprintf(err, "%s: --restart: no checkpoint %s (%s): nothing to resume; run "
                "without --restart to start afresh\n", d->path, path, strerror(errno));
        return RUN_BADDECK;
    }
    c.bad = 0;
    bad = run_ck_head(&c, d, 0, why, sizeof why, &other, ver);
    fclose(c.f);
    if (bad) {
        fprintf(err, "%s: --restart: the checkpoint %s %s\n", d->path, path, why);
        return RUN_BADDECK;
    }
    return 0;
}

/* The bytes of a table being written (its temporary file), or on load
 * their replay into the new temporary file. */
static void ck_table(run_ck *c, out_t *o, int save)
{
    long n = 0;
    char buf[65536];
    if (save) {
        FILE *in;
        fflush(o->f);
        n = ftell(o->f);
        ck_io(c, &n, sizeof n, 1);
        if (!(in = fopen(o->tmp, "r"))) { c->bad = 1; return; }
        while (n > 0 && !c->bad) {
            size_t k = fread(buf, 1, n > (long)sizeof buf ? sizeof buf : (size_t)n, in);
            if (k == 0) { c->bad = 1; break; }
            ck_io(c, buf, k, 1);
            n -= (long)k;
        }
        fclose(in);
    } else {
        ck_io(c, &n, sizeof n, 0);
        while (n > 0 && !c->bad) {
            size_t k = n > (long)sizeof buf ? sizeof buf : (size_t)n;
            ck_io(c, buf, k, 0);
            if (!c->bad) c->bad |= fwrite(buf, 1, k, o->f) != k;
            n -= (long)k;
        }
    }
}

/* Save (save = 1) or load the whole state of a sliding run. */
static int run_ck_io(run_ctx *r, run_sl *sl, double *ringf, double *ringl,
                     int nring, run_snap *snap, int nsnap, out_t *oh, out_t *oc,
                     FILE *f, int save)
{
    run_ck c = {f, 0};
    sol_t *s = r->s;
    visco_t *v = r->vis;
    size_t ns = (size_t)s->ns, nh = (size_t)v->n, na = (size_t)v->narm;
    long dims[5] = {(long)ns, (long)nh, (long)na, (long)nring, (long)nsnap}, d2[5];
    char why[600], ver[RUN_CK_VLEN];
    int k, other;
    memcpy(d2, dims, sizeof d2);
    if (run_ck_head(&c, r->d, save, why, sizeof why, &other, ver)) return 2;
    if (other)
        fprintf(stderr, "recip: warning: resuming a checkpoint of recip %s with recip %s "
                "(RECIP_RESTART_FORCE=1)\n", ver, RECIP_VERSION);
    ck_io(&c, d2, sizeof d2, save);
    if (!save && memcmp(d2, dims, sizeof d2))
        return 2;                              /* another deck's checkpoint */
    ck_io(&c, sl, sizeof *sl, save);
    ck_io(&c, &r->ftp, sizeof r->ftp, save);
    ck_io(&c, &r->diss, sizeof r->diss, save);
    ck_io(&c, &r->wind, sizeof r->wind, save);
    ck_io(&c, &r->wbulk, sizeof r->wbulk, save);
    ck_io(&c, &r->nstep, sizeof r->nstep, save);
    ck_io(&c, &r->cuts, sizeof r->cuts, save);
    ck_io(&c, &r->dp, sizeof r->dp, save);
    ck_io(&c, &r->dcp, sizeof r->dcp, save);
    ck_io(&c, &r->havep, sizeof r->havep, save);
    ck_io(&c, r->up, nh * sizeof(double), save);
    ck_io(&c, s->uy, ns * sizeof(double), save);
    ck_io(&c, s->g, ns * sizeof(double), save);
    ck_io(&c, s->p, ns * sizeof(double), save);
    if (s->u) ck_io(&c, s->u, (size_t)r->m->mesh->ndof * sizeof(double), save);
    ck_io(&c, &s->c, sizeof s->c, save);
    ck_io(&c, &s->delta, sizeof s->delta, save);
    ck_io(&c, &s->fn, sizeof s->fn, save);
    ck_io(&c, &s->iters, sizeof s->iters, save);
    if (na > 0) {
        ck_io(&c, v->w, na * nh * sizeof(double), save);
        ck_io(&c, v->uold, nh * sizeof(double), save);
        if (v->surface) {
            ck_io(&c, v->z, na * nh * sizeof(double), save);
            ck_io(&c, v->zeta, nh * sizeof(double), save);
        }
    }
    ck_io(&c, ringf, (size_t)nring * sizeof(double), save);
    ck_io(&c, ringl, (size_t)nring * sizeof(double), save);
    for (k = 0; k < nsnap; k++) {
        ck_io(&c, &snap[k].taken, sizeof snap[k].taken, save);
        ck_io(&c, &snap[k].t, sizeof snap[k].t, save);
        ck_io(&c, &snap[k].c, sizeof snap[k].c, save);
        ck_io(&c, &snap[k].x, sizeof snap[k].x, save);
        ck_io(&c, snap[k].p, ns * sizeof(double), save);
    }
    if (!c.bad) c.bad |= newton_state_io(r->w, f, save);
    ck_table(&c, oh, save);
    ck_table(&c, oc, save);
    return c.bad;
}

static int run_ck_save(run_ctx *r, run_sl *sl, double *ringf, double *ringl,
                       int nring, run_snap *snap, int nsnap, out_t *oh,
                       out_t *oc, const char *dir)
{
    out_t o;
    if (out_open(&o, dir, "checkpoint")) goto fail;
    errno = 0;
    if (run_ck_io(r, sl, ringf, ringl, nring, snap, nsnap, oh, oc, o.f, 1)) {
        int e = errno ? errno : EIO;
        out_abort(&o);
        fprintf(stderr, "%s: cannot write the checkpoint %s: %s\n", r->d->path, o.dst,
                strerror(e));
        return -1;
    }
    if (!out_close(&o)) return 0;
fail:
    fprintf(stderr, "%s: cannot write the checkpoint: %s\n", r->d->path, out_error());
    return -1;
}

static int run_slide(run_ctx *r, const char *dir, int restart)
{
    static const char *const clab[] = {
        "cycle cycle number after the run-in, -",
        "W_hat energy dissipated, -(closed integral of F_t' dc)/(E0* R l0), -",
        "W_hat_bulk the same from the bulk dissipation, -",
        "reldiff (W_hat_bulk - W_hat)/W_hat, -",
        "change relative change of W_hat from the previous cycle, -",
        "L0/eps contact length before the cycle's last reversal, eps"};
    const deck_t *d = r->d;
    model_t *m = r->m;
    sol_t *s = r->s;
    char msg[NEWTON_MSG] = "", ckpath[4200];
    const int force_ctl = d->load;
    const double target = d->load ? d->fn_hat * m->r : 0.0;
    const double v = d->v_hat, l0 = d->stroke;
    const double dx = d->sstep > 0 ? d->sstep : m->mesh->h;
    const double lam = v * visco_retardation(r->vis);      /* relaxation length */
    const double runmax = m->runin;
    const double win = fmax(fmin(lam, 0.5 * runmax), 2 * dx);
    const int nleg = (int)ceil(l0 / dx - 1e-9);
    double *ringf = NULL, *ringl = NULL;
    int nwin = (int)ceil(win / dx), k, rc = 0, nsnap = d->nsnap + d->nsnapx, i;
    run_snap *snap = NULL;
    run_clock ck;
    out_t oh, oc, osum;
    run_row row;
    run_sl sl;

    snprintf(ckpath, sizeof ckpath, "%s/checkpoint", dir);
    memset(&sl, 0, sizeof sl);
    oh.f = oc.f = osum.f = NULL;
    if (out_open(&oh, dir, "history.dat") || out_open(&oc, dir, "cycles.dat")) goto fail_io;
    ringf = calloc((size_t)nwin + 1, sizeof(double));
    ringl = calloc((size_t)nwin + 1, sizeof(double));
    snap = calloc((size_t)(nsnap > 0 ? nsnap : 1), sizeof *snap);
    for (k = 0; k < nsnap && snap; k++)
        if (!(snap[k].p = calloc((size_t)s->ns, sizeof(double)))) goto fail_mem;
    if (!ringf || !ringl || !snap) goto fail_mem;

    if (restart) {
        FILE *f = fopen(ckpath, "rb");
        int bad = f ? run_ck_io(r, &sl, ringf, ringl, nwin + 1, snap, nsnap, &oh, &oc, f, 0) : 1;
        if (f) fclose(f);
        if (bad) {
            fprintf(stderr, "%s: --restart: %s %s\n", d->path, f ? "the checkpoint does "
                    "not belong to this deck or is damaged:" : "no checkpoint", ckpath);
            rc = RUN_BADDECK;
            goto fail_num_quiet;
        }
        if (!r->quiet)
            fprintf(stderr, "recip: restarting from %s at t_hat = %g, c/eps = %g\n",
                    ckpath, sl.t, s->c);
    } else {
        out_header(&oh, "one row per time step of the sliding", 13, run_hist_lab);
        out_header(&oc, "energy dissipated per reciprocating cycle", 6, clab);
        /* 1. the load on the relaxed substrate at the start of the track */
        s->c = -0.5 * m->track_len;
        if (!m->adhesion) {
            for (i = 0; i < s->ns; i++) s->p[i] = fabs(s->xs[i] - s->c) < m->a_est ? 1.0 : 0.0;
            if (!force_ctl) s->delta = d->delta_fix;
            rc = run_solve(r, force_ctl, target, 0.0, msg);
        } else if (force_ctl) {
            rc = run_engage(r, -1e300, msg);
            if (!rc) rc = run_force_ramp(r, target, msg);
        } else {
            int jumped;
            double dl;
            rc = run_engage(r, -1e300, msg);
            for (dl = s->delta; !rc && dl < d->delta_fix;) {
                dl = fmin(dl + fmin(0.05, m->mesh->h / 2), d->delta_fix);
                rc = run_disp_step(r, dl, &jumped, msg);
            }
        }
        if (rc == NEWTON_INTERRUPTED) {
            /* nothing to keep yet: the run starts again from the beginning */
            fprintf(stderr, "%s: interrupted while loading the start of the track; "
                            "nothing to restart from: run it again\n", d->path);
            rc = RUN_INTERRUPTED;
            goto fail_num_quiet;
        }
        if (rc) {
            fprintf(stderr, "%s: SLIDING: no equilibrium at the start of the track "
                            "(c/eps = %g): %s\n", d->path, s->c, msg);
            goto fail_num;
        }
        run_history_start(r);
        r->wind = r->wbulk = 0;
        sl.phase = 1;
        sl.wprev = sl.change = NAN;
    }
    r->slide = 1;
    ck.t0 = ck.tlast = run_now();
    ck.steps0 = r->nstep;

    /* 2. run-in towards +x until F_t' and L stop changing over the
     *    relaxation length (or the run-in's travel is used up) */
    while (sl.phase == 1) {
        double step_dx = fmin(dx, runmax - sl.travel), lnow, fnow;
        if (sl.travel < runmax - 1e-9 * dx) {
            rc = run_step(r, s->c + step_dx, s->delta, step_dx / v, force_ctl, target, 0, msg);
            if (rc) goto fail_step;
            sl.t += step_dx / v;
            sl.travel += step_dx;
            lnow = sol_contact_length(s, m->adhesion);
            fnow = r->ftp;
            row = (run_row){sl.t, s->c, 1, s->delta, s->fn, run_ft(s), fnow, lnow, 0,
                            r->diss, s->iters};
            if (r->nstep % d->every == 0) run_row_write(oh.f, m, &row);
            if (run_vtk(r, dir, r->nstep, sl.t)) goto fail_vtk;
            if (sl.step >= nwin) {
                double fo = ringf[sl.step % (nwin + 1)], lo = ringl[sl.step % (nwin + 1)];
                double tolf = d->wtol * fabs(fnow) + 1e-6 * m->r, toll = d->wtol * lnow + 1e-6;
                if (fabs(fnow - fo) <= tolf && fabs(lnow - lo) <= toll) sl.steady = 1;
            }
            ringf[sl.step % (nwin + 1)] = fnow;
            ringl[sl.step % (nwin + 1)] = lnow;
            sl.step++;
            run_progress(r, &ck, "run-in", sl.travel, runmax + 2.0 * l0 * d->ncycles, 0);
            if (!(sl.steady && !d->runin_full && sl.travel >= fmax(l0, fmin(win, runmax))))
                goto next1;
        }
        sl.len0 = sol_contact_length(s, m->adhesion);
        sl.ft_steady = r->ftp;
        if (!sl.steady)
            fprintf(stderr, "recip: warning: steady sliding not reached after a run-in "
                            "of %g eps (relaxation length %g eps; summary key steady 0): "
                            "L0 and Ft_steady are not the steady values; raise RUNIN "
                            "TRAVEL/EPS to %.4g or more (3 relaxation lengths), or MODE "
                            "FULL to run it whole\n", sl.travel, lam,
                    fmax(3 * lam, 2 * sl.travel));
        sl.phase = d->ncycles > 0 ? 2 : 3;
        sl.cyc = 1;
        sl.leg = sl.j = 0;
    next1:
        if (run_stop_flag) goto interrupted;
    }

    /* 3. reciprocating cycles of stroke l0: -x then +x, the velocity
     *    reversing between two steps (one element's travel) */
    while (sl.phase == 2) {
        double cnew, ddx, lnow, dts;
        if (sl.leg == 0 && sl.j == 0) {            /* a new cycle */
            sl.wi0 = r->wind;
            sl.wb0 = r->wbulk;
            sl.ctop = s->c;
            for (k = 0; k < nsnap; k++) snap[k].taken = 0;
        }
        if (sl.j == 0) {                           /* a new leg */
            sl.dirn = sl.leg == 0 ? -1 : 1;
            sl.trev = sl.t;
            sl.cleg0 = s->c;
            sl.j = 1;
        }
        /* snapshots after the cycle's second reversal (-x to +x), by time
         * (SNAP) or by travel (SNAPX) since the reversal, of the state
         * before the step (j = 1: the reversal itself) */
        if (sl.leg == 1)
            for (k = 0; k < nsnap; k++) {
                double want = k < d->nsnap ? d->snap[k] : d->snapx[k - d->nsnap];
                double have = k < d->nsnap ? sl.t - sl.trev : fabs(s->c - sl.cleg0);
                if (!snap[k].taken && have >= want - 1e-9 * (1 + want)) {
                    snap[k].taken = 1;
                    snap[k].t = sl.t - sl.trev;
                    snap[k].c = s->c;
                    snap[k].x = fabs(s->c - sl.cleg0);
                    memcpy(snap[k].p, s->p, (size_t)s->ns * sizeof(double));
                }
            }
        if (sl.j > nleg) {                         /* the leg is done */
            sl.len0 = sol_contact_length(s, m->adhesion);
            sl.j = 0;
            if (++sl.leg < 2) continue;
            sl.leg = 0;
            sl.w = (r->wind - sl.wi0) / (m->r * l0);
            sl.wb = (r->wbulk - sl.wb0) / (m->r * l0);
            sl.change = isnan(sl.wprev) ? NAN : (sl.w - sl.wprev) / (fabs(sl.w) > 0 ? fabs(sl.w) : 1.0);
            fprintf(oc.f, "%4d %16.9e %16.9e %16.9e %16.9e %16.9e\n", sl.cyc, sl.w, sl.wb,
                    sl.w != 0 ? (sl.wb - sl.w) / sl.w : 0.0, sl.change, sl.len0);
            if (!r->quiet && isnan(sl.change))   /* no cycle before to compare */
                fprintf(stderr, "recip: cycle %d: W_hat = %.6g (bulk %.6g), change - "
                                "(first cycle)\n", sl.cyc, sl.w, sl.wb);
            else if (!r->quiet)
                fprintf(stderr, "recip: cycle %d: W_hat = %.6g (bulk %.6g), change %.3g\n",
                        sl.cyc, sl.w, sl.wb, sl.change);
            sl.wprev = sl.w;
            sl.cycdone = sl.cyc;
            /* settled: W_hat changes by less than WTOL, and the cycle is
             * periodic, its work balancing the bulk dissipation to 1% (at
             * high speed W_hat settles long before the stored energy does) */
            sl.periodic = sl.w != 0 && fabs((sl.wb - sl.w) / sl.w) <= 0.01;
            if ((!isnan(sl.change) && fabs(sl.change) <= d->wtol && sl.periodic) ||
                ++sl.cyc > d->ncycles) {
                sl.phase = 3;
                if (!sl.periodic && sl.w > 1e-12)
                    fprintf(stderr, "recip: warning: the last cycle is not periodic yet: "
                                    "W_hat %.6g against the bulk dissipation %.6g; more "
                                    "cycles (NCYCLES) would settle it\n", sl.w, sl.wb);
            }
            continue;
        }
        cnew = sl.leg == 0 ? sl.ctop - l0 * sl.j / nleg : sl.ctop - l0 + l0 * sl.j / nleg;
        ddx = fabs(cnew - s->c);
        dts = ddx / v;
        if (d->velprof == DECK_SINE) {
            /* c = c0 + dir (l0/2)(1 - cos(pi j/n)): equal steps in time at
             * a peak speed V, the travel of each step shrinking near the
             * dead points */
            double th0 = M_PI * (double)(sl.j - 1) / nleg, th1 = M_PI * (double)sl.j / nleg;
            cnew = sl.cleg0 + sl.dirn * 0.5 * l0 * (1 - cos(th1));
            ddx = fabs(0.5 * l0 * (cos(th0) - cos(th1)));
            dts = (th1 - th0) * l0 / (2 * v);       /* theta = (2V/l0) t */
        }
        rc = run_step(r, cnew, s->delta, dts, force_ctl, target, 0, msg);
        if (rc) goto fail_step;
        sl.t += dts;
        sl.travel += ddx;
        lnow = sol_contact_length(s, m->adhesion);
        row = (run_row){sl.t, s->c, sl.dirn, s->delta, s->fn, run_ft(s), r->ftp, lnow,
                        sl.len0, r->diss, s->iters};
        if (r->nstep % d->every == 0 || sl.j == nleg) run_row_write(oh.f, m, &row);
        if (run_vtk(r, dir, r->nstep, sl.t)) goto fail_vtk;
        sl.j++;
        run_progress(r, &ck, "cycles", sl.travel, runmax + 2.0 * l0 * d->ncycles, 0);
        if (run_stop_flag) goto interrupted;
    }
    run_progress(r, &ck, "done", sl.travel, sl.travel, 1);

    if (out_close(&oh) || out_close(&oc)) goto fail_io;
    if (nsnap > 0 && run_snap_write(m, s, snap, nsnap, dir)) goto fail_io;
    if (run_profile(m, s, dir) || out_open(&osum, dir, "summary.dat")) goto fail_io;
    run_summary_head(&osum, "reciprocating sliding");
    run_summary_state(&osum, r);
    if (d->ncycles > 0) {
        fprintf(osum.f, "W_hat          %.12g\n", sl.w);
        fprintf(osum.f, "W_hat_bulk     %.12g\n", sl.wb);
    }
    fprintf(osum.f, "L0_eps         %.12g\n", sl.len0);
    fprintf(osum.f, "Ft_hat_steady  %.12g\n", sl.ft_steady / m->r);
    fprintf(osum.f, "cycles_run     %d\n", sl.cycdone);
    fprintf(osum.f, "W_change       %.12g\n", sl.change);
    fprintf(osum.f, "steady         %d\n", sl.steady);
    fprintf(osum.f, "periodic       %d\n", sl.periodic);
    fprintf(osum.f, "runin_eps      %.12g\n", sl.travel - 2.0 * l0 * sl.cycdone);
    fprintf(osum.f, "relax_len_eps  %.12g\n", lam);
    fprintf(osum.f, "steps          %ld\n", r->nstep);
    fprintf(osum.f, "step_cuts      %d\n", r->cuts);
    run_summary_mesh(&osum, r);
    if (out_close(&osum)) goto fail_io;
    remove(ckpath);
    if (!r->quiet) {
        char wtxt[96] = "no cycles (NCYCLES 0)";
        if (d->ncycles > 0)
            snprintf(wtxt, sizeof wtxt, "W_hat = %.6g (bulk %.6g)", sl.w, sl.wb);
        fprintf(stderr, "recip: result: %s, L0/eps = %.6g, %d cycle%s run, %s "
                "(%s/summary.dat)\n", wtxt, sl.len0, sl.cycdone, sl.cycdone == 1 ? "" : "s",
                d->ncycles == 0 ? "steady sliding only" :
                sl.periodic ? "periodic" : "NOT periodic yet", dir);
    }
    rc = RUN_OK;
    goto done;
interrupted:
    rc = run_ck_save(r, &sl, ringf, ringl, nwin + 1, snap, nsnap, &oh, &oc, dir);
    fprintf(stderr, "%s: interrupted at t_hat = %g, c/eps = %g; %s\n", d->path, sl.t,
            s->c, rc ? "the checkpoint could not be written" :
            "checkpoint written: continue with --restart");
    rc = RUN_INTERRUPTED;
    goto fail_num_quiet;
fail_step:
    /* the last converged state is kept: a checkpoint to look at, or to go on
     * from with other SOLVER settings */
    k = run_ck_save(r, &sl, ringf, ringl, nwin + 1, snap, nsnap, &oh, &oc, dir);
    fprintf(stderr, "%s: SLIDING: the step from c/eps = %g (t_hat = %g, step %ld) "
                    "failed after %d bisections: %s%s\n", d->path, s->c, sl.t, r->nstep,
            d->ncut, msg, k ? "; no checkpoint written" :
            "; the last converged state is in the checkpoint");
fail_num:
    rc = RUN_NUMFAIL;
fail_num_quiet:
    if (oh.f) out_abort(&oh);          /* no table half written */
    if (oc.f) out_abort(&oc);
    if (osum.f) out_abort(&osum);
    goto done;
fail_mem:
    fprintf(stderr, "%s: out of memory\n", d->path);
    rc = RUN_NUMFAIL;
    goto fail_num_quiet;
fail_io:
    fprintf(stderr, "%s: cannot write the tables into %s: %s\n", d->path, dir, out_error());
fail_vtk:                           /* run_vtk has said why */
    rc = RUN_NUMFAIL;
    goto fail_num_quiet;
done:
    free(ringf);
    free(ringl);
    if (snap)
        for (k = 0; k < nsnap; k++) free(snap[k].p);
    free(snap);
    return rc;
}

int run_check(const deck_t *d, FILE *err)
{
    return model_check(d, err);
}

/* Warnings for a deck that runs but whose answer will be poor, each naming
 * the card and field to change (doc/output.md, stderr).  On stderr, -q
 * or not: they are about the answer, not the progress. */
static void run_warn(const run_ctx *r)
{
    const deck_t *d = r->d;
    const model_t *m = r->m;
    double hauto = model_h_auto(m), l = 2 * m->a_est;
    /* twice the bound: h = eps/4 at mu_T = 6.08 (bound eps/8) is 1.5% off
     * in pull-off; within the bound, 0.1-0.2% (doc/verification.md) */
    if (m->adhesion && d->h > 2 * hauto)
        fprintf(stderr, "recip: warning: %s: MESH H/EPS %g is %.3g times the automatic "
                "size %.4g eps for this adhesion (eps/3, half the cohesive zone, a/32): "
                "expect errors above 1%% in L and the pull-off; set MESH H/EPS to at "
                "most %.4g, or 0 for the automatic size\n", d->path, d->h, d->h / hauto,
                hauto, hauto);
    if (!d->sliding) return;
    /* half the contact: the regression decks' 20 eps strokes under 30-40 eps
     * contacts still balance their cycles to 1%; STROKE/EPS 1 under 35 eps
     * gives a negative W_hat */
    if (d->stroke < 0.5 * l)
        fprintf(stderr, "recip: warning: %s: SLIDING STROKE/EPS %g is shorter than half "
                "the contact length (about %.3g eps): the pressure cannot invert at a "
                "reversal and W_hat may even come out negative; set SLIDING STROKE/EPS "
                "to at least %.3g\n", d->path, d->stroke, l, l);
    if (m->lam > d->stroke && d->ncycles > 0) {
        /* the cycle map contracts by about exp(-2 stroke / lambda) a cycle */
        double q = exp(-2 * d->stroke / m->lam);
        double n = ceil(log(fmax(d->wtol, 1e-12)) / log(q));
        fprintf(stderr, "recip: warning: %s: SLIDING STROKE/EPS %g is shorter than the "
                "relaxation length V tau Einf/E0 = %.4g eps: each cycle removes only "
                "%.2g of the start-up transient, so about %.0f cycles are needed to settle "
                "to WTOL %g (NCYCLES is %d); raise SLIDING NCYCLES, or lengthen STROKE/EPS\n",
                d->path, d->stroke, m->lam, 1 - q, n, d->wtol, d->ncycles);
    }
    if (d->sstep > 0 && m->lam > 0 && d->sstep > m->lam)
        fprintf(stderr, "recip: warning: %s: SLIDING DSTEP/EPS %g is longer than the "
                "relaxation length V tau Einf/E0 = %.4g eps: a step outlasts the "
                "material's memory; set SLIDING DSTEP/EPS to at most %.3g, or 0 for "
                "one element\n", d->path, d->sstep, m->lam, m->lam);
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
    run_warn(&r);
    rc = d->sliding ? run_slide(&r, dir, restart) : d->approach ? run_approach(&r, dir)
                                                               : run_static(&r, dir);
    if (!d->sliding && rc == RUN_OK && run_stop_flag) rc = RUN_INTERRUPTED;
    /* G's columns are good whatever the run's end; a cache that cannot be
     * written is warned of, not the run's failure */
    if (r.sf && surf_save(r.sf, why) && !gcache_warned) {
        fprintf(stderr, "recip: warning: %s; the run goes on, and the next run on this mesh "
                        "computes G again\n", why);
        gcache_warned = 1;          /* once: a sweep's tasks share one process */
    }
    run_ctx_free(&r);
    return rc;
}
