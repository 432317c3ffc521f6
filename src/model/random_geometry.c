/* random_geometry.c: a catenary as built, realized from its description's random_geometry: the
 * contact wire's height-error profile (numeric/random.c: spectral representation of the PSD over
 * its band), Gaussian dropper-position, dropper-length and support-height errors (each kind its
 * own stream of the seed), and where the statics take them (static.c): the profile in the design
 * (droppers follow it) or as a construction error (droppers made for the ideal profile, then
 * installed with the deviation); the part of the profile between the wire's held points is an
 * offset of its running surface in the contact law.  docs/theory.md derives it. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "base/error.h"
#include "numeric/random.h"
#include "model/mesh.h"
#include "model/random_geometry.h"

#define POS_GAP 0.45    /* a dropper moves at most this share of the gap to its neighbour (or mast) */

void ole_rgeom_free(ole_rgeom *g)
{
    if (!g) return;
    free(g->h_m); free(g->surf_m); free(g->dropper_dlen_m); free(g->dropper_dx_m); free(g->mast_dh_m);
    free(g);
}

static int n_droppers_of(const ole_desc *d)
{
    int n = 0;
    for (int s = 0; s < d->n_spans; s++) n += d->spans[s].n_droppers;
    return n;
}

int ole_rgeom_before_mesh(ole_model *m, char *err, size_t errlen)
{
    ole_desc *d = &m->desc;
    const ole_rgeom_def *g = &d->random_geometry;
    if (!g->on) return OLE_OK;
    int nd = n_droppers_of(d);
    ole_rgeom *r = m->rg = calloc(1, sizeof *m->rg);
    if (r) {
        r->dropper_dx_m = calloc((size_t)nd + 1, sizeof *r->dropper_dx_m);
        r->dropper_dlen_m = calloc((size_t)nd + 1, sizeof *r->dropper_dlen_m);
        r->mast_dh_m = calloc((size_t)d->n_spans + 1, sizeof *r->mast_dh_m);
    }
    if (!r || !r->dropper_dx_m || !r->dropper_dlen_m || !r->mast_dh_m) { OLE_ERR(err, errlen, "out of memory"); return OLE_ENUM; }
    if (!(g->dropper_position_sd_m > 0)) return OLE_OK;
    ole_rng rng;
    ole_rng_seed(&rng, g->seed, OLE_STREAM_DROPPER_POSITION);
    double ss = 0.0;
    for (int s = 0, i = 0; s < d->n_spans; s++) {
        ole_span_def *sp = &d->spans[s];
        double nominal[OLE_MAX_DROPPERS];
        memcpy(nominal, sp->dropper_x_m, sizeof nominal);
        for (int k = 0; k < sp->n_droppers; k++, i++) {
            double lo = k ? nominal[k - 1] : 0.0, hi = k + 1 < sp->n_droppers ? nominal[k + 1] : sp->length_m;
            double gap = fmin(nominal[k] - lo, hi - nominal[k]) * POS_GAP;
            double e = fmax(-gap, fmin(gap, g->dropper_position_sd_m * ole_rng_gauss(&rng)));
            sp->dropper_x_m[k] = nominal[k] + e;
            r->dropper_dx_m[i] = e;
            ss += e * e;
        }
    }
    r->dx_rms_m = nd ? sqrt(ss / nd) : 0.0;
    return OLE_OK;
}

/* the profile on its grid over the line, its RMS and the PSD's sigma */
static int profile(ole_model *m, char *err, size_t errlen)
{
    const ole_psd_def *p = &m->desc.random_geometry.psd;
    ole_rgeom *r = m->rg;
    double L = m->mast_x_m[m->n_masts - 1];
    r->n = (int64_t)ceil(L / (p->wavelength_m[0] / 16.0)) + 1;
    if (r->n < 2) r->n = 2;
    r->dx_m = L / (double)(r->n - 1);
    r->h_m = malloc(sizeof *r->h_m * (size_t)r->n);
    if (!r->h_m || ole_psd_realize(p, p->seed, OLE_STREAM_PROFILE, r->n, r->dx_m, r->h_m, NULL, &r->n_freq)) {
        OLE_ERR(err, errlen, "out of memory (a height-error profile of %lld points)", (long long)r->n);
        return OLE_ENUM;
    }
    double ss = 0.0;
    for (int64_t k = 0; k < r->n; k++) ss += r->h_m[k] * r->h_m[k];
    r->sigma_m = sqrt(ss / (double)r->n);
    r->psd_sigma_m = ole_psd_sigma_m(p);
    return OLE_OK;
}

