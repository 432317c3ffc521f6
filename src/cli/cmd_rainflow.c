/* cmd_rainflow.c: `olesim rainflow FILE.csv --column NAME`: one column of a CSV
 * file (header line, comma-separated) counted by rainflow (rainflow.c, ASTM
 * E1049-85 clause 5.4.4); prints `range,mean,count` rows in the order the
 * cycles close (count 0.5: a half cycle).  Bad input exits 2 naming the file,
 * the line and the column; a file that cannot be read, 4. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"
#include "post/rainflow.h"
#include "cli/cli.h"

/* field `col` (0-based) of a CSV line, trimmed of blanks and a pair of quotes; NULL if absent */
static char *csv_field(char *line, int col)
{
    char *p = line;
    for (int c = 0; c < col; c++) {
        p = strchr(p, ',');
        if (!p) return NULL;
        p++;
    }
    char *end = strchr(p, ',');
    if (end) *end = 0;
    while (*p == ' ' || *p == '\t') p++;
    size_t l = strlen(p);
    while (l && (p[l - 1] == ' ' || p[l - 1] == '\t' || p[l - 1] == '\r' || p[l - 1] == '\n')) p[--l] = 0;
    if (l >= 2 && p[0] == '"' && p[l - 1] == '"') { p[l - 1] = 0; p++; }
    return p;
}

static int find_column(char *header, const char *name)
{
    for (int c = 0;; c++) {
        char buf[8192];
        snprintf(buf, sizeof buf, "%s", header);
        char *f = csv_field(buf, c);
        if (!f) return -1;
        if (!strcmp(f, name)) return c;
    }
}

static int read_column(const char *path, const char *name, double **xs, size_t *n)
{
    *xs = NULL;
    *n = 0;
    FILE *f = fopen(path, "r");
    if (!f) {
        int e = errno;
        fprintf(stderr, "olesim: rainflow: %s: cannot read: %s\n", path, strerror(e));
        return e == ENOENT ? OLE_EINPUT : OLE_EIO;
    }
    char line[8192];
    int rc = OLE_OK, col = -1;
    long ln = 0;
    size_t cap = 0;
    while (!rc && fgets(line, sizeof line, f)) {
        ln++;
        if (!strchr(line, '\n') && !feof(f)) {
            fprintf(stderr, "olesim: rainflow: %s:%ld: line longer than %zu characters\n", path, ln, sizeof line - 1);
            rc = OLE_EINPUT;
        } else if (col < 0) {
            if ((col = find_column(line, name)) < 0) {
                fprintf(stderr, "olesim: rainflow: %s:%ld: no column '%s' in the header\n", path, ln, name);
                rc = OLE_EINPUT;
            }
        } else {
            if (line[strspn(line, " \t\r\n")] == 0) continue;   /* blank line */
            char *cell = csv_field(line, col), *end;
            double v = cell && *cell ? (errno = 0, strtod(cell, &end)) : NAN;
            if (!cell || !*cell || *end || errno || !isfinite(v)) {
                fprintf(stderr, "olesim: rainflow: %s:%ld: column '%s': not a number: '%s'\n", path, ln, name,
                        cell ? cell : "(missing)");
                rc = OLE_EINPUT;
            } else {
                if (*n == cap) {
                    double *g = realloc(*xs, sizeof *g * (cap = cap ? 2 * cap : 1024));
                    if (!g) { fprintf(stderr, "olesim: rainflow: out of memory\n"); rc = OLE_ENUM; break; }
                    *xs = g;
                }
                (*xs)[(*n)++] = v;
            }
        }
    }
    if (!rc && ferror(f)) { fprintf(stderr, "olesim: rainflow: %s: read error\n", path); rc = OLE_EIO; }
    if (!rc && col < 0) { fprintf(stderr, "olesim: rainflow: %s: empty file (no header line)\n", path); rc = OLE_EINPUT; }
    fclose(f);
    return rc;
}

int ole_cmd_rainflow(int argc, char **argv)
{
    const char *path = NULL, *name = NULL;
    for (int i = 2; i < argc; i++) {
        if (!strcmp(argv[i], "--column")) {
            if (i + 1 >= argc) { fprintf(stderr, "olesim: rainflow: --column needs a value\n"); return OLE_EINPUT; }
            name = argv[++i];
        } else if (argv[i][0] == '-' && argv[i][1]) {
            return ole_cli_bad_option("rainflow", argv[i]);
        } else if (!path) path = argv[i];
        else { fprintf(stderr, "olesim: rainflow: unexpected argument '%s'\n", argv[i]); return OLE_EINPUT; }
    }
    if (!path || !name) { fprintf(stderr, "olesim: rainflow: usage: olesim rainflow FILE.csv --column NAME\n"); return OLE_EINPUT; }
    double *x;
    size_t n;
    int rc = read_column(path, name, &x, &n);
    if (rc) { free(x); return rc; }
    n = ole_turning_points(x, n, x);
    double *st = malloc(sizeof *st * (n + 1));
    ole_cycle *c = malloc(sizeof *c * (n + 1));
    if (!st || !c) { fprintf(stderr, "olesim: rainflow: out of memory\n"); rc = OLE_ENUM; }
    else {
        size_t nc = ole_rainflow(x, n, st, c);
        printf("range,mean,count\n");
        for (size_t i = 0; i < nc; i++) printf("%.9g,%.9g,%g\n", c[i].range, c[i].mean, c[i].count);
        if (fflush(stdout) || ferror(stdout)) rc = OLE_EIO;
    }
    free(x); free(st); free(c);
    return rc;
}
