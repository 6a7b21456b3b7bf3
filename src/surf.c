/* surf.c -- surface compliance cache (see surf.h): G dense (block
 * propagation, banded solves) or compressed (gtoe_build over banded
 * solves), kept on disk per mesh. */
#include "surf.h"
#include "big.h"

#include "cache.h"
#include "elem.h"
#include "gtoe.h"
#include "hash.h"
#include "lapack.h"
#include "out.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* The cache file of this mesh: the columns depend on the node coordinates,
 * nu, the element and the code, nothing else. */
static unsigned long long surf_key(const model_t *m)
{
    const mesh_t *me = m->mesh;
    unsigned long long h = HASH_FNV0;
    const char *v = RECIP_VERSION;
#define HASH_IN(p, n) (h = hash_fnv(h, (p), (size_t)(n)))
    HASH_IN(&me->nnx, sizeof me->nnx);
    HASH_IN(&me->nny, sizeof me->nny);
    HASH_IN(me->x, (size_t)me->nnx * sizeof(double));
    HASH_IN(me->y, (size_t)me->nny * sizeof(double));
    HASH_IN(&m->nu, sizeof m->nu);
    HASH_IN(&m->bbar, sizeof m->bbar);
    HASH_IN(&me->fine_first, sizeof me->fine_first);
    HASH_IN(&me->fine_last, sizeof me->fine_last);
    HASH_IN(v, strlen(v));
#undef HASH_IN
    return h;
}

/* The compressed form's key: the mesh's and the truncation (a form of
 * another tol, or dense columns, is another file; and the loaded start
 * kept beside G, keyed by it, differs too). */
static unsigned long long surf_key_compressed(unsigned long long key, double tol)
{
    const char tag[] = "compressed";
    key = hash_fnv(key, tag, sizeof tag);
    return hash_fnv(key, &tol, sizeof tol);
}

/* g_single's column j from g's, once g_single is made (surf_need_single). */
static void surf_single_column(surf_t *s, int j)
{
    const double *c = s->col[j];
    float *fc;
    int i;
    if (!s->g_single) return;
    fc = s->g_single + (size_t)j * (size_t)s->ns;
    for (i = 0; i < s->ns; i++) fc[i] = (float)c[i];
}

int surf_need_single(surf_t *s)
{
    int j;
    if (s->g_single) return 0;
    if (!s->g) return -1;           /* compressed: no dense G to copy */
    if (!(s->g_single = big_calloc((size_t)s->ns * (size_t)s->ns, sizeof(float)))) return -1;
    for (j = 0; j < s->ns; j++)
        if (s->done[j]) surf_single_column(s, j);
    return 0;
}

const char *surf_dir(void)
{
    return cache_dir();
}

/* The cache file's name: G-KEY.bin (columns) or Gc-KEY.bin (the
 * compressed form). */
static void surf_cache_name(const surf_t *s, char *name, size_t n)
{
    snprintf(name, n, "%s-%016llx.bin", s->compressed ? "Gc" : "G", s->key);
}

/* The cache file of s: its folder (NULL: no cache) and path. */
static const char *surf_cache_path(const surf_t *s, char *path, size_t n)
{
    const char *dir = surf_dir();
    char name[64];
    surf_cache_name(s, name, sizeof name);
    if (dir) snprintf(path, n, "%s/%s", dir, name);
    return dir;
}

/* The columns a dense cache file holds after its key and ns (a damaged
 * file leaves none).  1 if it was whole, else 0. */
static int surf_read_dense(surf_t *s, FILE *f)
{
    const int ns = s->ns;
    char *done = calloc((size_t)ns, 1);
    int j, ok = done && fread(done, 1, (size_t)ns, f) == (size_t)ns;
    for (j = 0; ok && j < ns; j++)
        if (done[j]) {
            if (fread(s->col[j], sizeof(double), (size_t)ns, f) != (size_t)ns) ok = 0;
            else { s->done[j] = 1; s->nload++; surf_single_column(s, j); }
        }
    if (!ok) {                       /* damaged: forget what was read */
        memset(s->done, 0, (size_t)s->ns);
        s->nload = 0;
    }
    free(done);
    return ok;
}

/* The compressed form a cache file holds after its key and ns: the
 * banded solves its build took, then gtoe_write's layout.  1 if it was
 * whole, else 0. */
