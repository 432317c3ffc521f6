/* cmd_modes.c: olesim modes MODEL: the catenary's natural frequencies with every dropper taut
 * (spectrum slicing, every slice checked by inertia). */
#include <unistd.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"
#include "cli/cli.h"
#include "cli/cli_files.h"
#include "base/wallclock.h"

int ole_cmd_modes(int argc, char **argv)
{
    ole_cli_opts a;
    ole_desc d;
    ole_model *m;
    char err[OLE_ERRLEN], tmp[4200];
    int rc = ole_cli_open_model(argc, argv, "modes", &a, &d, &m);
    if (rc) return rc;
    int nev = a.count ? a.count : (a.fmax_hz > 0 ? 0 : 10), got = 0;
    double *lam = NULL, *res = NULL, t0 = ole_now_s();
    ole_slice_info si;
    ole_slice_opts so = { 0 };
    ole_cli_progress_t pr = { .t0 = t0, .label = "eigen-solve" };
    if (isatty(2)) { so.progress = ole_cli_progress; so.progress_ctx = &pr; }
    rc = ole_eig_slice(&m->K, &m->M, nev, pow(2 * OLE_PI * a.fmax_hz, 2), &so, &got, &lam, NULL, &res, &si, err, sizeof err);
    ole_cli_progress_end(&pr);
    double t_eig = ole_now_s() - t0;
    if (rc) fprintf(stderr, "olesim: %s: modes: %s\n", a.model, err);
    if (!rc) {
        FILE *f = a.csv ? ole_cli_open_tmp("", a.csv, tmp, sizeof tmp) : NULL;
        if (a.csv && !f) rc = OLE_EIO;
        if (f) fprintf(f, "mode,frequency_hz,residual\n");
        printf("%s: natural frequencies, all droppers taut (%d DOFs)\n", d.name, m->n_dof);
        for (int i = 0; i < got; i++) {
            double fhz = sqrt(fmax(lam[i], 0)) / (2 * OLE_PI);
            if (i < 50 || i >= got - 5) printf("  %4d %12.6f Hz\n", i + 1, fhz);
            else if (i == 50) printf("  ...\n");
            if (f) fprintf(f, "%d,%.9f,%.3e\n", i + 1, fhz, res[i]);
        }
        printf("%d modes in %d slices (%d by ARPACK, %d retried), every slice checked by inertia; max residual "
               "|K phi - lambda M phi| / |K phi| = %.2e; %.2f s\n", got, si.n_slices, si.n_arpack, si.n_retries,
               si.resid_max, t_eig);
        if (f) rc = ole_cli_commit_tmp("", f, tmp, a.csv);
    }
    free(lam);
    free(res);
    ole_slice_info_free(&si);
    ole_cli_close_model(&d, m);
    return rc;
}
