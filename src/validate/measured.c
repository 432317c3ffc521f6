/* measured.c: EN 50318:2002's second stage, validation against measurements on a
 * line (sigma, uplift at supports, range of the contact point's height, each within
 * +- 20 % of the measured value by default): a measured record (CSV: position, contact force,
 * optionally contact-point height) is resampled on the model's sample positions
 * (t = x / v), filtered by the model's filter, and compared over the same window:
 * the three criteria within +- tolerance of the measured value; correlation and RMS
 * difference after the best alignment; one-sided periodogram PSDs (Hann window). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <fftw3.h>
#include "validate/measured.h"
#include "base/atomic_file.h"

const char *const ole_criterion_names[OLE_NCR] = { "std_N", "uplift_max_mm", "contact_range_mm" };
static const char *const COLS[OLE_NCOL] = { "x_m", "force_N", "height_m", "t_s" };
const char *const ole_measured_columns[OLE_NCOL + 1] = { "x_m", "force_N", "height_m", "t_s", NULL };
const char *const ole_measured_keys[] = { "file", "columns", "scale", "offset_m", "search_m", "uplift_max_mm", "uplift_file", NULL };
#define MAST_MATCH_M 0.5   /* a measured support must name a mast within this distance (m) */
#define SEARCH_DEFAULT_M 5.0

/* ---------------------------------------------------------------- case section */


static int col_index(const char *name)
{
    for (int c = 0; c < OLE_NCOL; c++) if (!strcmp(name, COLS[c])) return c;
    return -1;
}

/* columns: {x_m: NAME, ...} or scale: {x_m: FACTOR, ...} */
static int col_map(const char *path, const ole_ynode *n, const char *what, ole_measured *md, char *err, size_t errlen)
{
    char f[200];
    snprintf(f, sizeof f, "measured.%s", what);
    if (n->kind != OLE_YMAP) return ole_ybad(err, errlen, path, n, f, "must be a mapping (x_m, force_N, height_m, t_s)");
    for (int i = 0; i < n->n; i++) {
        int c = col_index(n->keys[i]);
        snprintf(f, sizeof f, "measured.%s.%s", what, n->keys[i]);
        if (c < 0) return ole_ybad(err, errlen, path, n->items[i], f, "unknown column (x_m, force_N, height_m, t_s)");
        const ole_ynode *v = n->items[i];
        if (!strcmp(what, "columns")) {
            if (v->kind != OLE_YSCALAR || !*v->scalar || strlen(v->scalar) >= sizeof md->col[c])
                return ole_ybad(err, errlen, path, v, f, "must be the column's header name");
            snprintf(md->col[c], sizeof md->col[c], "%s", v->scalar);
            md->col_given[c] = 1;
        } else if (ole_ynumber(v, &md->scale[c]) || !(md->scale[c] > 0))
            return ole_ybad(err, errlen, path, v, f, "must be a number > 0 (the factor to SI units)");
    }
    return OLE_OK;
}

static int uplifts(const char *path, const ole_ynode *n, ole_measured *md, char *err, size_t errlen)
{
    if (n->kind != OLE_YMAP || n->n > OLE_MAX_UPLIFT)
        return ole_ybad(err, errlen, path, n, "measured.uplift_max_mm", "must be a mapping support position (m): uplift (mm), at most 64");
    for (int i = 0; i < n->n; i++) {
        char f[200], *end;
        snprintf(f, sizeof f, "measured.uplift_max_mm.%s", n->keys[i]);
        double x = strtod(n->keys[i], &end);
        if (!*n->keys[i] || *end || !isfinite(x)) return ole_ybad(err, errlen, path, n->items[i], f, "the key must be a support position (m)");
        if (ole_ynumber(n->items[i], &md->uplift_mm[i])) return ole_ybad(err, errlen, path, n->items[i], f, "must be a number (mm)");
        md->uplift_x_m[i] = x;
        md->uplift_line[i] = n->key_lines ? n->key_lines[i] : n->items[i]->line;
    }
    md->n_uplift = n->n;
    return OLE_OK;
}

/* name relative to the case file's folder */
static void relative(const char *case_path, const char *name, char *out, size_t n)
{
    const char *slash = strrchr(case_path, '/');
    if (name[0] == '/' || !slash) snprintf(out, n, "%s", name);
    else snprintf(out, n, "%.*s/%s", (int)(slash - case_path), case_path, name);
}

