/* test_route_output.c: what a route run writes (src/output/route_output.c), on a route and results built by
 * hand: four tension sections of 250 m (50 m spans) overlapping by one span, two pantographs 25 m
 * apart, a force 100 + 30 sin(2 pi x / 50 m) sampled every 1/16 m over whole periods (the FFT filter
 * then returns it to rounding).  Per-section and per-span statistics against the closed-form sums of
 * the sampled sine; overlap figures on a linear handover (double contact from +10 to +40 m into each
 * overlap); summary.json parsed and checked against docs/summary.schema.json; every CSV column and
 * JSON key documented in docs/commands.md; the plots whole; the section writer on a real small run.
 * OLESIM_TEST_KEEP=1 keeps the output folders (their names printed) to look at. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "test.h"
#include "fixtures.h"
#include "output/line_output.h"
#include "output/route_output.h"
#include "post/wear.h"

#define H 0.0625          /* m between samples: 62.5 m/s at 1 kHz */
#define NS 9600           /* samples: 600 m of travel, 12 periods of the 50 m sine */
#define SPAN 50.0
#define OFF1 25.0         /* the second pantograph's offset */
#define F0 100.0
#define FA 30.0

static double force_at(double x) { return F0 + FA * sin(2 * OLE_PI * x / SPAN); }

/* sum of sin(j t) and of sin^2(j t) over j = a..b (Lagrange's identities) */
static void sine_sums(long a, long b, double t, double *s1, double *s2)
{
    *s1 = (cos((a - 0.5) * t) - cos((b + 0.5) * t)) / (2 * sin(0.5 * t));
    double c2 = (sin((2 * b + 1) * t) - sin((2 * a - 1) * t)) / (2 * sin(t));   /* sum of cos(2 j t) */
    *s2 = 0.5 * (double)(b - a + 1) - 0.5 * c2;
}

/* closed form of mean and population sigma of pantograph p's sampled force over [x0, x1] */
static void closed_form(int p, double x0, double x1, double *mean, double *sd, long *n)
{
    double off = p ? OFF1 : 0.0, xmax = (NS - 1) * H - off;
    long a = (long)ceil(x0 / H - 1e-9), b = (long)floor(fmin(x1, xmax) / H + 1e-9);
    double s1, s2, t = 2 * OLE_PI * H / SPAN;
    if (a < (long)ceil(-off / H)) a = (long)ceil(-off / H);
    *n = b - a + 1;
    sine_sums(a, b, t, &s1, &s2);
    double m1 = s1 / (double)*n;
    *mean = F0 + FA * m1;
    *sd = FA * sqrt(s2 / (double)*n - m1 * m1);
}

typedef struct { ole_route rt; ole_route_results r; ole_route_writer w; } fixture;

/* the wires over chainage x: (lower index, upper index, share of the upper) */
static void wires_at(const ole_route *rt, double x, int *j0, int *j1, double *share)
{
    int i = 0;
    while (i + 1 < rt->n_sec && x >= rt->sec[i + 1].x0_m) i++;
    *j0 = i; *j1 = -1; *share = 0;
    if (i > 0 && x <= rt->sec[i - 1].x0_m + rt->sec[i - 1].length_m) {
        double u = x - rt->sec[i].x0_m;   /* linear handover from +10 to +40 m */
        *j0 = i - 1; *j1 = i;
        *share = u <= 10 ? 0 : u >= 40 ? 1 : (u - 10) / 30;
    }
}

