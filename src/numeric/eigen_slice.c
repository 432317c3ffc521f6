/* eigen_slice.c: the lowest eigenpairs of K x = lambda M x by spectrum slicing.  The
 * interval [a0, lambda_max) is cut into slices; in each, shift-invert Lanczos (ARPACK mode 3,
 * eigen.c) runs on the band LDL^T of K - sigma M (band.c, DOFs numbered along the line), and
 * a slice is accepted only when the eigenvalues it found below its upper boundary b equal
 * nu(b) - nu(a), nu(s) = the negative pivots of LDL^T of K - s M (Sylvester's law of inertia:
 * the number of eigenvalues below s).  Boundaries are put in the widest gap of the computed
 * spectrum, so a cluster of near-multiple eigenvalues (identical spans) is never cut: no mode
 * is missed or found twice.  Per mode: the residual |K phi - lambda M phi| / |K phi|. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "olesim.h"
#include "numeric/eigen.h"
#include "numeric/band.h"
#include "base/error.h"
#include <cblas.h>
#include <lapacke.h>

#define SLICE_MODES 32        /* eigenpairs asked of a slice: measured fastest (README, Modal reduction) */
#define MAX_TRIES 4           /* per slice: a failed inertia check retries with more pairs */
#define RITZ_TOL 1e-12        /* ARPACK tolerance: 1.9 x faster than 0 (machine precision), same residuals (measured) */
#define LZ_STEPS_PER_MODE 5   /* own Lanczos basis: at most 5 c + 40 vectors (3 c + 40 left 5 of 56 slices to ARPACK) */
#define PROJECT_SLICES 3      /* a slice's modes are M-orthogonalised against the 3 slices before it */
#define PIVOT_MIN 1e-10       /* min |D_i| / |A_ii| at a shift: below it the shift is moved */

typedef struct {
    ole_band b;
    int64_t *mapk, *mapm;
    double *DK, *DM, *D, *L;
    double sigma;
} band_shift;

static void band_shift_free(band_shift *s)
{
    free(s->mapk); free(s->mapm); free(s->DK); free(s->DM); free(s->D); free(s->L);
}

static int band_shift_init(band_shift *s, const ole_csc *K, const ole_csc *M, char *err, size_t errlen)
{
    memset(s, 0, sizeof *s);
    ole_band bk, bm;
    ole_band_init(&bk, K);
    ole_band_init(&bm, M);
    s->b = bk.w >= bm.w ? bk : bm;
    if (s->b.w > 64) {
        OLE_ERR(err, errlen, "eigen slicing: K and M have a band %lld wide (at most 64: DOFs not numbered along the line)",
                (long long)s->b.w);
        return OLE_EINPUT;
    }
    size_t nd = ole_band_dsize(&s->b);
    s->mapk = malloc(sizeof *s->mapk * (size_t)(K->nnz > 0 ? K->nnz : 1));
    s->mapm = malloc(sizeof *s->mapm * (size_t)(M->nnz > 0 ? M->nnz : 1));
    s->DK = calloc(nd, sizeof *s->DK);
    s->DM = calloc(nd, sizeof *s->DM);
    s->D = calloc(nd, sizeof *s->D);
    s->L = calloc(ole_band_lsize(&s->b), sizeof *s->L);
    if (!s->mapk || !s->mapm || !s->DK || !s->DM || !s->D || !s->L) {
        OLE_ERR(err, errlen, "eigen slicing: out of memory for the band factor (n = %lld)", (long long)K->n);
        return OLE_ENUM;
    }
    ole_band_map(&s->b, K, s->mapk);
    ole_band_map(&s->b, M, s->mapm);
    ole_band_gather(&s->b, K, s->mapk, K->val, s->DK);
    ole_band_gather(&s->b, M, s->mapm, M->val, s->DM);
    return OLE_OK;
}

