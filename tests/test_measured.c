/* test_measured.c: the statistics of EN 50318's second stage against closed
 * forms: the range (max - min) and mean of a known sine head motion over a
 * window, directly and after the model's 20 Hz FFT filter (a 2 Hz sine is in
 * the pass band and kept); the PSD of a sine against Parseval (its integral is the
 * variance A^2 / 2) with its peak at the sine's frequency. */
#include <math.h>
#include <stdlib.h>
#include "test.h"
#include "olesim.h"
#include "validate/measured.h"

/* head height 5.3 m + A sin(2 pi x / L): window [20, 80] m holds 6 whole periods,
 * and the peaks (x = L/4 + k L) fall on samples: range 2A, mean 5.3 m */
TEST(range_of_sine_head_motion)
{
    const double A = 0.02, L = 10.0, dx = 0.01;
    size_t n = 10001;
    double *x = malloc(n * sizeof *x), *h = malloc(n * sizeof *h);
    for (size_t i = 0; i < n; i++) { x[i] = (double)i * dx; h[i] = 5.3 + A * sin(2 * OLE_PI * x[i] / L); }
    ole_range_stats s;
    CHECK(ole_range_stats_compute(x, h, n, 20.0, 80.0, &s) == OLE_OK);
    CHECK(s.n == 6001);
    CHECK_CLOSE(s.range, 2 * A, 1e-12);
    CHECK_CLOSE(s.max, 5.3 + A, 1e-12);
    CHECK_CLOSE(s.min, 5.3 - A, 1e-12);
    CHECK_CLOSE(s.mean, 5.3, 1e-12);
    CHECK(ole_range_stats_compute(x, h, n, 200.0, 300.0, &s) == OLE_EINPUT && isnan(s.range));   /* empty window */
    CHECK(ole_range_stats_compute(x, h, n, 80.0, 20.0, &s) == OLE_EINPUT);
    free(x);
    free(h);
}

/* the same motion in time through the model's filter (FFT, 20 Hz): a 2 Hz sine of
 * 10 whole periods at 1 kHz is kept, so the filtered range is still 2A */
TEST(range_of_sine_after_filter)
{
    ole_desc d = { 0 };
    d.filter = OLE_FILTER_FFT;
    d.cutoff_hz = 20.0;
    const double A = 0.015, fs = 1000.0, f0 = 2.0, v = 50.0;
    size_t n = 5000;
    double *x = malloc(n * sizeof *x), *h = malloc(n * sizeof *h), *hf = malloc(n * sizeof *hf);
    for (size_t i = 0; i < n; i++) {
        double t = (double)i / fs;
        x[i] = v * t;
        h[i] = 5.3 + A * sin(2 * OLE_PI * f0 * t) + 0.005 * sin(2 * OLE_PI * 100.0 * t);   /* 100 Hz: removed */
    }
    CHECK(ole_lowpass_desc(&d, h, n, fs, hf) == OLE_OK);
    ole_range_stats s;
    CHECK(ole_range_stats_compute(x, hf, n, 25.0, 225.0, &s) == OLE_OK);   /* 0.5 s to 4.5 s: 8 periods */
    CHECK_CLOSE(s.range, 2 * A, 1e-9);
    CHECK_CLOSE(s.mean, 5.3, 1e-9);
    free(x); free(h); free(hf);
}

/* a sine of amplitude A at 5 Hz (20 whole periods at 1 kHz) plus an offset: the PSD's
 * integral sum(PSD) df is the variance A^2 / 2 (Hann window: within its edge loss, 1 / n),
 * its largest bin is 5 Hz, and the offset is gone (bin 0 small) */
TEST(psd_of_sine_parseval)
{
    const double A = 3.0, fs = 1000.0, f0 = 5.0;
    size_t n = 4000, nb = n / 2 + 1;
    double *v = malloc(n * sizeof *v), *p = malloc(nb * sizeof *p);
    for (size_t i = 0; i < n; i++) v[i] = 1.0 + A * sin(2 * OLE_PI * f0 * (double)i / fs);
    CHECK(ole_psd_hann(v, n, fs, p) == 0);
    double sum = 0, best = -1;
    size_t kbest = 0;
    for (size_t k = 0; k < nb; k++) { sum += p[k]; if (p[k] > best) { best = p[k]; kbest = k; } }
    double df = fs / (double)n;
    CHECK_REL(sum * df, A * A / 2, 2e-3);
    CHECK_CLOSE((double)kbest * df, f0, 1e-12);
    CHECK(p[0] < 1e-6 * best);
    CHECK(ole_psd_hann(v, 1, fs, p) != 0);
    free(v);
    free(p);
}
