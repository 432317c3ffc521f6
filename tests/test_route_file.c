/* test_route_file.c: the route reader (src/input/route_file.c) against hand computation: a route
 * of three sections of unequal spans (one included, two inline) has its first masts at the
 * chainage x0_i = x0_(i-1) + L_(i-1) - (shared spans), its masts once, own_m from overlap
 * middle to overlap middle; each section is a standalone model (start 0, whole-section window)
 * and the route's window is route chainage; a file without route: is ole_desc_load's model
 * (every shipped model, field by field); every kind of bad input is named (file, line,
 * field); --set reaches an included section; a truncated route file never crashes; the
 * shipped 3-section test route has the overlap heights its header describes. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <dirent.h>
#include <sys/stat.h>
#include "test.h"
#include "fixtures.h"

/* ---------------------------------------------------------------- files */

static char dir[64];

static int mkdir_tmp(void)
{
    strcpy(dir, "/tmp/olesim_route_XXXXXX");
    return mkdtemp(dir) ? 0 : -1;
}

static void put(const char *name, const char *text)
{
    char p[128];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    FILE *f = fopen(p, "w");
    if (f) { fputs(text, f); fclose(f); }
}

static void rm_tmp(void)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    char p[400];
    while (d && (e = readdir(d)))
        if (e->d_name[0] != '.') { snprintf(p, sizeof p, "%s/%s", dir, e->d_name); unlink(p); }
    if (d) closedir(d);
    rmdir(dir);
}

/* a catenary block (indented by ind spaces) with the given span lengths, one dropper each */
static void catenary(char *buf, size_t n, int ind, const double *L, int ns)
{
    size_t k = (size_t)snprintf(buf, n, "%*scatenary:\n%*s  encumbrance_m: 1.2\n%*s  spans:\n", ind, "", ind, "", ind, "");
    for (int i = 0; i < ns && k < n; i++)
        k += (size_t)snprintf(buf + k, n - k, "%*s    - {length_m: %g, droppers_m: [%g]}\n", ind, "", L[i], L[i] / 2);
    if (k < n)
        snprintf(buf + k, n - k,
                 "%*s  contact_wire: {tension_N: 20000, mass_kg_m: 1.35, EI_Nm2: 195}\n"
                 "%*s  messenger_wire: {tension_N: 16000, mass_kg_m: 1.07, EI_Nm2: 100}\n"
                 "%*s  droppers: {stiffness_N_m: 100000}\n", ind, "", ind, "", ind, "");
}

static const char *PANTO_SIM =
    "pantographs:\n"
    "  - {masses_kg: [7.2, 15], stiffness_N_m: [4200, 50], damping_Ns_m: [10, 90], static_force_N: 120,\n"
    "     contact_stiffness_N_m: 50000}\n"
    "simulation: {speed_kmh: 250, window_m: [100, 500]}\n";

/* S1: 50 55 60 65 70 (300 m); S2 (included, overlap 2): 65 70 60 60 60 (315 m);
 * S3 (overlap 1): 60 50 50 (160 m) */
static const double L1[] = { 50, 55, 60, 65, 70 }, L2[] = { 65, 70, 60, 60, 60 }, L3[] = { 60, 50, 50 };

/* the route file: S2's line `include:` is line 2 + lines of S1's block + 2 */
static void write_route(const char *s2_overlap, const char *extra_s3)
{
    char c1[2048], c2[2048], c3[2048], inc[4096], route[8192];
    catenary(c1, sizeof c1, 4, L1, 5);
    catenary(c2, sizeof c2, 0, L2, 5);
    catenary(c3, sizeof c3, 4, L3, 3);
    snprintf(inc, sizeof inc, "name: a-standalone-model\n%s%s", c2, PANTO_SIM);   /* its other blocks are ignored */
    put("s2.yaml", inc);
    snprintf(route, sizeof route,
             "name: three\n"
             "route:\n"
             "  sections:\n"
             "  - name: first\n%s"
             "  - include: s2.yaml\n"
             "    overlap_spans: %s\n"
             "  - overlap_spans: 1\n%s%s"
             "%s", c1, s2_overlap, extra_s3, c3, PANTO_SIM);
    put("route.yaml", route);
}

