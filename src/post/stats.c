/* stats.c: contact-force statistics of EN 50318:2002 "Processing of results"
 * (docs/en50318-2002.md): over the samples whose contact point x is
 * in the analysis window [x0, x1], the mean Fm and population sigma of the
 * filtered force (corrected two-pass), Fm +- 3 sigma, the actual extremes of
 * the filtered force, and the loss of contact (raw force <= 0) in percent;
 * and the range (max - min) and mean of any signal over the window (EN 50318
 * second stage: range of the contact point's height). */
#include <math.h>
#include "olesim.h"

static int in_window(double x, double x0, double x1)
{
    return x >= x0 && x <= x1;
}

static void stats_clear(ole_force_stats *s)
{
    s->mean_N = s->std_N = s->stat_max_N = s->stat_min_N = NAN;
    s->max_N = s->min_N = s->loss_pct = NAN;
    s->n = 0;
}

/* first pass: count, mean, extremes of the filtered force, lost samples */
static size_t pass_one(const double *x_m, const double *f_raw, const double *f_filt, size_t n,
                       double x0, double x1, ole_force_stats *s, size_t *lost)
{
    size_t m = 0;
    double sum = 0.0, hi = -INFINITY, lo = INFINITY;
    *lost = 0;
    for (size_t i = 0; i < n; i++) {
        if (!in_window(x_m[i], x0, x1)) continue;
        double f = f_filt[i];
        sum += f;
        if (f > hi) hi = f;
        if (f < lo) lo = f;
        if (f_raw[i] <= 0.0) (*lost)++;
        m++;
    }
    if (m) { s->mean_N = sum / (double)m; s->max_N = hi; s->min_N = lo; }
    return m;
}

/* second pass: population variance about the mean, with the rounding error
 * of the mean removed (sum of deviations, "corrected two-pass") */
static double pass_two(const double *x_m, const double *f_filt, size_t n,
                       double x0, double x1, double mean, size_t m)
{
    double ss = 0.0, sd = 0.0;
    for (size_t i = 0; i < n; i++) {
        if (!in_window(x_m[i], x0, x1)) continue;
        double d = f_filt[i] - mean;
        ss += d * d;
        sd += d;
    }
    double var = (ss - sd * sd / (double)m) / (double)m;
    return var > 0.0 ? var : 0.0;
}

int ole_force_stats_compute(const double *x_m, const double *f_raw, const double *f_filt,
                            size_t n, double x0, double x1, ole_force_stats *s)
{
    if (!s) return OLE_EINPUT;
    stats_clear(s);
    if (!x_m || !f_raw || !f_filt || n == 0) return OLE_EINPUT;
    if (isnan(x0) || isnan(x1) || x0 > x1) return OLE_EINPUT;
    size_t lost;
    size_t m = pass_one(x_m, f_raw, f_filt, n, x0, x1, s, &lost);
    if (m == 0) return OLE_EINPUT;   /* empty window */
    s->n = m;
    s->std_N = sqrt(pass_two(x_m, f_filt, n, x0, x1, s->mean_N, m));
    s->stat_max_N = s->mean_N + 3.0 * s->std_N;
    s->stat_min_N = s->mean_N - 3.0 * s->std_N;
    s->loss_pct = 100.0 * (double)lost / (double)m;
    return OLE_OK;
}

int ole_range_stats_compute(const double *x_m, const double *v, size_t n, double x0, double x1, ole_range_stats *s)
{
    if (!s) return OLE_EINPUT;
    s->mean = s->min = s->max = s->range = NAN;
    s->n = 0;
    if (!x_m || !v || n == 0 || isnan(x0) || isnan(x1) || x0 > x1) return OLE_EINPUT;
    double sum = 0.0, hi = -INFINITY, lo = INFINITY;
    size_t m = 0;
    for (size_t i = 0; i < n; i++) {
        if (!in_window(x_m[i], x0, x1)) continue;
        sum += v[i];
        hi = fmax(hi, v[i]);
        lo = fmin(lo, v[i]);
        m++;
    }
    if (m == 0) return OLE_EINPUT;
    s->n = m;
    s->mean = sum / (double)m;
    s->min = lo;
    s->max = hi;
    s->range = hi - lo;
    return OLE_OK;
}
