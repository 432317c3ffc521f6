/* elasticity.c: static elasticity of the contact wire, e(x) = w(x) / F for an
 * upward force F at x, from the linear system with every dropper taut
 * (K u = N(x)^T F, one KLU factorization, one solve per point), and the
 * uniformity coefficient (e_max - e_min) / (e_max + e_min). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "numeric/linsolve.h"

int ole_elasticity(const ole_model *m, double x0, double x1, double step, double force_N,
                   double *x_out, double *e_out, int n_max, int *n_out, char *err, size_t errlen)
{
    ole_klu *F = ole_klu_factor(&m->K, err, errlen);
    double *b = malloc(sizeof *b * (size_t)m->n_dof);
    int n = 0, rc = OLE_OK;
    if (!F || !b) { rc = OLE_ENUM; if (!b) snprintf(err, errlen, "out of memory"); goto done; }
    for (double x = x0; x <= x1 + 1e-9 && n < n_max; x = x0 + step * ++n) {
        int i, j, dof[4];
        double N[4];
        ole_contact_element(m, x, &i, &j, N);
        dof[0] = m->nodes[i].dof_u; dof[1] = m->nodes[i].dof_r;
        dof[2] = m->nodes[j].dof_u; dof[3] = m->nodes[j].dof_r;
        memset(b, 0, sizeof *b * (size_t)m->n_dof);
        for (int k = 0; k < 4; k++) if (dof[k] >= 0) b[dof[k]] += N[k] * force_N;
        if (ole_klu_solve(F, b, 1)) { rc = OLE_ENUM; snprintf(err, errlen, "solve failed at x = %g m", x); goto done; }
        double w = 0;
        for (int k = 0; k < 4; k++) if (dof[k] >= 0) w += N[k] * b[dof[k]];
        x_out[n] = x;
        e_out[n] = w / force_N;
    }
    *n_out = n;
done:
    ole_klu_free(F);
    free(b);
    return rc;
}

double ole_uniformity(const double *e, int n)
{
    double lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i < n; i++) { lo = fmin(lo, e[i]); hi = fmax(hi, e[i]); }
    return (hi - lo) / (hi + lo);
}
