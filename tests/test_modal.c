/* test_modal.c: the modal reduction (modal.c, modal_system.c, integrate_modal.c):
 * orthonormality of the basis, the structured Newton solver against a dense
 * finite-difference Jacobian, agreement with the full model in a linear case
 * (moving constant force, every mode kept) and in the non-linear reference case. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "test.h"
#include "fixtures.h"
#include "reduce/modal_system.h"
/* (modal_system.h declares ole_modes_static, the static correction vectors) */


/* Phi^T M Phi = I and Phi^T K Phi = diag(w^2) */
TEST(modal_basis_orthonormal)
{
    ole_desc d;
    fx_reference_spans(&d, 2);
    ole_model *m = fx_compile(&d);
    CHECK(m != NULL);
    if (!m) { ole_desc_free(&d); return; }
    char err[OLE_ERRLEN];
    for (int dense = 0; dense < 2; dense++) {
        ole_modes b;
        int nev = dense ? m->n_dof : 60;
        int rc = dense ? ole_modes_compute(m, nev, 0, &b, err, sizeof err)
                       : (b = (ole_modes){ 0 }, b.n_dof = m->n_dof, b.n_modes = nev,
                          b.omega2 = malloc(sizeof(double) * nev), b.phi = malloc(sizeof(double) * nev * m->n_dof),
                          ole_eig_arpack(&m->K, &m->M, nev, 0.0, b.omega2, b.phi, err, sizeof err));
        CHECK(rc == 0);
        if (rc) { printf("    %s\n", err); ole_modes_free(&b); continue; }
        int n = m->n_dof, N = b.n_modes;
        double *Mx = malloc(sizeof(double) * n), *Kx = malloc(sizeof(double) * n), eM = 0, eK = 0;
        for (int j = 0; j < N; j++) {
            ole_csc_mul(&m->M, b.phi + (size_t)j * n, Mx);
            ole_csc_mul(&m->K, b.phi + (size_t)j * n, Kx);
            for (int i = 0; i < N; i++) {
                double sm = 0, sk = 0;
                for (int k = 0; k < n; k++) { sm += b.phi[(size_t)i * n + k] * Mx[k]; sk += b.phi[(size_t)i * n + k] * Kx[k]; }
                eM = fmax(eM, fabs(sm - (i == j)));
                eK = fmax(eK, fabs(sk - (i == j ? b.omega2[j] : 0)) / b.omega2[N - 1]);
            }
        }
        NOTE("%s, %d modes of %d DOFs (%.2f .. %.1f Hz): max |Phi^T M Phi - I| = %.2e, max |Phi^T K Phi - W^2| / w_max^2 = %.2e",
             dense ? "LAPACK" : "ARPACK", N, n, sqrt(b.omega2[0]) / (2 * OLE_PI), sqrt(b.omega2[N - 1]) / (2 * OLE_PI), eM, eK);
        CHECK(eM < 1e-10);
        CHECK(eK < 1e-10);
        free(Mx); free(Kx);
        if (!dense) {   /* with the static correction vectors of the droppers and the contact wire */
            double *ps = NULL, *ws = NULL;
            int ns = 0;
            CHECK(ole_modes_static(m, &b, N, 0.5, &ps, &ws, &ns, err, sizeof err) == 0);
            int Nt = N + ns;
            double *V = malloc(sizeof(double) * (size_t)n * Nt), *w2 = malloc(sizeof(double) * Nt);
            memcpy(V, b.phi, sizeof(double) * (size_t)n * N);
            memcpy(V + (size_t)n * N, ps, sizeof(double) * (size_t)n * ns);
            memcpy(w2, b.omega2, sizeof(double) * N);
            memcpy(w2 + N, ws, sizeof(double) * ns);
            double *MV = malloc(sizeof(double) * (size_t)n * Nt), *KV = malloc(sizeof(double) * (size_t)n * Nt);
            for (int j = 0; j < Nt; j++) { ole_csc_mul(&m->M, V + (size_t)j * n, MV + (size_t)j * n); ole_csc_mul(&m->K, V + (size_t)j * n, KV + (size_t)j * n); }
            double w2max = 0;
            for (int j = 0; j < Nt; j++) w2max = fmax(w2max, w2[j]);
            eM = eK = 0;
            for (int i = 0; i < Nt; i++)
                for (int j = 0; j < Nt; j++) {
                    double sm = 0, sk = 0;
                    for (int k = 0; k < n; k++) { sm += V[(size_t)i * n + k] * MV[(size_t)j * n + k]; sk += V[(size_t)i * n + k] * KV[(size_t)j * n + k]; }
                    eM = fmax(eM, fabs(sm - (i == j)));
                    eK = fmax(eK, fabs(sk - (i == j ? w2[j] : 0)) / w2max);
                }
            NOTE("%d modes + %d static correction vectors (%d droppers, contact wire every 0.5 m; Ritz values up to %.0f Hz): "
                 "max |V^T M V - I| = %.2e, max |V^T K V - W^2| / w_max^2 = %.2e", N, ns, 18, sqrt(w2max) / (2 * OLE_PI), eM, eK);
            CHECK(ns > 18 + 200);
            CHECK(eM < 1e-10);
            CHECK(eK < 1e-10);
            free(V); free(w2); free(MV); free(KV); free(ps); free(ws);
        }
        ole_modes_free(&b);
    }
    ole_model_free(m);
    ole_desc_free(&d);
}

