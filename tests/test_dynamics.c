/* test_dynamics.c: dynamic runs (ole_simulate) against closed forms: a pantograph
 * on a rigid wire settles to its static force at the rate -Re l of the slowest root
 * of det(l^2 M + l C + K) = 0, and undamped oscillates at det(K - w^2 M) = 0; a force
 * moving on a pinned taut string follows Fryba's series u = sum 2F/(rho L)/(w_n^2 -
 * W_n^2) sin(n pi x/L) [sin W_n t - W_n/w_n sin w_n t]; dropper events pair up. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include "test.h"
#include "fixtures.h"

static int simulate(const ole_model *m, const ole_run_opts *o, ole_results *r)
{
    char err[OLE_ERRLEN];
    int rc = ole_simulate(m, o, r, err, sizeof err);
    if (rc) printf("    simulate failed: %s\n", err);
    return rc;
}

/* ---------------------------------------------------------------- rigid wire */
/* The contact point stays within a fraction of a millimetre of the pinned end
 * of the contact wire: there the wire is rigid (local stiffness >> kc) and level. */
#define RIGID_KMH 1e-4
/* tolerances that resolve the head-frame oscillation down to mN: IDA's RMS error
 * norm over 964 unknowns dilutes the 4 pantograph ones (x 15 looser); at
 * rtol 1e-6, atol_m 1e-8 the steps grow until BDF order 3 amplifies the mode
 * (2..6 times the physical amplitude in 5..8 s), then order 1 with 0.2 s steps
 * wipes it out (exactly 120 N after 9 s).  The decay rate error is 4.4e-3 here,
 * 8e-4 at (1e-9, 1e-13), 1.3e-4 at (1e-10, 1e-14). */
#define RIGID_RTOL 1e-8
#define RIGID_ATOL 1e-12

static void rigid_wire_desc(ole_desc *d, double duration_s)
{
    fx_reference_spans(d, 1);
    d->start_x_m = 0;
    d->end_x_m = RIGID_KMH / 3.6 * duration_s;
    d->speed_kmh = RIGID_KMH;
}

/* run the one-pantograph rigid-wire set-up, every mass displaced up by z0 */
static int rigid_wire_run(const ole_desc *d, double z0, double rtol, double atol, ole_results *r)
{
    ole_model *m = fx_compile(d);
    if (!m) return -1;
    ole_run_opts o;
    ole_run_opts_default(d, &o);
    o.allow_short_window = 1;   /* a short run from rest: the window is not its subject */
    o.panto_z0_m = z0;
    o.rtol = rtol;
    o.atol_m = atol;
    int rc = simulate(m, &o, r);
    ole_model_free(m);
    return rc;
}

static double max_abs_dev(const double *x, size_t k0, size_t k1, double ref)
{
    double w = 0;
    for (size_t k = k0; k < k1; k++) w = fmax(w, fabs(x[k] - ref));
    return w;
}

static double min_of(const double *x, size_t n)
{
    double w = INFINITY;
    for (size_t k = 0; k < n; k++) w = fmin(w, x[k]);
    return w;
}

/* roots w1 < w2 (rad/s) of det(K - w^2 M) = 0, M = diag(m1, m2),
 * K = [[k1 + kc, -k1], [-k1, k1 + k2]] */
static void two_mass_omegas(double m1, double m2, double k1, double k2, double kc, double w[2])
{
    double a = m1 * m2, b = -(m1 * (k1 + k2) + m2 * (k1 + kc)), c = (k1 + kc) * (k1 + k2) - k1 * k1;
    double q = sqrt(b * b - 4 * a * c);
    w[0] = sqrt((-b - q) / (2 * a));
    w[1] = sqrt((-b + q) / (2 * a));
}

/* det(l^2 M + l C + K) of the damped head-frame chain on kc (rigid wire) */
static double complex chain_det(const ole_panto_def *p, double complex l)
{
    double m1 = p->mass_kg[0], m2 = p->mass_kg[1], k1 = p->k_N_m[0], k2 = p->k_N_m[1];
    double c1 = p->c_Ns_m[0], c2 = p->c_Ns_m[1], kc = p->contact_stiffness_N_m;
    double complex a = m1 * l * l + c1 * l + k1 + kc, b = m2 * l * l + (c1 + c2) * l + k1 + k2, o = c1 * l + k1;
    return a * b - o * o;
}

