/* report.c -- the tables and stderr lines of a run (see report.h). */
#include "report.h"
#include "accuracy.h"

#include <math.h>
#include <string.h>

/* ---------------------------------------------------------------------- */
/* summary.dat                                                             */

const report_keydef report_keys[REPORT_NKEY] = {
    { "Fn_hat", 0, "normal force at the end, F_n/(E0* R)" },
    { "delta_eps", 0, "indenter approach at the end, delta/eps" },
    { "L_eps", 0, "contact length at the end, L/eps" },
    { "pmax_E0s", 0, "largest compressive pressure at the end, p/E0*" },
    { "newton_iters", 1, "LOAD: Newton (active-set) iterations of the last solve" },
    { "pulloff_Fn_hat", 0, "APPROACH: most tensile force on retraction, F_n/(E0* R)" },
    { "jump_in_delta", 0, "APPROACH: the first jump of the approach (nan: none), delta/eps" },
    { "jump_out_delta", 0, "APPROACH: the last jump of the retraction (nan: none), delta/eps" },
    { "W_hat", 0, "SLIDING: energy dissipated in the last cycle, W/(E0* R l0)" },
    { "W_hat_bulk", 0, "SLIDING: the same from the bulk viscous dissipation, W/(E0* R l0)" },
    { "L0_eps", 0, "SLIDING: steady contact length before the last reversal, L/eps" },
    { "Ft_hat_steady", 0, "SLIDING: steady tangential force after the run-in, F_t/(E0* R)" },
    { "cycles_run", 1, "SLIDING: cycles run after the run-in" },
    { "W_change", 0, "SLIDING: relative change of W_hat over the last cycle (nan after one)" },
    { "steady", 1, "SLIDING: 1 if the run-in reached steady sliding" },
    { "periodic", 1, "SLIDING: 1 if the last cycle balanced its bulk dissipation to 1%" },
    { "runin_eps", 0, "SLIDING: travel of the run-in, eps" },
    { "relax_len_eps", 0, "SLIDING: relaxation length V tau Einf/E0 of the slowest arm, eps" },
    { "steps", 1, "SLIDING: time steps, sub-steps included" },
    { "step_cuts", 1, "SLIDING: step bisections" },
    { "dense_lu", 1, "factorizations of the surface tangent (its single-precision LU, or HODLR: G compressed, a large window)" },
    { "gmres_solves", 1, "preconditioned GMRES solves" },
    { "gmres_iters", 1, "GMRES iterations" },
    { "h_eps", 0, "element size of the fine zone, eps" },
    { "unknowns", 1, "degrees of freedom of the mesh" },
    { "G_columns", 1, "columns of the surface compliance computed by this run" },
    { "G_cached", 1, "columns of the surface compliance read from the cache" },
    { "cycle_dq", 0, "SLIDING: the last cycle's state change, max|q_end - q_start|/max|q_end|" },
    { "cycle_rho", 0, "SLIDING: the slowest viscous mode's contraction a cycle, exp(-t_cycle/T)" },
    { "cycle_err_est", 0, "SLIDING: the state's estimated distance to the periodic one, cycle_dq/(1 - cycle_rho)" },
    { "accel_beta", 0, "SLIDING: Anderson's mixing parameter beta of the cycle map" },
    { "accel_starts", 1, "SLIDING: cycles begun from an accelerated start" },
    { "accel_fails", 1, "SLIDING: accelerated starts (or cycles from them) that failed: the plain map went on" },
    { "accel_restarts", 1, "SLIDING: Anderson restarts on a residual that grew" },
    { "accel_capped", 1, "SLIDING: accelerated starts shortened to the cap" },
    { "accel_drops", 1, "SLIDING: Anderson pairs dropped as ill-conditioned" },
    { "cycle_defect", 0, "SLIDING, ADAPT BALANCE: the last cycle's steps' energy defects, sum of abs, W/(E0* R l0)" },
    { "adapt_rejects", 1, "SLIDING, ADAPT BALANCE: steps taken again at half the length" },
    { "dstep_min_eps", 0, "SLIDING, ADAPT BALANCE: the shortest travel per step of the legs, eps" },
    { "dstep_max_eps", 0, "SLIDING, ADAPT BALANCE: the longest, eps" },
    { "W_hat_err", 0, "SLIDING: estimated error of W_hat: the cycles, the step (or the balance), the mesh with the grading, the cutoff (W_err_*), W/(E0* R l0)" },
    { "W_hat_check", 0, "SLIDING, CYCLE CHECK STEP or BOTH: W_hat of a check cycle at twice the step (nan: it failed)" },
    { "W_hat_mesh", 0, "SLIDING, CYCLE CHECK MESH, BOTH or AUTO: W_hat of the companion run on a mesh of twice the element size (nan: it failed)" },
        { "Fn_N_m", 0, "physical units: normal force at the end, F_n, N/m" },
    { "delta_m", 0, "physical units: indenter approach at the end, delta, m" },
    { "L_m", 0, "physical units: contact length at the end, L, m" },
    { "pmax_Pa", 0, "physical units: largest compressive pressure at the end, Pa" },
    { "pulloff_N_m", 0, "physical units, APPROACH: most tensile force on retraction, N/m" },
    { "jump_in_m", 0, "physical units, APPROACH: the first jump of the approach (nan: none), delta, m" },
    { "jump_out_m", 0, "physical units, APPROACH: the last jump of the retraction (nan: none), delta, m" },
    { "W_J_m", 0, "physical units, SLIDING: energy dissipated in the last cycle per unit length, J/m" },
    { "W_bulk_J_m", 0, "physical units, SLIDING: the same from the bulk viscous dissipation, J/m" },
    { "W_err_J_m", 0, "physical units, SLIDING: estimated error of W_J_m (W_hat_err), J/m" },
    { "L0_m", 0, "physical units, SLIDING: steady contact length before the last reversal, m" },
    { "Ft_steady_N_m", 0, "physical units, SLIDING: steady tangential force after the run-in, N/m" },
    { "W_hat_grading", 0, "SLIDING, CYCLE CHECK MESH, BOTH or AUTO: W_hat of the companion on that mesh with GROWTH's excess doubled (nan: it failed)" },
    { "W_err_cycles", 0, "SLIDING: W_hat_err's part from the cycles, abs(W_hat) cycle_err_est" },
    { "W_err_step", 0, "SLIDING, CYCLE CHECK STEP, BOTH or AUTO: W_hat_err's part from the step and the balance (Richardson, order 1.5)" },
    { "W_err_balance", 0, "SLIDING: abs(W_hat_bulk - W_hat), W_hat_err's part when there is no step part" },
    { "W_err_mesh", 0, "SLIDING, CYCLE CHECK MESH, BOTH or AUTO: the mesh's error of W_hat, signed (+: above the limit; Richardson, order 2)" },
    { "W_err_grading", 0, "SLIDING, CYCLE CHECK MESH, BOTH or AUTO: the grading's error of W_hat, signed (Richardson, order 1.3 in GROWTH - 1)" },
    { "W_err_cutoff", 0, "SLIDING, CUTOFF/EPS automatic: W_hat_err's part from the Lennard-Jones tail beyond the cutoff" },
    { "L0_eps_err", 0, "SLIDING: estimated error of L0_eps, eps" },
    { "Ft_hat_steady_err", 0, "SLIDING, CYCLE CHECK MESH, BOTH or AUTO: estimated error of Ft_hat_steady (the mesh and the grading)" },
    { "dstep_eps", 0, "SLIDING: the legs' travel per step of the last cycle, eps" },
    { "step_refines", 1, "SLIDING: times the step control halved the step to meet RTOL" },
    { "rtol", 0, "the accuracy asked for (ACCURACY RTOL)" },
    { "accuracy_met", 1, "1 if each main result's error estimate is within rtol of it (SLIDING: W_hat, L0_eps, Ft_hat_steady; LOAD: L_eps, delta_eps; APPROACH: also pulloff_Fn_hat)" },
    { "L_eps_err", 0, "LOAD, APPROACH: estimated error of L_eps (the mesh and the grading), eps" },
    { "delta_eps_err", 0, "LOAD, APPROACH: estimated error of delta_eps, eps" },
    { "pulloff_Fn_hat_err", 0, "APPROACH: estimated error of pulloff_Fn_hat (the mesh, the grading and the increment)" }
};

