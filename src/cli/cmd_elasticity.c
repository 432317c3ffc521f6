/* cmd_elasticity.c: olesim elasticity MODEL: the contact wire's static elasticity (uplift per
 * unit force) along a span and its uniformity (max - min) / (max + min). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"
#include "cli/cli.h"
#include "cli/cli_files.h"

/* --wire: the elasticity of another wire over the part of the span it runs along */
static int wire_report(const ole_cli_opts *a, const ole_desc *d, int span, int def, const double *x, const double *e, int n)
{
    char tmp[4200];
    printf("%s: static elasticity of wire %s in span %d, force %g N on it, droppers taut\n", d->name, a->wire, span, a->force_N);
    if (!n) { printf("  the wire does not run along this span\n"); return OLE_OK; }
    int lo = 0, hi = 0;
    for (int i = 0; i < n; i++) { if (e[i] < e[lo]) lo = i; if (e[i] > e[hi]) hi = i; }
    printf("  from x = %.2f to %.2f m: least %.4f mm/N (x = %.2f m), most %.4f mm/N (x = %.2f m)\n", x[0], x[n - 1],
           1e3 * e[lo], x[lo], 1e3 * e[hi], x[hi]);
    printf("  uniformity (max - min) / (max + min): %.2f %%\n", 100 * ole_uniformity(e, n));
    (void)def;
    if (!a->csv) return OLE_OK;
    FILE *f = ole_cli_open_tmp("", a->csv, tmp, sizeof tmp);
    if (!f) return OLE_EIO;
    fprintf(f, "x_m,elasticity_mm_N\n");
    for (int i = 0; i < n; i++) fprintf(f, "%.4f,%.6f\n", x[i], e[i] * 1e3);
    return ole_cli_commit_tmp("", f, tmp, a->csv);
}

int ole_cmd_elasticity(int argc, char **argv)
{
    ole_cli_opts a;
    ole_desc d;
    ole_model *m;
    char err[OLE_ERRLEN], tmp[4200];
    int rc = ole_cli_open_model(argc, argv, "elasticity", &a, &d, &m);
    if (rc) return rc;
    int span = a.span > 0 ? a.span : (d.n_spans + 1) / 2;
    if (span > d.n_spans) {
        fprintf(stderr, "olesim: elasticity: --span %d: the model has %d spans\n", span, d.n_spans);
        ole_model_free(m);
        ole_desc_free(&d);
        return OLE_EINPUT;
    }
    int def = OLE_WIRE_CONTACT;
    if (a.wire && (def = ole_model_wire_def(m, a.wire)) < 0) {
        fprintf(stderr, "olesim: elasticity: --wire %s: the model has no such wire (its wires: olesim info)\n", a.wire);
        ole_cli_close_model(&d, m);
        return OLE_EINPUT;
    }
    double x0 = m->mast_x_m[span - 1], x1 = m->mast_x_m[span], step = 0.5;
    int nmax = (int)((x1 - x0) / step) + 2, n = 0;
    double *x = malloc(sizeof *x * (size_t)nmax), *e = malloc(sizeof *e * (size_t)nmax);
    rc = x && e ? ole_elasticity_on(m, def, x0, x1, step, a.force_N, x, e, nmax, &n, err, sizeof err) : OLE_ENUM;
    if (rc) fprintf(stderr, "olesim: %s: elasticity: %s\n", a.model, err);
    else if (def != OLE_WIRE_CONTACT) rc = wire_report(&a, &d, span, def, x, e, n);
    else {
        int imid = 0;
        for (int i = 0; i < n; i++) if (fabs(x[i] - 0.5 * (x0 + x1)) < fabs(x[imid] - 0.5 * (x0 + x1))) imid = i;
        printf("%s: static elasticity of span %d (%.1f - %.1f m), force %g N, droppers taut\n", d.name, span, x0, x1, a.force_N);
        printf("  mid-span (x = %.2f m): %.4f mm/N\n", x[imid], e[imid] * 1e3);
        const ole_span_def *sp = &d.spans[span - 1];
        if (sp->n_droppers) {
            double xd = x0 + sp->dropper_x_m[0], ed, xo;
            int k = 0;
            ole_elasticity(m, xd, xd, 1, a.force_N, &xo, &ed, 1, &k, err, sizeof err);
            printf("  first dropper (x = %.2f m): %.4f mm/N\n", xd, ed * 1e3);
        }
        printf("  at the mast (x = %.2f m): %.4f mm/N\n", x[0], e[0] * 1e3);
        printf("  uniformity (max - min) / (max + min): %.2f %%\n", 100 * ole_uniformity(e, n));
        if (a.csv) {
            FILE *f = ole_cli_open_tmp("", a.csv, tmp, sizeof tmp);
            if (!f) rc = OLE_EIO;
            else {
                fprintf(f, "x_m,elasticity_mm_N\n");
                for (int i = 0; i < n; i++) fprintf(f, "%.4f,%.6f\n", x[i], e[i] * 1e3);
                rc = ole_cli_commit_tmp("", f, tmp, a.csv);
            }
        }
    }
    free(x);
    free(e);
    ole_cli_close_model(&d, m);
    return rc;
}
