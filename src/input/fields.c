/* fields.c: typed, checked reads of a YAML tree's fields for the file readers (model files,
 * routes, validation cases): a number in a range, an integer, a list, a choice of names, a
 * sequence, a mapping of numbers, the keys of a mapping against those it accepts (with the
 * nearest known key as a hint).  Every failure is "FILE:LINE: FIELD: what is wrong" ("FILE:
 * --set: FIELD: ..." for values given by --set). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include "olesim.h"
#include "input/fields.h"

/* vsnprintf: no truncation warnings */
mf_path mf_path_fmt(const char *fmt, ...)
{
    mf_path p;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(p.s, sizeof p.s, fmt, ap);
    va_end(ap);
    return p;
}

mf_path mf_key_path(const char *parent, const char *key)
{
    return mf_path_fmt("%s%s%s", parent, *parent ? "." : "", key);
}

mf_path mf_idx_path(const char *parent, int i)
{
    return mf_path_fmt("%s[%d]", parent, i);
}

/* "FILE:LINE: FIELD: what" at node `at`; returns 1 */
int mf_fail(const mf_ctx *c, const ole_ynode *at, const char *field, const char *fmt, ...)
{
    char what[OLE_ERRLEN];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    if (!c->err || !c->errlen) return 1;
    if (at && at->line > 0) snprintf(c->err, c->errlen, "%s:%d: %s: %s", c->file, at->line, field, what);
    else snprintf(c->err, c->errlen, "%s: --set: %s: %s", c->file, field, what);
    return 1;
}

/* ---------------------------------------------------------------- keys */

static int edit_distance(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    int row[64];
    if (la > 62 || lb > 62) return 99;
    for (size_t j = 0; j <= lb; j++) row[j] = (int)j;
    for (size_t i = 1; i <= la; i++) {
        int diag = row[0];
        row[0] = (int)i;
        for (size_t j = 1; j <= lb; j++) {
            int up = row[j], best = diag + (a[i - 1] != b[j - 1]);
            if (up + 1 < best) best = up + 1;
            if (row[j - 1] + 1 < best) best = row[j - 1] + 1;
            row[j] = best;
            diag = up;
        }
    }
    return row[lb];
}

/* the known key a misspelt key most likely meant, or NULL */
static const char *nearest(const char *key, const char *const *known)
{
    const char *best = NULL;
    int best_d = 3;   /* at most 2 edits, or the key without its unit suffix */
    size_t len = strlen(key);
    for (const char *const *k = known; *k; k++) {
        int d = edit_distance(key, *k);
        if (len >= 3 && !strncmp(*k, key, len) && (*k)[len] == '_') d = 1;
        if (d < best_d) { best_d = d; best = *k; }
    }
    return best;
}

void mf_join(const char *const *names, char *buf, size_t n)
{
    size_t k = 0;
    buf[0] = '\0';
    for (int i = 0; names[i] && k < n; i++)
        k += snprintf(buf + k, n - k, "%s%s", i ? ", " : "", names[i]);
}

/* every key of map m is one of known[] (NULL-terminated) */
int mf_check_keys(const mf_ctx *c, const ole_ynode *m, const char *pf, const char *const *known)
{
    for (int i = 0; i < m->n; i++) {
        const char *const *k = known;
        while (*k && strcmp(*k, m->keys[i])) k++;
        if (*k) continue;
        const char *hint = nearest(m->keys[i], known);
        char list[400];
        mf_join(known, list, sizeof list);
        ole_ynode at = { .line = m->key_lines ? m->key_lines[i] : m->items[i]->line };
        if (hint) return mf_fail(c, &at, mf_key_path(pf, m->keys[i]).s, "unknown key (did you mean '%s'?)", hint);
        return mf_fail(c, &at, mf_key_path(pf, m->keys[i]).s, "unknown key (known here: %s)", list);
    }
    return 0;
}

/* ---------------------------------------------------------------- typed getters */

int mf_want(const mf_ctx *c, const ole_ynode *n, const char *f, ole_ykind kind, const char *what)
{
    static const char *const got[] = { "a scalar", "a sequence", "a mapping" };
    if (n->kind == kind) return 0;
    if (n->kind == OLE_YSCALAR) return mf_fail(c, n, f, "expected %s, got '%.40s'", what, n->scalar);
    return mf_fail(c, n, f, "expected %s, got %s", what, got[n->kind]);
}

/* *out = map[key], checked to be of the given kind; NULL when absent and optional */
int mf_child(const mf_ctx *c, const ole_ynode *map, const char *pf, const char *key, int req,
                 ole_ykind kind, const char *what, const ole_ynode **out)
{
    *out = ole_ymap_get(map, key);
    if (!*out) return req ? mf_fail(c, map, mf_key_path(pf, key).s, "missing required key") : 0;
    return mf_want(c, *out, mf_key_path(pf, key).s, kind, what);
}

int mf_in_range(double v, mf_rng r)
{
    return (r.lo_open ? v > r.lo : v >= r.lo) && (r.hi_open ? v < r.hi : v <= r.hi);
}

