/* route_ida.c: a route's run with SUNDIALS IDA (route.h).  IDA's vector holds the active
 * sections' displacements and velocities, [u_1, v_1, u_2, v_2, ..., z, zd], one block per
 * section in the order they joined, the pantographs last; the residual is system.c's per
 * section, the pantograph rows with the sum of the contact forces over the wires.  The Newton
 * systems are solved as ida_reduced.c does for one catenary, section by section: eliminate the
 * velocities, factor each section's K + cj C + cj^2 M (slack droppers and contact springs in it)
 * by band, and condense the pantographs onto one P x P Schur complement
 *   S = A_zz - sum_c W_c^T D_c^-1 Z_c.
 * When a section joins or leaves (checked at each output sample) IDA restarts from the current
 * state with the new set: the kept sections' state and derivatives, the new one at rest. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include "numeric/band.h"
#include "system/record.h"
#include "integrate/integrate.h"
#include "numeric/nvector_ops.h"
#include "integrate/route.h"
#include "numeric/linsolve.h"
#include "integrate/ida_reduced.h"
#include "base/wallclock.h"

#define RI_MAXP (OLE_MAX_PANTO * OLE_MAX_PMASS)

typedef struct {          /* one active section in IDA's vector */
    rsec *q;
    const ole_system *s;
    int n, off, goff, nr; /* its u at off, v at off + n; its event functions at goff */
    double *yc, *ypc;     /* its full-layout state (system.h) */
    double *Jval, *D, *L, *Z, *W, *rr;
    int64_t zr[OLE_MAX_CT][2], wr[OLE_MAX_CT][2];
    int cdof[OLE_MAX_CT][4];
    double acz[OLE_MAX_CT][4], azc[OLE_MAX_CT][4];
} ri_cat;

typedef struct {
    rrun *R;
    int nc, P, np, N, nr, zo;   /* sections, pantograph masses, pantographs, unknowns, events, offset of z */
    ri_cat c[ROUTE_MAX_ACTIVE];
    double rtol;
    signed char *side;
    double *band, *g;
    double S[RI_MAXP * RI_MAXP], Sf[RI_MAXP * RI_MAXP], rz[RI_MAXP], cj;
    int piv[RI_MAXP], ok;
    SUNContext ctx;
    N_Vector y, yp, atol;
    SUNMatrix A;
    SUNLinearSolver LS;
    void *ida;
    long steps, res_evals, setups;
} ri_t;

/* section c's full-layout state from IDA's vector */
static void gather(const ri_t *w, ri_cat *c, const double *y, double *yc)
{
    memcpy(yc, y + c->off, sizeof(double) * (size_t)(2 * c->n));
    memcpy(yc + 2 * c->n, y + w->zo, sizeof(double) * (size_t)(2 * w->P));
}

static int res_fn(realtype t, N_Vector yv, N_Vector ypv, N_Vector rv, void *ud)
{
    ri_t *w = ud;
    const double *y = N_VGetArrayPointer(yv), *yp = N_VGetArrayPointer(ypv);
    double *r = N_VGetArrayPointer(rv), fc[OLE_MAX_PANTO] = { 0 };
    for (int k = 0; k < w->nc; k++) {
        ri_cat *c = &w->c[k];
        int n = c->n, o = c->off;
        double f[OLE_MAX_PANTO];
        gather(w, c, y, c->yc);
        for (int i = 0; i < n; i++) r[o + i] = yp[o + i] - y[o + n + i];
        ole_system_catenary_rows(c->s, t, c->yc, yp + o + n, r + o + n, f);
        for (int p = 0; p < w->np; p++) fc[p] += f[p];
    }
    int P = w->P, zo = w->zo;
    for (int i = 0; i < P; i++) r[zo + i] = yp[zo + i] - y[zo + P + i];
    ole_system_panto_rows(w->c[0].s, t, fc, w->c[0].yc, yp + zo + P, r + zo + P);
    w->res_evals++;
    return 0;
}

