/* compare.c: `olesim compare MODEL [--speed KMH] --modes N1,N2,... [--reduction cms --fmax F1,F2,...]`:
 * the full finite-element model once, then the modal reduction with each number of modes and the
 * component-mode reduction (each span's fixed-interface modes up to F Hz) with each F; a table of the
 * EN 50318 statistics and their differences from the full run, the highest frequency kept, the
 * eigen-solve and integration wall times, printed and written to DIR/compare.csv and DIR/compare.md,
 * and a gnuplot plot of the differences against the reduced unknowns (DIR/compare.png, .svg).
 * Targets of the modal issue, marked in the table: 0.5 N on the mean and the
 * extremes, 1 % on sigma, 1 mm on the uplift.
 * By default each N gets its own eigen-solve (so its eigen time is the cost of
 * that basis); --shared-basis solves once for the largest N and reuses it.
 * Wall-time columns: the full model and every row run with Newmark and with IDA (the
 * statistics are those of the chosen integrator); each row's first run computes its basis
 * into a private cache (DIR/.modes-XXXXXX, removed after) -- eigen first time -- and the
 * next run of it reads it back -- eigen from the cache. */
#define _DEFAULT_SOURCE 1
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <dirent.h>
#include <sys/stat.h>
#include "olesim.h"
#include "cli/cli.h"
#include "cli/cli_files.h"
#include "base/wallclock.h"

#define MAX_N 64
#define MAX_SETS 256

typedef struct {
    const char *model, *out;
    const char *sets[MAX_SETS];
    int n_sets, n_list, integrator, quiet, plots, shared, pure, cms, n_fmax;
    int modes[MAX_N];
    double fmax[MAX_N];                      /* --reduction cms --fmax F1,F2,...: the component-mode rows */
    double speed, rtol, atol, step;
} cargs;

typedef struct {
    int N;
    int cms, unknowns, components, interface;   /* a component-mode row (cms_fmax: its f_max); the reduced unknowns */
    double cms_fmax;
    double fmax_hz, v[OLE_NQ], t_eigen, t_int, t_static;
    double t_first, t_cached, t_nm, t_ida;   /* eigen first time / from the cache; Newmark, IDA integration (NAN: not run) */
    long steps;
    int rc, n_static, cache;                 /* cache: the last run's OLE_MODES_CACHE_* */
} row_t;

static int usage(const char *msg, const char *arg)
{
    fprintf(stderr, "olesim: compare: ");
    fprintf(stderr, msg, arg);
    fprintf(stderr, "\nusage: olesim compare MODEL [--speed KMH] --modes N1,N2,... [--integrator ida|cvode|newmark]\n"
                    "         [--rtol R] [--atol M] [--set KEY=VALUE]... [--out DIR] [--shared-basis] [--no-plots] [--quiet]\n"
                    "       olesim compare MODEL [--modes N1,N2,...] --reduction cms --fmax F1,F2,... ...\n");
    return OLE_EINPUT;
}

static int num(const char *s, double *v)
{
    char *e;
    errno = 0;
    *v = strtod(s, &e);
    return *s && !*e && !errno && isfinite(*v);
}

