/* cache.h -- the folder of what runs keep for each other: the surface
 * compliance G of a mesh (surf.c, G-<key>.bin) and the loaded start of a
 * sliding run (lcache.c, L-<key>.bin), doc/batch.md "The cache".
 *
 * Where: $RECIP_GCACHE when it is set ("off": no cache), else
 * $XDG_CACHE_HOME/recip, else $HOME/.cache/recip (no cache without
 * either, or when that folder cannot be made): one folder for all of a
 * user's runs, wherever they start.
 * An entry is a file KIND-KEY.bin (KIND letters or digits, KEY 16 hex
 * digits), written whole through a rename by its owner module; this
 * module keeps the folder: its size under a cap, $RECIP_GCACHE_MAX bytes
 * (a suffix K, M, G or T for powers of 1024; 0: no cap; default 4G),
 * the least recently used entries removed first (an entry's modification
 * time is its last use: a read sets it to now); the entries that a run
 * which failed made removed; the listing and the clearing of
 * `recip --cache`.  Runs at once share the folder: a name replaced or
 * removed under a run that has the file open costs that run nothing.
 *
 * The routines here print nothing but cache_list and cache_clear (on
 * out) and a warning for a malformed RECIP_GCACHE_MAX (once); a file
 * that cannot be touched or removed is left as it is.
 */
#ifndef RECIP_CACHE_H
#define RECIP_CACHE_H

#include <stdio.h>

/* The cache's folder, or NULL when there is none ("off", neither
 * XDG_CACHE_HOME nor HOME set, or the default folder cannot be made: it
 * is made at the first call). */
const char *cache_dir(void);

/* The cap in bytes (0: none): RECIP_GCACHE_MAX, default 4 GiB. */
double cache_cap(void);

/* The entry at path was just read: it becomes the most recently used. */
void cache_used(const char *path);

/* The entry at path was just written whole; fresh: this run made it (no
 * file was there before).  A fresh entry joins this run's (cache_run_end);
 * then the folder is brought under its cap, least recently used first,
 * and an entry larger than the cap by itself is not kept. */
void cache_stored(const char *path, int fresh);

/* A run begins: no entries of its own yet. */
void cache_run_begin(void);

/* The run ended; failed: the entries it made are removed (a failed run's
 * mesh or load is not worth its space). */
void cache_run_end(int failed);

/* recip --cache: the folder, its cap, its entries (size, last use, name,
 * least recently used first) and their total, on out.  0, or -1 when the
 * folder cannot be read (said on out). */
int cache_list(FILE *out);

/* recip --cache clear: every entry removed, and the temporary files of
 * writers gone for an hour; what was removed said on out.  0, or -1 when
 * an entry cannot be removed (said on out). */
int cache_clear(FILE *out);

#endif
