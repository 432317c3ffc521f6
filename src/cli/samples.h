/* samples.h: random samples of a model for montecarlo and sweep --samples (samples.c). */
#ifndef OLE_SAMPLES_H
#define OLE_SAMPLES_H
#include <stdio.h>
#include "cli/sweep.h"
#include "post/sample_stats.h"

/* the model's seed keys (with the --set of o->pass): OLE_EINPUT with a message when it has none */
int sw_seed_keys(const sw_opts *o, sw_strv *keys);
/* every case of P becomes samples + 1 cases: the ideal line (P->ideal, its seeds empty), then sample i with
 * every seed key = seed0 + i (i = 0 .. samples - 1); the seed keys become P's last keys */
int sw_plan_samples(sw_plan *P, const sw_strv *seed_keys, int samples, long long seed0);
/* a row's number at a summary path (NAN: not ok, absent, null) */
double sw_row_value(const sw_row *r, const char *path);
/* statistics of a path over the rows idx[0..n-1]; scratch: 2 n doubles */
void sw_column_stats(const sw_row *rows, const int *idx, int n, const char *path, ole_sample_stats *s, double *scratch);
/* "n": .., "mean": .., "sd", "min", "p5", "p50", "p95", "max", "mean_ci95": [lo, hi] (no braces) */
void sw_json_stats(FILE *f, const ole_sample_stats *s);
/* sweep --samples: bands.csv (per grid point: every statistic's ideal value, p5, p50, p95) and its plot
 * (scripts/plot-sweep-band.sh: std_N against the first varied key); nothing without samples */
int sw_finish_samples(const sw_opts *o, const sw_plan *P, const sw_row *rows);
#endif
