/* snapshot.h: wire shapes at chosen positions of the leading pantograph (run option
 * --snapshot): every node's displacement taken at the first sample at or past each
 * position (src/system/snapshot.c), written as snapshots.csv. */
#ifndef OLE_SNAPSHOT_H
#define OLE_SNAPSHOT_H
#include "system/system.h"

/* storage for o->n_snapshots shapes; OLE_EINPUT when a position is outside the run */
int ole_snapshot_alloc(const ole_model *m, const ole_run_opts *o, double run_end_x_m, ole_results *r,
                       char *err, size_t errlen);
/* after sample k (x of pantograph 0 recorded): takes every snapshot whose position was reached */
void ole_snapshot_take(const ole_system *s, ole_results *r, size_t k, const double *y);
/* dir/snapshots.csv (atomic): the wires and droppers over two spans either side of the pantograph */
int ole_write_snapshots(const ole_model *m, const ole_results *r, const char *dir, char *err, size_t errlen);
#endif
