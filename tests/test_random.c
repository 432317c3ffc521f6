/* test_random.c: the random inputs against their definitions: the generator (xoshiro256**'s
 * published first outputs, Gaussian moments), the PSD's exact integrals, the spectral
 * representation's variance over many seeds (within 3 % of the PSD's integral over the band) and
 * its Welch spectrum (within 10 % per octave inside the band, nothing outside), a zero PSD giving
 * the deterministic model bit for bit, the construction errors in the statics, the pantograph's
 * closed-form transmissibility under sinusoidal base motion with the head free (Newmark, IDA and
 * the modal Newmark; a contact spring of 1e-6 N/m leaves the head free), and the sample statistics (percentiles, 1/sqrt(N) interval, Wilson). */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "test.h"
#include "fixtures.h"
#include "olesim.h"
#include "numeric/random.h"
#include "post/sample_stats.h"

TEST(random_xoshiro_reference_outputs)
{
    /* the first outputs of xoshiro256** from the state {1, 2, 3, 4} (Blackman & Vigna's reference
     * code, computed independently in Python for this test) */
    ole_rng r = { { 1, 2, 3, 4 } };
    CHECK(ole_rng_next(&r) == 11520ull);
    CHECK(ole_rng_next(&r) == 0ull);
    CHECK(ole_rng_next(&r) == 1509978240ull);
    CHECK(ole_rng_next(&r) == 1215971899390074240ull);
    ole_rng a, b;
    ole_rng_seed(&a, 42, 1);                       /* splitmix64 seeding (same Python) */
    CHECK(ole_rng_next(&a) == 0x30425e2a3dc334ull);
    ole_rng_seed(&a, 42, 1);
    ole_rng_seed(&b, 42, 2);
    CHECK(ole_rng_next(&a) != ole_rng_next(&b));   /* streams differ */
}

TEST(random_gauss_moments)
{
    ole_rng r;
    ole_rng_seed(&r, 7, 3);
    double s1 = 0, s2 = 0, s4 = 0;
    int n = 200000;
    for (int i = 0; i < n; i++) { double g = ole_rng_gauss(&r); s1 += g; s2 += g * g; s4 += g * g * g * g; }
    CHECK_CLOSE(s1 / n, 0.0, 0.01);          /* sd of the mean: 1 / sqrt(n) = 0.0022 */
    CHECK_CLOSE(s2 / n, 1.0, 0.015);
    CHECK_CLOSE(s4 / n, 3.0, 0.08);          /* kurtosis of a normal */
}

static ole_psd_def rational(double A, double wr, double wc, double l0, double l1)
{
    ole_psd_def p = { .kind = OLE_PSD_RATIONAL, .A_m_rad = A, .omega_r_rad_m = wr, .omega_c_rad_m = wc };
    p.wavelength_m[0] = l0;
    p.wavelength_m[1] = l1;
    return p;
}

/* Simpson on [a, b] with n (even) intervals, in log Omega */
static double simpson_log(const ole_psd_def *p, double a, double b, int n)
{
    double la = log(a), h = (log(b) - la) / n, s = 0;
    for (int i = 0; i <= n; i++) {
        double w = exp(la + i * h), f = ole_psd_eval(p, w) * w;
        s += f * (i == 0 || i == n ? 1 : i % 2 ? 4 : 2);
    }
    return s * h / 3;
}

