/* deck_echo.c -- a deck written back with every default filled in, each
 * value in the shortest text that reads back to it (see deck.h), and the
 * deck's fingerprint, the hash of that echo. */
#include "deck_schema.h"
#include "hash.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ----------------------------------------------------------------- values */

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
    if (fmt_exact(x, t, 9) || fmt_exact(x, t, FIELD_WIDTH))
        strcpy(out, t);
}

/* ------------------------------------------------------------------ cards */

/* Print one card: a comment naming its n fields, then the fields. */
static void put_card(FILE *out, const char *kw, int n, const char *const *names,
                     char val[][16])
{
    char head[CARD_COLUMNS + 1];
    int i, j, last = n, end, next = CARD_COLUMNS + 1, off[CARD_FIELDS];
    size_t len[CARD_FIELDS];
    /* names right-justified over their fields, but kept a blank apart
     * when a name fills its 10 columns (V_HAT STROKE/EPS), moving left as
     * far as a row of such names needs (SNAPX's TRAVEL/EPS) */
    memset(head, ' ', sizeof head);
    head[0] = '$';
    for (i = n - 1; i >= 0; i--) {
        int ln = (int)strlen(names[i]);
        end = FIELD_WIDTH * (i + 2);        /* one past the field's last column */
        if (end > next - 1) end = next - 1;
        if (end - ln < 1) end = ln + 1;
        memcpy(head + end - ln, names[i], (size_t)ln);
        next = end - ln;
    }
    head[FIELD_WIDTH * (n + 1)] = '\0';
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
            off[i] = FIELD_WIDTH - (int)len[i];
        }
        for (i = 1; i < last && bad < 0; i++) {
            if (len[i] < FIELD_WIDTH)
                continue;
            for (j = i - 1; j >= 0; j--) {
                if (len[j] == 0 || off[j] + (int)len[j] < FIELD_WIDTH)
                    break;         /* ends in a blank already */
                if (len[j] >= FIELD_WIDTH) {
                    bad = i;
                    break;
                }
                off[j]--;
                if (off[j] > 0 || j == 0 || len[j - 1] == 0 ||
                    off[j - 1] + (int)len[j - 1] < FIELD_WIDTH)
                    break;         /* it keeps a blank before it */
            }
        }
        if (bad < 0)
            break;
        fmt_real9(strtod(val[bad], NULL), val[bad]);
    }
    fprintf(out, last > 0 ? "%-10s" : "%s", kw);   /* no trailing blanks */
    for (i = 0; i < last; i++)
        fprintf(out, "%*s%s%*s", off[i], "", val[i], FIELD_WIDTH - off[i] - (int)len[i], "");
    fputc('\n', out);
}

/* Field k of the schema in d as its echo text (blank: unused, or left for
 * the sweep to set) into out (16 bytes). */
static void fmt_field(const deck_t *d, int k, char *out)
{
    const deck_field *f = &deck_schema[k];
    const char *p = (const char *)d + f->off;
    int w;
    out[0] = '\0';
    if ((d->swept_blank & deck_blank_bit(f)) || deck_si_source(d, f))
        return;                    /* left for the SWEEP, or MOTION, to set */
    if (f->given >= 0 && !*(const int *)(const void *)((const char *)d + f->given))
        return;
    switch (f->type) {
    case DECK_REAL:
        fmt_real(*(const double *)(const void *)p, out);
        break;
    case DECK_INT:
        snprintf(out, 16, "%d", *(const int *)(const void *)p);
        break;
    default:
        w = *(const int *)(const void *)p;
        strcpy(out, f->words[w >= 0 && w < f->nwords ? w : w != 0]);
        break;
    }
}

/* Whether the echo writes card id for d. */
static int card_echoed(const deck_t *d, int id)
{
    int on = deck_cards[id].echo_if;
    return on < 0 || *(const int *)(const void *)((const char *)d + on);
}

/* The cards read through the schema, in its order (a repeatable card is
 * echoed by its own code below). */
static void echo_fields(const deck_t *d, FILE *out)
{
    const char *nm[CARD_FIELDS];
    char v[CARD_FIELDS][16];
    int k = 0, n, j, id;
    while (k < SCHEMA_ROWS) {
        id = deck_card_lookup(deck_schema[k].card);
        for (n = 1; k + n < SCHEMA_ROWS &&
                    !strcmp(deck_schema[k + n].card, deck_schema[k].card); n++)
            ;
        if (!deck_cards[id].repeat && card_echoed(d, id) && !deck_si_replaced(d, id)) {
            for (j = 0; j < n; j++) {
                nm[j] = deck_schema[k + j].name;
                fmt_field(d, k + j, v[j]);
            }
            put_card(out, deck_cards[id].name, n, nm, v);
        }
        k += n;
    }
}

/* OUTPUT WORD cards of the n values x of field f (a list), 6 a card. */
static void echo_list(FILE *out, const char *word, const deck_field *f,
                      const double *x, int n)
{
    const char *nm[CARD_FIELDS];
    char v[CARD_FIELDS][16];
    int i, j, m;
    nm[0] = deck_schema_field("OUTPUT", "WHAT")->name;
    for (j = 1; j < CARD_FIELDS; j++)
        nm[j] = f->name;
    strcpy(v[0], word);
    for (i = 0; i < n; i += CARD_FIELDS - 1) {
        m = n - i < CARD_FIELDS - 1 ? n - i : CARD_FIELDS - 1;
        for (j = 0; j < m; j++)
            if (f->type == DECK_INT)
                snprintf(v[j + 1], sizeof v[j + 1], "%d", (int)x[i + j]);
            else
                fmt_real(x[i + j], v[j + 1]);
        put_card(out, "OUTPUT", m + 1, nm, v);
    }
}

