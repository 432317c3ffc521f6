/* modal_system.h: the catenary-pantograph system in modal coordinates (modal_system.c).
 * State y = [q (N), qd (N), z (P), zd (P)] with u = Phi q; explicit first-order form
 * y' = f(t, y):
 *   q'  = qd
 *   qd' = -(alpha + beta w^2) qd - w^2 q - sum_d b_d corr_d + sum_p a_p Fc_p
 *   z'  = zd,  zd_i' = (ds_i - ds_{i-1}) / m_i,  ds_{-1} = Fc - Fc0
 * b_d = Phi[m_d,:] - Phi[c_d,:] (dropper d's two ends), a_p = Phi^T N_p(x)^T (the contact
 * point's Hermite shape values on the modes' nodal values), corr_d and Fc_p the exact laws
 * of system.c (evaluated by ole_system_contact itself on a full-layout scratch state).
 * Basis (integrate_modal.c): the N lowest modes, by default extended by the static
 * correction vectors of the droppers (modal.c: K^-1 of each dropper's force pair,
 * M-orthogonalized and Rayleigh-Ritz diagonalized, so mass I and stiffness diag(w^2)
 * still hold), and the contact point's residual flexibility r(x) (ole_msys_resflex):
 * the penalty spring acts in series with the compliance the basis misses,
 * Fc = kc pen / (1 + kc r).  Without them (modal_static = 0) a slack dropper or the
 * contact point needs modes far above the 20 Hz band (measured: README / report).
 * The Newton matrix cj I - df/dy is diagonal per mode plus low rank (contacts in
 * compression, slack droppers): modal_lin_setup / modal_lin_solve solve it in O(m N)
 * through the Schur complement on the m + 2P low-rank and pantograph unknowns. */
#ifndef OLE_MODAL_SYSTEM_H
#define OLE_MODAL_SYSTEM_H
#include "system/system.h"

/* the most DOFs one functional row of the recovery reads (OLE_SUP_ROW >= 6 curvature DOFs) */
#define OLE_MSYS_FUN_W OLE_SUP_ROW

typedef struct {
    const ole_system *s;
    const ole_model *m;
    int N, P, np, ny, nd, n;   /* basis vectors, pantograph masses, pantographs, state size, droppers, FE DOFs */
    int nct;                   /* contacts (system.h: one per pantograph and contact wire) */
    int n_eig, n_static;       /* of which eigenmodes, static correction vectors */
    double *w2, *cd;           /* w^2, modal damping alpha + beta w^2 */
    double *phic;              /* (2 n_nodes_c) x N row-major: rows of Phi at contact-wire node i's u (2i) and r (2i+1); 0 if fixed */
    double *B;                 /* nd x N row-major: b_d */
    /* the output samples' recovery (ole_msys_sample): one row per recorded quantity, not per DOF */
    int n_rec, *rec_dof;       /* DOF rows: the contact wire's u at every mast (uplift_m, arm_N), written into yfull */
    int n_fun;                 /* functional rows sum_c coef_c Phi[dof_c, :]: n_masts support reactions' dynamic part
                                  (ole_support_functionals), n_masts messenger curvatures at the masts, then the
                                  contact wire's n_cloc stress locations' curvatures (ole_curvature_functional), then the
                                  stitch wires' n_fun - 2 n_masts - n_cloc */
    int n_cloc;
    int *fun_nc, *fun_dof;     /* n_fun; n_fun x OLE_MSYS_FUN_W */
    double *fun_coef, *kd;     /* n_fun x OLE_MSYS_FUN_W; n_fun: one sample's values of the functionals */
    double *phirec;            /* (n_rec + n_fun) x N row-major: the DOF rows, then the functional rows */
    /* output samples queued for one batched recovery (ole_msys_sample): Phi_rec [q_1 .. q_nq]
     * is one dgemm, so Phi_rec (larger than the caches) is read once per batch; the droppers'
     * elongations are B q: the step's own product ms->du where a sample's q is du_q (qhit), one
     * dgemm with B over the others */
    int qcap, nq;
    double *qy, *qt, *qu;      /* qcap x ny states, qcap times, (n_rec + n_fun) x qcap recovered rows */
    size_t *qk;                /* qcap sample indices */
    unsigned char *qhit;       /* qcap: 1 where the sample's q was bitwise du_q (its B q copied into qdh) */
    double *qdh, *qdu, *qg;    /* qcap x nd: B q of the hits, of the others (compact); qcap x N gathered q */
    double *rdu;               /* nd: one sample's elongations */
    double *umax;              /* N: largest |Phi| over the translational DOFs (tolerance scaling) */
    int rows_own;              /* w2, umax, phic, B, phirec allocated here (1) or inside map (0) */
    void *map;                 /* the read-only mapping of a cache entry they point into (modes_cache.c), or NULL */
    size_t map_len;
    double *yfull;             /* 2n + 2P: full-layout scratch state for system.c / run.c helpers */
    double *du;                /* nd: B q at q = du_q (the last ole_msys_rhs or setup) */
    double *du_q;              /* N */
    /* residual flexibility of the contact point (modal_system.c): the quasi-static compliance
     * the basis misses, r(x) = N K^-1 N^T - sum_k (N v_k)^2 / w_k^2, in series with the penalty spring */
    double *Fel;               /* (n_nodes_c - 1) x 16: K^-1 on element i's (u_i, r_i, u_i+1, r_i+1), 0 where fixed; NULL = off */
    double *inv_w2;            /* N: 1 / w^2 */
    double *rgram;             /* (n_nodes_c - 1) x 16: sum_k row_s,k row_t,k / w_k^2 over element i's four rows of Phi,
                                  filled when the contact first reaches the element (rgram_ok); sum a^2 / w^2 = w^T R w */
    unsigned char *rgram_ok;
    double *a;                 /* nct x N: contact vectors (scratch) */
    /* Newton matrix (modal_lin_setup) */
    double cj;
    double lin_scale;          /* integrate_modal.c: factor on b before a solve (CVODE: 1 / gamma) */
    int nw;                    /* low-rank columns in use */
    int *wkind;                /* nw: contact index k or -1 - d (slack dropper d) */
    double *W, *Y, *sig;       /* nw x N rows w_j, Y_j = D^-1 w_j; sign sigma_j */
    double *Dinv;              /* N */
    double *S;                 /* (nw + 2P)^2 LU factors, row-major */
    int *piv;
    double *rhs, *r;           /* nw + 2P; N */
    int cap_w;
    /* the active set (slack droppers, closed contacts) at the last ole_msys_rhs (the modal
     * Newmark step starts from it) */
    unsigned char *act;
    long setups;
} ole_msys;

