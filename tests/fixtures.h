/* fixtures.h: descriptions built in code for the unit tests (no model file). */
#ifndef OLE_FIXTURES_H
#define OLE_FIXTURES_H
#include "olesim.h"
/* the EN 50318:2002 reference case as models/en50318_2002.yaml describes it, but with
 * 0.5 m elements (4791 unknowns, as in docs/commands.md) and tolerances rtol 1e-5, atol 1e-7 m */
void fx_reference(ole_desc *d);
/* one span of length L, no droppers: contact wire (T, rho, EI) between fixed ends;
 * the messenger is made very stiff and light so its modes lie far above */
void fx_single_wire(ole_desc *d, double L, double T, double rho, double EI);
/* n_spans uniform spans of the reference type */
void fx_reference_spans(ole_desc *d, int n_spans);
ole_model *fx_compile(const ole_desc *d);
/* max |a - b| and max |a| over n values */
double fx_max_abs_diff(const double *a, const double *b, size_t n);
double fx_max_abs(const double *a, size_t n);
/* spectral peaks of a sampled signal (fs Hz), e.g. the free response of a pantograph */
/* |DFT| of x at f_hz (the limit of infinite zero padding) */
double fx_dft_mag(const double *x, size_t n, double fs, double f_hz);
/* x - mean(x) times a Hann window, in place */
void fx_hann_detrend(double *x, size_t n);
/* the k strongest local maxima of |DFT| in (f_lo, f_hi), each refined by golden section,
 * ascending in frequency; NAN where there are fewer than k */
void fx_spectral_peaks(const double *x, size_t n, double fs, double f_lo, double f_hi, int k, double *pk);
#endif