static void sec_results(fixture *fx, int i)
{
    ole_route_sec_result *q = &fx->r.sec[i];
    const ole_route_section *s = &fx->rt.sec[i];
    q->n_masts = (int)(s->length_m / SPAN + 0.5) + 1;
    q->mast_x_m = malloc(sizeof *q->mast_x_m * (size_t)q->n_masts);
    q->uplift_max_m = malloc(sizeof *q->uplift_max_m * (size_t)q->n_masts);
    for (int j = 0; j < q->n_masts; j++) { q->mast_x_m[j] = s->x0_m + SPAN * j; q->uplift_max_m[j] = 0.01 * (i + 1) + 0.001 * j; }
    q->t_on_s = i < 3 ? fmax(0, (s->x0_m - 100) / 62.5) : NAN;
    q->t_off_s = i < 3 ? fmin((NS - 1) * H / 62.5, (s->x0_m + s->length_m + OFF1) / 62.5) : NAN;
    q->compile_s = 0.1;
    q->bytes = 1e6 * (i + 1);
    q->ev_count[OLE_EV_DROPPER_SLACK] = i;
    for (int p = 0; p < 2; p++) q->contact_s[p] = i < 3 ? 4.0 : 0.0;
    fx->w.sec[i].done = i < 3;
    fx->w.sec[i].unknowns = 1000 + i;
    fx->w.sec[i].dropper_force_max_N = 200 + i;
    fx->w.sec[i].dropper_force_range_max_N = 150 + i;
    fx->w.sec[i].cw_stress_range_max_MPa = NAN;
    fx->w.sec[i].damage_max = NAN;
    fx->w.sec[i].wear_index_max = 5 + i;
    fx->w.sec[i].wear_index_max_x_m = s->x0_m + 0.25;
}

static void samples(fixture *fx)
{
    ole_route_results *r = &fx->r;
    size_t ns = NS;
    r->t_s = malloc(sizeof *r->t_s * ns);
    r->x_m = malloc(sizeof *r->x_m * ns * 2);
    r->force_N = malloc(sizeof *r->force_N * ns * 2);
    r->head_m = malloc(sizeof *r->head_m * ns * 2);
    r->wire_sec = malloc(sizeof *r->wire_sec * ns * 4);
    r->wire_force_N = malloc(sizeof *r->wire_force_N * ns * 4);
    for (size_t k = 0; k < ns; k++) {
        r->t_s[k] = (double)k / 1000.0;
        for (int p = 0; p < 2; p++) {
            size_t i = (size_t)p * ns + k;
            double x = (double)k * H - (p ? OFF1 : 0.0), sh, F = force_at(x);
            int j0, j1;
            r->x_m[i] = x;
            r->force_N[i] = F;
            r->head_m[i] = 5.3 + 0.01 * sin(2 * OLE_PI * x / SPAN);
            wires_at(&fx->rt, x, &j0, &j1, &sh);
            r->wire_sec[2 * i] = j0; r->wire_sec[2 * i + 1] = j1;
            r->wire_force_N[2 * i] = j1 < 0 ? F : F * (1 - sh);
            r->wire_force_N[2 * i + 1] = j1 < 0 ? 0.0 : F * sh;
        }
    }
    r->events = calloc(2, sizeof *r->events);
    r->events[0] = (ole_route_event){ 1.0, 62.5, OLE_EV_DROPPER_SLACK, 3, 0 };
    r->events[1] = (ole_route_event){ 1.1, 68.75, OLE_EV_DROPPER_TAUT, 3, 0 };
    r->n_events = r->cap_events = 2;
    r->ev_count[OLE_EV_DROPPER_SLACK] = r->ev_count[OLE_EV_DROPPER_TAUT] = 1;
}