/* Each SI key: the key it is made from and the scale it is multiplied by. */
enum { SI_FORCE, SI_LENGTH, SI_STRESS, SI_ENERGY };
static const struct {
    enum report_key si, from;
    int scale;
} si_keys[] = {
    { KEY_FN_SI, KEY_FN_HAT, SI_FORCE },        { KEY_DELTA_SI, KEY_DELTA, SI_LENGTH },
    { KEY_L_SI, KEY_L, SI_LENGTH },             { KEY_PMAX_SI, KEY_PMAX, SI_STRESS },
    { KEY_PULLOFF_SI, KEY_PULLOFF, SI_FORCE },  { KEY_JUMP_IN_SI, KEY_JUMP_IN, SI_LENGTH },
    { KEY_JUMP_OUT_SI, KEY_JUMP_OUT, SI_LENGTH }, { KEY_W_SI, KEY_W_HAT, SI_ENERGY },
    { KEY_W_BULK_SI, KEY_W_HAT_BULK, SI_ENERGY }, { KEY_W_ERR_SI, KEY_W_HAT_ERR, SI_ENERGY },
    { KEY_L0_SI, KEY_L0, SI_LENGTH },           { KEY_FT_STEADY_SI, KEY_FT_STEADY, SI_FORCE },
};
#define NSI ((int)(sizeof si_keys / sizeof si_keys[0]))

