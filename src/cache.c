/* cache.c -- the folder of the caches kept between runs (see cache.h). */
#include "cache.h"

#include "mem.h"
#include "out.h"

#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#define CACHE_DEFAULT_CAP (4.0 * 1073741824.0)
#define CACHE_MAXOWN 16          /* entries one run makes, at most kept track of */
#define CACHE_TMP_AGE 3600       /* a temporary file this old has lost its writer */

/* The entries this run made (cache_run_end removes them if it fails). */
static char cache_own[CACHE_MAXOWN][4200];
static int cache_nown = 0;

const char *cache_dir(void)
{
    static char dir[4200];
    static int made = -1;            /* the default folder: -1 not tried yet */
    const char *d = getenv("RECIP_GCACHE"), *x = getenv("XDG_CACHE_HOME"),
               *h = getenv("HOME");
    if (d && *d) return strcmp(d, "off") ? d : NULL;
    if (x && *x == '/') snprintf(dir, sizeof dir, "%s/recip", x);
    else if (h && *h) snprintf(dir, sizeof dir, "%s/.cache/recip", h);
    else return NULL;
    /* a home that cannot hold it (read-only, a batch account's): no cache,
     * silently; a RECIP_GCACHE that cannot be written is warned of */
    if (made < 0) made = out_mkdir(dir) == 0;
    return made ? dir : NULL;
}

double cache_cap(void)
{
    static int warned = 0;
    const char *e = getenv("RECIP_GCACHE_MAX");
    double v;
    if (!e || !*e) return CACHE_DEFAULT_CAP;
    if (mem_parse_size(e, &v)) return v;
    if (!warned)
        fprintf(stderr, "recip: warning: RECIP_GCACHE_MAX='%s' ignored: expected a size in "
                "bytes, with K, M, G or T for powers of 1024 (4G, 500M), or 0 for no cap; "
                "the cap is 4G\n", e);
    warned = 1;
    return CACHE_DEFAULT_CAP;
}

/* KIND-KEY.bin: KIND letters or digits, KEY 16 hex digits. */
static int cache_is_entry(const char *s)
{
    size_t i = 0, k, len = strlen(s);
    while (isalnum((unsigned char)s[i])) i++;
    if (i == 0 || s[i] != '-' || len != i + 1 + 16 + 4 || strcmp(s + len - 4, ".bin")) return 0;
    for (k = i + 1; k < i + 17; k++)
        if (!isxdigit((unsigned char)s[k])) return 0;
    return 1;
}

/* .KIND-KEY.bin.PID.tmp: an entry being written (out.h). */
static int cache_is_temporary(const char *s)
{
    char name[64];
    const char *p;
    size_t len = strlen(s);
    if (s[0] != '.' || len < 6 || strcmp(s + len - 4, ".tmp")) return 0;
    if (!(p = strstr(s, ".bin.")) || (size_t)(p - s) + 4 >= sizeof name) return 0;
    memcpy(name, s + 1, (size_t)(p - s) + 3);
    name[(size_t)(p - s) + 3] = '\0';
    return cache_is_entry(name);
}

void cache_used(const char *path)
{
    utimensat(AT_FDCWD, path, NULL, 0);    /* now; not ours to touch: stays */
}

/* An entry of the folder. */
typedef struct {
    char name[64];
    double size;
    struct timespec used;
} cache_entry;

/* The entries of dir, malloc'd, their number in *n (and the folder's
 * temporary files older than CACHE_TMP_AGE removed on the way when tidy);
 * NULL with *n 0 when there are none or the folder cannot be read (errno
 * then set, ENOENT for no folder). */
static cache_entry *cache_scan(const char *dir, int tidy, int *n)
{
    DIR *dp = opendir(dir);
    struct dirent *e;
    cache_entry *v = NULL, *nv;
    int cap = 0;
    char path[4300];
    time_t now = time(NULL);
    *n = 0;
    if (!dp) return NULL;
    errno = 0;
    while ((e = readdir(dp))) {
        struct stat st;
        int entry = cache_is_entry(e->d_name);
        if (!entry && !(tidy && cache_is_temporary(e->d_name))) continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        if (stat(path, &st) || !S_ISREG(st.st_mode)) continue;
        if (!entry) {
            if (now - st.st_mtime > CACHE_TMP_AGE) unlink(path);
            continue;
        }
        if (*n == cap) {
            cap = cap ? 2 * cap : 32;
            if (!(nv = realloc(v, (size_t)cap * sizeof *v))) break;
            v = nv;
        }
        snprintf(v[*n].name, sizeof v[*n].name, "%s", e->d_name);
        v[*n].size = (double)st.st_size;
        v[*n].used = st.st_mtim;
        (*n)++;
    }
    closedir(dp);
    return v;
}

/* Least recently used first, the name breaking ties. */
static int cache_older(const void *pa, const void *pb)
{
    const cache_entry *a = pa, *b = pb;
    if (a->used.tv_sec != b->used.tv_sec) return a->used.tv_sec < b->used.tv_sec ? -1 : 1;
    if (a->used.tv_nsec != b->used.tv_nsec) return a->used.tv_nsec < b->used.tv_nsec ? -1 : 1;
    return strcmp(a->name, b->name);
}

