/* random_keys.c: the model file's random keys: catenary.random_geometry (a PSD of the contact
 * wire's height error over a band, its seed and how it is applied, Gaussian construction errors)
 * and pantographs[].base (the base's motion: a table over time or position, or a PSD with its own
 * seed), with the PSD and base tables that may come from a CSV file (resolved beside the model
 * file).  Every failure is "FILE:LINE: FIELD: what" (input/fields.c). */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "olesim.h"
#include "input/fields.h"
#include "input/random_keys.h"

#define MAX_TABLE 1000000
#define MAX_GRID 2e8          /* points of a realized profile: far beyond a line's need */
#define SEED_MAX 9007199254740992.0   /* 2^53: every integer up to it is exact in a double */

const char *const mf_random_geometry_keys[MF_RG_NKEYS + 1] = { "seed", "psd", "wavelength_m", "apply", "dropper_length_sd_mm",
                                                "support_height_sd_mm", "dropper_position_sd_m", NULL };
const char *const mf_psd_keys[MF_PSD_NKEYS + 1] = { "A_m_rad", "omega_r_rad_m", "omega_c_rad_m", "table_file", NULL };
const char *const mf_base_keys[MF_BASE_NKEYS + 1] = { "t_s", "x_m", "z_mm", "table_file", "seed", "psd", "wavelength_m", NULL };

/* ---------------------------------------------------------------- CSV tables */
/* path relative to the model file's folder (absolute paths as they are) */
static void beside(const char *model, const char *rel, char *buf, size_t n)
{
    const char *s = strrchr(model, '/');
    if (rel[0] == '/' || !s) snprintf(buf, n, "%s", rel);
    else snprintf(buf, n, "%.*s/%s", (int)(s - model), model, rel);
}

static int split_fields(char *line, char **f, int max)
{
    int n = 0;
    for (char *p = line; *p && n < max;) {
        while (*p && strchr(" \t,;\r\n", *p)) p++;
        if (!*p) break;
        f[n++] = p;
        while (*p && !strchr(" \t,;\r\n", *p)) p++;
        if (*p) *p++ = 0;
    }
    return n;
}

/* a two-column numeric CSV (optional header, '#' comments); header names into hdr[2] when given;
 * *col0 / *col1 allocated.  The message names the model's field and the file's line. */
static int read_table(const mf_ctx *c, const ole_ynode *at, const char *field, const char *rel, char hdr[2][32],
                      double **col0, double **col1, int *n)
{
    char path[4096], line[4096];
    beside(c->file, rel, path, sizeof path);
    FILE *fp = fopen(path, "r");
    *n = 0;
    hdr[0][0] = hdr[1][0] = 0;
    if (!fp) return mf_fail(c, at, field, "cannot read %s: %s", path, strerror(errno));
    int cap = 0, ln = 0, rc = 0;
    *col0 = *col1 = NULL;
    while (!rc && fgets(line, sizeof line, fp)) {
        char *f[4], *e0, *e1;
        ln++;
        int k = split_fields(line, f, 4);
        if (!k || f[0][0] == '#') continue;
        if (k != 2) { rc = mf_fail(c, at, field, "%s:%d: expected two columns, got %d", path, ln, k); break; }
        double a = strtod(f[0], &e0), b = strtod(f[1], &e1);
        if (*e0 || *e1 || !isfinite(a) || !isfinite(b)) {
            if (*n == 0 && !hdr[0][0] && !isdigit((unsigned char)f[0][0]) && f[0][0] != '-' && f[0][0] != '.') {
                snprintf(hdr[0], 32, "%s", f[0]);
                snprintf(hdr[1], 32, "%s", f[1]);
                continue;
            }
            rc = mf_fail(c, at, field, "%s:%d: expected two numbers, got '%.30s' '%.30s'", path, ln, f[0], f[1]);
            break;
        }
        if (*n == MAX_TABLE) { rc = mf_fail(c, at, field, "%s: more than %d rows", path, MAX_TABLE); break; }
        if (*n == cap) {
            cap = cap ? 2 * cap : 256;
            double *p0 = realloc(*col0, sizeof **col0 * (size_t)cap), *p1 = p0 ? realloc(*col1, sizeof **col1 * (size_t)cap) : NULL;
            if (p0) *col0 = p0;
            if (p1) *col1 = p1;
            if (!p0 || !p1) { rc = mf_fail(c, at, field, "out of memory"); break; }
        }
        (*col0)[*n] = a;
        (*col1)[*n] = b;
        (*n)++;
    }
    fclose(fp);
    if (!rc && *n < 2) rc = mf_fail(c, at, field, "%s: needs at least two rows of numbers, got %d", path, *n);
    if (rc) { free(*col0); free(*col1); *col0 = *col1 = NULL; *n = 0; }
    return rc;
}

