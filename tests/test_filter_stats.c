/* test_filter_stats.c: the zero-phase low-pass filters (src/numeric/filter.c) and the
 * contact-force statistics (src/post/stats.c) of EN 50318:2002 "Processing of
 * results" (docs/en50318-2002.md) on signals with known answers:
 * sines at 5 Hz (kept) and 30 Hz (removed) with fc = 20 Hz, fs = 1 kHz, and
 * constant + sine records for mean, sigma, window and loss of contact. */
#include <math.h>
#include <stdlib.h>
#include "olesim.h"
#include "test.h"

#define PI 3.14159265358979323846
#define FS 1000.0
#define FC 20.0

/* x[i] = a sin(2 pi f i / FS + ph) */
static double *make_sine(size_t n, double a, double f, double ph)
{
    double *x = malloc(sizeof *x * n);
    for (size_t i = 0; i < n; i++) x[i] = a * sin(2.0 * PI * f * (double)i / FS + ph);
    return x;
}

/* samples from either end beyond which |y - a sin(...)| stays below tol */
static size_t settle_len(const double *y, size_t n, double a, double f, double ph, double tol)
{
    size_t last = 0;
    for (size_t i = 0; i < n; i++) {
        double d = fabs(y[i] - a * sin(2.0 * PI * f * (double)i / FS + ph));
        size_t from_end = i < n - 1 - i ? i : n - 1 - i;
        if (d >= tol && from_end + 1 > last) last = from_end + 1;
    }
    return last;
}

/* largest |y - a sin(...)| over [i0, i1) */
static double max_err_sine(const double *y, size_t i0, size_t i1, double a, double f, double ph)
{
    double e = 0.0;
    for (size_t i = i0; i < i1; i++) {
        double d = fabs(y[i] - a * sin(2.0 * PI * f * (double)i / FS + ph));
        if (d > e) e = d;
    }
    return e;
}

static double max_abs(const double *y, size_t i0, size_t i1)
{
    double m = 0.0;
    for (size_t i = i0; i < i1; i++) if (fabs(y[i]) > m) m = fabs(y[i]);
    return m;
}

/* amplitude of the f component over [i0, i1) by least squares on sin / cos
 * (i1 - i0 an integer number of periods, so the two are orthogonal) */
static double amplitude(const double *y, size_t i0, size_t i1, double f)
{
    double s = 0.0, c = 0.0;
    for (size_t i = i0; i < i1; i++) {
        double w = 2.0 * PI * f * (double)i / FS;
        s += y[i] * sin(w);
        c += y[i] * cos(w);
    }
    double m = (double)(i1 - i0);
    return 2.0 * sqrt(s * s + c * c) / m;
}

/* ---------------------------------------------------------------- FFT */

TEST(fft_integer_periods)
{
    size_t n = 2000;   /* 2 s: 10 periods of 5 Hz, 60 of 30 Hz */
    double *lo = make_sine(n, 40.0, 5.0, 0.3), *hi = make_sine(n, 25.0, 30.0, 1.1);
    double *y = malloc(sizeof *y * n);
    CHECK(ole_lowpass_fft(lo, n, FS, FC, y) == OLE_OK);
    double e5 = max_err_sine(y, 0, n, 40.0, 5.0, 0.3);
    CHECK_REL(amplitude(y, 0, n, 5.0), 40.0, 1e-3);
    CHECK(e5 < 1e-3 * 40.0);
    CHECK(ole_lowpass_fft(hi, n, FS, FC, y) == OLE_OK);
    CHECK(max_abs(y, 0, n) < 1e-3 * 25.0);
    NOTE("integer periods: 5 Hz error %.2e of amplitude, 30 Hz residual %.2e",
         e5 / 40.0, max_abs(y, 0, n) / 25.0);
    /* sum + offset, in place: the mean survives, 30 Hz goes, 5 Hz stays */
    for (size_t i = 0; i < n; i++) lo[i] += hi[i] + 120.0;
    CHECK(ole_lowpass_fft(lo, n, FS, FC, lo) == OLE_OK);
    for (size_t i = 0; i < n; i++) lo[i] -= 120.0;
    CHECK(max_err_sine(lo, 0, n, 40.0, 5.0, 0.3) < 1e-9);
    free(lo); free(hi); free(y);
}