/* LDL^T of K - sigma M: 0 (and the inertia *neg, the smallest relative pivot *dmin) or -1 */
static int band_shift_factor(band_shift *s, double sigma, int64_t *neg, double *dmin)
{
    size_t nd = ole_band_dsize(&s->b);
    for (size_t i = 0; i < nd; i++) s->D[i] = s->DK[i] - sigma * s->DM[i];
    s->sigma = sigma;
    return ole_band_factor_indef(&s->b, s->D, s->L, neg, dmin) == 0 ? 0 : -1;
}

/* factor at sigma, moving it by a small relative step while a pivot is (near) zero */
static int factor_near(band_shift *s, double sigma, double scale, int64_t *neg)
{
    double dmin;
    for (int t = 0; t < 8; t++) {
        if (band_shift_factor(s, sigma, neg, &dmin) == 0 && dmin >= PIVOT_MIN) return 0;
        sigma += (1e-7 * fabs(sigma) + 1e-12 * scale) * (double)(t + 1);
    }
    return -1;
}

static int band_solve_op(void *op, double *y)
{
    band_shift *s = op;
    ole_band_solve(&s->b, s->L, y);
    return 0;
}

/* index j in [lo, hi] with the widest gap e[j+1] - e[j] */
static int widest_gap(const double *e, int lo, int hi)
{
    int jb = lo;
    for (int j = lo + 1; j <= hi; j++)
        if (e[j + 1] - e[j] > e[jb + 1] - e[jb]) jb = j;
    return jb;
}

typedef struct {
    const ole_csc *K, *M;
    band_shift s;
    double scale;              /* max K_ii / M_ii: the size of an eigenvalue */
    int k_max;                 /* pairs one Lanczos run may ask for (< n) */
    double *e, *V;             /* one slice's eigenvalues and vectors (k_max, n x k_max) */
    double *Q, *MQ, *T;        /* Lanczos basis, M times it, the tridiagonal and its eigenvectors */
    int lz_cap;                /* columns of Q allocated (+1) */
    int n_lanczos, n_arpack;   /* slices solved by own Lanczos / by the ARPACK fallback */
} slicer;

/* an upper end b > a with lo <= nu(b) - nu(a) <= hi by inertia counts alone (expansion from
 * the guess a + g, then bisection); at the end of the search the smallest count >= lo */
static int find_upper(slicer *z, double a, int64_t nu_a, int lo, int hi, double g, double *b, int64_t *nu_b)
{
    double x0 = a, x1 = a + (g > 0 ? g : 1e-3 * z->scale);
    int64_t c1 = 0, nb = -1;
    for (int t = 0; t < 200; t++) {          /* bracket: nu(x1) - nu(a) >= lo */
        if (factor_near(&z->s, x1, z->scale, &c1) != 0) return -1;
        x1 = z->s.sigma;
        if (c1 - nu_a >= lo) break;
        x0 = x1;
        x1 = a + 2 * (x1 - a);
        if (x1 > 1e3 * z->scale) return -1;
    }
    if (c1 - nu_a < lo) return -1;
    *b = x1;
    nb = c1;
    for (int t = 0; t < 50 && nb - nu_a > hi; t++) {   /* bisection down to the wanted count */
        double xm = 0.5 * (x0 + x1);
        int64_t cm;
        if (factor_near(&z->s, xm, z->scale, &cm) != 0) return -1;
        xm = z->s.sigma;
        if (cm - nu_a >= lo) { x1 = xm; *b = xm; nb = cm; }
        else x0 = xm;
    }
    *nu_b = nb;
    return 0;
}

/* ---------------------------------------------------------------- Lanczos */
/* Shift-invert Lanczos in the M inner product on OP = (K - sigma M)^-1 M (self-adjoint in
 * it), full re-orthogonalisation (classical Gram-Schmidt, twice, against Q through MQ = M Q),
 * no restarts: the basis grows until every Ritz value of [a, b) has converged,
 * |beta_m s_mi| <= RITZ_TOL |theta_i|, and their number is the inertia count c; then
 * the Ritz vectors Q S.  1 when not converged within the basis size (exact multiple
 * eigenvalues: one start vector spans one copy), and the caller falls back to ARPACK. */
