/* sweep.c -- the tasks of a SWEEP deck (see sweep.h, doc/batch.md). */
#include "sweep.h"
#include "cache.h"
#include "folder.h"
#include "model.h"
#include "model_deck.h"
#include "out.h"
#include "report.h"
#include "run.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

/* The summary keys sweep.dat copies, one column each in this order
 * (doc/interface.md): their names and labels are report.h's.  The first
 * NKEY go before the status column, the rest after it (the contract only
 * grows: a new column goes last). */
static const enum report_key sweep_keys[] = {
    KEY_FN_HAT, KEY_DELTA, KEY_L, KEY_PMAX, KEY_PULLOFF,
    KEY_W_HAT, KEY_W_HAT_BULK, KEY_L0, KEY_FT_STEADY, KEY_CYCLES_RUN,
    KEY_PERIODIC, KEY_STEADY, KEY_W_HAT_ERR
};
#define NALL ((int)(sizeof sweep_keys / sizeof sweep_keys[0]))
#define NKEY 10                       /* before the status */
enum { COL_W = 5, COL_WBULK = 6, COL_WERR = 12 };   /* among them */

/* Column label of sweep.dat's i-th key: "name meaning, unit". */
static void sweep_key_label(int i, char *buf, size_t n)
{
    const report_keydef *k = &report_keys[sweep_keys[i]];
    snprintf(buf, n, "%s %s", k->name, k->meaning);
}

/* What the collect found in a task folder. */
enum { T_OK, T_MISSING, T_UNFINISHED, T_FAILED, T_STALE, T_NSTATE };

typedef struct {
    unsigned char state;   /* T_* */
    int status;            /* exit status read from the status file (T_FAILED) */
    double w, wb, werr;    /* W_hat, W_hat_bulk, W_hat_err (nan when absent) */
} sweep_res;

/* ------------------------------------------------------------------ */
/* Swept names */

/* The value of the field that SWEEP name nm sets in d (see deck_task). */
static double sweep_get(const deck_t *d, const char *nm)
{
    return deck_field_get(d, deck_field_find(d, nm));
}

/* A column label for swept name nm: "NAME meaning, unit (swept)". */
static void sweep_label(const deck_t *d, const char *nm, char *buf, size_t n)
{
    const deck_field *f = deck_field_find(d, nm);
    char lab[112];
    if (f)
        deck_field_label(f, lab, sizeof lab);
    else
        snprintf(lab, sizeof lab, "%s swept value", nm);
    snprintf(buf, n, "%s (swept)", lab);
}

/* The deck of task k: d with the swept values set and no SWEEP cards;
 * of a sweep, its path "DECK (task k)", so that every message of its run
 * names the task. */
static void sweep_apply(const deck_t *d, long k, deck_t *t)
{
    *t = *d;
    deck_task(t, k);
    t->nsweep = 0;
    if (d->nsweep > 0)
        snprintf(t->path, sizeof t->path, "%.*s (task %ld)", (int)sizeof t->path - 32,
                 d->path, k);
}

int sweep_taskdir(const char *dir, long k, char *buf, size_t n)
{
    int a = snprintf(buf, n, "%s/task-%04ld", dir, k);
    return a < 0 || (size_t)a >= n ? -1 : 0;
}

void sweep_describe(const deck_t *d, long k, char *buf, size_t n)
{
    deck_t *t = malloc(sizeof *t);
    size_t len = 0;
    int s;
    buf[0] = '\0';
    if (d->nsweep == 0 || !t) {
        snprintf(buf, n, "no SWEEP");
        free(t);
        return;
    }
    *t = *d;
    deck_task(t, k);
    for (s = 0; s < d->nsweep && len < n; s++) {
        int a = snprintf(buf + len, n - len, "%s%s = %.9g", s ? ", " : "",
                         d->sweep[s].name, sweep_get(t, d->sweep[s].name));
        if (a < 0) break;
        len += (size_t)a;
    }
    free(t);
}

/* ------------------------------------------------------------------ */
/* Checks, echo, running */

long sweep_check(const deck_t *d, FILE *err)
{
    long nt = deck_ntasks(d), k, bad = 0;
    deck_t *t = malloc(sizeof *t);
    char desc[512];
    if (!t) {
        fprintf(err, "recip: out of memory\n");
        return 1;
    }
    for (k = 0; k < nt; k++) {
        char *msg = NULL;
        size_t len = 0;
        FILE *m;
        int n;
        sweep_apply(d, k, t);
        if (bad >= 5) {               /* count the rest silently */
            m = open_memstream(&msg, &len);
            n = m ? run_check(t, m) : run_check(t, err);
            if (m) fclose(m);
            free(msg);
        } else
            n = run_check(t, err);
        if (n) {
            if (d->nsweep > 0 && bad < 5) {
                sweep_describe(d, k, desc, sizeof desc);
                fprintf(err, "recip: task %ld (%s) cannot be run\n", k, desc);
            }
            bad++;
        }
    }
    if (bad > 5)
        fprintf(err, "recip: ... %ld tasks of %ld cannot be run in all\n", bad, nt);
    free(t);
    return bad;
}

