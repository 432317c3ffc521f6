/* step.c: the catenary stepped from outside (olesim.h, "stepping from outside"; docs/stepping.md):
 * the system of a run (system.c: the penalty contact, the tension-only droppers) and the Newmark
 * stepper of a run (integrate_newmark.c) with every pantograph's head moved from outside or by its
 * own chain (newmark_heads.c).  Everything is allocated when the stepper opens; a step writes the
 * heads' conditions, takes the Newmark step, reads the contacts.  Out: the contact force, the
 * wire's height under the contact point and its rate along the moving point, and the force an
 * explicit coupling should apply next, F + h dF/dt with dF/dt = kc (zd_head - wire_rate) in contact. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "system/record.h"
#include "integrate/newmark.h"
#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

struct ole_stepper {
    const ole_model *m;
    ole_run_opts o;
    ole_system s;
    ole_nm *w;
    ole_nm_heads heads;
    double force_given_N[OLE_MAX_PANTO];   /* the system's force_given_N */
    double last_N[OLE_MAX_PANTO];          /* the last step's contact forces (the predictor of a compliant head) */
    double h;
    long k;                                /* steps taken */
};

void ole_step_opts_default(ole_step_opts *o)
{
    memset(o, 0, sizeof *o);
}

void ole_step_free(ole_stepper *st)
{
    if (!st) return;
    ole_nm_free(st->w);
    ole_system_free(&st->s);
    free(st);
}

int ole_step_open(const ole_model *m, const ole_step_opts *so, ole_stepper **out, char *err, size_t errlen)
{
    *out = NULL;
    if (m->desc.n_panto < 1) { snprintf(err, errlen, "the model has no pantograph (pantographs: is empty)"); return OLE_EINPUT; }
    if (m->n_cw > 1) {   /* a head's contact here is one contact (system.h): twin contact wires have two */
        snprintf(err, errlen, "the step API takes a catenary with one contact wire (this one has %d)", m->n_cw);
        return OLE_EINPUT;
    }
    ole_stepper *st = calloc(1, sizeof *st);
    if (!st) { snprintf(err, errlen, "out of memory"); return OLE_ENUM; }
    st->m = m;
    ole_run_opts_default(&m->desc, &st->o);
    st->o.integrator = OLE_INT_NEWMARK;
    if (so && so->speed_kmh > 0) st->o.speed_kmh = so->speed_kmh;
    if (so && so->dt_s > 0) st->o.newmark_dt_s = so->dt_s;
    int rc = ole_system_init(&st->s, m, &st->o, err, errlen);
    if (!rc) rc = ole_nm_create(&st->w, &st->s, &st->o, err, errlen);
    if (!rc) rc = ole_nm_add(st->w, &st->s, NULL, err, errlen);
    if (!rc) {
        for (int p = 0; p < st->s.np; p++) { st->force_given_N[p] = NAN; st->last_N[p] = st->s.fc0_N[p]; }
        st->s.force_given_N = st->force_given_N;
        ole_nm_set_heads(st->w, &st->heads);     /* every head its chain until the first step says otherwise */
        rc = ole_nm_start(st->w, err, errlen);
    }
    if (rc) { ole_step_free(st); return rc; }
    st->h = ole_nm_step_s(st->w);
    *out = st;
    return OLE_OK;
}

void ole_step_get_info(const ole_stepper *st, ole_step_info *info)
{
    const ole_system *s = &st->s;
    memset(info, 0, sizeof *info);
    info->n_panto = s->np;
    info->dt_s = st->h;
    info->speed_m_s = s->v_m_s;
    info->duration_s = ole_run_duration_s(st->m, &st->o);
    for (int p = 0; p < s->np; p++) {
        info->x0_m[p] = s->x0_m[p];
        info->static_force_N[p] = s->fc0_N[p];
        info->contact_stiffness_N_m[p] = st->m->desc.panto[p].contact_stiffness_N_m;
        info->head_static_m[p] = s->ys0_m[p] + s->fc0_N[p] / info->contact_stiffness_N_m[p];
    }
}

double ole_step_time_s(const ole_stepper *st) { return (double)st->k * st->h; }
void ole_step_counters(const ole_stepper *st, long *passes, long *factorizations)
{
    long res, jac;
    ole_nm_counters(st->w, &res, &jac, factorizations);
    *passes = res;
}
long ole_step_count(const ole_stepper *st) { return st->k; }

