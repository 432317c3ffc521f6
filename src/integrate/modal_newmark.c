/* modal_newmark.c: the modal system of modal_system.h stepped by Newmark's average acceleration
 * (beta = 1/4, gamma = 1/2: the trapezoidal rule on y' = f), fixed step, mode by mode.
 * With the end forces F, every mode k is one scalar update (den_k = 1 + c_k h/2 + w_k^2 h^2/4):
 *   qt = q0 + h v0 + h^2/4 a0,  vt = v0 + h/2 a0,  abar = -(c_k vt + w_k^2 qt) / den_k,
 *   a1 = abar + F_k / den_k,    v1 = vt + h/2 a1,  q1 = qt + h^2/4 a1 = P + beta_k F_k.
 * F = sum_j theta_j w_j over the low-rank set: contacts in compression (theta_p = Fc, w = a_p, the
 * contact point's Hermite row of Phi) and slack droppers (theta_d = f0+ + k_d b_d . q1, w = b_d).
 * The theta_j and the pantographs' end states solve one small dense system built from w_i . P and
 * w_i . (beta w_j): O(N) per member per step, nothing that touches the FE mesh.  The set assumed is
 * the step's start's; the end is checked against it (every dropper's b_d . q1, one nd x N product;
 * the contact law at q1) and the step solved again with the set found until they agree (within one
 * set the equations are linear).  Events: sign changes of the event functions within a step,
 * located by linear interpolation; samples: cubic Hermite interpolation in time. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "reduce/modal_system.h"
#include "system/record.h"
#include "integrate/integrate.h"
#include "numeric/linsolve.h"
#include "integrate/reduced_newmark.h"

#define NM_DT_S 1e-3
#define NM_MAXIT 20

typedef struct {
    ole_msys *ms;
    double h, h2, h4;          /* step, h/2, h^2/4 */
    double *inv_den, *beta;    /* N: 1 / den_k, h^2/4 / den_k */
    double *P, *vt, *ab, *F;   /* N: the end state without the low-rank forces, vt, abar, sum theta_j w_j */
    ole_mgeom g[OLE_MAX_CT];
    double uP[OLE_MAX_CT][4];      /* the contact rows on P */
    /* the low-rank set: kind[j] = k (contact k) or -1 - d (slack dropper d) */
    int nw, *kind;
    const double **wv;         /* its vectors */
    double *c, *G, *S, *X;     /* w_i . P; w_i . beta w_j; the small system and its solution */
    int *piv;
    double *zr;                /* 2P: the pantograph state the contact law is linearized at */
    unsigned char *slack, *slack_new;   /* nd: the droppers' states assumed / found */
    int on[OLE_MAX_CT], on_new[OLE_MAX_CT];
    long solves, checks;
} nm_t;

static double dot3(int n, const double *a, const double *w, const double *b)   /* sum a_k w_k b_k */
{
    double s0 = 0, s1 = 0;
    int k = 0;
    for (; k + 2 <= n; k += 2) { s0 += a[k] * w[k] * b[k]; s1 += a[k + 1] * w[k + 1] * b[k + 1]; }
    for (; k < n; k++) s0 += a[k] * w[k] * b[k];
    return s0 + s1;
}

static void nm_free(nm_t *w)
{
    free(w->inv_den); free(w->beta); free(w->P); free(w->vt); free(w->ab); free(w->F);
    free(w->kind); free(w->wv); free(w->c); free(w->G); free(w->S); free(w->X); free(w->piv); free(w->zr);
    free(w->slack); free(w->slack_new);
}

