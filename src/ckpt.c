/* ckpt.c -- the checkpoint of a sliding run (see ckpt.h). */
#include "ckpt.h"

#include "hash.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* Format 1 (magic "RECIPCK") named no build; format 2 wrote the sliding's
 * bookkeeping as one raw struct; format 3 writes every field by name;
 * format 4 adds the cycle map's memory (its books, q and the packed state
 * at the cycle's start, Anderson's pairs); format 5 the legs' step
 * control (ADAPT); format 6 the first cycle's W_hat (CYCLE CHECK MESH);
 * format 7 the run's NCYCLES in the header (left out of the deck's hash)
 * and whether the cycle map's memory follows; format 8 the window
 * factor's iteration books (newton_state_save); format 9 whether that
 * factor is a HODLR one, and then its data instead of the LU. */
static const char ckpt_magic[8] = { 'R', 'E', 'C', 'I', 'P', 'C', 'K', 'V' };
static const char ckpt_magic1[8] = "RECIPCK";

/* A run of blocks, each written or read whole; bad sticks at the first
 * failure, after which nothing is done. */
typedef struct {
    FILE *f;
    int save;
    int bad;
} ckpt_file;

/* Write or read the n bytes at p. */
static void ck_io(ckpt_file *c, void *p, size_t n)
{
    if (c->bad || n == 0) return;
    if (c->save) c->bad |= fwrite(p, 1, n, c->f) != n;
    else c->bad |= fread(p, 1, n, c->f) != n;
}

#define CK(c, x) ck_io((c), &(x), sizeof (x))

/* FNV-1a hash of the expanded deck: a checkpoint belongs to one deck.
 * MAXIT, NCUT and ETA steer the solver, not the equations: a run that
 * stopped on a failed step may go on with more iterations or cuts.
 * NCYCLES only says when to stop (the header holds it): a run may go on
 * to more cycles. */
static unsigned long long ckpt_deck_hash(const deck_t *d)
{
    deck_t e = *d;
    e.path[0] = '\0';
    e.maxit = 1;
    e.ncut = 0;
    e.eta = 0.5;
    e.ncycles = 0;
    return deck_hash(&e, HASH_FNV0);
}

/* This build's version, NUL-padded to CKPT_VLEN. */
static void ckpt_version(char ver[CKPT_VLEN])
{
    memset(ver, 0, CKPT_VLEN);
    snprintf(ver, CKPT_VLEN, "%s", RECIP_VERSION);
}

/* Write the header of d's checkpoint. */
static void ckpt_head_write(ckpt_file *c, const deck_t *d)
{
    char magic[8], ver[CKPT_VLEN];
    unsigned int fmt = CKPT_FORMAT;
    unsigned long long hash = ckpt_deck_hash(d);
    int ncycles = d->ncycles;
    memcpy(magic, ckpt_magic, sizeof magic);
    ckpt_version(ver);
    CK(c, magic);
    CK(c, fmt);
    ck_io(c, ver, CKPT_VLEN);
    CK(c, hash);
    CK(c, ncycles);
}

/* Read and judge the header of a checkpoint of deck d, of a finished
 * run's end when end.  0 when it may be resumed (*forced set when only
 * RECIP_RESTART_FORCE let another build's through, its version then in
 * ver), else 1 with what is wrong in why ("the checkpoint PATH " goes
 * before it). */
