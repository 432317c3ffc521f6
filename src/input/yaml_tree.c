/* yaml_tree.c: a YAML document as a tree of ole_ynode with 1-based source lines,
 * built from libyaml's event parser, and --set KEY=VALUE overrides on it.
 * Rejects what a model file has no use for and what could exhaust the machine:
 * aliases, complex keys, duplicate keys, several documents, nesting deeper than
 * OLE_YAML_MAX_DEPTH, files over OLE_YAML_MAX_BYTES, more than OLE_YAML_MAX_NODES. */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>
#include "olesim.h"

#define OLE_YAML_MAX_DEPTH 64
#define OLE_YAML_MAX_BYTES (16L << 20)
#define OLE_YAML_MAX_NODES 2000000L

typedef struct {
    ole_ynode *node;
    int cap;          /* allocated items */
    char *key;        /* OLE_YMAP: key waiting for its value */
    int line;         /* its line */
} frame;

typedef struct {
    const char *name;
    char *err;
    size_t errlen;
    frame st[OLE_YAML_MAX_DEPTH + 1];
    int depth;        /* frames in use */
    long nodes;
    int docs;
    ole_ynode *root;
} builder;

static void msg(char *err, size_t errlen, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    if (err && errlen) vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
}

void ole_yaml_free(ole_ynode *n)
{
    if (!n) return;
    for (int i = 0; i < n->n; i++) {
        if (n->keys) free(n->keys[i]);
        ole_yaml_free(n->items[i]);
    }
    free(n->keys);
    free(n->key_lines);
    free(n->items);
    free(n->scalar);
    free(n);
}

static ole_ynode *node_new(ole_ykind kind, int line)
{
    ole_ynode *n = calloc(1, sizeof *n);
    if (n) { n->kind = kind; n->line = line; }
    return n;
}

/* dotted path of the innermost frames, e.g. "catenary.spans[2]" */
static void frame_path(const builder *b, char *out, size_t len)
{
    size_t k = 0;
    out[0] = '\0';
    for (int i = 1; i < b->depth && k < len; i++) {
        const ole_ynode *p = b->st[i - 1].node;
        if (p->kind == OLE_YMAP)
            k += snprintf(out + k, len - k, "%s%s", k ? "." : "", p->keys[p->n - 1]);
        else
            k += snprintf(out + k, len - k, "[%d]", p->n - 1);
    }
}

/* "NAME:LINE: PATH.KEY: what" for the open frames (key may be NULL) */
static int fail(builder *b, int line, const char *key, const char *what)
{
    char path[256];
    frame_path(b, path, sizeof path);
    if (key) {
        size_t k = strlen(path);
        snprintf(path + k, sizeof path - k, "%s%s", k ? "." : "", key);
    }
    msg(b->err, b->errlen, "%s:%d: %s%s%s", b->name, line, path, path[0] ? ": " : "", what);
    return -1;
}

/* append child n (owned on success and on failure) to the top frame, or make it the root */
static int attach(builder *b, ole_ynode *n)
{
    if (b->depth == 0) { b->root = n; return 0; }
    frame *f = &b->st[b->depth - 1];
    ole_ynode *p = f->node;
    if (p->n == f->cap) {
        int cap = f->cap ? 2 * f->cap : 4;
        ole_ynode **items = realloc(p->items, cap * sizeof *items);
        if (items) p->items = items;
        char **keys = p->kind == OLE_YMAP && items ? realloc(p->keys, cap * sizeof *keys) : NULL;
        if (keys) p->keys = keys;
        int *kl = keys ? realloc(p->key_lines, cap * sizeof *kl) : NULL;
        if (kl) p->key_lines = kl;
        if (!items || (p->kind == OLE_YMAP && !kl)) { ole_yaml_free(n); return fail(b, 0, NULL, "out of memory"); }
        f->cap = cap;
    }
    if (p->kind == OLE_YMAP) {
        p->keys[p->n] = f->key;
        p->key_lines[p->n] = f->line;
        f->key = NULL;
    }
    p->items[p->n++] = n;
    return 0;
}

