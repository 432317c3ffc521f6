/* cms_system.h: the catenary-pantograph system on component modes (cms_system.c).  u = T x (cms.h);
 * state y = [x (nx), v (nx), z (P), zd (P)]:
 *   M_r v' + C_r v + K_r x + T^T (droppers' tension-only correction - contact forces) = 0,
 *   C_r = alpha M_r + beta K_r (the model's Rayleigh damping), pantographs as system.c.
 * The non-linear laws are those of the full model (system.c), evaluated on rows of T: a dropper's
 * elongation b_d . x and the contact element's four DOFs touch one span's basis coordinates and its
 * two masts' interface DOFs.  A span's rows are kept once per class (a pool: [Phi rows | Psi rows]
 * combinations) and evaluated span by span, one small product per span.  The matrices
 * cK K_r + cM M_r are solved by their Schur complement on the interface (ole_cfac): eliminating every
 * span's diagonal modal block leaves a band matrix on the interface DOFs. */
#ifndef OLE_CMS_SYSTEM_H
#define OLE_CMS_SYSTEM_H
#include "reduce/cms.h"
#include "reduce/modal_system.h"
#include "numeric/band.h"

#define OLE_CMS_NB 32           /* the most boundary DOFs of one span (both masts' interfaces) */

/* a linear functional of u = T x: parts in at most two spans (rows of their class's pool) and
 * entries on interface DOFs (x positions, coefficients) */
typedef struct {
    int np, sp[2], row[2];
    int ni, ix[OLE_MSYS_FUN_W];
    double ic[OLE_MSYS_FUN_W];
} ole_crow;

/* a class's rows: row r is A[r * w .. r * w + w - 1] = [its values on the basis (k) | on the class's
 * constraint columns (ncol)]; the first nd are droppers'; key: the local DOFs and coefficients it sums */
typedef struct {
    int n, cap, nd, w;
    double *A;
    int *kn, *kdof;
    double *kcoef;
} ole_cpool;

/* a vector local to one span: e over its basis coordinates (k), b over its boundary DOFs (in the span's order) */
typedef struct {
    int span;
    const double *e;
    double b[OLE_CMS_NB];
} ole_clvec;

/* the contact element of a pantograph at a time */
typedef struct {
    ole_mgeom g;                /* dof, w (the law's shape values), rf, wFw = the residual compliance, a2w = 0 */
    int span;                   /* the element's span (-1: no wire here) */
    int loc[4], xi[4];          /* each DOF: local interior index, or x position (an interface DOF); -1 both: fixed */
} ole_cgeom;

/* cK K_r + cM M_r factorized: per class D = cK w^2 + cM, GD = G / D (row b: G_b,q / D_q), H = G^T D^-1 G;
 * the interface's Schur complement cK K_B + cM M_B - cM^2 sum_s H_s by band Cholesky */
typedef struct {
    double cK, cM;
    double **Dinv, **GD, **H;   /* n_cls each: k; ncol x k; ncol x ncol */
    ole_band band;
    int64_t *map, *spos;        /* KB's entries into the band; per span nb x nb positions in KB's pattern */
    double *sval, *Sd, *L;      /* the Schur complement on KB's pattern; by diagonals; its factor */
    double *rb;                 /* nB scratch */
} ole_cfac;

