/* line_output.c: the forces-in-the-line and contact-loss outputs of a run
 * (issue 13): droppers.csv (per dropper: static, max, min, range over the run,
 * slack episodes and time from the located events), support_forces.csv (per mast:
 * messenger support reaction, steady-arm force), line_forces.csv (their time
 * histories, the window's droppers and masts unless all are asked for),
 * contact_losses.csv (each loss of contact from the located loss / restore
 * events) and the headline numbers of summary.json. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "line_forces.h"
#include "line_output.h"

static void range_of(const double *x, size_t n, double *mx, double *mn)
{
    *mx = -INFINITY; *mn = INFINITY;
    for (size_t k = 0; k < n; k++) { if (x[k] > *mx) *mx = x[k]; if (x[k] < *mn) *mn = x[k]; }
}

static double run_end_s(const ole_results *r) { return r->n_samples ? r->t_s[r->n_samples - 1] : 0.0; }

/* dropper d (live index): slack episodes and total slack time from the event log; a dropper
 * slack in the static state starts slack */
static void slack_of(const ole_model *m, const ole_results *r, int d, int *episodes, double *slack_s)
{
    int slack = ole_dropper_static_N(m, r->live_dropper[d]) <= 0.0;
    double t0 = 0.0;
    *episodes = slack;
    *slack_s = 0.0;
    for (size_t i = 0; i < r->n_events; i++) {
        const ole_event *e = &r->events[i];
        if (e->index != d) continue;
        if (e->kind == OLE_EV_DROPPER_SLACK && !slack) { slack = 1; t0 = e->t_s; ++*episodes; }
        else if (e->kind == OLE_EV_DROPPER_TAUT && slack) { slack = 0; *slack_s += e->t_s - t0; }
    }
    if (slack) *slack_s += run_end_s(r) - t0;
}

int ole_write_droppers_csv(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f)
{
    (void)o;
    size_t ns = r->n_samples;
    fputs("span,number,x_m,static_N,max_N,min_N,range_N,slack_episodes,slack_s,damage\n", f);
    for (int d = 0; d < r->n_live; d++) {
        const ole_dropper *dr = &m->droppers[r->live_dropper[d]];
        double mx, mn, ts;
        int ep;
        range_of(r->dropper_N + (size_t)d * ns, ns, &mx, &mn);
        slack_of(m, r, d, &ep, &ts);
        fprintf(f, "%d,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%d,%.6f,\n", dr->span + 1, dr->k + 1, dr->x_m,
                ole_dropper_static_N(m, r->live_dropper[d]), mx, mn, mx - mn, ep, ts);
    }
    return ferror(f) ? OLE_EIO : OLE_OK;
}

int ole_write_support_forces_csv(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f)
{
    (void)o;
    size_t ns = r->n_samples;
    fputs("mast,x_m,support_static_N,support_max_N,support_min_N,support_range_N,"
          "arm_static_N,arm_max_N,arm_min_N,arm_range_N\n", f);
    for (int i = 0; i < m->n_masts; i++) {
        double smx, smn, amx, amn;
        range_of(r->support_N + (size_t)i * ns, ns, &smx, &smn);
        range_of(r->arm_N + (size_t)i * ns, ns, &amx, &amn);
        fprintf(f, "%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n", i + 1, m->mast_x_m[i],
                ole_support_static_N(m, i), smx, smn, smx - smn, ole_arm_static_N(m, i), amx, amn, amx - amn);
    }
    return ferror(f) ? OLE_EIO : OLE_OK;
}

static int in_window(const ole_desc *d, double x)
{
    return x >= d->window_m[0] - 1e-9 && x <= d->window_m[1] + 1e-9;
}

int ole_write_line_forces_csv(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f)
{
    const ole_desc *d = &m->desc;
    size_t ns = r->n_samples;
    int all = o->forces_all;
    fputs("t_s", f);
    for (int i = 0; i < r->n_live; i++) {
        const ole_dropper *dr = &m->droppers[r->live_dropper[i]];
        if (all || in_window(d, dr->x_m)) fprintf(f, ",dropper_%d_%d_N", dr->span + 1, dr->k + 1);
    }
    for (int i = 0; i < m->n_masts; i++)
        if (all || in_window(d, m->mast_x_m[i])) fprintf(f, ",support_%d_N,arm_%d_N", i + 1, i + 1);
    fputc('\n', f);
    for (size_t k = 0; k < ns; k++) {
        fprintf(f, "%.6f", r->t_s[k]);
        for (int i = 0; i < r->n_live; i++)
            if (all || in_window(d, m->droppers[r->live_dropper[i]].x_m)) fprintf(f, ",%.4f", r->dropper_N[(size_t)i * ns + k]);
        for (int i = 0; i < m->n_masts; i++)
            if (all || in_window(d, m->mast_x_m[i]))
                fprintf(f, ",%.4f,%.4f", r->support_N[(size_t)i * ns + k], r->arm_N[(size_t)i * ns + k]);
        fputc('\n', f);
    }
    return ferror(f) ? OLE_EIO : OLE_OK;
}

