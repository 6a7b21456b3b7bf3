/* folder.h -- a run's output folder: one run in it at a time, and the
 * files a run owns there (doc/output.md, "The output folder").
 *
 * A run holds the folder's lock, DIR/.lock, from before it writes there
 * until it ends: a POSIX record lock (fcntl) on that file, with the
 * holder's pid and host written in it.  The system drops the lock with its
 * process however the process ends (SIGKILL, an OOM kill, a node's time
 * limit), so a lock left by a run that died is free for the next run.
 *
 * A run lists the outputs it may write in its run.info (`output NAME`
 * lines, folder_outputs).  The next run in the folder removes them, and
 * the temporary files `.NAME.PID.tmp` that processes which are gone left
 * (folder_clean), and touches nothing else.
 */
#ifndef RECIP_FOLDER_H
#define RECIP_FOLDER_H

#include <stddef.h>

#include "deck.h"

typedef struct {
    int fd;               /* the lock file, held; -1: not held */
    char path[4200];      /* DIR/.lock */
} folder_lock_t;

/* Take the lock of the folder dir, which exists.  0 when taken; 1 when
 * another process holds it, its pid in *pid (0: not known) and its host in
 * host (n chars, "" not known); 2 when the file system has no locks
 * (ENOLCK, EOPNOTSUPP, ENOSYS); -1 when the lock file cannot be made or
 * locked; out_error() says which file and why for 2 and -1.  l->fd is -1
 * unless 0 is returned. */
int folder_lock(folder_lock_t *l, const char *dir, long *pid, char *host, size_t n);

/* Release a lock taken by folder_lock (its file removed); nothing when it
 * is not held.  l->fd is -1 after. */
void folder_unlock(folder_lock_t *l);

/* What writes into a folder: a run of a deck, a task of a sweep (its
 * status too), or a sweep's own folder (its deck.echo and collect). */
enum { FOLDER_RUN, FOLDER_TASK, FOLDER_SWEEP };

/* The names of the outputs that a run of kind what (FOLDER_*) of deck d
 * may write into its folder, one after the other separated by blanks,
 * into buf (n chars; cut at a name when it does not fit): deck.echo
 * run.info summary.dat profile.dat, the scene's tables, the field files of
 * OUTPUT VTK, the checkpoints, check-mesh/ (a folder), status. */
void folder_outputs(const deck_t *d, int what, char *buf, size_t n);

/* Remove from the folder dir, which this process has locked, what earlier
 * runs of recip left there: unless keep, every output the folder's
 * run.info lists but deck.echo and run.info (written again at once); when
 * that run.info lists none (a run.info of an older recip), every name
 * folder_outputs can give; a listed check-mesh/ folder is cleaned the
 * same way and removed if it is then empty.  In every case the temporary
 * files .NAME.PID.tmp of recip's names that other processes left (the lock
 * says that they are gone).  Nothing else is touched.  0, or -1 with errno
 * set and the file that could not be removed in path (n chars). */
int folder_clean(const char *dir, int keep, char *path, size_t n);

#endif
