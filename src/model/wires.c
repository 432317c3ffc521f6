/* wires.c: the description's catenary as lists of wires and droppers.  The contact wire, a twin
 * contact wire and an auxiliary messenger run the whole line and are anchored at its ends; the
 * messenger runs the whole line on the masts' supports; a stitch wire hangs at each support it is
 * given for, from before_m before it to after_m after it, clamped to the messenger at both ends.
 * Every dropper joins a lower and an upper wire: span droppers the messenger and the wire below it
 * (the contact wire, or the auxiliary messenger of a compound catenary), hangers the auxiliary and
 * the contact wire, stitch droppers a stitch wire and the contact wire.  A simple catenary is the
 * case of two wires and span droppers alone. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "base/error.h"
#include "model/wires.h"

const char *ole_role_name(int role)
{
    static const char *const names[] = { "contact", "messenger", "stitch", "auxiliary" };
    return role >= 0 && role <= OLE_ROLE_AUXILIARY ? names[role] : "wire";
}

const char *ole_dropper_kind_name(int kind)
{
    return kind == OLE_DROPPER_STITCH ? "stitch" : kind == OLE_DROPPER_HANGER ? "hanger" : "dropper";
}

ole_dropper_def ole_span_dropper_def(const ole_desc *d)
{
    return (ole_dropper_def){ d->dropper_stiffness_N_m, d->dropper_axial_stiffness_N, d->dropper_mass_kg_m,
                              d->clamp_contact_kg, d->clamp_messenger_kg };
}

double ole_span_presag_m(const ole_span_def *sp, double x)
{
    double L = sp->length_m;
    if (sp->presag_ratio != 0.0) return 4.0 * sp->presag_ratio * L * (x / L) * (1.0 - x / L);
    double xa = 0.0, sa = 0.0;                 /* the table, with 0 at both masts */
    for (int k = 0; k <= sp->n_droppers; k++) {
        double xb = k < sp->n_droppers ? sp->dropper_x_m[k] : L, sb = k < sp->n_droppers ? sp->presag_m[k] : 0.0;
        if (x <= xb) {
            double a = xb > xa ? (x - xa) / (xb - xa) : 1.0;
            return a == 1.0 ? sb : (1 - a) * sa + a * sb;
        }
        xa = xb;
        sa = sb;
    }
    return 0.0;
}

static void wire_name(char *dst, const char *given, const char *dflt)
{
    snprintf(dst, 32, "%s", given && *given ? given : dflt);
}

/* mast x positions (the spans' running sum, as mesh.c's masts) */
static double mast_x(const ole_desc *d, int s)
{
    double x = 0.0;
    for (int i = 0; i < s; i++) x += d->spans[i].length_m;
    return x;
}

static ole_model_wire whole_line(const ole_desc *d, int role, int def, const ole_wire_def *w, int end_kind)
{
    ole_model_wire mw = { .role = role, .def = def, .w = *w, .x0_m = 0.0, .x1_m = ole_desc_line_length(d),
                          .end = { end_kind, end_kind }, .end_wire = { -1, -1 }, .mast = -1 };
    return mw;
}

/* a stitch wire's fit at mast s: clamps inside the neighbouring spans, droppers strictly between them */
static int stitch_fits(const ole_desc *d, int i, int s, char *err, size_t errlen)
{
    const ole_xwire_def *x = &d->xwires[i];
    const char *nm = x->name[0] ? x->name : "stitch";
    if (s < 1 || s >= d->n_spans)
        return OLE_ERR(err, errlen, "stitch wire %s: mast %d is not an inner mast (2 to %d)", nm, s + 1, d->n_spans), OLE_EINPUT;
    if (!(x->before_m > 0 && x->before_m < d->spans[s - 1].length_m && x->after_m > 0 && x->after_m < d->spans[s].length_m))
        return OLE_ERR(err, errlen, "stitch wire %s at mast %d: its clamps (%g m before, %g m after) must lie inside the "
                       "spans either side (%g m and %g m)", nm, s + 1, x->before_m, x->after_m, d->spans[s - 1].length_m,
                       d->spans[s].length_m), OLE_EINPUT;
    for (int k = 0; k < x->n_droppers; k++)
        if (!(x->dropper_m[k] > -x->before_m && x->dropper_m[k] < x->after_m && x->dropper_m[k] != 0.0))
            return OLE_ERR(err, errlen, "stitch wire %s: dropper %d at %g m from the support: not strictly between its "
                           "clamps (-%g, %g m) and off the support", nm, k + 1, x->dropper_m[k], x->before_m, x->after_m),
                   OLE_EINPUT;
    return OLE_OK;
}

