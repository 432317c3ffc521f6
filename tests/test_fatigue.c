/* test_fatigue.c: rainflow counting (ASTM E1049-85), Palmgren-Miner damage with a
 * Basquin curve, and the line forces of the static equilibrium. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "test.h"
#include "olesim.h"
#include "post/rainflow.h"
#include "fixtures.h"
#include "system/line_forces.h"
#include "reduce/modal_system.h"
#include "system/record.h"
#include "model/stress.h"
#include "model/mesh.h"
#include "numeric/linsolve.h"
#include "post/wear.h"
#include "output/line_output.h"

/* ASTM E1049-85 (reapproved 2017), Fig. 6(a) example history and Table 4 "Example of
 * Rainflow Counting" (clause 5.4.4): range 3: 0.5, 4: 1.5, 6: 0.5, 8: 1.0, 9: 0.5 cycles
 * (ranges 1, 2, 5, 7, 10: none).  Order of closing traced by hand through 5.4.4's steps:
 * 3 (half, through S), 4 (half, through S), 4 (full: E-F), 8 (half, through S), residue 9, 8, 6. */
TEST(rainflow_astm_e1049_example)
{
    const double h[] = { -2, 1, -3, 5, -1, 3, -4, 4, -2 };
    double tp[9], st[9];
    ole_cycle c[9];
    size_t n = ole_turning_points(h, 9, tp);
    CHECK(n == 9);
    size_t nc = ole_rainflow(tp, n, st, c);
    const double range[] = { 3, 4, 4, 8, 9, 8, 6 }, count[] = { 0.5, 0.5, 1, 0.5, 0.5, 0.5, 0.5 };
    const double mean[] = { -0.5, -1, 1, 1, 0.5, 0, 1 };
    CHECK(nc == 7);
    for (size_t i = 0; i < nc && i < 7; i++) {
        CHECK_CLOSE(c[i].range, range[i], 0);
        CHECK_CLOSE(c[i].count, count[i], 0);
        CHECK_CLOSE(c[i].mean, mean[i], 0);
    }
    double tot[11] = { 0 };
    for (size_t i = 0; i < nc; i++) tot[(int)c[i].range] += c[i].count;
    const double table4[11] = { 0, 0, 0, 0.5, 1.5, 0, 0.5, 0, 1.0, 0.5, 0 };
    for (int r = 0; r <= 10; r++) CHECK_CLOSE(tot[r], table4[r], 0);
}

/* intermediate samples, plateaus and repeated points reduce to the same reversals */
TEST(rainflow_turning_points)
{
    const double x[] = { 0, 1, 2, 2, 2, 1, 0, -1, -1, 3, 3 };
    double tp[11];
    size_t n = ole_turning_points(x, 11, tp);
    CHECK(n == 4);
    CHECK(tp[0] == 0 && tp[1] == 2 && tp[2] == -1 && tp[3] == 3);
    CHECK(ole_turning_points(x, 0, tp) == 0);
    double one = 5;
    CHECK(ole_turning_points(&one, 1, tp) == 1);
    ole_cycle c[2];
    double st[2];
    CHECK(ole_rainflow(tp, 1, st, c) == 0);   /* one point: no cycle */
}

/* a cosine sampled 40 times per period over P periods: exactly P cycles of range 2 A
 * (2 P half cycles through the moving start point), mean 0, nothing else */
TEST(rainflow_sine_one_cycle_per_period)
{
    enum { PER = 40, P = 25, N = PER * P + 1 };
    double *x = malloc(sizeof *x * N), *st = malloc(sizeof *st * N);
    ole_cycle *c = malloc(sizeof *c * N);
    const double A = 3.5, off = 1.25;
    for (int i = 0; i < N; i++) x[i] = off + A * cos(2 * OLE_PI * i / PER);
    size_t n = ole_turning_points(x, N, x);
    CHECK(n == 2 * P + 1);
    size_t nc = ole_rainflow(x, n, st, c);
    double cyc = 0;
    int other = 0;
    for (size_t i = 0; i < nc; i++) {
        if (fabs(c[i].range - 2 * A) < 1e-12 && fabs(c[i].mean - off) < 1e-12) cyc += c[i].count;
        else other++;
    }
    CHECK_CLOSE(cyc, P, 0);
    CHECK(other == 0);
    /* a sine (starting at its mean) adds a half cycle of range A at each end: P - 1/2 cycles of 2A */
    for (int i = 0; i < N; i++) x[i] = A * sin(2 * OLE_PI * (i + 0.0) / PER);
    n = ole_turning_points(x, N, x);
    nc = ole_rainflow(x, n, st, c);
    double full = 0, half = 0;
    for (size_t i = 0; i < nc; i++) {
        if (fabs(c[i].range - 2 * A) < 1e-9) full += c[i].count;
        else if (fabs(c[i].range - A) < 1e-9) half += c[i].count;
    }
    CHECK_CLOSE(full, P - 0.5, 0);
    CHECK_CLOSE(half, 1.0, 0);
    free(x); free(st); free(c);
}

