/* route_file.c: a route file (top-level `route:`, docs/model-file.md "Routes") -> ole_route:
 * the tension sections in chainage order, each a validated standalone ole_desc (its catenary
 * inline or from an included file, the route's pantographs, simulation, fatigue and wear), and
 * the overlap geometry: section i's first mast at x0_i = x0_{i-1} + L_{i-1} - (its K_i shared
 * spans), own_m from overlap middle to overlap middle, every mast once.  A file without `route:`
 * is a one-section route equal to ole_desc_load's description.  Messages "FILE:LINE: FIELD: ...". */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"
#include "input/model_file.h"

#define MERGE_M 1e-3          /* shared spans agree within this (m) */

/* "FILE:LINE: FIELD: what" ("FILE: --set: FIELD: what" for a node from --set); returns OLE_EINPUT */
static int bad(char *err, size_t errlen, const char *file, const ole_ynode *at, const char *field, const char *fmt, ...)
{
    char what[OLE_ERRLEN];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    if (!err || !errlen) return OLE_EINPUT;
    if (at && at->line <= 0) snprintf(err, errlen, "%s: --set: %s: %s", file, field, what);
    else snprintf(err, errlen, "%s:%d: %s: %s", file, at ? at->line : 1, field, what);
    return OLE_EINPUT;
}

/* ---------------------------------------------------------------- trees
 * A section's model is read from a mapping put together from nodes of the route file and of
 * the included file: a view, whose arrays are its own and whose children are borrowed. */
typedef struct { ole_ynode n; char **keys; int *lines; ole_ynode **items; int cap; } view;

static int view_init(view *v, int line, int cap)
{
    memset(v, 0, sizeof *v);
    v->keys = calloc((size_t)cap, sizeof *v->keys);
    v->lines = calloc((size_t)cap, sizeof *v->lines);
    v->items = calloc((size_t)cap, sizeof *v->items);
    v->cap = cap;
    v->n = (ole_ynode){ .kind = OLE_YMAP, .line = line, .keys = v->keys, .key_lines = v->lines, .items = v->items };
    return v->keys && v->lines && v->items ? 0 : -1;
}

static void view_add(view *v, const char *key, int line, const ole_ynode *item)
{
    if (!item || v->n.n >= v->cap) return;
    v->keys[v->n.n] = (char *)key;
    v->lines[v->n.n] = line;
    v->items[v->n.n++] = (ole_ynode *)item;
}

/* the entry `key` of map m, with its key's line */
static void view_copy(view *v, const ole_ynode *m, const char *key)
{
    for (int i = 0; m && i < m->n; i++)
        if (m->items[i] && !strcmp(m->keys[i], key)) view_add(v, m->keys[i], m->key_lines[i], m->items[i]);
}

static void view_free(view *v)
{
    free(v->keys);
    free(v->lines);
    free(v->items);
    memset(v, 0, sizeof *v);
}

/* the slot of `key` in map m (appended, holding NULL, when absent); NULL when out of memory */
static ole_ynode **map_slot(ole_ynode *m, const char *key, int line)
{
    for (int i = 0; i < m->n; i++)
        if (!strcmp(m->keys[i], key)) return &m->items[i];
    char **k = realloc(m->keys, sizeof *k * (size_t)(m->n + 1));
    if (k) m->keys = k;
    ole_ynode **it = k ? realloc(m->items, sizeof *it * (size_t)(m->n + 1)) : NULL;
    if (it) m->items = it;
    int *kl = it ? realloc(m->key_lines, sizeof *kl * (size_t)(m->n + 1)) : NULL;
    if (kl) m->key_lines = kl;
    char *s = kl ? strdup(key) : NULL;
    if (!s) return NULL;
    m->keys[m->n] = s;
    m->key_lines[m->n] = line;
    m->items[m->n] = NULL;
    return &m->items[m->n++];
}

/* ---------------------------------------------------------------- --set */
/* route.sections.K.catenary... (or route.sections[K].catenary...): applied after the
 * included catenaries are in the tree, so that they reach an included one too */
