/* route_output.c: the cost of a route run's outputs (src/output/route_output.c) on routes built by hand:
 * N tension sections of 1300 m joined by 50 m overlaps (spans of 50 m), two pantographs 200 m apart
 * at 200 km/h sampled at 1 kHz, a synthetic force (110 N + 30 N at the span wavelength + 10 N at 7 m)
 * handed over linearly through each overlap.  Per route, the wall time of ole_route_postprocess
 * (filter and statistics), of ole_route_write_outputs without plots and of scripts/plot-route.sh
 * (ole_route_plot), and the bytes of the folder.  One CSV row per route: sections, length_m,
 * samples, postprocess_s, write_s, plot_s, folder_MB.  The machine is shared: quote ratios from one run.
 * usage: bench_route_output OUT.csv [SECTIONS...] (default 1 5 16); the folders go under a temporary one. */
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>
#include "olesim.h"
#include "base/wallclock.h"

#define SEC_L 1300.0
#define OVL 50.0
#define V (200 / 3.6)
#define FS 1000.0
#define OFF 200.0

static void route_make(ole_route *rt, int n)
{
    memset(rt, 0, sizeof *rt);
    snprintf(rt->name, sizeof rt->name, "bench-%d-sections", n);
    snprintf(rt->path, sizeof rt->path, "bench/route_output.c");
    rt->n_sec = n;
    rt->sec = calloc((size_t)n, sizeof *rt->sec);
    for (int i = 0; i < n; i++) {
        ole_route_section *s = &rt->sec[i];
        snprintf(s->name, sizeof s->name, "TS%02d", i);
        s->x0_m = i * (SEC_L - OVL);
        s->length_m = SEC_L;
        s->overlap_spans = i ? 1 : 0;
        s->own_m[0] = i ? s->x0_m + OVL / 2 : 0;
        s->own_m[1] = i + 1 < n ? s->x0_m + SEC_L - OVL / 2 : s->x0_m + SEC_L;
    }
    rt->length_m = rt->sec[n - 1].x0_m + SEC_L;
    rt->n_masts = (int)(rt->length_m / 50 + 0.5) + 1;
    rt->mast_x_m = malloc(sizeof *rt->mast_x_m * (size_t)rt->n_masts);
    for (int i = 0; i < rt->n_masts; i++) rt->mast_x_m[i] = 50.0 * i;
    rt->d.n_panto = 2;
    rt->d.panto[1].offset_m = OFF;
    rt->d.window_m[0] = 0; rt->d.window_m[1] = rt->length_m;
    rt->d.filter = OLE_FILTER_FFT;
    rt->d.cutoff_hz = 20;
}

static void sample(const ole_route *rt, ole_route_results *r, size_t k, int p)
{
    size_t i = (size_t)p * r->n_samples + k;
    double x = (double)k / FS * V - (p ? OFF : 0), F = 110 + 30 * sin(2 * OLE_PI * x / 50) + 10 * sin(2 * OLE_PI * x / 7), sh = 0;
    int s = 0, j0, j1 = -1;
    while (s + 1 < rt->n_sec && x >= rt->sec[s + 1].x0_m) s++;
    j0 = s;
    if (s > 0 && x <= rt->sec[s - 1].x0_m + SEC_L) { j0 = s - 1; j1 = s; sh = (x - rt->sec[s].x0_m) / OVL; }
    r->x_m[i] = x;
    r->force_N[i] = F;
    r->head_m[i] = 5.3 + 0.02 * sin(2 * OLE_PI * x / 50);
    r->wire_sec[2 * i] = j0; r->wire_sec[2 * i + 1] = j1;
    r->wire_force_N[2 * i] = F * (1 - sh);
    r->wire_force_N[2 * i + 1] = j1 < 0 ? 0 : F * sh;
}

