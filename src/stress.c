/* stress.c: bending of the wires from the finite elements themselves: the cubic
 * Hermite element's second derivative w''(xi) = [(12 xi - 6) u_i + h (6 xi - 4) r_i
 * + (6 - 12 xi) u_j + h (6 xi - 2) r_j] / h^2, and the contact wire's
 * longitudinal stress at its bottom fibre sigma = T/A + E c w'' (Euler-Bernoulli;
 * w up +, so a sagging curvature w'' > 0 stretches the bottom fibre).  The recovered
 * curvature (what the outputs use) refits each element to the tensioned beam's own
 * solution of EI w'''' - T w'' = -q: w = q s^2 / 2T + a + b s + lambda^2 (c e^(-s/lambda)
 * + d e^(-(h-s)/lambda)), lambda = sqrt(EI / T), through the element's end values. */
#include <math.h>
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

/* solve the 4x4 system A x = b in place (partial pivoting); 0 when singular */
static int solve4(double A[4][4], double b[4])
{
    for (int c = 0; c < 4; c++) {
        int p = c;
        for (int i = c + 1; i < 4; i++) if (fabs(A[i][c]) > fabs(A[p][c])) p = i;
        if (A[p][c] == 0.0) return 0;
        for (int j = 0; j < 4; j++) { double t = A[c][j]; A[c][j] = A[p][j]; A[p][j] = t; }
        double t = b[c]; b[c] = b[p]; b[p] = t;
        for (int i = c + 1; i < 4; i++) {
            double f = A[i][c] / A[c][c];
            for (int j = c; j < 4; j++) A[i][j] -= f * A[c][j];
            b[i] -= f * b[c];
        }
    }
    for (int c = 3; c >= 0; c--) {
        for (int j = c + 1; j < 4; j++) b[c] -= A[c][j] * b[j];
        b[c] /= A[c][c];
    }
    return 1;
}

/* w'' at the end xi (0 or 1) of an element of length h with end values q, distributed
 * load qT = q / T (1/m) and boundary layer lam, from the tensioned beam's exact solution */
static double tension_curv(double h, double lam, double qT, double xi, const double q[4])
{
    double E = exp(-h / lam), l2 = lam * lam;
    double A[4][4] = { { 1, 0, l2, l2 * E }, { 0, 1, -lam, lam * E }, { 1, h, l2 * E, l2 }, { 0, 1, -lam * E, lam } };
    double b[4] = { q[0], q[1], q[2] - 0.5 * qT * h * h, q[3] - qT * h };
    if (!solve4(A, b)) return hermite_curv(h, xi, q);
    return qT + (xi == 0.0 ? b[2] + b[3] * E : b[2] * E + b[3]);
}

double ole_node_curvature_recovered(const ole_model *m, int i, const double *u)
{
    const ole_wire_def *w = m->nodes[i].wire == OLE_WIRE_CONTACT ? &m->desc.contact : &m->desc.messenger;
    if (!(w->EI_Nm2 > 0) || !(w->tension_N > 0)) return ole_node_curvature(m, i, u);
    double lam = sqrt(w->EI_Nm2 / w->tension_N), qT = u ? 0.0 : w->mass_kg_m * m->desc.gravity_m_s2 / w->tension_N;
    int first, end, n = 0;
    ole_mesh_wire_range(m, m->nodes[i].wire, &first, &end);
    double sum = 0, q[4];
    for (int side = -1; side <= 1; side += 2) {
        int j = i + side;
        if (j < first || j >= end) continue;
        int a = side < 0 ? j : i, b = side < 0 ? i : j;
        double h = m->nodes[b].x_m - m->nodes[a].x_m, xi = side < 0 ? 1.0 : 0.0;
        nodal(m, a, u, &q[0], &q[1]);
        nodal(m, b, u, &q[2], &q[3]);
        /* a boundary layer much longer than the element: the cubic is already exact enough */
        sum += h < 1e-2 * lam ? hermite_curv(h, xi, q) : tension_curv(h, lam, qT, xi, q);
        n++;
    }
    return n ? sum / n : 0.0;
}
