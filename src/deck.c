/* deck.c -- the deck's schema and access to its fields by name.
 *
 * What the cards hold is written once, in the schema below: each field's
 * name, place in deck_t, type, default, range, unit and flags.  Reading
 * (deck_read.c, deck_card.c, deck_check.c), the defaults, the echo
 * (deck_echo.c), the range checks and the sweep's access to fields by name
 * (deck_sweep.c) are driven by it; the repeatable cards (OUTPUT, PRONY,
 * SWEEP) and the rules between fields keep small code of their own, with
 * their fields' names and ranges still taken from the schema.  The table
 * and its look-ups are shared with those files through deck_schema.h.
 */
#include "deck_schema.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

/* ---------------------------------------------------------------- schema */

static const char *const w_path[] = { "SURFACE", "FULL" };  /* enum deck_path */
static const char *const w_prod[] = { "DENSE", "FFT", "COMPRESS", "AUTO" }; /* enum deck_product */
static const char *const w_mode[] = { "LIST", "LOG", "LIN" }; /* enum deck_sweepmode */
static const char *const w_prof[] = { "STEP", "SINE" };     /* enum deck_velprof */
static const char *const w_runin[] = { "AUTO", "FULL", "STEADY" }; /* enum deck_runin */
static const char *const w_accel[] = { "OFF", "ANDERSON", "ON" }; /* enum deck_accel */
static const char *const w_bbar[] = { "OFF", "ON" };        /* 0, 1 */
static const char *const w_adapt[] = { "OFF", "BALANCE" };  /* enum deck_adapt */
static const char *const w_check[] = { "OFF", "STEP", "MESH", "BOTH", "AUTO" }; /* enum deck_check */
static const char *const w_what[] = { "SNAP", "EVERY", "VTK", "SNAPX" };
static const char *const w_hist[] = { "LINEAR", "QUADRATIC" }; /* enum deck_history */

/* the columns of the schema's rows */
#define OFFSET(m)          ((int)offsetof(deck_t, m))
#define NO_OFFSET          (-1)
#define ANY_FINITE         0, 0, DECK_NONE, DECK_NONE       /* any finite value */
#define ABOVE(a)           a, 0, DECK_OPEN, DECK_NONE       /* x > a */
#define AT_LEAST(a)        a, 0, DECK_CLOSED, DECK_NONE     /* x >= a */
#define OPEN(a, b)         a, b, DECK_OPEN, DECK_OPEN       /* a < x < b */
#define OPEN_CLOSED(a, b)  a, b, DECK_OPEN, DECK_CLOSED     /* a < x <= b */
#define CLOSED(a, b)       a, b, DECK_CLOSED, DECK_CLOSED   /* a <= x <= b */
#define WORDS(w)           w, (int)(sizeof w / sizeof w[0])
#define NO_WORDS           NULL, 0
#define REQ                DECK_F_REQ
#define AUTO               DECK_F_AUTO
#define SWEPT              DECK_F_SWEEP
#define LIST               DECK_F_LIST

