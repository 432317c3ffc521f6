/* route_output.c: what a route run writes (docs/commands.md "Output folder of a route run").
 * Post-processing: each pantograph's total force low-passed by the route's filter, the EN 50318:2002
 * set (stats.c) over simulation.window_m, per tension section over its own_m, per span of the route
 * (spans.c's core) and per overlap (force through it, double contact, handover).  The folder:
 * contact.csv, sections.csv, overlaps.csv, spans.csv, masts.csv, events.csv, summary.json (atomic
 * files, summary last), then scripts/plot-route.sh; per section, ole_route_section_writer's files. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "base/json_write.h"
#include "base/atomic_file.h"
#include "base/ledger.h"
#include "output/line_output.h"
#include "output/route_output.h"
#include "post/wear.h"

#define X_TOL 1e-9          /* m: a mast at the window's edge counts as inside */
#define MAST_TOL 1e-6       /* m: two sections' masts at one chainage are one mast */
#define OLE_WORST_SPANS 5   /* as output.c */

/* ---------------------------------------------------------------- post-processing */

int ole_route_postprocess(const ole_route *rt, ole_route_results *res, char *err, size_t errlen)
{
    size_t ns = res->n_samples;
    int np = res->n_panto;
    if (ns == 0 || np <= 0 || !res->force_N || !res->x_m) { snprintf(err, errlen, "route run: no samples to process"); return OLE_EINPUT; }
    if (np > OLE_MAX_PANTO || res->n_sec != rt->n_sec || rt->n_sec > OLE_MAX_SECTIONS || (rt->n_sec > 0 && (!res->sec || !rt->sec))) {
        snprintf(err, errlen, "route run: %d pantographs (at most %d), %d section results for %d sections (at most %d)",
                 np, OLE_MAX_PANTO, res->n_sec, rt->n_sec, OLE_MAX_SECTIONS);
        return OLE_EINPUT;
    }
    if (!res->force_filt_N && !(res->force_filt_N = malloc(sizeof *res->force_filt_N * ns * (size_t)np))) {
        snprintf(err, errlen, "route run: out of memory for the filtered force");
        return OLE_ENUM;
    }
    for (int p = 0; p < np; p++) {
        const double *x = res->x_m + (size_t)p * ns, *f = res->force_N + (size_t)p * ns;
        double *ff = res->force_filt_N + (size_t)p * ns;
        if (ole_lowpass_desc(&rt->d, f, ns, res->sample_hz, ff)) { snprintf(err, errlen, "low-pass filter failed"); return OLE_ENUM; }
        if (ole_force_stats_compute(x, f, ff, ns, rt->d.window_m[0], rt->d.window_m[1], &res->stats[p])) {
            snprintf(err, errlen, "pantograph %d never crosses the analysis window [%g, %g] m", p,
                     rt->d.window_m[0], rt->d.window_m[1]);
            return OLE_EINPUT;
        }
        for (int i = 0; i < res->n_sec; i++)   /* a section never reached: n = 0, the rest NAN */
            ole_force_stats_compute(x, f, ff, ns, rt->sec[i].own_m[0], rt->sec[i].own_m[1], &res->sec[i].stats[p]);
    }
    return OLE_OK;
}

void ole_route_results_free(ole_route_results *r)
{
    if (!r) return;
    for (int i = 0; i < r->n_sec && r->sec; i++) {
        free(r->sec[i].mast_x_m);
        free(r->sec[i].uplift_max_m);
    }
    free(r->sec);
    free(r->t_s); free(r->x_m); free(r->force_N); free(r->force_filt_N); free(r->head_m);
    free(r->wire_sec); free(r->wire_force_N); free(r->events);
    memset(r, 0, sizeof *r);
}

int ole_route_section_at(const ole_route *rt, double x)
{
    int s = 0;
    for (int i = 1; i < rt->n_sec; i++)
        if (rt->sec[i].own_m[0] <= x) s = i;
    return s;
}

int ole_route_span_stats(const ole_route *rt, const ole_route_results *r, ole_span_stat **out, int *n)
{
    ole_span_input in = { rt->n_masts, rt->mast_x_m, { rt->d.window_m[0], rt->d.window_m[1] }, r->n_panto,
                          r->n_samples, r->x_m, r->force_N, r->force_filt_N };
    int rc = ole_span_stats_of(&in, out, n);
    for (int i = 0; !rc && i < *n; i++) (*out)[i].section = ole_route_section_at(rt, 0.5 * ((*out)[i].x0_m + (*out)[i].x1_m));
    return rc;
}

/* the force on section s's contact wire at pantograph p's sample k (0 when it is not over the head) */
static double wire_force(const ole_route_results *r, int p, size_t k, int s)
{
    size_t b = ((size_t)p * r->n_samples + k) * 2;
    if (!r->wire_sec || !r->wire_force_N) return 0.0;
    return r->wire_sec[b] == s ? r->wire_force_N[b] : r->wire_sec[b + 1] == s ? r->wire_force_N[b + 1] : 0.0;
}

static void overlap_clear(ole_route_overlap *o)
{
    o->n = 0;
    o->mean_N = o->max_N = o->min_N = o->raw_max_N = o->raw_min_N = o->jump_max_N = o->jump_x_m = o->jump_ref_N = NAN;
    o->double_s = o->double_m = 0.0;
    o->cross_x_m = o->share_leaving = o->share_arriving = NAN;
}

