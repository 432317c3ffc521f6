/* modes_cache.h: the modal basis cache (modes_cache.c): key, load, atomic save. */
#ifndef OLE_MODES_CACHE_H
#define OLE_MODES_CACHE_H
#include "olesim.h"
#include "reduce/modal_system.h"

enum { OLE_CACHE_HIT = 0, OLE_CACHE_ABSENT = 1, OLE_CACHE_INVALID = 2, OLE_CACHE_FOREIGN = 3 };
/* hash of everything that determines the basis and its static correction vectors */
uint64_t ole_modes_cache_key(const ole_model *m, int n_modes, double fmax_hz, int modal_static, double contact_step_m);
/* OLE_CACHE_HIT (ms set up as by ole_msys_init and ole_msys_resflex, ready to integrate; the
 * entry's modification time set to now), _ABSENT, _INVALID (truncated, corrupt, other version or
 * other model) or _FOREIGN (written on a machine of the other byte order); nothing allocated but
 * on a hit */
int ole_modes_cache_load(const char *dir, uint64_t key, const ole_system *s, ole_msys *ms);
/* the modal system's basis rows, frequencies and residual flexibility (ms->Fel; may be NULL),
 * via a temporary file renamed into place; 0 or -1 (nothing left behind) */
int ole_modes_cache_save(const char *dir, uint64_t key, const ole_msys *ms);
/* the size limit (modes_cache_limit.c): while dir's entries (*.modes) take more than max_bytes
 * (> 0), the least recently used (oldest modification time) is removed, entry `keep` last;
 * returns the entries removed, -1 when dir cannot be read */
int ole_modes_cache_trim(const char *dir, double max_bytes, uint64_t keep);

/* entries of another kind in the same folder (cms_cache.c): FNV-1a hashes (h 0: a new one) for their keys,
 * and an entry of n_sz sizes and n_sec sections of 8-byte words under its own magic, written atomically
 * (0 or -1) and read whole with every check of the modal entries (OLE_CACHE_HIT: b->buf holds it) */
#define OLE_CACHE_MAXSEC 16
uint64_t ole_cache_fnv(uint64_t h, const void *p, size_t n);
uint64_t ole_cache_fnv_words(uint64_t h, const double *p, size_t n);
uint64_t ole_cache_fnv_int(uint64_t h, int64_t v);   /* by value: the same on either byte order */
uint64_t ole_cache_fnv_csc(uint64_t h, const ole_csc *A);   /* its size, pattern (integers by value) and values */
typedef struct {
    int64_t n_sz, sz[OLE_CACHE_MAXSEC];
    int n_sec;
    double *sec[OLE_CACHE_MAXSEC];
    size_t len[OLE_CACHE_MAXSEC];
    void *buf;
} ole_cache_blob;
int ole_cache_blob_save(const char *dir, uint64_t key, const char magic[8], const ole_cache_blob *b);
int ole_cache_blob_load(const char *dir, uint64_t key, const char magic[8], ole_cache_blob *b);
void ole_cache_blob_free(ole_cache_blob *b);

#endif
