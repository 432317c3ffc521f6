/* modal_system.c: the modal equations of modal_system.h and their structured
 * Newton solver.  The non-linear parts are those of the full model: the contact
 * law is ole_system_contact itself, called on a full-layout scratch state that
 * holds the wire displacement (from the modes) at the four DOFs of the contact
 * element and the pantograph state; the dropper corrections use system.c's
 * formula on du = b_d . q.
 *
 * Newton matrix A = cj I - df/dy, unknowns x = [x_q, x_qd, x_z, x_zd]:
 *   cj x_q - x_qd = b_q
 *   (cj + c_k) x_qd + w_k^2 x_q - sum_slack k_d b_d mu_d + sum_on kc_p a_p lambda_p = b_qd
 *   A'_pp x_pz - (kc_p / m_head) lambda_p e_(head velocity row) = b_pz
 * with lambda_p = a_p . x_q - x_zhead,p and mu_d = b_d . x_q.  Eliminating x_qd:
 *   d_k x_q,k = r_k + sum_j sigma_j theta_j w_j,k,   d_k = w_k^2 + cj (cj + c_k),
 *   r = b_qd + (cj + c) b_q, theta = (lambda, mu), sigma = (-kc, +k_d), w_j = a_p or b_d,
 * and the m + 2P small unknowns satisfy the dense system
 *   theta_i - sum_j (w_i . D^-1 w_j) sigma_j theta_j + [x_zhead,p] = w_i . D^-1 r,
 *   A'_pp x_pz - (kc / m_head) lambda = b_pz,
 * factorized once per setup (O(m^2 N + (m + 2P)^3)); a solve costs O(m N). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <cblas.h>
#include "reduce/modal_system.h"
#include "system/record.h"
#include "model/stress.h"
#include "system/line_forces.h"
#include "model/mesh.h"
#include "numeric/linsolve.h"

static double clampx(double x, double L) { return x < 0 ? 0 : (x > L ? L : x); }

/* vector kernels of the time loop (length N) */
double ole_msys_dot(int n, const double *a, const double *b)
{
    double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    int k = 0;
    for (; k + 4 <= n; k += 4) { s0 += a[k] * b[k]; s1 += a[k + 1] * b[k + 1]; s2 += a[k + 2] * b[k + 2]; s3 += a[k + 3] * b[k + 3]; }
    for (; k < n; k++) s0 += a[k] * b[k];
    return (s0 + s1) + (s2 + s3);
}

/* y += a x: BLAS (vectorized; this file's own loop compiled scalar and was a quarter of a
 * modal Newmark step with the slack droppers' corrections, measured with perf) */
static void axpy(int n, double a, const double *x, double *y)
{
    cblas_daxpy(n, a, x, 1, y, 1);
}

/* output samples per batched recovery: Phi_rec is read (and packed by the dgemm) once per QCAP
 * samples; 128 against 32: the modal Newmark run 6 % faster (bench/results/20261215T1820Z-qcap.csv) */
#define QCAP 128

void ole_msys_free(ole_msys *ms)
{
    if (ms->rows_own) { free(ms->w2); free(ms->phic); free(ms->B); free(ms->phirec); free(ms->umax); }
    if (ms->map) munmap(ms->map, ms->map_len);
    free(ms->cd); free(ms->rec_dof); free(ms->fun_nc); free(ms->fun_dof); free(ms->fun_coef); free(ms->kd);
    free(ms->yfull); free(ms->du); free(ms->a); free(ms->wkind); free(ms->W); free(ms->Y);
    free(ms->sig); free(ms->Dinv); free(ms->S); free(ms->piv); free(ms->rhs); free(ms->r);
    free(ms->Fel); free(ms->inv_w2); free(ms->rgram); free(ms->rgram_ok); free(ms->act);
    free(ms->du_q); free(ms->qy); free(ms->qt); free(ms->qu); free(ms->qk);
    free(ms->qhit); free(ms->qdh); free(ms->qdu); free(ms->qg); free(ms->rdu);
    memset(ms, 0, sizeof *ms);
}

/* the DOF rows: the contact wire's u at every mast (uplift_m and arm_N read it from yfull), each
 * DOF once (masts that share a node share its row) */
static int mast_rows(ole_msys *ms)
{
    const ole_model *m = ms->m;
    ms->rec_dof = calloc((size_t)m->n_masts + 1, sizeof *ms->rec_dof);
    if (!ms->rec_dof) return OLE_ENUM;
    ms->n_rec = 0;
    for (int i = 0; i < m->n_masts; i++) {
        int dof = m->nodes[m->mast_node_c[i]].dof_u, seen = 0;
        for (int j = 0; j < ms->n_rec && !seen; j++) seen = ms->rec_dof[j] == dof;
        if (dof >= 0 && !seen) ms->rec_dof[ms->n_rec++] = dof;
    }
    return OLE_OK;
}

/* the functional rows (modal_system.h) of the modal system */
static int functional_rows(ole_msys *ms)
{
    ms->kd = NULL;
    int rc = ole_recovery_functionals(ms->m, &ms->n_fun, &ms->n_cloc, &ms->fun_nc, &ms->fun_dof, &ms->fun_coef);
    if (!rc) ms->kd = calloc((size_t)ms->n_fun + 1, sizeof *ms->kd);
    return !rc && ms->kd ? OLE_OK : OLE_ENUM;
}