static int nm_alloc(nm_t *w, ole_msys *ms, double h)
{
    int N = ms->N, cap = ms->nd + ms->nct, n = cap + 2 * ms->P;
    memset(w, 0, sizeof *w);
    w->ms = ms;
    w->h = h; w->h2 = h / 2; w->h4 = h * h / 4;
    size_t Nz = (size_t)N, nz = (size_t)n;
    w->inv_den = malloc(sizeof(double) * Nz); w->beta = malloc(sizeof(double) * Nz);
    w->P = malloc(sizeof(double) * Nz); w->vt = malloc(sizeof(double) * Nz);
    w->ab = malloc(sizeof(double) * Nz); w->F = malloc(sizeof(double) * Nz);
    w->kind = malloc(sizeof(int) * (size_t)cap); w->wv = malloc(sizeof(double *) * (size_t)cap);
    w->c = malloc(sizeof(double) * (size_t)cap); w->G = malloc(sizeof(double) * (size_t)cap * (size_t)cap);
    w->S = malloc(sizeof(double) * nz * nz); w->X = malloc(sizeof(double) * nz); w->piv = malloc(sizeof(int) * nz);
    w->zr = malloc(sizeof(double) * (2 * (size_t)ms->P + 1));
    w->slack = calloc((size_t)ms->nd + 1, 1); w->slack_new = calloc((size_t)ms->nd + 1, 1);
    if (!w->inv_den || !w->beta || !w->P || !w->vt || !w->ab || !w->F || !w->kind || !w->wv || !w->c || !w->G ||
        !w->S || !w->X || !w->piv || !w->zr || !w->slack || !w->slack_new)
        return OLE_ENUM;
    for (int k = 0; k < N; k++) {
        w->inv_den[k] = 1.0 / (1.0 + ms->cd[k] * w->h2 + ms->w2[k] * w->h4);
        w->beta[k] = w->h4 * w->inv_den[k];
    }
    return OLE_OK;
}

/* the step's start (q0, v0, a0) to P, vt, abar; the contacts' geometry at t1 and their rows on P */
static void predict(nm_t *w, double t1, const double *y0, const double *f0)
{
    ole_msys *ms = w->ms;
    int N = ms->N;
    const double *q0 = y0, *v0 = y0 + N, *a0 = f0 + N;
    double h = w->h, h2 = w->h2, h4 = w->h4;
    for (int k = 0; k < N; k++) {
        double qt = q0[k] + h * v0[k] + h4 * a0[k], vt = v0[k] + h2 * a0[k];
        double ab = -(ms->cd[k] * vt + ms->w2[k] * qt) * w->inv_den[k];
        w->vt[k] = vt;
        w->ab[k] = ab;
        w->P[k] = qt + h4 * ab;
    }
    for (int p = 0; p < ms->nct; p++) {   /* a_k = sum_s w_s row_s and its rows on P */
        ole_msys_contact_geom(ms, p, t1, &w->g[p]);
        ole_msys_contact_rows(ms, &w->g[p], w->P, w->uP[p], ms->a + (size_t)p * N);
    }
}

/* the low-rank set of the assumed states and its products with P and beta */
static void lowrank(nm_t *w)
{
    ole_msys *ms = w->ms;
    const ole_system *s = ms->s;
    int N = ms->N, nw = 0;
    for (int p = 0; p < ms->nct; p++)
        if (s->moving_force || w->on[p]) { w->kind[nw] = p; w->wv[nw++] = ms->a + (size_t)p * N; }
    for (int d = 0; d < ms->nd; d++)
        if (w->slack[d]) { w->kind[nw] = -1 - d; w->wv[nw++] = ms->B + (size_t)d * N; }
    w->nw = nw;
    for (int i = 0; i < nw; i++) {
        w->c[i] = ole_msys_dot(N, w->wv[i], w->P);
        for (int j = 0; j <= i; j++)
            w->G[i * nw + j] = w->G[j * nw + i] = dot3(N, w->wv[i], w->beta, w->wv[j]);
    }
}

/* the small system in X = [theta (nw), z1 (P), zd1 (P)] and its solution; zr: the pantograph state
 * the contact law is linearized at (z0 + h zd0: the law is affine in it), mc the law there */
static int solve_small(nm_t *w, double t1, const double *y0, const double *f0, const double *zr, const ole_mcontact *mc)
{
    ole_msys *ms = w->ms;
    int N = ms->N, P = ms->P;
    ole_lowrank_sys q = { .s = ms->s, .h = w->h, .t1 = t1, .nw = w->nw, .kind = w->kind, .G = w->G, .c = w->c,
                          .z0 = y0 + 2 * N, .zd0 = y0 + 2 * N + P, .fzd0 = f0 + 2 * N + P, .zr = zr, .mc = mc,
                          .S = w->S, .X = w->X, .piv = w->piv };
    w->solves++;
    return ole_lowrank_solve(&q);
}

