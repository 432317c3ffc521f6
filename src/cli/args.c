/* args.c: the command line's options, one parser for every command: each option checked
 * (a value, a number, its range) into args_t; a bad one is a usage error (exit 2). */
#include <ctype.h>
#include <errno.h>
#include <math.h>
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

int ole_cli_args(int argc, char **argv, int first, ole_cli_opts *a, int want_model)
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
            if (!ole_cli_need(i, argc, argv)) return 0;
            if (a->n_sets == OLE_CLI_MAX_SETS) return ole_cli_usage("too many --set (max %s)", "256"), 0;
            a->sets[a->n_sets++] = argv[++i];
        } else if (!strcmp(o, "--speed")) {
            if (!ole_cli_need(i, argc, argv) || !ole_cli_num(o, argv[++i], &a->speed_kmh)) return 0;
            if (!(a->speed_kmh > 0)) return ole_cli_usage("--speed must be > 0 km/h, got %s", argv[i]), 0;
        } else if (!strcmp(o, "--integrator")) {
            if (!ole_cli_need(i, argc, argv)) return 0;
            const char *s = argv[++i];
            if (!strcmp(s, "ida")) a->integrator = OLE_INT_IDA;
            else if (!strcmp(s, "newmark")) a->integrator = OLE_INT_NEWMARK;
            else if (!strcmp(s, "cvode")) a->integrator = OLE_INT_CVODE;
            else return ole_cli_usage("--integrator: unknown '%s' (ida, newmark, cvode)", s), 0;
        } else if (!strcmp(o, "--reduction")) {
            if (!ole_cli_need(i, argc, argv)) return 0;
            const char *s = argv[++i];
            if (!strcmp(s, "none")) a->reduction = OLE_RED_NONE;
            else if (!strcmp(s, "modal")) a->reduction = OLE_RED_MODAL;
            else return ole_cli_usage("--reduction: unknown '%s' (none, modal)", s), 0;
        } else if (!strcmp(o, "--modes")) {
            if (!ole_cli_need(i, argc, argv) || !ole_cli_num(o, argv[++i], &v)) return 0;
            if (v < 1 || v > 1000000 || v != floor(v)) return ole_cli_usage("%s must be a whole number >= 1", o), 0;
            a->n_modes = (int)v;
        } else if (!strcmp(o, "--no-static-correction")) a->no_static = 1;
        else if (!strcmp(o, "--allow-short-window")) a->short_window = 1;
        else if (!strcmp(o, "--no-modes-cache")) a->no_modes_cache = 1;
        else if (!strcmp(o, "--modes-cache")) {
            if (!ole_cli_need(i, argc, argv)) return 0;
            a->modes_cache = argv[++i];
            if (!a->modes_cache[0]) return ole_cli_usage("%s needs a directory", o), 0;
        }
        else if (!strcmp(o, "--static-correction")) {
            if (!ole_cli_need(i, argc, argv) || !ole_cli_num(o, argv[++i], &v)) return 0;
            if (v < 0) return ole_cli_usage("%s: a step in metres >= 0 (0: droppers only)", o), 0;
            a->static_step_m = v;
        } else if (!strcmp(o, "--wire")) {
            if (!ole_cli_need(i, argc, argv)) return 0;
            a->wire = argv[++i];
        } else if (!strcmp(o, "--out") || !strcmp(o, "--csv")) {
            if (!ole_cli_need(i, argc, argv)) return 0;
            *(!strcmp(o, "--out") ? &a->out : &a->csv) = argv[++i];
        } else if (!strcmp(o, "--json")) {
            if (want_model) a->json = 1;
            else { if (!ole_cli_need(i, argc, argv)) return 0; a->json_file = argv[++i]; }
        } else if (!strcmp(o, "--snapshot")) {
            if (!ole_cli_need(i, argc, argv)) return 0;
            char list[4096], *save = NULL;
            snprintf(list, sizeof list, "%s", argv[++i]);
            for (char *tok = strtok_r(list, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
                if (a->n_snapshots == OLE_MAX_SNAP) return ole_cli_usage("--snapshot: at most %s positions", "16"), 0;
                if (!ole_cli_num(o, tok, &a->snapshot_x_m[a->n_snapshots])) return 0;
                a->n_snapshots++;
            }
            if (!a->n_snapshots) return ole_cli_usage("%s needs positions X[,X...] (m)", o), 0;
        } else if (!strcmp(o, "--quiet")) a->quiet = 1;
        else if (!strcmp(o, "--no-plots")) a->plots = 0;
        else if (!strcmp(o, "--all-forces")) a->forces_all = 1;
        else if (!strcmp(o, "--pantographs")) {
            if (!ole_cli_need(i, argc, argv) || !ole_cli_num(o, argv[++i], &v)) return 0;
            if (v < 1 || v > OLE_MAX_PANTO || v != floor(v)) return ole_cli_usage("%s must be a whole number from 1 to 8", o), 0;
            a->n_panto = (int)v;
        }
        else if (!strcmp(o, "--count") || !strcmp(o, "--span")) {
            if (!ole_cli_need(i, argc, argv) || !ole_cli_num(o, argv[++i], &v)) return 0;
            if (v < 1 || v > 100000 || v != floor(v)) return ole_cli_usage("%s must be a whole number >= 1", o), 0;
            *(!strcmp(o, "--count") ? &a->count : &a->span) = (int)v;
        } else if (!strcmp(o, "--fmax") || !strcmp(o, "--force") || !strcmp(o, "--rtol") || !strcmp(o, "--atol")) {
            if (!ole_cli_need(i, argc, argv) || !ole_cli_num(o, argv[++i], &v)) return 0;
            if (!(v > 0)) return ole_cli_usage("%s must be > 0", o), 0;
            double *dst = !strcmp(o, "--fmax") ? &a->fmax_hz : !strcmp(o, "--force") ? &a->force_N
                        : !strcmp(o, "--rtol") ? &a->rtol : &a->atol_m;
            *dst = v;
        } else if (o[0] == '-' && o[1]) {
            return ole_cli_usage("unknown option '%s'", o), 0;
        } else if (want_model && !a->model) {
            a->model = o;
        } else if (!want_model && a->n_cases < 64) {
            a->cases[a->n_cases++] = o;
        } else {
            return ole_cli_usage("unexpected argument '%s'", o), 0;
        }
    }
    if (want_model && !a->model) return ole_cli_usage("%s", "a MODEL file is needed"), 0;
    return 1;
}
