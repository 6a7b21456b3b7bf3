/* deck.c -- fixed-format input deck of recip: read, check, echo, sweep tasks.
 *
 * The deck is read whole into memory and parsed line by line.  Every error
 * is reported ("PATH:LINE: CARD: found, expected") and parsing goes on, so
 * that one run shows the user everything that is wrong; the checks that
 * involve several cards run once the deck is read.  See doc/deck.md.
 */
#include "deck.h"

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#define NCOL     80                   /* columns of a card */
#define NFIELD   7                    /* fields after the keyword */
#define FW       10                   /* width of the keyword and of a field */
#define MAXBYTES (64L * 1024 * 1024)  /* a larger file is not a deck */
#define MAXINT   999999999            /* an integer must echo with a leading blank */
#define MAXTASK  1000000L             /* tasks of one sweep */

#if defined(__GNUC__)
#define PRINTF_LIKE(f, a) __attribute__((format(printf, f, a)))
#else
#define PRINTF_LIKE(f, a)
#endif

enum card_id {
    C_TITLE, C_MATERIAL, C_INDENTER, C_ADHESION, C_LOAD, C_APPROACH,
    C_SLIDING, C_MESH, C_SOLVER, C_OUTPUT, C_PRONY, C_SWEEP, C_RUNIN, C_END, NCARD
};

static const char *const card_name[NCARD] = {
    "TITLE", "MATERIAL", "INDENTER", "ADHESION", "LOAD", "APPROACH",
    "SLIDING", "MESH", "SOLVER", "OUTPUT", "PRONY", "SWEEP", "RUNIN", "END"
};

/* OUTPUT, PRONY and SWEEP may be given several times; the others once. */
static const int card_repeat[NCARD] = { 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 0, 0 };

/* Value ranges, shared by the cards and the SWEEP values. */
enum { R_ANY, R_POS, R_NONNEG, R_E0, R_NU, R_GROWTH, R_CUTOFF, R_FRAC };

/* The names SWEEP accepts and the range of their values. */
static const struct {
    const char *name;
    int rng;
} swname[] = {
    { "E0/EINF", R_E0 }, { "NU", R_NU }, { "R/EPS", R_POS }, { "MU_T", R_POS },
    { "FN_HAT", R_ANY }, { "V_HAT", R_POS }, { "STROKE/EPS", R_POS },
    { "H/EPS", R_NONNEG }
};
#define NSWNAME ((int)(sizeof swname / sizeof swname[0]))

static const char *const w_path[] = { "SURFACE", "FULL" };  /* enum deck_path */
static const char *const w_mode[] = { "LIST", "LOG", "LIN" }; /* enum deck_sweepmode */
static const char *const w_prof[] = { "STEP", "SINE" };     /* enum deck_velprof */
static const char *const w_runin[] = { "AUTO", "FULL" };     /* runin_full 0, 1 */
static const char *const w_bbar[] = { "OFF", "ON" };        /* 0, 1 */
static const char *const w_what[] = { "SNAP", "EVERY", "VTK", "SNAPX" };

/* State of one reading: where messages go and what has been seen. */
typedef struct {
    const char *name;              /* deck name used in messages */
    FILE *err;                     /* NULL: count only */
    int nerr;                      /* errors so far */
    int nline;                     /* lines read so far */
    int ended;                     /* line of END, 0 before */
    int ncard;                     /* non-blank lines (cards, good or bad) */
    int first[NCARD];              /* line of the first card of each kind */
    int last[NCARD];               /* line of the last one */
    int sweep_line[DECK_MAXSWEEP]; /* line of the first SWEEP of each name */
    int every_line;                /* line of OUTPUT EVERY, 0 = none */
    int guess[NCARD];              /* line of the first misspelling of each
                                      card (reported there, not as missing) */
    int comma_line;                /* line of the first comma error, 0 = none */
} reader;

/* One card split into its fields. */
typedef struct {
    int line;
    const char *card;              /* canonical keyword */
    char f[NFIELD][FW + 1];        /* field texts, blanks trimmed */
} cardline;

/* ---------------------------------------------------------------- errors */

/* Report one error "NAME:LINE: CARD: message"; stop printing after DECK_MAXERR. */
static void rd_err(reader *r, int line, const char *card, const char *fmt, ...)
    PRINTF_LIKE(4, 5);

static void rd_err(reader *r, int line, const char *card, const char *fmt, ...)
{
    va_list ap;
    r->nerr++;
    if (!r->err || r->nerr > DECK_MAXERR + 1)
        return;
    if (r->nerr == DECK_MAXERR + 1) {
        fprintf(r->err, "%s:%d: DECK: too many errors (more than %d), "
                "the rest are not reported\n", r->name, line, DECK_MAXERR);
        return;
    }
    fprintf(r->err, "%s:%d: %s: ", r->name, line, card);
    va_start(ap, fmt);
    vfprintf(r->err, fmt, ap);
    va_end(ap);
    fputc('\n', r->err);
}

/* Report field i of c: what it holds, then what was expected. */
static void fld_err(reader *r, const cardline *c, int i, const char *fname,
                    const char *expect)
{
    if (c->f[i][0])
        rd_err(r, c->line, c->card, "field %d (%s) is \"%s\", expected %s",
               i + 1, fname, c->f[i], expect);
    else
        rd_err(r, c->line, c->card, "field %d (%s) is blank, expected %s",
               i + 1, fname, expect);
}

/* ------------------------------------------------------------- utilities */

/* Copy src upper-cased into dst (room for n bytes with the NUL). */
static void upcase(char *dst, const char *src, size_t n)
{
    size_t i;
    for (i = 0; i + 1 < n && src[i]; i++)
        dst[i] = (char)toupper((unsigned char)src[i]);
    dst[i] = '\0';
}

/* Index of the card named w (upper case), or -1. */
static int card_lookup(const char *w)
{
    int i;
    for (i = 0; i < NCARD; i++)
        if (strcmp(w, card_name[i]) == 0)
            return i;
    return -1;
}

/* Optimal-string-alignment distance (edits and swaps) of two short words. */
static int osa(const char *a, const char *b)
{
    int m[17][17], i, j, la = (int)strlen(a), lb = (int)strlen(b);
    if (la > 16) la = 16;
    if (lb > 16) lb = 16;
    for (i = 0; i <= la; i++) m[i][0] = i;
    for (j = 0; j <= lb; j++) m[0][j] = j;
    for (i = 1; i <= la; i++)
        for (j = 1; j <= lb; j++) {
            int c = m[i - 1][j - 1] + (a[i - 1] != b[j - 1]);
            if (m[i - 1][j] + 1 < c) c = m[i - 1][j] + 1;
            if (m[i][j - 1] + 1 < c) c = m[i][j - 1] + 1;
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]
                && m[i - 2][j - 2] + 1 < c)
                c = m[i - 2][j - 2] + 1;
            m[i][j] = c;
        }
    return m[la][lb];
}

/* The one name of list[n] that w is probably a misspelling of; see deck.h. */
const char *deck_suggest(const char *w, const char *const *list, int n)
{
    const char *best = NULL;
    int i, bestd = 99, nbest = 0;
    size_t lw = strlen(w);
    for (i = 0; i < n; i++) {
        int dist = osa(w, list[i]);
        int tol = strlen(list[i]) <= 4 ? 1 : 2;
        if (lw >= 3 && lw < strlen(list[i]) && strncmp(w, list[i], lw) == 0)
            dist = 1;              /* an abbreviation */
        if (dist > tol)
            continue;
        if (dist < bestd) {
            bestd = dist;
            best = list[i];
            nbest = 1;
        } else if (dist == bestd)
            nbest++;
    }
    return nbest == 1 ? best : NULL;
}

/* "A, B or C" from the n words w into buf. */
static void word_list(const char *const *w, int n, char *buf, size_t size)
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

/* ---------------------------------------------------------------- numbers */

/* Parse the Fortran number s (blanks trimmed, at most 10 characters):
 * [+-] digits [. digits] [E|D [+-] digits], a digit somewhere in the
 * mantissa.  Returns NULL with *v set, or the phrase saying what was
 * expected. */
