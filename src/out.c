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

int out_mkdir(const char *dir)
{
    char buf[4096];
    size_t k, n = strlen(dir);
    if (n == 0 || n >= sizeof buf) return -1;
    memcpy(buf, dir, n + 1);
    for (k = 1; k <= n; k++) {
        if (buf[k] != '/' && buf[k] != '\0') continue;
        buf[k] = '\0';
        if (mkdir(buf, 0777) && errno != EEXIST) return -1;
        buf[k] = k < n ? '/' : '\0';
    }
    return 0;
}

int out_open(out_t *o, const char *dir, const char *name)
{
    int a = snprintf(o->dst, sizeof o->dst, "%s/%s", dir, name);
    int b = snprintf(o->tmp, sizeof o->tmp, "%s/.%s.%ld.tmp", dir, name,
                     (long)getpid());
    o->f = NULL;
    if (a < 0 || b < 0 || (size_t)a >= sizeof o->dst || (size_t)b >= sizeof o->tmp)
        return -1;
    o->f = fopen(o->tmp, "w");
    return o->f ? 0 : -1;
}

int out_close(out_t *o)
{
    int bad;
    if (!o->f) return -1;
    bad = ferror(o->f) != 0;
    bad |= fclose(o->f) != 0;
    o->f = NULL;
    if (bad || rename(o->tmp, o->dst)) {
        remove(o->tmp);
        return -1;
    }
    return 0;
}

void out_abort(out_t *o)
{
    if (o->f) fclose(o->f);
    o->f = NULL;
    remove(o->tmp);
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

int out_runinfo(const char *dir, const char *deck, int restart, time_t start)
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
    if (snprintf(path, sizeof path, "%s/run.info", dir) >= (int)sizeof path) return -1;
    if (!(old = fopen(path, "r"))) return -1;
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
