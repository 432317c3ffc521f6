/* test_wires.c: catenaries of any number of wires (model/wires.c, mesh.c's clamps, static.c's levels,
 * the contacts per contact wire of system.c): a simple catenary given as a wire list is the same
 * model bit for bit; twin contact wires of half the tension, mass, EI and penalty stiffness give the
 * single wire's contact force; a stitch wire without its droppers tends to the simple catenary as its
 * tension and mass vanish; a stitch wire between fixed clamps against the tensioned beam's closed
 * forms; the statics' force balance per span and wire group; the stitch wire's elasticity uniformity;
 * the model file's errors. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "test.h"
#include "fixtures.h"
#include "model/assemble.h"
#include "model/mesh.h"
#include "model/wires.h"
#include "numeric/linsolve.h"

static int load_text(const char *text, ole_desc *d, char *err, size_t errlen)
{
    ole_ynode *root = ole_yaml_parse_string(text, "t.yaml", err, errlen);
    if (!root) return OLE_EINPUT;
    int rc = ole_desc_from_yaml(root, "t.yaml", d, err, errlen);
    ole_yaml_free(root);
    return rc;
}

#define HEAD "name: t\ncatenary:\n  encumbrance_m: 1.2\n  spans:\n" \
             "    - {repeat: 3, length_m: 60, droppers_m: [5, 10.5, 17, 23.5, 30, 36.5, 43, 49.5, 55]}\n"
#define PAIR "  contact_wire: {tension_N: 20000, mass_kg_m: 1.35, EI_Nm2: 195}\n" \
             "  messenger_wire: {tension_N: 16000, mass_kg_m: 1.07, EI_Nm2: 100}\n"
#define LIST "  wires:\n    - {role: messenger, tension_N: 16000, mass_kg_m: 1.07, EI_Nm2: 100}\n" \
             "    - {name: cw, role: contact, tension_N: 20000, mass_kg_m: 1.35, EI_Nm2: 195}\n"
#define REST_A "  droppers: {stiffness_N_m: 1.0e5, clamp_contact_kg: 0.2, clamp_messenger_kg: 0.1, mass_kg_m: 0.1}\n" \
             "  steady_arm: {mass_kg: 1}\n  damping: {alpha_1_s: 0.0125, beta_s: 1.0e-4}\n"
#define REST REST_A "  masses: [{wire: contact, x_m: 70, mass_kg: 2}]\n" REST_B
#define REST_B "pantographs:\n  - {masses_kg: [7.2, 15], stiffness_N_m: [4200, 50], damping_Ns_m: [10, 90], " \
             "static_force_N: 120, static_force_mass: 1, contact_stiffness_N_m: 50000}\n" \
             "simulation: {speed_kmh: 250, window_m: [60, 120], element_max_m: 0.5}\n"

/* a simple catenary given as catenary.wires (the messenger listed first) is the contact_wire /
 * messenger_wire model: the same mesh, matrices, statics and run, bit for bit */
TEST(wires_list_is_the_simple_catenary)
{
    ole_desc a, b;
    char err[OLE_ERRLEN];
    CHECK(load_text(HEAD PAIR REST, &a, err, sizeof err) == OLE_OK);
    if (load_text(HEAD LIST REST, &b, err, sizeof err)) { printf("    %s\n", err); CHECK(0); ole_desc_free(&a); return; }
    ole_model *ma = fx_compile(&a), *mb = fx_compile(&b);
    CHECK(ma && mb);
    if (ma && mb) {
        CHECK(ma->n_wires == 2 && mb->n_wires == 2 && !strcmp(mb->wires[0].name, "cw"));
        CHECK(ma->n_dof == mb->n_dof && ma->K.nnz == mb->K.nnz);
        CHECK(!memcmp(ma->K.val, mb->K.val, sizeof *ma->K.val * (size_t)ma->K.nnz));
        CHECK(!memcmp(ma->M.val, mb->M.val, sizeof *ma->M.val * (size_t)ma->M.nnz));
        CHECK(!memcmp(ma->y_static, mb->y_static, sizeof *ma->y_static * 2 * (size_t)ma->n_nodes));
        for (int i = 0; i < ma->n_droppers; i++) CHECK(ma->droppers[i].length_m == mb->droppers[i].length_m);
        ole_run_opts o;
        ole_run_opts_default(&a, &o);
        o.integrator = OLE_INT_NEWMARK;
        ole_results ra, rb;
        memset(&rb, 0, sizeof rb);
        CHECK(fx_simulate(ma, &o, &ra) == 0 && fx_simulate(mb, &o, &rb) == 0);
        CHECK(ra.n_samples == rb.n_samples && !memcmp(ra.force_N, rb.force_N, sizeof *ra.force_N * ra.n_samples));
        CHECK(ra.n_events == rb.n_events);
        ole_results_free(&ra);
        ole_results_free(&rb);
    }
    ole_model_free(ma);
    ole_model_free(mb);
    ole_desc_free(&a);
    ole_desc_free(&b);
}