TEST(random_psd_integrals_exact)
{
    ole_psd_def p = rational(4.032e-7, 0.0206, 0.8246, 1.0, 100.0);
    double lo = 2 * OLE_PI / 100.0, hi = 2 * OLE_PI;
    CHECK_REL(ole_psd_integral(&p, lo, hi), simpson_log(&p, lo, hi, 20000), 1e-9);
    ole_psd_def q = rational(1e-6, 0.3, 0.3, 1.0, 100.0);           /* Omega_r = Omega_c */
    CHECK_REL(ole_psd_integral(&q, lo, hi), simpson_log(&q, lo, hi, 20000), 1e-9);
    /* a table of S = c Omega^-2.5 (points at 1, 4, 20, 100 m) is that power law exactly, log-log */
    double lam[4] = { 1, 4, 20, 100 }, om[4], S[4];
    for (int k = 0; k < 4; k++) { om[3 - k] = 2 * OLE_PI / lam[k]; }
    for (int k = 0; k < 4; k++) S[k] = 3e-7 * pow(om[k], -2.5);
    ole_psd_def t = { .kind = OLE_PSD_TABLE, .n_table = 4, .table_omega_rad_m = om, .table_S = S, .wavelength_m = { 1, 100 } };
    CHECK_REL(ole_psd_eval(&t, 0.5), 3e-7 * pow(0.5, -2.5), 1e-12);
    double exact = 3e-7 * (pow(lo, -1.5) - pow(hi, -1.5)) / 1.5;
    CHECK_REL(ole_psd_integral(&t, lo, hi), exact, 1e-12);
    CHECK_REL(ole_psd_sigma_m(&t), sqrt(exact), 1e-12);
}

/* a forward DFT by the inverse one: X = conj(IDFT(conj x)) */
static void fft_forward(int64_t n, double *re, double *im)
{
    for (int64_t i = 0; i < n; i++) im[i] = -im[i];
    ole_fft_inverse(n, re, im);
    for (int64_t i = 0; i < n; i++) im[i] = -im[i];
}

TEST(random_fft_against_direct_sum)
{
    int n = 64;
    double re[64], im[64], x[64];
    for (int i = 0; i < n; i++) { x[i] = sin(0.3 * i) + 0.1 * i; re[i] = x[i]; im[i] = 0; }
    ole_fft_inverse(n, re, im);
    double err = 0;
    for (int k = 0; k < n; k++) {
        double complex s = 0;
        for (int j = 0; j < n; j++) s += x[j] * cexp(2 * OLE_PI * I * j * k / n);
        err = fmax(err, cabs(s - (re[k] + I * im[k])));
    }
    CHECK(err < 1e-10);   /* sums of size ~200 */
}

TEST(random_profile_variance_over_seeds)
{
    /* 200 profiles of 1000 m: the mean of their mean squares against the PSD's integral over the band */
    ole_psd_def p = rational(4.032e-7, 0.0206, 0.8246, 1.0, 100.0);
    int64_t n = 16001;
    double dx = 1000.0 / (double)(n - 1), *h = malloc(sizeof *h * (size_t)n), mean = 0;
    int nf = 0, seeds = 200;
    for (int s = 0; s < seeds; s++) {
        CHECK(ole_psd_realize(&p, s, OLE_STREAM_PROFILE, n, dx, h, NULL, &nf) == OLE_OK);
        double ss = 0;
        for (int64_t k = 0; k < n; k++) ss += h[k] * h[k];
        mean += ss / (double)n / seeds;
    }
    double var = ole_psd_integral(&p, 2 * OLE_PI / 100.0, 2 * OLE_PI);
    NOTE("mean square over %d seeds %.4g m^2, PSD integral %.4g m^2 (%+.2f %%), %d frequencies", seeds, mean, var,
         100 * (mean / var - 1), nf);
    CHECK_REL(mean, var, 0.03);
    CHECK(nf >= 1000);         /* enough frequencies: the period is at least twice the line */
    /* the same seed, the same profile; another seed, another */
    double *g = malloc(sizeof *g * (size_t)n);
    ole_psd_realize(&p, 5, OLE_STREAM_PROFILE, n, dx, h, NULL, NULL);
    ole_psd_realize(&p, 5, OLE_STREAM_PROFILE, n, dx, g, NULL, NULL);
    CHECK(!memcmp(h, g, sizeof *h * (size_t)n));
    ole_psd_realize(&p, 6, OLE_STREAM_PROFILE, n, dx, g, NULL, NULL);
    CHECK(memcmp(h, g, sizeof *h * (size_t)n));
    /* the derivative: against central differences */
    double *dh = malloc(sizeof *dh * (size_t)n), e = 0, m = 0;
    ole_psd_realize(&p, 5, OLE_STREAM_PROFILE, n, dx, h, dh, NULL);
    for (int64_t k = 1; k + 1 < n; k++) { e = fmax(e, fabs((h[k + 1] - h[k - 1]) / (2 * dx) - dh[k])); m = fmax(m, fabs(dh[k])); }
    CHECK(e < 0.02 * m);
    free(h); free(g); free(dh);
}