static void fixture_make(fixture *fx)
{
    memset(fx, 0, sizeof *fx);
    ole_route *rt = &fx->rt;
    snprintf(rt->name, sizeof rt->name, "synthetic-route");
    snprintf(rt->path, sizeof rt->path, "tests/synthetic-route.yaml");
    rt->n_sec = 4;
    rt->sec = calloc(4, sizeof *rt->sec);
    for (int i = 0; i < 4; i++) {
        ole_route_section *s = &rt->sec[i];
        snprintf(s->name, sizeof s->name, i == 2 ? "S 2/odd,name" : "S%d", i);
        s->x0_m = 200.0 * i;
        s->length_m = 250;
        s->overlap_spans = i ? 1 : 0;
        s->own_m[0] = i ? s->x0_m + 25 : 0;
        s->own_m[1] = i < 3 ? s->x0_m + 225 : s->x0_m + 250;
    }
    rt->length_m = 850;
    rt->n_masts = 18;
    rt->mast_x_m = malloc(sizeof *rt->mast_x_m * 18);
    for (int i = 0; i < 18; i++) rt->mast_x_m[i] = SPAN * i;
    rt->d.n_panto = 2;
    rt->d.panto[1].offset_m = OFF1;
    rt->d.window_m[0] = 50; rt->d.window_m[1] = 550;
    rt->d.filter = OLE_FILTER_FFT;
    rt->d.cutoff_hz = 20;
    rt->d.element_max_m = 0.25;
    ole_route_results *r = &fx->r;
    r->n_panto = 2; r->n_sec = 4; r->n_samples = NS; r->sample_hz = 1000;
    r->sec = calloc(4, sizeof *r->sec);
    for (int i = 0; i < 4; i++) sec_results(fx, i);
    samples(fx);
    r->steps = NS; r->factorizations = 3; r->simulated_s = (NS - 1) / 1000.0;
    r->t_compile_s = 0.4; r->t_integration_s = 2.0; r->t_post_s = 0.1;
    r->max_active = 2; r->peak_bytes = 5e6;
    fx->w.rt = rt;
}

static void fixture_free(fixture *fx)
{
    ole_route_results_free(&fx->r);
    free(fx->rt.sec);
    free(fx->rt.mast_x_m);
}

static int fixture_post(fixture *fx)
{
    char err[OLE_ERRLEN];
    int rc = ole_route_postprocess(&fx->rt, &fx->r, err, sizeof err);
    if (rc) printf("    postprocess: %s\n", err);
    return rc;
}

TEST(route_output_section_stats_closed_form)
{
    fixture fx;
    fixture_make(&fx);
    CHECK(fixture_post(&fx) == OLE_OK);
    double worst = 0;
    for (int p = 0; p < 2; p++) {
        double mean, sd;
        long n;
        closed_form(p, 50, 550, &mean, &sd, &n);
        CHECK(fx.r.stats[p].n == (size_t)n);
        worst = fmax(worst, fmax(fabs(fx.r.stats[p].mean_N - mean), fabs(fx.r.stats[p].std_N - sd)));
        for (int i = 0; i < 3; i++) {
            const ole_force_stats *s = &fx.r.sec[i].stats[p];
            closed_form(p, fx.rt.sec[i].own_m[0], fx.rt.sec[i].own_m[1], &mean, &sd, &n);
            CHECK(s->n == (size_t)n);
            CHECK_CLOSE(s->mean_N, mean, 1e-9);
            CHECK_CLOSE(s->std_N, sd, 1e-9);
            CHECK_CLOSE(s->stat_min_N, mean - 3 * sd, 1e-9);
            CHECK_CLOSE(s->loss_pct, 0.0, 0.0);
            worst = fmax(worst, fmax(fabs(s->mean_N - mean), fabs(s->std_N - sd)));
        }
        CHECK(fx.r.sec[3].stats[p].n == 0);   /* never reached */
        CHECK(isnan(fx.r.sec[3].stats[p].mean_N));
    }
    NOTE("largest difference from the closed form over window and sections: %.3g N", worst);
    fixture_free(&fx);
}

TEST(route_output_span_stats_closed_form)
{
    fixture fx;
    fixture_make(&fx);
    CHECK(fixture_post(&fx) == OLE_OK);
    ole_span_stat *v = NULL;
    int n = 0;
    CHECK(ole_route_span_stats(&fx.rt, &fx.r, &v, &n) == OLE_OK);
    CHECK(n == 20);   /* spans [50, 100] ... [500, 550], two pantographs */
    double worst = 0;
    for (int i = 0; i < n; i++) {
        double mean, sd;
        long m;
        closed_form(v[i].panto, v[i].x0_m, v[i].x1_m, &mean, &sd, &m);
        CHECK(v[i].s.n == (size_t)m);
        CHECK_CLOSE(v[i].s.mean_N, mean, 1e-9);
        CHECK_CLOSE(v[i].s.std_N, sd, 1e-9);
        CHECK(v[i].section == ole_route_section_at(&fx.rt, 0.5 * (v[i].x0_m + v[i].x1_m)));
        worst = fmax(worst, fabs(v[i].s.std_N - sd));
    }
    CHECK(n > 0 && v[0].x0_m == 50 && v[0].section == 0 && v[n - 1].x1_m == 550 && v[n - 1].section == 2);
    CHECK(v[4].x0_m == 150 && v[4].section == 0 && v[6].x0_m == 200 && v[6].section == 1);   /* 225: own_m's boundary */
    NOTE("spans: sigma %.9f N (closed form 30 sqrt(400/801) = %.9f N), largest difference %.3g N", v[0].s.std_N,
         30 * sqrt(400.0 / 801.0), worst);
    free(v);
    fixture_free(&fx);
}

