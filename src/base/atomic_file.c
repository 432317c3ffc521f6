/* atomic_file.c: files written whole or not at all: a temporary sibling
 * (".NAME.tmp.PID", so concurrent processes never share one), renamed to NAME
 * when complete; on any failure it is removed and the message names the file.
 * Each file is entered in its folder's ledger (ledger.c) before it is renamed. */
#include <errno.h>
#include <string.h>
#include <unistd.h>
#include "olesim.h"
#include "base/atomic_file.h"
#include "base/ledger.h"

int ole_afile_open(ole_afile *a, const char *dir, const char *name, char *err, size_t errlen)
{
    snprintf(a->dir, sizeof a->dir, "%s", dir);
    snprintf(a->name, sizeof a->name, "%s", name);
    snprintf(a->path, sizeof a->path, "%s/%s", dir, name);
    snprintf(a->tmp, sizeof a->tmp, "%s/.%s.tmp.%ld", dir, name, (long)getpid());
    a->f = fopen(a->tmp, "w");
    if (a->f) return OLE_OK;
    snprintf(err, errlen, "%s: cannot write: %s", a->path, strerror(errno));
    return OLE_EIO;
}

int ole_afile_commit(ole_afile *a, int rc, char *err, size_t errlen)
{
    int bad = ferror(a->f);
    if (fclose(a->f) != 0 || bad) bad = 1;
    a->f = NULL;
    int listed = !rc && !bad ? ole_ledger_add(a->dir, a->name) == 0 : 1;
    if (!rc && !bad && listed && rename(a->tmp, a->path) == 0) return OLE_OK;
    int e = errno;
    if (!listed) {
        remove(a->tmp);
        snprintf(err, errlen, "%s/" OLE_LEDGER_NAME ": %s", a->dir, e == EEXIST ? "exists and is not olesim's list of "
                 "the files it wrote in this folder (rename it, or write the run elsewhere)" : strerror(e));
        return OLE_EIO;
    }
    remove(a->tmp);
    if (rc && rc != OLE_EIO) return rc;   /* the caller's own failure, with its message */
    snprintf(err, errlen, "%s: write failed: %s", a->path, strerror(e));
    return OLE_EIO;
}