/* Every field of every card, in the order of the echo (doc/deck.md). */
static const deck_field schema[] = {
/* card      pos name         type       offset                 default            range              flags
 *  given                  words           what, unit */
{ "MATERIAL", 1, "E0/EINF",    DECK_REAL, OFFSET(e0_einf),       1.0,               OPEN_CLOSED(0, 1), SWEPT,
    NO_OFFSET,             NO_WORDS,       "relaxed over glassy Young's modulus", "" },
{ "MATERIAL", 2, "NU",         DECK_REAL, OFFSET(nu),            0.49,              OPEN(-1, 0.5),     SWEPT,
    NO_OFFSET,             NO_WORDS,       "Poisson's ratio", "" },
/* SOLID: MATERIAL in physical units */
{ "SOLID",    1, "E0",         DECK_REAL, OFFSET(si_e0),         0.0,               ABOVE(0),          REQ,
    NO_OFFSET,             NO_WORDS,       "relaxed Young's modulus", "Pa" },
{ "SOLID",    2, "EINF",       DECK_REAL, OFFSET(si_einf),       0.0,               ABOVE(0),          AUTO,
    NO_OFFSET,             NO_WORDS,       "glassy Young's modulus", "Pa" },
{ "SOLID",    3, "NU",         DECK_REAL, OFFSET(si_nu),         0.49,              OPEN(-1, 0.5),     SWEPT,
    NO_OFFSET,             NO_WORDS,       "Poisson's ratio", "" },
{ "SOLID",    4, "TAU",        DECK_REAL, OFFSET(si_tau),        0.0,               ABOVE(0),          AUTO,
    NO_OFFSET,             NO_WORDS,       "relaxation time, the time unit tau", "s" },
{ "INDENTER", 1, "R/EPS",      DECK_REAL, OFFSET(r),             100.0,             ABOVE(0),          SWEPT,
    NO_OFFSET,             NO_WORDS,       "cylinder radius", "eps" },
/* CYLINDER: INDENTER in physical units */
{ "CYLINDER", 1, "R",          DECK_REAL, OFFSET(si_r),          0.0,               ABOVE(0),          REQ | SWEPT,
    NO_OFFSET,             NO_WORDS,       "cylinder radius", "m" },
{ "ADHESION", 1, "MU_T",       DECK_REAL, OFFSET(mu_t),          1.0,               ABOVE(0),          SWEPT,
    NO_OFFSET,             NO_WORDS,       "Tabor parameter", "" },
{ "ADHESION", 2, "CUTOFF/EPS", DECK_REAL, OFFSET(cutoff),        0.0,               ABOVE(1.2),        AUTO,
    NO_OFFSET,             NO_WORDS,       "gap g_c beyond which the LJ traction is dropped", "eps" },
/* WORK: ADHESION in physical units */
{ "WORK",     1, "DGAMMA",     DECK_REAL, OFFSET(si_dgamma),     0.0,               ABOVE(0),          REQ | SWEPT,
    NO_OFFSET,             NO_WORDS,       "work of adhesion", "J/m^2" },
{ "WORK",     2, "EPS",        DECK_REAL, OFFSET(si_eps),        0.0,               ABOVE(0),          REQ,
    NO_OFFSET,             NO_WORDS,       "Lennard-Jones equilibrium distance, the length unit eps", "m" },
{ "WORK",     3, "CUTOFF",     DECK_REAL, OFFSET(si_cutoff),     0.0,               ABOVE(0),          AUTO,
    NO_OFFSET,             NO_WORDS,       "gap g_c beyond which the LJ traction is dropped", "m" },
{ "LOAD",     1, "FN_HAT",     DECK_REAL, OFFSET(fn_hat),        0.0,               ANY_FINITE,        REQ | SWEPT,
    NO_OFFSET,             NO_WORDS,       "normal force", "E0* R" },
/* FORCE: LOAD in physical units */
{ "FORCE",    1, "FN",         DECK_REAL, OFFSET(si_fn),         0.0,               ANY_FINITE,        REQ | SWEPT,
    NO_OFFSET,             NO_WORDS,       "normal force per unit length", "N/m" },
{ "APPROACH", 1, "DMAX/EPS",   DECK_REAL, OFFSET(dmax),          0.0,               ANY_FINITE,        REQ,
    NO_OFFSET,             NO_WORDS,       "deepest approach", "eps" },
{ "APPROACH", 2, "DMIN/EPS",   DECK_REAL, OFFSET(dmin),          -10.0,             ANY_FINITE,        0,
    NO_OFFSET,             NO_WORDS,       "where the approach starts and the retraction stops", "eps" },
{ "APPROACH", 3, "V_HAT",      DECK_REAL, OFFSET(v_app),         1.0,               ABOVE(0),          SWEPT,
    NO_OFFSET,             NO_WORDS,       "approach speed", "eps/tau" },
{ "APPROACH", 4, "DSTEP/EPS",  DECK_REAL, OFFSET(dstep),         0.0,               AT_LEAST(0),       AUTO,
    NO_OFFSET,             NO_WORDS,       "approach increment per step", "eps" },
{ "SLIDING",  1, "V_HAT",      DECK_REAL, OFFSET(v_hat),         0.0,               ABOVE(0),          REQ | SWEPT,
    NO_OFFSET,             NO_WORDS,       "sliding speed", "eps/tau" },
{ "SLIDING",  2, "STROKE/EPS", DECK_REAL, OFFSET(stroke),        0.0,               ABOVE(0),          REQ | SWEPT,
    NO_OFFSET,             NO_WORDS,       "stroke", "eps" },
{ "SLIDING",  3, "NCYCLES",    DECK_INT,  OFFSET(ncycles),       5,                 AT_LEAST(0),       0,
    NO_OFFSET,             NO_WORDS,       "at most this many cycles after the run-in", "" },
{ "SLIDING",  4, "DSTEP/EPS",  DECK_REAL, OFFSET(sstep),         0.0,               AT_LEAST(0),       AUTO,
    NO_OFFSET,             NO_WORDS,       "travel per step", "eps" },
{ "SLIDING",  5, "WTOL",       DECK_REAL, OFFSET(wtol),          0.0,               ABOVE(0),          AUTO,
    NO_OFFSET,             NO_WORDS,       "stop when W changes by less than this (relative) in a cycle", "" },
{ "SLIDING",  6, "PROFILE",    DECK_WORD, OFFSET(velprof),       DECK_STEP,         ANY_FINITE,        0,
    NO_OFFSET,             WORDS(w_prof),  "velocity at a reversal", "" },
{ "SLIDING",  7, "DELTA/EPS",  DECK_REAL, OFFSET(delta_fix),     0.0,               ANY_FINITE,        0,
    OFFSET(has_delta_fix), NO_WORDS,       "fixed approach (displacement control)", "eps" },
/* MOTION: the speed and the stroke of SLIDING (or APPROACH) in physical units */
{ "MOTION",   1, "V",          DECK_REAL, OFFSET(si_v),          0.0,               ABOVE(0),          SWEPT,
    OFFSET(si_has_v),      NO_WORDS,       "sliding speed (without SLIDING: the approach speed)", "m/s" },
{ "MOTION",   2, "STROKE",     DECK_REAL, OFFSET(si_stroke),     0.0,               ABOVE(0),          SWEPT,
    OFFSET(si_has_stroke), NO_WORDS,       "stroke, the distance between two reversals", "m" },
{ "RUNIN",    1, "TRAVEL/EPS", DECK_REAL, OFFSET(runin),         0.0,               AT_LEAST(0),       AUTO,
    NO_OFFSET,             NO_WORDS,       "longest run-in travel", "eps" },
{ "RUNIN",    2, "MODE",       DECK_WORD, OFFSET(runin_mode),    DECK_RUNIN_AUTO,   ANY_FINITE,        0,
    NO_OFFSET,             WORDS(w_runin), "when the run-in stops", "" },
{ "CYCLE",    1, "ACCEL",      DECK_WORD, OFFSET(cyc_accel),     DECK_ACC_ANDERSON, ANY_FINITE,        0,
    NO_OFFSET,             WORDS(w_accel), "acceleration of the cycle map", "" },
{ "CYCLE",    2, "DEPTH",      DECK_INT,  OFFSET(cyc_depth),     5,                 CLOSED(1, 10),     0,
    NO_OFFSET,             NO_WORDS,       "Anderson depth (pairs mixed: DEPTH + 1)", "" },
{ "CYCLE",    3, "TOL",        DECK_REAL, OFFSET(cyc_tol),       0.0,               ABOVE(0),          AUTO,
    NO_OFFSET,             NO_WORDS,       "stop when the state's estimated error is below this (relative)", "" },
{ "CYCLE",    4, "BETA",       DECK_REAL, OFFSET(cyc_beta),      0.0,               AT_LEAST(0),       AUTO,
    NO_OFFSET,             NO_WORDS,       "Anderson mixing parameter", "" },
{ "CYCLE",    5, "WFLOOR",     DECK_REAL, OFFSET(cyc_wfloor),    1e-6,              AT_LEAST(0),       0,
    NO_OFFSET,             NO_WORDS,       "floor of the energy balance's scale, relative to the compressive force", "" },
{ "CYCLE",    6, "CHECK",      DECK_WORD, OFFSET(cyc_check),     DECK_CHECK_AUTO,   ANY_FINITE,        0,
    NO_OFFSET,             WORDS(w_check), "the error estimate's runs", "" },
{ "ADAPT",    1, "MODE",       DECK_WORD, OFFSET(adapt),         DECK_ADAPT_OFF,    ANY_FINITE,        0,
    NO_OFFSET,             WORDS(w_adapt), "step control of the sliding legs", "" },
{ "ADAPT",    2, "TOL",        DECK_REAL, OFFSET(adapt_tol),     5e-3,              OPEN(0, 1),        0,
    NO_OFFSET,             NO_WORDS,       "a step's energy defect at most TOL times its work", "" },
{ "ADAPT",    3, "REFINE",     DECK_INT,  OFFSET(adapt_refine),  4,                 CLOSED(0, 10),     0,
    NO_OFFSET,             NO_WORDS,       "the step halved at most this many times", "" },
{ "ADAPT",    4, "COARSEN",    DECK_INT,  OFFSET(adapt_coarsen), 0,                 CLOSED(0, 6),      0,
    NO_OFFSET,             NO_WORDS,       "the step doubled at most this many times", "" },
{ "MESH",     1, "H/EPS",      DECK_REAL, OFFSET(h),             0.0,               AT_LEAST(0),       AUTO | SWEPT,
    NO_OFFSET,             NO_WORDS,       "element size in the fine zone", "eps" },
{ "MESH",     2, "WIDTH/EPS",  DECK_REAL, OFFSET(width),         0.0,               AT_LEAST(0),       AUTO,
    NO_OFFSET,             NO_WORDS,       "substrate width", "eps" },
{ "MESH",     3, "DEPTH/EPS",  DECK_REAL, OFFSET(depth),         0.0,               AT_LEAST(0),       AUTO,
    NO_OFFSET,             NO_WORDS,       "substrate depth", "eps" },
{ "MESH",     4, "GROWTH",     DECK_REAL, OFFSET(growth),        0.0,               CLOSED(1, 2),      AUTO,
    NO_OFFSET,             NO_WORDS,       "ratio of neighbouring element sizes outside the fine zone", "" },
{ "MESH",     5, "FINE/EPS",   DECK_REAL, OFFSET(fine),          0.0,               AT_LEAST(0),       AUTO,
    NO_OFFSET,             NO_WORDS,       "half-width of the fine zone", "eps" },
{ "MESH",     6, "BBAR",       DECK_WORD, OFFSET(bbar),          1,                 ANY_FINITE,        0,
    NO_OFFSET,             WORDS(w_bbar),  "the element", "" },
{ "SOLVER",   1, "PATH",       DECK_WORD, OFFSET(solver),        DECK_SURFACE,      ANY_FINITE,        0,
    NO_OFFSET,             WORDS(w_path),  "the solver path", "" },
{ "SOLVER",   2, "EPSABS",     DECK_REAL, OFFSET(epsabs),        1e-10,             AT_LEAST(0),       0,
    NO_OFFSET,             NO_WORDS,       "absolute Newton tolerance", "eps" },
{ "SOLVER",   3, "EPSREL",     DECK_REAL, OFFSET(epsrel),        1e-8,              AT_LEAST(0),       0,
    NO_OFFSET,             NO_WORDS,       "relative Newton tolerance", "" },
{ "SOLVER",   4, "MAXIT",      DECK_INT,  OFFSET(maxit),         50,                AT_LEAST(1),       0,
    NO_OFFSET,             NO_WORDS,       "Newton iterations per step", "" },
{ "SOLVER",   5, "NCUT",       DECK_INT,  OFFSET(ncut),          8,                 AT_LEAST(0),       0,
    NO_OFFSET,             NO_WORDS,       "step bisections before giving up", "" },
{ "SOLVER",   6, "ETA",        DECK_REAL, OFFSET(eta),           1e-4,              OPEN(0, 1),        0,
    NO_OFFSET,             NO_WORDS,       "inexact Newton forcing term", "" },
{ "SOLVER",   7, "PRODUCT",    DECK_WORD, OFFSET(product),       DECK_PROD_AUTO,    ANY_FINITE,        0,
    NO_OFFSET,             WORDS(w_prod),  "how G is held and how the window's products with it", "" },
{ "ACCURACY", 1, "RTOL",       DECK_REAL, OFFSET(rtol),          1e-2,              OPEN(0, 1),        0,
    NO_OFFSET,             NO_WORDS,       "relative accuracy asked of the main results", "" },
{ "ACCURACY", 2, "HISTORY",    DECK_WORD, OFFSET(history),       DECK_HIST_QUADRATIC, ANY_FINITE,      0,
    NO_OFFSET,             WORDS(w_hist),  "the history's interpolant of u in time within a step", "" },
{ "ACCURACY", 3, "BUDGET/S",   DECK_REAL, OFFSET(budget),        0.0,               AT_LEAST(0),       0,
    NO_OFFSET,             NO_WORDS,       "CPU time the run may take to meet RTOL", "s" },
{ "ACCURACY", 4, "ESTIMATE",   DECK_WORD, OFFSET(estimate),      1,                 ANY_FINITE,        0,
    NO_OFFSET,             WORDS(w_bbar),  "the error estimate's runs", "" },
/* OUTPUT WHAT says which of the fields after it the card holds */
{ "OUTPUT",   1, "WHAT",       DECK_WORD, NO_OFFSET,             0,                 ANY_FINITE,        REQ,
    NO_OFFSET,             WORDS(w_what),  "what the card gives", "" },
{ "OUTPUT",   2, "T_HAT",      DECK_REAL, NO_OFFSET,             0,                 AT_LEAST(0),       REQ | LIST,
    NO_OFFSET,             NO_WORDS,       "profile snapshots at these times after a reversal", "tau" },
{ "OUTPUT",   2, "N",          DECK_INT,  OFFSET(every),         1,                 AT_LEAST(1),       REQ,
    NO_OFFSET,             NO_WORDS,       "history table every N steps", "" },
{ "OUTPUT",   2, "TRAVEL/EPS", DECK_REAL, NO_OFFSET,             0,                 AT_LEAST(0),       REQ | LIST,
    NO_OFFSET,             NO_WORDS,       "profile snapshots at these travels after a reversal", "eps" },
{ "OUTPUT",   2, "STEP",       DECK_INT,  NO_OFFSET,             0,                 AT_LEAST(0),       REQ | LIST,
    NO_OFFSET,             NO_WORDS,       "field output (VTK) at these step numbers", "" },
{ "PRONY",    1, "WEIGHT",     DECK_REAL, NO_OFFSET,             0,                 ABOVE(0),          REQ,
    NO_OFFSET,             NO_WORDS,       "the arm's share of Einf - E0", "" },
{ "PRONY",    2, "TAU/TAU",    DECK_REAL, NO_OFFSET,             0,                 ABOVE(0),          REQ,
    NO_OFFSET,             NO_WORDS,       "the arm's relaxation time", "tau" },
/* ARM: PRONY in physical units */
{ "ARM",      1, "E_K",        DECK_REAL, NO_OFFSET,             0,                 ABOVE(0),          REQ,
    NO_OFFSET,             NO_WORDS,       "the arm's modulus", "Pa" },
{ "ARM",      2, "TAU_K",      DECK_REAL, NO_OFFSET,             0,                 ABOVE(0),          REQ,
    NO_OFFSET,             NO_WORDS,       "the arm's relaxation time", "s" },
/* SWEEP MODE says which of the fields after it the card holds */
{ "SWEEP",    1, "NAME",       DECK_WORD, NO_OFFSET,             0,                 ANY_FINITE,        REQ,
    NO_OFFSET,             NO_WORDS,       "the field swept", "" },
{ "SWEEP",    2, "MODE",       DECK_WORD, NO_OFFSET,             0,                 ANY_FINITE,        REQ,
    NO_OFFSET,             WORDS(w_mode),  "how the values are given", "" },
{ "SWEEP",    3, "VALUE",      DECK_REAL, NO_OFFSET,             0,                 ANY_FINITE,        REQ | LIST | DECK_F_LIKE,
    NO_OFFSET,             NO_WORDS,       "the values", "as NAME" },
{ "SWEEP",    3, "START",      DECK_REAL, NO_OFFSET,             0,                 ANY_FINITE,        REQ | DECK_F_LIKE,
    NO_OFFSET,             NO_WORDS,       "the first value", "as NAME" },
{ "SWEEP",    4, "END",        DECK_REAL, NO_OFFSET,             0,                 ANY_FINITE,        REQ | DECK_F_LIKE,
    NO_OFFSET,             NO_WORDS,       "the last value", "as NAME" },
{ "SWEEP",    5, "COUNT",      DECK_INT,  NO_OFFSET,             0,                 AT_LEAST(1),       REQ,
    NO_OFFSET,             NO_WORDS,       "the number of values", "" },
};
#undef REQ
#undef AUTO
#undef SWEPT
#undef LIST

