/* model_deck.h -- the scene of a deck (model.h's model_t built from a
 * deck_t), for the modules that read decks: the driver, sweep.c and the
 * tests.  Apart from model.h so that the solvers, which include model.h,
 * never see deck_t (doc/architecture.md).  Implemented in model.c.
 */
#ifndef RECIP_MODEL_DECK_H
#define RECIP_MODEL_DECK_H

#include <stdio.h>

#include "deck.h"
#include "model.h"

/* Build the scene of deck d: sizes and builds the mesh, assembles K1.
 * log (may be NULL) gets the mesh summary.  Returns NULL with a message
 * on err if the mesh cannot be built. */
model_t *model_alloc(const deck_t *d, FILE *log, FILE *err);

/* Check that the scene of deck d can be meshed (fine zone inside the
 * width, its memory estimate, model_memory, within the ceiling of mem.h)
 * before anything is written.  Messages on err (a refusal names what
 * this kind of deck can change); returns the number of problems. */
int model_check(const deck_t *d, FILE *err);

/* 1 if the SURFACE path holds G compressed (surf.h) on a fine zone of ns
 * nodes for deck d: SOLVER PRODUCT COMPRESS, or AUTO on a fine zone of
 * MODEL_G_AUTO_NS nodes or more (below it the dense G is the cheaper);
 * never with PRODUCT DENSE or FFT (G dense: the reference) or EPSREL 0,
 * nor with RUNIN STEADY (its history sweep reads G's columns on the window whole, and K1's factor). */
#define MODEL_G_AUTO_NS 6144
int model_g_compressed(const deck_t *d, int ns);

/* The memory the scene of deck d needs at most, bytes (0: its mesh
 * cannot be laid out). */
double model_memory(const deck_t *d);

/* "$   MEMORY ..." on out: model_memory and whether it fits under the
 * ceiling (mem.h), a comment line of --echo. */
void model_echo_memory(const deck_t *d, FILE *out);

/* The values the scene of deck d runs with where the deck leaves them to
 * the code (0 = auto), and the mesh as laid out, as `$` comment lines on
 * out: a deck echo followed by them reads back as the same deck. */
void model_echo_auto(const deck_t *d, FILE *out);

#endif
