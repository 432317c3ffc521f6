/* random.c: reproducible random numbers and random height profiles.  Generator: xoshiro256**
 * (Blackman & Vigna 2018), its state filled by splitmix64 from (seed, stream); Gaussian by
 * Box-Muller.  Profiles: the spectral representation of Shinozuka & Deodatis (1991) with random
 * phases, evaluated on a uniform grid by an own radix-2 FFT (plain C, so a seed gives the same
 * profile on every machine); the amplitudes are the PSD's exact integral over each frequency bin,
 * so a profile's mean square is the PSD's integral over the band (docs/theory.md). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "numeric/random.h"

static uint64_t splitmix64(uint64_t *x)
{
    uint64_t z = (*x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

void ole_rng_seed(ole_rng *r, int64_t seed, uint64_t stream)
{
    uint64_t x = (uint64_t)seed ^ (stream * 0xD1B54A32D192ED03ull);
    for (int i = 0; i < 4; i++) r->s[i] = splitmix64(&x);
}

static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

uint64_t ole_rng_next(ole_rng *r)
{
    uint64_t *s = r->s, out = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;
    s[2] ^= s[0]; s[3] ^= s[1]; s[1] ^= s[2]; s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return out;
}

double ole_rng_uniform(ole_rng *r) { return (double)(ole_rng_next(r) >> 11) * 0x1.0p-53; }

double ole_rng_gauss(ole_rng *r)
{
    double u1 = 1.0 - ole_rng_uniform(r), u2 = ole_rng_uniform(r);   /* u1 in (0, 1] */
    return sqrt(-2.0 * log(u1)) * cos(2.0 * OLE_PI * u2);
}

/* ---------------------------------------------------------------- FFT */
int ole_fft_inverse(int64_t n, double *re, double *im)
{
    if (n < 1 || (n & (n - 1))) return -1;
    /* the twiddles exp(+2 pi i k / n), k < n/2, once: stage len's exp(+2 pi i k / len) is entry k n/len,
     * the same double (scaling k and len by the power of two n/len rounds alike) */
    double *tw = n > 1 ? malloc(sizeof *tw * (size_t)n) : NULL;
    if (n > 1 && !tw) return -2;
    for (int64_t k = 0; k < n / 2; k++) {
        double a = 2.0 * OLE_PI * (double)k / (double)n;
        tw[2 * k] = cos(a);
        tw[2 * k + 1] = sin(a);
    }
    for (int64_t i = 1, j = 0; i < n; i++) {          /* bit reversal */
        int64_t bit = n >> 1;
        for (; j & bit; bit >>= 1) j ^= bit;
        j ^= bit;
        if (i < j) { double t = re[i]; re[i] = re[j]; re[j] = t; t = im[i]; im[i] = im[j]; im[j] = t; }
    }
    for (int64_t len = 2; len <= n; len <<= 1) {      /* each stage block by block: memory in order */
        int64_t half = len / 2, step = 2 * (n / len);
        for (int64_t i0 = 0; i0 < n; i0 += len)
            for (int64_t k = 0; k < half; k++) {
                double wr = tw[k * step], wi = tw[k * step + 1];
                int64_t i = i0 + k, j = i + half;
                double xr = re[j] * wr - im[j] * wi, xi = re[j] * wi + im[j] * wr;
                re[j] = re[i] - xr; im[j] = im[i] - xi;
                re[i] += xr; im[i] += xi;
            }
    }
    free(tw);
    return 0;
}

/* ---------------------------------------------------------------- PSD */
static double rational(const ole_psd_def *p, double w)
{
    double wr = p->omega_r_rad_m, wc = p->omega_c_rad_m;
    return p->A_m_rad * wc * wc / ((w * w + wr * wr) * (w * w + wc * wc));
}

/* an antiderivative of the rational form */
static double rational_F(const ole_psd_def *p, double w)
{
    double wr = p->omega_r_rad_m, wc = p->omega_c_rad_m, A = p->A_m_rad;
    if (fabs(wc - wr) <= 1e-6 * wc) {              /* (w^2 + a^2)^-2 */
        double a = 0.5 * (wr + wc);
        return A * a * a * (w / (2 * a * a * (w * w + a * a)) + atan(w / a) / (2 * a * a * a));
    }
    return A * wc * wc / (wc * wc - wr * wr) * (atan(w / wr) / wr - atan(w / wc) / wc);
}