/* SCHEMA_ROWS counts the rows (deck_t.swept_blank has a bit for each
 * field a SWEEP may leave blank: deck_blank_bit) */
typedef char schema_rows_counted[sizeof schema / sizeof schema[0] == SCHEMA_ROWS ? 1 : -1];
const deck_field *const deck_schema = schema;

/* How each card is read and echoed, in the order of enum card_id. */
static const deck_card cards[] = {
    { "TITLE",    0, NO_OFFSET,        NO_OFFSET },
    { "MATERIAL", 0, NO_OFFSET,        NO_OFFSET },
    { "INDENTER", 0, NO_OFFSET,        NO_OFFSET },
    { "ADHESION", 0, OFFSET(adhesion), OFFSET(adhesion) },
    { "LOAD",     0, OFFSET(load),     OFFSET(load) },
    { "APPROACH", 0, OFFSET(approach), OFFSET(approach) },
    { "SLIDING",  0, OFFSET(sliding),  OFFSET(sliding) },
    { "MESH",     0, NO_OFFSET,        NO_OFFSET },
    { "SOLVER",   0, NO_OFFSET,        NO_OFFSET },
    { "OUTPUT",   1, NO_OFFSET,        NO_OFFSET },
    { "PRONY",    1, NO_OFFSET,        NO_OFFSET },
    { "SWEEP",    1, NO_OFFSET,        NO_OFFSET },
    { "RUNIN",    0, NO_OFFSET,        OFFSET(sliding) },
    { "CYCLE",    0, NO_OFFSET,        OFFSET(sliding) },
    { "ADAPT",    0, NO_OFFSET,        OFFSET(sliding) },
    { "ACCURACY", 0, NO_OFFSET,        NO_OFFSET },
    { "SOLID",    0, OFFSET(si_solid), OFFSET(si_solid) },
    { "ARM",      1, NO_OFFSET,        NO_OFFSET },
    { "CYLINDER", 0, OFFSET(si_cylinder), OFFSET(si_cylinder) },
    { "WORK",     0, OFFSET(si_work),  OFFSET(si_work) },
    { "FORCE",    0, OFFSET(si_force), OFFSET(si_force) },
    { "MOTION",   0, OFFSET(si_motion), OFFSET(si_motion) },
    { "END",      0, NO_OFFSET,        NO_OFFSET },
};
typedef char cards_counted[sizeof cards / sizeof cards[0] == CARD_KINDS ? 1 : -1];
const deck_card *const deck_cards = cards;

