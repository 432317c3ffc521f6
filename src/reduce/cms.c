/* cms.c: the components of component mode synthesis (cms.h), Craig & Bampton 1968.  The free
 * DOFs are split by where their nodes lie: at a mast (interface) or inside a span; a DOF coupled
 * (K or M) to another span's interior is moved onto the interface of the mast between them.
 * Spans are grouped into classes by their component matrices (K_II, M_II, K_IB, M_IB, the DOF
 * layout and the droppers' DOFs, within OLE_CMS_SHARE_TOL); per class: the fixed-interface modes
 * K_II phi = w^2 M_II phi up to f_max (LAPACK dsbgvx on the band, the count below f_max from
 * Sylvester's inertia of K_II - w_max^2 M_II), the droppers' static vectors completed against
 * them (ole_static_complete: M-orthonormal, diagonal on K_II, so K_II and M_II stay diagonal in
 * the basis), the constraint modes psi_b = -K_II^-1 K_Ib (band Cholesky), the mass coupling
 * G = Phi^T (M_II psi + M_IB) and the constraint columns' parts of the interface matrices
 * (psi^T M_II psi + psi^T M_IB + M_BI psi; K_BI psi, which makes K_B the Guyan-condensed, exact
 * static interface stiffness: Phi^T (K_II psi + K_IB) = 0).  The residual flexibility of the
 * contact point is local to its span: N_I (K_II^-1 - Phi diag(1/w^2) Phi^T) N_I^T. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <cblas.h>
#include <lapacke.h>
#include "reduce/cms.h"
#include "reduce/modal_system.h"
#include "reduce/modes_cache.h"
#include "model/assemble.h"
#include "numeric/band.h"
#include "base/wallclock.h"

#define X_EPS 1e-9   /* m: a node at a mast (mesh.c's key-point tolerance) */

static int fail(char *err, size_t errlen, const char *what)
{
    snprintf(err, errlen, "component modes: %s", what);
    return OLE_ENUM;
}

static void class_free(ole_cms_class *k)
{
    free(k->w2); free(k->phi); free(k->psi); free(k->G); free(k->Mcc); free(k->Kcc);
    for (int b = 0; b < k->ncol; b++) { free(k->col_row[b]); free(k->col_k[b]); free(k->col_m[b]); }
    free(k->col_nz); free(k->col_row); free(k->col_k); free(k->col_m);
    ole_csc_free(&k->Kii); ole_csc_free(&k->Mii);
    free(k->lay); free(k->load); free(k->el_loc); free(k->Rel);
    memset(k, 0, sizeof *k);
}

void ole_cms_free(ole_cms *c)
{
    if (!c) return;
    for (int s = 0; c->sp && s < c->n_spans; s++) { free(c->sp[s].idof); free(c->sp[s].bif); free(c->sp[s].bcol); }
    for (int k = 0; c->cl && k < c->n_cls; k++) class_free(&c->cl[k]);
    free(c->sp); free(c->cl); free(c->B); free(c->bm0); free(c->xB); free(c->dof_span); free(c->dof_loc);
    ole_csc_free(&c->KB); ole_csc_free(&c->MB);
    memset(c, 0, sizeof *c);
}

/* ---------------------------------------------------------------- partition */

/* the mast at x (within X_EPS), else -1 and *span the span containing x */
static int mast_at(const ole_model *m, double x, int *span)
{
    int lo = 0, hi = m->n_masts - 1;
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (m->mast_x_m[mid] <= x) lo = mid; else hi = mid;
    }
    if (fabs(x - m->mast_x_m[lo]) <= X_EPS) return lo;
    if (fabs(x - m->mast_x_m[hi]) <= X_EPS) return hi;
    *span = lo;
    return -1;
}

