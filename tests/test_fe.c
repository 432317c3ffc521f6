/* test_fe.c: the finite-element catenary against closed-form answers:
 * string and tensioned-beam frequencies, wave speed, static sag against the
 * catenary curve, reaction balance, matrix symmetry and definiteness, and
 * mesh convergence of the reference catenary's frequencies. */
#include <math.h>
#include <stdlib.h>
#include <lapacke.h>
#include "test.h"
#include "fixtures.h"
#include "model/mesh.h"
#include "model/assemble.h"
#include <string.h>

static double hz(double lambda) { return sqrt(lambda) / (2 * OLE_PI); }

/* f_n of a pinned tensioned beam; EI = 0 gives the taut string n/(2L) sqrt(T/rho) */
static double beam_hz(int n, double L, double T, double rho, double EI)
{
    double c = sqrt(T / rho), k = n * OLE_PI / L;
    return n / (2 * L) * c * sqrt(1 + EI * k * k / T);
}

TEST(fe_string_frequencies)
{
    ole_desc d;
    fx_single_wire(&d, 60, 20000, 1.35, 0);
    ole_model *m = fx_compile(&d);
    CHECK(m != NULL);
    if (!m) return;
    double lam[20];
    char err[OLE_ERRLEN];
    CHECK(ole_eig_dense(&m->K, &m->M, 20, lam, NULL, err, sizeof err) == 0);
    double worst = 0;
    for (int n = 1; n <= 20; n++) {
        double rel = fabs(hz(lam[n - 1]) / beam_hz(n, 60, 20000, 1.35, 0) - 1);
        if (rel > worst) worst = rel;
        CHECK(rel < 1e-3);
    }
    NOTE("taut string, 0.5 m elements: worst relative error of the first 20 frequencies %.2e", worst);
    ole_model_free(m);
    ole_desc_free(&d);
}

TEST(fe_pinned_beam_frequencies)
{
    ole_desc d;
    double EI = 5000;       /* large enough that the bending term matters (+3.4 % at n = 10) */
    fx_single_wire(&d, 60, 20000, 1.35, EI);
    ole_model *m = fx_compile(&d);
    if (!m) { CHECK(0); return; }
    double lam[10];
    char err[OLE_ERRLEN];
    CHECK(ole_eig_dense(&m->K, &m->M, 10, lam, NULL, err, sizeof err) == 0);
    double worst = 0;
    for (int n = 1; n <= 10; n++) {
        double rel = fabs(hz(lam[n - 1]) / beam_hz(n, 60, 20000, 1.35, EI) - 1);
        if (rel > worst) worst = rel;
        CHECK(rel < 1e-3);
    }
    CHECK(hz(lam[9]) / beam_hz(10, 60, 20000, 1.35, 0) - 1 > 0.02);  /* the bending term is seen */
    NOTE("pinned tensioned beam EI=%g: worst relative error of the first 10 frequencies %.2e", EI, worst);
    ole_model_free(m);
    ole_desc_free(&d);
}

TEST(fe_arpack_matches_lapack)
{
    ole_desc d;
    fx_reference_spans(&d, 1);
    ole_model *m = fx_compile(&d);
    if (!m) { CHECK(0); return; }
    double la[30], ld[30];
    char err[OLE_ERRLEN];
    CHECK(ole_eig_dense(&m->K, &m->M, 30, ld, NULL, err, sizeof err) == 0);
    CHECK(ole_eig_arpack(&m->K, &m->M, 30, 0.0, la, NULL, err, sizeof err) == 0);
    double worst = 0;
    for (int i = 0; i < 30; i++) worst = fmax(worst, fabs(la[i] / ld[i] - 1));
    CHECK(worst < 1e-8);
    NOTE("one reference span (%d DOFs): ARPACK vs LAPACK, worst relative difference %.1e", m->n_dof, worst);
    ole_model_free(m);
    ole_desc_free(&d);
}

