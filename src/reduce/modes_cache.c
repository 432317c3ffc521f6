/* modes_cache.c: the modal system's basis saved once and reused.  Key: a 64-bit FNV-1a hash
 * of everything that determines the basis -- the program version, the assembled catenary K
 * and M (mesh, wires, droppers taut, supports), the droppers' end DOFs and the line length
 * (the static corrections), the request (N or f_max), the static-correction choice and step
 * -- and of nothing else (speed, pantograph, window, integrator).  An entry (format 4) holds
 * what the modal system (modal_system.h) reads of the basis, not the whole basis: the
 * frequencies (modes and static vectors), the rows of Phi at the contact wire's DOFs, the
 * droppers' b_d, the recovery's rows (the contact wire at the masts; the functional rows:
 * support reactions, messenger and contact-wire curvatures), the tolerance scales, the
 * residual flexibility's K^-1 blocks, and the DOF numbers of those rows (checked against the
 * model).  Header (magic,
 * version, key, sizes, its own checksum), payload, payload checksum: a hit reads every byte
 * it uses once and checks it; anything that does not match is a miss and is recomputed.
 * Written to a temporary file and renamed: concurrent writers of one entry cannot corrupt
 * it (the last rename wins, each file whole).  The key does not depend on the byte order (every
 * integer hashed as a 64-bit value), the entry is in the writer's: an entry of the other byte
 * order is found under its name and refused (OLE_CACHE_FOREIGN), never read -- its header
 * checksum, a hash of the header's bytes, is then the byte-swapped value of this machine's.  A hit marks the
 * entry used (its modification time), for the size limit's eviction (modes_cache_limit.c). */
#include <errno.h>
#include <stddef.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include "olesim.h"
#include "reduce/modes_cache.h"
#include "reduce/modal_system.h"