static int late_set(const char *a)
{
    const char *p = "route.sections";
    size_t n = strlen(p);
    if (strncmp(a, p, n)) return 0;
    a += n;
    if (*a != '.' && *a != '[') return 0;
    a++;
    if (*a < '0' || *a > '9') return 0;
    while (*a >= '0' && *a <= '9') a++;
    if (*a == ']') a++;
    return !strncmp(a, ".catenary", 9) && (a[9] == '.' || a[9] == '[' || a[9] == '=');
}

static int apply_sets(ole_ynode *root, const char *path, const char *const *sets, int n_sets, int late,
                      char *err, size_t errlen)
{
    for (int i = 0; i < n_sets; i++) {
        if (late_set(sets[i]) != late) continue;
        if (ole_yaml_set(root, sets[i], err, errlen)) {
            char m[OLE_ERRLEN];
            snprintf(m, sizeof m, "%s", err);
            snprintf(err, errlen, "%s: %s", path, m);
            return OLE_EINPUT;
        }
    }
    return OLE_OK;
}

/* ---------------------------------------------------------------- sections */
typedef struct {
    const ole_ynode *item, *cat, *faults, *overlap;
    char *file;               /* the file its catenary comes from (malloc'd) */
    int inline_cat;           /* 1: in the route file */
} sec_src;

/* dir of the route file + rel (rel absolute: itself) */
static char *resolve(const char *route_path, const char *rel)
{
    const char *slash = strrchr(route_path, '/');
    size_t dl = rel[0] == '/' || !slash ? 0 : (size_t)(slash - route_path) + 1;
    char *p = malloc(dl + strlen(rel) + 1);
    if (!p) return NULL;
    memcpy(p, route_path, dl);
    strcpy(p + dl, rel);
    return p;
}

/* include: FILE -> its top-level catenary: grafted into the section's item as `catenary` */
static int graft_include(ole_ynode *item, const ole_ynode *inc, const char *path, const char *f, sec_src *s,
                         char *err, size_t errlen)
{
    char e[OLE_ERRLEN], fi[300];
    if (inc->kind != OLE_YSCALAR || !inc->scalar[0])
        return bad(err, errlen, path, inc, f, "expected a file name (relative to the route file)");
    if (!(s->file = resolve(path, inc->scalar))) return bad(err, errlen, path, inc, f, "out of memory");
    ole_ynode *r = ole_yaml_load(s->file, e, sizeof e);
    if (!r) return bad(err, errlen, path, inc, f, "cannot read the included file: %s", e);
    int idx = -1;
    for (int i = 0; r->kind == OLE_YMAP && i < r->n; i++)
        if (r->items[i] && !strcmp(r->keys[i], "catenary")) idx = i;
    if (idx < 0 || r->items[idx]->kind != OLE_YMAP) {
        snprintf(fi, sizeof fi, "catenary");
        int rc = bad(err, errlen, s->file, idx < 0 ? r : r->items[idx], fi,
                     idx < 0 ? "missing required key (an included section file gives its catenary: block; "
                               "included from %s line %d)"
                             : "expected a mapping (included from %s line %d)", path, inc->line);
        ole_yaml_free(r);
        return rc;
    }
    ole_ynode **slot = map_slot(item, "catenary", inc->line);
    if (!slot) { ole_yaml_free(r); return bad(err, errlen, path, inc, f, "out of memory"); }
    *slot = r->items[idx];                 /* moved: the included tree gives it up */
    r->items[idx] = NULL;
    ole_yaml_free(r);
    return OLE_OK;
}