TEST(fe_reference_wave_speed_and_size)
{
    ole_desc d;
    fx_reference(&d);
    ole_model *m = fx_compile(&d);
    if (!m) { CHECK(0); return; }
    CHECK_CLOSE(m->wave_speed_m_s, 121.7, 0.05);
    CHECK(m->n_dof == 4791);      /* 1201 nodes per wire, 2 DOFs each, minus 2 + 11 fixed */
    CHECK(m->n_droppers == 90);
    ole_model_free(m);
    ole_desc_free(&d);
}

TEST(fe_static_sag_matches_catenary)
{
    ole_desc d;
    double L = 60, T = 20000, rho = 1.35, g = 9.81, w = rho * g;
    fx_single_wire(&d, L, T, rho, 195);
    ole_model *m = fx_compile(&d);
    if (!m) { CHECK(0); return; }
    double H = 6.5 - 1.2, worst = 0;
    for (int i = 0; i < m->n_nodes_c; i++) {
        double x = m->nodes[i].x_m;
        double cat = H + T / w * (cosh(w * (x - L / 2) / T) - cosh(w * L / (2 * T)));
        worst = fmax(worst, fabs(m->y_static[2 * i] - cat));
    }
    CHECK(worst < 1e-4);
    NOTE("single wire 60 m, 20 kN: static sag %.4f m at mid-span, worst difference from the catenary %.3f mm",
         H - m->y_static[2 * (m->n_nodes_c / 2)], worst * 1e3);
    ole_model_free(m);
    ole_desc_free(&d);
}

static double reaction_sum(const ole_model *m)
{
    double s = m->contact_end_reaction_N[0] + m->contact_end_reaction_N[1];
    for (int i = 0; i < m->n_masts; i++) s += m->support_reaction_N[i] + m->steady_arm_force_N[i];
    return s;
}

TEST(fe_reference_static_equilibrium)
{
    ole_desc d;
    fx_reference(&d);
    ole_model *m = fx_compile(&d);
    if (!m) { CHECK(0); return; }
    CHECK_REL(reaction_sum(m), m->total_weight_N, 1e-9);
    double level = 0, fsmall = 1e9, carried = 0;
    for (int i = 0; i < m->n_droppers; i++) {
        const ole_dropper *dr = &m->droppers[i];
        level = fmax(level, fabs(m->y_static[2 * dr->node_c] - 5.3));
        fsmall = fmin(fsmall, dr->static_force_N);
        carried += dr->static_force_N;
    }
    for (int s = 0; s < m->n_masts; s++) carried += m->steady_arm_force_N[s];
    carried += m->contact_end_reaction_N[0] + m->contact_end_reaction_N[1];
    CHECK(level < 1e-9);               /* no pre-sag: level at every dropper */
    for (int s = 1; s + 1 < m->n_masts; s++) CHECK(fabs(m->y_static[2 * m->mast_node_c[s]] - 5.3) < 1e-9);
    CHECK(fsmall > 0);
    CHECK(m->warn_compression == 0);
    CHECK_REL(carried, 600 * 1.35 * 9.81 + 9 * 1.0 * 9.81, 1e-9);  /* contact wire + 9 arms */
    NOTE("reference statics: weight %.3f N, smallest dropper force %.2f N, steady arm at 300 m %.2f N",
         m->total_weight_N, fsmall, m->steady_arm_force_N[5]);
    ole_model_free(m);
    ole_desc_free(&d);
}

static int is_symmetric(const ole_csc *A)
{
    for (int64_t j = 0; j < A->n; j++)
        for (int64_t p = A->colptr[j]; p < A->colptr[j + 1]; p++) {
            int64_t i = A->rowind[p], q;
            for (q = A->colptr[i]; q < A->colptr[i + 1] && A->rowind[q] != j; q++) {}
            if (q == A->colptr[i + 1] || fabs(A->val[q] - A->val[p]) > 1e-12 * fabs(A->val[p])) return 0;
        }
    return 1;
}