void sweep_echo_task(const deck_t *d, long k, FILE *out)
{
    deck_t *t;
    char desc[512];
    if (k == SWEEP_DECK) {
        deck_echo(d, out);
        if (d->nsweep == 0) model_echo_auto(d, out);   /* a sweep's differ by task */
        return;
    }
    if (!(t = malloc(sizeof *t))) return;
    sweep_apply(d, k, t);
    sweep_describe(d, k, desc, sizeof desc);
    fprintf(out, "$ task %ld of %ld of the sweep %s: %s\n", k, deck_ntasks(d),
            d->path, desc);
    deck_echo(t, out);
    model_echo_auto(t, out);
    free(t);
}

void sweep_echo_memory(const deck_t *d, long k, FILE *out)
{
    deck_t *t;
    if (k == SWEEP_DECK) {
        if (d->nsweep == 0) model_echo_memory(d, out);   /* a sweep's differ by task */
        return;
    }
    if (!(t = malloc(sizeof *t))) return;
    sweep_apply(d, k, t);
    model_echo_memory(t, out);
    free(t);
}

/* Write "rc\n" into DIR/status.  0 or -1. */
static int sweep_write_status(const char *dir, int rc)
{
    out_t o;
    if (out_open(&o, dir, "status")) return -1;
    fprintf(o.f, "%d\n", rc);
    return out_close(&o);
}

/* One run: the deck d itself into DIR (k = SWEEP_DECK), or task k of the
 * sweep d into DIR/task-NNNN.  The same steps either way: the folder made,
 * its deck.echo and run.info, the run, its cost; a task also clears what
 * an earlier run left, and ends with its status file. */
typedef struct {
    const deck_t *d;      /* the deck as read */
    long k;               /* the task, or SWEEP_DECK */
    deck_t *t;            /* the deck that runs: d, or task k's */
    char dir[4096];       /* its folder */
    char what[64];        /* the folder, for messages */
    int existed;          /* the folder was there before the run */
    folder_lock_t lock;   /* held from before the first write to the end */
    time_t start;         /* when the run started (run.info) */
    double cpu0, wall0;   /* and its clocks then */
} sweep_one;

/* Take the lock of the folder dir (what names it in messages): one run
 * per folder.  0, or RUN_BADDECK having said who holds it, or why it
 * cannot be taken. */
static int sweep_lock(folder_lock_t *l, const char *dir, const char *what)
{
    static int warned = 0;
    long pid;
    char host[256], who[320];
    int rc = folder_lock(l, dir, &pid, host, sizeof host);
    if (rc == 0) return 0;
    if (rc == 2) {            /* no locks here: one run per folder is then the user's care */
        if (!warned)
            fprintf(stderr, "recip: warning: %s %s cannot be locked (%s): the run goes on, "
                    "but nothing stops a second run into it\n", what, dir, out_error());
        warned = 1;
        return 0;
    }
    if (rc < 0) {
        fprintf(stderr, "recip: cannot use %s %s: %s\n", what, dir, out_error_for(dir));
        return RUN_BADDECK;
    }
    if (pid > 0)
        snprintf(who, sizeof who, "pid %ld%s%s", pid, host[0] ? " on " : "", host);
    else
        snprintf(who, sizeof who, "a process that does not say its pid");
    fprintf(stderr, "recip: %s %s is in use by another run of recip (%s, the holder of "
            "%s/.lock): one run per folder; nothing written: wait for it to end, or give "
            "another -o\n", what, dir, who, dir);
    return RUN_BADDECK;
}

/* The run's deck and folder.  0, or an exit status having said why. */
static int sweep_one_begin(sweep_one *o, const deck_t *d, long k, const char *dir)
{
    memset(o, 0, sizeof *o);
    o->lock.fd = -1;
    o->d = d;
    o->k = k;
    o->start = time(NULL);
    o->cpu0 = out_clock(1);
    o->wall0 = out_clock(0);
    if (!(o->t = malloc(sizeof *o->t))) {
        fprintf(stderr, "recip: out of memory\n");
        return RUN_NUMFAIL;
    }
    if (k == SWEEP_DECK) {
        *o->t = *d;
        snprintf(o->dir, sizeof o->dir, "%s", dir);
        snprintf(o->what, sizeof o->what, "the output folder");
        return 0;
    }
    sweep_apply(d, k, o->t);
    snprintf(o->what, sizeof o->what, "the folder of task %ld", k);
    if (sweep_taskdir(dir, k, o->dir, sizeof o->dir)) {
        fprintf(stderr, "recip: the folder of task %ld in %s: %s\n", k, dir,
                strerror(ENAMETOOLONG));
        return RUN_BADDECK;
    }
    return 0;
}

