/* ida_reduced.h: IDA linear solver with the velocities eliminated (ida_reduced.c). */
#ifndef OLE_IDA_REDUCED_H
#define OLE_IDA_REDUCED_H
#include <sundials/sundials_linearsolver.h>
#include "system.h"
#include "band.h"
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>
/* a linear solver and the token matrix it works with (destroy both; A first or last) */
int ole_ida_reduced_create(const ole_system *s, SUNContext ctx, SUNLinearSolver *LS, SUNMatrix *A);
/* the IDAJacFn to register with IDASetJacFn when A is the token matrix */
int ole_ida_reduced_jac(realtype t, realtype cj, N_Vector y, N_Vector yp, N_Vector res, SUNMatrix J,
                        void *ud, N_Vector t1, N_Vector t2, N_Vector t3);
/* x = U^-1 c (c: the values at the contact element's DOFs cdof, -1 none) for the band factor L;
 * rg: the rows [lo, hi) where x is nonzero ([0, 0): no coupling) */
void ole_ida_coupling(const ole_band *b, const double *L, const int cdof[4], const double c[4], double *x, int64_t rg[2]);
#endif