static int load(const char *name, const char *const *sets, int n, ole_route *r, char *err)
{
    char p[128];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    return ole_route_load(p, sets, n, r, err, OLE_ERRLEN);
}

TEST(route_file_three_sections_chainage)
{
    ole_route r;
    char err[OLE_ERRLEN];
    if (mkdir_tmp()) { CHECK(0); return; }
    write_route("2", "");
    int rc = load("route.yaml", NULL, 0, &r, err);
    CHECK(rc == OLE_OK);
    if (rc) { printf("    %s\n", err); rm_tmp(); return; }
    /* by hand: x0 = 0, 0 + 300 - (65 + 70) = 165, 165 + 315 - 60 = 420; length 420 + 160 */
    CHECK(r.n_sec == 3 && !strcmp(r.name, "three"));
    CHECK(!strcmp(r.sec[0].name, "first") && !strcmp(r.sec[1].name, "S2") && !strcmp(r.sec[2].name, "S3"));
    CHECK_CLOSE(r.sec[0].x0_m, 0, 1e-12);
    CHECK_CLOSE(r.sec[1].x0_m, 165, 1e-12);
    CHECK_CLOSE(r.sec[2].x0_m, 420, 1e-12);
    CHECK_CLOSE(r.sec[0].length_m, 300, 1e-12);
    CHECK_CLOSE(r.sec[1].length_m, 315, 1e-12);
    CHECK_CLOSE(r.sec[2].length_m, 160, 1e-12);
    CHECK_CLOSE(r.length_m, 580, 1e-12);
    CHECK(r.sec[0].overlap_spans == 0 && r.sec[1].overlap_spans == 2 && r.sec[2].overlap_spans == 1);
    /* overlaps 165 - 300 (135 m) and 420 - 480 (60 m); own_m from middle to middle */
    CHECK_CLOSE(r.sec[0].x0_m + r.sec[0].length_m - r.sec[1].x0_m, 135, 1e-12);
    CHECK_CLOSE(r.sec[1].x0_m + r.sec[1].length_m - r.sec[2].x0_m, 60, 1e-12);
    CHECK(r.sec[0].own_m[0] == 0 && r.sec[2].own_m[1] == 580);
    CHECK_CLOSE(r.sec[0].own_m[1], 232.5, 1e-12);
    CHECK_CLOSE(r.sec[2].own_m[0], 450, 1e-12);
    CHECK(r.sec[1].own_m[0] == r.sec[0].own_m[1] && r.sec[2].own_m[0] == r.sec[1].own_m[1]);
    static const double masts[] = { 0, 50, 105, 165, 230, 300, 360, 420, 480, 530, 580 };
    CHECK(r.n_masts == 11);
    for (int i = 0; i < r.n_masts && i < 11; i++) CHECK_CLOSE(r.mast_x_m[i], masts[i], 1e-12);
    /* each section a standalone model over its own length; the route's travel in route chainage */
    for (int i = 0; i < 3; i++) {
        const ole_desc *d = &r.sec[i].d;
        CHECK(d->start_x_m == 0 && isnan(d->end_x_m) && d->window_m[0] == 0 && d->window_m[1] == r.sec[i].length_m);
        CHECK(d->n_panto == 1 && d->speed_kmh == 250 && !strcmp(d->name, "three"));
    }
    CHECK(r.sec[1].d.n_spans == 5 && r.sec[1].d.spans[0].length_m == 65 && r.sec[2].d.n_spans == 3);
    CHECK(r.d.window_m[0] == 100 && r.d.window_m[1] == 500 && r.d.n_spans == 5 && r.d.n_panto == 1);
    ole_route_free(&r);
    CHECK(r.sec == NULL && r.mast_x_m == NULL && r.d.spans == NULL);
    ole_route_free(&r);   /* twice: harmless */
    rm_tmp();
}

/* ---------------------------------------------------------------- one section */

