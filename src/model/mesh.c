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
#include "model/wires.h"

#define X_EPS 1e-9   /* m: key points closer than this are one node */
#define OLE_MESH_MAX_NODES 2e8   /* both wires; far beyond any machine's memory (3 kB a node) */

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* key points of model wire w: its ends, the masts it passes, its droppers' ends, the clamps on it, its
 * lumped masses (mass_wire: each mass's wire); a twin contact wire also the contact wire's dropper clamps.
 * With more than two wires every wire gets every wire's key points inside its extent: the wires' nodes
 * then lie at the same x, which keeps the band of the DOFs numbered along the line narrowest (mesh.c's
 * numbering: 2 DOFs a node, the element couplings reach 2 n_wires + 1 rows) */
static double *wire_keys(const ole_model *m, int w, const int *mass_wire, int *nk)
{
    const ole_desc *d = &m->desc;
    const ole_model_wire *mw = &m->wires[w];
    int cap = 2 + m->n_masts + 2 * m->n_wires + d->n_masses + m->n_droppers, all = m->n_wires > 2;
    double *k = malloc(sizeof *k * (size_t)cap), a = mw->x0_m - X_EPS, b = mw->x1_m + X_EPS;
    if (!k) return NULL;
    int n = 0;
    k[n++] = mw->x0_m;
    k[n++] = mw->x1_m;
    for (int s = 0; s < m->n_masts; s++)
        if (m->mast_x_m[s] >= a && m->mast_x_m[s] <= b) k[n++] = m->mast_x_m[s];
    for (int i = 0; i < m->n_droppers; i++) {
        const ole_dropper *dr = &m->droppers[i];
        if (dr->wire_lo == w || dr->wire_up == w || (mw->role == OLE_ROLE_CONTACT && dr->wire_lo == 0) ||
            (all && dr->x_m >= a && dr->x_m <= b)) k[n++] = dr->x_m;
    }
    for (int v = 0; v < m->n_wires; v++)
        for (int e = 0; e < 2; e++) {
            double xe = e ? m->wires[v].x1_m : m->wires[v].x0_m;
            if ((m->wires[v].end[e] == OLE_END_CLAMPED && m->wires[v].end_wire[e] == w) || (all && v != w && xe >= a && xe <= b))
                k[n++] = xe;
        }
    for (int i = 0; i < d->n_masses; i++)
        if (mass_wire[i] == w || (all && d->masses[i].x_m >= a && d->masses[i].x_m <= b)) k[n++] = d->masses[i].x_m;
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

static int fill_nodes(ole_node *nodes, int wire, int first, const double *k, int nk, double hmax)
{
    int n = 0;
    for (int i = 0; i + 1 < nk; i++) {
        int ne = (int)ceil((k[i + 1] - k[i]) / hmax - 1e-9);
        if (ne < 1) ne = 1;
        for (int e = 0; e < ne; e++) {
            nodes[n].wire = wire;
            nodes[n].x_m = k[i] + (k[i + 1] - k[i]) * e / ne;
            nodes[n].tie = first + n;
            n++;
        }
    }
    nodes[n].wire = wire;
    nodes[n].x_m = k[nk - 1];
    nodes[n].tie = first + n;
    return n + 1;
}

void ole_mesh_wire_range(const ole_model *m, int wire, int *first, int *end)
{
    *first = m->wires[wire].first;
    *end = m->wires[wire].end_node;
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
    return ole_wire_element(m, 0, x_m, ni, nj, N);
}

int ole_wire_element(const ole_model *m, int wire, double x_m, int *ni, int *nj, double N[4])
{
    int i = node_at_or_before(m, wire, x_m), end = m->wires[wire].end_node;
    if (i >= end - 1) i = end - 2;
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

/* every dropper's end nodes; the twin contact wires' ties at the contact wire's dropper clamps and steady
 * arms, the stitch wires' at their clamps; no two droppers on one point of their lower wire */
static int place_droppers(ole_model *m, char *err, size_t errlen)
{
    for (int i = 0; i < m->n_droppers; i++) {
        ole_dropper *dr = &m->droppers[i];
        dr->node_c = ole_mesh_find_node(m, dr->wire_lo, dr->x_m);
        dr->node_m = ole_mesh_find_node(m, dr->wire_up, dr->x_m);
        for (int w = 1; dr->wire_lo == 0 && w < m->n_cw; w++) m->nodes[ole_mesh_find_node(m, w, dr->x_m)].tie = dr->node_c;
        if (i > 0 && dr->node_c == m->droppers[i - 1].node_c)
            return OLE_ERR(err, errlen, "two droppers meet the %s wire at x = %.3f m: give them different positions",
                           m->wires[dr->wire_lo].name, dr->x_m), OLE_EINPUT;
    }
    for (int s = 1; s + 1 < m->n_masts; s++)
        for (int w = 1; w < m->n_cw; w++) m->nodes[ole_mesh_find_node(m, w, m->mast_x_m[s])].tie = m->mast_node_c[s];
    for (int w = 0; w < m->n_wires; w++)
        for (int e = 0; e < 2; e++) {
            const ole_model_wire *mw = &m->wires[w];
            if (mw->end[e] != OLE_END_CLAMPED) continue;
            double x = e ? mw->x1_m : mw->x0_m;
            m->nodes[e ? mw->end_node - 1 : mw->first].tie = ole_mesh_find_node(m, mw->end_wire[e], x);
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
        if (s < d->n_spans) x += d->spans[s].length_m;
    }
    return OLE_OK;
}

/* the nodes in DOF order: by x, and where several wires have a node at one x (within X_EPS) the
 * wires in their order but the messenger last (the top wire: a stitch wire's clamp on it and an
 * auxiliary messenger's droppers then reach across the fewest rows), so every element, dropper and
 * clamp couples DOFs a few places apart */
typedef struct { double x; int wire, node; } node_key;

static int cmp_node_key(const void *a, const void *b)
{
    const node_key *p = a, *q = b;
    if (p->x != q->x) return p->x < q->x ? -1 : 1;
    if (p->wire != q->wire) return p->wire < q->wire ? -1 : 1;
    return (p->node > q->node) - (p->node < q->node);
}

static int key_before(const node_key *p, const node_key *q)
{
    return p->wire < q->wire || (p->wire == q->wire && p->node < q->node);
}

static node_key *dof_order(const ole_model *m)
{
    node_key *o = malloc(sizeof *o * (size_t)(m->n_nodes ? m->n_nodes : 1));
    if (!o) return NULL;
    for (int i = 0; i < m->n_nodes; i++)
        o[i] = (node_key){ m->nodes[i].x_m, m->nodes[i].wire == m->wire_msg ? m->n_wires : m->nodes[i].wire, i };
    qsort(o, (size_t)m->n_nodes, sizeof *o, cmp_node_key);
    for (int a = 0; a < m->n_nodes; ) {   /* nodes within X_EPS of a run's first: one point, by wire */
        int b = a + 1;
        while (b < m->n_nodes && o[b].x - o[a].x <= X_EPS) b++;
        for (int i = a + 1; i < b; i++)
            for (int j = i; j > a && key_before(&o[j], &o[j - 1]); j--) { node_key t = o[j]; o[j] = o[j - 1]; o[j - 1] = t; }
        a = b;
    }
    return o;
}

/* is node i's vertical displacement fixed: an anchored end of its wire, or a fixed support of the messenger */
static int node_fixed(const ole_model *m, int i, int *ms)
{
    const ole_node *nd = &m->nodes[i];
    const ole_model_wire *w = &m->wires[nd->wire];
    if ((i == w->first && w->end[0] == OLE_END_ANCHORED) || (i == w->end_node - 1 && w->end[1] == OLE_END_ANCHORED)) return 1;
    if (w->role != OLE_ROLE_MESSENGER || m->desc.messenger_support_stiffness_N_m > 0.0) return 0;
    while (*ms < m->n_masts && m->mast_x_m[*ms] < nd->x_m - X_EPS) ++*ms;   /* masts and nodes both by x */
    return *ms < m->n_masts && fabs(nd->x_m - m->mast_x_m[*ms]) <= X_EPS;
}

/* the DOFs at one point of several wires (pt: its nodes) where some are clamped together: numbered in the
 * order of the slots they hold that reaches least far (the widest coupling of one of them to any DOF, its
 * wires' elements and its droppers), every order of at most 6 DOFs tried.  A clamp shares one displacement
 * between wires: which neighbours it reaches depends on the wires, e.g. a stitch wire's start clamp
 * reaches the next point, its end clamp the last one */
#define PT_MAX 6
static int pt_reach(const ole_model *m, const node_key *pt, int np, const int *dof, const int *num, int nd)
{
    int reach = 0;
    for (int q = 0; q < np; q++) {
        int i = pt[q].node;
        const ole_model_wire *w = &m->wires[m->nodes[i].wire];
        int mine[2] = { m->nodes[m->nodes[i].tie].dof_u, m->nodes[i].dof_r };
        for (int j = i - 1; j <= i + 1; j++) {   /* the node itself and its elements' other ends */
            if (j < w->first || j >= w->end_node) continue;
            int other[2] = { m->nodes[m->nodes[j].tie].dof_u, m->nodes[j].dof_r };
            for (int a = 0; a < 2; a++)
                for (int b = 0; b < 2; b++) {
                    if (mine[a] < 0 || other[b] < 0) continue;
                    int x = mine[a], y = other[b];
                    int x0 = x, y0 = y;
                    for (int k = 0; k < nd; k++) { if (dof[k] == x0) x = num[k]; if (dof[k] == y0) y = num[k]; }
                    if (abs(x - y) > reach) reach = abs(x - y);
                }
        }
    }
    return reach;
}

static void tighten_point(ole_model *m, const node_key *pt, int np)
{
    int dof[PT_MAX], nd = 0;
    for (int q = 0; q < np; q++) {
        const ole_node *nd_ = &m->nodes[pt[q].node];
        int cand[2] = { nd_->tie == pt[q].node ? nd_->dof_u : -1, nd_->dof_r };
        for (int c = 0; c < 2; c++)
            if (cand[c] >= 0) { if (nd == PT_MAX) return; dof[nd++] = cand[c]; }
    }
    int perm[PT_MAX], best[PT_MAX], num[PT_MAX], best_reach = 1 << 30;
    for (int k = 0; k < nd; k++) perm[k] = dof[k];   /* dof[] is ascending: the slots in order, the current one first */
    for (;;) {   /* every permutation of the slots (lexicographic order, the current one first) */
        for (int k = 0; k < nd; k++) num[k] = perm[k];
        int r = pt_reach(m, pt, np, dof, num, nd);
        if (r < best_reach) { best_reach = r; memcpy(best, perm, sizeof best); }
        int i = nd - 2;
        while (i >= 0 && perm[i] >= perm[i + 1]) i--;
        if (i < 0) break;
        int j = nd - 1;
        while (perm[j] <= perm[i]) j--;
        int t = perm[i]; perm[i] = perm[j]; perm[j] = t;
        for (int a = i + 1, b = nd - 1; a < b; a++, b--) { t = perm[a]; perm[a] = perm[b]; perm[b] = t; }
    }
    for (int q = 0; q < np; q++) {   /* renumber the point's nodes (a clamp's nodes are all at it): dof[k] -> best[k] */
        ole_node *x = &m->nodes[pt[q].node];
        for (int k = 0; k < nd; k++) if (x->dof_u == dof[k]) { x->dof_u = best[k]; break; }
        for (int k = 0; k < nd; k++) if (x->dof_r == dof[k]) { x->dof_r = best[k]; break; }
    }
}

/* dynamic DOF numbering: anchored ends and fixed messenger supports constrained, a clamped node on its
 * owner's displacement.  The wires' nodes are numbered together in order of x (dof_order), so the
 * matrices are narrow-banded: a band factor of the dynamic matrices has no fill outside that band. */
static int number_dofs(ole_model *m)
{
    node_key *o = dof_order(m);
    int n = 0, ms = 0;
    if (!o) return OLE_ENUM;
    for (int q = 0; q < m->n_nodes; q++) {
        int i = o[q].node;
        ole_node *nd = &m->nodes[i];
        int fixed = m->wires[nd->wire].role == OLE_ROLE_MESSENGER ? node_fixed(m, i, &ms) : node_fixed(m, i, &(int){ 0 });
        nd->dof_u = fixed || nd->tie != i ? -1 : n++;
        nd->dof_r = n++;
    }
    for (int i = 0; i < m->n_nodes; i++)
        if (m->nodes[i].tie != i) m->nodes[i].dof_u = m->nodes[m->nodes[i].tie].dof_u;
    m->n_dof = n;
    for (int a = 0; a < m->n_nodes; ) {   /* the points where wires are clamped together */
        int b = a + 1, tied = m->nodes[o[a].node].tie != o[a].node;
        while (b < m->n_nodes && o[b].x - o[a].x <= X_EPS) tied |= m->nodes[o[b].node].tie != o[b].node, b++;
        if (tied) tighten_point(m, o + a, b - a);
        a = b;
    }
    free(o);
    return OLE_OK;
}

/* each extra lumped mass's wire (ole_wire_of_def) and node */
static int place_masses(ole_model *m, int **mass_wire, char *err, size_t errlen)
{
    const ole_desc *d = &m->desc;
    *mass_wire = malloc(sizeof **mass_wire * (size_t)(d->n_masses + 1));
    m->mass_node = malloc(sizeof *m->mass_node * (size_t)(d->n_masses + 1));
    if (!*mass_wire || !m->mass_node) return OLE_ERR(err, errlen, "out of memory"), OLE_ENUM;
    for (int i = 0; i < d->n_masses; i++) {
        (*mass_wire)[i] = ole_wire_of_def(m, d->masses[i].wire, d->masses[i].x_m);
        if ((*mass_wire)[i] < 0)
            return OLE_ERR(err, errlen, "lumped mass %d: no wire of its kind at x = %.3f m", i + 1, d->masses[i].x_m),
                   OLE_EINPUT;
    }
    return OLE_OK;
}

int ole_mesh_build(ole_model *m, char *err, size_t errlen)
{
    double hmax = m->desc.element_max_m, est = ole_desc_mesh_nodes(&m->desc);
    if (!(est <= OLE_MESH_MAX_NODES)) {   /* node counts are ints: refuse before they overflow */
        OLE_ERR(err, errlen, "the mesh would have %.3g nodes, more than %.0f: fewer spans or a longer "
                "simulation.element_max_m", est, OLE_MESH_MAX_NODES);
        return OLE_EINPUT;
    }
    int *mass_wire = NULL, rc = ole_wires_build(m, err, errlen);
    if (!rc) rc = build_masts(m, err, errlen);
    if (!rc) rc = ole_droppers_list(m, err, errlen);
    if (!rc) rc = place_masses(m, &mass_wire, err, errlen);
    double **keys = rc ? NULL : calloc((size_t)m->n_wires, sizeof *keys);
    int *nk = rc ? NULL : calloc((size_t)m->n_wires, sizeof *nk);
    if (!rc && (!keys || !nk)) { rc = OLE_ENUM; OLE_ERR(err, errlen, "out of memory"); }
    m->n_nodes = 0;
    for (int w = 0; !rc && w < m->n_wires; w++) {
        if (!(keys[w] = wire_keys(m, w, mass_wire, &nk[w]))) { rc = OLE_ENUM; OLE_ERR(err, errlen, "out of memory"); break; }
        m->wires[w].first = m->n_nodes;
        m->n_nodes += count_nodes(keys[w], nk[w], hmax);
        m->wires[w].end_node = m->n_nodes;
        if (w + 1 == m->n_cw) m->n_nodes_c = m->n_nodes;
    }
    if (!rc && !(m->nodes = calloc((size_t)m->n_nodes, sizeof *m->nodes))) {
        rc = OLE_ENUM;
        OLE_ERR(err, errlen, "out of memory: %d nodes", m->n_nodes);
    }
    for (int w = 0; !rc && w < m->n_wires; w++)
        fill_nodes(m->nodes + m->wires[w].first, w, m->wires[w].first, keys[w], nk[w], hmax);
    if (!rc) {
        for (int s = 0; s < m->n_masts; s++) m->mast_node_c[s] = ole_mesh_find_node(m, 0, m->mast_x_m[s]);
        for (int i = 0; i < m->desc.n_masses; i++) m->mass_node[i] = ole_mesh_find_node(m, mass_wire[i], m->desc.masses[i].x_m);
        rc = place_droppers(m, err, errlen);
    }
    if (!rc && number_dofs(m)) { rc = OLE_ENUM; OLE_ERR(err, errlen, "out of memory"); }
    for (int w = 0; keys && w < m->n_wires; w++) free(keys[w]);
    free(keys);
    free(nk);
    free(mass_wire);
    return rc;
}
