/* hodlr.c -- the window tangent e I - G diag(d) as a HODLR matrix: G's
 * compression, the tangent's recursive Woodbury factor, its solves (see
 * hodlr.h). */
#include "hodlr.h"
#include "lapack.h"
#include "lowrank.h"

#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* entry (i, j) of a column-major array of leading dimension ld */
#define IX(i, j, ld) ((size_t)(i) + (size_t)(j) * (size_t)(ld))

#define HODLR_SKETCH 32    /* range finder's first columns; doubled until it holds */
#define HODLR_PANEL 256    /* columns of a block read at once, when not whole */
#define HODLR_WHOLE ((size_t)1 << 21) /* entries of a block read whole (16 MiB) */

/* One node of the tree: nodes i0..i0+m-1 of the range, halves L (m1
 * nodes) and R (m - m1), or a leaf. */
typedef struct {
    int i0, m, m1;
    int left, right;      /* the halves' nodes; -1: a leaf */
    int r;                /* rank of G(L,R) = U V^T */
    double *u, *v;        /* [m1 r], [(m-m1) r] */
    double *yl, *yr;      /* the factor: A_LL^-1 U, A_RR^-1 V */
    double *dl, *dr;      /* the factor: d_L U, d_R V */
    double *cap;          /* [(2r)^2] the capacitance matrix's LU */
    int *cpiv;
    double *g, *lu;       /* a leaf: G's block and A's LU, [m^2] each */
    int *piv;
} hodlr_node;

struct hodlr {
    int i0, n, nnode, rmax;
    hodlr_node *node;
    double *scratch;      /* [2 rmax max(rmax, 1)]: a solve's capacitance rows */
    size_t bytes;
};

static double *hodlr_new(hodlr_t *h, size_t count)
{
    double *p = malloc((count ? count : 1) * sizeof(double));
    if (p) h->bytes += count * sizeof(double);
    return p;
}

/* Split nodes i0..i0+m-1 down to leaves; the node's index. */
static int hodlr_tree(hodlr_t *h, int i0, int m)
{
    const int k = h->nnode++;
    hodlr_node *p = &h->node[k];
    memset(p, 0, sizeof *p);
    p->i0 = i0;
    p->m = m;
    p->left = p->right = -1;
    if (m > HODLR_LEAF) {
        int l, r;
        p->m1 = m / 2;
        l = hodlr_tree(h, i0, m / 2);
        r = hodlr_tree(h, i0 + m / 2, m - m / 2);
        h->node[k].left = l;
        h->node[k].right = r;
    }
    return k;
}

/* Where a node's block B = G(L,R) is read from: the whole block held, or
 * G's entries panel by panel into buf. */
typedef struct {
    const hodlr_t *h;
    const hodlr_node *p;
    const double *whole;
    double *buf;
    hodlr_entries get;
    void *arg;
    int bad;              /* set if get failed */
} hodlr_block;

/* Columns j..j+nc-1 of the block. */
static const double *hodlr_panel(hodlr_block *b, int j, int nc)
{
    const hodlr_node *p = b->p;
    if (b->whole) return b->whole + IX(0, j, p->m1);
    if (b->get(b->arg, b->h->i0 + p->i0, p->m1, b->h->i0 + p->i0 + p->m1 + j, nc, b->buf, p->m1))
        b->bad = 1;
    return b->buf;
}

/* G(L,R) = U V^T on node p to |.|_F <= tol_abs: a range Q of the block B
 * by sketches B Omega until |B - Q Q^T B|_F <= tol_abs/2, then the SVD of
 * Q^T B cut so that its tail adds at most 0.8 tol_abs.  A block of more
 * than HODLR_WHOLE entries is read by panels of HODLR_PANEL columns, again
 * for each pass, so that the scratch stays m1 (k + 2 HODLR_PANEL).  0, -1
 * out of memory, 1 get failed. */