typedef struct { const char *key; int idx; } keyref;
static int by_key(const void *a, const void *b)
{
    const keyref *x = a, *y = b;
    int c = strcmp(x->key, y->key);
    return c ? c : (x->idx > y->idx) - (x->idx < y->idx);
}

/* the keys of a finished mapping are unique (sorted copy, O(n log n)) */
static int check_duplicates(builder *b, const frame *f)
{
    const ole_ynode *m = f->node;
    if (m->n < 2) return 0;
    keyref *r = malloc(m->n * sizeof *r);
    if (!r) return fail(b, m->line, NULL, "out of memory");
    for (int i = 0; i < m->n; i++) r[i] = (keyref){ m->keys[i], i };
    qsort(r, m->n, sizeof *r, by_key);
    int first = -1, dup = -1;
    for (int i = 1; i < m->n; i++)
        if (!strcmp(r[i].key, r[i - 1].key) && (dup < 0 || r[i].idx < dup)) {
            dup = r[i].idx;
            first = r[i - 1].idx;
        }
    free(r);
    if (dup < 0) return 0;
    char what[64];
    snprintf(what, sizeof what, "duplicate key (first at line %d)", m->key_lines[first]);
    return fail(b, m->key_lines[dup], m->keys[dup], what);
}

static int on_scalar(builder *b, const yaml_event_t *ev, int line)
{
    const char *v = (const char *)ev->data.scalar.value;
    size_t len = ev->data.scalar.length;
    frame *f = b->depth ? &b->st[b->depth - 1] : NULL;
    char *s = malloc(len + 1);
    if (!s) return fail(b, line, NULL, "out of memory");
    memcpy(s, v, len);
    s[len] = '\0';
    if (f && f->node->kind == OLE_YMAP && !f->key) {
        if (strlen(s) != len) { free(s); return fail(b, line, NULL, "a key contains a NUL character"); }
        f->key = s;
        f->line = line;
        return 0;
    }
    ole_ynode *n = node_new(OLE_YSCALAR, line);
    if (!n) { free(s); return fail(b, line, NULL, "out of memory"); }
    n->scalar = s;
    return attach(b, n);
}

static int on_start(builder *b, ole_ykind kind, int line)
{
    const frame *f = b->depth ? &b->st[b->depth - 1] : NULL;
    if (f && f->node->kind == OLE_YMAP && !f->key)
        return fail(b, line, NULL, "a mapping key must be a scalar, not a sequence or mapping");
    if (b->depth == OLE_YAML_MAX_DEPTH) {
        msg(b->err, b->errlen, "%s:%d: nesting deeper than %d levels", b->name, line, OLE_YAML_MAX_DEPTH);
        return -1;
    }
    ole_ynode *n = node_new(kind, line);
    if (!n) return fail(b, line, NULL, "out of memory");
    if (attach(b, n)) return -1;
    b->st[b->depth++] = (frame){ .node = n };
    return 0;
}

static int on_end(builder *b)
{
    frame *f = &b->st[b->depth - 1];
    int rc = f->node->kind == OLE_YMAP ? check_duplicates(b, f) : 0;
    b->depth--;
    return rc;
}

static const char *pending_key(const builder *b)
{
    return b->depth ? b->st[b->depth - 1].key : NULL;
}

static int on_event(builder *b, const yaml_event_t *ev)
{
    int line = (int)ev->start_mark.line + 1;
    if (ev->type == YAML_SCALAR_EVENT || ev->type == YAML_SEQUENCE_START_EVENT || ev->type == YAML_MAPPING_START_EVENT)
        if (++b->nodes > OLE_YAML_MAX_NODES) {
            msg(b->err, b->errlen, "%s:%d: more than %ld YAML nodes", b->name, line, OLE_YAML_MAX_NODES);
            return -1;
        }
    switch (ev->type) {
    case YAML_DOCUMENT_START_EVENT:
        if (b->docs++) {
            msg(b->err, b->errlen, "%s:%d: only one YAML document is allowed", b->name, line);
            return -1;
        }
        return 0;
    case YAML_ALIAS_EVENT:
        return fail(b, line, pending_key(b), "YAML aliases (*name) are not supported: write the value out");
    case YAML_SCALAR_EVENT: return on_scalar(b, ev, line);
    case YAML_SEQUENCE_START_EVENT: return on_start(b, OLE_YSEQ, line);
    case YAML_MAPPING_START_EVENT: return on_start(b, OLE_YMAP, line);
    case YAML_SEQUENCE_END_EVENT:
    case YAML_MAPPING_END_EVENT: return on_end(b);
    default: return 0;
    }
}

