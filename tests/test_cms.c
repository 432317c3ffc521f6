/* test_cms.c: component mode synthesis (cms.c, cms_system.c, cms_newmark.c, cms_newton.c): a span's
 * fixed-interface modes are its own eigen-solution; with every interior mode kept the reduced model is
 * the full one (static deflection, frequencies, a Newmark run and an IDA run); spans share a component
 * exactly when their component matrices agree; every output of a run exists and agrees; a sample's pool rows
 * by runs of spans are each span's own. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "test.h"
#include "fixtures.h"
#include "reduce/cms_system.h"
#include "model/assemble.h"
#include "numeric/linsolve.h"

static int build(const ole_model *m, double fmax, int stat, ole_system *s, ole_cms *c)
{
    char err[OLE_ERRLEN];
    ole_run_opts o;
    ole_run_opts_default(&m->desc, &o);
    int rc = ole_system_init(s, m, &o, err, sizeof err);
    ole_cms_opts co = { fmax, stat, stat, NULL, 0 };
    if (!rc) rc = ole_cms_build(m, s, &co, c, err, sizeof err);
    if (rc) printf("    %s\n", err);
    return rc;
}

/* one span, its masts' DOFs fixed: the component's modes are the eigenpairs of the FE model
 * restricted to the span's interior (every DOF off the masts) */
TEST(cms_span_fixed_interface_modes)
{
    ole_desc d;
    fx_reference_spans(&d, 1);
    ole_model *m = fx_compile(&d);
    CHECK(m != NULL);
    if (!m) { ole_desc_free(&d); return; }
    ole_system s;
    ole_cms c;
    CHECK(build(m, 60.0, 0, &s, &c) == 0);
    CHECK(c.n_cls == 1 && c.n_spans == 1);
    const ole_cms_class *k = &c.cl[0];
    int n = m->n_dof, ni = k->ni, *keep = malloc(sizeof(int) * (size_t)n);
    for (int i = 0; i < n; i++) keep[i] = c.dof_span[i] == 0 ? c.dof_loc[i] : -1;
    ole_csc K, M;
    CHECK(ole_csc_sub(&m->K, keep, ni, &K) == 0 && ole_csc_sub(&m->M, keep, ni, &M) == 0);
    double *lam = malloc(sizeof(double) * (size_t)ni), *phi = malloc(sizeof(double) * (size_t)ni * (size_t)ni);
    char err[OLE_ERRLEN];
    CHECK(ole_eig_dense(&K, &M, ni, lam, phi, err, sizeof err) == 0);
    double ew = 0, ev = 0;
    for (int q = 0; q < k->n_eig; q++) {
        ew = fmax(ew, fabs(k->w2[q] - lam[q]) / lam[q]);
        double dot = 0, nrm = 0;   /* the same shape up to its sign: |phi_cms . M phi_dense| = 1 */
        double *mx = malloc(sizeof(double) * (size_t)ni), *x = malloc(sizeof(double) * (size_t)ni);
        for (int i = 0; i < ni; i++) x[i] = k->phi[(size_t)i * k->k + q];
        ole_csc_mul(&M, phi + (size_t)q * ni, mx);
        for (int i = 0; i < ni; i++) { dot += x[i] * mx[i]; nrm += phi[(size_t)q * ni + i] * mx[i]; }
        ev = fmax(ev, fabs(fabs(dot) - 1.0) + fabs(nrm - 1.0));
        free(mx); free(x);
    }
    NOTE("%d fixed-interface modes below 60 Hz of %d interior DOFs: largest relative difference of w^2 %.1e, of |phi . M phi_dense| - 1 %.1e",
         k->n_eig, ni, ew, ev);
    CHECK(k->n_eig > 20 && k->n_eig < ni);
    CHECK(ew < 1e-10);
    CHECK(ev < 1e-8);
    CHECK(sqrt(k->w2[k->n_eig - 1]) / (2 * OLE_PI) <= 60.0 && sqrt(lam[k->n_eig]) / (2 * OLE_PI) > 60.0);
    free(lam); free(phi); free(keep);
    ole_csc_free(&K); ole_csc_free(&M);
    ole_cms_free(&c);
    ole_system_free(&s);
    ole_model_free(m);
    ole_desc_free(&d);
}

