/* cms_system.c: the component-mode system of cms_system.h: the rows of T the laws and the recorder
 * read (pools of class rows, evaluated span by span), the contact element's geometry and its
 * residual compliance (the span's K_II^-1 - Phi diag(1/w^2) Phi^T on the element, cms.c), the
 * product with and the solve of cK K_r + cM M_r, and the samples. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <cblas.h>
#include "base/simd.h"
#include "reduce/cms_system.h"
#include "system/record.h"
#include "model/assemble.h"
#include "model/mesh.h"

#define W OLE_MSYS_FUN_W

/* ---------------------------------------------------------------- span kernels */

static inline double hsum(ole_v4 v) { return (v[0] + v[1]) + (v[2] + v[3]); }

OLE_SIMD void ole_cms_dots(int nq, int nr, const double *const *row, const double *restrict x, double *out)
{
    int j = 0;
    for (; j + 4 <= nr; j += 4) {   /* four rows at a time: four independent sums in registers */
        const double *r0 = row[j], *r1 = row[j + 1], *r2 = row[j + 2], *r3 = row[j + 3];
        ole_v4 a0 = { 0, 0, 0, 0 }, a1 = a0, a2 = a0, a3 = a0;
        int q = 0;
        for (; q + 4 <= nq; q += 4) {
            ole_v4 X = OLE_LD(x + q);
            a0 += OLE_LD(r0 + q) * X; a1 += OLE_LD(r1 + q) * X; a2 += OLE_LD(r2 + q) * X; a3 += OLE_LD(r3 + q) * X;
        }
        double s0 = hsum(a0), s1 = hsum(a1), s2 = hsum(a2), s3 = hsum(a3);
        for (; q < nq; q++) { s0 += r0[q] * x[q]; s1 += r1[q] * x[q]; s2 += r2[q] * x[q]; s3 += r3[q] * x[q]; }
        out[j] = s0; out[j + 1] = s1; out[j + 2] = s2; out[j + 3] = s3;
    }
    for (; j < nr; j++) {
        const double *r0 = row[j];
        ole_v4 a0 = { 0, 0, 0, 0 }, a1 = a0;
        int q = 0;
        for (; q + 8 <= nq; q += 8) { a0 += OLE_LD(r0 + q) * OLE_LD(x + q); a1 += OLE_LD(r0 + q + 4) * OLE_LD(x + q + 4); }
        double s0 = hsum(a0 + a1);
        for (; q < nq; q++) s0 += r0[q] * x[q];
        out[j] = s0;
    }
}

OLE_SIMD8 void ole_cms_axpys(int nq, int nr, const double *const *row, const double *c, double *restrict y)
{
    int q = 0;
    for (; q + 8 <= nq; q += 8) {   /* (each element: y + c_0 row_0 + c_1 row_1 + ..., in that order) */
        ole_v8 acc = OLE_LD8(y + q);
        for (int j = 0; j < nr; j++) acc += c[j] * OLE_LD8(row[j] + q);
        OLE_ST8(y + q, acc);
    }
    for (; q + 4 <= nq; q += 4) {
        ole_v4 acc = OLE_LD(y + q);
        for (int j = 0; j < nr; j++) acc += c[j] * OLE_LD(row[j] + q);
        OLE_ST(y + q, acc);
    }
    for (; q < nq; q++) {
        double acc = y[q];
        for (int j = 0; j < nr; j++) acc += c[j] * row[j][q];
        y[q] = acc;
    }
}

/* span s's rows of the class matrix A (ncol x k row-major) at its boundary columns */
static void span_rows(const ole_cms *c, int s, const double *A, const double **row)
{
    const ole_cms_span *sp = &c->sp[s];
    int kk = c->cl[sp->cls].k;
    for (int j = 0; j < sp->nb; j++) row[j] = A + (size_t)sp->bcol[j] * kk;
}

/* ---------------------------------------------------------------- rows */

/* the class row summing coef[i] times T's rows at local interior DOFs loc[i]: an equal one, or a new one */
static int pool_row(ole_csys *cs, int cls, int n, const int *loc, const double *coef)
{
    ole_cpool *P = &cs->pool[cls];
    const ole_cms_class *k = &cs->c.cl[cls];
    for (int r = P->nd; r < P->n; r++)   /* the droppers' rows (while nd is 0) or the others: not both */
        if (P->kn[r] == n && !memcmp(P->kdof + (size_t)r * W, loc, sizeof(int) * (size_t)n) &&
            !memcmp(P->kcoef + (size_t)r * W, coef, sizeof(double) * (size_t)n)) return r;
    if (P->n == P->cap) {
        int cap = 2 * P->cap + 16;
        double *A = realloc(P->A, sizeof(double) * (size_t)cap * (size_t)P->w);
        if (A) P->A = A;
        int *kn = realloc(P->kn, sizeof(int) * (size_t)cap), *kdof = realloc(P->kdof, sizeof(int) * (size_t)cap * W);
        if (kn) P->kn = kn;
        if (kdof) P->kdof = kdof;
        double *kc = realloc(P->kcoef, sizeof(double) * (size_t)cap * W);
        if (kc) P->kcoef = kc;
        if (!A || !kn || !kdof || !kc) return -1;
        P->cap = cap;
    }
    double *row = P->A + (size_t)P->n * P->w;
    memset(row, 0, sizeof(double) * (size_t)P->w);
    for (int i = 0; i < n; i++) {
        const double *ph = k->phi + (size_t)loc[i] * k->k, *ps = k->psi + (size_t)loc[i] * k->ncol;
        for (int q = 0; q < k->k; q++) row[q] += coef[i] * ph[q];
        for (int b = 0; b < k->ncol; b++) row[k->k + b] += coef[i] * ps[b];
    }
    P->kn[P->n] = n;
    memcpy(P->kdof + (size_t)P->n * W, loc, sizeof(int) * (size_t)n);
    memcpy(P->kcoef + (size_t)P->n * W, coef, sizeof(double) * (size_t)n);
    return P->n++;
}

