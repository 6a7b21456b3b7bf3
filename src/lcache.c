/* lcache.c -- the loaded start of a sliding run, kept between runs (see
 * lcache.h). */
#include "lcache.h"

#include "cache.h"
#include "hash.h"
#include "out.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* A file: the magic, the key, ns, the counters, the solution (uy, g, p,
 * c, delta, fn, iters), the length of the solver's state and its bytes,
 * then the FNV-1a hash of all that: a file that is not whole is not
 * read. */
static const char lcache_magic[8] = { 'R', 'E', 'C', 'I', 'P', 'L', 'C', '1' };

unsigned long long lcache_key(const deck_t *d, unsigned long long gkey, double c,
                              int force_ctl, double target)
{
    deck_t e = *d;
    char blas[512];
    unsigned long long h = HASH_FNV0;
    /* what the load does not read: the sliding after it, its checks, the
     * output, the sweep (a task's deck has its values in place) */
    e.path[0] = e.title[0] = '\0';
    e.v_hat = 1;
    e.si_v = 0;                    /* MOTION V: the speed in m/s */
    e.si_has_v = 0;
    e.ncycles = 0;
    e.wtol = 0;
    e.velprof = 0;
    e.adapt = e.adapt_refine = e.adapt_coarsen = 0;
    e.adapt_tol = 0;
    e.cyc_accel = e.cyc_depth = e.cyc_check = 0;
    e.cyc_tol = e.cyc_beta = e.cyc_wfloor = 0;
    e.nsnap = e.nsnapx = e.nvtk = 0;
    e.every = 1;
    e.nsweep = 0;
    e.swept_blank = 0;
    if (!(h = deck_hash(&e, h))) return 0;
    out_blas(blas, sizeof blas);
    h = hash_fnv(h, blas, strlen(blas));
    h = hash_fnv(h, RECIP_VERSION, strlen(RECIP_VERSION));
    h = hash_fnv(h, &gkey, sizeof gkey);
    h = hash_fnv(h, &c, sizeof c);
    h = hash_fnv(h, &force_ctl, sizeof force_ctl);
    h = hash_fnv(h, &target, sizeof target);
    return h;
}

/* DIR/L-<key>.bin into path (n chars); 0, or -1 with the cache off. */
static int lcache_path(unsigned long long key, char *path, size_t n)
{
    const char *dir = cache_dir();
    if (!dir) return -1;
    snprintf(path, n, "%s/L-%016llx.bin", dir, key);
    return 0;
}

/* The whole file at path, malloc'd, its length in *n; NULL if unreadable. */
static unsigned char *lcache_slurp(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    unsigned char *b = NULL;
    long len;
    if (!f) return NULL;
    if (!fseek(f, 0, SEEK_END) && (len = ftell(f)) > 0 && !fseek(f, 0, SEEK_SET) &&
        (b = malloc((size_t)len)) && fread(b, 1, (size_t)len, f) != (size_t)len) {
        free(b);
        b = NULL;
    }
    if (b) *n = (size_t)len;
    fclose(f);
    return b;
}

/* w's steering state into a malloc'd copy *p of *n bytes (*p may be set
 * on failure too: the caller frees it).  0 or 1. */
static int lcache_state_save(newton_work *w, unsigned char **p, size_t *n)
{
    char *buf = NULL;
    FILE *f;
    int bad;
    if (!(f = open_memstream(&buf, n))) return 1;
    bad = newton_state_save(w, f);
    bad |= fclose(f) != 0;
    *p = (unsigned char *)buf;
    return bad;
}

/* w's steering state back from the n bytes at p, which it fills exactly.
 * 0 or 1. */
static int lcache_state_restore(newton_work *w, unsigned char *p, size_t n)
{
    FILE *f;
    int bad;
    if (!(f = fmemopen(p, n, "rb"))) return 1;
    bad = newton_state_restore(w, f);
    bad |= fgetc(f) != EOF;            /* the state fills the bytes exactly */
    fclose(f);
    return bad;
}

