/* nvector_ops.h: faster kernels for SUNDIALS serial vectors (nvector_ops.c). */
#ifndef OLE_NVECTOR_OPS_H
#define OLE_NVECTOR_OPS_H
#include <sundials/sundials_nvector.h>
void ole_nvector_fast(N_Vector v);
/* IDA's error weights 1 / (rtol |y_i| + atol_i) in one pass; -1 if one is not positive */
int ole_nvector_ewt(N_Vector y, N_Vector ewt, double rtol, const double *atol);
#endif