/* the functional sum_i coef[i] u[dof[i]] (dof -1: nothing) as a row of T */
static int make_row(ole_csys *cs, int nc, const int *dof, const double *coef, ole_crow *r)
{
    const ole_cms *c = &cs->c;
    int loc[2][W], cnt[2] = { 0, 0 };
    double cf[2][W];
    memset(r, 0, sizeof *r);
    for (int i = 0; i < nc && i < W; i++) {
        int d = dof[i], s;
        if (d < 0) continue;
        if ((s = c->dof_span[d]) < 0) { r->ix[r->ni] = c->xB[c->dof_loc[d]]; r->ic[r->ni++] = coef[i]; continue; }
        int j = 0;
        while (j < r->np && r->sp[j] != s) j++;
        if (j == r->np) { if (r->np == 2) return OLE_EINPUT; r->sp[r->np++] = s; }
        loc[j][cnt[j]] = c->dof_loc[d];
        cf[j][cnt[j]++] = coef[i];
    }
    for (int j = 0; j < r->np; j++)
        if ((r->row[j] = pool_row(cs, c->sp[r->sp[j]].cls, cnt[j], loc[j], cf[j])) < 0) return OLE_ENUM;
    return OLE_OK;
}

/* span s's rows r0 .. r1 - 1 on the class columns (xc: the span's boundary values gathered), added to y */
static void pool_cols(ole_csys *cs, int s, const double *x, int r0, int r1, double *y)
{
    const ole_cms *c = &cs->c;
    const ole_cms_span *sp = &c->sp[s];
    const ole_cms_class *k = &c->cl[sp->cls];
    const ole_cpool *P = &cs->pool[sp->cls];
    double *xc = cs->xc;
    memset(xc, 0, sizeof(double) * (size_t)k->ncol);
    for (int j = 0; j < sp->nb; j++) xc[sp->bcol[j]] += x[c->xB[sp->bif[j]]];
    for (int r = r0; r < r1; r++) {
        const double *b = P->A + (size_t)r * P->w + k->k;
        double v = 0;
        for (int col = 0; col < k->ncol; col++) v += b[col] * xc[col];
        y[r] += v;
    }
}

/* a sample's pool rows (all 2: from each pool's nd, 1: every row) of the spans in motion: one product per run
 * of consecutive spans of one class in motion, their basis coordinates the rows of a matrix (a fixed stride
 * apart in x) */
static void pool_eval_runs(ole_csys *cs, const double *x, int all)
{
    const ole_cms *c = &cs->c;
    for (int s = 0; s < c->n_spans;) {
        if (cs->active && !cs->active[s]) { s++; continue; }
        const ole_cms_span *sp = &c->sp[s];
        const ole_cpool *P = &cs->pool[sp->cls];
        int kk = c->cl[sp->cls].k, e = s + 1, stride = 0, r0 = all == 2 ? P->nd : 0;
        if (e < c->n_spans) stride = c->sp[e].eo - sp->eo;
        while (e < c->n_spans && c->sp[e].cls == sp->cls && c->sp[e].eo - c->sp[e - 1].eo == stride &&
               (!cs->active || cs->active[e])) e++;
        double *y = cs->ypool + (size_t)s * cs->maxpool + r0;
        if (P->n > r0 && kk > 0)
            cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasTrans, e - s, P->n - r0, kk, 1.0, x + sp->eo, e - s > 1 ? stride : kk,
                        P->A + (size_t)r0 * P->w, P->w, 0.0, y, cs->maxpool);
        for (int q = s; q < e && P->n > r0; q++) {
            double *yq = cs->ypool + (size_t)q * cs->maxpool;
            if (kk <= 0) memset(yq + r0, 0, sizeof(double) * (size_t)(P->n - r0));
            pool_cols(cs, q, x, r0, P->n, yq);
        }
        s = e;
    }
}

void ole_csys_pool_eval(ole_csys *cs, const double *x, int all)
{
    const ole_cms *c = &cs->c;
    if (all) { pool_eval_runs(cs, x, all); return; }   /* (the droppers' rows alone: span by span, below) */
    for (int s = 0; s < c->n_spans; s++) {
        const ole_cms_span *sp = &c->sp[s];
        const ole_cms_class *k = &c->cl[sp->cls];
        const ole_cpool *P = &cs->pool[sp->cls];
        int r0 = all == 2 ? P->nd : 0, r1 = all ? P->n : P->nd, kk = k->k;
        if (r1 <= r0 || (cs->active && !cs->active[s])) continue;   /* a span at rest: its rows stay 0 */
        double *y = cs->ypool + (size_t)s * cs->maxpool;
        if (kk > 0)   /* the rows on the basis coordinates (in place), then on the constraint columns */
            cblas_dgemv(CblasRowMajor, CblasNoTrans, r1 - r0, kk, 1.0, P->A + (size_t)r0 * P->w, P->w, x + sp->eo, 1, 0.0, y + r0, 1);
        else memset(y + r0, 0, sizeof(double) * (size_t)(r1 - r0));
        pool_cols(cs, s, x, r0, r1, y);
    }
}

double ole_crow_value(const ole_csys *cs, const ole_crow *r, const double *x)
{
    double v = 0;
    for (int j = 0; j < r->np; j++) v += cs->ypool[(size_t)r->sp[j] * cs->maxpool + r->row[j]];
    for (int i = 0; i < r->ni; i++) v += r->ic[i] * x[r->ix[i]];
    return v;
}

