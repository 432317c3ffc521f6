/* spans.h: the contact force's EN 50318 statistics span by span and the worst spans (spans.c). */
#ifndef OLE_SPANS_H
#define OLE_SPANS_H
#include <stdio.h>
#include "olesim.h"

typedef struct {
    int span;              /* 0-based span index */
    int panto;             /* pantograph */
    double x0_m, x1_m;     /* the span's masts */
    ole_force_stats s;     /* over the samples of pantograph panto with x in [x0, x1] */
} ole_span_stat;

/* one entry per (span wholly inside the analysis window, pantograph), spans in order and
 * pantographs within a span; *out allocated (free()), *n may be 0 */
int ole_span_stats(const ole_model *m, const ole_results *r, ole_span_stat **out, int *n);
/* order[0..n-1]: indices into v, worst first: most contact loss, then the lowest
 * Fm - 3 sigma, then the largest sigma, then the lower span index */
int ole_span_rank(const ole_span_stat *v, int n, int *order);
/* the summary.json keys "spans" and "worst_spans" (at most n_worst), each line ending ",\n" */
int ole_spans_summary_json(const ole_model *m, const ole_results *r, int n_worst, FILE *f);
/* spans.csv (docs/commands.md): one row per entry of ole_span_stats */
int ole_write_spans_csv(const ole_model *m, const ole_run_opts *o, const ole_results *r, FILE *f);

#endif
