/* runner.c: what the commands share: a model loaded, overridden, checked and compiled; a run
 * simulated and post-processed with its progress bar on a terminal; its folder written and
 * plotted; the numbers of the summary line. */
#include <unistd.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"
#include "cli/cli.h"
#include "base/wallclock.h"

/* --pantographs N: the first N of the file's */
int ole_cli_panto_limit = 0;
int ole_cli_limit_pantographs(const char *path, int *n_panto)
{
    if (!ole_cli_panto_limit) return OLE_OK;
    if (ole_cli_panto_limit > *n_panto) {
        fprintf(stderr, "olesim: %s: --pantographs %d: the file has %d pantograph%s\n", path, ole_cli_panto_limit, *n_panto,
                *n_panto == 1 ? "" : "s");
        return OLE_EINPUT;
    }
    *n_panto = ole_cli_panto_limit;
    return OLE_OK;
}

/* --ideal: the random inputs off */
int ole_cli_ideal = 0;
void ole_cli_make_ideal(ole_desc *d)
{
    d->random_geometry.on = 0;
    d->random_geometry.psd.kind = OLE_PSD_NONE;
    for (int p = 0; p < OLE_MAX_PANTO; p++) d->panto[p].base.kind = OLE_BASE_NONE;
}

/* load, override, validate, compile */
const char *ole_cli_load_context = "";   /* "CASE: " while a validation case loads its model */

int ole_cli_load(const char *path, const char *const *sets, int n_sets, ole_desc *d, ole_model **m,
                double *t_setup, double *t_static)
{
    char err[OLE_ERRLEN];
    double t0 = ole_now_s();
    int rc = ole_desc_load(path, sets, n_sets, d, err, sizeof err);
    if (rc) { fprintf(stderr, "olesim: %s%s\n", ole_cli_load_context, err); return rc; }
    if ((rc = ole_cli_limit_pantographs(path, &d->n_panto))) { ole_desc_free(d); return rc; }
    if (ole_cli_ideal) ole_cli_make_ideal(d);
    double t1 = ole_now_s();
    rc = ole_model_build(d, m, err, sizeof err);
    if (rc) { fprintf(stderr, "olesim: %s: %s\n", path, err); ole_desc_free(d); return rc; }
    if (t_setup) *t_setup = t1 - t0;
    if (t_static) *t_static = ole_now_s() - t1;
    return OLE_OK;
}

/* parse a command's arguments and compile its MODEL */
int ole_cli_open_model(int argc, char **argv, const char *cmd, ole_cli_opts *a, ole_desc *d, ole_model **m)
{
    if (!ole_cli_args(argc, argv, 2, a, ole_cli_command(cmd))) return OLE_EINPUT;
    return ole_cli_load(a->model, a->sets, a->n_sets, d, m, NULL, NULL);
}

void ole_cli_close_model(ole_desc *d, ole_model *m)
{
    ole_model_free(m);
    ole_desc_free(d);
}

/* ---------------------------------------------------------------- progress */
void ole_cli_progress(double frac, void *ctx)
{
    ole_cli_progress_t *p = ctx;
    double t = ole_now_s();
    if (t - p->t0 < 1.0 || t - p->last < 0.2) return;
    p->last = t;
    p->shown = 1;
    double eta = frac > 0 ? (t - p->t0) * (1 - frac) / frac : 0;
    int bar = (int)(frac * 30);
    fprintf(stderr, "\r  %-22s [%.*s%*s] %3.0f%%  %5.1f s left ", p->label, bar,
            "##############################", 30 - bar, "", 100 * frac, eta);
    fflush(stderr);
}

void ole_cli_progress_end(ole_cli_progress_t *p)
{
    if (p->shown) fprintf(stderr, "\r%*s\r", 70, "");
}

/* ---------------------------------------------------------------- plots */
/* the plots of a folder by DATADIR/scripts/SCRIPT (plot-run.sh: a run's; plot-comparison.sh:
 * a measured-data case's); a plot not written is an I/O error (the script leaves no partial
 * or stale plot behind) */
int ole_cli_plot(const char *dir, const char *script)
{
    char data[4096], cmd[9000];
    if (ole_datadir(data, sizeof data)) {
        fprintf(stderr, "olesim: %s: plots not written: no plot script at %s/scripts/%s "
                "(set OLESIM_DATADIR, or --no-plots)\n", dir, data, script);
        return OLE_EIO;
    }
    snprintf(cmd, sizeof cmd, "bash '%s/scripts/%s' '%s'", data, script, dir);
    if (system(cmd) != 0) {
        fprintf(stderr, "olesim: %s: plots not written (I/O error; the CSV files and summary.json are complete; "
                "--no-plots skips the plots)\n", dir);
        return OLE_EIO;
    }
    return OLE_OK;
}

/* ---------------------------------------------------------------- run */
/* the modal basis cache under the output root: DIR/../.modes for --out DIR, else out/.modes */
const char *ole_cli_default_cache(const ole_cli_opts *a)
{
    static char buf[4200];
    const char *s = a->out ? strrchr(a->out, '/') : NULL;
    if (!a->out) return "out/.modes";
    if (!s) return ".modes";
    snprintf(buf, sizeof buf, "%.*s/.modes", (int)(s - a->out), a->out);
    return buf;
}

