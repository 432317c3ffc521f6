/* band.c: symmetric banded matrices and their factor A = U D U^T.  With the DOFs
 * numbered along the line (mesh.c) every element, dropper and clamp couples unknowns at
 * most w - 1 places apart (w = 6 for two Hermite wires on a common mesh), so the factor
 * has no fill outside the band, a factorization costs O(n w^2), a solve O(n w), both with
 * no index arrays to read and linear in the length of the line.
 *   factor: A = U D U^T with U unit lower triangular (LDL^T: no square roots, and each row of
 *           a substitution waits on one multiply-add); row-major, row i holds U(i, i-w+1 .. i-1)
 *           (zeros before column 0) and 1 / D_i last;
 *   matrix: by diagonals, D[d n + i] = A(i, i-d) (zero for i < d), for products.
 * Both are allocated with zero padding after them (ole_band_dsize, ole_band_lsize), so that
 * kernels may read a full band width past the last row.
 * The substitutions keep the last w - 1 unknowns in registers (a sliding window): each row
 * then waits on one multiply-add of the row before it and on no memory. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "base/simd.h"
#include "numeric/band.h"

int ole_band_init(ole_band *b, const ole_csc *A)
{
    b->n = A->n;
    b->w = 1;
    b->wd = 1;
    for (int64_t j = 0; j < A->n; j++)
        for (int64_t p = A->colptr[j]; p < A->colptr[j + 1]; p++) {
            int64_t d = A->rowind[p] > j ? A->rowind[p] - j : j - A->rowind[p];
            if (d + 1 > b->w) b->w = d + 1;
        }
    b->wd = b->w;
    return OLE_OK;
}

size_t ole_band_dsize(const ole_band *b) { return (size_t)(b->n * b->wd + b->wd); }
size_t ole_band_lsize(const ole_band *b) { return (size_t)(b->n * b->w + b->w * b->w); }

int ole_band_map(const ole_band *b, const ole_csc *A, int64_t *map)
{
    for (int64_t j = 0; j < A->n; j++)
        for (int64_t p = A->colptr[j]; p < A->colptr[j + 1]; p++) {
            int64_t r = A->rowind[p];
            map[p] = r >= j && r - j < b->w ? (r - j) * b->n + r : -1;   /* the upper triangle mirrors */
            if (r >= j && map[p] < 0) return OLE_EINPUT;
        }
    return OLE_OK;
}

void ole_band_gather(const ole_band *b, const ole_csc *A, const int64_t *map, const double *Aval, double *D)
{
    memset(D, 0, sizeof *D * ole_band_dsize(b));
    for (int64_t p = 0; p < A->nnz; p++)
        if (map[p] >= 0) D[map[p]] += Aval[p];
}

/* A = U D U^T, U unit lower: row i: t_j = A_ij - sum_{k<j} t_k U_jk, U_ij = t_j / D_j,
 * D_i = A_ii - sum_j t_j U_ij, over the band.  Rows before r0 depend on rows before r0 alone.
 * Row i depends on A's row i and the factor's w - 1 rows before it alone: past r_last (the last
 * row of A that changed), once w - 1 rows in a row come out bit for bit as L held them, every
 * later row would too, and the factorization stops (L then is the whole new factor). */
