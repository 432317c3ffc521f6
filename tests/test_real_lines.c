/* test_real_lines.c: real lines (docs/real-lines.md) against closed
 * forms and stated figures: the messenger of a span with unequal masts hangs
 * on the catenary curve y = c0 + (T/w) cosh(w (x - x0) / T) through its two
 * supports (within the small-slope error of the FE); the static equilibrium
 * (actual stage) reproduces a designed pre-sag and a contact-wire height
 * irregularity at every dropper, and the contact law sees the irregularity;
 * droppers given by EA get k = EA / L0; a missing dropper raises the static
 * elasticity at its place; the trailing pantograph of a pair 200 m apart sees
 * a higher sigma than the leading one (reference case, 300 km/h); a three-mass
 * pantograph on a rigid wire oscillates at the roots of det(K - w^2 M) = 0. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "test.h"
#include "fixtures.h"
#include "system/system.h"

static double contact_height(const ole_model *m, const ole_dropper *dr) { return m->y_static[2 * dr->node_c]; }

/* ---------------------------------------------------------------- catenary curve */
/* One 60 m span, masts at 6.5 and 7.5 m, no droppers: the messenger carries its own
 * weight w = rho g.  Closed form through (0, h0) and (L, h1), a = T / w (T the
 * horizontal tension, constant along the span):
 *   x0 = L/2 - a asinh((h1 - h0) / (2 a sinh(L / (2a)))),  c0 = h0 - a cosh(x0 / a).
 * The FE is the small-slope theory T y'' = w, whose exact solution (the parabola
 * h0 + (h1 - h0) x / L - w x (L - x) / (2T)) the Hermite elements reproduce at the
 * nodes; the catenary differs from it by ~ (w / T) (y'^2 / 2) L^2 / 8 ~ 0.1 mm here. */
TEST(real_messenger_catenary_unequal_masts)
{
    ole_desc d;
    fx_reference_spans(&d, 1);
    const double L = 60, h0 = 6.5, h1 = 7.5;
    d.spans[0].n_droppers = 0;
    d.spans[0].mast_height_m = h0;
    d.last_mast_height_m = h1;
    d.messenger.EI_Nm2 = 1e-3;      /* bending length sqrt(EI / T) = 0.25 mm */
    ole_model *m = fx_compile(&d);
    if (!m) { CHECK(0); ole_desc_free(&d); return; }
    double T = d.messenger.tension_N, w = d.messenger.mass_kg_m * d.gravity_m_s2, a = T / w;
    double x0 = L / 2 - a * asinh((h1 - h0) / (2 * a * sinh(L / (2 * a)))), c0 = h0 - a * cosh(x0 / a);
    double e_cat = 0, e_par = 0, sag = 0;
    int n = 0;
    for (int i = m->n_nodes_c; i < m->n_nodes; i++) {
        double x = m->nodes[i].x_m, y = m->y_static[2 * i];
        double yc = c0 + a * cosh((x - x0) / a);
        double yp = h0 + (h1 - h0) * x / L - w * x * (L - x) / (2 * T);
        e_cat = fmax(e_cat, fabs(y - yc));
        e_par = fmax(e_par, fabs(y - yp));
        sag = fmax(sag, h0 + (h1 - h0) * x / L - y);
        n++;
    }
    CHECK(n > 100);
    CHECK_CLOSE(sag, w * L * L / (8 * T), 1e-6);   /* the mid-span sag below the chord, 0.295 m */
    CHECK(e_par < 1e-6);                            /* the FE is exact small-slope theory */
    CHECK(e_cat < 2e-4);                            /* and within the expected ~0.1 mm of the catenary */
    CHECK(e_cat > 2e-5);                            /* which it is not exactly: the difference is the slope term */
    NOTE("messenger, 60 m span, masts 6.5 / 7.5 m, sag %.1f mm: max |FE - catenary| = %.3f mm, "
         "|FE - parabola| = %.1e mm over %d nodes", sag * 1e3, e_cat * 1e3, e_par * 1e3, n);
    ole_model_free(m);
    ole_desc_free(&d);
}

/* ---------------------------------------------------------------- pre-sag */
/* the actual-stage equilibrium (tension-only droppers with the computed lengths)
 * puts the contact wire at the designed height at every dropper */
