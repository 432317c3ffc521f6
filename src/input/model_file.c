/* model_file.c: model file (YAML tree) -> validated description (ole_desc).
 * Every key is checked: unknown (with the nearest known key as a hint), missing,
 * wrong type, not a finite number, out of physical range, inconsistent geometry.
 * Messages read "FILE:LINE: FIELD: what is wrong" ("--set: FIELD: ..." for values
 * given by --set).  The schema is shown, commented, in models/en50318_2002.yaml;
 * the accepted keys, one list per mapping, are enumerated by ole_model_file_keys
 * (docs/model-file.md is checked against them, tests/test_docs.c). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "olesim.h"
#include "input/fields.h"
#include "input/model_file.h"
#include "input/wires_file.h"
#include "input/random_keys.h"

#define MAX_SPANS 100000
#define MAX_ITEMS 100000      /* extra masses, faults */
#define PI 3.14159265358979323846


static double travel_length(const mf_ctx *c, const ole_desc *d)
{
    return c->travel_m > 0 ? c->travel_m : ole_desc_line_length(d);
}

/* ---------------------------------------------------------------- catenary */

/* designed contact-wire sag at each dropper: a table in mm, or a parabola
 * sag(x) = 4 r L (x/L) (1 - x/L) of mid-span sag r L */
static int presag(const mf_ctx *c, const ole_ynode *it, const char *f, ole_span_def *s)
{
    const ole_ynode *mm = ole_ymap_get(it, "presag_mm"), *ratio = ole_ymap_get(it, "presag_ratio");
    double r = 0.0, L = s->length_m;
    int n = 0;
    if (mm && ratio) return mf_fail(c, ratio, mf_key_path(f, "presag_ratio").s, "exclusive with presag_mm: give one of them");
    if (mf_num_list(c, it, f, "presag_mm", 0, 0, OLE_MAX_DROPPERS, (mf_rng){ -1000, 1000, 0, 0, NULL }, s->presag_m, &n)
        || mf_num(c, it, f, "presag_ratio", 0, 0.0, ANY, &r))
        return 1;
    if (mm && n != s->n_droppers)
        return mf_fail(c, mm, mf_key_path(f, "presag_mm").s, "has %d values, droppers_m has %d: give one per dropper",
                    n, s->n_droppers);
    if (fabs(r * L) > 1.0)
        return mf_fail(c, ratio, mf_key_path(f, "presag_ratio").s, "gives a mid-span sag of %g m, beyond 1 m", r * L);
    for (int k = 0; k < s->n_droppers; k++) {
        double x = s->dropper_x_m[k] / L;
        s->presag_m[k] = mm ? s->presag_m[k] * 1e-3 : 4.0 * r * L * x * (1.0 - x);
    }
    s->presag_ratio = mm ? 0.0 : r;
    return 0;
}

/* ---------------------------------------------------------------- the accepted keys
 * One list per mapping of the schema; the parser checks against these lists and
 * ole_model_file_keys() (end of file) enumerates them, so docs/model-file.md can be
 * checked against the parser (tests/test_docs.c). */
static const char *const root_keys[] = { "name", "catenary", "faults", "pantographs", "simulation", "fatigue", "wear",
                                         "route", NULL };
/* a route file (src/input/route_file.c): route.sections[], each a tension section */
static const char *const route_keys[] = { "sections", NULL };
static const char *const route_section_keys[] = { "name", "include", "catenary", "faults", "overlap_spans", NULL };
static const char *const fatigue_keys[] = { "contact_wire", "messenger_wire", "stitch_wire", "dropper_sn", "contact_wire_sn",
                                            NULL };
static const char *const section_keys[] = { "area_m2", "fibre_m", "youngs_modulus_Pa", NULL };
static const char *const dropper_sn_keys[] = { "range_N", "cycles", "slope", "knee_N", "slope2", NULL };
static const char *const cw_sn_keys[] = { "range_MPa", "cycles", "slope", "knee_MPa", "slope2", NULL };
static const char *const wear_keys[] = { "bin_m", "archard_k", "hardness_Pa", "arc_coeff_m3_As", "arc_current_A", NULL };
static const char *const catenary_keys[] = { "encumbrance_m", "mast_height_m", "last_mast_height_m",
    "last_contact_height_m", "spans", "contact_wire", "messenger_wire", "wires", "droppers", "steady_arm",
    "messenger_support", "masses", "damping", "gravity_m_s2", "irregularities", "random_geometry", NULL };
static const char *const span_keys[] = { "repeat", "length_m", "mast_height_m", "contact_height_m", "droppers_m",
                                         "presag_mm", "presag_ratio", "hangers_m", NULL };
static const char *const wire_keys[] = { "tension_N", "mass_kg_m", "EI_Nm2", "youngs_modulus_Pa", "area_m2", NULL };
static const char *const dropper_keys[] = { "stiffness_N_m", "axial_stiffness_N", "mass_kg_m", "clamp_contact_kg",
                                            "clamp_messenger_kg", NULL };