/* every free DOF to a span's interior or a mast's interface; B ordered by mast, then DOF */
static int partition(ole_cms *c, char *err, size_t errlen)
{
    const ole_model *m = c->m;
    const ole_csc *K = &m->K;
    int n = c->n, nm = m->n_masts;
    int *mast = malloc(sizeof(int) * (size_t)(n + 1));
    c->dof_span = malloc(sizeof(int) * (size_t)(n + 1));
    c->dof_loc = malloc(sizeof(int) * (size_t)(n + 1));
    c->bm0 = calloc((size_t)nm + 2, sizeof(int));
    if (!mast || !c->dof_span || !c->dof_loc || !c->bm0) { free(mast); return fail(err, errlen, "out of memory"); }
    for (int i = 0; i < m->n_nodes; i++) {
        const ole_node *nd = &m->nodes[i];
        int sp = -1, mj = mast_at(m, nd->x_m, &sp);
        for (int r = 0; r < 2; r++) {
            int d = r ? nd->dof_r : nd->dof_u;
            if (d < 0) continue;
            mast[d] = mj;
            c->dof_span[d] = mj >= 0 ? -1 : sp;
        }
    }
    for (int changed = 1; changed; ) {   /* a coupling between two spans' interiors: onto the mast between them */
        changed = 0;
        for (int64_t j = 0; j < n; j++)
            for (int64_t p = K->colptr[j]; p < K->colptr[j + 1]; p++) {
                int i = (int)K->rowind[p], a = c->dof_span[i], b = c->dof_span[j];
                if (a < 0 || b < 0 || a == b) continue;
                if (abs(a - b) > 1) {
                    free(mast);
                    snprintf(err, errlen, "component modes: unknowns %d and %d couple across a whole span (spans %d and %d)",
                             i, (int)j, a + 1, b + 1);
                    return OLE_EINPUT;
                }
                mast[i] = mast[j] = a > b ? a : b;
                c->dof_span[i] = c->dof_span[j] = -1;
                changed = 1;
            }
    }
    for (int64_t j = 0; j < n; j++)   /* an interior couples only to its span and the span's two masts */
        for (int64_t p = K->colptr[j]; p < K->colptr[j + 1]; p++) {
            int i = (int)K->rowind[p], s = c->dof_span[i];
            if (s < 0 || c->dof_span[j] >= 0 || mast[j] == s || mast[j] == s + 1) continue;
            free(mast);
            snprintf(err, errlen, "component modes: unknown %d of span %d couples to mast %d's interface", i, s + 1, mast[j] + 1);
            return OLE_EINPUT;
        }
    for (int d = 0; d < n; d++) if (c->dof_span[d] < 0) c->bm0[mast[d] + 1]++;
    for (int j = 0; j < nm; j++) c->bm0[j + 1] += c->bm0[j];
    c->nB = c->bm0[nm];
    c->B = malloc(sizeof(int) * (size_t)(c->nB + 1));
    c->xB = malloc(sizeof(int) * (size_t)(c->nB + 1));
    int *fill = malloc(sizeof(int) * (size_t)(nm + 1));
    if (!c->B || !c->xB || !fill) { free(mast); free(fill); return fail(err, errlen, "out of memory"); }
    memcpy(fill, c->bm0, sizeof(int) * (size_t)nm);
    for (int d = 0; d < n; d++)
        if (c->dof_span[d] < 0) { c->dof_loc[d] = fill[mast[d]]; c->B[fill[mast[d]]++] = d; }
    free(fill);
    free(mast);
    return OLE_OK;
}

/* ---------------------------------------------------------------- classes */

static int same_csc(const ole_csc *A, const ole_csc *B, double tol)
{
    if (A->n != B->n || A->nnz != B->nnz) return 0;
    if (memcmp(A->colptr, B->colptr, sizeof(int64_t) * (size_t)(A->n + 1)) ||
        memcmp(A->rowind, B->rowind, sizeof(int64_t) * (size_t)A->nnz)) return 0;
    for (int64_t p = 0; p < A->nnz; p++) if (!(fabs(A->val[p] - B->val[p]) <= tol)) return 0;
    return 1;
}

static double max_abs(const ole_csc *A)
{
    double v = 0;
    for (int64_t p = 0; p < A->nnz; p++) v = fmax(v, fabs(A->val[p]));
    return v;
}

/* a span's component, before it is matched to a class */
typedef struct {
    ole_csc K, M;
    unsigned char *lay;
    int nl, *load, n_el, *el_loc;
} span_comp;

static void comp_free(span_comp *q)
{
    ole_csc_free(&q->K); ole_csc_free(&q->M);
    free(q->lay); free(q->load); free(q->el_loc);
    memset(q, 0, sizeof *q);
}

/* span s's interior matrices, layout, dropper DOFs and contact-wire elements (keep: n entries -1, left so) */
static int span_component(const ole_cms *c, const ole_system *sys, int s, int *keep, const int *dof_lay, span_comp *q)
{
    const ole_model *m = c->m;
    const ole_cms_span *sp = &c->sp[s];
    int ni = sp->ni, rc = OLE_OK;
    memset(q, 0, sizeof *q);
    for (int i = 0; i < ni; i++) keep[sp->idof[i]] = i;
    q->lay = malloc((size_t)ni + 1);
    q->load = malloc(sizeof(int) * (2 * (size_t)sys->nd + 1));
    q->n_el = m->mast_node_c[s + 1] - m->mast_node_c[s];
    q->el_loc = malloc(sizeof(int) * (4 * (size_t)q->n_el + 1));
    if (!q->lay || !q->load || !q->el_loc || ole_csc_sub(&m->K, keep, ni, &q->K) || ole_csc_sub(&m->M, keep, ni, &q->M))
        rc = OLE_ENUM;
    for (int i = 0; !rc && i < ni; i++) q->lay[i] = (unsigned char)dof_lay[sp->idof[i]];
    for (int d = 0; !rc && d < sys->nd; d++) {
        int dc = sys->d_c[d], dm = sys->d_m[d];
        int ic = dc >= 0 && c->dof_span[dc] == s, im = dm >= 0 && c->dof_span[dm] == s;
        if (!ic && !im) continue;
        q->load[2 * q->nl] = ic ? keep[dc] : -1;
        q->load[2 * q->nl + 1] = im ? keep[dm] : -1;
        q->nl++;
    }
    for (int e = 0; !rc && e < q->n_el; e++) {
        int ne = m->mast_node_c[s] + e;
        int dofs[4] = { m->nodes[ne].dof_u, m->nodes[ne].dof_r, m->nodes[ne + 1].dof_u, m->nodes[ne + 1].dof_r };
        for (int a = 0; a < 4; a++) q->el_loc[4 * e + a] = dofs[a] >= 0 && c->dof_span[dofs[a]] == s ? keep[dofs[a]] : -1;
    }
    for (int i = 0; i < ni; i++) keep[sp->idof[i]] = -1;
    return rc;
}

