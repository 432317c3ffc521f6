/* integrate_modal.c: time integration of the modal system (modal_system.c) by
 * SUNDIALS IDA (F = y' - f(t, y)) or CVODE (BDF on y' = f) through the shared driver
 * (reduced_sundials.c) with the structured Newton solver of modal_system.c: the setup
 * factorizes the small Schur-complement block, the solve is O(m N); or by Newmark
 * (modal_newmark.c).  The basis: computed, or read from the cache (modes_cache.c). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <cblas.h>
#include "system/record.h"
#include "integrate/integrate.h"
#include "integrate/reduced_sundials.h"
#include "reduce/modal_system.h"
#include "reduce/modes_cache.h"
/* ---------------------------------------------------------------- the modal system's table */

/* absolute tolerances: a mode's displacement tolerance is atol_m over its largest
 * translational amplitude, velocities 1000x, as set_atol of integrate_ida.c */
static void set_atol(void *ctx, const ole_run_opts *o, double *a)
{
    const ole_msys *ms = ctx;
    int N = ms->N, P = ms->P;
    for (int k = 0; k < N; k++) {
        double s = ms->umax[k] > 0 ? o->atol_m / ms->umax[k] : o->atol_m;
        a[k] = s;
        a[N + k] = 1000 * s;
    }
    for (int i = 0; i < P; i++) { a[2 * N + i] = o->atol_m; a[2 * N + P + i] = 1000 * o->atol_m; }
}

static void t_rhs(void *c, double t, const double *y, double *f) { ole_msys_rhs(c, t, y, f); }
static void t_residual(void *c, double t, const double *y, const double *yp, double *r) { ole_msys_residual(c, t, y, yp, r); }
static int t_setup(void *c, double t, double cj, const double *y) { return ole_msys_lin_setup(c, t, cj, y); }
static int t_solve(void *c, double *b) { return ole_msys_lin_solve(c, b); }
static void t_roots(void *c, double t, const double *y, double *g) { ole_msys_roots(c, t, y, g); }
static int t_sample(void *c, ole_results *r, size_t k, double t, const double *y, char *err, size_t errlen)
{
    return ole_msys_sample(c, r, k, t, y, err, errlen);
}
static int t_flush(void *c, ole_results *r, char *err, size_t errlen) { return ole_msys_flush(c, r, err, errlen); }
static const double *t_contact_state(void *c, double t, const double *y) { return ole_msys_contact_state(c, t, y); }
static const double *t_full(void *c, double t, const double *y) { return ole_msys_full(c, t, y); }

static int integrate_sundials(ole_msys *ms, const ole_run_opts *o, ole_results *r, int cvode, char *err, size_t errlen)
{
    ole_rsun q = { .ctx = ms, .name = "modal", .s = ms->s, .ny = ms->ny, .zoff = 2 * ms->N, .lin_scale = &ms->lin_scale,
                   .rhs = t_rhs, .residual = t_residual, .lin_setup = t_setup, .lin_solve = t_solve, .roots = t_roots,
                   .atol = set_atol, .sample = t_sample, .flush = t_flush, .contact_state = t_contact_state, .full = t_full,
                   .setups = &ms->setups };
    return ole_rsun_run(&q, o, r, cvode, err, errlen);
}

/* ---------------------------------------------------------------- entry */

static double since(const struct timespec *t0)
{
    struct timespec t1;
    clock_gettime(CLOCK_MONOTONIC, &t1);
    return (double)(t1.tv_sec - t0->tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0->tv_nsec);
}

/* the basis and its static correction vectors, computed (or given: o->modes) */
typedef struct {
    ole_modes own;
    const ole_modes *b;
    int N, ns;
    double *phi_s, *w2_s;
} basis_t;

static void basis_free(basis_t *B)
{
    free(B->phi_s); free(B->w2_s);
    ole_modes_free(&B->own);
    memset(B, 0, sizeof *B);
}