/* DIR/deck.echo (the deck that runs) and DIR/run.info, which lists the
 * outputs the run may write (folder.h).  0 or -1. */
static int sweep_one_echo(const sweep_one *o, int restart)
{
    char outputs[8192];
    out_t e;
    if (out_open(&e, o->dir, "deck.echo")) return -1;
    sweep_echo_task(o->d, o->k, e.f);
    if (out_close(&e)) return -1;
    folder_outputs(o->t, o->k == SWEEP_DECK ? FOLDER_RUN : FOLDER_TASK, outputs,
                   sizeof outputs);
    return out_runinfo(o->dir, o->d->path, restart, o->start, outputs);
}

/* A task's rerun: the status and summary.dat an earlier run left must not
 * pass for this one's.  0, or -1 with errno and the file in path. */
static int sweep_one_clear(const sweep_one *o, char *path, size_t n)
{
    static const char *const old[] = { "status", "summary.dat" };
    size_t i;
    for (i = 0; i < sizeof old / sizeof old[0]; i++) {
        snprintf(path, n, "%s/%s", o->dir, old[i]);
        if (remove(path) && errno != ENOENT) return -1;
    }
    return 0;
}

/* The folder made, locked and ready before the run.  A folder in use by
 * another run is told before anything else, then a refused restart, both
 * before anything is written; the earlier runs' outputs are removed
 * (folder_clean; a restart keeps them, and its checkpoint), and a restart
 * leaves deck.echo and run.info as they are until its checkpoint is
 * accepted (they are then written after the run).  A folder that cannot
 * be used is the user's to fix, as a bad deck is: RUN_BADDECK, nothing
 * written.  0 when the run may start. */
static int sweep_one_ready(sweep_one *o, int restart)
{
    struct stat st;
    char path[4200];
    o->existed = stat(o->dir, &st) == 0 && S_ISDIR(st.st_mode);
    if (o->existed && sweep_lock(&o->lock, o->dir, o->what)) return RUN_BADDECK;
    if (restart && run_restart_check(o->t, o->dir, stderr)) return RUN_BADDECK;
    if (out_mkdir(o->dir)) {
        fprintf(stderr, "recip: cannot use %s %s: %s\n", o->what, o->dir,
                out_error_for(o->dir));
        return RUN_BADDECK;
    }
    if (!o->existed && sweep_lock(&o->lock, o->dir, o->what)) return RUN_BADDECK;
    if (folder_clean(o->dir, restart, path, sizeof path) ||
        (!restart && o->k != SWEEP_DECK && sweep_one_clear(o, path, sizeof path))) {
        fprintf(stderr, "recip: cannot remove what an earlier run left in %s: %s: %s\n",
                o->dir, path, strerror(errno));
        return RUN_BADDECK;
    }
    if (restart) return 0;
    if (sweep_one_echo(o, 0)) {
        fprintf(stderr, "recip: cannot write deck.echo and run.info into %s: %s\n",
                o->dir, out_error());
        if (!o->existed) {             /* a folder made here for nothing */
            snprintf(path, sizeof path, "%s/deck.echo", o->dir);
            remove(path);
            folder_unlock(&o->lock);
            rmdir(o->dir);
        }
        return RUN_BADDECK;
    }
    return 0;
}

/* After the run that ended with status rc: a restart's deck.echo and
 * run.info, the run's cost in run.info, a task's status file.  Returns the
 * exit status (RUN_NUMFAIL for a file that cannot be written after a run
 * that succeeded). */
static int sweep_one_end(const sweep_one *o, int rc, int restart)
{
    if (restart && sweep_one_echo(o, 1)) {
        fprintf(stderr, "recip: cannot write deck.echo and run.info into %s: %s\n",
                o->dir, out_error());
        if (!rc) rc = RUN_NUMFAIL;
    }
    if (out_runtime(o->dir, out_clock(1) - o->cpu0, out_clock(0) - o->wall0, rc)) {
        fprintf(stderr, "recip: cannot write run.info into %s: %s\n", o->dir, out_error());
        if (!rc) rc = RUN_NUMFAIL;
    }
    if (o->k == SWEEP_DECK) return rc;
    if (sweep_write_status(o->dir, rc)) {
        fprintf(stderr, "recip: cannot write the status of task %ld: %s\n", o->k,
                out_error());
        return rc ? rc : RUN_NUMFAIL;
    }
    if (rc) fprintf(stderr, "recip: task %ld failed (exit status %d)\n", o->k, rc);
    return rc;
}

