/* cmd_run.c: olesim run MODEL | ROUTE: the static equilibrium, the dynamic run and the output
 * folder of a model, or a route's tension sections integrated as the train reaches them. */
#include <unistd.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"
#include "cli/cli.h"
#include "base/wallclock.h"

/* ---------------------------------------------------------------- run of a route */
static int is_route_file(const char *path)
{
    char err[OLE_ERRLEN];
    ole_ynode *root = ole_yaml_load(path, err, sizeof err);
    int r = root && root->kind == OLE_YMAP && ole_ymap_get(root, "route");
    ole_yaml_free(root);
    return r;
}

static int cat_file(const char *path, FILE *to)
{
    FILE *f = fopen(path, "r");
    char buf[65536];
    size_t n;
    if (!f) return OLE_EIO;
    while ((n = fread(buf, 1, sizeof buf, f)) > 0) fwrite(buf, 1, n, to);
    fclose(f);
    return OLE_OK;
}

static void route_summary_line(const ole_route *rt, const ole_route_results *res, double speed, double wall, const char *dir)
{
    const ole_force_stats *s = &res->stats[0];
    int worst = -1;
    for (int i = 0; i < res->n_sec; i++)
        if (res->sec[i].stats[0].n && (worst < 0 || res->sec[i].stats[0].std_N > res->sec[worst].stats[0].std_N)) worst = i;
    fprintf(stderr, "%s at %g km/h: %d tension sections, %.0f m; window %.0f-%.0f m: mean %.2f N, sigma %.2f N, max %.2f N, "
            "min %.2f N, loss %.2f %%", rt->name, speed, rt->n_sec, rt->length_m, rt->d.window_m[0], rt->d.window_m[1],
            s->mean_N, s->std_N, s->max_N, s->min_N, s->loss_pct);
    if (worst >= 0) fprintf(stderr, "; largest sigma in section %s (%.2f N)", rt->sec[worst].name, res->sec[worst].stats[0].std_N);
    fprintf(stderr, "; %d sections at most at once; %.1f s wall for %.1f s of travel; output in %s\n", res->max_active, wall,
            res->simulated_s, dir);
    for (int p = 1; p < res->n_panto; p++)
        fprintf(stderr, "  pantograph %d (%g m behind): mean %.2f N, sigma %.2f N, max %.2f N, min %.2f N, loss %.2f %%\n", p,
                rt->d.panto[p].offset_m, res->stats[p].mean_N, res->stats[p].std_N, res->stats[p].max_N, res->stats[p].min_N,
                res->stats[p].loss_pct);
}

static int run_route(const ole_cli_opts *a)
{
    char err[OLE_ERRLEN], dir[4096];
    ole_route rt;
    double t0 = ole_now_s();
    int rc = ole_route_load(a->model, a->sets, a->n_sets, &rt, err, sizeof err);
    if (rc) { fprintf(stderr, "olesim: %s\n", err); return rc; }
    if ((a->reduction && !(a->reduction == OLE_RED_CMS && a->integrator == OLE_INT_NEWMARK)) || a->n_snapshots || a->forces_all ||
        a->short_window || a->integrator == OLE_INT_CVODE || a->summary_only) {
        fprintf(stderr, "olesim: %s: a route runs on its full FE sections with --integrator newmark or ida, or on component "
                "modes with --reduction cms --fmax HZ --integrator newmark; --reduction modal, --snapshot, --all-forces, "
                "--allow-short-window, --summary-only and cvode are for single models\n", a->model);
        ole_route_free(&rt);
        return OLE_EINPUT;
    }
    if ((rc = ole_cli_limit_pantographs(a->model, &rt.d.n_panto))) { ole_route_free(&rt); return rc; }
    if (a->ideal) {
        ole_cli_make_ideal(&rt.d);
        for (int i = 0; i < rt.n_sec; i++) ole_cli_make_ideal(&rt.sec[i].d);
    }
    for (int i = 0; i < rt.n_sec; i++) rt.sec[i].d.n_panto = rt.d.n_panto;
    ole_route_opts o;
    ole_route_opts_default(&rt, &o);
    double speed = isnan(a->speed_kmh) ? rt.d.speed_kmh : a->speed_kmh;
    o.o.speed_kmh = speed;
    if (a->integrator >= 0) o.o.integrator = a->integrator;
    if (!isnan(a->rtol)) o.o.rtol = a->rtol;
    if (!isnan(a->atol_m)) o.o.atol_m = a->atol_m;
    if (a->reduction == OLE_RED_CMS) {   /* every section on component modes */
        o.o.reduction = OLE_RED_CMS;
        o.o.fmax_hz = a->fmax_hz;
        if (a->no_static) o.o.modal_static = 0;
        o.o.modes_cache_dir = a->no_modes_cache ? NULL : a->modes_cache ? a->modes_cache : ole_cli_default_cache(a);
        if (!(a->fmax_hz > 0) || a->n_modes) {
            fprintf(stderr, "olesim: --reduction cms needs --fmax HZ (each span's fixed-interface modes up to HZ), not --modes\n");
            ole_route_free(&rt);
            return OLE_EINPUT;
        }
    }
    o.no_plots = !a->plots;
    if (a->out) snprintf(dir, sizeof dir, "%s", a->out); else ole_cli_default_out(dir, sizeof dir, &rt.d, speed);
    ole_route_writer wr;
    memset(&wr, 0, sizeof wr);
    wr.rt = &rt;
    snprintf(wr.dir, sizeof wr.dir, "%s", dir);
    o.section_done = ole_route_section_writer;
    o.section_done_ctx = &wr;
    ole_cli_progress_t pr = { ole_now_s(), 0, "route", 0 };
    if (!a->quiet && isatty(2)) { o.o.progress = ole_cli_progress; o.o.progress_ctx = &pr; }
    ole_route_results res;
    memset(&res, 0, sizeof res);
    if (!rc) rc = ole_output_prepare(dir, err, sizeof err);   /* an earlier run's files, its sections/ too */
    if (!rc) rc = ole_route_simulate(&rt, &o, &res, err, sizeof err);
    ole_cli_progress_end(&pr);
    if (!rc) {
        double tp = ole_now_s();
        rc = ole_route_postprocess(&rt, &res, err, sizeof err);
        res.t_post_s = ole_now_s() - tp;
    }
    if (!rc) rc = ole_route_write_outputs(&rt, &o, &res, dir, err, sizeof err);
    if (rc) fprintf(stderr, "olesim: %s: %s\n", a->model, err);
    if (!rc && !a->quiet) route_summary_line(&rt, &res, speed, ole_now_s() - t0, dir);
    if (!rc && a->json) {
        char js[4200];
        snprintf(js, sizeof js, "%s/summary.json", dir);
        rc = cat_file(js, stdout);
    }
    ole_route_results_free(&res);
    ole_route_free(&rt);
    return rc;
}