/* basis: the first n_modes modes of b, then ns static correction vectors (phi_s n x ns, w2_s; may be 0) */
int ole_msys_init(ole_msys *ms, const ole_system *s, const ole_modes *b, int n_modes, const double *phi_s,
                  const double *w2_s, int ns, char *err, size_t errlen);
/* the arrays of a system of n_modes + ns basis vectors; own_rows: w2, umax and the rows phic,
 * B, phirec too, zero, for ole_msys_init to gather; 0: the caller points them into a mapped
 * cache entry (modes_cache.c, ms->map) */
int ole_msys_alloc(ole_msys *ms, const ole_system *s, int n_modes, int ns, int own_rows, char *err, size_t errlen);
/* cd from w2 (Rayleigh damping, diagonal in the M-orthonormal basis) */
void ole_msys_damping(ole_msys *ms);
/* residual flexibility of the contact point: K^-1 blocks of every contact-wire element */
int ole_msys_resflex(ole_msys *ms, char *err, size_t errlen);
/* its size (entries of ms->Fel), and setting it from saved blocks (ms takes Fel) */
size_t ole_msys_resflex_size(const ole_msys *ms);
int ole_msys_resflex_set(ole_msys *ms, double *Fel);   /* OLE_ENUM: out of memory (Fel freed) */
/* static correction vectors (modal.c) */
int ole_modes_static(const ole_model *m, const ole_modes *b, int N, double contact_step_m,
                     double **phi_out, double **w2_out, int *ns_out, char *err, size_t errlen);
/* their completion, shared with the components (cms.c): the static shapes X (n x nl, K^-1 of the loads;
 * taken) M-orthogonalized against the N modes phi, M-orthonormalized and diagonalized on K */
int ole_static_complete(const ole_csc *K, const ole_csc *M, const double *phi, int N, double *X, int nl,
                        double **phi_out, double **w2_out, int *ns_out, char *err, size_t errlen);
void ole_msys_free(ole_msys *ms);
void ole_msys_rhs(ole_msys *ms, double t, const double *y, double *f);
void ole_msys_roots(ole_msys *ms, double t, const double *y, double *g);
/* fill ms->yfull from y: u at the contact elements' DOFs and at the DOF rows (the contact
 * wire at every mast), the pantograph state; returns ms->yfull (what ole_system_contact reads) */