static const char *parse_num(const char *s, double *v)
{
    char buf[2 * FW + 2], up[FW + 2], *end;
    size_t i = 0, k = 0, n = strlen(s);
    int nd = 0, nz = 0, ne = 0;
    double x;

    if (n > FW)
        return "a number of at most 10 characters";
    if (s[i] == '+' || s[i] == '-')
        buf[k++] = s[i++];
    for (; isdigit((unsigned char)s[i]); i++, nd++) {
        nz |= s[i] != '0';
        buf[k++] = s[i];
    }
    if (s[i] == '.') {
        buf[k++] = s[i++];
        for (; isdigit((unsigned char)s[i]); i++, nd++) {
            nz |= s[i] != '0';
            buf[k++] = s[i];
        }
    }
    if (nd == 0) {
        const char *w = s + (s[0] == '+' || s[0] == '-');
        upcase(up, w, sizeof up);
        if (!strcmp(up, "NAN") || !strcmp(up, "INF") || !strcmp(up, "INFINITY"))
            return "a finite number";
        return "a number such as 0.49, -3, .5, 1.0E-4 or 1.0D-4";
    }
    if (s[i] == 'E' || s[i] == 'e' || s[i] == 'D' || s[i] == 'd') {
        buf[k++] = 'E';
        i++;
        if (s[i] == '+' || s[i] == '-')
            buf[k++] = s[i++];
        for (; isdigit((unsigned char)s[i]); i++, ne++)
            buf[k++] = s[i];
        if (ne == 0)
            return "digits after the exponent letter, as in 1.0E-4";
    } else if ((s[i] == '+' || s[i] == '-') && isdigit((unsigned char)s[i + 1]))
        return "an exponent letter, as in 1.0E-4 or 1.0D-4 "
               "(the Fortran short form 1.0-4 is not accepted)";
    if (i != n)
        return strchr(s, ' ') ? "one number, without blanks inside"
                              : "a number such as 0.49, -3, .5, 1.0E-4 or 1.0D-4";
    buf[k] = '\0';
    errno = 0;
    x = strtod(buf, &end);
    if (errno == ERANGE && fabs(x) > 1)
        return "a finite number (this one overflows a double)";
    if ((errno == ERANGE && fabs(x) < DBL_MIN) || (x == 0 && nz))
        return "0 or a magnitude of at least 2.2E-308 (this one underflows)";
    if (!isfinite(x))
        return "a finite number";
    *v = x;
    return NULL;
}

/* Whether v is in range k. */
static int rng_ok(int k, double v)
{
    switch (k) {
    case R_POS:    return v > 0;
    case R_NONNEG: return v >= 0;
    case R_E0:     return v > 0 && v <= 1;
    case R_NU:     return v > -1 && v < 0.5;
    case R_GROWTH: return v >= 1 && v <= 2;
    case R_CUTOFF: return v == 0 || v > 1.2;
    case R_FRAC:   return v > 0 && v < 1;
    default:       return 1;
    }
}

/* Range k of the field called name, in words, into buf. */
static void rng_text(int k, const char *name, char *buf, size_t size)
{
    switch (k) {
    case R_POS:    snprintf(buf, size, "%s > 0", name); break;
    case R_NONNEG: snprintf(buf, size, "%s >= 0", name); break;
    case R_E0:     snprintf(buf, size, "0 < %s <= 1", name); break;
    case R_NU:     snprintf(buf, size, "-1 < %s < 0.5", name); break;
    case R_GROWTH: snprintf(buf, size, "1 <= %s <= 2", name); break;
    case R_CUTOFF: snprintf(buf, size, "%s = 0 (auto) or %s > 1.2", name, name); break;
    case R_FRAC:   snprintf(buf, size, "0 < %s < 1", name); break;
    default:       snprintf(buf, size, "a finite number"); break;
    }
}

/* ----------------------------------------------------------------- fields */

/* Field i of c as a real called label, checked against range k of rname:
 * sets *v (def when blank and optional) and returns 1, or reports and
 * returns 0 leaving *v alone. */
static int getr2(reader *r, const cardline *c, int i, const char *label,
                 const char *rname, int req, double def, int k, double *v)
{
    const char *why;
    char need[96];
    double x = 0;
    if (!c->f[i][0]) {
        if (req) {
            fld_err(r, c, i, label, "a value (this field has no default)");
            return 0;
        }
        *v = def;
        return 1;
    }
    if ((why = parse_num(c->f[i], &x)) != NULL) {
        fld_err(r, c, i, label, why);
        return 0;
    }
    if (!rng_ok(k, x)) {
        rng_text(k, rname, need, sizeof need);
        fld_err(r, c, i, label, need);
        return 0;
    }
    *v = x;
    return 1;
}

/* getr2 with the range named after the field. */
static int getr(reader *r, const cardline *c, int i, const char *name, int req,
                double def, int k, double *v)
{
    return getr2(r, c, i, name, name, req, def, k, v);
}

/* Field i of c as an integer >= min: sets *v (def when blank and optional)
 * and returns 1, or reports and returns 0.  "3." and "3.0" are integers. */
static int geti(reader *r, const cardline *c, int i, const char *name, int req,
                int def, int min, int *v)
{
    const char *why;
    char need[96];
    double x = 0;
    if (!c->f[i][0]) {
        if (req) {
            fld_err(r, c, i, name, "a value (this field has no default)");
            return 0;
        }
        *v = def;
        return 1;
    }
    snprintf(need, sizeof need, "an integer %s >= %d", name, min);
    if ((why = parse_num(c->f[i], &x)) != NULL) {
        fld_err(r, c, i, name, need);
        return 0;
    }
    if (x != floor(x) || x < min) {
        fld_err(r, c, i, name, need);
        return 0;
    }
    if (x > MAXINT) {
        fld_err(r, c, i, name, "an integer of at most 9 digits");
        return 0;
    }
    *v = (int)x;
    return 1;
}

/* Field i of c as one of the n words w (any case): sets *v to its index
 * (def when blank and optional) and returns 1, or reports and returns 0. */
static int getw(reader *r, const cardline *c, int i, const char *name, int req,
                int def, const char *const *w, int n, int *v)
{
    char up[FW + 1], list[96];
    int j;
    if (!c->f[i][0] && !req) {
        *v = def;
        return 1;
    }
    upcase(up, c->f[i], sizeof up);
    for (j = 0; j < n; j++)
        if (strcmp(up, w[j]) == 0) {
            *v = j;
            return 1;
        }
    word_list(w, n, list, sizeof list);
    fld_err(r, c, i, name, list);
    return 0;
}

/* Fields from i0 on must be blank: c's card has i0 fields. */
static void blank_from(reader *r, const cardline *c, int i0)
{
    int i;
    for (i = i0; i < NFIELD; i++)
        if (c->f[i][0])
            rd_err(r, c->line, c->card,
                   "field %d is \"%s\", expected blank (%s has %d field%s)",
                   i + 1, c->f[i], c->card, i0, i0 == 1 ? "" : "s");
}

/* ------------------------------------------------------------------ cards */

/* MATERIAL  E0/EINF  NU */
static void card_material(reader *r, deck_t *d, const cardline *c)
{
    getr(r, c, 0, "E0/EINF", 0, 1.0, R_E0, &d->e0_einf);
    getr(r, c, 1, "NU", 0, 0.49, R_NU, &d->nu);
    blank_from(r, c, 2);
}

/* INDENTER  R/EPS */
static void card_indenter(reader *r, deck_t *d, const cardline *c)
{
    getr(r, c, 0, "R/EPS", 0, 100.0, R_POS, &d->r);
    blank_from(r, c, 1);
}

/* ADHESION  MU_T  CUTOFF/EPS */
static void card_adhesion(reader *r, deck_t *d, const cardline *c)
{
    d->adhesion = 1;
    getr(r, c, 0, "MU_T", 0, 1.0, R_POS, &d->mu_t);
    getr(r, c, 1, "CUTOFF/EPS", 0, 0.0, R_CUTOFF, &d->cutoff);
    blank_from(r, c, 2);
}

/* LOAD  FN_HAT */
static void card_load(reader *r, deck_t *d, const cardline *c)
{
    d->load = 1;
    getr(r, c, 0, "FN_HAT", 1, 0.0, R_ANY, &d->fn_hat);
    blank_from(r, c, 1);
}