/* every interior mode kept: T is square and the reduced model the full one: the static deflection
 * under a point load and the lowest frequencies within 1e-8 relative */
TEST(cms_all_modes_reproduce_the_model)
{
    ole_desc d;
    fx_reference_spans(&d, 3);
    d.element_max_m = 1.0;
    ole_model *m = fx_compile(&d);
    CHECK(m != NULL);
    if (!m) { ole_desc_free(&d); return; }
    ole_system s;
    ole_cms c;
    CHECK(build(m, INFINITY, 1, &s, &c) == 0);
    CHECK(c.nx == m->n_dof);
    CHECK(c.n_static == 0);   /* every static shape lies in the modes' span */
    ole_csc Mr, Kr;
    CHECK(ole_cms_matrices(&c, &Mr, &Kr) == 0);
    char err[OLE_ERRLEN];
    int n = m->n_dof, nx = c.nx;
    double worst = 0;
    for (int trial = 0; trial < 3; trial++) {   /* a point load on the contact wire, the messenger, a mast's contact wire */
        int node = trial == 0 ? m->n_nodes_c / 2 + 3 : trial == 1 ? m->n_nodes_c + 17 : m->mast_node_c[1];
        int dof = m->nodes[node].dof_u;
        double *f = calloc((size_t)n, sizeof(double)), *x = calloc((size_t)nx, sizeof(double)), *u = calloc((size_t)n, sizeof(double));
        f[dof] = 100.0;
        ole_klu *F = ole_klu_factor(&m->K, err, sizeof err), *Fr = ole_klu_factor(&Kr, err, sizeof err);
        CHECK(F && Fr);
        if (F && Fr) {
            ole_klu_solve(F, f, 1);
            int lo = nx, hi = 0;
            ole_cms_add_row(&c, dof, 100.0, x, &lo, &hi);   /* T^T f */
            ole_klu_solve(Fr, x, 1);
            ole_cms_expand(&c, x, u);
            worst = fmax(worst, fx_max_abs_diff(u, f, (size_t)n) / fx_max_abs(f, (size_t)n));
        }
        ole_klu_free(F); ole_klu_free(Fr);
        free(f); free(x); free(u);
    }
    double *lf = malloc(sizeof(double) * (size_t)n), *lr = malloc(sizeof(double) * (size_t)nx), wf = 0;
    CHECK(ole_eig_dense(&m->K, &m->M, n, lf, NULL, err, sizeof err) == 0);
    CHECK(ole_eig_dense(&Kr, &Mr, nx, lr, NULL, err, sizeof err) == 0);
    for (int i = 0; i < 20; i++) wf = fmax(wf, fabs(lr[i] - lf[i]) / lf[i]);
    NOTE("%d DOFs, %d spans (%d component): static deflection within %.1e relative, 20 lowest w^2 within %.1e",
         n, c.n_spans, c.n_cls, worst, wf);
    CHECK(worst < 1e-8);
    CHECK(wf < 1e-8);
    free(lf); free(lr);
    ole_csc_free(&Mr); ole_csc_free(&Kr);
    ole_cms_free(&c);
    ole_system_free(&s);
    ole_model_free(m);
    ole_desc_free(&d);
}

/* identical spans share one component; one dropper moved by 0.5 m makes its span a component of its
 * own; the end spans (a fixed contact-wire end) share the inner spans' interior */