static double presag_error(const ole_model *m, int *n_taut)
{
    const ole_desc *d = &m->desc;
    double e = 0;
    *n_taut = 0;
    for (int i = 0; i < m->n_droppers; i++) {
        const ole_dropper *dr = &m->droppers[i];
        const ole_span_def *sp = &d->spans[dr->span];
        double xs = sp->dropper_x_m[dr->k], Ls = sp->length_m, s0 = sp->mast_height_m;
        double s1 = dr->span + 1 < d->n_spans ? d->spans[dr->span + 1].mast_height_m : d->last_mast_height_m;
        double design = (1 - xs / Ls) * s0 + xs / Ls * s1 - d->encumbrance_m - sp->presag_m[dr->k]
                      + ole_desc_irregularity_m(d, dr->x_m);
        e = fmax(e, fabs(contact_height(m, dr) - design));
        *n_taut += dr->static_force_N > 0;
    }
    return e;
}

TEST(real_presag_reproduced)
{
    ole_desc d;
    char err[OLE_ERRLEN];
    int taut;
    /* the reference spans with a parabolic pre-sag of span / 1000 (60 mm at mid-span) */
    fx_reference(&d);
    for (int s = 0; s < d.n_spans; s++)
        for (int k = 0; k < d.spans[s].n_droppers; k++) {
            double x = d.spans[s].dropper_x_m[k] / d.spans[s].length_m;
            d.spans[s].presag_m[k] = 4 * 0.001 * d.spans[s].length_m * x * (1 - x);
        }
    ole_model *m = fx_compile(&d);
    if (!m) { CHECK(0); ole_desc_free(&d); return; }
    double e1 = presag_error(m, &taut);
    CHECK(e1 < 1e-4);
    CHECK(taut == m->n_droppers);
    CHECK_CLOSE(contact_height(m, &m->droppers[4 * 9 + 4]), 5.3 - 0.06, 1e-4);   /* span 5, mid-span */
    NOTE("reference spans, pre-sag span/1000: max |contact height - design| = %.2e mm at %d droppers",
         e1 * 1e3, m->n_droppers);
    ole_model_free(m);
    ole_desc_free(&d);

    /* the benchmark-like model: a pre-sag table, dropper and clamp masses, droppers by EA,
     * steady-arm and messenger-support springs */
    if (ole_desc_load("models/benchmark2015_like.yaml", NULL, 0, &d, err, sizeof err)) {
        printf("    %s\n", err);
        CHECK(0);
        return;
    }
    d.element_max_m = 0.5;
    m = fx_compile(&d);
    if (!m) { CHECK(0); ole_desc_free(&d); return; }
    double e2 = presag_error(m, &taut), kmin = INFINITY, kmax = 0, kerr = 0;
    CHECK(e2 < 1e-4);
    CHECK(taut == m->n_droppers);
    for (int i = 0; i < m->n_droppers; i++) {
        const ole_dropper *dr = &m->droppers[i];
        kmin = fmin(kmin, dr->stiffness_N_m);
        kmax = fmax(kmax, dr->stiffness_N_m);
        kerr = fmax(kerr, fabs(dr->stiffness_N_m * dr->length_m / d.dropper_axial_stiffness_N - 1));
        /* the stretched length is L0 (1 + F / EA) */
        kerr = fmax(kerr, fabs(dr->static_len_m / (dr->length_m * (1 + dr->static_force_N / d.dropper_axial_stiffness_N)) - 1));
    }
    CHECK(kerr < 1e-9);
    CHECK(kmin > 1.5e5 && kmax < 3e5);
    NOTE("benchmark-like: max |contact height - design| = %.2e mm at %d droppers; EA / L0 from %.0f to %.0f N/m",
         e2 * 1e3, m->n_droppers, kmin, kmax);
    ole_model_free(m);
    ole_desc_free(&d);
}

/* ---------------------------------------------------------------- irregularity */
/* a 20 mm bump (triangle 250 - 270 - 290 m) of the contact-wire height: the static
 * solution holds the wire 20 mm higher at 270 m (dropper lengths follow), and the
 * contact law's static height term sees it: a head kept at its static height has
 * 20 mm less penetration there */
