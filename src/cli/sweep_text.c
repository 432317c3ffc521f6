/* sweep_text.c: the text a sweep reads and writes: string lists and buffers, whole files, a
 * word quoted for the shell, CSV fields, and a case's summary.json as a flat view of its JSON
 * ("pantographs[0].mean_N" -> "116.3"). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"
#include "cli/cli_files.h"
#include "cli/sweep.h"

void *sw_xrealloc(void *p, size_t n)
{
    void *q = realloc(p, n ? n : 1);
    if (!q) { fprintf(stderr, "olesim: sweep: out of memory\n"); exit(OLE_ENUM); }
    return q;
}

char *sw_xstrdup(const char *s)
{
    size_t n = strlen(s) + 1;
    return memcpy(sw_xrealloc(NULL, n), s, n);
}

void sw_sv_push(sw_strv *s, const char *x)
{
    if (s->n + 1 >= s->cap) {
        s->cap = s->cap ? 2 * s->cap : 16;
        s->v = sw_xrealloc(s->v, sizeof *s->v * (size_t)s->cap);
    }
    s->v[s->n++] = sw_xstrdup(x);
    s->v[s->n] = NULL;
}

void sw_sv_free(sw_strv *s)
{
    for (int i = 0; i < s->n; i++) free(s->v[i]);
    free(s->v);
    memset(s, 0, sizeof *s);
}

void sw_b_add(sw_buf *b, const char *x, size_t len)
{
    if (b->n + len + 1 > b->cap) {
        while (b->n + len + 1 > b->cap) b->cap = b->cap ? 2 * b->cap : 256;
        b->s = sw_xrealloc(b->s, b->cap);
    }
    memcpy(b->s + b->n, x, len);
    b->n += len;
    b->s[b->n] = 0;
}
void sw_b_str(sw_buf *b, const char *x) { sw_b_add(b, x, strlen(x)); }

/* the whole of a file (NUL-terminated), NULL if unreadable; at most max bytes */
char *sw_read_file(const char *path, size_t max)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    sw_buf b = { 0 };
    char tmp[4096];
    size_t k;
    sw_b_add(&b, "", 0);
    while ((k = fread(tmp, 1, sizeof tmp, f)) > 0 && b.n < max) sw_b_add(&b, tmp, k);
    fclose(f);
    return b.s;
}

int sw_write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (!f) return -1;
    fputs(text, f);
    return fclose(f);
}

/* a word for the shell: bare when it is plainly safe, else single-quoted */
void sw_sh_word(sw_buf *b, const char *w)
{
    int plain = *w != 0;
    for (const char *p = w; *p; p++)
        if (!strchr("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./=:,+@%", *p)) plain = 0;
    if (plain) { sw_b_str(b, w); return; }
    sw_b_str(b, "'");
    for (const char *p = w; *p; p++) {
        if (*p == '\'') sw_b_str(b, "'\\''");
        else sw_b_add(b, p, 1);
    }
    sw_b_str(b, "'");
}

/* a CSV field, quoted when it needs it */
void sw_csv_field(FILE *f, const char *s)
{
    if (!strpbrk(s, ",\"\n\r")) { fputs(s, f); return; }
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"') fputc('"', f);
        fputc(*s == '\n' || *s == '\r' ? ' ' : *s, f);
    }
    fputc('"', f);
}

/* one CSV line into fields (quotes as RFC 4180, no line breaks inside fields) */
int sw_csv_split(const char *line, sw_strv *out)
{
    sw_buf b = { 0 };
    const char *p = line;
    for (;;) {
        b.n = 0;
        sw_b_add(&b, "", 0);
        while (*p == ' ' || *p == '\t') p++;
        if (*p == '"') {
            for (p++;; p++) {
                if (!*p) { free(b.s); return -1; }
                if (*p == '"') { if (p[1] == '"') { sw_b_add(&b, "\"", 1); p++; } else { p++; break; } }
                else sw_b_add(&b, p, 1);
            }
            while (*p == ' ' || *p == '\t') p++;
        } else {
            const char *e = p;
            while (*e && *e != ',') e++;
            const char *t = e;
            while (t > p && (t[-1] == ' ' || t[-1] == '\t' || t[-1] == '\r')) t--;
            sw_b_add(&b, p, (size_t)(t - p));
            p = e;
        }
        sw_sv_push(out, b.s);
        if (*p == ',') { p++; continue; }
        if (*p && *p != '\r') { free(b.s); return -1; }
        break;
    }
    free(b.s);
    return 0;
}

