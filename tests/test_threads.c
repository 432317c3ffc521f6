/* test_threads.c: two runs in two threads of one process (include/olesim.h,
 * "Thread safety").  Each thread loads, compiles, runs and post-processes its
 * own model; the statistics must equal those of the same runs made one after
 * the other in one thread (the full run to the last bit, the modal one to
 * rounding: OpenBLAS's threads, below).  One run is full (Newmark, FFT
 * filter: FFTW's planner, serialised in filter.c), the other modal (40 modes
 * by ARPACK, serialised in eigen.c); then two modal runs at once. */
#include <math.h>
#include <pthread.h>
#include <string.h>
#include <stdlib.h>
#include "olesim.h"
#include "test.h"

#define SMALL_MODEL "tests/cli/small.yaml"

typedef struct {
    int modal;                 /* 0: full model, 1: 40 modes */
    int rc;
    char err[OLE_ERRLEN];
    ole_force_stats stats;
    double uplift_max_m;
    long steps;
} job;

static void *run_job(void *arg)
{
    job *j = arg;
    /* modal: 0.25 m elements, 1918 DOFs, above modal.c's LAPACK limit (1500): the basis is ARPACK's */
    const char *const sets[] = { j->modal ? "simulation.element_max_m=0.25" : "simulation.element_max_m=0.5",
                                 "simulation.end_x_m=80", "simulation.window_m=[20, 80]", "simulation.integrator=newmark" };
    ole_desc d;
    ole_model *m = NULL;
    ole_run_opts o;
    ole_results r;
    memset(&r, 0, sizeof r);
    j->rc = ole_desc_load(SMALL_MODEL, sets, 4, &d, j->err, sizeof j->err);
    if (j->rc) return NULL;
    j->rc = ole_model_compile(&d, &m, j->err, sizeof j->err);
    if (!j->rc) {
        ole_run_opts_default(&d, &o);
        if (j->modal) { o.reduction = OLE_RED_MODAL; o.n_modes = 40; }
        j->rc = ole_simulate(m, &o, &r, j->err, sizeof j->err);
        if (!j->rc) j->rc = ole_postprocess(m, &r, j->err, sizeof j->err);
        if (!j->rc) { j->stats = r.stats[0]; j->uplift_max_m = r.uplift_max_m; j->steps = r.steps; }
    }
    ole_results_free(&r);
    ole_model_free(m);
    ole_desc_free(&d);
    return NULL;
}

/* largest relative difference of the 7 statistics and the uplift; -1 if a run failed or the
 * sample / step counts differ */
static double diff(const job *a, const job *b)
{
    if (a->rc || b->rc || a->stats.n != b->stats.n || a->steps != b->steps) return -1;
    const double *x = &a->stats.mean_N, *y = &b->stats.mean_N;
    double d = fabs(a->uplift_max_m - b->uplift_max_m) / fabs(b->uplift_max_m);
    for (int k = 0; k < 7; k++) if (y[k] != x[k]) d = fmax(d, fabs(x[k] - y[k]) / fmax(fabs(y[k]), 1e-300));
    return d;
}

TEST(threads_two_runs_match_one_thread)
{
    job serial[2] = { { .modal = 0 }, { .modal = 1 } }, par[2] = { { .modal = 0 }, { .modal = 1 } },
        twin[2] = { { .modal = 1 }, { .modal = 1 } };
    pthread_t th[2];
    for (int i = 0; i < 2; i++) {
        run_job(&serial[i]);
        if (serial[i].rc) { printf("    serial run %d: %s\n", i, serial[i].err); CHECK(0); return; }
    }
    for (int i = 0; i < 2; i++) CHECK(pthread_create(&th[i], NULL, run_job, &par[i]) == 0);
    for (int i = 0; i < 2; i++) pthread_join(th[i], NULL);
    for (int i = 0; i < 2; i++) CHECK(pthread_create(&th[i], NULL, run_job, &twin[i]) == 0);  /* two eigen-solves at once */
    for (int i = 0; i < 2; i++) pthread_join(th[i], NULL);
    for (int i = 0; i < 2; i++) if (par[i].rc) printf("    thread %d: %s\n", i, par[i].err);
    for (int i = 0; i < 2; i++) if (twin[i].rc) printf("    twin thread %d: %s\n", i, twin[i].err);
    CHECK(diff(&par[0], &serial[0]) == 0);          /* the full run: bit for bit */
    /* modal: the projections are dense products by OpenBLAS, whose own thread pool splits the sums
     * differently when two callers compete (with OPENBLAS_NUM_THREADS=1 every run is bit for bit
     * the serial one): equal to rounding, 1e-10 relative */
    double dm = fmax(diff(&par[1], &serial[1]), fmax(diff(&twin[0], &serial[1]), diff(&twin[1], &serial[1])));
    CHECK(diff(&par[1], &serial[1]) >= 0 && diff(&twin[0], &serial[1]) >= 0 && diff(&twin[1], &serial[1]) >= 0);
    CHECK(dm <= 1e-10);
    CHECK(serial[0].stats.n > 100 && serial[0].stats.std_N > 0);   /* the runs did something */
    NOTE("full run: mean %.4f N, sigma %.4f N (%zu samples); modal (40 modes): mean %.4f N, sigma %.4f N; "
         "in threads: full identical, modal within %.1e relative", serial[0].stats.mean_N, serial[0].stats.std_N,
         serial[0].stats.n, serial[1].stats.mean_N, serial[1].stats.std_N, dm);
}
