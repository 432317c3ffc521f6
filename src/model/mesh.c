/* mesh.c: the finite-element mesh of the catenary.  Nodes lie exactly at the
 * masts, the droppers and the lumped masses of each wire, and the intervals
 * between them are cut into equal elements no longer than element_max_m.
 * Each node carries a vertical displacement and a rotation (Hermite beam).
 * Dynamic DOFs: all but the vertical displacement of fixed supports. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "base/error.h"
#include "model/mesh.h"

#define X_EPS 1e-9   /* m: key points closer than this are one node */
#define OLE_MESH_MAX_NODES 2e8   /* both wires; far beyond any machine's memory (3 kB a node) */

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* key points of a wire: masts, droppers, lumped masses on that wire */
static double *wire_keys(const ole_model *m, int wire, int *nk)
{
    const ole_desc *d = &m->desc;
    int cap = d->n_spans + 1 + d->n_masses;
    for (int s = 0; s < d->n_spans; s++) cap += d->spans[s].n_droppers;
    double *k = malloc(sizeof *k * (size_t)cap);
    if (!k) return NULL;
    int n = 0;
    double x0 = 0.0;
    for (int s = 0; s < d->n_spans; s++) {
        k[n++] = x0;
        for (int j = 0; j < d->spans[s].n_droppers; j++) k[n++] = x0 + d->spans[s].dropper_x_m[j];
        x0 += d->spans[s].length_m;
    }
    k[n++] = x0;
    for (int i = 0; i < d->n_masses; i++)
        if ((int)d->masses[i].wire == wire) k[n++] = d->masses[i].x_m;
    qsort(k, (size_t)n, sizeof *k, cmp_double);
    int u = 0;
    for (int i = 0; i < n; i++)
        if (u == 0 || k[i] - k[u - 1] > X_EPS) k[u++] = k[i];
    *nk = u;
    return k;
}

/* number of nodes a wire gets between its key points */
static int count_nodes(const double *k, int nk, double hmax)
{
    int n = 1;
    for (int i = 0; i + 1 < nk; i++) n += (int)ceil((k[i + 1] - k[i]) / hmax - 1e-9);
    return n;
}

static int fill_nodes(ole_node *nodes, int wire, const double *k, int nk, double hmax)
{
    int n = 0;
    for (int i = 0; i + 1 < nk; i++) {
        int ne = (int)ceil((k[i + 1] - k[i]) / hmax - 1e-9);
        if (ne < 1) ne = 1;
        for (int e = 0; e < ne; e++) {
            nodes[n].wire = wire;
            nodes[n].x_m = k[i] + (k[i + 1] - k[i]) * e / ne;
            n++;
        }
    }
    nodes[n].wire = wire;
    nodes[n].x_m = k[nk - 1];
    return n + 1;
}

void ole_mesh_wire_range(const ole_model *m, int wire, int *first, int *end)
{
    *first = wire == OLE_WIRE_CONTACT ? 0 : m->n_nodes_c;
    *end = wire == OLE_WIRE_CONTACT ? m->n_nodes_c : m->n_nodes;
}

/* binary search: last node of the wire with x <= x_m */
static int node_at_or_before(const ole_model *m, int wire, double x_m)
{
    int lo, hi;
    ole_mesh_wire_range(m, wire, &lo, &hi);
    hi--;
    if (x_m <= m->nodes[lo].x_m) return lo;
    if (x_m >= m->nodes[hi].x_m) return hi;
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (m->nodes[mid].x_m <= x_m) lo = mid; else hi = mid;
    }
    return lo;
}

int ole_mesh_find_node(const ole_model *m, int wire, double x_m)
{
    int i = node_at_or_before(m, wire, x_m);
    int first, end;
    ole_mesh_wire_range(m, wire, &first, &end);
    if (fabs(m->nodes[i].x_m - x_m) <= X_EPS) return i;
    if (i + 1 < end && fabs(m->nodes[i + 1].x_m - x_m) <= X_EPS) return i + 1;
    return -1;
}

void ole_hermite(double s, double h, double N[4])
{
    double xi = s / h, xi2 = xi * xi, xi3 = xi2 * xi;
    N[0] = 1.0 - 3.0 * xi2 + 2.0 * xi3;
    N[1] = h * (xi - 2.0 * xi2 + xi3);
    N[2] = 3.0 * xi2 - 2.0 * xi3;
    N[3] = h * (xi3 - xi2);
}

int ole_contact_element(const ole_model *m, double x_m, int *ni, int *nj, double N[4])
{
    int i = node_at_or_before(m, OLE_WIRE_CONTACT, x_m);
    if (i >= m->n_nodes_c - 1) i = m->n_nodes_c - 2;
    double h = m->nodes[i + 1].x_m - m->nodes[i].x_m;
    double s = x_m - m->nodes[i].x_m;
    if (s < 0) s = 0;
    if (s > h) s = h;
    ole_hermite(s, h, N);
    *ni = i;
    *nj = i + 1;
    return 0;
}

static double dof_value(const double *u, int dof) { return dof >= 0 ? u[dof] : 0.0; }

double ole_wire_disp(const ole_model *m, int wire, double x_m, const double *u)
{
    int i = node_at_or_before(m, wire, x_m), first, end;
    ole_mesh_wire_range(m, wire, &first, &end);
    if (i >= end - 1) i = end - 2;
    const ole_node *a = &m->nodes[i], *b = &m->nodes[i + 1];
    double N[4], h = b->x_m - a->x_m, s = x_m - a->x_m;
    ole_hermite(s < 0 ? 0 : (s > h ? h : s), h, N);
    return N[0] * dof_value(u, a->dof_u) + N[1] * dof_value(u, a->dof_r) +
           N[2] * dof_value(u, b->dof_u) + N[3] * dof_value(u, b->dof_r);
}