static int parse(int argc, char **argv, cargs *a)
{
    memset(a, 0, sizeof *a);
    a->speed = a->rtol = a->atol = a->step = NAN;
    a->integrator = -1;
    a->plots = 1;
    for (int i = 2; i < argc; i++) {
        const char *o = argv[i];
        int has = i + 1 < argc;
        double v;
        if (!strcmp(o, "--modes")) {
            if (!has) return usage("%s needs a value", o);
            char buf[1024], *save = NULL;
            snprintf(buf, sizeof buf, "%s", argv[++i]);
            for (char *t = strtok_r(buf, ",", &save); t; t = strtok_r(NULL, ",", &save)) {
                if (!num(t, &v) || v < 1 || v != floor(v)) return usage("--modes: not a whole number >= 1: '%s'", t);
                if (a->n_list == MAX_N) return usage("--modes: at most 64 values%s", "");
                a->modes[a->n_list++] = (int)v;
            }
        } else if (!strcmp(o, "--fmax")) {
            if (!has) return usage("%s needs a value", o);
            char buf[1024], *save = NULL;
            snprintf(buf, sizeof buf, "%s", argv[++i]);
            for (char *t = strtok_r(buf, ",", &save); t; t = strtok_r(NULL, ",", &save)) {
                if (!num(t, &v) || !(v > 0)) return usage("--fmax: not a frequency > 0 Hz: '%s'", t);
                if (a->n_fmax == MAX_N) return usage("--fmax: at most 64 values%s", "");
                a->fmax[a->n_fmax++] = v;
            }
        } else if (!strcmp(o, "--reduction")) {
            if (!has) return usage("%s needs a value", o);
            const char *r = argv[++i];
            if (!strcmp(r, "cms")) a->cms = 1;
            else if (strcmp(r, "modal")) return usage("--reduction: '%s' (modal: --modes, cms: --fmax)", r);
        } else if (!strcmp(o, "--speed") || !strcmp(o, "--rtol") || !strcmp(o, "--atol")) {
            if (!has || !num(argv[i + 1], &v) || !(v > 0)) return usage("%s needs a number > 0", o);
            i++;
            *(!strcmp(o, "--speed") ? &a->speed : !strcmp(o, "--rtol") ? &a->rtol : &a->atol) = v;
        } else if (!strcmp(o, "--integrator")) {
            if (!has) return usage("%s needs a value", o);
            const char *s = argv[++i];
            a->integrator = !strcmp(s, "ida") ? OLE_INT_IDA : !strcmp(s, "cvode") ? OLE_INT_CVODE
                          : !strcmp(s, "newmark") ? OLE_INT_NEWMARK : -2;
            if (a->integrator == -2) return usage("--integrator: unknown '%s' (ida, cvode, newmark)", s);
        } else if (!strcmp(o, "--set")) {
            if (!has) return usage("%s needs a value", o);
            if (a->n_sets == MAX_SETS) return usage("too many --set%s", "");
            a->sets[a->n_sets++] = argv[++i];
        } else if (!strcmp(o, "--out")) {
            if (!has) return usage("%s needs a value", o);
            a->out = argv[++i];
        } else if (!strcmp(o, "--static-correction")) {
            if (!has || !num(argv[i + 1], &v) || v < 0) return usage("%s needs a step in metres >= 0", o);
            a->step = v;
            i++;
        } else if (!strcmp(o, "--no-static-correction")) a->pure = 1;
        else if (!strcmp(o, "--shared-basis")) a->shared = 1;
        else if (!strcmp(o, "--no-plots")) a->plots = 0;
        else if (!strcmp(o, "--quiet")) a->quiet = 1;
        else if (o[0] == '-') return ole_cli_bad_option("compare", o);
        else if (!a->model) a->model = o;
        else return usage("unexpected argument '%s'", o);
    }
    if (!a->model) return usage("a MODEL file is needed%s", "");
    if (a->n_fmax && !a->cms) return usage("--fmax F1,F2,... gives component-mode rows: with --reduction cms%s", "");
    if (a->cms && !a->n_fmax) return usage("--reduction cms needs --fmax F1,F2,... (each span's modes up to F Hz)%s", "");
    if (!a->n_list && !a->n_fmax) return usage("--modes N1,N2,... (modal rows) or --reduction cms --fmax F1,F2,... is needed%s", "");
    return OLE_OK;
}

static void opts_for(const ole_model *m, const cargs *a, double speed, ole_run_opts *o)
{
    ole_run_opts_default(&m->desc, o);
    o->speed_kmh = speed;
    if (a->integrator >= 0) o->integrator = a->integrator;
    if (!isnan(a->rtol)) o->rtol = a->rtol;
    if (!isnan(a->atol)) o->atol_m = a->atol;
    if (a->pure) o->modal_static = 0;
    if (!isnan(a->step)) o->modal_contact_step_m = a->step;
}

/* one run and its post-processing; integration time without the eigen-solve */
static int run_one(const ole_model *m, const ole_run_opts *o, row_t *row, char *err, size_t errlen)
{
    ole_results r;
    double t0 = ole_now_s();
    int rc = ole_simulate(m, o, &r, err, errlen);
    double t1 = ole_now_s();
    if (!rc) rc = ole_postprocess(m, &r, err, errlen);
    if (!rc) {
        ole_case_values(&r, row->v);
        row->t_int = t1 - t0 - r.t_eigen_s;
        row->t_static = r.t_eigen_s;   /* the modal set-up: eigen-solve or cache, static correction vectors */
        row->cache = r.modes_cache;
        row->steps = r.steps;
        if (r.n_modes) { row->N = r.n_modes; row->fmax_hz = r.modes_fmax_hz; row->n_static = r.n_static; }
        row->components = r.cms_components;
        row->interface = r.cms_interface;
        row->unknowns = r.n_modes + r.n_static + r.cms_interface;
    }
    ole_results_free(&r);
    row->rc = rc;
    return rc;
}

