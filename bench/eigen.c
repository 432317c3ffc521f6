/* eigen.c: the eigen-solve of the reference catenary (models/en50318_2002.yaml) by spectrum
 * slicing (src/numeric/eigen_slice.c) for 600, 1800 and 3000 modes, and ARPACK on KLU (src/numeric/eigen.c,
 * the solver it replaces) for 300 modes side by side; CPU and wall seconds (one BLAS thread),
 * slices, max residual |K phi - lambda M phi| / |K phi| and max |Phi^T M Phi - I|.
 * CSV: solver,modes,f_max_hz,cpu_s,wall_s,slices,arpack_slices,resid_max,orth_max
 * With CACHE.csv also the basis cache (src/reduce/modes_cache.c): a modal run (1800 modes, Newmark
 * 1 ms, 300 km/h) into an empty cache directory (the miss), then three hits; per run the
 * cache state, timing_s.eigen (basis and modal system set-up), the rest of ole_simulate (static
 * equilibrium, integration: rest_s), the whole ole_simulate and
 * the entry's size.  CSV: run,modes,modes_cache,eigen_s,rest_s,simulate_s,entry_mb
 * usage: bench_eigen OUT.csv [CACHE.csv]   (OUT.csv "-": the cache case only) */
#define _DEFAULT_SOURCE 1
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <dirent.h>
#include <sys/stat.h>
#include <cblas.h>
#include "olesim.h"

