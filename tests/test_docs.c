/* test_docs.c: the documentation cannot drift from the code.  docs/model-file.md
 * has one table row per key (first cell the dotted key in backticks), after a marker
 * <!-- keys: model --> or <!-- keys: case -->; the keys are compared both ways with
 * the lists the parsers check against (ole_model_file_keys, ole_case_file_keys), and
 * every documented model key is offered to the parser through --set; every key used
 * in a shipped model or validation case is documented (a mapping whose key list was
 * not registered with ole_model_file_keys would show up there). */
#include <dirent.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"
#include "test.h"

#define DOC "docs/model-file.md"
#define MAX_KEYS 1024

typedef struct { char key[160]; int line; } doc_key;
typedef struct { doc_key k[MAX_KEYS]; int n; } key_set;

/* the key of a table row "| `key` | ...", or 0 */
static int row_key(const char *line, char *key, size_t n)
{
    if (strncmp(line, "| `", 3)) return 0;
    const char *e = strchr(line + 3, '`');
    if (!e || (size_t)(e - line - 3) >= n) return 0;
    snprintf(key, n, "%.*s", (int)(e - line - 3), line + 3);
    return 1;
}

/* the rows of DOC after <!-- keys: WHICH --> up to the next marker; -1 when unreadable */
static int doc_keys(const char *which, key_set *s)
{
    FILE *f = fopen(DOC, "r");
    char line[2048], marker[64], key[160];
    int ln = 0, on = 0;
    if (!f) return -1;
    snprintf(marker, sizeof marker, "<!-- keys: %s -->", which);
    s->n = 0;
    while (fgets(line, sizeof line, f)) {
        ln++;
        if (!strncmp(line, "<!-- keys:", 10)) on = !strncmp(line, marker, strlen(marker));
        else if (on && s->n < MAX_KEYS && row_key(line, key, sizeof key)) {
            snprintf(s->k[s->n].key, sizeof s->k[s->n].key, "%s", key);
            s->k[s->n++].line = ln;
        }
    }
    fclose(f);
    return 0;
}

/* the dotted keys of the parser's groups */
static void parser_keys(const ole_key_group *g, int ng, key_set *s)
{
    s->n = 0;
    for (int i = 0; i < ng; i++)
        for (int j = 0; j < g[i].n && s->n < MAX_KEYS; j++) {
            snprintf(s->k[s->n].key, sizeof s->k[s->n].key, "%s%s%s", g[i].parent, *g[i].parent ? "." : "",
                     g[i].keys[j]);
            s->k[s->n++].line = i;   /* the group */
        }
}

static int find(const key_set *s, const char *key)
{
    for (int i = 0; i < s->n; i++)
        if (!strcmp(s->k[i].key, key)) return i;
    return -1;
}

/* both ways; prints what is missing where; returns the number of problems */
static int compare(const char *which, const ole_key_group *g, int ng, const char *src)
{
    static key_set doc, par;
    int bad = 0;
    CHECK(doc_keys(which, &doc) == 0);
    parser_keys(g, ng, &par);
    for (int i = 0; i < par.n; i++)
        if (find(&doc, par.k[i].key) < 0) {
            bad++;
            printf("    %s key `%s` is accepted by the parser (%s, group \"%s\") but has no row in %s\n", which,
                   par.k[i].key, src, g[par.k[i].line].parent, DOC);
        }
    for (int i = 0; i < doc.n; i++) {
        int j = find(&doc, doc.k[i].key);
        if (j != i) {
            bad++;
            printf("    %s:%d: key `%s` documented twice (first at line %d)\n", DOC, doc.k[i].line, doc.k[i].key,
                   doc.k[j].line);
        } else if (find(&par, doc.k[i].key) < 0) {
            bad++;
            printf("    %s:%d: %s key `%s` is documented but the parser (%s) does not accept it\n", DOC,
                   doc.k[i].line, which, doc.k[i].key, src);
        }
    }
    NOTE("%s keys: %d documented in %s, %d accepted by the parser", which, doc.n, DOC, par.n);
    return bad;
}

TEST(docs_model_file_keys)
{
    int ng;
    const ole_key_group *g = ole_model_file_keys(&ng);
    CHECK(ng > 0);
    CHECK(compare("model", g, ng, "src/input/model_file.c") == 0);
}

