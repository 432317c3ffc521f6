/* atomic_file.c: files written whole or not at all: a temporary sibling
 * (".NAME.tmp.PID", so concurrent processes never share one), renamed to NAME
 * when complete; on any failure it is removed and the message names the file. */
#include <errno.h>
#include <string.h>
#include <unistd.h>
#include "olesim.h"
#include "base/atomic_file.h"

int ole_afile_open(ole_afile *a, const char *dir, const char *name, char *err, size_t errlen)
{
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
    if (!rc && !bad && rename(a->tmp, a->path) == 0) return OLE_OK;
    int e = errno;
    remove(a->tmp);
    if (rc && rc != OLE_EIO) return rc;   /* the caller's own failure, with its message */
    snprintf(err, errlen, "%s: write failed: %s", a->path, strerror(e));
    return OLE_EIO;
}
