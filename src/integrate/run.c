/* run.c: one dynamic run: the run's options from the description, checks before it, the
 * integrator chosen (integrate.h) with the floating-point mode of the time loop.  The samples
 * and events are recorded by record.c; the statistics are post/postprocess.c's. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "system/record.h"
#include "integrate/integrate.h"
#if defined(__SSE2__)
#include <xmmintrin.h>
#endif


static const char *const INTEGRATORS[] = { "ida", "newmark", "cvode" };   /* by ole_integrator_kind */
static const char *const REDUCTIONS[] = { "none", "modal", "cms" };       /* by ole_reduction_kind */

static int kind_of(const char *const *names, int n, const char *name)
{
    for (int i = 0; name && i < n; i++)
        if (!strcmp(name, names[i])) return i;
    return -1;
}

int ole_integrator_of_name(const char *name) { return kind_of(INTEGRATORS, 3, name); }
int ole_reduction_of_name(const char *name) { return kind_of(REDUCTIONS, 3, name); }
const char *ole_integrator_names(void) { return "ida, newmark, cvode"; }
const char *ole_integrator_name(int kind) { return INTEGRATORS[kind >= 0 && kind < 3 ? kind : OLE_INT_IDA]; }
const char *ole_reduction_name(int kind) { return REDUCTIONS[kind >= 0 && kind < 3 ? kind : OLE_RED_NONE]; }
const char *ole_reduction_names(void) { return "none, modal, cms"; }

void ole_run_opts_default(const ole_desc *d, ole_run_opts *o)
{
    memset(o, 0, sizeof *o);
    o->speed_kmh = d->speed_kmh;
    o->integrator = d->integrator;
    o->rtol = d->rtol;
    o->atol_m = d->atol_m;
    o->newmark_dt_s = d->newmark_dt_s > 0 ? d->newmark_dt_s : 1e-3;
    o->hht_alpha = d->hht_alpha;
    o->modal_static = 1;            /* modal: droppers' static correction vectors, contact residual flexibility */
    o->modal_contact_step_m = 0.0;
    o->modes_cache_max_bytes = OLE_MODES_CACHE_MAX_DEFAULT;
}

/* every pantograph p runs over [start - offset_p, end - offset_p]: it must reach the window
 * (always), and cover it whole unless the caller allows a shorter window (allow_short_window) */
static int window_covered(const ole_model *m, const ole_run_opts *o, char *err, size_t errlen)
{
    const ole_desc *d = &m->desc;
    double end = isnan(d->end_x_m) ? m->mast_x_m[m->n_masts - 1] : d->end_x_m;
    const double tol = 1e-9;
    for (int p = 0; p < d->n_panto; p++) {
        double off = d->panto[p].offset_m, a = d->start_x_m - off, b = end - off;
        if (d->window_m[0] > b) {
            if (p == 0)
                snprintf(err, errlen, "the analysis window starts at %g m, beyond the end of the run (%g m): "
                         "simulation.window_m or simulation.end_x_m", d->window_m[0], end);
            else
                snprintf(err, errlen, "pantograph %d (%g m behind the first) ends the run at %g m, before the analysis "
                         "window starts (%g m): simulation.window_m, simulation.end_x_m or pantographs[%d].offset_m",
                         p, off, b, d->window_m[0], p);
            return OLE_EINPUT;
        }
        if (o->allow_short_window) continue;
        if (d->window_m[1] > b + tol) {
            snprintf(err, errlen, "the end of the analysis window (%g m) lies beyond the end of pantograph %d's run (%g m): "
                     "the run does not cover the window; set simulation.window_m, simulation.end_x_m%s, or allow a "
                     "shorter window (--allow-short-window)", d->window_m[1], p, b, p ? " or its offset_m" : "");
            return OLE_EINPUT;
        }
        if (d->window_m[0] < a - tol) {
            snprintf(err, errlen, "the start of the analysis window (%g m) lies before the start of pantograph %d's run (%g m): "
                     "the run does not cover the window; set simulation.window_m, simulation.start_x_m%s, or allow a "
                     "shorter window (--allow-short-window)", d->window_m[0], p, a, p ? " or its offset_m" : "");
            return OLE_EINPUT;
        }
    }
    return OLE_OK;
}

int ole_simulate(const ole_model *m, const ole_run_opts *o, ole_results *r, char *err, size_t errlen)
{
    ole_system s;
    int rc;
    memset(r, 0, sizeof *r);   /* ole_results_free(r) is safe after any return */
    if (m->desc.n_panto < 1) {
        snprintf(err, errlen, "the model has no pantograph to run (pantographs: is empty)");
        return OLE_EINPUT;
    }
    if (!(o->speed_kmh > 0)) {
        snprintf(err, errlen, "speed must be > 0 km/h (got %g)", o->speed_kmh);
        return OLE_EINPUT;
    }
    if ((rc = window_covered(m, o, err, errlen))) return rc;
    if ((o->reduction == OLE_RED_MODAL || o->reduction == OLE_RED_CMS) && o->n_snapshots > 0) {
        /* a modal run recovers the displacement of the DOFs it records only, not of every node */
        snprintf(err, errlen, "--snapshot: a modal run recovers only the unknowns it records, not every node's "
                 "displacement that a wire shape needs; take snapshots from a full run (no --reduction)");
        return OLE_EINPUT;
    }
    if ((rc = ole_results_alloc(m, o, r, err, errlen))) return rc;
    if ((rc = ole_system_init(&s, m, o, err, errlen))
        || (o->reduction == OLE_RED_NONE && o->integrator == OLE_INT_IDA && (rc = ole_system_pattern(&s, err, errlen)))) {
        ole_system_free(&s);   /* IDA forms the DAE's Jacobian on its pattern; Newmark and modal runs need none */
        return rc;
    }
#if defined(__SSE2__)
    /* Ahead of the wave front the wire's motion decays to subnormal numbers (1e-308 m), which
     * cost a hundred cycles each in every product; they are flushed to zero during the time
     * loop and the caller's floating-point mode is restored after it. */
    unsigned int csr = _mm_getcsr();
    _mm_setcsr(csr | 0x8040u);   /* flush-to-zero (bit 15) and denormals-are-zero (bit 6) */
#endif
    if (o->reduction == OLE_RED_MODAL) rc = ole_integrate_modal(&s, o, r, err, errlen);
    else if (o->reduction == OLE_RED_CMS) rc = ole_integrate_cms(&s, o, r, err, errlen);
    else switch (o->integrator) {
    case OLE_INT_IDA: rc = ole_integrate_ida(&s, o, r, err, errlen); break;
    case OLE_INT_NEWMARK: rc = ole_integrate_newmark(&s, o, r, err, errlen); break;
    default:
        snprintf(err, errlen, "integrator not available in this build: use --integrator ida");
        rc = OLE_EINPUT;
    }
#if defined(__SSE2__)
    _mm_setcsr(csr);
#endif
    ole_system_free(&s);
    return rc;
}
