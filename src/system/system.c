/* system.c: residual, Jacobian and events of the catenary-pantograph DAE.
 *   u' - v = 0
 *   M v' + C v + K u + B^T(F(u) - F(0) - k B u) - sum_p N_p^T Fc_p = 0
 *   z' - zd = 0,  m_i zd_i' - (ds_i - ds_{i-1}) = 0,  ds_{-1} = Fc - Fc0
 * with dropper tension F = max(0, F0 + k (u_m - u_c)) and penalty contact
 * Fc = kc max(0, delta0 + z_head - (ys(x) - ys(x0)) - w(x)), w(x) = N(x) u.
 * Both laws are continuous, so integration continues through every event. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "model/assemble.h"
#include "numeric/band.h"
#include "system/system.h"
#include "model/random_geometry.h"

static int64_t find_pos(const ole_csc *A, int64_t row, int64_t col)
{
    int64_t lo = A->colptr[col], hi = A->colptr[col + 1] - 1;
    while (lo <= hi) {
        int64_t mid = (lo + hi) / 2;
        if (A->rowind[mid] == row) return mid;
        if (A->rowind[mid] < row) lo = mid + 1; else hi = mid - 1;
    }
    return -1;
}

int ole_system_nroots(const ole_system *s) { return s->nd + s->nct; }

/* Jacobian pattern: block structure of the DAE plus every head-to-contact-wire coupling */
static int build_pattern(ole_system *s)
{
    const ole_model *m = s->m;
    const ole_csc *K = &m->K;
    int n = s->n, P = s->P;
    ole_triplets t = { .n = s->N };
    int rc = 0;
    for (int i = 0; i < n; i++) {
        rc |= ole_trip_add(&t, i, i, 0);
        rc |= ole_trip_add(&t, i, n + i, 0);
    }
    for (int64_t j = 0; j < n; j++)
        for (int64_t p = K->colptr[j]; p < K->colptr[j + 1]; p++) {
            rc |= ole_trip_add(&t, n + K->rowind[p], j, 0);
            rc |= ole_trip_add(&t, n + K->rowind[p], n + j, 0);
        }
    for (int p = 0; p < s->np; p++) {
        int zh = 2 * n + s->zoff[p], zdh = 2 * n + P + s->zoff[p];
        for (int i = 0; i < m->n_nodes_c; i++) {
            int dofs[2] = { m->nodes[i].dof_u, m->nodes[i].dof_r };
            for (int k = 0; k < 2; k++) {
                if (dofs[k] < 0) continue;
                rc |= ole_trip_add(&t, n + dofs[k], zh, 0);
                rc |= ole_trip_add(&t, zdh, dofs[k], 0);
            }
        }
    }
    for (int a = 0; a < P; a++)
        for (int b = 0; b < 2 * P; b++) {
            rc |= ole_trip_add(&t, 2 * n + a, 2 * n + b, 0);
            rc |= ole_trip_add(&t, 2 * n + P + a, 2 * n + b, 0);
        }
    if (!rc) rc = ole_csc_from_triplets(&t, &s->J);
    ole_trip_free(&t);
    return rc;
}

