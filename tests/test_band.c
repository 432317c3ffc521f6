/* test_band.c: the band LDL^T solver on the reference catenary's dynamic matrices:
 * narrow band from the x-ordered DOF numbering, solution against the residual and
 * against KLU, the partial forward substitution, the symmetric product, a matrix that
 * is not positive definite, and every kernel width 1..9 on a small random band matrix. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "test.h"
#include "fixtures.h"
#include "base/error.h"
#include "model/assemble.h"
#include "numeric/linsolve.h"
#include "numeric/band.h"

/* y = A x on the CSC pattern */
static void csc_mv(const ole_csc *A, const double *val, const double *x, double *y)
{
    memset(y, 0, sizeof *y * (size_t)A->n);
    for (int64_t j = 0; j < A->n; j++)
        for (int64_t p = A->colptr[j]; p < A->colptr[j + 1]; p++) y[A->rowind[p]] += val[p] * x[j];
}

TEST(band_ldlt_on_the_catenary)
{
    ole_desc d;
    fx_reference(&d);
    ole_model *m = fx_compile(&d);
    CHECK(m != NULL);
    if (!m) { ole_desc_free(&d); return; }
    const ole_csc *K = &m->K;
    int64_t n = K->n;
    ole_band e;
    CHECK(ole_band_init(&e, K) == OLE_OK);
    NOTE("%lld unknowns: half band width %lld", (long long)n, (long long)e.w - 1);
    CHECK(e.w <= 8);                       /* x-ordered numbering: a narrow band */
    int64_t *map = malloc(sizeof *map * (size_t)K->nnz);
    double *kv = malloc(sizeof *kv * (size_t)K->nnz), *D = calloc(ole_band_dsize(&e), sizeof *D);
    double *L = calloc(ole_band_lsize(&e), sizeof *L);
    double *b = malloc(sizeof *b * (size_t)n), *x = malloc(sizeof *x * (size_t)n), *y = malloc(sizeof *y * (size_t)n);
    double *x2 = malloc(sizeof *x2 * (size_t)n);
    CHECK(ole_band_map(&e, K, map) == OLE_OK);
    /* the Newmark effective stiffness at 1 ms: K + 2/h C + 4/h^2 M */
    for (int64_t p = 0; p < K->nnz; p++) kv[p] = K->val[p] + 2e3 * m->C.val[p] + 4e6 * m->M.val[p];
    ole_band_gather(&e, K, map, kv, D);
    CHECK(ole_band_factor(&e, D, L, 0) == 0);
    for (int64_t i = 0; i < n; i++) b[i] = sin(0.37 * (double)i) + 0.1 * (double)(i % 7);
    memcpy(x, b, sizeof *x * (size_t)n);
    ole_band_solve(&e, L, x);
    csc_mv(K, kv, x, y);
    double rn = 0, bn = 0;
    for (int64_t i = 0; i < n; i++) { rn = fmax(rn, fabs(y[i] - b[i])); bn = fmax(bn, fabs(b[i])); }
    NOTE("K_eff x = b: residual %.2e relative to |b|", rn / bn);
    CHECK(rn <= 1e-12 * bn);
    char err[OLE_ERRLEN];
    ole_csc A = *K;
    A.val = kv;
    ole_klu *f = ole_klu_factor(&A, err, sizeof err);
    CHECK(f != NULL);
    if (f) {
        memcpy(x2, b, sizeof *x2 * (size_t)n);
        CHECK(ole_klu_solve(f, x2, 1) == OLE_OK);
        double dx = 0, xn = 0;
        for (int64_t i = 0; i < n; i++) { dx = fmax(dx, fabs(x2[i] - x[i])); xn = fmax(xn, fabs(x[i])); }
        NOTE("band LDL^T against KLU: %.2e relative", dx / xn);
        CHECK(dx <= 1e-12 * xn);
        ole_klu_free(f);
    }
    /* partial forward substitution of a unit load at a contact-wire node */
    int node = m->n_nodes_c / 2, dof = m->nodes[node].dof_u;
    memset(x, 0, sizeof *x * (size_t)n);
    memset(x2, 0, sizeof *x2 * (size_t)n);
    x[dof] = x2[dof] = 1;
    int64_t end = ole_band_forward(&e, L, x, dof, dof);
    ole_band_forward(&e, L, x2, 0, n);
    for (int64_t i = end; i < n; i++) x[i] = 0.0;
    int same = 1;
    for (int64_t i = 0; i < n; i++) same &= x[i] == x2[i];
    NOTE("unit load at DOF %d: U^-1 e nonzero up to %lld (of %lld)", dof, (long long)end, (long long)n);
    CHECK(same);
    CHECK(end < n);
    /* symmetric product by diagonals equals the CSC product */
    double *Kd = calloc(ole_band_dsize(&e), sizeof *Kd), *Md = calloc(ole_band_dsize(&e), sizeof *Md);
    ole_band_gather(&e, K, map, K->val, Kd);
    ole_band_gather(&e, K, map, m->M.val, Md);
    for (int64_t i = 0; i < n; i++) x[i] = cos(0.11 * (double)i), x2[i] = 1.0 / (1.0 + (double)(i % 13));
    ole_band_symv2(&e, Kd, x, Md, x2, y);
    csc_mv(K, K->val, x, b);
    double *t = malloc(sizeof *t * (size_t)n);
    csc_mv(K, m->M.val, x2, t);
    double dm = 0, ym = 0;
    for (int64_t i = 0; i < n; i++) { dm = fmax(dm, fabs(y[i] - b[i] - t[i])); ym = fmax(ym, fabs(b[i] + t[i])); }
    CHECK(dm <= 1e-12 * ym);
    /* K - 1e9 I is indefinite: the factorization names the first failing row */
    ole_band_gather(&e, K, map, K->val, D);
    for (int64_t i = 0; i < n; i++) D[i] -= 1e9;
    CHECK(ole_band_factor(&e, D, L, 0) == 1);
    free(map); free(kv); free(D); free(L); free(b); free(x); free(y); free(x2); free(Kd); free(Md); free(t);
    ole_model_free(m);
    ole_desc_free(&d);
}