void report_put_si(report_sum *sum, const deck_t *d)
{
    deck_scales u;
    double scale[4];
    int i;
    if (!deck_si_scales(d, &u)) return;
    scale[SI_FORCE] = u.estar * u.r;                 /* F_hat = F_n/(E0* R) */
    scale[SI_LENGTH] = u.eps;
    scale[SI_STRESS] = u.estar;
    scale[SI_ENERGY] = u.estar * u.r * d->stroke * u.eps;   /* W_hat = W/(E0* R l0) */
    for (i = 0; i < NSI; i++)
        if (sum->set[si_keys[i].from])
            report_put(sum, si_keys[i].si, sum->val[si_keys[i].from] * scale[si_keys[i].scale]);
}

void report_put(report_sum *sum, enum report_key key, double v)
{
    sum->val[key] = v;
    sum->set[key] = 1;
}

void report_put_state(report_sum *sum, const model_t *m, const sol_t *s)
{
    report_put(sum, KEY_FN_HAT, s->fn / m->r);
    report_put(sum, KEY_DELTA, s->delta);
    report_put(sum, KEY_L, sol_contact_length(s, m->adhesion));
    report_put(sum, KEY_PMAX, sol_pmax(s));
}

void report_put_solver(report_sum *sum, const model_t *m, const newton_work *w,
                       const surf_t *sf)
{
    long nlu, ngm, ngmit;
    newton_stats(w, &nlu, &ngm, &ngmit);
    report_put(sum, KEY_DENSE_LU, (double)nlu);
    report_put(sum, KEY_GMRES_SOLVES, (double)ngm);
    report_put(sum, KEY_GMRES_ITERS, (double)ngmit);
    report_put(sum, KEY_H, m->mesh->h);
    report_put(sum, KEY_UNKNOWNS, m->mesh->ndof);
    report_put(sum, KEY_G_COLUMNS, sf ? (double)sf->ncol : 0.0);
    report_put(sum, KEY_G_CACHED, sf ? (double)sf->nload : 0.0);
}

void report_put_slide(report_sum *sum, const run_state *st, const model_t *m,
                      const deck_t *d, double relax_len, double dstep)
{
    const slide_books *b = &st->sl;
    if (d->ncycles > 0) {
        report_put(sum, KEY_W_HAT, b->w_hat);
        report_put(sum, KEY_W_HAT_BULK, b->w_bulk);
        if (deck_checks_step(d)) report_put(sum, KEY_W_HAT_CHECK, b->w_check);
        if (deck_checks_mesh(d)) {
            report_put(sum, KEY_W_HAT_MESH, b->w_mesh);
            report_put(sum, KEY_W_HAT_GRADING, b->w_grading);
        }
    }
    report_put(sum, KEY_L0, b->len0);
    report_put(sum, KEY_FT_STEADY, b->ft_steady / m->r);
    report_put(sum, KEY_CYCLES_RUN, b->cycles_done);
    report_put(sum, KEY_W_CHANGE, b->w_change);
    report_put(sum, KEY_STEADY, b->steady);
    report_put(sum, KEY_PERIODIC, b->periodic);
    report_put(sum, KEY_RUNIN, b->travel - 2.0 * d->stroke * b->cycles_done);
    report_put(sum, KEY_RELAX_LEN, relax_len);
    report_put(sum, KEY_STEPS, (double)st->steps);
    report_put(sum, KEY_STEP_CUTS, st->cuts);
    if (d->ncycles > 0 && st->cmap.q0) {
        report_put(sum, KEY_CYCLE_DQ, b->state_change);
        report_put(sum, KEY_CYCLE_RHO, st->cmap.rho[0]);
        report_put(sum, KEY_CYCLE_ERR_EST, b->state_change / (1 - st->cmap.rho[0]));
    }
    if (st->cmap.acc) {
        report_put(sum, KEY_ACCEL_BETA, st->cmap.acc->beta);
        report_put(sum, KEY_ACCEL_STARTS, b->acc_starts);
        report_put(sum, KEY_ACCEL_FAILS, b->acc_fails);
        report_put(sum, KEY_ACCEL_RESTARTS, b->acc_restarts);
        report_put(sum, KEY_ACCEL_CAPPED, b->acc_capped);
        report_put(sum, KEY_ACCEL_DROPS, (double)st->cmap.acc->drops);
    }
    if (dstep > 0) {
        if (d->ncycles > 0) report_put(sum, KEY_CYCLE_DEFECT, b->defect);
        report_put(sum, KEY_ADAPT_REJECTS, (double)b->rejects);
        report_put(sum, KEY_DSTEP_MIN, ldexp(dstep, b->level_min));
        report_put(sum, KEY_DSTEP_MAX, ldexp(dstep, b->level_max));
    }
}

