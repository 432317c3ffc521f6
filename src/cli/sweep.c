/* sweep.c: `olesim sweep`, a parameter study.  The cases are a grid of --vary
 * values (KEY=FROM:TO:STEP or KEY=v1,v2,...; several --vary make a grid, the
 * first varying slowest) and/or the rows of a --cases CSV (a header of keys).
 * Each case is one `olesim run MODEL --set KEY=VALUE... --out DIR/case-NNNN
 * --quiet --no-plots` process (fork + exec of /proc/self/exe), at most -j at a
 * time (default: the CPUs online); --set, --integrator, --reduction, --modes,
 * --fmax, --rtol, --atol and --speed pass through to every case, before the
 * case's own --set.  Default DIR: out/sweep-<model>.  A case folder holds the run's output plus
 *   command.sh   the case as one self-contained shell command (--list prints it)
 *   stderr.txt   what the run printed on stderr (the error of a failed case)
 *   exit_code    the run's exit status (128 + signal when killed)
 * and DIR holds cases.csv (the case table) and results.csv (one row per case:
 * case, the varied inputs, status ok / failed / pending, speed_kmh, the EN 50318
 * statistics of pantograph 0 (mean_N ... loss_pct) and uplift_max_mm, those of
 * pantograph p > 0 as p<p>_mean_N ..., the event counts of the whole run
 * (contact_loss_events, dropper_slack_events), the wear-and-fatigue headline numbers
 * (dropper_force_max_N ... contact_loss_total_s, empty where null), wall_s (summary.json's; for a
 * failed case the process's), and the error of a failed case), written
 * under a temporary name and renamed after every case, so an interrupted sweep
 * leaves a valid file.  A rerun skips the cases whose folder holds a complete
 * summary.json made by the same command (resume); --collect DIR only gathers
 * the folders into results.csv (for cases run elsewhere from --list).
 * A command-line module like main.c: it prints to the terminal. */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include "olesim.h"
#include "cli/cli_files.h"
#include "cli/sweep.h"
#include "base/wallclock.h"

#define MAX_CASES 100000
#define MAX_KEYS 64
#define MAX_JOBS 256
#define ERR_MAX 400

/* the wear-and-fatigue headline numbers of summary.json (line_output.c) */
static const char *const LINE_KEYS[] = { "dropper_force_max_N", "dropper_force_range_max_N", "cw_stress_range_max_MPa",
                                         "damage_max", "wear_index_max", "contact_loss_episodes", "contact_loss_total_s", NULL };
static const char *const STATS[] = { "mean_N", "std_N", "stat_max_N", "stat_min_N", "max_N", "min_N", "loss_pct",
                                     "contact_range_mm", "head_mean_m", "wire_uplift_max_mm", NULL };

/* ---------------------------------------------------------------- utilities */

static void *xrealloc(void *p, size_t n)
{
    void *q = realloc(p, n ? n : 1);
    if (!q) { fprintf(stderr, "olesim: sweep: out of memory\n"); exit(OLE_ENUM); }
    return q;
}

static char *xstrdup(const char *s)
{
    size_t n = strlen(s) + 1;
    return memcpy(xrealloc(NULL, n), s, n);
}

typedef struct { char **v; int n, cap; } strv;

static void sv_push(strv *s, const char *x)
{
    if (s->n + 1 >= s->cap) {
        s->cap = s->cap ? 2 * s->cap : 16;
        s->v = xrealloc(s->v, sizeof *s->v * (size_t)s->cap);
    }
    s->v[s->n++] = xstrdup(x);
    s->v[s->n] = NULL;
}

static void sv_free(strv *s)
{
    for (int i = 0; i < s->n; i++) free(s->v[i]);
    free(s->v);
    memset(s, 0, sizeof *s);
}

/* growing text buffer */
typedef struct { char *s; size_t n, cap; } buf_t;

static void b_add(buf_t *b, const char *x, size_t len)
{
    if (b->n + len + 1 > b->cap) {
        while (b->n + len + 1 > b->cap) b->cap = b->cap ? 2 * b->cap : 256;
        b->s = xrealloc(b->s, b->cap);
    }
    memcpy(b->s + b->n, x, len);
    b->n += len;
    b->s[b->n] = 0;
}
static void b_str(buf_t *b, const char *x) { b_add(b, x, strlen(x)); }

/* the whole of a file (NUL-terminated), NULL if unreadable; at most max bytes */
static char *read_file(const char *path, size_t max)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    buf_t b = { 0 };
    char tmp[4096];
    size_t k;
    b_add(&b, "", 0);
    while ((k = fread(tmp, 1, sizeof tmp, f)) > 0 && b.n < max) b_add(&b, tmp, k);
    fclose(f);
    return b.s;
}

static int write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (!f) return -1;
    fputs(text, f);
    return fclose(f);
}

/* a word for the shell: bare when it is plainly safe, else single-quoted */
static void sh_word(buf_t *b, const char *w)
{
    int plain = *w != 0;
    for (const char *p = w; *p; p++)
        if (!strchr("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./=:,+@%", *p)) plain = 0;
    if (plain) { b_str(b, w); return; }
    b_str(b, "'");
    for (const char *p = w; *p; p++) {
        if (*p == '\'') b_str(b, "'\\''");
        else b_add(b, p, 1);
    }
    b_str(b, "'");
}

