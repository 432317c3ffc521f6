/* line_output.c: the forces-in-the-line and contact-loss outputs of a run
 * (issue 13): droppers.csv (per dropper: static, max, min, range over the run,
 * slack episodes and time from the located events), support_forces.csv (per mast:
 * messenger support reaction, steady-arm force), line_forces.csv (their time
 * histories, the window's droppers and masts unless all are asked for),
 * contact_losses.csv (each loss of contact from the located loss / restore
 * events), cw_stress.csv (the contact wire's bottom-fibre stress at dropper
 * clamps and steady arms, when the model gives its section), the Miner damage
 * of each history (rainflow.c, when the model gives an S-N curve) over the whole run
 * and per passage of each pantograph (damage.csv: pantograph p's passage over a point is
 * the samples at which p is the pantograph nearest to it) and the headline numbers of summary.json. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "system/line_forces.h"
#include "post/rainflow.h"
#include "model/stress.h"
#include "post/wear.h"
#include "post/contact_loss.h"
#include "output/line_output.h"
#include "model/wires.h"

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

/* Miner damage of the history x[0..n) on curve sn (NAN: no curve, or out of memory) */
double ole_damage_of(const ole_sn_def *sn, const double *x, size_t n, double scale)
{
    if (!(sn->range > 0) || n == 0) return NAN;
    double *tp = malloc(sizeof *tp * n), *st = malloc(sizeof *st * n);
    ole_cycle *c = malloc(sizeof *c * n);
    double D = NAN;
    if (tp && st && c) {
        for (size_t k = 0; k < n; k++) tp[k] = scale * x[k];
        size_t nt = ole_turning_points(tp, n, tp), nc = ole_rainflow(tp, nt, st, c);
        ole_sn_curve cv = { sn->range, sn->cycles, sn->slope, sn->knee, sn->slope2 };
        D = ole_miner_damage(&cv, c, nc);
    }
    free(tp); free(st); free(c);
    return D;
}

double ole_dropper_damage(const ole_model *m, const ole_results *r, int d)
{
    return ole_damage_of(&m->desc.dropper_sn, r->dropper_N + (size_t)d * r->n_samples, r->n_samples, 1.0);
}

void ole_passage_samples(const ole_results *r, double x, int p, size_t *k0, size_t *k1)
{
    size_t ns = r->n_samples;
    *k0 = *k1 = 0;
    int seen = 0;
    for (size_t k = 0; k < ns; k++) {
        int best = 0;   /* the nearest pantograph; a tie goes to the lower index */
        for (int q = 1; q < r->n_panto; q++)
            if (fabs(r->x_m[(size_t)q * ns + k] - x) < fabs(r->x_m[(size_t)best * ns + k] - x)) best = q;
        if (best != p) { if (seen) break; continue; }
        if (!seen) { *k0 = k; seen = 1; }
        *k1 = k + 1;
    }
}

double ole_dropper_damage_passage(const ole_model *m, const ole_results *r, int d, int p)
{
    size_t k0, k1;
    ole_passage_samples(r, m->droppers[r->live_dropper[d]].x_m, p, &k0, &k1);
    if (k1 <= k0) return m->desc.dropper_sn.range > 0 ? 0.0 : NAN;
    return ole_damage_of(&m->desc.dropper_sn, r->dropper_N + (size_t)d * r->n_samples + k0, k1 - k0, 1.0);
}

int ole_has_stress(const ole_model *m)
{
    return m->desc.cw_area_m2 > 0 && m->desc.cw_fibre_m > 0 && m->desc.cw_E_Pa > 0;
}

/* bottom-fibre stress (MPa) from curvature kappa: T/A + E c kappa */
static double stress_MPa(const ole_model *m, double kappa)
{
    const ole_desc *d = &m->desc;
    return 1e-6 * (d->contact.tension_N / d->cw_area_m2 + d->cw_E_Pa * d->cw_fibre_m * kappa);
}

double ole_cw_damage(const ole_model *m, const ole_results *r, int i)
{
    /* the range of E c kappa in MPa; T/A is constant and shifts only the means */
    return ole_damage_of(&m->desc.cw_sn, r->cw_kappa + (size_t)i * r->n_samples, r->n_samples,
                     1e-6 * m->desc.cw_E_Pa * m->desc.cw_fibre_m);
}

double ole_cw_damage_passage(const ole_model *m, const ole_results *r, int i, int p)
{
    size_t k0, k1;
    ole_passage_samples(r, m->nodes[r->sloc_node[i]].x_m, p, &k0, &k1);
    if (k1 <= k0) return m->desc.cw_sn.range > 0 ? 0.0 : NAN;
    return ole_damage_of(&m->desc.cw_sn, r->cw_kappa + (size_t)i * r->n_samples + k0, k1 - k0,
                         1e-6 * m->desc.cw_E_Pa * m->desc.cw_fibre_m);
}