void report_put_error(report_sum *sum, const slide_error *e, const deck_t *d, double dstep,
                      int refines)
{
    report_put(sum, KEY_RTOL, d->rtol);
    report_put(sum, KEY_DSTEP, dstep);
    report_put(sum, KEY_STEP_REFINES, refines);
    if (d->ncycles == 0) return;
    report_put(sum, KEY_W_HAT_ERR, e->w_err);
    if (!isnan(e->cycles)) report_put(sum, KEY_W_ERR_CYCLES, e->cycles);
    if (deck_checks_step(d)) report_put(sum, KEY_W_ERR_STEP, e->step);
    report_put(sum, KEY_W_ERR_BALANCE, e->balance);
    if (deck_checks_mesh(d)) {
        report_put(sum, KEY_W_ERR_MESH, e->mesh);
        report_put(sum, KEY_W_ERR_GRADING, e->grading);
        report_put(sum, KEY_FT_STEADY_ERR, e->ft_err);
    }
    if (!isnan(e->cutoff)) report_put(sum, KEY_W_ERR_CUTOFF, e->cutoff);
    report_put(sum, KEY_L0_ERR, e->l0_err);
    report_put(sum, KEY_ACCURACY_MET, e->met);
}

void report_put_scene_error(report_sum *sum, const scene_error *e, const deck_t *d,
                            const model_t *m)
{
    report_put(sum, KEY_RTOL, d->rtol);
    if (!deck_checks_mesh(d)) return;
    report_put(sum, KEY_L_ERR, e->l_err);
    report_put(sum, KEY_DELTA_ERR, e->delta_err);
    if (d->approach) report_put(sum, KEY_PULLOFF_ERR, e->pull_err / m->r);
    report_put(sum, KEY_ACCURACY_MET, e->met);
}

void report_warn_static_end(const deck_t *d, const model_t *m, const sol_t *s, double pull)
{
    double l = sol_contact_length(s, m->adhesion);
    /* at a half-width of R/2 the parabola's gap is 7% below the circle's
     * (1% at 0.2 R): past it the results are no longer the cylinder's */
    if (0.5 * l > 0.5 * m->r)
        fprintf(stderr, "recip: warning: %s: the contact is %.4g eps long, %.2g R: beyond the "
                "small slopes of the model (its half-width is over R/2, where the parabola's "
                "gap is 7%% below the circle's; 1%% at 0.2 R): the results are the parabola's, "
                "not the cylinder's; a smaller load (or a larger R/EPS) stays within it\n",
                d->path, l, l / m->r);
    if (d->approach && l > 0)
        fprintf(stderr, "recip: warning: %s: APPROACH: the retraction ends at DMIN/EPS %g still "
                "in contact (%.4g eps long): its pull-off F_n/(E0* R) = %.6g is only a bound "
                "(the contact has not let go); set DMIN/EPS lower, e.g. %g\n", d->path, d->dmin,
                l, pull / m->r, d->dmin - 2 * (d->dmax - d->dmin));
}

void report_warn_scene_target(const deck_t *d, const model_t *m, const sol_t *s,
                              const scene_error *e)
{
    if (d->approach)
        fprintf(stderr, "recip: warning: the accuracy asked for (ACCURACY RTOL %g) is not met: "
                        "the pull-off's error is estimated at %.2g; what stopped it: %s\n",
                d->rtol, e->pull_err / m->r, e->why);
    else
        fprintf(stderr, "recip: warning: the accuracy asked for (ACCURACY RTOL %g) is not met: "
                        "L/eps = %.6g +- %.2g, delta/eps = %.6g +- %.2g; what stopped it: %s\n",
                d->rtol, sol_contact_length(s, m->adhesion), e->l_err, s->delta, e->delta_err,
                e->why);
}

