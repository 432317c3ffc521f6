/* wallclock.h: the monotonic wall clock (s) that the timings of runs, sweeps, comparisons,
 * eigen-solves and the bench programs read. */
#ifndef OLE_WALLCLOCK_H
#define OLE_WALLCLOCK_H
#include <time.h>

static inline double ole_now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}
#endif