TEST(docs_case_file_keys)
{
    int ng;
    const ole_key_group *g = ole_case_file_keys(&ng);
    CHECK(ng > 0);
    CHECK(compare("case", g, ng, "src/validate/validate.c") == 0);
}

/* "catenary.spans[].length_m" -> "catenary.spans[0].length_m" */
static void first_item(const char *key, char *out, size_t n)
{
    size_t j = 0;
    for (; *key && j + 2 < n; key++) {
        out[j++] = *key;
        if (key[0] == '[' && key[1] == ']') out[j++] = '0';
    }
    out[j] = 0;
}

/* 1 when loading the reference model with --set KEY=1 reports KEY as unknown */
static int unknown_to_parser(const char *key)
{
    char set[200], path[180], err[OLE_ERRLEN] = "";
    ole_desc d;
    first_item(key, path, sizeof path);
    snprintf(set, sizeof set, "%s=1", path);
    const char *sets[] = { set };
    int rc = ole_desc_load("models/en50318_2002.yaml", sets, 1, &d, err, sizeof err);
    if (!rc) ole_desc_free(&d);
    return rc && strstr(err, "unknown key") != NULL;
}

TEST(docs_model_keys_reach_the_parser)
{
    static key_set doc;
    int n = 0;
    CHECK(unknown_to_parser("simulation.no_such_key_s"));     /* the probe sees an unknown key */
    CHECK(unknown_to_parser("catenary.droppers.no_such_key")); /* also in a table-driven mapping */
    CHECK(doc_keys("model", &doc) == 0);
    for (int i = 0; i < doc.n; i++)
        if (unknown_to_parser(doc.k[i].key)) {
            n++;
            printf("    %s:%d: `%s`: the parser says unknown key\n", DOC, doc.k[i].line, doc.k[i].key);
        }
    CHECK(n == 0);
    CHECK(doc.n > 0);
}

/* a route's section holds a catenary and faults as the top level does: its keys are those */
static const char *as_documented(const char *p)
{
    static const char sec[] = "route.sections[].";
    size_t n = strlen(sec);
    if (!strncmp(p, sec, n) && (!strncmp(p + n, "catenary.", 9) || !strncmp(p + n, "faults[].", 9))) return p + n;
    return p;
}

/* the dotted keys of every mapping in tree n (items of a sequence as "[]") not in doc;
 * prints each, returns their number */
static int undocumented(const ole_ynode *n, const char *path, const key_set *doc, const char *file)
{
    char p[256];
    int bad = 0;
    for (int i = 0; n && i < n->n; i++) {
        if (n->kind == OLE_YMAP) {
            snprintf(p, sizeof p, "%s%s%s", path, *path ? "." : "", n->keys[i]);
            if (find(doc, as_documented(p)) < 0) {
                bad++;
                printf("    %s:%d: key `%s` is used but has no row in %s\n", file, n->key_lines[i], p, DOC);
            }
        } else snprintf(p, sizeof p, "%s[]", path);
        bad += undocumented(n->items[i], p, doc, file);
    }
    return bad;
}

/* every .yaml file of dir: its keys are documented in the WHICH section */
static int folder_documented(const char *dir, const char *which)
{
    static key_set doc;
    DIR *dp = opendir(dir);
    struct dirent *e;
    int bad = 0, files = 0;
    CHECK(doc_keys(which, &doc) == 0);
    CHECK(dp != NULL);
    while (dp && (e = readdir(dp))) {
        size_t l = strlen(e->d_name);
        char path[512], err[OLE_ERRLEN];
        if (l < 6 || strcmp(e->d_name + l - 5, ".yaml")) continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        ole_ynode *root = ole_yaml_load(path, err, sizeof err);
        CHECK(root != NULL);
        bad += undocumented(root, "", &doc, path);
        ole_yaml_free(root);
        files++;
    }
    if (dp) closedir(dp);
    NOTE("%s: %d files, %d undocumented keys", dir, files, bad);
    CHECK(files > 0);
    return bad;
}

TEST(docs_shipped_files_use_documented_keys)
{
    CHECK(folder_documented("models", "model") == 0);
    CHECK(folder_documented("models/route", "model") == 0);   /* a route's section files */
    CHECK(folder_documented("validation/en50318", "case") == 0);
}
