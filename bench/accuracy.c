/* accuracy.c: accuracy against wall time on the EN 50318 reference at 300 km/h: the full
 * model with IDA (tolerance swept) and Newmark (time step swept) at the shipped 0.25 m
 * elements and at 0.5 m (element length), and the modal reduction with N swept (Newmark
 * 1 ms and IDA at the model's tolerances), each N's basis cached: its first run computes and
 * stores it (eigen_first_s), the timed runs read it back.  The reference answer is IDA at
 * rtol 1e-6, atol 1e-8 m, 0.25 m (rtol 1e-7 says how far it is from converged); every run
 * reports its wall time, the error of sigma and the largest error of the 7 statistics (N;
 * mm for uplift).  The modal runs also with Newmark 2 ms, and on the 0.5 m mesh.  CROSSING.csv:
 * for each metric (std_N, max) the cheapest modal run within 0.5 N of the reference against the
 * fastest full run within 0.5 N, then those two timed again in turn (PAIRS pairs): the median of
 * the pair-by-pair ratio of their wall times says which is cheaper.
 * The component-mode reduction (each span's modes up to f_max: 60 .. 200 Hz, its components cached) with
 * Newmark 1 ms and 2 ms, IDA, and on the 0.5 m mesh; its crossing rows follow the modal ones (modal_modes
 * then holds f_max).
 * usage: bench_accuracy OUT.csv [CROSSING.csv] */
#define _DEFAULT_SOURCE 1
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "olesim.h"
#include "base/wallclock.h"
#include "median.h"

typedef struct { int integrator; double rtol, atol_m, dt_s, element_m; int modes; double cms_hz; } setting;

static const setting settings[] = {
    { OLE_INT_IDA, 1e-4, 1e-6, 0, 0.25, 0, 0 }, { OLE_INT_IDA, 5e-5, 5e-7, 0, 0.25, 0, 0 }, { OLE_INT_IDA, 3e-5, 3e-7, 0, 0.25, 0, 0 },
    { OLE_INT_IDA, 2e-5, 2e-7, 0, 0.25, 0, 0 }, { OLE_INT_IDA, 1e-5, 1e-7, 0, 0.25, 0, 0 }, { OLE_INT_IDA, 3e-6, 3e-8, 0, 0.25, 0, 0 },
    { OLE_INT_IDA, 1e-7, 1e-9, 0, 0.25, 0, 0 },    /* the reference tightened 10x: is it converged? */
    { OLE_INT_NEWMARK, 0, 0, 2e-3, 0.25, 0, 0 }, { OLE_INT_NEWMARK, 0, 0, 1e-3, 0.25, 0, 0 }, { OLE_INT_NEWMARK, 0, 0, 7e-4, 0.25, 0, 0 },
    { OLE_INT_NEWMARK, 0, 0, 5e-4, 0.25, 0, 0 }, { OLE_INT_NEWMARK, 0, 0, 3.5e-4, 0.25, 0, 0 }, { OLE_INT_NEWMARK, 0, 0, 2.5e-4, 0.25, 0, 0 },
    { OLE_INT_NEWMARK, 0, 0, 1.25e-4, 0.25, 0, 0 },
    /* element length: 0.5 m */
    { OLE_INT_IDA, 1e-4, 1e-6, 0, 0.5, 0, 0 }, { OLE_INT_IDA, 1e-5, 1e-7, 0, 0.5, 0, 0 },
    { OLE_INT_NEWMARK, 0, 0, 2e-3, 0.5, 0, 0 }, { OLE_INT_NEWMARK, 0, 0, 1e-3, 0.5, 0, 0 }, { OLE_INT_NEWMARK, 0, 0, 5e-4, 0.5, 0, 0 },
    /* modal, the basis cached (0.25 m elements; IDA at the model's tolerances) */
    { OLE_INT_NEWMARK, 0, 0, 1e-3, 0.25, 200, 0 }, { OLE_INT_IDA, 0, 0, 0, 0.25, 200, 0 },
    { OLE_INT_NEWMARK, 0, 0, 1e-3, 0.25, 400, 0 }, { OLE_INT_IDA, 0, 0, 0, 0.25, 400, 0 },
    { OLE_INT_NEWMARK, 0, 0, 1e-3, 0.25, 800, 0 }, { OLE_INT_IDA, 0, 0, 0, 0.25, 800, 0 },
    { OLE_INT_NEWMARK, 0, 0, 1e-3, 0.25, 1200, 0 }, { OLE_INT_IDA, 0, 0, 0, 0.25, 1200, 0 },
    { OLE_INT_NEWMARK, 0, 0, 1e-3, 0.25, 1800, 0 }, { OLE_INT_IDA, 0, 0, 0, 0.25, 1800, 0 },
    { OLE_INT_NEWMARK, 0, 0, 1e-3, 0.25, 2400, 0 }, { OLE_INT_IDA, 0, 0, 0, 0.25, 2400, 0 },
    /* modal Newmark 2 ms (the full model's fastest step), and on the 0.5 m mesh */
    { OLE_INT_NEWMARK, 0, 0, 2e-3, 0.25, 800, 0 }, { OLE_INT_NEWMARK, 0, 0, 2e-3, 0.25, 1200, 0 },
    { OLE_INT_NEWMARK, 0, 0, 2e-3, 0.25, 1800, 0 }, { OLE_INT_NEWMARK, 0, 0, 2e-3, 0.25, 2400, 0 },
    { OLE_INT_NEWMARK, 0, 0, 2e-3, 0.5, 1200, 0 }, { OLE_INT_NEWMARK, 0, 0, 1e-3, 0.5, 1200, 0 },
    { OLE_INT_NEWMARK, 0, 0, 2e-3, 0.5, 1800, 0 }, { OLE_INT_NEWMARK, 0, 0, 1e-3, 0.5, 1800, 0 },
    /* component modes per span (each span's modes up to cms_hz; the components cached), Newmark 1 ms and IDA */
    { OLE_INT_NEWMARK, 0, 0, 1e-3, 0.25, 0, 60 }, { OLE_INT_NEWMARK, 0, 0, 1e-3, 0.25, 0, 80 },
    { OLE_INT_NEWMARK, 0, 0, 1e-3, 0.25, 0, 100 }, { OLE_INT_NEWMARK, 0, 0, 1e-3, 0.25, 0, 120 },
    { OLE_INT_NEWMARK, 0, 0, 1e-3, 0.25, 0, 150 }, { OLE_INT_NEWMARK, 0, 0, 1e-3, 0.25, 0, 200 },
    { OLE_INT_IDA, 0, 0, 0, 0.25, 0, 80 }, { OLE_INT_IDA, 0, 0, 0, 0.25, 0, 120 }, { OLE_INT_IDA, 0, 0, 0, 0.25, 0, 200 },
    /* CMS Newmark 2 ms, and on the 0.5 m mesh */
    { OLE_INT_NEWMARK, 0, 0, 2e-3, 0.25, 0, 120 }, { OLE_INT_NEWMARK, 0, 0, 2e-3, 0.5, 0, 120 },
    { OLE_INT_NEWMARK, 0, 0, 1e-3, 0.5, 0, 120 },
};
#define NSET (sizeof settings / sizeof settings[0])
#define TOL_N 0.5   /* the accuracy of the crossing point (N; mm for uplift) */
#define PAIRS 5     /* the crossing pair timed again, in turn */