TEST(real_irregularity_in_statics_and_contact)
{
    ole_desc d;
    fx_reference(&d);
    static double xi[3] = { 250, 270, 290 }, hi[3] = { 0, 0.020, 0 };
    d.n_irreg = 3;
    d.irreg_x_m = xi;
    d.irreg_h_m = hi;
    CHECK_CLOSE(ole_desc_irregularity_m(&d, 263.5), 0.0135, 1e-12);
    CHECK(ole_desc_irregularity_m(&d, 249.9) == 0 && ole_desc_irregularity_m(&d, 290.1) == 0);
    ole_model *m = fx_compile(&d);
    d.n_irreg = 0;
    d.irreg_x_m = d.irreg_h_m = NULL;   /* static arrays: not for ole_desc_free */
    ole_model *m0 = fx_compile(&d);
    if (!m || !m0) { CHECK(0); ole_model_free(m); ole_model_free(m0); ole_desc_free(&d); return; }
    int taut;
    double e = presag_error(m, &taut), lift = 0, far = 0;
    CHECK(e < 1e-4);
    for (int i = 0; i < m->n_droppers; i++) {
        double dy = contact_height(m, &m->droppers[i]) - contact_height(m0, &m0->droppers[i]);
        if (fabs(m->droppers[i].x_m - 270) < 1e-9) lift = dy;
        if (m->droppers[i].x_m < 240 || m->droppers[i].x_m > 300) far = fmax(far, fabs(dy));
    }
    CHECK_CLOSE(lift, 0.020, 1e-4);
    CHECK(far < 1e-4);
    CHECK(m->droppers[4 * 9 + 4].length_m < m0->droppers[4 * 9 + 4].length_m - 0.019);   /* a shorter dropper */
    /* contact penetration with every DOF at its static value */
    ole_run_opts o;
    ole_system s, s0;
    char err[OLE_ERRLEN];
    ole_run_opts_default(&d, &o);
    o.speed_kmh = 300;
    if (ole_system_init(&s, m, &o, err, sizeof err) || ole_system_init(&s0, m0, &o, err, sizeof err)) {
        printf("    %s\n", err);
        CHECK(0);
    } else {
        double *y = calloc((size_t)s.N, sizeof *y), t = 270 / (300 / 3.6);
        ole_contact c, c0;
        ole_system_contact(&s, 0, t, y, &c);
        ole_system_contact(&s0, 0, t, y, &c0);
        CHECK_CLOSE(c.x_m, 270, 1e-9);
        CHECK_CLOSE(c0.pen_m - c.pen_m, 0.020, 1e-4);
        CHECK(c.force_N == 0 && c0.force_N > 100);   /* 120 N / 50 kN/m = 2.4 mm < 20 mm: the head would lose contact */
        NOTE("20 mm bump at 270 m: static contact height +%.3f mm, dropper 5.5 %.4f -> %.4f m, "
             "penetration of a static head %.2f -> %.2f mm", lift * 1e3, m0->droppers[40].length_m,
             m->droppers[40].length_m, c0.pen_m * 1e3, c.pen_m * 1e3);
        free(y);
    }
    ole_system_free(&s);
    ole_system_free(&s0);
    ole_model_free(m);
    ole_model_free(m0);
    ole_desc_free(&d);
}

/* ---------------------------------------------------------------- missing dropper */
TEST(real_missing_dropper_raises_elasticity)
{
    ole_desc d;
    char err[OLE_ERRLEN];
    fx_reference(&d);
    ole_model *m0 = fx_compile(&d);
    d.spans[4].dropper_missing[4] = 1;    /* dropper 5 of span 5, x = 270 m */
    ole_model *m1 = fx_compile(&d);
    if (!m0 || !m1) { CHECK(0); ole_model_free(m0); ole_model_free(m1); ole_desc_free(&d); return; }
    double x[3] = { 270, 276.5, 90 }, e0[3], e1[3], xo;
    int n;
    for (int i = 0; i < 3; i++) {
        int rc = ole_elasticity(m0, x[i], x[i], 1, 100, &xo, &e0[i], 1, &n, err, sizeof err)
              || ole_elasticity(m1, x[i], x[i], 1, 100, &xo, &e1[i], 1, &n, err, sizeof err);
        if (rc) { printf("    %s\n", err); CHECK(0); }
    }
    CHECK(e1[0] > 1.1 * e0[0]);               /* at the missing dropper */
    CHECK(e1[1] > e0[1]);                     /* and at its neighbour */
    CHECK_CLOSE(e1[2] / e0[2], 1.0, 0.01);    /* three spans away: unchanged */
    /* the static contact wire sags there: the missing dropper's load moves to its neighbours */
    const ole_dropper *dr0 = &m0->droppers[40], *dr1 = &m1->droppers[40];
    CHECK(dr1->missing && dr1->static_force_N == 0);
    CHECK(contact_height(m1, dr1) < contact_height(m0, dr0) - 1e-3);
    NOTE("static elasticity at 270 m: %.4f mm/N intact, %.4f mm/N without dropper 5 of span 5 (x %.2f); "
         "at 276.5 m %.4f -> %.4f; at 90 m %.4f -> %.4f mm/N; the wire sags %.1f mm there",
         e0[0] * 1e3, e1[0] * 1e3, e1[0] / e0[0], e0[1] * 1e3, e1[1] * 1e3, e0[2] * 1e3, e1[2] * 1e3,
         (contact_height(m0, dr0) - contact_height(m1, dr1)) * 1e3);
    ole_model_free(m0);
    ole_model_free(m1);
    ole_desc_free(&d);
}

