/* integrate_newmark.c: fixed-step implicit Newmark (Newmark 1959, average acceleration
 * beta = 1/4, gamma = 1/2) or HHT-alpha (Hilber, Hughes & Taylor 1977: alpha in [-1/3, 0],
 * beta = (1 - alpha)^2 / 4, gamma = 1/2 - alpha) for the system of system.c.  K_eff of the
 * catenary is symmetric positive definite: its band factor U D U^T (band.c, DOFs
 * numbered along the line) is computed once and again, from the first row that changed, when
 * the slack-dropper set changes; the pantographs and penalty contacts are condensed exactly
 * (Schur complement) each step, from the forward substitutions of the contact loads alone. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "simd.h"
#include "band.h"
#include "record.h"
#include "integrate.h"

/* Default step 1 ms: output is at 1 kHz, a 0.5 m element is crossed at 83 m/s
 * (300 km/h) in 6 ms, and the 20 Hz band of the statistics has > 50 steps per period
 * (average-acceleration period error (w h)^2 / 12 < 0.14 % there). */
#define NM_DEFAULT_DT_S 1e-3
#define NM_MAXIT 8            /* active-set passes per step */
#define NM_WMAX 64            /* band widths beyond this are refused (mesh.c numbering gives <= 8) */

typedef struct {
    const ole_system *s;
    int n, P, np, N, nd, nr, nq;
    double h, al, sc, be, ga, ca, bh, ka;   /* sc = 1 + alpha, ca = 1/(beta h^2), bh = 1/(beta h), ka = 1/(2 beta) - 1 */
    int64_t *dpos;                          /* per dropper: (c,c) (m,m) (c,m) in Dk, -1 none */
    double *Db, *Dk, *L;                    /* K_eff of all droppers taut / of the slack set, by
                                             * diagonals; its band factor U D U^T */
    int64_t zr[2 * OLE_MAX_PANTO];          /* Z_p = U^-1 N_p^T is nonzero on [zr[2p], zr[2p+1]) */
    unsigned char *sl_f, *sl_u, *on_u;      /* slack droppers factorized / in use; contacts in use */
    double *y0, *y1, *A0, *A1, *yp, *R, *F0, *B, *G, *g0, *g1, *yi, *App, *D, *db, *evt;
    int *evi;
    ole_contact ct[OLE_MAX_PANTO];
    double *ex;                             /* n: dropper and contact forces (zero elsewhere) */
    double nonfinite;                       /* NaN if the last pass met a non-finite catenary value */
} nm_t;

/* A x = b in place (A row-major n x n), partial pivoting */
static int dense_solve(int n, double *A, double *b)
{
    for (int k = 0; k < n; k++) {
        int pv = k;
        for (int i = k + 1; i < n; i++) if (fabs(A[i * n + k]) > fabs(A[pv * n + k])) pv = i;
        if (A[pv * n + k] == 0.0) return -1;
        if (pv != k) {
            for (int j = 0; j < n; j++) { double t = A[k * n + j]; A[k * n + j] = A[pv * n + j]; A[pv * n + j] = t; }
            double t = b[k]; b[k] = b[pv]; b[pv] = t;
        }
        for (int i = k + 1; i < n; i++) {
            double f = A[i * n + k] / A[k * n + k];
            for (int j = k; j < n; j++) A[i * n + j] -= f * A[k * n + j];
            b[i] -= f * b[k];
        }
    }
    for (int k = n - 1; k >= 0; k--) {
        for (int j = k + 1; j < n; j++) b[k] -= A[k * n + j] * b[j];
        b[k] /= A[k * n + k];
    }
    return 0;
}

/* blocks of y: b = 0 catenary, 1 pantographs: displacement / velocity offsets in y, offset in A, length */
static void blk(const nm_t *w, int b, int *q, int *v, int *a, int *len)
{
    *q = b ? 2 * w->n : 0;
    *v = b ? 2 * w->n + w->P : w->n;
    *a = b ? w->n : 0;
    *len = b ? w->P : w->n;
}

/* state at t0 + th h: Hermite cubic in the displacements, linear in the velocities */
static void interp(nm_t *w, double th, double *y)
{
    double t2 = th * th, t3 = t2 * th, h = w->h;
    double h00 = 2 * t3 - 3 * t2 + 1, h10 = (t3 - 2 * t2 + th) * h, h01 = 3 * t2 - 2 * t3, h11 = (t3 - t2) * h;
    for (int b = 0, q, v, a, len; b < 2; b++) {
        blk(w, b, &q, &v, &a, &len);
        for (int i = 0; i < len; i++) {
            y[q + i] = h00 * w->y0[q + i] + h10 * w->y0[v + i] + h01 * w->y1[q + i] + h11 * w->y1[v + i];
            y[v + i] = (1 - th) * w->y0[v + i] + th * w->y1[v + i];
        }
    }
}

