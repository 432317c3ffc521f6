/* system.h: the coupled catenary-pantograph system as the integrators see it:
 * state layout, residual F(t, y, y') of the DAE, its Jacobian dF/dy + cj dF/dy'
 * on a fixed sparsity pattern, and the event functions (dropper tension,
 * contact penetration).  State y = [u (n), v (n), z (P), zd (P)]: catenary
 * displacements from static and velocities, pantograph mass displacements
 * from their static positions and velocities. */
#ifndef OLE_SYSTEM_H
#define OLE_SYSTEM_H
#include "olesim.h"
#include "numeric/band.h"
#include "system/base_motion.h"

/* contacts: one per pantograph and contact wire, pantograph by pantograph (contact k: pantograph
 * k / ncw, contact wire k % ncw; with one contact wire contact k is pantograph k) */
#define OLE_MAX_CT (2 * OLE_MAX_PANTO)

typedef struct {
    const ole_model *m;
    int n, P, N;               /* catenary DOFs, pantograph masses, state size */
    int np;                    /* pantographs */
    int ncw, nct;              /* contact wires (ole_model.n_cw), contacts np ncw */
    double hoff_m[OLE_MAX_PANTO];  /* the head's static height above ys0_m: fc0 / kc on one wire; on twin wires
                                      the height at which the contacts' penalty forces add up to fc0 */
    int zoff[OLE_MAX_PANTO];   /* index of pantograph p's head in z */
    double v_m_s;              /* train speed */
    double x0_m[OLE_MAX_PANTO];    /* pantograph position at t = 0 */
    double ys0_m[OLE_MAX_PANTO];   /* static wire height there */
    double fc0_N[OLE_MAX_PANTO];   /* static contact force */
    double ext_N[OLE_MAX_PANTO * OLE_MAX_PMASS]; /* constant forces on pantograph masses */
    int moving_force;
    const double *force_given_N;   /* NULL, or per pantograph the contact force given from outside (NAN: the
                                      penalty law; the step API's force-driven heads, integrate/step.c) */
    double line_m;
    /* off the line (x < 0, x > line_m) the wire is rigid and level (0, a single section: the run's approach) or
       absent (1: a route's tension section, whose wire another section's continues) */
    int no_contact_before, no_contact_after;
    /* droppers in the dynamic model (not missing) */
    int nd;
    int *d_c, *d_m;            /* free DOF of the contact / messenger end (-1 if fixed) */
    double *d_k, *d_flin0;     /* stiffness, linear-law tension in the static state */
    double *d_x;
    /* Jacobian pattern and where each block lands in it: built by ole_system_pattern (empty until then) */
    ole_csc J;
    int64_t *pos_Kvu, *pos_Kvv;     /* K-pattern entry p -> J position (rows v, cols u / v) */
    int64_t *pos_uu, *pos_uv;       /* n: (i, i) and (i, n + i) */
    int64_t *pos_vz, *pos_zu;       /* np x n: head coupling, -1 where the DOF is not on the contact wire */
    int64_t *pos_pp;                /* P x (2P): pantograph rows z/zd, cols z/zd (dense small block) */
    int64_t *pos_drop;              /* nd x 4: (c,c) (m,m) (c,m) (m,c) in the u-column block */
    /* K and M by diagonals (band.c) for the structural forces, C = beta K + alpha M */
    ole_band band;
    int64_t *band_map;              /* K-pattern entry -> by-diagonals position (-1: upper triangle) */
    double *Kd, *Md;
    double ray_a, ray_b;
    double *scr;                    /* 2n: u + beta v, a + alpha v */
    /* the pantographs' base motion: built by ole_system_init from the model's pantographs (over the model's
       chainage and travel), or a route's shared ones (ole_system_use_base); base[p] NULL: the base stands still */
    ole_base_motion base_own[OLE_MAX_PANTO];
    const ole_base_motion *base[OLE_MAX_PANTO];
} ole_system;

int ole_system_init(ole_system *s, const ole_model *m, const ole_run_opts *o, char *err, size_t errlen);
/* the DAE's Jacobian pattern J and the pos_* maps into it, once (a second call does nothing): for what forms
 * the Jacobian (IDA: ole_system_jacobian, ida_reduced.c; a route's sections).  Newmark and the modal drivers
 * step on K and M by diagonals and never need it: for the reference model it is most of the set-up's
 * allocations (2 MB of triplets, 2 MB of pattern and maps) */