static int section(const char *path, const ole_ynode *n, ole_measured *md, char *err, size_t errlen)
{
    const char *const *keys = ole_measured_keys;
    if (n->kind != OLE_YMAP) return ole_ybad(err, errlen, path, n, "measured", "must be a mapping (file, columns, scale, offset_m, search_m, uplift_max_mm, uplift_file)");
    for (int i = 0; i < n->n; i++) {
        int k;
        for (k = 0; keys[k] && strcmp(keys[k], n->keys[i]); k++) {}
        char f[200];
        snprintf(f, sizeof f, "measured.%s", n->keys[i]);
        if (!keys[k]) return ole_ybad(err, errlen, path, n->items[i], f, "unknown key (file, columns, scale, offset_m, search_m, uplift_max_mm, uplift_file)");
    }
    const ole_ynode *file = ole_ymap_get(n, "file"), *v;
    if (!file || file->kind != OLE_YSCALAR || !*file->scalar)
        return ole_ybad(err, errlen, path, file ? file : n, "measured.file", "required: the record (CSV), relative to this file");
    relative(path, file->scalar, md->file, sizeof md->file);
    int rc = OLE_OK;
    if ((v = ole_ymap_get(n, "uplift_file"))) {
        if (v->kind != OLE_YSCALAR || !*v->scalar)
            return ole_ybad(err, errlen, path, v, "measured.uplift_file", "must be a CSV file, relative to this file");
        relative(path, v->scalar, md->uplift_file, sizeof md->uplift_file);
    }
    if (!rc && (v = ole_ymap_get(n, "columns"))) rc = col_map(path, v, "columns", md, err, errlen);
    if (!rc && (v = ole_ymap_get(n, "scale"))) rc = col_map(path, v, "scale", md, err, errlen);
    if (!rc && (v = ole_ymap_get(n, "offset_m")) && ole_ynumber(v, &md->offset_m))
        rc = ole_ybad(err, errlen, path, v, "measured.offset_m", "must be a number (m)");
    if (!rc && (v = ole_ymap_get(n, "search_m")) && (ole_ynumber(v, &md->search_m) || md->search_m < 0 || md->search_m > 1000))
        rc = ole_ybad(err, errlen, path, v, "measured.search_m", "must be a number in [0, 1000] (m)");
    if (!rc && (v = ole_ymap_get(n, "uplift_max_mm"))) rc = uplifts(path, v, md, err, errlen);
    return rc;
}

ole_measured *ole_measured_parse(const char *case_path, const ole_ynode *meas, const ole_ynode *tol,
                                 char *err, size_t errlen)
{
    ole_measured *md = calloc(1, sizeof *md);
    if (!md) { snprintf(err, errlen, "%s: out of memory", case_path); return NULL; }
    for (int c = 0; c < OLE_NCOL; c++) { snprintf(md->col[c], sizeof md->col[c], "%s", COLS[c]); md->scale[c] = 1.0; }
    md->search_m = SEARCH_DEFAULT_M;
    md->tolerance_pct = 20.0;   /* EN 50318:2002, second stage: +- 20 % of the measured value */
    snprintf(md->case_path, sizeof md->case_path, "%s", case_path);
    int rc = section(case_path, meas, md, err, errlen);
    if (!rc && tol && (ole_ynumber(tol, &md->tolerance_pct) || !(md->tolerance_pct > 0) || md->tolerance_pct > 100))
        rc = ole_ybad(err, errlen, case_path, tol, "tolerance_pct", "must be a number in (0, 100] (%)");
    if (rc) { free(md); return NULL; }
    return md;
}

/* ---------------------------------------------------------------- record */

