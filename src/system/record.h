/* record.h: what the integrators report to (record.c): the duration of a run,
 * result storage, the fixed-rate samples and the event log. */
#ifndef OLE_RECORD_H
#define OLE_RECORD_H
#include "system/system.h"
#include "system/line_forces.h"

double ole_run_duration_s(const ole_model *m, const ole_run_opts *o);
int ole_results_alloc(const ole_model *m, const ole_run_opts *o, ole_results *r, char *err, size_t errlen);
/* the same for a given number of samples (a route's section: the samples while it is integrated) */
int ole_results_alloc_n(const ole_model *m, const ole_run_opts *o, size_t n_samples, ole_results *r, char *err, size_t errlen);
/* sample k at time t from the full-layout state y (system.h); OLE_ENUM with a message when the
 * state is not finite, has diverged or has left the line */
int ole_record_sample(const ole_system *s, ole_results *r, size_t k, double t, const double *y,
                      char *err, size_t errlen);
/* the same with the line forces' quantities given (rq: line_forces.h; NULL: from y): y is then
 * read only where ole_system_contact reads it (each pantograph's contact element and state)
 * and at the contact wire's node at every mast (uplift_m, arm_N) */
int ole_record_sample_rq(const ole_system *s, ole_results *r, size_t k, double t, const double *y, const ole_line_rec *rq,
                         char *err, size_t errlen);
/* its two parts: the pantographs' (contact point, force, head, wire; the divergence checks) of sample k,
 * and for a reduced model a block of nq consecutive samples k0 .. of the rest (line_forces.h: b->uc the
 * contact wire's u at every mast, the uplift) once their contact parts are recorded */
int ole_record_sample_contacts(const ole_system *s, ole_results *r, size_t k, double t, const double *y, char *err, size_t errlen);
void ole_record_block(const ole_system *s, ole_results *r, size_t k0, const ole_line_block *b);
void ole_record_event(ole_results *r, double t, double x, int kind, int index);
/* the same for a contact event on contact wire `wire` */
void ole_record_event_w(ole_results *r, double t, double x, int kind, int index, int wire);
/* root i of ole_system_roots crossed in direction dir (+1 rising, -1 falling) */
void ole_record_root(const ole_system *s, ole_results *r, double t, const double *y, int i, int dir);

#endif
