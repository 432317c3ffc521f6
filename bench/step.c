/* step.c: the step API's time per step against a 1 kHz rig's 1 ms budget (docs/stepping.md).
 * The reference model (models/en50318_2002.yaml, or argv[2]) stepped over its whole run at 1 ms,
 * full Newmark, pantograph 0 moved from outside: compliant (the outside pantograph of
 * examples/outside_pantograph.h, its prediction and its step inside the timed step, as a
 * co-simulation's loop) and motion (a rig's measured head: the built-in run's head replayed).
 * Each ole_step timed alone (CLOCK_MONOTONIC), pinned to the core it starts on; the allocations
 * made inside the timed loop counted (malloc interposed).  --rt: as a rig runs it, the memory
 * locked (mlockall) and the process at real-time priority (SCHED_FIFO 10; root or CAP_SYS_NICE),
 * so that other processes do not preempt a step; --paced: each step started on the next 1 ms tick
 * (clock_nanosleep), as a rig's 1 kHz loop runs (its caches cool between steps; no real-time
 * throttling of a busy loop).  Prints and writes to CSV (argv[1]):
 * case, speed, steps, median, 99th, 99.9th percentile, worst (us), mean, budget share of the
 * 99.9th, allocations.  Quote it on a quiet machine: a worst case is the machine's as much as
 * the step's (a page fault, a context switch). */
#define _GNU_SOURCE 1
#include <math.h>
#include <sched.h>
#include <sys/mman.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "olesim.h"
#include "../examples/outside_pantograph.h"

/* every allocation of the process counted while `counting` (glibc's allocator under it) */
extern void *__libc_malloc(size_t), *__libc_calloc(size_t, size_t), *__libc_realloc(void *, size_t);
static volatile int counting;
static volatile long n_alloc;
void *malloc(size_t n) { if (counting) n_alloc++; return __libc_malloc(n); }
void *calloc(size_t a, size_t b) { if (counting) n_alloc++; return __libc_calloc(a, b); }
void *realloc(void *p, size_t n) { if (counting) n_alloc++; return __libc_realloc(p, n); }

static double now_us(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return 1e6 * (double)t.tv_sec + 1e-3 * (double)t.tv_nsec;
}

static int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* the head's displacement and velocity of the built-in run, every step (the rig's replay) */
typedef struct { long n, cap; double *z, *zd; int head, P, nd; } replay;
static void on_step(double t, const double *y, void *ctx)
{
    (void)t;
    replay *r = ctx;
    if (r->n < r->cap) { r->z[r->n] = y[r->head]; r->zd[r->n] = y[r->head + r->P]; r->n++; }
}

static int paced;

