/* route_cms.c: a route's run with every tension section reduced by component modes (--reduction cms):
 * the component-mode Newmark stepper over the active sections (cms_newmark.c's ole_cnm: each section's
 * own block solver and low-rank members, one small system with the pantographs), the sections joining at
 * rest and leaving as route.c's full run does (route_sections.c); each section's record from its reduced
 * system, its components shared with every identical span of the route through the basis cache. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "system/record.h"
#include "integrate/route.h"
#include "integrate/reduced_newmark.h"
#include "base/wallclock.h"

static int cnm_index(const ole_cnm *w, const rsec *q)
{
    for (int k = 0; k < ole_cnm_count(w); k++) if (ole_cnm_owner(w, k) == q) return k;
    return -1;
}

static int cms_join(rrun *R, ole_cnm **w, int i, double t_on, size_t k0, char *err, size_t errlen)
{
    int rc = route_join(R, i, t_on, k0, err, errlen);
    rsec *q = &R->sec[i];
    if (!rc && !*w) rc = ole_cnm_create(w, &R->o->o, err, errlen);
    if (!rc) rc = ole_cnm_add(*w, q->red, q, 1, err, errlen);
    return rc;
}

static int cms_leave(rrun *R, ole_cnm *w, int i, double t_off, char *err, size_t errlen)
{
    int k = cnm_index(w, &R->sec[i]);
    if (k >= 0) ole_cnm_remove(w, k);   /* before the section (its reduced system) is freed */
    return route_leave(R, i, t_off, err, errlen);
}

static int cms_sample(rrun *R, ole_cnm *w, size_t k, double tk, double th, char *err, size_t errlen)
{
    const double *y[ROUTE_MAX_ACTIVE];
    for (int c = 0; c < R->n_act; c++) y[c] = ole_cnm_state(w, cnm_index(w, R->act[c]), th);
    return route_sample(R, k, tk, y, err, errlen);
}

static void cms_root(void *ctx, int k, double t, const double *y, int i, int dir)
{
    rsec *q = ole_cnm_owner(ctx, k);
    ole_record_root(&q->s, &q->r, t, ole_csys_contact_state(q->red, t, y), i, dir);
}

int route_cms_run(rrun *R, char *err, size_t errlen)
{
    const ole_route *rt = R->rt;
    ole_route_results *res = R->res;
    const ole_run_opts *o = &R->o->o;
    ole_cnm *w = NULL;
    int rc = OLE_OK;
    for (int i = 0; i < rt->n_sec && !rc; i++)
        if (R->o->all_active || (route_reached(R, i, 0.0) && !route_passed(R, i, 0.0))) rc = cms_join(R, &w, i, 0.0, 0, err, errlen);
    if (!rc && !R->n_act) { snprintf(err, errlen, "no section lies under the pantographs at the start"); rc = OLE_EINPUT; }
    if (rc) { ole_cnm_free(w); return rc; }
    route_head_reference(R);
    if ((rc = ole_cnm_start(w, o->panto_z0_m))) { ole_cnm_free(w); return rc; }
    R->h = ole_cnm_step_s(w);
    double t_int = ole_now_s(), t_end = (double)(R->ns - 1) / res->sample_hz;
    rc = cms_sample(R, w, 0, 0.0, 1.0, err, errlen);
    for (long st = 0, k = 1; !rc && (size_t)k < R->ns; st++) {
        double t0 = (double)st * R->h, t1 = (double)(st + 1) * R->h;
        for (int i = 0; i < rt->n_sec && !rc; i++)
            if (!R->sec[i].active && !R->sec[i].done && route_reached(R, i, t1)) {
                double tc = ole_now_s();
                rc = cms_join(R, &w, i, t0, (size_t)k, err, errlen);
                t_int += ole_now_s() - tc;     /* compile time is not integration time */
            }
        if (rc) break;
        if ((rc = ole_cnm_step(w, t1, err, errlen))) {
            size_t len = strlen(err);
            if (len < errlen) snprintf(err + len, errlen - len, " (route: pantograph 0 at chainage %.2f m)", route_xp(R, 0, t1));
            break;
        }
        res->steps++;
        for (int c = 0; c < ole_cnm_count(w); c++) ole_cnm_events(w, c, t0, cms_root, w);
        for (; (size_t)k < R->ns && !rc; k++) {
            double tk = (size_t)k + 1 == R->ns ? t_end : (double)k / res->sample_hz, th = (tk - t0) / R->h;
            if (th > 1 + 1e-9) break;
            rc = cms_sample(R, w, (size_t)k, tk, th, err, errlen);
            if (o->progress) o->progress((double)k / (double)(R->ns - 1), o->progress_ctx);
        }
        ole_cnm_accept(w);
        for (int i = 0; i < rt->n_sec && !rc; i++)
            if (R->sec[i].active && !R->o->all_active && route_passed(R, i, t1)) {
                double tc = ole_now_s();
                rc = cms_leave(R, w, i, t1, err, errlen);
                t_int += ole_now_s() - tc;
            }
    }
    for (int i = 0; i < rt->n_sec && !rc; i++)
        if (R->sec[i].active) rc = cms_leave(R, w, i, t_end, err, errlen);
    long solves, checks;
    ole_cnm_counters(w, &solves, &checks);
    res->factorizations = solves;
    res->t_integration_s = ole_now_s() - t_int;
    res->simulated_s = t_end;
    ole_cnm_free(w);
    return rc;
}