/* ---------------------------------------------------------------- summary.json */
/* a flat view of a JSON document: "pantographs[0].mean_N" -> "116.3" (null -> "") */
typedef struct { const char *s; size_t i; int bad, depth; sw_flat *out; } jp_t;

static void jp_ws(jp_t *p) { while (p->s[p->i] && strchr(" \t\r\n", p->s[p->i])) p->i++; }

static char *jp_string(jp_t *p)
{
    sw_buf b = { 0 };
    sw_b_add(&b, "", 0);
    p->i++;
    for (;;) {
        char c = p->s[p->i];
        if (!c) { p->bad = 1; return b.s; }
        p->i++;
        if (c == '"') return b.s;
        if (c == '\\') {
            char e = p->s[p->i++];
            if (!e) { p->bad = 1; return b.s; }
            if (e == 'u') { p->i += 4; sw_b_add(&b, "?", 1); continue; }
            const char *m = strchr("\"\"\\\\//b\bf\fn\nr\rt\t", e);
            if (!m) { p->bad = 1; return b.s; }
            sw_b_add(&b, m + 1, 1);
            continue;
        }
        sw_b_add(&b, &c, 1);
    }
}

static void jp_value(jp_t *p, const char *path)
{
    char sub[512];
    jp_ws(p);
    char c = p->s[p->i];
    if (p->bad || ++p->depth > 64) { p->bad = 1; return; }
    if (c == '{' || c == '[') {
        int k = 0;
        p->i++;
        jp_ws(p);
        if (p->s[p->i] == (c == '{' ? '}' : ']')) { p->i++; p->depth--; return; }
        for (;; k++) {
            jp_ws(p);
            if (c == '{') {
                if (p->s[p->i] != '"') { p->bad = 1; return; }
                char *key = jp_string(p);
                snprintf(sub, sizeof sub, "%s%s%s", path, *path ? "." : "", key);
                free(key);
                jp_ws(p);
                if (p->s[p->i++] != ':') { p->bad = 1; return; }
            } else {
                snprintf(sub, sizeof sub, "%s[%d]", path, k);
            }
            jp_value(p, sub);
            if (p->bad) return;
            jp_ws(p);
            char d = p->s[p->i++];
            if (d == ',') continue;
            if (d == (c == '{' ? '}' : ']')) break;
            p->bad = 1;
            return;
        }
    } else if (c == '"') {
        char *v = jp_string(p);
        sw_sv_push(&p->out->path, path);
        sw_sv_push(&p->out->val, v);
        free(v);
    } else {
        size_t j = p->i;
        while (p->s[j] && strchr("+-0123456789.eEtruefalsn", p->s[j])) j++;
        if (j == p->i) { p->bad = 1; return; }
        char v[64];
        snprintf(v, sizeof v, "%.*s", (int)(j - p->i), p->s + p->i);
        p->i = j;
        sw_sv_push(&p->out->path, path);
        sw_sv_push(&p->out->val, strcmp(v, "null") ? v : "");
    }
    p->depth--;
}

int sw_flat_parse(const char *text, sw_flat *out)
{
    jp_t p = { text, 0, 0, 0, out };
    jp_value(&p, "");
    jp_ws(&p);
    return p.bad || text[p.i] ? -1 : 0;
}

const char *sw_flat_get(const sw_flat *f, const char *path)
{
    for (int i = 0; i < f->path.n; i++)
        if (!strcmp(f->path.v[i], path)) return f->val.v[i];
    return NULL;
}

void sw_flat_free(sw_flat *f) { sw_sv_free(&f->path); sw_sv_free(&f->val); }

/* a complete summary.json: parses, and names a speed and pantograph 0's mean */
int sw_summary_load(const char *dir, sw_flat *f)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/summary.json", dir);
    char *t = sw_read_file(path, 1 << 24);
    memset(f, 0, sizeof *f);
    if (!t) return -1;
    int rc = sw_flat_parse(t, f);
    free(t);
    if (rc || !sw_flat_get(f, "speed_kmh") || !sw_flat_get(f, "pantographs[0].mean_N")) { sw_flat_free(f); return -1; }
    return 0;
}

int sw_n_pantographs(const sw_flat *f)
{
    int n = 0;
    char k[64];
    for (;; n++) {
        snprintf(k, sizeof k, "pantographs[%d].mean_N", n);
        if (!sw_flat_get(f, k)) return n;
    }
}
