/* test_route.c: the route integrator (src/integrate/route.c) on routes built in code from the reference
 * catenary: a one-section route is the model's own Newmark run; two identical wires over the
 * same spans share the force exactly; activating sections as the pantographs reach them
 * changes nothing against every section integrated throughout. */
#include <stdlib.h>
#include <string.h>
#include "test.h"
#include "fixtures.h"

/* a section of n_spans reference spans with its first mast at chainage x0 */
static void section(ole_route_section *s, int n_spans, double x0, const char *name)
{
    memset(s, 0, sizeof *s);
    fx_reference_spans(&s->d, n_spans);
    s->d.element_max_m = 0.5;
    s->x0_m = x0;
    s->length_m = ole_desc_line_length(&s->d);
    snprintf(s->name, sizeof s->name, "%s", name);
}

/* a route of the given sections; pantographs and simulation those of the reference (offset
 * of a second pantograph if offset2 > 0), run from 0 to end_m */
static void route(ole_route *rt, ole_route_section *sec, int n, double end_m, double offset2)
{
    memset(rt, 0, sizeof *rt);
    rt->n_sec = n;
    rt->sec = sec;
    rt->d = sec[0].d;
    rt->d.start_x_m = 0;
    rt->d.end_x_m = end_m;
    rt->d.integrator = OLE_INT_NEWMARK;
    if (offset2 > 0) {
        rt->d.n_panto = 2;
        rt->d.panto[1] = rt->d.panto[0];
        rt->d.panto[1].offset_m = offset2;
    }
    for (int i = 0; i < n; i++) {
        sec[i].d.n_panto = rt->d.n_panto;
        sec[i].d.panto[1] = rt->d.panto[1];
        double a = sec[i].x0_m + sec[i].length_m;
        if (a > rt->length_m) rt->length_m = a;
    }
}

static void free_sections(ole_route_section *s, int n)
{
    for (int i = 0; i < n; i++) ole_desc_free(&s[i].d);
}

/* a run at 250 km/h with Newmark (the default) or IDA (rtol 1e-5, atol 1e-7 m) */
static int run_with(const ole_route *rt, int integrator, int all_active, ole_route_results *res)
{
    ole_route_opts o;
    char err[OLE_ERRLEN];
    ole_route_opts_default(rt, &o);
    o.o.speed_kmh = 250;
    o.o.integrator = integrator;
    if (integrator == OLE_INT_IDA) { o.o.rtol = 1e-5; o.o.atol_m = 1e-7; }
    o.all_active = all_active;
    int rc = ole_route_simulate(rt, &o, res, err, sizeof err);
    if (rc) printf("    route: %s\n", err);
    return rc;
}

static int run(const ole_route *rt, int all_active, ole_route_results *res)
{
    return run_with(rt, OLE_INT_NEWMARK, all_active, res);
}

static int run_ida(const ole_route *rt, int all_active, ole_route_results *res)
{
    return run_with(rt, OLE_INT_IDA, all_active, res);
}

/* a one-section route of the reference against the model's own run with the same integrator:
 * force and head height sample for sample within tol, one wire, the same events */
static void one_section_against_model(int integrator, double tol)
{
    ole_route_section s;
    section(&s, 10, 0.0, "S1");
    ole_route rt;
    route(&rt, &s, 1, NAN, 0);
    ole_route_results res;
    CHECK(run_with(&rt, integrator, 0, &res) == 0);
    ole_model *m = fx_compile(&s.d);
    ole_run_opts o;
    ole_run_opts_default(&s.d, &o);
    o.speed_kmh = 250;
    o.integrator = integrator;
    if (integrator == OLE_INT_IDA) { o.rtol = 1e-5; o.atol_m = 1e-7; }   /* as run_with */
    ole_results r;
    char err[OLE_ERRLEN];
    CHECK(ole_simulate(m, &o, &r, err, sizeof err) == 0);
    CHECK(r.n_samples == res.n_samples);
    double dmax = 0;
    for (size_t k = 0; k < r.n_samples && k < res.n_samples; k++) {
        dmax = fmax(dmax, fabs(r.force_N[k] - res.force_N[k]));
        dmax = fmax(dmax, fabs(r.head_m[k] - res.head_m[k]));
        CHECK(res.wire_sec[2 * k] == 0 && res.wire_sec[2 * k + 1] == -1);
    }
    CHECK(dmax <= tol);
    NOTE("one-section route against the model's %s run: largest difference %g (%ld steps against %ld)",
         integrator == OLE_INT_IDA ? "IDA" : "Newmark", dmax, res.steps, r.steps);
    CHECK(res.max_active == 1);
    CHECK(res.ev_count[OLE_EV_DROPPER_SLACK] == r.ev_count[OLE_EV_DROPPER_SLACK]);
    ole_results_free(&r);
    ole_model_free(m);
    ole_route_results_free(&res);
    free_sections(&s, 1);
}