static int hodlr_compress(hodlr_t *h, hodlr_node *p, double tol_abs, hodlr_entries get, void *arg)
{
    const int m1 = p->m1, m2 = p->m - p->m1, mn = m1 < m2 ? m1 : m2;
    const double one = 1.0, zero = 0.0, mone = -1.0;
    const size_t nb = (size_t)m1 * (size_t)m2;
    double *whole = nb <= HODLR_WHOLE ? malloc(nb * sizeof(double)) : NULL;
    double *buf = whole ? NULL : malloc((size_t)m1 * HODLR_PANEL * sizeof(double));
    double *res = malloc((size_t)m1 * HODLR_PANEL * sizeof(double));
    double *om = NULL, *q = NULL, *c = NULL, *s = NULL, *uc = NULL, *vt = NULL;
    int k = HODLR_SKETCH < mn ? HODLR_SKETCH : mn, i, j, r, rc = -1;
    hodlr_block blk;
    uint64_t seed = UINT64_C(0x9e3779b97f4a7c15) ^ ((uint64_t)(unsigned)p->i0 << 20) ^
                    (uint64_t)(unsigned)p->m;
    char nn = 'N', tt = 'T';
    if ((!whole && !buf) || !res) goto done;
    if (whole && get(arg, h->i0 + p->i0, m1, h->i0 + p->i0 + m1, m2, whole, m1)) { rc = 1; goto done; }
    blk = (hodlr_block){ h, p, whole, buf, get, arg, 0 };
    for (;;) {
        double fro = 0;
        free(om); free(q); free(c);
        om = malloc((size_t)m2 * (size_t)k * sizeof(double));
        q = malloc((size_t)m1 * (size_t)k * sizeof(double));
        c = malloc((size_t)k * (size_t)m2 * sizeof(double));
        if (!om || !q || !c) goto done;
        for (i = 0; i < m2 * k; i++) om[i] = lowrank_rand(&seed);
        for (j = 0; j < m2; j += HODLR_PANEL) {    /* Y = B Omega */
            const int nc = m2 - j < HODLR_PANEL ? m2 - j : HODLR_PANEL;
            const double *bp = hodlr_panel(&blk, j, nc);
            dgemm_(&nn, &nn, &m1, &k, &nc, &one, bp, &m1, om + j, &m2, j ? &one : &zero, q, &m1);
        }
        if (blk.bad) { rc = 1; goto done; }
        if (lowrank_orth(q, m1, k)) goto done;
        for (j = 0; j < m2; j += HODLR_PANEL) {    /* C = Q^T B, |B - Q C|_F */
            const int nc = m2 - j < HODLR_PANEL ? m2 - j : HODLR_PANEL;
            const size_t np = (size_t)m1 * (size_t)nc;
            const double *bp = hodlr_panel(&blk, j, nc);
            dgemm_(&tt, &nn, &k, &nc, &m1, &one, q, &m1, bp, &m1, &zero, c + IX(0, j, k), &k);
            memcpy(res, bp, np * sizeof(double));
            dgemm_(&nn, &nn, &m1, &nc, &k, &mone, q, &m1, c + IX(0, j, k), &k, &one, res, &m1);
            for (i = 0; i < (int)np; i++) fro += res[i] * res[i];
        }
        if (blk.bad) { rc = 1; goto done; }
        if (sqrt(fro) <= 0.5 * tol_abs || k == mn) break;
        k = 2 * k < mn ? 2 * k : mn;
    }
    /* Q^T B = Uc S Vt */
    s = malloc((size_t)k * sizeof(double));
    uc = malloc((size_t)k * (size_t)k * sizeof(double));
    vt = malloc((size_t)k * (size_t)m2 * sizeof(double));
    if (!s || !uc || !vt) goto done;
    if ((i = lowrank_svd(k, m2, c, s, uc, vt))) { rc = i < 0 ? -1 : 1; goto done; }
    {
        double tail = 0, cut = 0.8 * tol_abs;
        for (r = k; r > 0 && tail + s[r - 1] * s[r - 1] <= cut * cut; r--) tail += s[r - 1] * s[r - 1];
    }
    p->r = r;
    if (r > 0) {
        for (j = 0; j < r; j++)
            for (i = 0; i < k; i++) uc[IX(i, j, k)] *= s[j];
        p->u = hodlr_new(h, (size_t)m1 * (size_t)r);
        p->v = hodlr_new(h, (size_t)m2 * (size_t)r);
        if (!p->u || !p->v) goto done;
        dgemm_(&nn, &nn, &m1, &r, &k, &one, q, &m1, uc, &k, &zero, p->u, &m1);
        for (j = 0; j < r; j++)
            for (i = 0; i < m2; i++) p->v[IX(i, j, m2)] = vt[IX(j, i, k)];
    }
    rc = 0;
done:
    free(whole); free(buf); free(res); free(om); free(q); free(c);
    free(s); free(uc); free(vt);
    return rc;
}

