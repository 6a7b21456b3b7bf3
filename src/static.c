/* static.c -- the static scene (LOAD): the indenter brought to its load on
 * the relaxed substrate, its profile and summary (see run_ctx.h). */
#include "run_ctx.h"
#include "report.h"

#include <stdio.h>
#include <string.h>

/* Static normal contact at the LOAD's force on the relaxed substrate. */
int static_scene(run_ctx *r, const char *dir)
{
    const deck_t *d = r->d;
    const model_t *m = r->m;
    const sol_t *s = r->st.s;
    char msg[NEWTON_MSG] = "";
    report_sum sum;
    scene_error err;
    int rc;
    r->st.s->c = 0.0;
    rc = equil_load(r, 1, d->fn_hat * m->r, msg);
    if (rc == NEWTON_INTERRUPTED) {
        fprintf(stderr, "%s: interrupted; a LOAD run is short: run it again\n", d->path);
        return RUN_INTERRUPTED;
    }
    if (rc) {
        fprintf(stderr, "%s: LOAD: %s\n", d->path, msg);
        return RUN_NUMFAIL;
    }
    if (run_vtk(r, dir, 0, 0.0)) return RUN_NUMFAIL;
    memset(&sum, 0, sizeof sum);
    report_put_state(&sum, m, s);
    report_put(&sum, KEY_NEWTON_ITERS, s->iters);
    report_put_solver(&sum, m, r->st.solver, r->sf);
    estimate_static(r, dir, &err);
    report_put_scene_error(&sum, &err, d, m);
    report_put_si(&sum, d);
    if (report_profile(m, s, dir) ||
        report_summary(dir, "static normal contact on the relaxed substrate (E0)", &sum))
        return run_cannot_write(r, dir);
    if (!r->quiet) {
        report_result_static(m, s, dir);
        report_result_si(&sum, dir);
    }
    if (!r->companion) {               /* warnings are printed under -q too */
        report_warn_static_end(d, m, s, 0.0);
        if (deck_checks_mesh(d) && !err.met) report_warn_scene_target(d, m, s, &err);
    }
    return RUN_OK;
}
