/* record.h: what the integrators report to (record.c): the duration of a run,
 * result storage, the fixed-rate samples and the event log. */
#ifndef OLE_RECORD_H
#define OLE_RECORD_H
#include "system.h"

double ole_run_duration_s(const ole_model *m, const ole_run_opts *o);
int ole_results_alloc(const ole_model *m, const ole_run_opts *o, ole_results *r, char *err, size_t errlen);
/* the same for a given number of samples (a route's section: the samples while it is integrated) */
int ole_results_alloc_n(const ole_model *m, const ole_run_opts *o, size_t n_samples, ole_results *r, char *err, size_t errlen);
/* sample k at time t from the full-layout state y (system.h); OLE_ENUM with a message when the
 * state is not finite, has diverged or has left the line */
int ole_record_sample(const ole_system *s, ole_results *r, size_t k, double t, const double *y,
                      char *err, size_t errlen);
/* the same with the contact wire's dynamic curvature at the stress locations given (kdyn,
 * ole_line_forces_sample_kd; NULL: from y) */
int ole_record_sample_kd(const ole_system *s, ole_results *r, size_t k, double t, const double *y, const double *kdyn,
                         char *err, size_t errlen);
/* the free catenary DOFs ole_record_sample reads from y besides the contact elements' (which
 * ole_system_contact reads): the contact wire at every mast first, then both ends of every
 * dropper, then each messenger support's (a fixed support's neighbours in its row of K: its
 * rotation, the adjacent messenger nodes' displacement and rotation), then those of the
 * contact wire's curvature at its stress locations (stress.c).  Into dofs (NULL: count
 * only); returns the count; may repeat a DOF. */
int ole_record_dofs(const ole_model *m, int *dofs);
/* the same without the curvature DOFs: what ole_record_sample_kd reads when kdyn is given
 * (a reduced model recovers the curvatures as rows of its own: ole_curvature_functional) */
int ole_record_dofs_nocurv(const ole_model *m, int *dofs);
void ole_record_event(ole_results *r, double t, double x, int kind, int index);
/* root i of ole_system_roots crossed in direction dir (+1 rising, -1 falling) */
void ole_record_root(const ole_system *s, ole_results *r, double t, const double *y, int i, int dir);

#endif