static int surf_read_compressed(surf_t *s, FILE *f)
{
    long ncol = 0;
    if (fread(&ncol, sizeof ncol, 1, f) != 1 || ncol < 0) return 0;
    if ((s->cg = gtoe_read(s->ns, s->tol, f))) s->nload = ncol;
    return s->cg != NULL;
}

/* Load what a cache file holds for this mesh (a missing or foreign file
 * is no error: G is computed). */
static void surf_load(surf_t *s)
{
    char path[4200];
    FILE *f;
    unsigned long long key = 0;
    int ns = 0;
    if (!surf_cache_path(s, path, sizeof path) || !(f = fopen(path, "rb"))) return;
    if (fread(&key, sizeof key, 1, f) == 1 && fread(&ns, sizeof ns, 1, f) == 1 &&
        key == s->key && ns == s->ns &&
        (s->compressed ? surf_read_compressed(s, f) : surf_read_dense(s, f)))
        cache_used(path);
    fclose(f);
}

/* The dense columns held, or the compressed form, after the key and ns.
 * 0, or nonzero on a write error. */
static int surf_write_body(const surf_t *s, FILE *f)
{
    int j, bad = 0;
    if (s->compressed) {
        const long ncol = s->ncol + s->nload;
        return fwrite(&ncol, sizeof ncol, 1, f) != 1 || gtoe_write(s->cg, f);
    }
    bad |= fwrite(s->done, 1, (size_t)s->ns, f) != (size_t)s->ns;
    for (j = 0; j < s->ns && !bad; j++)
        if (s->done[j]) bad |= fwrite(s->col[j], sizeof(double), (size_t)s->ns, f) != (size_t)s->ns;
    return bad;
}

/* Every column held (loaded ones included) into the cache, through a
 * temporary file and a rename: readers see an old file or a whole new one,
 * and concurrent writers of one mesh each leave a valid file. */
int surf_save(surf_t *s, char *msg)
{
    const char *dir = surf_dir();
    out_t o;
    char name[64];
    int bad = 0, fresh;
    if (!dir || s->ncol == 0 || s->ncol == s->nsaved || (s->compressed && !s->cg)) return 0;
    surf_cache_name(s, name, sizeof name);
    if (out_mkdir(dir) || out_open(&o, dir, name)) {
        snprintf(msg, MODEL_MSG, "cannot write the cache of G (RECIP_GCACHE): %s", out_error());
        return -1;
    }
    errno = 0;
    bad |= fwrite(&s->key, sizeof s->key, 1, o.f) != 1;
    bad |= fwrite(&s->ns, sizeof s->ns, 1, o.f) != 1;
    bad |= surf_write_body(s, o.f);
    if (bad) {
        snprintf(msg, MODEL_MSG, "cannot write the cache of G (RECIP_GCACHE): %.300s: %s",
                 o.dst, strerror(errno ? errno : EIO));
        out_abort(&o);              /* the partial file removed */
        return -1;
    }
    fresh = access(o.dst, F_OK) != 0;
    if (!out_close(&o)) {
        cache_stored(o.dst, fresh);
        s->nsaved = s->ncol;
        return 0;
    }
    snprintf(msg, MODEL_MSG, "cannot write the cache of G (RECIP_GCACHE): %s", out_error());
    return -1;
}

/* surf_propagate's work on blocks of m = 2 nny dofs (K1 block
 * tridiagonal in the x-columns of nodes). */
typedef struct {
    int m;             /* dofs a block */
    int ydof;          /* the surface y dof's place in a block */
    double *uii;       /* [m*m] U_II */
    double *t;         /* [2*m*m] T_I = -U_II^-1 U_I,I+1 (on the way up [T_b z_b]) */
    double *z, *zii;   /* [m*m] Z_I+1,I+1, and Z_II being made */
    double *tz;        /* [m*m] T_I Z_I+1,I+1 */
    double *zcol;      /* [ns*m] the z_j of the fine zone's blocks */
    double *v, *w;     /* [ns*(m+1)] V = rows e^T T_i..T_b-1 (ld ns), W = V [T_b z_b] */
} surf_prop_ws;

static void surf_prop_ws_free(surf_prop_ws *pw)
{
    free(pw->uii); free(pw->t); free(pw->z); free(pw->tz); free(pw->zii); big_free(pw->zcol);
    big_free(pw->v); big_free(pw->w);
}

