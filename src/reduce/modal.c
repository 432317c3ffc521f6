/* modal.c: the modal basis of a compiled model for the modal reduction: the
 * lowest eigenpairs of K x = w^2 M x of the catenary (droppers taut, the
 * pantographs excluded), M-normalised.  Spectrum slicing on the band LDL^T
 * (eigen_slice.c) for the large models, a request by frequency counted exactly by
 * inertia; LAPACK (dense, every mode) for small models, where it is both faster and
 * able to return all n modes; ARPACK on KLU when the band is too wide to slice. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <cblas.h>
#include <lapacke.h>
#include "numeric/linsolve.h"
#include "reduce/modal_system.h"
#include "base/wallclock.h"

#define DENSE_N 1500            /* models up to this many DOFs: LAPACK */

void ole_modes_free(ole_modes *b)
{
    if (!b) return;
    free(b->omega2);
    free(b->phi);
    memset(b, 0, sizeof *b);
}

int ole_modes_count_below(const ole_modes *b, double fmax_hz)
{
    double w2 = pow(2 * OLE_PI * fmax_hz, 2);
    int k = 0;
    while (k < b->n_modes && b->omega2[k] <= w2) k++;
    return k;
}

static int solve(const ole_model *m, int nev, int dense, double *lam, double *phi, char *err, size_t errlen)
{
    return dense ? ole_eig_dense(&m->K, &m->M, nev, lam, phi, err, errlen)
                 : ole_eig_arpack(&m->K, &m->M, nev, 0.0, lam, phi, err, errlen);
}

/* modes of every wire of a taut-string model up to f: 2 L f / c per wire of length L */
static int estimate_count(const ole_model *m, double fmax_hz)
{
    double e = 0.0;
    for (int w = 0; w < m->n_wires; w++) {
        const ole_model_wire *mw = &m->wires[w];
        e += 2 * (mw->x1_m - mw->x0_m) * fmax_hz / sqrt(mw->w.tension_N / mw->w.mass_kg_m);
    }
    return (int)(1.1 * e) + 20;
}

/* the sliced solve (eigen_slice.c): n_modes modes, or every mode below fmax_hz */
static int solve_sliced(const ole_model *m, int n_modes, double fmax_hz, const ole_slice_opts *so, ole_modes *b,
                        char *err, size_t errlen)
{
    ole_slice_info si;
    int got = 0;
    double *res = NULL;
    int rc = ole_eig_slice(&m->K, &m->M, n_modes > 0 ? n_modes : 0, pow(2 * OLE_PI * fmax_hz, 2), so, &got,
                           &b->omega2, &b->phi, &res, &si, err, errlen);
    if (rc) return rc;
    b->n_modes = got;
    b->resid_max = si.resid_max;
    b->n_slices = si.n_slices;
    free(res);
    ole_slice_info_free(&si);
    return OLE_OK;
}

int ole_modes_compute(const ole_model *m, int n_modes, double fmax_hz, ole_modes *b, char *err, size_t errlen)
{
    return ole_modes_compute_opts(m, n_modes, fmax_hz, NULL, b, err, errlen);
}

int ole_modes_compute_opts(const ole_model *m, int n_modes, double fmax_hz, const ole_slice_opts *so,
                           ole_modes *b, char *err, size_t errlen)
{
    int n = m->n_dof, rc = OLE_OK;
    memset(b, 0, sizeof *b);
    if (n_modes <= 0 && !(fmax_hz > 0)) {
        snprintf(err, errlen, "modal reduction: give the number of modes (--modes N) or a cut-off (--fmax HZ)");
        return OLE_EINPUT;
    }
    if (n_modes > n) {
        snprintf(err, errlen, "modal reduction: %d modes asked, the model has %d DOFs", n_modes, n);
        return OLE_EINPUT;
    }
    double t0 = ole_now_s();
    int dense = n <= DENSE_N || n_modes >= n - 1;
    b->n_dof = n;
    if (!dense) {
        rc = solve_sliced(m, n_modes, fmax_hz, so, b, err, errlen);
        if (rc == OLE_EINPUT && n_modes <= 0 && b->n_modes == 0 && !strstr(err, "band")) {
            snprintf(err, errlen, "modal reduction: no mode below %g Hz", fmax_hz);
            return OLE_EINPUT;
        }
        if (rc != OLE_EINPUT || !strstr(err, "band")) {   /* a band too wide: ARPACK on KLU below */
            if (rc) { ole_modes_free(b); return rc; }
            b->t_eigen_s = ole_now_s() - t0;
            return OLE_OK;
        }
        ole_modes_free(b);
        b->n_dof = n;
    }
    int nev = n_modes > 0 ? n_modes : (dense ? n : estimate_count(m, fmax_hz));
    if (nev > n - 1 && !dense) nev = n - 1;
    double *lam = NULL, *phi = NULL;
    for (;;) {
        free(lam); free(phi);
        lam = malloc(sizeof *lam * (size_t)nev);
        phi = malloc(sizeof *phi * (size_t)nev * (size_t)n);
        if (!lam || !phi) { snprintf(err, errlen, "modal reduction: out of memory for %d modes x %d DOFs", nev, n); rc = OLE_ENUM; break; }
        rc = solve(m, nev, dense, lam, phi, err, errlen);
        if (rc || n_modes > 0 || dense) break;
        if (sqrt(fmax(lam[nev - 1], 0)) / (2 * OLE_PI) > fmax_hz || nev >= n - 1) break;
        nev = (int)(1.3 * nev) + 10;
        if (nev > n - 1) nev = n - 1;
    }
    if (rc) { free(lam); free(phi); return rc; }
    b->n_modes = nev;
    b->omega2 = lam;
    b->phi = phi;
    b->dense = dense;
    if (n_modes <= 0) {   /* keep the modes up to fmax_hz */
        int k = ole_modes_count_below(b, fmax_hz);
        if (k < 1) {
            snprintf(err, errlen, "modal reduction: no mode below %g Hz (the lowest is %.3f Hz)", fmax_hz,
                     sqrt(fmax(lam[0], 0)) / (2 * OLE_PI));
            ole_modes_free(b);
            return OLE_EINPUT;
        }
        b->n_modes = k;
    }
    b->t_eigen_s = ole_now_s() - t0;
    return OLE_OK;
}

