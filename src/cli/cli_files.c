/* cli_files.c: atomic file writes of the command-line front ends (cli_files.h). */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>
#include "olesim.h"
#include "cli/cli_files.h"

FILE *ole_cli_open_tmp(const char *who, const char *path, char *tmp, size_t n)
{
    const char *slash = strrchr(path, '/');
    if (slash) snprintf(tmp, n, "%.*s/.%s.tmp.%ld", (int)(slash - path), path, slash + 1, (long)getpid());
    else snprintf(tmp, n, ".%s.tmp.%ld", path, (long)getpid());
    FILE *f = fopen(tmp, "w");
    if (!f) fprintf(stderr, "olesim: %s%s: cannot write: %s\n", who, path, strerror(errno));
    return f;
}

int ole_cli_commit_tmp(const char *who, FILE *f, const char *tmp, const char *path)
{
    if (fclose(f) != 0 || rename(tmp, path) != 0) {
        fprintf(stderr, "olesim: %s%s: write failed: %s\n", who, path, strerror(errno));
        remove(tmp);
        return OLE_EIO;
    }
    return OLE_OK;
}