/* a CSV field, quoted when it needs it */
static void csv_field(FILE *f, const char *s)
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
static int csv_split(const char *line, strv *out)
{
    buf_t b = { 0 };
    const char *p = line;
    for (;;) {
        b.n = 0;
        b_add(&b, "", 0);
        while (*p == ' ' || *p == '\t') p++;
        if (*p == '"') {
            for (p++;; p++) {
                if (!*p) { free(b.s); return -1; }
                if (*p == '"') { if (p[1] == '"') { b_add(&b, "\"", 1); p++; } else { p++; break; } }
                else b_add(&b, p, 1);
            }
            while (*p == ' ' || *p == '\t') p++;
        } else {
            const char *e = p;
            while (*e && *e != ',') e++;
            const char *t = e;
            while (t > p && (t[-1] == ' ' || t[-1] == '\t' || t[-1] == '\r')) t--;
            b_add(&b, p, (size_t)(t - p));
            p = e;
        }
        sv_push(out, b.s);
        if (*p == ',') { p++; continue; }
        if (*p && *p != '\r') { free(b.s); return -1; }
        break;
    }
    free(b.s);
    return 0;
}

/* ---------------------------------------------------------------- summary.json */
/* a flat view of a JSON document: "pantographs[0].mean_N" -> "116.3" (null -> "") */
typedef struct { strv path, val; } flat_t;
typedef struct { const char *s; size_t i; int bad, depth; flat_t *out; } jp_t;

static void jp_ws(jp_t *p) { while (p->s[p->i] && strchr(" \t\r\n", p->s[p->i])) p->i++; }

static char *jp_string(jp_t *p)
{
    buf_t b = { 0 };
    b_add(&b, "", 0);
    p->i++;
    for (;;) {
        char c = p->s[p->i];
        if (!c) { p->bad = 1; return b.s; }
        p->i++;
        if (c == '"') return b.s;
        if (c == '\\') {
            char e = p->s[p->i++];
            if (!e) { p->bad = 1; return b.s; }
            if (e == 'u') { p->i += 4; b_add(&b, "?", 1); continue; }
            const char *m = strchr("\"\"\\\\//b\bf\fn\nr\rt\t", e);
            if (!m) { p->bad = 1; return b.s; }
            b_add(&b, m + 1, 1);
            continue;
        }
        b_add(&b, &c, 1);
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
        sv_push(&p->out->path, path);
        sv_push(&p->out->val, v);
        free(v);
    } else {
        size_t j = p->i;
        while (p->s[j] && strchr("+-0123456789.eEtruefalsn", p->s[j])) j++;
        if (j == p->i) { p->bad = 1; return; }
        char v[64];
        snprintf(v, sizeof v, "%.*s", (int)(j - p->i), p->s + p->i);
        p->i = j;
        sv_push(&p->out->path, path);
        sv_push(&p->out->val, strcmp(v, "null") ? v : "");
    }
    p->depth--;
}

static int flat_parse(const char *text, flat_t *out)
{
    jp_t p = { text, 0, 0, 0, out };
    jp_value(&p, "");
    jp_ws(&p);
    return p.bad || text[p.i] ? -1 : 0;
}

static const char *flat_get(const flat_t *f, const char *path)
{
    for (int i = 0; i < f->path.n; i++)
        if (!strcmp(f->path.v[i], path)) return f->val.v[i];
    return NULL;
}

static void flat_free(flat_t *f) { sv_free(&f->path); sv_free(&f->val); }

/* a complete summary.json: parses, and names a speed and pantograph 0's mean */
static int summary_load(const char *dir, flat_t *f)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/summary.json", dir);
    char *t = read_file(path, 1 << 24);
    memset(f, 0, sizeof *f);
    if (!t) return -1;
    int rc = flat_parse(t, f);
    free(t);
    if (rc || !flat_get(f, "speed_kmh") || !flat_get(f, "pantographs[0].mean_N")) { flat_free(f); return -1; }
    return 0;
}

static int n_pantographs(const flat_t *f)
{
    int n = 0;
    char k[64];
    for (;; n++) {
        snprintf(k, sizeof k, "pantographs[%d].mean_N", n);
        if (!flat_get(f, k)) return n;
    }
}

/* ---------------------------------------------------------------- the plan */
typedef struct {
    int n_keys;
    char *keys[MAX_KEYS];
    int n_cases;
    char **vals;        /* n_cases x n_keys */
    int *num;           /* case number (folder case-NNNN) */
} plan_t;

static int plan_key(plan_t *P, const char *key)
{
    for (int k = 0; k < P->n_keys; k++)
        if (!strcmp(P->keys[k], key)) {
            fprintf(stderr, "olesim: sweep: key '%s' is varied twice\n", key);
            return -1;
        }
    if (P->n_keys == MAX_KEYS) { fprintf(stderr, "olesim: sweep: more than %d varied keys\n", MAX_KEYS); return -1; }
    P->keys[P->n_keys++] = xstrdup(key);
    return 0;
}

/* every case times every value of a new key (the new key varies fastest) */
static int plan_multiply(plan_t *P, const char *key, const strv *vals)
{
    int nk = P->n_keys, nc = P->n_cases;
    if ((long)nc * vals->n > MAX_CASES) {
        fprintf(stderr, "olesim: sweep: %ld cases, more than %d\n", (long)nc * vals->n, MAX_CASES);
        return -1;
    }
    if (plan_key(P, key)) return -1;
    char **nv = xrealloc(NULL, sizeof *nv * (size_t)(nc * vals->n) * (size_t)(nk + 1));
    for (int c = 0; c < nc; c++)
        for (int v = 0; v < vals->n; v++) {
            char **row = nv + (size_t)(c * vals->n + v) * (size_t)(nk + 1);
            for (int k = 0; k < nk; k++) row[k] = xstrdup(P->vals[(size_t)c * nk + k]);
            row[nk] = xstrdup(vals->v[v]);
        }
    for (int i = 0; i < nc * nk; i++) free(P->vals[i]);
    free(P->vals);
    P->vals = nv;
    P->n_cases = nc * vals->n;
    P->num = xrealloc(P->num, sizeof *P->num * (size_t)P->n_cases);
    for (int i = 0; i < P->n_cases; i++) P->num[i] = i + 1;
    return 0;
}