/* twin contact wires, each with half the tension, mass and EI of one wire and half the penalty
 * stiffness, hung by the same droppers at the same height: the single wire's contact force (the sum of
 * the two shares, each half of it) and its wave speed */
TEST(wires_twin_contact_is_the_single_wire)
{
    ole_desc d1, d2;
    fx_reference_spans(&d1, 3);
    fx_reference_spans(&d2, 3);
    d1.end_x_m = d2.end_x_m = 150;
    d1.window_m[0] = d2.window_m[0] = 60;
    d1.window_m[1] = d2.window_m[1] = 120;
    fx_twin(&d2, 0.5);
    ole_model *m1 = fx_compile(&d1), *m2 = fx_compile(&d2);
    CHECK(m1 && m2);
    if (!m1 || !m2) goto done;
    CHECK(m2->n_cw == 2 && m2->n_wires == 3);
    CHECK_REL(m2->wave_speed_m_s, m1->wave_speed_m_s, 1e-15);
    double ys = 0;
    for (int i = 0; i < m1->n_droppers; i++)
        ys = fmax(ys, fabs(m1->y_static[2 * m1->droppers[i].node_c] - m2->y_static[2 * m2->droppers[i].node_c]));
    CHECK(ys < 1e-12);
    for (int integ = 0; integ < 2; integ++) {
        ole_run_opts o;
        ole_run_opts_default(&d1, &o);
        o.integrator = integ ? OLE_INT_IDA : OLE_INT_NEWMARK;
        o.speed_kmh = 300;
        if (integ) { o.rtol = 1e-7; o.atol_m = 1e-10; }
        ole_results r1, r2;
        memset(&r2, 0, sizeof r2);
        CHECK(fx_simulate(m1, &o, &r1) == 0 && fx_simulate(m2, &o, &r2) == 0);
        size_t ns = r1.n_samples;
        if (r2.n_samples == ns && r2.wire_force_N) {
            double df = fx_max_abs_diff(r1.force_N, r2.force_N, ns), dh = 0, fmx = 0;
            for (size_t k = 0; k < ns; k++) {
                dh = fmax(dh, fabs(r2.wire_force_N[k] - r2.wire_force_N[ns + k]));
                fmx = fmax(fmx, r1.force_N[k]);
            }
            NOTE("%s, 300 km/h: max |F twin - F single| = %.2e N (max force %.1f N), the two shares differ by %.2e N; "
                 "events %ld / %ld", integ ? "IDA (rtol 1e-7)" : "Newmark", df, fmx, dh,
                 r1.ev_count[OLE_EV_DROPPER_SLACK], r2.ev_count[OLE_EV_DROPPER_SLACK]);
            /* Newmark: the same steps on both sides; IDA's adaptive steps differ between the two (their unknowns
             * differ), so they agree to its tolerance (measured: 2.4e-4 N at rtol 1e-8, 6.0e-6 N at 1e-10) */
            CHECK(df < (integ ? 1e-2 : 1e-6));
            CHECK(dh < 1e-6);
            CHECK(r1.ev_count[OLE_EV_DROPPER_SLACK] == r2.ev_count[OLE_EV_DROPPER_SLACK]);
        } else CHECK(0);
        ole_results_free(&r1);
        ole_results_free(&r2);
    }
done:
    ole_model_free(m1);
    ole_model_free(m2);
    ole_desc_free(&d1);
    ole_desc_free(&d2);
}

/* a stitch wire whose stitch droppers are removed acts on the messenger through its clamps alone, as a
 * string of its tension between them: the simple catenary's response plus a part linear in the stitch
 * wire's tension and mass, which vanishes with them (scaled by eps at a fixed wave speed) */
