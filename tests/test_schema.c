/* test_schema.c -- doc/deck.md's card tables against the deck schema.
 *
 * Every card of the schema (src/deck.c, deck_fields) with fields has a
 * "### CARD" section in doc/deck.md whose first table lists exactly its
 * fields, in order, as
 *
 *     | field | name | meaning | unit | default | allowed |
 *
 * and each row must agree with the schema: the field number ("2-7" for a
 * list), the name; the meaning holds the schema's short meaning and says
 * "0 = auto" exactly when the field is one; the unit ("-": none); the
 * default ("none": no default, "blank": blank is unused, else the number
 * or the word); the allowed values, up to a "; " (rules between fields
 * may follow), in the reader's words (deck_field_range).
 *
 * The doc is read from $RECIP_DECK_MD, else doc/deck.md (tests/run.sh
 * runs from the top of the repository).  test_mutants changes one thing
 * at a time in the doc's text and requires the check to notice it.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "deck.h"

#define MAXCELL 8

/* One table row of the doc: its line and cells, trimmed. */
typedef struct {
    int line;
    int ncell;
    char cell[MAXCELL][512];
} row_t;

/* The whole file at path, NUL-terminated, or NULL. */
static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    char *buf;
    long n;
    if (!f)
        return NULL;
    if (fseek(f, 0, SEEK_END) || (n = ftell(f)) < 0 || fseek(f, 0, SEEK_SET)) {
        fclose(f);
        return NULL;
    }
    buf = malloc((size_t)n + 1);
    if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) {
        free(buf);
        buf = NULL;
    }
    if (buf)
        buf[n] = '\0';
    fclose(f);
    return buf;
}

/* Copy s[0..n) trimmed of blanks into dst (room for size bytes). */
static void trim_copy(char *dst, const char *s, size_t n, size_t size)
{
    while (n > 0 && isspace((unsigned char)*s))
        s++, n--;
    while (n > 0 && isspace((unsigned char)s[n - 1]))
        n--;
    if (n >= size)
        n = size - 1;
    memcpy(dst, s, n);
    dst[n] = '\0';
}

/* Split the table line s[0..n) ("| a | b \| c |") into r's cells; an
 * escaped \| stays inside its cell. */
static void split_row(const char *s, size_t n, row_t *r)
{
    size_t i, a = 1;
    r->ncell = 0;
    for (i = 1; i < n && r->ncell < MAXCELL; i++)
        if (s[i] == '|' && s[i - 1] != '\\') {
            trim_copy(r->cell[r->ncell++], s + a, i - a, sizeof r->cell[0]);
            a = i + 1;
        }
}

/* The card a "### CARD ..." line names, into card (FW+1 bytes), or "". */
static void heading_card(const char *s, size_t n, char *card)
{
    size_t i = 4, k = 0;
    card[0] = '\0';
    if (n < 5 || strncmp(s, "### ", 4) != 0)
        return;
    while (i < n && k < 10 && isupper((unsigned char)s[i]))
        card[k++] = s[i++];
    card[k] = '\0';
}

/* The rows of the first table of the section of card in text, the header
 * row first; their number (0: no such table). */
static int doc_rows(const char *text, const char *card, row_t *rows, int max)
{
    const char *s = text;
    char cur[11] = "";
    int line = 0, n = 0, in = 0;
    while (*s) {
        const char *e = strchr(s, '\n');
        size_t len = e ? (size_t)(e - s) : strlen(s);
        line++;
        if (len >= 3 && !strncmp(s, "## ", 3))
            cur[0] = '\0';
        else if (len >= 4 && !strncmp(s, "### ", 4)) {
            if (in)
                break;
            heading_card(s, len, cur);
        } else if (!strcmp(cur, card) && len > 0 && s[0] == '|') {
            in = 1;
            if (strncmp(s, "|---", 4) != 0 && n < max) {
                rows[n].line = line;
                split_row(s, len, &rows[n]);
                n++;
            }
        } else if (in)
            break;                 /* the first table only */
        if (!e)
            break;
        s = e + 1;
    }
    return n;
}

/* Report one difference: "PATH:LINE: CARD NAME: what"; count it. */
static void differ(int *nbad, const char *path, int line, const deck_field *f,
                   const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "%s:%d: %s %s: ", path, line, f->card, f->name);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    (*nbad)++;
}

/* Index of the column called name in the header row h, or -1. */
static int column(const row_t *h, const char *name)
{
    int i;
    for (i = 0; i < h->ncell; i++)
        if (!strcmp(h->cell[i], name))
            return i;
    return -1;
}

/* The schema's default of f as the doc writes it ("none", "blank", a
 * word, a number) into buf; whether cell says the same (a number in any
 * form that reads as the default: 1E-3 for 0.001). */
