/* sweep_plan.c: the cases of a sweep: a grid of --vary values (KEY=FROM:TO:STEP or
 * KEY=v1,v2,...; the first varying slowest), the rows of a --cases CSV, or an existing sweep
 * folder read back (its cases.csv, or its case-NNNN folders). */
#include <dirent.h>
#include <unistd.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"
#include "cli/cli_files.h"
#include "cli/sweep.h"

/* ---------------------------------------------------------------- the plan */
int sw_plan_key(sw_plan *P, const char *key)
{
    for (int k = 0; k < P->n_keys; k++)
        if (!strcmp(P->keys[k], key)) {
            fprintf(stderr, "olesim: sweep: key '%s' is varied twice\n", key);
            return -1;
        }
    if (P->n_keys == SW_MAX_KEYS) { fprintf(stderr, "olesim: sweep: more than %d varied keys\n", SW_MAX_KEYS); return -1; }
    P->keys[P->n_keys++] = sw_xstrdup(key);
    return 0;
}

/* every case times every value of a new key (the new key varies fastest) */
int sw_plan_multiply(sw_plan *P, const char *key, const sw_strv *vals)
{
    int nk = P->n_keys, nc = P->n_cases;
    if ((long)nc * vals->n > SW_MAX_CASES) {
        fprintf(stderr, "olesim: sweep: %ld cases, more than %d\n", (long)nc * vals->n, SW_MAX_CASES);
        return -1;
    }
    if (sw_plan_key(P, key)) return -1;
    char **nv = sw_xrealloc(NULL, sizeof *nv * (size_t)(nc * vals->n) * (size_t)(nk + 1));
    for (int c = 0; c < nc; c++)
        for (int v = 0; v < vals->n; v++) {
            char **row = nv + (size_t)(c * vals->n + v) * (size_t)(nk + 1);
            for (int k = 0; k < nk; k++) row[k] = sw_xstrdup(P->vals[(size_t)c * nk + k]);
            row[nk] = sw_xstrdup(vals->v[v]);
        }
    for (int i = 0; i < nc * nk; i++) free(P->vals[i]);
    free(P->vals);
    P->vals = nv;
    P->n_cases = nc * vals->n;
    P->num = sw_xrealloc(P->num, sizeof *P->num * (size_t)P->n_cases);
    for (int i = 0; i < P->n_cases; i++) P->num[i] = i + 1;
    return 0;
}

int sw_parse_number(const char *s, double *v)
{
    char *e;
    *v = strtod(s, &e);
    return *s && !*e && isfinite(*v) ? 0 : -1;
}

/* KEY=FROM:TO:STEP or KEY=v1,v2,... */
int sw_parse_vary(const char *spec, char **key, sw_strv *vals)
{
    const char *eq = strchr(spec, '=');
    if (!eq || eq == spec || !eq[1]) {
        fprintf(stderr, "olesim: sweep: --vary %s: expected KEY=FROM:TO:STEP or KEY=v1,v2,...\n", spec);
        return -1;
    }
    *key = sw_xstrdup(spec);
    (*key)[eq - spec] = 0;
    const char *rhs = eq + 1;
    char a[128], b[128], c[128], extra;
    double from, to, step;
    if (strlen(rhs) < 128 && sscanf(rhs, "%127[^:]:%127[^:]:%127[^:]%c", a, b, c, &extra) == 3 &&
        !sw_parse_number(a, &from) && !sw_parse_number(b, &to) && !sw_parse_number(c, &step)) {
        if (step == 0 || (to - from) * step < 0) {
            fprintf(stderr, "olesim: sweep: --vary %s: STEP must be nonzero and lead from FROM to TO\n", spec);
            return -1;
        }
        double nd = floor((to - from) / step + 1e-9) + 1;
        if (nd > SW_MAX_CASES) { fprintf(stderr, "olesim: sweep: --vary %s: more than %d values\n", spec, SW_MAX_CASES); return -1; }
        for (int k = 0; k < (int)nd; k++) {
            char v[64];
            double x = from + k * step;
            snprintf(v, sizeof v, "%.12g", x == 0 ? 0.0 : x);
            sw_sv_push(vals, v);
        }
        return 0;
    }
    if (strchr(rhs, ':') && !strchr(rhs, ',') && !strchr(rhs, '[') && !strchr(rhs, '{')) {
        fprintf(stderr, "olesim: sweep: --vary %s: a range is FROM:TO:STEP, three numbers\n", spec);
        return -1;
    }
    sw_strv parts = { 0 };
    if (sw_csv_split(rhs, &parts)) { fprintf(stderr, "olesim: sweep: --vary %s: unbalanced quotes\n", spec); return -1; }
    for (int i = 0; i < parts.n; i++) {
        if (!parts.v[i][0]) { fprintf(stderr, "olesim: sweep: --vary %s: empty value\n", spec); sw_sv_free(&parts); return -1; }
        sw_sv_push(vals, parts.v[i]);
    }
    sw_sv_free(&parts);
    return 0;
}