TEST(wires_stitch_without_droppers_tends_to_the_simple_catenary)
{
    ole_desc d0;
    fx_reference_spans(&d0, 4);
    d0.element_max_m = 0.5;
    d0.end_x_m = 200;   /* short of the anchored end */
    d0.window_m[0] = 60; d0.window_m[1] = 180;
    ole_model *m0 = fx_compile(&d0);
    ole_run_opts o;
    ole_run_opts_default(&d0, &o);
    o.integrator = OLE_INT_NEWMARK;
    ole_results r0;
    CHECK(m0 && fx_simulate(m0, &o, &r0) == 0);
    if (!m0) { ole_desc_free(&d0); return; }
    double diff[3], eps[3] = { 1, 1e-3, 1e-8 };
    for (int e = 0; e < 3; e++) {
        ole_desc d;
        fx_reference_spans(&d, 4);
        d.element_max_m = 0.5;
        d.end_x_m = 200;
        d.window_m[0] = 60; d.window_m[1] = 180;
        fx_stitch(&d, 9.0, 9.0, 0, NULL, 2800 * eps[e], 0.31 * eps[e], 9.75 * eps[e]);
        ole_model *m = fx_compile(&d);
        ole_results r;
        diff[e] = NAN;
        if (m && fx_simulate(m, &o, &r) == 0) {
            /* the stitched mesh has the simple one's nodes and more: compare the contact force, sample by sample */
            diff[e] = r.n_samples == r0.n_samples ? fx_max_abs_diff(r.force_N, r0.force_N, r.n_samples) : NAN;
            ole_results_free(&r);
        }
        ole_model_free(m);
        ole_desc_free(&d);
    }
    NOTE("stitch wires (18 m, no droppers) at 2800 eps N, 0.31 eps kg/m: max |F - F simple| = %.3g N (eps 1), "
         "%.3g N (eps 1e-3), %.3g N (eps 1e-8)", diff[0], diff[1], diff[2]);
    CHECK(diff[0] > 0.01);                              /* a real stitch wire does act on the messenger */
    CHECK(diff[1] < 2e-3 * diff[0]);                    /* linear in eps */
    CHECK(diff[2] < 1e-6);
    ole_results_free(&r0);
    ole_model_free(m0);
    ole_desc_free(&d0);
}

/* the stitch wire alone between fixed clamps (its DOFs with the clamps held): the tensioned, pinned beam's
 * centre deflection under a point load, F/(2T) (L/2 - lambda tanh(L / (2 lambda))), lambda = sqrt(EI / T),
 * and first frequency w^2 = (pi/L)^2 (T + EI (pi/L)^2) / m */
TEST(wires_stitch_wire_between_fixed_clamps)
{
    for (int bend = 0; bend < 2; bend++) {
        ole_desc d;
        fx_reference_spans(&d, 2);
        d.element_max_m = 0.25;
        double T = 2800, rho = 0.31, EI = bend ? 9.75 : 0.0, L = 18.0, F = 100.0;
        fx_stitch(&d, 9.0, 9.0, 0, NULL, T, rho, EI);
        ole_model *m = fx_compile(&d);
        if (!m) { CHECK(0); ole_desc_free(&d); return; }
        int w = m->n_wires - 1;   /* the stitch wire at mast 2 */
        CHECK(m->wires[w].role == OLE_ROLE_STITCH && m->wires[w].mast == 1);
        int *keep = malloc(sizeof *keep * (size_t)m->n_dof), n = 0, mid = -1;
        for (int i = 0; i < m->n_dof; i++) keep[i] = -1;
        for (int i = m->wires[w].first; i < m->wires[w].end_node; i++) {   /* its own DOFs: not the clamps' (the messenger's) */
            const ole_node *nd = &m->nodes[i];
            if (nd->tie == i && nd->dof_u >= 0) keep[nd->dof_u] = 0;
            keep[nd->dof_r] = 0;
            if (fabs(nd->x_m - 60.0) < 1e-9) mid = nd->dof_u;
        }
        for (int i = 0; i < m->n_dof; i++) if (keep[i] == 0) keep[i] = n++;
        ole_csc K = { 0 }, M = { 0 };
        CHECK(ole_csc_sub(&m->K, keep, n, &K) == 0 && ole_csc_sub(&m->M, keep, n, &M) == 0 && mid >= 0);
        double *b = calloc((size_t)n, sizeof *b);
        char err[OLE_ERRLEN];
        ole_klu *f = ole_klu_factor(&K, err, sizeof err);
        b[keep[mid]] = F;
        CHECK(f && ole_klu_solve(f, b, 1) == 0);
        double lam = sqrt(EI / T), delta = EI > 0 ? F / (2 * T) * (L / 2 - lam * tanh(L / (2 * lam))) : F * L / (4 * T);
        double wk = OLE_PI / L, w2 = wk * wk * (T + EI * wk * wk) / rho, lam1 = 0;
        CHECK(ole_eig_dense(&K, &M, 1, &lam1, NULL, err, sizeof err) == 0);
        NOTE("stitch wire %g m, %g N, %g kg/m, EI %g N m^2: centre deflection %.6f mm (closed form %.6f, rel %.1e), "
             "first frequency %.5f Hz (closed form %.5f, rel %.1e)", L, T, rho, EI, 1e3 * b[keep[mid]], 1e3 * delta,
             fabs(b[keep[mid]] / delta - 1), sqrt(lam1) / (2 * OLE_PI), sqrt(w2) / (2 * OLE_PI), fabs(sqrt(lam1 / w2) - 1));
        /* the cubic Hermite elements are C1: a string's kink under the load is not in their space (0.25 m elements:
         * 3.3e-3), the tensioned beam's boundary layer nearly is (5.1e-4) */
        CHECK_REL(b[keep[mid]], delta, EI > 0 ? 1e-3 : 5e-3);
        CHECK_REL(sqrt(lam1), sqrt(w2), 1e-5);
        ole_klu_free(f);
        free(b);
        free(keep);
        ole_csc_free(&K);
        ole_csc_free(&M);
        ole_model_free(m);
        ole_desc_free(&d);
    }
}

