/* route_cms.c: a route's run with every tension section reduced by component modes (--reduction cms):
 * route.c's time loop with the component-mode Newmark stepper over the active sections (cms_newmark.c's
 * ole_cnm: each section's own block solver and low-rank members, one small system with the pantographs);
 * each section's record from its reduced system, its components shared with every identical span of the
 * route through the basis cache. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "system/record.h"
#include "integrate/route.h"
#include "integrate/reduced_newmark.h"

static int cnm_index(const ole_cnm *w, const rsec *q)
{
    for (int k = 0; k < ole_cnm_count(w); k++) if (ole_cnm_owner(w, k) == q) return k;
    return -1;
}

static int cms_join(rrun *R, void **wp, int i, double t_on, size_t k0, char *err, size_t errlen)
{
    ole_cnm **w = (ole_cnm **)wp;
    int rc = route_join(R, i, t_on, k0, err, errlen);
    rsec *q = &R->sec[i];
    if (!rc && !*w) rc = ole_cnm_create(w, &R->o->o, err, errlen);
    if (!rc) rc = ole_cnm_add(*w, q->red, q, 1, err, errlen);
    return rc;
}

static int cms_leave(rrun *R, void *w, int i, double t_off, char *err, size_t errlen)
{
    int k = cnm_index(w, &R->sec[i]);
    if (k >= 0) ole_cnm_remove(w, k);   /* before the section (its reduced system) is freed */
    return route_leave(R, i, t_off, err, errlen);
}

static int cms_sample(rrun *R, void *w, size_t k, double tk, double th, char *err, size_t errlen)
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

static int cms_start(rrun *R, void *w, char *err, size_t errlen)
{
    (void)err; (void)errlen;
    return ole_cnm_start(w, R->o->o.panto_z0_m);
}

static int cms_step(rrun *R, void *w, double t1, char *err, size_t errlen) { (void)R; return ole_cnm_step(w, t1, err, errlen); }

static void cms_events(rrun *R, void *w, double t0)
{
    (void)R;
    for (int c = 0; c < ole_cnm_count(w); c++) ole_cnm_events(w, c, t0, cms_root, w);
}

static void cms_accept(void *w, double t1) { (void)t1; ole_cnm_accept(w); }
static double cms_step_s(const void *w) { return ole_cnm_step_s(w); }

const route_stepper route_cms_stepper = { cms_join, cms_leave, cms_start, cms_step, cms_events, cms_sample, cms_accept, cms_step_s };

void route_cms_free(void *w, ole_route_results *res)
{
    long solves, checks;
    ole_cnm_counters(w, &solves, &checks);
    res->factorizations = solves;
    ole_cnm_free(w);
}
