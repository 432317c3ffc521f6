/* output.c: the output folder of a run (docs/commands.md): summary.json,
 * contact.csv, supports.csv, geometry.csv, events.csv.  Every file is written
 * under a temporary name and renamed when complete, so a file is whole or absent. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "base/json_write.h"
#include "olesim.h"
#include "base/atomic_file.h"
#include "base/ledger.h"
#include "post/contact_loss.h"
#include "output/line_output.h"
#include "post/spans.h"
#include "post/wear.h"
#include "model/wires.h"
#include "system/snapshot.h"
#include "output/random_output.h"

#define OLE_WORST_SPANS 5   /* spans listed in worst_spans */

static const char *ole_modes_cache_name(int c)
{
    return c == OLE_MODES_CACHE_HIT ? "hit" : c == OLE_MODES_CACHE_MISS ? "miss" : c == OLE_MODES_CACHE_STALE ? "stale"
         : c == OLE_MODES_CACHE_FOREIGN ? "other-byte-order" : "off";
}

int ole_write_summary_json(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f)
{
    const ole_desc *d = &m->desc;
    double wall = r->t_setup_s + r->t_static_s + r->t_eigen_s + r->t_integration_s + r->t_post_s;
    fprintf(f, "{ \"schema_version\": \"1\", \"olesim_version\": \"%s\", \"model\": ", OLESIM_VERSION);
    ole_jstr(f, d->path);
    fprintf(f, ", \"name\": ");
    ole_jstr(f, d->name);
    fprintf(f, ", \"speed_kmh\": "); ole_jnum(f, o->speed_kmh);
    fprintf(f, ",\n  \"integrator\": \"%s\", \"reduction\": \"%s\", \"modes\": ", ole_integrator_name(o->integrator),
            ole_reduction_name(o->reduction));
    if (o->reduction == OLE_RED_CMS)
        fprintf(f, "%d, \"modes_fmax_hz\": %.6g, \"cms_fmax_hz\": %.6g, \"static_vectors\": %d, \"components\": %d, "
                "\"interface_unknowns\": %d, \"components_cached\": %d, \"modes_cache\": \"%s\"", r->n_modes, r->modes_fmax_hz,
                o->fmax_hz, r->n_static, r->cms_components, r->cms_interface, r->cms_cache_hits, ole_modes_cache_name(r->modes_cache));
    else if (o->reduction == OLE_RED_MODAL)
        fprintf(f, "%d, \"modes_fmax_hz\": %.6g, \"static_vectors\": %d, \"modes_cache\": \"%s\"", r->n_modes,
                r->modes_fmax_hz, r->n_static, ole_modes_cache_name(r->modes_cache));
    else fputs("null", f);
    fprintf(f, ", \"unknowns\": %d,\n", o->reduction == OLE_RED_MODAL ? r->n_modes + r->n_static
                                         : o->reduction == OLE_RED_CMS ? r->n_modes + r->n_static + r->cms_interface : m->n_dof);
    fprintf(f, "  \"rtol\": %.3g, \"atol_m\": %.3g, \"newmark_dt_s\": %.4g, \"hht_alpha\": %.4g, \"element_max_m\": %.4g,\n",
            o->rtol, o->atol_m, o->newmark_dt_s, o->hht_alpha, d->element_max_m);
    fprintf(f, "  \"simulated_s\": %.6g, \"wall_s\": %.4f,\n", r->simulated_s, wall);
    fprintf(f, "  \"timing_s\": { \"setup\": %.4f, \"static\": %.4f, \"eigen\": %.4f, \"integration\": %.4f, \"post\": %.4f },\n",
            r->t_setup_s, r->t_static_s, r->t_eigen_s, r->t_integration_s, r->t_post_s);
    fprintf(f, "  \"sample_hz\": %.10g, \"filter\": \"%s-%gHz\",\n", r->sample_hz,
            d->filter == OLE_FILTER_BUTTER ? "butterworth" : "fft", d->cutoff_hz);
    fprintf(f, "  \"window_m\": [%.10g, %.10g],\n  \"pantographs\": [", d->window_m[0], d->window_m[1]);
    for (int p = 0; p < r->n_panto; p++) {
        const ole_force_stats *s = &r->stats[p];
        fprintf(f, "%s\n    { \"index\": %d, \"offset_m\": %.10g, ", p ? "," : "", p, d->panto[p].offset_m);
        ole_jstats(f, s);
        fputs(", \"contact_range_mm\": ", f); ole_jnum(f, r->head[p].range * 1e3);   /* filtered head height, max - min */
        fputs(", \"head_mean_m\": ", f); ole_jnum(f, r->head[p].mean);
        fputs(", \"wire_uplift_max_mm\": ", f); ole_jnum(f, r->wire_uplift_max_m[p] * 1e3);
        fprintf(f, ", \"samples\": %zu }", s->n);
    }
    fputs(" ],\n  \"uplift_max_mm\": ", f);
    ole_jnum(f, r->uplift_max_m * 1e3);
    fputs(",\n  \"supports\": [", f);
    int first = 1;
    for (int i = 0; i < m->n_masts; i++) {
        if (m->mast_x_m[i] < d->window_m[0] - 1e-9 || m->mast_x_m[i] > d->window_m[1] + 1e-9) continue;
        fprintf(f, "%s { \"x_m\": %.10g, \"uplift_max_mm\": ", first ? "" : ",", m->mast_x_m[i]);
        ole_jnum(f, r->support_uplift_max_m[i] * 1e3);
        fputs(" }", f);
        first = 0;
    }
    fprintf(f, " ],\n  \"events\": { \"dropper_slack\": %ld, \"dropper_taut\": %ld, \"contact_loss\": %ld, \"contact_restore\": %ld },\n",
            r->ev_count[OLE_EV_DROPPER_SLACK], r->ev_count[OLE_EV_DROPPER_TAUT],
            r->ev_count[OLE_EV_CONTACT_LOSS], r->ev_count[OLE_EV_CONTACT_RESTORE]);
    ole_random_summary_json(m, f);
    ole_line_summary_json(m, r, f);
    if (ole_spans_summary_json(m, r, OLE_WORST_SPANS, f)) return OLE_EIO;
    fprintf(f, "  \"solver\": { \"steps\": %ld, \"residual_evals\": %ld, \"jacobian_evals\": %ld, \"factorizations\": %ld } }\n",
            r->steps, r->res_evals, r->jac_evals, r->factorizations);
    return ferror(f) ? OLE_EIO : OLE_OK;
}

