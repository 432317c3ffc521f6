/* eigen.c: the lowest eigenpairs of K x = lambda M x (K symmetric, M SPD,
 * lambda in (rad/s)^2).  Sparse: ARPACK Lanczos on OP = (K - sigma M)^-1 M in
 * the M inner product (shift-invert, mode 3), K - sigma M factorised once by
 * KLU.  Dense reference: LAPACK dsygvx / dsygvd.  Both return lambda ascending
 * and x with x^T M x = 1, its largest-magnitude component positive.  ARPACK's
 * Fortran code keeps SAVE'd state between calls: one solve at a time (a mutex). */
#include <float.h>
#include <limits.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <arpack.h>
#include <klu.h>
#include <lapacke.h>

#include "olesim.h"
#include "numeric/eigen.h"

_Static_assert(sizeof(SuiteSparse_long) == sizeof(int64_t), "klu_l needs 64-bit indices");

#define DENSE_MAX_N 4000
#define DENSE_ALL_FRACTION 8                /* nev > n/8: compute all (dsygvd) */
#define ARPACK_MAXITER 3000
#define RCOND_MIN (10.0 * DBL_EPSILON)   /* KLU pivot ratio below this: singular */
#define SIGN_TIE 1e-6                    /* relative tie band of the sign rule */

static void set_err(char *err, size_t errlen, const char *fmt, ...)
{
    if (!err || errlen == 0) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
}

/* ---------------------------------------------------------------- checks */

/* structural validity of a CSC matrix: pointers, ranges, sorted rows */
static int check_csc(const ole_csc *A, const char *name, char *err, size_t errlen)
{
    if (!A || !A->colptr || (A->nnz > 0 && (!A->rowind || !A->val)) || A->n < 1) {
        set_err(err, errlen, "eigen: matrix %s is empty or missing", name);
        return OLE_EINPUT;
    }
    if (A->colptr[0] != 0 || A->colptr[A->n] != A->nnz) {
        set_err(err, errlen, "eigen: matrix %s: column pointers do not span 0..nnz", name);
        return OLE_EINPUT;
    }
    for (int64_t j = 0; j < A->n; j++) {
        for (int64_t p = A->colptr[j]; p < A->colptr[j + 1]; p++) {
            int64_t i = A->rowind[p];
            if (i < 0 || i >= A->n || (p > A->colptr[j] && i <= A->rowind[p - 1])) {
                set_err(err, errlen, "eigen: matrix %s: column %lld has a bad or unsorted row index",
                        name, (long long)j);
                return OLE_EINPUT;
            }
        }
        if (A->colptr[j + 1] < A->colptr[j]) {
            set_err(err, errlen, "eigen: matrix %s: column pointers decrease at %lld", name, (long long)j);
            return OLE_EINPUT;
        }
    }
    return OLE_OK;
}

static int check_pair(const ole_csc *K, const ole_csc *M, int nev, const double *lambda,
                      char *err, size_t errlen)
{
    int rc = check_csc(K, "K", err, errlen);
    if (rc == OLE_OK) rc = check_csc(M, "M", err, errlen);
    if (rc != OLE_OK) return rc;
    if (K->n != M->n) {
        set_err(err, errlen, "eigen: K is %lld x %lld but M is %lld x %lld",
                (long long)K->n, (long long)K->n, (long long)M->n, (long long)M->n);
        return OLE_EINPUT;
    }
    if (nev < 1) {
        set_err(err, errlen, "eigen: number of eigenpairs must be >= 1 (got %d)", nev);
        return OLE_EINPUT;
    }
    if (!lambda) {
        set_err(err, errlen, "eigen: no output array for the eigenvalues");
        return OLE_EINPUT;
    }
    return OLE_OK;
}

/* ---------------------------------------------------------------- output convention */

/* make the first component within SIGN_TIE of the largest magnitude positive
 * (exact ties, as in symmetric / antisymmetric modes, then resolve alike) */
static void sign_fix(double *x, int64_t n)
{
    double big = 0.0;
    for (int64_t i = 0; i < n; i++) big = fmax(big, fabs(x[i]));
    for (int64_t i = 0; i < n; i++) {
        if (fabs(x[i]) >= (1.0 - SIGN_TIE) * big) {
            if (x[i] < 0.0)
                for (int64_t k = 0; k < n; k++) x[k] = -x[k];
            return;
        }
    }
}