int sweep_run_task(const deck_t *d, long k, const char *dir, int quiet, int restart)
{
    sweep_one o;
    char desc[512];
    int rc = sweep_one_begin(&o, d, k, dir);
    if (!rc) rc = sweep_one_ready(&o, restart);
    if (!rc) {
        if (!quiet && k != SWEEP_DECK) {
            sweep_describe(d, k, desc, sizeof desc);
            fprintf(stderr, "recip: task %ld of %ld (%s) into %s\n", k,
                    deck_ntasks(d), desc, o.dir);
        }
        cache_run_begin();
        rc = run_scene(o.t, o.dir, quiet, restart);
        cache_run_end(rc == RUN_NUMFAIL);    /* a failed run keeps nothing */
        if (!(restart && rc == RUN_BADDECK))    /* refused: nothing touched */
            rc = sweep_one_end(&o, rc, restart);
    }
    folder_unlock(&o.lock);
    free(o.t);
    return rc;
}

/* DIR/deck.echo: the deck of the whole sweep. */
static int sweep_write_echo(const deck_t *d, const char *dir)
{
    out_t o;
    if (out_open(&o, dir, "deck.echo")) return -1;
    deck_echo(d, o.f);
    return out_close(&o);
}

/* The sweep's own folder, for a whole sweep or a collect (what: "" or
 * "collect: ", for messages): made, locked, cleared of what earlier runs
 * left (folder_clean), its deck.echo and run.info written.  0, or
 * RUN_BADDECK having said why (the lock released). */
static int sweep_folder_begin(const deck_t *d, const char *dir, const char *what,
                              folder_lock_t *l, time_t start)
{
    char outputs[512], path[4200];
    if (out_mkdir(dir)) {
        fprintf(stderr, "recip: %scannot use the output folder %s: %s\n", what, dir,
                out_error_for(dir));
        return RUN_BADDECK;
    }
    if (sweep_lock(l, dir, "the sweep's folder")) return RUN_BADDECK;
    if (folder_clean(dir, 0, path, sizeof path)) {
        fprintf(stderr, "recip: %scannot remove what an earlier run left in %s: %s: %s\n",
                what, dir, path, strerror(errno));
        folder_unlock(l);
        return RUN_BADDECK;
    }
    folder_outputs(d, FOLDER_SWEEP, outputs, sizeof outputs);
    if (sweep_write_echo(d, dir) || out_runinfo(dir, d->path, 0, start, outputs)) {
        fprintf(stderr, "recip: %scannot write deck.echo and run.info into %s: %s\n", what,
                dir, out_error());
        folder_unlock(l);
        return RUN_BADDECK;
    }
    return 0;
}

/* The sweep's folder after rc: its cost into run.info, the lock
 * released.  The exit status (RUN_NUMFAIL when run.info cannot be
 * written after rc 0). */
static int sweep_folder_end(const char *dir, folder_lock_t *l, double cpu0, double wall0,
                            int rc)
{
    if (out_runtime(dir, out_clock(1) - cpu0, out_clock(0) - wall0, rc)) {
        fprintf(stderr, "recip: cannot write run.info into %s: %s\n", dir, out_error());
        if (!rc) rc = RUN_NUMFAIL;
    }
    folder_unlock(l);
    return rc;
}

static int sweep_collect_tables(const deck_t *d, const char *dir, int quiet);

int sweep_run_all(const deck_t *d, const char *dir, int quiet)
{
    long nt = deck_ntasks(d), k, nfail = 0;
    double cpu0 = out_clock(1), wall0 = out_clock(0);
    folder_lock_t lock;
    int rc = sweep_folder_begin(d, dir, "", &lock, time(NULL));
    if (rc) return rc;
    for (k = 0; k < nt; k++) {
        rc = sweep_run_task(d, k, dir, quiet, 0);
        if (rc == RUN_INTERRUPTED) {
            fprintf(stderr, "recip: sweep interrupted at task %ld of %ld; "
                            "not collected\n", k, nt);
            return sweep_folder_end(dir, &lock, cpu0, wall0, RUN_INTERRUPTED);
        }
        if (rc) nfail++;
    }
    rc = sweep_collect_tables(d, dir, quiet);
    return sweep_folder_end(dir, &lock, cpu0, wall0, nfail ? RUN_NUMFAIL : rc);
}

/* ------------------------------------------------------------------ */
/* Collect */

