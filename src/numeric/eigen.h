/* eigen.h: the shift-invert ARPACK driver of eigen.c on any solver of K - sigma M, for the
 * spectrum slicing of eigen_slice.c. */
#ifndef OLE_EIGEN_H
#define OLE_EIGEN_H
#include "olesim.h"

/* y <- (K - sigma M)^-1 y in place; 0 on success */
typedef int (*ole_shift_solve)(void *op, double *y);
/* the nev eigenpairs nearest sigma (ARPACK mode 3, M inner product, Lanczos basis ncv:
 * 0 = max(2 nev + 1, nev + 20); tol: ARPACK's relative Ritz tolerance, 0 = machine
 * precision); lambda ascending, modes n x nev M-normalised (may be NULL) */
int ole_arpack_shifted(const ole_csc *M, int nev, int ncv, double tol, double sigma, ole_shift_solve solve,
                       void *op, double *lambda, double *modes, char *err, size_t errlen);

#endif