static int map_pattern(ole_system *s)
{
    const ole_model *m = s->m;
    const ole_csc *K = &m->K;
    int n = s->n, P = s->P;
    s->pos_Kvu = malloc(sizeof(int64_t) * (size_t)K->nnz);
    s->pos_Kvv = malloc(sizeof(int64_t) * (size_t)K->nnz);
    s->pos_uu = malloc(sizeof(int64_t) * (size_t)n);
    s->pos_uv = malloc(sizeof(int64_t) * (size_t)n);
    s->pos_vz = malloc(sizeof(int64_t) * (size_t)n * (size_t)(s->np ? s->np : 1));
    s->pos_zu = malloc(sizeof(int64_t) * (size_t)n * (size_t)(s->np ? s->np : 1));
    s->pos_pp = malloc(sizeof(int64_t) * (size_t)(4 * P * P + 1));
    s->pos_drop = malloc(sizeof(int64_t) * (size_t)(4 * s->nd + 1));
    if (!s->pos_Kvu || !s->pos_Kvv || !s->pos_uu || !s->pos_uv || !s->pos_vz || !s->pos_zu ||
        !s->pos_pp || !s->pos_drop) return OLE_ENUM;
    for (int64_t j = 0; j < n; j++)
        for (int64_t p = K->colptr[j]; p < K->colptr[j + 1]; p++) {
            s->pos_Kvu[p] = find_pos(&s->J, n + K->rowind[p], j);
            s->pos_Kvv[p] = find_pos(&s->J, n + K->rowind[p], n + j);
        }
    for (int i = 0; i < n; i++) {
        s->pos_uu[i] = find_pos(&s->J, i, i);
        s->pos_uv[i] = find_pos(&s->J, i, n + i);
    }
    for (int p = 0; p < s->np; p++)
        for (int i = 0; i < n; i++) {
            s->pos_vz[(size_t)p * n + i] = find_pos(&s->J, n + i, 2 * n + s->zoff[p]);
            s->pos_zu[(size_t)p * n + i] = find_pos(&s->J, 2 * n + P + s->zoff[p], i);
        }
    for (int a = 0; a < 2 * P; a++)
        for (int b = 0; b < 2 * P; b++) s->pos_pp[a * 2 * P + b] = find_pos(&s->J, 2 * n + a, 2 * n + b);
    for (int d = 0; d < s->nd; d++) {
        int c = s->d_c[d], mm = s->d_m[d];
        int64_t *q = &s->pos_drop[4 * d];
        q[0] = c >= 0 ? find_pos(&s->J, n + c, c) : -1;
        q[1] = mm >= 0 ? find_pos(&s->J, n + mm, mm) : -1;
        q[2] = c >= 0 && mm >= 0 ? find_pos(&s->J, n + c, mm) : -1;
        q[3] = c >= 0 && mm >= 0 ? find_pos(&s->J, n + mm, c) : -1;
    }
    return OLE_OK;
}

static int init_droppers(ole_system *s)
{
    const ole_model *m = s->m;
    int nd = 0;
    s->d_c = malloc(sizeof(int) * (size_t)(m->n_droppers + 1));
    s->d_m = malloc(sizeof(int) * (size_t)(m->n_droppers + 1));
    s->d_k = malloc(sizeof(double) * (size_t)(m->n_droppers + 1));
    s->d_flin0 = malloc(sizeof(double) * (size_t)(m->n_droppers + 1));
    s->d_x = malloc(sizeof(double) * (size_t)(m->n_droppers + 1));
    if (!s->d_c || !s->d_m || !s->d_k || !s->d_flin0 || !s->d_x) return OLE_ENUM;
    for (int i = 0; i < m->n_droppers; i++) {
        const ole_dropper *dr = &m->droppers[i];
        if (dr->missing) continue;
        s->d_c[nd] = m->nodes[dr->node_c].dof_u;
        s->d_m[nd] = m->nodes[dr->node_m].dof_u;
        s->d_k[nd] = dr->stiffness_N_m;
        s->d_flin0[nd] = dr->stiffness_N_m * (dr->static_len_m - dr->length_m);
        s->d_x[nd] = dr->x_m;
        nd++;
    }
    s->nd = nd;
    return OLE_OK;
}

/* static wire height in element (i, j) with shape values N: Hermite interpolation
 * of the static nodal heights and slopes */
static double element_static_height(const ole_model *m, int i, int j, const double N[4])
{
    return N[0] * m->y_static[2 * i] + N[1] * m->y_static[2 * i + 1] +
           N[2] * m->y_static[2 * j] + N[3] * m->y_static[2 * j + 1];
}

/* the running surface's height: the static wire and the random profile's offset between held points */
static double surface_height(const ole_model *m, int i, int j, const double N[4], double x)
{
    double y = element_static_height(m, i, j, N);
    return m->rg && m->rg->surf_m ? y + ole_rgeom_surface_m(m, x) : y;
}

static double static_height(const ole_model *m, int wire, double x)
{
    int i, j;
    double N[4];
    ole_wire_element(m, wire, x, &i, &j, N);
    return surface_height(m, i, j, N, x);
}