static int lz_grow(slicer *z, int mmax)
{
    if (mmax <= z->lz_cap) return 0;
    size_t n = (size_t)z->K->n, m = (size_t)mmax;
    double *Q = realloc(z->Q, sizeof *Q * n * (m + 1)), *MQ = Q ? realloc(z->MQ, sizeof *MQ * n * (m + 1)) : NULL;
    if (Q) z->Q = Q;
    if (MQ) z->MQ = MQ;
    double *T = realloc(z->T, sizeof *T * (m * m + 6 * m + 8));
    if (T) z->T = T;
    if (!Q || !MQ || !T) return -1;
    z->lz_cap = mmax;
    return 0;
}

/* deterministic start vector (a fixed-seed LCG: the same basis every run) */
static void lz_start(double *q, int64_t n, unsigned long long seed)
{
    unsigned long long x = 0x9E3779B97F4A7C15ull ^ seed;
    for (int64_t i = 0; i < n; i++) {
        x = x * 6364136223846793005ull + 1442695040888963407ull;
        q[i] = (double)(x >> 11) / 9007199254740992.0 - 0.5;
    }
}

/* Ritz values of the m-step T (alpha, beta): theta ascending in d, vectors in S; 0 or -1 */
static int lz_ritz(const double *alpha, const double *beta, int m, double *d, double *e, double *S)
{
    memcpy(d, alpha, sizeof *d * (size_t)m);
    if (m > 1) memcpy(e, beta, sizeof *e * (size_t)(m - 1));
    return LAPACKE_dstev(LAPACK_COL_MAJOR, 'V', m, d, e, S, m) == 0 ? 0 : -1;
}

/* one step of subspace iteration and Rayleigh-Ritz on the k Ritz vectors in z->V: Y = OP V,
 * (Y^T K Y) x = lambda (Y^T M Y) x, V = Y X.  The Lanczos basis carries round-off in every
 * direction, which K magnifies in the residual of the lowest modes (1e-9 without this step);
 * OP damps it by (lambda - sigma) / (lambda_high - sigma).  0, or 1 (then ARPACK) */
static int lz_refine(slicer *z, int k)
{
    int n = (int)z->K->n, rc = 0;
    double *Y = z->Q, *KY = z->MQ, *MY = z->MQ + (size_t)k * (size_t)n;   /* the basis is spent */
    double *A = z->T, *B = A + (size_t)k * (size_t)k, *w = B + (size_t)k * (size_t)k;
    if (2 * k > z->lz_cap || 2 * (size_t)k * (size_t)k + (size_t)k > (size_t)z->lz_cap * (size_t)z->lz_cap) return 1;
    for (int j = 0; j < k; j++) {
        double *y = Y + (size_t)j * n;
        ole_csc_mul(z->M, z->V + (size_t)j * n, y);
        ole_band_solve(&z->s.b, z->s.L, y);
        ole_csc_mul(z->K, y, KY + (size_t)j * n);
        ole_csc_mul(z->M, y, MY + (size_t)j * n);
    }
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, k, k, n, 1.0, Y, n, KY, n, 0.0, A, k);
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, k, k, n, 1.0, Y, n, MY, n, 0.0, B, k);
    if (LAPACKE_dsygvd(LAPACK_COL_MAJOR, 1, 'V', 'U', k, A, k, B, k, w) != 0) rc = 1;
    if (!rc) {
        cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, n, k, k, 1.0, Y, n, A, k, 0.0, z->V, n);
        memcpy(z->e, w, sizeof *w * (size_t)k);
    }
    return rc;
}