TEST(fe_matrices_symmetric_mass_definite)
{
    ole_desc d;
    fx_reference_spans(&d, 1);
    ole_model *m = fx_compile(&d);
    if (!m) { CHECK(0); return; }
    CHECK(is_symmetric(&m->K));
    CHECK(is_symmetric(&m->M));
    CHECK(is_symmetric(&m->C));
    int n = m->n_dof;
    double *A = calloc((size_t)n * n, sizeof *A);
    for (int j = 0; j < n; j++)
        for (int64_t p = m->M.colptr[j]; p < m->M.colptr[j + 1]; p++) A[(size_t)j * n + m->M.rowind[p]] = m->M.val[p];
    CHECK(LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'L', n, A, n) == 0);   /* Cholesky exists: M > 0 */
    free(A);
    ole_model_free(m);
    ole_desc_free(&d);
}

TEST(fe_reference_mesh_convergence)
{
    ole_desc d;
    double l1[50], l2[50], worst = 0;
    char err[OLE_ERRLEN];
    fx_reference(&d);
    ole_model *m1 = fx_compile(&d);
    d.element_max_m = 0.25;
    ole_model *m2 = fx_compile(&d);
    if (!m1 || !m2) { CHECK(0); goto done; }
    CHECK(ole_eig_arpack(&m1->K, &m1->M, 50, 0.0, l1, NULL, err, sizeof err) == 0);
    CHECK(ole_eig_arpack(&m2->K, &m2->M, 50, 0.0, l2, NULL, err, sizeof err) == 0);
    for (int i = 0; i < 50; i++) worst = fmax(worst, fabs(hz(l1[i]) / hz(l2[i]) - 1));
    CHECK(worst < 1e-3);
    NOTE("reference catenary: f1 = %.4f Hz, f50 = %.4f Hz; 0.5 -> 0.25 m elements changes the first 50 by at most %.2e",
         hz(l1[0]), hz(l1[49]), worst);
done:
    ole_model_free(m1);
    ole_model_free(m2);
    ole_desc_free(&d);
}

/* lowest root of the symmetric mode of a taut string (L, T, rho, fixed ends) carrying at
 * mid-span a mass m0 on a spring k to ground: -2 T w'(L/2) = (k - m0 w^2) w(L/2) with
 * w = sin(beta x), beta = omega / c, i.e. (k - m0 w^2) sin(beta L/2) / beta + 2 T cos(beta L/2) = 0 */
static double string_spring_mass_root(double L, double T, double rho, double k, double m0)
{
    double c = sqrt(T / rho);
#define G(w) ((k - m0 * (w) * (w)) * sin((w) / c * L / 2) / ((w) / c) + 2 * T * cos((w) / c * L / 2))
    double a = 1e-6, b = a;
    while (G(b) > 0) { a = b; b += 1e-3; }
    for (int i = 0; i < 200; i++) { double mid = 0.5 * (a + b); if (G(mid) > 0) a = mid; else b = mid; }
#undef G
    return 0.5 * (a + b);
}

TEST(fe_insulator_spring_mass_on_string)
{
    ole_desc d;
    double L = 60, T = 20000, rho = 1.35, k = 2000, m0 = 20;   /* a section insulator's order of magnitude */
    fx_single_wire(&d, L, T, rho, 0);
    free(d.masses);
    d.masses = calloc(1, sizeof *d.masses);
    d.masses[0] = (ole_mass_def){ .wire = OLE_WIRE_CONTACT, .x_m = L / 2, .mass_kg = m0, .stiffness_N_m = k };
    d.n_masses = 1;
    ole_model *m = fx_compile(&d);
    d.masses[0].stiffness_N_m = 0;
    ole_model *mk0 = fx_compile(&d);
    CHECK(m != NULL && mk0 != NULL);
    if (!m || !mk0) return;
    double lam[20];
    char err[OLE_ERRLEN];
    CHECK(ole_eig_dense(&m->K, &m->M, 20, lam, NULL, err, sizeof err) == 0);
    double w = string_spring_mass_root(L, T, rho, k, m0), best = HUGE_VAL;
    for (int i = 0; i < 20; i++) best = fmin(best, fabs(sqrt(lam[i]) / w - 1));
    CHECK(best < 1e-3);
    /* the spring carries no static load: the statics are those of the mass without it */
    double dmax = 0;
    for (int i = 0; i < 2 * m->n_nodes; i++) dmax = fmax(dmax, fabs(m->y_static[i] - mk0->y_static[i]));
    CHECK(dmax == 0.0);
    /* and K differs from the springless model's by k at the mass's displacement only */
    int nd = ole_mesh_find_node(m, OLE_WIRE_CONTACT, L / 2), dof = m->nodes[nd].dof_u;
    double kdiff = 0, other = 0;
    for (int64_t j = 0; j < m->K.n; j++)
        for (int64_t p = m->K.colptr[j]; p < m->K.colptr[j + 1]; p++) {
            double dk = m->K.val[p] - mk0->K.val[p];
            if (j == dof && m->K.rowind[p] == dof) kdiff = dk; else other = fmax(other, fabs(dk));
        }
    CHECK(fabs(kdiff - k) < 1e-9 * k && other == 0.0);
    NOTE("string + insulator (m %g kg, k %g N/m) at mid-span: symmetric mode %.5f Hz closed form, FE rel. error %.2e",
         m0, k, w / (2 * OLE_PI), best);
    ole_model_free(m);
    ole_model_free(mk0);
    ole_desc_free(&d);
}

