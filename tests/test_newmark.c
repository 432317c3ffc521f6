/* test_newmark.c: the fixed-step Newmark / HHT integrator (integrate_newmark.c):
 * undamped two-mass pantograph frequencies on a rigid wire against det(K - w^2 M) = 0,
 * exact energy conservation of average acceleration on a linear undamped free response
 * (and dissipation with HHT alpha < 0), and the EN 50318 statistics of the reference
 * model against IDA. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "test.h"
#include "fixtures.h"
#include "system/system.h"

static double wall_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int nm_run(const ole_model *m, ole_run_opts *o, ole_results *r, double *wall)
{
    char err[OLE_ERRLEN];
    double t0 = wall_s();
    int rc = ole_simulate(m, o, r, err, sizeof err);
    if (wall) *wall = wall_s() - t0;
    if (rc) printf("    simulate failed: %s\n", err);
    if (!rc && ole_postprocess(m, r, err, sizeof err)) { printf("    postprocess failed: %s\n", err); rc = -1; }
    return rc;
}

/* |Hann-windowed DFT| of x at f_hz */
static double dft_mag(const double *x, size_t n, double fs, double f_hz)
{
    double th = 2 * OLE_PI * f_hz / fs, c = cos(th), s = sin(th), pr = 1, pi = 0, re = 0, im = 0;
    for (size_t k = 0; k < n; k++) {
        double w = 0.5 - 0.5 * cos(2 * OLE_PI * (double)k / (double)(n - 1));
        re += w * x[k] * pr;
        im -= w * x[k] * pi;
        double t = pr * c - pi * s;
        pi = pr * s + pi * c;
        pr = t;
    }
    return hypot(re, im);
}

/* spectral peak of x in [a, b] (coarse scan, then golden section) */
static double peak(const double *x, size_t n, double fs, double a, double b)
{
    double df = 0.25 * fs / (double)n, best = -1, at = a;
    for (double f = a; f <= b; f += df) {
        double v = dft_mag(x, n, fs, f);
        if (v > best) { best = v; at = f; }
    }
    const double g = 0.5 * (sqrt(5.0) - 1);
    a = at - df; b = at + df;
    double c = b - g * (b - a), e = a + g * (b - a), fc = dft_mag(x, n, fs, c), fe = dft_mag(x, n, fs, e);
    while (b - a > 1e-7) {
        if (fc > fe) { b = e; e = c; fe = fc; c = b - g * (b - a); fc = dft_mag(x, n, fs, c); }
        else { a = c; c = e; fc = fe; e = a + g * (b - a); fe = dft_mag(x, n, fs, e); }
    }
    return 0.5 * (a + b);
}