/* the i-th loss episode (in log order) of any pantograph; 0 when there is none */
static int loss_episode(const ole_results *r, size_t *pos, ole_loss *ep)
{
    for (size_t i = *pos; i < r->n_events; i++) {
        const ole_event *e = &r->events[i];
        if (e->kind != OLE_EV_CONTACT_LOSS) continue;
        *ep = (ole_loss){ e->index, e->t_s, run_end_s(r), e->x_m, NAN, 1 };
        for (size_t j = i + 1; j < r->n_events; j++) {
            const ole_event *g = &r->events[j];
            if (g->kind == OLE_EV_CONTACT_RESTORE && g->index == e->index) {
                ep->t1_s = g->t_s; ep->x1_m = g->x_m; ep->open = 0;
                break;
            }
        }
        *pos = i + 1;
        return 1;
    }
    return 0;
}

void ole_contact_loss_summary(const ole_model *m, const ole_results *r, ole_loss_summary *s)
{
    const ole_desc *d = &m->desc;
    size_t pos = 0;
    ole_loss ep;
    memset(s, 0, sizeof *s);
    double wlen = d->window_m[1] - d->window_m[0], lost = 0;
    while (loss_episode(r, &pos, &ep)) {
        double dt = ep.t1_s - ep.t0_s;
        s->episodes++;
        s->total_s += dt;
        if (dt > s->longest_s) s->longest_s = dt;
        if (ep.panto == 0) {   /* the leading pantograph's length without contact inside the window */
            double x1 = isnan(ep.x1_m) ? r->x_m[r->n_samples - 1] : ep.x1_m;
            double a = fmax(ep.x0_m, d->window_m[0]), b = fmin(x1, d->window_m[1]);
            if (b > a) lost += b - a;
        }
    }
    s->window_pct = wlen > 0 ? 100 * lost / wlen : NAN;
}

int ole_write_contact_losses_csv(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f)
{
    (void)m; (void)o;
    size_t pos = 0;
    ole_loss ep;
    fputs("pantograph,start_t_s,end_t_s,start_x_m,end_x_m,duration_s,restored\n", f);
    while (loss_episode(r, &pos, &ep)) {
        fprintf(f, "%d,%.7f,%.7f,%.4f,", ep.panto, ep.t0_s, ep.t1_s, ep.x0_m);
        if (isnan(ep.x1_m)) fputs("", f); else fprintf(f, "%.4f", ep.x1_m);
        fprintf(f, ",%.7f,%d\n", ep.t1_s - ep.t0_s, !ep.open);
    }
    return ferror(f) ? OLE_EIO : OLE_OK;
}

static void jnum(FILE *f, double v)
{
    if (isfinite(v)) fprintf(f, "%.10g", v); else fputs("null", f);
}

void ole_line_summary_json(const ole_model *m, const ole_results *r, FILE *f)
{
    size_t ns = r->n_samples;
    double fmax_all = NAN, rmax = NAN;
    int imax = -1, irange = -1;
    for (int d = 0; d < r->n_live; d++) {
        double mx, mn;
        range_of(r->dropper_N + (size_t)d * ns, ns, &mx, &mn);
        if (imax < 0 || mx > fmax_all) { fmax_all = mx; imax = d; }
        if (irange < 0 || mx - mn > rmax) { rmax = mx - mn; irange = d; }
    }
    ole_loss_summary ls;
    ole_contact_loss_summary(m, r, &ls);
    fputs("  \"dropper_force_max_N\": ", f); jnum(f, fmax_all);
    fputs(", \"dropper_force_range_max_N\": ", f); jnum(f, rmax);
    for (int w = 0; w < 2; w++) {
        int d = w ? irange : imax;
        fprintf(f, ", \"dropper_force_%s_at\": ", w ? "range_max" : "max");
        if (d < 0) fputs("null", f);
        else {
            const ole_dropper *dr = &m->droppers[r->live_dropper[d]];
            fprintf(f, "{ \"span\": %d, \"number\": %d, \"x_m\": %.4f }", dr->span + 1, dr->k + 1, dr->x_m);
        }
    }
    fputs(",\n  \"cw_stress_range_max_MPa\": null, \"damage_max\": null, \"wear_index_max\": null,\n", f);
    fprintf(f, "  \"contact_loss_episodes\": %d, \"contact_loss_total_s\": ", ls.episodes);
    jnum(f, ls.total_s);
    fputs(", \"contact_loss_longest_s\": ", f); jnum(f, ls.longest_s);
    fputs(", \"contact_loss_window_pct\": ", f); jnum(f, ls.window_pct);
    fputs(",\n", f);
}