/* R = force rows of system.c's residual at (t, y) with accelerations A (NULL: none): catenary
 * rows at R + n, pantograph rows at R + 2n + P; hht: the HHT combination (1 + alpha) R - alpha F0
 * with the previous step's forces F0 */
static void residual(nm_t *w, double t, const double *y, const double *A, int hht, double *R, ole_results *r)
{
    int n = w->n, P = w->P;
    const double *a = w->yp;                /* zero unless scaled accelerations are needed */
    if (A && w->sc == 1.0) a = A;
    else if (A) for (int i = 0; i < n + P; i++) w->yp[i] = A[i] / w->sc;
    ole_system_force_rows(w->s, t, y, a, a + n, R + n, R + 2 * n + P);
    if (A && w->sc != 1.0) memset(w->yp, 0, sizeof(double) * (size_t)(n + P));
    r->res_evals++;
    if (hht && w->al != 0.0) {
        for (int i = n; i < 2 * n; i++) R[i] = w->sc * R[i] - w->al * w->F0[i];
        for (int i = 2 * n + P; i < w->N; i++) R[i] = w->sc * R[i] - w->al * w->F0[i];
    }
}

/* K_eff = (1+alpha)(K + gamma/(beta h) C - k of the slack droppers) + M/(beta h^2); (re)factorize */
static int factor(nm_t *w, int first, ole_results *r, char *err, size_t errlen)
{
    const ole_band *b = &w->s->band;
    int64_t n = b->n, r0 = first ? 0 : n;
    for (int d = 0; d < w->nd && !first; d++)           /* the first row a changed dropper touches */
        if (w->sl_u[d] != w->sl_f[d])
            for (int j = 0; j < 2; j++) {
                int dof = j ? w->s->d_m[d] : w->s->d_c[d];
                if (dof >= 0 && dof < r0) r0 = dof;
            }
    for (int64_t d = 0; d < b->wd && r0 < n; d++)
        memcpy(w->Dk + d * n + r0, w->Db + d * n + r0, sizeof(double) * (size_t)(n - r0));
    for (int d = 0; d < w->nd; d++) {
        if (!w->sl_u[d]) continue;
        const int64_t *q = &w->dpos[3 * d];
        double k = w->sc * w->s->d_k[d];
        for (int j = 0; j < 3; j++) if (q[j] >= 0 && q[j] % n >= r0) w->Dk[q[j]] += j < 2 ? -k : k;
    }
    r->jac_evals++;
    r->factorizations++;
    memcpy(w->sl_f, w->sl_u, (size_t)w->nd);
    int64_t bad = ole_band_factor(b, w->Dk, w->L, r0);
    if (!bad) return OLE_OK;
    snprintf(err, errlen, "Newmark: the effective stiffness is not positive definite (unknown %lld)", (long long)bad - 1);
    return OLE_ENUM;
}

static void nm_free(nm_t *w)
{
    double *d[] = { w->ex, w->Db, w->Dk, w->L, w->y0, w->y1, w->A0, w->A1, w->yp, w->R, w->F0, w->B, w->G, w->g0, w->g1,
                    w->yi, w->App, w->D, w->db, w->evt };
    for (size_t i = 0; i < sizeof d / sizeof d[0]; i++) free(d[i]);
    free(w->dpos); free(w->sl_f); free(w->sl_u); free(w->on_u); free(w->evi);
}

