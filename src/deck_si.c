/* deck_si.c -- decks in physical units: the cards SOLID, ARM, CYLINDER,
 * WORK, FORCE and MOTION (doc/deck.md), each in place of its
 * dimensionless twin, turned into the groups of doc/theory.md sec. 1.
 *
 * The code runs on the groups only: once read, a deck in physical units
 * holds in deck_t exactly what its dimensionless twin holds (deck_si_apply,
 * again after each sweep task's values are set), and its physical values
 * beside them for the echo, the sweeps and the SI summary keys.  Here are
 * also the rules of these cards: which twin each replaces, which cards
 * they need, the sweeps of a group that a physical card sets.
 */
#include "deck_reader.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The length unit: WORK's EPS, else R/100 (R/EPS's default: without
 * adhesion eps only sets the unit of the mesh fields). */
static double si_eps(const deck_t *d)
{
    return d->si_work && d->si_eps > 0 ? d->si_eps : d->si_r / 100;
}

/* E0* = E0/(1 - nu^2), Pa. */
static double si_estar(const deck_t *d)
{
    return d->si_e0 / (1 - d->si_nu * d->si_nu);
}

/* The glassy modulus: EINF, or E0 plus the arms' moduli. */
static double si_einf(const deck_t *d)
{
    double e = d->si_e0;
    int k;
    if (d->si_einf > 0)
        return d->si_einf;
    for (k = 0; k < d->nsi_arm; k++)
        e += d->si_arm_e[k];
    return e;
}

/* The time unit: TAU, else the longest arm's time, else 1 s (elastic:
 * time plays no part). */
static double si_tau(const deck_t *d)
{
    double t = 0;
    int k;
    if (d->si_tau > 0)
        return d->si_tau;
    for (k = 0; k < d->nsi_arm; k++)
        t = fmax(t, d->si_arm_tau[k]);
    return t > 0 ? t : 1.0;
}

/* The groups; see deck_schema.h. */
void deck_si_apply(deck_t *d)
{
    double eps, estar, tau, sum = 0;
    int k;
    if (!d->si_solid || !(d->si_e0 > 0))
        return;                    /* not physical, or reported by the reader */
    estar = si_estar(d);
    tau = si_tau(d);
    d->nu = d->si_nu;
    d->e0_einf = d->si_e0 / si_einf(d);
    if (d->nsi_arm > 0) {
        for (k = 0; k < d->nsi_arm; k++)
            sum += d->si_arm_e[k];
        for (k = 0; k < d->nsi_arm; k++) {
            d->prony_w[k] = d->si_arm_e[k] / sum;
            d->prony_tau[k] = d->si_arm_tau[k] / tau;
        }
        d->nprony = d->nsi_arm;
    }
    if (!d->si_cylinder || !(d->si_r > 0))
        return;                    /* R swept: the task's deck has it */
    eps = si_eps(d);
    d->r = d->si_r / eps;
    if (d->si_work) {
        d->adhesion = 1;
        d->mu_t = cbrt(d->si_r * d->si_dgamma * d->si_dgamma / (estar * estar * eps * eps * eps));
        d->cutoff = d->si_cutoff / eps;
    }
    if (d->si_force) {
        d->load = 1;
        d->fn_hat = d->si_fn / (estar * d->si_r);
    }
    if (d->si_motion && d->si_has_v) {
        if (d->sliding)
            d->v_hat = d->si_v * tau / eps;
        else
            d->v_app = d->si_v * tau / eps;
    }
    if (d->si_motion && d->si_has_stroke)
        d->stroke = d->si_stroke / eps;
}

int deck_si_scales(const deck_t *d, deck_scales *s)
{
    s->estar = s->r = s->eps = s->tau = NAN;
    if (!d->si_solid || !d->si_cylinder)
        return 0;
    s->estar = si_estar(d);
    s->r = d->si_r;
    s->eps = si_eps(d);
    s->tau = si_tau(d);
    return 1;
}

/* -------------------------------------------------------------- the twins */

/* Each card in physical units, the dimensionless card it replaces and
 * its flag in deck_t (a repeatable card: its count). */
static const struct {
    int si, twin;
    int on;
} twins[] = {
    { CARD_SOLID,    CARD_MATERIAL, (int)offsetof(deck_t, si_solid) },
    { CARD_ARM,      CARD_PRONY,    (int)offsetof(deck_t, nsi_arm) },
    { CARD_CYLINDER, CARD_INDENTER, (int)offsetof(deck_t, si_cylinder) },
    { CARD_WORK,     CARD_ADHESION, (int)offsetof(deck_t, si_work) },
    { CARD_FORCE,    CARD_LOAD,     (int)offsetof(deck_t, si_force) },
};
#define NTWINS ((int)(sizeof twins / sizeof twins[0]))