static const char *const steady_arm_keys[] = { "mass_kg", "stiffness_N_m", NULL };
static const char *const damping_keys[] = { "alpha_1_s", "beta_s", NULL };
static const char *const support_keys[] = { "type", "stiffness_N_m", NULL };
static const char *const mass_keys[] = { "wire", "x_m", "mass_kg", "stiffness_N_m", NULL };
static const char *const irregularity_keys[] = { "x_m", "height_mm", NULL };
static const char *const fault_keys[] = { "type", "span", "dropper", "length_m", NULL };
static const char *const panto_keys[] = { "masses_kg", "stiffness_N_m", "damping_Ns_m", "static_force_N",
    "static_force_mass", "aero_coeff_Ns2_m2", "aero_mass", "contact_stiffness_N_m", "offset_m", "base", NULL };
static const char *const simulation_keys[] = { "speed_kmh", "start_x_m", "end_x_m", "sample_hz", "window_m",
    "filter", "cutoff_hz", "element_max_m", "rtol", "atol_m", "integrator", "newmark_dt_s", "hht_alpha", NULL };

/* a mast's designed contact-wire height (key `key`, default mast_h - enc, below the messenger's support
 * mast_h) as its lift above mast_h - enc: exactly 0 when the height given is the default */
static int contact_lift(const mf_ctx *c, const ole_ynode *m, const char *pf, const char *key, double mast_h, double enc,
                        double *lift)
{
    double h0 = mast_h - enc, h;
    char why[96];
    snprintf(why, sizeof why, "(below the messenger's support height, %g m at this mast)", mast_h);
    if (mf_num(c, m, pf, key, 0, h0, (mf_rng){ -HUGE_VAL, mast_h, 0, 1, why }, &h)) return 1;
    *lift = h - h0;
    return 0;
}

/* positions x[0..n) of list `key` strictly increase */
static int increasing(const mf_ctx *c, const ole_ynode *it, const char *f, const char *key, const double *x, int n)
{
    for (int k = 1; k < n; k++)
        if (x[k] <= x[k - 1])
            return mf_fail(c, ole_ymap_get(it, key)->items[k], mf_idx_path(mf_key_path(f, key).s, k).s,
                        "must be greater than the %s before it (%g m): positions strictly increase",
                        strcmp(key, "hangers_m") ? "dropper" : "hanger", x[k - 1]);
    return 0;
}

static int span_item(const mf_ctx *c, const ole_ynode *it, const char *f, double mast_h, double enc, ole_span_def *s)
{
    const char *const *keys = span_keys;
    memset(s, 0, sizeof *s);
    if (mf_check_keys(c, it, f, keys)
        || mf_num(c, it, f, "length_m", 1, 0.0, UPTO(1000), &s->length_m)
        || mf_num(c, it, f, "mast_height_m", 0, mast_h, ANY, &s->mast_height_m)
        || contact_lift(c, it, f, "contact_height_m", s->mast_height_m, enc, &s->contact_lift_m)
        || mf_num_list(c, it, f, "droppers_m", 1, 0, OLE_MAX_DROPPERS,
                    (mf_rng){ 0, s->length_m, 1, 1, "(strictly inside the span, 0 to length_m)" },
                    s->dropper_x_m, &s->n_droppers))
        return 1;
    if (increasing(c, it, f, "droppers_m", s->dropper_x_m, s->n_droppers)
        || mf_num_list(c, it, f, "hangers_m", 0, 0, OLE_MAX_DROPPERS,
                       (mf_rng){ 0, s->length_m, 1, 1, "(strictly inside the span, 0 to length_m)" }, s->hanger_x_m, &s->n_hangers)
        || increasing(c, it, f, "hangers_m", s->hanger_x_m, s->n_hangers))
        return 1;
    for (int k = 0; k < s->n_droppers; k++) s->dropper_len_m[k] = NAN;
    return presag(c, it, f, s);
}

/* spans, each item expanded `repeat` times */
static int spans(const mf_ctx *c, const ole_ynode *cat, const char *pf, double mast_h, ole_desc *d)
{
    const ole_ynode *l;
    mf_path f = mf_key_path(pf, "spans");
    long total = 0;
    mf_rng rep_r = { 1, MAX_SPANS, 0, 0, NULL };
    if (mf_child(c, cat, pf, "spans", 1, OLE_YSEQ, "a sequence of spans", &l)) return 1;
    if (l->n == 0) return mf_fail(c, l, f.s, "must list at least one span");
    for (int i = 0; i < l->n; i++) {
        mf_path fi = mf_idx_path(f.s, i);
        int rep = 1;
        if (mf_want(c, l->items[i], fi.s, OLE_YMAP, "a mapping (one span)")
            || mf_integer(c, l->items[i], fi.s, "repeat", 0, 1, rep_r, &rep))
            return 1;
        if ((total += rep) > MAX_SPANS)
            return mf_fail(c, l->items[i], fi.s, "makes %ld spans in all, more than %d", total, MAX_SPANS);
    }
    if (!(d->spans = calloc((size_t)total, sizeof *d->spans))) return mf_fail(c, l, f.s, "out of memory");
    for (int i = 0; i < l->n; i++) {
        ole_span_def s;
        int rep = 1;
        mf_path fi = mf_idx_path(f.s, i);
        if (span_item(c, l->items[i], fi.s, mast_h, d->encumbrance_m, &s)) return 1;
        mf_integer(c, l->items[i], fi.s, "repeat", 0, 1, rep_r, &rep);
        while (rep--) d->spans[d->n_spans++] = s;
    }
    return 0;
}

