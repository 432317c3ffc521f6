/* integrate_newmark.c: fixed-step implicit Newmark (Newmark 1959, average acceleration
 * beta = 1/4, gamma = 1/2) or HHT-alpha (Hilber, Hughes & Taylor 1977: alpha in [-1/3, 0],
 * beta = (1 - alpha)^2 / 4, gamma = 1/2 - alpha) for one or several catenaries (a model, or a
 * route's active tension sections: newmark.h) coupled through the same pantographs.  K_eff of
 * each catenary is symmetric positive definite: its band factor U D U^T (band.c, DOFs numbered
 * along the line) is computed when it joins and again, from the first row that changed, when its
 * slack-dropper set changes; the pantographs and penalty contacts (one per pantograph and wire)
 * are condensed exactly (Schur complement) each step, from the forward substitutions of the
 * contact loads alone. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "base/simd.h"
#include "numeric/band.h"
#include "system/record.h"
#include "integrate/integrate.h"
#include "integrate/newmark.h"

/* Default step 1 ms: output is at 1 kHz, a 0.5 m element is crossed at 83 m/s
 * (300 km/h) in 6 ms, and the 20 Hz band of the statistics has > 50 steps per period
 * (average-acceleration period error (w h)^2 / 12 < 0.14 % there). */
#define NM_DEFAULT_DT_S 1e-3
#define NM_MAXIT 8            /* active-set passes per step */
#define NM_WMAX 64            /* band widths beyond this are refused (mesh.c numbering gives <= 8) */

/* one catenary: its state in the system's full layout y = [u, v, z, zd] (the pantograph part
 * a copy of the run's, kept equal by panto_update), its effective stiffness and factor */
typedef struct {
    const ole_system *s;
    void *owner;
    int n, N, nd, nr;
    int nct, off;                           /* its contacts (one per pantograph and contact wire); the first's
                                             * unknown in the condensed system */
    int64_t *dpos;                          /* per dropper: (c,c) (m,m) (c,m) in Dk, -1 none */
    double *Db, *Dk, *L;                    /* K_eff of all droppers taut / of the slack set, by
                                             * diagonals; its band factor U D U^T */
    int64_t zr[2 * OLE_MAX_CT];             /* Z_k = U^-1 N_k^T is nonzero on [zr[2k], zr[2k+1]) */
    unsigned char *sl_f, *sl_u, on_u[OLE_MAX_CT];     /* slack droppers factorized / in use; contacts in use */
    double *y0, *y1, *A0, *A1, *F0, *B, *g0, *g1, *yi, *ex, *az;   /* az: n zeros */
    double G[OLE_MAX_CT * OLE_MAX_CT];
    ole_contact ct[OLE_MAX_CT];
    int xdirty;
    double nonfinite;                       /* NaN if the last pass met a non-finite value */
} nm_cat;

#define NM_MAXCAT 8
struct ole_nm {
    int P, np, nq, ncat, started;
    int nct;                                /* contacts of every catenary: the condensed system's first unknowns */
    double h, al, sc, be, ga, ca, bh, ka;   /* sc = 1 + alpha, ca = 1/(beta h^2), bh = 1/(beta h), ka = 1/(2 beta) - 1 */
    const ole_system *s0;                   /* the pantographs' data (any catenary's system) */
    double z0[2 * OLE_MAX_PANTO * OLE_MAX_PMASS], z1[2 * OLE_MAX_PANTO * OLE_MAX_PMASS];   /* z, zd */
    double za0[OLE_MAX_PANTO * OLE_MAX_PMASS], za1[OLE_MAX_PANTO * OLE_MAX_PMASS];         /* zdd */
    double zF0[OLE_MAX_PANTO * OLE_MAX_PMASS], Rz[OLE_MAX_PANTO * OLE_MAX_PMASS];
    double mass[OLE_MAX_PANTO * OLE_MAX_PMASS];
    double App[OLE_MAX_PANTO * OLE_MAX_PMASS * OLE_MAX_PANTO * OLE_MAX_PMASS];
    double *D, *db;                         /* the condensed system: contacts of every catenary, then pantograph masses */
    nm_cat *cat[NM_MAXCAT];
    long res_evals, jac_evals, factorizations;
    const ole_nm_heads *heads;              /* heads moved from outside (newmark_heads.c), NULL: none */
};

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

