/* main.c -- recip's command line (doc/interface.md, doc/recip.1). */
#include "deck.h"
#include "model.h"
#include "out.h"
#include "run.h"
#include "sweep.h"

#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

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
        "  -q            quiet: no progress on stderr\n"
        "  --echo        print the deck with every default filled in, then exit\n"
        "  --list        print the number of tasks of a sweep deck, then exit\n"
        "  --task N      run task N (0-based) of a sweep deck into DIR/task-NNNN/\n"
        "                (default $SLURM_ARRAY_TASK_ID when set); a sweep deck\n"
        "                without --task runs every task in turn, then collects\n"
        "  --collect     merge the finished tasks of a sweep into DIR/sweep.dat\n"
        "  --restart     resume a sliding run from the checkpoint in the output folder\n"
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
                                       "--version" };
    char low[32];
    const char *sug = NULL;
    size_t k;
    for (k = 0; a[k] && k + 1 < sizeof low; k++)
        low[k] = (char)tolower((unsigned char)a[k]);
    low[k] = '\0';
    if (!a[k]) sug = deck_suggest(low, opt, (int)(sizeof opt / sizeof opt[0]));
    if (sug) {
        fprintf(stderr, "recip: unknown option '%s', did you mean %s? (recip --help "
                        "lists the options)\n", a, sug);
        return;
    }
    fprintf(stderr, "recip: unknown option '%s'\n", a);
    usage(stderr);
}