static int nm_setup(nm_t *w, const ole_system *s, const ole_run_opts *o, double h, ole_results *r,
                    char *err, size_t errlen)
{
    const ole_model *m = s->m;
    const ole_csc *K = &m->K;
    int n = s->n, P = s->P, np = s->np;
    memset(w, 0, sizeof *w);
    w->s = s; w->n = n; w->P = P; w->np = np; w->N = s->N; w->nd = s->nd;
    w->nr = ole_system_nroots(s); w->nq = np + P;
    w->h = h; w->al = o->hht_alpha; w->sc = 1 + w->al;
    w->be = 0.25 * (1 - w->al) * (1 - w->al); w->ga = 0.5 - w->al;
    w->ca = 1 / (w->be * h * h); w->bh = 1 / (w->be * h); w->ka = 0.5 / w->be - 1;
    size_t N = (size_t)s->N, nr = (size_t)w->nr + 1, nq = (size_t)w->nq;
    w->Db = calloc(ole_band_dsize(&s->band), sizeof(double));
    w->Dk = calloc(ole_band_dsize(&s->band), sizeof(double));
    w->L = calloc(ole_band_lsize(&s->band), sizeof(double));
    w->ex = calloc((size_t)n + 1, sizeof(double));
    w->y0 = calloc(N, sizeof(double)); w->y1 = calloc(N, sizeof(double)); w->yi = calloc(N, sizeof(double));
    w->yp = calloc(N, sizeof(double)); w->R = calloc(N, sizeof(double)); w->F0 = calloc(N, sizeof(double));
    w->A0 = calloc((size_t)(n + P), sizeof(double)); w->A1 = calloc((size_t)(n + P), sizeof(double));
    w->B = calloc((size_t)n * (size_t)(1 + np), sizeof(double));
    w->G = calloc((size_t)(np * np + 1), sizeof(double));
    w->g0 = calloc(nr, sizeof(double)); w->g1 = calloc(nr, sizeof(double)); w->evt = calloc(nr, sizeof(double));
    w->evi = calloc(nr, sizeof(int));
    w->App = calloc((size_t)(P * P + 1), sizeof(double));
    w->D = calloc(nq * nq + 1, sizeof(double)); w->db = calloc(nq + 1, sizeof(double));
    w->dpos = malloc(sizeof(int64_t) * (size_t)(3 * w->nd + 1));
    w->sl_f = calloc((size_t)w->nd + 1, 1); w->sl_u = calloc((size_t)w->nd + 1, 1); w->on_u = calloc((size_t)np + 1, 1);
    if (s->band.w > NM_WMAX) {
        snprintf(err, errlen, "Newmark: the mesh couples unknowns %lld places apart (at most %d)",
                 (long long)s->band.w - 1, NM_WMAX - 1);
        return OLE_EINPUT;
    }
    if (!w->ex || !w->Db || !w->Dk || !w->L || !w->y0 || !w->y1 || !w->yi || !w->yp || !w->R || !w->F0 || !w->A0 || !w->A1 || !w->B ||
        !w->G || !w->g0 || !w->g1 || !w->evt || !w->evi || !w->App || !w->D || !w->db || !w->dpos ||
        !w->sl_f || !w->sl_u || !w->on_u) {
        snprintf(err, errlen, "Newmark: out of memory (%d unknowns)", s->N);
        return OLE_ENUM;
    }
    for (int d = 0; d < w->nd; d++) {
        int64_t c = s->d_c[d], mm = s->d_m[d], bn = s->band.n;
        int64_t *q = &w->dpos[3 * d];
        q[0] = c >= 0 ? c : -1;
        q[1] = mm >= 0 ? mm : -1;
        q[2] = c >= 0 && mm >= 0 ? (c > mm ? c - mm : mm - c) * bn + (c > mm ? c : mm) : -1;
    }
    {   /* K_eff with every dropper taut, by diagonals */
        double *ke = malloc(sizeof(double) * (size_t)(K->nnz ? K->nnz : 1));
        if (!ke) { snprintf(err, errlen, "Newmark: out of memory (%d unknowns)", s->N); return OLE_ENUM; }
        for (int64_t p = 0; p < K->nnz; p++)
            ke[p] = w->sc * (K->val[p] + w->ga * w->bh * m->C.val[p]) + w->ca * m->M.val[p];
        ole_band_gather(&s->band, K, s->band_map, ke, w->Db);
        free(ke);
    }
    /* pantograph chains: mass / (beta h^2) + (1 + alpha)(k + gamma/(beta h) c) */
    double mass[OLE_MAX_PANTO * OLE_MAX_PMASS];
    for (int p = 0; p < np; p++) {
        const ole_panto_def *pd = &m->desc.panto[p];
        for (int i = 0, a = s->zoff[p]; i < pd->n_masses; i++, a++) {
            double kk = w->sc * (pd->k_N_m[i] + w->ga * w->bh * pd->c_Ns_m[i]);
            mass[a] = pd->mass_kg[i];
            w->App[a * P + a] += pd->mass_kg[i] * w->ca + kk;
            if (i + 1 < pd->n_masses) w->App[a * P + a + 1] -= kk;
            if (i + 1 < pd->n_masses) w->App[(a + 1) * P + a] -= kk, w->App[(a + 1) * P + a + 1] += kk;
        }
    }
    /* initial state, consistent accelerations: M a0 = -f(0, y0), m_j zdd_j = -f_j */
    for (int i = 0; i < P; i++) w->y0[2 * n + i] = o->panto_z0_m;
    ole_system_roots(s, 0.0, w->y0, w->g0);
    for (int d = 0; d < w->nd; d++) w->sl_u[d] = !(w->g0[d] > 0);
    residual(w, 0.0, w->y0, NULL, 0, w->F0, r);
    r->factorizations++;
    if (ole_band_factor(&s->band, s->Md, w->L, 0)) {
        snprintf(err, errlen, "Newmark: the mass matrix is not positive definite");
        return OLE_ENUM;
    }
    for (int i = 0; i < n; i++) w->A0[i] = -w->F0[n + i];
    ole_band_solve(&s->band, w->L, w->A0);
    for (int i = 0; i < P; i++) w->A0[n + i] = -w->F0[2 * n + P + i] / mass[i];
    return factor(w, 1, r, err, errlen);
}