/* --cases FILE.csv: a header of keys, one case per row ('#' lines and blank lines skipped) */
int sw_plan_from_csv(sw_plan *P, const char *path)
{
    char *t = sw_read_file(path, 1 << 26);
    if (!t) { fprintf(stderr, "olesim: sweep: --cases %s: cannot read: %s\n", path, strerror(errno)); return -1; }
    int line = 0, rc = 0, have_header = 0;
    char *save = NULL;
    for (char *l = strtok_r(t, "\n", &save); l && !rc; l = strtok_r(NULL, "\n", &save)) {
        line++;
        const char *q = l;
        while (*q == ' ' || *q == '\t' || *q == '\r') q++;
        if (!*q || *q == '#') continue;
        sw_strv f = { 0 };
        if (sw_csv_split(l, &f)) { fprintf(stderr, "olesim: sweep: %s:%d: bad CSV (quotes)\n", path, line); rc = -1; }
        else if (!have_header) {
            for (int k = 0; k < f.n && !rc; k++)
                if (!f.v[k][0] || strchr(f.v[k], '=')) {
                    fprintf(stderr, "olesim: sweep: %s:%d: header field %d: expected a model key, got '%s'\n", path, line, k + 1, f.v[k]);
                    rc = -1;
                } else rc = sw_plan_key(P, f.v[k]);
            have_header = 1;
        } else if (f.n != P->n_keys) {
            fprintf(stderr, "olesim: sweep: %s:%d: %d values, the header has %d keys\n", path, line, f.n, P->n_keys);
            rc = -1;
        } else if (P->n_cases == SW_MAX_CASES) {
            fprintf(stderr, "olesim: sweep: %s: more than %d cases\n", path, SW_MAX_CASES);
            rc = -1;
        } else {
            P->vals = sw_xrealloc(P->vals, sizeof *P->vals * (size_t)(P->n_cases + 1) * (size_t)P->n_keys);
            for (int k = 0; k < P->n_keys; k++) P->vals[(size_t)P->n_cases * P->n_keys + k] = sw_xstrdup(f.v[k]);
            P->n_cases++;
        }
        sw_sv_free(&f);
    }
    free(t);
    if (!rc && (!have_header || !P->n_cases)) {
        fprintf(stderr, "olesim: sweep: --cases %s: needs a header line of keys and at least one case row\n", path);
        rc = -1;
    }
    P->num = sw_xrealloc(P->num, sizeof *P->num * (size_t)(P->n_cases ? P->n_cases : 1));
    for (int i = 0; i < P->n_cases; i++) P->num[i] = i + 1;
    return rc;
}

const char *sw_pval(const sw_plan *P, int c, int k) { return P->vals[(size_t)c * P->n_keys + k]; }

void sw_plan_free(sw_plan *P)
{
    for (int k = 0; k < P->n_keys; k++) free(P->keys[k]);
    for (long i = 0; P->vals && i < (long)P->n_cases * P->n_keys; i++) free(P->vals[i]);
    free(P->vals);
    free(P->num);
    free(P->ideal);
    memset(P, 0, sizeof *P);
}

/* ---------------------------------------------------------------- collect */
static int cmp_int(const void *a, const void *b) { return (*(const int *)a > *(const int *)b) - (*(const int *)a < *(const int *)b); }

/* a sweep --samples' plan read back: its trailing seed keys, its ideal lines (the seeds empty) */
static int plan_samples_back(sw_plan *P)
{
    int n = 0;
    while (n < P->n_keys) {
        const char *k = P->keys[P->n_keys - 1 - n];
        size_t l = strlen(k);
        if (l < 5 || strcmp(k + l - 5, ".seed")) break;
        n++;
    }
    P->n_seed_keys = n;
    if (!n) return 0;
    P->ideal = sw_xrealloc(NULL, (size_t)(P->n_cases ? P->n_cases : 1));
    for (int c = 0; c < P->n_cases; c++) P->ideal[c] = !sw_pval(P, c, P->n_keys - n)[0];
    return 0;
}

/* the plan of an existing sweep folder: cases.csv, or else its case-NNNN folders */
int sw_plan_from_dir(sw_plan *P, const char *dir)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/cases.csv", dir);
    if (access(path, R_OK) == 0) {
        char *t = sw_read_file(path, 1 << 26), *save = NULL;
        int line = 0, rc = 0;
        for (char *l = t ? strtok_r(t, "\n", &save) : NULL; l && !rc; l = strtok_r(NULL, "\n", &save)) {
            sw_strv f = { 0 };
            if (sw_csv_split(l, &f) || f.n < 1) rc = -1;
            else if (line++ == 0) {
                if (strcmp(f.v[0], "case")) rc = -1;
                for (int k = 1; k < f.n && !rc; k++) rc = sw_plan_key(P, f.v[k]);
            } else if (f.n != P->n_keys + 1 || atoi(f.v[0]) < 1) rc = -1;
            else {
                P->vals = sw_xrealloc(P->vals, sizeof *P->vals * (size_t)(P->n_cases + 1) * (size_t)(P->n_keys ? P->n_keys : 1));
                P->num = sw_xrealloc(P->num, sizeof *P->num * (size_t)(P->n_cases + 1));
                for (int k = 0; k < P->n_keys; k++) P->vals[(size_t)P->n_cases * P->n_keys + k] = sw_xstrdup(f.v[k + 1]);
                P->num[P->n_cases++] = atoi(f.v[0]);
            }
            sw_sv_free(&f);
        }
        free(t);
        if (rc || !t) { fprintf(stderr, "olesim: sweep: %s: not a case table written by olesim sweep\n", path); return -1; }
        return plan_samples_back(P);
    }
    DIR *dp = opendir(dir);
    if (!dp) { fprintf(stderr, "olesim: sweep: --collect %s: %s\n", dir, strerror(errno)); return -1; }
    struct dirent *e;
    while ((e = readdir(dp))) {
        int num;
        char tail;
        if (sscanf(e->d_name, "case-%d%c", &num, &tail) != 1 || num < 1) continue;
        P->num = sw_xrealloc(P->num, sizeof *P->num * (size_t)(P->n_cases + 1));
        P->num[P->n_cases++] = num;
    }
    closedir(dp);
    qsort(P->num, (size_t)P->n_cases, sizeof *P->num, cmp_int);
    if (!P->n_cases) { fprintf(stderr, "olesim: sweep: --collect %s: no cases.csv and no case-NNNN folders\n", dir); return -1; }
    return 0;
}