/* the double contact and the handover at sample k (inside the overlap) */
static void overlap_wires(const ole_route_results *r, ole_route_overlap *o, size_t k, const double *x)
{
    size_t ns = r->n_samples;
    double fl = wire_force(r, o->panto, k, o->sec - 1), fa = wire_force(r, o->panto, k, o->sec);
    if (fl > 0 && fa > 0) {
        o->double_s += 1.0 / r->sample_hz;
        o->double_m += k + 1 < ns ? x[k + 1] - x[k] : k > 0 ? x[k] - x[k - 1] : 0.0;
    }
    if (isnan(o->cross_x_m) && fa > 0 && fa >= fl) {
        o->cross_x_m = x[k];
        o->share_leaving = fl / (fl + fa);
        o->share_arriving = fa / (fl + fa);
    }
}

/* the largest step of f between samples both in [a, b] and not both in the overlap */
static double jump_outside(const ole_route_overlap *o, const double *x, const double *f, size_t ns, double a, double b)
{
    double j = NAN;
    for (size_t k = 0; k + 1 < ns; k++) {
        if (x[k] < a || x[k] > b || x[k + 1] < a || x[k + 1] > b) continue;
        if (x[k] >= o->x0_m && x[k] <= o->x1_m && x[k + 1] >= o->x0_m && x[k + 1] <= o->x1_m) continue;
        if (!(fabs(f[k + 1] - f[k]) <= j)) j = fabs(f[k + 1] - f[k]);
    }
    return j;
}

static void overlap_compute(const ole_route *rt, const ole_route_results *r, ole_route_overlap *o)
{
    size_t ns = r->n_samples, p0 = (size_t)o->panto * ns;
    const double *x = r->x_m + p0, *f = r->force_N + p0, *ff = r->force_filt_N + p0;
    double sum = 0.0;
    overlap_clear(o);
    for (size_t k = 0; k < ns; k++) {
        if (x[k] < o->x0_m || x[k] > o->x1_m) continue;
        if (!o->n++) { o->max_N = o->min_N = ff[k]; o->raw_max_N = o->raw_min_N = f[k]; o->jump_max_N = 0.0; }
        sum += ff[k];
        o->max_N = fmax(o->max_N, ff[k]); o->min_N = fmin(o->min_N, ff[k]);
        o->raw_max_N = fmax(o->raw_max_N, f[k]); o->raw_min_N = fmin(o->raw_min_N, f[k]);
        if (k + 1 < ns && x[k + 1] >= o->x0_m && x[k + 1] <= o->x1_m && fabs(f[k + 1] - f[k]) > o->jump_max_N) {
            o->jump_max_N = fabs(f[k + 1] - f[k]);
            o->jump_x_m = x[k];
        }
        overlap_wires(r, o, k, x);
    }
    if (o->n) o->mean_N = sum / (double)o->n;
    else o->jump_max_N = NAN;
    o->jump_ref_N = jump_outside(o, x, f, ns, rt->sec[o->sec - 1].x0_m, rt->sec[o->sec].x0_m + rt->sec[o->sec].length_m);
}

int ole_route_overlaps(const ole_route *rt, const ole_route_results *r, ole_route_overlap **out, int *n)
{
    *n = 0;
    *out = malloc(sizeof **out * (size_t)(rt->n_sec * (r->n_panto > 0 ? r->n_panto : 1) + 1));
    if (!*out) return OLE_ENUM;
    for (int i = 1; i < rt->n_sec; i++) {
        double x0 = rt->sec[i].x0_m, x1 = rt->sec[i - 1].x0_m + rt->sec[i - 1].length_m;
        if (!(x1 > x0)) continue;   /* sections that only meet: no overlap */
        for (int p = 0; p < r->n_panto; p++) {
            ole_route_overlap *o = &(*out)[(*n)++];
            o->sec = i; o->panto = p; o->x0_m = x0; o->x1_m = x1;
            overlap_compute(rt, r, o);
        }
    }
    return OLE_OK;
}

long ole_route_unknowns_max(const ole_route *rt, const ole_route_results *r, const ole_route_writer *w)
{
    long best = -1;
    if (!w || !r->sec) return -1;
    for (int i = 0; i < rt->n_sec; i++) if (!isnan(r->sec[i].t_on_s) && !w->sec[i].done) return -1;
    for (int i = 0; i < rt->n_sec; i++) {   /* at each section's joining, the sections active then */
        double t = r->sec[i].t_on_s;
        long sum = 0;
        if (isnan(t)) continue;
        for (int j = 0; j < rt->n_sec; j++)
            if (r->sec[j].t_on_s <= t && !(r->sec[j].t_off_s <= t)) sum += w->sec[j].unknowns;
        if (sum > best) best = sum;
    }
    return best;
}

/* ---------------------------------------------------------------- CSV files */

/* a CSV number: empty when not finite */
static void cnum(FILE *f, const char *fmt, double v)
{
    if (isfinite(v)) fprintf(f, fmt, v);
}