/* one item of route.sections: keys, name, include xor catenary, overlap_spans */
static int section_item(ole_ynode *item, int i, const char *path, ole_route *rt, sec_src *s, char *err, size_t errlen)
{
    char f[96], fk[128];
    snprintf(f, sizeof f, "route.sections[%d]", i);
    if (item->kind != OLE_YMAP) return bad(err, errlen, path, item, f, "expected a mapping (one tension section)");
    if (ole_model_check_keys(item, path, f, "route.sections[]", err, errlen)) return OLE_EINPUT;
    const ole_ynode *name = ole_ymap_get(item, "name"), *inc = ole_ymap_get(item, "include");
    const ole_ynode *cat = ole_ymap_get(item, "catenary"), *ov = ole_ymap_get(item, "overlap_spans");
    ole_route_section *sec = &rt->sec[i];
    snprintf(fk, sizeof fk, "%s.name", f);
    if (name && (name->kind != OLE_YSCALAR || !name->scalar[0] || strlen(name->scalar) >= sizeof sec->name))
        return bad(err, errlen, path, name, fk, "expected a name of 1 to %d characters", (int)sizeof sec->name - 1);
    if (name) snprintf(sec->name, sizeof sec->name, "%s", name->scalar);
    else snprintf(sec->name, sizeof sec->name, "S%d", i + 1);
    for (int j = 0; j < i; j++)
        if (!strcmp(rt->sec[j].name, sec->name))
            return bad(err, errlen, path, name ? name : item, fk, "'%s' is the name of route.sections[%d] already: "
                       "names must differ", sec->name, j);
    if (inc && cat) {
        ole_ynode at = { .line = cat->line };
        for (int j = 0; j < item->n; j++)
            if (!strcmp(item->keys[j], "catenary")) at.line = item->key_lines[j];   /* the key's line */
        return bad(err, errlen, path, &at, f, "include (line %d) and catenary both given: give one of them", inc->line);
    }
    if (!inc && !cat)
        return bad(err, errlen, path, item, f, "missing its catenary: give include: FILE or catenary: {...}");
    snprintf(fk, sizeof fk, "%s.overlap_spans", f);
    double k = 0;
    if (ov && ole_ynumber(ov, &k)) return bad(err, errlen, path, ov, fk, "expected a whole number of spans");
    if (k != floor(k) || k < 0 || k > 1000) return bad(err, errlen, path, ov, fk, "expected a whole number of spans, got %g", k);
    if (i == 0 && k != 0)
        return bad(err, errlen, path, ov, fk, "must be 0 (or absent) for the first section: it has no predecessor");
    if (i > 0 && !ov)
        return bad(err, errlen, path, item, fk, "missing required key: the spans shared with the previous section "
                   "(>= 1: sections meet at overlaps)");
    if (i > 0 && k < 1)
        return bad(err, errlen, path, ov, fk, "must be >= 1 (sections meet at overlaps), got %g", k);
    sec->overlap_spans = (int)k;
    s->item = item;
    s->overlap = ov;
    s->inline_cat = cat != NULL;
    if (cat) return (s->file = strdup(path)) ? OLE_OK : bad(err, errlen, path, item, f, "out of memory");
    snprintf(fk, sizeof fk, "%s.include", f);
    return graft_include(item, inc, path, fk, s, err, errlen);
}

/* "FILE:LINE: catenary..." -> "FILE:LINE: route.sections[i].catenary..." (a field of the route file's item) */
static void prefix_field(char *err, size_t errlen, const char *file, const char *key, int i)
{
    char m[OLE_ERRLEN], pre[64];
    size_t fl = strlen(file);
    if (strncmp(err, file, fl) || (err[fl] != ':')) return;
    const char *p = err + fl + 1;
    if (!strncmp(p, " --set:", 7)) p += 7;
    else while (*p >= '0' && *p <= '9') p++;
    if (*p == ':') p++;
    if (*p == ' ') p++;
    if (strncmp(p, key, strlen(key))) return;
    snprintf(pre, sizeof pre, "route.sections[%d].", i);
    snprintf(m, sizeof m, "%.*s%s%s", (int)(p - err), err, pre, p);
    snprintf(err, errlen, "%s", m);
}

/* the section's catenary alone, checked in its own file (the rest is the route file's) */
static int check_catenary(const sec_src *s, int i, char *err, size_t errlen)
{
    view v;
    ole_ynode speed = { .kind = OLE_YSCALAR, .line = 1, .scalar = "1" };
    char *sk[] = { "speed_kmh" };
    int sl[] = { 1 };
    ole_ynode *si[] = { &speed };
    ole_ynode sim = { .kind = OLE_YMAP, .line = 1, .n = 1, .keys = sk, .key_lines = sl, .items = si };
    ole_desc d;
    if (view_init(&v, 1, 2)) { view_free(&v); return bad(err, errlen, s->file, NULL, "catenary", "out of memory"); }
    view_add(&v, "catenary", 1, s->cat);
    view_add(&v, "simulation", 1, &sim);
    int rc = ole_desc_from_yaml(&v.n, s->file, &d, err, errlen);
    if (!rc) ole_desc_free(&d);
    else if (s->inline_cat) prefix_field(err, errlen, s->file, "catenary", i);
    view_free(&v);
    return rc;
}