/* The OUTPUT cards: SNAP, SNAPX, EVERY, VTK. */
static void echo_output(const deck_t *d, FILE *out)
{
    const deck_field *fn = deck_schema_field("OUTPUT", "N");
    const char *nm[2];
    char v[CARD_FIELDS][16];
    echo_list(out, "SNAP", deck_schema_field("OUTPUT", "T_HAT"), d->snap, d->nsnap);
    echo_list(out, "SNAPX", deck_schema_field("OUTPUT", "TRAVEL/EPS"), d->snapx, d->nsnapx);
    nm[0] = deck_schema_field("OUTPUT", "WHAT")->name;
    nm[1] = fn->name;
    strcpy(v[0], "EVERY");
    snprintf(v[1], sizeof v[1], "%d", d->every);
    put_card(out, "OUTPUT", 2, nm, v);
    echo_list(out, "VTK", deck_schema_field("OUTPUT", "STEP"), d->vtk, d->nvtk);
}

/* The ARM cards, one an arm (in Pa and s). */
static void echo_arm(const deck_t *d, FILE *out)
{
    const char *nm[2];
    char v[CARD_FIELDS][16];
    int i;
    nm[0] = deck_schema_field("ARM", "E_K")->name;
    nm[1] = deck_schema_field("ARM", "TAU_K")->name;
    for (i = 0; i < d->nsi_arm; i++) {
        fmt_real(d->si_arm_e[i], v[0]);
        fmt_real(d->si_arm_tau[i], v[1]);
        put_card(out, "ARM", 2, nm, v);
    }
}

/* The PRONY cards, one an arm (none when ARM cards give them). */
static void echo_prony(const deck_t *d, FILE *out)
{
    const char *nm[2];
    char v[CARD_FIELDS][16];
    int i;
    if (deck_si_replaced(d, CARD_PRONY)) {
        echo_arm(d, out);
        return;
    }
    nm[0] = deck_schema_field("PRONY", "WEIGHT")->name;
    nm[1] = deck_schema_field("PRONY", "TAU/TAU")->name;
    for (i = 0; i < d->nprony; i++) {
        fmt_real(d->prony_w[i], v[0]);
        fmt_real(d->prony_tau[i], v[1]);
        put_card(out, "PRONY", 2, nm, v);
    }
}

/* The SWEEP cards: a LIST 5 values a card, LOG and LIN on one. */
static void echo_sweep(const deck_t *d, FILE *out)
{
    const deck_field *fmode = deck_schema_field("SWEEP", "MODE");
    const char *nm[CARD_FIELDS];
    char v[CARD_FIELDS][16];
    int s, i, j, m;
    nm[0] = deck_schema_field("SWEEP", "NAME")->name;
    nm[1] = fmode->name;
    for (s = 0; s < d->nsweep; s++) {
        const deck_sweep *sw = &d->sweep[s];
        strcpy(v[0], sw->name);
        if (sw->mode == DECK_LIST) {
            strcpy(v[1], fmode->words[DECK_LIST]);
            for (j = 2; j < CARD_FIELDS; j++)
                nm[j] = deck_schema_field("SWEEP", "VALUE")->name;
            for (i = 0; i < sw->n; i += CARD_FIELDS - 2) {
                m = sw->n - i < CARD_FIELDS - 2 ? sw->n - i : CARD_FIELDS - 2;
                for (j = 0; j < m; j++)
                    fmt_real(sw->v[i + j], v[j + 2]);
                put_card(out, "SWEEP", m + 2, nm, v);
            }
        } else {
            strcpy(v[1], fmode->words[sw->mode == DECK_LIN ? DECK_LIN : DECK_LOG]);
            nm[2] = deck_schema_field("SWEEP", "START")->name;
            nm[3] = deck_schema_field("SWEEP", "END")->name;
            nm[4] = deck_schema_field("SWEEP", "COUNT")->name;
            fmt_real(sw->v[0], v[2]);
            fmt_real(sw->v[1], v[3]);
            snprintf(v[4], sizeof v[4], "%d", sw->n);
            put_card(out, "SWEEP", 5, nm, v);
        }
    }
}

/* -------------------------------------------------------------------- API */

/* Write d as a deck with every default filled in; it reads back to d. */
void deck_echo(const deck_t *d, FILE *out)
{
    fprintf(out, "$ recip deck, every default filled in\n");
    if (d->title[0])
        fprintf(out, "TITLE     %s\n", d->title);
    echo_fields(d, out);
    echo_output(d, out);
    echo_prony(d, out);
    echo_sweep(d, out);
    deck_si_echo(d, out);
    fprintf(out, "END\n");
}

/* The FNV-1a hash of d's echo, continued from h; see deck.h. */
unsigned long long deck_hash(const deck_t *d, unsigned long long h)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (!f) return 0;
    deck_echo(d, f);
    fclose(f);
    h = hash_fnv(h, buf, len);
    free(buf);
    return h;
}