/* constant amplitude: D = cycles / N(S) with N(S) = n_ref (s_ref / S)^m */
TEST(miner_constant_amplitude)
{
    ole_sn_curve sn = { .s_ref = 100, .n_ref = 2e6, .slope = 5, .knee = 0, .slope2 = 0 };
    enum { PER = 10, P = 1000, N = PER * P + 1 };
    double *x = malloc(sizeof *x * N), *st = malloc(sizeof *st * N);
    ole_cycle *c = malloc(sizeof *c * N);
    const double S = 60;   /* range */
    for (int i = 0; i < N; i++) x[i] = 0.5 * S * cos(2 * OLE_PI * i / PER);
    size_t nc = ole_rainflow(x, ole_turning_points(x, N, x), st, c);
    double NS = 2e6 * pow(100.0 / 60.0, 5);
    CHECK_REL(ole_sn_cycles(&sn, S), NS, 1e-14);
    CHECK_REL(ole_miner_damage(&sn, c, nc), P / NS, 1e-12);
    /* a knee at 80 with a cut-off: no damage below it; with slope2 9 the curve continues from N(80) */
    sn.knee = 80;
    CHECK(isinf(ole_sn_cycles(&sn, S)));
    CHECK_CLOSE(ole_miner_damage(&sn, c, nc), 0, 0);
    sn.slope2 = 9;
    double Nk = 2e6 * pow(100.0 / 80.0, 5);
    CHECK_REL(ole_sn_cycles(&sn, S), Nk * pow(80.0 / 60.0, 9), 1e-14);
    CHECK_REL(ole_sn_cycles(&sn, 80), Nk, 1e-14);
    CHECK_REL(ole_miner_damage(&sn, c, nc), P / (Nk * pow(80.0 / 60.0, 9)), 1e-12);
    CHECK(isinf(ole_sn_cycles(&sn, 0)));
    free(x); free(st); free(c);
}

/* static forces of the line against the weight they carry.  Whole line (exact): messenger
 * support reactions + steady-arm forces + the contact wire's end reactions = total weight.
 * Per span: in the middle of a line of identical spans each span repeats its neighbour,
 * so a mast's support carries one span of messenger plus one span's droppers, and its
 * steady arm plus the span's droppers one span of contact wire plus the arm's mass:
 *   R_support = rho_m g L + sum F_d,   F_arm + sum F_d = rho_c g L + m_arm g */
/* damage per passage of each pantograph: two pantographs 100 m apart at 0.1 m per sample pass
 * x = 50 m; pantograph 0 is the nearer one up to sample 1000 (the tie goes to 0), pantograph 1
 * after.  A history alternating -A, +A at every sample has one reversal of range 2A per sample
 * step, each half a cycle: a piece of n samples does (n - 1) / 2 cycles, damage (n - 1) / 2N(2A)
 * (Basquin N(100 N) = 1e6).  The two passages add up to the whole run's damage but for the one
 * half cycle split at the boundary (Miner is additive): exactly 0.5 / N(2A) */