/* the model of section i (travel_m <= 0) or the route's (travel_m: the route's length, catenary sec 0's):
 * its catenary and faults, the route's other blocks; a section's simulation without the travel keys */
static int section_desc(const ole_ynode *root, const sec_src *s, int i, const char *path, double travel_m,
                        const char *sec_name, ole_desc *d, char *err, size_t errlen)
{
    static const char *const blocks[] = { "name", "pantographs", "fatigue", "wear" };
    static const char *const travel[] = { "start_x_m", "end_x_m", "window_m" };
    const ole_ynode *sim = ole_ymap_get(root, "simulation");
    view v, vs;
    int rc = OLE_EINPUT;
    if (view_init(&v, root->line, 8) || view_init(&vs, sim ? sim->line : 1, sim && sim->kind == OLE_YMAP ? sim->n + 1 : 1))
        goto done;
    for (int b = 0; b < 4; b++) view_copy(&v, root, blocks[b]);
    view_add(&v, "catenary", s->item->line, s->cat);
    view_add(&v, "faults", s->item->line, s->faults);
    if (travel_m > 0 || !sim || sim->kind != OLE_YMAP) view_copy(&v, root, "simulation");
    else {
        for (int k = 0; k < sim->n; k++) {
            int skip = 0;
            for (int t = 0; t < 3; t++) skip |= !strcmp(sim->keys[k], travel[t]);
            if (!skip) view_add(&vs, sim->keys[k], sim->key_lines[k], sim->items[k]);
        }
        view_add(&v, "simulation", sim->line, &vs.n);
    }
    rc = ole_desc_from_yaml_travel(&v.n, path, travel_m, d, err, errlen);
    if (rc) {
        size_t l = strlen(err);
        prefix_field(err, errlen, path, "faults", i);
        if (travel_m <= 0 && l + 1 < errlen)
            snprintf(err + strlen(err), errlen - strlen(err), " (in tension section %s)", sec_name);
    }
done:
    if (rc && !err[0]) snprintf(err, errlen, "%s: out of memory", path);
    view_free(&v);
    view_free(&vs);
    return rc;
}

/* ---------------------------------------------------------------- geometry */

/* overlaps disjoint (each section keeps at least one span its own) and shared spans equal */
static int check_overlaps(ole_route *rt, const sec_src *src, const char *path, char *err, size_t errlen)
{
    char f[96];
    for (int j = 0; j < rt->n_sec; j++) {   /* named at the later of the two overlaps (the next section's key) */
        int before = rt->sec[j].overlap_spans, after = j + 1 < rt->n_sec ? rt->sec[j + 1].overlap_spans : 0;
        int at = j + 1 < rt->n_sec ? j + 1 : j;
        snprintf(f, sizeof f, "route.sections[%d].overlap_spans", at);
        if (before + after >= rt->sec[j].d.n_spans)
            return bad(err, errlen, path, src[at].overlap, f, "%d: section %s has %d spans, %d shared with the "
                       "previous section and %d with the next: overlaps must not meet (each section keeps at least "
                       "one span its own, so that at most two contact wires lie over any point)",
                       rt->sec[at].overlap_spans, rt->sec[j].name, rt->sec[j].d.n_spans, before, after);
    }
    for (int i = 1; i < rt->n_sec; i++) {
        const ole_desc *a = &rt->sec[i - 1].d, *b = &rt->sec[i].d;
        int K = rt->sec[i].overlap_spans;
        snprintf(f, sizeof f, "route.sections[%d].overlap_spans", i);
        for (int j = 0; j < K; j++) {
            int ja = a->n_spans - K + j;
            double la = a->spans[ja].length_m, lb = b->spans[j].length_m;
            if (fabs(la - lb) > MERGE_M)
                return bad(err, errlen, path, src[i].overlap, f, "%d: span %d of %s (%.4f m, %s) and span %d of %s "
                           "(%.4f m, %s) differ by %.1f mm, more than 1 mm: shared spans hang from the same masts", K,
                           j + 1, rt->sec[i].name, lb, src[i].file, ja + 1, rt->sec[i - 1].name, la, src[i - 1].file,
                           1e3 * fabs(la - lb));
        }
    }
    return OLE_OK;
}