/* the head's static height above ys0 (wire 0's static height at x0): fc0 / kc on one contact wire; on
 * several, the height h where kc sum_w max(0, h - ys_w) = fc0 (the lowest wires touched first) */
static double head_offset(const ole_model *m, double x0, double ys0, double fc0, double kc)
{
    if (m->n_cw == 1) return fc0 / kc;
    double ys[2] = { 0, 0 };
    int n = m->n_cw < 2 ? m->n_cw : 2;
    for (int w = 0; w < n; w++) ys[w] = static_height(m, w, x0);
    if (n == 2 && ys[1] < ys[0]) { double t = ys[0]; ys[0] = ys[1]; ys[1] = t; }
    double h = ys[0] + fc0 / kc;                        /* the lowest wire alone */
    if (n == 2 && h > ys[1]) h = 0.5 * (fc0 / kc + ys[0] + ys[1]);
    return h - ys0;
}

static int init_band(ole_system *s)
{
    const ole_model *m = s->m;
    size_t nk = (size_t)(m->K.nnz ? m->K.nnz : 1);
    if (ole_band_init(&s->band, &m->K)) return OLE_ENUM;
    size_t nb = ole_band_dsize(&s->band);
    s->band_map = malloc(sizeof *s->band_map * nk);
    s->Kd = calloc(nb, sizeof *s->Kd);
    s->Md = calloc(nb, sizeof *s->Md);
    s->scr = malloc(sizeof *s->scr * (size_t)(2 * s->n + 1));
    if (!s->band_map || !s->Kd || !s->Md || !s->scr || ole_band_map(&s->band, &m->K, s->band_map)) return OLE_ENUM;
    ole_band_gather(&s->band, &m->K, s->band_map, m->K.val, s->Kd);
    ole_band_gather(&s->band, &m->K, s->band_map, m->M.val, s->Md);
    s->ray_a = m->desc.rayleigh_alpha_1_s;    /* model.c: C = beta K + alpha M */
    s->ray_b = m->desc.rayleigh_beta_s;
    return OLE_OK;
}

static double clampx(double x, double L) { return x < 0 ? 0 : (x > L ? L : x); }

int ole_system_init(ole_system *s, const ole_model *m, const ole_run_opts *o, char *err, size_t errlen)
{
    const ole_desc *d = &m->desc;
    memset(s, 0, sizeof *s);
    s->m = m;
    s->n = m->n_dof;
    s->np = d->n_panto;
    s->ncw = m->n_cw;
    s->nct = s->np * s->ncw;
    s->v_m_s = o->speed_kmh / 3.6;
    s->moving_force = o->moving_force;
    s->line_m = m->mast_x_m[m->n_masts - 1];
    for (int p = 0; p < s->np; p++) {
        const ole_panto_def *pd = &d->panto[p];
        s->zoff[p] = s->P;
        double fc0 = 0;
        for (int i = 0; i < pd->n_masses; i++) {
            double f = (i == pd->static_force_mass ? pd->static_force_N : 0) +
                       (i == pd->aero_mass ? pd->aero_coeff_Ns2_m2 * s->v_m_s * s->v_m_s : 0);
            s->ext_N[s->P + i] = f;
            fc0 += f;
        }
        s->P += pd->n_masses;
        s->fc0_N[p] = fc0;
        s->x0_m[p] = d->start_x_m - pd->offset_m;
        s->ys0_m[p] = static_height(m, 0, clampx(s->x0_m[p], s->line_m));
        s->hoff_m[p] = head_offset(m, clampx(s->x0_m[p], s->line_m), s->ys0_m[p], fc0, pd->contact_stiffness_N_m);
        if (fc0 <= 0 && !s->moving_force) {
            snprintf(err, errlen, "pantograph %d: the static contact force is %g N; it must push the head up", p, fc0);
            return OLE_EINPUT;
        }
    }
    s->N = 2 * s->n + 2 * s->P;
    double end = isnan(d->end_x_m) ? s->line_m : d->end_x_m;
    for (int p = 0; p < s->np; p++) {
        int rc = ole_base_build(&d->panto[p].base, p, s->x0_m[p], s->v_m_s, end - d->start_x_m, &s->base_own[p], err, errlen);
        if (rc) return rc;
        s->base[p] = s->base_own[p].on ? &s->base_own[p] : NULL;
    }
    if (init_droppers(s) || init_band(s)) {
        snprintf(err, errlen, "out of memory setting up the system (%d unknowns)", s->N);
        return OLE_ENUM;
    }
    return OLE_OK;
}