static int ewt_fn(N_Vector y, N_Vector ewt, void *ud)
{
    const ri_t *w = ud;
    return ole_nvector_ewt(y, ewt, w->rtol, N_VGetArrayPointer(w->atol));
}

static int root_fn(realtype t, N_Vector yv, N_Vector ypv, realtype *g, void *ud)
{
    ri_t *w = ud;
    (void)ypv;
    for (int k = 0; k < w->nc; k++) {
        ri_cat *c = &w->c[k];
        gather(w, c, N_VGetArrayPointer(yv), c->yc);
        ole_system_roots(c->s, t, c->yc, g + c->goff);
    }
    ole_ida_band_roots(g, w->side, w->band, w->nr);
    return 0;
}

/* ---- the Newton systems: J = dF/dy + cj dF/dy' at (t, y), section by section */
static int jac_fn(realtype t, realtype cj, N_Vector yv, N_Vector ypv, N_Vector res, SUNMatrix J, void *ud,
                  N_Vector t1, N_Vector t2, N_Vector t3)
{
    ri_t *w = ud;
    int P = w->P, pw = 2 * P;
    (void)ypv; (void)res; (void)J; (void)t1; (void)t2; (void)t3;
    w->cj = cj;
    for (int k = 0; k < w->nc; k++) {
        ri_cat *c = &w->c[k];
        const ole_system *s = c->s;
        const ole_csc *K = &s->m->K;
        gather(w, c, N_VGetArrayPointer(yv), c->yc);
        ole_system_jacobian(s, t, cj, c->yc, c->Jval);
        const double *Jv = c->Jval;
        memset(c->D, 0, sizeof *c->D * ole_band_dsize(&s->band));
        for (int64_t p = 0; p < K->nnz; p++)
            if (s->band_map[p] >= 0) c->D[s->band_map[p]] = Jv[s->pos_Kvu[p]] + cj * Jv[s->pos_Kvv[p]];
        double kc[OLE_MAX_CT];
        ole_ida_cat_couplings(s, t, c->yc, c->cdof, c->acz, c->azc, kc);
        /* the head row: the chain and this section's springs from the first section's Jacobian, the others'
         * springs added */
        for (int p = 0; k > 0 && p < s->nct; p++) {
            int h = s->zoff[ole_system_contact_panto(s, p)];
            if (kc[p] > 0) w->S[h * P + h] += kc[p];
        }
        if (k == 0)
            for (int a = 0; a < P; a++)
                for (int b = 0; b < P; b++)
                    w->S[a * P + b] = Jv[s->pos_pp[(P + a) * pw + b]] + cj * Jv[s->pos_pp[(P + a) * pw + P + b]];
    }
    return 0;
}

#define RI(S) ((ri_t *)(S)->content)

/* the view of section c's catenary block (ida_reduced.h) */
static ole_ida_cat cat_of(ri_cat *c)
{
    ole_ida_cat v = { c->s, c->D, c->L, c->Z, c->W, c->zr, c->wr, c->cdof, c->acz, c->azc };
    return v;
}

static int ls_setup(SUNLinearSolver S, SUNMatrix A)
{
    ri_t *w = RI(S);
    int P = w->P;
    (void)A;
    w->ok = 0;
    w->setups++;
    memcpy(w->Sf, w->S, sizeof(double) * (size_t)(P * P));
    for (int k = 0; k < w->nc; k++) {
        ole_ida_cat c = cat_of(&w->c[k]);
        if (ole_ida_cat_schur(&c, w->Sf, P)) return 1;
    }
    if (P && ole_lu_factor(P, w->Sf, w->piv)) return 1;
    w->ok = 1;
    return 0;
}

