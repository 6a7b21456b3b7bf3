/* model.c -- scene parameters, mesh sizing and K1 (see model.h). */
#include "model.h"
#include "elem.h"
#include "mem.h"
#include "model_deck.h"
#include "accuracy.h"
#include "hodlr.h"
#include "gtoe.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

double model_halfwidth(double f, double r, double estar, double dgamma)
{
    double ac, lo, hi;
    int it;
    if (dgamma <= 0) return f > 0 ? sqrt(4 * r * f / (M_PI * estar)) : 0.0;
    /* 2D JKR: F(a) = pi E* a^2/(4R) - sqrt(2 pi E* dgamma a), rising for a > ac */
    ac = cbrt(2 * r * r * dgamma / (M_PI * estar));
    lo = ac;
    hi = ac;
    while (M_PI * estar * hi * hi / (4 * r) - sqrt(2 * M_PI * estar * dgamma * hi) < f)
        hi *= 2;
    for (it = 0; it < 200 && hi - lo > 1e-12 * hi; it++) {
        double a = 0.5 * (lo + hi);
        if (M_PI * estar * a * a / (4 * r) - sqrt(2 * M_PI * estar * dgamma * a) < f)
            lo = a;
        else
            hi = a;
    }
    return hi;
}

/* Default fine element size: a fraction of the contact without adhesion;
 * with adhesion also at most eps/3 and a fifth (sliding; static: a half)
 * of the cohesive zone at the modulus its edges see, the fractions scaled
 * by the accuracy target (accuracy.h; the mesh study that sets them:
 * doc/verification-accuracy.md). */
static double model_auto_h(const model_t *m, const deck_t *d)
{
    double zone = 0.0;
    if (m->adhesion) {
        double de[DECK_MAXLIST], tau[DECK_MAXLIST], v = d->sliding ? d->v_hat : 0.0;
        int k, narm = d->e0_einf < 1 ? (d->nprony > 0 ? d->nprony : 1) : 0;
        for (k = 0; k < narm; k++) {
            de[k] = (1 / d->e0_einf - 1) * (d->nprony > 0 ? d->prony_w[k] : 1.0);
            tau[k] = d->nprony > 0 ? d->prony_tau[k] : 1.0;
        }
        zone = accuracy_zone(d->mu_t, m->r, v, narm, de, tau);
    }
    return accuracy_h(d->rtol, m->a_est, m->adhesion, zone,
                      d->sliding ? ACCURACY_ZONE_SLIDING : ACCURACY_ZONE_STATIC);
}

double model_h_auto(const model_t *m)
{
    return m->h_auto;
}

