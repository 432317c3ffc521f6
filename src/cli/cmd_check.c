/* cmd_check.c: olesim check MODEL | ROUTE: a model file or a route file (docs/model-file.md,
 * Routes) read and validated, the route described (sections, chainage, overlaps, masts) and
 * every section compiled (mesh, statics). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"
#include "cli/cli.h"

static void print_route(const ole_route *rt)
{
    const ole_desc *d = &rt->d;
    printf("route        %s (%s): %d tension section%s, %.3f m, %d masts\n", rt->name, rt->path, rt->n_sec,
           rt->n_sec == 1 ? "" : "s", rt->length_m, rt->n_masts);
    printf("  %-12s %14s %12s %6s %8s %25s\n", "section", "first mast m", "length m", "spans", "overlap", "own m");
    for (int i = 0; i < rt->n_sec; i++) {
        const ole_route_section *s = &rt->sec[i];
        printf("  %-12s %14.3f %12.3f %6d %8d %12.3f - %10.3f\n", s->name, s->x0_m, s->length_m, s->d.n_spans,
               s->overlap_spans, s->own_m[0], s->own_m[1]);
    }
    for (int i = 1; i < rt->n_sec; i++) {
        const ole_route_section *p = &rt->sec[i - 1], *s = &rt->sec[i];
        printf("overlap      %s / %s: %.3f - %.3f m (%d span%s)\n", p->name, s->name, s->x0_m, p->x0_m + p->length_m,
               s->overlap_spans, s->overlap_spans == 1 ? "" : "s");
    }
    printf("masts        ");
    for (int i = 0; i < rt->n_masts; i++)
        printf("%.3f%s", rt->mast_x_m[i], i + 1 == rt->n_masts ? "\n" : (i + 1) % 10 ? " " : "\n             ");
    char end[64] = "the route's end";
    if (!isnan(d->end_x_m)) snprintf(end, sizeof end, "%.3f m", d->end_x_m);
    printf("travel       %g km/h from %.3f m to %s; window %.3f - %.3f m (route chainage); %d pantograph%s\n",
           d->speed_kmh, d->start_x_m, end, d->window_m[0], d->window_m[1], d->n_panto, d->n_panto == 1 ? "" : "s");
}

int ole_cmd_check(int argc, char **argv)
{
    ole_cli_opts a;
    ole_route rt;
    char err[OLE_ERRLEN];
    if (!ole_cli_args(argc, argv, 2, &a, ole_cli_command("check"))) return OLE_EINPUT;
    int rc = ole_route_load(a.model, a.sets, a.n_sets, &rt, err, sizeof err);
    if (rc) { fprintf(stderr, "olesim: %s\n", err); return rc; }
    print_route(&rt);
    long nodes = 0, droppers = 0;
    for (int i = 0; i < rt.n_sec && !rc; i++) {
        ole_model *m = NULL;
        char label[sizeof rt.path + sizeof rt.sec[i].name + 16];
        snprintf(label, sizeof label, "%s: section %s", rt.path, rt.sec[i].name);
        rc = ole_check_memory(&rt.sec[i].d, 0.0, err, sizeof err);
        if (!rc) rc = ole_model_compile(&rt.sec[i].d, &m, err, sizeof err);
        if (rc) fprintf(stderr, "olesim: %s: %s\n", label, err);
        else if (m->warn_compression) {
            const ole_dropper *dr = &m->droppers[m->compression_dropper];
            fprintf(stderr, "olesim: %s: static equilibrium: dropper %d of span %d (x = %.3f m from the section's first "
                    "mast) would need a compression of %.1f N to hold the designed profile: check its heights\n",
                    label, dr->k + 1, dr->span + 1, dr->x_m, m->compression_N);
            rc = OLE_ENUM;
        } else {
            nodes += m->n_nodes;
            droppers += m->n_droppers;
        }
        ole_model_free(m);
    }
    if (!rc) printf("ok           every section compiles (statics): %ld mesh nodes, %ld droppers in all\n", nodes, droppers);
    ole_route_free(&rt);
    return rc;
}
