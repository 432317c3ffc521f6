/* bench.c: the benchmark suite.  Each case runs in its own child process
 * (so peak memory is the case's own, from wait4's rusage); one CSV row per
 * case: case, integrator, reduction, spans, unknowns, simulated and wall
 * seconds, steps, residual and Jacobian evaluations, factorizations, events,
 * peak memory.  The modal cases (1800 modes + the static vectors) share a basis cache in a
 * temporary directory: the first is the miss that computes it, the others hit it (the
 * reduction column says which: modal-1800-miss / -hit).
 * usage: bench_bench OUT.csv [CASE-SUBSTRING ...] */
#define _DEFAULT_SOURCE 1
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include "olesim.h"
#include "base/wallclock.h"

typedef struct {
    const char *name;
    int integrator;        /* OLE_INT_* */
    double speed_kmh;
    int spans;             /* 0: the model file as it is */
    double travel_m;       /* 0: the whole line */
    double dt_s;           /* Newmark step, 0 = default */
    double rtol, atol_m;   /* IDA, 0 = the model's */
    int two_pantographs;
    int modes;             /* modal reduction with this many modes (0: full model) */
} bench_case;

static const bench_case cases[] = {
    { "en50318-250", OLE_INT_IDA, 250, 0, 0, 0, 0, 0, 0, 0 },
    { "en50318-300", OLE_INT_IDA, 300, 0, 0, 0, 0, 0, 0, 0 },
    { "en50318-250", OLE_INT_NEWMARK, 250, 0, 0, 1e-3, 0, 0, 0, 0 },
    { "en50318-300", OLE_INT_NEWMARK, 300, 0, 0, 1e-3, 0, 0, 0, 0 },
    { "en50318-300-dt0.5ms", OLE_INT_NEWMARK, 300, 0, 0, 5e-4, 0, 0, 0, 0 },
    { "en50318-300-rtol1e-4", OLE_INT_IDA, 300, 0, 0, 0, 1e-4, 1e-6, 0, 0 },
    { "spans10-300", OLE_INT_NEWMARK, 300, 10, 120, 1e-3, 0, 0, 0, 0 },
    { "spans100-300", OLE_INT_NEWMARK, 300, 100, 120, 1e-3, 0, 0, 0, 0 },
    { "spans1000-300", OLE_INT_NEWMARK, 300, 1000, 120, 1e-3, 0, 0, 0, 0 },
    { "spans10-300", OLE_INT_IDA, 300, 10, 60, 0, 0, 0, 0, 0 },
    { "spans100-300", OLE_INT_IDA, 300, 100, 60, 0, 0, 0, 0, 0 },
    { "spans1000-300", OLE_INT_IDA, 300, 1000, 30, 0, 0, 0, 0, 0 },
    { "two-pantographs-300", OLE_INT_NEWMARK, 300, 20, 0, 1e-3, 0, 0, 1, 0 },
    { "two-pantographs-300", OLE_INT_IDA, 300, 20, 0, 0, 0, 0, 1, 0 },
    { "en50318-300-modal1800", OLE_INT_NEWMARK, 300, 0, 0, 1e-3, 0, 0, 0, 1800 },   /* the miss: computes the basis */
    { "en50318-300-modal1800", OLE_INT_NEWMARK, 300, 0, 0, 1e-3, 0, 0, 0, 1800 },
    { "en50318-300-modal1800", OLE_INT_IDA, 300, 0, 0, 0, 0, 0, 0, 1800 },
    { "en50318-300", OLE_INT_NEWMARK, 300, 0, 0, 1e-3, 0, 0, 0, 0 },   /* full again, right beside the modal cases */
    { "en50318-300", OLE_INT_IDA, 300, 0, 0, 0, 0, 0, 0, 0 },
};
static char cache_dir[] = "/tmp/olesim-bench-modes.XXXXXX";

typedef struct {
    int ok, spans, unknowns, modes_cache;
    double simulated_s, wall_s, eigen_s;
    long steps, res, jac, fact, events;
    char err[OLE_ERRLEN];
} bench_row;