static int ckpt_head_read(ckpt_file *c, const deck_t *d, int end, char *why, size_t n,
                          int *forced, char ver[CKPT_VLEN])
{
    char magic[8], mine[CKPT_VLEN];
    unsigned int fmt = 0;
    unsigned long long h = 0;
    int ncycles = 0;
    const char *force = getenv("RECIP_RESTART_FORCE");
    ckpt_version(mine);
    *forced = 0;
    CK(c, magic);
    if (!c->bad && !memcmp(magic, ckpt_magic1, sizeof magic)) {
        snprintf(why, n, "was written by an older build of recip (checkpoint format 1, "
                 "which names no build); this is recip %s (format %u), which cannot "
                 "resume it: the run must start afresh (run it without --restart)",
                 mine, CKPT_FORMAT);
        return 1;
    }
    if (!c->bad && memcmp(magic, ckpt_magic, sizeof magic)) {
        snprintf(why, n, "is not a recip checkpoint (damaged?)");
        return 1;
    }
    CK(c, fmt);
    ck_io(c, ver, CKPT_VLEN);
    CK(c, h);
    if (fmt == CKPT_FORMAT) CK(c, ncycles);
    if (c->bad) {
        snprintf(why, n, "is damaged (shorter than its header)");
        return 1;
    }
    ver[CKPT_VLEN - 1] = '\0';
    if (fmt != CKPT_FORMAT) {
        snprintf(why, n, "was written by recip %.63s in checkpoint format %u; this is "
                 "recip %s (format %u), which cannot read it: the run must start "
                 "afresh (run it without --restart)", ver, fmt, mine, CKPT_FORMAT);
        return 1;
    }
    if (strcmp(ver, mine)) {
        if (!force || strcmp(force, "1")) {
            snprintf(why, n, "was written by recip %.63s; this is recip %s: the run "
                     "must start afresh (run it without --restart), or, to go on with "
                     "this build, set RECIP_RESTART_FORCE=1 (the same checkpoint format "
                     "%u; the tables may then differ from an uninterrupted run's in the "
                     "last digits)", ver, mine, CKPT_FORMAT);
            return 1;
        }
        *forced = 1;
    }
    if (h != ckpt_deck_hash(d)) {
        snprintf(why, n, "does not belong to this deck (another deck's, or damaged; a "
                 "restart may change SLIDING NCYCLES and SOLVER MAXIT, NCUT, ETA only)");
        return 1;
    }
    if (end && d->ncycles <= ncycles) {
        snprintf(why, n, "holds the end of a run that finished its SLIDING NCYCLES %d: "
                 "--restart goes on from it only with a larger NCYCLES (this deck asks "
                 "for %d)", ncycles, d->ncycles);
        return 1;
    }
    if (d->ncycles < ncycles) {
        snprintf(why, n, "is of a run with SLIDING NCYCLES %d: a restart may ask for more "
                 "cycles, not fewer (this deck asks for %d)", ncycles, d->ncycles);
        return 1;
    }
    return 0;
}

/* The checkpoint to resume in dir: DIR/checkpoint, or without one
 * DIR/checkpoint.end (*end set), opened (NULL if neither opens, errno
 * then DIR/checkpoint's); its path in path (n chars). */
static FILE *ckpt_open(const char *dir, char *path, size_t n, int *end)
{
    FILE *f;
    int e;
    *end = 0;
    snprintf(path, n, "%s/%s", dir, CKPT_NAME);
    if ((f = fopen(path, "rb"))) return f;
    e = errno;
    snprintf(path, n, "%s/%s", dir, CKPT_END);
    if ((f = fopen(path, "rb"))) {
        *end = 1;
        return f;
    }
    snprintf(path, n, "%s/%s", dir, CKPT_NAME);
    errno = e;
    return NULL;
}

int ckpt_check(const deck_t *d, const char *dir, char *msg)
{
    char path[4200], why[600], ver[CKPT_VLEN];
    ckpt_file c = { NULL, 0, 0 };
    int forced, bad, end;
    if (!(c.f = ckpt_open(dir, path, sizeof path, &end))) {
        snprintf(msg, CKPT_MSG, "no checkpoint %s (%s): nothing to resume; run "
                 "without --restart to start afresh", path, strerror(errno));
        return 1;
    }
    bad = ckpt_head_read(&c, d, end, why, sizeof why, &forced, ver);
    fclose(c.f);
    if (bad) snprintf(msg, CKPT_MSG, "%sthe checkpoint %s %s", end ? "no checkpoint of "
                      "an unfinished run to resume; " : "", path, why);
    return bad;
}

/* The bytes of a table being written (its temporary file), or on load
 * their replay into the new temporary file. */
static void ck_table(ckpt_file *c, out_t *o)
{
    long n = 0;
    char buf[65536];
    if (c->save) {
        FILE *in;
        fflush(o->f);
        n = ftell(o->f);
        CK(c, n);
        if (!(in = fopen(o->tmp, "r"))) { c->bad = 1; return; }
        while (n > 0 && !c->bad) {
            size_t k = fread(buf, 1, n > (long)sizeof buf ? sizeof buf : (size_t)n, in);
            if (k == 0) { c->bad = 1; break; }
            ck_io(c, buf, k);
            n -= (long)k;
        }
        fclose(in);
    } else {
        CK(c, n);
        while (n > 0 && !c->bad) {
            size_t k = n > (long)sizeof buf ? sizeof buf : (size_t)n;
            ck_io(c, buf, k);
            if (!c->bad) c->bad |= fwrite(buf, 1, k, o->f) != k;
            n -= (long)k;
        }
    }
}