TEST(route_output_overlap_figures)
{
    fixture fx;
    fixture_make(&fx);
    CHECK(fixture_post(&fx) == OLE_OK);
    ole_route_overlap *v = NULL;
    int n = 0;
    CHECK(ole_route_overlaps(&fx.rt, &fx.r, &v, &n) == OLE_OK);
    CHECK(n == 6);   /* three overlaps, two pantographs */
    for (int i = 0; i < n; i++) {
        const ole_route_overlap *o = &v[i];
        double a = fx.rt.sec[o->sec].x0_m;
        CHECK_CLOSE(o->x0_m, a, 0); CHECK_CLOSE(o->x1_m, a + 50, 0);
        if (o->sec == 3) {   /* the travel ends at 600 m: never there */
            CHECK(o->n == 0 && isnan(o->mean_N) && isnan(o->cross_x_m) && o->double_s == 0);
            continue;
        }
        CHECK(o->n == 801);
        /* double contact in (a + 10, a + 40): 30 m at 62.5 m/s, exact to one sample */
        CHECK_CLOSE(o->double_s, 30 / 62.5, 1e-3 + 1e-12);
        CHECK_CLOSE(o->double_m, 30, H + 1e-12);
        CHECK_CLOSE(o->cross_x_m, a + 25, 1e-12);   /* the arriving wire's share reaches one half */
        CHECK_CLOSE(o->share_leaving, 0.5, 1e-12);
        CHECK_CLOSE(o->share_arriving, 0.5, 1e-12);
        CHECK_CLOSE(o->jump_max_N, FA * sin(2 * OLE_PI * H / SPAN), 1e-9);   /* the sine's steepest step */
        CHECK_CLOSE(o->jump_ref_N, FA * sin(2 * OLE_PI * H / SPAN), 1e-9);   /* the same away from the overlap */
        CHECK_CLOSE(o->max_N, F0 + FA, 1e-9);
        CHECK_CLOSE(o->min_N, F0 - FA, 1e-9);
        CHECK_CLOSE(o->mean_N, F0, 1e-9);
        if (i == 0) NOTE("overlap 1: double contact %.4f s (30 m / 62.5 m/s = 0.48 s), %.4f m; handover at %.4f m, shares %.3f / %.3f",
                         o->double_s, o->double_m, o->cross_x_m, o->share_leaving, o->share_arriving);
    }
    free(v);
    /* a 20 N spike of one sample at 230 m (the switch of wires badly done): the jump through the
     * overlap is 20 N and the sine's step on the steeper side, where it is; away from it unchanged */
    size_t k = (size_t)(230 / H);
    fx.r.force_N[k] += 20;
    CHECK(ole_route_overlaps(&fx.rt, &fx.r, &v, &n) == OLE_OK);
    double up = fabs(20 + force_at(230) - force_at(230 - H)), down = fabs(force_at(230 + H) - force_at(230) - 20);
    CHECK_CLOSE(v[0].jump_max_N, fmax(up, down), 1e-9);
    CHECK_CLOSE(v[0].jump_x_m, up > down ? 230 - H : 230, 0);
    NOTE("spike: jump through the overlap %.4f N, away from it %.4f N", v[0].jump_max_N, v[0].jump_ref_N);
    CHECK_CLOSE(v[0].jump_ref_N, FA * sin(2 * OLE_PI * H / SPAN), 1e-9);
    free(v);
    fixture_free(&fx);
}

