/* cms_newmark.c: the component-mode system (cms_system.h) stepped by Newmark's average acceleration
 * (beta = 1/4, gamma = 1/2), fixed step, as the modal stepper (modal_newmark.c) with the block
 * solver in place of the diagonal one.  From the predictor xt = x0 + h v0 + h^2/4 a0, vt = v0 + h/2 a0
 * the end state is x1 = xt + K_eff^-1 (-R + F), K_eff = (1 + c_v beta) K_r + (c_a + c_v alpha) M_r
 * (c_a = 4/h^2, c_v = 2/h), R = K_r (xt + beta vt) + alpha M_r vt, F = sum_j theta_j w_j the low-rank
 * forces (closed contacts, slack droppers; reduced_newmark.h).  K_eff^-1 by the interface's Schur
 * complement (ole_cfac): per span a diagonal D and the coupling GD = D^-1 G to its two masts, so a
 * step is two passes over the basis coordinates (nb products each) and two band solves on the
 * interface; the members' G_ij = w_i . K_eff^-1 w_j = [same span] e_i . D^-1 e_j + vhat_i . S^-1 vhat_j
 * (vhat = b - g GD^T e: the load a local vector puts on the interface) and their c_i read one span
 * each.  The active set is the step start's, checked at the end and solved again until it agrees. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "base/simd.h"
#include "reduce/cms_system.h"
#include "integrate/reduced_newmark.h"

#define CNM_DT_S 1e-3
#define CNM_MAXIT 20
/* A span ahead of the disturbance is at rest: its basis coordinates exactly 0, not computed.  It starts to
 * move when the interface solve puts more than this on one of its two masts' DOFs (m, rad): the implicit
 * step's coupling reaches every mast at once, decaying some 1e-2 to 1e-4 per span (measured on the
 * reference catenary), so the spans a few ahead of the wave front receive 1e-20 and less; left at 0 they
 * change no output digit (the outputs carry 1e-9 m, 1e-6 N).  A moving span never stops again. */
#define CNM_REST_M 1e-20

/* one catenary of the stepper */
typedef struct {
    ole_csys *cs;
    void *owner;
    ole_cfac f, fm;                 /* K_eff; the mass matrix (the initial accelerations) */
    double h, h2, h4, ca, cv, gm;   /* step, h/2, h^2/4, 4/h^2, 2/h, K_eff's mass coefficient c_a + c_v alpha */
    double *xt, *vt, *base, *xp;    /* nx: predictor, xt - D^-1 (w^2 (xt + beta vt) + alpha vt), a member span's xt + P */
    double *tq;                     /* nx: gm D^-1 t - alpha vt on the basis coordinates (t below) */
    double *xtB, *vtB, *rB, *PB, *DB, *FB, *sb;   /* nB (sb: 3 nB) */
    int nw, cap, m0, *kind;         /* its low-rank members, the first at m0 in the stepper's list */
    ole_clvec *wv;
    double *vh, *c, *G, *ebuf;      /* cap x OLE_CMS_NB; cap; cap^2; cap x kmax */
    unsigned char *slack, *slack_new;
    int on[OLE_MAX_PANTO], on_new[OLE_MAX_PANTO];
    ole_cgeom g[OLE_MAX_PANTO];
    double uP[OLE_MAX_PANTO][4];
    ole_mcontact mc[OLE_MAX_PANTO]; /* the contact law at the predictor */
    unsigned char *active;          /* n_spans: the spans in motion (ole_csys.active points here) */
    double *y0, *f0, *y1, *f1, *g0, *g1, *yi;   /* its states at the step's two ends: the loop's, or its own (own) */
    int own;
} cnm_t;

/* the stepper: its catenaries (one for a model, a route's active sections) coupled through the pantographs
 * in one small system over every catenary's low-rank members */
#define CNM_MAXCAT 8
struct ole_cnm {
    double h;
    int ncat, started, nw, cap;
    cnm_t *cat[CNM_MAXCAT];
    int *kind;
    double *c, *G, *S, *X;
    int *piv;
    const ole_mcontact **mcw;
    const ole_system **sysw;
    double zr[2 * OLE_MAX_PANTO * OLE_MAX_PMASS];
    long solves, checks;
};