/* The file at path into a NUL-terminated buffer (at most 16 MiB), or NULL. */
static char *sweep_slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    char *buf = NULL, *nb;
    size_t len = 0, cap = 0, r;
    if (!f) return NULL;
    for (;;) {
        if (cap - len < 4096) {
            if (cap > 16u << 20) { free(buf); buf = NULL; break; }
            cap = cap ? 2 * cap : 8192;
            nb = realloc(buf, cap);
            if (!nb) { free(buf); buf = NULL; break; }
            buf = nb;
        }
        r = fread(buf + len, 1, cap - len - 1, f);
        len += r;
        if (r == 0) break;
    }
    if (buf && ferror(f)) { free(buf); buf = NULL; }
    fclose(f);
    if (buf) buf[len] = '\0';
    return buf;
}

/* The next line of *p that does not start with '$' (its length in *n),
 * or NULL at the end. */
static const char *sweep_nextcard(const char **p, size_t *n)
{
    while (**p) {
        const char *s = *p, *e = strchr(s, '\n');
        size_t len = e ? (size_t)(e - s) : strlen(s);
        *p = e ? e + 1 : s + len;
        if (s[0] != '$') {
            *n = len;
            return s;
        }
    }
    return NULL;
}

/* Whether two echoes hold the same cards (comment lines aside). */
static int sweep_same_cards(const char *a, const char *b)
{
    for (;;) {
        size_t na = 0, nb = 0;
        const char *la = sweep_nextcard(&a, &na), *lb = sweep_nextcard(&b, &nb);
        if (!la || !lb) return !la && !lb;
        if (na != nb || memcmp(la, lb, na)) return 0;
    }
}

/* The values of the n keys key[] in a summary.dat held in buf into v
 * (nan if absent). */
static void sweep_parse_summary(const char *buf, const enum report_key *key, int n, double *v)
{
    int i;
    for (i = 0; i < n; i++) v[i] = NAN;
    while (*buf) {
        const char *e = strchr(buf, '\n');
        size_t len = e ? (size_t)(e - buf) : strlen(buf);
        char line[256], name[64], val[64];
        if (buf[0] != '#' && len < sizeof line) {
            memcpy(line, buf, len);
            line[len] = '\0';
            if (sscanf(line, "%63s %63s", name, val) == 2)
                for (i = 0; i < n; i++)
                    if (!strcmp(name, report_keys[key[i]].name)) {
                        char *end;
                        double x = strtod(val, &end);
                        v[i] = *end ? NAN : x;
                    }
        }
        buf += len + (e ? 1 : 0);
    }
}

/* The exit status in the status file held in buf, or -1 if unreadable. */
static int sweep_parse_status(const char *buf)
{
    char *end;
    long x = strtol(buf, &end, 10);
    while (*end == ' ' || *end == '\n' || *end == '\r' || *end == '\t') end++;
    return end == buf || *end || x < 0 || x > 255 ? -1 : (int)x;
}

/* Inspect task k's folder: its state into r, the key values into v (nan
 * unless the task finished).  expect is the echo that task k should have. */
static void sweep_read_task(const char *tdir, const char *expect, sweep_res *r,
                            double *v)
{
    char path[4200], *st, *sum, *echo;
    int i;
    for (i = 0; i < NALL; i++) v[i] = NAN;
    snprintf(path, sizeof path, "%s/status", tdir);
    st = sweep_slurp(path);
    snprintf(path, sizeof path, "%s/summary.dat", tdir);
    sum = sweep_slurp(path);
    snprintf(path, sizeof path, "%s/deck.echo", tdir);
    echo = sweep_slurp(path);
    r->status = st ? sweep_parse_status(st) : 0;
    if (echo && expect && !sweep_same_cards(echo, expect))
        r->state = T_STALE;
    else if (st && r->status != 0)
        r->state = T_FAILED;
    else if (!sum)
        r->state = T_MISSING;
    else if (!st)
        r->state = T_UNFINISHED;
    else {
        r->state = T_OK;
        sweep_parse_summary(sum, sweep_keys, NALL, v);
    }
    r->w = v[COL_W];
    r->wb = v[COL_WBULK];
    r->werr = v[COL_WERR];
    free(st);
    free(sum);
    free(echo);
}

/* One line per state (and per exit status for the failed ones) naming the
 * tasks in it as ranges ("3 5-9 12"), each line starting with lead, long
 * lists wrapped. */
