/* main.c -- recip's command line (doc/interface.md, doc/recip.1). */
#include "cache.h"
#include "deck.h"
#include "out.h"
#include "run.h"
#include "suggest.h"
#include "sweep.h"

#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* OpenBLAS's thread control, when the BLAS in use is OpenBLAS. */
void openblas_set_num_threads(int n) __attribute__((weak));

/* One BLAS thread unless OPENBLAS_NUM_THREADS says otherwise: the dense
 * and banded work of a step is too small to share, and batch runs share
 * the cores between tasks instead (and one thread is bit-reproducible). */
static void blas_threads(void)
{
    if (openblas_set_num_threads && !getenv("OPENBLAS_NUM_THREADS"))
        openblas_set_num_threads(1);
}

static void usage(FILE *f)
{
    fprintf(f,
        "usage: recip [options] DECK\n"
        "  -o DIR        output folder (default output/<DECK name>/)\n"
        "  -q            quiet: no progress, cycle or result lines on stderr\n"
        "                (warnings and errors still)\n"
        "  --echo        print the deck with every default filled in, then exit\n"
        "  --list        print the number of tasks of a sweep deck, then exit\n"
        "  --task N      run task N (0-based) of a sweep deck into DIR/task-NNNN/\n"
        "                (default $SLURM_ARRAY_TASK_ID when set); a sweep deck\n"
        "                without --task runs every task in turn, then collects\n"
        "  --collect     merge the finished tasks of a sweep into DIR/sweep.dat\n"
        "  --restart     resume a sliding run from the checkpoint in the output folder\n"
        "  --cache       list the cache of G and of loaded starts (no deck);\n"
        "                --cache clear empties it\n"
        "  --help        this text;  --version  the code version\n"
        "exit status: 0 ok, 2 bad deck or usage, 3 numerical failure, "
        "4 interrupted\n");
}

/* "unknown option", with the deck reader's "did you mean" when the
 * option is probably a misspelling of one (--restrat), else the usage. */
static void unknown_option(const char *a)
{
    static const char *const opt[] = { "-o", "-q", "--echo", "--list", "--task",
                                       "--collect", "--restart", "--help",
                                       "--version", "--cache" };
    char low[32];
    const char *sug = NULL;
    size_t k;
    for (k = 0; a[k] && k + 1 < sizeof low; k++)
        low[k] = (char)tolower((unsigned char)a[k]);
    low[k] = '\0';
    if (!a[k]) sug = suggest_word(low, opt, (int)(sizeof opt / sizeof opt[0]));
    if (sug) {
        fprintf(stderr, "recip: unknown option '%s', did you mean %s? (recip --help "
                        "lists the options)\n", a, sug);
        return;
    }
    fprintf(stderr, "recip: unknown option '%s'\n", a);
    usage(stderr);
}

/* output/<base name of deck without .deck> */
static void default_outdir(const char *deck, char *dir, size_t n)
{
    const char *b = strrchr(deck, '/');
    size_t len;
    b = b ? b + 1 : deck;
    len = strlen(b);
    if (len > 5 && strcmp(b + len - 5, ".deck") == 0) len -= 5;
    snprintf(dir, n, "output/%.*s", (int)len, b);
}

/* A task number: decimal digits only (leading zeros allowed).  The number,
 * or -1. */
static long task_number(const char *a)
{
    char *end;
    long k;
    if (!a || *a < '0' || *a > '9') return -1;
    errno = 0;
    k = strtol(a, &end, 10);
    return *end || errno ? -1 : k;
}

/* What the command line asks for. */
typedef struct {
    const char *deckpath;
    const char *outdir;   /* -o, or NULL: output/<deck name> */
    const char *taskarg;  /* the task as given (or $SLURM_ARRAY_TASK_ID), or NULL */
    long task;            /* its number */
    int quiet, echo, list, collect, restart;
    int cache;            /* --cache: 1 list, 2 clear */
} options;

/* The argument argv[*i] into o (an option's value too: *i moves past it).
 * -1 to go on, else the exit status to return: 0 after --help or
 * --version, RUN_BADDECK having said why. */
static int parse_arg(int argc, char **argv, int *i, options *o)
{
    const char *a = argv[*i];
    if (!strcmp(a, "-o") && *i + 1 < argc) {
        if (!*(o->outdir = argv[++*i])) {
            fprintf(stderr, "recip: -o: an empty folder name, expected a folder\n");
            return RUN_BADDECK;
        }
    }
    else if (!strcmp(a, "-q")) o->quiet = 1;
    else if (!strcmp(a, "--echo")) o->echo = 1;
    else if (!strcmp(a, "--list")) o->list = 1;
    else if (!strcmp(a, "--collect")) o->collect = 1;
    else if (!strcmp(a, "--restart")) o->restart = 1;
    else if (!strcmp(a, "--cache")) {
        o->cache = 1;
        if (*i + 1 < argc && (!strcmp(argv[*i + 1], "clear") || !strcmp(argv[*i + 1], "list")))
            o->cache = strcmp(argv[++*i], "clear") ? 1 : 2;
    }
    else if (!strcmp(a, "--task") && *i + 1 < argc) {
        o->taskarg = argv[++*i];
        if ((o->task = task_number(o->taskarg)) < 0) {
            fprintf(stderr, "recip: --task: '%s' is not a task number, "
                            "expected an integer >= 0\n", o->taskarg);
            return RUN_BADDECK;
        }
    }
    else if (!strcmp(a, "--help") || !strcmp(a, "-h")) { usage(stdout); return 0; }
    else if (!strcmp(a, "--version")) { printf("recip %s\n", RECIP_VERSION); return 0; }
    else if (!strcmp(a, "-o") || !strcmp(a, "--task")) {
        fprintf(stderr, "recip: option %s needs a value\n", a);
        usage(stderr);
        return RUN_BADDECK;
    } else if (a[0] == '-' && a[1] != '\0') {
        unknown_option(a);
        return RUN_BADDECK;
    } else if (!o->deckpath) o->deckpath = a;
    else {
        fprintf(stderr, "recip: one deck only ('%s' and '%s')\n", o->deckpath, a);
        return RUN_BADDECK;
    }
    return -1;
}

