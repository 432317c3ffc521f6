/* route_sections.c: the bookkeeping of a route's run that both integrators share (route.h):
 * when a tension section is within reach of a pantograph and when every pantograph has passed
 * it; a section joining (compiled: mesh, statics, system; its own record sized for the samples
 * it will be integrated) and leaving (its numbers into the route's results, its record to the
 * caller's section_done hook, then freed); the route's samples, the sum of the wires' forces. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "system/record.h"
#include "integrate/route.h"
#include "reduce/cms_system.h"
#include "base/wallclock.h"

/* pantograph p's chainage at t */
double route_xp(const rrun *R, int p, double t) { return R->x0[p] + R->v * t; }

/* 1 when some pantograph is within reach of section i at t (or was: a section is needed from its
 * first contact on) */
int route_reached(const rrun *R, int i, double t)
{
    const ole_route_section *sc = &R->rt->sec[i];
    for (int p = 0; p < R->rt->d.n_panto; p++) if (route_xp(R, p, t) >= sc->x0_m - R->margin) return 1;
    return 0;
}

/* 1 when every pantograph has passed section i's last mast (by the reach) at t */
int route_passed(const rrun *R, int i, double t)
{
    const ole_route_section *sc = &R->rt->sec[i];
    for (int p = 0; p < R->rt->d.n_panto; p++) if (route_xp(R, p, t) <= sc->x0_m + sc->length_m + R->margin) return 0;
    return 1;
}

static double sec_bytes(const rsec *q)
{
    const ole_model *m = q->m;
    double nnz = (double)m->K.nnz, n = m->n_dof, ds = (double)ole_band_dsize(&q->s.band);
    double model = 3 * nnz * 16 + (double)m->n_nodes * 48 + (double)m->n_droppers * 96;
    double sys = 2 * ds * 8 + (double)q->s.J.nnz * 16 + nnz * 24 + n * 8 * (4 + 2.0 * q->s.np);
    double nm = (3 * ds + n * (10 + q->s.np)) * 8;
    const ole_results *r = &q->r;
    double rec = (double)r->n_samples * 8 * (1 + 5.0 * r->n_panto + 3.0 * r->n_masts + r->n_live + r->n_sloc + r->n_masts);
    return model + sys + nm + rec;
}

/* err, a failure inside section i, prefixed with the section's name and key */
static void in_section(const rrun *R, int i, char *err, size_t errlen)
{
    char tmp[OLE_ERRLEN];
    snprintf(tmp, sizeof tmp, "%s", err);
    snprintf(err, errlen, "section %s (route.sections.%d): %s", R->rt->sec[i].name, i, tmp);
}

