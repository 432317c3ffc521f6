/* fixtures.c: test descriptions built in code (see fixtures.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <stdio.h>
#include "fixtures.h"
#include "test.h"

static void base(ole_desc *d, int n_spans)
{
    static const double xd[9] = { 5, 10.5, 17, 23.5, 30, 36.5, 43, 49.5, 55 };
    memset(d, 0, sizeof *d);
    snprintf(d->name, sizeof d->name, "fixture");
    d->n_spans = n_spans;
    d->spans = calloc((size_t)n_spans, sizeof *d->spans);
    for (int s = 0; s < n_spans; s++) {
        ole_span_def *sp = &d->spans[s];
        sp->length_m = 60;
        sp->mast_height_m = 6.5;
        sp->n_droppers = 9;
        for (int k = 0; k < 9; k++) { sp->dropper_x_m[k] = xd[k]; sp->dropper_len_m[k] = NAN; }
    }
    d->last_mast_height_m = 6.5;
    d->encumbrance_m = 1.2;
    d->contact = (ole_wire_def){ 20000, 1.35, 195 };
    d->messenger = (ole_wire_def){ 16000, 1.07, 100 };
    d->dropper_stiffness_N_m = 1e5;
    d->steady_arm_mass_kg = 1.0;
    d->rayleigh_alpha_1_s = 0.0125;
    d->rayleigh_beta_s = 1e-4;
    d->gravity_m_s2 = 9.81;
    d->n_panto = 1;
    ole_panto_def *p = &d->panto[0];
    p->n_masses = 2;
    p->mass_kg[0] = 7.2; p->mass_kg[1] = 15;
    p->k_N_m[0] = 4200;  p->k_N_m[1] = 50;
    p->c_Ns_m[0] = 10;   p->c_Ns_m[1] = 90;
    p->static_force_N = 120;
    p->static_force_mass = 1;
    p->contact_stiffness_N_m = 5e4;
    d->speed_kmh = 250;
    d->end_x_m = NAN;
    d->sample_hz = 1000;
    d->window_m[0] = 240; d->window_m[1] = 360;
    d->cutoff_hz = 20;
    d->element_max_m = 0.5;
    d->rtol = 1e-5;
    d->atol_m = 1e-7;
}

void fx_reference(ole_desc *d) { base(d, 10); }
void fx_reference_spans(ole_desc *d, int n_spans)
{
    base(d, n_spans);
    double L = 60.0 * n_spans;
    if (d->window_m[1] > L) { d->window_m[0] = 0; d->window_m[1] = L; }
}

void fx_single_wire(ole_desc *d, double L, double T, double rho, double EI)
{
    base(d, 1);
    d->spans[0].length_m = L;
    d->spans[0].n_droppers = 0;
    d->contact = (ole_wire_def){ T, rho, EI };
    d->messenger = (ole_wire_def){ 1e6, 0.01, 0 };
    d->window_m[0] = 0; d->window_m[1] = L;
}

void fx_stitch(ole_desc *d, double before_m, double after_m, int nd, const double *x_m, double T, double rho, double EI)
{
    int i = d->n_xwires++;
    ole_xwire_def *x = &d->xwires[i];
    memset(x, 0, sizeof *x);
    snprintf(x->name, sizeof x->name, "stitch");
    x->role = OLE_ROLE_STITCH;
    x->wire = (ole_wire_def){ T, rho, EI };
    x->before_m = before_m;
    x->after_m = after_m;
    x->n_droppers = nd;
    for (int k = 0; k < nd; k++) x->dropper_m[k] = x_m[k];
    x->droppers = (ole_dropper_def){ d->dropper_stiffness_N_m, d->dropper_axial_stiffness_N, d->dropper_mass_kg_m,
                                     d->clamp_contact_kg, d->clamp_messenger_kg };
    for (int s = 1; s < d->n_spans; s++) d->spans[s].stitch_mask |= 1u << i;
}

void fx_twin(ole_desc *d, double share)
{
    int i = d->n_xwires++;
    ole_xwire_def *x = &d->xwires[i];
    memset(x, 0, sizeof *x);
    snprintf(x->name, sizeof x->name, "contact_b");
    x->role = OLE_ROLE_CONTACT;
    d->contact.tension_N *= share;
    d->contact.mass_kg_m *= share;
    d->contact.EI_Nm2 *= share;
    x->wire = d->contact;
    for (int p = 0; p < d->n_panto; p++) d->panto[p].contact_stiffness_N_m *= share;
}

int fx_simulate(const ole_model *m, const ole_run_opts *o, ole_results *r)
{
    char err[OLE_ERRLEN];
    memset(r, 0, sizeof *r);
    int rc = ole_simulate(m, o, r, err, sizeof err);
    if (rc) printf("    simulate failed: %s\n", err);
    return rc;
}

double fx_max_abs_diff(const double *a, const double *b, size_t n)
{
    double w = 0;
    for (size_t k = 0; k < n; k++) w = fmax(w, fabs(a[k] - b[k]));
    return w;
}

double fx_max_abs(const double *a, size_t n)
{
    double w = 0;
    for (size_t k = 0; k < n; k++) w = fmax(w, fabs(a[k]));
    return w;
}

/* a linear case (moving constant force, no dropper slackens): with every mode kept (LAPACK, n
 * modes) the modal run is the same equations in another basis and agrees with the full run to
 * the integration tolerance, for IDA, CVODE (against the full IDA) and Newmark */
