/* accuracy.c: accuracy against wall time of both integrators on the EN 50318
 * reference at 300 km/h.  The reference answer is IDA at rtol 1e-6, atol 1e-8 m
 * (the setting rtol 1e-7 says how far it is from converged); every
 * setting reports its wall time and its largest statistic error (N; mm for
 * uplift).  usage: bench_accuracy OUT.csv */
#define _DEFAULT_SOURCE 1
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include "olesim.h"

typedef struct { int integrator; double rtol, atol_m, dt_s; } setting;

static const setting settings[] = {
    { OLE_INT_IDA, 1e-4, 1e-6, 0 }, { OLE_INT_IDA, 5e-5, 5e-7, 0 }, { OLE_INT_IDA, 3e-5, 3e-7, 0 },
    { OLE_INT_IDA, 2e-5, 2e-7, 0 }, { OLE_INT_IDA, 1e-5, 1e-7, 0 }, { OLE_INT_IDA, 3e-6, 3e-8, 0 },
    { OLE_INT_IDA, 1e-7, 1e-9, 0 },    /* the reference tightened 10x: is it converged? */
    { OLE_INT_NEWMARK, 0, 0, 2e-3 }, { OLE_INT_NEWMARK, 0, 0, 1e-3 }, { OLE_INT_NEWMARK, 0, 0, 7e-4 },
    { OLE_INT_NEWMARK, 0, 0, 5e-4 }, { OLE_INT_NEWMARK, 0, 0, 3.5e-4 }, { OLE_INT_NEWMARK, 0, 0, 2.5e-4 },
    { OLE_INT_NEWMARK, 0, 0, 1.25e-4 },
};

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* the 8 statistics of one run, and its wall time */
static int run(const ole_model *m, const setting *s, double v[OLE_NQ], double *wall_s)
{
    ole_run_opts o;
    ole_results r = { 0 };
    char err[OLE_ERRLEN];
    ole_run_opts_default(&m->desc, &o);
    o.speed_kmh = 300;
    o.integrator = s->integrator;
    if (s->rtol > 0) { o.rtol = s->rtol; o.atol_m = s->atol_m; }
    if (s->dt_s > 0) o.newmark_dt_s = s->dt_s;
    double t0 = now_s();
    int rc = ole_simulate(m, &o, &r, err, sizeof err);
    *wall_s = now_s() - t0;
    if (!rc) rc = ole_postprocess(m, &r, err, sizeof err);
    if (!rc) ole_case_values(&r, v);
    else fprintf(stderr, "bench_accuracy: %s\n", err);
    ole_results_free(&r);
    return rc;
}

int main(int argc, char **argv)
{
    ole_desc d;
    ole_model *m;
    char err[OLE_ERRLEN];
    double ref[OLE_NQ], v[OLE_NQ], wall;
    if (argc < 2) { fprintf(stderr, "usage: %s OUT.csv\n", argv[0]); return 2; }
    if (ole_desc_load("models/en50318_2002.yaml", NULL, 0, &d, err, sizeof err) ||
        ole_model_compile(&d, &m, err, sizeof err)) { fprintf(stderr, "%s\n", err); return 2; }
    const setting refs = { OLE_INT_IDA, 1e-6, 1e-8, 0 };
    fprintf(stderr, "bench_accuracy: reference (IDA rtol 1e-6) ...\n");
    if (run(m, &refs, ref, &wall)) return 3;
    FILE *f = fopen(argv[1], "w");
    if (!f) { perror(argv[1]); return 4; }
    fprintf(f, "integrator,rtol,dt_s,wall_s,max_error");
    for (int q = 0; q < OLE_NQ - 1; q++) fprintf(f, ",err_%s", ole_quantity_names[q]);
    fprintf(f, "\nreference-ida,1e-06,,%.3f,0", wall);
    for (int q = 0; q < OLE_NQ - 1; q++) fprintf(f, ",%.6g", ref[q]);
    fputc('\n', f);
    for (size_t i = 0; i < sizeof settings / sizeof settings[0]; i++) {
        const setting *s = &settings[i];
        fprintf(stderr, "bench_accuracy: %s %g ...\n", s->integrator == OLE_INT_IDA ? "ida rtol" : "newmark dt",
                s->integrator == OLE_INT_IDA ? s->rtol : s->dt_s);
        if (run(m, s, v, &wall)) continue;
        double worst = 0;
        for (int q = 0; q < OLE_NQ - 1; q++) worst = fmax(worst, fabs(v[q] - ref[q]));
        fprintf(f, "%s,%g,%g,%.3f,%.4f", s->integrator == OLE_INT_IDA ? "ida" : "newmark", s->rtol, s->dt_s, wall, worst);
        for (int q = 0; q < OLE_NQ - 1; q++) fprintf(f, ",%.4f", v[q] - ref[q]);
        fputc('\n', f);
        fflush(f);
    }
    fclose(f);
    ole_model_free(m);
    ole_desc_free(&d);
    return 0;
}