#define BAND_LDLT(NAME, W)                                                                     \
static int64_t ldlt_##NAME(const ole_band *b, const double *D, double *L, int64_t r0, int64_t r_last) \
{                                                                                              \
    const int64_t n = b->n, w = (W);                                                           \
    double t[64], old[64];                                                                     \
    int64_t same = 0;                                                                          \
    for (int64_t i = r0 > 0 ? r0 : 0; i < n; i++) {                                            \
        double *Li = L + i * w - (i - w + 1);           /* Li[j] = U_ij, Li[i] = 1 / D_i */    \
        double *ti = t - (i - w + 1);                                                          \
        double di = D[i];                                                                      \
        if (i > r_last) memcpy(old, L + i * w, sizeof(double) * (size_t)w);                    \
        if (i >= w - 1) {                 /* a full window: every loop bound a constant */     \
            for (int64_t j = i - w + 1; j < i; j++) {                                          \
                const double *Lj = L + j * w - (j - w + 1);                                    \
                double s = D[(i - j) * n + i];                                                 \
                for (int64_t k = i - w + 1; k < j; k++) s -= ti[k] * Lj[k];                    \
                ti[j] = s;                                                                     \
                Li[j] = s * Lj[j];                                                             \
                di -= s * Li[j];                                                               \
            }                                                                                  \
        } else {                                                                               \
            for (int64_t j = i - w + 1; j < 0; j++) Li[j] = 0.0, ti[j] = 0.0;                  \
            for (int64_t j = 0; j < i; j++) {                                                  \
                const double *Lj = L + j * w - (j - w + 1);                                    \
                double s = D[(i - j) * n + i];                                                 \
                for (int64_t k = 0; k < j; k++) s -= ti[k] * Lj[k];                            \
                ti[j] = s;                                                                     \
                Li[j] = s * Lj[j];                                                             \
                di -= s * Li[j];                                                               \
            }                                                                                  \
        }                                                                                      \
        if (!(di > 0)) return i + 1;                    /* not positive definite (or NaN) */   \
        Li[i] = 1.0 / di;                                                                      \
        if (i > r_last) {                                                                      \
            same = memcmp(old, L + i * w, sizeof(double) * (size_t)w) ? 0 : same + 1;          \
            if (same >= w - 1) return 0;                                                       \
        }                                                                                      \
    }                                                                                          \
    return 0;                                                                                  \
}
BAND_LDLT(2, 2)
BAND_LDLT(3, 3)
BAND_LDLT(4, 4)
BAND_LDLT(5, 5)
BAND_LDLT(6, 6)
BAND_LDLT(7, 7)
BAND_LDLT(8, 8)
BAND_LDLT(any, b->w)

int64_t ole_band_refactor(const ole_band *b, const double *D, double *L, int64_t r0, int64_t r_last)
{
    switch (b->w) {
    case 1:
        for (int64_t i = r0 > 0 ? r0 : 0; i < b->n && i <= r_last; i++) {
            if (!(D[i] > 0)) return i + 1;
            L[i] = 1.0 / D[i];
        }
        return 0;
    case 2: return ldlt_2(b, D, L, r0, r_last);
    case 3: return ldlt_3(b, D, L, r0, r_last);
    case 4: return ldlt_4(b, D, L, r0, r_last);
    case 5: return ldlt_5(b, D, L, r0, r_last);
    case 6: return ldlt_6(b, D, L, r0, r_last);
    case 7: return ldlt_7(b, D, L, r0, r_last);
    case 8: return ldlt_8(b, D, L, r0, r_last);
    default: return b->w <= 64 ? ldlt_any(b, D, L, r0, r_last) : -1;
    }
}

int64_t ole_band_factor(const ole_band *b, const double *D, double *L, int64_t r0)
{
    return ole_band_refactor(b, D, L, r0, INT64_MAX);
}

/* the same factor of a symmetric matrix that need not be positive definite (K - sigma M
 * between eigenvalues), without pivoting: *neg = the number of negative D_i, which by
 * Sylvester's law of inertia is the number of eigenvalues of (K, M) below sigma; *dmin =
 * min |D_i| / |A_ii| (a small one: sigma near an eigenvalue of a leading block).  Returns
 * 0, or 1 + the first row with a zero or non-finite pivot. */
int64_t ole_band_factor_indef(const ole_band *b, const double *D, double *L, int64_t *neg, double *dmin)
{
    const int64_t n = b->n, w = b->w;
    double t[64];
    *neg = 0;
    *dmin = INFINITY;
    if (w > 64) return -1;
    for (int64_t i = 0; i < n; i++) {
        double *Li = L + i * w - (i - w + 1);
        double *ti = t - (i - w + 1);
        int64_t j0 = i - w + 1 > 0 ? i - w + 1 : 0;
        double di = D[i];
        for (int64_t j = i - w + 1; j < j0; j++) Li[j] = 0.0, ti[j] = 0.0;
        for (int64_t j = j0; j < i; j++) {
            const double *Lj = L + j * w - (j - w + 1);
            double s = D[(i - j) * n + i];
            for (int64_t k = j0; k < j; k++) s -= ti[k] * Lj[k];
            ti[j] = s;
            Li[j] = s * Lj[j];
            di -= s * Li[j];
        }
        if (!(di != 0.0) || !isfinite(di)) return i + 1;
        *neg += di < 0;
        double r = fabs(di) / (D[i] != 0.0 ? fabs(D[i]) : 1.0);
        if (r < *dmin) *dmin = r;
        Li[i] = 1.0 / di;
    }
    return 0;
}

/* one row of x = U^-1 x: win[k] = x[i - W + 1 + k] (k < W - 1) moves on by one row */
static inline __attribute__((always_inline)) double forward_row(const double *Li, double xi, double *win, const int W)
{
    double s = xi;
    for (int k = 0; k < W - 2; k++) s -= Li[k] * win[k];
    double r = s - Li[W - 2] * win[W - 2];
    for (int k = 0; k < W - 2; k++) win[k] = win[k + 1];
    win[W - 2] = r;
    return r;
}