/* the recovery's functional rows: each mast's support reaction (line_forces.c), the messenger's
 * curvature there, every contact-wire stress location's curvature, then the stitch wires' (stress.c) */
int ole_recovery_functionals(const ole_model *m, int *n_fun, int *n_cloc, int **fun_nc, int **fun_dof, double **fun_coef)
{
    int nm = m->n_masts, ns = ole_stress_nodes(m, NULL, NULL), nx = ole_stitch_stress_nodes(m, NULL, NULL), W = OLE_MSYS_FUN_W;
    int nf = 2 * nm + ns + nx;
    *n_cloc = ns;
    int *node = malloc(sizeof *node * ((size_t)(ns + nx) + 1));
    double *scratch = calloc((size_t)m->n_dof + 1, sizeof *scratch);
    int *nc = calloc((size_t)nf + 1, sizeof *nc), *dofs = malloc(sizeof *dofs * ((size_t)W * (size_t)nf + 1));
    double *coef = calloc((size_t)W * (size_t)nf + 1, sizeof *coef);
    *n_fun = nf;
    int ok = node && scratch && nc && dofs && coef;
    if (ok) {
        for (size_t i = 0; i < (size_t)W * (size_t)nf; i++) dofs[i] = -1;
        ok = ole_support_functionals(m, dofs, coef) == OLE_OK;
    }
    for (int i = 0; ok && i < nm; i++) {
        int c = 0;
        while (c < W && dofs[W * i + c] >= 0) c++;
        nc[i] = c;
        int mn = ole_mesh_find_node(m, m->wire_msg, m->mast_x_m[i]);   /* line_forces.c's msg_node */
        if (mn >= 0) nc[nm + i] = ole_curvature_functional(m, mn, scratch, dofs + W * (nm + i), coef + W * (nm + i));
    }
    if (ok) {
        ole_stress_nodes(m, node, NULL);
        ole_stitch_stress_nodes(m, node + ns, NULL);
        for (int i = 0; i < ns + nx; i++)
            nc[2 * nm + i] = ole_curvature_functional(m, node[i], scratch, dofs + W * (2 * nm + i), coef + W * (2 * nm + i));
    }
    free(node); free(scratch);
    if (!ok) { free(nc); free(dofs); free(coef); nc = dofs = NULL; coef = NULL; }
    *fun_nc = nc; *fun_dof = dofs; *fun_coef = coef;
    return ok ? OLE_OK : OLE_ENUM;
}

int ole_msys_alloc(ole_msys *ms, const ole_system *s, int n_modes, int ns, int own_rows, char *err, size_t errlen)
{
    const ole_model *m = s->m;
    memset(ms, 0, sizeof *ms);
    if (n_modes < 1 || ns < 0) {
        snprintf(err, errlen, "modal reduction: %d modes and %d static vectors asked", n_modes, ns);
        return OLE_EINPUT;
    }
    int N = n_modes + ns, n = m->n_dof, nc = m->n_nodes_c;
    ms->n_eig = n_modes;
    ms->n_static = ns;
    ms->s = s; ms->m = m; ms->N = N; ms->P = s->P; ms->np = s->np; ms->nct = s->nct; ms->nd = s->nd; ms->n = n;
    ms->ny = 2 * N + 2 * s->P;
    ms->cap_w = s->nct + s->nd;
    size_t Nz = (size_t)N, cw = (size_t)ms->cap_w + 1, nsm = cw + 2 * (size_t)s->P;
    ms->cd = malloc(sizeof(double) * Nz);
    if (mast_rows(ms) != OLE_OK || functional_rows(ms) != OLE_OK) { ole_msys_free(ms); snprintf(err, errlen, "modal reduction: out of memory"); return OLE_ENUM; }
    size_t nrf = (size_t)ms->n_rec + (size_t)ms->n_fun;
    ms->rows_own = own_rows;
    if (own_rows) {
        ms->w2 = malloc(sizeof(double) * Nz);
        ms->phic = calloc(2 * (size_t)nc * Nz, sizeof(double));
        ms->B = calloc((size_t)(s->nd + 1) * Nz, sizeof(double));
        ms->phirec = calloc((nrf + 1) * Nz, sizeof(double));
        ms->umax = calloc(Nz, sizeof(double));
    }
    ms->qcap = QCAP;
    ms->qy = malloc(sizeof(double) * (size_t)QCAP * (size_t)ms->ny);
    ms->qt = malloc(sizeof(double) * QCAP);
    ms->qk = malloc(sizeof(size_t) * QCAP);
    ms->qu = malloc(sizeof(double) * QCAP * (nrf + 1));
    size_t ndz = (size_t)s->nd + 1;
    ms->qhit = calloc(QCAP, 1);
    ms->qdh = malloc(sizeof(double) * QCAP * ndz);
    ms->qdu = malloc(sizeof(double) * QCAP * ndz);
    ms->qg = malloc(sizeof(double) * QCAP * Nz);
    ms->rdu = calloc(ndz, sizeof(double));
    ms->yfull = calloc(2 * (size_t)n + 2 * (size_t)s->P, sizeof(double));
    ms->du = calloc((size_t)s->nd + 1, sizeof(double));
    ms->du_q = malloc(sizeof(double) * Nz);
    if (ms->du_q) for (int k = 0; k < N; k++) ms->du_q[k] = NAN;   /* du is not B q of any state yet */
    ms->a = calloc((size_t)(s->nct + 1) * Nz, sizeof(double));
    ms->wkind = calloc(cw, sizeof(int));
    ms->W = calloc(cw * Nz, sizeof(double));
    ms->Y = calloc(cw * Nz, sizeof(double));
    ms->sig = calloc(cw, sizeof(double));
    ms->Dinv = calloc(Nz, sizeof(double));
    ms->S = calloc(nsm * nsm, sizeof(double));
    ms->piv = calloc(nsm, sizeof(int));
    ms->rhs = calloc(nsm, sizeof(double));
    ms->r = calloc(Nz, sizeof(double));
    ms->act = calloc(cw, 1);
    if ((own_rows && (!ms->w2 || !ms->phic || !ms->B || !ms->phirec || !ms->umax)) || !ms->cd || !ms->rec_dof || !ms->yfull || !ms->du ||
        !ms->a || !ms->wkind || !ms->W || !ms->Y || !ms->sig || !ms->Dinv || !ms->S || !ms->piv || !ms->rhs || !ms->r ||
        !ms->act || !ms->du_q || !ms->qy || !ms->qt || !ms->qk || !ms->qu
        || !ms->qhit || !ms->qdh || !ms->qdu || !ms->qg || !ms->rdu) {
        snprintf(err, errlen, "modal reduction: out of memory (%d modes)", N);
        ole_msys_free(ms);
        return OLE_ENUM;
    }
    return OLE_OK;
}

