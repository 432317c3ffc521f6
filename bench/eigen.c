/* eigen.c: the eigen-solve of the reference catenary (models/en50318_2002.yaml) by spectrum
 * slicing (src/eigen_slice.c) for 600, 1800 and 3000 modes, and ARPACK on KLU (src/eigen.c,
 * the solver it replaces) for 300 modes side by side; CPU and wall seconds (one BLAS thread),
 * slices, max residual |K phi - lambda M phi| / |K phi| and max |Phi^T M Phi - I|.
 * CSV: solver,modes,f_max_hz,cpu_s,wall_s,slices,arpack_slices,resid_max,orth_max
 * usage: bench_eigen OUT.csv */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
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

int main(int argc, char **argv)
{
    if (argc < 2) { fprintf(stderr, "usage: bench_eigen OUT.csv\n"); return 2; }
    openblas_set_num_threads(1);
    char err[OLE_ERRLEN];
    ole_desc d;
    ole_model *m = NULL;
    if (ole_desc_load("models/en50318_2002.yaml", NULL, 0, &d, err, sizeof err) || ole_model_compile(&d, &m, err, sizeof err)) {
        fprintf(stderr, "bench_eigen: %s\n", err);
        return 2;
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
    ole_model_free(m);
    ole_desc_free(&d);
    return 0;
}