static void run_case(const bench_case *c, bench_row *row)
{
    ole_desc d;
    ole_model *m = NULL;
    ole_run_opts o;
    ole_results r = { 0 };
    char err[OLE_ERRLEN], set[3][64];
    const char *sets[3];
    int ns = 0;
    memset(row, 0, sizeof *row);
    if (c->spans) { snprintf(set[ns], 64, "catenary.spans.0.repeat=%d", c->spans); sets[ns] = set[ns]; ns++; }
    if (c->spans) { snprintf(set[ns], 64, "simulation.window_m=[0,%d]", 60 * c->spans); sets[ns] = set[ns]; ns++; }
    if (c->travel_m > 0) { snprintf(set[ns], 64, "simulation.end_x_m=%g", c->travel_m); sets[ns] = set[ns]; ns++; }
    if (ole_desc_load("models/en50318_2002.yaml", sets, ns, &d, err, sizeof err)) { snprintf(row->err, sizeof row->err, "%s", err); return; }
    if (c->two_pantographs && d.n_panto == 1) {       /* a second pantograph 200 m behind */
        d.panto[1] = d.panto[0];
        d.panto[1].offset_m = 200;
        d.n_panto = 2;
        d.start_x_m = 200;
        d.window_m[0] = 0;
        d.window_m[1] = 60.0 * d.n_spans;
    }
    if (ole_model_compile(&d, &m, err, sizeof err)) { snprintf(row->err, sizeof row->err, "%s", err); ole_desc_free(&d); return; }
    ole_run_opts_default(&d, &o);
    o.integrator = c->integrator;
    o.speed_kmh = c->speed_kmh;
    if (c->dt_s > 0) o.newmark_dt_s = c->dt_s;
    if (c->rtol > 0) { o.rtol = c->rtol; o.atol_m = c->atol_m; }
    if (c->modes) { o.reduction = OLE_RED_MODAL; o.n_modes = c->modes; o.modes_cache_dir = cache_dir; }
    double t0 = ole_now_s();
    int rc = ole_simulate(m, &o, &r, err, sizeof err);
    row->wall_s = ole_now_s() - t0;
    row->eigen_s = r.t_eigen_s;
    row->modes_cache = r.modes_cache;
    if (rc) snprintf(row->err, sizeof row->err, "%s", err);
    row->ok = rc == 0;
    row->spans = d.n_spans;
    row->unknowns = m->n_dof;
    row->simulated_s = r.simulated_s;
    row->steps = r.steps; row->res = r.res_evals; row->jac = r.jac_evals; row->fact = r.factorizations;
    for (int k = 0; k < OLE_EV_KINDS; k++) row->events += r.ev_count[k];
    ole_results_free(&r);
    ole_model_free(m);
    ole_desc_free(&d);
}

/* run one case in a child; its row comes back through a pipe, its peak memory from wait4 */
static int run_child(const bench_case *c, bench_row *row, long *maxrss_kb)
{
    int fd[2];
    if (pipe(fd)) return -1;
    pid_t pid = fork();
    if (pid == 0) {
        close(fd[0]);
        run_case(c, row);
        ssize_t w = write(fd[1], row, sizeof *row);
        _exit(w == (ssize_t)sizeof *row ? 0 : 1);
    }
    close(fd[1]);
    ssize_t got = read(fd[0], row, sizeof *row);
    close(fd[0]);
    int status;
    struct rusage ru;
    if (pid < 0 || wait4(pid, &status, 0, &ru) < 0 || got != (ssize_t)sizeof *row) return -1;
    *maxrss_kb = ru.ru_maxrss;
    return 0;
}

int main(int argc, char **argv)
{
    if (argc < 2) { fprintf(stderr, "usage: %s OUT.csv [CASE ...]\n", argv[0]); return 2; }
    FILE *f = fopen(argv[1], "w");
    if (!f) { perror(argv[1]); return 4; }
    fprintf(f, "case,integrator,reduction,spans,unknowns,simulated_s,wall_s,wall_per_simulated_s,steps,"
               "residual_evals,jacobian_evals,factorizations,events,peak_mem_mb,status,eigen_s\n");
    if (!mkdtemp(cache_dir)) { perror("mkdtemp"); return 4; }
    int failed = 0;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const bench_case *c = &cases[i];
        int want = argc < 3;
        for (int a = 2; a < argc; a++) want |= strstr(c->name, argv[a]) != NULL;
        if (!want) continue;
        bench_row row;
        long rss = 0;
        const char *integ = c->integrator == OLE_INT_NEWMARK ? "newmark" : "ida";
        char red[64] = "none";
        fprintf(stderr, "bench: %s (%s) ...\n", c->name, integ);
        if (run_child(c, &row, &rss) || !row.ok) {
            failed++;
            fprintf(f, "%s,%s,%s,,,,,,,,,,,,\"failed: %s\",\n", c->name, integ, c->modes ? "modal" : "none", row.err);
            continue;
        }
        if (c->modes)
            snprintf(red, sizeof red, "modal-%d-%s", c->modes, row.modes_cache == OLE_MODES_CACHE_HIT ? "hit"
                                                             : row.modes_cache == OLE_MODES_CACHE_MISS ? "miss" : "other");
        fprintf(f, "%s,%s,%s,%d,%d,%.4f,%.4f,%.4f,%ld,%ld,%ld,%ld,%ld,%.1f,ok,", c->name, integ, red, row.spans,
                row.unknowns, row.simulated_s, row.wall_s, row.wall_s / row.simulated_s, row.steps, row.res,
                row.jac, row.fact, row.events, rss / 1024.0);
        if (c->modes) fprintf(f, "%.4f", row.eigen_s);
        fputc('\n', f);
        fflush(f);
    }
    fclose(f);
    char cmd[128];   /* the cache's entries */
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", cache_dir);
    if (system(cmd) != 0) fprintf(stderr, "bench: could not remove %s\n", cache_dir);
    return failed ? 3 : 0;
}
