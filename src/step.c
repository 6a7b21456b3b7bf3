/* step.c -- the time step with history (see run_ctx.h): the predictor, a
 * solve bisected on failure, the history advanced (visco.h), the energy
 * books by the trapezoidal rule (doc/theory.md sec. 7); the energy stored
 * in the state; the state between two steps packed into one vector, and
 * kept to go back to (the cycle map, the step control). */
#include "run_ctx.h"
#include "lj.h"
#include "visco.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Surface nodal forces f = -l p of the state, for the history. */
void step_forces(run_ctx *r)
{
    const sol_t *s = r->st.s;
    int i;
    for (i = 0; i < s->ns; i++) r->fsurf[i] = -s->trib[i] * s->p[i];
}

/* The state just solved is the start of the history (relaxed substrate). */
void step_history_start(run_ctx *r)
{
    step_forces(r);
    visco_start(r->st.vis, r->path->unknowns(r->st.s), r->fsurf);
    r->st.ft_prime = sol_tangential_force(r->m, r->st.s);
    r->st.diss = 0;
}

/* *v = u at x by linear interpolation between the uniformly spaced
 * surface nodes xs[0..n-1]; 0 if x is outside them. */
static int step_interp(const double *xs, const double *u, int n, double x, double *v)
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

/* a + q (a - b), the extrapolation q steps on from b, a */
static double step_extrap(double a, double b, double q)
{
    return q == 1 ? 2 * a - b : a + q * (a - b);
}

/* A move like the last one, q times as long (q = 1 but under ADAPT):
 * start Newton from the linear extrapolation of the last two states in
 * the indenter's frame, u(x) = u_n(x - dc) + q (u_n(x - dc) - u_n-1(x - dc
 * - dc_n-1)), dc = q dc_n-1 (exact for steady sliding but for the
 * interpolation between nodes; at a fixed node it would miss by dc^2 u''). */
static void step_predict(run_ctx *r, int force_ctl, double q)
{
    sol_t *s = r->st.s;
    const run_pred *p = &r->st.pred;
    const double dc = q * p->dc;
    int i;
    for (i = 0; i < s->ns; i++) {
        /* q = 1 bit for bit the equal steps' predictor */
        double xb = q == 1 ? s->xs[i] - 2 * p->dc : s->xs[i] - dc - p->dc;
        double a = s->uy[i], b = p->u[i];
        if (!step_interp(s->xs, r->step_start->uy, s->ns, s->xs[i] - dc, &a) ||
            !step_interp(s->xs, p->u, s->ns, xb, &b)) {
            a = s->uy[i];
            b = p->u[i];
        }
        s->uy[i] = step_extrap(a, b, q);
    }
    if (force_ctl) s->delta = step_extrap(s->delta, p->delta, q);
}

/* The solve of a time step: force control at target, or a displacement
 * step to approach d1, its jumps flagged in r->jumped. */
static int step_solve(run_ctx *r, double d1, int force_ctl, double target, char *msg)
{
    int jumped = 0, rc;
    r->jumped_now = 0;
    if (force_ctl) return equil_solve(r, 1, target, 0.0, msg);
    rc = equil_disp_step(r, d1, &jumped, msg);
    r->jumped |= jumped;
    r->jumped_now = jumped;
    return rc;
}

/* Close a time step that moved the axis by dc in time dt: the predictor's
 * memory, the history, and the work of -F_t' and the bulk dissipation by
 * the trapezoidal rule. */
static void step_commit(run_ctx *r, double dc, double dt)
{
    run_state *st = &r->st;
    sol_t *s = st->s;
    double ftp, diss;
    if (r->path->surface) {         /* the predictor's unknowns are uy */
        memcpy(st->pred.u, r->step_start->uy, (size_t)s->ns * sizeof(double));
        st->pred.delta = r->step_start->delta;
        st->pred.dc = dc;
        st->pred.have = 1;
    }
    step_forces(r);
    visco_commit(st->vis, r->path->unknowns(s), r->fsurf);
    ftp = sol_tangential_force(r->m, s);
    diss = visco_narm(st->vis) > 0 ?
        visco_dissipation(st->vis, r->path->surface ? NULL : r->m->k1, r->scratch) : 0;
    st->work_ft -= 0.5 * (st->ft_prime + ftp) * dc;
    st->work_bulk += 0.5 * (st->diss + diss) * dt;
    st->ft_prime = ftp;
    st->diss = diss;
    st->steps++;
    r->e = r->m->e0;
}