static int same_component(const ole_cms_class *k, const span_comp *q)
{
    if (k->ni != (int)q->K.n || k->nl != q->nl || k->n_el != q->n_el) return 0;
    if (memcmp(k->lay, q->lay, (size_t)k->ni) || memcmp(k->load, q->load, sizeof(int) * 2 * (size_t)k->nl) ||
        memcmp(k->el_loc, q->el_loc, sizeof(int) * 4 * (size_t)k->n_el)) return 0;
    return same_csc(&k->Kii, &q->K, OLE_CMS_SHARE_TOL * k->kmax) && same_csc(&k->Mii, &q->M, OLE_CMS_SHARE_TOL * k->mmax);
}

/* the class column of FE DOF b's coupling to span sp's interior: an existing one within the
 * tolerance, or a new one; -1: out of memory */
static int class_column(const ole_cms *c, ole_cms_class *k, const ole_cms_span *sp, int b, const int *keep)
{
    const ole_csc *K = &c->m->K, *M = &c->m->M;
    int nz = 0, rows[64];
    double kv[64], mv[64];
    for (int64_t p = K->colptr[b]; p < K->colptr[b + 1]; p++) {
        int r = (int)K->rowind[p];
        if (c->dof_span[r] != (int)(sp - c->sp)) continue;
        if (nz == 64) return -1;   /* a boundary DOF coupled to more than 64 interior DOFs: not a beam mesh */
        rows[nz] = keep[r];
        kv[nz] = K->val[p];
        mv[nz] = M->val[p];   /* M on K's pattern (model.c) */
        nz++;
    }
    for (int j = 0; j < k->ncol; j++) {
        if (k->col_nz[j] != nz || memcmp(k->col_row[j], rows, sizeof(int) * (size_t)nz)) continue;
        int same = 1;
        for (int e = 0; e < nz && same; e++)
            same = fabs(k->col_k[j][e] - kv[e]) <= OLE_CMS_SHARE_TOL * k->kmax &&
                   fabs(k->col_m[j][e] - mv[e]) <= OLE_CMS_SHARE_TOL * k->mmax;
        if (same) return j;
    }
    if (k->ncol == k->cap_col) {
        int cap = 2 * k->cap_col + 8;
        int *cn = realloc(k->col_nz, sizeof(int) * (size_t)cap);
        if (cn) k->col_nz = cn;
        int **cr = realloc(k->col_row, sizeof(int *) * (size_t)cap);
        if (cr) k->col_row = cr;
        double **ck = realloc(k->col_k, sizeof(double *) * (size_t)cap);
        if (ck) k->col_k = ck;
        double **cm = realloc(k->col_m, sizeof(double *) * (size_t)cap);
        if (cm) k->col_m = cm;
        if (!cn || !cr || !ck || !cm) return -1;
        k->cap_col = cap;
    }
    int j = k->ncol;
    k->col_row[j] = malloc(sizeof(int) * (size_t)(nz + 1));
    k->col_k[j] = malloc(sizeof(double) * (size_t)(nz + 1));
    k->col_m[j] = malloc(sizeof(double) * (size_t)(nz + 1));
    if (!k->col_row[j] || !k->col_k[j] || !k->col_m[j]) { free(k->col_row[j]); free(k->col_k[j]); free(k->col_m[j]); return -1; }
    memcpy(k->col_row[j], rows, sizeof(int) * (size_t)nz);
    memcpy(k->col_k[j], kv, sizeof(double) * (size_t)nz);
    memcpy(k->col_m[j], mv, sizeof(double) * (size_t)nz);
    k->col_nz[j] = nz;
    k->ncol++;
    return j;
}

