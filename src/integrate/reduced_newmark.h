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

/* the component-mode system stepped by Newmark (cms_newmark.c) */
int ole_csys_newmark(ole_csys *cs, const ole_run_opts *o, ole_results *r, char *err, size_t errlen);

#endif
