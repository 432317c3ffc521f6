/* model.c: compiles a validated description into the immutable model:
 * mesh and DOF numbering (mesh.c), static equilibrium (static.c), and the
 * dynamic sparse matrices on the free DOFs with all droppers taut:
 * M, K and the Rayleigh damping C = alpha M + beta K, all on K's pattern. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "base/error.h"
#include "model/mesh.h"
#include "model/assemble.h"
#include "model/static.h"
#include "model/random_geometry.h"

static int copy_desc(ole_desc *dst, const ole_desc *src)
{
    *dst = *src;
    int rc = ole_psd_def_copy(&dst->random_geometry.psd, &src->random_geometry.psd);   /* first: no pointer of src's stays */
    for (int p = 0; p < OLE_MAX_PANTO; p++) rc |= ole_base_def_copy(&dst->panto[p].base, &src->panto[p].base);
    dst->spans = malloc(sizeof *dst->spans * (size_t)(src->n_spans ? src->n_spans : 1));
    dst->masses = malloc(sizeof *dst->masses * (size_t)(src->n_masses ? src->n_masses : 1));
    dst->irreg_x_m = malloc(sizeof *dst->irreg_x_m * (size_t)(src->n_irreg ? src->n_irreg : 1));
    dst->irreg_h_m = malloc(sizeof *dst->irreg_h_m * (size_t)(src->n_irreg ? src->n_irreg : 1));
    if (!dst->spans || !dst->masses || !dst->irreg_x_m || !dst->irreg_h_m) return OLE_ENUM;
    memcpy(dst->spans, src->spans, sizeof *dst->spans * (size_t)src->n_spans);
    if (src->n_masses) memcpy(dst->masses, src->masses, sizeof *dst->masses * (size_t)src->n_masses);
    if (src->n_irreg) {
        memcpy(dst->irreg_x_m, src->irreg_x_m, sizeof *dst->irreg_x_m * (size_t)src->n_irreg);
        memcpy(dst->irreg_h_m, src->irreg_h_m, sizeof *dst->irreg_h_m * (size_t)src->n_irreg);
    }
    return rc ? OLE_ENUM : OLE_OK;
}

static int dynamic_matrices(ole_model *m, char *err, size_t errlen)
{
    int64_t nf = 2 * (int64_t)m->n_nodes;
    ole_csc K = { 0 }, M = { 0 }, Ms = { 0 };
    unsigned char *on = malloc((size_t)(m->n_droppers ? m->n_droppers : 1));
    double *f = malloc(sizeof *f * (size_t)nf);
    int64_t *map = NULL;
    int rc = OLE_ENUM;
    if (!on || !f) goto done;
    for (int i = 0; i < m->n_droppers; i++) on[i] = !m->droppers[i].missing;
    if (ole_assemble_full(m, on, 1, &K, &M, f)) goto done;
    m->total_weight_N = 0;
    for (int64_t i = 0; i < nf; i += 2) m->total_weight_N -= f[i];
    for (int i = 0; i < m->n_nodes; i++) {
        m->keep[2 * i] = m->nodes[i].tie == i ? m->nodes[i].dof_u : -1;   /* a clamped node's row is empty */
        m->keep[2 * i + 1] = m->nodes[i].dof_r;
    }
    if (ole_csc_sub(&K, m->keep, m->n_dof, &m->K) || ole_csc_sub(&M, m->keep, m->n_dof, &Ms)) goto done;
    /* M and C are stored on K's pattern (M's is contained in it), so the
     * integrators combine them entry by entry */
    if (ole_csc_sub(&K, m->keep, m->n_dof, &m->M) || ole_csc_sub(&K, m->keep, m->n_dof, &m->C)) goto done;
    map = malloc(sizeof *map * (size_t)(Ms.nnz ? Ms.nnz : 1));
    if (!map || ole_csc_map(&Ms, &m->K, map)) goto done;
    for (int64_t p = 0; p < m->K.nnz; p++) {
        m->M.val[p] = 0.0;
        m->C.val[p] = m->desc.rayleigh_beta_s * m->K.val[p];
    }
    for (int64_t p = 0; p < Ms.nnz; p++) {
        m->M.val[map[p]] = Ms.val[p];
        m->C.val[map[p]] += m->desc.rayleigh_alpha_1_s * Ms.val[p];
    }
    rc = OLE_OK;
done:
    if (rc) OLE_ERR(err, errlen, "out of memory assembling %d DOFs", m->n_dof);
    ole_csc_free(&K);
    ole_csc_free(&M);
    ole_csc_free(&Ms);
    free(on);
    free(f);
    free(map);
    return rc;
}

int ole_model_compile(const ole_desc *d, ole_model **out, char *err, size_t errlen)
{
    ole_model *m = calloc(1, sizeof *m);
    int rc = OLE_ENUM;
    *out = NULL;
    if (!m || copy_desc(&m->desc, d)) { OLE_ERR(err, errlen, "out of memory"); goto fail; }
    if ((rc = ole_rgeom_before_mesh(m, err, errlen)) || (rc = ole_mesh_build(m, err, errlen))
        || (rc = ole_rgeom_after_mesh(m, err, errlen)))
        goto fail;
    m->y_static = calloc(2 * (size_t)m->n_nodes, sizeof *m->y_static);
    m->keep = calloc(2 * (size_t)m->n_nodes, sizeof *m->keep);
    m->steady_arm_force_N = calloc((size_t)m->n_masts, sizeof *m->steady_arm_force_N);
    m->support_reaction_N = calloc((size_t)m->n_masts, sizeof *m->support_reaction_N);
    m->end_reaction_N = calloc(2 * (size_t)m->n_wires, sizeof *m->end_reaction_N);
    if (!m->y_static || !m->keep || !m->steady_arm_force_N || !m->support_reaction_N || !m->end_reaction_N) {
        rc = OLE_ENUM;
        OLE_ERR(err, errlen, "out of memory");
        goto fail;
    }
    if ((rc = ole_static_solve(m, err, errlen)) || (rc = ole_rgeom_surface(m, err, errlen))) goto fail;
    if ((rc = dynamic_matrices(m, err, errlen))) goto fail;
    double T = 0.0, rho = 0.0;   /* the contact wires together (one: its own sqrt(T / rho)) */
    for (int w = 0; w < m->n_cw; w++) { T += m->wires[w].w.tension_N; rho += m->wires[w].w.mass_kg_m; }
    m->wave_speed_m_s = sqrt(T / rho);
    *out = m;
    return OLE_OK;
fail:
    ole_model_free(m);
    return rc ? rc : OLE_ENUM;
}

void ole_model_free(ole_model *m)
{
    if (!m) return;
    free(m->desc.spans);
    free(m->desc.masses);
    free(m->desc.irreg_x_m);
    free(m->desc.irreg_h_m);
    ole_psd_def_free(&m->desc.random_geometry.psd);
    for (int p = 0; p < OLE_MAX_PANTO; p++) ole_base_def_free(&m->desc.panto[p].base);
    ole_rgeom_free(m->rg);
    free(m->nodes);
    free(m->wires);
    free(m->mass_node);
    free(m->end_reaction_N);
    free(m->mast_x_m);
    free(m->mast_node_c);
    free(m->droppers);
    ole_csc_free(&m->M);
    ole_csc_free(&m->K);
    ole_csc_free(&m->C);
    free(m->y_static);
    free(m->keep);
    free(m->steady_arm_force_N);
    free(m->support_reaction_N);
    free(m);
}
