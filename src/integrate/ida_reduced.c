/* ida_reduced.c: a SUNDIALS linear solver for IDA's Newton systems
 * J x = b, J = dF/dy + cj dF/dy', that eliminates the velocities.  With
 * y = [u, v, z, zd], the rows u' - v and z' - zd give dv = cj du - b_u and
 * dzd = cj dz - b_z, so only the displacement rows remain:
 *   (A + cj B) [du; dz] = [b_v; b_zd] + B [b_u; b_z],
 * A, B the displacement and velocity columns of the force rows.  The catenary
 * block A_cc + cj B_cc = K + cj C + cj^2 M (slack droppers and contact springs
 * included) is symmetric positive definite and banded (DOFs along the line): it
 * is factorized U D U^T (band.c); the pantograph rows, coupled to it at the
 * contact elements alone, are condensed onto a P x P Schur complement
 *   S = A_zz - A_zc A_cc^-1 A_cz = A_zz - W^T D^-1 Z,
 * with Z_p = U^-1 A_cz,p and W_p = U^-1 A_zc,p^T computed at the set-up: forward
 * substitutions that start at the contact element and end where they underflow.  A solve
 * is then two passes over the band: y = U^-1 r while r is formed (upwards), the head
 * corrections z = S^-1 (r_z - W^T D^-1 y) and y -= Z z on the short ranges, and
 * du = U^-T D^-1 y with dv = cj du - b_u (downwards). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sundials/sundials_matrix.h>
#include <nvector/nvector_serial.h>
#include "numeric/band.h"
#include "integrate/ida_reduced.h"
#include "numeric/linsolve.h"

typedef struct {
    const ole_system *s;
    double *Jval;               /* the full Jacobian's values at the last set-up */
    double *D, *L;              /* catenary block by diagonals; its factor */
    double *Z, *W;              /* nct x n each: U^-1 A_cz,k and U^-1 A_zc,k^T (contact k) */
    int64_t zr[OLE_MAX_CT][2], wr[OLE_MAX_CT][2];   /* their nonzero rows [lo, hi) */
    double *rhs;                /* n + P */
    double *S, *Sf;             /* P x P Schur complement; its LU factors */
    int *piv;
    int cdof[OLE_MAX_CT][4];    /* contact element DOFs of each contact at the set-up (-1 none) */
    double acz[OLE_MAX_CT][4], azc[OLE_MAX_CT][4];
    double cj;                  /* cj of the last set-up */
    int ok;                     /* a factorization is in place */
} reduced_t;

#define RD(S) ((reduced_t *)(S)->content)

/* IDA's Jacobian callback: the full Jacobian's values, then the catenary block by
 * diagonals, the head couplings at the contact elements and the pantograph block */
void ole_ida_coupling(const ole_band *b, const double *L, const int cdof[4], const double c[4], double *x, int64_t rg[2])
{
    int64_t n = b->n, lo = n, hi = -1;
    memset(x, 0, sizeof *x * (size_t)n);
    for (int a = 0; a < 4; a++) {
        int dof = cdof[a];
        if (dof < 0 || c[a] == 0.0) continue;
        x[dof] += c[a];
        if (dof < lo) lo = dof;
        if (dof > hi) hi = dof;
    }
    rg[0] = rg[1] = 0;                               /* not in contact: no coupling */
    if (hi >= 0) { rg[0] = lo; rg[1] = ole_band_forward(b, L, x, lo, hi); }
}

int ole_ida_reduced_jac(realtype t, realtype cj, N_Vector y, N_Vector yp, N_Vector res, SUNMatrix J,
                        void *ud, N_Vector t1, N_Vector t2, N_Vector t3)
{
    reduced_t *r = J->content;
    const ole_system *s = r->s;
    const ole_csc *K = &s->m->K;
    const double *yv = N_VGetArrayPointer(y);
    int P = s->P, w = 2 * P;
    (void)yp; (void)res; (void)ud; (void)t1; (void)t2; (void)t3;
    r->cj = cj;
    ole_system_jacobian(s, t, cj, yv, r->Jval);
    const double *Jv = r->Jval;
    memset(r->D, 0, sizeof *r->D * ole_band_dsize(&s->band));
    for (int64_t p = 0; p < K->nnz; p++)
        if (s->band_map[p] >= 0) r->D[s->band_map[p]] = Jv[s->pos_Kvu[p]] + cj * Jv[s->pos_Kvv[p]];
    ole_ida_cat_couplings(s, t, yv, r->cdof, r->acz, r->azc, NULL);
    for (int a = 0; a < P; a++)
        for (int b = 0; b < P; b++)
            r->S[a * P + b] = Jv[s->pos_pp[(P + a) * w + b]] + cj * Jv[s->pos_pp[(P + a) * w + P + b]];
    return 0;
}