TEST(damage_per_pantograph_passage)
{
    enum { NS = 2000 };
    static double x[2 * NS], h[NS];
    for (int k = 0; k < NS; k++) {
        x[k] = 0.1 * k; x[NS + k] = 0.1 * k - 100.0;
        h[k] = k % 2 ? 50.0 : -50.0;
    }
    ole_results r;
    memset(&r, 0, sizeof r);
    r.n_samples = NS; r.n_panto = 2; r.x_m = x;
    size_t a0, a1, b0, b1;
    ole_passage_samples(&r, 50.0, 0, &a0, &a1);
    ole_passage_samples(&r, 50.0, 1, &b0, &b1);
    CHECK(a0 == 0 && a1 == 1001 && b0 == 1001 && b1 == NS);
    ole_sn_def sn = { 100.0, 1e6, 5.0, 0.0, 0.0 };
    double D0 = ole_damage_of(&sn, h + a0, a1 - a0, 1.0), D1 = ole_damage_of(&sn, h + b0, b1 - b0, 1.0);
    double D = ole_damage_of(&sn, h, NS, 1.0);
    NOTE("passage 0: D = %.6g (closed form %.6g), passage 1: %.6g (%.6g), whole run %.6g", D0, 500.0 / 1e6,
         D1, 499.0 / 1e6, D);
    CHECK(fabs(D0 - 500.0 / 1e6) < 1e-15);
    CHECK(fabs(D1 - 499.0 / 1e6) < 1e-15);
    CHECK(fabs(D - 1999.0 / 2 / 1e6) < 1e-15);
    CHECK(fabs(D - D0 - D1 - 0.5 / 1e6) < 1e-15);
    r.n_panto = 1;   /* one pantograph: its passage is the whole run */
    ole_passage_samples(&r, 50.0, 0, &a0, &a1);
    CHECK(a0 == 0 && a1 == NS);
    ole_sn_def none = { 0 };
    CHECK(isnan(ole_damage_of(&none, h, NS, 1.0)));
}

TEST(static_forces_carry_the_weight)
{
    ole_desc d;
    fx_reference(&d);
    ole_model *m = fx_compile(&d);
    double g = d.gravity_m_s2, L = d.spans[0].length_m, sum = 0;
    for (int s = 0; s < m->n_masts; s++) sum += ole_support_static_N(m, s) + ole_arm_static_N(m, s);
    sum += m->contact_end_reaction_N[0] + m->contact_end_reaction_N[1];
    CHECK_REL(sum, m->total_weight_N, 1e-10);
    int s = d.n_spans / 2;   /* span s lies between masts s and s + 1 */
    double fd = 0;
    for (int i = 0; i < m->n_droppers; i++) if (m->droppers[i].span == s) fd += ole_dropper_static_N(m, i);
    double rs = ole_support_static_N(m, s), ra = ole_arm_static_N(m, s);
    NOTE("span %d: droppers %.6f N, support %.6f N, arm %.6f N", s + 1, fd, rs, ra);
    CHECK_REL(rs, d.messenger.mass_kg_m * g * L + fd, 1e-10);
    CHECK_REL(ra + fd, d.contact.mass_kg_m * g * L + d.steady_arm_mass_kg * g, 1e-10);
    ole_model_free(m);
    ole_desc_free(&d);
}

/* the recovered curvature is linear in u and in the loads: ole_node_curvature_loaded(u, loads)
 * = sum coef u (ole_curvature_functional) + ole_node_curvature_of_loads(loads), at every stress
 * location, with a contact force on the element to the left, to the right, on the node, none */
TEST(curvature_functional_and_loads)
{
    ole_desc d;
    fx_reference_spans(&d, 2);
    ole_model *m = fx_compile(&d);
    CHECK(m != NULL);
    if (!m) { ole_desc_free(&d); return; }
    int ns = ole_stress_nodes(m, NULL, NULL), n = m->n_dof;
    int *node = malloc(sizeof *node * (size_t)ns);
    double *u = calloc((size_t)n, sizeof *u), *scratch = calloc((size_t)n, sizeof *scratch), worst = 0, scale = 0;
    ole_stress_nodes(m, node, NULL);
    srand(11);
    for (int i = 0; i < n; i++) u[i] = 1e-2 * ((double)rand() / RAND_MAX - 0.5);
    int loaded = 0;
    for (int i = 0; i < ns; i++) {
        int dof[6];
        double coef[6], x = m->nodes[node[i]].x_m;
        int nc = ole_curvature_functional(m, node[i], scratch, dof, coef);
        double lin = 0;
        for (int c = 0; c < nc; c++) lin += coef[c] * u[dof[c]];
        const double where[4] = { x - 0.07, x + 0.11, x, -1e9 };   /* left, right, on the node, off the wire */
        for (int w = 0; w < 4; w++) {
            double px = where[w], pf = 150.0;
            double a = ole_node_curvature_loaded(m, node[i], u, &px, &pf, 1);
            double lp = ole_node_curvature_of_loads(m, node[i], &px, &pf, 1);
            loaded += lp != 0.0;
            worst = fmax(worst, fabs(a - (lin + lp)));
            scale = fmax(scale, fabs(a));
        }
        double z = 0;
        for (int k = 0; k < n; k++) z += scratch[k] != 0.0;
        CHECK(z == 0);   /* the scratch is left zero */
    }
    NOTE("%d stress locations, 4 load positions each (%d with a load term): max |loaded - (functional + loads)| = %.2e "
         "(largest curvature %.3g 1/m)", ns, loaded, worst, scale);
    CHECK(loaded >= 3 * ns);
    CHECK(worst <= 1e-12 * scale);
    free(node); free(u); free(scratch);
    ole_model_free(m);
    ole_desc_free(&d);
}

