/* test_ida.c: the IDA paths agree: the linear solver that eliminates the
 * velocities (default) and SUNDIALS' KLU module on the whole Jacobian give
 * the same contact force history within the integration tolerance; the small
 * dense LU of their blocks; the events' hysteresis bands, also on the modal IDA. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "test.h"
#include "fixtures.h"
#include "numeric/linsolve.h"
#include "integrate/integrate.h"
#include "system/system.h"

static int run(const ole_model *m, int full, ole_results *r)
{
    ole_run_opts o;
    char err[OLE_ERRLEN];
    ole_run_opts_default(&m->desc, &o);
    o.speed_kmh = 300;
    o.ida_full_jacobian = full;
    int rc = ole_simulate(m, &o, r, err, sizeof err);
    if (rc) printf("    %s\n", err);
    return rc;
}

TEST(ida_reduced_solver_matches_full_jacobian)
{
    ole_desc d;
    fx_reference_spans(&d, 2);
    d.end_x_m = 90;                  /* across a mast, droppers slacken: events and contact coupling */
    d.window_m[0] = 30; d.window_m[1] = 90;
    ole_model *m = fx_compile(&d);
    ole_results a = { 0 }, b = { 0 };
    if (!m || run(m, 0, &a) || run(m, 1, &b)) { CHECK(0); goto done; }
    double worst = 0, peak = 0;
    for (size_t k = 0; k < a.n_samples && k < b.n_samples; k++) {
        worst = fmax(worst, fabs(a.force_N[k] - b.force_N[k]));
        peak = fmax(peak, fabs(b.force_N[k]));
    }
    CHECK(a.n_samples == b.n_samples);
    CHECK(worst < 1e-6);    /* N: the same Newton systems solved two ways, equal up to rounding */
    CHECK(a.ev_count[OLE_EV_DROPPER_SLACK] > 0);
    CHECK(labs(a.ev_count[OLE_EV_DROPPER_SLACK] - b.ev_count[OLE_EV_DROPPER_SLACK]) <= 2);
    NOTE("reduced vs full Jacobian: largest contact-force difference %.3g N (peak %.1f N); steps %ld vs %ld; "
         "slack events %ld vs %ld", worst, peak, a.steps, b.steps, a.ev_count[0], b.ev_count[0]);
done:
    ole_results_free(&a);
    ole_results_free(&b);
    ole_model_free(m);
    ole_desc_free(&d);
}

/* A dropper hovering at zero tension (melton_like at 185 km/h: span 2, dropper 5, x = 110.5 m,
 * from t = 2.10 s) once stopped IDA ("root found at and very near t"): the events' hysteresis
 * band lets the run go on and logs one slack and one taut event for the episode.  modes > 0:
 * the same on the modal IDA (that many modes + the static vectors), which shares the bands. */
static void hovering_dropper(int modes)
{
    const char *sets[] = { "simulation.end_x_m=115", "simulation.window_m=[60,110]", "simulation.integrator=ida" };
    ole_desc d;
    ole_model *m = NULL;
    ole_results r = { 0 };
    ole_run_opts o;
    char err[OLE_ERRLEN];
    if (ole_desc_load("models/melton_like.yaml", sets, 3, &d, err, sizeof err)) { printf("    %s\n", err); CHECK(0); return; }
    if (ole_model_compile(&d, &m, err, sizeof err)) { printf("    %s\n", err); CHECK(0); goto done; }
    ole_run_opts_default(&m->desc, &o);
    if (modes) { o.reduction = OLE_RED_MODAL; o.n_modes = modes; o.modes_cache_dir = NULL; }
    int rc = ole_simulate(m, &o, &r, err, sizeof err);
    if (rc) printf("    %s\n", err);
    CHECK(rc == 0);
    int slack9 = 0, taut9 = 0;
    for (size_t e = 0; e < r.n_events; e++) {
        if (fabs(r.events[e].x_m - 110.5) > 1e-6) continue;
        slack9 += r.events[e].kind == OLE_EV_DROPPER_SLACK;
        taut9 += r.events[e].kind == OLE_EV_DROPPER_TAUT;
    }
    NOTE("%s: dropper at 110.5 m: %d slack, %d taut events; %ld steps", modes ? "modal" : "full", slack9, taut9, r.steps);
    CHECK(slack9 >= 1 && taut9 >= 1 && abs(slack9 - taut9) <= 1);
    CHECK(slack9 <= 3);      /* an episode, not a chatter of roots */
done:
    ole_results_free(&r);
    ole_model_free(m);
    ole_desc_free(&d);
}