void ole_csys_droppers(ole_csys *cs, const double *x, int held)
{
    ole_csys_pool_eval(cs, x, 0);
    for (int d = 0; d < cs->nd; d++) cs->du[d] = ole_crow_value(cs, &cs->drow[d], x);
    cs->du_src = held ? x : NULL;
    if (held) cs->du_x[0] = NAN;   /* (no state: memcmp differs at once) */
    else memcpy(cs->du_x, x, sizeof(double) * (size_t)cs->nx);
}

/* ---------------------------------------------------------------- set-up */

void ole_csys_free(ole_csys *cs)
{
    for (int k = 0; cs->pool && k < cs->c.n_cls; k++) {
        ole_cpool *P = &cs->pool[k];
        free(P->A); free(P->kn); free(P->kdof); free(P->kcoef);
    }
    free(cs->pool); free(cs->drow); free(cs->fun_nc); free(cs->fun_dof); free(cs->fun_coef); free(cs->frow);
    free(cs->rec_dof); free(cs->rrow); free(cs->ypool); free(cs->xc); free(cs->du); free(cs->du_x); free(cs->kd);
    free(cs->rdu); free(cs->yfull); free(cs->umax); free(cs->act); free(cs->ce); free(cs->rtmp);
    free(cs->qdu); free(cs->qkd); free(cs->quc); free(cs->lfi); free(cs->ldi); free(cs->lfc);
    ole_cms_free(&cs->c);
    memset(cs, 0, sizeof *cs);
}

/* each coordinate's largest |T| over the translational DOFs: 1 for an interface displacement, 0 for
 * an interface rotation, a basis vector's largest displacement for its coordinates */
static void tolerance_scales(ole_csys *cs)
{
    const ole_cms *c = &cs->c;
    const ole_model *m = cs->m;
    for (int i = 0; i < m->n_nodes; i++) {
        int d = m->nodes[i].dof_u, s;
        if (d < 0) continue;
        if ((s = c->dof_span[d]) < 0) { cs->umax[c->xB[c->dof_loc[d]]] = 1.0; continue; }
        const ole_cms_span *sp = &c->sp[s];
        const ole_cms_class *k = &c->cl[sp->cls];
        const double *ph = k->phi + (size_t)c->dof_loc[d] * k->k;
        for (int q = 0; q < k->k; q++) cs->umax[sp->eo + q] = fmax(cs->umax[sp->eo + q], fabs(ph[q]));
    }
}

int ole_csys_init(ole_csys *cs, const ole_system *s, const ole_cms_opts *co, char *err, size_t errlen)
{
    const ole_model *m = s->m;
    memset(cs, 0, sizeof *cs);
    int rc = ole_cms_build(m, s, co, &cs->c, err, errlen);
    if (rc) return rc;
    const ole_cms *c = &cs->c;
    cs->s = s; cs->m = m; cs->nx = c->nx; cs->P = s->P; cs->np = s->np; cs->nd = s->nd; cs->n = m->n_dof;
    cs->ny = 2 * cs->nx + 2 * s->P;
    int maxcol = 0;
    for (int k = 0; k < c->n_cls; k++) {
        if (c->cl[k].k > cs->kmax) cs->kmax = c->cl[k].k;
        if (c->cl[k].ncol > maxcol) maxcol = c->cl[k].ncol;
    }
    for (int sp = 0; sp < c->n_spans; sp++)
        if (c->sp[sp].nb > OLE_CMS_NB) {
            snprintf(err, errlen, "component modes: span %d has %d interface DOFs (at most %d)", sp + 1, c->sp[sp].nb, OLE_CMS_NB);
            ole_csys_free(cs);
            return OLE_EINPUT;
        }
    cs->pool = calloc((size_t)c->n_cls + 1, sizeof *cs->pool);
    cs->drow = calloc((size_t)cs->nd + 1, sizeof *cs->drow);
    if (!cs->pool || !cs->drow) rc = OLE_ENUM;
    for (int k = 0; !rc && k < c->n_cls; k++) cs->pool[k].w = c->cl[k].k + c->cl[k].ncol;
    for (int d = 0; !rc && d < cs->nd; d++) {   /* the droppers' rows first in every pool */
        int dofs[2] = { s->d_m[d], s->d_c[d] };
        double cf[2] = { 1.0, -1.0 };
        rc = make_row(cs, 2, dofs, cf, &cs->drow[d]);
    }
    for (int k = 0; !rc && k < c->n_cls; k++) cs->pool[k].nd = cs->pool[k].n;
    if (!rc) rc = ole_recovery_functionals(m, &cs->n_fun, &cs->n_cloc, &cs->fun_nc, &cs->fun_dof, &cs->fun_coef);
    cs->frow = rc ? NULL : calloc((size_t)cs->n_fun + 1, sizeof *cs->frow);
    if (!rc && !cs->frow) rc = OLE_ENUM;
    for (int i = 0; !rc && i < cs->n_fun; i++)
        rc = make_row(cs, cs->fun_nc[i], cs->fun_dof + (size_t)W * i, cs->fun_coef + (size_t)W * i, &cs->frow[i]);
    cs->rec_dof = calloc((size_t)m->n_masts + 1, sizeof *cs->rec_dof);
    cs->rrow = calloc((size_t)m->n_masts + 1, sizeof *cs->rrow);
    if (!rc && (!cs->rec_dof || !cs->rrow)) rc = OLE_ENUM;
    for (int i = 0; !rc && i < m->n_masts; i++) {
        int dof = m->nodes[m->mast_node_c[i]].dof_u;
        double one = 1.0;
        if (dof < 0) continue;
        cs->rec_dof[cs->n_rec] = dof;
        rc = make_row(cs, 1, &dof, &one, &cs->rrow[cs->n_rec++]);
    }
    for (int k = 0; !rc && k < c->n_cls; k++) if (cs->pool[k].n > cs->maxpool) cs->maxpool = cs->pool[k].n;
    if (!rc) {
        size_t nx = (size_t)cs->nx, nd = (size_t)cs->nd + 1;
        cs->ypool = calloc((size_t)c->n_spans * (size_t)cs->maxpool + 1, sizeof(double));
        cs->xc = calloc((size_t)cs->kmax + (size_t)maxcol + 1, sizeof(double));
        cs->du = calloc(nd, sizeof(double));
        cs->du_x = malloc(sizeof(double) * (nx + 1));
        cs->kd = calloc((size_t)cs->n_fun + 1, sizeof(double));
        cs->rdu = calloc(nd, sizeof(double));
        cs->yfull = calloc(2 * (size_t)cs->n + 2 * (size_t)cs->P + 1, sizeof(double));
        cs->umax = calloc(nx + 1, sizeof(double));
        cs->act = calloc(nd + (size_t)cs->np, 1);
        cs->ce = calloc((size_t)(cs->np ? cs->np : 1) * ((size_t)cs->kmax + 1), sizeof(double));
        cs->rtmp = calloc(2 * nx + 4 * (size_t)c->nB + 1, sizeof(double));
        cs->qdu = malloc(sizeof(double) * nd * OLE_CMS_QCAP);
        cs->qkd = malloc(sizeof(double) * ((size_t)cs->n_fun + 1) * OLE_CMS_QCAP);
        cs->quc = malloc(sizeof(double) * ((size_t)m->n_masts + 1) * OLE_CMS_QCAP);
        size_t nlf = (size_t)W * (size_t)cs->n_fun + 1, np1 = (size_t)cs->np + 1;
        cs->lfi = malloc(sizeof(int) * nlf * np1);
        cs->lfc = malloc(sizeof(double) * nlf * np1);
        cs->ldi = malloc(sizeof(int) * nd * np1);
        for (int p = 0; p < OLE_MAX_PANTO; p++) cs->lkey[p][0] = cs->lkey[p][1] = -2;   /* (no DOF: none listed) */
        if (!cs->lfi || !cs->lfc || !cs->ldi) rc = OLE_ENUM;
        else if (!cs->ypool || !cs->xc || !cs->du || !cs->du_x || !cs->kd || !cs->rdu || !cs->yfull || !cs->umax || !cs->act || !cs->ce ||
            !cs->rtmp || !cs->qdu || !cs->qkd || !cs->quc)
            rc = OLE_ENUM;
        else {
            for (size_t i = 0; i < nx; i++) cs->du_x[i] = NAN;   /* du is not B x of any state yet */
            tolerance_scales(cs);
        }
    }
    if (rc) {
        snprintf(err, errlen, rc == OLE_EINPUT ? "component modes: a recorded quantity reads more than two spans"
                                               : "component modes: out of memory");
        ole_csys_free(cs);
    }
    return rc;
}