int ole_cli_simulate(const ole_model *m, const ole_cli_opts *a, double speed, const char *label,
                    ole_run_opts *o, ole_results *r)
{
    char err[OLE_ERRLEN];
    ole_cli_progress_t pr = { ole_now_s(), 0, label, 0 };
    ole_run_opts_default(&m->desc, o);
    o->speed_kmh = speed;
    if (a->integrator >= 0) o->integrator = a->integrator;
    if (!isnan(a->rtol)) o->rtol = a->rtol;
    if (!isnan(a->atol_m)) o->atol_m = a->atol_m;
    o->reduction = a->reduction;
    o->forces_all = a->forces_all;
    o->n_modes = a->n_modes;
    o->fmax_hz = a->fmax_hz;
    if (a->no_static) o->modal_static = 0;
    o->allow_short_window = a->short_window;
    o->summary_only = a->summary_only;
    o->modes_cache_dir = a->no_modes_cache ? NULL : a->modes_cache ? a->modes_cache : ole_cli_default_cache(a);
    if (!isnan(a->modes_cache_max_bytes)) o->modes_cache_max_bytes = a->modes_cache_max_bytes;
    else if (ole_modes_cache_max_env(&o->modes_cache_max_bytes, err, sizeof err)) {
        fprintf(stderr, "olesim: %s\n", err);
        memset(r, 0, sizeof *r);
        return OLE_EINPUT;
    }
    if (!isnan(a->static_step_m)) o->modal_contact_step_m = a->static_step_m;
    o->n_snapshots = a->n_snapshots;
    memcpy(o->snapshot_x_m, a->snapshot_x_m, sizeof o->snapshot_x_m);
    if (o->reduction == OLE_RED_MODAL && !o->n_modes && !(o->fmax_hz > 0)) {
        fprintf(stderr, "olesim: --reduction modal needs --modes N or --fmax HZ\n");
        memset(r, 0, sizeof *r);
        return OLE_EINPUT;
    }
    if (o->reduction == OLE_RED_CMS && (o->n_modes || !(o->fmax_hz > 0))) {
        fprintf(stderr, "olesim: --reduction cms needs --fmax HZ (each span's fixed-interface modes up to HZ), not --modes\n");
        memset(r, 0, sizeof *r);
        return OLE_EINPUT;
    }
    ole_cli_progress_t pe = { ole_now_s(), 0, "eigen-solve", 0 };
    if (!a->quiet && isatty(2)) {
        o->progress = ole_cli_progress;
        o->progress_ctx = &pr;
        o->eigen_progress = ole_cli_progress;
        o->eigen_progress_ctx = &pe;
    }
    if (speed / 3.6 >= 0.7 * m->wave_speed_m_s && !a->quiet)
        fprintf(stderr, "olesim: warning: %g km/h is %.0f %% of the contact wire's wave speed (%.1f m/s); "
                "EN 50119 design practice stays below 70 %%\n", speed, 100 * speed / 3.6 / m->wave_speed_m_s, m->wave_speed_m_s);
    int rc = ole_run_model(m, o, r, err, sizeof err);
    ole_cli_progress_end(&pe);
    ole_cli_progress_end(&pr);
    if (rc) fprintf(stderr, "olesim: %s: %s\n", m->desc.path, err);
    if (!rc && r->modes_cache == OLE_MODES_CACHE_FOREIGN && !a->quiet)
        fprintf(stderr, "olesim: warning: the modes cache %s holds this basis written on a machine of the other byte "
                "order; a cache entry is read only on a machine of the byte order that wrote it: the basis was computed "
                "here and the entry left as it is (give each machine its own --modes-cache DIR)\n", o->modes_cache_dir);
    return rc;
}

void ole_cli_default_out(char *buf, size_t n, const ole_desc *d, double speed)
{
    const char *b = strrchr(d->path, '/');
    b = b ? b + 1 : d->path;
    const char *dot = strrchr(b, '.');
    snprintf(buf, n, "out/%.*s-%gkmh", dot ? (int)(dot - b) : (int)strlen(b), b, speed);
}

int ole_cli_finish_run(const ole_model *m, const ole_cli_opts *a, const ole_run_opts *o, ole_results *r, const char *dir)
{
    char err[OLE_ERRLEN];
    int rc = ole_write_run(m, o, r, dir, err, sizeof err);
    if (rc) { fprintf(stderr, "olesim: %s\n", err); return rc; }
    return a->plots ? ole_cli_plot(dir, "plot-run.sh") : OLE_OK;
}

double ole_cli_wall_s(const ole_results *r)
{
    return r->t_setup_s + r->t_static_s + r->t_eigen_s + r->t_integration_s + r->t_post_s;
}

const char *ole_cli_uplift_text(const ole_results *r)
{
    static char buf[64];
    if (isfinite(r->uplift_max_m)) snprintf(buf, sizeof buf, "%.2f mm", r->uplift_max_m * 1e3);
    else snprintf(buf, sizeof buf, "n/a (no mast in the window)");
    return buf;
}

void ole_cli_json_num(FILE *f, double v)
{
    if (isfinite(v)) fprintf(f, "%.6g", v); else fputs("null", f);
}
