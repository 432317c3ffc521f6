/* integrate_modal.c: time integration of the modal system (modal_system.c) by
 * SUNDIALS IDA (F = y' - f(t, y)) or CVODE (BDF on y' = f), both with the
 * structured Newton solver of modal_system.c behind a custom SUNLinearSolver
 * (type DIRECT) and a custom SUNMatrix that carries no entries: the Jacobian
 * callback (IDA) or linear-system callback (CVODE) factorizes the small
 * Schur-complement block, the solve is O(m N).  Same output rate, events and
 * order limit (3) as integrate_ida.c.  Newmark (average acceleration, fixed
 * step) on the same equations reuses the structured solver with cj = 2/h. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <ida/ida.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <cblas.h>
#include "system/record.h"
#include "integrate/integrate.h"
#include "reduce/modal_system.h"
#include "reduce/modes_cache.h"
#include "numeric/nvector_ops.h"
/* ---------------------------------------------------------------- SUNDIALS glue */

typedef struct {
    ole_msys *ms;              /* ms->lin_scale: CVODE's A = I - gamma J = gamma (cj I - J): b is scaled by cj = 1/gamma */
} ls_content;

static SUNMatrix_ID mat_id(SUNMatrix A) { (void)A; return SUNMATRIX_CUSTOM; }
static int mat_zero(SUNMatrix A) { (void)A; return 0; }
static void mat_destroy(SUNMatrix A) { SUNMatFreeEmpty(A); }

static SUNMatrix mat_new(SUNContext ctx)
{
    SUNMatrix A = SUNMatNewEmpty(ctx);
    if (!A) return NULL;
    A->ops->getid = mat_id;
    A->ops->zero = mat_zero;
    A->ops->destroy = mat_destroy;
    return A;
}

static SUNLinearSolver_Type ls_type(SUNLinearSolver S) { (void)S; return SUNLINEARSOLVER_DIRECT; }
static SUNLinearSolver_ID ls_id(SUNLinearSolver S) { (void)S; return SUNLINEARSOLVER_CUSTOM; }
static int ls_setup(SUNLinearSolver S, SUNMatrix A) { (void)S; (void)A; return SUNLS_SUCCESS; }

static int ls_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, realtype tol)
{
    ls_content *c = S->content;
    (void)A; (void)tol;
    double *xd = N_VGetArrayPointer(x);
    const double *bd = N_VGetArrayPointer(b);
    for (int i = 0; i < c->ms->ny; i++) xd[i] = c->ms->lin_scale * bd[i];
    return ole_msys_lin_solve(c->ms, xd) ? SUNLS_PACKAGE_FAIL_REC : SUNLS_SUCCESS;
}

static int ls_free(SUNLinearSolver S)
{
    S->content = NULL;
    SUNLinSolFreeEmpty(S);
    return 0;
}

static SUNLinearSolver ls_new(SUNContext ctx, ls_content *c)
{
    SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
    if (!S) return NULL;
    S->content = c;
    S->ops->gettype = ls_type;
    S->ops->getid = ls_id;
    S->ops->setup = ls_setup;
    S->ops->solve = ls_solve;
    S->ops->free = ls_free;
    return S;
}

/* absolute tolerances: a mode's displacement tolerance is atol_m over its largest
 * translational amplitude, velocities 1000x, as set_atol of integrate_ida.c */
static void set_atol(const ole_msys *ms, const ole_run_opts *o, double *a)
{
    int N = ms->N, P = ms->P;
    for (int k = 0; k < N; k++) {
        double s = ms->umax[k] > 0 ? o->atol_m / ms->umax[k] : o->atol_m;
        a[k] = s;
        a[N + k] = 1000 * s;
    }
    for (int i = 0; i < P; i++) { a[2 * N + i] = o->atol_m; a[2 * N + P + i] = 1000 * o->atol_m; }
}

static int ida_res(realtype t, N_Vector y, N_Vector yp, N_Vector r, void *ud)
{
    ole_msys_residual(ud, t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), N_VGetArrayPointer(r));
    return 0;
}

static int ida_jac(realtype t, realtype cj, N_Vector y, N_Vector yp, N_Vector r, SUNMatrix J, void *ud,
                   N_Vector t1, N_Vector t2, N_Vector t3)
{
    (void)yp; (void)r; (void)J; (void)t1; (void)t2; (void)t3;
    return ole_msys_lin_setup(ud, t, cj, N_VGetArrayPointer(y)) ? 1 : 0;
}

/* the event functions, moved by the hysteresis band away from their sides (as integrate_ida.c) */
static void banded_roots(ole_msys *ms, double t, const double *y, double *g)
{
    ole_msys_roots(ms, t, y, g);
    if (ms->ev_side) ole_ida_band_roots(g, ms->ev_side, ms->ev_band, ms->nd + ms->nct);
}