TEST(random_profile_welch_spectrum)
{
    /* Welch (Hann, 256 m segments, half overlap) averaged over 40 profiles of 2000 m: its power per
     * octave against the PSD's, inside the band [0.5, 20] m; outside it, next to nothing */
    ole_psd_def p = rational(1e-6, 0.1, 2.0, 0.5, 20.0);
    double dx = 0.0625, Ls = 256.0;
    int64_t n = (int64_t)(2000.0 / dx) + 1, m = (int64_t)(Ls / dx);
    double *h = malloc(sizeof *h * (size_t)n), *re = malloc(sizeof *re * (size_t)m), *im = malloc(sizeof *im * (size_t)m);
    double *P = calloc((size_t)m / 2 + 1, sizeof *P), wss = 0;
    for (int64_t i = 0; i < m; i++) { double w = 0.5 - 0.5 * cos(2 * OLE_PI * i / m); wss += w * w; }
    int segs = 0;
    for (int s = 0; s < 40; s++) {
        ole_psd_realize(&p, 100 + s, OLE_STREAM_PROFILE, n, dx, h, NULL, NULL);
        for (int64_t a = 0; a + m <= n; a += m / 2, segs++) {
            for (int64_t i = 0; i < m; i++) { re[i] = h[a + i] * (0.5 - 0.5 * cos(2 * OLE_PI * i / m)); im[i] = 0; }
            fft_forward(m, re, im);
            for (int64_t j = 1; j < m / 2; j++) P[j] += (re[j] * re[j] + im[j] * im[j]);
        }
    }
    double dw = 2 * OLE_PI / Ls, scale = 2.0 * dx / (2 * OLE_PI * wss) / segs;   /* one-sided, per rad/m */
    double lo = 2 * OLE_PI / 20.0, hi = 2 * OLE_PI / 0.5, worst = 0, in = 0, out = 0;
    for (double a = lo; a * 2 <= hi * 1.0001; a *= 2) {
        double est = 0;
        for (int64_t j = 1; j < m / 2; j++) { double w = j * dw; if (w >= a && w < 2 * a) est += P[j] * scale * dw; }
        double ex = ole_psd_integral(&p, a, 2 * a);
        worst = fmax(worst, fabs(est / ex - 1));
    }
    for (int64_t j = 1; j < m / 2; j++) {
        double w = j * dw, e = P[j] * scale * dw;
        if (w >= lo && w <= hi) in += e; else if (w < lo / 2 || w > 2 * hi) out += e;
    }
    NOTE("Welch over %d segments: worst octave %.1f %%; power beyond an octave outside the band %.2g of the band's",
         segs, 100 * worst, out / in);
    CHECK(worst < 0.10);
    CHECK(out < 1e-3 * in);
    free(h); free(re); free(im); free(P);
}

/* the reference line's statics and the compiled model's arrays */
static int same_model(const ole_model *a, const ole_model *b)
{
    int same = a->n_nodes == b->n_nodes && a->n_droppers == b->n_droppers && a->n_dof == b->n_dof;
    same = same && !memcmp(a->y_static, b->y_static, sizeof *a->y_static * 2 * (size_t)a->n_nodes);
    for (int i = 0; same && i < a->n_droppers; i++)
        same = a->droppers[i].length_m == b->droppers[i].length_m && a->droppers[i].static_force_N == b->droppers[i].static_force_N;
    return same && !memcmp(a->K.val, b->K.val, sizeof *a->K.val * (size_t)a->K.nnz);
}