static int parse_number(const char *s, double *v)
{
    char *e;
    *v = strtod(s, &e);
    return *s && !*e && isfinite(*v) ? 0 : -1;
}

/* KEY=FROM:TO:STEP or KEY=v1,v2,... */
static int parse_vary(const char *spec, char **key, strv *vals)
{
    const char *eq = strchr(spec, '=');
    if (!eq || eq == spec || !eq[1]) {
        fprintf(stderr, "olesim: sweep: --vary %s: expected KEY=FROM:TO:STEP or KEY=v1,v2,...\n", spec);
        return -1;
    }
    *key = xstrdup(spec);
    (*key)[eq - spec] = 0;
    const char *rhs = eq + 1;
    char a[128], b[128], c[128], extra;
    double from, to, step;
    if (strlen(rhs) < 128 && sscanf(rhs, "%127[^:]:%127[^:]:%127[^:]%c", a, b, c, &extra) == 3 &&
        !parse_number(a, &from) && !parse_number(b, &to) && !parse_number(c, &step)) {
        if (step == 0 || (to - from) * step < 0) {
            fprintf(stderr, "olesim: sweep: --vary %s: STEP must be nonzero and lead from FROM to TO\n", spec);
            return -1;
        }
        double nd = floor((to - from) / step + 1e-9) + 1;
        if (nd > MAX_CASES) { fprintf(stderr, "olesim: sweep: --vary %s: more than %d values\n", spec, MAX_CASES); return -1; }
        for (int k = 0; k < (int)nd; k++) {
            char v[64];
            double x = from + k * step;
            snprintf(v, sizeof v, "%.12g", x == 0 ? 0.0 : x);
            sv_push(vals, v);
        }
        return 0;
    }
    if (strchr(rhs, ':') && !strchr(rhs, ',') && !strchr(rhs, '[') && !strchr(rhs, '{')) {
        fprintf(stderr, "olesim: sweep: --vary %s: a range is FROM:TO:STEP, three numbers\n", spec);
        return -1;
    }
    strv parts = { 0 };
    if (csv_split(rhs, &parts)) { fprintf(stderr, "olesim: sweep: --vary %s: unbalanced quotes\n", spec); return -1; }
    for (int i = 0; i < parts.n; i++) {
        if (!parts.v[i][0]) { fprintf(stderr, "olesim: sweep: --vary %s: empty value\n", spec); sv_free(&parts); return -1; }
        sv_push(vals, parts.v[i]);
    }
    sv_free(&parts);
    return 0;
}

/* --cases FILE.csv: a header of keys, one case per row ('#' lines and blank lines skipped) */
static int plan_from_csv(plan_t *P, const char *path)
{
    char *t = read_file(path, 1 << 26);
    if (!t) { fprintf(stderr, "olesim: sweep: --cases %s: cannot read: %s\n", path, strerror(errno)); return -1; }
    int line = 0, rc = 0, have_header = 0;
    char *save = NULL;
    for (char *l = strtok_r(t, "\n", &save); l && !rc; l = strtok_r(NULL, "\n", &save)) {
        line++;
        const char *q = l;
        while (*q == ' ' || *q == '\t' || *q == '\r') q++;
        if (!*q || *q == '#') continue;
        strv f = { 0 };
        if (csv_split(l, &f)) { fprintf(stderr, "olesim: sweep: %s:%d: bad CSV (quotes)\n", path, line); rc = -1; }
        else if (!have_header) {
            for (int k = 0; k < f.n && !rc; k++)
                if (!f.v[k][0] || strchr(f.v[k], '=')) {
                    fprintf(stderr, "olesim: sweep: %s:%d: header field %d: expected a model key, got '%s'\n", path, line, k + 1, f.v[k]);
                    rc = -1;
                } else rc = plan_key(P, f.v[k]);
            have_header = 1;
        } else if (f.n != P->n_keys) {
            fprintf(stderr, "olesim: sweep: %s:%d: %d values, the header has %d keys\n", path, line, f.n, P->n_keys);
            rc = -1;
        } else if (P->n_cases == MAX_CASES) {
            fprintf(stderr, "olesim: sweep: %s: more than %d cases\n", path, MAX_CASES);
            rc = -1;
        } else {
            P->vals = xrealloc(P->vals, sizeof *P->vals * (size_t)(P->n_cases + 1) * (size_t)P->n_keys);
            for (int k = 0; k < P->n_keys; k++) P->vals[(size_t)P->n_cases * P->n_keys + k] = xstrdup(f.v[k]);
            P->n_cases++;
        }
        sv_free(&f);
    }
    free(t);
    if (!rc && (!have_header || !P->n_cases)) {
        fprintf(stderr, "olesim: sweep: --cases %s: needs a header line of keys and at least one case row\n", path);
        rc = -1;
    }
    P->num = xrealloc(P->num, sizeof *P->num * (size_t)(P->n_cases ? P->n_cases : 1));
    for (int i = 0; i < P->n_cases; i++) P->num[i] = i + 1;
    return rc;
}

static const char *pval(const plan_t *P, int c, int k) { return P->vals[(size_t)c * P->n_keys + k]; }

static void plan_free(plan_t *P)
{
    for (int k = 0; k < P->n_keys; k++) free(P->keys[k]);
    for (long i = 0; P->vals && i < (long)P->n_cases * P->n_keys; i++) free(P->vals[i]);
    free(P->vals);
    free(P->num);
    memset(P, 0, sizeof *P);
}

/* ---------------------------------------------------------------- options */
typedef struct {
    const char *model, *out, *cases_csv, *collect;
    char outbuf[4096];
    strv vary;
    strv pass;          /* options passed through to run */
    int jobs, list, quiet;
    char exe[4096], cwd[4096];
} opts_t;

