/* stress.c: bending of the wires from the finite elements themselves: the cubic
 * Hermite element's second derivative w''(xi) = [(12 xi - 6) u_i + h (6 xi - 4) r_i
 * + (6 - 12 xi) u_j + h (6 xi - 2) r_j] / h^2, and the contact wire's
 * longitudinal stress at its bottom fibre sigma = T/A + E c w'' (Euler-Bernoulli;
 * w up +, so a sagging curvature w'' > 0 stretches the bottom fibre).  The recovered
 * curvature (what the outputs use) refits each element to the tensioned beam's own
 * solution of EI w'''' - T w'' = -q: w = q s^2 / 2T + a + b s + lambda^2 (c e^(-s/lambda)
 * + d e^(-(h-s)/lambda)), lambda = sqrt(EI / T), through the element's end values, plus
 * the free-space solution of a point load (a pantograph's contact force) on the element. */
#include <math.h>
#include "model/mesh.h"
#include "model/stress.h"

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

int ole_stress_nodes(const ole_model *m, int *nodes, int *what)
{
    int n = 0;
    for (int i = 0; i < m->n_droppers; i++)
        if (!m->droppers[i].missing && m->droppers[i].wire_lo == 0) {
            if (nodes) nodes[n] = m->droppers[i].node_c;
            if (what) what[n] = i;
            n++;
        }
    for (int s = 1; s + 1 < m->n_masts; s++) {
        if (nodes) nodes[n] = m->mast_node_c[s];
        if (what) what[n] = -1 - s;
        n++;
    }
    return n;
}