/* the targets: 0.5 N (mean and extremes), 1 % (sigma), 1 mm (uplift) */
static int within(const row_t *full, const row_t *r)
{
    static const int force_q[] = { 0, 2, 3, 4, 5 };
    for (size_t i = 0; i < sizeof force_q / sizeof force_q[0]; i++)
        if (!(fabs(r->v[force_q[i]] - full->v[force_q[i]]) <= 0.5)) return 0;
    if (!(fabs(r->v[1] - full->v[1]) <= 0.01 * fabs(full->v[1]))) return 0;
    if (isfinite(full->v[6]) && !(fabs(r->v[6] - full->v[6]) <= 1.0)) return 0;
    return 1;
}

/* a wall time, or an empty field when not measured */
static void csv_time(FILE *f, double t)
{
    if (isfinite(t)) fprintf(f, ",%.4f", t);
    else fputs(",", f);
}

static void md_time(FILE *f, double t)
{
    if (isfinite(t)) fprintf(f, " %.3f |", t);
    else fputs(" – |", f);
}

/* the row's label: "600" (modal, N modes) or "cms 80" (component modes up to 80 Hz) */
static const char *label(const row_t *r)
{
    static char buf[64];
    if (r->cms) snprintf(buf, sizeof buf, "cms %g", r->cms_fmax);
    else snprintf(buf, sizeof buf, "%d", r->N);
    return buf;
}

static void write_csv(FILE *f, const row_t *full, const row_t *rows, int n, double t_full, int n_dof)
{
    fputs("modes,fmax_hz", f);
    for (int q = 0; q < OLE_NQ; q++) fprintf(f, ",%s,d_%s", ole_quantity_names[q], ole_quantity_names[q]);
    fputs(",d_std_pct,within_target,eigen_s,integration_s,steps,static_vectors,eigen_first_s,eigen_cached_s,"
          "newmark_integration_s,ida_integration_s,reduction,cms_fmax_hz,components,interface_unknowns,unknowns\n", f);
    fputs("full,", f);
    for (int q = 0; q < OLE_NQ; q++) fprintf(f, ",%.6f,0", full->v[q]);
    fprintf(f, ",0,,0,%.3f,%ld,0,,", t_full, full->steps);
    csv_time(f, full->t_nm);
    csv_time(f, full->t_ida);
    fprintf(f, ",none,,,,%d\n", n_dof);
    for (int i = 0; i < n; i++) {
        const row_t *r = &rows[i];
        if (r->rc) { fprintf(f, "%d,,failed\n", r->N); continue; }
        fprintf(f, "%d,%.4f", r->N, r->fmax_hz);
        for (int q = 0; q < OLE_NQ; q++) fprintf(f, ",%.6f,%.6f", r->v[q], r->v[q] - full->v[q]);
        fprintf(f, ",%.4f,%s,%.3f,%.3f,%ld,%d", 100 * (r->v[1] - full->v[1]) / full->v[1], within(full, r) ? "yes" : "no",
                r->t_eigen, r->t_int, r->steps, r->n_static);
        csv_time(f, r->t_first);
        csv_time(f, r->t_cached);
        csv_time(f, r->t_nm);
        csv_time(f, r->t_ida);
        if (r->cms) fprintf(f, ",cms,%g,%d,%d,%d\n", r->cms_fmax, r->components, r->interface, r->unknowns);
        else fprintf(f, ",modal,,,,%d\n", r->N + r->n_static);
    }
}