static double span_sum(const ole_desc *d, int from, int to)
{
    double s = 0;
    for (int j = from; j < to; j++) s += d->spans[j].length_m;
    return s;
}

/* chainage, own_m, the route's length and masts (an overlap's once: the earlier section's) */
static int geometry(ole_route *rt)
{
    int nm = 1;
    for (int i = 0; i < rt->n_sec; i++) {
        ole_route_section *s = &rt->sec[i];
        s->length_m = ole_desc_line_length(&s->d);
        if (i > 0) {
            const ole_route_section *p = &rt->sec[i - 1];
            s->x0_m = p->x0_m + p->length_m - span_sum(&p->d, p->d.n_spans - s->overlap_spans, p->d.n_spans);
        }
        nm += s->d.n_spans - s->overlap_spans;
    }
    for (int i = 0; i < rt->n_sec; i++) {
        ole_route_section *s = &rt->sec[i];
        s->own_m[0] = s->x0_m;
        s->own_m[1] = s->x0_m + s->length_m;
        if (i > 0) {
            const ole_route_section *p = &rt->sec[i - 1];
            s->own_m[0] = 0.5 * (s->x0_m + p->x0_m + p->length_m);    /* the middle of the overlap: the same */
        }
        if (i + 1 < rt->n_sec) {
            const ole_route_section *n = &rt->sec[i + 1];
            s->own_m[1] = 0.5 * (n->x0_m + s->x0_m + s->length_m);  /* sum as the next one's own_m[0]: they meet */
        }
    }
    const ole_route_section *last = &rt->sec[rt->n_sec - 1];
    rt->length_m = last->x0_m + last->length_m;
    if (!(rt->mast_x_m = malloc(sizeof *rt->mast_x_m * (size_t)nm))) return -1;
    rt->n_masts = 0;
    for (int i = 0; i < rt->n_sec; i++) {
        const ole_route_section *s = &rt->sec[i];
        double x = s->x0_m + span_sum(&s->d, 0, s->overlap_spans);
        if (i == 0) rt->mast_x_m[rt->n_masts++] = x;
        for (int j = s->overlap_spans; j < s->d.n_spans; j++) {
            x += s->d.spans[j].length_m;
            rt->mast_x_m[rt->n_masts++] = x;
        }
    }
    return rt->n_masts == nm ? 0 : -1;
}

/* ---------------------------------------------------------------- loading */

static int one_section(ole_ynode *root, const char *path, ole_route *rt, char *err, size_t errlen)
{
    int rc = ole_desc_from_yaml(root, path, &rt->d, err, errlen);
    if (!rc) rc = ole_desc_from_yaml(root, path, &rt->sec[0].d, err, errlen);
    if (rc) return rc;
    rt->n_sec = 1;
    snprintf(rt->sec[0].name, sizeof rt->sec[0].name, "S1");
    snprintf(rt->name, sizeof rt->name, "%s", rt->d.name);
    return geometry(rt) ? bad(err, errlen, path, root, "catenary", "out of memory") : OLE_OK;
}

static int route_sections(ole_ynode *root, const char *path, const char *const *sets, int n_sets, ole_route *rt,
                          sec_src *src, int *n_src, char *err, size_t errlen)
{
    ole_ynode *r = NULL;
    for (int i = 0; i < root->n; i++)
        if (root->items[i] && !strcmp(root->keys[i], "route")) r = root->items[i];
    const ole_ynode *cat = ole_ymap_get(root, "catenary"), *flt = ole_ymap_get(root, "faults");
    if (cat) return bad(err, errlen, path, cat, "catenary", "a route file gives its catenaries per section "
                        "(route.sections[].catenary or include): not also at the top level");
    if (flt) return bad(err, errlen, path, flt, "faults", "a route file gives faults per section (route.sections[].faults)");
    if (r->kind != OLE_YMAP) return bad(err, errlen, path, r, "route", "expected a mapping with sections:");
    if (ole_model_check_keys(r, path, "route", "route", err, errlen)) return OLE_EINPUT;
    ole_ynode *l = NULL;
    for (int i = 0; i < r->n; i++)
        if (r->items[i] && !strcmp(r->keys[i], "sections")) l = r->items[i];
    if (!l) return bad(err, errlen, path, r, "route.sections", "missing required key (the tension sections, in order)");
    if (l->kind != OLE_YSEQ || l->n < 1)
        return bad(err, errlen, path, l, "route.sections", "expected a sequence of at least one tension section");
    if (l->n > OLE_MAX_SECTIONS)
        return bad(err, errlen, path, l, "route.sections", "has %d sections, at most %d allowed", l->n, OLE_MAX_SECTIONS);
    if (!(rt->sec = calloc((size_t)l->n, sizeof *rt->sec))) return bad(err, errlen, path, l, "route.sections", "out of memory");
    for (int i = 0; i < l->n; i++) {
        *n_src = i + 1;
        if (section_item(l->items[i], i, path, rt, &src[i], err, errlen)) return OLE_EINPUT;
    }
    if (apply_sets(root, path, sets, n_sets, 1, err, errlen)) return OLE_EINPUT;
    for (int i = 0; i < l->n; i++) {
        src[i].cat = ole_ymap_get(src[i].item, "catenary");
        src[i].faults = ole_ymap_get(src[i].item, "faults");
        if (check_catenary(&src[i], i, err, errlen)) return OLE_EINPUT;
    }
    rt->n_sec = l->n;
    return OLE_OK;
}

