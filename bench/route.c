/* route.c: cost of a route against its length (issue 14).  Routes of 1, 5 and 20 tension
 * sections of 20 reference spans (60 m, models/en50318_2002.yaml's catenary and pantograph,
 * 0.25 m elements) joined by 3-span overlaps (the out-of-running wire raised 0.1 m and 0.3 m
 * at the overlap's last two masts, mirrored for the arriving one), run whole at 200 km/h with
 * one pantograph, with Newmark (1 ms) and with IDA (the model's tolerances); beside them the
 * same single section run as an ordinary model (ole_simulate).  Each case in its own child
 * process (peak memory from wait4); the cases run in turn, REPEATS rounds (the machine is
 * shared: each case's figure is its fastest round).  One CSV row per case: case, integrator,
 * sections, route_m, simulated_s, wall_s (integration; compile apart), wall_per_simulated_s,
 * ratio (to the one-section route of the same integrator), max_active, peak_MB (the
 * process's), compile_s.
 * usage: bench_route OUT.csv [MAX_SECTIONS [REPEATS [newmark|ida]]] */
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

#define SPANS 20
#define OVERLAP 3
#define RISE_M 0.3

/* the reference description with SPANS spans; with the out-of-running wire of an overlap raised at
 * the first (rise_first) and last (rise_last) mast */
static int section_desc(ole_desc *d, int first, int last, char *err)
{
    char sp[64];
    snprintf(sp, sizeof sp, "catenary.spans.0.repeat=%d", SPANS);
    const char *sets[] = { sp, "simulation.window_m=[0, 60]" };
    int rc = ole_desc_load("models/en50318_2002.yaml", sets, 2, d, err, OLE_ERRLEN);
    if (rc) return rc;
    /* 3-span overlap, masts a b c d: the leaving wire 0, 0, +0.1, +0.3 m (its anchor), the arriving one
     * mirrored: the two cross at mid-span of b-c */
    if (first) { d->spans[0].contact_lift_m = RISE_M; d->spans[1].contact_lift_m = RISE_M / 3; }
    if (last) { d->spans[d->n_spans - 1].contact_lift_m = RISE_M / 3; d->last_contact_lift_m = RISE_M; }
    return 0;
}

typedef struct { double wall, simulated, compile, route_m; int max_active; } outcome;

static int run_route(int n_sec, int integrator, outcome *out, char *err)
{
    ole_route rt;
    memset(&rt, 0, sizeof rt);
    rt.n_sec = n_sec;
    rt.sec = calloc((size_t)n_sec, sizeof *rt.sec);
    if (!rt.sec) return OLE_ENUM;
    double x0 = 0;
    int rc = 0;
    for (int i = 0; i < n_sec && !rc; i++) {
        ole_route_section *s = &rt.sec[i];
        rc = section_desc(&s->d, i > 0, i + 1 < n_sec, err);
        if (rc) break;
        snprintf(s->name, sizeof s->name, "S%d", i + 1);
        s->length_m = ole_desc_line_length(&s->d);
        s->x0_m = x0;
        s->overlap_spans = i ? OVERLAP : 0;
        x0 += s->length_m - OVERLAP * 60.0;
        rt.length_m = s->x0_m + s->length_m;
    }
    if (!rc) {
        rt.d = rt.sec[0].d;
        rt.d.start_x_m = 0;
        rt.d.end_x_m = NAN;
        rt.d.window_m[0] = 0;
        rt.d.window_m[1] = rt.length_m;
        ole_route_opts o;
        ole_route_opts_default(&rt, &o);
        o.o.speed_kmh = 200;
        o.o.newmark_dt_s = 1e-3;
        o.o.integrator = integrator;
        ole_route_results res;
        double t0 = ole_now_s();
        rc = ole_route_simulate(&rt, &o, &res, err, OLE_ERRLEN);
        out->wall = ole_now_s() - t0 - res.t_compile_s;
        out->compile = res.t_compile_s;
        out->simulated = res.simulated_s;
        out->max_active = res.max_active;
        out->route_m = rt.length_m;
        ole_route_results_free(&res);
    }
    for (int i = 0; i < n_sec; i++) ole_desc_free(&rt.sec[i].d);
    free(rt.sec);
    return rc;
}