void ole_msys_damping(ole_msys *ms)
{
    const double al = ms->m->desc.rayleigh_alpha_1_s, be = ms->m->desc.rayleigh_beta_s;
    for (int k = 0; k < ms->N; k++) ms->cd[k] = al + be * ms->w2[k];   /* Phi^T (alpha M + beta K) Phi = alpha I + beta diag(w^2) */
}

/* the rows of Phi the time loop reads, gathered in blocks of KB modes: Phi is stored by
 * columns (modes), the rows are N long, so a block writes whole cache lines */
static void gather_rows(ole_msys *ms, const ole_modes *b, const double *phi_s)
{
    const ole_model *m = ms->m;
    const ole_system *s = ms->s;
    int N = ms->N, n = ms->n, nc = m->n_nodes_c, n_modes = ms->n_eig;
    size_t Nz = (size_t)N;
    enum { KB = 16 };
    const double *ph[KB];
    for (int k0 = 0; k0 < N; k0 += KB) {
        int kb = N - k0 < KB ? N - k0 : KB;
        for (int j = 0; j < kb; j++) {
            int k = k0 + j;
            ph[j] = k < n_modes ? b->phi + (size_t)k * (size_t)n : phi_s + (size_t)(k - n_modes) * (size_t)n;
        }
#define GATHER(dst, dof) do { int d_ = (dof); double *o_ = (dst) + k0; \
        if (d_ >= 0) for (int j = 0; j < kb; j++) o_[j] = ph[j][d_]; } while (0)
        for (int i = 0; i < nc; i++) {
            GATHER(ms->phic + (size_t)(2 * i) * Nz, m->nodes[i].dof_u);
            GATHER(ms->phic + (size_t)(2 * i + 1) * Nz, m->nodes[i].dof_r);
        }
        for (int d = 0; d < s->nd; d++) {
            double *o = ms->B + (size_t)d * Nz + k0;
            for (int j = 0; j < kb; j++)
                o[j] = (s->d_m[d] >= 0 ? ph[j][s->d_m[d]] : 0.0) - (s->d_c[d] >= 0 ? ph[j][s->d_c[d]] : 0.0);
        }
        for (int i = 0; i < ms->n_rec; i++) GATHER(ms->phirec + (size_t)i * Nz, ms->rec_dof[i]);
#undef GATHER
        for (int i = 0; i < ms->n_fun; i++) {   /* the functional rows */
            double *o = ms->phirec + ((size_t)ms->n_rec + (size_t)i) * Nz + k0;
            const int *dof = ms->fun_dof + OLE_MSYS_FUN_W * i;
            const double *cf = ms->fun_coef + OLE_MSYS_FUN_W * i;
            for (int j = 0; j < kb; j++) {
                double v = 0;
                for (int c = 0; c < ms->fun_nc[i]; c++) v += cf[c] * ph[j][dof[c]];
                o[j] = v;
            }
        }
        for (int j = 0; j < kb; j++) {
            double mx = 0;
            for (int i = 0; i < m->n_nodes; i++)
                if (m->nodes[i].dof_u >= 0) mx = fmax(mx, fabs(ph[j][m->nodes[i].dof_u]));
            ms->umax[k0 + j] = mx;
        }
    }
}