static void write_md(FILE *f, const char *title, const row_t *full, const row_t *rows, int n, double t_full)
{
    static const char *hdr[OLE_NQ] = { "mean N", "σ N", "max stat N", "min stat N", "max N", "min N", "uplift mm", "loss %" };
    fprintf(f, "%s\n\n| modes | f_max Hz |", title);
    for (int q = 0; q < OLE_NQ; q++) fprintf(f, " %s |", hdr[q]);
    fputs(" Δσ % | targets | eigen first s | eigen cached s | integration s | Newmark s | IDA s | static vectors | unknowns |\n"
          "|---:|---:|", f);
    for (int q = 0; q < OLE_NQ + 9; q++) fputs("---:|", f);
    fputs("\n| full | – |", f);
    for (int q = 0; q < OLE_NQ; q++) fprintf(f, " %.2f |", full->v[q]);
    fprintf(f, " – | – | – | – | %.2f |", t_full);
    md_time(f, full->t_nm);
    md_time(f, full->t_ida);
    fprintf(f, " – | %d |\n", full->unknowns);
    for (int i = 0; i < n; i++) {
        const row_t *r = &rows[i];
        if (r->rc) { fprintf(f, "| %s | failed |\n", label(r)); continue; }
        if (r->cms) fprintf(f, "| cms %g Hz (%d modes) | %.1f |", r->cms_fmax, r->N, r->fmax_hz);
        else fprintf(f, "| %d | %.1f |", r->N, r->fmax_hz);
        for (int q = 0; q < OLE_NQ; q++) fprintf(f, " %.2f (%+.2f) |", r->v[q], r->v[q] - full->v[q]);
        fprintf(f, " %+.2f | %s |", 100 * (r->v[1] - full->v[1]) / full->v[1], within(full, r) ? "yes" : "no");
        md_time(f, r->t_first);
        md_time(f, r->t_cached);
        fprintf(f, " %.2f |", r->t_int);
        md_time(f, r->t_nm);
        md_time(f, r->t_ida);
        fprintf(f, " %d | %d |\n", r->n_static, r->cms ? r->unknowns : r->N + r->n_static);
    }
    fputs("\n(modal rows: N modes of the whole line; cms rows: every span's fixed-interface modes up to f_max, the "
          "interface DOFs kept physical (unknowns: modes + static vectors + interface); wall s: eigen first time = "
          "the basis computed and stored; cached = read back from the cache; integration = the chosen integrator's; "
          "Newmark, IDA = the integration with each)\n", f);
}

static void print_table(const char *title, const row_t *full, const row_t *rows, int n, double t_full)
{
    printf("%s\n", title);
    printf("  %6s %8s %9s %9s %9s %9s %9s %9s %9s %7s %7s %4s %8s %8s %8s %8s %8s %6s\n", "modes", "fmax_Hz", "mean", "sigma",
           "maxstat", "minstat", "max", "min", "uplift", "loss%", "dsig%", "ok", "eig1_s", "eigc_s", "int_s", "nm_s", "ida_s",
           "static");
    printf("  %6s %8s", "full", "-");
    for (int q = 0; q < OLE_NQ; q++) printf(q == 7 ? " %7.2f" : " %9.2f", full->v[q]);
    printf(" %7s %4s %8s %8s %8.2f %8.2f %8.2f\n", "-", "-", "-", "-", t_full, full->t_nm, full->t_ida);
    for (int i = 0; i < n; i++) {
        const row_t *r = &rows[i];
        if (r->rc) { printf("  %6s failed\n", label(r)); continue; }
        printf("  %6s %8.2f", label(r), r->fmax_hz);
        for (int q = 0; q < OLE_NQ; q++) printf(q == 7 ? " %+7.2f" : " %+9.3f", r->v[q] - full->v[q]);
        printf(" %+7.2f %4s %8.2f %8.3f %8.2f %8.2f %8.2f %6d\n", 100 * (r->v[1] - full->v[1]) / full->v[1],
               within(full, r) ? "yes" : "no", r->t_first, r->t_cached, r->t_int, r->t_nm, r->t_ida, r->n_static);
    }
    printf("  (modal rows (N modes) and cms rows (cms F: each span's modes up to F Hz): differences from the full run;\n"
           "   targets 0.5 N mean/extremes, 1 %% sigma, 1 mm uplift;\n"
           "   wall s: eig1 = eigen-solve first time (with the static correction vectors, stored), eigc = the basis read\n"
           "   back from the cache (nan: not cached), int = the chosen integrator's integration alone; nm, ida = the\n"
           "   integration with Newmark and with IDA)\n");
}

