/* cms.c: component mode synthesis against the full model (the targets of docs/reduction.md), one core:
 *  - the EN 50318 reference at 250 and 300 km/h: full and CMS Newmark (1 ms) and IDA (the model's
 *    tolerances), in turn for ROUNDS rounds (CMS on a cached basis); per round the integration time (as
 *    timing_s.integration: ole_simulate less its eigen part), per case the medians, the median of the
 *    round-by-round ratio CMS / full and the differences of the seven EN 50318 statistics;
 *  - the component basis from scratch (no cache) and from the cache, the median of 5;
 *  - the basis cost against the line's length: lines of 1 .. 200 identical spans, and lines whose every
 *    span differs (one dropper moved per span), the build (partition, classes, eigen-solves, constraint
 *    modes) timed alone;
 *  - a 100-span line at 300 km/h: full and CMS Newmark per simulated second, over its first 20 spans and
 *    over the whole line.
 * usage: bench_cms PREFIX [FMAX_HZ [ROUNDS [LONG [TRAVEL_M]]]]  (default 120 Hz, 5 rounds; LONG 0 skips the 100-span
 * line, 2 runs it alone: its ROUNDS pairs over TRAVEL_M when given, else over 1200 m and 6000 m)
 * writes PREFIX-cms.csv, -cms-summary.csv, -cms-basis.csv, -cms-long.csv */
#define _DEFAULT_SOURCE 1
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "olesim.h"
#include "base/wallclock.h"
#include "reduce/cms.h"
#include "system/system.h"
#include "median.h"

#define MAX_ROUNDS 20

typedef struct { double integ, sim, eigen, v[OLE_NQ]; long steps; int cache; } one;

static int load(const char *const *sets, int ns, ole_desc *d, ole_model **m)
{
    char err[OLE_ERRLEN];
    if (ole_desc_load("models/en50318_2002.yaml", sets, ns, d, err, sizeof err) || ole_model_compile(d, m, err, sizeof err)) {
        fprintf(stderr, "bench_cms: %s\n", err);
        return 2;
    }
    return 0;
}

static int run(const ole_model *m, double speed, int integrator, double fmax, const char *cache, one *o)
{
    ole_run_opts opt;
    ole_results r = { 0 };
    char err[OLE_ERRLEN];
    ole_run_opts_default(&m->desc, &opt);
    opt.speed_kmh = speed;
    opt.integrator = integrator;
    if (integrator == OLE_INT_NEWMARK) opt.newmark_dt_s = 1e-3;
    if (fmax > 0) { opt.reduction = OLE_RED_CMS; opt.fmax_hz = fmax; opt.modes_cache_dir = cache; }
    double t0 = ole_now_s();
    int rc = ole_simulate(m, &opt, &r, err, sizeof err);
    o->sim = ole_now_s() - t0;
    if (!rc) rc = ole_postprocess(m, &r, err, sizeof err);
    if (rc) { fprintf(stderr, "bench_cms: %s\n", err); ole_results_free(&r); return rc; }
    o->integ = o->sim - r.t_eigen_s;
    o->eigen = r.t_eigen_s;
    o->steps = r.steps;
    o->cache = r.modes_cache;
    ole_case_values(&r, o->v);
    ole_results_free(&r);
    return 0;
}