static int ida_root(realtype t, N_Vector y, N_Vector yp, realtype *g, void *ud)
{
    (void)yp;
    banded_roots(ud, t, N_VGetArrayPointer(y), g);
    return 0;
}

static int cv_rhs(realtype t, N_Vector y, N_Vector f, void *ud)
{
    ole_msys_rhs(ud, t, N_VGetArrayPointer(y), N_VGetArrayPointer(f));
    return 0;
}

static int cv_root(realtype t, N_Vector y, realtype *g, void *ud)
{
    banded_roots(ud, t, N_VGetArrayPointer(y), g);
    return 0;
}

static int cv_linsys(realtype t, N_Vector y, N_Vector fy, SUNMatrix A, booleantype jok, booleantype *jcur,
                     realtype gamma, void *ud, N_Vector t1, N_Vector t2, N_Vector t3)
{
    (void)fy; (void)A; (void)jok; (void)t1; (void)t2; (void)t3;
    ((ole_msys *)ud)->lin_scale = 1.0 / gamma;
    *jcur = SUNTRUE;
    return ole_msys_lin_setup(ud, t, 1.0 / gamma, N_VGetArrayPointer(y)) ? 1 : 0;
}

typedef struct {
    SUNContext ctx;
    N_Vector y, yp, atol;
    SUNMatrix J;
    SUNLinearSolver LS;
    ls_content lc;
    void *mem;
    int cvode;
} drv_t;

static void drv_free(drv_t *w)
{
    if (w->mem) { if (w->cvode) CVodeFree(&w->mem); else IDAFree(&w->mem); }
    if (w->LS) SUNLinSolFree(w->LS);
    if (w->J) SUNMatDestroy(w->J);
    if (w->y) N_VDestroy(w->y);
    if (w->yp) N_VDestroy(w->yp);
    if (w->atol) N_VDestroy(w->atol);
    if (w->ctx) SUNContext_Free(&w->ctx);
}

static int drv_setup(drv_t *w, ole_msys *ms, const ole_run_opts *o, double t_end, int nr)
{
    if (SUNContext_Create(NULL, &w->ctx)) return -1;
    w->y = N_VNew_Serial(ms->ny, w->ctx);
    w->yp = N_VNew_Serial(ms->ny, w->ctx);
    w->atol = N_VNew_Serial(ms->ny, w->ctx);
    w->J = mat_new(w->ctx);
    w->lc.ms = ms;
    ms->lin_scale = 1.0;
    w->LS = ls_new(w->ctx, &w->lc);
    if (!w->y || !w->yp || !w->atol || !w->J || !w->LS) return -1;
    ole_nvector_fast(w->y);
    ole_nvector_fast(w->yp);
    ole_nvector_fast(w->atol);
    N_VConst(0.0, w->y);
    for (int i = 0; i < ms->P; i++) N_VGetArrayPointer(w->y)[2 * ms->N + i] = o->panto_z0_m;
    ole_msys_rhs(ms, 0.0, N_VGetArrayPointer(w->y), N_VGetArrayPointer(w->yp));   /* consistent: explicit form */
    set_atol(ms, o, N_VGetArrayPointer(w->atol));
    int f;
    if (w->cvode) {
        w->mem = CVodeCreate(CV_BDF, w->ctx);
        if (!w->mem) return -1;
        CVodeSetErrHandlerFn(w->mem, ole_sundials_quiet, NULL);   /* no printing: failures come back as err */
        f = CVodeInit(w->mem, cv_rhs, 0.0, w->y);
        f |= CVodeSVtolerances(w->mem, o->rtol, w->atol);
        f |= CVodeSetUserData(w->mem, ms);
        f |= CVodeSetLinearSolver(w->mem, w->LS, w->J);
        f |= CVodeSetLinSysFn(w->mem, cv_linsys);
        f |= CVodeRootInit(w->mem, nr, cv_root);
        f |= CVodeSetNoInactiveRootWarn(w->mem);
        f |= CVodeSetMaxOrd(w->mem, 3);
        f |= CVodeSetMaxNumSteps(w->mem, 100000000L);
        f |= CVodeSetStopTime(w->mem, t_end);
    } else {
        w->mem = IDACreate(w->ctx);
        if (!w->mem) return -1;
        IDASetErrHandlerFn(w->mem, ole_sundials_quiet, NULL);
        f = IDAInit(w->mem, ida_res, 0.0, w->y, w->yp);
        f |= IDASVtolerances(w->mem, o->rtol, w->atol);
        f |= IDASetUserData(w->mem, ms);
        f |= IDASetLinearSolver(w->mem, w->LS, w->J);
        f |= IDASetJacFn(w->mem, ida_jac);
        f |= IDARootInit(w->mem, nr, ida_root);
        f |= IDASetNoInactiveRootWarn(w->mem);
        f |= IDASetMaxOrd(w->mem, 3);
        f |= IDASetMaxNumSteps(w->mem, 100000000L);
        f |= IDASetStopTime(w->mem, t_end);
    }
    return f ? -1 : 0;
}

