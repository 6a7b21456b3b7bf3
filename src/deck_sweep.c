/* deck_sweep.c -- a sweep deck's tasks: how many, and the deck of each
 * (see deck.h).  The fields are set by name through the schema
 * (deck_field_find, deck_field_set). */
#include "deck_schema.h"

#include <limits.h>
#include <math.h>
#include <string.h>

/* Index of the SWEEP of name in d->sweep, or -1; see deck.h. */
int deck_sweep_find(const deck_t *d, const char *name)
{
    int s;
    for (s = 0; s < d->nsweep; s++)
        if (strcmp(d->sweep[s].name, name) == 0)
            return s;
    return -1;
}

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
static double deck_sweep_value(const deck_sweep *sw, long i)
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
        const deck_field *f = deck_field_find(d, sw->name);
        double x = deck_sweep_value(sw, k % sw->n);
        k /= sw->n;
        if (f)
            deck_field_set(d, f, x);
    }
    deck_si_apply(d);
    return 0;
}