int ole_system_pattern(ole_system *s, char *err, size_t errlen);
void ole_system_free(ole_system *s);
/* contact k (its pantograph ole_system_contact_panto): position, force, penetration, element DOFs (free, -1
 * fixed) and shape values */
typedef struct { double x_m, force_N, pen_m, wire_m, N[4]; int dof[4]; int on_line; } ole_contact;
void ole_system_contact(const ole_system *s, int k, double t, const double *y, ole_contact *c);
/* where contact k is at t: x_m, on_line, the element's shape values N and free DOFs (-1: fixed or off
 * the line), its nodes ni, nj (on contact wire k % ncw); 0 (and nothing else) where this model has no wire */
int ole_system_contact_where(const ole_system *s, int k, double t, ole_contact *c, int *ni, int *nj);
/* contact k's pantograph */
static inline int ole_system_contact_panto(const ole_system *s, int k) { return s->ncw > 1 ? k / s->ncw : k; }
void ole_system_residual(const ole_system *s, double t, const double *y, const double *yp, double *r);
/* the force rows of the residual alone: rv (n) = M a + C v + K u + droppers - contacts and
 * rzd (P) = pantograph mass rows, for the state y, catenary accelerations a, pantograph zdd */
void ole_system_force_rows(const ole_system *s, double t, const double *y, const double *a, const double *zdd,
                           double *rv, double *rzd);
/* the same without M a + C v + K u: droppers' tension-only law and contacts added into rv
 * (only at dropper and contact DOFs), pantograph rows set in rzd */
void ole_system_sparse_forces(const ole_system *s, double t, const double *y, const double *zdd,
                              double *rv, double *rzd);
/* its two halves: droppers and contacts into rv, each pantograph's contact force (the sum over its
 * contacts) into fc (np), and each contact's into fck (nct; may be NULL);
 * the pantograph rows rzd for given contact forces fc (the sum over the wires of a route) */
void ole_system_catenary_forces(const ole_system *s, double t, const double *y, double *rv, double *fc);
void ole_system_catenary_forces_k(const ole_system *s, double t, const double *y, double *rv, double *fc, double *fck);
/* the catenary rows of ole_system_force_rows alone (fc: each pantograph's contact force) */
void ole_system_catenary_rows(const ole_system *s, double t, const double *y, const double *a, double *rv, double *fc);
void ole_system_panto_rows(const ole_system *s, double t, const double *fc, const double *y, const double *zdd, double *rzd);
/* the force of pantograph p's base on its lowest mass through the chain's lowest spring and damper at t,
 * beyond the static one: k zb + c zb' (N; 0 when the base stands still) */
double ole_system_base_force(const ole_system *s, int p, double t);
/* base[p] = b + p for every pantograph (b: np motions the caller keeps), the own ones freed */
void ole_system_use_base(ole_system *s, const ole_base_motion *b);
void ole_system_jacobian(const ole_system *s, double t, double cj, const double *y, double *Jval);
/* g[0..nd-1]: dropper tension (N); g[nd + k]: contact k's penetration (m) */
void ole_system_roots(const ole_system *s, double t, const double *y, double *g);
int ole_system_nroots(const ole_system *s);
/* pantograph p's equations at t under the contact force fc as y' = f: fz = zd, fzd (its masses' rows; z, zd: P;
 * the base's drive on the lowest mass included) */
void ole_system_pantograph_rhs(const ole_system *s, int p, double t, double fc, const double *z, const double *zd, double *fz,
                               double *fzd);
/* cj I - J of the pantographs' own equations into rows and columns off .. off + 2P of the n x n
 * row-major S (z, then zd), added to what is there (the contact coupling is the caller's) */
void ole_system_pantograph_block(const ole_system *s, double cj, double *S, int n, int off);
/* 1 when pantograph p's contact force is given from outside (force_given_N), not the penalty law's */
static inline int ole_system_force_given(const ole_system *s, int p)
{
    return s->force_given_N && s->force_given_N[p] == s->force_given_N[p];
}
/* absolute head height of pantograph p */
double ole_system_head_m(const ole_system *s, int p, const double *y);

#endif
