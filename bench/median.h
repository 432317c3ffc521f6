/* median.h: the median of a few timings (bench/accuracy.c, bench/modal.c), on a copy: the
 * runs' own order stays as measured. */
#ifndef OLE_BENCH_MEDIAN_H
#define OLE_BENCH_MEDIAN_H
#include <math.h>
#include <stdlib.h>
#include <string.h>

static int bench_cmpd(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static inline double bench_median(const double *v, int n)
{
    double *w = n > 0 ? malloc(sizeof *w * (size_t)n) : NULL;
    if (!w) return NAN;
    memcpy(w, v, sizeof *w * (size_t)n);
    qsort(w, (size_t)n, sizeof *w, bench_cmpd);
    double m = n % 2 ? w[n / 2] : 0.5 * (w[n / 2 - 1] + w[n / 2]);
    free(w);
    return m;
}
#endif
