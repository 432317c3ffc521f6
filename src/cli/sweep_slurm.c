/* sweep_slurm.c: a sweep's or a Monte Carlo's cases for a Slurm cluster (--slurm): DIR/commands.txt
 * (the cases not done yet, one self-contained shell command a line, as --list prints them) and
 * DIR/slurm.sh, an sbatch array job in which task i runs line i (and i + T, i + 2T, ... when there
 * are more commands than the T <= 1000 tasks of the array), one CPU and the case's memory each.
 * The memory per case is the model's own estimate (ole_memory_estimate) with a margin for the
 * process.  A command-line module: it prints its own messages. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "olesim.h"
#include "cli/cli_files.h"
#include "cli/sweep.h"

#define SLURM_MAX_TASKS 1000   /* Slurm's default MaxArraySize is 1001 (indices 0..1000) */

int sw_scheduler_opt(int argc, char **argv, int *i, sw_opts *o)
{
    const char *a = argv[*i];
    int takes = !strcmp(a, "--partition") || !strcmp(a, "--time") || !strcmp(a, "--mem");
    if (takes && *i + 1 >= argc) { fprintf(stderr, "olesim: %s: %s needs a value\n", o->cmd, a); return -1; }
    if (!strcmp(a, "--list")) o->list = 1;
    else if (!strcmp(a, "--slurm")) o->slurm = 1;
    else if (!strcmp(a, "--quiet")) o->quiet = 1;
    else if (!strcmp(a, "--partition")) o->partition = argv[++*i];
    else if (!strcmp(a, "--time")) o->slurm_time = argv[++*i];
    else if (!strcmp(a, "--mem")) {
        double v;
        if (sw_parse_number(argv[++*i], &v) || !(v >= 1)) {
            fprintf(stderr, "olesim: %s: --mem: megabytes per case, >= 1, got '%s'\n", o->cmd, argv[*i]);
            return -1;
        }
        o->mem_mb = ceil(v);
    } else return 0;
    return 1;
}

int sw_scheduler_check(const sw_opts *o)
{
    const char *msg = (o->partition || o->slurm_time || o->mem_mb > 0) && !o->slurm ? "--partition, --time and --mem are for --slurm"
                    : o->list && o->slurm ? "--list and --slurm: give one" : NULL;
    if (msg) fprintf(stderr, "olesim: %s: %s\n(olesim %s --help for usage)\n", o->cmd, msg, o->cmd);
    return msg != NULL;
}

double sw_case_memory_mb(const sw_opts *o)
{
    sw_strv sets = { 0 };
    char err[OLE_ERRLEN];
    double speed = NAN, mb = 256;
    for (int i = 0; i + 1 < o->pass.n; i++) {
        if (!strcmp(o->pass.v[i], "--set")) sw_sv_push(&sets, o->pass.v[i + 1]);
        if (!strcmp(o->pass.v[i], "--speed")) speed = atof(o->pass.v[i + 1]);
    }
    ole_desc d;
    if (!ole_desc_load(o->model, (const char *const *)sets.v, sets.n, &d, err, sizeof err)) {
        if (isnan(speed)) speed = d.speed_kmh;
        mb = ceil(1.25 * ole_memory_estimate(&d, speed) / 1048576.0) + 64;   /* + the program and its libraries */
        ole_desc_free(&d);
    }
    sw_sv_free(&sets);
    return mb < 128 ? 128 : mb;
}

/* DIR as an absolute path (the job runs wherever Slurm starts it) */
static void abs_dir(const sw_opts *o, char *buf, size_t n)
{
    if (o->out[0] == '/') snprintf(buf, n, "%s", o->out);
    else snprintf(buf, n, "%s/%s", o->cwd, o->out);
}

int sw_write_slurm(const sw_opts *o, char *const *cmds, int n, double mem_mb)
{
    char dir[8300], path[8400], tmp[8500];
    abs_dir(o, dir, sizeof dir);
    snprintf(path, sizeof path, "%s/commands.txt", o->out);
    FILE *f = ole_cli_open_tmp("slurm: ", path, tmp, sizeof tmp);
    if (!f) return OLE_EIO;
    for (int i = 0; i < n; i++) fprintf(f, "%s\n", cmds[i]);
    int rc = ole_cli_commit_tmp("slurm: ", f, tmp, path);
    if (rc) return rc;
    snprintf(path, sizeof path, "%s/slurm.sh", o->out);
    if (!(f = ole_cli_open_tmp("slurm: ", path, tmp, sizeof tmp))) return OLE_EIO;
    int tasks = n < SLURM_MAX_TASKS ? n : SLURM_MAX_TASKS;
    sw_buf q = { 0 };
    sw_b_add(&q, "", 0);
    sw_sh_word(&q, dir);
    fprintf(f, "#!/bin/bash\n"
               "# olesim %s: %d case%s of %s, a Slurm array job (sbatch this file; then olesim %s --collect %s).\n"
               "# Array task i runs line i of commands.txt (and i + %d, i + %d, ... beyond %d commands); each line is\n"
               "# one `olesim run` into its own case folder and records its stderr and exit code there.\n",
            o->cmd, n, n == 1 ? "" : "s", o->model, o->cmd, dir, tasks, 2 * tasks, tasks);
    fprintf(f, "#SBATCH --job-name=olesim-%s\n#SBATCH --array=1-%d\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n"
               "#SBATCH --mem=%.0fM\n", o->cmd, tasks > 0 ? tasks : 1, mem_mb);
    if (o->slurm_time) fprintf(f, "#SBATCH --time=%s\n", o->slurm_time);
    if (o->partition) fprintf(f, "#SBATCH --partition=%s\n", o->partition);
    fprintf(f, "#SBATCH --output=%s/slurm-%%A_%%a.out\n", dir);
    fprintf(f, "set -u\nexport OPENBLAS_NUM_THREADS=1\ncmds=%s/commands.txt\nn=%d\ni=${SLURM_ARRAY_TASK_ID:?run by sbatch}\n"
               "rc=0\nwhile [ \"$i\" -le \"$n\" ]; do\n    sed -n \"${i}p\" \"$cmds\" | bash || rc=1\n    i=$((i + %d))\ndone\n"
               "exit $rc\n", q.s, n, tasks > 0 ? tasks : 1);
    free(q.s);
    rc = ole_cli_commit_tmp("slurm: ", f, tmp, path);
    if (rc) return rc;
    if (chmod(path, 0755)) fprintf(stderr, "olesim: slurm: %s: chmod: %s\n", path, strerror(errno));
    return OLE_OK;
}