static int usage(const char *msg, const char *arg)
{
    fprintf(stderr, "olesim: sweep: ");
    fprintf(stderr, msg, arg);
    fprintf(stderr, "\n(olesim --help for usage)\n");
    return OLE_EINPUT;
}

static int parse_opts(int argc, char **argv, opts_t *o)
{
    static const char *const pass1[] = { "--set", "--integrator", "--reduction", "--modes", "--fmax", "--rtol",
                                         "--atol", "--speed", "--modes-cache", NULL };
    long nproc = sysconf(_SC_NPROCESSORS_ONLN);
    o->jobs = nproc > 0 ? (int)(nproc < MAX_JOBS ? nproc : MAX_JOBS) : 1;
    for (int i = 2; i < argc; i++) {
        const char *a = argv[i];
        int takes = !strcmp(a, "--vary") || !strcmp(a, "--cases") || !strcmp(a, "-j") || !strcmp(a, "--jobs") ||
                    !strcmp(a, "--out") || !strcmp(a, "--collect");
        for (int k = 0; pass1[k]; k++) takes |= !strcmp(a, pass1[k]);
        if (takes && i + 1 >= argc) return usage("%s needs a value", a);
        if (!strcmp(a, "--vary")) sv_push(&o->vary, argv[++i]);
        else if (!strcmp(a, "--cases")) o->cases_csv = argv[++i];
        else if (!strcmp(a, "--out")) o->out = argv[++i];
        else if (!strcmp(a, "--collect")) o->collect = argv[++i];
        else if (!strcmp(a, "-j") || !strcmp(a, "--jobs")) {
            double v;
            if (parse_number(argv[++i], &v) || v < 1 || v > MAX_JOBS || v != floor(v))
                return usage("-j must be a whole number from 1 to 256, got '%s'", argv[i]);
            o->jobs = (int)v;
        } else if (!strcmp(a, "--list")) o->list = 1;
        else if (!strcmp(a, "--quiet")) o->quiet = 1;
        else if (!strcmp(a, "--no-modes-cache") || !strcmp(a, "--no-static-correction")) sv_push(&o->pass, a);
        else if (!strcmp(a, "--allow-short-window")) sv_push(&o->pass, a);   /* to every case's run */
        else if (takes) { sv_push(&o->pass, a); sv_push(&o->pass, argv[++i]); }
        else if (a[0] == '-' && a[1]) return usage("unknown option '%s'", a);
        else if (!o->model) o->model = a;
        else return usage("unexpected argument '%s'", a);
    }
    if (o->collect) {
        if (o->model || o->vary.n || o->cases_csv || o->list)
            return usage("%s", "--collect DIR takes no model, --vary, --cases or --list");
        return 0;
    }
    if (!o->model) return usage("%s", "a MODEL file is needed");
    if (!o->vary.n && !o->cases_csv) return usage("%s", "nothing to vary: give --vary KEY=... or --cases FILE.csv");
    if (!o->out) {
        const char *b = strrchr(o->model, '/');
        b = b ? b + 1 : o->model;
        const char *dot = strrchr(b, '.');
        snprintf(o->outbuf, sizeof o->outbuf, "out/sweep-%.*s", dot && dot > b ? (int)(dot - b) : (int)strlen(b), b);
        o->out = o->outbuf;
    }
    ssize_t n = readlink("/proc/self/exe", o->exe, sizeof o->exe - 1);
    if (n <= 0) { fprintf(stderr, "olesim: sweep: cannot read /proc/self/exe: %s\n", strerror(errno)); return OLE_EIO; }
    o->exe[n] = 0;
    if (!getcwd(o->cwd, sizeof o->cwd)) { fprintf(stderr, "olesim: sweep: getcwd: %s\n", strerror(errno)); return OLE_EIO; }
    return 0;
}

/* ---------------------------------------------------------------- cases */
static void case_dir(const char *out, int num, char *buf, size_t n) { snprintf(buf, n, "%s/case-%04d", out, num); }

/* the run's arguments after the program name */
static void case_args(const opts_t *o, const plan_t *P, int c, strv *args)
{
    char dir[4200], kv[8192];
    case_dir(o->out, P->num[c], dir, sizeof dir);
    sv_push(args, "run");
    sv_push(args, o->model);
    for (int i = 0; i < o->pass.n; i++) sv_push(args, o->pass.v[i]);
    for (int k = 0; k < P->n_keys; k++) {
        snprintf(kv, sizeof kv, "%s=%s", P->keys[k], pval(P, c, k));
        sv_push(args, "--set");
        sv_push(args, kv);
    }
    sv_push(args, "--out");
    sv_push(args, dir);
    sv_push(args, "--quiet");
    sv_push(args, "--no-plots");
}

/* the case as one shell command: runs from the sweep's folder, records stderr and the exit status */
static char *case_command(const opts_t *o, const plan_t *P, int c)
{
    strv args = { 0 };
    buf_t b = { 0 };
    char dir[4200], f[4300];
    case_dir(o->out, P->num[c], dir, sizeof dir);
    case_args(o, P, c, &args);
    b_str(&b, "cd ");
    sh_word(&b, o->cwd);
    b_str(&b, " && mkdir -p ");
    sh_word(&b, dir);
    b_str(&b, " && { ");
    sh_word(&b, o->exe);
    for (int i = 0; i < args.n; i++) { b_str(&b, " "); sh_word(&b, args.v[i]); }
    snprintf(f, sizeof f, "%s/stderr.txt", dir);
    b_str(&b, " >/dev/null 2>");
    sh_word(&b, f);
    snprintf(f, sizeof f, "%s/exit_code", dir);
    b_str(&b, "; echo $? >");
    sh_word(&b, f);
    b_str(&b, "; }");
    sv_free(&args);
    return b.s;
}

