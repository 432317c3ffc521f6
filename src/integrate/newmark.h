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

/* heads moved from outside (the step API, step.c; newmark_heads.c): per pantograph its mode, OLE_HEAD_CHAIN
 * (its own mass chain, as a run), OLE_HEAD_MOTION (the head's end-of-step displacement z_m given), OLE_HEAD_COMPLIANT
 * (z = z_m - compliance_m_N F, F the end-of-step contact force: an outside model's step, solved with the
 * catenary's) or OLE_HEAD_FORCE (the contact force given: the system's force_given_N); the other masses of a
 * pantograph moved from outside stay at rest.  z_pred: the predictor of the head's displacement. */
typedef struct {
    int mode[OLE_MAX_PANTO];
    double z_m[OLE_MAX_PANTO], zd_m_s[OLE_MAX_PANTO], compliance_m_N[OLE_MAX_PANTO], z_pred[OLE_MAX_PANTO];
} ole_nm_heads;
/* the heads the next steps use (NULL: every pantograph its chain); h must outlive them */
void ole_nm_set_heads(ole_nm *w, const ole_nm_heads *h);
/* newmark_heads.c: the pantograph state z = [z (P), zd (P)] and accelerations za of the pantographs moved from
 * outside: the head at its predictor (predict) or as solved, with its given velocity; the rest at rest */
void ole_nm_heads_state(const ole_nm_heads *h, const ole_system *s, int predict, double *z, double *za);
/* their rows of the condensed system (nq unknowns: the catenaries' nct contacts, contact k pantograph ct_panto[k]'s,
 * then the P pantograph masses) in place of the chains': the head's end-of-step condition, given the contact forces fc
 * (summed over the catenaries) and the head's displacement z of the current iterate */
void ole_nm_heads_rows(const ole_nm_heads *h, const ole_system *s, int nct, const int *ct_panto, int nq, const double *fc,
                       const double *z, double *D, double *db);

#endif