/* every band width through the kernels that know it and the general one: a random
 * diagonally dominant band matrix of 40 rows, against a dense solve and dense products */
TEST(band_every_width)
{
    enum { N = 40 };
    double worst = 0, worst_mv = 0, worst_rows = 0;
    unsigned seed = 12345;
    for (int w = 1; w <= 11; w++) {
        ole_triplets t = { .n = N };
        double Ad[N][N] = { { 0 } };
        for (int i = 0; i < N; i++)
            for (int j = i - w + 1; j <= i; j++) {
                if (j < 0) continue;
                seed = seed * 1103515245u + 12345u;
                double v = i == j ? 4.0 * w : ((double)(seed >> 8) / 16777216.0 - 0.5);
                Ad[i][j] = Ad[j][i] = v;
            }
        for (int i = 0; i < N; i++)
            for (int j = 0; j < N; j++)
                if (abs(i - j) < w) ole_trip_add(&t, i, j, Ad[i][j]);
        ole_csc A;
        CHECK(ole_csc_from_triplets(&t, &A) == OLE_OK);
        ole_trip_free(&t);
        ole_band b;
        ole_band_init(&b, &A);
        CHECK(b.w == w);
        int64_t map[N * N];
        double D[N * 12 + 12], L[N * 12 + 144], x[N], r[N], q[N], y[N];
        CHECK(ole_band_map(&b, &A, map) == OLE_OK);
        ole_band_gather(&b, &A, map, A.val, D);
        CHECK(ole_band_factor(&b, D, L, 0) == 0);
        for (int i = 0; i < N; i++) x[i] = r[i] = sin(1.0 + i);
        ole_band_solve(&b, L, x);
        for (int i = 0; i < N; i++) {
            double s = 0;
            for (int j = 0; j < N; j++) s += Ad[i][j] * x[j];
            worst = fmax(worst, fabs(s - r[i]));
        }
        for (int i = 0; i < N; i++) q[i] = cos(0.3 * i);
        ole_band_symv2(&b, D, x, D, q, y);
        for (int i = 0; i < N; i++) {
            double s = 0;
            for (int j = 0; j < N; j++) s += Ad[i][j] * (x[j] + q[j]);
            worst_mv = fmax(worst_mv, fabs(s - y[i]));
        }
        ole_band_symv2s(&b, D, 0.7, D, -2.5, x, y);         /* 0.7 A x - 2.5 A x */
        for (int i = 0; i < N; i++) {
            double s = 0;
            for (int j = 0; j < N; j++) s += Ad[i][j] * x[j];
            worst_mv = fmax(worst_mv, fabs(-1.8 * s - y[i]));
        }
        /* the row-range kernels, chunk by chunk (chunks of 1 to 7 rows), against the whole-vector
         * calls: the product, then U^-1 upwards, then U^-T D^-1 downwards */
        for (int ch = 1; ch <= 7; ch++) {
            double yr[N], fw[N], fc[N], bw[N], bc[N];
            for (int i = 0; i < N; i++) q[i] = cos(0.3 * i) + 0.1 * i;
            ole_band_symv2s(&b, D, 0.7, D, -2.5, q, y);
            for (int lo = 0; lo < N; lo += ch) ole_band_symv2s_rows(&b, D, 0.7, D, -2.5, q, yr, lo, lo + ch < N ? lo + ch : N);
            memcpy(fw, q, sizeof fw);
            memcpy(fc, q, sizeof fc);
            ole_band_forward(&b, L, fw, 0, N);
            for (int lo = 0; lo < N; lo += ch) ole_band_forward_rows(&b, L, fc, lo, lo + ch < N ? lo + ch : N);
            memcpy(bw, fw, sizeof bw);
            memcpy(bc, fw, sizeof bc);
            ole_band_backward(&b, L, bw);
            for (int hi = N; hi > 0; hi -= ch) ole_band_backward_rows(&b, L, bc, hi - ch > 0 ? hi - ch : 0, hi);
            for (int i = 0; i < N; i++) {
                worst_rows = fmax(worst_rows, fabs(yr[i] - y[i]) / (1 + fabs(y[i])));
                worst_rows = fmax(worst_rows, fabs(fc[i] - fw[i]) / (1 + fabs(fw[i])));
                worst_rows = fmax(worst_rows, fabs(bc[i] - bw[i]) / (1 + fabs(bw[i])));
            }
        }
        ole_csc_free(&A);
    }
    NOTE("widths 1..11: worst residual %.2e, worst product error %.2e; row-range kernels in chunks of 1..7 "
         "rows against the whole-vector calls: %.2e", worst, worst_mv, worst_rows);
    CHECK(worst < 1e-13);
    CHECK(worst_mv < 1e-12);
    CHECK(worst_rows < 1e-14);
}
