/* cli.h: what the command line's files share (src/cli/): the options of every command
 * (args.c), a model loaded and compiled, a run simulated, written and plotted (runner.c),
 * the help (help.c) and each command's entry point (cmd_*.c).  Every function prints its own
 * message to stderr and returns an exit code (docs/commands.md). */
#ifndef OLE_CLI_H
#define OLE_CLI_H
#include <stdio.h>
#include "olesim.h"

#define OLE_CLI_MAX_SETS 256

typedef struct {
    const char *model;
    const char *sets[OLE_CLI_MAX_SETS];
    int n_sets;
    double speed_kmh;          /* NAN: the model's */
    int integrator;            /* -1: the model's */
    const char *out, *csv, *json_file;
    int quiet, json, plots, count, span;
    int forces_all;             /* --all-forces: line_forces.csv for every dropper and mast */
    const char *wire;           /* elasticity --wire NAME: that wire's (NULL: the contact wire's) */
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
    double modes_cache_max_bytes; /* --modes-cache-max SIZE (NAN: $OLESIM_MODES_CACHE_MAX, else the default) */
    int summary_only;           /* --summary-only: the run writes summary.json alone */
    int ideal;                  /* --ideal: the model without its random geometry and base excitation */
} ole_cli_opts;

/* a command (help.c): its help and the options it accepts ("--name" or "--name VALUE"), NULL-ended */
typedef struct {
    const char *name, *synopsis, *options;
    const char *const *accepts;
    int want_model;             /* 1: the first other argument is the MODEL; 0: they are cases (validate) */
} ole_cli_cmd;
const ole_cli_cmd *ole_cli_command(const char *name);
/* -1: command cmd does not accept option o; 0: it does, a flag; 1: it does, with a value */
int ole_cli_takes(const char *cmd, const char *o);
/* the same for run's option o passed on by sweep or montecarlo to every run they start, -1 for one of kept (a
 * NULL-ended list: the options they take for themselves or that do not apply to their runs) */
int ole_cli_run_passes(const char *o, const char *const *kept);
/* 1 when o is an option of any command */
int ole_cli_option_of_any(const char *o);

/* args.c: "olesim: MESSAGE" with arg put into fmt, and the pointer to --help; returns OLE_EINPUT */
int ole_cli_usage(const char *fmt, const char *arg);
/* 1 when option argv[i] has a value after it, else a usage error and 0 */
int ole_cli_need(int i, int argc, char **argv);
/* 1 and *v when s is a finite number, else a message naming the option and 0 */
int ole_cli_num(const char *opt, const char *s, double *v);
/* the options of command cmd from argv[first]: an option cmd does not accept is a usage error
 * naming it; 1 on success, 0 after a usage error */
int ole_cli_args(int argc, char **argv, int first, ole_cli_opts *a, const ole_cli_cmd *cmd);
/* "olesim: CMD: option 'O' does not apply to CMD" (an option of another command) or "unknown
 * option 'O'"; returns OLE_EINPUT */
int ole_cli_bad_option(const char *cmd, const char *o);

/* help.c */
void ole_cli_print_help(FILE *f);
int ole_cli_print_cmd_help(const char *name);   /* 0: no such command */

/* runner.c */
extern int ole_cli_panto_limit;                /* --pantographs N: the first N of the file's (0: all) */
extern int ole_cli_ideal;                      /* --ideal: the ideal line (ole_cli_make_ideal on every model loaded) */
/* the description without its random geometry and its pantographs' base excitation */
void ole_cli_make_ideal(ole_desc *d);
extern const char *ole_cli_load_context;       /* "CASE: " while a validation case loads its model */
int ole_cli_limit_pantographs(const char *path, int *n_panto);
/* load, override, validate, compile; the times of reading and of compiling (may be NULL) */
int ole_cli_load(const char *path, const char *const *sets, int n_sets, ole_desc *d, ole_model **m,
                 double *t_setup, double *t_static);
/* parse command cmd's arguments and compile its MODEL */
int ole_cli_open_model(int argc, char **argv, const char *cmd, ole_cli_opts *a, ole_desc *d, ole_model **m);
void ole_cli_close_model(ole_desc *d, ole_model *m);
/* a progress bar on stderr (callers give it only when stderr is a terminal) */
typedef struct { double t0, last; const char *label; int shown; } ole_cli_progress_t;
void ole_cli_progress(double frac, void *ctx);
void ole_cli_progress_end(ole_cli_progress_t *p);
/* the plots of a folder by DATADIR/scripts/SCRIPT; OLE_EIO when one is not written */
int ole_cli_plot(const char *dir, const char *script);
/* the run's options from the command line's, the run and its post-processing */
int ole_cli_simulate(const ole_model *m, const ole_cli_opts *a, double speed, const char *label,
                     ole_run_opts *o, ole_results *r);
/* the basis cache's folder when no --modes-cache is given: .modes beside the output folder */
const char *ole_cli_default_cache(const ole_cli_opts *a);
/* out/MODEL-SPEEDkmh */
void ole_cli_default_out(char *buf, size_t n, const ole_desc *d, double speed);
/* snapshots, the output folder, the plots */
int ole_cli_finish_run(const ole_model *m, const ole_cli_opts *a, const ole_run_opts *o, ole_results *r, const char *dir);
double ole_cli_wall_s(const ole_results *r);
const char *ole_cli_uplift_text(const ole_results *r);
void ole_cli_json_num(FILE *f, double v);

/* the commands: argv as main's, argv[1] the command; the exit code */
int ole_cmd_run(int argc, char **argv);
int ole_cmd_validate(int argc, char **argv);
int ole_cmd_static(int argc, char **argv);
int ole_cmd_info(int argc, char **argv);
int ole_cmd_check(int argc, char **argv);
int ole_cmd_modes(int argc, char **argv);
int ole_cmd_elasticity(int argc, char **argv);
int ole_cmd_sweep(int argc, char **argv);      /* cmd_sweep.c */
int ole_cmd_montecarlo(int argc, char **argv); /* cmd_montecarlo.c */
int ole_cmd_compare(int argc, char **argv);    /* cmd_compare.c */
int ole_cmd_rainflow(int argc, char **argv);   /* cmd_rainflow.c */

/* heap.c: the program's heap policy (freed memory kept, the heap on huge pages); main.c, first */
void ole_cli_heap_policy(void);
#endif