/* every span's interior, its class (an equal one, or a new class of it) and its boundary columns */
static int classify(ole_cms *c, const ole_system *sys, char *err, size_t errlen)
{
    const ole_model *m = c->m;
    int n = c->n, ns = c->n_spans, rc = OLE_OK;
    int *keep = malloc(sizeof(int) * (size_t)(n + 1)), *lay = malloc(sizeof(int) * (size_t)(n + 1));
    int *cnt = calloc((size_t)ns + 1, sizeof(int));
    c->sp = calloc((size_t)ns, sizeof *c->sp);
    c->cl = calloc((size_t)ns, sizeof *c->cl);
    if (!keep || !lay || !cnt || !c->sp || !c->cl) { free(keep); free(lay); free(cnt); return fail(err, errlen, "out of memory"); }
    for (int i = 0; i < n; i++) keep[i] = -1;
    for (int i = 0; i < m->n_nodes; i++) {
        int role = (int)m->wires[m->nodes[i].wire].role;   /* (each stitch wire is a wire of its own) */
        if (m->nodes[i].dof_u >= 0) lay[m->nodes[i].dof_u] = 2 * role;
        lay[m->nodes[i].dof_r] = 2 * role + 1;
    }
    for (int d = 0; d < n; d++) if (c->dof_span[d] >= 0) cnt[c->dof_span[d]]++;
    for (int s = 0; s < ns && !rc; s++) {
        ole_cms_span *sp = &c->sp[s];
        sp->ni = 0;
        sp->idof = malloc(sizeof(int) * (size_t)(cnt[s] + 1));
        sp->nb = c->bm0[s + 2] - c->bm0[s];
        sp->bif = malloc(sizeof(int) * (size_t)(sp->nb + 1));
        sp->bcol = malloc(sizeof(int) * (size_t)(sp->nb + 1));
        sp->el0 = m->mast_node_c[s];
        if (!sp->idof || !sp->bif || !sp->bcol) rc = OLE_ENUM;
        for (int j = 0; !rc && j < sp->nb; j++) sp->bif[j] = c->bm0[s] + j;
    }
    for (int d = 0; d < n && !rc; d++)
        if (c->dof_span[d] >= 0) { ole_cms_span *sp = &c->sp[c->dof_span[d]]; c->dof_loc[d] = sp->ni; sp->idof[sp->ni++] = d; }
    for (int s = 0; s < ns && !rc; s++) {
        ole_cms_span *sp = &c->sp[s];
        span_comp q;
        if (span_component(c, sys, s, keep, lay, &q)) { comp_free(&q); rc = OLE_ENUM; break; }
        int k = 0;
        while (k < c->n_cls && !same_component(&c->cl[k], &q)) k++;
        ole_cms_class *cl = &c->cl[k];
        if (k == c->n_cls) {   /* a new class: it keeps the span's component */
            c->n_cls++;
            cl->ni = sp->ni;
            cl->Kii = q.K; cl->Mii = q.M;
            cl->kmax = max_abs(&q.K); cl->mmax = max_abs(&q.M);
            cl->lay = q.lay; cl->nl = q.nl; cl->load = q.load; cl->n_el = q.n_el; cl->el_loc = q.el_loc;
            memset(&q, 0, sizeof q);
        }
        comp_free(&q);
        sp->cls = k;
        cl->n_spans++;
        for (int i = 0; i < sp->ni; i++) keep[sp->idof[i]] = i;
        for (int j = 0; j < sp->nb && !rc; j++)
            if ((sp->bcol[j] = class_column(c, cl, sp, c->B[sp->bif[j]], keep)) < 0) rc = OLE_ENUM;
        for (int i = 0; i < sp->ni; i++) keep[sp->idof[i]] = -1;
    }
    free(keep); free(lay); free(cnt);
    return rc ? fail(err, errlen, "out of memory") : OLE_OK;
}

/* ---------------------------------------------------------------- a class's basis */

/* A (symmetric, full storage) into LAPACK's upper band storage (column-major, ldab = kd + 1) */
static void to_band(const ole_csc *A, int kd, double *ab)
{
    int ld = kd + 1;
    memset(ab, 0, sizeof(double) * (size_t)ld * (size_t)A->n);
    for (int64_t j = 0; j < A->n; j++)
        for (int64_t p = A->colptr[j]; p < A->colptr[j + 1]; p++) {
            int64_t i = A->rowind[p];
            if (i <= j && j - i <= kd) ab[(size_t)(kd + i - j) + (size_t)j * (size_t)ld] = A->val[p];
        }
}

static int band_width(const ole_csc *A)
{
    int64_t w = 0;
    for (int64_t j = 0; j < A->n; j++)
        for (int64_t p = A->colptr[j]; p < A->colptr[j + 1]; p++) w = llabs(A->rowind[p] - j) > w ? llabs(A->rowind[p] - j) : w;
    return (int)w;
}

/* eigenvalues of K_II x = l M_II x below w2max: Sylvester's inertia of K_II - w2max M_II (band LDL^T) */
static int count_below(const ole_csc *K, const ole_csc *M, double w2max, int *count)
{
    ole_band b;
    if (ole_band_init(&b, K)) return OLE_ENUM;
    int64_t *map = malloc(sizeof(int64_t) * (size_t)(K->nnz + 1)), neg = 0;
    double *Dk = calloc(ole_band_dsize(&b), sizeof(double)), *Dm = calloc(ole_band_dsize(&b), sizeof(double));
    double *L = calloc(ole_band_lsize(&b), sizeof(double)), dmin;
    int rc = !map || !Dk || !Dm || !L || ole_band_map(&b, K, map) ? OLE_ENUM : OLE_OK;
    if (!rc) {
        ole_band_gather(&b, K, map, K->val, Dk);
        ole_band_gather(&b, M, map, M->val, Dm);   /* M on K's pattern */
        for (size_t i = 0; i < ole_band_dsize(&b); i++) Dk[i] -= w2max * Dm[i];
        if (ole_band_factor_indef(&b, Dk, L, &neg, &dmin)) rc = OLE_ENUM;
    }
    *count = (int)neg;
    free(map); free(Dk); free(Dm); free(L);
    return rc;
}