/* eigenvalue of the damped chain near l (secant iteration) */
static double complex chain_root(const ole_panto_def *p, double complex l)
{
    double complex l0 = 1.01 * l, f0 = chain_det(p, l0), f1 = chain_det(p, l);
    for (int it = 0; it < 100 && cabs(l - l0) > 1e-13 * cabs(l); it++) {
        double complex l2 = l - f1 * (l - l0) / (f1 - f0);
        l0 = l; f0 = f1; l = l2; f1 = chain_det(p, l);
    }
    return l;
}

/* decay rate (1/s) of x - ref: least-squares line through log|x - ref| at its
 * local maxima with t in [t0, t1] */
static double decay_rate(const double *x, const double *t, size_t n, double ref, double t0, double t1)
{
    double s1 = 0, st = 0, sy = 0, stt = 0, sty = 0;
    for (size_t k = 1; k + 1 < n; k++) {
        double a = fabs(x[k - 1] - ref), b = fabs(x[k] - ref), c = fabs(x[k + 1] - ref);
        if (t[k] < t0 || t[k] > t1 || !(b > a && b >= c)) continue;
        double y = log(b);
        s1 += 1; st += t[k]; sy += y; stt += t[k] * t[k]; sty += t[k] * y;
    }
    return -(s1 * sty - st * sy) / (s1 * stt - st * st);
}

TEST(pantograph_rigid_wire_settles)
{
    ole_desc d;
    ole_results r;
    rigid_wire_desc(&d, 10.0);
    const ole_panto_def *p = &d.panto[0];
    double f0 = p->static_force_N, z0 = 1e-3;   /* < Fc0 / kc = 2.4 mm: contact is kept */
    if (rigid_wire_run(&d, z0, RIGID_RTOL, RIGID_ATOL, &r)) { CHECK(0); ole_desc_free(&d); return; }
    size_t n = r.n_samples, last = (size_t)(1.0 * r.sample_hz);
    CHECK(n > 2 * last);
    double early = max_abs_dev(r.force_N, 0, last, f0);
    double late = max_abs_dev(r.force_N, n - last, n, f0);
    CHECK_CLOSE(r.force_N[0], f0 + p->contact_stiffness_N_m * z0, 1e-6);
    CHECK(early > 20.0);
    CHECK(late < 0.1);
    CHECK(min_of(r.force_N, n) > 0);
    CHECK(r.ev_count[OLE_EV_CONTACT_LOSS] == 0);
    CHECK(max_abs_dev(r.wire_m, 0, n, 0) < 1e-7);   /* the wire is rigid there: kc * 1e-7 m = 5 mN */
    /* the slowest-decaying mode of the damped chain sets the approach */
    double w[2];
    two_mass_omegas(p->mass_kg[0], p->mass_kg[1], p->k_N_m[0], p->k_N_m[1], p->contact_stiffness_N_m, w);
    double s0 = -creal(chain_root(p, I * w[0])), s1 = -creal(chain_root(p, I * w[1]));
    double sigma = fmin(s0, s1), meas = decay_rate(r.force_N, r.t_s, n, f0, 2.0, 9.0);
    CHECK(s0 > 2 * s1);                             /* so the upper mode dominates after 2 s */
    CHECK_REL(meas, sigma, 0.01);
    NOTE("z0 = 1 mm: |Fc - %g N| up to %.1f N in the first second, %.3g N in the last; wire moves %.1e m",
         f0, early, late, max_abs_dev(r.wire_m, 0, n, 0));
    NOTE("decay rate %.5f 1/s, closed form %.5f 1/s (rel. error %.1e; the other mode %.3f 1/s)",
         meas, sigma, meas / sigma - 1, fmax(s0, s1));
    ole_results_free(&r);
    ole_desc_free(&d);
}

/* spectral peaks: fx_hann_detrend, fx_spectral_peaks (tests/fixtures.c) */