/* section i joins at time t_on (its first sample k0): compile, system, record, stepper */
int route_join(rrun *R, int i, double t_on, size_t k0, char *err, size_t errlen)
{
    const ole_route *rt = R->rt;
    const ole_route_section *sc = &rt->sec[i];
    rsec *q = &R->sec[i];
    ole_route_sec_result *out = &R->res->sec[i];
    double t0 = ole_now_s();
    ole_desc d = sc->d;                     /* shallow: ole_model_compile copies it */
    d.start_x_m = rt->d.start_x_m - sc->x0_m;
    d.end_x_m = NAN;
    d.window_m[0] = 0;
    d.window_m[1] = sc->length_m;
    d.integrator = R->o->o.integrator;
    for (int p = 0; p < OLE_MAX_PANTO; p++) d.panto[p].base.kind = OLE_BASE_NONE;   /* the route's: R->base */
    int rc = ole_model_compile(&d, &q->m, err, errlen);
    ole_run_opts so = R->o->o;
    so.n_snapshots = 0;
    so.progress = NULL;
    so.newmark_step_fn = NULL;
    if (!rc) rc = ole_system_init(&q->s, q->m, &so, err, errlen);
    /* the DAE's pattern with either integrator: route_ida.c's Newton systems, and the section's memory
     * figure (sec_bytes, sections.csv's bytes) counts it */
    if (!rc) rc = ole_system_pattern(&q->s, err, errlen);
    if (!rc) ole_system_use_base(&q->s, R->base);   /* over the route's chainage, the same in every section */
    if (!rc && so.reduction == OLE_RED_CMS) {   /* its components: identical spans of every section share them (the cache) */
        q->red = calloc(1, sizeof(ole_csys));
        const ole_cms_opts co = { so.fmax_hz, so.modal_static, so.modal_static, so.modes_cache_dir, so.modes_cache_max_bytes };
        rc = !q->red ? OLE_ENUM : ole_csys_init(q->red, &q->s, &co, err, errlen);
        if (rc) { free(q->red); q->red = NULL; if (!*err) snprintf(err, errlen, "out of memory (components)"); }
    }
    if (!rc) {
        q->s.no_contact_before = i > 0;
        q->s.no_contact_after = i + 1 < rt->n_sec;
        for (int p = 0; p < q->s.np && R->have_ys0; p++) q->s.ys0_m[p] = R->ys0[p];
        /* samples until every pantograph has passed it (or the run's end) */
        double last = INFINITY;
        for (int p = 0; p < rt->d.n_panto; p++) last = fmin(last, R->x0[p]);
        double t_off = (sc->x0_m + sc->length_m + R->margin - last) / R->v + 2 * R->h;
        size_t cap = R->ns - k0;
        if (!R->o->all_active) {
            double c = ceil((t_off - t_on) * rt->d.sample_hz) + 4;
            if (c > 0 && c < (double)cap) cap = (size_t)c;
        }
        q->k0 = k0; q->cap = cap; q->nrec = 0;
        rc = ole_results_alloc_n(q->m, &so, cap, &q->r, err, errlen);
    }
    if (!rc && R->n_act == ROUTE_MAX_ACTIVE) {
        snprintf(err, errlen, "more than %d sections under the pantographs at once", ROUTE_MAX_ACTIVE);
        rc = OLE_EINPUT;
    }
    if (rc) {
        in_section(R, i, err, errlen);
        route_sec_free(q);
        return rc;
    }
    q->active = 1;
    R->act[R->n_act++] = q;
    out->t_on_s = t_on;
    out->compile_s = ole_now_s() - t0;
    R->res->t_compile_s += out->compile_s;
    out->n_masts = q->m->n_masts;
    out->mast_x_m = malloc(sizeof(double) * (size_t)out->n_masts);
    out->uplift_max_m = malloc(sizeof(double) * (size_t)out->n_masts);
    if (!out->mast_x_m || !out->uplift_max_m) { snprintf(err, errlen, "out of memory (section %s)", sc->name); return OLE_ENUM; }
    for (int j = 0; j < out->n_masts; j++) { out->mast_x_m[j] = q->m->mast_x_m[j] + sc->x0_m; out->uplift_max_m[j] = -INFINITY; }
    out->bytes = sec_bytes(q);
    R->bytes_now += out->bytes;
    if (R->bytes_now > R->res->peak_bytes) R->res->peak_bytes = R->bytes_now;
    if (R->n_act > R->res->max_active) R->res->max_active = R->n_act;
    return OLE_OK;
}

static int add_event(ole_route_results *res, const ole_route_event *e)
{
    if (res->n_events == res->cap_events) {
        size_t cap = res->cap_events ? 2 * res->cap_events : 1024;
        ole_route_event *ev = realloc(res->events, sizeof *ev * cap);
        if (!ev) return -1;
        res->events = ev; res->cap_events = cap;
    }
    res->events[res->n_events++] = *e;
    return 0;
}