int report_summary(const char *dir, const char *what, const report_sum *sum)
{
    out_t o;
    int k;
    if (out_open(&o, dir, "summary.dat")) return -1;
    fprintf(o.f, "# recip %s summary.dat: key value (units of doc/theory.md)\n",
            RECIP_VERSION);
    fprintf(o.f, "# %s\n", what);
    for (k = 0; k < REPORT_NKEY; k++) {
        if (!sum->set[k]) continue;
        if (report_keys[k].integer)
            fprintf(o.f, "%-14s %ld\n", report_keys[k].name, (long)sum->val[k]);
        else
            fprintf(o.f, "%-14s %.12g\n", report_keys[k].name, sum->val[k]);
    }
    return out_close(&o);
}

/* ---------------------------------------------------------------------- */
/* Tables                                                                  */

int report_profile(const model_t *m, const sol_t *s, const char *dir)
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

void report_approach_head(out_t *o)
{
    static const char *const lab[] = {
        "step step number, -", "phase +1 approach / -1 retraction, -",
        "delta/eps approach of the indenter, eps",
        "Fn_hat normal force F_n/(E0* R) (compressive +), -",
        "L/eps contact length, eps", "pmax/E0* largest pressure, E0*",
        "jump 1 where the step jumped (no nearby equilibrium), -",
        "iters Newton iterations of the step, -"};
    out_header(o, "displacement-controlled approach and retraction", 8, lab);
}

void report_approach_row(FILE *f, const model_t *m, const sol_t *s, int k,
                         int phase, double delta, int jumped)
{
    fprintf(f, "%6d %3d %16.9e %16.9e %16.9e %16.9e %2d %3d\n", k, phase,
            delta, s->fn / m->r, sol_contact_length(s, m->adhesion),
            sol_pmax(s), jumped, s->iters);
}

void report_history_head(out_t *o)
{
    static const char *const lab[] = {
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
    out_header(o, "one row per time step of the sliding", 13, lab);
}

/* F_t = -sum l_i p_i duy/dx (the paper's Eq. 3), central differences: a
 * column of the history, beside F_t' = -dU/dc that the books use. */
static double report_ft(const sol_t *s)
{
    double f = 0;
    int i;
    for (i = 1; i + 1 < s->ns; i++)
        f -= s->trib[i] * s->p[i] * (s->uy[i + 1] - s->uy[i - 1]) /
             (s->xs[i + 1] - s->xs[i - 1]);
    return f;
}

void report_history_row(FILE *f, const model_t *m, const run_state *st, double dir,
                        double len0)
{
    const sol_t *s = st->s;
    double ft = report_ft(s), ftp = st->ft_prime, fn = s->fn;
    double len = sol_contact_length(s, m->adhesion);
    fprintf(f, "%16.9e %16.9e %3.0f %16.9e %16.9e %16.9e %16.9e %16.9e "
               "%16.9e %16.9e %16.9e %3d %16.9e\n",
            st->sl.t, s->c / m->r, dir, s->delta, fn / m->r, ft / m->r,
            ftp / m->r, fn != 0 ? ft / fn : 0.0, len,
            len0 > 0 ? len / len0 : 0.0, ftp != 0 && fn != 0 ? ftp / fn : 0.0,
            s->iters, st->diss / (m->r));
}

void report_cycles_head(out_t *o)
{
    static const char *const lab[] = {
        "cycle cycle number after the run-in, -",
        "W_hat energy dissipated, -(closed integral of F_t' dc)/(E0* R l0), -",
        "W_hat_bulk the same from the bulk dissipation, -",
        "reldiff (W_hat_bulk - W_hat)/W_hat, -",
        "change relative change of W_hat from the previous cycle, -",
        "L0/eps contact length before the cycle's last reversal, eps",
        "dq state change over the cycle, max |q_end - q_start| / max |q_end|, q_k = u - "
        "w_k/dE_k the viscous displacement (nan: elastic), -",
        "accel pairs mixed into the cycle's start: 0 not accelerated (CYCLE ACCEL OFF), "
        "1 the plain map, 2.. Anderson, -"};
    out_header(o, "energy dissipated per reciprocating cycle", 8, lab);
}

void report_cycles_row(FILE *f, const slide_books *b)
{
    fprintf(f, "%4d %16.9e %16.9e %16.9e %16.9e %16.9e %16.9e %2d\n", b->cycle, b->w_hat,
            b->w_bulk, b->w_hat != 0 ? (b->w_bulk - b->w_hat) / b->w_hat : 0.0,
            b->w_change, b->len0, b->state_change, b->acc_used);
}

int report_snapshots(const model_t *m, const sol_t *s, const run_snap *snap, int n,
                     const char *dir)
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
        if (!snap[k].taken) continue;
        fprintf(o.f, "# block %d: t_hat after reversal %.9e, travel/eps %.9e, c/R %.9e\n",
                k, snap[k].t, snap[k].x, snap[k].c / m->r);
        for (i = 0; i < s->ns; i++)
            fprintf(o.f, "%16.9e %16.9e %16.9e\n", s->xs[i] / m->r,
                    (s->xs[i] - snap[k].c) / m->r,
                    snap[k].p[i] / (m->adhesion ? m->sigma_max : 1.0));
        fprintf(o.f, "\n\n");
    }
    return out_close(&o);
}