TEST(ida_dropper_hovering_at_zero_tension) { hovering_dropper(0); }
TEST(modal_ida_dropper_hovering_at_zero_tension) { hovering_dropper(400); }

/* ole_lu_factor / ole_lu_solve (the small dense blocks of ida_reduced.c, route_ida.c and the modal
 * Newmark step) on matrices that need row exchanges after the first column: the factorization
 * swaps whole rows, so the solve must apply every exchange before the forward substitution */
TEST(small_lu_with_row_exchanges)
{
    /* the modal Newmark step's system of one contact and a two-mass pantograph (1 ms): column 2
     * needs an exchange once column 1 is eliminated */
    double A0[25] = { 1, -5e4, 0, 0, 0,   0, 2000, 0, -1, 0,   0, 0, 2000, 0, -1,
                      0.1389, 583.3, -583.3, 2001, -1.389,   0, -280, 283.3, -0.6667, 2007 };
    double B0[16] = { 1e-3, 2, 3, 4,   5, 6, 7, 8,   9, 10, 11, 13,   2, 7, 1, 8 };   /* exchanges at every column */
    const double *mats[2] = { A0, B0 };
    int sizes[2] = { 5, 4 };
    for (int t = 0; t < 2; t++) {
        int n = sizes[t], piv[5], swaps = 0;
        double A[25], x[5], b[5], xe[5];
        memcpy(A, mats[t], sizeof(double) * (size_t)(n * n));
        for (int i = 0; i < n; i++) xe[i] = 1.0 + 0.5 * i;
        for (int i = 0; i < n; i++) { b[i] = 0; for (int j = 0; j < n; j++) b[i] += mats[t][i * n + j] * xe[j]; }
        memcpy(x, b, sizeof(double) * (size_t)n);
        CHECK(ole_lu_factor(n, A, piv) == 0);
        for (int i = 0; i < n; i++) swaps += piv[i] != i;
        ole_lu_solve(n, A, piv, x);
        double e = 0;
        for (int i = 0; i < n; i++) e = fmax(e, fabs(x[i] - xe[i]) / xe[i]);
        NOTE("%dx%d: %d row exchanges, largest relative error of x %.2e", n, n, swaps, e);
        CHECK(swaps >= 1);
        CHECK(e < 1e-9);
    }
}

/* the event bands from the event functions' values (integrate_ida.c, shared by the modal IDA and
 * CVODE runs): the side is the sign at the start, the band 1e-3 N for a dropper and 1e-3 N / kc
 * (a penetration) for a contact; ole_ida_band_roots moves g by it away from the side */
TEST(ida_event_bands_of_values)
{
    ole_desc d;
    fx_reference_spans(&d, 2);
    ole_model *m = fx_compile(&d);
    CHECK(m != NULL);
    if (!m) { ole_desc_free(&d); return; }
    ole_run_opts o;
    char err[OLE_ERRLEN];
    ole_run_opts_default(&d, &o);
    ole_system s;
    CHECK(ole_system_init(&s, m, &o, err, sizeof err) == 0);
    int nr = ole_system_nroots(&s);
    double *g = calloc((size_t)nr, sizeof *g), *band = calloc((size_t)nr, sizeof *band);
    signed char *side = calloc((size_t)nr, 1);
    for (int i = 0; i < nr; i++) g[i] = i % 3 == 0 ? -2.0 : 5.0 + i;
    ole_ida_bands_of(&s, g, side, band);
    int bad = 0;
    for (int i = 0; i < nr; i++) {
        double want = i < s.nd ? OLE_EVENT_BAND_N : OLE_EVENT_BAND_N / d.panto[i - s.nd].contact_stiffness_N_m;
        bad += side[i] != (g[i] >= 0 ? 1 : -1) || band[i] != want;
    }
    CHECK(bad == 0);
    double g0 = g[1];
    ole_ida_band_roots(g, side, band, nr);
    CHECK(g[1] == g0 + band[1] && g[0] == -2.0 - band[0]);   /* taut: zero at -band; slack: at +band */
    NOTE("%d event functions (%d droppers, %d contacts): sides and bands as the values say", nr, s.nd, s.np);
    free(g); free(band); free(side);
    ole_system_free(&s);
    ole_model_free(m);
    ole_desc_free(&d);
}
