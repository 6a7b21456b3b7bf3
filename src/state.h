/* state.h -- what a run carries from one time step to the next: the
 * solution, the history, the solver's memory, the energy books and the
 * sliding's bookkeeping, in one run_state.
 *
 * A checkpoint saves a run_state whole and nothing else (ckpt.h), so a
 * restarted run repeats the uninterrupted one bit for bit; the report
 * writers read it (report.h).  A field added here is added to ckpt.c's
 * list too, and bumps its format.  The driver (run_ctx.h) owns every
 * object a run_state points to: it allocates them once, before the first
 * step, and frees them (run_ctx_free).
 */
#ifndef RECIP_STATE_H
#define RECIP_STATE_H

#include "accel.h"
#include "newton.h"
#include "out.h"
#include "sol.h"
#include "visco.h"

/* Where a sliding run is: the run-in, the reciprocating cycles, or done. */
enum slide_phase { SLIDE_RUNIN = 1, SLIDE_CYCLES = 2, SLIDE_DONE = 3 };

/* The sliding's bookkeeping: plain numbers (doc/theory.md sec. 7). */
typedef struct {
    int phase;            /* enum slide_phase */
    double t;             /* time since sliding began, tau */
    double travel;        /* distance slid, eps */
    long runin_steps;     /* run-in steps taken: the ring buffers' clock */
    int steady;           /* the run-in reached steady sliding */
    double ft_steady;     /* F_t' at the end of the run-in */
    double len0;          /* contact length before the last reversal (at
                             the end of the run-in before the first), eps */
    int cycle;            /* the cycle under way, from 1 */
    int leg;              /* 0: the stroke towards -x, 1: back towards +x */
    int leg_step;         /* the leg's next step, 1..nleg; 0 before the
                             leg began, nleg + 1 once it is done */
    double dir;           /* the leg's direction of motion, -1 or +1 */
    double c_cycle;       /* the axis where the cycle began, eps */
    double c_leg;         /* the axis where the leg began, eps */
    double t_reversal;    /* the time the leg began (its reversal) */
    double work_cycle0;   /* work_ft and work_bulk (run_state) when the */
    double bulk_cycle0;   /*   cycle began */
    double w_hat;         /* W_hat of the last cycle closed */
    double w_bulk;        /* the same from the bulk dissipation */
    double w_prev;        /* W_hat of the cycle before it (nan: none) */
    double w_first;       /* W_hat of the first cycle (nan: none yet): CYCLE
                             CHECK MESH compares the companion's with it */
    double l0_first;      /* L0 of the first cycle (the same) */
    double w_change;      /* W_hat's relative change (nan after one cycle) */
    int cycles_done;      /* cycles closed */
    int periodic;         /* the last cycle balanced its bulk dissipation */
    /* the cycle map (doc/theory.md sec. 7, the cycle map): its residual
     * f = q_end - q_start over a cycle (accel.h) */
    double state_change;  /* the last cycle's, max |f| / max |q_end| over the
                             surface nodes (cycles.dat's dq; nan: elastic) */
    double resid_norm;    /* |f|_2 of the last cycle, and of the cycle before */
    double resid_prev;
    double resid_max;     /* |f|_inf over all the history's unknowns, unscaled */
    int acc_used;         /* pairs mixed into this cycle's start (0: no
                             acceleration, 1: the plain map) */
    int acc_starts;       /* accelerated starts taken */
    int acc_fails;        /* starts, or cycles from them, that failed: the
                             plain map taken instead */
    int acc_restarts;     /* restarts on a residual that grew */
    int acc_capped;       /* mixed starts shortened to the cap */
    /* ADAPT BALANCE: the legs' step control (doc/theory.md sec. 7, step control) */
    double leg_x;         /* the leg's travel so far, eps */
    int step_level;       /* the step is DSTEP 2^step_level */
    int steps_good;       /* steps in a row well within the tolerance */
    int level_min;        /* the levels taken */
    int level_max;
    long rejects;         /* steps taken again, halved */
    double defect_sum;    /* sum of abs(energy defect) over the cycle so far */
    double defect;        /* that sum of the last cycle closed, in W_hat's units */
    double w_check;       /* CYCLE CHECK STEP: W_hat at twice the step: of the
                             check cycle, or of the cycles before the step
                             was last halved (nan: none, or it failed) */
    double wb_check;      /*   its W_hat_bulk */
    double w_check2;      /* W_hat at four times the step (the step halved
                             twice; nan: not) */
    double l0_check;      /*   and its L0 */
    /* the legs' step and its control by the accuracy target (CYCLE CHECK
     * AUTO, doc/theory.md sec. 11) */
    double dstep;         /* the legs' travel per step now, eps */
    int refines;          /* times the step was halved to meet RTOL */
    int level_cycles;     /* cycles closed at this step */
    int refine_stopped;   /* the step's part was over its share and the step
                             could not be halved again (1), or a cycle at
                             the half step failed and the run went back (2) */
    int cycles_settled;   /* the cycles stopped settled (0: at NCYCLES) */
    /* the companions on coarser meshes (CYCLE CHECK MESH): set at the run's
     * end, not checkpointed; nan: none, or it failed */
    double mesh_ratio;    /* their element size over this run's: 2, or sqrt 2
                             where twice failed */
    double w_mesh;        /* W_hat on the mesh of mesh_ratio times the element size */
    double w_grading;     /* W_hat on it with GROWTH's excess doubled too */
    double l0_mesh, l0_grading;   /* their L0 */
    double ft_mesh, ft_grading;   /* and their F_t' at the run-in's end */
} slide_books;