static void dnum(FILE *f, double v) { if (isfinite(v)) fprintf(f, "%.6g", v); }

/* "KIND,span,number,mast," of dropper i: dropper (a span dropper), stitch (mast: its stitch wire's), hanger */
static void dropper_cols(FILE *f, const ole_model *m, int i, const char *kind)
{
    const ole_dropper *dr = &m->droppers[i];
    fprintf(f, "%s,%d,%d,", kind ? kind : ole_dropper_kind_name(dr->kind), dr->span + 1, dr->k + 1);
    if (dr->mast >= 0) fprintf(f, "%d", dr->mast + 1);
    fputc(',', f);
}


int ole_write_cw_stress_csv(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f)
{
    (void)o;
    size_t ns = r->n_samples;
    fputs("kind,span,number,mast,x_m,static_MPa,max_MPa,min_MPa,range_MPa,damage\n", f);
    for (int i = 0; i < r->n_sloc; i++) {
        int node = r->sloc_node[i];
        double kmx, kmn;
        range_of(r->cw_kappa + (size_t)i * ns, ns, &kmx, &kmn);
        if (r->sloc_what[i] >= 0) dropper_cols(f, m, r->sloc_what[i], NULL);
        else fprintf(f, "steady_arm,,,%d,", -r->sloc_what[i]);
        fprintf(f, "%.4f,%.4f,%.4f,%.4f,%.4f,", m->nodes[node].x_m, stress_MPa(m, ole_node_curvature_recovered(m, node, NULL)),
                stress_MPa(m, kmx), stress_MPa(m, kmn), stress_MPa(m, kmx) - stress_MPa(m, kmn));
        dnum(f, ole_cw_damage(m, r, i));
        fputc('\n', f);
    }
    return ferror(f) ? OLE_EIO : OLE_OK;
}

/* damage.csv: per dropper (and contact-wire location with a section) and pantograph */
int ole_write_damage_csv(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f)
{
    (void)o;
    int nl = ole_has_stress(m) ? r->n_sloc : 0;
    fputs("component,span,number,mast,x_m,pantograph,passage_start_s,passage_end_s,damage,passages_to_failure\n", f);
    for (int i = 0; i < r->n_live + nl; i++) {
        int dr = i < r->n_live, j = dr ? i : i - r->n_live;
        double x = dr ? m->droppers[r->live_dropper[j]].x_m : m->nodes[r->sloc_node[j]].x_m;
        for (int p = 0; p < r->n_panto; p++) {
            size_t k0, k1;
            ole_passage_samples(r, x, p, &k0, &k1);
            if (dr) dropper_cols(f, m, r->live_dropper[j], NULL);
            else if (r->sloc_what[j] >= 0) dropper_cols(f, m, r->sloc_what[j], "contact_wire_clamp");
            else fprintf(f, "contact_wire_steady_arm,,,%d,", -r->sloc_what[j]);
            fprintf(f, "%.4f,%d,", x, p);
            if (k1 > k0) fprintf(f, "%.6f,%.6f,", r->t_s[k0], r->t_s[k1 - 1]); else fputs(",,", f);
            double D = dr ? ole_dropper_damage_passage(m, r, j, p) : ole_cw_damage_passage(m, r, j, p);
            dnum(f, D);
            fputc(',', f);
            if (D > 0) dnum(f, 1.0 / D);
            fputc('\n', f);
        }
    }
    return ferror(f) ? OLE_EIO : OLE_OK;
}

int ole_write_droppers_csv(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f)
{
    (void)o;
    size_t ns = r->n_samples;
    int more = m->n_wires > 2;   /* beyond a simple catenary: each dropper's kind and wires */
    fputs(more ? "span,number,x_m,static_N,max_N,min_N,range_N,slack_episodes,slack_s,damage,kind,mast,upper,lower\n"
               : "span,number,x_m,static_N,max_N,min_N,range_N,slack_episodes,slack_s,damage\n", f);
    for (int d = 0; d < r->n_live; d++) {
        const ole_dropper *dr = &m->droppers[r->live_dropper[d]];
        double mx, mn, ts;
        int ep;
        range_of(r->dropper_N + (size_t)d * ns, ns, &mx, &mn);
        slack_of(m, r, d, &ep, &ts);
        fprintf(f, "%d,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%d,%.6f,", dr->span + 1, dr->k + 1, dr->x_m,
                ole_dropper_static_N(m, r->live_dropper[d]), mx, mn, mx - mn, ep, ts);
        dnum(f, ole_dropper_damage(m, r, d));
        if (more) {
            fprintf(f, ",%s,", ole_dropper_kind_name(dr->kind));
            if (dr->mast >= 0) fprintf(f, "%d", dr->mast + 1);
            fprintf(f, ",%s,%s", m->wires[dr->wire_up].name, m->wires[dr->wire_lo].name);
        }
        fputc('\n', f);
    }
    return ferror(f) ? OLE_EIO : OLE_OK;
}