/* contact_wire / messenger_wire: tension, mass, EI (mf_wire_props) */
static int wire(const mf_ctx *c, const ole_ynode *cat, const char *pf, const char *key, ole_wire_def *w)
{
    const char *const *keys = wire_keys;
    const ole_ynode *m;
    mf_path f = mf_key_path(pf, key);
    return mf_child(c, cat, pf, key, 1, OLE_YMAP, "a mapping", &m) || mf_check_keys(c, m, f.s, keys)
        || mf_wire_props(c, m, f.s, w);
}

/* the wires: catenary.wires, or contact_wire and messenger_wire */
static int the_wires(const mf_ctx *c, const ole_ynode *cat, const char *pf, ole_desc *d)
{
    int given = 0;
    if (mf_wires(c, cat, pf, d, &given)) return 1;
    return !given && (wire(c, cat, pf, "contact_wire", &d->contact) || wire(c, cat, pf, "messenger_wire", &d->messenger));
}

static int messenger_support(const mf_ctx *c, const ole_ynode *cat, const char *pf, ole_desc *d)
{
    static const char *const types[] = { "fixed", "spring", NULL };
    const char *const *keys = support_keys;
    const ole_ynode *m;
    mf_path f = mf_key_path(pf, "messenger_support");
    int type = 0;
    d->messenger_support_stiffness_N_m = 0.0;
    if (mf_child(c, cat, pf, "messenger_support", 0, OLE_YMAP, "a mapping", &m)) return 1;
    if (!m) return 0;
    if (mf_check_keys(c, m, f.s, keys) || mf_choice(c, m, f.s, "type", 1, types, 0, &type)) return 1;
    if (type == 1) return mf_num(c, m, f.s, "stiffness_N_m", 1, 0.0, POS, &d->messenger_support_stiffness_N_m);
    if (ole_ymap_get(m, "stiffness_N_m"))
        return mf_fail(c, ole_ymap_get(m, "stiffness_N_m"), mf_key_path(f.s, "stiffness_N_m").s, "only with type: spring");
    return 0;
}

/* masses[].wire: contact, messenger or a name of catenary.wires */
static int mass_wire(const mf_ctx *c, const ole_ynode *it, const char *f, const ole_desc *d, int *w)
{
    const ole_ynode *n;
    char names[512];
    mf_path p = mf_key_path(f, "wire");
    if (mf_child(c, it, f, "wire", 1, OLE_YSCALAR, "a wire's name", &n)) return 1;
    if ((*w = mf_wire_by_name(d, n->scalar, names, sizeof names)) >= 0) return 0;
    return mf_fail(c, n, p.s, "must be one of %s, got '%.40s'", names, n->scalar);
}

static int masses(const mf_ctx *c, const ole_ynode *cat, const char *pf, ole_desc *d)
{
    const char *const *keys = mass_keys;
    const ole_ynode *l;
    mf_path f = mf_key_path(pf, "masses");
    mf_rng on_line = { 0, ole_desc_line_length(d), 0, 0, "(on the line, 0 to its length)" };
    if (mf_seq(c, cat, pf, "masses", MAX_ITEMS, &l)) return 1;
    if (!l || !l->n) return 0;
    if (!(d->masses = calloc((size_t)l->n, sizeof *d->masses))) return mf_fail(c, l, f.s, "out of memory");
    for (int i = 0; i < l->n; i++) {
        const ole_ynode *it = l->items[i];
        mf_path fi = mf_idx_path(f.s, i);
        ole_mass_def *m = &d->masses[i];
        int w = 0;
        if (mf_want(c, it, fi.s, OLE_YMAP, "a mapping") || mf_check_keys(c, it, fi.s, keys)
            || mass_wire(c, it, fi.s, d, &w)
            || mf_num(c, it, fi.s, "x_m", 1, 0.0, on_line, &m->x_m)
            || mf_num(c, it, fi.s, "mass_kg", 1, 0.0, NONNEG, &m->mass_kg)
            || mf_num(c, it, fi.s, "stiffness_N_m", 0, 0.0, NONNEG, &m->stiffness_N_m))
            return 1;
        m->wire = w;
        d->n_masses = i + 1;
    }
    return 0;
}

/* a table of contact-wire height errors along the line: {x_m: [...], height_mm: [...]},
 * at least two points, x strictly increasing and on the line, heights up + */