/* ---------------------------------------------------------------- (1) frequencies */
TEST(newmark_two_mass_frequencies)
{
    const double T_S = 4.0, KMH = 0.01;
    ole_desc d;
    fx_reference_spans(&d, 1);
    d.start_x_m = 0;
    d.speed_kmh = KMH;
    d.end_x_m = KMH / 3.6 * T_S;
    d.integrator = OLE_INT_NEWMARK;
    ole_panto_def *p = &d.panto[0];
    p->c_Ns_m[0] = p->c_Ns_m[1] = 0;
    double m1 = p->mass_kg[0], m2 = p->mass_kg[1], k1 = p->k_N_m[0], k2 = p->k_N_m[1], kc = p->contact_stiffness_N_m;
    double a = m1 * m2, b = -(m1 * (k1 + k2) + m2 * (k1 + kc)), c = (k1 + kc) * (k1 + k2) - k1 * k1;
    double f1 = sqrt((-b - sqrt(b * b - 4 * a * c)) / (2 * a)) / (2 * OLE_PI);
    double f2 = sqrt((-b + sqrt(b * b - 4 * a * c)) / (2 * a)) / (2 * OLE_PI);
    ole_model *m = fx_compile(&d);
    ole_run_opts o;
    ole_results r;
    if (!m) { CHECK(0); ole_desc_free(&d); return; }
    ole_run_opts_default(&d, &o);
    o.allow_short_window = 1;   /* a short run from rest: the window is not its subject */
    o.panto_z0_m = 1e-3;
    o.newmark_dt_s = 1e-3;
    if (nm_run(m, &o, &r, NULL)) { CHECK(0); ole_model_free(m); ole_desc_free(&d); return; }
    size_t n = r.n_samples;
    double *x = calloc(n, sizeof *x), mean = 0, fmn = INFINITY;
    CHECK(x && n > 3000);
    if (!x || n <= 3000) { free(x); ole_results_free(&r); ole_model_free(m); ole_desc_free(&d); return; }
    for (size_t k = 0; k < n; k++) mean += r.force_N[k] / (double)n, fmn = fmin(fmn, r.force_N[k]);
    for (size_t k = 0; k < n; k++) x[k] = r.force_N[k] - mean;
    double g1 = peak(x, n, r.sample_hz, 0.5, 0.5 * (f1 + f2)), g2 = peak(x, n, r.sample_hz, 0.5 * (f1 + f2), 50);
    double e1 = g1 / f1 - 1, e2 = g2 / f2 - 1, wire = 0;
    for (size_t k = 0; k < n; k++) wire = fmax(wire, fabs(r.wire_m[k]));
    CHECK(fmn > 0);                                  /* contact kept: linear */
    CHECK(r.ev_count[OLE_EV_CONTACT_LOSS] == 0);
    CHECK(fabs(e1) < 5e-3);
    CHECK(fabs(e2) < 5e-3);
    CHECK(r.steps == (long)(n - 1));                  /* 1 ms steps, 1 kHz output */
    NOTE("h = 1 ms: f = %.4f, %.4f Hz, closed form %.4f, %.4f Hz (rel. errors %.1e, %.1e; "
         "(w h)^2/12 = %.1e, %.1e); wire moves up to %.1e m", g1, g2, f1, f2, e1, e2,
         pow(2 * OLE_PI * f1 * 1e-3, 2) / 12, pow(2 * OLE_PI * f2 * 1e-3, 2) / 12, wire);
    free(x);
    ole_results_free(&r);
    ole_model_free(m);
    ole_desc_free(&d);
}

/* ---------------------------------------------------------------- (2) energy */
/* E = 1/2 v'Mv + 1/2 u'Ku + sum 1/2 m zd^2 + sum 1/2 k (z_{i+1} - z_i)^2 + 1/2 kc pen^2 - Fc0 z_head:
 * the undamped linear system's first integral (droppers absent, contact kept) */
typedef struct { ole_system s; double *w, e0, dev, last; int n_calls, lost; } energy_ctx;

static double energy(energy_ctx *c, double t, const double *y)
{
    const ole_system *s = &c->s;
    const ole_model *m = s->m;
    const ole_panto_def *pd = &m->desc.panto[0];
    int n = s->n, P = s->P;
    double e = 0;
    ole_csc_mul(&m->M, y + n, c->w);
    for (int i = 0; i < n; i++) e += 0.5 * y[n + i] * c->w[i];
    ole_csc_mul(&m->K, y, c->w);
    for (int i = 0; i < n; i++) e += 0.5 * y[i] * c->w[i];
    const double *z = y + 2 * n, *zd = y + 2 * n + P;
    for (int i = 0; i < P; i++) {
        double dz = (i + 1 < P ? z[i + 1] : 0) - z[i];
        e += 0.5 * pd->mass_kg[i] * zd[i] * zd[i] + 0.5 * pd->k_N_m[i] * dz * dz;
    }
    ole_contact ct;
    ole_system_contact(s, 0, t, y, &ct);
    c->lost |= !(ct.pen_m > 0);
    return e + 0.5 * pd->contact_stiffness_N_m * ct.pen_m * ct.pen_m - s->fc0_N[0] * z[0];
}