/* --------------------------------------------------------------- look-ups */

/* "A, B or C"; see deck_schema.h. */
void deck_word_list(const char *const *w, int n, char *buf, size_t size)
{
    int i;
    size_t k = 0;
    buf[0] = '\0';
    for (i = 0; i < n && k < size; i++) {
        const char *sep = i == 0 ? "" : i == n - 1 ? " or " : ", ";
        int m = snprintf(buf + k, size - k, "%s%s", sep, w[i]);
        if (m < 0)
            break;
        k += (size_t)m;
    }
}

/* Index of the card named w (upper case), or -1. */
int deck_card_lookup(const char *w)
{
    int i;
    for (i = 0; i < CARD_KINDS; i++)
        if (strcmp(w, deck_cards[i].name) == 0)
            return i;
    return -1;
}

/* The names of the cards; see deck_schema.h. */
void deck_card_names(const char *nm[CARD_KINDS])
{
    int i;
    for (i = 0; i < CARD_KINDS; i++)
        nm[i] = deck_cards[i].name;
}

/* The schema's field name of card, or NULL (a name the code misspelled). */
const deck_field *deck_schema_field(const char *card, const char *name)
{
    int k;
    for (k = 0; k < SCHEMA_ROWS; k++)
        if (!strcmp(deck_schema[k].card, card) && !strcmp(deck_schema[k].name, name))
            return &deck_schema[k];
    return NULL;
}

