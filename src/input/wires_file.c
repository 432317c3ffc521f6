/* wires_file.c: catenary.wires, a catenary's wires as a list.  Each item has a name, a role
 * (messenger, contact, stitch, auxiliary), its tension, mass per length and EI (or E and A);
 * exactly one messenger and one or two contact wires (twin contact wires), at most one auxiliary
 * messenger, any stitch wires.  A stitch wire hangs at the supports listed (or every inner mast):
 * from before_m before the support to after_m after it (length_m: symmetric), clamped to the
 * messenger at both ends, with its stitch droppers at droppers_m from the support.  An auxiliary
 * messenger (compound catenary) is height_m above the contact wire's designed profile, hung by the
 * span droppers and carrying the contact wire by the spans' hangers_m. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"
#include "input/wires_file.h"

#define PI 3.14159265358979323846

const char *const mf_wire_item_keys[MF_WIRE_ITEM_NKEYS + 1] = {
    "name", "role", "tension_N", "mass_kg_m", "EI_Nm2", "youngs_modulus_Pa", "area_m2",
    "length_m", "before_m", "after_m", "supports", "droppers_m", "droppers", "height_m", "hangers", NULL };
const char *const mf_wire_dropper_keys[MF_WIRE_DROPPER_NKEYS + 1] = {
    "stiffness_N_m", "axial_stiffness_N", "mass_kg_m", "clamp_lower_kg", "clamp_upper_kg", NULL };
static const char *const roles[] = { "contact", "messenger", "stitch", "auxiliary", NULL };

int mf_wire_props(const mf_ctx *c, const ole_ynode *m, const char *f, ole_wire_def *w)
{
    double E = 0.0, A = 0.0;
    if (mf_num(c, m, f, "tension_N", 1, 0.0, UPTO(1e6), &w->tension_N)
        || mf_num(c, m, f, "mass_kg_m", 1, 0.0, UPTO(100), &w->mass_kg_m))
        return 1;
    int has_ei = ole_ymap_get(m, "EI_Nm2") != NULL;
    int has_ea = ole_ymap_get(m, "youngs_modulus_Pa") || ole_ymap_get(m, "area_m2");
    if (has_ei && has_ea)
        return mf_fail(c, m, f, "EI_Nm2 and youngs_modulus_Pa/area_m2 both given: give one form");
    if (!has_ea && !has_ei)
        return mf_fail(c, m, mf_key_path(f, "EI_Nm2").s, "missing required key (or give youngs_modulus_Pa and area_m2)");
    if (has_ei) return mf_num(c, m, f, "EI_Nm2", 1, 0.0, NONNEG, &w->EI_Nm2);
    if (mf_num(c, m, f, "youngs_modulus_Pa", 1, 0.0, POS, &E) || mf_num(c, m, f, "area_m2", 1, 0.0, POS, &A)) return 1;
    w->EI_Nm2 = E * A * A / (4.0 * PI);   /* a solid round section: I = A^2 / (4 pi) */
    return 0;
}

/* a key of another role's */
static int only_for(const mf_ctx *c, const ole_ynode *it, const char *f, const char *key, const char *role)
{
    const ole_ynode *n = ole_ymap_get(it, key);
    return n ? mf_fail(c, n, mf_key_path(f, key).s, "only for role: %s", role) : 0;
}

/* the droppers of a wire (stitch droppers, hangers): a mapping of dropper keys, or absent (*given 0) */
static int dropper_map(const mf_ctx *c, const ole_ynode *it, const char *f, const char *key, ole_dropper_def *dd, int *given)
{
    const ole_ynode *m = ole_ymap_get(it, key);
    mf_numfield fl[] = { { 0, 0.0, POS, &dd->stiffness_N_m }, { 0, 0.0, POS, &dd->axial_stiffness_N },   /* dropper keys */
                         { 0, 0.0, NONNEG, &dd->mass_kg_m }, { 0, 0.0, NONNEG, &dd->clamp_lower_kg },
                         { 0, 0.0, NONNEG, &dd->clamp_upper_kg } };
    _Static_assert(sizeof fl / sizeof fl[0] == MF_WIRE_DROPPER_NKEYS, "one numfield per dropper key");
    *given = m != NULL;
    if (!m) return 0;
    mf_path p = mf_key_path(f, key);
    if (mf_num_map(c, it, f, key, 0, mf_wire_dropper_keys, fl)) return 1;
    if (dd->stiffness_N_m > 0 && dd->axial_stiffness_N > 0)
        return mf_fail(c, m, p.s, "stiffness_N_m and axial_stiffness_N both given: give one form");
    if (!(dd->stiffness_N_m > 0) && !(dd->axial_stiffness_N > 0))
        return mf_fail(c, m, mf_key_path(p.s, "stiffness_N_m").s, "missing required key (or give axial_stiffness_N)");
    return 0;
}

