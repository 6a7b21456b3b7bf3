/* out.c -- atomic output files (see out.h). */
#include "out.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <time.h>
#include <unistd.h>

/* OpenBLAS's build and thread queries, when the BLAS in use is OpenBLAS
 * (weak: NULL with another BLAS). */
char *openblas_get_config(void) __attribute__((weak));
int openblas_get_num_threads(void) __attribute__((weak));

/* The last failure, "PATH: reason" (out_error), and where the reason
 * starts. */
static char out_why[4400] = "no error";
static size_t out_at = 0;

/* Record that path failed with errno e (0: what); errno is left e.  -1. */
static int out_fail(const char *path, int e, const char *what)
{
    int n = snprintf(out_why, sizeof out_why, "%s: ", path);
    out_at = n > 0 && (size_t)n < sizeof out_why ? (size_t)n : 0;
    snprintf(out_why + out_at, sizeof out_why - out_at, "%s", e ? strerror(e) : what);
    errno = e;
    return -1;
}

int out_failed(const char *path, int e)
{
    return out_fail(path, e, NULL);
}

const char *out_error(void)
{
    return out_why;
}

const char *out_error_for(const char *path)
{
    size_t n = strlen(path);
    if (out_at == n + 2 && !strncmp(out_why, path, n)) return out_why + out_at;
    return out_why;
}

int out_mkdir(const char *dir)
{
    char buf[4096];
    struct stat st;
    size_t k, n = strlen(dir);
    if (n == 0) return out_fail("''", ENOENT, NULL);
    if (n >= sizeof buf) return out_fail(dir, ENAMETOOLONG, NULL);
    memcpy(buf, dir, n + 1);
    for (k = 1; k <= n; k++) {
        if (buf[k] != '/' && buf[k] != '\0') continue;
        buf[k] = '\0';
        /* the component that cannot be made is the one named */
        if (mkdir(buf, 0777) && errno != EEXIST) return out_fail(buf, errno, NULL);
        buf[k] = k < n ? '/' : '\0';
    }
    /* EEXIST also for a file in the way, and a folder must take files */
    if (stat(dir, &st)) return out_fail(dir, errno, NULL);
    if (!S_ISDIR(st.st_mode)) return out_fail(dir, ENOTDIR, NULL);
    if (access(dir, W_OK | X_OK)) return out_fail(dir, errno, NULL);
    return 0;
}

int out_open(out_t *o, const char *dir, const char *name)
{
    int a = snprintf(o->dst, sizeof o->dst, "%s/%s", dir, name);
    int b = snprintf(o->tmp, sizeof o->tmp, "%s/.%s.%ld.tmp", dir, name,
                     (long)getpid());
    o->f = NULL;
    if (a < 0 || b < 0 || (size_t)a >= sizeof o->dst || (size_t)b >= sizeof o->tmp) {
        o->tmp[0] = '\0';          /* nothing for out_abort to remove */
        return out_fail(a < 0 || (size_t)a >= sizeof o->dst ? dir : o->dst,
                        ENAMETOOLONG, NULL);
    }
    o->f = fopen(o->tmp, "w");
    return o->f ? 0 : out_fail(o->dst, errno, NULL);   /* the name users know */
}

int out_close(out_t *o)
{
    int e = 0;
    if (!o->f) return out_fail(o->dst, EBADF, NULL);
    /* a write that failed earlier fails again on the flush, with errno */
    if (fflush(o->f)) e = errno ? errno : EIO;
    else if (ferror(o->f)) e = EIO;
    if (fclose(o->f) && !e) e = errno ? errno : EIO;
    o->f = NULL;
    if (e) {
        remove(o->tmp);
        return out_fail(o->dst, e, NULL);
    }
    if (rename(o->tmp, o->dst)) {
        e = errno;
        remove(o->tmp);
        return out_fail(o->dst, e, NULL);
    }
    return 0;
}

void out_abort(out_t *o)
{
    int e = errno;
    if (o->f) fclose(o->f);
    o->f = NULL;
    if (o->tmp[0]) remove(o->tmp);
    errno = e;
}

