/* series_alloc.c: large recorded series in transparent huge pages (madvise, Linux) where available,
 * malloc elsewhere and for small blocks (series_alloc.h). */
#define _DEFAULT_SOURCE   /* madvise advice names (glibc, musl) */
#include <stdlib.h>
#include <sys/mman.h>
#include "base/series_alloc.h"

#define OLE_HUGE_B ((size_t)2 << 20)   /* the x86-64 and arm64 huge page */

void *ole_series_alloc(size_t bytes)
{
#ifdef MADV_HUGEPAGE
    if (bytes >= 2 * OLE_HUGE_B) {
        void *p = NULL;
        size_t n = (bytes + OLE_HUGE_B - 1) / OLE_HUGE_B * OLE_HUGE_B;
        if (posix_memalign(&p, OLE_HUGE_B, n)) return NULL;
        (void)madvise(p, n, MADV_HUGEPAGE);   /* advice only: without huge pages the block is the same */
        return p;
    }
#endif
    return malloc(bytes ? bytes : 1);
}