/* The names a SWEEP accepts, each once, in the schema's order, into
 * nm[SCHEMA_ROWS]; their number. */
int deck_swept_names(const char *nm[])
{
    int k, j, n = 0;
    for (k = 0; k < SCHEMA_ROWS; k++) {
        if (!(deck_schema[k].flags & DECK_F_SWEEP))
            continue;
        for (j = 0; j < n && strcmp(nm[j], deck_schema[k].name) != 0; j++)
            ;
        if (j == n)
            nm[n++] = deck_schema[k].name;
    }
    return n;
}

/* The first field a SWEEP of name may set (its range is the name's), or
 * NULL. */
const deck_field *deck_swept_field(const char *name)
{
    int k;
    for (k = 0; k < SCHEMA_ROWS; k++)
        if ((deck_schema[k].flags & DECK_F_SWEEP) && !strcmp(deck_schema[k].name, name))
            return &deck_schema[k];
    return NULL;
}

/* ---------------------------------------------------------------- fields */

/* The schema; see deck.h. */
const deck_field *deck_fields(int *n)
{
    *n = SCHEMA_ROWS;
    return deck_schema;
}

/* The field a SWEEP of name sets in d: the last one of that name in the
 * schema whose card d has (V_HAT: SLIDING's before APPROACH's). */