/* APPROACH  DMAX/EPS  DMIN/EPS  V_HAT  DSTEP/EPS */
static void card_approach(reader *r, deck_t *d, const cardline *c)
{
    int ok;
    d->approach = 1;
    ok = getr(r, c, 0, "DMAX/EPS", 1, 0.0, R_ANY, &d->dmax);
    ok &= getr(r, c, 1, "DMIN/EPS", 0, -10.0, R_ANY, &d->dmin);
    getr(r, c, 2, "V_HAT", 0, 1.0, R_POS, &d->v_app);
    getr(r, c, 3, "DSTEP/EPS", 0, 0.0, R_NONNEG, &d->dstep);
    blank_from(r, c, 4);
    if (ok && !(d->dmin < d->dmax)) {
        char need[64];
        snprintf(need, sizeof need, "DMIN/EPS < DMAX/EPS = %s%s", c->f[0],
                 c->f[1][0] ? "" : " (DMIN/EPS defaults to -10)");
        fld_err(r, c, 1, "DMIN/EPS", need);
    }
}

/* SLIDING  V_HAT  STROKE/EPS  NCYCLES  DSTEP/EPS  WTOL  PROFILE  DELTA/EPS */
static void card_sliding(reader *r, deck_t *d, const cardline *c)
{
    d->sliding = 1;
    getr(r, c, 0, "V_HAT", 1, 0.0, R_POS, &d->v_hat);
    getr(r, c, 1, "STROKE/EPS", 1, 0.0, R_POS, &d->stroke);
    geti(r, c, 2, "NCYCLES", 0, 5, 0, &d->ncycles);
    getr(r, c, 3, "DSTEP/EPS", 0, 0.0, R_NONNEG, &d->sstep);
    getr(r, c, 4, "WTOL", 0, 1e-3, R_POS, &d->wtol);
    getw(r, c, 5, "PROFILE", 0, DECK_STEP, w_prof, 2, &d->velprof);
    if (c->f[6][0]) {              /* blank = unused; given but wrong still counts */
        d->has_delta_fix = 1;
        getr(r, c, 6, "DELTA/EPS", 1, 0.0, R_ANY, &d->delta_fix);
    }
}

/* MESH  H/EPS  WIDTH/EPS  DEPTH/EPS  GROWTH  FINE/EPS  BBAR */
static void card_runin(reader *r, deck_t *d, const cardline *c)
{
    getr(r, c, 0, "TRAVEL/EPS", 0, 0.0, R_NONNEG, &d->runin);
    getw(r, c, 1, "MODE", 0, 0, w_runin, 2, &d->runin_full);
    blank_from(r, c, 2);
}

static void card_mesh(reader *r, deck_t *d, const cardline *c)
{
    int ok;
    getr(r, c, 0, "H/EPS", 0, 0.0, R_NONNEG, &d->h);
    ok = getr(r, c, 1, "WIDTH/EPS", 0, 0.0, R_NONNEG, &d->width);
    getr(r, c, 2, "DEPTH/EPS", 0, 0.0, R_NONNEG, &d->depth);
    getr(r, c, 3, "GROWTH", 0, 1.3, R_GROWTH, &d->growth);
    ok &= getr(r, c, 4, "FINE/EPS", 0, 0.0, R_NONNEG, &d->fine);
    getw(r, c, 5, "BBAR", 0, 1, w_bbar, 2, &d->bbar);
    blank_from(r, c, 6);
    if (ok && d->width > 0 && d->fine > 0 && !(d->width > 2 * d->fine)) {
        char need[64];
        snprintf(need, sizeof need, "WIDTH/EPS > 2 FINE/EPS = 2 * %s", c->f[4]);
        fld_err(r, c, 1, "WIDTH/EPS", need);
    }
}

/* SOLVER  PATH  EPSABS  EPSREL  MAXIT  NCUT  ETA */
static void card_solver(reader *r, deck_t *d, const cardline *c)
{
    int ok;
    getw(r, c, 0, "PATH", 0, DECK_SURFACE, w_path, 2, &d->solver);
    ok = getr(r, c, 1, "EPSABS", 0, 1e-10, R_NONNEG, &d->epsabs);
    ok &= getr(r, c, 2, "EPSREL", 0, 1e-8, R_NONNEG, &d->epsrel);
    geti(r, c, 3, "MAXIT", 0, 50, 1, &d->maxit);
    geti(r, c, 4, "NCUT", 0, 8, 0, &d->ncut);
    getr(r, c, 5, "ETA", 0, 1e-4, R_FRAC, &d->eta);
    blank_from(r, c, 6);
    if (ok && d->epsabs == 0 && d->epsrel == 0)
        fld_err(r, c, 2, "EPSREL", "EPSREL > 0 when EPSABS = 0 "
                "(Newton needs a tolerance)");
}

/* OUTPUT  SNAP t1..t6 | EVERY n | VTK s1..s6 */
static void card_output(reader *r, deck_t *d, const cardline *c)
{
    int what, i, nv = 0, n;
    double x;
    if (!getw(r, c, 0, "WHAT", 1, 0, w_what, 4, &what))
        return;
    if (what == 1) {               /* EVERY n */
        if (r->every_line)
            rd_err(r, c->line, c->card, "EVERY given again (first on line %d), "
                   "expected one OUTPUT EVERY card", r->every_line);
        else
            r->every_line = c->line;
        geti(r, c, 1, "N", 1, 1, 1, &d->every);
        blank_from(r, c, 2);
        return;
    }
    for (i = 1; i < NFIELD; i++) {
        if (!c->f[i][0])
            continue;
        nv++;
        if (what == 0) {           /* SNAP t_hat >= 0 */
            if (!getr(r, c, i, "T_HAT", 1, 0, R_NONNEG, &x))
                continue;
            if (d->nsnap >= DECK_MAXLIST) {
                fld_err(r, c, i, "T_HAT", "at most 64 OUTPUT SNAP times in all");
                continue;
            }
            d->snap[d->nsnap++] = x;
        } else if (what == 3) {    /* SNAPX travel/eps >= 0 */
            if (!getr(r, c, i, "TRAVEL/EPS", 1, 0, R_NONNEG, &x))
                continue;
            if (d->nsnapx >= DECK_MAXLIST) {
                fld_err(r, c, i, "TRAVEL/EPS", "at most 64 OUTPUT SNAPX values in all");
                continue;
            }
            d->snapx[d->nsnapx++] = x;
        } else {                   /* VTK step >= 0 */
            if (!geti(r, c, i, "STEP", 1, 0, 0, &n))
                continue;
            if (d->nvtk >= DECK_MAXLIST) {
                fld_err(r, c, i, "STEP", "at most 64 OUTPUT VTK steps in all");
                continue;
            }
            d->vtk[d->nvtk++] = n;
        }
    }
    if (nv == 0)
        rd_err(r, c->line, c->card, "%s has no values, expected 1 to 6 %s in "
               "fields 2-7", w_what[what], what == 0 ? "times T_HAT" :
               what == 3 ? "travels TRAVEL/EPS" : "steps");
}

/* PRONY  WEIGHT  TAU/TAU   (one arm per card) */
static void card_prony(reader *r, deck_t *d, const cardline *c)
{
    double w = 0, t = 0;
    int ok = getr(r, c, 0, "WEIGHT", 1, 0, R_POS, &w);
    ok &= getr(r, c, 1, "TAU/TAU", 1, 0, R_POS, &t);
    blank_from(r, c, 2);
    if (!ok)
        return;
    if (d->nprony >= DECK_MAXLIST) {
        rd_err(r, c->line, c->card, "arm %d, expected at most %d PRONY cards",
               d->nprony + 1, DECK_MAXLIST);
        return;
    }
    d->prony_w[d->nprony] = w;
    d->prony_tau[d->nprony] = t;
    d->nprony++;
}

/* Index of the swept name nm in d->sweep, or d->nsweep. */
static int sweep_find(const deck_t *d, const char *nm)
{
    int s;
    for (s = 0; s < d->nsweep; s++)
        if (strcmp(d->sweep[s].name, nm) == 0)
            break;
    return s;
}

/* A new sweep of nm for the card c, or NULL after reporting too many. */
static deck_sweep *sweep_new(reader *r, deck_t *d, const cardline *c,
                             const char *nm, int mode)
{
    deck_sweep *sw;
    if (d->nsweep >= DECK_MAXSWEEP) {
        fld_err(r, c, 0, "NAME", "at most 4 swept names (this is a fifth)");
        return NULL;
    }
    r->sweep_line[d->nsweep] = c->line;
    sw = &d->sweep[d->nsweep++];
    strcpy(sw->name, nm);
    sw->mode = mode;
    sw->n = 0;
    return sw;
}