/* the structured solve of (cj I - df/dy) x = b against a dense finite-difference Jacobian,
 * in a state with the contact closed and some droppers slack */
TEST(modal_newton_solver)
{
    ole_desc d;
    fx_reference_spans(&d, 2);
    d.start_x_m = 30;
    ole_model *m = fx_compile(&d);
    CHECK(m != NULL);
    if (!m) { ole_desc_free(&d); return; }
    char err[OLE_ERRLEN];
    ole_modes b;
    CHECK(ole_modes_compute(m, 40, 0, &b, err, sizeof err) == 0);
    ole_run_opts o;
    ole_run_opts_default(&d, &o);
    ole_system s;
    CHECK(ole_system_init(&s, m, &o, err, sizeof err) == 0);
    ole_msys ms;
    CHECK(ole_msys_init(&ms, &s, &b, 40, NULL, NULL, 0, err, sizeof err) == 0);
    int ny = ms.ny, N = ms.N;
    double *y = calloc(ny, sizeof(double)), *f0 = calloc(ny, sizeof(double)), *f1 = calloc(ny, sizeof(double));
    double *A = calloc((size_t)ny * ny, sizeof(double)), *x = calloc(ny, sizeof(double)), *bb = calloc(ny, sizeof(double));
    /* a state that lifts the wire under the contact point (droppers there go slack) */
    srand(7);
    const double *ph = ms.phic + (size_t)(2 * 60) * N;   /* contact-wire node 60: x = 30 m */
    double s2 = 0;
    for (int k = 0; k < N; k++) s2 += ph[k] * ph[k];
    for (int k = 0; k < N; k++) {
        y[k] = 3e-2 / s2 * ph[k];   /* 30 mm up at x = 30 m */
        y[N + k] = 0.01 * ((double)rand() / RAND_MAX - 0.5);
    }
    for (int dd = 3; dd <= 5; dd++) {   /* droppers 3..5: 5 mm of compression each */
        const double *bd = ms.B + (size_t)dd * N;
        double bb2 = 0;
        for (int k = 0; k < N; k++) bb2 += bd[k] * bd[k];
        for (int k = 0; k < N; k++) y[k] -= 5e-3 / bb2 * bd[k];
    }
    y[2 * N] = getenv("HEAD") ? atof(getenv("HEAD")) : 0.04;   /* head lifted: contact closed */
    double t = 0.0, cj = 250.0;
    for (int rfx = 0; rfx < 2; rfx++) {
    if (rfx) CHECK(ole_msys_resflex(&ms, err, sizeof err) == 0);
    double g[256];
    ole_msys_roots(&ms, t, y, g);
    int slack = 0;
    for (int i = 0; i < s.nd; i++) slack += g[i] <= 0;
    NOTE("state: %d of %d droppers slack, contact penetration %.3g m", slack, s.nd, g[s.nd]);
    CHECK(g[s.nd] > 0);
    ole_msys_rhs(&ms, t, y, f0);
    for (int j = 0; j < ny; j++) {          /* A = cj I - df/dy, by central differences */
        double h = 1e-7 * fmax(1e-3, fabs(y[j]));
        double yj = y[j];
        y[j] = yj + h; ole_msys_rhs(&ms, t, y, f1);
        y[j] = yj - h; ole_msys_rhs(&ms, t, y, x);
        y[j] = yj;
        for (int i = 0; i < ny; i++) A[(size_t)i * ny + j] = (i == j ? cj : 0) - (f1[i] - x[i]) / (2 * h);
    }
    for (int i = 0; i < ny; i++) bb[i] = sin(1.0 + i);
    memcpy(x, bb, sizeof(double) * ny);
    CHECK(ole_msys_lin_setup(&ms, t, cj, y) == 0);
    NOTE("low-rank columns: %d (1 contact + %d slack droppers)", ms.nw, ms.nw - 1);
    CHECK(ms.nw == 1 + slack);
    ole_msys_lin_solve(&ms, x);
    double e = 0, bn = 0;
    for (int i = 0; i < ny; i++) {
        double s2 = 0, sa = 0;
        for (int j = 0; j < ny; j++) { s2 += A[(size_t)i * ny + j] * x[j]; sa += fabs(A[(size_t)i * ny + j] * x[j]); }
        e = fmax(e, fabs(s2 - bb[i]) / (sa + fabs(bb[i])));
        bn = fmax(bn, fabs(bb[i]));
    }
    NOTE("max_i |A x - b|_i / (|A| |x| + |b|)_i = %.2e (A by central differences)", e);
    NOTE("(%s the contact point's residual flexibility)", rfx ? "with" : "without");
    CHECK(e < 1e-6);
    (void)bn;
    }
    free(y); free(f0); free(f1); free(A); free(x); free(bb);
    ole_msys_free(&ms);
    ole_system_free(&s);
    ole_modes_free(&b);
    ole_model_free(m);
    ole_desc_free(&d);
}