const deck_field *deck_field_find(const deck_t *d, const char *name)
{
    int k;
    for (k = SCHEMA_ROWS - 1; k >= 0; k--) {
        const deck_field *f = &deck_schema[k];
        int on;
        if (!(f->flags & DECK_F_SWEEP) || strcmp(f->name, name) != 0)
            continue;
        on = deck_cards[deck_card_lookup(f->card)].given;
        if (on < 0 || *(const int *)(const void *)((const char *)d + on))
            return f;
    }
    return NULL;
}

/* The value of field f in d; see deck.h. */
double deck_field_get(const deck_t *d, const deck_field *f)
{
    const char *p;
    if (!f || f->off < 0)
        return NAN;
    p = (const char *)d + f->off;
    if (f->type == DECK_REAL)
        return *(const double *)(const void *)p;
    return *(const int *)(const void *)p;
}

/* Set field f of d to v; see deck.h. */
void deck_field_set(deck_t *d, const deck_field *f, double v)
{
    char *p;
    if (!f || f->off < 0)
        return;
    p = (char *)d + f->off;
    if (f->type == DECK_REAL)
        *(double *)(void *)p = v;
    else
        *(int *)(void *)p = (int)v;
    if (f->given >= 0)
        *(int *)(void *)((char *)d + f->given) = 1;
    d->swept_blank &= ~deck_blank_bit(f);
}

