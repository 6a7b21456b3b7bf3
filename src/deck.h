/* deck.h -- fixed-format input deck of recip (see doc/deck.md).
 *
 * Units are those of doc/theory.md: lengths in eps, times in tau, stresses
 * in E0* = E0/(1-nu^2); a deck in physical units (SOLID, CYLINDER, ...)
 * is read into the same fields, its SI values kept beside them.  A value
 * of 0 in a field documented as "0 = auto" lets the code size it from the
 * scene.
 *
 * The module's files: deck.c (the schema, the fields by name, the
 * defaults), deck_read.c (the file and its lines), deck_card.c (a card's
 * fields), deck_check.c (the checks across cards), deck_echo.c (the echo,
 * deck_hash), deck_sweep.c (a sweep's tasks), deck_si.c (the cards in
 * physical units, the groups made from them); deck_schema.h and
 * deck_reader.h are private to them.
 */
#ifndef RECIP_DECK_H
#define RECIP_DECK_H

#include <stdio.h>

#define DECK_MAXLIST   64   /* values of one SWEEP name, OUTPUT list, PRONY arms */
#define DECK_MAXSWEEP  4    /* distinct SWEEP names */
#define DECK_MAXERR    100  /* errors reported before giving up */

enum deck_path { DECK_SURFACE = 0, DECK_FULL = 1 };
/* PRODUCT: DENSE dgemv on G dense; FFT by FFT, G dense; COMPRESS by FFT,
 * G never formed (surf.h); AUTO compressed where that pays (model_deck.h) */
enum deck_product { DECK_PROD_DENSE = 0, DECK_PROD_FFT = 1, DECK_PROD_COMPRESSED = 2,
                    DECK_PROD_AUTO = 3 };
enum deck_runin { DECK_RUNIN_AUTO = 0, DECK_RUNIN_FULL = 1, DECK_RUNIN_STEADY = 2 };
enum deck_sweepmode { DECK_LIST = 0, DECK_LOG = 1, DECK_LIN = 2 };
enum deck_velprof { DECK_STEP = 0, DECK_SINE = 1 };
/* ADAPT MODE: the sliding legs' step control */
enum deck_adapt { DECK_ADAPT_OFF = 0, DECK_ADAPT_BALANCE = 1 };
/* CYCLE CHECK: the estimate's parts run (AUTO: BOTH, the step halved
 * while the step's part is over its share of RTOL) */
enum deck_check { DECK_CHECK_OFF = 0, DECK_CHECK_STEP = 1, DECK_CHECK_MESH = 2,
                  DECK_CHECK_BOTH = 3, DECK_CHECK_AUTO = 4 };
/* CYCLE ACCEL: ON is a synonym of ANDERSON */
enum deck_accel { DECK_ACC_OFF = 0, DECK_ACC_ANDERSON = 1, DECK_ACC_ON = 2 };
/* ACCURACY HISTORY: the history's interpolant of u within a time step */
enum deck_history { DECK_HIST_LINEAR = 0, DECK_HIST_QUADRATIC = 1 };

typedef struct {
    char name[11];             /* field name as in doc/deck.md, e.g. "V_HAT" */
    int mode;                  /* enum deck_sweepmode */
    int n;                     /* values (LIST) or count (LOG/LIN) */
    double v[DECK_MAXLIST];    /* LIST values; LOG/LIN: v[0]=start, v[1]=end */
} deck_sweep;

/* A deck as read.  Defaults, ranges and units are the schema's (below;
 * doc/deck.md), not repeated here. */