TEST(random_zero_psd_is_the_deterministic_model)
{
    ole_desc d, z;
    char err[OLE_ERRLEN];
    const char *sets[] = { "catenary.random_geometry.seed=9", "catenary.random_geometry.psd.A_m_rad=0",
                           "catenary.random_geometry.psd.omega_r_rad_m=0.05", "catenary.random_geometry.psd.omega_c_rad_m=1",
                           "catenary.random_geometry.wavelength_m=[1, 100]", "simulation.integrator=newmark" };
    CHECK(ole_desc_load("tests/cli/small.yaml", sets + 5, 1, &d, err, sizeof err) == OLE_OK);
    CHECK(ole_desc_load("tests/cli/small.yaml", sets, 6, &z, err, sizeof err) == OLE_OK);
    ole_model *a = fx_compile(&d), *b = fx_compile(&z);
    CHECK(a && b && b->rg && b->rg->sigma_m == 0.0 && same_model(a, b));
    ole_run_opts o;
    ole_results ra, rb;
    ole_run_opts_default(&a->desc, &o);
    CHECK(ole_simulate(a, &o, &ra, err, sizeof err) == OLE_OK && ole_postprocess(a, &ra, err, sizeof err) == OLE_OK);
    CHECK(ole_simulate(b, &o, &rb, err, sizeof err) == OLE_OK && ole_postprocess(b, &rb, err, sizeof err) == OLE_OK);
    CHECK(!memcmp(ra.force_N, rb.force_N, sizeof *ra.force_N * ra.n_samples));
    CHECK(ra.stats[0].std_N == rb.stats[0].std_N);
    ole_results_free(&ra); ole_results_free(&rb);
    ole_model_free(a); ole_model_free(b);
    ole_desc_free(&d); ole_desc_free(&z);
}

TEST(random_construction_errors_in_statics)
{
    /* a dropper made 10 mm long lowers the contact wire there by about 10 mm less the line's give;
     * the design profile is met at every dropper; support errors move the messenger's supports */
    ole_desc d;
    char err[OLE_ERRLEN];
    const char *sets[] = { "catenary.random_geometry.seed=3", "catenary.random_geometry.psd.A_m_rad=4e-7",
                           "catenary.random_geometry.psd.omega_r_rad_m=0.05", "catenary.random_geometry.psd.omega_c_rad_m=1",
                           "catenary.random_geometry.wavelength_m=[2, 100]" };
    ole_desc i0;
    CHECK(ole_desc_load("tests/cli/small.yaml", NULL, 0, &i0, err, sizeof err) == OLE_OK);
    ole_model *ideal = fx_compile(&i0);
    CHECK(ole_desc_load("tests/cli/small.yaml", sets, 5, &d, err, sizeof err) == OLE_OK);
    ole_model *m = fx_compile(&d);
    double worst = 0, rms = 0;
    for (int i = 0; m && ideal && i < m->n_droppers; i++) {   /* design: the profile at every dropper */
        int c = m->droppers[i].node_c;
        double dev = m->y_static[2 * c] - ideal->y_static[2 * c], u = m->droppers[i].x_m / m->rg->dx_m;
        int64_t k = (int64_t)u;
        double want = (1 - (u - k)) * m->rg->h_m[k] + (u - k) * m->rg->h_m[k + 1];
        worst = fmax(worst, fabs(dev - want));
        rms += want * want;
    }
    NOTE("design: the static contact wire at the droppers meets the profile to %.3g mm (profile RMS %.2f mm)", worst * 1e3,
         m ? sqrt(rms / m->n_droppers) * 1e3 : NAN);
    CHECK(worst < 2e-4);
    ole_desc c;
    const char *cs[] = { "catenary.random_geometry.seed=3", "catenary.random_geometry.psd.A_m_rad=4e-7",
                         "catenary.random_geometry.psd.omega_r_rad_m=0.05", "catenary.random_geometry.psd.omega_c_rad_m=1",
                         "catenary.random_geometry.wavelength_m=[2, 100]", "catenary.random_geometry.apply=construction" };
    CHECK(ole_desc_load("tests/cli/small.yaml", cs, 6, &c, err, sizeof err) == OLE_OK);
    ole_model *mc = fx_compile(&c);
    double corr = 0, s1 = 0, s2 = 0;
    for (int i = 0; mc && i < mc->n_droppers; i++) {            /* construction: the same profile, given way to */
        int n = mc->droppers[i].node_c;
        double dev = mc->y_static[2 * n] - ideal->y_static[2 * n], want = m->y_static[2 * n] - ideal->y_static[2 * n];
        corr += dev * want; s1 += dev * dev; s2 += want * want;
    }
    NOTE("construction against design at the droppers: RMS %.2f against %.2f mm, correlation %.3f", sqrt(s1 / 10) * 1e3,
         sqrt(s2 / 10) * 1e3, corr / sqrt(s1 * s2));
    CHECK(corr / sqrt(s1 * s2) > 0.5 && s1 < s2);   /* the line gives way: correlated, and smaller */
    ole_model_free(m); ole_model_free(mc); ole_model_free(ideal);
    ole_desc_free(&d); ole_desc_free(&c); ole_desc_free(&i0);
}