/* The folder under its cap: the least recently used entries removed
 * until the total fits, the entry named keep last of all. */
static void cache_trim(const char *dir, const char *keep)
{
    double cap = cache_cap(), total = 0;
    char path[4300];
    int n, i, pass;
    cache_entry *v;
    if (cap <= 0 || !(v = cache_scan(dir, 1, &n))) return;
    for (i = 0; i < n; i++) total += v[i].size;
    qsort(v, (size_t)n, sizeof *v, cache_older);
    /* pass 0 the others, pass 1 keep itself (larger than the cap alone) */
    for (pass = 0; pass < 2 && total > cap; pass++)
        for (i = 0; i < n && total > cap; i++) {
            int is_keep = !strcmp(v[i].name, keep);
            if (is_keep != (pass == 1) || v[i].size < 0) continue;
            snprintf(path, sizeof path, "%s/%s", dir, v[i].name);
            if (!unlink(path) || errno == ENOENT) total -= v[i].size;
            v[i].size = -1;
        }
    free(v);
}

void cache_stored(const char *path, int fresh)
{
    const char *dir = cache_dir(), *name = strrchr(path, '/');
    if (fresh && cache_nown < CACHE_MAXOWN)
        snprintf(cache_own[cache_nown++], sizeof cache_own[0], "%s", path);
    if (dir) cache_trim(dir, name ? name + 1 : path);
}

void cache_run_begin(void)
{
    cache_nown = 0;
}

void cache_run_end(int failed)
{
    int k;
    for (k = 0; failed && k < cache_nown; k++) unlink(cache_own[k]);
    cache_nown = 0;
}

/* "3.7 MiB" */
static void cache_size(double b, char *buf, size_t n)
{
    static const char *const unit[] = { "B", "KiB", "MiB", "GiB", "TiB" };
    int u = 0;
    while (b >= 1024 && u < 4) {
        b /= 1024;
        u++;
    }
    snprintf(buf, n, u ? "%.1f %s" : "%.0f %s", b, unit[u]);
}

/* The folder and its cap, one line on out; the folder, NULL when off. */
static const char *cache_head(FILE *out)
{
    const char *dir = cache_dir(), *e = getenv("RECIP_GCACHE"), *m = getenv("RECIP_GCACHE_MAX");
    const char *x = getenv("XDG_CACHE_HOME"), *from = "$HOME/.cache/recip";
    char cap[32];
    if (!dir) {
        fprintf(out, "recip: no cache (%s)\n", e && *e ? "RECIP_GCACHE=off" :
                "no $XDG_CACHE_HOME/recip or $HOME/.cache/recip could be made; RECIP_GCACHE "
                "names another folder");
        return NULL;
    }
    if (e && *e) from = "RECIP_GCACHE";
    else if (x && *x == '/') from = "$XDG_CACHE_HOME/recip";
    if (cache_cap() > 0) cache_size(cache_cap(), cap, sizeof cap);
    else snprintf(cap, sizeof cap, "none");
    fprintf(out, "recip: cache %s (%s), cap %s (%s)\n", dir, from, cap,
            m && *m ? "RECIP_GCACHE_MAX" : "the default; RECIP_GCACHE_MAX sets it");
    return dir;
}

int cache_list(FILE *out)
{
    const char *dir = cache_head(out);
    double total = 0;
    char sz[32], when[32];
    int n, i;
    cache_entry *v;
    if (!dir) return 0;
    v = cache_scan(dir, 0, &n);
    if (!v && errno && errno != ENOENT) {
        fprintf(out, "recip: cannot read the cache %s: %s\n", dir, strerror(errno));
        return -1;
    }
    if (n > 0) {
        qsort(v, (size_t)n, sizeof *v, cache_older);
        fprintf(out, "%10s  %-19s  %s\n", "size", "last used (UTC)", "entry");
    }
    for (i = 0; i < n; i++) {
        struct tm tm;
        time_t t = v[i].used.tv_sec;
        cache_size(v[i].size, sz, sizeof sz);
        if (!gmtime_r(&t, &tm) || !strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S", &tm))
            strcpy(when, "?");
        fprintf(out, "%10s  %-19s  %s\n", sz, when, v[i].name);
        total += v[i].size;
    }
    cache_size(total, sz, sizeof sz);
    fprintf(out, "recip: %d entr%s, %s\n", n, n == 1 ? "y" : "ies", sz);
    free(v);
    return 0;
}

int cache_clear(FILE *out)
{
    const char *dir = cache_head(out);
    double total = 0;
    char sz[32], path[4300];
    int n, i, gone = 0, rc = 0;
    cache_entry *v;
    if (!dir) return 0;
    v = cache_scan(dir, 1, &n);
    for (i = 0; i < n; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, v[i].name);
        if (!unlink(path) || errno == ENOENT) {
            total += v[i].size;
            gone++;
        } else {
            fprintf(out, "recip: cannot remove %s: %s\n", path, strerror(errno));
            rc = -1;
        }
    }
    cache_size(total, sz, sizeof sz);
    fprintf(out, "recip: removed %d entr%s, %s\n", gone, gone == 1 ? "y" : "ies", sz);
    free(v);
    return rc;
}