/* The bit of deck_t.swept_blank of field f; see deck_schema.h. */
unsigned long long deck_blank_bit(const deck_field *f)
{
    const int want = DECK_F_REQ | DECK_F_SWEEP;
    int k, n = 0;
    if ((f->flags & want) != want)
        return 0;
    for (k = 0; &deck_schema[k] != f; k++)
        n += (deck_schema[k].flags & want) == want;
    return n < 64 ? 1ULL << n : 0;
}

/* "V_HAT sliding speed, eps/tau"; see deck.h. */
void deck_field_label(const deck_field *f, char *buf, size_t n)
{
    snprintf(buf, n, "%s %s%s%s", f->name, f->what, f->unit[0] ? ", " : "", f->unit);
}

int deck_field_in_range(const deck_field *f, double v)
{
    if ((f->flags & DECK_F_AUTO) && v == 0)
        return 1;
    if ((f->lo_end == DECK_OPEN && !(v > f->lo)) ||
        (f->lo_end == DECK_CLOSED && !(v >= f->lo)))
        return 0;
    if ((f->hi_end == DECK_OPEN && !(v < f->hi)) ||
        (f->hi_end == DECK_CLOSED && !(v <= f->hi)))
        return 0;
    return 1;
}

/* The range of f in the reader's words (the text after "expected" of its
 * messages); see deck.h. */