void out_header(out_t *o, const char *what, int ncol, const char *const *labels)
{
    const char *name = strrchr(o->dst, '/');
    int k;
    fprintf(o->f, "# recip %s %s: %s\n", RECIP_VERSION, name ? name + 1 : o->dst, what);
    for (k = 0; k < ncol; k++) fprintf(o->f, "# col %d: %s\n", k + 1, labels[k]);
    fprintf(o->f, "#");
    for (k = 0; k < ncol; k++) fprintf(o->f, " %.*s", (int)strcspn(labels[k], " "), labels[k]);
    fprintf(o->f, "\n");
}

void out_blas(char *buf, size_t n)
{
    const char *cfg = openblas_get_config ? openblas_get_config() : NULL;
    snprintf(buf, n, "%s, %d threads", cfg && *cfg ? cfg : "unknown",
             openblas_get_num_threads ? openblas_get_num_threads() : -1);
}

int out_runinfo(const char *dir, const char *deck, int restart, time_t start,
                const char *outputs)
{
    char host[256], date[64], line[1024];
    struct tm tm;
    const char *cfg = openblas_get_config ? openblas_get_config() : NULL;
    FILE *old = NULL;
    out_t o;
    if (gethostname(host, sizeof host)) strcpy(host, "unknown");
    host[sizeof host - 1] = '\0';
    if (!gmtime_r(&start, &tm) || !strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &tm))
        strcpy(date, "unknown");
    if (out_open(&o, dir, "run.info")) return -1;
    fprintf(o.f, "# recip %s run.info: how this run was made (key value)\n", RECIP_VERSION);
    fprintf(o.f, "version       %s\n", RECIP_VERSION);
    fprintf(o.f, "blas          %s\n", cfg && *cfg ? cfg : "unknown");
    if (openblas_get_num_threads)
        fprintf(o.f, "blas_threads  %d\n", openblas_get_num_threads());
    else
        fprintf(o.f, "blas_threads  unknown\n");
    fprintf(o.f, "host          %s\n", host);
    fprintf(o.f, "date          %s\n", date);
    fprintf(o.f, "deck          %s\n", deck);
    fprintf(o.f, "restart       %d\n", restart != 0);
    while (outputs && *outputs) {
        size_t k = strcspn(outputs, " ");
        if (k) fprintf(o.f, "output        %.*s\n", (int)k, outputs);
        outputs += k + (outputs[k] == ' ');
    }
    /* a restart keeps what the run it resumes (and its restarts) recorded */
    if (restart && snprintf(line, sizeof line, "%s/run.info", dir) < (int)sizeof line)
        old = fopen(line, "r");
    if (old) {
        while (fgets(line, sizeof line, old))
            if (!strncmp(line, "# earlier: ", 11)) fputs(line, o.f);
            else if (line[0] != '#') fprintf(o.f, "# earlier: %s", line);
        fclose(old);
    }
    return out_close(&o);
}

int out_runtime(const char *dir, double cpu_s, double wall_s, int rc)
{
    char path[4200], line[1024];
    int put = 0;
    FILE *old;
    out_t o;
    if (snprintf(path, sizeof path, "%s/run.info", dir) >= (int)sizeof path)
        return out_fail(dir, ENAMETOOLONG, NULL);
    if (!(old = fopen(path, "r"))) return out_fail(path, errno, NULL);
    if (out_open(&o, dir, "run.info")) { fclose(old); return -1; }
    while (fgets(line, sizeof line, old)) {
        /* this run's keys go above those of the runs it resumed */
        if (!put && !strncmp(line, "# earlier: ", 11)) {
            fprintf(o.f, "cpu_s         %.3f\nwall_s        %.3f\nexit          %d\n",
                    cpu_s, wall_s, rc);
            put = 1;
        }
        fputs(line, o.f);
    }
    if (!put)
        fprintf(o.f, "cpu_s         %.3f\nwall_s        %.3f\nexit          %d\n",
                cpu_s, wall_s, rc);
    fclose(old);
    return out_close(&o);
}

double out_clock(int cpu)
{
    struct timespec ts;
    if (clock_gettime(cpu ? CLOCK_PROCESS_CPUTIME_ID : CLOCK_MONOTONIC, &ts)) return 0.0;
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