TEST(cms_shared_components)
{
    for (int moved = 0; moved < 2; moved++) {
        ole_desc d;
        fx_reference_spans(&d, 5);
        if (moved) d.spans[2].dropper_x_m[4] += 0.5;
        ole_model *m = fx_compile(&d);
        CHECK(m != NULL);
        if (!m) { ole_desc_free(&d); continue; }
        ole_system s;
        ole_cms c;
        CHECK(build(m, 40.0, 1, &s, &c) == 0);
        NOTE("%s: %d spans, %d component(s); span classes %d %d %d %d %d", moved ? "one dropper moved" : "identical spans",
             c.n_spans, c.n_cls, c.sp[0].cls, c.sp[1].cls, c.sp[2].cls, c.sp[3].cls, c.sp[4].cls);
        CHECK(c.n_cls == 1 + moved);
        for (int i = 0; i < 5; i++) CHECK(c.sp[i].cls == (moved && i == 2 ? 1 : 0));
        if (!moved) CHECK(c.cl[0].n_spans == 5);
        ole_cms_free(&c);
        ole_system_free(&s);
        ole_model_free(m);
        ole_desc_free(&d);
    }
}

static int simulate(const ole_model *m, const ole_run_opts *o, ole_results *r)
{
    char err[OLE_ERRLEN];
    int rc = ole_simulate(m, o, r, err, sizeof err);
    if (!rc) rc = ole_postprocess(m, r, err, sizeof err);
    if (rc) printf("    simulate failed: %s\n", err);
    return rc;
}

/* d's CMS Newmark run with every interior mode kept against its full Newmark run: the same (contact force,
 * droppers, supports, uplift, curvatures of the contact wire, the messenger and the stitch wires, events);
 * n_cls components */
static void all_modes_newmark(ole_desc *d, int n_cls, const char *what)
{
    ole_model *m = fx_compile(d);
    CHECK(m != NULL);
    if (!m) return;
    ole_run_opts o;
    ole_run_opts_default(d, &o);
    o.integrator = OLE_INT_NEWMARK;
    ole_results rf, rc;
    CHECK(simulate(m, &o, &rf) == 0);
    o.reduction = OLE_RED_CMS;
    o.fmax_hz = 1e9;
    CHECK(simulate(m, &o, &rc) == 0);
    size_t ns = rf.n_samples, nm = (size_t)m->n_masts;
    CHECK(rc.n_samples == ns && rc.n_xloc == rf.n_xloc);
    double fmx = fx_max_abs(rf.force_N, ns), df = fx_max_abs_diff(rf.force_N, rc.force_N, ns);
    double dd = fx_max_abs_diff(rf.dropper_N, rc.dropper_N, ns * (size_t)rf.n_live);
    double dsup = fx_max_abs_diff(rf.support_N, rc.support_N, ns * nm), dup = fx_max_abs_diff(rf.uplift_m, rc.uplift_m, ns * nm);
    double dk = fx_max_abs_diff(rf.cw_kappa, rc.cw_kappa, ns * (size_t)rf.n_sloc), dm = fx_max_abs_diff(rf.msg_kappa, rc.msg_kappa, ns * nm);
    double dx = fx_max_abs_diff(rf.xw_kappa, rc.xw_kappa, ns * (size_t)rf.n_xloc), xmx = fx_max_abs(rf.xw_kappa, ns * (size_t)rf.n_xloc);
    long slack = rf.ev_count[OLE_EV_DROPPER_SLACK];
    NOTE("%s: contact force max %.1f N, CMS - full %.1e N; droppers %.1e N, supports %.1e N, uplift %.1e m, curvatures %.1e / %.1e 1/m; "
         "stitch wires' curvatures (%d locations, max %.1e 1/m) %.1e 1/m; slack events %ld / %ld, contact losses %ld / %ld; %d components",
         what, fmx, df, dd, dsup, dup, dk, dm, rf.n_xloc, xmx, dx, slack, rc.ev_count[OLE_EV_DROPPER_SLACK],
         rf.ev_count[OLE_EV_CONTACT_LOSS], rc.ev_count[OLE_EV_CONTACT_LOSS], rc.cms_components);
    CHECK(slack > 10);   /* the case is non-linear */
    CHECK(df < 1e-7 * fmx);
    CHECK(dd < 1e-6 && dsup < 1e-6 && dup < 1e-11 && dk < 1e-9 && dm < 1e-9 && dx < 1e-9);
    for (int k = 0; k < OLE_EV_KINDS; k++) CHECK(rc.ev_count[k] == rf.ev_count[k]);
    CHECK(rc.n_modes + rc.cms_interface == m->n_dof && rc.cms_components == n_cls);
    ole_results_free(&rf);
    ole_results_free(&rc);
    ole_model_free(m);
}

