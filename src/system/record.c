/* record.c: the recorder every integrator calls: result storage sized before
 * the time loop (nothing is allocated inside it), the fixed-rate samples
 * (contact force, head height, wire uplift at the masts) with the divergence
 * checks, and the event log (dropper slack/taut, contact loss/restore). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "base/error.h"
#include "base/series_alloc.h"
#include "system/record.h"
#include "system/snapshot.h"
#include "system/line_forces.h"

/* beyond these a run has diverged: no catenary sees a contact force of 100 MN or moves 100 m */
#define OLE_DIVERGED_N 1e8
#define OLE_DIVERGED_M 100.0

double ole_run_duration_s(const ole_model *m, const ole_run_opts *o)
{
    const ole_desc *d = &m->desc;
    double end = isnan(d->end_x_m) ? m->mast_x_m[m->n_masts - 1] : d->end_x_m;
    return (end - d->start_x_m) / (o->speed_kmh / 3.6);
}

static double d_end(const ole_model *m)
{
    return isnan(m->desc.end_x_m) ? m->mast_x_m[m->n_masts - 1] : m->desc.end_x_m;
}

int ole_results_alloc(const ole_model *m, const ole_run_opts *o, ole_results *r, char *err, size_t errlen)
{
    double ns_d = floor(ole_run_duration_s(m, o) * m->desc.sample_hz + 1e-9) + 1;
    memset(r, 0, sizeof *r);
    if (!(ns_d >= 1 && ns_d <= 1e12)) {   /* a speed near 0: the count would not fit (size_t) */
        snprintf(err, errlen, "the run would record %.3g output samples: check the speed (%g km/h) and simulation.sample_hz",
                 ns_d, o->speed_kmh);
        return OLE_EINPUT;
    }
    return ole_results_alloc_n(m, o, (size_t)ns_d, r, err, errlen);
}

int ole_results_alloc_n(const ole_model *m, const ole_run_opts *o, size_t n_samples, ole_results *r, char *err, size_t errlen)
{
    memset(r, 0, sizeof *r);
    r->n_panto = m->desc.n_panto;
    r->n_masts = m->n_masts;
    r->n_cw = m->n_cw;
    r->sample_hz = m->desc.sample_hz;
    r->n_samples = n_samples ? n_samples : 1;
    r->simulated_s = (double)(r->n_samples - 1) / r->sample_hz;
    size_t ns = r->n_samples, np = (size_t)(r->n_panto ? r->n_panto : 1);
    r->cap_events = 4096 + 64 * (size_t)m->n_droppers;
    r->t_s = ole_series_alloc(sizeof *r->t_s * ns);
    r->x_m = ole_series_alloc(sizeof *r->x_m * ns * np);
    r->force_N = ole_series_alloc(sizeof *r->force_N * ns * np);
    r->force_filt_N = ole_series_alloc(sizeof *r->force_filt_N * ns * np);
    r->head_m = ole_series_alloc(sizeof *r->head_m * ns * np);
    r->wire_m = ole_series_alloc(sizeof *r->wire_m * ns * np);
    r->uplift_m = ole_series_alloc(sizeof *r->uplift_m * ns * (size_t)r->n_masts);
    r->support_uplift_max_m = calloc((size_t)r->n_masts, sizeof *r->support_uplift_max_m);
    r->events = malloc(sizeof *r->events * r->cap_events);
    if (m->n_cw > 1) r->wire_force_N = malloc(sizeof *r->wire_force_N * ns * np * (size_t)m->n_cw);
    if (!r->t_s || !r->x_m || !r->force_N || !r->force_filt_N || !r->head_m || !r->wire_m ||
        !r->uplift_m || !r->support_uplift_max_m || !r->events || (m->n_cw > 1 && !r->wire_force_N) ||
        ole_line_forces_alloc(m, r)) {
        snprintf(err, errlen, "out of memory for %zu output samples", ns);
        ole_results_free(r);
        return OLE_ENUM;
    }
    double end = d_end(m);
    int rc = ole_snapshot_alloc(m, o, end, r, err, errlen);
    if (rc) ole_results_free(r);
    return rc;
}

void ole_results_free(ole_results *r)
{
    if (!r) return;
    free(r->t_s); free(r->x_m); free(r->force_N); free(r->force_filt_N);
    free(r->head_m); free(r->wire_m); free(r->uplift_m); free(r->support_uplift_max_m);
    free(r->head_filt_m); free(r->snap_u); free(r->wire_force_N);
    free(r->events);
    ole_line_forces_free(r);
    memset(r, 0, sizeof *r);
}

int ole_record_sample(const ole_system *s, ole_results *r, size_t k, double t, const double *y,
                      char *err, size_t errlen)
{
    return ole_record_sample_rq(s, r, k, t, y, NULL, err, errlen);
}

/* pantograph p on several contact wires: each wire's share into r->wire_force_N, c their sum (the
 * force), the wires' mean displacement and the last contact's position */