static int count_wires(const ole_desc *d)
{
    int n = 2;
    for (int i = 0; i < d->n_xwires; i++) {
        if (d->xwires[i].role != OLE_ROLE_STITCH) { n++; continue; }
        for (int s = 0; s < d->n_spans; s++) n += (d->spans[s].stitch_mask >> i) & 1u;
    }
    return n;
}

int ole_wires_build(ole_model *m, char *err, size_t errlen)
{
    const ole_desc *d = &m->desc;
    if (d->n_xwires < 0 || d->n_xwires > OLE_MAX_XWIRES)
        return OLE_ERR(err, errlen, "%d extra wires: at most %d", d->n_xwires, OLE_MAX_XWIRES), OLE_EINPUT;
    int n = count_wires(d), k = 0, n_aux = 0;
    m->wires = calloc((size_t)n, sizeof *m->wires);
    if (!m->wires) return OLE_ERR(err, errlen, "out of memory"), OLE_ENUM;
    m->wires[k] = whole_line(d, OLE_ROLE_CONTACT, OLE_WIRE_CONTACT, &d->contact, OLE_END_ANCHORED);
    wire_name(m->wires[k++].name, d->contact_name, "contact");
    for (int i = 0; i < d->n_xwires; i++) {   /* twin contact wires */
        if (d->xwires[i].role != OLE_ROLE_CONTACT) continue;
        m->wires[k] = whole_line(d, OLE_ROLE_CONTACT, OLE_WIRE_EXTRA + i, &d->xwires[i].wire, OLE_END_ANCHORED);
        wire_name(m->wires[k++].name, d->xwires[i].name, "contact_2");
    }
    m->n_cw = k;
    m->wire_msg = k;
    m->wires[k] = whole_line(d, OLE_ROLE_MESSENGER, OLE_WIRE_MESSENGER, &d->messenger, OLE_END_SUPPORT);
    wire_name(m->wires[k++].name, d->messenger_name, "messenger");
    for (int i = 0; i < d->n_xwires; i++) {
        const ole_xwire_def *x = &d->xwires[i];
        if (x->role == OLE_ROLE_AUXILIARY) {
            if (++n_aux > 1) return OLE_ERR(err, errlen, "more than one auxiliary messenger"), OLE_EINPUT;
            m->wires[k] = whole_line(d, OLE_ROLE_AUXILIARY, OLE_WIRE_EXTRA + i, &x->wire, OLE_END_ANCHORED);
            m->wires[k].height_m = x->height_m;
            wire_name(m->wires[k++].name, x->name, "auxiliary");
        } else if (x->role == OLE_ROLE_STITCH) {
            for (int s = 0; s < d->n_spans; s++) {
                if (!((d->spans[s].stitch_mask >> i) & 1u)) continue;
                int rc = stitch_fits(d, i, s, err, errlen);
                if (rc) return rc;
                double xs = mast_x(d, s);
                m->wires[k] = (ole_model_wire){ .role = OLE_ROLE_STITCH, .def = OLE_WIRE_EXTRA + i, .w = x->wire,
                                                .x0_m = xs - x->before_m, .x1_m = xs + x->after_m,
                                                .end = { OLE_END_CLAMPED, OLE_END_CLAMPED },
                                                .end_wire = { m->wire_msg, m->wire_msg }, .mast = s };
                wire_name(m->wires[k++].name, x->name, "stitch");
            }
        } else if (x->role != OLE_ROLE_CONTACT)
            return OLE_ERR(err, errlen, "extra wire %d: a messenger (there is one, catenary.messenger)", i + 1), OLE_EINPUT;
    }
    m->n_wires = k;
    return OLE_OK;
}

int ole_wire_of_def(const ole_model *m, int def, double x_m)
{
    for (int w = 0; w < m->n_wires; w++)
        if (m->wires[w].def == def && x_m >= m->wires[w].x0_m - 1e-9 && x_m <= m->wires[w].x1_m + 1e-9) return w;
    return -1;
}

int ole_model_wire_def(const ole_model *m, const char *name)
{
    if (!strcmp(name, "contact")) return OLE_WIRE_CONTACT;
    if (!strcmp(name, "messenger")) return OLE_WIRE_MESSENGER;
    for (int w = 0; w < m->n_wires; w++) if (!strcmp(m->wires[w].name, name)) return m->wires[w].def;
    return -1;
}

static int wire_of_role(const ole_model *m, int role)
{
    for (int w = 0; w < m->n_wires; w++) if (m->wires[w].role == role) return w;
    return -1;
}