/* sliding-window substitutions for a band width known at compile time: each row waits on a
 * single multiply-add of the row before it */
#define BAND_KERNELS(W)                                                                        \
static int64_t forward_##W(const double *L, double *x, int64_t n, int64_t from, int64_t last)  \
{                                                                                              \
    double win[W] = { 0 };               /* win[k] = x[i - W + 1 + k], k < W - 1 */            \
    int64_t zeros = 0, i;                                                                      \
    for (i = from; i < n; i++) {                                                               \
        double xi = x[i] = forward_row(L + i * W, x[i], win, W);                               \
        zeros = xi == 0.0 ? zeros + 1 : 0;                                                     \
        if (i > last && zeros >= W) return i + 1;                                              \
    }                                                                                          \
    return i;                                                                                  \
}
BAND_KERNELS(2)
BAND_KERNELS(3)
BAND_KERNELS(4)
BAND_KERNELS(5)
BAND_KERNELS(6)
BAND_KERNELS(7)
BAND_KERNELS(8)

static int64_t forward_any(const ole_band *b, const double *L, double *x, int64_t from, int64_t last)
{
    int64_t n = b->n, w = b->w, zeros = 0, i;
    for (i = from; i < n; i++) {
        const double *Li = L + i * w - (i - w + 1);
        int64_t k0 = i - w + 1 > from ? i - w + 1 : from;
        double s = x[i];
        for (int64_t k = k0; k < i; k++) s -= Li[k] * x[k];
        x[i] = s;
        zeros = x[i] == 0.0 ? zeros + 1 : 0;
        if (i > last && zeros >= w) return i + 1;
    }
    return i;
}

int64_t ole_band_forward(const ole_band *b, const double *L, double *x, int64_t from, int64_t last)
{
    if (from >= b->n) return b->n;   /* the window starts at zero: x is zero before `from` */
    switch (b->w) {
    case 1: return b->n;
    case 2: return forward_2(L, x, b->n, from, last);
    case 3: return forward_3(L, x, b->n, from, last);
    case 4: return forward_4(L, x, b->n, from, last);
    case 5: return forward_5(L, x, b->n, from, last);
    case 6: return forward_6(L, x, b->n, from, last);
    case 7: return forward_7(L, x, b->n, from, last);
    case 8: return forward_8(L, x, b->n, from, last);
    default: return forward_any(b, L, x, from, last);
    }
}

void ole_band_backward(const ole_band *b, const double *L, double *x)
{
    ole_band_backward_rows(b, L, x, 0, b->n);
}

double ole_band_dot_dinv(const ole_band *b, const double *L, const double *a, const double *c, int64_t lo, int64_t hi)
{
    const double *dinv = L + b->w - 1;      /* 1 / D_i at dinv[i w] */
    double s = 0;
    for (int64_t i = lo; i < hi; i++) s += a[i] * c[i] * dinv[i * b->w];
    return s;
}

void ole_band_solve(const ole_band *b, const double *L, double *x)
{
    ole_band_forward(b, L, x, 0, b->n);
    ole_band_backward(b, L, x);
}

/* the same substitutions on rows [lo, hi) of a vector whose rows before lo (forward: the
 * solution) or from hi on (backward: the solution) are already final: the window starts
 * from them, so a long vector can be solved chunk by chunk as its right-hand side is made */
#define BAND_ROW_KERNELS(W)                                                                    \
static void forward_rows_##W(const double *L, double *x, int64_t lo, int64_t hi)             \
{                                                                                              \
    double win[W] = { 0 };               /* win[k] = x[i - W + 1 + k], k < W - 1 */            \
    for (int k = 0; k < W - 1; k++) win[k] = lo - W + 1 + k >= 0 ? x[lo - W + 1 + k] : 0.0;    \
    for (int64_t i = lo; i < hi; i++) x[i] = forward_row(L + i * W, x[i], win, W);             \
}                                                                                              \
static void backward_rows_##W(const double *L, double *x, int64_t n, int64_t lo, int64_t hi)  \
{                                                                                              \
    double win[W] = { 0 };               /* win[d] = x[i + d], 1 <= d < W */                   \
    for (int d = 1; d < W; d++) win[d] = hi - 1 + d < n ? x[hi - 1 + d] : 0.0;                 \
    for (int64_t i = hi - 1; i >= lo; i--) {                                                   \
        double s = x[i] * L[i * W + W - 1];                                                    \
        for (int d = W - 1; d >= 2; d--) s -= L[(i + d) * W + W - 1 - d] * win[d];              \
        double xi = s - L[(i + 1) * W + W - 2] * win[1];                                       \
        x[i] = xi;                                                                             \
        for (int d = W - 1; d >= 2; d--) win[d] = win[d - 1];                                  \
        win[1] = xi;                                                                           \
    }                                                                                          \
}
BAND_ROW_KERNELS(2)
BAND_ROW_KERNELS(3)
BAND_ROW_KERNELS(4)
BAND_ROW_KERNELS(5)
BAND_ROW_KERNELS(6)
BAND_ROW_KERNELS(7)
BAND_ROW_KERNELS(8)

