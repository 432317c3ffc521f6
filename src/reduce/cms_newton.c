/* cms_newton.c: the component-mode system (cms_system.h) for IDA and CVODE: IDA's residual
 *   F_x = x' - v,  F_v = M_r v' + K_r (x + beta v) + alpha M_r v + T^T (droppers - contacts),
 *   F_z = z' - zd,  F_zd = zd' - f_zd (the pantographs, as the modal system's)
 * and the structured Newton solver of cj dF/dy' + dF/dy (IDA) or of I - gamma df/dy (CVODE, b scaled
 * by cj = 1/gamma; its rate rows are accelerations, so M_r multiplies them first).  Eliminating dv:
 *   A dx = r + sum_j sigma_j theta_j w_j,  A = (1 + cj beta) K_r + (cj^2 + cj alpha) M_r,
 *   r = b_v [M_r b_v: CVODE] + (beta K_r + (cj + alpha) M_r) b_x,   dv = cj dx - b_x,
 * with the low-rank set w_j (closed contacts: sigma = -kc, theta = a . dx - dz_head; slack droppers:
 * sigma = k_d, theta = b_d . dx) and the pantographs in one small dense system (as modal_system.c),
 * its entries G_ij = w_i . A^-1 w_j from the spans' own blocks and the interface (ole_cfac_gram).
 * A solve: two applications of A^-1 (ole_cfac_solve) and one of the matrices. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "reduce/cms_system.h"
#include "numeric/linsolve.h"

void ole_cnewton_free(ole_cnewton *q)
{
    if (q->cs) { ole_cfac_free(q->cs, &q->A); ole_cfac_free(q->cs, &q->fm); }
    free(q->kind); free(q->sig); free(q->wv); free(q->vh); free(q->G); free(q->S); free(q->rhs); free(q->piv);
    free(q->ebuf); free(q->r); free(q->t); free(q->u); free(q->sb);
    memset(q, 0, sizeof *q);
}

int ole_cnewton_init(ole_cnewton *q, ole_csys *cs, int cvode)
{
    memset(q, 0, sizeof *q);
    q->cs = cs;
    q->cvode = cvode;
    q->lin_scale = 1.0;
    q->cj = NAN;
    q->cap = cs->nd + cs->np;
    size_t cap = (size_t)q->cap + 1, n = cap + 2 * (size_t)cs->P, nx = (size_t)cs->nx + 1;
    q->kind = malloc(sizeof(int) * cap); q->sig = malloc(sizeof(double) * cap); q->wv = malloc(sizeof(ole_clvec) * cap);
    q->vh = malloc(sizeof(double) * cap * OLE_CMS_NB); q->G = malloc(sizeof(double) * cap * cap);
    q->S = malloc(sizeof(double) * n * n); q->rhs = malloc(sizeof(double) * n); q->piv = malloc(sizeof(int) * n);
    q->ebuf = calloc(cap * ((size_t)cs->kmax + 1), sizeof(double));
    q->r = malloc(sizeof(double) * nx); q->t = malloc(sizeof(double) * nx); q->u = malloc(sizeof(double) * nx);
    q->sb = malloc(sizeof(double) * 4 * ((size_t)cs->c.nB + 1));
    if (!q->kind || !q->sig || !q->wv || !q->vh || !q->G || !q->S || !q->rhs || !q->piv || !q->ebuf || !q->r || !q->t ||
        !q->u || !q->sb || ole_cfac_setup(cs, &q->fm, 0.0, 1.0)) {
        ole_cnewton_free(q);
        return OLE_ENUM;
    }
    return OLE_OK;
}

void ole_cnewton_residual(ole_cnewton *q, double t, const double *y, const double *yp, double *res)
{
    ole_csys *cs = q->cs;
    const ole_system *s = cs->s;
    int nx = cs->nx, P = cs->P;
    const double *x = y, *v = y + nx, *xp = yp, *vp = yp + nx;
    double *a = q->r, *b = q->t, fc[OLE_MAX_PANTO];
    for (int i = 0; i < nx; i++) { res[i] = xp[i] - v[i]; a[i] = x[i] + s->ray_b * v[i]; b[i] = vp[i] + s->ray_a * v[i]; }
    ole_csys_km(cs, a, b, res + nx, q->sb);               /* K_r (x + beta v) + M_r (v' + alpha v) */
    memset(a, 0, sizeof(double) * (size_t)nx);
    ole_csys_line_forces(cs, t, y, a, fc);                /* the laws' forces on the right-hand side */
    for (int i = 0; i < nx; i++) res[nx + i] -= a[i];
    double fz[OLE_MAX_PANTO * OLE_MAX_PMASS], fzd[OLE_MAX_PANTO * OLE_MAX_PMASS];
    for (int p = 0; p < cs->np; p++) ole_system_pantograph_rhs(s, p, t, fc[p], y + 2 * nx, y + 2 * nx + P, fz, fzd);
    for (int i = 0; i < P; i++) { res[2 * nx + i] = yp[2 * nx + i] - fz[i]; res[2 * nx + P + i] = yp[2 * nx + P + i] - fzd[i]; }
}