/* masts a stitch wire hangs at: "all" (every inner mast) or a list of mast numbers (from 1) */
static int stitch_supports(const mf_ctx *c, const ole_ynode *it, const char *f, int i, ole_desc *d)
{
    const ole_ynode *n = ole_ymap_get(it, "supports");
    mf_path p = mf_key_path(f, "supports");
    char why[96];
    snprintf(why, sizeof why, "(an inner mast: 2 to %d)", d->n_spans);
    if (!n || (n->kind == OLE_YSCALAR && !strcmp(n->scalar, "all"))) {
        for (int s = 1; s < d->n_spans; s++) d->spans[s].stitch_mask |= 1u << i;
        return 0;
    }
    if (n->kind != OLE_YSEQ) return mf_fail(c, n, p.s, "must be all or a sequence of mast numbers");
    for (int k = 0; k < n->n; k++) {
        double v;
        mf_path pk = mf_idx_path(p.s, k);
        if (mf_scalar_num(c, n->items[k], pk.s, (mf_rng){ 2, d->n_spans, 0, 0, why }, &v)) return 1;
        if (v != floor(v)) return mf_fail(c, n->items[k], pk.s, "must be a whole number (a mast)");
        unsigned *mask = &d->spans[(int)v - 1].stitch_mask;
        if (*mask & (1u << i)) return mf_fail(c, n->items[k], pk.s, "mast %d is listed twice", (int)v);
        *mask |= 1u << i;
    }
    return 0;
}

/* a stitch wire's extent, droppers and supports */
static int stitch_item(const mf_ctx *c, const ole_ynode *it, const char *f, int i, ole_desc *d)
{
    ole_xwire_def *x = &d->xwires[i];
    const ole_ynode *len = ole_ymap_get(it, "length_m");
    double L = 0.0;
    int given;
    if (len && (ole_ymap_get(it, "before_m") || ole_ymap_get(it, "after_m")))
        return mf_fail(c, len, mf_key_path(f, "length_m").s, "exclusive with before_m / after_m: give one form");
    if (len) {
        if (mf_num(c, it, f, "length_m", 1, 0.0, UPTO(1000), &L)) return 1;
        x->before_m = x->after_m = 0.5 * L;
    } else if (mf_num(c, it, f, "before_m", 1, 0.0, UPTO(1000), &x->before_m)
               || mf_num(c, it, f, "after_m", 1, 0.0, UPTO(1000), &x->after_m))
        return 1;
    if (mf_num_list(c, it, f, "droppers_m", 1, 0, OLE_MAX_STITCH_DROPPERS,
                    (mf_rng){ -x->before_m, x->after_m, 1, 1, "(strictly between the clamps, from the support)" },
                    x->dropper_m, &x->n_droppers)
        || dropper_map(c, it, f, "droppers", &x->droppers, &given) || stitch_supports(c, it, f, i, d))
        return 1;
    if (!given) x->droppers.stiffness_N_m = x->droppers.axial_stiffness_N = -1.0;   /* the catenary's (mf_wires_finish) */
    const ole_ynode *dl = ole_ymap_get(it, "droppers_m");
    for (int k = 0; k < x->n_droppers; k++) {
        mf_path pk = mf_idx_path(mf_key_path(f, "droppers_m").s, k);
        if (x->dropper_m[k] == 0.0) return mf_fail(c, dl->items[k], pk.s, "must be off the support (nonzero)");
        if (k && x->dropper_m[k] <= x->dropper_m[k - 1])
            return mf_fail(c, dl->items[k], pk.s, "must be greater than the dropper before it (%g m): positions strictly "
                           "increase", x->dropper_m[k - 1]);
    }
    for (int s = 1; s < d->n_spans; s++) {   /* every support it hangs at: the clamps inside the spans either side */
        if (!(d->spans[s].stitch_mask & (1u << i))) continue;
        if (x->before_m >= d->spans[s - 1].length_m || x->after_m >= d->spans[s].length_m)
            return mf_fail(c, it, f, "at mast %d its clamps (%g m before, %g m after the support) must lie inside the "
                           "spans either side (%g m, %g m)", s + 1, x->before_m, x->after_m, d->spans[s - 1].length_m,
                           d->spans[s].length_m);
        for (int k = 0; k < x->n_droppers; k++) {   /* not on a span dropper's point of the contact wire */
            const ole_span_def *sp = &d->spans[x->dropper_m[k] < 0 ? s - 1 : s];
            double xin = x->dropper_m[k] < 0 ? sp->length_m + x->dropper_m[k] : x->dropper_m[k];
            for (int j = 0; j < sp->n_droppers; j++)
                if (fabs(sp->dropper_x_m[j] - xin) < 1e-6)
                    return mf_fail(c, dl->items[k], mf_idx_path(mf_key_path(f, "droppers_m").s, k).s,
                                   "meets the contact wire where dropper %d of span %d does (at mast %d): give them "
                                   "different positions", j + 1, (int)(sp - d->spans) + 1, s + 1);
        }
    }
    return 0;
}

