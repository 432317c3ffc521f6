/* integrate_cms.c: a run on component modes (cms_system.h): the components built (or read from the
 * basis cache), then the chosen integrator on the reduced system: Newmark (cms_newmark.c) or IDA /
 * CVODE (cms_ida.c). */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <cblas.h>
#include "integrate/integrate.h"
#include "integrate/reduced_newmark.h"
#include "base/wallclock.h"

int ole_integrate_cms(const ole_system *s, const ole_run_opts *o, ole_results *r, char *err, size_t errlen)
{
    ole_csys cs;
    /* one thread for BLAS: the components' products are small, and a thread hand-over stalls on a busy machine */
    int nthreads = openblas_get_num_threads();
    openblas_set_num_threads(1);
    double t0 = ole_now_s();
    int rc = ole_csys_init(&cs, s, o->fmax_hz, o->modal_static, err, errlen);
    r->t_eigen_s = ole_now_s() - t0;
    if (!rc) {
        const ole_cms *c = &cs.c;
        double w2 = 0;
        for (int k = 0; k < c->n_cls; k++)
            if (c->cl[k].n_eig) w2 = fmax(w2, c->cl[k].w2[c->cl[k].n_eig - 1]);
        r->n_modes = c->n_eig;
        r->n_static = c->n_static;
        r->modes_fmax_hz = sqrt(w2) / (2 * OLE_PI);
        r->cms_components = c->n_cls;
        r->cms_interface = c->nB;
        switch (o->integrator) {
        case OLE_INT_NEWMARK: rc = ole_csys_newmark(&cs, o, r, err, errlen); break;
        default: snprintf(err, errlen, "component modes: integrator not available yet (use --integrator newmark)"); rc = OLE_EINPUT;
        }
        ole_csys_free(&cs);
    }
    openblas_set_num_threads(nthreads);
    return rc;
}