/* the pantograph of member i, a contact (its catenary's contact index) */
static int member_panto(const ole_lowrank_sys *q, int i)
{
    return ole_system_contact_panto(q->sysw ? q->sysw[i] : q->s, q->kind[i]);
}

int ole_lowrank_solve(const ole_lowrank_sys *q)
{
    const ole_system *s = q->s;
    const ole_desc *de = &s->m->desc;
    int P = s->P, nw = q->nw, n = nw + 2 * P;
    double *S = q->S, *X = q->X, cj = 2.0 / q->h;
    const double *z0 = q->z0, *zd0 = q->zd0, *fzd0 = q->fzd0, *zr = q->zr;
    memset(S, 0, sizeof(double) * (size_t)n * (size_t)n);
    for (int i = 0; i < nw; i++) {
        double *row = S + (size_t)i * n;
        int kd = q->kind[i], pk = kd >= 0 ? member_panto(q, i) : -1;
        if (kd >= 0 && s->moving_force) {
            const ole_system *si = q->sysw ? q->sysw[i] : s;
            row[i] = 1.0;
            X[i] = si->ncw > 1 ? de->panto[pk].static_force_N / si->ncw : de->panto[pk].static_force_N;
            continue;
        }
        if (kd >= 0) {   /* Fc = kcs (pen(P, zr) + z1_head - zr_head - a . (q1 - P)), q1 - P = beta sum theta_j w_j */
            const ole_mcontact *mc = q->mcw ? q->mcw[i] : &q->mc[kd];
            double kcs = de->panto[pk].contact_stiffness_N_m * mc->kc_scale;
            double pen = mc->c.pen_m + mc->rx * mc->c.force_N;   /* the modal penetration (before the series compliance) */
            int hz = s->zoff[pk];
            for (int j = 0; j < nw; j++) row[j] = kcs * q->G[i * nw + j];
            row[i] += 1.0;
            row[nw + hz] = -kcs;
            X[i] = kcs * (pen - zr[hz]);
        } else {         /* slack dropper: theta = f0+ + k_d (b_d . P + sum_j G_dj theta_j) */
            const ole_system *sd = q->sysw ? q->sysw[i] : s;
            int d = -1 - kd;
            double kdd = sd->d_k[d];
            for (int j = 0; j < nw; j++) row[j] = -kdd * q->G[i * nw + j];
            row[i] += 1.0;
            X[i] = fmax(sd->d_flin0[d], 0.0) + kdd * q->c[i];
        }
    }
    /* the trapezoidal rule on each mass, times 2/h: cj z1 - zd1 = cj z0 + zd0, cj zd1 - fzd1 = cj zd0 + fzd0,
     * the head's fzd carrying -(Fc - fc0) / m_0 */
    ole_system_pantograph_block(s, cj, S, n, nw);
    for (int p = 0; p < s->np; p++) {
        const ole_panto_def *pd = &de->panto[p];
        int o = s->zoff[p];
        for (int i = 0; i < pd->n_masses; i++) {
            int a = o + i;
            X[nw + a] = cj * z0[a] + zd0[a];
            X[nw + P + a] = cj * zd0[a] + fzd0[a];
        }
        if (s->base[p])   /* the base's drive at the step's end: a known force on the lowest mass */
            X[nw + P + o + pd->n_masses - 1] += ole_system_base_force(s, p, q->t1) / pd->mass_kg[pd->n_masses - 1];
        for (int i = 0; i < nw; i++)   /* the head carries every contact of its pantograph (one per contact wire over it) */
            if (q->kind[i] >= 0 && member_panto(q, i) == p) S[(size_t)(nw + P + o) * n + i] += 1.0 / pd->mass_kg[0];
        X[nw + P + o] += s->fc0_N[p] / pd->mass_kg[0];
    }
    if (ole_lu_factor(n, S, q->piv)) return OLE_ENUM;
    ole_lu_solve(n, S, q->piv, X);
    return OLE_OK;
}

