/* cmd_montecarlo.c: `olesim montecarlo MODEL --samples N`: N runs of a model with random inputs,
 * sample i with every seed of the model (catenary.random_geometry.seed, pantographs.P.base.seed)
 * set to S + i, and the ideal line (run --ideal) once.  Each is one `olesim run` process (the sweep's
 * machinery, cmd_sweep.c: -j at a time, resumable, --list / --slurm for other machines, --collect).
 * DIR holds sample-NNNN/ and ideal/ (summary.json alone unless --full-outputs), results.csv (a row
 * per sample: its seed, status, every statistic per pantograph; no wall time, so the same command
 * gives the same bytes), summary.json (per statistic mean, sd, min, p5, p50, p95, max, the 95 %
 * interval of the mean, the ideal line's value and percentile; with --case the share of samples in
 * each band and in all, with 95 % Wilson intervals), running.csv and the plots
 * (scripts/plot-montecarlo.sh).  A command-line module: it prints. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "olesim.h"
#include "cli/cli.h"
#include "cli/cli_files.h"
#include "cli/sweep.h"
#include "cli/samples.h"

#define MC_CONFIG "montecarlo.txt"
static const char *const running_stats[] = { "mean_N", "std_N", "max_N", "min_N", "uplift_max_mm", NULL };

typedef struct {
    sw_opts o;
    sw_strv seed_keys;
    int plots;
    ole_case cs;               /* --case: its bands */
    int have_case;
} mc_t;

static int usage(const char *msg, const char *arg)
{
    fprintf(stderr, "olesim: montecarlo: ");
    fprintf(stderr, msg, arg);
    fprintf(stderr, "\n(olesim montecarlo --help for usage)\n");
    return OLE_EINPUT;
}

static int whole(const char *opt, const char *s, double lo, double hi, double *v)
{
    if (sw_parse_number(s, v) || *v < lo || *v > hi || *v != floor(*v)) {
        fprintf(stderr, "olesim: montecarlo: %s must be a whole number from %.0f to %.0f, got '%s'\n", opt, lo, hi, s);
        return OLE_EINPUT;
    }
    return 0;
}

static int parse_opts(int argc, char **argv, mc_t *m)
{
    /* every other option of run goes to every sample's run, but its outputs' (montecarlo sets those) and --ideal */
    static const char *const kept[] = { "--out", "--json", "--no-plots", "--summary-only", "--ideal", NULL };
    sw_opts *o = &m->o;
    long nproc = sysconf(_SC_NPROCESSORS_ONLN);
    double v;
    o->jobs = nproc > 0 ? (int)(nproc < SW_MAX_JOBS ? nproc : SW_MAX_JOBS) : 1;
    o->seed = 1;
    o->summary_only = 1;
    m->plots = 1;
    for (int i = 2; i < argc; i++) {
        const char *a = argv[i];
        int so = sw_scheduler_opt(argc, argv, &i, o);
        if (so < 0) return OLE_EINPUT;
        if (so) continue;
        int own = !strcmp(a, "--samples") || !strcmp(a, "--seed") || !strcmp(a, "-j") || !strcmp(a, "--jobs")
                 || !strcmp(a, "--out") || !strcmp(a, "--collect") || !strcmp(a, "--case");
        int run = own ? -1 : ole_cli_run_passes(a, kept), takes = own || run == 1;
        if (takes && i + 1 >= argc) return usage("%s needs a value", a);
        if (!strcmp(a, "--samples")) { if (whole(a, argv[++i], 1, SW_MAX_CASES - 1, &v)) return OLE_EINPUT; o->samples = (int)v; }
        else if (!strcmp(a, "--seed")) { if (whole(a, argv[++i], 0, 9007199254740992.0 - SW_MAX_CASES, &v)) return OLE_EINPUT; o->seed = (long long)v; }
        else if (!strcmp(a, "-j") || !strcmp(a, "--jobs")) { if (whole("-j", argv[++i], 1, SW_MAX_JOBS, &v)) return OLE_EINPUT; o->jobs = (int)v; }
        else if (!strcmp(a, "--out")) o->out = argv[++i];
        else if (!strcmp(a, "--collect")) o->collect = argv[++i];
        else if (!strcmp(a, "--case")) o->case_file = argv[++i];
        else if (!strcmp(a, "--no-plots")) m->plots = 0;
        else if (!strcmp(a, "--full-outputs")) o->summary_only = 0;
        else if (run == 0) sw_sv_push(&o->pass, a);   /* a flag of run */
        else if (run == 1) { sw_sv_push(&o->pass, a); sw_sv_push(&o->pass, argv[++i]); }
        else if (a[0] == '-' && a[1]) return ole_cli_bad_option("montecarlo", a);
        else if (!o->model) o->model = a;
        else return usage("unexpected argument '%s'", a);
    }
    if (sw_scheduler_check(o)) return OLE_EINPUT;
    if (o->collect) {
        if (o->model || o->samples || o->list || o->slurm) return usage("%s", "--collect DIR takes no model, --samples, --list or --slurm");
        o->out = o->collect;
        return 0;
    }
    if (!o->model) return usage("%s", "a MODEL file is needed");
    if (!o->samples) return usage("%s", "--samples N is needed");
    if (!o->out) {
        const char *b = strrchr(o->model, '/');
        b = b ? b + 1 : o->model;
        const char *dot = strrchr(b, '.');
        snprintf(o->outbuf, sizeof o->outbuf, "out/montecarlo-%.*s", dot && dot > b ? (int)(dot - b) : (int)strlen(b), b);
        o->out = o->outbuf;
    }
    return 0;
}