/* the free DOFs' vector u = Phi q of a modal state (q = y's first N entries), into a full-layout state */
static void modal_u(const ole_modes *b, int n, int N, const double *y, double *u)
{
    memset(u, 0, sizeof *u * (size_t)n);
    for (int k = 0; k < N; k++)
        for (int i = 0; i < n; i++) u[i] += b->phi[(size_t)k * n + i] * y[k];
}

/* a modal system of 30 modes on 2 spans: fixed messenger supports (ks 0) or springs */
static ole_model *recovery_model(ole_desc *d, double ks, ole_modes *b, ole_system *s, ole_msys *ms)
{
    char err[OLE_ERRLEN];
    fx_reference_spans(d, 2);
    d->start_x_m = 30;
    d->messenger_support_stiffness_N_m = ks;
    ole_model *m = fx_compile(d);
    CHECK(ole_modes_compute(m, 30, 0, b, err, sizeof err) == 0);
    ole_run_opts o;
    ole_run_opts_default(d, &o);
    CHECK(ole_system_init(s, m, &o, err, sizeof err) == 0);
    CHECK(ole_msys_init(ms, s, b, 30, NULL, NULL, 0, err, sizeof err) == 0);
    return m;
}

static double rel_err(double a, double b, double scale) { return fabs(a - b) / (scale > 0 ? scale : 1.0); }

/* a modal run's recovery: one row per recorded quantity.  The DOF rows (ole_msys_full) give the
 * contact wire's u at the masts; the functional rows each mast's support reaction (fixed and
 * spring-supported messenger), messenger curvature and each stress location's contact-wire
 * curvature; B the droppers' elongations: each equal to the DOF-based value of u = Phi q to
 * 1e-12 relative, and the line forces recorded from them (ole_line_forces_sample_rq) equal the
 * full recorder's on that u */