static int line_of_offset(const char *text, size_t len, size_t off)
{
    int line = 1;
    for (size_t i = 0; i < off && i < len; i++) line += text[i] == '\n';
    return line;
}

static void parser_error(builder *b, const yaml_parser_t *p, const char *text, size_t len)
{
    int line = p->error == YAML_READER_ERROR ? line_of_offset(text, len, p->problem_offset)
                                              : (int)p->problem_mark.line + 1;
    const char *problem = p->problem ? p->problem : "parser error";
    if (p->context)
        msg(b->err, b->errlen, "%s:%d: invalid YAML: %s (%s at line %d)", b->name, line, problem,
            p->context, (int)p->context_mark.line + 1);
    else
        msg(b->err, b->errlen, "%s:%d: invalid YAML: %s", b->name, line, problem);
}

/* text -> tree; *root NULL when the text holds no document.  0 or -1 (message in err) */
static int parse_text(const char *text, size_t len, const char *name, ole_ynode **root, char *err, size_t errlen)
{
    builder *b = calloc(1, sizeof *b);
    yaml_parser_t p;
    int rc = 0, done = 0;
    *root = NULL;
    if (!b || !yaml_parser_initialize(&p)) {
        free(b);
        msg(err, errlen, "%s: out of memory", name);
        return -1;
    }
    *b = (builder){ .name = name, .err = err, .errlen = errlen };
    yaml_parser_set_input_string(&p, (const unsigned char *)text, len);
    while (!rc && !done) {
        yaml_event_t ev;
        if (!yaml_parser_parse(&p, &ev)) { parser_error(b, &p, text, len); rc = -1; break; }
        rc = on_event(b, &ev);
        done = ev.type == YAML_STREAM_END_EVENT;
        yaml_event_delete(&ev);
    }
    for (int i = 0; i < b->depth; i++) free(b->st[i].key);
    if (rc) ole_yaml_free(b->root);
    else *root = b->root;
    yaml_parser_delete(&p);
    free(b);
    return rc;
}

static ole_ynode *parse_mapping(const char *text, size_t len, const char *name, char *err, size_t errlen)
{
    ole_ynode *root = NULL;
    if (len > (size_t)OLE_YAML_MAX_BYTES) {
        msg(err, errlen, "%s: too large: more than %ld MiB", name, OLE_YAML_MAX_BYTES >> 20);
        return NULL;
    }
    if (parse_text(text, len, name, &root, err, errlen)) return NULL;
    if (!root || root->kind != OLE_YMAP) {
        msg(err, errlen, "%s:%d: the model must be a YAML mapping (key: value lines)", name, root ? root->line : 1);
        ole_yaml_free(root);
        return NULL;
    }
    return root;
}

ole_ynode *ole_yaml_parse_string(const char *text, const char *name, char *err, size_t errlen)
{
    return parse_mapping(text ? text : "", text ? strlen(text) : 0, name ? name : "(string)", err, errlen);
}