/* ---------------------------------------------------------------- local vectors, the contact */

double ole_clvec_dot(const ole_csys *cs, const ole_clvec *v, const double *x)
{
    const ole_cms *c = &cs->c;
    const ole_cms_span *sp = &c->sp[v->span];
    double r = ole_msys_dot(c->cl[sp->cls].k, v->e, x + sp->eo);
    for (int j = 0; j < sp->nb; j++) r += v->b[j] * x[c->xB[sp->bif[j]]];
    return r;
}

void ole_clvec_axpy(const ole_csys *cs, double a, const ole_clvec *v, double *x)
{
    const ole_cms *c = &cs->c;
    const ole_cms_span *sp = &c->sp[v->span];
    int kk = c->cl[sp->cls].k;
    double *xe = x + sp->eo;
    for (int q = 0; q < kk; q++) xe[q] += a * v->e[q];
    for (int j = 0; j < sp->nb; j++) x[c->xB[sp->bif[j]]] += a * v->b[j];
}

void ole_csys_dropper_vec(const ole_csys *cs, int d, ole_clvec *v, double *e)
{
    const ole_cms *c = &cs->c;
    const ole_crow *r = &cs->drow[d];
    int s = r->np ? r->sp[0] : 0;
    if (!r->np) {   /* both ends on the interface: the span whose segment holds them */
        while (s + 1 < c->n_spans && c->sp[s].hi <= r->ix[0]) s++;
    }
    const ole_cms_span *sp = &c->sp[s];
    const ole_cms_class *k = &c->cl[sp->cls];
    v->span = s;
    if (r->np) {
        const double *row = cs->pool[sp->cls].A + (size_t)r->row[0] * cs->pool[sp->cls].w;
        v->e = row;
        for (int j = 0; j < sp->nb; j++) v->b[j] = row[k->k + sp->bcol[j]];
    } else {
        memset(e, 0, sizeof(double) * (size_t)k->k);
        v->e = e;
        memset(v->b, 0, sizeof v->b);
    }
    for (int i = 0; i < r->ni; i++)
        for (int j = 0; j < sp->nb; j++) if (c->xB[sp->bif[j]] == r->ix[i]) v->b[j] += r->ic[i];
}

/* the span of contact-wire element e (nodes e, e + 1) */
static int element_span(const ole_csys *cs, int e)
{
    const ole_model *m = cs->m;
    int lo = 0, hi = m->n_masts - 1;
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (m->mast_node_c[mid] <= e) lo = mid; else hi = mid;
    }
    return lo < cs->c.n_spans ? lo : cs->c.n_spans - 1;
}

