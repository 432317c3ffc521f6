/* cosim.c: co-simulation through olesim's step API (olesim.h, "stepping from outside";
 * docs/stepping.md): the catenary of a model stepped by olesim, the pantograph written here
 * (outside_pantograph.h: the model's own lumped-mass data, its own Newmark step), coupled
 * three ways, and the EN 50318 statistics of each against the run with olesim's built-in
 * pantograph (Newmark, the same step):
 *   compliant  every step the pantograph gives its head's end-of-step displacement as an affine
 *              function of the end-of-step contact force (z_free, compliance); olesim solves the
 *              force with the wire, the pantograph then takes its step with it: no lag;
 *   explicit   the pantograph steps first, with the force olesim extrapolated at the last step
 *              (force_next_N), and gives its head's displacement and velocity (a rig's measured
 *              head, OLE_HEAD_MOTION): a lag of O(h^2) in the force;
 *   lagged     the same with the last step's force as it was: a lag of one step.
 * usage: cosim [MODEL] [--speed KMH] [KEY=VALUE ...]   (default models/en50318_2002.yaml)
 * Exit 0 when the compliant coupling's seven statistics lie within 0.1 N of the built-in's.
 * Build: make -C examples cosim (an installed olesim), or make build/cosim in the checkout. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <olesim.h>
#include "outside_pantograph.h"

enum { COMPLIANT, EXPLICIT, LAGGED, N_COUPLINGS };
static const char *const NAMES[N_COUPLINGS] = { "compliant", "explicit", "lagged" };

/* the model's run of pantograph 0 stepped with `coupling`: force samples at every step (k = 0: t = 0) */
static int cosimulate(const ole_model *m, double speed_kmh, int coupling, double **x_out, double **f_out, size_t *n_out)
{
    char err[OLE_ERRLEN];
    ole_step_opts so;
    ole_step_opts_default(&so);
    so.speed_kmh = speed_kmh;
    ole_stepper *st;
    int rc = ole_step_open(m, &so, &st, err, sizeof err);
    if (rc) { fprintf(stderr, "cosim: %s\n", err); return rc; }
    ole_step_info info;
    ole_step_get_info(st, &info);
    const ole_panto_def *pd = &m->desc.panto[0];
    outside_panto op;
    if (op_init(&op, pd->n_masses, pd->mass_kg, pd->k_N_m, pd->c_Ns_m, info.static_force_N[0], info.dt_s)) {
        fprintf(stderr, "cosim: the pantograph's step matrix is singular\n");
        ole_step_free(st);
        return OLE_EINPUT;
    }
    size_t n = (size_t)ceil(info.duration_s / info.dt_s - 1e-9) + 1;
    double *x = malloc(sizeof *x * n), *f = malloc(sizeof *f * n);
    ole_head_in in[OLE_MAX_PANTO];
    ole_head_out out[OLE_MAX_PANTO];
    memset(in, 0, sizeof in);            /* pantographs 1.. (if any): the model's own */
    x[0] = info.x0_m[0];
    f[0] = info.static_force_N[0];
    double f_next = f[0];
    for (size_t k = 1; k < n && !rc; k++) {
        if (coupling == COMPLIANT) {
            in[0].mode = OLE_HEAD_COMPLIANT;
            op_predict(&op, &in[0].z_m, &in[0].zd_m_s, &in[0].compliance_m_N);
        } else {                         /* the pantograph first, with the force it is told to expect */
            op_step(&op, f_next);
            in[0].mode = OLE_HEAD_MOTION;
            in[0].z_m = op.z[0];
            in[0].zd_m_s = op.v[0];
        }
        rc = ole_step(st, in, out, err, sizeof err);
        if (rc) { fprintf(stderr, "cosim: %s\n", err); break; }
        if (coupling == COMPLIANT) op_step(&op, out[0].force_N);
        f_next = coupling == EXPLICIT ? out[0].force_next_N : out[0].force_N;
        x[k] = out[0].x_m;
        f[k] = out[0].force_N;
    }
    ole_step_free(st);
    *x_out = x; *f_out = f; *n_out = n;
    return rc;
}