/* The error estimate of a sliding run's main results (doc/theory.md sec.
 * 11): made at its end from the books (estimate.c), written by report.c.
 * Parts are nan where they were not estimated. */
typedef struct {
    double cycles;        /* W_hat's parts: the cycles' (W/(E0* R l0)) */
    double step;          /*   the step's, with the balance's */
    double balance;       /*   the balance alone (without a check cycle) */
    double mesh;          /*   the mesh's, signed: + W_hat above the limit */
    double grading;       /*   the grading's, signed */
    double cutoff;        /*   the automatic cutoff's */
    double w_err;         /* the whole of W_hat's */
    double l0_err;        /* L0's, eps */
    double ft_err;        /* Ft_steady's, F_t'/(E0* R) */
    int met;              /* each within RTOL */
    char why[200];        /* what kept the target from being met ("" when met) */
} slide_error;

/* The error estimate of a LOAD's or an APPROACH's main results. */
typedef struct {
    double l_err;         /* L's, eps */
    double delta_err;     /* delta's, eps */
    double pull_err;      /* the pull-off force's, per length (E0* eps) */
    int met;              /* each within RTOL */
    char why[200];        /* what kept it from RTOL ("" when met) */
} scene_error;

/* The cycle map's memory: the state at the cycle's start, and Anderson's
 * pairs (NULL with CYCLE ACCEL OFF or on an elastic substrate). */
typedef struct {
    int nx;               /* narm n: the viscous displacements q */
    int nfull;            /* the packed state at a reversal */
    double *q0;           /* [nx] q at the cycle's start (NULL: elastic) */
    double *x0;           /* [nfull] the cycle's start, packed (NULL: no acc) */
    accel_t *acc;         /* Anderson's pairs, or NULL */
    double rho[2];        /* the slowest and fastest modes' contraction a cycle */
} cycle_map;

/* A pressure snapshot after the last cycle's second reversal, held until
 * the run ends (snapshots.dat). */
typedef struct {
    int taken;
    double t;             /* time since the reversal */
    double c;             /* the axis, eps */
    double x;             /* travel since the reversal, eps */
    double *p;            /* [ns] the pressure */
} run_snap;

/* The predictor's memory: the state before the last step, from which the
 * next step's Newton starts by extrapolation (surface path only). */
typedef struct {
    int have;             /* the last step left one */
    double *u;            /* [nh] the unknowns before the last step */
    double delta;         /* its approach */
    double dc;            /* the last step's move of the axis */
} run_pred;

typedef struct {
    /* the state proper, saved through these pointers */
    sol_t *s;             /* the solution */
    visco_t *vis;         /* the history (narm 0: elastic) */
    newton_work *solver;  /* the solver's window and stored factor */
    int ndof;             /* the length of s->u when it is carried */
    /* the energy books of the time steps (doc/theory.md sec. 7, item 4) */
    double ft_prime;      /* F_t' of the state */
    double diss;          /* bulk dissipation rate of the state */
    double work_ft;       /* work of -F_t' accumulated (trapezoidal rule) */
    double work_bulk;     /* bulk dissipation accumulated */
    long steps;           /* time steps taken, sub-steps included */
    int cuts;             /* step bisections taken */
    run_pred pred;
    /* sliding only */
    slide_books sl;
    int nring;            /* F_t' and L of the last nring run-in steps */
    double *ring_ft;      /*   [nring], a ring indexed by runin_steps */
    double *ring_len;
    int nsnap;
    run_snap *snap;       /* [nsnap] */
    cycle_map cmap;       /* the cycle map's memory */
    out_t hist, cycles;   /* history.dat and cycles.dat being written:
                             their bytes so far go into the checkpoint */
} run_state;

#endif