/* the fixed-interface modes below fmax (INFINITY: all) into Z (ni x *ne column-major, M-normalised,
 * allocated) and w (ascending): spectrum slicing on the band (eigen_slice.c; 5 times faster than LAPACK's
 * dsbgvx on a 956-DOF span), LAPACK dense for all modes of a small interior */
static int interior_modes(const ole_cms_class *k, double fmax_hz, double **Z, double *w, int *ne, char *err, size_t errlen)
{
    int ni = k->ni, want = ni, rc;
    double w2 = isfinite(fmax_hz) ? pow(2 * OLE_PI * fmax_hz, 2) : INFINITY;
    *Z = NULL;
    *ne = 0;
    if (isfinite(w2) && count_below(&k->Kii, &k->Mii, w2, &want)) return fail(err, errlen, "inertia count failed");
    if (want <= 0) return OLE_OK;
    if (!isfinite(w2) || ni <= 64 || want >= ni - 1) {   /* (slicing finds at most ni - 1) */
        *Z = malloc(sizeof(double) * (size_t)ni * (size_t)ni);
        if (!*Z) return fail(err, errlen, "out of memory");
        if ((rc = ole_eig_dense(&k->Kii, &k->Mii, ni, w, *Z, err, errlen))) { free(*Z); *Z = NULL; return rc; }
        *ne = want;
        return OLE_OK;
    }
    double *lam = NULL, *res = NULL;
    ole_slice_info si;
    int got = 0;
    rc = ole_eig_slice(&k->Kii, &k->Mii, 0, w2, NULL, &got, &lam, Z, &res, &si, err, errlen);
    free(res);
    ole_slice_info_free(&si);
    if (!rc && got != want) rc = fail(err, errlen, "the fixed-interface eigen-solve missed modes");
    if (rc) { free(lam); free(*Z); *Z = NULL; return rc; }
    memcpy(w, lam, sizeof(double) * (size_t)got);
    free(lam);
    *ne = got;
    return OLE_OK;
}

/* X (ni x nr, column-major) = K_II^-1 X with the band Cholesky factor fk */
static int kii_solve(int ni, int kd, const double *fk, double *X, int nr)
{
    if (nr <= 0 || ni <= 0) return OLE_OK;
    return LAPACKE_dpbtrs(LAPACK_COL_MAJOR, 'U', ni, kd, nr, fk, kd + 1, X, ni) ? OLE_ENUM : OLE_OK;
}

/* the droppers' static vectors (K_II^-1 of each force pair) completed against the modes */
static int static_vectors(ole_cms_class *k, int kd, const double *fk, const double *Z, int ne, double **ps, double **w2s,
                          int *ns, char *err, size_t errlen)
{
    int ni = k->ni;
    *ps = *w2s = NULL;
    *ns = 0;
    if (!k->nl) return OLE_OK;
    double *X = calloc((size_t)ni * (size_t)k->nl, sizeof(double));
    if (!X) return fail(err, errlen, "out of memory");
    for (int l = 0; l < k->nl; l++) {
        if (k->load[2 * l] >= 0) X[(size_t)l * ni + k->load[2 * l]] = -1.0;
        if (k->load[2 * l + 1] >= 0) X[(size_t)l * ni + k->load[2 * l + 1]] = 1.0;
    }
    if (kii_solve(ni, kd, fk, X, k->nl)) { free(X); return fail(err, errlen, "static vectors: K_II solve failed"); }
    return ole_static_complete(&k->Kii, &k->Mii, Z, ne, X, k->nl, ps, w2s, ns, err, errlen);
}

