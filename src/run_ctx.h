/* run_ctx.h -- private to the driver: the context of one run, and what
 * the driver's files call of each other.  The driver is run.c (the
 * context, the dispatch, the signals, the field files), equil.c
 * (equilibrium), step.c (the time step), static.c and approach.c (the
 * LOAD and APPROACH scenes), and slide.c with leg.c, cycle.c and
 * estimate.c (the SLIDING scene: its steps, its legs, the cycle map, the
 * error estimate), resume.c (its periodic checkpoints and its end kept
 * for more cycles).  Nothing else includes this header: the rest of the
 * code sees run.h.  Every routine here prints its own errors (the solvers
 * do not) and returns an exit status (run.h) or a newton.h status, as
 * its comment says.
 */
#ifndef RECIP_RUN_CTX_H
#define RECIP_RUN_CTX_H

#include "deck.h"
#include "model.h"
#include "newton.h"
#include "path.h"
#include "report.h"
#include "run.h"
#include "sol.h"
#include "state.h"
#include "surf.h"

/* The energy books and counters of the time steps, kept to go back to. */
typedef struct {
    double ft_prime, diss, work_ft, work_bulk;
    long steps;
    int cuts;
} step_books;

/* The state of a run between two time steps, kept to go back to: the
 * solution, the history packed as at a reversal, the predictor's memory,
 * the books (step_keep_save, step_keep_restore). */
typedef struct {
    sol_t *s;
    double *x;            /* [nfull] (step_pack_save) */
    double *pred_u;       /* [nh] */
    run_pred pred;
    step_books books;
} step_keep;

/* The machinery of one run, and its state.  run_ctx_init allocates every
 * object here (and the arrays the run_state points to) once, before the
 * first step; run_ctx_free frees them all. */
typedef struct {
    model_t *m;
    const deck_t *d;
    surf_t *sf;           /* SURFACE path: the compliance cache */
    const path_ops *path; /* SURFACE or FULL, chosen once (path.h) */
    int quiet;
    int companion;        /* a run of the error estimate's (its warnings are the run's) */
    report_clock load_clock; /* equil_load's progress lines (report_load_progress) */
    double e;             /* modulus of the current solve */
    double *history_term; /* [nh] h of the current step (visco_history; NULL: elastic) */
    double *fsurf;        /* [ns] surface nodal forces of the state */
    double *scratch;      /* [ndof] visco_dissipation's workspace */
    sol_t *step_start;    /* the state at the start of the step under way */
    sol_t *solve_start;   /* equil_disp_step's: the state before its last solve */
    int jumped;           /* a step since the flag was cleared jumped */
    int sliding;          /* sliding has begun: a step is not stopped halfway
                             (a bisected step stopped between its halves would
                             leave the checkpoint between two positions) */
    /* the cycle map's workspaces (sliding, CYCLE ACCEL on) */
    double *cyc_resid;    /* [nx] q_end - q_start of the last cycle: the residual */
    double *cyc_next;     /* [nfull] the next start, mixed */
    double *cyc_end;      /* [nfull] the state at the cycle's end, to go back to */
    sol_t *cyc_end_sol;   /*   its solution */
    step_keep undo;       /* ADAPT BALANCE: the state before a step, to take
                             it again halved */
    double pulloff;       /* APPROACH: the most tensile force of the retraction */
    double tail;          /* the LJ tail's force the solves of a time step use */
    int tail_fixed;       /*   (set by step_take for its solves) */
    double tail_used;     /* the tail the last force-controlled solve used */
    int jumped_now;       /* the time step's solve under way jumped */
    int ncycles;          /* the cycles at most: NCYCLES, but see need_steady */
    int need_steady;      /* a one-cycle companion (estimate_mesh): without
                             steady sliding found, ncycles_full cycles instead */
    int ncycles_full;     /*   the deck's NCYCLES, which the companion then runs */
    run_state st;         /* all that a restart needs */
} run_ctx;

/* A sliding run under way: the scene's fixed numbers, computed once, and
 * where it writes.  Each of the sliding's steps (slide.c, leg.c, cycle.c,
 * estimate.c) returns an exit status (RUN_OK: go on), having said why
 * when it is not RUN_OK. */
