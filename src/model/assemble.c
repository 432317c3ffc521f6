/* assemble.c: sparse mass and stiffness of the catenary in compressed-column
 * form.  Wires are tensioned Euler-Bernoulli beams (cubic Hermite: bending
 * EI/h^3 matrix plus the geometric stiffness T/(30h) of the tension, consistent
 * mass rho*h/420), droppers linear springs between the wires, supports and
 * steady arms springs to ground, clamps and arms lumped masses.  The pattern
 * does not depend on which droppers are active (inactive ones add zeros). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "model/mesh.h"
#include "model/assemble.h"

int ole_trip_add(ole_triplets *t, int64_t i, int64_t j, double v)
{
    if (!t) return OLE_OK;   /* a matrix not asked for */
    if (t->nt == t->cap) {
        int64_t cap = t->cap ? 2 * t->cap : t->reserve > 1024 ? t->reserve : 1024;
        int64_t *ni = realloc(t->i, sizeof *ni * (size_t)cap);
        if (ni) t->i = ni;
        int64_t *nj = realloc(t->j, sizeof *nj * (size_t)cap);
        if (nj) t->j = nj;
        double *nv = realloc(t->v, sizeof *nv * (size_t)cap);
        if (nv) t->v = nv;
        if (!ni || !nj || !nv) return OLE_ENUM;
        t->cap = cap;
    }
    t->i[t->nt] = i;
    t->j[t->nt] = j;
    t->v[t->nt] = v;
    t->nt++;
    return OLE_OK;
}

void ole_trip_free(ole_triplets *t)
{
    free(t->i);
    free(t->j);
    free(t->v);
    memset(t, 0, sizeof *t);
}

static int csc_alloc(ole_csc *A, int64_t n, int64_t nnz)
{
    A->n = n;
    A->nnz = nnz;
    A->colptr = calloc((size_t)n + 1, sizeof *A->colptr);
    A->rowind = malloc(sizeof *A->rowind * (size_t)(nnz ? nnz : 1));
    A->val = malloc(sizeof *A->val * (size_t)(nnz ? nnz : 1));
    if (A->colptr && A->rowind && A->val) return OLE_OK;
    ole_csc_free(A);
    return OLE_ENUM;
}

/* A = sum of triplets: bucket by column, sort rows, merge duplicates */
int ole_csc_from_triplets(const ole_triplets *t, ole_csc *A)
{
    int64_t n = t->n;
    int64_t *cnt = calloc((size_t)n + 1, sizeof *cnt);
    int64_t *ord = malloc(sizeof *ord * (size_t)(t->nt ? t->nt : 1));
    int rc = OLE_ENUM;
    memset(A, 0, sizeof *A);
    if (!cnt || !ord) goto done;
    for (int64_t k = 0; k < t->nt; k++) cnt[t->j[k] + 1]++;
    for (int64_t j = 0; j < n; j++) cnt[j + 1] += cnt[j];
    {
        int64_t *pos = malloc(sizeof *pos * (size_t)(n ? n : 1));
        if (!pos) goto done;
        memcpy(pos, cnt, sizeof *pos * (size_t)n);
        for (int64_t k = 0; k < t->nt; k++) ord[pos[t->j[k]]++] = k;
        free(pos);
    }
    if (csc_alloc(A, n, t->nt)) goto done;
    int64_t nz = 0;
    for (int64_t j = 0; j < n; j++) {
        A->colptr[j] = nz;
        int64_t a = cnt[j], b = cnt[j + 1];
        for (int64_t p = a + 1; p < b; p++) {          /* insertion sort by row */
            int64_t k = ord[p], q = p;
            while (q > a && t->i[ord[q - 1]] > t->i[k]) { ord[q] = ord[q - 1]; q--; }
            ord[q] = k;
        }
        for (int64_t p = a; p < b; p++) {
            int64_t k = ord[p];
            if (nz > A->colptr[j] && A->rowind[nz - 1] == t->i[k]) A->val[nz - 1] += t->v[k];
            else { A->rowind[nz] = t->i[k]; A->val[nz] = t->v[k]; nz++; }
        }
    }
    A->colptr[n] = nz;
    A->nnz = nz;
    rc = OLE_OK;
done:
    free(cnt);
    free(ord);
    return rc;
}

int ole_csc_map(const ole_csc *A, const ole_csc *B, int64_t *map)
{
    if (A->n != B->n) return OLE_EINPUT;
    for (int64_t j = 0; j < A->n; j++) {
        int64_t q = B->colptr[j];
        for (int64_t p = A->colptr[j]; p < A->colptr[j + 1]; p++) {
            while (q < B->colptr[j + 1] && B->rowind[q] < A->rowind[p]) q++;
            if (q == B->colptr[j + 1] || B->rowind[q] != A->rowind[p]) return OLE_EINPUT;
            map[p] = q;
        }
    }
    return OLE_OK;
}

