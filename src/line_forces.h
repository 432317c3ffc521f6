/* line_forces.h: the forces in the line at every output sample (line_forces.c):
 * dropper tensions, steady-arm forces, messenger support reactions. */
#ifndef OLE_LINE_FORCES_H
#define OLE_LINE_FORCES_H
#include "system.h"

/* storage for n_samples (already set in r) and the supports' stiffness rows: before the time loop */
int ole_line_forces_alloc(const ole_model *m, ole_results *r);
void ole_line_forces_free(ole_results *r);
/* sample k from the full-layout state y: reads y at both ends of every dropper, at the
 * contact wire's node at every mast and at the free DOFs of each fixed support's row */
void ole_line_forces_sample(const ole_system *s, ole_results *r, size_t k, const double *y);
/* the same with the contact wire's dynamic curvature at the stress locations given (kdyn, n_sloc:
 * sum_c coef u over ole_curvature_functional, without the loads; a reduced model's), so y need
 * not hold the curvature DOFs; kdyn NULL: from y */
void ole_line_forces_sample_kd(const ole_system *s, ole_results *r, size_t k, const double *y, const double *kdyn);
/* the static values: dropper tension, support reaction, steady-arm force */
double ole_dropper_static_N(const ole_model *m, int i);
double ole_support_static_N(const ole_model *m, int mast);
double ole_arm_static_N(const ole_model *m, int mast);

#endif