/* ---------------------------------------------------------------- static correction vectors */
/* Modal truncation keeps only the low-frequency part of the response to the
 * localized non-linear forces: a slack dropper (a force pair at its two ends) and
 * the contact point.  Their quasi-static shapes K^-1 f, M-orthogonalized against
 * the N modes kept and diagonalized by Rayleigh-Ritz (psi^T M psi = I,
 * psi^T K psi = diag), extend the basis without changing its structure: mass I,
 * stiffness diag(w^2), Rayleigh damping alpha + beta w^2 (Phi^T K psi = W^2 Phi^T M psi
 * = 0 for exact modes).  Loads: every dropper's unit pair (u_m - u_c) and, every
 * contact_step_m (> 0) along the contact wire, a unit load on the nearest node. */
int ole_modes_static(const ole_model *m, const ole_modes *b, int N, double contact_step_m,
                     double **phi_out, double **w2_out, int *ns_out, char *err, size_t errlen)
{
    int n = m->n_dof, nl = 0;
    *phi_out = *w2_out = NULL;
    *ns_out = 0;
    int nd = 0;
    for (int i = 0; i < m->n_droppers; i++) nd += !m->droppers[i].missing;
    int ncw = 0;
    double L = m->mast_x_m[m->n_masts - 1];
    if (contact_step_m > 0) ncw = m->n_cw * ((int)floor(L / contact_step_m) + 1);   /* on each contact wire */
    int cap = nd + ncw;
    if (cap == 0) return OLE_OK;
    double *X = calloc((size_t)n * (size_t)cap, sizeof(double));
    if (!X) { snprintf(err, errlen, "static correction: out of memory"); return OLE_ENUM; }
    for (int i = 0; i < m->n_droppers; i++) {
        const ole_dropper *dr = &m->droppers[i];
        if (dr->missing) continue;
        int c = m->nodes[dr->node_c].dof_u, mm = m->nodes[dr->node_m].dof_u;
        if (c < 0 && mm < 0) continue;
        if (c >= 0) X[(size_t)nl * n + c] = -1.0;
        if (mm >= 0) X[(size_t)nl * n + mm] = 1.0;
        nl++;
    }
    int last = -1, per = m->n_cw ? ncw / m->n_cw : 0;
    for (int k = 0; k < ncw; k++) {
        int ni, nj;
        double Nsh[4];
        ole_wire_element(m, k / per, fmin((k % per) * contact_step_m, L), &ni, &nj, Nsh);
        int node = Nsh[0] >= Nsh[2] ? ni : nj, dof = m->nodes[node].dof_u;
        if (dof < 0 || node == last) continue;
        last = node;
        X[(size_t)nl * n + dof] = 1.0;
        nl++;
    }
    ole_klu *f = ole_klu_factor(&m->K, err, errlen);
    if (!f || ole_klu_solve(f, X, nl)) { ole_klu_free(f); free(X); if (f) snprintf(err, errlen, "static correction: K solve failed"); return OLE_ENUM; }
    ole_klu_free(f);
    return ole_static_complete(&m->K, &m->M, b->phi, N, X, nl, phi_out, w2_out, ns_out, err, errlen);
}

