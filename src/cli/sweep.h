/* sweep.h: what the files of `olesim sweep` share (cmd_sweep.c, sweep_plan.c, sweep_cases.c,
 * sweep_text.c): the plan of cases, the options, a case's row, and the text helpers.  Like every
 * command-line file they print their own messages to stderr. */
#ifndef OLE_SWEEP_H
#define OLE_SWEEP_H
#include <stdio.h>

#define SW_MAX_CASES 100000
#define SW_MAX_KEYS 64
#define SW_MAX_JOBS 256
#define SW_ERR_MAX 400

/* ---------------------------------------------------------------- text (sweep_text.c) */
typedef struct { char **v; int n, cap; } sw_strv;          /* a NULL-terminated list of strings */
typedef struct { char *s; size_t n, cap; } sw_buf;         /* a growing text buffer */
void *sw_xrealloc(void *p, size_t n);                      /* exits with OLE_ENUM when out of memory */
char *sw_xstrdup(const char *s);
void sw_sv_push(sw_strv *s, const char *x);
void sw_sv_free(sw_strv *s);
void sw_b_add(sw_buf *b, const char *x, size_t len);
void sw_b_str(sw_buf *b, const char *x);
/* the whole of a file (NUL-terminated), NULL if unreadable; at most max bytes */
char *sw_read_file(const char *path, size_t max);
int sw_write_file(const char *path, const char *text);
/* a word for the shell: bare when it is plainly safe, else single-quoted */
void sw_sh_word(sw_buf *b, const char *w);
/* a CSV field, quoted when it needs to be; a CSV line split into its fields (-1: malformed) */
void sw_csv_field(FILE *f, const char *s);
int sw_csv_split(const char *line, sw_strv *out);
/* a flat view of a JSON document: "pantographs[0].mean_N" -> "116.3" (null -> "") */
typedef struct { sw_strv path, val; } sw_flat;
int sw_flat_parse(const char *text, sw_flat *out);
const char *sw_flat_get(const sw_flat *f, const char *path);
void sw_flat_free(sw_flat *f);
/* DIR/summary.json when complete (it parses, and names a speed and pantograph 0's mean); -1 else */
int sw_summary_load(const char *dir, sw_flat *f);
int sw_n_pantographs(const sw_flat *f);

/* ---------------------------------------------------------------- the plan (sweep_plan.c) */
typedef struct {
    int n_keys;
    char *keys[SW_MAX_KEYS];
    int n_cases;
    char **vals;        /* n_cases x n_keys */
    int *num;           /* case number (folder PREFIX-NNNN) */
    const char *prefix; /* the case folders' prefix: "case" (NULL) or "sample" (montecarlo) */
    int n_seed_keys;    /* the last n_seed_keys keys are the random inputs' seeds (sweep --samples, montecarlo) */
    unsigned char *ideal;   /* n_cases or NULL: 1 = the ideal line (run --ideal, its seeds not set; folder "ideal"
                               in a montecarlo) */
} sw_plan;
int sw_plan_key(sw_plan *P, const char *key);
/* every case times every value of a new key (the new key varies fastest) */
int sw_plan_multiply(sw_plan *P, const char *key, const sw_strv *vals);
int sw_parse_number(const char *s, double *v);
/* KEY=FROM:TO:STEP or KEY=v1,v2,... */
int sw_parse_vary(const char *spec, char **key, sw_strv *vals);
int sw_plan_from_csv(sw_plan *P, const char *path);
/* the plan of an existing sweep folder: cases.csv, or else its case-NNNN folders */
int sw_plan_from_dir(sw_plan *P, const char *dir);
const char *sw_pval(const sw_plan *P, int c, int k);
void sw_plan_free(sw_plan *P);