TEST(modal_recovery_rows_equal_dof_recovery)
{
    for (int spring = 0; spring < 2; spring++) {
        ole_desc d;
        ole_modes b;
        ole_system s;
        ole_msys ms;
        ole_model *m = recovery_model(&d, spring ? 2e6 : 0.0, &b, &s, &ms);
        int N = ms.N, n = m->n_dof, nm = m->n_masts;
        CHECK(ms.n_fun == 2 * nm + ole_stress_nodes(m, NULL, NULL));
        double *y = calloc((size_t)ms.ny, sizeof *y), *yu = calloc(2 * (size_t)n + 2 * (size_t)s.P, sizeof *yu);
        double *v = calloc((size_t)(ms.n_rec + ms.n_fun), sizeof *v), *du = calloc((size_t)s.nd + 1, sizeof *du);
        srand(3 + spring);
        for (int k = 0; k < N; k++) y[k] = 1e-3 * ((double)rand() / RAND_MAX - 0.5);
        modal_u(&b, n, N, y, yu);
        const double *yf = ole_msys_full(&ms, 0.0, y);
        double worst = 0;
        for (int i = 0; i < ms.n_rec; i++) worst = fmax(worst, fabs(yf[ms.rec_dof[i]] - yu[ms.rec_dof[i]]));
        CHECK(ms.n_rec == nm - 2 || ms.n_rec == nm);   /* the contact wire at every mast (the end masts' may be fixed) */
        CHECK(worst <= 1e-15);
        for (int i = 0; i < ms.n_rec + ms.n_fun; i++)
            for (int k = 0; k < N; k++) v[i] += ms.phirec[(size_t)i * N + k] * y[k];
        for (int dd = 0; dd < s.nd; dd++)
            for (int k = 0; k < N; k++) du[dd] += ms.B[(size_t)dd * N + k] * y[k];
        ole_results r, rf;
        memset(&r, 0, sizeof r);
        memset(&rf, 0, sizeof rf);
        r.n_samples = rf.n_samples = 1;
        CHECK(ole_line_forces_alloc(m, &r) == 0 && ole_line_forces_alloc(m, &rf) == 0);
        const double *fv = v + ms.n_rec;
        ole_line_rec rq = { du, fv, fv + nm, fv + 2 * nm, fv + ms.n_fun };
        ole_line_forces_sample_rq(&s, &r, 0, yf, &rq);
        ole_line_forces_sample(&s, &rf, 0, yu);
        /* each functional row against its DOF-based value, relative to the largest such value */
        double ssc = 0, ksc = 0, dsc = 0, esup = 0, emsg = 0, ecw = 0, edu = 0, ef = 0;
        for (int i = 0; i < nm; i++) {
            ssc = fmax(ssc, fabs(rf.support_N[i] - ole_support_static_N(m, i)));
            if (r.msg_node[i] >= 0) ksc = fmax(ksc, fabs(ole_node_curvature_recovered(m, r.msg_node[i], yu)));
        }
        for (int i = 0; i < r.n_sloc; i++) ksc = fmax(ksc, fabs(ole_node_curvature_recovered(m, r.sloc_node[i], yu)));
        for (int dd = 0; dd < s.nd; dd++) dsc = fmax(dsc, fabs(yu[s.d_m[dd]] - (s.d_c[dd] >= 0 ? yu[s.d_c[dd]] : 0)));
        for (int i = 0; i < nm; i++) {
            esup = fmax(esup, rel_err(ole_support_static_N(m, i) + fv[i], rf.support_N[i], ssc));
            if (r.msg_node[i] >= 0) emsg = fmax(emsg, rel_err(fv[nm + i], ole_node_curvature_recovered(m, r.msg_node[i], yu), ksc));
        }
        for (int i = 0; i < r.n_sloc; i++) ecw = fmax(ecw, rel_err(fv[2 * nm + i], ole_node_curvature_recovered(m, r.sloc_node[i], yu), ksc));
        for (int dd = 0; dd < s.nd; dd++) edu = fmax(edu, rel_err(du[dd], yu[s.d_m[dd]] - (s.d_c[dd] >= 0 ? yu[s.d_c[dd]] : 0), dsc));
        /* and the recorded line forces */
        for (int dd = 0; dd < s.nd; dd++) ef = fmax(ef, rel_err(r.dropper_N[dd], rf.dropper_N[dd], fabs(rf.dropper_N[dd])));
        for (int i = 0; i < nm; i++) {
            ef = fmax(ef, rel_err(r.support_N[i], rf.support_N[i], fabs(rf.support_N[i])));
            ef = fmax(ef, rel_err(r.arm_N[i], rf.arm_N[i], fabs(rf.arm_N[i])));
            ef = fmax(ef, rel_err(r.msg_kappa[i], rf.msg_kappa[i], fabs(rf.msg_kappa[i])));
        }
        for (int i = 0; i < r.n_sloc; i++) ef = fmax(ef, rel_err(r.cw_kappa[i], rf.cw_kappa[i], fabs(rf.cw_kappa[i])));
        NOTE("%s supports: largest relative differences: support %.2g (of %.3g N), messenger curvature %.2g, contact-wire "
             "curvature %.2g (of %.3g 1/m), dropper elongation %.2g (of %.3g m); recorded forces %.2g",
             spring ? "spring" : "fixed", esup, ssc, emsg, ecw, ksc, edu, dsc, ef);
        CHECK(ssc > 0 && ksc > 0 && dsc > 0);
        CHECK(esup <= 1e-12 && emsg <= 1e-12 && ecw <= 1e-12 && edu <= 1e-12 && ef <= 1e-12);
        ole_line_forces_free(&r);
        ole_line_forces_free(&rf);
        free(y); free(yu); free(v); free(du);
        ole_msys_free(&ms);
        ole_system_free(&s);
        ole_modes_free(&b);
        ole_model_free(m);
        ole_desc_free(&d);
    }
}

/* a sample queued at the q of the system's last dropper product (ms->du_q, e.g. a Newmark step's
 * end) reuses that product; one at another q goes through the batch's dgemm with B: the same
 * dropper forces to rounding, both equal to the DOF-based ones */