static void cnm_free(cnm_t *w)
{
    if (!w) return;
    if (w->cs) { ole_cfac_free(w->cs, &w->f); ole_cfac_free(w->cs, &w->fm); w->cs->active = NULL; }
    free(w->xt); free(w->vt); free(w->base); free(w->xp); free(w->tq);
    free(w->xtB); free(w->vtB); free(w->rB); free(w->PB); free(w->DB); free(w->FB); free(w->sb);
    free(w->kind); free(w->wv); free(w->vh); free(w->c); free(w->G); free(w->ebuf);
    free(w->slack); free(w->slack_new); free(w->active);
    if (w->own) { free(w->y0); free(w->f0); free(w->y1); free(w->f1); free(w->g0); free(w->g1); free(w->yi); }
    free(w);
}

/* a catenary's stepper, at rest; own: its states' arrays too (a route's section) */
static cnm_t *cnm_alloc(ole_csys *cs, double h, int own)
{
    const ole_system *s = cs->s;
    cnm_t *w = calloc(1, sizeof *w);
    if (!w) return NULL;
    w->cs = cs;
    w->h = h; w->h2 = h / 2; w->h4 = h * h / 4; w->ca = 4 / (h * h); w->cv = 2 / h;
    w->gm = w->ca + w->cv * s->ray_a;
    size_t nx = (size_t)cs->nx + 1, nB = (size_t)cs->c.nB + 1, ny = (size_t)cs->ny + 1, nr = (size_t)ole_system_nroots(s) + 1;
    w->cap = cs->nd + cs->np;
    size_t cap = (size_t)w->cap + 1;
    w->xt = calloc(nx, sizeof(double)); w->vt = calloc(nx, sizeof(double));   /* (0 on the spans at rest) */
    w->base = calloc(nx, sizeof(double)); w->xp = calloc(nx, sizeof(double)); w->tq = calloc(nx, sizeof(double));
    w->xtB = malloc(sizeof(double) * nB); w->vtB = malloc(sizeof(double) * nB); w->rB = malloc(sizeof(double) * nB);
    w->PB = malloc(sizeof(double) * nB); w->DB = malloc(sizeof(double) * nB); w->FB = malloc(sizeof(double) * nB);
    w->sb = malloc(sizeof(double) * 3 * nB);
    w->kind = malloc(sizeof(int) * cap); w->wv = malloc(sizeof(ole_clvec) * cap);
    w->vh = malloc(sizeof(double) * cap * OLE_CMS_NB); w->c = malloc(sizeof(double) * cap); w->G = malloc(sizeof(double) * cap * cap);
    w->ebuf = calloc(cap * ((size_t)cs->kmax + 1), sizeof(double));
    w->slack = calloc((size_t)cs->nd + 1, 1); w->slack_new = calloc((size_t)cs->nd + 1, 1);
    w->active = calloc((size_t)cs->c.n_spans + 1, 1);
    cs->active = w->active;
    if ((w->own = own)) {
        w->y0 = calloc(ny, sizeof(double)); w->f0 = calloc(ny, sizeof(double)); w->y1 = calloc(ny, sizeof(double));
        w->f1 = calloc(ny, sizeof(double)); w->yi = calloc(ny, sizeof(double));
        w->g0 = calloc(nr, sizeof(double)); w->g1 = calloc(nr, sizeof(double));
    }
    if (!w->active || !w->xt || !w->vt || !w->base || !w->xp || !w->tq || !w->xtB || !w->vtB || !w->rB || !w->PB || !w->DB ||
        !w->FB || !w->sb || !w->kind || !w->wv || !w->vh || !w->c || !w->G || !w->ebuf || !w->slack || !w->slack_new ||
        (own && (!w->y0 || !w->f0 || !w->y1 || !w->f1 || !w->yi || !w->g0 || !w->g1)) ||
        ole_cfac_setup(cs, &w->f, 1 + w->cv * s->ray_b, w->gm) || ole_cfac_setup(cs, &w->fm, 0.0, 1.0)) {
        cnm_free(w);
        return NULL;
    }
    return w;
}

/* ---- the span kernels */

/* the predictor of one span's nq basis coordinates: xt, vt, base = xt - D^-1 t (t = w^2 (xt + beta vt) + alpha vt)
 * and z = gm D^-1 t - alpha vt, the vector whose G^T product is the span's load on its interface */