typedef int (*writer_fn)(const ole_model *, const ole_run_opts *, const ole_results *, FILE *);

static int write_contact(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f)
{
    (void)o;
    size_t ns = r->n_samples;
    int nw = r->wire_force_N ? r->n_cw : 0;   /* twin contact wires: each one's share after the pantographs' */
    fputs("t_s,x_m", f);
    for (int p = 0; p < r->n_panto; p++) fprintf(f, ",force_N_%d,force_filtered_N_%d,head_m_%d", p, p, p);
    for (int p = 0; p < r->n_panto; p++)
        for (int w = 0; w < nw; w++) fprintf(f, ",force_N_%d_%s", p, m->wires[w].name);
    fputc('\n', f);
    for (size_t k = 0; k < ns; k++) {
        fprintf(f, "%.6f,%.6f", r->t_s[k], r->x_m[k]);
        for (int p = 0; p < r->n_panto; p++)
            fprintf(f, ",%.6f,%.6f,%.9f", r->force_N[p * ns + k], r->force_filt_N[p * ns + k], r->head_m[p * ns + k]);
        for (int j = 0; j < r->n_panto * nw; j++) fprintf(f, ",%.6f", r->wire_force_N[(size_t)j * ns + k]);
        fputc('\n', f);
    }
    return ferror(f) ? OLE_EIO : OLE_OK;
}