static int default_matches(const deck_field *f, const char *cell, char *buf,
                           size_t n)
{
    char *end;
    double x;
    if (f->flags & DECK_F_REQ)
        snprintf(buf, n, "none");
    else if (f->given >= 0)
        snprintf(buf, n, "blank");
    else if (f->type == DECK_WORD)
        snprintf(buf, n, "%s", f->words ? f->words[(int)f->def] : "?");
    else {
        snprintf(buf, n, "%g", f->def);
        x = strtod(cell, &end);
        return end != cell && *end == '\0' && x == f->def;
    }
    return !strcmp(cell, buf);
}

/* Row r (columns of header h) against field f. */
static void check_row(const row_t *h, const row_t *r, const deck_field *f,
                      const char *path, int *nbad)
{
    int cf = column(h, "field"), cn = column(h, "name"), cm = column(h, "meaning");
    int cu = column(h, "unit"), cd = column(h, "default"), ca = column(h, "allowed");
    char want[256], name[64];
    const char *cut;
    size_t n;
    if (r->ncell != h->ncell) {
        differ(nbad, path, r->line, f, "the row has %d cells, the header %d",
               r->ncell, h->ncell);
        return;
    }
    if (f->flags & DECK_F_LIST)
        snprintf(want, sizeof want, "%d-7", f->pos);
    else
        snprintf(want, sizeof want, "%d", f->pos);
    if (strcmp(r->cell[cf], want))
        differ(nbad, path, r->line, f, "field is \"%s\", the schema says %s",
               r->cell[cf], want);
    snprintf(name, sizeof name, "`%s`", f->name);
    if (strcmp(r->cell[cn], name))
        differ(nbad, path, r->line, f, "name is \"%s\", the schema says %s",
               r->cell[cn], name);
    if (!strstr(r->cell[cm], f->what))
        differ(nbad, path, r->line, f, "meaning \"%s\" does not say \"%s\"",
               r->cell[cm], f->what);
    if (!strstr(r->cell[cm], "0 = auto") != !(f->flags & DECK_F_AUTO))
        differ(nbad, path, r->line, f, "meaning %s \"0 = auto\", the schema %s",
               strstr(r->cell[cm], "0 = auto") ? "says" : "does not say",
               f->flags & DECK_F_AUTO ? "does" : "does not");
    if (strcmp(r->cell[cu], f->unit[0] ? f->unit : "-"))
        differ(nbad, path, r->line, f, "unit is \"%s\", the schema says \"%s\"",
               r->cell[cu], f->unit[0] ? f->unit : "-");
    if (!default_matches(f, r->cell[cd], want, sizeof want))
        differ(nbad, path, r->line, f, "default is \"%s\", the schema's is %s",
               r->cell[cd], want);
    deck_field_range(f, want, sizeof want);
    cut = strstr(r->cell[ca], "; ");
    n = cut ? (size_t)(cut - r->cell[ca]) : strlen(r->cell[ca]);
    if (strlen(want) != n || strncmp(r->cell[ca], want, n))
        differ(nbad, path, r->line, f, "allowed is \"%.*s\", the reader says \"%s\"",
               (int)n, r->cell[ca], want);
}

/* The doc text (read from path) against the schema: the number of
 * differences, each reported on stderr. */
static int check_doc(const char *text, const char *path)
{
    static const char *const cols[] = { "field", "name", "meaning", "unit",
                                        "default", "allowed" };
    const deck_field *f;
    row_t *rows = malloc(64 * sizeof *rows);
    int n, k = 0, nbad = 0;
    assert_non_null(rows);
    f = deck_fields(&n);
    while (k < n) {
        int m, nrow, i, j;
        for (m = 1; k + m < n && !strcmp(f[k + m].card, f[k].card); m++)
            ;
        nrow = doc_rows(text, f[k].card, rows, 64);
        if (nrow == 0) {
            fprintf(stderr, "%s: no table of the fields of %s under \"### %s\"\n",
                    path, f[k].card, f[k].card);
            nbad++;
            k += m;
            continue;
        }
        for (j = 0; j < 6; j++)
            if (column(&rows[0], cols[j]) < 0) {
                differ(&nbad, path, rows[0].line, &f[k], "the table has no "
                       "column \"%s\"", cols[j]);
                nrow = 0;
            }
        if (nrow > 0 && nrow - 1 != m) {
            differ(&nbad, path, rows[0].line, &f[k], "the table has %d fields, "
                   "the schema %d", nrow - 1, m);
        }
        for (i = 0; i < m && i + 1 < nrow; i++)
            check_row(&rows[0], &rows[i + 1], &f[k + i], path, &nbad);
        k += m;
    }
    free(rows);
    return nbad;
}

