/* test_step.c: the catenary stepped from outside (step.c, newmark_heads.c) against runs of the same
 * model (ole_simulate, Newmark): every head on its own chain gives the run's contact forces; the
 * run's head motion given back (MOTION) gives its forces; an outside copy of the pantograph
 * (examples/outside_pantograph.h) coupled as a compliant head gives them within rounding; a given
 * constant force (FORCE) gives the moving-force run's wire height; the extrapolated force of an
 * explicit coupling stays close; bad heads are refused, and a step allocates nothing. */
#define _DEFAULT_SOURCE 1
#include <malloc.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "test.h"
#include "fixtures.h"
#include "system/system.h"
#include "../examples/outside_pantograph.h"

/* a run's per-step records, from its newmark_step_fn: the contact force, the head's z and zd, the wire's height */
typedef struct { ole_system s; long n, cap; double *F, *z, *zd, *wire; } trace;

static void on_step(double t, const double *y, void *ctx)
{
    trace *tr = ctx;
    if (tr->n == tr->cap) return;
    ole_contact c;
    ole_system_contact(&tr->s, 0, t, y, &c);
    int h = 2 * tr->s.n + tr->s.zoff[0];
    tr->F[tr->n] = c.force_N;
    tr->z[tr->n] = y[h];
    tr->zd[tr->n] = y[h + tr->s.P];
    tr->wire[tr->n] = ole_system_head_m(&tr->s, 0, y) - c.pen_m;
    tr->n++;
}

/* the model's Newmark run at 250 km/h traced step by step (moving_force: its constant-force variant) */
static int traced_run(const ole_model *m, int moving_force, trace *tr)
{
    char err[OLE_ERRLEN];
    ole_run_opts o;
    ole_results r;
    ole_run_opts_default(&m->desc, &o);
    o.integrator = OLE_INT_NEWMARK;
    o.moving_force = moving_force;
    o.allow_short_window = 1;
    memset(tr, 0, sizeof *tr);
    tr->cap = 20000;
    tr->F = malloc(sizeof(double) * 4 * (size_t)tr->cap);
    tr->z = tr->F + tr->cap; tr->zd = tr->z + tr->cap; tr->wire = tr->zd + tr->cap;
    if (!tr->F || ole_system_init(&tr->s, m, &o, err, sizeof err)) return -1;
    o.newmark_step_fn = on_step;
    o.newmark_step_ctx = tr;
    int rc = ole_simulate(m, &o, &r, err, sizeof err);
    ole_results_free(&r);
    if (rc) printf("    run: %s\n", err);
    return rc;
}

static void trace_free(trace *tr) { ole_system_free(&tr->s); free(tr->F); }

static ole_stepper *open_stepper(const ole_model *m)
{
    char err[OLE_ERRLEN];
    ole_step_opts so;
    ole_step_opts_default(&so);
    ole_stepper *st = NULL;
    if (ole_step_open(m, &so, &st, err, sizeof err)) printf("    step_open: %s\n", err);
    return st;
}