static int name_taken(const ole_desc *d, int upto, const char *name)
{
    if (!strcmp(d->contact_name, name) || !strcmp(d->messenger_name, name)) return 1;
    for (int i = 0; i < upto; i++) if (!strcmp(d->xwires[i].name, name)) return 1;
    return 0;
}

/* one item: its name, role and properties into the contact wire, the messenger or the next extra wire */
static int wire_item(const mf_ctx *c, const ole_ynode *it, const char *f, ole_desc *d, int *n_cw, int *n_msg)
{
    const ole_ynode *nm;
    int role = 0;
    if (mf_want(c, it, f, OLE_YMAP, "a mapping (one wire)") || mf_check_keys(c, it, f, mf_wire_item_keys)
        || mf_choice(c, it, f, "role", 1, roles, 0, &role) || mf_child(c, it, f, "name", 0, OLE_YSCALAR, "a name", &nm))
        return 1;
    char name[32];
    if (role == OLE_ROLE_MESSENGER && *n_msg > 0) return mf_fail(c, it, f, "a second messenger: a catenary has one");
    if (role == OLE_ROLE_CONTACT && *n_cw > 1) return mf_fail(c, it, f, "a third contact wire: one, or two (twin contact wires)");
    if (nm && (!nm->scalar[0] || strlen(nm->scalar) >= sizeof name))
        return mf_fail(c, nm, mf_key_path(f, "name").s, "must have 1 to %d characters", (int)sizeof name - 1);
    int twin = role == OLE_ROLE_CONTACT && *n_cw > 0;
    snprintf(name, sizeof name, "%s", nm ? nm->scalar : twin ? "contact_2" : roles[role]);
    if (name_taken(d, d->n_xwires, name) || (twin && !strcmp(name, "contact")) ||
        (role != OLE_ROLE_MESSENGER && !strcmp(name, "messenger")))
        return mf_fail(c, nm ? nm : it, mf_key_path(f, "name").s, "%s: another wire has this name (give each wire its own)", name);
    static const char *const stitch_keys[] = { "length_m", "before_m", "after_m", "supports", "droppers_m", "droppers", NULL },
                             *const aux_keys[] = { "height_m", "hangers", NULL };
    for (int k = 0; role != OLE_ROLE_STITCH && stitch_keys[k]; k++)
        if (only_for(c, it, f, stitch_keys[k], "stitch")) return 1;
    for (int k = 0; role != OLE_ROLE_AUXILIARY && aux_keys[k]; k++)
        if (only_for(c, it, f, aux_keys[k], "auxiliary")) return 1;
    if (role == OLE_ROLE_MESSENGER || (role == OLE_ROLE_CONTACT && !twin)) {
        ole_wire_def *w = role == OLE_ROLE_MESSENGER ? &d->messenger : &d->contact;
        if (role == OLE_ROLE_MESSENGER) ++*n_msg;
        if (role == OLE_ROLE_CONTACT) ++*n_cw;
        if (mf_wire_props(c, it, f, w)) return 1;
        snprintf(role == OLE_ROLE_MESSENGER ? d->messenger_name : d->contact_name, sizeof name, "%s", name);
        return 0;
    }
    if (twin) ++*n_cw;
    if (d->n_xwires == OLE_MAX_XWIRES) return mf_fail(c, it, f, "more than %d wires besides the contact wire and the messenger",
                                                      OLE_MAX_XWIRES);
    int i = d->n_xwires++;
    ole_xwire_def *x = &d->xwires[i];
    memset(x, 0, sizeof *x);
    x->role = (ole_wire_role)role;
    if (mf_wire_props(c, it, f, &x->wire)) return 1;
    snprintf(x->name, sizeof x->name, "%s", name);
    if (role == OLE_ROLE_STITCH) return stitch_item(c, it, f, i, d);
    if (role == OLE_ROLE_AUXILIARY) {
        int given;
        for (int j = 0; j < i; j++)
            if (d->xwires[j].role == OLE_ROLE_AUXILIARY) return mf_fail(c, it, f, "a second auxiliary messenger: at most one");
        if (mf_num(c, it, f, "height_m", 1, 0.0, POS, &x->height_m) || dropper_map(c, it, f, "hangers", &x->droppers, &given))
            return 1;
        if (!given) x->droppers.stiffness_N_m = x->droppers.axial_stiffness_N = -1.0;
    }
    return 0;
}

