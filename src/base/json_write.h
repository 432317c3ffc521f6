/* json_write.h: what every summary writer needs (output.c, route_output.c, spans.c): a JSON
 * number (null when not finite), a quoted, escaped string, and the seven EN 50318 statistics
 * of one force record as keys. */
#ifndef OLE_JSON_WRITE_H
#define OLE_JSON_WRITE_H
#include <math.h>
#include <stdio.h>
#include "olesim.h"

static inline void ole_jnum(FILE *f, double v)
{
    if (isfinite(v)) fprintf(f, "%.10g", v); else fputs("null", f);
}

static inline void ole_jstr(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"' || *s == '\\') fprintf(f, "\\%c", *s);
        else if ((unsigned char)*s < 0x20) fprintf(f, "\\u%04x", *s);
        else fputc(*s, f);
    }
    fputc('"', f);
}

/* "mean_N": .., "std_N": .., "stat_max_N", "stat_min_N", "max_N", "min_N", "loss_pct" (no braces) */
static inline void ole_jstats(FILE *f, const ole_force_stats *s)
{
    fputs("\"mean_N\": ", f); ole_jnum(f, s->mean_N); fputs(", \"std_N\": ", f); ole_jnum(f, s->std_N);
    fputs(", \"stat_max_N\": ", f); ole_jnum(f, s->stat_max_N); fputs(", \"stat_min_N\": ", f); ole_jnum(f, s->stat_min_N);
    fputs(", \"max_N\": ", f); ole_jnum(f, s->max_N); fputs(", \"min_N\": ", f); ole_jnum(f, s->min_N);
    fputs(", \"loss_pct\": ", f); ole_jnum(f, s->loss_pct);
}

/* the same and "samples" */
static inline void ole_jstats_n(FILE *f, const ole_force_stats *s)
{
    ole_jstats(f, s);
    fprintf(f, ", \"samples\": %zu", s->n);
}
#endif