/* the converged pairs of [a, b) and the first converged one above b into z->e, z->V (ascending) */
static int lz_collect(slicer *z, int m, const double *d, const double *S, double beta_m, double a, double b,
                      int c, int *k_out)
{
    int64_t n = z->K->n;
    int sel[512], k = 0, in = 0, conv_in = 0, above = -1;
    double sigma = z->s.sigma;
    /* lambda ascending: theta > 0 part descending (lambda >= sigma), then theta < 0 */
    int order[1024], no = 0;
    for (int i = m - 1; i >= 0 && no < 1024; i--) if (d[i] < 0) order[no++] = i;   /* lambda < sigma, ascending */
    for (int i = m - 1; i >= 0 && no < 1024; i--) if (d[i] > 0) order[no++] = i;   /* lambda > sigma, ascending */
    for (int t = 0; t < no; t++) {
        int i = order[t];
        double lam = sigma + 1.0 / d[i];
        int conv = fabs(beta_m * S[(size_t)i * m + m - 1]) <= RITZ_TOL * fabs(d[i]);
        if (lam >= a && lam < b) {
            in++;
            conv_in += conv;
            if (conv && k < 512) sel[k++] = i;
        } else if (lam >= b && conv && above < 0) above = i;
    }
    if (in != c || conv_in != c) return 1;
    if (above >= 0 && k < 512) sel[k++] = above;
    if (k > z->k_max) return 1;
    for (int j = 0; j < k; j++) {
        int i = sel[j];
        z->e[j] = sigma + 1.0 / d[i];
        cblas_dgemv(CblasColMajor, CblasNoTrans, (int)n, m, 1.0, z->Q, (int)n, S + (size_t)i * m, 1, 0.0,
                    z->V + (size_t)j * n, 1);
    }
    *k_out = k;
    return lz_refine(z, k);
}

static int lanczos(slicer *z, double a, double b, int c, int *k_out)
{
    int64_t n = z->K->n;
    int mmax = LZ_STEPS_PER_MODE * c + 40, ni = (int)n;
    if (mmax > n - 1) mmax = (int)n - 1;
    if (mmax > 1000 || lz_grow(z, mmax) != 0) return 1;
    double *alpha = z->T, *beta = alpha + mmax + 1, *d = beta + mmax + 1, *e = d + mmax + 1, *S = e + mmax + 1;
    double *h = S + (size_t)mmax * (size_t)mmax, *h2 = h + mmax + 1;   /* Gram-Schmidt coefficients */
    lz_start(z->Q, n, (unsigned long long)z->n_lanczos++);
    ole_csc_mul(z->M, z->Q, z->MQ);
    double q = sqrt(cblas_ddot(ni, z->Q, 1, z->MQ, 1));
    cblas_dscal(ni, 1 / q, z->Q, 1);
    cblas_dscal(ni, 1 / q, z->MQ, 1);
    for (int j = 0; j < mmax; j++) {
        double *w = z->Q + (size_t)(j + 1) * n, *mw = z->MQ + (size_t)(j + 1) * n;
        memcpy(w, z->MQ + (size_t)j * n, sizeof *w * (size_t)n);
        ole_band_solve(&z->s.b, z->s.L, w);
        for (int pass = 0; pass < 2; pass++) {       /* w -= Q (MQ^T w), twice */
            cblas_dgemv(CblasColMajor, CblasTrans, ni, j + 1, 1.0, z->MQ, ni, w, 1, 0.0, pass ? h2 : h, 1);
            cblas_dgemv(CblasColMajor, CblasNoTrans, ni, j + 1, -1.0, z->Q, ni, pass ? h2 : h, 1, 1.0, w, 1);
        }
        alpha[j] = h[j] + h2[j];
        ole_csc_mul(z->M, w, mw);
        double bt = sqrt(fmax(cblas_ddot(ni, w, 1, mw, 1), 0));
        beta[j] = bt;
        int m = j + 1;
        if (m >= c && ((m - c) % 8 == 0 || m == mmax || !(bt > 0))) {
            if (lz_ritz(alpha, beta, m, d, e, S) != 0) return 1;
            if (lz_collect(z, m, d, S, bt, a, b, c, k_out) == 0) return 0;
        }
        if (!(bt > 1e-300)) return 1;                /* invariant subspace before convergence */
        cblas_dscal(ni, 1 / bt, w, 1);
        cblas_dscal(ni, 1 / bt, mw, 1);
    }
    return 1;
}