TEST(route_one_section_is_the_model)
{
    one_section_against_model(OLE_INT_NEWMARK, 0.0);
}

TEST(route_two_equal_wires_share_equally)
{
    ole_route_section s[2];
    section(&s[0], 4, 0.0, "A");
    section(&s[1], 4, 0.0, "B");          /* the same spans: two identical wires at the same height */
    ole_route rt;
    route(&rt, s, 2, 180.0, 0);
    ole_route_results res;
    CHECK(run(&rt, 0, &res) == 0);
    double dmax = 0, fmin_ = INFINITY;
    for (size_t k = 0; k < res.n_samples; k++) {
        double a = res.wire_force_N[2 * k], b = res.wire_force_N[2 * k + 1];
        CHECK(res.wire_sec[2 * k] == 0 && res.wire_sec[2 * k + 1] == 1);
        dmax = fmax(dmax, fabs(a - b));
        fmin_ = fmin(fmin_, res.force_N[k]);
        if (fabs(a + b - res.force_N[k]) > 1e-9) { CHECK(fabs(a + b - res.force_N[k]) <= 1e-9); break; }
    }
    CHECK(dmax <= 1e-9);
    CHECK(fmin_ > 0);
    NOTE("two identical wires: largest difference of their shares %g N", dmax);
    ole_route_results_free(&res);
    free_sections(s, 2);
}

/* the reference's three-section route of route_activation_changes_nothing with the overlaps'
 * heights designed: the leaving wire rises 0.3 m over the overlap's last span to its anchor, the
 * arriving one descends from 0.3 m over the first: both at running height at the middle mast */
static void lifted_route(ole_route *rt, ole_route_section *s, double offset2)
{
    section(&s[0], 6, 0.0, "A");
    section(&s[1], 6, 240.0, "B");
    section(&s[2], 6, 480.0, "C");
    for (int i = 0; i < 3; i++) {
        if (i > 0) s[i].d.spans[0].contact_lift_m = 0.3;
        if (i < 2) s[i].d.last_contact_lift_m = 0.3;
    }
    route(rt, s, 3, 840.0, offset2);
}

TEST(route_activation_changes_nothing)
{
    /* three sections of 6 spans, overlaps of 2 spans (masts at 240-360 m and 480-600 m shared), two pantographs 100 m apart */
    ole_route_section s[3];
    ole_route rt;
    lifted_route(&rt, s, 100.0);
    ole_route_results a, b;
    CHECK(run(&rt, 0, &a) == 0);
    CHECK(run(&rt, 1, &b) == 0);
    CHECK(a.n_samples == b.n_samples);
    double dmax = 0;
    size_t nn = a.n_samples * 2;
    for (size_t k = 0; k < nn && a.n_samples == b.n_samples; k++) dmax = fmax(dmax, fabs(a.force_N[k] - b.force_N[k]));
    CHECK(dmax <= 0.01);
    double smax = 0;     /* every EN 50318 statistic of each pantograph over 240-600 m */
    for (int p = 0; p < 2 && a.n_samples == b.n_samples; p++) {
        size_t ns = a.n_samples;
        double *fa = malloc(sizeof(double) * ns), *fb = malloc(sizeof(double) * ns);
        ole_force_stats sa, sb;
        CHECK(ole_lowpass_desc(&rt.d, a.force_N + p * ns, ns, a.sample_hz, fa) == 0);
        CHECK(ole_lowpass_desc(&rt.d, b.force_N + p * ns, ns, b.sample_hz, fb) == 0);
        CHECK(ole_force_stats_compute(a.x_m + p * ns, a.force_N + p * ns, fa, ns, 240, 600, &sa) == 0);
        CHECK(ole_force_stats_compute(b.x_m + p * ns, b.force_N + p * ns, fb, ns, 240, 600, &sb) == 0);
        double d[] = { sa.mean_N - sb.mean_N, sa.std_N - sb.std_N, sa.stat_max_N - sb.stat_max_N, sa.stat_min_N - sb.stat_min_N,
                       sa.max_N - sb.max_N, sa.min_N - sb.min_N, sa.loss_pct - sb.loss_pct };
        for (size_t i = 0; i < sizeof d / sizeof d[0]; i++) smax = fmax(smax, fabs(d[i]));
        if (p == 1) NOTE("trailing pantograph: sigma %.3f N, mean %.3f N", sa.std_N, sa.mean_N);
        free(fa); free(fb);
    }
    CHECK(smax <= 0.01);
    NOTE("largest difference of an EN 50318 statistic: %g", smax);
    NOTE("activation against every section active: largest force difference %g N; %d sections at most at once "
         "(all active: %d)", dmax, a.max_active, b.max_active);
    CHECK(a.max_active == 2);
    CHECK(b.max_active == 3);
    /* every section was reached and left */
    for (int i = 0; i < 3; i++) CHECK(isfinite(a.sec[i].t_on_s) && isfinite(a.sec[i].t_off_s));
    CHECK(a.sec[1].t_on_s > 0 && a.sec[0].t_off_s < a.sec[2].t_on_s + 10);
    ole_route_results_free(&a);
    ole_route_results_free(&b);
    free_sections(s, 3);
}