static int irregularities(const mf_ctx *c, const ole_ynode *cat, const char *pf, ole_desc *d)
{
    const char *const *keys = irregularity_keys;
    const ole_ynode *m, *lx, *lh;
    mf_path f = mf_key_path(pf, "irregularities"), fx = mf_key_path(f.s, "x_m");
    mf_rng on_line = { 0, ole_desc_line_length(d), 0, 0, "(on the line, 0 to its length)" };
    int nx = 0, nh = 0;
    if (mf_child(c, cat, pf, "irregularities", 0, OLE_YMAP, "a mapping", &m)) return 1;
    if (!m) return 0;
    if (mf_check_keys(c, m, f.s, keys) || mf_child(c, m, f.s, "x_m", 1, OLE_YSEQ, "a sequence of numbers", &lx)
        || mf_child(c, m, f.s, "height_mm", 1, OLE_YSEQ, "a sequence of numbers", &lh))
        return 1;
    if (lx->n < 2 || lx->n > MAX_ITEMS)
        return mf_fail(c, lx, fx.s, "must have 2 to %d values, got %d", MAX_ITEMS, lx->n);
    if (lh->n != lx->n)
        return mf_fail(c, lh, mf_key_path(f.s, "height_mm").s, "has %d values, x_m has %d: give one height per point",
                    lh->n, lx->n);
    d->irreg_x_m = malloc(sizeof *d->irreg_x_m * (size_t)lx->n);
    d->irreg_h_m = malloc(sizeof *d->irreg_h_m * (size_t)lx->n);
    if (!d->irreg_x_m || !d->irreg_h_m) return mf_fail(c, m, f.s, "out of memory");
    if (mf_num_list(c, m, f.s, "x_m", 1, 2, MAX_ITEMS, on_line, d->irreg_x_m, &nx)
        || mf_num_list(c, m, f.s, "height_mm", 1, 2, MAX_ITEMS, (mf_rng){ -1000, 1000, 0, 0, NULL }, d->irreg_h_m, &nh))
        return 1;
    for (int k = 1; k < nx; k++)
        if (d->irreg_x_m[k] <= d->irreg_x_m[k - 1])
            return mf_fail(c, lx->items[k], mf_idx_path(fx.s, k).s,
                        "must be greater than the point before it (%g m): positions strictly increase",
                        d->irreg_x_m[k - 1]);
    for (int k = 0; k < nh; k++) d->irreg_h_m[k] *= 1e-3;
    d->n_irreg = nx;
    return 0;
}

/* droppers: one stiffness for all (stiffness_N_m) or EA (axial_stiffness_N, k = EA / length) */
static int dropper_stiffness(const mf_ctx *c, const ole_ynode *cat, const char *pf, const ole_desc *d)
{
    const ole_ynode *m = ole_ymap_get(cat, "droppers");
    mf_path f = mf_key_path(pf, "droppers");
    if (d->dropper_stiffness_N_m > 0 && d->dropper_axial_stiffness_N > 0)
        return mf_fail(c, m, f.s, "stiffness_N_m and axial_stiffness_N both given: give one form");
    if (!(d->dropper_stiffness_N_m > 0) && !(d->dropper_axial_stiffness_N > 0))
        return mf_fail(c, m, mf_key_path(f.s, "stiffness_N_m").s, "missing required key (or give axial_stiffness_N)");
    return 0;
}

/* a num_map table has one field per key of its list */
#define ONE_FIELD_PER_KEY(fl, keys) _Static_assert(sizeof fl / sizeof fl[0] == sizeof keys / sizeof keys[0] - 1, \
                                                   #keys ": one numfield per key")

static int catenary(const mf_ctx *c, const ole_ynode *root, ole_desc *d)
{
    const char *const *keys = catenary_keys;
    const char *f = "catenary";
    const ole_ynode *cat;
    double mast_h = 6.5;
    mf_numfield drop[] = { { 0, 0.0, POS, &d->dropper_stiffness_N_m },        /* in the order of dropper_keys */
                        { 0, 0.0, POS, &d->dropper_axial_stiffness_N },
                        { 0, 0.0, NONNEG, &d->dropper_mass_kg_m },
                        { 0, 0.0, NONNEG, &d->clamp_contact_kg },
                        { 0, 0.0, NONNEG, &d->clamp_messenger_kg } };
    mf_numfield arm[] = { { 0, 0.0, NONNEG, &d->steady_arm_mass_kg },          /* steady_arm_keys */
                       { 0, 0.0, NONNEG, &d->steady_arm_stiffness_N_m } };
    mf_numfield damp[] = { { 0, 0.0, NONNEG, &d->rayleigh_alpha_1_s },         /* damping_keys */
                        { 0, 0.0, NONNEG, &d->rayleigh_beta_s } };
    ONE_FIELD_PER_KEY(drop, dropper_keys);
    ONE_FIELD_PER_KEY(arm, steady_arm_keys);
    ONE_FIELD_PER_KEY(damp, damping_keys);
    return mf_child(c, root, "", f, 1, OLE_YMAP, "a mapping", &cat) || mf_check_keys(c, cat, f, keys)
        || mf_num(c, cat, f, "encumbrance_m", 1, 0.0, POS, &d->encumbrance_m)
        || mf_num(c, cat, f, "mast_height_m", 0, 6.5, ANY, &mast_h)
        || mf_num(c, cat, f, "last_mast_height_m", 0, mast_h, ANY, &d->last_mast_height_m)
        || contact_lift(c, cat, f, "last_contact_height_m", d->last_mast_height_m, d->encumbrance_m,
                        &d->last_contact_lift_m)
        || spans(c, cat, f, mast_h, d)
        || the_wires(c, cat, f, d)
        || mf_num_map(c, cat, f, "droppers", 1, dropper_keys, drop) || dropper_stiffness(c, cat, f, d)
        || mf_wires_finish(c, cat, f, d)
        || mf_num_map(c, cat, f, "steady_arm", 0, steady_arm_keys, arm)
        || messenger_support(c, cat, f, d) || masses(c, cat, f, d) || mf_num_map(c, cat, f, "damping", 0, damping_keys, damp)
        || mf_num(c, cat, f, "gravity_m_s2", 0, 9.81, POS, &d->gravity_m_s2) || irregularities(c, cat, f, d);
}