static void on_step(double t, const double *y, void *ctx)
{
    energy_ctx *c = ctx;
    double e = energy(c, t, y);
    c->dev = fmax(c->dev, fabs(e - c->e0));
    c->last = e;
    c->n_calls++;
}

/* a 10 m pinned contact wire, no damping, pantograph at 2.25 m (it stays there: 1e-9 km/h) */
static int energy_run(double alpha, energy_ctx *c, double *e_end)
{
    const double KMH = 1e-9, T_S = 2.0;
    ole_desc d;
    fx_single_wire(&d, 10, 20000, 1.35, 195);
    d.rayleigh_alpha_1_s = d.rayleigh_beta_s = 0;
    d.panto[0].c_Ns_m[0] = d.panto[0].c_Ns_m[1] = 0;
    d.start_x_m = 2.25;
    d.speed_kmh = KMH;
    d.end_x_m = d.start_x_m + KMH / 3.6 * T_S;
    d.integrator = OLE_INT_NEWMARK;
    ole_model *m = fx_compile(&d);
    int rc = -1;
    if (!m) { ole_desc_free(&d); return -1; }
    ole_run_opts o;
    ole_run_opts_default(&d, &o);
    o.allow_short_window = 1;   /* a short run from rest: the window is not its subject */
    o.panto_z0_m = 1e-3;
    o.hht_alpha = alpha;
    o.newmark_step_fn = on_step;
    o.newmark_step_ctx = c;
    char err[OLE_ERRLEN];
    memset(c, 0, sizeof *c);
    if (!ole_system_init(&c->s, m, &o, err, sizeof err) && (c->w = malloc(sizeof(double) * (size_t)c->s.n))) {
        double *y0 = calloc((size_t)c->s.N, sizeof *y0);
        for (int i = 0; i < c->s.P; i++) y0[2 * c->s.n + i] = o.panto_z0_m;
        c->e0 = c->last = energy(c, 0, y0);
        free(y0);
        ole_results r;
        rc = nm_run(m, &o, &r, NULL);
        if (!rc) ole_results_free(&r);
        *e_end = c->last;
    }
    free(c->w);
    ole_system_free(&c->s);
    ole_model_free(m);
    ole_desc_free(&d);
    return rc;
}

TEST(newmark_energy_conserved)
{
    energy_ctx c;
    double e_end;
    if (energy_run(0.0, &c, &e_end)) { CHECK(0); return; }
    double e0 = c.e0, ref = fabs(e0);
    CHECK(!c.lost);                      /* contact kept throughout: the system is linear */
    CHECK(c.n_calls >= 1999);
    CHECK(c.dev <= 1e-6 * ref);
    NOTE("average acceleration, h = 1 ms, %d steps: E0 = %.6g J, max |E - E0| = %.2e J (%.1e relative)",
         c.n_calls, e0, c.dev, c.dev / ref);
    /* HHT alpha = -0.1: numerical dissipation (of the high wire modes mostly) */
    if (energy_run(-0.1, &c, &e_end)) { CHECK(0); return; }
    CHECK(!c.lost);
    CHECK(e_end < 0.9 * e0);
    NOTE("HHT alpha = -0.1: E falls from %.6g to %.6g J in 2 s", e0, e_end);
}