/* the 8 statistics of one run, its wall time, its eigen time and cache state */
static int run(const ole_model *m, const setting *s, const char *cache, double v[OLE_NQ], double *wall_s,
               double *eigen_s, int *cache_state)
{
    ole_run_opts o;
    ole_results r = { 0 };
    char err[OLE_ERRLEN];
    ole_run_opts_default(&m->desc, &o);
    o.speed_kmh = 300;
    o.integrator = s->integrator;
    if (s->rtol > 0) { o.rtol = s->rtol; o.atol_m = s->atol_m; }
    if (s->dt_s > 0) o.newmark_dt_s = s->dt_s;
    if (s->modes) { o.reduction = OLE_RED_MODAL; o.n_modes = s->modes; o.modes_cache_dir = cache; }
    if (s->cms_hz > 0) { o.reduction = OLE_RED_CMS; o.fmax_hz = s->cms_hz; o.modes_cache_dir = cache; }
    double t0 = ole_now_s();
    int rc = ole_simulate(m, &o, &r, err, sizeof err);
    *wall_s = ole_now_s() - t0;
    *eigen_s = r.t_eigen_s;
    *cache_state = r.modes_cache;
    if (!rc) rc = ole_postprocess(m, &r, err, sizeof err);
    if (!rc) ole_case_values(&r, v);
    else fprintf(stderr, "bench_accuracy: %s\n", err);
    ole_results_free(&r);
    return rc;
}

/* a reduced run: its basis is cached (modal N modes, or components up to cms_hz) */
static int reduced(const setting *s) { return s->modes || s->cms_hz > 0; }

static const char *kind(const setting *s)
{
    if (s->cms_hz > 0) {
        if (s->integrator == OLE_INT_IDA) return "cms-ida";
        int two = s->dt_s > 1.5e-3, coarse = s->element_m != 0.25;
        return coarse ? (two ? "cms-newmark-2ms-h0.5m" : "cms-newmark-h0.5m") : two ? "cms-newmark-2ms" : "cms-newmark";
    }
    if (s->modes && s->integrator == OLE_INT_IDA) return "modal-ida";
    if (s->modes) {
        int two = s->dt_s > 1.5e-3, coarse = s->element_m != 0.25;
        return coarse ? (two ? "modal-newmark-2ms-h0.5m" : "modal-newmark-h0.5m") : two ? "modal-newmark-2ms" : "modal-newmark";
    }
    if (s->element_m != 0.25) return s->integrator == OLE_INT_IDA ? "ida-h0.5m" : "newmark-h0.5m";
    return s->integrator == OLE_INT_IDA ? "ida" : "newmark";
}

