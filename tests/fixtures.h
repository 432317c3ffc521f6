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
/* ole_simulate into r (zeroed first, so ole_results_free is safe after any return); the message printed on failure */
int fx_simulate(const ole_model *m, const ole_run_opts *o, ole_results *r);
/* max |a[k] - b[k]|, max |a[k]| over n values */
double fx_max_abs_diff(const double *a, const double *b, size_t n);
double fx_max_abs(const double *a, size_t n);
/* d's modal run with every mode (moving constant force: linear) against its full run, for IDA, CVODE and
 * Newmark: the same to the integration tolerance (CHECKs; what: a label of the NOTEs) */
void fx_check_modal_all_modes(const ole_desc *d, const char *what);
/* a stitch wire at every inner mast of d: its clamps before_m / after_m from the support, its droppers at
 * x_m[0..nd) from the support (the catenary's dropper stiffness), tension T, mass rho, EI */
void fx_stitch(ole_desc *d, double before_m, double after_m, int nd, const double *x_m, double T, double rho, double EI);
/* d's contact wire as twin contact wires, each with a share `share` (0.5: half) of its tension, mass and EI
 * and the pantographs' penalty stiffness scaled by the same share */
void fx_twin(ole_desc *d, double share);
/* spectral peaks of a sampled signal (fs Hz), e.g. the free response of a pantograph */
/* |DFT| of x at f_hz (the limit of infinite zero padding) */
double fx_dft_mag(const double *x, size_t n, double fs, double f_hz);
/* x - mean(x) times a Hann window, in place */
void fx_hann_detrend(double *x, size_t n);
/* the k strongest local maxima of |DFT| in (f_lo, f_hi), each refined by golden section,
 * ascending in frequency; NAN where there are fewer than k */
void fx_spectral_peaks(const double *x, size_t n, double fs, double f_lo, double f_hi, int k, double *pk);
#endif
