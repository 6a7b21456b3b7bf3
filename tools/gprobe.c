/* gprobe.c -- how well G is known through K1's factor (doc/performance.md,
 * "G compressed"): products G w by banded solves, for 8 random loads w on
 * the fine zone's first ns/2 nodes (the first segment), against G (3 w) / 3
 * through the same factor (the solves' own rounding) and, given another
 * run's products, against those (run under another OPENBLAS_CORETYPE: the
 * factor's rounding).
 *
 *   make; objs=$(ls build/opt/[a-z]*.o | grep -v main.o)
 *   cc -std=c99 -D_XOPEN_SOURCE=700 -O2 -Isrc -DRECIP_VERSION=\"gprobe\" -o gprobe tools/gprobe.c $objs -llapack -lblas -lm
 *   OPENBLAS_NUM_THREADS=1 ./gprobe DECK OUT [REF]
 *
 * One line per load: |G(3w)/3 - G w|_2 / (tol max|g| |w|_2), tol the
 * compressed G's (1e-2 EPSREL), g G's middle column; with REF, |G w -
 * G_ref w|_2 / |G w|_2 as well.  OUT gets the 8 products (ns doubles each). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "band.h"
#include "deck.h"
#include "lowrank.h"
#include "mesh.h"
#include "model_deck.h"
#include "newton.h"

#define NW 8

int main(int argc, char **argv)
{
    deck_t *d = malloc(sizeof *d);
    model_t *m;
    const mesh_t *me;
    char msg[MODEL_MSG] = "";
    double *u, *w, *ref = NULL, gmax = 0, tol;
    uint64_t seed = 12345;
    int ns, nd, i, k, bad = 0;
    FILE *f;
    if (argc < 3 || argc > 4 || !d) {
        fprintf(stderr, "usage: gprobe DECK OUT [REF]\n");
        return 2;
    }
    if (deck_read(argv[1], d, stderr) || !(m = model_alloc(d, NULL, stderr))) return 2;
    if (model_factor(m, msg)) {
        fprintf(stderr, "gprobe: %s\n", msg);
        return 3;
    }
    me = m->mesh;
    ns = me->fine_last - me->fine_first + 1;
    nd = me->ndof;
    tol = newton_g_tol(d->epsrel);
    u = calloc((size_t)nd * (2 * NW + 1), sizeof(double));
    w = malloc((size_t)ns * NW * sizeof(double));
    if (!u || !w) return 4;
    for (k = 0; k < NW; k++)                  /* w on the first ns/2 nodes, and 3 w */
        for (i = 0; i < ns; i++) {
            double v = i < ns / 2 ? lowrank_rand(&seed) : 0.0;
            int s = mesh_sdof(me, me->fine_first + i, 1);
            w[(size_t)k * (size_t)ns + (size_t)i] = v;
            u[(size_t)k * (size_t)nd + (size_t)s] = v;
            u[(size_t)(NW + k) * (size_t)nd + (size_t)s] = 3.0 * v;
        }
    u[(size_t)(2 * NW) * (size_t)nd + (size_t)mesh_sdof(me, me->fine_first + ns / 2, 1)] = 1.0;
    if (band_solve(m->k1f, u, 2 * NW + 1)) return 4;
    for (i = 0; i < ns; i++)                  /* max|g|: the middle column */
        gmax = fmax(gmax, fabs(u[(size_t)(2 * NW) * (size_t)nd + (size_t)mesh_sdof(me, me->fine_first + i, 1)]));
    for (k = 0; k < NW; k++)                  /* G w, packed on the fine zone */
        for (i = 0; i < ns; i++) {
            int s = mesh_sdof(me, me->fine_first + i, 1);
            u[(size_t)k * (size_t)nd + (size_t)i] = u[(size_t)k * (size_t)nd + (size_t)s];
            u[(size_t)(NW + k) * (size_t)nd + (size_t)i] = u[(size_t)(NW + k) * (size_t)nd + (size_t)s] / 3.0;
        }
    if (argc == 4) {
        ref = malloc((size_t)ns * NW * sizeof(double));
        if (!ref || !(f = fopen(argv[3], "rb")) ||
            fread(ref, sizeof(double), (size_t)ns * NW, f) != (size_t)ns * NW) {
            fprintf(stderr, "gprobe: %s: not %d products of %d nodes\n", argv[3], NW, ns);
            return 3;
        }
        fclose(f);
    }
    if (!(f = fopen(argv[2], "wb"))) {
        fprintf(stderr, "gprobe: cannot write %s\n", argv[2]);
        return 3;
    }
    printf("# gprobe: ns %d, ndof %d, max|g| %.6e, tol %.3g\n", ns, nd, gmax, tol);
    printf("# load |G(3w)/3-Gw|/(tol max|g| |w|)%s\n", ref ? " |Gw-Gw_ref|/|Gw|" : "");
    for (k = 0; k < NW; k++) {
        const double *y = u + (size_t)k * (size_t)nd, *y3 = u + (size_t)(NW + k) * (size_t)nd;
        double w2 = 0, e3 = 0, y2 = 0, er = 0;
        for (i = 0; i < ns; i++) {
            w2 += w[(size_t)k * (size_t)ns + (size_t)i] * w[(size_t)k * (size_t)ns + (size_t)i];
            e3 += (y3[i] - y[i]) * (y3[i] - y[i]);
            y2 += y[i] * y[i];
            if (ref) er += (y[i] - ref[(size_t)k * (size_t)ns + (size_t)i]) * (y[i] - ref[(size_t)k * (size_t)ns + (size_t)i]);
        }
        bad |= fwrite(y, sizeof(double), (size_t)ns, f) != (size_t)ns;
        printf("%d %.3e", k, sqrt(e3) / (tol * gmax * sqrt(w2)));
        if (ref) printf(" %.3e", sqrt(er / y2));
        printf("\n");
    }
    bad |= fclose(f) != 0;
    free(u);
    free(w);
    free(ref);
    model_free(m);
    free(d);
    return bad ? 3 : 0;
}
