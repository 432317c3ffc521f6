/* cmd_static.c: olesim static MODEL: the static equilibrium, dropper by dropper, and the
 * wires' static heights as CSV. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"
#include "cli/cli.h"
#include "cli/cli_files.h"
#include "model/wires.h"

int ole_cmd_static(int argc, char **argv)
{
    ole_cli_opts a;
    ole_desc d;
    ole_model *m;
    char tmp[4200];
    int rc = ole_cli_open_model(argc, argv, "static", &a, &d, &m);
    if (rc) return rc;
    printf("%s: static equilibrium, weight %.3f N\n", d.name, m->total_weight_N);
    int more = m->n_wires > 2;   /* beyond a simple catenary: each dropper's kind and wires */
    printf("  %6s %4s %10s %12s %12s %12s%s\n", "span", "drop", "x_m", "length_m", "force_N", more ? "lower_y_m" : "contact_y_m",
           more ? "  kind     upper / lower" : "");
    for (int i = 0; i < m->n_droppers; i++) {
        const ole_dropper *dr = &m->droppers[i];
        printf("  %6d %4d %10.3f %12.6f %12.3f %12.6f", dr->span + 1, dr->k + 1, dr->x_m, dr->length_m,
               dr->static_force_N, m->y_static[2 * dr->node_c]);
        if (more) printf("  %-8s %s / %s", ole_dropper_kind_name(dr->kind), m->wires[dr->wire_up].name, m->wires[dr->wire_lo].name);
        printf("%s\n", dr->missing ? "  (missing)" : "");
    }
    if (a.csv) {
        FILE *f = ole_cli_open_tmp("", a.csv, tmp, sizeof tmp);
        if (!f) rc = OLE_EIO;
        else {
            fprintf(f, "wire,x_m,height_m\n");
            for (int i = 0; i < m->n_nodes; i++)
                fprintf(f, "%s,%.6f,%.9f\n", m->wires[m->nodes[i].wire].name, m->nodes[i].x_m, m->y_static[2 * i]);
            rc = ole_cli_commit_tmp("", f, tmp, a.csv);
        }
    }
    ole_cli_close_model(&d, m);
    return rc;
}