int ole_msys_init(ole_msys *ms, const ole_system *s, const ole_modes *b, int n_modes, const double *phi_s,
                  const double *w2_s, int ns, char *err, size_t errlen)
{
    const ole_model *m = s->m;
    memset(ms, 0, sizeof *ms);
    if (n_modes < 1 || n_modes > b->n_modes || b->n_dof != m->n_dof || ns < 0) {
        snprintf(err, errlen, "modal reduction: %d modes asked of a basis of %d (%d DOFs, model %d)", n_modes,
                 b->n_modes, b->n_dof, m->n_dof);
        return OLE_EINPUT;
    }
    int rc = ole_msys_alloc(ms, s, n_modes, ns, 1, err, errlen);
    if (rc) return rc;
    for (int k = 0; k < ms->N; k++) ms->w2[k] = k < n_modes ? b->omega2[k] : w2_s[k - n_modes];
    ole_msys_damping(ms);
    gather_rows(ms, b, phi_s);
    return OLE_OK;
}

/* R of element e (modal_system.h: rgram), lazily: 10 weighted products of its rows */
static const double *element_gram(ole_msys *ms, int e, const double *const row[4])
{
    int ne = ms->m->n_nodes_c - 1;
    if (!ms->rgram) {
        ms->rgram = malloc(sizeof(double) * 16 * (size_t)(ne > 0 ? ne : 1));
        ms->rgram_ok = calloc((size_t)(ne > 0 ? ne : 1), 1);
        if (!ms->rgram || !ms->rgram_ok) { free(ms->rgram); free(ms->rgram_ok); ms->rgram = NULL; ms->rgram_ok = NULL; return NULL; }
    }
    double *R = ms->rgram + (size_t)16 * e;
    if (!ms->rgram_ok[e]) {
        for (int a = 0; a < 4; a++)
            for (int b = a; b < 4; b++) {
                double v = 0;
                for (int k = 0; k < ms->N; k++) v += row[a][k] * row[b][k] * ms->inv_w2[k];
                R[4 * a + b] = R[4 * b + a] = v;
            }
        ms->rgram_ok[e] = 1;
    }
    return R;
}

void ole_msys_contact_geom(ole_msys *ms, int p, double t, ole_mgeom *g)
{
    const ole_system *s = ms->s;
    const ole_model *m = ms->m;
    size_t N = (size_t)ms->N;
    int i, j;
    ole_contact c;   /* the contact law's own element, shape values and free DOFs (-1: fixed or off the line) */
    if (!ole_system_contact_where(s, p, t, &c, &i, &j)) {   /* no wire here: the element's rows are never read */
        double x = clampx(c.x_m, s->line_m);
        ole_wire_element(m, s->ncw > 1 ? p % s->ncw : 0, x, &i, &j, c.N);
    }
    g->elem = i;
    g->dof[0] = m->nodes[i].dof_u; g->dof[1] = m->nodes[i].dof_r;
    g->dof[2] = m->nodes[j].dof_u; g->dof[3] = m->nodes[j].dof_r;
    g->row[0] = ms->phic + (size_t)(2 * i) * N; g->row[1] = ms->phic + (size_t)(2 * i + 1) * N;
    g->row[2] = ms->phic + (size_t)(2 * j) * N; g->row[3] = ms->phic + (size_t)(2 * j + 1) * N;
    for (int k = 0; k < 4; k++) g->w[k] = c.dof[k] >= 0 ? c.N[k] : 0.0;
    g->rf = ms->Fel && c.on_line && !s->moving_force && g->w[0] + g->w[2] >= 1e-9;
    g->wFw = g->a2w = 0;
    if (g->rf) {
        const double *F = ms->Fel + (size_t)16 * i, *R = element_gram(ms, i, g->row);
        for (int a = 0; a < 4; a++) for (int b = 0; b < 4; b++) g->wFw += g->w[a] * F[4 * a + b] * g->w[b];
        if (R) for (int a = 0; a < 4; a++) for (int b = 0; b < 4; b++) g->a2w += g->w[a] * R[4 * a + b] * g->w[b];
        else   /* out of memory for the table: the sum itself */
            for (int k = 0; k < ms->N; k++) {
                double v = g->w[0] * g->row[0][k] + g->w[1] * g->row[1][k] + g->w[2] * g->row[2][k] + g->w[3] * g->row[3][k];
                g->a2w += v * v * ms->inv_w2[k];
            }
    }
}

void ole_msys_contact_eval(ole_msys *ms, int p, double t, const ole_mgeom *g, const double u[4], const double *zs,
                           ole_mcontact *mc)
{
    ole_reduced_contact_law(ms->s, ms->yfull, p, t, g, u, zs, mc);
}

