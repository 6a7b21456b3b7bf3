/* deck_card.c -- one card's fields read into the deck: the numbers and
 * words of its 10-column fields, each checked against the schema's range,
 * then the rules between its fields; the repeatable cards (OUTPUT, PRONY,
 * SWEEP) by code of their own.  Part of the reader (deck_read.c); every
 * error names the field, what it holds and what was expected.
 */
#include "deck_reader.h"
#include "suggest.h"

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define INT_FIELD_MAX 999999999   /* an integer must echo with a leading blank */

typedef void (*card_fn)(reader *, deck_t *, const cardline *);
typedef void (*rules_fn)(reader *, deck_t *, const cardline *, unsigned ok);

/* Report field i of c: what it holds, then what was expected. */
static void field_error(reader *r, const cardline *c, int i, const char *fname,
                        const char *expect)
{
    if (c->f[i][0])
        deck_error(r, c->line, c->card, "field %d (%s) is \"%s\", expected %s",
                   i + 1, fname, c->f[i], expect);
    else
        deck_error(r, c->line, c->card, "field %d (%s) is blank, expected %s",
                   i + 1, fname, expect);
}

/* Copy src upper-cased into dst (room for n bytes with the NUL). */
static void upcase(char *dst, const char *src, size_t n)
{
    size_t i;
    for (i = 0; i + 1 < n && src[i]; i++)
        dst[i] = (char)toupper((unsigned char)src[i]);
    dst[i] = '\0';
}

/* ---------------------------------------------------------------- numbers */

/* Parse the Fortran number s (blanks trimmed, at most 10 characters):
 * [+-] digits [. digits] [E|D [+-] digits], a digit somewhere in the
 * mantissa.  Returns NULL with *v set, or the phrase saying what was
 * expected. */