/* --case: its bands; its speed and --set overrides go to every sample (a --speed of our own must agree) */
static int load_case(mc_t *m)
{
    char err[OLE_ERRLEN];
    sw_opts *o = &m->o;
    if (!o->case_file) return OLE_OK;
    if (ole_case_load(o->case_file, &m->cs, err, sizeof err)) { fprintf(stderr, "olesim: montecarlo: %s\n", err); return OLE_EINPUT; }
    m->have_case = 1;
    if (o->collect) return OLE_OK;
    char sp[64];
    int has_speed = 0;
    for (int i = 0; i + 1 < o->pass.n; i++)
        if (!strcmp(o->pass.v[i], "--speed")) {
            has_speed = 1;
            if (fabs(atof(o->pass.v[i + 1]) - m->cs.speed_kmh) > 1e-9) {
                fprintf(stderr, "olesim: montecarlo: --speed %s: the bands of %s are for %g km/h\n", o->pass.v[i + 1],
                        o->case_file, m->cs.speed_kmh);
                return OLE_EINPUT;
            }
        }
    sw_strv pass = { 0 };
    for (int i = 0; i < m->cs.n_sets; i++) { sw_sv_push(&pass, "--set"); sw_sv_push(&pass, m->cs.sets[i]); }
    if (!has_speed) { snprintf(sp, sizeof sp, "%.10g", m->cs.speed_kmh); sw_sv_push(&pass, "--speed"); sw_sv_push(&pass, sp); }
    for (int i = 0; i < o->pass.n; i++) sw_sv_push(&pass, o->pass.v[i]);
    sw_sv_free(&o->pass);
    o->pass = pass;
    return OLE_OK;
}

/* the plan: the ideal line, then the samples */
static void build_plan(mc_t *m, sw_plan *P)
{
    const sw_opts *o = &m->o;
    char v[32];
    P->prefix = "sample";
    for (int k = 0; k < m->seed_keys.n; k++) P->keys[P->n_keys++] = sw_xstrdup(m->seed_keys.v[k]);
    P->n_seed_keys = P->n_keys;
    P->n_cases = o->samples + 1;
    P->vals = sw_xrealloc(NULL, sizeof *P->vals * (size_t)P->n_cases * (size_t)(P->n_keys ? P->n_keys : 1));
    P->num = sw_xrealloc(NULL, sizeof *P->num * (size_t)P->n_cases);
    P->ideal = sw_xrealloc(NULL, (size_t)P->n_cases);
    for (int c = 0; c < P->n_cases; c++) {
        snprintf(v, sizeof v, "%lld", c ? o->seed + c - 1 : 0);
        for (int k = 0; k < P->n_keys; k++) P->vals[(size_t)c * P->n_keys + k] = sw_xstrdup(c ? v : "");
        P->num[c] = c - 1;
        P->ideal[c] = c == 0;
    }
}

/* ---------------------------------------------------------------- results */
static mc_t *g_mc;   /* the run's (the writers' callbacks take the sweep's options only) */

/* the statistics of results.csv and summary.json: the sweep's, and the realized profile's RMS */
static void columns(const sw_plan *P, const sw_row *rows, sw_strv *names, sw_strv *paths)
{
    sw_stat_columns(sw_max_pantographs(P, rows), names, paths);
    sw_sv_push(names, "geometry_sigma_mm");
    sw_sv_push(paths, "random_geometry.sigma_mm");
}