static int run_case(FILE *csv, const char *sched, const ole_model *m, double speed, int motion)
{
    char err[OLE_ERRLEN];
    ole_step_opts so;
    ole_step_opts_default(&so);
    so.speed_kmh = speed;
    ole_stepper *st;
    if (ole_step_open(m, &so, &st, err, sizeof err)) { fprintf(stderr, "bench_step: %s\n", err); return 1; }
    ole_step_info info;
    ole_step_get_info(st, &info);
    long n = (long)ceil(info.duration_s / info.dt_s - 1e-9);
    replay rp = { 0, n, malloc(sizeof(double) * (size_t)n), malloc(sizeof(double) * (size_t)n), 0, 0, 0 };
    if (motion) {                         /* the built-in run's head, to replay as a rig's measurement */
        ole_run_opts o;
        ole_results r;
        ole_run_opts_default(&m->desc, &o);
        o.integrator = OLE_INT_NEWMARK;
        o.speed_kmh = speed;
        int P = 0;
        for (int p = 0; p < m->desc.n_panto; p++) P += m->desc.panto[p].n_masses;
        rp.head = 2 * m->n_dof; rp.P = P;
        o.newmark_step_fn = on_step;
        o.newmark_step_ctx = &rp;
        if (ole_simulate(m, &o, &r, err, sizeof err)) { fprintf(stderr, "bench_step: %s\n", err); return 1; }
        ole_results_free(&r);
    }
    const ole_panto_def *pd = &m->desc.panto[0];
    outside_panto op;
    op_init(&op, pd->n_masses, pd->mass_kg, pd->k_N_m, pd->c_Ns_m, info.static_force_N[0], info.dt_s);
    double *t_us = malloc(sizeof(double) * (size_t)n), sum = 0;
    ole_head_in in[OLE_MAX_PANTO];
    ole_head_out out[OLE_MAX_PANTO];
    memset(in, 0, sizeof in);
    n_alloc = 0;
    counting = 1;
    int rc = 0;
    struct timespec tick;
    clock_gettime(CLOCK_MONOTONIC, &tick);
    for (long k = 0; k < n && !rc; k++) {
        if (paced) {                       /* the next tick of a 1 kHz loop */
            tick.tv_nsec += (long)(1e9 * info.dt_s);
            while (tick.tv_nsec >= 1000000000L) { tick.tv_nsec -= 1000000000L; tick.tv_sec++; }
            clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &tick, NULL);
        }
        double t0 = now_us();
        if (motion) { in[0].mode = OLE_HEAD_MOTION; in[0].z_m = rp.z[k]; in[0].zd_m_s = rp.zd[k]; }
        else { in[0].mode = OLE_HEAD_COMPLIANT; op_predict(&op, &in[0].z_m, &in[0].zd_m_s, &in[0].compliance_m_N); }
        rc = ole_step(st, in, out, err, sizeof err);
        if (!motion) op_step(&op, out[0].force_N);
        t_us[k] = now_us() - t0;
        sum += t_us[k];
    }
    counting = 0;
    if (rc) { fprintf(stderr, "bench_step: %s\n", err); return 1; }
    qsort(t_us, (size_t)n, sizeof *t_us, by_value);
    double med = t_us[n / 2], p99 = t_us[(long)floor(0.99 * (double)(n - 1))], p999 = t_us[(long)floor(0.999 * (double)(n - 1))];
    double worst = t_us[n - 1], budget = 1e6 * info.dt_s;
    const char *name = motion ? "full newmark; motion (rig head replayed)" : "full newmark; compliant (outside pantograph)";
    printf("%-46s %4.0f km/h %6ld steps: median %6.1f us, 99th %6.1f, 99.9th %6.1f, worst %7.1f, mean %6.1f us; "
           "99.9th = %.1f %% of the %.0f us step; %ld allocations\n", name, speed, n, med, p99, p999, worst, sum / (double)n,
           100 * p999 / budget, budget, n_alloc);
    fprintf(csv, "%s,%s,%g,%ld,%.2f,%.2f,%.2f,%.2f,%.2f,%.4f,%ld\n", name, sched, speed, n, med, p99, p999, worst, sum / (double)n,
            p999 / budget, n_alloc);
    free(t_us); free(rp.z); free(rp.zd);
    ole_step_free(st);
    return 0;
}

int main(int argc, char **argv)
{
    char err[OLE_ERRLEN];
    const char *csv_path = NULL, *path = "models/en50318_2002.yaml", *mode = "time-shared";
    int rt = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--rt")) rt = 1;
        else if (!strcmp(argv[i], "--paced")) paced = 1;
        else if (!csv_path) csv_path = argv[i];
        else path = argv[i];
    }
    if (!csv_path) { fprintf(stderr, "usage: bench_step OUT.csv [MODEL] [--rt] [--paced]\n"); return 2; }
    if (rt) {
        struct sched_param sp = { .sched_priority = 10 };
        int locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0, fifo = sched_setscheduler(0, SCHED_FIFO, &sp) == 0;
        mode = fifo && locked ? "SCHED_FIFO 10; memory locked" : fifo ? "SCHED_FIFO 10 (mlockall refused)"
             : "real-time priority refused: time-shared";
    }
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(sched_getcpu(), &one);
    sched_setaffinity(0, sizeof one, &one);   /* one core (best effort) */
    ole_desc d;
    ole_model *m;
    if (ole_desc_load(path, NULL, 0, &d, err, sizeof err) || ole_model_build(&d, &m, err, sizeof err)) {
        fprintf(stderr, "bench_step: %s: %s\n", path, err);
        return 1;
    }
    ole_desc_free(&d);
    FILE *csv = fopen(csv_path, "w");
    if (!csv) { perror(csv_path); return 1; }
    fprintf(csv, "case,scheduling,speed_kmh,steps,median_us,p99_us,p999_us,worst_us,mean_us,p999_of_budget,allocations\n");
    char sched[200];
    snprintf(sched, sizeof sched, "%s%s", mode, paced ? "; paced at 1 kHz" : "; back to back");   /* no comma: a CSV field */
    printf("%s: %d unknowns, step %g ms; one core, %s\n", path, m->n_dof, 1e3 * m->desc.newmark_dt_s, sched);
    int rc = 0;
    const double speeds[2] = { 250, 300 };
    for (int s = 0; s < 2 && !rc; s++)
        for (int motion = 0; motion < 2 && !rc; motion++) rc = run_case(csv, sched, m, speeds[s], motion);
    fclose(csv);
    ole_model_free(m);
    return rc;
}