static double clk(clockid_t c)
{
    struct timespec t;
    clock_gettime(c, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* max |Phi^T M Phi - I| by one product */
static double orth_defect(const ole_csc *M, const double *phi, int nev)
{
    size_t n = (size_t)M->n;
    double *MP = calloc(n * (size_t)nev, sizeof *MP), *G = calloc((size_t)nev * (size_t)nev, sizeof *G), w = 0;
    if (!MP || !G) { free(MP); free(G); return NAN; }
    for (int j = 0; j < nev; j++) ole_csc_mul(M, phi + (size_t)j * n, MP + (size_t)j * n);
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, nev, nev, (int)n, 1.0, phi, (int)n, MP, (int)n, 0.0, G, nev);
    for (int j = 0; j < nev; j++)
        for (int i = 0; i < nev; i++) w = fmax(w, fabs(G[(size_t)j * nev + i] - (i == j)));
    free(MP); free(G);
    return w;
}

/* total size (MB) of the files in dir, and remove them and dir */
static double dir_mb_remove(const char *dir, int remove)
{
    DIR *dp = opendir(dir);
    double mb = 0;
    struct dirent *e;
    char p[4200];
    struct stat st;
    while (dp && (e = readdir(dp))) {
        if (e->d_name[0] == '.') continue;
        snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
        if (stat(p, &st) == 0) mb += (double)st.st_size / 1048576.0;
        if (remove) unlink(p);
    }
    if (dp) closedir(dp);
    if (remove) rmdir(dir);
    return mb;
}

static int cache_case(const ole_model *m, const char *csv)
{
    char dir[] = "/tmp/olesim-bench-cache.XXXXXX", err[OLE_ERRLEN];
    if (!mkdtemp(dir)) { perror("mkdtemp"); return 4; }
    FILE *f = fopen(csv, "w");
    if (!f) { perror(csv); rmdir(dir); return 4; }
    fprintf(f, "run,modes,modes_cache,eigen_s,rest_s,simulate_s,entry_mb\n");
    static const char *state[] = { "off", "miss", "hit", "stale" };
    int rc = 0;
    for (int k = 0; k < 4 && !rc; k++) {
        ole_run_opts o;
        ole_results r = { 0 };
        ole_run_opts_default(&m->desc, &o);
        o.speed_kmh = 300;
        o.integrator = OLE_INT_NEWMARK;
        o.newmark_dt_s = 1e-3;
        o.reduction = OLE_RED_MODAL;
        o.n_modes = 1800;
        o.modes_cache_dir = dir;
        double w0 = clk(CLOCK_MONOTONIC);
        rc = ole_simulate(m, &o, &r, err, sizeof err);
        double wall = clk(CLOCK_MONOTONIC) - w0;
        if (rc) fprintf(stderr, "bench_eigen: %s\n", err);
        else
            fprintf(f, "%d,%d,%s,%.3f,%.3f,%.3f,%.1f\n", k, r.n_modes,
                    r.modes_cache >= 0 && r.modes_cache < 4 ? state[r.modes_cache] : "?", r.t_eigen_s,
                    wall - r.t_eigen_s, wall, dir_mb_remove(dir, 0));
        fflush(f);
        ole_results_free(&r);
    }
    fclose(f);
    dir_mb_remove(dir, 1);
    return rc ? 3 : 0;
}

int main(int argc, char **argv)
{
    if (argc < 2) { fprintf(stderr, "usage: bench_eigen OUT.csv [CACHE.csv]\n"); return 2; }
    openblas_set_num_threads(1);
    char err[OLE_ERRLEN];
    ole_desc d;
    ole_model *m = NULL;
    if (ole_desc_load("models/en50318_2002.yaml", NULL, 0, &d, err, sizeof err) || ole_model_compile(&d, &m, err, sizeof err)) {
        fprintf(stderr, "bench_eigen: %s\n", err);
        return 2;
    }
    if (!strcmp(argv[1], "-")) {
        int rc = argc > 2 ? cache_case(m, argv[2]) : 0;
        ole_model_free(m);
        ole_desc_free(&d);
        return rc;
    }
    FILE *f = fopen(argv[1], "w");
    if (!f) { perror(argv[1]); return 4; }
    fprintf(f, "solver,modes,f_max_hz,cpu_s,wall_s,slices,arpack_slices,resid_max,orth_max\n");
    const int counts[] = { 600, 1800, 3000 };
    for (int c = 0; c < 3; c++) {
        ole_slice_info si;
        int got = 0;
        double *lam = NULL, *phi = NULL;
        double w0 = clk(CLOCK_MONOTONIC), c0 = clk(CLOCK_PROCESS_CPUTIME_ID);
        int rc = ole_eig_slice(&m->K, &m->M, counts[c], 0, NULL, &got, &lam, &phi, NULL, &si, err, sizeof err);
        double wall = clk(CLOCK_MONOTONIC) - w0, cpu = clk(CLOCK_PROCESS_CPUTIME_ID) - c0;
        if (rc) { fprintf(stderr, "bench_eigen: %s\n", err); return 3; }
        double orth = counts[c] <= 1800 ? orth_defect(&m->M, phi, got) : NAN;
        fprintf(f, "slicing,%d,%.3f,%.3f,%.3f,%d,%d,%.3g,%.3g\n", got, sqrt(lam[got - 1]) / (2 * OLE_PI), cpu, wall,
                si.n_slices, si.n_arpack, si.resid_max, orth);
        fflush(f);
        free(lam); free(phi);
        ole_slice_info_free(&si);
    }
    int nev = 300;
    double *lam = malloc(sizeof *lam * nev), *phi = malloc(sizeof *phi * (size_t)nev * (size_t)m->n_dof);
    double w0 = clk(CLOCK_MONOTONIC), c0 = clk(CLOCK_PROCESS_CPUTIME_ID);
    int rc = ole_eig_arpack(&m->K, &m->M, nev, 0.0, lam, phi, err, sizeof err);
    double wall = clk(CLOCK_MONOTONIC) - w0, cpu = clk(CLOCK_PROCESS_CPUTIME_ID) - c0;
    if (rc) { fprintf(stderr, "bench_eigen: %s\n", err); return 3; }
    fprintf(f, "arpack-klu,%d,%.3f,%.3f,%.3f,1,1,,%.3g\n", nev, sqrt(lam[nev - 1]) / (2 * OLE_PI), cpu, wall,
            orth_defect(&m->M, phi, nev));
    free(lam); free(phi);
    fclose(f);
    if (argc > 2 && (rc = cache_case(m, argv[2]))) return rc;
    ole_model_free(m);
    ole_desc_free(&d);
    return 0;
}