/* pw for the mesh of s.  0, or -1 out of memory (msg). */
static int surf_prop_ws_alloc(surf_prop_ws *pw, const surf_t *s, char *msg)
{
    const mesh_t *me = s->m->mesh;
    const int m = 2 * me->nny, ns = s->ns, i0 = me->fine_first;
    const size_t mm = (size_t)m * (size_t)m;
    pw->m = m;
    pw->ydof = mesh_sdof(me, i0, 1) - i0 * m;
    pw->uii = malloc(mm * sizeof(double));
    pw->t = malloc(mm * 2 * sizeof(double));
    pw->z = malloc(mm * sizeof(double));
    pw->tz = malloc(mm * sizeof(double));
    pw->zii = malloc(mm * sizeof(double));
    pw->zcol = big_calloc((size_t)ns * (size_t)m, sizeof(double));
    pw->v = big_calloc((size_t)ns * (size_t)(m + 1), sizeof(double));
    pw->w = big_calloc((size_t)ns * (size_t)(m + 1), sizeof(double));
    if (pw->uii && pw->t && pw->z && pw->tz && pw->zii && pw->zcol && pw->v && pw->w) return 0;
    snprintf(msg, MODEL_MSG, "out of memory for the propagation of G (%d dofs a block)", m);
    return -1;
}

/* Down the mesh: Z_II from the last block to the fine zone's first, the
 * z_j of the fine zone's blocks kept in pw->zcol.  0, or dpotri's INFO
 * > 0 (msg). */
static int surf_prop_down(const surf_t *s, surf_prop_ws *pw, char *msg)
{
    const mesh_t *me = s->m->mesh;
    const band_t *u = s->m->k1f;
    const int m = pw->m, nb = me->nnx, ns = s->ns, i0 = me->fine_first;
    const double one = 1.0, zero = 0.0, mone = -1.0;
    const size_t mm = (size_t)m * (size_t)m, M = (size_t)m;
    int I, k, c, info = 0;
    for (I = nb - 1; I >= i0 && !info; I--) {
        band_ublock(u, I * m, m, I * m, m, pw->uii);
        memcpy(pw->zii, pw->uii, mm * sizeof(double));
        dpotri_("U", &m, pw->zii, &m, &info);
        for (c = 0; c < m; c++)
            for (k = c + 1; k < m; k++)
                pw->zii[(size_t)k + (size_t)c * M] = pw->zii[(size_t)c + (size_t)k * M];
        if (I < nb - 1) {
            double *sw;
            band_ublock(u, I * m, m, (I + 1) * m, m, pw->t);
            dtrsm_("L", "U", "N", "N", &m, &m, &mone, pw->uii, &m, pw->t, &m);
            dgemm_("N", "N", &m, &m, &m, &one, pw->t, &m, pw->z, &m, &zero, pw->tz, &m);
            dgemm_("N", "T", &m, &m, &m, &one, pw->tz, &m, pw->t, &m, &one, pw->zii, &m);
            sw = pw->z; pw->z = pw->zii; pw->zii = sw;
        } else {
            memcpy(pw->z, pw->zii, mm * sizeof(double));
        }
        if (I - i0 < ns)
            memcpy(pw->zcol + (size_t)(I - i0) * M, pw->z + (size_t)pw->ydof * M, M * sizeof(double));
    }
    if (info)
        snprintf(msg, MODEL_MSG, "dpotri: the diagonal block of K1's factor at node "
                 "column %d is singular (INFO = %d)", I + 1, info);
    return info;
}

/* Up the mesh: column b of G's upper triangle, G(0..b, b), from V = rows
 * e^T T_i..T_b-1 and W = V [T_b z_b], one dgemm a block. */
