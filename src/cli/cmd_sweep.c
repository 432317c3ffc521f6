/* cmd_sweep.c: `olesim sweep`, a parameter study.  The cases are a grid of --vary
 * values (KEY=FROM:TO:STEP or KEY=v1,v2,...; several --vary make a grid, the
 * first varying slowest) and/or the rows of a --cases CSV (a header of keys).
 * Each case is one `olesim run MODEL --set KEY=VALUE... --out DIR/case-NNNN
 * --quiet --no-plots` process (fork + exec of /proc/self/exe), at most -j at a
 * time (default: the CPUs online); every option of run but --out, --json, --quiet
 * and --no-plots (--set, --integrator, --speed, ...) passes through to every case,
 * before the case's own --set.  Default DIR: out/sweep-<model>.  A case folder holds the run's output plus
 *   command.sh   the case as one self-contained shell command (--list prints it)
 *   stderr.txt   what the run printed on stderr (the error of a failed case)
 *   exit_code    the run's exit status (128 + signal when killed)
 * and DIR holds cases.csv (the case table) and results.csv (one row per case:
 * case, the varied inputs, status ok / failed / pending, speed_kmh, the EN 50318
 * statistics of pantograph 0 (mean_N ... loss_pct) and uplift_max_mm, those of
 * pantograph p > 0 as p<p>_mean_N ..., the event counts of the whole run
 * (contact_loss_events, dropper_slack_events), the wear-and-fatigue headline numbers
 * (dropper_force_max_N ... contact_loss_total_s, empty where null), wall_s (summary.json's; for a
 * failed case the process's), and the error of a failed case), written
 * under a temporary name and renamed after every case, so an interrupted sweep
 * leaves a valid file.  A rerun skips the cases whose folder holds a complete
 * summary.json made by the same command (resume); --collect DIR only gathers
 * the folders into results.csv (for cases run elsewhere from --list).
 * A command-line module like main.c: it prints to the terminal. */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include "olesim.h"
#include "cli/cli.h"
#include "cli/sweep.h"
#include "cli/samples.h"
#include "base/wallclock.h"

/* ---------------------------------------------------------------- options */
static int usage(const char *msg, const char *arg)
{
    fprintf(stderr, "olesim: sweep: ");
    fprintf(stderr, msg, arg);
    fprintf(stderr, "\n(olesim --help for usage)\n");
    return OLE_EINPUT;
}