/* ---------------------------------------------------------------- rows */
enum { ST_PENDING, ST_OK, ST_FAILED };
static const char *const status_name[] = { "pending", "ok", "failed" };

typedef struct {
    int status;
    flat_t sum;         /* ok: the summary */
    double wall_s;      /* failed: the process wall time (NAN unknown) */
    char err[ERR_MAX];
} row_t;

/* the error of a failed case: its stderr lines (without the "olesim: " prefix), or the exit status */
static void failure_text(const char *dir, int code, char *err)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/stderr.txt", dir);
    char *t = read_file(path, 1 << 16);
    buf_t b = { 0 };
    b_add(&b, "", 0);
    if (t) {
        char *save = NULL;
        for (char *l = strtok_r(t, "\n", &save); l; l = strtok_r(NULL, "\n", &save)) {
            while (*l == ' ' || *l == '\r') l++;
            if (!strncmp(l, "olesim: ", 8)) l += 8;
            size_t n = strlen(l);
            while (n && (l[n - 1] == '\r' || l[n - 1] == ' ')) n--;
            if (!n || !strncmp(l, "(olesim --help", 14)) continue;
            if (b.n) b_str(&b, " / ");
            b_add(&b, l, n);
        }
    }
    if (!b.n) {
        if (code > 128) snprintf(err, ERR_MAX, "killed by signal %d", code - 128);
        else if (code == 0) snprintf(err, ERR_MAX, "exit 0 but no complete summary.json");
        else snprintf(err, ERR_MAX, "exit code %d, nothing on stderr", code);
    } else {
        snprintf(err, ERR_MAX, "%s", b.s);
        if (code == 0) snprintf(err, ERR_MAX, "exit 0 but no complete summary.json: %s", b.s);
    }
    free(t);
    free(b.s);
}

/* read a case folder: ok (complete summary), failed (an exit code, no summary) or pending */
static void row_collect(const char *dir, row_t *r)
{
    char path[4200];
    flat_free(&r->sum);
    memset(r, 0, sizeof *r);
    r->wall_s = NAN;
    if (!summary_load(dir, &r->sum)) { r->status = ST_OK; return; }
    snprintf(path, sizeof path, "%s/exit_code", dir);
    char *t = read_file(path, 64);
    if (!t) { r->status = ST_PENDING; return; }
    int code = atoi(t);
    free(t);
    r->status = ST_FAILED;
    failure_text(dir, code, r->err);
}

/* results.csv: case, varied keys, status, statistics, wall time, error; whole or not at all */
static int write_results(const char *out, const plan_t *P, const row_t *rows)
{
    char path[4200], tmp[4300];
    int np = 1;
    for (int c = 0; c < P->n_cases; c++)
        if (rows[c].status == ST_OK && n_pantographs(&rows[c].sum) > np) np = n_pantographs(&rows[c].sum);
    snprintf(path, sizeof path, "%s/results.csv", out);
    FILE *f = ole_cli_open_tmp("sweep: ", path, tmp, sizeof tmp);
    if (!f) return OLE_EIO;
    fputs("case", f);
    for (int k = 0; k < P->n_keys; k++) { fputc(',', f); csv_field(f, P->keys[k]); }
    fputs(",status,speed_kmh", f);
    for (int p = 0; p < np; p++) {
        for (int s = 0; STATS[s]; s++) {
            if (p) fprintf(f, ",p%d_%s", p, STATS[s]); else fprintf(f, ",%s", STATS[s]);
        }
        if (!p) fputs(",uplift_max_mm", f);
    }
    fputs(",contact_loss_events,dropper_slack_events", f);
    for (int k = 0; LINE_KEYS[k]; k++) fprintf(f, ",%s", LINE_KEYS[k]);
    fputs(",wall_s,error\n", f);
    for (int c = 0; c < P->n_cases; c++) {
        const row_t *r = &rows[c];
        const flat_t *j = &r->sum;
        char key[96];
        const char *v;
        fprintf(f, "%d", P->num[c]);
        for (int k = 0; k < P->n_keys; k++) { fputc(',', f); csv_field(f, pval(P, c, k)); }
        fprintf(f, ",%s,", status_name[r->status]);
        int ok = r->status == ST_OK;
        if (ok && (v = flat_get(j, "speed_kmh"))) fputs(v, f);
        for (int p = 0; p < np; p++) {
            for (int s = 0; STATS[s]; s++) {
                snprintf(key, sizeof key, "pantographs[%d].%s", p, STATS[s]);
                fputc(',', f);
                if (ok && (v = flat_get(j, key))) fputs(v, f);
            }
            if (!p) { fputc(',', f); if (ok && (v = flat_get(j, "uplift_max_mm"))) fputs(v, f); }
        }
        fputc(',', f);
        if (ok && (v = flat_get(j, "events.contact_loss"))) fputs(v, f);
        fputc(',', f);
        if (ok && (v = flat_get(j, "events.dropper_slack"))) fputs(v, f);
        for (int k = 0; LINE_KEYS[k]; k++) {   /* empty where the run has none (null) */
            fputc(',', f);
            if (ok && (v = flat_get(j, LINE_KEYS[k])) && strcmp(v, "null")) fputs(v, f);
        }
        fputc(',', f);
        if (ok && (v = flat_get(j, "wall_s"))) fputs(v, f);
        else if (!ok && isfinite(r->wall_s)) fprintf(f, "%.3f", r->wall_s);
        fputc(',', f);
        if (r->status == ST_FAILED) csv_field(f, r->err);
        fputc('\n', f);
    }
    return ole_cli_commit_tmp("sweep: ", f, tmp, path);
}

