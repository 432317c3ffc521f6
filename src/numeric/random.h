/* random.h: reproducible random numbers and random height profiles (random.c): a 64-bit
 * generator (xoshiro256**, seeded by splitmix64 from a seed and a stream number), uniform and
 * Gaussian draws, a plain radix-2 FFT, and the spectral representation of a profile with a
 * one-sided PSD (ole_psd_def) over a band.  The same seed gives the same numbers on every
 * machine: nothing here depends on the CPU's vector units or on a planner. */
#ifndef OLE_RANDOM_H
#define OLE_RANDOM_H
#include <stdint.h>
#include "olesim.h"

/* streams: one per kind of error, so that adding one kind leaves the others' draws as they were */
enum { OLE_STREAM_PROFILE = 1, OLE_STREAM_DROPPER_LENGTH = 2, OLE_STREAM_SUPPORT_HEIGHT = 3,
       OLE_STREAM_DROPPER_POSITION = 4, OLE_STREAM_BASE = 16 /* + pantograph index */ };

typedef struct { uint64_t s[4]; } ole_rng;
void ole_rng_seed(ole_rng *r, int64_t seed, uint64_t stream);
uint64_t ole_rng_next(ole_rng *r);
/* uniform in [0, 1) with 53 random bits */
double ole_rng_uniform(ole_rng *r);
/* standard normal (Box-Muller, one value per pair of uniforms) */
double ole_rng_gauss(ole_rng *r);

/* in place, n a power of two: x_k = sum_j X_j exp(+2 pi i j k / n) (unscaled inverse DFT); -1 for an n that
 * is not a power of two, -2 out of memory (the data untouched) */
int ole_fft_inverse(int64_t n, double *re, double *im);

/* S(Omega) (m^2/(rad/m)); 0 outside a table's range */
double ole_psd_eval(const ole_psd_def *p, double omega_rad_m);
/* integral of S over [lo, hi] (rad/m), exact for both forms (a table's segments are power laws) */
double ole_psd_integral(const ole_psd_def *p, double lo, double hi);
/* the profile's standard deviation the PSD gives over its band: sqrt(integral over the band) (m) */
double ole_psd_sigma_m(const ole_psd_def *p);

/* A realization h(x_k), x_k = k dx (k < n), of the spectral representation
 *   h(x) = sum_j a_j cos(Omega_j x + phi_j),  Omega_j = j dOmega,  a_j^2 / 2 = integral of S over bin j
 * (the bins [Omega_j -+ dOmega/2] cut to the band), phi_j uniform in [0, 2 pi) from the stream
 * (seed, stream), dOmega = 2 pi / (M dx) with M the power of two >= 2 n: the profile's period is at
 * least twice its length, so it does not repeat over it.  dh (may be NULL): dh/dx.  *n_freq (may be
 * NULL): the frequencies in the band.  OLE_ENUM when out of memory. */
int ole_psd_realize(const ole_psd_def *p, int64_t seed, uint64_t stream, int64_t n, double dx, double *h, double *dh,
                    int *n_freq);

#endif