/* The modal Newmark step (modal_newmark.c, mode by mode with the low-rank forces solved apart)
 * against the trapezoidal rule it implements, written with the modal system's own right-hand
 * side (ole_msys_rhs: the contact law, the slack droppers' corrections, the pantograph):
 * every step's end state must satisfy y1 - y0 - h/2 (f(y0) + f(y1)) = 0, through dropper
 * slackenings and contact losses, with and without the static correction vectors and the
 * contact point's residual flexibility. */
typedef struct { ole_msys *ms; double h, t0, *y0, *f0, *f1, worst; long steps, set_changes; unsigned char *act; } trap_ctx;

static void trap_step(double t, const double *y, void *ctx)
{
    trap_ctx *c = ctx;
    int ny = c->ms->ny, nd = c->ms->nd + c->ms->np;
    ole_msys_rhs(c->ms, t, y, c->f1);
    if (c->steps > 0) {
        for (int i = 0; i < ny; i++) {
            double r = y[i] - c->y0[i] - c->h / 2 * (c->f0[i] + c->f1[i]);
            double sc = fabs(y[i]) + fabs(c->y0[i]) + c->h * (fabs(c->f0[i]) + fabs(c->f1[i])) + 1e-300;
            c->worst = fmax(c->worst, fabs(r) / sc);
        }
        if (memcmp(c->act, c->ms->act, (size_t)nd)) c->set_changes++;
    }
    memcpy(c->act, c->ms->act, (size_t)nd);
    memcpy(c->y0, y, sizeof(double) * (size_t)ny);
    memcpy(c->f0, c->f1, sizeof(double) * (size_t)ny);
    c->t0 = t;
    c->steps++;
}

TEST(modal_newmark_is_the_trapezoidal_rule)
{
    ole_desc d;
    fx_reference_spans(&d, 2);
    d.speed_kmh = 300;
    ole_model *m = fx_compile(&d);
    CHECK(m != NULL);
    if (!m) { ole_desc_free(&d); return; }
    char err[OLE_ERRLEN];
    ole_modes b;
    CHECK(ole_modes_compute(m, 120, 0, &b, err, sizeof err) == 0);
    for (int st = 0; st < 2; st++) {
        ole_run_opts o;
        ole_run_opts_default(&d, &o);
        o.reduction = OLE_RED_MODAL;
        o.n_modes = 120;
        o.modes = &b;
        o.modal_static = st;
        o.integrator = OLE_INT_NEWMARK;
        o.newmark_dt_s = 1e-3;
        o.modes_cache_dir = NULL;
        ole_system s;
        CHECK(ole_system_init(&s, m, &o, err, sizeof err) == 0);
        double *phi_s = NULL, *w2_s = NULL;
        int ns = 0;
        if (st) CHECK(ole_modes_static(m, &b, 120, o.modal_contact_step_m, &phi_s, &w2_s, &ns, err, sizeof err) == 0);
        ole_msys ms;   /* the same system as the run's, for its right-hand side */
        CHECK(ole_msys_init(&ms, &s, &b, 120, phi_s, w2_s, ns, err, sizeof err) == 0);
        if (st) CHECK(ole_msys_resflex(&ms, err, sizeof err) == 0);
        trap_ctx c = { &ms, o.newmark_dt_s, 0, calloc(ms.ny, sizeof(double)), calloc(ms.ny, sizeof(double)),
                       calloc(ms.ny, sizeof(double)), 0, 0, 0, calloc((size_t)(ms.nd + ms.np), 1) };
        o.newmark_step_fn = trap_step;
        o.newmark_step_ctx = &c;
        ole_results r;
        CHECK(fx_simulate(m, &o, &r) == 0);
        long slack = r.ev_count[OLE_EV_DROPPER_SLACK];
        NOTE("%s: %ld steps, %ld dropper slackenings, %ld contact losses, %ld steps that changed the active set; "
             "worst |y1 - y0 - h/2 (f0 + f1)| / scale %.2e", st ? "with static vectors" : "modes only", c.steps, slack,
             r.ev_count[OLE_EV_CONTACT_LOSS], c.set_changes, c.worst);
        CHECK(c.steps == r.steps);
        CHECK(slack > 0 && c.set_changes > 0);   /* the non-linear parts were exercised */
        CHECK(c.worst < 1e-10);
        ole_results_free(&r);
        free(c.y0); free(c.f0); free(c.f1); free(c.act);
        ole_msys_free(&ms);
        free(phi_s); free(w2_s);
        ole_system_free(&s);
    }
    ole_modes_free(&b);
    ole_model_free(m);
    ole_desc_free(&d);
}