static int ls_solve(SUNLinearSolver S, SUNMatrix A, N_Vector xv, N_Vector bv, realtype tol)
{
    ri_t *w = RI(S);
    const double *b = N_VGetArrayPointer(bv);
    double *x = N_VGetArrayPointer(xv), cj = w->cj, *rz = w->rz;
    int P = w->P, pw = 2 * P, zo = w->zo;
    (void)A; (void)tol;
    if (!w->ok) return -1;
    for (int k = 0; k < w->nc; k++) {      /* upwards: r_c = b_v + B_uv b_u, y = U^-1 r_c */
        ole_ida_cat c = cat_of(&w->c[k]);
        ole_ida_cat_up(&c, cj, b + w->c[k].off, w->c[k].rr);
    }
    const ole_system *s0 = w->c[0].s;
    for (int a = 0; a < P; a++) {          /* b_zd + B_zz b_z */
        rz[a] = b[zo + P + a];
        for (int j = 0; j < P; j++) rz[a] += w->c[0].Jval[s0->pos_pp[(P + a) * pw + P + j]] * b[zo + j];
    }
    for (int k = 0; k < w->nc; k++) {      /* r_z - W^T D^-1 y */
        ole_ida_cat c = cat_of(&w->c[k]);
        ole_ida_cat_rz(&c, w->c[k].rr, rz);
    }
    if (P) ole_lu_solve(P, w->Sf, w->piv, rz);
    for (int k = 0; k < w->nc; k++) {      /* y -= Z z_head; downwards: du = U^-T D^-1 y, dv = cj du - b_u */
        ri_cat *rc = &w->c[k];
        ole_ida_cat c = cat_of(rc);
        ole_ida_cat_down(&c, rz, cj, b + rc->off, rc->rr, x + rc->off);
    }
    for (int a = 0; a < P; a++) { x[zo + a] = rz[a]; x[zo + P + a] = cj * rz[a] - b[zo + a]; }
    return 0;
}

static SUNLinearSolver_Type ls_type(SUNLinearSolver S) { (void)S; return SUNLINEARSOLVER_DIRECT; }
static int mat_zero(SUNMatrix A) { (void)A; return 0; }
static SUNMatrix_ID mat_id(SUNMatrix A) { (void)A; return SUNMATRIX_CUSTOM; }
static void mat_destroy(SUNMatrix A) { if (A) { A->content = NULL; SUNMatFreeEmpty(A); } }
static int ls_free(SUNLinearSolver S) { if (S) { S->content = NULL; SUNLinSolFreeEmpty(S); } return 0; }

static void cat_free(ri_cat *c)
{
    free(c->yc); free(c->ypc); free(c->Jval); free(c->D); free(c->L); free(c->Z); free(c->W); free(c->rr);
    memset(c, 0, sizeof *c);
}

/* IDA itself, its vectors and solver; the sections' work arrays stay */
static void ida_drop(ri_t *w)
{
    if (w->ida) IDAFree(&w->ida);
    if (w->LS) SUNLinSolFree(w->LS);
    if (w->A) SUNMatDestroy(w->A);
    if (w->y) N_VDestroy(w->y);
    if (w->yp) N_VDestroy(w->yp);
    if (w->atol) N_VDestroy(w->atol);
    w->ida = NULL; w->LS = NULL; w->A = NULL; w->y = w->yp = w->atol = NULL;
    free(w->side); free(w->band); free(w->g);
    w->side = NULL; w->band = NULL; w->g = NULL;
}

static int cat_alloc(ri_t *w, ri_cat *c, rsec *q)
{
    const ole_system *s = &q->s;
    size_t n = (size_t)s->n, N = (size_t)s->N, np = (size_t)s->nct;
    c->q = q; c->s = s; c->n = s->n; c->nr = ole_system_nroots(s);
    c->yc = calloc(N, sizeof(double)); c->ypc = calloc(N, sizeof(double));
    c->Jval = calloc((size_t)s->J.nnz + 1, sizeof(double));
    c->D = calloc(ole_band_dsize(&s->band), sizeof(double));
    c->L = calloc(ole_band_lsize(&s->band), sizeof(double));
    c->Z = calloc(n * np + 1, sizeof(double)); c->W = calloc(n * np + 1, sizeof(double));
    c->rr = calloc(n + 1, sizeof(double));
    (void)w;
    return c->yc && c->ypc && c->Jval && c->D && c->L && c->Z && c->W && c->rr && s->band.w <= 64 ? 0 : -1;
}