/* the end state from the solution: q1, v1, a1 (mode by mode), z1, zd1 */
static void finish(nm_t *w, double *y1, double *f1)
{
    ole_msys *ms = w->ms;
    int N = ms->N, P = ms->P, nw = w->nw;
    double *F = w->F;
    memset(F, 0, sizeof(double) * (size_t)N);
    for (int j = 0; j < nw; j++) {
        const double *v = w->wv[j];
        double th = w->X[j];
        if (th != 0.0) for (int k = 0; k < N; k++) F[k] += th * v[k];
    }
    double *q1 = y1, *v1 = y1 + N, *a1 = f1 + N, h2 = w->h2;
    for (int k = 0; k < N; k++) {
        double a = w->ab[k] + F[k] * w->inv_den[k];
        a1[k] = a;
        v1[k] = w->vt[k] + h2 * a;
        q1[k] = w->P[k] + w->beta[k] * F[k];
        f1[k] = v1[k];
    }
    memcpy(y1 + 2 * N, w->X + nw, sizeof(double) * 2 * (size_t)P);
}

/* the droppers' and contacts' states at the end state, its event functions g1; 1 if the set
 * found is the one assumed.  The pantograph rows of f1 follow the contact law at the end. */
static int check(nm_t *w, double t1, double *y1, double *f1, double *g1)
{
    ole_msys *ms = w->ms;
    const ole_system *s = ms->s;
    int N = ms->N, P = ms->P, same = 1;
    w->checks++;
    ole_msys_droppers(ms, y1);
    for (int d = 0; d < ms->nd; d++) {
        double flin = s->d_flin0[d] + s->d_k[d] * ms->du[d];
        w->slack_new[d] = !(flin > 0);
        g1[d] = flin;
        if (w->slack_new[d] != w->slack[d]) same = 0;
    }
    double fc[OLE_MAX_PANTO] = { 0 };
    for (int p = 0; p < ms->nct; p++) {
        const ole_mgeom *g = &w->g[p];
        double u[4];
        ole_msys_contact_rows(ms, g, y1, u, NULL);
        ole_mcontact mc;
        ole_msys_contact_eval(ms, p, t1, g, u, y1 + 2 * N, &mc);
        w->on_new[p] = !s->moving_force && mc.c.force_N > 0;
        g1[ms->nd + p] = s->moving_force ? 1.0 : mc.c.pen_m;
        if (w->on_new[p] != w->on[p]) same = 0;
        fc[ole_system_contact_panto(s, p)] += mc.c.force_N;
    }
    for (int p = 0; p < ms->np; p++)
        ole_system_pantograph_rhs(ms->s, p, t1, fc[p], y1 + 2 * N, y1 + 2 * N + P, f1 + 2 * N, f1 + 2 * N + P);
    return same;
}

/* one step from (y0, f0) at t1 - h to (y1, f1, g1); the states found become the assumed ones */
static int step(nm_t *w, double t1, const double *y0, const double *f0, double *y1, double *f1, double *g1, int *cycled)
{
    ole_msys *ms = w->ms;
    int N = ms->N, P = ms->P;
    predict(w, t1, y0, f0);
    double *zr = w->zr;
    ole_mcontact mc[OLE_MAX_CT];
    for (int i = 0; i < P; i++) { zr[i] = y0[2 * N + i] + w->h * y0[2 * N + P + i]; zr[P + i] = y0[2 * N + P + i]; }
    for (int p = 0; p < ms->nct; p++)   /* the law at (P, zr): its value and slope define it within the set */
        ole_msys_contact_eval(ms, p, t1, &w->g[p], w->uP[p], zr, &mc[p]);
    *cycled = 1;
    for (int it = 0; it < NM_MAXIT; it++) {
        lowrank(w);
        if (solve_small(w, t1, y0, f0, zr, mc)) return OLE_ENUM;
        finish(w, y1, f1);
        int same = check(w, t1, y1, f1, g1);
        memcpy(w->slack, w->slack_new, (size_t)ms->nd);
        memcpy(w->on, w->on_new, sizeof w->on);
        if (same) { *cycled = 0; break; }
    }
    return OLE_OK;
}