/* whole file into memory, at most OLE_YAML_MAX_BYTES + 1 bytes */
static char *read_file(const char *path, size_t *len, char *err, size_t errlen)
{
    FILE *f = fopen(path, "rb");
    size_t cap = 1 << 16, n = 0;
    char *buf = f ? malloc(cap) : NULL;
    while (buf && n <= (size_t)OLE_YAML_MAX_BYTES) {
        if (n == cap) {
            char *nb = realloc(buf, cap *= 2);
            if (!nb) { free(buf); buf = NULL; errno = ENOMEM; break; }
            buf = nb;
        }
        size_t got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (!got) {
            if (ferror(f)) { free(buf); buf = NULL; }
            break;
        }
    }
    if (!buf) msg(err, errlen, "%s: cannot read: %s", path, strerror(errno ? errno : EIO));
    if (f) fclose(f);
    *len = n;
    return buf;
}

ole_ynode *ole_yaml_load(const char *path, char *err, size_t errlen)
{
    size_t len = 0;
    errno = 0;
    char *text = read_file(path, &len, err, errlen);
    if (!text) return NULL;
    ole_ynode *root = parse_mapping(text, len, path, err, errlen);
    free(text);
    return root;
}

const ole_ynode *ole_ymap_get(const ole_ynode *map, const char *key)
{
    if (!map || map->kind != OLE_YMAP || !key) return NULL;
    for (int i = 0; i < map->n; i++)
        if (map->items[i] && !strcmp(map->keys[i], key)) {
            map->items[i]->used = 1;   /* bookkeeping flag only: the tree is otherwise untouched */
            return map->items[i];
        }
    return NULL;
}

/* ---------------------------------------------------------------- --set */

static void zero_lines(ole_ynode *n)
{
    n->line = 0;
    for (int i = 0; i < n->n; i++) zero_lines(n->items[i]);
}

/* the slot for key in map, appended (holding NULL) when absent; NULL when out of memory */
static ole_ynode **map_slot(ole_ynode *m, const char *key)
{
    for (int i = 0; i < m->n; i++)
        if (!strcmp(m->keys[i], key)) return &m->items[i];
    char **keys = realloc(m->keys, (m->n + 1) * sizeof *keys);
    if (keys) m->keys = keys;
    ole_ynode **items = keys ? realloc(m->items, (m->n + 1) * sizeof *items) : NULL;
    if (items) m->items = items;
    int *kl = items ? realloc(m->key_lines, (m->n + 1) * sizeof *kl) : NULL;
    if (kl) m->key_lines = kl;
    char *k = kl ? strdup(key) : NULL;
    if (!k) return NULL;
    m->keys[m->n] = k;
    m->key_lines[m->n] = 0;
    m->items[m->n] = NULL;
    return &m->items[m->n++];
}

/* the slot that component comp (ending at *end) of the key names inside cur */
static ole_ynode **child_slot(ole_ynode *cur, const char *key, const char *comp, size_t clen,
                              char *err, size_t errlen)
{
    int plen = (int)(comp - key) - (comp > key);
    char c[80];
    snprintf(c, sizeof c, "%.*s", (int)(clen < 79 ? clen : 79), comp);
    if (cur->kind == OLE_YMAP) {
        ole_ynode **s = clen < sizeof c ? map_slot(cur, c) : NULL;
        if (!s) msg(err, errlen, "--set KEY=VALUE: %s: key component too long or out of memory", key);
        return s;
    }
    if (cur->kind == OLE_YSCALAR) {
        msg(err, errlen, "--set KEY=VALUE: '%.*s' is a scalar: it has no item '%s' (in '%s')", plen, key, c, key);
        return NULL;
    }
    char *e;
    long i = strtol(c, &e, 10);
    if (c[0] < '0' || c[0] > '9' || *e) {
        msg(err, errlen, "--set KEY=VALUE: '%.*s' is a sequence: '%s' is not an index (in '%s')", plen, key, c, key);
        return NULL;
    }
    if (i >= cur->n) {
        msg(err, errlen, "--set KEY=VALUE: '%.*s' has %d items: index '%s' is out of range (in '%s')",
            plen, key, cur->n, c, key);
        return NULL;
    }
    return &cur->items[i];
}