/* every interior mode kept: CMS Newmark is the full Newmark run, slack droppers and contact losses included */
TEST(cms_newmark_all_modes_is_full_newmark)
{
    ole_desc d;
    fx_reference_spans(&d, 3);
    d.element_max_m = 1.0;
    d.speed_kmh = 300;
    d.window_m[0] = 60; d.window_m[1] = 120;
    all_modes_newmark(&d, 1, "reference spans");
    ole_desc_free(&d);
}

/* a stitch wire at each inner mast (18 m, a stitch dropper 4.5 m either side): its DOFs at the mast are
 * that mast's interface, its two halves inside the adjacent spans' components; with every mode kept CMS
 * is the full run, its curvatures included; spans 1 and 3 (one stitch half each) differ from each other */
TEST(cms_stitch_wire)
{
    ole_desc d;
    fx_reference_spans(&d, 3);
    d.element_max_m = 1.0;
    d.speed_kmh = 300;
    d.window_m[0] = 60; d.window_m[1] = 120;
    const double xs[2] = { -4.5, 4.5 };
    fx_stitch(&d, 9.0, 9.0, 2, xs, 2800, 0.31, 9.7);
    ole_model *m = fx_compile(&d);
    CHECK(m != NULL);
    if (!m) { ole_desc_free(&d); return; }
    ole_system s;
    ole_cms c;
    CHECK(build(m, 1e9, 1, &s, &c) == 0);
    int at_mast = 0, inside = 0, wrong = 0;
    for (int i = 0; i < m->n_nodes; i++) {
        const ole_node *nd = &m->nodes[i];
        if (m->wires[nd->wire].role != OLE_ROLE_STITCH || nd->dof_r < 0) continue;
        int mast = -1;
        for (int j = 1; j + 1 < m->n_masts; j++) if (fabs(nd->x_m - m->mast_x_m[j]) < 1e-9) mast = j;
        int span = c.dof_span[nd->dof_r];
        if (mast >= 0) { at_mast++; wrong += span != -1; }
        else { inside++; wrong += span < 0 || !(nd->x_m > m->mast_x_m[span] && nd->x_m < m->mast_x_m[span + 1]); }
    }
    NOTE("stitch wires: %d nodes at the masts (interface), %d inside spans, %d misplaced; %d components", at_mast, inside, wrong, c.n_cls);
    CHECK(at_mast == 2 && inside > 30 && wrong == 0);
    CHECK(c.n_cls == 3);
    ole_cms_free(&c);
    ole_system_free(&s);
    ole_model_free(m);
    all_modes_newmark(&d, 3, "stitched spans");
    ole_desc_free(&d);
}

/* IDA and CVODE on the component system: every mode kept, within the tolerances of the full IDA run;
 * truncated at 120 Hz, the EN 50318 statistics within 0.5 N */
