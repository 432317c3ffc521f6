/* sweep_cases.c: a sweep's cases on disk: each case's `olesim run` arguments and its
 * self-contained shell command, its folder read back (ok, failed with its error, pending), and
 * the tables: cases.csv (the plan) and results.csv (one row per case, written whole or not at
 * all); --collect gathers the folders into results.csv. */
#include <unistd.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"
#include "cli/cli_files.h"
#include "cli/sweep.h"

/* the wear-and-fatigue headline numbers of summary.json (line_output.c) */
static const char *const sw_line_keys[] = { "dropper_force_max_N", "dropper_force_range_max_N", "cw_stress_range_max_MPa",
                                         "damage_max", "wear_index_max", "contact_loss_episodes", "contact_loss_total_s", NULL };
static const char *const sw_stats[] = { "mean_N", "std_N", "stat_max_N", "stat_min_N", "max_N", "min_N", "loss_pct",
                                     "contact_range_mm", "head_mean_m", "wire_uplift_max_mm", NULL };

/* ---------------------------------------------------------------- cases */
void sw_case_dir(const char *out, const sw_plan *P, int c, char *buf, size_t n)
{
    if (P->ideal && P->ideal[c] && P->prefix) snprintf(buf, n, "%s/ideal", out);
    else snprintf(buf, n, "%s/%s-%04d", out, P->prefix ? P->prefix : "case", P->num[c]);
}

/* the run's arguments after the program name */
void sw_case_args(const sw_opts *o, const sw_plan *P, int c, sw_strv *args)
{
    char dir[4200], kv[8192];
    int ideal = P->ideal && P->ideal[c];
    sw_case_dir(o->out, P, c, dir, sizeof dir);
    sw_sv_push(args, "run");
    sw_sv_push(args, o->model);
    for (int i = 0; i < o->pass.n; i++) sw_sv_push(args, o->pass.v[i]);
    if (ideal) sw_sv_push(args, "--ideal");
    if (o->summary_only) sw_sv_push(args, "--summary-only");
    for (int k = 0; k < P->n_keys; k++) {
        if (ideal && k >= P->n_keys - P->n_seed_keys) continue;   /* the ideal line: no seeds */
        snprintf(kv, sizeof kv, "%s=%s", P->keys[k], sw_pval(P, c, k));
        sw_sv_push(args, "--set");
        sw_sv_push(args, kv);
    }
    sw_sv_push(args, "--out");
    sw_sv_push(args, dir);
    sw_sv_push(args, "--quiet");
    sw_sv_push(args, "--no-plots");
}

/* the case as one shell command: runs from the sweep's folder, records stderr and the exit status */
char *sw_case_command(const sw_opts *o, const sw_plan *P, int c)
{
    sw_strv args = { 0 };
    sw_buf b = { 0 };
    char dir[4200], f[4300];
    sw_case_dir(o->out, P, c, dir, sizeof dir);
    sw_case_args(o, P, c, &args);
    sw_b_str(&b, "cd ");
    sw_sh_word(&b, o->cwd);
    sw_b_str(&b, " && mkdir -p ");
    sw_sh_word(&b, dir);
    sw_b_str(&b, " && { ");
    sw_sh_word(&b, o->exe);
    for (int i = 0; i < args.n; i++) { sw_b_str(&b, " "); sw_sh_word(&b, args.v[i]); }
    snprintf(f, sizeof f, "%s/stderr.txt", dir);
    sw_b_str(&b, " >/dev/null 2>");
    sw_sh_word(&b, f);
    snprintf(f, sizeof f, "%s/exit_code", dir);
    sw_b_str(&b, "; echo $? >");
    sw_sh_word(&b, f);
    sw_b_str(&b, "; }");
    sw_sv_free(&args);
    return b.s;
}

/* ---------------------------------------------------------------- rows */
static const char *const sw_status_name[] = { "pending", "ok", "failed" };