/* the group of wire w for the force balance: 0 the contact wires, 1 an auxiliary, 2 the messenger with its stitch wires */
static int group_of(const ole_model *m, int w)
{
    int r = m->wires[w].role;
    return r == OLE_ROLE_CONTACT ? 0 : r == OLE_ROLE_AUXILIARY ? 1 : 2;
}

/* statics of model m: (a) supports, steady arms and anchored ends carry the weight; (b) per span and wire
 * group, the droppers' forces on the group's nodes inside the span are the group's out-of-balance there
 * (K y - f of the wires, masses and clamps alone); returns the largest relative error of (b), *wa that of (a) */
static double balance(const ole_model *m, double *wa)
{
    ole_csc K = { 0 }, M = { 0 };
    int64_t nf = 2 * (int64_t)m->n_nodes;
    double *f = calloc((size_t)nf, sizeof *f), *R = calloc((size_t)nf, sizeof *R), worst = 0;
    if (!f || !R || ole_assemble_full(m, NULL, 0, &K, &M, f)) { free(f); free(R); return INFINITY; }
    ole_csc_mul(&K, m->y_static, R);
    for (int64_t i = 0; i < nf; i++) R[i] -= f[i];
    double held = 0;
    for (int s = 0; s < m->n_masts; s++) held += m->support_reaction_N[s] + m->steady_arm_force_N[s];
    for (int i = 0; i < 2 * m->n_wires; i++) held += m->end_reaction_N[i];
    *wa = fabs(held / m->total_weight_N - 1);
    for (int s = 0; s + 1 < m->n_masts; s++)
        for (int g = 0; g < 3; g++) {
            double a = m->mast_x_m[s] + 1e-9, b = m->mast_x_m[s + 1] - 1e-9, drop = 0, out = 0, scale = 0;
            for (int i = 0; i < m->n_droppers; i++) {
                const ole_dropper *dr = &m->droppers[i];
                if (dr->x_m < a || dr->x_m > b) continue;
                if (group_of(m, dr->wire_lo) == g) drop += dr->static_force_N;   /* holds the lower wire up */
                if (group_of(m, dr->wire_up) == g) drop -= dr->static_force_N;   /* pulls the upper one down */
                scale += dr->static_force_N;
            }
            for (int i = 0; i < m->n_nodes; i++) {
                const ole_node *nd = &m->nodes[i];
                if (nd->tie != i || nd->x_m < a || nd->x_m > b || group_of(m, nd->wire) != g) continue;
                out += R[2 * i];
            }
            if (scale > 0) worst = fmax(worst, fabs(drop - out) / scale);
        }
    free(f); free(R);
    ole_csc_free(&K);
    ole_csc_free(&M);
    return worst;
}