static void drv_counters(drv_t *w, ole_msys *ms, ole_results *r)
{
    long v;
    if (w->cvode) {
        if (CVodeGetNumSteps(w->mem, &v) == 0) r->steps = v;
        if (CVodeGetNumRhsEvals(w->mem, &v) == 0) r->res_evals = v;
    } else {
        if (IDAGetNumSteps(w->mem, &v) == 0) r->steps = v;
        if (IDAGetNumResEvals(w->mem, &v) == 0) r->res_evals = v;
    }
    r->jac_evals = r->factorizations = ms->setups;
}

static int integrate_sundials(ole_msys *ms, const ole_run_opts *o, ole_results *r, int cvode, char *err, size_t errlen)
{
    const ole_system *s = ms->s;
    drv_t w = { 0 };
    w.cvode = cvode;
    double t_end = r->simulated_s, t = 0.0;
    int nr = ole_system_nroots(s), rc = OLE_OK;
    int roots[nr > 0 ? nr : 1];
    const char *who = cvode ? "CVODE" : "IDA";
    if (drv_setup(&w, ms, o, t_end, nr)) {
        snprintf(err, errlen, "modal %s set-up failed (%d unknowns)", who, ms->ny);
        drv_free(&w);
        return OLE_ENUM;
    }
    double *y = N_VGetArrayPointer(w.y);
    /* the event bands at the initial state (IDA and CVODE; Newmark locates sign changes itself) */
    ms->ev_side = malloc((size_t)(nr > 0 ? nr : 1));
    ms->ev_band = malloc(sizeof(double) * (size_t)(nr > 0 ? nr : 1));
    if (!ms->ev_side || !ms->ev_band) {
        free(ms->ev_side); free(ms->ev_band); ms->ev_side = NULL; ms->ev_band = NULL;
        drv_free(&w);
        snprintf(err, errlen, "modal %s: out of memory", who);
        return OLE_ENUM;
    }
    ole_msys_roots(ms, 0.0, y, ms->ev_band);
    ole_ida_bands_of(s, ms->ev_band, ms->ev_side, ms->ev_band);
    rc = ole_msys_sample(ms, r, 0, 0.0, y, err, errlen);
    for (size_t k = 1; k < r->n_samples && !rc; ) {
        double tout = (double)k / r->sample_hz;
        if (k == r->n_samples - 1) tout = t_end;
        int f = cvode ? CVode(w.mem, tout, w.y, &t, CV_NORMAL) : IDASolve(w.mem, tout, &t, w.y, w.yp, IDA_NORMAL);
        if (f == (cvode ? CV_ROOT_RETURN : IDA_ROOT_RETURN)) {
            if (cvode) CVodeGetRootInfo(w.mem, roots); else IDAGetRootInfo(w.mem, roots);
            const double *yf = ole_msys_contact_state(ms, t, y);   /* all ole_record_root reads */
            for (int i = 0; i < nr; i++)
                if (roots[i]) {
                    ole_record_root(s, r, t, yf, i, roots[i]);
                    ms->ev_side[i] = roots[i] > 0 ? 1 : -1;
                }
            continue;
        }
        if (f < 0) {
            ole_contact c;
            ole_system_contact(s, 0, t, ole_msys_full(ms, t, y), &c);
            char *name = cvode ? CVodeGetReturnFlagName(f) : IDAGetReturnFlagName(f);
            snprintf(err, errlen, "modal %s failed at t = %.6f s, pantograph at x = %.2f m, contact force %.1f N: %s",
                     who, t, c.x_m, c.force_N, name ? name : "?");
            free(name);
            rc = OLE_ENUM;
            break;
        }
        rc = ole_msys_sample(ms, r, k, tout, y, err, errlen);
        if (o->progress) o->progress((double)k / (double)(r->n_samples - 1), o->progress_ctx);
        k++;
    }
    if (!rc) rc = ole_msys_flush(ms, r, err, errlen);
    drv_counters(&w, ms, r);
    drv_free(&w);
    free(ms->ev_side); free(ms->ev_band);
    ms->ev_side = NULL; ms->ev_band = NULL;
    return rc;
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