static int write_supports(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f)
{
    (void)o;
    size_t ns = r->n_samples;
    fputs("t_s", f);
    for (int i = 0; i < m->n_masts; i++) fprintf(f, ",uplift_m_%g", m->mast_x_m[i]);
    fputc('\n', f);
    for (size_t k = 0; k < ns; k++) {
        fprintf(f, "%.6f", r->t_s[k]);
        for (int i = 0; i < m->n_masts; i++) fprintf(f, ",%.9f", r->uplift_m[(size_t)i * ns + k]);
        fputc('\n', f);
    }
    return ferror(f) ? OLE_EIO : OLE_OK;
}

static int write_geometry(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f)
{
    (void)o; (void)r;
    fputs("kind,x_m\n", f);
    for (int i = 0; i < m->n_masts; i++) fprintf(f, "mast,%.6f\n", m->mast_x_m[i]);
    for (int i = 0; i < m->n_droppers; i++)
        if (!m->droppers[i].missing) fprintf(f, "dropper,%.6f\n", m->droppers[i].x_m);
    return ferror(f) ? OLE_EIO : OLE_OK;
}

static int write_events(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f)
{
    static const char *kinds[] = { "dropper_slack", "dropper_taut", "contact_loss", "contact_restore" };
    int wc = m->n_cw > 1;   /* twin contact wires: the wire of a contact event */
    (void)o;
    fputs(wc ? "t_s,x_m,event,index,wire\n" : "t_s,x_m,event,index\n", f);
    for (size_t i = 0; i < r->n_events; i++) {
        const ole_event *e = &r->events[i];
        fprintf(f, "%.7f,%.4f,%s,%d", e->t_s, e->x_m, kinds[e->kind], e->index);
        if (wc) fprintf(f, ",%s", e->kind >= OLE_EV_CONTACT_LOSS ? m->wires[e->wire].name : "");
        fputc('\n', f);
    }
    return ferror(f) ? OLE_EIO : OLE_OK;
}

/* wires.csv: the model's wires (name, role, drawing level, extent, tension, mass, EI) */
static int write_wires(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f)
{
    (void)o; (void)r;
    fputs("wire,role,level,x0_m,x1_m,mast,tension_N,mass_kg_m,EI_Nm2\n", f);
    for (int w = 0; w < m->n_wires; w++) {
        const ole_model_wire *mw = &m->wires[w];
        int level = mw->role == OLE_ROLE_CONTACT ? 0 : mw->role == OLE_ROLE_MESSENGER ? 2 : 1;
        fprintf(f, "%s,%s,%d,%.4f,%.4f,", mw->name, ole_role_name(mw->role), level, mw->x0_m, mw->x1_m);
        if (mw->mast >= 0) fprintf(f, "%d", mw->mast + 1);
        fprintf(f, ",%.10g,%.10g,%.10g\n", mw->w.tension_N, mw->w.mass_kg_m, mw->w.EI_Nm2);
    }
    return ferror(f) ? OLE_EIO : OLE_OK;
}

static int write_atomic(const char *dir, const char *name, writer_fn fn, const ole_model *m,
                        const ole_run_opts *o, const ole_results *r, char *err, size_t errlen)
{
    ole_afile a;
    int rc = ole_afile_open(&a, dir, name, err, errlen);
    return rc ? rc : ole_afile_commit(&a, fn(m, o, r, a.f), err, errlen);
}

/* mkdir -p: every missing folder of the path */
int ole_mkdir_p(const char *dir)
{
    char buf[4096];
    snprintf(buf, sizeof buf, "%s", dir);
    for (char *p = buf + 1; *p; p++) {
        if (*p != '/') continue;
        *p = 0;
        if (mkdir(buf, 0777) && errno != EEXIST) return -1;
        *p = '/';
    }
    return mkdir(buf, 0777) && errno != EEXIST ? -1 : 0;
}

