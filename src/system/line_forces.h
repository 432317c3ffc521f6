/* line_forces.h: the forces in the line at every output sample (line_forces.c):
 * dropper tensions, steady-arm forces, messenger support reactions. */
#ifndef OLE_LINE_FORCES_H
#define OLE_LINE_FORCES_H
#include "system/system.h"

/* storage for n_samples (already set in r) and the supports' stiffness rows: before the time loop */
int ole_line_forces_alloc(const ole_model *m, ole_results *r);
void ole_line_forces_free(ole_results *r);
/* sample k from the full-layout state y: reads y at both ends of every dropper, at the
 * contact wire's node at every mast and at the free DOFs of each fixed support's row */
void ole_line_forces_sample(const ole_system *s, ole_results *r, size_t k, const double *y);
/* what a reduced model recovers directly, one row of its basis per quantity, instead of the
 * DOFs they are made of (modal_system.c) */
typedef struct {
    const double *du;       /* nd: dropper elongation u(d_m) - u(d_c), system.c's order */
    const double *sup_dyn;  /* n_masts: support reaction minus its static value (ole_support_functionals) */
    const double *msg_kd;   /* n_masts: the messenger's dynamic curvature at the mast (ole_curvature_functional) */
    const double *cw_kd;    /* n_sloc: the contact wire's dynamic curvature at the stress locations, without the
                               loads (ole_curvature_functional) */
    const double *xw_kd;    /* n_xloc: the stitch wires' dynamic curvature at their stress locations */
} ole_line_rec;
/* the same with those quantities given (rq; NULL: from y): y is then read only at the contact
 * wire's node at every mast (steady arms) */
void ole_line_forces_sample_rq(const ole_system *s, ole_results *r, size_t k, const double *y, const ole_line_rec *rq);
/* nq consecutive samples k0 .. k0 + nq - 1 of a reduced model at once (ole_line_rec's quantities, each
 * series' nq values together: [quantity][ld]); uc (n_masts x nq): the contact wire's u at every mast, or
 * NULL with nq 1: from the full-layout state y.  The samples' contact forces must be recorded first */
typedef struct {
    int nq, ld;                 /* samples; the arrays' series stride (>= nq) */
    const double *du, *sup_dyn, *msg_kd, *cw_kd, *xw_kd, *uc;
    const double *y;
} ole_line_block;
void ole_line_forces_block(const ole_system *s, ole_results *r, size_t k0, const ole_line_block *b);
/* each mast's support reaction minus its static value as a linear functional of the free DOFs,
 * sum_j coef[j] u[dof[j]] (n_masts x OLE_SUP_ROW, dof -1 past the used entries): -k_s u_m when
 * spring-supported, the row of the full K at the support when fixed; OLE_ENUM: out of memory */
int ole_support_functionals(const ole_model *m, int *dof, double *coef);
/* the static values: dropper tension, support reaction, steady-arm force */
double ole_dropper_static_N(const ole_model *m, int i);
double ole_support_static_N(const ole_model *m, int mast);
double ole_arm_static_N(const ole_model *m, int mast);

#endif