/* the heads' conditions of the step from in[] */
static int set_heads(ole_stepper *st, const ole_head_in *in, char *err, size_t errlen)
{
    ole_nm_heads *h = &st->heads;
    for (int p = 0; p < st->s.np; p++) {
        const ole_head_in *a = &in[p];
        int ok = a->mode >= OLE_HEAD_CHAIN && a->mode <= OLE_HEAD_FORCE;
        if (ok && a->mode == OLE_HEAD_MOTION) ok = isfinite(a->z_m) && isfinite(a->zd_m_s);
        if (ok && a->mode == OLE_HEAD_COMPLIANT) ok = isfinite(a->z_m) && isfinite(a->zd_m_s) && a->compliance_m_N >= 0 && isfinite(a->compliance_m_N);
        if (ok && a->mode == OLE_HEAD_FORCE) ok = a->force_N >= 0 && isfinite(a->force_N);
        if (!ok) {
            snprintf(err, errlen, "step %ld: head %d: mode %d with z %g m, velocity %g m/s, compliance %g m/N, force %g N: "
                     "a mode of OLE_HEAD_* and finite values (compliance >= 0, force >= 0) are needed", st->k + 1, p,
                     a->mode, a->z_m, a->zd_m_s, a->compliance_m_N, a->force_N);
            return OLE_EINPUT;
        }
        int moved = a->mode == OLE_HEAD_MOTION || a->mode == OLE_HEAD_COMPLIANT;   /* else z, zd unused */
        h->mode[p] = a->mode;
        h->z_m[p] = moved ? a->z_m : 0.0;
        h->zd_m_s[p] = moved ? a->zd_m_s : 0.0;
        h->compliance_m_N[p] = a->mode == OLE_HEAD_COMPLIANT ? a->compliance_m_N : 0.0;
        h->z_pred[p] = h->z_m[p] - h->compliance_m_N[p] * st->last_N[p];
        st->force_given_N[p] = a->mode == OLE_HEAD_FORCE ? a->force_N : NAN;
    }
    return OLE_OK;
}

/* contact p of the state y at t: out, and the head's velocity zd for the extrapolation */
static void read_contact(const ole_stepper *st, int p, double t, const double *y, double zd, ole_head_out *o)
{
    const ole_system *s = &st->s;
    const double kc = st->m->desc.panto[p].contact_stiffness_N_m, dx = 1e-3, V = s->v_m_s;
    ole_contact c, ca, cb;
    ole_system_contact(s, p, t, y, &c);
    o->x_m = c.x_m;
    o->force_N = c.force_N;
    o->contact = c.force_N > 0;
    double head = ole_system_head_m(s, p, y);
    double wv = 0;
    for (int j = 0; j < 4; j++)
        if (c.dof[j] >= 0) wv += c.N[j] * y[s->n + c.dof[j]];
    /* the height's slope along the line at this state: the penetration's at x -+ dx (the head's fixed) */
    ole_system_contact(s, p, t - dx / V, y, &ca);
    ole_system_contact(s, p, t + dx / V, y, &cb);
    double slope = (ca.pen_m - cb.pen_m) / (2 * dx);
    o->wire_rate_m_s = wv + V * slope;
    if (ole_system_force_given(s, p)) {   /* the head is the wire's, on the penalty spring of the given force */
        o->wire_m = head - c.pen_m;
        o->head_m = o->wire_m + c.force_N / kc;
        o->force_next_N = c.force_N;
        return;
    }
    o->wire_m = head - c.pen_m;
    o->head_m = head;
    o->force_next_N = o->contact ? fmax(0.0, c.force_N + st->h * kc * (zd - o->wire_rate_m_s)) : c.force_N;
}

/* the step's end: every contact read, the new state accepted */
static void finish(ole_stepper *st, double t1, ole_head_out *out)
{
    const double *y = ole_nm_state(st->w, 0, 1.0);
    const ole_system *s = &st->s;
    for (int p = 0; p < s->np; p++) {
        read_contact(st, p, t1, y, y[2 * s->n + s->P + s->zoff[p]], &out[p]);
        st->last_N[p] = out[p].force_N;
    }
    ole_nm_accept(st->w, t1);
    st->k++;
}

int ole_step(ole_stepper *st, const ole_head_in *in, ole_head_out *out, char *err, size_t errlen)
{
    double t1 = (double)(st->k + 1) * st->h;
    int rc = set_heads(st, in, err, errlen);
    if (rc) return rc;
#if defined(__SSE2__)
    /* as in a run's time loop (run.c): subnormal numbers flushed to zero during the step (the same
     * results as a run, bit for bit, and no slow subnormal arithmetic), the caller's mode restored */
    unsigned int csr = _mm_getcsr();
    _mm_setcsr(csr | 0x8040u);
#endif
    rc = ole_nm_step(st->w, t1, err, errlen);
    if (!rc) rc = ole_nm_check_finite(st->w, t1, err, errlen);
    if (!rc) finish(st, t1, out);
#if defined(__SSE2__)
    _mm_setcsr(csr);
#endif
    return rc;   /* failed: the step not accepted, the state stays at t */
}