/* a CSV text field: quoted when it holds a comma, a quote or a line break */
static void cstr(FILE *f, const char *s)
{
    if (!strpbrk(s, ",\"\n\r")) { fputs(s, f); return; }
    fputc('"', f);
    for (; *s; s++) { if (*s == '"') fputc('"', f); fputc(*s, f); }
    fputc('"', f);
}

typedef struct {
    const ole_route *rt;
    const ole_route_opts *o;
    const ole_route_results *r;
    const ole_route_writer *w;   /* the section writer's numbers (NULL: not used) */
} route_out;
typedef int (*route_writer_fn)(const route_out *, FILE *);

static int write_contact(const route_out *c, FILE *f)
{
    const ole_route_results *r = c->r;
    size_t ns = r->n_samples;
    fputs("t_s,x_m", f);
    for (int p = 0; p < r->n_panto; p++)
        fprintf(f, ",force_N_%d,force_filtered_N_%d,head_m_%d,wire1_%d,force1_N_%d,wire2_%d,force2_N_%d", p, p, p, p, p, p, p);
    fputc('\n', f);
    for (size_t k = 0; k < ns; k++) {
        fprintf(f, "%.6f,%.6f", r->t_s[k], r->x_m[k]);
        for (int p = 0; p < r->n_panto; p++) {
            size_t i = (size_t)p * ns + k;
            fprintf(f, ",%.6f,%.6f,%.9f", r->force_N[i], r->force_filt_N[i], r->head_m ? r->head_m[i] : NAN);
            for (int j = 0; j < 2; j++)
                fprintf(f, ",%d,%.6f", r->wire_sec ? r->wire_sec[i * 2 + j] : -1, r->wire_force_N ? r->wire_force_N[i * 2 + j] : 0.0);
        }
        fputc('\n', f);
    }
    return ferror(f) ? OLE_EIO : OLE_OK;
}

/* section i's largest uplift over its masts (m; NAN: none recorded) */
static double sec_uplift_max(const ole_route_sec_result *s)
{
    double mx = NAN;
    for (int j = 0; j < s->n_masts && s->uplift_max_m; j++)
        if (isfinite(s->uplift_max_m[j]) && !(s->uplift_max_m[j] <= mx)) mx = s->uplift_max_m[j];
    return mx;
}

static int sec_reached(const ole_route_results *r, int i)
{
    for (int p = 0; p < r->n_panto; p++) if (r->sec[i].stats[p].n) return 1;
    return 0;
}

static void sections_row(const route_out *c, FILE *f, int i, int p)
{
    const ole_route_section *s = &c->rt->sec[i];
    const ole_route_sec_result *q = &c->r->sec[i];
    const ole_force_stats *st = &q->stats[p];
    fprintf(f, "%d,", i);
    cstr(f, s->name);
    fprintf(f, ",%d,%.6f,%.6f,%d,%.6f,%.6f,%d", p, s->x0_m, s->length_m, s->overlap_spans, s->own_m[0], s->own_m[1], st->n > 0);
    double v[7] = { st->mean_N, st->std_N, st->stat_max_N, st->stat_min_N, st->max_N, st->min_N, st->loss_pct };
    for (int j = 0; j < 7; j++) { fputc(',', f); cnum(f, "%.6f", v[j]); }
    fprintf(f, ",%zu,", st->n);
    cnum(f, "%.6f", sec_uplift_max(q) * 1e3);
    fprintf(f, ",%ld,%ld,%ld,%ld,%.6f,", q->ev_count[OLE_EV_DROPPER_SLACK], q->ev_count[OLE_EV_DROPPER_TAUT],
            q->ev_count[OLE_EV_CONTACT_LOSS], q->ev_count[OLE_EV_CONTACT_RESTORE], q->contact_s[p]);
    cnum(f, "%.6f", q->t_on_s); fputc(',', f);
    cnum(f, "%.6f", q->t_off_s); fputc(',', f);
    cnum(f, "%.4f", q->compile_s); fputc(',', f);
    cnum(f, "%.0f", q->bytes);
    fputc('\n', f);
}

static int write_sections(const route_out *c, FILE *f)
{
    fputs("section,name,pantograph,x0_m,length_m,overlap_spans,own_x0_m,own_x1_m,reached,mean_N,std_N,stat_max_N,"
          "stat_min_N,max_N,min_N,loss_pct,samples,uplift_max_mm,dropper_slack,dropper_taut,contact_loss,contact_restore,"
          "contact_s,t_on_s,t_off_s,compile_s,bytes\n", f);
    for (int i = 0; i < c->rt->n_sec; i++)
        for (int p = 0; p < c->r->n_panto; p++) sections_row(c, f, i, p);
    return ferror(f) ? OLE_EIO : OLE_OK;
}