/* blocks of a catenary's y: b = 0 catenary, 1 pantographs: displacement / velocity offsets in y, offset in A, length */
static void blk(const nm_cat *c, int P, int b, int *q, int *v, int *a, int *len)
{
    *q = b ? 2 * c->n : 0;
    *v = b ? 2 * c->n + P : c->n;
    *a = b ? c->n : 0;
    *len = b ? P : c->n;
}

/* state of catenary c at t0 + th h: Hermite cubic in the displacements, linear in the velocities */
static void interp(const ole_nm *w, const nm_cat *c, double th, double *y)
{
    double t2 = th * th, t3 = t2 * th, h = w->h;
    double h00 = 2 * t3 - 3 * t2 + 1, h10 = (t3 - 2 * t2 + th) * h, h01 = 3 * t2 - 2 * t3, h11 = (t3 - t2) * h;
    for (int b = 0, q, v, a, len; b < 2; b++) {
        blk(c, w->P, b, &q, &v, &a, &len);
        for (int i = 0; i < len; i++) {
            y[q + i] = h00 * c->y0[q + i] + h10 * c->y0[v + i] + h01 * c->y1[q + i] + h11 * c->y1[v + i];
            y[v + i] = (1 - th) * c->y0[v + i] + th * c->y1[v + i];
        }
    }
}

/* force rows at zero accelerations of the state y1 (t = 0: y0) of every catenary into its F0 (rows n..2n)
 * and of the pantographs (with the sum of the contact forces over the wires) into zF0 */
static void forces0(ole_nm *w, double t, int initial)
{
    double fc[OLE_MAX_PANTO] = { 0 }, zero[OLE_MAX_PANTO * OLE_MAX_PMASS] = { 0 };
    const double *y = NULL;
    const ole_system *sy = w->s0;
    for (int k = 0; k < w->ncat; k++) {
        nm_cat *c = w->cat[k];
        double f[OLE_MAX_PANTO];
        const double *yc = initial ? c->y0 : c->y1;
        ole_system_catenary_rows(c->s, t, yc, c->az, c->F0 + c->n, f);
        for (int p = 0; p < w->np; p++) fc[p] += f[p];
        y = yc;
        sy = c->s;
        w->res_evals++;
    }
    if (y) ole_system_panto_rows(sy, t, fc, y, zero, w->zF0);
    else memset(w->zF0, 0, sizeof w->zF0);
}

/* K_eff = (1+alpha)(K + gamma/(beta h) C - k of the slack droppers) + M/(beta h^2); (re)factorize */
static int factor(ole_nm *w, nm_cat *c, int first, char *err, size_t errlen)
{
    const ole_band *b = &c->s->band;
    int64_t n = b->n, r0 = first ? 0 : n, r1 = first ? n - 1 : -1;
    for (int d = 0; d < c->nd && !first; d++)           /* the rows a changed dropper touches */
        if (c->sl_u[d] != c->sl_f[d])
            for (int j = 0; j < 2; j++) {
                int dof = j ? c->s->d_m[d] : c->s->d_c[d];
                if (dof >= 0 && dof < r0) r0 = dof;
                if (dof > r1) r1 = dof;
            }
    for (int64_t d = 0; d < b->wd && r0 <= r1; d++)     /* the other rows of Dk are as they were */
        memcpy(c->Dk + d * n + r0, c->Db + d * n + r0, sizeof(double) * (size_t)(r1 + 1 - r0));
    for (int d = 0; d < c->nd; d++) {
        if (!c->sl_u[d]) continue;
        const int64_t *q = &c->dpos[3 * d];
        double k = w->sc * c->s->d_k[d];
        for (int j = 0; j < 3; j++) if (q[j] >= 0 && q[j] % n >= r0 && q[j] % n <= r1) c->Dk[q[j]] += j < 2 ? -k : k;
    }
    w->jac_evals++;
    w->factorizations++;
    memcpy(c->sl_f, c->sl_u, (size_t)c->nd);
    int64_t bad = ole_band_refactor(b, c->Dk, c->L, r0, r1);   /* rows past r1: as far as the change reaches */
    if (!bad) return OLE_OK;
    snprintf(err, errlen, "Newmark: the effective stiffness is not positive definite (unknown %lld)", (long long)bad - 1);
    return OLE_ENUM;
}

static void cat_free(nm_cat *c)
{
    if (!c) return;
    double *d[] = { c->az, c->ex, c->Db, c->Dk, c->L, c->y0, c->y1, c->A0, c->A1, c->F0, c->B, c->g0, c->g1, c->yi };
    for (size_t i = 0; i < sizeof d / sizeof d[0]; i++) free(d[i]);
    free(c->dpos); free(c->sl_f); free(c->sl_u);
    free(c);
}