int ole_write_outputs(const ole_model *m, const ole_run_opts *o, const ole_results *r,
                      const char *dir, char *err, size_t errlen)
{
    struct stat st;
    if (stat(dir, &st) == 0 && !S_ISDIR(st.st_mode)) {
        snprintf(err, errlen, "%s: exists and is not a folder", dir);
        return OLE_EIO;
    }
    if (ole_mkdir_p(dir)) { snprintf(err, errlen, "%s: cannot create the output folder: %s", dir, strerror(errno)); return OLE_EIO; }
    /* summary last: its presence marks a complete folder; summary_only: it alone (a Monte Carlo sample) */
    if (o->summary_only) return write_atomic(dir, "summary.json", ole_write_summary_json, m, o, r, err, errlen);
    int rc = write_atomic(dir, "contact.csv", write_contact, m, o, r, err, errlen);
    if (!rc) rc = write_atomic(dir, "supports.csv", write_supports, m, o, r, err, errlen);
    if (!rc) rc = write_atomic(dir, "geometry.csv", write_geometry, m, o, r, err, errlen);
    if (!rc) rc = write_atomic(dir, "events.csv", write_events, m, o, r, err, errlen);
    if (!rc) rc = write_atomic(dir, "droppers.csv", ole_write_droppers_csv, m, o, r, err, errlen);
    if (!rc) rc = write_atomic(dir, "damage.csv", ole_write_damage_csv, m, o, r, err, errlen);
    if (!rc) rc = write_atomic(dir, "support_forces.csv", ole_write_support_forces_csv, m, o, r, err, errlen);
    if (!rc) rc = write_atomic(dir, "line_forces.csv", ole_write_line_forces_csv, m, o, r, err, errlen);
    if (!rc && ole_has_stress(m)) rc = write_atomic(dir, "cw_stress.csv", ole_write_cw_stress_csv, m, o, r, err, errlen);
    if (!rc && ole_has_stitch_stress(m, r))
        rc = write_atomic(dir, "stitch_stress.csv", ole_write_stitch_stress_csv, m, o, r, err, errlen);
    if (!rc) rc = write_atomic(dir, "wires.csv", write_wires, m, o, r, err, errlen);
    if (!rc) rc = write_atomic(dir, "wear.csv", ole_write_wear_csv, m, o, r, err, errlen);
    if (!rc) rc = write_atomic(dir, "contact_losses.csv", ole_write_contact_losses_csv, m, o, r, err, errlen);
    if (!rc) rc = write_atomic(dir, "spans.csv", ole_write_spans_csv, m, o, r, err, errlen);
    if (!rc && ole_has_irregularity_profile(m))
        rc = write_atomic(dir, "irregularity.csv", ole_write_irregularity_csv, m, o, r, err, errlen);
    if (!rc) rc = write_atomic(dir, "summary.json", ole_write_summary_json, m, o, r, err, errlen);
    return rc;
}

int ole_write_run(const ole_model *m, const ole_run_opts *o, const ole_results *r, const char *dir, char *err, size_t errlen)
{
    if (r->n_snap) {   /* before the summary, whose presence marks a complete folder */
        if (ole_mkdir_p(dir)) { snprintf(err, errlen, "%s: cannot create the output folder: %s", dir, strerror(errno)); return OLE_EIO; }
        int rc = ole_write_snapshots(m, r, dir, err, errlen);
        if (rc) return rc;
    }
    return ole_write_outputs(m, o, r, dir, err, errlen);
}

/* before a run into dir: the files an earlier run wrote there go (its ledger, ledger.c: the CSV
 * files, summary.json, the plots, a route's section folders), the user's own stay; and a
 * summary.json of an earlier olesim without a ledger, so that a run that then fails does not
 * leave the folder looking complete (its CSVs without a summary are incomplete by definition) */
int ole_output_prepare(const char *dir, char *err, size_t errlen)
{
    char path[4096];
    int rc = ole_ledger_clear(dir, err, errlen);
    if (rc) return rc;
    snprintf(path, sizeof path, "%s/summary.json", dir);
    if (remove(path) == 0 || errno == ENOENT || errno == ENOTDIR) return OLE_OK;
    snprintf(err, errlen, "%s: cannot remove the summary of an earlier run: %s", path, strerror(errno));
    return OLE_EIO;
}