/* ---------------------------------------------------------------- base excitation */
typedef struct { double m[2], k[2], c[2]; } chain2;

/* |head / base| of a two-mass chain (head 0 free, mass 1 on the base) at w rad/s */
static double complex transmissibility(const chain2 *p, double w)
{
    double complex a = -w * w * p->m[0] + p->k[0] + I * w * p->c[0], k0 = p->k[0] + I * w * p->c[0];
    double complex b = -w * w * p->m[1] + p->k[0] + p->k[1] + I * w * (p->c[0] + p->c[1]), kb = p->k[1] + I * w * p->c[1];
    /* [a, -k0; -k0, b] [z0; z1] = [0; kb zb] */
    return k0 * kb / (a * b - k0 * k0);
}

/* amplitude and phase of the head's sinusoid at f over t >= t0 (least squares with a constant) */
static double complex fit_sine(const double *t, const double *y, size_t n, double f, double t0)
{
    double A[3][3] = { { 0 } }, b[3] = { 0 };
    for (size_t k = 0; k < n; k++) {
        if (t[k] < t0) continue;
        double v[3] = { sin(2 * OLE_PI * f * t[k]), cos(2 * OLE_PI * f * t[k]), 1 };
        for (int i = 0; i < 3; i++) { b[i] += v[i] * y[k]; for (int j = 0; j < 3; j++) A[i][j] += v[i] * v[j]; }
    }
    for (int c = 0; c < 3; c++)
        for (int r = c + 1; r < 3; r++) {
            double q = A[r][c] / A[c][c];
            for (int j = 0; j < 3; j++) A[r][j] -= q * A[c][j];
            b[r] -= q * b[c];
        }
    double x[3];
    for (int r = 2; r >= 0; r--) { x[r] = b[r]; for (int j = r + 1; j < 3; j++) x[r] -= A[r][j] * x[j]; x[r] /= A[r][r]; }
    return x[0] + I * x[1];   /* y = a sin + b cos: amplitude |a + i b| */
}