static int route_file(ole_ynode *root, const char *path, const char *const *sets, int n_sets, ole_route *rt,
                      char *err, size_t errlen)
{
    sec_src *src = calloc(OLE_MAX_SECTIONS, sizeof *src);
    int n_src = 0, rc = OLE_EINPUT;
    if (!src) return bad(err, errlen, path, root, "route", "out of memory");
    if (route_sections(root, path, sets, n_sets, rt, src, &n_src, err, errlen)) goto done;
    for (int i = 0; i < rt->n_sec; i++)        /* each a standalone model: its own length, start 0, whole line */
        if (section_desc(root, &src[i], i, path, 0.0, rt->sec[i].name, &rt->sec[i].d, err, errlen)) goto done;
    if (check_overlaps(rt, src, path, err, errlen)) goto done;
    if (geometry(rt)) { bad(err, errlen, path, root, "route", "out of memory"); goto done; }
    if (section_desc(root, &src[0], 0, path, rt->length_m, rt->sec[0].name, &rt->d, err, errlen)) goto done;
    snprintf(rt->name, sizeof rt->name, "%s", rt->d.name);
    rc = OLE_OK;
done:
    for (int i = 0; i < n_src; i++) free(src[i].file);
    free(src);
    return rc;
}

int ole_route_load(const char *path, const char *const *sets, int n_sets, ole_route *r, char *err, size_t errlen)
{
    memset(r, 0, sizeof *r);
    if (err && errlen) err[0] = '\0';
    if (!path || !*path) return bad(err, errlen, "(route)", NULL, "path", "no file name given");
    snprintf(r->path, sizeof r->path, "%s", path ? path : "");
    ole_ynode *root = ole_yaml_load(path, err, errlen);
    int rc = root ? OLE_OK : OLE_EINPUT;
    int is_route = root && root->kind == OLE_YMAP && ole_ymap_get(root, "route") != NULL;
    if (!rc) rc = apply_sets(root, path, sets, n_sets, 0, err, errlen);
    if (!rc && !is_route) rc = apply_sets(root, path, sets, n_sets, 1, err, errlen);
    is_route = root && root->kind == OLE_YMAP && ole_ymap_get(root, "route") != NULL;   /* --set may add it */
    if (!rc && !is_route) {
        if ((r->sec = calloc(1, sizeof *r->sec))) rc = one_section(root, path, r, err, errlen);
        else rc = bad(err, errlen, path, root, "catenary", "out of memory");
    } else if (!rc) {
        rc = route_file(root, path, sets, n_sets, r, err, errlen);
    }
    ole_yaml_free(root);
    if (rc) ole_route_free(r);
    return rc;
}

void ole_route_free(ole_route *r)
{
    if (!r) return;
    for (int i = 0; r->sec && i < r->n_sec; i++) ole_desc_free(&r->sec[i].d);
    free(r->sec);
    free(r->mast_x_m);
    ole_desc_free(&r->d);
    r->sec = NULL;
    r->mast_x_m = NULL;
    r->n_sec = r->n_masts = 0;
}