/* SWEEP  NAME  LIST v1..v5 | NAME LOG|LIN start end count */
static void card_sweep(reader *r, deck_t *d, const cardline *c)
{
    const char *names[NSWNAME], *sug;
    char nm[FW + 1], need[160];
    int j, s, mode, rng, i;
    deck_sweep *sw;

    for (j = 0; j < NSWNAME; j++)
        names[j] = swname[j].name;
    upcase(nm, c->f[0], sizeof nm);
    for (j = 0; j < NSWNAME && strcmp(nm, names[j]) != 0; j++)
        ;
    if (j == NSWNAME) {
        if (nm[0] && (sug = deck_suggest(nm, names, NSWNAME)) != NULL)
            snprintf(need, sizeof need, "a field name: did you mean %s?", sug);
        else
            snprintf(need, sizeof need, "one of E0/EINF, NU, R/EPS, MU_T, "
                     "FN_HAT, V_HAT, STROKE/EPS or H/EPS");
        fld_err(r, c, 0, "NAME", need);
        return;
    }
    rng = swname[j].rng;
    if (!getw(r, c, 1, "MODE", 1, 0, w_mode, 3, &mode))
        return;
    s = sweep_find(d, nm);
    if (s < d->nsweep && (mode != DECK_LIST || d->sweep[s].mode != DECK_LIST)) {
        snprintf(need, sizeof need, "a name not swept yet (%s is swept on line "
                 "%d; only LIST continues over several SWEEP cards)", nm,
                 r->sweep_line[s]);
        fld_err(r, c, 0, "NAME", need);
        return;
    }
    if (mode == DECK_LIST) {
        double v[NFIELD];
        int nv = 0, bad = 0;
        for (i = 2; i < NFIELD; i++)
            if (c->f[i][0]) {
                if (getr2(r, c, i, "VALUE", nm, 1, 0, rng, &v[nv]))
                    nv++;
                else
                    bad = 1;
            }
        if (nv == 0 && !bad) {
            rd_err(r, c->line, c->card, "LIST of %s has no values, expected "
                   "1 to 5 values in fields 3-7", nm);
            return;
        }
        sw = s < d->nsweep ? &d->sweep[s] : sweep_new(r, d, c, nm, mode);
        if (!sw)
            return;
        if (sw->n + nv > DECK_MAXLIST) {
            rd_err(r, c->line, c->card, "LIST of %s has %d values, expected "
                   "at most %d", nm, sw->n + nv, DECK_MAXLIST);
            return;
        }
        for (i = 0; i < nv; i++)
            sw->v[sw->n++] = v[i];
    } else {
        double a = 0, b = 0;
        int n = 0, ok;
        ok = getr2(r, c, 2, "START", nm, 1, 0, rng, &a);
        if (ok && mode == DECK_LOG && !(a > 0)) {
            fld_err(r, c, 2, "START", "START > 0 for LOG spacing (use LIN or LIST)");
            ok = 0;
        }
        if (getr2(r, c, 3, "END", nm, 1, 0, rng, &b)) {
            if (mode == DECK_LOG && !(b > 0)) {
                fld_err(r, c, 3, "END", "END > 0 for LOG spacing (use LIN or LIST)");
                ok = 0;
            }
        } else
            ok = 0;
        ok &= geti(r, c, 4, "COUNT", 1, 0, 1, &n);
        blank_from(r, c, 5);
        if (!ok || (sw = sweep_new(r, d, c, nm, mode)) == NULL)
            return;
        sw->v[0] = a;
        sw->v[1] = b;
        sw->n = n;
    }
}

/* ------------------------------------------------------------------ lines */

/* The card name for messages about the line s[0..n): its first word
 * upper-cased (printable, at most 10 characters), or DECK. */
static void line_label(const char *s, size_t n, char *lab)
{
    size_t i = 0, k = 0;
    while (i < n && i < FW && s[i] == ' ')
        i++;
    while (i < n && k < FW) {
        unsigned char ch = (unsigned char)s[i++];
        if (ch <= ' ' || ch >= 0x7f || ch == '$' || ch == ',')
            break;
        lab[k++] = (char)toupper(ch);
    }
    lab[k] = '\0';
    if (k == 0)
        strcpy(lab, "DECK");
}

/* Note a card of kind id on line (even one too broken to read), so that
 * it is neither reported missing nor its absence blamed elsewhere. */
static void note_card(reader *r, int id, int line)
{
    if (id < 0 || id == C_END)
        return;
    if (!r->first[id])
        r->first[id] = line;
    r->last[id] = line;
}

/* Note that a misspelled keyword on line was taken for card id (-1:
 * none): the mistake is reported there, not again as a missing card. */
static void guess_card(reader *r, int id, int line)
{
    if (id >= 0 && !r->guess[id])
        r->guess[id] = line;
}

/* Card id was given, or a misspelling of it reported. */
static int seen(const reader *r, int id)
{
    return r->first[id] || r->guess[id];
}

/* A free-format line, s[0..n) before any $ comment, its first comma in
 * column col (0-based): "MATERIAL, 0.1, 0.49" as CalculiX users type, or
 * "LOAD      0,012".  Every field after the comma would be wrong in its
 * own way: one error per line instead, the format explained on the
 * deck's first such line, with the line laid out in columns when it can
 * be.  lab is the keyword before the comma. */
static void comma_err(reader *r, int line, const char *lab, const char *s,
                      size_t n, size_t col)
{
    char ex[NCOL + 1], why[96] = "";
    size_t pos = 0, len, b;
    int id = card_lookup(lab), nf = -1, fit = id >= 0 && id != C_TITLE;
    const char *sug = id < 0 ? deck_suggest(lab, card_name, NCARD) : NULL;

    /* laid out only when the comma follows the keyword ("LOAD      0,012"
     * is a decimal comma, not free format) */
    while (pos < n && s[pos] == ' ')
        pos++;
    while (pos < n && s[pos] != ' ' && s[pos] != ',')
        pos++;
    for (b = pos; b < col && s[b] == ' '; b++)
        ;
    fit &= b == col;
    pos = 0;

    if (id >= 0 && id != C_END)
        note_card(r, id, line);
    else
        guess_card(r, id >= 0 ? id : sug ? card_lookup(sug) : -1, line);
    if (id < 0)
        snprintf(why, sizeof why, "; nor is \"%s\" a card%s%s%s", lab,
                 sug ? " (did you mean " : "", sug ? sug : "", sug ? "?)" : "");
    if (r->comma_line) {
        rd_err(r, line, lab, "comma in column %lu, expected fixed 10-column "
               "fields without commas (see line %d)%s", (unsigned long)col + 1,
               r->comma_line, why);
        return;
    }
    r->comma_line = line;
    /* the words between commas and blanks (",," leaves a field blank) into
     * fixed columns, each value right-justified in 9 (a 10th would touch
     * the field before) */
    ex[0] = '\0';
    while (fit && pos < n) {
        size_t a;
        while (pos < n && s[pos] == ' ')
            pos++;
        if (pos == n)
            break;
        for (a = pos; pos < n && s[pos] != ',' && s[pos] != ' '; pos++)
            ;
        len = strlen(ex);
        if (nf >= NFIELD || pos - a >= (nf < 0 ? (size_t)FW + 1 : (size_t)FW))
            fit = 0;
        else if (nf < 0)
            snprintf(ex, sizeof ex, "%-10.*s", (int)(pos - a), s + a);
        else
            snprintf(ex + len, sizeof ex - len, "%10.*s", (int)(pos - a), s + a);
        nf++;
        while (pos < n && s[pos] == ' ')
            pos++;
        if (pos < n && s[pos] == ',')
            pos++;
    }
    len = strlen(ex);
    while (len > 0 && ex[len - 1] == ' ')
        ex[--len] = '\0';
    rd_err(r, line, lab, "comma in column %lu, expected fixed columns: cards "
           "are not free format, commas separate nothing (nor are they decimal "
           "points); the keyword goes in columns 1-10, each value in its own "
           "10-column field (11-20, 21-30, ..., 71-80)%s%s%s%s",
           (unsigned long)col + 1, fit && nf > 0 ? ", as in \"" : "",
           fit && nf > 0 ? ex : "", fit && nf > 0 ? "\"" : "", why);
}