int ole_cmd_run(int argc, char **argv)
{
    ole_cli_opts a;
    ole_desc d;
    ole_model *m;
    ole_run_opts o;
    ole_results r;
    double ts, tst;
    char dir[4096];
    if (!ole_cli_args(argc, argv, 2, &a, ole_cli_command("run"))) return OLE_EINPUT;
    ole_cli_panto_limit = a.n_panto;
    ole_cli_ideal = a.ideal;
    if (is_route_file(a.model)) return run_route(&a);
    int rc = ole_cli_load(a.model, a.sets, a.n_sets, &d, &m, &ts, &tst);
    if (rc) return rc;
    double speed = isnan(a.speed_kmh) ? d.speed_kmh : a.speed_kmh;
    char err[OLE_ERRLEN];
    if (a.out) snprintf(dir, sizeof dir, "%s", a.out); else ole_cli_default_out(dir, sizeof dir, &d, speed);
    memset(&r, 0, sizeof r);
    rc = ole_output_prepare(dir, err, sizeof err);   /* an earlier run's summary must not outlive a failure */
    if (rc) fprintf(stderr, "olesim: %s\n", err);
    else rc = ole_cli_simulate(m, &a, speed, "run", &o, &r);
    r.t_setup_s = ts;
    r.t_static_s = tst;
    if (!rc) {
        rc = ole_cli_finish_run(m, &a, &o, &r, dir);
        const ole_force_stats *s = &r.stats[0];
        if (!rc && !a.quiet)
            fprintf(stderr, "%s at %g km/h: mean %.2f N, sigma %.2f N, max %.2f N, min %.2f N, uplift %s, "
                    "contact range %.2f mm, loss %.2f %%; %.2f s wall; output in %s\n", d.name, speed, s->mean_N,
                    s->std_N, s->max_N, s->min_N, ole_cli_uplift_text(&r), r.head[0].range * 1e3, s->loss_pct, ole_cli_wall_s(&r), dir);
        for (int p = 1; !rc && !a.quiet && p < r.n_panto; p++)     /* the trailing pantographs */
            fprintf(stderr, "  pantograph %d (%g m behind): mean %.2f N, sigma %.2f N, max %.2f N, min %.2f N, "
                    "contact range %.2f mm, loss %.2f %%\n", p, d.panto[p].offset_m, r.stats[p].mean_N, r.stats[p].std_N,
                    r.stats[p].max_N, r.stats[p].min_N, r.head[p].range * 1e3, r.stats[p].loss_pct);
        if (!rc && a.json) ole_write_summary_json(m, &o, &r, stdout);
    }
    ole_results_free(&r);
    ole_cli_close_model(&d, m);
    return rc;
}