/* ---------------------------------------------------------------- PSD */
static int seed_of(const mf_ctx *c, const ole_ynode *m, const char *pf, int64_t *seed)
{
    double v;
    if (mf_num(c, m, pf, "seed", 0, 1.0, (mf_rng){ 0, SEED_MAX, 0, 0, NULL }, &v)) return 1;
    if (v != floor(v)) return mf_fail(c, ole_ymap_get(m, "seed"), mf_key_path(pf, "seed").s, "must be an integer, got %g", v);
    *seed = (int64_t)v;
    return 0;
}

/* the table's wavelengths (m) and PSD (m^2/(rad/m)) into Omega increasing; strictly monotonic, positive */
static int psd_table(const mf_ctx *c, const ole_ynode *tf, const char *field, ole_psd_def *p)
{
    char hdr[2][32];
    double *lam, *S;
    int n;
    if (mf_want(c, tf, field, OLE_YSCALAR, "a file name") || read_table(c, tf, field, tf->scalar, hdr, &lam, &S, &n)) return 1;
    int up = lam[1] > lam[0], rc = 0;
    for (int k = 0; k < n && !rc; k++) {
        if (!(lam[k] > 0) || !(S[k] > 0))
            rc = mf_fail(c, tf, field, "%s: row %d: wavelength and PSD must be > 0, got %g m, %g", tf->scalar, k + 1, lam[k], S[k]);
        else if (k && (up ? !(lam[k] > lam[k - 1]) : !(lam[k] < lam[k - 1])))
            rc = mf_fail(c, tf, field, "%s: row %d: wavelength %g m: the wavelengths must be strictly monotonic", tf->scalar,
                         k + 1, lam[k]);
    }
    if (!rc) {
        p->table_omega_rad_m = lam;
        p->table_S = S;
        p->n_table = n;
        for (int k = 0; k < n; k++) lam[k] = 2.0 * OLE_PI / lam[k];
        if (lam[0] > lam[n - 1])              /* Omega increasing */
            for (int a = 0, b = n - 1; a < b; a++, b--) {
                double t = lam[a]; lam[a] = lam[b]; lam[b] = t;
                t = S[a]; S[a] = S[b]; S[b] = t;
            }
        return 0;
    }
    free(lam);
    free(S);
    return rc;
}

/* psd: {A_m_rad, omega_r_rad_m, omega_c_rad_m} or {table_file}; wavelength_m [min, max] in
 * [lam_lo, lam_hi] (why: where the bounds come from) */