hodlr_t *hodlr_alloc(int i0, int n, double tol, hodlr_entries get, void *arg, int *info)
{
    hodlr_t *h;
    double gmax = 0;
    int k, rc = -1;
    *info = -2;
    if (n < 1 || !(tol > 0) || !get) return NULL;
    *info = -1;
    if (!(h = calloc(1, sizeof *h))) return NULL;
    h->i0 = i0;
    h->n = n;
    h->node = calloc(4 * (size_t)(n / (HODLR_LEAF / 2) + 1), sizeof(hodlr_node));
    if (!h->node) goto fail;
    hodlr_tree(h, 0, n);
    /* the leaves first: max |G(i,i)| sets the cut */
    for (k = 0; k < h->nnode; k++) {
        hodlr_node *p = &h->node[k];
        const size_t mm = (size_t)p->m * (size_t)p->m;
        int i;
        if (p->left >= 0) continue;
        p->g = hodlr_new(h, mm);
        p->lu = hodlr_new(h, mm);
        p->piv = malloc((size_t)p->m * sizeof(int));
        if (!p->g || !p->lu || !p->piv) goto fail;
        h->bytes += (size_t)p->m * sizeof(int);
        if (get(arg, i0 + p->i0, p->m, i0 + p->i0, p->m, p->g, p->m)) { rc = 1; goto fail; }
        for (i = 0; i < p->m; i++) gmax = fmax(gmax, fabs(p->g[IX(i, i, p->m)]));
    }
    for (k = 0; k < h->nnode; k++) {
        hodlr_node *p = &h->node[k];
        const int m2 = p->m - p->m1;
        if (p->left < 0) continue;
        if ((rc = hodlr_compress(h, p, tol * gmax, get, arg))) goto fail;
        rc = -1;
        if (p->r == 0) continue;
        p->yl = hodlr_new(h, (size_t)p->m1 * (size_t)p->r);
        p->yr = hodlr_new(h, (size_t)m2 * (size_t)p->r);
        p->dl = hodlr_new(h, (size_t)p->m1 * (size_t)p->r);
        p->dr = hodlr_new(h, (size_t)m2 * (size_t)p->r);
        p->cap = hodlr_new(h, 4 * (size_t)p->r * (size_t)p->r);
        p->cpiv = malloc(2 * (size_t)p->r * sizeof(int));
        if (!p->yl || !p->yr || !p->dl || !p->dr || !p->cap || !p->cpiv) goto fail;
        h->bytes += 2 * (size_t)p->r * sizeof(int);
        if (p->r > h->rmax) h->rmax = p->r;
    }
    {
        const size_t c = h->rmax > 1 ? (size_t)h->rmax : 1;
        if (!(h->scratch = hodlr_new(h, 2 * c * c))) goto fail;
    }
    *info = 0;
    return h;
fail:
    *info = rc;
    hodlr_free(h);
    return NULL;
}