typedef void (*card_fn)(reader *, deck_t *, const cardline *);

static const card_fn card_read[NCARD] = {
    NULL, card_material, card_indenter, card_adhesion, card_load,
    card_approach, card_sliding, card_mesh, card_solver, card_output,
    card_prony, card_sweep, card_runin, NULL
};

/* Read the line s[0..n) (line end removed) into d. */
static void do_line(reader *r, deck_t *d, const char *s, size_t n)
{
    const char *dollar = memchr(s, '$', n);
    size_t cend = dollar ? (size_t)(dollar - s) : n; /* end of the part before $ */
    size_t i, last, nc, wl;
    int line = r->nline, id, k, bad = 0;
    char code[NCOL + 1], lab[FW + 1];
    cardline c;

    /* Characters: before $ only printable ASCII; a comment may hold
     * anything but control characters (tabs there are harmless). */
    for (i = 0; i < n; i++) {
        unsigned char ch = (unsigned char)s[i];
        const char *what = NULL;
        if (ch == '\t') {
            if (i < cend)
                what = "tab character";
        } else if (ch < 0x20 || ch == 0x7f)
            what = "control character";
        else if (ch >= 0x80 && i < cend)
            what = "non-ASCII byte";
        if (!what)
            continue;
        r->ncard++;
        line_label(s, i, lab);
        id = card_lookup(lab);
        note_card(r, id, line);
        if (ch == '\t')
            rd_err(r, line, id >= 0 ? lab : "DECK", "tab character in column %lu, "
                   "expected blanks (fields are counted in columns)",
                   (unsigned long)i + 1);
        else
            rd_err(r, line, id >= 0 ? lab : "DECK", "%s 0x%02X in column %lu, "
                   "expected printable ASCII text%s", what, (unsigned)ch,
                   (unsigned long)i + 1, ch >= 0x80 ? " (other characters "
                   "may appear only in $ comments)" : " (is this a text file?)");
        return;
    }

    last = cend;
    while (last > 0 && s[last - 1] == ' ')
        last--;
    if (last == 0)
        return;                    /* blank line or comment */
    r->ncard++;
    line_label(s, last, lab);
    {
        const char *comma = memchr(s, ',', last);
        size_t a = 0, b;
        while (s[a] == ' ')
            a++;
        for (b = a; b < last && s[b] != ' '; b++)
            ;
        /* a TITLE is text: commas welcome */
        if (comma && !(b - a == 5 && card_lookup(lab) == C_TITLE)) {
            comma_err(r, line, lab, s, last, (size_t)(comma - s));
            return;
        }
    }
    if (last > NCOL) {
        size_t m = last - NCOL;
        rd_err(r, line, lab, "text past column 80: \"%.*s%s\" (%lu more "
               "columns), expected at most 80 columns before a $ comment",
               (int)(m > 20 ? 20 : m), s + NCOL, m > 20 ? "..." : "",
               (unsigned long)m);
    }
    nc = last > NCOL ? NCOL : last;
    memcpy(code, s, nc);
    memset(code + nc, ' ', NCOL - nc);
    code[NCOL] = '\0';

    /* The keyword: left-justified in columns 1-10, alone there. */
    if (code[0] == ' ') {
        for (i = 0; code[i] == ' '; i++)
            ;
        if (i >= FW) {
            rd_err(r, line, "DECK", "no keyword in columns 1-10, expected a "
                   "card keyword starting in column 1");
            return;
        }
        id = card_lookup(lab);
        note_card(r, id, line);
        rd_err(r, line, lab, "keyword \"%s\" starts in column %lu, expected "
               "the keyword to start in column 1", lab, (unsigned long)i + 1);
        return;
    }
    for (wl = 0; wl < NCOL && code[wl] != ' '; wl++)
        ;
    if (wl > FW) {
        for (id = 0; id < NCARD; id++)
            if (!strncmp(lab, card_name[id], strlen(card_name[id])))
                note_card(r, id, line);
        rd_err(r, line, lab, "keyword \"%.*s\" runs past column 10, expected "
               "the keyword in columns 1-10 and the fields from column 11",
               (int)wl, code);
        return;
    }
    id = card_lookup(lab);
    for (i = wl; i < FW && code[i] == ' '; i++)
        ;
    if (i < FW) {
        size_t j = i;
        while (j < NCOL && code[j] != ' ')
            j++;
        note_card(r, id, line);
        rd_err(r, line, lab, "text \"%.*s\" starts in column %lu, expected the "
               "keyword alone in columns 1-10 (fields start in column 11)",
               (int)(j - i), code + i, (unsigned long)i + 1);
        return;
    }
    if (id < 0) {
        const char *sug = deck_suggest(lab, card_name, NCARD);
        char all[160];
        guess_card(r, sug ? card_lookup(sug) : -1, line);
        word_list(card_name, NCARD, all, sizeof all);
        if (sug)
            rd_err(r, line, lab, "unknown card \"%s\", did you mean %s?", lab, sug);
        else
            rd_err(r, line, lab, "unknown card \"%s\", expected one of %s", lab, all);
        return;
    }
    if (id == C_END) {
        for (i = FW; i < NCOL && code[i] == ' '; i++)
            ;
        if (i < NCOL)
            rd_err(r, line, lab, "text \"%.*s\" after END, expected nothing "
                   "(comments start with $)", (int)(nc - i), code + i);
        r->ended = line;
        return;
    }
    if (!card_repeat[id] && r->first[id]) {
        rd_err(r, line, lab, "card given again (first on line %d), expected "
               "one %s card", r->first[id], lab);
        return;
    }
    note_card(r, id, line);
    if (id == C_TITLE) {
        size_t t = nc > FW ? nc - FW : 0;
        while (t > 0 && code[FW + t - 1] == ' ')
            t--;                   /* a line cut at column 80 may end in blanks */
        memcpy(d->title, code + FW, t);
        d->title[t] = '\0';
        return;
    }

    /* A value must sit inside its field: no text across a boundary. */
    for (k = 2; k <= NFIELD; k++) {
        size_t a = (size_t)(FW * k - 1), b = a + 1, i0 = a, i1 = b;
        if (code[a] == ' ' || code[b] == ' ')
            continue;
        while (i0 > 0 && code[i0 - 1] != ' ')
            i0--;
        while (i1 + 1 < NCOL && code[i1 + 1] != ' ')
            i1++;
        rd_err(r, line, lab, "text \"%.*s\" runs across the boundary of columns "
               "%lu and %lu, expected each value inside its field (columns "
               "11-20, 21-30, ..., 71-80)", (int)(i1 - i0 + 1), code + i0,
               (unsigned long)a + 1, (unsigned long)b + 1);
        bad = 1;
    }
    if (bad)
        return;

    c.line = line;
    c.card = card_name[id];
    for (k = 0; k < NFIELD; k++) {
        const char *f = code + FW * (k + 1);
        size_t a = 0, b = FW;
        while (a < b && f[a] == ' ')
            a++;
        while (b > a && f[b - 1] == ' ')
            b--;
        memcpy(c.f[k], f + a, b - a);
        c.f[k][b - a] = '\0';
    }
    card_read[id](r, d, &c);
}

