/* atomic_file.h: library files written whole or not at all (atomic_file.c): a file is
 * written under a temporary sibling name and renamed when complete, so a reader never
 * sees half a file and a failed write leaves nothing behind; the folder's ledger (ledger.h)
 * lists every file so written. */
#ifndef OLE_ATOMIC_FILE_H
#define OLE_ATOMIC_FILE_H
#include <stdio.h>
#include <stddef.h>

typedef struct {
    FILE *f;
    char dir[4096], name[256];
    char path[4200], tmp[4300];
} ole_afile;

/* opens a temporary sibling of DIR/NAME for writing; OLE_EIO with a message naming the file */
int ole_afile_open(ole_afile *a, const char *dir, const char *name, char *err, size_t errlen);
/* closes it and renames it to its name when rc (the writer's status) is 0 and every write
 * succeeded; else removes it.  Returns 0; rc when it is another failure than OLE_EIO (its
 * message kept); else OLE_EIO with a message naming the file */
int ole_afile_commit(ole_afile *a, int rc, char *err, size_t errlen);

#endif