#define MAGIC "OLEMODE4"   /* 3: the modal system's rows of the basis, not the whole basis; 4: one recovery row per
                              recorded quantity (format 3's per-DOF rows are refused by this magic) */
#define FNV_OFF 0xcbf29ce484222325ull
#define FNV_PRIME 0x100000001b3ull

typedef struct {
    char magic[8];
    char version[24];
    uint64_t key;
    int64_t n_dof, n_eig, ns, nc, nd, n_rec, n_fun, nfel;   /* FE DOFs, modes, static vectors, contact-wire nodes,
                                                        droppers, DOF rows, functional rows, residual-flexibility entries */
    uint64_t checksum;                               /* of the payload */
    uint64_t head_sum;                               /* of everything above */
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

/* integers by value, as 64-bit words: the same hash on either byte order */
static uint64_t fnv_int(uint64_t h, int64_t v) { return (h ^ (uint64_t)v) * FNV_PRIME; }

static uint64_t hash_csc(uint64_t h, const ole_csc *A)
{
    h = fnv_int(h, A->n);
    for (int64_t j = 0; j <= A->n; j++) h = fnv_int(h, A->colptr[j]);
    for (int64_t p = 0; p < A->nnz; p++) h = fnv_int(h, A->rowind[p]);
    return fnv_words(h, A->val, (size_t)A->nnz);
}

uint64_t ole_modes_cache_key(const ole_model *m, int n_modes, double fmax_hz, int modal_static, double contact_step_m)
{
    uint64_t h = fnv_bytes(FNV_OFF, MAGIC OLESIM_VERSION, sizeof MAGIC OLESIM_VERSION);
    h = hash_csc(h, &m->K);
    h = hash_csc(h, &m->M);
    for (int i = 0; i < m->n_droppers; i++) {
        const ole_dropper *dr = &m->droppers[i];
        h = fnv_int(h, dr->missing);
        h = fnv_int(h, m->nodes[dr->node_c].dof_u);
        h = fnv_int(h, m->nodes[dr->node_m].dof_u);
    }
    double L = m->mast_x_m[m->n_masts - 1], fm = n_modes > 0 ? 0 : fmax_hz, cs = modal_static ? contact_step_m : 0;
    h = fnv_words(h, &L, 1);
    h = fnv_words(h, &fm, 1);
    h = fnv_words(h, &cs, 1);
    h = fnv_int(h, n_modes > 0 ? n_modes : 0);
    return fnv_int(h, modal_static);
}

/* checksum: FNV-1a on four interleaved lanes of 64-bit words (one lane's multiply chain is
 * latency-bound; four keep pace with the read), lane i mod 4 from each section's start, a
 * section's last n mod 4 words on lane 0; folded at the end */
static void sum4(uint64_t l[4], const void *p, size_t n)
{
    const unsigned char *c = p;
    uint64_t l0 = l[0], l1 = l[1], l2 = l[2], l3 = l[3], w[4];
    size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        memcpy(w, c + 8 * i, sizeof w);
        l0 = (l0 ^ w[0]) * FNV_PRIME;
        l1 = (l1 ^ w[1]) * FNV_PRIME;
        l2 = (l2 ^ w[2]) * FNV_PRIME;
        l3 = (l3 ^ w[3]) * FNV_PRIME;
    }
    for (; i < n; i++) {
        memcpy(w, c + 8 * i, sizeof w[0]);
        l0 = (l0 ^ w[0]) * FNV_PRIME;
    }
    l[0] = l0; l[1] = l1; l[2] = l2; l[3] = l3;
}

static uint64_t fold(const uint64_t l[4])
{
    uint64_t h = FNV_OFF;
    for (int j = 0; j < 4; j++) h = fnv_bytes(h, &l[j], sizeof l[j]);
    return h;
}

/* an entry's payload checksum: each of its nsec sections (p[k], n[k] words) summed on four lanes,
 * folded, and the folds chained on four lanes */
static uint64_t payload_sum(void *const *p, const size_t *n, int nsec)
{
    uint64_t l[4] = { FNV_OFF, FNV_OFF ^ 1, FNV_OFF ^ 2, FNV_OFF ^ 3 };
    for (int k = 0; k < nsec; k++) {
        uint64_t lk[4] = { FNV_OFF, FNV_OFF ^ 1, FNV_OFF ^ 2, FNV_OFF ^ 3 };
        sum4(lk, p[k], n[k]);
        for (int j = 0; j < 4; j++) l[j] = (l[j] ^ fold(lk)) * FNV_PRIME;
    }
    return fold(l);
}

static uint64_t head_sum(const cache_head *h)
{
    return fnv_bytes(FNV_OFF, h, offsetof(cache_head, head_sum));
}

/* the payload's sections in file order: (pointer, 8-byte words) */
enum { NSEC = 7 };
typedef struct { void *p[NSEC]; size_t n[NSEC]; } sections;

static void msys_sections(const ole_msys *ms, int64_t *ids, size_t nids, sections *sc)
{
    size_t N = (size_t)ms->N;
    void *p[NSEC] = { ids, ms->w2, ms->umax, ms->phic, ms->B, ms->phirec, ms->Fel };
    size_t n[NSEC] = { nids, N, N, 2 * (size_t)ms->m->n_nodes_c * N, (size_t)ms->nd * N,
                       ((size_t)ms->n_rec + (size_t)ms->n_fun) * N,
                       ms->Fel ? ole_msys_resflex_size(ms) : 0 };
    memcpy(sc->p, p, sizeof p);
    memcpy(sc->n, n, sizeof n);
}

/* the DOF numbers of the saved rows (contact-wire u, r per node; droppers' messenger and
 * contact-wire ends; the DOF rows; each functional row's count and DOFs): an entry is for
 * these rows or for none */
static int64_t *row_ids(const ole_msys *ms, size_t *nids)
{
    const ole_model *m = ms->m;
    const ole_system *s = ms->s;
    int nc = m->n_nodes_c;
    const int W = OLE_MSYS_FUN_W;
    *nids = 2 * (size_t)nc + 2 * (size_t)ms->nd + (size_t)ms->n_rec + (size_t)(1 + W) * (size_t)ms->n_fun;
    int64_t *id = malloc(sizeof *id * (*nids + 1)), *o = id;
    if (!id) return NULL;
    for (int i = 0; i < nc; i++) { *o++ = m->nodes[i].dof_u; *o++ = m->nodes[i].dof_r; }
    for (int d = 0; d < ms->nd; d++) { *o++ = s->d_m[d]; *o++ = s->d_c[d]; }
    for (int i = 0; i < ms->n_rec; i++) *o++ = ms->rec_dof[i];
    for (int i = 0; i < ms->n_fun; i++) {   /* each functional row's DOFs */
        *o++ = ms->fun_nc[i];
        for (int c = 0; c < W; c++) *o++ = c < ms->fun_nc[i] ? ms->fun_dof[W * i + c] : -1;
    }
    return id;
}

static void entry_path(char *buf, size_t len, const char *dir, uint64_t key)
{
    snprintf(buf, len, "%s/%016llx.modes", dir, (unsigned long long)key);
}

/* the header against the model: magic, version, key, its checksum, sizes */
static int head_ok(const cache_head *h, uint64_t key, const ole_system *s)
{
    const ole_model *m = s->m;
    int64_t nfel = m->n_nodes_c > 1 ? 16 * (int64_t)(m->n_nodes_c - 1) : 16;
    return !memcmp(h->magic, MAGIC, 8) && !strncmp(h->version, OLESIM_VERSION, sizeof h->version)
           && h->key == key && h->head_sum == head_sum(h) && h->n_dof == m->n_dof && h->nc == m->n_nodes_c
           && h->nd == s->nd && h->n_eig >= 1 && h->n_eig <= h->n_dof && h->ns >= 0 && h->ns <= h->n_dof
           && (h->nfel == 0 || h->nfel == nfel);
}

/* the payload in the mapping (len bytes) against the header and the system ms allocated for it
 * (rows not owned): size, checksum, the rows' DOF numbers, the frequencies; then ms points into it */
static int use_payload(void *map, size_t len, const cache_head *h, ole_msys *ms)
{
    size_t nids;
    int64_t *want = row_ids(ms, &nids);
    int ok = want && h->n_rec == ms->n_rec && h->n_fun == ms->n_fun;
    sections sc;
    msys_sections(ms, NULL, nids, &sc);
    sc.n[NSEC - 1] = (size_t)h->nfel;
    size_t words = 0;
    for (int k = 0; k < NSEC; k++) words += sc.n[k];
    ok = ok && len == sizeof *h + 8 * words;   /* truncated or too long */
    unsigned char *p = (unsigned char *)map + sizeof *h;
    for (int k = 0; ok && k < NSEC; k++) {
        sc.p[k] = p;
        p += 8 * sc.n[k];
    }
    ok = ok && payload_sum(sc.p, sc.n, NSEC) == h->checksum && !memcmp(sc.p[0], want, sizeof *want * nids);
    free(want);
    const double *w2 = ok ? sc.p[1] : NULL;
    for (int j = 1; ok && j < ms->n_eig; j++) ok = w2[j] >= w2[j - 1];
    for (int j = 0; ok && j < ms->N; j++) ok = isfinite(w2[j]) && w2[j] > 0;
    double *fel = ok && h->nfel ? malloc(sizeof *fel * (size_t)h->nfel) : NULL;
    if (!ok || (h->nfel && !fel)) return 0;
    ms->w2 = sc.p[1];
    ms->umax = sc.p[2];
    ms->phic = sc.p[3];
    ms->B = sc.p[4];
    ms->phirec = sc.p[5];
    ms->map = map;
    ms->map_len = len;
    ole_msys_damping(ms);
    if (!fel) return 1;
    memcpy(fel, sc.p[6], sizeof *fel * (size_t)h->nfel);
    return ole_msys_resflex_set(ms, fel) == OLE_OK;   /* ms owns fel */
}

/* the entry mapped read-only (MAP_PRIVATE): a hit reads each page it uses once, for the
 * checksum, and the time loop reads the rows in place (no copy) */
int ole_modes_cache_load(const char *dir, uint64_t key, const ole_system *s, ole_msys *ms)
{
    char path[4200], err[OLE_ERRLEN];
    entry_path(path, sizeof path, dir, key);
    memset(ms, 0, sizeof *ms);
    int fd = open(path, O_RDONLY | O_NONBLOCK);   /* a FIFO in its place must not block the run */
    if (fd < 0) return errno == ENOENT ? OLE_CACHE_ABSENT : OLE_CACHE_INVALID;
    struct stat st;
    void *map = MAP_FAILED;
    size_t len = 0;
    if (fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size >= (off_t)sizeof(cache_head)) {
        len = (size_t)st.st_size;
        map = mmap(NULL, len, PROT_READ, MAP_PRIVATE, fd, 0);
    }
    close(fd);
    if (map == MAP_FAILED) return OLE_CACHE_INVALID;
    cache_head h;
    memcpy(&h, map, sizeof h);
    if (!memcmp(h.magic, MAGIC, 8) && h.head_sum != head_sum(&h) && __builtin_bswap64(h.head_sum) == head_sum(&h)) {
        munmap(map, len);
        return OLE_CACHE_FOREIGN;   /* of the other byte order: never read */
    }
    int ok = head_ok(&h, key, s) && ole_msys_alloc(ms, s, (int)h.n_eig, (int)h.ns, 0, err, sizeof err) == OLE_OK;
    if (ok && !use_payload(map, len, &h, ms)) {
        if (ms->map) ms->map = NULL;   /* unmapped below, once */
        ole_msys_free(ms);
        ok = 0;
    }
    if (!ok) munmap(map, len);
    else utimensat(AT_FDCWD, path, NULL, 0);   /* used now (the size limit evicts the least recently used); best effort */
    return ok ? OLE_CACHE_HIT : OLE_CACHE_INVALID;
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

/* the entry of key in dir (made if need be): its header and sections of 8-byte words into a temporary
 * file, renamed to the entry's name when all is written (0; else -1 and nothing left behind) */
static int write_entry(const char *dir, uint64_t key, const void *head, size_t head_len, void *const *p, const size_t *n,
                       int nsec)
{
    if (make_dirs(dir) != 0) return -1;
    char path[4200], tmp[4300];
    entry_path(path, sizeof path, dir, key);
    snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid());
    FILE *f = fopen(tmp, "wb");
    int ok = f && fwrite(head, head_len, 1, f) == 1;
    for (int k = 0; ok && k < nsec; k++) ok = n[k] == 0 || fwrite(p[k], 8, n[k], f) == n[k];
    if (f) ok = fclose(f) == 0 && ok;
    if (!ok || rename(tmp, path) != 0) {
        unlink(tmp);
        return -1;
    }
    return 0;
}

int ole_modes_cache_save(const char *dir, uint64_t key, const ole_msys *ms)
{
    size_t nids;
    int64_t *ids = row_ids(ms, &nids);
    if (!ids) return -1;
    sections sc;
    msys_sections(ms, ids, nids, &sc);
    cache_head h;
    memset(&h, 0, sizeof h);
    memcpy(h.magic, MAGIC, 8);
    snprintf(h.version, sizeof h.version, "%s", OLESIM_VERSION);
    h.key = key;
    h.n_dof = ms->n;
    h.n_eig = ms->n_eig;
    h.ns = ms->n_static;
    h.nc = ms->m->n_nodes_c;
    h.nd = ms->nd;
    h.n_rec = ms->n_rec;
    h.n_fun = ms->n_fun;
    h.nfel = (int64_t)sc.n[NSEC - 1];
    h.checksum = payload_sum(sc.p, sc.n, NSEC);
    h.head_sum = head_sum(&h);
    int rc = write_entry(dir, key, &h, sizeof h, (void *const *)sc.p, sc.n, NSEC);
    free(ids);
    return rc;
}

/* ---------------------------------------------------------------- generic entries */
/* An entry of another kind (the component-mode cache, cms_cache.c): the same name (key.modes), the
 * same header checks and checksums; its own magic, up to OLE_CACHE_MAXSEC sizes and sections of
 * 8-byte words, read whole into memory. */
typedef struct {
    char magic[8];
    char version[24];
    uint64_t key;
    int64_t n_sz, sz[OLE_CACHE_MAXSEC], n_sec, sec_words[OLE_CACHE_MAXSEC];
    uint64_t checksum, head_sum;
} blob_head;

uint64_t ole_cache_fnv(uint64_t h, const void *p, size_t n) { return fnv_bytes(h ? h : FNV_OFF, p, n); }
uint64_t ole_cache_fnv_words(uint64_t h, const double *p, size_t n) { return fnv_words(h ? h : FNV_OFF, p, n); }
uint64_t ole_cache_fnv_int(uint64_t h, int64_t v) { return fnv_int(h ? h : FNV_OFF, v); }
uint64_t ole_cache_fnv_csc(uint64_t h, const ole_csc *A) { return hash_csc(h ? h : FNV_OFF, A); }

static uint64_t blob_head_sum(const blob_head *h) { return fnv_bytes(FNV_OFF, h, offsetof(blob_head, head_sum)); }

static uint64_t blob_checksum(const ole_cache_blob *b) { return payload_sum((void *const *)b->sec, b->len, b->n_sec); }

int ole_cache_blob_save(const char *dir, uint64_t key, const char magic[8], const ole_cache_blob *b)
{
    if (b->n_sz > OLE_CACHE_MAXSEC || b->n_sec > OLE_CACHE_MAXSEC) return -1;
    blob_head h;
    memset(&h, 0, sizeof h);
    memcpy(h.magic, magic, 8);
    snprintf(h.version, sizeof h.version, "%s", OLESIM_VERSION);
    h.key = key;
    h.n_sz = b->n_sz;
    memcpy(h.sz, b->sz, sizeof(int64_t) * (size_t)b->n_sz);
    h.n_sec = b->n_sec;
    for (int k = 0; k < b->n_sec; k++) h.sec_words[k] = (int64_t)b->len[k];
    h.checksum = blob_checksum(b);
    h.head_sum = blob_head_sum(&h);
    return write_entry(dir, key, &h, sizeof h, (void *const *)b->sec, b->len, b->n_sec);
}

int ole_cache_blob_load(const char *dir, uint64_t key, const char magic[8], ole_cache_blob *b)
{
    char path[4200];
    entry_path(path, sizeof path, dir, key);
    memset(b, 0, sizeof *b);
    int fd = open(path, O_RDONLY | O_NONBLOCK);   /* a FIFO in its place must not block the run */
    if (fd < 0) return errno == ENOENT ? OLE_CACHE_ABSENT : OLE_CACHE_INVALID;
    struct stat st;
    blob_head h;
    int ok = fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size >= (off_t)sizeof h && read(fd, &h, sizeof h) == (ssize_t)sizeof h;
    if (ok && !memcmp(h.magic, magic, 8) && h.head_sum != blob_head_sum(&h) && __builtin_bswap64(h.head_sum) == blob_head_sum(&h)) {
        close(fd);
        return OLE_CACHE_FOREIGN;   /* of the other byte order: never read */
    }
    ok = ok && !memcmp(h.magic, magic, 8) && !strncmp(h.version, OLESIM_VERSION, sizeof h.version) && h.key == key &&
         h.head_sum == blob_head_sum(&h) && h.n_sz >= 0 && h.n_sz <= OLE_CACHE_MAXSEC && h.n_sec >= 0 && h.n_sec <= OLE_CACHE_MAXSEC;
    size_t words = 0;
    for (int k = 0; ok && k < h.n_sec; k++) { ok = h.sec_words[k] >= 0; words += (size_t)h.sec_words[k]; }
    ok = ok && (size_t)st.st_size == sizeof h + 8 * words;   /* truncated or too long */
    double *buf = ok ? malloc(8 * words + 8) : NULL;
    ok = ok && buf && (words == 0 || read(fd, buf, 8 * words) == (ssize_t)(8 * words));
    close(fd);
    if (ok) {
        b->buf = buf;
        b->n_sz = h.n_sz;
        memcpy(b->sz, h.sz, sizeof(int64_t) * (size_t)h.n_sz);
        b->n_sec = (int)h.n_sec;
        double *p = buf;
        for (int k = 0; k < b->n_sec; k++) { b->sec[k] = p; b->len[k] = (size_t)h.sec_words[k]; p += b->len[k]; }
        ok = blob_checksum(b) == h.checksum;
    }
    if (!ok) { free(buf); memset(b, 0, sizeof *b); return OLE_CACHE_INVALID; }
    utimensat(AT_FDCWD, path, NULL, 0);   /* used now (the size limit evicts the least recently used); best effort */
    return OLE_CACHE_HIT;
}

void ole_cache_blob_free(ole_cache_blob *b)
{
    free(b->buf);
    memset(b, 0, sizeof *b);
}