static int run_model(int integrator, outcome *out, char *err)
{
    ole_desc d;
    int rc = section_desc(&d, 0, 0, err);
    if (rc) return rc;
    ole_model *m = NULL;
    double t0 = ole_now_s();
    rc = ole_model_compile(&d, &m, err, OLE_ERRLEN);
    out->compile = ole_now_s() - t0;
    ole_run_opts o;
    ole_run_opts_default(&d, &o);
    o.speed_kmh = 200;
    o.integrator = integrator;
    o.newmark_dt_s = 1e-3;
    ole_results r;
    memset(&r, 0, sizeof r);
    if (!rc) {
        t0 = ole_now_s();
        rc = ole_simulate(m, &o, &r, err, OLE_ERRLEN);
        out->wall = ole_now_s() - t0;
        out->simulated = r.simulated_s;
        out->max_active = 1;
        out->route_m = ole_desc_line_length(&d);
    }
    ole_results_free(&r);
    ole_model_free(m);
    ole_desc_free(&d);
    return rc;
}

int main(int argc, char **argv)
{
    if (argc < 2) { fprintf(stderr, "usage: bench_route OUT.csv [MAX_SECTIONS]\n"); return 2; }
    int max_sec = argc > 2 ? atoi(argv[2]) : 20;
    FILE *f = fopen(argv[1], "w");
    if (!f) { perror(argv[1]); return 4; }
    fprintf(f, "case,integrator,sections,route_m,simulated_s,wall_s,wall_per_simulated_s,ratio,max_active,peak_MB,compile_s\n");
    const int counts[] = { 0, 1, 5, 20, 0, 1, 5, 20 };
    const int integ[] = { OLE_INT_NEWMARK, OLE_INT_NEWMARK, OLE_INT_NEWMARK, OLE_INT_NEWMARK,
                          OLE_INT_IDA, OLE_INT_IDA, OLE_INT_IDA, OLE_INT_IDA };
    enum { NC = sizeof counts / sizeof counts[0] };
    int repeats = argc > 3 ? atoi(argv[3]) : 2;
    const char *only = argc > 4 ? argv[4] : "";     /* "newmark" or "ida": that integrator alone */
    outcome best[NC];
    double peak[NC];
    int ok[NC] = { 0 };
    for (int rep = 0; rep < (repeats > 0 ? repeats : 1); rep++)
        for (int c = 0; c < NC; c++) {
            int n = counts[c];
            const char *iname = integ[c] == OLE_INT_IDA ? "ida" : "newmark";
            if (n > max_sec || (*only && strcmp(only, iname))) continue;
            int pfd[2];
            if (pipe(pfd)) { perror("pipe"); return 4; }
            pid_t pid = fork();
            if (pid == 0) {
                close(pfd[0]);
                char err[OLE_ERRLEN] = "";
                outcome o = { 0 };
                int rc = n ? run_route(n, integ[c], &o, err) : run_model(integ[c], &o, err);
                if (rc) fprintf(stderr, "bench_route: %s\n", err);
                if (write(pfd[1], &o, sizeof o) != (ssize_t)sizeof o) rc = 4;
                _exit(rc);
            }
            close(pfd[1]);
            outcome o = { 0 };
            ssize_t got = read(pfd[0], &o, sizeof o);
            close(pfd[0]);
            int st;
            struct rusage ru;
            wait4(pid, &st, 0, &ru);
            if (got != (ssize_t)sizeof o || !WIFEXITED(st) || WEXITSTATUS(st)) { fprintf(stderr, "bench_route: case %d failed\n", n); continue; }
            printf("round %d: %-7s %-6s %2d sections %8.0f m: %7.2f s simulated, %7.2f s wall (%.4f s per simulated s), "
                   "%d active at most, peak %.0f MB\n", rep + 1, iname, n ? "route" : "model", n ? n : 1, o.route_m,
                   o.simulated, o.wall, o.wall / o.simulated, o.max_active, (double)ru.ru_maxrss / 1024.0);
            fflush(stdout);
            if (!ok[c] || o.wall < best[c].wall) best[c] = o;
            peak[c] = (double)ru.ru_maxrss / 1024.0;
            ok[c] = 1;
        }
    for (int c = 0; c < NC; c++) {
        if (!ok[c]) continue;
        int n = counts[c], b = c < 4 ? 1 : 5;      /* the one-section route of the same integrator */
        double per = best[c].wall / best[c].simulated;
        double base = ok[b] ? best[b].wall / best[b].simulated : NAN;
        fprintf(f, "%s,%s,%d,%.1f,%.3f,%.3f,%.5f,%.3f,%d,%.1f,%.3f\n", n ? "route" : "model",
                integ[c] == OLE_INT_IDA ? "ida" : "newmark", n ? n : 1, best[c].route_m, best[c].simulated, best[c].wall,
                per, per / base, best[c].max_active, peak[c], best[c].compile);
    }
    fclose(f);
    return 0;
}