OLE_SIMD8 static void span_predict(int nq, const double *restrict x0, const double *restrict v0, const double *restrict a0,
                                  const double *restrict w2, const double *restrict di, const double *c6, double *restrict xt,
                                  double *restrict vt, double *restrict z, double *restrict base)
{
    const double h = c6[0], h2 = c6[1], h4 = c6[2], be = c6[3], al = c6[4], gm = c6[5];
    for (int q = 0; q < nq; q++) {
        double x = x0[q] + h * v0[q] + h4 * a0[q], v = v0[q] + h2 * a0[q], dt = di[q] * (w2[q] * (x + be * v) + al * v);
        xt[q] = x;
        vt[q] = v;
        z[q] = gm * dt - al * v;
        base[q] = x - dt;
    }
}

/* the end's rates from x1: a1 = c_a (x1 - xt), v1 = vt + c_v (x1 - xt) (f1 = [v1, a1, ...]) */
OLE_SIMD8 static void rates(int n, double ca, double cv, const double *restrict x1, const double *restrict xt,
                           const double *restrict vt, double *restrict v1, double *restrict f1v, double *restrict a1)
{
    for (int i = 0; i < n; i++) {
        double dx = x1[i] - xt[i], v = vt[i] + cv * dx;
        a1[i] = ca * dx;
        v1[i] = v;
        f1v[i] = v;
    }
}

/* the predictor, the linear part of the end state: base (per basis coordinate) and the interface's
 * P_B = S^-1 rhat_B; the contacts' geometry at t1 */
static void predict(cnm_t *w, double t1)
{
    const double *y0 = w->y0, *f0 = w->f0;
    ole_csys *cs = w->cs;
    const ole_cms *c = &cs->c;
    const ole_cfac *f = &w->f;
    const double al = cs->s->ray_a, be = cs->s->ray_b, gm = w->gm, c6[6] = { w->h, w->h2, w->h4, be, al, gm };
    int nx = cs->nx, nB = c->nB;
    const double *x0 = y0, *v0 = y0 + nx, *a0 = f0 + nx;
    for (int i = 0; i < nB; i++) {   /* the interface's predictor */
        int p = c->xB[i];
        w->xt[p] = w->xtB[i] = x0[p] + w->h * v0[p] + w->h4 * a0[p];
        w->vt[p] = w->vtB[i] = v0[p] + w->h2 * a0[p];
    }
    double *yb = w->sb, *kb = w->sb + nB, *mb = w->sb + 2 * nB;
    for (int i = 0; i < nB; i++) yb[i] = w->xtB[i] + be * w->vtB[i];
    ole_csc_mul(&c->KB, yb, kb);
    ole_csc_mul(&c->MB, w->vtB, mb);
    for (int i = 0; i < nB; i++) w->rB[i] = -(kb[i] + al * mb[i]);
    for (int s = 0; s < c->n_spans; s++) {
        const ole_cms_span *sp = &c->sp[s];
        const ole_cms_class *k = &c->cl[sp->cls];
        int kk = k->k, ncl = k->ncol, e = sp->eo, nb = sp->nb;
        const double *g[OLE_CMS_NB];
        double rz[OLE_CMS_NB] = { 0 };
        for (int j = 0; j < nb; j++) g[j] = k->G + (size_t)sp->bcol[j] * kk;
        if (w->active[s]) {   /* (at rest: xt, vt, base stay 0 and so does G^T z) */
            span_predict(kk, x0 + e, v0 + e, a0 + e, k->w2, f->Dinv[sp->cls], c6, w->xt + e, w->vt + e, w->tq + e, w->base + e);
            ole_cms_dots(kk, nb, g, w->tq + e, rz);     /* G^T z = -alpha G^T vt + gm GD^T t */
        }
        for (int j = 0; j < nb; j++) {   /* G^T z + gm alpha H vt_B on the interface */
            double hv = 0;
            const double *H = f->H[sp->cls] + (size_t)sp->bcol[j] * ncl;
            for (int l = 0; l < nb; l++) hv += H[sp->bcol[l]] * w->vtB[sp->bif[l]];
            w->rB[sp->bif[j]] += rz[j] + gm * al * hv;
        }
    }
    memcpy(w->PB, w->rB, sizeof(double) * (size_t)nB);
    ole_band_solve(&f->band, f->L, w->PB);
    for (int p = 0; p < cs->np; p++) {
        ole_csys_contact_geom(cs, p, t1, &w->g[p]);
        w->active[w->g[p].span] = 1;
    }
}

/* span s's segment of xp: the end state with interface displacement increment dB and no low-rank force:
 * base - GD (alpha vt_B + gm dB) on the basis, xt_B + dB on the interface */