static int flag(const deck_t *d, int off)
{
    return *(const int *)(const void *)((const char *)d + off) != 0;
}

int deck_si_replaced(const deck_t *d, int id)
{
    int i;
    for (i = 0; i < NTWINS; i++)
        if (twins[i].twin == id)
            return flag(d, twins[i].on);
    return 0;
}

/* The fields MOTION sets: SLIDING's (APPROACH's) V_HAT from V, SLIDING's
 * STROKE/EPS from STROKE. */
const deck_field *deck_si_source(const deck_t *d, const deck_field *f)
{
    const int sweep_v = deck_sweep_find(d, "V") >= 0;
    const int sweep_s = deck_sweep_find(d, "STROKE") >= 0;
    if (!d->si_motion)
        return NULL;
    if (!strcmp(f->name, "V_HAT") && (d->si_has_v || sweep_v) &&
        !strcmp(f->card, d->sliding ? "SLIDING" : "APPROACH"))
        return deck_schema_field("MOTION", "V");
    if (!strcmp(f->card, "SLIDING") && !strcmp(f->name, "STROKE/EPS") &&
        (d->si_has_stroke || sweep_s))
        return deck_schema_field("MOTION", "STROKE");
    return NULL;
}

/* The physical card that sets the group name in d ("FORCE" for FN_HAT in
 * a deck with FORCE), or NULL; see deck_reader.h. */
const char *deck_si_group_card(const deck_t *d, const char *name)
{
    const deck_field *f = deck_field_find(d, name), *src;
    int i;
    if (!f)
        return NULL;
    if ((src = deck_si_source(d, f)) != NULL)
        return src->card;
    for (i = 0; i < NTWINS; i++)
        if (!strcmp(deck_cards[twins[i].twin].name, f->card) && flag(d, twins[i].on))
            return deck_cards[twins[i].si].name;
    return NULL;
}

/* -------------------------------------------------------------- the rules */

/* Card twin given together with its twin in physical units si. */
static void check_both(reader *r, int twin, int si)
{
    int lt = r->first[twin], ls = r->first[si];
    const char *nt = deck_cards[twin].name, *ns = deck_cards[si].name;
    if (!lt || !ls)
        return;
    if (ls > lt)
        deck_error(r, ls, ns, "given together with %s (line %d), expected one of "
                   "them: %s is %s in physical units", nt, lt, ns, nt);
    else
        deck_error(r, lt, nt, "given together with %s (line %d), expected one of "
                   "them: %s is %s in physical units", ns, ls, ns, nt);
}

/* A card in physical units needs SOLID and CYLINDER: E0* and R make the
 * groups. */
static void check_scales(reader *r)
{
    static const int need_them[] = { CARD_ARM, CARD_WORK, CARD_FORCE, CARD_MOTION };
    int i;
    for (i = 0; i < (int)(sizeof need_them / sizeof need_them[0]); i++) {
        int id = need_them[i], l = r->first[id];
        if (!l || (r->first[CARD_SOLID] && r->first[CARD_CYLINDER]))
            continue;
        deck_error(r, l, deck_cards[id].name, "given without %s, expected SOLID and "
                   "CYLINDER cards (a card in physical units needs E0* and R to "
                   "make its group)", r->first[CARD_SOLID] ? "CYLINDER" :
                   r->first[CARD_CYLINDER] ? "SOLID" : "SOLID and CYLINDER");
    }
    if (r->first[CARD_SOLID] && !r->first[CARD_CYLINDER] && !r->guess[CARD_CYLINDER])
        deck_error(r, r->first[CARD_SOLID], "SOLID", "given without CYLINDER, expected "
                   "a CYLINDER card (field R, m): a deck in physical units gives both");
    if (r->first[CARD_CYLINDER] && !r->first[CARD_SOLID] && !r->guess[CARD_SOLID])
        deck_error(r, r->first[CARD_CYLINDER], "CYLINDER", "given without SOLID, "
                   "expected a SOLID card (fields E0 EINF NU TAU): a deck in physical "
                   "units gives both");
}

