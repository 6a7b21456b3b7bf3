/* newton.c -- the solvers' workspace (see newton.h): made once, its
 * counters, and the state a restart needs.  The solvers are in the other
 * newton_*.c files (newton_impl.h says which). */
#include "newton_impl.h"
#include "hodlr.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* GMRES's work for order nn: its own (newton_window.c), then the
 * restarts' x, r and a product's scratch */
static size_t newton_gmres_size(int nn)
{
    const size_t m = NEWTON_GMRES_MAXIT;
    return (2 * m + 1) * (size_t)(nn + 1) + (m + 1) * (m + 4) + 5 * (size_t)(nn + 1);
}

double newton_g_tol(double epsrel)
{
    return NEWTON_FFT_TOL_PER_EPSREL * epsrel;
}

/* The window's FFT products on a dense G, this workspace's own (NULL,
 * dgemv, where G is not made whole by propagation). */
static void newton_toeplitz_dense(newton_work *w)
{
    const surf_t *sf = w->sf;
    w->toeplitz = sf->by_propagation
                      ? gtoe_alloc(sf->ns, sf->g, sf->done, newton_g_tol(w->opt.epsrel))
                      : NULL;
    w->toeplitz_owned = 1;
}

newton_work *newton_alloc(model_t *m, surf_t *sf, const newton_opts *opt)
{
    newton_work *w = calloc(1, sizeof *w);
    int n = m->mesh->ndof, ns = m->mesh->fine_last - m->mesh->fine_first + 1;
    if (!w) return NULL;
    w->m = m;
    w->sf = sf;
    w->opt = *opt;
    w->ns = ns;
    w->ndof = n;
    w->g0 = m->adhesion ? 1.0 : 0.0;
    w->hodlr_min = hodlr_window_min();
    w->rhs_pair = malloc(2 * (size_t)n * sizeof(double));
    w->res_pair = malloc(2 * (size_t)n * sizeof(double));
    w->k1_operand = malloc((size_t)n * sizeof(double));
    w->tangent_diag = malloc((size_t)n * sizeof(double));
    w->u_entry = malloc((size_t)n * sizeof(double));
    w->active = calloc((size_t)ns, 1);
    w->mark = calloc((size_t)ns, 1);
    w->nodes = malloc((size_t)ns * sizeof(int));
    w->ipiv = malloc((size_t)(ns + 1) * sizeof(int));
    w->lj_vectors = malloc(8 * (size_t)(ns + 1) * sizeof(double));
    w->single_vec = malloc(2 * (size_t)(ns + 1) * sizeof(float));
    if (sf) w->gmres_work = malloc(newton_gmres_size(ns + 1) * sizeof(double));
    /* NULL when G is not made whole: then dgemv, as with PRODUCT DENSE;
     * a compressed G's form is sf's, taken at the first solve */
    if (sf && !sf->compressed && opt->product && opt->epsrel > 0) newton_toeplitz_dense(w);
    if (sf) w->g_column = malloc((size_t)(ns + 1) * sizeof(double));
    if (sf && sf->compressed)
        w->g_block = malloc((size_t)(ns + 1) * NEWTON_G_BLOCK * sizeof(double));
    if (!w->rhs_pair || !w->res_pair || !w->k1_operand || !w->tangent_diag || !w->u_entry ||
        !w->active || !w->mark || !w->nodes || !w->ipiv || !w->lj_vectors || !w->single_vec ||
        (sf && (!w->gmres_work || !w->g_column || (sf->compressed && !w->g_block))))
        return newton_free(w);
    return w;
}

int newton_g_ready(newton_work *w, char *msg)
{
    int info;
    if (!w->sf || w->toeplitz_owned || (w->toeplitz && w->sf->compressed)) return 0;
    if ((info = surf_need_compressed(w->sf, msg))) return info < 0 ? NEWTON_NOMEM : NEWTON_SINGULAR;
    if (w->sf->compressed) w->toeplitz = w->sf->cg;
    else if (w->opt.product && w->opt.epsrel > 0)    /* G dense after all */
        newton_toeplitz_dense(w);
    return 0;
}

void newton_stats(const newton_work *w, long *nfactor, long *ngmres, long *ngmres_iters)
{
    *nfactor = w->nfactor;
    *ngmres = w->ngmres;
    *ngmres_iters = w->ngmres_iters;
}

void newton_stats_add(newton_work *w, long nfactor, long ngmres, long ngmres_iters)
{
    w->nfactor += nfactor;
    w->ngmres += ngmres;
    w->ngmres_iters += ngmres_iters;
}