/* x <- x / sqrt(x^T M x), then the sign rule; tmp holds n doubles */
static void mode_normalise(const ole_csc *M, double *x, double *tmp)
{
    ole_csc_mul(M, x, tmp);
    double q = 0.0;
    for (int64_t i = 0; i < M->n; i++) q += x[i] * tmp[i];
    if (q > 0.0) {
        double s = 1.0 / sqrt(q);
        for (int64_t i = 0; i < M->n; i++) x[i] *= s;
    }
    sign_fix(x, M->n);
}

/* perm <- the indices of d[0..m) in ascending order of d (insertion sort) */
static void sort_index(const double *d, int m, int *perm)
{
    for (int i = 0; i < m; i++) {
        int k = i;
        while (k > 0 && d[perm[k - 1]] > d[i]) { perm[k] = perm[k - 1]; k--; }
        perm[k] = i;
    }
}

/* lambda[j] = d[perm[j]], modes column j = M-normalised z column perm[j] */
static int emit(const ole_csc *M, int nev, const double *d, const double *z, int64_t ldz,
                double *lambda, double *modes, char *err, size_t errlen)
{
    int *perm = malloc((size_t)nev * sizeof *perm);
    double *tmp = modes ? malloc((size_t)M->n * sizeof *tmp) : NULL;
    if (!perm || (modes && !tmp)) {
        free(perm); free(tmp);
        set_err(err, errlen, "eigen: out of memory");
        return OLE_ENUM;
    }
    sort_index(d, nev, perm);
    for (int j = 0; j < nev; j++) {
        lambda[j] = d[perm[j]];
        if (!modes) continue;
        double *x = modes + (size_t)j * (size_t)M->n;
        memcpy(x, z + (size_t)perm[j] * (size_t)ldz, (size_t)M->n * sizeof *x);
        mode_normalise(M, x, tmp);
    }
    free(perm);
    free(tmp);
    for (int j = 0; j < nev; j++) {
        if (!isfinite(lambda[j])) {
            set_err(err, errlen, "eigen: eigenvalue %d is not finite", j + 1);
            return OLE_ENUM;
        }
    }
    return OLE_OK;
}

/* ---------------------------------------------------------------- shifted operator */

typedef struct {
    ole_csc A;                 /* K - sigma M on the union pattern */
    klu_l_common common;
    klu_l_symbolic *sym;
    klu_l_numeric *num;
} shift_op;

/* nonzeros of column j in the union of the patterns of K and M */
static int64_t union_col_count(const ole_csc *K, const ole_csc *M, int64_t j)
{
    int64_t p = K->colptr[j], pe = K->colptr[j + 1];
    int64_t q = M->colptr[j], qe = M->colptr[j + 1], c = 0;
    while (p < pe || q < qe) {
        int64_t ik = p < pe ? K->rowind[p] : INT64_MAX;
        int64_t im = q < qe ? M->rowind[q] : INT64_MAX;
        if (ik <= im) p++;
        if (im <= ik) q++;
        c++;
    }
    return c;
}

/* column j of A = K - sigma M, written from A->colptr[j] */
static void union_col_fill(const ole_csc *K, const ole_csc *M, double sigma, int64_t j, ole_csc *A)
{
    int64_t p = K->colptr[j], pe = K->colptr[j + 1];
    int64_t q = M->colptr[j], qe = M->colptr[j + 1], r = A->colptr[j];
    while (p < pe || q < qe) {
        int64_t ik = p < pe ? K->rowind[p] : INT64_MAX;
        int64_t im = q < qe ? M->rowind[q] : INT64_MAX;
        double v = 0.0;
        if (ik <= im) v += K->val[p++];
        if (im <= ik) v -= sigma * M->val[q++];
        A->rowind[r] = ik < im ? ik : im;
        A->val[r++] = v;
    }
}

