/* test_measured.c: the statistics of EN 50318's second stage against closed
 * forms: the range (max - min) and mean of a known sine head motion over a
 * window, directly and after the model's 20 Hz FFT filter (a 2 Hz sine is in
 * the pass band and kept). */
#include <math.h>
#include <stdlib.h>
#include "test.h"
#include "olesim.h"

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