TEST(wires_statics_balance)
{
    static const char *const files[] = { "models/stitched_system25_like.yaml", "models/compound_like.yaml",
                                         "models/twin_contact_like.yaml", "models/en50318_2002.yaml" };
    const char *sets[] = { "simulation.element_max_m=0.5" };
    for (int i = 0; i < 4; i++) {
        ole_desc d;
        char err[OLE_ERRLEN];
        if (ole_desc_load(files[i], sets, 1, &d, err, sizeof err)) { printf("    %s\n", err); CHECK(0); continue; }
        ole_model *m = fx_compile(&d);
        if (!m) { CHECK(0); ole_desc_free(&d); continue; }
        double wa = 0, wb = balance(m, &wa);
        int taut = 0;
        for (int k = 0; k < m->n_droppers; k++) taut += m->droppers[k].static_force_N > 0;
        NOTE("%s: weight %.3f N carried by supports, steady arms and anchors within %.1e (rel); per span and wire group "
             "the droppers' forces balance the wires within %.1e (rel); %d of %d droppers taut", files[i],
             m->total_weight_N, wa, wb, taut, m->n_droppers);
        CHECK(wa < 1e-9);
        CHECK(wb < 1e-9);
        CHECK(taut == m->n_droppers);
        ole_model_free(m);
        ole_desc_free(&d);
    }
}

/* the compound catenary's design: the contact wire at its designed height at every hanger, the auxiliary
 * messenger its height_m above that at every dropper */
TEST(wires_compound_design_heights)
{
    ole_desc d;
    char err[OLE_ERRLEN];
    const char *sets[] = { "simulation.element_max_m=0.5", "catenary.droppers.mass_kg_m=0", "catenary.wires.1.hangers.mass_kg_m=0" };
    if (ole_desc_load("models/compound_like.yaml", sets, 3, &d, err, sizeof err)) { printf("    %s\n", err); CHECK(0); return; }
    ole_model *m = fx_compile(&d);
    if (!m) { CHECK(0); ole_desc_free(&d); return; }
    double eh = 0, ed = 0, h0 = ole_desc_contact_height_m(&d, 0);
    int nh = 0, ndr = 0;
    for (int i = 0; i < m->n_droppers; i++) {
        const ole_dropper *dr = &m->droppers[i];
        double y = m->y_static[2 * dr->node_c];
        if (dr->kind == OLE_DROPPER_HANGER) { eh = fmax(eh, fabs(y - h0)); nh++; }
        else { ed = fmax(ed, fabs(y - h0 - m->wires[dr->wire_lo].height_m)); ndr++; }
    }
    NOTE("compound: %d hangers, contact wire within %.1e mm of its design; %d droppers, auxiliary within %.1e mm of its",
         nh, 1e3 * eh, ndr, 1e3 * ed);
    CHECK(nh == 100 && ndr == 50 && eh < 1e-9 && ed < 1e-9);
    ole_model_free(m);
    ole_desc_free(&d);
}

/* the stitch wire makes the elasticity along a span markedly more uniform than its twin without it */
TEST(wires_stitch_elasticity_uniformity)
{
    static const char *const files[2] = { "models/stitched_system25_like.yaml", "models/unstitched_system25_like.yaml" };
    double u[2] = { NAN, NAN }, e0[2] = { NAN, NAN }, emid[2] = { NAN, NAN };
    for (int i = 0; i < 2; i++) {
        ole_desc d;
        char err[OLE_ERRLEN];
        if (ole_desc_load(files[i], NULL, 0, &d, err, sizeof err)) { printf("    %s\n", err); CHECK(0); continue; }
        ole_model *m = fx_compile(&d);
        double x[130], e[130];
        int n = 0;
        if (m && ole_elasticity(m, 240, 300, 0.5, 100, x, e, 130, &n, err, sizeof err) == OLE_OK && n == 121) {
            u[i] = ole_uniformity(e, n);
            e0[i] = e[0];
            emid[i] = e[60];
        } else CHECK(0);
        ole_model_free(m);
        ole_desc_free(&d);
    }
    NOTE("span 5 (240-300 m), 100 N: stitched uniformity %.1f %% (support %.3f, mid-span %.3f mm/N), unstitched %.1f %% "
         "(%.3f, %.3f mm/N): %.2f times as uniform", 100 * u[0], 1e3 * e0[0], 1e3 * emid[0], 100 * u[1], 1e3 * e0[1],
         1e3 * emid[1], u[1] / u[0]);
    CHECK(u[0] < 0.6 * u[1]);
    CHECK(e0[0] > 1.5 * e0[1]);   /* the support: the stitch wire softens it */
}

