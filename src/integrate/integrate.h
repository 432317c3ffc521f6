/* integrate.h: the time integrators of the coupled system (system.h), each
 * filling the samples and events through record.h.  run.c chooses one. */
#ifndef OLE_INTEGRATE_H
#define OLE_INTEGRATE_H
#include "system/system.h"

/* IDA on the full system: s with its Jacobian pattern (ole_system_pattern) */
int ole_integrate_ida(const ole_system *s, const ole_run_opts *o, ole_results *r, char *err, size_t errlen);
int ole_integrate_newmark(const ole_system *s, const ole_run_opts *o, ole_results *r, char *err, size_t errlen);
/* modal reduction (integrate_modal.c): basis from o->modes or computed here (r->t_eigen_s) */
int ole_integrate_modal(const ole_system *s, const ole_run_opts *o, ole_results *r, char *err, size_t errlen);
/* component modes per span (integrate_cms.c): the components built here (r->t_eigen_s) */
int ole_integrate_cms(const ole_system *s, const ole_run_opts *o, ole_results *r, char *err, size_t errlen);

/* IDA's pieces that a route's IDA run (route_ida.c) shares (integrate_ida.c).  An event is logged
 * when a dropper's tension or a contact's force passes the band OLE_EVENT_BAND_N beyond zero.
 * Without it a dropper that hovers at zero tension (slack, re-tensioned by its own wire's weight,
 * slack again) has an event function touching zero with zero rate, and IDA stops ("root found
 * at and very near t": melton_like at 185 km/h, t = 2.10 s) or crawls from one root to the next.
 * The laws themselves have no band. */
#define OLE_EVENT_BAND_N 1e-3
/* the sides (+1 taut / in contact) of s's event functions at y and their bands (a force, as a
 * penetration for the contacts); the event functions g moved by the band away from the side */
void ole_ida_root_bands(const ole_system *s, const double *y, signed char *side, double *band);
/* the same from the event functions' values g at the initial state (band may be g itself) */
void ole_ida_bands_of(const ole_system *s, const double *g, signed char *side, double *band);
void ole_ida_band_roots(double *g, const signed char *side, const double *band, int nr);
/* absolute tolerances of s's displacement rows au, velocity rows av, pantograph rows az (2P; may be NULL) */
void ole_ida_atol(const ole_system *s, double atol_m, double *au, double *av, double *az);
/* an error handler for IDA / CVODE that prints nothing (integrate_ida.c) */
void ole_sundials_quiet(int code, const char *module, const char *function, char *msg, void *data);

#endif