/* ---------------------------------------------------------------- faults, pantographs */

static int fault_item(const mf_ctx *c, const ole_ynode *it, const char *f, ole_desc *d)
{
    static const char *const types[] = { "missing_dropper", "dropper_length", NULL };
    const char *const *keys = fault_keys;
    int type = 0, span = 1, k = 1;
    char why[64];
    if (mf_want(c, it, f, OLE_YMAP, "a mapping") || mf_check_keys(c, it, f, keys)
        || mf_choice(c, it, f, "type", 1, types, 0, &type)
        || mf_integer(c, it, f, "span", 1, 1, (mf_rng){ 1, d->n_spans, 0, 0, "(the number of spans)" }, &span))
        return 1;
    ole_span_def *s = &d->spans[span - 1];
    snprintf(why, sizeof why, "(the number of droppers in span %d)", span);
    if (mf_integer(c, it, f, "dropper", 1, 1, (mf_rng){ 1, s->n_droppers, 0, 0, why }, &k)) return 1;
    if (type == 1) return mf_num(c, it, f, "length_m", 1, 0.0, POS, &s->dropper_len_m[k - 1]);
    if (ole_ymap_get(it, "length_m"))
        return mf_fail(c, ole_ymap_get(it, "length_m"), mf_key_path(f, "length_m").s, "only with type: dropper_length");
    s->dropper_missing[k - 1] = 1;
    return 0;
}

static int faults(const mf_ctx *c, const ole_ynode *root, ole_desc *d)
{
    const ole_ynode *l;
    if (mf_seq(c, root, "", "faults", MAX_ITEMS, &l)) return 1;
    for (int i = 0; l && i < l->n; i++)
        if (fault_item(c, l->items[i], mf_idx_path("faults", i).s, d)) return 1;
    return 0;
}

static int same_count(const mf_ctx *c, const ole_ynode *it, const char *f, const char *key, int n, int n_masses)
{
    if (n == n_masses) return 0;
    return mf_fail(c, ole_ymap_get(it, key), mf_key_path(f, key).s, "has %d values, masses_kg has %d: give one per mass",
                n, n_masses);
}

static int panto_item(const mf_ctx *c, const ole_ynode *it, const char *f, double L, ole_panto_def *p)
{
    const char *const *keys = panto_keys;
    int nk = 0, nc = 0;
    if (mf_want(c, it, f, OLE_YMAP, "a mapping") || mf_check_keys(c, it, f, keys)
        || mf_num_list(c, it, f, "masses_kg", 1, 1, OLE_MAX_PMASS, POS, p->mass_kg, &p->n_masses)
        || mf_num_list(c, it, f, "stiffness_N_m", 1, 1, OLE_MAX_PMASS, NONNEG, p->k_N_m, &nk)
        || same_count(c, it, f, "stiffness_N_m", nk, p->n_masses)
        || mf_num_list(c, it, f, "damping_Ns_m", 1, 1, OLE_MAX_PMASS, NONNEG, p->c_Ns_m, &nc)
        || same_count(c, it, f, "damping_Ns_m", nc, p->n_masses)
        || mf_num(c, it, f, "static_force_N", 0, 0.0, ANY, &p->static_force_N)
        || mf_integer(c, it, f, "static_force_mass", 0, p->n_masses - 1, INDEX(p->n_masses), &p->static_force_mass)
        || mf_num(c, it, f, "aero_coeff_Ns2_m2", 0, 0.0, ANY, &p->aero_coeff_Ns2_m2)
        || mf_integer(c, it, f, "aero_mass", 0, 0, INDEX(p->n_masses), &p->aero_mass)
        || mf_num(c, it, f, "contact_stiffness_N_m", 1, 0.0, POS, &p->contact_stiffness_N_m)
        || mf_num(c, it, f, "offset_m", 0, 0.0, (mf_rng){ 0, L, 0, 1, "(shorter than the line)" }, &p->offset_m)
        || mf_panto_base(c, it, f, L, &p->base))
        return 1;
    return 0;
}

