/* heap.c: the program's heap policy (main.c, before any command): freed memory stays in the
 * process, and the heap lies on transparent huge pages where the kernel gives them on request.
 * A run allocates its arrays once and touches each the first time in the compile, the system's
 * set-up or the time loop; with 4 KiB pages every first touch is a page fault (about 7100 for a
 * 0.7 s run of the reference line as built, 28 MB), with 2 MiB pages one in 512 of them. */
#define _DEFAULT_SOURCE   /* sbrk, madvise */
#include <malloc.h>
#include <stdint.h>
#include <stdlib.h>
#include <unistd.h>
#include <sys/mman.h>
#include "cli/cli.h"

#define HUGE_PAGE ((uintptr_t)2 << 20)   /* x86-64 and arm64 with 4 KiB base pages */
#define HEAP_PAD  (64 << 20)             /* the heap grows 64 MB at a time: a run's arrays in one piece */

void ole_cli_heap_policy(void)
{
    /* keep freed memory in the process: the compile assembles and frees the same multi-megabyte
     * arrays a few times (statics: design, the actual stage, the dynamic matrices), and with
     * glibc's defaults each came back from the kernel page by page (page faults were a third of the
     * reference model's compile, perf; bench/results: the Monte Carlo's per-sample overhead) */
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
#ifdef MADV_HUGEPAGE
    /* grow the heap now by HEAP_PAD and advise it for huge pages (the kernel's "madvise" mode; its
     * "always" mode gives them anyway, "never" none): what glibc's tunable glibc.malloc.hugetlb=1
     * does, set from the program rather than the environment.  A malloc that is not glibc's (a
     * sanitizer's, valgrind's) does not move the program break, and nothing is advised. */
    mallopt(M_TOP_PAD, HEAP_PAD);
    char *lo = sbrk(0);
    void *volatile p = malloc(1 << 20);   /* from the heap (below the mmap threshold): it grows by 1 MB + HEAP_PAD */
    free(p);
    char *hi = sbrk(0);
    uintptr_t a = ((uintptr_t)lo + HUGE_PAGE - 1) & ~(HUGE_PAGE - 1);
    if (lo != (char *)-1 && (uintptr_t)hi > a) (void)madvise((void *)a, (uintptr_t)hi - a, MADV_HUGEPAGE);
#endif
}