/* ---------------------------------------------------------------- two pantographs */
/* the reference case at 300 km/h with a second, identical pantograph 200 m behind;
 * the leader runs 0 - 600 m, the trailing one -200 - 400 m (off the line the wire is
 * rigid), so both cross the window 240 - 360 m.  Newmark, 1 ms, 0.5 m elements. */
TEST(real_trailing_pantograph_higher_sigma)
{
    ole_desc d;
    char err[OLE_ERRLEN];
    fx_reference(&d);
    d.n_panto = 2;
    d.panto[1] = d.panto[0];
    d.panto[1].offset_m = 200;
    ole_model *m = fx_compile(&d);
    if (!m) { CHECK(0); ole_desc_free(&d); return; }
    ole_run_opts o;
    ole_results r;
    ole_run_opts_default(&d, &o);
    o.speed_kmh = 300;
    o.integrator = OLE_INT_NEWMARK;
    o.newmark_dt_s = 1e-3;
    int rc = ole_simulate(m, &o, &r, err, sizeof err);
    if (!rc) rc = ole_postprocess(m, &r, err, sizeof err);
    if (rc) { printf("    %s\n", err); CHECK(0); ole_model_free(m); ole_desc_free(&d); return; }
    const ole_force_stats *a = &r.stats[0], *b = &r.stats[1];
    CHECK(a->n > 1000 && b->n > 1000);
    CHECK_CLOSE(a->mean_N, 120, 6);
    CHECK_CLOSE(b->mean_N, 120, 6);
    CHECK(b->std_N > 1.2 * a->std_N);
    NOTE("300 km/h, 200 m apart: leading mean %.1f N, sigma %.2f N, min %.1f N, loss %.2f %%; "
         "trailing mean %.1f N, sigma %.2f N, min %.1f N, loss %.2f %%",
         a->mean_N, a->std_N, a->min_N, a->loss_pct, b->mean_N, b->std_N, b->min_N, b->loss_pct);
    ole_results_free(&r);
    ole_model_free(m);
    ole_desc_free(&d);
}

/* ---------------------------------------------------------------- three-mass pantograph */
/* eigenvalues of the tridiagonal pencil (K, M) below lam: the negative pivots of K - lam M */
static int below(const double *kd, const double *ko, const double *mm, int n, double lam)
{
    int neg = 0;
    double p = 0;
    for (int i = 0; i < n; i++) {
        p = kd[i] - lam * mm[i] - (i ? ko[i - 1] * ko[i - 1] / p : 0);
        if (p == 0) p = -1e-300;
        neg += p < 0;
    }
    return neg;
}

/* roots w_i (rad/s) of det(K - w^2 M) = 0 for the chain head - ... - base on the contact spring */
static void chain_omegas(const ole_panto_def *p, double kc, double *w)
{
    int n = p->n_masses;
    double kd[OLE_MAX_PMASS], ko[OLE_MAX_PMASS], hi = 0;
    for (int i = 0; i < n; i++) {
        kd[i] = (i ? p->k_N_m[i - 1] : kc) + p->k_N_m[i];
        ko[i] = -p->k_N_m[i];
        hi = fmax(hi, 2 * kd[i] / p->mass_kg[i]);    /* Gershgorin */
    }
    for (int j = 0; j < n; j++) {                      /* bisection on the Sturm count */
        double lo = 0, up = hi;
        for (int it = 0; it < 200; it++) {
            double mid = 0.5 * (lo + up);
            if (below(kd, ko, p->mass_kg, n, mid) > j) up = mid; else lo = mid;
        }
        w[j] = sqrt(0.5 * (lo + up));
    }
}