static void forward_rows_any(const ole_band *b, const double *L, double *x, int64_t lo, int64_t hi)
{
    int64_t w = b->w;
    for (int64_t i = lo; i < hi; i++) {
        const double *Li = L + i * w - (i - w + 1);
        double s = x[i];
        for (int64_t k = i - w + 1 > 0 ? i - w + 1 : 0; k < i; k++) s -= Li[k] * x[k];
        x[i] = s;
    }
}

static void backward_rows_any(const ole_band *b, const double *L, double *x, int64_t lo, int64_t hi)
{
    int64_t n = b->n, w = b->w;
    for (int64_t i = hi - 1; i >= lo; i--) {   /* row i of U^T: x_i = x_i / D_i - sum_k U(k, i) x_k */
        double s = x[i] * L[i * w + w - 1];
        for (int64_t k = i + 1; k < n && k < i + w; k++) s -= L[k * w + w - 1 - (k - i)] * x[k];
        x[i] = s;
    }
}

void ole_band_forward_rows(const ole_band *b, const double *L, double *x, int64_t lo, int64_t hi)
{
    switch (b->w) {
    case 1: break;
    case 2: forward_rows_2(L, x, lo, hi); break;
    case 3: forward_rows_3(L, x, lo, hi); break;
    case 4: forward_rows_4(L, x, lo, hi); break;
    case 5: forward_rows_5(L, x, lo, hi); break;
    case 6: forward_rows_6(L, x, lo, hi); break;
    case 7: forward_rows_7(L, x, lo, hi); break;
    case 8: forward_rows_8(L, x, lo, hi); break;
    default: forward_rows_any(b, L, x, lo, hi);
    }
}

void ole_band_backward_rows(const ole_band *b, const double *L, double *x, int64_t lo, int64_t hi)
{
    switch (b->w) {
    case 1: for (int64_t i = lo; i < hi; i++) x[i] *= L[i]; break;
    case 2: backward_rows_2(L, x, b->n, lo, hi); break;
    case 3: backward_rows_3(L, x, b->n, lo, hi); break;
    case 4: backward_rows_4(L, x, b->n, lo, hi); break;
    case 5: backward_rows_5(L, x, b->n, lo, hi); break;
    case 6: backward_rows_6(L, x, b->n, lo, hi); break;
    case 7: backward_rows_7(L, x, b->n, lo, hi); break;
    case 8: backward_rows_8(L, x, b->n, lo, hi); break;
    default: backward_rows_any(b, L, x, lo, hi);
    }
}

/* y = A q + B p, A and B symmetric by diagonals: y_i = sum_d A(i, i-d) q_{i-d} + A(i+d, i) q_{i+d} */
static void symv2_rows(const ole_band *b, const double *A, const double *q, const double *B, const double *p,
                       double *y, int64_t lo, int64_t hi)
{
    int64_t n = b->n, w = b->wd;
    for (int64_t i = lo; i < hi; i++) {
        double s = A[i] * q[i] + B[i] * p[i];
        for (int64_t d = 1; d < w; d++) {
            const double *Ad = A + d * n, *Bd = B + d * n;
            if (i >= d) s += Ad[i] * q[i - d] + Bd[i] * p[i - d];
            if (i + d < n) s += Ad[i + d] * q[i + d] + Bd[i + d] * p[i + d];
        }
        y[i] = s;
    }
}