void ole_nm_free(ole_nm *w)
{
    if (!w) return;
    for (int k = 0; k < w->ncat; k++) cat_free(w->cat[k]);
    free(w->D); free(w->db);
    free(w);
}

static int oom(char *err, size_t errlen, int n)
{
    snprintf(err, errlen, "Newmark: out of memory (%d unknowns)", n);
    return OLE_ENUM;
}

/* the condensed system's storage for nct contacts */
static int size_dense(ole_nm *w, int nct)
{
    size_t nq = (size_t)(nct + w->P);
    free(w->D); free(w->db);
    w->D = calloc(nq * nq + 1, sizeof(double));
    w->db = calloc(nq + 1, sizeof(double));
    return w->D && w->db ? 0 : -1;
}

int ole_nm_create(ole_nm **out, const ole_system *s, const ole_run_opts *o, char *err, size_t errlen)
{
    double h = o->newmark_dt_s > 0 ? o->newmark_dt_s : NM_DEFAULT_DT_S;
    *out = NULL;
    if (!(o->hht_alpha >= -1.0 / 3.0 - 1e-12 && o->hht_alpha <= 0.0) || !isfinite(h)) {
        snprintf(err, errlen, isfinite(h) ? "Newmark: HHT alpha must lie in [-1/3, 0] (got %g)"
                                          : "Newmark: the step must be finite (got %g s)", isfinite(h) ? o->hht_alpha : h);
        return OLE_EINPUT;
    }
    ole_nm *w = calloc(1, sizeof *w);
    if (!w) return oom(err, errlen, s->N);
    w->s0 = s; w->P = s->P; w->np = s->np;
    w->h = h; w->al = o->hht_alpha; w->sc = 1 + w->al;
    w->be = 0.25 * (1 - w->al) * (1 - w->al); w->ga = 0.5 - w->al;
    w->ca = 1 / (w->be * h * h); w->bh = 1 / (w->be * h); w->ka = 0.5 / w->be - 1;
    int P = w->P;
    /* pantograph chains: mass / (beta h^2) + (1 + alpha)(k + gamma/(beta h) c) */
    for (int p = 0; p < w->np; p++) {
        const ole_panto_def *pd = &s->m->desc.panto[p];
        for (int i = 0, a = s->zoff[p]; i < pd->n_masses; i++, a++) {
            double kk = w->sc * (pd->k_N_m[i] + w->ga * w->bh * pd->c_Ns_m[i]);
            w->mass[a] = pd->mass_kg[i];
            w->App[a * P + a] += pd->mass_kg[i] * w->ca + kk;
            if (i + 1 < pd->n_masses) w->App[a * P + a + 1] -= kk;
            if (i + 1 < pd->n_masses) w->App[(a + 1) * P + a] -= kk, w->App[(a + 1) * P + a + 1] += kk;
        }
    }
    for (int i = 0; i < P; i++) w->z0[i] = w->z1[i] = o->panto_z0_m;
    if (size_dense(w, s->nct)) { ole_nm_free(w); return oom(err, errlen, s->N); }
    *out = w;
    return OLE_OK;
}

void ole_nm_set_heads(ole_nm *w, const ole_nm_heads *h) { w->heads = h; }
double ole_nm_step_s(const ole_nm *w) { return w->h; }
int ole_nm_count(const ole_nm *w) { return w->ncat; }
void *ole_nm_owner(const ole_nm *w, int k) { return w->cat[k]->owner; }
void ole_nm_counters(const ole_nm *w, long *res, long *jac, long *fact)
{
    *res = w->res_evals; *jac = w->jac_evals; *fact = w->factorizations;
}

/* the pantograph part of every catenary's y (both ends of the step) from the run's */
static void mirror(ole_nm *w, nm_cat *only)
{
    for (int k = 0; k < w->ncat; k++) {
        nm_cat *c = only ? only : w->cat[k];
        memcpy(c->y0 + 2 * c->n, w->z0, sizeof(double) * (size_t)(2 * w->P));
        memcpy(c->y1 + 2 * c->n, w->z1, sizeof(double) * (size_t)(2 * w->P));
        memcpy(c->A0 + c->n, w->za0, sizeof(double) * (size_t)w->P);
        memcpy(c->A1 + c->n, w->za1, sizeof(double) * (size_t)w->P);
        if (only) return;
    }
}