static int parse_opts(int argc, char **argv, sw_opts *o)
{
    long nproc = sysconf(_SC_NPROCESSORS_ONLN);
    o->seed = 1;
    o->jobs = nproc > 0 ? (int)(nproc < SW_MAX_JOBS ? nproc : SW_MAX_JOBS) : 1;
    for (int i = 2; i < argc; i++) {
        const char *a = argv[i];
        int so = sw_scheduler_opt(argc, argv, &i, o);
        if (so < 0) return OLE_EINPUT;
        if (so) continue;
        int own = !strcmp(a, "--vary") || !strcmp(a, "--cases") || !strcmp(a, "-j") || !strcmp(a, "--jobs") ||
                  !strcmp(a, "--out") || !strcmp(a, "--collect") || !strcmp(a, "--samples") || !strcmp(a, "--seed");
        /* every other option of run but its outputs' (sweep sets those) goes to every case's run */
        static const char *const kept[] = { "--out", "--json", "--no-plots", "--summary-only", NULL };
        int run = own ? -1 : ole_cli_run_passes(a, kept);
        int takes = own || run == 1;
        if (takes && i + 1 >= argc) return usage("%s needs a value", a);
        if (!strcmp(a, "--vary")) sw_sv_push(&o->vary, argv[++i]);
        else if (!strcmp(a, "--cases")) o->cases_csv = argv[++i];
        else if (!strcmp(a, "--out")) o->out = argv[++i];
        else if (!strcmp(a, "--collect")) o->collect = argv[++i];
        else if (!strcmp(a, "-j") || !strcmp(a, "--jobs")) {
            double v;
            if (sw_parse_number(argv[++i], &v) || v < 1 || v > SW_MAX_JOBS || v != floor(v))
                return usage("-j must be a whole number from 1 to 256, got '%s'", argv[i]);
            o->jobs = (int)v;
        } else if (!strcmp(a, "--samples") || !strcmp(a, "--seed")) {
            double v, hi = !strcmp(a, "--seed") ? 9007199254740992.0 - SW_MAX_CASES : SW_MAX_CASES - 1;
            if (sw_parse_number(argv[++i], &v) || v < (a[2] == 's' && a[3] == 'a') || v > hi || v != floor(v))
                return usage("%s must be a whole number (samples >= 1, a seed >= 0), got '%s'", argv[i]);
            if (!strcmp(a, "--seed")) o->seed = (long long)v; else o->samples = (int)v;
        } else if (!strcmp(a, "--full-outputs")) o->full_outputs = 1;
        else if (!strcmp(a, "--no-plots")) o->no_plots = 1;
        else if (run == 0) sw_sv_push(&o->pass, a);   /* a flag of run */
        else if (run == 1) { sw_sv_push(&o->pass, a); sw_sv_push(&o->pass, argv[++i]); }
        else if (a[0] == '-' && a[1]) return ole_cli_bad_option("sweep", a);
        else if (!o->model) o->model = a;
        else return usage("unexpected argument '%s'", a);
    }
    if (sw_scheduler_check(o)) return OLE_EINPUT;
    if ((o->seed != 1 || o->full_outputs) && !o->samples) return usage("%s", "--seed and --full-outputs are for --samples");
    o->summary_only = o->samples > 0 && !o->full_outputs;
    if (o->collect) {
        if (o->model || o->vary.n || o->cases_csv || o->list || o->slurm || o->samples)
            return usage("%s", "--collect DIR takes no model, --vary, --cases, --list, --slurm or --samples");
        return 0;
    }
    if (!o->model) return usage("%s", "a MODEL file is needed");
    if (!o->vary.n && !o->cases_csv) return usage("%s", "nothing to vary: give --vary KEY=... or --cases FILE.csv");
    if (!o->out) {
        const char *b = strrchr(o->model, '/');
        b = b ? b + 1 : o->model;
        const char *dot = strrchr(b, '.');
        snprintf(o->outbuf, sizeof o->outbuf, "out/sweep-%.*s", dot && dot > b ? (int)(dot - b) : (int)strlen(b), b);
        o->out = o->outbuf;
    }
    ssize_t n = readlink("/proc/self/exe", o->exe, sizeof o->exe - 1);
    if (n <= 0) { fprintf(stderr, "olesim: sweep: cannot read /proc/self/exe: %s\n", strerror(errno)); return OLE_EIO; }
    o->exe[n] = 0;
    if (!getcwd(o->cwd, sizeof o->cwd)) { fprintf(stderr, "olesim: sweep: getcwd: %s\n", strerror(errno)); return OLE_EIO; }
    return 0;
}

/* ---------------------------------------------------------------- running */
static int write_results(const sw_opts *o, const sw_plan *P, const sw_row *rows)
{
    return o->write_results ? o->write_results(o, P, rows) : sw_write_results(o->out, P, rows);
}

static volatile sig_atomic_t g_stop;
static void on_signal(int sig) { g_stop = sig; }

typedef struct { pid_t pid; int c; double t0; } job_t;

static pid_t launch(const sw_opts *o, const sw_plan *P, int c, char *err, size_t errlen)
{
    char dir[4200], path[4300];
    sw_strv args = { 0 };
    sw_case_dir(o->out, P, c, dir, sizeof dir);
    sw_sv_push(&args, o->exe);
    sw_case_args(o, P, c, &args);
    snprintf(path, sizeof path, "%s/stderr.txt", dir);
    int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0666);
    if (fd < 0) { snprintf(err, errlen, "%.300s: %s", path, strerror(errno)); sw_sv_free(&args); return -1; }
    fflush(NULL);
    pid_t pid = fork();
    if (pid == 0) {
        int nul = open("/dev/null", O_RDWR);
        if (nul >= 0) { dup2(nul, 0); dup2(nul, 1); }
        dup2(fd, 2);
        signal(SIGINT, SIG_DFL);
        signal(SIGTERM, SIG_DFL);
        /* a case runs on one core: without this, OpenBLAS starts a worker per core when the case loads
         * it, and the idle workers spin (sched_yield) on the cores the other cases run on */
        setenv("OPENBLAS_NUM_THREADS", "1", 0);
        execv("/proc/self/exe", args.v);
        fprintf(stderr, "olesim: sweep: cannot run %s: %s\n", o->exe, strerror(errno));
        _exit(127);
    }
    close(fd);
    if (pid < 0) snprintf(err, errlen, "fork: %s", strerror(errno));
    sw_sv_free(&args);
    return pid;
}