static int psd(const mf_ctx *c, const ole_ynode *m, const char *pf, double lam_lo, double lam_hi, const char *why,
               ole_psd_def *p)
{
    const ole_ynode *q, *tf;
    mf_path f = mf_key_path(pf, "psd"), fw = mf_key_path(pf, "wavelength_m");
    int nw = 0;
    if (mf_child(c, m, pf, "psd", 0, OLE_YMAP, "a mapping", &q)) return 1;
    if (!q) {
        if (ole_ymap_get(m, "wavelength_m")) return mf_fail(c, ole_ymap_get(m, "wavelength_m"), fw.s, "only with psd");
        return 0;
    }
    if (mf_check_keys(c, q, f.s, mf_psd_keys)) return 1;
    tf = ole_ymap_get(q, "table_file");
    if (tf && (ole_ymap_get(q, "A_m_rad") || ole_ymap_get(q, "omega_r_rad_m") || ole_ymap_get(q, "omega_c_rad_m")))
        return mf_fail(c, q, f.s, "table_file and the rational form (A_m_rad, omega_r_rad_m, omega_c_rad_m) both given: give one");
    if (tf) {
        if (psd_table(c, tf, mf_key_path(f.s, "table_file").s, p)) return 1;
        p->kind = OLE_PSD_TABLE;
    } else {
        if (mf_num(c, q, f.s, "A_m_rad", 1, 0.0, NONNEG, &p->A_m_rad)
            || mf_num(c, q, f.s, "omega_r_rad_m", 1, 0.0, POS, &p->omega_r_rad_m)
            || mf_num(c, q, f.s, "omega_c_rad_m", 1, 0.0, POS, &p->omega_c_rad_m))
            return 1;
        p->kind = OLE_PSD_RATIONAL;
    }
    if (mf_num_list(c, m, pf, "wavelength_m", 1, 2, 2, (mf_rng){ lam_lo, lam_hi, 0, 0, why }, p->wavelength_m, &nw)) return 1;
    const ole_ynode *wl = ole_ymap_get(m, "wavelength_m");
    if (!(p->wavelength_m[1] > p->wavelength_m[0]))
        return mf_fail(c, wl->items[1], mf_idx_path(fw.s, 1).s, "must be greater than wavelength_m[0] (%g m)", p->wavelength_m[0]);
    if (p->kind == OLE_PSD_TABLE) {
        double o0 = p->table_omega_rad_m[0], o1 = p->table_omega_rad_m[p->n_table - 1];
        double l0 = 2.0 * OLE_PI / o1, l1 = 2.0 * OLE_PI / o0;
        if (p->wavelength_m[0] < l0 * (1 - 1e-12) || p->wavelength_m[1] > l1 * (1 + 1e-12))
            return mf_fail(c, wl, fw.s, "[%g, %g] m reaches outside the PSD table's wavelengths [%g, %g] m",
                           p->wavelength_m[0], p->wavelength_m[1], l0, l1);
    }
    return 0;
}

/* ---------------------------------------------------------------- catenary.random_geometry */
int mf_random_geometry(const mf_ctx *c, const ole_ynode *root, ole_desc *d)
{
    static const char *const applies[] = { "design", "construction", NULL };
    const ole_ynode *cat = ole_ymap_get(root, "catenary"), *m;
    const char *f = "catenary.random_geometry";
    ole_rgeom_def *g = &d->random_geometry;
    char why[160];
    double L = ole_desc_line_length(d), h = d->element_max_m;
    int ap = 0;
    memset(g, 0, sizeof *g);
    if (!cat || mf_child(c, cat, "catenary", "random_geometry", 0, OLE_YMAP, "a mapping", &m)) return cat ? 1 : 0;
    if (!m) return 0;
    g->on = 1;
    snprintf(why, sizeof why, "(from twice the mesh's element length, simulation.element_max_m = %g m, the line's "
             "resolution, to the line's length, %g m)", h, L);
    if (mf_check_keys(c, m, f, mf_random_geometry_keys) || seed_of(c, m, f, &g->seed)
        || psd(c, m, f, 2.0 * h, L, why, &g->psd)
        || mf_choice(c, m, f, "apply", 0, applies, OLE_RG_DESIGN, &ap)
        || mf_num(c, m, f, "dropper_length_sd_mm", 0, 0.0, (mf_rng){ 0, 1000, 0, 0, NULL }, &g->dropper_length_sd_m)
        || mf_num(c, m, f, "support_height_sd_mm", 0, 0.0, (mf_rng){ 0, 1000, 0, 0, NULL }, &g->support_height_sd_m)
        || mf_num(c, m, f, "dropper_position_sd_m", 0, 0.0, (mf_rng){ 0, 1, 0, 0, NULL }, &g->dropper_position_sd_m))
        return 1;
    if (g->psd.kind && L / (g->psd.wavelength_m[0] / 16.0) > MAX_GRID)
        return mf_fail(c, ole_ymap_get(m, "wavelength_m"), mf_key_path(f, "wavelength_m").s,
                       "a shortest wavelength of %g m over %g m of line makes a profile of more than %.0g points",
                       g->psd.wavelength_m[0], L, MAX_GRID);
    g->psd.seed = g->seed;
    g->apply = (ole_rg_apply)ap;
    g->dropper_length_sd_m *= 1e-3;
    g->support_height_sd_m *= 1e-3;
    return 0;
}

