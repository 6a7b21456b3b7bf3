/* out.h -- output files written whole or not at all (write, then rename). */
#ifndef RECIP_OUT_H
#define RECIP_OUT_H

#include <stdio.h>
#include <time.h>

#ifndef RECIP_VERSION
#define RECIP_VERSION "unknown"   /* set by the Makefile from git describe */
#endif

typedef struct {
    FILE *f;            /* write the table here */
    char tmp[4096];     /* DIR/.NAME.PID.tmp while writing */
    char dst[4096];     /* DIR/NAME once closed */
} out_t;

/* Create directory dir and its parents (like mkdir -p), and make sure it
 * is a folder this process can write into.  0, or -1 with errno set (the
 * component that could not be made, ENOTDIR for a file in the way). */
int out_mkdir(const char *dir);

/* Open DIR/NAME for writing through a temporary file.  0, or -1 with
 * errno set. */
int out_open(out_t *o, const char *dir, const char *name);

/* Flush, close and rename into place.  0, or -1 with errno set (the
 * temporary removed). */
int out_close(out_t *o);

/* The last failure of out_mkdir, out_open or out_close as "PATH: reason"
 * (strerror), for messages. */
const char *out_error(void);

/* The same, without "PATH: " when PATH is path (a message names it). */
const char *out_error_for(const char *path);

/* Record that path failed with errno e, for out_error (a caller's own
 * file operation).  -1, errno left e. */
int out_failed(const char *path, int e);

/* Drop a table being written (error path). */
void out_abort(out_t *o);

/* Write the standard header: "# recip VERSION NAME: what", one
 * "# col N: label" line per column (a label is "name meaning, unit"), and a
 * last "#" line with the names side by side. */
void out_header(out_t *o, const char *what, int ncol, const char *const *labels);

/* The BLAS in use, its build and kernel (OpenBLAS's config string) and
 * its threads, into buf (n chars). */
void out_blas(char *buf, size_t n);

/* Write DIR/run.info (doc/output.md): "key value" lines naming the code
 * version, the BLAS library and its thread count, the host, the date (UTC)
 * when the run started and the deck; restart 1 when resuming a checkpoint,
 * the key lines of the run.info found in DIR then kept below as
 * "# earlier: key value" comments; then one line "output NAME" for each
 * of the blank-separated names in outputs (the files the run may write,
 * folder.h).  0 or -1. */
int out_runinfo(const char *dir, const char *deck, int restart, time_t start,
                const char *outputs);

/* Add this run's cost to DIR/run.info once it has ended: cpu_s (the
 * process's CPU seconds, all threads), wall_s and exit (its exit status),
 * above any "# earlier:" lines.  0 or -1. */
int out_runtime(const char *dir, double cpu_s, double wall_s, int rc);

/* Seconds: the process's CPU time (cpu != 0) or a monotonic wall clock. */
double out_clock(int cpu);

#endif