/* The scene's scalars and the mesh sizes (no allocation). */
static void model_setup(model_t *m, const deck_t *d)
{
    double reach = 0.0;
    m->nu = d->nu;
    m->e0 = 1 - d->nu * d->nu;
    m->einf = m->e0 / d->e0_einf;
    m->r = d->r;
    m->adhesion = d->adhesion;
    m->bbar = d->bbar;
    if (m->adhesion) {
        m->dgamma = pow(d->mu_t, 1.5) / sqrt(d->r);   /* doc/theory.md sec. 1 */
        m->sigma_max = 16 * m->dgamma / (9 * sqrt(3.0));
        m->cutoff = d->cutoff > 0 ? d->cutoff : 10.0;
        m->tail = !(d->cutoff > 0);
        reach = sqrt(2 * m->r * m->cutoff);
    }
    if (d->load)
        m->a_est = model_halfwidth(d->fn_hat * m->r, m->r, 1.0, m->dgamma);
    else if (d->approach)
        m->a_est = fmax(sqrt(2 * m->r * fmax(d->dmax, 0.0)),
                        model_halfwidth(0, m->r, 1.0, m->dgamma));
    else
        m->a_est = fmax(sqrt(2 * m->r * fmax(d->delta_fix, 0.0)),
                        model_halfwidth(0, m->r, 1.0, m->dgamma));
    if (!(m->a_est > 0)) m->a_est = sqrt(2 * m->r);
    if (d->sliding) {
        /* run-in: at least one stroke, three relaxation lengths V tau_k
         * Einf/E0 (at least a contact half-width) if that fits within 12
         * of them */
        double tmax = 1.0, relax_len;
        int k;
        for (k = 0; k < d->nprony; k++) tmax = fmax(tmax, d->prony_tau[k]);
        relax_len = d->e0_einf < 1 ? d->v_hat * tmax / d->e0_einf : 0.0;
        m->relax_len = relax_len;
        /* STEADY: the travel after steady sliding is found, 0 by default */
        m->runin = d->runin > 0 || d->runin_mode == DECK_RUNIN_STEADY ? fmax(d->stroke, d->runin)
                                : fmax(d->stroke, fmin(fmax(m->a_est, 3 * relax_len),
                                                       12 * m->a_est));
        m->track_len = m->runin;
    }
    m->track = 0.5 * m->track_len;
    m->h_auto = model_auto_h(m, d);
    m->mesh_h = d->h > 0 ? d->h : m->h_auto;
    m->mesh_growth = d->growth > 0 ? d->growth : accuracy_growth(d->rtol);
    /* beyond the contact: the LJ reach, and never less than 2 a (a graded
     * zone close ahead of the contact gives a spurious tangential force,
     * doc/verification.md sec. 6) */
    m->mesh_fine = d->fine > 0 ? d->fine : 1.5 * m->a_est + fmax(reach, 2 * m->a_est) + m->track;
    /* depth: 20 contact half-widths, and 6 relaxation lengths V T when
     * sliding (the creep term reaches V T ahead; a shallower layer cuts it
     * off, doc/theory.md sec. 3) */
    m->mesh_depth = d->depth > 0 ? d->depth : fmax(20 * m->a_est, 6 * m->relax_len);
    m->mesh_width = d->width > 0 ? d->width : 2 * (m->mesh_fine + m->mesh_depth);
}

/* The mesh of the sizes model_setup chose (NULL if they do not make one). */
static mesh_t *model_lay_mesh(const model_t *m, const deck_t *d)
{
    (void)d;
    return mesh_alloc(-m->mesh_fine, m->mesh_fine, m->mesh_h, m->mesh_width,
                      m->mesh_depth, m->mesh_growth);
}

double model_dstep_auto(double h)
{
    return fmin(0.05, h / 2);
}

/* "auto" where the deck left the field 0, "set" where it gave a value */
static const char *model_how(double given)
{
    return given > 0 ? "set" : "auto";
}

int model_g_compressed(const deck_t *d, int ns);

int model_nrhs(int ndof, int compressed)
{
    return (int)fmin(MODEL_NRHS_MAX, fmax(compressed ? 16.0 : 4.0, 32.0 * 1048576.0 / (double)ndof));
}

/* The compressed build's bytes beside K1's band, by phase, for ns
 * fine-zone nodes and nd unknowns with the first batch's solves nbatch
 * wide (the others model_nrhs).  The nested scaffold's batch
 * (gtoe_hbs_need) and the peeled scaffold (its fallback: a level's blocks
 * of rank 32 or so, 128-node leaves, with the work and the peeling's two
 * batches) come before any segment; the segments (about six of ns/2 nodes,
 * three blocks each, rank 64 at most) are made beside either scaffold and
 * the two rounds of products at their widest sketch (the work freed), or,
 * where a segment is built from solves, beside the work and those
 * rounds. */
static double model_build_bytes(double ns, double nd, int nbatch)
{
    const double work = 8.0 * nd * model_nrhs((int)nd, 1);
    const double scaffold = 8.0 * ns * (32 * ceil(log2(ns / 128.0)) + 128);
    const double rounds = 2 * 8.0 * ns * (3 * 128 + 2), segs = 8.0 * 6 * 3 * 2 * 64 * (0.5 * ns);
    double form, nested = gtoe_hbs_need((int)ns, 8.0 * nd * nbatch, &form);
    return fmax(fmax(nested, work + 2 * 8.0 * ns * 128 + scaffold),
                segs + rounds + fmax(fmax(scaffold, form), work));
}

int model_nrhs_batch(int ns, int ndof)
{
    const int w0 = model_nrhs(ndof, 1);
    const double room = model_build_bytes(ns, ndof, w0);
    int w = w0;
    while (w < MODEL_NRHS_BATCH && model_build_bytes(ns, ndof, w + 1) <= room) w++;
    return w;
}