typedef struct {
    char path[1024];           /* deck file as given on the command line */
    char title[71];            /* TITLE, columns 11-80, trailing blanks cut */

    /* MATERIAL  E0/EINF  NU */
    double e0_einf;            /* relaxed over glassy modulus; 1 = elastic */
    double nu;

    /* INDENTER  R/EPS */
    double r;

    /* ADHESION  MU_T  CUTOFF/EPS */
    int adhesion;              /* card present */
    double mu_t;
    double cutoff;             /* gap beyond which LJ is dropped; 0 = auto */

    /* LOAD  FN_HAT */
    int load;                  /* card present */
    double fn_hat;

    /* APPROACH  DMAX/EPS  DMIN/EPS  V_HAT  DSTEP/EPS */
    int approach;              /* card present */
    double dmax, dmin;         /* dmin < dmax */
    double v_app;              /* the approach's V_HAT */
    double dstep;              /* approach increment; 0 = auto */

    /* SLIDING  V_HAT  STROKE/EPS  NCYCLES  DSTEP/EPS  WTOL  PROFILE  DELTA/EPS */
    int sliding;               /* card present */
    double v_hat;              /* the sliding speed */
    double stroke;
    int ncycles;               /* 0 = steady sliding only */
    double sstep;              /* travel per step; 0 = auto (one element) */
    double wtol;               /* relative change of W per cycle to stop */
    int velprof;               /* enum deck_velprof */
    double delta_fix;          /* fixed approach (displacement control), used without LOAD */
    int has_delta_fix;         /* DELTA/EPS given */

    /* RUNIN  TRAVEL/EPS  MODE */
    double runin;              /* longest run-in travel; 0 = auto */
    int runin_mode;            /* enum deck_runin: AUTO stops once steady, FULL runs the
                                  whole travel, STEADY finds steady sliding directly */

    /* ADAPT  MODE  TOL  REFINE  COARSEN */
    int adapt;                 /* enum deck_adapt */
    double adapt_tol;          /* a step's energy defect within TOL of its work */
    int adapt_refine;          /* the step halved at most this many times */
    int adapt_coarsen;         /* and doubled at most this many times */

    /* CYCLE  ACCEL  DEPTH  TOL  BETA  WFLOOR  CHECK */
    int cyc_accel;             /* enum deck_accel: how the cycles reach the periodic one */
    int cyc_depth;             /* Anderson depth m (pairs mixed: m+1) */
    double cyc_tol;            /* accelerated: stop when the state's estimated error
                                  (its change in a cycle over 1 - rho) is below this */
    double cyc_beta;           /* Anderson mixing; 0 = auto (the Richardson optimum) */
    double cyc_wfloor;         /* the energy balance's scale is at least this times the
                                  compressive force over R (W_hat's unit) */
    int cyc_check;             /* enum deck_check: a check cycle at twice the step,
                                  a companion run on a mesh twice as coarse (W_hat_err) */

    /* MESH  H/EPS  WIDTH/EPS  DEPTH/EPS  GROWTH  FINE/EPS  BBAR */
    double h;                  /* fine element size; 0 = auto */
    double width, depth;       /* 0 = auto */
    double growth;             /* geometric ratio outside the fine zone */
    double fine;               /* half-width of the fine zone; 0 = auto */
    int bbar;                  /* 1 B-bar, 0 plain 2x2 Gauss */

    /* SOLVER  PATH  EPSABS  EPSREL  MAXIT  NCUT  ETA  PRODUCT */
    int solver;                /* enum deck_path */
    double epsabs, epsrel;     /* Newton tolerance epsabs + epsrel |u| (newton.h) */
    int maxit;                 /* Newton iterations per step */
    int ncut;                  /* step bisections before giving up */
    double eta;                /* surface path: each linear solve to ETA times the
                                  Newton residual (inexact Newton) */
    int product;               /* surface path: the window's products with G
                                  and how G is held, enum deck_product */

    /* ACCURACY  RTOL  HISTORY  BUDGET/S  ESTIMATE */
    double rtol;               /* the relative accuracy asked of the main results */
    int history;               /* enum deck_history */
    double budget;             /* CPU seconds the run may take to meet RTOL; 0: no limit */
    int estimate;              /* 1: the error estimate's runs (CYCLE CHECK for
                                  sliding), 0: none */

    /* OUTPUT  what  values...   (repeatable) */
    int nsnap;                 /* OUTPUT SNAP t1 ...: t_hat after a reversal */
    double snap[DECK_MAXLIST];
    int nsnapx;                /* OUTPUT SNAPX d1 ...: travel/eps after a reversal */
    double snapx[DECK_MAXLIST];
    int every;                 /* OUTPUT EVERY n: history every n steps */
    int nvtk;                  /* OUTPUT VTK s1 ...: steps for field output */
    double vtk[DECK_MAXLIST];

    /* PRONY  WEIGHT  TAU/TAU   (repeatable; one arm per card) */
    int nprony;
    double prony_w[DECK_MAXLIST];   /* (Einf - E0) share of arm, sums to 1 */
    double prony_tau[DECK_MAXLIST]; /* relaxation time of arm / tau */

    /* Cards in physical units (SI), each in place of its dimensionless
       twin; deck_read turns them into the groups above (deck_si.c) */
    int si_solid;              /* SOLID  E0  EINF  NU  TAU: Pa, Pa, -, s */
    double si_e0, si_einf;     /* relaxed and glassy Young's moduli; einf 0 = auto */
    double si_nu;
    double si_tau;             /* the time unit tau; 0 = auto */
    int si_cylinder;           /* CYLINDER  R: m */
    double si_r;
    int si_work;               /* WORK  DGAMMA  EPS  CUTOFF: J/m^2, m, m */
    double si_dgamma;          /* work of adhesion */
    double si_eps;             /* LJ equilibrium distance, the length unit */
    double si_cutoff;          /* 0 = auto */
    int si_force;              /* FORCE  FN: N/m */
    double si_fn;
    int si_motion;             /* MOTION  V  STROKE: m/s, m; each blank = unused */
    double si_v, si_stroke;
    int si_has_v, si_has_stroke;
    int nsi_arm;               /* ARM  E_K  TAU_K: Pa, s (repeatable; one arm per card) */
    double si_arm_e[DECK_MAXLIST];
    double si_arm_tau[DECK_MAXLIST];

    /* SWEEP  NAME  MODE  values... (repeatable) */
    int nsweep;
    deck_sweep sweep[DECK_MAXSWEEP];

    /* a bit per field that a SWEEP may leave blank (DECK_F_REQ and
       DECK_F_SWEEP, in schema order): left blank on its card for a SWEEP to
       set; the echo leaves it blank, deck_field_set clears it */
    unsigned long long swept_blank;
} deck_t;