/* SOLID's glassy modulus and time unit against its arms. */
static void check_solid(reader *r, const deck_t *d)
{
    int l = r->first[CARD_SOLID];
    double sum = 0, e;
    int k;
    if (!l || !(d->si_e0 > 0))
        return;
    for (k = 0; k < d->nsi_arm; k++)
        sum += d->si_arm_e[k];
    e = d->si_e0 + sum;
    if (d->nsi_arm > 0 && d->si_einf > 0 && fabs(d->si_einf - e) > 1e-6 * d->si_einf)
        deck_error(r, l, "SOLID", "field 2 (EINF) is %.9G Pa with %d ARM cards whose "
                   "E_K add up to %.9G Pa, expected EINF = E0 + their sum = %.9G Pa "
                   "(within 1E-6), or EINF blank", d->si_einf, d->nsi_arm, sum, e);
    if (d->nsi_arm == 0 && d->si_einf > d->si_e0 && !(d->si_tau > 0))
        deck_error(r, l, "SOLID", "field 4 (TAU) is blank on a viscoelastic solid "
                   "(EINF > E0), expected its relaxation time in s (or ARM cards)");
}

/* MOTION's fields: the cards they need, and the twin fields left blank. */
static void check_motion(reader *r, const deck_t *d)
{
    int l = r->first[CARD_MOTION];
    int has_v = d->si_has_v || deck_sweep_find(d, "V") >= 0;
    int has_s = d->si_has_stroke || deck_sweep_find(d, "STROKE") >= 0;
    const deck_field *f;
    if (!l)
        return;
    if (!has_v && !has_s)
        deck_error(r, l, "MOTION", "no values, expected the speed V (m/s), the "
                   "stroke STROKE (m) or both");
    if (has_v && !r->first[CARD_SLIDING] && !r->first[CARD_APPROACH])
        deck_error(r, l, "MOTION", "field 1 (V) given without SLIDING or APPROACH, "
                   "expected one of them (V is their speed)");
    if (has_s && !r->first[CARD_SLIDING])
        deck_error(r, l, "MOTION", "field 2 (STROKE) given without SLIDING, expected "
                   "a SLIDING card (STROKE is its stroke)");
    /* the twin fields: blank, since MOTION sets them */
    if (has_v && r->first[CARD_SLIDING] &&
        !r->blank_line[(f = deck_schema_field("SLIDING", "V_HAT")) - deck_schema])
        deck_error(r, r->first[CARD_SLIDING], "SLIDING", "field 1 (V_HAT) is given "
                   "and MOTION (line %d) gives the speed in m/s, expected V_HAT "
                   "blank", l);
    if (has_s && r->first[CARD_SLIDING] &&
        !r->blank_line[(f = deck_schema_field("SLIDING", "STROKE/EPS")) - deck_schema])
        deck_error(r, r->first[CARD_SLIDING], "SLIDING", "field 2 (STROKE/EPS) is "
                   "given and MOTION (line %d) gives the stroke in m, expected "
                   "STROKE/EPS blank", l);
    f = deck_schema_field("APPROACH", "V_HAT");
    if (has_v && !r->first[CARD_SLIDING] && r->first[CARD_APPROACH] && d->v_app != f->def)
        deck_error(r, r->first[CARD_APPROACH], "APPROACH", "field 3 (V_HAT) is given "
                   "and MOTION (line %d) gives the speed in m/s, expected V_HAT "
                   "blank", l);
}

/* WORK's cutoff beyond the law's peak (ADHESION's CUTOFF/EPS > 1.2). */
static void check_work(reader *r, const deck_t *d)
{
    int l = r->first[CARD_WORK];
    if (l && d->si_eps > 0 && d->si_cutoff > 0 && !(d->si_cutoff > 1.2 * d->si_eps))
        deck_error(r, l, "WORK", "field 3 (CUTOFF) is %.9G m, expected CUTOFF = 0 "
                   "(auto) or CUTOFF > 1.2 EPS = %.9G m", d->si_cutoff, 1.2 * d->si_eps);
}

/* A SWEEP of a group that a card in physical units sets. */
static void check_si_sweeps(reader *r, const deck_t *d)
{
    static const struct { const char *group, *physical; } by[] = {
        { "E0/EINF", "E0 and EINF are not swept" }, { "R/EPS", "sweep R" },
        { "MU_T", "sweep DGAMMA" }, { "FN_HAT", "sweep FN" },
        { "V_HAT", "sweep V" }, { "STROKE/EPS", "sweep STROKE" },
    };
    int s, i;
    for (s = 0; s < d->nsweep; s++) {
        const char *card = deck_si_group_card(d, d->sweep[s].name);
        if (!card)
            continue;
        for (i = 0; i < (int)(sizeof by / sizeof by[0]) &&
                    strcmp(by[i].group, d->sweep[s].name); i++)
            ;
        deck_error(r, r->sweep_line[s], "SWEEP", "field 1 (NAME) is \"%s\", a group "
                   "that %s sets from its value in physical units, expected the "
                   "physical field (%s)", d->sweep[s].name, card,
                   i < (int)(sizeof by / sizeof by[0]) ? by[i].physical : "?");
    }
}

/* The groups, then the rules of the cards in physical units; see
 * deck_reader.h. */
