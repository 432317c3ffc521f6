/* generator.c: the height-error generator's figures (make bench-montecarlo): for the profile of
 * models/en50318_2002_as_built.yaml (the rational PSD, sigma 5 mm over [1, 120] m) on 600 m of
 * line, the mean of the realized profiles' mean squares over 400 seeds against the PSD's integral,
 * the Welch spectrum of 200 profiles (Hann, 200 m segments, half overlap) against the input PSD,
 * point by point and per octave, and one realization.  Writes OUT-psd.csv (omega_rad_m,
 * input_m2_rad_m, welch_m2_rad_m), OUT-octaves.csv, OUT-profile.csv (x_m,height_mm) and prints
 * a summary. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"
#include "numeric/random.h"

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "bench/results/generator";
    ole_psd_def p = { .kind = OLE_PSD_RATIONAL, .A_m_rad = 1.8166e-6, .omega_r_rad_m = 0.05, .omega_c_rad_m = 1.0,
                      .wavelength_m = { 1.0, 120.0 } };
    double L = 600.0, dx = 1.0 / 16.0, Ls = 200.0;
    int64_t n = (int64_t)(L / dx) + 1, m = 4096;          /* 256 m segments at dx */
    Ls = (double)m * dx;
    double *h = malloc(sizeof *h * (size_t)n), *re = malloc(sizeof *re * (size_t)m), *im = malloc(sizeof *im * (size_t)m);
    double *P = calloc((size_t)m / 2 + 1, sizeof *P), wss = 0, ms = 0;
    char path[4096];
    if (!h || !re || !im || !P) return 1;
    for (int64_t i = 0; i < m; i++) { double w = 0.5 - 0.5 * cos(2 * OLE_PI * i / m); wss += w * w; }
    int segs = 0, seeds = 400;
    for (int s = 0; s < seeds; s++) {
        if (ole_psd_realize(&p, s, OLE_STREAM_PROFILE, n, dx, h, NULL, NULL)) return 1;
        double ss = 0;
        for (int64_t k = 0; k < n; k++) ss += h[k] * h[k];
        ms += ss / (double)n / seeds;
        if (s == 0) {
            snprintf(path, sizeof path, "%s-profile.csv", out);
            FILE *f = fopen(path, "w");
            if (!f) return 1;
            fputs("x_m,height_mm\n", f);
            for (int64_t k = 0; k < n; k++) fprintf(f, "%.4f,%.5f\n", k * dx, h[k] * 1e3);
            fclose(f);
        }
        if (s >= 200) continue;
        for (int64_t a = 0; a + m <= n; a += m / 2, segs++) {   /* Welch: forward DFT as conj(IDFT(conj)) */
            for (int64_t i = 0; i < m; i++) { re[i] = h[a + i] * (0.5 - 0.5 * cos(2 * OLE_PI * i / m)); im[i] = 0; }
            ole_fft_inverse(m, re, im);
            for (int64_t j = 1; j < m / 2; j++) P[j] += re[j] * re[j] + im[j] * im[j];
        }
    }
    double dw = 2 * OLE_PI / Ls, scale = 2.0 * dx / (2 * OLE_PI * wss) / segs;
    double lo = 2 * OLE_PI / p.wavelength_m[1], hi = 2 * OLE_PI / p.wavelength_m[0];
    snprintf(path, sizeof path, "%s-psd.csv", out);
    FILE *f = fopen(path, "w");
    if (!f) return 1;
    fputs("omega_rad_m,input_m2_rad_m,welch_m2_rad_m\n", f);
    for (int64_t j = 1; j < m / 2; j++) {
        double w = j * dw;
        fprintf(f, "%.6g,%.6g,%.6g\n", w, w >= lo && w <= hi ? ole_psd_eval(&p, w) : 0.0, P[j] * scale);
    }
    fclose(f);
    snprintf(path, sizeof path, "%s-octaves.csv", out);
    f = fopen(path, "w");
    if (!f) return 1;
    fputs("omega_lo_rad_m,omega_hi_rad_m,input_m2,welch_m2,ratio\n", f);
    double worst = 0;
    double a0 = lo;
    while (a0 < 16 * dw) a0 *= 2;   /* octaves holding 16 Welch bins or more (the lowest: leakage of the Hann window) */
    for (double a = a0; a * 2 <= hi * 1.0001; a *= 2) {
        double est = 0, ex = ole_psd_integral(&p, a, 2 * a);
        for (int64_t j = 1; j < m / 2; j++) { double w = j * dw; if (w >= a && w < 2 * a) est += P[j] * scale * dw; }
        fprintf(f, "%.6g,%.6g,%.6g,%.6g,%.4f\n", a, 2 * a, ex, est, est / ex);
        worst = fmax(worst, fabs(est / ex - 1));
    }
    fclose(f);
    double var = ole_psd_integral(&p, lo, hi);
    printf("generator: PSD sigma %.4f mm over [%g, %g] m; mean square over %d seeds %.5g m^2 against %.5g (%+.3f %%); "
           "Welch over %d segments: worst octave %.2f %% (octaves from %.3g rad/m, wavelength %.1f m, to the band's end)\n",
           sqrt(var) * 1e3, p.wavelength_m[0], p.wavelength_m[1], seeds, ms, var, 100 * (ms / var - 1), segs, 100 * worst, a0,
           2 * OLE_PI / a0);
    free(h); free(re); free(im); free(P);
    return 0;
}