int ole_nm_add(ole_nm *w, const ole_system *s, void *owner, char *err, size_t errlen)
{
    const ole_model *m = s->m;
    const ole_csc *K = &m->K;
    int n = s->n, P = s->P;
    if (w->ncat == NM_MAXCAT) {
        snprintf(err, errlen, "Newmark: more than %d catenaries at once", NM_MAXCAT);
        return OLE_EINPUT;
    }
    if (s->band.w > NM_WMAX) {
        snprintf(err, errlen, "Newmark: the mesh couples unknowns %lld places apart (at most %d)",
                 (long long)s->band.w - 1, NM_WMAX - 1);
        return OLE_EINPUT;
    }
    nm_cat *c = calloc(1, sizeof *c);
    if (!c) return oom(err, errlen, s->N);
    c->s = s; c->owner = owner; c->n = n; c->N = s->N; c->nd = s->nd; c->nr = ole_system_nroots(s);
    c->nct = s->nct;
    if (c->nct > OLE_MAX_CT) { free(c); snprintf(err, errlen, "Newmark: %d contacts, at most %d", s->nct, OLE_MAX_CT); return OLE_EINPUT; }
    size_t N = (size_t)s->N, nr = (size_t)c->nr + 1;
    c->Db = calloc(ole_band_dsize(&s->band), sizeof(double));
    c->Dk = calloc(ole_band_dsize(&s->band), sizeof(double));
    c->L = calloc(ole_band_lsize(&s->band), sizeof(double));
    c->ex = calloc((size_t)n + 1, sizeof(double));
    c->az = calloc((size_t)n + 1, sizeof(double));
    c->y0 = calloc(N, sizeof(double)); c->y1 = calloc(N, sizeof(double)); c->yi = calloc(N, sizeof(double));
    c->F0 = calloc(N, sizeof(double));
    c->A0 = calloc((size_t)(n + P), sizeof(double)); c->A1 = calloc((size_t)(n + P), sizeof(double));
    c->B = calloc((size_t)n * (size_t)(1 + c->nct), sizeof(double));
    c->g0 = calloc(nr, sizeof(double)); c->g1 = calloc(nr, sizeof(double));
    c->dpos = malloc(sizeof(int64_t) * (size_t)(3 * c->nd + 1));
    c->sl_f = calloc((size_t)c->nd + 1, 1); c->sl_u = calloc((size_t)c->nd + 1, 1);
    double *ke = malloc(sizeof(double) * (size_t)(K->nnz ? K->nnz : 1));
    if (!c->az || !c->ex || !c->Db || !c->Dk || !c->L || !c->y0 || !c->y1 || !c->yi || !c->F0 || !c->A0 || !c->A1 || !c->B ||
        !c->g0 || !c->g1 || !c->dpos || !c->sl_f || !c->sl_u || !ke || size_dense(w, w->nct + c->nct)) {
        free(ke); cat_free(c);
        return oom(err, errlen, s->N);
    }
    for (int d = 0; d < c->nd; d++) {
        int64_t cc = s->d_c[d], mm = s->d_m[d], bn = s->band.n;
        int64_t *q = &c->dpos[3 * d];
        q[0] = cc >= 0 ? cc : -1;
        q[1] = mm >= 0 ? mm : -1;
        q[2] = cc >= 0 && mm >= 0 ? (cc > mm ? cc - mm : mm - cc) * bn + (cc > mm ? cc : mm) : -1;
    }
    /* K_eff with every dropper taut, by diagonals */
    for (int64_t p = 0; p < K->nnz; p++)
        ke[p] = w->sc * (K->val[p] + w->ga * w->bh * m->C.val[p]) + w->ca * m->M.val[p];
    ole_band_gather(&s->band, K, s->band_map, ke, c->Db);
    free(ke);
    if (!w->ncat) w->s0 = s;    /* the pantographs' data: the first catenary's system (all have the same) */
    c->off = w->nct;
    w->nct += c->nct;
    w->cat[w->ncat++] = c;
    mirror(w, c);
    /* its state: static (zero) catenary, the pantographs' as they are; the droppers' slack set from it */
    ole_system_roots(s, 0.0, c->y0, c->g0);
    for (int d = 0; d < c->nd; d++) c->sl_u[d] = !(c->g0[d] > 0);
    int rc = OLE_OK;
    if (w->started) {   /* joins during the run: at rest and untouched (its forces are zero), accelerations zero */
        double fc[OLE_MAX_PANTO];
        ole_system_catenary_rows(s, 0.0, c->y0, c->az, c->F0 + n, fc);
        w->res_evals++;
        rc = factor(w, c, 1, err, errlen);
    }
    if (rc) ole_nm_remove(w, w->ncat - 1);
    return rc;
}