/* ---- the two passes over the catenary that make a step (a band width W known at compile
 * time keeps the substitution windows in registers).  Pass 1, rows upwards: the predictor
 * (first pass of a step), the residual R = K q + M p + (1+alpha) ex - alpha F0 with
 * q = (1+alpha)(u + beta_R v), p = A + (1+alpha) alpha_R v (C = beta_R K + alpha_R M), and
 * y = U^-1 (-R), row i as soon as R_i is known.  Pass 2, rows downwards: du = U^-T D^-1 y and the
 * Newmark relations for the corrected row.  Each touches every array once per step. */
typedef struct {
    int64_t n;
    const ole_band *band;
    const double *Kd, *Md, *L, *u0, *v0, *a0, *ex, *F0;
    double *u1, *v1, *a1, *y;
    int predict;
    double h, hh, ca, bh, ka, g0, g1, sc, qa, pa, al;
} nm_pass;


/* q, p of rows [lo, hi) into qb, pb (qb[j] is row lo + j): from the predictor (first pass
 * of a step) or from the current iterate */
static inline __attribute__((always_inline)) void nm_prep(const nm_pass *k, int64_t lo, int64_t hi,
                                                          double *restrict qb, double *restrict pb)
{
    const double *restrict u0 = k->u0, *restrict v0 = k->v0, *restrict a0 = k->a0;
    const double *restrict u1 = k->u1, *restrict v1 = k->v1, *restrict a1 = k->a1;
    double h = k->h, hh = k->hh, ca = k->ca, bh = k->bh, ka = k->ka, g0 = k->g0, g1 = k->g1;
    double sc = k->sc, qa = k->qa, pa = k->pa;
    if (k->predict)
        for (int64_t j = lo; j < hi; j++) {
            double u = u0[j] + h * v0[j] + hh * a0[j];
            double a = ca * (u - u0[j]) - bh * v0[j] - ka * a0[j];
            double v = v0[j] + g0 * a0[j] + g1 * a;
            qb[j - lo] = sc * u + qa * v;
            pb[j - lo] = a + pa * v;
        }
    else
        for (int64_t j = lo; j < hi; j++) {
            qb[j - lo] = sc * u1[j] + qa * v1[j];
            pb[j - lo] = a1[j] + pa * v1[j];
        }
}

#define NM_CHUNK 32   /* rows whose residual is formed (vectorized) before their substitution */
/* the passes for band width w: inlined into one copy per width, so that w is a constant there */
static inline __attribute__((always_inline)) void pass1_body(const nm_pass *k, const int64_t w)
{
    const int64_t n = k->n, o = w - 1;
    const double *restrict Kd = k->Kd, *restrict Md = k->Md;
    const double *restrict ex = k->ex, *F0 = k->F0;
    double *restrict y = k->y, sc = k->sc, al = k->al;
    /* q, p of rows i0 - o .. i1 + o - 1 of the chunk: qb[j] is row i0 - o + j */
    double qb[NM_CHUNK + 2 * NM_WMAX] = { 0 }, pb[NM_CHUNK + 2 * NM_WMAX] = { 0 };
    nm_prep(k, 0, o < n ? o : n, qb + o, pb + o);
    for (int64_t i0 = 0; i0 < n; i0 += NM_CHUNK) {
        int64_t i1 = i0 + NM_CHUNK < n ? i0 + NM_CHUNK : n, cl = i1 - i0;
        if (i0 > 0)                       /* rows i0 - o .. i0 + o - 1 from the last chunk's end */
            for (int64_t j = 0; j < 2 * o; j++) { qb[j] = qb[NM_CHUNK + j]; pb[j] = pb[NM_CHUNK + j]; }
        int64_t pl = i0 + o, ph = i1 + o < n ? i1 + o : n;
        if (pl < ph) nm_prep(k, pl, ph, qb + 2 * o, pb + 2 * o);
        for (int64_t j = (ph > pl ? ph : pl) - i0 + o; j < cl + 2 * o; j++) qb[j] = pb[j] = 0.0;
        const double *restrict qc = qb + o, *restrict pc = pb + o;   /* qc[i - i0]: row i */
        int64_t i = i0;
        for (; i + 4 <= i1; i += 4) {     /* four rows at a time, summed in registers */
            int64_t j = i - i0;
            ole_v4 acc = OLE_LD(Kd + i) * OLE_LD(qc + j) + OLE_LD(Md + i) * OLE_LD(pc + j) + sc * OLE_LD(ex + i);
            for (int64_t d = 1; d < w; d++)
                acc += OLE_LD(Kd + d * n + i) * OLE_LD(qc + j - d) + OLE_LD(Kd + d * n + i + d) * OLE_LD(qc + j + d) +
                       OLE_LD(Md + d * n + i) * OLE_LD(pc + j - d) + OLE_LD(Md + d * n + i + d) * OLE_LD(pc + j + d);
            OLE_ST(y + i, -acc);
        }
        for (; i < i1; i++) {
            int64_t j = i - i0;
            double a = Kd[i] * qc[j] + Md[i] * pc[j] + sc * ex[i];
            for (int64_t d = 1; d < w; d++)
                a += Kd[d * n + i] * qc[j - d] + Kd[d * n + i + d] * qc[j + d] +
                     Md[d * n + i] * pc[j - d] + Md[d * n + i + d] * pc[j + d];
            y[i] = -a;
        }
        if (F0) for (i = i0; i < i1; i++) y[i] += al * F0[i];
        ole_band_forward_rows(k->band, k->L, y, i0, i1);
    }
}