static int shifted_matrix(const ole_csc *K, const ole_csc *M, double sigma, ole_csc *A)
{
    int64_t n = K->n;
    A->n = n;
    A->colptr = malloc((size_t)(n + 1) * sizeof *A->colptr);
    if (!A->colptr) return -1;
    A->colptr[0] = 0;
    for (int64_t j = 0; j < n; j++) A->colptr[j + 1] = A->colptr[j] + union_col_count(K, M, j);
    A->nnz = A->colptr[n];
    A->rowind = malloc((size_t)(A->nnz > 0 ? A->nnz : 1) * sizeof *A->rowind);
    A->val = malloc((size_t)(A->nnz > 0 ? A->nnz : 1) * sizeof *A->val);
    if (!A->rowind || !A->val) return -1;
    for (int64_t j = 0; j < n; j++) union_col_fill(K, M, sigma, j, A);
    return 0;
}

static void shift_op_free(shift_op *op)
{
    if (op->num) klu_l_free_numeric(&op->num, &op->common);
    if (op->sym) klu_l_free_symbolic(&op->sym, &op->common);
    ole_csc_free(&op->A);
}

/* build and factorise K - sigma M; refuses a singular or near-singular shift */
static int shift_op_init(shift_op *op, const ole_csc *K, const ole_csc *M, double sigma,
                         char *err, size_t errlen)
{
    memset(op, 0, sizeof *op);
    klu_l_defaults(&op->common);
    if (shifted_matrix(K, M, sigma, &op->A) != 0) {
        set_err(err, errlen, "eigen: out of memory forming K - sigma M (n = %lld)", (long long)K->n);
        return OLE_ENUM;
    }
    SuiteSparse_long *ap = (SuiteSparse_long *)op->A.colptr, *ai = (SuiteSparse_long *)op->A.rowind;
    op->sym = klu_l_analyze((SuiteSparse_long)op->A.n, ap, ai, &op->common);
    if (op->sym) op->num = klu_l_factor(ap, ai, op->A.val, op->sym, &op->common);
    if (!op->sym || !op->num) {
        set_err(err, errlen, "eigen: KLU could not factorise K - sigma M (sigma = %g): %s", sigma,
                op->common.status == KLU_SINGULAR ? "matrix is singular (rigid-body mode or "
                "sigma on an eigenvalue; try a slightly negative sigma)" :
                op->common.status == KLU_OUT_OF_MEMORY ? "out of memory" : "invalid matrix");
        return OLE_ENUM;
    }
    klu_l_rcond(op->sym, op->num, &op->common);
    if (!(op->common.rcond >= RCOND_MIN)) {
        set_err(err, errlen, "eigen: K - sigma M (sigma = %g) is numerically singular (KLU pivot "
                "ratio %.3g); a rigid-body mode or sigma on an eigenvalue? try a slightly "
                "negative sigma", sigma, op->common.rcond);
        return OLE_ENUM;
    }
    return OLE_OK;
}

/* y <- (K - sigma M)^-1 b, in place */
static int shift_op_solve(shift_op *op, double *y)
{
    return klu_l_solve(op->sym, op->num, (SuiteSparse_long)op->A.n, 1, y, &op->common) ? 0 : -1;
}

/* ---------------------------------------------------------------- ARPACK */

typedef struct {
    a_int n, nev, ncv, lworkl, ido, info;
    double tol;                /* ARPACK's relative Ritz tolerance (0: machine precision) */
    a_int iparam[11], ipntr[14];
    double *resid, *v, *workd, *workl, *d;
    a_int *select;
} arpack_ws;

/* Lanczos basis size: min(n, max(2 nev + 1, nev + 20)) */
static a_int arpack_ncv(a_int n, a_int nev)
{
    a_int want = 2 * nev + 1 > nev + 20 ? 2 * nev + 1 : nev + 20;
    return want < n ? want : n;
}

static void arpack_ws_free(arpack_ws *w)
{
    free(w->resid); free(w->v); free(w->workd); free(w->workl); free(w->d); free(w->select);
}

static int arpack_ws_init(arpack_ws *w, a_int n, a_int nev, a_int ncv)
{
    memset(w, 0, sizeof *w);
    w->n = n;
    w->nev = nev;
    w->ncv = ncv > nev && ncv <= n ? ncv : arpack_ncv(n, nev);
    w->lworkl = w->ncv * (w->ncv + 8);
    w->resid = malloc((size_t)n * sizeof(double));
    w->v = malloc((size_t)n * (size_t)w->ncv * sizeof(double));
    w->workd = malloc(3 * (size_t)n * sizeof(double));
    w->workl = malloc((size_t)w->lworkl * sizeof(double));
    w->d = malloc((size_t)w->ncv * sizeof(double));
    w->select = malloc((size_t)w->ncv * sizeof(a_int));
    w->iparam[0] = 1;                 /* exact shifts */
    w->iparam[2] = ARPACK_MAXITER;
    w->iparam[3] = 1;                 /* block size */
    w->iparam[6] = 3;                 /* shift-invert */
    return w->resid && w->v && w->workd && w->workl && w->d && w->select ? 0 : -1;
}