static int write_overlaps(const route_out *c, FILE *f)
{
    ole_route_overlap *v;
    int n;
    if (ole_route_overlaps(c->rt, c->r, &v, &n)) return OLE_ENUM;
    fputs("overlap,leaving,arriving,pantograph,x0_m,x1_m,samples,mean_N,max_N,min_N,raw_max_N,raw_min_N,jump_max_N,"
          "jump_x_m,jump_ref_N,double_contact_s,double_contact_m,handover_x_m,share_leaving,share_arriving\n", f);
    for (int i = 0, k = 0; i < n; i++) {
        const ole_route_overlap *o = &v[i];
        if (o->panto == 0) k++;
        fprintf(f, "%d,%d,%d,%d,%.6f,%.6f,%zu", k, o->sec - 1, o->sec, o->panto, o->x0_m, o->x1_m, o->n);
        double x[13] = { o->mean_N, o->max_N, o->min_N, o->raw_max_N, o->raw_min_N, o->jump_max_N, o->jump_x_m,
                         o->jump_ref_N, o->double_s, o->double_m, o->cross_x_m, o->share_leaving, o->share_arriving };
        for (int j = 0; j < 13; j++) { fputc(',', f); cnum(f, "%.6f", x[j]); }
        fputc('\n', f);
    }
    free(v);
    return ferror(f) ? OLE_EIO : OLE_OK;
}

static int write_spans(const route_out *c, FILE *f)
{
    ole_span_stat *v;
    int n;
    if (ole_route_span_stats(c->rt, c->r, &v, &n)) return OLE_ENUM;
    int rc = ole_spans_csv(v, n, 1, f);
    free(v);
    return rc;
}

static int write_masts(const route_out *c, FILE *f)
{
    fputs("section,mast,x_m,uplift_max_mm\n", f);
    for (int i = 0; i < c->r->n_sec; i++) {
        const ole_route_sec_result *q = &c->r->sec[i];
        for (int j = 0; j < q->n_masts && q->mast_x_m; j++) {
            fprintf(f, "%d,%d,%.6f,", i, j + 1, q->mast_x_m[j]);
            cnum(f, "%.6f", q->uplift_max_m ? q->uplift_max_m[j] * 1e3 : NAN);
            fputc('\n', f);
        }
    }
    return ferror(f) ? OLE_EIO : OLE_OK;
}

static int write_events(const route_out *c, FILE *f)
{
    static const char *kinds[] = { "dropper_slack", "dropper_taut", "contact_loss", "contact_restore" };
    fputs("t_s,x_m,event,index,section\n", f);
    for (size_t i = 0; i < c->r->n_events; i++) {
        const ole_route_event *e = &c->r->events[i];
        fprintf(f, "%.7f,%.4f,%s,%d,%d\n", e->t_s, e->x_m, e->kind >= 0 && e->kind < OLE_EV_KINDS ? kinds[e->kind] : "unknown",
                e->index, e->section);
    }
    return ferror(f) ? OLE_EIO : OLE_OK;
}

/* ---------------------------------------------------------------- summary.json */

static void jevents(FILE *f, const long *ev)
{
    fprintf(f, "{ \"dropper_slack\": %ld, \"dropper_taut\": %ld, \"contact_loss\": %ld, \"contact_restore\": %ld }",
            ev[OLE_EV_DROPPER_SLACK], ev[OLE_EV_DROPPER_TAUT], ev[OLE_EV_CONTACT_LOSS], ev[OLE_EV_CONTACT_RESTORE]);
}

/* contact range: pantograph p's head height, filtered as the force, over the window */
static void head_range(const route_out *c, int p, ole_range_stats *h)
{
    size_t ns = c->r->n_samples;
    double *v = c->r->head_m ? malloc(sizeof *v * ns) : NULL;
    h->mean = h->min = h->max = h->range = NAN;
    h->n = 0;
    if (v && !ole_lowpass_desc(&c->rt->d, c->r->head_m + (size_t)p * ns, ns, c->r->sample_hz, v))
        ole_range_stats_compute(c->r->x_m + (size_t)p * ns, v, ns, c->rt->d.window_m[0], c->rt->d.window_m[1], h);
    free(v);
}

static void summary_head(const route_out *c, FILE *f)
{
    const ole_desc *d = &c->rt->d;
    const ole_run_opts *o = &c->o->o;
    const ole_route_results *r = c->r;
    long unk = ole_route_unknowns_max(c->rt, r, c->w);
    fprintf(f, "{ \"schema_version\": \"1\", \"olesim_version\": \"%s\", \"model\": ", OLESIM_VERSION);
    ole_jstr(f, c->rt->path);
    fputs(", \"name\": ", f); ole_jstr(f, c->rt->name);
    fputs(", \"speed_kmh\": ", f); ole_jnum(f, o->speed_kmh);
    if (o->reduction == OLE_RED_CMS)   /* every section on component modes: their sums over the sections are in sections[] */
        fprintf(f, ",\n  \"integrator\": \"%s\", \"reduction\": \"cms\", \"cms_fmax_hz\": %.6g, \"modes\": null, \"unknowns\": ",
                ole_integrator_name(o->integrator), o->fmax_hz);
    else
        fprintf(f, ",\n  \"integrator\": \"%s\", \"reduction\": \"none\", \"modes\": null, \"unknowns\": ", ole_integrator_name(o->integrator));
    if (unk >= 0) fprintf(f, "%ld,\n", unk); else fputs("null,\n", f);
    fprintf(f, "  \"rtol\": %.3g, \"atol_m\": %.3g, \"newmark_dt_s\": %.4g, \"hht_alpha\": %.4g, \"element_max_m\": %.4g,\n",
            o->rtol, o->atol_m, o->newmark_dt_s, o->hht_alpha, d->element_max_m);
    fprintf(f, "  \"simulated_s\": %.6g, \"wall_s\": %.4f,\n", r->simulated_s, r->t_compile_s + r->t_integration_s + r->t_post_s);
    fprintf(f, "  \"timing_s\": { \"setup\": null, \"static\": %.4f, \"eigen\": 0, \"integration\": %.4f, \"post\": %.4f },\n",
            r->t_compile_s, r->t_integration_s, r->t_post_s);
    fprintf(f, "  \"sample_hz\": %.10g, \"filter\": \"%s-%gHz\",\n", r->sample_hz,
            d->filter == OLE_FILTER_BUTTER ? "butterworth" : "fft", d->cutoff_hz);
    fprintf(f, "  \"window_m\": [%.10g, %.10g],\n  \"pantographs\": [", d->window_m[0], d->window_m[1]);
    for (int p = 0; p < r->n_panto; p++) {
        ole_range_stats h;
        head_range(c, p, &h);
        fprintf(f, "%s\n    { \"index\": %d, \"offset_m\": %.10g, ", p ? "," : "", p, d->panto[p].offset_m);
        ole_jstats_n(f, &r->stats[p]);
        fputs(", \"contact_range_mm\": ", f); ole_jnum(f, h.range * 1e3);
        fputs(", \"head_mean_m\": ", f); ole_jnum(f, h.mean);
        fputs(" }", f);
    }
    fputs(" ],\n", f);
}