TEST(real_three_mass_pantograph_frequencies)
{
    ole_desc d;
    ole_results r;
    char err[OLE_ERRLEN];
    const double duration = 10.0, kmh = 1e-4;     /* the contact point stays at the pinned line end */
    fx_reference_spans(&d, 1);
    d.start_x_m = 0;
    d.speed_kmh = kmh;
    d.end_x_m = kmh / 3.6 * duration;
    ole_panto_def *p = &d.panto[0];               /* the benchmark-like pantograph, head first, undamped */
    *p = (ole_panto_def){ .n_masses = 3, .mass_kg = { 7.5, 9.0, 6.0 }, .k_N_m = { 7000, 15500, 160 },
                          .static_force_N = 169, .static_force_mass = 2, .contact_stiffness_N_m = 5e4 };
    ole_model *m = fx_compile(&d);
    if (!m) { CHECK(0); ole_desc_free(&d); return; }
    ole_run_opts o;
    ole_run_opts_default(&d, &o);
    o.allow_short_window = 1;   /* a short run from rest: the window is not its subject */
    o.panto_z0_m = 1e-3;                          /* every mass 1 mm up: 50 N more contact force, kept */
    o.rtol = 1e-8;
    o.atol_m = 1e-10;
    if (ole_simulate(m, &o, &r, err, sizeof err)) { printf("    %s\n", err); CHECK(0); ole_model_free(m); ole_desc_free(&d); return; }
    double w[3], f[3], fa[3], emax = 0, fc_min = INFINITY;
    chain_omegas(p, p->contact_stiffness_N_m, w);
    size_t n = r.n_samples;
    double *x = malloc(sizeof *x * n);
    for (size_t k = 0; k < n; k++) { x[k] = r.force_N[k]; fc_min = fmin(fc_min, r.force_N[k]); }
    fx_hann_detrend(x, n);
    fx_spectral_peaks(x, n, r.sample_hz, 0.2, 50.0, 3, f);
    for (int j = 0; j < 3; j++) {
        fa[j] = w[j] / (2 * OLE_PI);
        emax = fmax(emax, fabs(f[j] / fa[j] - 1));
    }
    CHECK(fc_min > 0);                            /* contact kept: the system stays linear */
    CHECK(emax < 1e-4);
    NOTE("undamped three-mass chain on kc: f = %.5f, %.5f, %.5f Hz; det(K - w^2 M) = 0: %.5f, %.5f, %.5f Hz "
         "(max rel. error %.1e)", f[0], f[1], f[2], fa[0], fa[1], fa[2], emax);
    free(x);
    ole_results_free(&r);
    ole_model_free(m);
    ole_desc_free(&d);
}

/* ---------------------------------------------------------------- designed contact heights */
/* The designed contact-wire height at a mast (catenary.spans[].contact_height_m,
 * catenary.last_contact_height_m): the reference spans with the last mast's contact height
 * raised by 0.5 m (a wire rising to its anchor, as in an overlap) and mast 5's by 0.2 m (an
 * inner mast: its steady arm holds it there).  Closed form of the design: between masts s and
 * s + 1 the height is the chord (1 - a) h_s + a h_{s+1}, a = x / L, with h_s = 5.3 m (6.5 m
 * mast - 1.2 m encumbrance) except h_5 = 5.5 m and h_10 = 5.8 m; no pre-sag.  The actual
 * stage (tension-only droppers with the computed lengths) must put the wire there. */
static double design_height(int mast)
{
    return 6.5 - 1.2 + (mast == 10 ? 0.5 : mast == 5 ? 0.2 : 0.0);
}

