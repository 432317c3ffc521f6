/* contact_loss.c: every loss of contact as an episode, from the event log that root
 * finding located (start and end time and position, per pantograph), rather than from the
 * output samples a short loss falls between; their count, total and longest duration, the
 * share of the window without contact, and contact_losses.csv. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "post/contact_loss.h"

static double run_end_s(const ole_results *r) { return r->n_samples ? r->t_s[r->n_samples - 1] : 0.0; }

/* pantograph p's contact wires in contact before event i (every one at the start, the static state) */
static int touching_before(const ole_results *r, size_t i, int p)
{
    int n = r->n_cw > 1 ? r->n_cw : 1;
    for (size_t j = 0; j < i; j++) {
        const ole_event *e = &r->events[j];
        if (e->index != p) continue;
        if (e->kind == OLE_EV_CONTACT_LOSS) n--;
        else if (e->kind == OLE_EV_CONTACT_RESTORE) n++;
    }
    return n;
}

/* the i-th loss episode (in log order) of any pantograph; 0 when there is none.  On twin contact wires an
 * episode starts when the head leaves the last wire it touched and ends when it touches one again */
int ole_loss_next(const ole_results *r, size_t *pos, ole_loss *ep)
{
    for (size_t i = *pos; i < r->n_events; i++) {
        const ole_event *e = &r->events[i];
        if (e->kind != OLE_EV_CONTACT_LOSS) continue;
        if (r->n_cw > 1 && touching_before(r, i, e->index) != 1) continue;   /* another wire still touched */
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
    while (ole_loss_next(r, &pos, &ep)) {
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
    while (ole_loss_next(r, &pos, &ep)) {
        fprintf(f, "%d,%.7f,%.7f,%.4f,", ep.panto, ep.t0_s, ep.t1_s, ep.x0_m);
        if (isnan(ep.x1_m)) fputs("", f); else fprintf(f, "%.4f", ep.x1_m);
        fprintf(f, ",%.7f,%d\n", ep.t1_s - ep.t0_s, !ep.open);
    }
    return ferror(f) ? OLE_EIO : OLE_OK;
}

