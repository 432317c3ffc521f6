/* newmark_run.c: a model's run with the Newmark / HHT stepper of integrate_newmark.c (newmark.h):
 * one catenary for the whole run; its events from the sign changes within each step, its samples
 * by the stepper's interpolation within the step, the counters into the results. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "system/record.h"
#include "integrate/integrate.h"
#include "integrate/newmark.h"

typedef struct { const ole_system *s; ole_results *r; } one_run;

static void one_root(void *ctx, int k, double t, const double *y, int i, int dir)
{
    (void)k;
    one_run *o = ctx;
    ole_record_root(o->s, o->r, t, y, i, dir);
}

int ole_integrate_newmark(const ole_system *s, const ole_run_opts *o, ole_results *r, char *err, size_t errlen)
{
    double t_end = r->simulated_s;
    ole_nm *w;
    int rc = ole_nm_create(&w, s, o, err, errlen);
    if (rc) return rc;
    if (!(rc = ole_nm_add(w, s, NULL, err, errlen))) rc = ole_nm_start(w, err, errlen);
    double h = ole_nm_step_s(w);
    one_run cx = { s, r };
    if (!rc) rc = ole_record_sample(s, r, 0, 0.0, ole_nm_y(w, 0, 0), err, errlen);
    for (long st = 0, k = 1; !rc && (size_t)k < r->n_samples; st++) {
        double t0 = (double)st * h, t1 = (double)(st + 1) * h;
        if ((rc = ole_nm_step(w, t1, err, errlen)) || (rc = ole_nm_check_finite(w, t1, err, errlen))) {
            size_t len = strlen(err);   /* a solver failure: say when and where */
            if (rc == OLE_ENUM && !strstr(err, "t = ") && len < errlen)
                snprintf(err + len, errlen - len, " (at t = %.6f s, pantograph 0 at x = %.2f m)", t1,
                         s->x0_m[0] + s->v_m_s * t1);
            break;
        }
        r->steps++;
        ole_nm_events(w, 0, t0, one_root, &cx);
        for (; (size_t)k < r->n_samples && !rc; k++) {
            double tk = (size_t)k + 1 == r->n_samples ? t_end : (double)k / r->sample_hz, th = (tk - t0) / h;
            if (th > 1 + 1e-9) break;
            rc = ole_record_sample(s, r, (size_t)k, tk, ole_nm_state(w, 0, th), err, errlen);
            if (o->progress) o->progress((double)k / (double)(r->n_samples - 1), o->progress_ctx);
        }
        if (o->newmark_step_fn) o->newmark_step_fn(t1, ole_nm_y(w, 0, 1), o->newmark_step_ctx);
        ole_nm_accept(w, t1);
    }
    long res, jac, fact;
    ole_nm_counters(w, &res, &jac, &fact);
    r->res_evals += res; r->jac_evals += jac; r->factorizations += fact;
    ole_nm_free(w);
    return rc;
}
