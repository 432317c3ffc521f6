/* route.c: a route's run (olesim.h, "routes"): the checks, then Newmark (newmark.h) or IDA
 * (route_ida.c) over the tension sections that matter.  Sections are mechanically independent
 * (each wire anchored at both ends, masts rigid), so a section at rest stays exactly at rest
 * until a pantograph touches its wire: it joins the integration, at rest, when a pantograph comes
 * within reach of it (one step's travel and two elements before its first mast), and leaves once
 * every pantograph has passed its last mast (route_sections.c: joining, leaving, samples). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "system/record.h"
#include "integrate/newmark.h"
#include "integrate/route.h"
#include "base/wallclock.h"
#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

void ole_route_opts_default(const ole_route *rt, ole_route_opts *o)
{
    memset(o, 0, sizeof *o);    /* all_active, section_done, no_plots: 0 */
    ole_run_opts_default(&rt->d, &o->o);
}

static void nm_root(void *ctx, int k, double t, const double *y, int i, int dir)
{
    rsec *q = ole_nm_owner(ctx, k);
    ole_record_root(&q->s, &q->r, t, y, i, dir);
}

static int route_alloc(const ole_route *rt, ole_route_results *res, size_t ns, char *err, size_t errlen)
{
    size_t np = (size_t)rt->d.n_panto;
    res->n_panto = rt->d.n_panto;
    res->n_sec = rt->n_sec;
    res->n_samples = ns;
    res->sample_hz = rt->d.sample_hz;
    res->t_s = calloc(ns, sizeof(double));
    res->x_m = calloc(ns * np, sizeof(double));
    res->force_N = calloc(ns * np, sizeof(double));
    res->force_filt_N = calloc(ns * np, sizeof(double));
    res->head_m = calloc(ns * np, sizeof(double));
    res->wire_sec = calloc(2 * ns * np, sizeof(int));
    res->wire_force_N = calloc(2 * ns * np, sizeof(double));
    res->sec = calloc((size_t)rt->n_sec, sizeof *res->sec);
    if (!res->t_s || !res->x_m || !res->force_N || !res->force_filt_N || !res->head_m || !res->wire_sec ||
        !res->wire_force_N || !res->sec) {
        snprintf(err, errlen, "out of memory for %zu output samples of the route", ns);
        return OLE_ENUM;
    }
    for (int i = 0; i < rt->n_sec; i++) res->sec[i].t_on_s = res->sec[i].t_off_s = NAN;
    return OLE_OK;
}

static int route_check(const ole_route *rt, const ole_route_opts *o, double *end, char *err, size_t errlen)
{
    const ole_desc *d = &rt->d;
    if (rt->n_sec < 1 || d->n_panto < 1) {
        snprintf(err, errlen, rt->n_sec < 1 ? "the route has no section" : "the model has no pantograph to run (pantographs: is empty)");
        return OLE_EINPUT;
    }
    if (!(o->o.speed_kmh > 0)) { snprintf(err, errlen, "speed must be > 0 km/h (got %g)", o->o.speed_kmh); return OLE_EINPUT; }
    int cms = o->o.reduction == OLE_RED_CMS && o->o.integrator == OLE_INT_NEWMARK && o->o.fmax_hz > 0;
    if ((o->o.reduction != OLE_RED_NONE && !cms) || (o->o.integrator != OLE_INT_NEWMARK && o->o.integrator != OLE_INT_IDA) ||
        o->o.moving_force || o->o.ida_full_jacobian) {
        snprintf(err, errlen, "a route is integrated on the full FE sections with Newmark or IDA (--integrator newmark or "
                 "ida, no --reduction), or on component modes with Newmark (--reduction cms --fmax HZ --integrator "
                 "newmark): CVODE and the modal reduction are not available for routes");
        return OLE_EINPUT;
    }
    *end = isnan(d->end_x_m) ? rt->length_m : d->end_x_m;
    if (!(*end > d->start_x_m) || *end > rt->length_m + 1e-9 || d->start_x_m < 0) {
        snprintf(err, errlen, "the run must go forward inside the route [0, %g] m (simulation.start_x_m %g, end_x_m %g)",
                 rt->length_m, d->start_x_m, *end);
        return OLE_EINPUT;
    }
    return OLE_OK;
}