TEST(random_base_transmissibility_head_free)
{
    const chain2 ch = { { 7.2, 15.0 }, { 4200, 2000 }, { 40, 90 } };
    const double fz[] = { 0.7, 2.5, 6.0 }, zb = 0.01;   /* Hz; base amplitude 10 mm */
    const int integ[4][2] = { { OLE_INT_NEWMARK, OLE_RED_NONE }, { OLE_INT_IDA, OLE_RED_NONE }, { OLE_INT_NEWMARK, OLE_RED_MODAL },
                              { OLE_INT_CVODE, OLE_RED_MODAL } };
    const char *names[4] = { "newmark", "ida", "modal newmark", "modal cvode" };
    char err[OLE_ERRLEN];
    const char *sets[] = { "pantographs.0.stiffness_N_m=[4200, 2000]", "pantographs.0.damping_Ns_m=[40, 90]",
                           "pantographs.0.static_force_N=1e-9", "pantographs.0.contact_stiffness_N_m=1e-6",
                           "simulation.speed_kmh=36", "simulation.window_m=[0, 120]" };
    for (int fi = 0; fi < 3; fi++) {
        double f = fz[fi], w = 2 * OLE_PI * f;
        double complex H = transmissibility(&ch, w);
        for (int q = 0; q < 4; q++) {
            if (q % 2 && fi != 1) continue;   /* IDA and CVODE at one frequency (slower) */
            ole_desc d;
            CHECK(ole_desc_load("tests/cli/small.yaml", sets, 6, &d, err, sizeof err) == OLE_OK);
            ole_base_def *b = &d.panto[0].base;
            b->kind = OLE_BASE_TIME;
            b->n = (int)(13.0 / 0.002) + 1;
            b->s = malloc(sizeof *b->s * (size_t)b->n);
            b->z_m = malloc(sizeof *b->z_m * (size_t)b->n);
            for (int k = 0; k < b->n; k++) { b->s[k] = 0.002 * k; b->z_m[k] = zb * sin(w * b->s[k]); }
            ole_model *m = fx_compile(&d);
            ole_run_opts o;
            ole_results r;
            ole_run_opts_default(&m->desc, &o);
            o.integrator = integ[q][0];
            o.reduction = integ[q][1];
            o.n_modes = 60;
            o.rtol = 1e-7;
            o.atol_m = 1e-9;
            int rc = ole_simulate(m, &o, &r, err, sizeof err);
            CHECK(rc == OLE_OK);
            if (rc) { NOTE("%s", err); ole_model_free(m); ole_desc_free(&d); continue; }
            double fmin = INFINITY;
            for (size_t k = 0; k < r.n_samples; k++) fmin = fmin < -r.force_N[k] ? fmin : -r.force_N[k];
            fmin = -fmin;   /* the largest contact force */
            double complex Z = fit_sine(r.t_s, r.head_m, r.n_samples, f, r.simulated_s - 4.0);
            double amp = cabs(Z) / zb, want = cabs(H);
            NOTE("base %.1f Hz, %s: head / base %.5f, closed form %.5f (%+.3f %%); no contact: max force %g N", f, names[q], amp,
                 want, 100 * (amp / want - 1), fmin);
            CHECK(fmin < 1e-6);                  /* a contact spring of 1e-6 N/m: the head is free */
            CHECK_REL(amp, want, 0.005);
            ole_results_free(&r);
            ole_model_free(m);
            ole_desc_free(&d);
        }
    }
}

TEST(random_base_on_a_route_over_position)
{
    /* the same sinusoid as a table over the pantograph's position, on the model run as a one-section
     * route (the route's own base motion, shared by its sections) */
    const chain2 ch = { { 7.2, 15.0 }, { 4200, 2000 }, { 40, 90 } };
    const double f = 2.5, w = 2 * OLE_PI * f, zb = 0.01, v = 10.0;
    char err[OLE_ERRLEN];
    const char *sets[] = { "pantographs.0.stiffness_N_m=[4200, 2000]", "pantographs.0.damping_Ns_m=[40, 90]",
                           "pantographs.0.static_force_N=1e-9", "pantographs.0.contact_stiffness_N_m=1e-6",
                           "simulation.speed_kmh=36", "simulation.window_m=[0, 120]" };
    ole_route rt;
    CHECK(ole_route_load("tests/cli/small.yaml", sets, 6, &rt, err, sizeof err) == OLE_OK);
    ole_base_def *b = &rt.d.panto[0].base;
    b->kind = OLE_BASE_POSITION;
    b->n = 1301;
    b->s = malloc(sizeof *b->s * (size_t)b->n);
    b->z_m = malloc(sizeof *b->z_m * (size_t)b->n);
    for (int k = 0; k < b->n; k++) { b->s[k] = -5.0 + 0.1 * k; b->z_m[k] = zb * sin(w * b->s[k] / v); }
    ole_route_opts o;
    ole_route_opts_default(&rt, &o);
    o.o.integrator = OLE_INT_NEWMARK;
    o.no_plots = 1;
    ole_route_results res;
    CHECK(ole_route_simulate(&rt, &o, &res, err, sizeof err) == OLE_OK);
    double complex Z = fit_sine(res.t_s, res.head_m, res.n_samples, f, res.simulated_s - 4.0);
    double want = cabs(transmissibility(&ch, w));
    NOTE("route, base over position at %.1f Hz: head / base %.5f, closed form %.5f", f, cabs(Z) / zb, want);
    CHECK_REL(cabs(Z) / zb, want, 0.005);
    ole_route_results_free(&res);
    ole_route_free(&rt);
}