/* one slice [a, b): its c = nu(b) - nu(a) pairs by shift-invert Lanczos at the slice's middle.
 * b then moves down into the widest gap of the upper third of the slice when the gap at b is
 * narrower than the mean spacing (a cluster of near-multiple eigenvalues stays in one slice);
 * every move is re-checked by inertia.  0: the pairs are z->e[*j0 .. *j0 + *cnt); 1: retry */
static int slice_once(slicer *z, double a, int64_t nu_a, double b, int64_t nu_b, int extra, int own,
                      double *b_out, int64_t *nu_out, int *j0_out, int *cnt, char *err, size_t errlen)
{
    int c = (int)(nu_b - nu_a), k = c + extra, j0 = 0, j1;
    if (k > z->k_max) k = z->k_max;
    if (k < c) return 1;
    int64_t neg;
    if (factor_near(&z->s, 0.5 * (a + b), z->scale, &neg) != 0) {
        OLE_ERR(err, errlen, "eigen slicing: K - sigma M has a zero pivot at sigma = %.9g and near it", 0.5 * (a + b));
        return OLE_ENUM;
    }
    if (own && lanczos(z, a, b, c, &k) != 0) return 1;
    if (!own) {
        int rc = ole_arpack_shifted(z->M, k, 0, RITZ_TOL, z->s.sigma, band_solve_op, &z->s, z->e, z->V, err, errlen);
        if (rc) return rc;
        z->n_arpack++;
    }
    while (j0 < k && z->e[j0] < a) j0++;
    for (j1 = j0; j1 < k && z->e[j1] < b; j1++) {}
    if (j1 - j0 != c) return 1;                    /* inertia: every eigenvalue of [a, b) found */
    double mean = (b - a) / c;
    if (c >= 3 && j1 < k && z->e[j1] - z->e[j1 - 1] < mean) {
        int jb = widest_gap(z->e, j0 + (2 * c) / 3, j1 - 1 < k - 1 ? j1 - 1 : k - 2);
        double bb = 0.5 * (z->e[jb] + z->e[jb + 1]);
        int64_t nbb;
        if (jb < j1 - 1 && factor_near(&z->s, bb, z->scale, &nbb) == 0 && z->s.sigma < z->e[jb + 1]
            && nbb - nu_a == jb - j0 + 1) {
            b = z->s.sigma;
            nu_b = nbb;
            j1 = jb + 1;
        }
    }
    *b_out = b;
    *nu_out = nu_b;
    *j0_out = j0;
    *cnt = j1 - j0;
    return 0;
}

static int info_push(ole_slice_info *in, double b, int64_t nu)
{
    double *nb = realloc(in->bound, sizeof *nb * (size_t)(in->n_bounds + 1));
    if (nb) in->bound = nb;
    int64_t *nc = realloc(in->count_below, sizeof *nc * (size_t)(in->n_bounds + 1));
    if (nc) in->count_below = nc;
    if (!nb || !nc) return -1;
    in->bound[in->n_bounds] = b;
    in->count_below[in->n_bounds++] = nu;
    return 0;
}

void ole_slice_info_free(ole_slice_info *in)
{
    if (!in) return;
    free(in->bound);
    free(in->count_below);
    memset(in, 0, sizeof *in);
}

/* residual |K x - lambda M x| / |K x| of each pair */
static void residuals(const ole_csc *K, const ole_csc *M, int nev, const double *lam, const double *X,
                      double *res, double *kx, double *mx)
{
    int64_t n = K->n;
    for (int j = 0; j < nev; j++) {
        const double *x = X + (size_t)j * (size_t)n;
        ole_csc_mul(K, x, kx);
        ole_csc_mul(M, x, mx);
        double r = 0, q = 0;
        for (int64_t i = 0; i < n; i++) {
            double d = kx[i] - lam[j] * mx[i];
            r += d * d;
            q += kx[i] * kx[i];
        }
        res[j] = q > 0 ? sqrt(r / q) : sqrt(r);
    }
}