static void surf_prop_up(surf_t *s, surf_prop_ws *pw)
{
    const mesh_t *me = s->m->mesh;
    const band_t *u = s->m->k1f;
    const int m = pw->m, mp = m + 1, nb = me->nnx, ns = s->ns, i0 = me->fine_first;
    const double one = 1.0, zero = 0.0, mone = -1.0;
    const size_t mm = (size_t)m * (size_t)m, M = (size_t)m, NS = (size_t)ns;
    int b, c, one_i = 1;
    for (b = 0; b < ns; b++) {
        const int rows = b + 1, J = i0 + b;
        double *g = s->col[b], *sw;
        for (c = 0; c < m; c++) pw->v[(size_t)b + (size_t)c * NS] = c == pw->ydof ? 1.0 : 0.0;
        if (b < ns - 1 && J < nb - 1) {
            /* T_J again, as on the way down: m^3 flops, against ns m^2 a
             * block for the dgemm, rather than ns m^2 doubles to keep them */
            band_ublock(u, J * m, m, J * m, m, pw->uii);
            band_ublock(u, J * m, m, (J + 1) * m, m, pw->t);
            dtrsm_("L", "U", "N", "N", &m, &m, &mone, pw->uii, &m, pw->t, &m);
            memcpy(pw->t + mm, pw->zcol + (size_t)b * M, M * sizeof(double));
            dgemm_("N", "N", &rows, &mp, &m, &one, pw->v, &ns, pw->t, &m, &zero, pw->w, &ns);
            memcpy(g, pw->w + M * NS, (size_t)rows * sizeof(double));
            sw = pw->v; pw->v = pw->w; pw->w = sw;
        } else {
            dgemv_("N", &rows, &m, &one, pw->v, &ns, pw->zcol + (size_t)b * M, &one_i, &zero, g,
                   &one_i);
        }
    }
}

/* G's lower triangle from its upper one, by tiles (G is symmetric). */
static void surf_mirror(surf_t *s)
{
    const int ns = s->ns;
    int b, k;
    for (b = 0; b < ns; b += 64)
        for (k = b; k < ns; k += 64) {
            int jb, kb, je = b + 64 < ns ? b + 64 : ns, ke = k + 64 < ns ? k + 64 : ns;
            for (jb = b; jb < je; jb++)
                for (kb = k > jb + 1 ? k : jb + 1; kb < ke; kb++)
                    s->col[jb][kb] = s->col[kb][jb];
        }
}

/* The whole of G by block propagation, for meshes numbered column by
 * column (ycol): K1 is then block tridiagonal in the x-columns of nodes,
 * blocks of m = 2 nny dofs.  With K1 = U^T U and T_I = -U_II^-1 U_I,I+1,
 * Z = K1^-1 has
 *     Z_IJ = T_I T_I+1 ... T_J-1 Z_JJ                  (I < J)
 *     Z_II = (U_II^T U_II)^-1 + T_I Z_I+1,I+1 T_I^T     (Takahashi)
 * so G(i,j) = e^T T_i ... T_j-1 z_j, z_j = Z_jj e, e the surface y dof of a
 * block.  One sweep down the mesh gives the z_j; one up it carries the row
 * vectors e^T T_i ... T_b-1 of the fine-zone nodes i <= b, one dgemm
 * (b+1 x m by m x m+1) a block, its last column G(0..b, b).  About
 * ns^2 m^2 flops at dgemm rate, against 4 n kd per column for banded
 * solves.  0, -1 out of memory, > 0 dpotri's INFO (K1 not SPD), with msg. */
static int surf_propagate(surf_t *s, char *msg)
{
    surf_prop_ws pw;
    int b, info;
    memset(&pw, 0, sizeof pw);
    if (!(info = surf_prop_ws_alloc(&pw, s, msg)) && !(info = surf_prop_down(s, &pw, msg))) {
        surf_prop_up(s, &pw);
        surf_mirror(s);
        for (b = 0; b < s->ns; b++) {
            s->done[b] = 1;
            surf_single_column(s, b);
        }
        s->ncol = s->ns;
        s->nload = 0;
    }
    surf_prop_ws_free(&pw);
    return info;
}

/* Block propagation applies: columns of nodes numbered one after the
 * other, every block m = 2 nny dofs, the surface at one place in each. */
static int surf_can_propagate(const surf_t *s)
{
    const mesh_t *me = s->m->mesh;
    const int m = 2 * me->nny;
    int i;
    if (!me->ycol || me->ndof != m * me->nnx) return 0;
    for (i = me->fine_first; i <= me->fine_last; i++)
        if (mesh_sdof(me, i, 1) - i * m != mesh_sdof(me, me->fine_first, 1) - me->fine_first * m) return 0;
    return 1;
}

/* The dense G's arrays: g, col.  0 or -1. */
static int surf_dense_arrays(surf_t *s)
{
    int j;
    s->col = calloc((size_t)s->ns, sizeof *s->col);
    /* one ns-by-ns matrix: pages of columns never asked for stay untouched */
    s->g = big_calloc((size_t)s->ns * (size_t)s->ns, sizeof(double));
    if (!s->col || !s->g) return -1;
    for (j = 0; j < s->ns; j++) s->col[j] = s->g + (size_t)j * (size_t)s->ns;
    return 0;
}