void ole_reduced_contact_law(const ole_system *s, double *yfull, int p, double t, const ole_mgeom *g, const double u[4],
                             const double *zs, ole_mcontact *mc)
{
    ole_contact *c = &mc->c;
    for (int k = 0; k < 4; k++) if (g->dof[k] >= 0) yfull[g->dof[k]] = u[k];
    if (zs) memcpy(yfull + 2 * s->n, zs, sizeof(double) * 2 * (size_t)s->P);
    mc->kc_scale = 1.0;
    mc->rx = 0.0;
    mc->lift_dof[0] = mc->lift_dof[1] = -1;
    mc->lift = 0.0;
    ole_system_contact(s, p, t, yfull, c);
    if (!g->rf || !c->on_line) return;
    /* the penalty spring kc in series with the residual compliance r: Fc = kc pen / (1 + kc r);
     * the wire under the contact rises by r Fc more than the modes say (written into the scratch
     * state, so that ole_system_contact on it gives this force, e.g. when run.c records a sample) */
    double wu = g->w[0] + g->w[2];   /* translational shape values: 1 unless an end of the element is fixed */
    double rx = g->wFw - g->a2w;
    if (rx < 0) rx = 0;
    mc->rx = rx;
    double kc = s->m->desc.panto[ole_system_contact_panto(s, p)].contact_stiffness_N_m, sc = 1.0 / (1.0 + kc * rx);
    double fc = c->force_N * sc, dl = rx * fc;
    mc->kc_scale = sc;
    if (dl == 0.0) return;
    for (int k = 0; k < 4; k += 2)
        if (g->dof[k] >= 0 && c->dof[k] >= 0) { yfull[g->dof[k]] += dl / wu; mc->lift_dof[k / 2] = g->dof[k]; }
    mc->lift = dl / wu;
    c->force_N = fc;
    c->wire_m += dl;
    c->pen_m -= dl;
}

/* contact of pantograph p at (t, y) by ole_system_contact on the scratch state;
 * av (N, or NULL): a_p = Phi^T N^T over the element's free DOFs (0 off the line) */
typedef ole_mcontact mcontact;

void ole_msys_contact_rows(const ole_msys *ms, const ole_mgeom *g, const double *q, double u[4], double *av)
{
    int N = ms->N;
    const double *r0 = g->row[0], *r1 = g->row[1], *r2 = g->row[2], *r3 = g->row[3];
    double u0 = 0, u1 = 0, u2 = 0, u3 = 0;
    if (av) {
        double w0 = g->w[0], w1 = g->w[1], w2 = g->w[2], w3 = g->w[3];
        for (int k = 0; k < N; k++) {
            av[k] = w0 * r0[k] + w1 * r1[k] + w2 * r2[k] + w3 * r3[k];
            u0 += r0[k] * q[k]; u1 += r1[k] * q[k]; u2 += r2[k] * q[k]; u3 += r3[k] * q[k];
        }
    } else
        for (int k = 0; k < N; k++) { u0 += r0[k] * q[k]; u1 += r1[k] * q[k]; u2 += r2[k] * q[k]; u3 += r3[k] * q[k]; }
    u[0] = u0; u[1] = u1; u[2] = u2; u[3] = u3;
}

static void contact_g(ole_msys *ms, int p, double t, const double *y, mcontact *mc, double *av, ole_mgeom *fa)
{
    ole_mgeom g;
    double u[4];
    ole_msys_contact_geom(ms, p, t, &g);
    ole_msys_contact_rows(ms, &g, y, u, av);
    ole_msys_contact_eval(ms, p, t, &g, u, y + 2 * ms->N, mc);
    if (fa) *fa = g;
}

static void contact(ole_msys *ms, int p, double t, const double *y, mcontact *mc, double *av)
{
    contact_g(ms, p, t, y, mc, av, NULL);
}

/* f += fc a_p, a_p = sum_s w_s row_s: one pass over the element's rows */
static void add_contact_force(int N, double fc, const ole_mgeom *g, double *f)
{
    const double *r0 = g->row[0], *r1 = g->row[1], *r2 = g->row[2], *r3 = g->row[3];
    double w0 = fc * g->w[0], w1 = fc * g->w[1], w2 = fc * g->w[2], w3 = fc * g->w[3];
    for (int k = 0; k < N; k++) f[k] += w0 * r0[k] + w1 * r1[k] + w2 * r2[k] + w3 * r3[k];
}

void ole_msys_droppers(ole_msys *ms, const double *q)
{
    if (ms->nd)   /* the largest product of a step (nd x N): BLAS (integrate_modal.c keeps it single-threaded) */
        cblas_dgemv(CblasRowMajor, CblasNoTrans, ms->nd, ms->N, 1.0, ms->B, ms->N, q, 1, 0.0, ms->du, 1);
    memcpy(ms->du_q, q, sizeof(double) * (size_t)ms->N);   /* ms->du is B q at this q (setups reuse it) */
}


static void linear_rhs(const ole_msys *ms, const double *y, double *f)
{
    int N = ms->N;
    const double *q = y, *qd = y + N;
    for (int k = 0; k < N; k++) {
        f[k] = qd[k];
        f[N + k] = -ms->cd[k] * qd[k] - ms->w2[k] * q[k];
    }
}

/* the contacts' forces and the pantographs' equations; mark: note the active set and events */
static void contacts_rhs(ole_msys *ms, double t, const double *y, double *f)
{
    const ole_system *s = ms->s;
    int N = ms->N, P = ms->P;
    double fc[OLE_MAX_PANTO] = { 0 };
    for (int k = 0; k < ms->nct; k++) {
        mcontact c;
        ole_mgeom g;
        contact_g(ms, k, t, y, &c, NULL, &g);
        if (c.c.force_N != 0.0) add_contact_force(N, c.c.force_N, &g, f + N);
        ms->act[ms->nd + k] = !s->moving_force && c.c.force_N > 0;
        fc[ole_system_contact_panto(s, k)] += c.c.force_N;
    }
    for (int p = 0; p < ms->np; p++) ole_system_pantograph_rhs(ms->s, p, t, fc[p], y + 2 * N, y + 2 * N + P, f + 2 * N, f + 2 * N + P);
}