static int pantographs(const mf_ctx *c, const ole_ynode *root, ole_desc *d)
{
    const ole_ynode *l;
    double L = travel_length(c, d);
    if (mf_seq(c, root, "", "pantographs", OLE_MAX_PANTO, &l)) return 1;
    for (int i = 0; l && i < l->n; i++)
        if (panto_item(c, l->items[i], mf_idx_path("pantographs", i).s, L, &d->panto[i])) return 1;
    d->n_panto = l ? l->n : 0;
    return 0;
}

/* ---------------------------------------------------------------- simulation */

static int window_order(const mf_ctx *c, const ole_ynode *sim, const ole_desc *d, int nw)
{
    if (nw < 2 || d->window_m[1] > d->window_m[0]) return 0;
    return mf_fail(c, ole_ymap_get(sim, "window_m")->items[1], "simulation.window_m[1]",
                "must be greater than window_m[0] (%g m)", d->window_m[0]);
}

static int simulation(const mf_ctx *c, const ole_ynode *root, ole_desc *d)
{
    static const char *const filters[] = { "fft", "butterworth", NULL },
                             *const integrators[] = { "ida", "newmark", "cvode", NULL };
    const char *const *keys = simulation_keys;
    const char *f = "simulation";
    const ole_ynode *m;
    double L = travel_length(c, d);
    int nw = 0, filter = 0, integ = 0;
    d->window_m[0] = 0.0;
    d->window_m[1] = L;
    if (mf_child(c, root, "", f, 1, OLE_YMAP, "a mapping", &m) || mf_check_keys(c, m, f, keys)
        || mf_num(c, m, f, "speed_kmh", 1, 0.0, UPTO(1000), &d->speed_kmh)
        || mf_num(c, m, f, "start_x_m", 0, 0.0, (mf_rng){ 0, L, 0, 1, "(inside the line)" }, &d->start_x_m)
        || mf_num(c, m, f, "end_x_m", 0, NAN, (mf_rng){ d->start_x_m, L, 1, 0, "(after start_x_m, inside the line)" },
               &d->end_x_m)
        || mf_num(c, m, f, "sample_hz", 0, 1000.0, UPTO(1e6), &d->sample_hz)
        || mf_num_list(c, m, f, "window_m", 0, 2, 2, (mf_rng){ 0, L, 0, 0, "(inside the line)" }, d->window_m, &nw)
        || window_order(c, m, d, nw)
        || mf_choice(c, m, f, "filter", 0, filters, OLE_FILTER_FFT, &filter)
        || mf_num(c, m, f, "cutoff_hz", 0, 20.0, (mf_rng){ 0, d->sample_hz / 2, 1, 1, "(below sample_hz/2)" },
               &d->cutoff_hz)
        || mf_num(c, m, f, "element_max_m", 0, 0.25, UPTO(10), &d->element_max_m)
        || mf_num(c, m, f, "rtol", 0, 1e-5, BELOW(0.1), &d->rtol)
        || mf_num(c, m, f, "atol_m", 0, 1e-7, BELOW(1), &d->atol_m)
        || mf_choice(c, m, f, "integrator", 0, integrators, OLE_INT_IDA, &integ)
        || mf_num(c, m, f, "newmark_dt_s", 0, 1e-3, UPTO(0.1), &d->newmark_dt_s)
        || mf_num(c, m, f, "hht_alpha", 0, 0.0, (mf_rng){ -1.0 / 3.0, 0, 0, 0, "(HHT: -1/3 to 0)" }, &d->hht_alpha))
        return 1;
    d->filter = (ole_filter_kind)filter;
    d->integrator = (ole_integrator_kind)integ;
    return 0;
}

/* ---------------------------------------------------------------- description */

/* name, or the file's base name without its extension */
static int model_name(const mf_ctx *c, const ole_ynode *root, const char *path, ole_desc *d)
{
    const ole_ynode *n;
    if (mf_child(c, root, "", "name", 0, OLE_YSCALAR, "a name", &n)) return 1;
    if (n && (!n->scalar[0] || strlen(n->scalar) >= sizeof d->name))
        return mf_fail(c, n, "name", "must have 1 to %d characters", (int)sizeof d->name - 1);
    if (n) { snprintf(d->name, sizeof d->name, "%s", n->scalar); return 0; }
    const char *base = strrchr(path, '/'), *dot;
    base = base ? base + 1 : path;
    dot = strrchr(base, '.');
    int len = dot && dot > base ? (int)(dot - base) : (int)strlen(base);
    snprintf(d->name, sizeof d->name, "%.*s", len, *base ? base : "model");
    return 0;
}

/* fatigue: (optional) the wires' sections for their stress, S-N curves of droppers and contact wire */
static int sn_curve(const mf_ctx *c, const ole_ynode *m, const char *key, const char *const *known, ole_sn_def *sn)
{
    mf_numfield f[] = { { 1, 0.0, POS, &sn->range }, { 1, 0.0, POS, &sn->cycles },     /* in the order of the keys */
                     { 1, 0.0, UPTO(50), &sn->slope }, { 0, 0.0, NONNEG, &sn->knee },
                     { 0, 0.0, (mf_rng){ 0, 50, 0, 0, NULL }, &sn->slope2 } };
    return mf_num_map(c, m, "fatigue", key, 0, known, f);
}