static void results_make(const ole_route *rt, ole_route_results *r)
{
    size_t ns = (size_t)(rt->length_m / V * FS);
    memset(r, 0, sizeof *r);
    r->n_panto = 2; r->n_sec = rt->n_sec; r->n_samples = ns; r->sample_hz = FS;
    r->sec = calloc((size_t)rt->n_sec, sizeof *r->sec);
    for (int i = 0; i < rt->n_sec; i++) {
        ole_route_sec_result *q = &r->sec[i];
        q->n_masts = 27;
        q->mast_x_m = malloc(27 * sizeof *q->mast_x_m);
        q->uplift_max_m = malloc(27 * sizeof *q->uplift_max_m);
        for (int j = 0; j < 27; j++) { q->mast_x_m[j] = rt->sec[i].x0_m + 50 * j; q->uplift_max_m[j] = 0.04 + 0.01 * sin(j + i); }
        q->t_on_s = rt->sec[i].x0_m / V;
        q->t_off_s = (rt->sec[i].x0_m + SEC_L + OFF) / V;
    }
    r->t_s = malloc(ns * sizeof *r->t_s);
    r->x_m = malloc(2 * ns * sizeof *r->x_m);
    r->force_N = malloc(2 * ns * sizeof *r->force_N);
    r->head_m = malloc(2 * ns * sizeof *r->head_m);
    r->wire_sec = malloc(4 * ns * sizeof *r->wire_sec);
    r->wire_force_N = malloc(4 * ns * sizeof *r->wire_force_N);
    for (size_t k = 0; k < ns; k++) {
        r->t_s[k] = (double)k / FS;
        for (int p = 0; p < 2; p++) sample(rt, r, k, p);
    }
    r->max_active = 2;
}

static double folder_bytes(const char *dir)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    struct stat st;
    char p[4400];
    double b = 0;
    while (d && (e = readdir(d)))
        if (snprintf(p, sizeof p, "%s/%s", dir, e->d_name) > 0 && stat(p, &st) == 0 && S_ISREG(st.st_mode)) b += (double)st.st_size;
    if (d) closedir(d);
    return b;
}

static int bench_one(FILE *csv, const char *root, int n)
{
    ole_route rt;
    ole_route_results r;
    ole_route_opts o;
    char err[OLE_ERRLEN], dir[4200];
    route_make(&rt, n);
    results_make(&rt, &r);
    memset(&o, 0, sizeof o);
    o.o.speed_kmh = 200;
    o.o.integrator = OLE_INT_NEWMARK;
    o.no_plots = 1;
    snprintf(dir, sizeof dir, "%s/route-%d", root, n);
    double t0 = ole_now_s();
    int rc = ole_route_postprocess(&rt, &r, err, sizeof err);
    double t1 = ole_now_s();
    if (!rc) rc = ole_route_write_outputs(&rt, &o, &r, dir, err, sizeof err);
    double t2 = ole_now_s();
    if (!rc) rc = ole_route_plot(dir, err, sizeof err);
    double t3 = ole_now_s();
    if (rc) fprintf(stderr, "bench_route_output: %d sections: %s\n", n, err);
    else fprintf(csv, "%d,%.0f,%zu,%.3f,%.3f,%.3f,%.1f\n", n, rt.length_m, r.n_samples, t1 - t0, t2 - t1, t3 - t2, folder_bytes(dir) / 1e6);
    ole_route_results_free(&r);
    free(rt.sec);
    free(rt.mast_x_m);
    return rc;
}

int main(int argc, char **argv)
{
    if (argc < 2) { fprintf(stderr, "usage: bench_route_output OUT.csv [SECTIONS...]\n"); return 2; }
    char root[] = "/tmp/olesim-bench-route-XXXXXX", cmd[128];
    FILE *csv = fopen(argv[1], "w");
    if (!csv || !mkdtemp(root)) { perror(argv[1]); return 4; }
    fputs("sections,length_m,samples,postprocess_s,write_s,plot_s,folder_MB\n", csv);
    int rc = 0, def[] = { 1, 5, 16 };
    for (int i = 0; i < (argc > 2 ? argc - 2 : 3) && !rc; i++) {
        int n = argc > 2 ? atoi(argv[i + 2]) : def[i];
        rc = n >= 1 && n <= OLE_MAX_SECTIONS ? bench_one(csv, root, n) : 2;
    }
    fclose(csv);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", root);
    if (system(cmd)) rc = rc ? rc : 4;
    return rc;
}