/* A compressed build's solve width: w down to a multiple of 4, which the
 * BLAS kernels take at full speed and alike (33 wide cost 5% more a
 * column than 32, and widths not in fours gave the form other last bits
 * than widths in fours, which agree with each other). */
static int surf_fours(int w)
{
    return w >= 4 ? w / 4 * 4 : w;
}

surf_t *surf_alloc(model_t *m, const surf_opts *o)
{
    surf_t *s;
    s = calloc(1, sizeof *s);
    if (!s) return NULL;
    s->m = m;
    m->factor_in_place = 1;         /* the SURFACE path never applies K1 itself */
    s->ns = m->mesh->fine_last - m->mesh->fine_first + 1;
    s->compressed = o && o->compressed && o->tol > 0 && s->ns >= GTOE_BUILD_MIN;
    s->tol = s->compressed ? o->tol : 0;
    /* a compressed build's first batch solves wider (model_nrhs_batch), in
       a work made when it is needed (its form may come from the cache) */
    s->nrhs = s->compressed ? surf_fours(model_nrhs_batch(s->ns, m->mesh->ndof))
                            : model_nrhs(m->mesh->ndof, 0);
    s->done = calloc((size_t)s->ns, 1);
    if (!s->compressed)
        s->work = big_calloc((size_t)m->mesh->ndof * (size_t)s->nrhs, sizeof(double));
    if (!s->done || (!s->compressed && (!s->work || surf_dense_arrays(s)))) return surf_free(s);
    s->key = surf_key(m);
    if (s->compressed) s->key = surf_key_compressed(s->key, s->tol);
    s->by_propagation = surf_can_propagate(s);
    surf_load(s);
    return s;
}

surf_t *surf_free(surf_t *s)
{
    if (!s) return NULL;
    free(s->col);
    free(s->done);
    big_free(s->g);
    big_free(s->g_single);
    big_free(s->work);
    gtoe_free(s->cg);
    free(s);
    return NULL;
}

/* The banded solves' work, made again if surf_apply freed it.  NULL if
 * out of memory. */
static double *surf_work(surf_t *s)
{
    if (!s->work) s->work = big_calloc((size_t)s->m->mesh->ndof * (size_t)s->nrhs, sizeof(double));
    return s->work;
}

/* gtoe_apply for the build: y = G x, p vectors, by banded solves with
 * K1's factor, nrhs at a time (loads on the surface y dofs of the fine
 * zone, displacements read there; the work holds them row by row,
 * band_solve_t); p = 0 frees the work until the next solve (the build's
 * products come from its scaffold for a while), and the solves after it
 * are model_nrhs wide (in fours). */
static int surf_apply(void *arg, int p, const double *x, double *y, char *msg)
{
    surf_t *s = arg;
    const mesh_t *me = s->m->mesh;
    const int nd = me->ndof, ns = s->ns;
    int c, b, i, nb, nbat, info;
    if (p == 0) {
        s->work = big_free(s->work);
        s->nrhs = surf_fours(model_nrhs(nd, 1));
        return 0;
    }
    if ((info = model_factor(s->m, msg))) return info;
    if (!surf_work(s)) {
        snprintf(msg, MODEL_MSG, "out of memory in the banded solves for the compressed G");
        return -1;
    }
    /* each solve streams the whole factor: the columns shared evenly among
     * the fewest solves of at most nrhs, not a narrow one last, each in
     * fours (surf_fours) but the last where p is not */
    nbat = (p + s->nrhs - 1) / s->nrhs;
    for (c = 0; c < p; c += nb, nbat--) {
        nb = (p - c + nbat - 1) / nbat;
        nb = (nb + 3) / 4 * 4;
        if (nb > s->nrhs) nb = s->nrhs;
        if (nb > p - c) nb = p - c;
        memset(s->work, 0, (size_t)nd * (size_t)nb * sizeof(double));
        for (b = 0; b < nb; b++)
            for (i = 0; i < ns; i++)
                s->work[(size_t)mesh_sdof(me, me->fine_first + i, 1) * (size_t)nb + (size_t)b] =
                    x[(size_t)(c + b) * (size_t)ns + (size_t)i];
        if (band_solve_t(s->m->k1f, s->work, nb)) {
            snprintf(msg, MODEL_MSG, "out of memory in the banded solves for the compressed G");
            return -1;
        }
        for (b = 0; b < nb; b++)
            for (i = 0; i < ns; i++)
                y[(size_t)(c + b) * (size_t)ns + (size_t)i] =
                    s->work[(size_t)mesh_sdof(me, me->fine_first + i, 1) * (size_t)nb + (size_t)b];
        s->ncol += nb;
    }
    return 0;
}

