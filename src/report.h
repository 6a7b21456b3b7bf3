/* report.h -- what a run writes for its reader: the tables (profile.dat,
 * approach.dat, history.dat, cycles.dat, snapshots.dat, summary.dat) and
 * its lines on stderr (progress, jumps, cycles, the result line, the
 * warnings about a deck), doc/output.md.  The drivers (run_ctx.h) compute
 * and decide; report formats, so the wording of every table and line is
 * here.
 *
 * Tables go through out.h (written whole or not at all); a writer that
 * fails returns -1 with out_error() saying which file and why.
 */
#ifndef RECIP_REPORT_H
#define RECIP_REPORT_H

#include <stdio.h>

#include "deck.h"
#include "model.h"
#include "newton.h"
#include "out.h"
#include "sol.h"
#include "state.h"
#include "surf.h"

/* ---- summary.dat ---- */

/* The keys of summary.dat (doc/interface.md: only ever added to), in the
 * order a summary lists them. */
enum report_key {
    KEY_FN_HAT, KEY_DELTA, KEY_L, KEY_PMAX, KEY_NEWTON_ITERS,
    KEY_PULLOFF, KEY_JUMP_IN, KEY_JUMP_OUT,
    KEY_W_HAT, KEY_W_HAT_BULK, KEY_L0, KEY_FT_STEADY, KEY_CYCLES_RUN,
    KEY_W_CHANGE, KEY_STEADY, KEY_PERIODIC, KEY_RUNIN, KEY_RELAX_LEN,
    KEY_STEPS, KEY_STEP_CUTS,
    KEY_DENSE_LU, KEY_GMRES_SOLVES, KEY_GMRES_ITERS, KEY_H, KEY_UNKNOWNS,
    KEY_G_COLUMNS, KEY_G_CACHED,
    KEY_CYCLE_DQ, KEY_CYCLE_RHO, KEY_CYCLE_ERR_EST,
    KEY_ACCEL_BETA, KEY_ACCEL_STARTS, KEY_ACCEL_FAILS, KEY_ACCEL_RESTARTS,
    KEY_ACCEL_CAPPED, KEY_ACCEL_DROPS,
    KEY_CYCLE_DEFECT, KEY_ADAPT_REJECTS, KEY_DSTEP_MIN, KEY_DSTEP_MAX,
    KEY_W_HAT_ERR, KEY_W_HAT_CHECK, KEY_W_HAT_MESH,
    /* a deck in physical units: the main results in SI (report_put_si) */
    KEY_FN_SI, KEY_DELTA_SI, KEY_L_SI, KEY_PMAX_SI, KEY_PULLOFF_SI,
    KEY_JUMP_IN_SI, KEY_JUMP_OUT_SI, KEY_W_SI, KEY_W_BULK_SI, KEY_W_ERR_SI,
    KEY_L0_SI, KEY_FT_STEADY_SI,
    KEY_W_HAT_GRADING, KEY_W_ERR_CYCLES, KEY_W_ERR_STEP, KEY_W_ERR_BALANCE, KEY_W_ERR_MESH,
    KEY_W_ERR_GRADING, KEY_W_ERR_CUTOFF, KEY_L0_ERR, KEY_FT_STEADY_ERR, KEY_DSTEP,
    KEY_STEP_REFINES, KEY_RTOL, KEY_ACCURACY_MET, KEY_L_ERR, KEY_DELTA_ERR, KEY_PULLOFF_ERR,
    REPORT_NKEY
};

typedef struct {
    const char *name;     /* as in summary.dat */
    int integer;          /* a count or a flag: written as an integer */
    const char *meaning;  /* "meaning, unit": sweep.dat's column label */
} report_keydef;

/* Every key, indexed by enum report_key: the one list of their names. */
extern const report_keydef report_keys[REPORT_NKEY];

/* The values of one summary: those set are written. */
typedef struct {
    double val[REPORT_NKEY];
    unsigned char set[REPORT_NKEY];
} report_sum;

/* sum[key] = v. */
void report_put(report_sum *sum, enum report_key key, double v);

/* The keys of the state at the end: F_n, delta, L, pmax. */
void report_put_state(report_sum *sum, const model_t *m, const sol_t *s);

/* The mesh and the solver counters of the run (sf: NULL on FULL). */
void report_put_solver(report_sum *sum, const model_t *m, const newton_work *w,
                       const surf_t *sf);

/* The keys of a sliding run of deck d from its state, relax_len the
 * relaxation length (eps), dstep the legs' base step under ADAPT BALANCE
 * (eps; 0: the legs were not controlled, no step-control keys). */
void report_put_slide(report_sum *sum, const run_state *st, const model_t *m,
                      const deck_t *d, double relax_len, double dstep);

/* The keys of a sliding run's error estimate e (W_hat_err and its parts,
 * L0_eps_err, Ft_hat_steady_err, accuracy_met), its legs' final step
 * dstep (eps) and the step's halvings. */
void report_put_error(report_sum *sum, const slide_error *e, const deck_t *d, double dstep,
                      int refines);

/* The keys of a LOAD's or an APPROACH's error estimate e (CYCLE CHECK not
 * OFF): L_eps_err, delta_eps_err, pulloff_Fn_hat_err (APPROACH),
 * accuracy_met (a LOAD's L and delta, an APPROACH's pull-off); rtol
 * always.  m gives R. */
