/* sparse.c: compressed-column matrices (ole_csc): products and destruction.
 * Assembly with a fixed pattern lives in assemble.c. */
#include <stdlib.h>
#include "olesim.h"

void ole_csc_free(ole_csc *A)
{
    if (!A) return;
    free(A->colptr);
    free(A->rowind);
    free(A->val);
    A->colptr = A->rowind = NULL;
    A->val = NULL;
    A->n = A->nnz = 0;
}

/* y = A x */
void ole_csc_mul(const ole_csc *A, const double *x, double *y)
{
    for (int64_t i = 0; i < A->n; i++) y[i] = 0.0;
    for (int64_t j = 0; j < A->n; j++) {
        double xj = x[j];
        for (int64_t p = A->colptr[j]; p < A->colptr[j + 1]; p++) y[A->rowind[p]] += A->val[p] * xj;
    }
}