static void contact_sum(const ole_system *s, ole_results *r, int p, size_t k, double t, const double *y, ole_contact *c)
{
    double f = 0.0, w = 0.0;
    for (int j = 0; j < s->ncw; j++) {
        ole_system_contact(s, p * s->ncw + j, t, y, c);
        r->wire_force_N[(size_t)(p * s->ncw + j) * r->n_samples + k] = c->force_N;
        f += c->force_N;
        w += c->wire_m;
    }
    c->force_N = f;
    c->wire_m = w / s->ncw;
}

int ole_record_sample_rq(const ole_system *s, ole_results *r, size_t k, double t, const double *y, const ole_line_rec *rq,
                         char *err, size_t errlen)
{
    const ole_model *m = s->m;
    size_t ns = r->n_samples;
    int rc = ole_record_sample_contacts(s, r, k, t, y, err, errlen);
    if (rc) return rc;
    for (int i = 0; i < m->n_masts; i++) {
        int dof = m->nodes[m->mast_node_c[i]].dof_u;
        r->uplift_m[(size_t)i * ns + k] = dof >= 0 ? y[dof] : 0.0;
    }
    ole_snapshot_take(s, r, k, y);
    ole_line_forces_sample_rq(s, r, k, y, rq);
    return OLE_OK;
}

void ole_record_block(const ole_system *s, ole_results *r, size_t k0, const ole_line_block *b)
{
    size_t ns = r->n_samples, nq = (size_t)b->nq;
    for (int i = 0; i < s->m->n_masts; i++)
        memcpy(r->uplift_m + (size_t)i * ns + k0, b->uc + (size_t)i * (size_t)b->ld, sizeof(double) * nq);
    ole_line_forces_block(s, r, k0, b);
}

int ole_record_sample_contacts(const ole_system *s, ole_results *r, size_t k, double t, const double *y, char *err, size_t errlen)
{
    size_t ns = r->n_samples;
    r->t_s[k] = t;
    for (int p = 0; p < s->np; p++) {
        ole_contact c;
        if (s->ncw > 1) contact_sum(s, r, p, k, t, y, &c);
        else ole_system_contact(s, p, t, y, &c);
        r->x_m[p * ns + k] = c.x_m;
        r->force_N[p * ns + k] = c.force_N;
        r->wire_m[p * ns + k] = c.wire_m;
        r->head_m[p * ns + k] = ole_system_head_m(s, p, y);
        if (!isfinite(c.force_N) || !isfinite(r->head_m[p * ns + k])) {
            snprintf(err, errlen, "non-finite %s of pantograph %d at t = %.4f s, x = %.2f m",
                     isfinite(c.force_N) ? "head height" : "contact force", p, t, c.x_m);
            return OLE_ENUM;
        }
        /* finite but absurd: a solution that diverged (e.g. a time step far too long for a tiny mass) */
        double dz = r->head_m[p * ns + k] - s->ys0_m[p];
        if (fabs(c.force_N) > OLE_DIVERGED_N || fabs(dz) > OLE_DIVERGED_M || fabs(c.wire_m) > OLE_DIVERGED_M) {
            snprintf(err, errlen, "the solution diverged at t = %.4f s, pantograph %d at x = %.2f m: contact force %.3g N, "
                     "head displacement %.3g m, wire displacement %.3g m", t, p, c.x_m, c.force_N, dz, c.wire_m);
            return OLE_ENUM;
        }
        /* the run ends with the leading pantograph at end_x_m <= the line's length: past the last
         * mast there is no wire (a trailing one may start before the first mast, on a rigid level approach) */
        if (c.x_m > s->line_m + 1e-6 && !s->no_contact_after) {
            snprintf(err, errlen, "pantograph %d left the end of the line (%g m) at t = %.4f s, x = %.2f m",
                     p, s->line_m, t, c.x_m);
            return OLE_ENUM;
        }
    }
    return OLE_OK;
}

void ole_record_event(ole_results *r, double t, double x, int kind, int index)
{
    ole_record_event_w(r, t, x, kind, index, 0);
}

void ole_record_event_w(ole_results *r, double t, double x, int kind, int index, int wire)
{
    r->ev_count[kind]++;
    if (r->n_events == r->cap_events) return;   /* counted, not logged: the log has a fixed capacity */
    r->events[r->n_events++] = (ole_event){ t, x, kind, index, wire };
}

/* root i crossed in direction dir (+1 rising, -1 falling) */
void ole_record_root(const ole_system *s, ole_results *r, double t, const double *y, int i, int dir)
{
    if (i < s->nd) {
        ole_record_event(r, t, s->d_x[i], dir < 0 ? OLE_EV_DROPPER_SLACK : OLE_EV_DROPPER_TAUT, i);
    } else {
        ole_contact c;
        int k = i - s->nd;
        ole_system_contact(s, k, t, y, &c);
        ole_record_event_w(r, t, c.x_m, dir < 0 ? OLE_EV_CONTACT_LOSS : OLE_EV_CONTACT_RESTORE, ole_system_contact_panto(s, k),
                           s->ncw > 1 ? k % s->ncw : 0);
    }
}