static void sweep_name_tasks(FILE *f, const char *lead, const sweep_res *r,
                             long nt)
{
    static const char *const why[T_NSTATE] = {
        "", "missing (no summary.dat)",
        "unfinished (summary.dat but no status file: still running or killed)",
        "failed", "stale (its deck.echo is not this deck's task)"
    };
    int st;
    for (st = T_MISSING; st < T_NSTATE; st++) {
        int code = -2;
        for (;;) {
            /* for T_FAILED, one line per exit status, smallest first */
            long k, a, col = 0;
            char head[160];
            int next = 1000;
            if (st == T_FAILED) {
                for (k = 0; k < nt; k++)
                    if (r[k].state == T_FAILED && r[k].status > code &&
                        r[k].status < next)
                        next = r[k].status;
                if (next == 1000) break;
                code = next;
                if (code == RUN_NUMFAIL)
                    snprintf(head, sizeof head, "failed (status 3, numerical failure)");
                else if (code == RUN_INTERRUPTED)
                    snprintf(head, sizeof head, "failed (status 4, interrupted)");
                else if (code < 0)
                    snprintf(head, sizeof head, "failed (unreadable status file)");
                else
                    snprintf(head, sizeof head, "failed (status %d)", code);
            } else
                snprintf(head, sizeof head, "%s", why[st]);
            for (k = 0; k < nt; k++) {
                long b;
                if (r[k].state != st || (st == T_FAILED && r[k].status != code))
                    continue;
                for (b = k; b + 1 < nt && r[b + 1].state == st &&
                            (st != T_FAILED || r[b + 1].status == code); b++)
                    ;
                if (col == 0 || col > 72) {
                    if (col) fputc('\n', f);
                    col = fprintf(f, "%s%s:", lead, head);
                }
                a = b > k ? fprintf(f, " %ld-%ld", k, b) : fprintf(f, " %ld", k);
                col += a;
                k = b;
            }
            if (col) fputc('\n', f);
            if (st != T_FAILED) break;
        }
    }
}

/* A figure table: W_hat and W_hat_bulk against swept name sx, one gnuplot
 * block (two blank lines apart) per combination of the other names, in
 * task order; rows sorted by the swept value, nan where a task did not
 * finish. */
static int sweep_figure(const deck_t *d, const char *dir, int sx,
                        const char *name, const char *what, const sweep_res *r)
{
    long nt = deck_ntasks(d), stride[DECK_MAXSWEEP], k, blk = 0;
    int s, i, j, nx = d->sweep[sx].n, ncol = 0, order[DECK_MAXLIST];
    double xv[DECK_MAXLIST];
    char lab[DECK_MAXSWEEP + 4][128];
    const char *labels[DECK_MAXSWEEP + 4];
    deck_t *t = malloc(sizeof *t);
    out_t o;
    if (!t) return -1;
    stride[d->nsweep - 1] = 1;
    for (s = d->nsweep - 2; s >= 0; s--) stride[s] = stride[s + 1] * d->sweep[s + 1].n;

    sweep_label(d, d->sweep[sx].name, lab[ncol++], sizeof lab[0]);
    sweep_key_label(COL_W, lab[ncol++], sizeof lab[0]);
    sweep_key_label(COL_WBULK, lab[ncol++], sizeof lab[0]);
    snprintf(lab[ncol++], sizeof lab[0], "task task number, folder task-NNNN");
    for (s = 0; s < d->nsweep; s++)
        if (s != sx) sweep_label(d, d->sweep[s].name, lab[ncol++], sizeof lab[0]);
    snprintf(lab[ncol++], sizeof lab[0], "%s %s", report_keys[KEY_W_HAT_ERR].name,
             report_keys[KEY_W_HAT_ERR].meaning);
    for (i = 0; i < ncol; i++) labels[i] = lab[i];

    /* the order of the swept values (the same in every block) */
    for (i = 0; i < nx; i++) {
        sweep_apply(d, (long)i * stride[sx], t);
        xv[i] = sweep_get(t, d->sweep[sx].name);
        order[i] = i;
    }
    for (i = 1; i < nx; i++)
        for (j = i; j > 0 && xv[order[j - 1]] > xv[order[j]]; j--) {
            int tmp = order[j];
            order[j] = order[j - 1];
            order[j - 1] = tmp;
        }

    if (out_open(&o, dir, name)) { free(t); return -1; }
    out_header(&o, what, ncol, labels);
    for (k = 0; k < nt; k++) {
        char desc[512] = "";
        size_t len = 0;
        if ((k / stride[sx]) % nx != 0) continue;   /* a block starts where x is first */
        sweep_apply(d, k, t);
        for (s = 0; s < d->nsweep; s++) {
            int a;
            if (s == sx) continue;
            a = snprintf(desc + len, sizeof desc - len, "%s%s = %.9g", len ? ", " : "",
                         d->sweep[s].name, sweep_get(t, d->sweep[s].name));
            if (a > 0 && (size_t)a < sizeof desc - len) len += (size_t)a;
        }
        fprintf(o.f, "%s# block %ld%s%s\n", blk ? "\n\n" : "", blk,
                len ? ": " : "", desc);
        for (i = 0; i < nx; i++) {
            long kk = k + (long)order[i] * stride[sx];
            const sweep_res *q = &r[kk];
            double v[2];
            v[0] = q->state == T_OK ? q->w : NAN;
            v[1] = q->state == T_OK ? q->wb : NAN;
            fprintf(o.f, "%16.9e", xv[order[i]]);
            for (j = 0; j < 2; j++)
                if (isnan(v[j])) fprintf(o.f, " %16s", "nan");
                else fprintf(o.f, " %16.9e", v[j]);
            fprintf(o.f, " %6ld", kk);
            sweep_apply(d, kk, t);
            for (s = 0; s < d->nsweep; s++)
                if (s != sx) fprintf(o.f, " %16.9e", sweep_get(t, d->sweep[s].name));
            if (isnan(q->werr)) fprintf(o.f, " %16s", "nan");
            else fprintf(o.f, " %16.9e", q->werr);
            fputc('\n', o.f);
        }
        blk++;
    }
    free(t);
    return out_close(&o);
}