hodlr_t *hodlr_free(hodlr_t *h)
{
    int k;
    if (!h) return NULL;
    for (k = 0; h->node && k < h->nnode; k++) {
        hodlr_node *p = &h->node[k];
        free(p->u); free(p->v); free(p->yl); free(p->yr); free(p->dl); free(p->dr);
        free(p->cap); free(p->cpiv); free(p->g); free(p->lu); free(p->piv);
    }
    free(h->node);
    free(h->scratch);
    free(h);
    return NULL;
}

/* x = A_p^-1 x on node p's nodes, nrhs <= max(rmax, 1) columns. */
static void hodlr_solve_node(const hodlr_t *h, int k, double *x, int nrhs, int ldx)
{
    const hodlr_node *p = &h->node[k];
    const double one = 1.0, zero = 0.0, mone = -1.0;
    const int m1 = p->m1, m2 = p->m - p->m1, r = p->r, r2 = 2 * p->r;
    double *t = h->scratch;
    int info;
    char nn = 'N', tt = 'T';
    if (p->left < 0) {
        dgetrs_(&nn, &p->m, &nrhs, p->lu, &p->m, p->piv, x, &ldx, &info);
        return;
    }
    hodlr_solve_node(h, p->left, x, nrhs, ldx);
    hodlr_solve_node(h, p->right, x + m1, nrhs, ldx);
    if (r == 0) return;
    /* t = K^-1 [-(d_R V)^T x_R; -(d_L U)^T x_L], then x -= diag(Y_L, Y_R) t
     * (one vector by dgemv: dgemm would copy its operands first) */
    if (nrhs == 1) {
        const int inc = 1;
        dgemv_(&tt, &m2, &r, &mone, p->dr, &m2, x + m1, &inc, &zero, t, &inc);
        dgemv_(&tt, &m1, &r, &mone, p->dl, &m1, x, &inc, &zero, t + r, &inc);
        dgetrs_(&nn, &r2, &nrhs, p->cap, &r2, p->cpiv, t, &r2, &info);
        dgemv_(&nn, &m1, &r, &mone, p->yl, &m1, t, &inc, &one, x, &inc);
        dgemv_(&nn, &m2, &r, &mone, p->yr, &m2, t + r, &inc, &one, x + m1, &inc);
        return;
    }
    dgemm_(&tt, &nn, &r, &nrhs, &m2, &mone, p->dr, &m2, x + m1, &ldx, &zero, t, &r2);
    dgemm_(&tt, &nn, &r, &nrhs, &m1, &mone, p->dl, &m1, x, &ldx, &zero, t + r, &r2);
    dgetrs_(&nn, &r2, &nrhs, p->cap, &r2, p->cpiv, t, &r2, &info);
    dgemm_(&nn, &nn, &m1, &nrhs, &r, &mone, p->yl, &m1, t, &r2, &one, x, &ldx);
    dgemm_(&nn, &nn, &m2, &nrhs, &r, &mone, p->yr, &m2, t + r, &r2, &one, x + m1, &ldx);
}

