/* line_forces.c: forces in the line at every output sample, by the laws of the
 * model itself: dropper tension F = max(0, F0 + k (u_m - u_c)) (system.c);
 * steady arm F = F_static - k_arm u_c (a massless spring about its static force);
 * contact-wire curvature at dropper clamps and steady arms (stress.c, recovered, with the
 * contact forces of the sample as point loads);
 * messenger support: spring-supported R = R_static - k_s u_m, fixed R = R_static +
 * (K u) at the support's row of the full stiffness matrix (quasi-static: the
 * consistent mass of the two adjacent elements and the damping are left out).
 * From the DOFs of the state, or (a reduced model) from the elongations, reactions and
 * curvatures it recovers directly, each linear in u (ole_line_rec, ole_support_functionals). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "model/assemble.h"
#include "model/mesh.h"
#include "base/series_alloc.h"
#include "system/line_forces.h"
#include "model/stress.h"

double ole_dropper_static_N(const ole_model *m, int i) { return m->droppers[i].static_force_N; }
double ole_support_static_N(const ole_model *m, int s) { return m->support_reaction_N[s]; }
double ole_arm_static_N(const ole_model *m, int s)
{
    return s > 0 && s + 1 < m->n_masts ? m->steady_arm_force_N[s] : 0.0;
}

/* the row of the full K at each fixed messenger support's displacement, on the free DOFs
 * (n_masts x OLE_SUP_ROW; -1 / 0 where unused, and at every spring-supported mast) */
static int fixed_support_rows(const ole_model *m, int *sup_dof, double *sup_k)
{
    for (int s = 0; s < m->n_masts; s++) {
        int nm = ole_mesh_find_node(m, m->wire_msg, m->mast_x_m[s]);
        int *dof = sup_dof + (size_t)s * OLE_SUP_ROW;
        double *kv = sup_k + (size_t)s * OLE_SUP_ROW;
        for (int j = 0; j < OLE_SUP_ROW; j++) { dof[j] = -1; kv[j] = 0; }
        if (m->desc.messenger_support_stiffness_N_m > 0 || nm < 0) continue;
        ole_assemble_node_row(m, nm, dof, kv);   /* <= 6 < OLE_SUP_ROW entries */
    }
    return OLE_OK;
}

int ole_support_functionals(const ole_model *m, int *dof, double *coef)
{
    int rc = fixed_support_rows(m, dof, coef);
    double ks = m->desc.messenger_support_stiffness_N_m;
    for (int s = 0; !rc && ks > 0 && s < m->n_masts; s++) {   /* R - R_static = -ks u_m */
        int nm = ole_mesh_find_node(m, m->wire_msg, m->mast_x_m[s]);
        if (nm < 0 || m->nodes[nm].dof_u < 0) continue;
        dof[(size_t)s * OLE_SUP_ROW] = m->nodes[nm].dof_u;
        coef[(size_t)s * OLE_SUP_ROW] = -ks;
    }
    return rc;
}

int ole_line_forces_alloc(const ole_model *m, ole_results *r)
{
    size_t ns = r->n_samples, nm = (size_t)m->n_masts;
    r->n_live = 0;
    r->live_dropper = malloc(sizeof *r->live_dropper * (size_t)(m->n_droppers + 1));
    if (!r->live_dropper) return OLE_ENUM;
    for (int i = 0; i < m->n_droppers; i++)   /* the order of system.c's droppers */
        if (!m->droppers[i].missing) r->live_dropper[r->n_live++] = i;
    r->dropper_N = ole_series_alloc(sizeof *r->dropper_N * ns * (size_t)(r->n_live ? r->n_live : 1));
    r->support_N = ole_series_alloc(sizeof *r->support_N * ns * nm);
    r->arm_N = ole_series_alloc(sizeof *r->arm_N * ns * nm);
    r->sup_dof = malloc(sizeof *r->sup_dof * nm * OLE_SUP_ROW);
    r->sup_k = malloc(sizeof *r->sup_k * nm * OLE_SUP_ROW);
    r->n_sloc = ole_stress_nodes(m, NULL, NULL);
    r->sloc_node = malloc(sizeof *r->sloc_node * (size_t)(r->n_sloc + 1));
    r->sloc_what = malloc(sizeof *r->sloc_what * (size_t)(r->n_sloc + 1));
    r->cw_kappa = ole_series_alloc(sizeof *r->cw_kappa * ns * (size_t)(r->n_sloc + 1));
    r->msg_node = malloc(sizeof *r->msg_node * nm);
    r->msg_kappa = ole_series_alloc(sizeof *r->msg_kappa * ns * nm);
    r->n_xloc = ole_stitch_stress_nodes(m, NULL, NULL);
    r->xloc_node = malloc(sizeof *r->xloc_node * (size_t)(r->n_xloc + 1));
    r->xloc_what = malloc(sizeof *r->xloc_what * (size_t)(r->n_xloc + 1));
    r->xw_kappa = ole_series_alloc(sizeof *r->xw_kappa * ns * (size_t)(r->n_xloc + 1));
    r->kappa0 = malloc(sizeof *r->kappa0 * ((size_t)r->n_sloc + nm + (size_t)r->n_xloc + 1));
    if (!r->dropper_N || !r->support_N || !r->arm_N || !r->sup_dof || !r->sup_k || !r->sloc_node || !r->sloc_what ||
        !r->cw_kappa || !r->msg_node || !r->msg_kappa || !r->xloc_node || !r->xloc_what || !r->xw_kappa || !r->kappa0)
        return OLE_ENUM;
    for (int s = 0; s < m->n_masts; s++) r->msg_node[s] = ole_mesh_find_node(m, m->wire_msg, m->mast_x_m[s]);
    ole_stress_nodes(m, r->sloc_node, r->sloc_what);
    ole_stitch_stress_nodes(m, r->xloc_node, r->xloc_what);
    for (int i = 0; i < r->n_sloc; i++) r->kappa0[i] = ole_node_curvature_recovered(m, r->sloc_node[i], NULL);
    for (int s = 0; s < m->n_masts; s++)
        r->kappa0[r->n_sloc + s] = r->msg_node[s] < 0 ? 0.0 : ole_node_curvature_recovered(m, r->msg_node[s], NULL);
    for (int i = 0; i < r->n_xloc; i++)
        r->kappa0[r->n_sloc + nm + (size_t)i] = ole_node_curvature_recovered(m, r->xloc_node[i], NULL);
    return ole_support_functionals(m, r->sup_dof, r->sup_k);
}