/* DIR/deck.echo (the deck with every default) and DIR/run.info.  0 or -1. */
static int write_echo(const deck_t *d, const char *dir, const char *deckpath,
                      int restart, time_t start)
{
    out_t o;
    if (out_open(&o, dir, "deck.echo")) return -1;
    deck_echo(d, o.f);
    model_echo_auto(d, o.f);
    if (out_close(&o)) return -1;
    return out_runinfo(dir, deckpath, restart, start);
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

int main(int argc, char **argv)
{
    const char *deckpath = NULL, *outdir = NULL, *taskarg = NULL, *env;
    int quiet = 0, echo = 0, list = 0, collect = 0, restart = 0, i, nerr, rc;
    long task = -1, ntasks;
    char dir[4096];
    deck_t *d;

    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "-o") && i + 1 < argc) {
            if (!*(outdir = argv[++i])) {
                fprintf(stderr, "recip: -o: an empty folder name, expected a folder\n");
                return RUN_BADDECK;
            }
        }
        else if (!strcmp(a, "-q")) quiet = 1;
        else if (!strcmp(a, "--echo")) echo = 1;
        else if (!strcmp(a, "--list")) list = 1;
        else if (!strcmp(a, "--collect")) collect = 1;
        else if (!strcmp(a, "--restart")) restart = 1;
        else if (!strcmp(a, "--task") && i + 1 < argc) {
            taskarg = argv[++i];
            if ((task = task_number(taskarg)) < 0) {
                fprintf(stderr, "recip: --task: '%s' is not a task number, "
                                "expected an integer >= 0\n", taskarg);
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
        } else if (!deckpath) deckpath = a;
        else {
            fprintf(stderr, "recip: one deck only ('%s' and '%s')\n", deckpath, a);
            return RUN_BADDECK;
        }
    }
    blas_threads();
    run_signals();
    if (!deckpath) {
        usage(stderr);
        return RUN_BADDECK;
    }
    if (collect && taskarg) {
        fprintf(stderr, "recip: --collect merges every task: not with --task\n");
        return RUN_BADDECK;
    }
    d = malloc(sizeof *d);
    if (!d) return RUN_NUMFAIL;
    nerr = deck_read(deckpath, d, stderr);
    if (nerr) {
        fprintf(stderr, "recip: %d error%s in %s; nothing written\n", nerr,
                nerr > 1 ? "s" : "", deckpath);
        free(d);
        return RUN_BADDECK;
    }
    ntasks = deck_ntasks(d);
    /* a job array's index names the task of a sweep deck to run (a deck
     * without SWEEP is one job of the array, whatever its index) */
    env = getenv("SLURM_ARRAY_TASK_ID");
    if (!taskarg && !collect && !echo && !list && d->nsweep > 0 && env && *env) {
        if ((task = task_number(env)) < 0) {
            fprintf(stderr, "recip: SLURM_ARRAY_TASK_ID is '%s', expected a task "
                            "number (or --task N)\n", env);
            free(d);
            return RUN_BADDECK;
        }
        taskarg = env;
    }
    if (taskarg && task >= ntasks) {
        fprintf(stderr, "recip: no task %ld in %s: it has %ld task%s (0 to %ld)%s\n",
                task, deckpath, ntasks, ntasks > 1 ? "s" : "", ntasks - 1,
                taskarg == env ? " [from SLURM_ARRAY_TASK_ID]" : "");
        free(d);
        return RUN_BADDECK;
    }
    if (restart && !echo && !list && (collect || (d->nsweep > 0 && !taskarg))) {
        fprintf(stderr, "recip: --restart resumes one run: %s\n", collect ?
                "not with --collect" : "name the task of the sweep to resume (--task N)");
        free(d);
        return RUN_BADDECK;
    }
    if (echo) {
        if (taskarg) sweep_echo_task(d, task, stdout);
        else {
            deck_echo(d, stdout);
            if (d->nsweep == 0) model_echo_auto(d, stdout);
        }
        free(d);
        return 0;
    }
    if (sweep_check(d, stderr)) {
        fprintf(stderr, "recip: %s cannot be run; nothing written\n", deckpath);
        free(d);
        return RUN_BADDECK;
    }
    if (list) { printf("%ld\n", ntasks); free(d); return 0; }

    if (outdir) snprintf(dir, sizeof dir, "%s", outdir);
    else default_outdir(deckpath, dir, sizeof dir);
    if (collect) rc = sweep_collect(d, dir, quiet);
    else if (taskarg) rc = sweep_run_task(d, task, dir, quiet, restart);
    else if (d->nsweep > 0) rc = sweep_run_all(d, dir, quiet);
    else {
        /* --restart: the folder's deck.echo and run.info are those of the
         * run being resumed until the checkpoint is found to be this deck's
         * (a refused restart exits 2 having written nothing), so they are
         * written after the run; a new run writes them first */
        time_t start = time(NULL);
        double c0 = out_clock(1), w0 = out_clock(0);
        struct stat st;
        int existed = stat(dir, &st) == 0;
        /* a refused restart is told before anything is made */
        if (restart && run_restart_check(d, dir, stderr)) {
            free(d);
            return RUN_BADDECK;
        }
        /* a folder that cannot be used is the user's to fix, as a bad
         * deck is: exit 2, nothing written (a folder made here for
         * nothing removed again) */
        if (out_mkdir(dir)) {
            fprintf(stderr, "recip: cannot use the output folder %s: %s\n", dir,
                    out_error_for(dir));
            free(d);
            return RUN_BADDECK;
        }
        if (!restart && write_echo(d, dir, deckpath, 0, start)) {
            fprintf(stderr, "recip: cannot write deck.echo and run.info into %s: %s\n",
                    dir, out_error());
            if (!existed) {
                char path[4200];
                snprintf(path, sizeof path, "%s/deck.echo", dir);
                remove(path);
                rmdir(dir);
            }
            free(d);
            return RUN_BADDECK;
        }
        rc = run_scene(d, dir, quiet, restart);
        if (restart && rc != RUN_BADDECK && write_echo(d, dir, deckpath, 1, start)) {
            fprintf(stderr, "recip: cannot write deck.echo and run.info into %s: %s\n",
                    dir, out_error());
            if (!rc) rc = RUN_NUMFAIL;
        }
        if (!(restart && rc == RUN_BADDECK) &&
            out_runtime(dir, out_clock(1) - c0, out_clock(0) - w0, rc)) {
            fprintf(stderr, "recip: cannot write run.info into %s: %s\n", dir, out_error());
            if (!rc) rc = RUN_NUMFAIL;
        }
    }
    free(d);
    return rc;
}