/* constraint modes, G and the columns' parts of the interface matrices */
static int constraint_modes(ole_cms_class *k, int kd, const double *fk)
{
    int ni = k->ni, nc = k->ncol, kk = k->k;
    size_t sz = (size_t)ni * (size_t)nc + 1;
    double *X = calloc(sz, sizeof(double)), *MX = calloc(sz, sizeof(double)), *t = calloc((size_t)ni + 1, sizeof(double));
    k->psi = calloc(sz, sizeof(double));
    k->G = calloc((size_t)nc * (size_t)kk + 1, sizeof(double));
    k->Mcc = calloc((size_t)nc * (size_t)nc + 1, sizeof(double));
    k->Kcc = calloc((size_t)nc * (size_t)nc + 1, sizeof(double));
    int rc = !X || !MX || !t || !k->psi || !k->G || !k->Mcc || !k->Kcc ? OLE_ENUM : OLE_OK;
    for (int b = 0; !rc && b < nc; b++)
        for (int e = 0; e < k->col_nz[b]; e++) X[(size_t)b * ni + k->col_row[b][e]] = -k->col_k[b][e];
    if (!rc) rc = kii_solve(ni, kd, fk, X, nc);
    for (int b = 0; !rc && b < nc; b++) {   /* psi_b, M_II psi_b, G's row b = Phi^T (M_II psi_b + M_Ib) */
        double *x = X + (size_t)b * ni, *mx = MX + (size_t)b * ni;
        for (int i = 0; i < ni; i++) k->psi[(size_t)i * nc + b] = x[i];
        ole_csc_mul(&k->Mii, x, mx);
        memcpy(t, mx, sizeof(double) * (size_t)ni);
        for (int e = 0; e < k->col_nz[b]; e++) t[k->col_row[b][e]] += k->col_m[b][e];
        if (kk > 0) cblas_dgemv(CblasRowMajor, CblasTrans, ni, kk, 1.0, k->phi, kk, t, 1, 0.0, k->G + (size_t)b * kk, 1);
    }
    for (int a = 0; !rc && a < nc; a++)   /* psi_a^T M_II psi_b + psi_a^T M_Ib + M_aI psi_b; K_aI psi_b */
        for (int b = 0; b < nc; b++) {
            const double *xa = X + (size_t)a * ni, *xb = X + (size_t)b * ni;
            double mm = cblas_ddot(ni, xa, 1, MX + (size_t)b * ni, 1), kv = 0;
            for (int e = 0; e < k->col_nz[b]; e++) mm += xa[k->col_row[b][e]] * k->col_m[b][e];
            for (int e = 0; e < k->col_nz[a]; e++) {
                mm += k->col_m[a][e] * xb[k->col_row[a][e]];
                kv += k->col_k[a][e] * xb[k->col_row[a][e]];
            }
            k->Mcc[(size_t)a * nc + b] = mm;
            k->Kcc[(size_t)a * nc + b] = kv;
        }
    free(X); free(MX); free(t);
    return rc;
}

/* the residual flexibility on each contact-wire element: K_II^-1 - Phi diag(1/w^2) Phi^T on its DOFs */
static int residual_flexibility(ole_cms_class *k, int kd, const double *fk)
{
    int ni = k->ni, kk = k->k, rc = OLE_OK;
    enum { BATCH = 64 };
    k->Rel = calloc((size_t)16 * (size_t)(k->n_el + 1), sizeof(double));
    double *X = malloc(sizeof(double) * (size_t)ni * BATCH);
    int *col = malloc(sizeof(int) * (size_t)(ni + 1));   /* local DOF -> its column in the batch, -1 */
    if (!k->Rel || !X || !col) { free(X); free(col); return OLE_ENUM; }
    for (int i = 0; i < ni; i++) col[i] = -1;
    for (int e0 = 0; e0 < k->n_el && !rc; ) {   /* elements e0 .. e1 - 1 whose DOFs fit one batch */
        int nb = 0, e1 = e0;
        memset(X, 0, sizeof(double) * (size_t)ni * BATCH);
        for (; e1 < k->n_el; e1++) {
            int need = 0;
            for (int a = 0; a < 4; a++) { int l = k->el_loc[4 * e1 + a]; need += l >= 0 && col[l] < 0; }
            if (nb + need > BATCH) break;
            for (int a = 0; a < 4; a++) {
                int l = k->el_loc[4 * e1 + a];
                if (l < 0 || col[l] >= 0) continue;
                col[l] = nb;
                X[(size_t)nb++ * ni + l] = 1.0;
            }
        }
        rc = kii_solve(ni, kd, fk, X, nb);
        for (int e = e0; e < e1 && !rc; e++)
            for (int a = 0; a < 4; a++)
                for (int b = 0; b < 4; b++) {
                    int la = k->el_loc[4 * e + a], lb = k->el_loc[4 * e + b];
                    if (la < 0 || lb < 0) continue;
                    double r = X[(size_t)col[la] * ni + lb];
                    for (int q = 0; q < kk; q++) r -= k->phi[(size_t)la * kk + q] * k->phi[(size_t)lb * kk + q] / k->w2[q];
                    k->Rel[(size_t)16 * e + 4 * a + b] = r;
                }
        for (int e = e0; e < e1; e++) for (int a = 0; a < 4; a++) if (k->el_loc[4 * e + a] >= 0) col[k->el_loc[4 * e + a]] = -1;
        e0 = e1;
    }
    free(X); free(col);
    return rc;
}

