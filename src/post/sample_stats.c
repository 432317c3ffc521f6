/* sample_stats.c: statistics of a sample of runs (sample_stats.h).  The percentiles are type 7
 * of Hyndman & Fan (1996), linear between order statistics; the interval of the mean is Student's
 * t; the interval of a proportion is Wilson's score interval (1927), which keeps inside [0, 1]
 * and holds its coverage where the normal approximation does not (few samples, shares near 0 or 1). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "post/sample_stats.h"

#define Z975 1.959963984540054

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

double ole_quantile_sorted(const double *v, size_t n, double p)
{
    if (!n) return NAN;
    double h = (double)(n - 1) * p;
    size_t k = (size_t)floor(h);
    if (k + 1 >= n) return v[n - 1];
    return v[k] + (h - (double)k) * (v[k + 1] - v[k]);
}

double ole_t975(size_t nu)
{
    static const double t[31] = { NAN, 12.706205, 4.302653, 3.182446, 2.776445, 2.570582, 2.446912, 2.364624, 2.306004,
                                  2.262157, 2.228139, 2.200985, 2.178813, 2.160369, 2.144787, 2.131450, 2.119905, 2.109816,
                                  2.100922, 2.093024, 2.085963, 2.079614, 2.073873, 2.068658, 2.063899, 2.059539, 2.055529,
                                  2.051831, 2.048407, 2.045230, 2.042272 };
    if (nu <= 30) return t[nu];
    double z = Z975, z2 = z * z, v = (double)nu;
    return z + (z2 * z + z) / (4 * v) + (5 * z2 * z2 * z + 16 * z2 * z + 3 * z) / (96 * v * v)
         + (3 * z2 * z2 * z2 * z + 19 * z2 * z2 * z + 17 * z2 * z - 15 * z) / (384 * v * v * v);
}

void ole_sample_stats_compute(const double *x, size_t n, double *v, ole_sample_stats *s)
{
    size_t m = 0;
    for (size_t i = 0; i < n; i++) if (!isnan(x[i])) v[m++] = x[i];
    memset(s, 0, sizeof *s);
    s->n = m;
    s->mean = s->sd = s->min = s->p5 = s->p50 = s->p95 = s->max = s->ci95[0] = s->ci95[1] = NAN;
    if (!m) return;
    qsort(v, m, sizeof *v, cmp_d);
    double sum = 0.0, ss = 0.0;
    for (size_t i = 0; i < m; i++) sum += v[i];
    s->mean = sum / (double)m;
    for (size_t i = 0; i < m; i++) ss += (v[i] - s->mean) * (v[i] - s->mean);
    s->min = v[0];
    s->max = v[m - 1];
    s->p5 = ole_quantile_sorted(v, m, 0.05);
    s->p50 = ole_quantile_sorted(v, m, 0.50);
    s->p95 = ole_quantile_sorted(v, m, 0.95);
    if (m < 2) return;
    s->sd = sqrt(ss / (double)(m - 1));
    double half = ole_t975(m - 1) * s->sd / sqrt((double)m);
    s->ci95[0] = s->mean - half;
    s->ci95[1] = s->mean + half;
}

void ole_wilson95(size_t k, size_t n, double *lo, double *hi)
{
    if (!n) { *lo = *hi = NAN; return; }
    double z = Z975, z2 = z * z, N = (double)n, p = (double)k / N;
    double c = (p + z2 / (2 * N)) / (1 + z2 / N), h = z * sqrt(p * (1 - p) / N + z2 / (4 * N * N)) / (1 + z2 / N);
    *lo = fmax(0.0, c - h);
    *hi = fmin(1.0, c + h);
}

double ole_percentile_rank(const double *v, size_t n, double x)
{
    if (!n || isnan(x)) return NAN;
    double below = 0.0;
    for (size_t i = 0; i < n; i++) below += v[i] < x ? 1.0 : v[i] == x ? 0.5 : 0.0;
    return 100.0 * below / (double)n;
}
