/* main.c: the olesim command-line front end (docs/commands.md, docs/olesim.1):
 * run, validate, static, modes, elasticity, info, check (a model or route file), and each command's --help
 * (sweep and compare live in sweep.c, compare.c).  The only file that prints
 * to the terminal or exits; exit codes 0 ok, 1 validation failed, 2 bad input,
 * 3 numerical failure, 4 I/O error. */
#include <errno.h>
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <dirent.h>
#include <sys/stat.h>
#include <cblas.h>
#include "olesim.h"
#include "cli/cli_files.h"
#include "cli/sweep.h"
#include "validate/measured.h"
#include "system/snapshot.h"
#include "base/wallclock.h"

#define MAX_SETS 256
int ole_cmd_compare(int argc, char **argv);   /* compare.c */
int ole_cmd_rainflow(int argc, char **argv);  /* cli_rainflow.c */

typedef struct {
    const char *model;
    const char *sets[MAX_SETS];
    int n_sets;
    double speed_kmh;          /* NAN: the model's */
    int integrator;            /* -1: the model's */
    const char *out, *csv, *json_file;
    int quiet, json, plots, count, span;
    int forces_all;             /* --all-forces: line_forces.csv for every dropper and mast */
    int reduction, n_modes;     /* --reduction modal, --modes N (with --fmax HZ: every mode up to HZ) */
    int no_static;              /* --no-static-correction: modes only */
    int short_window;           /* --allow-short-window: statistics over the part of the window the run covers */
    const char *modes_cache;    /* --modes-cache DIR (default out/.modes) */
    int no_modes_cache;         /* --no-modes-cache */
    double static_step_m;       /* --static-correction STEP (NAN: default) */
    double fmax_hz, force_N, rtol, atol_m;
    const char *cases[64];
    int n_cases;
    int n_snapshots;            /* --snapshot X[,X...] */
    double snapshot_x_m[OLE_MAX_SNAP];
    int n_panto;                /* --pantographs N: the first N of the file's (0: all) */
} args_t;