int ole_stitch_stress_nodes(const ole_model *m, int *nodes, int *what)
{
    int n = 0;
    for (int w = 0; w < m->n_wires; w++) {
        const ole_model_wire *mw = &m->wires[w];
        if (mw->role != OLE_ROLE_STITCH) continue;
        for (int i = mw->first; i < mw->end_node; i++) {   /* its clamps, its droppers' clamps, the support */
            int at = i == mw->first ? OLE_SLOC_CLAMP : i == mw->end_node - 1 ? OLE_SLOC_CLAMP
                   : fabs(m->nodes[i].x_m - m->mast_x_m[mw->mast]) < 1e-9 ? OLE_SLOC_SUPPORT : -1;
            for (int d = 0; at < 0 && d < m->n_droppers; d++)
                if (m->droppers[d].node_m == i && !m->droppers[d].missing) at = OLE_SLOC_DROPPER;
            if (at < 0) continue;
            if (nodes) nodes[n] = i;
            if (what) what[n] = at;
            n++;
        }
    }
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

/* the free-space solution of EI w'''' - T w'' = P delta(x - a) per unit P, beta = 1 / (2 sqrt(T EI)):
 * G(x) = -beta (lam^2 e^(-|x|/lam) + lam |x|), G' = -beta lam sgn(x) (1 - e^(-|x|/lam)), G'' = -beta e^(-|x|/lam) */
static void point_load(double x, double lam, double beta, double g[3])
{
    double e = exp(-fabs(x) / lam), sg = x < 0 ? -1.0 : 1.0;
    g[0] = -beta * (lam * lam * e + lam * fabs(x));
    g[1] = -beta * lam * sg * (1 - e);
    g[2] = -beta * e;
}

/* the point loads on element [xa, xb] (the node at its end of `side`): their particular
 * solutions taken out of the end values q, and returned, their curvature at the node; *any
 * (may be NULL) set when one lies on the element */
static double element_loads(double xa, double xb, double lam, double beta, int side, const double *load_x,
                            const double *load_N, int n_loads, double q[4], int *any)
{
    double extra = 0;
    for (int l = 0; l < n_loads; l++) {
        if (!(load_x[l] >= xa && load_x[l] <= xb) || load_N[l] == 0.0) continue;
        double ga[3], gb[3];
        point_load(xa - load_x[l], lam, beta, ga);
        point_load(xb - load_x[l], lam, beta, gb);
        q[0] -= load_N[l] * ga[0]; q[1] -= load_N[l] * ga[1];
        q[2] -= load_N[l] * gb[0]; q[3] -= load_N[l] * gb[1];
        extra += load_N[l] * (side < 0 ? gb[2] : ga[2]);
        if (any) *any = 1;
    }
    return extra;
}

double ole_node_curvature_loaded(const ole_model *m, int i, const double *u, const double *load_x,
                                 const double *load_N, int n_loads)
{
    const ole_wire_def *w = &m->wires[m->nodes[i].wire].w;
    if (!(w->EI_Nm2 > 0) || !(w->tension_N > 0)) return ole_node_curvature(m, i, u);
    double lam = sqrt(w->EI_Nm2 / w->tension_N), beta = 0.5 / sqrt(w->tension_N * w->EI_Nm2);
    double qT = u ? 0.0 : w->mass_kg_m * m->desc.gravity_m_s2 / w->tension_N;
    int first, end, n = 0;
    ole_mesh_wire_range(m, m->nodes[i].wire, &first, &end);
    double sum = 0, q[4];
    for (int side = -1; side <= 1; side += 2) {
        int j = i + side;
        if (j < first || j >= end) continue;
        int a = side < 0 ? j : i, b = side < 0 ? i : j;
        double xa = m->nodes[a].x_m, xb = m->nodes[b].x_m, h = xb - xa, xi = side < 0 ? 1.0 : 0.0;
        nodal(m, a, u, &q[0], &q[1]);
        nodal(m, b, u, &q[2], &q[3]);
        /* a boundary layer much longer than the element: the cubic is already exact enough */
        if (h < 1e-2 * lam) { sum += hermite_curv(h, xi, q); n++; continue; }
        /* point loads on this element: their own solution out of the end values */
        double extra = element_loads(xa, xb, lam, beta, side, load_x, load_N, n_loads, q, NULL);
        sum += tension_curv(h, lam, qT, xi, q) + extra;
        n++;
    }
    return n ? sum / n : 0.0;
}

double ole_node_curvature_recovered(const ole_model *m, int i, const double *u)
{
    return ole_node_curvature_loaded(m, i, u, NULL, NULL, 0);
}

int ole_node_loaded(const ole_model *m, int i, const double *load_x, const double *load_N, int n_loads)
{
    int first, end;
    ole_mesh_wire_range(m, m->nodes[i].wire, &first, &end);
    double x0 = m->nodes[i > first ? i - 1 : i].x_m, x1 = m->nodes[i + 1 < end ? i + 1 : i].x_m;
    for (int l = 0; l < n_loads; l++)
        if (load_x[l] >= x0 && load_x[l] <= x1 && load_N[l] != 0.0) return 1;
    return 0;
}

double ole_node_curvature_of_loads(const ole_model *m, int i, const double *load_x, const double *load_N, int n_loads)
{
    const ole_wire_def *w = &m->wires[m->nodes[i].wire].w;
    if (!(w->EI_Nm2 > 0) || !(w->tension_N > 0) || n_loads <= 0) return 0.0;
    int first, end, n = 0;
    ole_mesh_wire_range(m, m->nodes[i].wire, &first, &end);
    if (!ole_node_loaded(m, i, load_x, load_N, n_loads)) return 0.0;   /* (what the sum below gives) */
    double lam = sqrt(w->EI_Nm2 / w->tension_N), beta = 0.5 / sqrt(w->tension_N * w->EI_Nm2);
    double sum = 0;
    for (int side = -1; side <= 1; side += 2) {   /* ole_node_curvature_loaded's sides, with zero end values */
        int j = i + side;
        if (j < first || j >= end) continue;
        n++;
        int a = side < 0 ? j : i, b = side < 0 ? i : j;
        double xa = m->nodes[a].x_m, xb = m->nodes[b].x_m, h = xb - xa, xi = side < 0 ? 1.0 : 0.0;
        if (h < 1e-2 * lam) continue;   /* the cubic there: no load term */
        double q[4] = { 0, 0, 0, 0 };
        int any = 0;
        double extra = element_loads(xa, xb, lam, beta, side, load_x, load_N, n_loads, q, &any);
        if (any) sum += tension_curv(h, lam, 0.0, xi, q) + extra;
    }
    return n ? sum / n : 0.0;
}

int ole_curvature_functional(const ole_model *m, int i, double *scratch, int *dofs, double *coef)
{
    int nc = ole_curvature_dofs(m, i, dofs);
    for (int c = 0; c < nc; c++) {
        scratch[dofs[c]] = 1.0;
        coef[c] = ole_node_curvature_loaded(m, i, scratch, NULL, NULL, 0);
        scratch[dofs[c]] = 0.0;
    }
    return nc;
}