/* the error of a failed case: its stderr lines (without the "olesim: " prefix), or the exit status */
void sw_failure_text(const char *dir, int code, char *err)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/stderr.txt", dir);
    char *t = sw_read_file(path, 1 << 16);
    sw_buf b = { 0 };
    sw_b_add(&b, "", 0);
    if (t) {
        char *save = NULL;
        for (char *l = strtok_r(t, "\n", &save); l; l = strtok_r(NULL, "\n", &save)) {
            while (*l == ' ' || *l == '\r') l++;
            if (!strncmp(l, "olesim: ", 8)) l += 8;
            size_t n = strlen(l);
            while (n && (l[n - 1] == '\r' || l[n - 1] == ' ')) n--;
            if (!n || !strncmp(l, "(olesim --help", 14)) continue;
            if (b.n) sw_b_str(&b, " / ");
            sw_b_add(&b, l, n);
        }
    }
    if (!b.n) {
        if (code > 128) snprintf(err, SW_ERR_MAX, "killed by signal %d", code - 128);
        else if (code == 0) snprintf(err, SW_ERR_MAX, "exit 0 but no complete summary.json");
        else snprintf(err, SW_ERR_MAX, "exit code %d, nothing on stderr", code);
    } else {
        snprintf(err, SW_ERR_MAX, "%s", b.s);
        if (code == 0) snprintf(err, SW_ERR_MAX, "exit 0 but no complete summary.json: %s", b.s);
    }
    free(t);
    free(b.s);
}

/* read a case folder: ok (complete summary), failed (an exit code, no summary) or pending */
void sw_row_collect(const char *dir, sw_row *r)
{
    char path[4200];
    sw_flat_free(&r->sum);
    memset(r, 0, sizeof *r);
    r->wall_s = NAN;
    if (!sw_summary_load(dir, &r->sum)) { r->status = SW_OK; return; }
    snprintf(path, sizeof path, "%s/exit_code", dir);
    char *t = sw_read_file(path, 64);
    if (!t) { r->status = SW_PENDING; return; }
    int code = atoi(t);
    free(t);
    r->status = SW_FAILED;
    sw_failure_text(dir, code, r->err);
}

/* ",value" for each path of an ok row (empty where absent or null); "," each otherwise */
void sw_put_stats(FILE *f, const sw_row *r, const sw_strv *paths)
{
    const char *v;
    for (int k = 0; k < paths->n; k++) {
        fputc(',', f);
        if (r->status == SW_OK && (v = sw_flat_get(&r->sum, paths->v[k])) && strcmp(v, "null")) fputs(v, f);
    }
}

/* the statistics' columns of results.csv for np pantographs: names and summary.json paths (null: empty) */
void sw_stat_columns(int np, sw_strv *names, sw_strv *paths)
{
    char n[96], k[96];
    for (int p = 0; p < np; p++) {
        for (int s = 0; sw_stats[s]; s++) {
            if (p) snprintf(n, sizeof n, "p%d_%s", p, sw_stats[s]); else snprintf(n, sizeof n, "%s", sw_stats[s]);
            snprintf(k, sizeof k, "pantographs[%d].%s", p, sw_stats[s]);
            sw_sv_push(names, n);
            sw_sv_push(paths, k);
        }
        if (!p) { sw_sv_push(names, "uplift_max_mm"); sw_sv_push(paths, "uplift_max_mm"); }
    }
    sw_sv_push(names, "contact_loss_events"); sw_sv_push(paths, "events.contact_loss");
    sw_sv_push(names, "dropper_slack_events"); sw_sv_push(paths, "events.dropper_slack");
    for (int j = 0; sw_line_keys[j]; j++) { sw_sv_push(names, sw_line_keys[j]); sw_sv_push(paths, sw_line_keys[j]); }
}

int sw_max_pantographs(const sw_plan *P, const sw_row *rows)
{
    int np = 1;
    for (int c = 0; c < P->n_cases; c++)
        if (rows[c].status == SW_OK && sw_n_pantographs(&rows[c].sum) > np) np = sw_n_pantographs(&rows[c].sum);
    return np;
}