TEST(real_contact_height_profile)
{
    ole_desc d;
    char err[OLE_ERRLEN];
    const char *sets[] = { "catenary.last_contact_height_m=5.8", "simulation.element_max_m=0.5" };
    if (ole_desc_load("models/en50318_2002.yaml", sets, 2, &d, err, sizeof err)) { printf("    %s\n", err); CHECK(0); return; }
    CHECK_CLOSE(d.last_contact_lift_m, 0.5, 1e-15);
    d.spans[5].contact_lift_m = 0.2;   /* the file's spans are one item repeated: set mast 5 on the description */
    ole_model *m = fx_compile(&d);
    if (!m) { CHECK(0); ole_desc_free(&d); return; }
    double e = 0, em = 0;
    int taut = 0;
    for (int i = 0; i < m->n_droppers; i++) {
        const ole_dropper *dr = &m->droppers[i];
        double a = d.spans[dr->span].dropper_x_m[dr->k] / d.spans[dr->span].length_m;
        double design = (1 - a) * design_height(dr->span) + a * design_height(dr->span + 1);
        e = fmax(e, fabs(contact_height(m, dr) - design));
        taut += dr->static_force_N > 0;
    }
    for (int s = 0; s < m->n_masts; s++)
        em = fmax(em, fabs(m->y_static[2 * m->mast_node_c[s]] - design_height(s)));
    CHECK(e < 1e-3 && em < 1e-3);
    CHECK(taut == m->n_droppers);
    CHECK_CLOSE(ole_desc_contact_height_m(&d, 10), 5.8, 1e-15);
    CHECK_CLOSE(ole_desc_contact_height_m(&d, 5), 5.5, 1e-15);
    CHECK(ole_desc_contact_height_m(&d, 4) == 6.5 - 1.2);
    NOTE("last mast +0.5 m, mast 5 +0.2 m: max |contact height - design| = %.2e mm at %d droppers, %.2e mm at %d masts",
         e * 1e3, m->n_droppers, em * 1e3, m->n_masts);
    ole_model_free(m);
    ole_desc_free(&d);
    /* a contact height 5 cm below the messenger's support: the messenger sags below the wire in the
     * span (droppers of length <= 0): bad input, named */
    const char *high[] = { "catenary.last_contact_height_m=6.45", "simulation.element_max_m=0.5" };
    CHECK(ole_desc_load("models/en50318_2002.yaml", high, 2, &d, err, sizeof err) == OLE_OK);
    m = NULL;
    CHECK(ole_model_compile(&d, &m, err, sizeof err) == OLE_EINPUT && m == NULL);
    CHECK(strstr(err, "of span 10") && strstr(err, "the messenger is not above the contact wire"));
    ole_desc_free(&d);
}

/* the keys given explicitly with their default values (mast_height_m - encumbrance_m) change
 * nothing, bit for bit: dropper lengths and the whole static state */
TEST(real_contact_height_default_bit_for_bit)
{
    ole_desc d0, d1;
    char err[OLE_ERRLEN];
    const char *fine[] = { "simulation.element_max_m=0.5" };
    const char *sets[] = { "simulation.element_max_m=0.5", "catenary.last_contact_height_m=5.3",
                           "catenary.spans.0.contact_height_m=5.3" };
    CHECK(6.5 - 1.2 == 5.3);   /* the decimal literal is the default exactly */
    if (ole_desc_load("models/en50318_2002.yaml", fine, 1, &d0, err, sizeof err)
        || ole_desc_load("models/en50318_2002.yaml", sets, 3, &d1, err, sizeof err)) {
        printf("    %s\n", err);
        CHECK(0);
        return;
    }
    for (int s = 0; s < d1.n_spans; s++) CHECK(d1.spans[s].contact_lift_m == 0.0);
    CHECK(d1.last_contact_lift_m == 0.0);
    ole_model *m0 = fx_compile(&d0), *m1 = fx_compile(&d1);
    CHECK(m0 && m1);
    if (m0 && m1) {
        CHECK(m0->n_nodes == m1->n_nodes && m0->n_droppers == m1->n_droppers);
        CHECK(!memcmp(m0->y_static, m1->y_static, sizeof *m0->y_static * 2 * (size_t)m0->n_nodes));
        int same = 1;
        for (int i = 0; i < m0->n_droppers; i++)
            same &= m0->droppers[i].length_m == m1->droppers[i].length_m
                 && m0->droppers[i].static_force_N == m1->droppers[i].static_force_N;
        CHECK(same);
    }
    ole_model_free(m0);
    ole_model_free(m1);
    ole_desc_free(&d0);
    ole_desc_free(&d1);
}