/* the largest uplift recorded at route chainage x by any section with a mast there */
static double uplift_at(const ole_route_results *r, double x)
{
    double mx = NAN;
    for (int i = 0; i < r->n_sec; i++)
        for (int j = 0; j < r->sec[i].n_masts && r->sec[i].mast_x_m && r->sec[i].uplift_max_m; j++)
            if (fabs(r->sec[i].mast_x_m[j] - x) <= MAST_TOL && isfinite(r->sec[i].uplift_max_m[j]) && !(r->sec[i].uplift_max_m[j] <= mx))
                mx = r->sec[i].uplift_max_m[j];
    return mx;
}

static void summary_supports(const route_out *c, FILE *f)
{
    const ole_desc *d = &c->rt->d;
    double all = NAN;
    int first = 1;
    fputs("  \"supports\": [", f);
    for (int i = 0; i < c->rt->n_masts; i++) {
        double x = c->rt->mast_x_m[i], u = uplift_at(c->r, x);
        if (x < d->window_m[0] - X_TOL || x > d->window_m[1] + X_TOL) continue;
        fprintf(f, "%s { \"x_m\": %.10g, \"uplift_max_mm\": ", first ? "" : ",", x);
        ole_jnum(f, u * 1e3);
        fputs(" }", f);
        if (isfinite(u) && !(u <= all)) all = u;
        first = 0;
    }
    fputs(" ],\n  \"uplift_max_mm\": ", f);
    ole_jnum(f, all * 1e3);
    fputs(",\n  \"events\": ", f);
    jevents(f, c->r->ev_count);
    fputs(",\n", f);
}

/* the section writer's numbers of section i (NAN without the writer) */
static const ole_route_sec_summary *sec_summary(const route_out *c, int i)
{
    return c->w && c->w->sec[i].done ? &c->w->sec[i] : NULL;
}

static void summary_line_numbers(const route_out *c, const ole_route_sec_summary *s, FILE *f, const char *indent)
{
    fprintf(f, "%s\"dropper_force_max_N\": ", indent); ole_jnum(f, s ? s->dropper_force_max_N : NAN);
    fputs(", \"dropper_force_range_max_N\": ", f); ole_jnum(f, s ? s->dropper_force_range_max_N : NAN);
    fputs(", \"cw_stress_range_max_MPa\": ", f); ole_jnum(f, s ? s->cw_stress_range_max_MPa : NAN);
    fputs(", \"damage_max\": ", f); ole_jnum(f, s ? s->damage_max : NAN);
    fputs(", \"wear_index_max\": ", f); ole_jnum(f, s ? s->wear_index_max : NAN);
    fputs(", \"wear_index_max_x_m\": ", f); ole_jnum(f, s ? s->wear_index_max_x_m : NAN);
    (void)c;
}

static void summary_section(const route_out *c, FILE *f, int i)
{
    const ole_route_section *s = &c->rt->sec[i];
    const ole_route_sec_result *q = &c->r->sec[i];
    const ole_route_sec_summary *w = sec_summary(c, i);
    fprintf(f, "%s\n    { \"index\": %d, \"name\": ", i ? "," : "", i);
    ole_jstr(f, s->name);
    fprintf(f, ", \"x0_m\": %.10g, \"length_m\": %.10g, \"overlap_spans\": %d, \"own_m\": [%.10g, %.10g], \"reached\": %s,\n",
            s->x0_m, s->length_m, s->overlap_spans, s->own_m[0], s->own_m[1], sec_reached(c->r, i) ? "true" : "false");
    fputs("      \"pantographs\": [", f);
    for (int p = 0; p < c->r->n_panto; p++) {
        fprintf(f, "%s { \"index\": %d, ", p ? "," : "", p);
        ole_jstats_n(f, &q->stats[p]);
        fputs(", \"contact_s\": ", f); ole_jnum(f, q->contact_s[p]);
        fputs(" }", f);
    }
    fputs(" ],\n      \"uplift_max_mm\": ", f); ole_jnum(f, sec_uplift_max(q) * 1e3);
    fputs(", \"events\": ", f); jevents(f, q->ev_count);
    fputs(",\n      \"t_on_s\": ", f); ole_jnum(f, q->t_on_s);
    fputs(", \"t_off_s\": ", f); ole_jnum(f, q->t_off_s);
    fputs(", \"compile_s\": ", f); ole_jnum(f, q->compile_s);
    fputs(", \"bytes\": ", f); ole_jnum(f, q->bytes);
    fputs(", \"unknowns\": ", f);
    if (w) fprintf(f, "%d", w->unknowns); else fputs("null", f);
    fputs(",\n", f);
    summary_line_numbers(c, w, f, "      ");
    fputs(" }", f);
}