/* ---------------------------------------------------------------------- */
/* stderr                                                                  */

void report_result_static(const model_t *m, const sol_t *s, const char *dir)
{
    fprintf(stderr, "recip: result: at F_hat = %.6g: L/eps = %.6g, delta/eps = %.6g, "
            "pmax/E0* = %.6g (%s/summary.dat)\n", s->fn / m->r,
            sol_contact_length(s, m->adhesion), s->delta, sol_pmax(s), dir);
}

void report_result_approach(double pulloff_hat, double jump_in, double jump_out,
                            const char *dir)
{
    char in[64], out[64];
    if (isnan(jump_in)) snprintf(in, sizeof in, "no jump-in");
    else snprintf(in, sizeof in, "jump-in at delta/eps = %.6g", jump_in);
    if (isnan(jump_out)) snprintf(out, sizeof out, "no jump-out");
    else snprintf(out, sizeof out, "jump-out at delta/eps = %.6g", jump_out);
    fprintf(stderr, "recip: result: pull-off F_hat = %.6g; %s, %s (%s/summary.dat)\n",
            pulloff_hat, in, out, dir);
}

void report_result_slide(const deck_t *d, const slide_books *b, const slide_error *e,
                         const char *dir)
{
    char wtxt[128] = "no cycles (NCYCLES 0)";
    if (d->ncycles > 0)
        snprintf(wtxt, sizeof wtxt, "W_hat = %.6g +- %.2g (bulk %.6g)", b->w_hat, e->w_err,
                 b->w_bulk);
    fprintf(stderr, "recip: result: %s, L0/eps = %.6g, %d cycle%s run, %s "
            "(%s/summary.dat)\n", wtxt, b->len0, b->cycles_done,
            b->cycles_done == 1 ? "" : "s",
            d->ncycles == 0 ? "steady sliding only" :
            b->periodic ? "periodic" : "NOT periodic yet", dir);
}

void report_result_si(const report_sum *sum, const char *dir)
{
    /* what the line says of each SI key, in its order */
    static const struct { enum report_key k; const char *what, *unit; } said[] = {
        { KEY_W_SI, "W", "J/m a cycle" }, { KEY_W_ERR_SI, "+-", "J/m" },
        { KEY_FT_STEADY_SI, "F_t' (steady)", "N/m" }, { KEY_L0_SI, "L0", "m" },
        { KEY_PULLOFF_SI, "pull-off F_n", "N/m" }, { KEY_FN_SI, "F_n", "N/m" },
        { KEY_L_SI, "L", "m" }, { KEY_DELTA_SI, "delta", "m" }, { KEY_PMAX_SI, "pmax", "Pa" },
    };
    char line[512] = "";
    size_t len = 0;
    int i, sliding = sum->set[KEY_L0_SI];
    for (i = 0; i < (int)(sizeof said / sizeof said[0]); i++) {
        enum report_key k = said[i].k;
        int a;
        if (!sum->set[k] || (sliding && (k == KEY_FN_SI || k == KEY_L_SI || k == KEY_DELTA_SI)))
            continue;              /* sliding: the end state is not the result */
        if (k == KEY_W_ERR_SI)
            a = snprintf(line + len, sizeof line - len, " +- %.3g %s", sum->val[k], said[i].unit);
        else
            a = snprintf(line + len, sizeof line - len, "%s%s = %.6g %s", len ? ", " : "",
                         said[i].what, sum->val[k], said[i].unit);
        if (a < 0 || (size_t)a >= sizeof line - len) break;
        len += (size_t)a;
    }
    if (len)
        fprintf(stderr, "recip: result in SI units: %s (%s/summary.dat)\n", line, dir);
}

