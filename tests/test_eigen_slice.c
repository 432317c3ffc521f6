/* test_eigen_slice.c: spectrum slicing (eigen_slice.c) against LAPACK's dense solution of
 * the same pencil: a catenary of identical spans (clusters of near-multiple eigenvalues),
 * two identical uncoupled chains (exact double eigenvalues, closed form), the inertia
 * count of the indefinite band LDL^T at every slice boundary and at arbitrary shifts,
 * M-orthonormality across slices, residuals, and the request by upper bound. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"
#include "test.h"
#include "fixtures.h"
#include "numeric/band.h"

#define PI 3.14159265358979323846

/* number of entries of the ascending ld[0..n) below s */
static int64_t count_below(const double *ld, int64_t n, double s)
{
    int64_t k = 0;
    while (k < n && ld[k] < s) k++;
    return k;
}

static double m_orth_defect(const ole_csc *M, const double *phi, int nev)
{
    size_t n = (size_t)M->n;
    double *mp = malloc(n * sizeof *mp), worst = 0.0;
    for (int j = 0; j < nev; j++) {
        ole_csc_mul(M, phi + (size_t)j * n, mp);
        for (int i = 0; i <= j; i++) {
            double s = 0.0;
            for (size_t r = 0; r < n; r++) s += phi[(size_t)i * n + r] * mp[r];
            worst = fmax(worst, fabs(s - (i == j ? 1.0 : 0.0)));
        }
    }
    free(mp);
    return worst;
}

/* the catenary of 4 identical spans, 1 m elements: small enough for dense LAPACK */
static ole_model *small_catenary(ole_desc *d)
{
    fx_reference_spans(d, 4);
    d->element_max_m = 1.0;
    return fx_compile(d);
}

TEST(eig_slice_against_dense_identical_spans)
{
    ole_desc d;
    ole_model *m = small_catenary(&d);
    CHECK(m != NULL);
    if (!m) { ole_desc_free(&d); return; }
    int64_t n = m->K.n;
    enum { NEV = 400 };
    double *ld = malloc(sizeof *ld * (size_t)n);
    char err[OLE_ERRLEN] = "";
    CHECK(ole_eig_dense(&m->K, &m->M, (int)n, ld, NULL, err, sizeof err) == OLE_OK);
    double gap_min = INFINITY;                       /* the clusters: the smallest relative spacing */
    for (int j = 1; j < NEV + 1; j++) gap_min = fmin(gap_min, (ld[j] - ld[j - 1]) / ld[j]);
    ole_slice_opts so = { .slice_modes = 12 };      /* many slices: many boundaries to check */
    ole_slice_info si;
    int got = 0;
    double *lam = NULL, *phi = NULL, *res = NULL;
    int rc = ole_eig_slice(&m->K, &m->M, NEV, 0, &so, &got, &lam, &phi, &res, &si, err, sizeof err);
    CHECK(rc == OLE_OK);
    if (rc) NOTE("%s", err);
    if (rc == OLE_OK) {
        CHECK(got == NEV);
        double worst = 0;
        for (int j = 0; j < got; j++) worst = fmax(worst, fabs(lam[j] - ld[j]) / ld[j]);
        CHECK(worst <= 1e-9);
        int bad = 0;
        for (int i = 0; i < si.n_bounds; i++) bad += si.count_below[i] != count_below(ld, n, si.bound[i]);
        CHECK(bad == 0);
        CHECK(si.n_bounds == si.n_slices + 1 && si.n_slices >= NEV / 24);
        double orth = m_orth_defect(&m->M, phi, got);
        CHECK(orth <= 1e-10);
        CHECK(si.resid_max <= 1e-8);
        CHECK(si.n_arpack == 0);                     /* near-multiple: the own Lanczos separates them */
        NOTE("%lld DOFs, %d modes in %d slices (%d retried): eigenvalues within %.1e of LAPACK (smallest relative "
             "spacing %.1e), %d boundaries' inertia = LAPACK's count, |Phi^T M Phi - I| %.1e, max residual %.1e",
             (long long)n, got, si.n_slices, si.n_retries, worst, gap_min, si.n_bounds, orth, si.resid_max);
    }
    /* by an upper bound: exactly the modes below it */
    double lmax = 0.5 * (ld[299] + ld[300]);
    free(lam); free(phi); free(res);
    ole_slice_info_free(&si);
    rc = ole_eig_slice(&m->K, &m->M, 0, lmax, NULL, &got, &lam, NULL, NULL, &si, err, sizeof err);
    CHECK(rc == OLE_OK && got == 300);
    if (rc == OLE_OK) CHECK_REL(lam[got - 1], ld[299], 1e-9);
    free(lam);
    ole_slice_info_free(&si);
    free(ld);
    ole_model_free(m);
    ole_desc_free(&d);
}

