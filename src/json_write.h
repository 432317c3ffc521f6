/* json_write.h: the two JSON scalars every summary writer needs (output.c, route_output.c):
 * a number (null when not finite) and a quoted, escaped string. */
#ifndef OLE_JSON_WRITE_H
#define OLE_JSON_WRITE_H
#include <math.h>
#include <stdio.h>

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
#endif