TEST(modal_recovery_reuses_step_product)
{
    ole_desc d;
    ole_modes b;
    ole_system s;
    ole_msys ms;
    ole_model *m = recovery_model(&d, 0.0, &b, &s, &ms);
    char err[OLE_ERRLEN];
    ole_run_opts o;
    ole_run_opts_default(&d, &o);
    ole_results r;
    CHECK(ole_results_alloc_n(m, &o, 3, &r, err, sizeof err) == 0);
    int N = ms.N, n = m->n_dof;
    size_t ns = r.n_samples;
    double *y = calloc((size_t)ms.ny, sizeof *y), *y2 = calloc((size_t)ms.ny, sizeof *y2), *f = calloc((size_t)ms.ny, sizeof *f);
    double *yu = calloc(2 * (size_t)n + 2 * (size_t)s.P, sizeof *yu);
    srand(11);
    for (int k = 0; k < N; k++) { y[k] = 1e-4 * ((double)rand() / RAND_MAX - 0.5); y2[k] = 0.5 * y[k]; }
    ole_msys_rhs(&ms, 0.0, y, f);    /* the product at q: sample 0 reuses it */
    CHECK(ole_msys_sample(&ms, &r, 0, 0.0, y, err, sizeof err) == 0);
    ole_msys_rhs(&ms, 0.0, y2, f);   /* the product at another q: sample 1 (the same state) is computed */
    CHECK(ole_msys_sample(&ms, &r, 1, 0.0, y, err, sizeof err) == 0);
    CHECK(ole_msys_sample(&ms, &r, 2, 0.0, y2, err, sizeof err) == 0);   /* reuses the second */
    CHECK(ms.qhit[0] == 1 && ms.qhit[1] == 0 && ms.qhit[2] == 1);
    CHECK(ole_msys_flush(&ms, &r, err, sizeof err) == 0);
    modal_u(&b, n, N, y, yu);
    double e01 = 0, ed = 0, fmx = 0;
    for (int dd = 0; dd < s.nd; dd++) {
        double f0 = r.dropper_N[(size_t)dd * ns], f1 = r.dropper_N[(size_t)dd * ns + 1];
        double fd = fmax(0.0, s.d_flin0[dd] + s.d_k[dd] * (yu[s.d_m[dd]] - (s.d_c[dd] >= 0 ? yu[s.d_c[dd]] : 0)));
        e01 = fmax(e01, fabs(f0 - f1));
        ed = fmax(ed, fabs(f0 - fd));
        fmx = fmax(fmx, fabs(fd));
    }
    NOTE("%d droppers: reused against computed %.2g N, against the DOFs %.2g N (forces up to %.1f N)", s.nd, e01, ed, fmx);
    CHECK(s.nd > 0 && fmx > 0);
    CHECK(e01 <= 1e-12 * fmx && ed <= 1e-12 * fmx);
    ole_results_free(&r);
    free(y); free(y2); free(f); free(yu);
    ole_msys_free(&ms);
    ole_system_free(&s);
    ole_modes_free(&b);
    ole_model_free(m);
    ole_desc_free(&d);
}

/* curvature of a tensioned beam (EI w'''' - T w'' = -P delta(x - L/2), pinned ends) under a
 * point load P at mid-span, against the closed form: w'' = C sinh(x / lambda) on [0, L/2],
 * lambda = sqrt(EI / T) (the bending boundary layer), C = P lambda / (2 EI cosh(L / 2 lambda));
 * at the load w'' = P lambda tanh(L / 2 lambda) / (2 EI).  At the load and 0.1 m from it, for
 * elements from 0.1 m (about lambda) down to lambda / 8: the error falls as h^2 (by more than 3
 * per halving) and is below 1 % at lambda / 8.  The shipped 0.25 and 0.5 m are noted, unchecked */
typedef double (*curv_fn)(const ole_model *, int, const double *);
static double beam_curv_error_by(curv_fn fn, double h, double xoff, double *kap_out, double *exact_out)
{
    const double L = 4, T = 20000, EI = 195, P = 100, lam = sqrt(EI / T);
    ole_desc d;
    fx_single_wire(&d, L, T, 1.35, EI);
    d.element_max_m = h;
    ole_model *m = fx_compile(&d);
    char err[OLE_ERRLEN];
    ole_klu *F = ole_klu_factor(&m->K, err, sizeof err);
    double *u = calloc((size_t)m->n_dof, sizeof *u);
    int nl = ole_mesh_find_node(m, OLE_WIRE_CONTACT, L / 2), nx = ole_mesh_find_node(m, OLE_WIRE_CONTACT, L / 2 - xoff);
    u[m->nodes[nl].dof_u] = -P;   /* downward */
    ole_klu_solve(F, u, 1);
    double x = L / 2 - xoff, C = P * lam / (2 * EI * cosh(L / (2 * lam)));
    double exact = C * sinh(x / lam), kap = fn(m, nx, u);
    if (kap_out) *kap_out = kap;
    if (exact_out) *exact_out = exact;
    free(u);
    ole_klu_free(F);
    ole_model_free(m);
    ole_desc_free(&d);
    return fabs(kap - exact) / fabs(exact);
}