/* ---------------------------------------------------------------- options (cmd_sweep.c) */
typedef struct sw_opts sw_opts;
typedef struct sw_row sw_row;
struct sw_opts {
    const char *model, *out, *cases_csv, *collect;
    char outbuf[4096];
    sw_strv vary;
    sw_strv pass;          /* options passed through to run */
    int jobs, list, quiet;
    char exe[4096], cwd[4096];
    const char *cmd;       /* "sweep" or "montecarlo": in messages */
    int samples;           /* sweep --samples N / montecarlo --samples N (0: none) */
    long long seed;        /* --seed S: sample i has seed S + i */
    int summary_only;      /* the cases run with --summary-only (samples, unless --full-outputs) */
    int slurm;             /* --slurm: write DIR/slurm.sh (and DIR/commands.txt) instead of running */
    const char *partition, *slurm_time;   /* --partition, --time */
    double mem_mb;         /* --mem MB (0: from the model's memory estimate) */
    const char *case_file; /* montecarlo --case CASE.yaml */
    int full_outputs, no_plots;   /* sweep --full-outputs, --no-plots */
    /* results.csv's writer (NULL: sw_write_results) and what is written at the end (NULL: nothing) */
    int (*write_results)(const sw_opts *o, const sw_plan *P, const sw_row *rows);
    int (*finish)(const sw_opts *o, const sw_plan *P, const sw_row *rows);
};

/* ---------------------------------------------------------------- cases (sweep_cases.c) */
enum { SW_PENDING, SW_OK, SW_FAILED };
struct sw_row {
    int status;
    sw_flat sum;        /* ok: the summary */
    double wall_s;      /* failed: the process wall time (NAN unknown) */
    char err[SW_ERR_MAX];
};
/* case c's folder: OUT/PREFIX-NNNN, or OUT/ideal for a montecarlo's ideal line */
void sw_case_dir(const char *out, const sw_plan *P, int c, char *buf, size_t n);
/* the run's arguments after the program name */
void sw_case_args(const sw_opts *o, const sw_plan *P, int c, sw_strv *args);
/* the case as one shell command: runs from the sweep's folder, records stderr and the exit status */
char *sw_case_command(const sw_opts *o, const sw_plan *P, int c);
/* the error of a failed case: its stderr lines (without the "olesim: " prefix), or the exit status */
void sw_failure_text(const char *dir, int code, char *err);
/* read a case folder: ok (complete summary), failed (an exit code, no summary) or pending */
void sw_row_collect(const char *dir, sw_row *r);
/* the statistics' columns of results.csv for np pantographs: their names and summary.json paths */
void sw_stat_columns(int np, sw_strv *names, sw_strv *paths);
/* the most pantographs of an ok row (at least 1) */
int sw_max_pantographs(const sw_plan *P, const sw_row *rows);
/* ",value" for each path of an ok row (empty where absent or null); "," each otherwise */
void sw_put_stats(FILE *f, const sw_row *r, const sw_strv *paths);
/* results.csv: case, varied keys, status, statistics, wall time, error; whole or not at all */
int sw_write_results(const char *out, const sw_plan *P, const sw_row *rows);
/* cases.csv: the case table (what --collect reads back) */
int sw_write_cases(const char *out, const sw_plan *P);
int sw_counts(const sw_row *rows, int n, int st);
/* --collect DIR */
int sw_cmd_collect(const sw_opts *o);
/* run (or --list, --slurm) the plan's cases not done yet (cmd_sweep.c) */
int sw_run_cases(const sw_opts *o, sw_plan *P);
/* --slurm: DIR/commands.txt (the commands of the cases not done, one a line) and DIR/slurm.sh, a Slurm array
 * job running them (sweep_slurm.c); mem_mb: memory per case */
int sw_write_slurm(const sw_opts *o, char *const *cmds, int n, double mem_mb);
/* the options both sweep and montecarlo take for their schedulers: --list, --slurm, --partition P,
 * --time T, --mem MB, --quiet (argv[*i]; *i moved past a value): 1 taken, 0 not one of them, -1 bad
 * (a message printed); and their consistency (1 and a message when they do not go together) */
int sw_scheduler_opt(int argc, char **argv, int *i, sw_opts *o);
int sw_scheduler_check(const sw_opts *o);
/* the model's memory estimate of one case (MB, with a margin for the process) */
double sw_case_memory_mb(const sw_opts *o);
#endif
