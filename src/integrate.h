/* integrate.h: the time integrators of the coupled system (system.h), each
 * filling the samples and events through record.h.  run.c chooses one. */
#ifndef OLE_INTEGRATE_H
#define OLE_INTEGRATE_H
#include "system.h"

int ole_integrate_ida(const ole_system *s, const ole_run_opts *o, ole_results *r, char *err, size_t errlen);
int ole_integrate_newmark(const ole_system *s, const ole_run_opts *o, ole_results *r, char *err, size_t errlen);
/* modal reduction (integrate_modal.c): basis from o->modes or computed here (r->t_eigen_s) */
int ole_integrate_modal(const ole_system *s, const ole_run_opts *o, ole_results *r, char *err, size_t errlen);

/* an error handler for IDA / CVODE that prints nothing (integrate_ida.c) */
void ole_sundials_quiet(int code, const char *module, const char *function, char *msg, void *data);

#endif