/* The sliding's bookkeeping, field by field. */
static void ck_books(ckpt_file *c, slide_books *b)
{
    CK(c, b->phase);
    CK(c, b->t);
    CK(c, b->travel);
    CK(c, b->runin_steps);
    CK(c, b->steady);
    CK(c, b->ft_steady);
    CK(c, b->len0);
    CK(c, b->cycle);
    CK(c, b->leg);
    CK(c, b->leg_step);
    CK(c, b->dir);
    CK(c, b->c_cycle);
    CK(c, b->c_leg);
    CK(c, b->t_reversal);
    CK(c, b->work_cycle0);
    CK(c, b->bulk_cycle0);
    CK(c, b->w_hat);
    CK(c, b->w_bulk);
    CK(c, b->w_prev);
    CK(c, b->w_first);
    CK(c, b->l0_first);
    CK(c, b->w_change);
    CK(c, b->cycles_done);
    CK(c, b->periodic);
    CK(c, b->state_change);
    CK(c, b->resid_norm);
    CK(c, b->resid_prev);
    CK(c, b->resid_max);
    CK(c, b->acc_used);
    CK(c, b->acc_starts);
    CK(c, b->acc_fails);
    CK(c, b->acc_restarts);
    CK(c, b->acc_capped);
    CK(c, b->leg_x);
    CK(c, b->step_level);
    CK(c, b->steps_good);
    CK(c, b->level_min);
    CK(c, b->level_max);
    CK(c, b->rejects);
    CK(c, b->defect_sum);
    CK(c, b->defect);
    CK(c, b->w_check);
    CK(c, b->wb_check);
    CK(c, b->w_check2);
    CK(c, b->l0_check);
    CK(c, b->dstep);
    CK(c, b->refines);
    CK(c, b->level_cycles);
    CK(c, b->refine_stopped);
    CK(c, b->cycles_settled);
}

/* The cycle map's memory: q and the packed state at the cycle's start,
 * Anderson's pairs; has_q, has_acc say which of them the file holds (a
 * run of NCYCLES 0 has none: read into one with cycles, the map's memory
 * stays as it is at rest). */
static void ck_cycle_map(ckpt_file *c, cycle_map *cm, long has_q, long has_acc)
{
    if (cm->q0 && has_q) ck_io(c, cm->q0, (size_t)cm->nx * sizeof(double));
    if (cm->x0 && has_acc) ck_io(c, cm->x0, (size_t)cm->nfull * sizeof(double));
    if (cm->acc && has_acc && !c->bad)
        c->bad |= c->save ? accel_save(cm->acc, c->f) : accel_restore(cm->acc, c->f);
}

/* The energy books, the counters and the predictor ([nh] unknowns). */
static void ck_books_of_steps(ckpt_file *c, run_state *st, size_t nh)
{
    CK(c, st->ft_prime);
    CK(c, st->diss);
    CK(c, st->work_ft);
    CK(c, st->work_bulk);
    CK(c, st->steps);
    CK(c, st->cuts);
    CK(c, st->pred.have);
    CK(c, st->pred.delta);
    CK(c, st->pred.dc);
    ck_io(c, st->pred.u, nh * sizeof(double));
}

/* The solution and the history's state (visco_state_save's layout). */
static void ck_solution(ckpt_file *c, run_state *st)
{
    sol_t *s = st->s;
    visco_t *v = st->vis;
    size_t ns = (size_t)s->ns, nx = (size_t)visco_state_len(v);
    double *x;
    ck_io(c, s->uy, ns * sizeof(double));
    ck_io(c, s->g, ns * sizeof(double));
    ck_io(c, s->p, ns * sizeof(double));
    if (s->u) ck_io(c, s->u, (size_t)st->ndof * sizeof(double));
    CK(c, s->c);
    CK(c, s->delta);
    CK(c, s->fn);
    CK(c, s->fn_tail);
    CK(c, s->iters);
    if (nx == 0 || c->bad) return;
    if (!(x = malloc(nx * sizeof(double)))) {
        c->bad = 1;
        return;
    }
    if (c->save) visco_state_save(v, x);
    ck_io(c, x, nx * sizeof(double));
    if (!c->save && !c->bad) visco_state_restore(v, x);
    free(x);
}

