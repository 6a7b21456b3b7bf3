/* deck_read.c -- the fixed-format deck read: the file, its lines, their
 * columns and keywords.
 *
 * The deck is read whole into memory and parsed line by line.  Every error
 * is reported ("PATH:LINE: CARD: found, expected") and parsing goes on, so
 * that one run shows the user everything that is wrong.  A line's
 * characters, commas, columns and keyword are checked here; its fields are
 * read by deck_card.c, and the checks that involve several cards run once
 * the deck is read (deck_check.c).  See doc/deck.md.
 */
#include "deck_reader.h"
#include "suggest.h"

#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DECK_BYTES_MAX (64L * 1024 * 1024)  /* a larger file is not a deck */

/* ---------------------------------------------------------------- errors */

/* Report one error "NAME:LINE: CARD: message"; stop printing after
 * DECK_MAXERR.  See deck_reader.h. */
void deck_error(reader *r, int line, const char *card, const char *fmt, ...)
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

/* ------------------------------------------------------------------ lines */

/* The card name for messages about the line s[0..n): its first word
 * upper-cased (printable, at most 10 characters), or DECK. */
static void line_label(const char *s, size_t n, char *lab)
{
    size_t i = 0, k = 0;
    while (i < n && i < FIELD_WIDTH && s[i] == ' ')
        i++;
    while (i < n && k < FIELD_WIDTH) {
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
    if (id < 0 || id == CARD_END)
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

/* A free-format line, s[0..n) before any $ comment, its first comma in
 * column col (0-based): "MATERIAL, 0.1, 0.49" as CalculiX users type, or
 * "LOAD      0,012".  Every field after the comma would be wrong in its
 * own way: one error per line instead, the format explained on the
 * deck's first such line, with the line laid out in columns when it can
 * be.  lab is the keyword before the comma. */
static void comma_err(reader *r, int line, const char *lab, const char *s,
                      size_t n, size_t col)
{
    char ex[CARD_COLUMNS + 1], why[96] = "";
    size_t pos = 0, len, b;
    int id = deck_card_lookup(lab), nf = -1, fit = id >= 0 && id != CARD_TITLE;
    const char *names[CARD_KINDS], *sug;

    deck_card_names(names);
    sug = id < 0 ? suggest_word(lab, names, CARD_KINDS) : NULL;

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

    if (id >= 0 && id != CARD_END)
        note_card(r, id, line);
    else
        guess_card(r, id >= 0 ? id : sug ? deck_card_lookup(sug) : -1, line);
    if (id < 0)
        snprintf(why, sizeof why, "; nor is \"%s\" a card%s%s%s", lab,
                 sug ? " (did you mean " : "", sug ? sug : "", sug ? "?)" : "");
    if (r->comma_line) {
        deck_error(r, line, lab, "comma in column %lu, expected fixed 10-column "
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
        if (nf >= CARD_FIELDS ||
            pos - a >= (nf < 0 ? (size_t)FIELD_WIDTH + 1 : (size_t)FIELD_WIDTH))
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
    deck_error(r, line, lab, "comma in column %lu, expected fixed columns: cards "
               "are not free format, commas separate nothing (nor are they decimal "
               "points); the keyword goes in columns 1-10, each value in its own "
               "10-column field (11-20, 21-30, ..., 71-80)%s%s%s%s",
               (unsigned long)col + 1, fit && nf > 0 ? ", as in \"" : "",
               fit && nf > 0 ? ex : "", fit && nf > 0 ? "\"" : "", why);
}

/* A character that may not be in a deck, reported: before $ (at cend)
 * only printable ASCII; a comment may hold anything but control
 * characters (tabs there are harmless).  1 when there was one. */
static int line_bad_char(reader *r, int line, const char *s, size_t n, size_t cend)
{
    char lab[FIELD_WIDTH + 1];
    size_t i;
    int id;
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
        id = deck_card_lookup(lab);
        note_card(r, id, line);
        if (ch == '\t')
            deck_error(r, line, id >= 0 ? lab : "DECK", "tab character in column %lu, "
                       "expected blanks (fields are counted in columns)",
                       (unsigned long)i + 1);
        else
            deck_error(r, line, id >= 0 ? lab : "DECK", "%s 0x%02X in column %lu, "
                       "expected printable ASCII text%s", what, (unsigned)ch,
                       (unsigned long)i + 1, ch >= 0x80 ? " (other characters "
                       "may appear only in $ comments)" : " (is this a text file?)");
        return 1;
    }
    return 0;
}

/* A comma in s[0..last) of card lab, reported (a TITLE is text: commas
 * welcome).  1 when there was one. */
static int line_comma(reader *r, int line, const char *lab, const char *s, size_t last)
{
    const char *comma = memchr(s, ',', last);
    size_t a = 0, b;
    while (s[a] == ' ')
        a++;
    for (b = a; b < last && s[b] != ' '; b++)
        ;
    if (!comma || (b - a == 5 && deck_card_lookup(lab) == CARD_TITLE))
        return 0;
    comma_err(r, line, lab, s, last, (size_t)(comma - s));
    return 1;
}

/* An unknown card lab, reported with the card it probably is. */
static void unknown_card(reader *r, int line, const char *lab)
{
    const char *names[CARD_KINDS], *sug;
    char all[256];
    deck_card_names(names);
    sug = suggest_word(lab, names, CARD_KINDS);
    guess_card(r, sug ? deck_card_lookup(sug) : -1, line);
    deck_word_list(names, CARD_KINDS, all, sizeof all);
    if (sug)
        deck_error(r, line, lab, "unknown card \"%s\", did you mean %s?", lab, sug);
    else
        deck_error(r, line, lab, "unknown card \"%s\", expected one of %s", lab, all);
}

/* The keyword of the 80 columns code: left-justified in columns 1-10,
 * alone there, a known card.  Its card, or -1 when it was reported. */
static int line_keyword(reader *r, int line, const char *code, const char *lab)
{
    size_t i, wl;
    int id;
    if (code[0] == ' ') {
        for (i = 0; code[i] == ' '; i++)
            ;
        if (i >= FIELD_WIDTH) {
            deck_error(r, line, "DECK", "no keyword in columns 1-10, expected a "
                       "card keyword starting in column 1");
            return -1;
        }
        note_card(r, deck_card_lookup(lab), line);
        deck_error(r, line, lab, "keyword \"%s\" starts in column %lu, expected "
                   "the keyword to start in column 1", lab, (unsigned long)i + 1);
        return -1;
    }
    for (wl = 0; wl < CARD_COLUMNS && code[wl] != ' '; wl++)
        ;
    if (wl > FIELD_WIDTH) {
        for (id = 0; id < CARD_KINDS; id++)
            if (!strncmp(lab, deck_cards[id].name, strlen(deck_cards[id].name)))
                note_card(r, id, line);
        deck_error(r, line, lab, "keyword \"%.*s\" runs past column 10, expected "
                   "the keyword in columns 1-10 and the fields from column 11",
                   (int)wl, code);
        return -1;
    }
    id = deck_card_lookup(lab);
    for (i = wl; i < FIELD_WIDTH && code[i] == ' '; i++)
        ;
    if (i < FIELD_WIDTH) {
        size_t j = i;
        while (j < CARD_COLUMNS && code[j] != ' ')
            j++;
        note_card(r, id, line);
        deck_error(r, line, lab, "text \"%.*s\" starts in column %lu, expected the "
                   "keyword alone in columns 1-10 (fields start in column 11)",
                   (int)(j - i), code + i, (unsigned long)i + 1);
        return -1;
    }
    if (id < 0)
        unknown_card(r, line, lab);
    return id;
}

/* END on line, code its nc columns: the deck ends; nothing may follow it. */
static void line_end(reader *r, int line, const char *code, size_t nc, const char *lab)
{
    size_t i;
    for (i = FIELD_WIDTH; i < CARD_COLUMNS && code[i] == ' '; i++)
        ;
    if (i < CARD_COLUMNS)
        deck_error(r, line, lab, "text \"%.*s\" after END, expected nothing "
                   "(comments start with $)", (int)(nc - i), code + i);
    r->ended = line;
}

/* The TITLE's text, columns 11-80 of code (nc of them given). */
static void line_title(deck_t *d, const char *code, size_t nc)
{
    size_t t = nc > FIELD_WIDTH ? nc - FIELD_WIDTH : 0;
    while (t > 0 && code[FIELD_WIDTH + t - 1] == ' ')
        t--;                   /* a line cut at column 80 may end in blanks */
    memcpy(d->title, code + FIELD_WIDTH, t);
    d->title[t] = '\0';
}

/* A value must sit inside its field: every text across a boundary of
 * code reported.  1 when there was one. */
static int line_straddle(reader *r, int line, const char *code, const char *lab)
{
    int k, bad = 0;
    for (k = 2; k <= CARD_FIELDS; k++) {
        size_t a = (size_t)(FIELD_WIDTH * k - 1), b = a + 1, i0 = a, i1 = b;
        if (code[a] == ' ' || code[b] == ' ')
            continue;
        while (i0 > 0 && code[i0 - 1] != ' ')
            i0--;
        while (i1 + 1 < CARD_COLUMNS && code[i1 + 1] != ' ')
            i1++;
        deck_error(r, line, lab, "text \"%.*s\" runs across the boundary of columns "
                   "%lu and %lu, expected each value inside its field (columns "
                   "11-20, 21-30, ..., 71-80)", (int)(i1 - i0 + 1), code + i0,
                   (unsigned long)a + 1, (unsigned long)b + 1);
        bad = 1;
    }
    return bad;
}

/* The card line c of card id on line: each field of code, trimmed. */
static void line_fields(const char *code, int line, int id, cardline *c)
{
    int k;
    c->line = line;
    c->card = deck_cards[id].name;
    for (k = 0; k < CARD_FIELDS; k++) {
        const char *f = code + FIELD_WIDTH * (k + 1);
        size_t a = 0, b = FIELD_WIDTH;
        while (a < b && f[a] == ' ')
            a++;
        while (b > a && f[b - 1] == ' ')
            b--;
        memcpy(c->f[k], f + a, b - a);
        c->f[k][b - a] = '\0';
    }
}

/* Read the line s[0..n) (line end removed) into d: its characters, commas
 * and columns checked, then its keyword, then the card's fields. */
static void read_line(reader *r, deck_t *d, const char *s, size_t n)
{
    const char *dollar = memchr(s, '$', n);
    size_t cend = dollar ? (size_t)(dollar - s) : n; /* end of the part before $ */
    size_t last, nc;
    int line = r->nline, id;
    char code[CARD_COLUMNS + 1], lab[FIELD_WIDTH + 1];
    cardline c;

    if (line_bad_char(r, line, s, n, cend))
        return;
    last = cend;
    while (last > 0 && s[last - 1] == ' ')
        last--;
    if (last == 0)
        return;                    /* blank line or comment */
    r->ncard++;
    line_label(s, last, lab);
    if (line_comma(r, line, lab, s, last))
        return;
    if (last > CARD_COLUMNS) {
        size_t m = last - CARD_COLUMNS;
        deck_error(r, line, lab, "text past column 80: \"%.*s%s\" (%lu more "
                   "columns), expected at most 80 columns before a $ comment",
                   (int)(m > 20 ? 20 : m), s + CARD_COLUMNS, m > 20 ? "..." : "",
                   (unsigned long)m);
    }
    nc = last > CARD_COLUMNS ? CARD_COLUMNS : last;
    memcpy(code, s, nc);
    memset(code + nc, ' ', CARD_COLUMNS - nc);
    code[CARD_COLUMNS] = '\0';

    if ((id = line_keyword(r, line, code, lab)) < 0)
        return;
    if (id == CARD_END) {
        line_end(r, line, code, nc, lab);
        return;
    }
    if (!deck_cards[id].repeat && r->first[id]) {
        deck_error(r, line, lab, "card given again (first on line %d), expected "
                   "one %s card", r->first[id], lab);
        return;
    }
    note_card(r, id, line);
    if (id == CARD_TITLE) {
        line_title(d, code, nc);
        return;
    }
    if (line_straddle(r, line, code, lab))
        return;
    line_fields(code, line, id, &c);
    deck_card_read(r, d, &c, id);
}

/* -------------------------------------------------------------------- API */

/* Copy name into d->path, cut to fit. */
static void set_path(deck_t *d, const char *name)
{
    size_t n = strlen(name);
    if (n >= sizeof d->path)
        n = sizeof d->path - 1;
    memcpy(d->path, name, n);
    d->path[n] = '\0';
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
        read_line(&r, d, buf + pos, n);
        if (r.ended)
            break;                 /* anything after END is ignored */
        pos = end + 1;
    }
    deck_check(&r, d);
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
    deck_error(&r, 1, "DECK", "%s%s, expected %s", what, why,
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
            if (len > (size_t)DECK_BYTES_MAX) {
                fclose(f);
                free(buf);
                return file_err(path, d, err, "the file is larger than 64 MiB", "");
            }
            cap = cap ? 2 * cap : 65536;
            if (cap > (size_t)DECK_BYTES_MAX + 1)
                cap = (size_t)DECK_BYTES_MAX + 1;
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
