/* filter.c: zero-phase low-pass filters of the contact force, EN 50318:2002
 * "Processing of results" (docs/en50318-2002.md, row "filter"):
 * the default FFT filter of the whole record (components above fc removed),
 * and the optional forward-backward Butterworth (cascaded biquads, bilinear
 * transform with prewarping).  FFTW's planner is not thread safe: plans are made
 * and destroyed under one mutex (fftw_execute itself is), so filters may run in
 * several threads. */
#include <limits.h>
#include <pthread.h>
#include <stdint.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <fftw3.h>
#include "olesim.h"

#define OLE_PI 3.14159265358979323846
#define BUTTER_MAX_ORDER 16
#define BUTTER_MAX_SEC ((BUTTER_MAX_ORDER + 1) / 2)

/* ------------------------------------------------------------------ FFT */

/* zero every bin whose frequency k fs / n exceeds fc, and scale by 1/n
 * (FFTW transforms are unnormalised) */
static void fft_mask(fftw_complex *X, size_t n, double fs_hz, double fc_hz)
{
    size_t nbins = n / 2 + 1;
    double scale = 1.0 / (double)n;
    for (size_t k = 0; k < nbins; k++) {
        double f = (double)k * fs_hz / (double)n;
        double g = f > fc_hz ? 0.0 : scale;
        X[k][0] *= g;
        X[k][1] *= g;
    }
}

static int fft_args_ok(const double *x, size_t n, double fs_hz, double fc_hz, const double *out)
{
    if (n > 0 && (!x || !out)) return 0;
    if (!(fs_hz > 0.0) || !isfinite(fs_hz)) return 0;
    if (!(fc_hz >= 0.0) || isnan(fc_hz)) return 0;   /* +inf: keep everything */
    return n <= (size_t)INT_MAX;                      /* FFTW's 1-d size is an int */
}

static pthread_mutex_t planner_lock = PTHREAD_MUTEX_INITIALIZER;

int ole_lowpass_fft(const double *x, size_t n, double fs_hz, double fc_hz, double *out)
{
    if (!fft_args_ok(x, n, fs_hz, fc_hz, out)) return OLE_EINPUT;
    if (n == 0) return OLE_OK;
    if (n == 1) { out[0] = x[0]; return OLE_OK; }   /* only the mean (0 Hz) exists */

    double *buf = fftw_malloc(sizeof *buf * n);
    fftw_complex *X = fftw_malloc(sizeof *X * (n / 2 + 1));
    fftw_plan fwd = NULL, inv = NULL;
    int rc = OLE_ENUM;
    if (!buf || !X) goto done;
    /* plan first (FFTW_ESTIMATE does not touch the arrays, but be safe),
     * then copy: x is never written, so out may alias it */
    pthread_mutex_lock(&planner_lock);
    fwd = fftw_plan_dft_r2c_1d((int)n, buf, X, FFTW_ESTIMATE);
    inv = fftw_plan_dft_c2r_1d((int)n, X, buf, FFTW_ESTIMATE);
    pthread_mutex_unlock(&planner_lock);
    if (!fwd || !inv) goto done;
    memcpy(buf, x, sizeof *buf * n);
    fftw_execute(fwd);
    fft_mask(X, n, fs_hz, fc_hz);
    fftw_execute(inv);   /* c2r overwrites X, which is no longer needed */
    memcpy(out, buf, sizeof *out * n);
    rc = OLE_OK;
done:
    pthread_mutex_lock(&planner_lock);
    if (fwd) fftw_destroy_plan(fwd);
    if (inv) fftw_destroy_plan(inv);
    pthread_mutex_unlock(&planner_lock);
    fftw_free(buf);
    fftw_free(X);
    return rc;
}

/* ------------------------------------------------------------ Butterworth */
/* Design: analogue prototype poles of order N, grouped as conjugate pairs
 * s^2 + 2 a s + 1 with a = sin((2k+1) pi / 2N) (plus s + 1 for odd N),
 * mapped by s = (z - 1) / (K (z + 1)) with K = tan(pi fc / fs): the bilinear
 * transform prewarped so the digital -3 dB point is exactly fc.  Each section
 * has unit gain at 0 Hz.  Sections run in transposed direct form II.
 *
 * Edge handling (chosen): the record is extended at each end by an odd
 * reflection about its end sample (x[-i] = 2 x[0] - x[i]), which keeps value
 * and slope continuous, over pad = 3 L samples with L = ceil(fs / fc) (one
 * period at the cutoff, the extent of the impulse response's main lobe),
 * capped at n - 1.  Each pass also starts every section in its steady state
 * for a constant input equal to the first sample it sees, so a constant
 * record comes out unchanged and the start-up transient is only what the
 * reflection's curvature excites; it decays inside the padding.  Forward then
 * backward: magnitude |H|^2 (so -6 dB at fc), zero phase. */