static void span_state(cnm_t *w, int s, const double *dB, double *xp)
{
    ole_csys *cs = w->cs;
    const ole_cms *c = &cs->c;
    const ole_cms_span *sp = &c->sp[s];
    int kk = c->cl[sp->cls].k;
    const double al = cs->s->ray_a, *gd[OLE_CMS_NB];
    double cj[OLE_CMS_NB];
    for (int j = 0; j < sp->nb; j++) {
        int b = sp->bif[j];
        gd[j] = w->f.GD[sp->cls] + (size_t)sp->bcol[j] * kk;
        cj[j] = -(al * w->vtB[b] + w->gm * dB[b]);
        xp[c->xB[b]] = w->xtB[b] + dB[b];
    }
    memcpy(xp + sp->eo, w->base + sp->eo, sizeof(double) * (size_t)kk);
    ole_cms_axpys(kk, sp->nb, gd, cj, xp + sp->eo);
}

/* the low-rank set of the assumed states: its vectors, their interface loads, G and c */
static void lowrank(cnm_t *w)
{
    ole_csys *cs = w->cs;
    const ole_system *s = cs->s;
    const ole_cfac *f = &w->f;
    int nw = 0;
    for (int p = 0; p < cs->np; p++)
        if (s->moving_force || w->on[p]) { w->kind[nw] = p; ole_csys_contact_vec(cs, p, &w->g[p], &w->wv[nw]); nw++; }
    for (int d = 0; d < cs->nd; d++)
        if (w->slack[d]) {
            w->kind[nw] = -1 - d;
            ole_csys_dropper_vec(cs, d, &w->wv[nw], w->ebuf + (size_t)nw * (size_t)(cs->kmax + 1));
            nw++;
        }
    w->nw = nw;
    for (int i = 0; i < nw; i++) {
        ole_cfac_vhat(cs, f, &w->wv[i], w->vh + (size_t)i * OLE_CMS_NB);
        span_state(w, w->wv[i].span, w->PB, w->xp);
        w->c[i] = ole_clvec_dot(cs, &w->wv[i], w->xp);
    }
    ole_cfac_gram(cs, f, nw, w->wv, w->vh, w->G, w->FB);
}

/* the end state from its members' theta (X + m0) and the pantographs' end (zend: z1, zd1): the interface
 * increment, every span's basis, v1 and a1 */
static void finish(cnm_t *w, const double *X, const double *zend)
{
    ole_csys *cs = w->cs;
    const ole_cms *c = &cs->c;
    const ole_cfac *f = &w->f;
    int nx = cs->nx, nB = c->nB, P = cs->P, nw = w->nw;
    double *dB = w->DB, *x1 = w->y1, *v1 = w->y1 + nx, *a1 = w->f1 + nx, *f1 = w->f1;
    cs->du_src = NULL;   /* (y1 changes) */
    memset(w->FB, 0, sizeof(double) * (size_t)nB);
    for (int j = 0; j < nw; j++) {
        const ole_cms_span *sj = &c->sp[w->wv[j].span];
        for (int l = 0; l < sj->nb; l++) w->FB[sj->bif[l]] += X[j] * w->vh[(size_t)j * OLE_CMS_NB + l];
    }
    ole_band_solve(&f->band, f->L, w->FB);
    for (int i = 0; i < nB; i++) dB[i] = w->PB[i] + w->FB[i];
    for (int s = 0; s < c->n_spans; s++) {
        const ole_cms_span *sp = &c->sp[s];
        for (int j = 0; j < sp->nb && !w->active[s]; j++)   /* a span at rest moves when its masts do */
            w->active[s] = fabs(w->xtB[sp->bif[j]] + dB[sp->bif[j]]) > CNM_REST_M;
        if (w->active[s]) span_state(w, s, dB, x1);
        else for (int j = 0; j < sp->nb; j++) x1[c->xB[sp->bif[j]]] = w->xtB[sp->bif[j]] + dB[sp->bif[j]];
    }
    for (int j = 0; j < nw; j++) {   /* the members' own spans: + D^-1 theta e */
        const ole_cms_span *sj = &c->sp[w->wv[j].span];
        const double *di = f->Dinv[sj->cls], *e = w->wv[j].e;
        double th = X[j], *xe = x1 + sj->eo;
        for (int q = 0; q < c->cl[sj->cls].k; q++) xe[q] += th * di[q] * e[q];
    }
    for (int i = 0; i < nB; i++) {   /* the rates of the interface, then of every span in motion (at rest: 0) */
        int p = c->xB[i];
        rates(1, w->ca, w->cv, x1 + p, w->xt + p, w->vt + p, v1 + p, f1 + p, a1 + p);
    }
    for (int s = 0; s < c->n_spans; s++)
        if (w->active[s]) {
            int e = c->sp[s].eo;
            rates(c->cl[c->sp[s].cls].k, w->ca, w->cv, x1 + e, w->xt + e, w->vt + e, v1 + e, f1 + e, a1 + e);
        }
    memcpy(w->y1 + 2 * nx, zend, sizeof(double) * 2 * (size_t)P);
}

