/* cms.h: component mode synthesis of the catenary (cms.c): Craig-Bampton per span.
 * Every free DOF is either on an interface (its node at a mast, or coupled across one) or
 * inside one span.  A span's interior motion is u_I = Phi eta + Psi u_B: the fixed-interface
 * normal modes Phi up to a frequency (K_II phi = w^2 M_II phi), optionally static (attachment)
 * vectors of its droppers completed against them, and the constraint modes
 * Psi = -K_II^-1 K_IB of its boundary DOFs, which stay physical.  The reduced coordinates x
 * are numbered along the line: mast 0's interface DOFs, span 0's eta, mast 1's, span 1's, ...
 * so that every span's rows of u = T x lie in one segment [B_s, eta_s, B_s+1] of x.  Reduced
 * matrices: K_r = diag(w^2) + K_B (the condensed interface stiffness), M_r = I + G + G^T + M_B
 * (G: the modes' mass coupling to their span's interfaces): block-banded.  Spans whose
 * component matrices agree (OLE_CMS_SHARE_TOL) share one class: one eigen-solve, one set of
 * constraint modes, one G. */
#ifndef OLE_CMS_H
#define OLE_CMS_H
#include "system/system.h"

/* two spans share a component when their interior and interface-coupling K and M agree entry by
 * entry within this fraction of the largest entry (with the same DOF layout by wire role and the same
 * dropper DOFs).  The static design leaves spans of one type a little different (the droppers' designed
 * lengths, hence their lumped masses and, with EA given, their stiffness): 1e-5 takes spans whose
 * droppers differ by up to about 0.1 mm (0.09 kg/m droppers, 0.4 kg largest mass entry) as one, and the
 * shared basis then misses their own by that fraction of a frequency */
#define OLE_CMS_SHARE_TOL 1e-5

typedef struct {
    int ni;                     /* interior DOFs */
    int n_eig, n_static, k;     /* fixed-interface modes, static vectors, k = n_eig + n_static */
    double *w2;                 /* k: w^2 of the modes (ascending), then the static vectors' Ritz values */
    double *phi;                /* ni x k row-major: interior DOF i's row of the basis */
    int ncol, cap_col;          /* constraint columns: the boundary couplings met in its spans */
    int *col_nz;                /* ncol: entries of each column of K_IB (and M_IB, on the same rows) */
    int **col_row;              /* ncol: their local interior rows */
    double **col_k, **col_m;    /* ncol: the K_IB and M_IB values */
    double *psi;                /* ni x ncol row-major: the constraint modes */
    double *G;                  /* ncol x k row-major: row b = Phi^T (M_II psi_b + M_Ib) */
    double *Mcc, *Kcc;          /* ncol x ncol row-major: the columns' parts of the interface M and K */
    ole_csc Kii, Mii;           /* the interior matrices (of its first span) */
    double kmax, mmax;          /* their largest |entry| (the sharing tolerance's scale) */
    unsigned char *lay;         /* ni: 2 role + (1 for a rotation) of each interior DOF (its wire's ole_wire_role) */
    int nl, *load;              /* dropper DOF pairs inside: nl x 2 local indices (c, m; -1: not inside) */
    int n_el, *el_loc;          /* contact-wire elements of its spans: n_el x 4 local indices of (u_i, r_i, u_j, r_j) */
    double *Rel;                /* n_el x 16: K_II^-1 - Phi diag(1/w^2) Phi^T on each element's DOFs (NULL: none) */
    int n_spans;                /* spans of this class */
    double t_eigen_s;           /* its eigen-solve, static vectors and constraint modes */
} ole_cms_class;

typedef struct {
    int cls, ni, nb;
    int *idof;                  /* ni: the FE DOFs of its interior, ascending (the class's local order) */
    int *bif;                   /* nb: the interface index (ole_cms.B) of each boundary DOF (those of its two masts) */
    int *bcol;                  /* nb: the class column of each */
    int lo, eo, hi;             /* its segment [lo, hi) of x; its basis coordinates at eo .. eo + k - 1 */
    int el0;                    /* its first contact-wire element (element e: nodes e, e + 1 of the contact wire) */
} ole_cms_span;

typedef struct {
    const ole_model *m;
    int n, n_spans, n_masts, n_cls, nB, nx;
    ole_cms_span *sp;
    ole_cms_class *cl;
    int *B;                     /* nB: the FE DOF of interface index i (by mast, then DOF) */
    int *bm0;                   /* n_masts + 1: mast j's interface indices bm0[j] .. bm0[j+1] - 1 */
    int *xB;                    /* nB: position of interface index i in x */
    int *dof_span;              /* n: the span of an interior DOF, -1 for an interface DOF */
    int *dof_loc;               /* n: its local interior index, or its interface index */
    ole_csc KB, MB;             /* interface K and M (nB x nB, full storage): K_BB + K_BI Psi, the mass likewise */
    double fmax_hz;             /* the modes kept: every fixed-interface mode up to this frequency */
    int static_vectors, resflex;
    int n_eig, n_static;        /* summed over the spans */
    int n_cached, n_stale;      /* components read from the cache; entries found invalid (recomputed) */
    int n_foreign;              /* entries of the other byte order (recomputed, left as they are) */
    double t_build_s;           /* the whole build (wall s) */
} ole_cms;

/* what the components keep: every span's fixed-interface modes up to fmax_hz (INFINITY: all of them),
 * its droppers' static vectors (static_vectors), its contact-wire elements' residual flexibility (resflex) */
typedef struct {
    double fmax_hz;
    int static_vectors, resflex;
    const char *cache_dir;      /* the basis cache (modes_cache.c's folder; NULL: none): a component found there is read, a new one saved */
    double cache_max_bytes;     /* the folder's size limit after the new components are saved (0: none; ole_modes_cache_trim) */
} ole_cms_opts;
/* the components of m (s: its droppers' DOF pairs) */
int ole_cms_build(const ole_model *m, const ole_system *s, const ole_cms_opts *o, ole_cms *c, char *err, size_t errlen);
void ole_cms_free(ole_cms *c);
/* dense (nx) += coef * (row of T at FE DOF dof), widening [*lo, *hi) over what it touched */
void ole_cms_add_row(const ole_cms *c, int dof, double coef, double *dense, int *lo, int *hi);
/* u (n FE DOFs) = T x */
void ole_cms_expand(const ole_cms *c, const double *x, double *u);
/* the reduced matrices T^T M T, T^T K T on x (nx x nx, full storage) */
int ole_cms_matrices(const ole_cms *c, ole_csc *Mr, ole_csc *Kr);
/* the cache (cms_cache.c): a component's key (the hash of what determines its basis); its entry saved
 * (0 or -1) or read into the class (OLE_CACHE_HIT / _ABSENT / _INVALID of modes_cache.h) */
uint64_t ole_cms_class_key(const ole_cms *c, int cls);
int ole_cms_cache_save(const char *dir, uint64_t key, const ole_cms_class *k);
int ole_cms_cache_load(const char *dir, uint64_t key, int resflex, ole_cms_class *k);

#endif