/* the table's segment k: S = S_k (w / w_k)^b on [w_k, w_k+1] */
static double seg_b(const ole_psd_def *p, int k)
{
    return log(p->table_S[k + 1] / p->table_S[k]) / log(p->table_omega_rad_m[k + 1] / p->table_omega_rad_m[k]);
}

double ole_psd_eval(const ole_psd_def *p, double w)
{
    if (p->kind == OLE_PSD_RATIONAL) return rational(p, w);
    if (p->kind != OLE_PSD_TABLE || p->n_table < 2) return 0.0;
    const double *o = p->table_omega_rad_m;
    if (!(w >= o[0] && w <= o[p->n_table - 1])) return 0.0;
    int k = 0;
    while (k + 2 < p->n_table && o[k + 1] < w) k++;
    return p->table_S[k] * pow(w / o[k], seg_b(p, k));
}

static double table_integral(const ole_psd_def *p, double lo, double hi)
{
    const double *o = p->table_omega_rad_m, *S = p->table_S;
    double sum = 0.0;
    for (int k = 0; k + 1 < p->n_table; k++) {
        double a = fmax(lo, o[k]), b = fmin(hi, o[k + 1]);
        if (!(b > a)) continue;
        double e = seg_b(p, k) + 1.0;
        if (fabs(e) < 1e-9) sum += S[k] * o[k] * log(b / a);
        else sum += S[k] * o[k] / e * (pow(b / o[k], e) - pow(a / o[k], e));
    }
    return sum;
}

double ole_psd_integral(const ole_psd_def *p, double lo, double hi)
{
    if (!(hi > lo)) return 0.0;
    if (p->kind == OLE_PSD_RATIONAL) return p->A_m_rad == 0.0 ? 0.0 : rational_F(p, hi) - rational_F(p, lo);
    if (p->kind == OLE_PSD_TABLE) return table_integral(p, lo, hi);
    return 0.0;
}

double ole_psd_sigma_m(const ole_psd_def *p)
{
    double lo = 2.0 * OLE_PI / p->wavelength_m[1], hi = 2.0 * OLE_PI / p->wavelength_m[0];
    return sqrt(fmax(0.0, ole_psd_integral(p, lo, hi)));
}

int ole_psd_realize(const ole_psd_def *p, int64_t seed, uint64_t stream, int64_t n, double dx, double *h, double *dh,
                    int *n_freq)
{
    int64_t M = 1;
    while (M < 2 * n) M <<= 1;
    double *re = calloc((size_t)M, sizeof *re), *im = calloc((size_t)M, sizeof *im), *om = NULL;
    double *ar = NULL, *ai = NULL;
    int rc = OLE_ENUM, nf = 0;
    if (!re || !im) goto done;
    double dw = 2.0 * OLE_PI / ((double)M * dx);
    double lo = 2.0 * OLE_PI / p->wavelength_m[1], hi = 2.0 * OLE_PI / p->wavelength_m[0];
    ole_rng r;
    ole_rng_seed(&r, seed, stream);
    for (int64_t j = 1; j < M / 2; j++) {
        double a = fmax(lo, (j - 0.5) * dw), b = fmin(hi, (j + 0.5) * dw);
        if (!(b > a)) continue;
        double amp = sqrt(2.0 * ole_psd_integral(p, a, b)), phi = 2.0 * OLE_PI * ole_rng_uniform(&r);
        re[j] = amp * cos(phi);
        im[j] = amp * sin(phi);
        nf++;
    }
    if (dh) {                                    /* d/dx: times i Omega_j */
        ar = malloc(sizeof *ar * (size_t)M);
        ai = malloc(sizeof *ai * (size_t)M);
        om = ar;
        if (!ar || !ai) goto done;
        for (int64_t j = 0; j < M; j++) { double w = j < M / 2 ? j * dw : 0.0; ar[j] = -w * im[j]; ai[j] = w * re[j]; }
        if (ole_fft_inverse(M, ar, ai)) goto done;
        for (int64_t k = 0; k < n; k++) dh[k] = ar[k];
    }
    if (ole_fft_inverse(M, re, im)) goto done;
    for (int64_t k = 0; k < n; k++) h[k] = re[k];
    if (n_freq) *n_freq = nf;
    rc = OLE_OK;
done:
    free(re); free(im); free(om); free(ai);
    return rc;
}