/* ---------------------------------------------------------------- the folder */

static int write_folder(fixture *fx, const char *dir, int plots)
{
    char err[OLE_ERRLEN];
    ole_route_opts o;
    memset(&o, 0, sizeof o);
    o.o.speed_kmh = 225;
    o.o.integrator = OLE_INT_NEWMARK;
    o.o.newmark_dt_s = 1e-3;
    o.section_done = ole_route_section_writer;
    o.section_done_ctx = &fx->w;
    o.no_plots = !plots;
    int rc = ole_route_write_outputs(&fx->rt, &o, &fx->r, dir, err, sizeof err);
    if (rc) printf("    write_outputs: %s\n", err);
    return rc;
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    rewind(f);
    char *s = malloc((size_t)n + 1);
    if (s && fread(s, 1, (size_t)n, f) != (size_t)n) { free(s); s = NULL; }
    if (s) s[n] = 0;
    fclose(f);
    return s;
}

/* the route section of docs/commands.md: from its heading to the next "## " */
static char *route_doc(void)
{
    char *s = slurp("docs/commands.md");
    char *a = s ? strstr(s, "## Output folder of a route run") : NULL;
    if (!a) { free(s); return NULL; }
    char *b = strstr(a + 3, "\n## ");
    if (b) *b = 0;
    memmove(s, a, strlen(a) + 1);
    return s;
}

/* every column of FILE's header (a trailing _<digits> read as _p) is named `col` in its table row */
static void columns_documented(const char *doc, const char *dir, const char *file)
{
    char path[4200], row[64], line[8192];
    snprintf(path, sizeof path, "%s/%s", dir, file);
    snprintf(row, sizeof row, "| `%s` |", file);
    const char *r = strstr(doc, row);
    CHECK(r != NULL);
    if (!r) { printf("    no row %s in docs/commands.md's route section\n", row); return; }
    const char *e = strchr(r, '\n');
    size_t rl = e ? (size_t)(e - r) : strlen(r);
    FILE *f = fopen(path, "r");
    CHECK(f && fgets(line, sizeof line, f));
    if (f) fclose(f);
    line[strcspn(line, "\r\n")] = 0;
    for (char *c = strtok(line, ","); c; c = strtok(NULL, ",")) {
        char name[128], pat[140];
        snprintf(name, sizeof name, "%s", c);
        char *u = strrchr(name, '_');
        if (u && u[1] && strspn(u + 1, "0123456789") == strlen(u + 1)) snprintf(u, sizeof name - (size_t)(u - name), "_p");
        snprintf(pat, sizeof pat, "`%s`", name);
        int found = 0;
        for (const char *q = r; (q = strstr(q, pat)) && q < r + rl; q++) found = 1;
        if (!found) printf("    %s: column %s not in its row of docs/commands.md\n", file, name);
        CHECK(found);
    }
}

/* every "key": of the JSON is in docs/commands.md as `key`, `...key`, `.key.`, `key[` ... (tests/docs.sh's rule) */
static void keys_documented(const char *json)
{
    char *doc = slurp("docs/commands.md");
    CHECK(doc != NULL);
    for (const char *p = json; doc && (p = strchr(p, '"')); ) {
        const char *q = strchr(p + 1, '"');
        if (!q) break;
        const char *after = q + 1;
        while (*after == ' ') after++;
        if (*after == ':' && q - p - 1 < 100) {
            char key[104];
            int found = 0;
            snprintf(key, sizeof key, "%.*s", (int)(q - p - 1), p + 1);
            for (const char *d = doc; (d = strstr(d, key)); d++)
                if (d > doc && (d[-1] == '`' || d[-1] == '.') && strchr("`.[", d[strlen(key)])) { found = 1; break; }
            if (!found) printf("    summary.json key %s not documented in docs/commands.md\n", key);
            CHECK(found);
        }
        p = q + 1;
    }
    free(doc);
}