/* ------------------------------------------------------------ the schema
 *
 * One table describes every field of every card (doc/deck.md's tables are
 * held to it by tests/test_schema.c): reading, the defaults, the echo, the
 * range checks and the sweep's access to fields by name all go through it.
 * The fields of a card are consecutive, in field order, and the cards in
 * the order of the echo.
 */

enum deck_type { DECK_REAL, DECK_INT, DECK_WORD };
enum deck_bound { DECK_NONE, DECK_OPEN, DECK_CLOSED };  /* lo < x, lo <= x */

/* deck_field.flags */
#define DECK_F_REQ    1   /* no default: blank is an error (unless swept) */
#define DECK_F_AUTO   2   /* 0 = auto: the code sizes the value from the scene */
#define DECK_F_SWEEP  4   /* a SWEEP may set it */
#define DECK_F_LIST   8   /* fields pos to 7 each hold one value */
#define DECK_F_LIKE   16  /* SWEEP values: in the range of the field swept */

typedef struct {
    const char *card;          /* "SLIDING" */
    int pos;                   /* field number, 1-7 (the first one of a DECK_F_LIST) */
    const char *name;          /* "V_HAT", as in doc/deck.md */
    int type;                  /* enum deck_type */
    int off;                   /* offsetof the double (REAL) or int in deck_t;
                                  -1: kept by its card's own code (lists) */
    double def;                /* default (DECK_WORD: the word's index) */
    double lo, hi;             /* the range: lo < x or lo <= x, and x < hi ... */
    int lo_end, hi_end;        /* enum deck_bound */
    int flags;                 /* DECK_F_REQ, ... */
    int given;                 /* offsetof an int set to 1 when the field is
                                  given, blank meaning unused; -1: none */
    const char *const *words;  /* DECK_WORD: the words (NULL: the swept names) */
    int nwords;
    const char *what;          /* short meaning: "sliding speed" */
    const char *unit;          /* "eps/tau"; "" for pure numbers, counts, words */
} deck_field;

/* The schema: *n fields. */
const deck_field *deck_fields(int *n);

/* The field that a SWEEP of name sets in d (V_HAT: SLIDING's when d has
 * a SLIDING card, else APPROACH's), or NULL. */