static int write_results(const sw_opts *o, const sw_plan *P, const sw_row *rows)
{
    char path[4200], tmp[4300];
    sw_strv names = { 0 }, paths = { 0 };
    static const char *const status[] = { "pending", "ok", "failed" };
    columns(P, rows, &names, &paths);
    snprintf(path, sizeof path, "%s/results.csv", o->out);
    FILE *f = ole_cli_open_tmp("montecarlo: ", path, tmp, sizeof tmp);
    if (!f) return OLE_EIO;
    fputs("sample,seed,status", f);
    for (int k = 0; k < names.n; k++) fprintf(f, ",%s", names.v[k]);
    fputs(",error\n", f);
    for (int c = 1; c < P->n_cases; c++) {
        fprintf(f, "%d,%s,%s", P->num[c], P->n_keys ? sw_pval(P, c, 0) : "", status[rows[c].status]);
        sw_put_stats(f, &rows[c], &paths);
        fputc(',', f);
        if (rows[c].status == SW_FAILED) sw_csv_field(f, rows[c].err);
        fputc('\n', f);
    }
    sw_sv_free(&names);
    sw_sv_free(&paths);
    return ole_cli_commit_tmp("montecarlo: ", f, tmp, path);
}

/* the ok samples' rows */
static int ok_rows(const sw_plan *P, const sw_row *rows, int *idx)
{
    int n = 0;
    for (int c = 1; c < P->n_cases; c++) if (rows[c].status == SW_OK) idx[n++] = c;
    return n;
}

/* running.csv: after each ok sample (in sample order), the running mean and its 95 % interval */
static int write_running(const sw_opts *o, const sw_plan *P, const sw_row *rows, const int *idx, int n, double *scr)
{
    char path[4200], tmp[4300];
    (void)P;
    snprintf(path, sizeof path, "%s/running.csv", o->out);
    FILE *f = ole_cli_open_tmp("montecarlo: ", path, tmp, sizeof tmp);
    if (!f) return OLE_EIO;
    fputs("samples", f);
    for (int s = 0; running_stats[s]; s++) fprintf(f, ",%s,%s_lo,%s_hi", running_stats[s], running_stats[s], running_stats[s]);
    fputc('\n', f);
    for (int k = 1; k <= n; k++) {
        fprintf(f, "%d", k);
        for (int s = 0; running_stats[s]; s++) {
            ole_sample_stats st;
            char key[64];
            snprintf(key, sizeof key, strcmp(running_stats[s], "uplift_max_mm") ? "pantographs[0].%s" : "%s", running_stats[s]);
            sw_column_stats(rows, idx, k, key, &st, scr);
            fputc(',', f); ole_cli_json_num(f, st.mean);
            fputc(',', f); ole_cli_json_num(f, st.ci95[0]);
            fputc(',', f); ole_cli_json_num(f, st.ci95[1]);
        }
        fputc('\n', f);
    }
    return ole_cli_commit_tmp("montecarlo: ", f, tmp, path);
}

/* the case's bands: the share of samples inside each band (of pantograph 0's values) and inside all */
static void case_json(FILE *f, const mc_t *m, const sw_row *rows, const int *idx, int n)
{
    int all = 0;
    fputs(",\n  \"case\": { \"file\": ", f);
    fprintf(f, "\"%s\", \"name\": \"%s\", \"speed_kmh\": %.10g, \"bands\": [", m->o.case_file, m->cs.name, m->cs.speed_kmh);
    int first = 1;
    unsigned char *pass = calloc((size_t)n + 1, 1);
    for (int i = 0; pass && i < n; i++) pass[i] = 1;
    for (int q = 0; pass && q < OLE_NQ; q++) {
        const double *b = m->cs.band[q];
        if (isnan(b[0]) && isnan(b[1])) continue;
        char key[64];
        const char *name = ole_quantity_names[q];
        snprintf(key, sizeof key, strcmp(name, "uplift_max_mm") ? "pantographs[0].%s" : "%s", name);
        int in = 0;
        for (int i = 0; i < n; i++) {
            double v = sw_row_value(&rows[idx[i]], key);
            int ok = !isnan(v) && (isnan(b[0]) || v >= b[0]) && (isnan(b[1]) || v <= b[1]);
            in += ok;
            if (!ok) pass[i] = 0;
        }
        double lo, hi;
        ole_wilson95((size_t)in, (size_t)n, &lo, &hi);
        fprintf(f, "%s\n    { \"quantity\": \"%s\", \"min\": ", first ? "" : ",", name);
        ole_cli_json_num(f, b[0]); fputs(", \"max\": ", f); ole_cli_json_num(f, b[1]);
        fprintf(f, ", \"inside\": %d, \"share\": ", in); ole_cli_json_num(f, n ? (double)in / n : NAN);
        fputs(", \"share_ci95\": [", f); ole_cli_json_num(f, lo); fputs(", ", f); ole_cli_json_num(f, hi); fputs("] }", f);
        first = 0;
    }
    for (int i = 0; pass && i < n; i++) all += pass[i];
    free(pass);
    double lo, hi;
    ole_wilson95((size_t)all, (size_t)n, &lo, &hi);
    fprintf(f, " ],\n    \"pass\": %d, \"pass_probability\": ", all);
    ole_cli_json_num(f, n ? (double)all / n : NAN);
    fputs(", \"pass_probability_ci95\": [", f); ole_cli_json_num(f, lo); fputs(", ", f); ole_cli_json_num(f, hi);
    fputs("] }", f);
}

