/* handle.c: the handle API (olesim.h, "Handles"): the library for bindings that cannot mirror
 * its structs (Python's ctypes: python/olesim).  A model handle is a model file read, its keys
 * set and built as every run's (ole_model_build); a run handle is one run of it made as the
 * command line makes it (ole_run_model), its records as flat row-major arrays by name, its
 * summary.json as olesim run writes it, and for a validation case its verdict (validate.c's
 * rule for a band, measured.c's comparison for a measured record).  Options are "KEY=VALUE"
 * text, so a binding passes new ones without a new function. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"
#include "base/json_write.h"
#include "base/wallclock.h"
#include "validate/measured.h"

struct ole_hmodel {
    ole_desc d;
    ole_model *m;
    char *info;                 /* ole_hmodel_info's JSON */
};

struct ole_hrun {
    const ole_model *m;         /* the handle's model, or own->m for a validation case's run */
    ole_hmodel *own;
    ole_run_opts o;
    ole_results r;
    char *summary, *verdict;    /* summary.json; a case's verdict (NULL: no case) */
    double case_values[OLE_NQ];
    double *mast_x, *dropper_x, *events;   /* the arrays ole_results does not hold as such */
};

/* text written by fn into a malloc'ed string (NULL when out of memory or fn fails) */
typedef int (*text_fn)(FILE *f, const void *a, const void *b);
static char *text_of(text_fn fn, const void *a, const void *b)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (!f) return NULL;
    int rc = fn(f, a, b);
    if (fclose(f) != 0 || rc) { free(buf); return NULL; }
    return buf;
}

static void jlist(FILE *f, const char *key, const double *v, int n, double scale)
{
    fprintf(f, ", \"%s\": [", key);
    for (int i = 0; i < n; i++) { fputs(i ? ", " : "", f); ole_jnum(f, v[i] * scale); }
    fputc(']', f);
}

static int model_info(FILE *f, const void *a, const void *b)
{
    (void)b;
    const ole_model *m = a;
    const ole_desc *d = &m->desc;
    fputs("{ \"name\": ", f); ole_jstr(f, d->name);
    fputs(", \"path\": ", f); ole_jstr(f, d->path);
    fputs(", \"speed_kmh\": ", f); ole_jnum(f, d->speed_kmh);
    fprintf(f, ", \"integrator\": \"%s\"", ole_integrator_name(d->integrator));
    fputs(", \"window_m\": [", f); ole_jnum(f, d->window_m[0]); fputs(", ", f); ole_jnum(f, d->window_m[1]); fputc(']', f);
    fprintf(f, ", \"pantographs\": %d, \"spans\": %d, \"unknowns\": %d", d->n_panto, d->n_spans, m->n_dof);
    fputs(", \"line_m\": ", f); ole_jnum(f, m->mast_x_m[m->n_masts - 1]);
    fputs(", \"wave_speed_m_s\": ", f); ole_jnum(f, m->wave_speed_m_s);
    jlist(f, "mast_x_m", m->mast_x_m, m->n_masts, 1.0);
    fputs(", \"dropper_x_m\": [", f);
    for (int i = 0, k = 0; i < m->n_droppers; i++)
        if (!m->droppers[i].missing) { fputs(k++ ? ", " : "", f); ole_jnum(f, m->droppers[i].x_m); }
    fputs("] }\n", f);
    return ferror(f) ? OLE_EIO : OLE_OK;
}

int ole_hmodel_open(const char *path, const char *const *sets, int n_sets, int n_panto, ole_hmodel **out, char *err,
                    size_t errlen)
{
    ole_hmodel *h = calloc(1, sizeof *h);
    *out = NULL;
    if (!h) { snprintf(err, errlen, "out of memory"); return OLE_ENUM; }
    int rc = ole_desc_load(path, sets, n_sets, &h->d, err, errlen);
    if (!rc && n_panto > h->d.n_panto) {
        snprintf(err, errlen, "%s: %d pantographs asked for: the file has %d", path, n_panto, h->d.n_panto);
        rc = OLE_EINPUT;
    }
    if (!rc && n_panto > 0) h->d.n_panto = n_panto;
    if (!rc && (rc = ole_model_build(&h->d, &h->m, err, errlen))) {
        char why[OLE_ERRLEN];
        snprintf(why, sizeof why, "%s", err);
        snprintf(err, errlen, "%s: %s", path, why);
    }
    if (!rc && !(h->info = text_of(model_info, h->m, NULL))) { snprintf(err, errlen, "out of memory"); rc = OLE_ENUM; }
    if (rc) ole_hmodel_free(h);
    else *out = h;
    return rc;
}