static const char *saupd_message(a_int info)
{
    switch (info) {
    case 3: return "no shifts could be applied during a restart (increase ncv)";
    case -1: return "n must be positive";
    case -2: return "nev must be positive";
    case -3: return "ncv must satisfy nev < ncv <= n";
    case -4: return "maxiter must be positive";
    case -5: return "which must be one of LM, SM, LA, SA, BE";
    case -6: return "bmat must be I or G";
    case -7: return "workl is too short";
    case -8: return "tridiagonal eigenvalue computation (dsteqr) failed";
    case -9: return "starting vector is zero";
    case -10: return "iparam(7) (mode) must be 1..5";
    case -11: return "mode 1 is incompatible with bmat = G";
    case -12: return "iparam(1) must be 0 or 1";
    case -13: return "nev and which = BE are incompatible";
    case -9999: return "could not build a Lanczos factorisation (M not positive definite?)";
    default: return "unknown error";
    }
}

static const char *seupd_message(a_int info)
{
    switch (info) {
    case -14: return "dsaupd found no eigenvalues to sufficient accuracy";
    case -15: return "howmny must be A or S";
    case -16: return "howmny = S is not implemented";
    case -17: return "dseupd found a different number of converged Ritz values than dsaupd "
                     "(increase ncv)";
    case -8: return "tridiagonal eigenvalue computation (dsteqr) failed";
    default: return saupd_message(info);
    }
}

/* one reverse-communication request of dsaupd */
static int arpack_apply(arpack_ws *w, ole_shift_solve solve, void *op, const ole_csc *M)
{
    double *x = w->workd + w->ipntr[0] - 1, *y = w->workd + w->ipntr[1] - 1;
    if (w->ido == -1) {
        ole_csc_mul(M, x, y);
        return solve(op, y);
    }
    if (w->ido == 1) {
        memcpy(y, w->workd + w->ipntr[2] - 1, (size_t)w->n * sizeof *y);
        return solve(op, y);
    }
    if (w->ido == 2) {
        ole_csc_mul(M, x, y);
        return 0;
    }
    return -1;
}

/* ARPACK's own random start (info = 0) draws from a seed SAVE'd across calls, so a
 * solve's result would depend on how many came before it in the process: the start
 * is instead a fixed pseudo-random vector (xorshift64, components in [-1, 1)), the
 * same for every solve of the same size */
static void start_vector(double *r, a_int n)
{
    uint64_t x = 0x9E3779B97F4A7C15ull;
    for (a_int i = 0; i < n; i++) {
        x ^= x << 13; x ^= x >> 7; x ^= x << 17;
        r[i] = (double)(x >> 11) * 0x1p-52 - 1.0;
    }
}

/* the Lanczos iteration to convergence */
static int arpack_iterate(arpack_ws *w, ole_shift_solve solve, void *op, const ole_csc *M, char *err, size_t errlen)
{
    w->ido = 0;
    start_vector(w->resid, w->n);
    w->info = 1;                    /* resid holds the start vector */
    for (;;) {
        dsaupd_c(&w->ido, "G", w->n, "LM", w->nev, w->tol, w->resid, w->ncv, w->v, w->n,
                 w->iparam, w->ipntr, w->workd, w->workl, w->lworkl, &w->info);
        if (w->ido == 99) break;
        if (arpack_apply(w, solve, op, M) != 0) {
            set_err(err, errlen, "eigen: ARPACK request ido = %d failed (the shifted solve)",
                    (int)w->ido);
            return OLE_ENUM;
        }
    }
    if (w->info == 1) {
        set_err(err, errlen, "eigen: ARPACK did not converge in %d iterations: %d of %d "
                "eigenvalues converged", (int)w->iparam[2], (int)w->iparam[4], (int)w->nev);
        return OLE_ENUM;
    }
    if (w->info != 0) {
        set_err(err, errlen, "eigen: ARPACK dsaupd info %d: %s", (int)w->info, saupd_message(w->info));
        return OLE_ENUM;
    }
    return OLE_OK;
}