static int fatigue(const mf_ctx *c, const ole_ynode *root, ole_desc *d)
{
    const ole_ynode *m;
    mf_numfield sec[] = { { 1, 0.0, UPTO(0.01), &d->cw_area_m2 },                      /* section_keys */
                       { 1, 0.0, UPTO(0.1), &d->cw_fibre_m },
                       { 1, 0.0, UPTO(1e13), &d->cw_E_Pa } };
    mf_numfield msec[] = { { 1, 0.0, UPTO(0.01), &d->msg_area_m2 },
                        { 1, 0.0, UPTO(0.1), &d->msg_fibre_m },
                        { 1, 0.0, UPTO(1e13), &d->msg_E_Pa } };
    mf_numfield ssec[] = { { 1, 0.0, UPTO(0.01), &d->sw_area_m2 },
                        { 1, 0.0, UPTO(0.1), &d->sw_fibre_m },
                        { 1, 0.0, UPTO(1e13), &d->sw_E_Pa } };
    for (int i = 0; i < 3; i++) { *sec[i].out = 0.0; *msec[i].out = 0.0; *ssec[i].out = 0.0; }
    d->dropper_sn = d->cw_sn = (ole_sn_def){ 0 };
    if (mf_child(c, root, "", "fatigue", 0, OLE_YMAP, "a mapping", &m)) return 1;
    if (!m) return 0;
    return mf_check_keys(c, m, "fatigue", fatigue_keys) || mf_num_map(c, m, "fatigue", "contact_wire", 0, section_keys, sec)
        || mf_num_map(c, m, "fatigue", "messenger_wire", 0, section_keys, msec)
        || mf_num_map(c, m, "fatigue", "stitch_wire", 0, section_keys, ssec)
        || sn_curve(c, m, "dropper_sn", dropper_sn_keys, &d->dropper_sn)
        || sn_curve(c, m, "contact_wire_sn", cw_sn_keys, &d->cw_sn);
}

static int wear(const mf_ctx *c, const ole_ynode *root, ole_desc *d)
{
    mf_numfield f[] = { { 0, 0.5, UPTO(1000), &d->wear_bin_m },                        /* wear_keys */
                     { 0, 1.0, POS, &d->wear_k },
                     { 0, 1.0, POS, &d->wear_hardness_Pa },
                     { 0, 0.0, NONNEG, &d->arc_coeff_m3_As },
                     { 0, 0.0, NONNEG, &d->arc_current_A } };
    return mf_num_map(c, root, "", "wear", 0, wear_keys, f);
}

/* a route file (top-level route:) is read by ole_route_load (route_file.c), not here */
static int not_a_route(const mf_ctx *c, const ole_ynode *root)
{
    const ole_ynode *r = ole_ymap_get(root, "route");
    if (!r) return 0;
    return mf_fail(c, r, "route", "a route of tension sections: this reads one catenary (routes: ole_route_load, "
                "olesim check)");
}

int ole_desc_from_yaml_travel(const ole_ynode *root, const char *path, double travel_m, ole_desc *d, char *err,
                              size_t errlen)
{
    const char *const *keys = root_keys;
    mf_ctx c = { path && *path ? path : "(model)", err, errlen, travel_m };
    memset(d, 0, sizeof *d);
    snprintf(d->path, sizeof d->path, "%s", path ? path : "");
    if (!root || root->kind != OLE_YMAP) {
        if (err && errlen) snprintf(err, errlen, "%s:%d: the model must be a YAML mapping", c.file, root ? root->line : 1);
        return OLE_EINPUT;
    }
    int bad = mf_check_keys(&c, root, "", keys) || not_a_route(&c, root) || model_name(&c, root, d->path, d)
           || catenary(&c, root, d) || faults(&c, root, d) || pantographs(&c, root, d) || simulation(&c, root, d)
           || fatigue(&c, root, d) || wear(&c, root, d) || mf_random_geometry(&c, root, d);
    if (bad) ole_desc_free(d);
    return bad ? OLE_EINPUT : OLE_OK;
}

int ole_desc_from_yaml(const ole_ynode *root, const char *path, ole_desc *d, char *err, size_t errlen)
{
    return ole_desc_from_yaml_travel(root, path, 0.0, d, err, errlen);
}

int ole_model_check_keys(const ole_ynode *m, const char *path, const char *field, const char *group, char *err,
                         size_t errlen)
{
    mf_ctx c = { path && *path ? path : "(model)", err, errlen, 0.0 };
    int ng;
    const ole_key_group *g = ole_model_file_keys(&ng);
    for (int i = 0; i < ng; i++)
        if (!strcmp(g[i].parent, group)) return mf_check_keys(&c, m, field, g[i].keys) ? OLE_EINPUT : OLE_OK;
    if (err && errlen) snprintf(err, errlen, "%s: internal: no key group '%s'", c.file, group);
    return OLE_EINPUT;
}