void ole_csys_contact_geom(ole_csys *cs, int p, double t, ole_cgeom *cg)
{
    const ole_system *s = cs->s;
    const ole_model *m = cs->m;
    const ole_cms *c = &cs->c;
    ole_mgeom *g = &cg->g;
    int i, j;
    ole_contact ct;   /* the law's own element, shape values and free DOFs (-1: fixed or off the line) */
    if (!ole_system_contact_where(s, p, t, &ct, &i, &j)) {   /* no wire here: the element's rows are never read */
        double x = ct.x_m < 0 ? 0 : (ct.x_m > s->line_m ? s->line_m : ct.x_m);
        ole_contact_element(m, x, &i, &j, ct.N);
    }
    int sp = element_span(cs, i);
    const ole_cms_span *spn = &c->sp[sp];
    g->elem = i;
    g->dof[0] = m->nodes[i].dof_u; g->dof[1] = m->nodes[i].dof_r;
    g->dof[2] = m->nodes[j].dof_u; g->dof[3] = m->nodes[j].dof_r;
    cg->span = sp;
    for (int k = 0; k < 4; k++) {
        int d = g->dof[k];
        g->w[k] = ct.dof[k] >= 0 ? ct.N[k] : 0.0;
        g->row[k] = NULL;
        cg->loc[k] = cg->xi[k] = -1;
        if (d < 0) continue;
        if (c->dof_span[d] == sp) cg->loc[k] = c->dof_loc[d];
        else if (c->dof_span[d] < 0) cg->xi[k] = c->xB[c->dof_loc[d]];
    }
    g->rf = c->resflex && ct.on_line && !s->moving_force && g->w[0] + g->w[2] >= 1e-9;
    g->wFw = g->a2w = 0;
    if (g->rf) {
        const ole_cms_class *k = &c->cl[spn->cls];
        const double *R = k->Rel + (size_t)16 * (size_t)(i - spn->el0);
        for (int a = 0; a < 4; a++) for (int b = 0; b < 4; b++) g->wFw += g->w[a] * R[4 * a + b] * g->w[b];
    }
}

/* u at DOF k of the element from x */
static double element_u(const ole_csys *cs, const ole_cgeom *g, int k, const double *x)
{
    if (g->xi[k] >= 0) return x[g->xi[k]];
    if (g->loc[k] < 0) return 0.0;
    const ole_cms *c = &cs->c;
    const ole_cms_span *sp = &c->sp[g->span];
    const ole_cms_class *kl = &c->cl[sp->cls];
    const double *ps = kl->psi + (size_t)g->loc[k] * kl->ncol;
    double v = ole_msys_dot(kl->k, kl->phi + (size_t)g->loc[k] * kl->k, x + sp->eo);
    for (int j = 0; j < sp->nb; j++) v += ps[sp->bcol[j]] * x[c->xB[sp->bif[j]]];
    return v;
}

void ole_csys_contact_u(const ole_csys *cs, const ole_cgeom *g, const double *x, double u[4])
{
    for (int k = 0; k < 4; k++) u[k] = element_u(cs, g, k, x);
}

void ole_csys_contact_vec(ole_csys *cs, int p, const ole_cgeom *g, ole_clvec *v)
{
    const ole_cms *c = &cs->c;
    const ole_cms_span *sp = &c->sp[g->span];
    const ole_cms_class *k = &c->cl[sp->cls];
    double *e = cs->ce + (size_t)p * (size_t)(cs->kmax + 1);
    v->span = g->span;
    v->e = e;
    memset(e, 0, sizeof(double) * (size_t)k->k);
    memset(v->b, 0, sizeof v->b);
    for (int a = 0; a < 4; a++) {
        double wa = g->g.w[a];
        if (wa == 0.0) continue;
        if (g->loc[a] >= 0) {
            const double *ph = k->phi + (size_t)g->loc[a] * k->k, *ps = k->psi + (size_t)g->loc[a] * k->ncol;
            for (int q = 0; q < k->k; q++) e[q] += wa * ph[q];
            for (int j = 0; j < sp->nb; j++) v->b[j] += wa * ps[sp->bcol[j]];
        } else if (g->xi[a] >= 0)
            for (int j = 0; j < sp->nb; j++) if (c->xB[sp->bif[j]] == g->xi[a]) v->b[j] += wa;
    }
}

void ole_csys_contact_eval(ole_csys *cs, int p, double t, const ole_cgeom *g, const double u[4], const double *zs,
                           ole_mcontact *mc)
{
    ole_reduced_contact_law(cs->s, cs->yfull, p, t, &g->g, u, zs, mc);
}

void ole_csys_contact_at(ole_csys *cs, int p, double t, const double *y, ole_cgeom *g, ole_mcontact *mc)
{
    double u[4];
    ole_csys_contact_geom(cs, p, t, g);
    ole_csys_contact_u(cs, g, y, u);
    ole_csys_contact_eval(cs, p, t, g, u, y + 2 * cs->nx, mc);
}

/* ---------------------------------------------------------------- the equations */

void ole_csys_km(const ole_csys *cs, const double *a, const double *b, double *y, double *sb)
{
    const ole_cms *c = &cs->c;
    int nB = c->nB;
    double *ab = sb, *bb = sb + nB, *yb = sb + 2 * nB, *tb = sb + 3 * nB;
    for (int i = 0; i < nB; i++) { ab[i] = a[c->xB[i]]; bb[i] = b[c->xB[i]]; }
    ole_csc_mul(&c->KB, ab, yb);
    for (int s = 0; s < c->n_spans; s++) {
        const ole_cms_span *sp = &c->sp[s];
        const ole_cms_class *k = &c->cl[sp->cls];
        const double *row[OLE_CMS_NB], *ae = a + sp->eo, *be = b + sp->eo, *w2 = k->w2;
        double cb[OLE_CMS_NB], gt[OLE_CMS_NB], *ye = y + sp->eo;
        for (int q = 0; q < k->k; q++) ye[q] = w2[q] * ae[q] + be[q];
        span_rows(c, s, k->G, row);
        for (int j = 0; j < sp->nb; j++) cb[j] = bb[sp->bif[j]];
        ole_cms_axpys(k->k, sp->nb, row, cb, ye);      /* + G b_B */
        ole_cms_dots(k->k, sp->nb, row, be, gt);       /* G^T b_eta onto the interface */
        for (int j = 0; j < sp->nb; j++) yb[sp->bif[j]] += gt[j];
    }
    ole_csc_mul(&c->MB, bb, tb);
    for (int i = 0; i < nB; i++) y[c->xB[i]] = yb[i] + tb[i];
}

