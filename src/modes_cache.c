/* modes_cache.c: the modal basis (modes, frequencies, static correction vectors) saved once
 * and reused.  Key: a 64-bit FNV-1a hash of everything that determines the basis -- the
 * program version, the assembled catenary K and M (mesh, wires, droppers taut, supports),
 * the droppers' end DOFs and the line length (the static corrections), the request (N or
 * f_max), the static-correction choice and step -- and of nothing else (speed, pantograph,
 * window, integrator).  A file: header (magic, format, version, key, sizes), payload (with
 * the contact wire's K^-1 element blocks of the residual flexibility), and a checksum of it; anything that does not match is a miss and is recomputed.
 * Written to a temporary file and renamed: concurrent writers of one entry cannot corrupt
 * it (the last rename wins, each file whole).  Host byte order: a cache is per machine. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <sys/stat.h>
#include "olesim.h"
#include "modes_cache.h"

#define MAGIC "OLEMODE2"   /* 2: the residual flexibility blocks too, 4-lane checksum */
#define FNV_OFF 0xcbf29ce484222325ull
#define FNV_PRIME 0x100000001b3ull

typedef struct {
    char magic[8];
    char version[24];
    uint64_t key;
    int64_t n_dof, n_modes, ns, nfel;
    uint64_t checksum;
} cache_head;

static uint64_t fnv_bytes(uint64_t h, const void *p, size_t n)
{
    const unsigned char *c = p;
    for (size_t i = 0; i < n; i++) h = (h ^ c[i]) * FNV_PRIME;
    return h;
}

/* FNV-1a over 64-bit words (8 x faster than bytes; the payload is ~100 MB) */
static uint64_t fnv_words(uint64_t h, const double *p, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        uint64_t w;
        memcpy(&w, p + i, sizeof w);
        h = (h ^ w) * FNV_PRIME;
    }
    return h;
}

static uint64_t hash_csc(uint64_t h, const ole_csc *A)
{
    h = fnv_bytes(h, &A->n, sizeof A->n);
    h = fnv_bytes(h, A->colptr, sizeof *A->colptr * (size_t)(A->n + 1));
    h = fnv_bytes(h, A->rowind, sizeof *A->rowind * (size_t)A->nnz);
    return fnv_words(h, A->val, (size_t)A->nnz);
}

uint64_t ole_modes_cache_key(const ole_model *m, int n_modes, double fmax_hz, int modal_static, double contact_step_m)
{
    uint64_t h = fnv_bytes(FNV_OFF, MAGIC OLESIM_VERSION, sizeof MAGIC OLESIM_VERSION);
    h = hash_csc(h, &m->K);
    h = hash_csc(h, &m->M);
    for (int i = 0; i < m->n_droppers; i++) {
        const ole_dropper *dr = &m->droppers[i];
        int v[3] = { dr->missing, m->nodes[dr->node_c].dof_u, m->nodes[dr->node_m].dof_u };
        h = fnv_bytes(h, v, sizeof v);
    }
    double L = m->mast_x_m[m->n_masts - 1], fm = n_modes > 0 ? 0 : fmax_hz, cs = modal_static ? contact_step_m : 0;
    int req[2] = { n_modes > 0 ? n_modes : 0, modal_static };
    h = fnv_words(h, &L, 1);
    h = fnv_words(h, &fm, 1);
    h = fnv_words(h, &cs, 1);
    return fnv_bytes(h, req, sizeof req);
}

/* the payload's checksum: FNV-1a on four interleaved lanes of 64-bit words (one lane's
 * multiply chain is latency-bound; four keep pace with the read), lanes folded at the end */
static void sum4(uint64_t l[4], const double *p, size_t n)
{
    size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        uint64_t w[4];
        memcpy(w, p + i, sizeof w);
        for (int j = 0; j < 4; j++) l[j] = (l[j] ^ w[j]) * FNV_PRIME;
    }
    for (; i < n; i++) {
        uint64_t w;
        memcpy(&w, p + i, sizeof w);
        l[0] = (l[0] ^ w) * FNV_PRIME;
    }
}

static uint64_t payload_sum(const ole_modes *b, const double *phi_s, const double *w2_s, int ns, const double *fel,
                            size_t nfel)
{
    size_t n = (size_t)b->n_dof;
    uint64_t l[4] = { FNV_OFF, FNV_OFF ^ 1, FNV_OFF ^ 2, FNV_OFF ^ 3 };
    sum4(l, b->omega2, (size_t)b->n_modes);
    sum4(l, b->phi, n * (size_t)b->n_modes);
    if (ns > 0) {
        sum4(l, w2_s, (size_t)ns);
        sum4(l, phi_s, n * (size_t)ns);
    }
    if (nfel) sum4(l, fel, nfel);
    uint64_t h = FNV_OFF;
    for (int j = 0; j < 4; j++) h = fnv_bytes(h, &l[j], sizeof l[j]);
    return h;
}

static void entry_path(char *buf, size_t len, const char *dir, uint64_t key)
{
    snprintf(buf, len, "%s/%016llx.modes", dir, (unsigned long long)key);
}

static int read_all(FILE *f, void *p, size_t n)
{
    return n == 0 || fread(p, 1, n, f) == n;
}