TEST(fft_fractional_periods)
{
    size_t n = 1234;   /* 6.17 periods of 5 Hz, 37.02 of 30 Hz: not periodic */
    double *lo = make_sine(n, 1.0, 5.0, 0.3), *hi = make_sine(n, 1.0, 30.0, 1.1);
    double *y = malloc(sizeof *y * n);
    size_t q = n / 4, mid0 = q, mid1 = n - q;
    CHECK(ole_lowpass_fft(lo, n, FS, FC, y) == OLE_OK);
    double e_mid = max_err_sine(y, mid0, mid1, 1.0, 5.0, 0.3);
    double e_all = max_err_sine(y, 0, n, 1.0, 5.0, 0.3);
    NOTE("fractional periods, 5 Hz: max error %.2e (middle half), %.2e (whole record), of amplitude",
         e_mid, e_all);
    NOTE("fractional periods, 5 Hz: error < 5e-2 beyond %zu samples, < 1e-2 beyond %zu samples from the ends (of %zu)",
         settle_len(y, n, 1.0, 5.0, 0.3, 5e-2), settle_len(y, n, 1.0, 5.0, 0.3, 1e-2), n);
    CHECK(e_mid < 0.01);     /* the wrap-around jump leaks ~1/(pi k) into the middle */
    CHECK(e_all > e_mid);    /* the error lives at the edges */
    CHECK(ole_lowpass_fft(hi, n, FS, FC, y) == OLE_OK);
    double r_mid = max_abs(y, mid0, mid1), r_all = max_abs(y, 0, n);
    NOTE("fractional periods, 30 Hz: residual %.2e (middle half), %.2e (whole record), of amplitude",
         r_mid, r_all);
    CHECK(r_mid < 0.01);
    free(lo); free(hi); free(y);
}

TEST(fft_edge_cases)
{
    double one = 7.5, y = 0.0, two[2] = { 1.0, 3.0 };
    CHECK(ole_lowpass_fft(NULL, 0, FS, FC, NULL) == OLE_OK);
    CHECK(ole_lowpass_fft(&one, 1, FS, FC, &y) == OLE_OK);
    CHECK_CLOSE(y, 7.5, 0.0);
    CHECK(ole_lowpass_fft(two, 2, FS, 0.0, two) == OLE_OK);   /* fc = 0: the mean only */
    CHECK_CLOSE(two[0], 2.0, 1e-15);
    CHECK_CLOSE(two[1], 2.0, 1e-15);
    CHECK(ole_lowpass_fft(NULL, 4, FS, FC, &y) == OLE_EINPUT);
    CHECK(ole_lowpass_fft(two, 2, 0.0, FC, two) == OLE_EINPUT);
    CHECK(ole_lowpass_fft(two, 2, FS, -1.0, two) == OLE_EINPUT);
    CHECK(ole_lowpass_fft(two, 2, FS, NAN, two) == OLE_EINPUT);
}

/* ---------------------------------------------------------------- Butterworth */

/* the forward-backward gain at f: |H|^2 of the prewarped design */
static double butter_gain2(double f, int order)
{
    double r = tan(PI * f / FS) / tan(PI * FC / FS);
    return 1.0 / (1.0 + pow(r, 2.0 * order));
}

/* index of the largest sample in [i0, i1) */
static size_t argmax(const double *y, size_t i0, size_t i1)
{
    size_t k = i0;
    for (size_t i = i0; i < i1; i++) if (y[i] > y[k]) k = i;
    return k;
}

TEST(butter_keeps_5hz_zero_phase)
{
    size_t n = 2000, q = n / 4;
    double *x = make_sine(n, 1.0, 5.0, 0.0), *y = malloc(sizeof *y * n);
    CHECK(ole_lowpass_butter(x, n, FS, FC, 4, y) == OLE_OK);
    CHECK_REL(amplitude(y, q + 100, n - q - 100, 5.0), 1.0, 0.01);   /* 1 period inside the middle half */
    CHECK_REL(amplitude(y, q + 100, n - q - 100, 5.0), butter_gain2(5.0, 4), 1e-4);
    /* peaks of sin(2 pi 5 t) at samples 50 + 200 k: no lag */
    for (size_t p = 450; p < 1600; p += 200) {
        size_t k = argmax(y, p - 100, p + 100);
        CHECK(labs((long)k - (long)p) <= 1);
    }
    double e_mid = max_err_sine(y, q, n - q, 1.0, 5.0, 0.0), e_all = max_err_sine(y, 0, n, 1.0, 5.0, 0.0);
    NOTE("butterworth 4, 5 Hz: max error %.2e (middle half), %.2e (whole record, edges)", e_mid, e_all);
    CHECK(e_mid < 1e-3);
    CHECK(e_all < 0.02);
    free(x); free(y);
}