int ole_csc_sub(const ole_csc *A, const int *keep, int64_t n_keep, ole_csc *S)
{
    int64_t nz = 0;
    for (int64_t j = 0; j < A->n; j++) {
        if (keep[j] < 0) continue;
        for (int64_t p = A->colptr[j]; p < A->colptr[j + 1]; p++) nz += keep[A->rowind[p]] >= 0;
    }
    if (csc_alloc(S, n_keep, nz)) return OLE_ENUM;
    memset(S->colptr, 0, sizeof *S->colptr * (size_t)(n_keep + 1));
    for (int64_t j = 0; j < A->n; j++) {      /* keep[] may reorder: count per new column */
        if (keep[j] < 0) continue;
        for (int64_t p = A->colptr[j]; p < A->colptr[j + 1]; p++)
            if (keep[A->rowind[p]] >= 0) S->colptr[keep[j] + 1]++;
    }
    for (int64_t j = 0; j < n_keep; j++) S->colptr[j + 1] += S->colptr[j];
    for (int64_t j = 0; j < A->n; j++) {
        if (keep[j] < 0) continue;
        int64_t c = keep[j], a = S->colptr[c], q = a;
        for (int64_t p = A->colptr[j]; p < A->colptr[j + 1]; p++) {
            int64_t r = keep[A->rowind[p]];
            if (r < 0) continue;
            int64_t k = q++;                   /* insertion by row: columns are short */
            while (k > a && S->rowind[k - 1] > r) { S->rowind[k] = S->rowind[k - 1]; S->val[k] = S->val[k - 1]; k--; }
            S->rowind[k] = r;
            S->val[k] = A->val[p];
        }
    }
    return OLE_OK;
}

/* element matrices of a tensioned Hermite beam of length h */
static void beam_matrices(double h, double EI, double T, double rho, double Ke[16], double Me[16])
{
    double b = EI / (h * h * h), g = T / (30.0 * h), mm = rho * h / 420.0, h2 = h * h;
    const double kb[16] = { 12, 6 * h, -12, 6 * h,   6 * h, 4 * h2, -6 * h, 2 * h2,
                           -12, -6 * h, 12, -6 * h,  6 * h, 2 * h2, -6 * h, 4 * h2 };
    const double kg[16] = { 36, 3 * h, -36, 3 * h,   3 * h, 4 * h2, -3 * h, -h2,
                           -36, -3 * h, 36, -3 * h,  3 * h, -h2, -3 * h, 4 * h2 };
    const double me[16] = { 156, 22 * h, 54, -13 * h,      22 * h, 4 * h2, 13 * h, -3 * h2,
                            54, 13 * h, 156, -22 * h,      -13 * h, -3 * h2, -22 * h, 4 * h2 };
    for (int k = 0; k < 16; k++) {
        Ke[k] = b * kb[k] + g * kg[k];
        Me[k] = mm * me[k];
    }
}

/* full DOF of node i's vertical displacement: its clamp owner's (mesh.c: ole_node.tie) */
static int64_t full_u(const ole_model *m, int i) { return 2 * (int64_t)m->nodes[i].tie; }

static int add_wire(const ole_model *m, int wire, ole_triplets *tk, ole_triplets *tm, double *f)
{
    const ole_wire_def *w = &m->wires[wire].w;
    double g = m->desc.gravity_m_s2;
    int first, end, rc = 0;
    ole_mesh_wire_range(m, wire, &first, &end);
    for (int e = first; e + 1 < end; e++) {
        double h = m->nodes[e + 1].x_m - m->nodes[e].x_m, Ke[16], Me[16];
        beam_matrices(h, w->EI_Nm2, w->tension_N, w->mass_kg_m, Ke, Me);
        int64_t dof[4] = { full_u(m, e), 2 * e + 1, full_u(m, e + 1), 2 * e + 3 };
        for (int a = 0; a < 4; a++)
            for (int b = 0; b < 4; b++) {
                rc |= ole_trip_add(tk, dof[a], dof[b], Ke[4 * a + b]);
                rc |= ole_trip_add(tm, dof[a], dof[b], Me[4 * a + b]);
            }
        double q = -w->mass_kg_m * g;    /* N/m, consistent load */
        f[dof[0]] += q * h / 2;
        f[dof[1]] += q * h * h / 12;
        f[dof[2]] += q * h / 2;
        f[dof[3]] -= q * h * h / 12;
    }
    return rc;
}

static int add_point_mass(const ole_model *m, ole_triplets *tm, double *f, int node, double mass_kg, double g)
{
    int64_t u = full_u(m, node);
    f[u] -= mass_kg * g;
    return ole_trip_add(tm, u, u, mass_kg);
}

static int add_spring(const ole_model *m, ole_triplets *tk, int a, int b, double k)
{
    int64_t ua = full_u(m, a);
    int rc = ole_trip_add(tk, ua, ua, k);
    if (b < 0) return rc;
    int64_t ub = full_u(m, b);
    rc |= ole_trip_add(tk, ub, ub, k);
    rc |= ole_trip_add(tk, ua, ub, -k);
    rc |= ole_trip_add(tk, ub, ua, -k);
    return rc;
}