/* the static shapes X (n x nl, column-major: K^-1 of the loads; X is taken, freed or handed out as
 * *phi_out) completed against the N modes phi (n x N, M-orthonormal) of K x = w^2 M x: M-orthogonalized
 * twice, made M-orthonormal (dependent directions dropped) and diagonalized on K (Rayleigh-Ritz) */
int ole_static_complete(const ole_csc *K, const ole_csc *M, const double *phi, int N, double *X, int nl,
                        double **phi_out, double **w2_out, int *ns_out, char *err, size_t errlen)
{
    int n = (int)K->n, rc = OLE_OK;
    *phi_out = *w2_out = NULL;
    *ns_out = 0;
    /* M-orthogonalize against the N modes, twice (classical Gram-Schmidt, re-orthogonalized) */
    double *MX = NULL, *C = NULL, *Mr = NULL, *Kr = NULL, *ev = NULL, *Y = NULL;
    MX = calloc((size_t)n * (size_t)nl + 1, sizeof(double)); C = malloc(sizeof(double) * ((size_t)N * (size_t)nl + 1));
    Mr = malloc(sizeof(double) * (size_t)nl * (size_t)nl); Kr = malloc(sizeof(double) * (size_t)nl * (size_t)nl);
    ev = malloc(sizeof(double) * (size_t)nl); Y = calloc((size_t)n * (size_t)nl + 1, sizeof(double));
    if (!MX || !C || !Mr || !Kr || !ev || !Y) { rc = OLE_ENUM; snprintf(err, errlen, "static correction: out of memory"); goto done; }
    double scale = 0;   /* largest M-norm^2 before the projection: the reference for "dependent" */
    for (int j = 0; j < nl; j++) {
        ole_csc_mul(M, X + (size_t)j * n, MX + (size_t)j * n);
        scale = fmax(scale, cblas_ddot(n, X + (size_t)j * n, 1, MX + (size_t)j * n, 1));
    }
    for (int pass = 0; pass < 2 && N > 0; pass++) {
        for (int j = 0; j < nl; j++) ole_csc_mul(M, X + (size_t)j * n, MX + (size_t)j * n);
        cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, N, nl, n, 1.0, phi, n, MX, n, 0.0, C, N);
        cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, n, nl, N, -1.0, phi, n, C, N, 1.0, X, n);
    }
    /* M-orthonormal basis of span(X): eigen-decomposition of X^T M X, dropping dependent
     * directions; a second pass on the result removes the round-off of the first */
    int kept = nl;
    for (int pass = 0; pass < 2 && kept > 0; pass++) {
        int nin = kept;
        for (int j = 0; j < nin; j++) ole_csc_mul(M, X + (size_t)j * n, MX + (size_t)j * n);
        cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, nin, nin, n, 1.0, X, n, MX, n, 0.0, Mr, nin);
        if (LAPACKE_dsyevd(LAPACK_COL_MAJOR, 'V', 'U', nin, Mr, nin, ev)) { rc = OLE_ENUM; snprintf(err, errlen, "static correction: dsyevd failed"); goto done; }
        kept = 0;
        for (int j = 0; j < nin; j++) {
            if (!(ev[j] > (pass ? 0.5 : 1e-10 * scale))) continue;
            double sc = 1.0 / sqrt(ev[j]);
            for (int i = 0; i < nin; i++) Mr[(size_t)kept * nin + i] = Mr[(size_t)j * nin + i] * sc;
            kept++;
        }
        cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, n, kept, nin, 1.0, X, n, Mr, nin, 0.0, Y, n);
        memcpy(X, Y, sizeof(double) * (size_t)n * (size_t)kept);
    }
    if (kept == 0) goto done;   /* nothing outside the modes kept (e.g. every mode is in the basis) */
    /* Rayleigh-Ritz on K */
    for (int j = 0; j < kept; j++) ole_csc_mul(K, Y + (size_t)j * n, MX + (size_t)j * n);
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, kept, kept, n, 1.0, Y, n, MX, n, 0.0, Kr, kept);
    if (LAPACKE_dsyevd(LAPACK_COL_MAJOR, 'V', 'U', kept, Kr, kept, ev)) { rc = OLE_ENUM; snprintf(err, errlen, "static correction: dsyevd failed"); goto done; }
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, n, kept, kept, 1.0, Y, n, Kr, kept, 0.0, X, n);
    *phi_out = X;
    X = NULL;
    *w2_out = malloc(sizeof(double) * (size_t)(kept > 0 ? kept : 1));
    if (!*w2_out) { rc = OLE_ENUM; goto done; }
    memcpy(*w2_out, ev, sizeof(double) * (size_t)kept);
    *ns_out = kept;
done:
    free(X); free(MX); free(C); free(Mr); free(Kr); free(ev); free(Y);
    if (rc) { free(*phi_out); *phi_out = NULL; }
    return rc;
}
