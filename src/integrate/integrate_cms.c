/* integrate_cms.c: a run on component modes (cms_system.h): the components built (or read from the
 * basis cache), then the chosen integrator on the reduced system: Newmark (cms_newmark.c), or IDA /
 * CVODE through the shared SUNDIALS driver (reduced_sundials.c) with the structured Newton solver
 * of cms_newton.c. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <cblas.h>
#include "integrate/integrate.h"
#include "integrate/reduced_newmark.h"
#include "integrate/reduced_sundials.h"
#include "base/wallclock.h"

static void t_rhs(void *c, double t, const double *y, double *f) { ole_cnewton *q = c; ole_csys_rhs(q->cs, &q->fm, t, y, f); }
static void t_residual(void *c, double t, const double *y, const double *yp, double *r) { ole_cnewton_residual(c, t, y, yp, r); }
static int t_setup(void *c, double t, double cj, const double *y) { return ole_cnewton_setup(c, t, cj, y); }
static int t_solve(void *c, double *b) { return ole_cnewton_solve(c, b); }
static void t_roots(void *c, double t, const double *y, double *g) { ole_csys_roots(((ole_cnewton *)c)->cs, t, y, g); }
static void t_atol(void *c, const ole_run_opts *o, double *a) { ole_csys_atol(((ole_cnewton *)c)->cs, o, a); }
static int t_sample(void *c, ole_results *r, size_t k, double t, const double *y, char *err, size_t errlen)
{
    return ole_csys_sample(((ole_cnewton *)c)->cs, r, k, t, y, err, errlen);
}
static int t_flush(void *c, ole_results *r, char *err, size_t errlen)
{
    (void)err; (void)errlen;
    ole_csys_flush(((ole_cnewton *)c)->cs, r);
    return OLE_OK;
}
static const double *t_contact_state(void *c, double t, const double *y) { return ole_csys_contact_state(((ole_cnewton *)c)->cs, t, y); }

static int integrate_sundials(ole_csys *cs, const ole_run_opts *o, ole_results *r, int cvode, char *err, size_t errlen)
{
    ole_cnewton q;
    if (ole_cnewton_init(&q, cs, cvode)) {
        snprintf(err, errlen, "component modes: out of memory for the Newton solver");
        return OLE_ENUM;
    }
    ole_rsun t = { .ctx = &q, .name = "component-mode", .s = cs->s, .ny = cs->ny, .zoff = 2 * cs->nx, .lin_scale = &q.lin_scale,
                   .rhs = t_rhs, .residual = t_residual, .lin_setup = t_setup, .lin_solve = t_solve, .roots = t_roots,
                   .atol = t_atol, .sample = t_sample, .flush = t_flush, .contact_state = t_contact_state,
                   .full = t_contact_state, .setups = &q.setups };
    int rc = ole_rsun_run(&t, o, r, cvode, err, errlen);
    ole_cnewton_free(&q);
    return rc;
}

int ole_integrate_cms(const ole_system *s, const ole_run_opts *o, ole_results *r, char *err, size_t errlen)
{
    ole_csys cs;
    /* one thread for BLAS: the components' products are small, and a thread hand-over stalls on a busy machine */
    int nthreads = openblas_get_num_threads();
    openblas_set_num_threads(1);
    double t0 = ole_now_s();
    const ole_cms_opts co = { o->fmax_hz, o->modal_static, o->modal_static, o->modes_cache_dir, o->modes_cache_max_bytes };
    int rc = ole_csys_init(&cs, s, &co, err, errlen);
    r->t_eigen_s = ole_now_s() - t0;
    if (!rc) {
        const ole_cms *c = &cs.c;
        double w2 = 0;
        for (int k = 0; k < c->n_cls; k++)
            if (c->cl[k].n_eig) w2 = fmax(w2, c->cl[k].w2[c->cl[k].n_eig - 1]);
        r->n_modes = c->n_eig;
        r->n_static = c->n_static;
        r->modes_fmax_hz = sqrt(w2) / (2 * OLE_PI);
        r->cms_components = c->n_cls;
        r->cms_interface = c->nB;
        r->cms_cache_hits = c->n_cached;
        r->modes_cache = !o->modes_cache_dir ? OLE_MODES_CACHE_OFF : c->n_foreign ? OLE_MODES_CACHE_FOREIGN : c->n_stale ? OLE_MODES_CACHE_STALE
                       : c->n_cached == c->n_cls ? OLE_MODES_CACHE_HIT : OLE_MODES_CACHE_MISS;
        switch (o->integrator) {
        case OLE_INT_NEWMARK: rc = ole_csys_newmark(&cs, o, r, err, errlen); break;
        case OLE_INT_IDA: rc = integrate_sundials(&cs, o, r, 0, err, errlen); break;
        case OLE_INT_CVODE: rc = integrate_sundials(&cs, o, r, 1, err, errlen); break;
        default: snprintf(err, errlen, "component modes: unknown integrator %d", o->integrator); rc = OLE_EINPUT;
        }
        ole_csys_free(&cs);
    }
    openblas_set_num_threads(nthreads);
    return rc;
}