/* a and b the same description: every field, every array element */
static int same_desc(const ole_desc *a, const ole_desc *b)
{
    ole_desc x = *a, y = *b;
    x.spans = y.spans = NULL;
    x.masses = y.masses = NULL;
    x.irreg_x_m = x.irreg_h_m = y.irreg_x_m = y.irreg_h_m = NULL;
    int same = !memcmp(&x, &y, sizeof x) && a->n_spans == b->n_spans;
    same &= !a->n_spans || !memcmp(a->spans, b->spans, sizeof *a->spans * (size_t)a->n_spans);
    same &= !a->n_masses || !memcmp(a->masses, b->masses, sizeof *a->masses * (size_t)a->n_masses);
    same &= !a->n_irreg || (!memcmp(a->irreg_x_m, b->irreg_x_m, sizeof *a->irreg_x_m * (size_t)a->n_irreg)
                            && !memcmp(a->irreg_h_m, b->irreg_h_m, sizeof *a->irreg_h_m * (size_t)a->n_irreg));
    return same;
}

TEST(route_file_one_section_is_the_model)
{
    DIR *dp = opendir("models");
    struct dirent *e;
    int files = 0;
    while (dp && (e = readdir(dp))) {
        size_t l = strlen(e->d_name);
        char path[512], err[OLE_ERRLEN];
        if (l < 6 || strcmp(e->d_name + l - 5, ".yaml") || !strncmp(e->d_name, "route", 5)) continue;
        snprintf(path, sizeof path, "models/%s", e->d_name);
        ole_desc d;
        ole_route r;
        if (ole_desc_load(path, NULL, 0, &d, err, sizeof err)) { printf("    %s\n", err); CHECK(0); continue; }
        if (ole_route_load(path, NULL, 0, &r, err, sizeof err)) { printf("    %s\n", err); CHECK(0); ole_desc_free(&d); continue; }
        int ok = r.n_sec == 1 && same_desc(&r.d, &d) && same_desc(&r.sec[0].d, &d) && r.sec[0].x0_m == 0
              && r.sec[0].length_m == ole_desc_line_length(&d) && r.length_m == r.sec[0].length_m
              && r.n_masts == d.n_spans + 1 && r.mast_x_m[d.n_spans] == r.length_m && r.sec[0].overlap_spans == 0
              && r.sec[0].own_m[0] == 0 && r.sec[0].own_m[1] == r.length_m && !strcmp(r.name, d.name);
        CHECK(ok);
        if (!ok) printf("    %s: the one-section route differs from the model\n", path);
        ole_route_free(&r);
        ole_desc_free(&d);
        files++;
    }
    if (dp) closedir(dp);
    NOTE("%d shipped models: as a one-section route, the same description field by field", files);
    CHECK(files >= 5);
    /* with overrides, too */
    const char *sets[] = { "catenary.contact_wire.tension_N=22000", "simulation.window_m=[120, 480]" };
    ole_desc d;
    ole_route r;
    char err[OLE_ERRLEN];
    CHECK(ole_desc_load("models/en50318_2002.yaml", sets, 2, &d, err, sizeof err) == OLE_OK);
    CHECK(ole_route_load("models/en50318_2002.yaml", sets, 2, &r, err, sizeof err) == OLE_OK);
    CHECK(r.n_sec == 1 && same_desc(&r.d, &d) && same_desc(&r.sec[0].d, &d) && d.contact.tension_N == 22000);
    ole_route_free(&r);
    ole_desc_free(&d);
    /* a route file is not a model: the model reader names the key */
    CHECK(ole_desc_load("models/route_3sections.yaml", NULL, 0, &d, err, sizeof err) == OLE_EINPUT);
    CHECK(strstr(err, "models/route_3sections.yaml:") == err && strstr(err, ": route: a route of tension sections"));
}

/* ---------------------------------------------------------------- bad input */

typedef struct {
    const char *s2_overlap, *extra_s3;   /* write_route's arguments */
    const char *set;                      /* one --set, or NULL */
    const char *file;                     /* the file the message names first */
    int line;                             /* its line (0: a --set message) */
    const char *field, *what;
} bad_route;

static void check_bad(const bad_route *b, int row)
{
    ole_route r;
    char err[OLE_ERRLEN] = "", want[400];
    write_route(b->s2_overlap, b->extra_s3);
    int rc = load("route.yaml", &b->set, b->set ? 1 : 0, &r, err);
    if (b->line > 0) snprintf(want, sizeof want, "%s/%s:%d: %s", dir, b->file, b->line, b->field);
    else snprintf(want, sizeof want, "%s/%s: --set: %s", dir, b->file, b->field);
    int ok = rc == OLE_EINPUT && !strncmp(err, want, strlen(want)) && strstr(err, b->what) && r.sec == NULL
          && r.mast_x_m == NULL && r.d.spans == NULL;
    CHECK(ok);
    if (!ok) printf("    row %d: rc %d \"%s\"\n      wanted \"%s\" ... \"%s\"\n", row, rc, err, want, b->what);
}

