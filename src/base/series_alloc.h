/* series_alloc.h: the memory of a run's recorded series (n_samples values per dropper, support, stress
 * location, ...: some 100 MB to GB on a long line).  Written once each, sample by sample, so the cost is
 * the first touch of every page: large blocks are asked for in transparent huge pages where the system
 * offers them (512 times fewer page faults), other blocks are plain malloc.  Freed with free(). */
#ifndef OLE_SERIES_ALLOC_H
#define OLE_SERIES_ALLOC_H
#include <stddef.h>

void *ole_series_alloc(size_t bytes);
#endif
