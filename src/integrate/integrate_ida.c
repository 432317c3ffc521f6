/* integrate_ida.c: the DAE of system.c integrated by SUNDIALS IDA (variable-
 * order BDF, at most 3) with the velocity-eliminating band solver of
 * ida_reduced.c (or, with ida_full_jacobian, SUNDIALS' KLU module on the whole
 * Jacobian), root finding on dropper tension and contact penetration, and output
 * at a fixed rate by IDA's interpolation (IDA_NORMAL to each tout). */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_sparse.h>
#include <sunlinsol/sunlinsol_klu.h>
#include "system/record.h"
#include "integrate/integrate.h"
#include "numeric/nvector_ops.h"
#include "integrate/ida_reduced.h"

/* SUNDIALS' default error handler prints to stderr; the library reports through err instead */
void ole_sundials_quiet(int code, const char *module, const char *function, char *msg, void *data)
{
    (void)code; (void)module; (void)function; (void)msg; (void)data;
}

/* IDA's user data: the system, the tolerances for the error weights, and the side of each
 * event function's hysteresis band (+1 taut / in contact, -1 slack / lost) */
typedef struct {
    const ole_system *s;
    double rtol;
    const double *atol;
    signed char *side;         /* nroots */
    double *band;              /* nroots: half-width of the band, in the event function's unit */
} ida_ud;

static int res_fn(realtype t, N_Vector y, N_Vector yp, N_Vector r, void *ud)
{
    ole_system_residual(((ida_ud *)ud)->s, t, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), N_VGetArrayPointer(r));
    return 0;
}

/* the error weights 1 / (rtol |y_i| + atol_i) of IDASVtolerances, in one pass instead of
 * IDA's four (abs, linear sum, min, inverse: N_VInv and N_VAbs alone took 10 % of a run) */
static int ewt_fn(N_Vector y, N_Vector ewt, void *ud)
{
    const ida_ud *u = ud;
    return ole_nvector_ewt(y, ewt, u->rtol, u->atol);
}

static int jac_fn(realtype t, realtype cj, N_Vector y, N_Vector yp, N_Vector r, SUNMatrix J, void *ud,
                  N_Vector t1, N_Vector t2, N_Vector t3)
{
    const ole_system *s = ((ida_ud *)ud)->s;
    (void)yp; (void)r; (void)t1; (void)t2; (void)t3;
    /* IDA zeroes the matrix, index arrays included, before each call: restore the pattern */
    memcpy(SM_INDEXPTRS_S(J), s->J.colptr, sizeof(sunindextype) * (size_t)(s->J.n + 1));
    memcpy(SM_INDEXVALS_S(J), s->J.rowind, sizeof(sunindextype) * (size_t)s->J.nnz);
    ole_system_jacobian(s, t, cj, N_VGetArrayPointer(y), SM_DATA_S(J));
    return 0;
}

void ole_ida_band_roots(double *g, const signed char *side, const double *band, int nr)
{
    for (int i = 0; i < nr; i++) {
        g[i] += side[i] > 0 ? band[i] : -band[i];
        if (g[i] == 0.0) g[i] = side[i] > 0 ? DBL_MIN : -DBL_MIN;   /* never exactly zero: no crossing */
    }
}

static int root_fn(realtype t, N_Vector y, N_Vector yp, realtype *g, void *ud)
{
    const ida_ud *u = ud;
    (void)yp;
    ole_system_roots(u->s, t, N_VGetArrayPointer(y), g);
    ole_ida_band_roots(g, u->side, u->band, ole_system_nroots(u->s));
    return 0;
}

void ole_ida_bands_of(const ole_system *s, const double *g, signed char *side, double *band)
{
    for (int i = 0, nr = ole_system_nroots(s); i < nr; i++) {
        side[i] = g[i] >= 0 ? 1 : -1;
        band[i] = i < s->nd ? OLE_EVENT_BAND_N
                            : OLE_EVENT_BAND_N / s->m->desc.panto[ole_system_contact_panto(s, i - s->nd)].contact_stiffness_N_m;
    }
}

void ole_ida_root_bands(const ole_system *s, const double *y, signed char *side, double *band)
{
    ole_system_roots(s, 0.0, y, band);
    ole_ida_bands_of(s, band, side, band);
}

/* the bands (a force, as a penetration for the contacts) and the sides at the initial state y */
static int root_bands(ida_ud *u, const ole_system *s, const double *y)
{
    int nr = ole_system_nroots(s);
    u->side = malloc((size_t)(nr > 0 ? nr : 1) * sizeof *u->side);
    u->band = malloc((size_t)(nr > 0 ? nr : 1) * sizeof *u->band);
    if (!u->side || !u->band) return -1;
    ole_ida_root_bands(s, y, u->side, u->band);
    return 0;
}