/* the droppers' and contacts' states at the end state and its event functions g1; 1 if the set found is
 * the one assumed; each pantograph's contact force on this catenary added into fc */
static int check(cnm_t *w, double t1, double *fc)
{
    ole_csys *cs = w->cs;
    const ole_system *s = cs->s;
    int nx = cs->nx, same = 1;
    ole_csys_droppers(cs, w->y1, 1);
    for (int d = 0; d < cs->nd; d++) {
        double flin = s->d_flin0[d] + s->d_k[d] * cs->du[d];
        w->slack_new[d] = !(flin > 0);
        w->g1[d] = flin;
        if (w->slack_new[d] != w->slack[d]) same = 0;
    }
    for (int p = 0; p < cs->np; p++) {
        double u[4];
        ole_mcontact mc;
        ole_csys_contact_u(cs, &w->g[p], w->y1, u);
        ole_csys_contact_eval(cs, p, t1, &w->g[p], u, w->y1 + 2 * nx, &mc);
        w->on_new[p] = !s->moving_force && mc.c.force_N > 0;
        w->g1[cs->nd + p] = s->moving_force ? 1.0 : mc.c.pen_m;
        if (w->on_new[p] != w->on[p]) same = 0;
        fc[p] += mc.c.force_N;
    }
    return same;
}

/* one step of every catenary to t1; the states found become the assumed ones */
static int set_step(ole_cnm *q, double t1, int *cycled)
{
    const ole_system *s0 = q->cat[0]->cs->s;   /* the pantographs (every catenary's are the same) */
    int P = s0->P, np = s0->np;
    const double *z0 = q->cat[0]->y0 + 2 * q->cat[0]->cs->nx, *f0z = q->cat[0]->f0 + 2 * q->cat[0]->cs->nx;
    for (int i = 0; i < P; i++) { q->zr[i] = z0[i] + q->h * z0[P + i]; q->zr[P + i] = z0[P + i]; }
    for (int k = 0; k < q->ncat; k++) {
        cnm_t *w = q->cat[k];
        predict(w, t1);
        for (int p = 0; p < np; p++) {   /* the law at (xt + P, zr): its value and slope define it within the set */
            span_state(w, w->g[p].span, w->PB, w->xp);
            ole_csys_contact_u(w->cs, &w->g[p], w->xp, w->uP[p]);
            ole_csys_contact_eval(w->cs, p, t1, &w->g[p], w->uP[p], q->zr, &w->mc[p]);
        }
    }
    *cycled = 1;
    for (int it = 0; it < CNM_MAXIT; it++) {
        int nw = 0;
        for (int k = 0; k < q->ncat; k++) {   /* every catenary's members, G block by block (catenaries do not couple) */
            cnm_t *w = q->cat[k];
            lowrank(w);
            w->m0 = nw;
            nw += w->nw;
        }
        q->nw = nw;
        memset(q->G, 0, sizeof(double) * (size_t)nw * (size_t)nw);
        for (int k = 0; k < q->ncat; k++) {
            cnm_t *w = q->cat[k];
            for (int i = 0; i < w->nw; i++) {
                int a = w->m0 + i;
                q->kind[a] = w->kind[i];
                q->c[a] = w->c[i];
                q->mcw[a] = w->kind[i] >= 0 ? &w->mc[w->kind[i]] : NULL;
                q->sysw[a] = w->cs->s;
                for (int j = 0; j < w->nw; j++) q->G[(size_t)a * nw + w->m0 + j] = w->G[i * w->nw + j];
            }
        }
        ole_lowrank_sys ls = { .s = s0, .h = q->h, .t1 = t1, .nw = nw, .kind = q->kind, .G = q->G, .c = q->c,
                               .z0 = z0, .zd0 = z0 + P, .fzd0 = f0z + P, .zr = q->zr, .mc = NULL, .mcw = q->mcw, .sysw = q->sysw,
                               .S = q->S, .X = q->X, .piv = q->piv };
        q->solves++;
        if (ole_lowrank_solve(&ls)) return OLE_ENUM;
        double fc[OLE_MAX_PANTO] = { 0 };
        int same = 1;
        for (int k = 0; k < q->ncat; k++) {
            cnm_t *w = q->cat[k];
            finish(w, q->X + w->m0, q->X + nw);
            same &= check(w, t1, fc);
            memcpy(w->slack, w->slack_new, (size_t)w->cs->nd);
            memcpy(w->on, w->on_new, sizeof w->on);
        }
        q->checks++;
        for (int k = 0; k < q->ncat; k++) {   /* the pantograph rows of f1 under the sum of the contact forces */
            cnm_t *w = q->cat[k];
            int nx = w->cs->nx;
            for (int p = 0; p < np; p++)
                ole_system_pantograph_rhs(w->cs->s, p, t1, fc[p], w->y1 + 2 * nx, w->y1 + 2 * nx + P, w->f1 + 2 * nx, w->f1 + 2 * nx + P);
        }
        if (same) { *cycled = 0; break; }
    }
    return OLE_OK;
}