/* the route-wide maxima of the sections' numbers */
static void summary_line_max(const route_out *c, FILE *f)
{
    ole_route_sec_summary m = { 1, 0, NAN, NAN, NAN, NAN, NAN, NAN };
    int any = 0;
    for (int i = 0; i < c->rt->n_sec; i++) {
        const ole_route_sec_summary *s = sec_summary(c, i);
        if (!s) continue;
        any = 1;
        if (!(s->dropper_force_max_N <= m.dropper_force_max_N)) m.dropper_force_max_N = s->dropper_force_max_N;
        if (!(s->dropper_force_range_max_N <= m.dropper_force_range_max_N)) m.dropper_force_range_max_N = s->dropper_force_range_max_N;
        if (!(s->cw_stress_range_max_MPa <= m.cw_stress_range_max_MPa)) m.cw_stress_range_max_MPa = s->cw_stress_range_max_MPa;
        if (!(s->damage_max <= m.damage_max)) m.damage_max = s->damage_max;
        if (!(s->wear_index_max <= m.wear_index_max)) { m.wear_index_max = s->wear_index_max; m.wear_index_max_x_m = s->wear_index_max_x_m; }
    }
    summary_line_numbers(c, any ? &m : NULL, f, "  ");
    fputs(",\n", f);
}

static void summary_overlaps(const ole_route_overlap *v, int n, FILE *f)
{
    fputs("  \"overlaps\": [", f);
    for (int i = 0, k = 0; i < n; i++) {
        const ole_route_overlap *o = &v[i];
        int first = i == 0 || v[i - 1].sec != o->sec, last = i + 1 == n || v[i + 1].sec != o->sec;
        if (first)
            fprintf(f, "%s\n    { \"index\": %d, \"leaving\": %d, \"arriving\": %d, \"x0_m\": %.10g, \"x1_m\": %.10g, \"pantographs\": [",
                    k ? "," : "", k + 1, o->sec - 1, o->sec, o->x0_m, o->x1_m), k++;
        fprintf(f, "%s\n      { \"index\": %d, \"samples\": %zu, \"mean_N\": ", first ? "" : ",", o->panto, o->n);
        ole_jnum(f, o->mean_N); fputs(", \"max_N\": ", f); ole_jnum(f, o->max_N); fputs(", \"min_N\": ", f); ole_jnum(f, o->min_N);
        fputs(", \"raw_max_N\": ", f); ole_jnum(f, o->raw_max_N); fputs(", \"raw_min_N\": ", f); ole_jnum(f, o->raw_min_N);
        fputs(", \"jump_max_N\": ", f); ole_jnum(f, o->jump_max_N); fputs(", \"jump_x_m\": ", f); ole_jnum(f, o->jump_x_m);
        fputs(", \"jump_ref_N\": ", f); ole_jnum(f, o->jump_ref_N);
        fputs(", \"double_contact_s\": ", f); ole_jnum(f, o->double_s); fputs(", \"double_contact_m\": ", f); ole_jnum(f, o->double_m);
        fputs(", \"handover_x_m\": ", f); ole_jnum(f, o->cross_x_m);
        fputs(", \"share_leaving\": ", f); ole_jnum(f, o->share_leaving); fputs(", \"share_arriving\": ", f); ole_jnum(f, o->share_arriving);
        fputs(" }", f);
        if (last) fputs(" ] }", f);
    }
    fputs(" ],\n", f);
}

static int write_summary(const route_out *c, FILE *f)
{
    const ole_route_results *r = c->r;
    ole_route_overlap *ov = NULL;
    ole_span_stat *sp = NULL;
    int nov, nsp, rc = OLE_ENUM;
    if (ole_route_overlaps(c->rt, r, &ov, &nov) || ole_route_span_stats(c->rt, r, &sp, &nsp)) goto done;
    summary_head(c, f);
    summary_supports(c, f);
    fprintf(f, "  \"route\": { \"length_m\": %.10g, \"n_sections\": %d, \"max_active\": %d, \"peak_bytes\": ",
            c->rt->length_m, c->rt->n_sec, r->max_active);
    ole_jnum(f, r->peak_bytes);
    fputs(" },\n  \"sections\": [", f);
    for (int i = 0; i < c->rt->n_sec; i++) summary_section(c, f, i);
    fputs(" ],\n", f);
    summary_overlaps(ov, nov, f);
    if ((rc = ole_spans_json(sp, nsp, OLE_WORST_SPANS, f))) goto done;
    summary_line_max(c, f);
    fprintf(f, "  \"solver\": { \"steps\": %ld, \"residual_evals\": null, \"jacobian_evals\": null, \"factorizations\": %ld } }\n",
            r->steps, r->factorizations);
    rc = ferror(f) ? OLE_EIO : OLE_OK;
done:
    free(ov);
    free(sp);
    return rc;
}