/* The checks that involve several cards, once the deck is read. */
static void finish(reader *r, deck_t *d)
{
    int line = r->nline > 0 ? r->nline : 1, s, i;
    double ntask = 1;              /* in double: the counts may be huge */

    if (r->ncard == 0) {
        rd_err(r, line, "DECK", "empty deck (no cards), expected at least "
               "MATERIAL, INDENTER, LOAD or APPROACH, and END");
        return;
    }
    /* a card whose keyword was misspelled is not missing as well */
    if (!r->ended && !r->guess[C_END])
        rd_err(r, line, "END", "missing END card, expected END after the last card");
    if (!seen(r, C_MATERIAL))
        rd_err(r, line, "MATERIAL", "missing card, expected a MATERIAL card "
               "(fields E0/EINF NU)");
    if (!seen(r, C_INDENTER))
        rd_err(r, line, "INDENTER", "missing card, expected an INDENTER card "
               "(field R/EPS)");
    if (!seen(r, C_LOAD) && !seen(r, C_APPROACH) && !r->guess[C_SLIDING] &&
        !(d->sliding && d->has_delta_fix))
        rd_err(r, line, "DECK", "neither LOAD nor APPROACH given, expected one "
               "of them (LOAD: force control, APPROACH: displacement control)");
    if (r->first[C_LOAD] && r->first[C_APPROACH]) {
        int l = r->first[C_LOAD], a = r->first[C_APPROACH];
        if (a > l)
            rd_err(r, a, "APPROACH", "given together with LOAD (line %d), expected "
                   "one of them: APPROACH is displacement controlled, LOAD is "
                   "force controlled", l);
        else
            rd_err(r, l, "LOAD", "given together with APPROACH (line %d), expected "
                   "one of them: APPROACH is displacement controlled, LOAD is "
                   "force controlled", a);
    }
    if (d->sliding && d->has_delta_fix && r->first[C_LOAD])
        rd_err(r, r->first[C_SLIDING], "SLIDING", "field 7 (DELTA/EPS) is given "
               "together with LOAD (line %d), expected one of them (LOAD: force "
               "control, DELTA/EPS: fixed approach)", r->first[C_LOAD]);
    if (r->first[C_RUNIN] && !seen(r, C_SLIDING))
        rd_err(r, r->first[C_RUNIN], "RUNIN", "given without SLIDING, expected "
               "a SLIDING card (RUNIN sets the run-in of a sliding run)");
    if (d->sliding && !d->has_delta_fix && !seen(r, C_LOAD))
        rd_err(r, r->first[C_SLIDING], "SLIDING", "neither LOAD nor field 7 "
               "(DELTA/EPS) given, expected a LOAD card (force control) or "
               "DELTA/EPS (a fixed approach)");

    if (d->nprony > 0) {
        double sum = 0;
        int e0swept = sweep_find(d, "E0/EINF") < d->nsweep;
        for (i = 0; i < d->nprony; i++)
            sum += d->prony_w[i];
        if (fabs(sum - 1) > 1e-6)
            rd_err(r, r->last[C_PRONY], "PRONY", "the WEIGHTs of the %d arms sum "
                   "to %.9G, expected 1 (within 1E-6)", d->nprony, sum);
        if (!e0swept && d->e0_einf >= 1 && !r->guess[C_MATERIAL])
            rd_err(r, r->first[C_PRONY], "PRONY", "arms given with E0/EINF = 1 "
                   "(elastic), expected E0/EINF < 1 on the MATERIAL card");
    }

    for (s = 0; s < d->nsweep; s++) {
        const deck_sweep *sw = &d->sweep[s];
        const char *need = NULL;
        if (!strcmp(sw->name, "FN_HAT") && !seen(r, C_LOAD))
            need = "LOAD";
        else if (!strcmp(sw->name, "MU_T") && !seen(r, C_ADHESION))
            need = "ADHESION";
        else if (!strcmp(sw->name, "STROKE/EPS") && !seen(r, C_SLIDING))
            need = "SLIDING";
        else if (!strcmp(sw->name, "V_HAT") && !seen(r, C_SLIDING)
                 && !seen(r, C_APPROACH))
            need = "SLIDING or APPROACH";
        if (need)
            rd_err(r, r->sweep_line[s], "SWEEP", "field 1 (NAME) is \"%s\", "
                   "expected a field of a card in the deck (%s needs the %s card)",
                   sw->name, sw->name, need);
        if (d->nprony > 0 && !strcmp(sw->name, "E0/EINF")) {
            int n = sw->mode == DECK_LIST ? sw->n : 2;
            for (i = 0; i < n && sw->v[i] < 1; i++)
                ;
            if (i < n)
                rd_err(r, r->sweep_line[s], "SWEEP", "E0/EINF swept up to 1 "
                       "(elastic) with PRONY arms, expected E0/EINF < 1");
        }
        if (sw->n > 0)
            ntask *= sw->n;
    }
    if (ntask > MAXTASK)
        rd_err(r, r->last[C_SWEEP], "SWEEP", "more than %ld tasks, expected at "
               "most %ld (one job array)", MAXTASK, MAXTASK);
}

/* ------------------------------------------------------------------- API */

/* Copy name into d->path, cut to fit. */
static void set_path(deck_t *d, const char *name)
{
    size_t n = strlen(name);
    if (n >= sizeof d->path)
        n = sizeof d->path - 1;
    memcpy(d->path, name, n);
    d->path[n] = '\0';
}

/* Fill d with every default (no card given). */
void deck_defaults(deck_t *d)
{
    memset(d, 0, sizeof *d);       /* unused list entries are 0: decks compare */
    d->e0_einf = 1.0;
    d->nu = 0.49;
    d->r = 100.0;
    d->mu_t = 1.0;
    d->dmin = -10.0;
    d->v_app = 1.0;
    d->ncycles = 5;
    d->wtol = 1e-3;
    d->velprof = DECK_STEP;
    d->growth = 1.3;
    d->bbar = 1;
    d->solver = DECK_SURFACE;
    d->epsabs = 1e-10;
    d->epsrel = 1e-8;
    d->maxit = 50;
    d->ncut = 8;
    d->eta = 1e-4;
    d->every = 1;
}

/* Read a deck held in memory (len bytes) into d; see deck.h. */
int deck_read_mem(const char *name, const char *buf, size_t len, deck_t *d,
                  FILE *err)
{
    reader r;
    size_t pos = 0;

    memset(&r, 0, sizeof r);
    r.name = name ? name : "deck";
    r.err = err;
    deck_defaults(d);
    set_path(d, r.name);
    while (buf && pos < len) {
        const char *nl = memchr(buf + pos, '\n', len - pos);
        size_t end = nl ? (size_t)(nl - buf) : len, n = end - pos;
        if (n > 0 && buf[end - 1] == '\r')
            n--;                   /* CRLF reads as LF */
        r.nline++;
        do_line(&r, d, buf + pos, n);
        if (r.ended)
            break;                 /* anything after END is ignored */
        pos = end + 1;
    }
    finish(&r, d);
    return r.nerr;
}

/* Report that the file path cannot be read as a deck; returns 1. */
static int file_err(const char *path, deck_t *d, FILE *err, const char *what,
                    const char *why)
{
    reader r;
    memset(&r, 0, sizeof r);
    r.name = path;
    r.err = err;
    deck_defaults(d);
    set_path(d, path);
    rd_err(&r, 1, "DECK", "%s%s, expected %s", what, why,
           "a readable deck file (a text file of 80-column cards)");
    return r.nerr;
}

/* Read the deck at path into d; see deck.h. */
int deck_read(const char *path, deck_t *d, FILE *err)
{
    FILE *f;
    char *buf = NULL, *nb;
    size_t len = 0, cap = 0, got;
    int nerr;

    errno = 0;
    if ((f = fopen(path, "rb")) == NULL)
        return file_err(path, d, err, "cannot open the file: ", strerror(errno));
    for (;;) {
        if (len == cap) {          /* read one byte past the limit to see it */
            if (len > (size_t)MAXBYTES) {
                fclose(f);
                free(buf);
                return file_err(path, d, err, "the file is larger than 64 MiB", "");
            }
            cap = cap ? 2 * cap : 65536;
            if (cap > (size_t)MAXBYTES + 1)
                cap = (size_t)MAXBYTES + 1;
            if ((nb = realloc(buf, cap + 1)) == NULL) {
                fclose(f);
                free(buf);
                return file_err(path, d, err, "out of memory reading the file", "");
            }
            buf = nb;
        }
        got = fread(buf + len, 1, cap - len, f);
        len += got;
        if (got == 0)
            break;
    }
    if (ferror(f)) {
        int e = errno;
        fclose(f);
        free(buf);
        return file_err(path, d, err, "cannot read the file: ",
                        e ? strerror(e) : "read error");
    }
    fclose(f);
    nerr = deck_read_mem(path, buf, len, d, err);
    free(buf);
    return nerr;
}

/* ------------------------------------------------------------------- echo */

