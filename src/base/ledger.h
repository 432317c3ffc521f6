/* ledger.h: an output folder's list of the files olesim wrote there (ledger.c), so that the
 * next run into the folder removes exactly those: no stale output of an earlier run, and
 * nothing olesim did not write. */
#ifndef OLE_LEDGER_H
#define OLE_LEDGER_H
#include <stddef.h>

#define OLE_LEDGER_NAME "olesim-outputs.txt"
/* its first line: a ledger is read (and removed) only when it starts with this line */
#define OLE_LEDGER_HEAD "# olesim: the files olesim wrote in this folder; the next run into it removes them"
/* records DIR/NAME as written by olesim (NAME a file, or a folder when it ends in '/': a folder
 * olesim created, with a ledger of its own; summary.json is not listed: every run removes it
 * first); 0, or -1 with errno (EEXIST: DIR holds a file of the ledger's name that is not a ledger) */
int ole_ledger_add(const char *dir, const char *name);
/* removes every file the ledger of DIR lists, and every folder it lists once that folder's own
 * ledger is cleared and the folder is empty, then the ledger itself; a missing ledger or
 * listed file is fine; OLE_EIO with a message naming the file that could not be removed, or
 * naming the ledger when DIR holds a file of its name that is not one (left as it is) */
int ole_ledger_clear(const char *dir, char *err, size_t errlen);

#endif
