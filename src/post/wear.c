/* wear.c: contact-wire wear index per position bin.  Mechanical, Archard's law
 * V = k F s / H: sum over every pantograph's samples of k F dx / H (F the contact
 * force, dx the travel to the next sample, in the bin of the midpoint).  Electrical,
 * per arcing episode (each loss of contact, contact_loss.c): c I t, spread over the
 * bins the episode crosses in proportion to its length in each.  With the defaults
 * (k = 1, H = 1 Pa, c = 0) it is the relative index sum F dx in N m. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "post/contact_loss.h"
#include "post/wear.h"

/* a description built in code (tests) leaves them 0: the model file's defaults */
double ole_wear_bin_m(const ole_desc *d) { return d->wear_bin_m > 0 ? d->wear_bin_m : 0.5; }
#define bin_m ole_wear_bin_m

int ole_wear_nbins(const ole_model *m)
{
    double L = m->mast_x_m[m->n_masts - 1];
    int n = (int)ceil(L / bin_m(&m->desc) - 1e-9);
    return n > 0 ? n : 1;
}

static int bin_of(double x, double w, int nb)
{
    int b = (int)floor(x / w);
    return b < 0 ? 0 : b >= nb ? nb - 1 : b;
}

void ole_wear_compute(const ole_model *m, const ole_results *r, double *mech, double *elec, int nb)
{
    const ole_desc *d = &m->desc;
    double w = bin_m(d), kH = (d->wear_k > 0 ? d->wear_k : 1.0) / (d->wear_hardness_Pa > 0 ? d->wear_hardness_Pa : 1.0);
    size_t ns = r->n_samples;
    memset(mech, 0, sizeof *mech * (size_t)nb);
    memset(elec, 0, sizeof *elec * (size_t)nb);
    for (int p = 0; p < r->n_panto; p++)
        for (size_t k = 0; k + 1 < ns; k++) {
            double x0 = r->x_m[p * ns + k], x1 = r->x_m[p * ns + k + 1];
            if (x0 < 0 || x1 <= x0) continue;   /* a trailing pantograph before the line */
            double F = 0.5 * (r->force_N[p * ns + k] + r->force_N[p * ns + k + 1]);
            mech[bin_of(0.5 * (x0 + x1), w, nb)] += kH * F * (x1 - x0);
        }
    size_t pos = 0;
    ole_loss ep;
    while (ole_loss_next(r, &pos, &ep)) {
        double E = d->arc_coeff_m3_As * d->arc_current_A * (ep.t1_s - ep.t0_s);
        double x0 = ep.x0_m, x1 = isnan(ep.x1_m) ? r->x_m[(size_t)ep.panto * ns + ns - 1] : ep.x1_m;
        if (!(x1 > x0)) { elec[bin_of(x0, w, nb)] += E; continue; }
        for (int b = bin_of(x0, w, nb); b <= bin_of(x1, w, nb); b++) {
            double a = fmax(x0, b * w), c = fmin(x1, (b + 1) * w);
            if (c > a) elec[b] += E * (c - a) / (x1 - x0);
        }
    }
}

/* wear.csv: x0_m, x1_m, mechanical, electrical and total index per bin */
int ole_write_wear_csv(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f)
{
    (void)o;
    int nb = ole_wear_nbins(m);
    double *me = malloc(sizeof *me * (size_t)nb), *el = malloc(sizeof *el * (size_t)nb), w = bin_m(&m->desc);
    if (!me || !el) { free(me); free(el); return OLE_EIO; }
    ole_wear_compute(m, r, me, el, nb);
    fputs("x0_m,x1_m,mechanical,electrical,total\n", f);
    for (int b = 0; b < nb; b++) fprintf(f, "%.4f,%.4f,%.6g,%.6g,%.6g\n", b * w, (b + 1) * w, me[b], el[b], me[b] + el[b]);
    free(me); free(el);
    return ferror(f) ? OLE_EIO : OLE_OK;
}

static int in_window(const ole_desc *d, double x) { return x >= d->window_m[0] && x <= d->window_m[1]; }

double ole_wear_max(const ole_model *m, const ole_results *r, double *x_m)
{
    int nb = ole_wear_nbins(m);
    double *me = malloc(sizeof *me * (size_t)nb), *el = malloc(sizeof *el * (size_t)nb), best = NAN;
    *x_m = NAN;
    if (me && el) {
        ole_wear_compute(m, r, me, el, nb);
        for (int b = 0; b < nb; b++)
            if (in_window(&m->desc, (b + 0.5) * bin_m(&m->desc)) && !(me[b] + el[b] <= best)) { best = me[b] + el[b]; *x_m = (b + 0.5) * bin_m(&m->desc); }
    }
    free(me); free(el);
    return best;
}