static int count_droppers(const ole_model *m)
{
    const ole_desc *d = &m->desc;
    int n = 0;
    for (int s = 0; s < d->n_spans; s++) n += d->spans[s].n_droppers + d->spans[s].n_hangers;
    for (int w = 0; w < m->n_wires; w++)
        if (m->wires[w].role == OLE_ROLE_STITCH) n += d->xwires[m->wires[w].def - OLE_WIRE_EXTRA].n_droppers;
    return n;
}

typedef struct { ole_dropper d; int order; } keyed;

static int cmp_keyed(const void *a, const void *b)
{
    const keyed *p = a, *q = b;
    if (p->d.x_m != q->d.x_m) return p->d.x_m < q->d.x_m ? -1 : 1;
    return (p->order > q->order) - (p->order < q->order);
}

int ole_droppers_list(ole_model *m, char *err, size_t errlen)
{
    const ole_desc *d = &m->desc;
    int n = count_droppers(m), aux = wire_of_role(m, OLE_ROLE_AUXILIARY), nk = 0;
    keyed *k = calloc((size_t)(n ? n : 1), sizeof *k);
    m->droppers = calloc((size_t)(n ? n : 1), sizeof *m->droppers);
    if (!k || !m->droppers) { free(k); return OLE_ERR(err, errlen, "out of memory"), OLE_ENUM; }
    double x0 = 0.0;
    for (int s = 0; s < d->n_spans; s++) {
        const ole_span_def *sp = &d->spans[s];
        if (sp->n_hangers && aux < 0) {
            free(k);
            return OLE_ERR(err, errlen, "span %d has hangers but the catenary no auxiliary messenger", s + 1), OLE_EINPUT;
        }
        for (int j = 0; j < sp->n_droppers; j++, nk++)
            k[nk] = (keyed){ { .span = s, .k = j, .x_m = x0 + sp->dropper_x_m[j], .xs_m = sp->dropper_x_m[j],
                               .stiffness_N_m = d->dropper_stiffness_N_m, .missing = sp->dropper_missing[j],
                               .length_m = sp->dropper_len_m[j], .kind = OLE_DROPPER_SPAN,
                               .wire_lo = aux >= 0 ? aux : 0, .wire_up = m->wire_msg, .mast = -1,
                               .presag_m = sp->presag_m[j], .def = ole_span_dropper_def(d) }, nk };
        for (int j = 0; j < sp->n_hangers; j++, nk++) {
            const ole_dropper_def *hd = &d->xwires[m->wires[aux].def - OLE_WIRE_EXTRA].droppers;
            k[nk] = (keyed){ { .span = s, .k = j, .x_m = x0 + sp->hanger_x_m[j], .xs_m = sp->hanger_x_m[j],
                               .stiffness_N_m = hd->stiffness_N_m, .length_m = NAN, .kind = OLE_DROPPER_HANGER,
                               .wire_lo = 0, .wire_up = aux, .mast = -1,
                               .presag_m = ole_span_presag_m(sp, sp->hanger_x_m[j]), .def = *hd }, nk };
        }
        x0 += sp->length_m;
    }
    for (int w = 0; w < m->n_wires; w++) {
        const ole_model_wire *mw = &m->wires[w];
        if (mw->role != OLE_ROLE_STITCH) continue;
        const ole_xwire_def *x = &d->xwires[mw->def - OLE_WIRE_EXTRA];
        double xs = mast_x(d, mw->mast);
        for (int j = 0; j < x->n_droppers; j++, nk++) {
            int s = x->dropper_m[j] < 0 ? mw->mast - 1 : mw->mast;
            double xin = x->dropper_m[j] < 0 ? d->spans[s].length_m + x->dropper_m[j] : x->dropper_m[j];
            k[nk] = (keyed){ { .span = s, .k = j, .x_m = xs + x->dropper_m[j], .xs_m = xin,
                               .stiffness_N_m = x->droppers.stiffness_N_m, .length_m = NAN, .kind = OLE_DROPPER_STITCH,
                               .wire_lo = 0, .wire_up = w, .mast = mw->mast,
                               .presag_m = ole_span_presag_m(&d->spans[s], xin), .def = x->droppers }, nk };
        }
    }
    qsort(k, (size_t)nk, sizeof *k, cmp_keyed);
    for (int i = 0; i < nk; i++) m->droppers[i] = k[i].d;
    m->n_droppers = nk;
    free(k);
    return OLE_OK;
}

void ole_dropper_label(const ole_model *m, int i, char *buf, size_t n)
{
    const ole_dropper *dr = &m->droppers[i];
    snprintf(buf, n, "%s_%d_%d", ole_dropper_kind_name(dr->kind), dr->kind == OLE_DROPPER_STITCH ? dr->mast + 1 : dr->span + 1,
             dr->k + 1);
}