void ole_hmodel_free(ole_hmodel *h)
{
    if (!h) return;
    ole_model_free(h->m);
    ole_desc_free(&h->d);
    free(h->info);
    free(h);
}

const char *ole_hmodel_info(const ole_hmodel *h) { return h ? h->info : NULL; }

const char *ole_version(void) { return OLESIM_VERSION; }

/* ---------------------------------------------------------------- run options */
static int opt_num(const char *k, const char *v, double lo, double *out, char *err, size_t errlen)
{
    char *end;
    errno = 0;
    double x = strtod(v, &end);
    if (!*v || *end || errno || !isfinite(x) || !(x >= lo)) {
        snprintf(err, errlen, "run option %s: a number >= %g is needed, got '%s'", k, lo, v);
        return OLE_EINPUT;
    }
    *out = x;
    return OLE_OK;
}

static int opt_flag(const char *k, const char *v, int *out, char *err, size_t errlen)
{
    if (!strcmp(v, "0") || !strcmp(v, "1")) { *out = v[0] == '1'; return OLE_OK; }
    snprintf(err, errlen, "run option %s: unknown '%s'", k, v);
    return OLE_EINPUT;
}

#define RUN_KEYS "speed_kmh, integrator, reduction, modes, fmax_hz, static_correction_m, modal_static, modes_cache, " \
                 "modes_cache_max, rtol, atol_m, all_forces, allow_short_window, snapshots"

/* one "KEY=VALUE" into o (the defaults of the command line's run before it) */
static int run_option(ole_run_opts *o, const char *kv, char *err, size_t errlen)
{
    char k[64];
    const char *eq = strchr(kv, '=');
    if (!eq || eq == kv || (size_t)(eq - kv) >= sizeof k) { snprintf(err, errlen, "run option '%s': KEY=VALUE is needed", kv); return OLE_EINPUT; }
    memcpy(k, kv, (size_t)(eq - kv));
    k[eq - kv] = 0;
    const char *v = eq + 1;
    double x = 0;
    int i = 0, rc;
    if (!strcmp(k, "speed_kmh")) { rc = opt_num(k, v, 1e-300, &o->speed_kmh, err, errlen); }
    else if (!strcmp(k, "integrator") || !strcmp(k, "reduction")) {   /* the library's names, as the command line's */
        int red = !strcmp(k, "reduction");
        i = red ? ole_reduction_of_name(v) : ole_integrator_of_name(v);
        rc = i < 0 ? OLE_EINPUT : OLE_OK;
        if (rc) snprintf(err, errlen, "run option %s: unknown '%s' (%s)", k, v, red ? ole_reduction_names() : ole_integrator_names());
        else if (red) o->reduction = i;
        else o->integrator = i;
    }
    else if (!strcmp(k, "modes")) {
        rc = opt_num(k, v, 1, &x, err, errlen);
        if (!rc && (x != floor(x) || x > 1e6)) { snprintf(err, errlen, "run option modes: a whole number >= 1, got '%s'", v); rc = OLE_EINPUT; }
        o->n_modes = (int)x;
    }
    else if (!strcmp(k, "fmax_hz")) rc = opt_num(k, v, 1e-300, &o->fmax_hz, err, errlen);
    else if (!strcmp(k, "static_correction_m")) rc = opt_num(k, v, 0, &o->modal_contact_step_m, err, errlen);
    else if (!strcmp(k, "modal_static")) rc = opt_flag(k, v, &o->modal_static, err, errlen);
    else if (!strcmp(k, "modes_cache")) { o->modes_cache_dir = *v ? v : NULL; rc = OLE_OK; }
    else if (!strcmp(k, "modes_cache_max")) rc = ole_modes_cache_parse_size(v, &o->modes_cache_max_bytes, err, errlen);
    else if (!strcmp(k, "rtol")) rc = opt_num(k, v, 1e-300, &o->rtol, err, errlen);
    else if (!strcmp(k, "atol_m")) rc = opt_num(k, v, 1e-300, &o->atol_m, err, errlen);
    else if (!strcmp(k, "all_forces")) rc = opt_flag(k, v, &o->forces_all, err, errlen);
    else if (!strcmp(k, "allow_short_window")) rc = opt_flag(k, v, &o->allow_short_window, err, errlen);
    else if (!strcmp(k, "snapshots")) {
        rc = OLE_OK;
        o->n_snapshots = 0;
        for (const char *p = v; !rc;) {
            char *end;
            double xs = strtod(p, &end);
            if (end == p || !isfinite(xs) || o->n_snapshots == OLE_MAX_SNAP || (*end && *end != ',')) {
                snprintf(err, errlen, "run option snapshots: at most %d positions X,X,... (m), got '%s'", OLE_MAX_SNAP, v);
                rc = OLE_EINPUT;
            } else o->snapshot_x_m[o->n_snapshots++] = xs;
            if (!*end) break;
            p = end + 1;
        }
    } else { snprintf(err, errlen, "unknown run option '%s' (" RUN_KEYS ")", k); rc = OLE_EINPUT; }
    return rc;
}

