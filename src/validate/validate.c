/* validate.c: validation cases (validation/SUITE/CASE.yaml): a model, a speed,
 * optional overrides and the acceptance band of each EN 50318 quantity, or (second
 * stage) a measured record with a tolerance (src/validate/measured.c) and the filter both are
 * analysed with.  The case file names its model relative to itself. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"
#include "validate/measured.h"

const char *const ole_quantity_names[OLE_NQ] = { "mean_N", "std_N", "stat_max_N", "stat_min_N",
                                                 "max_N", "min_N", "uplift_max_mm", "loss_pct" };


static int bands(const char *path, const ole_ynode *b, ole_case *c, char *err, size_t errlen)
{
    if (b->kind != OLE_YMAP) return ole_ybad(err, errlen, path, b, "bands", "must be a mapping quantity: [min, max]");
    for (int i = 0; i < b->n; i++) {
        int q;
        for (q = 0; q < OLE_NQ && strcmp(b->keys[i], ole_quantity_names[q]); q++) {}
        char f[160];
        snprintf(f, sizeof f, "bands.%s", b->keys[i]);
        if (q == OLE_NQ) return ole_ybad(err, errlen, path, b->items[i], f, "unknown quantity (mean_N, std_N, stat_max_N, stat_min_N, max_N, min_N, uplift_max_mm, loss_pct)");
        const ole_ynode *r = b->items[i];
        if (r->kind != OLE_YSEQ || r->n != 2 || ole_ynumber(r->items[0], &c->band[q][0]) || ole_ynumber(r->items[1], &c->band[q][1])
            || c->band[q][0] > c->band[q][1])
            return ole_ybad(err, errlen, path, r, f, "must be [min, max] with min <= max");
    }
    return OLE_OK;
}

static int sets(const char *path, const ole_ynode *s, ole_case *c, char *err, size_t errlen)
{
    if (s->kind != OLE_YSEQ) return ole_ybad(err, errlen, path, s, "set", "must be a list of \"KEY=VALUE\" strings");
    c->sets = calloc((size_t)s->n + 1, sizeof *c->sets);
    if (!c->sets) return ole_ybad(err, errlen, path, s, "set", "out of memory");
    for (int i = 0; i < s->n; i++) {
        if (s->items[i]->kind != OLE_YSCALAR || !strchr(s->items[i]->scalar, '='))
            return ole_ybad(err, errlen, path, s->items[i], "set", "each item must be a \"KEY=VALUE\" string");
        c->sets[c->n_sets++] = strdup(s->items[i]->scalar);
    }
    return OLE_OK;
}

static int add_set(ole_case *c, const char *key, const char *value)
{
    char **s = realloc(c->sets, ((size_t)c->n_sets + 2) * sizeof *s);
    if (!s) return -1;
    c->sets = s;
    size_t n = strlen(key) + strlen(value) + 2;
    if (!(s[c->n_sets] = malloc(n))) return -1;
    snprintf(s[c->n_sets++], n, "%s=%s", key, value);
    return 0;
}

static const char *const filter_keys[] = { "kind", "cutoff_hz", NULL };

/* filter: {kind: fft|butterworth, cutoff_hz: HZ}: the model's (and so the record's) filter */
static int filter(const char *path, const ole_ynode *f, ole_case *c, char *err, size_t errlen)
{
    const char *what = "must be a mapping {kind: fft|butterworth, cutoff_hz: HZ}";
    if (f->kind != OLE_YMAP) return ole_ybad(err, errlen, path, f, "filter", what);
    for (int i = 0; i < f->n; i++) {
        const ole_ynode *v = f->items[i];
        double hz;
        if (!strcmp(f->keys[i], "kind")) {
            if (v->kind != OLE_YSCALAR || (strcmp(v->scalar, "fft") && strcmp(v->scalar, "butterworth")))
                return ole_ybad(err, errlen, path, v, "filter.kind", "fft or butterworth");
            if (add_set(c, "simulation.filter", v->scalar)) return ole_ybad(err, errlen, path, v, "filter", "out of memory");
        } else if (!strcmp(f->keys[i], "cutoff_hz")) {
            if (ole_ynumber(v, &hz) || !(hz > 0)) return ole_ybad(err, errlen, path, v, "filter.cutoff_hz", "a number > 0 (Hz)");
            if (add_set(c, "simulation.cutoff_hz", v->scalar)) return ole_ybad(err, errlen, path, v, "filter", "out of memory");
        } else return ole_ybad(err, errlen, path, v, "filter", what);
    }
    return OLE_OK;
}

static const char *const case_keys[] = { "name", "model", "speed_kmh", "set", "bands", "measured", "tolerance_pct", "filter", NULL };

