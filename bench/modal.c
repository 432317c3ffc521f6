/* modal.c: the modal path against the full model, side by side, on the EN 50318 reference at
 * 300 km/h: full Newmark 1 ms, modal Newmark 1 ms, full IDA and modal IDA at the model's
 * tolerances, the modal runs on one cached basis (N modes + the droppers' static vectors; the
 * first run computes and stores it), in turn for ROUNDS rounds.  Per run the integration time
 * (as timing_s.integration: ole_simulate less its eigen part, t_eigen_s), the whole ole_simulate and
 * the eigen time; per integrator the medians
 * and the median of the round-by-round ratio full / modal (the machine is shared: only ratios
 * taken in turn mean much).
 * CSV: round,integrator,reduction,modes,integration_s,simulate_s,eigen_s,steps,modes_cache
 * SUMMARY.csv: integrator,modes,rounds,full_integration_s,modal_integration_s,full_over_modal_integration,
 *              full_simulate_s,modal_simulate_s,full_over_modal_simulate
 * usage: bench_modal OUT.csv SUMMARY.csv [N [ROUNDS]]   (default 1800 modes, 5 rounds) */
#define _DEFAULT_SOURCE 1
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "olesim.h"
#include "base/wallclock.h"
#include "median.h"

#define MAX_ROUNDS 20

typedef struct { double integ, sim, eigen; long steps; int cache; } one;

static int run(const ole_model *m, int integrator, int modes, const char *cache, one *o)
{
    ole_run_opts opt;
    ole_results r = { 0 };
    char err[OLE_ERRLEN];
    ole_run_opts_default(&m->desc, &opt);
    opt.speed_kmh = 300;
    opt.integrator = integrator;
    if (integrator == OLE_INT_NEWMARK) opt.newmark_dt_s = 1e-3;
    if (modes) { opt.reduction = OLE_RED_MODAL; opt.n_modes = modes; opt.modes_cache_dir = cache; }
    double t0 = ole_now_s();
    int rc = ole_simulate(m, &opt, &r, err, sizeof err);
    o->sim = ole_now_s() - t0;
    if (rc) { fprintf(stderr, "bench_modal: %s\n", err); ole_results_free(&r); return rc; }
    o->integ = o->sim - r.t_eigen_s;   /* as the CLI's timing_s.integration: the run less its eigen part */
    o->eigen = r.t_eigen_s;
    o->steps = r.steps;
    o->cache = r.modes_cache;
    ole_results_free(&r);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc < 3) { fprintf(stderr, "usage: %s OUT.csv SUMMARY.csv [N [ROUNDS]]\n", argv[0]); return 2; }
    int N = argc > 3 ? atoi(argv[3]) : 1800, rounds = argc > 4 ? atoi(argv[4]) : 5;
    if (N < 1 || rounds < 1 || rounds > MAX_ROUNDS) { fprintf(stderr, "bench_modal: N >= 1, 1 <= ROUNDS <= %d\n", MAX_ROUNDS); return 2; }
    ole_desc d;
    ole_model *m;
    char err[OLE_ERRLEN];
    if (ole_desc_load("models/en50318_2002.yaml", NULL, 0, &d, err, sizeof err) || ole_model_compile(&d, &m, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    char cache[] = "/tmp/olesim-bench-modal.XXXXXX";
    if (!mkdtemp(cache)) { perror("mkdtemp"); return 4; }
    FILE *f = fopen(argv[1], "w"), *s = fopen(argv[2], "w");
    if (!f || !s) { perror("bench_modal"); return 4; }
    fprintf(f, "round,integrator,reduction,modes,integration_s,simulate_s,eigen_s,steps,modes_cache\n");
    static const char *state[] = { "off", "miss", "hit", "stale" };
    one first;
    fprintf(stderr, "bench_modal: %d modes, the basis (first run) ...\n", N);
    if (run(m, OLE_INT_NEWMARK, N, cache, &first)) return 3;
    fprintf(f, "0,newmark,modal,%d,%.4f,%.4f,%.4f,%ld,%s\n", N, first.integ, first.sim, first.eigen, first.steps,
            state[first.cache & 3]);
    static const int integ[2] = { OLE_INT_NEWMARK, OLE_INT_IDA };
    double fi[2][MAX_ROUNDS], mi[2][MAX_ROUNDS], fs[2][MAX_ROUNDS], msim[2][MAX_ROUNDS], qi[2][MAX_ROUNDS], qs[2][MAX_ROUNDS];
    int rc = 0;
    for (int k = 0; k < rounds && !rc; k++)
        for (int g = 0; g < 2 && !rc; g++) {
            one a, b;
            fprintf(stderr, "bench_modal: round %d, %s ...\n", k + 1, g ? "IDA" : "Newmark");
            if ((rc = run(m, integ[g], 0, NULL, &a)) || (rc = run(m, integ[g], N, cache, &b))) break;
            for (int c = 0; c < 2; c++) {
                const one *o = c ? &b : &a;
                fprintf(f, "%d,%s,%s,%d,%.4f,%.4f,%.4f,%ld,%s\n", k + 1, g ? "ida" : "newmark", c ? "modal" : "full", c ? N : 0,
                        o->integ, o->sim, o->eigen, o->steps, c ? state[o->cache & 3] : "");
            }
            fi[g][k] = a.integ; mi[g][k] = b.integ; fs[g][k] = a.sim; msim[g][k] = b.sim;
            qi[g][k] = a.integ / b.integ; qs[g][k] = a.sim / b.sim;
            fflush(f);
        }
    fclose(f);
    fprintf(s, "integrator,modes,rounds,full_integration_s,modal_integration_s,full_over_modal_integration,"
               "full_simulate_s,modal_simulate_s,full_over_modal_simulate\n");
    for (int g = 0; g < 2 && !rc; g++) {
        fprintf(s, "%s,%d,%d,%.4f,%.4f,%.3f,%.4f,%.4f,%.3f\n", g ? "ida" : "newmark", N, rounds, bench_median(fi[g], rounds),
                bench_median(mi[g], rounds), bench_median(qi[g], rounds), bench_median(fs[g], rounds), bench_median(msim[g], rounds),
                bench_median(qs[g], rounds));
        printf("%s, %d modes, %d rounds in turn: integration full %.3f s, modal %.3f s (median), full / modal %.2f "
               "(median of the rounds); whole run %.3f s against %.3f s, %.2f\n", g ? "IDA" : "Newmark", N, rounds,
               bench_median(fi[g], rounds), bench_median(mi[g], rounds), bench_median(qi[g], rounds), bench_median(fs[g], rounds),
               bench_median(msim[g], rounds), bench_median(qs[g], rounds));
    }
    fclose(s);
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", cache);
    if (system(cmd) != 0) fprintf(stderr, "bench_modal: could not remove %s\n", cache);
    ole_model_free(m);
    ole_desc_free(&d);
    return rc ? 3 : 0;
}