typedef struct {
    const ole_system *s;
    const ole_model *m;
    ole_cms c;
    int nx, P, np, ny, nd, n, kmax, maxpool;
    ole_cpool *pool;            /* n_cls */
    ole_crow *drow;             /* nd: dropper elongations u(d_m) - u(d_c) */
    int n_fun, n_cloc, *fun_nc, *fun_dof;   /* the recovery's functionals (ole_recovery_functionals; n_cloc: the contact wire's) */
    double *fun_coef;
    ole_crow *frow;             /* n_fun */
    int n_rec, *rec_dof;        /* the contact wire's u at every mast (uplift_m, arm_N) */
    ole_crow *rrow;
    double *ypool;              /* n_spans x maxpool: the pool rows on the last evaluated state */
    double *xc;                 /* kmax + the largest ncol: one span's [eta, class-column values] */
    double *du, *du_x;          /* nd: B x at x = du_x (nx), or at x = du_src */
    const double *du_src;       /* the state du was taken at when its owner keeps it unchanged (ole_csys_droppers) */
    double *kd, *rdu;           /* n_fun, nd: one sample's recovered values */
    double *yfull;              /* 2n + 2P: full-layout scratch state */
    double *umax;               /* nx: each coordinate's largest translational |T| (IDA's tolerances) */
    unsigned char *act;         /* nd + np: slack droppers, closed contacts at the last ole_csys_rhs */
    double *ce;                 /* np x kmax: the contact vectors' basis parts (ole_csys_contact_vec) */
    double *rtmp;               /* 2 nx + 4 nB: ole_csys_rhs's scratch */
    /* n_spans, or NULL (every span): the spans in motion.  A span at rest (0; cms_newmark.c) has its basis
     * coordinates exactly 0 and its pool rows are not evaluated (they stay 0) */
    const unsigned char *active;
    /* the samples' line quantities queued and recorded as blocks (ole_record_block): [quantity][OLE_CMS_QCAP] */
    int nq;
    size_t qk0;                 /* the queue's first sample */
    /* each pantograph's residual-flexibility uplift (ole_recovery_lift) on the functionals and droppers its
     * contact element's two DOFs touch: those, listed for the element's DOFs lkey */
    int lkey[OLE_MAX_PANTO][2], lnf[OLE_MAX_PANTO], lnd[OLE_MAX_PANTO], *lfi, *ldi;
    double *lfc;
    double *qdu, *qkd, *quc;    /* nd, n_fun, n_masts series */
} ole_csys;
/* 16 samples: a long line's queue (2 200 series on 100 spans: 280 KB) stays in the core's cache; 64 (1.1 MB)
 * made each sample's 2 200 strided stores miss it (the 100-span line 6 % slower) */
#define OLE_CMS_QCAP 16

/* the components (cache_dir: the basis cache, NULL: none) and the rows */
int ole_csys_init(ole_csys *cs, const ole_system *s, const ole_cms_opts *co,
                  char *err, size_t errlen);
void ole_csys_free(ole_csys *cs);
/* the pool rows of every span in motion on x into ypool (all: 1 every row, 2 all but the droppers'; 0 the droppers' only) */
void ole_csys_pool_eval(ole_csys *cs, const double *x, int all);
double ole_crow_value(const ole_csys *cs, const ole_crow *r, const double *x);
/* du = every dropper's elongation at x: du_x = x (a copy), or with held du_src = x, its owner clearing du_src
 * before it writes x again (a Newmark stepper's end state: the sample there takes du as it is) */
void ole_csys_droppers(ole_csys *cs, const double *x, int held);
void ole_csys_contact_geom(ole_csys *cs, int p, double t, ole_cgeom *g);
void ole_csys_contact_u(const ole_csys *cs, const ole_cgeom *g, const double *x, double u[4]);
/* the contact vector T^T N^T of pantograph p (its e into cs->ce row p) */
void ole_csys_contact_vec(ole_csys *cs, int p, const ole_cgeom *g, ole_clvec *v);
/* dropper d's row as a local vector (e: kmax scratch) */
void ole_csys_dropper_vec(const ole_csys *cs, int d, ole_clvec *v, double *e);
double ole_clvec_dot(const ole_csys *cs, const ole_clvec *v, const double *x);
/* x (nx) += a v */
void ole_clvec_axpy(const ole_csys *cs, double a, const ole_clvec *v, double *x);
void ole_csys_contact_eval(ole_csys *cs, int p, double t, const ole_cgeom *g, const double u[4], const double *zs,
                           ole_mcontact *mc);
/* the three at once: pantograph p's contact at (t, y) (its geometry into g, the law into mc) */
void ole_csys_contact_at(ole_csys *cs, int p, double t, const double *y, ole_cgeom *g, ole_mcontact *mc);
/* the droppers' tension-only corrections and the contacts' forces added into the right-hand side rv (nx) at
 * (t, y), each pantograph's contact force into fc; the active set into act */