/* the reference model, both speeds, both integrators, in turn */
static int reference(const char *prefix, double fm, int rounds, const char *cache)
{
    ole_desc d;
    ole_model *m;
    if (load(NULL, 0, &d, &m)) return 2;
    char path[4200];
    snprintf(path, sizeof path, "%s-cms.csv", prefix);
    FILE *f = fopen(path, "w");
    snprintf(path, sizeof path, "%s-cms-summary.csv", prefix);
    FILE *s = fopen(path, "w");
    if (!f || !s) { perror("bench_cms"); return 4; }
    fprintf(f, "round,speed_kmh,integrator,reduction,fmax_hz,integration_s,simulate_s,eigen_s,steps");
    for (int q = 0; q < OLE_NQ; q++) fprintf(f, ",%s", ole_quantity_names[q]);
    fputc('\n', f);
    fprintf(s, "speed_kmh,integrator,fmax_hz,rounds,full_integration_s,cms_integration_s,cms_over_full,worst_diff");
    for (int q = 0; q < OLE_NQ - 1; q++) fprintf(s, ",d_%s", ole_quantity_names[q]);
    fputs(",within_0.5\n", s);
    static const int integ[2] = { OLE_INT_NEWMARK, OLE_INT_IDA };
    static const double speeds[2] = { 250, 300 };
    int rc = 0;
    for (int sp = 0; sp < 2 && !rc; sp++)
        for (int g = 0; g < 2 && !rc; g++) {
            double fi[MAX_ROUNDS], ci[MAX_ROUNDS], q[MAX_ROUNDS], dv[OLE_NQ];
            int nr = g ? (rounds + 1) / 2 : rounds;   /* IDA is 8 x slower: half the rounds */
            one warm;
            if ((rc = run(m, speeds[sp], integ[g], fm, cache, &warm))) break;   /* the basis into the cache */
            for (int k = 0; k < nr && !rc; k++) {
                one a, b;
                fprintf(stderr, "bench_cms: %g km/h, %s, round %d ...\n", speeds[sp], g ? "IDA" : "Newmark", k + 1);
                if ((rc = run(m, speeds[sp], integ[g], 0, NULL, &a)) || (rc = run(m, speeds[sp], integ[g], fm, cache, &b))) break;
                for (int c = 0; c < 2; c++) {
                    const one *o = c ? &b : &a;
                    fprintf(f, "%d,%g,%s,%s,%g,%.4f,%.4f,%.4f,%ld", k + 1, speeds[sp], g ? "ida" : "newmark", c ? "cms" : "none",
                            c ? fm : 0.0, o->integ, o->sim, o->eigen, o->steps);
                    for (int i = 0; i < OLE_NQ; i++) fprintf(f, ",%.6f", o->v[i]);
                    fputc('\n', f);
                }
                fi[k] = a.integ; ci[k] = b.integ; q[k] = b.integ / a.integ;
                if (k == 0) for (int i = 0; i < OLE_NQ; i++) dv[i] = b.v[i] - a.v[i];
                fflush(f);
            }
            if (rc) break;
            double worst = 0;
            for (int i = 0; i < OLE_NQ - 1; i++) worst = fmax(worst, fabs(dv[i]));
            fprintf(s, "%g,%s,%g,%d,%.4f,%.4f,%.4f,%.4f", speeds[sp], g ? "ida" : "newmark", fm, nr, bench_median(fi, nr),
                    bench_median(ci, nr), bench_median(q, nr), worst);
            for (int i = 0; i < OLE_NQ - 1; i++) fprintf(s, ",%.4f", dv[i]);
            fprintf(s, ",%s\n", worst <= 0.5 ? "yes" : "no");
            printf("%g km/h, %s: integration full %.3f s, CMS %g Hz %.3f s (medians of %d in turn), CMS / full %.3f (median of "
                   "the pairs); largest difference of the 7 statistics %.3f (N, mm)\n", speeds[sp], g ? "IDA" : "Newmark",
                   bench_median(fi, nr), fm, bench_median(ci, nr), nr, bench_median(q, nr), worst);
            fflush(s);
        }
    fclose(f);
    fclose(s);
    ole_model_free(m);
    ole_desc_free(&d);
    return rc;
}

/* the components of a line of n spans (distinct: each span's 5th dropper moved by a different amount)
 * built alone: the median of reps builds' wall times */
static int basis(FILE *f, int n, int distinct, double fmax, int reps)
{
    ole_desc d;
    ole_model *m;
    char s1[64], s2[64];
    snprintf(s1, sizeof s1, "catenary.spans.0.repeat=%d", n);
    snprintf(s2, sizeof s2, "simulation.window_m=[0,%d]", 60 * n);
    const char *sets[2] = { s1, s2 };
    if (load(sets, 2, &d, &m)) return 2;
    if (distinct) {   /* rebuilt from a description whose spans differ */
        ole_desc e = m->desc;
        e.spans = malloc(sizeof *e.spans * (size_t)e.n_spans);
        memcpy(e.spans, m->desc.spans, sizeof *e.spans * (size_t)e.n_spans);
        for (int i = 0; i < e.n_spans; i++) e.spans[i].dropper_x_m[4] += 0.01 * (i % 97);
        ole_model *m2;
        char err[OLE_ERRLEN];
        if (ole_model_compile(&e, &m2, err, sizeof err)) { fprintf(stderr, "bench_cms: %s\n", err); return 2; }
        free(e.spans);
        ole_model_free(m);
        m = m2;
    }
    char err[OLE_ERRLEN];
    ole_run_opts o;
    ole_run_opts_default(&m->desc, &o);
    o.speed_kmh = 300;
    ole_system s;
    if (ole_system_init(&s, m, &o, err, sizeof err)) { fprintf(stderr, "bench_cms: %s\n", err); return 3; }
    double t[8], te[8];
    int cls = 0, nx = 0;
    for (int k = 0; k < reps && k < 8; k++) {
        ole_cms c;
        ole_cms_opts co = { fmax, 1, 1, NULL, 0 };
        double t0 = ole_now_s();
        if (ole_cms_build(m, &s, &co, &c, err, sizeof err)) { fprintf(stderr, "bench_cms: %s\n", err); return 3; }
        t[k] = ole_now_s() - t0;
        te[k] = 0;
        for (int i = 0; i < c.n_cls; i++) te[k] += c.cl[i].t_eigen_s;
        cls = c.n_cls;
        nx = c.nx;
        ole_cms_free(&c);
    }
    int r = reps < 8 ? reps : 8;
    fprintf(f, "%d,%s,%d,%d,%d,%.4f,%.4f\n", n, distinct ? "distinct" : "identical", cls, m->n_dof, nx, bench_median(t, r),
            bench_median(te, r));
    printf("%4d %s spans: %d component(s), %d DOFs -> %d unknowns, build %.3f s (of which the components' bases %.3f s)\n", n,
           distinct ? "distinct " : "identical", cls, m->n_dof, nx, bench_median(t, r), bench_median(te, r));
    fflush(f);
    ole_system_free(&s);
    ole_model_free(m);
    ole_desc_free(&d);
    return 0;
}