/* section i leaves at t_off: its numbers into the route's results, its record to the hook, freed */
int route_leave(rrun *R, int i, double t_off, char *err, size_t errlen)
{
    rsec *q = &R->sec[i];
    const ole_route_section *sc = &R->rt->sec[i];
    ole_route_sec_result *out = &R->res->sec[i];
    ole_results *r = &q->r;
    int rc = OLE_OK;
    r->n_samples = q->nrec ? q->nrec : 1;
    if (!q->nrec) r->t_s[0] = t_off;
    r->simulated_s = r->t_s[r->n_samples - 1] - r->t_s[0];
    out->t_off_s = t_off;
    for (int j = 0; j < r->n_masts; j++) {
        double mx = -INFINITY;
        for (size_t k = 0; k < q->nrec; k++) mx = fmax(mx, r->uplift_m[(size_t)j * q->cap + k]);
        out->uplift_max_m[j] = mx;
        r->support_uplift_max_m[j] = mx;
    }
    for (int e = 0; e < OLE_EV_KINDS; e++) { out->ev_count[e] = r->ev_count[e]; R->res->ev_count[e] += r->ev_count[e]; }
    for (size_t e = 0; e < r->n_events && !rc; e++) {
        ole_route_event ev = { r->events[e].t_s, r->events[e].x_m + sc->x0_m, r->events[e].kind, r->events[e].index, i };
        if (add_event(R->res, &ev)) { snprintf(err, errlen, "out of memory (events)"); rc = OLE_ENUM; }
    }
    for (int p = 0; p < r->n_panto; p++) {
        size_t c = 0;
        for (size_t k = 0; k < q->nrec; k++) c += r->force_N[(size_t)p * q->cap + k] > 0;
        out->contact_s[p] = (double)c / R->rt->d.sample_hz;
    }
    /* the hook sees a record whose arrays hold n_samples rows: compact the strided ones */
    if (q->nrec < q->cap && q->nrec > 0) {
        double *a[] = { r->x_m, r->force_N, r->head_m, r->wire_m };
        for (size_t j = 0; j < sizeof a / sizeof a[0]; j++)
            for (int p = 1; p < r->n_panto; p++) memmove(a[j] + (size_t)p * q->nrec, a[j] + (size_t)p * q->cap, sizeof(double) * q->nrec);
        double *b[] = { r->uplift_m, r->support_N, r->arm_N, r->msg_kappa };
        for (size_t j = 0; j < sizeof b / sizeof b[0]; j++)
            for (int p = 1; b[j] && p < r->n_masts; p++) memmove(b[j] + (size_t)p * q->nrec, b[j] + (size_t)p * q->cap, sizeof(double) * q->nrec);
        for (int p = 1; r->dropper_N && p < r->n_live; p++)
            memmove(r->dropper_N + (size_t)p * q->nrec, r->dropper_N + (size_t)p * q->cap, sizeof(double) * q->nrec);
        for (int p = 1; r->cw_kappa && p < r->n_sloc; p++)
            memmove(r->cw_kappa + (size_t)p * q->nrec, r->cw_kappa + (size_t)p * q->cap, sizeof(double) * q->nrec);
        for (int p = 1; r->xw_kappa && p < r->n_xloc; p++)
            memmove(r->xw_kappa + (size_t)p * q->nrec, r->xw_kappa + (size_t)p * q->cap, sizeof(double) * q->nrec);
        for (int p = 1; r->wire_force_N && p < r->n_panto * r->n_cw; p++)
            memmove(r->wire_force_N + (size_t)p * q->nrec, r->wire_force_N + (size_t)p * q->cap, sizeof(double) * q->nrec);
    }
    if (!rc && R->o->section_done && q->nrec) {
        for (int p = 0; p < r->n_panto; p++)      /* the hook's force_filt_N: the model's low pass of the share */
            if (ole_lowpass_desc(&q->m->desc, r->force_N + (size_t)p * q->nrec, q->nrec, r->sample_hz,
                                 r->force_filt_N + (size_t)p * q->nrec)) {
                snprintf(err, errlen, "section %s: low-pass filter failed", sc->name);
                rc = OLE_ENUM;
            }
        if (!rc) rc = R->o->section_done(R->o->section_done_ctx, i, q->m, r, err, errlen);
    }
    for (int c = 0; c < R->n_act; c++)
        if (R->act[c] == q) { for (int j = c + 1; j < R->n_act; j++) R->act[j - 1] = R->act[j]; R->n_act--; break; }
    R->bytes_now -= out->bytes;
    route_sec_free(q);
    q->active = 0; q->done = 1;
    return rc;
}