/* The run-in's ring buffers and the snapshots. */
static void ck_memory(ckpt_file *c, run_state *st)
{
    size_t ns = (size_t)st->s->ns;
    int k;
    ck_io(c, st->ring_ft, (size_t)st->nring * sizeof(double));
    ck_io(c, st->ring_len, (size_t)st->nring * sizeof(double));
    for (k = 0; k < st->nsnap; k++) {
        run_snap *sn = &st->snap[k];
        CK(c, sn->taken);
        CK(c, sn->t);
        CK(c, sn->c);
        CK(c, sn->x);
        ck_io(c, sn->p, ns * sizeof(double));
    }
}

/* Everything after the header.  On load: 1 when the dimensions are not
 * this scene's (another deck's checkpoint) or a read fails. */
static int ck_body(ckpt_file *c, run_state *st)
{
    size_t nh = (size_t)visco_n(st->vis);
    long dims[7], mine[7];
    mine[0] = st->s->ns;
    mine[1] = visco_n(st->vis);
    mine[2] = visco_narm(st->vis);
    mine[3] = st->nring;
    mine[4] = st->nsnap;
    mine[5] = st->cmap.q0 != NULL;
    mine[6] = st->cmap.acc != NULL;
    memcpy(dims, mine, sizeof dims);
    CK(c, dims);
    /* the map's memory may be missing from the file (NCYCLES 0), not here */
    if (!c->save && (memcmp(dims, mine, 5 * sizeof dims[0]) || dims[5] > mine[5] ||
                     dims[6] > mine[6]))
        return 1;
    ck_books(c, &st->sl);
    ck_books_of_steps(c, st, nh);
    ck_solution(c, st);
    ck_memory(c, st);
    ck_cycle_map(c, &st->cmap, dims[5], dims[6]);
    if (!c->bad)
        c->bad |= c->save ? newton_state_save(st->solver, c->f)
                          : newton_state_restore(st->solver, c->f);
    ck_table(c, &st->hist);
    ck_table(c, &st->cycles);
    return c->bad;
}

int ckpt_save(run_state *st, const deck_t *d, const char *dir, const char *name, char *msg)
{
    ckpt_file c = { NULL, 1, 0 };
    out_t o;
    if (out_open(&o, dir, name)) {
        snprintf(msg, CKPT_MSG, "cannot write the checkpoint: %s", out_error());
        return -1;
    }
    c.f = o.f;
    errno = 0;
    ckpt_head_write(&c, d);
    /* on the disk before its name: a node that goes down after the rename
     * leaves this checkpoint or the one before, whole */
    if (c.bad || ck_body(&c, st) || fflush(o.f) || fsync(fileno(o.f))) {
        int e = errno ? errno : EIO;
        out_abort(&o);
        snprintf(msg, CKPT_MSG, "cannot write the checkpoint %s: %s", o.dst, strerror(e));
        return -1;
    }
    if (out_close(&o)) {
        snprintf(msg, CKPT_MSG, "cannot write the checkpoint: %s", out_error());
        return -1;
    }
    return 0;
}

int ckpt_load(run_state *st, const deck_t *d, const char *dir, char *msg)
{
    char path[4200], why[600], ver[CKPT_VLEN];
    ckpt_file c = { NULL, 0, 0 };
    int forced = 0, bad, end;
    msg[0] = '\0';
    if (!(c.f = ckpt_open(dir, path, sizeof path, &end))) {
        snprintf(msg, CKPT_MSG, "no checkpoint %s", path);
        return 1;
    }
    bad = ckpt_head_read(&c, d, end, why, sizeof why, &forced, ver) || ck_body(&c, st);
    fclose(c.f);
    if (bad)
        snprintf(msg, CKPT_MSG, "the checkpoint does not belong to this deck or is "
                 "damaged: %s", path);
    else if (forced)
        snprintf(msg, CKPT_MSG, "warning: resuming a checkpoint of recip %s with recip %s "
                 "(RECIP_RESTART_FORCE=1)", ver, RECIP_VERSION);
    return bad;
}