void ole_msys_rhs(ole_msys *ms, double t, const double *y, double *f)
{
    const ole_system *s = ms->s;
    int N = ms->N;
    linear_rhs(ms, y, f);
    ole_msys_droppers(ms, y);
    for (int d = 0; d < ms->nd; d++) {
        double du = ms->du[d], flin = s->d_flin0[d] + s->d_k[d] * du;
        double corr = (fmax(flin, 0.0) - fmax(s->d_flin0[d], 0.0)) - s->d_k[d] * du;
        if (corr != 0.0) axpy(N, -corr, ms->B + (size_t)d * N, f + N);
        ms->act[d] = !(flin > 0);
    }
    contacts_rhs(ms, t, y, f);
}

void ole_msys_residual(ole_msys *ms, double t, const double *y, const double *yp, double *r)
{
    ole_msys_rhs(ms, t, y, r);
    for (int i = 0; i < ms->ny; i++) r[i] = yp[i] - r[i];
}

void ole_msys_roots(ole_msys *ms, double t, const double *y, double *g)
{
    const ole_system *s = ms->s;
    ole_msys_droppers(ms, y);
    for (int d = 0; d < ms->nd; d++) g[d] = s->d_flin0[d] + s->d_k[d] * ms->du[d];
    for (int p = 0; p < ms->nct; p++) {
        mcontact c;
        contact(ms, p, t, y, &c, NULL);
        g[ms->nd + p] = s->moving_force ? 1.0 : c.c.pen_m;
    }
}

const double *ole_msys_full(ole_msys *ms, double t, const double *y)
{
    int N = ms->N;
    for (int i = 0; i < ms->n_rec; i++)   /* the DOF rows first: a contact element's then sees its own value */
        ms->yfull[ms->rec_dof[i]] = ole_msys_dot(N, ms->phirec + (size_t)i * N, y);
    for (int p = 0; p < ms->nct; p++) {
        mcontact c;
        contact(ms, p, t, y, &c, NULL);
    }
    memcpy(ms->yfull + 2 * ms->n, y + 2 * N, sizeof(double) * 2 * (size_t)ms->P);
    return ms->yfull;
}

const double *ole_msys_contact_state(ole_msys *ms, double t, const double *y)
{
    for (int p = 0; p < ms->nct; p++) {
        mcontact c;
        contact(ms, p, t, y, &c, NULL);   /* writes the contact element's DOFs and the pantograph state */
    }
    memcpy(ms->yfull + 2 * ms->n, y + 2 * ms->N, sizeof(double) * 2 * (size_t)ms->P);
    return ms->yfull;
}

/* the residual flexibility's uplift at the contact element's u DOFs (contact()) enters the
 * recovered quantities as it enters the scratch state: the contact-wire curvature rows through the
 * functionals' coefficients there, the droppers' elongations at their contact-wire ends (the
 * support and messenger rows read messenger DOFs only) */
void ole_recovery_lift(const ole_system *s, int n_fun, const int *fun_nc, const int *fun_dof, const double *fun_coef,
                       const ole_mcontact *c, double *kd, double *rdu)
{
    const int W = OLE_MSYS_FUN_W;
    for (int i = 2 * s->m->n_masts; i < n_fun; i++)
        for (int k = 0; k < fun_nc[i]; k++) {
            int d = fun_dof[W * i + k];
            if (d == c->lift_dof[0] || d == c->lift_dof[1]) kd[i] += fun_coef[W * i + k] * c->lift;
        }
    for (int d = 0; d < s->nd; d++) {
        int dc = s->d_c[d];
        if (dc >= 0 && (dc == c->lift_dof[0] || dc == c->lift_dof[1])) rdu[d] -= c->lift;
    }
}

/* the queued samples' dropper elongations that are not the step's product: B [q_j]^T in one
 * dgemm (into qdu, compact, in queue order); returns how many */
static int dropper_rows(ole_msys *ms)
{
    int N = ms->N, nq = ms->nq, ny = ms->ny, nu = 0;
    for (int j = 0; j < nq; j++) nu += !ms->qhit[j];
    if (!nu || !ms->nd) return nu;
    const double *Q = ms->qy;
    int ld = ny;
    if (nu < nq) {   /* gather the others' q */
        for (int j = 0, u = 0; j < nq; j++)
            if (!ms->qhit[j]) memcpy(ms->qg + (size_t)u++ * N, ms->qy + (size_t)j * ny, sizeof(double) * (size_t)N);
        Q = ms->qg;
        ld = N;
    }
    cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasTrans, nu, ms->nd, N, 1.0, Q, ld, ms->B, N, 0.0, ms->qdu, ms->nd);
    return nu;
}