/* Ritz values (and vectors, into w->v) from the converged factorisation */
static int arpack_extract(arpack_ws *w, double sigma, int want_vectors, char *err, size_t errlen)
{
    a_int info = 0;
    dseupd_c(want_vectors, "A", w->select, w->d, w->v, w->n, sigma, "G", w->n, "LM", w->nev, w->tol,
             w->resid, w->ncv, w->v, w->n, w->iparam, w->ipntr, w->workd, w->workl, w->lworkl, &info);
    if (info != 0) {
        set_err(err, errlen, "eigen: ARPACK dseupd info %d: %s", (int)info, seupd_message(info));
        return OLE_ENUM;
    }
    if (w->iparam[4] < w->nev) {
        set_err(err, errlen, "eigen: ARPACK converged only %d of %d eigenvalues",
                (int)w->iparam[4], (int)w->nev);
        return OLE_ENUM;
    }
    return OLE_OK;
}

static int arpack_args(const ole_csc *K, int nev, double sigma, char *err, size_t errlen)
{
    if (K->n > INT_MAX / 4 || (int64_t)nev >= K->n) {
        set_err(err, errlen, "eigen: ARPACK needs nev < n <= %d (nev = %d, n = %lld); "
                "use the dense solver for all eigenpairs", INT_MAX / 4, nev, (long long)K->n);
        return OLE_EINPUT;
    }
    int64_t ncv = arpack_ncv((a_int)K->n, nev);
    if (ncv * (ncv + 8) > INT_MAX) {
        set_err(err, errlen, "eigen: nev = %d is too many for ARPACK (workspace ncv = %lld "
                "overflows); use fewer eigenpairs", nev, (long long)ncv);
        return OLE_EINPUT;
    }
    if (!isfinite(sigma)) {
        set_err(err, errlen, "eigen: shift sigma is not finite");
        return OLE_EINPUT;
    }
    return OLE_OK;
}

static int klu_shift_solve(void *op, double *y) { return shift_op_solve(op, y); }

/* ARPACK keeps internal (SAVE'd) state: solves from several threads take turns */
static pthread_mutex_t arpack_lock = PTHREAD_MUTEX_INITIALIZER;

/* ARPACK on an initialised operator: workspace, iteration, extraction, output */
int ole_arpack_shifted(const ole_csc *M, int nev, int ncv, double tol, double sigma, ole_shift_solve solve,
                       void *op, double *lambda, double *modes, char *err, size_t errlen)
{
    arpack_ws w;
    int rc = OLE_OK;
    if (arpack_ws_init(&w, (a_int)M->n, nev, ncv) != 0) {
        set_err(err, errlen, "eigen: out of memory for ARPACK workspace (n = %lld, ncv = %d)",
                (long long)M->n, (int)w.ncv);
        rc = OLE_ENUM;
    }
    w.tol = tol;
    pthread_mutex_lock(&arpack_lock);
    if (rc == OLE_OK) rc = arpack_iterate(&w, solve, op, M, err, errlen);
    if (rc == OLE_OK) rc = arpack_extract(&w, sigma, modes != NULL, err, errlen);
    pthread_mutex_unlock(&arpack_lock);
    if (rc == OLE_OK) rc = emit(M, nev, w.d, w.v, w.n, lambda, modes, err, errlen);
    arpack_ws_free(&w);
    return rc;
}

/* which = "LM" on OP gives the nev eigenvalues nearest sigma: the lowest when
 * sigma <= lambda_1 (sigma = 0, or slightly negative for a singular K). */

int ole_eig_arpack(const ole_csc *K, const ole_csc *M, int nev, double sigma,
                   double *lambda, double *modes, char *err, size_t errlen)
{
    int rc = check_pair(K, M, nev, lambda, err, errlen);
    if (rc == OLE_OK) rc = arpack_args(K, nev, sigma, err, errlen);
    if (rc != OLE_OK) return rc;
    shift_op op;
    rc = shift_op_init(&op, K, M, sigma, err, errlen);
    if (rc == OLE_OK) rc = ole_arpack_shifted(M, nev, 0, 0.0, sigma, klu_shift_solve, &op, lambda, modes, err, errlen);
    shift_op_free(&op);
    return rc;
}