void ole_ida_cat_couplings(const ole_system *s, double t, const double *y, int (*cdof)[4], double (*acz)[4],
                           double (*azc)[4], double *kc)
{
    for (int k = 0; k < s->nct; k++) {   /* the contact law's -kc N (system.c's Jacobian), 0 out of contact */
        ole_contact c;
        ole_system_contact(s, k, t, y, &c);
        double kk = (!s->moving_force && c.force_N > 0) ? s->m->desc.panto[ole_system_contact_panto(s, k)].contact_stiffness_N_m : 0.0;
        for (int a = 0; a < 4; a++) {
            int dof = c.dof[a];
            cdof[k][a] = dof;
            acz[k][a] = azc[k][a] = dof >= 0 && kk > 0 ? 0.0 - kk * c.N[a] : 0.0;
        }
        if (kc) kc[k] = kk;
    }
}

int ole_ida_cat_schur(const ole_ida_cat *c, double *Sf, int P)
{
    const ole_system *s = c->s;
    int64_t n = s->n;
    if (ole_band_factor(&s->band, c->D, c->L, 0)) return 1;   /* recoverable: IDA retries, smaller step */
    for (int p = 0; p < s->nct; p++) {                       /* Z_k, W_k */
        ole_ida_coupling(&s->band, c->L, c->cdof[p], c->acz[p], c->Z + (size_t)p * n, c->zr[p]);
        ole_ida_coupling(&s->band, c->L, c->cdof[p], c->azc[p], c->W + (size_t)p * n, c->wr[p]);
    }
    for (int p = 0; p < s->nct; p++)                         /* S -= W^T D^-1 Z at the contacts' heads */
        for (int q = 0; q < s->nct; q++) {
            const double *zp = c->Z + (size_t)p * n, *wq = c->W + (size_t)q * n;
            int64_t lo = c->zr[p][0] > c->wr[q][0] ? c->zr[p][0] : c->wr[q][0];
            int64_t hi = c->zr[p][1] < c->wr[q][1] ? c->zr[p][1] : c->wr[q][1];
            Sf[s->zoff[ole_system_contact_panto(s, q)] * P + s->zoff[ole_system_contact_panto(s, p)]] -=
                ole_band_dot_dinv(&s->band, c->L, wq, zp, lo, hi);
        }
    return 0;
}

#define CHUNK 64   /* rows per pass of the band sweeps */

void ole_ida_cat_up(const ole_ida_cat *c, double cj, const double *bu, double *rr)
{
    const ole_system *s = c->s;
    int64_t n = s->n;
    for (int64_t lo = 0; lo < n; lo += CHUNK) {
        int64_t hi = lo + CHUNK < n ? lo + CHUNK : n;
        ole_band_symv2s_rows(&s->band, s->Kd, s->ray_b, s->Md, cj + s->ray_a, bu, rr, lo, hi);
        for (int64_t i = lo; i < hi; i++) rr[i] += bu[n + i];
        ole_band_forward_rows(&s->band, c->L, rr, lo, hi);
    }
}

void ole_ida_cat_rz(const ole_ida_cat *c, const double *rr, double *rz)
{
    const ole_system *s = c->s;
    for (int p = 0; p < s->nct; p++)
        rz[s->zoff[ole_system_contact_panto(s, p)]] -= ole_band_dot_dinv(&s->band, c->L, c->W + (size_t)p * s->n, rr,
                                                                         c->wr[p][0], c->wr[p][1]);
}

void ole_ida_cat_down(const ole_ida_cat *c, const double *rz, double cj, const double *bu, double *rr, double *xu)
{
    const ole_system *s = c->s;
    int64_t n = s->n;
    for (int p = 0; p < s->nct; p++) {                         /* y -= Z z_head */
        const double *zp = c->Z + (size_t)p * n;
        double zh = rz[s->zoff[ole_system_contact_panto(s, p)]];
        for (int64_t i = c->zr[p][0]; i < c->zr[p][1]; i++) rr[i] -= zp[i] * zh;
    }
    for (int64_t hi = n; hi > 0; hi -= CHUNK) {                /* du = U^-T D^-1 y, dv = cj du - b_u */
        int64_t lo = hi - CHUNK > 0 ? hi - CHUNK : 0;
        ole_band_backward_rows(&s->band, c->L, rr, lo, hi);
        for (int64_t i = lo; i < hi; i++) { xu[i] = rr[i]; xu[n + i] = cj * rr[i] - bu[i]; }
    }
}

/* the view of this solver's catenary block */
static ole_ida_cat cat_of(reduced_t *r)
{
    ole_ida_cat c = { r->s, r->D, r->L, r->Z, r->W, r->zr, r->wr, r->cdof, r->acz, r->azc };
    return c;
}