/* the Newmark relations for rows [lo, hi) given du (dub[j] is row lo + j); returns a sum that is
 * NaN if any new value is not finite */
static inline __attribute__((always_inline)) double nm_correct(const nm_pass *k, int64_t lo, int64_t hi,
                                                               const double *restrict dub)
{
    const double *restrict u0 = k->u0, *restrict v0 = k->v0, *restrict a0 = k->a0;
    double *restrict u1 = k->u1, *restrict v1 = k->v1, *restrict a1 = k->a1;
    double h = k->h, hh = k->hh, ca = k->ca, bh = k->bh, ka = k->ka, g0 = k->g0, g1 = k->g1;
    ole_v4 c4 = { 0, 0, 0, 0 };
    int64_t i = lo;
    for (; i + 4 <= hi; i += 4) {
        ole_v4 U0 = OLE_LD(u0 + i), V0 = OLE_LD(v0 + i), A0 = OLE_LD(a0 + i);
        ole_v4 u = (k->predict ? U0 + h * V0 + hh * A0 : OLE_LD(u1 + i)) + OLE_LD(dub + i - lo);
        ole_v4 a = ca * (u - U0) - bh * V0 - ka * A0;
        ole_v4 v = V0 + g0 * A0 + g1 * a;
        OLE_ST(u1 + i, u); OLE_ST(a1 + i, a); OLE_ST(v1 + i, v);
        c4 += (u - u) + (v - v);
    }
    double chk = (c4[0] + c4[1]) + (c4[2] + c4[3]);
    for (; i < hi; i++) {
        double u = (k->predict ? u0[i] + h * v0[i] + hh * a0[i] : u1[i]) + dub[i - lo];
        double a = ca * (u - u0[i]) - bh * v0[i] - ka * a0[i];
        double v = v0[i] + g0 * a0[i] + g1 * a;
        u1[i] = u; a1[i] = a; v1[i] = v;
        chk += (u - u) + (v - v);
    }
    return chk;
}

#define NM_PASSES(W)                                                                           \
OLE_SIMD static void pass1_##W(const nm_pass *k) { pass1_body(k, W); }
NM_PASSES(2)
NM_PASSES(3)
NM_PASSES(4)
NM_PASSES(5)
NM_PASSES(6)
NM_PASSES(7)
NM_PASSES(8)

typedef void (*nm_pass1_fn)(const nm_pass *);
static const nm_pass1_fn nm_p1[9] = { NULL, NULL, pass1_2, pass1_3, pass1_4, pass1_5, pass1_6, pass1_7, pass1_8 };

static void nm_pass_init(const nm_t *w, nm_pass *k, int predict, const double *F0)
{
    const ole_system *s = w->s;
    int64_t n = w->n;
    *k = (nm_pass){ .n = n, .band = &s->band, .Kd = s->Kd, .Md = s->Md, .L = w->L, .u0 = w->y0, .v0 = w->y0 + n, .a0 = w->A0,
                    .ex = w->ex, .F0 = F0, .u1 = w->y1, .v1 = w->y1 + n, .a1 = w->A1,
                    .y = w->B, .predict = predict,
                    .h = w->h, .hh = 0.5 * w->h * w->h, .ca = w->ca, .bh = w->bh, .ka = w->ka,
                    .g0 = w->h * (1 - w->ga), .g1 = w->h * w->ga, .sc = w->sc,
                    .qa = w->sc * s->ray_b, .pa = w->sc * s->ray_a, .al = w->al };
}