int ole_desc_load(const char *path, const char *const *sets, int n_sets, ole_desc *d, char *err, size_t errlen)
{
    memset(d, 0, sizeof *d);
    ole_ynode *root = ole_yaml_load(path, err, errlen);
    int rc = root ? OLE_OK : OLE_EINPUT;
    for (int i = 0; !rc && i < n_sets; i++) {
        rc = ole_yaml_set(root, sets[i], err, errlen);
        if (rc && err && errlen) {           /* name the model the override was meant for */
            char m[OLE_ERRLEN];
            snprintf(m, sizeof m, "%s", err);
            snprintf(err, errlen, "%s: %s", path, m);
        }
    }
    if (!rc) rc = ole_desc_from_yaml(root, path, d, err, errlen);
    ole_yaml_free(root);
    return rc;
}

void ole_desc_free(ole_desc *d)
{
    if (!d) return;
    free(d->spans);
    free(d->masses);
    free(d->irreg_x_m);
    free(d->irreg_h_m);
    ole_psd_def_free(&d->random_geometry.psd);
    for (int p = 0; p < OLE_MAX_PANTO; p++) ole_base_def_free(&d->panto[p].base);
    d->spans = NULL;
    d->masses = NULL;
    d->irreg_x_m = d->irreg_h_m = NULL;
    d->n_spans = d->n_masses = d->n_irreg = 0;
}

double ole_desc_line_length(const ole_desc *d)
{
    double L_m = 0.0;
    for (int i = 0; i < d->n_spans; i++) L_m += d->spans[i].length_m;
    return L_m;
}

double ole_desc_contact_height_m(const ole_desc *d, int s)
{
    if (s < d->n_spans) return d->spans[s].mast_height_m - d->encumbrance_m + d->spans[s].contact_lift_m;
    return d->last_mast_height_m - d->encumbrance_m + d->last_contact_lift_m;
}

double ole_desc_irregularity_m(const ole_desc *d, double x_m)
{
    int n = d->n_irreg, lo = 0, hi = n - 1;
    if (n < 2 || !(x_m >= d->irreg_x_m[0] && x_m <= d->irreg_x_m[n - 1])) return 0.0;
    while (hi - lo > 1) {                 /* irreg_x_m[lo] <= x_m <= irreg_x_m[hi] */
        int mid = (lo + hi) / 2;
        if (d->irreg_x_m[mid] <= x_m) lo = mid; else hi = mid;
    }
    double a = (x_m - d->irreg_x_m[lo]) / (d->irreg_x_m[hi] - d->irreg_x_m[lo]);
    return (1 - a) * d->irreg_h_m[lo] + a * d->irreg_h_m[hi];
}

/* every mapping of the schema: its dotted path ("[]" for the items of a sequence) and the
 * keys the parser accepts in it */
#define GROUP(parent, list) { (parent), (list), (int)(sizeof (list) / sizeof (list)[0]) - 1 }
static const ole_key_group key_groups[] = {
    GROUP("", root_keys),
    GROUP("catenary", catenary_keys),
    GROUP("catenary.spans[]", span_keys),
    GROUP("catenary.contact_wire", wire_keys),
    GROUP("catenary.messenger_wire", wire_keys),
    GROUP("catenary.wires[]", mf_wire_item_keys),
    GROUP("catenary.wires[].droppers", mf_wire_dropper_keys),
    GROUP("catenary.wires[].hangers", mf_wire_dropper_keys),
    GROUP("catenary.droppers", dropper_keys),
    GROUP("catenary.steady_arm", steady_arm_keys),
    GROUP("catenary.messenger_support", support_keys),
    GROUP("catenary.masses[]", mass_keys),
    GROUP("catenary.damping", damping_keys),
    GROUP("catenary.irregularities", irregularity_keys),
    { "catenary.random_geometry", mf_random_geometry_keys, MF_RG_NKEYS },
    { "catenary.random_geometry.psd", mf_psd_keys, MF_PSD_NKEYS },
    GROUP("faults[]", fault_keys),
    GROUP("pantographs[]", panto_keys),
    { "pantographs[].base", mf_base_keys, MF_BASE_NKEYS },
    { "pantographs[].base.psd", mf_psd_keys, MF_PSD_NKEYS },
    GROUP("simulation", simulation_keys),
    GROUP("fatigue", fatigue_keys),
    GROUP("fatigue.contact_wire", section_keys),
    GROUP("fatigue.messenger_wire", section_keys),
    GROUP("fatigue.stitch_wire", section_keys),
    GROUP("fatigue.dropper_sn", dropper_sn_keys),
    GROUP("fatigue.contact_wire_sn", cw_sn_keys),
    GROUP("wear", wear_keys),
    GROUP("route", route_keys),
    GROUP("route.sections[]", route_section_keys),
};

const ole_key_group *ole_model_file_keys(int *n_groups)
{
    *n_groups = (int)(sizeof key_groups / sizeof key_groups[0]);
    return key_groups;
}
