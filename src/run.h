/* run.h -- the drivers of each kind of scene. */
#ifndef RECIP_RUN_H
#define RECIP_RUN_H

#include <stdio.h>

#include "deck.h"

/* Exit statuses of the contract (doc/interface.md). */
enum { RUN_OK = 0, RUN_BADDECK = 2, RUN_NUMFAIL = 3, RUN_INTERRUPTED = 4 };

/* Scene-level checks beyond the deck reader's (what this build can run);
 * messages on err.  Returns the number of problems. */
int run_check(const deck_t *d, FILE *err);

/* Run the scene of deck d, writing its tables into directory dir (which
 * exists).  quiet silences progress on stderr; restart resumes a sliding
 * run from DIR/checkpoint.  Returns an exit status. */
int run_scene(const deck_t *d, const char *dir, int quiet, int restart);

/* --restart of deck d in dir: refused (a message on err, RUN_BADDECK)
 * unless d is a SLIDING deck and DIR/checkpoint is one of this deck,
 * written by this build in this checkpoint format (another build's of the
 * same format when RECIP_RESTART_FORCE=1).  Reads the checkpoint's header
 * only: call it before making folders or the mesh.  0 when it may go on. */
int run_restart_check(const deck_t *d, const char *dir, FILE *err);

/* Catch SIGTERM and SIGINT: the run writes a checkpoint at the end of the
 * step under way and returns RUN_INTERRUPTED. */
void run_signals(void);

#endif