/* cases.csv: the case table (what --collect reads back) */
static int write_cases(const char *out, const plan_t *P)
{
    char path[4200], tmp[4300];
    snprintf(path, sizeof path, "%s/cases.csv", out);
    FILE *f = ole_cli_open_tmp("sweep: ", path, tmp, sizeof tmp);
    if (!f) return OLE_EIO;
    fputs("case", f);
    for (int k = 0; k < P->n_keys; k++) { fputc(',', f); csv_field(f, P->keys[k]); }
    fputc('\n', f);
    for (int c = 0; c < P->n_cases; c++) {
        fprintf(f, "%d", P->num[c]);
        for (int k = 0; k < P->n_keys; k++) { fputc(',', f); csv_field(f, pval(P, c, k)); }
        fputc('\n', f);
    }
    return ole_cli_commit_tmp("sweep: ", f, tmp, path);
}

/* ---------------------------------------------------------------- collect */
static int cmp_int(const void *a, const void *b) { return (*(const int *)a > *(const int *)b) - (*(const int *)a < *(const int *)b); }

/* the plan of an existing sweep folder: cases.csv, or else its case-NNNN folders */
static int plan_from_dir(plan_t *P, const char *dir)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/cases.csv", dir);
    if (access(path, R_OK) == 0) {
        char *t = read_file(path, 1 << 26), *save = NULL;
        int line = 0, rc = 0;
        for (char *l = t ? strtok_r(t, "\n", &save) : NULL; l && !rc; l = strtok_r(NULL, "\n", &save)) {
            strv f = { 0 };
            if (csv_split(l, &f) || f.n < 1) rc = -1;
            else if (line++ == 0) {
                if (strcmp(f.v[0], "case")) rc = -1;
                for (int k = 1; k < f.n && !rc; k++) rc = plan_key(P, f.v[k]);
            } else if (f.n != P->n_keys + 1 || atoi(f.v[0]) < 1) rc = -1;
            else {
                P->vals = xrealloc(P->vals, sizeof *P->vals * (size_t)(P->n_cases + 1) * (size_t)(P->n_keys ? P->n_keys : 1));
                P->num = xrealloc(P->num, sizeof *P->num * (size_t)(P->n_cases + 1));
                for (int k = 0; k < P->n_keys; k++) P->vals[(size_t)P->n_cases * P->n_keys + k] = xstrdup(f.v[k + 1]);
                P->num[P->n_cases++] = atoi(f.v[0]);
            }
            sv_free(&f);
        }
        free(t);
        if (rc || !t) { fprintf(stderr, "olesim: sweep: %s: not a case table written by olesim sweep\n", path); return -1; }
        return 0;
    }
    DIR *dp = opendir(dir);
    if (!dp) { fprintf(stderr, "olesim: sweep: --collect %s: %s\n", dir, strerror(errno)); return -1; }
    struct dirent *e;
    while ((e = readdir(dp))) {
        int num;
        char tail;
        if (sscanf(e->d_name, "case-%d%c", &num, &tail) != 1 || num < 1) continue;
        P->num = xrealloc(P->num, sizeof *P->num * (size_t)(P->n_cases + 1));
        P->num[P->n_cases++] = num;
    }
    closedir(dp);
    qsort(P->num, (size_t)P->n_cases, sizeof *P->num, cmp_int);
    if (!P->n_cases) { fprintf(stderr, "olesim: sweep: --collect %s: no cases.csv and no case-NNNN folders\n", dir); return -1; }
    return 0;
}

static int counts(const row_t *rows, int n, int st)
{
    int k = 0;
    for (int i = 0; i < n; i++) k += rows[i].status == st;
    return k;
}

static int cmd_collect(const opts_t *o)
{
    plan_t P = { 0 };
    if (plan_from_dir(&P, o->collect)) { plan_free(&P); return OLE_EINPUT; }
    row_t *rows = calloc((size_t)P.n_cases, sizeof *rows);
    if (!rows) return OLE_ENUM;
    for (int c = 0; c < P.n_cases; c++) {
        char dir[4200];
        case_dir(o->collect, P.num[c], dir, sizeof dir);
        row_collect(dir, &rows[c]);
    }
    int rc = write_results(o->collect, &P, rows);
    int ok = counts(rows, P.n_cases, ST_OK), bad = counts(rows, P.n_cases, ST_FAILED);
    if (!rc && !o->quiet)
        fprintf(stderr, "sweep: collected %d cases: %d ok, %d failed, %d pending; results in %s/results.csv\n",
                P.n_cases, ok, bad, P.n_cases - ok - bad, o->collect);
    for (int c = 0; c < P.n_cases; c++) flat_free(&rows[c].sum);
    free(rows);
    plan_free(&P);
    return rc ? rc : bad ? OLE_EVALID : OLE_OK;
}

/* ---------------------------------------------------------------- running */
static volatile sig_atomic_t g_stop;
static void on_signal(int sig) { g_stop = sig; }

typedef struct { pid_t pid; int c; double t0; } job_t;

static pid_t launch(const opts_t *o, const plan_t *P, int c, char *err, size_t errlen)
{
    char dir[4200], path[4300];
    strv args = { 0 };
    case_dir(o->out, P->num[c], dir, sizeof dir);
    sv_push(&args, o->exe);
    case_args(o, P, c, &args);
    snprintf(path, sizeof path, "%s/stderr.txt", dir);
    int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0666);
    if (fd < 0) { snprintf(err, errlen, "%.300s: %s", path, strerror(errno)); sv_free(&args); return -1; }
    fflush(NULL);
    pid_t pid = fork();
    if (pid == 0) {
        int nul = open("/dev/null", O_RDWR);
        if (nul >= 0) { dup2(nul, 0); dup2(nul, 1); }
        dup2(fd, 2);
        signal(SIGINT, SIG_DFL);
        signal(SIGTERM, SIG_DFL);
        execv("/proc/self/exe", args.v);
        fprintf(stderr, "olesim: sweep: cannot run %s: %s\n", o->exe, strerror(errno));
        _exit(127);
    }
    close(fd);
    if (pid < 0) snprintf(err, errlen, "fork: %s", strerror(errno));
    sv_free(&args);
    return pid;
}

