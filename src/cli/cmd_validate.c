/* cmd_validate.c: olesim validate [CASE ...]: each validation case run, its rows against the
 * standard's bands (or, for a measured-data case, the measured record's criteria) printed as a
 * table and written as JSON; exit 1 when a row fails. */
#include <dirent.h>
#include <unistd.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"
#include "cli/cli.h"
#include "validate/measured.h"

static int case_files(ole_cli_opts *a, char names[][1024], int max)
{
    if (a->n_cases) {
        for (int i = 0; i < a->n_cases && i < max; i++) snprintf(names[i], 1024, "%s", a->cases[i]);
        return a->n_cases < max ? a->n_cases : max;
    }
    char dir[700];                            /* + '/' + a file name (<= 255) fits names[] */
    if (ole_datadir(dir, sizeof dir - 32)) return -1;
    strcat(dir, "/validation/en50318");
    DIR *dp = opendir(dir);
    int n = 0;
    if (!dp) return -1;
    struct dirent *e;
    while ((e = readdir(dp)) && n < max) {
        size_t l = strlen(e->d_name);
        if (l > 5 && !strcmp(e->d_name + l - 5, ".yaml")) snprintf(names[n++], 1024, "%s/%s", dir, e->d_name);
    }
    closedir(dp);
    for (int i = 1; i < n; i++)               /* sorted, for a stable table */
        for (int j = i; j > 0 && strcmp(names[j - 1], names[j]) > 0; j--) {
            char t[1024];
            memcpy(t, names[j], 1024); memcpy(names[j], names[j - 1], 1024); memcpy(names[j - 1], t, 1024);
        }
    return n;
}



static void print_alignment(const char *what, const char *unit, double scale, const ole_alignment *al, double search_m)
{
    if (!al->done) { printf("  %-6s not compared (no measured column, or a constant trace)\n", what); return; }
    printf("  %-6s correlation %.4f, RMS difference %.3f %s after the best shift of %+.3f m (search +- %g m)\n",
           what, al->corr, al->rms * scale, unit, al->shift_m, search_m);
}

static void json_alignment(FILE *js, const char *key, const ole_alignment *al, double scale)
{
    fprintf(js, "\"%s\": { \"corr\": ", key); ole_cli_json_num(js, al->corr);
    fputs(", \"rms\": ", js); ole_cli_json_num(js, al->rms * scale);
    fputs(", \"shift_m\": ", js); ole_cli_json_num(js, al->shift_m);
    fputs(" }", js);
}

/* EN 50318 second stage: table of measured, model, difference, band, verdict */
static int report_measured(const ole_case *c, const ole_comparison *cm, FILE *js, int first)
{
    int pass = 1, assessed = 0;
    printf("  against the measured record %s (tolerance +- %g %%)\n", c->measured->file, c->measured->tolerance_pct);
    printf("  %-17s %10s %10s %8s   %-20s %s\n", "criterion", "measured", "model", "diff %", "band", "verdict");
    if (js) fprintf(js, "%s\n    { \"name\": \"%s\", \"speed_kmh\": %g, \"rows\": [", first ? "" : ",", c->name, c->speed_kmh);
    for (int q = 0; q < OLE_NCR; q++) {
        const ole_criterion *r = &cm->cr[q];
        if (r->assessed) {
            assessed++;
            pass &= r->pass;
            printf("  %-17s %10.2f %10.2f %+8.2f   [%7.2f, %7.2f]   %s\n", ole_criterion_names[q], r->measured, r->model,
                   r->diff_pct, r->min, r->max, r->pass ? "pass" : "FAIL");
        } else
            printf("  %-17s %10s %10.2f %8s   %-20s %s\n", ole_criterion_names[q], "-", r->model, "-", "-", "not assessed");
        if (js) {
            fprintf(js, "%s\n      { \"quantity\": \"%s\", \"value\": ", q ? "," : "", ole_criterion_names[q]);
            ole_cli_json_num(js, r->model);
            fputs(", \"measured\": ", js); ole_cli_json_num(js, r->measured);
            fputs(", \"diff_pct\": ", js); ole_cli_json_num(js, r->diff_pct);
            fputs(", \"min\": ", js); ole_cli_json_num(js, r->min);
            fputs(", \"max\": ", js); ole_cli_json_num(js, r->max);
            fprintf(js, ", \"assessed\": %s, \"pass\": %s }", r->assessed ? "true" : "false",
                    r->assessed ? (r->pass ? "true" : "false") : "null");
        }
    }
    print_alignment("force", "N", 1.0, &cm->force, cm->search_m);
    print_alignment("height", "mm", 1e3, &cm->height, cm->search_m);
    if (js) {
        fputs(" ],\n      ", js);
        json_alignment(js, "force_alignment", &cm->force, 1.0);
        fputs(", ", js);
        json_alignment(js, "height_alignment", &cm->height, 1e3);
        fprintf(js, ", \"search_m\": %g, \"pass\": %s }", cm->search_m, pass ? "true" : "false");
    }
    printf("  => %s (%d of %d criteria assessed)\n\n", pass ? "PASS" : "FAIL", assessed, OLE_NCR);
    return pass;
}