void deck_field_range(const deck_field *f, char *buf, size_t n)
{
    const char *name = f->name;
    const char *op_lo = f->lo_end == DECK_OPEN ? "<" : "<=";
    const char *op_hi = f->hi_end == DECK_OPEN ? "<" : "<=";
    const char *intg = f->type == DECK_INT ? "an integer " : "";
    char pre[48] = "";
    if (f->type == DECK_WORD) {
        const char *nm[SCHEMA_ROWS];
        if (f->words)
            deck_word_list(f->words, f->nwords, buf, n);
        else
            deck_word_list(nm, deck_swept_names(nm), buf, n);
        return;
    }
    if (f->flags & DECK_F_LIKE) {
        snprintf(buf, n, "a value allowed for the field swept");
        return;
    }
    if ((f->flags & DECK_F_AUTO) && f->lo_end != DECK_NONE) {
        deck_field z = *f;
        z.flags &= ~DECK_F_AUTO;
        if (!deck_field_in_range(&z, 0))      /* "0 (auto) or" only where 0 is not in range */
            snprintf(pre, sizeof pre, "%s = 0 (auto) or ", name);
    }
    if (f->lo_end != DECK_NONE && f->hi_end != DECK_NONE)
        snprintf(buf, n, "%s%s%g %s %s %s %g", pre, intg, f->lo, op_lo, name,
                 op_hi, f->hi);
    else if (f->lo_end != DECK_NONE)
        snprintf(buf, n, "%s%s%s %s %g", pre, intg, name,
                 f->lo_end == DECK_OPEN ? ">" : ">=", f->lo);
    else if (f->hi_end != DECK_NONE)
        snprintf(buf, n, "%s%s%s %s %g", pre, intg, name, op_hi, f->hi);
    else
        snprintf(buf, n, "%s", f->type == DECK_INT ? "an integer" : "a finite number");
}

/* Fill d with every default (no card given): the schema's. */
void deck_defaults(deck_t *d)
{
    int k;
    memset(d, 0, sizeof *d);       /* unused list entries are 0: decks compare */
    for (k = 0; k < SCHEMA_ROWS; k++)
        if (deck_schema[k].off >= 0)
            deck_field_set(d, &deck_schema[k], deck_schema[k].def);
    for (k = 0; k < SCHEMA_ROWS; k++)  /* a default is not given */
        if (deck_schema[k].given >= 0)
            *(int *)(void *)((char *)d + deck_schema[k].given) = 0;
}
