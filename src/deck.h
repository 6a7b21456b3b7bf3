/* deck.h -- fixed-format input deck of recip (see doc/deck.md).
 *
 * Units are those of doc/theory.md: lengths in eps, times in tau, stresses
 * in E0* = E0/(1-nu^2).  A value of 0 in a field documented as "0 = auto"
 * lets the code size it from the scene.
 */
#ifndef RECIP_DECK_H
#define RECIP_DECK_H

#include <stdio.h>

#define DECK_MAXLIST   64   /* values of one SWEEP name, OUTPUT list, PRONY arms */
#define DECK_MAXSWEEP  4    /* distinct SWEEP names */
#define DECK_MAXERR    100  /* errors reported before giving up */

enum deck_path { DECK_SURFACE = 0, DECK_FULL = 1 };
enum deck_sweepmode { DECK_LIST = 0, DECK_LOG = 1, DECK_LIN = 2 };
enum deck_velprof { DECK_STEP = 0, DECK_SINE = 1 };

typedef struct {
    char name[11];             /* field name as in doc/deck.md, e.g. "V_HAT" */
    int mode;                  /* enum deck_sweepmode */
    int n;                     /* values (LIST) or count (LOG/LIN) */
    double v[DECK_MAXLIST];    /* LIST values; LOG/LIN: v[0]=start, v[1]=end */
} deck_sweep;

typedef struct {
    char path[1024];           /* deck file as given on the command line */
    char title[71];            /* TITLE, columns 11-80, trailing blanks cut */

    /* MATERIAL  E0/EINF  NU */
    double e0_einf;            /* 0 < . <= 1; 1 = elastic; default 1 */
    double nu;                 /* -1 < . < 0.5; default 0.49 */

    /* INDENTER  R/EPS */
    double r;                  /* > 0; default 100 */

    /* ADHESION  MU_T  CUTOFF/EPS */
    int adhesion;              /* card present */
    double mu_t;               /* > 0; default 1 */
    double cutoff;             /* gap beyond which LJ is dropped; 0 = auto */

    /* LOAD  FN_HAT */
    int load;                  /* card present */
    double fn_hat;             /* required */

    /* APPROACH  DMAX/EPS  DMIN/EPS  V_HAT  DSTEP/EPS */
    int approach;              /* card present */
    double dmax, dmin;         /* dmax required; dmin default -10; dmin < dmax */
    double v_app;              /* > 0; default 1 */
    double dstep;              /* > 0 approach increment; 0 = auto */

    /* SLIDING  V_HAT  STROKE/EPS  NCYCLES  DSTEP/EPS  WTOL  PROFILE  DELTA/EPS */
    int sliding;               /* card present */
    double v_hat;              /* > 0, required */
    double stroke;             /* > 0, required */
    int ncycles;               /* >= 0; default 5; 0 = steady sliding only */
    double sstep;              /* travel per step; 0 = auto (one element) */
    double wtol;               /* relative change of W per cycle to stop; default 1e-3 */
    int velprof;               /* STEP (default) or SINE */
    double delta_fix;          /* fixed approach (displacement control), used without LOAD */
    int has_delta_fix;

    /* RUNIN  TRAVEL/EPS  MODE */
    double runin;              /* longest run-in travel; 0 = auto */
    int runin_full;            /* MODE FULL: run the whole travel (AUTO: stop once steady) */

    /* MESH  H/EPS  WIDTH/EPS  DEPTH/EPS  GROWTH  FINE/EPS  BBAR */
    double h;                  /* fine element size; 0 = auto */
    double width, depth;       /* 0 = auto */
    double growth;             /* geometric ratio outside the fine zone; default 1.3 */
    double fine;               /* half-width of the fine zone; 0 = auto */
    int bbar;                  /* 1 (default) B-bar, 0 plain 2x2 Gauss */

    /* SOLVER  PATH  EPSABS  EPSREL  MAXIT  NCUT */
    int solver;                /* SOLVER PATH: enum deck_path; default SURFACE */
    double epsabs, epsrel;     /* Newton test |du| <= epsabs + epsrel |u|; 1e-10, 1e-8 */
    int maxit;                 /* Newton iterations per step; default 50 */
    int ncut;                  /* step bisections before giving up; default 8 */
    double eta;                /* surface path: each linear solve to ETA times the
                                  Newton residual (inexact Newton); default 1e-4 */

    /* OUTPUT  what  values...   (repeatable) */
    int nsnap;                 /* OUTPUT SNAP t1 ...: t_hat after a reversal */
    double snap[DECK_MAXLIST];
    int nsnapx;                /* OUTPUT SNAPX d1 ...: travel/eps after a reversal */
    double snapx[DECK_MAXLIST];
    int every;                 /* OUTPUT EVERY n: history every n steps; default 1 */
    int nvtk;                  /* OUTPUT VTK s1 ...: steps for field output */
    double vtk[DECK_MAXLIST];

    /* PRONY  WEIGHT  TAU/TAU   (repeatable; one arm per card) */
    int nprony;
    double prony_w[DECK_MAXLIST];   /* (Einf - E0) share of arm, sums to 1 */
    double prony_tau[DECK_MAXLIST]; /* relaxation time of arm / tau */

    /* SWEEP  NAME  MODE  values... (repeatable) */
    int nsweep;
    deck_sweep sweep[DECK_MAXSWEEP];
} deck_t;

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

/* The one word of list[n] that w is probably a misspelling of -- one that
 * w abbreviates (w of 3+ characters), or within 1 edit or swap of a word
 * of up to 4 characters, 2 of a longer one -- or NULL when there is none
 * or several.  Case matters.  The deck reader's "did you mean", and the
 * command line's. */
const char *deck_suggest(const char *w, const char *const *list, int n);

/* Number of tasks of the sweep (1 without SWEEP). */
long deck_ntasks(const deck_t *d);

/* Set the swept fields of d to their values for task k (0-based, the last
 * name fastest).  Returns 0, or -1 if k is out of range. */
int deck_task(deck_t *d, long k);

#endif
