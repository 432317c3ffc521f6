/* stress.c: bending of the wires from the finite elements themselves: the cubic
 * Hermite element's second derivative w''(xi) = [(12 xi - 6) u_i + h (6 xi - 4) r_i
 * + (6 - 12 xi) u_j + h (6 xi - 2) r_j] / h^2, and the contact wire's
 * longitudinal stress at its bottom fibre sigma = T/A + E c w'' (Euler-Bernoulli;
 * w up +, so a sagging curvature w'' > 0 stretches the bottom fibre). */
#include "mesh.h"
#include "stress.h"

/* w'' at xi in [0, 1] of an element of length h with end values q = (u_i, r_i, u_j, r_j) */
static double hermite_curv(double h, double xi, const double q[4])
{
    return ((12 * xi - 6) * q[0] + h * (6 * xi - 4) * q[1] + (6 - 12 * xi) * q[2] + h * (6 * xi - 2) * q[3]) / (h * h);
}

static double dof_or_zero(const double *u, int dof) { return dof >= 0 ? u[dof] : 0.0; }

static void nodal(const ole_model *m, int i, const double *u, double *w, double *r)
{
    if (u) { *w = dof_or_zero(u, m->nodes[i].dof_u); *r = dof_or_zero(u, m->nodes[i].dof_r); }
    else { *w = m->y_static[2 * i]; *r = m->y_static[2 * i + 1]; }
}

double ole_node_curvature(const ole_model *m, int i, const double *u)
{
    int first, end, n = 0;
    ole_mesh_wire_range(m, m->nodes[i].wire, &first, &end);
    double sum = 0, q[4];
    for (int side = -1; side <= 1; side += 2) {
        int j = i + side;
        if (j < first || j >= end) continue;
        int a = side < 0 ? j : i, b = side < 0 ? i : j;
        nodal(m, a, u, &q[0], &q[1]);
        nodal(m, b, u, &q[2], &q[3]);
        sum += hermite_curv(m->nodes[b].x_m - m->nodes[a].x_m, side < 0 ? 1.0 : 0.0, q);
        n++;
    }
    return n ? sum / n : 0.0;
}

int ole_stress_nodes(const ole_model *m, int *nodes)
{
    int n = 0;
    for (int i = 0; i < m->n_droppers; i++)
        if (!m->droppers[i].missing) { if (nodes) nodes[n] = m->droppers[i].node_c; n++; }
    for (int s = 1; s + 1 < m->n_masts; s++) { if (nodes) nodes[n] = m->mast_node_c[s]; n++; }
    return n;
}

int ole_curvature_dofs(const ole_model *m, int i, int *dofs)
{
    int first, end, n = 0;
    ole_mesh_wire_range(m, m->nodes[i].wire, &first, &end);
    for (int j = i - 1; j <= i + 1; j++) {
        if (j < first || j >= end) continue;
        if (m->nodes[j].dof_u >= 0) dofs[n++] = m->nodes[j].dof_u;
        if (m->nodes[j].dof_r >= 0) dofs[n++] = m->nodes[j].dof_r;
    }
    return n;
}