int ole_modes_cache_load(const char *dir, uint64_t key, const ole_model *m, ole_modes *b,
                         double **phi_s, double **w2_s, int *ns, double **fel, size_t *nfel)
{
    char path[4200];
    entry_path(path, sizeof path, dir, key);
    memset(b, 0, sizeof *b);
    *phi_s = *w2_s = *fel = NULL;
    *ns = 0;
    *nfel = 0;
    FILE *f = fopen(path, "rb");
    if (!f) return errno == ENOENT ? OLE_CACHE_ABSENT : OLE_CACHE_INVALID;
    cache_head h;
    struct stat st;
    int ok = fread(&h, sizeof h, 1, f) == 1 && fstat(fileno(f), &st) == 0 && !memcmp(h.magic, MAGIC, 8)
             && !strncmp(h.version, OLESIM_VERSION, sizeof h.version) && h.key == key && h.n_dof == m->n_dof
             && h.n_modes >= 1 && h.n_modes <= h.n_dof && h.ns >= 0 && h.ns <= h.n_dof
             && h.nfel >= 0 && h.nfel <= 16 * h.n_dof;
    size_t n = (size_t)m->n_dof;
    if (ok) ok = (uint64_t)st.st_size == sizeof h + sizeof(double) * ((size_t)(h.n_modes + h.ns) * (n + 1) + (size_t)h.nfel);
    if (ok) {
        b->n_dof = m->n_dof;
        b->n_modes = (int)h.n_modes;
        b->omega2 = malloc(sizeof *b->omega2 * (size_t)h.n_modes);
        b->phi = malloc(sizeof *b->phi * n * (size_t)h.n_modes);
        *ns = (int)h.ns;
        if (h.ns > 0) {
            *w2_s = malloc(sizeof **w2_s * (size_t)h.ns);
            *phi_s = malloc(sizeof **phi_s * n * (size_t)h.ns);
        }
        *nfel = (size_t)h.nfel;
        if (h.nfel > 0) *fel = malloc(sizeof **fel * *nfel);
        ok = b->omega2 && b->phi && (h.ns == 0 || (*w2_s && *phi_s)) && (h.nfel == 0 || *fel)
             && read_all(f, b->omega2, sizeof *b->omega2 * (size_t)h.n_modes)
             && read_all(f, b->phi, sizeof *b->phi * n * (size_t)h.n_modes)
             && (h.ns == 0 || (read_all(f, *w2_s, sizeof **w2_s * (size_t)h.ns)
                               && read_all(f, *phi_s, sizeof **phi_s * n * (size_t)h.ns)))
             && read_all(f, *fel, sizeof **fel * *nfel);
        if (ok) ok = payload_sum(b, *phi_s, *w2_s, *ns, *fel, *nfel) == h.checksum;
        for (int j = 1; ok && j < b->n_modes; j++) ok = b->omega2[j] >= b->omega2[j - 1];
    }
    fclose(f);
    if (!ok) {
        ole_modes_free(b);
        free(*phi_s); free(*w2_s); free(*fel);
        *phi_s = *w2_s = *fel = NULL;
        *ns = 0;
        *nfel = 0;
        return OLE_CACHE_INVALID;
    }
    return OLE_CACHE_HIT;
}

/* mkdir -p */
static int make_dirs(const char *dir)
{
    char p[4200];
    snprintf(p, sizeof p, "%s", dir);
    for (char *s = p + 1; *s; s++) {
        if (*s != '/') continue;
        *s = 0;
        if (mkdir(p, 0777) != 0 && errno != EEXIST) return -1;
        *s = '/';
    }
    return mkdir(p, 0777) != 0 && errno != EEXIST ? -1 : 0;
}

int ole_modes_cache_save(const char *dir, uint64_t key, const ole_modes *b, int N,
                         const double *phi_s, const double *w2_s, int ns, const double *fel, size_t nfel)
{
    if (make_dirs(dir) != 0) return -1;
    char path[4200], tmp[4300];
    entry_path(path, sizeof path, dir, key);
    snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid());
    ole_modes head = *b;
    head.n_modes = N;                           /* the modes the run uses: the request */
    cache_head h;
    memset(&h, 0, sizeof h);
    memcpy(h.magic, MAGIC, 8);
    snprintf(h.version, sizeof h.version, "%s", OLESIM_VERSION);
    h.key = key;
    h.n_dof = b->n_dof;
    h.n_modes = N;
    h.ns = ns;
    h.nfel = (int64_t)nfel;
    h.checksum = payload_sum(&head, phi_s, w2_s, ns, fel, nfel);
    size_t n = (size_t)b->n_dof;
    FILE *f = fopen(tmp, "wb");
    if (!f) return -1;
    int ok = fwrite(&h, sizeof h, 1, f) == 1
             && fwrite(b->omega2, sizeof(double), (size_t)N, f) == (size_t)N
             && fwrite(b->phi, sizeof(double), n * (size_t)N, f) == n * (size_t)N
             && (ns == 0 || (fwrite(w2_s, sizeof(double), (size_t)ns, f) == (size_t)ns
                             && fwrite(phi_s, sizeof(double), n * (size_t)ns, f) == n * (size_t)ns))
             && (nfel == 0 || fwrite(fel, sizeof(double), nfel, f) == nfel);
    ok = fclose(f) == 0 && ok;
    if (!ok || rename(tmp, path) != 0) {
        unlink(tmp);
        return -1;
    }
    return 0;
}