/* "spans[2].length_m" -> "spans.2.length_m": paths as messages print them */
static char *bracket_to_dot(const char *a, size_t klen)
{
    char *k = malloc(klen + 1);
    size_t j = 0;
    if (!k) return NULL;
    for (size_t i = 0; i < klen; i++) {
        if (a[i] == '[') k[j++] = '.';
        else if (a[i] != ']') k[j++] = a[i];
    }
    k[j] = 0;
    return k;
}

/* KEY (up to eq) is a dotted path of non-empty components, at most OLE_YAML_MAX_DEPTH */
static int check_key(const char *a, size_t klen, char *err, size_t errlen)
{
    int comps = 1, bad = klen == 0 || a[0] == '.' || a[klen - 1] == '.';
    for (size_t i = 0; i < klen; i++) {
        comps += a[i] == '.';
        bad |= a[i] == '.' && i + 1 < klen && a[i + 1] == '.';
    }
    if (bad) msg(err, errlen, "--set KEY=VALUE: empty key or key component in '%s'", a);
    else if (comps > OLE_YAML_MAX_DEPTH) msg(err, errlen, "--set KEY=VALUE: more than %d key components in '%s'", OLE_YAML_MAX_DEPTH, a);
    return bad || comps > OLE_YAML_MAX_DEPTH;
}

static ole_ynode *parse_value(const char *a, const char *v, char *err, size_t errlen)
{
    char e[OLE_ERRLEN];
    ole_ynode *n = NULL;
    if (parse_text(v, strlen(v), "value", &n, e, sizeof e)) {
        const char *why = strstr(e, "invalid YAML");
        msg(err, errlen, "--set KEY=VALUE: bad value in '%s': %s", a, why ? why : e);
        return NULL;
    }
    if (!n && (n = node_new(OLE_YSCALAR, 0)) && !(n->scalar = strdup(""))) { free(n); n = NULL; }
    if (!n) msg(err, errlen, "--set KEY=VALUE: out of memory");
    else zero_lines(n);
    return n;
}

int ole_yaml_set(ole_ynode *root, const char *a, char *err, size_t errlen)
{
    const char *eq = a ? strchr(a, '=') : NULL;
    if (!eq) { msg(err, errlen, "--set KEY=VALUE: no '=' in '%s'", a ? a : "(null)"); return OLE_EINPUT; }
    size_t klen = (size_t)(eq - a);
    if (check_key(a, klen, err, errlen)) return OLE_EINPUT;
    if (!root || root->kind != OLE_YMAP) { msg(err, errlen, "--set KEY=VALUE: no model to set '%s' in", a); return OLE_EINPUT; }
    char *key = bracket_to_dot(a, klen);
    ole_ynode *val = key ? parse_value(a, eq + 1, err, errlen) : NULL;
    ole_ynode *cur = root, **slot = NULL;
    for (const char *c = key; val && c; ) {
        const char *dot = strchr(c, '.');
        size_t clen = dot ? (size_t)(dot - c) : strlen(c);
        if (!(slot = child_slot(cur, key, c, clen, err, errlen))) break;
        if (!dot) break;
        if (!*slot && !(*slot = node_new(OLE_YMAP, 0))) {
            msg(err, errlen, "--set KEY=VALUE: out of memory");
            slot = NULL;
            break;
        }
        cur = *slot;
        c = dot + 1;
    }
    if (slot) { ole_yaml_free(*slot); *slot = val; val = NULL; }
    int rc = slot ? 0 : OLE_EINPUT;
    if (!key) msg(err, errlen, "--set KEY=VALUE: out of memory");
    ole_yaml_free(val);
    free(key);
    return rc;
}

int ole_ynumber(const ole_ynode *n, double *v)
{
    char *end;
    if (!n || n->kind != OLE_YSCALAR) return -1;
    *v = strtod(n->scalar, &end);
    return (*n->scalar && !*end && isfinite(*v)) ? 0 : -1;
}

int ole_ybad(char *err, size_t errlen, const char *path, const ole_ynode *n, const char *field, const char *what)
{
    snprintf(err, errlen, "%s:%d: %s: %s", path, n ? n->line : 1, field, what);
    return OLE_EINPUT;
}