static int run_case(const char *file, ole_cli_opts *a, FILE *js, int first, int *all_pass)
{
    ole_case c;
    ole_desc d;
    ole_model *m;
    ole_run_opts o;
    ole_results r;
    char err[OLE_ERRLEN], dir[2048];
    const char *sets[OLE_CLI_MAX_SETS * 2];
    double ts, tst, v[OLE_NQ];
    int rc = ole_case_load(file, &c, err, sizeof err), ns = 0;
    if (rc) { fprintf(stderr, "olesim: %s\n", err); return rc; }
    for (int i = 0; i < c.n_sets && ns < OLE_CLI_MAX_SETS; i++) sets[ns++] = c.sets[i];
    for (int i = 0; i < a->n_sets; i++) sets[ns++] = a->sets[i];
    char context[1200];
    snprintf(context, sizeof context, "validation case %.1000s: ", file);
    ole_cli_load_context = context;
    rc = ole_cli_load(c.model, sets, ns, &d, &m, &ts, &tst);
    ole_cli_load_context = "";
    if (rc) { ole_case_free(&c); return rc; }
    snprintf(dir, sizeof dir, "out/%s", c.name);
    memset(&r, 0, sizeof r);
    ole_record_data rec = { 0 };
    if (c.measured && (rc = ole_record_load(c.measured, m, c.speed_kmh, &rec, err, sizeof err))) {
        fprintf(stderr, "olesim: validation case %s: %s\n", file, err);   /* before anything is written */
        ole_cli_close_model(&d, m);
        ole_case_free(&c);
        return rc;
    }
    rc = ole_output_prepare(dir, err, sizeof err);
    if (rc) fprintf(stderr, "olesim: %s\n", err);
    else rc = ole_cli_simulate(m, a, c.speed_kmh, c.name, &o, &r);
    if (!rc) {
        r.t_setup_s = ts;
        r.t_static_s = tst;
        rc = ole_cli_finish_run(m, a, &o, &r, dir);
    }
    if (!rc && c.measured) {
        ole_comparison cm;
        rc = ole_compare_record(m, &r, c.measured, &rec, &cm, err, sizeof err);
        if (!rc) rc = ole_write_comparison(m, c.speed_kmh, &cm, dir, err, sizeof err);
        if (rc) fprintf(stderr, "olesim: validation case %s: %s\n", file, err);
        else {
            printf("%s (%g km/h, %s %g Hz, %.1f s wall; output in %s)\n", c.name, c.speed_kmh,
                   d.filter == OLE_FILTER_BUTTER ? "butterworth" : "fft", d.cutoff_hz, ole_cli_wall_s(&r), dir);
            *all_pass &= report_measured(&c, &cm, js, first);
            if (a->plots) rc = ole_cli_plot(dir, "plot-comparison.sh");
        }
        ole_comparison_free(&cm);
    } else if (!rc) {
        int pass = 1;
        ole_case_values(&r, v);
        printf("%s (%g km/h, %s, %.1f s wall, events: %ld slack, %ld contact loss)\n", c.name, c.speed_kmh,
               d.filter == OLE_FILTER_BUTTER ? "butterworth" : "fft 20 Hz", ole_cli_wall_s(&r),
               r.ev_count[OLE_EV_DROPPER_SLACK], r.ev_count[OLE_EV_CONTACT_LOSS]);
        printf("  %-14s %10s   %-16s %s\n", "quantity", "value", "band", "verdict");
        if (js) fprintf(js, "%s\n    { \"name\": \"%s\", \"speed_kmh\": %g, \"rows\": [", first ? "" : ",", c.name, c.speed_kmh);
        for (int q = 0; q < OLE_NQ; q++) {
            int ok = ole_case_row_pass(c.band[q], v[q]);
            pass &= ok;
            printf("  %-14s %10.2f   [%6.1f, %6.1f]   %s\n", ole_quantity_names[q], v[q], c.band[q][0], c.band[q][1],
                   ok ? "pass" : "FAIL");
            if (js) {
                fprintf(js, "%s\n      { \"quantity\": \"%s\", \"value\": ", q ? "," : "", ole_quantity_names[q]);
                ole_cli_json_num(js, v[q]);
                fputs(", \"min\": ", js);
                ole_cli_json_num(js, c.band[q][0]);
                fputs(", \"max\": ", js);
                ole_cli_json_num(js, c.band[q][1]);
                fprintf(js, ", \"pass\": %s }", ok ? "true" : "false");
            }
        }
        printf("  (no band: contact range %.2f mm, head mean height %.4f m, wire uplift at the contact point %.2f mm)\n",
               r.head[0].range * 1e3, r.head[0].mean, r.wire_uplift_max_m[0] * 1e3);
        if (js) {
            fputs(" ], \"contact_range_mm\": ", js); ole_cli_json_num(js, r.head[0].range * 1e3);
            fprintf(js, ", \"pass\": %s }", pass ? "true" : "false");
        }
        printf("  => %s\n\n", pass ? "PASS" : "FAIL");
        *all_pass &= pass;
    }
    ole_results_free(&r);
    ole_record_free(&rec);
    ole_cli_close_model(&d, m);
    ole_case_free(&c);
    return rc;
}

