/* deck_reader.h -- private to the deck reader (deck_read.c, deck_card.c,
 * deck_check.c): the state of one reading, a card line split into its
 * fields, and what the three files call of each other.
 */
#ifndef RECIP_DECK_READER_H
#define RECIP_DECK_READER_H

#include "deck_schema.h"

#include <stdio.h>

#if defined(__GNUC__)
#define PRINTF_LIKE(f, a) __attribute__((format(printf, f, a)))
#else
#define PRINTF_LIKE(f, a)
#endif

/* State of one reading: where messages go and what has been seen. */
typedef struct {
    const char *name;                /* deck name used in messages */
    FILE *err;                       /* NULL: count only */
    int nerr;                        /* errors so far */
    int nline;                       /* lines read so far */
    int ended;                       /* line of END, 0 before */
    int ncard;                       /* non-blank lines (cards, good or bad) */
    int first[CARD_KINDS];           /* line of the first card of each kind */
    int last[CARD_KINDS];            /* line of the last one */
    int sweep_line[DECK_MAXSWEEP];   /* line of the first SWEEP of each name */
    int every_line;                  /* line of OUTPUT EVERY, 0 = none */
    int guess[CARD_KINDS];           /* line of the first misspelling of each
                                        card (reported there, not as missing) */
    int comma_line;                  /* line of the first comma error, 0 = none */
    int blank_line[SCHEMA_ROWS];     /* line of a required field left blank
                                        that a SWEEP may set (deck_check decides) */
    unsigned char named[SCHEMA_ROWS]; /* a SWEEP card named this field (its
                                        first entry), whether or not it read well */
} reader;

/* One card split into its fields. */
typedef struct {
    int line;
    const char *card;                /* canonical keyword */
    char f[CARD_FIELDS][FIELD_WIDTH + 1]; /* field texts, blanks trimmed */
} cardline;

/* Report one error "NAME:LINE: CARD: message" of the reading r (counted;
 * printed up to DECK_MAXERR, then a note that the rest are not). */
void deck_error(reader *r, int line, const char *card, const char *fmt, ...)
    PRINTF_LIKE(4, 5);

/* Read card id from the line c into d: its fields, each checked, then the
 * rules between them (deck_card.c). */
void deck_card_read(reader *r, deck_t *d, const cardline *c, int id);

/* The checks that involve several cards, once every line of the deck is
 * read into d (deck_check.c). */
void deck_check(reader *r, deck_t *d);

/* The rules of the cards in physical units (deck_si.c): each against its
 * twin, the cards they need, their fields' rules, no SWEEP of a group they
 * set; then the groups made from them (deck_si_apply). */
void deck_si_check(reader *r, deck_t *d);

/* The card in physical units that sets the group name in d ("FORCE" for
 * FN_HAT in a deck with FORCE), or NULL (deck_si.c). */
const char *deck_si_group_card(const deck_t *d, const char *name);

#endif