/* ---------------------------------------------------------------- (3) against IDA */
TEST(newmark_reference_vs_ida)
{
    ole_desc d;
    fx_reference(&d);
    d.end_x_m = 360;             /* shortened: the full line (7.2 s) takes IDA alone > 12 s */
    ole_model *m = fx_compile(&d);
    if (!m) { CHECK(0); ole_desc_free(&d); return; }
    ole_run_opts o;
    ole_results ri, rn;
    double wi, wn;
    ole_run_opts_default(&d, &o);
    o.speed_kmh = 300;
    o.rtol = 1e-5;
    o.atol_m = 1e-7;
    o.integrator = OLE_INT_IDA;
    if (nm_run(m, &o, &ri, &wi)) { CHECK(0); ole_model_free(m); ole_desc_free(&d); return; }
    o.integrator = OLE_INT_NEWMARK;
    o.newmark_dt_s = 5e-4;
    if (nm_run(m, &o, &rn, &wn)) { CHECK(0); ole_results_free(&ri); ole_model_free(m); ole_desc_free(&d); return; }
    const ole_force_stats *a = &rn.stats[0], *b = &ri.stats[0];
    CHECK(a->n == b->n && a->n > 1000);
    CHECK_CLOSE(a->mean_N, b->mean_N, 1.0);
    CHECK_CLOSE(a->std_N, b->std_N, 1.0);
    CHECK_CLOSE(a->max_N, b->max_N, 1.0);
    CHECK_CLOSE(a->min_N, b->min_N, 1.0);
    CHECK_CLOSE(rn.uplift_max_m, ri.uplift_max_m, 1e-3);
    CHECK(rn.ev_count[OLE_EV_DROPPER_SLACK] > 0);
    CHECK(rn.factorizations >= 2 && rn.factorizations <= 2 + rn.ev_count[OLE_EV_DROPPER_SLACK] + rn.ev_count[OLE_EV_DROPPER_TAUT]);
    NOTE("300 km/h to x = 360 m, Newmark h = 0.5 ms - IDA (rtol 1e-5): mean %+.3f, std %+.3f, max %+.3f, min %+.3f N, "
         "stat. max %+.3f, stat. min %+.3f N, uplift %+.3f mm",
         a->mean_N - b->mean_N, a->std_N - b->std_N, a->max_N - b->max_N, a->min_N - b->min_N,
         a->stat_max_N - b->stat_max_N, a->stat_min_N - b->stat_min_N, 1e3 * (rn.uplift_max_m - ri.uplift_max_m));
    NOTE("Newmark: %ld steps, %ld factorizations, %ld residuals, %.2f s wall (%.2f simulated s per s); "
         "IDA %.2f s wall; events slack/taut %ld/%ld (IDA %ld/%ld)", rn.steps, rn.factorizations, rn.res_evals,
         wn, rn.simulated_s / wn, wi, rn.ev_count[OLE_EV_DROPPER_SLACK], rn.ev_count[OLE_EV_DROPPER_TAUT],
         ri.ev_count[OLE_EV_DROPPER_SLACK], ri.ev_count[OLE_EV_DROPPER_TAUT]);
    ole_results_free(&ri);
    ole_results_free(&rn);
    ole_model_free(m);
    ole_desc_free(&d);
}

/* ---------------------------------------------------------------- (4) the caller's floating-point mode */
/* ole_simulate flushes subnormal numbers to zero inside its time loop (src/integrate/run.c) and must
 * give the caller back the mode it had: subnormals still exist after a run. */
TEST(simulate_restores_floating_point_mode)
{
    ole_desc d;
    fx_reference_spans(&d, 1);
    d.start_x_m = 0;
    d.end_x_m = 10;
    d.integrator = OLE_INT_NEWMARK;
    ole_model *m = fx_compile(&d);
    if (!m) { CHECK(0); ole_desc_free(&d); return; }
    ole_run_opts o;
    ole_results r;
    ole_run_opts_default(&d, &o);
    o.allow_short_window = 1;   /* a short run from rest: the window is not its subject */
    volatile double tiny = 1e-300;
    double before = tiny * 1e-10;               /* 1e-310: subnormal */
    CHECK(before > 0 && before < 2.3e-308);
    int rc = nm_run(m, &o, &r, NULL);
    CHECK(rc == 0);
    if (!rc) ole_results_free(&r);
    double after = tiny * 1e-10;
    CHECK(memcmp(&after, &before, sizeof after) == 0);   /* bits: a comparison would itself see the mode */
    NOTE("1e-300 * 1e-10 = %g before and %g after a run", before, after);
    ole_model_free(m);
    ole_desc_free(&d);
}
