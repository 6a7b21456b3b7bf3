/* deck_schema.h -- private to the deck modules (deck.c, deck_read.c,
 * deck_card.c, deck_check.c, deck_echo.c): the layout of a card, the
 * schema and the card table (deck.c), and the look-ups they share.  No
 * other file includes it: the rest of the code sees deck.h.
 */
#ifndef RECIP_DECK_SCHEMA_H
#define RECIP_DECK_SCHEMA_H

#include "deck.h"

#include <stddef.h>
#include <stdio.h>

#define CARD_COLUMNS 80    /* columns of a card */
#define CARD_FIELDS  7     /* fields after the keyword */
#define FIELD_WIDTH  10    /* width of the keyword and of each field */
#define SCHEMA_ROWS  68    /* rows of deck_schema: every field of every card */

/* The cards, in the order the "unknown card" message lists them. */
enum card_id {
    CARD_TITLE, CARD_MATERIAL, CARD_INDENTER, CARD_ADHESION, CARD_LOAD,
    CARD_APPROACH, CARD_SLIDING, CARD_MESH, CARD_SOLVER, CARD_OUTPUT,
    CARD_PRONY, CARD_SWEEP, CARD_RUNIN, CARD_CYCLE, CARD_ADAPT,
    /* in physical units, each in place of a card above (deck_si.c) */
    CARD_SOLID, CARD_ARM, CARD_CYLINDER, CARD_WORK, CARD_FORCE, CARD_MOTION,
    CARD_END, CARD_KINDS
};

/* How a card is read and echoed. */
typedef struct {
    const char *name;
    int repeat;        /* may be given several times: a card of lists
                          (OUTPUT, PRONY, SWEEP), read and echoed by code
                          of its own, not field by field */
    int given;         /* offsetof the int flag in deck_t its card sets, or -1 */
    int echo_if;       /* the echo writes it when this flag is set; -1: always */
} deck_card;

/* Every field of every card, SCHEMA_ROWS of them, in the order of the echo
 * (doc/deck.md); the fields of a card consecutive, in field order. */
extern const deck_field *const deck_schema;

/* Each card, CARD_KINDS of them, indexed by enum card_id. */
extern const deck_card *const deck_cards;

/* Index of the card named w (upper case), or -1. */
int deck_card_lookup(const char *w);

/* The names of the cards into nm[CARD_KINDS], for suggest_word and
 * deck_word_list. */
void deck_card_names(const char *nm[CARD_KINDS]);

/* The schema's field name of card, or NULL (a name the code misspelled). */
const deck_field *deck_schema_field(const char *card, const char *name);

/* The names a SWEEP accepts, each once, in the schema's order, into
 * nm[SCHEMA_ROWS]; their number. */
int deck_swept_names(const char *nm[]);

/* The first field a SWEEP of name may set (its range is the name's), or
 * NULL. */
const deck_field *deck_swept_field(const char *name);

/* ---- physical units (deck_si.c) ---- */

/* The groups of a deck in physical units made from its cards (the fields
 * of MATERIAL, INDENTER, ADHESION, LOAD, PRONY, and V_HAT and STROKE/EPS
 * that they replace; the flags adhesion and load).  Nothing for a deck
 * without them. */
void deck_si_apply(deck_t *d);

/* Whether d's card id is replaced by its twin in physical units (not
 * echoed, not read): MATERIAL by SOLID, PRONY by ARM, ... */
int deck_si_replaced(const deck_t *d, int id);

/* The physical card's field that sets field f of d (SLIDING V_HAT: MOTION
 * V), or NULL when f is d's own. */
const deck_field *deck_si_source(const deck_t *d, const deck_field *f);

/* The groups a deck in physical units gives, as `$` comment lines for the
 * echo (nothing for another deck). */
void deck_si_echo(const deck_t *d, FILE *out);

/* "A, B or C" from the n words w into buf (size bytes). */
void deck_word_list(const char *const *w, int n, char *buf, size_t size);

#endif