/* ---- the modal system's callbacks of the shared time loop */
static int nm_start(void *ctx, double *y0, double *f0, double *g0)
{
    nm_t *w = ctx;
    ole_msys *ms = w->ms;
    ole_msys_rhs(ms, 0.0, y0, f0);
    ole_msys_roots(ms, 0.0, y0, g0);
    memcpy(w->slack, ms->act, (size_t)ms->nd);
    for (int p = 0; p < ms->nct; p++) w->on[p] = ms->act[ms->nd + p];
    return OLE_OK;
}

static int nm_step(void *ctx, double t1, const double *y0, const double *f0, double *y1, double *f1, double *g1, int *cycled)
{
    return step(ctx, t1, y0, f0, y1, f1, g1, cycled);
}

static void nm_rhs(void *ctx, double t, const double *y, double *f) { ole_msys_rhs(((nm_t *)ctx)->ms, t, y, f); }

static int nm_sample(void *ctx, ole_results *r, size_t k, double t, const double *y, char *err, size_t errlen)
{
    return ole_msys_sample(((nm_t *)ctx)->ms, r, k, t, y, err, errlen);
}

static int nm_flush(void *ctx, ole_results *r, char *err, size_t errlen) { return ole_msys_flush(((nm_t *)ctx)->ms, r, err, errlen); }

static const double *nm_contact_state(void *ctx, double t, const double *y)
{
    return ole_msys_contact_state(((nm_t *)ctx)->ms, t, y);
}

int ole_msys_newmark(ole_msys *ms, const ole_run_opts *o, ole_results *r, char *err, size_t errlen)
{
    double h = o->newmark_dt_s > 0 ? o->newmark_dt_s : NM_DT_S;
    if (o->hht_alpha != 0.0) {
        snprintf(err, errlen, "modal Newmark: HHT alpha is not available with --reduction modal (use 0)");
        return OLE_EINPUT;
    }
    nm_t w;
    int rc = OLE_OK;
    if (nm_alloc(&w, ms, h)) { snprintf(err, errlen, "modal Newmark: out of memory"); rc = OLE_ENUM; }
    ole_rnm q = { .ctx = &w, .name = "modal Newmark", .s = ms->s, .ny = ms->ny, .zoff = 2 * ms->N, .start = nm_start,
                  .step = nm_step, .rhs = nm_rhs, .sample = nm_sample, .flush = nm_flush, .contact_state = nm_contact_state };
    if (!rc) rc = ole_rnm_run(&q, o, r, h, err, errlen);
    r->res_evals += w.checks;
    r->jac_evals = r->factorizations = w.solves;
    nm_free(&w);
    return rc;
}

void ole_rnm_events(const ole_system *s, int ny, double h, double t0, const double *y0, const double *y1, const double *g0,
                    const double *g1, double *yi, ole_cnm_event_fn fn, void *ctx, int k)
{
    int nr = ole_system_nroots(s);
    for (int i = 0; i < nr; i++) {   /* (in index order within a step) */
        if ((g0[i] > 0) == (g1[i] > 0)) continue;
        double th = g0[i] / (g0[i] - g1[i]);
        for (int j = 0; j < ny; j++) yi[j] = (1 - th) * y0[j] + th * y1[j];
        fn(ctx, k, t0 + th * h, yi, i, g1[i] > 0 ? 1 : -1);
    }
}

void ole_rnm_interp(int ny, double th, double h, const double *y0, const double *f0, const double *y1, const double *f1, double *yi)
{
    double t2 = th * th, t3 = t2 * th;
    double h00 = 2 * t3 - 3 * t2 + 1, h10 = (t3 - 2 * t2 + th) * h, h01 = 3 * t2 - 2 * t3, h11 = (t3 - t2) * h;
    for (int j = 0; j < ny; j++) yi[j] = h00 * y0[j] + h10 * f0[j] + h01 * y1[j] + h11 * f1[j];
}