int ole_cmd_validate(int argc, char **argv)
{
    ole_cli_opts a;
    static char names[64][1024];
    char tmp[2048];
    if (!ole_cli_args(argc, argv, 2, &a, ole_cli_command("validate"))) return OLE_EINPUT;
    int n = case_files(&a, names, 64), all = 1, rc = OLE_OK;
    if (n <= 0) {
        char data[4096];
        ole_datadir(data, sizeof data);
        fprintf(stderr, "olesim: no validation cases found (%s/validation/en50318/*.yaml; OLESIM_DATADIR sets the folder)\n", data);
        return OLE_EINPUT;
    }
    FILE *js = NULL;
    if (a.json_file) {
        snprintf(tmp, sizeof tmp, "%s.tmp.%ld", a.json_file, (long)getpid());
        if (!(js = fopen(tmp, "w"))) { fprintf(stderr, "olesim: %s: cannot write: %s\n", a.json_file, strerror(errno)); return OLE_EIO; }
        fprintf(js, "{ \"schema_version\": \"1\", \"olesim_version\": \"%s\", \"cases\": [", OLESIM_VERSION);
    }
    for (int i = 0; i < n && !rc; i++) rc = run_case(names[i], &a, js, i == 0, &all);
    if (js) {
        fprintf(js, " ],\n  \"pass\": %s }\n", all && !rc ? "true" : "false");
        int bad = fclose(js) != 0;
        if (rc || bad || rename(tmp, a.json_file)) { remove(tmp); if (!rc) rc = OLE_EIO; }
    }
    if (rc) return rc;
    printf("validation: %s\n", all ? "every row passes" : "FAILED");
    return all ? OLE_OK : OLE_EVALID;
}