/* ole_assemble_node_row (the fixed messenger supports' reaction rows without an assembly) is
 * the column of ole_assemble_full's K (droppers off, dynamic) at the displacement of every node
 * where it is fixed, on the free DOFs, entry for entry and bit for bit (what line_forces.c read
 * from the CSC before); the reference catenary with an insulator mass on either wire; and, at
 * the nodes where it is free, the same off the diagonal (springs sit there) */
TEST(fe_node_row_equals_assembled_column)
{
    ole_desc d;
    fx_reference_spans(&d, 3);
    free(d.masses);
    d.masses = calloc(2, sizeof *d.masses);
    d.masses[0] = (ole_mass_def){ .wire = OLE_WIRE_CONTACT, .x_m = 70, .mass_kg = 10, .stiffness_N_m = 3000 };
    d.masses[1] = (ole_mass_def){ .wire = OLE_WIRE_MESSENGER, .x_m = 90, .mass_kg = 5, .stiffness_N_m = 2000 };
    d.n_masses = 2;
    ole_model *m = fx_compile(&d);
    CHECK(m != NULL);
    if (!m) { ole_desc_free(&d); return; }
    ole_csc K = { 0 }, M = { 0 };
    double *f = calloc(2 * (size_t)m->n_nodes, sizeof *f);
    CHECK(ole_assemble_full(m, NULL, 1, &K, &M, f) == 0);
    int bad = 0, entries = 0, fixed = 0, bad_free = 0;
    for (int i = 0; i < m->n_nodes; i++) {
        int dof[8], got[8], n = 0;
        double v[8], gv[8];
        for (int64_t p = K.colptr[2 * i]; p < K.colptr[2 * i + 1]; p++) {
            int fd = m->keep[K.rowind[p]];
            if (fd < 0 || K.val[p] == 0.0) continue;
            if (n < 8) { dof[n] = fd; v[n] = K.val[p]; }
            n++;
        }
        int ng = ole_assemble_node_row(m, i, got, gv), du = m->nodes[i].dof_u;
        if (du < 0) {
            fixed++;
            entries += ng;
            bad += ng != n || memcmp(dof, got, sizeof *dof * (size_t)ng) || memcmp(v, gv, sizeof *v * (size_t)ng);
            continue;
        }
        int same = ng == n;
        for (int j = 0; same && j < ng; j++) same = dof[j] == got[j] && (got[j] == du || v[j] == gv[j]);
        bad_free += !same;
    }
    NOTE("%d nodes, %d with a fixed displacement (%d free entries in their rows): %d rows differ; %d free nodes' rows "
         "differ off the diagonal", m->n_nodes, fixed, entries, bad, bad_free);
    CHECK(bad == 0 && bad_free == 0 && fixed >= 4 && entries > 0);
    ole_csc_free(&K);
    ole_csc_free(&M);
    free(f);
    ole_model_free(m);
    ole_desc_free(&d);
}