int ole_rgeom_after_mesh(ole_model *m, char *err, size_t errlen)
{
    const ole_rgeom_def *g = &m->desc.random_geometry;
    ole_rgeom *r = m->rg;
    if (!r) return OLE_OK;
    ole_rng rng;
    double ss = 0.0;
    ole_rng_seed(&rng, g->seed, OLE_STREAM_DROPPER_LENGTH);
    int nd = n_droppers_of(&m->desc);   /* the span droppers, in order (stitch droppers and hangers: as designed) */
    for (int i = 0; i < nd && g->dropper_length_sd_m > 0; i++) {
        r->dropper_dlen_m[i] = g->dropper_length_sd_m * ole_rng_gauss(&rng);
        ss += r->dropper_dlen_m[i] * r->dropper_dlen_m[i];
    }
    r->dlen_rms_m = nd ? sqrt(ss / nd) : 0.0;
    ss = 0.0;
    ole_rng_seed(&rng, g->seed, OLE_STREAM_SUPPORT_HEIGHT);
    for (int s = 0; s < m->n_masts && g->support_height_sd_m > 0; s++) {
        r->mast_dh_m[s] = g->support_height_sd_m * ole_rng_gauss(&rng);
        ss += r->mast_dh_m[s] * r->mast_dh_m[s];
    }
    r->dh_rms_m = sqrt(ss / m->n_masts);
    return g->psd.kind ? profile(m, err, errlen) : OLE_OK;
}

/* the profile at x (linear between its grid points), 0 without one */
static double grid_at(const ole_rgeom *r, const double *v, double x)
{
    double u = x / r->dx_m;
    if (!(u > 0)) return v[0];
    int64_t k = (int64_t)u;
    if (k >= r->n - 1) return v[r->n - 1];
    double a = u - (double)k;
    return (1 - a) * v[k] + a * v[k + 1];
}

double ole_rgeom_height_m(const ole_model *m, double x_m)
{
    return m->rg && m->rg->h_m ? grid_at(m->rg, m->rg->h_m, x_m) : 0.0;
}

double ole_rgeom_design_m(const ole_model *m, double x_m)
{
    return m->desc.random_geometry.apply == OLE_RG_DESIGN ? ole_rgeom_height_m(m, x_m) : 0.0;
}

double ole_rgeom_installed_m(const ole_model *m, double x_m)
{
    return m->desc.random_geometry.apply == OLE_RG_CONSTRUCTION ? ole_rgeom_height_m(m, x_m) : 0.0;
}

double ole_rgeom_mast_dh_m(const ole_model *m, int s)
{
    return m->rg ? m->rg->mast_dh_m[s] : 0.0;
}

int ole_rgeom_install_droppers(ole_model *m, char *err, size_t errlen)
{
    const ole_rgeom *r = m->rg;
    const ole_desc *d = &m->desc;
    if (!r) return OLE_OK;
    for (int i = 0, j = -1; i < m->n_droppers; i++) {   /* j: the span dropper's index (span by span, as drawn) */
        ole_dropper *dr = &m->droppers[i];
        if (dr->kind != OLE_DROPPER_SPAN) continue;                       /* stitch droppers and hangers: as designed */
        j++;
        if (!isnan(d->spans[dr->span].dropper_len_m[dr->k])) continue;   /* a fault's length: as given */
        double sm = m->y_static[2 * dr->node_m + 1], sc = m->y_static[2 * dr->node_c + 1];
        double L = dr->length_m + r->dropper_dlen_m[j] - ole_rgeom_installed_m(m, dr->x_m) - (sm - sc) * r->dropper_dx_m[j];
        if (!(L > 0)) {
            OLE_ERR(err, errlen, "random geometry: dropper %d of span %d (x = %.3f m) gets an installed length of %g m "
                    "(catenary.random_geometry: its errors exceed the dropper's length)", dr->k + 1, dr->span + 1, dr->x_m, L);
            return OLE_EINPUT;
        }
        dr->length_m = L;
        if (dr->def.axial_stiffness_N > 0) dr->stiffness_N_m = dr->def.axial_stiffness_N / L;
    }
    return OLE_OK;
}

int ole_rgeom_surface(ole_model *m, char *err, size_t errlen)
{
    ole_rgeom *r = m->rg;
    if (!r || !r->h_m) return OLE_OK;
    int nh = 0;
    double *xh = malloc(sizeof *xh * (size_t)(m->n_droppers + m->n_masts));
    r->surf_m = malloc(sizeof *r->surf_m * (size_t)r->n);
    if (!xh || !r->surf_m) { free(xh); OLE_ERR(err, errlen, "out of memory"); return OLE_ENUM; }
    for (int s = 0, i = 0; s < m->n_masts; s++) {       /* held points in order: masts and the droppers between */
        xh[nh++] = m->mast_x_m[s];
        for (; i < m->n_droppers && m->droppers[i].span == s; i++)   /* those that hold the contact wire */
            if (!m->droppers[i].missing && m->droppers[i].wire_lo == 0) xh[nh++] = m->droppers[i].x_m;
    }
    for (int64_t k = 0, j = 0; k < r->n; k++) {          /* h - its linear interpolation between them */
        double x = (double)k * r->dx_m;
        while (j + 2 < nh && xh[j + 1] <= x) j++;
        double a = (x - xh[j]) / (xh[j + 1] - xh[j]);
        a = fmax(0.0, fmin(1.0, a));
        r->surf_m[k] = r->h_m[k] - ((1 - a) * grid_at(r, r->h_m, xh[j]) + a * grid_at(r, r->h_m, xh[j + 1]));
    }
    free(xh);
    return OLE_OK;
}

double ole_rgeom_surface_m(const ole_model *m, double x_m)
{
    return grid_at(m->rg, m->rg->surf_m, x_m);
}