int surf_need_compressed(surf_t *s, char *msg)
{
    char why[GTOE_MSG] = "";
    int info;
    if (!s->compressed || s->cg) return 0;
    s->cg = gtoe_build(s->ns, s->tol, surf_apply, s, &info, why);
    if (s->cg) {
        model_release(s->m);       /* the form is all the run needs of K1 */
        return 0;
    }
    snprintf(msg, MODEL_MSG, "%s", why);
    if (info != GTOE_NO_BUILD) return info;
    /* no form within tol: G dense from here on, slower, never wrong */
    s->compressed = 0;
    s->key = surf_key(s->m);
    s->ncol = 0;
    if (surf_dense_arrays(s)) {
        snprintf(msg, MODEL_MSG, "out of memory for G dense (%d nodes) after %.300s", s->ns, why);
        return -1;
    }
    return 0;
}

/* Compressed, the form made: columns idx[0..n-1] of G from it (g's room
 * made the first time: a caller that wants columns wants G).  0 or -1
 * (msg). */
static int surf_need_from_form(surf_t *s, const int *idx, int n, char *msg)
{
    int k;
    if (!s->g && surf_dense_arrays(s)) {
        snprintf(msg, MODEL_MSG, "out of memory for G's columns (%d nodes)", s->ns);
        return -1;
    }
    for (k = 0; k < n; k++)
        if (!s->done[idx[k]]) {
            gtoe_entries(s->cg, 0, s->ns, idx[k], 1, s->col[idx[k]], s->ns);
            s->done[idx[k]] = 1;
        }
    return 0;
}

int surf_need(surf_t *s, const int *idx, int n, char *msg)
{
    const mesh_t *me = s->m->mesh;
    int nd = me->ndof, k = 0, want[SURF_NRHS_MAX], nw, b, i, lo = s->ns, hi = -1, dd, info;
    if (s->compressed) {
        if ((info = surf_need_compressed(s, msg))) return info;
        if (s->compressed) return surf_need_from_form(s, idx, n, msg);
    }
    for (k = 0; k < n; k++) {
        lo = idx[k] < lo ? idx[k] : lo;
        hi = idx[k] > hi ? idx[k] : hi;
    }
    if (s->by_propagation) {
        for (k = 0; k < n && s->done[idx[k]]; k++) ;
        if (k == n) return 0;
        if ((info = model_factor(s->m, msg)) || (info = surf_propagate(s, msg))) return info;
        {   /* into the cache at once, for the runs on this mesh that start
             * before this one ends (the run's end tries again, and warns) */
            char why[MODEL_MSG];
            (void)surf_save(s, why);
        }
        return 0;
    }
    k = 0;
    while (k < n) {
        for (nw = 0; k < n && nw < s->nrhs; k++)
            if (!s->done[idx[k]]) {
                int dup = 0;
                for (b = 0; b < nw; b++) dup |= want[b] == idx[k];
                if (!dup) want[nw++] = idx[k];
            }
        if (nw == 0) continue;
        /* a solve streams the whole factor, for 1 column or nrhs: fill the
         * last batch with the next columns beside the set (a sliding
         * window asks for them a few at a time, step after step) */
        for (dd = 1; k == n && nw < s->nrhs && (lo - dd >= 0 || hi + dd < s->ns); dd++) {
            if (hi + dd < s->ns && !s->done[hi + dd]) want[nw++] = hi + dd;
            if (nw < s->nrhs && lo - dd >= 0 && !s->done[lo - dd]) want[nw++] = lo - dd;
        }
        if ((info = model_factor(s->m, msg))) return info;   /* the factor only when needed */
        if (!surf_work(s)) {
            snprintf(msg, MODEL_MSG, "out of memory in the banded solves for G's columns");
            return -1;
        }
        memset(s->work, 0, (size_t)nd * (size_t)nw * sizeof(double));
        for (b = 0; b < nw; b++)
            s->work[(size_t)b * (size_t)nd + (size_t)mesh_sdof(me, me->fine_first + want[b], 1)] = 1.0;
        if (band_solve(s->m->k1f, s->work, nw)) {
            snprintf(msg, MODEL_MSG, "out of memory in the banded solves for G's columns");
            return -1;
        }
        for (b = 0; b < nw; b++) {
            double *c = s->col[want[b]];
            const double *x = s->work + (size_t)b * (size_t)nd;
            for (i = 0; i < s->ns; i++) c[i] = x[mesh_sdof(me, me->fine_first + i, 1)];
            s->done[want[b]] = 1;
            surf_single_column(s, want[b]);
            s->ncol++;
        }
    }
    return 0;
}