/* Linear case: a constant force moving along two spans (o.moving_force), small enough that
 * every dropper stays taut and the contact never opens, so the full model is linear; with
 * every mode kept (LAPACK, n modes) the modal run is the same equations in another basis
 * and must agree with the full run to the integration tolerance. */
TEST(modal_linear_all_modes)
{
    ole_desc d;
    fx_reference_spans(&d, 2);
    d.panto[0].static_force_N = 10;
    d.speed_kmh = 150;
    fx_check_modal_all_modes(&d, "");
    ole_desc_free(&d);
}

/* Convergence on the reference type (4 spans of fx_reference, 0.5 m elements, the
 * contact point from 0 to 240 m, window 60..180 m) at both validation speeds: 700 modes
 * (99 Hz, 5 x the 20 Hz band) with the droppers' static correction vectors and the contact point's residual
 * flexibility (the default) meet the targets against the full model with the
 * same integrator (IDA); the modes alone do not (noted). */
TEST(modal_reference_convergence)
{
    ole_desc d;
    fx_reference_spans(&d, 4);
    d.window_m[0] = 60; d.window_m[1] = 180;
    ole_model *m = fx_compile(&d);
    CHECK(m != NULL);
    if (!m) { ole_desc_free(&d); return; }
    char err[OLE_ERRLEN];
    ole_modes b;
    CHECK(ole_modes_compute(m, 700, 0, &b, err, sizeof err) == 0);
    NOTE("%d DOFs, 700 modes up to %.1f Hz, eigen-solve %.2f s", m->n_dof, sqrt(b.omega2[699]) / (2 * OLE_PI), b.t_eigen_s);
    for (int sp = 0; sp < 2; sp++) {
        double speed = sp ? 300 : 250;
        ole_run_opts o;
        ole_results rf, rm, rp;
        double vf[OLE_NQ], vm[OLE_NQ], vp[OLE_NQ];
        ole_run_opts_default(&d, &o);
        o.speed_kmh = speed;
        if (fx_simulate(m, &o, &rf) || ole_postprocess(m, &rf, err, sizeof err)) { CHECK(0); continue; }
        o.reduction = OLE_RED_MODAL;
        o.n_modes = 700;
        o.modes = &b;
        if (fx_simulate(m, &o, &rm) || ole_postprocess(m, &rm, err, sizeof err)) { CHECK(0); ole_results_free(&rf); continue; }
        o.modal_static = 0;
        if (fx_simulate(m, &o, &rp) || ole_postprocess(m, &rp, err, sizeof err)) { CHECK(0); ole_results_free(&rf); ole_results_free(&rm); continue; }
        ole_case_values(&rf, vf);
        ole_case_values(&rm, vm);
        ole_case_values(&rp, vp);
        for (int q = 0; q < 7; q++)
            NOTE("%g km/h %-13s full %8.2f  modal+static %+8.3f  modes only %+8.3f", speed, ole_quantity_names[q], vf[q],
                 vm[q] - vf[q], vp[q] - vf[q]);
        NOTE("%g km/h: %d static vectors; steps full %ld, modal %ld; events full %ld, modal %ld", speed, rm.n_static,
             rf.steps, rm.steps, rf.ev_count[OLE_EV_DROPPER_SLACK], rm.ev_count[OLE_EV_DROPPER_SLACK]);
        CHECK_CLOSE(vm[0], vf[0], 0.5);            /* mean */
        CHECK_CLOSE(vm[1], vf[1], 0.01 * vf[1]);   /* sigma: 1 % */
        for (int q = 2; q < 6; q++) CHECK_CLOSE(vm[q], vf[q], 0.5);   /* statistical and actual extremes */
        CHECK_CLOSE(vm[6], vf[6], 1.0);            /* uplift, mm */
        CHECK_CLOSE(vm[7], vf[7], 0.1);            /* loss of contact, % of the samples */
        ole_results_free(&rf); ole_results_free(&rm); ole_results_free(&rp);
    }
    ole_modes_free(&b);
    ole_model_free(m);
    ole_desc_free(&d);
}