/* The doc as $RECIP_DECK_MD or doc/deck.md names it. */
static const char *doc_path(void)
{
    const char *p = getenv("RECIP_DECK_MD");
    return p && *p ? p : "doc/deck.md";
}

static void test_doc_tables(void **state)
{
    const char *path = doc_path();
    char *text = slurp(path);
    int nbad;
    (void)state;
    if (!text)
        fail_msg("cannot read %s (run from the top of the repository, or set "
                 "RECIP_DECK_MD)", path);
    nbad = check_doc(text, path);
    free(text);
    if (nbad)
        fail_msg("%s: %d difference%s from the schema (above)", path, nbad,
                 nbad > 1 ? "s" : "");
}

/* The doc's text with the first `from` after the first `after` replaced by
 * `to`, or NULL when there is none (or, unless `after` is a heading, it is
 * not on the same line). */
static char *mutate(const char *text, const char *after, const char *from,
                    const char *to)
{
    const char *a = strstr(text, after), *p;
    char *out;
    size_t nf = strlen(from), nt = strlen(to), n = strlen(text);
    if (!a || !(p = strstr(a, from)))
        return NULL;
    if (strncmp(after, "### ", 4) != 0 && memchr(a, '\n', (size_t)(p - a)))
        return NULL;
    out = malloc(n - nf + nt + 1);
    assert_non_null(out);
    memcpy(out, text, (size_t)(p - text));
    memcpy(out + (p - text), to, nt);
    strcpy(out + (p - text) + nt, p + nf);
    return out;
}

/* Each change of one table cell is caught. */
static void test_mutants(void **state)
{
    static const struct { const char *after, *from, *to, *what; } mut[] = {
        { "`NU` |", "| 0.49 |", "| 0.5 |", "a default" },
        { "`GROWTH` |", "| 1.3 |", "| 1.15 |", "a default" },
        { "`DMIN/EPS` |", "| -10 |", "| -2 |", "a default" },
        { "`PROFILE` |", "| STEP |", "| SINE |", "a word default" },
        { "`FN_HAT` |", "| none |", "| 0 |", "a required field's default" },
        { "`DELTA/EPS` |", "| blank |", "| 0 |", "a blank default" },
        { "`R/EPS` |", "| eps |", "| - |", "a unit" },
        { "`V_HAT` |", "| eps/tau |", "| eps |", "a unit" },
        { "`NU` |", "-1 < NU < 0.5", "-1 < NU <= 0.5", "a range" },
        { "`NCYCLES` |", "an integer NCYCLES >= 0", "an integer NCYCLES >= 1", "a range" },
        { "`BBAR` |", "OFF or ON", "ON or OFF", "a word list" },
        { "`NAME` |", "STROKE or H/EPS", "STROKE, H/EPS or WTOL", "the swept names" },
        { "`DSTEP/EPS` |", "0 = auto", "0 is automatic", "0 = auto" },
        { "### SLIDING", "| 3 | `NCYCLES`", "| 3-7 | `NCYCLES`", "a field number" },
        { "`WIDTH/EPS` |", "`WIDTH/EPS`", "`WIDTH`", "a name" },
        { "`MU_T` |", "Tabor parameter", "Tabor number", "a meaning" },
        { "### SOLVER", "| 6 | `ETA`", "| 7 | `ETA`", "a field number" },
        { "### PRONY", "| 2 | `TAU/TAU`", "| 3 | `TAU/TAU`", "a field number" },
        { "### MESH", "| 3 | `DEPTH/EPS` | substrate depth; 0 = auto | eps | 0 | DEPTH/EPS >= 0 |\n",
          "", "a missing row" },
        { "### APPROACH", "| 3 | `V_HAT`", "| 4 | `V_HAT`", "a field number" },
    };
    const char *path = doc_path();
    char *text = slurp(path), *m;
    size_t i;
    (void)state;
    assert_non_null(text);
    for (i = 0; i < sizeof mut / sizeof mut[0]; i++) {
        int nbad;
        m = mutate(text, mut[i].after, mut[i].from, mut[i].to);
        if (!m)
            fail_msg("mutant %d (%s): \"%s\" after \"%s\" is not in %s", (int)i,
                     mut[i].what, mut[i].from, mut[i].after, path);
        fprintf(stderr, "mutant %d, %s (expected to differ):\n", (int)i, mut[i].what);
        nbad = check_doc(m, "mutant");
        free(m);
        if (nbad == 0)
            fail_msg("mutant %d (%s: \"%s\" -> \"%s\") not caught", (int)i,
                     mut[i].what, mut[i].from, mut[i].to);
    }
    free(text);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_doc_tables),
        cmocka_unit_test(test_mutants),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