/* The Dirichlet problem's right-hand sides: b[:, r] = -(K1 U0_r) off the
 * fine zone's y dofs and K1(d,d) x[d, r] on them, U0_r holding x[:, r]
 * there and zero elsewhere (u is ndof of room); and K1's rows at those
 * dofs, row i's entries at columns d-kd..d+kd in rows[i (2kd+1) ..], for
 * the reactions once K1 is held there. */
static void surf_dirichlet_rhs(const surf_t *s, const band_t *k, const double *x, int nrhs,
                               double *b, double *u, double *rows)
{
    const mesh_t *me = s->m->mesh;
    const int nd = me->ndof, kd = k->kd, w = 2 * kd + 1;
    int i, j, r;
    for (r = 0; r < nrhs; r++) {
        double *br = b + (size_t)r * (size_t)nd;
        memset(u, 0, (size_t)nd * sizeof(double));
        for (i = 0; i < s->ns; i++) u[mesh_sdof(me, me->fine_first + i, 1)] = x[(size_t)r * (size_t)s->ns + (size_t)i];
        band_mv(k, -1.0, u, 0.0, br);
        for (i = 0; i < s->ns; i++) {
            const int d = mesh_sdof(me, me->fine_first + i, 1);
            br[d] = band_get(k, d, d) * u[d];
        }
    }
    for (i = 0; i < s->ns; i++) {
        const int d = mesh_sdof(me, me->fine_first + i, 1);
        for (j = 0; j < w; j++) {
            const int c = d - kd + j;
            rows[(size_t)i * (size_t)w + (size_t)j] = c >= 0 && c < nd ? band_get(k, d, c) : 0.0;
        }
    }
}

int surf_solve_g(const surf_t *s, double *x, int nrhs, char *msg)
{
    const model_t *m = s->m;
    const mesh_t *me = m->mesh;
    const int nd = me->ndof, kd = me->kd, w = 2 * kd + 1;
    band_t *k = band_alloc(nd, kd, 0);
    double *b = big_calloc((size_t)nd * (size_t)(nrhs + 1), sizeof(double));
    double *rows = malloc((size_t)s->ns * (size_t)w * sizeof(double));
    double *u = b ? b + (size_t)nd * (size_t)nrhs : NULL;
    int i, j, r, info = -1;
    if (!k || !b || !rows || elem_assemble(me, m->nu, m->bbar, k)) goto done;
    surf_dirichlet_rhs(s, k, x, nrhs, b, u, rows);
    for (i = 0; i < s->ns; i++) band_dirichlet(k, mesh_sdof(me, me->fine_first + i, 1));
    if ((info = band_factor(k))) {
        snprintf(msg, MODEL_MSG, "dpbtrf: K1 with the fine zone's surface held not positive "
                 "definite at pivot %d", info);
        goto done;
    }
    if ((info = band_solve(k, b, nrhs)) != 0) goto done;
    for (r = 0; r < nrhs; r++) {            /* the reactions K1 U on the held dofs */
        const double *ur = b + (size_t)r * (size_t)nd;
        for (i = 0; i < s->ns; i++) {
            const int d = mesh_sdof(me, me->fine_first + i, 1);
            const double *row = rows + (size_t)i * (size_t)w;
            double f = 0;
            for (j = 0; j < w; j++)
                if (d - kd + j >= 0 && d - kd + j < nd) f += row[j] * ur[d - kd + j];
            x[(size_t)r * (size_t)s->ns + (size_t)i] = f;
        }
    }
done:
    band_free(k);
    big_free(b);
    free(rows);
    return info;
}