/* lumped masses: clamps and dropper weight (half at each end), steady arms, extra masses */
static int add_masses(const ole_model *m, ole_triplets *tm, double *f)
{
    const ole_desc *d = &m->desc;
    double g = d->gravity_m_s2;
    int rc = 0;
    for (int i = 0; i < m->n_droppers; i++) {
        const ole_dropper *dr = &m->droppers[i];
        if (dr->missing) continue;
        double half = 0.5 * dr->def.mass_kg_m * dr->static_len_m;
        rc |= add_point_mass(m, tm, f, dr->node_c, dr->def.clamp_lower_kg + half, g);
        rc |= add_point_mass(m, tm, f, dr->node_m, dr->def.clamp_upper_kg + half, g);
    }
    for (int s = 1; s + 1 < m->n_masts; s++)
        rc |= add_point_mass(m, tm, f, m->mast_node_c[s], d->steady_arm_mass_kg, g);
    for (int i = 0; i < d->n_masses; i++)
        rc |= add_point_mass(m, tm, f, m->mass_node[i], d->masses[i].mass_kg, g);
    return rc;
}

static int add_springs(const ole_model *m, const unsigned char *dropper_on, int dynamic, ole_triplets *tk)
{
    const ole_desc *d = &m->desc;
    int rc = 0;
    for (int i = 0; i < m->n_droppers; i++) {
        const ole_dropper *dr = &m->droppers[i];
        double on = dropper_on && dropper_on[i] && !dr->missing;
        rc |= add_spring(m, tk, dr->node_c, dr->node_m, on * dr->stiffness_N_m);
    }
    for (int s = 1; s + 1 < m->n_masts; s++)
        rc |= add_spring(m, tk, m->mast_node_c[s], -1, d->steady_arm_stiffness_N_m);
    for (int i = 0; dynamic && i < d->n_masses; i++)   /* insulators: about the static position */
        if (d->masses[i].stiffness_N_m > 0)
            rc |= add_spring(m, tk, m->mass_node[i], -1, d->masses[i].stiffness_N_m);
    if (d->messenger_support_stiffness_N_m > 0)
        for (int s = 0; s < m->n_masts; s++)
            rc |= add_spring(m, tk, ole_mesh_find_node(m, m->wire_msg, m->mast_x_m[s]), -1,
                             d->messenger_support_stiffness_N_m);
    return rc;
}

int ole_assemble_node_row(const ole_model *m, int node, int *dof, double *val)
{
    const ole_wire_def *w = &m->wires[m->nodes[node].wire].w;
    int first, end, n = 0;
    double acc[6] = { 0, 0, 0, 0, 0, 0 };   /* full DOFs 2 node - 2 .. 2 node + 3, summed in add_wire's element order */
    ole_mesh_wire_range(m, m->nodes[node].wire, &first, &end);
    for (int e = node - 1; e <= node; e++) {
        if (e < first || e + 1 >= end) continue;
        double h = m->nodes[e + 1].x_m - m->nodes[e].x_m, Ke[16], Me[16];
        beam_matrices(h, w->EI_Nm2, w->tension_N, w->mass_kg_m, Ke, Me);
        int a = e == node ? 0 : 2;   /* the node's displacement in the element */
        for (int b = 0; b < 4; b++) acc[2 * (e - node + 1) + b] += Ke[4 * a + b];
    }
    for (int j = 0; j < 6; j++) {
        int64_t full = 2 * (int64_t)node - 2 + j;
        if (full < 0 || full >= 2 * (int64_t)m->n_nodes || acc[j] == 0.0) continue;
        if (!(full & 1)) full = full_u(m, (int)(full / 2));   /* a neighbour clamped to another wire: its owner's */
        if (m->keep[full] < 0) continue;
        dof[n] = m->keep[full];
        val[n++] = acc[j];
    }
    return n;
}

int ole_assemble_full(const ole_model *m, const unsigned char *dropper_on, int dynamic, ole_csc *K, ole_csc *M,
                      double *f_grav)
{
    int64_t n = 2 * (int64_t)m->n_nodes;
    /* room for every entry at once (16 per element, 4 per spring): growing by doubling copied them about once over */
    int64_t ne = m->n_nodes + m->n_droppers + 3 * m->n_masts + m->desc.n_masses;
    ole_triplets tk = { .n = n, .reserve = 16 * ne + 64 }, tm = { .n = n, .reserve = 16 * ne + 64 };
    memset(f_grav, 0, sizeof *f_grav * (size_t)n);
    ole_triplets *pm = M ? &tm : NULL;
    int rc = 0;
    for (int w = 0; w < m->n_wires; w++) rc |= add_wire(m, w, &tk, pm, f_grav);
    rc |= add_masses(m, pm, f_grav);
    rc |= add_springs(m, dropper_on, dynamic, &tk);
    if (!rc) rc = ole_csc_from_triplets(&tk, K);
    if (!rc && M) rc = ole_csc_from_triplets(&tm, M);
    ole_trip_free(&tk);
    ole_trip_free(&tm);
    return rc ? OLE_ENUM : OLE_OK;
}