static int build_droppers(ole_model *m, char *err, size_t errlen)
{
    const ole_desc *d = &m->desc;
    int n = 0;
    for (int s = 0; s < d->n_spans; s++) n += d->spans[s].n_droppers;
    m->droppers = calloc((size_t)(n ? n : 1), sizeof *m->droppers);
    if (!m->droppers) return OLE_ERR(err, errlen, "out of memory"), OLE_ENUM;
    double x0 = 0.0;
    for (int s = 0; s < d->n_spans; s++) {
        const ole_span_def *sp = &d->spans[s];
        for (int k = 0; k < sp->n_droppers; k++) {
            ole_dropper *dr = &m->droppers[m->n_droppers++];
            dr->span = s;
            dr->k = k;
            dr->x_m = x0 + sp->dropper_x_m[k];
            dr->node_c = ole_mesh_find_node(m, OLE_WIRE_CONTACT, dr->x_m);
            dr->node_m = ole_mesh_find_node(m, OLE_WIRE_MESSENGER, dr->x_m);
            dr->stiffness_N_m = d->dropper_stiffness_N_m;
            dr->missing = sp->dropper_missing[k];
            dr->length_m = sp->dropper_len_m[k];  /* NAN unless overridden */
        }
        x0 += sp->length_m;
    }
    return OLE_OK;
}

static int build_masts(ole_model *m, char *err, size_t errlen)
{
    const ole_desc *d = &m->desc;
    m->n_masts = d->n_spans + 1;
    m->mast_x_m = malloc(sizeof *m->mast_x_m * (size_t)m->n_masts);
    m->mast_node_c = malloc(sizeof *m->mast_node_c * (size_t)m->n_masts);
    if (!m->mast_x_m || !m->mast_node_c) return OLE_ERR(err, errlen, "out of memory"), OLE_ENUM;
    double x = 0.0;
    for (int s = 0; s <= d->n_spans; s++) {
        m->mast_x_m[s] = x;
        m->mast_node_c[s] = ole_mesh_find_node(m, OLE_WIRE_CONTACT, x);
        if (s < d->n_spans) x += d->spans[s].length_m;
    }
    return OLE_OK;
}

/* dynamic DOF numbering: contact wire ends and fixed messenger supports constrained.
 * The two wires' nodes are numbered together in order of x (the contact wire first
 * where both have a node), so every element, dropper and clamp couples DOFs a few
 * places apart: the matrices are narrow-banded and an envelope Cholesky factor of
 * the dynamic matrices has no fill outside that band (envelope.c). */
static void number_dofs(ole_model *m)
{
    int n = 0, ic = 0, im = m->n_nodes_c, ms = 0;
    double L = m->mast_x_m[m->n_masts - 1];
    while (ic < m->n_nodes_c || im < m->n_nodes) {
        int take_c = im >= m->n_nodes || (ic < m->n_nodes_c && m->nodes[ic].x_m <= m->nodes[im].x_m + X_EPS);
        ole_node *nd = &m->nodes[take_c ? ic++ : im++];
        int fixed = 0;
        if (nd->wire == OLE_WIRE_CONTACT)
            fixed = fabs(nd->x_m) <= X_EPS || fabs(nd->x_m - L) <= X_EPS;
        else if (m->desc.messenger_support_stiffness_N_m <= 0.0) {   /* masts and nodes both by x */
            while (ms < m->n_masts && m->mast_x_m[ms] < nd->x_m - X_EPS) ms++;
            fixed = ms < m->n_masts && fabs(nd->x_m - m->mast_x_m[ms]) <= X_EPS;
        }
        nd->dof_u = fixed ? -1 : n++;
        nd->dof_r = n++;
    }
    m->n_dof = n;
}

int ole_mesh_build(ole_model *m, char *err, size_t errlen)
{
    int nkc, nkm;
    double hmax = m->desc.element_max_m, est = ole_desc_mesh_nodes(&m->desc);
    if (!(est <= OLE_MESH_MAX_NODES)) {   /* node counts are ints: refuse before they overflow */
        OLE_ERR(err, errlen, "the mesh would have %.3g nodes, more than %.0f: fewer spans or a longer "
                "simulation.element_max_m", est, OLE_MESH_MAX_NODES);
        return OLE_EINPUT;
    }
    double *kc = wire_keys(m, OLE_WIRE_CONTACT, &nkc);
    double *km = wire_keys(m, OLE_WIRE_MESSENGER, &nkm);
    int rc = OLE_OK;
    if (!kc || !km) { rc = OLE_ENUM; OLE_ERR(err, errlen, "out of memory"); goto done; }
    m->n_nodes_c = count_nodes(kc, nkc, hmax);
    m->n_nodes = m->n_nodes_c + count_nodes(km, nkm, hmax);
    m->nodes = calloc((size_t)m->n_nodes, sizeof *m->nodes);
    if (!m->nodes) { rc = OLE_ENUM; OLE_ERR(err, errlen, "out of memory: %d nodes", m->n_nodes); goto done; }
    fill_nodes(m->nodes, OLE_WIRE_CONTACT, kc, nkc, hmax);
    fill_nodes(m->nodes + m->n_nodes_c, OLE_WIRE_MESSENGER, km, nkm, hmax);
    rc = build_masts(m, err, errlen);
    if (!rc) rc = build_droppers(m, err, errlen);
    if (!rc) number_dofs(m);
done:
    free(kc);
    free(km);
    return rc;
}
