/* static.c: static equilibrium of the catenary under gravity and tension.
 * Design stage (all droppers, intact line): every dropper's lower end is held at its wire's
 * designed height (the contact wire's: linear between the masts' designed contact heights, minus
 * pre-sag; an auxiliary messenger's: that plus its height above it), and the contact wire at its
 * steady arms; the reactions there are the dropper forces and steady-arm forces; those forces hang
 * on the droppers' upper wires (the messenger, a stitch wire, an auxiliary messenger), level by
 * level from the contact wire up, whose shapes give the dropper lengths L0 = (y_up - y_lo) - F/k.
 * Actual stage: with those lengths (and any faults) the full structure is solved with
 * tension-only droppers (active-set iteration).  Heights are absolute (m). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "base/error.h"
#include "model/mesh.h"
#include "model/assemble.h"
#include "numeric/linsolve.h"
#include "model/static.h"
#include "model/wires.h"
#include "model/random_geometry.h"

typedef struct {
    int64_t n;            /* full DOFs: 2 per node */
    ole_csc K, M;
    double *f;            /* loads (N) */
    double *y;            /* heights / rotations */
    double *R;            /* K y - f: reactions at prescribed DOFs */
    int *presc;           /* 1 = prescribed DOF */
    const int *tie;       /* per node: its clamp owner (ole_node.tie) */
    int *keep;            /* the free DOFs' numbers (-1 prescribed) and the factor of K on them, kept for */
    ole_klu *F;           /* the next solve with the same K and prescribed set (the design's later rounds) */
} sys_t;

/* full DOF of node i's vertical displacement (assemble.c): its clamp owner's */
static int64_t fu(const ole_model *m, int i) { return 2 * (int64_t)m->nodes[i].tie; }

static double mast_height(const ole_desc *d, int s)
{
    return s < d->n_spans ? d->spans[s].mast_height_m : d->last_mast_height_m;
}

/* designed contact-wire height at x of span s: the chord between the masts' designed contact
 * heights (ole_desc_contact_height_m) minus pre-sag */
static double contact_design_height(const ole_desc *d, int s, double x_in_span, double presag)
{
    double L = d->spans[s].length_m, a = x_in_span / L;
    return (1 - a) * ole_desc_contact_height_m(d, s) + a * ole_desc_contact_height_m(d, s + 1) - presag;
}

/* designed contact-wire height at mast s, with the height irregularity there (and the random
 * profile's when it is built into the design) */
static double contact_mast_height(const ole_model *m, int s)
{
    return ole_desc_contact_height_m(&m->desc, s) + ole_desc_irregularity_m(&m->desc, m->mast_x_m[s])
         + ole_rgeom_design_m(m, m->mast_x_m[s]);
}

/* as installed (the actual stage): mast s stands ole_rgeom_mast_dh_m high, and a construction
 * profile sets the contact wire's height at it */
static double installed_mast_dh(const ole_model *m, int s, int installed)
{
    return installed ? ole_rgeom_mast_dh_m(m, s) : 0.0;
}

static double installed_contact_dh(const ole_model *m, int s, int installed)
{
    return installed ? ole_rgeom_mast_dh_m(m, s) + ole_rgeom_installed_m(m, m->mast_x_m[s]) : 0.0;
}

/* y = solution with y[p] given at prescribed DOFs; R = K y - f (K's factor on the free DOFs kept in S:
 * a later call must have the same K and prescribed set) */