void fx_check_modal_all_modes(const ole_desc *d, const char *what)
{
    ole_model *m = fx_compile(d);
    CHECK(m != NULL);
    if (!m) return;
    char err[OLE_ERRLEN];
    ole_modes b;
    int rc = ole_modes_compute(m, m->n_dof, 0, &b, err, sizeof err);
    CHECK(rc == 0);
    if (rc) { printf("    %s\n", err); ole_model_free(m); return; }
    CHECK(b.n_modes == m->n_dof && b.dense);
    ole_results rf, rm;
    for (int integ = 0; integ < 3; integ++) {
        static const int kinds[3] = { OLE_INT_IDA, OLE_INT_CVODE, OLE_INT_NEWMARK };
        ole_run_opts o;
        ole_run_opts_default(d, &o);
        o.moving_force = 1;
        o.rtol = 1e-8;
        o.atol_m = 1e-11;
        if (kinds[integ] == OLE_INT_NEWMARK) { o.integrator = OLE_INT_NEWMARK; o.newmark_dt_s = 2.5e-4; }
        CHECK(fx_simulate(m, &o, &rf) == 0);         /* CVODE: the full reference is IDA */
        o.reduction = OLE_RED_MODAL;
        o.n_modes = b.n_modes;
        o.modes = &b;
        o.integrator = kinds[integ];
        CHECK(fx_simulate(m, &o, &rm) == 0);
        size_t ns = rf.n_samples;
        CHECK(rm.n_samples == ns);
        long ev = 0;
        for (int k = 0; k < OLE_EV_KINDS; k++) ev += rf.ev_count[k] + rm.ev_count[k];
        CHECK(ev == 0);                           /* linear: no dropper went slack */
        double wmax = fx_max_abs(rf.wire_m, ns), dw = fx_max_abs_diff(rf.wire_m, rm.wire_m, ns);
        double umax = fx_max_abs(rf.uplift_m, ns * (size_t)m->n_masts);
        double du = fx_max_abs_diff(rf.uplift_m, rm.uplift_m, ns * (size_t)m->n_masts);
        NOTE("%s%s, %d modes: wire at the contact point max %.3f mm, modal - full max %.2e mm; "
             "masts max %.4f mm, difference %.2e mm; steps full %ld, modal %ld",
             what, integ == 0 ? "IDA" : integ == 1 ? "CVODE" : "Newmark", rm.n_modes, 1e3 * wmax, 1e3 * dw, 1e3 * umax, 1e3 * du,
             rf.steps, rm.steps);
        CHECK(wmax > 1e-3);
        /* IDA / CVODE: rtol 1e-8 on mm-sized displacements; Newmark: the same fixed step and
         * method on both sides, so only round-off and the stopping test separate them */
        double tol = kinds[integ] == OLE_INT_NEWMARK ? 1e-8 : 2e-5;
        CHECK(dw < tol * wmax);
        CHECK(du < tol * wmax);
        ole_results_free(&rf);
        ole_results_free(&rm);
    }
    ole_modes_free(&b);
    ole_model_free(m);
}


