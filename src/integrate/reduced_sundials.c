/* reduced_sundials.c: SUNDIALS IDA (F(t, y, y') = 0) or CVODE (BDF on y' = f) on a reduced model
 * (reduced_sundials.h), both with the model's structured Newton solver behind a custom
 * SUNLinearSolver (type DIRECT) and a custom SUNMatrix that carries no entries: the Jacobian
 * callback (IDA) or linear-system callback (CVODE) factorizes, the solve is the model's.  Same output
 * rate, events (with the full IDA's hysteresis band) and order limit (3) as integrate_ida.c. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <ida/ida.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include "system/record.h"
#include "integrate/integrate.h"
#include "integrate/reduced_sundials.h"
#include "numeric/nvector_ops.h"

/* ---------------------------------------------------------------- SUNDIALS glue */

typedef struct {
    const ole_rsun *q;         /* *q->lin_scale: CVODE's A = I - gamma J = gamma (cj I - J): b is scaled by cj = 1/gamma */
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
    for (int i = 0; i < c->q->ny; i++) xd[i] = *c->q->lin_scale * bd[i];
    return c->q->lin_solve(c->q->ctx, xd) ? SUNLS_PACKAGE_FAIL_REC : SUNLS_SUCCESS;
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

/* the driver's state: the table, the event functions' sides and hysteresis bands (IDA and CVODE) */
typedef struct {
    const ole_rsun *q;
    signed char *ev_side;
    double *ev_band;
} drv_user;

static int ida_res(realtype t, N_Vector y, N_Vector yp, N_Vector r, void *ud)
{
    const ole_rsun *q = ((drv_user *)ud)->q;
    q->residual(q->ctx, t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), N_VGetArrayPointer(r));
    return 0;
}

static int ida_jac(realtype t, realtype cj, N_Vector y, N_Vector yp, N_Vector r, SUNMatrix J, void *ud,
                   N_Vector t1, N_Vector t2, N_Vector t3)
{
    (void)yp; (void)r; (void)J; (void)t1; (void)t2; (void)t3;
    const ole_rsun *q = ((drv_user *)ud)->q;
    return q->lin_setup(q->ctx, t, cj, N_VGetArrayPointer(y)) ? 1 : 0;
}

/* the event functions, moved by the hysteresis band away from their sides (as integrate_ida.c) */
static void banded_roots(drv_user *u, double t, const double *y, double *g)
{
    u->q->roots(u->q->ctx, t, y, g);
    if (u->ev_side) ole_ida_band_roots(g, u->ev_side, u->ev_band, ole_system_nroots(u->q->s));
}

static int ida_root(realtype t, N_Vector y, N_Vector yp, realtype *g, void *ud)
{
    (void)yp;
    banded_roots(ud, t, N_VGetArrayPointer(y), g);
    return 0;
}

static int cv_rhs(realtype t, N_Vector y, N_Vector f, void *ud)
{
    const ole_rsun *q = ((drv_user *)ud)->q;
    q->rhs(q->ctx, t, N_VGetArrayPointer(y), N_VGetArrayPointer(f));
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
    const ole_rsun *q = ((drv_user *)ud)->q;
    *q->lin_scale = 1.0 / gamma;
    *jcur = SUNTRUE;
    return q->lin_setup(q->ctx, t, 1.0 / gamma, N_VGetArrayPointer(y)) ? 1 : 0;
}