/* an event of the one-model loop: recorded with the model's contact state there */
typedef struct { const ole_rnm *q; ole_results *r; } rnm_ev;
static void rnm_root(void *ctx, int k, double t, const double *y, int i, int dir)
{
    (void)k;
    const rnm_ev *e = ctx;
    ole_record_root(e->q->s, e->r, t, e->q->contact_state(e->q->ctx, t, y), i, dir);
}

/* the time loop of a reduced model's Newmark stepper: the initial state and its samples, the steps
 * (events: sign changes of the event functions within a step, located by linear interpolation, in
 * index order; samples: cubic Hermite interpolation in time from the states and their derivatives) */
int ole_rnm_run(const ole_rnm *q, const ole_run_opts *o, ole_results *r, double h, char *err, size_t errlen)
{
    const ole_system *s = q->s;
    int ny = q->ny, nr = ole_system_nroots(s), rc = OLE_OK;
    double t_end = r->simulated_s;
    double *y0 = calloc((size_t)ny, sizeof(double)), *y1 = calloc((size_t)ny, sizeof(double));
    double *f0 = calloc((size_t)ny, sizeof(double)), *f1 = calloc((size_t)ny, sizeof(double));
    double *yi = calloc((size_t)ny, sizeof(double));
    double *g0 = calloc((size_t)nr + 1, sizeof(double)), *g1 = calloc((size_t)nr + 1, sizeof(double));
    if (!y0 || !y1 || !f0 || !f1 || !yi || !g0 || !g1) {
        snprintf(err, errlen, "%s: out of memory", q->name);
        rc = OLE_ENUM;
    }
    if (!rc) {
        for (int i = 0; i < s->P; i++) y0[q->zoff + i] = o->panto_z0_m;
        rc = q->start(q->ctx, y0, f0, g0);
        r->res_evals++;
        if (rc) snprintf(err, errlen, "%s: set-up failed", q->name);
        if (!rc) rc = q->sample(q->ctx, r, 0, 0.0, y0, err, errlen);
    }
    for (long st = 0, k = 1; !rc && (size_t)k < r->n_samples; st++) {
        double t0 = (double)st * h, t1 = (double)(st + 1) * h;
        int cycled;
        if (q->step(q->ctx, t1, y0, f0, y1, f1, g1, &cycled)) {
            snprintf(err, errlen, "%s: singular step system at t = %.6f s", q->name, t1);
            rc = OLE_ENUM;
            break;
        }
        if (cycled) {   /* the active set cycles (not met in the tests): the law at the last pass */
            q->rhs(q->ctx, t1, y1, f1);
            r->res_evals++;
        }
        r->steps++;
        if (o->newmark_step_fn) o->newmark_step_fn(t1, y1, o->newmark_step_ctx);
        rnm_ev ec = { q, r };
        ole_rnm_events(s, ny, h, t0, y0, y1, g0, g1, yi, rnm_root, &ec, 0);
        for (; (size_t)k < r->n_samples && !rc; k++) {
            double tk = (size_t)k + 1 == r->n_samples ? t_end : (double)k / r->sample_hz, th = (tk - t0) / h;
            if (th > 1 + 1e-9) break;
            const double *ys = y1;   /* a sample at the step's end (to 1e-9 of a step) is the end state itself */
            if (fabs(th - 1) > 1e-9) {
                ole_rnm_interp(ny, th, h, y0, f0, y1, f1, yi);
                ys = yi;
            }
            rc = q->sample(q->ctx, r, (size_t)k, tk, ys, err, errlen);
            if (o->progress) o->progress((double)k / (double)(r->n_samples - 1), o->progress_ctx);
        }
        double *tp;
        tp = y0; y0 = y1; y1 = tp;
        tp = f0; f0 = f1; f1 = tp;
        tp = g0; g0 = g1; g1 = tp;
    }
    if (!rc) rc = q->flush(q->ctx, r, err, errlen);
    free(y0); free(y1); free(f0); free(f1); free(yi); free(g0); free(g1);
    return rc;
}
