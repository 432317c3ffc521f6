/* spans.c: the contact force's statistics span by span.  For every span wholly inside the
 * analysis window and every pantograph, the EN 50318:2002 set (mean Fm, population sigma,
 * Fm +/- 3 sigma, filtered extremes, share of samples without contact) over that pantograph's
 * samples between the span's masts (both ends included), and the spans ranked worst first:
 * most contact loss, then the lowest Fm - 3 sigma (EN 50367's criterion), then the largest sigma;
 * summary.json's spans / worst_spans and spans.csv, of one model's run or (ole_span_stats_of) of a
 * whole route (route_output.c). */
#include <math.h>
#include <stdlib.h>
#include "post/spans.h"
#include "base/json_write.h"

#define X_TOL 1e-9   /* m: a mast at the window's edge counts as inside */

int ole_span_stats_of(const ole_span_input *in, ole_span_stat **out, int *n)
{
    size_t ns = in->n_samples;
    *out = NULL;
    *n = 0;
    ole_span_stat *v = malloc(sizeof *v * (size_t)(in->n_masts * (in->n_panto > 0 ? in->n_panto : 1) + 1));
    if (!v) return OLE_ENUM;
    for (int s = 0; s + 1 < in->n_masts; s++) {
        double x0 = in->mast_x_m[s], x1 = in->mast_x_m[s + 1];
        if (x0 < in->window_m[0] - X_TOL || x1 > in->window_m[1] + X_TOL) continue;
        for (int p = 0; p < in->n_panto; p++) {
            ole_span_stat *e = &v[*n];
            e->span = s;
            e->panto = p;
            e->section = -1;
            e->x0_m = x0;
            e->x1_m = x1;
            if (ole_force_stats_compute(in->x_m + (size_t)p * ns, in->force_N + (size_t)p * ns,
                                        in->force_filt_N + (size_t)p * ns, ns, x0, x1, &e->s) == OLE_OK)
                (*n)++;   /* a span no sample of this pantograph reached is left out */
        }
    }
    *out = v;
    return OLE_OK;
}

int ole_span_stats(const ole_model *m, const ole_results *r, ole_span_stat **out, int *n)
{
    ole_span_input in = { m->n_masts, m->mast_x_m, { m->desc.window_m[0], m->desc.window_m[1] }, r->n_panto,
                          r->n_samples, r->x_m, r->force_N, r->force_filt_N };
    return ole_span_stats_of(&in, out, n);
}

/* < 0 when x is worse than y */
static int worse(const ole_span_stat *x, const ole_span_stat *y)
{
    if (x->s.loss_pct != y->s.loss_pct) return x->s.loss_pct > y->s.loss_pct ? -1 : 1;
    if (x->s.stat_min_N != y->s.stat_min_N) return x->s.stat_min_N < y->s.stat_min_N ? -1 : 1;
    if (x->s.std_N != y->s.std_N) return x->s.std_N > y->s.std_N ? -1 : 1;
    return x->span != y->span ? x->span - y->span : x->panto - y->panto;
}

/* insertion sort, stable (qsort's comparator would need the array through a global) */
int ole_span_rank(const ole_span_stat *v, int n, int *order)
{
    for (int i = 0; i < n; i++) order[i] = i;
    for (int i = 1; i < n; i++) {
        int k = order[i], j = i - 1;
        while (j >= 0 && worse(&v[k], &v[order[j]]) < 0) {
            order[j + 1] = order[j];
            j--;
        }
        order[j + 1] = k;
    }
    return OLE_OK;
}

int ole_spans_json(const ole_span_stat *v, int n, int n_worst, FILE *f)
{
    int *order = malloc(sizeof *order * (size_t)(n + 1));
    if (!order) return OLE_ENUM;
    ole_span_rank(v, n, order);
    fputs("  \"spans\": [", f);
    for (int i = 0; i < n; i++) {
        int first_of_span = i == 0 || v[i].span != v[i - 1].span, last_of_span = i + 1 == n || v[i + 1].span != v[i].span;
        if (first_of_span) {
            fprintf(f, "%s\n    { \"span\": %d, \"x0_m\": %.10g, \"x1_m\": %.10g, ", i ? "," : "",
                    v[i].span + 1, v[i].x0_m, v[i].x1_m);
            if (v[i].section >= 0) fprintf(f, "\"section\": %d, ", v[i].section);
            fputs("\"pantographs\": [", f);
        }
        fprintf(f, "%s\n      { \"index\": %d, ", first_of_span ? "" : ",", v[i].panto);
        ole_jstats_n(f, &v[i].s);
        fputs(" }", f);
        if (last_of_span) fputs(" ] }", f);
    }
    fputs(" ],\n  \"worst_spans\": [", f);
    for (int i = 0; i < n && i < n_worst; i++) {
        const ole_span_stat *e = &v[order[i]];
        fprintf(f, "%s\n    { \"rank\": %d, \"span\": %d, \"pantograph\": %d, \"x0_m\": %.10g, ", i ? "," : "", i + 1,
                e->span + 1, e->panto, e->x0_m);
        if (e->section >= 0) fprintf(f, "\"section\": %d, ", e->section);
        ole_jstats_n(f, &e->s);
        fputs(" }", f);
    }
    fputs(" ],\n", f);
    free(order);
    return ferror(f) ? OLE_EIO : OLE_OK;
}

int ole_spans_summary_json(const ole_model *m, const ole_results *r, int n_worst, FILE *f)
{
    ole_span_stat *v;
    int n;
    if (ole_span_stats(m, r, &v, &n)) return OLE_ENUM;
    int rc = ole_spans_json(v, n, n_worst, f);
    free(v);
    return rc;
}

/* spans.csv: every row of v (sec: a route's, with each span's section after the pantograph) */
int ole_spans_csv(const ole_span_stat *v, int n, int sec, FILE *f)
{
    fprintf(f, "span,pantograph,%sx0_m,x1_m,mean_N,std_N,stat_max_N,stat_min_N,max_N,min_N,loss_pct,samples\n", sec ? "section," : "");
    for (int i = 0; i < n; i++) {
        const ole_force_stats *s = &v[i].s;
        fprintf(f, "%d,%d,", v[i].span + 1, v[i].panto);
        if (sec) fprintf(f, "%d,", v[i].section);
        fprintf(f, "%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%zu\n", v[i].x0_m,
                v[i].x1_m, s->mean_N, s->std_N, s->stat_max_N, s->stat_min_N, s->max_N, s->min_N, s->loss_pct, s->n);
    }
    return ferror(f) ? OLE_EIO : OLE_OK;
}

int ole_write_spans_csv(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f)
{
    (void)o;
    ole_span_stat *v;
    int n;
    if (ole_span_stats(m, r, &v, &n)) return OLE_ENUM;
    int rc = ole_spans_csv(v, n, 0, f);
    free(v);
    return rc;
}