TEST(route_file_bad_inputs)
{
    /* route.yaml: line 4 "- name: first", S1's catenary lines 5-15, line 16 "- include", 17 overlap,
     * 18 "- overlap_spans: 1", then extra_s3's lines, S3's catenary; s2.yaml: catenary at line 2 */
    static const bad_route rows[] = {
        { "2", "", NULL, NULL, 0, NULL, NULL },   /* valid: row 0 checked separately */
        { "3", "", NULL, "route.yaml", 17, "route.sections[1].overlap_spans",
          "span 1 of S2 (65.0000 m" },                                            /* 60 65 70 against 65 70 60 */
        { "4", "", NULL, "route.yaml", 18, "route.sections[2].overlap_spans",   /* named at the later overlap */
          "section S2 has 5 spans, 4 shared with the previous section and 1 with the next: overlaps must not meet" },
        { "2", "    overlap_spans_x: 1\n", NULL, "route.yaml", 19, "route.sections[2].overlap_spans_x",
          "unknown key (did you mean 'overlap_spans'?)" },
        { "2", "    include: s2.yaml\n", NULL, "route.yaml", 20, "route.sections[2]",
          "include (line 19) and catenary both given" },
        { "0", "", NULL, "route.yaml", 17, "route.sections[1].overlap_spans", "must be >= 1" },
        { "1.5", "", NULL, "route.yaml", 17, "route.sections[1].overlap_spans", "whole number" },
        { "2", "    name: first\n", NULL, "route.yaml", 19, "route.sections[2].name", "'first' is the name of route.sections[0]" },
        { "2", "", "route.sections.1.include=nowhere.yaml", "route.yaml", 0, "route.sections[1].include",
          "cannot read the included file" },
        { "2", "", "route.sections.1.catenary.contact_wire.tension_N=-3", "s2.yaml", 0, "catenary.contact_wire.tension_N",
          "must be > 0" },
        { "2", "", "route.sections.0.catenary.droppers.foo=1", "route.yaml", 0, "route.sections[0].catenary.droppers.foo",
          "unknown key" },
        { "2", "", "simulation.window_m=[100, 600]", "route.yaml", 0, "simulation.window_m[1]", "<= 580" },
        { "2", "", "simulation.start_x_m=580", "route.yaml", 0, "simulation.start_x_m", "< 580" },
        { "2", "", "route.sections.0.overlap_spans=1", "route.yaml", 0, "route.sections[0].overlap_spans",
          "must be 0 (or absent) for the first section" },
        { "2", "", "route.sections=[]", "route.yaml", 0, "route.sections", "at least one tension section" },
        { "2", "", "route.sections.2.faults=[{type: missing_dropper, span: 4, dropper: 1}]", "route.yaml", 0,
          "route.sections[2].faults[0].span", "must be >= 1 and <= 3" },
        { "2", "", "catenary.encumbrance_m=1", "route.yaml", 0, "catenary", "not also at the top level" },
        { "2", "", "pantographs.0.offset_m=200", NULL, 0, NULL, NULL },   /* < 580 for the route; 200 >= S3's 160 */
    };
    if (mkdir_tmp()) { CHECK(0); return; }
    ole_route r;
    char err[OLE_ERRLEN];
    write_route("2", "");
    CHECK(load("route.yaml", NULL, 0, &r, err) == OLE_OK);
    ole_route_free(&r);
    int n = (int)(sizeof rows / sizeof rows[0]);
    for (int i = 1; i < n - 1; i++) check_bad(&rows[i], i);
    /* a pantograph offset longer than a section: that section is no standalone model */
    write_route("2", "");
    CHECK(load("route.yaml", &rows[n - 1].set, 1, &r, err) == OLE_EINPUT);
    CHECK(strstr(err, "pantographs[0].offset_m") && strstr(err, "(in tension section S3)"));
    /* the included file: a bad key names it and its line; missing; without a catenary */
    char c2[2048], inc[4096];
    write_route("2", "");
    catenary(c2, sizeof c2, 0, L2, 5);
    snprintf(inc, sizeof inc, "name: x\n%s  steady_arm: {mas_kg: 1}\n", c2);
    put("s2.yaml", inc);
    CHECK(load("route.yaml", NULL, 0, &r, err) == OLE_EINPUT);
    char want[300];
    snprintf(want, sizeof want, "%s/s2.yaml:13: catenary.steady_arm.mas_kg: unknown key", dir);
    CHECK(strstr(err, want) == err);
    if (strstr(err, want) != err) printf("    \"%s\"\n", err);
    put("s2.yaml", "name: no-catenary\nsimulation: {speed_kmh: 1}\n");
    CHECK(load("route.yaml", NULL, 0, &r, err) == OLE_EINPUT);
    snprintf(want, sizeof want, "%s/s2.yaml:1: catenary: missing required key", dir);
    CHECK(strstr(err, want) == err && strstr(err, "included from"));
    char p[128];
    snprintf(p, sizeof p, "%s/s2.yaml", dir);
    unlink(p);
    CHECK(load("route.yaml", NULL, 0, &r, err) == OLE_EINPUT);
    snprintf(want, sizeof want, "%s/route.yaml:16: route.sections[1].include: cannot read the included file", dir);
    CHECK(strstr(err, want) == err && strstr(err, "s2.yaml"));
    /* no sections at all; route with a top-level catenary */
    put("r2.yaml", "route: {}\nsimulation: {speed_kmh: 100}\n");
    CHECK(load("r2.yaml", NULL, 0, &r, err) == OLE_EINPUT && strstr(err, "r2.yaml:1: route.sections: missing required key"));
    put("r2.yaml", "route: {sections: [{name: a}]}\nsimulation: {speed_kmh: 100}\n");
    CHECK(load("r2.yaml", NULL, 0, &r, err) == OLE_EINPUT && strstr(err, "r2.yaml:1: route.sections[0]: missing its catenary"));
    CHECK(ole_route_load(NULL, NULL, 0, &r, err, sizeof err) == OLE_EINPUT && err[0] && r.sec == NULL);
    NOTE("%d bad route inputs named by file, line and field", n - 2 + 6);
    rm_tmp();
}