/* ---------------------------------------------------------------- runs */
static int summary_of(FILE *f, const void *a, const void *b)
{
    const ole_hrun *r = a;
    (void)b;
    return ole_write_summary_json(r->m, &r->o, &r->r, f);
}

void ole_hrun_free(ole_hrun *r)
{
    if (!r) return;
    ole_results_free(&r->r);
    ole_hmodel_free(r->own);
    free(r->summary); free(r->verdict); free(r->mast_x); free(r->dropper_x); free(r->events);
    free(r);
}

/* the flat arrays ole_results does not hold as such */
static int flat_arrays(ole_hrun *h)
{
    const ole_model *m = h->m;
    const ole_results *r = &h->r;
    h->mast_x = malloc(sizeof(double) * (size_t)(m->n_masts + 1));
    h->dropper_x = malloc(sizeof(double) * (size_t)(r->n_live + 1));
    h->events = malloc(sizeof(double) * (4 * r->n_events + 1));
    if (!h->mast_x || !h->dropper_x || !h->events) return OLE_ENUM;
    memcpy(h->mast_x, m->mast_x_m, sizeof(double) * (size_t)m->n_masts);
    for (int i = 0; i < r->n_live; i++) h->dropper_x[i] = m->droppers[r->live_dropper[i]].x_m;
    for (size_t e = 0; e < r->n_events; e++) {
        double *o = h->events + 4 * e;
        o[0] = r->events[e].t_s; o[1] = r->events[e].x_m; o[2] = r->events[e].kind; o[3] = r->events[e].index;
    }
    ole_case_values(r, h->case_values);
    return OLE_OK;
}

/* a run of model m with the options; speed_kmh > 0 set after them (a validation case's speed); own
 * (may be NULL) becomes the run's, also on failure */
static int run_of(const ole_model *m, ole_hmodel *own, const char *const *opts, int n_opts, double speed_kmh,
                  ole_hrun **out, char *err, size_t errlen)
{
    ole_hrun *h = calloc(1, sizeof *h);
    *out = NULL;
    if (!h) { ole_hmodel_free(own); snprintf(err, errlen, "out of memory"); return OLE_ENUM; }
    h->m = m;
    h->own = own;
    ole_run_opts_default(&m->desc, &h->o);
    int rc = OLE_OK;
    for (int i = 0; i < n_opts && !rc; i++) rc = run_option(&h->o, opts[i], err, errlen);
    if (!rc && speed_kmh > 0) h->o.speed_kmh = speed_kmh;
    if (!rc && h->o.reduction == OLE_RED_MODAL && !h->o.n_modes && !(h->o.fmax_hz > 0)) {
        snprintf(err, errlen, "reduction=modal needs modes=N or fmax_hz=HZ");
        rc = OLE_EINPUT;
    }
    if (!rc) {
        char why[OLE_ERRLEN];
        if ((rc = ole_run_model(m, &h->o, &h->r, why, sizeof why))) snprintf(err, errlen, "%s: %s", m->desc.path, why);
    }
    if (!rc && (flat_arrays(h) || !(h->summary = text_of(summary_of, h, NULL)))) { snprintf(err, errlen, "out of memory"); rc = OLE_ENUM; }
    if (rc) ole_hrun_free(h);
    else *out = h;
    return rc;
}

int ole_hrun_new(const ole_hmodel *hm, const char *const *opts, int n_opts, ole_hrun **out, char *err, size_t errlen)
{
    *out = NULL;
    if (!hm) { snprintf(err, errlen, "no model"); return OLE_EINPUT; }
    return run_of(hm->m, NULL, opts, n_opts, 0, out, err, errlen);
}

const char *ole_hrun_summary(const ole_hrun *r) { return r ? r->summary : NULL; }
const char *ole_hrun_verdict(const ole_hrun *r) { return r ? r->verdict : NULL; }

const char *ole_hrun_arrays(void)
{
    return "t_s,x_m,force_N,force_filtered_N,head_m,head_filtered_m,wire_m,uplift_m,mast_x_m,dropper_N,dropper_x_m,"
           "support_N,arm_N,events,case_values";
}