/* ---------------------------------------------------------------- dense (LAPACK) */

/* D <- A as an n x n column-major array */
static void densify(const ole_csc *A, double *D)
{
    size_t n = (size_t)A->n;
    memset(D, 0, n * n * sizeof *D);
    for (int64_t j = 0; j < A->n; j++)
        for (int64_t p = A->colptr[j]; p < A->colptr[j + 1]; p++)
            D[(size_t)j * n + (size_t)A->rowind[p]] += A->val[p];
}

static int dense_message(const char *who, lapack_int info, lapack_int n, char *err, size_t errlen)
{
    if (info < 0)
        set_err(err, errlen, "eigen: LAPACK %s argument %d is illegal (or out of memory)",
                who, (int)-info);
    else if (info <= n)
        set_err(err, errlen, "eigen: LAPACK %s: %d eigenpairs failed to converge", who, (int)info);
    else
        set_err(err, errlen, "eigen: LAPACK %s: M is not positive definite (leading minor "
                "of order %d)", who, (int)(info - n));
    return OLE_ENUM;
}

/* all eigenpairs by divide and conquer (dsygvd): z <- the first nev vectors */
static int dense_all(double *a, double *b, lapack_int n, int nev, double *w, double *z,
                     char *err, size_t errlen)
{
    lapack_int info = LAPACKE_dsygvd(LAPACK_COL_MAJOR, 1, 'V', 'U', n, a, n, b, n, w);
    if (info != 0) return dense_message("dsygvd", info, n, err, errlen);
    memcpy(z, a, (size_t)n * (size_t)nev * sizeof *z);
    return OLE_OK;
}

/* eigenpairs 1..nev of the dense pair (a, b are overwritten): bisection and
 * inverse iteration (dsygvx) for a few, divide and conquer when many */
static int dense_solve(double *a, double *b, lapack_int n, int nev, double *w, double *z,
                       char *err, size_t errlen)
{
    if ((lapack_int)nev * DENSE_ALL_FRACTION > n) return dense_all(a, b, n, nev, w, z, err, errlen);
    lapack_int m = 0, *ifail = malloc((size_t)n * sizeof *ifail);
    if (!ifail) {
        set_err(err, errlen, "eigen: out of memory");
        return OLE_ENUM;
    }
    double abstol = 2.0 * LAPACKE_dlamch('S');
    lapack_int info = LAPACKE_dsygvx(LAPACK_COL_MAJOR, 1, 'V', 'I', 'U', n, a, n, b, n, 0.0, 0.0,
                                     1, nev, abstol, &m, w, z, n, ifail);
    free(ifail);
    if (info != 0) return dense_message("dsygvx", info, n, err, errlen);
    if (m != nev) {
        set_err(err, errlen, "eigen: LAPACK dsygvx returned %d of %d eigenpairs", (int)m, nev);
        return OLE_ENUM;
    }
    return OLE_OK;
}

int ole_eig_dense(const ole_csc *K, const ole_csc *M, int nev,
                  double *lambda, double *modes, char *err, size_t errlen)
{
    int rc = check_pair(K, M, nev, lambda, err, errlen);
    if (rc != OLE_OK) return rc;
    if (K->n > DENSE_MAX_N || nev > K->n) {
        set_err(err, errlen, "eigen: dense solver needs nev <= n <= %d (nev = %d, n = %lld); "
                "use ARPACK", DENSE_MAX_N, nev, (long long)K->n);
        return OLE_EINPUT;
    }
    size_t n = (size_t)K->n;
    double *a = malloc(n * n * sizeof *a), *b = malloc(n * n * sizeof *b);
    double *w = malloc(n * sizeof *w), *z = malloc(n * (size_t)nev * sizeof *z);
    if (!a || !b || !w || !z) {
        set_err(err, errlen, "eigen: out of memory for the dense %zu x %zu problem", n, n);
        rc = OLE_ENUM;
    } else {
        densify(K, a);
        densify(M, b);
        rc = dense_solve(a, b, (lapack_int)n, nev, w, z, err, errlen);
        if (rc == OLE_OK) rc = emit(M, nev, w, z, (int64_t)n, lambda, modes, err, errlen);
    }
    free(a); free(b); free(w); free(z);
    return rc;
}