static void remove_dir(const char *dir)
{
    DIR *dp = opendir(dir);
    struct dirent *e;
    char p[4200];
    while (dp && (e = readdir(dp))) {
        if (e->d_name[0] == '.') continue;
        snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
        unlink(p);
    }
    if (dp) closedir(dp);
    rmdir(dir);
}

typedef struct { int ok; double wall, err_std, err_max, eigen_first; } result;

/* the cheapest reduced run (cms: component modes, else modal) and the fastest full run whose error (metric: 0
 * sigma, 1 largest) is within TOL_N, then the two timed again in turn: medians of their walls and of the
 * pair-by-pair ratio */
static void crossing(FILE *f, const result *res, int metric, int cms, const ole_model *m, const ole_model *mh, const char *cache)
{
    int bm = -1, bf = -1;
    for (size_t i = 0; i < NSET; i++) {
        double e = metric ? res[i].err_max : res[i].err_std;
        if (!res[i].ok || !(e <= TOL_N)) continue;
        if (reduced(&settings[i]) && (settings[i].cms_hz > 0) != cms) continue;
        int *b = reduced(&settings[i]) ? &bm : &bf;
        if (*b < 0 || res[i].wall < res[*b].wall) *b = (int)i;
    }
    const char *name = metric ? "max" : "std_N";
    fprintf(f, "%s,%.2f,", name, TOL_N);
    if (bm >= 0)
        fprintf(f, "%s,%g,%g,%g,%.3f,%.3f,%.4f,", kind(&settings[bm]), settings[bm].cms_hz > 0 ? settings[bm].cms_hz : settings[bm].modes, settings[bm].dt_s,
                settings[bm].element_m, res[bm].wall, res[bm].eigen_first, metric ? res[bm].err_max : res[bm].err_std);
    else fputs("none,,,,,,,", f);
    if (bf >= 0) {
        const setting *s = &settings[bf];
        fprintf(f, "%s,%g,%.3f,%.4f,", kind(s), s->integrator == OLE_INT_IDA ? s->rtol : s->dt_s, res[bf].wall,
                metric ? res[bf].err_max : res[bf].err_std);
    } else fputs("none,,,,", f);
    double wm[PAIRS], wf[PAIRS], q[PAIRS], v[OLE_NQ], eig;
    int n = 0, cs;
    for (int k = 0; bm >= 0 && bf >= 0 && k < PAIRS; k++) {
        const setting *sm = &settings[bm], *sf = &settings[bf];
        if (run(sm->element_m == 0.25 ? m : mh, sm, cache, v, &wm[n], &eig, &cs) ||
            run(sf->element_m == 0.25 ? m : mh, sf, NULL, v, &wf[n], &eig, &cs)) break;
        q[n] = wm[n] / wf[n];
        n++;
    }
    if (n > 0) {
        double r = bench_median(q, n), a = bench_median(wm, n), b = bench_median(wf, n);
        fprintf(f, "%d,%.3f,%.3f,%.3f,%s\n", n, a, b, r, r < 1 ? (cms ? "cms" : "modal") : "full");
        printf("crossing (%s within %.1f): %s %g %s (%g ms, %g m) against full %s: %d pairs in turn, "
               "median wall %.3f s against %.3f s, median ratio %.3f: %s is cheaper\n", name, TOL_N, kind(&settings[bm]),
               cms ? settings[bm].cms_hz : settings[bm].modes, cms ? "Hz" : "modes", 1e3 * settings[bm].dt_s,
               settings[bm].element_m, kind(&settings[bf]), n, a, b, r, r < 1 ? (cms ? "cms" : "modal") : "full");
    } else {
        fputs("0,,,,\n", f);
        printf("crossing (%s within %.1f, %s): %s\n", name, TOL_N, cms ? "cms" : "modal",
               bm < 0 ? "no reduced run within it" : "no full run within it");
    }
}

static int load(const char *set, ole_desc *d, ole_model **m)
{
    char err[OLE_ERRLEN];
    const char *sets[1] = { set };
    if (ole_desc_load("models/en50318_2002.yaml", sets, set ? 1 : 0, d, err, sizeof err) ||
        ole_model_compile(d, m, err, sizeof err)) { fprintf(stderr, "%s\n", err); return 2; }
    return 0;
}