void route_sec_free(rsec *q)
{
    if (q->red) { ole_csys_free(q->red); free(q->red); q->red = NULL; }
    ole_results_free(&q->r); ole_system_free(&q->s); ole_model_free(q->m);
    q->m = NULL;
}

/* sample k at tk: every active section's record, then the route's: the sum of the shares */
int route_sample(rrun *R, size_t k, double tk, const double *const *y, char *err, size_t errlen)
{
    ole_route_results *res = R->res;
    size_t ns = R->ns;
    int np = R->rt->d.n_panto, rc = OLE_OK, head_done = 0;
    res->t_s[k] = tk;
    for (int p = 0; p < np; p++) {
        size_t a = (size_t)p * ns + k;
        res->x_m[a] = route_xp(R, p, tk);
        res->force_N[a] = 0;
        for (int j = 0; j < 2; j++) { res->wire_sec[2 * a + j] = -1; res->wire_force_N[2 * a + j] = 0; }
    }
    for (int c = 0; c < R->n_act && !rc; c++) {
        rsec *q = R->act[c];
        int i = (int)(q - R->sec);
        if (k < q->k0 || q->nrec >= q->cap) continue;
        size_t j = q->nrec;
        if (q->red) {   /* y[c]: its reduced state; recorded at once (the route reads the sample back) */
            rc = ole_csys_sample(q->red, &q->r, j, tk, y[c], err, errlen);
            ole_csys_flush(q->red, &q->r);
        } else rc = ole_record_sample(&q->s, &q->r, j, tk, y[c], err, errlen);
        if (rc) {
            in_section(R, i, err, errlen);
            break;
        }
        q->nrec++;
        for (int p = 0; p < np; p++) {
            size_t a = (size_t)p * ns + k;
            /* the local position as the section's contact law computes it */
            double f = q->r.force_N[(size_t)p * q->cap + j], x = q->s.x0_m[p] + q->s.v_m_s * tk;
            res->force_N[a] += f;
            if (!head_done) res->head_m[a] = q->r.head_m[(size_t)p * q->cap + j];
            if ((x < 0 && i > 0) || (x > q->s.line_m && i + 1 < R->rt->n_sec)) continue;   /* not over this section */
            int slot = res->wire_sec[2 * a] < 0 ? 0 : 1;
            if (slot == 1 && res->wire_sec[2 * a + 1] >= 0) continue;   /* a third wire: the loader forbids it */
            res->wire_sec[2 * a + slot] = i;
            res->wire_force_N[2 * a + slot] = f;
        }
        head_done = 1;
        for (int m = 0; m < q->r.n_masts; m++) {
            double u = q->r.uplift_m[(size_t)m * q->cap + j];
            if (u > res->sec[i].uplift_max_m[m]) res->sec[i].uplift_max_m[m] = u;
        }
    }
    return rc;
}

/* the static wire height under each pantograph at t = 0, from the sections active then (the
 * lowest wire over its start: the one it rests against) */
void route_head_reference(rrun *R)
{
    for (int p = 0; p < R->rt->d.n_panto; p++) {
        double y = INFINITY;
        for (int c = 0; c < R->n_act; c++) {
            rsec *q = R->act[c];
            int i = (int)(q - R->sec);
            double x = R->x0[p] - R->rt->sec[i].x0_m;
            if ((x >= 0 && x <= R->rt->sec[i].length_m) || (x < 0 && i == 0)) y = fmin(y, q->s.ys0_m[p]);
        }
        R->ys0[p] = isfinite(y) ? y : 0;
    }
    for (int c = 0; c < R->n_act; c++)
        for (int p = 0; p < R->act[c]->s.np; p++) R->act[c]->s.ys0_m[p] = R->ys0[p];
    R->have_ys0 = 1;
}