static int write_summary(const sw_opts *o, const sw_plan *P, const sw_row *rows, const int *idx, int n, double *scr)
{
    char path[4200], tmp[4300];
    const mc_t *m = g_mc;
    sw_strv names = { 0 }, paths = { 0 };
    columns(P, rows, &names, &paths);
    snprintf(path, sizeof path, "%s/summary.json", o->out);
    FILE *f = ole_cli_open_tmp("montecarlo: ", path, tmp, sizeof tmp);
    if (!f) return OLE_EIO;
    int failed = 0, pending = 0;
    for (int c = 1; c < P->n_cases; c++) { failed += rows[c].status == SW_FAILED; pending += rows[c].status == SW_PENDING; }
    fputs("{ \"model\": ", f);
    fprintf(f, "\"%s\", \"samples\": %d, \"seed\": %lld, \"ok\": %d, \"failed\": %d, \"pending\": %d,\n  \"seed_keys\": [",
            o->model, P->n_cases - 1, o->seed, n, failed, pending);
    for (int k = 0; k < P->n_keys; k++) fprintf(f, "%s\"%s\"", k ? ", " : "", P->keys[k]);
    fprintf(f, "], \"ideal\": \"%s\",\n  \"statistics\": {", rows[0].status == SW_OK ? "ok" : rows[0].status == SW_FAILED
            ? "failed" : "pending");
    for (int k = 0; k < names.n; k++) {
        ole_sample_stats st;
        sw_column_stats(rows, idx, n, paths.v[k], &st, scr);
        fprintf(f, "%s\n    \"%s\": { ", k ? "," : "", names.v[k]);
        sw_json_stats(f, &st);
        double iv = sw_row_value(&rows[0], paths.v[k]);
        fputs(", \"ideal\": ", f);
        ole_cli_json_num(f, iv);
        fputs(", \"ideal_percentile\": ", f);
        ole_cli_json_num(f, ole_percentile_rank(scr, st.n, iv));   /* scr: the sorted values */
        fputs(" }", f);
    }
    fputs(" }", f);
    if (m->have_case) case_json(f, m, rows, idx, n);
    fputs(" }\n", f);
    sw_sv_free(&names);
    sw_sv_free(&paths);
    return ole_cli_commit_tmp("montecarlo: ", f, tmp, path);
}

static int finish(const sw_opts *o, const sw_plan *P, const sw_row *rows)
{
    int *idx = malloc(sizeof *idx * (size_t)P->n_cases);
    double *scr = malloc(sizeof *scr * 2 * (size_t)P->n_cases);
    if (!idx || !scr) { free(idx); free(scr); return OLE_ENUM; }
    int n = ok_rows(P, rows, idx);
    int rc = write_summary(o, P, rows, idx, n, scr);
    if (!rc) rc = write_running(o, P, rows, idx, n, scr);
    free(idx);
    free(scr);
    if (!rc && g_mc->plots && n > 0) rc = ole_cli_plot(o->out, "plot-montecarlo.sh");
    if (!rc && !o->quiet) fprintf(stderr, "montecarlo: %d of %d samples ok; summary in %s/summary.json\n", n, P->n_cases - 1, o->out);
    return rc;
}

/* ---------------------------------------------------------------- the folder's plan */
static int save_config(const mc_t *m)
{
    char path[4200], tmp[4300], cwd[4096];
    const sw_opts *o = &m->o;
    snprintf(path, sizeof path, "%s/" MC_CONFIG, o->out);
    FILE *f = ole_cli_open_tmp("montecarlo: ", path, tmp, sizeof tmp);
    if (!f) return OLE_EIO;
    fprintf(f, "model=%s\nsamples=%d\nseed=%lld\n", o->model, o->samples, o->seed);
    for (int k = 0; k < m->seed_keys.n; k++) fprintf(f, "seed_key=%s\n", m->seed_keys.v[k]);
    if (o->case_file) {
        if (o->case_file[0] != '/' && getcwd(cwd, sizeof cwd)) fprintf(f, "case=%s/%s\n", cwd, o->case_file);
        else fprintf(f, "case=%s\n", o->case_file);
    }
    return ole_cli_commit_tmp("montecarlo: ", f, tmp, path);
}