/* The memory a run of deck d on mesh me needs, about, in bytes, and
 * whether G is compressed (model_g_compressed).  Dense: the band of K1
 * (twice on the FULL path: K1 and its factor; the SURFACE path factors
 * it in place), G in double and single precision and, at
 * worst, a dense tangent on every fine-zone node.  Compressed: the band
 * once (factored in place), the build's largest phase
 * (model_build_bytes), and the window's factor (its LU and G on it, or
 * from 1024 nodes on the HODLR factor, linear in the window), for a
 * window 1.2 times the contact's estimated width with the cutoff's
 * reach. */
static double model_need_mesh(const model_t *m, const mesh_t *me, const deck_t *d, int *compressed)
{
    const double ns = (double)(me->fine_last - me->fine_first + 1), nd = (double)me->ndof;
    double win;
    *compressed = model_g_compressed(d, (int)ns);
    if (!*compressed)
        return (d->solver == DECK_FULL ? 16.0 : 8.0) * (me->kd + 1.0) * nd + 20.0 * ns * ns;
    win = fmin(ns, 2.4 * (m->a_est + m->cutoff) / me->h + 128.0);
    return 8.0 * (me->kd + 1.0) * nd +
           model_build_bytes(ns, nd, model_nrhs_batch((int)ns, me->ndof)) +
           hodlr_window_bytes((int)win) + 8.0 * 64 * ns;
}

/* The deck's word w of field name of card (the schema's), "?" if none. */
static const char *model_word(const char *card, const char *name, int w)
{
    int n, k;
    const deck_field *f = deck_fields(&n);
    for (k = 0; k < n; k++)
        if (!strcmp(f[k].card, card) && !strcmp(f[k].name, name) && f[k].words && w >= 0 &&
            w < f[k].nwords)
            return f[k].words[w];
    return "?";
}

void model_echo_auto(const deck_t *d, FILE *out)
{
    model_t m;
    mesh_t *me;
    double h, fine, width, depth;
    memset(&m, 0, sizeof m);
    model_setup(&m, d);
    me = 2 * m.mesh_fine < m.mesh_width ? model_lay_mesh(&m, d) : NULL;
    if (!me) return;                /* the run itself names the MESH error */
    h = me->h;
    fine = 0.5 * (me->x[me->fine_last] - me->x[me->fine_first]);
    width = me->x[me->nnx - 1] - me->x[0];
    depth = -me->y[0];
    fprintf(out, "$ What this deck runs with (comments; the code's choice where a field is 0):\n");
    fprintf(out, "$   MESH      H/EPS %.6g (%s), WIDTH/EPS %.6g (%s), DEPTH/EPS %.6g (%s), "
            "GROWTH %.6g (%s), FINE/EPS %.6g (%s; half-width)\n", h, model_how(d->h), width,
            model_how(d->width), depth, model_how(d->depth), m.mesh_growth,
            model_how(d->growth), fine, model_how(d->fine));
    fprintf(out, "$             %d x %d nodes, %d unknowns, half-bandwidth %d\n", me->nnx, me->nny,
            me->ndof, me->kd);
    if (d->solver != DECK_FULL) {
        int compressed;
        (void)model_need_mesh(&m, me, d, &compressed);
        fprintf(out, "$   SOLVER    G %s (PRODUCT %s; MEMORY below counts it so)\n",
                compressed ? "compressed" : "dense", model_word("SOLVER", "PRODUCT", d->product));
    }
    if (d->adhesion)
        fprintf(out, "$   ADHESION  CUTOFF/EPS %.6g (%s)\n", m.cutoff, model_how(d->cutoff));
    if (d->approach)
        fprintf(out, "$   APPROACH  DSTEP/EPS %.6g (%s)\n",
                d->dstep > 0 ? d->dstep : model_dstep_auto(h), model_how(d->dstep));
    if (d->sliding) {
        fprintf(out, "$   SLIDING   DSTEP/EPS %.6g (%s), WTOL %.6g (%s); relaxation length %.6g eps\n",
                d->sstep > 0 ? d->sstep : accuracy_dstep(d->rtol, h, m.relax_len * (d->e0_einf < 1)),
                model_how(d->sstep), d->wtol > 0 ? d->wtol : accuracy_wtol(d->rtol),
                model_how(d->wtol), m.relax_len);
        if (d->runin_mode == DECK_RUNIN_STEADY)
            fprintf(out, "$   RUNIN     STEADY: steady sliding found directly, then "
                    "TRAVEL/EPS %.6g of travel (track %.6g)\n", d->runin, m.runin);
        else
            fprintf(out, "$   RUNIN     TRAVEL/EPS %.6g (%s: at most; %s)\n", m.runin,
                    model_how(d->runin), d->runin_mode == DECK_RUNIN_FULL ? "FULL: all of it"
                                                                          : "AUTO: until steady");
    }
    mesh_free(me);
}