static void temp_dir(char *buf, size_t n)
{
    snprintf(buf, n, "%s/olesim-route-XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
    CHECK(mkdtemp(buf) != NULL);
}

static void remove_tree(const char *dir)
{
    char cmd[4300];
    if (getenv("OLESIM_TEST_KEEP")) { printf("    kept %s\n", dir); return; }
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    CHECK(system(cmd) == 0);
}

TEST(route_output_files_and_schema)
{
    fixture fx;
    char dir[512], cmd[9000];
    fixture_make(&fx);
    temp_dir(dir, sizeof dir);
    CHECK(fixture_post(&fx) == OLE_OK);
    CHECK(write_folder(&fx, dir, 0) == OLE_OK);
    snprintf(cmd, sizeof cmd, "%s/summary.json", dir);
    char *json = slurp(cmd);
    CHECK(json != NULL);
    if (json) {
        CHECK(strstr(json, "nan") == NULL && strstr(json, "inf") == NULL);
        keys_documented(json);
    }
    free(json);
    snprintf(cmd, sizeof cmd, "python3 scripts/json-schema-check.py docs/summary.schema.json '%s/summary.json'", dir);
    CHECK(system(cmd) == 0);
    /* the values a reader finds: the unreached section says so, the rest as computed */
    snprintf(cmd, sizeof cmd, "python3 - '%s/summary.json' <<'EOF'\n"
             "import json, sys\n"
             "s = json.load(open(sys.argv[1]))\n"
             "assert s['route'] == {'length_m': 850, 'n_sections': 4, 'max_active': 2, 'peak_bytes': 5e6}, s['route']\n"
             "sec = s['sections']\n"
             "assert len(sec) == 4 and sec[3]['reached'] is False and sec[3]['pantographs'][0]['samples'] == 0\n"
             "assert sec[3]['pantographs'][0]['mean_N'] is None and sec[3]['t_on_s'] is None and sec[3]['unknowns'] is None\n"
             "assert sec[2]['name'] == 'S 2/odd,name' and sec[0]['reached'] is True\n"
             "assert s['unknowns'] == 1001 + 1002, s['unknowns']   # sections 1 and 2 at 4.8 s\n"
             "assert s['dropper_force_max_N'] == 202 and s['wear_index_max'] == 7\n"
             "assert len(s['overlaps']) == 3 and abs(s['overlaps'][0]['pantographs'][0]['share_arriving'] - 0.5) < 1e-12\n"
             "assert s['overlaps'][2]['pantographs'][1]['samples'] == 0\n"
             "assert len(s['spans']) == 10 and len(s['worst_spans']) == 5 and s['spans'][4]['section'] == 1\n"
             "assert abs(s['pantographs'][0]['contact_range_mm'] - 20) < 1e-6, s['pantographs'][0]['contact_range_mm']\n"
             "assert abs(s['uplift_max_mm'] - 33) < 1e-9 and len(s['supports']) == 11\n"
             "EOF", dir);
    CHECK(system(cmd) == 0);
    char *doc = route_doc();
    CHECK(doc != NULL);
    const char *files[] = { "contact.csv", "sections.csv", "overlaps.csv", "spans.csv", "masts.csv", "events.csv" };
    for (int i = 0; doc && i < 6; i++) columns_documented(doc, dir, files[i]);
    free(doc);
    /* sections.csv: a row per section and pantograph, the quoted name, the unreached section's empty statistics */
    snprintf(cmd, sizeof cmd, "test $(wc -l < '%s/sections.csv') -eq 9 && grep -q '^2,\"S 2/odd,name\",0,' '%s/sections.csv' &&"
             " grep -q '^3,S3,1,600.000000,250.000000,1,625.000000,850.000000,0,,,,,,,,0,' '%s/sections.csv'", dir, dir, dir);
    CHECK(system(cmd) == 0);
    remove_tree(dir);
    fixture_free(&fx);
}

TEST(route_output_bad_results_refused)
{
    fixture fx;
    char dir[512], err[OLE_ERRLEN] = "";
    ole_route_opts o;
    memset(&o, 0, sizeof o);
    o.no_plots = 1;
    fixture_make(&fx);
    temp_dir(dir, sizeof dir);
    /* not post-processed: no filtered force */
    CHECK(ole_route_write_outputs(&fx.rt, &o, &fx.r, dir, err, sizeof err) == OLE_EINPUT);
    CHECK(strstr(err, "post-processed") != NULL);
    char path[4200];
    snprintf(path, sizeof path, "%s/summary.json", dir);
    CHECK(access(path, F_OK) != 0);
    /* a window no sample reaches */
    fx.rt.d.window_m[0] = 700; fx.rt.d.window_m[1] = 800;
    CHECK(ole_route_postprocess(&fx.rt, &fx.r, err, sizeof err) == OLE_EINPUT);
    CHECK(strstr(err, "never crosses the analysis window") != NULL);
    /* results that do not fit the route: refused, not read */
    fx.rt.d.window_m[0] = 50; fx.rt.d.window_m[1] = 550;
    fx.r.n_sec = 3;
    CHECK(ole_route_postprocess(&fx.rt, &fx.r, err, sizeof err) == OLE_EINPUT);
    CHECK(ole_route_write_outputs(&fx.rt, &o, &fx.r, dir, err, sizeof err) == OLE_EINPUT);
    fx.r.n_sec = 4;
    fx.r.n_panto = OLE_MAX_PANTO + 1;
    CHECK(ole_route_postprocess(&fx.rt, &fx.r, err, sizeof err) == OLE_EINPUT);
    fx.r.n_panto = 2;
    CHECK(ole_route_postprocess(&fx.rt, &fx.r, err, sizeof err) == OLE_OK);
    fx.r.n_panto = 0;
    CHECK(ole_route_write_outputs(&fx.rt, &o, &fx.r, dir, err, sizeof err) == OLE_EINPUT);
    fx.r.n_panto = 2;
    CHECK(access(path, F_OK) != 0);
    ole_route_results z;
    memset(&z, 0, sizeof z);
    ole_route_results_free(&z);   /* safe on zeros */
    ole_route_results_free(&z);
    remove_tree(dir);
    fixture_free(&fx);
}

/* a plot is whole: PNG ends with its IEND chunk, SVG with </svg> */
static int plot_whole(const char *dir, const char *name)
{
    char cmd[4400];
    snprintf(cmd, sizeof cmd, "test \"$(tail -c 8 '%s/%s.png' 2>/dev/null | od -An -tx1 | tr -d ' \\n')\" = 49454e44ae426082 &&"
             " tail -c 64 '%s/%s.svg' 2>/dev/null | grep -q '</svg>'", dir, name, dir, name);
    return system(cmd) == 0;
}

TEST(route_output_plots)
{
    fixture fx;
    char dir[512], cmd[4400], err[OLE_ERRLEN];
    fixture_make(&fx);
    temp_dir(dir, sizeof dir);
    CHECK(fixture_post(&fx) == OLE_OK);
    CHECK(write_folder(&fx, dir, 1) == OLE_OK);
    const char *plots[] = { "route_force", "route_sections", "route_uplift", "route_panels_1" };
    for (int i = 0; i < 4; i++) {
        int ok = plot_whole(dir, plots[i]);
        if (!ok) printf("    plot %s not whole\n", plots[i]);
        CHECK(ok);
    }
    snprintf(cmd, sizeof cmd, "%s/route_panels_2.png", dir);
    CHECK(access(cmd, F_OK) != 0);   /* four sections: one page */
    /* a failing gnuplot: exit 4 (OLE_EIO) with the script's message, no plot left half-written */
    setenv("OLESIM_GNUPLOT", "false", 1);
    CHECK(ole_route_plot(dir, err, sizeof err) == OLE_EIO);
    unsetenv("OLESIM_GNUPLOT");
    CHECK(strstr(err, "plots not written") != NULL);
    snprintf(cmd, sizeof cmd, "ls -a '%s' | grep -q 'tmp\\|plot-route.log'", dir);
    CHECK(system(cmd) != 0);
    snprintf(cmd, sizeof cmd, "%s/route_force.png", dir);
    CHECK(access(cmd, F_OK) != 0);   /* the earlier run's plots are not left beside a failed call */
    snprintf(cmd, sizeof cmd, "%s/summary.json", dir);
    CHECK(access(cmd, R_OK) == 0);   /* the data stay */
    remove_tree(dir);
    fixture_free(&fx);
}

/* ---------------------------------------------------------------- the section writer */

TEST(route_output_section_writer)
{
    ole_desc d;
    fx_reference_spans(&d, 2);
    d.start_x_m = 5;
    d.end_x_m = 35;
    d.window_m[0] = 5; d.window_m[1] = 35;
    ole_model *m = fx_compile(&d);
    ole_desc_free(&d);
    CHECK(m != NULL);
    if (!m) return;
    ole_run_opts o;
    ole_results r;
    char err[OLE_ERRLEN], dir[4096], path[4400];
    ole_run_opts_default(&m->desc, &o);
    o.integrator = OLE_INT_NEWMARK;
    CHECK(ole_simulate(m, &o, &r, err, sizeof err) == OLE_OK);
    fixture fx;
    fixture_make(&fx);
    memset(fx.w.sec, 0, sizeof fx.w.sec);
    temp_dir(dir, sizeof dir);
    snprintf(fx.w.dir, sizeof fx.w.dir, "%s", dir);
    CHECK(ole_route_section_writer(&fx.w, 2, m, &r, err, sizeof err) == OLE_OK);
    const char *files[] = { "droppers.csv", "damage.csv", "support_forces.csv", "wear.csv" };
    for (int i = 0; i < 4; i++) {
        snprintf(path, sizeof path, "%s/sections/02-S_2_odd_name/%s", dir, files[i]);
        CHECK(access(path, R_OK) == 0);
    }
    snprintf(path, sizeof path, "%s/sections/02-S_2_odd_name/cw_stress.csv", dir);
    CHECK(access(path, F_OK) != 0);   /* no fatigue.contact_wire in the model */
    /* the kept numbers are those of the record */
    const ole_route_sec_summary *s = &fx.w.sec[2];
    double mx = -INFINITY, rg = -INFINITY;
    for (int i = 0; i < r.n_live; i++) {
        double a = -INFINITY, b = INFINITY;
        for (size_t k = 0; k < r.n_samples; k++) { a = fmax(a, r.dropper_N[(size_t)i * r.n_samples + k]); b = fmin(b, r.dropper_N[(size_t)i * r.n_samples + k]); }
        mx = fmax(mx, a); rg = fmax(rg, a - b);
    }
    CHECK(s->done == 1 && s->unknowns == m->n_dof);
    CHECK_CLOSE(s->dropper_force_max_N, mx, 0);
    CHECK_CLOSE(s->dropper_force_range_max_N, rg, 0);
    CHECK(isnan(s->damage_max) && isnan(s->cw_stress_range_max_MPa));
    /* wear: sum of k F dx / H over the record, every bin, with the defaults F dx in N m */
    double total = 0;
    for (size_t k = 0; k + 1 < r.n_samples; k++)
        total += 0.5 * (r.force_N[k] + r.force_N[k + 1]) * (r.x_m[k + 1] - r.x_m[k]);
    CHECK(s->wear_index_max > 0 && s->wear_index_max <= total);
    CHECK(s->wear_index_max_x_m >= fx.rt.sec[2].x0_m + 5 && s->wear_index_max_x_m <= fx.rt.sec[2].x0_m + 35);
    NOTE("section writer: %d unknowns, dropper max %.3f N, wear max %.3f N m at %.2f m", s->unknowns,
         s->dropper_force_max_N, s->wear_index_max, s->wear_index_max_x_m);
    /* a folder that cannot be created: OLE_EIO */
    snprintf(fx.w.dir, sizeof fx.w.dir, "%.400s/sections/02-S_2_odd_name/wear.csv", dir);
    CHECK(ole_route_section_writer(&fx.w, 1, m, &r, err, sizeof err) == OLE_EIO);
    remove_tree(dir);
    fixture_free(&fx);
    ole_results_free(&r);
    ole_model_free(m);
}