int ole_has_stitch_stress(const ole_model *m, const ole_results *r)
{
    return r->n_xloc > 0 && m->desc.sw_area_m2 > 0 && m->desc.sw_fibre_m > 0 && m->desc.sw_E_Pa > 0;
}

/* stitch_stress.csv: each stitch wire's bottom-fibre stress T/A + E c w'' at its clamps, droppers and support */
int ole_write_stitch_stress_csv(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f)
{
    static const char *const at[] = { "clamp", "dropper", "support" };
    const ole_desc *d = &m->desc;
    size_t ns = r->n_samples;
    (void)o;
    fputs("mast,location,x_m,static_MPa,max_MPa,min_MPa,range_MPa\n", f);
    for (int i = 0; i < r->n_xloc; i++) {
        const ole_node *nd = &m->nodes[r->xloc_node[i]];
        const ole_model_wire *w = &m->wires[nd->wire];
        double kmx, kmn, a = w->w.tension_N / d->sw_area_m2, b = d->sw_E_Pa * d->sw_fibre_m;
        double k0 = r->kappa0[r->n_sloc + m->n_masts + i];
        range_of(r->xw_kappa + (size_t)i * ns, ns, &kmx, &kmn);
        fprintf(f, "%d,%s,%.4f,%.4f,%.4f,%.4f,%.4f\n", w->mast + 1, at[r->xloc_what[i]], nd->x_m, 1e-6 * (a + b * k0),
                1e-6 * (a + b * kmx), 1e-6 * (a + b * kmn), 1e-6 * b * (kmx - kmn));
    }
    return ferror(f) ? OLE_EIO : OLE_OK;
}