const double *ole_hrun_array(const ole_hrun *h, const char *name, int *rows, long *cols)
{
    if (!h || !name) return NULL;
    const ole_results *r = &h->r;
    long ns = (long)r->n_samples;
    int np = r->n_panto, nm = h->m->n_masts;
    const struct { const char *name; const double *p; int rows; long cols; } t[] = {
        { "t_s", r->t_s, 1, ns }, { "x_m", r->x_m, np, ns }, { "force_N", r->force_N, np, ns },
        { "force_filtered_N", r->force_filt_N, np, ns }, { "head_m", r->head_m, np, ns },
        { "head_filtered_m", r->head_filt_m, np, ns }, { "wire_m", r->wire_m, np, ns },
        { "uplift_m", r->uplift_m, nm, ns }, { "mast_x_m", h->mast_x, 1, nm },
        { "dropper_N", r->dropper_N, r->n_live, ns }, { "dropper_x_m", h->dropper_x, 1, r->n_live },
        { "support_N", r->support_N, nm, ns }, { "arm_N", r->arm_N, nm, ns },
        { "events", h->events, (int)r->n_events, 4 }, { "case_values", h->case_values, 1, OLE_NQ },
    };
    for (size_t i = 0; i < sizeof t / sizeof t[0]; i++)
        if (!strcmp(name, t[i].name)) { *rows = t[i].rows; *cols = t[i].cols; return t[i].p; }
    return NULL;
}

int ole_hrun_write(const ole_hrun *r, const char *dir, char *err, size_t errlen)
{
    if (!r) { snprintf(err, errlen, "no run"); return OLE_EINPUT; }
    int rc = ole_output_prepare(dir, err, errlen);
    return rc ? rc : ole_write_run(r->m, &r->o, &r->r, dir, err, errlen);
}

/* ---------------------------------------------------------------- validation cases */
struct ole_hcase {
    ole_case c;
    char *info;
};

static int case_info(FILE *f, const void *a, const void *b)
{
    (void)b;
    const ole_case *c = a;
    fputs("{ \"name\": ", f); ole_jstr(f, c->name);
    fputs(", \"model\": ", f); ole_jstr(f, c->model);
    fputs(", \"speed_kmh\": ", f); ole_jnum(f, c->speed_kmh);
    fputs(", \"sets\": [", f);
    for (int i = 0; i < c->n_sets; i++) { fputs(i ? ", " : "", f); ole_jstr(f, c->sets[i]); }
    fputs("], \"measured\": ", f);
    if (c->measured) ole_jstr(f, c->measured->file); else fputs("null", f);
    fputs(", \"bands\": {", f);
    for (int q = 0; q < OLE_NQ; q++) {
        fprintf(f, "%s \"%s\": ", q ? "," : "", ole_quantity_names[q]);
        if (isnan(c->band[q][0])) { fputs("null", f); continue; }
        fputc('[', f); ole_jnum(f, c->band[q][0]); fputs(", ", f); ole_jnum(f, c->band[q][1]); fputc(']', f);
    }
    fputs(" } }\n", f);
    return ferror(f) ? OLE_EIO : OLE_OK;
}

int ole_hcase_open(const char *path, ole_hcase **out, char *err, size_t errlen)
{
    ole_hcase *h = calloc(1, sizeof *h);
    *out = NULL;
    if (!h) { snprintf(err, errlen, "out of memory"); return OLE_ENUM; }
    int rc = ole_case_load(path, &h->c, err, errlen);
    if (rc) { free(h); return rc; }
    if (!(h->info = text_of(case_info, &h->c, NULL))) { ole_hcase_free(h); snprintf(err, errlen, "out of memory"); return OLE_ENUM; }
    *out = h;
    return OLE_OK;
}

void ole_hcase_free(ole_hcase *h)
{
    if (!h) return;
    ole_case_free(&h->c);
    free(h->info);
    free(h);
}

const char *ole_hcase_info(const ole_hcase *h) { return h ? h->info : NULL; }

/* the verdict of a band case: each row's value, band and verdict (validate.c's rule) */
static int band_verdict(FILE *f, const void *a, const void *b)
{
    const ole_case *c = a;
    const ole_hrun *h = b;
    int all = 1;
    fputs("{ \"name\": ", f); ole_jstr(f, c->name);
    fputs(", \"speed_kmh\": ", f); ole_jnum(f, c->speed_kmh);
    fputs(", \"rows\": [", f);
    for (int q = 0; q < OLE_NQ; q++) {
        int ok = ole_case_row_pass(c->band[q], h->case_values[q]);
        all &= ok;
        fprintf(f, "%s { \"quantity\": \"%s\", \"value\": ", q ? "," : "", ole_quantity_names[q]);
        ole_jnum(f, h->case_values[q]);
        fputs(", \"min\": ", f); ole_jnum(f, c->band[q][0]);
        fputs(", \"max\": ", f); ole_jnum(f, c->band[q][1]);
        fprintf(f, ", \"pass\": %s }", ok ? "true" : "false");
    }
    fputs(" ], \"contact_range_mm\": ", f); ole_jnum(f, h->r.head[0].range * 1e3);
    fprintf(f, ", \"pass\": %s }\n", all ? "true" : "false");
    return ferror(f) ? OLE_EIO : OLE_OK;
}