/* (re)start IDA at t with the sections of R->act: the state of those it had (old y, yp and
 * layout in oc / ooff), the others at rest, the pantographs' as they were (or at rest at t = 0) */
static int ida_build(ri_t *w, double t, char *err, size_t errlen)
{
    rrun *R = w->R;
    const ole_run_opts *o = &R->o->o;
    double *oy = NULL, *oyp = NULL;
    int ooff[ROUTE_MAX_ACTIVE], ozo = w->zo, onc = w->nc;
    rsec *oq[ROUTE_MAX_ACTIVE];
    signed char *oside = NULL;
    int ogoff[ROUTE_MAX_ACTIVE];
    for (int k = 0; k < onc; k++) { ooff[k] = w->c[k].off; oq[k] = w->c[k].q; ogoff[k] = w->c[k].goff; }
    if (w->y) {                         /* keep the old state and the events' sides */
        size_t N = (size_t)w->N;
        oy = malloc(sizeof(double) * N); oyp = malloc(sizeof(double) * N);
        oside = malloc((size_t)(w->nr > 0 ? w->nr : 1));
        if (!oy || !oyp || !oside) { free(oy); free(oyp); free(oside); snprintf(err, errlen, "out of memory (IDA restart)"); return OLE_ENUM; }
        memcpy(oy, N_VGetArrayPointer(w->y), sizeof(double) * N);
        memcpy(oyp, N_VGetArrayPointer(w->yp), sizeof(double) * N);
        memcpy(oside, w->side, (size_t)w->nr);
    }
    ri_cat old[ROUTE_MAX_ACTIVE];
    memcpy(old, w->c, sizeof old);
    ida_drop(w);
    /* the new layout: keep the work arrays of the sections that stay */
    int off = 0, goff = 0, rc = OLE_OK;
    for (int k = 0; k < R->n_act; k++) {
        int j = -1;
        for (int i = 0; i < onc; i++) if (old[i].q == R->act[k]) j = i;
        if (j >= 0) { w->c[k] = old[j]; old[j].q = NULL; }
        else if (cat_alloc(w, &w->c[k], R->act[k])) { snprintf(err, errlen, "out of memory (IDA section)"); rc = OLE_ENUM; }
        w->c[k].off = off; w->c[k].goff = goff;
        off += 2 * w->c[k].n;
        goff += w->c[k].nr;
    }
    for (int i = 0; i < onc; i++) if (old[i].q) cat_free(&old[i]);
    w->nc = R->n_act;
    w->P = R->n_act ? w->c[0].s->P : 0;
    w->np = R->n_act ? w->c[0].s->np : 0;
    w->zo = off;
    w->N = off + 2 * w->P;
    w->nr = goff;
    if (!rc && !w->ctx && SUNContext_Create(NULL, &w->ctx)) rc = OLE_ENUM;
    if (!rc) {
        w->y = N_VNew_Serial(w->N, w->ctx); w->yp = N_VNew_Serial(w->N, w->ctx); w->atol = N_VNew_Serial(w->N, w->ctx);
        w->side = malloc((size_t)(w->nr > 0 ? w->nr : 1)); w->band = malloc(sizeof(double) * (size_t)(w->nr + 1));
        w->g = malloc(sizeof(double) * (size_t)(w->nr + 1));
        if (!w->y || !w->yp || !w->atol || !w->side || !w->band || !w->g) rc = OLE_ENUM;
    }
    if (!rc) {
        double *y = N_VGetArrayPointer(w->y), *yp = N_VGetArrayPointer(w->yp), *a = N_VGetArrayPointer(w->atol);
        ole_nvector_fast(w->y); ole_nvector_fast(w->yp); ole_nvector_fast(w->atol);
        memset(y, 0, sizeof(double) * (size_t)w->N);
        memset(yp, 0, sizeof(double) * (size_t)w->N);
        for (int k = 0; k < w->nc; k++) {
            ri_cat *c = &w->c[k];
            ole_ida_atol(c->s, o->atol_m, a + c->off, a + c->off + c->n, k == 0 ? a + w->zo : NULL);
            int j = -1;
            for (int i = 0; i < onc; i++) if (oq[i] == c->q) j = i;
            if (j >= 0) {
                memcpy(y + c->off, oy + ooff[j], sizeof(double) * (size_t)(2 * c->n));
                memcpy(yp + c->off, oyp + ooff[j], sizeof(double) * (size_t)(2 * c->n));
            }
        }
        if (oy) {
            memcpy(y + w->zo, oy + ozo, sizeof(double) * (size_t)(2 * w->P));
            memcpy(yp + w->zo, oyp + ozo, sizeof(double) * (size_t)(2 * w->P));
        }
        /* the events: sides and bands from the state; a kept section keeps its sides */
        for (int k = 0; k < w->nc; k++) {
            ri_cat *c = &w->c[k];
            gather(w, c, y, c->yc);
            ole_ida_root_bands(c->s, c->yc, w->side + c->goff, w->band + c->goff);
            for (int i = 0; i < onc && oside; i++)
                if (oq[i] == c->q) memcpy(w->side + c->goff, oside + ogoff[i], (size_t)c->nr);
        }
        w->ida = IDACreate(w->ctx);
        w->LS = SUNLinSolNewEmpty(w->ctx);
        w->A = SUNMatNewEmpty(w->ctx);
        if (!w->ida || !w->LS || !w->A) rc = OLE_ENUM;
    }
    free(oy); free(oyp); free(oside);
    if (rc) { snprintf(err, errlen, "IDA set-up failed for the route (%d unknowns)", w->N); return rc; }
    w->A->content = w; w->A->ops->zero = mat_zero; w->A->ops->getid = mat_id; w->A->ops->destroy = mat_destroy;
    w->LS->content = w; w->LS->ops->gettype = ls_type; w->LS->ops->setup = ls_setup; w->LS->ops->solve = ls_solve;
    w->LS->ops->free = ls_free;
    IDASetErrHandlerFn(w->ida, ole_sundials_quiet, NULL);
    int f = IDAInit(w->ida, res_fn, t, w->y, w->yp);
    w->rtol = o->rtol;
    f |= IDAWFtolerances(w->ida, ewt_fn);
    f |= IDASetUserData(w->ida, w);
    f |= IDASetLinearSolver(w->ida, w->LS, w->A);
    f |= IDASetJacFn(w->ida, jac_fn);
    f |= IDARootInit(w->ida, w->nr, root_fn);
    f |= IDASetNoInactiveRootWarn(w->ida);
    f |= IDASetMaxOrd(w->ida, 3);
    f |= IDASetMaxNumSteps(w->ida, 100000000L);
    f |= IDASetStopTime(w->ida, (double)(R->ns - 1) / R->res->sample_hz);
    if (f) { snprintf(err, errlen, "IDA set-up failed for the route (%d unknowns)", w->N); return OLE_ENUM; }
    return OLE_OK;
}