static int usage_error(const char *fmt, const char *arg)
{
    fprintf(stderr, "olesim: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, "\n(olesim --help for usage)\n");
    return OLE_EINPUT;
}

/* ---------------------------------------------------------------- help
 * One entry per command: its synopsis lines and its options, as docs/olesim.1 gives
 * them (tests/docs.sh checks that every synopsis line and option is in the man page). */
typedef struct { const char *name, *synopsis, *options; } cmd_help;

#define O_SET        "  --set KEY=VALUE       override a model-file field (dotted path; repeatable)\n"
#define O_INTEGRATOR "  --integrator NAME     ida, newmark or cvode (cvode: modal only); default simulation.integrator\n"
#define O_TOL        "  --rtol R, --atol M    IDA / CVODE tolerances; default simulation.rtol, simulation.atol_m\n"
#define O_MODAL      "  --reduction modal     modal reduction (default none), with --modes N or --fmax HZ\n" \
                     "  --modes N             the N lowest modes\n" \
                     "  --fmax HZ             every mode up to HZ\n" \
                     "  --static-correction STEP_M  also a contact-wire correction vector every STEP_M m (default 0: none)\n" \
                     "  --no-static-correction      the modes alone (no dropper correction vectors)\n" \
                     "  --modes-cache DIR     modal: where the basis is cached (default .modes/ beside the output folder)\n" \
                     "  --no-modes-cache      modal: compute the basis, neither read nor write the cache\n"
#define O_QUIET      "  --quiet               no summary line, no progress, no warnings on stderr\n"
#define O_NOPLOTS    "  --no-plots            do not call scripts/plot-run.sh\n"
#define O_SHORTWIN   "  --allow-short-window  accept a window the run does not cover whole (statistics over the part covered)\n"

static const cmd_help COMMANDS[] = {
    { "run",
      "  olesim run MODEL [--speed KMH] [--set KEY=VALUE]... [--integrator ida|newmark|cvode] [--out DIR]\n"
      "                   [--rtol R] [--atol M] [--snapshot X[,X...]] [--allow-short-window] [--all-forces] [--quiet] [--json]\n"
      "                   [--no-plots] [--pantographs N]\n"
      "  olesim run MODEL --reduction modal (--modes N | --fmax HZ) [--static-correction STEP_M | --no-static-correction] ...\n"
      "  olesim run ROUTE [--speed KMH] [--set KEY=VALUE]... [--integrator newmark|ida] [--out DIR] [--rtol R] [--atol M]\n"
      "                   [--pantographs N] [--quiet] [--json] [--no-plots]\n",
      "  --speed KMH           train speed (default simulation.speed_kmh)\n"
      O_SET O_INTEGRATOR O_TOL O_MODAL
      "  --out DIR             output folder (default out/MODEL-SPEEDkmh, MODEL the file's base name)\n"
      "  --json                print summary.json on stdout as well\n"
      "  --snapshot X[,X...]   wire shapes around the leading pantograph when it reaches each X (m):\n"
      "                        snapshots.csv and its plot (at most 16 positions)\n"
      "  --all-forces          line_forces.csv for every dropper and mast (default: those inside the window)\n"
      "  --pantographs N       run with the first N of the file's pantographs (default all)\n"
      "  ROUTE                 a route file (top-level route:): its tension sections integrated as the train\n"
      "                        reaches them, Newmark or IDA, the route's output folder (docs/commands.md)\n"
      O_SHORTWIN O_QUIET O_NOPLOTS },
    { "validate",
      "  olesim validate [CASE ...] [--json FILE] [--set KEY=VALUE]... [--integrator ida|newmark|cvode]\n"
      "                   [--rtol R] [--atol M] [--allow-short-window] [--quiet] [--no-plots]\n"
      "  olesim validate [CASE ...] --reduction modal (--modes N | --fmax HZ) ...\n",
      "  CASE                  a validation case file (default every validation/en50318/*.yaml);\n"
      "                        each runs into out/NAME/, NAME the case's name\n"
      "  --json FILE           write the table as JSON to FILE\n"
      O_SET O_INTEGRATOR O_TOL O_MODAL O_SHORTWIN O_QUIET O_NOPLOTS },
    { "static",
      "  olesim static MODEL [--csv FILE] [--set KEY=VALUE]...\n",
      "  --csv FILE            write the static wire heights (wire,x_m,height_m) to FILE\n"
      O_SET },
    { "modes",
      "  olesim modes MODEL [--count N | --fmax HZ] [--csv FILE] [--set KEY=VALUE]...\n",
      "  --count N             the N lowest natural frequencies (default 10)\n"
      "  --fmax HZ             every natural frequency up to HZ\n"
      "  --csv FILE            write mode,frequency_hz to FILE\n"
      O_SET },
    { "elasticity",
      "  olesim elasticity MODEL [--span K] [--force N] [--csv FILE] [--set KEY=VALUE]...\n",
      "  --span K              the span, counted from 1 (default the middle one, (spans + 1) / 2)\n"
      "  --force N             the static upward force, N (default 100)\n"
      "  --csv FILE            write x_m,elasticity_mm_N every 0.5 m to FILE\n"
      O_SET },
    { "info",
      "  olesim info MODEL [--set KEY=VALUE]...\n",
      O_SET },
    { "check",
      "  olesim check MODEL [--set KEY=VALUE]...\n",
      "  --set KEY=VALUE       override a model-file field (dotted path; repeatable;\n"
      "                        route.sections.K.catenary... for section K of a route, counted from 0)\n" },
    { "sweep",
      "  olesim sweep MODEL --vary KEY=FROM:TO:STEP|KEY=v1,v2,... [--vary ...] [--cases FILE.csv] [-j N]\n"
      "                   [--out DIR] [--set KEY=VALUE]... [--integrator ida] [--list] [--quiet]\n"
      "  olesim sweep --collect DIR\n",
      "  --vary KEY=FROM:TO:STEP, --vary KEY=v1,v2,...  the values of one model key; several make a grid\n"
      "  --cases FILE.csv      the cases as a table: a header of keys, one case per row\n"
      "  -j N, --jobs N        cases run at the same time (default the CPUs online)\n"
      "  --out DIR             the sweep folder (default out/sweep-MODEL)\n"
      "  --list                print one self-contained shell command per case, run nothing\n"
      "  --collect DIR         gather DIR/case-*/ into DIR/results.csv\n"
      "  --speed KMH, --set KEY=VALUE, --integrator NAME, --reduction modal, --modes N, --fmax HZ,\n"
      "  --rtol R, --atol M, --no-static-correction, --modes-cache DIR, --no-modes-cache,\n"
      "  --allow-short-window  passed to every case's run\n"
      "  --quiet               no progress lines\n" },
    { "compare",
      "  olesim compare MODEL [--speed KMH] --modes N1,N2,... [--integrator ida|cvode|newmark] [--out DIR]\n"
      "                   [--rtol R] [--atol M] [--set KEY=VALUE]... [--shared-basis] [--no-plots] [--quiet]\n"
      "                   [--static-correction STEP_M | --no-static-correction]\n",
      "  --modes N1,N2,...     the numbers of modes to compare with the full model (up to 64)\n"
      "  --speed KMH           train speed (default simulation.speed_kmh)\n"
      O_INTEGRATOR O_TOL O_SET
      "                        (the statistics are the chosen integrator's; the full model and every N\n"
      "                        also run with the other of Newmark and IDA for the wall-time columns)\n"
      "  --out DIR             output folder (default out/compare-MODEL-SPEEDkmh)\n"
      "  --shared-basis        one eigen-solve for the largest N, reused for the others\n"
      "  --static-correction STEP_M, --no-static-correction  as for run\n"
      "  --no-plots            no compare.png / compare.svg\n"
      "  --quiet               no progress lines\n"
      "wall-time columns: eigen first time (basis computed, stored in a private cache DIR/.modes-*,\n"
      "removed after), eigen from the cache (the next run of that N), integration with Newmark and IDA\n" },
    { "rainflow",
      "  olesim rainflow FILE.csv --column NAME\n",
      "  --column NAME         the CSV column to count (header name)\n"
      "                        prints range,mean,count (ASTM E1049-85; 0.5 for a half cycle) in closing order\n" },
};
#define N_COMMANDS ((int)(sizeof COMMANDS / sizeof COMMANDS[0]))

static const char *HELP_HEAD = "olesim " OLESIM_VERSION ": pantograph - overhead contact line dynamic interaction\n";
static const char *HELP_TAIL =
    "  olesim CMD --help | olesim --help | olesim --version\n"
    "exit codes: 0 ok, 1 validation failed, 2 bad input, 3 numerical failure, 4 I/O error\n"
    "manual: man olesim (docs/olesim.1); references: docs/commands.md, docs/model-file.md\n";

static void print_help(FILE *f)
{
    fprintf(f, "%susage:\n", HELP_HEAD);
    for (int i = 0; i < N_COMMANDS; i++) fputs(COMMANDS[i].synopsis, f);
    fputs(HELP_TAIL, f);
}

/* olesim CMD --help; 0 when CMD is not a command */
static int print_cmd_help(const char *name)
{
    for (int i = 0; i < N_COMMANDS; i++)
        if (!strcmp(COMMANDS[i].name, name)) {
            printf("%susage:\n%soptions:\n%s", HELP_HEAD, COMMANDS[i].synopsis, COMMANDS[i].options);
            fputs("exit codes: 0 ok, 1 validation failed, 2 bad input, 3 numerical failure, 4 I/O error\n", stdout);
            return 1;
        }
    return 0;
}

static int need(int i, int argc, char **argv)
{
    if (i + 1 >= argc) { usage_error("%s needs a value", argv[i]); return 0; }
    return 1;
}

static int parse_num(const char *opt, const char *s, double *v)
{
    char *end;
    errno = 0;
    *v = strtod(s, &end);
    if (!*s || *end || errno || !isfinite(*v)) {
        fprintf(stderr, "olesim: %s: not a number: '%s'\n", opt, s);
        return 0;
    }
    return 1;
}

static int parse_args(int argc, char **argv, int first, args_t *a, int want_model)
{
    memset(a, 0, sizeof *a);
    a->speed_kmh = NAN;
    a->integrator = -1;
    a->plots = 1;
    a->force_N = 100;
    a->span = -1;
    a->rtol = a->atol_m = NAN;
    a->static_step_m = NAN;
    for (int i = first; i < argc; i++) {
        const char *o = argv[i];
        double v;
        if (!strcmp(o, "--set")) {
            if (!need(i, argc, argv)) return 0;
            if (a->n_sets == MAX_SETS) return usage_error("too many --set (max %s)", "256"), 0;
            a->sets[a->n_sets++] = argv[++i];
        } else if (!strcmp(o, "--speed")) {
            if (!need(i, argc, argv) || !parse_num(o, argv[++i], &a->speed_kmh)) return 0;
            if (!(a->speed_kmh > 0)) return usage_error("--speed must be > 0 km/h, got %s", argv[i]), 0;
        } else if (!strcmp(o, "--integrator")) {
            if (!need(i, argc, argv)) return 0;
            const char *s = argv[++i];
            if (!strcmp(s, "ida")) a->integrator = OLE_INT_IDA;
            else if (!strcmp(s, "newmark")) a->integrator = OLE_INT_NEWMARK;
            else if (!strcmp(s, "cvode")) a->integrator = OLE_INT_CVODE;
            else return usage_error("--integrator: unknown '%s' (ida, newmark, cvode)", s), 0;
        } else if (!strcmp(o, "--reduction")) {
            if (!need(i, argc, argv)) return 0;
            const char *s = argv[++i];
            if (!strcmp(s, "none")) a->reduction = OLE_RED_NONE;
            else if (!strcmp(s, "modal")) a->reduction = OLE_RED_MODAL;
            else return usage_error("--reduction: unknown '%s' (none, modal)", s), 0;
        } else if (!strcmp(o, "--modes")) {
            if (!need(i, argc, argv) || !parse_num(o, argv[++i], &v)) return 0;
            if (v < 1 || v > 1000000 || v != floor(v)) return usage_error("%s must be a whole number >= 1", o), 0;
            a->n_modes = (int)v;
        } else if (!strcmp(o, "--no-static-correction")) a->no_static = 1;
        else if (!strcmp(o, "--allow-short-window")) a->short_window = 1;
        else if (!strcmp(o, "--no-modes-cache")) a->no_modes_cache = 1;
        else if (!strcmp(o, "--modes-cache")) {
            if (!need(i, argc, argv)) return 0;
            a->modes_cache = argv[++i];
            if (!a->modes_cache[0]) return usage_error("%s needs a directory", o), 0;
        }
        else if (!strcmp(o, "--static-correction")) {
            if (!need(i, argc, argv) || !parse_num(o, argv[++i], &v)) return 0;
            if (v < 0) return usage_error("%s: a step in metres >= 0 (0: droppers only)", o), 0;
            a->static_step_m = v;
        } else if (!strcmp(o, "--out") || !strcmp(o, "--csv")) {
            if (!need(i, argc, argv)) return 0;
            *(!strcmp(o, "--out") ? &a->out : &a->csv) = argv[++i];
        } else if (!strcmp(o, "--json")) {
            if (want_model) a->json = 1;
            else { if (!need(i, argc, argv)) return 0; a->json_file = argv[++i]; }
        } else if (!strcmp(o, "--snapshot")) {
            if (!need(i, argc, argv)) return 0;
            char list[4096], *save = NULL;
            snprintf(list, sizeof list, "%s", argv[++i]);
            for (char *tok = strtok_r(list, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
                if (a->n_snapshots == OLE_MAX_SNAP) return usage_error("--snapshot: at most %s positions", "16"), 0;
                if (!parse_num(o, tok, &a->snapshot_x_m[a->n_snapshots])) return 0;
                a->n_snapshots++;
            }
            if (!a->n_snapshots) return usage_error("%s needs positions X[,X...] (m)", o), 0;
        } else if (!strcmp(o, "--quiet")) a->quiet = 1;
        else if (!strcmp(o, "--no-plots")) a->plots = 0;
        else if (!strcmp(o, "--all-forces")) a->forces_all = 1;
        else if (!strcmp(o, "--pantographs")) {
            if (!need(i, argc, argv) || !parse_num(o, argv[++i], &v)) return 0;
            if (v < 1 || v > OLE_MAX_PANTO || v != floor(v)) return usage_error("%s must be a whole number from 1 to 8", o), 0;
            a->n_panto = (int)v;
        }
        else if (!strcmp(o, "--count") || !strcmp(o, "--span")) {
            if (!need(i, argc, argv) || !parse_num(o, argv[++i], &v)) return 0;
            if (v < 1 || v > 100000 || v != floor(v)) return usage_error("%s must be a whole number >= 1", o), 0;
            *(!strcmp(o, "--count") ? &a->count : &a->span) = (int)v;
        } else if (!strcmp(o, "--fmax") || !strcmp(o, "--force") || !strcmp(o, "--rtol") || !strcmp(o, "--atol")) {
            if (!need(i, argc, argv) || !parse_num(o, argv[++i], &v)) return 0;
            if (!(v > 0)) return usage_error("%s must be > 0", o), 0;
            double *dst = !strcmp(o, "--fmax") ? &a->fmax_hz : !strcmp(o, "--force") ? &a->force_N
                        : !strcmp(o, "--rtol") ? &a->rtol : &a->atol_m;
            *dst = v;
        } else if (o[0] == '-' && o[1]) {
            return usage_error("unknown option '%s'", o), 0;
        } else if (want_model && !a->model) {
            a->model = o;
        } else if (!want_model && a->n_cases < 64) {
            a->cases[a->n_cases++] = o;
        } else {
            return usage_error("unexpected argument '%s'", o), 0;
        }
    }
    if (want_model && !a->model) return usage_error("%s", "a MODEL file is needed"), 0;
    return 1;
}

/* --pantographs N: the first N of the file's */
static int panto_limit = 0;
static int limit_pantographs(const char *path, int *n_panto)
{
    if (!panto_limit) return OLE_OK;
    if (panto_limit > *n_panto) {
        fprintf(stderr, "olesim: %s: --pantographs %d: the file has %d pantograph%s\n", path, panto_limit, *n_panto,
                *n_panto == 1 ? "" : "s");
        return OLE_EINPUT;
    }
    *n_panto = panto_limit;
    return OLE_OK;
}

/* load, override, validate, compile */
static const char *load_context = "";   /* "CASE: " while a validation case loads its model */

static int load(const char *path, const char *const *sets, int n_sets, ole_desc *d, ole_model **m,
                double *t_setup, double *t_static)
{
    char err[OLE_ERRLEN];
    double t0 = ole_now_s();
    int rc = ole_desc_load(path, sets, n_sets, d, err, sizeof err);
    if (rc) { fprintf(stderr, "olesim: %s%s\n", load_context, err); return rc; }
    if ((rc = limit_pantographs(path, &d->n_panto))) { ole_desc_free(d); return rc; }
    double t1 = ole_now_s();
    rc = ole_check_memory(d, 0.0, err, sizeof err);   /* the model alone: before building it */
    if (!rc) rc = ole_model_compile(d, m, err, sizeof err);
    if (rc) { fprintf(stderr, "olesim: %s: %s\n", path, err); ole_desc_free(d); return rc; }
    if ((*m)->warn_compression) {
        const ole_dropper *dr = &(*m)->droppers[(*m)->compression_dropper];
        fprintf(stderr, "olesim: %s: static equilibrium: dropper %d of span %d (x = %.3f m) would need a compression "
                "of %.1f N to hold the designed profile (%d dropper(s) in all); droppers take tension only: "
                "check the pre-sag (presag_mm / presag_ratio), the masses and the heights\n",
                path, dr->k + 1, dr->span + 1, dr->x_m, (*m)->compression_N, (*m)->warn_compression);
        ole_model_free(*m);
        ole_desc_free(d);
        return OLE_ENUM;
    }
    if (t_setup) *t_setup = t1 - t0;
    if (t_static) *t_static = ole_now_s() - t1;
    return OLE_OK;
}

/* parse a command's arguments and compile its MODEL */
static int open_model(int argc, char **argv, args_t *a, ole_desc *d, ole_model **m)
{
    if (!parse_args(argc, argv, 2, a, 1)) return OLE_EINPUT;
    return load(a->model, a->sets, a->n_sets, d, m, NULL, NULL);
}

static void close_model(ole_desc *d, ole_model *m)
{
    ole_model_free(m);
    ole_desc_free(d);
}

/* ---------------------------------------------------------------- progress */
typedef struct { double t0, last; const char *label; int shown; } progress_t;

static void progress_cb(double frac, void *ctx)
{
    progress_t *p = ctx;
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

static void progress_end(progress_t *p)
{
    if (p->shown) fprintf(stderr, "\r%*s\r", 70, "");
}

/* ---------------------------------------------------------------- plots */
/* the plots of a folder by DATADIR/scripts/SCRIPT (plot-run.sh: a run's; plot-comparison.sh:
 * a measured-data case's); a plot not written is an I/O error (the script leaves no partial
 * or stale plot behind) */
static int plot_with(const char *dir, const char *script)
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
static const char *default_cache(const args_t *a)
{
    static char buf[4200];
    const char *s = a->out ? strrchr(a->out, '/') : NULL;
    if (!a->out) return "out/.modes";
    if (!s) return ".modes";
    snprintf(buf, sizeof buf, "%.*s/.modes", (int)(s - a->out), a->out);
    return buf;
}

static int simulate(const ole_model *m, const args_t *a, double speed, const char *label,
                    ole_run_opts *o, ole_results *r)
{
    char err[OLE_ERRLEN];
    progress_t pr = { ole_now_s(), 0, label, 0 };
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
    o->modes_cache_dir = a->no_modes_cache ? NULL : a->modes_cache ? a->modes_cache : default_cache(a);
    if (!isnan(a->static_step_m)) o->modal_contact_step_m = a->static_step_m;
    o->n_snapshots = a->n_snapshots;
    memcpy(o->snapshot_x_m, a->snapshot_x_m, sizeof o->snapshot_x_m);
    if (o->reduction == OLE_RED_MODAL && !o->n_modes && !(o->fmax_hz > 0)) {
        fprintf(stderr, "olesim: --reduction modal needs --modes N or --fmax HZ\n");
        memset(r, 0, sizeof *r);
        return OLE_EINPUT;
    }
    if (ole_check_memory(&m->desc, speed, err, sizeof err)) {   /* the run: before starting it */
        fprintf(stderr, "olesim: %s: %s\n", m->desc.path, err);
        memset(r, 0, sizeof *r);
        return OLE_EINPUT;
    }
    progress_t pe = { ole_now_s(), 0, "eigen-solve", 0 };
    if (!a->quiet && isatty(2)) {
        o->progress = progress_cb;
        o->progress_ctx = &pr;
        o->eigen_progress = progress_cb;
        o->eigen_progress_ctx = &pe;
    }
    if (speed / 3.6 >= 0.7 * m->wave_speed_m_s && !a->quiet)
        fprintf(stderr, "olesim: warning: %g km/h is %.0f %% of the contact wire's wave speed (%.1f m/s); "
                "EN 50119 design practice stays below 70 %%\n", speed, 100 * speed / 3.6 / m->wave_speed_m_s, m->wave_speed_m_s);
    double t0 = ole_now_s();
    int rc = ole_simulate(m, o, r, err, sizeof err);
    progress_end(&pe);
    progress_end(&pr);
    r->t_integration_s = ole_now_s() - t0 - r->t_eigen_s;   /* a modal run's eigen-solve is reported apart */
    if (!rc) {
        t0 = ole_now_s();
        rc = ole_postprocess(m, r, err, sizeof err);
        r->t_post_s = ole_now_s() - t0;
    }
    if (rc) fprintf(stderr, "olesim: %s: %s\n", m->desc.path, err);
    return rc;
}

static void default_out(char *buf, size_t n, const ole_desc *d, double speed)
{
    const char *b = strrchr(d->path, '/');
    b = b ? b + 1 : d->path;
    const char *dot = strrchr(b, '.');
    snprintf(buf, n, "out/%.*s-%gkmh", dot ? (int)(dot - b) : (int)strlen(b), b, speed);
}

static int finish_run(const ole_model *m, const args_t *a, const ole_run_opts *o, ole_results *r, const char *dir)
{
    char err[OLE_ERRLEN];
    int rc = OLE_OK;
    if (r->n_snap) {   /* before the summary, whose presence marks a complete folder */
        if (ole_mkdir_p(dir)) { fprintf(stderr, "olesim: %s: cannot create the output folder: %s\n", dir, strerror(errno)); return OLE_EIO; }
        rc = ole_write_snapshots(m, r, dir, err, sizeof err);
    }
    if (!rc) rc = ole_write_outputs(m, o, r, dir, err, sizeof err);
    if (rc) { fprintf(stderr, "olesim: %s\n", err); return rc; }
    return a->plots ? plot_with(dir, "plot-run.sh") : OLE_OK;
}

static double wall_s(const ole_results *r)
{
    return r->t_setup_s + r->t_static_s + r->t_eigen_s + r->t_integration_s + r->t_post_s;
}

static const char *uplift_text(const ole_results *r)
{
    static char buf[64];
    if (isfinite(r->uplift_max_m)) snprintf(buf, sizeof buf, "%.2f mm", r->uplift_max_m * 1e3);
    else snprintf(buf, sizeof buf, "n/a (no mast in the window)");
    return buf;
}

static void json_num(FILE *f, double v)
{
    if (isfinite(v)) fprintf(f, "%.6g", v); else fputs("null", f);
}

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

/* DIR/sections/NN-NAME/ of an earlier route run: its files and folders removed (one level) */
static void clear_sections(const char *dir)
{
    char top[4200], sub[4600], f[5000];
    snprintf(top, sizeof top, "%s/sections", dir);
    DIR *dp = opendir(top);
    struct dirent *e;
    while (dp && (e = readdir(dp))) {
        if (!isdigit((unsigned char)e->d_name[0]) || !isdigit((unsigned char)e->d_name[1]) || e->d_name[2] != '-') continue;
        snprintf(sub, sizeof sub, "%s/%s", top, e->d_name);
        DIR *ds = opendir(sub);
        struct dirent *g;
        while (ds && (g = readdir(ds)))
            if (g->d_name[0] != '.') { snprintf(f, sizeof f, "%s/%s", sub, g->d_name); unlink(f); }
        if (ds) closedir(ds);
        rmdir(sub);
    }
    if (dp) closedir(dp);
}

static int cmd_run_route(const args_t *a)
{
    char err[OLE_ERRLEN], dir[4096];
    ole_route rt;
    double t0 = ole_now_s();
    int rc = ole_route_load(a->model, a->sets, a->n_sets, &rt, err, sizeof err);
    if (rc) { fprintf(stderr, "olesim: %s\n", err); return rc; }
    if (a->reduction || a->n_snapshots || a->forces_all || a->short_window || a->integrator == OLE_INT_CVODE) {
        fprintf(stderr, "olesim: %s: a route runs on its full FE sections with --integrator newmark or ida; --reduction, "
                "--snapshot, --all-forces, --allow-short-window and cvode are for single models\n", a->model);
        ole_route_free(&rt);
        return OLE_EINPUT;
    }
    if ((rc = limit_pantographs(a->model, &rt.d.n_panto))) { ole_route_free(&rt); return rc; }
    for (int i = 0; i < rt.n_sec; i++) rt.sec[i].d.n_panto = rt.d.n_panto;
    ole_route_opts o;
    ole_route_opts_default(&rt, &o);
    double speed = isnan(a->speed_kmh) ? rt.d.speed_kmh : a->speed_kmh;
    o.o.speed_kmh = speed;
    if (a->integrator >= 0) o.o.integrator = a->integrator;
    if (!isnan(a->rtol)) o.o.rtol = a->rtol;
    if (!isnan(a->atol_m)) o.o.atol_m = a->atol_m;
    o.no_plots = !a->plots;
    if (a->out) snprintf(dir, sizeof dir, "%s", a->out); else default_out(dir, sizeof dir, &rt.d, speed);
    ole_route_writer wr;
    memset(&wr, 0, sizeof wr);
    wr.rt = &rt;
    snprintf(wr.dir, sizeof wr.dir, "%s", dir);
    o.section_done = ole_route_section_writer;
    o.section_done_ctx = &wr;
    progress_t pr = { ole_now_s(), 0, "route", 0 };
    if (!a->quiet && isatty(2)) { o.o.progress = progress_cb; o.o.progress_ctx = &pr; }
    ole_route_results res;
    memset(&res, 0, sizeof res);
    if (!rc) rc = ole_output_prepare(dir, err, sizeof err);
    if (!rc) clear_sections(dir);
    if (!rc) rc = ole_route_simulate(&rt, &o, &res, err, sizeof err);
    progress_end(&pr);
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

static int cmd_run(int argc, char **argv)
{
    args_t a;
    ole_desc d;
    ole_model *m;
    ole_run_opts o;
    ole_results r;
    double ts, tst;
    char dir[4096];
    if (!parse_args(argc, argv, 2, &a, 1)) return OLE_EINPUT;
    panto_limit = a.n_panto;
    if (is_route_file(a.model)) return cmd_run_route(&a);
    int rc = load(a.model, a.sets, a.n_sets, &d, &m, &ts, &tst);
    if (rc) return rc;
    double speed = isnan(a.speed_kmh) ? d.speed_kmh : a.speed_kmh;
    char err[OLE_ERRLEN];
    if (a.out) snprintf(dir, sizeof dir, "%s", a.out); else default_out(dir, sizeof dir, &d, speed);
    memset(&r, 0, sizeof r);
    rc = ole_output_prepare(dir, err, sizeof err);   /* an earlier run's summary must not outlive a failure */
    if (rc) fprintf(stderr, "olesim: %s\n", err);
    else rc = simulate(m, &a, speed, "run", &o, &r);
    r.t_setup_s = ts;
    r.t_static_s = tst;
    if (!rc) {
        rc = finish_run(m, &a, &o, &r, dir);
        const ole_force_stats *s = &r.stats[0];
        if (!rc && !a.quiet)
            fprintf(stderr, "%s at %g km/h: mean %.2f N, sigma %.2f N, max %.2f N, min %.2f N, uplift %s, "
                    "contact range %.2f mm, loss %.2f %%; %.2f s wall; output in %s\n", d.name, speed, s->mean_N,
                    s->std_N, s->max_N, s->min_N, uplift_text(&r), r.head[0].range * 1e3, s->loss_pct, wall_s(&r), dir);
        for (int p = 1; !rc && !a.quiet && p < r.n_panto; p++)     /* the trailing pantographs */
            fprintf(stderr, "  pantograph %d (%g m behind): mean %.2f N, sigma %.2f N, max %.2f N, min %.2f N, "
                    "contact range %.2f mm, loss %.2f %%\n", p, d.panto[p].offset_m, r.stats[p].mean_N, r.stats[p].std_N,
                    r.stats[p].max_N, r.stats[p].min_N, r.head[p].range * 1e3, r.stats[p].loss_pct);
        if (!rc && a.json) ole_write_summary_json(m, &o, &r, stdout);
    }
    ole_results_free(&r);
    close_model(&d, m);
    return rc;
}

/* ---------------------------------------------------------------- validate */
static int case_files(args_t *a, char names[][1024], int max)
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

static int row_pass(const double band[2], double v)
{
    if (isnan(band[0])) return 1;
    return isfinite(v) && v >= band[0] - 1e-9 && v <= band[1] + 1e-9;
}


static void print_alignment(const char *what, const char *unit, double scale, const ole_alignment *al, double search_m)
{
    if (!al->done) { printf("  %-6s not compared (no measured column, or a constant trace)\n", what); return; }
    printf("  %-6s correlation %.4f, RMS difference %.3f %s after the best shift of %+.3f m (search +- %g m)\n",
           what, al->corr, al->rms * scale, unit, al->shift_m, search_m);
}

static void json_alignment(FILE *js, const char *key, const ole_alignment *al, double scale)
{
    fprintf(js, "\"%s\": { \"corr\": ", key); json_num(js, al->corr);
    fputs(", \"rms\": ", js); json_num(js, al->rms * scale);
    fputs(", \"shift_m\": ", js); json_num(js, al->shift_m);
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
            json_num(js, r->model);
            fputs(", \"measured\": ", js); json_num(js, r->measured);
            fputs(", \"diff_pct\": ", js); json_num(js, r->diff_pct);
            fputs(", \"min\": ", js); json_num(js, r->min);
            fputs(", \"max\": ", js); json_num(js, r->max);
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

static int run_case(const char *file, args_t *a, FILE *js, int first, int *all_pass)
{
    ole_case c;
    ole_desc d;
    ole_model *m;
    ole_run_opts o;
    ole_results r;
    char err[OLE_ERRLEN], dir[2048];
    const char *sets[MAX_SETS * 2];
    double ts, tst, v[OLE_NQ];
    int rc = ole_case_load(file, &c, err, sizeof err), ns = 0;
    if (rc) { fprintf(stderr, "olesim: %s\n", err); return rc; }
    for (int i = 0; i < c.n_sets && ns < MAX_SETS; i++) sets[ns++] = c.sets[i];
    for (int i = 0; i < a->n_sets; i++) sets[ns++] = a->sets[i];
    char context[1200];
    snprintf(context, sizeof context, "validation case %.1000s: ", file);
    load_context = context;
    rc = load(c.model, sets, ns, &d, &m, &ts, &tst);
    load_context = "";
    if (rc) { ole_case_free(&c); return rc; }
    snprintf(dir, sizeof dir, "out/%s", c.name);
    memset(&r, 0, sizeof r);
    ole_record_data rec = { 0 };
    if (c.measured && (rc = ole_record_load(c.measured, m, c.speed_kmh, &rec, err, sizeof err))) {
        fprintf(stderr, "olesim: validation case %s: %s\n", file, err);   /* before anything is written */
        close_model(&d, m);
        ole_case_free(&c);
        return rc;
    }
    rc = ole_output_prepare(dir, err, sizeof err);
    if (rc) fprintf(stderr, "olesim: %s\n", err);
    else rc = simulate(m, a, c.speed_kmh, c.name, &o, &r);
    if (!rc) {
        r.t_setup_s = ts;
        r.t_static_s = tst;
        rc = finish_run(m, a, &o, &r, dir);
    }
    if (!rc && c.measured) {
        ole_comparison cm;
        rc = ole_compare_record(m, &r, c.measured, &rec, &cm, err, sizeof err);
        if (!rc) rc = ole_write_comparison(m, c.speed_kmh, &cm, dir, err, sizeof err);
        if (rc) fprintf(stderr, "olesim: validation case %s: %s\n", file, err);
        else {
            printf("%s (%g km/h, %s %g Hz, %.1f s wall; output in %s)\n", c.name, c.speed_kmh,
                   d.filter == OLE_FILTER_BUTTER ? "butterworth" : "fft", d.cutoff_hz, wall_s(&r), dir);
            *all_pass &= report_measured(&c, &cm, js, first);
            if (a->plots) rc = plot_with(dir, "plot-comparison.sh");
        }
        ole_comparison_free(&cm);
    } else if (!rc) {
        int pass = 1;
        ole_case_values(&r, v);
        printf("%s (%g km/h, %s, %.1f s wall, events: %ld slack, %ld contact loss)\n", c.name, c.speed_kmh,
               d.filter == OLE_FILTER_BUTTER ? "butterworth" : "fft 20 Hz", wall_s(&r),
               r.ev_count[OLE_EV_DROPPER_SLACK], r.ev_count[OLE_EV_CONTACT_LOSS]);
        printf("  %-14s %10s   %-16s %s\n", "quantity", "value", "band", "verdict");
        if (js) fprintf(js, "%s\n    { \"name\": \"%s\", \"speed_kmh\": %g, \"rows\": [", first ? "" : ",", c.name, c.speed_kmh);
        for (int q = 0; q < OLE_NQ; q++) {
            int ok = row_pass(c.band[q], v[q]);
            pass &= ok;
            printf("  %-14s %10.2f   [%6.1f, %6.1f]   %s\n", ole_quantity_names[q], v[q], c.band[q][0], c.band[q][1],
                   ok ? "pass" : "FAIL");
            if (js) {
                fprintf(js, "%s\n      { \"quantity\": \"%s\", \"value\": ", q ? "," : "", ole_quantity_names[q]);
                json_num(js, v[q]);
                fputs(", \"min\": ", js);
                json_num(js, c.band[q][0]);
                fputs(", \"max\": ", js);
                json_num(js, c.band[q][1]);
                fprintf(js, ", \"pass\": %s }", ok ? "true" : "false");
            }
        }
        printf("  (no band: contact range %.2f mm, head mean height %.4f m, wire uplift at the contact point %.2f mm)\n",
               r.head[0].range * 1e3, r.head[0].mean, r.wire_uplift_max_m[0] * 1e3);
        if (js) {
            fputs(" ], \"contact_range_mm\": ", js); json_num(js, r.head[0].range * 1e3);
            fprintf(js, ", \"pass\": %s }", pass ? "true" : "false");
        }
        printf("  => %s\n\n", pass ? "PASS" : "FAIL");
        *all_pass &= pass;
    }
    ole_results_free(&r);
    ole_record_free(&rec);
    close_model(&d, m);
    ole_case_free(&c);
    return rc;
}

static int cmd_validate(int argc, char **argv)
{
    args_t a;
    static char names[64][1024];
    char tmp[2048];
    if (!parse_args(argc, argv, 2, &a, 0)) return OLE_EINPUT;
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

/* ---------------------------------------------------------------- static, info */
static int cmd_static(int argc, char **argv)
{
    args_t a;
    ole_desc d;
    ole_model *m;
    char tmp[4200];
    int rc = open_model(argc, argv, &a, &d, &m);
    if (rc) return rc;
    printf("%s: static equilibrium, weight %.3f N\n", d.name, m->total_weight_N);
    printf("  %6s %4s %10s %12s %12s %12s\n", "span", "drop", "x_m", "length_m", "force_N", "contact_y_m");
    for (int i = 0; i < m->n_droppers; i++) {
        const ole_dropper *dr = &m->droppers[i];
        printf("  %6d %4d %10.3f %12.6f %12.3f %12.6f%s\n", dr->span + 1, dr->k + 1, dr->x_m, dr->length_m,
               dr->static_force_N, m->y_static[2 * dr->node_c], dr->missing ? "  (missing)" : "");
    }
    if (a.csv) {
        FILE *f = ole_cli_open_tmp("", a.csv, tmp, sizeof tmp);
        if (!f) rc = OLE_EIO;
        else {
            fprintf(f, "wire,x_m,height_m\n");
            for (int i = 0; i < m->n_nodes; i++)
                fprintf(f, "%s,%.6f,%.9f\n", m->nodes[i].wire ? "messenger" : "contact", m->nodes[i].x_m, m->y_static[2 * i]);
            rc = ole_cli_commit_tmp("", f, tmp, a.csv);
        }
    }
    close_model(&d, m);
    return rc;
}

static int cmd_info(int argc, char **argv)
{
    args_t a;
    ole_desc d;
    ole_model *m;
    int rc = open_model(argc, argv, &a, &d, &m);
    if (rc) return rc;
    double L = m->mast_x_m[m->n_masts - 1];
    printf("model        %s (%s)\n", d.name, d.path);
    printf("line         %.3f m, %d spans, %d masts, %d droppers\n", L, d.n_spans, m->n_masts, m->n_droppers);
    printf("mesh         %d nodes (%d on the contact wire), element <= %g m\n", m->n_nodes, m->n_nodes_c, d.element_max_m);
    int P = 0;
    for (int p = 0; p < d.n_panto; p++) P += d.panto[p].n_masses;
    printf("unknowns     %d catenary DOFs; %d with velocities and pantographs (%d pantograph masses)\n",
           m->n_dof, 2 * (m->n_dof + P), P);
    printf("matrices     K, M, C: %lld non-zeros each\n", (long long)m->K.nnz);
    printf("wave speed   %.2f m/s (contact wire, sqrt(T/rho)); %g km/h is %.1f %% of it\n", m->wave_speed_m_s,
           d.speed_kmh, 100 * d.speed_kmh / 3.6 / m->wave_speed_m_s);
    printf("weight       %.3f N\n", m->total_weight_N);
    printf("pantographs  %d\n", d.n_panto);
    printf("provenance   every parameter's source is the comment beside it in %s ([spec] / [assumed])\n", d.path);
    close_model(&d, m);
    return OLE_OK;
}

/* ---------------------------------------------------------------- check */
/* a model file or a route file (docs/model-file.md, Routes): read and validate it, describe the route
 * (sections, chainage, overlaps, masts) and compile every section (mesh, statics) */
static void print_route(const ole_route *rt)
{
    const ole_desc *d = &rt->d;
    printf("route        %s (%s): %d tension section%s, %.3f m, %d masts\n", rt->name, rt->path, rt->n_sec,
           rt->n_sec == 1 ? "" : "s", rt->length_m, rt->n_masts);
    printf("  %-12s %14s %12s %6s %8s %25s\n", "section", "first mast m", "length m", "spans", "overlap", "own m");
    for (int i = 0; i < rt->n_sec; i++) {
        const ole_route_section *s = &rt->sec[i];
        printf("  %-12s %14.3f %12.3f %6d %8d %12.3f - %10.3f\n", s->name, s->x0_m, s->length_m, s->d.n_spans,
               s->overlap_spans, s->own_m[0], s->own_m[1]);
    }
    for (int i = 1; i < rt->n_sec; i++) {
        const ole_route_section *p = &rt->sec[i - 1], *s = &rt->sec[i];
        printf("overlap      %s / %s: %.3f - %.3f m (%d span%s)\n", p->name, s->name, s->x0_m, p->x0_m + p->length_m,
               s->overlap_spans, s->overlap_spans == 1 ? "" : "s");
    }
    printf("masts        ");
    for (int i = 0; i < rt->n_masts; i++)
        printf("%.3f%s", rt->mast_x_m[i], i + 1 == rt->n_masts ? "\n" : (i + 1) % 10 ? " " : "\n             ");
    char end[64] = "the route's end";
    if (!isnan(d->end_x_m)) snprintf(end, sizeof end, "%.3f m", d->end_x_m);
    printf("travel       %g km/h from %.3f m to %s; window %.3f - %.3f m (route chainage); %d pantograph%s\n",
           d->speed_kmh, d->start_x_m, end, d->window_m[0], d->window_m[1], d->n_panto, d->n_panto == 1 ? "" : "s");
}

static int cmd_check(int argc, char **argv)
{
    args_t a;
    ole_route rt;
    char err[OLE_ERRLEN];
    if (!parse_args(argc, argv, 2, &a, 1)) return OLE_EINPUT;
    int rc = ole_route_load(a.model, a.sets, a.n_sets, &rt, err, sizeof err);
    if (rc) { fprintf(stderr, "olesim: %s\n", err); return rc; }
    print_route(&rt);
    long nodes = 0, droppers = 0;
    for (int i = 0; i < rt.n_sec && !rc; i++) {
        ole_model *m = NULL;
        char label[sizeof rt.path + sizeof rt.sec[i].name + 16];
        snprintf(label, sizeof label, "%s: section %s", rt.path, rt.sec[i].name);
        rc = ole_check_memory(&rt.sec[i].d, 0.0, err, sizeof err);
        if (!rc) rc = ole_model_compile(&rt.sec[i].d, &m, err, sizeof err);
        if (rc) fprintf(stderr, "olesim: %s: %s\n", label, err);
        else if (m->warn_compression) {
            const ole_dropper *dr = &m->droppers[m->compression_dropper];
            fprintf(stderr, "olesim: %s: static equilibrium: dropper %d of span %d (x = %.3f m from the section's first "
                    "mast) would need a compression of %.1f N to hold the designed profile: check its heights\n",
                    label, dr->k + 1, dr->span + 1, dr->x_m, m->compression_N);
            rc = OLE_ENUM;
        } else {
            nodes += m->n_nodes;
            droppers += m->n_droppers;
        }
        ole_model_free(m);
    }
    if (!rc) printf("ok           every section compiles (statics): %ld mesh nodes, %ld droppers in all\n", nodes, droppers);
    ole_route_free(&rt);
    return rc;
}

/* ---------------------------------------------------------------- modes, elasticity */
static int cmd_modes(int argc, char **argv)
{
    args_t a;
    ole_desc d;
    ole_model *m;
    char err[OLE_ERRLEN], tmp[4200];
    int rc = open_model(argc, argv, &a, &d, &m);
    if (rc) return rc;
    int nev = a.count ? a.count : (a.fmax_hz > 0 ? 0 : 10), got = 0;
    double *lam = NULL, *res = NULL, t0 = ole_now_s();
    ole_slice_info si;
    ole_slice_opts so = { 0 };
    progress_t pr = { .t0 = t0, .label = "eigen-solve" };
    if (isatty(2)) { so.progress = progress_cb; so.progress_ctx = &pr; }
    rc = ole_eig_slice(&m->K, &m->M, nev, pow(2 * OLE_PI * a.fmax_hz, 2), &so, &got, &lam, NULL, &res, &si, err, sizeof err);
    progress_end(&pr);
    double t_eig = ole_now_s() - t0;
    if (rc) fprintf(stderr, "olesim: %s: modes: %s\n", a.model, err);
    if (!rc) {
        FILE *f = a.csv ? ole_cli_open_tmp("", a.csv, tmp, sizeof tmp) : NULL;
        if (a.csv && !f) rc = OLE_EIO;
        if (f) fprintf(f, "mode,frequency_hz,residual\n");
        printf("%s: natural frequencies, all droppers taut (%d DOFs)\n", d.name, m->n_dof);
        for (int i = 0; i < got; i++) {
            double fhz = sqrt(fmax(lam[i], 0)) / (2 * OLE_PI);
            if (i < 50 || i >= got - 5) printf("  %4d %12.6f Hz\n", i + 1, fhz);
            else if (i == 50) printf("  ...\n");
            if (f) fprintf(f, "%d,%.9f,%.3e\n", i + 1, fhz, res[i]);
        }
        printf("%d modes in %d slices (%d by ARPACK, %d retried), every slice checked by inertia; max residual "
               "|K phi - lambda M phi| / |K phi| = %.2e; %.2f s\n", got, si.n_slices, si.n_arpack, si.n_retries,
               si.resid_max, t_eig);
        if (f) rc = ole_cli_commit_tmp("", f, tmp, a.csv);
    }
    free(lam);
    free(res);
    ole_slice_info_free(&si);
    close_model(&d, m);
    return rc;
}

static int cmd_elasticity(int argc, char **argv)
{
    args_t a;
    ole_desc d;
    ole_model *m;
    char err[OLE_ERRLEN], tmp[4200];
    int rc = open_model(argc, argv, &a, &d, &m);
    if (rc) return rc;
    int span = a.span > 0 ? a.span : (d.n_spans + 1) / 2;
    if (span > d.n_spans) {
        fprintf(stderr, "olesim: elasticity: --span %d: the model has %d spans\n", span, d.n_spans);
        ole_model_free(m);
        ole_desc_free(&d);
        return OLE_EINPUT;
    }
    double x0 = m->mast_x_m[span - 1], x1 = m->mast_x_m[span], step = 0.5;
    int nmax = (int)((x1 - x0) / step) + 2, n = 0;
    double *x = malloc(sizeof *x * (size_t)nmax), *e = malloc(sizeof *e * (size_t)nmax);
    rc = x && e ? ole_elasticity(m, x0, x1, step, a.force_N, x, e, nmax, &n, err, sizeof err) : OLE_ENUM;
    if (rc) fprintf(stderr, "olesim: %s: elasticity: %s\n", a.model, err);
    else {
        int imid = 0;
        for (int i = 0; i < n; i++) if (fabs(x[i] - 0.5 * (x0 + x1)) < fabs(x[imid] - 0.5 * (x0 + x1))) imid = i;
        printf("%s: static elasticity of span %d (%.1f - %.1f m), force %g N, droppers taut\n", d.name, span, x0, x1, a.force_N);
        printf("  mid-span (x = %.2f m): %.4f mm/N\n", x[imid], e[imid] * 1e3);
        const ole_span_def *sp = &d.spans[span - 1];
        if (sp->n_droppers) {
            double xd = x0 + sp->dropper_x_m[0], ed, xo;
            int k = 0;
            ole_elasticity(m, xd, xd, 1, a.force_N, &xo, &ed, 1, &k, err, sizeof err);
            printf("  first dropper (x = %.2f m): %.4f mm/N\n", xd, ed * 1e3);
        }
        printf("  at the mast (x = %.2f m): %.4f mm/N\n", x[0], e[0] * 1e3);
        printf("  uniformity (max - min) / (max + min): %.2f %%\n", 100 * ole_uniformity(e, n));
        if (a.csv) {
            FILE *f = ole_cli_open_tmp("", a.csv, tmp, sizeof tmp);
            if (!f) rc = OLE_EIO;
            else {
                fprintf(f, "x_m,elasticity_mm_N\n");
                for (int i = 0; i < n; i++) fprintf(f, "%.4f,%.6f\n", x[i], e[i] * 1e3);
                rc = ole_cli_commit_tmp("", f, tmp, a.csv);
            }
        }
    }
    free(x);
    free(e);
    close_model(&d, m);
    return rc;
}

int main(int argc, char **argv)
{
    /* one BLAS thread unless asked otherwise: the machine is shared (sweep -j N runs processes
     * side by side) and the eigen-solve's Lanczos products are too small to gain from threads
     * (1800 modes: 6.1 s CPU with OpenBLAS' default threads, 3.9 s with one, measured) */
    if (!getenv("OPENBLAS_NUM_THREADS")) openblas_set_num_threads(1);
    if (argc < 2) { fprintf(stderr, "olesim: a command is needed\n\n"); print_help(stderr); return OLE_EINPUT; }
    const char *c = argv[1];
    int help = 0;
    for (int i = 2; i < argc; i++) help |= !strcmp(argv[i], "--help") || !strcmp(argv[i], "-h");
    if (help && print_cmd_help(c)) return 0;
    if (!strcmp(c, "--help") || !strcmp(c, "-h") || help) { print_help(stdout); return 0; }
    if (!strcmp(c, "--version")) { printf("olesim %s\n", OLESIM_VERSION); return 0; }
    if (!strcmp(c, "run")) return cmd_run(argc, argv);
    if (!strcmp(c, "validate")) return cmd_validate(argc, argv);
    if (!strcmp(c, "static")) return cmd_static(argc, argv);
    if (!strcmp(c, "modes")) return cmd_modes(argc, argv);
    if (!strcmp(c, "elasticity")) return cmd_elasticity(argc, argv);
    if (!strcmp(c, "info")) return cmd_info(argc, argv);
    if (!strcmp(c, "check")) return cmd_check(argc, argv);
    if (!strcmp(c, "sweep")) return ole_cmd_sweep(argc, argv);
    if (!strcmp(c, "compare")) return ole_cmd_compare(argc, argv);
    if (!strcmp(c, "rainflow")) return ole_cmd_rainflow(argc, argv);
    return usage_error("unknown command '%s'", c);
}