/* ---------------------------------------------------------------- pantographs[].base */
static int base_table(const mf_ctx *c, const ole_ynode *m, const char *f, ole_base_def *b)
{
    const ole_ynode *lt = ole_ymap_get(m, "t_s"), *lx = ole_ymap_get(m, "x_m"), *lz, *tf = ole_ymap_get(m, "table_file");
    const char *key = lt ? "t_s" : "x_m";
    int ns = 0, nz = 0;
    char hdr[2][32];
    if (tf) {
        mf_path ft = mf_key_path(f, "table_file");
        if (lt || lx || ole_ymap_get(m, "z_mm"))
            return mf_fail(c, tf, ft.s, "exclusive with t_s / x_m and z_mm: give the table inline or in a file");
        if (mf_want(c, tf, ft.s, OLE_YSCALAR, "a file name") || read_table(c, tf, ft.s, tf->scalar, hdr, &b->s, &b->z_m, &b->n))
            return 1;
        if ((strcmp(hdr[0], "t_s") && strcmp(hdr[0], "x_m")) || strcmp(hdr[1], "z_mm"))
            return mf_fail(c, tf, ft.s, "%s: needs a header line 't_s,z_mm' (over time) or 'x_m,z_mm' (over position)", tf->scalar);
        b->kind = strcmp(hdr[0], "t_s") ? OLE_BASE_POSITION : OLE_BASE_TIME;
        key = hdr[0];
    } else {
        if (lt && lx) return mf_fail(c, lx, mf_key_path(f, "x_m").s, "exclusive with t_s: a table over time or over position");
        if (mf_child(c, m, f, key, 1, OLE_YSEQ, "a sequence of numbers", &lt)
            || mf_child(c, m, f, "z_mm", 1, OLE_YSEQ, "a sequence of numbers", &lz))
            return 1;
        if (lt->n < 2 || lt->n > MAX_TABLE) return mf_fail(c, lt, mf_key_path(f, key).s, "must have 2 to %d values, got %d", MAX_TABLE, lt->n);
        if (lz->n != lt->n)
            return mf_fail(c, lz, mf_key_path(f, "z_mm").s, "has %d values, %s has %d: one height per point", lz->n, key, lt->n);
        b->s = malloc(sizeof *b->s * (size_t)lt->n);
        b->z_m = malloc(sizeof *b->z_m * (size_t)lt->n);
        if (!b->s || !b->z_m) return mf_fail(c, m, f, "out of memory");
        if (mf_num_list(c, m, f, key, 1, 2, MAX_TABLE, ANY, b->s, &ns)
            || mf_num_list(c, m, f, "z_mm", 1, 2, MAX_TABLE, (mf_rng){ -1000, 1000, 0, 0, NULL }, b->z_m, &nz))
            return 1;
        b->n = ns;
        b->kind = lt == ole_ymap_get(m, "t_s") ? OLE_BASE_TIME : OLE_BASE_POSITION;
    }
    for (int k = 1; k < b->n; k++)
        if (!(b->s[k] > b->s[k - 1]))
            return mf_fail(c, tf ? tf : ole_ymap_get(m, key)->items[k], tf ? mf_key_path(f, "table_file").s : mf_idx_path(mf_key_path(f, key).s, k).s,
                           "%s %g: must be greater than the point before it (%g): strictly increasing", key, b->s[k], b->s[k - 1]);
    for (int k = 0; k < b->n; k++) {
        if (fabs(b->z_m[k]) > 1000)
            return mf_fail(c, tf, mf_key_path(f, "table_file").s, "row %d: z_mm %g beyond 1000 mm", k + 1, b->z_m[k]);
        b->z_m[k] *= 1e-3;
    }
    return 0;
}