int ole_system_pattern(ole_system *s, char *err, size_t errlen)
{
    if (s->J.colptr) return OLE_OK;
    if (build_pattern(s) || map_pattern(s)) {
        snprintf(err, errlen, "out of memory building the Jacobian pattern (%d unknowns)", s->N);
        return OLE_ENUM;
    }
    return OLE_OK;
}

void ole_system_free(ole_system *s)
{
    free(s->d_c); free(s->d_m); free(s->d_k); free(s->d_flin0); free(s->d_x);
    ole_csc_free(&s->J);
    free(s->pos_Kvu); free(s->pos_Kvv); free(s->pos_uu); free(s->pos_uv);
    free(s->pos_vz); free(s->pos_zu); free(s->pos_pp); free(s->pos_drop);
    free(s->band_map); free(s->Kd); free(s->Md); free(s->scr);
    for (int p = 0; p < OLE_MAX_PANTO; p++) ole_base_free(&s->base_own[p]);
    memset(s, 0, sizeof *s);
}

void ole_system_use_base(ole_system *s, const ole_base_motion *b)
{
    for (int p = 0; p < s->np; p++) {
        ole_base_free(&s->base_own[p]);
        s->base[p] = b[p].on ? &b[p] : NULL;
    }
}

double ole_system_base_force(const ole_system *s, int p, double t)
{
    if (!s->base[p]) return 0.0;
    const ole_panto_def *pd = &s->m->desc.panto[p];
    double z, zd;
    ole_base_eval(s->base[p], t, &z, &zd);
    return pd->k_N_m[pd->n_masses - 1] * z + pd->c_Ns_m[pd->n_masses - 1] * zd;
}

int ole_system_contact_where(const ole_system *s, int k, double t, ole_contact *c, int *ni, int *nj)
{
    const ole_model *m = s->m;
    int p = ole_system_contact_panto(s, k), wire = s->ncw > 1 ? k % s->ncw : 0;
    c->x_m = s->x0_m[p] + s->v_m_s * t;
    c->on_line = c->x_m >= 0 && c->x_m <= s->line_m;
    if (!c->on_line && (c->x_m < 0 ? s->no_contact_before : s->no_contact_after)) {   /* no wire of this section */
        for (int k = 0; k < 4; k++) { c->dof[k] = -1; c->N[k] = 0; }
        return 0;
    }
    double x = clampx(c->x_m, s->line_m);
    int i, j;
    ole_wire_element(m, wire, x, &i, &j, c->N);
    c->dof[0] = m->nodes[i].dof_u; c->dof[1] = m->nodes[i].dof_r;
    c->dof[2] = m->nodes[j].dof_u; c->dof[3] = m->nodes[j].dof_r;
    if (!c->on_line)   /* off the line the wire is rigid and level */
        for (int k = 0; k < 4; k++) c->dof[k] = -1;
    *ni = i;
    *nj = j;
    return 1;
}

void ole_system_contact(const ole_system *s, int k, double t, const double *y, ole_contact *c)
{
    const ole_model *m = s->m;
    int p = ole_system_contact_panto(s, k), i, j;
    const ole_panto_def *pd = &m->desc.panto[p];
    if (!ole_system_contact_where(s, k, t, c, &i, &j)) {
        c->wire_m = 0;
        c->pen_m = -1.0;
        c->force_N = 0;
        return;
    }
    c->wire_m = 0;
    for (int k = 0; k < 4; k++)
        if (c->dof[k] >= 0) c->wire_m += c->N[k] * y[c->dof[k]];
    double zh = y[2 * s->n + s->zoff[p]];
    double ys = surface_height(m, i, j, c->N, clampx(c->x_m, s->line_m)) - s->ys0_m[p];
    c->pen_m = s->hoff_m[p] + zh - ys - c->wire_m;   /* several contact wires: each carries its share of a given force */
    if (s->moving_force) c->force_N = s->ncw > 1 ? pd->static_force_N / s->ncw : pd->static_force_N;
    else if (ole_system_force_given(s, p)) c->force_N = s->ncw > 1 ? s->force_given_N[p] / s->ncw : s->force_given_N[p];
    else c->force_N = c->pen_m > 0 ? pd->contact_stiffness_N_m * c->pen_m : 0.0;
}

