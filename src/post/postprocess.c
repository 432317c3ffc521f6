/* postprocess.c: the EN 50318 post-processing of a run's record: 20 Hz low-pass of the
 * contact force and its statistics over the analysis window (stats.c); the head height
 * filtered the same way, its mean and range (max - min: EN 50318's "range of the contact
 * point's vertical position"), the wire's largest uplift at the contact point over the window,
 * and the largest uplift at every mast.  ole_run_model: a run and its post-processing as every
 * front end makes them (the command line, the handle API of src/api/). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"
#include "base/wallclock.h"

/* head height filtered as the force; its mean and range, and the wire's largest
 * uplift at the contact point, over the window (every pantograph) */
static int contact_point_stats(const ole_model *m, ole_results *r, char *err, size_t errlen)
{
    const ole_desc *d = &m->desc;
    size_t ns = r->n_samples;
    free(r->head_filt_m);
    r->head_filt_m = malloc(sizeof *r->head_filt_m * ns * (size_t)(r->n_panto > 0 ? r->n_panto : 1));
    if (!r->head_filt_m) { snprintf(err, errlen, "out of memory (filtered head height)"); return OLE_EINPUT; }
    for (int p = 0; p < r->n_panto; p++) {
        const double *x = r->x_m + (size_t)p * ns, *w = r->wire_m + (size_t)p * ns;
        double *hf = r->head_filt_m + (size_t)p * ns;
        if (ole_lowpass_desc(d, r->head_m + (size_t)p * ns, ns, r->sample_hz, hf)) {
            snprintf(err, errlen, "low-pass filter of the head height failed");
            return OLE_ENUM;
        }
        ole_range_stats_compute(x, hf, ns, d->window_m[0], d->window_m[1], &r->head[p]);
        r->wire_uplift_max_m[p] = -INFINITY;
        for (size_t k = 0; k < ns; k++)
            if (x[k] >= d->window_m[0] && x[k] <= d->window_m[1]) r->wire_uplift_max_m[p] = fmax(r->wire_uplift_max_m[p], w[k]);
    }
    return OLE_OK;
}

int ole_postprocess(const ole_model *m, ole_results *r, char *err, size_t errlen)
{
    const ole_desc *d = &m->desc;
    size_t ns = r->n_samples;
    for (int p = 0; p < r->n_panto; p++) {
        const double *f = r->force_N + (size_t)p * ns;
        double *ff = r->force_filt_N + (size_t)p * ns;
        if (ole_lowpass_desc(d, f, ns, r->sample_hz, ff)) { snprintf(err, errlen, "low-pass filter failed"); return OLE_ENUM; }
        if (ole_force_stats_compute(r->x_m + (size_t)p * ns, f, ff, ns, d->window_m[0], d->window_m[1], &r->stats[p])) {
            snprintf(err, errlen, "pantograph %d never crosses the analysis window [%g, %g] m", p,
                     d->window_m[0], d->window_m[1]);
            return OLE_EINPUT;
        }
    }
    int rc = contact_point_stats(m, r, err, errlen);
    if (rc) return rc;
    r->uplift_max_m = -INFINITY;
    for (int i = 0; i < m->n_masts; i++) {
        double mx = -INFINITY;
        for (size_t k = 0; k < ns; k++) mx = fmax(mx, r->uplift_m[(size_t)i * ns + k]);
        r->support_uplift_max_m[i] = mx;
        if (m->mast_x_m[i] >= d->window_m[0] - 1e-9 && m->mast_x_m[i] <= d->window_m[1] + 1e-9)
            r->uplift_max_m = fmax(r->uplift_max_m, mx);
    }
    return OLE_OK;
}

int ole_run_model(const ole_model *m, const ole_run_opts *o, ole_results *r, char *err, size_t errlen)
{
    if (ole_check_memory(&m->desc, o->speed_kmh, err, errlen)) {   /* the run: before starting it */
        memset(r, 0, sizeof *r);
        return OLE_EINPUT;
    }
    double t0 = ole_now_s();
    int rc = ole_simulate(m, o, r, err, errlen);
    r->t_integration_s = ole_now_s() - t0 - r->t_eigen_s;   /* a modal run's eigen-solve is reported apart */
    if (!rc) {
        t0 = ole_now_s();
        rc = ole_postprocess(m, r, err, errlen);
        r->t_post_s = ole_now_s() - t0;
    }
    return rc;
}
