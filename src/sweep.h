/* sweep.h -- the runs of a deck: the tasks of a SWEEP deck, their
 * folders, running them, and merging their results (doc/output.md, "Batch
 * runs and sweeps"; doc/batch.md).
 *
 * Task k (0-based, the last SWEEP name varying fastest, deck_task) runs in
 * DIR/task-NNNN/ (k in at least four digits) and leaves there its deck.echo
 * (the task's own deck: the swept values filled in, no SWEEP cards), its
 * tables, and at the end a file `status` holding its exit status.  The
 * collect step reads them back into DIR/sweep.dat.  A deck without SWEEP
 * is a sweep of one task whose folder is DIR itself (k = SWEEP_DECK): one
 * code path, sweep_run_task, makes every run's folder, deck.echo, run.info
 * and exit status.
 */
#ifndef RECIP_SWEEP_H
#define RECIP_SWEEP_H

#include <stddef.h>
#include <stdio.h>

#include "deck.h"

/* DIR/task-NNNN into buf (n bytes).  0, or -1 if it does not fit. */
int sweep_taskdir(const char *dir, long k, char *buf, size_t n);

/* "FN_HAT = 0.004, R/EPS = 100": the swept values of task k into buf
 * ("no SWEEP" without one). */
void sweep_describe(const deck_t *d, long k, char *buf, size_t n);

/* Scene checks (run_check) of every task of d; messages on err, the first
 * few failing tasks named.  Returns the number of tasks that cannot run. */
long sweep_check(const deck_t *d, FILE *err);

/* The task that is the deck itself, run into DIR (a deck without SWEEP). */
#define SWEEP_DECK (-1L)

/* Print the deck of task k (swept values set, no SWEEP cards), preceded by
 * a comment naming the task, onto out; for k = SWEEP_DECK, d as read (with
 * the values the code chose, as comments, unless it sweeps). */
void sweep_echo_task(const deck_t *d, long k, FILE *out);

/* After sweep_echo_task for --echo: the memory the deck of task k (or d
 * itself, k = SWEEP_DECK, unless it sweeps) needs and whether it fits,
 * as a comment line (model_echo_memory). */
void sweep_echo_memory(const deck_t *d, long k, FILE *out);

/* Run task k of d into DIR/task-NNNN/, or (k = SWEEP_DECK) d itself into
 * DIR: the folder made (exit 2 if it cannot be used, nothing written), its
 * deck.echo and run.info, the run, its cost added to run.info, and for a
 * task its status file.  With restart, a refused checkpoint exits 2 before
 * anything is made.  d has been checked.  Returns the exit status. */
int sweep_run_task(const deck_t *d, long k, const char *dir, int quiet, int restart);

/* Run every task in order into DIR, then collect.  Returns 0 when every
 * task succeeded, RUN_INTERRUPTED when stopped by a signal, else
 * RUN_NUMFAIL (the collect names the tasks that failed). */
int sweep_run_all(const deck_t *d, const char *dir, int quiet);

/* Merge the finished tasks of d found in DIR into DIR/sweep.dat (and the
 * figure tables the swept names allow, DIR/summary.dat, DIR/deck.echo);
 * name the missing and failed tasks on stderr.  Returns 0 when every task
 * finished with status 0, RUN_NUMFAIL when some did not (the tables are
 * still written) or a table could not be written. */
int sweep_collect(const deck_t *d, const char *dir, int quiet);

#endif
