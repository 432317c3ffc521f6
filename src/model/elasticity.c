/* elasticity.c: static elasticity of a wire, e(x) = w(x) / F for an upward force F at x, from
 * the linear system with every dropper taut (K u = N(x)^T F, one KLU factorization, one solve
 * per point), and the uniformity coefficient (e_max - e_min) / (e_max + e_min).  On the contact
 * wires the force is shared equally by the contact wires at x (a pantograph's head under twin
 * contact wires) and w is their mean uplift; on any other wire it acts on that wire alone. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "numeric/linsolve.h"
#include "model/wires.h"

/* the element of wire w at x: its free DOFs and shape values */
static void element_at(const ole_model *m, int w, double x, int dof[4], double N[4])
{
    int i, j;
    ole_wire_element(m, w, x, &i, &j, N);
    dof[0] = m->nodes[i].dof_u; dof[1] = m->nodes[i].dof_r;
    dof[2] = m->nodes[j].dof_u; dof[3] = m->nodes[j].dof_r;
}

int ole_elasticity_on(const ole_model *m, int def, double x0, double x1, double step, double force_N,
                      double *x_out, double *e_out, int n_max, int *n_out, char *err, size_t errlen)
{
    ole_klu *F = ole_klu_factor(&m->K, err, errlen);
    double *b = malloc(sizeof *b * (size_t)m->n_dof);
    int n = 0, rc = OLE_OK;
    if (!F || !b) { rc = OLE_ENUM; if (!b) snprintf(err, errlen, "out of memory"); goto done; }
    for (int p = 0; n < n_max; p++) {
        double x = x0 + step * p;
        if (!(x <= x1 + 1e-9)) break;
        int ws[2] = { 0, 1 }, nw = def == OLE_WIRE_CONTACT ? m->n_cw : 1, dof[2][4];
        double N[2][4], f = nw > 1 ? force_N / nw : force_N;
        if (def != OLE_WIRE_CONTACT && (ws[0] = ole_wire_of_def(m, def, x)) < 0) continue;   /* no such wire here */
        memset(b, 0, sizeof *b * (size_t)m->n_dof);
        for (int w = 0; w < nw; w++) {
            element_at(m, ws[w], x, dof[w], N[w]);
            for (int k = 0; k < 4; k++) if (dof[w][k] >= 0) b[dof[w][k]] += N[w][k] * f;
        }
        if (ole_klu_solve(F, b, 1)) { rc = OLE_ENUM; snprintf(err, errlen, "solve failed at x = %g m", x); goto done; }
        double u = 0;
        for (int w = 0; w < nw; w++) {
            double uw = 0;
            for (int k = 0; k < 4; k++) if (dof[w][k] >= 0) uw += N[w][k] * b[dof[w][k]];
            u += uw;
        }
        x_out[n] = x;
        e_out[n++] = (nw > 1 ? u / nw : u) / force_N;
    }
    *n_out = n;
done:
    ole_klu_free(F);
    free(b);
    return rc;
}

int ole_elasticity(const ole_model *m, double x0, double x1, double step, double force_N,
                   double *x_out, double *e_out, int n_max, int *n_out, char *err, size_t errlen)
{
    return ole_elasticity_on(m, OLE_WIRE_CONTACT, x0, x1, step, force_N, x_out, e_out, n_max, n_out, err, errlen);
}

double ole_uniformity(const double *e, int n)
{
    double lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i < n; i++) { lo = fmin(lo, e[i]); hi = fmax(hi, e[i]); }
    return (hi - lo) / (hi + lo);
}