static char *trim(char *s)
{
    while (*s == ' ' || *s == '\t' || *s == '"') s++;
    char *e = s + strlen(s);
    while (e > s && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r' || e[-1] == '\n' || e[-1] == '"')) *--e = 0;
    return s;
}

/* split a line at commas in place; returns the number of fields (at most max) */
static int split(char *line, char **f, int max)
{
    int n = 0;
    for (char *p = line;;) {
        char *c = strchr(p, ',');
        if (c) *c = 0;
        if (n < max) f[n++] = trim(p);
        if (!c) break;
        p = c + 1;
    }
    return n;
}

static int skip_line(const char *s)
{
    while (*s == ' ' || *s == '\t' || *s == '\r' || *s == '\n') s++;
    return !*s || *s == '#';
}

#define MAX_FIELDS 1024
typedef struct { FILE *f; char *buf; size_t cap; long line; int idx[OLE_NCOL]; char *fld[MAX_FIELDS]; } reader_t;

static int header(const ole_measured *md, reader_t *rd, char *err, size_t errlen)
{
    while (getline(&rd->buf, &rd->cap, rd->f) >= 0) {
        rd->line++;
        if (skip_line(rd->buf)) continue;
        int n = split(rd->buf, rd->fld, MAX_FIELDS);
        for (int c = 0; c < OLE_NCOL; c++) {
            rd->idx[c] = -1;
            for (int i = 0; i < n; i++) if (!strcmp(rd->fld[i], md->col[c])) { rd->idx[c] = i; break; }
            if (rd->idx[c] < 0 && (c <= OLE_COL_F || md->col_given[c])) {
                snprintf(err, errlen, "%s:%ld: column %s: missing from the header (measured.columns.%s of %s)",
                         md->file, rd->line, md->col[c], COLS[c], md->case_path);
                return OLE_EINPUT;
            }
        }
        return OLE_OK;
    }
    snprintf(err, errlen, "%s:%ld: no header row (the record is empty or not a text file)", md->file, rd->line ? rd->line : 1L);
    return OLE_EINPUT;
}

static int grow(ole_record_data *rec, size_t *cap)
{
    if (rec->n < *cap) return 0;
    size_t nc = *cap ? 2 * *cap : 4096;
    double *x = realloc(rec->x_m, nc * sizeof *x);
    if (x) rec->x_m = x;
    double *f = realloc(rec->force_N, nc * sizeof *f);
    if (f) rec->force_N = f;
    double *h = realloc(rec->height_m, nc * sizeof *h);
    if (h) rec->height_m = h;
    if (!x || !f || !h) return -1;
    *cap = nc;
    return 0;
}

/* one data row: every column it needs, finite numbers */
static int row(const ole_measured *md, reader_t *rd, ole_record_data *rec, double *val, char *err, size_t errlen)
{
    int n = split(rd->buf, rd->fld, MAX_FIELDS);
    for (int c = 0; c < OLE_NCOL; c++) {
        if (rd->idx[c] < 0) { val[c] = NAN; continue; }
        if (rd->idx[c] >= n) {
            snprintf(err, errlen, "%s:%ld: column %s: missing (the row has %d fields)", md->file, rd->line, md->col[c], n);
            return OLE_EINPUT;
        }
        char *end;
        const char *s = rd->fld[rd->idx[c]];
        errno = 0;
        val[c] = strtod(s, &end);
        if (!*s || *end || errno || !isfinite(val[c])) {
            snprintf(err, errlen, "%s:%ld: column %s: not a finite number: '%.40s'", md->file, rd->line, md->col[c], s);
            return OLE_EINPUT;
        }
        val[c] = c == OLE_COL_X ? val[c] * md->scale[c] + md->offset_m : val[c] * md->scale[c];
    }
    if (rec->n > 0 && !(val[OLE_COL_X] > rec->x_m[rec->n - 1])) {
        snprintf(err, errlen, "%s:%ld: column %s: position %s (%.6f m after the previous %.6f m): positions must increase",
                 md->file, rd->line, md->col[OLE_COL_X], val[OLE_COL_X] == rec->x_m[rec->n - 1] ? "repeated" : "decreasing",
                 val[OLE_COL_X], rec->x_m[rec->n - 1]);
        return OLE_EINPUT;
    }
    return OLE_OK;
}

/* the record against the run: covers the window; sampled finely enough for the filter */
static int coverage(const ole_measured *md, const ole_desc *d, double speed_kmh, const ole_record_data *rec,
                    const long *lines, char *err, size_t errlen)
{
    if (rec->n < 2) {
        snprintf(err, errlen, "%s:%ld: column %s: %zu data row(s): a record needs at least 2, covering the analysis "
                 "window [%g, %g] m", md->file, rec->n ? lines[rec->n - 1] : 1L, md->col[OLE_COL_X], rec->n,
                 d->window_m[0], d->window_m[1]);
        return OLE_EINPUT;
    }
    if (rec->x_m[0] > d->window_m[0] || rec->x_m[rec->n - 1] < d->window_m[1]) {
        snprintf(err, errlen, "%s:%ld: column %s: the record (%.3f to %.3f m with measured.offset_m %g) does not cover "
                 "the analysis window [%g, %g] m", md->file, lines[rec->n - 1], md->col[OLE_COL_X],
                 rec->x_m[0], rec->x_m[rec->n - 1], md->offset_m, d->window_m[0], d->window_m[1]);
        return OLE_EINPUT;
    }
    double v = speed_kmh / 3.6, gap = v / (2.0 * d->cutoff_hz);   /* Nyquist of the filter's cut-off at speed v */
    for (size_t i = 1; i < rec->n; i++)
        if (rec->x_m[i] - rec->x_m[i - 1] > gap) {
            snprintf(err, errlen, "%s:%ld: column %s: sampling too coarse for the %g Hz filter at %g km/h: a gap of %.4f m "
                     "(at most v / (2 fc) = %.4f m)", md->file, lines[i], md->col[OLE_COL_X], d->cutoff_hz, speed_kmh,
                     rec->x_m[i] - rec->x_m[i - 1], gap);
            return OLE_EINPUT;
        }
    return OLE_OK;
}

static int masts(const ole_measured *md, const ole_model *m, char *err, size_t errlen)
{
    for (int u = 0; u < md->n_uplift; u++) {
        int found = 0;
        for (int i = 0; i < m->n_masts; i++) found |= fabs(m->mast_x_m[i] - md->uplift_x_m[u]) <= MAST_MATCH_M;
        if (!found) {
            snprintf(err, errlen, "%s:%d: measured.uplift_max_mm.%g: no mast of the model within %g m of %g m",
                     md->case_path, md->uplift_line[u], md->uplift_x_m[u], MAST_MATCH_M, md->uplift_x_m[u]);
            return OLE_EINPUT;
        }
    }
    return OLE_OK;
}

/* header of the uplift file: t_s (ignored) and uplift_m_<x> (m) or uplift_mm_<x> (mm) per support */
static int uplift_header(ole_measured *md, const ole_model *m, reader_t *rd, int n, int *col, double *scale,
                         char (*names)[64], char *err, size_t errlen)
{
    for (int i = 0; i < n; i++) {
        const char *h = rd->fld[i], *num = NULL;
        char *end;
        if (!strcmp(h, "t_s")) continue;
        if (!strncmp(h, "uplift_mm_", 10)) { num = h + 10; scale[md->n_uplift] = 1.0; }
        else if (!strncmp(h, "uplift_m_", 9)) { num = h + 9; scale[md->n_uplift] = 1e3; }
        double x = num ? strtod(num, &end) : NAN;
        if (!num || !*num || *end || !isfinite(x)) {
            snprintf(err, errlen, "%s:%ld: column %s: not t_s, uplift_m_<x> or uplift_mm_<x> (x: the support's position, m)",
                     md->uplift_file, rd->line, h);
            return OLE_EINPUT;
        }
        int found = 0;
        for (int k = 0; k < m->n_masts; k++) found |= fabs(m->mast_x_m[k] - x) <= MAST_MATCH_M;
        if (!found || md->n_uplift == OLE_MAX_UPLIFT) {
            snprintf(err, errlen, "%s:%ld: column %s: %s", md->uplift_file, rd->line, h,
                     found ? "more than 64 supports" : "no mast of the model within 0.5 m of this position");
            return OLE_EINPUT;
        }
        snprintf(names[md->n_uplift], 64, "%s", h);
        col[md->n_uplift] = i;
        md->uplift_x_m[md->n_uplift] = x;
        md->uplift_mm[md->n_uplift] = -INFINITY;
        md->uplift_line[md->n_uplift++] = 0;
    }
    return OLE_OK;
}

/* the uplift file: each support's largest value joins the measured uplifts */
static int uplift_file(ole_measured *md, const ole_model *m, char *err, size_t errlen)
{
    reader_t rd = { 0 };
    int col[OLE_MAX_UPLIFT], first = md->n_uplift, rc = OLE_EINPUT, rows = 0;
    double scale[OLE_MAX_UPLIFT];
    char names[OLE_MAX_UPLIFT][64];
    if (!(rd.f = fopen(md->uplift_file, "r"))) {
        snprintf(err, errlen, "%s: cannot read the uplift file: %s (measured.uplift_file of %s)", md->uplift_file,
                 strerror(errno), md->case_path);
        return OLE_EINPUT;
    }
    int header = 0;
    while (getline(&rd.buf, &rd.cap, rd.f) >= 0) {
        rd.line++;
        if (skip_line(rd.buf)) continue;
        int n = split(rd.buf, rd.fld, MAX_FIELDS);
        if (!header) {
            header = 1;
            if ((rc = uplift_header(md, m, &rd, n, col, scale, names, err, errlen))) goto done;
            rc = OLE_EINPUT;
            continue;
        }
        for (int u = first; u < md->n_uplift; u++) {
            int c = col[u];
            char *end;
            double v = c < n ? strtod(rd.fld[c], &end) : NAN;
            if (c >= n || !*rd.fld[c] || *end || !isfinite(v)) {
                snprintf(err, errlen, "%s:%ld: column %s: %s", md->uplift_file, rd.line, names[u],
                         c < n ? "not a finite number" : "missing");
                goto done;
            }
            md->uplift_mm[u] = fmax(md->uplift_mm[u], v * scale[u]);
        }
        rows++;
    }
    if (!header || !rows || md->n_uplift == first)
        snprintf(err, errlen, "%s:%ld: %s", md->uplift_file, rd.line, !header ? "no header row" : !rows ? "no data rows" : "no support column");
    else rc = OLE_OK;
done:
    fclose(rd.f);
    free(rd.buf);
    return rc;
}

int ole_record_load(ole_measured *md, const ole_model *m, double speed_kmh,
                    ole_record_data *rec, char *err, size_t errlen)
{
    memset(rec, 0, sizeof *rec);
    int rc = masts(md, m, err, errlen);
    if (!rc && md->uplift_file[0]) rc = uplift_file(md, m, err, errlen);
    if (rc) return rc;
    reader_t rd = { 0 };
    if (!(rd.f = fopen(md->file, "r"))) {
        snprintf(err, errlen, "%s: cannot read the measured record: %s (measured.file of %s)", md->file, strerror(errno), md->case_path);
        return OLE_EINPUT;
    }
    size_t cap = 0, lcap = 0;
    long *lines = NULL;
    rc = header(md, &rd, err, errlen);
    while (!rc && getline(&rd.buf, &rd.cap, rd.f) >= 0) {
        rd.line++;
        if (skip_line(rd.buf)) continue;
        double val[OLE_NCOL];
        if ((rc = row(md, &rd, rec, val, err, errlen))) break;
        if (grow(rec, &cap)) { rc = OLE_EINPUT; snprintf(err, errlen, "%s: out of memory", md->file); break; }
        if (rec->n >= lcap) {
            long *l = realloc(lines, (lcap = cap) * sizeof *l);
            if (!l) { rc = OLE_EINPUT; snprintf(err, errlen, "%s: out of memory", md->file); break; }
            lines = l;
        }
        rec->x_m[rec->n] = val[OLE_COL_X];
        rec->force_N[rec->n] = val[OLE_COL_F];
        rec->height_m[rec->n] = val[OLE_COL_H];
        lines[rec->n++] = rd.line;
    }
    if (!rc) rc = coverage(md, &m->desc, speed_kmh, rec, lines, err, errlen);
    if (!rc && rd.idx[OLE_COL_H] < 0) { free(rec->height_m); rec->height_m = NULL; }
    fclose(rd.f);
    free(rd.buf);
    free(lines);
    if (rc) ole_record_free(rec);
    return rc;
}

void ole_record_free(ole_record_data *rec)
{
    free(rec->x_m); free(rec->force_N); free(rec->height_m);
    memset(rec, 0, sizeof *rec);
}

/* ---------------------------------------------------------------- comparison */

/* linear interpolation of (x, y) at xi (x increasing; clamped at the ends) */
static double interp(const double *x, const double *y, size_t n, double xi, size_t *pos)
{
    size_t i = *pos;
    while (i + 2 < n && x[i + 1] < xi) i++;
    *pos = i;
    if (xi <= x[0]) return y[0];
    if (xi >= x[n - 1]) return y[n - 1];
    double t = (xi - x[i]) / (x[i + 1] - x[i]);
    return y[i] + t * (y[i + 1] - y[i]);
}

static void criterion(ole_criterion *c, double measured, double model, double tol_pct)
{
    c->assessed = isfinite(measured);
    c->measured = measured;
    c->model = model;
    if (!c->assessed) { c->diff_pct = c->min = c->max = NAN; c->pass = 0; return; }
    double a = measured * (1 - tol_pct / 100), b = measured * (1 + tol_pct / 100);
    c->min = fmin(a, b);
    c->max = fmax(a, b);
    c->diff_pct = measured != 0 ? 100 * (model - measured) / fabs(measured) : (model == 0 ? 0 : INFINITY);
    c->pass = isfinite(model) && model >= c->min - 1e-12 * fabs(measured) && model <= c->max + 1e-12 * fabs(measured);
}

/* Pearson correlation and RMS difference of a[k] and b[k + s] over the window samples
 * k in [k0, k1] whose partner exists (b on grid indices [0, nb) after the offset jlo) */
static void pair_stats(const double *a, const double *b, long k0, long k1, long s, long jlo, long nb,
                       double *corr, double *rms, size_t *n)
{
    double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0, sd = 0;
    size_t m = 0;
    for (long k = k0; k <= k1; k++) {
        long j = k + s - jlo;
        if (j < 0 || j >= nb) continue;
        double x = a[k], y = b[j];
        sa += x; sb += y; saa += x * x; sbb += y * y; sab += x * y; sd += (x - y) * (x - y);
        m++;
    }
    *n = m;
    if (m < 2) { *corr = *rms = NAN; return; }
    double cov = sab - sa * sb / m, va = saa - sa * sa / m, vb = sbb - sb * sb / m;
    *corr = va > 0 && vb > 0 ? cov / sqrt(va * vb) : NAN;
    *rms = sqrt(sd / m);
}

/* best shift (largest correlation) within +- S samples */
static void align(const double *a, const double *b, long k0, long k1, long jlo, long nb, long S, double dx, ole_alignment *al)
{
    al->done = 0;
    al->corr = -INFINITY;
    for (long s = -S; s <= S; s++) {
        double c, r;
        size_t n;
        pair_stats(a, b, k0, k1, s, jlo, nb, &c, &r, &n);
        if (al->curve) al->curve[S - s] = c;   /* index by the shift added to the record: -s dx */
        if (isfinite(c) && (c > al->corr || (c == al->corr && labs(s) < labs((long)lround(-al->shift_m / dx))))) {
            al->corr = c; al->rms = r; al->n = n; al->shift_m = -(double)s * dx + 0.0; al->done = 1;
        }
    }
    if (!al->done) al->corr = al->rms = al->shift_m = NAN;
}

/* one-sided PSD (N^2/Hz) of v (mean removed, Hann window), n samples at fs */
int ole_psd_hann(const double *v, size_t n, double fs, double *out)
{
    if (n < 2) return -1;
    double *in = fftw_malloc(sizeof *in * n);
    fftw_complex *X = fftw_malloc(sizeof *X * (n / 2 + 1));
    if (!in || !X) { fftw_free(in); fftw_free(X); return -1; }
    double mean = 0, w2 = 0;
    for (size_t i = 0; i < n; i++) mean += v[i] / (double)n;
    for (size_t i = 0; i < n; i++) {
        double w = 0.5 - 0.5 * cos(2 * OLE_PI * (double)i / (double)(n - 1));
        in[i] = (v[i] - mean) * w;
        w2 += w * w;
    }
    fftw_plan p = fftw_plan_dft_r2c_1d((int)n, in, X, FFTW_ESTIMATE);
    if (!p) { fftw_free(in); fftw_free(X); return -1; }
    fftw_execute(p);
    for (size_t k = 0; k <= n / 2; k++) {
        double s = (X[k][0] * X[k][0] + X[k][1] * X[k][1]) / (fs * w2);
        out[k] = (k == 0 || (n % 2 == 0 && k == n / 2)) ? s : 2 * s;
    }
    fftw_destroy_plan(p);
    fftw_free(in);
    fftw_free(X);
    return 0;
}

typedef struct { long jlo, ng; double *gx, *gf, *gff, *gh, *ghf; } grid_t;

static void grid_free(grid_t *g) { free(g->gx); free(g->gf); free(g->gff); free(g->gh); free(g->ghf); }

/* the record on the model's sample positions x0 + j dx over its whole extent, filtered by the model's filter */
static int resample(const ole_desc *d, const ole_record_data *rec, const ole_results *r, double dx, grid_t *g)
{
    double x0 = r->x_m[0], fs = r->sample_hz;
    long ns = (long)r->n_samples;
    g->jlo = (long)ceil((rec->x_m[0] - x0) / dx - 1e-9);
    long jhi = (long)floor((rec->x_m[rec->n - 1] - x0) / dx + 1e-9);
    g->ng = jhi - g->jlo + 1;
    size_t n = (size_t)(g->ng > 0 ? g->ng : 1);
    g->gx = malloc(n * sizeof *g->gx); g->gf = malloc(n * sizeof *g->gf); g->gff = malloc(n * sizeof *g->gff);
    if (rec->height_m) { g->gh = malloc(n * sizeof *g->gh); g->ghf = malloc(n * sizeof *g->ghf); }
    if (!g->gx || !g->gf || !g->gff || (rec->height_m && (!g->gh || !g->ghf)) || g->ng < 2) return -1;
    size_t pf = 0, ph = 0;
    for (long j = 0; j < g->ng; j++) {
        long k = j + g->jlo;   /* the model's own positions where it has them: the same samples in the window */
        g->gx[j] = k >= 0 && k < ns ? r->x_m[k] : x0 + (double)k * dx;
        g->gf[j] = interp(rec->x_m, rec->force_N, rec->n, g->gx[j], &pf);
        if (g->gh) g->gh[j] = interp(rec->x_m, rec->height_m, rec->n, g->gx[j], &ph);
    }
    if (ole_lowpass_desc(d, g->gf, n, fs, g->gff)) return -1;
    if (g->gh && ole_lowpass_desc(d, g->gh, n, fs, g->ghf)) return -1;
    return 0;
}

static int window_arrays(const ole_results *r, const grid_t *g, long k0, long k1, ole_comparison *c)
{
    size_t n = (size_t)(k1 - k0 + 1);
    c->n = n;
    c->x_m = malloc(n * sizeof *c->x_m); c->f_model = malloc(n * sizeof *c->f_model); c->f_meas = malloc(n * sizeof *c->f_meas);
    if (g->ghf) { c->h_model = malloc(n * sizeof *c->h_model); c->h_meas = malloc(n * sizeof *c->h_meas); }
    c->n_freq = n / 2 + 1;
    c->freq_hz = malloc(c->n_freq * sizeof *c->freq_hz);
    c->psd_model = malloc(c->n_freq * sizeof *c->psd_model);
    c->psd_meas = malloc(c->n_freq * sizeof *c->psd_meas);
    double *raw_m = malloc(n * sizeof *raw_m), *raw_r = malloc(n * sizeof *raw_r);
    int rc = !c->x_m || !c->f_model || !c->f_meas || (g->ghf && (!c->h_model || !c->h_meas)) || !c->freq_hz
             || !c->psd_model || !c->psd_meas || !raw_m || !raw_r;
    for (size_t i = 0; !rc && i < n; i++) {
        long k = k0 + (long)i, j = k - g->jlo;
        c->x_m[i] = r->x_m[k];
        c->f_model[i] = r->force_filt_N[k];
        c->f_meas[i] = g->gff[j];
        raw_m[i] = r->force_N[k];
        raw_r[i] = g->gf[j];
        if (g->ghf) { c->h_model[i] = r->head_filt_m[k]; c->h_meas[i] = g->ghf[j]; }
    }
    for (size_t k = 0; !rc && k < c->n_freq; k++) c->freq_hz[k] = (double)k * r->sample_hz / (double)n;
    if (!rc) rc = ole_psd_hann(raw_m, n, r->sample_hz, c->psd_model) || ole_psd_hann(raw_r, n, r->sample_hz, c->psd_meas);
    free(raw_m);
    free(raw_r);
    return rc;
}

int ole_compare_record(const ole_model *m, const ole_results *r, const ole_measured *md,
                       const ole_record_data *rec, ole_comparison *c, char *err, size_t errlen)
{
    const ole_desc *d = &m->desc;
    memset(c, 0, sizeof *c);
    size_t ns = r->n_samples;
    if (ns < 2 || !r->head_filt_m) { snprintf(err, errlen, "the run has too few samples to compare"); return OLE_EINPUT; }
    double dx = (r->x_m[ns - 1] - r->x_m[0]) / (double)(ns - 1);
    long k0 = -1, k1 = -1;
    for (size_t k = 0; k < ns; k++)
        if (r->x_m[k] >= d->window_m[0] && r->x_m[k] <= d->window_m[1]) { if (k0 < 0) k0 = (long)k; k1 = (long)k; }
    grid_t g = { 0 };
    if (k0 < 0 || resample(d, rec, r, dx, &g)) {
        grid_free(&g);
        snprintf(err, errlen, "%s: cannot resample the record on the run's samples (out of memory or no overlap)", md->file);
        return OLE_EINPUT;
    }
    c->dx_m = dx;
    c->search_m = md->search_m;
    ole_force_stats_compute(g.gx, g.gf, g.gff, (size_t)g.ng, d->window_m[0], d->window_m[1], &c->meas_stats);
    double h_range = NAN;
    c->meas_height.range = NAN;
    if (g.ghf && !ole_range_stats_compute(g.gx, g.ghf, (size_t)g.ng, d->window_m[0], d->window_m[1], &c->meas_height))
        h_range = c->meas_height.range * 1e3;
    double up_meas = NAN, up_model = NAN;
    for (int u = 0; u < md->n_uplift; u++) {
        up_meas = isnan(up_meas) ? md->uplift_mm[u] : fmax(up_meas, md->uplift_mm[u]);
        for (int i = 0; i < m->n_masts; i++)
            if (fabs(m->mast_x_m[i] - md->uplift_x_m[u]) <= MAST_MATCH_M)
                up_model = isnan(up_model) ? r->support_uplift_max_m[i] * 1e3 : fmax(up_model, r->support_uplift_max_m[i] * 1e3);
    }
    criterion(&c->cr[OLE_CR_STD], c->meas_stats.std_N, r->stats[0].std_N, md->tolerance_pct);
    if (isnan(up_model)) up_model = r->uplift_max_m * 1e3;   /* not assessed: the model's value over the window */
    criterion(&c->cr[OLE_CR_UPLIFT], up_meas, up_model, md->tolerance_pct);
    criterion(&c->cr[OLE_CR_RANGE], h_range, r->head[0].range * 1e3, md->tolerance_pct);
    long S = (long)floor(md->search_m / dx + 1e-9);
    c->n_shift = 2 * S + 1;
    c->force.curve = malloc((size_t)c->n_shift * sizeof *c->force.curve);
    c->height.curve = g.ghf ? malloc((size_t)c->n_shift * sizeof *c->height.curve) : NULL;
    align(r->force_filt_N, g.gff, k0, k1, g.jlo, g.ng, S, dx, &c->force);
    if (g.ghf) align(r->head_filt_m, g.ghf, k0, k1, g.jlo, g.ng, S, dx, &c->height);
    else c->height.corr = c->height.rms = c->height.shift_m = NAN;
    int rc = window_arrays(r, &g, k0, k1, c) || !c->force.curve || (g.ghf && !c->height.curve);
    grid_free(&g);
    if (rc) { snprintf(err, errlen, "%s: out of memory comparing the record", md->file); return OLE_EINPUT; }
    return OLE_OK;
}

void ole_comparison_free(ole_comparison *c)
{
    free(c->x_m); free(c->f_model); free(c->f_meas); free(c->h_model); free(c->h_meas);
    free(c->freq_hz); free(c->psd_model); free(c->psd_meas);
    free(c->force.curve); free(c->height.curve);
    memset(c, 0, sizeof *c);
}

/* ---------------------------------------------------------------- output */

static void passing(FILE *f, const ole_model *m, double v)
{
    const ole_desc *d = &m->desc;
    double gaps = 0;
    int ng = 0;
    fputs("kind,f_hz,length_m\n", f);
    for (int i = 0; i + 1 < m->n_masts; i++) {
        double a = m->mast_x_m[i], b = m->mast_x_m[i + 1];
        if (b <= d->window_m[0] || a >= d->window_m[1]) continue;
        fprintf(f, "span,%.6f,%.4f\n", v / (b - a), b - a);
    }
    for (int i = 0; i + 1 < m->n_droppers; i++) {   /* consecutive droppers in one span, inside the window */
        const ole_dropper *p = &m->droppers[i], *q = &m->droppers[i + 1];
        if (p->span != q->span || p->x_m < d->window_m[0] || q->x_m > d->window_m[1]) continue;
        gaps += q->x_m - p->x_m;
        ng++;
    }
    if (ng) fprintf(f, "dropper,%.6f,%.4f\n", v / (gaps / ng), gaps / ng);
}

/* the four files of a comparison, one writer each */
static void comparison_csv(FILE *f, const ole_model *m, double v, const ole_comparison *c)
{
    (void)m; (void)v;
    fputs(c->h_model ? "x_m,force_model_N,force_measured_N,height_model_m,height_measured_m\n"
                     : "x_m,force_model_N,force_measured_N\n", f);
    for (size_t i = 0; i < c->n; i++) {
        fprintf(f, "%.6f,%.6f,%.6f", c->x_m[i], c->f_model[i], c->f_meas[i]);
        if (c->h_model) fprintf(f, ",%.9f,%.9f", c->h_model[i], c->h_meas[i]);
        fputc('\n', f);
    }
}

static void spectrum_csv(FILE *f, const ole_model *m, double v, const ole_comparison *c)
{
    (void)m; (void)v;
    fputs("f_hz,psd_model_N2_Hz,psd_measured_N2_Hz\n", f);
    for (size_t k = 0; k < c->n_freq; k++) fprintf(f, "%.6f,%.6e,%.6e\n", c->freq_hz[k], c->psd_model[k], c->psd_meas[k]);
}

static void passing_csv(FILE *f, const ole_model *m, double v, const ole_comparison *c)
{
    (void)c;
    passing(f, m, v);
}

static void alignment_csv(FILE *f, const ole_model *m, double v, const ole_comparison *c)
{
    (void)m; (void)v;
    fputs("shift_m,corr_force,corr_height\n", f);
    for (long i = 0; i < c->n_shift; i++) {
        long S = (c->n_shift - 1) / 2;
        fprintf(f, "%.6f,", (double)(i - S) * c->dx_m + 0.0);
        if (isfinite(c->force.curve[i])) fprintf(f, "%.8f", c->force.curve[i]);
        fputc(',', f);
        if (c->height.curve && isfinite(c->height.curve[i])) fprintf(f, "%.8f", c->height.curve[i]);
        fputc('\n', f);
    }
}

int ole_write_comparison(const ole_model *m, double speed_kmh, const ole_comparison *c, const char *dir,
                         char *err, size_t errlen)
{
    static const struct { const char *name; void (*fn)(FILE *, const ole_model *, double, const ole_comparison *); }
        files[] = { { "comparison.csv", comparison_csv }, { "spectrum.csv", spectrum_csv },
                    { "passing.csv", passing_csv }, { "alignment.csv", alignment_csv } };
    int rc = OLE_OK;
    for (size_t i = 0; i < sizeof files / sizeof files[0] && !rc; i++) {
        ole_afile a;
        if ((rc = ole_afile_open(&a, dir, files[i].name, err, errlen))) break;
        files[i].fn(a.f, m, speed_kmh / 3.6, c);
        rc = ole_afile_commit(&a, OLE_OK, err, errlen);
    }
    return rc;
}