void report_jump(const model_t *m, int phase, double delta, double f0, double f1)
{
    fprintf(stderr, "recip: jump-%s at delta/eps = %.4g: F_n/(E0* R) %.5g -> %.5g\n",
            phase > 0 ? "in" : "out", delta, f0 / m->r, f1 / m->r);
}

void report_cycle(const slide_books *b)
{
    if (isnan(b->w_change))     /* no cycle before to compare */
        fprintf(stderr, "recip: cycle %d: W_hat = %.6g (bulk %.6g), change - "
                        "(first cycle)\n", b->cycle, b->w_hat, b->w_bulk);
    else
        fprintf(stderr, "recip: cycle %d: W_hat = %.6g (bulk %.6g), change %.3g%s\n",
                b->cycle, b->w_hat, b->w_bulk, b->w_change,
                b->acc_used > 1 ? " (accelerated start)" : "");
}

void report_clock_start(report_clock *ck, long steps)
{
    ck->t0 = ck->tlast = out_clock(0);
    ck->steps0 = steps;
}

void report_progress(report_clock *ck, const char *phase, double done, double total,
                     long steps, int iters, int force)
{
    double t = out_clock(0), rate, left;
    if (!force && t - ck->tlast < 1.0) return;
    rate = (double)(steps - ck->steps0) / fmax(t - ck->t0, 1e-9);
    left = done > 0 ? (t - ck->t0) * (total - done) / done : 0;
    if (done > total * (1 + 1e-9))   /* the accuracy target refined the step: more travel */
        fprintf(stderr, "recip: %s: travel %.4g eps (more than the %.4g planned), "
                        "%.1f steps/s, %d Newton iterations\n",
                phase, done, total, rate, iters);
    else
        fprintf(stderr, "recip: %s: travel %.4g of %.4g eps, %.1f steps/s, "
                        "about %.0f s left, %d Newton iterations\n",
                phase, done, total, rate, left, iters);
    ck->tlast = t;
}

void report_load_progress(report_clock *ck, const char *phase, double f, double target,
                          double len, double delta)
{
    double t = out_clock(0);
    char to[48] = "";
    if (t - ck->tlast < REPORT_LOAD_EVERY) return;
    if (!isnan(target)) snprintf(to, sizeof to, " (to %.4g)", target);
    fprintf(stderr, "recip: load: %s: F_hat %.4g%s, contact %.4g eps, delta/eps %.4g, "
                    "%.0f s\n", phase, f, to, len, delta, t - ck->t0);
    ck->tlast = t;
}

/* Warnings for a deck that runs but whose answer will be poor, each naming
 * the card and field to change (doc/output.md, stderr).  The thresholds
 * are measured in doc/verification.md (sec. 3, mesh convergence; sec. 6,
 * the warnings). */