int main(int argc, char **argv)
{
    ole_desc d, dh;
    ole_model *m, *mh;
    double ref[OLE_NQ], v[OLE_NQ], wall, eig;
    int cs;
    static result res[NSET];
    if (argc < 2) { fprintf(stderr, "usage: %s OUT.csv [CROSSING.csv]\n", argv[0]); return 2; }
    if (load(NULL, &d, &m) || load("simulation.element_max_m=0.5", &dh, &mh)) return 2;
    char cache[] = "/tmp/olesim-bench-accuracy.XXXXXX";
    if (!mkdtemp(cache)) { perror("mkdtemp"); return 4; }
    const setting refs = { OLE_INT_IDA, 1e-6, 1e-8, 0, 0.25, 0, 0 };
    fprintf(stderr, "bench_accuracy: reference (IDA rtol 1e-6) ...\n");
    if (run(m, &refs, NULL, ref, &wall, &eig, &cs)) return 3;
    FILE *f = fopen(argv[1], "w");
    if (!f) { perror(argv[1]); return 4; }
    fprintf(f, "integrator,rtol,dt_s,wall_s,max_error");
    for (int q = 0; q < OLE_NQ - 1; q++) fprintf(f, ",err_%s", ole_quantity_names[q]);
    fprintf(f, ",element_m,modes,eigen_first_s,eigen_s,modes_cache,cms_fmax_hz");
    fprintf(f, "\nreference-ida,1e-06,,%.3f,0", wall);
    for (int q = 0; q < OLE_NQ - 1; q++) fprintf(f, ",%.6g", ref[q]);
    fprintf(f, ",0.25,0,,,,\n");
    static const char *state[] = { "off", "miss", "hit", "stale" };
    for (size_t i = 0; i < NSET; i++) {
        const setting *s = &settings[i];
        const ole_model *mi = s->element_m == 0.25 ? m : mh;
        double first = NAN;
        int seen = -1;   /* an earlier run of the same basis (N, mesh) */
        for (size_t j = 0; reduced(s) && j < i; j++)
            if (settings[j].modes == s->modes && settings[j].cms_hz == s->cms_hz && settings[j].element_m == s->element_m && res[j].ok)
                seen = (int)j;
        if (reduced(s) && seen < 0) {   /* this basis's first run: computed, stored */
            fprintf(stderr, "bench_accuracy: %s %g (%g m), computing the basis ...\n", s->cms_hz > 0 ? "components up to Hz" : "modes",
                    s->cms_hz > 0 ? s->cms_hz : s->modes, s->element_m);
            if (run(mi, s, cache, v, &wall, &first, &cs)) continue;
        } else if (reduced(s)) first = res[seen].eigen_first;
        fprintf(stderr, "bench_accuracy: %s %g%s ...\n", kind(s), s->cms_hz > 0 ? s->cms_hz : s->modes ? (double)s->modes
                : s->integrator == OLE_INT_IDA ? s->rtol : s->dt_s, s->cms_hz > 0 ? " Hz" : s->modes ? " modes" : "");
        if (run(mi, s, reduced(s) ? cache : NULL, v, &wall, &eig, &cs)) continue;
        double worst = 0;
        for (int q = 0; q < OLE_NQ - 1; q++) worst = fmax(worst, fabs(v[q] - ref[q]));
        res[i] = (result){ 1, wall, fabs(v[1] - ref[1]), worst, first };
        fprintf(f, "%s,%g,%g,%.3f,%.4f", kind(s), s->rtol, s->dt_s, wall, worst);
        for (int q = 0; q < OLE_NQ - 1; q++) fprintf(f, ",%.4f", v[q] - ref[q]);
        fprintf(f, ",%g,%d,", s->element_m, s->modes);
        if (reduced(s)) fprintf(f, "%.3f,%.4f,%s,%g\n", first, eig, cs >= 0 && cs < 4 ? state[cs] : "?", s->cms_hz);
        else fputs(",,,\n", f);
        fflush(f);
    }
    fclose(f);
    FILE *c = argc > 2 ? fopen(argv[2], "w") : NULL;
    if (argc > 2 && !c) { perror(argv[2]); return 4; }
    FILE *out = c ? c : stdout;
    fprintf(out, "metric,tolerance,modal_run,modal_modes,modal_dt_s,modal_element_m,modal_wall_s,modal_eigen_first_s,modal_error,"
                 "full_run,full_setting,full_wall_s,full_error,pairs,modal_wall_median_s,full_wall_median_s,"
                 "modal_over_full_median,cheaper\n");
    for (int cms = 0; cms < 2; cms++)   /* the modal rows, then the component-mode rows (modal_modes: their f_max) */
        for (int k = 0; k < 2; k++) crossing(out, res, k, cms, m, mh, cache);
    if (c) fclose(c);
    remove_dir(cache);
    ole_model_free(m); ole_model_free(mh);
    ole_desc_free(&d); ole_desc_free(&dh);
    return 0;
}