static int class_basis(ole_cms *c, ole_cms_class *k, char *err, size_t errlen)
{
    double t0 = ole_now_s();
    int ni = k->ni, kd = band_width(&k->Kii), ld = kd + 1, ne = 0, ns = 0, rc;
    double *Z = NULL, *ps = NULL, *w2s = NULL, *w = malloc(sizeof(double) * (size_t)(ni + 1));
    double *fk = malloc(sizeof(double) * (size_t)ld * (size_t)(ni + 1));
    if (!w || !fk) { free(w); free(fk); return fail(err, errlen, "out of memory"); }
    to_band(&k->Kii, kd, fk);
    if (ni > 0 && LAPACKE_dpbtrf(LAPACK_COL_MAJOR, 'U', ni, kd, fk, ld)) {
        free(w); free(fk);
        return fail(err, errlen, "a span's stiffness with its interfaces fixed is not positive definite");
    }
    rc = ni > 0 ? interior_modes(k, c->fmax_hz, &Z, w, &ne, err, errlen) : OLE_OK;
    if (rc) { free(w); free(fk); return rc; }
    if (c->static_vectors) rc = static_vectors(k, kd, fk, Z, ne, &ps, &w2s, &ns, err, errlen);
    k->n_eig = ne;
    k->n_static = ns;
    k->k = ne + ns;
    k->w2 = malloc(sizeof(double) * (size_t)(k->k + 1));
    k->phi = malloc(sizeof(double) * ((size_t)ni * (size_t)k->k + 1));
    if (!rc && (!k->w2 || !k->phi)) rc = fail(err, errlen, "out of memory");
    for (int j = 0; !rc && j < k->k; j++) {
        const double *col = j < ne ? Z + (size_t)j * ni : ps + (size_t)(j - ne) * ni;
        k->w2[j] = j < ne ? w[j] : w2s[j - ne];
        for (int i = 0; i < ni; i++) k->phi[(size_t)i * k->k + j] = col[i];
    }
    free(Z); free(ps); free(w2s); free(w);
    if (!rc && constraint_modes(k, kd, fk)) rc = fail(err, errlen, "constraint modes: out of memory or K_II solve failed");
    if (!rc && c->resflex && residual_flexibility(k, kd, fk)) rc = fail(err, errlen, "residual flexibility: out of memory");
    free(fk);
    k->t_eigen_s = ole_now_s() - t0;
    return rc;
}

/* ---------------------------------------------------------------- the assembled interface */

static int interface_matrices(ole_cms *c)
{
    const ole_model *m = c->m;
    const ole_csc *K = &m->K, *M = &m->M;
    ole_triplets tk = { .n = c->nB }, tm = { .n = c->nB };
    int rc = 0;
    for (int jb = 0; jb < c->nB; jb++) {
        int64_t j = c->B[jb];
        for (int64_t p = K->colptr[j]; p < K->colptr[j + 1]; p++) {
            int i = (int)K->rowind[p];
            if (c->dof_span[i] >= 0) continue;
            rc |= ole_trip_add(&tk, c->dof_loc[i], jb, K->val[p]);
            rc |= ole_trip_add(&tm, c->dof_loc[i], jb, M->val[p]);
        }
    }
    for (int s = 0; s < c->n_spans; s++) {
        const ole_cms_span *sp = &c->sp[s];
        const ole_cms_class *k = &c->cl[sp->cls];
        for (int a = 0; a < sp->nb; a++)
            for (int b = 0; b < sp->nb; b++) {
                size_t q = (size_t)sp->bcol[a] * (size_t)k->ncol + (size_t)sp->bcol[b];
                rc |= ole_trip_add(&tk, sp->bif[a], sp->bif[b], k->Kcc[q]);
                rc |= ole_trip_add(&tm, sp->bif[a], sp->bif[b], k->Mcc[q]);
            }
    }
    if (!rc) rc = ole_csc_from_triplets(&tk, &c->KB) || ole_csc_from_triplets(&tm, &c->MB);
    ole_trip_free(&tk); ole_trip_free(&tm);
    return rc ? OLE_ENUM : OLE_OK;
}

/* positions along x: mast 0's interface, span 0's basis, mast 1's interface, ... */
static void layout(ole_cms *c)
{
    int pos = 0, nm = c->n_masts;
    for (int j = 0; j < nm; j++) {
        if (j > 0) c->sp[j - 1].hi = pos + (c->bm0[j + 1] - c->bm0[j]);
        if (j < c->n_spans) c->sp[j].lo = pos;
        for (int i = c->bm0[j]; i < c->bm0[j + 1]; i++) c->xB[i] = pos++;
        if (j < c->n_spans) { c->sp[j].eo = pos; pos += c->cl[c->sp[j].cls].k; }
    }
    c->nx = pos;
}