/* The labels of sweep.dat's columns into lab, labels pointing at them:
 * the task, the swept names, the keys, the status, the keys after it.
 * Their number. */
static int sweep_table_labels(const deck_t *d, char lab[][128], const char **labels)
{
    int ncol = 0, s, i;
    snprintf(lab[ncol++], 128, "task task number, folder task-NNNN");
    for (s = 0; s < d->nsweep; s++)
        sweep_label(d, d->sweep[s].name, lab[ncol++], 128);
    for (i = 0; i < NKEY; i++)
        sweep_key_label(i, lab[ncol++], 128);
    snprintf(lab[ncol++], 128, "status the task's exit status "
             "(0 finished; -1 missing, unfinished or stale)");
    for (i = NKEY; i < NALL; i++)
        sweep_key_label(i, lab[ncol++], 128);
    for (i = 0; i < ncol; i++) labels[i] = lab[i];
    return ncol;
}

/* Read task k's folder in DIR into r (its key values into v), against the
 * echo the task should have.  0, or -1 with errno. */
static int sweep_collect_task(const deck_t *d, long k, const char *dir, sweep_res *r,
                              double *v)
{
    char tdir[4096], *expect = NULL;
    size_t elen = 0;
    FILE *m;
    if (sweep_taskdir(dir, k, tdir, sizeof tdir)) {
        errno = ENAMETOOLONG;
        return -1;
    }
    if (!(m = open_memstream(&expect, &elen))) return -1;
    sweep_echo_task(d, k, m);
    if (fclose(m)) {
        free(expect);
        return -1;
    }
    sweep_read_task(tdir, expect, r, v);
    free(expect);
    return 0;
}

/* The value of sweep.dat's key i, v, in its column. */
static void sweep_table_value(FILE *f, int i, double v)
{
    if (isnan(v)) fprintf(f, " %16s", "nan");
    else if (report_keys[sweep_keys[i]].integer && v == floor(v) && fabs(v) < 1e15)
        fprintf(f, " %16.0f", v);
    else fprintf(f, " %16.9e", v);
}

/* Task k's row of sweep.dat (t: a deck to set its values in). */
static void sweep_table_row(FILE *f, const deck_t *d, long k, deck_t *t,
                            const sweep_res *r, const double *v)
{
    int s, i;
    sweep_apply(d, k, t);
    fprintf(f, "%6ld", k);
    for (s = 0; s < d->nsweep; s++)
        fprintf(f, " %16.9e", sweep_get(t, d->sweep[s].name));
    for (i = 0; i < NKEY; i++) sweep_table_value(f, i, v[i]);
    fprintf(f, " %3d", r->state == T_OK ? 0 : r->state == T_FAILED ? r->status : -1);
    for (i = NKEY; i < NALL; i++) sweep_table_value(f, i, v[i]);
    fputc('\n', f);
}

/* The last lines of sweep.dat: how many tasks finished, which did not. */
static void sweep_table_tail(FILE *f, const sweep_res *r, long nt, const long *count)
{
    fprintf(f, "# %ld of %ld tasks finished", count[T_OK], nt);
    if (count[T_OK] < nt)
        fprintf(f, "; missing %ld, unfinished %ld, failed %ld, stale %ld",
                count[T_MISSING], count[T_UNFINISHED], count[T_FAILED], count[T_STALE]);
    fputc('\n', f);
    sweep_name_tasks(f, "# ", r, nt);
}

/* DIR/sweep.dat, one row per task, each task's folder read into r[k] and
 * counted by state.  0, or RUN_NUMFAIL having said why. */