/* the members' arrays for the catenaries now in the stepper */
static int set_size(ole_cnm *q)
{
    int cap = 0, P = q->ncat ? q->cat[0]->cs->P : 0;
    for (int k = 0; k < q->ncat; k++) cap += q->cat[k]->cap;
    if (cap <= q->cap && q->kind) return OLE_OK;
    size_t c = (size_t)cap + 1, n = c + 2 * (size_t)P;
    free(q->kind); free(q->c); free(q->G); free(q->S); free(q->X); free(q->piv); free(q->mcw); free(q->sysw);
    q->kind = malloc(sizeof(int) * c); q->c = malloc(sizeof(double) * c); q->G = malloc(sizeof(double) * c * c);
    q->S = malloc(sizeof(double) * n * n); q->X = malloc(sizeof(double) * n); q->piv = malloc(sizeof(int) * n);
    q->mcw = malloc(sizeof *q->mcw * c); q->sysw = malloc(sizeof *q->sysw * c);
    q->cap = cap;
    return q->kind && q->c && q->G && q->S && q->X && q->piv && q->mcw && q->sysw ? OLE_OK : OLE_ENUM;
}

/* the spans in motion at the start: those under the pantographs, and every span the initial accelerations reach */
static void start_active(cnm_t *w, double *f0)
{
    ole_csys *cs = w->cs;
    for (int p = 0; p < cs->np; p++) {
        ole_cgeom g;
        ole_csys_contact_geom(cs, p, 0.0, &g);
        w->active[g.span] = 1;
    }
    const double *a0 = f0 + cs->nx;
    for (int s = 0; s < cs->c.n_spans; s++) {
        const ole_cms_span *sp = &cs->c.sp[s];
        for (int i = sp->lo; i < sp->hi && !w->active[s]; i++) w->active[s] = fabs(a0[i]) * w->h4 > CNM_REST_M;
        if (!w->active[s]) memset(f0 + cs->nx + sp->eo, 0, sizeof(double) * (size_t)cs->c.cl[sp->cls].k);
    }
}

/* the initial rates of every catenary (y0 given: at rest, the pantographs' state), its event functions g0 and
 * the assumed active set; the pantographs' rows under the sum of the contact forces */
static int set_start(ole_cnm *q, double t)
{
    double fc[OLE_MAX_PANTO] = { 0 };
    for (int k = 0; k < q->ncat; k++) {
        cnm_t *w = q->cat[k];
        ole_csys *cs = w->cs;
        ole_csys_rhs(cs, &w->fm, t, w->y0, w->f0);
        start_active(w, w->f0);
        ole_csys_roots(cs, t, w->y0, w->g0);
        memcpy(w->slack, cs->act, (size_t)cs->nd);
        for (int p = 0; p < cs->np; p++) {
            w->on[p] = cs->act[cs->nd + p];
            ole_cgeom g;
            ole_mcontact mc;
            ole_csys_contact_at(cs, p, t, w->y0, &g, &mc);
            fc[p] += mc.c.force_N;
        }
    }
    for (int k = 0; k < q->ncat && q->ncat > 1; k++) {
        cnm_t *w = q->cat[k];
        int nx = w->cs->nx, P = w->cs->P;
        for (int p = 0; p < w->cs->np; p++)
            ole_system_pantograph_rhs(w->cs->s, p, t, fc[p], w->y0 + 2 * nx, w->y0 + 2 * nx + P, w->f0 + 2 * nx, w->f0 + 2 * nx + P);
    }
    q->started = 1;
    return OLE_OK;
}