/* the verdict against a measured record: each criterion, and the alignments */
static int measured_verdict(FILE *f, const void *a, const void *b)
{
    const ole_case *c = a;
    const ole_comparison *cm = b;
    int all = 1;
    fputs("{ \"name\": ", f); ole_jstr(f, c->name);
    fputs(", \"speed_kmh\": ", f); ole_jnum(f, c->speed_kmh);
    fputs(", \"rows\": [", f);
    for (int q = 0; q < OLE_NCR; q++) {
        const ole_criterion *r = &cm->cr[q];
        all &= !r->assessed || r->pass;
        fprintf(f, "%s { \"quantity\": \"%s\", \"value\": ", q ? "," : "", ole_criterion_names[q]);
        ole_jnum(f, r->model);
        const double v[4] = { r->measured, r->diff_pct, r->min, r->max };
        const char *k[4] = { "measured", "diff_pct", "min", "max" };
        for (int i = 0; i < 4; i++) { fprintf(f, ", \"%s\": ", k[i]); ole_jnum(f, v[i]); }
        fprintf(f, ", \"assessed\": %s, \"pass\": %s }", r->assessed ? "true" : "false", r->assessed ? (r->pass ? "true" : "false") : "null");
    }
    fputs(" ]", f);
    const ole_alignment *al[2] = { &cm->force, &cm->height };
    const char *ak[2] = { "force_alignment", "height_alignment" };
    for (int i = 0; i < 2; i++) {
        fprintf(f, ", \"%s\": { \"corr\": ", ak[i]); ole_jnum(f, al[i]->corr);
        fputs(", \"rms\": ", f); ole_jnum(f, al[i]->rms * (i ? 1e3 : 1.0));
        fputs(", \"shift_m\": ", f); ole_jnum(f, al[i]->shift_m);
        fputs(" }", f);
    }
    fputs(", \"search_m\": ", f); ole_jnum(f, cm->search_m);
    fprintf(f, ", \"pass\": %s }\n", all ? "true" : "false");
    return ferror(f) ? OLE_EIO : OLE_OK;
}

int ole_hcase_run(const ole_hcase *hc, const char *const *sets, int n_sets, const char *const *opts, int n_opts,
                  ole_hrun **out, char *err, size_t errlen)
{
    *out = NULL;
    if (!hc) { snprintf(err, errlen, "no case"); return OLE_EINPUT; }
    const ole_case *c = &hc->c;
    const char **all = malloc(sizeof *all * (size_t)(c->n_sets + n_sets + 1));
    if (!all) { snprintf(err, errlen, "out of memory"); return OLE_ENUM; }
    for (int i = 0; i < c->n_sets; i++) all[i] = c->sets[i];     /* the case's keys, then the caller's */
    for (int i = 0; i < n_sets; i++) all[c->n_sets + i] = sets[i];
    ole_hmodel *hm;
    int rc = ole_hmodel_open(c->model, all, c->n_sets + n_sets, 0, &hm, err, errlen);
    free(all);
    if (rc) return rc;
    ole_record_data rec = { 0 };
    if (c->measured && (rc = ole_record_load(c->measured, hm->m, c->speed_kmh, &rec, err, errlen))) { ole_hmodel_free(hm); return rc; }
    ole_hrun *h;
    rc = run_of(hm->m, hm, opts, n_opts, c->speed_kmh, &h, err, errlen);
    if (!rc && c->measured) {
        ole_comparison cm;
        memset(&cm, 0, sizeof cm);
        rc = ole_compare_record(h->m, &h->r, c->measured, &rec, &cm, err, errlen);
        if (!rc) h->verdict = text_of(measured_verdict, c, &cm);
        ole_comparison_free(&cm);
    } else if (!rc) h->verdict = text_of(band_verdict, c, h);
    ole_record_free(&rec);
    if (!rc && !h->verdict) { snprintf(err, errlen, "out of memory"); rc = OLE_ENUM; }
    if (rc) ole_hrun_free(h);   /* NULL when the run failed */
    else *out = h;
    return rc;
}
