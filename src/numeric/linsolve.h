/* linsolve.h: x = A\b with KLU, 64-bit indices, the factorization kept for repeated solves, and the
 * small dense LU (linsolve.c). */
#ifndef OLE_LINSOLVE_H
#define OLE_LINSOLVE_H
#include "olesim.h"

typedef struct ole_klu ole_klu;
ole_klu *ole_klu_factor(const ole_csc *A, char *err, size_t errlen);
int ole_klu_solve(ole_klu *f, double *b, int nrhs);  /* in place */
void ole_klu_free(ole_klu *f);
/* LU with partial pivoting of the n x n row-major A in place (-1 if singular or not finite), and its solve */
int ole_lu_factor(int n, double *A, int *piv);
void ole_lu_solve(int n, const double *A, const int *piv, double *b);

#endif
