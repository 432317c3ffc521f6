/* linsolve.h: x = A\b with KLU, 64-bit indices, the factorization kept for repeated solves (linsolve.c). */
#ifndef OLE_LINSOLVE_H
#define OLE_LINSOLVE_H
#include "olesim.h"

typedef struct ole_klu ole_klu;
ole_klu *ole_klu_factor(const ole_csc *A, char *err, size_t errlen);
int ole_klu_solve(ole_klu *f, double *b, int nrhs);  /* in place */
void ole_klu_free(ole_klu *f);

#endif