int ole_cms_build(const ole_model *m, const ole_system *s, const ole_cms_opts *o, ole_cms *c, char *err, size_t errlen)
{
    double t0 = ole_now_s(), fmax_hz = o->fmax_hz;
    memset(c, 0, sizeof *c);
    if (!(fmax_hz > 0)) {
        snprintf(err, errlen, "component modes: give the spans' highest frequency (--fmax HZ > 0)");
        return OLE_EINPUT;
    }
    if (m->n_cw > 1) {   /* the contacts' rows are those of the first contact wire's elements */
        snprintf(err, errlen, "component modes: twin contact wires are not supported (one contact wire; the modal reduction "
                 "or the full model run them)");
        return OLE_EINPUT;
    }
    c->m = m;
    c->n = m->n_dof;
    c->n_masts = m->n_masts;
    c->n_spans = m->n_masts - 1;
    c->fmax_hz = fmax_hz;
    c->static_vectors = o->static_vectors;
    c->resflex = o->resflex;
    int rc = partition(c, err, errlen);
    if (!rc) rc = classify(c, s, err, errlen);
    uint64_t saved = 0;   /* the last entry written (kept by the size limit) */
    for (int k = 0; !rc && k < c->n_cls; k++) {   /* each component from the cache, or computed (and saved) */
        uint64_t key = o->cache_dir ? ole_cms_class_key(c, k) : 0;
        int got = o->cache_dir ? ole_cms_cache_load(o->cache_dir, key, c->resflex, &c->cl[k]) : OLE_CACHE_ABSENT;
        if (got == OLE_CACHE_HIT) { c->n_cached++; continue; }
        c->n_stale += got == OLE_CACHE_INVALID;
        c->n_foreign += got == OLE_CACHE_FOREIGN;
        rc = class_basis(c, &c->cl[k], err, errlen);
        if (!rc && o->cache_dir && got != OLE_CACHE_FOREIGN && !ole_cms_cache_save(o->cache_dir, key, &c->cl[k]))   /* best effort */
            saved = key;
    }
    if (!rc && saved && o->cache_max_bytes > 0) (void)ole_modes_cache_trim(o->cache_dir, o->cache_max_bytes, saved);
    if (!rc && interface_matrices(c)) rc = fail(err, errlen, "out of memory");
    if (!rc) {
        layout(c);
        for (int sp = 0; sp < c->n_spans; sp++) {
            c->n_eig += c->cl[c->sp[sp].cls].n_eig;
            c->n_static += c->cl[c->sp[sp].cls].n_static;
        }
    }
    if (rc) ole_cms_free(c);
    else c->t_build_s = ole_now_s() - t0;
    return rc;
}

/* ---------------------------------------------------------------- T */

void ole_cms_add_row(const ole_cms *c, int dof, double coef, double *dense, int *lo, int *hi)
{
    int s = c->dof_span[dof], l = c->dof_loc[dof], a, b;
    if (s < 0) {
        a = c->xB[l];
        dense[a] += coef;
        b = a + 1;
    } else {
        const ole_cms_span *sp = &c->sp[s];
        const ole_cms_class *k = &c->cl[sp->cls];
        const double *ps = k->psi + (size_t)l * k->ncol, *ph = k->phi + (size_t)l * k->k;
        for (int j = 0; j < sp->nb; j++) dense[c->xB[sp->bif[j]]] += coef * ps[sp->bcol[j]];
        for (int q = 0; q < k->k; q++) dense[sp->eo + q] += coef * ph[q];
        a = sp->lo;
        b = sp->hi;
    }
    if (a < *lo) *lo = a;
    if (b > *hi) *hi = b;
}

void ole_cms_expand(const ole_cms *c, const double *x, double *u)
{
    for (int d = 0; d < c->n; d++) {
        int s = c->dof_span[d], l = c->dof_loc[d];
        if (s < 0) { u[d] = x[c->xB[l]]; continue; }
        const ole_cms_span *sp = &c->sp[s];
        const ole_cms_class *k = &c->cl[sp->cls];
        const double *ps = k->psi + (size_t)l * k->ncol, *ph = k->phi + (size_t)l * k->k;
        double v = 0;
        for (int j = 0; j < sp->nb; j++) v += ps[sp->bcol[j]] * x[c->xB[sp->bif[j]]];
        for (int q = 0; q < k->k; q++) v += ph[q] * x[sp->eo + q];
        u[d] = v;
    }
}

int ole_cms_matrices(const ole_cms *c, ole_csc *Mr, ole_csc *Kr)
{
    ole_triplets tm = { .n = c->nx }, tk = { .n = c->nx };
    int rc = 0;
    for (int s = 0; s < c->n_spans; s++) {
        const ole_cms_span *sp = &c->sp[s];
        const ole_cms_class *k = &c->cl[sp->cls];
        for (int q = 0; q < k->k; q++) {
            rc |= ole_trip_add(&tm, sp->eo + q, sp->eo + q, 1.0);
            rc |= ole_trip_add(&tk, sp->eo + q, sp->eo + q, k->w2[q]);
            for (int j = 0; j < sp->nb; j++) {
                double g = k->G[(size_t)sp->bcol[j] * k->k + q];
                int xb = c->xB[sp->bif[j]];
                rc |= ole_trip_add(&tm, sp->eo + q, xb, g);
                rc |= ole_trip_add(&tm, xb, sp->eo + q, g);
                rc |= ole_trip_add(&tk, sp->eo + q, xb, 0.0);
                rc |= ole_trip_add(&tk, xb, sp->eo + q, 0.0);
            }
        }
    }
    for (int64_t j = 0; j < c->KB.n; j++)
        for (int64_t p = c->KB.colptr[j]; p < c->KB.colptr[j + 1]; p++) {
            rc |= ole_trip_add(&tk, c->xB[c->KB.rowind[p]], c->xB[j], c->KB.val[p]);
            rc |= ole_trip_add(&tm, c->xB[c->KB.rowind[p]], c->xB[j], c->MB.val[p]);
        }
    if (!rc) rc = ole_csc_from_triplets(&tm, Mr) || ole_csc_from_triplets(&tk, Kr);
    ole_trip_free(&tm); ole_trip_free(&tk);
    return rc ? OLE_ENUM : OLE_OK;
}