/* ---------------------------------------------------------------- --set */

TEST(route_file_set_reaches_sections)
{
    ole_route r;
    char err[OLE_ERRLEN];
    if (mkdir_tmp()) { CHECK(0); return; }
    write_route("2", "");
    const char *sets[] = { "route.sections.1.catenary.contact_wire.tension_N=15000",   /* the included one */
                           "route.sections[2].catenary.spans.2.length_m=40",            /* inline, bracket form */
                           "simulation.speed_kmh=200", "route.sections.0.name=lead" };
    int rc = load("route.yaml", sets, 4, &r, err);
    CHECK(rc == OLE_OK);
    if (rc) { printf("    %s\n", err); rm_tmp(); return; }
    CHECK(r.sec[1].d.contact.tension_N == 15000 && r.sec[0].d.contact.tension_N == 20000
          && r.sec[2].d.contact.tension_N == 20000);
    CHECK(r.sec[2].d.spans[2].length_m == 40 && r.sec[2].length_m == 150);
    CHECK_CLOSE(r.length_m, 570, 1e-12);
    CHECK(r.d.speed_kmh == 200 && r.sec[0].d.speed_kmh == 200 && r.sec[2].d.speed_kmh == 200);
    CHECK(!strcmp(r.sec[0].name, "lead"));
    ole_route_free(&r);
    rm_tmp();
}

/* ---------------------------------------------------------------- truncated and mutated files */
/* every prefix of the route file (cut every 37 bytes) and of the shipped test route: a clean
 * answer, never a crash (the sanitizer builds and valgrind run this too) */
static int truncations(const char *src_path, const char *name)
{
    FILE *f = fopen(src_path, "rb");
    static char text[1 << 16];
    size_t n = f ? fread(text, 1, sizeof text - 1, f) : 0;
    int tried = 0;
    if (f) fclose(f);
    for (size_t cut = 0; cut < n; cut += 37) {
        char c = text[cut], err[OLE_ERRLEN] = "";
        ole_route r;
        text[cut] = '\0';
        put(name, text);
        text[cut] = c;
        int rc = load(name, NULL, 0, &r, err);
        CHECK(rc == OLE_OK || (rc == OLE_EINPUT && err[0] && r.sec == NULL && r.d.spans == NULL));
        if (rc == OLE_OK) ole_route_free(&r);
        tried++;
    }
    return tried;
}

