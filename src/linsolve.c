/* linsolve.c: x = A\b for sparse unsymmetric A with KLU (64-bit klu_l_*):
 * the symbolic analysis and numeric factorization are kept for repeated solves. */
#include <stdlib.h>
#include <klu.h>
#include "error.h"
#include "linsolve.h"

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