int mf_panto_base(const mf_ctx *c, const ole_ynode *it, const char *pf, double travel_m, ole_base_def *b)
{
    const ole_ynode *m;
    mf_path f = mf_key_path(pf, "base");
    memset(b, 0, sizeof *b);
    if (mf_child(c, it, pf, "base", 0, OLE_YMAP, "a mapping", &m)) return 1;
    if (!m) return 0;
    if (mf_check_keys(c, m, f.s, mf_base_keys)) return 1;
    int tab = ole_ymap_get(m, "t_s") || ole_ymap_get(m, "x_m") || ole_ymap_get(m, "z_mm") || ole_ymap_get(m, "table_file");
    const ole_ynode *pn = ole_ymap_get(m, "psd");
    if (tab && (pn || ole_ymap_get(m, "seed") || ole_ymap_get(m, "wavelength_m")))
        return mf_fail(c, pn ? pn : m, f.s, "a table (t_s or x_m with z_mm, or table_file) and a PSD (psd, seed, "
                       "wavelength_m) both given: give one");
    if (tab) return base_table(c, m, f.s, b);
    if (!pn) return mf_fail(c, m, mf_key_path(f.s, "psd").s, "missing: give a table (t_s or x_m with z_mm, or table_file) or a psd");
    if (seed_of(c, m, f.s, &b->psd.seed) || psd(c, m, f.s, 0.0, HUGE_VAL, NULL, &b->psd)) return 1;
    if (!(b->psd.wavelength_m[0] > 0))
        return mf_fail(c, ole_ymap_get(m, "wavelength_m"), mf_idx_path(mf_key_path(f.s, "wavelength_m").s, 0).s, "must be > 0");
    if (travel_m / (b->psd.wavelength_m[0] / 16.0) > MAX_GRID)
        return mf_fail(c, ole_ymap_get(m, "wavelength_m"), mf_key_path(f.s, "wavelength_m").s,
                       "a shortest wavelength of %g m over %g m of travel makes more than %.0g points", b->psd.wavelength_m[0],
                       travel_m, MAX_GRID);
    b->kind = OLE_BASE_PSD;
    return 0;
}

void ole_psd_def_free(ole_psd_def *p)
{
    free(p->table_omega_rad_m);
    free(p->table_S);
    p->table_omega_rad_m = p->table_S = NULL;
    p->n_table = 0;
}

void ole_base_def_free(ole_base_def *b)
{
    free(b->s);
    free(b->z_m);
    b->s = b->z_m = NULL;
    b->n = 0;
    ole_psd_def_free(&b->psd);
}

static double *dup(const double *a, int n)
{
    double *b = malloc(sizeof *b * (size_t)(n > 0 ? n : 1));
    if (b && n > 0) memcpy(b, a, sizeof *b * (size_t)n);
    return b;
}

int ole_psd_def_copy(ole_psd_def *dst, const ole_psd_def *src)
{
    *dst = *src;
    dst->table_omega_rad_m = dst->table_S = NULL;
    if (!src->n_table) return OLE_OK;
    dst->table_omega_rad_m = dup(src->table_omega_rad_m, src->n_table);
    dst->table_S = dup(src->table_S, src->n_table);
    return dst->table_omega_rad_m && dst->table_S ? OLE_OK : OLE_ENUM;
}

int ole_base_def_copy(ole_base_def *dst, const ole_base_def *src)
{
    *dst = *src;
    dst->s = dst->z_m = NULL;
    int rc = ole_psd_def_copy(&dst->psd, &src->psd);
    if (src->n) {
        dst->s = dup(src->s, src->n);
        dst->z_m = dup(src->z_m, src->n);
        if (!dst->s || !dst->z_m) rc = OLE_ENUM;
    }
    return rc;
}