/* stitch droppers slacken and are logged as droppers are */
TEST(wires_stitch_droppers_events)
{
    ole_desc d;
    double xs[2] = { -4.5, 4.5 };
    fx_reference_spans(&d, 4);
    fx_stitch(&d, 9.0, 9.0, 2, xs, 2800, 0.31, 9.75);
    ole_model *m = fx_compile(&d);
    if (!m) { CHECK(0); ole_desc_free(&d); return; }
    ole_run_opts o;
    ole_run_opts_default(&d, &o);
    o.integrator = OLE_INT_NEWMARK;
    o.speed_kmh = 300;
    ole_results r;
    CHECK(fx_simulate(m, &o, &r) == 0);
    long stitch_slack = 0;
    for (size_t i = 0; i < r.n_events; i++)
        if (r.events[i].kind == OLE_EV_DROPPER_SLACK && m->droppers[r.live_dropper[r.events[i].index]].kind == OLE_DROPPER_STITCH)
            stitch_slack++;
    double fmin_st = INFINITY;
    for (int k = 0; k < r.n_live; k++)
        if (m->droppers[r.live_dropper[k]].kind == OLE_DROPPER_STITCH)
            for (size_t j = 0; j < r.n_samples; j++) fmin_st = fmin(fmin_st, r.dropper_N[(size_t)k * r.n_samples + j]);
    NOTE("300 km/h: %ld of %ld dropper slackenings are stitch droppers'; %d stitch stress locations",
         stitch_slack, r.ev_count[OLE_EV_DROPPER_SLACK], r.n_xloc);
    CHECK(stitch_slack > 0 && fmin_st == 0.0);
    CHECK(r.n_xloc == 3 * 5);   /* 3 stitch wires: two clamps, two droppers, the support */
    ole_results_free(&r);
    ole_model_free(m);
    ole_desc_free(&d);
}