/* results.csv: case, varied keys, status, statistics, wall time, error; whole or not at all */
int sw_write_results(const char *out, const sw_plan *P, const sw_row *rows)
{
    char path[4200], tmp[4300];
    sw_strv names = { 0 }, paths = { 0 };
    sw_stat_columns(sw_max_pantographs(P, rows), &names, &paths);
    snprintf(path, sizeof path, "%s/results.csv", out);
    FILE *f = ole_cli_open_tmp("sweep: ", path, tmp, sizeof tmp);
    if (!f) return OLE_EIO;
    fputs("case", f);
    for (int k = 0; k < P->n_keys; k++) { fputc(',', f); sw_csv_field(f, P->keys[k]); }
    fputs(",status,speed_kmh", f);
    for (int k = 0; k < names.n; k++) fprintf(f, ",%s", names.v[k]);
    fputs(",wall_s,error\n", f);
    for (int c = 0; c < P->n_cases; c++) {
        const sw_row *r = &rows[c];
        const sw_flat *j = &r->sum;
        const char *v;
        fprintf(f, "%d", P->num[c]);
        for (int k = 0; k < P->n_keys; k++) { fputc(',', f); sw_csv_field(f, sw_pval(P, c, k)); }
        fprintf(f, ",%s,", sw_status_name[r->status]);
        int ok = r->status == SW_OK;
        if (ok && (v = sw_flat_get(j, "speed_kmh"))) fputs(v, f);
        sw_put_stats(f, r, &paths);
        fputc(',', f);
        if (ok && (v = sw_flat_get(j, "wall_s"))) fputs(v, f);
        else if (!ok && isfinite(r->wall_s)) fprintf(f, "%.3f", r->wall_s);
        fputc(',', f);
        if (r->status == SW_FAILED) sw_csv_field(f, r->err);
        fputc('\n', f);
    }
    sw_sv_free(&names);
    sw_sv_free(&paths);
    return ole_cli_commit_tmp("sweep: ", f, tmp, path);
}

/* cases.csv: the case table (what --collect reads back) */
int sw_write_cases(const char *out, const sw_plan *P)
{
    char path[4200], tmp[4300];
    snprintf(path, sizeof path, "%s/cases.csv", out);
    FILE *f = ole_cli_open_tmp("sweep: ", path, tmp, sizeof tmp);
    if (!f) return OLE_EIO;
    fputs("case", f);
    for (int k = 0; k < P->n_keys; k++) { fputc(',', f); sw_csv_field(f, P->keys[k]); }
    fputc('\n', f);
    for (int c = 0; c < P->n_cases; c++) {
        fprintf(f, "%d", P->num[c]);
        for (int k = 0; k < P->n_keys; k++) { fputc(',', f); sw_csv_field(f, sw_pval(P, c, k)); }
        fputc('\n', f);
    }
    return ole_cli_commit_tmp("sweep: ", f, tmp, path);
}

int sw_counts(const sw_row *rows, int n, int st)
{
    int k = 0;
    for (int i = 0; i < n; i++) k += rows[i].status == st;
    return k;
}

int sw_cmd_collect(const sw_opts *o)
{
    sw_plan P = { 0 };
    if (sw_plan_from_dir(&P, o->collect)) { sw_plan_free(&P); return OLE_EINPUT; }
    sw_row *rows = calloc((size_t)P.n_cases, sizeof *rows);
    if (!rows) return OLE_ENUM;
    for (int c = 0; c < P.n_cases; c++) {
        char dir[4200];
        sw_case_dir(o->collect, &P, c, dir, sizeof dir);
        sw_row_collect(dir, &rows[c]);
    }
    int rc = sw_write_results(o->collect, &P, rows);
    if (!rc && o->finish) {
        sw_opts oc = *o;
        oc.out = o->collect;
        rc = o->finish(&oc, &P, rows);
    }
    int ok = sw_counts(rows, P.n_cases, SW_OK), bad = sw_counts(rows, P.n_cases, SW_FAILED);
    if (!rc && !o->quiet)
        fprintf(stderr, "sweep: collected %d cases: %d ok, %d failed, %d pending; results in %s/results.csv\n",
                P.n_cases, ok, bad, P.n_cases - ok - bad, o->collect);
    for (int c = 0; c < P.n_cases; c++) sw_flat_free(&rows[c].sum);
    free(rows);
    sw_plan_free(&P);
    return rc ? rc : bad ? OLE_EVALID : OLE_OK;
}