static void ida_count(ri_t *w)
{
    long v;
    if (w->ida && IDAGetNumSteps(w->ida, &v) == 0) w->steps += v;
}

/* the route's samples and events from IDA's state at t */
static int ri_sample(ri_t *w, size_t k, double t, char *err, size_t errlen)
{
    const double *y[ROUTE_MAX_ACTIVE];
    for (int c = 0; c < w->nc; c++) {
        gather(w, &w->c[c], N_VGetArrayPointer(w->y), w->c[c].ypc);   /* ypc: a second scratch */
        y[c] = w->c[c].ypc;
    }
    /* route_sample walks R->act, which is w->c's order */
    return route_sample(w->R, k, t, y, err, errlen);
}

int route_ida_run(rrun *R, char *err, size_t errlen)
{
    const ole_route *rt = R->rt;
    ole_route_results *res = R->res;
    const ole_run_opts *o = &R->o->o;
    ri_t w;
    memset(&w, 0, sizeof w);
    w.R = R;
    int rc = OLE_OK;
    double dt = 1.0 / res->sample_hz, t_end = (double)(R->ns - 1) / res->sample_hz, t = 0.0;
    for (int i = 0; i < rt->n_sec && !rc; i++)
        if (R->o->all_active || (route_reached(R, i, dt) && !route_passed(R, i, 0.0))) rc = route_join(R, i, 0.0, 0, err, errlen);
    if (!rc && !R->n_act) { snprintf(err, errlen, "no section lies under the pantographs at the start"); rc = OLE_EINPUT; }
    if (!rc) { route_head_reference(R); rc = ida_build(&w, 0.0, err, errlen); }
    double t_int = ole_now_s();
    if (!rc) rc = ri_sample(&w, 0, 0.0, err, errlen);
    for (size_t k = 1; k < R->ns && !rc; ) {
        double tout = k + 1 == R->ns ? t_end : (double)k / res->sample_hz;
        int f = IDASolve(w.ida, tout, &t, w.y, w.yp, IDA_NORMAL);
        if (f == IDA_ROOT_RETURN) {
            int roots[w.nr > 0 ? w.nr : 1];
            IDAGetRootInfo(w.ida, roots);
            for (int c = 0; c < w.nc; c++) {
                ri_cat *cc = &w.c[c];
                gather(&w, cc, N_VGetArrayPointer(w.y), cc->ypc);
                for (int i = 0; i < cc->nr; i++)
                    if (roots[cc->goff + i]) {
                        ole_record_root(cc->s, &cc->q->r, t, cc->ypc, i, roots[cc->goff + i]);
                        w.side[cc->goff + i] = roots[cc->goff + i] > 0 ? 1 : -1;
                    }
            }
            continue;
        }
        if (f < 0) {
            char *name = IDAGetReturnFlagName(f);
            snprintf(err, errlen, "IDA failed at t = %.6f s, pantograph 0 at x = %.2f m (route chainage): %s",
                     t, R->x0[0] + R->v * t, name ? name : "?");
            free(name);
            rc = OLE_ENUM;
            break;
        }
        rc = ri_sample(&w, k, tout, err, errlen);
        if (o->progress) o->progress((double)k / (double)(R->ns - 1), o->progress_ctx);
        k++;
        /* the set of sections for the next output interval */
        int change = 0;
        double tc = ole_now_s();
        for (int i = 0; i < rt->n_sec && !rc && !R->o->all_active; i++)
            if (R->sec[i].active && route_passed(R, i, tout)) { rc = route_leave(R, i, tout, err, errlen); change = 1; }
        for (int i = 0; i < rt->n_sec && !rc && k < R->ns; i++)
            if (!R->sec[i].active && !R->sec[i].done && route_reached(R, i, tout + dt)) { rc = route_join(R, i, tout, k, err, errlen); change = 1; }
        if (!rc && change) { ida_count(&w); rc = ida_build(&w, tout, err, errlen); }
        t_int += ole_now_s() - tc;
    }
    ida_count(&w);
    for (int i = 0; i < rt->n_sec && !rc; i++)
        if (R->sec[i].active) rc = route_leave(R, i, t_end, err, errlen);
    res->t_integration_s = ole_now_s() - t_int;
    res->simulated_s = t_end;
    res->steps = w.steps;
    res->factorizations = w.setups;
    ida_drop(&w);
    for (int k = 0; k < w.nc; k++) cat_free(&w.c[k]);
    if (w.ctx) SUNContext_Free(&w.ctx);
    return rc;
}