/* One time step of length dt moving the axis to c1 (and, under
 * displacement control, the approach to d1).  A failed solve is answered
 * by bisecting the move, at most NCUT levels deep. */
int step_take(run_ctx *r, double c1, double d1, double dt, int force_ctl,
              double target, int depth, char *msg)
{
    const int nd = r->m->mesh->ndof;
    run_state *st = &r->st;
    sol_t *s = st->s;
    double c0 = s->c, d0 = s->delta;
    int rc;
    if (visco_narm(st->vis) > 0) {
        r->e = visco_coef(st->vis, dt);
        visco_history(st->vis, r->history_term);
    }
    sol_copy(r->step_start, s, nd);
    s->c = c1;
    r->tail = sol_tail_force(r->m, s);     /* equil_solve's, from the step's start */
    r->tail_fixed = 1;
    if (st->pred.have && fabs(c1 - c0 - st->pred.dc) <= 1e-12 * fabs(st->pred.dc))
        step_predict(r, force_ctl, 1.0);
    else if (st->pred.have && r->d->adapt && (c1 - c0) / st->pred.dc >= 0.2 &&
             (c1 - c0) / st->pred.dc <= 5)
        step_predict(r, force_ctl, (c1 - c0) / st->pred.dc);
    rc = step_solve(r, d1, force_ctl, target, msg);
    if (rc && rc != NEWTON_INTERRUPTED && st->pred.have) {  /* the predictor may have overshot */
        sol_copy(s, r->step_start, nd);
        s->c = c1;
        rc = step_solve(r, d1, force_ctl, target, msg);
    }
    if (rc && rc != NEWTON_INTERRUPTED && force_ctl && r->m->adhesion && depth >= r->d->ncut) {
        /* no cut is left: the branch ends within the step, a jump */
        sol_copy(s, r->step_start, nd);
        s->c = c1;
        rc = equil_force_jump(r, target, msg);
        if (!rc) r->jumped = r->jumped_now = 1;
    }
    st->pred.have = 0;
    r->tail_fixed = 0;
    if (rc) {
        sol_copy(s, r->step_start, nd);
        if (depth >= r->d->ncut || rc == NEWTON_INTERRUPTED) return rc;
        st->cuts++;
        rc = step_take(r, 0.5 * (c0 + c1), 0.5 * (d0 + d1), 0.5 * dt, force_ctl,
                       target, depth + 1, msg);
        if (!rc) rc = step_take(r, c1, d1, 0.5 * dt, force_ctl, target, depth + 1, msg);
        return rc;
    }
    step_commit(r, c1 - c0, dt);
    if (r->jumped_now) visco_kink(st->vis);   /* the step after a jump: linear */
    return 0;
}

/* The energy stored in the state: the substrate's elastic energy
 * 1/2 E0 u'K1 u, each arm's 1/2 w_k'K1 w_k / dE_k, and the interface's
 * (lj_energy) (doc/theory.md sec. 7, step control).  On the surface path the products
 * are those of the surface vectors and their force-space twins (visco.h);
 * elastic, 1/2 u'K u = 1/2 uy . f, the loads all on the surface. */
double step_energy(run_ctx *r)
{
    const model_t *m = r->m;
    const sol_t *s = r->st.s;
    double e = 0;
    int i;
    /* the substrate's and the window's interface energy, the tapered
     * law's: the LJ tail beyond an automatic cutoff acts on the indenter
     * alone, its work outside these books (leg.c's defect takes the
     * contact's force, s->fn - s->fn_tail) */
    if (m->adhesion)
        for (i = 0; i < s->ns; i++) e += s->trib[i] * lj_energy(m->dgamma, s->g[i], m->cutoff);
    if (visco_narm(r->st.vis) == 0) {
        for (i = 0; i < s->ns; i++) e -= 0.5 * s->uy[i] * s->trib[i] * s->p[i];
        return e;
    }
    return visco_energy(r->st.vis, m->k1, s->u, e, r->scratch);
}

/* the solution's arrays in the packed state at most */
#define STEP_NSEG 3