/* the 100-span line: full and CMS Newmark over the first `travel` m, per simulated second, `rounds` pairs in
 * turn (full, CMS, full, CMS, ...): each pair's ratio, their median */
static int long_line(FILE *f, int spans, double travel, double fmax, int rounds)
{
    ole_desc d;
    ole_model *m;
    char s1[64], s2[64], s3[64];
    snprintf(s1, sizeof s1, "catenary.spans.0.repeat=%d", spans);
    snprintf(s2, sizeof s2, "simulation.end_x_m=%g", travel);
    snprintf(s3, sizeof s3, "simulation.window_m=[%g,%g]", travel - 240, travel - 120);
    const char *sets[3] = { s1, s2, s3 };
    if (load(sets, 3, &d, &m)) return 2;
    double sim = travel / (300 / 3.6), per[2][MAX_ROUNDS], q[MAX_ROUNDS];
    for (int k = 0; k < rounds; k++) {
        for (int c = 0; c < 2; c++) {
            one o;
            fprintf(stderr, "bench_cms: %d spans, %g m, %s Newmark, round %d ...\n", spans, travel, c ? "CMS" : "full", k + 1);
            if (run(m, 300, OLE_INT_NEWMARK, c ? fmax : 0, NULL, &o)) return 3;
            per[c][k] = o.integ / sim;
        }
        q[k] = per[0][k] / per[1][k];
    }
    double pf = bench_median(per[0], rounds), pc = bench_median(per[1], rounds), r = bench_median(q, rounds);
    fprintf(f, "%d,%g,newmark,%g,%d,%d,%.3f,%.3f,%.3f,%.4f,%.4f,%.2f\n", spans, travel, fmax, rounds, m->n_dof, sim, pf * sim, pc * sim,
            pf, pc, r);
    fflush(f);
    printf("%d spans, contact point over [0, %g] m at 300 km/h: Newmark integration per simulated second full %.4f s, CMS %.4f s: "
           "%.1f x cheaper (median of %d pairs in turn)\n", spans, travel, pf, pc, r, rounds);
    ole_model_free(m);
    ole_desc_free(&d);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc < 2) { fprintf(stderr, "usage: %s PREFIX [FMAX_HZ [ROUNDS [LONG [TRAVEL_M]]]]\n", argv[0]); return 2; }
    double fmax = argc > 2 ? atof(argv[2]) : 120, travel = argc > 5 ? atof(argv[5]) : 0;
    int rounds = argc > 3 ? atoi(argv[3]) : 5, lng = argc > 4 ? atoi(argv[4]) : 1;
    if (!(fmax > 0) || rounds < 1 || rounds > MAX_ROUNDS) { fprintf(stderr, "bench_cms: FMAX > 0, 1 <= ROUNDS <= %d\n", MAX_ROUNDS); return 2; }
    char cache[] = "/tmp/olesim-bench-cms.XXXXXX", path[4200];
    if (!mkdtemp(cache)) { perror("mkdtemp"); return 4; }
    int rc = lng == 2 ? 0 : reference(argv[1], fmax, rounds, cache);
    snprintf(path, sizeof path, "%s-cms-basis.csv", argv[1]);
    FILE *f = rc || lng == 2 ? NULL : fopen(path, "w");
    if (!rc && lng != 2 && !f) { perror(path); rc = 4; }
    if (!rc && f) {
        fprintf(f, "spans,kind,components,dofs,unknowns,build_s,bases_s\n");
        static const int ns[] = { 1, 2, 5, 10, 20, 50, 100, 200 };
        for (size_t i = 0; i < sizeof ns / sizeof ns[0] && !rc; i++) rc = basis(f, ns[i], 0, fmax, 5);
        static const int nd[] = { 2, 5, 10, 20 };
        for (size_t i = 0; i < sizeof nd / sizeof nd[0] && !rc; i++) rc = basis(f, nd[i], 1, fmax, 3);
        fclose(f);
    }
    if (!rc && lng) {
        snprintf(path, sizeof path, "%s-cms-long.csv", argv[1]);
        if (!(f = fopen(path, "w"))) { perror(path); rc = 4; }
        else {
            fprintf(f, "spans,travel_m,integrator,cms_fmax_hz,rounds,dofs,simulated_s,full_integration_s,cms_integration_s,"
                       "full_per_simulated_s,cms_per_simulated_s,full_over_cms\n");
            if (lng == 2 && travel > 240) rc = long_line(f, 100, travel, fmax, rounds);
            else {
                rc = long_line(f, 100, 1200, fmax, lng == 2 ? rounds : 3);
                if (!rc) rc = long_line(f, 100, 6000, fmax, lng == 2 ? rounds : 2);
            }
            fclose(f);
        }
    }
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", cache);
    if (system(cmd) != 0) fprintf(stderr, "bench_cms: could not remove %s\n", cache);
    return rc;
}