double ole_system_head_m(const ole_system *s, int p, const double *y)
{
    return s->ys0_m[p] + s->hoff_m[p] + y[2 * s->n + s->zoff[p]];
}

static double dofv(const double *u, int dof) { return dof >= 0 ? u[dof] : 0.0; }

static void pantograph_residual(const ole_system *s, int p, double t, double fc, const double *z, const double *zd,
                                const double *zdp, double *rz)
{
    const ole_panto_def *pd = &s->m->desc.panto[p];
    int o = s->zoff[p], nm = pd->n_masses;
    double below_prev = fc - s->fc0_N[p];   /* ds_{-1}: change of the force pushing mass 0 down */
    for (int i = 0; i < nm; i++) {
        double zn = i + 1 < nm ? z[o + i + 1] : 0.0, zdn = i + 1 < nm ? zd[o + i + 1] : 0.0;
        double ds = pd->k_N_m[i] * (zn - z[o + i]) + pd->c_Ns_m[i] * (zdn - zd[o + i]);
        rz[o + i] = pd->mass_kg[i] * zdp[o + i] - (ds - below_prev);
        below_prev = ds;
    }
    if (s->base[p]) rz[o + nm - 1] -= ole_system_base_force(s, p, t);   /* the base drives the lowest spring and damper */
}

void ole_system_catenary_forces(const ole_system *s, double t, const double *y, double *rv, double *fc)
{
    ole_system_catenary_forces_k(s, t, y, rv, fc, NULL);
}

void ole_system_catenary_forces_k(const ole_system *s, double t, const double *y, double *rv, double *fc, double *fck)
{
    const double *u = y;
    for (int d = 0; d < s->nd; d++) {
        double du = dofv(u, s->d_m[d]) - dofv(u, s->d_c[d]);
        double flin = s->d_flin0[d] + s->d_k[d] * du;
        double corr = (fmax(flin, 0.0) - fmax(s->d_flin0[d], 0.0)) - s->d_k[d] * du;
        if (s->d_c[d] >= 0) rv[s->d_c[d]] -= corr;
        if (s->d_m[d] >= 0) rv[s->d_m[d]] += corr;
    }
    for (int p = 0; p < s->np; p++) fc[p] = 0.0;
    for (int k = 0; k < s->nct; k++) {
        ole_contact c;
        ole_system_contact(s, k, t, y, &c);
        for (int a = 0; a < 4; a++)
            if (c.dof[a] >= 0) rv[c.dof[a]] -= c.N[a] * c.force_N;
        fc[ole_system_contact_panto(s, k)] += c.force_N;
        if (fck) fck[k] = c.force_N;
    }
}

void ole_system_panto_rows(const ole_system *s, double t, const double *fc, const double *y, const double *zdd, double *rzd)
{
    int n = s->n, P = s->P;
    for (int p = 0; p < s->np; p++) pantograph_residual(s, p, t, fc[p], y + 2 * n, y + 2 * n + P, zdd, rzd);
}

void ole_system_sparse_forces(const ole_system *s, double t, const double *y, const double *zdd,
                              double *rv, double *rzd)
{
    double fc[OLE_MAX_PANTO];
    ole_system_catenary_forces(s, t, y, rv, fc);
    ole_system_panto_rows(s, t, fc, y, zdd, rzd);
}

void ole_system_catenary_rows(const ole_system *s, double t, const double *y, const double *a, double *rv, double *fc)
{
    int n = s->n;
    const double *u = y, *v = y + n;
    double *q = s->scr, *pa = s->scr + n, al = s->ray_a, be = s->ray_b;
    for (int i = 0; i < n; i++) { q[i] = u[i] + be * v[i]; pa[i] = a[i] + al * v[i]; }
    ole_band_symv2(&s->band, s->Kd, q, s->Md, pa, rv);   /* M a + C v + K u */
    ole_system_catenary_forces(s, t, y, rv, fc);
}