int lcache_load(unsigned long long key, sol_t *s, newton_work *w)
{
    char path[4200];
    unsigned char *b, *q, *st, *keep = NULL;
    size_t n = 0, ns = (size_t)s->ns, nst, nkeep = 0, head;
    unsigned long long k, sum;
    long cnt[3];
    int nsf, ok = 0;
    if (lcache_path(key, path, sizeof path) || !(b = lcache_slurp(path, &n))) return 0;
    head = sizeof lcache_magic + sizeof k + sizeof nsf + sizeof cnt;
    q = b + head;
    if (n < head + 3 * ns * sizeof(double) + 3 * sizeof(double) + sizeof(int) + sizeof nst +
                sizeof sum)
        goto done;
    memcpy(&k, b + sizeof lcache_magic, sizeof k);
    memcpy(&nsf, b + sizeof lcache_magic + sizeof k, sizeof nsf);
    memcpy(cnt, b + sizeof lcache_magic + sizeof k + sizeof nsf, sizeof cnt);
    memcpy(&sum, b + n - sizeof sum, sizeof sum);
    if (memcmp(b, lcache_magic, sizeof lcache_magic) || k != key || nsf != s->ns ||
        sum != hash_fnv(HASH_FNV0, b, n - sizeof sum))
        goto done;
    st = q + 3 * ns * sizeof(double) + 3 * sizeof(double) + sizeof(int);
    memcpy(&nst, st, sizeof nst);
    st += sizeof nst;
    if ((size_t)(st - b) + nst + sizeof sum != n) goto done;
    /* the solver's state as it is, to go back to if this one does not fit */
    if (lcache_state_save(w, &keep, &nkeep)) goto done;
    if (lcache_state_restore(w, st, nst)) {
        lcache_state_restore(w, keep, nkeep);
        goto done;
    }
    memcpy(s->uy, q, ns * sizeof(double)); q += ns * sizeof(double);
    memcpy(s->g, q, ns * sizeof(double)); q += ns * sizeof(double);
    memcpy(s->p, q, ns * sizeof(double)); q += ns * sizeof(double);
    memcpy(&s->c, q, sizeof(double)); q += sizeof(double);
    memcpy(&s->delta, q, sizeof(double)); q += sizeof(double);
    memcpy(&s->fn, q, sizeof(double)); q += sizeof(double);
    memcpy(&s->iters, q, sizeof(int));
    newton_stats_add(w, cnt[0], cnt[1], cnt[2]);
    cache_used(path);
    ok = 1;
done:
    free(keep);
    free(b);
    return ok;
}

int lcache_save(unsigned long long key, const sol_t *s, newton_work *w, const long cnt[3],
                char *msg)
{
    const char *dir = cache_dir();
    char name[64];
    unsigned char *st = NULL;
    size_t nst = 0, ns = (size_t)s->ns;
    unsigned long long h = HASH_FNV0;
    int bad = 0, fresh;
    out_t o;
    if (!dir) return 0;
    if (lcache_state_save(w, &st, &nst)) {
        free(st);
        snprintf(msg, MODEL_MSG, "cannot keep the loaded start (RECIP_GCACHE): out of memory");
        return -1;
    }
    snprintf(name, sizeof name, "L-%016llx.bin", key);
    if (out_mkdir(dir) || out_open(&o, dir, name)) {
        free(st);
        snprintf(msg, MODEL_MSG, "cannot keep the loaded start (RECIP_GCACHE): %s", out_error());
        return -1;
    }
#define LC_W(p, sz) do { size_t n_ = (size_t)(sz); h = hash_fnv(h, (p), n_); \
        bad |= fwrite((p), 1, n_, o.f) != n_; } while (0)
    LC_W(lcache_magic, sizeof lcache_magic);
    LC_W(&key, sizeof key);
    LC_W(&s->ns, sizeof s->ns);
    LC_W(cnt, 3 * sizeof cnt[0]);
    LC_W(s->uy, ns * sizeof(double));
    LC_W(s->g, ns * sizeof(double));
    LC_W(s->p, ns * sizeof(double));
    LC_W(&s->c, sizeof s->c);
    LC_W(&s->delta, sizeof s->delta);
    LC_W(&s->fn, sizeof s->fn);
    LC_W(&s->iters, sizeof s->iters);
    LC_W(&nst, sizeof nst);
    LC_W(st, nst);
#undef LC_W
    bad |= fwrite(&h, sizeof h, 1, o.f) != 1;
    free(st);
    if (bad) {
        snprintf(msg, MODEL_MSG, "cannot keep the loaded start (RECIP_GCACHE): %.300s: %s",
                 o.dst, strerror(errno ? errno : EIO));
        out_abort(&o);
        return -1;
    }
    fresh = access(o.dst, F_OK) != 0;
    if (!out_close(&o)) {
        cache_stored(o.dst, fresh);
        return 0;
    }
    snprintf(msg, MODEL_MSG, "cannot keep the loaded start (RECIP_GCACHE): %s", out_error());
    return -1;
}
