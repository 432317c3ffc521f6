/* modes_cache_limit.c: the modal basis cache's size limit.  After a run writes an entry, the
 * entries (*.modes) of the cache's folder are summed and, while they take more than the limit,
 * the least recently used is removed: recency is an entry's modification time, set when it is
 * written and on every hit (modes_cache.c).  The limit: --modes-cache-max SIZE, else
 * $OLESIM_MODES_CACHE_MAX, else OLE_MODES_CACHE_MAX_DEFAULT (docs/commands.md). */
#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "olesim.h"
#include "reduce/modes_cache.h"

int ole_modes_cache_parse_size(const char *s, double *bytes, char *err, size_t errlen)
{
    char *end;
    errno = 0;
    double v = s ? strtod(s, &end) : NAN;
    double scale = 1;
    if (s && end != s && !errno) {
        const char *units = "KMGT";
        const char *u = *end ? strchr(units, toupper((unsigned char)*end)) : NULL;
        if (u && *u) {
            for (const char *q = units; q <= u; q++) scale *= 1024;
            end++;
            if (*end == 'i' && end[1] == 'B') end += 2;   /* 4GiB */
            else if (*end == 'B') end++;                  /* 4GB: also 1024-based */
        }
    }
    if (!s || end == s || *end || errno || !isfinite(v) || v < 0) {
        snprintf(err, errlen, "a size is bytes or a number with K, M, G or T (x 1024^k), e.g. 4G; 0: no limit (got '%s')",
                 s ? s : "");
        return OLE_EINPUT;
    }
    *bytes = floor(v * scale);
    return OLE_OK;
}

int ole_modes_cache_max_env(double *bytes, char *err, size_t errlen)
{
    const char *e = getenv("OLESIM_MODES_CACHE_MAX");
    if (!e || !*e) { *bytes = OLE_MODES_CACHE_MAX_DEFAULT; return OLE_OK; }
    char why[OLE_ERRLEN];
    if (ole_modes_cache_parse_size(e, bytes, why, sizeof why) == OLE_OK) return OLE_OK;
    snprintf(err, errlen, "OLESIM_MODES_CACHE_MAX: %s", why);
    return OLE_EINPUT;
}

typedef struct { char name[32]; double size; struct timespec mt; int keep; } entry_t;

/* an entry's name: 16 hexadecimal digits and ".modes" */
static int is_entry(const char *n)
{
    if (strlen(n) != 22 || strcmp(n + 16, ".modes")) return 0;
    for (int i = 0; i < 16; i++)
        if (!strchr("0123456789abcdef", n[i])) return 0;
    return 1;
}

/* older first; the entry to keep after every other */
static int by_use(const void *pa, const void *pb)
{
    const entry_t *a = pa, *b = pb;
    if (a->keep != b->keep) return a->keep - b->keep;
    if (a->mt.tv_sec != b->mt.tv_sec) return a->mt.tv_sec < b->mt.tv_sec ? -1 : 1;
    if (a->mt.tv_nsec != b->mt.tv_nsec) return a->mt.tv_nsec < b->mt.tv_nsec ? -1 : 1;
    return strcmp(a->name, b->name);
}

int ole_modes_cache_trim(const char *dir, double max_bytes, uint64_t keep)
{
    if (!(max_bytes > 0)) return 0;
    DIR *dp = opendir(dir);
    if (!dp) return -1;
    char keep_name[32], path[4200];
    snprintf(keep_name, sizeof keep_name, "%016llx.modes", (unsigned long long)keep);
    entry_t *e = NULL;
    size_t n = 0, cap = 0;
    double total = 0;
    struct dirent *de;
    while ((de = readdir(dp))) {
        struct stat st;
        if (!is_entry(de->d_name)) continue;
        snprintf(path, sizeof path, "%s/%s", dir, de->d_name);
        if (lstat(path, &st) || !S_ISREG(st.st_mode)) continue;
        if (n == cap) {
            entry_t *g = realloc(e, sizeof *e * (cap = cap ? 2 * cap : 64));
            if (!g) break;
            e = g;
        }
        snprintf(e[n].name, sizeof e[n].name, "%.22s", de->d_name);   /* is_entry: 22 characters */
        e[n].size = (double)st.st_size;
        e[n].mt = st.st_mtim;
        e[n].keep = !strcmp(de->d_name, keep_name);
        total += e[n].size;
        n++;
    }
    closedir(dp);
    int removed = 0;
    if (n) qsort(e, n, sizeof *e, by_use);
    for (size_t i = 0; i < n && total > max_bytes; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, e[i].name);
        if (unlink(path) == 0 || errno == ENOENT) { total -= e[i].size; removed++; }
    }
    free(e);
    return removed;
}