TEST(route_overlap_force_continuous)
{
    ole_route_section s[3];
    ole_route rt;
    lifted_route(&rt, s, 0);
    ole_route_results a;
    CHECK(run(&rt, 0, &a) == 0);
    /* the largest sample-to-sample change of the total force over each overlap, and over the
     * plain spans between them (180-240 m, 420-480 m) */
    double jo = 0, jp = 0, both_s = 0, share_at_mast = NAN;
    for (size_t k = 0; k + 1 < a.n_samples; k++) {
        double x = a.x_m[k], dj = fabs(a.force_N[k + 1] - a.force_N[k]);
        int over = (x >= 240 && x <= 360) || (x >= 480 && x <= 600);
        int plain = (x >= 120 && x <= 240) || (x >= 360 && x <= 480) || (x >= 600 && x <= 720);
        if (over) jo = fmax(jo, dj);
        if (plain) jp = fmax(jp, dj);
        if (a.wire_force_N[2 * k] > 0 && a.wire_force_N[2 * k + 1] > 0) both_s += 1.0 / a.sample_hz;
        if (fabs(x - 300) < 0.05 && a.force_N[k] > 0) share_at_mast = a.wire_force_N[2 * k + 1] / a.force_N[k];
    }
    NOTE("largest change of the total force per sample: %.2f N in the overlaps, %.2f N in the plain spans; "
         "double contact %.3f s; arriving wire's share at the middle mast %.2f", jo, jp, both_s, share_at_mast);
    CHECK(jo > 0 && jp > 0);
    CHECK(jo <= 2.0 * jp);
    CHECK(both_s > 0);
    ole_route_results_free(&a);
    free_sections(s, 3);
}

/* the same routes with IDA: the one-section route against the model's IDA run, and the
 * activation test (restarts of IDA at every join and leave against one IDA run throughout) */
TEST(route_ida_one_section_is_the_model)
{
    one_section_against_model(OLE_INT_IDA, 1e-9);
}

TEST(route_ida_activation_and_newmark)
{
    ole_route_section s[3];
    ole_route rt;
    lifted_route(&rt, s, 100.0);
    ole_route_results a, b, c;
    CHECK(run_ida(&rt, 0, &a) == 0);
    CHECK(run_ida(&rt, 1, &b) == 0);
    CHECK(run(&rt, 0, &c) == 0);
    double smax = 0, nmax = 0;
    for (int p = 0; p < 2 && a.n_samples == b.n_samples && a.n_samples == c.n_samples; p++) {
        size_t ns = a.n_samples;
        double *f[3] = { malloc(sizeof(double) * ns), malloc(sizeof(double) * ns), malloc(sizeof(double) * ns) };
        const ole_route_results *rr[3] = { &a, &b, &c };
        ole_force_stats st[3];
        for (int j = 0; j < 3; j++) {
            CHECK(ole_lowpass_desc(&rt.d, rr[j]->force_N + p * ns, ns, a.sample_hz, f[j]) == 0);
            CHECK(ole_force_stats_compute(rr[j]->x_m + p * ns, rr[j]->force_N + p * ns, f[j], ns, 240, 600, &st[j]) == 0);
        }
        double d[] = { st[0].mean_N - st[1].mean_N, st[0].std_N - st[1].std_N, st[0].stat_max_N - st[1].stat_max_N,
                       st[0].stat_min_N - st[1].stat_min_N, st[0].max_N - st[1].max_N, st[0].min_N - st[1].min_N };
        for (size_t i = 0; i < sizeof d / sizeof d[0]; i++) smax = fmax(smax, fabs(d[i]));
        nmax = fmax(nmax, fabs(st[0].std_N - st[2].std_N));
        NOTE("pantograph %d: sigma IDA %.3f N (all active %.3f), Newmark %.3f N", p, st[0].std_N, st[1].std_N, st[2].std_N);
        for (int j = 0; j < 3; j++) free(f[j]);
    }
    NOTE("IDA, activation against all active: largest difference of a statistic %.4g N; %ld against %ld steps", smax, a.steps, b.steps);
    CHECK(smax <= 0.01);
    CHECK(nmax <= 0.5);      /* two integrators of the same model: sigma within 0.5 N */
    ole_route_results_free(&a);
    ole_route_results_free(&b);
    ole_route_results_free(&c);
    free_sections(s, 3);
}
