/* sample_stats.h: statistics of a sample of run results (sample_stats.c): mean, standard
 * deviation, extremes, percentiles, the 95 % confidence interval of the mean (Student's t), and
 * the 95 % Wilson interval of a proportion. */
#ifndef OLE_SAMPLE_STATS_H
#define OLE_SAMPLE_STATS_H
#include <stddef.h>

typedef struct {
    size_t n;
    double mean, sd, min, p5, p50, p95, max;   /* sd with n - 1; NAN where n is too small */
    double ci95[2];                            /* mean -+ t(0.975, n - 1) sd / sqrt(n) */
} ole_sample_stats;

/* of x[0..n-1] (NANs skipped); scratch: n doubles (the sorted values) */
void ole_sample_stats_compute(const double *x, size_t n, double *scratch, ole_sample_stats *s);
/* the p-quantile (0..1) of sorted values, linear between order statistics (Hyndman & Fan type 7) */
double ole_quantile_sorted(const double *v, size_t n, double p);
/* Student's t quantile at 0.975 with nu degrees of freedom (a table to 30, Cornish-Fisher beyond) */
double ole_t975(size_t nu);
/* the 95 % Wilson score interval of k successes in n trials */
void ole_wilson95(size_t k, size_t n, double *lo, double *hi);
/* percentile rank (%) of v in sorted values: the share below it, ties counted half */
double ole_percentile_rank(const double *v, size_t n, double x);
#endif