int mf_out_of_range(const mf_ctx *c, const ole_ynode *n, const char *f, double v, mf_rng r)
{
    char lo[48] = "", hi[48] = "";
    if (r.lo > -HUGE_VAL) snprintf(lo, sizeof lo, "%s %g", r.lo_open ? ">" : ">=", r.lo);
    if (r.hi < HUGE_VAL) snprintf(hi, sizeof hi, "%s%s %g", lo[0] ? " and " : "", r.hi_open ? "<" : "<=", r.hi);
    return mf_fail(c, n, f, "must be %s%s%s%s, got %g", lo, hi, r.why ? " " : "", r.why ? r.why : "", v);
}

static int is_yaml_nonfinite(const char *s)
{
    static const char *const sp[] = { ".nan", ".inf", "+.inf", "-.inf" };
    for (int i = 0; i < 4; i++)
        if (!strcasecmp(s, sp[i])) return 1;
    return 0;
}

/* scalar node n as a finite number in r */
int mf_scalar_num(const mf_ctx *c, const ole_ynode *n, const char *f, mf_rng r, double *out)
{
    char *end;
    if (mf_want(c, n, f, OLE_YSCALAR, "a number")) return 1;
    const char *s = n->scalar;
    if (!s[0]) return mf_fail(c, n, f, "expected a number, got an empty value");
    double v = strtod(s, &end);
    if (is_yaml_nonfinite(s) || (end != s && !*end && !isfinite(v)))
        return mf_fail(c, n, f, "must be a finite number, got '%.40s'", s);
    if (end == s || *end || s[0] == ' ') return mf_fail(c, n, f, "expected a number, got '%.40s'", s);
    if (!mf_in_range(v, r)) return mf_out_of_range(c, n, f, v, r);
    *out = v;
    return 0;
}

/* map[key] as a number in r; def when absent and optional */
int mf_num(const mf_ctx *c, const ole_ynode *map, const char *pf, const char *key, int req, double def,
               mf_rng r, double *out)
{
    const ole_ynode *n = ole_ymap_get(map, key);
    *out = def;
    if (!n) return req ? mf_fail(c, map, mf_key_path(pf, key).s, "missing required key") : 0;
    return mf_scalar_num(c, n, mf_key_path(pf, key).s, r, out);
}

int mf_integer(const mf_ctx *c, const ole_ynode *map, const char *pf, const char *key, int req, int def,
                   mf_rng r, int *out)
{
    double v;
    if (mf_num(c, map, pf, key, req, def, r, &v)) return 1;
    if (v != floor(v)) return mf_fail(c, ole_ymap_get(map, key), mf_key_path(pf, key).s, "must be an integer, got %g", v);
    *out = (int)v;
    return 0;
}

/* map[key] as a sequence of nmin..nmax numbers in r; *n = 0 and out untouched when absent */
int mf_num_list(const mf_ctx *c, const ole_ynode *map, const char *pf, const char *key, int req,
                    int nmin, int nmax, mf_rng r, double *out, int *n)
{
    const ole_ynode *l;
    mf_path f = mf_key_path(pf, key);
    *n = 0;
    if (mf_child(c, map, pf, key, req, OLE_YSEQ, "a sequence of numbers", &l)) return 1;
    if (!l) return 0;
    if (l->n < nmin || l->n > nmax)
        return nmin == nmax ? mf_fail(c, l, f.s, "must have %d values, got %d", nmin, l->n)
                            : mf_fail(c, l, f.s, "must have %d to %d values, got %d", nmin, nmax, l->n);
    for (int i = 0; i < l->n; i++)
        if (mf_scalar_num(c, l->items[i], mf_idx_path(f.s, i).s, r, &out[i])) return 1;
    *n = l->n;
    return 0;
}

/* map[key] as the index of one of names[] (NULL-terminated) */
int mf_choice(const mf_ctx *c, const ole_ynode *map, const char *pf, const char *key, int req,
                  const char *const *names, int def, int *out)
{
    const ole_ynode *n;
    char list[200];
    *out = def;
    if (mf_child(c, map, pf, key, req, OLE_YSCALAR, "a name", &n)) return 1;
    if (!n) return 0;
    for (int i = 0; names[i]; i++)
        if (!strcmp(n->scalar, names[i])) { *out = i; return 0; }
    mf_join(names, list, sizeof list);
    return mf_fail(c, n, mf_key_path(pf, key).s, "must be one of %s, got '%.40s'", list, n->scalar);
}

/* map[key] as an optional sequence of at most nmax items */
int mf_seq(const mf_ctx *c, const ole_ynode *map, const char *pf, const char *key, int nmax, const ole_ynode **l)
{
    if (mf_child(c, map, pf, key, 0, OLE_YSEQ, "a sequence", l)) return 1;
    if (*l && (*l)->n > nmax) return mf_fail(c, *l, mf_key_path(pf, key).s, "has %d items, at most %d allowed", (*l)->n, nmax);
    return 0;
}

int mf_num_map(const mf_ctx *c, const ole_ynode *parent, const char *pf, const char *key, int req,
                   const char *const *known, const mf_numfield *fl)
{
    const ole_ynode *m;
    mf_path f = mf_key_path(pf, key);
    for (int i = 0; known[i]; i++) *fl[i].out = fl[i].def;
    if (mf_child(c, parent, pf, key, req, OLE_YMAP, "a mapping", &m)) return 1;
    if (!m) return 0;
    if (mf_check_keys(c, m, f.s, known)) return 1;
    for (int i = 0; known[i]; i++)
        if (mf_num(c, m, f.s, known[i], fl[i].req, fl[i].def, fl[i].r, fl[i].out)) return 1;
    return 0;
}