/* EN 50318 statistics of force samples f at positions x (fs Hz), the model's filter and window */
static int stats_of(const ole_model *m, const double *x, const double *f, size_t n, double fs, ole_force_stats *s)
{
    double *ff = malloc(sizeof *ff * n);
    int rc = !ff || ole_lowpass_desc(&m->desc, f, n, fs, ff) ||
             ole_force_stats_compute(x, f, ff, n, m->desc.window_m[0], m->desc.window_m[1], s);
    free(ff);
    return rc ? OLE_ENUM : OLE_OK;
}

static void stat_values(const ole_force_stats *s, double v[7])
{
    double t[7] = { s->mean_N, s->std_N, s->stat_max_N, s->stat_min_N, s->max_N, s->min_N, s->loss_pct };
    memcpy(v, t, sizeof t);
}

int main(int argc, char **argv)
{
    char err[OLE_ERRLEN];
    const char *path = "models/en50318_2002.yaml", *sets[64];
    int n_sets = 0;
    double speed = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--speed") && i + 1 < argc) speed = atof(argv[++i]);
        else if (strchr(argv[i], '=') && n_sets < 64) sets[n_sets++] = argv[i];
        else path = argv[i];
    }
    ole_desc d;
    ole_model *m;
    int rc = ole_desc_load(path, sets, n_sets, &d, err, sizeof err);
    if (rc) { fprintf(stderr, "cosim: %s\n", err); return rc; }
    rc = ole_model_build(&d, &m, err, sizeof err);
    ole_desc_free(&d);
    if (rc) { fprintf(stderr, "cosim: %s: %s\n", path, err); return rc; }

    ole_run_opts o;                      /* the built-in pantograph: a Newmark run */
    ole_results r;
    ole_run_opts_default(&m->desc, &o);
    o.integrator = OLE_INT_NEWMARK;
    if (speed > 0) o.speed_kmh = speed;
    rc = ole_run_model(m, &o, &r, err, sizeof err);
    if (rc) { fprintf(stderr, "cosim: %s: %s\n", path, err); ole_model_free(m); return rc; }
    double ref[7], v[N_COUPLINGS][7], worst[N_COUPLINGS] = { 0 };
    stat_values(&r.stats[0], ref);
    for (int c = 0; c < N_COUPLINGS && !rc; c++) {
        double *x = NULL, *f = NULL;
        size_t n;
        ole_force_stats s;
        rc = cosimulate(m, o.speed_kmh, c, &x, &f, &n);
        if (!rc) rc = stats_of(m, x, f, n, 1.0 / o.newmark_dt_s, &s);
        if (!rc) stat_values(&s, v[c]);
        for (int q = 0; !rc && q < 7; q++) worst[c] = fmax(worst[c], fabs(v[c][q] - ref[q]));
        free(x); free(f);
    }
    if (!rc) {
        static const char *const q_names[7] = { "mean_N", "std_N", "stat_max_N", "stat_min_N", "max_N", "min_N", "loss_pct" };
        printf("%s at %g km/h, Newmark %g ms; pantograph 0 stepped outside olesim, against olesim's built-in one\n",
               m->desc.name, o.speed_kmh, 1e3 * o.newmark_dt_s);
        printf("%-12s %10s %12s %12s %12s\n", "statistic", "built-in", NAMES[0], NAMES[1], NAMES[2]);
        for (int q = 0; q < 7; q++)
            printf("%-12s %10.4f %12.4f %12.4f %12.4f\n", q_names[q], ref[q], v[0][q], v[1][q], v[2][q]);
        printf("%-12s %10s %12.2e %12.2e %12.2e\n", "largest diff", "", worst[0], worst[1], worst[2]);
        printf("the compliant coupling within 0.1 N of the built-in pantograph: %s\n", worst[COMPLIANT] <= 0.1 ? "yes" : "NO");
    }
    ole_results_free(&r);
    ole_model_free(m);
    return rc ? rc : worst[COMPLIANT] <= 0.1 ? 0 : 1;
}