static double diag_scale(const ole_csc *K, const ole_csc *M)
{
    double s = 0;
    for (int64_t j = 0; j < K->n; j++) {
        double kj = 0, mj = 0;
        for (int64_t p = K->colptr[j]; p < K->colptr[j + 1]; p++) if (K->rowind[p] == j) kj = K->val[p];
        for (int64_t p = M->colptr[j]; p < M->colptr[j + 1]; p++) if (M->rowind[p] == j) mj = M->val[p];
        if (mj > 0 && kj / mj > s) s = kj / mj;
    }
    return s > 0 ? s : 1.0;
}

/* X (n x nx) <- X - P (P^T M X), P (n x np) the previous slice's modes: the modes of two
 * slices are M-orthogonal only to residual / gap, which is ~1e-9 at the narrow gaps inside a
 * band of near-multiple frequencies; this brings it to round-off (z->V is free scratch here) */
static void project_out(slicer *z, const double *P, int np, double *X, int nx)
{
    int n = (int)z->K->n;
    double *MX = z->V, *C = z->T;
    if ((size_t)np * (size_t)nx > (size_t)z->lz_cap * (size_t)z->lz_cap || nx > z->k_max) return;   /* T too small */
    for (int j = 0; j < nx; j++) ole_csc_mul(z->M, X + (size_t)j * n, MX + (size_t)j * n);
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, np, nx, n, 1.0, P, n, MX, n, 0.0, C, np);
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, n, nx, np, -1.0, P, n, C, np, 1.0, X, n);
}

/* the slices from a0 until nev pairs are out */
static int slice_all(slicer *z, double a0, int64_t nu0, int nev, const ole_slice_opts *o,
                     double *lambda, double *modes, ole_slice_info *in, char *err, size_t errlen)
{
    int64_t n = z->K->n, nu_a = nu0;
    int found = 0, starts[PROJECT_SLICES] = { 0 }, k0 = o && o->slice_modes > 0 ? o->slice_modes : SLICE_MODES;
    double a = a0, wpm = 0;
    while (found < nev) {
        int need = nev - found, lo = need < (3 * k0) / 4 ? need : (3 * k0) / 4, hi = lo + k0 / 2, rc = 1, j0 = 0, cnt = 0;
        double b = a, bt;
        int64_t nu_b = 0, nu_t;
        if (find_upper(z, a, nu_a, lo, hi, wpm * k0, &bt, &nu_t) != 0) {
            OLE_ERR(err, errlen, "eigen slicing: no slice end above %.9g (rad/s)^2 with %d eigenvalues", a, lo);
            return OLE_ENUM;
        }
        int extra = 4 + (int)(nu_t - nu_a) / 4;
        for (int t = 0; t < MAX_TRIES && rc == 1; t++) {
            rc = slice_once(z, a, nu_a, bt, nu_t, extra, t == 0, &b, &nu_b, &j0, &cnt, err, errlen);
            if (rc == 1 && t > 0) { in->n_retries++; extra = 2 * extra + 4; }
        }
        if (rc == 1) {
            OLE_ERR(err, errlen, "eigen slicing: slice [%.9g, %.9g) (rad/s)^2 (%d pairs found before it): the "
                    "eigenvalues found never matched the inertia count after %d tries", a, bt, found, MAX_TRIES);
            return OLE_ENUM;
        }
        if (rc) return rc;
        in->n_slices++;
        if (info_push(in, b, nu_b)) { OLE_ERR(err, errlen, "eigen slicing: out of memory"); return OLE_ENUM; }
        int take = cnt < need ? cnt : need;
        memcpy(lambda + found, z->e + j0, sizeof *lambda * (size_t)take);
        if (modes)
            memcpy(modes + (size_t)found * (size_t)n, z->V + (size_t)j0 * (size_t)n, sizeof *modes * (size_t)n * (size_t)take);
        if (modes && found > 0) project_out(z, modes + (size_t)starts[0] * (size_t)n, found - starts[0],
                                            modes + (size_t)found * (size_t)n, take);
        for (int i = 0; i + 1 < PROJECT_SLICES; i++) starts[i] = starts[i + 1];   /* the first mode PROJECT_SLICES slices back */
        starts[PROJECT_SLICES - 1] = found;
        wpm = (b - a) / cnt;
        a = b;
        nu_a = nu_b;
        found += take;
        if (o && o->progress) o->progress((double)found / nev, o->progress_ctx);
    }
    return OLE_OK;
}