TEST(butter_attenuates_30hz)
{
    size_t n = 2000, q = n / 4;
    double *x = make_sine(n, 1.0, 30.0, 0.7), *y = malloc(sizeof *y * n);
    CHECK(ole_lowpass_butter(x, n, FS, FC, 4, x) == OLE_OK);   /* in place */
    double g = amplitude(x, q, n - q, 30.0);
    NOTE("butterworth 4, 30 Hz: gain %.4f (design %.4f)", g, butter_gain2(30.0, 4));
    CHECK_REL(g, butter_gain2(30.0, 4), 1e-3);
    CHECK(g < 0.05);
    /* a higher order cuts harder */
    double *z = make_sine(n, 1.0, 30.0, 0.7);
    CHECK(ole_lowpass_butter(z, n, FS, FC, 7, y) == OLE_OK);
    CHECK_REL(amplitude(y, q, n - q, 30.0), butter_gain2(30.0, 7), 1e-3);
    free(x); free(y); free(z);
}

TEST(butter_edges_and_args)
{
    size_t n = 500;
    double *x = malloc(sizeof *x * n), *y = malloc(sizeof *y * n);
    for (size_t i = 0; i < n; i++) x[i] = 120.0;
    CHECK(ole_lowpass_butter(x, n, FS, FC, 4, y) == OLE_OK);
    double ec = 0.0;
    for (size_t i = 0; i < n; i++) if (fabs(y[i] - 120.0) > ec) ec = fabs(y[i] - 120.0);
    CHECK(ec < 1e-9);
    CHECK_CLOSE(y[0], 120.0, 1e-9);
    CHECK_CLOSE(y[n - 1], 120.0, 1e-9);
    /* a ramp: odd reflection continues it, so the edges stay on it */
    for (size_t i = 0; i < n; i++) x[i] = 0.1 * (double)i;
    CHECK(ole_lowpass_butter(x, n, FS, FC, 3, y) == OLE_OK);
    double e = 0.0;
    for (size_t i = 0; i < n; i++) if (fabs(y[i] - x[i]) > e) e = fabs(y[i] - x[i]);
    NOTE("butterworth 3, ramp 0.1/sample: max deviation %.2e", e);
    CHECK(e < 1e-3);   /* 2e-5 of the ramp's range */
    double two[2] = { 1.0, 3.0 }, one = 4.0;
    CHECK(ole_lowpass_butter(two, 2, FS, FC, 4, two) == OLE_OK);
    CHECK(isfinite(two[0]) && isfinite(two[1]));
    CHECK(ole_lowpass_butter(&one, 1, FS, FC, 4, &one) == OLE_OK);
    CHECK_CLOSE(one, 4.0, 0.0);
    CHECK(ole_lowpass_butter(NULL, 0, FS, FC, 4, NULL) == OLE_OK);
    CHECK(ole_lowpass_butter(x, n, FS, FC, 0, y) == OLE_EINPUT);
    CHECK(ole_lowpass_butter(x, n, FS, 500.0, 4, y) == OLE_EINPUT);   /* at Nyquist */
    CHECK(ole_lowpass_butter(x, n, FS, 0.0, 4, y) == OLE_EINPUT);
    CHECK(ole_lowpass_butter(x, n, -FS, FC, 4, y) == OLE_EINPUT);
    free(x); free(y);
}

/* ---------------------------------------------------------------- statistics */

/* 100 samples per period: f = c + a sin(2 pi i / 100), x_m = i * dx */
static void fill_record(size_t n, double c, double a, double dx, double *x, double *f)
{
    for (size_t i = 0; i < n; i++) {
        x[i] = (double)i * dx;
        f[i] = c + a * sin(2.0 * PI * (double)i / 100.0);
    }
}

TEST(stats_constant_plus_sine)
{
    size_t n = 1000;   /* 10 periods */
    double x[1000], f[1000];
    ole_force_stats s;
    fill_record(n, 115.0, 30.0, 0.1, x, f);
    CHECK(ole_force_stats_compute(x, f, f, n, -1.0, 1e9, &s) == OLE_OK);
    CHECK(s.n == 1000);
    CHECK_CLOSE(s.mean_N, 115.0, 1e-12);
    CHECK_CLOSE(s.std_N, 30.0 / sqrt(2.0), 1e-12);
    CHECK_CLOSE(s.stat_max_N, 115.0 + 90.0 / sqrt(2.0), 1e-11);
    CHECK_CLOSE(s.stat_min_N, 115.0 - 90.0 / sqrt(2.0), 1e-11);
    CHECK_CLOSE(s.max_N, 145.0, 1e-12);   /* sample 25 is the crest */
    CHECK_CLOSE(s.min_N, 85.0, 1e-12);
    CHECK_CLOSE(s.loss_pct, 0.0, 0.0);
}

