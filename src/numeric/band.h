/* band.h: symmetric banded matrices with the DOFs numbered along the line, A = U D U^T (band.c). */
#ifndef OLE_BAND_H
#define OLE_BAND_H
#include "olesim.h"

typedef struct {
    int64_t n, w;      /* w - 1: the largest |i - j| of a nonzero */
    int64_t wd;        /* diagonals stored for a matrix (= w) */
} ole_band;
int ole_band_init(ole_band *b, const ole_csc *A);
/* doubles to allocate (zero-filled: calloc) for a matrix by diagonals / for a factor, with
 * the padding after them that the kernels may read */
size_t ole_band_dsize(const ole_band *b);
size_t ole_band_lsize(const ole_band *b);
/* map[p]: position of A's lower entries in the by-diagonals storage (n wd), -1 for upper ones */
int ole_band_map(const ole_band *b, const ole_csc *A, int64_t *map);
void ole_band_gather(const ole_band *b, const ole_csc *A, const int64_t *map, const double *Aval, double *D);
/* the factor L (n w: U's rows, 1 / D_i in the diagonal place) of the by-diagonals D; 0, or
 * 1 + the first row where the matrix is not positive definite.  Rows before r0 are kept: a
 * refactorization after a change of D in rows >= r0 only.  w <= 64 */
int64_t ole_band_factor(const ole_band *b, const double *D, double *L, int64_t r0);
/* the same after a change of D in rows r0 .. r_last only, L the factor before it: the rows after r_last are
 * recomputed only until w - 1 of them in a row come out unchanged (then every later one would: the factor is
 * the whole new one, bit for bit, at the cost of the rows the change reaches) */
int64_t ole_band_refactor(const ole_band *b, const double *D, double *L, int64_t r0, int64_t r_last);
/* the same without the positive-definite requirement (no pivoting): *neg = number of
 * negative pivots = eigenvalues below the shift (Sylvester), *dmin = min |D_i| / |A_ii|;
 * 0, or 1 + the first row with a zero or non-finite pivot */
int64_t ole_band_factor_indef(const ole_band *b, const double *D, double *L, int64_t *neg, double *dmin);
/* x = U^-1 x for x zero before `from` and after `last`; returns `end`: x[from .. end-1] is
 * the solution, exactly zero from `end` on (those entries are left unwritten) */
int64_t ole_band_forward(const ole_band *b, const double *L, double *x, int64_t from, int64_t last);
void ole_band_backward(const ole_band *b, const double *L, double *x);     /* x = U^-T D^-1 x */
/* the same on rows [lo, hi) only: forward with x's rows before lo final (U^-1 applied),
 * backward with its rows from hi on final; the others as the whole-vector calls */
void ole_band_forward_rows(const ole_band *b, const double *L, double *x, int64_t lo, int64_t hi);
void ole_band_backward_rows(const ole_band *b, const double *L, double *x, int64_t lo, int64_t hi);
void ole_band_solve(const ole_band *b, const double *L, double *x);        /* x = A^-1 x */
/* sum over [lo, hi) of a_i c_i / D_i (D_i from the factor L): a^T D^-1 c on a range */
double ole_band_dot_dinv(const ole_band *b, const double *L, const double *a, const double *c, int64_t lo, int64_t hi);
/* y = A q + B p, A and B by diagonals */
void ole_band_symv2(const ole_band *b, const double *A, const double *q, const double *B, const double *p, double *y);
/* y = sa A x + sb B x (on rows [lo, hi) only: _rows) */
void ole_band_symv2s(const ole_band *b, const double *A, double sa, const double *B, double sb,
                     const double *x, double *y);
void ole_band_symv2s_rows(const ole_band *b, const double *A, double sa, const double *B, double sb,
                          const double *x, double *y, int64_t lo, int64_t hi);

#endif
