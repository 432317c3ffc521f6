/* cmd_info.c: olesim info MODEL: what the model compiles to (line, mesh, unknowns, wave
 * speed, weight, where the parameters' provenance is). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"
#include "cli/cli.h"
#include "model/wires.h"

/* the wires, one line per wire of the file (a stitch wire: its supports), and the droppers by kind */
static void print_wires(const ole_model *m)
{
    int nk[3] = { 0, 0, 0 };
    for (int w = 0; w < m->n_wires; w++) {
        const ole_model_wire *mw = &m->wires[w];
        if (mw->role == OLE_ROLE_STITCH && w > 0 && m->wires[w - 1].def == mw->def) continue;   /* listed with the first */
        int n = 1, lo = mw->mast, hi = mw->mast;
        for (int v = w + 1; mw->role == OLE_ROLE_STITCH && v < m->n_wires && m->wires[v].def == mw->def; v++) { n++; hi = m->wires[v].mast; }
        printf("%s %-10s %-9s %8.0f N %6.3f kg/m  EI %7.2f N m^2  ", w ? "            " : "wires       ", mw->name,
               ole_role_name(mw->role), mw->w.tension_N, mw->w.mass_kg_m, mw->w.EI_Nm2);
        if (mw->role == OLE_ROLE_STITCH)
            printf("%.2f m (%.2f m before, %.2f m after the support) at %d supports, masts %d to %d\n", mw->x1_m - mw->x0_m,
                   m->mast_x_m[mw->mast] - mw->x0_m, mw->x1_m - m->mast_x_m[mw->mast], n, lo + 1, hi + 1);
        else printf("%.3f to %.3f m\n", mw->x0_m, mw->x1_m);
    }
    for (int i = 0; i < m->n_droppers; i++) nk[m->droppers[i].kind]++;
    if (nk[1] || nk[2]) printf("droppers     %d span droppers, %d stitch droppers, %d hangers\n", nk[0], nk[1], nk[2]);
}

int ole_cmd_info(int argc, char **argv)
{
    ole_cli_opts a;
    ole_desc d;
    ole_model *m;
    int rc = ole_cli_open_model(argc, argv, "info", &a, &d, &m);
    if (rc) return rc;
    double L = m->mast_x_m[m->n_masts - 1];
    printf("model        %s (%s)\n", d.name, d.path);
    printf("line         %.3f m, %d spans, %d masts, %d droppers\n", L, d.n_spans, m->n_masts, m->n_droppers);
    print_wires(m);
    printf("mesh         %d nodes (%d on the contact wire%s), element <= %g m\n", m->n_nodes, m->n_nodes_c,
           m->n_cw > 1 ? "s" : "", d.element_max_m);
    int P = 0;
    for (int p = 0; p < d.n_panto; p++) P += d.panto[p].n_masses;
    printf("unknowns     %d catenary DOFs; %d with velocities and pantographs (%d pantograph masses)\n",
           m->n_dof, 2 * (m->n_dof + P), P);
    printf("matrices     K, M, C: %lld non-zeros each\n", (long long)m->K.nnz);
    printf("wave speed   %.2f m/s (contact wire, sqrt(T/rho)); %g km/h is %.1f %% of it\n", m->wave_speed_m_s,
           d.speed_kmh, 100 * d.speed_kmh / 3.6 / m->wave_speed_m_s);
    printf("weight       %.3f N\n", m->total_weight_N);
    printf("pantographs  %d\n", d.n_panto);
    printf("provenance   every parameter's source is the comment beside it in %s ([spec] / [assumed])\n", d.path);
    ole_cli_close_model(&d, m);
    return OLE_OK;
}
