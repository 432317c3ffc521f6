/* reduced_newmark.h: what the reduced models' Newmark steppers (modal_newmark.c, cms_newmark.c) share
 * (modal_newmark.c): the step's small system on the low-rank set and the pantographs, and the time
 * loop with its events and samples. */
#ifndef OLE_REDUCED_NEWMARK_H
#define OLE_REDUCED_NEWMARK_H
#include "reduce/modal_system.h"
#include "reduce/cms_system.h"

/* One average-acceleration step of a reduced model with the end forces F = sum_j theta_j w_j of its
 * low-rank set (closed contacts: theta = Fc, w their contact vectors; slack droppers: theta =
 * f0+ + k_d b_d . q1, w = b_d): with G_ij = w_i . K_eff^-1 w_j and c_i = w_i . (the end state without
 * them), the theta_j and the pantographs' end states solve one small dense system. */
typedef struct {
    const ole_system *s;
    double h, t1;               /* the step, its end (the pantographs' base drive) */
    int nw;
    const int *kind;            /* nw: p (the contact of pantograph p) or -1 - d (slack dropper d) */
    const double *G, *c;        /* nw x nw row-major; nw */
    const double *z0, *zd0, *fzd0;   /* P each: the pantographs at the step's start (z, zd, zd') */
    const double *zr;           /* 2P: the pantograph state the contact law is linearized at (z0 + h zd0, zd0) */
    const ole_mcontact *mc;     /* np: the contact law there */
    /* members from several catenaries (a route's sections; NULL: all of s, the law mc[p]): each member's
     * contact law (contacts) and its catenary's system (droppers: k_d, f0) */
    const ole_mcontact *const *mcw;
    const ole_system *const *sysw;
    double *S, *X;              /* (nw + 2P)^2 scratch; nw + 2P: the solution [theta, z1, zd1] */
    int *piv;
} ole_lowrank_sys;
int ole_lowrank_solve(const ole_lowrank_sys *q);

/* a reduced Newmark stepper for the shared time loop; y = [coordinates, their rates, z, zd], f = y' */
typedef struct {
    void *ctx;
    const char *name;           /* for messages: "modal Newmark" */
    const ole_system *s;
    int ny, zoff;               /* state size; offset of the pantograph states z in y */
    /* the initial state's f and event functions, and the active set the first step assumes */
    int (*start)(void *ctx, double *y0, double *f0, double *g0);
    /* one step to t1: y1, f1, the event functions g1; *cycled: the active set did not settle */
    int (*step)(void *ctx, double t1, const double *y0, const double *f0, double *y1, double *f1, double *g1, int *cycled);
    void (*rhs)(void *ctx, double t, const double *y, double *f);   /* f after a step whose set cycled */
    int (*sample)(void *ctx, ole_results *r, size_t k, double t, const double *y, char *err, size_t errlen);
    int (*flush)(void *ctx, ole_results *r, char *err, size_t errlen);
    const double *(*contact_state)(void *ctx, double t, const double *y);   /* what ole_record_root reads */
} ole_rnm;
int ole_rnm_run(const ole_rnm *q, const ole_run_opts *o, ole_results *r, double h, char *err, size_t errlen);

/* a step's events (sign changes of the event functions g0 -> g1, located by linear interpolation, in index
 * order; yi: ny scratch) to fn with the state there; and a state inside the step (cubic Hermite in time) */
typedef void (*ole_cnm_event_fn)(void *ctx, int k, double t, const double *y, int i, int dir);
void ole_rnm_events(const ole_system *s, int ny, double h, double t0, const double *y0, const double *y1, const double *g0,
                    const double *g1, double *yi, ole_cnm_event_fn fn, void *ctx, int k);
void ole_rnm_interp(int ny, double th, double h, const double *y0, const double *f0, const double *y1, const double *f1, double *yi);

/* the component-mode system stepped by Newmark (cms_newmark.c) */
int ole_csys_newmark(ole_csys *cs, const ole_run_opts *o, ole_results *r, char *err, size_t errlen);
/* the stepper over several component-mode catenaries coupled through the same pantographs (a route's
 * active sections, as newmark.h for the full ones): create, add (own: the catenary's own state arrays,
 * at rest), start; per step: (add), step, events, state (samples), accept, (remove) */
typedef struct ole_cnm ole_cnm;
int ole_cnm_create(ole_cnm **q, const ole_run_opts *o, char *err, size_t errlen);
void ole_cnm_free(ole_cnm *q);
int ole_cnm_add(ole_cnm *q, ole_csys *cs, void *owner, int own, char *err, size_t errlen);
void ole_cnm_remove(ole_cnm *q, int k);
int ole_cnm_start(ole_cnm *q, double panto_z0_m);
int ole_cnm_step(ole_cnm *q, double t1, char *err, size_t errlen);
void ole_cnm_events(ole_cnm *q, int k, double t0, ole_cnm_event_fn fn, void *ctx);
/* catenary k's reduced state y = [x, v, z, zd] at t0 + th h within the last step */
const double *ole_cnm_state(ole_cnm *q, int k, double th);
void ole_cnm_accept(ole_cnm *q);
int ole_cnm_count(const ole_cnm *q);
void *ole_cnm_owner(const ole_cnm *q, int k);
double ole_cnm_step_s(const ole_cnm *q);
void ole_cnm_counters(const ole_cnm *q, long *solves, long *checks);

#endif