static const char *parse_num(const char *s, double *v)
{
    char buf[2 * FIELD_WIDTH + 2], up[FIELD_WIDTH + 2], *end;
    size_t i = 0, k = 0, n = strlen(s);
    int nd = 0, nz = 0, ne = 0;
    double x;

    if (n > FIELD_WIDTH)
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

/* ----------------------------------------------------------------- fields */

/* Field i of c as a real called label, in the range of field rf (named
 * in the message): sets *v (def when blank and optional) and returns 1,
 * or reports and returns 0 leaving *v alone. */
static int get_real(reader *r, const cardline *c, int i, const char *label,
                    const deck_field *rf, int req, double def, double *v)
{
    const char *why;
    char need[96];
    double x = 0;
    if (!c->f[i][0]) {
        if (req) {
            field_error(r, c, i, label, "a value (this field has no default)");
            return 0;
        }
        *v = def;
        return 1;
    }
    if ((why = parse_num(c->f[i], &x)) != NULL) {
        field_error(r, c, i, label, why);
        return 0;
    }
    if (!deck_field_in_range(rf, x)) {
        deck_field_range(rf, need, sizeof need);
        field_error(r, c, i, label, need);
        return 0;
    }
    *v = x;
    return 1;
}

/* Field i of c as the integer field f: sets *v (def when blank and
 * optional) and returns 1, or reports and returns 0.  "3." and "3.0" are
 * integers. */
static int get_int(reader *r, const cardline *c, int i, const deck_field *f,
                   int req, int def, int *v)
{
    char need[96];
    double x = 0;
    if (!c->f[i][0]) {
        if (req) {
            field_error(r, c, i, f->name, "a value (this field has no default)");
            return 0;
        }
        *v = def;
        return 1;
    }
    deck_field_range(f, need, sizeof need);
    if (parse_num(c->f[i], &x) != NULL || x != floor(x) || !deck_field_in_range(f, x)) {
        field_error(r, c, i, f->name, need);
        return 0;
    }
    if (x > INT_FIELD_MAX) {
        field_error(r, c, i, f->name, "an integer of at most 9 digits");
        return 0;
    }
    *v = (int)x;
    return 1;
}

/* Field i of c as one of the words of field f (any case): sets *v to its
 * index (def when blank and optional) and returns 1, or reports and
 * returns 0. */
static int get_word(reader *r, const cardline *c, int i, const deck_field *f,
                    int req, int def, int *v)
{
    char up[FIELD_WIDTH + 1], list[160];
    int j;
    if (!c->f[i][0] && !req) {
        *v = def;
        return 1;
    }
    upcase(up, c->f[i], sizeof up);
    for (j = 0; j < f->nwords; j++)
        if (strcmp(up, f->words[j]) == 0) {
            *v = j;
            return 1;
        }
    deck_field_range(f, list, sizeof list);
    field_error(r, c, i, f->name, list);
    return 0;
}

/* Field k of the schema from its card c into d: 1 when read or
 * defaulted, 0 after an error, or when left blank for a SWEEP to set
 * (deck_check reports it if none does). */
static int field_read(reader *r, deck_t *d, const cardline *c, int k)
{
    const deck_field *f = &deck_schema[k];
    int i = f->pos - 1, req = (f->flags & DECK_F_REQ) != 0;
    char *p = (char *)d + f->off;
    if (f->given >= 0) {           /* blank = unused; given but wrong still counts */
        if (!c->f[i][0])
            return 1;
        *(int *)((char *)d + f->given) = 1;
    }
    if (!c->f[i][0] && req && (f->flags & DECK_F_SWEEP)) {
        r->blank_line[k] = c->line;
        return 0;
    }
    switch (f->type) {
    case DECK_REAL: return get_real(r, c, i, f->name, f, req, f->def, (double *)(void *)p);
    case DECK_INT:  return get_int(r, c, i, f, req, (int)f->def, (int *)(void *)p);
    default:        return get_word(r, c, i, f, req, (int)f->def, (int *)(void *)p);
    }
}

/* Fields from i0 on must be blank: c's card has i0 fields. */
static void blank_from(reader *r, const cardline *c, int i0)
{
    int i;
    for (i = i0; i < CARD_FIELDS; i++)
        if (c->f[i][0])
            deck_error(r, c->line, c->card,
                       "field %d is \"%s\", expected blank (%s has %d field%s)",
                       i + 1, c->f[i], c->card, i0, i0 == 1 ? "" : "s");
}

/* ------------------------------------------------------------------ cards */

/* APPROACH: DMIN/EPS < DMAX/EPS (ok: the fields read, bit i for field i+1). */
static void rules_approach(reader *r, deck_t *d, const cardline *c, unsigned ok)
{
    const deck_field *fmin = deck_schema_field("APPROACH", "DMIN/EPS");
    char need[80];
    if ((ok & 3u) != 3u || d->dmin < d->dmax)
        return;
    snprintf(need, sizeof need, "DMIN/EPS < DMAX/EPS = %s", c->f[0]);
    if (!c->f[1][0])
        snprintf(need + strlen(need), sizeof need - strlen(need),
                 " (DMIN/EPS defaults to %g)", fmin->def);
    field_error(r, c, 1, fmin->name, need);
}

/* MESH: the fine zone fits in the width when both are given. */
static void rules_mesh(reader *r, deck_t *d, const cardline *c, unsigned ok)
{
    char need[64];
    if ((ok & 0x12u) != 0x12u || !(d->width > 0 && d->fine > 0) ||
        d->width > 2 * d->fine)
        return;
    snprintf(need, sizeof need, "WIDTH/EPS > 2 FINE/EPS = 2 * %s", c->f[4]);
    field_error(r, c, 1, "WIDTH/EPS", need);
}

/* SOLVER: Newton needs a tolerance. */
static void rules_solver(reader *r, deck_t *d, const cardline *c, unsigned ok)
{
    if ((ok & 6u) == 6u && d->epsabs == 0 && d->epsrel == 0)
        field_error(r, c, 2, "EPSREL", "EPSREL > 0 when EPSABS = 0 "
                    "(Newton needs a tolerance)");
}

/* SOLID: the glassy modulus at least the relaxed one. */
static void rules_solid(reader *r, deck_t *d, const cardline *c, unsigned ok)
{
    char need[64];
    if ((ok & 3u) != 3u || !(d->si_einf > 0) || d->si_einf >= d->si_e0)
        return;
    snprintf(need, sizeof need, "EINF = 0 (auto) or EINF >= E0 = %s", c->f[0]);
    field_error(r, c, 1, "EINF", need);
}

/* OUTPUT  SNAP t1..t6 | EVERY n | VTK s1..s6 | SNAPX d1..d6 */
static void card_output(reader *r, deck_t *d, const cardline *c)
{
    /* for each word of WHAT: the field of its values, where they go, and
     * what the messages call them */
    static const char *const vname[] = { "T_HAT", "N", "STEP", "TRAVEL/EPS" };
    static const char *const noun[] = { "times", "", "steps", "values" };
    double *list[4] = { d->snap, NULL, d->vtk, d->snapx };
    int *count[4] = { &d->nsnap, NULL, &d->nvtk, &d->nsnapx };
    const deck_field *fwhat = deck_schema_field("OUTPUT", "WHAT"), *fv;
    int what, i, nv = 0, n;
    double x;
    if (!get_word(r, c, 0, fwhat, 1, 0, &what))
        return;
    fv = deck_schema_field("OUTPUT", vname[what]);
    if (what == 1) {               /* EVERY n */
        if (r->every_line)
            deck_error(r, c->line, c->card, "EVERY given again (first on line %d), "
                       "expected one OUTPUT EVERY card", r->every_line);
        else
            r->every_line = c->line;
        get_int(r, c, 1, fv, 1, (int)fv->def, &d->every);
        blank_from(r, c, 2);
        return;
    }
    for (i = 1; i < CARD_FIELDS; i++) {
        if (!c->f[i][0])
            continue;
        nv++;
        if (fv->type == DECK_INT) {
            if (!get_int(r, c, i, fv, 1, 0, &n))
                continue;
            x = n;
        } else if (!get_real(r, c, i, fv->name, fv, 1, 0, &x))
            continue;
        if (*count[what] >= DECK_MAXLIST) {
            char need[64];
            snprintf(need, sizeof need, "at most %d OUTPUT %s %s in all",
                     DECK_MAXLIST, fwhat->words[what], noun[what]);
            field_error(r, c, i, fv->name, need);
            continue;
        }
        list[what][(*count[what])++] = x;
    }
    if (nv == 0)
        deck_error(r, c->line, c->card, "%s has no values, expected 1 to 6 %s in "
                   "fields 2-7", fwhat->words[what], what == 0 ? "times T_HAT" :
                   what == 3 ? "travels TRAVEL/EPS" : "steps");
}

/* PRONY  WEIGHT  TAU/TAU   (one arm per card) */
static void card_prony(reader *r, deck_t *d, const cardline *c)
{
    const deck_field *fw = deck_schema_field("PRONY", "WEIGHT");
    const deck_field *ft = deck_schema_field("PRONY", "TAU/TAU");
    double w = 0, t = 0;
    int ok = get_real(r, c, fw->pos - 1, fw->name, fw, 1, 0, &w);
    ok &= get_real(r, c, ft->pos - 1, ft->name, ft, 1, 0, &t);
    blank_from(r, c, 2);
    if (!ok)
        return;
    if (d->nprony >= DECK_MAXLIST) {
        deck_error(r, c->line, c->card, "arm %d, expected at most %d PRONY cards",
                   d->nprony + 1, DECK_MAXLIST);
        return;
    }
    d->prony_w[d->nprony] = w;
    d->prony_tau[d->nprony] = t;
    d->nprony++;
}

/* ARM  E_K  TAU_K   (one arm per card, in Pa and s) */
static void card_arm(reader *r, deck_t *d, const cardline *c)
{
    const deck_field *fe = deck_schema_field("ARM", "E_K");
    const deck_field *ft = deck_schema_field("ARM", "TAU_K");
    double e = 0, t = 0;
    int ok = get_real(r, c, fe->pos - 1, fe->name, fe, 1, 0, &e);
    ok &= get_real(r, c, ft->pos - 1, ft->name, ft, 1, 0, &t);
    blank_from(r, c, 2);
    if (!ok)
        return;
    if (d->nsi_arm >= DECK_MAXLIST) {
        deck_error(r, c->line, c->card, "arm %d, expected at most %d ARM cards",
                   d->nsi_arm + 1, DECK_MAXLIST);
        return;
    }
    d->si_arm_e[d->nsi_arm] = e;
    d->si_arm_tau[d->nsi_arm] = t;
    d->nsi_arm++;
}

/* A new sweep of nm for the card c, or NULL after reporting too many. */
static deck_sweep *card_sweep_new(reader *r, deck_t *d, const cardline *c,
                                  const char *nm, int mode)
{
    deck_sweep *sw;
    if (d->nsweep >= DECK_MAXSWEEP) {
        field_error(r, c, 0, "NAME", "at most 4 swept names (this is a fifth)");
        return NULL;
    }
    r->sweep_line[d->nsweep] = c->line;
    sw = &d->sweep[d->nsweep++];
    strcpy(sw->name, nm);
    sw->mode = mode;
    sw->n = 0;
    return sw;
}

/* The field SWEEP NAME (field 1 of c) names, or NULL after reporting. */
static const deck_field *card_sweep_name(reader *r, const cardline *c,
                                         char nm[FIELD_WIDTH + 1])
{
    const char *names[SCHEMA_ROWS], *sug;
    const deck_field *f;
    char need[160], all[128];
    int n = deck_swept_names(names);
    upcase(nm, c->f[0], FIELD_WIDTH + 1);
    if ((f = deck_swept_field(nm)) != NULL) {
        r->named[f - deck_schema] = 1;
        return f;
    }
    if (nm[0] && (sug = suggest_word(nm, names, n)) != NULL)
        snprintf(need, sizeof need, "a field name: did you mean %s?", sug);
    else {
        deck_word_list(names, n, all, sizeof all);
        snprintf(need, sizeof need, "one of %s", all);
    }
    field_error(r, c, 0, deck_schema_field("SWEEP", "NAME")->name, need);
    return NULL;
}

/* SWEEP LIST v1..v5 of the field rf (c's NAME is nm, its sweep s or -1). */
static void card_sweep_list(reader *r, deck_t *d, const cardline *c, const char *nm,
                            const deck_field *rf, int s)
{
    const deck_field *fv = deck_schema_field("SWEEP", "VALUE");
    double v[CARD_FIELDS];
    int nv = 0, bad = 0, i;
    deck_sweep *sw;
    for (i = fv->pos - 1; i < CARD_FIELDS; i++)
        if (c->f[i][0]) {
            if (get_real(r, c, i, fv->name, rf, 1, 0, &v[nv]))
                nv++;
            else
                bad = 1;
        }
    if (nv == 0 && !bad) {
        deck_error(r, c->line, c->card, "LIST of %s has no values, expected "
                   "1 to 5 values in fields 3-7", nm);
        return;
    }
    sw = s >= 0 ? &d->sweep[s] : card_sweep_new(r, d, c, nm, DECK_LIST);
    if (!sw)
        return;
    if (sw->n + nv > DECK_MAXLIST) {
        deck_error(r, c->line, c->card, "LIST of %s has %d values, expected "
                   "at most %d", nm, sw->n + nv, DECK_MAXLIST);
        return;
    }
    for (i = 0; i < nv; i++)
        sw->v[sw->n++] = v[i];
}

/* One end of a LOG or LIN sweep (field START or END of c) in the range of
 * rf, and > 0 for LOG: 1 when *v is set, else 0 after reporting. */
static int card_sweep_end(reader *r, const cardline *c, const char *which,
                          const deck_field *rf, int mode, double *v)
{
    const deck_field *f = deck_schema_field("SWEEP", which);
    char need[64];
    if (!get_real(r, c, f->pos - 1, f->name, rf, 1, 0, v))
        return 0;
    if (mode == DECK_LOG && !(*v > 0)) {
        snprintf(need, sizeof need, "%s > 0 for LOG spacing (use LIN or LIST)", which);
        field_error(r, c, f->pos - 1, f->name, need);
        return 0;
    }
    return 1;
}

/* SWEEP  NAME  LIST v1..v5 | NAME LOG|LIN start end count */
static void card_sweep(reader *r, deck_t *d, const cardline *c)
{
    const deck_field *rf, *fc = deck_schema_field("SWEEP", "COUNT");
    char nm[FIELD_WIDTH + 1], need[160];
    int s, mode, n = 0, ok;
    double a = 0, b = 0;
    deck_sweep *sw;

    if ((rf = card_sweep_name(r, c, nm)) == NULL)
        return;
    if (!get_word(r, c, 1, deck_schema_field("SWEEP", "MODE"), 1, 0, &mode))
        return;
    s = deck_sweep_find(d, nm);
    if (s >= 0 && (mode != DECK_LIST || d->sweep[s].mode != DECK_LIST)) {
        snprintf(need, sizeof need, "a name not swept yet (%s is swept on line "
                 "%d; only LIST continues over several SWEEP cards)", nm,
                 r->sweep_line[s]);
        field_error(r, c, 0, "NAME", need);
        return;
    }
    if (mode == DECK_LIST) {
        card_sweep_list(r, d, c, nm, rf, s);
        return;
    }
    ok = card_sweep_end(r, c, "START", rf, mode, &a);
    ok &= card_sweep_end(r, c, "END", rf, mode, &b);
    ok &= get_int(r, c, fc->pos - 1, fc, 1, 0, &n);
    blank_from(r, c, fc->pos);
    if (!ok || (sw = card_sweep_new(r, d, c, nm, mode)) == NULL)
        return;
    sw->v[0] = a;
    sw->v[1] = b;
    sw->n = n;
}

/* The reader's own code of each card: a repeatable card's reader (NULL:
 * the card's fields are read through the schema), the rules between a
 * card's fields (checked after the schema's read). */
static const struct {
    card_fn read;
    rules_fn rules;
} card_code[CARD_KINDS] = {
    [CARD_APPROACH] = { NULL,        rules_approach },
    [CARD_MESH]     = { NULL,        rules_mesh },
    [CARD_SOLVER]   = { NULL,        rules_solver },
    [CARD_OUTPUT]   = { card_output, NULL },
    [CARD_PRONY]    = { card_prony,  NULL },
    [CARD_SWEEP]    = { card_sweep,  NULL },
    [CARD_SOLID]    = { NULL,        rules_solid },
    [CARD_ARM]      = { card_arm,    NULL },
};

/* Card id (of the line c) read through the schema: its flag, each field,
 * no text past its last field, then the rules between its fields. */
static void card_fields(reader *r, deck_t *d, const cardline *c, int id)
{
    unsigned ok = 0;
    int k, n = 0;
    if (deck_cards[id].given >= 0)
        *(int *)((char *)d + deck_cards[id].given) = 1;
    for (k = 0; k < SCHEMA_ROWS; k++)
        if (!strcmp(deck_schema[k].card, c->card)) {
            if (field_read(r, d, c, k))
                ok |= 1u << (deck_schema[k].pos - 1);
            n = deck_schema[k].pos;
        }
    blank_from(r, c, n);
    if (card_code[id].rules)
        card_code[id].rules(r, d, c, ok);
}

/* Card id of the line c into d: by its own reader, or field by field. */
void deck_card_read(reader *r, deck_t *d, const cardline *c, int id)
{
    if (card_code[id].read)
        card_code[id].read(r, d, c);
    else
        card_fields(r, d, c, id);
}
