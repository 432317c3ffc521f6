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
#include "eigen.h"
#include "band.h"
#include "error.h"

#define SLICE_MODES 32        /* eigenpairs asked of a slice: measured fastest (README, Modal reduction) */
#define MAX_TRIES 4           /* per slice: a failed inertia check retries with more pairs */
#define RITZ_TOL 1e-12        /* ARPACK tolerance: 1.9 x faster than 0 (machine precision), same residuals (measured) */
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

/* one slice [a, b): its c = nu(b) - nu(a) pairs by shift-invert Lanczos at the slice's middle.
 * b then moves down into the widest gap of the upper third of the slice when the gap at b is
 * narrower than the mean spacing (a cluster of near-multiple eigenvalues stays in one slice);
 * every move is re-checked by inertia.  0: the pairs are z->e[*j0 .. *j0 + *cnt); 1: retry */
static int slice_once(slicer *z, double a, int64_t nu_a, double b, int64_t nu_b, int extra,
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
    int rc = ole_arpack_shifted(z->M, k, 0, RITZ_TOL, z->s.sigma, band_solve_op, &z->s, z->e, z->V, err, errlen);
    if (rc) return rc;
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

/* the slices from a0 until nev pairs are out */
static int slice_all(slicer *z, double a0, int64_t nu0, int nev, const ole_slice_opts *o,
                     double *lambda, double *modes, ole_slice_info *in, char *err, size_t errlen)
{
    int64_t n = z->K->n, nu_a = nu0;
    int found = 0, k0 = o && o->slice_modes > 0 ? o->slice_modes : SLICE_MODES;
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
            rc = slice_once(z, a, nu_a, bt, nu_t, extra, &b, &nu_b, &j0, &cnt, err, errlen);
            if (rc == 1) { in->n_retries++; extra = 2 * extra + 4; }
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
    free(lam); free(X); free(res); free(kx); free(mx); free(z.e); free(z.V);
    band_shift_free(&z.s);
    if (rc) ole_slice_info_free(in);
    return rc;
}