newton_work *newton_free(newton_work *w)
{
    if (!w) return NULL;
    band_free(w->contact_matrix);
    band_free(w->lj_tangent);
    free(w->rhs_pair);
    free(w->res_pair);
    free(w->k1_operand);
    free(w->tangent_diag);
    free(w->u_entry);
    free(w->active);
    free(w->mark);
    free(w->nodes);
    free(w->ipiv);
    free(w->g_active);
    free(w->lu);
    free(w->lu_vec);
    free(w->lj_vectors);
    free(w->gmres_work);
    free(w->single_vec);
    if (w->toeplitz_owned) gtoe_free(w->toeplitz);
    free(w->g_column);
    free(w->g_block);
    hodlr_free(w->hodlr);
    free(w->hodlr_vec);
    free(w);
    return NULL;
}

/* Write the n bytes at p unless an earlier write failed (*bad). */
static void newton_write(const void *p, size_t n, FILE *f, int *bad)
{
    if (!*bad && n) *bad = fwrite(p, 1, n, f) != n;
}

/* Read n bytes into p unless an earlier read failed (*bad). */
static void newton_read(void *p, size_t n, FILE *f, int *bad)
{
    if (!*bad && n) *bad = fread(p, 1, n, f) != n;
}

int newton_state_save(const newton_work *w, FILE *f)
{
    const int n = w->lu_order, held = n > 0 && w->hodlr_held;
    int bad = 0;
    newton_write(&w->window_half, sizeof w->window_half, f, &bad);
    newton_write(&w->lu_bordered, sizeof w->lu_bordered, f, &bad);
    newton_write(&w->gmres_last_iters, sizeof w->gmres_last_iters, f, &bad);
    newton_write(&w->gmres_fresh_iters, sizeof w->gmres_fresh_iters, f, &bad);
    newton_write(&w->gmres_excess, sizeof w->gmres_excess, f, &bad);
    newton_write(&n, sizeof n, f, &bad);
    newton_write(&held, sizeof held, f, &bad);
    if (held) {    /* the factor's data: newton_window.c makes it again */
        newton_write(&w->hodlr_first, sizeof w->hodlr_first, f, &bad);
        newton_write(&w->hodlr_count, sizeof w->hodlr_count, f, &bad);
        newton_write(&w->hodlr_e, sizeof w->hodlr_e, f, &bad);
        newton_write(&w->hodlr_corner, sizeof w->hodlr_corner, f, &bad);
        newton_write(w->hodlr_vec, 3 * (size_t)w->hodlr_count * sizeof(double), f, &bad);
        return bad;
    }
    newton_write(w->lu, (size_t)n * (size_t)n * sizeof(float), f, &bad);
    newton_write(w->ipiv, (size_t)n * sizeof(int), f, &bad);
    return bad;
}

int newton_state_restore(newton_work *w, FILE *f)
{
    int bad = 0, n = w->lu_order, held = 0;
    newton_read(&w->window_half, sizeof w->window_half, f, &bad);
    newton_read(&w->lu_bordered, sizeof w->lu_bordered, f, &bad);
    newton_read(&w->gmres_last_iters, sizeof w->gmres_last_iters, f, &bad);
    newton_read(&w->gmres_fresh_iters, sizeof w->gmres_fresh_iters, f, &bad);
    newton_read(&w->gmres_excess, sizeof w->gmres_excess, f, &bad);
    newton_read(&n, sizeof n, f, &bad);
    newton_read(&held, sizeof held, f, &bad);
    if (bad || n < 0 || n > w->ns + 1) return 1;
    w->hodlr_held = w->hodlr_pending = 0;
    w->hodlr = hodlr_free(w->hodlr);
    if (held) {
        int first = -1, count = 0;
        double *v;
        newton_read(&first, sizeof first, f, &bad);
        newton_read(&count, sizeof count, f, &bad);
        if (bad || first < 0 || count < 1 || first + count > w->ns) return 1;
        if (!(v = realloc(w->hodlr_vec, 5 * (size_t)count * sizeof(double)))) return 1;
        w->hodlr_vec = v;
        w->hodlr_first = first;
        w->hodlr_count = count;
        newton_read(&w->hodlr_e, sizeof w->hodlr_e, f, &bad);
        newton_read(&w->hodlr_corner, sizeof w->hodlr_corner, f, &bad);
        newton_read(w->hodlr_vec, 3 * (size_t)count * sizeof(double), f, &bad);
        w->lu_order = bad ? 0 : n;
        w->hodlr_pending = !bad && n > 0;
        return bad;
    }
    if (newton_reserve_lu(w, n > 0 ? n : 1)) return 1;
    w->lu_order = n;
    newton_read(w->lu, (size_t)n * (size_t)n * sizeof(float), f, &bad);
    newton_read(w->ipiv, (size_t)n * sizeof(int), f, &bad);
    return bad;
}