typedef struct {
    SUNContext ctx;
    N_Vector y, yp, atol;
    SUNMatrix J;
    SUNLinearSolver LS;
    ls_content lc;
    drv_user u;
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

static int drv_setup(drv_t *w, const ole_rsun *q, const ole_run_opts *o, double t_end, int nr)
{
    if (SUNContext_Create(NULL, &w->ctx)) return -1;
    w->y = N_VNew_Serial(q->ny, w->ctx);
    w->yp = N_VNew_Serial(q->ny, w->ctx);
    w->atol = N_VNew_Serial(q->ny, w->ctx);
    w->J = mat_new(w->ctx);
    w->lc.q = q;
    w->u.q = q;
    *q->lin_scale = 1.0;
    w->LS = ls_new(w->ctx, &w->lc);
    if (!w->y || !w->yp || !w->atol || !w->J || !w->LS) return -1;
    ole_nvector_fast(w->y);
    ole_nvector_fast(w->yp);
    ole_nvector_fast(w->atol);
    N_VConst(0.0, w->y);
    for (int i = 0; i < q->s->P; i++) N_VGetArrayPointer(w->y)[q->zoff + i] = o->panto_z0_m;
    q->rhs(q->ctx, 0.0, N_VGetArrayPointer(w->y), N_VGetArrayPointer(w->yp));   /* consistent: y' = f(y) */
    q->atol(q->ctx, o, N_VGetArrayPointer(w->atol));
    int f;
    if (w->cvode) {
        w->mem = CVodeCreate(CV_BDF, w->ctx);
        if (!w->mem) return -1;
        CVodeSetErrHandlerFn(w->mem, ole_sundials_quiet, NULL);   /* no printing: failures come back as err */
        f = CVodeInit(w->mem, cv_rhs, 0.0, w->y);
        f |= CVodeSVtolerances(w->mem, o->rtol, w->atol);
        f |= CVodeSetUserData(w->mem, &w->u);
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
        f |= IDASetUserData(w->mem, &w->u);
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

static void drv_counters(drv_t *w, const ole_rsun *q, ole_results *r)
{
    long v;
    if (w->cvode) {
        if (CVodeGetNumSteps(w->mem, &v) == 0) r->steps = v;
        if (CVodeGetNumRhsEvals(w->mem, &v) == 0) r->res_evals = v;
    } else {
        if (IDAGetNumSteps(w->mem, &v) == 0) r->steps = v;
        if (IDAGetNumResEvals(w->mem, &v) == 0) r->res_evals = v;
    }
    r->jac_evals = r->factorizations = *q->setups;
}

int ole_rsun_run(const ole_rsun *q, const ole_run_opts *o, ole_results *r, int cvode, char *err, size_t errlen)
{
    const ole_system *s = q->s;
    drv_t w = { 0 };
    w.cvode = cvode;
    double t_end = r->simulated_s, t = 0.0;
    int nr = ole_system_nroots(s), rc = OLE_OK;
    int roots[nr > 0 ? nr : 1];
    const char *who = cvode ? "CVODE" : "IDA";
    if (drv_setup(&w, q, o, t_end, nr)) {
        snprintf(err, errlen, "%s %s set-up failed (%d unknowns)", q->name, who, q->ny);
        drv_free(&w);
        return OLE_ENUM;
    }
    double *y = N_VGetArrayPointer(w.y);
    /* the event bands at the initial state (IDA and CVODE; Newmark locates sign changes itself) */
    signed char *side = malloc((size_t)(nr > 0 ? nr : 1));
    double *band = malloc(sizeof(double) * (size_t)(nr > 0 ? nr : 1));
    if (!side || !band) {
        free(side); free(band);
        drv_free(&w);
        snprintf(err, errlen, "%s %s: out of memory", q->name, who);
        return OLE_ENUM;
    }
    q->roots(q->ctx, 0.0, y, band);
    ole_ida_bands_of(s, band, side, band);
    w.u.ev_side = side;
    w.u.ev_band = band;
    rc = q->sample(q->ctx, r, 0, 0.0, y, err, errlen);
    for (size_t k = 1; k < r->n_samples && !rc; ) {
        double tout = (double)k / r->sample_hz;
        if (k == r->n_samples - 1) tout = t_end;
        int f = cvode ? CVode(w.mem, tout, w.y, &t, CV_NORMAL) : IDASolve(w.mem, tout, &t, w.y, w.yp, IDA_NORMAL);
        if (f == (cvode ? CV_ROOT_RETURN : IDA_ROOT_RETURN)) {
            if (cvode) CVodeGetRootInfo(w.mem, roots); else IDAGetRootInfo(w.mem, roots);
            const double *yf = q->contact_state(q->ctx, t, y);   /* all ole_record_root reads */
            for (int i = 0; i < nr; i++)
                if (roots[i]) {
                    ole_record_root(s, r, t, yf, i, roots[i]);
                    side[i] = roots[i] > 0 ? 1 : -1;
                }
            continue;
        }
        if (f < 0) {
            ole_contact c;
            ole_system_contact(s, 0, t, q->full(q->ctx, t, y), &c);
            char *name = cvode ? CVodeGetReturnFlagName(f) : IDAGetReturnFlagName(f);
            snprintf(err, errlen, "%s %s failed at t = %.6f s, pantograph at x = %.2f m, contact force %.1f N: %s",
                     q->name, who, t, c.x_m, c.force_N, name ? name : "?");
            free(name);
            rc = OLE_ENUM;
            break;
        }
        rc = q->sample(q->ctx, r, k, tout, y, err, errlen);
        if (o->progress) o->progress((double)k / (double)(r->n_samples - 1), o->progress_ctx);
        k++;
    }
    if (!rc) rc = q->flush(q->ctx, r, err, errlen);
    drv_counters(&w, q, r);
    drv_free(&w);
    free(side); free(band);
    return rc;
}