/* compare.png and compare.svg, each whole or not at all: a plot not written is an I/O error */
static int plot(const char *dir, const char *title)
{
    char gp[4200], cmd[20000];
    snprintf(gp, sizeof gp, "%s/.compare.gp", dir);
    FILE *f = fopen(gp, "w");
    if (!f) { fprintf(stderr, "olesim: compare: %s: cannot write: %s\n", gp, strerror(errno)); return OLE_EIO; }
    for (int k = 0; k < 2; k++) {
        const char *ext = k ? "svg" : "png";
        fprintf(f, "set terminal %s size 900,600%s\n", k ? "svg" : "pngcairo", k ? " dynamic" : "");
        fprintf(f, "set output '%s/.compare.%s.tmp'\n", dir, ext);
        fprintf(f, "set datafile separator ','\nset key outside right\nset grid\nset logscale xy\n"
                   "set xlabel 'reduced unknowns (modes + static vectors; cms: + interface)'\n"
                   "set ylabel '|reduced - full|'\nset title \"%s\\n(0.5 N: target for the forces; 1 %% sigma; 1 mm uplift)\" noenhanced\n"
                   "set autoscale xfix\nset offsets graph 0.05, graph 0.05, 0, 0\n"
                   "set arrow 1 from graph 0, first 0.5 to graph 1, first 0.5 nohead dt 2 lc rgb 'gray'\n"
                   "f(x) = abs(x) < 1e-4 ? 1e-4 : abs(x)\n"
                   "u(k) = strcol(29) eq k ? column(33) : NaN\n", title);
        static const int col[7] = { 4, 19, 8, 10, 12, 14, 16 };
        static const char *name[7] = { "mean (N)", "sigma (%%)", "max stat (N)", "min stat (N)", "max (N)", "min (N)", "uplift (mm)" };
        fprintf(f, "plot ");
        for (int r = 0; r < 2; r++)
            for (int q = 0; q < 7; q++)
                fprintf(f, "%s'%s/compare.csv' skip 2 using (u('%s')):(f($%d)) w lp %s lc %d t '%s %s'", r || q ? ", " : "", dir,
                        r ? "cms" : "modal", col[q], r ? "dt 2 pt 6" : "pt 7", q + 1, r ? "cms" : "modal", name[q]);
        fputc('\n', f);
        fprintf(f, "unset output\n");
    }
    int bad = fclose(f) != 0;
    const char *gnuplot = getenv("OLESIM_GNUPLOT");
    snprintf(cmd, sizeof cmd, "'%.500s' '%.3000s' 2>/dev/null && mv -f '%.3000s/.compare.png.tmp' '%.3000s/compare.png' && "
             "mv -f '%.3000s/.compare.svg.tmp' '%.3000s/compare.svg'", gnuplot && *gnuplot ? gnuplot : "gnuplot",
             gp, dir, dir, dir, dir);
    int rc = bad || system(cmd) != 0 ? OLE_EIO : OLE_OK;
    remove(gp);
    if (rc) {
        char part[4200];
        for (int k = 0; k < 2; k++) {   /* no partial plot left behind */
            snprintf(part, sizeof part, "%s/.compare.%s.tmp", dir, k ? "svg" : "png");
            remove(part);
        }
        fprintf(stderr, "olesim: compare: %s: plot not written (gnuplot failed; --no-plots skips it)\n", dir);
    }
    return rc;
}

/* the files of the private cache directory (empty path: none) */
static void remove_entries(const char *dir)
{
    if (!*dir) return;
    DIR *dp = opendir(dir);
    struct dirent *e;
    char p[4500];
    while (dp && (e = readdir(dp))) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
        remove(p);
    }
    if (dp) closedir(dp);
}