void ole_csys_line_forces(ole_csys *cs, double t, const double *y, double *rv, double *fc);
/* f = y' at (t, y) (the mass solved with fm: cK = 0, cM = 1); the active set into act */
void ole_csys_rhs(ole_csys *cs, const ole_cfac *fm, double t, const double *y, double *f);
void ole_csys_roots(ole_csys *cs, double t, const double *y, double *g);
const double *ole_csys_contact_state(ole_csys *cs, double t, const double *y);
/* sample k: its contact part recorded now, its line quantities queued (recorded when the queue is full,
 * or by ole_csys_flush: before reading r) */
int ole_csys_sample(ole_csys *cs, ole_results *r, size_t k, double t, const double *y, char *err, size_t errlen);
void ole_csys_flush(ole_csys *cs, ole_results *r);
/* y = K_r a + M_r b (nx; sb: 4 nB scratch) */
void ole_csys_km(const ole_csys *cs, const double *a, const double *b, double *y, double *sb);
/* the span kernels: out[j] = row[j] . x (nr rows of nq), y += sum_j c[j] row[j] */
void ole_cms_dots(int nq, int nr, const double *const *row, const double *x, double *out);
void ole_cms_axpys(int nq, int nr, const double *const *row, const double *c, double *y);
int ole_cfac_setup(const ole_csys *cs, ole_cfac *f, double cK, double cM);
void ole_cfac_free(const ole_csys *cs, ole_cfac *f);
/* x = (cK K_r + cM M_r)^-1 x */
void ole_cfac_solve(const ole_csys *cs, const ole_cfac *f, double *x);
/* G_ij = w_i . A^-1 w_j of nw local vectors with their interface loads vh (nw x OLE_CMS_NB): a span's own
 * e_i . D^-1 e_j and vh_i . S^-1 vh_j (z: nB scratch) */
void ole_cfac_gram(const ole_csys *cs, const ole_cfac *f, int nw, const ole_clvec *wv, const double *vh, double *G, double *z);
/* the interface part of A^-1 v for a local v: vhat (nb) = b - cM GD^T e (the load it puts on the interface) */
void ole_cfac_vhat(const ole_csys *cs, const ole_cfac *f, const ole_clvec *v, double *vhat);

/* IDA and CVODE on the component-mode system (cms_newton.c) */
typedef struct {
    ole_csys *cs;
    int cvode;                  /* 1: CVODE (y' = f: its rate rows are accelerations), 0: IDA (F(t, y, y')) */
    double cj, lin_scale;       /* the factorized A's cj; CVODE's 1/gamma, which scales b */
    ole_cfac A, fm;             /* (1 + cj beta) K_r + (cj^2 + cj alpha) M_r; the mass (y' = f) */
    int nw, cap, *kind;         /* the low-rank set: p (a contact) or -1 - d (a slack dropper) */
    double *sig, *vh, *G, *S, *rhs, *ebuf;   /* cap; cap x OLE_CMS_NB; cap^2; (cap + 2P)^2; cap + 2P; cap x kmax */
    ole_clvec *wv;
    int *piv;
    double kc[OLE_MAX_PANTO];
    double *r, *t, *u, *sb;     /* nx scratch (3), 4 nB */
    long setups;
} ole_cnewton;
int ole_cnewton_init(ole_cnewton *q, ole_csys *cs, int cvode);
void ole_cnewton_free(ole_cnewton *q);
void ole_cnewton_residual(ole_cnewton *q, double t, const double *y, const double *yp, double *res);
int ole_cnewton_setup(ole_cnewton *q, double t, double cj, const double *y);
int ole_cnewton_solve(ole_cnewton *q, double *b);
/* absolute tolerances (ny): a basis coordinate's atol over its largest displacement, the interface's as the full model's */
void ole_csys_atol(const ole_csys *cs, const ole_run_opts *o, double *a);

#endif