TEST(step_api_reproduces_newmark_runs)
{
    ole_desc d;
    fx_reference_spans(&d, 4);
    ole_model *m = fx_compile(&d);
    CHECK(m != NULL);
    if (!m) { ole_desc_free(&d); return; }
    trace tr;
    CHECK(traced_run(m, 0, &tr) == 0);
    CHECK(tr.n > 3000);
    char err[OLE_ERRLEN];
    ole_head_in in;
    ole_head_out out;
    double dmax[4] = { 0 };
    const ole_panto_def *pd = &m->desc.panto[0];
    outside_panto op;
    for (int mode = 0; mode < 4; mode++) {   /* 0 CHAIN, 1 MOTION (the run's head), 2 COMPLIANT (outside copy), 3 explicit */
        ole_stepper *st = open_stepper(m);
        CHECK(st != NULL);
        if (!st) break;
        ole_step_info info;
        ole_step_get_info(st, &info);
        CHECK(op_init(&op, pd->n_masses, pd->mass_kg, pd->k_N_m, pd->c_Ns_m, info.static_force_N[0], info.dt_s) == 0);
        double Fnext = info.static_force_N[0];
        for (long k = 0; k < tr.n; k++) {
            memset(&in, 0, sizeof in);
            if (mode == 1) { in.mode = OLE_HEAD_MOTION; in.z_m = tr.z[k]; in.zd_m_s = tr.zd[k]; }
            if (mode == 2) { in.mode = OLE_HEAD_COMPLIANT; op_predict(&op, &in.z_m, &in.zd_m_s, &in.compliance_m_N); }
            if (mode == 3) { op_step(&op, Fnext); in.mode = OLE_HEAD_MOTION; in.z_m = op.z[0]; in.zd_m_s = op.v[0]; }
            if (ole_step(st, &in, &out, err, sizeof err)) { printf("    step %ld: %s\n", k, err); ole_test_failures++; break; }
            if (mode == 2) op_step(&op, out.force_N);
            Fnext = out.force_next_N;
            dmax[mode] = fmax(dmax[mode], fabs(out.force_N - tr.F[k]));
            if (mode < 3) dmax[mode] = fmax(dmax[mode], 1e3 * fabs(out.wire_m - tr.wire[k]));   /* mm as N */
        }
        CHECK(ole_step_count(st) == tr.n);
        CHECK_CLOSE(ole_step_time_s(st), tr.n * info.dt_s, 1e-12);
        ole_step_free(st);
    }
    NOTE("largest contact-force difference to the run over %ld steps (the wire height's in mm, if larger): own chain %.2e N, "
         "run's head motion %.2e N, compliant outside pantograph %.2e N, explicit coupling with force_next %.3f N",
         tr.n, dmax[0], dmax[1], dmax[2], dmax[3]);
    CHECK(dmax[0] == 0.0);           /* the run's own step, bit for bit */
    CHECK(dmax[1] < 1e-6);
    CHECK(dmax[2] < 1e-6);
    CHECK(dmax[3] < 5.0);            /* explicit: lagged, but close (the statistics: examples/cosim.c) */
    trace_free(&tr);

    /* FORCE: the run with every pantograph replaced by its constant static force */
    CHECK(traced_run(m, 1, &tr) == 0);
    ole_stepper *st = open_stepper(m);
    double dw = 0;
    for (long k = 0; st && k < tr.n; k++) {
        memset(&in, 0, sizeof in);
        in.mode = OLE_HEAD_FORCE;
        in.force_N = pd->static_force_N;
        if (ole_step(st, &in, &out, err, sizeof err)) { printf("    %s\n", err); ole_test_failures++; break; }
        dw = fmax(dw, fabs(out.wire_m - tr.wire[k]));
        if (out.force_N != pd->static_force_N) { ole_test_failures++; break; }
    }
    NOTE("force-driven head (the moving-force run): the wire's height under it within %.2e m", dw);
    CHECK(dw < 1e-12);
    trace_free(&tr);

    /* bad heads: refused, the stepper left where it was; no allocation in a step */
    if (st) {
        long k0 = ole_step_count(st);
        memset(&in, 0, sizeof in);
        in.mode = 9;
        CHECK(ole_step(st, &in, &out, err, sizeof err) == OLE_EINPUT && strstr(err, "head 0") != NULL);
        in.mode = OLE_HEAD_MOTION; in.z_m = NAN;
        CHECK(ole_step(st, &in, &out, err, sizeof err) == OLE_EINPUT);
        in.mode = OLE_HEAD_FORCE; in.force_N = -1;
        CHECK(ole_step(st, &in, &out, err, sizeof err) == OLE_EINPUT);
        CHECK(ole_step_count(st) == k0);
        in.force_N = 100;
        struct mallinfo2 a = mallinfo2();
        int bad = 0;
        for (int k = 0; k < 200; k++) bad += ole_step(st, &in, &out, err, sizeof err) != OLE_OK;
        if (bad) printf("    %d steps failed: %s\n", bad, err);
        CHECK(bad == 0);
        struct mallinfo2 b = mallinfo2();
        CHECK(a.uordblks == b.uordblks && a.hblkhd == b.hblkhd);
    }
    ole_step_free(st);
    ole_model_free(m);
    ole_desc_free(&d);
}