int model_g_compressed(const deck_t *d, int ns)
{
    if (d->solver == DECK_FULL || d->product == DECK_PROD_DENSE || d->product == DECK_PROD_FFT ||
        !(d->epsrel > 0) || (d->sliding && d->runin_mode == DECK_RUNIN_STEADY))
        return 0;
    return d->product == DECK_PROD_COMPRESSED || ns >= MODEL_G_AUTO_NS;
}

/* The memory the scene of d needs at most, bytes, 0 when its mesh cannot
 * be laid out; its sizes into m (the mesh itself is cheap to lay out). */
static double model_need(const deck_t *d, model_t *m)
{
    mesh_t *me;
    double need;
    int compressed;
    memset(m, 0, sizeof *m);
    model_setup(m, d);
    if (!(2 * m->mesh_fine < m->mesh_width)) return 0;
    me = model_lay_mesh(m, d);
    if (!me) return 0;
    need = model_need_mesh(m, me, d, &compressed);
    mesh_free(me);
    return need;
}

double model_memory(const deck_t *d)
{
    model_t m;
    return model_need(d, &m);
}

/* What a deck of d's kind can change to need less memory, into buf. */
static void model_memory_advice(const deck_t *d, const model_t *m, char *buf, size_t n)
{
    char h[96];
    snprintf(h, sizeof h, "a coarser MESH H/EPS (now %g eps%s)", m->mesh_h,
             d->h > 0 ? "" : ", the automatic size");
    if (d->sliding)
        snprintf(buf, n, "%s, or a shorter track: the fine zone holds the contact, the LJ "
                 "reach and the track, %g eps here, the run-in's travel (RUNIN TRAVEL/EPS; "
                 "automatic, it grows with the relaxation length V_HAT tau Einf/E0) and at "
                 "least the stroke (SLIDING STROKE/EPS)", h, m->track_len);
    else if (d->approach)
        snprintf(buf, n, "%s, or a smaller APPROACH DMAX/EPS: the fine zone holds the "
                 "contact at the deepest approach and the LJ reach", h);
    else
        snprintf(buf, n, "%s, or a smaller MESH FINE/EPS: the fine zone holds the contact "
                 "at this LOAD and the LJ reach (a static deck has no track)", h);
}

void model_echo_memory(const deck_t *d, FILE *out)
{
    char from[64], a[32], b[32];
    int fixed;
    double need = model_memory(d), cap = mem_ceiling(from, sizeof from, &fixed);
    if (need <= 0) return;
    mem_size(need, a, sizeof a);
    mem_size(cap, b, sizeof b);
    if (need <= cap && !fixed)           /* MemAvailable moves: no number */
        fprintf(out, "$   MEMORY    about %s at most: fits in the memory available (%s)\n",
                a, from);
    else
        fprintf(out, "$   MEMORY    about %s at most: %s the %s this run may use (%s)%s\n", a,
                need <= cap ? "fits in" : "DOES NOT FIT in", b, from,
                need <= cap ? "" : ": recip refuses to run it");
}