static int sweep_write_table(const deck_t *d, const char *dir, sweep_res *r, long *count)
{
    long nt = deck_ntasks(d), k;
    char lab[DECK_MAXSWEEP + NALL + 2][128];
    const char *labels[DECK_MAXSWEEP + NALL + 2];
    int ncol = sweep_table_labels(d, lab, labels);
    deck_t *t = malloc(sizeof *t);
    out_t o;
    if (!t || out_open(&o, dir, "sweep.dat")) {
        if (t) fprintf(stderr, "recip: collect: cannot write the tables into %s: %s\n",
                       dir, out_error());
        else fprintf(stderr, "recip: out of memory\n");
        free(t);
        return RUN_NUMFAIL;
    }
    out_header(&o, "one row per task of the sweep; nan where a task has no value "
                   "(the key is not in its summary.dat, or the task did not finish)",
               ncol, labels);
    for (k = 0; k < nt; k++) {
        double v[NALL];
        if (sweep_collect_task(d, k, dir, &r[k], v)) {
            fprintf(stderr, "recip: collect: task %ld: %s\n", k, strerror(errno));
            out_abort(&o);
            free(t);
            return RUN_NUMFAIL;
        }
        count[r[k].state]++;
        sweep_table_row(o.f, d, k, t, &r[k], v);
    }
    free(t);
    sweep_table_tail(o.f, r, nt, count);
    if (out_close(&o)) {
        fprintf(stderr, "recip: collect: cannot write the tables into %s: %s\n", dir,
                out_error());
        return RUN_NUMFAIL;
    }
    return 0;
}

/* The figure tables the swept names make meaningful.  0 or -1. */
static int sweep_write_figures(const deck_t *d, const char *dir, const sweep_res *r)
{
    int sv = deck_sweep_find(d, "V_HAT"), sm = deck_sweep_find(d, "MU_T");
    if (!d->sliding) return 0;
    if (sv >= 0 && sweep_figure(d, dir, sv, "sweep-W_vs_V.dat",
            "dissipated energy per cycle against the sliding speed, "
            "one block per value of the other swept names", r))
        return -1;
    if (sm >= 0 && sweep_figure(d, dir, sm, "sweep-W_vs_MU.dat",
            "dissipated energy per cycle against the Tabor parameter, "
            "one block per value of the other swept names", r))
        return -1;
    return 0;
}

/* DIR/summary.dat of the sweep: its tasks by state.  0 or -1. */
static int sweep_write_counts(const char *dir, long nt, const long *count)
{
    out_t o;
    if (out_open(&o, dir, "summary.dat")) return -1;
    fprintf(o.f, "# recip %s summary.dat: key value, the tasks of the sweep "
                 "(their results: sweep.dat)\n", RECIP_VERSION);
    fprintf(o.f, "tasks          %ld\n", nt);
    fprintf(o.f, "finished       %ld\n", count[T_OK]);
    fprintf(o.f, "missing        %ld\n", count[T_MISSING]);
    fprintf(o.f, "unfinished     %ld\n", count[T_UNFINISHED]);
    fprintf(o.f, "failed         %ld\n", count[T_FAILED]);
    fprintf(o.f, "stale          %ld\n", count[T_STALE]);
    return out_close(&o);
}

/* The collect's tables in the sweep's folder dir, made and locked. */
static int sweep_collect_tables(const deck_t *d, const char *dir, int quiet)
{
    long nt = deck_ntasks(d), count[T_NSTATE] = { 0 };
    sweep_res *r = malloc((size_t)nt * sizeof *r);
    int rc;
    if (!r) {
        fprintf(stderr, "recip: out of memory\n");
        return RUN_NUMFAIL;
    }
    rc = sweep_write_table(d, dir, r, count);
    if (!rc && (sweep_write_figures(d, dir, r) || sweep_write_counts(dir, nt, count))) {
        fprintf(stderr, "recip: collect: cannot write the tables into %s: %s\n", dir,
                out_error());
        rc = RUN_NUMFAIL;
    }
    if (rc) {
        free(r);
        return rc;
    }
    if (count[T_OK] < nt) {
        fprintf(stderr, "recip: collect: %ld of %ld tasks finished in %s\n",
                count[T_OK], nt, dir);
        sweep_name_tasks(stderr, "recip: ", r, nt);
        rc = RUN_NUMFAIL;
    }
    if (!quiet)   /* the result line (doc/output.md): the table and its rows */
        fprintf(stderr, "recip: result: %s/sweep.dat written, %ld rows (one a task: %ld "
                "finished, %ld not)\n", dir, nt, count[T_OK], nt - count[T_OK]);
    free(r);
    return rc;
}

int sweep_collect(const deck_t *d, const char *dir, int quiet)
{
    double cpu0 = out_clock(1), wall0 = out_clock(0);
    folder_lock_t lock;
    int rc = sweep_folder_begin(d, dir, "collect: ", &lock, time(NULL));
    if (rc) return rc;
    return sweep_folder_end(dir, &lock, cpu0, wall0, sweep_collect_tables(d, dir, quiet));
}