typedef struct {
    run_ctx *r;
    const char *dir;
    int force_ctl;        /* at the LOAD (1), or at a fixed approach */
    double target;        /* the LOAD per length */
    double v;             /* V_hat */
    double stroke;        /* l0, eps */
    double dx;            /* the travel of a step at speed V, eps (sl.dstep) */
    double wtol;          /* WTOL, or the accuracy target's */
    double ctol;          /* CYCLE TOL, or the accuracy target's */
    int can_refine;       /* the step control may halve the step (CYCLE CHECK
                             AUTO, DSTEP automatic, no ADAPT, viscoelastic) */
    double relax_len;     /* V T, T the slowest arm's retardation time, eps */
    double runin_max;     /* the run-in's longest travel, eps */
    double window;        /* the run-in's steadiness is judged over it, eps */
    int nleg;             /* steps a leg */
    double total;         /* the travel the progress lines count towards */
    report_clock clock;
    char msg[NEWTON_MSG]; /* why the last step failed */
    /* to go back to the plain map when a cycle from an accelerated start
     * fails (not across a restart: can_roll 0) */
    int can_roll;         /* this cycle began from an accelerated start */
    slide_books books_back;
    step_books steps_back;
    long hist_back;
    int checking;         /* CYCLE CHECK STEP: the check cycle is under way */
    long raise_base;      /* st.steps when this process's sliding began
                             (run_test_raise) */
    double ckpt_last;     /* the wall clock and the step count of the last */
    long ckpt_step;       /*   periodic checkpoint (0: none yet; resume.c) */
} slide_run;

/* Internal to the cycle driver: a cycle from an accelerated start failed
 * and the state went back to the plain map's; the cycle begins again. */
#define SLIDE_ROLLED (-1)

/* ---- run.c ---- */

/* A signal asked the run to stop (SIGTERM, SIGINT: run_signals). */
int run_stop_requested(void);

/* RECIP_TEST_RAISE's raise at the end of a sliding step: base is the
 * step count this process's sliding began (or resumed) at, steps the
 * count now. */
void run_test_raise(long base, long steps);

/* RECIP_TEST_FAIL's failure: 1 (once) when the sliding's time step about
 * to be taken, step, is the one named, else 0. */
int run_test_fail(long step);

/* Free everything run_ctx_init (and the sliding driver) allocated. */
void run_ctx_free(run_ctx *r);

/* The scene of deck d, its path, its solver workspace and its state at
 * rest.  0, or -1 having said why (run_ctx_free frees what was made). */
int run_ctx_init(run_ctx *r, const deck_t *d, int quiet);

/* "DECK: cannot write the tables into DIR: why"; RUN_NUMFAIL. */
int run_cannot_write(const run_ctx *r, const char *dir);

/* DIR/field-NNNNNN.vtk of step number step at time t when OUTPUT VTK
 * asks for it.  0, or -1 having said why. */
int run_vtk(run_ctx *r, const char *dir, long step, double t);

/* ---- equil.c ---- */

/* One equilibrium solve on the chosen path from the state in hand: force
 * control at target (force_ctl 1) or at the approach s->delta, prox the
 * proximal weight (0: a plain Newton).  A newton.h status. */
int equil_solve(run_ctx *r, int force_ctl, double target, double prox, char *msg);

/* A displacement-controlled step to approach delta, through a jump if
 * the stable branch ends (*jumped set).  A newton.h status. */
int equil_disp_step(run_ctx *r, double delta, int *jumped, char *msg);

/* A force-controlled step at target that every cut failed (msg: why),
 * taken again through a jump from the state in hand.  A newton.h status;
 * on failure msg as it came. */
int equil_force_jump(run_ctx *r, double target, char *msg);

/* The indenter, its axis where s has it, brought to its load on the
 * relaxed substrate: force control to target, or (force_ctl 0) the
 * SLIDING card's DELTA/EPS.  A newton.h status. */
int equil_load(run_ctx *r, int force_ctl, double target, char *msg);

/* ---- step.c ---- */

/* r->fsurf = the surface nodal forces -l p of the state. */
void step_forces(run_ctx *r);

/* The state just solved is the start of the history (relaxed substrate). */
void step_history_start(run_ctx *r);

/* One time step of length dt moving the axis to c1 (and, under
 * displacement control, the approach to d1), bisected on failure at most
 * NCUT - depth times.  A newton.h status. */
int step_take(run_ctx *r, double c1, double d1, double dt, int force_ctl,
              double target, int depth, char *msg);

/* The energy stored in the state: the substrate's and the interface's. */
double step_energy(run_ctx *r);

/* The length of the packed state of run r. */
int step_pack_len(run_ctx *r);

/* The state of run r into buf [step_pack_len], as at a reversal: the
 * history's packed state, then uy, the FULL path's u, delta. */
void step_pack_save(run_ctx *r, double *buf);

/* The state of run r back from buf, as step_pack_save packed it. */
void step_pack_restore(run_ctx *r, const double *buf);

/* The time steps' books of st into b. */
void step_books_save(const run_state *st, step_books *b);

/* The time steps' books of st back from b. */
void step_books_restore(run_state *st, const step_books *b);

/* The buffers of k for the state of run r.  0, or -1 out of memory
 * (step_keep_free frees what was made). */
int step_keep_alloc(run_ctx *r, step_keep *k);

/* Free the buffers of k. */
void step_keep_free(step_keep *k);