static int solve_prescribed(sys_t *S, char *err, size_t errlen)
{
    int first = !S->F;
    int *keep = first ? malloc(sizeof *keep * (size_t)S->n) : S->keep;
    double *b = malloc(sizeof *b * (size_t)S->n);
    ole_csc Kff = { 0 };
    ole_klu *F = S->F;
    int rc = OLE_ENUM;
    S->keep = keep;
    if (!keep || !b) { OLE_ERR(err, errlen, "out of memory"); goto done; }
    int64_t nf = 0;
    for (int64_t i = 0; i < S->n; i++) keep[i] = S->presc[i] ? -1 : (int)nf++;
    for (int64_t i = 0; i < S->n; i++) if (keep[i] >= 0) b[keep[i]] = S->f[i];
    for (int64_t j = 0; j < S->n; j++) {
        if (!S->presc[j]) continue;
        for (int64_t p = S->K.colptr[j]; p < S->K.colptr[j + 1]; p++) {
            int r = keep[S->K.rowind[p]];
            if (r >= 0) b[r] -= S->K.val[p] * S->y[j];
        }
    }
    if (first && ole_csc_sub(&S->K, keep, nf, &Kff)) { OLE_ERR(err, errlen, "out of memory"); goto done; }
    if (first && !(F = S->F = ole_klu_factor(&Kff, err, errlen))) goto done;
    if (ole_klu_solve(F, b, 1)) { OLE_ERR(err, errlen, "static solve failed"); goto done; }
    for (int64_t i = 0; i < S->n; i++) if (keep[i] >= 0) S->y[i] = b[keep[i]];
    for (int64_t i = 0; i < S->n; i += 2)   /* a clamped node: its owner's height (its own row is empty) */
        if (S->tie[i / 2] != i / 2) S->y[i] = S->y[2 * (int64_t)S->tie[i / 2]];
    ole_csc_mul(&S->K, S->y, S->R);
    for (int64_t i = 0; i < S->n; i++) S->R[i] -= S->f[i];
    rc = OLE_OK;
done:
    ole_csc_free(&Kff);
    free(b);
    return rc;
}

static void sys_free(sys_t *S)
{
    ole_csc_free(&S->K);
    ole_csc_free(&S->M);
    free(S->f);
    free(S->y);
    free(S->R);
    free(S->presc);
    free((void *)S->tie);
    free(S->keep);
    ole_klu_free(S->F);
    memset(S, 0, sizeof *S);
}

static int sys_init(sys_t *S, const ole_model *m, const unsigned char *on)
{
    memset(S, 0, sizeof *S);
    S->n = 2 * (int64_t)m->n_nodes;
    S->f = calloc((size_t)S->n, sizeof *S->f);
    S->y = calloc((size_t)S->n, sizeof *S->y);
    S->R = calloc((size_t)S->n, sizeof *S->R);
    S->presc = calloc((size_t)S->n, sizeof *S->presc);
    S->tie = NULL;
    if (!S->f || !S->y || !S->R || !S->presc) return OLE_ENUM;
    int *tie = malloc(sizeof *tie * (size_t)(m->n_nodes ? m->n_nodes : 1));
    if (!tie) return OLE_ENUM;
    for (int i = 0; i < m->n_nodes; i++) {
        tie[i] = m->nodes[i].tie;
        if (tie[i] != i) S->presc[2 * i] = 1;   /* an empty row: held at 0, then its owner's height */
    }
    S->tie = tie;
    return ole_assemble_full(m, on, 0, &S->K, NULL, S->f);   /* the statics need no mass matrix */
}

/* designed height of an anchored wire end at mast s (0 or the last): the contact wires' designed contact
 * height there (with its irregularity; installed: with the mast's construction errors), an auxiliary
 * messenger's its height above the designed chord (installed: the mast's error) */
static double anchor_height(const ole_model *m, int w, int s, int installed)
{
    const ole_model_wire *mw = &m->wires[w];
    if (mw->role == OLE_ROLE_AUXILIARY)
        return ole_desc_contact_height_m(&m->desc, s) + mw->height_m + installed_mast_dh(m, s, installed);
    return contact_mast_height(m, s) + installed_contact_dh(m, s, installed);
}

/* prescribe the supports both stages share: anchored wire ends, fixed messenger supports;
 * add the reference loads of the support springs (k * support height); installed: the actual
 * stage, with the masts' construction errors */