int model_check(const deck_t *d, FILE *err)
{
    model_t m;
    double need = model_need(d, &m), cap;
    char from[64], advice[512], a[32], b[32];
    int fixed;
    if (!(2 * m.mesh_fine < m.mesh_width)) {
        fprintf(err, "%s: MESH: the fine zone is %g eps wide (the contact, the "
                     "LJ reach and the track), WIDTH/EPS is %g; expected WIDTH/EPS "
                     "> %g or a smaller FINE/EPS\n", d->path, 2 * m.mesh_fine, m.mesh_width,
                2 * m.mesh_fine);
        return 1;
    }
    if (need <= 0) return 0;        /* model_alloc names the MESH error */
    cap = mem_ceiling(from, sizeof from, &fixed);
    if (need > cap) {
        model_memory_advice(d, &m, advice, sizeof advice);
        mem_size(need, a, sizeof a);
        mem_size(cap, b, sizeof b);
        fprintf(err, "%s: MESH: about %s would be needed (element size %g eps over a fine "
                     "zone %g eps wide), more than the %s this run may use (%s%s): use %s\n",
                d->path, a, m.mesh_h, 2 * m.mesh_fine, b, from,
                strcmp(from, "RECIP_MEM_MAX") ? "; RECIP_MEM_MAX overrides it" : "", advice);
        return 1;
    }
    return 0;
}

model_t *model_alloc(const deck_t *d, FILE *log, FILE *err)
{
    model_t *m = calloc(1, sizeof *m);
    if (!m) return NULL;
    model_setup(m, d);
    m->mesh = model_lay_mesh(m, d);
    if (!m->mesh) {
        fprintf(err, "%s: MESH: cannot build a mesh with H/EPS = %g, "
                     "WIDTH/EPS = %g, DEPTH/EPS = %g, FINE/EPS = %g, GROWTH = %g; "
                     "expected 0 < 2*FINE < WIDTH\n", d->path, m->mesh_h,
                m->mesh_width, m->mesh_depth, m->mesh_fine, m->mesh_growth);
        return model_free(m);
    }
    if (log) mesh_print(m->mesh, log);
    m->k1 = band_alloc(m->mesh->ndof, m->mesh->kd, 0);
    if (!m->k1 || elem_assemble(m->mesh, m->nu, m->bbar, m->k1)) {
        fprintf(err, "%s: MESH: cannot assemble the stiffness (out of memory "
                     "or an inverted element)\n", d->path);
        return model_free(m);
    }
    return m;
}

model_t *model_free(model_t *m)
{
    if (!m) return NULL;
    mesh_free(m->mesh);
    band_free(m->k1);
    if (m->k1f != m->k1) band_free(m->k1f);
    free(m);
    return NULL;
}

/* m->k1f factored (a copy of K1, or K1 itself): its INFO, with msg. */
static int model_factor_here(model_t *m, char *msg)
{
    int info;
    const mesh_t *me = m->mesh;
    info = band_factor(m->k1f);
    if (info > 0) {
        int node = (info - 1) / 2, i, j;
        i = me->ycol ? node / me->nny : node % me->nnx;
        j = me->ycol ? node % me->nny : node / me->nnx;
        snprintf(msg, MODEL_MSG, "dpbtrf: K1 is not positive definite at node %d "
                 "(x = %g, y = %g), direction %c (INFO = %d)",
                 node, me->x[i], me->y[j], (info - 1) % 2 ? 'y' : 'x', info);
        if (m->k1f == m->k1) m->k1 = NULL;
        m->k1f = band_free(m->k1f);
    }
    return info;
}

int model_factor(model_t *m, char *msg)
{
    if (m->k1f) return 0;
    if (m->k1 && m->factor_in_place) {
        m->k1f = m->k1;
        return model_factor_here(m, msg);
    }
    if (!m->k1) {
        snprintf(msg, MODEL_MSG, "K1's factor was released (the compressed G needs it no more)");
        return -1;
    }
    m->k1f = band_alloc(m->k1->n, m->k1->kd, 0);
    if (!m->k1f) {
        snprintf(msg, MODEL_MSG, "out of memory for the factor of K1 (%d unknowns)", m->k1->n);
        return -1;
    }
    memcpy(m->k1f->ab, m->k1->ab, (size_t)m->k1->ldab * (size_t)m->k1->n * sizeof(double));
    return model_factor_here(m, msg);
}

void model_release(model_t *m)
{
    if (m->k1 == m->k1f) m->k1 = NULL;
    m->k1f = band_free(m->k1f);
}