/* absolute tolerances per kind of unknown: rotations 10x and velocities 1000x
 * the displacement tolerance (m, rad, m/s, rad/s).  Measured on the reference
 * at 300 km/h, rtol 1e-4, atol 1e-6 m: velocities at 100x -> 1000x cut the
 * steps from 24858 to 16109 and move no statistic by more than 0.14 N from the
 * converged answer (rtol 1e-6); rotations also at 100x: 11325 steps but 0.42 N.
 * Rotational velocities at 1e6x (0.1 rad/s at the default atol, as large as the
 * quantity itself): in effect out of the error and Newton tests.  Measured at 300 km/h,
 * rtol 1e-5, atol 1e-7 m, every 1 ms output: with them at 1e4x the largest weighted
 * local error was a rotational velocity within 1 m of the contact point in 7034 of
 * 7200 samples (the kink of the wire under the moving load crossing the elements,
 * which the contact force does not read: it reads displacements and rotations, both
 * still tested; each rotational velocity follows its rotation through the BDF
 * relation).  1e4x -> 1e6x cut the steps from 36495 to 24774 (12.97 -> 7.76 s) and
 * moved the largest error against the converged reference from 0.043 to 0.078 N;
 * 1e9x gave the same steps.  Marking them algebraic for IDASetSuppressAlg instead
 * (error test only) took 17128 steps at rtol 1e-4 against 12304: the Newton test
 * then still iterates on them. */
void ole_ida_atol(const ole_system *s, double atol_m, double *au, double *av, double *az)
{
    const ole_model *m = s->m;
    int P = s->P;
    for (int i = 0; i < m->n_nodes; i++) {
        if (m->nodes[i].dof_u >= 0) { au[m->nodes[i].dof_u] = atol_m; av[m->nodes[i].dof_u] = 1000 * atol_m; }
        if (m->nodes[i].dof_r >= 0) { au[m->nodes[i].dof_r] = 10 * atol_m; av[m->nodes[i].dof_r] = 1e6 * atol_m; }
    }
    for (int i = 0; i < P && az; i++) { az[i] = atol_m; az[P + i] = 1000 * atol_m; }
}

static void set_atol(const ole_system *s, const ole_run_opts *o, double *a)
{
    ole_ida_atol(s, o->atol_m, a, a + s->n, a + 2 * s->n);
}

typedef struct {
    SUNContext ctx;
    N_Vector y, yp, atol;
    SUNMatrix J;
    SUNLinearSolver LS;
    void *ida;
    ida_ud ud;
} ida_t;

static void ida_free(ida_t *w)
{
    if (w->ida) IDAFree(&w->ida);
    if (w->LS) SUNLinSolFree(w->LS);
    if (w->J) SUNMatDestroy(w->J);
    if (w->y) N_VDestroy(w->y);
    if (w->yp) N_VDestroy(w->yp);
    if (w->atol) N_VDestroy(w->atol);
    if (w->ctx) SUNContext_Free(&w->ctx);
    free(w->ud.side);
    free(w->ud.band);
}