/* Drop trailing zeros of a decimal fraction, and a bare point. */
static void trim_zeros(char *s)
{
    size_t n = strlen(s);
    if (!strchr(s, '.'))
        return;
    while (n > 0 && s[n - 1] == '0')
        s[--n] = '\0';
    if (n > 0 && s[n - 1] == '.')
        s[--n] = '\0';
}

/* x as a text of at most 9 characters (a field with a leading blank) that
 * reads back to x, with the fewest significant digits that do: in fixed
 * notation (0.5 as .5 if that is needed to fit) unless the E form with a
 * short exponent is more than 2 characters shorter (1E-8, not .00000001).
 * When no such text reads back, the most precise one that fits.  out has
 * room for 16 bytes.  Returns 1 when out reads back to x, else 0. */
static int fmt_real9(double x, char *out)
{
    int p;
    strcpy(out, "0");
    for (p = 1; p <= 17; p++) {
        char e[40], f[40], g[40], *m, *q;
        const char *pick;
        int ex;
        size_t lf;
        snprintf(e, sizeof e, "%.*E", p - 1, x);
        m = strchr(e, 'E');
        ex = atoi(m + 1);

        /* E form: mantissa without trailing zeros, exponent without + and 0s */
        q = m + 1;
        *m = '\0';
        trim_zeros(e);
        if (*q == '+')
            q++;
        snprintf(g, sizeof g, "%.20sE%s", e, *q == '-' ? "-" : "");
        if (*q == '-')
            q++;
        while (*q == '0' && q[1])
            q++;
        strncat(g, q, sizeof g - strlen(g) - 1);

        /* fixed form, only tried where it can fit */
        f[0] = '\0';
        if (ex >= -8 && ex <= 8) {
            snprintf(f, sizeof f, "%.*f", p - 1 - ex > 0 ? p - 1 - ex : 0, x);
            trim_zeros(f);
            if (strlen(f) > 9 && !strncmp(f, "0.", 2))
                memmove(f, f + 1, strlen(f));
            else if (strlen(f) > 9 && !strncmp(f, "-0.", 3))
                memmove(f + 1, f + 2, strlen(f + 1));
        }
        lf = strlen(f);
        pick = f[0] && lf <= 9 && lf <= strlen(g) + 2 ? f : g;
        if (strlen(pick) > 9)
            pick = f[0] && lf <= 9 ? f : NULL;
        if (pick) {
            strcpy(out, pick);
            if (strtod(pick, NULL) == x)
                return 1;
        }
    }
    return 0;
}

/* x as the shortest text of at most maxw (9 or 10) characters that reads
 * back to x, among the forms fmt_real9 writes and the E form with an
 * integer mantissa (-12345E-9 for -1.2345E-5): 0 when there is none. */
static int fmt_exact(double x, char *out, size_t maxw)
{
    int p;
    for (p = 1; p <= 17; p++) {
        char e[40], c[3][40], *m, *pt;
        int ex, k, best = -1;
        size_t nd;
        snprintf(e, sizeof e, "%.*E", p - 1, x);
        m = strchr(e, 'E');
        ex = atoi(m + 1);
        *m = '\0';
        trim_zeros(e);             /* "-1.2345": sign, digits, maybe a point */
        /* normalized E form */
        snprintf(c[0], sizeof c[0], "%.24sE%d", e, ex);
        /* integer mantissa */
        pt = strchr(e, '.');
        nd = 0;
        if (pt) {
            nd = strlen(pt + 1);
            memmove(pt, pt + 1, strlen(pt));
        }
        snprintf(c[1], sizeof c[1], "%.24sE%d", e, ex - (int)nd);
        /* fixed, without the 0 before the point */
        c[2][0] = '\0';
        if (ex >= -9 && ex <= 9) {      /* beyond, more than 10 characters */
            snprintf(c[2], sizeof c[2], "%.*f", p - 1 - ex > 0 ? p - 1 - ex : 0, x);
            trim_zeros(c[2]);
            if (!strncmp(c[2], "0.", 2))
                memmove(c[2], c[2] + 1, strlen(c[2]));
            else if (!strncmp(c[2], "-0.", 3))
                memmove(c[2] + 1, c[2] + 2, strlen(c[2] + 1));
        }
        for (k = 0; k < 3; k++)
            if (c[k][0] && strlen(c[k]) <= maxw && strtod(c[k], NULL) == x
                && (best < 0 || strlen(c[k]) < strlen(c[best])))
                best = k;
        if (best >= 0) {
            strcpy(out, c[best]);
            return 1;
        }
    }
    return 0;
}

/* x as a field text that reads back to x: fmt_real9's (the usual look),
 * else the shortest exact text of at most 9 characters, else of 10 (a
 * 10-character field needs blanks in its neighbours' columns next to it:
 * put_card lays them out, or falls back to fmt_real9's closest text).
 * out has room for 16 bytes. */
static void fmt_real(double x, char *out)
{
    char t[16];
    if (fmt_real9(x, out))
        return;
    if (fmt_exact(x, t, 9) || fmt_exact(x, t, FW))
        strcpy(out, t);
}

/* Print one card: a comment naming its n fields, then the fields. */
static void put_card(FILE *out, const char *kw, int n, const char *const *names,
                     char val[][16])
{
    char head[NCOL + 1];
    int i, j, last = n, end, off[NFIELD];
    size_t len[NFIELD];
    /* names right-justified over their fields, but kept a blank apart
     * when a name fills its 10 columns (V_HAT STROKE/EPS) */
    memset(head, ' ', sizeof head);
    head[0] = '$';
    for (i = n - 1; i >= 0; i--) {
        size_t ln = strlen(names[i]);
        end = FW * (i + 2);        /* one past the field's last column */
        if (i + 1 < n && strlen(names[i + 1]) >= FW)
            end--;
        memcpy(head + end - (int)ln, names[i], ln);
    }
    head[FW * (n + 1)] = '\0';
    fprintf(out, "%s\n", head);
    while (last > 0 && !val[last - 1][0])
        last--;
    /* Values right-justified.  Two fields may not touch (the reader takes
     * that for one value across a boundary): a value filling its 10
     * columns needs the field before it to end in a blank, so that field
     * moves one column left, and so on leftwards while the moved one then
     * touches its own left neighbour.  Where that cannot be done, the
     * 10-character value is written in 9 (the closest that fits). */
    for (;;) {
        int bad = -1;
        for (i = 0; i < last; i++) {
            len[i] = strlen(val[i]);
            off[i] = FW - (int)len[i];
        }
        for (i = 1; i < last && bad < 0; i++) {
            if (len[i] < FW)
                continue;
            for (j = i - 1; j >= 0; j--) {
                if (len[j] == 0 || off[j] + (int)len[j] < FW)
                    break;         /* ends in a blank already */
                if (len[j] >= FW) {
                    bad = i;
                    break;
                }
                off[j]--;
                if (off[j] > 0 || j == 0 || len[j - 1] == 0 ||
                    off[j - 1] + (int)len[j - 1] < FW)
                    break;         /* it keeps a blank before it */
            }
        }
        if (bad < 0)
            break;
        fmt_real9(strtod(val[bad], NULL), val[bad]);
    }
    fprintf(out, "%-10s", kw);
    for (i = 0; i < last; i++)
        fprintf(out, "%*s%s%*s", off[i], "", val[i], FW - off[i] - (int)len[i], "");
    fputc('\n', out);
}