/* bad wire lists: a clear message naming the file, the line and the field */
TEST(wires_file_errors)
{
    static const struct { const char *wires, *field, *what; } bad[] = {
        { "  wires:\n    - {role: messenger, tension_N: 16000, mass_kg_m: 1.07, EI_Nm2: 100}\n",
          "catenary.wires", "no wire of role contact" },
        { "  wires:\n    - {role: contact, tension_N: 2.0e4, mass_kg_m: 1.35, EI_Nm2: 195}\n",
          "catenary.wires", "no wire of role messenger" },
        { LIST "    - {role: messenger, tension_N: 16000, mass_kg_m: 1.07, EI_Nm2: 100}\n",
          "catenary.wires[2]", "a second messenger" },
        { LIST "    - {role: feeder, tension_N: 1, mass_kg_m: 1, EI_Nm2: 1}\n",
          "catenary.wires[2].role", "must be one of contact, messenger, stitch, auxiliary" },
        { LIST "    - {name: cw, role: contact, tension_N: 1, mass_kg_m: 1, EI_Nm2: 1}\n",
          "catenary.wires[2].name", "another wire has this name" },
        { LIST "    - {role: stitch, tension_N: 2800, mass_kg_m: 0.31, EI_Nm2: 9, length_m: 18, droppers_m: [-4.5, 4.5], height_m: 1}\n",
          "catenary.wires[2].height_m", "only for role: auxiliary" },
        { LIST "    - {role: stitch, tension_N: 2800, mass_kg_m: 0.31, EI_Nm2: 9, length_m: 130, droppers_m: []}\n",
          "catenary.wires[2]", "must lie inside the spans either side" },
        { LIST "    - {role: stitch, tension_N: 2800, mass_kg_m: 0.31, EI_Nm2: 9, length_m: 18, droppers_m: [-5, 4.5]}\n",
          "catenary.wires[2].droppers_m[0]", "meets the contact wire where dropper 9 of span 1 does" },
        { LIST "    - {role: stitch, tension_N: 2800, mass_kg_m: 0.31, EI_Nm2: 9, length_m: 18, droppers_m: [-10, 4.5]}\n",
          "catenary.wires[2].droppers_m[0]", "strictly between the clamps" },
        { LIST "    - {role: stitch, tension_N: 2800, mass_kg_m: 0.31, EI_Nm2: 9, length_m: 18, droppers_m: [4.5], supports: [1]}\n",
          "catenary.wires[2].supports[0]", "an inner mast: 2 to 3" },
        { LIST "    - {role: stitch, tension_N: 2800, mass_kg_m: 0.31, EI_Nm2: 9, before_m: 9, length_m: 18, droppers_m: [4.5]}\n",
          "catenary.wires[2].length_m", "exclusive with before_m" },
        { LIST "    - {role: auxiliary, tension_N: 1.0e4, mass_kg_m: 1, EI_Nm2: 10}\n",
          "catenary.wires[2].height_m", "missing required key" },
        { PAIR "  wires:\n    - {role: contact, tension_N: 2.0e4, mass_kg_m: 1.35, EI_Nm2: 195}\n",
          "catenary.contact_wire", "with catenary.wires" },
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char text[4096], err[OLE_ERRLEN] = "";
        ole_desc d;
        snprintf(text, sizeof text, "%s%s%s", HEAD, bad[i].wires, REST);
        int rc = load_text(text, &d, err, sizeof err);
        int ok = rc == OLE_EINPUT && strstr(err, "t.yaml:") && strstr(err, bad[i].field) && strstr(err, bad[i].what);
        if (!ok) printf("    case %zu: rc %d, message: %s\n", i, rc, err);
        CHECK(ok);
        if (rc == OLE_OK) ole_desc_free(&d);
    }
    /* hangers without an auxiliary messenger; masses on a named wire */
    char err[OLE_ERRLEN] = "";
    ole_desc d;
    const char *h = "name: t\ncatenary:\n  encumbrance_m: 1.2\n  spans:\n    - {length_m: 60, droppers_m: [30], hangers_m: [10]}\n"
                    PAIR REST;
    CHECK(load_text(h, &d, err, sizeof err) == OLE_EINPUT && strstr(err, "catenary.spans[0].hangers_m") &&
          strstr(err, "need an auxiliary messenger"));
    const char *y = HEAD LIST "    - {name: y, role: stitch, tension_N: 2800, mass_kg_m: 0.31, EI_Nm2: 9, length_m: 18, "
                    "droppers_m: [4.5], supports: [3]}\n" REST_A "  masses: [{wire: y, x_m: 122, mass_kg: 1}]\n" REST_B;
    CHECK(load_text(y, &d, err, sizeof err) == OLE_OK);
    ole_model *m = fx_compile(&d);
    CHECK(m && m->nodes[m->mass_node[0]].wire == m->n_wires - 1 && m->wires[m->n_wires - 1].mast == 2);
    ole_model_free(m);
    ole_desc_free(&d);
    const char *z = HEAD LIST REST_A "  masses: [{wire: yy, x_m: 122, mass_kg: 1}]\n" REST_B;
    CHECK(load_text(z, &d, err, sizeof err) == OLE_EINPUT && strstr(err, "catenary.masses[0].wire") &&
          strstr(err, "must be one of contact, messenger, got 'yy'"));
}

/* a route whose tension sections are stitched: three sections of 6 spans with stitch wires at every inner
 * support, 2-span overlaps (the leaving wire raised 0.3 m to its anchor, the arriving one mirrored); the
 * sections joining as the pantograph reaches them give the run of every section integrated throughout,
 * and a one-section route is the stitched model's own run */
static void stitched_section(ole_route_section *s, double x0, const char *name, int first, int last)
{
    double xs[2] = { -4.5, 4.5 };
    memset(s, 0, sizeof *s);
    fx_reference_spans(&s->d, 6);
    s->d.element_max_m = 0.5;
    fx_stitch(&s->d, 9.0, 9.0, 2, xs, 2800, 0.31, 9.75);
    if (!first) s->d.spans[0].contact_lift_m = 0.3;
    if (!last) s->d.last_contact_lift_m = 0.3;
    s->x0_m = x0;
    s->length_m = ole_desc_line_length(&s->d);
    s->overlap_spans = first ? 0 : 2;
    snprintf(s->name, sizeof s->name, "%s", name);
}