static int fill(const char *path, const ole_ynode *root, ole_case *c, char *err, size_t errlen)
{
    const char *const *keys = case_keys;
    if (root->kind != OLE_YMAP) return ole_ybad(err, errlen, path, root, "case", "must be a mapping");
    for (int i = 0; i < root->n; i++) {
        int k;
        for (k = 0; keys[k] && strcmp(keys[k], root->keys[i]); k++) {}
        if (!keys[k]) return ole_ybad(err, errlen, path, root->items[i], root->keys[i],
                                 "unknown key (name, model, speed_kmh, set, bands, measured, tolerance_pct, filter)");
    }
    const ole_ynode *meas = ole_ymap_get(root, "measured"), *tol = ole_ymap_get(root, "tolerance_pct"),
                    *flt = ole_ymap_get(root, "filter");
    const ole_ynode *n = ole_ymap_get(root, "name"), *m = ole_ymap_get(root, "model"),
                    *v = ole_ymap_get(root, "speed_kmh"), *s = ole_ymap_get(root, "set"), *b = ole_ymap_get(root, "bands");
    if (!n || n->kind != OLE_YSCALAR) return ole_ybad(err, errlen, path, n ? n : root, "name", "required: a string");
    if (!m || m->kind != OLE_YSCALAR) return ole_ybad(err, errlen, path, m ? m : root, "model", "required: the model file, relative to this file");
    if (ole_ynumber(v, &c->speed_kmh) || !(c->speed_kmh > 0)) return ole_ybad(err, errlen, path, v ? v : root, "speed_kmh", "required: a number > 0");
    if (!b && !meas) return ole_ybad(err, errlen, path, root, "bands", "required (or measured: a measured record)");
    if (b && meas) return ole_ybad(err, errlen, path, b, "bands", "not with measured: (the band is the measured value +- tolerance_pct)");
    if (tol && !meas) return ole_ybad(err, errlen, path, tol, "tolerance_pct", "only with measured:");
    snprintf(c->name, sizeof c->name, "%s", n->scalar);
    const char *slash = strrchr(path, '/');
    if (m->scalar[0] == '/' || !slash) snprintf(c->model, sizeof c->model, "%s", m->scalar);
    else snprintf(c->model, sizeof c->model, "%.*s/%s", (int)(slash - path), path, m->scalar);
    int rc = b ? bands(path, b, c, err, errlen) : OLE_OK;
    if (!rc && s) rc = sets(path, s, c, err, errlen);
    if (!rc && flt) rc = filter(path, flt, c, err, errlen);
    if (!rc && meas && !(c->measured = ole_measured_parse(path, meas, tol, err, errlen))) rc = OLE_EINPUT;
    return rc;
}

int ole_case_load(const char *path, ole_case *c, char *err, size_t errlen)
{
    memset(c, 0, sizeof *c);
    for (int q = 0; q < OLE_NQ; q++) c->band[q][0] = c->band[q][1] = NAN;
    ole_ynode *root = ole_yaml_load(path, err, errlen);
    if (!root) return OLE_EINPUT;
    int rc = fill(path, root, c, err, errlen);
    ole_yaml_free(root);
    if (rc) ole_case_free(c);
    return rc;
}

void ole_case_free(ole_case *c)
{
    for (int i = 0; i < c->n_sets; i++) free(c->sets[i]);
    free(c->sets);
    free(c->measured);
    c->measured = NULL;
    c->sets = NULL;
    c->n_sets = 0;
}

int ole_case_row_pass(const double band[2], double v)
{
    if (isnan(band[0])) return 1;
    return isfinite(v) && v >= band[0] - 1e-9 && v <= band[1] + 1e-9;
}

void ole_case_values(const ole_results *r, double v[OLE_NQ])
{
    const ole_force_stats *s = &r->stats[0];
    double vals[OLE_NQ] = { s->mean_N, s->std_N, s->stat_max_N, s->stat_min_N, s->max_N, s->min_N,
                            r->uplift_max_m * 1e3, s->loss_pct };
    memcpy(v, vals, sizeof vals);
}

const ole_key_group *ole_case_file_keys(int *n_groups)
{
    static const ole_key_group groups[] = {
        { "", case_keys, (int)(sizeof case_keys / sizeof case_keys[0]) - 1 },
        { "bands", ole_quantity_names, OLE_NQ },
        { "filter", filter_keys, 2 },
        { "measured", ole_measured_keys, 7 },
        { "measured.columns", ole_measured_columns, 4 },
        { "measured.scale", ole_measured_columns, 4 },
    };
    *n_groups = (int)(sizeof groups / sizeof groups[0]);
    return groups;
}