void report_warn_deck(const deck_t *d, const model_t *m)
{
    double hauto = model_h_auto(m), l = 2 * m->a_est;
    /* twice the bound: one element per cohesive zone, where lattice
     * trapping sets in */
    if (m->adhesion && d->h > 2 * hauto)
        fprintf(stderr, "recip: warning: %s: MESH H/EPS %g is %.3g times the automatic "
                "size %.4g eps for this adhesion (eps/3, half the cohesive zone, a/32): "
                "expect errors above 1%% in L and the pull-off; set MESH H/EPS to at "
                "most %.4g, or 0 for the automatic size\n", d->path, d->h, d->h / hauto,
                hauto, hauto);
    if (!d->sliding) return;
    /* half the contact: shorter, the pressure cannot invert at a reversal */
    if (d->stroke < 0.5 * l) {
        deck_scales u;
        char si[96] = "";
        if (d->si_has_stroke && deck_si_scales(d, &u))   /* the field the deck typed */
            snprintf(si, sizeof si, " (MOTION STROKE %g m: at least %.3g m)", d->si_stroke,
                     l * u.eps);
        fprintf(stderr, "recip: warning: %s: SLIDING STROKE/EPS %g is shorter than half "
                "the contact length (about %.3g eps): the pressure cannot invert at a "
                "reversal and W_hat may even come out negative; set SLIDING STROKE/EPS "
                "to at least %.3g%s\n", d->path, d->stroke, l, l, si);
    }
    /* with the cycle map accelerated (CYCLE ACCEL, the default) the cycles
     * needed do not grow with lambda/stroke: only the plain map warns */
    if (m->relax_len > d->stroke && d->ncycles > 0 && d->cyc_accel == DECK_ACC_OFF) {
        /* the cycle map contracts by about exp(-2 stroke / lambda) a cycle */
        double q = exp(-2 * d->stroke / m->relax_len);
        double wtol = d->wtol > 0 ? d->wtol : accuracy_wtol(d->rtol);
        double n = ceil(log(fmax(wtol, 1e-12)) / log(q));
        fprintf(stderr, "recip: warning: %s: SLIDING STROKE/EPS %g is shorter than the "
                "relaxation length V tau Einf/E0 = %.4g eps: each cycle removes only "
                "%.2g of the start-up transient, so about %.0f cycles are needed to settle "
                "to WTOL %g (NCYCLES is %d); raise SLIDING NCYCLES, lengthen STROKE/EPS, or "
                "accelerate the cycles (CYCLE ACCEL ANDERSON)\n",
                d->path, d->stroke, m->relax_len, 1 - q, n, wtol, d->ncycles);
    }
    /* under ADAPT BALANCE the legs' steps shorten where they must */
    if (d->sstep > 0 && m->relax_len > 0 && d->sstep > m->relax_len && !d->adapt)
        fprintf(stderr, "recip: warning: %s: SLIDING DSTEP/EPS %g is longer than the "
                "relaxation length V tau Einf/E0 = %.4g eps: a step outlasts the "
                "material's memory; set SLIDING DSTEP/EPS to at most %.3g, or 0 for "
                "one element, or let ADAPT BALANCE shorten the steps\n", d->path, d->sstep,
                m->relax_len, m->relax_len);
}

void report_warn_unsteady(const deck_t *d, const slide_books *b, double relax_len)
{
    fprintf(stderr, "recip: warning: %s: steady sliding not reached after a run-in "
                    "of %g eps (relaxation length %g eps; summary key steady 0): "
                    "L0 and Ft_steady are not the steady values; raise RUNIN "
                    "TRAVEL/EPS to %.4g or more (twice this run-in, and at least 3 "
                    "relaxation lengths), or MODE "
                    "FULL to run it whole, or MODE STEADY to find it without travel "
                    "(adhesive contact)\n", d->path, b->travel, relax_len,
            fmax(3 * relax_len, 2 * b->travel));
}

void report_warn_ncycles(const deck_t *d, const slide_books *b, double err_est, double ctol,
                         double wtol)
{
    char why[256] = "";
    size_t n = 0;
    if (!isnan(err_est) && err_est > ctol)
        n += (size_t)snprintf(why + n, sizeof why - n, "cycle_err_est %.3g above CYCLE TOL %g",
                              err_est, ctol);
    if (n < sizeof why && isnan(b->w_change))
        snprintf(why + n, sizeof why - n, "%sW_change unknown after one cycle", n ? ", " : "");
    else if (n < sizeof why && fabs(b->w_change) > wtol)
        snprintf(why + n, sizeof why - n, "%sW_change %.3g above WTOL %g", n ? ", " : "",
                 b->w_change, wtol);
    if (!why[0]) return;
    fprintf(stderr, "recip: warning: %s: the cycles stopped at SLIDING NCYCLES %d before they "
                    "settled (%s): W_hat %.6g is not yet the periodic value; raise NCYCLES "
                    "(--restart with a larger NCYCLES goes on from this run's last cycle)\n",
            d->path, d->ncycles, why, b->w_hat);
}

void report_warn_target(const deck_t *d, const slide_books *b, const slide_error *e)
{
    fprintf(stderr, "recip: warning: %s: the accuracy asked for is not met: W_hat = %.6g +- %.2g "
                    "(%.2g of it, ACCURACY RTOL %g), L0/eps +- %.2g; what stopped it: %s\n",
            d->path, b->w_hat, e->w_err, b->w_hat != 0 ? e->w_err / fabs(b->w_hat) : 0.0,
            d->rtol, e->l0_err, e->why[0] ? e->why : "the estimate is over the target");
}

void report_warn_imbalance(const deck_t *d, const slide_books *b)
{
    fprintf(stderr, "recip: note: %s: the cycle has settled but its work and its bulk "
                    "dissipation differ by %.2g of W_hat: the step's (and the mesh's) error, "
                    "which W_hat_err measures, not too few cycles\n", d->path,
            b->w_hat != 0 ? (b->w_bulk - b->w_hat) / fabs(b->w_hat) : 0.0);
}