int ole_msys_flush(ole_msys *ms, ole_results *r, char *err, size_t errlen)
{
    int N = ms->N, nq = ms->nq, ny = ms->ny, nm = ms->m->n_masts, rc = OLE_OK;
    if (!nq) return OLE_OK;
    /* U ((n_rec + n_fun) x nq) = Phi_rec Q^T, Q's rows the queued states' first N entries: the DOF
     * rows, then the functional rows */
    cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasTrans, ms->n_rec + ms->n_fun, nq, N, 1.0, ms->phirec, N, ms->qy, ny,
                0.0, ms->qu, nq);
    dropper_rows(ms);
    ms->nq = 0;
    const ole_line_rec rq = { ms->rdu, ms->kd, ms->kd + nm, ms->kd + 2 * nm, ms->kd + 2 * nm + ms->n_cloc };
    size_t nd = (size_t)ms->nd;
    for (int j = 0, u = 0; j < nq && !rc; j++) {
        const double *y = ms->qy + (size_t)j * ny;
        for (int i = 0; i < ms->n_rec; i++) ms->yfull[ms->rec_dof[i]] = ms->qu[(size_t)i * nq + j];
        for (int i = 0; i < ms->n_fun; i++) ms->kd[i] = ms->qu[((size_t)ms->n_rec + (size_t)i) * nq + j];
        memcpy(ms->rdu, ms->qhit[j] ? ms->qdh + (size_t)j * nd : ms->qdu + (size_t)u++ * nd, sizeof(double) * nd);
        for (int p = 0; p < ms->nct; p++) {   /* after the DOF rows: a contact element's sees its own value */
            mcontact c;
            contact(ms, p, ms->qt[j], y, &c, NULL);
            if (c.lift != 0.0) ole_recovery_lift(ms->s, ms->n_fun, ms->fun_nc, ms->fun_dof, ms->fun_coef, &c, ms->kd, ms->rdu);
        }
        memcpy(ms->yfull + 2 * ms->n, y + 2 * N, sizeof(double) * 2 * (size_t)ms->P);
        rc = ole_record_sample_rq(ms->s, r, ms->qk[j], ms->qt[j], ms->yfull, &rq, err, errlen);
    }
    return rc;
}

int ole_msys_sample(ole_msys *ms, ole_results *r, size_t k, double t, const double *y, char *err, size_t errlen)
{
    int j = ms->nq;
    memcpy(ms->qy + (size_t)j * ms->ny, y, sizeof(double) * (size_t)ms->ny);
    ms->qt[j] = t;
    ms->qk[j] = k;
    /* at the q of the last dropper product (e.g. a Newmark step's end): its B q, bitwise the state's */
    ms->qhit[j] = ms->nd > 0 && !memcmp(ms->du_q, y, sizeof(double) * (size_t)ms->N);
    if (ms->qhit[j]) memcpy(ms->qdh + (size_t)j * ms->nd, ms->du, sizeof(double) * (size_t)ms->nd);
    if (++ms->nq < ms->qcap) return OLE_OK;
    return ole_msys_flush(ms, r, err, errlen);
}

/* ---------------------------------------------------------------- Newton matrix */


int ole_msys_lin_setup(ole_msys *ms, double t, double cj, const double *y)
{
    const ole_system *s = ms->s;
    const ole_desc *d = &ms->m->desc;
    int N = ms->N, P = ms->P, nw = 0;
    if (cj != ms->cj || !ms->setups)
        for (int k = 0; k < N; k++) ms->Dinv[k] = 1.0 / (ms->w2[k] + cj * (cj + ms->cd[k]));
    ms->cj = cj;
    ms->setups++;
    double kc[OLE_MAX_CT] = { 0 };
    for (int p = 0; p < ms->nct; p++) {
        mcontact c;
        contact(ms, p, t, y, &c, ms->W + (size_t)nw * N);
        kc[p] = (!s->moving_force && c.c.force_N > 0) ? d->panto[ole_system_contact_panto(s, p)].contact_stiffness_N_m * c.kc_scale : 0.0;
        if (kc[p] > 0) {   /* off the line a_p = 0: lambda = -x_zhead keeps the head's kc */ ms->wkind[nw] = p; ms->sig[nw] = -kc[p]; nw++; }
    }
    if (memcmp(ms->du_q, y, sizeof(double) * (size_t)N)) ole_msys_droppers(ms, y);   /* not the last product's q */
    for (int dd = 0; dd < ms->nd; dd++) {
        if (s->d_flin0[dd] + s->d_k[dd] * ms->du[dd] > 0) continue;   /* taut: in the modal stiffness */
        memcpy(ms->W + (size_t)nw * N, ms->B + (size_t)dd * N, sizeof(double) * (size_t)N);
        ms->wkind[nw] = -1 - dd;
        ms->sig[nw] = s->d_k[dd];
        nw++;
    }
    ms->nw = nw;
    for (int j = 0; j < nw; j++) {
        const double *w = ms->W + (size_t)j * N;
        double *yj = ms->Y + (size_t)j * N;
        for (int k = 0; k < N; k++) yj[k] = ms->Dinv[k] * w[k];
    }
    int n = nw + 2 * P;
    double *S = ms->S;
    memset(S, 0, sizeof(double) * (size_t)n * (size_t)n);
    for (int i = 0; i < nw; i++) {
        for (int j = 0; j < nw; j++) {
            double g = ole_msys_dot(N, ms->W + (size_t)i * N, ms->Y + (size_t)j * N);
            S[i * n + j] = (i == j) - g * ms->sig[j];
        }
        if (ms->wkind[i] >= 0) S[i * n + nw + s->zoff[ole_system_contact_panto(s, ms->wkind[i])]] = 1.0;
    }
    ole_system_pantograph_block(ms->s, cj, S, n, nw);
    for (int j = 0; j < nw; j++) {
        int k = ms->wkind[j], p = k >= 0 ? ole_system_contact_panto(s, k) : -1;
        if (k < 0) continue;
        S[(nw + P + s->zoff[p]) * n + j] = -kc[k] / d->panto[p].mass_kg[0];
    }
    return ole_lu_factor(n, S, ms->piv);
}