int ole_eig_slice(const ole_csc *K, const ole_csc *M, int nev, double lambda_max, const ole_slice_opts *o,
                  int *n_out, double **lambda, double **modes, double **resid, ole_slice_info *in,
                  char *err, size_t errlen)
{
    slicer z = { .K = K, .M = M };
    *n_out = 0;
    *lambda = NULL;
    if (modes) *modes = NULL;
    if (resid) *resid = NULL;
    memset(in, 0, sizeof *in);
    if (!K || !M || K->n != M->n || K->n < 3) {
        OLE_ERR(err, errlen, "eigen slicing: K and M must be square, of one size, n >= 3");
        return OLE_EINPUT;
    }
    int rc = band_shift_init(&z.s, K, M, err, errlen);
    int64_t n = K->n, nu0 = 0, numax = 0;
    z.scale = diag_scale(K, M);
    double a0 = 0.0;
    if (!rc && factor_near(&z.s, a0, z.scale, &nu0) != 0) {
        OLE_ERR(err, errlen, "eigen slicing: K has a zero pivot (rigid-body mode?)");
        rc = OLE_ENUM;
    }
    a0 = z.s.sigma;
    if (!rc && nev <= 0) {
        if (!(lambda_max > a0) || factor_near(&z.s, lambda_max, z.scale, &numax) != 0) {
            OLE_ERR(err, errlen, "eigen slicing: no usable upper bound %g (rad/s)^2", lambda_max);
            rc = OLE_EINPUT;
        }
        nev = (int)(numax - nu0);
    }
    if (!rc && (nev < 1 || nev > n - nu0 - 1)) {
        OLE_ERR(err, errlen, "eigen slicing: %d eigenpairs asked; between 1 and %lld can be sliced", nev,
                (long long)(n - nu0 - 1));
        rc = OLE_EINPUT;
    }
    if (rc) { band_shift_free(&z.s); return rc; }
    z.k_max = (int)(n - 1 < 4 * SLICE_MODES + nev / 8 ? n - 1 : 4 * SLICE_MODES + nev / 8);
    if (o && o->slice_modes > 0 && 4 * o->slice_modes < z.k_max) z.k_max = (int)(n - 1 < 4 * o->slice_modes + nev / 8 ? n - 1 : 4 * o->slice_modes + nev / 8);
    z.e = malloc(sizeof *z.e * (size_t)z.k_max);
    z.V = malloc(sizeof *z.V * (size_t)z.k_max * (size_t)n);
    double *lam = malloc(sizeof *lam * (size_t)nev), *X = malloc(sizeof *X * (size_t)nev * (size_t)n);
    double *res = malloc(sizeof *res * (size_t)nev), *kx = malloc(sizeof *kx * (size_t)n), *mx = malloc(sizeof *mx * (size_t)n);
    if (!z.e || !z.V || !lam || !X || !res || !kx || !mx) {
        OLE_ERR(err, errlen, "eigen slicing: out of memory for %d pairs x %lld DOFs", nev, (long long)n);
        rc = OLE_ENUM;
    }
    if (!rc && info_push(in, a0, nu0)) rc = OLE_ENUM;
    if (!rc) rc = slice_all(&z, a0, nu0, nev, o, lam, X, in, err, errlen);
    if (!rc) {
        residuals(K, M, nev, lam, X, res, kx, mx);
        for (int j = 0; j < nev; j++) if (res[j] > in->resid_max) in->resid_max = res[j];
        *n_out = nev;
        *lambda = lam; lam = NULL;
        if (modes) { *modes = X; X = NULL; }
        if (resid) { *resid = res; res = NULL; }
    }
    in->n_arpack = z.n_arpack;
    free(lam); free(X); free(res); free(kx); free(mx); free(z.e); free(z.V); free(z.Q); free(z.MQ); free(z.T);
    band_shift_free(&z.s);
    if (rc) ole_slice_info_free(in);
    return rc;
}
