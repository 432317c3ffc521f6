/* ida_reduced.h: IDA linear solver with the velocities eliminated (ida_reduced.c). */
#ifndef OLE_IDA_REDUCED_H
#define OLE_IDA_REDUCED_H
#include <sundials/sundials_linearsolver.h>
#include "system/system.h"
#include "numeric/band.h"
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>
/* a linear solver and the token matrix it works with (destroy both; A first or last) */
int ole_ida_reduced_create(const ole_system *s, SUNContext ctx, SUNLinearSolver *LS, SUNMatrix *A);
/* the IDAJacFn to register with IDASetJacFn when A is the token matrix */
int ole_ida_reduced_jac(realtype t, realtype cj, N_Vector y, N_Vector yp, N_Vector res, SUNMatrix J,
                        void *ud, N_Vector t1, N_Vector t2, N_Vector t3);
/* one catenary's block of the Newton matrix, a view onto its owner's arrays (ida_reduced.c, route_ida.c):
 * the band values D and factor L, the head couplings Z = U^-1 A_cz,k and W = U^-1 A_zc,k^T (nct x n, contact k) with
 * their nonzero rows zr, wr, the contact elements' DOFs cdof and coupling values acz, azc at the set-up */
typedef struct {
    const ole_system *s;
    double *D, *L, *Z, *W;
    int64_t (*zr)[2], (*wr)[2];
    int (*cdof)[4];
    double (*acz)[4], (*azc)[4];
} ole_ida_cat;
/* each contact's element DOFs and head couplings at (t, y): the contact law's -kc N where it is in contact
 * (A_cz and A_zc of the Newton matrix, nct x 4), and its kc (0 out of contact; kc may be NULL) */
void ole_ida_cat_couplings(const ole_system *s, double t, const double *y, int (*cdof)[4], double (*acz)[4],
                           double (*azc)[4], double *kc);
/* factor D, form Z and W, and Sf -= W^T D^-1 Z at the pantographs' head rows (P x P); 1: singular */
int ole_ida_cat_schur(const ole_ida_cat *c, double *Sf, int P);
/* the solve's three parts: rr = U^-1 (b_v + B_uv b_u) (bu: u, then v); rz -= W^T D^-1 rr;
 * rr -= Z z_head, then xu (u, then v) = U^-T D^-1 rr and cj u - b_u */
void ole_ida_cat_up(const ole_ida_cat *c, double cj, const double *bu, double *rr);
void ole_ida_cat_rz(const ole_ida_cat *c, const double *rr, double *rz);
void ole_ida_cat_down(const ole_ida_cat *c, const double *rz, double cj, const double *bu, double *rr, double *xu);
/* x = U^-1 c (c: the values at the contact element's DOFs cdof, -1 none) for the band factor L;
 * rg: the rows [lo, hi) where x is nonzero ([0, 0): no coupling) */
void ole_ida_coupling(const ole_band *b, const double *L, const int cdof[4], const double c[4], double *x, int64_t rg[2]);
#endif