TEST(pantograph_two_mass_frequencies)
{
    ole_desc d;
    ole_results r;
    rigid_wire_desc(&d, 10.0);
    ole_panto_def *p = &d.panto[0];
    p->c_Ns_m[0] = p->c_Ns_m[1] = 0;
    double w[2];
    two_mass_omegas(p->mass_kg[0], p->mass_kg[1], p->k_N_m[0], p->k_N_m[1], p->contact_stiffness_N_m, w);
    if (rigid_wire_run(&d, 1e-3, 1e-8, 1e-10, &r)) { CHECK(0); ole_desc_free(&d); return; }
    size_t n = r.n_samples;
    double *x = malloc(sizeof *x * n), f[2];
    for (size_t k = 0; k < n; k++) x[k] = r.force_N[k];
    fx_hann_detrend(x, n);
    CHECK(min_of(r.force_N, n) > 0);   /* contact is kept: the system stays linear */
    fx_spectral_peaks(x, n, r.sample_hz, 0.5, 50.0, 2, f);
    double e0 = f[0] / (w[0] / (2 * OLE_PI)) - 1, e1 = f[1] / (w[1] / (2 * OLE_PI)) - 1;
    CHECK(fabs(e0) < 1e-4);
    CHECK(fabs(e1) < 1e-4);
    NOTE("undamped head-frame chain on kc: f = %.5f, %.5f Hz, closed form %.5f, %.5f Hz "
         "(rel. errors %.1e, %.1e)", f[0], f[1], w[0] / (2 * OLE_PI), w[1] / (2 * OLE_PI), e0, e1);
    free(x);
    ole_results_free(&r);
    ole_desc_free(&d);
}

/* ---------------------------------------------------------------- moving load */
/* Fryba's series for a constant force F moving at v on a pinned string
 * (tension T, mass rho, span L), zero initial conditions; N terms */
static double fryba_string(double x, double t, double F, double v, double T, double rho, double L, int N)
{
    double c = sqrt(T / rho), u = 0;
    for (int n = N; n >= 1; n--) {   /* smallest terms first */
        double kn = n * OLE_PI / L, wn = kn * c, Wn = kn * v;
        u += sin(kn * x) * (sin(Wn * t) - Wn / wn * sin(wn * t)) / (wn * wn - Wn * Wn);
    }
    return 2 * F / (rho * L) * u;
}

/* errors relative to the largest displacement: simulation vs series, and the
 * series with N vs N/2 terms */
typedef struct { double err_rel, ser_rel, u_max; int n_cmp; } moving_cmp;

/* run the moving force at alpha times the wave speed; compare wire_m with the series */
static int moving_load_string(double alpha, double h_m, double rtol, double atol, moving_cmp *out)
{
    const double L = 60, T = 20000, rho = 1.35;
    const int N_TERMS = 20000;
    ole_desc d;
    fx_single_wire(&d, L, T, rho, 0);
    d.rayleigh_alpha_1_s = d.rayleigh_beta_s = 0;
    d.element_max_m = h_m;
    d.start_x_m = 0;
    d.speed_kmh = alpha * sqrt(T / rho) * 3.6;
    ole_model *m = fx_compile(&d);
    if (!m) { ole_desc_free(&d); return -1; }
    ole_run_opts o;
    ole_run_opts_default(&d, &o);
    o.moving_force = 1;
    o.rtol = rtol;
    o.atol_m = atol;
    ole_results r;
    int rc = simulate(m, &o, &r);
    if (!rc) {
        double F = d.panto[0].static_force_N, v = o.speed_kmh / 3.6;
        double emax = 0, smax = 0, umax = 0;
        int nc = 0;
        for (size_t k = 0; k < r.n_samples; k += 2) {
            double x = r.x_m[k], t = r.t_s[k];
            if (x < 0.02 * L || x > 0.98 * L) continue;
            double u = fryba_string(x, t, F, v, T, rho, L, N_TERMS);
            double u2 = fryba_string(x, t, F, v, T, rho, L, N_TERMS / 2);
            emax = fmax(emax, fabs(r.wire_m[k] - u));
            smax = fmax(smax, fabs(u - u2));
            umax = fmax(umax, fabs(u));
            nc++;
        }
        *out = (moving_cmp){ emax / umax, smax / umax, umax, nc };
    }
    if (!rc) ole_results_free(&r);
    ole_model_free(m);
    ole_desc_free(&d);
    return rc;
}