int ole_cfac_setup(const ole_csys *cs, ole_cfac *f, double cK, double cM)
{
    const ole_cms *c = &cs->c;
    int nc = c->n_cls;
    if (!f->Dinv) {
        const ole_csc *KB = &c->KB;
        size_t nsp = 0;
        for (int s = 0; s < c->n_spans; s++) nsp += (size_t)c->sp[s].nb * (size_t)c->sp[s].nb;
        f->Dinv = calloc((size_t)nc + 1, sizeof(double *));
        f->GD = calloc((size_t)nc + 1, sizeof(double *));
        f->H = calloc((size_t)nc + 1, sizeof(double *));
        f->spos = malloc(sizeof(int64_t) * (nsp + 1));
        f->map = malloc(sizeof(int64_t) * (size_t)(KB->nnz + 1));
        f->sval = malloc(sizeof(double) * (size_t)(KB->nnz + 1));
        f->rb = malloc(sizeof(double) * (size_t)(c->nB + 1));
        if (!f->Dinv || !f->GD || !f->H || !f->spos || !f->map || !f->sval || !f->rb || ole_band_init(&f->band, KB) ||
            ole_band_map(&f->band, KB, f->map)) return OLE_ENUM;
        f->Sd = calloc(ole_band_dsize(&f->band), sizeof(double));
        f->L = calloc(ole_band_lsize(&f->band), sizeof(double));
        if (!f->Sd || !f->L) return OLE_ENUM;
        for (int k = 0; k < nc; k++) {
            const ole_cms_class *kl = &c->cl[k];
            f->Dinv[k] = malloc(sizeof(double) * (size_t)(kl->k + 1));
            f->GD[k] = malloc(sizeof(double) * ((size_t)kl->ncol * (size_t)kl->k + 1));
            f->H[k] = malloc(sizeof(double) * ((size_t)kl->ncol * (size_t)kl->ncol + 1));
            if (!f->Dinv[k] || !f->GD[k] || !f->H[k]) return OLE_ENUM;
        }
        size_t q = 0;
        for (int s = 0; s < c->n_spans; s++) {
            const ole_cms_span *sp = &c->sp[s];
            for (int a = 0; a < sp->nb; a++)
                for (int b = 0; b < sp->nb; b++) {
                    int64_t col = sp->bif[b], row = sp->bif[a], pos = -1;
                    for (int64_t p = KB->colptr[col]; p < KB->colptr[col + 1]; p++) if (KB->rowind[p] == row) pos = p;
                    f->spos[q++] = pos;
                }
        }
    }
    f->cK = cK;
    f->cM = cM;
    for (int k = 0; k < nc; k++) {
        const ole_cms_class *kl = &c->cl[k];
        int kk = kl->k, ncl = kl->ncol;
        for (int q = 0; q < kk; q++) f->Dinv[k][q] = 1.0 / (cK * kl->w2[q] + cM);
        for (int b = 0; b < ncl; b++)
            for (int q = 0; q < kk; q++) f->GD[k][(size_t)b * kk + q] = kl->G[(size_t)b * kk + q] * f->Dinv[k][q];
        for (int a = 0; a < ncl; a++)
            for (int b = 0; b < ncl; b++)
                f->H[k][(size_t)a * ncl + b] = ole_msys_dot(kk, kl->G + (size_t)a * kk, f->GD[k] + (size_t)b * kk);
    }
    for (int64_t p = 0; p < c->KB.nnz; p++) f->sval[p] = cK * c->KB.val[p] + cM * c->MB.val[p];
    size_t q = 0;
    for (int s = 0; s < c->n_spans; s++) {
        const ole_cms_span *sp = &c->sp[s];
        const ole_cms_class *kl = &c->cl[sp->cls];
        for (int a = 0; a < sp->nb; a++)
            for (int b = 0; b < sp->nb; b++, q++)
                f->sval[f->spos[q]] -= cM * cM * f->H[sp->cls][(size_t)sp->bcol[a] * kl->ncol + sp->bcol[b]];
    }
    memset(f->Sd, 0, sizeof(double) * ole_band_dsize(&f->band));
    ole_band_gather(&f->band, &c->KB, f->map, f->sval, f->Sd);
    return ole_band_factor(&f->band, f->Sd, f->L, 0) ? OLE_ENUM : OLE_OK;
}

void ole_cfac_free(const ole_csys *cs, ole_cfac *f)
{
    for (int k = 0; k < cs->c.n_cls; k++) {
        if (f->Dinv) free(f->Dinv[k]);
        if (f->GD) free(f->GD[k]);
        if (f->H) free(f->H[k]);
    }
    free(f->Dinv); free(f->GD); free(f->H); free(f->spos); free(f->map); free(f->sval); free(f->Sd); free(f->L); free(f->rb);
    memset(f, 0, sizeof *f);
}

