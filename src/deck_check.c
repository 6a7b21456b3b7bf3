/* deck_check.c -- the checks that involve several cards, once the deck
 * is read (deck_read.c): the cards missing, those at odds with each other,
 * the required fields left blank for a SWEEP, the PRONY arms, the sweeps;
 * those of the cards in physical units are deck_si.c's.
 * A card whose keyword was misspelled is not reported missing as well.
 */
#include "deck_reader.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define SWEEP_TASKS_MAX 1000000L   /* tasks of one sweep: one job array */

/* Card id was given, or a misspelling of it reported. */
static int seen(const reader *r, int id)
{
    return r->first[id] || r->guess[id];
}

/* "E0/EINF NU": the names of card id's fields, into buf; their number. */
static int field_names(int id, char *buf, size_t n)
{
    size_t len = 0;
    int k, m = 0;
    buf[0] = '\0';
    for (k = 0; k < SCHEMA_ROWS; k++)
        if (!strcmp(deck_schema[k].card, deck_cards[id].name) && len < n) {
            int a = snprintf(buf + len, n - len, "%s%s", m ? " " : "", deck_schema[k].name);
            if (a < 0)
                break;
            len += (size_t)a;
            m++;
        }
    return m;
}

/* Required fields left blank: set by a SWEEP of the deck (marked for the
 * echo), named by a SWEEP card that was itself wrong (reported there), or
 * reported now. */
static void check_blanks(reader *r, deck_t *d)
{
    int k;
    for (k = 0; k < SCHEMA_ROWS; k++) {
        const deck_field *f = &deck_schema[k];
        if (!r->blank_line[k] || deck_si_source(d, f))
            continue;              /* given, or set by MOTION */
        if (deck_sweep_find(d, f->name) >= 0 && deck_field_find(d, f->name) == f)
            d->swept_blank |= deck_blank_bit(f);
        else if (!r->named[deck_swept_field(f->name) - deck_schema])
            deck_error(r, r->blank_line[k], f->card, "field %d (%s) is blank, expected "
                       "a value (this field has no default), or a SWEEP %s card "
                       "setting it", f->pos, f->name, f->name);
    }
}

/* A SWEEP of a field whose card is not in the deck: "FN_HAT needs the
 * LOAD card" (V_HAT: "the SLIDING or APPROACH card"). */
static void check_sweep_card(reader *r, const deck_sweep *sw, int line)
{
    char need[64] = "";
    size_t len = 0;
    int k;
    for (k = SCHEMA_ROWS - 1; k >= 0; k--) {
        int id;
        if (!(deck_schema[k].flags & DECK_F_SWEEP) || strcmp(deck_schema[k].name, sw->name))
            continue;
        id = deck_card_lookup(deck_schema[k].card);
        if (deck_cards[id].given < 0 || seen(r, id))
            return;                /* the card is there (or always is) */
        snprintf(need + len, sizeof need - len, "%s%s", len ? " or " : "",
                 deck_cards[id].name);
        len = strlen(need);
    }
    deck_error(r, line, "SWEEP", "field 1 (NAME) is \"%s\", expected a field of a "
               "card in the deck (%s needs the %s card)", sw->name, sw->name, need);
}

/* The cards every deck needs (line: where the deck ends). */
static void check_missing(reader *r, const deck_t *d, int line)
{
    char names[64];
    if (!r->ended && !r->guess[CARD_END])
        deck_error(r, line, "END", "missing END card, expected END after the last card");
    /* (a card in physical units stands for its twin: SOLID for MATERIAL, ...) */
    if (!seen(r, CARD_MATERIAL) && !seen(r, CARD_SOLID))
        deck_error(r, line, "MATERIAL", "missing card, expected a MATERIAL card "
                   "(field%s %s)", field_names(CARD_MATERIAL, names, sizeof names) > 1
                   ? "s" : "", names);
    if (!seen(r, CARD_INDENTER) && !seen(r, CARD_CYLINDER))
        deck_error(r, line, "INDENTER", "missing card, expected an INDENTER card "
                   "(field%s %s)", field_names(CARD_INDENTER, names, sizeof names) > 1
                   ? "s" : "", names);
    if (!seen(r, CARD_LOAD) && !seen(r, CARD_FORCE) && !seen(r, CARD_APPROACH) &&
        !r->guess[CARD_SLIDING] && !(d->sliding && d->has_delta_fix))
        deck_error(r, line, "DECK", "neither LOAD nor APPROACH given, expected one "
                   "of them (LOAD: force control, APPROACH: displacement control)");
}

/* One control only: a force (LOAD) or a displacement (APPROACH, or
 * SLIDING's DELTA/EPS). */
static void check_control(reader *r, const deck_t *d)
{
    int lcard = r->first[CARD_LOAD] ? CARD_LOAD : CARD_FORCE;  /* FORCE: LOAD in N/m */
    if (r->first[lcard] && r->first[CARD_APPROACH]) {
        int l = r->first[lcard], a = r->first[CARD_APPROACH];
        const char *ln = deck_cards[lcard].name;
        if (a > l)
            deck_error(r, a, "APPROACH", "given together with %s (line %d), expected "
                       "one of them: APPROACH is displacement controlled, %s is "
                       "force controlled", ln, l, ln);
        else
            deck_error(r, l, ln, "given together with APPROACH (line %d), expected "
                       "one of them: APPROACH is displacement controlled, %s is "
                       "force controlled", a, ln);
    }
    if (d->sliding && d->has_delta_fix && r->first[lcard])
        deck_error(r, r->first[CARD_SLIDING], "SLIDING", "field 7 (DELTA/EPS) is given "
                   "together with %s (line %d), expected one of them (%s: force "
                   "control, DELTA/EPS: fixed approach)", deck_cards[lcard].name,
                   r->first[lcard], deck_cards[lcard].name);
}