/* ---- a model's run: one catenary, the shared time loop's arrays */

static int start(void *ctx, double *y0, double *f0, double *g0)
{
    ole_cnm *q = ctx;
    cnm_t *w = q->cat[0];
    w->y0 = y0; w->f0 = f0; w->g0 = g0;
    return set_start(q, 0.0);
}

static int step(void *ctx, double t1, const double *y0, const double *f0, double *y1, double *f1, double *g1, int *cycled)
{
    ole_cnm *q = ctx;
    cnm_t *w = q->cat[0];
    w->y0 = (double *)y0; w->f0 = (double *)f0; w->y1 = y1; w->f1 = f1; w->g1 = g1;
    return set_step(q, t1, cycled);
}

static void rhs(void *ctx, double t, const double *y, double *f) { cnm_t *w = ((ole_cnm *)ctx)->cat[0]; ole_csys_rhs(w->cs, &w->fm, t, y, f); }

static int sample(void *ctx, ole_results *r, size_t k, double t, const double *y, char *err, size_t errlen)
{
    return ole_csys_sample(((ole_cnm *)ctx)->cat[0]->cs, r, k, t, y, err, errlen);
}

static int flush(void *ctx, ole_results *r, char *err, size_t errlen)
{
    (void)err; (void)errlen;
    ole_csys_flush(((ole_cnm *)ctx)->cat[0]->cs, r);
    return OLE_OK;
}

static const double *contact_state(void *ctx, double t, const double *y)
{
    return ole_csys_contact_state(((ole_cnm *)ctx)->cat[0]->cs, t, y);
}

int ole_csys_newmark(ole_csys *cs, const ole_run_opts *o, ole_results *r, char *err, size_t errlen)
{
    ole_cnm *q = NULL;
    int rc = ole_cnm_create(&q, o, err, errlen);
    if (!rc) rc = ole_cnm_add(q, cs, NULL, 0, err, errlen);
    ole_rnm rn = { .ctx = q, .name = "component-mode Newmark", .s = cs->s, .ny = cs->ny, .zoff = 2 * cs->nx, .start = start,
                   .step = step, .rhs = rhs, .sample = sample, .flush = flush, .contact_state = contact_state };
    if (!rc) rc = ole_rnm_run(&rn, o, r, q->h, err, errlen);
    if (q) {
        r->res_evals += q->checks;
        r->jac_evals = r->factorizations = q->solves;
    }
    ole_cnm_free(q);
    return rc;
}

/* ---- the stepper's interface (a route's sections: reduced_newmark.h) */

int ole_cnm_create(ole_cnm **out, const ole_run_opts *o, char *err, size_t errlen)
{
    *out = NULL;
    if (o->hht_alpha != 0.0) {
        snprintf(err, errlen, "component-mode Newmark: HHT alpha is not available with --reduction cms (use 0)");
        return OLE_EINPUT;
    }
    ole_cnm *q = calloc(1, sizeof *q);
    if (!q) { snprintf(err, errlen, "component-mode Newmark: out of memory"); return OLE_ENUM; }
    q->h = o->newmark_dt_s > 0 ? o->newmark_dt_s : CNM_DT_S;
    *out = q;
    return OLE_OK;
}

void ole_cnm_free(ole_cnm *q)
{
    if (!q) return;
    for (int k = 0; k < q->ncat; k++) cnm_free(q->cat[k]);
    free(q->kind); free(q->c); free(q->G); free(q->S); free(q->X); free(q->piv); free(q->mcw); free(q->sysw);
    free(q);
}