void ole_line_forces_free(ole_results *r)
{
    free(r->live_dropper); free(r->dropper_N); free(r->support_N); free(r->arm_N);
    free(r->sup_dof); free(r->sup_k); free(r->sloc_node); free(r->sloc_what); free(r->cw_kappa);
    free(r->msg_node); free(r->msg_kappa); free(r->kappa0); free(r->xloc_node); free(r->xloc_what); free(r->xw_kappa);
}

static double dofv(const double *y, int dof) { return dof >= 0 ? y[dof] : 0.0; }

void ole_line_forces_sample(const ole_system *s, ole_results *r, size_t k, const double *y)
{
    ole_line_forces_sample_rq(s, r, k, y, NULL);
}

/* the quantities from the DOFs of y (the full model) */
static void from_dofs(const ole_system *s, ole_results *r, size_t k, const double *y)
{
    const ole_model *m = s->m;
    size_t ns = r->n_samples;
    for (int d = 0; d < s->nd; d++)
        r->dropper_N[(size_t)d * ns + k] = fmax(0.0, s->d_flin0[d] + s->d_k[d] * (dofv(y, s->d_m[d]) - dofv(y, s->d_c[d])));
    for (int i = 0; i < m->n_masts; i++) {   /* the support's dynamic reaction as its functional (both kinds) */
        double R = ole_support_static_N(m, i);
        const int *dof = r->sup_dof + (size_t)i * OLE_SUP_ROW;
        const double *kv = r->sup_k + (size_t)i * OLE_SUP_ROW;
        for (int j = 0; j < OLE_SUP_ROW && dof[j] >= 0; j++) R += kv[j] * y[dof[j]];
        r->support_N[(size_t)i * ns + k] = R;
        int mn = r->msg_node[i];
        r->msg_kappa[(size_t)i * ns + k] = mn < 0 ? 0.0 : r->kappa0[r->n_sloc + i] + ole_node_curvature_recovered(m, mn, y);
    }
    const double *k0 = r->kappa0 + r->n_sloc + m->n_masts;
    for (int i = 0; i < r->n_xloc; i++)
        r->xw_kappa[(size_t)i * ns + k] = k0[i] + ole_node_curvature_recovered(m, r->xloc_node[i], y);
}

/* the contact points that load the contact wire: how many (none before record.c's contact series) */
static int n_loads(const ole_results *r)
{
    return r->force_N && r->x_m ? (r->n_panto < OLE_MAX_PANTO ? r->n_panto : OLE_MAX_PANTO) : 0;
}

/* their positions and forces at sample k (record.c sets them first); on twin contact wires the
 * first wire's share loads it */
static void sample_loads(const ole_results *r, int np, size_t k, double *px, double *pf)
{
    size_t ns = r->n_samples;
    for (int p = 0; p < np; p++) {
        px[p] = r->x_m[(size_t)p * ns + k];
        pf[p] = r->wire_force_N ? r->wire_force_N[(size_t)(p * r->n_cw) * ns + k] : r->force_N[(size_t)p * ns + k];
    }
}

