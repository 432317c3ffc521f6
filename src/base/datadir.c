/* datadir.c: where the shipped data lives (plot scripts, models, validation
 * cases), one resolver for every command.  In order: $OLESIM_DATADIR; the
 * checkout the running program was built in (<exe dir>/../scripts/plot-run.sh,
 * so a build never picks up an older install); <exe dir>/../share/olesim (an
 * install, also a relocated one); the build-time OLESIM_DATADIR_DEFAULT. */
#define _XOPEN_SOURCE 700   /* realpath */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "olesim.h"

#ifndef OLESIM_DATADIR_DEFAULT
#define OLESIM_DATADIR_DEFAULT "/usr/local/share/olesim"
#endif

/* dir holds the plot script: a data folder */
static int has_data(const char *dir)
{
    char p[4400];
    snprintf(p, sizeof p, "%s/scripts/plot-run.sh", dir);
    return access(p, R_OK) == 0;
}

/* the running program's folder, "" when unknown */
static void exe_dir(char *buf, size_t n)
{
    char exe[4096];
    ssize_t k = readlink("/proc/self/exe", exe, sizeof exe - 1);
    buf[0] = 0;
    if (k <= 0) return;
    exe[k] = 0;
    char *s = strrchr(exe, '/');
    if (s) { *s = 0; snprintf(buf, n, "%s", exe); }
}

/* buf <- dir without its "..": the messages and summary.json name plain paths */
static int canonical(const char *dir, char *buf, size_t n)
{
    char *r = realpath(dir, NULL);
    snprintf(buf, n, "%s", r ? r : dir);
    free(r);
    return 0;
}

int ole_datadir(char *buf, size_t n)
{
    const char *env = getenv("OLESIM_DATADIR");
    char dir[4096], cand[4200];
    if (env && *env) {
        snprintf(buf, n, "%s", env);
        return has_data(buf) ? 0 : -1;
    }
    exe_dir(dir, sizeof dir);
    if (dir[0]) {
        snprintf(cand, sizeof cand, "%s/..", dir);
        if (has_data(cand)) return canonical(cand, buf, n);
        snprintf(cand, sizeof cand, "%s/../share/olesim", dir);
        if (has_data(cand)) return canonical(cand, buf, n);
    }
    snprintf(buf, n, "%s", OLESIM_DATADIR_DEFAULT);
    return has_data(buf) ? 0 : -1;
}