int ole_cmd_compare(int argc, char **argv)
{
    cargs a;
    int rc = parse(argc, argv, &a);
    if (rc) return rc;
    char err[OLE_ERRLEN], dir[4096], path[4200], tmp[4300], title[1400];
    ole_desc d;
    ole_model *m = NULL;
    if ((rc = ole_desc_load(a.model, a.sets, a.n_sets, &d, err, sizeof err))) { fprintf(stderr, "olesim: %s\n", err); return rc; }
    if ((rc = ole_model_compile(&d, &m, err, sizeof err))) { fprintf(stderr, "olesim: %s: %s\n", a.model, err); ole_desc_free(&d); return rc; }
    double speed = isnan(a.speed) ? d.speed_kmh : a.speed;
    if (a.out) snprintf(dir, sizeof dir, "%s", a.out);
    else {
        const char *b = strrchr(d.path, '/');
        b = b ? b + 1 : d.path;
        const char *dot = strrchr(b, '.');
        snprintf(dir, sizeof dir, "out/compare-%.*s-%gkmh", dot ? (int)(dot - b) : (int)strlen(b), b, speed);
    }
    int nmax = 0;
    for (int i = 0; i < a.n_list; i++) {
        if (a.modes[i] > m->n_dof) {
            fprintf(stderr, "olesim: compare: %d modes asked, the model has %d DOFs\n", a.modes[i], m->n_dof);
            ole_model_free(m); ole_desc_free(&d);
            return OLE_EINPUT;
        }
        if (a.modes[i] > nmax) nmax = a.modes[i];
    }
    ole_run_opts o;
    row_t full = { 0 }, rows[2 * MAX_N];
    memset(rows, 0, sizeof rows);
    opts_for(m, &a, speed, &o);
    const int main_int = o.integrator;
    const char *iname = main_int == OLE_INT_CVODE ? "cvode" : main_int == OLE_INT_NEWMARK ? "newmark" : "ida";
    if (!a.quiet) fprintf(stderr, "compare: full model (%d DOFs), %s, %g km/h ...\n", m->n_dof, iname, speed);
    double t_full = 0;
    /* no full-model CVODE in this build: the full reference runs IDA */
    o.integrator = main_int == OLE_INT_CVODE ? OLE_INT_IDA : main_int;
    rc = run_one(m, &o, &full, err, sizeof err);
    t_full = full.t_int;
    if (rc) { fprintf(stderr, "olesim: %s: full run: %s\n", a.model, err); ole_model_free(m); ole_desc_free(&d); return rc; }
    full.t_nm = o.integrator == OLE_INT_NEWMARK ? full.t_int : NAN;
    full.t_ida = o.integrator == OLE_INT_IDA ? full.t_int : NAN;
    {   /* the full model with the other integrator: its wall time */
        row_t other = { 0 };
        o.integrator = o.integrator == OLE_INT_IDA ? OLE_INT_NEWMARK : OLE_INT_IDA;
        if (!a.quiet) fprintf(stderr, "compare: full model, %s (wall time) ...\n", o.integrator == OLE_INT_IDA ? "ida" : "newmark");
        if (run_one(m, &o, &other, err, sizeof err)) fprintf(stderr, "olesim: %s: full run: %s\n", a.model, err);
        else *(o.integrator == OLE_INT_IDA ? &full.t_ida : &full.t_nm) = other.t_int;
    }
    ole_modes shared = { 0 };
    if (a.shared) {
        if (!a.quiet) fprintf(stderr, "compare: eigen-solve, %d modes ...\n", nmax);
        if ((rc = ole_modes_compute(m, nmax, 0, &shared, err, sizeof err))) {
            fprintf(stderr, "olesim: %s: %s\n", a.model, err);
            ole_model_free(m); ole_desc_free(&d);
            return rc;
        }
    }
    char cdir[4200] = "";   /* the private cache of the reduced runs (modal ones not with --shared-basis: the basis is given) */
    if (!a.shared || a.n_fmax) {
        snprintf(cdir, sizeof cdir, "%s/.modes-XXXXXX", dir);
        if (ole_mkdir_p(dir) || !mkdtemp(cdir)) {
            fprintf(stderr, "olesim: compare: %s: cannot create: %s\n", dir, strerror(errno));
            ole_model_free(m); ole_desc_free(&d);
            return OLE_EIO;
        }
    }
    full.unknowns = m->n_dof;
    int n_rows = a.n_list + a.n_fmax;
    for (int i = 0; i < n_rows; i++) {
        row_t *ri = &rows[i];
        int cms = i >= a.n_list;
        char what[64];
        ri->N = cms ? 0 : a.modes[i];
        ri->cms = cms;
        ri->cms_fmax = cms ? a.fmax[i - a.n_list] : 0;
        ri->t_first = ri->t_cached = ri->t_nm = ri->t_ida = NAN;
        opts_for(m, &a, speed, &o);
        if (cms) {
            o.reduction = OLE_RED_CMS;
            o.fmax_hz = ri->cms_fmax;
            snprintf(what, sizeof what, "component modes up to %g Hz", ri->cms_fmax);
        } else {
            o.reduction = OLE_RED_MODAL;
            o.n_modes = a.modes[i];
            o.modes = a.shared ? &shared : NULL;
            snprintf(what, sizeof what, "modal, %d modes", a.modes[i]);
        }
        o.modes_cache_dir = a.shared && !cms ? NULL : cdir;
        if (!a.quiet) fprintf(stderr, "compare: %s, %s (basis computed) ...\n", what, iname);
        if (run_one(m, &o, ri, err, sizeof err)) {
            fprintf(stderr, "olesim: %s: %s: %s\n", a.model, what, err);
            remove_entries(cdir);
            continue;
        }
        ri->t_eigen = ri->t_first = ri->t_static + (a.shared && !cms ? shared.t_eigen_s : 0);
        if (main_int == OLE_INT_NEWMARK) ri->t_nm = ri->t_int;
        if (main_int == OLE_INT_IDA) ri->t_ida = ri->t_int;
        for (int k = 0; k < 2; k++) {   /* the integrators not run yet, each on the cached basis */
            int ti = k ? OLE_INT_IDA : OLE_INT_NEWMARK;
            if (ti == main_int) continue;
            row_t other = { 0 };
            o.integrator = ti;
            if (!a.quiet) fprintf(stderr, "compare: %s, %s (basis %s) ...\n", what, k ? "ida" : "newmark",
                                  a.shared && !cms ? "given" : "from the cache");
            if (run_one(m, &o, &other, err, sizeof err)) {
                fprintf(stderr, "olesim: %s: %s, %s: %s\n", a.model, what, k ? "ida" : "newmark", err);
                continue;
            }
            *(k ? &ri->t_ida : &ri->t_nm) = other.t_int;
            if (other.cache == OLE_MODES_CACHE_HIT && !isfinite(ri->t_cached)) ri->t_cached = other.t_static;
        }
        remove_entries(cdir);
    }
    if (*cdir) rmdir(cdir);
    ole_modes_free(&shared);
    snprintf(title, sizeof title, "%s at %g km/h: %s (%s) versus full (%s, %d DOFs, %.4g m elements)%s", d.name, speed,
             a.n_list && a.n_fmax ? "modal and component modes" : a.n_fmax ? "component modes" : "modal",
             iname, o.integrator == OLE_INT_CVODE ? "ida" : iname, m->n_dof, d.element_max_m,
             a.shared ? "; one eigen-solve for all N" : "");
    print_table(title, &full, rows, n_rows, t_full);
    rc = OLE_OK;
    if (ole_mkdir_p(dir)) { fprintf(stderr, "olesim: compare: %s: cannot create: %s\n", dir, strerror(errno)); rc = OLE_EIO; }
    FILE *f;
    if (!rc) {
        snprintf(path, sizeof path, "%s/compare.csv", dir);
        if (!(f = ole_cli_open_tmp("compare: ", path, tmp, sizeof tmp))) rc = OLE_EIO;
        else { write_csv(f, &full, rows, n_rows, t_full, m->n_dof); rc = ole_cli_commit_tmp("compare: ", f, tmp, path); }
    }
    if (!rc) {
        snprintf(path, sizeof path, "%s/compare.md", dir);
        if (!(f = ole_cli_open_tmp("compare: ", path, tmp, sizeof tmp))) rc = OLE_EIO;
        else { write_md(f, title, &full, rows, n_rows, t_full); rc = ole_cli_commit_tmp("compare: ", f, tmp, path); }
    }
    if (!rc && a.plots) {
        char pt[1400];
        snprintf(pt, sizeof pt, "%s", title);
        char *c = strstr(pt, ": ");
        if (c) { memmove(c + 3, c + 2, strlen(c + 2) + 1); c[1] = '\\'; c[2] = 'n'; }   /* two lines */
        rc = plot(dir, pt);
    }
    if (!rc && !a.quiet) fprintf(stderr, "compare: table in %s/compare.csv, %s/compare.md\n", dir, dir);
    int failed = 0;
    for (int i = 0; i < n_rows; i++) failed |= rows[i].rc != 0;
    ole_model_free(m);
    ole_desc_free(&d);
    return rc ? rc : failed ? OLE_ENUM : OLE_OK;
}