static void prescribe_supports(sys_t *S, const ole_model *m, int installed)
{
    const ole_desc *d = &m->desc;
    for (int w = 0; w < m->n_wires; w++)
        for (int e = 0; e < 2; e++) {
            const ole_model_wire *mw = &m->wires[w];
            if (mw->end[e] != OLE_END_ANCHORED) continue;
            int nd = e ? mw->end_node - 1 : mw->first;
            S->presc[fu(m, nd)] = 1;
            S->y[fu(m, nd)] = anchor_height(m, w, e ? d->n_spans : 0, installed);
        }
    for (int s = 0; s < m->n_masts; s++) {
        int nm = ole_mesh_find_node(m, m->wire_msg, m->mast_x_m[s]);
        double hm = mast_height(d, s) + installed_mast_dh(m, s, installed);
        if (d->messenger_support_stiffness_N_m > 0) {
            S->f[2 * nm] += d->messenger_support_stiffness_N_m * hm;
        } else {
            S->presc[2 * nm] = 1;
            S->y[2 * nm] = hm;
        }
        if (s > 0 && s + 1 < m->n_masts)   /* steady-arm spring acts about the designed height */
            S->f[2 * m->mast_node_c[s]] += d->steady_arm_stiffness_N_m * (contact_mast_height(m, s)
                                                                          + installed_contact_dh(m, s, installed));
    }
}

/* designed height of dropper dr's lower end: its lower wire's profile there (the error of the
 * contact wire's height is built into the lengths of the droppers that hold it) */
static double lower_design_height(const ole_model *m, const ole_dropper *dr)
{
    const ole_desc *d = &m->desc;
    const ole_model_wire *w = &m->wires[dr->wire_lo];
    double h = contact_design_height(d, dr->span, dr->xs_m, dr->presag_m);
    return w->role == OLE_ROLE_AUXILIARY ? h + w->height_m
         : h + ole_desc_irregularity_m(d, dr->x_m) + ole_rgeom_design_m(m, dr->x_m);
}

/* each wire's level: 0 for the contact wires, one more than the highest wire hanging from it */
static int wire_levels(const ole_model *m, int *level)
{
    int top = 0;
    for (int w = 0; w < m->n_wires; w++) level[w] = 0;
    for (int pass = 0, changed = 1; changed && pass <= m->n_wires; pass++) {
        changed = 0;
        for (int i = 0; i < m->n_droppers; i++) {
            const ole_dropper *dr = &m->droppers[i];
            if (level[dr->wire_up] < level[dr->wire_lo] + 1) { level[dr->wire_up] = level[dr->wire_lo] + 1; changed = 1; }
        }
    }
    for (int w = 0; w < m->n_wires; w++) if (level[w] > top) top = level[w];
    return top;
}

/* " wire" after a wire's name in a message, but for the messenger */
static const char *wire_word(const ole_model *m, int w) { return strcmp(m->wires[w].name, "messenger") ? " wire" : ""; }

/* design stage: dropper forces and lengths, steady-arm forces.  A round per level: the solve gives the
 * forces of the droppers whose lower wire is of that level (every load on that wire is hung by then),
 * which are hung on their upper wires for the next; the last solve gives the upper wires' shapes. */