TEST(stats_window_selection)
{
    size_t n = 1000;
    double x[1000], f[1000], raw[1000];
    ole_force_stats s;
    fill_record(n, 115.0, 30.0, 0.1, x, f);
    /* window [20, 59.9] m = samples 200..599, 4 whole periods; outside: junk */
    for (size_t i = 0; i < n; i++) {
        if (i < 200 || i > 599) f[i] = (i % 2) ? 1e6 : -1e6;
        raw[i] = (i < 200 || i > 599) ? 0.0 : f[i];   /* outside losses do not count */
    }
    CHECK(ole_force_stats_compute(x, raw, f, n, 20.0, 59.95, &s) == OLE_OK);
    CHECK(s.n == 400);
    CHECK_CLOSE(s.mean_N, 115.0, 1e-12);
    CHECK_CLOSE(s.std_N, 30.0 / sqrt(2.0), 1e-12);
    CHECK_CLOSE(s.max_N, 145.0, 1e-12);
    CHECK_CLOSE(s.min_N, 85.0, 1e-12);
    CHECK_CLOSE(s.loss_pct, 0.0, 0.0);
    /* the bounds are inclusive: [20, 20] holds exactly sample 200 */
    CHECK(ole_force_stats_compute(x, raw, f, n, 20.0, 20.0, &s) == OLE_OK);
    CHECK(s.n == 1);
    CHECK_CLOSE(s.mean_N, 115.0, 1e-12);
    CHECK_CLOSE(s.std_N, 0.0, 0.0);
}

TEST(stats_loss_of_contact)
{
    size_t n = 1000;
    double x[1000], f[1000], raw[1000];
    ole_force_stats s;
    fill_record(n, 115.0, 30.0, 0.1, x, f);
    for (size_t i = 0; i < n; i++) raw[i] = f[i];
    /* in the window [0, 49.95] (500 samples): 12 zeros and 3 negatives (penetration < 0) */
    for (size_t i = 100; i < 112; i++) raw[i] = 0.0;
    raw[300] = raw[301] = raw[302] = -1e-9;
    raw[700] = 0.0;   /* outside the window */
    CHECK(ole_force_stats_compute(x, raw, f, n, 0.0, 49.95, &s) == OLE_OK);
    CHECK(s.n == 500);
    CHECK_CLOSE(s.loss_pct, 100.0 * 15.0 / 500.0, 1e-12);
    CHECK_CLOSE(s.mean_N, 115.0, 1e-12);   /* the filtered force is untouched */
}

TEST(stats_two_pass_accuracy)
{
    /* a large offset with a small sine: a one-pass sum of squares loses all digits */
    size_t n = 1000;
    double x[1000], f[1000];
    ole_force_stats s;
    fill_record(n, 1e9, 1.0, 1.0, x, f);
    CHECK(ole_force_stats_compute(x, f, f, n, 0.0, 1e9, &s) == OLE_OK);
    CHECK_REL(s.mean_N, 1e9, 1e-15);
    CHECK_REL(s.std_N, 1.0 / sqrt(2.0), 1e-6);
}

TEST(stats_bad_input)
{
    double x[3] = { 0.0, 1.0, 2.0 }, f[3] = { 1.0, 2.0, 3.0 };
    ole_force_stats s;
    CHECK(ole_force_stats_compute(x, f, f, 0, 0.0, 10.0, &s) == OLE_EINPUT);
    CHECK(s.n == 0 && isnan(s.mean_N));
    CHECK(ole_force_stats_compute(x, f, f, 3, 5.0, 10.0, &s) == OLE_EINPUT);   /* empty window */
    CHECK(ole_force_stats_compute(x, f, f, 3, 2.0, 1.0, &s) == OLE_EINPUT);
    CHECK(ole_force_stats_compute(x, NULL, f, 3, 0.0, 10.0, &s) == OLE_EINPUT);
    CHECK(ole_force_stats_compute(x, f, f, 3, 0.0, 10.0, NULL) == OLE_EINPUT);
    CHECK(ole_force_stats_compute(x, f, f, 3, 0.0, 10.0, &s) == OLE_OK);
    CHECK_CLOSE(s.mean_N, 2.0, 1e-15);
    CHECK_CLOSE(s.std_N, sqrt(2.0 / 3.0), 1e-15);
}