void ole_line_forces_sample_rq(const ole_system *s, ole_results *r, size_t k, const double *y, const ole_line_rec *rq)
{
    const ole_model *m = s->m;
    size_t ns = r->n_samples;
    if (rq) {   /* a reduced model's quantities: a block of one sample */
        const ole_line_block b = { .nq = 1, .ld = 1, .du = rq->du, .sup_dyn = rq->sup_dyn, .msg_kd = rq->msg_kd, .cw_kd = rq->cw_kd,
                                   .xw_kd = rq->xw_kd, .y = y };
        ole_line_forces_block(s, r, k, &b);
        return;
    }
    from_dofs(s, r, k, y);
    double ka = m->desc.steady_arm_stiffness_N_m;
    for (int i = 0; i < m->n_masts; i++) {
        double uc = dofv(y, m->nodes[m->mast_node_c[i]].dof_u);
        r->arm_N[(size_t)i * ns + k] = i > 0 && i + 1 < m->n_masts ? ole_arm_static_N(m, i) - ka * uc : 0.0;
    }
    double px[OLE_MAX_PANTO], pf[OLE_MAX_PANTO];
    int np = n_loads(r);
    sample_loads(r, np, k, px, pf);
    for (int i = 0; i < r->n_sloc; i++)   /* the static curvature plus the motion's */
        r->cw_kappa[(size_t)i * ns + k] = r->kappa0[i] + ole_node_curvature_loaded(m, r->sloc_node[i], y, px, pf, np);
}

/* a block's quantities series by series: each series' nq samples are written together (a series is
 * n_samples long: one value per series per sample would touch a page per series and sample) */
void ole_line_forces_block(const ole_system *s, ole_results *r, size_t k0, const ole_line_block *b)
{
    const ole_model *m = s->m;
    size_t ns = r->n_samples, nq = (size_t)b->nq, ld = (size_t)b->ld;
    for (int d = 0; d < s->nd; d++) {
        const double *du = b->du + (size_t)d * ld;
        double *o = r->dropper_N + (size_t)d * ns + k0;
        for (size_t j = 0; j < nq; j++) o[j] = fmax(0.0, s->d_flin0[d] + s->d_k[d] * du[j]);
    }
    double ka = m->desc.steady_arm_stiffness_N_m;
    for (int i = 0; i < m->n_masts; i++) {
        const double *sd = b->sup_dyn + (size_t)i * ld, *mk = b->msg_kd + (size_t)i * ld;
        double *os = r->support_N + (size_t)i * ns + k0, *om = r->msg_kappa + (size_t)i * ns + k0, *oa = r->arm_N + (size_t)i * ns + k0;
        for (size_t j = 0; j < nq; j++) {
            double uc = b->uc ? b->uc[(size_t)i * ld + j] : dofv(b->y, m->nodes[m->mast_node_c[i]].dof_u);
            os[j] = ole_support_static_N(m, i) + sd[j];
            om[j] = r->msg_node[i] < 0 ? 0.0 : r->kappa0[r->n_sloc + i] + mk[j];
            oa[j] = i > 0 && i + 1 < m->n_masts ? ole_arm_static_N(m, i) - ka * uc : 0.0;
        }
    }
    const double *k0x = r->kappa0 + r->n_sloc + m->n_masts;   /* the stitch wires' locations */
    for (int i = 0; i < r->n_xloc; i++) {
        const double *kd = b->xw_kd + (size_t)i * ld;
        double *o = r->xw_kappa + (size_t)i * ns + k0;
        for (size_t j = 0; j < nq; j++) o[j] = k0x[i] + kd[j];
    }
    int np = n_loads(r);
    double lo = INFINITY, hi = -INFINITY;   /* where the block's contact points were: only the locations there carry loads */
    for (int p = 0; p < np; p++)
        for (size_t j = 0; j < nq; j++) { double x = r->x_m[(size_t)p * ns + k0 + j]; lo = fmin(lo, x); hi = fmax(hi, x); }
    for (int i = 0; i < r->n_sloc; i++) {   /* the static curvature plus the motion's, with the contact forces of each sample */
        const double *kd = b->cw_kd + (size_t)i * ld;
        double *o = r->cw_kappa + (size_t)i * ns + k0, xn = m->nodes[r->sloc_node[i]].x_m;
        int far = !(xn + 2 * m->desc.element_max_m >= lo && xn - 2 * m->desc.element_max_m <= hi);   /* no load on its elements */
        for (size_t j = 0; j < nq; j++) {
            double px[OLE_MAX_PANTO], pf[OLE_MAX_PANTO], fl = 0.0;
            if (!far) {
                sample_loads(r, np, k0 + j, px, pf);
                fl = ole_node_curvature_of_loads(m, r->sloc_node[i], px, pf, np);
            }
            o[j] = r->kappa0[i] + (kd[j] + fl);
        }
    }
}