/* the negative pivots of the indefinite band LDL^T of K - sigma M = LAPACK's count below sigma */
TEST(band_inertia_against_dense)
{
    ole_desc d;
    ole_model *m = small_catenary(&d);
    CHECK(m != NULL);
    if (!m) { ole_desc_free(&d); return; }
    int64_t n = m->K.n;
    double *ld = malloc(sizeof *ld * (size_t)n);
    char err[OLE_ERRLEN] = "";
    CHECK(ole_eig_dense(&m->K, &m->M, (int)n, ld, NULL, err, sizeof err) == OLE_OK);
    ole_band b;
    ole_band_init(&b, &m->K);
    int64_t *map = malloc(sizeof *map * (size_t)m->K.nnz);
    double *DK = calloc(ole_band_dsize(&b), sizeof *DK), *DM = calloc(ole_band_dsize(&b), sizeof *DM);
    double *D = calloc(ole_band_dsize(&b), sizeof *D), *L = calloc(ole_band_lsize(&b), sizeof *L);
    CHECK(ole_band_map(&b, &m->K, map) == OLE_OK);
    ole_band_gather(&b, &m->K, map, m->K.val, DK);
    ole_band_gather(&b, &m->M, map, m->M.val, DM);   /* K and M share the model's pattern */
    int bad = 0, tried = 0;
    for (int k = 0; k < 40; k++) {
        int64_t j = (int64_t)k * (n - 2) / 40;
        double s = 0.5 * (ld[j] + ld[j + 1]);          /* between two eigenvalues */
        for (size_t i = 0; i < ole_band_dsize(&b); i++) D[i] = DK[i] - s * DM[i];
        int64_t neg = -1;
        double dmin;
        if (ole_band_factor_indef(&b, D, L, &neg, &dmin) != 0) { bad++; continue; }
        bad += neg != j + 1;
        tried++;
    }
    CHECK(bad == 0 && tried == 40);
    NOTE("inertia at %d shifts from %.3g to %.3g (rad/s)^2 equals LAPACK's count", tried, ld[0], ld[n - 1]);
    free(map); free(DK); free(DM); free(D); free(L); free(ld);
    ole_model_free(m);
    ole_desc_free(&d);
}

/* two identical uncoupled fixed-fixed chains: every eigenvalue double (closed form
 * 4k/m sin^2(j pi / 2(H+1))); slicing must find both copies, M-orthonormal */
TEST(eig_slice_double_eigenvalues)
{
    enum { H = 150, N = 2 * H, NEV = 60 };
    const double k = 40.0, mass = 0.5;
    ole_csc K, M;
    K.n = M.n = N;
    K.colptr = malloc(sizeof *K.colptr * (N + 1)); K.rowind = malloc(sizeof *K.rowind * 3 * N); K.val = malloc(sizeof *K.val * 3 * N);
    M.colptr = malloc(sizeof *M.colptr * (N + 1)); M.rowind = malloc(sizeof *M.rowind * N); M.val = malloc(sizeof *M.val * N);
    int64_t p = 0;
    for (int64_t j = 0; j < N; j++) {
        K.colptr[j] = p;
        if (j > 0 && j != H) { K.rowind[p] = j - 1; K.val[p++] = -k; }
        K.rowind[p] = j; K.val[p++] = 2 * k;
        if (j + 1 < N && j + 1 != H) { K.rowind[p] = j + 1; K.val[p++] = -k; }
        M.colptr[j] = j; M.rowind[j] = j; M.val[j] = mass;
    }
    K.colptr[N] = K.nnz = p;
    M.colptr[N] = M.nnz = N;
    ole_slice_opts so = { .slice_modes = 8 };
    ole_slice_info si;
    int got = 0;
    double *lam = NULL, *phi = NULL;
    char err[OLE_ERRLEN] = "";
    int rc = ole_eig_slice(&K, &M, NEV, 0, &so, &got, &lam, &phi, NULL, &si, err, sizeof err);
    CHECK(rc == OLE_OK && got == NEV);
    if (rc) NOTE("%s", err);
    if (rc == OLE_OK) {
        double worst = 0;
        for (int j = 0; j < NEV; j++) {
            double s = sin((j / 2 + 1) * PI / (2.0 * (H + 1))), ex = 4.0 * k / mass * s * s;
            worst = fmax(worst, fabs(lam[j] - ex) / ex);
        }
        CHECK(worst <= 1e-10);
        double orth = m_orth_defect(&M, phi, NEV);
        CHECK(orth <= 1e-10);
        int bad = 0;
        for (int i = 0; i < si.n_bounds; i++) {
            int64_t c = 0;
            for (int j = 1; j <= H; j++) {
                double s = sin(j * PI / (2.0 * (H + 1)));
                c += 2 * (4.0 * k / mass * s * s < si.bound[i]);
            }
            bad += c != si.count_below[i];
        }
        CHECK(bad == 0);
        NOTE("%d modes (%d double eigenvalues) in %d slices (%d by the ARPACK fallback): within %.1e of the closed "
             "form, |Phi^T M Phi - I| %.1e, inertia = closed-form count at %d boundaries", NEV, NEV / 2, si.n_slices,
             si.n_arpack, worst, orth, si.n_bounds);
    }
    free(lam); free(phi);
    ole_slice_info_free(&si);
    ole_csc_free(&K);
    ole_csc_free(&M);
}