void ole_system_force_rows(const ole_system *s, double t, const double *y, const double *a, const double *zdd,
                           double *rv, double *rzd)
{
    double fc[OLE_MAX_PANTO];
    ole_system_catenary_rows(s, t, y, a, rv, fc);
    ole_system_panto_rows(s, t, fc, y, zdd, rzd);
}

void ole_system_residual(const ole_system *s, double t, const double *y, const double *yp, double *r)
{
    int n = s->n, P = s->P;
    const double *v = y + n, *zd = y + 2 * n + P;
    for (int i = 0; i < n; i++) r[i] = yp[i] - v[i];
    for (int i = 0; i < P; i++) r[2 * n + i] = yp[2 * n + i] - zd[i];
    ole_system_force_rows(s, t, y, yp + n, yp + 2 * n + P, r + n, r + 2 * n + P);
}

static void add(double *J, int64_t pos, double v) { if (pos >= 0) J[pos] += v; }

static void pantograph_jacobian(const ole_system *s, int p, double cj, double kc_eff, double *J)
{
    const ole_panto_def *pd = &s->m->desc.panto[p];
    int o = s->zoff[p], nm = pd->n_masses, P = s->P, w = 2 * P;
    for (int i = 0; i < nm; i++) {
        int a = o + i;
        add(J, s->pos_pp[a * w + a], cj);                   /* z' - zd */
        add(J, s->pos_pp[a * w + P + a], -1.0);
        int row = (P + a) * w;                              /* m zd' - (ds_i - ds_{i-1}) */
        add(J, s->pos_pp[row + P + a], cj * pd->mass_kg[i] + pd->c_Ns_m[i]);
        add(J, s->pos_pp[row + a], pd->k_N_m[i]);
        if (i + 1 < nm) {
            add(J, s->pos_pp[row + a + 1], -pd->k_N_m[i]);
            add(J, s->pos_pp[row + P + a + 1], -pd->c_Ns_m[i]);
        }
        if (i > 0) {
            add(J, s->pos_pp[row + a], pd->k_N_m[i - 1]);
            add(J, s->pos_pp[row + P + a], pd->c_Ns_m[i - 1]);
            add(J, s->pos_pp[row + a - 1], -pd->k_N_m[i - 1]);
            add(J, s->pos_pp[row + P + a - 1], -pd->c_Ns_m[i - 1]);
        } else {
            add(J, s->pos_pp[row + a], kc_eff);             /* + Fc, dFc/dz_head = kc */
        }
    }
}

void ole_system_jacobian(const ole_system *s, double t, double cj, const double *y, double *J)
{
    const ole_model *m = s->m;
    const ole_csc *K = &m->K;
    int n = s->n;
    memset(J, 0, sizeof *J * (size_t)s->J.nnz);
    for (int i = 0; i < n; i++) {
        J[s->pos_uu[i]] = cj;
        J[s->pos_uv[i]] = -1.0;
    }
    for (int64_t p = 0; p < K->nnz; p++) {
        J[s->pos_Kvu[p]] += K->val[p];
        J[s->pos_Kvv[p]] += cj * m->M.val[p] + m->C.val[p];
    }
    for (int d = 0; d < s->nd; d++) {
        double du = dofv(y, s->d_m[d]) - dofv(y, s->d_c[d]);
        if (s->d_flin0[d] + s->d_k[d] * du > 0) continue;   /* taut: the linear K is exact */
        const int64_t *q = &s->pos_drop[4 * d];
        double k = s->d_k[d];
        add(J, q[0], -k); add(J, q[1], -k); add(J, q[2], k); add(J, q[3], k);
    }
    double kc_sum[OLE_MAX_PANTO] = { 0 };
    for (int k = 0; k < s->nct; k++) {
        ole_contact c;
        int p = ole_system_contact_panto(s, k);
        ole_system_contact(s, k, t, y, &c);
        double kc = (!s->moving_force && c.force_N > 0) ? m->desc.panto[p].contact_stiffness_N_m : 0.0;
        kc_sum[p] += kc;
        for (int a = 0; a < 4 && kc > 0; a++) {
            if (c.dof[a] < 0) continue;
            for (int b = 0; b < 4; b++)                       /* -N^T Fc: d/du = kc N^T N */
                if (c.dof[b] >= 0) add(J, find_pos(&s->J, n + c.dof[a], c.dof[b]), kc * c.N[a] * c.N[b]);
            J[s->pos_vz[(size_t)p * n + c.dof[a]]] -= kc * c.N[a];  /* d/dz_head */
            J[s->pos_zu[(size_t)p * n + c.dof[a]]] -= kc * c.N[a];  /* head row: +Fc, dFc/du = -kc N */
        }
    }
    for (int p = 0; p < s->np; p++) pantograph_jacobian(s, p, cj, kc_sum[p], J);
}