static int design(ole_model *m, char *err, size_t errlen)
{
    const ole_desc *d = &m->desc;
    sys_t S;
    int *level = malloc(sizeof *level * (size_t)(m->n_wires ? m->n_wires : 1));
    int rc = level ? sys_init(&S, m, NULL) : OLE_ENUM;
    if (rc) { OLE_ERR(err, errlen, "out of memory"); if (!level) return rc; goto done; }
    int top = wire_levels(m, level);
    prescribe_supports(&S, m, 0);
    for (int s = 1; s + 1 < m->n_masts; s++) {
        int c = m->mast_node_c[s];
        S.presc[2 * c] = 1;
        S.y[2 * c] = contact_mast_height(m, s);
    }
    for (int i = 0; i < m->n_droppers; i++) {
        ole_dropper *dr = &m->droppers[i];
        S.presc[fu(m, dr->node_c)] = 1;
        S.y[fu(m, dr->node_c)] = lower_design_height(m, dr);
    }
    for (int r = 0; r < top; r++) {
        if ((rc = solve_prescribed(&S, err, errlen))) goto done;
        for (int i = 0; i < m->n_droppers; i++) {       /* hang the dropper forces on their upper wires */
            ole_dropper *dr = &m->droppers[i];
            if (level[dr->wire_lo] != r) continue;
            dr->static_force_N = S.R[fu(m, dr->node_c)];
            S.f[fu(m, dr->node_m)] -= dr->static_force_N;
        }
        if (r == 0) for (int s = 1; s + 1 < m->n_masts; s++) m->steady_arm_force_N[s] = S.R[2 * m->mast_node_c[s]];
    }
    if ((rc = solve_prescribed(&S, err, errlen))) goto done;
    m->warn_compression = 0;
    m->compression_dropper = -1;
    m->compression_N = 0.0;
    for (int i = 0; i < m->n_droppers; i++) {
        ole_dropper *dr = &m->droppers[i];
        dr->static_len_m = S.y[fu(m, dr->node_m)] - S.y[fu(m, dr->node_c)];
        if (!isfinite(dr->static_force_N) || !isfinite(dr->static_len_m)) {
            OLE_ERR(err, errlen, "static equilibrium: non-finite force or length of %s %d of span %d "
                    "(x = %.3f m): the model's numbers are out of any usable range", ole_dropper_kind_name(dr->kind),
                    dr->k + 1, dr->span + 1, dr->x_m);
            rc = OLE_ENUM;
            goto done;
        }
        if (dr->static_force_N < 0) {
            m->warn_compression++;
            if (-dr->static_force_N > m->compression_N) { m->compression_N = -dr->static_force_N; m->compression_dropper = i; }
        }
        double EA = dr->def.axial_stiffness_N;   /* > 0: k = EA / L0, so L = L0 (1 + F / EA) */
        double L0 = EA > 0 ? dr->static_len_m / (1.0 + dr->static_force_N / EA)
                           : dr->static_len_m - dr->static_force_N / dr->stiffness_N_m;
        if (dr->kind != OLE_DROPPER_SPAN || isnan(d->spans[dr->span].dropper_len_m[dr->k])) dr->length_m = L0;
        if (!(dr->length_m > 0)) {
            OLE_ERR(err, errlen, "static equilibrium: %s %d of span %d (x = %.3f m) gets an unstretched length "
                    "of %g m: the %s%s is not above the %s%s there (check the heights: mast_height_m, "
                    "encumbrance_m, contact_height_m, pre-sag)", ole_dropper_kind_name(dr->kind), dr->k + 1, dr->span + 1,
                    dr->x_m, dr->length_m, m->wires[dr->wire_up].name, wire_word(m, dr->wire_up),
                    m->wires[dr->wire_lo].name, wire_word(m, dr->wire_lo));
            rc = OLE_EINPUT;
            goto done;
        }
        if (EA > 0) dr->stiffness_N_m = EA / dr->length_m;
    }
    if (m->rg) memcpy(m->y_static, S.y, sizeof *S.y * (size_t)S.n);   /* the design's shape: ole_rgeom_install_droppers */
done:
    sys_free(&S);
    free(level);
    return rc;
}