static void pass1(const nm_t *w, const nm_pass *k)
{
    int64_t bw = w->s->band.w;
    if (bw <= 8 && nm_p1[bw]) nm_p1[bw](k); else pass1_body(k, bw);
}

/* pass 2, chunks downwards: du = U^-T D^-1 y in place (y is not needed after it), then the
 * Newmark relations of the chunk; the result is NaN if any new value is not finite */
OLE_SIMD static double pass2(const nm_pass *k)
{
    double chk = 0;
    for (int64_t i1 = k->n; i1 > 0; i1 -= NM_CHUNK) {
        int64_t i0 = i1 > NM_CHUNK ? i1 - NM_CHUNK : 0;
        ole_band_backward_rows(k->band, k->L, k->y, i0, i1);
        chk += nm_correct(k, i0, i1, k->y + i0);
    }
    return chk;
}

/* the predictor of catenary DOF i alone (the forces of droppers and contacts need it first) */
static void predict_dof(nm_t *w, int i)
{
    if (i < 0) return;
    int n = w->n;
    w->y1[i] = w->y0[i] + w->h * w->y0[n + i] + 0.5 * w->h * w->h * w->A0[i];
}

/* the pantograph masses: predictor (du NULL) or correction by dz */
static void panto_update(nm_t *w, const double *dz)
{
    int n = w->n, P = w->P;
    double h = w->h, g0 = h * (1 - w->ga), g1 = h * w->ga;
    for (int j = 0; j < P; j++) {
        int q = 2 * n + j, v = 2 * n + P + j, a = n + j;
        if (dz) w->y1[q] += dz[j];
        else w->y1[q] = w->y0[q] + h * w->y0[v] + 0.5 * h * h * w->A0[a];
        double acc = w->ca * (w->y1[q] - w->y0[q]) - w->bh * w->y0[v] - w->ka * w->A0[a];
        w->A1[a] = acc;
        w->y1[v] = w->y0[v] + g0 * w->A0[a] + g1 * acc;
    }
}

/* one step t0 -> t1: constant-acceleration predictor, then solve / check / switch of the
 * contact and dropper states until they agree with the solution (within a state set the
 * system is linear, so one Newton solve is exact).  The solve: K_eff du + sum_p N_p^T l_p = -R_u,
 * l_p = c_p (N_p du - dz_head,p), App dz - sum_p e_head,p l_p = -R_z, c_p = (1+alpha) kc if in
 * contact.  With K_eff = U D U^T, y = U^-1 (-R_u) and Z_p = U^-1 N_p^T (a forward substitution
 * that starts at the contact element and ends where it underflows), G = Z^T D^-1 Z is the
 * wire's flexibility between the contacts and N_p K_eff^-1 (-R_u) = Z_p^T D^-1 y, so the dense
 * (np + P) system l_p / c_p + (G l)_p + dz_head,p = Z_p^T D^-1 y gives l, and
 * du = U^-T D^-1 (y - Z l). */
