/* membw.c: the one-core streaming rate of this machine at the working-set sizes of the
 * benchmark's catenaries, the floor under a Newmark step once it is memory-bound.
 *
 * A Newmark step (src/integrate/integrate_newmark.c) streams, per catenary unknown, the stiffness,
 * mass and factor diagonals (3 w doubles, w = 6 on the shipped meshes) and eight state
 * vectors: 36 doubles read or written in its two passes.  This program times the STREAM
 * "triad" a = b + s c (two arrays read, one written: 24 bytes per entry) over three arrays
 * whose total is the working set of each catenary named by its number of unknowns (run.sh
 * passes those of the benchmark's 10, 100 and 1000 spans), and writes one CSV row per size:
 * unknowns, size_mb, gb_per_s, and the time a step would take if it moved its 288 bytes per
 * unknown at that rate.  Quote it from the same run as the cases.
 * usage: bench_membw OUT.csv UNKNOWNS... */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "base/wallclock.h"

/* one pass of the triad; the compiler vectorizes it */
static void triad(double *restrict a, const double *restrict b, const double *restrict c, size_t n, double s)
{
    for (size_t i = 0; i < n; i++) a[i] = b[i] + s * c[i];
}

int main(int argc, char **argv)
{
    if (argc < 2) { fprintf(stderr, "usage: %s OUT.csv UNKNOWNS...\n", argv[0]); return 2; }
    FILE *f = fopen(argv[1], "w");
    if (!f) { perror(argv[1]); return 4; }
    fprintf(f, "unknowns,size_mb,gb_per_s,floor_us_per_step\n");
    for (int k = 2; k < argc; k++) {
        char *end;
        long unknowns = strtol(argv[k], &end, 10);
        if (*end || unknowns < 1 || unknowns > 100000000L) { fprintf(stderr, "membw: bad unknowns '%s'\n", argv[k]); return 2; }
        size_t bytes = (size_t)unknowns * 288, n = bytes / 24;
        double *a = malloc(n * sizeof *a), *b = malloc(n * sizeof *b), *c = malloc(n * sizeof *c);
        if (!a || !b || !c) { fprintf(stderr, "membw: out of memory\n"); return 3; }
        for (size_t i = 0; i < n; i++) { a[i] = 0.0; b[i] = 1.0 + (double)(i % 7); c[i] = 0.5; }
        triad(a, b, c, n, 0.25);   /* warm: pages touched, caches filled */
        long reps = 0;
        double best = 1e30, t_all = ole_now_s();
        while (ole_now_s() - t_all < 1.0 || reps < 5) {   /* best of at least one second's passes */
            double t0 = ole_now_s();
            triad(a, b, c, n, 0.25 + 1e-9 * (double)reps);
            double t = ole_now_s() - t0;
            if (t < best) best = t;
            reps++;
        }
        volatile double sink = a[n / 2];   /* the passes' result is used */
        (void)sink;
        double gbs = 24.0 * (double)n / best / 1e9;
        fprintf(f, "%ld,%.1f,%.2f,%.1f\n", unknowns, (double)bytes / 1e6, gbs,
                288.0 * (double)unknowns / (gbs * 1e9) * 1e6);
        free(a); free(b); free(c);
    }
    if (fclose(f)) { perror(argv[1]); return 4; }
    return 0;
}