static double beam_curv_error(double h, double xoff, double *kap_out, double *exact_out)
{
    return beam_curv_error_by(ole_node_curvature, h, xoff, kap_out, exact_out);
}


TEST(stress_tensioned_beam_point_load)
{
    const double lam = sqrt(195.0 / 20000.0);
    const double hs[] = { 0.1, 0.05, 0.025, 0.0125 };
    for (int at = 0; at < 2; at++) {
        double prev = INFINITY, k = 0, ex = 0;
        for (int i = 0; i < 4; i++) {
            double e = beam_curv_error(hs[i], at ? 0.1 : 0.0, &k, &ex);
            NOTE("%s, h = %.4f m (lambda %.4f m): w'' = %.6f 1/m, exact %.6f, error %.3f %%",
                 at ? "0.1 m from the load" : "at the load", hs[i], lam, k, ex, 100 * e);
            CHECK(e < prev / 3);   /* second order: the error / 4 per halving, asymptotically */
            prev = e;
        }
        CHECK(prev < 0.01);
    }
    for (int i = 0; i < 2; i++) {
        double k, ex, h = i ? 0.5 : 0.25, e = beam_curv_error(h, 0.0, &k, &ex);
        NOTE("at the load, h = %.2f m: w'' = %.6f 1/m, exact %.6f, error %.1f %%", h, k, ex, 100 * e);
    }
}

/* the recovered curvature (the tensioned beam's exact solution fitted through each element's
 * end values, what the outputs use) against the same closed form, at the load and 0.5 m from
 * it (5 lambda: the layer has decayed to e^-5 there, so that error is taken against the peak),
 * on the shipped 0.5 and 0.25 m elements and finer ones: at the load below 1 % on 0.5 m and
 * 0.3 % on 0.25 m elements (22 % for the element's own w''), falling with every refinement;
 * the nodal values of the Hermite elements are then the only error left */
TEST(stress_recovered_curvature_point_load)
{
    const double hs[] = { 0.5, 0.25, 0.125, 0.05, 0.0125 }, lim_at[] = { 0.01, 0.003, 0.001, 1e-4, 1e-5 };
    double peak;
    beam_curv_error(0.1, 0.0, NULL, &peak);
    for (int at = 0; at < 2; at++) {
        double prev = INFINITY;
        for (int i = 0; i < 5; i++) {
            double k, ex, kh, exh, off = at ? 0.5 : 0.0;
            beam_curv_error_by(ole_node_curvature_recovered, hs[i], off, &k, &ex);
            beam_curv_error(hs[i], off, &kh, &exh);
            double e = fabs(k - ex) / peak;
            NOTE("%s, h = %.4f m: recovered w'' = %.6g 1/m (error %.4f %% of the peak), element's own %.6g (%.2f %%), exact %.6g",
                 at ? "0.5 m from the load" : "at the load", hs[i], k, 100 * e, kh, 100 * fabs(kh - ex) / peak, ex);
            CHECK(e < (at ? 0.005 : lim_at[i]));
            CHECK(e < prev);
            prev = e;
        }
    }
}

/* a point load between nodes (the pantograph's contact force inside an element): P = 100 N down
 * at x0 = 2.1 m on the pinned 4 m beam, given to the elements as the Hermite shape functions'
 * consistent nodal loads, the curvature recovered with the load passed as a point load, against
 * the closed form w''(x) = P lam sinh(x / lam) sinh((L - x0) / lam) / (EI sinh(L / lam)) for
 * x <= x0 (mirrored beyond): at the nodes either side of the load on 0.25 m elements (0.1 and
 * 0.15 m from it) within 0.5 % of the peak P / (2 sqrt(T EI)); without the load term the fit is off */
