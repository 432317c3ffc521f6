/* cli_files.h: files written whole or not at all, for the command-line front
 * ends (main.c, sweep.c, compare.c): write under a temporary name, rename when complete. */
#ifndef OLE_CLI_FILES_H
#define OLE_CLI_FILES_H
#include <stdio.h>
#include <stddef.h>
/* open a temporary sibling of path (its name goes to tmp); NULL after a message naming `who` and path */
FILE *ole_cli_open_tmp(const char *who, const char *path, char *tmp, size_t n);
/* close and rename tmp to path; 0, or OLE_EIO after a message (tmp removed) */
int ole_cli_commit_tmp(const char *who, FILE *f, const char *tmp, const char *path);
#endif
