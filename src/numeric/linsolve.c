/* linsolve.c: x = A\b for sparse unsymmetric A with KLU (64-bit klu_l_*):
 * the symbolic analysis and numeric factorization are kept for repeated solves;
 * and the LU with partial pivoting of the small dense blocks (Golub & Van Loan, alg. 3.4.1). */
#include <math.h>
#include <stdlib.h>
#include <klu.h>
#include "base/error.h"
#include "numeric/linsolve.h"

struct ole_klu {
    int64_t n;
    klu_l_common common;
    klu_l_symbolic *sym;
    klu_l_numeric *num;
};

ole_klu *ole_klu_factor(const ole_csc *A, char *err, size_t errlen)
{
    ole_klu *f = calloc(1, sizeof *f);
    if (!f) { OLE_ERR(err, errlen, "out of memory"); return NULL; }
    f->n = A->n;
    klu_l_defaults(&f->common);
    f->sym = klu_l_analyze(A->n, A->colptr, A->rowind, &f->common);
    if (f->sym) f->num = klu_l_factor(A->colptr, A->rowind, A->val, f->sym, &f->common);
    if (!f->num || f->common.status != KLU_OK) {
        OLE_ERR(err, errlen, "sparse factorization failed (KLU status %d%s)", (int)f->common.status,
                f->common.status == KLU_SINGULAR ? ": singular matrix, is the structure held in place?" : "");
        ole_klu_free(f);
        return NULL;
    }
    return f;
}

int ole_klu_solve(ole_klu *f, double *b, int nrhs)
{
    return klu_l_solve(f->sym, f->num, f->n, nrhs, b, &f->common) ? OLE_OK : OLE_ENUM;
}

void ole_klu_free(ole_klu *f)
{
    if (!f) return;
    if (f->num) klu_l_free_numeric(&f->num, &f->common);
    if (f->sym) klu_l_free_symbolic(&f->sym, &f->common);
    free(f);
}

/* the small dense blocks (pantograph Schur complements, the modal low-rank systems): partial
 * pivoting with whole rows exchanged, so the solve applies every exchange before L */
int ole_lu_factor(int n, double *A, int *piv)
{
    for (int k = 0; k < n; k++) {
        int p = k;
        for (int i = k + 1; i < n; i++) if (fabs(A[i * n + k]) > fabs(A[p * n + k])) p = i;
        piv[k] = p;
        if (!(A[p * n + k] != 0.0) || !isfinite(A[p * n + k])) return -1;
        if (p != k)
            for (int j = 0; j < n; j++) { double t = A[k * n + j]; A[k * n + j] = A[p * n + j]; A[p * n + j] = t; }
        for (int i = k + 1; i < n; i++) {
            double f = A[i * n + k] /= A[k * n + k];
            for (int j = k + 1; j < n; j++) A[i * n + j] -= f * A[k * n + j];
        }
    }
    return 0;
}

void ole_lu_solve(int n, const double *A, const int *piv, double *b)
{
    for (int k = 0; k < n; k++)   /* whole rows (L's part too) were swapped: all of P first, then L */
        if (piv[k] != k) { double t = b[k]; b[k] = b[piv[k]]; b[piv[k]] = t; }
    for (int k = 0; k < n; k++)
        for (int i = k + 1; i < n; i++) b[i] -= A[i * n + k] * b[k];
    for (int k = n - 1; k >= 0; k--) {
        for (int j = k + 1; j < n; j++) b[k] -= A[k * n + j] * b[j];
        b[k] /= A[k * n + k];
    }
}
