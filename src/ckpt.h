/* ckpt.h -- the checkpoint of a sliding run, DIR/checkpoint: a run_state
 * whole (state.h), so that --restart repeats the uninterrupted run bit for
 * bit (doc/theory.md sec. 9).  The same file under the name
 * DIR/checkpoint.end holds a finished run's state after its last cycle,
 * when NCYCLES stopped it: --restart with a larger NCYCLES goes on from
 * there (DIR/checkpoint, when there is one, comes first).
 *
 * The file: a header (a magic, the format number CKPT_FORMAT, the code
 * version that wrote it, NUL-padded to CKPT_VLEN bytes, a hash of the
 * deck but its NCYCLES, and the NCYCLES of the run), then the dimensions
 * and the state, block by block, in ckpt.c's order.  Whatever changes those bytes bumps CKPT_FORMAT.  A checkpoint of
 * another format is refused; one of another build of the same format is
 * refused too (its state may steer the iterates elsewhere) unless
 * RECIP_RESTART_FORCE=1.
 *
 * Errors as elsewhere (newton.h): ckpt prints nothing; what failed and
 * where goes into the caller's msg of CKPT_MSG chars.
 */
#ifndef RECIP_CKPT_H
#define RECIP_CKPT_H

#include "deck.h"
#include "state.h"

#define CKPT_FORMAT 9u
#define CKPT_VLEN 64
#define CKPT_MSG 5120

#define CKPT_NAME "checkpoint"
#define CKPT_END "checkpoint.end"

/* Whether DIR/checkpoint (or, without one, DIR/checkpoint.end) may be
 * resumed by deck d, from its header alone (call it before making the
 * mesh): d may ask for more NCYCLES than the run it holds, never fewer,
 * and must ask for more to go on from a finished run's end.  0, or 1 with
 * msg: "no checkpoint PATH (reason): ..." or "the checkpoint PATH was
 * written by ...". */
int ckpt_check(const deck_t *d, const char *dir, char *msg);

/* Write st, a state of deck d, into DIR/name (CKPT_NAME or CKPT_END)
 * through a rename, the file synced to the disk first (the state is not
 * changed; its tables are flushed).  0, or -1 with msg. */
int ckpt_save(run_state *st, const deck_t *d, const char *dir, const char *name, char *msg);

/* Read DIR/checkpoint (or, without one, DIR/checkpoint.end) of deck d
 * into st, whose arrays are allocated for
 * d's scene and whose tables are open and empty: the bytes the checkpoint
 * holds of them are written into them.  0 when loaded, msg empty or a
 * warning that RECIP_RESTART_FORCE let another build's checkpoint in; 1
 * when it is refused or damaged, msg saying so. */
int ckpt_load(run_state *st, const deck_t *d, const char *dir, char *msg);

#endif