/* The cards of a sliding run (ADAPT, CYCLE, RUNIN) need SLIDING and must
 * fit it, and SLIDING needs a control. */
static void check_sliding(reader *r, const deck_t *d)
{
    if (r->first[CARD_ADAPT] && !seen(r, CARD_SLIDING))
        deck_error(r, r->first[CARD_ADAPT], "ADAPT", "given without SLIDING, expected "
                   "a SLIDING card (ADAPT controls a sliding run's steps)");
    if (r->first[CARD_ADAPT] && d->adapt == DECK_ADAPT_BALANCE && d->velprof == DECK_SINE)
        deck_error(r, r->first[CARD_ADAPT], "ADAPT", "MODE BALANCE with SLIDING PROFILE "
                   "SINE, expected PROFILE STEP (a sine leg's steps are equal in time) "
                   "or MODE OFF");
    if (r->first[CARD_CYCLE] && !seen(r, CARD_SLIDING))
        deck_error(r, r->first[CARD_CYCLE], "CYCLE", "given without SLIDING, expected "
                   "a SLIDING card (CYCLE sets how a sliding run's cycles settle)");
    if (r->first[CARD_RUNIN] && !seen(r, CARD_SLIDING))
        deck_error(r, r->first[CARD_RUNIN], "RUNIN", "given without SLIDING, expected "
                   "a SLIDING card (RUNIN sets the run-in of a sliding run)");
    if (r->first[CARD_RUNIN] && d->runin_mode == DECK_RUNIN_STEADY) {
        int l = r->first[CARD_RUNIN];
        if ((seen(r, CARD_MATERIAL) || seen(r, CARD_SOLID)) && !seen(r, CARD_ADHESION) &&
            !seen(r, CARD_WORK))
            deck_error(r, l, "RUNIN", "MODE STEADY without ADHESION, expected an "
                       "ADHESION card (the direct steady state is made for adhesive "
                       "contact) or MODE AUTO");
        if (d->solver == DECK_FULL)
            deck_error(r, l, "RUNIN", "MODE STEADY with SOLVER PATH FULL, expected PATH "
                       "SURFACE (the direct steady state works on the surface "
                       "compliance) or MODE AUTO");
    }
    if (d->sliding && !d->has_delta_fix && !seen(r, CARD_LOAD) && !seen(r, CARD_FORCE))
        deck_error(r, r->first[CARD_SLIDING], "SLIDING", "neither LOAD nor field 7 "
                   "(DELTA/EPS) given, expected a LOAD card (force control) or "
                   "DELTA/EPS (a fixed approach)");
}

/* The PRONY arms: their weights sum to 1, on a viscoelastic material. */
static void check_prony(reader *r, const deck_t *d)
{
    double sum = 0;
    int i, e0swept = deck_sweep_find(d, "E0/EINF") >= 0;
    if (d->nprony == 0 || d->nsi_arm > 0)
        return;                    /* ARM arms: checked with SOLID (deck_si.c) */
    for (i = 0; i < d->nprony; i++)
        sum += d->prony_w[i];
    if (fabs(sum - 1) > 1e-6)
        deck_error(r, r->last[CARD_PRONY], "PRONY", "the WEIGHTs of the %d arms sum "
                   "to %.9G, expected 1 (within 1E-6)", d->nprony, sum);
    if (!e0swept && d->e0_einf >= 1 && !r->guess[CARD_MATERIAL])
        deck_error(r, r->first[CARD_PRONY], "PRONY", "arms given with E0/EINF = 1 "
                   "(elastic), expected E0/EINF < 1 on the MATERIAL card");
}

/* Each SWEEP: its field's card in the deck, E0/EINF kept viscoelastic
 * with PRONY arms; and the tasks within one job array. */
static void check_sweeps(reader *r, const deck_t *d)
{
    double ntask = 1;              /* in double: the counts may be huge */
    int s, i;
    for (s = 0; s < d->nsweep; s++) {
        const deck_sweep *sw = &d->sweep[s];
        if (sw->n > 0)
            ntask *= sw->n;
        if (deck_si_group_card(d, sw->name))
            continue;              /* reported by deck_si_check */
        check_sweep_card(r, sw, r->sweep_line[s]);
        if (d->nprony > 0 && !strcmp(sw->name, "E0/EINF")) {
            int n = sw->mode == DECK_LIST ? sw->n : 2;
            for (i = 0; i < n && sw->v[i] < 1; i++)
                ;
            if (i < n)
                deck_error(r, r->sweep_line[s], "SWEEP", "E0/EINF swept up to 1 "
                           "(elastic) with PRONY arms, expected E0/EINF < 1");
        }
    }
    if (ntask > SWEEP_TASKS_MAX)
        deck_error(r, r->last[CARD_SWEEP], "SWEEP", "more than %ld tasks, expected at "
                   "most %ld (one job array)", SWEEP_TASKS_MAX, SWEEP_TASKS_MAX);
}

/* The checks that involve several cards, once the deck is read; see
 * deck_reader.h. */
void deck_check(reader *r, deck_t *d)
{
    int line = r->nline > 0 ? r->nline : 1;
    if (r->ncard == 0) {
        deck_error(r, line, "DECK", "empty deck (no cards), expected at least "
                   "MATERIAL, INDENTER, LOAD or APPROACH, and END");
        return;
    }
    check_blanks(r, d);
    /* a card whose keyword was misspelled is not missing as well */
    check_missing(r, d, line);
    check_control(r, d);
    check_sliding(r, d);
    deck_si_check(r, d);
    check_prony(r, d);
    check_sweeps(r, d);
}