int ole_nm_start(ole_nm *w, char *err, size_t errlen)
{
    int P = w->P;
    forces0(w, 0.0, 1);
    for (int k = 0; k < w->ncat; k++) {
        nm_cat *c = w->cat[k];
        const ole_system *s = c->s;
        w->factorizations++;
        if (ole_band_factor(&s->band, s->Md, c->L, 0)) {
            snprintf(err, errlen, "Newmark: the mass matrix is not positive definite");
            return OLE_ENUM;
        }
        for (int i = 0; i < c->n; i++) c->A0[i] = -c->F0[c->n + i];
        ole_band_solve(&s->band, c->L, c->A0);
    }
    for (int i = 0; i < P; i++) w->za0[i] = -w->zF0[i] / w->mass[i];
    mirror(w, NULL);
    for (int k = 0; k < w->ncat; k++) {
        int rc = factor(w, w->cat[k], 1, err, errlen);
        if (rc) return rc;
    }
    w->started = 1;
    return OLE_OK;
}

void ole_nm_remove(ole_nm *w, int k)
{
    w->nct -= w->cat[k]->nct;
    cat_free(w->cat[k]);
    for (int j = k + 1; j < w->ncat; j++) w->cat[j - 1] = w->cat[j];
    w->ncat--;
    for (int j = 0, off = 0; j < w->ncat; j++) { w->cat[j]->off = off; off += w->cat[j]->nct; }
    if (w->ncat) w->s0 = w->cat[0]->s;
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

static void nm_pass_init(const ole_nm *w, const nm_cat *c, nm_pass *k, int predict, const double *F0)
{
    const ole_system *s = c->s;
    int64_t n = c->n;
    *k = (nm_pass){ .n = n, .band = &s->band, .Kd = s->Kd, .Md = s->Md, .L = c->L, .u0 = c->y0, .v0 = c->y0 + n, .a0 = c->A0,
                    .ex = c->ex, .F0 = F0, .u1 = c->y1, .v1 = c->y1 + n, .a1 = c->A1,
                    .y = c->B, .predict = predict,
                    .h = w->h, .hh = 0.5 * w->h * w->h, .ca = w->ca, .bh = w->bh, .ka = w->ka,
                    .g0 = w->h * (1 - w->ga), .g1 = w->h * w->ga, .sc = w->sc,
                    .qa = w->sc * s->ray_b, .pa = w->sc * s->ray_a, .al = w->al };
}

static void pass1(const nm_cat *c, const nm_pass *k)
{
    int64_t bw = c->s->band.w;
    if (bw <= 8 && nm_p1[bw]) nm_p1[bw](k); else pass1_body(k, bw);
}

/* the predictor of catenary DOF i alone (the forces of droppers and contacts need it first) */
static void predict_dof(const ole_nm *w, nm_cat *c, int i)
{
    if (i < 0) return;
    int n = c->n;
    c->y1[i] = c->y0[i] + w->h * c->y0[n + i] + 0.5 * w->h * w->h * c->A0[i];
}

/* the pantograph masses: predictor (dz NULL) or correction by dz; copied into every catenary's state */
static void panto_update(ole_nm *w, const double *dz)
{
    int P = w->P;
    double h = w->h, g0 = h * (1 - w->ga), g1 = h * w->ga;
    for (int j = 0; j < P; j++) {
        if (dz) w->z1[j] += dz[j];
        else w->z1[j] = w->z0[j] + h * w->z0[P + j] + 0.5 * h * h * w->za0[j];
        double acc = w->ca * (w->z1[j] - w->z0[j]) - w->bh * w->z0[P + j] - w->ka * w->za0[j];
        w->za1[j] = acc;
        w->z1[P + j] = w->z0[P + j] + g0 * w->za0[j] + g1 * acc;
    }
    if (w->heads) ole_nm_heads_state(w->heads, w->s0, !dz, w->z1, w->za1);
    for (int k = 0; k < w->ncat; k++) {
        nm_cat *c = w->cat[k];
        memcpy(c->y1 + 2 * c->n, w->z1, sizeof(double) * (size_t)(2 * P));
        memcpy(c->A1 + c->n, w->za1, sizeof(double) * (size_t)P);
    }
}

/* the contact states and slack sets of every catenary from the current iterate; 1 if none changed */
static int active_sets(ole_nm *w, double t1, int it)
{
    int same = it > 0;
    for (int k = 0; k < w->ncat; k++) {
        nm_cat *c = w->cat[k];
        const ole_system *s = c->s;
        ole_system_roots(s, t1, c->y1, c->g1);
        for (int d = 0; d < c->nd; d++) {
            unsigned char sl = !(c->g1[d] > 0);
            same &= sl == c->sl_u[d];
            c->sl_u[d] = sl;
        }
        for (int k2 = 0; k2 < c->nct; k2++) {
            unsigned char on = !s->moving_force && !ole_system_force_given(s, ole_system_contact_panto(s, k2)) &&
                               c->g1[c->nd + k2] > 0;
            same &= on == c->on_u[k2];
            c->on_u[k2] = on;
        }
    }
    return same;
}

/* Z_p = U^-1 N_p^T of catenary c's contacts and G = Z^T D^-1 Z (when the contact elements or the factor changed) */
static void contact_flex(nm_cat *c)
{
    const ole_system *s = c->s;
    int n = c->n, np = c->nct;
    for (int p = 0; p < np; p++) {
        double *x = c->B + (size_t)(1 + p) * n;
        int64_t lo = n, hi = -1;
        for (int64_t i = c->zr[2 * p]; i < c->zr[2 * p + 1]; i++) x[i] = 0.0;
        for (int j = 0; j < 4; j++) {
            int dof = c->ct[p].dof[j];
            if (dof < 0) continue;
            x[dof] = c->ct[p].N[j];
            if (dof < lo) lo = dof;
            if (dof > hi) hi = dof;
        }
        c->zr[2 * p] = lo;
        c->zr[2 * p + 1] = hi < 0 ? lo : ole_band_forward(&s->band, c->L, x, lo, hi);
    }
    for (int p = 0; p < np; p++)
        for (int q = 0; q < np; q++) {
            int64_t lo = c->zr[2 * p] > c->zr[2 * q] ? c->zr[2 * p] : c->zr[2 * q];
            int64_t hi = c->zr[2 * p + 1] < c->zr[2 * q + 1] ? c->zr[2 * p + 1] : c->zr[2 * q + 1];
            c->G[p * np + q] = ole_band_dot_dinv(&s->band, c->L, c->B + (size_t)(1 + p) * n, c->B + (size_t)(1 + q) * n, lo, hi);
        }
    c->xdirty = 0;
}

/* one step t0 -> t1: constant-acceleration predictor, then solve / check / switch of the
 * contact and dropper states until they agree with the solution (within a state set the
 * system is linear, so one Newton solve is exact).  The solve, for every catenary c:
 * K_eff,c du_c + sum_p N_cp^T l_cp = -R_c, l_cp = c_cp (N_cp du_c - dz_head,p), and
 * App dz - sum_cp e_head,p l_cp = -R_z, c_cp = (1+alpha) kc if pantograph p touches wire c.
 * With K_eff,c = U D U^T, y = U^-1 (-R_c) and Z_p = U^-1 N_p^T (a forward substitution that
 * starts at the contact element and ends where it underflows), G_c = Z^T D^-1 Z is the wire's
 * flexibility between the contacts and N_p K_eff^-1 (-R_c) = Z_p^T D^-1 y, so the dense
 * (ncat np + P) system l_cp / c_cp + (G_c l_c)_p + dz_head,p = Z_p^T D^-1 y gives l, and
 * du_c = U^-T D^-1 (y - Z l_c). */
int ole_nm_step(ole_nm *w, double t1, char *err, size_t errlen)
{
    int P = w->P, np = w->np, nc = w->ncat, NC = w->nct, nq = NC + P;
    int ct_panto[NM_MAXCAT * OLE_MAX_CT];   /* each contact unknown's pantograph */
    double zdd[OLE_MAX_PANTO * OLE_MAX_PMASS];
    const ole_system *s0 = w->s0;
    panto_update(w, NULL);
    for (int k = 0; k < nc; k++) {
        nm_cat *c = w->cat[k];
        const ole_system *s = c->s;
        c->xdirty = 1;
        for (int d = 0; d < c->nd; d++) { predict_dof(w, c, s->d_c[d]); predict_dof(w, c, s->d_m[d]); }
        for (int p = 0; p < c->nct; p++) {
            ole_system_contact(s, p, t1, c->y1, &c->ct[p]);
            for (int j = 0; j < 4; j++) predict_dof(w, c, c->ct[p].dof[j]);
        }
    }
    for (int it = 0;; it++) {
        if (active_sets(w, t1, it)) return OLE_OK;
        if (it == NM_MAXIT) return OLE_OK;   /* cycling (not met in the tests): keep the last pass */
        double fc[OLE_MAX_PANTO] = { 0 };
        for (int k = 0; k < nc; k++) {
            nm_cat *c = w->cat[k];
            if (memcmp(c->sl_u, c->sl_f, (size_t)c->nd)) {
                int rc = factor(w, c, 0, err, errlen);
                if (rc) return rc;
                c->xdirty = 1;
            }
            double f[OLE_MAX_PANTO];
            ole_system_catenary_forces(c->s, t1, c->y1, c->ex, f);    /* droppers and contacts */
            for (int p = 0; p < np; p++) fc[p] += f[p];
        }
        /* pantograph rows (HHT-combined as the catenary's) with the sum of the contact forces */
        for (int i = 0; i < P; i++) zdd[i] = w->za1[i] / w->sc;
        ole_system_panto_rows(w->cat[0]->s, t1, fc, w->cat[0]->y1, zdd, w->Rz);
        w->res_evals++;
        for (int i = 0; i < P && w->al != 0.0; i++) w->Rz[i] = w->sc * w->Rz[i] - w->al * w->zF0[i];
        memset(w->D, 0, sizeof(double) * (size_t)(nq * nq));
        for (int k = 0; k < nc; k++) {
            nm_cat *c = w->cat[k];
            const ole_system *s = c->s;
            int n = c->n;
            nm_pass kp;
            nm_pass_init(w, c, &kp, it == 0, w->al != 0.0 ? c->F0 + n : NULL);
            pass1(c, &kp);
            for (int d = 0; d < c->nd; d++) {                 /* ex back to zero */
                if (s->d_c[d] >= 0) c->ex[s->d_c[d]] = 0;
                if (s->d_m[d] >= 0) c->ex[s->d_m[d]] = 0;
            }
            for (int p = 0; p < c->nct; p++)
                for (int j = 0; j < 4; j++) if (c->ct[p].dof[j] >= 0) c->ex[c->ct[p].dof[j]] = 0;
            if (c->xdirty) contact_flex(c);
            /* unknowns: contact force increments lambda (one per contact of each catenary), pantograph
             * displacement increments (P) */
            for (int q0 = 0; q0 < c->nct; q0++) {
                int r = c->off + q0, p = ole_system_contact_panto(s, q0);
                double *row = w->D + (size_t)r * nq;
                w->db[r] = 0;
                if (!c->on_u[q0]) { row[r] = 1; continue; }
                for (int q = 0; q < c->nct; q++) row[c->off + q] = c->G[q0 * c->nct + q];
                row[r] += 1 / (w->sc * s->m->desc.panto[p].contact_stiffness_N_m);
                row[NC + s0->zoff[p]] = 1;
                w->db[r] = ole_band_dot_dinv(&s->band, c->L, c->B + (size_t)(1 + q0) * n, c->B, c->zr[2 * q0], c->zr[2 * q0 + 1]);
            }
        }
        for (int i = 0; i < P; i++) {
            memcpy(w->D + (size_t)(NC + i) * nq + NC, w->App + (size_t)i * P, sizeof(double) * (size_t)P);
            w->db[NC + i] = -w->Rz[i];
        }
        for (int k = 0; k < nc; k++)
            for (int q0 = 0; q0 < w->cat[k]->nct; q0++) {
                int p = ole_system_contact_panto(w->cat[k]->s, q0);
                w->D[(size_t)(NC + s0->zoff[p]) * nq + w->cat[k]->off + q0] = -1;
                ct_panto[w->cat[k]->off + q0] = p;
            }
        if (w->heads) ole_nm_heads_rows(w->heads, s0, NC, ct_panto, nq, fc, w->z1, w->D, w->db);
        if (dense_solve(nq, w->D, w->db)) {
            snprintf(err, errlen, "Newmark: singular pantograph-contact system at t = %.6f s", t1);
            return OLE_ENUM;
        }
        for (int k = 0; k < nc; k++) {
            nm_cat *c = w->cat[k];
            int n = c->n;
            double *y = c->B;
            for (int p = 0; p < c->nct; p++) {
                const double *x = c->B + (size_t)(1 + p) * n;
                double l = w->db[c->off + p];
                for (int64_t i = c->zr[2 * p]; i < c->zr[2 * p + 1]; i++) y[i] -= l * x[i];
            }
            nm_pass kp;
            nm_pass_init(w, c, &kp, it == 0, NULL);
            c->nonfinite = pass2(&kp);
        }
        panto_update(w, w->db + NC);
    }
}

/* the run's end of a step: finite values, or a message naming what and where */
int ole_nm_check_finite(const ole_nm *w, double t, char *err, size_t errlen)
{
    int P = w->P;
    double z = 0;
    for (int k = 0; k < w->ncat; k++) z += w->cat[k]->nonfinite;      /* the catenaries: from the last pass */
    for (int i = 0; i < 2 * P; i++) z += 0.0 * w->z1[i];
    if (z == 0.0) return OLE_OK;
    const ole_system *s0 = w->s0;
    for (int k = 0; k < w->ncat; k++) {
        const nm_cat *c = w->cat[k];
        for (int i = 0; i < 2 * c->n; i++) {
            if (isfinite(c->y1[i])) continue;
            snprintf(err, errlen, "Newmark: non-finite catenary %s (unknown %d%s) at t = %.6f s, pantograph 0 at x = %.2f m",
                     i < c->n ? "displacement" : "velocity", i % c->n, w->ncat > 1 ? " of an active section" : "", t,
                     s0->x0_m[0] + s0->v_m_s * t);
            return OLE_ENUM;
        }
    }
    for (int i = 0; i < 2 * P; i++) {
        if (isfinite(w->z1[i])) continue;
        int j = i % P, p = 0;
        while (p + 1 < s0->np && s0->zoff[p + 1] <= j) p++;
        snprintf(err, errlen, "Newmark: non-finite %s of pantograph %d mass %d at t = %.6f s, pantograph %d at x = %.2f m",
                 i < P ? "displacement" : "velocity", p, j - s0->zoff[p], t, p, s0->x0_m[p] + s0->v_m_s * t);
        return OLE_ENUM;
    }
    snprintf(err, errlen, "Newmark: non-finite value at t = %.6f s", t);
    return OLE_ENUM;
}

/* sign changes of catenary k's event functions within the step, in time order, to fn */
void ole_nm_events(ole_nm *w, int k, double t0, ole_nm_event_fn fn, void *ctx)
{
    nm_cat *c = w->cat[k];
    int ne = 0;
    double evt[64];
    int evi[64];
    for (int i = 0; i < c->nr; i++) {
        if ((c->g0[i] > 0) == (c->g1[i] > 0)) continue;
        double th = c->g0[i] / (c->g0[i] - c->g1[i]);
        if (ne == 64) {            /* more than 64 in one step (not met): log the rest unsorted */
            interp(w, c, th, c->yi);
            fn(ctx, k, t0 + th * w->h, c->yi, i, c->g1[i] > 0 ? 1 : -1);
            continue;
        }
        int j = ne++;
        for (; j > 0 && evt[j - 1] > th; j--) { evt[j] = evt[j - 1]; evi[j] = evi[j - 1]; }
        evt[j] = th;
        evi[j] = i;
    }
    for (int e = 0; e < ne; e++) {
        interp(w, c, evt[e], c->yi);
        fn(ctx, k, t0 + evt[e] * w->h, c->yi, evi[e], c->g1[evi[e]] > 0 ? 1 : -1);
    }
}

/* after an accepted step: HHT's force rows of the new state, then the new state becomes the old */
void ole_nm_accept(ole_nm *w, double t1)
{
    if (w->al != 0.0) forces0(w, t1, 0);
    for (int k = 0; k < w->ncat; k++) {
        nm_cat *c = w->cat[k];
        double *t;
        t = c->y0; c->y0 = c->y1; c->y1 = t;
        t = c->A0; c->A0 = c->A1; c->A1 = t;
        t = c->g0; c->g0 = c->g1; c->g1 = t;
    }
    memcpy(w->z0, w->z1, sizeof w->z0);
    memcpy(w->za0, w->za1, sizeof w->za0);
}

const double *ole_nm_y(const ole_nm *w, int k, int end) { return end ? w->cat[k]->y1 : w->cat[k]->y0; }

/* catenary k's state (full layout) at t0 + th h (th >= 1 - 1e-9: the new state itself) */
const double *ole_nm_state(ole_nm *w, int k, double th)
{
    nm_cat *c = w->cat[k];
    if (th >= 1 - 1e-9) return c->y1;
    interp(w, c, th, c->yi);
    return c->yi;
}
