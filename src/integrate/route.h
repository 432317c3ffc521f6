/* route.h: what route.c (the route's Newmark run) and route_ida.c (its IDA run) take from
 * route_sections.c: the sections' lifecycle (join: compile, system, record; leave: its numbers into the
 * route's results, its record to the hook, freed) and the route's samples. */
#ifndef OLE_ROUTE_H
#define OLE_ROUTE_H
#include "system/system.h"

typedef struct {
    int active, done;
    ole_model *m;
    ole_system s;
    ole_results r;
    size_t k0, cap;           /* its first route sample; samples its record holds */
    size_t nrec;              /* samples recorded */
    void *red;                /* a section reduced by component modes: its ole_csys (cms_system.h); NULL: the full FE model */
} rsec;

#define ROUTE_MAX_ACTIVE 8
typedef struct {
    const ole_route *rt;
    const ole_route_opts *o;
    ole_route_results *res;
    rsec *sec;
    int n_act;
    rsec *act[ROUTE_MAX_ACTIVE];             /* the sections integrated now, in the order they joined */
    double v, h, margin, x0[OLE_MAX_PANTO];  /* speed, step (Newmark) or output interval (IDA), reach beyond a
                                                section's masts, chainage at t = 0 */
    double ys0[OLE_MAX_PANTO];               /* each pantograph's static wire height (its head's reference) */
    int have_ys0;
    size_t ns;
    double bytes_now;
    ole_base_motion base[OLE_MAX_PANTO];     /* the pantographs' base motion over the route's chainage (every section's) */
} rrun;

/* pantograph p's chainage at t */
double route_xp(const rrun *R, int p, double t);
int route_reached(const rrun *R, int i, double t);
int route_passed(const rrun *R, int i, double t);
/* section i joins at t_on (its first sample k0): compiled, its system and record made, appended to act */
int route_join(rrun *R, int i, double t_on, size_t k0, char *err, size_t errlen);
/* section i leaves at t_off: taken out of act, its record to the hook, freed */
int route_leave(rrun *R, int i, double t_off, char *err, size_t errlen);
/* route sample k at tk from the states y[c] (full layout) of the sections act[c] */
int route_sample(rrun *R, size_t k, double tk, const double *const *y, char *err, size_t errlen);
/* the head reference from the sections active at t = 0, set in each of their systems */
void route_head_reference(rrun *R);
int route_ida_run(rrun *R, char *err, size_t errlen);
/* a Newmark stepper over the active sections, for the route's time loop (route.c: the full sections' newmark.h,
 * route_cms.c: component modes); w is the stepper, created by the first join */
typedef struct {
    int (*join)(rrun *R, void **w, int i, double t_on, size_t k0, char *err, size_t errlen);
    int (*leave)(rrun *R, void *w, int i, double t_off, char *err, size_t errlen);
    int (*start)(rrun *R, void *w, char *err, size_t errlen);
    int (*step)(rrun *R, void *w, double t1, char *err, size_t errlen);
    void (*events)(rrun *R, void *w, double t0);
    int (*sample)(rrun *R, void *w, size_t k, double tk, double th, char *err, size_t errlen);
    void (*accept)(void *w, double t1);
    double (*step_s)(const void *w);
} route_stepper;
int route_loop(rrun *R, const route_stepper *st, void **w, char *err, size_t errlen);
/* the stepper of the sections reduced by component modes (route_cms.c) */
extern const route_stepper route_cms_stepper;
void route_cms_free(void *w, ole_route_results *res);
/* a section's storage freed (its reduced system, record, system, model) */
void route_sec_free(rsec *q);

#endif
