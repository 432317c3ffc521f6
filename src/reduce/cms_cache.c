/* cms_cache.c: the components in the basis cache (modes_cache.c's folder and entry checks).  An entry
 * (magic OLECMS01) holds one component: its basis frequencies and rows (Phi), constraint modes (Psi),
 * mass coupling G, the constraint columns' parts of the interface matrices and the residual
 * flexibility.  Key: the FNV-1a hash of everything that determines them -- the program version, the
 * component's interior K and M, its DOF layout, its droppers' DOFs, its contact-wire elements, its
 * constraint columns (K_IB, M_IB), f_max and the static-correction choices -- and of nothing else, so
 * identical spans of any line, and of any other model, share one entry. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "reduce/cms.h"
#include "reduce/modes_cache.h"

static const char MAGIC[8] = { 'O', 'L', 'E', 'C', 'M', 'S', '0', '1' };

static uint64_t hint(uint64_t h, int64_t v) { return ole_cache_fnv_int(h, v); }

uint64_t ole_cms_class_key(const ole_cms *c, int cls)
{
    const ole_cms_class *k = &c->cl[cls];
    uint64_t h = ole_cache_fnv(0, "OLECMS01" OLESIM_VERSION, sizeof "OLECMS01" OLESIM_VERSION);
    h = ole_cache_fnv_csc(h, &k->Kii);
    h = ole_cache_fnv_csc(h, &k->Mii);
    h = ole_cache_fnv(h, k->lay, (size_t)k->ni);
    h = hint(h, k->nl);
    for (int i = 0; i < 2 * k->nl; i++) h = hint(h, k->load[i]);
    h = hint(h, k->n_el);
    for (int i = 0; i < 4 * k->n_el; i++) h = hint(h, k->el_loc[i]);
    h = hint(h, k->ncol);
    for (int b = 0; b < k->ncol; b++) {
        h = hint(h, k->col_nz[b]);
        for (int e = 0; e < k->col_nz[b]; e++) h = hint(h, k->col_row[b][e]);
        h = ole_cache_fnv_words(h, k->col_k[b], (size_t)k->col_nz[b]);
        h = ole_cache_fnv_words(h, k->col_m[b], (size_t)k->col_nz[b]);
    }
    h = ole_cache_fnv_words(h, &c->fmax_hz, 1);
    h = hint(h, c->static_vectors);
    return hint(h, c->resflex);
}

/* the class's arrays as the entry's sections */
static void sections(const ole_cms_class *k, ole_cache_blob *b)
{
    size_t kk = (size_t)k->k, ni = (size_t)k->ni, nc = (size_t)k->ncol;
    double *p[7] = { k->w2, k->phi, k->psi, k->G, k->Mcc, k->Kcc, k->Rel };
    size_t n[7] = { kk, ni * kk, ni * nc, nc * kk, nc * nc, nc * nc, k->Rel ? 16 * (size_t)k->n_el : 0 };
    b->n_sec = 7;
    for (int i = 0; i < 7; i++) { b->sec[i] = p[i]; b->len[i] = n[i]; }
    int64_t sz[6] = { k->ni, k->n_eig, k->n_static, k->ncol, k->n_el, k->Rel != NULL };
    b->n_sz = 6;
    memcpy(b->sz, sz, sizeof sz);
}

int ole_cms_cache_save(const char *dir, uint64_t key, const ole_cms_class *k)
{
    ole_cache_blob b;
    memset(&b, 0, sizeof b);
    sections(k, &b);
    return ole_cache_blob_save(dir, key, MAGIC, &b);
}

static double *copy(const double *p, size_t n)
{
    double *q = malloc(sizeof(double) * (n + 1));
    if (q && n) memcpy(q, p, sizeof(double) * n);
    return q;
}

int ole_cms_cache_load(const char *dir, uint64_t key, int resflex, ole_cms_class *k)
{
    ole_cache_blob b;
    int rc = ole_cache_blob_load(dir, key, MAGIC, &b);
    if (rc != OLE_CACHE_HIT) return rc;
    const int64_t *sz = b.sz;
    int ok = b.n_sz == 6 && b.n_sec == 7 && sz[0] == k->ni && sz[3] == k->ncol && sz[4] == k->n_el && sz[5] == (resflex != 0) &&
             sz[1] >= 0 && sz[2] >= 0 && sz[1] + sz[2] <= k->ni;
    if (ok) {
        size_t kk = (size_t)(sz[1] + sz[2]), ni = (size_t)k->ni, nc = (size_t)k->ncol;
        size_t want[7] = { kk, ni * kk, ni * nc, nc * kk, nc * nc, nc * nc, resflex ? 16 * (size_t)k->n_el : 0 };
        for (int i = 0; ok && i < 7; i++) ok = b.len[i] == want[i];
        for (size_t q = 0; ok && q < kk; q++) ok = isfinite(b.sec[0][q]) && b.sec[0][q] > 0 && (q == 0 || (int64_t)q >= sz[1] || b.sec[0][q] >= b.sec[0][q - 1]);
    }
    if (ok) {
        k->n_eig = (int)sz[1];
        k->n_static = (int)sz[2];
        k->k = k->n_eig + k->n_static;
        k->w2 = copy(b.sec[0], b.len[0]); k->phi = copy(b.sec[1], b.len[1]); k->psi = copy(b.sec[2], b.len[2]);
        k->G = copy(b.sec[3], b.len[3]); k->Mcc = copy(b.sec[4], b.len[4]); k->Kcc = copy(b.sec[5], b.len[5]);
        k->Rel = resflex ? copy(b.sec[6], b.len[6]) : NULL;
        ok = k->w2 && k->phi && k->psi && k->G && k->Mcc && k->Kcc && (!resflex || k->Rel);
    }
    ole_cache_blob_free(&b);
    return ok ? OLE_CACHE_HIT : OLE_CACHE_INVALID;
}