/* 0.5 m elements: the error is that of C1 (Hermite) elements on the kink of a
 * string under a point load, O(h F / T): 0.47 / 0.26 / 0.10 % at 30 % of c and
 * 0.90 / 0.40 / 0.22 % at 70 % for h = 1 / 0.5 / 0.25 m, rtol 1e-5 .. 1e-7
 * alike.  atol_m must stay <= 1e-7: without damping, BDF order 3 amplifies
 * the under-resolved string modes (atol 1e-6: 3.7 %; rtol 1e-4 too: 38 %). */
static void moving_load_check(double alpha)
{
    moving_cmp c;
    if (moving_load_string(alpha, 0.5, 1e-5, 1e-7, &c)) { CHECK(0); return; }
    CHECK(c.n_cmp > 100);
    CHECK(c.u_max > 0.05);           /* pushed up: the static deflection F L / 4T = 9 cm at mid-span */
    CHECK(c.ser_rel < 1e-4);         /* the series has converged */
    CHECK(c.err_rel < 5e-3);
    NOTE("v = %.0f %% of c: max |wire - series| = %.2e of max %.4f m over %d samples (series N vs N/2: %.1e)",
         100 * alpha, c.err_rel, c.u_max, c.n_cmp, c.ser_rel);
}

TEST(moving_load_string_fryba_30) { moving_load_check(0.3); }
TEST(moving_load_string_fryba_70) { moving_load_check(0.7); }

/* ---------------------------------------------------------------- events */
TEST(event_counts_symmetric)
{
    ole_desc d;
    fx_reference(&d);
    ole_model *m = fx_compile(&d);
    if (!m) { CHECK(0); ole_desc_free(&d); return; }
    ole_run_opts o;
    ole_run_opts_default(&d, &o);
    o.speed_kmh = 250;
    ole_results r;
    if (simulate(m, &o, &r)) { CHECK(0); ole_model_free(m); ole_desc_free(&d); return; }
    double L = m->mast_x_m[m->n_masts - 1];
    int nd = m->n_droppers, *bal = calloc((size_t)nd, sizeof *bal), order = 1, inside = 1, alt = 1, at_dropper = 1;
    long n_kind[OLE_EV_KINDS] = { 0 };
    for (size_t i = 0; i < r.n_events; i++) {
        const ole_event *e = &r.events[i];
        n_kind[e->kind]++;
        inside &= e->x_m >= 0 && e->x_m <= L && e->t_s >= 0 && e->t_s <= r.simulated_s;
        if (i > 0) order &= e->t_s >= r.events[i - 1].t_s;
        if (e->kind == OLE_EV_DROPPER_SLACK || e->kind == OLE_EV_DROPPER_TAUT) {
            int s = e->kind == OLE_EV_DROPPER_SLACK ? 1 : -1;
            if (e->index < 0 || e->index >= nd) { inside = 0; continue; }
            at_dropper &= fabs(e->x_m - m->droppers[e->index].x_m) < 1e-9;   /* none missing */
            bal[e->index] += s;
            alt &= bal[e->index] == 0 || bal[e->index] == 1;   /* slack, taut, slack, ... */
        }
    }
    long slack = r.ev_count[OLE_EV_DROPPER_SLACK], taut = r.ev_count[OLE_EV_DROPPER_TAUT];
    CHECK(r.n_events < r.cap_events);
    for (int k = 0; k < OLE_EV_KINDS; k++) CHECK(n_kind[k] == r.ev_count[k]);
    CHECK(slack > 0);
    CHECK(slack >= taut && slack - taut <= nd);
    CHECK(alt);
    CHECK(at_dropper);
    CHECK(inside);
    CHECK(order);
    NOTE("250 km/h: %ld slack, %ld taut events over %d droppers; %ld contact losses, %ld restores",
         slack, taut, nd, r.ev_count[OLE_EV_CONTACT_LOSS], r.ev_count[OLE_EV_CONTACT_RESTORE]);
    free(bal);
    ole_results_free(&r);
    ole_model_free(m);
    ole_desc_free(&d);
}