const deck_field *deck_field_find(const deck_t *d, const char *name);

/* The value of field f in d (an int or a word's index as a double), or
 * NAN for f NULL or a field kept by its card's own code. */
double deck_field_get(const deck_t *d, const deck_field *f);

/* Set field f of d to v (an int field to (int)v); one left blank for the
 * sweep is then echoed with its value, and one whose blank means unused
 * counts as given.  Nothing for f NULL. */
void deck_field_set(deck_t *d, const deck_field *f, double v);

/* The bit of deck_t.swept_blank of field f: the fields a SWEEP may leave
 * blank (DECK_F_REQ and DECK_F_SWEEP) numbered in schema order, at most 64
 * of them (tests/test_deck.c); 0 for any other field. */
unsigned long long deck_blank_bit(const deck_field *f);

/* "V_HAT sliding speed, eps/tau": name, meaning and unit, into buf. */
void deck_field_label(const deck_field *f, char *buf, size_t n);

/* What f may hold, as the reader's messages say it: "0 < E0/EINF <= 1",
 * "an integer NCYCLES >= 0", "STEP or SINE", "a finite number". */
void deck_field_range(const deck_field *f, char *buf, size_t n);

/* Whether v lies between f's ends (0 counts for a 0 = auto field). */
int deck_field_in_range(const deck_field *f, double v);

/* Index of the SWEEP of name in d->sweep, or -1. */
int deck_sweep_find(const deck_t *d, const char *name);

/* Fill d with every default (no card given). */
void deck_defaults(deck_t *d);

/* Read the deck at path into d.  Every error is written to err as
 * "PATH:LINE: CARD: what was found, what was expected" and reading goes on.
 * Returns the number of errors (0 = d is complete and checked). */
int deck_read(const char *path, deck_t *d, FILE *err);

/* Read a deck held in memory (len bytes; need not be NUL-terminated);
 * name is used in messages.  Same contract as deck_read. */
int deck_read_mem(const char *name, const char *buf, size_t len, deck_t *d,
                  FILE *err);

/* Write d as a deck with every default filled in; it reads back to d. */
void deck_echo(const deck_t *d, FILE *out);

/* The FNV-1a hash (hash.h) of d's echo, continued from h (HASH_FNV0 to
 * begin): the fingerprint of a deck (the checkpoint's, lcache's key).
 * 0 when the echo cannot be made (out of memory). */
unsigned long long deck_hash(const deck_t *d, unsigned long long h);

/* The physical scales of a deck in physical units (SOLID and CYLINDER
 * cards, doc/deck.md): what the groups of doc/theory.md sec. 1 are made
 * from, and what the SI summary keys are multiplied by. */
typedef struct {
    double estar;              /* E0* = E0/(1 - nu^2), Pa: the stress unit */
    double r;                  /* R, m: F_hat's length (F_n/(E0* R)) */
    double eps;                /* eps, m: the length unit */
    double tau;                /* tau, s: the time unit */
} deck_scales;

/* The scales of d into *s: 1 when d is in physical units, else 0 (*s
 * all NAN). */
int deck_si_scales(const deck_t *d, deck_scales *s);

/* Number of tasks of the sweep (1 without SWEEP). */
long deck_ntasks(const deck_t *d);

/* Set the swept fields of d to their values for task k (0-based, the last
 * name fastest), and in a deck in physical units the groups made from
 * them.  Returns 0, or -1 if k is out of range. */
int deck_task(deck_t *d, long k);

/* The error estimate asks for the check cycle at twice the step (a
 * sliding run's CYCLE CHECK STEP, BOTH, AUTO), for the companions on
 * coarser meshes (CYCLE CHECK MESH, BOTH, AUTO; LOAD and APPROACH
 * always); ACCURACY ESTIMATE OFF asks for neither. */
static inline int deck_checks_step(const deck_t *d)
{
    return d->estimate && d->sliding &&
           (d->cyc_check == DECK_CHECK_STEP || d->cyc_check >= DECK_CHECK_BOTH);
}
static inline int deck_checks_mesh(const deck_t *d)
{
    return d->estimate && (!d->sliding || d->cyc_check >= DECK_CHECK_MESH);
}

#endif