/* The solution's arrays of the packed state at a reversal, after the
 * history's: their number, each its start and length. */
static int step_segs(run_ctx *r, double *seg[STEP_NSEG], size_t len[STEP_NSEG])
{
    sol_t *s = r->st.s;
    int k = 0;
    seg[k] = s->uy; len[k++] = (size_t)s->ns;
    if (s->u) { seg[k] = s->u; len[k++] = (size_t)r->st.ndof; }
    seg[k] = &s->delta; len[k++] = 1;
    return k;
}

int step_pack_len(run_ctx *r)
{
    double *seg[STEP_NSEG];
    size_t len[STEP_NSEG], n = (size_t)visco_state_len(r->st.vis);
    int k, ns = step_segs(r, seg, len);
    for (k = 0; k < ns; k++) n += len[k];
    return (int)n;
}

/* The state of run r into buf [step_pack_len]: the history's packed
 * state (visco_state_save), then the solution's arrays. */
void step_pack_save(run_ctx *r, double *buf)
{
    double *seg[STEP_NSEG];
    size_t len[STEP_NSEG], off = (size_t)visco_state_len(r->st.vis);
    int k, ns = step_segs(r, seg, len);
    visco_state_save(r->st.vis, buf);
    for (k = 0; k < ns; k++) {
        memcpy(buf + off, seg[k], len[k] * sizeof(double));
        off += len[k];
    }
}

/* The state of run r back from buf, as step_pack_save packed it. */
void step_pack_restore(run_ctx *r, const double *buf)
{
    double *seg[STEP_NSEG];
    size_t len[STEP_NSEG], off = (size_t)visco_state_len(r->st.vis);
    int k, ns = step_segs(r, seg, len);
    visco_state_restore(r->st.vis, buf);
    for (k = 0; k < ns; k++) {
        memcpy(seg[k], buf + off, len[k] * sizeof(double));
        off += len[k];
    }
}

/* The time steps' books of st into b. */
void step_books_save(const run_state *st, step_books *b)
{
    b->ft_prime = st->ft_prime;
    b->diss = st->diss;
    b->work_ft = st->work_ft;
    b->work_bulk = st->work_bulk;
    b->steps = st->steps;
    b->cuts = st->cuts;
}

/* The time steps' books of st back from b. */
void step_books_restore(run_state *st, const step_books *b)
{
    st->ft_prime = b->ft_prime;
    st->diss = b->diss;
    st->work_ft = b->work_ft;
    st->work_bulk = b->work_bulk;
    st->steps = b->steps;
    st->cuts = b->cuts;
}

/* The buffers of k for the state of run r.  0, or -1 out of memory
 * (step_keep_free frees what was made). */
int step_keep_alloc(run_ctx *r, step_keep *k)
{
    k->s = sol_alloc(r->m, !r->path->surface);
    k->x = calloc((size_t)step_pack_len(r), sizeof(double));
    k->pred_u = calloc((size_t)r->path->nunknowns(r->m) + 1, sizeof(double));
    return k->s && k->x && k->pred_u ? 0 : -1;
}

void step_keep_free(step_keep *k)
{
    k->s = sol_free(k->s);
    free(k->x);
    free(k->pred_u);
    k->x = k->pred_u = NULL;
}

/* The state of the run into k. */
void step_keep_save(run_ctx *r, step_keep *k)
{
    run_state *st = &r->st;
    size_t nh = (size_t)r->path->nunknowns(r->m);
    sol_copy(k->s, st->s, st->ndof);
    if (visco_narm(st->vis) > 0) step_pack_save(r, k->x);
    memcpy(k->pred_u, st->pred.u, nh * sizeof(double));
    k->pred = st->pred;
    step_books_save(st, &k->books);
}

/* The state of the run back from k, as step_keep_save kept it. */
void step_keep_restore(run_ctx *r, const step_keep *k)
{
    run_state *st = &r->st;
    size_t nh = (size_t)r->path->nunknowns(r->m);
    sol_copy(st->s, k->s, st->ndof);
    if (visco_narm(st->vis) > 0) step_pack_restore(r, k->x);
    st->pred = k->pred;
    memcpy(st->pred.u, k->pred_u, nh * sizeof(double));
    step_books_restore(st, &k->books);
}
