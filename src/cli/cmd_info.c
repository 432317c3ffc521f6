/* cmd_info.c: olesim info MODEL: what the model compiles to (line, mesh, unknowns, wave
 * speed, weight, where the parameters' provenance is). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"
#include "cli/cli.h"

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
    printf("mesh         %d nodes (%d on the contact wire), element <= %g m\n", m->n_nodes, m->n_nodes_c, d.element_max_m);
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