/* Node p's factor for e, d (after its halves').  0, or k+1 (node i0+k). */
static int hodlr_factor_node(hodlr_t *h, int k, double e, const double *d)
{
    hodlr_node *p = &h->node[k];
    const double one = 1.0, mone = -1.0;
    const int m1 = p->m1, m2 = p->m - p->m1, r = p->r, r2 = 2 * p->r;
    int i, j, info, rc;
    char nn = 'N', tt = 'T';
    if (p->left < 0) {
        const int m = p->m;
        for (j = 0; j < m; j++) {
            const double dj = d[p->i0 + j];
            for (i = 0; i < m; i++) p->lu[IX(i, j, m)] = -p->g[IX(i, j, m)] * dj;
            p->lu[IX(j, j, m)] += e;
        }
        dgetrf_(&m, &m, p->lu, &m, p->piv, &info);
        return info > 0 ? p->i0 + info : 0;
    }
    if ((rc = hodlr_factor_node(h, p->left, e, d))) return rc;
    if ((rc = hodlr_factor_node(h, p->right, e, d))) return rc;
    if (r == 0) return 0;
    memcpy(p->yl, p->u, (size_t)m1 * (size_t)r * sizeof(double));
    memcpy(p->yr, p->v, (size_t)m2 * (size_t)r * sizeof(double));
    hodlr_solve_node(h, p->left, p->yl, r, m1);
    hodlr_solve_node(h, p->right, p->yr, r, m2);
    for (j = 0; j < r; j++) {
        for (i = 0; i < m1; i++) p->dl[IX(i, j, m1)] = d[p->i0 + i] * p->u[IX(i, j, m1)];
        for (i = 0; i < m2; i++)
            p->dr[IX(i, j, m2)] = d[p->i0 + m1 + i] * p->v[IX(i, j, m2)];
    }
    /* K = [I, -(d_R V)^T Y_R; -(d_L U)^T Y_L, I] */
    memset(p->cap, 0, (size_t)r2 * (size_t)r2 * sizeof(double));
    for (i = 0; i < r2; i++) p->cap[IX(i, i, r2)] = 1.0;
    dgemm_(&tt, &nn, &r, &r, &m2, &mone, p->dr, &m2, p->yr, &m2, &one, p->cap + IX(0, r, r2), &r2);
    dgemm_(&tt, &nn, &r, &r, &m1, &mone, p->dl, &m1, p->yl, &m1, &one, p->cap + r, &r2);
    dgetrf_(&r2, &r2, p->cap, &r2, p->cpiv, &info);
    return info > 0 ? p->i0 + 1 : 0;
}

int hodlr_factor(hodlr_t *h, double e, const double *d)
{
    return hodlr_factor_node(h, 0, e, d);
}

void hodlr_solve(const hodlr_t *h, double *x, int nrhs, int ldx)
{
    const int c = h->rmax > 1 ? h->rmax : 1;
    int j;
    for (j = 0; j < nrhs; j += c)
        hodlr_solve_node(h, 0, x + (size_t)j * (size_t)ldx, nrhs - j < c ? nrhs - j : c, ldx);
}

double hodlr_bytes_est(int n, int rank)
{
    int levels = 0, m;
    for (m = n; m > HODLR_LEAF; m = (m + 1) / 2) levels++;
    return 8.0 * n * (2.0 * HODLR_LEAF + 3.0 * rank * levels) +
           8.0 * 0.5 * n * (4.0 * HODLR_SKETCH * 4 + 2.0 * HODLR_PANEL) + (double)HODLR_WHOLE * 8.0;
}

int hodlr_window_min(void)
{
    const char *e = getenv("RECIP_HODLR_MIN");
    char *end;
    long v;
    if (!e || !*e) return HODLR_WINDOW_MIN;
    if (!strcmp(e, "off")) return INT_MAX;
    v = strtol(e, &end, 10);
    return *end || v < 1 || v > INT_MAX ? HODLR_WINDOW_MIN : (int)v;
}

double hodlr_window_bytes(int n)
{
    const double range = fmin(n * (1.0 + 2.0 * HODLR_RANGE_PAD), 1e9);
    if (n >= hodlr_window_min())   /* ranks 18-22 measured */
        return hodlr_bytes_est((int)range, 32) + 5.0 * 8.0 * range;
    return 12.0 * n * (double)n;
}

int hodlr_first(const hodlr_t *h) { return h->i0; }
int hodlr_count(const hodlr_t *h) { return h->n; }
int hodlr_rank_max(const hodlr_t *h) { return h->rmax; }
size_t hodlr_bytes(const hodlr_t *h) { return h->bytes; }