void deck_si_check(reader *r, deck_t *d)
{
    int i;
    check_motion(r, d);            /* on the fields as read */
    deck_si_apply(d);              /* the flags (adhesion, load) the sweeps look at */
    for (i = 0; i < NTWINS; i++)
        check_both(r, twins[i].twin, twins[i].si);
    check_scales(r);
    check_solid(r, d);
    check_work(r, d);
    check_si_sweeps(r, d);
}

/* ------------------------------------------------------------- the echo */

/* x as the shortest %g text that reads back to it (a whole number below
 * 1e15 without an exponent: 100, not 1e+02). */
static void si_num(double x, char *buf, size_t n)
{
    int p;
    if (x == floor(x) && fabs(x) < 1e15) {
        snprintf(buf, n, "%.0f", x);
        return;
    }
    for (p = 1; p <= 17; p++) {
        snprintf(buf, n, "%.*g", p, x);
        if (strtod(buf, NULL) == x)
            return;
    }
}

/* A group's text into buf: its value x, or "(swept: NAME)" when a SWEEP
 * sets one of the physical fields it is made from (names, blank-separated;
 * R stands for the length unit too when eps is R/100). */
static void si_group(const deck_t *d, const char *names, double x, char *buf, size_t n)
{
    char w[64], *t, *save = NULL;
    snprintf(w, sizeof w, "%s%s", names, d->si_work ? "" : " R");
    for (t = strtok_r(w, " ", &save); t; t = strtok_r(NULL, " ", &save))
        if (deck_sweep_find(d, t) >= 0) {
            snprintf(buf, n, "(swept: %s)", t);
            return;
        }
    si_num(x, buf, n);
}

/* The groups a deck in physical units gives, as comment lines of the echo;
 * see deck_schema.h. */
void deck_si_echo(const deck_t *d, FILE *out)
{
    char a[40], b[40], c[40], e[40];
    deck_scales s;
    int k;
    if (!deck_si_scales(d, &s))
        return;
    fprintf(out, "$ The groups of doc/theory.md sec. 1 that the cards in physical "
            "units give (what runs):\n");
    si_num(d->e0_einf, a, sizeof a);
    si_group(d, "NU", d->nu, b, sizeof b);
    fprintf(out, "$   MATERIAL  E0/EINF %s, NU %s\n", a, b);
    si_group(d, "R", d->r, a, sizeof a);
    fprintf(out, "$   INDENTER  R/EPS %s\n", a);
    if (d->si_work) {
        si_group(d, "R DGAMMA NU", d->mu_t, a, sizeof a);
        si_num(d->cutoff, b, sizeof b);
        fprintf(out, "$   ADHESION  MU_T %s, CUTOFF/EPS %s%s\n", a, b,
                d->cutoff == 0 ? " (auto)" : "");
    }
    if (d->si_force) {
        si_group(d, "FN R NU", d->fn_hat, a, sizeof a);
        fprintf(out, "$   LOAD      FN_HAT %s\n", a);
    }
    if (d->si_motion) {
        a[0] = b[0] = '\0';
        if (d->si_has_v || deck_sweep_find(d, "V") >= 0)
            si_group(d, "V", d->sliding ? d->v_hat : d->v_app, a, sizeof a);
        if (d->si_has_stroke || deck_sweep_find(d, "STROKE") >= 0)
            si_group(d, "STROKE", d->stroke, b, sizeof b);
        fprintf(out, "$   %-9s %s%s%s%s%s\n", d->sliding ? "SLIDING" : "APPROACH",
                a[0] ? "V_HAT " : "", a, a[0] && b[0] ? ", " : "",
                b[0] ? "STROKE/EPS " : "", b);
    }
    for (k = 0; k < d->nsi_arm; k++) {
        si_num(d->prony_w[k], a, sizeof a);
        si_num(d->prony_tau[k], b, sizeof b);
        fprintf(out, "$   PRONY     WEIGHT %s, TAU/TAU %s\n", a, b);
    }
    si_group(d, "", s.eps, a, sizeof a);
    si_num(s.tau, b, sizeof b);
    if (deck_sweep_find(d, "NU") >= 0)
        snprintf(c, sizeof c, "(swept: NU)");
    else
        si_num(s.estar, c, sizeof c);
    si_group(d, "R", s.r, e, sizeof e);
    fprintf(out, "$   units     eps = %s m%s, tau = %s s%s, E0* = %s Pa, R = %s m\n", a,
            d->si_work ? "" : " (R/100: no WORK card)", b,
            d->si_tau > 0 ? "" : d->nsi_arm > 0 ? " (the longest arm's)" :
            " (elastic: no part)", c, e);
}