/* ---------------------------------------------------------------- sample statistics */
TEST(random_sample_stats)
{
    double x[5] = { 3, 1, 4, 1, 5 }, s[5];
    ole_sample_stats st;
    ole_sample_stats_compute(x, 5, s, &st);
    CHECK_CLOSE(st.mean, 2.8, 1e-12);
    CHECK_CLOSE(st.p50, 3.0, 1e-12);
    CHECK_CLOSE(st.p5, 1.0, 1e-12);                 /* type 7: h = 0.2, between 1 and 1 */
    CHECK_CLOSE(st.p95, 4.8, 1e-12);                /* h = 3.8: 4 + 0.8 (5 - 4) */
    CHECK_CLOSE(st.sd, sqrt(3.2), 1e-12);
    CHECK_CLOSE(st.ci95[1] - st.mean, 2.776445 * sqrt(3.2) / sqrt(5.0), 1e-9);
    CHECK_CLOSE(ole_t975(60), 2.000298, 2e-5);      /* tables: t(0.975, 60) = 2.000298 */
    CHECK_CLOSE(ole_t975(200), 1.971896, 2e-5);
    double lo, hi;
    ole_wilson95(8, 10, &lo, &hi);                  /* Wilson (1927): 8 of 10 -> [0.4902, 0.9433] */
    CHECK_CLOSE(lo, 0.4902, 1e-4);
    CHECK_CLOSE(hi, 0.9433, 1e-4);
    ole_wilson95(10, 10, &lo, &hi);
    CHECK(hi > 1.0 - 1e-12 && fabs(lo - 10.0 / (10.0 + 1.959964 * 1.959964)) < 1e-6);   /* k = n: lo = n / (n + z^2) */
    /* the interval of the mean shrinks as 1 / sqrt(N): mean half-width over 400 repetitions */
    ole_rng r;
    ole_rng_seed(&r, 11, 5);
    double hw[3] = { 0 }, *v = malloc(sizeof *v * 1600), *sc = malloc(sizeof *sc * 1600);
    int N[3] = { 100, 400, 1600 };
    for (int q = 0; q < 3; q++)
        for (int rep = 0; rep < 400; rep++) {
            for (int i = 0; i < N[q]; i++) v[i] = 30 + 4 * ole_rng_gauss(&r);
            ole_sample_stats_compute(v, (size_t)N[q], sc, &st);
            hw[q] += (st.ci95[1] - st.ci95[0]) / 2 / 400;
        }
    NOTE("half-width of the 95 %% interval: %.4f, %.4f, %.4f for N = 100, 400, 1600", hw[0], hw[1], hw[2]);
    CHECK_REL(hw[1] / hw[0], 0.5 * ole_t975(399) / ole_t975(99), 0.02);
    CHECK_REL(hw[2] / hw[1], 0.5 * ole_t975(1599) / ole_t975(399), 0.02);
    free(v); free(sc);
}
