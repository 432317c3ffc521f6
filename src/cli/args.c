/* args.c: the command line's options.  One table of every option (its name, whether it takes
 * a value, how the value is checked and where it goes in ole_cli_opts) and, per command, the
 * options it accepts (help.c, beside the command's help text): an option the command does not
 * take is a usage error naming it (exit 2), as is a bad value.  Adding an option: a row here,
 * its field in cli.h, its name in the lists of the commands that take it (help.c). */
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"
#include "cli/cli.h"

int ole_cli_usage(const char *fmt, const char *arg)
{
    fprintf(stderr, "olesim: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, "\n(olesim --help for usage)\n");
    return OLE_EINPUT;
}

int ole_cli_need(int i, int argc, char **argv)
{
    if (i + 1 >= argc) { ole_cli_usage("%s needs a value", argv[i]); return 0; }
    return 1;
}

int ole_cli_num(const char *opt, const char *s, double *v)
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

/* ---------------------------------------------------------------- the options' readers */
/* each reads option o's value s (NULL for a flag) into a; 1, or 0 after a usage message */
typedef int (*opt_read)(ole_cli_opts *a, const char *o, const char *s, size_t field);
#define FIELD(T, a, f) (*(T *)((char *)(a) + (f)))

static int set_flag(ole_cli_opts *a, const char *o, const char *s, size_t f) { (void)o; (void)s; FIELD(int, a, f) = 1; return 1; }
static int clear_flag(ole_cli_opts *a, const char *o, const char *s, size_t f) { (void)o; (void)s; FIELD(int, a, f) = 0; return 1; }
static int set_text(ole_cli_opts *a, const char *o, const char *s, size_t f)
{
    if (!s[0]) return ole_cli_usage("%s needs a value", o), 0;
    FIELD(const char *, a, f) = s;
    return 1;
}
static int set_positive(ole_cli_opts *a, const char *o, const char *s, size_t f)
{
    double v;
    if (!ole_cli_num(o, s, &v)) return 0;
    if (!(v > 0)) return ole_cli_usage("%s must be > 0", o), 0;
    FIELD(double, a, f) = v;
    return 1;
}
static int whole(const char *o, const char *s, double lo, double hi, int *out)
{
    double v;
    if (!ole_cli_num(o, s, &v)) return 0;
    if (v < lo || v > hi || v != floor(v)) {
        if (hi >= 1e6) fprintf(stderr, "olesim: %s must be a whole number >= %.0f\n(olesim --help for usage)\n", o, lo);
        else fprintf(stderr, "olesim: %s must be a whole number from %.0f to %.0f\n(olesim --help for usage)\n", o, lo, hi);
        return 0;
    }
    *out = (int)v;
    return 1;
}
static int set_count(ole_cli_opts *a, const char *o, const char *s, size_t f) { return whole(o, s, 1, 1000000, &FIELD(int, a, f)); }
static int set_panto(ole_cli_opts *a, const char *o, const char *s, size_t f) { return whole(o, s, 1, OLE_MAX_PANTO, &FIELD(int, a, f)); }
static int set_speed(ole_cli_opts *a, const char *o, const char *s, size_t f)
{
    double v;
    if (!ole_cli_num(o, s, &v)) return 0;
    if (!(v > 0)) return ole_cli_usage("--speed must be > 0 km/h, got %s", s), 0;
    FIELD(double, a, f) = v;
    return 1;
}
static int add_set(ole_cli_opts *a, const char *o, const char *s, size_t f)
{
    (void)o; (void)f;
    if (a->n_sets == OLE_CLI_MAX_SETS) return ole_cli_usage("too many --set (max %s)", "256"), 0;
    a->sets[a->n_sets++] = s;
    return 1;
}
/* a name of the library's list (ole_integrator_of_name, ole_reduction_of_name) */
static int set_kind(int k, const char *o, const char *s, const char *names, int *dst)
{
    if (k < 0) {
        fprintf(stderr, "olesim: %s: unknown '%s' (%s)\n(olesim --help for usage)\n", o, s, names);
        return 0;
    }
    *dst = k;
    return 1;
}
static int set_integrator(ole_cli_opts *a, const char *o, const char *s, size_t f)
{
    return set_kind(ole_integrator_of_name(s), o, s, ole_integrator_names(), &FIELD(int, a, f));
}
static int set_reduction(ole_cli_opts *a, const char *o, const char *s, size_t f)
{
    return set_kind(ole_reduction_of_name(s), o, s, ole_reduction_names(), &FIELD(int, a, f));
}
static int set_static_step(ole_cli_opts *a, const char *o, const char *s, size_t f)
{
    double v;
    if (!ole_cli_num(o, s, &v)) return 0;
    if (v < 0) return ole_cli_usage("%s: a step in metres >= 0 (0: droppers only)", o), 0;
    FIELD(double, a, f) = v;
    return 1;
}
static int set_snapshots(ole_cli_opts *a, const char *o, const char *s, size_t f)
{
    (void)f;
    char list[4096], *save = NULL;
    snprintf(list, sizeof list, "%s", s);
    for (char *tok = strtok_r(list, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
        if (a->n_snapshots == OLE_MAX_SNAP) return ole_cli_usage("--snapshot: at most %s positions", "16"), 0;
        if (!ole_cli_num(o, tok, &a->snapshot_x_m[a->n_snapshots])) return 0;
        a->n_snapshots++;
    }
    if (!a->n_snapshots) return ole_cli_usage("%s needs positions X[,X...] (m)", o), 0;
    return 1;
}
static int set_cache_max(ole_cli_opts *a, const char *o, const char *s, size_t f)
{
    char err[OLE_ERRLEN];
    if (ole_modes_cache_parse_size(s, &FIELD(double, a, f), err, sizeof err) == OLE_OK) return 1;
    fprintf(stderr, "olesim: %s: %s\n(olesim --help for usage)\n", o, err);
    return 0;
}

/* ---------------------------------------------------------------- the table */
typedef struct { const char *name; int takes; opt_read read; size_t field; } opt_def;
#define F(x) offsetof(ole_cli_opts, x)
static const opt_def OPTS[] = {
    { "--set", 1, add_set, 0 },
    { "--speed", 1, set_speed, F(speed_kmh) },
    { "--integrator", 1, set_integrator, F(integrator) },
    { "--rtol", 1, set_positive, F(rtol) },
    { "--atol", 1, set_positive, F(atol_m) },
    { "--reduction", 1, set_reduction, F(reduction) },
    { "--modes", 1, set_count, F(n_modes) },
    { "--fmax", 1, set_positive, F(fmax_hz) },
    { "--static-correction", 1, set_static_step, F(static_step_m) },
    { "--no-static-correction", 0, set_flag, F(no_static) },
    { "--modes-cache", 1, set_text, F(modes_cache) },
    { "--no-modes-cache", 0, set_flag, F(no_modes_cache) },
    { "--modes-cache-max", 1, set_cache_max, F(modes_cache_max_bytes) },
    { "--allow-short-window", 0, set_flag, F(short_window) },
    { "--out", 1, set_text, F(out) },
    { "--csv", 1, set_text, F(csv) },
    { "--json", 0, set_flag, F(json) },          /* run: summary.json on stdout too */
    { "--json", 1, set_text, F(json_file) },     /* validate: the table to FILE */
    { "--snapshot", 1, set_snapshots, 0 },
    { "--all-forces", 0, set_flag, F(forces_all) },
    { "--summary-only", 0, set_flag, F(summary_only) },
    { "--ideal", 0, set_flag, F(ideal) },
    { "--pantographs", 1, set_panto, F(n_panto) },
    { "--quiet", 0, set_flag, F(quiet) },
    { "--no-plots", 0, clear_flag, F(plots) },
    { "--count", 1, set_count, F(count) },
    { "--span", 1, set_count, F(span) },
    { "--force", 1, set_positive, F(force_N) },
    { "--wire", 1, set_text, F(wire) },
};
#undef F
#define N_OPTS ((int)(sizeof OPTS / sizeof OPTS[0]))

/* the row of option o for command cmd (NULL: cmd does not take it) */
static const opt_def *accepted(const ole_cli_cmd *cmd, const char *o)
{
    int takes = ole_cli_takes(cmd->name, o);
    for (int j = 0; takes >= 0 && j < N_OPTS; j++)
        if (!strcmp(OPTS[j].name, o) && OPTS[j].takes == takes) return &OPTS[j];
    return NULL;
}

int ole_cli_bad_option(const char *cmd, const char *o)
{
    if (ole_cli_option_of_any(o)) fprintf(stderr, "olesim: %s: option '%s' does not apply to %s (olesim %s --help lists its options)\n", cmd, o, cmd, cmd);
    else fprintf(stderr, "olesim: %s: unknown option '%s' (olesim %s --help lists its options)\n", cmd, o, cmd);
    return OLE_EINPUT;
}

static void defaults(ole_cli_opts *a)
{
    memset(a, 0, sizeof *a);
    a->speed_kmh = NAN;
    a->integrator = -1;
    a->plots = 1;
    a->force_N = 100;
    a->span = -1;
    a->rtol = a->atol_m = NAN;
    a->static_step_m = NAN;
    a->modes_cache_max_bytes = NAN;
}

int ole_cli_args(int argc, char **argv, int first, ole_cli_opts *a, const ole_cli_cmd *cmd)
{
    defaults(a);
    for (int i = first; i < argc; i++) {
        const char *o = argv[i];
        if (o[0] == '-' && o[1]) {
            const opt_def *d = accepted(cmd, o);
            if (!d) return ole_cli_bad_option(cmd->name, o), 0;
            if (d->takes && !ole_cli_need(i, argc, argv)) return 0;
            if (!d->read(a, o, d->takes ? argv[++i] : NULL, d->field)) return 0;
        } else if (cmd->want_model && !a->model) {
            a->model = o;
        } else if (!cmd->want_model && a->n_cases < 64) {
            a->cases[a->n_cases++] = o;
        } else {
            return ole_cli_usage("unexpected argument '%s'", o), 0;
        }
    }
    if (cmd->want_model && !a->model) return ole_cli_usage("%s", "a MODEL file is needed"), 0;
    return 1;
}
