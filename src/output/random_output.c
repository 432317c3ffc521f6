/* random_output.c: a run's random inputs in its outputs: summary.json's random_geometry (seed,
 * how the profile is applied, its realized RMS against the PSD's sigma over the band, the
 * construction errors' RMS) and base_excitation (each pantograph's kind and seed), and
 * irregularity.csv, the realized height-error profile x_m,height_mm. */
#include <math.h>
#include <stdio.h>
#include "olesim.h"
#include "base/json_write.h"
#include "numeric/random.h"
#include "output/random_output.h"

static const char *base_kind(ole_base_kind k)
{
    return k == OLE_BASE_TIME ? "time" : k == OLE_BASE_POSITION ? "position" : k == OLE_BASE_PSD ? "psd" : "none";
}

void ole_random_summary_json(const ole_model *m, FILE *f)
{
    const ole_desc *d = &m->desc;
    const ole_rgeom *g = m->rg;
    if (g) {
        const ole_rgeom_def *rd = &d->random_geometry;
        fprintf(f, "  \"random_geometry\": { \"seed\": %lld, \"apply\": \"%s\", \"psd\": \"%s\"", (long long)rd->seed,
                rd->apply == OLE_RG_CONSTRUCTION ? "construction" : "design",
                rd->psd.kind == OLE_PSD_TABLE ? "table" : rd->psd.kind == OLE_PSD_RATIONAL ? "rational" : "none");
        if (g->h_m) {
            fprintf(f, ", \"wavelength_m\": [%.10g, %.10g], \"frequencies\": %d, \"points\": %lld, \"sigma_mm\": ",
                    rd->psd.wavelength_m[0], rd->psd.wavelength_m[1], g->n_freq, (long long)g->n);
            ole_jnum(f, g->sigma_m * 1e3);
            fputs(", \"psd_sigma_mm\": ", f);
            ole_jnum(f, g->psd_sigma_m * 1e3);
        }
        fputs(",\n    \"dropper_length_sd_mm\": ", f); ole_jnum(f, rd->dropper_length_sd_m * 1e3);
        fputs(", \"dropper_length_rms_mm\": ", f); ole_jnum(f, g->dlen_rms_m * 1e3);
        fputs(", \"support_height_sd_mm\": ", f); ole_jnum(f, rd->support_height_sd_m * 1e3);
        fputs(", \"support_height_rms_mm\": ", f); ole_jnum(f, g->dh_rms_m * 1e3);
        fputs(", \"dropper_position_sd_m\": ", f); ole_jnum(f, rd->dropper_position_sd_m);
        fputs(", \"dropper_position_rms_m\": ", f); ole_jnum(f, g->dx_rms_m);
        fputs(" },\n", f);
    }
    int any = 0;
    for (int p = 0; p < d->n_panto; p++) any |= d->panto[p].base.kind != OLE_BASE_NONE;
    if (!any) return;
    fputs("  \"base_excitation\": [", f);
    for (int p = 0; p < d->n_panto; p++) {
        const ole_base_def *b = &d->panto[p].base;
        fprintf(f, "%s { \"index\": %d, \"kind\": \"%s\"", p ? "," : "", p, base_kind(b->kind));
        if (b->kind == OLE_BASE_PSD) {
            fprintf(f, ", \"seed\": %lld, \"wavelength_m\": [%.10g, %.10g], \"psd_sigma_mm\": ", (long long)b->psd.seed,
                    b->psd.wavelength_m[0], b->psd.wavelength_m[1]);
            ole_jnum(f, ole_psd_sigma_m(&b->psd) * 1e3);
        }
        fputs(" }", f);
    }
    fputs(" ],\n", f);
}

int ole_has_irregularity_profile(const ole_model *m) { return m->rg && m->rg->h_m; }

int ole_write_irregularity_csv(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f)
{
    (void)o; (void)r;
    const ole_rgeom *g = m->rg;
    fputs("x_m,height_mm\n", f);
    for (int64_t k = 0; k < g->n; k++) fprintf(f, "%.6f,%.6f\n", (double)k * g->dx_m, g->h_m[k] * 1e3);
    return ferror(f) ? OLE_EIO : OLE_OK;
}
