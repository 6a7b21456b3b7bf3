/* gsetup.c -- the setup cost of G for a deck (doc/performance.md, "G
 * compressed"): K1's factor and the compressed form built by banded solves
 * (surf.h, PRODUCT COMPRESS), or with --dense G whole by block
 * propagation (PRODUCT FFT's), CPU seconds, banded solves and bytes held.
 *
 *   make; objs=$(ls build/opt/[a-z]*.o | grep -v main.o)
 *   cc -std=c99 -D_XOPEN_SOURCE=700 -O2 -Isrc -DRECIP_VERSION=\"gsetup\" -o gsetup tools/gsetup.c $objs -llapack -lblas -lm
 *   OPENBLAS_NUM_THREADS=1 RECIP_GCACHE=off ./gsetup [--dense] DECK
 *
 * One line: ns ndof kd cpu_s solves bytes; then (the compressed form) its
 * accuracy against a banded solve of one load on every fine-zone node:
 * max |G x - y| / (max|G| |x|_2). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "deck.h"
#include "gtoe.h"
#include "model_deck.h"
#include "surf.h"

static double cpu(void)
{
    return (double)clock() / CLOCKS_PER_SEC;
}

/* G x by one banded solve of the still-factored K1 (model_factor: a copy),
 * against the form's product: the largest error over max|G| |x|_2. */
static double check(surf_t *sf, model_t *m)
{
    const mesh_t *me = m->mesh;
    const int ns = sf->ns, nd = me->ndof;
    double *u = calloc((size_t)nd, sizeof(double)), *x = malloc(2 * (size_t)ns * sizeof(double));
    double e = 0, x2 = 0, gmax = 0;
    char msg[MODEL_MSG];
    int i;
    if (!u || !x || model_factor(m, msg)) return -1;
    for (i = 0; i < ns; i++) {
        x[i] = sin(0.37 * i) * cos(0.011 * i);
        x2 += x[i] * x[i];
        u[mesh_sdof(me, me->fine_first + i, 1)] = x[i];
    }
    band_solve(m->k1f, u, 1);
    gtoe_cols(sf->cg, 0, ns, x, x + ns);
    gtoe_entries(sf->cg, ns / 2, 1, ns / 2, 1, &gmax, 1);
    for (i = 0; i < ns; i++) e = fmax(e, fabs(u[mesh_sdof(me, me->fine_first + i, 1)] - x[ns + i]));
    free(u);
    free(x);
    return e / (fabs(gmax) * sqrt(x2));
}

int main(int argc, char **argv)
{
    const int dense = argc == 3 && !strcmp(argv[1], "--dense");
    deck_t *d = malloc(sizeof *d);
    model_t *m;
    surf_t *sf;
    char msg[MODEL_MSG] = "";
    double t0, t;
    int info, j, *idx;
    if (argc != 2 + dense || !d) {
        fprintf(stderr, "usage: gsetup [--dense] DECK\n");
        return 2;
    }
    if (deck_read(argv[1 + dense], d, stderr) || !(m = model_alloc(d, NULL, stderr))) return 2;
    t0 = cpu();
    if (dense) {
        sf = surf_alloc(m, NULL);
        idx = malloc((size_t)sf->ns * sizeof(int));
        for (j = 0; j < sf->ns; j++) idx[j] = j;
        info = surf_need(sf, idx, sf->ns, msg);
        free(idx);
    } else {
        const surf_opts so = { 1, 1e-2 * d->epsrel };
        sf = surf_alloc(m, &so);
        info = surf_need_compressed(sf, msg);
    }
    t = cpu() - t0;
    if (info) {
        fprintf(stderr, "gsetup: %s\n", msg);
        return 3;
    }
    printf("ns %d ndof %d kd %d cpu_s %.3f solves %ld bytes %.0f\n", sf->ns, m->mesh->ndof,
           m->mesh->kd, t, sf->ncol,
           sf->cg ? (double)gtoe_bytes(sf->cg) : 8.0 * (double)sf->ns * (double)sf->ns);
    if (sf->cg) {
        model_free(m);                     /* the build released the factor: a new model */
        m = model_alloc(d, NULL, stderr);
        printf("check %.3e\n", check(sf, m));
    }
    surf_free(sf);
    model_free(m);
    free(d);
    return 0;
}