static int load_config(mc_t *m, char *model, size_t mn, char *cs, size_t cn)
{
    char path[4200];
    sw_opts *o = &m->o;
    snprintf(path, sizeof path, "%s/" MC_CONFIG, o->collect);
    char *t = sw_read_file(path, 1 << 20), *save = NULL;
    if (!t) { fprintf(stderr, "olesim: montecarlo: --collect %s: no %s (not a montecarlo folder)\n", o->collect, MC_CONFIG); return OLE_EINPUT; }
    for (char *l = strtok_r(t, "\n", &save); l; l = strtok_r(NULL, "\n", &save)) {
        if (!strncmp(l, "model=", 6)) snprintf(model, mn, "%s", l + 6);
        else if (!strncmp(l, "samples=", 8)) o->samples = atoi(l + 8);
        else if (!strncmp(l, "seed=", 5)) o->seed = atoll(l + 5);
        else if (!strncmp(l, "seed_key=", 9)) sw_sv_push(&m->seed_keys, l + 9);
        else if (!strncmp(l, "case=", 5)) snprintf(cs, cn, "%s", l + 5);
    }
    free(t);
    o->model = model;
    if (cs[0]) o->case_file = cs;
    if (o->samples < 1 || !model[0]) { fprintf(stderr, "olesim: montecarlo: %s: incomplete\n", path); return OLE_EINPUT; }
    return OLE_OK;
}

static int collect(mc_t *m)
{
    static char model[4096], cs[4096];
    sw_plan P = { 0 };
    int rc = load_config(m, model, sizeof model, cs, sizeof cs);
    if (!rc) rc = load_case(m);
    if (rc) return rc;
    build_plan(m, &P);
    sw_row *rows = calloc((size_t)P.n_cases, sizeof *rows);
    if (!rows) { sw_plan_free(&P); return OLE_ENUM; }
    for (int c = 0; c < P.n_cases; c++) {
        char dir[4200];
        sw_case_dir(m->o.out, &P, c, dir, sizeof dir);
        sw_row_collect(dir, &rows[c]);
    }
    rc = write_results(&m->o, &P, rows);
    int bad = sw_counts(rows, P.n_cases, SW_FAILED), ok = sw_counts(rows, P.n_cases, SW_OK);
    if (!rc) rc = finish(&m->o, &P, rows);
    if (!rc && !m->o.quiet)
        fprintf(stderr, "montecarlo: collected %d cases (the ideal line and %d samples): %d ok, %d failed, %d pending\n",
                P.n_cases, P.n_cases - 1, ok, bad, P.n_cases - ok - bad);
    for (int c = 0; c < P.n_cases; c++) sw_flat_free(&rows[c].sum);
    free(rows);
    sw_plan_free(&P);
    return rc ? rc : bad ? OLE_EVALID : OLE_OK;
}

int ole_cmd_montecarlo(int argc, char **argv)
{
    mc_t m;
    sw_plan P = { 0 };
    memset(&m, 0, sizeof m);
    m.o.cmd = "montecarlo";
    m.o.write_results = write_results;
    m.o.finish = finish;
    g_mc = &m;
    int rc = parse_opts(argc, argv, &m);
    if (!rc) {
        ssize_t n = readlink("/proc/self/exe", m.o.exe, sizeof m.o.exe - 1);
        if (n <= 0 || !getcwd(m.o.cwd, sizeof m.o.cwd)) { fprintf(stderr, "olesim: montecarlo: %s\n", strerror(errno)); rc = OLE_EIO; }
        else m.o.exe[n] = 0;
    }
    if (!rc && m.o.collect) rc = collect(&m);
    else if (!rc && !(rc = load_case(&m)) && !(rc = sw_seed_keys(&m.o, &m.seed_keys))) {
        build_plan(&m, &P);
        if (ole_mkdir_p(m.o.out)) { fprintf(stderr, "olesim: montecarlo: %s: cannot create: %s\n", m.o.out, strerror(errno)); rc = OLE_EIO; }
        if (!rc) rc = save_config(&m);
        if (!rc) rc = sw_run_cases(&m.o, &P);
    }
    if (m.have_case) ole_case_free(&m.cs);
    sw_plan_free(&P);
    sw_sv_free(&m.seed_keys);
    sw_sv_free(&m.o.pass);
    return rc;
}