/* one character of a route file replaced, at every 53rd byte, by each of a few YAML-significant
 * ones: the same clean answer */
static int mutations(const char *src_path, const char *name)
{
    static const char subst[] = ":-[]{} 0\n#9,";
    FILE *f = fopen(src_path, "rb");
    static char text[1 << 16];
    size_t n = f ? fread(text, 1, sizeof text - 1, f) : 0;
    int tried = 0;
    if (f) fclose(f);
    text[n] = '\0';
    for (size_t at = 0; at < n; at += 53)
        for (size_t k = (at / 53) % 3; k < sizeof subst - 1; k += 3) {
            char c = text[at], err[OLE_ERRLEN] = "";
            ole_route r;
            text[at] = subst[k];
            put(name, text);
            text[at] = c;
            int rc = load(name, NULL, 0, &r, err);
            CHECK(rc == OLE_OK || (rc == OLE_EINPUT && err[0] && r.sec == NULL && r.d.spans == NULL));
            if (rc == OLE_OK) ole_route_free(&r);
            tried++;
        }
    return tried;
}

TEST(route_file_truncated_no_crash)
{
    if (mkdir_tmp()) { CHECK(0); return; }
    write_route("2", "");
    char p[128];
    snprintf(p, sizeof p, "%s/route.yaml", dir);
    int n = truncations(p, "cut.yaml");
    n += truncations("models/route_3sections.yaml", "cut3.yaml");
    int m = mutations(p, "mut.yaml") + mutations("models/route_3sections.yaml", "mut3.yaml");
    NOTE("%d truncated and %d mutated route files: each loads or is refused with a message", n, m);
    CHECK(n > 100 && m > 100);
    rm_tmp();
}

/* ---------------------------------------------------------------- the shipped test route */
/* models/route_3sections.yaml: in each overlap (masts A, B, C) the leaving wire at 5.3, 5.5,
 * 5.8 m, the arriving one at 5.8, 5.5, 5.3 m (its header); the static solution holds both
 * there within 1 mm, so at B the two wires are at the same height */
TEST(route_file_overlap_heights)
{
    ole_route r;
    char err[OLE_ERRLEN];
    if (ole_route_load("models/route_3sections.yaml", NULL, 0, &r, err, sizeof err)) { printf("    %s\n", err); CHECK(0); return; }
    CHECK(r.n_sec == 3 && r.n_masts == 21 && r.length_m == 1200);
    double e = 0, leave_b = 0, arrive_b = 0;
    for (int i = 0; i < 2; i++) {
        ole_desc a = r.sec[i].d, b = r.sec[i + 1].d;
        a.element_max_m = b.element_max_m = 0.5;
        ole_model *ma = fx_compile(&a), *mb = fx_compile(&b);
        CHECK(ma && mb);
        if (!ma || !mb) { ole_model_free(ma); ole_model_free(mb); break; }
        static const double leave[3] = { 5.3, 5.5, 5.8 }, arrive[3] = { 5.8, 5.5, 5.3 };
        for (int k = 0; k < 3; k++) {
            double ya = ma->y_static[2 * ma->mast_node_c[ma->n_masts - 3 + k]];
            double yb = mb->y_static[2 * mb->mast_node_c[k]];
            e = fmax(e, fmax(fabs(ya - leave[k]), fabs(yb - arrive[k])));
            if (k == 1) { leave_b = ya; arrive_b = yb; }
            /* the same mast in route chainage */
            CHECK_CLOSE(r.sec[i].x0_m + ma->mast_x_m[ma->n_masts - 3 + k], r.sec[i + 1].x0_m + mb->mast_x_m[k], 1e-9);
        }
        ole_model_free(ma);
        ole_model_free(mb);
    }
    CHECK(e < 1e-3);
    CHECK(fabs(leave_b - arrive_b) < 1e-3);
    NOTE("route_3sections overlaps: max |static contact height at A, B, C - design| = %.2e mm", e * 1e3);
    ole_route_free(&r);
}