/* actual stage: given dropper lengths, solve with tension-only droppers */
static int actual(ole_model *m, char *err, size_t errlen)
{
    const ole_desc *d = &m->desc;
    unsigned char *on = malloc((size_t)(m->n_droppers ? m->n_droppers : 1));
    sys_t S = { 0 };
    int rc = OLE_ENUM, iter;
    if (!on) { OLE_ERR(err, errlen, "out of memory"); return rc; }
    for (int i = 0; i < m->n_droppers; i++) on[i] = !m->droppers[i].missing;
    for (iter = 0; iter < 100; iter++) {
        sys_free(&S);
        if (sys_init(&S, m, on)) { OLE_ERR(err, errlen, "out of memory"); goto done; }
        prescribe_supports(&S, m, 1);
        for (int s = 1; s + 1 < m->n_masts; s++) S.f[2 * m->mast_node_c[s]] += m->steady_arm_force_N[s];
        for (int i = 0; i < m->n_droppers; i++) {
            const ole_dropper *dr = &m->droppers[i];
            double kL = on[i] ? dr->stiffness_N_m * dr->length_m : 0.0;
            S.f[fu(m, dr->node_c)] -= kL;
            S.f[fu(m, dr->node_m)] += kL;
        }
        if (solve_prescribed(&S, err, errlen)) goto done;
        int changed = 0;
        for (int i = 0; i < m->n_droppers; i++) {
            const ole_dropper *dr = &m->droppers[i];
            if (dr->missing) continue;
            double stretch = S.y[fu(m, dr->node_m)] - S.y[fu(m, dr->node_c)] - dr->length_m;
            unsigned char want = stretch > 0;
            if (want != on[i]) { on[i] = want; changed = 1; }
        }
        if (!changed) break;
    }
    if (iter == 100) { OLE_ERR(err, errlen, "static equilibrium: the set of slack droppers does not settle"); goto done; }
    for (int64_t i = 0; i < S.n; i++)
        if (!isfinite(S.y[i])) {
            const ole_node *nd = &m->nodes[i / 2];
            OLE_ERR(err, errlen, "static equilibrium: non-finite %s of the %s wire at x = %.3f m: the model's "
                    "numbers are out of any usable range", i % 2 ? "slope" : "height", m->wires[nd->wire].name, nd->x_m);
            goto done;
        }
    memcpy(m->y_static, S.y, sizeof *S.y * (size_t)S.n);
    for (int i = 0; i < m->n_droppers; i++) {
        ole_dropper *dr = &m->droppers[i];
        dr->static_len_m = S.y[fu(m, dr->node_m)] - S.y[fu(m, dr->node_c)];
        dr->static_force_N = dr->missing ? 0.0 : fmax(0.0, dr->stiffness_N_m * (dr->static_len_m - dr->length_m));
    }
    for (int s = 0; s < m->n_masts; s++) {   /* messenger support reactions */
        int nm = ole_mesh_find_node(m, m->wire_msg, m->mast_x_m[s]);
        double ks = d->messenger_support_stiffness_N_m;
        m->support_reaction_N[s] = ks > 0 ? ks * (mast_height(d, s) + installed_mast_dh(m, s, 1) - S.y[2 * nm]) : S.R[2 * nm];
    }
    m->contact_end_reaction_N[0] = S.R[2 * m->mast_node_c[0]];
    m->contact_end_reaction_N[1] = S.R[2 * m->mast_node_c[m->n_masts - 1]];
    for (int w = 0; w < m->n_wires; w++)
        for (int e = 0; e < 2; e++) {
            const ole_model_wire *mw = &m->wires[w];
            m->end_reaction_N[2 * w + e] = mw->end[e] == OLE_END_ANCHORED ? S.R[fu(m, e ? mw->end_node - 1 : mw->first)] : 0.0;
        }
    rc = OLE_OK;
done:
    sys_free(&S);
    free(on);
    return rc;
}

int ole_static_solve(ole_model *m, char *err, size_t errlen)
{
    /* dropper self weight depends on the dropper lengths: design twice */
    for (int i = 0; i < m->n_droppers; i++) m->droppers[i].static_len_m = m->desc.encumbrance_m;
    int rc = design(m, err, errlen);
    int heavy = 0;
    for (int i = 0; i < m->n_droppers; i++) heavy |= m->droppers[i].def.mass_kg_m > 0;
    if (!rc && heavy) rc = design(m, err, errlen);
    if (!rc) rc = ole_rgeom_install_droppers(m, err, errlen);   /* the line as built (random_geometry.c) */
    if (!rc) rc = actual(m, err, errlen);
    return rc;
}
