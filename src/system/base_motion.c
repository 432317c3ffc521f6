/* base_motion.c: a pantograph's base motion over time (base_motion.h): the table or the PSD
 * realization of its ole_base_def on points, evaluated as a cubic Hermite curve. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "base/error.h"
#include "numeric/random.h"
#include "system/base_motion.h"

void ole_base_free(ole_base_motion *b)
{
    free(b->s); free(b->z); free(b->dz);
    memset(b, 0, sizeof *b);
}

/* Catmull-Rom slopes of a table (one-sided at its ends) */
static void table_slopes(const double *s, const double *z, int64_t n, double *dz)
{
    for (int64_t k = 0; k < n; k++) {
        int64_t a = k ? k - 1 : 0, c = k + 1 < n ? k + 1 : n - 1;
        dz[k] = (z[c] - z[a]) / (s[c] - s[a]);
    }
}

int ole_base_build(const ole_base_def *b, int p, double x0_m, double v_m_s, double travel_m, ole_base_motion *out,
                   char *err, size_t errlen)
{
    memset(out, 0, sizeof *out);
    if (b->kind == OLE_BASE_NONE) return OLE_OK;
    out->on = 1;
    out->over_position = b->kind != OLE_BASE_TIME;
    out->x0_m = x0_m;
    out->v_m_s = v_m_s;
    if (b->kind == OLE_BASE_PSD) {
        out->ds = b->psd.wavelength_m[0] / 16.0;
        out->n = (int64_t)ceil((travel_m + 1.0) / out->ds) + 2;
        out->s0 = x0_m - out->ds;
    } else out->n = b->n;
    size_t n = (size_t)out->n;
    out->z = malloc(sizeof *out->z * n);
    out->dz = malloc(sizeof *out->dz * n);
    if (!out->ds) out->s = malloc(sizeof *out->s * n);
    if (!out->z || !out->dz || (!out->ds && !out->s)) goto oom;
    if (b->kind == OLE_BASE_PSD) {
        if (ole_psd_realize(&b->psd, b->psd.seed, OLE_STREAM_BASE + (uint64_t)p, out->n, out->ds, out->z, out->dz, NULL)) goto oom;
    } else {
        memcpy(out->s, b->s, sizeof *out->s * n);
        memcpy(out->z, b->z_m, sizeof *out->z * n);
        table_slopes(out->s, out->z, out->n, out->dz);
    }
    return OLE_OK;
oom:
    ole_base_free(out);
    OLE_ERR(err, errlen, "pantograph %d: out of memory for its base motion", p);
    return OLE_ENUM;
}

/* the interval k of s (s_k <= s < s_k+1) and its length */
static int64_t interval(const ole_base_motion *b, double s, double *h, double *s_k)
{
    if (b->ds > 0) {
        int64_t k = (int64_t)floor((s - b->s0) / b->ds);
        if (k > b->n - 2) k = b->n - 2;
        *h = b->ds;
        *s_k = b->s0 + (double)k * b->ds;
        return k;
    }
    int64_t lo = 0, hi = b->n - 1;
    while (hi - lo > 1) { int64_t mid = (lo + hi) / 2; if (b->s[mid] <= s) lo = mid; else hi = mid; }
    *h = b->s[lo + 1] - b->s[lo];
    *s_k = b->s[lo];
    return lo;
}

void ole_base_eval(const ole_base_motion *b, double t, double *z, double *zd)
{
    *z = *zd = 0.0;
    if (!b || !b->on) return;
    double s = b->over_position ? b->x0_m + b->v_m_s * t : t, rate = b->over_position ? b->v_m_s : 1.0;
    double first = b->ds > 0 ? b->s0 : b->s[0], last = b->ds > 0 ? b->s0 + (double)(b->n - 1) * b->ds : b->s[b->n - 1];
    if (s <= first) { *z = b->z[0]; return; }
    if (s >= last) { *z = b->z[b->n - 1]; return; }
    double h, sk;
    int64_t k = interval(b, s, &h, &sk);
    double u = (s - sk) / h, u2 = u * u, u3 = u2 * u;
    double z0 = b->z[k], z1 = b->z[k + 1], m0 = b->dz[k] * h, m1 = b->dz[k + 1] * h;
    *z = (2 * u3 - 3 * u2 + 1) * z0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * z1 + (u3 - u2) * m1;
    *zd = ((6 * u2 - 6 * u) * z0 + (3 * u2 - 4 * u + 1) * m0 + (-6 * u2 + 6 * u) * z1 + (3 * u2 - 2 * u) * m1) / h * rate;
}