TEST(stress_recovered_curvature_load_between_nodes)
{
    const double L = 4, T = 20000, EI = 195, P = 100, x0 = 2.1, lam = sqrt(EI / T), peak = P / (2 * sqrt(T * EI));
    ole_desc d;
    fx_single_wire(&d, L, T, 1.35, EI);
    d.element_max_m = 0.25;
    ole_model *m = fx_compile(&d);
    char err[OLE_ERRLEN];
    ole_klu *F = ole_klu_factor(&m->K, err, sizeof err);
    double *u = calloc((size_t)m->n_dof, sizeof *u);
    int na = ole_mesh_find_node(m, OLE_WIRE_CONTACT, 2.0), nb = ole_mesh_find_node(m, OLE_WIRE_CONTACT, 2.25);
    CHECK(na >= 0 && nb == na + 1);
    double h = m->nodes[nb].x_m - m->nodes[na].x_m, xi = (x0 - m->nodes[na].x_m) / h;
    double N[4] = { 1 - 3 * xi * xi + 2 * xi * xi * xi, h * (xi - 2 * xi * xi + xi * xi * xi),
                    3 * xi * xi - 2 * xi * xi * xi, h * (xi * xi * xi - xi * xi) };
    int dof[4] = { m->nodes[na].dof_u, m->nodes[na].dof_r, m->nodes[nb].dof_u, m->nodes[nb].dof_r };
    for (int j = 0; j < 4; j++) u[dof[j]] += -P * N[j];
    ole_klu_solve(F, u, 1);
    double lx = x0, lf = -P;
    for (int s = 0; s < 2; s++) {
        int nd = s ? nb : na;
        double x = m->nodes[nd].x_m;
        double ex = x <= x0 ? P * lam * sinh(x / lam) * sinh((L - x0) / lam) / (EI * sinh(L / lam))
                            : P * lam * sinh((L - x) / lam) * sinh(x0 / lam) / (EI * sinh(L / lam));
        double k = ole_node_curvature_loaded(m, nd, u, &lx, &lf, 1), k0 = ole_node_curvature_recovered(m, nd, u);
        double kh = ole_node_curvature(m, nd, u);
        NOTE("node at %.2f m (%.2f m from the load): w'' = %.6g 1/m with the load (error %.3f %% of the peak), "
             "%.6g without (%.1f %%), element's own %.6g (%.1f %%), exact %.6g", x, fabs(x - x0), k,
             100 * fabs(k - ex) / peak, k0, 100 * fabs(k0 - ex) / peak, kh, 100 * fabs(kh - ex) / peak, ex);
        CHECK(fabs(k - ex) < 0.005 * peak);
    }
    free(u);
    ole_klu_free(F);
    ole_model_free(m);
    ole_desc_free(&d);
}

/* wear index: 100 N over 10 m in 0.1 m samples gives k F dx / H = k 100 0.5 / H in every 0.5 m
 * bin; an arcing episode of 0.01 s from 3.9 to 4.6 m gives c I 0.01 spread as 0.1 : 0.5 : 0.1 m
 * over the bins [3.5, 4), [4, 4.5), [4.5, 5); without a loss of contact there is no electrical term */
TEST(wear_archard_and_arcing)
{
    ole_desc d;
    fx_single_wire(&d, 10, 20000, 1.35, 195);
    d.wear_bin_m = 0.5; d.wear_k = 1e-3; d.wear_hardness_Pa = 1e9;
    d.arc_coeff_m3_As = 1e-9; d.arc_current_A = 500;
    ole_model *m = fx_compile(&d);
    enum { NS = 101 };
    double t[NS], x[NS], F[NS], mech[20], elec[20];
    ole_event ev[2] = { { 0.2, 3.9, OLE_EV_CONTACT_LOSS, 0, 0 }, { 0.21, 4.6, OLE_EV_CONTACT_RESTORE, 0, 0 } };
    for (int k = 0; k < NS; k++) { t[k] = 0.01 * k; x[k] = 0.1 * k; F[k] = 100; }
    ole_results r;
    memset(&r, 0, sizeof r);
    r.n_panto = 1; r.n_samples = NS; r.t_s = t; r.x_m = x; r.force_N = F;
    CHECK(ole_wear_nbins(m) == 20);
    for (int with = 0; with < 2; with++) {
        r.events = with ? ev : NULL;
        r.n_events = with ? 2 : 0;
        ole_wear_compute(m, &r, mech, elec, 20);
        double E = 1e-9 * 500 * 0.01, tot = 0;
        for (int b = 0; b < 20; b++) {
            CHECK_REL(mech[b], 1e-3 * 100 * 0.5 / 1e9, 1e-12);
            double want = !with ? 0 : b == 7 ? E / 7 : b == 8 ? 5 * E / 7 : b == 9 ? E / 7 : 0;
            CHECK_CLOSE(elec[b], want, 1e-12 * E);
            tot += elec[b];
        }
        CHECK_CLOSE(tot, with ? E : 0, 1e-12 * E);
    }
    ole_model_free(m);
    ole_desc_free(&d);
}
