/* ledger.c: an output folder's ledger (DIR/olesim-outputs.txt): one line per file olesim wrote into
 * DIR (the writers of atomic_file.c and the plot scripts, scripts/plot-lib.sh, add theirs) and
 * per folder it made there (a route's sections/NN-NAME/, a ledger of its own).  A run clears
 * the ledger of its folder before writing: the earlier run's files go, the user's stay.  The
 * ledger's first line marks it as one (a user's file of that name is never read or removed). */
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "olesim.h"
#include "base/ledger.h"

#define LEDGER_DEPTH 4   /* folders within folders a ledger may name */

/* 1 when the open file fd starts with the ledger's first line */
static int is_ledger(int fd)
{
    char head[sizeof OLE_LEDGER_HEAD];   /* the line and its '\n' */
    ssize_t n = pread(fd, head, sizeof head, 0);
    return n == (ssize_t)sizeof head && !memcmp(head, OLE_LEDGER_HEAD "\n", sizeof head);
}

int ole_ledger_add(const char *dir, const char *name)
{
    if (!strcmp(name, "summary.json")) return 0;   /* a run removes it in any case (ole_output_prepare): a folder of
                                                      summary.json alone (run --summary-only) needs no ledger */
    char path[4200], line[4200];
    snprintf(path, sizeof path, "%s/" OLE_LEDGER_NAME, dir);
    int n = snprintf(line, sizeof line, "%s\n", name);
    int fd = open(path, O_RDWR | O_APPEND | O_CREAT, 0666);
    if (fd < 0) return -1;
    struct stat st;
    int ok = n > 0 && (size_t)n < sizeof line && fstat(fd, &st) == 0;
    if (ok && st.st_size == 0) ok = write(fd, OLE_LEDGER_HEAD "\n", sizeof OLE_LEDGER_HEAD) == (ssize_t)sizeof OLE_LEDGER_HEAD;
    else if (ok && !is_ledger(fd)) { ok = 0; errno = EEXIST; }
    ok = ok && write(fd, line, (size_t)n) == n;
    int e = errno;
    if (close(fd) != 0) ok = 0;
    errno = e;
    return ok ? 0 : -1;
}

/* a name the ledger may hold: relative, no "." or ".." component, no empty component but a
 * final '/' (a folder) */
static int safe_name(const char *s)
{
    if (!*s || *s == '/') return 0;
    for (const char *c = s; *c;) {
        size_t k = strcspn(c, "/");
        if (k == 0 || (k == 1 && c[0] == '.') || (k == 2 && c[0] == '.' && c[1] == '.')) return 0;
        c += k;
        if (*c == '/') c++;
    }
    return 1;
}

static int clear(const char *dir, int depth, char *err, size_t errlen)
{
    char path[4200], name[4200];
    snprintf(path, sizeof path, "%s/" OLE_LEDGER_NAME, dir);
    FILE *f = fopen(path, "r");
    if (!f) return OLE_OK;   /* no ledger: nothing of olesim's to remove */
    if (!is_ledger(fileno(f))) {   /* a file of the user's: left, and no run writes into this folder */
        fclose(f);
        snprintf(err, errlen, "%s: exists and is not olesim's list of the files it wrote in this folder (rename it, "
                 "or write the run elsewhere)", path);
        return OLE_EIO;
    }
    int rc = OLE_OK;
    while (!rc && fgets(name, sizeof name, f)) {
        size_t n = strcspn(name, "\n");
        name[n] = 0;
        if (name[0] == '#' || !safe_name(name)) continue;
        char p[8500];
        snprintf(p, sizeof p, "%s/%s", dir, name);
        if (name[n - 1] == '/') {   /* a folder olesim made: its ledger, then the folder and its parents if empty */
            if (depth < LEDGER_DEPTH) rc = clear(p, depth + 1, err, errlen);
            for (char *c = p + strlen(p) - 1; !rc && c > p + strlen(dir); c--) {
                if (*c != '/') continue;
                *c = 0;
                if (rmdir(p) != 0) break;   /* not empty (the user's files) or gone: left */
            }
        } else if (unlink(p) != 0 && errno != ENOENT) {
            snprintf(err, errlen, "%s: cannot remove this output of an earlier run: %s", p, strerror(errno));
            rc = OLE_EIO;
        }
    }
    fclose(f);
    if (!rc && unlink(path) != 0 && errno != ENOENT) {
        snprintf(err, errlen, "%s: cannot remove: %s", path, strerror(errno));
        rc = OLE_EIO;
    }
    return rc;
}

int ole_ledger_clear(const char *dir, char *err, size_t errlen)
{
    return clear(dir, 0, err, errlen);
}