void report_put_scene_error(report_sum *sum, const scene_error *e, const deck_t *d,
                            const model_t *m);

/* Warnings on a LOAD's or an APPROACH's end state s: a contact that
 * leaves the small-slope range of the parabolic profile (half-width over R
 * above 0.2: the parabola then differs from the circle by more than 1%),
 * and an APPROACH whose retraction ends still in contact (its pull-off
 * only a bound). */
void report_warn_static_end(const deck_t *d, const model_t *m, const sol_t *s, double pull);

/* A LOAD's or an APPROACH's estimate e is over the accuracy asked for. */
void report_warn_scene_target(const deck_t *d, const model_t *m, const sol_t *s,
                              const scene_error *e);

/* A deck d in physical units (SOLID and CYLINDER): each key of sum that
 * has an SI counterpart (Fn_hat: Fn_N_m, L_eps: L_m, W_hat: W_J_m, ...)
 * gets it, from the scales of d.  Nothing for another deck.  After the
 * other report_put_* of a run, before report_summary. */
void report_put_si(report_sum *sum, const deck_t *d);

/* Write DIR/summary.dat: a header naming the run (what), then the keys set,
 * in table order.  0 or -1. */
int report_summary(const char *dir, const char *what, const report_sum *sum);

/* ---- tables ---- */

/* DIR/profile.dat: the surface of s.  0 or -1. */
int report_profile(const model_t *m, const sol_t *s, const char *dir);

/* The header of approach.dat, and the row of step k of phase +1
 * (approach) or -1 (retraction) to approach delta, the state s; jumped 1
 * where the step jumped. */
void report_approach_head(out_t *o);
void report_approach_row(FILE *f, const model_t *m, const sol_t *s, int k,
                         int phase, double delta, int jumped);

/* The header of history.dat, and the row of the state after a step of a
 * leg of direction dir (+1 in the run-in), len0 the contact length before
 * the last reversal (0 in the run-in). */
void report_history_head(out_t *o);
void report_history_row(FILE *f, const model_t *m, const run_state *st, double dir,
                        double len0);

/* The header of cycles.dat, and the row of the cycle just closed. */
void report_cycles_head(out_t *o);
void report_cycles_row(FILE *f, const slide_books *b);

/* DIR/snapshots.dat: the snapshots taken, one gnuplot block each.  0 or -1. */
int report_snapshots(const model_t *m, const sol_t *s, const run_snap *snap, int n,
                     const char *dir);

/* ---- stderr ---- */

/* The result lines (not with -q): the numbers of summary.dat that say
 * what the run found. */
void report_result_static(const model_t *m, const sol_t *s, const char *dir);
void report_result_approach(double pulloff_hat, double jump_in, double jump_out,
                            const char *dir);
void report_result_slide(const deck_t *d, const slide_books *b, const slide_error *e,
                         const char *dir);

/* The result line in SI units of a deck in physical units (not with -q):
 * the SI keys of sum (report_put_si); nothing when sum has none. */
void report_result_si(const report_sum *sum, const char *dir);

/* An APPROACH step that jumped: from force f0 to the state's (per length). */
void report_jump(const model_t *m, int phase, double delta, double f0, double f1);

/* The line of the cycle just closed. */
void report_cycle(const slide_books *b);

/* Progress of a sliding run, at most once a second (force: now). */
typedef struct {
    double t0, tlast;     /* when it started, and the last line */
    long steps0;          /* steps taken when it started */
} report_clock;

void report_clock_start(report_clock *ck, long steps);
void report_progress(report_clock *ck, const char *phase, double done, double total,
                     long steps, int iters, int force);

/* Progress of a load (the engagement, the jumps, the force ramp: no
 * travel to count), from its start ck: at most one line every
 * REPORT_LOAD_EVERY seconds, the first once it has run that long (a load
 * of a few seconds prints none).  f and target are F/(E0* R) (target NAN:
 * none, under displacement control). */
#define REPORT_LOAD_EVERY 10.0
void report_load_progress(report_clock *ck, const char *phase, double f, double target,
                          double len, double delta);

/* Warnings (with -q too: they are about the answer), each after the
 * deck's path (a sweep task's names the task): a deck whose answer will
 * be poor, each naming the card and field to change. */
void report_warn_deck(const deck_t *d, const model_t *m);
/* The run-in ended before steady sliding. */
void report_warn_unsteady(const deck_t *d, const slide_books *b, double relax_len);
/* NCYCLES stopped the cycles while the state's estimated error err_est
 * (nan: none, an elastic run) was above CYCLE TOL ctol, or W_change above
 * WTOL wtol (or unknown: one cycle); nothing when neither. */
void report_warn_ncycles(const deck_t *d, const slide_books *b, double err_est, double ctol,
                         double wtol);

/* The estimate e is over the accuracy asked for, rtol: by how much, and
 * what stopped it. */
void report_warn_target(const deck_t *d, const slide_books *b, const slide_error *e);

/* A settled cycle whose work and bulk dissipation disagree by more than
 * 1%: the step's error, not too few cycles. */
void report_warn_imbalance(const deck_t *d, const slide_books *b);


#endif