static int route_run(ole_route_section *sec, int n, double end_m, int all_active, ole_route_results *res)
{
    ole_route rt;
    memset(&rt, 0, sizeof rt);
    rt.n_sec = n;
    rt.sec = sec;
    rt.d = sec[0].d;
    rt.d.start_x_m = 0;
    rt.d.end_x_m = end_m;
    rt.d.integrator = OLE_INT_NEWMARK;
    for (int i = 0; i < n; i++) if (sec[i].x0_m + sec[i].length_m > rt.length_m) rt.length_m = sec[i].x0_m + sec[i].length_m;
    rt.d.window_m[0] = 60; rt.d.window_m[1] = end_m - 60;
    ole_route_opts o;
    char err[OLE_ERRLEN];
    ole_route_opts_default(&rt, &o);
    o.o.speed_kmh = 250;
    o.all_active = all_active;
    memset(res, 0, sizeof *res);
    int rc = ole_route_simulate(&rt, &o, res, err, sizeof err);
    if (rc) printf("    route: %s\n", err);
    return rc;
}

TEST(wires_route_of_stitched_sections)
{
    ole_route_section s[3];
    stitched_section(&s[0], 0.0, "A", 1, 0);
    stitched_section(&s[1], 240.0, "B", 0, 0);
    stitched_section(&s[2], 480.0, "C", 0, 1);
    ole_route_results a, b;
    CHECK(route_run(s, 3, 780.0, 0, &a) == 0);
    CHECK(route_run(s, 3, 780.0, 1, &b) == 0);
    double d = a.n_samples == b.n_samples ? fx_max_abs_diff(a.force_N, b.force_N, a.n_samples) : INFINITY;
    NOTE("three stitched sections, 250 km/h: activated as reached against all integrated: max force difference %g N "
         "(%ld dropper slackenings, at most %d sections at once)", d, a.ev_count[OLE_EV_DROPPER_SLACK], a.max_active);
    CHECK(d <= 1e-9 && a.max_active == 2);
    ole_route_results_free(&a);
    ole_route_results_free(&b);
    /* one section: the model's own run */
    ole_route_results r1;
    CHECK(route_run(s, 1, 300.0, 0, &r1) == 0);
    ole_desc d0 = s[0].d;
    d0.end_x_m = 300.0;
    d0.window_m[0] = 60; d0.window_m[1] = 240;
    ole_model *m = fx_compile(&d0);
    ole_run_opts o;
    ole_run_opts_default(&d0, &o);
    o.speed_kmh = 250;
    o.integrator = OLE_INT_NEWMARK;
    ole_results r;
    CHECK(m && fx_simulate(m, &o, &r) == 0);
    double d1 = r.n_samples == r1.n_samples ? fx_max_abs_diff(r.force_N, r1.force_N, r.n_samples) : INFINITY;
    NOTE("one stitched section as a route against the model's run: max force difference %g N", d1);
    CHECK(d1 <= 1e-9);
    ole_results_free(&r);
    ole_route_results_free(&r1);
    ole_model_free(m);
    for (int i = 0; i < 3; i++) ole_desc_free(&s[i].d);
}

/* the modal reduction of a stitched catenary: with every mode (a dense basis) the full model's run, for
 * IDA, CVODE and Newmark (moving constant forces: linear, no dropper slackens) */
TEST(wires_modal_stitched_all_modes)
{
    ole_desc d;
    double xs[2] = { -4.5, 4.5 };
    fx_reference_spans(&d, 2);
    fx_stitch(&d, 9.0, 9.0, 2, xs, 2800, 0.31, 9.75);
    d.panto[0].static_force_N = 10;
    d.speed_kmh = 150;
    fx_check_modal_all_modes(&d, "stitched, ");
    ole_desc_free(&d);
}

/* the stitched validation example: a case file like the EN 50318:2002 ones, its model a stitched catenary */
TEST(wires_stitched_validation_case)
{
    ole_case c;
    char err[OLE_ERRLEN];
    int rc = ole_case_load("validation/en50318-2018/stitched-example.yaml", &c, err, sizeof err);
    if (rc) { printf("    %s\n", err); CHECK(0); return; }
    ole_desc d;
    CHECK(ole_desc_load(c.model, NULL, 0, &d, err, sizeof err) == OLE_OK);
    int stitch = 0;
    for (int i = 0; i < d.n_xwires; i++) stitch += d.xwires[i].role == OLE_ROLE_STITCH;
    CHECK(stitch == 1 && c.speed_kmh == 250);
    for (int q = 0; q < OLE_NQ; q++) CHECK(!isnan(c.band[q][0]) && c.band[q][0] <= c.band[q][1]);
    ole_desc_free(&d);
    ole_case_free(&c);
}