TEST(cms_ida_cvode)
{
    ole_desc d;
    fx_reference_spans(&d, 3);
    d.speed_kmh = 300;
    d.window_m[0] = 60; d.window_m[1] = 120;
    ole_model *m = fx_compile(&d);
    CHECK(m != NULL);
    if (!m) { ole_desc_free(&d); return; }
    ole_run_opts o;
    ole_run_opts_default(&d, &o);
    ole_results rf, rc;
    CHECK(simulate(m, &o, &rf) == 0);
    double vf[OLE_NQ], vc[OLE_NQ];
    ole_case_values(&rf, vf);
    for (int run = 0; run < 3; run++) {
        o.reduction = OLE_RED_CMS;
        o.fmax_hz = run == 2 ? 120.0 : 1e9;
        o.integrator = run == 1 ? OLE_INT_CVODE : OLE_INT_IDA;
        CHECK(simulate(m, &o, &rc) == 0);
        ole_case_values(&rc, vc);
        double worst = 0;
        for (int q = 0; q < 7; q++) worst = fmax(worst, fabs(vc[q] - vf[q]));
        NOTE("%s, %s: largest difference of the 7 statistics from the full IDA run %.3f (N, mm); steps %ld / %ld",
             run == 1 ? "CVODE" : "IDA", run == 2 ? "120 Hz" : "every mode", worst, rc.steps, rf.steps);
        CHECK(worst < (run == 2 ? 0.5 : 0.3));
        ole_results_free(&rc);
    }
    ole_results_free(&rf);
    ole_model_free(m);
    ole_desc_free(&d);
}

/* a sample's pool rows, one product per run of consecutive spans of one class in motion, are each span's rows
 * on its own coordinates: five spans, the middle one a component of its own, one at rest (its rows stay 0) */
TEST(cms_pool_rows_by_runs)
{
    ole_desc d;
    fx_reference_spans(&d, 5);
    d.spans[2].dropper_x_m[4] += 0.5;
    ole_model *m = fx_compile(&d);
    CHECK(m != NULL);
    if (!m) { ole_desc_free(&d); return; }
    char err[OLE_ERRLEN];
    ole_run_opts o;
    ole_run_opts_default(&m->desc, &o);
    ole_system s;
    ole_csys cs;
    ole_cms_opts co = { 40.0, 1, 1, NULL, 0 };
    CHECK(ole_system_init(&s, m, &o, err, sizeof err) == 0);
    CHECK(ole_csys_init(&cs, &s, &co, err, sizeof err) == 0);
    CHECK(cs.c.n_cls == 2);
    double *x = malloc(sizeof(double) * (size_t)cs.nx), worst = 0, big = 0;
    unsigned char act[5] = { 1, 1, 1, 0, 1 };
    for (int i = 0; i < cs.nx; i++) x[i] = sin(0.37 * i + 0.1) * 1e-3;
    cs.active = act;
    for (int all = 1; all <= 2; all++) {
        memset(cs.ypool, 0, sizeof(double) * (size_t)cs.c.n_spans * (size_t)cs.maxpool);
        ole_csys_pool_eval(&cs, x, all);
        for (int sp = 0; sp < cs.c.n_spans; sp++) {
            const ole_cms_span *p = &cs.c.sp[sp];
            const ole_cms_class *k = &cs.c.cl[p->cls];
            const ole_cpool *P = &cs.pool[p->cls];
            for (int r = 0; r < P->n; r++) {
                double v = 0, got = cs.ypool[(size_t)sp * cs.maxpool + r];
                const double *a = P->A + (size_t)r * P->w;
                for (int q = 0; q < k->k; q++) v += a[q] * x[p->eo + q];
                for (int j = 0; j < p->nb; j++) v += a[k->k + p->bcol[j]] * x[cs.c.xB[p->bif[j]]];
                if (!act[sp] || (all == 2 && r < P->nd)) v = 0;   /* (not evaluated) */
                worst = fmax(worst, fabs(got - v));
                big = fmax(big, fabs(v));
            }
        }
    }
    NOTE("5 spans, 2 components, span 4 at rest: pool rows by runs against each span's own sums: %.1e of %.1e", worst, big);
    CHECK(big > 0 && worst <= 1e-12 * big);
    cs.active = NULL;
    free(x);
    ole_csys_free(&cs);
    ole_system_free(&s);
    ole_model_free(m);
    ole_desc_free(&d);
}