static int step(nm_t *w, double t1, ole_results *r, char *err, size_t errlen)
{
    const ole_system *s = w->s;
    int n = w->n, P = w->P, np = w->np, nq = w->nq, xdirty = 1;
    double zdd[OLE_MAX_PANTO * OLE_MAX_PMASS];
    nm_pass k;
    panto_update(w, NULL);
    for (int d = 0; d < w->nd; d++) { predict_dof(w, s->d_c[d]); predict_dof(w, s->d_m[d]); }
    for (int p = 0; p < np; p++) {
        ole_system_contact(s, p, t1, w->y1, &w->ct[p]);
        for (int j = 0; j < 4; j++) predict_dof(w, w->ct[p].dof[j]);
    }
    for (int it = 0;; it++) {
        ole_system_roots(s, t1, w->y1, w->g1);
        int same = it > 0;
        for (int d = 0; d < w->nd; d++) {
            unsigned char sl = !(w->g1[d] > 0);
            same &= sl == w->sl_u[d];
            w->sl_u[d] = sl;
        }
        for (int p = 0; p < np; p++) {
            unsigned char on = !s->moving_force && w->g1[w->nd + p] > 0;
            same &= on == w->on_u[p];
            w->on_u[p] = on;
        }
        if (same) return OLE_OK;
        if (it == NM_MAXIT) return OLE_OK;   /* cycling (not met in the tests): keep the last pass */
        if (memcmp(w->sl_u, w->sl_f, (size_t)w->nd)) {
            int rc = factor(w, 0, r, err, errlen);
            if (rc) return rc;
            xdirty = 1;
        }
        /* forces of droppers and contacts, pantograph rows (HHT-combined as the catenary's) */
        for (int i = 0; i < P; i++) zdd[i] = w->A1[n + i] / w->sc;
        ole_system_sparse_forces(s, t1, w->y1, zdd, w->ex, w->R + 2 * n + P);
        r->res_evals++;
        for (int i = 2 * n + P; i < w->N && w->al != 0.0; i++) w->R[i] = w->sc * w->R[i] - w->al * w->F0[i];
        nm_pass_init(w, &k, it == 0, w->al != 0.0 ? w->F0 + n : NULL);
        pass1(w, &k);
        for (int d = 0; d < w->nd; d++) {                 /* ex back to zero */
            if (s->d_c[d] >= 0) w->ex[s->d_c[d]] = 0;
            if (s->d_m[d] >= 0) w->ex[s->d_m[d]] = 0;
        }
        for (int p = 0; p < np; p++)
            for (int j = 0; j < 4; j++) if (w->ct[p].dof[j] >= 0) w->ex[w->ct[p].dof[j]] = 0;
        double *y = w->B;
        for (int p = 0; p < np && xdirty; p++) {          /* Z_p = U^-1 N_p^T */
            double *x = w->B + (size_t)(1 + p) * n;
            int64_t lo = n, hi = -1;
            for (int64_t i = w->zr[2 * p]; i < w->zr[2 * p + 1]; i++) x[i] = 0.0;
            for (int j = 0; j < 4; j++) {
                int dof = w->ct[p].dof[j];
                if (dof < 0) continue;
                x[dof] = w->ct[p].N[j];
                if (dof < lo) lo = dof;
                if (dof > hi) hi = dof;
            }
            w->zr[2 * p] = lo;
            w->zr[2 * p + 1] = hi < 0 ? lo : ole_band_forward(&s->band, w->L, x, lo, hi);
        }
        for (int p = 0; p < np && xdirty; p++)            /* G = Z^T D^-1 Z */
            for (int q = 0; q < np; q++) {
                int64_t lo = w->zr[2 * p] > w->zr[2 * q] ? w->zr[2 * p] : w->zr[2 * q];
                int64_t hi = w->zr[2 * p + 1] < w->zr[2 * q + 1] ? w->zr[2 * p + 1] : w->zr[2 * q + 1];
                w->G[p * np + q] = ole_band_dot_dinv(&s->band, w->L, w->B + (size_t)(1 + p) * n, w->B + (size_t)(1 + q) * n, lo, hi);
            }
        xdirty = 0;
        /* unknowns: contact force increments lambda (np), pantograph displacement increments (P) */
        memset(w->D, 0, sizeof(double) * (size_t)(nq * nq));
        for (int p = 0; p < np; p++) {
            double *row = w->D + (size_t)p * nq;
            w->db[p] = 0;
            if (!w->on_u[p]) { row[p] = 1; continue; }
            for (int q = 0; q < np; q++) row[q] = w->G[p * np + q];
            row[p] += 1 / (w->sc * s->m->desc.panto[p].contact_stiffness_N_m);
            row[np + s->zoff[p]] = 1;
            w->db[p] = ole_band_dot_dinv(&s->band, w->L, w->B + (size_t)(1 + p) * n, y, w->zr[2 * p], w->zr[2 * p + 1]);
        }
        for (int i = 0; i < P; i++) {
            memcpy(w->D + (size_t)(np + i) * nq + np, w->App + (size_t)i * P, sizeof(double) * (size_t)P);
            w->db[np + i] = -w->R[2 * n + P + i];
        }
        for (int p = 0; p < np; p++) w->D[(size_t)(np + s->zoff[p]) * nq + p] = -1;
        if (dense_solve(nq, w->D, w->db)) {
            snprintf(err, errlen, "Newmark: singular pantograph-contact system at t = %.6f s", t1);
            return OLE_ENUM;
        }
        for (int p = 0; p < np; p++) {
            const double *x = w->B + (size_t)(1 + p) * n;
            for (int64_t i = w->zr[2 * p]; i < w->zr[2 * p + 1]; i++) y[i] -= w->db[p] * x[i];
        }
        w->nonfinite = pass2(&k);
        panto_update(w, w->db + np);
    }
}