int mf_wires(const mf_ctx *c, const ole_ynode *cat, const char *pf, ole_desc *d, int *given)
{
    const ole_ynode *l;
    mf_path f = mf_key_path(pf, "wires");
    int n_cw = 0, n_msg = 0;
    *given = 0;
    if (mf_seq(c, cat, pf, "wires", 2 + OLE_MAX_XWIRES, &l)) return 1;
    if (!l) return 0;
    *given = 1;
    const char *legacy = ole_ymap_get(cat, "contact_wire") ? "contact_wire" : ole_ymap_get(cat, "messenger_wire") ? "messenger_wire" : NULL;
    if (legacy)
        return mf_fail(c, ole_ymap_get(cat, legacy), mf_key_path(pf, legacy).s, "with catenary.wires: give every wire in "
                       "that list (role: contact / messenger), not also here");
    d->n_xwires = 0;
    d->contact_name[0] = d->messenger_name[0] = 0;
    for (int i = 0; i < l->n; i++)
        if (wire_item(c, l->items[i], mf_idx_path(f.s, i).s, d, &n_cw, &n_msg)) return 1;
    if (!n_cw) return mf_fail(c, l, f.s, "has no wire of role contact: give the contact wire");
    if (!n_msg) return mf_fail(c, l, f.s, "has no wire of role messenger: give the messenger");
    return 0;
}

int mf_wires_finish(const mf_ctx *c, const ole_ynode *cat, const char *pf, ole_desc *d)
{
    const ole_dropper_def span = { d->dropper_stiffness_N_m, d->dropper_axial_stiffness_N, d->dropper_mass_kg_m,
                                   d->clamp_contact_kg, d->clamp_messenger_kg };
    int aux = 0;
    for (int i = 0; i < d->n_xwires; i++) {
        ole_xwire_def *x = &d->xwires[i];
        aux |= x->role == OLE_ROLE_AUXILIARY;
        if (x->droppers.stiffness_N_m < 0) x->droppers = span;   /* not given: the catenary's droppers */
    }
    const ole_ynode *l = ole_ymap_get(cat, "spans");
    for (int i = 0; !aux && l && i < l->n; i++) {
        const ole_ynode *h = l->items[i]->kind == OLE_YMAP ? ole_ymap_get(l->items[i], "hangers_m") : NULL;
        if (h) return mf_fail(c, h, mf_key_path(mf_idx_path(mf_key_path(pf, "spans").s, i).s, "hangers_m").s,
                              "hangers need an auxiliary messenger (catenary.wires, role: auxiliary)");
    }
    return 0;
}

int mf_wire_by_name(const ole_desc *d, const char *name, char *names, size_t n)
{
    int r = -1;
    if (!strcmp(name, "contact") || !strcmp(name, d->contact_name)) r = OLE_WIRE_CONTACT;
    else if (!strcmp(name, "messenger") || !strcmp(name, d->messenger_name)) r = OLE_WIRE_MESSENGER;
    for (int i = 0; r < 0 && i < d->n_xwires; i++)
        if (!strcmp(name, d->xwires[i].name)) r = OLE_WIRE_EXTRA + i;
    if (names && n) {
        size_t k = (size_t)snprintf(names, n, "contact, messenger");
        for (int i = 0; i < d->n_xwires && k < n; i++) k += (size_t)snprintf(names + k, n - k, ", %s", d->xwires[i].name);
    }
    return r;
}