void ole_system_roots(const ole_system *s, double t, const double *y, double *g)
{
    for (int d = 0; d < s->nd; d++)
        g[d] = s->d_flin0[d] + s->d_k[d] * (dofv(y, s->d_m[d]) - dofv(y, s->d_c[d]));
    for (int k = 0; k < s->nct; k++) {
        ole_contact c;
        ole_system_contact(s, k, t, y, &c);
        g[s->nd + k] = s->moving_force ? 1.0 : c.pen_m;
    }
}

/* pantograph p's equations as a first-order system under the contact force fc (the reduced models) */
void ole_system_pantograph_rhs(const ole_system *s, int p, double t, double fc, const double *z, const double *zd, double *fz,
                               double *fzd)
{
    const ole_panto_def *pd = &s->m->desc.panto[p];
    int o = s->zoff[p], nm = pd->n_masses;
    double below_prev = fc - s->fc0_N[p];
    for (int i = 0; i < nm; i++) {
        double zn = i + 1 < nm ? z[o + i + 1] : 0.0, zdn = i + 1 < nm ? zd[o + i + 1] : 0.0;
        double ds = pd->k_N_m[i] * (zn - z[o + i]) + pd->c_Ns_m[i] * (zdn - zd[o + i]);
        fzd[o + i] = (ds - below_prev) / pd->mass_kg[i];
        fz[o + i] = zd[o + i];
        below_prev = ds;
    }
    if (s->base[p]) fzd[o + nm - 1] += ole_system_base_force(s, p, t) / pd->mass_kg[nm - 1];   /* the base's drive */
}

/* cj I - J of the pantographs' own equations (z' = zd, m_i zd_i' = ds_i - ds_(i-1),
 * ds_i = k_i (z_(i+1) - z_i) + c_i (zd_(i+1) - zd_i)) into rows and columns off .. off + 2P of
 * the n x n row-major S (z, then zd); the contact force's coupling is the caller's */
void ole_system_pantograph_block(const ole_system *s, double cj, double *S, int n, int off)
{
    int P = s->P;
    size_t nz = (size_t)n;
    for (int p = 0; p < s->np; p++) {
        const ole_panto_def *pd = &s->m->desc.panto[p];
        int o = s->zoff[p], nm = pd->n_masses;
        for (int i = 0; i < nm; i++) {
            int a = o + i, rz = off + a, rv = off + P + a, cz = off + a, cv = off + P + a;
            double mi = pd->mass_kg[i];
            S[rz * nz + cz] = cj;
            S[rz * nz + cv] = -1.0;
            S[rv * nz + cv] += cj;
            S[rv * nz + cz] += pd->k_N_m[i] / mi;
            S[rv * nz + cv] += pd->c_Ns_m[i] / mi;
            if (i + 1 < nm) {
                S[rv * nz + cz + 1] -= pd->k_N_m[i] / mi;
                S[rv * nz + cv + 1] -= pd->c_Ns_m[i] / mi;
            }
            if (i > 0) {
                S[rv * nz + cz] += pd->k_N_m[i - 1] / mi;
                S[rv * nz + cv] += pd->c_Ns_m[i - 1] / mi;
                S[rv * nz + cz - 1] -= pd->k_N_m[i - 1] / mi;
                S[rv * nz + cv - 1] -= pd->c_Ns_m[i - 1] / mi;
            }
        }
    }
}