/* The state of the run into k. */
void step_keep_save(run_ctx *r, step_keep *k);

/* The state of the run back from k, as step_keep_save kept it. */
void step_keep_restore(run_ctx *r, const step_keep *k);

/* ---- static.c ---- */

/* The LOAD scene into dir.  An exit status. */
int static_scene(run_ctx *r, const char *dir);

/* ---- approach.c ---- */

/* The APPROACH scene into dir.  An exit status. */
int approach_scene(run_ctx *r, const char *dir);

/* ---- cycle.c ---- */

/* The cycle map's workspaces, once before the first step.  0, or -1 out
 * of memory. */
int cycle_alloc(slide_run *sr);

/* At a cycle's end: its state change into the books, q_end - q_start
 * into r->cyc_resid. */
void cycle_change(run_ctx *r);

/* A step of a cycle from an accelerated start failed: back to the plain
 * map's state at the cycle's start.  SLIDE_ROLLED, or RUN_NUMFAIL. */
int cycle_rollback(slide_run *sr);

/* After a cycle that does not end the run: the next cycle's start. */
void cycle_next(slide_run *sr);

/* ---- slide.c ---- */

/* A step failed after NCUT bisections: the checkpoint, the message.
 * RUN_NUMFAIL. */
int slide_step_failed(slide_run *sr);

/* A signal arrived: the checkpoint.  RUN_INTERRUPTED. */
int slide_interrupted(slide_run *sr);

/* The SLIDING scene into dir (restart: from DIR/checkpoint).  An exit
 * status. */
int slide_scene(run_ctx *r, const char *dir, int restart);

/* ---- leg.c ---- */

/* The legs' steps are under ADAPT BALANCE. */
int leg_adaptive(const slide_run *sr);

/* One leg of a cycle from where it stands.  RUN_OK, SLIDE_ROLLED or an
 * exit status. */
int leg_run(slide_run *sr);

/* ---- resume.c ---- */

/* After a sliding step that the tables hold (not the check cycle's): a
 * checkpoint when RECIP_CHECKPOINT_EVERY seconds of wall time (default
 * 600; 0: every step; "N steps": every N time steps; off: none) have
 * passed since this process's sliding began or its last periodic
 * checkpoint, written as a signal's is (a failure is a warning, once);
 * then the test aid's raise (run_test_raise). */
void resume_step_done(slide_run *sr);

/* After the cycles (before the error estimate's runs): when NCYCLES
 * stopped them, a warning if a viscoelastic run's had not settled
 * (report_warn_ncycles) and the state into DIR/checkpoint.end, so that
 * --restart with a larger NCYCLES goes on from it (a failure is a
 * warning); when they settled, no such file.  Not for a companion of
 * CYCLE CHECK MESH. */
void resume_cycles_done(slide_run *sr);

/* After a --restart loaded DIR/checkpoint.end (a finished run, and a deck
 * with more NCYCLES): the cycles open again as if NCYCLES had been larger
 * all along, the next cycle's start made as slide_close_cycle would have
 * (the cycle map's residual, the accelerated start).  Nothing for a
 * checkpoint of a run under way. */
void resume_reopen(slide_run *sr);

/* ---- estimate.c ---- */

/* CYCLE CHECK STEP: W_hat of one cycle more at twice the step into
 * sl.w_check (W_hat_bulk and L0 into wb_check, l0_check).  RUN_OK, or
 * RUN_NUMFAIL out of memory. */
int estimate_step(slide_run *sr);

/* The step's part of W_hat's error estimate (with the balance's), from
 * the cycles at this step and sl.w_check; nan when there is no check. */
double estimate_step_part(const slide_books *b);

/* The step's order the estimate takes: ACCURACY_P_STEP, or what the three
 * steps of a step halved twice show (within ACCURACY_P_STEP and
 * ACCURACY_P_STEP_MAX). */
double estimate_step_order(const slide_books *b);

/* CYCLE CHECK MESH: the companions on coarser meshes: their W_hat, L0
 * and Ft_steady into sl.w_mesh, ... and sl.w_grading, ...  RUN_OK, or
 * RUN_NUMFAIL when a folder cannot be written. */
int estimate_mesh(slide_run *sr);

/* The error estimate of the run's W_hat, L0 and Ft_steady from its books
 * into e (doc/theory.md sec. 11): the parts, their sums, whether each is
 * within RTOL and, if not, what kept it from it. */
void estimate_error(const slide_run *sr, slide_error *e);

/* LOAD and APPROACH under CYCLE CHECK MESH, BOTH or AUTO (the default):
 * the scene again on coarser meshes (and for APPROACH at twice the
 * increment) into DIR/check-*, and the errors of L, delta and the pull-off
 * into e (doc/theory.md sec. 11). */
void estimate_static(run_ctx *r, const char *dir, scene_error *e);

#endif