void ole_cfac_solve(const ole_csys *cs, const ole_cfac *f, double *x)
{
    const ole_cms *c = &cs->c;
    double *rb = f->rb, cM = f->cM;
    for (int i = 0; i < c->nB; i++) rb[i] = x[c->xB[i]];
    for (int s = 0; s < c->n_spans; s++) {   /* b_B - cM GD^T b_eta */
        const ole_cms_span *sp = &c->sp[s];
        const double *row[OLE_CMS_NB];
        double d[OLE_CMS_NB];
        span_rows(c, s, f->GD[sp->cls], row);
        ole_cms_dots(c->cl[sp->cls].k, sp->nb, row, x + sp->eo, d);
        for (int j = 0; j < sp->nb; j++) rb[sp->bif[j]] -= cM * d[j];
    }
    ole_band_solve(&f->band, f->L, rb);
    for (int i = 0; i < c->nB; i++) x[c->xB[i]] = rb[i];
    for (int s = 0; s < c->n_spans; s++) {   /* D^-1 b_eta - cM GD x_B */
        const ole_cms_span *sp = &c->sp[s];
        int kk = c->cl[sp->cls].k;
        const double *row[OLE_CMS_NB], *di = f->Dinv[sp->cls];
        double cb[OLE_CMS_NB], *xe = x + sp->eo;
        for (int q = 0; q < kk; q++) xe[q] *= di[q];
        span_rows(c, s, f->GD[sp->cls], row);
        for (int j = 0; j < sp->nb; j++) cb[j] = -cM * rb[sp->bif[j]];
        ole_cms_axpys(kk, sp->nb, row, cb, xe);
    }
}

void ole_cfac_vhat(const ole_csys *cs, const ole_cfac *f, const ole_clvec *v, double *vhat)
{
    const ole_cms_span *sp = &cs->c.sp[v->span];
    int kk = cs->c.cl[sp->cls].k;
    for (int j = 0; j < sp->nb; j++)
        vhat[j] = v->b[j] - f->cM * ole_msys_dot(kk, f->GD[sp->cls] + (size_t)sp->bcol[j] * kk, v->e);
}

void ole_cfac_gram(const ole_csys *cs, const ole_cfac *f, int nw, const ole_clvec *wv, const double *vh, double *G, double *z)
{
    const ole_cms *c = &cs->c;
    for (int j = 0; j < nw; j++) {
        const ole_cms_span *sj = &c->sp[wv[j].span];
        memset(z, 0, sizeof(double) * (size_t)c->nB);
        for (int l = 0; l < sj->nb; l++) z[sj->bif[l]] += vh[(size_t)j * OLE_CMS_NB + l];
        ole_band_solve(&f->band, f->L, z);
        for (int i = 0; i < nw; i++) {
            const ole_cms_span *si = &c->sp[wv[i].span];
            double g = 0;
            for (int l = 0; l < si->nb; l++) g += vh[(size_t)i * OLE_CMS_NB + l] * z[si->bif[l]];
            if (wv[i].span == wv[j].span) {
                const double *di = f->Dinv[si->cls], *ei = wv[i].e, *ej = wv[j].e;
                for (int q = 0; q < c->cl[si->cls].k; q++) g += ei[q] * di[q] * ej[q];
            }
            G[i * nw + j] = g;
        }
    }
}

/* the droppers' tension-only corrections and the contacts' forces on the right-hand side rv (nx),
 * each pantograph's force into fc; the active set into act */
void ole_csys_line_forces(ole_csys *cs, double t, const double *y, double *rv, double *fc)
{
    const ole_system *s = cs->s;
    const double *x = y;
    double e[1];
    ole_csys_droppers(cs, x, 0);
    for (int d = 0; d < cs->nd; d++) {
        double du = cs->du[d], flin = s->d_flin0[d] + s->d_k[d] * du;
        double corr = (fmax(flin, 0.0) - fmax(s->d_flin0[d], 0.0)) - s->d_k[d] * du;
        cs->act[d] = !(flin > 0);
        if (corr == 0.0) continue;
        ole_clvec v;
        double *ez = cs->kmax > 0 ? cs->xc : e;
        ole_csys_dropper_vec(cs, d, &v, ez);
        ole_clvec_axpy(cs, -corr, &v, rv);
    }
    for (int p = 0; p < cs->np; p++) {
        ole_cgeom g;
        ole_mcontact mc;
        ole_csys_contact_at(cs, p, t, x, &g, &mc);
        fc[p] = mc.c.force_N;
        cs->act[cs->nd + p] = !s->moving_force && mc.c.force_N > 0;
        if (mc.c.force_N == 0.0) continue;
        ole_clvec v;
        ole_csys_contact_vec(cs, p, &g, &v);
        ole_clvec_axpy(cs, mc.c.force_N, &v, rv);
    }
}

void ole_csys_rhs(ole_csys *cs, const ole_cfac *fm, double t, const double *y, double *f)
{
    const ole_system *s = cs->s;
    int nx = cs->nx, P = cs->P;
    const double *x = y, *v = y + nx;
    double *a = f + nx, fc[OLE_MAX_PANTO];
    double *q = cs->rtmp, *p = cs->rtmp + nx, *sb = cs->rtmp + 2 * nx;
    for (int i = 0; i < nx; i++) { f[i] = v[i]; q[i] = x[i] + s->ray_b * v[i]; p[i] = s->ray_a * v[i]; }
    ole_csys_km(cs, q, p, a, sb);                    /* K (x + beta v) + alpha M v */
    for (int i = 0; i < nx; i++) a[i] = -a[i];
    ole_csys_line_forces(cs, t, y, a, fc);
    ole_cfac_solve(cs, fm, a);
    for (int p = 0; p < cs->np; p++) ole_system_pantograph_rhs(s, p, t, fc[p], y + 2 * nx, y + 2 * nx + P, f + 2 * nx, f + 2 * nx + P);
}

void ole_csys_roots(ole_csys *cs, double t, const double *y, double *g)
{
    const ole_system *s = cs->s;
    ole_csys_droppers(cs, y, 0);
    for (int d = 0; d < cs->nd; d++) g[d] = s->d_flin0[d] + s->d_k[d] * cs->du[d];
    for (int p = 0; p < cs->np; p++) {
        ole_cgeom cg;
        ole_mcontact mc;
        ole_csys_contact_at(cs, p, t, y, &cg, &mc);
        g[cs->nd + p] = s->moving_force ? 1.0 : mc.c.pen_m;
    }
}

