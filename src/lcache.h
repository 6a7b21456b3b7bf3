/* lcache.h -- the loaded start of a sliding run, kept between runs.
 *
 * The tasks of a sweep over the sliding speed (or over anything else the
 * load does not read) all load the indenter the same way: on the relaxed
 * substrate, to the same force, at the same place.  lcache keeps what that
 * load leaves -- the solution, the solver's steering state
 * (newton_state_save) and the solver's counters it spent -- in the folder of
 * the compliance cache (cache.h), one file L-<key>.bin per
 * load, so that the other tasks read it instead of loading again; a run
 * that reads it goes on bit for bit as one that loaded, its counters
 * included.  The key: the deck as echoed with the fields the load does
 * not read at their defaults, the start's place and force, the mesh's G
 * key, the code version, and the BLAS build, kernel and threads (the
 * state's last bits are theirs).  The SURFACE path only.
 */
#ifndef RECIP_LCACHE_H
#define RECIP_LCACHE_H

#include "deck.h"
#include "newton.h"
#include "sol.h"

/* The key of the load of deck d at axis c to force target (force_ctl 1)
 * or to d's fixed approach, on the mesh of G key gkey. */
unsigned long long lcache_key(const deck_t *d, unsigned long long gkey, double c,
                              int force_ctl, double target);

/* The cached load of key into s and w, its counters added to w's: 1, or
 * 0 when there is none (no cache, no file, a foreign or damaged one), s
 * and w then as they were. */
int lcache_load(unsigned long long key, sol_t *s, newton_work *w);

/* The load in s and w, which cost the counters cnt (factorizations,
 * GMRES solves and iterations), into the cache under key.  0 (also with
 * the cache off), or -1 with msg (MODEL_MSG chars) when it cannot be
 * written: a warning, not a failure. */
int lcache_save(unsigned long long key, const sol_t *s, newton_work *w, const long cnt[3],
                char *msg);

#endif
