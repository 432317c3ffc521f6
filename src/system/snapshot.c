/* snapshot.c: the displaced shape of the catenary around the pantograph at chosen
 * positions ("deformation of the contact wire local to the pantograph"): at the first
 * output sample with the leading contact point at or past X, the displacement of every
 * node of every wire; droppers are slack when their force k (u_m - u_c) + F_static
 * (system.c's tension-only law) is <= 0.  Output over two spans either side. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "system/snapshot.h"
#include "base/atomic_file.h"

int ole_snapshot_alloc(const ole_model *m, const ole_run_opts *o, double run_end_x_m, ole_results *r,
                       char *err, size_t errlen)
{
    r->n_snap = o->n_snapshots;
    if (r->n_snap <= 0) { r->n_snap = 0; return OLE_OK; }
    double x0 = m->desc.start_x_m;
    for (int i = 0; i < r->n_snap; i++) {
        r->snap_x_m[i] = o->snapshot_x_m[i];
        r->snap_t_s[i] = NAN;
        if (!(o->snapshot_x_m[i] >= x0 && o->snapshot_x_m[i] <= run_end_x_m)) {
            snprintf(err, errlen, "--snapshot %g: outside the run of the leading pantograph (%g to %g m)",
                     o->snapshot_x_m[i], x0, run_end_x_m);
            return OLE_EINPUT;
        }
    }
    r->snap_u = calloc((size_t)r->n_snap * (size_t)m->n_nodes, sizeof *r->snap_u);
    if (!r->snap_u) { snprintf(err, errlen, "out of memory for %d snapshots", r->n_snap); return OLE_EINPUT; }
    return OLE_OK;
}

void ole_snapshot_take(const ole_system *s, ole_results *r, size_t k, const double *y)
{
    const ole_model *m = s->m;
    double x = r->x_m[k];
    for (int i = 0; i < r->n_snap; i++) {
        if (!isnan(r->snap_t_s[i]) || x < r->snap_x_m[i] - 1e-9) continue;
        r->snap_t_s[i] = r->t_s[k];
        r->snap_at_m[i] = x;
        double *u = r->snap_u + (size_t)i * (size_t)m->n_nodes;
        for (int n = 0; n < m->n_nodes; n++) u[n] = m->nodes[n].dof_u >= 0 ? y[m->nodes[n].dof_u] : 0.0;
    }
}

/* masts two spans either side of x */
static void extent(const ole_model *m, double x, double *a, double *b)
{
    int i = 0;
    while (i + 1 < m->n_masts && m->mast_x_m[i + 1] <= x) i++;
    int lo = i - 2 < 0 ? 0 : i - 2, hi = i + 3 >= m->n_masts ? m->n_masts - 1 : i + 3;
    *a = m->mast_x_m[lo];
    *b = m->mast_x_m[hi];
}

static void write_one(FILE *f, const ole_model *m, const ole_results *r, int i)
{
    const double *u = r->snap_u + (size_t)i * (size_t)m->n_nodes;
    double a, b;
    int more = m->n_wires > 2;   /* a stitch wire's support; a dropper's wires */
    extent(m, r->snap_at_m[i], &a, &b);
    for (int n = 0; n < m->n_nodes; n++) {
        const ole_node *nd = &m->nodes[n];
        if (nd->x_m < a - 1e-9 || nd->x_m > b + 1e-9) continue;
        fprintf(f, "%d,%.4f,%.6f,%s,%.4f,%.9f,%.4f,,,", i, r->snap_at_m[i], r->snap_t_s[i],
                m->wires[nd->wire].name, nd->x_m, m->y_static[2 * n] + u[n], 1e3 * u[n]);
        if (more && m->wires[nd->wire].mast >= 0) fprintf(f, ",%d,,", m->wires[nd->wire].mast + 1);
        else if (more) fputs(",,,", f);
        fputc('\n', f);
    }
    for (int d = 0; d < m->n_droppers; d++) {
        const ole_dropper *dr = &m->droppers[d];
        if (dr->missing || dr->x_m < a || dr->x_m > b) continue;
        double uc = u[dr->node_c], um = u[dr->node_m];
        double force = dr->stiffness_N_m * (dr->static_len_m - dr->length_m) + dr->stiffness_N_m * (um - uc);
        fprintf(f, "%d,%.4f,%.6f,dropper,%.4f,%.9f,%.4f,%.9f,%.4f,%d", i, r->snap_at_m[i], r->snap_t_s[i], dr->x_m,
                m->y_static[2 * dr->node_c] + uc, 1e3 * uc, m->y_static[2 * dr->node_m] + um, 1e3 * um, force <= 0.0);
        if (more) fprintf(f, ",,%s,%s", m->wires[dr->wire_lo].name, m->wires[dr->wire_up].name);
        fputc('\n', f);
    }
}

int ole_write_snapshots(const ole_model *m, const ole_results *r, const char *dir, char *err, size_t errlen)
{
    ole_afile a;
    int rc = ole_afile_open(&a, dir, "snapshots.csv", err, errlen);
    if (rc) return rc;
    fputs(m->n_wires > 2 ? "snapshot,pantograph_x_m,t_s,kind,x_m,z_m,disp_mm,z_top_m,disp_top_mm,slack,mast,lower,upper\n"
                         : "snapshot,pantograph_x_m,t_s,kind,x_m,z_m,disp_mm,z_top_m,disp_top_mm,slack\n", a.f);
    for (int i = 0; i < r->n_snap; i++) if (!isnan(r->snap_t_s[i])) write_one(a.f, m, r, i);
    return ole_afile_commit(&a, OLE_OK, err, errlen);
}