int ole_cnewton_setup(ole_cnewton *q, double t, double cj, const double *y)
{
    ole_csys *cs = q->cs;
    const ole_system *s = cs->s;
    const ole_desc *d = &cs->m->desc;
    int P = cs->P, nw = 0;
    q->setups++;
    if (cj != q->cj && ole_cfac_setup(cs, &q->A, 1 + cj * s->ray_b, cj * cj + cj * s->ray_a)) return -1;
    q->cj = cj;
    for (int p = 0; p < cs->np; p++) {
        ole_cgeom g;
        ole_mcontact mc;
        ole_csys_contact_at(cs, p, t, y, &g, &mc);
        q->kc[p] = (!s->moving_force && mc.c.force_N > 0) ? d->panto[p].contact_stiffness_N_m * mc.kc_scale : 0.0;
        if (q->kc[p] > 0) { ole_csys_contact_vec(cs, p, &g, &q->wv[nw]); q->kind[nw] = p; q->sig[nw] = -q->kc[p]; nw++; }
    }
    if (memcmp(cs->du_x, y, sizeof(double) * (size_t)cs->nx)) ole_csys_droppers(cs, y, 0);
    for (int dd = 0; dd < cs->nd; dd++) {
        if (s->d_flin0[dd] + s->d_k[dd] * cs->du[dd] > 0) continue;   /* taut: in K_r */
        ole_csys_dropper_vec(cs, dd, &q->wv[nw], q->ebuf + (size_t)nw * (size_t)(cs->kmax + 1));
        q->kind[nw] = -1 - dd;
        q->sig[nw] = s->d_k[dd];
        nw++;
    }
    q->nw = nw;
    for (int i = 0; i < nw; i++) ole_cfac_vhat(cs, &q->A, &q->wv[i], q->vh + (size_t)i * OLE_CMS_NB);
    ole_cfac_gram(cs, &q->A, nw, q->wv, q->vh, q->G, q->sb);
    int n = nw + 2 * P;
    double *S = q->S;
    memset(S, 0, sizeof(double) * (size_t)n * (size_t)n);
    for (int i = 0; i < nw; i++) {
        for (int j = 0; j < nw; j++) S[i * n + j] = (i == j) - q->G[i * nw + j] * q->sig[j];
        if (q->kind[i] >= 0) S[i * n + nw + s->zoff[q->kind[i]]] = 1.0;
    }
    ole_system_pantograph_block(s, cj, S, n, nw);
    for (int j = 0; j < nw; j++) {
        int p = q->kind[j];
        if (p >= 0) S[(nw + P + s->zoff[p]) * n + j] = -q->kc[p] / d->panto[p].mass_kg[0];
    }
    return ole_lu_factor(n, S, q->piv);
}

int ole_cnewton_solve(ole_cnewton *q, double *b)
{
    ole_csys *cs = q->cs;
    const ole_system *s = cs->s;
    int nx = cs->nx, P = cs->P, nw = q->nw, n = nw + 2 * P;
    double cj = q->cj, *bx = b, *bv = b + nx, *r = q->r, *t = q->t;
    double *ka = q->u;
    for (int i = 0; i < nx; i++) { ka[i] = s->ray_b * bx[i]; t[i] = (cj + s->ray_a) * bx[i] + (q->cvode ? bv[i] : 0.0); }
    ole_csys_km(cs, ka, t, r, q->sb);                             /* (beta K_r + (cj + alpha) M_r) b_x [+ M_r b_v] */
    if (!q->cvode) for (int i = 0; i < nx; i++) r[i] += bv[i];
    ole_cfac_solve(cs, &q->A, r);                                 /* A^-1 r */
    for (int i = 0; i < nw; i++) q->rhs[i] = ole_clvec_dot(cs, &q->wv[i], r);
    memcpy(q->rhs + nw, b + 2 * nx, sizeof(double) * 2 * (size_t)P);
    ole_lu_solve(n, q->S, q->piv, q->rhs);
    if (nw) {   /* + A^-1 sum_j sigma_j theta_j w_j */
        memset(t, 0, sizeof(double) * (size_t)nx);
        for (int j = 0; j < nw; j++) ole_clvec_axpy(cs, q->sig[j] * q->rhs[j], &q->wv[j], t);
        ole_cfac_solve(cs, &q->A, t);
        for (int i = 0; i < nx; i++) r[i] += t[i];
    }
    for (int i = 0; i < nx; i++) {
        bv[i] = cj * r[i] - bx[i];
        bx[i] = r[i];
    }
    memcpy(b + 2 * nx, q->rhs + nw, sizeof(double) * 2 * (size_t)P);
    return 0;
}

void ole_csys_atol(const ole_csys *cs, const ole_run_opts *o, double *a)
{
    const ole_cms *c = &cs->c;
    const ole_model *m = cs->m;
    int nx = cs->nx, P = cs->P;
    for (int i = 0; i < nx; i++) {   /* a basis coordinate: atol over its largest displacement (as the modal system's) */
        double sc = cs->umax[i] > 0 ? o->atol_m / cs->umax[i] : o->atol_m;
        a[i] = sc;
        a[nx + i] = 1000 * sc;
    }
    for (int i = 0; i < m->n_nodes; i++)   /* an interface DOF: the full model's (integrate_ida.c) */
        for (int rr = 0; rr < 2; rr++) {
            int d = rr ? m->nodes[i].dof_r : m->nodes[i].dof_u;
            if (d < 0 || c->dof_span[d] >= 0) continue;
            int x = c->xB[c->dof_loc[d]];
            a[x] = rr ? 10 * o->atol_m : o->atol_m;
            a[nx + x] = rr ? 1e6 * o->atol_m : 1000 * o->atol_m;
        }
    for (int i = 0; i < P; i++) { a[2 * nx + i] = o->atol_m; a[2 * nx + P + i] = 1000 * o->atol_m; }
}
