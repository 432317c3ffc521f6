/* model_internal.h: helpers shared by the model compiler (mesh, assembly,
 * static equilibrium) and the integrators.  Not part of the public API. */
#ifndef OLE_MODEL_INTERNAL_H
#define OLE_MODEL_INTERNAL_H
#include <stdio.h>
#include "olesim.h"

#define OLE_ERR(err, errlen, ...) ((void)snprintf((err), (errlen), __VA_ARGS__))

/* ---- mesh.c: nodes, droppers, masts and DOF numbering of the compiled model */
int ole_mesh_build(ole_model *m, char *err, size_t errlen);
/* node index on a wire at x (exact key point), -1 if none */
int ole_mesh_find_node(const ole_model *m, int wire, double x_m);
/* first and one-past-last node index of a wire */
void ole_mesh_wire_range(const ole_model *m, int wire, int *first, int *end);
/* Hermite cubic shape functions on [0, h] at s: N[4] for (u_i, r_i, u_j, r_j) */
void ole_hermite(double s, double h, double N[4]);

/* ---- assemble.c: sparse matrices */
typedef struct {
    int64_t n, nt, cap;
    int64_t *i, *j;
    double *v;
} ole_triplets;
int ole_trip_add(ole_triplets *t, int64_t i, int64_t j, double v);
void ole_trip_free(ole_triplets *t);
/* CSC with duplicates summed; explicit zeros kept (they reserve the pattern) */
int ole_csc_from_triplets(const ole_triplets *t, ole_csc *A);
/* for every entry of A, its position in B (B's pattern must contain A's); map[A->nnz] */
int ole_csc_map(const ole_csc *A, const ole_csc *B, int64_t *map);
/* full-DOF (2 per node, no constraint) mass and stiffness.  dropper_on[i]: dropper
 * spring i included (NULL: none); support and steady-arm springs always */
int ole_assemble_full(const ole_model *m, const unsigned char *dropper_on, ole_csc *K, ole_csc *M, double *f_grav);
/* submatrix on the rows/cols with keep[i] >= 0 (keep = new index) */
int ole_csc_sub(const ole_csc *A, const int *keep, int64_t n_keep, ole_csc *S);

/* ---- linsolve.c: x = A\b with KLU (64-bit), factorization kept */
typedef struct ole_klu ole_klu;
ole_klu *ole_klu_factor(const ole_csc *A, char *err, size_t errlen);
int ole_klu_solve(ole_klu *f, double *b, int nrhs);  /* in place */
void ole_klu_free(ole_klu *f);

/* streaming kernels: built twice on x86-64 (baseline SSE2 and x86-64-v3: AVX2 + FMA), the
 * better one chosen at load time for the machine it runs on */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(OLE_NO_CLONES)
#define OLE_SIMD __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define OLE_SIMD
#endif

/* four rows at a time (GCC / Clang vector extension; two SSE2 halves on a baseline build);
 * the element alignment makes OLE_LD an unaligned load, OLE_ST an unaligned store */
typedef double ole_v4 __attribute__((vector_size(32), aligned(8)));
#define OLE_LD(p) (*(const ole_v4 *)(const void *)(p))
#define OLE_ST(p, v) (*(ole_v4 *)(void *)(p) = (v))

/* ---- band.c: symmetric banded matrices (DOFs numbered along the line), A = U D U^T */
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

/* ---- static.c */
int ole_static_solve(ole_model *m, char *err, size_t errlen);

#endif