static int check_finite(const nm_t *w, double t, char *err, size_t errlen)
{
    double z = w->nonfinite;                 /* the catenary: from the last pass */
    for (int i = 2 * w->n; i < w->N; i++) z += 0.0 * w->y1[i];
    if (z == 0.0) return OLE_OK;
    const ole_system *s = w->s;
    for (int i = 0; i < w->N; i++) {
        if (isfinite(w->y1[i])) continue;
        int n = w->n, P = w->P, j = i - 2 * n, p = 0;
        char q[96];
        if (i < 2 * n) {
            snprintf(q, sizeof q, "catenary %s (unknown %d)", i < n ? "displacement" : "velocity", i % n);
        } else {
            while (p + 1 < s->np && s->zoff[p + 1] <= j % P) p++;
            snprintf(q, sizeof q, "%s of pantograph %d mass %d", j < P ? "displacement" : "velocity", p,
                     j % P - s->zoff[p]);
        }
        snprintf(err, errlen, "Newmark: non-finite %s at t = %.6f s, pantograph %d at x = %.2f m",
                 q, t, p, s->x0_m[p] + s->v_m_s * t);
        return OLE_ENUM;
    }
    return OLE_OK;
}

/* sign changes of the event functions within the step, logged in time order */
static void events(nm_t *w, double t0, ole_results *r)
{
    int ne = 0;
    for (int i = 0; i < w->nr; i++) {
        if ((w->g0[i] > 0) == (w->g1[i] > 0)) continue;
        double th = w->g0[i] / (w->g0[i] - w->g1[i]);
        int k = ne++;
        for (; k > 0 && w->evt[k - 1] > th; k--) { w->evt[k] = w->evt[k - 1]; w->evi[k] = w->evi[k - 1]; }
        w->evt[k] = th;
        w->evi[k] = i;
    }
    for (int e = 0; e < ne; e++) {
        interp(w, w->evt[e], w->yi);
        ole_record_root(w->s, r, t0 + w->evt[e] * w->h, w->yi, w->evi[e], w->g1[w->evi[e]] > 0 ? 1 : -1);
    }
}

int ole_integrate_newmark(const ole_system *s, const ole_run_opts *o, ole_results *r, char *err, size_t errlen)
{
    double h = o->newmark_dt_s > 0 ? o->newmark_dt_s : NM_DEFAULT_DT_S, t_end = r->simulated_s;
    if (!(o->hht_alpha >= -1.0 / 3.0 - 1e-12 && o->hht_alpha <= 0.0) || !isfinite(h)) {
        snprintf(err, errlen, isfinite(h) ? "Newmark: HHT alpha must lie in [-1/3, 0] (got %g)"
                                          : "Newmark: the step must be finite (got %g s)", isfinite(h) ? o->hht_alpha : h);
        return OLE_EINPUT;
    }
    nm_t w;
    int rc = nm_setup(&w, s, o, h, r, err, errlen);
    if (!rc) rc = ole_record_sample(s, r, 0, 0.0, w.y0, err, errlen);
    for (long st = 0, k = 1; !rc && (size_t)k < r->n_samples; st++) {
        double t0 = (double)st * h, t1 = (double)(st + 1) * h;
        if ((rc = step(&w, t1, r, err, errlen)) || (rc = check_finite(&w, t1, err, errlen))) {
            size_t len = strlen(err);   /* a solver failure: say when and where */
            if (rc == OLE_ENUM && !strstr(err, "t = ") && len < errlen)
                snprintf(err + len, errlen - len, " (at t = %.6f s, pantograph 0 at x = %.2f m)", t1,
                         s->x0_m[0] + s->v_m_s * t1);
            break;
        }
        r->steps++;
        events(&w, t0, r);
        if (w.al != 0.0) residual(&w, t1, w.y1, NULL, 0, w.F0, r);
        for (; (size_t)k < r->n_samples && !rc; k++) {
            double tk = (size_t)k + 1 == r->n_samples ? t_end : (double)k / r->sample_hz, th = (tk - t0) / h;
            if (th > 1 + 1e-9) break;
            if (th < 1 - 1e-9) interp(&w, th, w.yi);
            rc = ole_record_sample(s, r, (size_t)k, tk, th < 1 - 1e-9 ? w.yi : w.y1, err, errlen);
            if (o->progress) o->progress((double)k / (double)(r->n_samples - 1), o->progress_ctx);
        }
        if (o->newmark_step_fn) o->newmark_step_fn(t1, w.y1, o->newmark_step_ctx);
        double *t;
        t = w.y0; w.y0 = w.y1; w.y1 = t;
        t = w.A0; w.A0 = w.A1; w.A1 = t;
        t = w.g0; w.g0 = w.g1; w.g1 = t;
    }
    nm_free(&w);
    return rc;
}