TEST(eig_slice_bad_input)
{
    ole_desc d;
    ole_model *m = small_catenary(&d);
    CHECK(m != NULL);
    if (!m) { ole_desc_free(&d); return; }
    ole_slice_info si;
    int got = 7;
    double *lam = NULL;
    char err[OLE_ERRLEN] = "";
    CHECK(ole_eig_slice(&m->K, &m->M, (int)m->K.n, 0, NULL, &got, &lam, NULL, NULL, &si, err, sizeof err) == OLE_EINPUT);
    CHECK(got == 0 && lam == NULL && err[0]);
    err[0] = 0;
    CHECK(ole_eig_slice(&m->K, &m->M, 0, 1e-9, NULL, &got, &lam, NULL, NULL, &si, err, sizeof err) == OLE_EINPUT);
    CHECK(err[0]);
    ole_model_free(m);
    ole_desc_free(&d);
}

/* the modal basis as the runs use it (4 spans, 0.5 m elements, 700 modes up to 99 Hz, sliced):
 * Phi^T M Phi = I and Phi^T K Phi = diag(w^2) within 1e-10 across every slice */
TEST(eig_slice_modal_basis_orthonormal)
{
    ole_desc d;
    fx_reference_spans(&d, 4);
    ole_model *m = fx_compile(&d);
    CHECK(m != NULL);
    if (!m) { ole_desc_free(&d); return; }
    char err[OLE_ERRLEN] = "";
    ole_modes b;
    int rc = ole_modes_compute(m, 700, 0, &b, err, sizeof err);
    CHECK(rc == OLE_OK && b.n_slices > 10 && !b.dense);
    if (rc == OLE_OK) {
        int n = b.n_dof, N = b.n_modes;
        double *Mx = malloc(sizeof *Mx * n), *Kx = malloc(sizeof *Kx * n), eM = 0, eK = 0;
        for (int j = 0; j < N; j++) {
            ole_csc_mul(&m->M, b.phi + (size_t)j * n, Mx);
            ole_csc_mul(&m->K, b.phi + (size_t)j * n, Kx);
            for (int i = 0; i <= j; i++) {
                double sm = 0, sk = 0;
                const double *p = b.phi + (size_t)i * n;
                for (int k = 0; k < n; k++) { sm += p[k] * Mx[k]; sk += p[k] * Kx[k]; }
                eM = fmax(eM, fabs(sm - (i == j)));
                eK = fmax(eK, fabs(sk - (i == j ? b.omega2[j] : 0)) / b.omega2[N - 1]);
            }
        }
        CHECK(eM < 1e-10 && eK < 1e-10);
        CHECK(b.resid_max < 1e-9);
        NOTE("%d modes of %d DOFs in %d slices: max |Phi^T M Phi - I| %.1e, |Phi^T K Phi - W^2| / w_max^2 %.1e, "
             "max residual %.1e", N, n, b.n_slices, eM, eK, b.resid_max);
        free(Mx); free(Kx);
    } else NOTE("%s", err);
    ole_modes_free(&b);
    ole_model_free(m);
    ole_desc_free(&d);
}
