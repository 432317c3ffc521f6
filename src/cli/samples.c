/* samples.c: random samples of a model for `montecarlo` and `sweep --samples`: the model's seed
 * keys (catenary.random_geometry.seed, pantographs.P.base.seed of a base PSD), the plan's sample
 * cases (sample i: every seed S + i; and the ideal line, run --ideal), and the statistics of a
 * column over the samples (post/sample_stats.c).  A command-line module: it prints. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"
#include "cli/cli.h"
#include "cli/cli_files.h"
#include "cli/sweep.h"
#include "cli/samples.h"

int sw_seed_keys(const sw_opts *o, sw_strv *keys)
{
    sw_strv sets = { 0 };
    char err[OLE_ERRLEN], k[64];
    ole_desc d;
    for (int i = 0; i + 1 < o->pass.n; i++)
        if (!strcmp(o->pass.v[i], "--set")) sw_sv_push(&sets, o->pass.v[i + 1]);
    int rc = ole_desc_load(o->model, (const char *const *)sets.v, sets.n, &d, err, sizeof err);
    sw_sv_free(&sets);
    if (rc) { fprintf(stderr, "olesim: %s: %s\n", o->cmd, err); return OLE_EINPUT; }
    if (d.random_geometry.on) sw_sv_push(keys, "catenary.random_geometry.seed");
    for (int p = 0; p < d.n_panto; p++)
        if (d.panto[p].base.kind == OLE_BASE_PSD) { snprintf(k, sizeof k, "pantographs.%d.base.seed", p); sw_sv_push(keys, k); }
    ole_desc_free(&d);
    if (keys->n) return OLE_OK;
    fprintf(stderr, "olesim: %s: %s has nothing random (no catenary.random_geometry, no pantograph base with a psd): "
            "every sample would be the same run\n", o->cmd, o->model);
    return OLE_EINPUT;
}

/* row c of P: keys 0..nk-1 from src (case sc), then the seed keys with seed (or empty: the ideal line) */
static void set_row(sw_plan *P, int c, const sw_plan *src, int sc, int nk, int n_seed, long long seed)
{
    char v[32];
    snprintf(v, sizeof v, "%lld", seed);
    for (int k = 0; k < nk; k++) P->vals[(size_t)c * P->n_keys + k] = sw_xstrdup(sw_pval(src, sc, k));
    for (int k = 0; k < n_seed; k++) P->vals[(size_t)c * P->n_keys + nk + k] = sw_xstrdup(seed >= 0 ? v : "");
}

int sw_plan_samples(sw_plan *P, const sw_strv *seed_keys, int samples, long long seed0)
{
    int nk = P->n_keys, nc = P->n_cases, per = samples + 1;
    if ((long)nc * per > SW_MAX_CASES) {
        fprintf(stderr, "olesim: sweep: %ld cases with the samples, more than %d\n", (long)nc * per, SW_MAX_CASES);
        return -1;
    }
    sw_plan Q = { 0 };
    for (int k = 0; k < nk; k++) Q.keys[Q.n_keys++] = sw_xstrdup(P->keys[k]);
    for (int k = 0; k < seed_keys->n; k++) if (sw_plan_key(&Q, seed_keys->v[k])) { sw_plan_free(&Q); return -1; }
    Q.n_cases = nc * per;
    Q.vals = sw_xrealloc(NULL, sizeof *Q.vals * (size_t)Q.n_cases * (size_t)Q.n_keys);
    Q.num = sw_xrealloc(NULL, sizeof *Q.num * (size_t)Q.n_cases);
    Q.ideal = calloc((size_t)Q.n_cases, 1);
    if (!Q.ideal) { sw_plan_free(&Q); return -1; }
    for (int c = 0; c < nc; c++)
        for (int i = 0; i < per; i++) {       /* first the ideal line, then sample i - 1 with seed S + i - 1 */
            int q = c * per + i;
            set_row(&Q, q, P, c, nk, seed_keys->n, i ? seed0 + i - 1 : -1);
            Q.ideal[q] = i == 0;
            Q.num[q] = q + 1;
        }
    Q.n_seed_keys = seed_keys->n;
    Q.prefix = P->prefix;
    sw_plan_free(P);
    *P = Q;
    return 0;
}

/* ---------------------------------------------------------------- a column's statistics */
double sw_row_value(const sw_row *r, const char *path)
{
    const char *v = r->status == SW_OK ? sw_flat_get(&r->sum, path) : NULL;
    char *e;
    if (!v || !*v) return NAN;
    double x = strtod(v, &e);
    return *e ? NAN : x;
}