/* ---------------------------------------------------------------- the folder */

static int write_atomic(const char *dir, const char *name, route_writer_fn fn, const route_out *c, char *err, size_t errlen)
{
    ole_afile a;
    int rc = ole_afile_open(&a, dir, name, err, errlen);
    return rc ? rc : ole_afile_commit(&a, fn(c, a.f), err, errlen);
}

static int check_results(const ole_route *rt, const ole_route_results *r, char *err, size_t errlen)
{
    if (r->n_panto < 1 || r->n_panto > OLE_MAX_PANTO || rt->n_sec > OLE_MAX_SECTIONS || (rt->n_sec && !rt->sec) ||
        (rt->n_masts && !rt->mast_x_m) || r->n_sec != rt->n_sec || (rt->n_sec && !r->sec) || !r->n_samples || !r->t_s ||
        !r->x_m || !r->force_N || !r->force_filt_N || (r->n_events && !r->events)) {
        snprintf(err, errlen, "route outputs: results incomplete (%d pantographs, %d of %d sections, %zu samples; post-processed?)",
                 r->n_panto, r->n_sec, rt->n_sec, r->n_samples);
        return OLE_EINPUT;
    }
    return OLE_OK;
}

int ole_route_write_outputs(const ole_route *rt, const ole_route_opts *o, const ole_route_results *r,
                            const char *dir, char *err, size_t errlen)
{
    struct stat st;
    route_out c = { rt, o, r, o->section_done == ole_route_section_writer ? o->section_done_ctx : NULL };
    int rc = check_results(rt, r, err, errlen);
    if (rc) return rc;
    if (stat(dir, &st) == 0 && !S_ISDIR(st.st_mode)) { snprintf(err, errlen, "%s: exists and is not a folder", dir); return OLE_EIO; }
    if (ole_mkdir_p(dir)) { snprintf(err, errlen, "%s: cannot create the output folder: %s", dir, strerror(errno)); return OLE_EIO; }
    /* summary last: its presence marks a complete folder */
    rc = write_atomic(dir, "contact.csv", write_contact, &c, err, errlen);
    if (!rc) rc = write_atomic(dir, "sections.csv", write_sections, &c, err, errlen);
    if (!rc) rc = write_atomic(dir, "overlaps.csv", write_overlaps, &c, err, errlen);
    if (!rc) rc = write_atomic(dir, "spans.csv", write_spans, &c, err, errlen);
    if (!rc) rc = write_atomic(dir, "masts.csv", write_masts, &c, err, errlen);
    if (!rc) rc = write_atomic(dir, "events.csv", write_events, &c, err, errlen);
    if (!rc) rc = write_atomic(dir, "summary.json", write_summary, &c, err, errlen);
    if (!rc && !o->no_plots) rc = ole_route_plot(dir, err, errlen);
    return rc;
}

/* ---------------------------------------------------------------- plots */

/* the last line of the script's messages (its stderr, kept in DIR/.plot-route.log) into err */
static void plot_message(const char *log, const char *dir, char *err, size_t errlen)
{
    char line[400] = "", buf[400];
    FILE *f = fopen(log, "r");
    while (f && fgets(buf, sizeof buf, f)) if (buf[0] != '\n') snprintf(line, sizeof line, "%s", buf);
    if (f) fclose(f);
    line[strcspn(line, "\n")] = 0;
    snprintf(err, errlen, "%s: plots not written (%s; the CSV files and summary.json are complete)", dir, line[0] ? line : "plot-route.sh failed");
}

int ole_route_plot(const char *dir, char *err, size_t errlen)
{
    char data[4096], cmd[13000], log[4200];
    if (ole_datadir(data, sizeof data)) {
        snprintf(err, errlen, "%s: plots not written: no plot script at %s/scripts/plot-route.sh (set OLESIM_DATADIR)", dir, data);
        return OLE_EIO;
    }
    if (strchr(dir, '\'') || strchr(data, '\'')) { snprintf(err, errlen, "%s: plots not written: a quote in the folder's name", dir); return OLE_EIO; }
    snprintf(log, sizeof log, "%s/.plot-route.log", dir);
    snprintf(cmd, sizeof cmd, "bash '%s/scripts/plot-route.sh' '%s' 2> '%s'", data, dir, log);
    int rc = system(cmd) != 0 ? OLE_EIO : OLE_OK;
    if (rc) plot_message(log, dir, err, errlen);
    remove(log);
    return rc;
}

/* ---------------------------------------------------------------- per section */

typedef int (*model_writer_fn)(const ole_model *, const ole_run_opts *, const ole_results *, FILE *);

static int write_model_file(const char *dir, const char *name, model_writer_fn fn, const ole_model *m,
                            const ole_results *r, char *err, size_t errlen)
{
    ole_run_opts o;
    ole_afile a;
    memset(&o, 0, sizeof o);
    int rc = ole_afile_open(&a, dir, name, err, errlen);
    return rc ? rc : ole_afile_commit(&a, fn(m, &o, r, a.f), err, errlen);
}