static int ls_setup(SUNLinearSolver S, SUNMatrix A)
{
    reduced_t *r = RD(S);
    int P = r->s->P;
    (void)A;
    r->ok = 0;
    memcpy(r->Sf, r->S, sizeof *r->Sf * (size_t)(P * P));
    ole_ida_cat c = cat_of(r);
    if (ole_ida_cat_schur(&c, r->Sf, P)) return 1;
    if (P && ole_lu_factor(P, r->Sf, r->piv)) return 1;
    r->ok = 1;
    return 0;
}

/* x = J^-1 b with J at the last set-up (IDA itself rescales x when cj has moved since) */
static int ls_solve(SUNLinearSolver S, SUNMatrix A, N_Vector xv, N_Vector bv, realtype tol)
{
    reduced_t *r = RD(S);
    const ole_system *s = r->s;
    const double *J = r->Jval, *b = N_VGetArrayPointer(bv);
    double *x = N_VGetArrayPointer(xv), *rr = r->rhs, cj = r->cj;
    int n = s->n, P = s->P, w = 2 * P;
    (void)A; (void)tol;
    if (!r->ok) return -1;
    ole_ida_cat c = cat_of(r);
    /* upwards: r_c = b_v + B_uv b_u, B_uv = cj M + C = beta K + (cj + alpha) M, and y = U^-1 r_c */
    ole_ida_cat_up(&c, cj, b, rr);
    double *rz = rr + n;
    for (int a = 0; a < P; a++) {                              /* b_zd + B_zz b_z */
        rz[a] = b[2 * n + P + a];
        for (int k = 0; k < P; k++) rz[a] += J[s->pos_pp[(P + a) * w + P + k]] * b[2 * n + k];
    }
    ole_ida_cat_rz(&c, rr, rz);                                /* r_z - A_zc A_cc^-1 r_c = r_z - W^T D^-1 y */
    if (P) ole_lu_solve(P, r->Sf, r->piv, rz);
    ole_ida_cat_down(&c, rz, cj, b, rr, x);                    /* y -= Z z_head; downwards */
    for (int a = 0; a < P; a++) { x[2 * n + a] = rz[a]; x[2 * n + P + a] = cj * rz[a] - b[2 * n + a]; }
    return 0;
}

static SUNLinearSolver_Type ls_type(SUNLinearSolver S) { (void)S; return SUNLINEARSOLVER_DIRECT; }

/* the matrix IDA hands around is a token: its content is the solver's state */
static int mat_zero(SUNMatrix A) { (void)A; return 0; }
static SUNMatrix_ID mat_id(SUNMatrix A) { (void)A; return SUNMATRIX_CUSTOM; }
static void mat_destroy(SUNMatrix A) { if (A) { A->content = NULL; SUNMatFreeEmpty(A); } }

static int ls_free(SUNLinearSolver S)
{
    if (!S) return 0;
    reduced_t *r = RD(S);
    if (r) {
        free(r->Jval); free(r->D); free(r->L); free(r->Z); free(r->W); free(r->rhs); free(r->S); free(r->Sf); free(r->piv);
        free(r);
    }
    S->content = NULL;
    SUNLinSolFreeEmpty(S);
    return 0;
}

int ole_ida_reduced_create(const ole_system *s, SUNContext ctx, SUNLinearSolver *LS, SUNMatrix *A)
{
    SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
    SUNMatrix M = SUNMatNewEmpty(ctx);
    reduced_t *r = calloc(1, sizeof *r);
    *LS = NULL;
    *A = NULL;
    if (!S || !r || !M || s->band.w > 64) { free(r); SUNLinSolFreeEmpty(S); SUNMatFreeEmpty(M); return -1; }
    M->content = r;
    M->ops->zero = mat_zero;
    M->ops->getid = mat_id;
    M->ops->destroy = mat_destroy;
    S->content = r;
    S->ops->gettype = ls_type;
    S->ops->setup = ls_setup;
    S->ops->solve = ls_solve;
    S->ops->free = ls_free;
    r->s = s;
    size_t n = (size_t)s->n, P = (size_t)s->P;
    r->Jval = malloc(sizeof *r->Jval * (size_t)s->J.nnz);
    r->D = calloc(ole_band_dsize(&s->band), sizeof *r->D);
    r->L = calloc(ole_band_lsize(&s->band), sizeof *r->L);
    r->Z = malloc(sizeof *r->Z * (n * (size_t)s->nct + 1));
    r->W = malloc(sizeof *r->W * (n * (size_t)s->nct + 1));
    r->rhs = malloc(sizeof *r->rhs * (n + P));
    r->S = calloc(P * P + 1, sizeof *r->S);
    r->Sf = calloc(P * P + 1, sizeof *r->Sf);
    r->piv = calloc(P + 1, sizeof *r->piv);
    if (!r->Jval || !r->D || !r->L || !r->Z || !r->W || !r->rhs || !r->S || !r->Sf || !r->piv) {
        ls_free(S);
        mat_destroy(M);
        return -1;
    }
    *LS = S;
    *A = M;
    return 0;
}