/* interior rows [w, n - w), four at a time, summed in registers */
#define BAND_SYMV(W)                                                                           \
OLE_SIMD static void symv2_##W(int64_t n, const double *restrict A, const double *restrict q,  \
                               const double *restrict B, const double *restrict p,             \
                               double *restrict y)                                             \
{                                                                                              \
    int64_t i = W;                                                                             \
    for (; i + 4 <= n - W; i += 4) {                                                           \
        ole_v4 acc = OLE_LD(A + i) * OLE_LD(q + i) + OLE_LD(B + i) * OLE_LD(p + i);            \
        for (int d = 1; d < W; d++)                                                            \
            acc += OLE_LD(A + d * n + i) * OLE_LD(q + i - d) + OLE_LD(A + d * n + i + d) * OLE_LD(q + i + d) + \
                   OLE_LD(B + d * n + i) * OLE_LD(p + i - d) + OLE_LD(B + d * n + i + d) * OLE_LD(p + i + d); \
        OLE_ST(y + i, acc);                                                                    \
    }                                                                                          \
    for (; i < n - W; i++) {                                                                   \
        double s = A[i] * q[i] + B[i] * p[i];                                                  \
        for (int d = 1; d < W; d++)                                                            \
            s += A[d * n + i] * q[i - d] + A[d * n + i + d] * q[i + d] + B[d * n + i] * p[i - d] + B[d * n + i + d] * p[i + d]; \
        y[i] = s;                                                                              \
    }                                                                                          \
}
BAND_SYMV(2)
BAND_SYMV(3)
BAND_SYMV(4)
BAND_SYMV(5)
BAND_SYMV(6)
BAND_SYMV(7)
BAND_SYMV(8)

void ole_band_symv2(const ole_band *b, const double *A, const double *q, const double *B, const double *p, double *y)
{
    int64_t n = b->n, W = b->wd;
    if (W < 2 || W > 8 || n <= 2 * W) { symv2_rows(b, A, q, B, p, y, 0, n); return; }
    symv2_rows(b, A, q, B, p, y, 0, W);
    switch (W) {
    case 2: symv2_2(n, A, q, B, p, y); break;
    case 3: symv2_3(n, A, q, B, p, y); break;
    case 4: symv2_4(n, A, q, B, p, y); break;
    case 5: symv2_5(n, A, q, B, p, y); break;
    case 6: symv2_6(n, A, q, B, p, y); break;
    case 7: symv2_7(n, A, q, B, p, y); break;
    default: symv2_8(n, A, q, B, p, y); break;
    }
    symv2_rows(b, A, q, B, p, y, n - W, n);
}

/* row i of sa A x + sb B x, A and B by diagonals, minding the ends of the band */
static inline double symv2s_row(const ole_band *b, const double *A, double sa, const double *B, double sb,
                                const double *x, int64_t i)
{
    int64_t n = b->n, w = b->wd;
    double sA = A[i] * x[i], sB = B[i] * x[i];
    for (int64_t d = 1; d < w; d++) {
        if (i >= d) sA += A[d * n + i] * x[i - d], sB += B[d * n + i] * x[i - d];
        if (i + d < n) sA += A[d * n + i + d] * x[i + d], sB += B[d * n + i + d] * x[i + d];
    }
    return sa * sA + sb * sB;
}

/* y = sa A x + sb B x on rows [lo, hi): the rows within w of an end one at a time, the
 * interior four at a time */
OLE_SIMD void ole_band_symv2s_rows(const ole_band *b, const double *A, double sa, const double *B, double sb,
                                   const double *x, double *y, int64_t lo, int64_t hi)
{
    int64_t n = b->n, w = b->wd, i = lo;
    int64_t ilo = lo > w ? lo : w, ihi = hi < n - w ? hi : n - w;   /* the interior rows of [lo, hi) */
    for (; i < hi && i < ilo; i++) y[i] = symv2s_row(b, A, sa, B, sb, x, i);
    for (; i + 4 <= ihi; i += 4) {
        ole_v4 xa = OLE_LD(x + i), aA = OLE_LD(A + i) * xa, aB = OLE_LD(B + i) * xa;
        for (int64_t d = 1; d < w; d++) {
            ole_v4 xl = OLE_LD(x + i - d), xh = OLE_LD(x + i + d);
            aA += OLE_LD(A + d * n + i) * xl + OLE_LD(A + d * n + i + d) * xh;
            aB += OLE_LD(B + d * n + i) * xl + OLE_LD(B + d * n + i + d) * xh;
        }
        OLE_ST(y + i, sa * aA + sb * aB);
    }
    for (; i < hi; i++) y[i] = symv2s_row(b, A, sa, B, sb, x, i);
}

void ole_band_symv2s(const ole_band *b, const double *A, double sa, const double *B, double sb,
                     const double *x, double *y)
{
    ole_band_symv2s_rows(b, A, sa, B, sb, x, y, 0, b->n);
}