int ole_cnm_add(ole_cnm *q, ole_csys *cs, void *owner, int own, char *err, size_t errlen)
{
    if (q->ncat == CNM_MAXCAT) { snprintf(err, errlen, "component-mode Newmark: more than %d catenaries at once", CNM_MAXCAT); return OLE_EINPUT; }
    cnm_t *w = cnm_alloc(cs, q->h, own);
    if (!w) {
        snprintf(err, errlen, "component-mode Newmark: out of memory, or the interface's effective stiffness is not positive definite");
        return OLE_ENUM;
    }
    w->owner = owner;
    q->cat[q->ncat++] = w;
    if (set_size(q)) { snprintf(err, errlen, "component-mode Newmark: out of memory"); return OLE_ENUM; }
    if (q->ncat > 1 && own) {   /* the pantographs' state as the others have it */
        const cnm_t *o = q->cat[0];
        int P = cs->P;
        memcpy(w->y0 + 2 * cs->nx, o->y0 + 2 * o->cs->nx, sizeof(double) * 2 * (size_t)P);
        memcpy(w->f0 + 2 * cs->nx, o->f0 + 2 * o->cs->nx, sizeof(double) * 2 * (size_t)P);
    }
    if (q->started && own) {   /* joins during the run: at rest, untouched (no contact yet), its active set from the rest state */
        ole_csys_roots(cs, 0.0, w->y0, w->g0);
        memcpy(w->slack, cs->act, (size_t)cs->nd);
        for (int p = 0; p < cs->np; p++) { ole_cgeom g; ole_csys_contact_geom(cs, p, 0.0, &g); w->active[g.span] = 1; }
    }
    return OLE_OK;
}

void ole_cnm_remove(ole_cnm *q, int k)
{
    cnm_free(q->cat[k]);
    for (int j = k + 1; j < q->ncat; j++) q->cat[j - 1] = q->cat[j];
    q->ncat--;
}

int ole_cnm_start(ole_cnm *q, double panto_z0_m)
{
    for (int k = 0; k < q->ncat; k++) {
        cnm_t *w = q->cat[k];
        for (int i = 0; i < w->cs->P; i++) w->y0[2 * w->cs->nx + i] = panto_z0_m;
    }
    int rc = set_start(q, 0.0);
    for (int k = 0; k < q->ncat; k++) {   /* the state "at the last step's end" is the initial one */
        cnm_t *w = q->cat[k];
        memcpy(w->y1, w->y0, sizeof(double) * (size_t)w->cs->ny);
        memcpy(w->f1, w->f0, sizeof(double) * (size_t)w->cs->ny);
        w->cs->du_src = NULL;
    }
    return rc;
}

int ole_cnm_step(ole_cnm *q, double t1, char *err, size_t errlen)
{
    int cycled;
    if (set_step(q, t1, &cycled)) {
        snprintf(err, errlen, "component-mode Newmark: singular step system at t = %.6f s", t1);
        return OLE_ENUM;
    }
    if (cycled)   /* the active set cycles (not met in the tests): the law at the last pass */
        for (int k = 0; k < q->ncat; k++) ole_csys_rhs(q->cat[k]->cs, &q->cat[k]->fm, t1, q->cat[k]->y1, q->cat[k]->f1);
    return OLE_OK;
}

int ole_cnm_count(const ole_cnm *q) { return q->ncat; }
void *ole_cnm_owner(const ole_cnm *q, int k) { return q->cat[k]->owner; }
double ole_cnm_step_s(const ole_cnm *q) { return q->h; }
void ole_cnm_counters(const ole_cnm *q, long *solves, long *checks) { *solves = q->solves; *checks = q->checks; }

void ole_cnm_events(ole_cnm *q, int k, double t0, ole_cnm_event_fn fn, void *ctx)
{
    cnm_t *w = q->cat[k];
    ole_rnm_events(w->cs->s, w->cs->ny, q->h, t0, w->y0, w->y1, w->g0, w->g1, w->yi, fn, ctx, k);
}

const double *ole_cnm_state(ole_cnm *q, int k, double th)
{
    cnm_t *w = q->cat[k];
    if (fabs(th - 1) <= 1e-9) return w->y1;
    ole_rnm_interp(w->cs->ny, th, q->h, w->y0, w->f0, w->y1, w->f1, w->yi);
    return w->yi;
}

void ole_cnm_accept(ole_cnm *q)
{
    for (int k = 0; k < q->ncat; k++) {
        cnm_t *w = q->cat[k];
        double *t;
        t = w->y0; w->y0 = w->y1; w->y1 = t;
        t = w->f0; w->f0 = w->f1; w->f1 = t;
        t = w->g0; w->g0 = w->g1; w->g1 = t;
    }
}