void sw_column_stats(const sw_row *rows, const int *idx, int n, const char *path, ole_sample_stats *s, double *scratch)
{
    double *x = scratch + n;
    for (int i = 0; i < n; i++) x[i] = sw_row_value(&rows[idx[i]], path);
    ole_sample_stats_compute(x, (size_t)n, scratch, s);
}

void sw_json_stats(FILE *f, const ole_sample_stats *s)
{
    double v[] = { s->mean, s->sd, s->min, s->p5, s->p50, s->p95, s->max };
    static const char *const k[] = { "mean", "sd", "min", "p5", "p50", "p95", "max" };
    fprintf(f, "\"n\": %zu", s->n);
    for (int i = 0; i < 7; i++) { fprintf(f, ", \"%s\": ", k[i]); ole_cli_json_num(f, v[i]); }
    fputs(", \"mean_ci95\": [", f);
    ole_cli_json_num(f, s->ci95[0]);
    fputs(", ", f);
    ole_cli_json_num(f, s->ci95[1]);
    fputc(']', f);
}

/* ---------------------------------------------------------------- sweep --samples: bands.csv */
static const char *const band_stats[] = { "mean_N", "std_N", "max_N", "min_N", "stat_max_N", "stat_min_N", "loss_pct",
                                          "contact_range_mm", "uplift_max_mm", NULL };

static int write_bands(const sw_opts *o, const sw_plan *P, const sw_row *rows)
{
    char path[4200], tmp[4300], key[64];
    int ng = P->n_keys - P->n_seed_keys;
    int *idx = malloc(sizeof *idx * (size_t)P->n_cases);
    double *scr = malloc(sizeof *scr * 2 * (size_t)P->n_cases);
    snprintf(path, sizeof path, "%s/bands.csv", o->out);
    FILE *f = idx && scr ? ole_cli_open_tmp("sweep: ", path, tmp, sizeof tmp) : NULL;
    if (!f) { free(idx); free(scr); return idx && scr ? OLE_EIO : OLE_ENUM; }
    for (int k = 0; k < ng; k++) { sw_csv_field(f, P->keys[k]); fputc(',', f); }
    fputs("samples", f);
    for (int s = 0; band_stats[s]; s++) fprintf(f, ",%s_ideal,%s_p5,%s_p50,%s_p95", band_stats[s], band_stats[s], band_stats[s], band_stats[s]);
    fputc('\n', f);
    for (int c = 0; c < P->n_cases;) {          /* a grid point: its ideal line, then its samples */
        int c1 = c + 1, id = P->ideal && P->ideal[c] ? c : -1, n = 0;
        while (c1 < P->n_cases && !(P->ideal && P->ideal[c1])) c1++;
        for (int q = c; q < c1; q++) if (q != id && rows[q].status == SW_OK) idx[n++] = q;
        for (int k = 0; k < ng; k++) { sw_csv_field(f, sw_pval(P, c, k)); fputc(',', f); }
        fprintf(f, "%d", n);
        for (int s = 0; band_stats[s]; s++) {
            ole_sample_stats st;
            snprintf(key, sizeof key, strcmp(band_stats[s], "uplift_max_mm") ? "pantographs[0].%s" : "%s", band_stats[s]);
            sw_column_stats(rows, idx, n, key, &st, scr);
            double v[4] = { id >= 0 ? sw_row_value(&rows[id], key) : NAN, st.p5, st.p50, st.p95 };
            for (int j = 0; j < 4; j++) { fputc(',', f); if (!isnan(v[j])) fprintf(f, "%.10g", v[j]); }
        }
        fputc('\n', f);
        c = c1;
    }
    free(idx);
    free(scr);
    return ole_cli_commit_tmp("sweep: ", f, tmp, path);
}

int sw_finish_samples(const sw_opts *o, const sw_plan *P, const sw_row *rows)
{
    if (!P->n_seed_keys) return OLE_OK;
    int rc = write_bands(o, P, rows);
    if (rc || o->no_plots || P->n_keys - P->n_seed_keys < 1) return rc;
    char data[4096], cmd[9000], csv[4300];
    snprintf(csv, sizeof csv, "%s/bands.csv", o->out);
    if (ole_datadir(data, sizeof data)) { fprintf(stderr, "olesim: sweep: no plot script at %s/scripts (--no-plots)\n", data); return OLE_EIO; }
    sw_buf q = { 0 };
    sw_b_add(&q, "", 0);
    sw_sh_word(&q, csv);
    sw_b_str(&q, " ");
    sw_sh_word(&q, P->keys[0]);
    snprintf(cmd, sizeof cmd, "bash '%s/scripts/plot-sweep-band.sh' %s std_N", data, q.s);
    free(q.s);
    if (system(cmd) != 0) { fprintf(stderr, "olesim: sweep: %s: the band plot was not written (--no-plots)\n", csv); return OLE_EIO; }
    return OLE_OK;
}