typedef struct { double b0, b1, b2, a1, a2; } biquad;

static biquad biquad_pair(double K, double a)
{
    double K2 = K * K, d = 1.0 + 2.0 * a * K + K2;
    biquad s = { K2 / d, 2.0 * K2 / d, K2 / d, 2.0 * (K2 - 1.0) / d, (1.0 - 2.0 * a * K + K2) / d };
    return s;
}

static biquad biquad_real(double K)
{
    double d = 1.0 + K;
    biquad s = { K / d, K / d, 0.0, (K - 1.0) / d, 0.0 };
    return s;
}

/* fills sec[], returns the number of sections */
static int butter_design(double fs_hz, double fc_hz, int order, biquad *sec)
{
    double K = tan(OLE_PI * fc_hz / fs_hz);
    int ns = 0;
    for (int k = 0; k < order / 2; k++)
        sec[ns++] = biquad_pair(K, sin((2.0 * k + 1.0) * OLE_PI / (2.0 * order)));
    if (order % 2) sec[ns++] = biquad_real(K);
    return ns;
}

/* one pass in place over y[0..m), step +1 or -1 (backward), steady start */
static void sos_pass(const biquad *sec, int ns, double *y, size_t m, int backward)
{
    double z1[BUTTER_MAX_SEC], z2[BUTTER_MAX_SEC];
    double u = backward ? y[m - 1] : y[0];
    for (int j = 0; j < ns; j++) {
        const biquad *s = &sec[j];
        double g = (s->b0 + s->b1 + s->b2) / (1.0 + s->a1 + s->a2);   /* DC gain, ~1 */
        z1[j] = (g - s->b0) * u;
        z2[j] = (s->b2 - s->a2 * g) * u;
        u *= g;
    }
    for (size_t i = 0; i < m; i++) {
        size_t p = backward ? m - 1 - i : i;
        double v = y[p];
        for (int j = 0; j < ns; j++) {
            const biquad *s = &sec[j];
            double w = s->b0 * v + z1[j];
            z1[j] = s->b1 * v - s->a1 * w + z2[j];
            z2[j] = s->b2 * v - s->a2 * w;
            v = w;
        }
        y[p] = v;
    }
}

/* e[0..n+2 pad): odd reflection of x about both end samples */
static void pad_odd(const double *x, size_t n, size_t pad, double *e)
{
    for (size_t i = 0; i < pad; i++) {
        e[pad - 1 - i] = 2.0 * x[0] - x[i + 1];
        e[pad + n + i] = 2.0 * x[n - 1] - x[n - 2 - i];
    }
    memcpy(e + pad, x, sizeof *e * n);
}

static int butter_args_ok(const double *x, size_t n, double fs_hz, double fc_hz, int order, const double *out)
{
    if (n > 0 && (!x || !out)) return 0;
    if (!(fs_hz > 0.0) || !isfinite(fs_hz)) return 0;
    if (!(fc_hz > 0.0) || !(fc_hz < 0.5 * fs_hz)) return 0;   /* strictly below Nyquist */
    return order >= 1 && order <= BUTTER_MAX_ORDER;
}

int ole_lowpass_butter(const double *x, size_t n, double fs_hz, double fc_hz, int order, double *out)
{
    if (!butter_args_ok(x, n, fs_hz, fc_hz, order, out)) return OLE_EINPUT;
    if (n == 0) return OLE_OK;
    if (n == 1) { out[0] = x[0]; return OLE_OK; }   /* unit DC gain, steady start */

    biquad sec[BUTTER_MAX_SEC];
    int ns = butter_design(fs_hz, fc_hz, order, sec);
    double L = ceil(fs_hz / fc_hz);
    size_t pad = 3.0 * L < (double)(n - 1) ? (size_t)(3.0 * L) : n - 1;
    if (n > SIZE_MAX / (3 * sizeof(double))) return OLE_EINPUT;   /* buffer size overflows */
    double *e = malloc(sizeof *e * (n + 2 * pad));
    if (!e) return OLE_ENUM;
    pad_odd(x, n, pad, e);
    sos_pass(sec, ns, e, n + 2 * pad, 0);
    sos_pass(sec, ns, e, n + 2 * pad, 1);
    memcpy(out, e + pad, sizeof *out * n);
    free(e);
    return OLE_OK;
}

int ole_lowpass_desc(const ole_desc *d, const double *x, size_t n, double fs_hz, double *out)
{
    return d->filter == OLE_FILTER_BUTTER ? ole_lowpass_butter(x, n, fs_hz, d->cutoff_hz, 4, out)
                                          : ole_lowpass_fft(x, n, fs_hz, d->cutoff_hz, out);
}