/* the Newmark stepper's index of active section c */
static int nm_index(const ole_nm *w, const rsec *q)
{
    for (int k = 0; k < ole_nm_count(w); k++) if (ole_nm_owner(w, k) == q) return k;
    return -1;
}

static int nm_join(rrun *R, void **wp, int i, double t_on, size_t k0, char *err, size_t errlen)
{
    ole_nm **w = (ole_nm **)wp;
    int rc = route_join(R, i, t_on, k0, err, errlen);
    rsec *q = &R->sec[i];
    if (!rc && !*w) rc = ole_nm_create(w, &q->s, &R->o->o, err, errlen);
    if (!rc) rc = ole_nm_add(*w, &q->s, q, err, errlen);
    return rc;
}

static int nm_leave(rrun *R, void *w, int i, double t_off, char *err, size_t errlen)
{
    int k = nm_index(w, &R->sec[i]);
    int rc = route_leave(R, i, t_off, err, errlen);
    if (k >= 0) ole_nm_remove(w, k);
    return rc;
}

static int nm_sample(rrun *R, void *w, size_t k, double tk, double th, char *err, size_t errlen)
{
    const double *y[ROUTE_MAX_ACTIVE];
    for (int c = 0; c < R->n_act; c++) y[c] = ole_nm_state(w, nm_index(w, R->act[c]), th);
    return route_sample(R, k, tk, y, err, errlen);
}

static int nm_start(rrun *R, void *w, char *err, size_t errlen) { (void)R; return ole_nm_start(w, err, errlen); }

static int nm_step(rrun *R, void *w, double t1, char *err, size_t errlen)
{
    (void)R;
    int rc = ole_nm_step(w, t1, err, errlen);
    return rc ? rc : ole_nm_check_finite(w, t1, err, errlen);
}

static void nm_events(rrun *R, void *w, double t0)
{
    (void)R;
    for (int c = 0; c < ole_nm_count(w); c++) ole_nm_events(w, c, t0, nm_root, w);
}

static void nm_accept(void *w, double t1) { ole_nm_accept(w, t1); }
static double nm_step_s(const void *w) { return ole_nm_step_s(w); }

static const route_stepper nm_stepper = { nm_join, nm_leave, nm_start, nm_step, nm_events, nm_sample, nm_accept, nm_step_s };

/* the route's time loop: the sections join as the pantographs reach them and leave once passed */
int route_loop(rrun *R, const route_stepper *st, void **wp, char *err, size_t errlen)
{
    const ole_route *rt = R->rt;
    ole_route_results *res = R->res;
    const ole_run_opts *o = &R->o->o;
    int rc = OLE_OK;
    for (int i = 0; i < rt->n_sec && !rc; i++)
        if (R->o->all_active || (route_reached(R, i, 0.0) && !route_passed(R, i, 0.0))) rc = st->join(R, wp, i, 0.0, 0, err, errlen);
    if (rc) return rc;
    void *w = *wp;
    if (!R->n_act) { snprintf(err, errlen, "no section lies under the pantographs at the start"); return OLE_EINPUT; }
    route_head_reference(R);
    if ((rc = st->start(R, w, err, errlen))) return rc;
    R->h = st->step_s(w);
    double t_int = ole_now_s(), t_end = (double)(R->ns - 1) / res->sample_hz;
    rc = st->sample(R, w, 0, 0.0, 1.0, err, errlen);
    for (long stp = 0, k = 1; !rc && (size_t)k < R->ns; stp++) {
        double t0 = (double)stp * R->h, t1 = (double)(stp + 1) * R->h;
        for (int i = 0; i < rt->n_sec && !rc; i++)
            if (!R->sec[i].active && !R->sec[i].done && route_reached(R, i, t1)) {
                double tc = ole_now_s();
                rc = st->join(R, wp, i, t0, (size_t)k, err, errlen);
                t_int += ole_now_s() - tc;     /* compile time is not integration time */
            }
        if (rc) break;
        if ((rc = st->step(R, w, t1, err, errlen))) {
            size_t len = strlen(err);   /* the stepper's positions are a section's own: the route's chainage too */
            if (rc == OLE_ENUM && len < errlen)
                snprintf(err + len, errlen - len, " (route: t = %.6f s, pantograph 0 at chainage %.2f m)", t1, route_xp(R, 0, t1));
            break;
        }
        res->steps++;
        st->events(R, w, t0);
        for (; (size_t)k < R->ns && !rc; k++) {
            double tk = (size_t)k + 1 == R->ns ? t_end : (double)k / res->sample_hz, th = (tk - t0) / R->h;
            if (th > 1 + 1e-9) break;
            rc = st->sample(R, w, (size_t)k, tk, th, err, errlen);
            if (o->progress) o->progress((double)k / (double)(R->ns - 1), o->progress_ctx);
        }
        st->accept(w, t1);
        for (int i = 0; i < rt->n_sec && !rc; i++)
            if (R->sec[i].active && !R->o->all_active && route_passed(R, i, t1)) {
                double tc = ole_now_s();
                rc = st->leave(R, w, i, t1, err, errlen);
                t_int += ole_now_s() - tc;
            }
    }
    for (int i = 0; i < rt->n_sec && !rc; i++)
        if (R->sec[i].active) rc = st->leave(R, w, i, t_end, err, errlen);
    res->t_integration_s = ole_now_s() - t_int;
    res->simulated_s = t_end;
    return rc;
}