static int ida_setup(ida_t *w, const ole_system *s, const ole_run_opts *o, double t_end)
{
    if (SUNContext_Create(NULL, &w->ctx)) return -1;
    w->y = N_VNew_Serial(s->N, w->ctx);
    w->yp = N_VNew_Serial(s->N, w->ctx);
    w->atol = N_VNew_Serial(s->N, w->ctx);
    if (!w->y || !w->yp || !w->atol) return -1;
    ole_nvector_fast(w->y);
    ole_nvector_fast(w->yp);
    ole_nvector_fast(w->atol);
    N_VConst(0.0, w->y);
    N_VConst(0.0, w->yp);
    for (int i = 0; i < s->P; i++) N_VGetArrayPointer(w->y)[2 * s->n + i] = o->panto_z0_m;
    set_atol(s, o, N_VGetArrayPointer(w->atol));
    w->ida = IDACreate(w->ctx);
    if (!w->ida) return -1;
    IDASetErrHandlerFn(w->ida, ole_sundials_quiet, NULL);   /* the library never prints: failures come back as err */
    if (o->ida_full_jacobian) {     /* SUNDIALS' KLU module on the whole Jacobian */
        w->J = SUNSparseMatrix(s->N, s->N, s->J.nnz, CSC_MAT, w->ctx);
        if (!w->J) return -1;
        memcpy(SM_INDEXPTRS_S(w->J), s->J.colptr, sizeof(sunindextype) * (size_t)(s->J.n + 1));
        memcpy(SM_INDEXVALS_S(w->J), s->J.rowind, sizeof(sunindextype) * (size_t)s->J.nnz);
        w->LS = SUNLinSol_KLU(w->y, w->J, w->ctx);
    } else if (ole_ida_reduced_create(s, w->ctx, &w->LS, &w->J)) {
        return -1;
    }
    if (!w->LS) return -1;
    int f = IDAInit(w->ida, res_fn, 0.0, w->y, w->yp);
    w->ud = (ida_ud){ s, o->rtol, N_VGetArrayPointer(w->atol), NULL, NULL };
    if (root_bands(&w->ud, s, N_VGetArrayPointer(w->y))) return -1;
    f |= IDAWFtolerances(w->ida, ewt_fn);
    f |= IDASetUserData(w->ida, &w->ud);
    f |= IDASetLinearSolver(w->ida, w->LS, w->J);
    f |= IDASetJacFn(w->ida, o->ida_full_jacobian ? jac_fn : ole_ida_reduced_jac);
    f |= IDARootInit(w->ida, ole_system_nroots(s), root_fn);
    f |= IDASetNoInactiveRootWarn(w->ida);
    f |= IDASetMaxOrd(w->ida, 3);
    f |= IDASetMaxNumSteps(w->ida, 100000000L);
    f |= IDASetStopTime(w->ida, t_end);
    if (!f && o->panto_z0_m != 0.0) {   /* displaced start: consistent accelerations */
        N_Vector id = N_VClone(w->y);
        N_VConst(1.0, id);
        f |= IDASetId(w->ida, id);
        f |= IDACalcIC(w->ida, IDA_YA_YDP_INIT, 1e-4);
        N_VDestroy(id);
    }
    return f ? -1 : 0;
}

static void counters(ida_t *w, ole_results *r)
{
    long v;
    if (IDAGetNumSteps(w->ida, &v) == 0) r->steps = v;
    if (IDAGetNumResEvals(w->ida, &v) == 0) r->res_evals = v;
    if (IDAGetNumLinSolvSetups(w->ida, &v) == 0) r->factorizations = v;
    if (IDAGetNumJacEvals(w->ida, &v) == 0) r->jac_evals = v;
}

int ole_integrate_ida(const ole_system *s, const ole_run_opts *o, ole_results *r, char *err, size_t errlen)
{
    ida_t w = { 0 };
    double t_end = r->simulated_s, t = 0.0;
    int nr = ole_system_nroots(s), rc = OLE_OK;
    int roots[nr > 0 ? nr : 1];
    if (ida_setup(&w, s, o, t_end)) {
        snprintf(err, errlen, "IDA set-up failed (%d unknowns)", s->N);
        ida_free(&w);
        return OLE_ENUM;
    }
    rc = ole_record_sample(s, r, 0, 0.0, N_VGetArrayPointer(w.y), err, errlen);
    for (size_t k = 1; k < r->n_samples && !rc; ) {
        double tout = (double)k / r->sample_hz;
        if (k == r->n_samples - 1) tout = t_end;
        int f = IDASolve(w.ida, tout, &t, w.y, w.yp, IDA_NORMAL);
        if (f == IDA_ROOT_RETURN) {
            IDAGetRootInfo(w.ida, roots);
            for (int i = 0; i < nr; i++)
                if (roots[i]) {
                    ole_record_root(s, r, t, N_VGetArrayPointer(w.y), i, roots[i]);
                    w.ud.side[i] = roots[i] > 0 ? 1 : -1;
                }
            continue;
        }
        if (f < 0) {
            ole_contact c;
            ole_system_contact(s, 0, t, N_VGetArrayPointer(w.y), &c);
            char *name = IDAGetReturnFlagName(f);
            snprintf(err, errlen, "IDA failed at t = %.6f s, pantograph at x = %.2f m, contact force %.1f N: %s",
                     t, c.x_m, c.force_N, name ? name : "?");
            free(name);
            rc = OLE_ENUM;
            break;
        }
        rc = ole_record_sample(s, r, k, tout, N_VGetArrayPointer(w.y), err, errlen);
        if (o->progress) o->progress((double)k / (double)(r->n_samples - 1), o->progress_ctx);
        k++;
    }
    counters(&w, r);
    ida_free(&w);
    return rc;
}
