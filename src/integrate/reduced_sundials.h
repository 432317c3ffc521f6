/* reduced_sundials.h: SUNDIALS IDA or CVODE on a reduced model with a structured Newton solver of its
 * own (reduced_sundials.c): the modal system (integrate_modal.c), the component-mode system
 * (integrate_cms.c).  The model gives its equations and its solver through this table. */
#ifndef OLE_REDUCED_SUNDIALS_H
#define OLE_REDUCED_SUNDIALS_H
#include "system/system.h"

typedef struct {
    void *ctx;
    const char *name;           /* for messages: "modal" */
    const ole_system *s;
    int ny;                     /* state size; y = [coordinates, rates, z, zd], z at zoff */
    int zoff;
    double *lin_scale;          /* set to CVODE's 1/gamma (1 with IDA): lin_solve's b arrives scaled by it */
    void (*rhs)(void *ctx, double t, const double *y, double *f);     /* y' = f (CVODE; IDA's initial y') */
    void (*residual)(void *ctx, double t, const double *y, const double *yp, double *r);   /* IDA's F(t, y, y') */
    int (*lin_setup)(void *ctx, double t, double cj, const double *y);  /* factorize cj dF/dy' + dF/dy (0: ok) */
    int (*lin_solve)(void *ctx, double *b);                            /* b -> the Newton step (0: ok) */
    void (*roots)(void *ctx, double t, const double *y, double *g);    /* ole_system_roots' functions */
    void (*atol)(void *ctx, const ole_run_opts *o, double *a);         /* absolute tolerances (ny) */
    int (*sample)(void *ctx, ole_results *r, size_t k, double t, const double *y, char *err, size_t errlen);
    int (*flush)(void *ctx, ole_results *r, char *err, size_t errlen);
    const double *(*contact_state)(void *ctx, double t, const double *y);   /* what ole_record_root reads */
    const double *(*full)(void *ctx, double t, const double *y);            /* the full-layout state (messages) */
    const long *setups;         /* lin_setup calls (r->jac_evals) */
} ole_rsun;
/* the run to r->simulated_s with IDA (cvode 0) or CVODE, events with the full IDA's hysteresis band */
int ole_rsun_run(const ole_rsun *q, const ole_run_opts *o, ole_results *r, int cvode, char *err, size_t errlen);

#endif