static int ev_cmp(const void *a, const void *b)
{
    const ole_route_event *x = a, *y = b;
    return x->t_s < y->t_s ? -1 : x->t_s > y->t_s ? 1 : x->section - y->section;
}

int ole_route_simulate(const ole_route *rt, const ole_route_opts *o, ole_route_results *res, char *err, size_t errlen)
{
    memset(res, 0, sizeof *res);
    double end;
    int rc = route_check(rt, o, &end, err, errlen);
    if (rc) return rc;
    rrun R = { .rt = rt, .o = o, .res = res };
    R.v = o->o.speed_kmh / 3.6;
    double ns_d = floor((end - rt->d.start_x_m) / R.v * rt->d.sample_hz + 1e-9) + 1;
    if (!(ns_d >= 2 && ns_d <= 1e10)) {
        snprintf(err, errlen, "the route's run would record %.3g output samples: check the speed and simulation.sample_hz", ns_d);
        return OLE_EINPUT;
    }
    R.ns = (size_t)ns_d;
    for (int p = 0; p < rt->d.n_panto; p++) R.x0[p] = rt->d.start_x_m - rt->d.panto[p].offset_m;
    for (int p = 0; p < rt->d.n_panto && !rc; p++)
        rc = ole_base_build(&rt->d.panto[p].base, p, R.x0[p], R.v, end - rt->d.start_x_m, &R.base[p], err, errlen);
    if (!rc) rc = route_alloc(rt, res, R.ns, err, errlen);
    if (rc) { for (int p = 0; p < OLE_MAX_PANTO; p++) ole_base_free(&R.base[p]); return rc; }
    R.sec = calloc((size_t)rt->n_sec, sizeof *R.sec);
    if (!R.sec) { snprintf(err, errlen, "out of memory (route of %d sections)", rt->n_sec); return OLE_ENUM; }
#if defined(__SSE2__)
    unsigned int csr = _mm_getcsr();     /* as ole_simulate: subnormals flushed during the time loop */
    _mm_setcsr(csr | 0x8040u);
#endif
    R.h = o->o.newmark_dt_s > 0 ? o->o.newmark_dt_s : 1e-3;
    R.margin = 2 * R.v * R.h + 2 * rt->d.element_max_m;
    void *w = NULL;
    int cms = o->o.reduction == OLE_RED_CMS;
    rc = o->o.integrator == OLE_INT_IDA ? route_ida_run(&R, err, errlen)
       : route_loop(&R, cms ? &route_cms_stepper : &nm_stepper, &w, err, errlen);
    if (w && cms) route_cms_free(w, res);
    else if (w) {
        long a, b, c;
        ole_nm_counters(w, &a, &b, &c);
        res->factorizations = c;
    }
    for (int i = 0; i < rt->n_sec; i++)
        if (R.sec[i].m) route_sec_free(&R.sec[i]);
    for (int p = 0; p < OLE_MAX_PANTO; p++) ole_base_free(&R.base[p]);
    if (!cms) ole_nm_free(w);
    free(R.sec);
#if defined(__SSE2__)
    _mm_setcsr(csr);
#endif
    if (res->n_events > 1) qsort(res->events, res->n_events, sizeof *res->events, ev_cmp);
    return rc;
}