/* the scratch state's contact elements (and their residual flexibility's uplift, into mc) */
static void contacts_into_yfull(ole_csys *cs, double t, const double *y, ole_mcontact *mc)
{
    for (int p = 0; p < cs->np; p++) {
        ole_cgeom g;
        ole_csys_contact_at(cs, p, t, y, &g, &mc[p]);
    }
    memcpy(cs->yfull + 2 * cs->n, y + 2 * cs->nx, sizeof(double) * 2 * (size_t)cs->P);
}

const double *ole_csys_contact_state(ole_csys *cs, double t, const double *y)
{
    ole_mcontact mc[OLE_MAX_PANTO];
    contacts_into_yfull(cs, t, y, mc);
    return cs->yfull;
}

/* ole_recovery_lift of pantograph p's contact c on kd and rdu: the same sums, in the same order, over the
 * functionals and droppers listed for its element's DOFs (listed again when they change) */
static void recovery_lift(ole_csys *cs, int p, const ole_mcontact *c)
{
    const int *ld = c->lift_dof;
    size_t nlf = (size_t)W * (size_t)cs->n_fun + 1;
    int *fi = cs->lfi + (size_t)p * nlf, *di = cs->ldi + (size_t)p * ((size_t)cs->nd + 1);
    double *fc = cs->lfc + (size_t)p * nlf;
    if (ld[0] != cs->lkey[p][0] || ld[1] != cs->lkey[p][1]) {
        int nf = 0, nd = 0;
        for (int i = 2 * cs->m->n_masts; i < cs->n_fun; i++)
            for (int k = 0; k < cs->fun_nc[i]; k++) {
                int d = cs->fun_dof[W * i + k];
                if (d == ld[0] || d == ld[1]) { fi[nf] = i; fc[nf++] = cs->fun_coef[W * i + k]; }
            }
        for (int d = 0; d < cs->nd; d++) {
            int dc = cs->s->d_c[d];
            if (dc >= 0 && (dc == ld[0] || dc == ld[1])) di[nd++] = d;
        }
        cs->lkey[p][0] = ld[0]; cs->lkey[p][1] = ld[1]; cs->lnf[p] = nf; cs->lnd[p] = nd;
    }
    for (int j = 0; j < cs->lnf[p]; j++) cs->kd[fi[j]] += fc[j] * c->lift;
    for (int j = 0; j < cs->lnd[p]; j++) cs->rdu[di[j]] -= c->lift;
}

int ole_csys_sample(ole_csys *cs, ole_results *r, size_t k, double t, const double *y, char *err, size_t errlen)
{
    int nm = cs->m->n_masts;
    /* at the state of the last dropper product (a Newmark step's end): its elongations, the other rows only */
    int hit = (cs->du_src && y == cs->du_src) || !memcmp(cs->du_x, y, sizeof(double) * (size_t)cs->nx);
    ole_csys_pool_eval(cs, y, hit ? 2 : 1);
    for (int d = 0; d < cs->nd; d++) cs->rdu[d] = hit ? cs->du[d] : ole_crow_value(cs, &cs->drow[d], y);
    for (int i = 0; i < cs->n_fun; i++) cs->kd[i] = ole_crow_value(cs, &cs->frow[i], y);
    for (int i = 0; i < cs->n_rec; i++)   /* the DOF rows first: a contact element's then sees its own value */
        cs->yfull[cs->rec_dof[i]] = ole_crow_value(cs, &cs->rrow[i], y);
    ole_mcontact mc[OLE_MAX_PANTO];
    contacts_into_yfull(cs, t, y, mc);
    for (int p = 0; p < cs->np; p++)
        if (mc[p].lift != 0.0) recovery_lift(cs, p, &mc[p]);
    if (cs->nq && cs->qk0 + (size_t)cs->nq != k) ole_csys_flush(cs, r);   /* (samples come in order) */
    int rc = ole_record_sample_contacts(cs->s, r, k, t, cs->yfull, err, errlen);
    if (rc) return rc;
    int j = cs->nq++;
    if (!j) cs->qk0 = k;
    for (int d = 0; d < cs->nd; d++) cs->qdu[(size_t)d * OLE_CMS_QCAP + j] = cs->rdu[d];
    for (int i = 0; i < cs->n_fun; i++) cs->qkd[(size_t)i * OLE_CMS_QCAP + j] = cs->kd[i];
    for (int i = 0; i < nm; i++) {
        int dof = cs->m->nodes[cs->m->mast_node_c[i]].dof_u;
        cs->quc[(size_t)i * OLE_CMS_QCAP + j] = dof >= 0 ? cs->yfull[dof] : 0.0;
    }
    if (cs->nq == OLE_CMS_QCAP) ole_csys_flush(cs, r);
    return OLE_OK;
}

void ole_csys_flush(ole_csys *cs, ole_results *r)
{
    if (!cs->nq) return;
    size_t nm = (size_t)cs->m->n_masts, L = OLE_CMS_QCAP;   /* the functionals: supports, messenger, contact wire, stitch wires */
    const ole_line_block b = { .nq = cs->nq, .ld = OLE_CMS_QCAP, .du = cs->qdu, .sup_dyn = cs->qkd, .msg_kd = cs->qkd + nm * L,
                               .cw_kd = cs->qkd + 2 * nm * L, .xw_kd = cs->qkd + (2 * nm + (size_t)cs->n_cloc) * L, .uc = cs->quc };
    ole_record_block(cs->s, r, cs->qk0, &b);
    cs->nq = 0;
}