static void fmt_time(double s, char *b, size_t n)
{
    long t = (long)(s + 0.5);
    if (t >= 3600) snprintf(b, n, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
    else snprintf(b, n, "%ld:%02ld", t / 60, t % 60);
}

static void progress(int done, int total, int failed, double t0, int ran, int to_run)
{
    char el[32], left[32] = "?";
    double e = ole_now_s() - t0;
    fmt_time(e, el, sizeof el);
    if (ran > 0) fmt_time(e * (to_run - ran) / ran, left, sizeof left);
    int w = 30, bar = total ? (int)((double)done / total * w) : w;
    fprintf(stderr, "\r  sweep [%.*s%*s] %d/%d cases%s%.0d%s, %s elapsed, %s left ", bar,
            "##############################", w - bar, "", done, total, failed ? " (" : "", failed,
            failed ? " failed)" : "", el, left);
    fflush(stderr);
}

int sw_run_cases(const sw_opts *o, sw_plan *P)
{
    char dir[4200], path[4300], err[OLE_ERRLEN];
    int rc = OLE_OK, n = P->n_cases;
    if (ole_mkdir_p(o->out)) { fprintf(stderr, "olesim: sweep: %s: cannot create: %s\n", o->out, strerror(errno)); return OLE_EIO; }
    if ((rc = sw_write_cases(o->out, P))) return rc;
    sw_row *rows = calloc((size_t)n, sizeof *rows);
    char **cmds = calloc((size_t)n, sizeof *cmds);
    int *todo = calloc((size_t)n, sizeof *todo), n_todo = 0, resumed = 0;
    if (!rows || !cmds || !todo) { fprintf(stderr, "olesim: sweep: out of memory\n"); return OLE_ENUM; }
    for (int c = 0; c < n; c++) {      /* resume: same command and a complete summary */
        sw_case_dir(o->out, P, c, dir, sizeof dir);
        cmds[c] = sw_case_command(o, P, c);
        snprintf(path, sizeof path, "%s/command.sh", dir);
        char *old = sw_read_file(path, 1 << 20);
        int same = old && !strncmp(old, cmds[c], strlen(cmds[c])) && !strcmp(old + strlen(cmds[c]), "\n");
        free(old);
        rows[c].wall_s = NAN;
        if (same && !sw_summary_load(dir, &rows[c].sum)) { rows[c].status = SW_OK; resumed++; continue; }
        todo[n_todo++] = c;
    }
    if (o->list || o->slurm) {         /* the cases not done yet, one command a line; folders made ready */
        char **pend = calloc((size_t)n_todo + 1, sizeof *pend);
        for (int i = 0; pend && i < n_todo && !rc; i++) {
            int c = todo[i];
            sw_case_dir(o->out, P, c, dir, sizeof dir);
            snprintf(path, sizeof path, "%s/command.sh", dir);
            sw_buf b = { 0 };
            sw_b_str(&b, cmds[c]);
            sw_b_str(&b, "\n");
            if (ole_mkdir_p(dir) || sw_write_file(path, b.s)) {
                fprintf(stderr, "olesim: %s: %s: %s\n", o->cmd, path, strerror(errno));
                rc = OLE_EIO;
            } else if (o->slurm) pend[i] = cmds[c];
            else printf("%s\n", cmds[c]);
            free(b.s);
        }
        if (!pend) rc = OLE_ENUM;
        if (!rc && o->slurm) rc = sw_write_slurm(o, pend, n_todo, o->mem_mb > 0 ? o->mem_mb : sw_case_memory_mb(o));
        free(pend);
        if (!rc && !o->quiet && o->slurm)
            fprintf(stderr, "%s: %d commands in %s/commands.txt (%d of %d cases already done); submit them with: "
                    "sbatch %s/slurm.sh; when they are done: olesim %s --collect %s\n", o->cmd, n_todo, o->out, resumed, n,
                    o->out, o->cmd, o->out);
        else if (!rc && !o->quiet)
            fprintf(stderr, "%s: %d commands listed (%d of %d cases already done); after running them: "
                    "olesim %s --collect %s\n", o->cmd, n_todo, resumed, n, o->cmd, o->out);
        goto done;
    }
    struct sigaction sa, old_int, old_term;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;       /* no SA_RESTART: waitpid returns on a signal */
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
    g_stop = 0;
    int tty = isatty(2) && !o->quiet, jobs = o->jobs < n_todo ? o->jobs : n_todo, running = 0, next = 0, ran = 0;
    job_t job[SW_MAX_JOBS];
    double t0 = ole_now_s();
    if (!o->quiet && resumed) fprintf(stderr, "%s: resuming: %d of %d cases already done\n", o->cmd, resumed, n);
    if ((rc = write_results(o, P, rows))) goto restore;
    if (tty) progress(resumed, n, 0, t0, 0, n_todo);
    int killed = 0;
    while (next < n_todo || running) {
        if (g_stop && !killed) {       /* interrupted: stop the running cases (they stay pending) */
            for (int k = 0; k < running; k++) kill(job[k].pid, SIGTERM);
            killed = 1;
        }
        while (!g_stop && running < jobs && next < n_todo) {
            int c = todo[next++];
            sw_case_dir(o->out, P, c, dir, sizeof dir);
            char f1[4300], f2[4300];
            snprintf(f1, sizeof f1, "%s/summary.json", dir);
            snprintf(f2, sizeof f2, "%s/exit_code", dir);
            snprintf(path, sizeof path, "%s/command.sh", dir);
            sw_buf b = { 0 };
            sw_b_str(&b, cmds[c]);
            sw_b_str(&b, "\n");
            int bad = ole_mkdir_p(dir) || (remove(f1) && errno != ENOENT) || (remove(f2) && errno != ENOENT) ||
                      sw_write_file(path, b.s);
            free(b.s);
            pid_t pid = bad ? -1 : launch(o, P, c, err, sizeof err);
            if (bad) snprintf(err, sizeof err, "%.300s: %s", dir, strerror(errno));
            if (pid < 0) {
                fprintf(stderr, "%solesim: sweep: case %d: %s\n", tty ? "\n" : "", P->num[c], err);
                rc = OLE_EIO;
                g_stop = -1;
                break;
            }
            job[running++] = (job_t){ pid, c, ole_now_s() };
        }
        if (!running) break;
        int st;
        pid_t pid = waitpid(-1, &st, 0);
        if (pid < 0) {
            if (errno != EINTR) break;
            continue;
        }
        int k = 0;
        while (k < running && job[k].pid != pid) k++;
        if (k == running) continue;
        job_t J = job[k];
        job[k] = job[--running];
        if (g_stop) continue;        /* stopped by us: no exit code, the case stays pending */
        int code = WIFEXITED(st) ? WEXITSTATUS(st) : WIFSIGNALED(st) ? 128 + WTERMSIG(st) : 255;
        sw_case_dir(o->out, P, J.c, dir, sizeof dir);
        snprintf(path, sizeof path, "%s/exit_code", dir);
        char cs[16];
        snprintf(cs, sizeof cs, "%d\n", code);
        if (sw_write_file(path, cs)) fprintf(stderr, "olesim: sweep: %s: %s\n", path, strerror(errno));
        sw_row_collect(dir, &rows[J.c]);
        if (rows[J.c].status == SW_PENDING) { rows[J.c].status = SW_FAILED; sw_failure_text(dir, code, rows[J.c].err); }
        if (rows[J.c].status == SW_FAILED) rows[J.c].wall_s = ole_now_s() - J.t0;
        ran++;
        int wrc = write_results(o, P, rows);
        if (wrc) rc = wrc;
        int ok = sw_counts(rows, n, SW_OK), bad = sw_counts(rows, n, SW_FAILED);
        if (tty) progress(ok + bad, n, bad, t0, ran, n_todo);
        else if (!o->quiet) {
            sw_buf b = { 0 };
            sw_b_add(&b, "", 0);
            for (int q = 0; q < P->n_keys; q++) {
                sw_b_str(&b, q ? " " : "");
                sw_b_str(&b, P->keys[q]);
                sw_b_str(&b, "=");
                sw_b_str(&b, sw_pval(P, J.c, q));
            }
            char what[64];
            if (P->ideal && P->ideal[J.c] && P->prefix) snprintf(what, sizeof what, "the ideal line");
            else snprintf(what, sizeof what, "%s %d/%d", P->prefix ? P->prefix : "case", P->num[J.c], n);
            fprintf(stderr, "%s: %s %s (%.1f s)%s%s%s%s\n", o->cmd, what,
                    rows[J.c].status == SW_OK ? "ok" : "FAILED", ole_now_s() - J.t0, b.n ? ": " : "", b.s,
                    rows[J.c].status == SW_OK ? "" : ": ", rows[J.c].status == SW_OK ? "" : rows[J.c].err);
            free(b.s);
        }
    }
    if (tty) fputc('\n', stderr);
    {
        int ok = sw_counts(rows, n, SW_OK), bad = sw_counts(rows, n, SW_FAILED);
        if (g_stop > 0) {
            fprintf(stderr, "sweep: interrupted: %d of %d cases done (%d failed); rerun the same command to resume\n",
                    ok + bad, n, bad);
            rc = 128 + (int)g_stop;
        } else if (!rc) {
            if (!o->quiet)
                fprintf(stderr, "%s: %d cases: %d ok, %d failed, %d resumed; %.1f s; results in %s/results.csv\n", o->cmd, n,
                        ok, bad, resumed, ole_now_s() - t0, o->out);
            rc = bad ? OLE_EVALID : OLE_OK;
            if (o->finish) { int frc = o->finish(o, P, rows); if (frc) rc = frc; }
        }
    }
restore:
    sigaction(SIGINT, &old_int, NULL);
    sigaction(SIGTERM, &old_term, NULL);
done:
    for (int c = 0; c < n; c++) { sw_flat_free(&rows[c].sum); free(cmds[c]); }
    free(rows);
    free(cmds);
    free(todo);
    return rc;
}

/* the model with the fixed overrides and the first case's must load: typos stop the sweep at once */
static int precheck(const sw_opts *o, const sw_plan *P)
{
    sw_strv sets = { 0 };
    char err[OLE_ERRLEN], kv[8192];
    ole_desc d;
    for (int i = 0; i + 1 < o->pass.n; i += 2)
        if (!strcmp(o->pass.v[i], "--set")) sw_sv_push(&sets, o->pass.v[i + 1]);
    int n_fixed = sets.n;
    for (int k = 0; k < P->n_keys; k++) {
        snprintf(kv, sizeof kv, "%s=%s", P->keys[k], sw_pval(P, 0, k));
        sw_sv_push(&sets, kv);
    }
    int rc = ole_desc_load(o->model, (const char *const *)sets.v, n_fixed, &d, err, sizeof err);
    if (!rc) {
        ole_desc_free(&d);
        rc = ole_desc_load(o->model, (const char *const *)sets.v, sets.n, &d, err, sizeof err);
        if (!rc) ole_desc_free(&d);
        else if (!strstr(err, "unknown key") && !strstr(err, "--set KEY=VALUE")) rc = 0;   /* a bad case: recorded */
    }
    if (rc) fprintf(stderr, "olesim: sweep: %s\n", err);
    sw_sv_free(&sets);
    return rc ? OLE_EINPUT : OLE_OK;
}

static int sw_build_plan(const sw_opts *o, sw_plan *P)
{
    if (o->cases_csv) { if (sw_plan_from_csv(P, o->cases_csv)) return OLE_EINPUT; }
    else { P->n_cases = 1; P->num = sw_xrealloc(NULL, sizeof *P->num); P->num[0] = 1; }
    for (int i = 0; i < o->vary.n; i++) {
        char *key = NULL;
        sw_strv vals = { 0 };
        int bad = sw_parse_vary(o->vary.v[i], &key, &vals) || sw_plan_multiply(P, key, &vals);
        free(key);
        sw_sv_free(&vals);
        if (bad) return OLE_EINPUT;
    }
    if (!o->samples) return OLE_OK;
    sw_strv seeds = { 0 };
    int rc = sw_seed_keys(o, &seeds);
    if (!rc && sw_plan_samples(P, &seeds, o->samples, o->seed)) rc = OLE_EINPUT;
    sw_sv_free(&seeds);
    return rc;
}

int ole_cmd_sweep(int argc, char **argv)
{
    sw_opts o;
    sw_plan P = { 0 };
    memset(&o, 0, sizeof o);
    o.cmd = "sweep";
    o.finish = sw_finish_samples;
    int rc = parse_opts(argc, argv, &o);
    if (!rc && o.collect) rc = sw_cmd_collect(&o);
    else if (!rc && !(rc = sw_build_plan(&o, &P)) && !(rc = precheck(&o, &P))) rc = sw_run_cases(&o, &P);
    sw_plan_free(&P);
    sw_sv_free(&o.vary);
    sw_sv_free(&o.pass);
    return rc;
}