/* Write d as a deck with every default filled in; it reads back to d. */
void deck_echo(const deck_t *d, FILE *out)
{
    char v[NFIELD][16];
    int i, s;

    fprintf(out, "$ recip deck, every default filled in\n");
    if (d->title[0])
        fprintf(out, "TITLE     %s\n", d->title);
    {
        static const char *const nm[] = { "E0/EINF", "NU" };
        fmt_real(d->e0_einf, v[0]);
        fmt_real(d->nu, v[1]);
        put_card(out, "MATERIAL", 2, nm, v);
    }
    {
        static const char *const nm[] = { "R/EPS" };
        fmt_real(d->r, v[0]);
        put_card(out, "INDENTER", 1, nm, v);
    }
    if (d->adhesion) {
        static const char *const nm[] = { "MU_T", "CUTOFF/EPS" };
        fmt_real(d->mu_t, v[0]);
        fmt_real(d->cutoff, v[1]);
        put_card(out, "ADHESION", 2, nm, v);
    }
    if (d->load) {
        static const char *const nm[] = { "FN_HAT" };
        fmt_real(d->fn_hat, v[0]);
        put_card(out, "LOAD", 1, nm, v);
    }
    if (d->approach) {
        static const char *const nm[] = { "DMAX/EPS", "DMIN/EPS", "V_HAT",
                                          "DSTEP/EPS" };
        fmt_real(d->dmax, v[0]);
        fmt_real(d->dmin, v[1]);
        fmt_real(d->v_app, v[2]);
        fmt_real(d->dstep, v[3]);
        put_card(out, "APPROACH", 4, nm, v);
    }
    if (d->sliding) {
        static const char *const nm[] = { "V_HAT", "STROKE/EPS", "NCYCLES",
                                          "DSTEP/EPS", "WTOL", "PROFILE",
                                          "DELTA/EPS" };
        fmt_real(d->v_hat, v[0]);
        fmt_real(d->stroke, v[1]);
        snprintf(v[2], sizeof v[2], "%d", d->ncycles);
        fmt_real(d->sstep, v[3]);
        fmt_real(d->wtol, v[4]);
        strcpy(v[5], w_prof[d->velprof == DECK_SINE]);
        v[6][0] = '\0';
        if (d->has_delta_fix)
            fmt_real(d->delta_fix, v[6]);
        put_card(out, "SLIDING", 7, nm, v);
    }
    if (d->sliding) {
        static const char *const nm[] = { "TRAVEL/EPS", "MODE" };
        fmt_real(d->runin, v[0]);
        strcpy(v[1], w_runin[d->runin_full != 0]);
        put_card(out, "RUNIN", 2, nm, v);
    }
    {
        static const char *const nm[] = { "H/EPS", "WIDTH/EPS", "DEPTH/EPS",
                                          "GROWTH", "FINE/EPS", "BBAR" };
        fmt_real(d->h, v[0]);
        fmt_real(d->width, v[1]);
        fmt_real(d->depth, v[2]);
        fmt_real(d->growth, v[3]);
        fmt_real(d->fine, v[4]);
        strcpy(v[5], w_bbar[d->bbar != 0]);
        put_card(out, "MESH", 6, nm, v);
    }
    {
        static const char *const nm[] = { "PATH", "EPSABS", "EPSREL", "MAXIT",
                                          "NCUT", "ETA" };
        strcpy(v[0], w_path[d->solver == DECK_FULL]);
        fmt_real(d->epsabs, v[1]);
        fmt_real(d->epsrel, v[2]);
        snprintf(v[3], sizeof v[3], "%d", d->maxit);
        snprintf(v[4], sizeof v[4], "%d", d->ncut);
        fmt_real(d->eta, v[5]);
        put_card(out, "SOLVER", 6, nm, v);
    }
    {
        static const char *const snap[] = { "WHAT", "T_HAT", "T_HAT", "T_HAT",
                                            "T_HAT", "T_HAT", "T_HAT" };
        static const char *const vtk[] = { "WHAT", "STEP", "STEP", "STEP",
                                           "STEP", "STEP", "STEP" };
        static const char *const every[] = { "WHAT", "N" };
        for (i = 0; i < d->nsnap; i += 6) {
            int j, n = d->nsnap - i < 6 ? d->nsnap - i : 6;
            strcpy(v[0], "SNAP");
            for (j = 0; j < n; j++)
                fmt_real(d->snap[i + j], v[j + 1]);
            put_card(out, "OUTPUT", n + 1, snap, v);
        }
        for (i = 0; i < d->nsnapx; i += 6) {
            static const char *const snapx[] = { "WHAT", "TRAVEL/EPS", "TRAVEL/EPS",
                                                 "TRAVEL/EPS", "TRAVEL/EPS",
                                                 "TRAVEL/EPS", "TRAVEL/EPS" };
            int j, n = d->nsnapx - i < 6 ? d->nsnapx - i : 6;
            strcpy(v[0], "SNAPX");
            for (j = 0; j < n; j++)
                fmt_real(d->snapx[i + j], v[j + 1]);
            put_card(out, "OUTPUT", n + 1, snapx, v);
        }
        strcpy(v[0], "EVERY");
        snprintf(v[1], sizeof v[1], "%d", d->every);
        put_card(out, "OUTPUT", 2, every, v);
        for (i = 0; i < d->nvtk; i += 6) {
            int j, n = d->nvtk - i < 6 ? d->nvtk - i : 6;
            strcpy(v[0], "VTK");
            for (j = 0; j < n; j++)
                snprintf(v[j + 1], sizeof v[j + 1], "%d", (int)d->vtk[i + j]);
            put_card(out, "OUTPUT", n + 1, vtk, v);
        }
    }
    for (i = 0; i < d->nprony; i++) {
        static const char *const nm[] = { "WEIGHT", "TAU/TAU" };
        fmt_real(d->prony_w[i], v[0]);
        fmt_real(d->prony_tau[i], v[1]);
        put_card(out, "PRONY", 2, nm, v);
    }
    for (s = 0; s < d->nsweep; s++) {
        static const char *const list[] = { "NAME", "MODE", "VALUE", "VALUE",
                                            "VALUE", "VALUE", "VALUE" };
        static const char *const range[] = { "NAME", "MODE", "START", "END",
                                             "COUNT" };
        const deck_sweep *sw = &d->sweep[s];
        strcpy(v[0], sw->name);
        if (sw->mode == DECK_LIST) {
            strcpy(v[1], "LIST");
            for (i = 0; i < sw->n; i += 5) {
                int j, n = sw->n - i < 5 ? sw->n - i : 5;
                for (j = 0; j < n; j++)
                    fmt_real(sw->v[i + j], v[j + 2]);
                put_card(out, "SWEEP", n + 2, list, v);
            }
        } else {
            strcpy(v[1], w_mode[sw->mode == DECK_LIN ? 2 : 1]);
            fmt_real(sw->v[0], v[2]);
            fmt_real(sw->v[1], v[3]);
            snprintf(v[4], sizeof v[4], "%d", sw->n);
            put_card(out, "SWEEP", 5, range, v);
        }
    }
    fprintf(out, "END\n");
}

/* ----------------------------------------------------------------- sweeps */

/* Number of tasks of the sweep (1 without SWEEP; LONG_MAX if that
 * overflows, which a deck read without errors never does). */
long deck_ntasks(const deck_t *d)
{
    long n = 1;
    int s;
    for (s = 0; s < d->nsweep; s++) {
        long m = d->sweep[s].n > 0 ? d->sweep[s].n : 0;
        if (m > 0 && n > LONG_MAX / m)
            return LONG_MAX;
        n *= m;
    }
    return n;
}

/* Value i of the sweep sw (0 <= i < sw->n); the ends exactly as given. */
static double sweep_value(const deck_sweep *sw, long i)
{
    double a = sw->v[0], b = sw->v[1], t;
    if (sw->mode == DECK_LIST)
        return sw->v[i];
    if (sw->n <= 1 || i == 0)
        return a;
    if (i == sw->n - 1)
        return b;
    t = (double)i / (double)(sw->n - 1);
    return sw->mode == DECK_LOG ? a * pow(b / a, t) : a + (b - a) * t;
}

/* Set the swept fields of d to their values for task k; see deck.h. */
int deck_task(deck_t *d, long k)
{
    int s;
    if (k < 0 || k >= deck_ntasks(d))
        return -1;
    for (s = d->nsweep - 1; s >= 0; s--) {  /* the last name varies fastest */
        const deck_sweep *sw = &d->sweep[s];
        double x = sweep_value(sw, k % sw->n);
        const char *nm = sw->name;
        k /= sw->n;
        if (!strcmp(nm, "E0/EINF"))         d->e0_einf = x;
        else if (!strcmp(nm, "NU"))         d->nu = x;
        else if (!strcmp(nm, "R/EPS"))      d->r = x;
        else if (!strcmp(nm, "MU_T"))       d->mu_t = x;
        else if (!strcmp(nm, "FN_HAT"))     d->fn_hat = x;
        else if (!strcmp(nm, "STROKE/EPS")) d->stroke = x;
        else if (!strcmp(nm, "H/EPS"))      d->h = x;
        else if (!strcmp(nm, "V_HAT")) {
            if (d->sliding)
                d->v_hat = x;
            else
                d->v_app = x;
        }
    }
    return 0;
}