/* The task to run: --task N, else for a sweep deck the job array's index
 * (a deck without SWEEP is one job of the array, whatever its index), in
 * range of the deck's ntasks.  0, or RUN_BADDECK having said why. */
static int pick_task(options *o, const deck_t *d, long ntasks)
{
    const char *env = getenv("SLURM_ARRAY_TASK_ID");
    int from_env = 0;
    if (!o->taskarg && !o->collect && !o->echo && !o->list && d->nsweep > 0 && env && *env) {
        if ((o->task = task_number(env)) < 0) {
            fprintf(stderr, "recip: SLURM_ARRAY_TASK_ID is '%s', expected a task "
                            "number (or --task N)\n", env);
            return RUN_BADDECK;
        }
        o->taskarg = env;
        from_env = 1;
    }
    if (o->taskarg && o->task >= ntasks) {
        fprintf(stderr, "recip: no task %ld in %s: it has %ld task%s (0 to %ld)%s\n",
                o->task, o->deckpath, ntasks, ntasks > 1 ? "s" : "", ntasks - 1,
                from_env ? " [from SLURM_ARRAY_TASK_ID]" : "");
        return RUN_BADDECK;
    }
    return 0;
}

/* What the options ask of the deck d, read and valid: its echo, its
 * number of tasks, or its runs (a deck without SWEEP is a sweep of one
 * task whose folder is DIR itself).  The exit status. */
static int run_deck(options *o, const deck_t *d)
{
    long ntasks = deck_ntasks(d);
    char dir[4096];
    int rc = pick_task(o, d, ntasks);
    if (rc) return rc;
    if (o->restart && !o->echo && !o->list && (o->collect || (d->nsweep > 0 && !o->taskarg))) {
        fprintf(stderr, "recip: --restart resumes one run: %s\n", o->collect ?
                "not with --collect" : "name the task of the sweep to resume (--task N)");
        return RUN_BADDECK;
    }
    if (o->echo) {
        sweep_echo_task(d, o->taskarg ? o->task : SWEEP_DECK, stdout);
        sweep_echo_memory(d, o->taskarg ? o->task : SWEEP_DECK, stdout);
        return 0;
    }
    if (sweep_check(d, stderr)) {
        fprintf(stderr, "recip: %s cannot be run; nothing written\n", o->deckpath);
        return RUN_BADDECK;
    }
    if (o->list) {
        printf("%ld\n", ntasks);
        return 0;
    }
    if (o->outdir) snprintf(dir, sizeof dir, "%s", o->outdir);
    else default_outdir(o->deckpath, dir, sizeof dir);
    if (o->collect) return sweep_collect(d, dir, o->quiet);
    if (d->nsweep > 0 && !o->taskarg) return sweep_run_all(d, dir, o->quiet);
    return sweep_run_task(d, o->taskarg ? o->task : SWEEP_DECK, dir, o->quiet, o->restart);
}

int main(int argc, char **argv)
{
    options o;
    deck_t *d;
    int i, nerr, rc;
    memset(&o, 0, sizeof o);
    o.task = -1;
    for (i = 1; i < argc; i++)
        if ((rc = parse_arg(argc, argv, &i, &o)) >= 0) return rc;
    blas_threads();
    run_signals();
    if (o.cache) {
        if (o.deckpath) {
            fprintf(stderr, "recip: --cache takes no deck ('%s')\n", o.deckpath);
            return RUN_BADDECK;
        }
        return (o.cache == 2 ? cache_clear(stdout) : cache_list(stdout)) ? RUN_NUMFAIL : 0;
    }
    if (!o.deckpath) {
        usage(stderr);
        return RUN_BADDECK;
    }
    if (o.collect && o.taskarg) {
        fprintf(stderr, "recip: --collect merges every task: not with --task\n");
        return RUN_BADDECK;
    }
    if (!(d = malloc(sizeof *d))) return RUN_NUMFAIL;
    nerr = deck_read(o.deckpath, d, stderr);
    if (nerr) {
        fprintf(stderr, "recip: %d error%s in %s; nothing written\n", nerr,
                nerr > 1 ? "s" : "", o.deckpath);
        rc = RUN_BADDECK;
    } else
        rc = run_deck(&o, d);
    free(d);
    return rc;
}