static int modal_basis(const ole_model *m, const ole_run_opts *o, basis_t *B, char *err, size_t errlen)
{
    int rc = OLE_OK;
    B->b = o->modes;
    if (!B->b) {
        ole_slice_opts so = { .progress = o->eigen_progress, .progress_ctx = o->eigen_progress_ctx };
        rc = ole_modes_compute_opts(m, o->n_modes, o->fmax_hz, &so, &B->own, err, errlen);
        if (rc) return rc;
        B->b = &B->own;
    }
    const ole_modes *b = B->b;
    B->N = o->n_modes > 0 ? o->n_modes : (o->fmax_hz > 0 ? ole_modes_count_below(b, o->fmax_hz) : b->n_modes);
    if (B->N > b->n_modes || B->N < 1) {
        snprintf(err, errlen, "modal reduction: %d modes asked, the basis holds %d%s", B->N, b->n_modes,
                 o->fmax_hz > 0 && B->N < 1 ? " (none below the cut-off)" : "");
        return OLE_EINPUT;
    }
    if (o->modal_static) rc = ole_modes_static(m, b, B->N, o->modal_contact_step_m, &B->phi_s, &B->w2_s, &B->ns, err, errlen);
    return rc;
}

/* the modal system and its residual flexibility: from the cache (a hit reads only the rows the
 * system uses), or from the basis computed here (then saved); r->t_eigen_s, r->modes_cache */
static int modal_setup(const ole_system *s, const ole_run_opts *o, ole_results *r, ole_msys *ms, char *err,
                       size_t errlen)
{
    const ole_model *m = s->m;
    struct timespec t0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    r->modes_cache = OLE_MODES_CACHE_OFF;
    uint64_t key = 0;
    int rc = OLE_OK;
    if (!o->modes && o->modes_cache_dir) {
        key = ole_modes_cache_key(m, o->n_modes, o->fmax_hz, o->modal_static, o->modal_contact_step_m);
        int c = ole_modes_cache_load(o->modes_cache_dir, key, s, ms);
        r->modes_cache = c == OLE_CACHE_HIT ? OLE_MODES_CACHE_HIT : c == OLE_CACHE_INVALID ? OLE_MODES_CACHE_STALE
                       : c == OLE_CACHE_FOREIGN ? OLE_MODES_CACHE_FOREIGN : OLE_MODES_CACHE_MISS;
        if (c == OLE_CACHE_HIT) {
            if (o->modal_static && !ms->Fel && (rc = ole_msys_resflex(ms, err, errlen))) ole_msys_free(ms);
            r->t_eigen_s = since(&t0);
            return rc;
        }
    }
    basis_t B = { 0 };
    rc = modal_basis(m, o, &B, err, errlen);
    if (!rc) rc = ole_msys_init(ms, s, B.b, B.N, B.phi_s, B.w2_s, B.ns, err, errlen);
    basis_free(&B);   /* the system holds the rows it reads */
    if (rc) { r->t_eigen_s = since(&t0); return rc; }
    if (o->modal_static) rc = ole_msys_resflex(ms, err, errlen);
    if (!rc && r->modes_cache != OLE_MODES_CACHE_OFF && r->modes_cache != OLE_MODES_CACHE_FOREIGN &&   /* best effort */
        !ole_modes_cache_save(o->modes_cache_dir, key, ms))
        (void)ole_modes_cache_trim(o->modes_cache_dir, o->modes_cache_max_bytes, key);
    if (rc) ole_msys_free(ms);
    r->t_eigen_s = since(&t0);
    return rc;
}

int ole_integrate_modal(const ole_system *s, const ole_run_opts *o, ole_results *r, char *err, size_t errlen)
{
    ole_msys ms;
    int rc = modal_setup(s, o, r, &ms, err, errlen);
    if (!rc) {
        r->n_static = ms.n_static;
        r->n_modes = ms.n_eig;
        r->modes_fmax_hz = sqrt(fmax(ms.w2[ms.n_eig - 1], 0)) / (2 * OLE_PI);
        /* one thread for BLAS in the time loop: its products (nd x N) are too small to share,
         * and a thread hand-over stalls when the cores are busy */
        int nthreads = openblas_get_num_threads();
        openblas_set_num_threads(1);
        switch (o->integrator) {
        case OLE_INT_IDA: rc = integrate_sundials(&ms, o, r, 0, err, errlen); break;
        case OLE_INT_CVODE: rc = integrate_sundials(&ms, o, r, 1, err, errlen); break;
        case OLE_INT_NEWMARK: rc = ole_msys_newmark(&ms, o, r, err, errlen); break;
        default: snprintf(err, errlen, "modal reduction: unknown integrator %d", o->integrator); rc = OLE_EINPUT;
        }
        openblas_set_num_threads(nthreads);
        ole_msys_free(&ms);
    }
    return rc;
}
