/* spans.h: the contact force's EN 50318 statistics span by span and the worst spans (spans.c). */
#ifndef OLE_SPANS_H
#define OLE_SPANS_H
#include <stdio.h>
#include "olesim.h"

typedef struct {
    int span;              /* 0-based span index */
    int panto;             /* pantograph */
    int section;           /* a route's: the section whose own_m holds the span's middle; -1 (single model) */
    double x0_m, x1_m;     /* the span's masts */
    ole_force_stats s;     /* over the samples of pantograph panto with x in [x0, x1] */
} ole_span_stat;

/* the signals the statistics read: masts, window, pantographs' samples (p at [p * n_samples + k]) */
typedef struct {
    int n_masts;
    const double *mast_x_m;
    double window_m[2];
    int n_panto;
    size_t n_samples;
    const double *x_m, *force_N, *force_filt_N;
} ole_span_input;
/* the core of ole_span_stats (a route's spans use it too): one entry per (span between consecutive
 * masts wholly inside the window, pantograph that reaches it); *out allocated (free()), section -1 */
int ole_span_stats_of(const ole_span_input *in, ole_span_stat **out, int *n);
/* one entry per (span wholly inside the analysis window, pantograph), spans in order and
 * pantographs within a span; *out allocated (free()), *n may be 0 */
int ole_span_stats(const ole_model *m, const ole_results *r, ole_span_stat **out, int *n);
/* order[0..n-1]: indices into v, worst first: most contact loss, then the lowest
 * Fm - 3 sigma, then the largest sigma, then the lower span index */
int ole_span_rank(const ole_span_stat *v, int n, int *order);
/* the summary.json keys "spans" and "worst_spans" (at most n_worst), each line ending ",\n" */
int ole_spans_summary_json(const ole_model *m, const ole_results *r, int n_worst, FILE *f);
/* the two keys of ole_spans_summary_json for the entries v[0..n) ("section" in each entry when v's is >= 0) */
int ole_spans_json(const ole_span_stat *v, int n, int n_worst, FILE *f);
/* spans.csv for v[0..n) (sec 1: a column "section" after "pantograph", a route's) */
int ole_spans_csv(const ole_span_stat *v, int n, int sec, FILE *f);
/* spans.csv (docs/commands.md): one row per entry of ole_span_stats */
int ole_write_spans_csv(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f);

#endif
