/* newmark.h: the Newmark / HHT stepper of integrate_newmark.c over one or several catenaries
 * coupled through the same pantographs: a model's run (ole_integrate_newmark) or a route's
 * active tension sections (route.c), which join at rest and leave while the run goes on.
 * Use: create, add the catenaries present at t = 0, start; then per step: (add), step,
 * check_finite, events, state (samples), accept, (remove). */
#ifndef OLE_NEWMARK_H
#define OLE_NEWMARK_H
#include "system/system.h"

typedef struct ole_nm ole_nm;
/* the pantographs are s's (every catenary's system must have the same pantographs: the same
 * description's, at the same speed); s need only live until the first ole_nm_add */
int ole_nm_create(ole_nm **w, const ole_system *s, const ole_run_opts *o, char *err, size_t errlen);
void ole_nm_free(ole_nm *w);
/* a catenary joins, at rest (its displacements zero); owner is the caller's tag */
int ole_nm_add(ole_nm *w, const ole_system *s, void *owner, char *err, size_t errlen);
void ole_nm_remove(ole_nm *w, int k);
/* t = 0: consistent initial accelerations of the catenaries added so far and the pantographs */
int ole_nm_start(ole_nm *w, char *err, size_t errlen);
/* the step t1 - h -> t1 */
int ole_nm_step(ole_nm *w, double t1, char *err, size_t errlen);
int ole_nm_check_finite(const ole_nm *w, double t, char *err, size_t errlen);
/* root i of catenary k's ole_system_roots crossed at t (dir +1 rising, -1 falling), state y there */
typedef void (*ole_nm_event_fn)(void *ctx, int k, double t, const double *y, int i, int dir);
void ole_nm_events(ole_nm *w, int k, double t0, ole_nm_event_fn fn, void *ctx);
/* catenary k's full-layout state at t0 + th h within the last step (th near 1: the new state) */
const double *ole_nm_state(ole_nm *w, int k, double th);
/* catenary k's full-layout state at the last step's start (end 0) or end (end 1) */
const double *ole_nm_y(const ole_nm *w, int k, int end);
/* after the samples of a step: the new state becomes the old */
void ole_nm_accept(ole_nm *w, double t1);
double ole_nm_step_s(const ole_nm *w);
int ole_nm_count(const ole_nm *w);
void *ole_nm_owner(const ole_nm *w, int k);
void ole_nm_counters(const ole_nm *w, long *res, long *jac, long *fact);

#endif
