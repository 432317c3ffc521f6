/* run_model.c: olesim's C library from a program of one's own.  Loads a model
 * file with overrides given as KEY=VALUE (the same dotted paths as `olesim run
 * --set`), changes one parameter in the description itself (the pantograph's
 * static force, -f N), compiles, runs (Newmark unless the model or a KEY=VALUE
 * says otherwise), post-processes, and prints the EN 50318 statistics of
 * pantograph 0.  Build: see examples/Makefile (pkg-config --cflags --libs olesim).
 * usage: run_model MODEL [-f STATIC_FORCE_N] [KEY=VALUE ...] */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <olesim.h>

int main(int argc, char **argv)
{
    char err[OLE_ERRLEN];
    const char *sets[64];
    int n_sets = 0;
    double force_N = -1;
    if (argc < 2) { fprintf(stderr, "usage: run_model MODEL [-f STATIC_FORCE_N] [KEY=VALUE ...]\n"); return 2; }
    sets[n_sets++] = "simulation.integrator=newmark";    /* fast; a later KEY=VALUE may change it */
    for (int i = 2; i < argc && n_sets < 64; i++) {
        if (!strcmp(argv[i], "-f") && i + 1 < argc) force_N = atof(argv[++i]);
        else sets[n_sets++] = argv[i];
    }

    ole_desc d;                                          /* 1. the description: file + overrides */
    int rc = ole_desc_load(argv[1], sets, n_sets, &d, err, sizeof err);
    if (rc) { fprintf(stderr, "%s\n", err); return rc; }
    if (force_N >= 0) d.panto[0].static_force_N = force_N;   /* 2. a change through the struct */

    ole_model *m = NULL;                                 /* 3. compile: mesh, statics, matrices */
    rc = ole_model_compile(&d, &m, err, sizeof err);
    ole_desc_free(&d);                                   /* the model holds its own copy */
    if (rc) { fprintf(stderr, "%s: %s\n", argv[1], err); return rc; }

    ole_run_opts o;                                      /* 4. run and post-process */
    ole_results r;
    ole_run_opts_default(&m->desc, &o);
    rc = ole_simulate(m, &o, &r, err, sizeof err);
    if (!rc) rc = ole_postprocess(m, &r, err, sizeof err);
    if (rc) fprintf(stderr, "%s: %s\n", argv[1], err);
    else {
        const ole_force_stats *s = &r.stats[0];
        printf("model %s, %g km/h, static force %g N, %s, %ld steps\n", m->desc.name, o.speed_kmh,
               m->desc.panto[0].static_force_N, o.integrator == OLE_INT_NEWMARK ? "newmark" : "ida", r.steps);
        printf("mean_N %.2f\nstd_N %.2f\nstat_max_N %.2f\nstat_min_N %.2f\nmax_N %.2f\nmin_N %.2f\n"
               "uplift_max_mm %.2f\nloss_pct %.2f\n", s->mean_N, s->std_N, s->stat_max_N, s->stat_min_N,
               s->max_N, s->min_N, r.uplift_max_m * 1e3, s->loss_pct);
    }
    ole_results_free(&r);                                /* 5. free what the library allocated */
    ole_model_free(m);
    return rc;
}