int ole_write_support_forces_csv(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f)
{
    (void)o;
    size_t ns = r->n_samples;
    const ole_desc *d = &m->desc;
    int st = d->msg_area_m2 > 0 && d->msg_fibre_m > 0 && d->msg_E_Pa > 0;
    fputs("mast,x_m,support_static_N,support_max_N,support_min_N,support_range_N,"
          "arm_static_N,arm_max_N,arm_min_N,arm_range_N,"
          "messenger_static_MPa,messenger_max_MPa,messenger_min_MPa,messenger_range_MPa\n", f);
    for (int i = 0; i < m->n_masts; i++) {
        double smx, smn, amx, amn, kmx, kmn;
        range_of(r->support_N + (size_t)i * ns, ns, &smx, &smn);
        range_of(r->arm_N + (size_t)i * ns, ns, &amx, &amn);
        range_of(r->msg_kappa + (size_t)i * ns, ns, &kmx, &kmn);
        fprintf(f, "%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f", i + 1, m->mast_x_m[i],
                ole_support_static_N(m, i), smx, smn, smx - smn, ole_arm_static_N(m, i), amx, amn, amx - amn);
        if (st && r->msg_node[i] >= 0) {   /* bottom fibre: T/A + E c w'' */
            double a = d->messenger.tension_N / d->msg_area_m2, b = d->msg_E_Pa * d->msg_fibre_m;
            double k0 = ole_node_curvature_recovered(m, r->msg_node[i], NULL);
            fprintf(f, ",%.4f,%.4f,%.4f,%.4f", 1e-6 * (a + b * k0), 1e-6 * (a + b * kmx), 1e-6 * (a + b * kmn), 1e-6 * b * (kmx - kmn));
        } else fputs(",,,,", f);
        fputc('\n', f);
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
        char lab[64];
        ole_dropper_label(m, r->live_dropper[i], lab, sizeof lab);
        if (all || in_window(d, m->droppers[r->live_dropper[i]].x_m)) fprintf(f, ",%s_N", lab);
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

static void jnum(FILE *f, double v)
{
    if (isfinite(v)) fprintf(f, "%.10g", v); else fputs("null", f);
}

void ole_line_summary_json(const ole_model *m, const ole_results *r, FILE *f)
{
    size_t ns = r->n_samples;
    double fmax_all = NAN, rmax = NAN;
    int imax = -1, irange = -1;
    const ole_desc *de = &m->desc;   /* the headline numbers: locations inside the window */
    for (int d = 0; d < r->n_live; d++) {
        double mx, mn;
        if (!in_window(de, m->droppers[r->live_dropper[d]].x_m)) continue;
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
            fprintf(f, "{ \"span\": %d, \"number\": %d, \"x_m\": %.4f", dr->span + 1, dr->k + 1, dr->x_m);
            if (dr->kind != OLE_DROPPER_SPAN) fprintf(f, ", \"kind\": \"%s\"", ole_dropper_kind_name(dr->kind));
            fputs(" }", f);
        }
    }
    double srange = NAN, dmax = NAN;
    int is = -1, idm = -1;
    for (int i = 0; i < r->n_sloc && ole_has_stress(m); i++) {
        double kmx, kmn;
        if (!in_window(de, m->nodes[r->sloc_node[i]].x_m)) continue;
        range_of(r->cw_kappa + (size_t)i * ns, ns, &kmx, &kmn);
        double sr = stress_MPa(m, kmx) - stress_MPa(m, kmn);
        if (is < 0 || sr > srange) { srange = sr; is = i; }
    }
    for (int i = 0; i < r->n_live + r->n_sloc; i++) {   /* droppers, then the contact wire's locations */
        double xi = i < r->n_live ? m->droppers[r->live_dropper[i]].x_m : m->nodes[r->sloc_node[i - r->n_live]].x_m;
        if (!in_window(de, xi)) continue;
        double D = i < r->n_live ? ole_dropper_damage(m, r, i)
                 : ole_has_stress(m) ? ole_cw_damage(m, r, i - r->n_live) : NAN;
        if (isfinite(D) && (idm < 0 || D > dmax)) { dmax = D; idm = i; }
    }
    double dpm = NAN;   /* the largest damage of one pantograph's passage */
    int ipm = -1, ppm = -1;
    for (int i = 0; i < r->n_live + r->n_sloc; i++) {
        double xi = i < r->n_live ? m->droppers[r->live_dropper[i]].x_m : m->nodes[r->sloc_node[i - r->n_live]].x_m;
        if (!in_window(de, xi)) continue;
        for (int p = 0; p < r->n_panto; p++) {
            double D = i < r->n_live ? ole_dropper_damage_passage(m, r, i, p)
                     : ole_has_stress(m) ? ole_cw_damage_passage(m, r, i - r->n_live, p) : NAN;
            if (isfinite(D) && (ipm < 0 || D > dpm)) { dpm = D; ipm = i; ppm = p; }
        }
    }
    fputs(",\n  \"cw_stress_range_max_MPa\": ", f); jnum(f, srange);
    fputs(", \"cw_stress_range_max_x_m\": ", f); jnum(f, is >= 0 ? m->nodes[r->sloc_node[is]].x_m : NAN);
    fputs(", \"damage_max\": ", f); jnum(f, dmax);
    fputs(", \"damage_max_at\": ", f);
    if (idm < 0) fputs("null", f);
    else if (idm < r->n_live) fprintf(f, "{ \"component\": \"dropper\", \"x_m\": %.4f }", m->droppers[r->live_dropper[idm]].x_m);
    else fprintf(f, "{ \"component\": \"contact_wire\", \"x_m\": %.4f }", m->nodes[r->sloc_node[idm - r->n_live]].x_m);
    fputs(", \"passages_to_failure\": ", f); jnum(f, dmax > 0 ? 1.0 / dmax : NAN);
    fputs(",\n  \"damage_passage_max\": ", f); jnum(f, dpm);
    fputs(", \"damage_passage_max_at\": ", f);
    if (ipm < 0) fputs("null", f);
    else fprintf(f, "{ \"component\": \"%s\", \"x_m\": %.4f, \"pantograph\": %d }", ipm < r->n_live ? "dropper" : "contact_wire",
                 ipm < r->n_live ? m->droppers[r->live_dropper[ipm]].x_m : m->nodes[r->sloc_node[ipm - r->n_live]].x_m, ppm);
    fputs(", \"pantograph_passages_to_failure\": ", f); jnum(f, dpm > 0 ? 1.0 / dpm : NAN);
    double wx, wmax = ole_wear_max(m, r, &wx);
    fputs(", \"wear_index_max\": ", f); jnum(f, wmax);
    fputs(", \"wear_index_max_x_m\": ", f); jnum(f, wx);
    fputs(",\n", f);
    fprintf(f, "  \"contact_loss_episodes\": %d, \"contact_loss_total_s\": ", ls.episodes);
    jnum(f, ls.total_s);
    fputs(", \"contact_loss_longest_s\": ", f); jnum(f, ls.longest_s);
    fputs(", \"contact_loss_window_pct\": ", f); jnum(f, ls.window_pct);
    fputs(",\n", f);
}