const double *ole_msys_full(ole_msys *ms, double t, const double *y);
/* the scratch state with only what ole_system_contact reads (each pantograph's contact element
 * and the pantograph states): all ole_record_root reads, without the n_rec x N recovery */
const double *ole_msys_contact_state(ole_msys *ms, double t, const double *y);
/* record output sample k at (t, y) through ole_record_sample_rq, queued: the queue is recovered
 * and recorded in order when full and by ole_msys_flush (call it before reading r) */
int ole_msys_sample(ole_msys *ms, ole_results *r, size_t k, double t, const double *y, char *err, size_t errlen);
int ole_msys_flush(ole_msys *ms, ole_results *r, char *err, size_t errlen);
/* cj I - df/dy at (t, y): factorize; solve in place (b -> x) */
int ole_msys_lin_setup(ole_msys *ms, double t, double cj, const double *y);
int ole_msys_lin_solve(ole_msys *ms, double *b);
/* the contact of pantograph p at time t, in two parts: where it is (the element's rows of Phi, the law's shape
 * values w on the free DOFs, the residual flexibility's element form w F w), and the law at the wire's
 * displacement u at the element's four DOFs and the pantograph state zs (2P; NULL: the scratch state's).  ole_msys_contact_eval writes u (and the
 * residual flexibility's uplift) into ms->yfull as the recorder reads it. */
typedef struct {
    int elem, dof[4], rf;
    const double *row[4];
    double w[4], wFw, a2w;     /* a2w = sum_k (w . rows)_k^2 / w_k^2 (when rf) */
} ole_mgeom;
typedef struct {
    ole_contact c;
    double kc_scale;   /* 1 / (1 + kc r) */
    double rx;         /* r: the residual compliance at the contact point (m/N; 0 without it) */
    int lift_dof[2];   /* the DOFs the residual flexibility's uplift was added to in ms->yfull (-1: none) */
    double lift;       /* that uplift (m) */
} ole_mcontact;
void ole_msys_contact_geom(ole_msys *ms, int p, double t, ole_mgeom *g);
/* the law itself for a reduced model: u (the wire at the element's DOFs) and zs (NULL: yfull's) written
 * into the full-layout scratch state yfull, the residual compliance wFw - a2w in series (when g->rf) */
void ole_reduced_contact_law(const ole_system *s, double *yfull, int p, double t, const ole_mgeom *g, const double u[4],
                             const double *zs, ole_mcontact *mc);
/* the recovery's functional rows of any reduced model (the modal system's fun_*): n_masts support
 * reactions, n_masts messenger curvatures at the masts, the contact wire's n_cloc stress locations, then the stitch
 * wires' */
int ole_recovery_functionals(const ole_model *m, int *n_fun, int *n_cloc, int **fun_nc, int **fun_dof, double **fun_coef);
/* the residual flexibility's uplift of contact c (ole_mcontact.lift) added to the recovered curvatures
 * kd (n_fun) and dropper elongations rdu (nd) that read its DOFs */
void ole_recovery_lift(const ole_system *s, int n_fun, const int *fun_nc, const int *fun_dof, const double *fun_coef,
                       const ole_mcontact *c, double *kd, double *rdu);
/* the element's four rows of Phi on q (u, the wire at the element's DOFs) and, unless av is NULL,
 * the contact vector av = sum_s w_s row_s (N), in one pass */
void ole_msys_contact_rows(const ole_msys *ms, const ole_mgeom *g, const double *q, double u[4], double *av);
void ole_msys_contact_eval(ole_msys *ms, int p, double t, const ole_mgeom *g, const double u[4], const double *zs,
                           ole_mcontact *mc);
/* a . b over n entries (four partial sums): the time loops' dot product */
double ole_msys_dot(int n, const double *a, const double *b);
/* ms->du = B q (every dropper's elongation), ms->du_q = q */
void ole_msys_droppers(ole_msys *ms, const double *q);
/* the modal system stepped by Newmark's average acceleration, fixed step (modal_newmark.c) */
int ole_msys_newmark(ole_msys *ms, const ole_run_opts *o, ole_results *r, char *err, size_t errlen);
/* IDA-style residual F = y' - f(t, y) */
void ole_msys_residual(ole_msys *ms, double t, const double *y, const double *yp, double *r);

#endif