/* DIR/sections/NN-NAME (NAME's characters other than letters, digits, '.', '_', '-' as '_') */
static void section_dir(const ole_route_writer *w, int sec, char *buf, size_t n)
{
    char name[64];
    const char *s = w->rt->sec[sec].name;
    size_t k = 0;
    for (; s[k] && k + 1 < sizeof name; k++)
        name[k] = (s[k] >= 'a' && s[k] <= 'z') || (s[k] >= 'A' && s[k] <= 'Z') || (s[k] >= '0' && s[k] <= '9') ||
                  s[k] == '.' || s[k] == '_' || s[k] == '-' ? s[k] : '_';
    name[k] = 0;
    if (!k || !strcmp(name, ".") || !strcmp(name, "..")) snprintf(name, sizeof name, "section");
    snprintf(buf, n, "%s/sections/%0*d-%s", w->dir, w->rt->n_sec > 100 ? 3 : 2, sec, name);
}

static void span_of(const double *x, size_t n, double *mx, double *mn)
{
    *mx = -INFINITY; *mn = INFINITY;
    for (size_t k = 0; k < n; k++) { *mx = fmax(*mx, x[k]); *mn = fmin(*mn, x[k]); }
}

static double nanmax(double a, double b) { return isnan(a) || b > a ? b : a; }

/* the section's numbers for summary.json, from its model and record */
static void section_numbers(const ole_model *m, const ole_results *r, double x0, ole_route_sec_summary *s)
{
    size_t ns = r->n_samples;
    s->unknowns = m->n_dof;
    s->dropper_force_max_N = s->dropper_force_range_max_N = s->cw_stress_range_max_MPa = s->damage_max = NAN;
    for (int d = 0; d < r->n_live && ns; d++) {
        double mx, mn;
        span_of(r->dropper_N + (size_t)d * ns, ns, &mx, &mn);
        s->dropper_force_max_N = nanmax(s->dropper_force_max_N, mx);
        s->dropper_force_range_max_N = nanmax(s->dropper_force_range_max_N, mx - mn);
        double D = ole_dropper_damage(m, r, d);
        if (isfinite(D)) s->damage_max = nanmax(s->damage_max, D);
    }
    for (int i = 0; ole_has_stress(m) && i < r->n_sloc && ns; i++) {
        double mx, mn;
        span_of(r->cw_kappa + (size_t)i * ns, ns, &mx, &mn);
        s->cw_stress_range_max_MPa = nanmax(s->cw_stress_range_max_MPa, 1e-6 * m->desc.cw_E_Pa * m->desc.cw_fibre_m * (mx - mn));
        double D = ole_cw_damage(m, r, i);
        if (isfinite(D)) s->damage_max = nanmax(s->damage_max, D);
    }
    int nb = ole_wear_nbins(m);
    double *me = malloc(sizeof *me * (size_t)nb), *el = malloc(sizeof *el * (size_t)nb), w = ole_wear_bin_m(&m->desc);
    s->wear_index_max = s->wear_index_max_x_m = NAN;
    if (me && el) {
        ole_wear_compute(m, r, me, el, nb);
        for (int b = 0; b < nb; b++)
            if (!(me[b] + el[b] <= s->wear_index_max)) { s->wear_index_max = me[b] + el[b]; s->wear_index_max_x_m = x0 + (b + 0.5) * w; }
    }
    free(me);
    free(el);
}

int ole_route_section_writer(void *ctx, int sec, const ole_model *m, const ole_results *r, char *err, size_t errlen)
{
    ole_route_writer *w = ctx;
    char dir[4400];
    if (!w || !w->rt || !m || !r || sec < 0 || sec >= w->rt->n_sec || sec >= OLE_MAX_SECTIONS) {
        snprintf(err, errlen, "section writer: no route, model or record for section %d", sec);
        return OLE_EINPUT;
    }
    section_dir(w, sec, dir, sizeof dir);
    char rel[4500];
    snprintf(rel, sizeof rel, "%s/", dir + strlen(w->dir) + 1);   /* "sections/NN-NAME/": a folder of this run's */
    if (ole_mkdir_p(dir) || ole_ledger_add(w->dir, rel)) {
        snprintf(err, errlen, "%s: cannot create the section's folder: %s", dir, strerror(errno));
        return OLE_EIO;
    }
    int rc = write_model_file(dir, "droppers.csv", ole_write_droppers_csv, m, r, err, errlen);
    if (!rc) rc = write_model_file(dir, "damage.csv", ole_write_damage_csv, m, r, err, errlen);
    if (!rc) rc = write_model_file(dir, "support_forces.csv", ole_write_support_forces_csv, m, r, err, errlen);
    if (!rc) rc = write_model_file(dir, "wear.csv", ole_write_wear_csv, m, r, err, errlen);
    if (!rc && ole_has_stress(m)) rc = write_model_file(dir, "cw_stress.csv", ole_write_cw_stress_csv, m, r, err, errlen);
    if (rc) return rc;
    section_numbers(m, r, w->rt->sec[sec].x0_m, &w->sec[sec]);
    w->sec[sec].done = 1;
    return OLE_OK;
}