static void fmt_time(double s, char *b, size_t n)
{
    long t = (long)(s + 0.5);
    if (t >= 3600) snprintf(b, n, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
    else snprintf(b, n, "%ld:%02ld", t / 60, t % 60);
}

static void progress(int done, int total, int failed, double t0, int ran, int to_run)
{
    char el[32], left[32] = "?";
    double e = ole_now_s() - t0;
    fmt_time(e, el, sizeof el);
    if (ran > 0) fmt_time(e * (to_run - ran) / ran, left, sizeof left);
    int w = 30, bar = total ? (int)((double)done / total * w) : w;
    fprintf(stderr, "\r  sweep [%.*s%*s] %d/%d cases%s%.0d%s, %s elapsed, %s left ", bar,
            "##############################", w - bar, "", done, total, failed ? " (" : "", failed,
            failed ? " failed)" : "", el, left);
    fflush(stderr);
}

static int cmd_run_sweep(const opts_t *o, plan_t *P)
{
    char dir[4200], path[4300], err[OLE_ERRLEN];
    int rc = OLE_OK, n = P->n_cases;
    if (ole_mkdir_p(o->out)) { fprintf(stderr, "olesim: sweep: %s: cannot create: %s\n", o->out, strerror(errno)); return OLE_EIO; }
    if ((rc = write_cases(o->out, P))) return rc;
    row_t *rows = calloc((size_t)n, sizeof *rows);
    char **cmds = calloc((size_t)n, sizeof *cmds);
    int *todo = calloc((size_t)n, sizeof *todo), n_todo = 0, resumed = 0;
    if (!rows || !cmds || !todo) { fprintf(stderr, "olesim: sweep: out of memory\n"); return OLE_ENUM; }
    for (int c = 0; c < n; c++) {      /* resume: same command and a complete summary */
        case_dir(o->out, P->num[c], dir, sizeof dir);
        cmds[c] = case_command(o, P, c);
        snprintf(path, sizeof path, "%s/command.sh", dir);
        char *old = read_file(path, 1 << 20);
        int same = old && !strncmp(old, cmds[c], strlen(cmds[c])) && !strcmp(old + strlen(cmds[c]), "\n");
        free(old);
        rows[c].wall_s = NAN;
        if (same && !summary_load(dir, &rows[c].sum)) { rows[c].status = ST_OK; resumed++; continue; }
        todo[n_todo++] = c;
    }
    if (o->list) {                     /* the cases not done yet, one command a line; folders made ready */
        for (int i = 0; i < n_todo && !rc; i++) {
            int c = todo[i];
            case_dir(o->out, P->num[c], dir, sizeof dir);
            snprintf(path, sizeof path, "%s/command.sh", dir);
            buf_t b = { 0 };
            b_str(&b, cmds[c]);
            b_str(&b, "\n");
            if (ole_mkdir_p(dir) || write_file(path, b.s)) {
                fprintf(stderr, "olesim: sweep: %s: %s\n", path, strerror(errno));
                rc = OLE_EIO;
            } else printf("%s\n", cmds[c]);
            free(b.s);
        }
        if (!rc && !o->quiet)
            fprintf(stderr, "sweep: %d commands listed (%d of %d cases already done); after running them: "
                    "olesim sweep --collect %s\n", n_todo, resumed, n, o->out);
        goto done;
    }
    struct sigaction sa, old_int, old_term;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;       /* no SA_RESTART: waitpid returns on a signal */
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
    g_stop = 0;
    int tty = isatty(2) && !o->quiet, jobs = o->jobs < n_todo ? o->jobs : n_todo, running = 0, next = 0, ran = 0;
    job_t job[MAX_JOBS];
    double t0 = ole_now_s();
    if (!o->quiet && resumed) fprintf(stderr, "sweep: resuming: %d of %d cases already done\n", resumed, n);
    if ((rc = write_results(o->out, P, rows))) goto restore;
    if (tty) progress(resumed, n, 0, t0, 0, n_todo);
    int killed = 0;
    while (next < n_todo || running) {
        if (g_stop && !killed) {       /* interrupted: stop the running cases (they stay pending) */
            for (int k = 0; k < running; k++) kill(job[k].pid, SIGTERM);
            killed = 1;
        }
        while (!g_stop && running < jobs && next < n_todo) {
            int c = todo[next++];
            case_dir(o->out, P->num[c], dir, sizeof dir);
            char f1[4300], f2[4300];
            snprintf(f1, sizeof f1, "%s/summary.json", dir);
            snprintf(f2, sizeof f2, "%s/exit_code", dir);
            snprintf(path, sizeof path, "%s/command.sh", dir);
            buf_t b = { 0 };
            b_str(&b, cmds[c]);
            b_str(&b, "\n");
            int bad = ole_mkdir_p(dir) || (remove(f1) && errno != ENOENT) || (remove(f2) && errno != ENOENT) ||
                      write_file(path, b.s);
            free(b.s);
            pid_t pid = bad ? -1 : launch(o, P, c, err, sizeof err);
            if (bad) snprintf(err, sizeof err, "%.300s: %s", dir, strerror(errno));
            if (pid < 0) {
                fprintf(stderr, "%solesim: sweep: case %d: %s\n", tty ? "\n" : "", P->num[c], err);
                rc = OLE_EIO;
                g_stop = -1;
                break;
            }
            job[running++] = (job_t){ pid, c, ole_now_s() };
        }
        if (!running) break;
        int st;
        pid_t pid = waitpid(-1, &st, 0);
        if (pid < 0) {
            if (errno != EINTR) break;
            continue;
        }
        int k = 0;
        while (k < running && job[k].pid != pid) k++;
        if (k == running) continue;
        job_t J = job[k];
        job[k] = job[--running];
        if (g_stop) continue;        /* stopped by us: no exit code, the case stays pending */
        int code = WIFEXITED(st) ? WEXITSTATUS(st) : WIFSIGNALED(st) ? 128 + WTERMSIG(st) : 255;
        case_dir(o->out, P->num[J.c], dir, sizeof dir);
        snprintf(path, sizeof path, "%s/exit_code", dir);
        char cs[16];
        snprintf(cs, sizeof cs, "%d\n", code);
        if (write_file(path, cs)) fprintf(stderr, "olesim: sweep: %s: %s\n", path, strerror(errno));
        row_collect(dir, &rows[J.c]);
        if (rows[J.c].status == ST_PENDING) { rows[J.c].status = ST_FAILED; failure_text(dir, code, rows[J.c].err); }
        if (rows[J.c].status == ST_FAILED) rows[J.c].wall_s = ole_now_s() - J.t0;
        ran++;
        int wrc = write_results(o->out, P, rows);
        if (wrc) rc = wrc;
        int ok = counts(rows, n, ST_OK), bad = counts(rows, n, ST_FAILED);
        if (tty) progress(ok + bad, n, bad, t0, ran, n_todo);
        else if (!o->quiet) {
            buf_t b = { 0 };
            b_add(&b, "", 0);
            for (int q = 0; q < P->n_keys; q++) {
                b_str(&b, q ? " " : "");
                b_str(&b, P->keys[q]);
                b_str(&b, "=");
                b_str(&b, pval(P, J.c, q));
            }
            fprintf(stderr, "sweep: case %d/%d %s (%.1f s)%s%s%s%s\n", P->num[J.c], n,
                    rows[J.c].status == ST_OK ? "ok" : "FAILED", ole_now_s() - J.t0, b.n ? ": " : "", b.s,
                    rows[J.c].status == ST_OK ? "" : ": ", rows[J.c].status == ST_OK ? "" : rows[J.c].err);
            free(b.s);
        }
    }
    if (tty) fputc('\n', stderr);
    {
        int ok = counts(rows, n, ST_OK), bad = counts(rows, n, ST_FAILED);
        if (g_stop > 0) {
            fprintf(stderr, "sweep: interrupted: %d of %d cases done (%d failed); rerun the same command to resume\n",
                    ok + bad, n, bad);
            rc = 128 + (int)g_stop;
        } else if (!rc) {
            if (!o->quiet)
                fprintf(stderr, "sweep: %d cases: %d ok, %d failed, %d resumed; %.1f s; results in %s/results.csv\n", n,
                        ok, bad, resumed, ole_now_s() - t0, o->out);
            rc = bad ? OLE_EVALID : OLE_OK;
        }
    }
restore:
    sigaction(SIGINT, &old_int, NULL);
    sigaction(SIGTERM, &old_term, NULL);
done:
    for (int c = 0; c < n; c++) { flat_free(&rows[c].sum); free(cmds[c]); }
    free(rows);
    free(cmds);
    free(todo);
    return rc;
}

/* the model with the fixed overrides and the first case's must load: typos stop the sweep at once */
static int precheck(const opts_t *o, const plan_t *P)
{
    strv sets = { 0 };
    char err[OLE_ERRLEN], kv[8192];
    ole_desc d;
    for (int i = 0; i + 1 < o->pass.n; i += 2)
        if (!strcmp(o->pass.v[i], "--set")) sv_push(&sets, o->pass.v[i + 1]);
    int n_fixed = sets.n;
    for (int k = 0; k < P->n_keys; k++) {
        snprintf(kv, sizeof kv, "%s=%s", P->keys[k], pval(P, 0, k));
        sv_push(&sets, kv);
    }
    int rc = ole_desc_load(o->model, (const char *const *)sets.v, n_fixed, &d, err, sizeof err);
    if (!rc) {
        ole_desc_free(&d);
        rc = ole_desc_load(o->model, (const char *const *)sets.v, sets.n, &d, err, sizeof err);
        if (!rc) ole_desc_free(&d);
        else if (!strstr(err, "unknown key") && !strstr(err, "--set KEY=VALUE")) rc = 0;   /* a bad case: recorded */
    }
    if (rc) fprintf(stderr, "olesim: sweep: %s\n", err);
    sv_free(&sets);
    return rc ? OLE_EINPUT : OLE_OK;
}

static int build_plan(const opts_t *o, plan_t *P)
{
    if (o->cases_csv) { if (plan_from_csv(P, o->cases_csv)) return OLE_EINPUT; }
    else { P->n_cases = 1; P->num = xrealloc(NULL, sizeof *P->num); P->num[0] = 1; }
    for (int i = 0; i < o->vary.n; i++) {
        char *key = NULL;
        strv vals = { 0 };
        int bad = parse_vary(o->vary.v[i], &key, &vals) || plan_multiply(P, key, &vals);
        free(key);
        sv_free(&vals);
        if (bad) return OLE_EINPUT;
    }
    return OLE_OK;
}

int ole_cmd_sweep(int argc, char **argv)
{
    opts_t o;
    plan_t P = { 0 };
    memset(&o, 0, sizeof o);
    int rc = parse_opts(argc, argv, &o);
    if (!rc && o.collect) rc = cmd_collect(&o);
    else if (!rc && !(rc = build_plan(&o, &P)) && !(rc = precheck(&o, &P))) rc = cmd_run_sweep(&o, &P);
    plan_free(&P);
    sv_free(&o.vary);
    sv_free(&o.pass);
    return rc;
}