int ole_msys_lin_solve(ole_msys *ms, double *b)
{
    int N = ms->N, P = ms->P, nw = ms->nw, n = nw + 2 * P;
    double cj = ms->cj, *r = ms->r, *bq = b, *bqd = b + N;
    for (int k = 0; k < N; k++) r[k] = bqd[k] + (cj + ms->cd[k]) * bq[k];
    for (int i = 0; i < nw; i++) ms->rhs[i] = ole_msys_dot(N, ms->Y + (size_t)i * N, r);
    memcpy(ms->rhs + nw, b + 2 * N, sizeof(double) * 2 * (size_t)P);
    ole_lu_solve(n, ms->S, ms->piv, ms->rhs);
    for (int k = 0; k < N; k++) r[k] *= ms->Dinv[k];
    for (int j = 0; j < nw; j++) axpy(N, ms->sig[j] * ms->rhs[j], ms->Y + (size_t)j * N, r);
    for (int k = 0; k < N; k++) {
        bqd[k] = cj * r[k] - bq[k];
        bq[k] = r[k];
    }
    memcpy(b + 2 * N, ms->rhs + nw, sizeof(double) * 2 * (size_t)P);
    return 0;
}

size_t ole_msys_resflex_size(const ole_msys *ms)
{
    int nc = ms->m->n_nodes_c;
    return (size_t)16 * (size_t)(nc > 1 ? nc - 1 : 1);
}

int ole_msys_resflex_set(ole_msys *ms, double *Fel)
{
    free(ms->Fel);
    ms->Fel = Fel;
    ms->inv_w2 = ms->inv_w2 ? ms->inv_w2 : malloc(sizeof(double) * (size_t)ms->N);
    if (!ms->inv_w2) { free(ms->Fel); ms->Fel = NULL; return OLE_ENUM; }
    for (int k = 0; k < ms->N; k++) ms->inv_w2[k] = 1.0 / ms->w2[k];
    return OLE_OK;
}

/* K^-1 blocks on every contact-wire element, by KLU solves with the unit loads of the
 * contact-wire DOFs in batches; N K^-1 N^T at the contact point is then a 4 x 4 form */
int ole_msys_resflex(ole_msys *ms, char *err, size_t errlen)
{
    const ole_model *m = ms->m;
    int n = m->n_dof, nc = m->n_nodes_c, N = ms->N, rc = OLE_OK;
    enum { BATCH = 128 };
    ms->Fel = calloc((size_t)16 * (size_t)(nc > 1 ? nc - 1 : 1), sizeof(double));
    ms->inv_w2 = malloc(sizeof(double) * (size_t)N);
    double *X = malloc(sizeof(double) * (size_t)n * BATCH);
    int *col_node = malloc(sizeof(int) * BATCH), *col_c = malloc(sizeof(int) * BATCH);
    ole_klu *f = ole_klu_factor(&m->K, err, errlen);
    if (!ms->Fel || !ms->inv_w2 || !X || !col_node || !col_c || !f) {
        if (f) snprintf(err, errlen, "residual flexibility: out of memory");
        rc = OLE_ENUM;
        goto done;
    }
    for (int k = 0; k < N; k++) ms->inv_w2[k] = 1.0 / ms->w2[k];
    for (int i0 = 0; i0 < nc; ) {
        int nb = 0;
        memset(X, 0, sizeof(double) * (size_t)n * BATCH);
        for (; i0 < nc && nb + 2 <= BATCH; i0++)
            for (int c = 0; c < 2; c++) {
                int dof = c ? m->nodes[i0].dof_r : m->nodes[i0].dof_u;
                if (dof < 0) continue;
                X[(size_t)nb * n + dof] = 1.0;
                col_node[nb] = i0;
                col_c[nb] = c;
                nb++;
            }
        if (nb && ole_klu_solve(f, X, nb)) { snprintf(err, errlen, "residual flexibility: K solve failed"); rc = OLE_ENUM; goto done; }
        for (int j = 0; j < nb; j++) {
            const double *x = X + (size_t)j * n;
            int i = col_node[j], c = col_c[j];
            for (int e = i - 1; e <= i; e++) {          /* the two elements that share node i */
                if (e < 0 || e >= nc - 1) continue;
                int loc = (e == i ? 0 : 2) + c;
                int dofs[4] = { m->nodes[e].dof_u, m->nodes[e].dof_r, m->nodes[e + 1].dof_u, m->nodes[e + 1].dof_r };
                for (int a = 0; a < 4; a++) ms->Fel[(size_t)16 * e + 4 * a + loc] = dofs[a] >= 0 ? x[dofs[a]] : 0.0;
            }
        }
    }
done:
    ole_klu_free(f);
    free(X); free(col_node); free(col_c);
    if (rc) { free(ms->Fel); ms->Fel = NULL; }
    return rc;
}