ole_model *fx_compile(const ole_desc *d)
{
    ole_model *m = NULL;
    char err[OLE_ERRLEN];
    if (ole_model_compile(d, &m, err, sizeof err)) printf("    compile failed: %s\n", err);
    return m;
}

/* ---------------------------------------------------------------- spectral peaks */
/* (moved from tests/test_dynamics.c, generalised from two peaks to k) */

/* a rotating phasor keeps it O(n) */
double fx_dft_mag(const double *x, size_t n, double fs, double f_hz)
{
    double th = 2 * OLE_PI * f_hz / fs, c = cos(th), s = sin(th);
    double pr = 1, pi = 0, re = 0, im = 0;
    for (size_t k = 0; k < n; k++) {
        re += x[k] * pr;
        im -= x[k] * pi;
        double t = pr * c - pi * s;
        pi = pr * s + pi * c;
        pr = t;
    }
    return hypot(re, im);
}

void fx_hann_detrend(double *x, size_t n)
{
    double mean = 0;
    for (size_t k = 0; k < n; k++) mean += x[k] / (double)n;
    for (size_t k = 0; k < n; k++) x[k] = (x[k] - mean) * (0.5 - 0.5 * cos(2 * OLE_PI * (double)k / (double)(n - 1)));
}

/* golden-section search for the spectral peak in [a, b] */
static double refine_peak(const double *x, size_t n, double fs, double a, double b)
{
    const double g = 0.5 * (sqrt(5.0) - 1);
    double c = b - g * (b - a), e = a + g * (b - a);
    double fc = fx_dft_mag(x, n, fs, c), fe = fx_dft_mag(x, n, fs, e);
    while (b - a > 1e-7) {
        if (fc > fe) { b = e; e = c; fe = fc; c = b - g * (b - a); fc = fx_dft_mag(x, n, fs, c); }
        else { a = c; c = e; fc = fe; e = a + g * (b - a); fe = fx_dft_mag(x, n, fs, e); }
    }
    return 0.5 * (a + b);
}

#define FX_MAX_PEAKS 16
void fx_spectral_peaks(const double *x, size_t n, double fs, double f_lo, double f_hi, int k, double *pk)
{
    double df = 0.25 * fs / (double)n;   /* a quarter of the bin: 4x zero padding */
    int m = (int)((f_hi - f_lo) / df), at[FX_MAX_PEAKS];
    double *a = malloc(sizeof *a * (size_t)(m > 0 ? m : 1)), best[FX_MAX_PEAKS];
    if (k > FX_MAX_PEAKS) k = FX_MAX_PEAKS;
    for (int j = 0; j < k; j++) { best[j] = 0; at[j] = -1; }
    for (int i = 0; i < m; i++) a[i] = fx_dft_mag(x, n, fs, f_lo + df * i);
    for (int i = 1; i + 1 < m; i++) {
        if (!(a[i] > a[i - 1] && a[i] >= a[i + 1]) || !(a[i] > best[k - 1])) continue;
        int j = k - 1;                   /* insert into the descending list of the k largest */
        while (j > 0 && a[i] > best[j - 1]) { best[j] = best[j - 1]; at[j] = at[j - 1]; j--; }
        best[j] = a[i];
        at[j] = i;
    }
    for (int j = 0; j < k; j++)
        pk[j] = at[j] < 0 ? NAN : refine_peak(x, n, fs, f_lo + df * (at[j] - 1), f_lo + df * (at[j] + 1));
    for (int i = 1; i < k; i++)          /* ascending (NAN last) */
        for (int j = i; j > 0 && (isnan(pk[j - 1]) || pk[j - 1] > pk[j]) && !isnan(pk[j]); j--) {
            double t = pk[j]; pk[j] = pk[j - 1]; pk[j - 1] = t;
        }
    free(a);
}
